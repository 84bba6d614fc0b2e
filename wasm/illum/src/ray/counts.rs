//! Intersection work counted by kind, and the work left out with its reason, so the plan and
//! the widgets can show "tests performed" beside "tests saved".

use serde::Serialize;
use std::ops::AddAssign;

macro_rules! counts {
    ($( $(#[$doc:meta])* $field:ident ),* $(,)?) => {
        /// Intersection tests performed, by kind, and tests saved, by reason. Every operation of
        /// the `ray` module that takes `&mut Counts` adds to it; sum counters of several rays
        /// with `+=`.
        #[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, ts_rs::TS)]
        pub struct Counts {
            $( $(#[$doc])* pub $field: u64, )*
        }

        impl AddAssign for Counts {
            fn add_assign(&mut self, o: Counts) {
                $( self.$field += o.$field; )*
            }
        }
    };
}

counts! {
    /// Ray-sphere tests (objects, not bounding spheres).
    sphere,
    /// Ray-plane solutions `s = −(D + N·P_0)/(N·u)` (planes, and polygons past the front-face
    /// selection).
    plane,
    /// Inside-outside tests of a plane hit against a polygon's edges.
    inside_outside,
    /// Ray-triangle tests (watertight or Möller–Trumbore).
    triangle,
    /// Slab tests against axis-aligned boxes (objects and bounding boxes).
    aabb,
    /// Bounding-sphere tests.
    bounding_sphere,
    /// Ray-quadric solutions.
    quadric,
    /// CSG operator nodes whose interval lists were combined.
    csg_node,
    /// Bézier patches searched.
    patch,
    /// Bounding-box tests of (sub-)patches during the patch search.
    patch_box,
    /// Newton iterations on patches.
    newton_iteration,
    /// Newton starts that did not converge inside their sub-patch and were subdivided instead.
    newton_fallback,
    /// Faces or triangles not tested because the ray missed the bounding sphere.
    saved_by_bounding_sphere,
    /// Faces not tested because they face away from the ray (`u·N ≥ 0`).
    saved_by_front_face,
    /// Sub-trees, patches or triangles not tested because the ray missed their bounding box.
    saved_by_bounding_box,
    /// CSG right operands not evaluated because the left one already decided the result (an
    /// empty left side of an intersection or a difference).
    saved_by_csg_short_circuit,
    /// Slab tests of the bounding boxes of acceleration-structure nodes (BVH children, octree
    /// nodes), see [`super::accel`]; a BVH packet's interval test of a box counts once for the
    /// packet.
    node_box,
    /// Cells of a regular grid or leaves of an octree that a traversal stepped through.
    cell,
}

/// A kind of work that was left out, how often, and why.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct SkippedWork {
    pub work: &'static str,
    pub count: u64,
    pub reason: &'static str,
}

impl Counts {
    /// The ray–primitive intersection tests performed: tests of objects and of their parts
    /// (spheres, planes and polygons, triangles, boxes, quadrics, patches), not of bounding
    /// volumes or of acceleration-structure nodes and cells.
    pub fn primitive_tests(&self) -> u64 {
        self.sphere + self.plane + self.triangle + self.aabb + self.quadric + self.patch
    }

    /// The saved work with its reasons, leaving out reasons that saved nothing.
    pub fn skipped(&self) -> Vec<SkippedWork> {
        [
            (
                "face and triangle tests",
                self.saved_by_bounding_sphere,
                "the ray misses the object's bounding sphere",
            ),
            (
                "face tests",
                self.saved_by_front_face,
                "the face turns away from the ray (u·N ≥ 0), so it cannot be the first hit",
            ),
            (
                "sub-tree, patch and triangle tests",
                self.saved_by_bounding_box,
                "the ray misses their bounding box",
            ),
            (
                "CSG operand evaluations",
                self.saved_by_csg_short_circuit,
                "the left operand is empty, so an intersection or difference is empty too",
            ),
        ]
        .into_iter()
        .filter(|(_, count, _)| *count > 0)
        .map(|(work, count, reason)| SkippedWork {
            work,
            count,
            reason,
        })
        .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sums_and_lists_only_what_was_saved() {
        let mut a = Counts {
            triangle: 3,
            saved_by_front_face: 2,
            ..Counts::default()
        };
        a += Counts {
            triangle: 4,
            ..Counts::default()
        };
        assert_eq!(a.triangle, 7);
        let s = a.skipped();
        assert_eq!(s.len(), 1);
        assert_eq!(s[0].count, 2);
        assert!(s[0].reason.contains("u·N"));
    }
}
