//! The `octree-view` trace (slide 65): the octree of a scene of objects, every node with its
//! depth, and the leaves one ray visits front to back with the objects tested in each, up to
//! the leaf where the nearest hit is found.

use super::grid::Mailbox;
use super::objects::{Objects, Octahedron};
use super::octree::{OctNode, Octree, OctreeStats};
use super::{Best, Primitives, Query};
use crate::error::Error;
use crate::ray::counts::Counts;
use crate::ray::ray::Ray64;
use crate::spec::{direction, field, integer, object, point, Kind, Params};
use glam::DVec3;
use serde::{Deserialize, Serialize};

/// Most objects the view shows.
pub const MAX_OBJECTS: u32 = 2000;
/// Deepest octree the view builds.
pub const MAX_VIEW_DEPTH: u32 = 8;

/// The parameters of the `octree-view` trace.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct OctreeViewRequest {
    pub objects: u32,
    pub seed: u32,
    /// Objects gathered around a few centres (where an octree adapts) or spread evenly.
    pub clustered: bool,
    /// A node holding more objects than this is divided…
    pub leaf: u32,
    /// …down to this depth.
    pub depth: u32,
    /// The ray, in the scene's units (the objects fill `[−1, 1]³`).
    pub origin: [f64; 3],
    pub direction: [f64; 3],
}

impl Default for OctreeViewRequest {
    fn default() -> Self {
        OctreeViewRequest {
            objects: 120,
            seed: 1,
            clustered: true,
            leaf: 4,
            depth: 6,
            origin: [-2.4, -0.9, 1.1],
            direction: [1.0, 0.55, -0.5],
        }
    }
}

impl Params for OctreeViewRequest {
    fn spec() -> Kind {
        object(vec![
            field("objects", integer(1, MAX_OBJECTS as u64)),
            field("seed", integer(0, 1_000_000)),
            field("clustered", Kind::Boolean),
            field("leaf", integer(1, 64)),
            field("depth", integer(1, MAX_VIEW_DEPTH as u64)),
            field("origin", point(10.0)),
            field("direction", direction(10.0)),
        ])
    }
}

/// A leaf the ray passed through.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct LeafVisit {
    /// Index into the trace's `nodes`.
    pub node: u32,
    pub t_in: f64,
    pub t_out: f64,
    /// Objects tested here (not those tested in an earlier leaf already).
    pub tested: Vec<u32>,
    /// The nearest hit so far changed in this leaf.
    pub found: bool,
}

/// The hit the walk ended with.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ts_rs::TS)]
pub struct ViewHit {
    pub t: f64,
    pub object: u32,
    pub point: [f64; 3],
}

/// The `octree-view` trace.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct OctreeView {
    pub nodes: Vec<OctNode>,
    pub objects: Vec<Octahedron>,
    pub visits: Vec<LeafVisit>,
    pub hit: Option<ViewHit>,
    pub stats: OctreeStats,
    /// Object tests of the walk, and brute force's (every object).
    pub tests: u64,
    pub brute_tests: u64,
    pub origin: [f64; 3],
    pub direction: [f64; 3],
}

/// Builds the octree of the request's scene and walks its ray.
pub fn trace(r: &OctreeViewRequest) -> Result<OctreeView, Error> {
    crate::spec::validate(r)?;
    let objects = Objects::random(r.objects as usize, r.seed as u64, r.clustered);
    let octree = Octree::build_with(objects.clone(), r.leaf as usize, r.depth);
    let ray = Ray64::new(DVec3::from_array(r.origin), DVec3::from_array(r.direction))?;
    let q = Query::new(&octree.prims, &ray, 0.0, f64::INFINITY);
    let mut best: Option<Best> = None;
    let mut mailbox = Mailbox::default();
    let mut visits = Vec::new();
    let mut counts = Counts::default();
    octree.walk(
        &ray,
        0.0,
        f64::INFINITY,
        &mut counts,
        &mut |at, t_in, t_out, counts| {
            let before = best.map(|b| b.key);
            let mut tested = Vec::new();
            for &k in octree.leaf_items(&octree.nodes[at]) {
                if mailbox.seen(k) {
                    continue;
                }
                tested.push((octree.prims.key(k as usize) >> 32) as u32);
                q.consider(k as usize, &mut best, counts);
            }
            visits.push(LeafVisit {
                node: at as u32,
                t_in,
                t_out,
                tested,
                found: best.map(|b| b.key) != before,
            });
            best.is_some_and(|b| b.t <= t_out - 1e-9 * t_out.abs())
        },
    );
    let hit = q.hit(best).map(|h| ViewHit {
        t: h.t,
        object: h.object,
        point: h.point.to_array(),
    });
    Ok(OctreeView {
        nodes: octree.nodes.clone(),
        objects: objects.items,
        visits,
        hit,
        stats: octree.stats,
        tests: counts.bounding_sphere,
        brute_tests: r.objects as u64,
        origin: r.origin,
        direction: r.direction,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ray::accel::Aggregate;

    #[test]
    fn the_walk_finds_brute_forces_hit_and_visits_leaves_in_order() {
        for clustered in [true, false] {
            let r = OctreeViewRequest {
                clustered,
                ..OctreeViewRequest::default()
            };
            let v = trace(&r).unwrap();
            let objects = Objects::random(r.objects as usize, r.seed as u64, clustered);
            let ray =
                Ray64::new(DVec3::from_array(r.origin), DVec3::from_array(r.direction)).unwrap();
            let brute = objects.every_face(&ray, &mut Counts::default());
            assert_eq!(
                v.hit.map(|h| (h.t, h.object)),
                brute.map(|h| (h.t, h.object))
            );
            assert!(v.visits.windows(2).all(|w| w[0].t_out <= w[1].t_in + 1e-12));
            assert!(v.visits.iter().all(|x| v.nodes[x.node as usize].is_leaf()));
            assert!(v.tests < v.brute_tests, "{} {}", v.tests, v.brute_tests);
            assert!(v.stats.depth >= 3);
            let octree = Octree::build_with(objects, r.leaf as usize, r.depth);
            assert_eq!(
                octree
                    .closest_hit(&ray, 0.0, f64::INFINITY, &mut Counts::default())
                    .map(|h| h.t),
                brute.map(|h| h.t)
            );
        }
    }
}
