//! The `Shape` enum over every kind, the brute-force closest hit, bounds, counting, and the
//! secondary-ray origin offset at large coordinates.

use glam::{DVec3, Vec3};
use illum::geometry::BicubicPatch;
use illum::ray::counts::Counts;
use illum::ray::sphere::{roots, Method};
use illum::ray::{
    any_hit, closest_hit, offset_origin, Aabb, Csg, FaceSelection, FillRule, Intersect,
    PatchSettings, PatchSurface, Plane, Polygon, Polyhedron, Quadric, Ray, Ray64, Shape, Solid,
    Sphere, TriangleMesh,
};
use illum::sample::Rng;

fn every_kind() -> Vec<Shape> {
    let flat = BicubicPatch {
        control: std::array::from_fn(|r| {
            std::array::from_fn(|c| DVec3::new(r as f64 - 6.0, c as f64, 0.5 * (r as f64)))
        }),
    };
    vec![
        Shape::Sphere(Sphere::new(DVec3::new(0.0, 0.0, 0.0), 1.0).unwrap()),
        Shape::Plane(Plane::from_point_normal(DVec3::new(0.0, -3.0, 0.0), DVec3::Y).unwrap()),
        Shape::Polygon(
            Polygon::new(
                vec![
                    DVec3::new(2.0, 0.0, 0.0),
                    DVec3::new(3.0, 0.0, 0.0),
                    DVec3::new(2.5, 1.0, 0.5),
                ],
                FillRule::EvenOdd,
            )
            .unwrap(),
        ),
        Shape::Polyhedron(
            Polyhedron::cube(DVec3::new(-3.0, 0.0, 0.0), 0.5, FaceSelection::Both).unwrap(),
        ),
        Shape::Triangle([
            DVec3::new(0.0, 2.0, 0.0),
            DVec3::new(1.0, 2.0, 0.0),
            DVec3::new(0.0, 3.0, 0.0),
        ]),
        Shape::Mesh(
            TriangleMesh::from_flat(&[4.0, 2.0, 0.0, 5.0, 2.0, 0.0, 4.0, 3.0, 1.0], &[0, 1, 2])
                .unwrap(),
        ),
        Shape::Box(Aabb::new(DVec3::new(-1.0, 2.0, -1.0), DVec3::new(-0.5, 2.5, -0.5)).unwrap()),
        Shape::Quadric(
            Quadric::ellipsoid(DVec3::new(0.0, 0.0, 3.0), DVec3::new(1.0, 0.5, 0.3)).unwrap(),
        ),
        Shape::Csg(Csg::difference(
            Csg::leaf(Solid::Sphere(
                Sphere::new(DVec3::new(3.0, 3.0, 0.0), 0.8).unwrap(),
            )),
            Csg::leaf(Solid::Box(
                Aabb::new(DVec3::new(3.0, 2.0, -1.0), DVec3::new(4.0, 4.0, 1.0)).unwrap(),
            )),
        )),
        Shape::Patches(PatchSurface::new(vec![flat], PatchSettings::default()).unwrap()),
    ]
}

#[test]
fn closest_hit_is_the_minimum_over_every_kind() {
    let shapes = every_kind();
    let mut rng = Rng::new(41);
    let mut kinds_hit = vec![0; shapes.len()];
    let mut counts = Counts::default();
    for _ in 0..4000 {
        let o = DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) * 14.0 - 7.0;
        let target = DVec3::new(
            rng.next_f64() * 10.0 - 5.0,
            rng.next_f64() * 6.0 - 2.0,
            rng.next_f64() * 4.0 - 2.0,
        );
        let ray = Ray64::new(o, target - o).unwrap();
        let best = closest_hit(&shapes, &ray, 0.0, f64::INFINITY, &mut counts);
        // Independently: each shape alone, the smallest t.
        let each: Vec<Option<f64>> = shapes
            .iter()
            .map(|s| s.intersect(&ray, 0.0, f64::INFINITY).map(|h| h.t))
            .collect();
        let min = each
            .iter()
            .enumerate()
            .filter_map(|(i, t)| t.map(|t| (t, i)))
            .min_by(|a, b| a.0.total_cmp(&b.0));
        assert_eq!(best.map(|h| (h.t, h.object as usize)), min);
        if let Some(h) = best {
            kinds_hit[h.object as usize] += 1;
            assert!((h.normal.length() - 1.0).abs() < 1e-12);
            assert_eq!(h.front, ray.direction.dot(h.normal) < 0.0);
            assert!(
                shapes[h.object as usize].bounds().contains(h.point)
                    || !shapes[h.object as usize].bounds().is_finite()
            );
            // any_hit agrees with closest_hit, and a limit before the hit finds nothing.
            assert!(any_hit(&shapes, &ray, 0.0, h.t * 1.0001, &mut counts));
            assert!(!any_hit(&shapes, &ray, 0.0, h.t * 0.9999, &mut counts));
        }
    }
    assert!(kinds_hit.iter().all(|&k| k > 0), "{kinds_hit:?}");
    assert!(counts.sphere > 0 && counts.triangle > 0 && counts.patch > 0 && counts.quadric > 0);
}

#[test]
fn bounds_contain_every_hit() {
    let mut rng = Rng::new(42);
    for s in every_kind() {
        let b = s.bounds();
        for _ in 0..500 {
            let o = DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) * 14.0 - 7.0;
            let ray = Ray64::new(
                o,
                -o + DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()),
            )
            .unwrap();
            if let Some(h) = s.intersect(&ray, 0.0, f64::INFINITY) {
                let pad = DVec3::splat(1e-9);
                let grown = Aabb {
                    min: b.min - pad,
                    max: b.max + pad,
                };
                assert!(grown.contains(h.point), "{s:?}: {} outside {b:?}", h.point);
            }
        }
    }
}

#[test]
fn offset_origins_avoid_self_intersection_at_large_coordinates() {
    let mut rng = Rng::new(43);
    for scale in [1.0, 1e6, 1e12] {
        let c = DVec3::new(0.3, -0.7, 0.2) * scale;
        let r = 0.01 * scale + 1.0;
        let sphere = Sphere::new(c, r).unwrap();
        let (mut self_hits_without, mut checked) = (0, 0);
        for _ in 0..2000 {
            let o = c + DVec3::new(rng.next_f64() - 0.5, rng.next_f64() - 0.5, 1.0) * (5.0 * r);
            let target = c + DVec3::new(
                rng.next_f64() - 0.5,
                rng.next_f64() - 0.5,
                rng.next_f64() - 0.5,
            ) * r;
            let ray = Ray64::new(o, target - o).unwrap();
            let Some(h) = sphere.intersect(&ray, 0.0, f64::INFINITY) else {
                continue;
            };
            checked += 1;
            let u = ray.direction.normalize();
            let reflected = u - 2.0 * u.dot(h.normal) * h.normal;
            // The reflected ray leaves a convex sphere: it must hit nothing.
            let from = offset_origin(h.point, h.normal, reflected);
            let again = Ray64::new(from, reflected).unwrap();
            assert!(
                sphere.intersect(&again, 0.0, f64::INFINITY).is_none(),
                "{scale}: self-hit"
            );
            // A ray continuing into the sphere must reach the far side, a chord away.
            let into = offset_origin(h.point, h.normal, u);
            let through = sphere
                .intersect(&Ray64::new(into, u).unwrap(), 0.0, f64::INFINITY)
                .unwrap();
            let chord = 2.0 * r * (-u.dot(h.normal));
            assert!(
                (through.t - chord).abs() <= 1e-6 * r,
                "{scale}: {} vs {chord}",
                through.t
            );
            // Without the offset the reflected ray re-hits its own surface now and then.
            let raw = Ray64::new(h.point, reflected).unwrap();
            self_hits_without += sphere.intersect(&raw, 0.0, f64::INFINITY).is_some() as usize;
        }
        assert!(checked > 1000, "{checked}");
        println!("scale {scale:e}: {self_hits_without} self-hits of {checked} without the offset");
        assert!(
            self_hits_without > 0,
            "scale {scale}: the offset should be needed"
        );
    }
}

#[test]
fn offset_in_f32_and_for_flat_surfaces() {
    // f32 at 10⁴: the sphere's roots in f32 from an offset origin never return to the surface.
    let mut rng = Rng::new(44);
    let c = Vec3::new(1e4, -2e4, 3e4);
    let r = 50.0f32;
    for _ in 0..2000 {
        let n = Vec3::new(
            rng.next_f32() - 0.5,
            rng.next_f32() - 0.5,
            rng.next_f32() - 0.5,
        )
        .normalize();
        if n.z.abs() < 0.1 {
            continue;
        }
        let p = c + n * r;
        let away =
            (n + Vec3::new(rng.next_f32() - 0.5, rng.next_f32() - 0.5, 0.0) * 0.5).normalize();
        if away.dot(n) <= 0.05 {
            continue;
        }
        let from = offset_origin(p, n, away);
        let ray = Ray::new(from, away).unwrap();
        let t = roots(c, r, &ray, Method::Stable).t.unwrap_or([-1.0, -1.0]);
        assert!(t[1] <= 0.0, "self-hit at {t:?}");
    }
    // A plane and a triangle mesh far from the origin: a reflected ray from the offset origin
    // never hits the surface it left.
    let plane =
        Plane::from_point_normal(DVec3::new(0.0, 0.0, 1e9), DVec3::new(0.1, 0.2, 1.0)).unwrap();
    let mesh = TriangleMesh::from_flat(
        &[
            1e9,
            1e9,
            1e9,
            1e9 + 1e3,
            1e9,
            1e9 + 7.0,
            1e9,
            1e9 + 1e3,
            1e9 - 3.0,
        ],
        &[0, 1, 2],
    )
    .unwrap();
    let shapes = [Shape::Plane(plane), Shape::Mesh(mesh)];
    for s in &shapes {
        let aim = match s {
            Shape::Plane(_) => DVec3::new(0.0, 0.0, 1e9),
            _ => DVec3::new(1e9 + 300.0, 1e9 + 300.0, 1e9),
        };
        for _ in 0..2000 {
            let o = aim + DVec3::new(rng.next_f64() - 0.5, rng.next_f64() - 0.5, 1.0) * 500.0;
            let target = aim + DVec3::new(rng.next_f64(), rng.next_f64(), 0.0) * 100.0;
            let ray = Ray64::new(o, target - o).unwrap();
            let Some(h) = s.intersect(&ray, 0.0, f64::INFINITY) else {
                continue;
            };
            let u = ray.direction;
            let reflected = u - 2.0 * u.dot(h.normal) * h.normal;
            let again = Ray64::new(offset_origin(h.point, h.normal, reflected), reflected).unwrap();
            assert!(s.intersect(&again, 0.0, f64::INFINITY).is_none());
        }
    }
}
