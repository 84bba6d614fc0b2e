//! The catalog entries of the mapping part of the lecture (slides 99–134): textured,
//! bump-mapped, displaced and environment-mapped scenes drawn by the polygon renderer's
//! texturing path, the figures of the single algorithms (filters, scanning, the cylinder, bump
//! maps, displacement; [`super::mapping_figures`]) and the probes that read the slides' numbers
//! at a pixel ([`super::mapping_probes`]).
//!
//! Everything expensive is built once per session and kept under a key of what it was built
//! from — textures with their mip pyramid or summed-area table, bump maps, environment maps
//! (prefiltered or not), displaced meshes — so moving the camera or the light rebuilds nothing.
//! What a scene's detail does not need is not built, and says so in `skipped`.

use super::scenes::{mesh_of, renderer_for};
use super::{Rendered, SceneEntry, Screen, Session, TraceEntry};
use crate::error::Error;
use crate::geometry::Mesh;
use crate::raster::renderer::scene_lighting;
use crate::raster::surface_detail::{
    BumpLayer, Detail, DetailWork, EnvironmentLayer, Layer as BuiltLayer, SolidLayer, TextureLayer,
};
use crate::raster::texturing::Probe;
use crate::raster::{Camera, Interpolation, Options, Renderer, Shading, Stats};
use crate::scene::detail::{key_of, ImageSource, SceneMaterial};
use crate::scene::mapping::{LightAngles, MappingObject, Orbit};
use crate::scene::{Scene, Skipped};
use crate::shading::Rgb;
use crate::spec::{choice, field, integer, number, object, Kind, Params};
use glam::Vec3;
use serde::{Deserialize, Serialize};
use serde_json::Value;
use std::rc::Rc;

pub(super) fn scenes() -> Vec<SceneEntry> {
    let mut all = presets();
    all.extend(super::mapping_figures::scenes());
    all
}

pub(super) fn traces() -> Vec<TraceEntry> {
    let mut all = super::mapping_probes::traces();
    all.extend(super::mapping_horizon::traces());
    all
}

// ---------------------------------------------------------------------------------------------
// Building and keeping the detail

/// The surface detail of one material, built (or found) in the session.
#[derive(Default)]
pub(super) struct Built {
    texture: Option<Rc<TextureLayer>>,
    solid: Option<Rc<SolidLayer>>,
    bump: Option<Rc<BumpLayer>>,
    environment: Option<Rc<EnvironmentLayer>>,
    layers: Vec<Rc<BuiltLayer>>,
    kr: Vec3,
    /// Whether anything was built (else the plain model draws the object).
    pub(super) any: bool,
}

impl Built {
    pub(super) fn detail(&self) -> Detail<'_> {
        Detail {
            texture: self.texture.as_deref(),
            solid: self.solid.as_deref(),
            bump: self.bump.as_deref(),
            environment: self.environment.as_deref(),
            layers: self.layers.iter().map(|l| l.as_ref()).collect(),
            facets: None,
            kr: self.kr,
        }
    }

    pub(super) fn environment(&self) -> Option<&EnvironmentLayer> {
        self.environment.as_deref()
    }
}

fn rgb(c: Rgb) -> Vec3 {
    glam::DVec3::from(c.0).as_vec3()
}

/// The detail of material `m` (named `path`, `materials.wood`), each part built once and kept;
/// what the plan leaves out is pushed to `skipped`: a texture on a surface without ambient or
/// diffuse reflection, an environment map with `k_r = 0`, a bump map of scale 0, and the
/// pyramid or table a filter does not read.
pub(super) fn build(
    session: &mut Session,
    m: &SceneMaterial,
    path: &str,
    skipped: &mut Vec<Skipped>,
) -> Result<Built, Error> {
    let mut b = Built {
        kr: rgb(m.model.kr),
        ..Built::default()
    };
    if let Some(t) = &m.texture {
        if m.model.ka.max() <= 0.0 && m.model.kd.max() <= 0.0 {
            skipped.push(Skipped::new(
                &format!("{path}.texture"),
                "k_a = k_d = 0: the albedo it gives is never used",
            ));
        } else {
            let p = format!("{path}.texture");
            let layer = session.cached(&key_of("texture", t), || t.build(&p))?;
            for s in &layer.prepared.build_skips().0 {
                skipped.push(Skipped::new(
                    &format!("{} for {p}", s.work),
                    format!("the {} filter does not read it", t.filter.name()),
                ));
            }
            b.texture = Some(layer);
        }
    }
    if let Some(s) = &m.solid {
        let p = format!("{path}.solid");
        b.solid = Some(session.cached(&key_of("solid", s), || s.build(&p))?);
    }
    if let Some(bump) = &m.bump {
        if bump.scale == 0.0 {
            skipped.push(Skipped::new(
                &format!("{path}.bump"),
                "its scale is 0: N' = N everywhere",
            ));
        } else {
            let p = format!("{path}.bump");
            b.bump = Some(session.cached(&key_of("bump", bump), || bump.build(&p))?);
        }
    } else {
        skipped.push(Skipped::new(
            &format!("tangent frames for {path}"),
            "it has no bump map",
        ));
    }
    if let Some(e) = &m.environment {
        if m.model.kr.max() <= 0.0 {
            skipped.push(Skipped::new(
                &format!("{path}.environment"),
                "k_r = 0: the reflection is never used",
            ));
        } else {
            let p = format!("{path}.environment");
            b.environment = Some(session.cached(&key_of("environment", e), || e.build(&p))?);
        }
    }
    for (k, layer) in m.layers.iter().enumerate() {
        let p = format!("{path}.layers[{k}]");
        b.layers
            .push(session.cached(&key_of("layer", layer), || layer.build(&p))?);
    }
    b.any = b.texture.is_some()
        || b.solid.is_some()
        || b.bump.is_some()
        || b.environment.is_some()
        || !b.layers.is_empty();
    Ok(b)
}

/// The mesh an object is drawn with: its tessellation, displaced when its material has a
/// displacement map; kept in the session.
pub(super) fn displaced(
    session: &mut Session,
    base: Rc<Mesh>,
    base_key: &str,
    m: &SceneMaterial,
    path: &str,
) -> Result<Rc<Mesh>, Error> {
    match &m.displacement {
        None => Ok(base),
        Some(d) => {
            let key = format!("{base_key}|{}", key_of("displacement", d));
            let p = format!("{path}.displacement");
            session.cached(&key, || d.apply(&base, &p))
        }
    }
}

/// The work of a textured frame: the rasterizer's counts and the detail's, one flat record
/// that adds up over the bands of a frame.
#[derive(Debug, Clone, Default, PartialEq, Serialize, ts_rs::TS)]
pub struct TexturedWork {
    #[serde(flatten)]
    pub raster: Stats,
    #[serde(flatten)]
    pub detail: DetailWork,
}

/// One object to draw: its mesh, material and built detail.
pub(super) struct Drawable {
    pub mesh: Rc<Mesh>,
    pub material: SceneMaterial,
    pub built: Built,
}

/// Gathers the scene's objects with their meshes (as `meshes` gives them) and detail.
pub(super) fn drawables(
    session: &mut Session,
    scene: &Scene,
    meshes: Vec<(Rc<Mesh>, String)>,
    skipped: &mut Vec<Skipped>,
) -> Result<Vec<Drawable>, Error> {
    let mut out = Vec::with_capacity(meshes.len());
    for (k, (mesh, key)) in meshes.into_iter().enumerate() {
        let name = scene.objects.get(k).map_or("default", |o| o.material());
        let path = format!("materials.{name}");
        let material = scene.scene_material_of(k);
        let mesh = displaced(session, mesh, &key, &material, &path)?;
        let built = build(session, &material, &path, skipped)?;
        out.push(Drawable {
            mesh,
            material,
            built,
        });
    }
    Ok(out)
}

/// Draws `objects` into `r` (cleared first): those with detail by the texturing path, the
/// others as `shading` says; then, with `background`, the environment along the view ray of
/// every pixel no object covers.
#[allow(clippy::too_many_arguments)]
pub(super) fn draw(
    r: &mut Renderer,
    scene: &Scene,
    objects: &[Drawable],
    shading: Shading,
    options: &Options,
    interpolation: Interpolation,
    background: Option<&EnvironmentLayer>,
    mut probe: Option<&mut Probe>,
) -> Result<(TexturedWork, Vec<Skipped>), Error> {
    let (lighting, skipped) = scene_lighting(scene);
    r.clear();
    let mut work = TexturedWork::default();
    for o in objects {
        let coefficients = o.material.model.coefficients::<Vec3>();
        work.raster += if o.built.any || probe.is_some() {
            r.draw_textured(
                &o.mesh,
                &coefficients,
                &o.built.detail(),
                &scene.camera,
                &lighting,
                options,
                interpolation,
                &mut work.detail,
                probe.as_deref_mut(),
            )?
        } else {
            r.draw(
                &o.mesh,
                &coefficients,
                &scene.camera,
                &lighting,
                shading,
                options,
            )?
        };
    }
    if let Some(env) = background {
        work.detail.background_lookups += r.fill_background(&scene.camera, env);
    }
    Ok((work, skipped))
}

// ---------------------------------------------------------------------------------------------
// The mapping scene and its presets

/// One object under one directional light with one material and its surface detail, seen by
/// an orbiting camera: the scene behind every banded mapping widget. The presets below are this
/// scene with their own defaults (`illum render --scene bump-strawberry`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct MappingScene {
    pub object: MappingObject,
    /// Absent: the object's own ([`MappingObject::default_tessellation`]).
    pub tessellation: Option<u32>,
    pub orbit: Orbit,
    /// Where the one directional light is.
    pub light: LightAngles,
    pub light_intensity: f64,
    /// The ambient intensity `I_a`.
    pub ambient: f64,
    pub material: SceneMaterial,
    /// Show the material's environment where no object is (the enclosing universe).
    pub background: bool,
    pub interpolation: Interpolation,
    pub cull_back_faces: bool,
}

impl Default for MappingScene {
    fn default() -> Self {
        MappingScene {
            object: MappingObject::Teapot,
            tessellation: None,
            orbit: Orbit::default(),
            light: LightAngles::default(),
            light_intensity: 1.0,
            ambient: 1.0,
            material: SceneMaterial::default(),
            background: false,
            interpolation: Interpolation::Perspective,
            cull_back_faces: true,
        }
    }
}

impl Params for MappingScene {
    fn spec() -> Kind {
        object(vec![
            field("object", choice(&MappingObject::NAMES)),
            field("tessellation", crate::spec::optional(integer(1, 1024))),
            field("orbit", Orbit::spec()),
            field("light", LightAngles::spec()),
            field("light_intensity", number(0.0, crate::light::MAX_INTENSITY)),
            field("ambient", number(0.0, crate::light::MAX_INTENSITY)),
            field("material", SceneMaterial::spec()),
            field("background", Kind::Boolean),
            field("interpolation", choice(&["perspective", "affine"])),
            field("cull_back_faces", Kind::Boolean),
        ])
    }

    fn check(&self) -> Result<(), Error> {
        self.material.check("material")?;
        if self.background && self.material.environment.is_none() {
            return Err(Error::param(
                "background",
                "needs material.environment (the background shows it)",
            ));
        }
        Ok(())
    }
}

/// The material's name in the scene a mapping scene makes.
const MATERIAL: &str = "material";

impl MappingScene {
    pub fn tessellation(&self) -> u32 {
        self.tessellation
            .unwrap_or_else(|| self.object.default_tessellation())
    }

    pub fn camera(&self) -> Camera {
        self.orbit.camera(self.object)
    }

    /// The scene description of this scene (its object as the plan sees it).
    pub fn scene(&self) -> Scene {
        let mut s = Scene {
            camera: self.camera(),
            ambient: Rgb::grey(self.ambient),
            lights: vec![crate::light::Light::Directional {
                direction: self.light.direction(),
                intensity: Rgb::grey(self.light_intensity),
            }],
            objects: vec![self.object.stand_in(MATERIAL)],
            ..Scene::default()
        };
        s.materials.insert(MATERIAL.into(), self.material.clone());
        s
    }

    /// The object's mesh (kept in the session) and its key.
    pub(super) fn mesh(&self, session: &mut Session) -> Result<(Rc<Mesh>, String), Error> {
        let key = format!("mapping-mesh:{:?}:{}", self.object, self.tessellation());
        let (object, n) = (self.object, self.tessellation());
        Ok((session.cached(&key, || object.mesh(n))?, key))
    }

    pub fn options(&self) -> Options {
        Options {
            cull_back_faces: self.cull_back_faces,
        }
    }
}

/// What a mapping scene's frame did.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct MappingStats {
    pub triangles: u64,
    pub work: TexturedWork,
    pub skipped: Vec<Skipped>,
}

/// Draws a mapping scene into `r` (the probe's or the session's renderer).
pub(super) fn draw_mapping(
    session: &mut Session,
    p: &MappingScene,
    r: &mut Renderer,
    probe: Option<&mut Probe>,
) -> Result<MappingStats, Error> {
    crate::spec::validate(p)?;
    let scene = p.scene();
    let mut skipped = Vec::new();
    let mesh = p.mesh(session)?;
    let objects = drawables(session, &scene, vec![mesh], &mut skipped)?;
    let background = if p.background {
        objects[0].built.environment().cloned()
    } else {
        None
    };
    let (work, plan_skipped) = draw(
        r,
        &scene,
        &objects,
        Shading::Phong,
        &p.options(),
        p.interpolation,
        background.as_ref(),
        probe,
    )?;
    skipped.extend(plan_skipped);
    Ok(MappingStats {
        triangles: objects[0].mesh.triangles.len() as u64,
        work,
        skipped,
    })
}

fn render_mapping(
    session: &mut Session,
    p: &MappingScene,
    screen: &Screen,
) -> Result<Rendered, Error> {
    let renderer = renderer_for(session, screen)?;
    let mut r = renderer.borrow_mut();
    let stats = draw_mapping(session, p, &mut r, None)?;
    Ok(Rendered {
        images: vec![r.to_image()],
        stats: serde_json::to_value(&stats).map_err(|e| Error::Invalid(e.to_string()))?,
    })
}

/// `base` with the fields of `given` (both JSON objects) set over it: objects field by field,
/// except tagged objects of another type (`{"type": "coin"}` replaces a `grid` whole), and
/// everything else whole.
fn overlay(base: &mut Value, given: &Value) {
    match (base, given) {
        (Value::Object(b), Value::Object(g)) => {
            let retyped = g.get("type").is_some_and(|t| b.get("type") != Some(t));
            if retyped {
                *b = g.clone();
                return;
            }
            for (k, v) in g {
                match b.get_mut(k) {
                    Some(slot) if slot.is_object() && v.is_object() => overlay(slot, v),
                    _ => {
                        b.insert(k.clone(), v.clone());
                    }
                }
            }
        }
        (b, g) => *b = g.clone(),
    }
}

/// A preset: the mapping scene with its own defaults. A field a request leaves out takes the
/// preset's value (nested objects field by field), not the plain scene's.
macro_rules! preset {
    ($(#[$doc:meta])* $name:ident, $default:expr) => {
        $(#[$doc])*
        #[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
        #[serde(transparent)]
        pub struct $name(pub MappingScene);

        impl Default for $name {
            fn default() -> Self {
                $name($default)
            }
        }

        impl<'de> Deserialize<'de> for $name {
            fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
                let given = Value::deserialize(d)?;
                let mut v = serde_json::to_value(Self::default().0).map_err(serde::de::Error::custom)?;
                overlay(&mut v, &given);
                serde_json::from_value(v).map($name).map_err(serde::de::Error::custom)
            }
        }

        impl Params for $name {
            fn spec() -> Kind {
                MappingScene::spec()
            }
            fn check(&self) -> Result<(), Error> {
                self.0.check()
            }
        }

        impl AsRef<MappingScene> for $name {
            fn as_ref(&self) -> &MappingScene {
                &self.0
            }
        }
    };
}

fn run<P: AsRef<MappingScene>>(
    session: &mut Session,
    p: P,
    screen: &Screen,
) -> Result<Rendered, Error> {
    render_mapping(session, p.as_ref(), screen)
}

use super::mapping_presets as pr;

preset!(
    /// `envmap`: a mirror-like teapot in the procedural sky, shown behind it.
    Envmap, pr::envmap());
preset!(
    /// `texture-samples`: a textured object (bricks on the teapot).
    TextureSamples, pr::texture_samples());
preset!(
    /// `solid-texture`: an object cut open, carved out of wood.
    SolidScene, pr::solid());
preset!(BumpGrid, pr::bump_grid());
preset!(BumpSphere, pr::bump_sphere());
preset!(BumpStrawberry, pr::bump_strawberry());
preset!(BumpCoin, pr::bump_coin());
preset!(BumpGrazing, pr::bump_grazing());
preset!(BumpSilhouette, pr::bump_silhouette());
preset!(BumpShadows, pr::bump_shadows());
preset!(BumpBackSide, pr::bump_back_side());
preset!(MultiDirt, pr::multi_dirt());
preset!(MultiLightMap, pr::multi_light_map());
preset!(MultiBump, pr::multi_bump());
preset!(MultiAnnotations, pr::multi_annotations());
preset!(MultiBumpEnvTexture, pr::multi_bump_env_texture());

/// The entry of a preset.
macro_rules! entry {
    ($ty:ty, $name:expr, $about:expr) => {
        SceneEntry::new::<$ty>($name, $about, &["image"], true, run::<$ty>)
    };
}

fn presets() -> Vec<SceneEntry> {
    vec![
        SceneEntry::new::<MappingScene>(
            "mapping-scene",
            "one object with a material's surface detail (texture, solid texture, bump, environment, layers, displacement) under one light, orbiting camera",
            &["image"],
            true,
            |s, p, screen| render_mapping(s, &p, screen),
        ),
        entry!(Envmap, "envmap", "environment mapping: a reflective object looks its reflection up in a sphere, cube or latitude-longitude map, R = 2(N·V)N − V"),
        entry!(TextureSamples, "texture-samples", "a texture-mapped object: image, filter, wrap and M_T"),
        entry!(SolidScene, "solid-texture", "an object cut open, its colour a solid texture T(x, y, z) (wood, marble, foam)"),
        entry!(BumpGrid, "bump-grid", "bump mapping example: a grid of ridges on a plane"),
        entry!(BumpSphere, "bump-sphere", "bump mapping example: a sphere with a grid of ridges"),
        entry!(BumpStrawberry, "bump-strawberry", "bump mapping example: a strawberry-like skin of pits"),
        entry!(BumpCoin, "bump-coin", "bump mapping example: a coin's relief"),
        entry!(BumpGrazing, "bump-grazing", "bump mapping problem: raised buttons seen at a grazing angle look flat (repair: parallax)"),
        entry!(BumpSilhouette, "bump-silhouette", "bump mapping problem: the outline stays smooth (repair: displacement mapping)"),
        entry!(BumpShadows, "bump-shadows", "bump mapping problem: bumps cast no shadows under a low light (repair: bump shadows)"),
        entry!(BumpBackSide, "bump-back-side", "bump mapping problem: bumps lit where the surface faces away from the light (repair: back-side factor)"),
        entry!(MultiDirt, "multitexture-dirt", "multitexturing: texture + dirt"),
        entry!(MultiLightMap, "multitexture-light-map", "multitexturing: texture + light map"),
        entry!(MultiBump, "multitexture-bump", "multitexturing: texture + bump map"),
        entry!(MultiAnnotations, "multitexture-annotations", "multitexturing: photo + annotations"),
        entry!(MultiBumpEnvTexture, "multitexture-bump-env-texture", "multitexturing: bump + environment + texture mapping"),
    ]
}

/// The scene-file entry's textured path: every object with its material's detail (and
/// displacement), the rest by `shading`.
pub(super) fn scene_file(
    session: &mut Session,
    scene: &Scene,
    shading: Shading,
    options: &Options,
    screen: &Screen,
) -> Result<Rendered, Error> {
    let mut meshes = Vec::with_capacity(scene.objects.len());
    for o in &scene.objects {
        meshes.push((mesh_of(session, o)?, format!("mesh:{}", o.mesh_key())));
    }
    let mut skipped = Vec::new();
    let objects = drawables(session, scene, meshes, &mut skipped)?;
    let renderer = renderer_for(session, screen)?;
    let mut r = renderer.borrow_mut();
    let (work, plan) = draw(
        &mut r,
        scene,
        &objects,
        shading,
        options,
        Interpolation::Perspective,
        None,
        None,
    )?;
    skipped.extend(plan);
    #[derive(Serialize)]
    struct FileStats {
        shading: Shading,
        objects: u64,
        triangles: u64,
        work: TexturedWork,
        skipped: Vec<Skipped>,
    }
    let stats = FileStats {
        shading,
        objects: objects.len() as u64,
        triangles: objects.iter().map(|o| o.mesh.triangles.len() as u64).sum(),
        work,
        skipped,
    };
    Ok(Rendered {
        images: vec![r.to_image()],
        stats: serde_json::to_value(&stats).map_err(|e| Error::Invalid(e.to_string()))?,
    })
}

/// Whether any material of the scene has surface detail or a displacement map.
pub(super) fn has_detail(scene: &Scene) -> bool {
    scene
        .materials
        .values()
        .any(|m| m.has_detail() || m.displacement.is_some())
}

/// Decodes an image source (a widget's upload) without drawing anything: its size, or the
/// one-line reason it was refused.
pub(super) fn check_image(source: &ImageSource) -> Result<(u32, u32), Error> {
    let t = source.colour("image", None)?;
    Ok((t.width(), t.height()))
}
