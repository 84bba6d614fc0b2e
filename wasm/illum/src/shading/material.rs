//! The surface properties of the illumination model: the coefficients of the scene description's
//! `materials` and the specular form a scene uses.

use super::colour::Rgb;
use super::real::Vector;
use crate::spec::{colour, field, number, object, Kind};
use serde::{Deserialize, Serialize};

/// Largest accepted specular exponent `n_s`.
pub const MAX_EXPONENT: f64 = 1e6;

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
        ])
    }

    /// The coefficients in the precision of a renderer.
    pub fn coefficients<V: Vector>(&self) -> Coefficients<V> {
        Coefficients {
            ka: V::from_f64s(self.ka.0),
            kd: V::from_f64s(self.kd.0),
            ks: V::from_f64s(self.ks.0),
            ns: <V::S as super::real::Real>::from_f64(self.ns),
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
}
