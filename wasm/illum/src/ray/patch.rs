//! Ray-patch intersection for bicubic Bézier patches (slide 62: "numerical root-finding"), the
//! teapot's 32 patches being the example.
//!
//! **Two planes.** The ray is written as the intersection of two planes through it with unit
//! normals `N_1 ⊥ N_2 ⊥ u`. A surface point `S(u, v)` lies on the ray exactly when both signed
//! distances vanish, `F(u, v) = (N_1·(S − P_0), N_2·(S − P_0)) = (0, 0)`: two equations in the two
//! patch parameters, solved by Newton's method, `(u, v) ← (u, v) − J⁻¹F` with the Jacobian
//! `J = [N_k·∂S/∂u, N_k·∂S/∂v]`. The ray parameter is then `t = u·(S − P_0)/(u·u)`.
//!
//! **Ray space.** Projecting the 16 control points onto `(N_1, N_2, u/|u|²)` gives the patch in
//! coordinates `(a, b, t)` (an affine image of a Bézier patch is the Bézier patch of the images);
//! `F` is its first two coordinates and `t` the third.
//!
//! **Start values.** Newton needs a start near the root. The patch is subdivided (de Casteljau at
//! the parameter midpoints) down to `start_depth`, keeping only sub-patches whose control-point
//! box — which contains the sub-patch (convex hull property) — contains the ray
//! (`a_min ≤ 0 ≤ a_max`, `b_min ≤ 0 ≤ b_max`, and overlaps `(t_min, t_best)`); nearer boxes first.
//! Newton starts at the centre of each remaining sub-patch.
//!
//! **Fallback.** A start that does not converge — the Jacobian singular, the iterate leaving the
//! parameter square, `max_iterations` reached — or that converges to a new root away from its
//! own sub-patch and its neighbours (so the sub-patch's own root may still be missing)
//! subdivides that sub-patch further and starts again in its quarters; at `max_depth` the
//! sub-patch is so small that the centre of a box still containing the ray is taken as the hit.
//! A start that lands on the root already found is not followed up: a second, nearer root inside
//! that same sub-patch — a fold seen almost edge-on — is the case this can miss, and one it
//! shares with every start-and-converge scheme that does not subdivide to the end.
//!
//! **Tolerance.** Newton stops when `|F| ≤ tolerance · size` with `size` the diagonal of the
//! patch's control-point box (but never below the rounding floor of evaluating `F`, a few ulps of
//! the distance from the ray's origin). The experiment `patch-tolerance` measures what the
//! tolerance costs and buys.

use super::aabb::Aabb;
use super::counts::Counts;
use super::hit::{Hit, Intersect};
use super::ray::Ray64;
use crate::error::{check_range, Error};
use crate::geometry::{teapot_patches, BicubicPatch};
use glam::{DVec2, DVec3};
use serde::{Deserialize, Serialize};

/// The knobs of the patch root finder; `{}` is the default.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PatchSettings {
    /// Newton stops at `|F| ≤ tolerance · patch size`; in `[1e-15, 0.5]`.
    pub tolerance: f64,
    /// Newton steps per start before falling back to subdivision; in `[1, 100]`.
    pub max_iterations: u32,
    /// Subdivision levels before the first Newton start (4^depth sub-patches at most); `[0, 8]`.
    pub start_depth: u32,
    /// Deepest subdivision of the fallback; in `[start_depth, 30]`.
    pub max_depth: u32,
}

impl Default for PatchSettings {
    fn default() -> Self {
        PatchSettings {
            tolerance: 1e-7,
            max_iterations: 12,
            start_depth: 2,
            max_depth: 16,
        }
    }
}

impl PatchSettings {
    /// Checks every field and names the first one out of range.
    pub fn validate(&self) -> Result<(), Error> {
        check_range("tolerance", self.tolerance, 1e-15, 0.5)?;
        check_range("max_iterations", self.max_iterations as f64, 1.0, 100.0)?;
        check_range("start_depth", self.start_depth as f64, 0.0, 8.0)?;
        check_range(
            "max_depth",
            self.max_depth as f64,
            self.start_depth as f64,
            30.0,
        )?;
        Ok(())
    }
}

/// A surface of Bézier patches (one object; `primitive` is the patch index).
#[derive(Debug, Clone, PartialEq)]
pub struct PatchSurface {
    pub patches: Vec<BicubicPatch>,
    /// The control-point box of each patch.
    pub boxes: Vec<Aabb>,
    pub settings: PatchSettings,
}

/// A patch hit with the parameters Newton (or the fallback) found.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PatchHit {
    pub patch: u32,
    pub t: f64,
    pub u: f64,
    pub v: f64,
    /// True when Newton converged; false when the subdivision fallback reached `max_depth`.
    pub by_newton: bool,
}

/// Control points of a (sub-)patch, `[row (u)][column (v)]`.
type Grid = [[DVec3; 4]; 4];

/// Splits a cubic Bézier curve at its midpoint (de Casteljau).
fn split_curve(p: [DVec3; 4]) -> ([DVec3; 4], [DVec3; 4]) {
    let p01 = (p[0] + p[1]) * 0.5;
    let p12 = (p[1] + p[2]) * 0.5;
    let p23 = (p[2] + p[3]) * 0.5;
    let p012 = (p01 + p12) * 0.5;
    let p123 = (p12 + p23) * 0.5;
    let m = (p012 + p123) * 0.5;
    ([p[0], p01, p012, m], [m, p123, p23, p[3]])
}

/// The four quarters of a patch: `[u low, v low], [u low, v high], [u high, v low], [u high, v
/// high]`.
fn split_patch(g: &Grid) -> [Grid; 4] {
    // Along u: split every column.
    let (mut lo, mut hi) = ([[DVec3::ZERO; 4]; 4], [[DVec3::ZERO; 4]; 4]);
    for c in 0..4 {
        let (a, b) = split_curve([g[0][c], g[1][c], g[2][c], g[3][c]]);
        for r in 0..4 {
            lo[r][c] = a[r];
            hi[r][c] = b[r];
        }
    }
    let along_v = |h: &Grid| {
        let (mut a, mut b) = ([[DVec3::ZERO; 4]; 4], [[DVec3::ZERO; 4]; 4]);
        for r in 0..4 {
            let (x, y) = split_curve(h[r]);
            a[r] = x;
            b[r] = y;
        }
        (a, b)
    };
    let (a, b) = along_v(&lo);
    let (c, d) = along_v(&hi);
    [a, b, c, d]
}

/// The newton iteration's outcome: a root `(u, v, t)` or none.
fn newton(
    rs: &BicubicPatch,
    start: DVec2,
    tol: f64,
    max_iterations: u32,
    counts: &mut Counts,
) -> Option<(f64, f64, f64)> {
    let (mut u, mut v) = (start.x, start.y);
    for i in 0..=max_iterations {
        let e = rs.evaluate(u, v);
        if e.p.x.hypot(e.p.y) <= tol {
            return Some((u, v, e.p.z));
        }
        if i == max_iterations {
            break;
        }
        counts.newton_iteration += 1;
        // J = [[a_u, a_v], [b_u, b_v]]; (du, dv) = J⁻¹ F by Cramer's rule.
        let det = e.du.x * e.dv.y - e.dv.x * e.du.y;
        if det == 0.0 || !det.is_finite() {
            return None;
        }
        let du = (e.dv.y * e.p.x - e.dv.x * e.p.y) / det;
        let dv = (e.du.x * e.p.y - e.du.y * e.p.x) / det;
        u -= du;
        v -= dv;
        // Leaving the parameter square by far: diverging (a root there is not on this patch).
        let inside = |x: f64| (-0.5..=1.5).contains(&x);
        if !(inside(u) && inside(v)) {
            return None;
        }
    }
    None
}

/// The margin by which a converged root may lie outside the unit square (rounding of the
/// iterate) and still count; it is clamped back into the square.
const PARAMETER_MARGIN: f64 = 1e-9;

/// Parameter distance below which two converged roots are the same root.
const SAME_ROOT: f64 = 1e-6;

struct Search<'a> {
    rs: BicubicPatch,
    tol: f64,
    settings: &'a PatchSettings,
    t_min: f64,
    /// The nearest hit so far bounds the search.
    t_limit: f64,
    best: Option<(f64, f64, f64, bool)>,
    counts: &'a mut Counts,
}

impl Search<'_> {
    fn visit(&mut self, g: &Grid, u0: f64, v0: f64, size: f64, depth: u32) {
        self.counts.patch_box += 1;
        let (lo, hi) = grid_box(g);
        let tol = self.tol;
        if lo.x > tol
            || hi.x < -tol
            || lo.y > tol
            || hi.y < -tol
            || hi.z <= self.t_min
            || lo.z >= self.t_limit
        {
            self.counts.saved_by_bounding_box += 1;
            return;
        }
        if depth >= self.settings.start_depth {
            let centre = DVec2::new(u0 + size / 2.0, v0 + size / 2.0);
            let root = newton(
                &self.rs,
                centre,
                tol,
                self.settings.max_iterations,
                self.counts,
            );
            if let Some((u, v, t)) = root {
                // A start that lands on the root already found (from a neighbouring sub-patch
                // whose box also contains the ray) has nothing new to say about this one.
                let known = self.best.is_some_and(|(_, bu, bv, _)| {
                    (bu - u.clamp(0.0, 1.0)).abs() <= SAME_ROOT
                        && (bv - v.clamp(0.0, 1.0)).abs() <= SAME_ROOT
                });
                let valid = (-PARAMETER_MARGIN..=1.0 + PARAMETER_MARGIN).contains(&u)
                    && (-PARAMETER_MARGIN..=1.0 + PARAMETER_MARGIN).contains(&v)
                    && t > self.t_min
                    && t < self.t_limit;
                if valid {
                    self.t_limit = t;
                    self.best = Some((t, u.clamp(0.0, 1.0), v.clamp(0.0, 1.0), true));
                }
                // A root in this sub-patch or in one of its neighbours (whose boxes overlap this
                // one's near the surface) is taken as this sub-patch's; one farther away leaves
                // this sub-patch unexplained, and it is subdivided.
                let margin = size;
                let own = u >= u0 - margin
                    && u <= u0 + size + margin
                    && v >= v0 - margin
                    && v <= v0 + size + margin;
                if own || known {
                    return;
                }
            }
            if depth >= self.settings.max_depth {
                // The box is as small as the fallback goes: its centre is the hit.
                let t = 0.5 * (lo.z + hi.z);
                if t > self.t_min && t < self.t_limit {
                    self.t_limit = t;
                    self.best = Some((t, centre.x, centre.y, false));
                }
                return;
            }
            self.counts.newton_fallback += 1;
        }
        let quarters = split_patch(g);
        let half = size / 2.0;
        let origins = [
            (u0, v0),
            (u0, v0 + half),
            (u0 + half, v0),
            (u0 + half, v0 + half),
        ];
        // Nearer boxes first, so a hit found early prunes the farther ones.
        let mut order: Vec<(f64, usize)> = quarters
            .iter()
            .enumerate()
            .map(|(k, q)| (grid_box(q).0.z, k))
            .collect();
        order.sort_by(|a, b| a.0.total_cmp(&b.0));
        for (_, k) in order {
            let (u, v) = origins[k];
            self.visit(&quarters[k], u, v, half, depth + 1);
        }
    }
}

fn grid_box(g: &Grid) -> (DVec3, DVec3) {
    g.iter()
        .flatten()
        .fold((DVec3::INFINITY, DVec3::NEG_INFINITY), |(lo, hi), p| {
            (lo.min(*p), hi.max(*p))
        })
}

impl PatchSurface {
    /// A surface of `patches` with root-finder `settings` (checked; errors name the field, or
    /// `patches[k]` for a non-finite control point).
    pub fn new(patches: Vec<BicubicPatch>, settings: PatchSettings) -> Result<PatchSurface, Error> {
        settings.validate()?;
        if patches.is_empty() {
            return Err(Error::param("patches", "need at least one patch"));
        }
        if let Some(k) = patches
            .iter()
            .position(|p| !p.control.iter().flatten().all(|c| c.is_finite()))
        {
            return Err(Error::param(
                format!("patches[{k}]"),
                "control points must be finite",
            ));
        }
        let boxes = patches
            .iter()
            .map(|p| Aabb::from_points(p.control.iter().flatten().copied()))
            .collect();
        Ok(PatchSurface {
            patches,
            boxes,
            settings,
        })
    }

    /// Newell's teapot, 32 patches.
    pub fn teapot(settings: PatchSettings) -> Result<PatchSurface, Error> {
        PatchSurface::new(teapot_patches().to_vec(), settings)
    }

    /// A box containing the surface.
    pub fn bounds(&self) -> Aabb {
        self.boxes.iter().fold(Aabb::EMPTY, |a, b| a.union(b))
    }
    /// The nearest hit with its patch parameters and how it was found.
    pub fn intersect_detailed(
        &self,
        ray: &Ray64,
        t_min: f64,
        t_max: f64,
        counts: &mut Counts,
    ) -> Option<PatchHit> {
        let len2 = ray.direction.length_squared();
        if !(len2 > 0.0 && len2.is_finite()) {
            return None;
        }
        let (n1, n2) = (ray.direction / len2.sqrt()).any_orthonormal_pair();
        let mut best: Option<PatchHit> = None;
        for (k, (patch, bx)) in self.patches.iter().zip(&self.boxes).enumerate() {
            let limit = best.map_or(t_max, |h| h.t);
            counts.aabb += 1;
            if !bx.hits(ray, t_min, limit) {
                counts.saved_by_bounding_box += 1;
                continue;
            }
            counts.patch += 1;
            let mut reach: f64 = 0.0;
            let mut rs = BicubicPatch {
                control: [[DVec3::ZERO; 4]; 4],
            };
            for (row, out) in patch.control.iter().zip(rs.control.iter_mut()) {
                for (p, q) in row.iter().zip(out.iter_mut()) {
                    let rel = *p - ray.origin;
                    reach = reach.max(rel.length());
                    *q = DVec3::new(n1.dot(rel), n2.dot(rel), ray.direction.dot(rel) / len2);
                }
            }
            let size = bx.max.distance(bx.min);
            let floor = 16.0 * f64::EPSILON * reach;
            let mut search = Search {
                rs,
                tol: (self.settings.tolerance * size).max(floor),
                settings: &self.settings,
                t_min,
                t_limit: limit,
                best: None,
                counts,
            };
            let grid = search.rs.control;
            search.visit(&grid, 0.0, 0.0, 1.0, 0);
            if let Some((t, u, v, by_newton)) = search.best {
                best = Some(PatchHit {
                    patch: k as u32,
                    t,
                    u,
                    v,
                    by_newton,
                });
            }
        }
        best
    }
}

impl Intersect for PatchSurface {
    /// The nearest hit in `(t_min, t_max)`: `primitive` is the patch, `uv` its parameters, the
    /// normal the patch's (the teapot's face outwards), the point `S(u, v)` on the surface;
    /// counting patches, box tests, Newton iterations and fallbacks (the Newton iterations of
    /// one ray are what the heat map shows).
    fn intersect_counted(
        &self,
        ray: &Ray64,
        t_min: f64,
        t_max: f64,
        counts: &mut Counts,
    ) -> Option<Hit> {
        let h = self.intersect_detailed(ray, t_min, t_max, counts)?;
        let patch = &self.patches[h.patch as usize];
        Some(Hit::at_point(
            ray,
            h.t,
            patch.point(h.u, h.v),
            patch.normal(h.u, h.v),
            h.patch,
            Some(DVec2::new(h.u, h.v)),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The plane z = 0 over [0, 3]² (control point (r, c, 0) in row r, column c).
    fn flat() -> BicubicPatch {
        let control =
            std::array::from_fn(|r| std::array::from_fn(|c| DVec3::new(r as f64, c as f64, 0.0)));
        BicubicPatch { control }
    }

    #[test]
    fn subdivision_reproduces_the_patch() {
        let p = &teapot_patches()[5];
        let q = split_patch(&p.control);
        let sub = BicubicPatch { control: q[3] };
        // Quarter [½, 1] × [½, 1] at its own (0.3, 0.6) is the patch at (0.65, 0.8).
        let d = sub.point(0.3, 0.6) - p.point(0.65, 0.8);
        assert!(d.length() < 1e-13, "{d}");
    }

    #[test]
    fn flat_patch_is_hit_where_the_plane_is() {
        let s = PatchSurface::new(vec![flat()], PatchSettings::default()).unwrap();
        let r = Ray64::new(DVec3::new(1.2, 2.7, 4.0), DVec3::new(0.0, 0.0, -2.0)).unwrap();
        let mut counts = Counts::default();
        let h = s
            .intersect_detailed(&r, 0.0, f64::INFINITY, &mut counts)
            .unwrap();
        assert!((h.t - 2.0).abs() < 1e-12);
        assert!(
            (h.u - 0.4).abs() < 1e-9 && (h.v - 0.9).abs() < 1e-9,
            "{h:?}"
        );
        assert!(h.by_newton);
        // An affine patch is solved by one Newton step.
        assert!(counts.newton_iteration <= 2, "{counts:?}");
        let miss = Ray64::new(DVec3::new(3.5, 1.0, 4.0), -DVec3::Z).unwrap();
        assert!(s.intersect(&miss, 0.0, f64::INFINITY).is_none());
        let bad = PatchSettings {
            tolerance: 0.0,
            ..PatchSettings::default()
        };
        assert!(PatchSurface::new(vec![flat()], bad).is_err());
    }
}
