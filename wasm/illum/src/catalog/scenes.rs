//! The scenes of the catalog.

use super::{Rendered, SceneEntry, Screen, Session};
use crate::error::Error;
use crate::geometry::Mesh;
use crate::measure::compare::compare_frames;
use crate::raster::{draw_scene, render_meshes, Options, Renderer};
use crate::raster::{Shading, Stats};
use crate::scene::lambert_sphere::{self, LambertSphere};
use crate::scene::polygon::PolygonScene;
use crate::scene::{Object, Scene, Skipped};
use crate::spec::{choice, field, list, number, object, Kind, Params};
use serde::{Deserialize, Serialize};
use serde_json::{json, Value};
use std::cell::RefCell;
use std::rc::Rc;

pub(super) fn all() -> Vec<SceneEntry> {
    vec![
        SceneEntry::new::<LambertSphere>(
            "lambert-sphere",
            "a unit sphere under one directional light, I = k_a·I_a + k_d·I_l·(N·L), n×n samples per pixel",
            &["image"],
            true,
            lambert,
        ),
        SceneEntry::new::<PolygonScene>(
            "polygon-scene",
            "one mesh (teapot, sphere or cylinder) shaded flat, Gouraud, Phong or with exact normals",
            &["image"],
            true,
            polygon,
        ),
        SceneEntry::new::<PolygonScene>(
            "teapot",
            "the polygon scene with the Utah teapot",
            &["image"],
            true,
            polygon,
        )
        .fixing(json!({"mesh": "teapot"})),
        SceneEntry::new::<SceneFile>(
            "scene-file",
            "a scene description (ARCHITECTURE.md \"Scene files\"), every object drawn by the polygon renderer",
            &["image"],
            true,
            scene_file,
        ),
        SceneEntry::new::<ShadingCompare>(
            "shading-compare",
            "flat, Gouraud and Phong shading of one mesh, each beside its difference from the exact-normal reference",
            &["method", "difference", "…"],
            false,
            shading_compare,
        ),
    ]
}

pub(super) fn stats_value(s: &impl Serialize) -> Result<Value, Error> {
    serde_json::to_value(s).map_err(|e| Error::Invalid(e.to_string()))
}

fn lambert(_: &mut Session, p: LambertSphere, screen: &Screen) -> Result<Rendered, Error> {
    let out = lambert_sphere::render(&p, screen.width, screen.height, screen.rows()?)?;
    Ok(Rendered {
        images: vec![out.to_image()],
        stats: stats_value(&out.stats)?,
    })
}

/// The tessellation of `object`, built once per session and kept while only lights, camera or
/// material change.
fn mesh_of(session: &mut Session, object: &Object) -> Result<Rc<Mesh>, Error> {
    session.cached(&format!("mesh:{}", object.mesh_key()), || {
        object.tessellate()
    })
}

/// What one render of the polygon scene did.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct PolygonStats {
    pub shading: Shading,
    pub tessellation: u32,
    /// Triangles of the mesh.
    pub triangles: u64,
    pub work: Stats,
    pub skipped: Vec<Skipped>,
}

/// A renderer for `screen` kept in the session, so that frame after frame reuses its buffers.
pub(super) fn renderer_for(
    session: &mut Session,
    screen: &Screen,
) -> Result<Rc<RefCell<Renderer>>, Error> {
    let rows = screen.rows()?;
    let key = format!(
        "renderer:{}x{}:{}-{}",
        screen.width, screen.height, rows.begin, rows.end
    );
    session.cached(&key, || {
        Renderer::new(screen.width, screen.height, rows).map(RefCell::new)
    })
}

fn polygon(session: &mut Session, p: PolygonScene, screen: &Screen) -> Result<Rendered, Error> {
    crate::spec::validate(&p)?;
    let mesh = mesh_of(session, &p.object())?;
    let renderer = renderer_for(session, screen)?;
    let mut r = renderer.borrow_mut();
    let (work, skipped) = draw_scene(&mut r, &p.scene(), &[&mesh], p.shading, &p.options())?;
    Ok(Rendered {
        images: vec![r.to_image()],
        stats: stats_value(&PolygonStats {
            shading: p.shading,
            tessellation: p.tessellation(),
            triangles: mesh.triangles.len() as u64,
            work,
            skipped,
        })?,
    })
}

/// The parameters of `shading-compare`: the polygon scene, the methods to show (each with its
/// difference image) and the gain of the difference images.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct ShadingCompare {
    pub scene: PolygonScene,
    pub methods: Vec<Shading>,
    /// A difference of `1/gain` shows at full colour.
    pub gain: f64,
}

impl Default for ShadingCompare {
    fn default() -> Self {
        ShadingCompare {
            scene: PolygonScene::default(),
            methods: vec![Shading::Flat, Shading::Gouraud, Shading::Phong],
            gain: 4.0,
        }
    }
}

impl Params for ShadingCompare {
    fn spec() -> Kind {
        object(vec![
            field("scene", PolygonScene::spec()),
            field(
                "methods",
                list(choice(&["flat", "gouraud", "phong", "exact"]), 4),
            ),
            field("gain", number(0.0, 1000.0)),
        ])
    }

    fn check(&self) -> Result<(), Error> {
        if self.methods.is_empty() {
            return Err(Error::param("methods", "give one to four shading methods"));
        }
        self.scene.check()
    }
}

/// One method's numbers in [`CompareStats`].
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct MethodStats {
    pub shading: Shading,
    /// Against the exact-normal reference, over the covered pixels
    /// ([`crate::measure::compare::covered_rmse`]).
    pub rmse: f64,
    /// The brightest covered pixel ([`crate::raster::Frame::peak`]).
    pub peak: f32,
    pub ms: f64,
    pub covered_pixels: u64,
    pub stats: Stats,
}

/// What `shading-compare` did.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct CompareStats {
    pub reference_ms: f64,
    /// The brightest covered pixel of the exact-normal reference.
    pub reference_peak: f32,
    pub triangles: u64,
    pub methods: Vec<MethodStats>,
}

/// Each method and its difference against the exact-normal reference: images come as
/// `[method₀, difference₀, method₁, difference₁, …]`; the mesh is kept in the session and the
/// reference is rendered once.
fn shading_compare(
    session: &mut Session,
    p: ShadingCompare,
    screen: &Screen,
) -> Result<Rendered, Error> {
    let (w, h) = (screen.width, screen.height);
    let rows = screen.rows()?;
    let mesh = mesh_of(session, &p.scene.object())?;
    let t0 = session.now();
    let reference = p.scene.render_mesh(&mesh, Shading::Exact, w, h, rows)?;
    let reference_ms = (session.now() - t0) * 1e3;
    let mut images = Vec::new();
    let mut methods = Vec::new();
    for &shading in &p.methods {
        let t0 = session.now();
        let f = p.scene.render_mesh(&mesh, shading, w, h, rows)?;
        let ms = (session.now() - t0) * 1e3;
        let (stats, peak) = (f.stats, f.peak());
        let c = compare_frames(f, reference.clone());
        images.push(c.frame.to_image());
        images.push(c.difference_image(p.gain as f32));
        methods.push(MethodStats {
            shading,
            rmse: c.rmse,
            peak,
            ms,
            covered_pixels: c.covered_pixels,
            stats,
        });
    }
    Ok(Rendered {
        images,
        stats: stats_value(&CompareStats {
            reference_ms,
            reference_peak: reference.peak(),
            triangles: mesh.triangles.len() as u64,
            methods,
        })?,
    })
}

/// The parameters of `scene-file`: a scene description and how the rasterizer draws it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct SceneFile {
    pub scene: Scene,
    pub shading: Shading,
    pub cull_back_faces: bool,
}

impl Default for SceneFile {
    fn default() -> Self {
        SceneFile {
            scene: Scene {
                objects: vec![Object::Teapot {
                    tessellation: 8,
                    normals: Default::default(),
                    material: crate::scene::object::DEFAULT_MATERIAL.into(),
                }],
                ..Scene::default()
            },
            shading: Shading::Phong,
            cull_back_faces: true,
        }
    }
}

impl Params for SceneFile {
    fn spec() -> Kind {
        object(vec![
            field("scene", Scene::spec()),
            field("shading", choice(&["flat", "gouraud", "phong", "exact"])),
            field("cull_back_faces", Kind::Boolean),
        ])
    }

    fn check(&self) -> Result<(), Error> {
        self.scene.check()
    }
}

/// What one render of a scene file did.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct SceneFileStats {
    pub shading: Shading,
    pub objects: u64,
    /// Triangles of all tessellations.
    pub triangles: u64,
    pub work: Stats,
    pub skipped: Vec<Skipped>,
}

fn scene_file(session: &mut Session, p: SceneFile, screen: &Screen) -> Result<Rendered, Error> {
    let rows = screen.rows()?;
    let meshes = p
        .scene
        .objects
        .iter()
        .map(|o| mesh_of(session, o))
        .collect::<Result<Vec<_>, _>>()?;
    let refs: Vec<&Mesh> = meshes.iter().map(|m| m.as_ref()).collect();
    let options = Options {
        cull_back_faces: p.cull_back_faces,
    };
    let frame = render_meshes(
        &p.scene,
        &refs,
        p.shading,
        &options,
        screen.width,
        screen.height,
        rows,
    )?;
    Ok(Rendered {
        images: vec![frame.to_image()],
        stats: stats_value(&SceneFileStats {
            shading: p.shading,
            objects: meshes.len() as u64,
            triangles: meshes.iter().map(|m| m.triangles.len() as u64).sum(),
            work: frame.stats,
            skipped: frame.skipped,
        })?,
    })
}
