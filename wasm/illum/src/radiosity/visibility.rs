//! Visibility between patches: which scene patches can block a line of sight at all, a segment
//! test against them, and the first hit of a ray (stochastic radiosity and the hemisphere
//! estimator).
//!
//! This module is the single place where radiosity intersects rays with geometry: its own small
//! ray–parallelogram/triangle test, [`intersect`]. When `ray/` lands, this is the one function to
//! swap for `ray::`'s (the issue allows one or the other, not both).

use super::patch::Patch;
use super::scene::Scene;
use glam::DVec3;
use serde::Serialize;

/// Where a ray `origin + t·dir` meets a patch: the ray parameter `t` and the patch parameters
/// `(a, b)`, and whether it hit the front side.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Hit {
    /// Index of the scene patch hit.
    pub patch: usize,
    pub t: f64,
    pub a: f64,
    pub b: f64,
    pub front: bool,
}

/// The ray–patch test: the plane `N·(x − o) = 0` with `N = u × v` gives
/// `t = N·(o − origin) / N·dir`, then the patch parameters of the point decide. A ray parallel to
/// the plane (`|N·dir| ≤ 10⁻¹⁴ |N| |dir|`, including a zero `dir`) misses: it can only graze the
/// patch edge-on, which blocks no light. Returns `(t, a, b, front)` for any `t` (the caller
/// bounds it).
pub fn intersect(patch: &Patch, origin: DVec3, dir: DVec3) -> Option<(f64, f64, f64, bool)> {
    let n = patch.cross();
    let denom = n.dot(dir);
    if denom.is_nan() || denom.abs() <= 1e-14 * n.length() * dir.length() {
        return None;
    }
    let t = n.dot(patch.origin - origin) / denom;
    let (a, b) = patch.parameters(origin + t * dir)?;
    if !patch.contains_parameters(a, b) || !t.is_finite() {
        return None;
    }
    Some((t, a, b, denom < 0.0))
}

/// The scene patches that can block a line of sight between two other patches, found once per
/// scene: a patch can only occlude when scene geometry lies strictly on both sides of its
/// plane. The walls of a box (the Cornell box's, the furnace's) have the whole scene in front of
/// them, so they are never tested: in the furnace no visibility test runs at all.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Occluders {
    /// Indices of the scene patches that may occlude.
    pub indices: Vec<usize>,
    /// Scene patches left out of every visibility test, with the reason.
    pub skipped: usize,
    pub skipped_reason: String,
}

impl Occluders {
    pub fn of(scene: &Scene) -> Occluders {
        let mut indices = Vec::new();
        for (k, p) in scene.patches.iter().enumerate() {
            let n = p.patch.normal();
            let scale = p.patch.u.length().max(p.patch.v.length());
            let (mut front, mut back) = (false, false);
            for (m, q) in scene.patches.iter().enumerate() {
                if m == k {
                    continue;
                }
                for x in q.patch.vertices().as_slice() {
                    // A relative tolerance: vertices that touch the plane (a wall's neighbours,
                    // a block standing on the floor) are on neither side.
                    let d = n.dot(*x - p.patch.origin);
                    let tol = 1e-9 * scale.max((*x - p.patch.origin).length());
                    front |= d > tol;
                    back |= d < -tol;
                }
            }
            if front && back {
                indices.push(k);
            }
        }
        let skipped = scene.patches.len() - indices.len();
        Occluders {
            indices,
            skipped,
            skipped_reason: "the whole scene lies on one side of the patch's plane".into(),
        }
    }

    /// Whether no patch can occlude (then visibility is 1 for every pair).
    pub fn none(&self) -> bool {
        self.indices.is_empty()
    }
}

/// Whether the open segment from `a` to `b` crosses one of the `occluders` other than the
/// scene patches `ignore_a` and `ignore_b` that the endpoints lie on (excluding them, instead of
/// an offset, is what keeps a segment from hitting its own patch). Hits within 10⁻⁹ of either
/// end do not count. A zero-length segment is never blocked. Counts one test per occluder in
/// `tests`.
pub fn segment_blocked(
    scene: &Scene,
    occluders: &Occluders,
    a: DVec3,
    b: DVec3,
    ignore: (usize, usize),
    tests: &mut u64,
) -> bool {
    let dir = b - a;
    for &k in &occluders.indices {
        if k == ignore.0 || k == ignore.1 {
            continue;
        }
        *tests += 1;
        if let Some((t, ..)) = intersect(&scene.patches[k].patch, a, dir) {
            if t > 1e-9 && t < 1.0 - 1e-9 {
                return true;
            }
        }
    }
    false
}

/// The nearest scene patch hit by the ray `origin + t·dir`, `t > 10⁻⁹ |…|`, leaving out the scene
/// patch `from` the ray starts on. `None` when the ray leaves the scene. Counts tests.
pub fn first_hit(
    scene: &Scene,
    origin: DVec3,
    dir: DVec3,
    from: usize,
    tests: &mut u64,
) -> Option<Hit> {
    let mut best: Option<Hit> = None;
    for (k, p) in scene.patches.iter().enumerate() {
        if k == from {
            continue;
        }
        *tests += 1;
        if let Some((t, a, b, front)) = intersect(&p.patch, origin, dir) {
            if t > 1e-9 && best.is_none_or(|h| t < h.t) {
                best = Some(Hit {
                    patch: k,
                    t,
                    a,
                    b,
                    front,
                });
            }
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::radiosity::scene::{cornell_box, furnace};

    #[test]
    fn ray_patch_cases() {
        let p = Patch::parallelogram(DVec3::ZERO, DVec3::X, DVec3::Y);
        let (t, a, b, front) = intersect(&p, DVec3::new(0.25, 0.5, 2.0), DVec3::NEG_Z).unwrap();
        assert_eq!((t, a, b, front), (2.0, 0.25, 0.5, true));
        assert!(
            !intersect(&p, DVec3::new(0.25, 0.5, -2.0), DVec3::Z)
                .unwrap()
                .3
        );
        // Parallel, zero direction, outside.
        assert!(intersect(&p, DVec3::new(0.5, 0.5, 1.0), DVec3::X).is_none());
        assert!(intersect(&p, DVec3::new(0.5, 0.5, 1.0), DVec3::ZERO).is_none());
        assert!(intersect(&p, DVec3::new(1.5, 0.5, 1.0), DVec3::NEG_Z).is_none());
        let t = Patch::triangle(DVec3::ZERO, DVec3::X, DVec3::Y);
        assert!(intersect(&t, DVec3::new(0.6, 0.6, 1.0), DVec3::NEG_Z).is_none());
        assert!(intersect(&t, DVec3::new(0.4, 0.4, 1.0), DVec3::NEG_Z).is_some());
    }

    #[test]
    fn only_block_faces_and_the_light_occlude_in_the_cornell_box() {
        let s = cornell_box();
        let o = Occluders::of(&s);
        for &k in &o.indices {
            let name = &s.patches[k].name;
            assert!(name.ends_with("_block") || name == "light", "{name}");
        }
        // Block tops and sides: 2 + 4 + 2 + 4 (tops are two triangles each), and the light.
        assert_eq!(o.indices.len(), 13);
        assert!(Occluders::of(&furnace(0.5, 1.0, 1.0).unwrap()).none());
        // The tall block hides the back-left corner region from a point left of it on the floor.
        let mut tests = 0;
        let a = DVec3::new(500.0, 0.01, 100.0);
        let b = DVec3::new(200.0, 100.0, 559.2);
        assert!(segment_blocked(&s, &o, a, b, (0, 3), &mut tests));
        assert!(tests > 0);
    }
}
