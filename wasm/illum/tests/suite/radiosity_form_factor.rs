//! Form factors against the closed forms of the literature (Howell's catalogue), the hemicube
//! and Monte Carlo converging to them at their expected rates, and the form-factor laws
//! (reciprocity, row sums, F_ii = 0) as properties.

use glam::DVec3;
use illum::measure::log_log_slope;
use illum::radiosity::form_factor::analytic::{self, point_to_polygon, AnalyticOptions};
use illum::radiosity::form_factor::closed_form;
use illum::radiosity::form_factor::hemicube::{self, HemicubeOptions};
use illum::radiosity::form_factor::monte_carlo::{self, Estimator};
use illum::radiosity::form_factor::{compute, Method};
use illum::radiosity::{cornell_box, furnace, Patch};
use proptest::prelude::*;
use std::f64::consts::PI;

/// Two `a × b` rectangles at distance `c`, facing each other.
fn opposed(a: f64, b: f64, c: f64) -> (Patch, Patch) {
    let bottom = Patch::parallelogram(
        DVec3::ZERO,
        DVec3::new(a, 0.0, 0.0),
        DVec3::new(0.0, b, 0.0),
    );
    let top = Patch::parallelogram(
        DVec3::new(0.0, 0.0, c),
        DVec3::new(0.0, b, 0.0),
        DVec3::new(a, 0.0, 0.0),
    );
    (bottom, top)
}

/// Source of width `w` on the floor, receiver of height `h` standing on their common edge of
/// length `l` (the y axis).
fn perpendicular(w: f64, h: f64, l: f64) -> (Patch, Patch) {
    let floor = Patch::parallelogram(
        DVec3::ZERO,
        DVec3::new(w, 0.0, 0.0),
        DVec3::new(0.0, l, 0.0),
    );
    let wall = Patch::parallelogram(
        DVec3::ZERO,
        DVec3::new(0.0, l, 0.0),
        DVec3::new(0.0, 0.0, h),
    );
    (floor, wall)
}

#[test]
fn analytic_matches_parallel_opposed_rectangles() {
    for (a, b, c) in [
        (1.0, 1.0, 1.0),
        (2.0, 0.5, 1.0),
        (1.0, 1.0, 0.1),
        (0.3, 5.0, 2.0),
        (1.0, 1.0, 20.0),
    ] {
        let (p, q) = opposed(a, b, c);
        let want = closed_form::parallel_rectangles(a, b, c);
        let got = analytic::patch_to_patch(&p, &q, &AnalyticOptions::default()).unwrap();
        assert!(
            (got.form_factor - want).abs() < 1e-9,
            "{a} {b} {c}: {} vs {want}",
            got.form_factor
        );
        assert!(got.converged);
    }
}

#[test]
fn analytic_matches_perpendicular_rectangles_with_a_common_edge() {
    for (w, h, l) in [
        (1.0, 1.0, 1.0),
        (2.0, 0.5, 1.0),
        (0.1, 3.0, 1.0),
        (1.0, 1.0, 10.0),
        (5.0, 5.0, 0.2),
    ] {
        let (floor, wall) = perpendicular(w, h, l);
        let want = closed_form::perpendicular_rectangles(w, h, l);
        let got = analytic::patch_to_patch(&floor, &wall, &AnalyticOptions::default()).unwrap();
        assert!(
            (got.form_factor - want).abs() < 1e-8,
            "{w} {h} {l}: {} vs {want}",
            got.form_factor
        );
        // Reciprocity with the reverse direction, computed by its own quadrature.
        let back = analytic::patch_to_patch(&wall, &floor, &AnalyticOptions::default()).unwrap();
        assert!(
            (floor.area() * got.form_factor - wall.area() * back.form_factor).abs()
                < 1e-8 * floor.area()
        );
    }
}

#[test]
fn adaptive_quadrature_converges_at_a_t_junction_where_a_fixed_rule_does_not() {
    // A unit floor and a unit-high wall standing on the middle part y ∈ [a, b] of its edge. The
    // wall's end points sit on the floor's edge, where the integrand is not smooth. Reference by
    // superposition of Howell C-14 (G(L) = L·F(1, 1, L) for a common edge of length L): with
    // width = height the two cross terms of floor strip and wall strip meeting at a corner are
    // equal (mirror symmetry, then reciprocity), so A·F(len p → adjacent len q) = (G(p+q) − G(p)
    // − G(q))/2, and F = G(b − a) + 2·cross(a, b − a) for the symmetric case a = 1 − b.
    let g = |l: f64| l * closed_form::perpendicular_rectangles(1.0, 1.0, l);
    let cross = |p: f64, q: f64| 0.5 * (g(p + q) - g(p) - g(q));
    let (a, b) = (0.3, 0.7);
    let want = g(b - a) + 2.0 * cross(a, b - a);
    let floor = Patch::parallelogram(
        DVec3::ZERO,
        DVec3::new(1.0, 0.0, 0.0),
        DVec3::new(0.0, 1.0, 0.0),
    );
    let wall = Patch::parallelogram(
        DVec3::new(0.0, a, 0.0),
        DVec3::new(0.0, b - a, 0.0),
        DVec3::new(0.0, 0.0, 1.0),
    );
    // The fixed tensor rule converges only algebraically here.
    let fixed: Vec<(f64, f64)> = [4, 8, 16, 32, 64]
        .iter()
        .map(|&q| {
            (
                q as f64,
                (analytic::patch_to_patch_fixed(&floor, &wall, q) - want).abs(),
            )
        })
        .collect();
    let slope = log_log_slope(fixed.iter().copied()).unwrap();
    assert!(slope > -4.0 && fixed[4].1 > 1e-9, "{slope} {fixed:?}");
    // The adaptive rule meets each tolerance of the ladder, with more work for each.
    let mut last_evals = 0;
    for tol in [1e-4, 1e-6, 1e-8, 1e-10, 1e-12] {
        let opts = AnalyticOptions {
            tolerance: tol,
            ..AnalyticOptions::default()
        };
        let got = analytic::patch_to_patch(&floor, &wall, &opts).unwrap();
        let err = (got.form_factor - want).abs();
        assert!(err < 10.0 * tol, "tol {tol}: error {err}");
        assert!(got.evaluations >= last_evals);
        last_evals = got.evaluations;
    }
    // At a full shared edge the integrand is smooth in the distance to the edge, and both
    // rules are exact to rounding quickly.
    let (f, w) = perpendicular(1.0, 1.0, 1.0);
    let exact = closed_form::perpendicular_rectangles(1.0, 1.0, 1.0);
    assert!((analytic::patch_to_patch_fixed(&f, &w, 16) - exact).abs() < 1e-13);
}

#[test]
fn point_to_polygon_against_disk_and_rectangle_corner() {
    // A regular N-gon inscribed in (circumscribed about) the disk of radius 1 at height h sees
    // less (more) than the disk's r²/(h² + r²); both gaps shrink like 1/N².
    for h in [0.1, 1.0, 10.0] {
        let disk = closed_form::point_to_coaxial_disk(1.0, h);
        let mut gaps = Vec::new();
        for n in [16usize, 64, 256] {
            let ngon = |r: f64| -> Vec<DVec3> {
                (0..n)
                    .map(|k| {
                        let t = 2.0 * PI * k as f64 / n as f64;
                        DVec3::new(r * t.cos(), r * t.sin(), h)
                    })
                    .collect()
            };
            let inner = point_to_polygon(DVec3::ZERO, DVec3::Z, &ngon(1.0));
            let outer = point_to_polygon(DVec3::ZERO, DVec3::Z, &ngon(1.0 / (PI / n as f64).cos()));
            assert!(
                inner < disk && disk < outer,
                "h {h} n {n}: {inner} {disk} {outer}"
            );
            gaps.push((n as f64, outer - inner));
        }
        let slope = log_log_slope(gaps.into_iter()).unwrap();
        assert!((slope + 2.0).abs() < 0.05, "h {h}: slope {slope}");
    }
    for (a, b, c) in [(1.0, 1.0, 1.0), (3.0, 0.2, 0.5), (0.01, 0.01, 1.0)] {
        let rect = [
            DVec3::new(0.0, 0.0, c),
            DVec3::new(a, 0.0, c),
            DVec3::new(a, b, c),
            DVec3::new(0.0, b, c),
        ];
        let want = closed_form::point_to_parallel_rectangle_corner(a, b, c);
        let got = point_to_polygon(DVec3::ZERO, DVec3::Z, &rect);
        assert!((got - want).abs() < 1e-14 + 1e-12 * want, "{got} vs {want}");
    }
}

#[test]
fn hemicube_converges_to_the_point_form_factor() {
    // A hemicube at a point under a rectangle's corner against the closed form (Howell B-3):
    // the error of the item buffer falls at least like 1/res.
    let (a, b, c) = (1.3, 0.7, 1.0);
    let want = closed_form::point_to_parallel_rectangle_corner(a, b, c);
    let target = [Patch::parallelogram(
        DVec3::new(0.0, 0.0, c),
        DVec3::new(0.0, b, 0.0),
        DVec3::new(a, 0.0, 0.0),
    )];
    let mut errors = Vec::new();
    for res in [8u32, 16, 32, 64, 128, 256] {
        let mut cube = hemicube::Hemicube::new(res).unwrap();
        cube.render(
            DVec3::ZERO,
            DVec3::Z,
            DVec3::new(1.0, 0.3, 0.0),
            &target,
            None,
        );
        let mut row = [0.0];
        cube.accumulate(&mut row, 1.0);
        errors.push((res as f64, (row[0] - want).abs().max(1e-16)));
    }
    let slope = log_log_slope(errors.iter().copied()).unwrap();
    assert!(slope < -0.9, "slope {slope}: {errors:?}");
    assert!(errors[5].1 < 2e-3 * want, "{errors:?}");
}

#[test]
fn hemicube_grid_converges_to_the_patch_form_factor() {
    let (p, q) = opposed(1.0, 1.0, 1.0);
    let want = closed_form::parallel_rectangles(1.0, 1.0, 1.0);
    let err = |k: u32| {
        let (f, _) = hemicube::patch_to_patch(
            &p,
            &q,
            &HemicubeOptions {
                resolution: 128,
                hemicubes: k,
            },
        )
        .unwrap();
        (f - want).abs()
    };
    // One hemicube at the centre sees the point form factor 0.2395, not the average 0.1998.
    let (e1, e4) = (err(1), err(4));
    assert!(e1 > 0.03 && e4 < e1 / 8.0, "{e1} {e4}");
}

#[test]
fn monte_carlo_converges_like_one_over_root_n() {
    let (p, q) = opposed(1.0, 2.0, 0.7);
    let want = closed_form::parallel_rectangles(1.0, 2.0, 0.7);
    let mut rmse = Vec::new();
    for n in [64u32, 256, 1024, 4096] {
        let mut s = 0.0;
        let seeds = 24;
        for seed in 0..seeds {
            let e = monte_carlo::patch_to_patch(&p, &q, n, seed, Estimator::PointPolygon).unwrap();
            s += (e.form_factor - want).powi(2);
            // The reported standard error is the right size.
            assert!((e.form_factor - want).abs() < 5.0 * e.standard_error + 1e-12);
        }
        rmse.push((n as f64, (s / seeds as f64).sqrt()));
    }
    let slope = log_log_slope(rmse.iter().copied()).unwrap();
    assert!((slope + 0.5).abs() < 0.12, "slope {slope}: {rmse:?}");
}

#[test]
fn point_polygon_variance_stays_bounded_at_a_shared_edge() {
    let want = closed_form::perpendicular_rectangles(1.0, 1.0, 1.0);
    let (floor, wall) = perpendicular(1.0, 1.0, 1.0);
    let ours =
        monte_carlo::patch_to_patch(&floor, &wall, 200_000, 1, Estimator::PointPolygon).unwrap();
    let naive =
        monte_carlo::patch_to_patch(&floor, &wall, 200_000, 1, Estimator::AreaArea).unwrap();
    // Scores of ours lie in [0, 1]: variance ≤ ¼ whatever the geometry.
    assert!(ours.max_score <= 1.0 && ours.sample_variance <= 0.25);
    assert!((ours.form_factor - want).abs() < 4.0 * ours.standard_error);
    // The kernel's 1/r² at the edge: single scores of the naive estimator explode.
    assert!(naive.max_score > 50.0, "{naive:?}");
    assert!(
        naive.sample_variance > 20.0 * ours.sample_variance,
        "{naive:?} {ours:?}"
    );
    // Ten times the samples leave our variance where it was.
    let ours_big =
        monte_carlo::patch_to_patch(&floor, &wall, 2_000_000, 2, Estimator::PointPolygon).unwrap();
    assert!((ours_big.sample_variance - ours.sample_variance).abs() < 0.05 * ours.sample_variance);
}

#[test]
fn extreme_configurations_are_finite_and_right() {
    let opts = AnalyticOptions::default();
    // A patch facing away: F = 0 both ways.
    let (p, mut q) = opposed(1.0, 1.0, 1.0);
    std::mem::swap(&mut q.u, &mut q.v);
    assert_eq!(
        analytic::patch_to_patch(&p, &q, &opts).unwrap().form_factor,
        0.0
    );
    assert_eq!(
        monte_carlo::patch_to_patch(&p, &q, 100, 0, Estimator::PointPolygon)
            .unwrap()
            .form_factor,
        0.0
    );
    assert_eq!(
        hemicube::patch_to_patch(&p, &q, &HemicubeOptions::default())
            .unwrap()
            .0,
        0.0
    );
    // Nearly parallel coplanar neighbours (a hair's tilt): tiny but finite and non-negative.
    let flat = Patch::parallelogram(DVec3::ZERO, DVec3::X, DVec3::Y);
    let tilted = Patch::parallelogram(
        DVec3::X,
        DVec3::new(0.0, 1.0, 0.0),
        DVec3::new(1.0, 0.0, 1e-9),
    );
    let f = analytic::patch_to_patch(&flat, &tilted, &opts)
        .unwrap()
        .form_factor;
    assert!(f.is_finite() && (0.0..1e-6).contains(&f), "{f}");
    // Nearly perpendicular (89.9999°) sharing an edge: close to the perpendicular value.
    let (floor, wall) = perpendicular(1.0, 1.0, 1.0);
    let leaning = Patch::parallelogram(DVec3::ZERO, wall.u, DVec3::new(1e-6, 0.0, 1.0));
    let f = analytic::patch_to_patch(&floor, &leaning, &opts)
        .unwrap()
        .form_factor;
    assert!(
        (f - closed_form::perpendicular_rectangles(1.0, 1.0, 1.0)).abs() < 1e-5,
        "{f}"
    );
    // A tiny patch next to a big one, and the reverse, by reciprocity.
    let big = Patch::parallelogram(
        DVec3::ZERO,
        DVec3::new(1e3, 0.0, 0.0),
        DVec3::new(0.0, 1e3, 0.0),
    );
    let tiny = Patch::parallelogram(
        DVec3::new(1.0, 1.0, 1e-3),
        DVec3::new(0.0, 1e-3, 0.0),
        DVec3::new(1e-3, 0.0, 0.0),
    );
    let f_tb = analytic::patch_to_patch(&tiny, &big, &opts)
        .unwrap()
        .form_factor;
    let f_bt = analytic::patch_to_patch(&big, &tiny, &opts)
        .unwrap()
        .form_factor;
    assert!(f_tb > 0.99 && f_tb <= 1.0, "{f_tb}");
    // F_bt ≈ 10⁻¹² is far below the absolute tolerance, yet the forced refinement near the small
    // target still finds it to 10⁻⁵ relative.
    assert!(
        (tiny.area() * f_tb - big.area() * f_bt).abs() < 1e-5 * tiny.area(),
        "{f_tb} {f_bt}"
    );
}

#[test]
fn matrix_laws_in_the_furnace_and_the_cornell_box() {
    let f = furnace(0.5, 1.0, 1.0).unwrap();
    let e = f.elements(3).unwrap();
    let areas = e.areas();
    for method in [
        Method::Analytic {
            points: 2,
            visibility: 1,
        },
        Method::Hemicube {
            resolution: 32,
            hemicubes: 1,
        },
    ] {
        let ff = compute(&f, &e, &method).unwrap();
        let p = ff.properties(&areas);
        assert_eq!(p.self_form_factor, 0.0);
        // Closed: every row sums to 1 (to rounding for both: exact point form factors tile the
        // hemisphere, exact delta form factors tile the hemicube).
        assert!(
            (p.min_row_sum - 1.0).abs() < 1e-12 && (p.max_row_sum - 1.0).abs() < 1e-12,
            "{method:?} {p:?}"
        );
        assert_eq!(ff.stats.visibility_rays, 0);
        assert!(ff.stats.visibility_skipped_reason.is_some());
    }
    let c = cornell_box();
    let e = c.elements(2).unwrap();
    let ff = compute(
        &c,
        &e,
        &Method::Analytic {
            points: 2,
            visibility: 2,
        },
    )
    .unwrap();
    let p = ff.properties(&e.areas());
    // Open towards the camera: every row sums to less than 1.
    assert!(p.max_row_sum < 1.0 && p.min_row_sum >= 0.0, "{p:?}");
    assert!(ff.stats.visibility_rays > 0 && ff.stats.pairs_coplanar > 0);
}

fn patch_strategy() -> impl Strategy<Value = Patch> {
    let v = || (-2.0..2.0f64, -2.0..2.0f64, -2.0..2.0f64).prop_map(|(x, y, z)| DVec3::new(x, y, z));
    (v(), v(), v(), any::<bool>())
        .prop_filter("non-degenerate", |(_, u, w, _)| {
            u.cross(*w).length() > 0.05 * u.length() * w.length()
                && u.length() > 0.1
                && w.length() > 0.1
        })
        .prop_map(|(o, u, w, tri)| {
            if tri {
                Patch::triangle(o, u, w)
            } else {
                Patch::parallelogram(o, u, w)
            }
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    #[test]
    fn reciprocity_and_bounds_of_the_analytic_form_factor(p in patch_strategy(), q in patch_strategy()) {
        let opts = AnalyticOptions { tolerance: 1e-9, ..AnalyticOptions::default() };
        let f_pq = analytic::patch_to_patch(&p, &q, &opts).unwrap().form_factor;
        let f_qp = analytic::patch_to_patch(&q, &p, &opts).unwrap().form_factor;
        prop_assert!((0.0..=1.0).contains(&f_pq) && (0.0..=1.0).contains(&f_qp));
        let scale = p.area().max(q.area());
        prop_assert!((p.area() * f_pq - q.area() * f_qp).abs() < 1e-7 * scale, "{} {}", f_pq, f_qp);
    }
}
