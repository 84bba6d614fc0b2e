//! The ray-tracing entries of the catalog (slides 36–54 and the ray-traced slides of the
//! illumination part): the Whitted tracer on a scene description with its options, built-in
//! presets for the widgets, the path tracer beside it, the ray tree and the algorithm's steps of
//! one pixel, the diagrams of slides 42–48 and the light a pointer drags. The entries of the
//! intersection slides (55–62) are in [`super::intersect`].

use super::{Rendered, SceneEntry, Screen, Session, TraceEntry};
use crate::error::Error;
use crate::image::{from_rgb_tone, RgbaImage, Rows};
use crate::light::Light;
use crate::ray::diagram::{diagram, DiagramRequest};
use crate::ray::path::{PathTracer, MAX_PATHS};
use crate::ray::primary::Eye;
use crate::ray::side_view::{side_view, SideView};
use crate::ray::tree::{algorithm_steps, AlgorithmStep};
use crate::ray::world::Normalised;
use crate::ray::{Geometry, RayNode, TraceOptions, TraceWork, Tracer, World};
use crate::scene::{plan, presets, Scene, Skipped};
use crate::shading::Rgb;
use crate::spec::{field, integer, number, object, Kind, Params};
use glam::{DVec3, Vec3};
use serde::{Deserialize, Serialize};
use std::rc::Rc;

pub(super) fn scenes() -> Vec<SceneEntry> {
    let traced = |name, about| SceneEntry::new::<RayTrace>(name, about, &["image"], true, raytrace);
    let preset = |scene: Scene| RayTrace {
        scene,
        options: TraceOptions::default(),
    };
    let mut v = vec![
        traced(
            "raytrace",
            "the Whitted ray tracer on a scene description: mirror and glass spheres over a checkered plane under three lights by default",
        ),
        traced("raytrace-light-sources", "a ball and a box under a directional (light 0), a point (1) and an area light (2)")
            .presetting(preset(presets::light_sources())),
        traced("raytrace-effects", "a ball before a wall, with the materials matte, shiny, glass and mirror for it (object 3)")
            .presetting(preset(presets::effects())),
        traced("raytrace-aspects", "spheres going back into fog under an attenuated point light (light 0) or a Warn spotlight (light 1)")
            .presetting(preset(presets::aspects())),
        SceneEntry::new::<GlobalIllumination>(
            "global-illumination",
            "the box room by the Whitted tracer and by the path tracer (true global illumination), and their difference",
            &["whitted", "path", "difference"],
            true,
            global_illumination,
        ),
    ];
    v.extend(super::intersect::scenes());
    v
}

pub(super) fn traces() -> Vec<TraceEntry> {
    let mut v = vec![
        TraceEntry::new::<RayTreeRequest, _>(
            "ray-tree",
            "query: the ray tree of one pixel, the steps of the basic algorithm in the slide's order, and the side view",
            ray_tree,
        ),
        TraceEntry::new::<DiagramRequest, _>(
            "ray-diagram",
            "query: the diagrams of slides 42–48 (N, V, L, H, R, T, the shadow feeler's s, total internal reflection) traced in a side view",
            |_, r: DiagramRequest| diagram(&r),
        ),
        TraceEntry::new::<LightDrag, _>(
            "light-at-pixel",
            "query: a light of a ray-traced scene moved over the surface point under a pixel",
            light_at_pixel,
        ),
    ];
    v.extend(super::intersect::traces());
    v
}

/// Which catalog scene renders a scene file: the ray tracer when it has reflective,
/// transparent, checkered or shadowing content (something can block a light), the polygon
/// renderer (`scene-file`) otherwise.
pub fn renderer_for(scene: &Scene) -> &'static str {
    let p = plan(scene);
    let checkered = (0..scene.objects.len()).any(|k| scene.material_of(k).checker.is_some());
    if p.reflection || p.refraction || checkered || p.shadows.iter().any(|&s| s) {
        "raytrace"
    } else {
        "scene-file"
    }
}

/// The parameters of `raytrace` and its presets: a scene description and the tracer's options.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct RayTrace {
    pub scene: Scene,
    pub options: TraceOptions,
}

impl Default for RayTrace {
    fn default() -> Self {
        RayTrace {
            scene: presets::spheres(),
            options: TraceOptions::default(),
        }
    }
}

impl Params for RayTrace {
    fn spec() -> Kind {
        object(vec![
            field("scene", Scene::spec()),
            field("options", TraceOptions::spec()),
        ])
    }

    fn check(&self) -> Result<(), Error> {
        self.scene.check()
    }
}

/// What a ray-traced frame (or band) did.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct RayTraceStats {
    pub objects: u64,
    pub lights: u64,
    /// n of the n × n samples per pixel, and the progressive block side.
    pub samples: u32,
    pub block: u32,
    pub work: TraceWork,
    pub skipped: Vec<Skipped>,
    /// Materials whose `k_d + k_r + k_t` exceeded 1 and were scaled to 1.
    pub normalised: Vec<Normalised>,
}

/// The shapes of `scene`, built once per session while only camera, lights and materials change.
pub(super) fn geometry_of(session: &mut Session, scene: &Scene) -> Result<Rc<Geometry>, Error> {
    session.cached(&Geometry::key(scene), || Geometry::from_scene(scene))
}

fn raytrace(session: &mut Session, p: RayTrace, screen: &Screen) -> Result<Rendered, Error> {
    let rows = screen.rows()?;
    let geometry = geometry_of(session, &p.scene)?;
    let world = World::of_scene(&geometry, &p.scene);
    let tracer = Tracer::new(&world, &p.scene, p.options);
    let (image, work) = tracer.render(screen.width, screen.height, rows);
    let stats = RayTraceStats {
        objects: p.scene.objects.len() as u64,
        lights: p.scene.lights.len() as u64,
        samples: p.options.samples,
        block: p.options.block,
        work,
        skipped: tracer.skipped().to_vec(),
        normalised: world.normalised.clone(),
    };
    Ok(Rendered {
        images: vec![image],
        stats: super::scenes::stats_value(&stats)?,
    })
}

/// The parameters of `global-illumination`: the scene, the options of both tracers, the paths
/// per pixel and the gain of the difference image.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct GlobalIllumination {
    pub scene: Scene,
    pub options: TraceOptions,
    pub paths: u32,
    /// A difference of `1/gain` shows at full colour.
    pub gain: f64,
}

impl Default for GlobalIllumination {
    fn default() -> Self {
        GlobalIllumination {
            scene: presets::cornell(),
            options: TraceOptions {
                background: Rgb::grey(0.0),
                ..TraceOptions::default()
            },
            paths: 16,
            gain: 2.0,
        }
    }
}

impl Params for GlobalIllumination {
    fn spec() -> Kind {
        object(vec![
            field("scene", Scene::spec()),
            field("options", TraceOptions::spec()),
            field("paths", integer(1, MAX_PATHS as u64)),
            field("gain", number(0.0, 1000.0)),
        ])
    }

    fn check(&self) -> Result<(), Error> {
        self.scene.check()
    }
}

/// The work of both tracers (every field adds up over the bands).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, ts_rs::TS)]
pub struct GlobalWork {
    pub whitted_rays: u64,
    pub whitted_shadow: u64,
    pub paths: u64,
    /// Bounces of the paths (diffuse and mirror reflections, transmissions).
    pub path_bounces: u64,
    pub path_shadow: u64,
}

#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct GlobalStats {
    pub paths: u32,
    pub work: GlobalWork,
    pub skipped: Vec<Skipped>,
}

fn global_illumination(
    session: &mut Session,
    p: GlobalIllumination,
    screen: &Screen,
) -> Result<Rendered, Error> {
    let rows = screen.rows()?;
    let geometry = geometry_of(session, &p.scene)?;
    let world = World::of_scene(&geometry, &p.scene);
    let whitted = Tracer::new(&world, &p.scene, p.options);
    let (w, ww) = whitted.trace(screen.width, screen.height, rows);
    let (g, pw) = PathTracer::new(&world, &p.scene, p.options).trace(
        screen.width,
        screen.height,
        rows,
        p.paths,
    );
    let tone = |v: &[Vec3]| from_rgb_tone(screen.width, rows.len(), v, p.scene.tone).0;
    let images = vec![
        tone(&w),
        tone(&g),
        difference(screen.width, rows, &g, &w, p.gain as f32),
    ];
    let work = GlobalWork {
        whitted_rays: ww.primary + ww.reflection + ww.refraction,
        whitted_shadow: ww.shadow,
        paths: pw.primary,
        path_bounces: pw.reflection + pw.refraction,
        path_shadow: pw.shadow,
    };
    let stats = GlobalStats {
        paths: p.paths,
        work,
        skipped: whitted.skipped().to_vec(),
    };
    Ok(Rendered {
        images,
        stats: super::scenes::stats_value(&stats)?,
    })
}

/// `gain·(a − b)` in luminance: red where `a` is brighter, blue where darker.
fn difference(width: u32, rows: Rows, a: &[Vec3], b: &[Vec3], gain: f32) -> RgbaImage {
    let lum = |v: Vec3| 0.2126 * v.x + 0.7152 * v.y + 0.0722 * v.z;
    let d: Vec<Vec3> = a
        .iter()
        .zip(b)
        .map(|(x, y)| {
            let e = (lum(*x) - lum(*y)) * gain;
            if e >= 0.0 {
                Vec3::new(e, 0.25 * e, 0.1 * e)
            } else {
                Vec3::new(-0.1 * e, -0.35 * e, -e)
            }
        })
        .collect();
    crate::image::from_rgb(width, rows.len(), &d)
}

/// The parameters of the `ray-tree` query: a ray-traced scene and a pixel of its frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct RayTreeRequest {
    pub scene: Scene,
    pub options: TraceOptions,
    pub width: u32,
    pub height: u32,
    pub x: u32,
    pub y: u32,
}

impl Default for RayTreeRequest {
    fn default() -> Self {
        RayTreeRequest {
            scene: presets::spheres(),
            options: TraceOptions::default(),
            width: 512,
            height: 384,
            x: 322,
            y: 241,
        }
    }
}

impl Params for RayTreeRequest {
    fn spec() -> Kind {
        let side = crate::image::MAX_SIDE as u64;
        object(vec![
            field("scene", Scene::spec()),
            field("options", TraceOptions::spec()),
            field("width", integer(1, side)),
            field("height", integer(1, side)),
            field("x", integer(0, side - 1)),
            field("y", integer(0, side - 1)),
        ])
    }

    fn check(&self) -> Result<(), Error> {
        self.scene.check()?;
        for (name, v, limit) in [("x", self.x, self.width), ("y", self.y, self.height)] {
            if v >= limit {
                return Err(Error::param(
                    name,
                    format!("must be a pixel of the frame, below {limit}, got {v}"),
                ));
            }
        }
        Ok(())
    }
}

/// The ray tree of one pixel with the algorithm's steps and the side view.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct RayTreeAnswer {
    pub pixel: [u32; 2],
    pub tree: RayNode,
    pub steps: Vec<AlgorithmStep>,
    pub side: SideView,
    pub nodes: u32,
    pub depth: u32,
    pub work: TraceWork,
}

fn ray_tree(session: &mut Session, r: RayTreeRequest) -> Result<RayTreeAnswer, Error> {
    let geometry = geometry_of(session, &r.scene)?;
    let world = World::of_scene(&geometry, &r.scene);
    let tracer = Tracer::new(&world, &r.scene, r.options);
    let (tree, work) = tracer.tree(r.width, r.height, r.x, r.y);
    let nodes = tree.nodes();
    Ok(RayTreeAnswer {
        pixel: [r.x, r.y],
        steps: algorithm_steps(&tree),
        side: side_view(&r.scene, &geometry, &tree),
        nodes: nodes.len() as u32,
        depth: nodes.iter().map(|n| n.depth).max().unwrap_or(0),
        work,
        tree,
    })
}

/// The parameters of `light-at-pixel`: a scene, a pixel of its `width × height` frame, and
/// which light to move there.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct LightDrag {
    pub scene: Scene,
    pub width: u32,
    pub height: u32,
    pub x: f64,
    pub y: f64,
    pub light: u32,
}

impl Default for LightDrag {
    fn default() -> Self {
        LightDrag {
            scene: presets::light_sources(),
            width: 256,
            height: 192,
            x: 128.0,
            y: 96.0,
            light: 0,
        }
    }
}

impl Params for LightDrag {
    fn spec() -> Kind {
        let side = crate::image::MAX_SIDE as u64;
        object(vec![
            field("scene", Scene::spec()),
            field("width", integer(1, side)),
            field("height", integer(1, side)),
            field("x", number(-1e6, 1e6)),
            field("y", number(-1e6, 1e6)),
            field("light", integer(0, crate::scene::MAX_LIGHTS as u64 - 1)),
        ])
    }

    fn check(&self) -> Result<(), Error> {
        self.scene.check()?;
        if self.light as usize >= self.scene.lights.len() {
            return Err(Error::param(
                "light",
                format!("the scene has {} lights", self.scene.lights.len()),
            ));
        }
        Ok(())
    }
}

/// The light moved, and the surface point under the pixel (none: keep the light as it is).
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct LightMoved {
    pub light: Option<Light>,
    pub point: Option<[f64; 3]>,
}

/// The surface point `P` under the pixel; then a point, spot or area light keeps its height and
/// moves to stand over `P` (a spot aims at `P`), a directional light comes from `P` raised by
/// 4 units as seen from the camera's target.
fn light_at_pixel(session: &mut Session, d: LightDrag) -> Result<LightMoved, Error> {
    let geometry = geometry_of(session, &d.scene)?;
    let eye = Eye::new(&d.scene.camera, d.width, d.height);
    let ray = eye.ray(d.x, d.y);
    let Some(h) = geometry.closest(&ray, 0.0, f64::INFINITY, &mut Default::default()) else {
        return Ok(LightMoved {
            light: None,
            point: None,
        });
    };
    let p = h.point;
    let over = |pos: [f64; 3]| [p.x, p.y, pos[2]];
    let moved = match d.scene.lights[d.light as usize] {
        Light::Directional { intensity, .. } => {
            let dir = (p + DVec3::new(0.0, 0.0, 4.0) - DVec3::from(d.scene.camera.look_at))
                .normalize_or(DVec3::Z);
            Light::Directional {
                direction: dir.to_array(),
                intensity,
            }
        }
        Light::Point {
            position,
            intensity,
            attenuation,
        } => Light::Point {
            position: over(position),
            intensity,
            attenuation,
        },
        Light::Spot {
            position,
            intensity,
            exponent,
            cutoff_deg,
            attenuation,
            ..
        } => {
            let at = over(position);
            let dir = (p - DVec3::from(at)).normalize_or(-DVec3::Z);
            Light::Spot {
                position: at,
                direction: dir.to_array(),
                intensity,
                exponent,
                cutoff_deg,
                attenuation,
            }
        }
        Light::Area {
            corner,
            u,
            v,
            intensity,
            samples,
            sampling,
        } => {
            let (c, uu, vv) = (DVec3::from(corner), DVec3::from(u), DVec3::from(v));
            let centre = c + 0.5 * (uu + vv);
            let shift = DVec3::new(p.x - centre.x, p.y - centre.y, 0.0);
            Light::Area {
                corner: (c + shift).to_array(),
                u,
                v,
                intensity,
                samples,
                sampling,
            }
        }
    };
    Ok(LightMoved {
        light: Some(moved),
        point: Some(p.to_array()),
    })
}
