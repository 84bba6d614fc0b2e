//! Building the BVH: a binary tree by the surface area heuristic over binned centroids, then
//! collapsed into nodes of four children.
//!
//! **SAH.** A split of a node's primitives into L and R costs, for a ray known to hit the node,
//! `C_trav + (A_L·N_L + A_R·N_R)/A · C_test` (a ray hits a convex child with probability
//! `A_child/A` of surface areas); a leaf costs `N·C_test`. Centroids are put into [`BINS`] bins
//! along each axis and only the bin borders are tried, which makes a build O(n log n).

use crate::ray::aabb::Aabb;
use glam::DVec3;

/// Bins per axis of the binned SAH.
pub const BINS: usize = 16;
/// Most primitives in a leaf.
pub const MAX_LEAF: usize = 4;
/// Cost of visiting a node relative to one primitive test: a four-box SIMD slab test is a
/// fraction of an exact f64 triangle test.
pub const TRAVERSAL_COST: f64 = 1.0;
/// Below this depth the SAH decides; deeper (only reached by adversarial inputs, such as
/// primitives at geometrically shrinking sizes) ranges are halved, so the depth stays bounded
/// and the traversal stack cannot overflow.
pub const SAH_DEPTH: u32 = 48;

/// A node of the binary tree: a leaf holds `count > 0` primitives from `start` of the order.
#[derive(Debug, Clone, Copy)]
pub struct BinaryNode {
    pub bounds: Aabb,
    pub left: u32,
    pub right: u32,
    pub start: u32,
    pub count: u32,
}

impl BinaryNode {
    pub fn is_leaf(&self) -> bool {
        self.count > 0
    }
}

/// Half the surface area of a box (the SAH only compares ratios); 0 for an empty box.
pub fn half_area(b: &Aabb) -> f64 {
    if b.is_empty() {
        return 0.0;
    }
    let d = b.max - b.min;
    d.x * d.y + d.y * d.z + d.z * d.x
}

#[derive(Clone, Copy)]
struct Bin {
    bounds: Aabb,
    count: u32,
}

/// The binary tree over `boxes` (node 0 is the root) and the order of the primitives, each
/// leaf's contiguous. An empty input gives one empty leaf.
pub fn binary(boxes: &[Aabb]) -> (Vec<BinaryNode>, Vec<u32>) {
    let centroids: Vec<DVec3> = boxes.iter().map(|b| (b.min + b.max) * 0.5).collect();
    let mut order: Vec<u32> = (0..boxes.len() as u32).collect();
    let mut nodes = vec![BinaryNode {
        bounds: Aabb::EMPTY,
        left: 0,
        right: 0,
        start: 0,
        count: boxes.len() as u32,
    }];
    // (node, start, end, depth) still to split.
    let mut work = vec![(0usize, 0usize, boxes.len(), 0u32)];
    while let Some((node, start, end, depth)) = work.pop() {
        let range = &mut order[start..end];
        let bounds = range
            .iter()
            .fold(Aabb::EMPTY, |b, &i| b.union(&boxes[i as usize]));
        nodes[node].bounds = bounds;
        nodes[node].start = start as u32;
        nodes[node].count = range.len() as u32;
        let n = range.len();
        if n <= 1 {
            continue;
        }
        let mid = match split(range, boxes, &centroids, &bounds, depth) {
            Some(m) => start + m,
            None => continue, // a leaf
        };
        let left = nodes.len();
        for _ in 0..2 {
            nodes.push(BinaryNode {
                bounds: Aabb::EMPTY,
                left: 0,
                right: 0,
                start: 0,
                count: 0,
            });
        }
        nodes[node].left = left as u32;
        nodes[node].right = left as u32 + 1;
        nodes[node].count = 0;
        work.push((left, start, mid, depth + 1));
        work.push((left + 1, mid, end, depth + 1));
    }
    (nodes, order)
}

/// Partitions `range` (a node's primitives) at the cheapest SAH split and returns the size of
/// the left part, or `None` when a leaf is cheaper and small enough.
fn split(
    range: &mut [u32],
    boxes: &[Aabb],
    centroids: &[DVec3],
    bounds: &Aabb,
    depth: u32,
) -> Option<usize> {
    let n = range.len();
    let cb = Aabb::from_points(range.iter().map(|&i| centroids[i as usize]));
    let extent = cb.max - cb.min;
    if depth >= SAH_DEPTH || extent.max_element() <= 0.0 || !extent.is_finite() {
        // Coincident centroids (or a tree already deep): halve the range in index order.
        return (n > MAX_LEAF).then_some(n / 2);
    }
    let parent = half_area(bounds).max(f64::MIN_POSITIVE);
    let mut best: Option<(f64, usize, usize)> = None; // (cost, axis, bins left of the split)
    let bin_of = |axis: usize, i: u32| {
        let f = (centroids[i as usize][axis] - cb.min[axis]) / extent[axis];
        ((f * BINS as f64) as usize).min(BINS - 1)
    };
    for axis in 0..3 {
        if extent[axis] <= 0.0 {
            continue;
        }
        let mut bins = [Bin {
            bounds: Aabb::EMPTY,
            count: 0,
        }; BINS];
        for &i in range.iter() {
            let b = &mut bins[bin_of(axis, i)];
            b.bounds = b.bounds.union(&boxes[i as usize]);
            b.count += 1;
        }
        // Areas and counts of every left part, then sweep the right parts against them.
        let mut left_cost = [0.0; BINS];
        let mut acc = Bin {
            bounds: Aabb::EMPTY,
            count: 0,
        };
        for s in 0..BINS - 1 {
            acc.bounds = acc.bounds.union(&bins[s].bounds);
            acc.count += bins[s].count;
            left_cost[s] = half_area(&acc.bounds) * acc.count as f64;
        }
        let mut right = Bin {
            bounds: Aabb::EMPTY,
            count: 0,
        };
        for s in (0..BINS - 1).rev() {
            right.bounds = right.bounds.union(&bins[s + 1].bounds);
            right.count += bins[s + 1].count;
            if right.count == 0 || right.count as usize == n {
                continue;
            }
            let cost = TRAVERSAL_COST
                + (left_cost[s] + half_area(&right.bounds) * right.count as f64) / parent;
            if best.is_none_or(|b| cost < b.0) {
                best = Some((cost, axis, s + 1));
            }
        }
    }
    let Some((cost, axis, left_bins)) = best else {
        return (n > MAX_LEAF).then_some(n / 2);
    };
    if n <= MAX_LEAF && cost >= n as f64 {
        return None;
    }
    // Partition in place: primitives of the left bins first.
    let mut i = 0;
    let mut j = n;
    while i < j {
        if bin_of(axis, range[i]) < left_bins {
            i += 1;
        } else {
            j -= 1;
            range.swap(i, j);
        }
    }
    Some(i)
}
