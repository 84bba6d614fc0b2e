//! The ray-triangle test of Möller and Trumbore ("Fast, Minimum Storage Ray/Triangle
//! Intersection", 1997), kept beside the watertight test to show why the latter exists: it
//! solves `O + t·u = (1 − b₁ − b₂)·A + b₁·B + b₂·C` by Cramer's rule with edge vectors from the
//! triangle's first vertex, so two triangles sharing an edge compute the edge's barycentric
//! coordinate differently, and a ray passing through the shared edge can fall outside both
//! (a leak) or inside both (a double hit).
//!
//! The original rejects `|det| < 10⁻⁶` as parallel, which loses small triangles at any scale;
//! here only `det = 0` is rejected. Bounds are inclusive (`b ≥ 0`, `b₁ + b₂ ≤ 1`), as in the
//! paper.

use super::ray::Ray;
use super::real::{Real, Vector};
use super::watertight::TriangleHit;

/// The Möller–Trumbore test against `(a, b, c)` in `(t_min, t_max)`. A triangle parallel to
/// the ray (`det = 0`, including zero-area triangles) is never hit.
pub fn intersect<V: Vector>(
    ray: &Ray<V>,
    a: V,
    b: V,
    c: V,
    t_min: V::R,
    t_max: V::R,
) -> Option<TriangleHit<V::R>> {
    let zero = <V::R as Real>::ZERO;
    let one = <V::R as Real>::ONE;
    let e1 = b - a;
    let e2 = c - a;
    let p = ray.direction.cross(e2);
    let det = e1.dot(p);
    if det == zero || !det.is_finite() {
        return None;
    }
    let inv = one / det;
    let s = ray.origin - a;
    let b1 = s.dot(p) * inv;
    if b1 < zero || b1 > one {
        return None;
    }
    let q = s.cross(e1);
    let b2 = ray.direction.dot(q) * inv;
    if b2 < zero || b1 + b2 > one {
        return None;
    }
    let t = e2.dot(q) * inv;
    (t > t_min && t < t_max && t.is_finite()).then_some(TriangleHit {
        t,
        weights: [one - b1 - b2, b1, b2],
        sum: one,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ray::ray::Ray64;
    use glam::DVec3;

    #[test]
    fn centre_hit() {
        let r = Ray64::new(DVec3::new(0.25, 0.25, 5.0), -DVec3::Z).unwrap();
        let h = intersect(&r, DVec3::ZERO, DVec3::X, DVec3::Y, 0.0, f64::INFINITY).unwrap();
        assert_eq!(h.t, 5.0);
        assert_eq!(h.barycentric(), [0.5, 0.25, 0.25]);
        let par = Ray64::new(DVec3::new(0.25, 0.25, 0.0), DVec3::X).unwrap();
        assert!(intersect(&par, DVec3::ZERO, DVec3::X, DVec3::Y, 0.0, f64::INFINITY).is_none());
    }
}
