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
    /// The weights of vertices 0, 1, 2 before their division by `sum` (the watertight test's
    /// edge functions `U, V, W` and their sum; a test with the weights at hand gives them with
    /// `sum` 1). Only the nearest of the candidates a ray meets is ever asked for its
    /// barycentrics, so the divisions wait until then.
    pub weights: [R; 3],
    pub sum: R,
}

impl<R: Real> TriangleHit<R> {
    /// Barycentric weights of vertices 0, 1, 2 (summing to 1 up to rounding). A sum of 0 (a
    /// triangle far below the precision's resolution in ray space, hit by exact signs) gives
    /// the centroid's.
    pub fn barycentric(&self) -> [R; 3] {
        if self.sum != R::ZERO {
            self.weights.map(|x| x / self.sum)
        } else {
            let third = R::ONE / (R::TWO + R::ONE);
            [third; 3]
        }
    }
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
    let t = if det != R::ZERO {
        (u * a.z + v * b.z + w * c.z) / det
    } else {
        // Inside by exact signs, yet every edge function rounded to 0: a triangle far below the
        // precision's resolution in ray space. Any of its points is as good: use the centroid.
        let third = R::ONE / (R::TWO + R::ONE);
        (a.z + b.z + c.z) * third
    };
    (t > t_min && t < t_max && t.is_finite()).then_some(TriangleHit {
        t,
        weights: [u, v, w],
        sum: det,
    })
}

/// The f64 test of one triangle for two rays whose frames share their axes (`k_x`, `k_y`,
/// `k_z`), each lane the same operations as [`WatertightRay::intersect`] on its ray: the same
/// results to the last bit. Two rays of a packet meet the same triangles; the pair shares the
/// loads of the vertices and axes, and in wasm the two rays go in the two lanes of an f64x2.
#[inline(always)]
pub fn intersect_pair(
    w: [&WatertightRay<glam::DVec3>; 2],
    v: [glam::DVec3; 3],
    t_min: f64,
    t_max: [f64; 2],
) -> [Option<TriangleHit<f64>>; 2] {
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    {
        pair_simd(w, v, t_min, t_max)
    }
    #[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
    {
        pair_scalar(w, v, t_min, t_max)
    }
}

/// [`intersect_pair`] lane by lane.
#[cfg_attr(
    all(target_arch = "wasm32", target_feature = "simd128"),
    allow(dead_code)
)]
#[inline(always)]
fn pair_scalar(
    w: [&WatertightRay<glam::DVec3>; 2],
    [a, b, c]: [glam::DVec3; 3],
    t_min: f64,
    t_max: [f64; 2],
) -> [Option<TriangleHit<f64>>; 2] {
    [0, 1].map(|l| w[l].intersect(a, b, c, t_min, t_max[l]))
}

/// [`intersect_pair`] with the two rays in the two lanes of wasm's f64x2: the same IEEE
/// operations as the scalar test (a component of `p − o` is the difference of the
/// components), so the same results to the last bit.
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
#[inline(always)]
fn pair_simd(
    w: [&WatertightRay<glam::DVec3>; 2],
    v: [glam::DVec3; 3],
    t_min: f64,
    t_max: [f64; 2],
) -> [Option<TriangleHit<f64>>; 2] {
    use core::arch::wasm32::*;
    let (kx, ky, kz) = (w[0].kx, w[0].ky, w[0].kz);
    let (ox, oy, oz) = (
        f64x2(w[0].origin[kx], w[1].origin[kx]),
        f64x2(w[0].origin[ky], w[1].origin[ky]),
        f64x2(w[0].origin[kz], w[1].origin[kz]),
    );
    let (sx, sy, sz) = (
        f64x2(w[0].sx, w[1].sx),
        f64x2(w[0].sy, w[1].sy),
        f64x2(w[0].sz, w[1].sz),
    );
    let shear = |p: glam::DVec3| {
        let dz = f64x2_sub(f64x2_splat(p[kz]), oz);
        (
            f64x2_sub(f64x2_sub(f64x2_splat(p[kx]), ox), f64x2_mul(sx, dz)),
            f64x2_sub(f64x2_sub(f64x2_splat(p[ky]), oy), f64x2_mul(sy, dz)),
            f64x2_mul(sz, dz),
        )
    };
    let (a, b, c) = (shear(v[0]), shear(v[1]), shear(v[2]));
    let edge = |p: (v128, v128, v128), q: (v128, v128, v128)| {
        f64x2_sub(f64x2_mul(p.0, q.1), f64x2_mul(p.1, q.0))
    };
    let (u, v, w) = (edge(c, b), edge(a, c), edge(b, a));
    let zero = f64x2_splat(0.0);
    let neg = v128_or(
        v128_or(f64x2_lt(u, zero), f64x2_lt(v, zero)),
        f64x2_lt(w, zero),
    );
    let pos = v128_or(
        v128_or(f64x2_gt(u, zero), f64x2_gt(v, zero)),
        f64x2_gt(w, zero),
    );
    let outside = i64x2_bitmask(v128_and(neg, pos));
    if outside == 0b11 {
        return [None, None];
    }
    let lane = |x: v128, l: usize| {
        if l == 0 {
            f64x2_extract_lane::<0>(x)
        } else {
            f64x2_extract_lane::<1>(x)
        }
    };
    [0, 1].map(|l| {
        if outside >> l & 1 == 1 {
            return None;
        }
        let s = |p: (v128, v128, v128)| Sheared {
            x: lane(p.0, l),
            y: lane(p.1, l),
            z: lane(p.2, l),
        };
        let uvw = [lane(u, l), lane(v, l), lane(w, l)];
        inside_or_on_edges(s(a), s(b), s(c), uvw, t_min, t_max[l])
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ray::ray::{Ray32, Ray64};
    use glam::{DVec3, Vec3};

    #[test]
    fn barycentrics_are_the_weights_over_their_sum() {
        let h = TriangleHit {
            t: 1.0,
            weights: [-6.0, -3.0, -3.0],
            sum: -12.0,
        };
        assert_eq!(h.barycentric(), [0.5, 0.25, 0.25]);
        // A sum of 0 (every edge function rounded to 0): the centroid, finite.
        let h = TriangleHit {
            t: 1.0,
            weights: [0.0f64; 3],
            sum: 0.0,
        };
        assert_eq!(h.barycentric(), [1.0 / 3.0; 3]);
    }

    #[test]
    fn centre_hit_and_barycentrics() {
        let r = Ray64::new(DVec3::new(0.25, 0.25, 5.0), -DVec3::Z).unwrap();
        let w = WatertightRay::new(&r);
        let h = w
            .intersect(DVec3::ZERO, DVec3::X, DVec3::Y, 0.0, f64::INFINITY)
            .unwrap();
        assert_eq!(h.t, 5.0);
        assert_eq!(h.barycentric(), [0.5, 0.25, 0.25]);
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
