//! Monte Carlo form factors ("numerical integration (Monte Carlo methods)"), seeded through
//! [`crate::sample::Rng`].
//!
//! The estimator we use, [`Estimator::PointPolygon`], samples points `x` uniformly on the source
//! and scores the *exact* point-to-polygon form factor `F_{dA_x→P_j}` there, times a visibility
//! estimate (one shadow ray to a uniform point of the target, only where the scene has
//! occluders). Why this one: every score lies in `[0, 1]` (a point's form factor to anything is
//! at most 1), so the variance is at most ¼ per sample for every geometry — including patches
//! that share an edge, where the kernel `cos φ_i cos φ_j / (π r²)` is unbounded. Without
//! occluders it is unbiased; with them it weighs the visible fraction of the target by area
//! rather than by the kernel, which is exact wherever a source point sees all or none of the
//! target.
//!
//! Beside it, for the lecture's point, the naive [`Estimator::AreaArea`]: points on both patches
//! and the kernel times `A_j`. Unbiased, but near a shared edge `r → 0` makes single scores huge
//! and its variance unbounded (the second moment of the kernel diverges there).

use super::super::patch::Patch;
use super::super::scene::Scene;
use super::super::visibility::{segment_blocked, Occluders};
use super::analytic::point_to_patch;
use crate::error::{check_range, Error};
use crate::sample::Rng;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Which Monte Carlo estimator (see the module comment).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Estimator {
    #[default]
    PointPolygon,
    AreaArea,
}

/// Most samples per estimate.
pub const MAX_SAMPLES: u32 = 100_000_000;

/// A Monte Carlo estimate with its statistics.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Estimate {
    pub form_factor: f64,
    pub samples: u32,
    /// The unbiased sample variance of one score (Welford's running update, so no catastrophic
    /// cancellation of `E[x²] − E[x]²`).
    pub sample_variance: f64,
    /// `√(variance / samples)`.
    pub standard_error: f64,
    /// The largest single score: ≤ 1 for the point-polygon estimator.
    pub max_score: f64,
    pub visibility_tests: u64,
}

/// Occlusion for an estimate: the scene, its occluders and the scene patches of source and target
/// (left out of the tests).
pub type Occlusion<'a> = (&'a Scene, &'a Occluders, (usize, usize));

/// `F` from `from` to `to` with `samples` samples (1 ..= 10⁸) of `estimator`, drawn from `rng`.
/// Patches are not validated here (the matrix calls this per pair); a degenerate patch gives 0.
pub fn estimate(
    from: &Patch,
    to: &Patch,
    samples: u32,
    estimator: Estimator,
    rng: &mut Rng,
    occlusion: Option<Occlusion>,
) -> Estimate {
    let samples = samples.max(1);
    let (ni, nj) = (from.normal(), to.normal());
    let (mut mean, mut m2, mut max_score) = (0.0f64, 0.0f64, 0.0f64);
    let mut tests = 0u64;
    let area_j = to.area();
    for k in 0..samples {
        let x = from.sample(rng.next_f64(), rng.next_f64());
        let score = match estimator {
            Estimator::PointPolygon => {
                let f = point_to_patch(x, ni, to);
                let visible = match occlusion {
                    Some((scene, occ, ignore)) if f > 0.0 && !occ.none() => {
                        let y = to.sample(rng.next_f64(), rng.next_f64());
                        !segment_blocked(scene, occ, x, y, ignore, &mut tests)
                    }
                    _ => true,
                };
                if visible {
                    f
                } else {
                    0.0
                }
            }
            Estimator::AreaArea => {
                let y = to.sample(rng.next_f64(), rng.next_f64());
                let d = y - x;
                let r2 = d.length_squared();
                let (ci, cj) = (ni.dot(d), -nj.dot(d));
                if ci <= 0.0 || cj <= 0.0 || r2.is_nan() || r2 <= 0.0 {
                    0.0
                } else {
                    let visible = match occlusion {
                        Some((scene, occ, ignore)) if !occ.none() => {
                            !segment_blocked(scene, occ, x, y, ignore, &mut tests)
                        }
                        _ => true,
                    };
                    // cos φ_i cos φ_j / (π r²) with the cosines' 1/r folded in: ci·cj / r⁴.
                    if visible {
                        ci * cj / (PI * r2 * r2) * area_j
                    } else {
                        0.0
                    }
                }
            }
        };
        let score = if score.is_finite() { score } else { 0.0 };
        max_score = max_score.max(score);
        let delta = score - mean;
        mean += delta / (k + 1) as f64;
        m2 += delta * (score - mean);
    }
    let var = if samples > 1 {
        m2 / (samples - 1) as f64
    } else {
        0.0
    };
    Estimate {
        form_factor: mean.max(0.0),
        samples,
        sample_variance: var,
        standard_error: (var / samples as f64).sqrt(),
        max_score,
        visibility_tests: tests,
    }
}

/// `F` between two patches alone (the CLI's `--method montecarlo`): validated patches, seeded
/// generator.
pub fn patch_to_patch(
    from: &Patch,
    to: &Patch,
    samples: u32,
    seed: u64,
    estimator: Estimator,
) -> Result<Estimate, Error> {
    from.validate("from")?;
    to.validate("to")?;
    check_range("samples", samples as f64, 1.0, MAX_SAMPLES as f64)?;
    Ok(estimate(
        from,
        to,
        samples,
        estimator,
        &mut Rng::new(seed),
        None,
    ))
}
