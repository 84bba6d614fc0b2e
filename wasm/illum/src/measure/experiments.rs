//! The registry of experiments that `illum report` runs and the widgets plot.

use super::{shading_compare, Experiment, Metric};
use crate::error::Error;
use crate::image::Rows;
use crate::scene::lambert_sphere::{self, LambertSphere as Params};

/// Every experiment, by stable name.
pub fn all() -> Vec<Experiment> {
    vec![lambert_supersampling(&Params::default())]
        .into_iter()
        .chain(shading_compare::all())
        .chain(crate::radiosity::experiments())
        .chain(crate::ray::experiments())
        .chain(crate::texture::experiments())
        .chain(crate::shading::experiments::experiments())
        .collect()
}

/// Looks an experiment up by name, built with the caller's parameters (a JSON object, as the
/// widget sends its state) where the experiment uses them; an unknown name or bad parameters are
/// an error.
pub fn by_name(name: &str, params_json: &str) -> Result<Experiment, Error> {
    if let Some(e) = crate::ray::experiments::by_name(name, params_json) {
        return e;
    }
    match name {
        LAMBERT_SUPERSAMPLING => Ok(lambert_supersampling(&crate::spec::parse(
            LAMBERT_SUPERSAMPLING,
            params_json,
        )?)),
        _ if crate::texture::experiment_names().contains(&name) => {
            crate::texture::experiment_by_name(name, params_json)
        }
        _ => match shading_compare::parse_name(name) {
            Some((method, mesh)) => shading_compare::with_params(method, mesh, params_json),
            None => all()
                .into_iter()
                .find(|e| e.name == name)
                .ok_or_else(|| Error::Invalid(format!("unknown experiment '{name}'"))),
        },
    }
}

pub const LAMBERT_SUPERSAMPLING: &str = "lambert-supersampling";
/// Side of the small image the supersampling experiment renders.
pub const LAMBERT_SIDE: u32 = 24;
/// Samples per axis of the reference: 8× the ladder's top, so its own error (O(1/n) at the
/// silhouette) stays well under the error of the finest setting measured.
pub const LAMBERT_REFERENCE_SAMPLES: u32 = 128;
/// The ladder of n (n × n samples per pixel).
pub const LAMBERT_LADDER: [u32; 8] = [1, 2, 3, 4, 6, 8, 12, 16];

/// The lambert sphere with n × n supersamples per pixel against the pixel-area average at
/// 128 × 128 samples, RMSE over a 24 × 24 image.
pub fn lambert_supersampling(base: &Params) -> Experiment {
    let render = {
        let base = base.clone();
        move |n: u32| {
            let p = Params {
                samples: n,
                ..base.clone()
            };
            lambert_sphere::render(&p, LAMBERT_SIDE, LAMBERT_SIDE, Rows::all(LAMBERT_SIDE))
                .map(|r| r.channels())
                .unwrap_or_default()
        }
    };
    let reference = render.clone();
    Experiment {
        name: LAMBERT_SUPERSAMPLING.into(),
        knob: "samples per pixel (n×n)".into(),
        reference: format!(
            "pixel-area average with {n}×{n} samples, {LAMBERT_SIDE}×{LAMBERT_SIDE} image",
            n = LAMBERT_REFERENCE_SAMPLES
        ),
        metric: Metric::Rmse,
        settings: LAMBERT_LADDER.iter().map(|&n| (n * n) as f64).collect(),
        compute_reference: Box::new(move || reference(LAMBERT_REFERENCE_SAMPLES)),
        approximate: Box::new(move |spp| render((spp.sqrt().round() as u32).max(1))),
    }
}
