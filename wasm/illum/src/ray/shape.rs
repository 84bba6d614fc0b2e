//! One closed set of shapes with one `match` per operation, and the brute-force closest hit over
//! a list of them (for `illum cast` and the tracer until acceleration structures arrive).

use super::aabb::Aabb;
use super::counts::Counts;
use super::csg::Csg;
use super::hit::{Hit, Intersect};
use super::mesh::{triangle_hit, TriangleMesh};
use super::patch::PatchSurface;
use super::plane::Plane;
use super::polygon::{FaceSelection, Polygon};
use super::polyhedron::Polyhedron;
use super::quadric::Quadric;
use super::ray::Ray64;
use super::sphere::Sphere;
use super::watertight::WatertightRay;
use glam::DVec3;

/// Every kind of object the ray module intersects.
#[derive(Debug, Clone, PartialEq)]
pub enum Shape {
    Sphere(Sphere),
    Plane(Plane),
    Polygon(Polygon),
    Polyhedron(Polyhedron),
    /// One triangle `(A, B, C)`, front side counter-clockwise, watertight test.
    Triangle([DVec3; 3]),
    Mesh(TriangleMesh),
    Box(Aabb),
    Quadric(Quadric),
    Csg(Csg),
    Patches(PatchSurface),
}

impl Intersect for Shape {
    /// The nearest hit in the open interval `(t_min, t_max)`, one `match` over the kinds.
    fn intersect_counted(
        &self,
        ray: &Ray64,
        t_min: f64,
        t_max: f64,
        counts: &mut Counts,
    ) -> Option<Hit> {
        match self {
            Shape::Sphere(s) => {
                counts.sphere += 1;
                s.intersect(ray, t_min, t_max)
            }
            Shape::Plane(p) => {
                counts.plane += 1;
                p.intersect(ray, t_min, t_max)
            }
            Shape::Polygon(p) => {
                p.intersect_counted(ray, t_min, t_max, FaceSelection::Both, counts)
            }
            Shape::Polyhedron(p) => p.intersect_counted(ray, t_min, t_max, counts),
            Shape::Triangle(tri) => {
                counts.triangle += 1;
                let [a, b, c] = *tri;
                let h = WatertightRay::new(ray).intersect(a, b, c, t_min, t_max)?;
                Some(triangle_hit(ray, *tri, &h, 0))
            }
            Shape::Mesh(m) => m.intersect_counted(ray, t_min, t_max, counts),
            Shape::Box(b) => {
                counts.aabb += 1;
                b.intersect(ray, t_min, t_max)
            }
            Shape::Quadric(q) => {
                counts.quadric += 1;
                q.intersect(ray, t_min, t_max)
            }
            Shape::Csg(c) => c.intersect_counted(ray, t_min, t_max, counts),
            Shape::Patches(p) => p.intersect_counted(ray, t_min, t_max, counts),
        }
    }
}

impl Shape {
    /// A box containing the shape; [`Aabb::EVERYTHING`] for unbounded ones (planes, unclipped
    /// cylinders, cones, paraboloids, hyperboloids).
    pub fn bounds(&self) -> Aabb {
        match self {
            Shape::Sphere(s) => Aabb {
                min: s.center - DVec3::splat(s.radius),
                max: s.center + DVec3::splat(s.radius),
            },
            Shape::Plane(_) => Aabb::EVERYTHING,
            Shape::Polygon(p) => Aabb::from_points(p.vertices.iter().copied()),
            Shape::Polyhedron(p) => {
                Aabb::from_points(p.faces.iter().flat_map(|f| f.vertices.iter().copied()))
            }
            Shape::Triangle(t) => Aabb::from_points(t.iter().copied()),
            Shape::Mesh(m) => Aabb::from_points(m.positions.iter().copied()),
            Shape::Box(b) => *b,
            Shape::Quadric(q) => q.bounds(),
            Shape::Csg(c) => c.bounds(),
            Shape::Patches(p) => p.bounds(),
        }
    }
}

/// The nearest hit over all `shapes` in `(t_min, t_max)`, by testing every one (each shape's own
/// bounding test still applies); `object` is the index into `shapes`.
pub fn closest_hit(
    shapes: &[Shape],
    ray: &Ray64,
    t_min: f64,
    t_max: f64,
    counts: &mut Counts,
) -> Option<Hit> {
    let mut best: Option<Hit> = None;
    for (i, s) in shapes.iter().enumerate() {
        let limit = best.map_or(t_max, |h| h.t);
        if let Some(mut h) = s.intersect_counted(ray, t_min, limit, counts) {
            h.object = i as u32;
            best = Some(h);
        }
    }
    best
}

/// Whether anything blocks the ray in `(t_min, t_max)` — the shadow feeler's question, which
/// stops at the first blocker instead of looking for the nearest.
pub fn any_hit(shapes: &[Shape], ray: &Ray64, t_min: f64, t_max: f64, counts: &mut Counts) -> bool {
    shapes
        .iter()
        .any(|s| s.intersect_counted(ray, t_min, t_max, counts).is_some())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn closest_of_several_and_any() {
        let shapes = vec![
            Shape::Sphere(Sphere::new(DVec3::new(0.0, 0.0, -10.0), 1.0).unwrap()),
            Shape::Box(
                Aabb::new(DVec3::new(-1.0, -1.0, -5.0), DVec3::new(1.0, 1.0, -4.0)).unwrap(),
            ),
            Shape::Plane(Plane::from_point_normal(DVec3::new(0.0, 0.0, -20.0), DVec3::Z).unwrap()),
        ];
        let r = Ray64::new(DVec3::ZERO, -DVec3::Z).unwrap();
        let mut counts = Counts::default();
        let h = closest_hit(&shapes, &r, 0.0, f64::INFINITY, &mut counts).unwrap();
        assert_eq!((h.object, h.t), (1, 4.0));
        assert_eq!((counts.sphere, counts.aabb, counts.plane), (1, 1, 1));
        assert!(any_hit(&shapes, &r, 0.0, 4.5, &mut counts));
        assert!(!any_hit(&shapes, &r, 0.0, 3.5, &mut counts));
        assert_eq!(shapes[2].bounds(), Aabb::EVERYTHING);
    }
}
