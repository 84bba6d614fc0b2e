//! Light sources (slides "Light Sources" and "Other Aspects"): directional light, whose rays are
//! parallel; the point light source with intensity attenuation by distance,
//! `f(d) = min(1, 1/(a₀ + a₁·d + a₂·d²))`; Warn's spotlight, `I_l · cos^p γ` inside a cone around
//! its axis; and the distributed ("area") light source — a rectangle, the window of the slide,
//! sampled as many small point lights, which is what makes shadows soft. Directions point from
//! the surface towards the light.

use crate::sample::Rng;
use crate::shading::colour::Rgb;
use crate::shading::real::{Real, Vector};
use crate::spec::{colour, direction, field, integer, number, point, Kind, Variant};
use serde::{Deserialize, Serialize};

/// Largest accepted light or ambient intensity (several times "full white", so over-exposure
/// can be shown).
pub const MAX_INTENSITY: f64 = 16.0;
/// Largest accepted |coordinate| of a light position or direction.
pub const MAX_COORDINATE: f64 = 1e6;
/// Largest accepted number of samples per side of an area light (n × n samples).
pub const MAX_AREA_SAMPLES: u32 = 32;

/// The coefficients `[a₀, a₁, a₂]` of distance attenuation `f(d) = min(1, 1/(a₀ + a₁·d + a₂·d²))`;
/// `[1, 0, 0]` (the default) is no attenuation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ts_rs::TS)]
pub struct Attenuation(pub [f64; 3]);

impl Default for Attenuation {
    fn default() -> Self {
        Attenuation([1.0, 0.0, 0.0])
    }
}

impl Attenuation {
    /// `f(d)`. With non-negative coefficients the denominator only vanishes when `a₀ = 0` and
    /// `d = 0` (a light on the surface, or no attenuation at all): then `f = 1`, the limit of the
    /// `min`. A negative or non-finite `d` counts as 0.
    pub fn factor<S: Real>(a: [S; 3], d: S) -> S {
        let d = if d > S::ZERO { d } else { S::ZERO };
        let q = a[0] + a[1] * d + a[2] * d * d;
        if q > S::ONE {
            S::ONE / q
        } else {
            S::ONE
        }
    }
}

/// How an area light places its samples.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, ts_rs::TS)]
#[serde(rename_all = "snake_case")]
pub enum Sampling {
    /// One random point in each cell of an n × n grid over the rectangle (jittered strata).
    #[default]
    Stratified,
    /// n² points uniformly at random over the rectangle.
    Random,
    /// The centre of each cell (deterministic, for step-by-step views).
    Regular,
}

fn one() -> Rgb {
    Rgb::grey(1.0)
}
fn spot_exponent() -> f64 {
    10.0
}
fn spot_cutoff() -> f64 {
    30.0
}
fn area_samples() -> u32 {
    4
}

/// A light of the scene description; `intensity` is `I_l` (grey or RGB).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum Light {
    /// Parallel light from `direction` (any non-zero length).
    Directional {
        direction: [f64; 3],
        #[serde(default = "one")]
        intensity: Rgb,
    },
    /// Light from one point, equally in every direction, weakening with distance.
    Point {
        position: [f64; 3],
        #[serde(default = "one")]
        intensity: Rgb,
        #[serde(default)]
        attenuation: Attenuation,
    },
    /// Warn's spotlight at `position` shining along `direction`: `I_l · cos^p γ`, γ the angle
    /// between the axis and the direction to the lit point, and nothing beyond `cutoff_deg`.
    Spot {
        position: [f64; 3],
        direction: [f64; 3],
        #[serde(default = "one")]
        intensity: Rgb,
        /// Warn's exponent p: large for a tight beam.
        #[serde(default = "spot_exponent")]
        exponent: f64,
        /// Half-angle of the cone in degrees.
        #[serde(default = "spot_cutoff")]
        cutoff_deg: f64,
        #[serde(default)]
        attenuation: Attenuation,
    },
    /// A rectangle `corner + a·u + b·v` (a, b ∈ [0, 1]) emitting to the side `u × v` points to,
    /// `intensity` in all, as `samples × samples` small point lights whose light leaves the
    /// rectangle by Lambert's cosine.
    Area {
        corner: [f64; 3],
        u: [f64; 3],
        v: [f64; 3],
        #[serde(default = "one")]
        intensity: Rgb,
        #[serde(default = "area_samples")]
        samples: u32,
        #[serde(default)]
        sampling: Sampling,
    },
}

impl Light {
    /// The spec of a light's JSON form.
    pub fn spec() -> Kind {
        let intensity = || field("intensity", colour(0.0, MAX_INTENSITY));
        let attenuation = || {
            field(
                "attenuation",
                Kind::Vector {
                    len: 3,
                    min: 0.0,
                    max: 1e6,
                    nonzero: false,
                },
            )
        };
        let variant = |name: &str, fields| Variant {
            name: name.into(),
            fields,
        };
        Kind::Tagged {
            tag: "type".into(),
            variants: vec![
                variant(
                    "directional",
                    vec![field("direction", direction(MAX_COORDINATE)), intensity()],
                ),
                variant(
                    "point",
                    vec![
                        field("position", point(MAX_COORDINATE)),
                        intensity(),
                        attenuation(),
                    ],
                ),
                variant(
                    "spot",
                    vec![
                        field("position", point(MAX_COORDINATE)),
                        field("direction", direction(MAX_COORDINATE)),
                        intensity(),
                        field("exponent", number(0.0, 1e4)),
                        field("cutoff_deg", number(0.0, 90.0)),
                        attenuation(),
                    ],
                ),
                variant(
                    "area",
                    vec![
                        field("corner", point(MAX_COORDINATE)),
                        field("u", direction(MAX_COORDINATE)),
                        field("v", direction(MAX_COORDINATE)),
                        intensity(),
                        field("samples", integer(1, MAX_AREA_SAMPLES as u64)),
                        field(
                            "sampling",
                            crate::spec::choice(&["stratified", "random", "regular"]),
                        ),
                    ],
                ),
            ],
        }
    }

    /// Rules beyond single fields; `path` names the light (`lights[2]`).
    pub fn check(&self, path: &str) -> Result<(), crate::Error> {
        if let Light::Area { u, v, .. } = self {
            let n = glam::DVec3::from(*u).cross(glam::DVec3::from(*v));
            if n.length_squared() == 0.0 || !n.is_finite() {
                return Err(crate::Error::param(
                    format!("{path}.v"),
                    "must not be parallel to u (the rectangle has no area)",
                ));
            }
        }
        Ok(())
    }

    pub fn intensity(&self) -> Rgb {
        match *self {
            Light::Directional { intensity, .. }
            | Light::Point { intensity, .. }
            | Light::Spot { intensity, .. }
            | Light::Area { intensity, .. } => intensity,
        }
    }

    /// Where the light is (none for a directional light): the position, or the area light's
    /// centre.
    pub fn position(&self) -> Option<[f64; 3]> {
        match *self {
            Light::Directional { .. } => None,
            Light::Point { position, .. } | Light::Spot { position, .. } => Some(position),
            Light::Area { corner, u, v, .. } => {
                Some(std::array::from_fn(|i| corner[i] + 0.5 * (u[i] + v[i])))
            }
        }
    }

    /// The light prepared for one precision: directions normalised, angles turned into cosines,
    /// once per frame.
    pub fn at<V: Vector>(&self) -> LightAt<V> {
        let s = <V::S as Real>::from_f64;
        let att = |a: Attenuation| a.0.map(s);
        match *self {
            Light::Directional {
                direction,
                intensity,
            } => LightAt::Directional {
                l: V::from_f64s(direction).normalize_or_zero(),
                intensity: V::from_f64s(intensity.0),
            },
            Light::Point {
                position,
                intensity,
                attenuation,
            } => LightAt::Point {
                position: V::from_f64s(position),
                intensity: V::from_f64s(intensity.0),
                attenuation: att(attenuation),
            },
            Light::Spot {
                position,
                direction,
                intensity,
                exponent,
                cutoff_deg,
                attenuation,
            } => LightAt::Spot {
                position: V::from_f64s(position),
                axis: V::from_f64s(direction).normalize_or_zero(),
                intensity: V::from_f64s(intensity.0),
                exponent: s(exponent),
                cos_cutoff: s(cutoff_deg.clamp(0.0, 90.0).to_radians().cos()),
                attenuation: att(attenuation),
            },
            Light::Area {
                corner,
                u,
                v,
                intensity,
                samples,
                sampling,
            } => {
                let n = samples.clamp(1, MAX_AREA_SAMPLES);
                let (u, v) = (glam::DVec3::from(u), glam::DVec3::from(v));
                LightAt::Area {
                    corner: V::from_f64s(corner),
                    u: V::from_f64s(u.to_array()),
                    v: V::from_f64s(v.to_array()),
                    normal: V::from_f64s(u.cross(v).normalize_or_zero().to_array()),
                    intensity: V::from_f64s(intensity.scale(1.0 / (n * n) as f64).0),
                    n,
                    sampling,
                }
            }
        }
    }
}

/// A light in a renderer's precision.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LightAt<V: Vector> {
    Directional {
        l: V,
        intensity: V,
    },
    Point {
        position: V,
        intensity: V,
        attenuation: [V::S; 3],
    },
    Spot {
        position: V,
        axis: V,
        intensity: V,
        exponent: V::S,
        cos_cutoff: V::S,
        attenuation: [V::S; 3],
    },
    Area {
        corner: V,
        u: V,
        v: V,
        normal: V,
        /// The intensity of one of the `n × n` samples.
        intensity: V,
        n: u32,
        sampling: Sampling,
    },
}

/// Light arriving at a point from one light (or one sample of an area light): the unit direction
/// `L` towards it, the intensity `I_l` that arrives, and the distance to it (infinite for a
/// directional light) — how far a shadow feeler has to look.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Incident<V: Vector> {
    pub l: V,
    pub intensity: V,
    pub distance: V::S,
}

impl<V: Vector> LightAt<V> {
    /// How many samples the light is made of (n² for an area light, else 1).
    pub fn samples(&self) -> u32 {
        match self {
            LightAt::Area { n, .. } => n * n,
            _ => 1,
        }
    }

    /// The four corners of an area light.
    pub fn corners(&self) -> Option<[V; 4]> {
        match *self {
            LightAt::Area { corner, u, v, .. } => {
                Some([corner, corner + u, corner + u + v, corner + v])
            }
            _ => None,
        }
    }

    /// Sample `k` of the light (`0 ≤ k < samples()`) seen from surface point `p`, or `None` where
    /// no light arrives: a point or spot light at `p` itself (no direction), a point outside the
    /// spotlight's cone, behind the area light's emitting side. `rng` jitters stratified and
    /// random area samples; without one (the rasterizer, which casts no shadows and so has no
    /// noise to average) they sit at the cell centres.
    #[inline(always)]
    pub fn incident(&self, p: V, k: u32, rng: Option<&mut Rng>) -> Option<Incident<V>> {
        // The directional light, the rasterizer's usual one, inline in the per-pixel loop; the
        // others (a square root, attenuation, a cone, area samples) behind one call.
        if let LightAt::Directional { l, intensity } = *self {
            return Some(Incident {
                l,
                intensity,
                distance: V::S::from_f64(f64::INFINITY),
            });
        }
        self.incident_positioned(p, k, rng)
    }

    #[inline(never)]
    fn incident_positioned(&self, p: V, k: u32, rng: Option<&mut Rng>) -> Option<Incident<V>> {
        let toward = |position: V| {
            let d = position - p;
            let len2 = d.length_squared();
            let len = len2.sqrt();
            (len > V::S::ZERO && len.is_finite()).then(|| (d * (V::S::ONE / len), len))
        };
        match *self {
            LightAt::Directional { l, intensity } => Some(Incident {
                l,
                intensity,
                distance: V::S::from_f64(f64::INFINITY),
            }),
            LightAt::Point {
                position,
                intensity,
                attenuation,
            } => {
                let (l, d) = toward(position)?;
                Some(Incident {
                    l,
                    intensity: intensity * Attenuation::factor(attenuation, d),
                    distance: d,
                })
            }
            LightAt::Spot {
                position,
                axis,
                intensity,
                exponent,
                cos_cutoff,
                attenuation,
            } => {
                let (l, d) = toward(position)?;
                // γ is the angle between the axis and the direction from the light to p (−L).
                let cos_gamma = -l.dot(axis);
                if cos_gamma < cos_cutoff || cos_gamma <= V::S::ZERO {
                    return None;
                }
                let warn = cos_gamma.powf(exponent);
                Some(Incident {
                    l,
                    intensity: intensity * (warn * Attenuation::factor(attenuation, d)),
                    distance: d,
                })
            }
            LightAt::Area {
                corner,
                u,
                v,
                normal,
                intensity,
                n,
                sampling,
            } => {
                let (i, j) = (k % n, k / n);
                let cell = |c: u32, xi: f64| V::S::from_f64((c as f64 + xi) / n as f64);
                let (a, b) = match (sampling, rng) {
                    (Sampling::Stratified, Some(r)) => {
                        (cell(i, r.next_f64()), cell(j, r.next_f64()))
                    }
                    (Sampling::Random, Some(r)) => {
                        (V::S::from_f64(r.next_f64()), V::S::from_f64(r.next_f64()))
                    }
                    _ => (cell(i, 0.5), cell(j, 0.5)),
                };
                let (l, d) = toward(corner + u * a + v * b)?;
                // Lambert's cosine where the light leaves the rectangle; none from its back.
                let cos_out = -l.dot(normal);
                if cos_out <= V::S::ZERO {
                    return None;
                }
                Some(Incident {
                    l,
                    intensity: intensity * cos_out,
                    distance: d,
                })
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec3;

    fn at(l: Light) -> LightAt<DVec3> {
        l.at()
    }

    #[test]
    fn attenuation_by_hand() {
        assert!((Attenuation::factor([1.0, 0.5, 0.25], 2.0f64) - 1.0 / 3.0).abs() < 1e-15);
        assert_eq!(Attenuation::factor([0.5, 0.0, 0.0], 3.0f64), 1.0);
        assert_eq!(Attenuation::factor([0.0, 0.0, 1.0], 0.0f64), 1.0);
        assert_eq!(Attenuation::factor([0.0, 0.0, 1.0], -5.0f64), 1.0);
        assert!((Attenuation::factor([0.0, 0.0, 1.0], 4.0f64) - 1.0 / 16.0).abs() < 1e-15);
    }

    #[test]
    fn warn_spotlight_by_hand() {
        let spot = at(Light::Spot {
            position: [0.0, 0.0, 5.0],
            direction: [0.0, 0.0, -1.0],
            intensity: Rgb::grey(2.0),
            exponent: 2.0,
            cutoff_deg: 30.0,
            attenuation: Attenuation::default(),
        });
        let on_axis = spot.incident(DVec3::ZERO, 0, None).unwrap();
        assert!((on_axis.intensity.x - 2.0).abs() < 1e-15);
        assert!((on_axis.l - DVec3::Z).length() < 1e-15);
        assert!((on_axis.distance - 5.0).abs() < 1e-15);
        let g = 20f64.to_radians();
        let p = DVec3::new(5.0 * g.tan(), 0.0, 0.0);
        let i = spot.incident(p, 0, None).unwrap().intensity.x;
        assert!((i - 2.0 * g.cos().powi(2)).abs() < 1e-12, "{i}");
        let outside = DVec3::new(5.0 * 40f64.to_radians().tan(), 0.0, 0.0);
        assert!(spot.incident(outside, 0, None).is_none());
        // At the light itself there is no direction.
        assert!(spot.incident(DVec3::new(0.0, 0.0, 5.0), 0, None).is_none());
    }

    #[test]
    fn a_tiny_area_light_is_a_point_light() {
        let h = 1e-3;
        let area = at(Light::Area {
            corner: [-h, h, 10.0],
            u: [2.0 * h, 0.0, 0.0],
            v: [0.0, -2.0 * h, 0.0],
            intensity: Rgb::grey(1.0),
            samples: 8,
            sampling: Sampling::Regular,
        });
        // u × v points down (−z), towards the surface below.
        let p = DVec3::new(3.0, 1.0, 0.0);
        let mut total = DVec3::ZERO;
        for k in 0..area.samples() {
            let inc = area.incident(p, k, None).unwrap();
            total += inc.intensity;
        }
        // Each sample carries I/n² times the cosine at the emitter, here (p − centre)·(−z)/d.
        let d = (DVec3::new(0.0, 0.0, 10.0) - p).length();
        assert!((total.x - 10.0 / d).abs() < 1e-6, "{total}");
        // Behind the emitting side: nothing.
        assert!(area.incident(DVec3::new(0.0, 0.0, 20.0), 0, None).is_none());
    }

    #[test]
    fn stratified_samples_stay_in_their_cells() {
        let area = at(Light::Area {
            corner: [0.0, 0.0, 1.0],
            u: [1.0, 0.0, 0.0],
            v: [0.0, 1.0, 0.0],
            intensity: Rgb::grey(1.0),
            samples: 4,
            sampling: Sampling::Stratified,
        });
        let mut rng = Rng::new(5);
        let p = DVec3::new(0.5, 0.5, 0.0);
        for k in 0..16u32 {
            // u × v = +z: the light faces up, away from p below it.
            assert!(area.incident(p, k, Some(&mut rng)).is_none());
            let above = DVec3::new(0.5, 0.5, 3.0);
            let inc = area.incident(above, k, Some(&mut rng)).unwrap();
            let s = above + inc.l * inc.distance;
            let (i, j) = ((s.x * 4.0).floor() as u32, (s.y * 4.0).floor() as u32);
            assert_eq!((i, j), (k % 4, k / 4), "sample {k} at {s}");
        }
    }
}
