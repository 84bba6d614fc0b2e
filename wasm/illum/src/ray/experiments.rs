//! The error-against-run-time experiments of the ray module.
//!
//! `patch-tolerance`: the teapot's Bézier patches intersected by Newton's method at a ladder of
//! tolerances, against a tightly converged reference (tolerance 10⁻¹⁴ of the patch size, the
//! f64 rounding floor); the error is in the ray parameter `t` over a grid of rays aimed at the
//! teapot's body, away from the silhouette where hit or miss could flip.

use super::hit::Intersect;
use super::patch::{PatchSettings, PatchSurface};
use super::ray::Ray64;
use crate::error::Error;
use crate::measure::{Experiment, Metric, Values};
use glam::DVec3;

pub const PATCH_TOLERANCE: &str = "patch-tolerance";
/// The tolerances measured, loosest (cheapest) first.
pub const TOLERANCE_LADDER: [f64; 8] = [1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8];
/// The reference's tolerance.
pub const REFERENCE_TOLERANCE: f64 = 1e-14;
/// Rays per side of the grid.
pub const GRID: usize = 16;
/// The value a ray that misses contributes (every ray of the grid hits the body; a miss would
/// count as an error of `t + 1`).
pub const MISS: f64 = -1.0;

/// Every experiment of the module (with the tracers' of [`super::trace_experiments`]).
pub fn experiments() -> Vec<Experiment> {
    let mut all = vec![patch_tolerance(&PatchSettings::default())];
    all.extend(super::trace_experiments::experiments());
    all
}

/// An experiment by name with the widget's JSON parameters, or `None` for a name that is not
/// this module's. `patch-tolerance` takes [`PatchSettings`]; a `tolerance` given there joins
/// the ladder so the widget's setting has its point on the curve.
pub fn by_name(name: &str, params_json: &str) -> Option<Result<Experiment, Error>> {
    if let Some(e) = super::trace_experiments::by_name(name, params_json) {
        return Some(e);
    }
    (name == PATCH_TOLERANCE).then(|| {
        let s: PatchSettings = serde_json::from_str(params_json)
            .map_err(|e| Error::Invalid(format!("{PATCH_TOLERANCE} parameters: {e}")))?;
        s.validate()?;
        let mut e = patch_tolerance(&s);
        if !e.settings.contains(&s.tolerance) {
            e.settings.push(s.tolerance);
            e.settings.sort_by(|a, b| b.total_cmp(a));
        }
        Ok(e)
    })
}

/// The grid of rays: from (0, −10, 1.4) through the rectangle x ∈ [−1, 1], z ∈ [0.4, 1.9] of the
/// plane y = 0, inside the body's silhouette (radius ≥ 1.4 there).
pub fn teapot_body_rays() -> Vec<Ray64> {
    let eye = DVec3::new(0.0, -10.0, 1.4);
    let mut rays = Vec::with_capacity(GRID * GRID);
    for i in 0..GRID {
        for j in 0..GRID {
            let x = -1.0 + 2.0 * (i as f64 + 0.5) / GRID as f64;
            let z = 0.4 + 1.5 * (j as f64 + 0.5) / GRID as f64;
            if let Ok(r) = Ray64::new(eye, DVec3::new(x, 0.0, z) - eye) {
                rays.push(r);
            }
        }
    }
    rays
}

/// `t` of the nearest teapot hit for each ray, [`MISS`] for a miss.
pub fn teapot_t(surface: &PatchSurface, rays: &[Ray64]) -> Values {
    rays.iter()
        .map(|r| {
            surface
                .intersect(r, 0.0, f64::INFINITY)
                .map_or(MISS, |h| h.t)
        })
        .collect()
}

/// Newton at each tolerance of the ladder (other settings from `base`) against the reference.
pub fn patch_tolerance(base: &PatchSettings) -> Experiment {
    let rays = teapot_body_rays();
    let at = {
        let (base, rays) = (*base, rays.clone());
        move |tolerance: f64, max_iterations: u32| -> Values {
            let s = PatchSettings {
                tolerance,
                max_iterations,
                ..base
            };
            match PatchSurface::teapot(s) {
                Ok(surface) => teapot_t(&surface, &rays),
                Err(_) => Vec::new(),
            }
        }
    };
    let reference = at.clone();
    let max_iterations = base.max_iterations;
    Experiment {
        name: PATCH_TOLERANCE.into(),
        knob: "Newton tolerance (fraction of the patch size)".into(),
        reference: format!(
            "the same {GRID}×{GRID} rays at tolerance {REFERENCE_TOLERANCE:e} with up to 50 \
             Newton steps; RMSE of the ray parameter t"
        ),
        metric: Metric::Rmse,
        settings: TOLERANCE_LADDER.to_vec(),
        compute_reference: Box::new(move || reference(REFERENCE_TOLERANCE, 50)),
        approximate: Box::new(move |tol| at(tol, max_iterations)),
    }
}
