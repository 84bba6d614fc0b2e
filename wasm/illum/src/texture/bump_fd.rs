//! "Bump Mapping Representation": the bump map is a raster, so `b_u` and `b_v` are finite
//! differences one texel apart, and the texel size is the step. Against a height field whose
//! derivatives are known exactly, `b(u, v) = A·sin(2πk·u)·sin(2πk·v)`, the error of the raster's
//! differences falls with the step — linearly for the slide's forward difference, with its
//! square for the central one — until the f32 texels' rounding takes over. The experiments
//! `bump-fd-forward` and `bump-fd-central` measure it over the texel counts of
//! [`TEXEL_LADDER`].

use super::bump::{BumpMap, Scheme};
use super::texels::{Texture, Wrap};
use crate::error::{check_range, Error};
use crate::measure::{Experiment, Metric, Values};
use glam::Vec2;
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;

/// The height field `b(u, v) = A·sin(2πk·u)·sin(2πk·v)` over the unit square (periodic).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct WaveField {
    pub amplitude: f64,
    pub cycles: u32,
}

impl Default for WaveField {
    fn default() -> Self {
        WaveField {
            amplitude: 0.05,
            cycles: 2,
        }
    }
}

/// Largest `k` offered: the coarsest raster of the ladder (8 texels) still has more than two
/// texels per period, so the differences do not alias.
pub const MAX_CYCLES: u32 = 3;
/// Texels per side of the rasters measured (the step is one texel, `Δu = 1/N`).
pub const TEXEL_LADDER: [u32; 7] = [8, 16, 32, 64, 128, 256, 512];

impl WaveField {
    pub fn check(&self) -> Result<(), Error> {
        check_range("amplitude", self.amplitude, -1.0, 1.0)?;
        if !(1..=MAX_CYCLES).contains(&self.cycles) {
            return Err(Error::param(
                "cycles",
                format!(
                    "must be an integer in [1, {MAX_CYCLES}], got {}",
                    self.cycles
                ),
            ));
        }
        Ok(())
    }

    fn omega(&self) -> f64 {
        TAU * self.cycles as f64
    }

    pub fn height(&self, u: f64, v: f64) -> f64 {
        let w = self.omega();
        self.amplitude * (w * u).sin() * (w * v).sin()
    }

    /// The exact `(∂b/∂u, ∂b/∂v)`.
    pub fn gradient(&self, u: f64, v: f64) -> (f64, f64) {
        let w = self.omega();
        let a = self.amplitude * w;
        (
            a * (w * u).cos() * (w * v).sin(),
            a * (w * u).sin() * (w * v).cos(),
        )
    }

    /// The field stored as an `n × n` raster (f32 texels, texel `(i, j)` holding `b` at its
    /// centre `((i + ½)/n, (j + ½)/n)`), repeating: the bump map the renderer would read.
    pub fn raster(&self, n: u32) -> Result<BumpMap, Error> {
        self.check()?;
        let c = |i: u32| (i as f64 + 0.5) / n as f64;
        let t = Texture::from_fn(n, n, |i, j| self.height(c(i), c(j)) as f32)?;
        BumpMap::new(t, 1.0, Wrap::Repeat)
    }
}

/// The centre of texel `i` of `n`, as the raster's lookups see it.
pub fn texel_centre(i: u32, n: u32) -> f32 {
    (i as f32 + 0.5) / n as f32
}

/// The errors of the raster's differences at every texel centre: `b_u` minus the exact
/// derivative for every texel (row by row), then the same for `b_v`.
pub fn errors(field: &WaveField, map: &BumpMap, scheme: Scheme) -> Values {
    let n = map.texture().width();
    let mut du = Vec::with_capacity((n * n) as usize);
    let mut dv = Vec::with_capacity((n * n) as usize);
    for j in 0..n {
        for i in 0..n {
            let uv = Vec2::new(texel_centre(i, n), texel_centre(j, n));
            let d = map.differences_by(uv, scheme);
            let (gu, gv) = field.gradient(uv.x as f64, uv.y as f64);
            du.push(d.b_u as f64 - gu);
            dv.push(d.b_v as f64 - gv);
        }
    }
    du.extend(dv);
    du
}

pub fn experiment_name(scheme: Scheme) -> &'static str {
    match scheme {
        Scheme::Forward => "bump-fd-forward",
        Scheme::Central => "bump-fd-central",
    }
}

pub const EXPERIMENT_NAMES: [&str; 2] = ["bump-fd-forward", "bump-fd-central"];

/// The scheme of an experiment name of [`EXPERIMENT_NAMES`].
pub fn parse_experiment_name(name: &str) -> Option<Scheme> {
    match name {
        "bump-fd-forward" => Some(Scheme::Forward),
        "bump-fd-central" => Some(Scheme::Central),
        _ => None,
    }
}

/// The experiment: RMSE of the raster's `b_u`, `b_v` against the exact derivatives at every
/// texel centre, by texels per side; the time is rasterizing the field and taking the
/// differences. The reference moves with the setting (the texel centres do), so each point
/// carries its own differences (an empty reference, see [`Metric::error`]).
pub fn experiment(field: WaveField, scheme: Scheme) -> Experiment {
    let label = match scheme {
        Scheme::Forward => "forward (b(u+Δu) − b(u))/Δu",
        Scheme::Central => "central (b(u+Δu) − b(u−Δu))/2Δu",
    };
    Experiment {
        name: experiment_name(scheme).into(),
        knob: "texels per side N (step Δu = 1/N)".into(),
        reference: format!(
            "the exact derivatives of b = A·sin(2πk·u)·sin(2πk·v) (A = {}, k = {}) at every \
             texel centre; differences {label}",
            field.amplitude, field.cycles
        ),
        metric: Metric::Rmse,
        settings: TEXEL_LADDER.iter().map(|&n| n as f64).collect(),
        compute_reference: Box::new(Vec::new),
        approximate: Box::new(move |n| {
            let n = n.round().clamp(2.0, 4096.0) as u32;
            match field.raster(n) {
                Ok(map) => errors(&field, &map, scheme),
                Err(_) => Vec::new(),
            }
        }),
    }
}

/// The experiment from the widget's JSON parameters (a [`WaveField`]).
pub fn experiment_from_json(scheme: Scheme, params_json: &str) -> Result<Experiment, Error> {
    let field: WaveField = serde_json::from_str(params_json)
        .map_err(|e| Error::Invalid(format!("{}: {e}", experiment_name(scheme))))?;
    field.check()?;
    Ok(experiment(field, scheme))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::measure::metrics::Metric;

    /// The closed forms of the RMSE over the texel centres (k < n/2): the forward difference of
    /// `A sin(ωu)` is `A·c·cos(ω(u + Δ/2))` with `c = 2 sin(ωΔ/2)/Δ`, the central one
    /// `A·(sin(ωΔ)/Δ)·cos(ωu)`; the mean of cos² over the centres of whole periods is ½, and
    /// the other factor `sin(ωv)` contributes another ½.
    fn closed_form(field: &WaveField, n: u32, scheme: Scheme) -> f64 {
        let (a, w, d) = (field.amplitude, field.omega(), 1.0 / n as f64);
        match scheme {
            Scheme::Forward => {
                let (c, phi) = (2.0 * (w * d / 2.0).sin() / d, w * d / 2.0);
                0.5 * a * (c * c + w * w - 2.0 * c * w * phi.cos()).sqrt()
            }
            Scheme::Central => 0.5 * a * ((w * d).sin() / d - w).abs(),
        }
    }

    #[test]
    fn raster_differences_against_the_closed_form() {
        for cycles in 1..=MAX_CYCLES {
            let field = WaveField {
                amplitude: 0.05,
                cycles,
            };
            for scheme in [Scheme::Forward, Scheme::Central] {
                for n in [8u32, 16, 32, 64, 128] {
                    let map = field.raster(n).unwrap();
                    let e = Metric::Rmse.error(&errors(&field, &map, scheme), &[]);
                    let want = closed_form(&field, n, scheme);
                    // f32 texels and coordinates: a floor of about 1e-6 under the truncation.
                    assert!(
                        (e - want).abs() < 1e-3 * want + 2e-6,
                        "k={cycles} {scheme:?} n={n}: {e} vs {want}"
                    );
                }
            }
        }
    }

    #[test]
    fn the_orders_of_the_two_schemes() {
        let field = WaveField::default();
        let e = |n, s| Metric::Rmse.error(&errors(&field, &field.raster(n).unwrap(), s), &[]);
        let forward = e(32, Scheme::Forward) / e(64, Scheme::Forward);
        let central = e(32, Scheme::Central) / e(64, Scheme::Central);
        assert!((forward - 2.0).abs() < 0.1, "{forward}");
        assert!((central - 4.0).abs() < 0.1, "{central}");
    }

    #[test]
    fn bad_fields_are_refused() {
        let bad = WaveField {
            amplitude: 0.1,
            cycles: 0,
        };
        assert!(bad.raster(16).is_err());
        assert!(experiment_from_json(Scheme::Forward, r#"{"cycles": 9}"#).is_err());
        assert!(experiment_from_json(Scheme::Forward, r#"{"cycles": 2}"#).is_ok());
        let flat = WaveField {
            amplitude: 0.0,
            cycles: 1,
        };
        let map = flat.raster(8).unwrap();
        assert!(errors(&flat, &map, Scheme::Forward)
            .iter()
            .all(|e| *e == 0.0));
    }
}
