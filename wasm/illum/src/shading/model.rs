//! The illumination model of the lecture in one place: the sum of the slide "Diffuse and
//! Specular Reflection",
//!
//! `I = k_a·I_a + Σ_l I_l · [k_d·(N·L_l) + k_s·(N·H_l)^n_s]`
//!
//! (or with Phong's `(V·R_l)^n_s`), per colour channel, in the precision of the caller: the
//! rasterizer evaluates it in f32 per vertex or pixel, the CLI and every reference in f64. The
//! passes the scene's [`crate::scene::Plan`] leaves out are not evaluated at all.

use super::colour::Rgb;
use super::fresnel::Medium;
use super::material::{Coefficients, Specular};
use super::real::{Real, Vector};
use super::specular::{lobe_with, reflect};
use crate::light::{Light, LightAt};
use crate::sample::Rng;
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

/// What stands between a surface point and a light: the shadow feelers of a renderer that can
/// cast them. The model asks only for the lights the scene's plan marks as occludable.
pub trait Occlusion<V: Vector> {
    /// Whether something blocks the feeler from `p` (normal `n`) towards the light, along the
    /// unit direction `l`, before `distance` (the slide's `P + s·(L − P)`, `0 < s < 1`).
    fn blocked(&mut self, p: V, n: V, l: V, distance: V::S) -> bool;

    /// For an area light with these corners: `Some(true)` when the whole rectangle is seen from
    /// `p` unblocked, `Some(false)` when all of it is hidden, `None` when that is not known. An
    /// exact answer lets the model leave out every sample's feeler.
    fn area(&mut self, _p: V, _n: V, _corners: &[V; 4]) -> Option<bool> {
        None
    }
}

/// Nothing ever blocks the light (the rasterizer casts no shadows).
pub struct Unoccluded;

impl<V: Vector> Occlusion<V> for Unoccluded {
    fn blocked(&mut self, _: V, _: V, _: V, _: V::S) -> bool {
        false
    }
    fn area(&mut self, _: V, _: V, _: &[V; 4]) -> Option<bool> {
        Some(true)
    }
}

/// The work of shading, by kind (added up over a frame by the renderer).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, ts_rs::TS)]
pub struct ShadeWork {
    /// Light samples evaluated (one per light, n² per area light).
    pub light_samples: u64,
    /// Shadow feelers asked for.
    pub shadow_feelers: u64,
    /// Area-light samples whose feeler was left out because the whole light was known to be
    /// visible or hidden.
    pub feelers_saved: u64,
}

impl std::ops::AddAssign for ShadeWork {
    fn add_assign(&mut self, o: ShadeWork) {
        self.light_samples += o.light_samples;
        self.shadow_feelers += o.shadow_feelers;
        self.feelers_saved += o.feelers_saved;
    }
}

/// The lights and the ambient light of a scene, prepared for one precision.
#[derive(Debug, Clone, PartialEq)]
pub struct Lighting<V: Vector> {
    /// The ambient intensity `I_a`.
    pub ambient: V,
    pub lights: Vec<LightAt<V>>,
    /// Per light: whether something in the scene can block it (only then are feelers cast).
    pub occludable: Vec<bool>,
    pub specular: Specular,
    pub passes: Passes,
    /// Depth fog `(colour, density)`: see [`crate::scene::Fog`].
    pub fog: Option<(V, V::S)>,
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
    /// others before this is called); none is occludable until the plan says so.
    pub fn new(ambient: Rgb, lights: &[Light], specular: Specular, passes: Passes) -> Self {
        Lighting {
            ambient: V::from_f64s(ambient.0),
            lights: lights.iter().map(Light::at).collect(),
            occludable: vec![false; lights.len()],
            specular,
            passes,
            fog: None,
        }
    }

    /// The intensity (RGB) at surface point `p` with normal `n`, seen from `eye`, with nothing
    /// in the way of any light (area lights at their cells' centres).
    ///
    /// `n` is normalised here. Degenerate cases: a zero or non-finite `n` gives the ambient term
    /// only; a light behind the surface (`N·L ≤ 0`, also `L = −N`) or at `p` itself contributes
    /// nothing, and then no specular either, so a highlight never shows through the back;
    /// `eye = p` uses `V = N`; `L = −V` has no halfway vector and no Blinn highlight; every
    /// exponent `n_s ≥ 0` gives a finite, bounded term (see [`super::lobe`]).
    pub fn shade(&self, m: &Coefficients<V>, p: V, n: V, eye: V) -> V {
        self.shade_with(
            m,
            p,
            n,
            eye,
            &mut Unoccluded,
            None,
            &mut ShadeWork::default(),
        )
    }

    /// [`Lighting::shade`] with shadows: each sample of an occludable light counts only if
    /// `occlusion` finds nothing in its way; `rng` jitters area-light samples.
    #[allow(clippy::too_many_arguments)]
    pub fn shade_with<O: Occlusion<V>>(
        &self,
        m: &Coefficients<V>,
        p: V,
        n: V,
        eye: V,
        occlusion: &mut O,
        rng: Option<&mut Rng>,
        work: &mut ShadeWork,
    ) -> V {
        // The order of operations is the slide's sum, kept fixed: a grey scene gives the same
        // bits in every channel as the scalar model did.
        let mut i = m.ka * self.ambient;
        self.each_sample(p, n, eye, occlusion, rng, work, |il, n, l, v, n_dot_l| {
            let mut term = if self.passes.diffuse {
                m.kd * n_dot_l
            } else {
                V::ZERO
            };
            if self.passes.specular {
                term += self.ks(m, n_dot_l) * self.lobe(n, l, v, m);
            }
            i += il * term;
        });
        if let Some((colour, density)) = self.fog {
            // I' = f·I + (1 − f)·I_fog with f = e^(−density·d).
            let f = (-(density * (eye - p).length_squared().sqrt())).exp();
            i = i * f + colour * (V::S::ONE - f);
        }
        i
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
        let mut work = ShadeWork::default();
        self.each_sample(
            p,
            n,
            eye,
            &mut Unoccluded,
            None,
            &mut work,
            |il, n, l, v, n_dot_l| {
                if self.passes.diffuse {
                    t.diffuse += il * (m.kd * n_dot_l);
                }
                if self.passes.specular {
                    t.specular += il * (self.ks(m, n_dot_l) * self.lobe(n, l, v, m));
                }
            },
        );
        t
    }

    /// Calls `f(I_l, N, L, V, N·L)` for every light sample that reaches the front of the surface
    /// at `p` unblocked, with unit `N`, `L`, `V`.
    #[allow(clippy::too_many_arguments)]
    #[inline]
    fn each_sample<O: Occlusion<V>>(
        &self,
        p: V,
        n: V,
        eye: V,
        occlusion: &mut O,
        mut rng: Option<&mut Rng>,
        work: &mut ShadeWork,
        mut f: impl FnMut(V, V, V, V, V::S),
    ) {
        let n = n.normalize_or_zero();
        if n == V::ZERO || !n.is_finite() {
            return;
        }
        let v = (eye - p).try_normalize().unwrap_or(n);
        for (light, &occludable) in self.lights.iter().zip(&self.occludable) {
            let samples = light.samples();
            // An area light seen whole (or hidden whole) needs no feeler per sample.
            let mut feelers = occludable;
            if occludable {
                if let Some(corners) = light.corners() {
                    match occlusion.area(p, n, &corners) {
                        Some(true) => {
                            feelers = false;
                            work.feelers_saved += samples as u64;
                        }
                        Some(false) => {
                            work.feelers_saved += samples as u64;
                            continue;
                        }
                        None => {}
                    }
                }
            }
            for k in 0..samples {
                let Some(inc) = light.incident(p, k, rng.as_deref_mut()) else {
                    continue;
                };
                work.light_samples += 1;
                let n_dot_l = n.dot(inc.l);
                if n_dot_l <= V::S::ZERO {
                    continue;
                }
                if feelers {
                    work.shadow_feelers += 1;
                    if occlusion.blocked(p, n, inc.l, inc.distance) {
                        continue;
                    }
                }
                f(inc.intensity, n, inc.l, v, n_dot_l);
            }
        }
    }

    /// The specular coefficient: `k_s`, or the Fresnel reflectance `W(θ)` of the material's
    /// medium at the angle of incidence (`cos θ = N·L`).
    #[inline]
    fn ks(&self, m: &Coefficients<V>, n_dot_l: V::S) -> V {
        if m.fresnel == Medium::None {
            return m.ks;
        }
        let w = m.fresnel.reflectance(n_dot_l);
        V::new(w[0], w[1], w[2])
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
                    attenuation: Default::default(),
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
                    attenuation: Default::default(),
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

    /// Blocks every feeler whose direction has a negative x (the left half of the sky).
    struct LeftHalfBlocked;
    impl Occlusion<DVec3> for LeftHalfBlocked {
        fn blocked(&mut self, _: DVec3, _: DVec3, l: DVec3, _: f64) -> bool {
            l.x < 0.0
        }
    }

    /// Always answers the area question with `verdict`.
    struct Whole(bool);
    impl Occlusion<DVec3> for Whole {
        fn blocked(&mut self, _: DVec3, _: DVec3, _: DVec3, _: f64) -> bool {
            !self.0
        }
        fn area(&mut self, _: DVec3, _: DVec3, _: &[DVec3; 4]) -> Option<bool> {
            Some(self.0)
        }
    }

    fn area_above(samples: u32) -> Light {
        Light::Area {
            corner: [-1.0, 1.0, 2.0],
            u: [2.0, 0.0, 0.0],
            v: [0.0, -2.0, 0.0],
            intensity: Rgb::grey(1.0),
            samples,
            sampling: crate::light::Sampling::Regular,
        }
    }

    #[test]
    fn an_area_light_integrates_cosines_and_casts_half_shadows() {
        let mut lit = Lighting::<DVec3>::new(
            Rgb::grey(0.0),
            &[area_above(32)],
            Specular::Blinn,
            Passes::default(),
        );
        let m = material(0.0, 1.0, 0.0, 1.0).coefficients::<DVec3>();
        let i = lit.shade(&m, DVec3::ZERO, DVec3::Z, DVec3::Z * 5.0).x;
        // The mean of cos θ_out · cos θ_in = h²/(h² + x² + y²) over the square |x|, |y| ≤ 1 at
        // h = 2, by a fine midpoint sum here.
        let n = 2000;
        let mut want = 0.0;
        for a in 0..n {
            for b in 0..n {
                let (x, y) = (
                    -1.0 + (a as f64 + 0.5) * 2.0 / n as f64,
                    -1.0 + (b as f64 + 0.5) * 2.0 / n as f64,
                );
                want += 4.0 / (4.0 + x * x + y * y);
            }
        }
        want /= (n * n) as f64;
        assert!((i - want).abs() < 1e-4, "{i} vs {want}");
        // Occluded: the left half of the light is hidden, symmetric, so half the light remains.
        lit.occludable = vec![true];
        let mut work = ShadeWork::default();
        let half = lit
            .shade_with(
                &m,
                DVec3::ZERO,
                DVec3::Z,
                DVec3::Z,
                &mut LeftHalfBlocked,
                None,
                &mut work,
            )
            .x;
        assert!((half - i / 2.0).abs() < 1e-12, "{half} vs {}", i / 2.0);
        assert_eq!(work.shadow_feelers, 32 * 32);
        // A light known to be whole needs no feeler; one known hidden gives nothing.
        let mut work = ShadeWork::default();
        let whole = lit.shade_with(
            &m,
            DVec3::ZERO,
            DVec3::Z,
            DVec3::Z,
            &mut Whole(true),
            None,
            &mut work,
        );
        assert_eq!((work.shadow_feelers, work.feelers_saved), (0, 1024));
        assert!((whole.x - i).abs() < 1e-12);
        let dark = lit.shade_with(
            &m,
            DVec3::ZERO,
            DVec3::Z,
            DVec3::Z,
            &mut Whole(false),
            None,
            &mut work,
        );
        assert_eq!(dark, DVec3::ZERO);
    }

    #[test]
    fn fog_and_fresnel_by_hand() {
        let mut lit = Lighting::<DVec3>::new(
            Rgb::grey(1.0),
            &[sun([0.0, 0.0, 1.0], 1.0)],
            Specular::Blinn,
            Passes::default(),
        );
        let mut m = material(0.1, 0.5, 0.0, 10.0);
        let plain = lit
            .shade(&m.coefficients(), DVec3::ZERO, DVec3::Z, DVec3::Z * 4.0)
            .x;
        assert!((plain - 0.6).abs() < 1e-15);
        lit.fog = Some((DVec3::splat(0.9), 0.25));
        let fogged = lit
            .shade(&m.coefficients(), DVec3::ZERO, DVec3::Z, DVec3::Z * 4.0)
            .x;
        let f = (-1.0f64).exp();
        assert!((fogged - (f * 0.6 + (1.0 - f) * 0.9)).abs() < 1e-15);
        // Glass's W at normal incidence is 4 %: the highlight (N = H) adds 0.04.
        lit.fog = None;
        m.fresnel = Medium::Glass;
        m.ks = Rgb::grey(0.9);
        let with_w = lit
            .shade(&m.coefficients(), DVec3::ZERO, DVec3::Z, DVec3::Z * 4.0)
            .x;
        assert!((with_w - (0.6 + 0.04)).abs() < 1e-12, "{with_w}");
    }
}
