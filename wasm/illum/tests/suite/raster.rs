//! Integration tests of the polygon rasterizer: coverage under the top-left rule (against an
//! independent edge-function oracle), Gouraud intensities (against the barycentric interpolant),
//! the incremental form's drift bound, step traces, the 3D renderer and its degenerate inputs.

use crate::common;
use common::{grey, render, Model};
use glam::{DVec2, Vec3};
use illum::geometry::{uv_sphere, Mesh};
use illum::image::Rows;
use illum::light::Light;
use illum::measure::compare::compare_frames;
use illum::raster::gouraud::{self, Evaluation, Vertex};
use illum::raster::scanline::for_each_span;
use illum::raster::{Camera, Frame, Options, Shading};
use illum::scene::polygon::{MeshKind, PolygonScene as Params};
use illum::shading::{Lighting, Material, Passes, Rgb, Specular};
use proptest::prelude::*;

// ---------------------------------------------------------------------------------------------
// Independent oracles

/// The top-left rule written as edge functions (not as scanlines): with the triangle turned so
/// that its interior has all three edge functions positive, a centre on an edge counts only if
/// that edge is a left edge (going up the screen) or a top edge (horizontal, going right).
/// Exact for coordinates on a 1/4 grid, which all callers use.
fn oracle_covers(t: [DVec2; 3], p: DVec2) -> bool {
    let area = (t[1].x - t[0].x) * (t[2].y - t[0].y) - (t[2].x - t[0].x) * (t[1].y - t[0].y);
    if area == 0.0 {
        return false;
    }
    let t = if area > 0.0 { t } else { [t[0], t[2], t[1]] };
    (0..3).all(|k| {
        let (a, b) = (t[k], t[(k + 1) % 3]);
        let d = b - a;
        let e = d.x * (p.y - a.y) - d.y * (p.x - a.x);
        e > 0.0 || (e == 0.0 && (d.y < 0.0 || (d.y == 0.0 && d.x > 0.0)))
    })
}

/// The exact linear interpolant through the three vertices, by barycentric coordinates.
fn barycentric(t: &[Vertex; 3], x: f64, y: f64) -> f64 {
    let area = (t[1].x - t[0].x) * (t[2].y - t[0].y) - (t[2].x - t[0].x) * (t[1].y - t[0].y);
    let l0 = ((t[1].x - x) * (t[2].y - y) - (t[2].x - x) * (t[1].y - y)) / area;
    let l1 = ((t[2].x - x) * (t[0].y - y) - (t[0].x - x) * (t[2].y - y)) / area;
    let l2 = 1.0 - l0 - l1;
    l0 * t[0].i + l1 * t[1].i + l2 * t[2].i
}

fn v(x: f64, y: f64, i: f64) -> Vertex {
    Vertex { x, y, i }
}

/// How often each pixel of a `w × h` screen is written by the given triangles.
fn counts(tris: &[[DVec2; 3]], w: u32, h: u32) -> Vec<u32> {
    let mut c = vec![0u32; (w * h) as usize];
    for t in tris {
        for_each_span(t, w, h, |s| {
            for x in s.x_begin..s.x_end {
                c[(s.row * w + x) as usize] += 1;
            }
        });
    }
    c
}

fn centre(k: usize, w: u32) -> DVec2 {
    DVec2::new((k as u32 % w) as f64 + 0.5, (k as u32 / w) as f64 + 0.5)
}

fn d(x: f64, y: f64) -> DVec2 {
    DVec2::new(x, y)
}

// ---------------------------------------------------------------------------------------------
// Coverage

#[test]
fn grid_with_edges_through_pixel_centres_covers_every_pixel_once() {
    // A grid of 4-pixel cells whose vertices are pixel centres, reaching beyond the screen on all
    // sides; each cell is split along alternating diagonals, so horizontal, vertical and both
    // diagonal edges run exactly through rows of pixel centres.
    let (w, h) = (37u32, 29u32);
    let mut tris = Vec::new();
    for j in -2..10 {
        for i in -2..12 {
            let p = |a: i32, b: i32| d((a * 4) as f64 + 0.5, (b * 4) as f64 + 0.5);
            let (a, b, c, dd) = (p(i, j), p(i + 1, j), p(i + 1, j + 1), p(i, j + 1));
            if (i + j) % 2 == 0 {
                tris.push([a, b, c]);
                tris.push([a, c, dd]);
            } else {
                tris.push([a, b, dd]);
                tris.push([b, c, dd]);
            }
        }
    }
    let c = counts(&tris, w, h);
    assert!(
        c.iter().all(|&n| n == 1),
        "{:?}",
        c.iter().position(|&n| n != 1)
    );
}

#[test]
fn fan_around_a_pixel_centre_covers_every_pixel_once() {
    // Twelve spokes from the centre of pixel (20, 15) with slopes 0, ±1/2, ±1, ±2 and vertical,
    // each passing through pixel centres; the rim lies far outside the screen.
    let (w, h) = (41u32, 31u32);
    let c0 = d(20.5, 15.5);
    let dirs = [
        (1.0, 0.0),
        (2.0, 1.0),
        (1.0, 1.0),
        (1.0, 2.0),
        (0.0, 1.0),
        (-1.0, 2.0),
        (-1.0, 1.0),
        (-2.0, 1.0),
        (-1.0, 0.0),
        (-1.0, -1.0),
        (0.0, -1.0),
        (1.0, -1.0),
    ];
    let rim: Vec<DVec2> = dirs.iter().map(|&(x, y)| c0 + 100.0 * d(x, y)).collect();
    let tris: Vec<[DVec2; 3]> = (0..rim.len())
        .map(|k| [c0, rim[k], rim[(k + 1) % rim.len()]])
        .collect();
    let c = counts(&tris, w, h);
    assert!(c.iter().all(|&n| n == 1));
    // The same fan in the other winding.
    let flipped: Vec<[DVec2; 3]> = tris.iter().map(|t| [t[0], t[2], t[1]]).collect();
    assert_eq!(counts(&flipped, w, h), c);
}

#[test]
fn single_triangles_match_the_edge_function_oracle() {
    let (w, h) = (24u32, 20u32);
    let cases = [
        [d(0.5, 0.5), d(10.5, 0.5), d(0.5, 10.5)], // flat top, legs through centres
        [d(3.5, 12.5), d(13.5, 12.5), d(8.5, 2.5)], // flat bottom
        [d(2.25, 1.75), d(20.0, 7.5), d(6.5, 18.5)], // general
        [d(5.5, 5.5), d(5.5, 15.5), d(15.5, 10.5)], // vertical left edge
        [d(1.0, 1.0), d(23.0, 1.25), d(12.0, 1.5)], // a sliver
    ];
    for t in cases {
        let c = counts(&[t], w, h);
        for (k, &n) in c.iter().enumerate() {
            assert_eq!(n, oracle_covers(t, centre(k, w)) as u32, "{t:?} pixel {k}");
        }
    }
}

#[test]
fn sub_pixel_and_zero_area_triangles() {
    let (w, h) = (8u32, 8u32);
    // A tiny triangle around the centre of pixel (3, 4) covers exactly that pixel.
    let tiny = [d(3.4, 4.4), d(3.6, 4.45), d(3.5, 4.6)];
    let c = counts(&[tiny], w, h);
    assert_eq!(c.iter().sum::<u32>(), 1);
    assert_eq!(c[(4 * w + 3) as usize], 1);
    // One that misses every centre covers nothing.
    assert_eq!(
        counts(&[[d(3.1, 4.1), d(3.3, 4.1), d(3.2, 4.3)]], w, h),
        vec![0; 64]
    );
    // Zero area: three collinear points, or all on one scanline, or coincident.
    for t in [
        [d(0.5, 0.5), d(4.5, 4.5), d(2.5, 2.5)],
        [d(0.0, 2.5), d(8.0, 2.5), d(3.0, 2.5)],
        [d(2.5, 2.5); 3],
    ] {
        assert_eq!(counts(&[t], w, h), vec![0; 64]);
    }
}

#[test]
fn far_vertices_cover_the_whole_screen_once() {
    // Two triangles of a square with corners at ±10⁷ around a 16 × 12 screen.
    let (w, h) = (16u32, 12u32);
    let (a, b, c, e) = (d(-1e7, -1e7), d(1e7, -1e7), d(1e7, 1e7), d(-1e7, 1e7));
    let cnt = counts(&[[a, b, c], [a, c, e]], w, h);
    assert!(cnt.iter().all(|&n| n == 1));
}

/// Coordinates on a 1/4 grid keep every product exact, so the oracle is exact.
fn quarter() -> impl Strategy<Value = f64> {
    (-40i32..120).prop_map(|k| k as f64 / 4.0)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn quads_split_in_two_are_watertight(
        pts in proptest::collection::vec((quarter(), quarter()), 4),
        diagonal in any::<bool>(),
    ) {
        let (w, h) = (24u32, 20u32);
        let p: Vec<DVec2> = pts.iter().map(|&(x, y)| d(x, y)).collect();
        let tris = if diagonal {
            [[p[0], p[1], p[2]], [p[0], p[2], p[3]]]
        } else {
            [[p[0], p[1], p[3]], [p[1], p[2], p[3]]]
        };
        let c = counts(&tris, w, h);
        for (k, &n) in c.iter().enumerate() {
            let q = centre(k, w);
            // The scanline rasterizer agrees with the edge-function rule, triangle by triangle…
            let want: u32 = tris.iter().map(|&t| oracle_covers(t, q) as u32).sum();
            prop_assert_eq!(n, want);
        }
        // …and where p0 p1 p2 p3 is a convex quad, no pixel is written twice and every centre
        // strictly inside the quad (including those on the shared diagonal) is written once.
        let edge = |k: usize, q: DVec2| {
            let (a, b) = (p[k], p[(k + 1) % 4]);
            (b.x - a.x) * (q.y - a.y) - (b.y - a.y) * (q.x - a.x)
        };
        let turns: Vec<f64> = (0..4).map(|k| edge(k, p[(k + 2) % 4])).collect();
        let convex = turns.iter().all(|&t| t > 0.0) || turns.iter().all(|&t| t < 0.0);
        if convex {
            let sign = turns[0].signum();
            for (k, &n) in c.iter().enumerate() {
                let q = centre(k, w);
                prop_assert!(n <= 1);
                if (0..4).all(|j| edge(j, q) * sign > 0.0) {
                    prop_assert_eq!(n, 1, "pixel {} of {:?}", k, p);
                }
            }
        }
    }

    #[test]
    fn random_fans_cover_their_inside_once(
        cx in 20i32..76, cy in 16i32..64,
        radii in proptest::collection::vec(8i32..60, 5..12),
    ) {
        // A star-shaped polygon around a centre on the 1/4 grid, spokes at increasing angles.
        let (w, h) = (24u32, 20u32);
        let c0 = d(cx as f64 / 4.0, cy as f64 / 4.0);
        let n = radii.len();
        let rim: Vec<DVec2> = radii.iter().enumerate().map(|(k, &r)| {
            let a = std::f64::consts::TAU * k as f64 / n as f64;
            c0 + d((r as f64 * a.cos()).round() / 4.0, (r as f64 * a.sin()).round() / 4.0)
        }).collect();
        let tris: Vec<[DVec2; 3]> = (0..n).map(|k| [c0, rim[k], rim[(k + 1) % n]]).collect();
        let c = counts(&tris, w, h);
        for (k, &cnt) in c.iter().enumerate() {
            let q = centre(k, w);
            let want: u32 = tris.iter().map(|&t| oracle_covers(t, q) as u32).sum();
            prop_assert_eq!(cnt, want);
            prop_assert!(cnt <= 1, "pixel {} written {} times", k, cnt);
        }
    }

    #[test]
    fn gouraud_equals_the_barycentric_interpolant(
        pts in proptest::collection::vec((-200.0f64..260.0, -200.0f64..260.0), 3),
        is in proptest::collection::vec(-2.0f64..2.0, 3),
        incremental in any::<bool>(),
    ) {
        let tri = [v(pts[0].0, pts[0].1, is[0]), v(pts[1].0, pts[1].1, is[1]),
                   v(pts[2].0, pts[2].1, is[2])];
        let area = ((tri[1].x - tri[0].x) * (tri[2].y - tri[0].y)
            - (tri[2].x - tri[0].x) * (tri[1].y - tri[0].y)).abs();
        prop_assume!(area > 1.0);
        let eval = if incremental { Evaluation::Incremental } else { Evaluation::Direct };
        let g = gouraud::rasterize(&tri, 64, 48, eval, false).unwrap();
        // The crossings x₄, x₅ carry rounding errors of ≈ u·|x|; times the intensity gradient
        // (≤ 4 · perimeter / area) that is far below this tolerance for these triangles.
        let tol = 1e-9 * (1.0 + 1e4 / area);
        for p in &g.pixels {
            let want = barycentric(&tri, p.x as f64 + 0.5, p.y as f64 + 0.5);
            prop_assert!((p.i - want).abs() <= tol, "{} vs {}", p.i, want);
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Gouraud (f64, the slides' form)

#[test]
fn gouraud_pixels_are_the_covered_pixels_with_the_linear_interpolant() {
    let tri = [v(2.25, 1.5, 0.2), v(29.0, 9.75, 1.0), v(8.5, 22.5, 0.6)];
    let (w, h) = (32u32, 24u32);
    for eval in [Evaluation::Direct, Evaluation::Incremental] {
        let g = gouraud::rasterize(&tri, w, h, eval, false).unwrap();
        let t2 = tri.map(|p| d(p.x, p.y));
        let covered: Vec<(u32, u32)> = (0..w * h)
            .filter(|&k| oracle_covers(t2, centre(k as usize, w)))
            .map(|k| (k % w, k / w))
            .collect();
        let got: Vec<(u32, u32)> = g.pixels.iter().map(|p| (p.x, p.y)).collect();
        assert_eq!(got, covered);
        for p in &g.pixels {
            let want = barycentric(&tri, p.x as f64 + 0.5, p.y as f64 + 0.5);
            assert!((p.i - want).abs() < 1e-13, "{} vs {want}", p.i);
        }
    }
}

#[test]
fn horizontal_edges_give_finite_exact_values() {
    // Flat top (y1 = y2) and flat bottom: the slide's formulas would divide by y1 − y2 = 0 on
    // those edges; the fill rule never interpolates along them.
    for tri in [
        [v(1.5, 2.5, 0.0), v(20.5, 2.5, 1.0), v(10.5, 18.5, 0.5)],
        [v(1.5, 18.5, 0.0), v(20.5, 18.5, 1.0), v(10.5, 2.5, 0.5)],
    ] {
        for eval in [Evaluation::Direct, Evaluation::Incremental] {
            let g = gouraud::rasterize(&tri, 24, 24, eval, true).unwrap();
            assert!(!g.pixels.is_empty());
            for p in &g.pixels {
                assert!(p.i.is_finite());
                let want = barycentric(&tri, p.x as f64 + 0.5, p.y as f64 + 0.5);
                assert!((p.i - want).abs() < 1e-13);
            }
            for s in &g.trace.unwrap().scanlines {
                assert_ne!(s.i4.y1, s.i4.y2);
                assert_ne!(s.i5.y1, s.i5.y2);
            }
        }
    }
}

#[test]
fn far_vertices_give_finite_exact_values() {
    // Vertices at ±10⁷ around a 40 × 30 screen: only on-screen rows are visited, the incremental
    // form starts at the first visible scanline, and every value is the linear interpolant.
    let tri = [v(-1e7, -1e7, 0.0), v(1e7, -3e6, 1.0), v(2e6, 1e7, 0.5)];
    for eval in [Evaluation::Direct, Evaluation::Incremental] {
        let g = gouraud::rasterize(&tri, 40, 30, eval, false).unwrap();
        assert_eq!(g.pixels.len(), 40 * 30);
        for p in &g.pixels {
            let want = barycentric(&tri, p.x as f64 + 0.5, p.y as f64 + 0.5);
            assert!((p.i - want).abs() < 1e-12, "{} vs {want}", p.i);
        }
    }
}

#[test]
fn incremental_drift_over_twenty_thousand_scanlines_stays_within_the_bound() {
    // A very tall, thin triangle on a 12 × 20 000 screen, and a very wide, flat one on a
    // 20 000 × 8 screen, with intensities whose increments are not representable exactly.
    let cases = [
        (
            [v(0.3, 0.2, 0.1), v(11.9, 7.7, 0.7), v(4.1, 19_999.6, 0.3)],
            12u32,
            20_000u32,
        ),
        (
            [v(0.2, 0.3, 0.9), v(19_999.7, 3.9, 0.1), v(7.3, 7.8, 0.35)],
            20_000,
            8,
        ),
    ];
    for (tri, w, h) in cases {
        let direct = gouraud::rasterize(&tri, w, h, Evaluation::Direct, false).unwrap();
        let inc = gouraud::rasterize(&tri, w, h, Evaluation::Incremental, false).unwrap();
        assert_eq!(direct.pixels.len(), inc.pixels.len());
        // The bound of the doc comment, with the triangle's own step counts: rows − 1 scanline
        // steps at most, w − 1 pixel steps at most.
        let m = 0.9;
        let bound = gouraud::incremental_bound(h as u64, w as u64, m);
        assert!(inc.bound <= bound && inc.bound > 0.0);
        assert!(bound < 1e-10, "{bound}");
        let mut worst: f64 = 0.0;
        for (a, b) in direct.pixels.iter().zip(&inc.pixels) {
            assert_eq!((a.x, a.y), (b.x, b.y));
            let diff = (a.i - b.i).abs();
            worst = worst.max(diff);
            assert!(diff <= inc.bound, "drift {diff} > bound {}", inc.bound);
            // And against the exact interpolant: the bound plus the direct form's own error.
            let exact = barycentric(&tri, b.x as f64 + 0.5, b.y as f64 + 0.5);
            assert!((b.i - exact).abs() <= inc.bound + 1e-12);
        }
        // The incremental form really is a different computation: it drifts, a little.
        assert!(worst > 0.0);
    }
    assert_eq!(gouraud::incremental_bound(10, 10, f64::NAN), 0.0);
    assert_eq!(gouraud::incremental_bound(10, 10, 0.0), 0.0);
}

#[test]
fn trace_records_every_step_in_order_with_the_slide_terms() {
    let tri = [v(3.5, 1.25, 0.9), v(14.0, 6.5, 0.1), v(1.0, 11.5, 0.5)];
    for eval in [Evaluation::Direct, Evaluation::Incremental] {
        let g = gouraud::rasterize(&tri, 16, 14, eval, true).unwrap();
        let trace = g.trace.clone().unwrap();
        assert_eq!(trace.vertices, tri);
        assert_eq!(trace.evaluation, eval);
        // Replaying the trace's pixels gives the result, in the same order.
        let replay: Vec<(u32, u32, f64)> = trace
            .scanlines
            .iter()
            .flat_map(|s| s.pixels.iter().map(move |p| (p.x, s.row, p.i)))
            .collect();
        let got: Vec<(u32, u32, f64)> = g.pixels.iter().map(|p| (p.x, p.y, p.i)).collect();
        assert_eq!(replay, got);
        let mut last_row = None;
        for s in &trace.scanlines {
            assert!(last_row.is_none_or(|r| s.row == r + 1));
            last_row = Some(s.row);
            assert_eq!(s.ys, s.row as f64 + 0.5);
            for e in [&s.i4, &s.i5] {
                // The slide's weights, recomputed from the recorded endpoints.
                let w1 = (s.ys - e.y2) / (e.y1 - e.y2);
                let w2 = (e.y1 - s.ys) / (e.y1 - e.y2);
                assert_eq!((e.w1, e.w2), (w1, w2));
                assert_eq!(e.i_direct, w1 * e.i1 + w2 * e.i2);
                assert_eq!(e.i1, tri[e.edge[0]].i);
                assert_eq!(e.i2, tri[e.edge[1]].i);
                assert_eq!(e.delta_i, (e.i1 - e.i2) / (e.y1 - e.y2));
                // The edge value is the linear interpolant along the edge.
                let (a, b) = (tri[e.edge[0]], tri[e.edge[1]]);
                let t = (s.ys - a.y) / (b.y - a.y);
                assert!((e.i - (a.i + t * (b.i - a.i))).abs() < 1e-14);
                assert!((e.x - (a.x + t * (b.x - a.x))).abs() < 1e-12);
                if eval == Evaluation::Direct {
                    assert!(!e.stepped);
                    assert_eq!(e.i, e.i_direct);
                }
            }
            assert!(s.i4.x <= s.i5.x);
            for p in &s.pixels {
                assert_eq!(p.xp, p.x as f64 + 0.5);
                assert!(s.i4.x - 1e-12 <= p.xp && p.xp < s.i5.x + 1e-12);
                let w = s.i5.x - s.i4.x;
                assert_eq!(p.w4, (s.i5.x - p.xp) / w);
                assert_eq!(p.w5, (p.xp - s.i4.x) / w);
                assert!((p.i_direct - (p.w4 * s.i4.i_direct + p.w5 * s.i5.i_direct)).abs() < 1e-15);
            }
        }
        // The record survives the trip to JSON and back (the widget's format); serde_json's
        // default float parser may differ from the printed value in the last bit.
        let json = serde_json::to_string(&trace).unwrap();
        let back: gouraud::Trace = serde_json::from_str(&json).unwrap();
        assert_eq!(back.scanlines.len(), trace.scanlines.len());
        for (a, b) in back.scanlines.iter().zip(&trace.scanlines) {
            assert_eq!((a.row, a.i4.edge, a.i5.edge), (b.row, b.i4.edge, b.i5.edge));
            assert_eq!(a.pixels.len(), b.pixels.len());
            for (p, q) in a.pixels.iter().zip(&b.pixels) {
                assert_eq!(p.x, q.x);
                assert!((p.i - q.i).abs() <= 1e-15 && (a.i4.i - b.i4.i).abs() <= 1e-15);
            }
        }
    }
}

#[test]
fn incremental_trace_steps_along_each_edge() {
    let tri = [v(3.5, 1.25, 0.9), v(14.0, 6.5, 0.1), v(1.0, 11.5, 0.5)];
    let g = gouraud::rasterize(&tri, 16, 14, Evaluation::Incremental, true).unwrap();
    let s = &g.trace.unwrap().scanlines;
    assert!(!s[0].i4.stepped && !s[0].i5.stepped);
    for k in 1..s.len() {
        for (prev, cur) in [(&s[k - 1].i4, &s[k].i4), (&s[k - 1].i5, &s[k].i5)] {
            if prev.edge == cur.edge {
                assert!(cur.stepped);
                assert_eq!(cur.i, prev.i + cur.delta_i);
            } else {
                assert!(!cur.stepped);
                assert_eq!(cur.i, cur.i_direct);
            }
        }
        for j in 1..s[k].pixels.len() {
            assert_eq!(s[k].pixels[j].i, s[k].pixels[j - 1].i + s[k].delta_ip);
        }
    }
}

#[test]
fn bad_gouraud_input_is_an_error_naming_the_value() {
    let ok = [v(0.0, 0.0, 1.0), v(10.0, 0.0, 0.0), v(0.0, 10.0, 0.5)];
    let mut nan = ok;
    nan[1].y = f64::NAN;
    let e = gouraud::rasterize(&nan, 8, 8, Evaluation::Direct, false).unwrap_err();
    assert!(e.to_string().starts_with("tri[1].y:"), "{e}");
    let mut huge = ok;
    huge[2].x = 1e300;
    assert!(gouraud::rasterize(&huge, 8, 8, Evaluation::Direct, false).is_err());
    let mut inf_i = ok;
    inf_i[0].i = f64::INFINITY;
    assert!(gouraud::rasterize(&inf_i, 8, 8, Evaluation::Direct, false).is_err());
    assert!(gouraud::rasterize(&ok, 0, 8, Evaluation::Direct, false).is_err());
    assert!(gouraud::rasterize(&ok, 8, 0, Evaluation::Direct, false).is_err());
    assert!(gouraud::rasterize(&ok, 65_536, 65_536, Evaluation::Direct, false).is_err());
    // The largest accepted coordinates still give finite values.
    let edge = [v(-1e15, -1e15, 1.0), v(1e15, -1e15, 0.0), v(0.0, 1e15, 0.5)];
    let g = gouraud::rasterize(&edge, 8, 8, Evaluation::Incremental, false).unwrap();
    assert_eq!(g.pixels.len(), 64);
    assert!(g.pixels.iter().all(|p| p.i.is_finite()));
}

// ---------------------------------------------------------------------------------------------
// The 3D renderer

/// A camera on the +z axis looking at the origin (down −z), y up, 90° field of view.
fn front_camera() -> Camera {
    Camera {
        position: [0.0, 0.0, 5.0],
        look_at: [0.0, 0.0, 0.0],
        up: [0.0, 1.0, 0.0],
        fov_deg: 90.0,
        near: 0.01,
    }
}

/// Renders `mesh` head-on with [`front_camera`], back faces culled or not.
fn head_on(mesh: &Mesh, model: &Model, s: Shading, cull: bool, w: u32, h: u32) -> Frame {
    let opts = Options {
        cull_back_faces: cull,
    };
    render(mesh, &front_camera(), model, s, &opts, w, h).unwrap()
}

fn plain_light(ks: f64) -> Model {
    let material = Material {
        ka: Rgb::grey(0.1),
        kd: Rgb::grey(0.7),
        ks: Rgb::grey(ks),
        ns: 20.0,
        ..Material::default()
    };
    Model {
        lighting: Lighting::new(
            Rgb::grey(1.0),
            &[Light::Directional {
                direction: [0.3, 0.4, 1.0],
                intensity: Rgb::grey(1.0),
            }],
            Specular::Blinn,
            Passes::default(),
        ),
        material: material.coefficients(),
    }
}

/// A subdivided square in the plane z = z0 facing +z, `n × n` cells, with a chosen diagonal per
/// cell and its own normals all +z.
fn plane(half: f32, z0: f32, n: u32) -> Mesh {
    let mut pos = Vec::new();
    for j in 0..=n {
        for i in 0..=n {
            let s = |k: u32| -half + 2.0 * half * k as f32 / n as f32;
            pos.push(Vec3::new(s(i), s(j), z0));
        }
    }
    let mut tris = Vec::new();
    let at = |i: u32, j: u32| j * (n + 1) + i;
    for j in 0..n {
        for i in 0..n {
            let (a, b, c, e) = (at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
            if (i * 7 + j * 3) % 2 == 0 {
                tris.extend([[a, b, c], [a, c, e]]);
            } else {
                tris.extend([[a, b, e], [b, c, e]]);
            }
        }
    }
    Mesh::from_triangles(pos, tris)
}

#[test]
fn a_subdivided_plane_draws_every_pixel_exactly_once() {
    // Each pixel is covered once: no depth test ever fails on a single plane (no double
    // writes) and there is no gap (every pixel is drawn, the plane overfills the view).
    let mesh = plane(20.0, 0.0, 17);
    let f = head_on(&mesh, &plain_light(0.0), Shading::Flat, true, 61, 47);
    assert_eq!(f.stats.depth_rejected, 0);
    assert_eq!(f.stats.fragments, 61 * 47);
    assert!(f.covered.iter().all(|&c| c));
}

#[test]
fn a_plane_through_the_camera_is_clipped_at_the_near_plane_without_gaps() {
    // A floor that runs from far in front of the camera to behind it.
    let mut mesh = plane(30.0, 0.0, 9);
    for p in &mut mesh.positions {
        *p = Vec3::new(p.x, -1.0, p.y); // the plane y = −1, spanning z ∈ [−30, 30]
    }
    // Face up (+y): reorder so the front faces the camera above it.
    for t in &mut mesh.triangles {
        t.swap(1, 2);
    }
    mesh.average_normals();
    let cam = Camera {
        position: [0.0, 0.0, 0.0],
        look_at: [0.0, -0.3, -1.0],
        up: [0.0, 1.0, 0.0],
        fov_deg: 90.0,
        near: 0.05,
    };
    let f = render(
        &mesh,
        &cam,
        &plain_light(0.3),
        Shading::Phong,
        &Options::default(),
        64,
        48,
    )
    .unwrap();
    assert!(f.stats.near_clipped > 0);
    assert_eq!(f.stats.depth_rejected, 0);
    assert!(f.intensities.iter().all(|i| i.is_finite()));
    // The bottom row sees the floor everywhere: no crack at the clipped triangles.
    assert!((0..64).all(|x| f.covered[(47 * 64 + x) as usize]));
    assert_eq!(
        f.stats.fragments,
        f.covered.iter().filter(|&&c| c).count() as u64
    );
}

#[test]
fn flat_gouraud_and_phong_agree_on_a_plane_with_constant_normals() {
    // With one normal everywhere and a directional light without highlight, every method gives
    // the same intensity k_a I_a + k_d (N·L) at every pixel.
    let mesh = plane(20.0, 0.0, 5);
    let l = Vec3::new(0.3, 0.4, 1.0).normalize();
    let want = 0.1 + 0.7 * l.z;
    for s in [
        Shading::Flat,
        Shading::Gouraud,
        Shading::Phong,
        Shading::Exact,
    ] {
        let f = head_on(&mesh, &plain_light(0.0), s, true, 20, 20);
        for k in 0..f.intensities.len() {
            let i = grey(&f, k);
            assert!((i - want).abs() < 1e-5, "{s:?}: {i} vs {want}");
        }
    }
}

#[test]
fn gouraud_in_3d_interpolates_vertex_intensities_linearly_in_screen_space() {
    // A triangle in the plane z = 0 seen head-on; three vertex normals give three different
    // vertex intensities; the pixels must be their screen-space linear interpolant.
    let pos = vec![
        Vec3::new(-4.0, -3.0, 0.0),
        Vec3::new(4.0, -2.0, 0.0),
        Vec3::new(-1.0, 4.0, 0.0),
    ];
    let mut mesh = Mesh::from_triangles(pos.clone(), vec![[0, 1, 2]]);
    mesh.normals = vec![
        Vec3::new(0.5, 0.0, 1.0).normalize(),
        Vec3::new(-0.3, 0.6, 1.0).normalize(),
        Vec3::Z,
    ];
    let model = plain_light(0.0);
    let cam = front_camera();
    let (w, h) = (50u32, 50u32);
    let f = render(
        &mesh,
        &cam,
        &model,
        Shading::Gouraud,
        &Options::default(),
        w,
        h,
    )
    .unwrap();
    let proj = cam.projection(w, h);
    let tri: [Vertex; 3] = std::array::from_fn(|k| {
        let (x, y, _) = proj.to_screen(proj.to_view(pos[k]));
        v(
            x,
            y,
            model.intensity(pos[k], mesh.normals[k], cam.eye()) as f64,
        )
    });
    let mut n = 0;
    for k in 0..(w * h) as usize {
        if f.covered[k] {
            n += 1;
            let want = barycentric(
                &tri,
                (k as u32 % w) as f64 + 0.5,
                (k as u32 / w) as f64 + 0.5,
            );
            assert!((grey(&f, k) as f64 - want).abs() < 1e-5);
        }
    }
    assert!(n > 200);
}

#[test]
fn back_facing_triangles_are_culled_or_drawn_as_asked() {
    // Wound clockwise seen from the camera: its front faces away.
    let mesh = Mesh::from_triangles(
        vec![
            Vec3::new(-2.0, -2.0, 0.0),
            Vec3::new(0.0, 2.0, 0.0),
            Vec3::new(2.0, -2.0, 0.0),
        ],
        vec![[0, 1, 2]],
    );
    let model = plain_light(0.5);
    let culled = head_on(&mesh, &model, Shading::Phong, true, 16, 16);
    assert_eq!(culled.stats.back_facing_culled, 1);
    assert!(culled.covered.iter().all(|&c| !c));
    let drawn = head_on(&mesh, &model, Shading::Phong, false, 16, 16);
    assert!(drawn.covered.iter().any(|&c| c));
    // Its normal points away from the light: only the ambient term remains.
    for (k, &c) in drawn.covered.iter().enumerate() {
        if c {
            assert!((grey(&drawn, k) - 0.1).abs() < 1e-6);
        }
    }
}

#[test]
fn degenerate_meshes_give_finite_frames() {
    let cam = front_camera();
    let model = plain_light(0.5);
    // Zero-area triangles, zero normals, opposite normals that cancel when interpolated,
    // vertices at ±10⁷ and behind the camera.
    let pos = vec![
        Vec3::new(0.0, 0.0, 0.0),
        Vec3::new(1.0, 1.0, 0.0),
        Vec3::new(2.0, 2.0, 0.0),
        Vec3::new(-3.0, -3.0, 0.0),
        Vec3::new(3.0, -3.0, 0.0),
        Vec3::new(0.0, 3.0, 0.0),
        Vec3::new(-1e7, -1e7, -1.0),
        Vec3::new(1e7, -1e7, -1.0),
        Vec3::new(0.0, 1e7, 20.0),
    ];
    let mut mesh = Mesh::from_triangles(pos, vec![[0, 1, 2], [3, 4, 5], [6, 7, 8], [0, 0, 0]]);
    mesh.normals[3] = Vec3::ZERO;
    mesh.normals[4] = Vec3::Z;
    mesh.normals[5] = -Vec3::Z;
    for s in Shading::ALL {
        for cull in [true, false] {
            let f = render(
                &mesh,
                &cam,
                &model,
                s,
                &Options {
                    cull_back_faces: cull,
                },
                32,
                32,
            )
            .unwrap();
            assert!(f.intensities.iter().all(|i| i.is_finite()), "{s:?}");
            assert_eq!(f.stats.degenerate, 2);
            assert!(f.covered.iter().any(|&c| c));
        }
    }
    // An inconsistent mesh is an error, not a panic.
    let fails =
        |m: &Mesh| render(m, &cam, &model, Shading::Phong, &Options::default(), 8, 8).is_err();
    let mut bad = mesh.clone();
    bad.normals.pop();
    assert!(fails(&bad));
    let mut bad = mesh.clone();
    bad.triangles.push([0, 1, 99]);
    bad.parts.push(0);
    assert!(fails(&bad));
    let mut bad = mesh;
    bad.positions[0].x = f32::NAN;
    assert!(fails(&bad));
}

#[test]
fn bad_renderer_parameters_are_errors() {
    let mesh = plane(1.0, 0.0, 1);
    let model = plain_light(0.0);
    let opts = Options::default();
    assert!(render(&mesh, &front_camera(), &model, Shading::Flat, &opts, 0, 8).is_err());
    assert!(render(
        &mesh,
        &front_camera(),
        &model,
        Shading::Flat,
        &opts,
        8,
        5000
    )
    .is_err());
    let mut cam = front_camera();
    cam.look_at = cam.position;
    assert!(render(&mesh, &cam, &model, Shading::Flat, &opts, 8, 8).is_err());
    let mut cam = front_camera();
    cam.fov_deg = f64::NAN;
    assert!(render(&mesh, &cam, &model, Shading::Flat, &opts, 8, 8).is_err());
    // A degenerate `up` still gives a view (documented fallback).
    let mut cam = front_camera();
    cam.up = [0.0, 0.0, 1.0];
    let f = render(&mesh, &cam, &model, Shading::Flat, &opts, 8, 8).unwrap();
    assert!(f.covered.iter().any(|&c| c));
}

/// An uncovered pixel whose four neighbours are all covered is a crack between triangles.
fn assert_no_pinholes(f: &Frame) {
    let (w, h) = (f.width, f.height);
    let c = |x: u32, y: u32| f.covered[(y * w + x) as usize];
    for y in 1..h - 1 {
        for x in 1..w - 1 {
            assert!(
                c(x, y) || !(c(x - 1, y) && c(x + 1, y) && c(x, y - 1) && c(x, y + 1)),
                "pinhole at ({x}, {y})"
            );
        }
    }
}

#[test]
fn a_closed_sphere_has_no_pinholes_and_no_double_writes() {
    let mesh = uv_sphere(Vec3::ZERO, 2.0, 37, 19).unwrap();
    let (w, h) = (96u32, 80u32);
    let f = head_on(&mesh, &plain_light(0.4), Shading::Gouraud, true, w, h);
    // With back faces culled, a convex closed mesh covers each pixel at most once.
    assert_eq!(f.stats.depth_rejected, 0);
    assert_no_pinholes(&f);
}

#[test]
fn the_teapot_has_no_pinholes() {
    // Drawn without culling, so the inside shows through the openings; every pixel inside the
    // silhouette is covered.
    let p = Params {
        cull_back_faces: false,
        tessellation: Some(6),
        ..Params::default()
    };
    let (w, h) = (160u32, 160u32);
    let f = p.render(w, h).unwrap();
    assert_no_pinholes(&f);
    assert!(f.intensities.iter().all(|i| i.is_finite()));
}

#[test]
fn shading_methods_rank_as_the_lecture_says_on_a_coarse_sphere() {
    // Against the exact-normal reference: flat is worst, Phong best (slide 35).
    let rmse = |s: Shading| {
        let p = Params {
            mesh: MeshKind::Sphere,
            tessellation: Some(12),
            shading: s,
            ..Params::default()
        };
        compare(&p, 96, 96)
    };
    let (f, g, ph) = (
        rmse(Shading::Flat),
        rmse(Shading::Gouraud),
        rmse(Shading::Phong),
    );
    assert!(f > g && g > ph && ph > 0.0, "{f} {g} {ph}");
    let exact = Params {
        mesh: MeshKind::Sphere,
        shading: Shading::Exact,
        ..Params::default()
    };
    assert_eq!(compare(&exact, 32, 32), 0.0);
}

/// The scene's method against its exact-normal reference: the RMSE.
fn compare(p: &Params, w: u32, h: u32) -> f64 {
    let mesh = p.build_mesh().unwrap();
    let frame = p.render_mesh(&mesh, p.shading, w, h, Rows::all(h)).unwrap();
    let reference = p
        .render_mesh(&mesh, Shading::Exact, w, h, Rows::all(h))
        .unwrap();
    compare_frames(frame, reference).rmse
}

/// The wide framing (for the 2:1 image of the Mach-band widget) shows every mesh kind whole,
/// with a margin on every side, and larger than the square framing does in that image.
#[test]
fn the_wide_framing_fills_a_wide_image_with_the_whole_mesh() {
    use illum::scene::polygon::Framing;
    let (w, h) = (400u32, 200u32);
    for mesh in [MeshKind::Sphere, MeshKind::Cylinder, MeshKind::Teapot] {
        let coverage = |framing| {
            let p = Params {
                mesh,
                framing,
                ..Params::default()
            };
            let f = p.render(w, h).unwrap();
            let at = |x: u32, y: u32| f.covered[(y * w + x) as usize];
            let border = (0..w).any(|x| at(x, 0) || at(x, h - 1))
                || (0..h).any(|y| at(0, y) || at(w - 1, y));
            (f.covered.iter().filter(|&&c| c).count(), border)
        };
        let (wide, wide_border) = coverage(Framing::Wide);
        let (square, _) = coverage(Framing::Square);
        assert!(!wide_border, "{mesh:?}: the wide framing cuts the mesh off");
        assert!(
            wide > square,
            "{mesh:?}: wide {wide} px, square {square} px"
        );
    }
    // A camera given wins over the framing.
    let p = Params {
        framing: Framing::Wide,
        camera: Some(Camera::default()),
        ..Params::default()
    };
    assert_eq!(p.camera(), Camera::default());
    assert_eq!(
        Params::default().camera(),
        Params::framing(MeshKind::Teapot, Framing::Square)
    );
}

#[test]
fn scene_parameters_are_validated_by_name() {
    #[allow(non_snake_case)]
    mod Params {
        pub fn from_json(t: &str) -> Result<super::Params, illum::Error> {
            illum::spec::parse("polygon-scene", t)
        }
    }
    assert!(Params::from_json("{}").is_ok());
    let e = Params::from_json(r#"{"tessellation": 0}"#).unwrap_err();
    assert!(e.to_string().starts_with("tessellation:"), "{e}");
    let e = Params::from_json(r#"{"mesh": "sphere", "tessellation": 2}"#).unwrap_err();
    assert!(e.to_string().starts_with("tessellation:"), "{e}");
    assert!(Params::from_json(r#"{"shading": "toon"}"#).is_err());
    let e = Params::from_json(r#"{"framing": "tall"}"#).unwrap_err();
    assert!(e.to_string().starts_with("framing:"), "{e}");
    assert!(Params::from_json(r#"{"bogus": 1}"#).is_err());
    let e = Params::from_json(r#"{"illumination": {"material": {"kd": 2}}}"#).unwrap_err();
    assert!(
        e.to_string().starts_with("illumination.material.kd:"),
        "{e}"
    );
    let e = Params::from_json(r#"{"camera": {"fov_deg": 0}}"#).unwrap_err();
    assert!(e.to_string().starts_with("camera.fov_deg:"), "{e}");
    assert_eq!(Shading::from_name("gouraud").unwrap(), Shading::Gouraud);
    assert!(Shading::from_name("x").is_err());
}

#[test]
fn the_trace_records_the_worst_incremental_deviation_so_far() {
    // A long, steep triangle: the incremental form drifts a little from the direct one.
    let tri = [
        v(0.3, 0.7, 0.93),
        v(250.1, 90.4, 0.11),
        v(30.9, 199.2, 0.57),
    ];
    let g = gouraud::rasterize(&tri, 256, 200, Evaluation::Incremental, true).unwrap();
    let t = g.trace.unwrap();
    let mut worst = 0f64;
    let mut prev = 0f64;
    for s in &t.scanlines {
        worst = worst
            .max((s.i4.i - s.i4.i_direct).abs())
            .max((s.i5.i - s.i5.i_direct).abs());
        assert_eq!(s.worst_so_far, worst);
        for p in &s.pixels {
            worst = worst.max((p.i - p.i_direct).abs());
            assert_eq!(p.worst_so_far, worst);
            assert!(p.worst_so_far >= prev);
            prev = p.worst_so_far;
        }
    }
    assert!(
        worst > 0.0 && worst <= g.bound,
        "{worst} vs bound {}",
        g.bound
    );
    let direct = gouraud::rasterize(&tri, 256, 200, Evaluation::Direct, true).unwrap();
    assert!(direct
        .trace
        .unwrap()
        .scanlines
        .iter()
        .flat_map(|s| &s.pixels)
        .all(|p| p.worst_so_far == 0.0));
}
