//! When an acceleration structure pays off: below a crossover number of primitives, testing
//! every one is faster than building and walking a structure. The plan (ARCHITECTURE.md, "The
//! plan") builds one only above it and says so in the stats' `skipped`.

use super::Structure;
use crate::scene::Skipped;
use serde::Serialize;

/// Primitives from which a BVH casts a ray faster than brute force, build included, for a frame
/// of 256 × 256 rays: measured by `cargo bench -p illum --bench accel` (its "crossover" line:
/// random small triangles, brute force against BVH, time per frame). On the 2-core development
/// machine it measured between 6 and 12; the constant takes the upper end.
pub const CROSSOVER: usize = 12;

/// The structure the plan picks, and why.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct Choice {
    pub structure: Structure,
    pub primitives: u64,
    pub crossover: u64,
    /// Empty when a structure is built; otherwise the skipped acceleration pass with its reason.
    pub skipped: Vec<Skipped>,
}

/// The plan's choice for `primitives` primitives: a BVH at or above [`CROSSOVER`], brute
/// force below it.
pub fn choose(primitives: usize) -> Choice {
    let above = primitives >= CROSSOVER;
    Choice {
        structure: if above {
            Structure::Bvh
        } else {
            Structure::None
        },
        primitives: primitives as u64,
        crossover: CROSSOVER as u64,
        skipped: if above {
            Vec::new()
        } else {
            vec![Skipped::new(
                "acceleration structure",
                format!(
                    "{primitives} primitives are below the crossover of {CROSSOVER} \
                     (cargo bench --bench accel): testing every one is faster"
                ),
            )]
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_structure_only_above_the_crossover() {
        assert_eq!(choose(CROSSOVER - 1).structure, Structure::None);
        assert!(choose(1).skipped[0].reason.contains("below the crossover"));
        let c = choose(CROSSOVER);
        assert_eq!((c.structure, c.skipped.len()), (Structure::Bvh, 0));
        assert_eq!(choose(0).structure, Structure::None);
    }
}
