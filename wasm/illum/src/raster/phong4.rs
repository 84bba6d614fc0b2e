//! Phong shading four pixels at a time: the illumination model of [`Lighting::shade`] evaluated
//! for four pixels of a span together, each arithmetic step done on four lanes, so that the
//! compiler can use the machine's 4-wide vector instructions (wasm's `f32x4`, SSE) where the
//! scalar model does one pixel per instruction.
//!
//! It covers the common case of the polygon renderer (directional lights, no Fresnel term, no
//! fog, a whole exponent) and performs exactly the scalar model's operations
//! in its order, so each lane gives the same bits as [`Lighting::shade`] for that pixel (tested).
//! Any other case keeps the scalar model.

use crate::light::LightAt;
use crate::shading::fresnel::Medium;
use crate::shading::material::Specular;
use crate::shading::{Coefficients, Lighting};
use glam::Vec3;

/// Four values, one per pixel.
type F4 = [f32; 4];

#[inline(always)]
fn lanes(f: impl Fn(usize) -> f32) -> F4 {
    [f(0), f(1), f(2), f(3)]
}

#[inline(always)]
fn splat(v: f32) -> F4 {
    [v; 4]
}

/// Four 3-vectors, one per pixel, by component.
#[derive(Clone, Copy)]
struct V4 {
    x: F4,
    y: F4,
    z: F4,
}

impl V4 {
    #[inline(always)]
    fn splat(v: Vec3) -> V4 {
        V4 {
            x: splat(v.x),
            y: splat(v.y),
            z: splat(v.z),
        }
    }

    #[inline(always)]
    fn map(self, o: V4, f: impl Fn(f32, f32) -> f32) -> V4 {
        V4 {
            x: lanes(|k| f(self.x[k], o.x[k])),
            y: lanes(|k| f(self.y[k], o.y[k])),
            z: lanes(|k| f(self.z[k], o.z[k])),
        }
    }

    /// `(x·x') + (y·y') + (z·z')`, glam's order.
    #[inline(always)]
    fn dot(self, o: V4) -> F4 {
        lanes(|k| (self.x[k] * o.x[k]) + (self.y[k] * o.y[k]) + (self.z[k] * o.z[k]))
    }

    #[inline(always)]
    fn scale(self, s: F4) -> V4 {
        V4 {
            x: lanes(|k| self.x[k] * s[k]),
            y: lanes(|k| self.y[k] * s[k]),
            z: lanes(|k| self.z[k] * s[k]),
        }
    }

    /// Per lane: `self` where `keep`, else `other`.
    #[inline(always)]
    fn select(self, keep: [bool; 4], other: V4) -> V4 {
        let pick = |a: F4, b: F4| lanes(|k| if keep[k] { a[k] } else { b[k] });
        V4 {
            x: pick(self.x, other.x),
            y: pick(self.y, other.y),
            z: pick(self.z, other.z),
        }
    }

    /// glam's `normalize_or`: `self·(1/|self|)` where that reciprocal is finite and positive,
    /// else `fallback`; also says which lanes were normalised.
    #[inline(always)]
    fn normalize_or(self, fallback: V4) -> (V4, [bool; 4]) {
        let len2 = self.dot(self);
        let rcp = lanes(|k| 1.0 / len2[k].sqrt());
        let ok = [0, 1, 2, 3].map(|k| rcp[k].is_finite() && rcp[k] > 0.0);
        (self.scale(rcp).select(ok, fallback), ok)
    }
}

/// The model of a draw prepared for four pixels at a time.
pub(super) struct Phong4 {
    /// `k_a·I_a`, the start of every pixel's sum.
    ambient: Vec3,
    /// Per light: `L` and `I_l`.
    lights: Vec<(Vec3, Vec3)>,
    kd: Vec3,
    ks: Vec3,
    exponent: u32,
    blinn: bool,
    diffuse: bool,
    specular: bool,
    eye: Vec3,
}

impl Phong4 {
    /// The four-pixel form of `lighting` with material `m` seen from `eye`, or `None` when the
    /// case is not the one it covers.
    pub(super) fn new(
        lighting: &Lighting<Vec3>,
        m: &Coefficients<Vec3>,
        eye: Vec3,
    ) -> Option<Phong4> {
        // Occludable lights need no test here: like [`Lighting::shade`], which the polygon
        // renderer calls, this form casts no shadow feelers.
        if lighting.fog.is_some() || m.fresnel != Medium::None {
            return None;
        }
        let exponent = m.ns_whole?.unsigned_abs();
        let lights = lighting
            .lights
            .iter()
            .map(|light| match *light {
                LightAt::Directional { l, intensity } => Some((l, intensity)),
                _ => None,
            })
            .collect::<Option<Vec<_>>>()?;
        Some(Phong4 {
            ambient: m.ka * lighting.ambient,
            lights,
            kd: m.kd,
            ks: m.ks,
            exponent,
            blinn: lighting.specular == Specular::Blinn,
            diffuse: lighting.passes.diffuse,
            specular: lighting.passes.specular,
            eye,
        })
    }

    /// The intensities at four surface points `p` with interpolated normals `n` (replaced by
    /// `face` where they nearly cancel, as the renderer's scalar path does).
    #[inline]
    pub(super) fn shade(&self, p: [Vec3; 4], n: [Vec3; 4], face: Vec3) -> [Vec3; 4] {
        let raw = V4 {
            x: n.map(|v| v.x),
            y: n.map(|v| v.y),
            z: n.map(|v| v.z),
        };
        let len2 = raw.dot(raw);
        let n = raw.select(len2.map(|l| l > 1e-12), V4::splat(face));
        let zero = V4::splat(Vec3::ZERO);
        let (n, ok) = n.normalize_or(zero);
        // The scalar model gives the ambient term alone for a zero or non-finite normal.
        let usable = [0, 1, 2, 3].map(|k| {
            ok[k]
                && (n.x[k] != 0.0 || n.y[k] != 0.0 || n.z[k] != 0.0)
                && n.x[k].is_finite()
                && n.y[k].is_finite()
                && n.z[k].is_finite()
        });
        let p = V4 {
            x: p.map(|v| v.x),
            y: p.map(|v| v.y),
            z: p.map(|v| v.z),
        };
        let (v, _) = V4::splat(self.eye).map(p, |e, q| e - q).normalize_or(n);
        let ambient = V4::splat(self.ambient);
        let mut i = ambient;
        for &(l, il) in &self.lights {
            let l4 = V4::splat(l);
            let n_dot_l = n.dot(l4);
            // The scalar model skips a light where `N·L ≤ 0` (a NaN would not be skipped).
            let lit = n_dot_l.map(|d| d > 0.0 || d.is_nan());
            let mut term = if self.diffuse {
                V4::splat(self.kd).scale(n_dot_l)
            } else {
                zero
            };
            if self.specular {
                let c = if self.blinn {
                    let (h, _) = l4.map(v, |a, b| a + b).normalize_or(zero);
                    n.dot(h)
                } else {
                    // R = N·(2 N·L) − L, then V·R.
                    let r = n.scale(lanes(|k| 2.0 * n_dot_l[k])).map(l4, |a, b| a - b);
                    v.dot(r)
                };
                let c = c.map(|c| {
                    if c > 0.0 {
                        if c < 1.0 {
                            c
                        } else {
                            1.0
                        }
                    } else {
                        0.0
                    }
                });
                let lobe = whole_power(c, self.exponent);
                term = term.map(V4::splat(self.ks).scale(lobe), |a, b| a + b);
            }
            let added = i.map(V4::splat(il).map(term, |a, b| a * b), |a, b| a + b);
            i = added.select(lit, i);
        }
        let i = i.select(usable, ambient);
        [0, 1, 2, 3].map(|k| Vec3::new(i.x[k], i.y[k], i.z[k]))
    }
}

/// `c^k` per lane by repeated squaring: the multiplications of the scalar
/// [`crate::shading::specular::lobe_with`], in its order.
#[inline(always)]
fn whole_power(c: F4, mut k: u32) -> F4 {
    let (mut base, mut r) = (c, splat(1.0));
    loop {
        if k & 1 == 1 {
            r = lanes(|j| r[j] * base[j]);
        }
        k >>= 1;
        if k == 0 {
            return r;
        }
        base = lanes(|j| base[j] * base[j]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::light::Light;
    use crate::shading::model::Passes;
    use crate::shading::{Material, Rgb};

    /// Every lane against the scalar model, bit for bit, over normals of every length (zero,
    /// cancelled, tiny, huge, NaN), points at and around the eye, both specular forms, each
    /// pass alone, and exponents 0, 1, 40 and 256.
    #[test]
    fn each_lane_is_the_scalar_model_bit_for_bit() {
        let mut r = 7u32;
        let mut rnd = || {
            r = r.wrapping_mul(1664525).wrapping_add(1013904223);
            (r >> 8) as f32 / 8388608.0 - 1.0
        };
        let lights = [
            Light::Directional {
                direction: [0.3, -1.0, 1.2],
                intensity: Rgb([1.0, 0.9, 0.8]),
            },
            Light::Directional {
                direction: [-1.0, 0.2, 0.1],
                intensity: Rgb::grey(0.5),
            },
        ];
        let eye = Vec3::new(0.5, -9.5, 4.5);
        let face = Vec3::new(0.0, -1.0, 0.0);
        let mut checked = 0;
        for specular in [Specular::Phong, Specular::Blinn] {
            for passes in [
                Passes::default(),
                Passes {
                    diffuse: false,
                    specular: true,
                },
                Passes {
                    diffuse: true,
                    specular: false,
                },
            ] {
                for ns in [0.0, 1.0, 40.0, 256.0] {
                    let material = Material {
                        ka: Rgb::grey(0.1),
                        kd: Rgb([0.6, 0.5, 0.4]),
                        ks: Rgb::grey(0.4),
                        ns,
                        ..Material::default()
                    };
                    let m = material.coefficients::<Vec3>();
                    let lighting = Lighting::<Vec3>::new(Rgb::grey(1.0), &lights, specular, passes);
                    let fast = Phong4::new(&lighting, &m, eye).expect("the covered case");
                    for round in 0..200 {
                        let p: [Vec3; 4] = std::array::from_fn(|k| {
                            if round % 17 == 0 && k == 1 {
                                eye
                            } else {
                                Vec3::new(rnd(), rnd(), rnd()) * 3.0
                            }
                        });
                        let n: [Vec3; 4] = std::array::from_fn(|k| match (round + k) % 9 {
                            0 => Vec3::ZERO,
                            1 => Vec3::new(1e-7, 0.0, 0.0),
                            2 => Vec3::new(1e20, 1e20, 0.0),
                            3 => Vec3::new(f32::NAN, 0.0, 1.0),
                            4 => Vec3::new(1e-25, 0.0, 0.0),
                            _ => Vec3::new(rnd(), rnd(), rnd()),
                        });
                        let got = fast.shade(p, n, face);
                        for k in 0..4 {
                            let nk = if n[k].length_squared() > 1e-12 {
                                n[k]
                            } else {
                                face
                            };
                            let want = lighting.shade(&m, p[k], nk, eye);
                            assert_eq!(
                                got[k].to_array().map(f32::to_bits),
                                want.to_array().map(f32::to_bits),
                                "{specular:?} {passes:?} ns {ns}: p {} n {}",
                                p[k],
                                n[k]
                            );
                            checked += 1;
                        }
                    }
                }
            }
        }
        assert_eq!(checked, 2 * 3 * 4 * 200 * 4);
    }

    #[test]
    fn other_cases_keep_the_scalar_model() {
        let m = Material {
            ns: 40.5,
            ..Material::default()
        }
        .coefficients::<Vec3>();
        let sun = [Light::Directional {
            direction: [0.0, 0.0, 1.0],
            intensity: Rgb::grey(1.0),
        }];
        let lighting =
            Lighting::<Vec3>::new(Rgb::grey(1.0), &sun, Specular::Phong, Passes::default());
        assert!(
            Phong4::new(&lighting, &m, Vec3::Z).is_none(),
            "a fractional exponent"
        );
        let point = [Light::Point {
            position: [0.0, 0.0, 3.0],
            intensity: Rgb::grey(1.0),
            attenuation: crate::light::Attenuation([1.0, 0.0, 0.0]),
        }];
        let m = Material::default().coefficients::<Vec3>();
        let lighting =
            Lighting::<Vec3>::new(Rgb::grey(1.0), &point, Specular::Phong, Passes::default());
        assert!(
            Phong4::new(&lighting, &m, Vec3::Z).is_none(),
            "a point light"
        );
    }
}
