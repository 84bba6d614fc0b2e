//! General quadrics against independent references: the first sign change of `Q(P_0 + t·u)`
//! found by dense sampling and bisection (no quadratic formula), closed forms for the linear
//! cases (rays along a cylinder's axis, a paraboloid's axis, a cone's generator), normals against
//! the gradient by central differences, and the exact bounding box of an ellipsoid against
//! points of its parametrisation.

use glam::{DAffine3, DMat3, DVec3};
use illum::ray::{Aabb, Quadric, Ray64};
use illum::sample::Rng;

/// The first `t` in (0, t_max) where `Q` changes sign along the ray, by sampling `n` steps and
/// bisecting the first bracket to the last bit.
fn first_sign_change(q: &Quadric, ray: &Ray64, t_max: f64, n: usize) -> Option<f64> {
    let f = |t: f64| q.value(ray.at(t));
    let h = t_max / n as f64;
    let mut prev = f(1e-9);
    for k in 1..=n {
        let t = k as f64 * h;
        let cur = f(t);
        if (prev < 0.0) != (cur < 0.0) {
            let (mut lo, mut hi) = (t - h, t);
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if mid <= lo || mid >= hi {
                    break;
                }
                if (f(mid) < 0.0) == (prev < 0.0) {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            return Some(0.5 * (lo + hi));
        }
        prev = cur;
    }
    None
}

fn random_unit(rng: &mut Rng) -> DVec3 {
    loop {
        let v = DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) * 2.0 - 1.0;
        if v.length_squared() > 0.01 && v.length_squared() <= 1.0 {
            return v.normalize();
        }
    }
}

fn rotation(rng: &mut Rng) -> DAffine3 {
    DAffine3::from_mat3_translation(
        DMat3::from_axis_angle(random_unit(rng), 6.0 * rng.next_f64()),
        DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) - 0.5,
    )
}

fn quadrics(rng: &mut Rng) -> Vec<(&'static str, Quadric)> {
    let c = DVec3::new(0.2, -0.1, 0.3);
    let mut v = vec![
        (
            "ellipsoid",
            Quadric::ellipsoid(c, DVec3::new(1.0, 2.0, 0.5)).unwrap(),
        ),
        ("cylinder", Quadric::cylinder(c, 1.2).unwrap()),
        ("cone", Quadric::cone(c, 0.7).unwrap()),
        ("paraboloid", Quadric::paraboloid(c, 1.5).unwrap()),
        (
            "hyperboloid1",
            Quadric::hyperboloid_one_sheet(c, DVec3::new(1.0, 1.5, 0.8)).unwrap(),
        ),
        (
            "hyperboloid2",
            Quadric::hyperboloid_two_sheets(c, DVec3::new(1.0, 1.5, 0.8)).unwrap(),
        ),
    ];
    let m = rotation(rng);
    let turned: Vec<(&'static str, Quadric)> = v
        .iter()
        .map(|(n, q)| (*n, q.transformed(m).unwrap()))
        .collect();
    v.extend(turned);
    v
}

#[test]
fn first_hits_match_the_sign_change_of_q_along_the_ray() {
    let mut rng = Rng::new(21);
    for (name, q) in quadrics(&mut rng) {
        let mut agreed = 0;
        for _ in 0..300 {
            let origin = random_unit(&mut rng) * (1.0 + 4.0 * rng.next_f64());
            let dir = (random_unit(&mut rng) * 0.8 - origin * 0.3) * (0.5 + rng.next_f64());
            let ray = Ray64::new(origin, dir).unwrap();
            let t_max = 10.0 / dir.length();
            let reference = first_sign_change(&q, &ray, t_max, 20_000);
            let hit = q.intersect(&ray, 0.0, t_max);
            let tangent = |t: f64| {
                let g = q.gradient(ray.at(t));
                g.dot(dir).abs() <= 2e-2 * g.length() * dir.length()
            };
            match (reference, hit) {
                (Some(tr), Some(h)) => {
                    if (h.t - tr).abs() <= 1e-9 * (1.0 + tr) {
                        agreed += 1;
                    } else {
                        // Only a touching root that sampling stepped over may come first.
                        assert!(h.t < tr && tangent(h.t), "{name}: {} vs {tr}", h.t);
                    }
                }
                (None, Some(h)) => assert!(tangent(h.t), "{name}: hit at {} unseen", h.t),
                (Some(tr), None) => panic!("{name}: missed the crossing at {tr}"),
                (None, None) => {}
            }
            if let Some(h) = hit {
                // On the surface (relative to the size of Q's terms there) …
                let p = h.point;
                let scale = q.gradient(p).length() * (1.0 + p.length());
                assert!(
                    q.value(p).abs() <= 1e-12 * scale,
                    "{name}: Q = {}",
                    q.value(p)
                );
                // … with the normal along ∇Q by central differences, pointing out of Q ≤ 0.
                let e = 1e-6;
                let fd = DVec3::new(
                    q.value(p + DVec3::X * e) - q.value(p - DVec3::X * e),
                    q.value(p + DVec3::Y * e) - q.value(p - DVec3::Y * e),
                    q.value(p + DVec3::Z * e) - q.value(p - DVec3::Z * e),
                ) / (2.0 * e);
                if fd.length() > 1e-3 {
                    assert!((fd.normalize() - h.normal).length() < 1e-6, "{name}");
                }
                assert_eq!(h.front, dir.dot(h.normal) < 0.0);
            }
        }
        assert!(agreed > 30, "{name}: only {agreed} hits compared");
    }
}

#[test]
fn linear_cases_when_the_quadratic_coefficient_vanishes() {
    // A ray along the cylinder's axis: a = b = 0 exactly. Inside: no surface hit, the whole
    // line is inside the solid; outside: nothing.
    let cyl = Quadric::cylinder(DVec3::ZERO, 2.0).unwrap();
    let inside = Ray64::new(DVec3::new(1.0, 0.0, -5.0), DVec3::Z).unwrap();
    assert_eq!(cyl.ray_coefficients(&inside), (0.0, 0.0, -3.0));
    assert!(cyl
        .intersect(&inside, f64::NEG_INFINITY, f64::INFINITY)
        .is_none());
    assert_eq!(
        cyl.intervals(&inside),
        vec![[f64::NEG_INFINITY, f64::INFINITY]]
    );
    let outside = Ray64::new(DVec3::new(3.0, 0.0, -5.0), DVec3::Z).unwrap();
    assert!(cyl.intervals(&outside).is_empty());
    // On the surface itself: Q ≡ 0 along the line, boundary only — no hit, no interval.
    let on = Ray64::new(DVec3::new(2.0, 0.0, -5.0), DVec3::Z).unwrap();
    assert!(cyl
        .intersect(&on, f64::NEG_INFINITY, f64::INFINITY)
        .is_none());
    assert!(cyl.intervals(&on).is_empty());
    // Down the axis of the paraboloid x² + y² = 2z from (1, 1, 10): one root, z = (1 + 1)/2.
    let par = Quadric::paraboloid(DVec3::ZERO, 2.0).unwrap();
    let down = Ray64::new(DVec3::new(1.0, 1.0, 10.0), DVec3::new(0.0, 0.0, -0.5)).unwrap();
    let h = par.intersect(&down, 0.0, f64::INFINITY).unwrap();
    assert_eq!(h.t, 18.0);
    assert_eq!(h.point, DVec3::new(1.0, 1.0, 1.0));
    // Inside the bowl is z ≥ (x² + y²)/2: the ray starts inside it and leaves at t = 18, so the
    // solid is the half-line (−∞, 18] and the hit is seen from the back.
    assert_eq!(par.intervals(&down), vec![[f64::NEG_INFINITY, 18.0]]);
    assert!(!h.front);
    // Along a generator of the cone x² + y² = z² from (1, 0, 0) towards (−1, 0, 1):
    // (1 − t)² − t² = 1 − 2t, the root t = ½ at (½, 0, ½).
    let cone = Quadric::cone(DVec3::ZERO, 1.0).unwrap();
    let gen = Ray64::new(DVec3::X, DVec3::new(-1.0, 0.0, 1.0)).unwrap();
    let h = cone.intersect(&gen, 0.0, f64::INFINITY).unwrap();
    assert_eq!(h.t, 0.5);
    // Parallel to a generator but never meeting the cone: x² + 1 = z² with x = z.
    let par_gen = Ray64::new(DVec3::Y, DVec3::new(1.0, 0.0, 1.0)).unwrap();
    assert!(cone
        .intersect(&par_gen, f64::NEG_INFINITY, f64::INFINITY)
        .is_none());
    // Through the apex, where ∇Q = 0: the hit still has a finite unit normal (against the ray).
    let apex = Ray64::new(DVec3::new(0.0, 0.0, -1.0), DVec3::new(0.0, 0.3, 1.0)).unwrap();
    let h = cone.intersect(&apex, 0.0, f64::INFINITY).unwrap();
    assert!((h.normal.length() - 1.0).abs() < 1e-15);
}

#[test]
fn constructor_shapes_by_closed_form() {
    // Horizontal ray through the waist of the one-sheet hyperboloid: x = ±a at z = 0; along its
    // axis it stays inside and meets nothing.
    let h1 = Quadric::hyperboloid_one_sheet(DVec3::ZERO, DVec3::new(1.5, 1.0, 2.0)).unwrap();
    let across = Ray64::new(DVec3::new(-5.0, 0.0, 0.0), DVec3::X).unwrap();
    let t = h1.intersect(&across, 0.0, f64::INFINITY).unwrap().t;
    assert!((t - 3.5).abs() <= 4.0 * f64::EPSILON * 3.5, "{t}"); // 1/a² = 1/2.25 is rounded
    let axis = Ray64::new(DVec3::new(0.0, 0.0, -5.0), DVec3::Z).unwrap();
    assert!(h1.intersect(&axis, 0.0, f64::INFINITY).is_none());
    // Along the axis of the two-sheet hyperboloid: z = ±c, and between the sheets is outside.
    let h2 = Quadric::hyperboloid_two_sheets(DVec3::ZERO, DVec3::new(1.5, 1.0, 2.0)).unwrap();
    assert_eq!(h2.intersect(&axis, 0.0, f64::INFINITY).unwrap().t, 3.0);
    assert_eq!(
        h2.intervals(&axis),
        vec![[f64::NEG_INFINITY, 3.0], [7.0, f64::INFINITY]]
    );
    // Ellipsoid: the x axis meets it at ±a.
    let e = Quadric::ellipsoid(DVec3::new(1.0, 0.0, 0.0), DVec3::new(2.0, 3.0, 4.0)).unwrap();
    assert_eq!(e.intervals(&across), vec![[4.0, 8.0]]);
    // A clipped cylinder: only the part with 0 ≤ z ≤ 1 is surface.
    let clipped = Quadric::cylinder(DVec3::ZERO, 1.0)
        .unwrap()
        .clipped(Aabb::new(DVec3::new(-2.0, -2.0, 0.0), DVec3::new(2.0, 2.0, 1.0)).unwrap());
    let low = Ray64::new(DVec3::new(-5.0, 0.0, 0.5), DVec3::X).unwrap();
    assert_eq!(clipped.intersect(&low, 0.0, f64::INFINITY).unwrap().t, 4.0);
    let high = Ray64::new(DVec3::new(-5.0, 0.0, 1.5), DVec3::X).unwrap();
    assert!(clipped.intersect(&high, 0.0, f64::INFINITY).is_none());
    // Slanted down into the tube through its top opening: misses the outside, hits the inside.
    let into = Ray64::new(DVec3::new(0.0, 0.0, 2.0), DVec3::new(1.0, 0.0, -2.0)).unwrap();
    let h = clipped.intersect(&into, 0.0, f64::INFINITY).unwrap();
    assert_eq!((h.t, h.front), (1.0, false));
    assert_eq!(clipped.bounds(), clipped.clip.unwrap());
}

#[test]
fn ellipsoid_bounds_are_tight_and_contain_the_surface() {
    let mut rng = Rng::new(22);
    for _ in 0..20 {
        let radii = DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) * 3.0 + 0.1;
        let m = rotation(&mut rng);
        let q = Quadric::ellipsoid(DVec3::ZERO, radii)
            .unwrap()
            .transformed(m)
            .unwrap();
        let b = q.bounds();
        // The extent along each world axis of the image of the unit sphere under M·diag(r):
        // the norm of the matrix row.
        let mr = m.matrix3 * DMat3::from_diagonal(radii);
        for axis in 0..3 {
            let half = mr.row(axis).length();
            let c = m.translation[axis];
            assert!((b.min[axis] - (c - half)).abs() < 1e-9, "{b:?}");
            assert!((b.max[axis] - (c + half)).abs() < 1e-9, "{b:?}");
        }
        for _ in 0..200 {
            let p = m.transform_point3(random_unit(&mut rng) * radii);
            assert!(b.contains(p));
        }
    }
    assert_eq!(
        Quadric::paraboloid(DVec3::ZERO, 1.0).unwrap().bounds(),
        Aabb::EVERYTHING
    );
}

#[test]
fn bad_parameters_are_named() {
    let e = |r: Result<Quadric, illum::Error>| r.unwrap_err().to_string();
    assert!(e(Quadric::cylinder(DVec3::ZERO, -1.0)).starts_with("radius"));
    assert!(e(Quadric::cone(DVec3::ZERO, f64::NAN)).starts_with("slope"));
    assert!(e(Quadric::paraboloid(DVec3::ZERO, 0.0)).starts_with("a:"));
    assert!(e(Quadric::ellipsoid(DVec3::NAN, DVec3::ONE)).starts_with("center"));
    let q = Quadric::cylinder(DVec3::ZERO, 1.0).unwrap();
    assert!(
        e(q.transformed(DAffine3::from_scale(DVec3::new(1.0, 0.0, 1.0)))).starts_with("transform")
    );
    assert!(e(Quadric::from_matrix([[f64::INFINITY; 4]; 4])).starts_with("q"));
}
