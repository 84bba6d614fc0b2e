//! The bounding-volume hierarchy of slide 63: boxes around groups of primitives, nested, so
//! that one missed box rejects everything inside it.
//!
//! - [`build`]: a binary tree by the binned surface area heuristic, collapsed so that every
//!   node has up to four children;
//! - the nodes are flattened into one array, each node holding its four children's boxes in
//!   f32 as six rows of four (`min x` of the four children, then `min y`, …): one 128-bit SIMD
//!   register per row, so the slab test of all four children is a handful of vector operations
//!   (SSE2 natively, `simd128` in the browser — through glam's `Vec4`);
//! - [`traverse`]: front to back (the nearest child box first), skipping every box that starts
//!   beyond the nearest hit so far; a shadow feeler stops at the first hit;
//! - [`packet`]: 64 neighbouring rays walking the tree together.

pub mod build;
pub mod packet;
pub mod traverse;

use super::Primitives;
use crate::ray::aabb::Aabb;
use build::BinaryNode;
use serde::Serialize;

/// A child slot that holds nothing (its box is empty, so no ray enters it).
pub const EMPTY: u32 = u32::MAX;

/// A node of four children, in the layout the SIMD slab test reads.
#[derive(Debug, Clone, Copy, PartialEq)]
#[repr(C, align(64))]
pub struct Node {
    /// Rows `min x, min y, min z, max x, max y, max z`, each over the four children; rounded
    /// outwards from the f64 boxes, so every f32 box contains its f64 box.
    pub planes: [[f32; 4]; 6],
    /// Per child: the index of an inner node, or a leaf's first primitive; [`EMPTY`] for none.
    pub child: [u32; 4],
    /// Per child: the primitives of a leaf; 0 for an inner node or an empty slot.
    pub count: [u32; 4],
}

impl Node {
    const NONE: Node = Node {
        planes: [
            [f32::INFINITY; 4],
            [f32::INFINITY; 4],
            [f32::INFINITY; 4],
            [f32::NEG_INFINITY; 4],
            [f32::NEG_INFINITY; 4],
            [f32::NEG_INFINITY; 4],
        ],
        child: [EMPTY; 4],
        count: [0; 4],
    };

    /// The child boxes it holds (a ray's walk tests each of them).
    pub fn boxes(&self) -> u64 {
        self.child.iter().filter(|&&c| c != EMPTY).count() as u64
    }

    fn set_box(&mut self, slot: usize, b: &Aabb) {
        for axis in 0..3 {
            self.planes[axis][slot] = f32_down(b.min[axis]);
            self.planes[3 + axis][slot] = f32_up(b.max[axis]);
        }
    }
}

/// The largest f32 not above `x` (for a box's lower bounds).
pub fn f32_down(x: f64) -> f32 {
    let f = x as f32;
    if f as f64 > x {
        f.next_down()
    } else {
        f
    }
}

/// The smallest f32 not below `x` (upper bounds).
pub fn f32_up(x: f64) -> f32 {
    let f = x as f32;
    if (f as f64) < x {
        f.next_up()
    } else {
        f
    }
}

/// The shape of a built hierarchy, for stats and tests.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, ts_rs::TS)]
pub struct BvhStats {
    pub primitives: u64,
    pub nodes: u64,
    pub leaves: u64,
    /// Levels of four-wide nodes from the root to the deepest leaf.
    pub depth: u32,
    pub max_leaf: u32,
}

/// A BVH over primitives `P` (stored in leaf order).
pub struct Bvh<P> {
    pub prims: P,
    pub nodes: Vec<Node>,
    /// The root's box in f64.
    pub bounds: Aabb,
    /// The largest coordinate magnitude of any f32 box: with the ray origin it bounds the
    /// rounding the f32 slab test can make (see [`traverse`]).
    pub reach: f32,
    pub stats: BvhStats,
}

impl<P: Primitives> Bvh<P> {
    /// Builds the hierarchy; the primitives are reordered so that each leaf's are adjacent.
    pub fn build(mut prims: P) -> Bvh<P> {
        let boxes: Vec<Aabb> = (0..prims.len()).map(|k| prims.bounds(k)).collect();
        let (binary, order) = build::binary(&boxes);
        prims.reorder(&order);
        let mut nodes = vec![Node::NONE];
        let mut stats = BvhStats {
            primitives: prims.len() as u64,
            ..BvhStats::default()
        };
        let root = &binary[0];
        if root.is_leaf() || root.bounds.is_empty() {
            if root.count > 0 {
                nodes[0].set_box(0, &root.bounds);
                nodes[0].child[0] = root.start;
                nodes[0].count[0] = root.count;
                stats.leaves = 1;
                stats.max_leaf = root.count;
            }
            stats.depth = 1;
        } else {
            collapse(&binary, 0, 0, 1, &mut nodes, &mut stats);
        }
        stats.nodes = nodes.len() as u64;
        let reach = nodes
            .iter()
            .flat_map(|n| n.planes.iter().flatten())
            .filter(|x| x.is_finite())
            .fold(0.0f32, |m, x| m.max(x.abs()));
        Bvh {
            prims,
            nodes,
            bounds: root.bounds,
            reach,
            stats,
        }
    }

    /// Bytes of the nodes.
    pub fn memory_bytes(&self) -> usize {
        self.nodes.len() * std::mem::size_of::<Node>()
    }
}

/// Fills node `at` with the children of binary node `b`: its two children, opened (the largest
/// inner one first) until there are four.
fn collapse(
    binary: &[BinaryNode],
    b: usize,
    at: usize,
    depth: u32,
    nodes: &mut Vec<Node>,
    stats: &mut BvhStats,
) {
    stats.depth = stats.depth.max(depth);
    let mut kids = vec![binary[b].left as usize, binary[b].right as usize];
    while kids.len() < 4 {
        let open = kids
            .iter()
            .enumerate()
            .filter(|(_, &k)| !binary[k].is_leaf())
            .max_by(|x, y| {
                build::half_area(&binary[*x.1].bounds)
                    .total_cmp(&build::half_area(&binary[*y.1].bounds))
            })
            .map(|(i, _)| i);
        let Some(i) = open else { break };
        let k = kids.swap_remove(i);
        kids.push(binary[k].left as usize);
        kids.push(binary[k].right as usize);
    }
    for (slot, &k) in kids.iter().enumerate() {
        let n = &binary[k];
        nodes[at].set_box(slot, &n.bounds);
        if n.is_leaf() {
            nodes[at].child[slot] = n.start;
            nodes[at].count[slot] = n.count;
            stats.leaves += 1;
            stats.max_leaf = stats.max_leaf.max(n.count);
        } else {
            let index = nodes.len();
            nodes.push(Node::NONE);
            nodes[at].child[slot] = index as u32;
            collapse(binary, k, index, depth + 1, nodes, stats);
        }
    }
}
