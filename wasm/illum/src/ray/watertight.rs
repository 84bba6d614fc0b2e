//! The watertight ray-triangle test of Woop, Benthin and Wald ("Watertight Ray/Triangle
//! Intersection", JCGT 2(1), 2013), with a tie-breaking rule that also makes it count every
//! ray exactly once on shared edges and vertices.
//!
//! **Ray space.** The ray is turned into the +z axis of a sheared frame: the axis `k_z` of the
//! direction's largest component becomes z, the other two (swapped when `u_{k_z} < 0`, to keep
//! the winding) become x and y, and each vertex relative to the origin is sheared,
//! `x = A_{k_x} − S_x·A_{k_z}`, `y = A_{k_y} − S_y·A_{k_z}` with `S_x = u_{k_x}/u_{k_z}`,
//! `S_y = u_{k_y}/u_{k_z}`. The ray now pierces the triangle exactly when the origin of the 2D
//! plane is inside the sheared triangle. A vertex is sheared the same way whichever triangle uses
//! it, so neighbouring triangles see bit-identical shared edges.
//!
//! **Edge functions.** `U = C_x·B_y − C_y·B_x`, `V = A_x·C_y − A_y·C_x`, `W = B_x·A_y − B_y·A_x`
//! (twice the signed areas of the sub-triangles at the origin). Rounding is monotonic, so if
//! `a·b > c·d` exactly then `fl(a·b) ≥ fl(c·d)`: the computed sign is either right or zero, never
//! wrong. A zero is recomputed exactly (in f64 for the f32 test — products of f32 are exact
//! there — as the paper does; for the f64 test by error-free product expansions).
//!
//! **Ties.** The paper counts an exact zero as inside, so a ray exactly through a shared edge
//! hits both triangles. Here an exact zero is resolved by *simulation of simplicity*: the origin
//! of the 2D plane is moved by an infinitesimal `(ε, ε²)`, which changes an edge function by
//! `g·(ε, ε²)` where `g = (P_y − Q_y, Q_x − P_x)` is its gradient (for `E = P_x·Q_y − P_y·Q_x`).
//! The moved point lies on no line through two vertices (only a zero-length edge has `g = 0`), so
//! it is strictly inside exactly one of two triangles sharing an edge, and exactly one triangle of
//! the fan around a shared vertex: no leak and no double count on a closed mesh, whatever the
//! mesh's winding. Only differences of sheared coordinates enter `g`, whose signs are exact.
//!
//! Degenerate input: a triangle with zero area in ray space (collinear vertices, or seen exactly
//! edge-on) is never hit; a non-finite sheared coordinate (coordinates beyond the precision's
//! range) is a miss.

use super::ray::Ray;
use super::real::{Real, Vector};

/// The per-ray constants of the test: the axis permutation and the shear.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WatertightRay<V: Vector> {
    pub origin: V,
    pub kx: usize,
    pub ky: usize,
    pub kz: usize,
    pub sx: V::R,
    pub sy: V::R,
    pub sz: V::R,
}

/// A vertex in ray space: sheared x, y and the scaled z, `S_z·A_{k_z}` (the ray parameter of
/// the vertex's depth).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sheared<R> {
    pub x: R,
    pub y: R,
    pub z: R,
}

/// A ray-triangle intersection.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TriangleHit<R> {
    /// The ray parameter, in units of the ray's direction.
    pub t: R,
    /// Barycentric weights of vertices 0, 1, 2 (summing to 1 up to rounding).
    pub barycentric: [R; 3],
}

impl<V: Vector> WatertightRay<V> {
    /// The constants for `ray` (whose direction is non-zero, see [`Ray::new`]).
    pub fn new(ray: &Ray<V>) -> Self {
        let d = ray.direction;
        let kz = d.max_abs_axis();
        let mut kx = (kz + 1) % 3;
        let mut ky = (kx + 1) % 3;
        // Looking down −z would mirror the frame; swapping x and y keeps the winding.
        if d.get(kz) < <V::R as Real>::ZERO {
            std::mem::swap(&mut kx, &mut ky);
        }
        let dz = d.get(kz);
        WatertightRay {
            origin: ray.origin,
            kx,
            ky,
            kz,
            sx: d.get(kx) / dz,
            sy: d.get(ky) / dz,
            sz: <V::R as Real>::ONE / dz,
        }
    }

    /// A vertex in ray space. Meshes shear each vertex once per ray and reuse it for every
    /// triangle around it.
    #[inline(always)]
    pub fn shear(&self, p: V) -> Sheared<V::R> {
        let a = p - self.origin;
        let az = a.get(self.kz);
        Sheared {
            x: a.get(self.kx) - self.sx * az,
            y: a.get(self.ky) - self.sy * az,
            z: self.sz * az,
        }
    }

    /// The test against the triangle `(a, b, c)` in `(t_min, t_max)`.
    pub fn intersect(
        &self,
        a: V,
        b: V,
        c: V,
        t_min: V::R,
        t_max: V::R,
    ) -> Option<TriangleHit<V::R>> {
        intersect_sheared(self.shear(a), self.shear(b), self.shear(c), t_min, t_max)
    }
}

/// The exact sign of an edge function whose rounded value is `e`: `e`'s own sign when it is
/// non-zero (monotonic rounding makes it right), otherwise the exact sign of `p_x·q_y − p_y·q_x`.
fn edge_sign<R: Real>(e: R, p: &Sheared<R>, q: &Sheared<R>) -> R {
    if e > R::ZERO {
        R::ONE
    } else if e < R::ZERO {
        -R::ONE
    } else {
        R::exact_sign_of_difference_of_products(p.x, q.y, p.y, q.x)
    }
}

/// The sign an exactly-zero edge function `p_x·q_y − p_y·q_x` takes when the 2D origin moves
/// by `(ε, ε²)`: the sign of its gradient's x component, or of its y component when that is 0.
fn perturbed_sign<R: Real>(p: &Sheared<R>, q: &Sheared<R>) -> R {
    let gx = p.y - q.y;
    let gy = q.x - p.x;
    let g = if gx != R::ZERO { gx } else { gy };
    if g > R::ZERO {
        R::ONE
    } else if g < R::ZERO {
        -R::ONE
    } else {
        R::ZERO
    }
}

/// The test on vertices already in ray space (see the module comment for the rules).
///
/// Most rays miss most triangles they are tested against, on the first sign test: that part is
/// inlined where triangles are tested, and the rest is a call.
#[inline(always)]
pub fn intersect_sheared<R: Real>(
    a: Sheared<R>,
    b: Sheared<R>,
    c: Sheared<R>,
    t_min: R,
    t_max: R,
) -> Option<TriangleHit<R>> {
    let u = c.x * b.y - c.y * b.x;
    let v = a.x * c.y - a.y * c.x;
    let w = b.x * a.y - b.y * a.x;
    // Mixed non-zero signs: outside, and rounded signs are never wrong (the paper's test).
    let z = R::ZERO;
    if (u < z || v < z || w < z) && (u > z || v > z || w > z) {
        return None;
    }
    inside_or_on_edges(a, b, c, [u, v, w], t_min, t_max)
}

/// The rest of [`intersect_sheared`], for edge functions `[u, v, w]` without mixed signs.
#[inline(never)]
fn inside_or_on_edges<R: Real>(
    a: Sheared<R>,
    b: Sheared<R>,
    c: Sheared<R>,
    [u, v, w]: [R; 3],
    t_min: R,
    t_max: R,
) -> Option<TriangleHit<R>> {
    if !(u.is_finite() && v.is_finite() && w.is_finite()) {
        return None;
    }
    let mut signs = [
        edge_sign(u, &c, &b),
        edge_sign(v, &a, &c),
        edge_sign(w, &b, &a),
    ];
    // The triangle's orientation in ray space: the common sign of the non-zero edge functions.
    let has_pos = signs.iter().any(|&s| s > R::ZERO);
    let has_neg = signs.iter().any(|&s| s < R::ZERO);
    if has_pos && has_neg {
        return None;
    }
    if !has_pos && !has_neg {
        // All three exactly zero: the triangle has no area in ray space.
        return None;
    }
    let sigma = if has_pos { R::ONE } else { -R::ONE };
    // Exact zeros: the origin lies on an edge's line; the perturbation decides.
    let edges = [(&c, &b), (&a, &c), (&b, &a)];
    for (s, (p, q)) in signs.iter_mut().zip(edges) {
        if *s == R::ZERO {
            *s = perturbed_sign(p, q);
            if *s != sigma {
                return None;
            }
        }
    }
    let det = u + v + w;
    let (t, bary) = if det != R::ZERO {
        let t = (u * a.z + v * b.z + w * c.z) / det;
        (t, [u / det, v / det, w / det])
    } else {
        // Inside by exact signs, yet every edge function rounded to 0: a triangle far below the
        // precision's resolution in ray space. Any of its points is as good: use the centroid.
        let third = R::ONE / (R::TWO + R::ONE);
        ((a.z + b.z + c.z) * third, [third, third, third])
    };
    (t > t_min && t < t_max && t.is_finite()).then_some(TriangleHit {
        t,
        barycentric: bary,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ray::ray::{Ray32, Ray64};
    use glam::{DVec3, Vec3};

    #[test]
    fn centre_hit_and_barycentrics() {
        let r = Ray64::new(DVec3::new(0.25, 0.25, 5.0), -DVec3::Z).unwrap();
        let w = WatertightRay::new(&r);
        let h = w
            .intersect(DVec3::ZERO, DVec3::X, DVec3::Y, 0.0, f64::INFINITY)
            .unwrap();
        assert_eq!(h.t, 5.0);
        assert_eq!(h.barycentric, [0.5, 0.25, 0.25]);
        // Either winding is hit.
        assert!(w
            .intersect(DVec3::ZERO, DVec3::Y, DVec3::X, 0.0, f64::INFINITY)
            .is_some());
        assert!(w
            .intersect(DVec3::ZERO, DVec3::X, DVec3::Y, 0.0, 5.0)
            .is_none());
    }

    #[test]
    fn shared_edge_belongs_to_exactly_one_triangle() {
        // The unit square split along its diagonal; rays straight down through the diagonal,
        // through the edge midpoints and through the four corners.
        let (p0, p1, p2, p3) = (Vec3::ZERO, Vec3::X, Vec3::new(1.0, 1.0, 0.0), Vec3::Y);
        let tris = [[p0, p1, p2], [p0, p2, p3]];
        for (x, y) in [(0.5, 0.5), (0.25, 0.25), (0.75, 0.75)] {
            let r = Ray32::new(Vec3::new(x, y, 1.0), -Vec3::Z).unwrap();
            let w = WatertightRay::new(&r);
            let n = tris
                .iter()
                .filter(|t| w.intersect(t[0], t[1], t[2], 0.0, f32::INFINITY).is_some())
                .count();
            assert_eq!(n, 1, "({x}, {y})");
        }
        // The square's own boundary (edge x = 0, the corners): the perturbation (ε, ε²) moves
        // the point into the square only at the corner (0, 0) and along the left and bottom edges.
        let count = |x: f32, y: f32| {
            let r = Ray32::new(Vec3::new(x, y, 1.0), -Vec3::Z).unwrap();
            let w = WatertightRay::new(&r);
            tris.iter()
                .filter(|t| w.intersect(t[0], t[1], t[2], 0.0, f32::INFINITY).is_some())
                .count()
        };
        assert_eq!(count(0.0, 0.0), 1);
        assert_eq!(count(0.0, 0.5), 1);
        assert_eq!(count(0.5, 0.0), 1);
        assert_eq!(count(1.0, 0.5), 0);
        assert_eq!(count(0.5, 1.0), 0);
        assert_eq!(count(1.0, 1.0), 0);
    }

    #[test]
    fn degenerate_triangles_are_never_hit() {
        let r = Ray64::new(DVec3::new(0.5, 0.0, 1.0), -DVec3::Z).unwrap();
        let w = WatertightRay::new(&r);
        let (a, b) = (DVec3::ZERO, DVec3::X);
        assert!(w
            .intersect(a, b, DVec3::new(2.0, 0.0, 0.0), 0.0, f64::INFINITY)
            .is_none());
        assert!(w.intersect(a, a, a, 0.0, f64::INFINITY).is_none());
        // Edge-on: the triangle's plane contains the ray.
        let r = Ray64::new(DVec3::new(0.25, 0.0, 1.0), -DVec3::Z).unwrap();
        let w = WatertightRay::new(&r);
        assert!(w
            .intersect(a, b, DVec3::new(0.0, 0.0, -1.0), 0.0, f64::INFINITY)
            .is_none());
    }
}
