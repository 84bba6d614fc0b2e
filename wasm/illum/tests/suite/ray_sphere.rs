//! The naive and the stable ray-sphere intersection (slides 57–58) in f32 and f64 against a
//! double-double reference computed here from the same (rounded) inputs: ~106-bit arithmetic
//! with error-free products, the roots by the textbook formula (fine at that precision).

use glam::{DVec3, Vec3};
use illum::ray::sphere::{roots, Method, SphereRoots};
use illum::ray::{Hit, Ray, Ray32, Ray64, Sphere};
use illum::sample::Rng;

/// A double-double number `hi + lo` (|lo| ≤ ulp(hi)/2).
#[derive(Clone, Copy, Debug)]
struct Dd(f64, f64);

fn two_sum(a: f64, b: f64) -> Dd {
    let s = a + b;
    let bb = s - a;
    Dd(s, (a - (s - bb)) + (b - bb))
}

impl Dd {
    fn from(x: f64) -> Dd {
        Dd(x, 0.0)
    }
    fn add(self, o: Dd) -> Dd {
        let s = two_sum(self.0, o.0);
        let t = two_sum(self.1, o.1);
        let hi = two_sum(s.0, s.1 + t.0);
        two_sum(hi.0, hi.1 + t.1)
    }
    fn neg(self) -> Dd {
        Dd(-self.0, -self.1)
    }
    fn sub(self, o: Dd) -> Dd {
        self.add(o.neg())
    }
    fn mul(self, o: Dd) -> Dd {
        let p = self.0 * o.0;
        let e = self.0.mul_add(o.0, -p);
        two_sum(p, e + (self.0 * o.1 + self.1 * o.0))
    }
    fn div(self, o: Dd) -> Dd {
        let q1 = self.0 / o.0;
        let r = self.sub(o.mul(Dd::from(q1)));
        let q2 = r.0 / o.0;
        let r = r.sub(o.mul(Dd::from(q2)));
        let q3 = r.0 / o.0;
        two_sum(q1, q2).add(Dd::from(q3))
    }
    fn sqrt(self) -> Dd {
        if self.0 <= 0.0 {
            return Dd::from(0.0);
        }
        // One Newton step on x² = self from the f64 root doubles the digits.
        let x = Dd::from(self.0.sqrt());
        x.add(self.sub(x.mul(x)).div(x.mul(Dd::from(2.0))))
    }
    fn f(self) -> f64 {
        self.0 + self.1
    }
}

/// The reference: the discriminant `(b² − a·c)/a` and both roots, in double-double.
fn reference(center: DVec3, radius: f64, o: DVec3, u: DVec3) -> (f64, Option<[f64; 2]>) {
    let dp = [0, 1, 2].map(|i| Dd::from(center[i]).sub(Dd::from(o[i])));
    let ud = [0, 1, 2].map(|i| Dd::from(u[i]));
    let dot = |x: &[Dd; 3], y: &[Dd; 3]| x[0].mul(y[0]).add(x[1].mul(y[1])).add(x[2].mul(y[2]));
    let a = dot(&ud, &ud);
    let b = dot(&ud, &dp);
    let r = Dd::from(radius);
    let c = dot(&dp, &dp).sub(r.mul(r));
    let disc = b.mul(b).sub(a.mul(c));
    let per_length = disc.div(a).f();
    if disc.0 < 0.0 {
        return (per_length, None);
    }
    let root = disc.sqrt();
    let t0 = b.sub(root).div(a).f();
    let t1 = b.add(root).div(a).f();
    (per_length, Some([t0, t1]))
}

fn f32_case(c: DVec3, r: f64, o: DVec3, u: DVec3, m: Method) -> SphereRoots<f32> {
    let ray = Ray::new(o.as_vec3(), u.as_vec3()).unwrap();
    roots(c.as_vec3(), r as f32, &ray, m)
}

/// Rays from the origin towards a unit sphere at distance `dist`, with impact parameters
/// spread over [0, 1.25]·r so about a third miss.
fn far_sphere_rays(dist: f64, n: usize, seed: u64) -> Vec<(DVec3, f64, DVec3, DVec3)> {
    let mut rng = Rng::new(seed);
    let center = DVec3::new(0.3 * dist, -0.5 * dist, 0.8 * dist).normalize() * dist;
    let (e1, e2) = center.normalize().any_orthonormal_pair();
    (0..n)
        .map(|_| {
            let b = 1.25 * rng.next_f64();
            let phi = std::f64::consts::TAU * rng.next_f64();
            let target = center + (e1 * phi.cos() + e2 * phi.sin()) * b;
            (center, 1.0, DVec3::ZERO, target)
        })
        .collect()
}

#[test]
fn f32_unit_sphere_at_distance_1e4_stable_is_right_naive_is_not() {
    // The inputs are rounded to f32 first; the reference works on exactly those values.
    let rays = far_sphere_rays(1e4, 2000, 1);
    let (mut naive_wrong, mut compared) = (0, 0);
    let mut worst_stable = 0.0f64;
    for (c, r, o, u) in rays {
        let (c, o, u) = (
            c.as_vec3().as_dvec3(),
            o.as_vec3().as_dvec3(),
            u.as_vec3().as_dvec3(),
        );
        let (disc, t_ref) = reference(c, r, o, u);
        let stable = f32_case(c, r, o, u, Method::Stable);
        let naive = f32_case(c, r, o, u, Method::Naive);
        // The stable discriminant r² − |ΔP − (u·ΔP)u|² carries an error of a few ulps of
        // |ΔP| = 10⁴ in the foot of the perpendicular (≈ 10⁻³ ≪ r = 1); away from that band
        // hit and miss must agree with the reference.
        if disc.abs() > 0.02 {
            assert_eq!(stable.t.is_some(), t_ref.is_some(), "disc {disc}");
            compared += 1;
            if naive.t.is_some() != t_ref.is_some() {
                naive_wrong += 1;
            }
        }
        if let (Some(t), Some(t_ref)) = (stable.t, t_ref) {
            if disc > 0.05 {
                // u has length 10⁴ here, so t ≈ 1: relative error of a few ε, plus the
                // discriminant's absolute error (≈ 10⁻³) through √Δ: δt ≈ δΔ/(2√Δ)/|u|.
                for k in 0..2 {
                    let err = (t[k] as f64 - t_ref[k]).abs();
                    let bound = 8.0 * f32::EPSILON as f64 * t_ref[k].abs()
                        + 4.0 * f32::EPSILON as f64 * 1e4 / disc.sqrt() / u.length();
                    assert!(err <= bound, "err {err} > {bound}, disc {disc}");
                    worst_stable = worst_stable.max(err / t_ref[k].abs());
                }
            }
        }
    }
    assert!(compared > 1500, "{compared}");
    // The naive discriminant b² − a·c subtracts numbers of 10⁸ whose ulp in f32 is 8 ≫ r² = 1:
    // hit or miss is noise wherever the noise outweighs r² − d². Here it is wrong on more than
    // a tenth of the rays (about a fifth, in fact).
    assert!(
        naive_wrong * 10 > compared,
        "naive wrong on {naive_wrong} of {compared}"
    );
    assert!(worst_stable < 1e-5, "{worst_stable}");
}

#[test]
fn f64_holds_at_1e4_and_the_naive_form_fails_at_1e8() {
    for (dist, naive_should_fail) in [(1e4, false), (1e8, true)] {
        let (mut naive_wrong, mut compared) = (0, 0);
        for (c, r, o, u) in far_sphere_rays(dist, 1000, 2) {
            let (disc, t_ref) = reference(c, r, o, u);
            let ray = Ray64::new(o, u).unwrap();
            let stable = roots(c, r, &ray, Method::Stable);
            let naive = roots(c, r, &ray, Method::Naive);
            if disc.abs() > 1e-6 {
                compared += 1;
                assert_eq!(stable.t.is_some(), t_ref.is_some(), "{dist} {disc}");
                naive_wrong += (naive.t.is_some() != t_ref.is_some()) as usize;
                if let (Some(t), Some(tr)) = (stable.t, t_ref) {
                    for k in 0..2 {
                        let bound = 8.0 * f64::EPSILON * tr[k].abs()
                            + 4.0 * f64::EPSILON * dist / disc.sqrt() / u.length();
                        assert!((t[k] - tr[k]).abs() <= bound, "{dist}: {t:?} vs {tr:?}");
                    }
                }
            }
            // The stable discriminant itself, against the reference's (b² − ac)/a.
            // Its error is a few ulps of |ΔP| = dist times 2r.
            assert!(
                (stable.discriminant - disc).abs() <= 8.0 * f64::EPSILON * dist,
                "{dist}"
            );
        }
        if naive_should_fail {
            // b² ≈ 10¹⁶ has an ulp of 2 in f64 ≫ r² = 1: the same noise as f32 at 10⁴.
            assert!(naive_wrong * 10 > compared, "{naive_wrong} of {compared}");
        } else {
            assert_eq!(naive_wrong, 0);
        }
    }
}

#[test]
fn grazing_rays() {
    // Exactly tangent: both forms find the double root.
    let ray = Ray64::new(DVec3::new(1.0, 0.0, -5.0), DVec3::Z).unwrap();
    for m in [Method::Naive, Method::Stable] {
        let r = roots(DVec3::ZERO, 1.0, &ray, m);
        assert_eq!(r.discriminant, 0.0);
        assert_eq!(r.t, Some([5.0, 5.0]));
    }
    let ray32 = Ray32::new(Vec3::new(0.0, 2.0, -7.0), Vec3::new(0.0, 0.0, 3.0)).unwrap();
    assert_eq!(
        roots(Vec3::new(0.0, 0.0, 0.0), 2.0, &ray32, Method::Stable).t,
        Some([7.0 / 3.0, 7.0 / 3.0])
    );
    // Impact parameters 1 ± δ: the line cuts a chord of half-length √(1 − b²) ≈ √(2δ), or
    // misses. The stable form gets both the verdict and the chord right down to δ = 10⁻¹⁴.
    for delta in [1e-4, 1e-8, 1e-12, 1e-14] {
        for sign in [-1.0, 1.0] {
            let b = 1.0 + sign * delta;
            let ray = Ray64::new(DVec3::new(b, 0.0, -3.0), DVec3::new(0.0, 0.0, 2.0)).unwrap();
            let (disc, t_ref) = reference(DVec3::ZERO, 1.0, ray.origin, ray.direction);
            let r = roots(DVec3::ZERO, 1.0, &ray, Method::Stable);
            assert_eq!(r.t.is_some(), t_ref.is_some(), "δ = {sign}{delta}");
            assert!(
                (r.discriminant - disc).abs() <= 4.0 * f64::EPSILON,
                "{delta}"
            );
            if let (Some(t), Some(tr)) = (r.t, t_ref) {
                // The chord's half-length √Δ/|u| is exact to the rounding of Δ (a few ε).
                let half = (t[1] - t[0]) / 2.0;
                let half_ref = (tr[1] - tr[0]) / 2.0;
                assert!(
                    (half - half_ref).abs() <= 2.0 * f64::EPSILON / half_ref.max(1e-300) + 1e-15
                );
            }
        }
    }
}

#[test]
fn origins_on_the_surface() {
    // Exactly on it: c = |ΔP|² − r² = 0, so one root is exactly 0; the other is the chord
    // 2·u·ΔP/u·u.
    let s = DVec3::ZERO;
    let mut rng = Rng::new(3);
    for _ in 0..200 {
        let u = DVec3::new(
            rng.next_f64() - 0.5,
            rng.next_f64() - 0.5,
            rng.next_f64() - 0.5,
        );
        for o in [DVec3::X, -DVec3::Y, DVec3::Z * 1.0] {
            let ray = Ray64::new(o, u).unwrap();
            let t = roots(s, 1.0, &ray, Method::Stable).t.unwrap();
            let chord = 2.0 * u.dot(s - o) / u.length_squared();
            assert!(t.contains(&0.0), "{t:?}");
            let other = if t[0] == 0.0 { t[1] } else { t[0] };
            // √(a·Δ) comes from Δ = r² − |foot|², whose absolute error of a few ε·r² grows
            // relative to Δ for short chords: δ ≈ 4ε·r²/(√Δ·|u|) with √Δ = |chord|·|u|/2.
            let ul2 = u.length_squared();
            let bound = 8.0 * f64::EPSILON * (chord.abs() + 2.0 / (chord.abs() * ul2));
            assert!((other - chord).abs() <= bound, "{other} vs {chord}");
        }
    }
    // On the surface up to rounding (a computed hit point): the near root is within a few ulps
    // of the sphere's size, in units of |u| (here 1).
    for _ in 0..500 {
        let n = DVec3::new(
            rng.next_f64() - 0.5,
            rng.next_f64() - 0.5,
            rng.next_f64() - 0.5,
        )
        .normalize();
        let c = DVec3::new(3.0, -2.0, 5.0);
        let o = c + n * 7.0;
        let u = (n + DVec3::new(0.3, 0.1, -0.2)).normalize();
        let ray = Ray64::new(o, u).unwrap();
        let t = roots(c, 7.0, &ray, Method::Stable).t.unwrap();
        let near = if t[0].abs() < t[1].abs() { t[0] } else { t[1] };
        assert!(near.abs() <= 16.0 * f64::EPSILON * 12.0, "{near}");
    }
}

#[test]
fn ground_sphere_of_radius_1e5() {
    // The ground as a sphere of radius 10⁵ under the origin; rays from a metre above it.
    let c = DVec3::new(0.0, -1e5, 0.0);
    let r = 1e5;
    let mut rng = Rng::new(4);
    let (mut worst32_stable, mut worst32_naive) = (0.0f64, 0.0f64);
    for _ in 0..1000 {
        let o = DVec3::new(
            200.0 * (rng.next_f64() - 0.5),
            1.0,
            200.0 * (rng.next_f64() - 0.5),
        );
        let u = DVec3::new(
            rng.next_f64() - 0.5,
            -0.2 - rng.next_f64(),
            rng.next_f64() - 0.5,
        );
        let (_, t_ref) = reference(c, r, o, u);
        let t_ref = t_ref.expect("every ray looks down at the ground");
        let ray = Ray64::new(o, u).unwrap();
        let t = roots(c, r, &ray, Method::Stable).t.unwrap();
        assert!(
            (t[0] - t_ref[0]).abs() <= 1e-9 * t_ref[0],
            "{t:?} {t_ref:?}"
        );
        // f32, on the f32-rounded inputs: the near root is c/q, and c = |ΔP|² − r² suffers
        // from |ΔP|² ≈ 10¹⁰ in f32 (ulp 1024) against c ≈ 2·10⁵: the three rounded squares and
        // their sum give |δc| ≤ 4u·|ΔP|² (u = 2⁻²⁴), a relative error of about 10⁻² in t.
        let (c32, o32, u32) = (
            c.as_vec3().as_dvec3(),
            o.as_vec3().as_dvec3(),
            u.as_vec3().as_dvec3(),
        );
        let (_, tr) = reference(c32, r, o32, u32);
        let tr = tr.unwrap();
        let dp2 = (c32 - o32).length_squared();
        let c_ref = dp2 - r * r;
        let unit = f32::EPSILON as f64 / 2.0;
        let bound = 4.0 * unit * dp2 / c_ref + 8.0 * unit;
        let s = f32_case(c32, r, o32, u32, Method::Stable).t.unwrap();
        let n = f32_case(c32, r, o32, u32, Method::Naive).t;
        let rel = (s[0] as f64 - tr[0]).abs() / tr[0];
        assert!(rel <= bound, "{rel} > {bound}");
        worst32_stable = worst32_stable.max(rel / bound);
        if let Some(n) = n {
            worst32_naive = worst32_naive.max((n[0] as f64 - tr[0]).abs() / tr[0] / bound);
        } else {
            worst32_naive = f64::INFINITY;
        }
    }
    // The stable form comes near its bound (the rounding of c), and the naive one is of the
    // same order here: with r ≈ |ΔP| the slide's r² ≪ |ΔP|² cancellation does not arise, and
    // the naive near root's cancellation is no larger than c's.
    assert!(
        worst32_stable > 0.05,
        "the bound is loose: {worst32_stable}"
    );
    assert!(
        worst32_naive.is_finite() && worst32_naive < 4.0,
        "{worst32_naive}"
    );
}

#[test]
fn any_direction_length_and_huge_coordinates() {
    // t is in units of u: scaling u by 2^k scales t by 2^-k exactly (the internal rescaling is
    // by powers of two), for directions far outside the range where u·u is representable.
    let c = DVec3::new(1.0, 2.0, 30.0);
    let o = DVec3::new(0.5, 1.0, -4.0);
    let u = DVec3::new(0.02, 0.03, 1.0);
    let base = roots(c, 2.0, &Ray64::new(o, u).unwrap(), Method::Stable)
        .t
        .unwrap();
    for k in [-600, -100, 100, 600] {
        let s = 2f64.powi(k);
        let t = roots(c, 2.0, &Ray64::new(o, u * s).unwrap(), Method::Stable)
            .t
            .unwrap();
        assert_eq!([t[0] * s, t[1] * s], base, "{k}");
    }
    let base32 = f32_case(c, 2.0, o, u, Method::Naive).t.unwrap();
    for k in [-60, 60] {
        let s = 2f32.powi(k);
        let t = f32_case(c, 2.0, o, u * s as f64, Method::Naive).t.unwrap();
        assert_eq!([t[0] * s, t[1] * s], base32, "{k}");
    }
    // A sphere 10²⁰ away in f32: |ΔP|² = 10⁴⁰ would overflow f32 without the rescaling.
    let far = DVec3::new(0.0, 0.0, 1e20);
    let t = f32_case(far, 1e19, DVec3::ZERO, DVec3::Z, Method::Stable)
        .t
        .unwrap();
    for (got, want) in t.iter().zip([9e19, 1.1e20]) {
        assert!(
            (*got as f64 - want).abs() <= 4.0 * f32::EPSILON as f64 * want,
            "{t:?}"
        );
    }
}

#[test]
fn degenerate_inputs_have_no_roots() {
    let ray = Ray64 {
        origin: DVec3::ZERO,
        direction: DVec3::ZERO,
    };
    assert_eq!(roots(DVec3::Z, 1.0, &ray, Method::Stable).t, None);
    let ray = Ray64::new(DVec3::ZERO, DVec3::Z).unwrap();
    assert_eq!(roots(DVec3::Z * 5.0, 0.0, &ray, Method::Stable).t, None);
    assert_eq!(roots(DVec3::Z * 5.0, -1.0, &ray, Method::Naive).t, None);
    assert_eq!(roots(DVec3::NAN, 1.0, &ray, Method::Naive).t, None);
    assert_eq!(
        roots(DVec3::Z * 5.0, f64::INFINITY, &ray, Method::Naive).t,
        None
    );
    // Behind the origin: the line's roots are negative, the ray misses.
    let behind = Sphere::new(DVec3::Z * -5.0, 1.0).unwrap();
    assert_eq!(
        roots(behind.center, 1.0, &ray, Method::Stable).t,
        Some([-6.0, -4.0])
    );
    let none: Option<Hit> = behind.intersect(&ray, 0.0, f64::INFINITY);
    assert!(none.is_none());
}

#[test]
fn precision_curve_shows_the_naive_form_failing_with_distance() {
    use illum::ray::sphere_precision::{precision_curve, PrecisionParams};
    let p = PrecisionParams {
        distances: vec![10.0, 1e2, 1e3, 1e4, 1e5],
        rays: 400,
        ..PrecisionParams::default()
    };
    let curve = precision_curve(&p).unwrap();
    assert_eq!(curve.len(), 5);
    for pt in &curve {
        assert!(pt.rays > 300, "{pt:?}");
        // The stable form never gets a verdict wrong outside the grazing band, and its near
        // root is good to a few ε_f32 plus the discriminant's rounding through √Δ.
        assert_eq!(pt.stable.wrong_verdicts, 0, "{pt:?}");
        assert!(pt.stable.max_relative_error < 1e-4, "{pt:?}");
    }
    // Naive: at distance 10 the cancellation costs little; by 10⁴ the discriminant is noise
    // (ulp of D² in f32 ≫ r²), so many verdicts are wrong.
    assert!(curve[0].naive.wrong_verdicts == 0 && curve[0].naive.max_relative_error < 1e-4);
    assert!(
        curve[3].naive.wrong_verdicts * 10 > curve[3].rays,
        "{:?}",
        curve[3]
    );
    assert!(
        curve[4].naive.wrong_verdicts * 10 > curve[4].rays,
        "{:?}",
        curve[4]
    );
}
