//! The surface properties of the illumination model: the coefficients of the scene description's
//! `materials` and the specular form a scene uses.

use super::colour::Rgb;
use super::fresnel::Medium;
use super::real::{Real, Vector};
use crate::spec::{choice, colour, field, number, object, Kind};
use serde::{Deserialize, Serialize};

/// Largest accepted specular exponent `n_s`.
pub const MAX_EXPONENT: f64 = 1e6;
/// Largest whole exponent the f32 path raises to by repeated squaring. Squaring doubles the
/// relative error of what it squares, so `c^k` comes out within about `k` ulps of the correctly
/// rounded power: at 256 that is 1.5·10⁻⁵ of the value, far below a step of an 8-bit pixel.
pub const MAX_WHOLE_POWER: u32 = 256;

/// Which specular term the model uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, ts_rs::TS)]
#[serde(rename_all = "snake_case")]
pub enum Specular {
    /// `(N·H)^n_s` with the halfway vector (slide "Simplified Specular Reflection").
    #[default]
    Blinn,
    /// `(V·R)^n_s` with the mirror direction (slide "Simple Specular Reflection").
    Phong,
}

/// A material: ambient, diffuse and specular reflection coefficients (`k_a`, `k_d`, `k_s`, each
/// grey or RGB), the specular exponent `n_s`, and for ray tracing the reflection and transparency
/// coefficients `k_r`, `k_t` and the refractive index `η`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct Material {
    pub ka: Rgb,
    pub kd: Rgb,
    pub ks: Rgb,
    pub ns: f64,
    pub kr: Rgb,
    pub kt: Rgb,
    pub eta: f64,
    /// A medium whose Fresnel reflectance `W(θ)` replaces `k_s` (slide "Fresnel Specular
    /// Reflection Coefficient"); `none` keeps the constant `k_s`.
    pub fresnel: Medium,
    /// A solid checkerboard of two diffuse colours (`kd` and the checker's), for the ray
    /// tracer's checkered floor; `null` for none. The polygon renderer draws `kd` throughout.
    pub checker: Option<Checker>,
}

/// A solid (3D) checkerboard: the cubes of side `size` whose index sum
/// `⌊x/size⌋ + ⌊y/size⌋ + ⌊z/size⌋` is odd take the diffuse coefficient `kd` of the checker,
/// the others the material's own. A surface point takes the colour of the cube half a square
/// beneath it (`P − N·size/2`), so a surface lying on a lattice plane (the floor `z = 0`) shows
/// clean squares instead of the speckle of points rounded to either side of the plane.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct Checker {
    pub kd: Rgb,
    pub size: f64,
}

impl Default for Checker {
    fn default() -> Self {
        Checker {
            kd: Rgb::grey(0.15),
            size: 1.0,
        }
    }
}

impl Checker {
    /// Whether the surface point `p` with unit normal `n` takes the checker's colour.
    /// Non-finite coordinates count as the material's own colour.
    pub fn odd_at(&self, p: [f64; 3], n: [f64; 3]) -> bool {
        let s: f64 = (0..3)
            .map(|k| ((p[k] - 0.5 * self.size * n[k]) / self.size).floor())
            .sum();
        s.is_finite() && s.rem_euclid(2.0) == 1.0
    }
}

impl Default for Material {
    fn default() -> Self {
        Material {
            ka: Rgb::grey(0.1),
            kd: Rgb::grey(0.7),
            ks: Rgb::grey(0.2),
            ns: 32.0,
            kr: Rgb::grey(0.0),
            kt: Rgb::grey(0.0),
            eta: 1.5,
            fresnel: Medium::None,
            checker: None,
        }
    }
}

impl Material {
    /// The spec of a material's JSON form: coefficients in [0, 1], `n_s` in [0, 10⁶], `η` in
    /// [1, 10].
    pub fn spec() -> Kind {
        object(vec![
            field("ka", colour(0.0, 1.0)),
            field("kd", colour(0.0, 1.0)),
            field("ks", colour(0.0, 1.0)),
            field("ns", number(0.0, MAX_EXPONENT)),
            field("kr", colour(0.0, 1.0)),
            field("kt", colour(0.0, 1.0)),
            field("eta", number(1.0, 10.0)),
            field(
                "fresnel",
                choice(&[
                    "none",
                    "glass",
                    "water",
                    "diamond",
                    "gold",
                    "silver",
                    "aluminium",
                    "copper",
                ]),
            ),
            field(
                "checker",
                crate::spec::optional(object(vec![
                    field("kd", colour(0.0, 1.0)),
                    field("size", crate::spec::positive(1e6)),
                ])),
            ),
        ])
    }

    /// The coefficients in the precision of a renderer.
    pub fn coefficients<V: Vector>(&self) -> Coefficients<V> {
        let whole = self.ns.fract() == 0.0 && self.ns <= MAX_WHOLE_POWER as f64;
        Coefficients {
            ka: V::from_f64s(self.ka.0),
            kd: V::from_f64s(self.kd.0),
            ks: V::from_f64s(self.ks.0),
            ns: <V::S as Real>::from_f64(self.ns),
            ns_whole: (whole && <V::S as Real>::FAST_WHOLE_POWERS).then_some(self.ns as i32),
            fresnel: self.fresnel,
        }
    }
}

/// A material's coefficients prepared for one precision (colours as vectors).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Coefficients<V: Vector> {
    pub ka: V,
    pub kd: V,
    pub ks: V,
    pub ns: V::S,
    /// `n_s` as a whole number, when the precision's fast path raises to it by squaring.
    pub ns_whole: Option<i32>,
    /// The medium whose `W(θ)` replaces `k_s` (none: `k_s`).
    pub fresnel: Medium,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_checker_alternates_by_cube() {
        let c = Checker {
            kd: Rgb::grey(0.0),
            size: 2.0,
        };
        let up = [0.0, 0.0, 1.0];
        // The floor z = 0 looks into the cubes just below it (index −1 in z).
        assert!(c.odd_at([0.5, 0.5, 0.0], up));
        assert!(!c.odd_at([2.5, 0.5, 0.0], up));
        assert!(!c.odd_at([-0.5, 0.5, 0.0], up));
        // Rounded to either side of the plane: the same square.
        assert_eq!(
            c.odd_at([0.5, 0.5, 1e-12], up),
            c.odd_at([0.5, 0.5, -1e-12], up)
        );
        assert!(!c.odd_at([f64::NAN, 0.0, 0.0], up));
    }
}
