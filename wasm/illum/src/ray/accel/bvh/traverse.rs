//! Front-to-back traversal of the BVH with the four-wide f32 slab test.
//!
//! **The slab test in f32, conservatively.** The ray is given in f64; the node boxes are f32.
//! With the direction scaled by a power of two to `‖u‖∞ ∈ [1, 2)` (exact, and `t` scales with
//! it), `u` rounded to f32 and its inverse taken, a box face `b` is crossed at
//! `t̂ = b·(1/u) − o·(1/u)`. Against the exact crossing `(b − o)/u` of the f64 ray this is off by
//! at most about `5u₃₂(|b| + 2|o|)/|u|` (the rounding of `o`, of `1/u`, of both products and of
//! the difference; `u₃₂ = 2⁻²⁴`). So every box is widened by `Δ = 8u₃₂(R + 2‖o‖∞)`, `R` the
//! largest coordinate of any box: in `t` that is `Δ/|u|` on each axis, folded into the per-ray
//! constants (`t_near = b·inv − (o·inv + Δ|inv|)`), which costs nothing per node. A box holding a
//! hit is therefore never rejected; the exact test decides. A zero direction component becomes
//! `2⁻⁶⁰` (the ray then crosses that slab only after an astronomical `t`, which the widening by
//! `Δ·2⁶⁰` keeps conservative), so no `0·∞` arises. A ray whose constants do not fit in f32
//! (an origin beyond about 10²⁰) is traversed without culling — slow, still exact.

use super::{Bvh, Node, EMPTY};
use crate::ray::accel::{Aggregate, Best, BriefHit, Primitives, Query};
use crate::ray::counts::Counts;
use crate::ray::hit::Hit;
use crate::ray::ray::Ray64;
use crate::ray::real::Real;
use glam::{DVec3, Vec4};

/// Entries of the traversal stack kept on the machine stack; a deeper tree (three entries per
/// level at most) spills into a vector.
const STACK: usize = 64;
const U32: f32 = f32::EPSILON / 2.0;
/// What a zero direction component becomes.
const TINY: f32 = 1.0 / (1u64 << 60) as f32;

/// What a ray's slab constants are made of: its direction scaled by a power of two to
/// `‖u‖∞ ∈ [1, 2)` and rounded to f32 (a zero component made [`TINY`]), its origin in f32, the
/// widening `Δ` and the `t` of the scaled direction per `t` of the given one.
#[derive(Debug, Clone, Copy)]
pub(super) struct Scaled {
    pub(super) u: [f32; 3],
    pub(super) o: [f32; 3],
    pub(super) delta: f32,
    pub(super) per_t: f64,
}

impl Scaled {
    #[inline]
    pub(super) fn new(ray: &Ray64, reach: f32) -> Scaled {
        let (u, per_t) = Scaled::direction(ray.direction);
        let (o, delta) = Scaled::origin(ray.origin, reach);
        Scaled { u, o, delta, per_t }
    }

    /// The scaled direction and the `t` of it per `t` of `d`.
    #[inline]
    pub(super) fn direction(d: DVec3) -> ([f32; 3], f64) {
        let (scale, per_t) = pow2_normalizer(largest(d.abs().to_array()));
        let u = [0, 1, 2].map(|k| {
            let dk = (d[k] * scale) as f32;
            if dk.abs() < TINY {
                TINY
            } else {
                dk
            }
        });
        (u, per_t)
    }

    /// The origin in f32 and the widening `Δ` (the same for every ray from one point).
    #[inline]
    pub(super) fn origin(o: DVec3, reach: f32) -> ([f32; 3], f32) {
        let o = o.as_vec3();
        (
            o.to_array(),
            8.0 * U32 * (reach + 2.0 * largest(o.abs().to_array())),
        )
    }
}

/// A ray in the form the single ray's slab test uses: its constants, each splatted over four
/// lanes (a node's four boxes). A packet computes the same numbers four rays at a time.
struct BoxRay {
    inv: [Vec4; 3],
    c_near: [Vec4; 3],
    c_far: [Vec4; 3],
    /// Row of `Node::planes` holding the near (and far) plane of each axis.
    near: [usize; 3],
    far: [usize; 3],
    /// `t` of the scaled direction per `t` of the given one.
    per_t: f64,
    /// All constants finite: culling is safe.
    cull: bool,
}

impl BoxRay {
    fn new(ray: &Ray64, reach: f32) -> BoxRay {
        let s = Scaled::new(ray, reach);
        let mut r = BoxRay {
            inv: [Vec4::ZERO; 3],
            c_near: [Vec4::ZERO; 3],
            c_far: [Vec4::ZERO; 3],
            near: [0; 3],
            far: [0; 3],
            per_t: s.per_t,
            cull: false,
        };
        let mut cull = s.o.iter().all(|x| x.is_finite()) && s.delta.is_finite();
        for k in 0..3 {
            let i = 1.0 / s.u[k];
            let pad = s.delta * i.abs();
            let oi = s.o[k] * i;
            r.inv[k] = Vec4::splat(i);
            r.c_near[k] = Vec4::splat(oi + pad);
            r.c_far[k] = Vec4::splat(oi - pad);
            cull &= (oi + pad).is_finite() && (oi - pad).is_finite();
            (r.near[k], r.far[k]) = if i >= 0.0 { (k, k + 3) } else { (k + 3, k) };
        }
        r.cull = cull;
        r
    }

    /// The entry `t` of each child box (scaled), and the mask of the children the ray meets
    /// within `[t_min, t_max]` (scaled).
    #[inline(always)]
    fn test(&self, n: &Node, t_min: Vec4, t_max: Vec4) -> (Vec4, u32) {
        if !self.cull {
            let live = n.child.map(|c| c != EMPTY);
            let mask = live
                .iter()
                .enumerate()
                .fold(0, |m, (i, &l)| m | ((l as u32) << i));
            return (t_min, mask);
        }
        let row = |r: usize| Vec4::from_array(n.planes[r]);
        let t0x = row(self.near[0]) * self.inv[0] - self.c_near[0];
        let t0y = row(self.near[1]) * self.inv[1] - self.c_near[1];
        let t0z = row(self.near[2]) * self.inv[2] - self.c_near[2];
        let t1x = row(self.far[0]) * self.inv[0] - self.c_far[0];
        let t1y = row(self.far[1]) * self.inv[1] - self.c_far[1];
        let t1z = row(self.far[2]) * self.inv[2] - self.c_far[2];
        let t_near = t0x.max(t0y).max(t0z.max(t_min));
        let t_far = t1x.min(t1y).min(t1z.min(t_max));
        (t_near, t_near.cmple(t_far).bitmask())
    }
}

/// What a leaf visit tells the walk.
enum Visit {
    Continue,
    /// A nearer hit at this `t`: boxes beyond it need no visit.
    Limit(f64),
    /// Done (a shadow feeler found a blocker).
    Stop,
}

/// The largest of three values, by comparisons: a scalar `max` is a library call in wasm
/// (whose own instruction treats NaN differently). What comes of a NaN depends on its place;
/// the callers check finiteness.
fn largest<T: PartialOrd + Copy>([x, y, z]: [T; 3]) -> T {
    let m = if y > x { y } else { x };
    if z > m {
        z
    } else {
        m
    }
}

/// The power of two `s` with `s·x ∈ [1, 2)` and its inverse, from the exponent bits (the
/// general routine, which also handles subnormal and huge `x`, takes a logarithm: too slow once
/// per ray; and the inverse of a power of two is exact).
fn pow2_normalizer(x: f64) -> (f64, f64) {
    let e = (x.to_bits() >> 52) & 0x7ff;
    if (1..2046).contains(&e) {
        (f64::from_bits((2046 - e) << 52), f64::from_bits(e << 52))
    } else {
        let s = <f64 as Real>::pow2_normalizer(x);
        (s, 1.0 / s)
    }
}

/// The scaled `t` rounded up (for an upper limit) or down (a lower one), in f32.
pub(super) fn up(t: f64) -> f32 {
    super::f32_up(t)
}

pub(super) fn down(t: f64) -> f32 {
    super::f32_down(t)
}

impl<P: Primitives> Bvh<P> {
    /// Walks the tree front to back, calling `leaf(start, count)` for each leaf whose box the
    /// ray enters before the nearest hit so far.
    #[inline(always)]
    fn walk(
        &self,
        ray: &Ray64,
        t_min: f64,
        t_max: f64,
        counts: &mut Counts,
        mut leaf: impl FnMut(usize, usize, &mut Counts) -> Visit,
    ) {
        let r = BoxRay::new(ray, self.reach);
        let t_min4 = Vec4::splat(down(t_min * r.per_t));
        let mut limit = up(t_max * r.per_t);
        let mut stack = [(0u32, 0u32, 0.0f32); STACK];
        let mut spill: Vec<(u32, u32, f32)> = Vec::new();
        let mut top = 1;
        stack[0] = (0, 0, f32::NEG_INFINITY);
        let mut boxes = 0u64;
        loop {
            let (child, count, t_enter) = if let Some(e) = spill.pop() {
                e
            } else if top > 0 {
                top -= 1;
                stack[top]
            } else {
                break;
            };
            if t_enter > limit {
                continue;
            }
            if count > 0 {
                match leaf(child as usize, count as usize, counts) {
                    Visit::Continue => {}
                    Visit::Limit(t) => {
                        let t = up(t * r.per_t);
                        if t < limit {
                            limit = t;
                        }
                    }
                    Visit::Stop => break,
                }
                continue;
            }
            let node = &self.nodes[child as usize];
            boxes += node.boxes();
            let (t_near, mut mask) = r.test(node, t_min4, Vec4::splat(limit));
            let t_near = t_near.to_array();
            // Push the hit children farthest first, so the nearest is taken next.
            let mut hits = [(0.0f32, 0usize); 4];
            let mut n = 0;
            while mask != 0 {
                let i = mask.trailing_zeros() as usize;
                mask &= mask - 1;
                let mut j = n;
                while j > 0 && hits[j - 1].0 < t_near[i] {
                    hits[j] = hits[j - 1];
                    j -= 1;
                }
                hits[j] = (t_near[i], i);
                n += 1;
            }
            for &(t, i) in &hits[..n] {
                let e = (node.child[i], node.count[i], t);
                if top < STACK && spill.is_empty() {
                    stack[top] = e;
                    top += 1;
                } else {
                    spill.push(e);
                }
            }
        }
        counts.node_box += boxes;
    }
}

impl<P: Primitives> Aggregate for Bvh<P> {
    fn closest_hit(&self, ray: &Ray64, t_min: f64, t_max: f64, counts: &mut Counts) -> Option<Hit> {
        let q = Query::new(&self.prims, ray, t_min, t_max);
        let mut best: Option<Best> = None;
        self.walk(ray, t_min, t_max, counts, |start, count, counts| {
            let before = best.map(|b| b.t);
            for k in start..start + count {
                q.consider(k, &mut best, counts);
            }
            match best {
                Some(b) if Some(b.t) != before => Visit::Limit(b.t),
                _ => Visit::Continue,
            }
        });
        q.hit(best)
    }

    fn any_hit(&self, ray: &Ray64, t_min: f64, t_max: f64, counts: &mut Counts) -> bool {
        let q = Query::new(&self.prims, ray, t_min, t_max);
        let mut hit = false;
        self.walk(ray, t_min, t_max, counts, |start, count, counts| {
            hit = (start..start + count).any(|k| q.blocks(k, counts));
            if hit {
                Visit::Stop
            } else {
                Visit::Continue
            }
        });
        hit
    }

    fn closest_hits(
        &self,
        rays: &[Ray64],
        t_min: f64,
        t_max: f64,
        counts: &mut Counts,
        out: &mut Vec<Option<Hit>>,
    ) {
        let mut stack = super::packet::Stack::default();
        for packet in rays.chunks(super::packet::PACKET) {
            self.closest_hits_packet(packet, t_min, t_max, counts, &mut stack, out);
        }
    }

    fn closest_briefs(
        &self,
        rays: &[Ray64],
        t_min: f64,
        t_max: f64,
        counts: &mut Counts,
        out: &mut Vec<Option<BriefHit>>,
    ) {
        let mut stack = super::packet::Stack::default();
        for packet in rays.chunks(super::packet::PACKET) {
            self.closest_briefs_packet(packet, t_min, t_max, counts, &mut stack, out);
        }
    }
}
