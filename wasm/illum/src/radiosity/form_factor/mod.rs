//! Form factors `F_ij` ("Radiosity: Form Factors"): the fraction of the energy leaving patch `i`
//! that arrives at patch `j`, `F_ij = 1/A_i ∫_{A_i} ∫_{A_j} cos φ_i cos φ_j / (π r²) dA_j dA_i`.
//!
//! Three ways to compute them, each in its own file: [`analytic`] (Lambert's exact
//! point-to-polygon form factor integrated by quadrature, the reference), [`hemicube`] (Cohen and
//! Greenberg's item buffer), [`monte_carlo`] (seeded sampling); [`closed_form`] holds the
//! configurations of the literature they are tested against; [`nusselt`] the projection of a
//! polygon onto the hemisphere and the unit circle. [`compute`] (or [`MatrixJob`], a few rows at
//! a time) fills the dense matrix
//! of a subdivided scene by one of them, with visibility, and reports the properties of
//! "Radiosity: Form Factors" — `F_ii = 0` (enforced: a planar patch never sees itself),
//! `Σ_j F_ij ≤ 1`, reciprocity `A_i F_ij = A_j F_ji` — in [`Properties`].

pub mod analytic;
pub mod closed_form;
pub mod hemicube;
pub mod monte_carlo;
pub mod nusselt;

use super::patch::Patch;
use super::scene::{Elements, Scene};
use super::visibility::{segment_blocked, Occluders};
use crate::error::{check_range, Error};
use crate::sample::Rng;
use serde::{Deserialize, Serialize};

/// How the matrix is computed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "method", rename_all = "snake_case", deny_unknown_fields)]
pub enum Method {
    /// Lambert's point-to-polygon form factor at the `points × points` Gauss–Legendre points of
    /// the source (1 = the centroid), each times the visible fraction of the target's
    /// `visibility × visibility` Gauss points (only where the scene has occluders).
    Analytic {
        #[serde(default = "default_points")]
        points: u32,
        #[serde(default = "default_points")]
        visibility: u32,
    },
    /// One hemicube row per element.
    Hemicube {
        #[serde(default = "default_resolution")]
        resolution: u32,
        #[serde(default = "default_one")]
        hemicubes: u32,
    },
    /// The point-polygon Monte Carlo estimator with `samples` per pair, seeded.
    MonteCarlo {
        #[serde(default = "default_samples")]
        samples: u32,
        #[serde(default)]
        seed: u64,
    },
}

fn default_points() -> u32 {
    2
}
fn default_one() -> u32 {
    1
}
fn default_resolution() -> u32 {
    64
}
fn default_samples() -> u32 {
    64
}

impl Default for Method {
    fn default() -> Self {
        Method::Analytic {
            points: 2,
            visibility: 1,
        }
    }
}

impl Method {
    pub fn validate(&self) -> Result<(), Error> {
        match *self {
            Method::Analytic { points, visibility } => {
                check_range("form_factors.points", points as f64, 1.0, 16.0)?;
                check_range("form_factors.visibility", visibility as f64, 1.0, 8.0)
            }
            Method::Hemicube {
                resolution,
                hemicubes,
            } => hemicube::HemicubeOptions {
                resolution,
                hemicubes,
            }
            .validate()
            .map_err(|e| prefix("form_factors", e)),
            Method::MonteCarlo { samples, .. } => {
                check_range("form_factors.samples", samples as f64, 1.0, 1e6)
            }
        }
    }

    pub fn name(&self) -> &'static str {
        match self {
            Method::Analytic { .. } => "analytic",
            Method::Hemicube { .. } => "hemicube",
            Method::MonteCarlo { .. } => "montecarlo",
        }
    }
}

/// The error with its field path prefixed (`resolution` → `form_factors.resolution`).
pub fn prefix(path: &str, e: Error) -> Error {
    match e {
        Error::InvalidParameter { path: p, message } => {
            Error::param(format!("{path}.{p}"), message)
        }
        other => other,
    }
}

/// The work the matrix took, by kind, and what was left out with the reason.
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct FormFactorStats {
    pub method: String,
    /// Ordered pairs `(i, j)`, `i ≠ j`.
    pub pairs: u64,
    /// Pairs integrated (analytic, Monte Carlo) or drawn (hemicube targets).
    pub pairs_evaluated: u64,
    /// Skipped, F = 0: both elements cut from the same planar scene patch.
    pub pairs_coplanar: u64,
    /// Skipped, F = 0: one element lies entirely behind the other's plane (they face away).
    pub pairs_facing_away: u64,
    /// Point-to-polygon evaluations.
    pub point_evaluations: u64,
    /// Shadow rays cast and ray–patch tests they took.
    pub visibility_rays: u64,
    pub visibility_tests: u64,
    /// Pairs whose visibility was not tested because no patch of the scene can occlude
    /// (see [`Occluders`]), and why.
    pub visibility_skipped_pairs: u64,
    pub visibility_skipped_reason: Option<String>,
    /// Scene patches that may occlude.
    pub occluders: usize,
    pub hemicube: Option<hemicube::HemicubeStats>,
}

/// The dense form-factor matrix of the elements, row-major: `f[i·n + j] = F_ij`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FormFactors {
    pub n: usize,
    pub f: Vec<f64>,
    pub stats: FormFactorStats,
}

/// The form-factor properties of a matrix.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Properties {
    /// `max_i |F_ii|` (0: enforced).
    pub self_form_factor: f64,
    pub min_row_sum: f64,
    pub max_row_sum: f64,
    /// `max_ij |A_i F_ij − A_j F_ji| / max_ij A_i F_ij`.
    pub reciprocity_error: f64,
}

impl FormFactors {
    pub fn row(&self, i: usize) -> &[f64] {
        &self.f[i * self.n..(i + 1) * self.n]
    }

    pub fn get(&self, i: usize, j: usize) -> f64 {
        self.f[i * self.n + j]
    }

    /// `Σ_j F_ij` per row.
    pub fn row_sums(&self) -> Vec<f64> {
        (0..self.n).map(|i| self.row(i).iter().sum()).collect()
    }

    pub fn properties(&self, areas: &[f64]) -> Properties {
        let sums = self.row_sums();
        let (mut worst, mut scale) = (0.0f64, 0.0f64);
        for i in 0..self.n {
            for j in i + 1..self.n {
                let (a, b) = (areas[i] * self.get(i, j), areas[j] * self.get(j, i));
                worst = worst.max((a - b).abs());
                scale = scale.max(a.max(b));
            }
        }
        Properties {
            self_form_factor: (0..self.n)
                .map(|i| self.get(i, i).abs())
                .fold(0.0, f64::max),
            min_row_sum: sums.iter().copied().reduce(f64::min).unwrap_or(0.0),
            max_row_sum: sums.iter().copied().fold(0.0, f64::max),
            reciprocity_error: if scale > 0.0 { worst / scale } else { 0.0 },
        }
    }
}

/// Whether one patch lies entirely at or behind the other's plane, so that `F = 0` both ways.
pub fn facing_away(a: &super::patch::Patch, b: &super::patch::Patch) -> bool {
    behind(a, b) || behind(b, a)
}

/// Whether every vertex of `b` lies at or behind the plane of `a`.
fn behind(a: &super::patch::Patch, b: &super::patch::Patch) -> bool {
    let n = a.normal();
    let scale = a.u.length().max(a.v.length());
    b.vertices()
        .as_slice()
        .iter()
        .all(|x| n.dot(*x - a.origin) <= 1e-12 * scale)
}

/// Whether the pair `(i, j)` can have `F_ij > 0`, counting it as evaluated or as skipped with
/// its reason (same planar scene patch; one behind the other's plane).
fn worth_evaluating(
    ei: &super::scene::Element,
    ej: &super::scene::Element,
    stats: &mut FormFactorStats,
) -> bool {
    if ei.source == ej.source {
        stats.pairs_coplanar += 1;
        return false;
    }
    if facing_away(&ei.patch, &ej.patch) {
        stats.pairs_facing_away += 1;
        return false;
    }
    stats.pairs_evaluated += 1;
    true
}

/// The form-factor matrix of the subdivided scene by `method`, with visibility against the
/// scene's occluders. Elements of one scene patch are coplanar (F = 0) and pairs facing away are
/// skipped; both are counted. Errors: an invalid method names its field.
pub fn compute(scene: &Scene, elements: &Elements, method: &Method) -> Result<FormFactors, Error> {
    Ok(MatrixJob::new(scene, elements, method)?.finish())
}

/// The form-factor matrix computed a few rows at a time, so that a long computation (the
/// `n²` pairs of a thousand elements) can pause between rows — for a widget that must stay
/// responsive, or to report progress. Row by row it computes exactly what [`compute`] does.
#[derive(Debug, Clone)]
pub struct MatrixJob {
    scene: Scene,
    elements: Elements,
    method: Method,
    occ: Occluders,
    patches: Vec<Patch>,
    cube: Option<hemicube::Hemicube>,
    f: Vec<f64>,
    stats: FormFactorStats,
    next: usize,
}

impl MatrixJob {
    /// A job for the matrix of `elements` (cut from `scene`) by `method`; no row computed yet.
    pub fn new(scene: &Scene, elements: &Elements, method: &Method) -> Result<MatrixJob, Error> {
        method.validate()?;
        let n = elements.len();
        let occ = Occluders::of(scene);
        let mut stats = FormFactorStats {
            method: method.name().into(),
            pairs: (n * n.saturating_sub(1)) as u64,
            occluders: occ.indices.len(),
            ..Default::default()
        };
        if occ.none() {
            stats.visibility_skipped_reason = Some(format!("no occluders: {}", occ.skipped_reason));
        }
        let cube = match *method {
            Method::Hemicube { resolution, .. } => Some(hemicube::Hemicube::new(resolution)?),
            _ => None,
        };
        Ok(MatrixJob {
            scene: scene.clone(),
            elements: elements.clone(),
            method: *method,
            occ,
            patches: elements.elements.iter().map(|e| e.patch).collect(),
            cube,
            f: vec![0.0; n * n],
            stats,
            next: 0,
        })
    }

    /// Rows in the matrix (its `n`).
    pub fn rows(&self) -> usize {
        self.elements.len()
    }

    /// Rows computed so far.
    pub fn rows_done(&self) -> usize {
        self.next
    }

    pub fn is_done(&self) -> bool {
        self.next >= self.rows()
    }

    /// Computes up to `count` more rows; true once every row is done.
    pub fn step(&mut self, count: usize) -> bool {
        let end = (self.next + count).min(self.rows());
        while self.next < end {
            self.row(self.next);
            self.next += 1;
        }
        self.is_done()
    }

    /// The whole matrix (computing the rows still missing).
    pub fn finish(mut self) -> FormFactors {
        self.step(usize::MAX);
        let stats = self.final_stats();
        FormFactors {
            n: self.rows(),
            f: self.f,
            stats,
        }
    }

    /// A copy of the matrix once every row is done (the job stays, e.g. in a cache shared by
    /// several solvers); `None` before.
    pub fn form_factors(&self) -> Option<FormFactors> {
        self.is_done().then(|| FormFactors {
            n: self.rows(),
            f: self.f.clone(),
            stats: self.final_stats(),
        })
    }

    fn final_stats(&self) -> FormFactorStats {
        let mut stats = self.stats.clone();
        if let Some(cube) = &self.cube {
            let h = cube.stats;
            stats.pairs_evaluated = h.targets_drawn;
            stats.pairs_facing_away = h.below_horizon;
            stats.pairs_coplanar = h.edge_on;
            stats.hemicube = Some(h);
        }
        stats
    }

    /// Row `i`: `F_ij` for every `j`.
    fn row(&mut self, i: usize) {
        let n = self.rows();
        let (scene, occ, stats) = (&self.scene, &self.occ, &mut self.stats);
        let ei = &self.elements.elements[i];
        let out = &mut self.f[i * n..(i + 1) * n];
        match self.method {
            Method::Hemicube { hemicubes, .. } => {
                if let Some(cube) = &mut self.cube {
                    let row = hemicube::row(&ei.patch, &self.patches, Some(i), hemicubes, cube);
                    out.copy_from_slice(&row);
                }
            }
            Method::Analytic { points, visibility } => {
                let xs = analytic::quadrature_points(&ei.patch, points as usize);
                let ni = ei.patch.normal();
                for (j, (ej, out_j)) in self.elements.elements.iter().zip(out).enumerate() {
                    if i == j || !worth_evaluating(ei, ej, stats) {
                        continue;
                    }
                    let ys = if occ.none() {
                        stats.visibility_skipped_pairs += 1;
                        Vec::new()
                    } else {
                        analytic::quadrature_points(&ej.patch, visibility as usize)
                    };
                    let mut fij = 0.0;
                    for &(x, w) in &xs {
                        stats.point_evaluations += 1;
                        let fx = analytic::point_to_patch(x, ni, &ej.patch);
                        if fx == 0.0 {
                            continue;
                        }
                        let mut vis = 1.0;
                        if !ys.is_empty() {
                            vis = 0.0;
                            for &(y, wy) in &ys {
                                stats.visibility_rays += 1;
                                if !segment_blocked(
                                    scene,
                                    occ,
                                    x,
                                    y,
                                    (ei.source, ej.source),
                                    &mut stats.visibility_tests,
                                ) {
                                    vis += wy;
                                }
                            }
                        }
                        fij += w * fx * vis;
                    }
                    *out_j = fij;
                }
            }
            Method::MonteCarlo { samples, seed } => {
                for (j, (ej, out_j)) in self.elements.elements.iter().zip(out).enumerate() {
                    if i == j || !worth_evaluating(ei, ej, stats) {
                        continue;
                    }
                    if occ.none() {
                        stats.visibility_skipped_pairs += 1;
                    }
                    // One stream per pair: a pair's estimate does not depend on the others.
                    let mut rng = Rng::with_stream(seed, (i * n + j) as u64);
                    let e = monte_carlo::estimate(
                        &ei.patch,
                        &ej.patch,
                        samples,
                        monte_carlo::Estimator::PointPolygon,
                        &mut rng,
                        Some((scene, occ, (ei.source, ej.source))),
                    );
                    stats.point_evaluations += samples as u64;
                    stats.visibility_tests += e.visibility_tests;
                    *out_j = e.form_factor;
                }
            }
        }
    }
}
