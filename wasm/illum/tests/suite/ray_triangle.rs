//! Watertightness on closed meshes: rays aimed at shared edges and vertices of a tetrahedron,
//! a cube of 12 triangles and an icosphere, from outside through the interior, must cross the
//! surface exactly twice (in at the aimed point, out elsewhere) — the closed form of a line
//! through a convex body. The watertight test of Woop, Benthin and Wald never leaks and never
//! double counts, in f32 and f64; Möller–Trumbore on the same rays is counted, and leaks.

use glam::{DVec3, Vec3};
use illum::ray::leaks::{cube, icosphere, leak_test, tetrahedron, LeakMesh, LeakParams, Precision};
use illum::ray::mesh::TriangleMesh;
use illum::sample::Rng;

#[test]
fn watertight_never_leaks_or_double_counts_on_shared_edges_and_vertices() {
    let mut rng = Rng::new(8);
    let mut mt_leaks = [0u32; 2];
    let mut mt_doubles = [0u32; 2];
    let mut total = 0;
    for (name, m) in [
        ("tetrahedron", tetrahedron()),
        ("cube", cube()),
        ("icosphere", icosphere(2)),
    ] {
        assert!(m.edges().is_some(), "{name} is closed");
        let rays = m.aimed_rays(6, 4, &mut rng);
        for &(o, d) in &rays {
            // A line through the interior of a convex body crosses its surface exactly twice.
            assert_eq!(
                m.crossings::<DVec3>(o, d, true),
                2,
                "{name} f64: {o} + t·{d}"
            );
            assert_eq!(
                m.crossings::<Vec3>(o, d, true),
                2,
                "{name} f32: {o} + t·{d}"
            );
            for (k, n) in [
                m.crossings::<Vec3>(o, d, false),
                m.crossings::<DVec3>(o, d, false),
            ]
            .into_iter()
            .enumerate()
            {
                mt_leaks[k] += (n < 2) as u32;
                mt_doubles[k] += (n > 2) as u32;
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
fn the_leak_report_tallies_the_same_rays() {
    for precision in [Precision::F32, Precision::F64] {
        let p = LeakParams {
            mesh: LeakMesh::Icosphere,
            precision,
            ..LeakParams::default()
        };
        let r = leak_test(&p).unwrap();
        let m = icosphere(2);
        let rays = m.aimed_rays(p.points_per_edge, p.rays_per_point, &mut Rng::new(p.seed));
        assert_eq!(r.rays as usize, rays.len());
        assert_eq!((r.watertight.leaks, r.watertight.double_hits), (0, 0));
        let wrong = rays
            .iter()
            .filter(|(o, d)| {
                let n = match precision {
                    Precision::F32 => m.crossings::<Vec3>(*o, *d, false),
                    Precision::F64 => m.crossings::<DVec3>(*o, *d, false),
                };
                n != 2
            })
            .count() as u32;
        assert_eq!(
            r.moller_trumbore.leaks + r.moller_trumbore.double_hits,
            wrong
        );
        assert!(r.moller_trumbore.leaks > 0);
        assert_eq!(r.moller_trumbore_failures.len(), wrong.min(16) as usize);
    }
}

#[test]
fn every_line_crosses_a_closed_surface_an_even_number_of_times() {
    // Rays from random outside points aimed at vertices and edge points of the icosphere, in
    // random directions through them: many graze the silhouette exactly at an edge or vertex.
    // A closed surface is crossed an even number of times by every line (0 or 2 for a convex
    // one), and the tie-breaking keeps that parity.
    let m = icosphere(2);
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
        let n32 = m.crossings::<Vec3>(ray.origin, ray.direction, true);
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
