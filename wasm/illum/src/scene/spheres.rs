//! Analytic spheres under the complete illumination model, one image each: the rows and tables of
//! spheres on the slides "Diffuse Reflection Coefficient", "Specular Reflection Coefficient",
//! "Specular Reflection Results", "Fresnel Specular Reflection Coefficient" and "Simplified
//! Specular Reflection". Each sphere has its own material and specular term; all share the ambient
//! light and the lights.
//!
//! As for the lambert sphere, the sphere is the unit sphere seen along −z from far away: at image
//! point (u, v) inside the unit disc the normal, and the surface point, is
//! `N = (u, v, √(1 − u² − v²))`, and the viewer's direction is `V = +z` everywhere. The model is the
//! common one ([`crate::shading::Lighting`]) in f32, obeying each sphere's plan; the terms are kept
//! apart per pixel, so the highlight (the specular term) can be measured.

use super::lambert_sphere::RADIUS_FRACTION;
use super::{plan, Object, Scene, Skipped};
use crate::error::Error;
use crate::image::{check_size, from_rgb_tone, RgbaImage, Rows, Tone};
use crate::light::Light;
use crate::raster::Frame;
use crate::shading::{Material, Medium, Rgb, Specular};
use glam::{DVec3, Vec3};
use serde::Serialize;

/// One sphere: its material and its specular term.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ball {
    pub material: Material,
    pub specular: Specular,
}

/// Spheres under shared lights.
#[derive(Debug, Clone, PartialEq)]
pub struct Spheres {
    /// The ambient intensity `I_a`.
    pub ambient: Rgb,
    pub lights: Vec<Light>,
    pub balls: Vec<Ball>,
    pub tone: Tone,
}

/// What one sphere's image shows, measured by the core (for the widgets' captions and tests).
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct BallStats {
    /// The material's largest `k_d`, `k_s` channel and its `n_s`.
    pub kd: f64,
    pub ks: f64,
    pub ns: f64,
    pub specular: Specular,
    pub fresnel: Medium,
    /// The largest channel of the intensity over the sphere, and the mean intensity (mean of the
    /// channels) over it.
    pub peak: f32,
    pub mean: f32,
    /// The largest channel of the specular term alone.
    pub peak_specular: f32,
    /// Pixels where the specular term is at least half its peak: the highlight's area (0 when the
    /// peak is below one 8-bit step, 1/255, so an invisible highlight has no area).
    pub highlight_pixels: u64,
    pub covered_pixels: u64,
    /// Pixels with a channel above 1 (clipped when shown clamped).
    pub clipped_pixels: u64,
    /// Passes this sphere's plan left out.
    pub skipped: Vec<Skipped>,
}

/// One sphere rendered: its intensities as a frame (for comparisons), the specular term per
/// pixel, the image as shown (with the tone mapping) and its stats.
#[derive(Debug, Clone, PartialEq)]
pub struct Shaded {
    pub frame: Frame,
    pub specular: Vec<Vec3>,
    pub image: RgbaImage,
    pub stats: BallStats,
}

/// The viewer: far along +z, so that `V = +z` at every point of the unit sphere.
const EYE_Z: f32 = 1e6;

/// The sphere's radius in pixels on a `width × height` image.
fn radius(width: u32, height: u32) -> f64 {
    RADIUS_FRACTION * width.min(height).max(1) as f64
}

/// The visible point of the unit sphere (which is its unit normal) under the pixel position
/// `(x, y)` (fractional, y down) of a `width × height` image, or `None` off the sphere.
pub fn normal_at(width: u32, height: u32, x: f64, y: f64) -> Option<DVec3> {
    let r = radius(width, height);
    let u = (x - width as f64 / 2.0) / r;
    let v = (height as f64 / 2.0 - y) / r;
    let d = u * u + v * v;
    (d.is_finite() && d <= 1.0).then(|| DVec3::new(u, v, (1.0 - d).sqrt()))
}

/// The direction towards the viewer.
pub fn view() -> DVec3 {
    DVec3::Z
}

impl Spheres {
    /// The scene of sphere `k` alone (for its plan): the unit sphere with the ball's material.
    pub fn scene(&self, k: usize) -> Scene {
        let ball = self.balls.get(k).copied().unwrap_or(Ball {
            material: Material::default(),
            specular: Specular::Blinn,
        });
        let mut s = Scene {
            ambient: self.ambient,
            specular: ball.specular,
            lights: self.lights.clone(),
            objects: vec![Object::Sphere {
                center: [0.0; 3],
                radius: 1.0,
                material: super::object::DEFAULT_MATERIAL.into(),
                tessellation: 32,
                normals: Default::default(),
            }],
            tone: self.tone,
            ..Scene::default()
        };
        s.materials
            .insert(super::object::DEFAULT_MATERIAL.into(), ball.material.into());
        s
    }

    /// Renders sphere `k` on a `width × height` image.
    pub fn render(&self, k: usize, width: u32, height: u32) -> Result<Shaded, Error> {
        check_size(width, height)?;
        let ball = self
            .balls
            .get(k)
            .ok_or_else(|| Error::Invalid(format!("no sphere {k}")))?;
        let scene = self.scene(k);
        let plan = plan(&scene);
        let lighting = plan.lighting::<Vec3>(&scene);
        let m = ball.material.coefficients::<Vec3>();
        let eye = Vec3::new(0.0, 0.0, EYE_Z);
        let n = width as usize * height as usize;
        let (mut intensities, mut specular) = (vec![Vec3::ZERO; n], vec![Vec3::ZERO; n]);
        let mut covered = vec![false; n];
        for y in 0..height {
            for x in 0..width {
                let Some(normal) = normal_at(width, height, x as f64 + 0.5, y as f64 + 0.5) else {
                    continue;
                };
                let p = normal.as_vec3();
                let t = lighting.terms(&m, p, p, eye);
                let i = y as usize * width as usize + x as usize;
                intensities[i] = t.ambient + t.diffuse + t.specular;
                specular[i] = t.specular;
                covered[i] = true;
            }
        }
        let (image, clipped) = from_rgb_tone(width, height, &intensities, self.tone);
        let covered_pixels = covered.iter().filter(|&&c| c).count() as u64;
        let on = |v: &[Vec3]| {
            v.iter()
                .zip(&covered)
                .filter(|(_, &c)| c)
                .map(|(i, _)| *i)
                .collect::<Vec<_>>()
        };
        let (lit, spec) = (on(&intensities), on(&specular));
        let peak = lit.iter().fold(0f32, |a, i| a.max(i.max_element()));
        let mean = lit
            .iter()
            .map(|i| i.element_sum() as f64 / 3.0)
            .sum::<f64>()
            / lit.len().max(1) as f64;
        let peak_specular = spec.iter().fold(0f32, |a, i| a.max(i.max_element()));
        let highlight_pixels = if peak_specular >= 1.0 / 255.0 {
            spec.iter()
                .filter(|s| s.max_element() >= 0.5 * peak_specular)
                .count() as u64
        } else {
            0
        };
        let mat = ball.material;
        Ok(Shaded {
            frame: Frame {
                width,
                height,
                rows: Rows::all(height),
                intensities,
                covered,
                stats: Default::default(),
                skipped: plan.skipped.clone(),
            },
            specular,
            image,
            stats: BallStats {
                kd: mat.kd.max(),
                ks: mat.ks.max(),
                ns: mat.ns,
                specular: ball.specular,
                fresnel: mat.fresnel,
                peak,
                mean: mean as f32,
                peak_specular,
                highlight_pixels,
                covered_pixels,
                clipped_pixels: clipped,
                skipped: plan.skipped,
            },
        })
    }

    /// Every sphere, in order.
    pub fn render_all(&self, width: u32, height: u32) -> Result<Vec<Shaded>, Error> {
        (0..self.balls.len())
            .map(|k| self.render(k, width, height))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sun(direction: [f64; 3]) -> Light {
        Light::Directional {
            direction,
            intensity: Rgb::grey(1.0),
        }
    }

    fn ball(ka: f64, kd: f64, ks: f64, ns: f64, specular: Specular) -> Ball {
        Ball {
            material: Material {
                ka: Rgb::grey(ka),
                kd: Rgb::grey(kd),
                ks: Rgb::grey(ks),
                ns,
                ..Material::default()
            },
            specular,
        }
    }

    #[test]
    fn every_pixel_is_the_slide_formula_written_out() {
        let l = DVec3::new(-0.4, 0.5, 0.8).normalize();
        let s = Spheres {
            ambient: Rgb::grey(0.5),
            lights: vec![sun(l.to_array())],
            balls: vec![ball(0.2, 0.6, 0.4, 20.0, Specular::Phong)],
            tone: Tone::Clamp,
        };
        let (w, h) = (37, 29);
        let out = s.render(0, w, h).unwrap();
        let mut checked = 0;
        for y in 0..h {
            for x in 0..w {
                let got = out.frame.intensities[(y * w + x) as usize].x as f64;
                let want = match normal_at(w, h, x as f64 + 0.5, y as f64 + 0.5) {
                    None => 0.0,
                    Some(n) => {
                        let nl = n.dot(l);
                        // I = k_a·I_a + k_d·(N·L) + k_s·(V·R)^n_s with R = 2(N·L)N − L, V = +z.
                        let r = 2.0 * nl * n - l;
                        let spec = if nl > 0.0 {
                            0.4 * r.z.max(0.0).powf(20.0)
                        } else {
                            0.0
                        };
                        checked += 1;
                        0.1 + 0.6 * nl.max(0.0) + spec
                    }
                };
                assert!((got - want).abs() < 1e-5, "({x}, {y}): {got} vs {want}");
            }
        }
        assert_eq!(checked as u64, out.stats.covered_pixels);
        assert!(out.stats.highlight_pixels > 0);
    }

    #[test]
    fn the_light_from_behind_leaves_the_ambient_term() {
        let s = Spheres {
            ambient: Rgb::grey(1.0),
            lights: vec![sun([0.0, 0.0, -1.0])],
            balls: vec![ball(0.3, 0.6, 0.5, 1e6, Specular::Blinn)],
            tone: Tone::Clamp,
        };
        let out = s.render(0, 21, 21).unwrap();
        assert!((out.stats.peak - 0.3).abs() < 1e-6);
        assert_eq!(out.stats.highlight_pixels, 0);
        assert_eq!(out.stats.peak_specular, 0.0);
    }

    #[test]
    fn the_pointer_finds_the_visible_point() {
        assert_eq!(normal_at(100, 100, 50.0, 50.0), Some(DVec3::Z));
        let n = normal_at(100, 100, 50.0 + 45.0, 50.0).unwrap();
        assert!((n - DVec3::X).length() < 1e-12);
        assert!(normal_at(100, 100, 50.0, 50.0 - 22.5).unwrap().y > 0.4);
        assert_eq!(normal_at(100, 100, 0.0, 0.0), None);
        assert_eq!(normal_at(100, 100, f64::NAN, 0.0), None);
    }
}
