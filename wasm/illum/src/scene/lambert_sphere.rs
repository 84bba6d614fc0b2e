//! The lambert sphere: a unit sphere seen along −z under one directional light, shaded with the
//! ambient-plus-diffuse model `I = k_a·I_a + k_d·I_l·(N·L)` of slides 7–11.
//!
//! The sphere is analytic: at image-plane point (u, v) inside the unit disc the normal is
//! `N = (u, v, √(1 − u² − v²))`, so no tessellation error enters and supersampling is the only
//! approximation — which makes it the first experiment of the error-against-run-time harness.
//! Its parameters are a preset of the scene description ([`LambertSphere::scene`]); the model
//! and the plan are the common ones, evaluated in f64.

use super::{plan, Object, Scene, Skipped};
use crate::error::Error;
use crate::image::{check_size, RgbaImage, Rows};
use crate::light::Light;
use crate::raster::Camera;
use crate::shading::{Material, Rgb, Specular};
use crate::spec::{direction, field, integer, number, object, Kind, Params};
use glam::DVec3;
use serde::{Deserialize, Serialize};

/// Largest accepted light intensity: several times "full white" so over-exposure can be shown.
pub const MAX_INTENSITY: f64 = 4.0;
/// Largest accepted supersampling factor per pixel axis (n × n samples per pixel).
pub const MAX_SAMPLES_PER_AXIS: u32 = 256;
/// The sphere's radius as a fraction of the smaller image side.
pub const RADIUS_FRACTION: f64 = 0.45;
/// Largest accepted number of samples in one render (pixels × samples per pixel): the work of a
/// request is bounded, not only its size (512 × 512 pixels at 16 × 16 samples each).
pub const MAX_SAMPLES_PER_RENDER: u64 = 1 << 26;

/// The widget's state: every field has a default, so `{}` is a valid parameter object.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct LambertSphere {
    /// Ambient reflection coefficient k_a ∈ [0, 1].
    pub ka: f64,
    /// Ambient intensity I_a ∈ [0, 4].
    pub ia: f64,
    /// Diffuse reflection coefficient k_d ∈ [0, 1].
    pub kd: f64,
    /// Light intensity I_l ∈ [0, 4].
    pub il: f64,
    /// Direction from the surface towards the light; any non-zero length.
    pub light: [f64; 3],
    /// n for n × n samples per pixel, 1 ..= 256.
    pub samples: u32,
}

impl Default for LambertSphere {
    fn default() -> Self {
        LambertSphere {
            ka: 0.1,
            ia: 1.0,
            kd: 0.8,
            il: 1.0,
            light: [-0.5, 0.6, 0.8],
            samples: 1,
        }
    }
}

impl Params for LambertSphere {
    fn spec() -> Kind {
        object(vec![
            field("ka", number(0.0, 1.0)),
            field("ia", number(0.0, MAX_INTENSITY)),
            field("kd", number(0.0, 1.0)),
            field("il", number(0.0, MAX_INTENSITY)),
            field("light", direction(1e6)),
            field("samples", integer(1, MAX_SAMPLES_PER_AXIS as u64)),
        ])
    }
}

impl LambertSphere {
    /// The scene of these parameters: the unit sphere at the origin with its one material (no
    /// specular term), one directional light, seen from +z.
    pub fn scene(&self) -> Scene {
        let mut s = Scene {
            camera: Camera {
                position: [0.0, 0.0, 5.0],
                look_at: [0.0; 3],
                up: [0.0, 1.0, 0.0],
                ..Camera::default()
            },
            ambient: Rgb::grey(self.ia),
            specular: Specular::Blinn,
            lights: vec![Light::Directional {
                direction: self.light,
                intensity: Rgb::grey(self.il),
            }],
            objects: vec![Object::Sphere {
                center: [0.0; 3],
                radius: 1.0,
                material: super::object::DEFAULT_MATERIAL.into(),
                tessellation: 32,
                normals: Default::default(),
            }],
            ..Scene::default()
        };
        s.materials.insert(
            super::object::DEFAULT_MATERIAL.into(),
            Material {
                ka: Rgb::grey(self.ka),
                kd: Rgb::grey(self.kd),
                ks: Rgb::grey(0.0),
                ..Material::default()
            },
        );
        s
    }
}

/// The direction towards the light that a pointer at pixel position `(x, y)` of a `width ×
/// height` image asks for: inside the sphere's silhouette the normal under the pointer, `L = N`
/// (the point under the pointer becomes the brightest one); outside it the light tilts past the
/// horizon, up to straight behind the sphere one radius beyond the rim. Non-finite positions give
/// the light from the viewer.
pub fn light_at(width: u32, height: u32, x: f64, y: f64) -> [f64; 3] {
    let r = RADIUS_FRACTION * width.min(height).max(1) as f64;
    let u = (x - width as f64 / 2.0) / r;
    let v = (height as f64 / 2.0 - y) / r;
    let d = u * u + v * v;
    if !d.is_finite() {
        return [0.0, 0.0, 1.0];
    }
    let z = if d <= 1.0 {
        (1.0 - d).sqrt()
    } else {
        -(d - 1.0).min(1.0)
    };
    DVec3::new(u, v, z)
        .try_normalize()
        .unwrap_or(DVec3::Z)
        .to_array()
}

/// The work of one render (or band); every count adds up over the bands of a frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, ts_rs::TS)]
pub struct LambertWork {
    /// Samples that hit the sphere and were shaded.
    pub shaded_samples: u64,
    /// Diffuse terms evaluated (0 when the plan skipped the diffuse pass).
    pub diffuse_evaluations: u64,
}

/// What one render did, for the widget's stats line and for tests.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct LambertStats {
    pub width: u32,
    pub height: u32,
    pub samples_per_pixel: u32,
    pub work: LambertWork,
    pub skipped: Vec<Skipped>,
}

/// The intensities of one render: RGB per pixel of the rows rendered (row-major, top row first).
#[derive(Debug, Clone, PartialEq)]
pub struct Intensities {
    pub width: u32,
    pub rows: Rows,
    pub values: Vec<DVec3>,
    pub stats: LambertStats,
}

impl Intensities {
    /// Pixels, intensities clamped to [0, 1] for display.
    pub fn to_image(&self) -> RgbaImage {
        let mut img = RgbaImage::new(self.width, self.rows.len());
        for (k, v) in self.values.iter().enumerate() {
            img.set_rgb(
                k as u32 % self.width,
                k as u32 / self.width,
                v.as_vec3().to_array(),
            );
        }
        img
    }

    /// Every channel of every pixel, for the error metrics.
    pub fn channels(&self) -> Vec<f64> {
        self.values.iter().flat_map(|v| v.to_array()).collect()
    }
}

/// Renders the rows `rows` of the sphere with `p.samples²` regularly spaced samples per pixel
/// (the pixel-area average by the midpoint rule); background samples count as intensity 0.
pub fn render(
    p: &LambertSphere,
    width: u32,
    height: u32,
    rows: Rows,
) -> Result<Intensities, Error> {
    crate::spec::validate(p)?;
    check_size(width, height)?;
    rows.check(height)?;
    let work = width as u64 * rows.len() as u64 * (p.samples as u64).pow(2);
    if work > MAX_SAMPLES_PER_RENDER {
        return Err(Error::param(
            "samples",
            format!(
                "{n}×{n} samples per pixel on {width}×{} pixels are {} samples, more than the {} one render may take",
                rows.len(),
                crate::error::fmt_num(work as f64),
                crate::error::fmt_num(MAX_SAMPLES_PER_RENDER as f64),
                n = p.samples
            ),
        ));
    }
    let scene = p.scene();
    let plan = plan(&scene);
    let lighting = plan.lighting::<DVec3>(&scene);
    let material = scene.material_of(0).coefficients::<DVec3>();
    // The viewer is far along +z: V = +z everywhere, as in an orthographic view.
    let eye = DVec3::new(0.0, 0.0, 1e12);
    let n = p.samples;
    let cx = width as f64 / 2.0;
    let cy = height as f64 / 2.0;
    let r = RADIUS_FRACTION * width.min(height) as f64;
    let step = 1.0 / n as f64;
    let weight = 1.0 / (n as f64 * n as f64);
    let mut values = Vec::with_capacity(width as usize * rows.len() as usize);
    let mut shaded = 0u64;
    for y in rows.range() {
        for x in 0..width {
            let mut sum = DVec3::ZERO;
            for j in 0..n {
                let v = (cy - (y as f64 + (j as f64 + 0.5) * step)) / r;
                for i in 0..n {
                    let u = (x as f64 + (i as f64 + 0.5) * step - cx) / r;
                    let d = u * u + v * v;
                    if d > 1.0 {
                        continue;
                    }
                    shaded += 1;
                    // N = (u, v, √(1 − u² − v²)) is a unit vector by construction, and on the
                    // unit sphere the surface point is N itself.
                    let normal = DVec3::new(u, v, (1.0 - d).sqrt());
                    sum += lighting.shade(&material, normal, normal, eye);
                }
            }
            values.push(sum * weight);
        }
    }
    Ok(Intensities {
        width,
        rows,
        values,
        stats: LambertStats {
            width,
            height,
            samples_per_pixel: n * n,
            work: LambertWork {
                shaded_samples: shaded,
                diffuse_evaluations: if plan.diffuse { shaded } else { 0 },
            },
            skipped: plan.skipped,
        },
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn all(p: &LambertSphere, w: u32, h: u32) -> Intensities {
        render(p, w, h, Rows::all(h)).unwrap()
    }

    #[test]
    fn centre_pixel_matches_the_formula() {
        // An odd-sized image puts a pixel centre exactly on the sphere's centre, where N = +z.
        let p = LambertSphere {
            ka: 0.2,
            ia: 0.5,
            kd: 0.6,
            il: 1.0,
            light: [0.0, 0.0, 1.0],
            samples: 1,
        };
        let out = all(&p, 101, 101);
        let centre = out.values[50 * 101 + 50];
        assert!(
            (centre - DVec3::splat(0.1 + 0.6)).length() < 1e-12,
            "{centre}"
        );
        // A corner pixel is background.
        assert_eq!(out.values[0], DVec3::ZERO);
    }

    #[test]
    fn agrees_with_the_shading_module_everywhere() {
        // The model through the plan against the lecture's formula written out directly.
        let p = LambertSphere::default();
        let out = all(&p, 41, 41);
        let l = DVec3::from(p.light).normalize();
        let r = RADIUS_FRACTION * 41.0;
        for y in 0..41 {
            for x in 0..41 {
                let (u, v) = ((x as f64 + 0.5 - 20.5) / r, (20.5 - (y as f64 + 0.5)) / r);
                let d = u * u + v * v;
                let want = if d > 1.0 {
                    0.0
                } else {
                    let n = DVec3::new(u, v, (1.0 - d).sqrt());
                    crate::shading::ambient_plus_diffuse(p.ka, p.ia, p.kd, p.il, n, l)
                };
                let got = out.values[y * 41 + x];
                assert!((got - DVec3::splat(want)).abs().max_element() < 1e-14);
            }
        }
    }

    #[test]
    fn light_from_behind_leaves_only_ambient() {
        let p = LambertSphere {
            light: [0.0, 0.0, -1.0],
            ..LambertSphere::default()
        };
        let out = all(&p, 33, 33);
        let ambient = p.ka * p.ia;
        for v in out.values {
            assert!(v == DVec3::ZERO || (v - DVec3::splat(ambient)).length() < 1e-12);
        }
    }

    #[test]
    fn bad_parameters_name_the_field() {
        let p = LambertSphere {
            kd: 1.5,
            ..LambertSphere::default()
        };
        assert_eq!(
            render(&p, 8, 8, Rows::all(8)).unwrap_err().to_string(),
            "kd: must lie in [0, 1], got 1.5"
        );
        let p = LambertSphere {
            light: [0.0; 3],
            ..LambertSphere::default()
        };
        assert!(render(&p, 8, 8, Rows::all(8))
            .unwrap_err()
            .to_string()
            .starts_with("light:"));
        let d = LambertSphere::default();
        assert!(render(&d, 0, 8, Rows::all(8)).is_err());
        assert!(render(&d, 8, 8, Rows { begin: 4, end: 9 }).is_err());
        let parse = |t: &str| crate::spec::parse::<LambertSphere>("lambert-sphere", t);
        assert!(parse(r#"{"kd": "x"}"#).is_err());
        assert!(parse(r#"{"kdd": 0.5}"#).is_err());
        assert!(parse(r#"{"samples": 0}"#).is_err());
        assert!(parse(r#"{"light": [1e7, 0, 0]}"#).is_err());
        assert!(parse("{}").is_ok());
    }

    #[test]
    fn zero_diffuse_is_skipped_and_counted() {
        let p = LambertSphere {
            kd: 0.0,
            ..LambertSphere::default()
        };
        let out = all(&p, 16, 16);
        assert_eq!(out.stats.work.diffuse_evaluations, 0);
        assert!(out.stats.skipped.iter().any(|s| s.pass == "diffuse"));
        assert!(out.stats.work.shaded_samples > 0);
    }

    #[test]
    fn the_light_follows_the_pointer() {
        // The centre pixel: light from the viewer; on the rim: grazing; beyond: behind.
        assert_eq!(light_at(100, 100, 50.0, 50.0), [0.0, 0.0, 1.0]);
        let rim = light_at(100, 100, 50.0 + 45.0, 50.0);
        assert!((rim[0] - 1.0).abs() < 1e-12 && rim[2].abs() < 1e-12);
        // Two radii out: z = −1 against u = 2, so L = (2, 0, −1)/√5.
        let beyond = light_at(100, 100, 50.0 + 90.0, 50.0);
        assert!((beyond[2] + 1.0 / 5f64.sqrt()).abs() < 1e-12, "{beyond:?}");
        // Up on the screen is +y.
        assert!(light_at(100, 100, 50.0, 20.0)[1] > 0.0);
        assert_eq!(light_at(100, 100, f64::NAN, 0.0), [0.0, 0.0, 1.0]);
    }

    #[test]
    fn bands_assemble_into_the_frame() {
        let p = LambertSphere {
            samples: 2,
            ..LambertSphere::default()
        };
        let full = all(&p, 30, 23);
        let mut values = Vec::new();
        let mut shaded = 0;
        for (b, e) in [(0, 7), (7, 8), (8, 23)] {
            let band = render(&p, 30, 23, Rows { begin: b, end: e }).unwrap();
            values.extend(band.values);
            shaded += band.stats.work.shaded_samples;
        }
        assert_eq!(values, full.values);
        assert_eq!(shaded, full.stats.work.shaded_samples);
    }
}
