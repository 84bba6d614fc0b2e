//! The illumination model of the lecture in one place: the sum of the slide "Diffuse and
//! Specular Reflection",
//!
//! `I = k_a·I_a + Σ_l I_l · [k_d·(N·L_l) + k_s·(N·H_l)^n_s]`
//!
//! (or with Phong's `(V·R_l)^n_s`), per colour channel, in the precision of the caller: the
//! rasterizer evaluates it in f32 per vertex or pixel, the CLI and every reference in f64. The
//! passes the scene's [`crate::scene::Plan`] leaves out are not evaluated at all.

use super::colour::Rgb;
use super::material::{Coefficients, Specular};
use super::real::{Real, Vector};
use super::specular::{lobe_with, reflect};
use crate::light::{Light, LightAt};
use serde::Serialize;

/// Which terms a renderer evaluates (from the scene's plan).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Passes {
    pub diffuse: bool,
    pub specular: bool,
}

impl Default for Passes {
    fn default() -> Self {
        Passes {
            diffuse: true,
            specular: true,
        }
    }
}

/// The lights and the ambient light of a scene, prepared for one precision.
#[derive(Debug, Clone, PartialEq)]
pub struct Lighting<V: Vector> {
    /// The ambient intensity `I_a`.
    pub ambient: V,
    pub lights: Vec<LightAt<V>>,
    pub specular: Specular,
    pub passes: Passes,
}

/// The three terms of the model at one point, each summed over the lights.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Terms<V: Vector + Serialize> {
    pub ambient: V,
    pub diffuse: V,
    pub specular: V,
}

impl<V: Vector> Lighting<V> {
    /// The lighting of a scene. `lights` are the lights that contribute (the plan drops the
    /// others before this is called).
    pub fn new(ambient: Rgb, lights: &[Light], specular: Specular, passes: Passes) -> Self {
        Lighting {
            ambient: V::from_f64s(ambient.0),
            lights: lights.iter().map(Light::at).collect(),
            specular,
            passes,
        }
    }

    /// The intensity (RGB) at surface point `p` with normal `n`, seen from `eye`.
    ///
    /// `n` is normalised here. Degenerate cases: a zero or non-finite `n` gives the ambient term
    /// only; a light behind the surface (`N·L ≤ 0`, also `L = −N`) or at `p` itself contributes
    /// nothing, and then no specular either, so a highlight never shows through the back;
    /// `eye = p` uses `V = N`; `L = −V` has no halfway vector and no Blinn highlight; every
    /// exponent `n_s ≥ 0` gives a finite, bounded term (see [`lobe`]).
    pub fn shade(&self, m: &Coefficients<V>, p: V, n: V, eye: V) -> V {
        // The order of operations is the slide's sum, kept fixed: a grey scene gives the same
        // bits in every channel as the scalar model did.
        let mut i = m.ka * self.ambient;
        let n = n.normalize_or_zero();
        if n == V::ZERO || !n.is_finite() {
            return i;
        }
        let v = (eye - p).try_normalize().unwrap_or(n);
        for light in &self.lights {
            let (l, il) = light.incident(p);
            let n_dot_l = n.dot(l);
            if n_dot_l <= V::S::ZERO {
                continue;
            }
            let mut term = if self.passes.diffuse {
                m.kd * n_dot_l
            } else {
                V::ZERO
            };
            if self.passes.specular {
                term += m.ks * self.lobe(n, l, v, m);
            }
            i += il * term;
        }
        i
    }

    /// The cosine power of the specular term for unit `n`, `l`, `v`.
    #[inline]
    fn lobe(&self, n: V, l: V, v: V, m: &Coefficients<V>) -> V::S {
        let c = match self.specular {
            Specular::Blinn => n.dot((l + v).normalize_or_zero()),
            Specular::Phong => v.dot(reflect(l, n)),
        };
        lobe_with(c, m.ns, m.ns_whole)
    }

    /// The model's three terms separately (for the CLI's `shade` and the widgets that show each
    /// term); their sum is [`Lighting::shade`] up to the rounding of the different order.
    pub fn terms(&self, m: &Coefficients<V>, p: V, n: V, eye: V) -> Terms<V>
    where
        V: Serialize,
    {
        let mut t = Terms {
            ambient: m.ka * self.ambient,
            diffuse: V::ZERO,
            specular: V::ZERO,
        };
        let n = n.normalize_or_zero();
        if n == V::ZERO || !n.is_finite() {
            return t;
        }
        let v = (eye - p).try_normalize().unwrap_or(n);
        for light in &self.lights {
            let (l, il) = light.incident(p);
            let n_dot_l = n.dot(l);
            if n_dot_l <= V::S::ZERO {
                continue;
            }
            if self.passes.diffuse {
                t.diffuse += il * (m.kd * n_dot_l);
            }
            if self.passes.specular {
                t.specular += il * (m.ks * self.lobe(n, l, v, m));
            }
        }
        t
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shading::Material;
    use crate::shading::Rgb;
    use glam::{DVec3, Vec3};

    fn sun(direction: [f64; 3], i: f64) -> Light {
        Light::Directional {
            direction,
            intensity: Rgb::grey(i),
        }
    }

    fn material(ka: f64, kd: f64, ks: f64, ns: f64) -> Material {
        Material {
            ka: Rgb::grey(ka),
            kd: Rgb::grey(kd),
            ks: Rgb::grey(ks),
            ns,
            ..Material::default()
        }
    }

    #[test]
    fn the_slide_sum_by_hand() {
        // N = z, L at 60° from N (N·L = 1/2), eye on the mirror side so that H = N for Blinn and
        // R = V for Phong: I = ka·Ia + Il·(kd/2 + ks).
        let l = [3f64.sqrt() / 2.0, 0.0, 0.5];
        let eye = DVec3::new(-3f64.sqrt() / 2.0, 0.0, 0.5) * 10.0;
        let m = material(0.2, 0.6, 0.3, 50.0).coefficients::<DVec3>();
        for model in [Specular::Blinn, Specular::Phong] {
            let lit =
                Lighting::<DVec3>::new(Rgb::grey(0.5), &[sun(l, 2.0)], model, Passes::default());
            let i = lit.shade(&m, DVec3::ZERO, DVec3::Z, eye);
            let want = 0.2 * 0.5 + 2.0 * (0.6 * 0.5 + 0.3);
            assert!((i - DVec3::splat(want)).length() < 1e-12, "{model:?}: {i}");
            let t = lit.terms(&m, DVec3::ZERO, DVec3::Z, eye);
            assert!((t.ambient.x - 0.1).abs() < 1e-15);
            assert!((t.diffuse.x - 0.6).abs() < 1e-12);
            assert!((t.specular.x - 0.6).abs() < 1e-12);
        }
    }

    #[test]
    fn channels_are_independent() {
        let mut m = material(0.1, 0.5, 0.0, 1.0);
        m.kd = Rgb([1.0, 0.5, 0.0]);
        let lit = Lighting::<DVec3>::new(
            Rgb([1.0, 1.0, 0.5]),
            &[Light::Directional {
                direction: [0.0, 0.0, 1.0],
                intensity: Rgb([1.0, 0.8, 1.0]),
            }],
            Specular::Blinn,
            Passes::default(),
        );
        let i = lit.shade(&m.coefficients(), DVec3::ZERO, DVec3::Z, DVec3::Z);
        let want = DVec3::new(0.1 + 1.0, 0.1 + 0.8 * 0.5, 0.05);
        assert!((i - want).length() < 1e-15, "{i}");
    }

    #[test]
    fn degenerate_inputs_are_finite() {
        let lit = Lighting::<DVec3>::new(
            Rgb::grey(1.0),
            &[
                sun([0.0, 0.0, 1.0], 1.0),
                Light::Point {
                    position: [0.0; 3],
                    intensity: Rgb::grey(1.0),
                },
            ],
            Specular::Blinn,
            Passes::default(),
        );
        let m = material(0.1, 0.5, 0.5, 1e6).coefficients::<DVec3>();
        let amb = DVec3::splat(0.1);
        assert_eq!(lit.shade(&m, DVec3::ZERO, DVec3::ZERO, DVec3::Z), amb);
        assert_eq!(
            lit.shade(&m, DVec3::ZERO, DVec3::splat(f64::NAN), DVec3::Z),
            amb
        );
        // L = −N: unlit.
        assert_eq!(lit.shade(&m, DVec3::ZERO, -DVec3::Z, DVec3::Z), amb);
        // The eye at the point, the point light at the point, L = −V: all finite.
        for eye in [DVec3::ZERO, -DVec3::Z, DVec3::new(0.0, 0.0, -5.0)] {
            let i = lit.shade(&m, DVec3::ZERO, DVec3::Z, eye);
            assert!(i.is_finite() && i.min_element() >= 0.1, "{i}");
        }
        // The plan's passes are obeyed.
        let no_spec = Lighting {
            passes: Passes {
                diffuse: true,
                specular: false,
            },
            ..lit.clone()
        };
        let i = no_spec.shade(&m, DVec3::ZERO, DVec3::Z, DVec3::Z * 3.0);
        assert!((i.x - 0.6).abs() < 1e-15, "{i}");
    }

    /// The f32 fast path against the f64 reference on many random configurations: the model is
    /// one generic function, so they can only differ by rounding.
    #[test]
    fn f32_path_agrees_with_the_f64_reference() {
        let mut rng = crate::sample::Rng::new(3);
        let mut r = || rng.next_f64() * 2.0 - 1.0;
        for _ in 0..2000 {
            let lights = [
                sun([r(), r(), r() + 1.5], 1.0 + r() * 0.5),
                Light::Point {
                    position: [r() * 5.0, r() * 5.0, 3.0 + r()],
                    intensity: Rgb([1.0, 0.5 + 0.4 * r(), 0.7]),
                },
            ];
            let mat = Material {
                ka: Rgb::grey(0.1),
                kd: Rgb([0.6, 0.5 + 0.2 * r(), 0.3]),
                ks: Rgb::grey(0.4),
                ns: 10f64.powf(2.0 + 2.0 * r()),
                ..Material::default()
            };
            let p = [r(), r(), r()];
            let n = [r(), r(), r() + 1.2];
            let eye = [r() * 4.0, r() * 4.0, 6.0];
            for model in [Specular::Blinn, Specular::Phong] {
                let hi = Lighting::<DVec3>::new(Rgb::grey(0.8), &lights, model, Passes::default())
                    .shade(
                        &mat.coefficients(),
                        DVec3::from(p),
                        DVec3::from(n),
                        DVec3::from(eye),
                    );
                let lo = Lighting::<Vec3>::new(Rgb::grey(0.8), &lights, model, Passes::default())
                    .shade(
                        &mat.coefficients(),
                        DVec3::from(p).as_vec3(),
                        DVec3::from(n).as_vec3(),
                        DVec3::from(eye).as_vec3(),
                    );
                // A sharp lobe magnifies the f32 rounding of the cosine by n_s.
                let tol = 1e-5 * (1.0 + mat.ns);
                assert!(
                    (lo.as_dvec3() - hi).abs().max_element() < tol,
                    "{model:?}: {lo} vs {hi}"
                );
            }
        }
    }
}
