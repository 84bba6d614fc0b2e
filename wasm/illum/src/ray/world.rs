//! The scene description turned into what a ray tracer intersects and shades, once.
//!
//! [`Geometry`] holds one [`Shape`] per object of the scene, in the scene's order (so a hit's
//! `object` indexes `scene.objects`), with what the shadow tests need to know of each; it is
//! expensive for meshes and built once per scene (the catalog keeps it in the session while
//! only the camera, a light or a material changes). [`World`] adds the materials, cheap to
//! derive per frame.
//!
//! How objects become shapes: a sphere, box and mesh (watertight test) directly; the teapot as
//! its 32 Bézier patches (exact, its `tessellation` is the rasterizer's); a cylinder or cone as
//! a quadric clipped to its box — with `caps` a CSG solid, capped by the box's faces, without
//! them the open surface; a plane as the square of half side `size` the rasterizer draws.
//!
//! **The slide's rule `k_d + k_r + k_t ≤ 1`** is kept by normalising: where the three sum to
//! more than 1 in a channel, all three are scaled by `1/sum` in that channel (the checker's
//! `k_d` likewise). Normalising rather than rejecting keeps every slider position of a widget a
//! valid scene; the materials concerned are listed with their sums in [`World::normalised`], so
//! the stats and the widgets show it.

use super::aabb::Aabb;
use super::counts::Counts;
use super::csg::{Csg, Solid};
use super::hit::{Hit, Intersect};
use super::mesh::TriangleMesh;
use super::patch::{PatchSettings, PatchSurface};
use super::polygon::{FillRule, Polygon};
use super::quadric::Quadric;
use super::ray::Ray64;
use super::shape::{any_hit, closest_hit, Shape};
use super::sphere::Sphere;
use crate::error::Error;
use crate::scene::{Object, Scene};
use crate::shading::{Checker, Coefficients, Material, Rgb};
use glam::DVec3;
use serde::Serialize;

/// What the shadow tests know of one object besides its shape.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Part {
    /// A closed convex solid (sphere, box, capped cylinder or cone): a segment from outside
    /// meets it in one piece, and from a point on its front side a feeler with `N·L > 0` never
    /// meets it again.
    pub convex: bool,
    /// Flat and convex (a plane's square): a feeler leaving it never meets it again.
    pub flat: bool,
    /// A sphere holding the object.
    pub bound: (DVec3, f64),
}

/// The shapes of a scene with their parts, in the scene's object order.
#[derive(Debug, Clone, PartialEq)]
pub struct Geometry {
    pub shapes: Vec<Shape>,
    pub parts: Vec<Part>,
}

impl Geometry {
    /// The shapes of `scene.objects`; errors name the object (`objects[2].radius`).
    pub fn from_scene(scene: &Scene) -> Result<Geometry, Error> {
        let mut g = Geometry {
            shapes: Vec::with_capacity(scene.objects.len()),
            parts: Vec::with_capacity(scene.objects.len()),
        };
        for (k, o) in scene.objects.iter().enumerate() {
            let (shape, convex, flat) =
                shape_of(o).map_err(|e| super::within(&format!("objects[{k}]"), e))?;
            g.push(shape, convex, flat);
        }
        Ok(g)
    }

    /// Shapes made directly (CSG, quadrics); spheres and boxes count as convex, polygons and
    /// triangles as flat, everything else as neither.
    pub fn from_shapes(shapes: Vec<Shape>) -> Geometry {
        let mut g = Geometry {
            shapes: Vec::new(),
            parts: Vec::new(),
        };
        for s in shapes {
            let convex = matches!(s, Shape::Sphere(_) | Shape::Box(_));
            let flat = matches!(s, Shape::Polygon(_) | Shape::Triangle(_));
            g.push(s, convex, flat);
        }
        g
    }

    fn push(&mut self, shape: Shape, convex: bool, flat: bool) {
        let b = shape.bounds();
        let bound = if let Shape::Sphere(s) = &shape {
            (s.center, s.radius)
        } else if let Shape::Mesh(m) = &shape {
            (m.bounding_sphere.center, m.bounding_sphere.radius)
        } else if b.is_finite() && !b.is_empty() {
            let c = 0.5 * (b.min + b.max);
            (c, 0.5 * b.min.distance(b.max))
        } else {
            (DVec3::ZERO, f64::INFINITY)
        };
        self.parts.push(Part {
            convex,
            flat,
            bound,
        });
        self.shapes.push(shape);
    }

    /// The key under which the geometry of `scene` is kept between frames.
    pub fn key(scene: &Scene) -> String {
        let keys: Vec<String> = scene.objects.iter().map(Object::mesh_key).collect();
        format!("ray-geometry:{}", keys.join("|"))
    }

    /// The nearest hit of `ray` in `(t_min, t_max)`: the one place the tracer asks what a ray
    /// hits. Brute force over every shape until an acceleration structure (`ray/accel`) takes
    /// its place behind the same signature.
    pub fn closest(&self, ray: &Ray64, t_min: f64, t_max: f64, counts: &mut Counts) -> Option<Hit> {
        closest_hit(&self.shapes, ray, t_min, t_max, counts)
    }

    /// Whether anything blocks `ray` in `(t_min, t_max)` (the shadow feeler's question), behind
    /// the same one door as [`Geometry::closest`].
    pub fn blocked(&self, ray: &Ray64, t_min: f64, t_max: f64, counts: &mut Counts) -> bool {
        any_hit(&self.shapes, ray, t_min, t_max, counts)
    }

    /// Whether the closed convex object `k` holds the point `p` (false for other objects).
    pub fn contains(&self, k: usize, p: DVec3) -> bool {
        match (self.shapes.get(k), self.parts.get(k)) {
            (Some(Shape::Sphere(s)), _) => s.contains(p),
            (Some(Shape::Box(b)), _) => b.contains(p),
            (Some(Shape::Csg(c)), Some(part)) if part.convex => c.contains(p),
            _ => false,
        }
    }

    /// The nearest hit of `ray` with object `k` alone in `(t_min, t_max)`.
    pub fn hit_object(
        &self,
        k: usize,
        ray: &Ray64,
        t_min: f64,
        t_max: f64,
        counts: &mut Counts,
    ) -> Option<Hit> {
        let mut h = self
            .shapes
            .get(k)?
            .intersect_counted(ray, t_min, t_max, counts)?;
        h.object = k as u32;
        Some(h)
    }
}

/// The shape of one object of the scene description, and whether it is convex or flat.
fn shape_of(o: &Object) -> Result<(Shape, bool, bool), Error> {
    let v = |p: &[f64; 3]| DVec3::from(*p);
    Ok(match o {
        Object::Sphere { center, radius, .. } => {
            (Shape::Sphere(Sphere::new(v(center), *radius)?), true, false)
        }
        Object::Box { min, max, .. } => (Shape::Box(Aabb::new(v(min), v(max))?), true, false),
        Object::Mesh {
            positions, indices, ..
        } => (
            Shape::Mesh(TriangleMesh::from_flat(positions, indices)?),
            false,
            false,
        ),
        Object::Teapot { .. } => (
            Shape::Patches(PatchSurface::teapot(PatchSettings::default())?),
            false,
            false,
        ),
        Object::Plane {
            point,
            normal,
            size,
            ..
        } => {
            let (p, n) = (v(point), v(normal).normalize_or(DVec3::Z));
            let a = n.any_orthonormal_vector();
            let b = n.cross(a);
            // Counter-clockwise seen from the front, as the rasterizer's grid.
            let corners = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
                .map(|(s, t)| p + a * (s * size) + b * (t * size));
            (
                Shape::Polygon(Polygon::new(corners.to_vec(), FillRule::EvenOdd)?),
                false,
                true,
            )
        }
        Object::Cylinder {
            base,
            radius,
            height,
            caps,
            ..
        } => {
            let b = v(base);
            let q = Quadric::cylinder(b, *radius)?;
            clipped(q, b, *radius, *height, *caps)?
        }
        Object::Cone {
            base,
            radius,
            height,
            caps,
            ..
        } => {
            let b = v(base);
            let q = Quadric::cone(b + DVec3::new(0.0, 0.0, *height), radius / height)?;
            clipped(q, b, *radius, *height, *caps)?
        }
    })
}

/// A quadric along +z from `base`, clipped to its box: with caps a convex CSG solid (the box
/// closes it), without them the open surface.
fn clipped(
    q: Quadric,
    base: DVec3,
    radius: f64,
    height: f64,
    caps: bool,
) -> Result<(Shape, bool, bool), Error> {
    let clip = Aabb::new(
        base - DVec3::new(radius, radius, 0.0),
        base + DVec3::new(radius, radius, height),
    )?;
    let q = q.clipped(clip);
    Ok(if caps {
        (Shape::Csg(Csg::leaf(Solid::Quadric(q))), true, false)
    } else {
        (Shape::Quadric(q), false, false)
    })
}

/// One object's material as the tracer uses it: the model's coefficients and the secondary
/// ones, after the `k_d + k_r + k_t ≤ 1` normalisation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Surface {
    pub coefficients: Coefficients<DVec3>,
    pub kr: DVec3,
    pub kt: DVec3,
    pub eta: f64,
    /// The checker's diffuse coefficient (normalised) and the checker.
    pub checker: Option<(DVec3, Checker)>,
}

impl Surface {
    /// The model's coefficients at surface point `p` (normal `n`): the checker's `k_d` where
    /// the checker has its colour.
    pub fn at(&self, p: DVec3, n: DVec3) -> Coefficients<DVec3> {
        match self.checker {
            Some((kd, c)) if c.odd_at(p.to_array(), n.to_array()) => Coefficients {
                kd,
                ..self.coefficients
            },
            _ => self.coefficients,
        }
    }
}

/// A material whose `k_d + k_r + k_t` exceeded 1 and was scaled down (see the module comment).
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct Normalised {
    pub material: String,
    /// The largest per-channel sum before scaling.
    pub sum: f64,
}

/// The geometry with the scene's materials.
pub struct World<'g> {
    pub geometry: &'g Geometry,
    /// One per object.
    pub surfaces: Vec<Surface>,
    pub normalised: Vec<Normalised>,
}

impl<'g> World<'g> {
    /// `geometry` (of `scene`, or made for `materials` one per shape) with the materials of
    /// `materials[k]` named `names[k]`.
    pub fn new(geometry: &'g Geometry, materials: &[(String, Material)]) -> World<'g> {
        let mut normalised: Vec<Normalised> = Vec::new();
        let surfaces = materials
            .iter()
            .map(|(name, m)| {
                let (s, worst) = surface(m);
                if worst > 1.0 && !normalised.iter().any(|x| &x.material == name) {
                    normalised.push(Normalised {
                        material: name.clone(),
                        sum: worst,
                    });
                }
                s
            })
            .collect();
        World {
            geometry,
            surfaces,
            normalised,
        }
    }

    /// The world of `scene` on its geometry.
    pub fn of_scene(geometry: &'g Geometry, scene: &Scene) -> World<'g> {
        let materials: Vec<(String, Material)> = scene
            .objects
            .iter()
            .enumerate()
            .map(|(k, o)| (o.material().to_string(), scene.material_of(k)))
            .collect();
        World::new(geometry, &materials)
    }

    /// The surface of object `k` (the default material's beyond the list).
    pub fn surface(&self, k: u32) -> Surface {
        self.surfaces
            .get(k as usize)
            .copied()
            .unwrap_or_else(|| surface(&Material::default()).0)
    }
}

/// The surface of a material, and the largest per-channel `k_d + k_r + k_t` before scaling.
fn surface(m: &Material) -> (Surface, f64) {
    let v = |c: Rgb| DVec3::from(c.0);
    let (kr, kt) = (v(m.kr), v(m.kt));
    let kd_max = m.checker.map_or(v(m.kd), |c| v(m.kd).max(v(c.kd)));
    let sum = kd_max + kr + kt;
    let worst = sum.max_element();
    let scale = DVec3::select(sum.cmpgt(DVec3::ONE), DVec3::ONE / sum, DVec3::ONE);
    let mut coefficients = m.coefficients::<DVec3>();
    coefficients.kd *= scale;
    let s = Surface {
        coefficients,
        kr: kr * scale,
        kt: kt * scale,
        eta: m.eta,
        checker: m.checker.map(|c| (v(c.kd) * scale, c)),
    };
    (s, worst)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coefficients_above_one_are_normalised_and_listed() {
        let m = Material {
            kd: Rgb([0.6, 0.2, 0.2]),
            kr: Rgb::grey(0.5),
            kt: Rgb::grey(0.3),
            ..Material::default()
        };
        let g = Geometry::from_shapes(vec![Shape::Sphere(Sphere::new(DVec3::ZERO, 1.0).unwrap())]);
        let w = World::new(&g, &[("glass".into(), m)]);
        assert_eq!(w.normalised.len(), 1);
        assert!(w.normalised[0].material == "glass" && (w.normalised[0].sum - 1.4).abs() < 1e-15);
        let s = w.surface(0);
        let sum = s.coefficients.kd + s.kr + s.kt;
        assert!((sum.x - 1.0).abs() < 1e-15 && sum.y == 1.0, "{sum}");
        // Channels within the rule keep their values.
        assert_eq!(s.kr.y, 0.5);
        assert_eq!(w.surface(7).kr, DVec3::ZERO);
    }

    #[test]
    fn every_object_becomes_a_shape_in_order() {
        let s = Scene::from_json(
            r#"{"objects": [
                {"type": "sphere", "center": [0, 0, 1], "radius": 1},
                {"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 1], "size": 5},
                {"type": "box", "min": [2, 2, 0], "max": [3, 3, 1]},
                {"type": "cylinder", "base": [-3, 0, 0], "radius": 0.5, "height": 2},
                {"type": "cone", "base": [3, -3, 0], "radius": 0.5, "height": 1, "caps": false},
                {"type": "teapot"},
                {"type": "mesh", "positions": [0,0,0, 1,0,0, 0,1,0], "indices": [0, 1, 2]}]}"#,
        )
        .unwrap();
        let g = Geometry::from_scene(&s).unwrap();
        assert_eq!(g.shapes.len(), 7);
        let flags: Vec<(bool, bool)> = g.parts.iter().map(|p| (p.convex, p.flat)).collect();
        assert_eq!(
            flags,
            [
                (true, false),
                (false, true),
                (true, false),
                (true, false),
                (false, false),
                (false, false),
                (false, false)
            ]
        );
        // Straight down onto the capped cylinder's top at z = 2, and onto the floor beside it.
        let mut c = Counts::default();
        let down = |x: f64, y: f64| Ray64::new(DVec3::new(x, y, 10.0), -DVec3::Z).unwrap();
        let h = g
            .closest(&down(-3.0, 0.2), 0.0, f64::INFINITY, &mut c)
            .unwrap();
        assert_eq!((h.object, h.t), (3, 8.0));
        let h = g
            .closest(&down(-4.0, 4.0), 0.0, f64::INFINITY, &mut c)
            .unwrap();
        assert_eq!((h.object, h.normal), (1, DVec3::Z));
        assert!(
            g.closest(&down(-6.0, 0.0), 0.0, f64::INFINITY, &mut c)
                .is_none(),
            "off the square"
        );
        assert!(g.contains(0, DVec3::new(0.0, 0.0, 1.5)) && !g.contains(1, DVec3::ZERO));
        assert!(g.contains(3, DVec3::new(-3.0, 0.0, 1.0)));
        assert_ne!(Geometry::key(&s), Geometry::key(&Scene::default()));
    }

    #[test]
    fn bad_objects_name_their_field() {
        let s = Scene {
            objects: vec![Object::Box {
                min: [0.0, 0.0, 0.0],
                max: [1.0, f64::NAN, 1.0],
                material: "default".into(),
            }],
            ..Scene::default()
        };
        assert!(Geometry::from_scene(&s)
            .unwrap_err()
            .to_string()
            .starts_with("objects[0].max"));
    }
}
