//! The data of the `sphere-precision` widget (both "Ray-Sphere Intersection" slides): the naive
//! and the stable intersection in f32 as a sphere moves away, each against an f64 reference on
//! the same f32-rounded inputs (f64 carries 29 more bits than the f32 result can show).
//!
//! At each distance `D` a bundle of rays leaves the origin towards a sphere of radius `r`
//! centred `D` away, their impact parameters spread uniformly over a disc of radius `1.25·r`, so
//! about a third miss. For each method the curve reports how many rays get the verdict (hit or
//! miss) wrong and the largest and RMS relative error of the near root `t` over the rays both
//! the method and the reference hit, leaving out the grazing band where the reference
//! discriminant is within rounding of zero (`|Δ| ≤ 16·ε_f32·D·r`), in which the verdict is a
//! matter of the inputs' last bits.

use super::ray::Ray;
use super::sphere::{roots, Method};
use crate::error::{check_range, Error};
use crate::sample::Rng;
use glam::{DVec3, Vec3};
use serde::{Deserialize, Serialize};

/// The widget's knobs; `{}` is the default curve.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct PrecisionParams {
    /// The sphere's radius `r`, in `[10⁻³, 10³]`.
    pub radius: f64,
    /// The distances `D` from the ray origin to the centre, each in `[2r, 10⁸]`, at most 64.
    pub distances: Vec<f64>,
    /// Rays per distance, `[1, 100000]`.
    pub rays: u32,
    pub seed: u64,
}

impl Default for PrecisionParams {
    fn default() -> Self {
        PrecisionParams {
            radius: 1.0,
            distances: (0..=12).map(|k| 10f64.powf(1.0 + k as f64 / 3.0)).collect(),
            rays: 512,
            seed: 1,
        }
    }
}

/// One method's errors at one distance.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ts_rs::TS)]
pub struct MethodError {
    /// Rays whose hit-or-miss verdict differs from the reference (outside the grazing band).
    pub wrong_verdicts: u32,
    /// Largest `|t − t_ref| / t_ref` of the near root over the rays both hit.
    pub max_relative_error: f64,
    /// The RMS of the same.
    pub rms_relative_error: f64,
}

/// The curve's point at one distance.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ts_rs::TS)]
pub struct PrecisionPoint {
    pub distance: f64,
    /// Rays outside the grazing band (the ones counted).
    pub rays: u32,
    pub naive: MethodError,
    pub stable: MethodError,
}

/// The curve, one point per distance. Out-of-range parameters are errors naming the field.
pub fn precision_curve(p: &PrecisionParams) -> Result<Vec<PrecisionPoint>, Error> {
    check_range("radius", p.radius, 1e-3, 1e3)?;
    check_range("rays", p.rays as f64, 1.0, 1e5)?;
    if p.distances.is_empty() || p.distances.len() > 64 {
        return Err(Error::param("distances", "need between 1 and 64 distances"));
    }
    for (k, &d) in p.distances.iter().enumerate() {
        check_range(&format!("distances[{k}]"), d, 2.0 * p.radius, 1e8)?;
    }
    let mut rng = Rng::new(p.seed);
    // A fixed, non-axis direction towards the centre, so no coordinate is trivially exact.
    let axis = DVec3::new(0.3, -0.5, 0.8).normalize();
    let (e1, e2) = axis.any_orthonormal_pair();
    Ok(p.distances
        .iter()
        .map(|&distance| {
            let center = (axis * distance).as_vec3();
            let r = p.radius as f32;
            let band = 16.0 * f32::EPSILON as f64 * distance * p.radius;
            let mut acc = [Acc::default(), Acc::default()];
            let mut counted = 0;
            for _ in 0..p.rays {
                let b = 1.25 * p.radius * rng.next_f64().sqrt();
                let phi = std::f64::consts::TAU * rng.next_f64();
                let target = axis * distance + (e1 * phi.cos() + e2 * phi.sin()) * b;
                let Ok(ray) = Ray::new(Vec3::ZERO, target.as_vec3()) else {
                    continue;
                };
                // The reference: the same f32 values, solved in f64.
                let reference = roots(center.as_dvec3(), r as f64, &ray.to_f64(), Method::Stable);
                if reference.discriminant.abs() <= band {
                    continue;
                }
                counted += 1;
                for (a, m) in acc.iter_mut().zip([Method::Naive, Method::Stable]) {
                    let got = roots(center, r, &ray, m).t;
                    match (got, reference.t) {
                        (Some(t), Some(tr)) => a.add((t[0] as f64 - tr[0]).abs() / tr[0].abs()),
                        (None, None) => {}
                        _ => a.wrong += 1,
                    }
                }
            }
            let [naive, stable] = acc.map(|a| a.finish());
            PrecisionPoint {
                distance,
                rays: counted,
                naive,
                stable,
            }
        })
        .collect())
}

#[derive(Default, Clone, Copy)]
struct Acc {
    wrong: u32,
    max: f64,
    sum_sq: f64,
    n: u32,
}

impl Acc {
    fn add(&mut self, e: f64) {
        self.max = self.max.max(e);
        self.sum_sq += e * e;
        self.n += 1;
    }

    fn finish(self) -> MethodError {
        MethodError {
            wrong_verdicts: self.wrong,
            max_relative_error: self.max,
            rms_relative_error: if self.n > 0 {
                (self.sum_sq / self.n as f64).sqrt()
            } else {
                0.0
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parameters_are_checked_by_name() {
        let bad = |p: PrecisionParams| precision_curve(&p).unwrap_err().to_string();
        let d = PrecisionParams::default();
        assert!(bad(PrecisionParams {
            radius: 0.0,
            ..d.clone()
        })
        .starts_with("radius"));
        assert!(bad(PrecisionParams {
            distances: vec![],
            ..d.clone()
        })
        .starts_with("distances"));
        assert!(bad(PrecisionParams {
            distances: vec![1.0],
            ..d.clone()
        })
        .starts_with("distances[0]"));
        assert!(bad(PrecisionParams { rays: 0, ..d }).starts_with("rays"));
        let p: PrecisionParams = serde_json::from_str(r#"{"rays": 10}"#).unwrap();
        assert_eq!(p.radius, 1.0);
        assert!(serde_json::from_str::<PrecisionParams>(r#"{"ray": 10}"#).is_err());
    }
}
