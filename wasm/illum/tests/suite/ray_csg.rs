//! CSG by ray intervals against point-membership classification: the tree's `contains` (the
//! set operations applied to single points, no intervals) sampled densely along each ray, its
//! transitions bisected; normals against which side of the surface is inside; coincident
//! surfaces by exact construction; the work saved by bounds and short circuits by counting.

use glam::DVec3;
use illum::ray::counts::Counts;
use illum::ray::{Aabb, Csg, Intersect, Op, Quadric, Ray64, Solid, Sphere};
use illum::sample::Rng;

fn sphere(c: DVec3, r: f64) -> Csg {
    Csg::leaf(Solid::Sphere(Sphere::new(c, r).unwrap()))
}

fn cube(min: DVec3, max: DVec3) -> Csg {
    Csg::leaf(Solid::Box(Aabb::new(min, max).unwrap()))
}

fn random_leaf(rng: &mut Rng) -> Csg {
    let c = DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) * 2.0 - 1.0;
    let s = 0.4 + rng.next_f64();
    match rng.below(4) {
        0 => sphere(c, s),
        1 => cube(
            c - DVec3::splat(s * 0.8),
            c + DVec3::new(s, 0.7 * s, 1.1 * s),
        ),
        2 => {
            // A capped cylinder: the infinite quadric bounded by its clip box.
            let q = Quadric::cylinder(c, 0.6 * s)
                .unwrap()
                .clipped(Aabb::new(c - DVec3::splat(s), c + DVec3::splat(s)).unwrap());
            Csg::leaf(Solid::Quadric(q))
        }
        _ => Csg::leaf(Solid::Quadric(
            Quadric::ellipsoid(c, DVec3::new(s, 0.6 * s, 0.9 * s)).unwrap(),
        )),
    }
}

fn random_tree(rng: &mut Rng, depth: u32) -> Csg {
    if depth == 0 {
        return random_leaf(rng);
    }
    let (a, b) = (random_tree(rng, depth - 1), random_tree(rng, depth - 1));
    match rng.below(3) {
        0 => Csg::union(a, b),
        1 => Csg::intersection(a, b),
        _ => Csg::difference(a, b),
    }
}

/// The first `t` in (0, t_max) where membership changes, by `n` samples and bisection.
fn first_transition(csg: &Csg, ray: &Ray64, t_max: f64, n: usize) -> Option<f64> {
    let inside = |t: f64| csg.contains(ray.at(t));
    let h = t_max / n as f64;
    let start = inside(1e-9);
    for k in 1..=n {
        let t = k as f64 * h;
        if inside(t) != start {
            let (mut lo, mut hi) = (t - h, t);
            for _ in 0..100 {
                let mid = 0.5 * (lo + hi);
                if mid <= lo || mid >= hi {
                    break;
                }
                if inside(mid) == start {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            return Some(0.5 * (lo + hi));
        }
    }
    None
}

#[test]
fn random_trees_agree_with_point_classification() {
    let mut rng = Rng::new(31);
    let (mut compared, mut slivers) = (0, 0);
    for _ in 0..60 {
        let csg = random_tree(&mut rng, 2);
        for _ in 0..100 {
            let o = DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) * 8.0 - 4.0;
            let target = DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) * 2.0 - 1.0;
            let ray = Ray64::new(o, target - o).unwrap();
            let t_max = 3.0;
            let reference = first_transition(&csg, &ray, t_max, 6000);
            let hit = csg.intersect(&ray, 0.0, t_max);
            let step = t_max / 6000.0;
            if let Some(h) = hit {
                // A real boundary: membership differs just before and just after it …
                let e = 1e-9;
                let (before, after) =
                    (csg.contains(ray.at(h.t - e)), csg.contains(ray.at(h.t + e)));
                assert_ne!(before, after, "not a boundary at t = {}", h.t);
                // … entered through the front, left through the back, and the normal points
                // from inside to outside.
                assert_eq!(h.front, after, "front {} at t = {}", h.front, h.t);
                let d = 1e-7;
                assert!(
                    csg.contains(h.point - h.normal * d) && !csg.contains(h.point + h.normal * d)
                );
            }
            match (reference, hit) {
                (Some(tr), Some(h)) if (h.t - tr).abs() <= 1e-9 => compared += 1,
                (Some(tr), Some(h)) if h.t < tr => {
                    // Sampling stepped over a sliver thinner than its step.
                    assert!(tr - h.t < 2.0 * step, "{} vs {tr}", h.t);
                    slivers += 1;
                }
                (None, Some(_)) => slivers += 1,
                (None, None) => {}
                (r, h) => panic!("classification {r:?} vs interval hit {h:?}"),
            }
        }
    }
    assert!(compared > 1500, "{compared}");
    assert!(slivers * 100 < compared, "{slivers} slivers");
}

#[test]
fn coincident_surfaces_follow_the_regularised_rule() {
    let x = DVec3::X;
    let from_left = Ray64::new(DVec3::new(-1.0, 0.5, 0.5), x).unwrap();
    let from_right = Ray64::new(DVec3::new(3.0, 0.5, 0.5), -x).unwrap();
    let a = || cube(DVec3::ZERO, DVec3::new(2.0, 1.0, 1.0));
    let b = || cube(DVec3::new(1.0, 0.0, 0.0), DVec3::new(2.0, 1.0, 1.0));
    // A − B where B shares A's right face: [0, 1]. From the left, the exit at x = 1 is B's
    // entry face turned inside out (normal +x, leaf 1).
    let d = Csg::difference(a(), b());
    let spans = d.spans(&from_left, 0.0, f64::INFINITY, &mut Counts::default());
    assert_eq!(spans.len(), 1);
    assert_eq!((spans[0].t_in(), spans[0].t_out()), (1.0, 2.0));
    let exit = spans[0].exit.unwrap();
    assert_eq!((exit.normal, exit.leaf), (x, 1));
    // From the right, A and B start together at x = 2 (no skin is left there): the first
    // surface is x = 1, B's exit face turned around, normal +x facing the ray.
    let h = d.intersect(&from_right, 0.0, f64::INFINITY).unwrap();
    assert_eq!((h.t, h.normal, h.primitive, h.front), (2.0, x, 1, true));
    // A ∪ A and A ∩ A are A, reported on the left operand; A − A is empty.
    let s = || sphere(DVec3::new(1.0, 0.5, 0.5), 0.4);
    for op in [Op::Union, Op::Intersection] {
        let h = Csg::node(op, s(), s())
            .intersect(&from_left, 0.0, f64::INFINITY)
            .unwrap();
        assert_eq!((h.t, h.primitive), (1.6, 0));
    }
    assert!(Csg::difference(s(), s())
        .intersect(&from_left, 0.0, f64::INFINITY)
        .is_none());
    // Boxes touching along x = 1: their intersection is the face alone, i.e. empty.
    let left = || cube(DVec3::ZERO, DVec3::ONE);
    let right = || cube(DVec3::new(1.0, 0.0, 0.0), DVec3::new(2.0, 1.0, 1.0));
    assert!(Csg::intersection(left(), right())
        .intersect(&from_left, 0.0, f64::INFINITY)
        .is_none());
    // … and their union has no inner face: from inside at x = 0.5 the ray leaves at x = 2.
    let inside = Ray64::new(DVec3::new(0.5, 0.5, 0.5), x).unwrap();
    let h = Csg::union(left(), right())
        .intersect(&inside, 0.0, f64::INFINITY)
        .unwrap();
    assert_eq!((h.t, h.primitive, h.front), (1.5, 1, false));
}

#[test]
fn subtracted_parts_have_flipped_normals() {
    // A ball with a spherical bite taken out of its +x side; a ray along −x into the bite
    // meets the bite's surface first, whose normal must point out of the result — towards the
    // bite's centre, the opposite of the bite sphere's own outward normal.
    let bite_c = DVec3::new(1.0, 0.0, 0.0);
    let d = Csg::difference(sphere(DVec3::ZERO, 1.0), sphere(bite_c, 0.5));
    let ray = Ray64::new(DVec3::new(3.0, 0.1, 0.0), -DVec3::X).unwrap();
    let h = d.intersect(&ray, 0.0, f64::INFINITY).unwrap();
    assert_eq!(h.primitive, 1);
    // The bite's far wall: x = 1 − √(0.25 − 0.01).
    assert!((h.point.x - (1.0 - 0.24f64.sqrt())).abs() < 1e-12);
    assert!(h.normal.dot(bite_c - h.point) > 0.0);
    assert!(h.front);
    // A difference of a difference flips twice: (A − (B − C)) keeps C's own normals.
    let nested = Csg::difference(
        cube(DVec3::splat(-1.0), DVec3::splat(1.0)),
        Csg::difference(
            cube(DVec3::new(0.0, -2.0, -2.0), DVec3::splat(2.0)),
            sphere(DVec3::new(0.0, 0.0, 0.0), 0.5),
        ),
    );
    // From +x the ray meets the leftover sphere cap inside the carved half: C's normal (+x).
    let h = nested.intersect(&ray, 0.0, f64::INFINITY).unwrap();
    assert_eq!(h.primitive, 2);
    let want = DVec3::new(0.24f64.sqrt(), 0.1, 0.0) / 0.5;
    assert!((h.normal - want).length() < 1e-12, "{}", h.normal);
    assert!(h.front);
}

#[test]
fn bounds_and_short_circuits_save_work() {
    // Two disjoint spheres: their intersection is empty, so its bounds are empty and every
    // ray is rejected before any leaf is tested.
    let apart = Csg::intersection(sphere(DVec3::ZERO, 1.0), sphere(DVec3::X * 5.0, 1.0));
    assert!(apart.bounds().is_empty());
    let mut counts = Counts::default();
    let mut rng = Rng::new(32);
    for _ in 0..100 {
        let o = DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) * 10.0 - 5.0;
        let ray = Ray64::new(o, -o).unwrap();
        assert!(apart
            .intersect_counted(&ray, 0.0, f64::INFINITY, &mut counts)
            .is_none());
    }
    assert_eq!(
        (counts.saved_by_bounding_box, counts.sphere, counts.csg_node),
        (100, 0, 0)
    );
    // A difference whose left side the ray misses never evaluates its right side.
    let d = Csg::difference(sphere(DVec3::ZERO, 1.0), sphere(DVec3::X * 0.5, 2.0));
    let mut counts = Counts::default();
    // Inside the node's box (the left sphere's), outside the sphere itself.
    let miss_left = Ray64::new(DVec3::new(-5.0, 0.95, 0.95), DVec3::X).unwrap();
    assert!(d
        .intersect_counted(&miss_left, 0.0, f64::INFINITY, &mut counts)
        .is_none());
    assert_eq!((counts.sphere, counts.saved_by_csg_short_circuit), (1, 1));
    assert!(!counts.skipped().is_empty());
}
