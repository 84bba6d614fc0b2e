//! Solid and procedural textures ("Solid Texturing", "Procedural Texturing"): a texture
//! function `(x, y, z) → intensity` defined everywhere in space, so there is no `M_T` and no
//! seam — an object carved out of it shows grain continuing around its corners and through
//! any cut. The examples of the slide: wood grain, marble, foam.
//!
//! - **Wood**: rings around the z axis (the trunk), `r = ring_frequency·√(x² + y²)` disturbed
//!   by fractal noise, and the intensity a sawtooth over each ring (early wood light, late
//!   wood dark): `lerp(light, dark, frac(r)^sharpness)`.
//! - **Marble**: Perlin's `sin(frequency·x + amount·turbulence(p))`, i.e. straight veins
//!   pushed around by turbulence, mapped from [−1, 1] to [dark, light].
//! - **Foam**: cellular noise; the walls between bubbles (where `F2 − F1` is small) are light.

use super::noise::GradientNoise;
use crate::error::{check_range, Error};
use glam::DVec3;
use serde::{Deserialize, Serialize};

/// Parameters of the wood texture.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct Wood {
    /// Rings per unit of radius, in (0, 1000].
    pub ring_frequency: f64,
    /// How far noise shifts the rings, in ring widths, [0, 10].
    pub turbulence: f64,
    /// Spatial frequency of the disturbing noise, (0, 1000].
    pub noise_scale: f64,
    /// Octaves of the disturbing noise, 0 ..= 8.
    pub octaves: u32,
    /// Exponent shaping a ring's light-to-dark profile, [0.1, 10].
    pub sharpness: f64,
    pub light: f64,
    pub dark: f64,
}

impl Default for Wood {
    fn default() -> Self {
        Wood {
            ring_frequency: 6.0,
            turbulence: 0.4,
            noise_scale: 2.0,
            octaves: 3,
            sharpness: 2.5,
            light: 0.85,
            dark: 0.4,
        }
    }
}

/// Parameters of the marble texture.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct Marble {
    /// Veins per unit along x (times 2π), (0, 1000].
    pub frequency: f64,
    /// Strength of the turbulence, [0, 100].
    pub amount: f64,
    /// Spatial frequency of the turbulence, (0, 1000].
    pub noise_scale: f64,
    /// Octaves of the turbulence, 1 ..= 8.
    pub octaves: u32,
    pub light: f64,
    pub dark: f64,
}

impl Default for Marble {
    fn default() -> Self {
        Marble {
            frequency: 4.0,
            amount: 6.0,
            noise_scale: 1.5,
            octaves: 5,
            light: 0.95,
            dark: 0.25,
        }
    }
}

/// Parameters of the foam texture.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct Foam {
    /// Bubbles per unit, (0, 1000].
    pub scale: f64,
    /// Wall thickness in cell units, (0, 1].
    pub wall: f64,
    pub light: f64,
    pub dark: f64,
}

impl Default for Foam {
    fn default() -> Self {
        Foam {
            scale: 4.0,
            wall: 0.12,
            light: 0.95,
            dark: 0.35,
        }
    }
}

/// A solid texture of the slide's examples.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum Solid {
    Wood(Wood),
    Marble(Marble),
    Foam(Foam),
}

impl Solid {
    /// Checks the parameters, naming the first one out of range (`wood.octaves`).
    pub fn validate(&self) -> Result<(), Error> {
        let positive = |name: &str, v: f64, hi: f64| -> Result<(), Error> {
            check_range(name, v, 0.0, hi)?;
            if v <= 0.0 {
                return Err(Error::param(name, format!("must be > 0, got {v}")));
            }
            Ok(())
        };
        let octaves = |name: &str, v: u32, lo: u32| {
            if v < lo || v > 8 {
                Err(Error::param(
                    name,
                    format!("must be an integer in [{lo}, 8], got {v}"),
                ))
            } else {
                Ok(())
            }
        };
        match self {
            Solid::Wood(w) => {
                positive("wood.ring_frequency", w.ring_frequency, 1000.0)?;
                check_range("wood.turbulence", w.turbulence, 0.0, 10.0)?;
                positive("wood.noise_scale", w.noise_scale, 1000.0)?;
                octaves("wood.octaves", w.octaves, 0)?;
                check_range("wood.sharpness", w.sharpness, 0.1, 10.0)?;
                check_range("wood.light", w.light, 0.0, 1.0)?;
                check_range("wood.dark", w.dark, 0.0, 1.0)
            }
            Solid::Marble(m) => {
                positive("marble.frequency", m.frequency, 1000.0)?;
                check_range("marble.amount", m.amount, 0.0, 100.0)?;
                positive("marble.noise_scale", m.noise_scale, 1000.0)?;
                octaves("marble.octaves", m.octaves, 1)?;
                check_range("marble.light", m.light, 0.0, 1.0)?;
                check_range("marble.dark", m.dark, 0.0, 1.0)
            }
            Solid::Foam(f) => {
                positive("foam.scale", f.scale, 1000.0)?;
                positive("foam.wall", f.wall, 1.0)?;
                check_range("foam.light", f.light, 0.0, 1.0)?;
                check_range("foam.dark", f.dark, 0.0, 1.0)
            }
        }
    }
}

/// A solid texture ready to evaluate: its parameters and its seeded noise.
#[derive(Debug, Clone, PartialEq)]
pub struct SolidTexture {
    solid: Solid,
    noise: GradientNoise,
}

impl SolidTexture {
    /// Validates `solid` and builds the noise of `seed`.
    pub fn new(solid: Solid, seed: u64) -> Result<SolidTexture, Error> {
        solid.validate()?;
        Ok(SolidTexture {
            solid,
            noise: GradientNoise::new(seed),
        })
    }

    pub fn noise(&self) -> &GradientNoise {
        &self.noise
    }

    /// The intensity at the point `p` (object space), in [0, 1]; a non-finite point reads as
    /// the origin (see [`GradientNoise::noise`]).
    pub fn eval(&self, p: DVec3) -> f32 {
        let p = super::noise::sanitize(p);
        let v = match &self.solid {
            Solid::Wood(w) => {
                let disturb =
                    w.turbulence * self.noise.fractal(p * w.noise_scale, w.octaves, 2.0, 0.5);
                let r = w.ring_frequency * p.x.hypot(p.y) + disturb;
                let f = r - r.floor();
                w.light + (w.dark - w.light) * f.powf(w.sharpness)
            }
            Solid::Marble(m) => {
                let t = self.noise.turbulence(p * m.noise_scale, m.octaves);
                let s = (m.frequency * std::f64::consts::TAU * p.x + m.amount * t).sin();
                m.dark + (m.light - m.dark) * 0.5 * (1.0 + s)
            }
            Solid::Foam(f) => {
                let (f1, f2) = self.noise.cellular(p * f.scale);
                // Smoothstep from wall to bubble interior.
                let x = ((f2 - f1) / f.wall).clamp(0.0, 1.0);
                let inside = x * x * (3.0 - 2.0 * x);
                f.light + (f.dark - f.light) * inside
            }
        };
        if v.is_finite() {
            v.clamp(0.0, 1.0) as f32
        } else {
            0.0
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parameters_are_checked_by_name() {
        let bad = Solid::Wood(Wood {
            octaves: 9,
            ..Wood::default()
        });
        assert!(bad
            .validate()
            .unwrap_err()
            .to_string()
            .starts_with("wood.octaves"));
        let bad = Solid::Foam(Foam {
            wall: 0.0,
            ..Foam::default()
        });
        assert!(SolidTexture::new(bad, 1).is_err());
        let s: Solid = serde_json::from_str(r#"{"type": "marble", "amount": 2}"#).unwrap();
        assert_eq!(
            s,
            Solid::Marble(Marble {
                amount: 2.0,
                ..Marble::default()
            })
        );
        assert!(serde_json::from_str::<Solid>(r#"{"type": "marble", "colour": 2}"#).is_err());
    }

    #[test]
    fn wood_without_turbulence_is_rings_around_the_axis() {
        let w = Wood {
            turbulence: 0.0,
            sharpness: 1.0,
            ring_frequency: 1.0,
            ..Wood::default()
        };
        let t = SolidTexture::new(Solid::Wood(w), 3).unwrap();
        // frac(r) = 0.25 at radius 1.25: light + (dark − light)·0.25.
        let want = (0.85 + (0.4 - 0.85) * 0.25) as f32;
        for a in [0.0f64, 1.0, 2.5] {
            let p = DVec3::new(1.25 * a.cos(), 1.25 * a.sin(), a);
            assert!((t.eval(p) - want).abs() < 1e-6);
        }
    }
}
