//! The catalog entries of the intersection slides (55–62): objects made directly of the ray
//! module's shapes — CSG solids, quadrics, the Bézier teapot — ray traced with their work per
//! pixel; a polyhedron with and without bounding-sphere rejection and front-face selection; the
//! naive and the stable sphere intersection in f32 as images and as an error curve; the
//! inside-outside test of a concave polygon step by step; Möller–Trumbore's leaks.

use super::{Rendered, SceneEntry, Screen, Session, TraceEntry};
use crate::error::Error;
use crate::image::from_rgb;
use crate::light::Light;
use crate::raster::Camera;
use crate::ray::csg::{Csg, Solid};
use crate::ray::leaks::{self, leak_test, LeakParams, LeakReport};
use crate::ray::polygon::{FaceSelection, FillRule, Polygon, Step};
use crate::ray::primary::Eye;
use crate::ray::sphere::{roots, Method};
use crate::ray::sphere_precision::{precision_curve, PrecisionParams};
use crate::ray::{
    Aabb, Geometry, PatchSettings, PatchSurface, Polyhedron, Quadric, Ray, Ray64, Shape, Sphere,
};
use crate::ray::{TraceOptions, TraceWork, Tracer, World};
use crate::scene::{Object, Scene, Skipped};
use crate::shading::{Material, Rgb};
use crate::spec::{choice, field, integer, list, number, object, Kind, Params};
use glam::{DVec3, Vec3};
use serde::{Deserialize, Serialize};

pub(super) fn scenes() -> Vec<SceneEntry> {
    vec![
        SceneEntry::new::<Surfaces>(
            "surfaces",
            "CSG solids, quadrics and the Bézier teapot ray traced, beside a heat map of the intersection work per pixel",
            &["image", "work"],
            true,
            surfaces,
        ),
        SceneEntry::new::<PolyhedronScene>(
            "polyhedron",
            "a polyhedron ray traced with or without bounding-sphere rejection and front-face selection",
            &["image"],
            true,
            polyhedron,
        ),
        SceneEntry::new::<PrecisionImage>(
            "sphere-precision",
            "a far sphere intersected in f32 by the naive and by the stable formula",
            &["naive", "stable"],
            false,
            sphere_images,
        ),
    ]
}

pub(super) fn traces() -> Vec<TraceEntry> {
    vec![
        TraceEntry::new::<PrecisionParams, _>(
            "sphere-precision-curve",
            "query: the error of the naive and the stable f32 intersection against f64 as the sphere moves away",
            |_, p: PrecisionParams| precision_curve(&p),
        ),
        TraceEntry::new::<InsideOutsideRequest, _>(
            "inside-outside",
            "the inside-outside test of a point against a concave polygon, edge by edge",
            inside_outside,
        ),
        TraceEntry::new::<LeakParams, _>(
            "leaks",
            "query: Möller–Trumbore's leaks and double hits on rays aimed at shared edges, against the watertight test",
            leak_view,
        ),
    ]
}

/// A scene for shapes made directly: `base`'s camera and lights, `materials` by name, and one
/// stand-in sphere per shape (its bounds, its material) for the plan, which only counts the
/// objects and asks their bounds and materials.
fn stand_in(mut base: Scene, geometry: &Geometry, materials: &[(&str, Material)]) -> Scene {
    base.objects = geometry
        .parts
        .iter()
        .zip(materials)
        .map(|(p, (name, _))| Object::Sphere {
            center: p.bound.0.to_array(),
            radius: if p.bound.1.is_finite() {
                p.bound.1.max(1e-6)
            } else {
                1e6
            },
            material: (*name).into(),
            tessellation: 8,
            normals: Default::default(),
        })
        .collect();
    for (name, m) in materials {
        base.materials.insert((*name).into(), (*m).into());
    }
    base
}

fn floor(half: f64, z: f64) -> Result<Shape, Error> {
    let c = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
        .map(|(x, y)| DVec3::new(x * half, y * half, z));
    Ok(Shape::Polygon(Polygon::new(c.to_vec(), FillRule::EvenOdd)?))
}

fn base_scene(position: [f64; 3], look_at: [f64; 3]) -> Scene {
    Scene {
        camera: Camera {
            position,
            look_at,
            fov_deg: 40.0,
            ..Camera::default()
        },
        lights: vec![
            Light::Point {
                position: [-3.0, -4.0, 6.0],
                intensity: Rgb::grey(0.8),
                attenuation: Default::default(),
            },
            Light::Point {
                position: [4.0, -2.0, 3.0],
                intensity: Rgb::grey(0.4),
                attenuation: Default::default(),
            },
        ],
        ..Scene::default()
    }
}

fn material(kd: [f64; 3], ks: f64, ns: f64) -> Material {
    Material {
        kd: Rgb(kd),
        ks: Rgb::grey(ks),
        ns,
        ..Material::default()
    }
}

/// Which object `surfaces` shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, ts_rs::TS)]
#[serde(rename_all = "snake_case")]
pub enum SurfaceKind {
    /// CSG: the intersection of two spheres.
    Lens,
    /// CSG: (box ∩ sphere) − (three cylinders along the axes).
    #[default]
    Dice,
    Ellipsoid,
    /// A paraboloid bowl clipped to a box.
    Paraboloid,
    /// A one-sheet hyperboloid clipped to a box.
    Hyperboloid,
    /// Newell's teapot from its 32 bicubic Bézier patches.
    Teapot,
}

/// The parameters of `surfaces`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct Surfaces {
    pub surface: SurfaceKind,
    /// The patch root finder's tolerance (the teapot), a fraction of the patch size.
    pub tolerance: f64,
    pub options: TraceOptions,
}

impl Default for Surfaces {
    fn default() -> Self {
        Surfaces {
            surface: SurfaceKind::Dice,
            tolerance: PatchSettings::default().tolerance,
            options: TraceOptions::default(),
        }
    }
}

impl Params for Surfaces {
    fn spec() -> Kind {
        object(vec![
            field(
                "surface",
                choice(&[
                    "lens",
                    "dice",
                    "ellipsoid",
                    "paraboloid",
                    "hyperboloid",
                    "teapot",
                ]),
            ),
            field("tolerance", number(1e-15, 0.5)),
            field("options", TraceOptions::spec()),
        ])
    }
}

/// What a `surfaces` frame did: the work, and the largest per-pixel count the heat map shows.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct SurfacesStats {
    pub surface: SurfaceKind,
    /// What the heat map counts: Newton iterations (teapot) or intersection tests.
    pub heat: String,
    /// The count that shows white (the same in every band: a fixed scale).
    pub heat_max: u64,
    pub work: TraceWork,
    pub skipped: Vec<Skipped>,
}

fn surface_shape(kind: SurfaceKind, tolerance: f64) -> Result<Shape, Error> {
    let leaf = |s: Solid| Csg::leaf(s);
    let ball = |c: DVec3, r: f64| Sphere::new(c, r).map(Solid::Sphere);
    let c = DVec3::new(0.0, 0.0, 1.0);
    Ok(match kind {
        SurfaceKind::Lens => Shape::Csg(Csg::intersection(
            leaf(ball(c + DVec3::new(-0.6, 0.0, 0.0), 1.0)?),
            leaf(ball(c + DVec3::new(0.6, 0.0, 0.0), 1.0)?),
        )),
        SurfaceKind::Dice => {
            let cube = Aabb::new(c - DVec3::splat(0.8), c + DVec3::splat(0.8))?;
            let rounded = Csg::intersection(leaf(Solid::Box(cube)), leaf(ball(c, 1.05)?));
            let long = Aabb::new(c - DVec3::splat(2.0), c + DVec3::splat(2.0))?;
            // x² + y² = r² along z, y² + z² along x, x² + z² along y, through the centre.
            let cyl = |k: [f64; 10]| -> Result<Csg, Error> {
                Ok(leaf(Solid::Quadric(
                    Quadric::from_coefficients(k)?.translated(c)?.clipped(long),
                )))
            };
            let r2 = -0.45 * 0.45;
            let holes = Csg::union(
                cyl([1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, r2])?,
                Csg::union(
                    cyl([0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, r2])?,
                    cyl([1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, r2])?,
                ),
            );
            Shape::Csg(Csg::difference(rounded, holes))
        }
        SurfaceKind::Ellipsoid => Shape::Quadric(Quadric::ellipsoid(c, DVec3::new(1.3, 0.7, 0.9))?),
        SurfaceKind::Paraboloid => {
            let q = Quadric::paraboloid(DVec3::new(0.0, 0.0, 0.1), 0.8)?;
            Shape::Quadric(q.clipped(Aabb::new(
                DVec3::new(-2.0, -2.0, 0.0),
                DVec3::new(2.0, 2.0, 1.8),
            )?))
        }
        SurfaceKind::Hyperboloid => {
            let q = Quadric::hyperboloid_one_sheet(c, DVec3::new(0.5, 0.5, 0.7))?;
            Shape::Quadric(q.clipped(Aabb::new(
                DVec3::new(-2.0, -2.0, 0.1),
                DVec3::new(2.0, 2.0, 1.9),
            )?))
        }
        SurfaceKind::Teapot => Shape::Patches(PatchSurface::teapot(PatchSettings {
            tolerance,
            ..PatchSettings::default()
        })?),
    })
}

/// A heat colour for `v` in `[0, 1]`: black, red, yellow, white.
fn heat(v: f32) -> Vec3 {
    let v = v.clamp(0.0, 1.0) * 3.0;
    Vec3::new(
        v.min(1.0),
        (v - 1.0).clamp(0.0, 1.0),
        (v - 2.0).clamp(0.0, 1.0),
    )
}

fn surfaces(session: &mut Session, p: Surfaces, screen: &Screen) -> Result<Rendered, Error> {
    crate::spec::validate(&p)?;
    let rows = screen.rows()?;
    let key = format!("surface:{:?}:{:e}", p.surface, p.tolerance);
    let geometry = session.cached(&key, || {
        Ok(Geometry::from_shapes(vec![
            floor(6.0, 0.0)?,
            surface_shape(p.surface, p.tolerance)?,
        ]))
    })?;
    let teapot = p.surface == SurfaceKind::Teapot;
    let (at, look) = if teapot {
        ([1.5, -9.0, 5.5], [0.2, 0.0, 1.3])
    } else {
        ([1.8, -4.6, 3.0], [0.0, 0.0, 0.9])
    };
    let scene = stand_in(
        base_scene(at, look),
        &geometry,
        &[
            ("floor", material([0.75, 0.75, 0.7], 0.0, 1.0)),
            ("surface", material([0.85, 0.55, 0.2], 0.5, 60.0)),
        ],
    );
    let world = World::of_scene(&geometry, &scene);
    let tracer = Tracer::new(&world, &scene, p.options);
    let eye = Eye::new(&scene.camera, screen.width, screen.height);
    // Per pixel: its colour and its work, for the heat map.
    let heat_max: u64 = if teapot { 40 } else { 24 };
    let mut counts = Vec::with_capacity((screen.width * rows.len()) as usize);
    let (values, work) = crate::ray::trace::blocks(
        screen.width,
        screen.height,
        rows,
        p.options.block,
        |x, y, w| {
            let mut one = TraceWork::default();
            let v = tracer.pixel(&eye, screen.width, x, y, &mut one);
            let t = one.tests;
            let n = if teapot {
                t.newton_iteration
            } else {
                t.sphere + t.aabb + t.quadric + t.csg_node + t.plane + t.inside_outside
            };
            counts.push((x, y, n));
            add_work(w, &one);
            v
        },
    );
    let b = p.options.block.max(1);
    let lookup = |x: u32, y: u32| {
        let (bx, by) = (
            ((x - x % b) + b / 2).min(screen.width - 1),
            ((y - y % b) + b / 2).min(screen.height - 1),
        );
        counts
            .iter()
            .find(|c| c.0 == bx && c.1 == by)
            .map_or(0, |c| c.2)
    };
    let heat_values: Vec<Vec3> = if b == 1 {
        counts
            .iter()
            .map(|c| heat(c.2 as f32 / heat_max as f32))
            .collect()
    } else {
        rows.range()
            .flat_map(|y| (0..screen.width).map(move |x| (x, y)))
            .map(|(x, y)| heat(lookup(x, y) as f32 / heat_max as f32))
            .collect()
    };
    let image = crate::image::from_rgb_tone(screen.width, rows.len(), &values, scene.tone).0;
    let stats = SurfacesStats {
        surface: p.surface,
        heat: if teapot {
            "Newton iterations".into()
        } else {
            "intersection tests".into()
        },
        heat_max,
        work,
        skipped: tracer.skipped().to_vec(),
    };
    Ok(Rendered {
        images: vec![image, from_rgb(screen.width, rows.len(), &heat_values)],
        stats: super::scenes::stats_value(&stats)?,
    })
}

fn add_work(w: &mut TraceWork, o: &TraceWork) {
    w.primary += o.primary;
    w.shadow += o.shadow;
    w.reflection += o.reflection;
    w.refraction += o.refraction;
    w.cut_off += o.cut_off;
    w.depth_limited += o.depth_limited;
    w.total_internal_reflections += o.total_internal_reflections;
    w.light_samples += o.light_samples;
    w.feelers_saved += o.feelers_saved;
    w.tests += o.tests;
}

/// Which polyhedron `polyhedron` shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, ts_rs::TS)]
#[serde(rename_all = "snake_case")]
pub enum PolyhedronKind {
    Cube,
    /// Twelve regular pentagons.
    #[default]
    Dodecahedron,
}

/// The parameters of `polyhedron`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct PolyhedronScene {
    pub shape: PolyhedronKind,
    /// Reject rays that miss the bounding sphere before any face is tested (slide 59).
    pub bounding_sphere: bool,
    /// Test only faces with `u·N < 0` (slide 60).
    pub front_faces: bool,
}

impl Default for PolyhedronScene {
    fn default() -> Self {
        PolyhedronScene {
            shape: PolyhedronKind::Dodecahedron,
            bounding_sphere: true,
            front_faces: true,
        }
    }
}

impl Params for PolyhedronScene {
    fn spec() -> Kind {
        object(vec![
            field("shape", choice(&["cube", "dodecahedron"])),
            field("bounding_sphere", Kind::Boolean),
            field("front_faces", Kind::Boolean),
        ])
    }
}

/// A convex polyhedron from its vertices around `centre` and its outward face normals: each
/// face holds the vertices farthest along its normal, ordered counter-clockwise around it.
fn convex(
    vertices: &[DVec3],
    centre: DVec3,
    normals: &[DVec3],
    selection: FaceSelection,
) -> Result<Polyhedron, Error> {
    let along = |i: usize, n: DVec3| (vertices[i] - centre).dot(n);
    let faces: Vec<Vec<usize>> = normals
        .iter()
        .map(|&n| {
            let top = (0..vertices.len())
                .map(|i| along(i, n))
                .fold(f64::NEG_INFINITY, f64::max);
            let mut face: Vec<usize> = (0..vertices.len())
                .filter(|&i| along(i, n) > top - 1e-9)
                .collect();
            let c = face.iter().map(|&i| vertices[i]).sum::<DVec3>() / face.len().max(1) as f64;
            let (a, b) = n.any_orthonormal_pair();
            let angle = |i: usize| (vertices[i] - c).dot(b).atan2((vertices[i] - c).dot(a));
            face.sort_by(|&i, &j| angle(i).total_cmp(&angle(j)));
            face
        })
        .collect();
    Polyhedron::new(vertices, &faces, selection)
}

fn polyhedron_shape(p: &PolyhedronScene) -> Result<Polyhedron, Error> {
    let selection = if p.front_faces {
        FaceSelection::FrontOnly
    } else {
        FaceSelection::Both
    };
    let c = DVec3::new(0.0, 0.0, 1.0);
    let mut poly = match p.shape {
        PolyhedronKind::Cube => Polyhedron::cube(c, 0.7, selection)?,
        PolyhedronKind::Dodecahedron => {
            let phi = (1.0 + 5f64.sqrt()) / 2.0;
            let sign = |s: u32, bit: u32| if s & bit != 0 { -1.0 } else { 1.0 };
            // (±1, ±1, ±1) and the cyclic permutations of (0, ±1/φ, ±φ); the face normals point
            // at the icosahedron's vertices, the cyclic permutations of (0, ±φ, ±1).
            let mut v: Vec<DVec3> = (0..8)
                .map(|s| DVec3::new(sign(s, 1), sign(s, 2), sign(s, 4)))
                .collect();
            let mut n = Vec::new();
            for s in 0..4 {
                let (a, b) = (sign(s, 1), sign(s, 2) * phi);
                v.extend([
                    DVec3::new(0.0, a / phi, b),
                    DVec3::new(a / phi, b, 0.0),
                    DVec3::new(b, 0.0, a / phi),
                ]);
                n.extend([
                    DVec3::new(0.0, b, a),
                    DVec3::new(a, 0.0, b),
                    DVec3::new(b, a, 0.0),
                ]);
            }
            let v: Vec<DVec3> = v.into_iter().map(|x| c + x * 0.55).collect();
            let n: Vec<DVec3> = n.into_iter().map(DVec3::normalize).collect();
            convex(&v, c, &n, selection)?
        }
    };
    poly.rejection = p.bounding_sphere;
    Ok(poly)
}

/// What a `polyhedron` frame did (the polyhedron's faces, the work with its tests saved).
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct PolyhedronStats {
    pub faces: u64,
    pub work: TraceWork,
    pub skipped: Vec<Skipped>,
}

fn polyhedron(
    session: &mut Session,
    p: PolyhedronScene,
    screen: &Screen,
) -> Result<Rendered, Error> {
    let rows = screen.rows()?;
    let geometry = session.cached(&format!("polyhedron:{p:?}"), || {
        Ok(Geometry::from_shapes(vec![
            floor(4.0, 0.0)?,
            Shape::Polyhedron(polyhedron_shape(&p)?),
        ]))
    })?;
    let faces = match &geometry.shapes[1] {
        Shape::Polyhedron(x) => x.faces.len() as u64,
        _ => 0,
    };
    let scene = stand_in(
        base_scene([2.6, -6.0, 3.4], [0.0, 0.0, 0.9]),
        &geometry,
        &[
            ("floor", material([0.7, 0.72, 0.75], 0.0, 1.0)),
            ("gem", material([0.3, 0.6, 0.85], 0.6, 80.0)),
        ],
    );
    let world = World::of_scene(&geometry, &scene);
    let tracer = Tracer::new(&world, &scene, TraceOptions::default());
    let (image, work) = tracer.render(screen.width, screen.height, rows);
    let stats = PolyhedronStats {
        faces,
        work,
        skipped: tracer.skipped().to_vec(),
    };
    Ok(Rendered {
        images: vec![image],
        stats: super::scenes::stats_value(&stats)?,
    })
}

/// The parameters of the `sphere-precision` images: a sphere of `radius` at `distance` from
/// the eye, framed to fill the view.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct PrecisionImage {
    pub radius: f64,
    pub distance: f64,
}

impl Default for PrecisionImage {
    fn default() -> Self {
        PrecisionImage {
            radius: 1.0,
            distance: 2e3,
        }
    }
}

impl Params for PrecisionImage {
    fn spec() -> Kind {
        object(vec![
            field("radius", number(1e-3, 1e3)),
            field("distance", number(2e-3, 1e8)),
        ])
    }

    fn check(&self) -> Result<(), Error> {
        if self.distance < 2.0 * self.radius {
            return Err(Error::param(
                "distance",
                format!("must be at least 2·radius = {}", 2.0 * self.radius),
            ));
        }
        Ok(())
    }
}

/// Each method's pixels against the f64 reference.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, ts_rs::TS)]
pub struct PrecisionWork {
    pub naive_wrong_verdicts: u64,
    pub stable_wrong_verdicts: u64,
    /// Pixels whose shade differs from the reference's by more than 1/64.
    pub naive_speckles: u64,
    pub stable_speckles: u64,
}

#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct PrecisionStats {
    pub work: PrecisionWork,
}

fn sphere_images(_: &mut Session, p: PrecisionImage, screen: &Screen) -> Result<Rendered, Error> {
    let rows = screen.rows()?;
    let axis = DVec3::new(0.3, -0.5, 0.8).normalize();
    let centre = axis * p.distance;
    let half = 1.5 * (p.radius / p.distance).asin();
    let camera = Camera {
        position: [0.0; 3],
        look_at: centre.to_array(),
        up: [0.0, 0.0, 1.0],
        fov_deg: (2.0 * half).to_degrees().max(1e-6),
        near: 1e-3,
    };
    // The camera's own frame, with a field of view below the spec's 1° when the sphere is far.
    let (_, right, up, forward) = camera.frame();
    let t = half.tan();
    let light = DVec3::new(-0.5, -0.6, 0.6).normalize();
    let shade = |hit: Option<(f64, DVec3)>| -> f32 {
        hit.map_or(0.05, |(_, n)| (0.12 + 0.88 * n.dot(light).max(0.0)) as f32)
    };
    let mut work = PrecisionWork::default();
    let mut images = Vec::new();
    let (c32, r32) = (centre.as_vec3(), p.radius as f32);
    for (k, method) in [Method::Naive, Method::Stable].into_iter().enumerate() {
        let mut values = Vec::with_capacity((screen.width * rows.len()) as usize);
        for y in rows.range() {
            for x in 0..screen.width {
                let a =
                    (2.0 * (x as f64 + 0.5) / screen.width as f64 - 1.0) * t * screen.width as f64
                        / screen.height as f64;
                let b = (1.0 - 2.0 * (y as f64 + 0.5) / screen.height as f64) * t;
                let u = (forward + right * a + up * b).normalize();
                let ray = Ray {
                    origin: Vec3::ZERO,
                    direction: u.as_vec3(),
                };
                let hit32 = roots(c32, r32, &ray, method).t.map(|[t0, _]| {
                    let pt = ray.origin + ray.direction * t0;
                    (t0 as f64, ((pt - c32) / r32).as_dvec3().normalize_or_zero())
                });
                let refr = roots(c32.as_dvec3(), r32 as f64, &ray.to_f64(), Method::Stable)
                    .t
                    .map(|[t0, _]| {
                        let pt = ray.to_f64().at(t0);
                        (t0, (pt - c32.as_dvec3()) / r32 as f64)
                    });
                let (s, r) = (shade(hit32), shade(refr));
                let (verdicts, speckles) = if k == 0 {
                    (&mut work.naive_wrong_verdicts, &mut work.naive_speckles)
                } else {
                    (&mut work.stable_wrong_verdicts, &mut work.stable_speckles)
                };
                *verdicts += (hit32.is_some() != refr.is_some()) as u64;
                *speckles += ((s - r).abs() > 1.0 / 64.0) as u64;
                values.push(Vec3::splat(s));
            }
        }
        images.push(from_rgb(screen.width, rows.len(), &values));
    }
    Ok(Rendered {
        images,
        stats: super::scenes::stats_value(&PrecisionStats { work })?,
    })
}

impl Params for PrecisionParams {
    fn spec() -> Kind {
        object(vec![
            field("radius", number(1e-3, 1e3)),
            field("distances", list(number(2e-3, 1e8), 64)),
            field("rays", integer(1, 100_000)),
            field("seed", integer(0, u32::MAX as u64)),
        ])
    }

    fn check(&self) -> Result<(), Error> {
        for (k, &d) in self.distances.iter().enumerate() {
            if d < 2.0 * self.radius {
                return Err(Error::param(
                    format!("distances[{k}]"),
                    format!("must be at least 2·radius = {}", 2.0 * self.radius),
                ));
            }
        }
        if self.distances.is_empty() {
            return Err(Error::param("distances", "need at least one distance"));
        }
        Ok(())
    }
}

/// The parameters of `inside-outside`: a point of the plane `z = 0` tested against a polygon
/// (by default a concave arrow) by a ray straight down onto it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct InsideOutsideRequest {
    pub point: [f64; 2],
    pub rule: FillRule,
    pub polygon: Vec<[f64; 2]>,
}

impl Default for InsideOutsideRequest {
    fn default() -> Self {
        InsideOutsideRequest {
            point: [0.3, 0.2],
            rule: FillRule::EvenOdd,
            polygon: vec![
                [-2.0, -1.0],
                [1.0, -1.0],
                [1.0, -2.0],
                [3.0, 0.0],
                [1.0, 2.0],
                [1.0, 1.0],
                [-2.0, 1.0],
                [-0.5, 0.0],
            ],
        }
    }
}

impl Params for InsideOutsideRequest {
    fn spec() -> Kind {
        let p = Kind::Vector {
            len: 2,
            min: -100.0,
            max: 100.0,
            nonzero: false,
        };
        object(vec![
            field("point", p.clone()),
            field("rule", choice(&["even_odd", "non_zero"])),
            field("polygon", list(p, 64)),
        ])
    }
}

/// The recorded test.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct InsideOutside {
    /// The polygon and the point in the projection the test works in.
    pub polygon: Vec<[f64; 2]>,
    pub point: [f64; 2],
    pub steps: Vec<Step>,
    pub inside: bool,
}

fn inside_outside(_: &mut Session, r: InsideOutsideRequest) -> Result<InsideOutside, Error> {
    let verts: Vec<DVec3> = r
        .polygon
        .iter()
        .map(|p| DVec3::new(p[0], p[1], 0.0))
        .collect();
    let poly = Polygon::new(verts, r.rule).map_err(|e| crate::ray::within("polygon", e))?;
    let ray = Ray64::new(DVec3::new(r.point[0], r.point[1], 5.0), -DVec3::Z)?;
    let (hit, trace) = poly.intersect_traced(&ray, 0.0, f64::INFINITY, FaceSelection::Both);
    let point = trace
        .steps
        .iter()
        .find_map(|s| match s {
            Step::Project { point, .. } => Some(point.to_array()),
            _ => None,
        })
        .unwrap_or(r.point);
    Ok(InsideOutside {
        polygon: poly.projected.iter().map(|p| p.to_array()).collect(),
        point,
        steps: trace.steps,
        inside: hit.is_some(),
    })
}

impl Params for LeakParams {
    fn spec() -> Kind {
        object(vec![
            field("mesh", choice(&["tetrahedron", "cube", "icosphere"])),
            field("precision", choice(&["f32", "f64"])),
            field("points_per_edge", integer(0, 64)),
            field("rays_per_point", integer(1, 16)),
            field("seed", integer(0, u32::MAX as u64)),
        ])
    }
}

/// The leak test with a drawing: the mesh's edges and the failed rays' points nearest the
/// centre, projected along a fixed oblique view.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct LeakView {
    pub report: LeakReport,
    pub edges: Vec<[[f64; 2]; 2]>,
    pub failures: Vec<[f64; 2]>,
}

fn leak_view(_: &mut Session, p: LeakParams) -> Result<LeakView, Error> {
    let report = leak_test(&p)?;
    let mesh = match p.mesh {
        leaks::LeakMesh::Tetrahedron => leaks::tetrahedron(),
        leaks::LeakMesh::Cube => leaks::cube(),
        leaks::LeakMesh::Icosphere => leaks::icosphere(2),
    };
    let view = DVec3::new(1.0, -0.7, 0.5).normalize();
    let (a, b) = (
        DVec3::Z.cross(view).normalize(),
        view.cross(DVec3::Z.cross(view)).normalize(),
    );
    let to2 = |q: DVec3| [q.dot(a), q.dot(b)];
    let edges = mesh
        .edges()
        .unwrap_or_default()
        .iter()
        .map(|&(i, j)| {
            [
                to2(mesh.positions[i as usize]),
                to2(mesh.positions[j as usize]),
            ]
        })
        .collect();
    let failures = report
        .moller_trumbore_failures
        .iter()
        .map(|f| {
            let d = f.direction.normalize_or_zero();
            to2(f.origin - d * f.origin.dot(d))
        })
        .collect();
    Ok(LeakView {
        report,
        edges,
        failures,
    })
}
