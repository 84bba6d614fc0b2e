//! The teapot scenes of the illumination slides: the whole model with each term and each shading
//! method switchable (the lecture's table of contents as one picture), the build-up of slide
//! "Diffuse and Specular Reflection" under several lights, and the teapot and cone under ambient
//! light only (slides "Basic Illumination Models", "Ambient Light Reflection").

use super::super::scenes::{mesh_of, renderer_for, stats_value};
use super::super::{Rendered, SceneEntry, Screen, Session};
use crate::error::Error;
use crate::geometry::Mesh;
use crate::image::Tone;
use crate::light::Light;
use crate::raster::{draw_scene, Camera, Shading, Stats};
use crate::scene::polygon::PolygonScene;
use crate::scene::{Object, Scene, Skipped};
use crate::shading::{Material, Rgb};
use crate::spec::{choice, field, number, object, Kind, Params};
use serde::{Deserialize, Serialize};

pub(super) fn scenes() -> Vec<SceneEntry> {
    vec![
        SceneEntry::new::<TeapotTerms>(
            "illumination-teapot",
            "the teapot under several lights with the ambient, diffuse and specular terms and the shading method switchable",
            &["image"],
            true,
            teapot_terms,
        ),
        SceneEntry::new::<BuildUp>(
            "build-up",
            "the model built up as on slide \"Diffuse and Specular Reflection\": ambient, + diffuse, + specular, under several lights",
            &["ambient", "ambient + diffuse", "ambient + diffuse + specular"],
            true,
            build_up,
        ),
        SceneEntry::new::<AmbientScene>(
            "ambient-scene",
            "a teapot and a cone under ambient light only, I = k_a·I_a, beside the same scene with one light source added",
            &["ambient only", "ambient + a light source"],
            true,
            ambient_scene,
        ),
    ]
}

fn tone_spec() -> Kind {
    choice(&["clamp", "reinhard"])
}

/// The three lights of the teapot scenes: a warm key light from the front left, a cool fill
/// light from the right and a light from behind; together they exceed 1 where they overlap.
pub fn three_lights() -> Vec<Light> {
    let sun = |direction: [f64; 3], intensity: [f64; 3]| Light::Directional {
        direction,
        intensity: Rgb(intensity),
    };
    vec![
        sun([-0.4, -1.0, 1.2], [1.0, 0.94, 0.82]),
        sun([1.0, -0.5, 0.4], [0.35, 0.42, 0.6]),
        sun([0.2, 1.0, 0.9], [0.45, 0.45, 0.45]),
    ]
}

/// The polygon scene's teapot under [`three_lights`].
fn lit_teapot() -> PolygonScene {
    let mut s = PolygonScene::default();
    s.illumination.lights = three_lights();
    s
}

/// What an image's pixels did beyond the rasterizer's work: the pixels above 1 (clipped when
/// shown clamped). Adds up over bands like the rest of `work`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, ts_rs::TS)]
pub struct ToneWork {
    #[serde(flatten)]
    pub raster: Stats,
    pub clipped_pixels: u64,
}

/// The parameters of `illumination-teapot`: the polygon scene (the teapot under three lights by
/// default) and which terms of `I = k_a·I_a + Σ I_l·[k_d·(N·L) + k_s·(N·H)^n_s]` are on. A term
/// switched off is left out by setting its coefficient to 0, so the plan skips its pass.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct TeapotTerms {
    pub scene: PolygonScene,
    pub ambient: bool,
    pub diffuse: bool,
    pub specular: bool,
    pub tone: Tone,
}

impl Default for TeapotTerms {
    fn default() -> Self {
        TeapotTerms {
            scene: lit_teapot(),
            ambient: true,
            diffuse: true,
            specular: true,
            tone: Tone::Clamp,
        }
    }
}

impl Params for TeapotTerms {
    fn spec() -> Kind {
        object(vec![
            field("scene", PolygonScene::spec()),
            field("ambient", Kind::Boolean),
            field("diffuse", Kind::Boolean),
            field("specular", Kind::Boolean),
            field("tone", tone_spec()),
        ])
    }

    fn check(&self) -> Result<(), Error> {
        self.scene.check()
    }
}

impl TeapotTerms {
    /// The scene with the terms that are off taken out: `I_a = 0`, `k_d = 0`, `k_s = 0`.
    pub fn built(&self) -> Scene {
        let mut s = self.scene.scene();
        s.tone = self.tone;
        if !self.ambient {
            s.ambient = Rgb::grey(0.0);
        }
        for m in s.materials.values_mut() {
            if !self.diffuse {
                m.model.kd = Rgb::grey(0.0);
            }
            if !self.specular {
                m.model.ks = Rgb::grey(0.0);
            }
        }
        s
    }
}

/// What one render of `illumination-teapot` did.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct TermsStats {
    pub shading: Shading,
    pub triangles: u64,
    pub lights: u32,
    pub ambient: bool,
    pub diffuse: bool,
    pub specular: bool,
    pub tone: Tone,
    pub work: ToneWork,
    pub skipped: Vec<Skipped>,
}

fn teapot_terms(session: &mut Session, p: TeapotTerms, screen: &Screen) -> Result<Rendered, Error> {
    crate::spec::validate(&p)?;
    let mesh = mesh_of(session, &p.scene.object())?;
    let renderer = renderer_for(session, screen)?;
    let mut r = renderer.borrow_mut();
    let (raster, skipped) = draw_scene(
        &mut r,
        &p.built(),
        &[&mesh],
        p.scene.shading,
        &p.scene.options(),
    )?;
    let (image, clipped_pixels) = r.to_image_tone(p.tone);
    Ok(Rendered {
        images: vec![image],
        stats: stats_value(&TermsStats {
            shading: p.scene.shading,
            triangles: mesh.triangles.len() as u64,
            lights: p.scene.illumination.lights.len() as u32,
            ambient: p.ambient,
            diffuse: p.diffuse,
            specular: p.specular,
            tone: p.tone,
            work: ToneWork {
                raster,
                clipped_pixels,
            },
            skipped,
        })?,
    })
}

/// The parameters of `build-up`: the polygon scene (the teapot under three lights by default),
/// rendered three times — ambient only, ambient + diffuse, and the whole model.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct BuildUp {
    pub scene: PolygonScene,
    pub tone: Tone,
}

impl Default for BuildUp {
    fn default() -> Self {
        BuildUp {
            scene: lit_teapot(),
            tone: Tone::Clamp,
        }
    }
}

impl Params for BuildUp {
    fn spec() -> Kind {
        object(vec![
            field("scene", PolygonScene::spec()),
            field("tone", tone_spec()),
        ])
    }

    fn check(&self) -> Result<(), Error> {
        self.scene.check()
    }
}

/// The work of the three images (summed), and each image's clipped pixels.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, ts_rs::TS)]
pub struct BuildUpWork {
    #[serde(flatten)]
    pub raster: Stats,
    pub clipped_ambient: u64,
    pub clipped_diffuse: u64,
    pub clipped_full: u64,
}

/// What one render of `build-up` did.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct BuildUpStats {
    pub shading: Shading,
    pub triangles: u64,
    pub lights: u32,
    pub tone: Tone,
    pub work: BuildUpWork,
    /// What the whole model's plan left out.
    pub skipped: Vec<Skipped>,
}

fn build_up(session: &mut Session, p: BuildUp, screen: &Screen) -> Result<Rendered, Error> {
    crate::spec::validate(&p)?;
    let mesh = mesh_of(session, &p.scene.object())?;
    let renderer = renderer_for(session, screen)?;
    let mut r = renderer.borrow_mut();
    let mut work = BuildUpWork::default();
    let mut images = Vec::new();
    let mut skipped = Vec::new();
    for (k, (diffuse, specular)) in [(false, false), (true, false), (true, true)]
        .into_iter()
        .enumerate()
    {
        let terms = TeapotTerms {
            scene: p.scene.clone(),
            ambient: true,
            diffuse,
            specular,
            tone: p.tone,
        };
        let (raster, s) = draw_scene(
            &mut r,
            &terms.built(),
            &[&mesh],
            p.scene.shading,
            &p.scene.options(),
        )?;
        work.raster += raster;
        let (image, clipped) = r.to_image_tone(p.tone);
        *[
            &mut work.clipped_ambient,
            &mut work.clipped_diffuse,
            &mut work.clipped_full,
        ][k] = clipped;
        images.push(image);
        skipped = s;
    }
    Ok(Rendered {
        images,
        stats: stats_value(&BuildUpStats {
            shading: p.scene.shading,
            triangles: mesh.triangles.len() as u64,
            lights: p.scene.illumination.lights.len() as u32,
            tone: p.tone,
            work,
            skipped,
        })?,
    })
}

/// The parameters of `ambient-scene`: the ambient intensity `I_a` and each object's ambient
/// coefficient (the slide's `k_d` in `I = k_d·I_a`). The second image adds one light source,
/// for contrast.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct AmbientScene {
    pub ia: f64,
    pub teapot_ka: f64,
    pub cone_ka: f64,
    pub shading: Shading,
    pub tone: Tone,
}

impl Default for AmbientScene {
    fn default() -> Self {
        AmbientScene {
            ia: 1.0,
            teapot_ka: 0.6,
            cone_ka: 0.35,
            shading: Shading::Phong,
            tone: Tone::Clamp,
        }
    }
}

/// Largest accepted ambient intensity of the scene (a few times white, to show clipping).
pub const MAX_AMBIENT: f64 = 4.0;

impl Params for AmbientScene {
    fn spec() -> Kind {
        object(vec![
            field("ia", number(0.0, MAX_AMBIENT)),
            field("teapot_ka", number(0.0, 1.0)),
            field("cone_ka", number(0.0, 1.0)),
            field("shading", choice(&["flat", "gouraud", "phong", "exact"])),
            field("tone", tone_spec()),
        ])
    }
}

impl AmbientScene {
    /// The scene, with one light source (`lit`) or none.
    pub fn scene(&self, lit: bool) -> Scene {
        let material = |ka: f64, kd: f64, ks: f64| Material {
            ka: Rgb::grey(ka),
            kd: Rgb::grey(kd),
            ks: Rgb::grey(ks),
            ns: 30.0,
            ..Material::default()
        };
        let mut s = Scene {
            camera: Camera {
                position: [2.6, -12.0, 5.2],
                look_at: [1.7, 0.0, 1.25],
                up: [0.0, 0.0, 1.0],
                fov_deg: 36.0,
                near: 0.01,
            },
            ambient: Rgb::grey(self.ia),
            lights: if lit {
                three_lights()[..1].to_vec()
            } else {
                Vec::new()
            },
            objects: vec![
                Object::Teapot {
                    tessellation: 8,
                    normals: Default::default(),
                    material: "teapot".into(),
                },
                Object::Cone {
                    base: [4.3, 0.8, 0.0],
                    radius: 1.15,
                    height: 2.9,
                    tessellation: 48,
                    caps: true,
                    material: "cone".into(),
                },
            ],
            tone: self.tone,
            ..Scene::default()
        };
        s.materials
            .insert("teapot".into(), material(self.teapot_ka, 0.6, 0.3).into());
        s.materials
            .insert("cone".into(), material(self.cone_ka, 0.6, 0.2).into());
        s
    }
}

/// One object of the ambient scene and its ambient intensity `k_a·I_a`, the same at every point.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct AmbientObject {
    pub name: String,
    pub ka: f64,
    pub ambient: f64,
}

/// What one render of `ambient-scene` did (`work` over both images; `skipped`: the ambient-only
/// image's plan).
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct AmbientStats {
    pub objects: Vec<AmbientObject>,
    pub triangles: u64,
    pub tone: Tone,
    pub work: ToneWork,
    pub skipped: Vec<Skipped>,
}

fn ambient_scene(
    session: &mut Session,
    p: AmbientScene,
    screen: &Screen,
) -> Result<Rendered, Error> {
    crate::spec::validate(&p)?;
    let scene = p.scene(false);
    let meshes = scene
        .objects
        .iter()
        .map(|o| mesh_of(session, o))
        .collect::<Result<Vec<_>, _>>()?;
    let refs: Vec<&Mesh> = meshes.iter().map(|m| m.as_ref()).collect();
    let renderer = renderer_for(session, screen)?;
    let mut r = renderer.borrow_mut();
    let mut work = ToneWork::default();
    let (mut images, mut skipped) = (Vec::new(), Vec::new());
    for lit in [false, true] {
        let (raster, s) = draw_scene(&mut r, &p.scene(lit), &refs, p.shading, &Default::default())?;
        let (image, clipped) = r.to_image_tone(p.tone);
        work.raster += raster;
        work.clipped_pixels += clipped;
        images.push(image);
        if !lit {
            skipped = s;
        }
    }
    let object = |name: &str, ka: f64| AmbientObject {
        name: name.into(),
        ka,
        ambient: crate::shading::ambient(ka, p.ia),
    };
    Ok(Rendered {
        images,
        stats: stats_value(&AmbientStats {
            objects: vec![object("teapot", p.teapot_ka), object("cone", p.cone_ka)],
            triangles: meshes.iter().map(|m| m.triangles.len() as u64).sum(),
            tone: p.tone,
            work,
            skipped,
        })?,
    })
}
