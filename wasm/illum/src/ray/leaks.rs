//! Leaks and double hits on shared edges (the `polyhedron` widget's third part): rays aimed at
//! the shared edges and vertices of a closed convex mesh from outside, on into its interior,
//! must cross the surface exactly twice. The watertight test does, in f32 and f64; Möller–
//! Trumbore sometimes finds one crossing (a leak: the ray slipped between two triangles) or
//! three and more (a double hit on an edge).
//!
//! The meshes are the closed ones of the tests: a tetrahedron, a cube of 12 triangles and an
//! icosphere, each convex around the origin with triangles oriented outwards.

use super::moller_trumbore;
use super::ray::Ray;
use super::real::{Real, Vector};
use super::watertight::WatertightRay;
use crate::error::{check_range, Error};
use crate::sample::Rng;
use glam::{DVec3, Vec3};
use serde::{Deserialize, Serialize};
use std::collections::HashMap;

/// A closed triangle mesh.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ClosedMesh {
    pub positions: Vec<DVec3>,
    pub triangles: Vec<[u32; 3]>,
}

/// Which closed mesh the rays are aimed at.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default, ts_rs::TS)]
#[serde(rename_all = "snake_case")]
pub enum LeakMesh {
    Tetrahedron,
    Cube,
    /// The icosahedron subdivided twice (320 triangles) on the unit sphere.
    #[default]
    Icosphere,
}

/// The precision both tests run in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default, ts_rs::TS)]
#[serde(rename_all = "snake_case")]
#[ts(rename = "LeakPrecision")]
pub enum Precision {
    #[default]
    F32,
    F64,
}

/// The widget's knobs; `{}` is the default.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct LeakParams {
    pub mesh: LeakMesh,
    pub precision: Precision,
    /// Points aimed at per edge, besides its midpoint, `[0, 64]`.
    pub points_per_edge: u32,
    /// Rays per aimed point (different jittered origins), `[1, 16]`.
    pub rays_per_point: u32,
    pub seed: u64,
}

impl Default for LeakParams {
    fn default() -> Self {
        LeakParams {
            mesh: LeakMesh::default(),
            precision: Precision::default(),
            points_per_edge: 6,
            rays_per_point: 4,
            seed: 8,
        }
    }
}

/// The crossing counts of one test.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default, ts_rs::TS)]
pub struct Crossings {
    /// Rays crossing fewer than twice.
    pub leaks: u32,
    /// Rays crossing more than twice.
    pub double_hits: u32,
}

/// A ray that one of the tests got wrong, for drawing.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ts_rs::TS)]
pub struct FailedRay {
    #[ts(as = "[f64; 3]")]
    pub origin: DVec3,
    #[ts(as = "[f64; 3]")]
    pub direction: DVec3,
    /// How many triangles the test hit (2 is right).
    pub crossings: u32,
}

/// What [`leak_test`] found.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct LeakReport {
    pub rays: u32,
    pub triangles: u32,
    pub watertight: Crossings,
    pub moller_trumbore: Crossings,
    /// Up to 16 rays Möller–Trumbore got wrong.
    pub moller_trumbore_failures: Vec<FailedRay>,
}

/// Orients every triangle outwards (the meshes are convex around the origin).
fn outwards(positions: &[DVec3], triangles: Vec<[u32; 3]>) -> Vec<[u32; 3]> {
    triangles
        .into_iter()
        .map(|[a, b, c]| {
            let [pa, pb, pc] = [a, b, c].map(|i| positions[i as usize]);
            if (pb - pa).cross(pc - pa).dot(pa + pb + pc) > 0.0 {
                [a, b, c]
            } else {
                [a, c, b]
            }
        })
        .collect()
}

/// The regular tetrahedron with vertices at alternate corners of the cube `[−1, 1]³`.
pub fn tetrahedron() -> ClosedMesh {
    let positions = vec![
        DVec3::new(1.0, 1.0, 1.0),
        DVec3::new(1.0, -1.0, -1.0),
        DVec3::new(-1.0, 1.0, -1.0),
        DVec3::new(-1.0, -1.0, 1.0),
    ];
    let triangles = outwards(&positions, vec![[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]]);
    ClosedMesh {
        positions,
        triangles,
    }
}

/// The cube `[−1, 1]³`, each face split along a diagonal into two triangles.
pub fn cube() -> ClosedMesh {
    let positions: Vec<DVec3> = (0..8)
        .map(|i| {
            let s = |bit: u32| if i & bit != 0 { 1.0 } else { -1.0 };
            DVec3::new(s(1), s(2), s(4))
        })
        .collect();
    let quads = [
        [0, 4, 6, 2],
        [1, 3, 7, 5],
        [0, 1, 5, 4],
        [2, 6, 7, 3],
        [0, 2, 3, 1],
        [4, 5, 7, 6],
    ];
    let triangles = quads
        .iter()
        .flat_map(|q| [[q[0], q[1], q[2]], [q[0], q[2], q[3]]])
        .collect();
    ClosedMesh {
        triangles: outwards(&positions, triangles),
        positions,
    }
}

/// The icosahedron subdivided `levels` times (`20·4^levels` triangles, at most 5 levels), its
/// vertices on the unit sphere.
pub fn icosphere(levels: u32) -> ClosedMesh {
    let g = (1.0 + 5f64.sqrt()) / 2.0;
    let mut positions: Vec<DVec3> = [
        (-1.0, g, 0.0),
        (1.0, g, 0.0),
        (-1.0, -g, 0.0),
        (1.0, -g, 0.0),
        (0.0, -1.0, g),
        (0.0, 1.0, g),
        (0.0, -1.0, -g),
        (0.0, 1.0, -g),
        (g, 0.0, -1.0),
        (g, 0.0, 1.0),
        (-g, 0.0, -1.0),
        (-g, 0.0, 1.0),
    ]
    .iter()
    .map(|&(x, y, z)| DVec3::new(x, y, z).normalize())
    .collect();
    let mut triangles: Vec<[u32; 3]> = vec![
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    for _ in 0..levels.min(5) {
        let mut mid: HashMap<(u32, u32), u32> = HashMap::new();
        let mut next = Vec::with_capacity(4 * triangles.len());
        for [a, b, c] in triangles {
            let mut m = |i: u32, j: u32| {
                *mid.entry((i.min(j), i.max(j))).or_insert_with(|| {
                    let p = (positions[i as usize] + positions[j as usize]) / 2.0;
                    positions.push(p.normalize());
                    positions.len() as u32 - 1
                })
            };
            let (ab, bc, ca) = (m(a, b), m(b, c), m(c, a));
            next.extend([[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]);
        }
        triangles = next;
    }
    ClosedMesh {
        triangles: outwards(&positions, triangles),
        positions,
    }
}

impl ClosedMesh {
    /// Every edge `(i, j)`, `i < j`, in ascending order; `None` when some edge is not shared by
    /// exactly two triangles (the mesh is not closed).
    pub fn edges(&self) -> Option<Vec<(u32, u32)>> {
        let mut count: HashMap<(u32, u32), u32> = HashMap::new();
        for t in &self.triangles {
            for k in 0..3 {
                let (i, j) = (t[k], t[(k + 1) % 3]);
                *count.entry((i.min(j), i.max(j))).or_default() += 1;
            }
        }
        if count.values().any(|&c| c != 2) {
            return None;
        }
        let mut e: Vec<_> = count.into_keys().collect();
        e.sort_unstable();
        Some(e)
    }

    /// Rays `(origin, direction)` from outside through every vertex, every edge midpoint and
    /// `points_per_edge` random points of each edge, on into the interior: the origin is
    /// `p + w` with `w = 2p` (radial, outward from every face around `p` for a mesh convex
    /// around 0) plus a jitter in steps of 1/64 (so integer meshes keep exact rays), and the
    /// direction is `−w`, reaching `p` at `t = 1`.
    pub fn aimed_rays(
        &self,
        points_per_edge: u32,
        rays_per_point: u32,
        rng: &mut Rng,
    ) -> Vec<(DVec3, DVec3)> {
        let mut targets: Vec<DVec3> = self.positions.clone();
        for (i, j) in self.edges().unwrap_or_default() {
            let (a, b) = (self.positions[i as usize], self.positions[j as usize]);
            targets.push((a + b) / 2.0);
            for _ in 0..points_per_edge {
                targets.push(a + (b - a) * rng.next_f64());
            }
        }
        let mut rays = Vec::with_capacity(targets.len() * rays_per_point as usize);
        for p in targets {
            for _ in 0..rays_per_point {
                let mut jitter = || ((rng.next_f64() - 0.5) * 16.0).round() / 64.0;
                let w = p * 2.0 + DVec3::new(jitter(), jitter(), jitter()) * p.length();
                rays.push((p + w, -w));
            }
        }
        rays
    }

    /// How many triangles the ray hits at `t > 0`, by the watertight test (`watertight`) or
    /// Möller–Trumbore, in precision `V`.
    pub fn crossings<V: Vector>(&self, origin: DVec3, direction: DVec3, watertight: bool) -> u32 {
        let ray = Ray {
            origin: V::from_dvec3(origin),
            direction: V::from_dvec3(direction),
        };
        let (zero, inf) = (<V::R as Real>::ZERO, <V::R as Real>::INFINITY);
        let w = WatertightRay::new(&ray);
        self.triangles
            .iter()
            .filter(|t| {
                let [a, b, c] = t.map(|i| V::from_dvec3(self.positions[i as usize]));
                if watertight {
                    w.intersect(a, b, c, zero, inf).is_some()
                } else {
                    moller_trumbore::intersect(&ray, a, b, c, zero, inf).is_some()
                }
            })
            .count() as u32
    }
}

/// Both tests on the aimed rays of `params.mesh`. Errors name the field out of range.
pub fn leak_test(params: &LeakParams) -> Result<LeakReport, Error> {
    check_range("points_per_edge", params.points_per_edge as f64, 0.0, 64.0)?;
    check_range("rays_per_point", params.rays_per_point as f64, 1.0, 16.0)?;
    let mesh = match params.mesh {
        LeakMesh::Tetrahedron => tetrahedron(),
        LeakMesh::Cube => cube(),
        LeakMesh::Icosphere => icosphere(2),
    };
    let mut rng = Rng::new(params.seed);
    let rays = mesh.aimed_rays(params.points_per_edge, params.rays_per_point, &mut rng);
    let mut report = LeakReport {
        rays: rays.len() as u32,
        triangles: mesh.triangles.len() as u32,
        watertight: Crossings::default(),
        moller_trumbore: Crossings::default(),
        moller_trumbore_failures: Vec::new(),
    };
    for (o, d) in rays {
        let count = |watertight: bool| match params.precision {
            Precision::F32 => mesh.crossings::<Vec3>(o, d, watertight),
            Precision::F64 => mesh.crossings::<DVec3>(o, d, watertight),
        };
        for (watertight, tally) in [
            (true, &mut report.watertight),
            (false, &mut report.moller_trumbore),
        ] {
            let n = count(watertight);
            tally.leaks += (n < 2) as u32;
            tally.double_hits += (n > 2) as u32;
            if !watertight && n != 2 && report.moller_trumbore_failures.len() < 16 {
                report.moller_trumbore_failures.push(FailedRay {
                    origin: o,
                    direction: d,
                    crossings: n,
                });
            }
        }
    }
    Ok(report)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn meshes_are_closed_and_checked() {
        assert_eq!(tetrahedron().edges().unwrap().len(), 6);
        assert_eq!(cube().edges().unwrap().len(), 18);
        assert_eq!(icosphere(2).triangles.len(), 320);
        assert_eq!(icosphere(2).edges().unwrap().len(), 480);
        let open = ClosedMesh {
            positions: vec![DVec3::ZERO, DVec3::X, DVec3::Y],
            triangles: vec![[0, 1, 2]],
        };
        assert!(open.edges().is_none());
        let bad = LeakParams {
            rays_per_point: 0,
            ..LeakParams::default()
        };
        assert!(leak_test(&bad)
            .unwrap_err()
            .to_string()
            .starts_with("rays_per_point"));
    }
}
