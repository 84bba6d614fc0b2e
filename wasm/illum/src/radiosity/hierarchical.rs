//! Hierarchical radiosity (Hanrahan, Salzman and Aupperle 1991), "to reduce the number of form
//! factors": every scene patch is the root of a quadtree of elements, and two patches interact
//! through a *link* at whatever level of the two trees their form factor is small enough. Far or
//! small pairs link high in the trees, near ones are refined; the `n²` interactions of a
//! uniform mesh become `O(n)` links.
//!
//! - Oracle ([`Oracle`]): a link `p ← q` is accepted when the estimated form factor
//!   `max(F_pq, F_qp)` (Lambert's point-to-polygon form factor from each centroid, unoccluded) is
//!   at most `epsilon`, which bounds the error of treating the pair as one interaction — or, for the area oracle, when both nodes are at most `max_area` — or
//!   when the larger node is already at the smallest area allowed; otherwise the larger node is
//!   split into its four children and the pair refined again.
//! - Link form factor: Lambert's point-to-polygon form factor averaged over the receiver's
//!   2 × 2 Gauss points, each point counted only when its shadow ray to the source's centroid is
//!   clear (rays only where the scene has occluders).
//! - Solve: Jacobi sweeps of *gather* (every node `p`: `B^g_p = ρ_p Σ_links F_pq B_q`) and
//!   *push-pull* (gathered radiosity pushed down to the leaves, where `E` is added; each node's
//!   `B` the area-weighted mean of its children's, pulled up). One sweep is one bounce.

use super::form_factor::analytic::{point_to_patch, quadrature_points};
use super::form_factor::facing_away;
use super::patch::Patch;
use super::scene::{Rgb, Scene};
use super::solve::{max_norm, not_converged, Solution, SolveOptions, SolveStats};
use super::visibility::{segment_blocked, Occluders};
use crate::error::{check_range, Error};
use serde::{Deserialize, Serialize};

/// When a link is fine enough.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "oracle", rename_all = "snake_case", deny_unknown_fields)]
pub enum Oracle {
    /// Accept a link when its estimated form factor is at most `epsilon` (in `[10⁻⁶, 1]`).
    FormFactor { epsilon: f64 },
    /// Accept a link when both nodes are at most `max_area` (a fraction of the scene's total
    /// area, in `(0, 1]`): a uniform mesh with links at one level.
    Area { max_area: f64 },
}

/// Settings of hierarchical radiosity.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct HierarchicalOptions {
    pub oracle: Oracle,
    /// The smallest node, as a fraction of the scene's total area (in `[10⁻⁸, 1]`): nodes this
    /// small are never split.
    pub min_area: f64,
    /// Most links before refinement stops early (reported).
    pub max_links: u32,
}

impl Default for HierarchicalOptions {
    fn default() -> Self {
        HierarchicalOptions {
            oracle: Oracle::FormFactor { epsilon: 0.01 },
            min_area: 1e-4,
            max_links: 2_000_000,
        }
    }
}

impl HierarchicalOptions {
    pub fn validate(&self) -> Result<(), Error> {
        match self.oracle {
            Oracle::FormFactor { epsilon } => {
                check_range("hierarchical.oracle.epsilon", epsilon, 1e-6, 1.0)?
            }
            Oracle::Area { max_area } => {
                check_range("hierarchical.oracle.max_area", max_area, 1e-8, 1.0)?
            }
        }
        check_range("hierarchical.min_area", self.min_area, 1e-8, 1.0)?;
        check_range("hierarchical.max_links", self.max_links as f64, 1.0, 1e8)
    }
}

/// A node of a patch's quadtree.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Node {
    pub patch: Patch,
    /// The scene patch it belongs to.
    pub source: usize,
    pub level: u32,
    pub children: Option<[usize; 4]>,
    pub parent: Option<usize>,
    pub b: Rgb,
    #[serde(skip)]
    gathered: Rgb,
}

/// A gathering link: `receiver` gathers `F · B_source`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Link {
    pub receiver: usize,
    pub source: usize,
    pub form_factor: f64,
}

/// The work of refinement and solve, and what was left out.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
pub struct HierarchicalStats {
    pub nodes: u64,
    pub leaves: u64,
    pub links: u64,
    /// Node splits made by refinement.
    pub splits: u64,
    /// Links accepted because the oracle judged them fine enough.
    pub accepted_by_oracle: u64,
    /// Links accepted only because the nodes reached the smallest area.
    pub accepted_at_min_area: u64,
    /// Scene-patch pairs skipped: one lies behind the other's plane (F = 0).
    pub pairs_facing_away: u64,
    pub visibility_rays: u64,
    pub visibility_tests: u64,
    /// The interactions a uniform mesh of the same leaves would need (`leaves²`): what the
    /// hierarchy saved.
    pub uniform_interactions: u64,
    /// True when `max_links` stopped refinement early.
    pub truncated: bool,
}

/// The hierarchy after solving.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Hierarchy {
    pub nodes: Vec<Node>,
    pub links: Vec<Link>,
    /// Root node of each scene patch.
    pub roots: Vec<usize>,
    pub stats: HierarchicalStats,
}

impl Hierarchy {
    /// Leaf node indices in tree order.
    pub fn leaves(&self) -> Vec<usize> {
        let mut out = Vec::new();
        for &r in &self.roots {
            self.collect(r, &mut out);
        }
        out
    }

    fn collect(&self, k: usize, out: &mut Vec<usize>) {
        match self.nodes[k].children {
            None => out.push(k),
            Some(c) => c.iter().for_each(|&k| self.collect(k, out)),
        }
    }
}

struct Builder<'a> {
    scene: &'a Scene,
    occ: Occluders,
    opts: HierarchicalOptions,
    min_area: f64,
    max_area: f64,
    nodes: Vec<Node>,
    links: Vec<Link>,
    stats: HierarchicalStats,
}

impl Builder<'_> {
    fn children(&mut self, k: usize) -> [usize; 4] {
        if let Some(c) = self.nodes[k].children {
            return c;
        }
        let parent = self.nodes[k].clone();
        let kids = parent.patch.subdivide(2);
        let first = self.nodes.len();
        for p in kids {
            self.nodes.push(Node {
                patch: p,
                source: parent.source,
                level: parent.level + 1,
                children: None,
                parent: Some(k),
                b: parent.b,
                gathered: [0.0; 3],
            });
        }
        let c = [first, first + 1, first + 2, first + 3];
        self.nodes[k].children = Some(c);
        self.stats.splits += 1;
        c
    }

    /// The oracle's estimate of the link `p ← q`: the larger of the two centroids' point form
    /// factors `max(F_{dA_p→q}, F_{dA_q→p})` (unoccluded), large when either node is big as seen
    /// from the other.
    fn estimate(&self, p: usize, q: usize) -> f64 {
        let (a, b) = (&self.nodes[p].patch, &self.nodes[q].patch);
        point_to_patch(a.centroid(), a.normal(), b).max(point_to_patch(b.centroid(), b.normal(), a))
    }

    fn link(&mut self, p: usize, q: usize) {
        let (rp, sp) = (self.nodes[p].patch, self.nodes[q].patch);
        // The receiver's area average (2 × 2 Gauss points), not its centroid alone: its gathered
        // radiosity is pushed to all its descendants alike, so the average is what they need.
        let pts = quadrature_points(&rp, 2);
        let n = rp.normal();
        let ignore = (self.nodes[p].source, self.nodes[q].source);
        let target = sp.centroid();
        let mut f = 0.0;
        for (x, w) in &pts {
            let fx = point_to_patch(*x, n, &sp);
            if fx <= 0.0 {
                continue;
            }
            let visible = self.occ.none() || {
                self.stats.visibility_rays += 1;
                !segment_blocked(
                    self.scene,
                    &self.occ,
                    *x,
                    target,
                    ignore,
                    &mut self.stats.visibility_tests,
                )
            };
            if visible {
                f += w * fx;
            }
        }
        if f > 0.0 {
            self.links.push(Link {
                receiver: p,
                source: q,
                form_factor: f,
            });
        }
    }

    fn refine(&mut self, p: usize, q: usize) {
        if self.links.len() >= self.opts.max_links as usize {
            self.stats.truncated = true;
            self.link(p, q);
            return;
        }
        let (ap, aq) = (self.nodes[p].patch.area(), self.nodes[q].patch.area());
        let fine = match self.opts.oracle {
            Oracle::FormFactor { epsilon } => self.estimate(p, q) <= epsilon,
            Oracle::Area { .. } => ap <= self.max_area && aq <= self.max_area,
        };
        if fine {
            self.stats.accepted_by_oracle += 1;
            self.link(p, q);
            return;
        }
        let split_p = ap >= aq;
        let (big, area) = if split_p { (p, ap) } else { (q, aq) };
        if area / 4.0 < self.min_area {
            self.stats.accepted_at_min_area += 1;
            self.link(p, q);
            return;
        }
        for c in self.children(big) {
            if split_p {
                self.refine(c, q);
            } else {
                self.refine(p, c);
            }
        }
    }

    /// Push-pull from node `k` with the radiosity `down` gathered by its ancestors.
    fn push_pull(&mut self, k: usize, down: Rgb) -> Rgb {
        let g = self.nodes[k].gathered;
        let down = [0, 1, 2].map(|c| down[c] + g[c]);
        let b = match self.nodes[k].children {
            None => {
                let e = self.scene.patches[self.nodes[k].source].emission;
                [0, 1, 2].map(|c| e[c] + down[c])
            }
            Some(kids) => {
                let area = self.nodes[k].patch.area();
                let mut b = [0.0; 3];
                for kid in kids {
                    let w = self.nodes[kid].patch.area() / area;
                    let bk = self.push_pull(kid, down);
                    for c in 0..3 {
                        b[c] += w * bk[c];
                    }
                }
                b
            }
        };
        self.nodes[k].b = b;
        b
    }
}

/// Refines the links of `scene` by the oracle and solves by gather and push-pull sweeps until the
/// largest change of a leaf's `B` is at most `tolerance · ‖E‖∞` (or for `bounces` sweeps). The
/// solution's `b` holds the leaves in [`Hierarchy::leaves`] order; its `residual` is the last
/// sweep's update (a hierarchy has no single matrix).
pub fn solve(
    scene: &Scene,
    opts: &SolveOptions,
    h: &HierarchicalOptions,
) -> Result<(Solution, Hierarchy), Error> {
    opts.validate()?;
    h.validate()?;
    scene.validate()?;
    let total_area: f64 = scene.patches.iter().map(|p| p.patch.area()).sum();
    let max_area = match h.oracle {
        Oracle::Area { max_area } => max_area * total_area,
        Oracle::FormFactor { .. } => f64::INFINITY,
    };
    let mut bld = Builder {
        scene,
        occ: Occluders::of(scene),
        opts: *h,
        min_area: h.min_area * total_area,
        max_area,
        nodes: Vec::new(),
        links: Vec::new(),
        stats: HierarchicalStats::default(),
    };
    let roots: Vec<usize> = scene
        .patches
        .iter()
        .enumerate()
        .map(|(k, p)| {
            bld.nodes.push(Node {
                patch: p.patch,
                source: k,
                level: 0,
                children: None,
                parent: None,
                b: p.emission,
                gathered: [0.0; 3],
            });
            k
        })
        .collect();
    for p in 0..roots.len() {
        for q in 0..roots.len() {
            if p == q {
                continue;
            }
            if facing_away(&scene.patches[p].patch, &scene.patches[q].patch) {
                bld.stats.pairs_facing_away += 1;
                continue;
            }
            bld.refine(p, q);
        }
    }
    // A closed ρ = 1 scene: every root reflects all it receives.
    let e_norm = max_norm(&scene.patches.iter().map(|p| p.emission).collect::<Vec<_>>());
    let mut received = vec![0.0; bld.nodes.len()];
    for l in &bld.links {
        received[l.receiver] += l.form_factor;
    }
    let leaves_now = {
        let hy = Hierarchy {
            nodes: bld.nodes.clone(),
            links: Vec::new(),
            roots: roots.clone(),
            stats: bld.stats,
        };
        hy.leaves()
    };
    let singular = (0..3).any(|c| {
        leaves_now.iter().all(|&k| {
            // The fraction a leaf gathers: its own links and its ancestors' (same point rule).
            let mut s = 0.0;
            let mut cur = Some(k);
            while let Some(n) = cur {
                s += received[n];
                cur = bld.nodes[n].parent;
            }
            scene.patches[bld.nodes[k].source].rho[c] * s >= 1.0 - 1e-9
        })
    });
    if singular {
        return Err(Error::Invalid("singular system: every element reflects all the light it receives (ρ = 1 in a closed scene), so B = E + ρFB has no finite solution".into()));
    }
    for &r in &roots {
        bld.push_pull(r, [0.0; 3]);
    }
    let leaves = leaves_now;
    let limit = opts.limit();
    let mut history = Vec::new();
    let mut iterations = 0;
    let mut converged = e_norm == 0.0;
    let mut interactions = 0u64;
    while !converged && iterations < limit {
        for node in bld.nodes.iter_mut() {
            node.gathered = [0.0; 3];
        }
        for l in &bld.links {
            let bq = bld.nodes[l.source].b;
            let rho = scene.patches[bld.nodes[l.receiver].source].rho;
            let g = &mut bld.nodes[l.receiver].gathered;
            for c in 0..3 {
                g[c] += rho[c] * l.form_factor * bq[c];
            }
        }
        interactions += bld.links.len() as u64;
        let before: Vec<Rgb> = leaves.iter().map(|&k| bld.nodes[k].b).collect();
        for &r in &roots {
            bld.push_pull(r, [0.0; 3]);
        }
        let change = leaves
            .iter()
            .zip(&before)
            .flat_map(|(&k, b)| (0..3).map(move |c| (k, b[c], c)))
            .map(|(k, b, c)| (bld.nodes[k].b[c] - b).abs())
            .fold(0.0, f64::max);
        iterations += 1;
        let update = change / e_norm;
        history.push(update);
        converged = update <= opts.tolerance;
        let biggest = leaves
            .iter()
            .flat_map(|&k| bld.nodes[k].b)
            .fold(0.0f64, f64::max);
        if biggest.is_nan() || biggest > 1e12 * e_norm {
            // The links' approximate form factors can sum to a hair over 1 where the exact ones
            // sum to 1, so a ρ = 1 closed scene may slip past the check above and grow instead.
            return Err(Error::Invalid(format!(
                "singular system: the hierarchical solution grows without bound (B = {biggest:.3e} after {iterations} sweeps): the scene reflects all the light it receives (ρ = 1 in a closed scene)"
            )));
        }
    }
    bld.stats.nodes = bld.nodes.len() as u64;
    bld.stats.leaves = leaves.len() as u64;
    bld.stats.links = bld.links.len() as u64;
    bld.stats.uniform_interactions = (leaves.len() as u64).pow(2);
    let message = (!converged).then(|| not_converged(&history, opts.tolerance, limit));
    let b = leaves.iter().map(|&k| bld.nodes[k].b).collect();
    let solution = Solution {
        solver: "hierarchical",
        b,
        iterations,
        residual: history.last().copied().unwrap_or(0.0),
        converged,
        message,
        history,
        stats: SolveStats {
            interactions,
            rows_used: bld.links.len() as u64,
            ..SolveStats::default()
        },
        trace: None,
        display: None,
    };
    Ok((
        solution,
        Hierarchy {
            nodes: bld.nodes,
            links: bld.links,
            roots,
            stats: bld.stats,
        },
    ))
}
