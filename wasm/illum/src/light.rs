//! Light sources (slide "Light Sources"): directional light, whose rays are parallel, and the
//! point light source. Directions point from the surface towards the light.

use crate::shading::colour::Rgb;
use crate::shading::real::Vector;
use crate::spec::{colour, direction, field, point, Kind, Variant};
use serde::{Deserialize, Serialize};

/// Largest accepted light or ambient intensity (several times "full white", so over-exposure
/// can be shown).
pub const MAX_INTENSITY: f64 = 16.0;
/// Largest accepted |coordinate| of a light position or direction.
pub const MAX_COORDINATE: f64 = 1e6;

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
    /// Light from one point, equally in every direction.
    Point {
        position: [f64; 3],
        #[serde(default = "one")]
        intensity: Rgb,
    },
}

fn one() -> Rgb {
    Rgb::grey(1.0)
}

impl Light {
    /// The spec of a light's JSON form.
    pub fn spec() -> Kind {
        let intensity = || field("intensity", colour(0.0, MAX_INTENSITY));
        Kind::Tagged {
            tag: "type".into(),
            variants: vec![
                Variant {
                    name: "directional".into(),
                    fields: vec![field("direction", direction(MAX_COORDINATE)), intensity()],
                },
                Variant {
                    name: "point".into(),
                    fields: vec![field("position", point(MAX_COORDINATE)), intensity()],
                },
            ],
        }
    }

    pub fn intensity(&self) -> Rgb {
        match *self {
            Light::Directional { intensity, .. } | Light::Point { intensity, .. } => intensity,
        }
    }

    /// The light prepared for one precision: the direction normalised once per frame.
    pub fn at<V: Vector>(&self) -> LightAt<V> {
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
            } => LightAt::Point {
                position: V::from_f64s(position),
                intensity: V::from_f64s(intensity.0),
            },
        }
    }
}

/// A light in a renderer's precision.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LightAt<V: Vector> {
    Directional { l: V, intensity: V },
    Point { position: V, intensity: V },
}

impl<V: Vector> LightAt<V> {
    /// The unit direction `L` from surface point `p` towards the light and the intensity `I_l`
    /// arriving there. A point light at `p` itself has no direction: `L` is then zero, which the
    /// model treats as unlit.
    pub fn incident(&self, p: V) -> (V, V) {
        match *self {
            LightAt::Directional { l, intensity } => (l, intensity),
            LightAt::Point {
                position,
                intensity,
            } => ((position - p).normalize_or_zero(), intensity),
        }
    }
}
