//! Polygons and polyhedra (slides 59–61) against independent references: the winding number by
//! summing the angles the edges subtend, the ray-plane point by Cramer's rule in the polygon's
//! own frame, the slab test for a cube, brute force over faces for the bounding-sphere and
//! front-face savings, and segment intersection for the traced crossings.

use glam::{DMat3, DVec2, DVec3};
use illum::ray::counts::Counts;
use illum::ray::polygon::{inside_outside, Step};
use illum::ray::{Aabb, FaceSelection, FillRule, Intersect, Polygon, Polyhedron, Ray64};
use illum::sample::Rng;

/// The winding number of the closed polyline around `p`: the sum of the signed angles the
/// edges subtend at `p`, over 2π.
fn winding_by_angles(pts: &[DVec2], p: DVec2) -> i32 {
    let mut total = 0.0;
    for i in 0..pts.len() {
        let (a, b) = (pts[i] - p, pts[(i + 1) % pts.len()] - p);
        total += a.perp_dot(b).atan2(a.dot(b));
    }
    (total / std::f64::consts::TAU).round() as i32
}

/// Distance from `p` to the polygon's boundary.
fn boundary_distance(pts: &[DVec2], p: DVec2) -> f64 {
    (0..pts.len())
        .map(|i| {
            let (a, b) = (pts[i], pts[(i + 1) % pts.len()]);
            let t = ((p - a).dot(b - a) / (b - a).length_squared()).clamp(0.0, 1.0);
            p.distance(a + (b - a) * t)
        })
        .fold(f64::INFINITY, f64::min)
}

fn shapes() -> Vec<(&'static str, Vec<DVec2>)> {
    let v = |pts: &[(f64, f64)]| {
        pts.iter()
            .map(|&(x, y)| DVec2::new(x, y))
            .collect::<Vec<_>>()
    };
    let star: Vec<DVec2> = (0..10)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / 10.0;
            let r = if k % 2 == 0 { 1.0 } else { 0.4 };
            DVec2::new(r * a.cos(), r * a.sin())
        })
        .collect();
    let pentagram: Vec<DVec2> = (0..5)
        .map(|k| {
            let a = std::f64::consts::TAU * (2 * k) as f64 / 5.0;
            DVec2::new(a.cos(), a.sin())
        })
        .collect();
    vec![
        ("triangle", v(&[(0.0, 0.0), (1.0, 0.1), (0.3, 0.9)])),
        (
            "u",
            v(&[
                (0.0, 0.0),
                (3.0, 0.0),
                (3.0, 3.0),
                (2.0, 3.0),
                (2.0, 1.0),
                (1.0, 1.0),
                (1.0, 3.0),
                (0.0, 3.0),
            ]),
        ),
        ("star", star),
        (
            "comb",
            v(&[
                (0.0, 0.0),
                (5.0, 0.0),
                (5.0, 2.0),
                (4.0, 0.5),
                (3.0, 2.0),
                (2.0, 0.5),
                (1.0, 2.0),
                (0.0, 2.0),
            ]),
        ),
        ("pentagram", pentagram),
    ]
}

#[test]
fn inside_outside_matches_the_winding_number_by_angles() {
    let mut rng = Rng::new(11);
    for (name, pts) in shapes() {
        let (lo, hi) = pts
            .iter()
            .fold((pts[0], pts[0]), |(l, h), p| (l.min(*p), h.max(*p)));
        let (mut inside_count, mut differ) = (0, 0);
        for _ in 0..5000 {
            let p = lo - DVec2::splat(0.2)
                + (hi - lo + DVec2::splat(0.4)) * DVec2::new(rng.next_f64(), rng.next_f64());
            if boundary_distance(&pts, p) < 1e-9 {
                continue;
            }
            let w = winding_by_angles(&pts, p);
            let even_odd = inside_outside(&pts, p, FillRule::EvenOdd, None);
            let non_zero = inside_outside(&pts, p, FillRule::NonZero, None);
            assert_eq!(even_odd, w % 2 != 0, "{name} at {p}: winding {w}");
            assert_eq!(non_zero, w != 0, "{name} at {p}: winding {w}");
            inside_count += even_odd as usize;
            differ += (even_odd != non_zero) as usize;
        }
        assert!(inside_count > 500, "{name}: {inside_count}");
        // Only the self-intersecting pentagram has a region of winding 2 (its centre), where
        // the two rules disagree.
        assert_eq!(differ > 0, name == "pentagram", "{name}: {differ}");
    }
}

#[test]
fn points_on_shared_edges_and_vertices_belong_to_exactly_one_polygon() {
    // A partition of [−2, 2]² into polygons that share slanted edges and a centre vertex,
    // each counter-clockwise. Points on the shared edges are exact dyadic values.
    let v = |pts: &[(f64, f64)]| {
        pts.iter()
            .map(|&(x, y)| DVec2::new(x, y))
            .collect::<Vec<_>>()
    };
    let parts = [
        v(&[(0.0, 0.0), (2.0, 1.0), (2.0, 2.0), (-2.0, 2.0), (-2.0, 0.5)]),
        v(&[(0.0, 0.0), (-2.0, 0.5), (-2.0, -2.0), (0.5, -2.0)]),
        v(&[(0.0, 0.0), (0.5, -2.0), (2.0, -2.0), (2.0, 1.0)]),
    ];
    let mut points = vec![DVec2::ZERO];
    for k in 1..64 {
        let s = k as f64 / 64.0;
        points.push(DVec2::new(2.0, 1.0) * s);
        points.push(DVec2::new(-2.0, 0.5) * s);
        points.push(DVec2::new(0.5, -2.0) * s);
    }
    // Interior points too, for good measure.
    let mut rng = Rng::new(12);
    for _ in 0..500 {
        points.push(DVec2::new(
            rng.next_f64() * 3.9 - 1.95,
            rng.next_f64() * 3.9 - 1.95,
        ));
    }
    for p in points {
        let n = parts
            .iter()
            .filter(|poly| inside_outside(poly, p, FillRule::EvenOdd, None))
            .count();
        assert_eq!(n, 1, "{p}");
    }
}

/// A polygon carried into 3D by the rotation `m` and the offset `o`.
fn placed(pts: &[DVec2], m: DMat3, o: DVec3) -> Polygon {
    let v = pts
        .iter()
        .map(|p| o + m * DVec3::new(p.x, p.y, 0.0))
        .collect();
    Polygon::new(v, FillRule::EvenOdd).unwrap()
}

fn rotation(rng: &mut Rng) -> DMat3 {
    let axis = DVec3::new(
        rng.next_f64() - 0.5,
        rng.next_f64() - 0.5,
        rng.next_f64() - 0.5,
    )
    .normalize();
    DMat3::from_axis_angle(axis, 6.0 * rng.next_f64())
}

#[test]
fn ray_polygon_matches_cramers_rule_in_the_polygons_frame() {
    let mut rng = Rng::new(13);
    let mut hits = 0;
    for (name, pts) in shapes().into_iter().filter(|(n, _)| *n != "pentagram") {
        for _ in 0..20 {
            let m = rotation(&mut rng);
            let o = DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) * 10.0 - 5.0;
            let poly = placed(&pts, m, o);
            let (e1, e2, n) = (m.x_axis, m.y_axis, m.z_axis);
            for _ in 0..200 {
                let origin = o
                    + n * (4.0 * rng.next_f64() - 2.0)
                    + (e1 * rng.next_f64() + e2 * rng.next_f64()) * 3.0;
                let dir = DVec3::new(
                    rng.next_f64() - 0.5,
                    rng.next_f64() - 0.5,
                    rng.next_f64() - 0.5,
                );
                let Ok(ray) = Ray64::new(origin, dir) else {
                    continue;
                };
                // P0 + s·u = o + α·e1 + β·e2, solved for (s, α, β).
                let a = DMat3::from_cols(ray.direction, -e1, -e2);
                let x = a.inverse() * (o - origin);
                let (s, q) = (x.x, DVec2::new(x.y, x.z));
                let got = poly.intersect(&ray, 0.0, f64::INFINITY);
                if a.determinant().abs() < 1e-9 || boundary_distance(&pts, q) < 1e-7 {
                    continue;
                }
                let want = s > 0.0 && winding_by_angles(&pts, q) % 2 != 0;
                assert_eq!(got.is_some(), want, "{name}: s {s}, q {q}");
                if let Some(h) = got {
                    hits += 1;
                    assert!((h.t - s).abs() <= 1e-10 * s.max(1.0), "{} vs {s}", h.t);
                    assert!((h.point - (o + e1 * q.x + e2 * q.y)).length() < 1e-9);
                    // Counter-clockwise from the front: the normal is the frame's +z.
                    assert!((h.normal - n).length() < 1e-12);
                    assert_eq!(h.front, ray.direction.dot(n) < 0.0);
                }
            }
        }
    }
    assert!(hits > 1000, "{hits}");
}

#[test]
fn front_face_selection_and_parallel_rays() {
    let sq = Polygon::new(
        vec![DVec3::ZERO, DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y],
        FillRule::EvenOdd,
    )
    .unwrap();
    let down = Ray64::new(DVec3::new(0.5, 0.5, 1.0), -DVec3::Z).unwrap();
    let up = Ray64::new(DVec3::new(0.5, 0.5, -1.0), DVec3::Z).unwrap();
    let (h, trace) = sq.intersect_traced(&down, 0.0, f64::INFINITY, FaceSelection::FrontOnly);
    assert_eq!(h.unwrap().t, 1.0);
    assert!(matches!(trace.steps[0], Step::FrontFace { n_dot_u, kept: true } if n_dot_u == -1.0));
    let (h, trace) = sq.intersect_traced(&up, 0.0, f64::INFINITY, FaceSelection::FrontOnly);
    assert!(h.is_none());
    assert_eq!(trace.steps.len(), 1, "a back face stops at the selection");
    assert!(
        sq.intersect(&up, 0.0, f64::INFINITY).is_some(),
        "both sides by default"
    );
    // Parallel to the plane, in it or above it: the plane step has no s.
    for z in [0.0, 0.5] {
        let par = Ray64::new(DVec3::new(-1.0, 0.5, z), DVec3::X).unwrap();
        let (h, trace) =
            sq.intersect_traced(&par, f64::NEG_INFINITY, f64::INFINITY, FaceSelection::Both);
        assert!(h.is_none());
        assert!(matches!(trace.steps[0], Step::Plane { s: None, n_dot_u, .. } if n_dot_u == 0.0));
    }
    assert!(Polygon::new(
        vec![DVec3::ZERO, DVec3::X, DVec3::X * 2.0],
        FillRule::EvenOdd
    )
    .is_err());
    let e = Polygon::new(
        vec![DVec3::ZERO, DVec3::X, DVec3::new(1.0, 1.0, 0.5), DVec3::Y],
        FillRule::EvenOdd,
    )
    .unwrap_err();
    assert!(e.to_string().starts_with("vertices["), "{e}");
}

#[test]
fn traced_crossings_are_the_edges_the_test_ray_cuts() {
    // The comb from inside its first tooth: the test ray runs right through every tooth.
    let (_, comb) = shapes().into_iter().find(|(n, _)| *n == "comb").unwrap();
    let mut rng = Rng::new(14);
    for _ in 0..300 {
        let p = DVec2::new(rng.next_f64() * 5.0, rng.next_f64() * 2.0);
        if boundary_distance(&comb, p) < 1e-9 {
            continue;
        }
        let mut steps = Vec::new();
        let inside = inside_outside(&comb, p, FillRule::EvenOdd, Some(&mut steps));
        let Some(Step::Verdict {
            crossed, crossings, ..
        }) = steps.last()
        else {
            panic!()
        };
        // Independently: edges whose segment meets the half-line p + s·(1, 0), s > 0, ordered
        // by s.
        let mut cut: Vec<(f64, usize)> = (0..comb.len())
            .filter_map(|i| {
                let (a, b) = (comb[i], comb[(i + 1) % comb.len()]);
                if (a.y - p.y) * (b.y - p.y) >= 0.0 {
                    return None;
                }
                let x = a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x);
                (x > p.x).then_some((x - p.x, i))
            })
            .collect();
        cut.sort_by(|x, y| x.0.total_cmp(&y.0));
        let want: Vec<usize> = cut.iter().map(|c| c.1).collect();
        assert_eq!(crossed, &want, "{p}");
        assert_eq!(*crossings as usize, want.len());
        assert_eq!(inside, want.len() % 2 == 1);
        assert_eq!(steps.len(), comb.len() + 1);
    }
}

/// An L-shaped prism (concave), faces counter-clockwise from outside.
fn l_prism() -> Polyhedron {
    let base = [
        (0.0, 0.0),
        (2.0, 0.0),
        (2.0, 1.0),
        (1.0, 1.0),
        (1.0, 2.0),
        (0.0, 2.0),
    ];
    let mut v: Vec<DVec3> = base.iter().map(|&(x, y)| DVec3::new(x, y, 0.0)).collect();
    v.extend(base.iter().map(|&(x, y)| DVec3::new(x, y, 1.0)));
    let n = base.len();
    let mut faces = vec![(0..n).rev().collect::<Vec<_>>(), (n..2 * n).collect()];
    for i in 0..n {
        let j = (i + 1) % n;
        faces.push(vec![i, j, j + n, i + n]);
    }
    Polyhedron::new(&v, &faces, FaceSelection::FrontOnly).unwrap()
}

#[test]
fn polyhedra_bounding_sphere_and_front_faces_save_tests_without_changing_hits() {
    let mut rng = Rng::new(15);
    let cube = Polyhedron::cube(DVec3::new(1.0, 2.0, 3.0), 0.5, FaceSelection::FrontOnly).unwrap();
    let bx = Aabb::new(DVec3::new(0.5, 1.5, 2.5), DVec3::new(1.5, 2.5, 3.5)).unwrap();
    for (p, is_cube) in [(cube, true), (l_prism(), false)] {
        let both = Polyhedron {
            selection: FaceSelection::Both,
            ..p.clone()
        };
        let (mut counts_front, mut counts_both) = (Counts::default(), Counts::default());
        let (mut rejected, mut rays) = (0u64, 0u64);
        let c = p.bounding_sphere.center;
        for _ in 0..3000 {
            let dir = DVec3::new(
                rng.next_f64() - 0.5,
                rng.next_f64() - 0.5,
                rng.next_f64() - 0.5,
            );
            let origin = c
                + dir.normalize() * -6.0
                + DVec3::new(
                    rng.next_f64() - 0.5,
                    rng.next_f64() - 0.5,
                    rng.next_f64() - 0.5,
                ) * 4.0;
            let ray = Ray64::new(origin, dir).unwrap();
            rays += 1;
            // The closed form: the line's distance from the centre against the radius (the
            // origins are outside the sphere and the rays head towards it).
            let to_c = c - origin;
            let d_perp = (to_c - dir * (to_c.dot(dir) / dir.length_squared())).length();
            if d_perp > p.bounding_sphere.radius * (1.0 + 1e-9) {
                rejected += 1;
            }
            let f = p.intersect_counted(&ray, 0.0, f64::INFINITY, &mut counts_front);
            let b = both.intersect_counted(&ray, 0.0, f64::INFINITY, &mut counts_both);
            // Brute force: the nearest hit of every face on its own.
            let brute = p
                .faces
                .iter()
                .filter_map(|face| face.intersect(&ray, 0.0, f64::INFINITY))
                .map(|h| h.t)
                .fold(f64::INFINITY, f64::min);
            assert_eq!(
                f.map(|h| h.t),
                b.map(|h| h.t),
                "front-only changed the first hit"
            );
            assert_eq!(f.map_or(f64::INFINITY, |h| h.t), brute);
            if is_cube {
                match (f, bx.intersect(&ray, 0.0, f64::INFINITY)) {
                    (Some(a), Some(b)) => {
                        assert!((a.t - b.t).abs() < 1e-12 * b.t, "{} vs {}", a.t, b.t);
                        assert!((a.normal - b.normal).length() < 1e-12);
                    }
                    (None, None) => {}
                    // Only a ray through an edge of the cube may differ, by rounding.
                    (a, b) => {
                        let q = ray.at(a.or(b).unwrap().t);
                        let on = (0..3)
                            .filter(|&i| {
                                (q[i] - bx.min[i]).abs() < 1e-9 || (q[i] - bx.max[i]).abs() < 1e-9
                            })
                            .count();
                        assert!(on >= 2, "{a:?} vs {b:?}");
                    }
                }
            }
        }
        let faces = p.faces.len() as u64;
        assert_eq!(counts_front.bounding_sphere, rays);
        assert_eq!(counts_front.saved_by_bounding_sphere, rejected * faces);
        assert!(rejected > rays / 10, "{rejected} of {rays}");
        // Every face is either skipped by the selection or solved.
        let tested = (rays - rejected) * faces;
        assert_eq!(
            counts_front.saved_by_front_face + counts_front.plane,
            tested
        );
        assert_eq!(counts_both.plane, tested);
        // A closed polyhedron turns about half its faces away from any ray.
        assert!(counts_front.plane * 10 < tested * 6, "{:?}", counts_front);
    }
}
