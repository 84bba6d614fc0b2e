//! The octree of slide 65: a cube around the scene, divided into eight sub-cubes, each divided
//! again only while it holds more than [`LEAF`] primitives — fine cells where objects cluster,
//! large ones over empty space.
//!
//! Traversal (parametric, after Revelles, Ureña and Lastra 2000): a node's interval `[t0, t1]`
//! is cut by its three mid-planes at `t_m,k = (m_k − o_k)/u_k`; the ray starts in the child on
//! the side of each mid-plane where `P(t0)` lies (the side it moves into when on the plane) and
//! crosses into the next child at each `t_m,k` inside the interval, in increasing order: the
//! children are visited front to back, and a hit before the next child's entry ends the walk.
//! Primitives are listed in every child their (slightly widened) box touches, as in the grid.

use super::grid::Mailbox;
use super::{Aggregate, Best, Primitives, Query};
use crate::ray::aabb::Aabb;
use crate::ray::counts::Counts;
use crate::ray::hit::Hit;
use crate::ray::ray::Ray64;
use glam::DVec3;
use serde::Serialize;

/// A node with more primitives than this is divided (up to [`MAX_DEPTH`]).
pub const LEAF: usize = 8;
pub const MAX_DEPTH: u32 = 12;

/// A node: the cube `[min, min + size]³`; an inner node's children are `first .. first + 8`
/// (child `i` takes the upper half along x when bit 0 of `i` is set, y bit 1, z bit 2).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ts_rs::TS)]
pub struct OctNode {
    pub min: [f64; 3],
    pub size: f64,
    pub depth: u32,
    /// First child, or 0 for a leaf.
    pub first: u32,
    /// A leaf's primitives: `items[start .. start + count]`.
    pub start: u32,
    pub count: u32,
}

impl OctNode {
    pub fn is_leaf(&self) -> bool {
        self.first == 0
    }

    pub fn aabb(&self) -> Aabb {
        let min = DVec3::from_array(self.min);
        Aabb {
            min,
            max: min + DVec3::splat(self.size),
        }
    }
}

/// The shape of a built octree.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, ts_rs::TS)]
pub struct OctreeStats {
    pub nodes: u64,
    pub leaves: u64,
    pub depth: u32,
    pub references: u64,
}

pub struct Octree<P> {
    pub prims: P,
    pub nodes: Vec<OctNode>,
    items: Vec<u32>,
    pub stats: OctreeStats,
    widen: f64,
}

impl<P: Primitives> Octree<P> {
    pub fn build(prims: P) -> Octree<P> {
        Octree::build_with(prims, LEAF, MAX_DEPTH)
    }

    /// An octree whose leaves hold at most `leaf` primitives unless `max_depth` is reached.
    pub fn build_with(prims: P, leaf: usize, max_depth: u32) -> Octree<P> {
        let boxes: Vec<Aabb> = (0..prims.len()).map(|k| prims.bounds(k)).collect();
        let b = boxes.iter().fold(Aabb::EMPTY, |a, x| a.union(x));
        let (min, size) = if b.is_empty() {
            (DVec3::ZERO, 1.0)
        } else {
            let reach = b.min.abs().max(b.max.abs()).max_element();
            let side = (b.max - b.min).max_element();
            let side = (side * (1.0 + 1e-6) + 1e-12 * reach).max(f64::MIN_POSITIVE * 4.0);
            ((b.min + b.max) * 0.5 - DVec3::splat(side * 0.5), side)
        };
        let widen = size * 1e-9 + 1e-12 * min.abs().max_element();
        let mut tree = Octree {
            prims,
            nodes: vec![OctNode {
                min: min.to_array(),
                size,
                depth: 0,
                first: 0,
                start: 0,
                count: 0,
            }],
            items: Vec::new(),
            stats: OctreeStats::default(),
            widen,
        };
        let all: Vec<u32> = (0..boxes.len() as u32).collect();
        tree.split(0, all, &boxes, leaf, max_depth);
        tree.stats.nodes = tree.nodes.len() as u64;
        tree.stats.references = tree.items.len() as u64;
        tree
    }

    fn split(&mut self, at: usize, list: Vec<u32>, boxes: &[Aabb], leaf: usize, max_depth: u32) {
        let node = self.nodes[at];
        self.stats.depth = self.stats.depth.max(node.depth);
        let cube = node.aabb();
        let half = node.size * 0.5;
        let mut children: Vec<Vec<u32>> = vec![Vec::new(); 8];
        if list.len() > leaf && node.depth < max_depth && half > 0.0 {
            for &p in &list {
                let x = &boxes[p as usize];
                for (i, child) in children.iter_mut().enumerate() {
                    let c = child_box(&cube, half, i);
                    let w = self.widen;
                    if (0..3).all(|k| x.min[k] - w <= c.max[k] && x.max[k] + w >= c.min[k]) {
                        child.push(p);
                    }
                }
            }
        }
        // A leaf: small enough, deep enough, or dividing would not separate anything.
        if children.iter().all(|c| c.len() == list.len()) || children.iter().all(Vec::is_empty) {
            self.nodes[at].start = self.items.len() as u32;
            self.nodes[at].count = list.len() as u32;
            self.items.extend_from_slice(&list);
            self.stats.leaves += 1;
            return;
        }
        let first = self.nodes.len();
        self.nodes[at].first = first as u32;
        for i in 0..8 {
            let c = child_box(&cube, half, i);
            self.nodes.push(OctNode {
                min: c.min.to_array(),
                size: half,
                depth: node.depth + 1,
                first: 0,
                start: 0,
                count: 0,
            });
        }
        for (i, list) in children.into_iter().enumerate() {
            self.split(first + i, list, boxes, leaf, max_depth);
        }
    }

    pub fn memory_bytes(&self) -> usize {
        self.nodes.len() * std::mem::size_of::<OctNode>() + 4 * self.items.len()
    }

    pub fn leaf_items(&self, node: &OctNode) -> &[u32] {
        &self.items[node.start as usize..(node.start + node.count) as usize]
    }

    /// Visits the leaves the ray crosses in `(t_min, t_max)` front to back, calling `leaf(node,
    /// t_in, t_out)`; it returns true to stop. Inner nodes visited are counted as node tests.
    pub fn walk(
        &self,
        ray: &Ray64,
        t_min: f64,
        t_max: f64,
        counts: &mut Counts,
        leaf: &mut dyn FnMut(usize, f64, f64, &mut Counts) -> bool,
    ) {
        counts.node_box += 1;
        let Some(s) = self.nodes[0].aabb().slab(ray) else {
            return;
        };
        let (t0, t1) = (s.t_near.max(t_min), s.t_far.min(t_max));
        if t0 < t1 {
            self.visit(0, ray, t0, t1, counts, leaf);
        }
    }

    /// Returns true when the walk is done.
    fn visit(
        &self,
        at: usize,
        ray: &Ray64,
        t0: f64,
        t1: f64,
        counts: &mut Counts,
        leaf: &mut dyn FnMut(usize, f64, f64, &mut Counts) -> bool,
    ) -> bool {
        let node = &self.nodes[at];
        if node.is_leaf() {
            counts.cell += 1;
            return leaf(at, t0, t1, counts);
        }
        counts.node_box += 1;
        let (o, d) = (ray.origin, ray.direction);
        let mid = DVec3::from_array(node.min) + DVec3::splat(node.size * 0.5);
        let p = o + d * t0;
        let mut child = 0usize;
        let mut crossings: [(f64, usize); 3] = [(f64::INFINITY, 0); 3];
        for k in 0..3 {
            let above = p[k] > mid[k] || (p[k] == mid[k] && d[k] >= 0.0);
            if above {
                child |= 1 << k;
            }
            let tm = if d[k] != 0.0 {
                (mid[k] - o[k]) / d[k]
            } else {
                f64::INFINITY
            };
            // A crossing inside the interval, towards the other side.
            let towards = if above { d[k] < 0.0 } else { d[k] > 0.0 };
            if towards && tm > t0 && tm < t1 {
                crossings[k] = (tm, k);
            }
        }
        crossings.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut t = t0;
        for (tm, k) in crossings.into_iter().chain([(t1, 3)]) {
            if tm.is_infinite() && k < 3 {
                continue;
            }
            // Two crossings at the same t: the ray passes an edge and skips the child it only
            // touches there (as the grid's traversal does).
            let end = tm.min(t1);
            if end > t && self.visit(node.first as usize + child, ray, t, end, counts, leaf) {
                return true;
            }
            if k == 3 {
                break;
            }
            child ^= 1 << k;
            t = end;
        }
        false
    }
}

/// Child `i` of `cube` (of half side `half`).
fn child_box(cube: &Aabb, half: f64, i: usize) -> Aabb {
    let mut min = cube.min;
    for k in 0..3 {
        if i & (1 << k) != 0 {
            min[k] += half;
        }
    }
    Aabb {
        min,
        max: min + DVec3::splat(half),
    }
}

impl<P: Primitives> Aggregate for Octree<P> {
    fn closest_hit(&self, ray: &Ray64, t_min: f64, t_max: f64, counts: &mut Counts) -> Option<Hit> {
        let q = Query::new(&self.prims, ray, t_min, t_max);
        let mut best: Option<Best> = None;
        let mut mailbox = Mailbox::default();
        self.walk(ray, t_min, t_max, counts, &mut |at, _, t_out, counts| {
            for &k in self.leaf_items(&self.nodes[at]) {
                if mailbox.seen(k) {
                    continue;
                }
                q.consider(k as usize, &mut best, counts);
            }
            best.is_some_and(|b| b.t <= t_out - 1e-9 * t_out.abs())
        });
        q.hit(best)
    }

    fn any_hit(&self, ray: &Ray64, t_min: f64, t_max: f64, counts: &mut Counts) -> bool {
        let q = Query::new(&self.prims, ray, t_min, t_max);
        let mut hit = false;
        self.walk(ray, t_min, t_max, counts, &mut |at, _, _, counts| {
            hit = self
                .leaf_items(&self.nodes[at])
                .iter()
                .any(|&k| q.blocks(k as usize, counts));
            hit
        });
        hit
    }
}
