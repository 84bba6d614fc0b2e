//! The acceleration structures against brute force, ray by ray: the same `t` to the bit, the
//! same object and primitive (brute force's choice among ties), the same any-hit answer — on
//! random rays and on adversarial ones (aimed at vertices and shared edges, axis-parallel,
//! grazing and starting on the bounds), for the BVH, the grid and the octree; and the stiff
//! cases: flat boxes, every object in one cell, objects as large as the scene, a scene spanning
//! 10⁶ units with tiny objects, rays outside everything, a million triangles.

use glam::DVec3;
use illum::ray::accel::bvh::packet::TILE;
use illum::ray::accel::raydef::{bunny, RayDef, BUNNY_HITS};
use illum::ray::accel::{Accelerated, Aggregate, BriefHit, Structure};
use illum::ray::counts::Counts;
use illum::ray::{
    any_hit, closest_hit, Aabb, Csg, Hit, Plane, Quadric, Ray64, Shape, Solid, Sphere,
    TriangleMesh, TriangleTest,
};
use illum::sample::Rng;

const STRUCTURES: [Structure; 3] = [Structure::Bvh, Structure::Grid, Structure::Octree];

/// Checks every structure over `shapes` against brute force on `rays`; returns the hits.
fn agree(shapes: &[Shape], rays: &[Ray64], what: &str) -> usize {
    agree_on(&STRUCTURES, shapes, rays, what)
}

fn agree_on(structures: &[Structure], shapes: &[Shape], rays: &[Ray64], what: &str) -> usize {
    let mut brute_tests = 0;
    let want: Vec<_> = rays
        .iter()
        .map(|ray| {
            let mut c = Counts::default();
            let h = closest_hit(shapes, ray, 0.0, f64::INFINITY, &mut c);
            brute_tests += c.primitive_tests();
            h
        })
        .collect();
    let primitives: usize = shapes
        .iter()
        .map(|s| match s {
            Shape::Mesh(m) => m.triangles.len(),
            _ => 1,
        })
        .sum();
    // One structure at a time (a million triangles take memory).
    for &structure in structures {
        let a = Accelerated::build(shapes.to_vec(), structure);
        let mut tests = 0;
        for (n, (ray, want)) in rays.iter().zip(&want).enumerate() {
            let mut c = Counts::default();
            let got = a.closest_hit(ray, 0.0, f64::INFINITY, &mut c);
            tests += c.primitive_tests();
            assert_eq!(
                got.map(|h| (h.t.to_bits(), h.object, h.primitive)),
                want.map(|h| (h.t.to_bits(), h.object, h.primitive)),
                "{what}, ray {n} ({ray:?}), {structure:?}"
            );
            assert_eq!(got, *want, "{what}, ray {n}: the whole hit");
            // Shadow feelers up to just before and just after the hit.
            let limit = want.map_or(1e3, |h| h.t);
            for t_max in [limit * 0.999, limit * 1.001] {
                let mut c = Counts::default();
                assert_eq!(
                    a.any_hit(ray, 0.0, t_max, &mut c),
                    any_hit(shapes, ray, 0.0, t_max, &mut c),
                    "{what}, ray {n}, any hit before {t_max}, {structure:?}"
                );
            }
        }
        packets_agree(&a, rays, &want, &format!("{what}, {structure:?}"));
        // On scenes of many primitives a structure tests far fewer.
        if primitives > 500 {
            assert!(
                tests * 5 < brute_tests,
                "{what}: {structure:?} tested {tests} of {brute_tests}"
            );
        }
    }
    want.iter().filter(|h| h.is_some()).count()
}

/// The brief hits of `group` (ray `j` of it is ray `order[j]` of those `want` holds the hits
/// of) carry the numbers of the full hits.
fn briefs_agree(
    a: &Accelerated,
    group: &[Ray64],
    order: &[usize],
    want: &[Option<Hit>],
    what: &str,
) {
    let mut brief = Vec::new();
    a.closest_briefs(
        group,
        0.0,
        f64::INFINITY,
        &mut Counts::default(),
        &mut brief,
    );
    assert_eq!(brief.len(), group.len());
    for (j, &i) in order.iter().enumerate() {
        let full = want[i].as_ref().map(BriefHit::from);
        assert_eq!(brief[j], full, "{what}: ray {i}'s brief hit");
    }
}

/// The rays cast together (`closest_hits`, which the BVH takes as packets) give each ray its
/// own hit, bit for bit: in the order given, grouped by the signs of their directions (so the
/// packets form even where neighbours in the list share no box), and in a bounded interval.
fn packets_agree(a: &Accelerated, rays: &[Ray64], want: &[Option<Hit>], what: &str) {
    let octant = |r: &Ray64| (0..3).fold(0, |m, k| m | ((r.direction[k] < 0.0) as u8) << k);
    let mut by_octant: Vec<usize> = (0..rays.len()).collect();
    by_octant.sort_by_key(|&i| octant(&rays[i]));
    let given: Vec<usize> = (0..rays.len()).collect();
    for (label, order) in [("as given", &given), ("by octant", &by_octant)] {
        let group: Vec<Ray64> = order.iter().map(|&i| rays[i]).collect();
        let mut got = Vec::new();
        a.closest_hits(&group, 0.0, f64::INFINITY, &mut Counts::default(), &mut got);
        assert_eq!(got.len(), rays.len());
        for (k, &i) in order.iter().enumerate() {
            assert_eq!(got[k], want[i], "{what}: ray {i} in a packet ({label})");
        }
        briefs_agree(a, &group, order, want, &format!("{what} ({label})"));
    }
    let group: Vec<Ray64> = by_octant.iter().map(|&i| rays[i]).collect();
    let (t_min, t_max) = (1.0, 30.0);
    let mut got = Vec::new();
    a.closest_hits(&group, t_min, t_max, &mut Counts::default(), &mut got);
    for (k, ray) in group.iter().enumerate() {
        let alone = a.closest_hit(ray, t_min, t_max, &mut Counts::default());
        assert_eq!(
            got[k], alone,
            "{what}: ray {} in a packet, t in (1, 30)",
            by_octant[k]
        );
    }
}

fn bunny_shapes() -> Vec<Shape> {
    vec![Shape::Mesh(bunny().unwrap())]
}

/// Rays towards `targets` from random points around them.
fn aimed(rng: &mut Rng, targets: &[DVec3], reach: f64) -> Vec<Ray64> {
    targets
        .iter()
        .map(|&p| {
            let o = p + (DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) - 0.5) * reach;
            Ray64::new(o, p - o).unwrap()
        })
        .collect()
}

#[test]
fn bunny_every_structure_matches_brute_force() {
    let shapes = bunny_shapes();
    let mesh = match &shapes[0] {
        Shape::Mesh(m) => m.clone(),
        _ => unreachable!(),
    };
    let def = RayDef::get();
    // Every 61st ray of the definition, then rays aimed at vertices and shared edges.
    let mut rays: Vec<Ray64> = def.all_rays().into_iter().step_by(61).collect();
    let mut rng = Rng::new(7);
    let vertices: Vec<DVec3> = mesh.positions.iter().step_by(5).copied().collect();
    rays.extend(aimed(&mut rng, &vertices, 40.0));
    let edges: Vec<DVec3> = mesh
        .triangles
        .iter()
        .step_by(7)
        .map(|t| (mesh.positions[t[0] as usize] + mesh.positions[t[1] as usize]) * 0.5)
        .collect();
    rays.extend(aimed(&mut rng, &edges, 40.0));
    // Axis-parallel rays through the bunny's box, both ways, and rays from inside the box.
    for k in 0..3 {
        for s in [-1.0, 1.0] {
            for _ in 0..150 {
                let mut o = DVec3::new(
                    rng.next_f64() * 10.0 - 5.0,
                    rng.next_f64() * 10.0,
                    rng.next_f64() * 8.0 - 4.0,
                );
                o[k] = -30.0 * s;
                let mut d = DVec3::ZERO;
                d[k] = s;
                rays.push(Ray64::new(o, d).unwrap());
                o[k] = 0.0;
                rays.push(
                    Ray64::new(
                        o,
                        DVec3::new(
                            rng.next_f64() - 0.5,
                            rng.next_f64() - 0.5,
                            rng.next_f64() - 0.5,
                        ),
                    )
                    .unwrap(),
                );
            }
        }
    }
    let hits = agree(&shapes, &rays, "bunny");
    assert!(hits > rays.len() / 4, "{hits} of {}", rays.len());
}

#[test]
fn raydef_hit_count_with_a_bvh() {
    let a = Accelerated::build(bunny_shapes(), Structure::Bvh);
    let n = RayDef::get()
        .all_rays()
        .iter()
        .filter(|r| {
            a.closest_hit(r, 0.0, f64::INFINITY, &mut Counts::default())
                .is_some()
        })
        .count();
    assert_eq!(n, BUNNY_HITS);
}

/// The definition's rays in tiles of 16×4 pixels ([`TILE`], the raycast scene's packets) and row by row
/// (`illum raybench`'s), cast together: every ray's own hit, bit for bit, and the hit count.
#[test]
fn raydef_packets_give_every_ray_its_own_hit() {
    let a = Accelerated::build(bunny_shapes(), Structure::Bvh);
    let def = RayDef::get();
    let rays = def.all_rays();
    let mut one = Counts::default();
    let alone: Vec<Option<Hit>> = rays
        .iter()
        .map(|r| a.closest_hit(r, 0.0, f64::INFINITY, &mut one))
        .collect();
    let (w, h) = (def.width as usize, def.height as usize);
    let (tw, th) = (TILE.0 as usize, TILE.1 as usize);
    let mut tiles = Vec::with_capacity(w * h);
    for top in (0..h).step_by(th) {
        for left in (0..w).step_by(tw) {
            for row in top..(top + th).min(h) {
                tiles.extend((left..(left + tw).min(w)).map(|col| row * w + col));
            }
        }
    }
    let given: Vec<usize> = (0..w * h).collect();
    for order in [tiles, given] {
        let group: Vec<Ray64> = order.iter().map(|&k| rays[k]).collect();
        let mut got = Vec::new();
        let mut c = Counts::default();
        a.closest_hits(&group, 0.0, f64::INFINITY, &mut c, &mut got);
        for (j, &k) in order.iter().enumerate() {
            assert_eq!(got[j], alone[k], "ray {k}");
        }
        assert_eq!(got.iter().filter(|h| h.is_some()).count(), BUNNY_HITS);
        briefs_agree(&a, &group, &order, &alone, "bunny");
        // The packets test about as many triangles as the rays alone (they enter the same
        // leaves; only the order, and so the limits met on the way, can differ).
        let tests = c.primitive_tests() as f64 / rays.len() as f64;
        assert!(tests < 2.0, "{tests} triangle tests per ray");
        // The packets ran: a ray's own box tests are left for the leaves (the interval test
        // of the whole packet decides the inner nodes). With 64 rays a packet, about a third
        // of the rays' own tests are left (2.95 times fewer in the rows of `illum raybench`).
        assert!(
            c.node_box * 2 < one.node_box,
            "{} {}",
            c.node_box,
            one.node_box
        );
    }
}

/// Every kind of shape, with an unbounded plane and a Möller–Trumbore mesh among them.
fn mixed(rng: &mut Rng) -> Vec<Shape> {
    let mut shapes = Vec::new();
    for _ in 0..40 {
        let c = DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) * 8.0 - 4.0;
        shapes.push(Shape::Sphere(
            Sphere::new(c, 0.2 + 0.3 * rng.next_f64()).unwrap(),
        ));
        let a = c + DVec3::new(0.5, 0.1, 0.0);
        shapes.push(Shape::Triangle([
            a,
            a + DVec3::X,
            a + DVec3::new(0.2, 0.9, 0.3),
        ]));
        let b = c - DVec3::splat(0.6);
        shapes.push(Shape::Box(
            Aabb::new(b, b + DVec3::new(0.3, 0.5, 0.0)).unwrap(),
        ));
    }
    shapes.push(Shape::Plane(
        Plane::from_point_normal(DVec3::new(0.0, -4.5, 0.0), DVec3::Y).unwrap(),
    ));
    shapes.push(Shape::Quadric(
        Quadric::ellipsoid(DVec3::new(1.0, 1.0, 5.0), DVec3::new(1.0, 0.4, 0.6)).unwrap(),
    ));
    shapes.push(Shape::Csg(Csg::difference(
        Csg::leaf(Solid::Sphere(
            Sphere::new(DVec3::new(-2.0, 5.0, 0.0), 1.0).unwrap(),
        )),
        Csg::leaf(Solid::Box(
            Aabb::new(DVec3::new(-2.0, 4.0, -2.0), DVec3::new(0.0, 6.0, 2.0)).unwrap(),
        )),
    )));
    let mut grid = Vec::new();
    let mut idx = Vec::new();
    for j in 0..6 {
        for i in 0..6 {
            grid.extend([i as f64 - 3.0, j as f64 - 3.0, -5.0]);
        }
    }
    for j in 0..5u32 {
        for i in 0..5u32 {
            let v = j * 6 + i;
            idx.extend([v, v + 1, v + 7, v, v + 7, v + 6]);
        }
    }
    let mut mt = TriangleMesh::from_flat(&grid, &idx).unwrap();
    mt.test = TriangleTest::MollerTrumbore;
    shapes.push(Shape::Mesh(mt.clone()));
    // The same square mesh again, watertight, exactly on top: every hit there is a tie.
    mt.test = TriangleTest::Watertight;
    shapes.push(Shape::Mesh(mt));
    shapes
}

#[test]
fn mixed_shapes_with_ties_match_brute_force() {
    let mut rng = Rng::new(11);
    let shapes = mixed(&mut rng);
    let mut rays = Vec::new();
    for _ in 0..3000 {
        let o = DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) * 20.0 - 10.0;
        let p = DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) * 10.0 - 5.0;
        rays.push(Ray64::new(o, p - o).unwrap());
    }
    // Straight down onto the square meshes' vertices and edges: ties between the two meshes.
    for j in 0..11 {
        for i in 0..11 {
            let p = DVec3::new(i as f64 * 0.5 - 3.0, j as f64 * 0.5 - 3.0, -5.0);
            rays.push(Ray64::new(p + DVec3::Z * 3.0, -DVec3::Z).unwrap());
        }
    }
    let hits = agree(&shapes, &rays, "mixed");
    assert!(hits > 1000);
}

#[test]
fn stiff_scenes_match_brute_force() {
    let mut rng = Rng::new(5);
    let tri = |c: DVec3, s: f64| {
        Shape::Triangle([c, c + DVec3::X * s, c + DVec3::new(0.3, 1.0, 0.0) * s])
    };
    let random_rays = |rng: &mut Rng, reach: f64, n: usize| -> Vec<Ray64> {
        (0..n)
            .map(|_| {
                let o = (DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) - 0.5)
                    * reach
                    * 3.0;
                let p = (DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) - 0.5) * reach;
                Ray64::new(o, p - o).unwrap()
            })
            .collect()
    };
    // Flat: every triangle in the plane z = 0 (zero-thickness boxes), rays from above and in
    // the plane itself.
    let flat: Vec<Shape> = (0..300)
        .map(|_| {
            tri(
                DVec3::new(
                    rng.next_f64() * 10.0 - 5.0,
                    rng.next_f64() * 10.0 - 5.0,
                    0.0,
                ),
                0.4,
            )
        })
        .collect();
    let mut rays = random_rays(&mut rng, 10.0, 1500);
    rays.extend(
        (0..200)
            .map(|k| Ray64::new(DVec3::new(-8.0, k as f64 * 0.05 - 5.0, 0.0), DVec3::X).unwrap()),
    );
    agree(&flat, &rays, "flat");
    // Every object in one cell: a cluster of 200 and one far away.
    let mut cluster: Vec<Shape> = (0..200)
        .map(|_| {
            tri(
                DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) * 1e-3,
                1e-4,
            )
        })
        .collect();
    cluster.push(tri(DVec3::splat(100.0), 1.0));
    let mut rays = random_rays(&mut rng, 2e-3, 800);
    rays.extend(aimed(&mut rng, &[DVec3::splat(100.3)], 10.0));
    agree(&cluster, &rays, "one cell");
    // Objects as large as the scene among small ones.
    let mut large: Vec<Shape> = (0..300)
        .map(|_| {
            Shape::Sphere(
                Sphere::new(
                    DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) * 20.0 - 10.0,
                    0.1,
                )
                .unwrap(),
            )
        })
        .collect();
    large.push(Shape::Triangle([
        DVec3::new(-10.0, -10.0, -10.0),
        DVec3::new(10.0, -10.0, 10.0),
        DVec3::new(0.0, 10.0, 0.0),
    ]));
    large.push(Shape::Sphere(Sphere::new(DVec3::ZERO, 9.0).unwrap()));
    agree(&large, &random_rays(&mut rng, 20.0, 1500), "large");
    // 10⁶ units across with objects 10⁻² in size, rays from far outside.
    let vast: Vec<Shape> = (0..400)
        .map(|_| {
            tri(
                (DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) - 0.5) * 1e6,
                1e-2,
            )
        })
        .collect();
    let targets: Vec<DVec3> = vast
        .iter()
        .map(|s| match s {
            Shape::Triangle([a, b, c]) => (*a + *b + *c) / 3.0,
            _ => unreachable!(),
        })
        .collect();
    let mut rays = aimed(&mut rng, &targets, 3e6);
    rays.extend(random_rays(&mut rng, 1e6, 400));
    assert!(agree(&vast, &rays, "vast") > 300);
}

#[test]
fn rays_on_faces_and_boundaries_and_outside() {
    // A lattice of unit cubes' faces as triangles: rays start exactly on them, run along them
    // (a zero direction component in the plane of faces and cell boundaries), or miss.
    let mut positions = Vec::new();
    let mut indices = Vec::new();
    for k in 0..5 {
        for j in 0..5 {
            let b = positions.len() as u32 / 3;
            let (x, y) = (j as f64, k as f64);
            positions.extend([
                x,
                y,
                0.0,
                x + 1.0,
                y,
                0.0,
                x + 1.0,
                y + 1.0,
                0.0,
                x,
                y + 1.0,
                0.0,
            ]);
            indices.extend([b, b + 1, b + 2, b, b + 2, b + 3]);
        }
    }
    let shapes = vec![
        Shape::Mesh(TriangleMesh::from_flat(&positions, &indices).unwrap()),
        Shape::Box(Aabb::new(DVec3::new(1.0, 1.0, 1.0), DVec3::new(3.0, 3.0, 2.0)).unwrap()),
    ];
    let mut rays = Vec::new();
    for j in 0..=10 {
        for i in 0..=10 {
            let (x, y) = (i as f64 * 0.5, j as f64 * 0.5);
            rays.push(Ray64::new(DVec3::new(x, y, 5.0), -DVec3::Z).unwrap());
            rays.push(Ray64::new(DVec3::new(x, y, 0.0), DVec3::Z).unwrap());
            rays.push(Ray64::new(DVec3::new(x, y, 1.0), DVec3::new(1.0, 0.0, 0.0)).unwrap());
            rays.push(Ray64::new(DVec3::new(x, y, 2.0), DVec3::new(0.3, 0.2, -1.0)).unwrap());
            rays.push(Ray64::new(DVec3::new(-1.0, y, 1.5), DVec3::new(1.0, 0.0, 0.0)).unwrap());
            rays.push(Ray64::new(DVec3::new(x, y, -3.0), DVec3::new(0.0, 1.0, 0.0)).unwrap());
        }
    }
    agree(&shapes, &rays, "faces");
}

#[test]
fn a_million_triangles() {
    let mut rng = Rng::new(3);
    let n = 1_000_000;
    let mut positions = Vec::with_capacity(9 * n);
    for _ in 0..n {
        let c = DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) * 100.0;
        for v in [
            c,
            c + DVec3::new(0.3, 0.0, 0.1),
            c + DVec3::new(0.0, 0.3, -0.1),
        ] {
            positions.extend(v.to_array());
        }
    }
    let indices: Vec<u32> = (0..3 * n as u32).collect();
    let shapes = vec![Shape::Mesh(
        TriangleMesh::from_flat(&positions, &indices).unwrap(),
    )];
    let rays: Vec<Ray64> = (0..40)
        .map(|_| {
            let o = DVec3::new(rng.next_f64() * 100.0, rng.next_f64() * 100.0, -50.0);
            Ray64::new(
                o,
                DVec3::new(rng.next_f64() - 0.5, rng.next_f64() - 0.5, 1.0),
            )
            .unwrap()
        })
        .collect();
    // The BVH (what the plan builds); the grid's and octree's builds of this scene are timed by
    // `cargo bench --bench accel`, which reports their memory too.
    let hits = agree_on(&[Structure::Bvh], &shapes, &rays, "10⁶ triangles");
    assert!(hits > 10, "{hits}");
}
