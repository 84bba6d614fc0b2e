//! Packets of rays through the BVH: up to 64 neighbouring rays (a [`TILE`] of 16×4 pixels of a
//! primary-ray image) walk the tree together.
//!
//! - **Inner nodes: one interval test for the packet.** Over the packet, each ray constant of the
//!   slab test lies in a range (`1/u` from its smallest to its largest value, …), and interval
//!   arithmetic on those ranges bounds what any of the rays' own tests can give (see
//!   `Lanes::interval`). One vector test of a node's four children against the bounds rejects
//!   the children no ray can enter, and the packet goes into the others whole. What a node costs
//!   — fetching it, its test, ordering its children, the stack — is paid once per packet
//!   instead of once per ray.
//! - **Leaves: each ray's own test.** Before a leaf's primitives, each ray of the packet takes
//!   the single ray's conservative f32 slab test of [`super::traverse`] against the leaf's box,
//!   four rays per SIMD operation (the lanes hold rays here, where the single ray's walk puts a
//!   node's four boxes on them), with its own interval up to its own nearest hit so far. A ray
//!   therefore tests the primitives of exactly the leaves its own walk would, and finds the hit
//!   it finds alone, which is brute force's: only the order in which it meets the leaves can
//!   differ, and the tie rule of [`Query::consider`] makes that order irrelevant.
//!
//! A packet needs rays that share the signs of their direction (they then share the near and
//! the far plane of each axis) and whose constants fit in f32; any other group is cast ray by
//! ray.

use super::traverse::{down, up, Scaled};
use super::{Bvh, Node};
use crate::ray::accel::{Aggregate, Best, BriefHit, Primitives, Query};
use crate::ray::counts::Counts;
use crate::ray::hit::Hit;
use crate::ray::ray::Ray64;
use glam::Vec4;

/// The pixels of a primary-ray image that make a packet: 16 columns by 4 rows (64 rays:
/// measured in wasm, 32 rays in 8 × 4 took about 2 % longer a frame, and 16 in 4 × 4 7 % longer).
pub const TILE: (u32, u32) = (16, 4);
/// Rays in a packet.
pub const PACKET: usize = (TILE.0 * TILE.1) as usize;
/// Groups of four rays (one SIMD register each).
const GROUPS: usize = PACKET / 4;
/// Bit `i`: ray `i` of a packet.
type Mask = u64;

/// A box to visit: a node, or a leaf's primitives, with the rays that may enter it.
#[derive(Clone, Copy)]
struct Entry {
    child: u32,
    count: u32,
    /// Bit `i`: ray `i` entered the box's parent.
    mask: Mask,
    /// A lower bound of every ray's entry `t` (scaled) into the box (the largest interval
    /// bound on the way down).
    floor: f32,
    /// A leaf: the node that holds it, and its slot there (where its box is).
    parent: u32,
    slot: u32,
}

/// The walk's stack, kept between packets.
#[derive(Default)]
pub struct Stack {
    boxes: Vec<Entry>,
}

/// The packet's slab-test constants, lane by lane.
struct Lanes {
    inv: [[Vec4; 3]; GROUPS],
    c_near: [[Vec4; 3]; GROUPS],
    c_far: [[Vec4; 3]; GROUPS],
    t_min: [Vec4; GROUPS],
    /// Each ray's upper limit: its nearest hit so far (scaled), or its `t_max`.
    limit: [Vec4; GROUPS],
    near: [usize; 3],
    far: [usize; 3],
    /// Over the packet's rays, per axis: the smallest and largest `1/u`, the largest near and
    /// smallest far constant (the interval test below).
    inv_lo: [f32; 3],
    inv_hi: [f32; 3],
    c_near_hi: [f32; 3],
    c_far_lo: [f32; 3],
    t_min_lo: f32,
    /// The largest of the rays' limits, as of the last [`Lanes::refresh`] (until then an upper
    /// bound of them, which keeps the interval test conservative).
    limit_hi: f32,
    /// A limit came down since `limit_hi` was worked out.
    stale: bool,
    /// Each ray's `t` of the scaled direction per `t`.
    per_t: [f64; PACKET],
}

impl Lanes {
    /// The constants of the rays (at most [`PACKET`]; the lanes beyond are padding no box
    /// admits): the single ray's, computed four rays at a time. `None` when the rays cannot go
    /// as one packet.
    fn new(rays: &[Ray64], reach: f32, t_min: f64, t_max: f64) -> Option<Lanes> {
        let n = rays.len();
        let mut per_t = [0.0f64; PACKET];
        // Primary rays share their origin: its numbers are worked out once, and splatted.
        let shared = rays.iter().all(|r| r.origin == rays[0].origin);
        let common = Scaled::origin(rays[0].origin, reach);
        let mut inv = [[Vec4::ZERO; 3]; GROUPS];
        let mut c_near = [[Vec4::ZERO; 3]; GROUPS];
        let mut c_far = [[Vec4::ZERO; 3]; GROUPS];
        let mut t_min4 = [Vec4::ZERO; GROUPS];
        let mut limit = [Vec4::NEG_INFINITY; GROUPS];
        let mut finite = common.0.iter().all(|x| x.is_finite()) && common.1.is_finite();
        let mut signs = [0u32; 3];
        // Group by group, each quantity of four rays made in registers (four scalars stored
        // and read back as one vector would wait for the stores); the padding repeats the last
        // ray, so it widens no range.
        for g in 0..GROUPS {
            let ray = |l: usize| &rays[(4 * g + l).min(n - 1)];
            let scaled: [([f32; 3], f64); 4] =
                std::array::from_fn(|l| Scaled::direction(ray(l).direction));
            let (o, d) = if shared {
                (common.0.map(Vec4::splat), Vec4::splat(common.1))
            } else {
                let own: [([f32; 3], f32); 4] =
                    std::array::from_fn(|l| Scaled::origin(ray(l).origin, reach));
                let o = [0, 1, 2].map(|k| Vec4::from_array(own.map(|(o, _)| o[k])));
                let d = Vec4::from_array(own.map(|(_, d)| d));
                finite &= (o[0].is_finite_mask() & o[1].is_finite_mask() & o[2].is_finite_mask())
                    .all()
                    && d.is_finite_mask().all();
                (o, d)
            };
            for (l, (_, t)) in scaled.iter().enumerate() {
                per_t[4 * g + l] = *t;
            }
            for k in 0..3 {
                let i = Vec4::ONE / Vec4::from_array(scaled.map(|(u, _)| u[k]));
                let pad = d * i.abs();
                let oi = o[k] * i;
                (c_near[g][k], c_far[g][k]) = (oi + pad, oi - pad);
                inv[g][k] = i;
                finite &= (c_near[g][k].is_finite_mask() & c_far[g][k].is_finite_mask()).all();
                signs[k] |= 1 << i.cmpge(Vec4::ZERO).bitmask();
            }
            // The scaled interval of each ray; the common (0, ∞) needs no per-ray work.
            let lane_t = |t: f64, round: fn(f64) -> f32| {
                Vec4::from_array(std::array::from_fn(|l| round(t * per_t[4 * g + l])))
            };
            if t_min != 0.0 {
                t_min4[g] = lane_t(t_min, down);
            }
            let hi = if t_max == f64::INFINITY {
                Vec4::INFINITY
            } else {
                lane_t(t_max, up)
            };
            let valid = Vec4::from_array(std::array::from_fn(|l| (4 * g + l) as f32))
                .cmplt(Vec4::splat(n as f32));
            limit[g] = Vec4::select(valid, hi, Vec4::NEG_INFINITY);
        }
        // Every ray's direction has the same signs (each group all 0b0000 or all 0b1111).
        if !finite || signs.iter().any(|&m| m != 1 << 0b0000 && m != 1 << 0b1111) {
            return None;
        }
        let positive = signs.map(|m| m == 1 << 0b1111);
        let near = [0, 1, 2].map(|k| if positive[k] { k } else { k + 3 });
        let far = [0, 1, 2].map(|k| if positive[k] { k + 3 } else { k });
        // Ranges by vector min and max (a scalar f32 min is a library call in wasm).
        fn lo(v: impl Fn(usize) -> Vec4) -> f32 {
            (1..GROUPS).fold(v(0), |m, g| m.min(v(g))).min_element()
        }
        fn hi(v: impl Fn(usize) -> Vec4) -> f32 {
            (1..GROUPS).fold(v(0), |m, g| m.max(v(g))).max_element()
        }
        Some(Lanes {
            inv_lo: [0, 1, 2].map(|k| lo(|g| inv[g][k])),
            inv_hi: [0, 1, 2].map(|k| hi(|g| inv[g][k])),
            c_near_hi: [0, 1, 2].map(|k| hi(|g| c_near[g][k])),
            c_far_lo: [0, 1, 2].map(|k| lo(|g| c_far[g][k])),
            t_min_lo: lo(|g| t_min4[g]),
            limit_hi: hi(|g| limit[g]),
            stale: false,
            inv,
            c_near,
            c_far,
            t_min: t_min4,
            limit,
            near,
            far,
            per_t,
        })
    }

    /// The interval test of a node's four child boxes against the whole packet: the mask of
    /// the children some ray may enter, and a lower bound of every ray's entry `t` into each.
    ///
    /// Each ray's slab test computes `fl(fl(b·inv) − c)` per plane. Rounding is monotonic, so
    /// over the packet that is at least `fl(min(fl(b·inv_lo), fl(b·inv_hi)) − c_hi)` (whatever the
    /// sign of `b`) and at most the same with max and `c_lo`: if the largest such bound of the
    /// near planes exceeds the smallest of the far planes, no ray's own test lets it in. One
    /// vector operation covers the four children, as in the single ray's walk.
    #[inline(always)]
    fn interval(&self, n: &Node) -> (Vec4, u32) {
        let row = |r: usize| Vec4::from_array(n.planes[r]);
        let mut t_near = Vec4::splat(self.t_min_lo);
        let mut t_far = Vec4::splat(self.limit_hi);
        for k in 0..3 {
            let (lo, hi) = (Vec4::splat(self.inv_lo[k]), Vec4::splat(self.inv_hi[k]));
            let (b0, b1) = (row(self.near[k]), row(self.far[k]));
            t_near = t_near.max((b0 * lo).min(b0 * hi) - Vec4::splat(self.c_near_hi[k]));
            t_far = t_far.min((b1 * lo).max(b1 * hi) - Vec4::splat(self.c_far_lo[k]));
        }
        (t_near, t_near.cmple(t_far).bitmask())
    }

    /// The rays of `active` whose own slab test, up to their nearest hit so far, lets them
    /// into child `c` of `n` (the single ray's test of [`super::traverse`], four rays at a
    /// time).
    #[inline(always)]
    fn rays_entering(&self, n: &Node, c: usize, active: Mask) -> Mask {
        let plane = |r: usize| Vec4::splat(n.planes[r][c]);
        let (near, far) = (self.near, self.far);
        let b0 = [plane(near[0]), plane(near[1]), plane(near[2])];
        let b1 = [plane(far[0]), plane(far[1]), plane(far[2])];
        let mut hit = 0;
        for g in 0..GROUPS {
            if (active >> (4 * g)) & 0xf == 0 {
                continue;
            }
            let (inv, cn, cf) = (&self.inv[g], &self.c_near[g], &self.c_far[g]);
            let t0x = b0[0] * inv[0] - cn[0];
            let t0y = b0[1] * inv[1] - cn[1];
            let t0z = b0[2] * inv[2] - cn[2];
            let t1x = b1[0] * inv[0] - cf[0];
            let t1y = b1[1] * inv[1] - cf[1];
            let t1z = b1[2] * inv[2] - cf[2];
            let t_near = t0x.max(t0y).max(t0z.max(self.t_min[g]));
            let t_far = t1x.min(t1y).min(t1z.min(self.limit[g]));
            hit |= (t_near.cmple(t_far).bitmask() as Mask) << (4 * g);
        }
        hit & active
    }

    /// Sets ray `i`'s limit to `t` (scaled) when that is lower.
    fn lower_limit(&mut self, i: usize, t: f32) {
        let lane = &mut self.limit[i / 4][i % 4];
        if t < *lane {
            *lane = t;
            self.stale = true;
        }
    }

    /// Works out the largest limit again after limits came down. Done before the next inner
    /// node's interval test rather than at each lowered limit: a leaf often lowers the limits of
    /// many of its rays, and reading the lanes back as vectors right after writing one of them
    /// cost about a tenth of a frame (natively, measured by perf).
    fn refresh(&mut self) {
        if self.stale {
            let all = (1..GROUPS).fold(self.limit[0], |m, g| m.max(self.limit[g]));
            self.limit_hi = all.max_element();
            self.stale = false;
        }
    }

    /// The rays of `mask` still in range at a node entered no earlier than `floor`.
    #[inline(always)]
    fn beyond(&self, floor: f32, mask: Mask) -> Mask {
        let floor = Vec4::splat(floor);
        let mut m = 0;
        for (g, limit) in self.limit.iter().enumerate() {
            m |= (floor.cmple(*limit).bitmask() as Mask) << (4 * g);
        }
        m & mask
    }
}

impl<P: Primitives> Bvh<P> {
    /// The nearest hits of up to [`PACKET`] rays in `(t_min, t_max)`, appended to `out` in
    /// order: as one packet when the rays allow it, else ray by ray.
    pub fn closest_hits_packet(
        &self,
        rays: &[Ray64],
        t_min: f64,
        t_max: f64,
        counts: &mut Counts,
        stack: &mut Stack,
        out: &mut Vec<Option<Hit>>,
    ) {
        let found = |q: Option<&Query<P>>, b| q.and_then(|q| q.hit(b));
        self.packet_into(rays, t_min, t_max, counts, stack, out, found, |h| h);
    }

    /// [`Bvh::closest_hits_packet`] with each hit cut down to a [`BriefHit`].
    pub fn closest_briefs_packet(
        &self,
        rays: &[Ray64],
        t_min: f64,
        t_max: f64,
        counts: &mut Counts,
        stack: &mut Stack,
        out: &mut Vec<Option<BriefHit>>,
    ) {
        let found = |q: Option<&Query<P>>, b| q.and_then(|q| q.brief(b));
        let alone = |h: Option<Hit>| h.map(|h| BriefHit::from(&h));
        self.packet_into(rays, t_min, t_max, counts, stack, out, found, alone);
    }

    /// The walk of a packet, each ray's result made by `found` from its query (if it reached
    /// a leaf) and its winner; rays that cannot go as one packet are cast alone, their hits
    /// made into results by `alone`.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn packet_into<T>(
        &self,
        rays: &[Ray64],
        t_min: f64,
        t_max: f64,
        counts: &mut Counts,
        stack: &mut Stack,
        out: &mut Vec<T>,
        found: impl Fn(Option<&Query<P>>, Option<Best>) -> T,
        alone: impl Fn(Option<Hit>) -> T,
    ) {
        let n = rays.len().min(PACKET);
        if n == 0 {
            return;
        }
        let ray = |i: usize| &rays[i.min(n - 1)];
        let Some(mut lanes) = Lanes::new(&rays[..n], self.reach, t_min, t_max) else {
            out.extend(
                rays[..n]
                    .iter()
                    .map(|r| alone(self.closest_hit(r, t_min, t_max, counts))),
            );
            return;
        };
        // A ray's primitive-test constants are prepared when it first reaches a leaf: a ray
        // of the packet that enters none needs none.
        let mut queries: [Option<Query<P>>; PACKET] = std::array::from_fn(|_| None);
        let mut best: [Option<Best>; PACKET] = [None; PACKET];
        let Stack { boxes: stack } = stack;
        stack.clear();
        stack.push(Entry {
            child: 0,
            count: 0,
            mask: Mask::MAX >> (PACKET - n),
            floor: f32::NEG_INFINITY,
            parent: 0,
            slot: 0,
        });
        let mut tests = 0u64;
        while let Some(e) = stack.pop() {
            let active = lanes.beyond(e.floor, e.mask);
            if active == 0 {
                continue;
            }
            if e.count > 0 {
                // A leaf: each ray's own test, now that its limit is its nearest hit so far
                // (the same rays as testing first and checking the limit again later, as the
                // limit only comes down), so that a ray tests only the primitives of the
                // leaves it enters.
                tests += active.count_ones() as u64;
                let parent = &self.nodes[e.parent as usize];
                let mut m = lanes.rays_entering(parent, e.slot as usize, active);
                let leaf = e.child as usize..(e.child + e.count) as usize;
                // The rays two at a time (`i < j`), which the primitives may test side by
                // side; each ray still meets the leaf's primitives in their order. (Written
                // with a slice of the one or two rays instead of `[Some(i), j]`, a frame took
                // 3 % longer in wasm.)
                while m != 0 {
                    let i = m.trailing_zeros() as usize;
                    m &= m - 1;
                    let j = (m != 0).then(|| m.trailing_zeros() as usize);
                    m &= m.wrapping_sub(1);
                    let rays = [Some(i), j];
                    let before = rays.map(|r| r.and_then(|r| best[r]).map(|b| b.t));
                    for r in rays.into_iter().flatten() {
                        queries[r]
                            .get_or_insert_with(|| Query::new(&self.prims, ray(r), t_min, t_max));
                    }
                    if let Some(j) = j {
                        let (head, tail) = best.split_at_mut(j);
                        let (bi, bj) = (&mut head[i], &mut tail[0]);
                        let q = [&queries[i], &queries[j]].map(|q| q.as_ref().unwrap());
                        for k in leaf.clone() {
                            Query::consider_pair(q, k, [&mut *bi, &mut *bj], counts);
                        }
                    } else {
                        let q = queries[i].as_ref().unwrap();
                        for k in leaf.clone() {
                            q.consider(k, &mut best[i], counts);
                        }
                    }
                    for (r, before) in rays.into_iter().zip(before) {
                        if let Some(b) = r.and_then(|r| best[r]) {
                            if Some(b.t) != before {
                                lanes.lower_limit(r.unwrap(), up(b.t * lanes.per_t[r.unwrap()]));
                            }
                        }
                    }
                }
                continue;
            }
            let node = &self.nodes[e.child as usize];
            tests += node.boxes();
            lanes.refresh();
            let (bound, mut may) = lanes.interval(node);
            let bound = bound.to_array();
            // The children some ray enters, pushed farthest first (by the bound of their
            // entry), so that the nearest is taken next.
            let mut kids = [(0.0f32, e); 4];
            let mut found = 0;
            while may != 0 {
                let c = may.trailing_zeros() as usize;
                may &= may - 1;
                let entry = Entry {
                    child: node.child[c],
                    count: node.count[c],
                    mask: active,
                    // Each ray enters the child no earlier than this node, nor than the bound.
                    floor: if bound[c] > e.floor {
                        bound[c]
                    } else {
                        e.floor
                    },
                    parent: e.child,
                    slot: c as u32,
                };
                let key = bound[c];
                let mut j = found;
                while j > 0 && kids[j - 1].0 < key {
                    kids[j] = kids[j - 1];
                    j -= 1;
                }
                kids[j] = (key, entry);
                found += 1;
            }
            for &(_, entry) in &kids[..found] {
                stack.push(entry);
            }
        }
        counts.node_box += tests;
        // A ray with a hit reached a leaf, so its query is there.
        out.extend((0..n).map(|i| found(queries[i].as_ref(), best[i])));
    }
}
