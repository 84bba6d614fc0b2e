//! Watertightness on closed meshes: rays aimed at shared edges and vertices of a tetrahedron,
//! a cube of 12 triangles and an icosphere, from outside through the interior, must cross the
//! surface exactly twice (in at the aimed point, out elsewhere) — the closed form of a line
//! through a convex body. The watertight test of Woop, Benthin and Wald never leaks and never
//! double counts, in f32 and f64; Möller–Trumbore on the same rays is counted, and leaks.

use glam::{DVec3, Vec3};
use illum::ray::mesh::TriangleMesh;
use illum::ray::real::Vector;
use illum::ray::watertight::WatertightRay;
use illum::ray::{moller_trumbore, Ray};
use illum::sample::Rng;
use std::collections::HashMap;

struct Closed {
    name: &'static str,
    positions: Vec<DVec3>,
    triangles: Vec<[u32; 3]>,
}

/// Orients every triangle outwards (the meshes are convex around the origin).
fn outwards(positions: &[DVec3], triangles: Vec<[u32; 3]>) -> Vec<[u32; 3]> {
    triangles
        .into_iter()
        .map(|[a, b, c]| {
            let (pa, pb, pc) = (
                positions[a as usize],
                positions[b as usize],
                positions[c as usize],
            );
            if (pb - pa).cross(pc - pa).dot(pa + pb + pc) > 0.0 {
                [a, b, c]
            } else {
                [a, c, b]
            }
        })
        .collect()
}

fn tetrahedron() -> Closed {
    let positions = vec![
        DVec3::new(1.0, 1.0, 1.0),
        DVec3::new(1.0, -1.0, -1.0),
        DVec3::new(-1.0, 1.0, -1.0),
        DVec3::new(-1.0, -1.0, 1.0),
    ];
    let triangles = outwards(&positions, vec![[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]]);
    Closed {
        name: "tetrahedron",
        positions,
        triangles,
    }
}

fn cube() -> Closed {
    let positions: Vec<DVec3> = (0..8)
        .map(|i| {
            let s = |bit: u32| if i & bit != 0 { 1.0 } else { -1.0 };
            DVec3::new(s(1), s(2), s(4))
        })
        .collect();
    // Each face as a quad split along its diagonal from its first corner.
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
    Closed {
        name: "cube",
        triangles: outwards(&positions, triangles),
        positions,
    }
}

/// The icosahedron subdivided twice (320 triangles), projected onto the unit sphere.
fn icosphere() -> Closed {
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
    for _ in 0..2 {
        let mut mid: HashMap<(u32, u32), u32> = HashMap::new();
        let mut next = Vec::new();
        for [a, b, c] in triangles {
            let mut m = |i: u32, j: u32| {
                *mid.entry((i.min(j), i.max(j))).or_insert_with(|| {
                    positions
                        .push(((positions[i as usize] + positions[j as usize]) / 2.0).normalize());
                    positions.len() as u32 - 1
                })
            };
            let (ab, bc, ca) = (m(a, b), m(b, c), m(c, a));
            next.extend([[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]);
        }
        triangles = next;
    }
    Closed {
        name: "icosphere",
        triangles: outwards(&positions, triangles),
        positions,
    }
}

/// Every edge with the two triangles that share it (the meshes are closed 2-manifolds).
fn edges(m: &Closed) -> Vec<(u32, u32)> {
    let mut count: HashMap<(u32, u32), u32> = HashMap::new();
    for t in &m.triangles {
        for k in 0..3 {
            let (i, j) = (t[k], t[(k + 1) % 3]);
            *count.entry((i.min(j), i.max(j))).or_default() += 1;
        }
    }
    assert!(count.values().all(|&c| c == 2), "{} is not closed", m.name);
    let mut e: Vec<_> = count.into_keys().collect();
    e.sort();
    e
}

/// Rays (origin, direction) from outside through a point `p` on an edge or at a vertex and on
/// into the interior: the origin is `p + w` with `w` the radial direction (outward from every
/// face around `p`, since the bodies are convex around 0) plus a small jitter, and the
/// direction `−w`, so the ray reaches `p` at `t = 1`.
fn aimed_rays(m: &Closed, rng: &mut Rng) -> Vec<(DVec3, DVec3)> {
    let mut targets: Vec<DVec3> = m.positions.clone();
    for (i, j) in edges(m) {
        let (a, b) = (m.positions[i as usize], m.positions[j as usize]);
        targets.push((a + b) / 2.0);
        for _ in 0..6 {
            targets.push(a + (b - a) * rng.next_f64());
        }
    }
    let mut rays = Vec::new();
    for p in targets {
        for _ in 0..4 {
            // Jitter in steps of 1/64 keeps the cube's and tetrahedron's rays exact.
            let j = |rng: &mut Rng| ((rng.next_f64() - 0.5) * 16.0).round() / 64.0;
            let w = p * 2.0 + DVec3::new(j(rng), j(rng), j(rng)) * p.length();
            rays.push((p + w, -w));
        }
    }
    rays
}

/// Hits along the ray (t > 0) by `test` over all triangles.
fn crossings<V: Vector>(
    m: &Closed,
    origin: V,
    dir: V,
    test: impl Fn(&Ray<V>, V, V, V) -> bool,
) -> usize {
    let ray = Ray {
        origin,
        direction: dir,
    };
    let p: Vec<V> = m.positions.iter().map(|&p| V::from_dvec3(p)).collect();
    m.triangles
        .iter()
        .filter(|t| test(&ray, p[t[0] as usize], p[t[1] as usize], p[t[2] as usize]))
        .count()
}

fn watertight<V: Vector>(ray: &Ray<V>, a: V, b: V, c: V) -> bool {
    let zero = <V::R as illum::ray::Real>::ZERO;
    let inf = <V::R as illum::ray::Real>::INFINITY;
    WatertightRay::new(ray)
        .intersect(a, b, c, zero, inf)
        .is_some()
}

fn moller<V: Vector>(ray: &Ray<V>, a: V, b: V, c: V) -> bool {
    let zero = <V::R as illum::ray::Real>::ZERO;
    let inf = <V::R as illum::ray::Real>::INFINITY;
    moller_trumbore::intersect(ray, a, b, c, zero, inf).is_some()
}

#[test]
fn watertight_never_leaks_or_double_counts_on_shared_edges_and_vertices() {
    let mut rng = Rng::new(8);
    let mut mt_leaks = [0usize; 2];
    let mut mt_doubles = [0usize; 2];
    let mut total = 0;
    for m in [tetrahedron(), cube(), icosphere()] {
        let rays = aimed_rays(&m, &mut rng);
        for &(o, d) in &rays {
            let n64 = crossings(&m, o, d, watertight::<DVec3>);
            let (o32, d32) = (o.as_vec3(), d.as_vec3());
            let n32 = crossings(&m, o32, d32, watertight::<Vec3>);
            assert_eq!(n64, 2, "{} f64: ray {o} + t·{d}", m.name);
            assert_eq!(n32, 2, "{} f32: ray {o32} + t·{d32}", m.name);
            for (k, n) in [
                crossings(&m, o32, d32, moller::<Vec3>),
                crossings(&m, o, d, moller::<DVec3>),
            ]
            .into_iter()
            .enumerate()
            {
                mt_leaks[k] += (n < 2) as usize;
                mt_doubles[k] += (n > 2) as usize;
            }
        }
        total += rays.len();
    }
    println!(
        "{total} rays at shared edges and vertices; Möller–Trumbore f32: {} leaks, {} double \
         hits; f64: {} leaks, {} double hits; watertight: none",
        mt_leaks[0], mt_doubles[0], mt_leaks[1], mt_doubles[1]
    );
    assert!(total > 5000);
    // Möller–Trumbore computes a shared edge's barycentric coordinate differently in the two
    // triangles, so rounding lets some of these rays slip between them.
    assert!(
        mt_leaks[0] > 0,
        "f32 Möller–Trumbore did not leak on {total} rays"
    );
    assert!(
        mt_leaks[1] > 0,
        "f64 Möller–Trumbore did not leak on {total} rays"
    );
    // Its inclusive bounds make exact edge hits count twice.
    assert!(mt_doubles[0] + mt_doubles[1] > 0);
}

#[test]
fn every_line_crosses_a_closed_surface_an_even_number_of_times() {
    // Rays from random outside points aimed at vertices and edge points of the icosphere, in
    // random directions through them: many graze the silhouette exactly at an edge or vertex.
    // A closed surface is crossed an even number of times by every line (0 or 2 for a convex
    // one), and the tie-breaking keeps that parity.
    let m = icosphere();
    let mesh = TriangleMesh::new(m.positions.clone(), m.triangles.clone()).unwrap();
    let mut rng = Rng::new(9);
    let mut grazing = 0;
    for k in 0..4000 {
        let target = if k % 2 == 0 {
            m.positions[rng.below(m.positions.len() as u32) as usize]
        } else {
            let t = m.triangles[rng.below(m.triangles.len() as u32) as usize];
            let (a, b) = (m.positions[t[0] as usize], m.positions[t[1] as usize]);
            a + (b - a) * rng.next_f64()
        };
        // Directions tangent to the sphere at the target (plus a little), so silhouettes occur.
        let (e1, e2) = target.any_orthonormal_pair();
        let phi = std::f64::consts::TAU * rng.next_f64();
        let dir = e1 * phi.cos() + e2 * phi.sin() - target * (0.05 * (rng.next_f64() - 0.5));
        let ray = illum::ray::Ray64::new(target - dir * 3.0, dir).unwrap();
        let hits = mesh.all_hits(&ray, 0.0, f64::INFINITY);
        assert!(hits.len().is_multiple_of(2), "{} hits", hits.len());
        grazing += hits.is_empty() as usize;
        let n32 = crossings(
            &m,
            ray.origin.as_vec3(),
            ray.direction.as_vec3(),
            watertight::<Vec3>,
        );
        assert!(n32.is_multiple_of(2), "f32: {n32} hits");
    }
    assert!(
        grazing > 100,
        "the rays should include misses at the silhouette: {grazing}"
    );
}

#[test]
fn closest_hit_of_a_closed_mesh_matches_the_polyhedron_it_triangulates() {
    // The cube as 12 triangles against the slab test of the same box: t and the face normal.
    let m = cube();
    let mesh = TriangleMesh::new(m.positions.clone(), m.triangles.clone()).unwrap();
    let bx = illum::ray::Aabb::new(-DVec3::ONE, DVec3::ONE).unwrap();
    let mut rng = Rng::new(10);
    use illum::ray::Intersect;
    for _ in 0..2000 {
        let o = DVec3::new(
            rng.next_f64() - 0.5,
            rng.next_f64() - 0.5,
            rng.next_f64() - 0.5,
        ) * 8.0;
        let d = DVec3::new(
            rng.next_f64() - 0.5,
            rng.next_f64() - 0.5,
            rng.next_f64() - 0.5,
        );
        let ray = illum::ray::Ray64::new(o, d).unwrap();
        let (a, b) = (
            mesh.intersect(&ray, 0.0, f64::INFINITY),
            bx.intersect(&ray, 0.0, f64::INFINITY),
        );
        match (a, b) {
            (Some(a), Some(b)) => {
                assert!((a.t - b.t).abs() <= 1e-12 * a.t.max(1.0), "{} {}", a.t, b.t);
                assert!((a.normal - b.normal).length() < 1e-12);
                assert_eq!(a.front, b.front);
                assert!((a.point - b.point).length() < 1e-12);
            }
            (None, None) => {}
            // Rays grazing an edge may differ by rounding between the two tests.
            (a, b) => {
                let t = a.or(b).unwrap().t;
                let p = ray.at(t);
                let on_edge = (0..3).filter(|&i| (p[i].abs() - 1.0).abs() < 1e-9).count() >= 2;
                assert!(on_edge, "{a:?} vs {b:?}");
            }
        }
    }
}
