//! What an intersection reports.

use super::counts::Counts;
use super::ray::Ray64;
use glam::{DVec2, DVec3};
use serde::Serialize;

/// The nearest intersection of a ray with a shape inside the open interval `(t_min, t_max)`.
///
/// `normal` is the surface's own unit normal at `point`, facing as the surface defines its front
/// (outwards for closed solids — spheres, boxes, quadric solids, CSG results, closed meshes; for a
/// plane, polygon or triangle the side from which its vertices run counter-clockwise) — it is
/// *not* flipped towards the ray. `front` says on which side the ray arrives: `u·N < 0`, the
/// slide's front-face condition. A shading model that wants the normal facing the viewer uses
/// `if front { normal } else { -normal }`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Hit {
    /// The ray parameter, in units of the ray's direction.
    pub t: f64,
    pub point: DVec3,
    pub normal: DVec3,
    /// `u·N < 0`: the ray meets the front side. A grazing ray (`u·N = 0`) counts as back.
    pub front: bool,
    /// Index of the object in the list searched (set by [`super::closest_hit`]; 0 otherwise).
    pub object: u32,
    /// The part of the object hit: triangle of a mesh, face of a polyhedron, patch of a patch
    /// surface, leaf of a CSG tree (in depth-first order); 0 for single-surface objects.
    pub primitive: u32,
    /// The surface parameter `(u, v)` where the surface has one (sphere: longitude/latitude in
    /// [0, 1]; triangle: barycentric weights of vertices 1 and 2; patch: the patch parameters;
    /// plane/polygon: coordinates along the plane's two tangents).
    pub uv: Option<DVec2>,
}

impl Hit {
    /// The hit at `t` on `ray` with the surface normal `normal` (any length). A zero or
    /// non-finite normal — the apex of a cone, a degenerate surface point — is replaced by the
    /// unit vector against the ray, so every hit has a unit, finite normal.
    pub fn new(ray: &Ray64, t: f64, normal: DVec3, primitive: u32, uv: Option<DVec2>) -> Hit {
        Hit::at_point(ray, t, ray.at(t), normal, primitive, uv)
    }

    /// The same with the point given by the caller: the hit routines compute it from the
    /// surface where they can (a sphere's centre plus radius along the normal, a triangle's
    /// barycentric combination, a plane projection), which makes it accurate to a few ulps of
    /// its own magnitude even when the ray's origin is far away — the premise of
    /// [`super::offset_origin`]. A non-finite `point` is replaced by `ray.at(t)`.
    pub fn at_point(
        ray: &Ray64,
        t: f64,
        point: DVec3,
        normal: DVec3,
        primitive: u32,
        uv: Option<DVec2>,
    ) -> Hit {
        let point = if point.is_finite() { point } else { ray.at(t) };
        let normal = Hit::unit_normal(ray, normal);
        Hit {
            t,
            point,
            normal,
            front: ray.direction.dot(normal) < 0.0,
            object: 0,
            primitive,
            uv,
        }
    }

    /// `normal` made a unit vector; a zero or non-finite one becomes the unit vector against
    /// the ray (what every hit's normal is, see [`Hit::new`]).
    #[inline]
    pub fn unit_normal(ray: &Ray64, normal: DVec3) -> DVec3 {
        normal
            .try_normalize()
            .unwrap_or_else(|| -ray.direction.normalize_or(DVec3::Z))
    }
}

/// An object made of several parts or tests, whose work is worth counting (meshes, polyhedra,
/// patch surfaces, CSG trees, and [`super::Shape`] over all kinds).
pub trait Intersect {
    /// The nearest hit in `(t_min, t_max)`, adding the tests performed and saved to `counts`.
    fn intersect_counted(
        &self,
        ray: &Ray64,
        t_min: f64,
        t_max: f64,
        counts: &mut Counts,
    ) -> Option<Hit>;

    /// The nearest hit in `(t_min, t_max)`.
    fn intersect(&self, ray: &Ray64, t_min: f64, t_max: f64) -> Option<Hit> {
        self.intersect_counted(ray, t_min, t_max, &mut Counts::default())
    }
}
