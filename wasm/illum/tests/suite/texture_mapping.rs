//! The mapping chain against hand-derived values: `M_T` and its inverse, the quarter cylinder of
//! the slides and its inverse over the whole surface including its edges, perspective-correct
//! interpolation against the projected 3D segment, and forward scanning's holes counted against
//! a closed-form count.

use glam::{DVec2, DVec3};
use illum::sample::Rng;
use illum::texture::filter::Method;
use illum::texture::perspective::perspective_weights;
use illum::texture::scanning::{
    forward_scan, inverse_scan, trace_pixel, MappedSurface, MappingStep, View,
};
use illum::texture::{
    PerspectiveSpan, Prepared, QuarterCylinder, SpanEnd, Texture, TextureSurface, Wrap,
};
use std::f64::consts::{FRAC_PI_2, FRAC_PI_3, FRAC_PI_4, FRAC_PI_6};

// ---------------------------------------------------------------------------------------------
// M_T

#[test]
fn texture_surface_inverse_round_trips() {
    let mut rng = Rng::new(17);
    for _ in 0..500 {
        let mut c = || rng.next_f64() * 20.0 - 10.0;
        let m = TextureSurface {
            a_u: c(),
            b_u: c(),
            c_u: c(),
            a_v: c(),
            b_v: c(),
            c_v: c(),
        };
        // Skip maps too close to singular for the round trip to be well conditioned.
        let det = m.a_u * m.b_v - m.b_u * m.a_v;
        if det.abs() < 1.0 {
            continue;
        }
        let inv = m.inverse().unwrap();
        let (s, t) = (rng.next_f64(), rng.next_f64());
        let (u, v) = m.apply(s, t);
        // Cramer's rule written out here, independently of the core's form.
        let s_want = (m.b_v * (u - m.c_u) - m.b_u * (v - m.c_v)) / det;
        let t_want = (m.a_u * (v - m.c_v) - m.a_v * (u - m.c_u)) / det;
        let (s2, t2) = inv.apply(u, v);
        assert!((s2 - s).abs() < 1e-12 && (t2 - t).abs() < 1e-12);
        assert!((s2 - s_want).abs() < 1e-12 && (t2 - t_want).abs() < 1e-12);
    }
}

// ---------------------------------------------------------------------------------------------
// The quarter cylinder

#[test]
fn cylinder_by_hand() {
    let c = QuarterCylinder::new(2.0, 3.0).unwrap();
    let r2 = 2f64.sqrt();
    let r3 = 3f64.sqrt();
    // (x, y, z) → (u, v, s, t), each derived by hand from u = θ, v = z, s = 2u/π, t = v/h.
    for (p, u, v, s, t) in [
        (DVec3::new(2.0, 0.0, 0.0), 0.0, 0.0, 0.0, 0.0),
        (DVec3::new(0.0, 2.0, 3.0), FRAC_PI_2, 3.0, 1.0, 1.0),
        (DVec3::new(r2, r2, 1.5), FRAC_PI_4, 1.5, 0.5, 0.5),
        (DVec3::new(1.0, r3, 0.75), FRAC_PI_3, 0.75, 2.0 / 3.0, 0.25),
        (DVec3::new(r3, 1.0, 2.25), FRAC_PI_6, 2.25, 1.0 / 3.0, 0.75),
    ] {
        let m = c.to_texture(p).unwrap();
        for (got, want) in [(m.u, u), (m.v, v), (m.s, s), (m.t, t)] {
            assert!(
                (got - want).abs() < 4e-16 * want.abs().max(1.0),
                "{p}: {got} vs {want}"
            );
        }
        let back = c.from_texture(s, t).unwrap();
        assert!(
            (DVec3::from(back.point) - p).length() < 1e-15,
            "{p}: {:?}",
            back.point
        );
        assert!((back.u - u).abs() < 4e-16 && (back.v - v).abs() < 1e-15);
    }
}

#[test]
fn cylinder_edges_keep_their_digits_where_acos_loses_them() {
    let c = QuarterCylinder::new(1.5, 1.0).unwrap();
    let mut acos_worst = 0.0f64;
    for k in 1..=15 {
        let theta = 10f64.powi(-k);
        // A point at angle θ from the x-axis edge.
        let p = DVec3::new(1.5 * theta.cos(), 1.5 * theta.sin(), 0.5);
        let m = c.to_texture(p).unwrap();
        let s_true = theta / FRAC_PI_2;
        assert!(
            (m.s - s_true).abs() <= 4e-16 * s_true,
            "θ = {theta}: s = {}",
            m.s
        );
        // The slide's cos⁻¹(x/r) loses half the digits: from θ = 10⁻⁸ on, cos θ rounds to 1
        // and it gives 0.
        let u_acos = c.u_acos(p);
        if k >= 8 {
            assert_eq!(u_acos, 0.0, "θ = {theta}");
        }
        acos_worst = acos_worst.max((u_acos - theta).abs() / theta);
        // At the other edge (θ = π/2 − 10⁻ᵏ), s is near 1, where its spacing is 1.1·10⁻¹⁶.
        let q = DVec3::new(1.5 * theta.sin(), 1.5 * theta.cos(), 0.5);
        let m = c.to_texture(q).unwrap();
        assert!(
            (m.s - (1.0 - s_true)).abs() <= 4.5e-16,
            "π/2 − {theta}: s = {}",
            m.s
        );
    }
    assert_eq!(acos_worst, 1.0);
    // From the texture side the small coordinate keeps its relative precision at both edges:
    // s = 1 − 2⁻⁴⁰ is exact, and so is 1 − s.
    let back = c.from_texture(1.0 - 2f64.powi(-40), 0.25).unwrap();
    let x_true = 1.5 * (2f64.powi(-40) * FRAC_PI_2).sin();
    assert!((back.point[0] - x_true).abs() <= 2.0 * f64::EPSILON * x_true);
    let back = c.from_texture(2f64.powi(-40), 0.25).unwrap();
    assert!((back.point[1] - x_true).abs() <= 2.0 * f64::EPSILON * x_true);
    // Round trip over the whole surface: s → point → s within a few units of the last place.
    let mut rng = Rng::new(2);
    for _ in 0..10_000 {
        let (s, t) = (rng.next_f64(), rng.next_f64());
        let m = c.from_texture(s, t).unwrap();
        let b = c.to_texture(DVec3::from(m.point)).unwrap();
        assert!((b.s - s).abs() <= 4.0 * f64::EPSILON * s.max(0.5 * f64::EPSILON.sqrt()));
        assert!((b.t - t).abs() <= 2.0 * f64::EPSILON);
    }
}

#[test]
fn cylinder_tolerance_accepts_printed_points_and_refuses_real_offsets() {
    let c = QuarterCylinder::new(1.0, 2.0).unwrap();
    // cos 30°, sin 30° printed with six significant digits.
    let m = c.to_texture(DVec3::new(0.866025, 0.5, 1.0)).unwrap();
    assert!((m.s - 1.0 / 3.0).abs() < 1e-6);
    for p in [
        DVec3::new(0.867, 0.5, 1.0),
        DVec3::new(0.0, -1.0, 1.0),
        DVec3::new(1.0, 0.0, 2.01),
    ] {
        assert!(c.to_texture(p).is_err(), "{p}");
    }
}

#[test]
fn cylinder_ray_hits_where_the_geometry_says() {
    let c = QuarterCylinder::new(1.0, 1.0).unwrap();
    // From (3, 3, 0.5) towards the axis: the hit is at θ = 45°, distance 3√2 − 1.
    let dir = DVec3::new(-1.0, -1.0, 0.0).normalize();
    let (lambda, (u, v)) = c.intersect(DVec3::new(3.0, 3.0, 0.5), dir).unwrap();
    assert!((lambda - (18f64.sqrt() - 1.0)).abs() < 1e-14);
    assert!((u - FRAC_PI_4).abs() < 1e-15 && v == 0.5);
    // From inside the full cylinder, looking out into the quarter: the concave side.
    let (lambda, (u, _)) = c
        .intersect(DVec3::new(0.0, 0.0, 0.5), DVec3::new(0.0, 1.0, 0.0))
        .unwrap();
    assert!((lambda - 1.0).abs() < 1e-15 && (u - FRAC_PI_2).abs() < 1e-15);
    // Missing, parallel to the axis, or in the wrong quarter.
    assert!(c
        .intersect(DVec3::new(3.0, 3.0, 0.5), DVec3::new(0.0, 0.0, 1.0))
        .is_none());
    assert!(c
        .intersect(DVec3::new(-3.0, 0.5, 0.5), DVec3::new(-1.0, 0.0, 0.0))
        .is_none());
    // Through the full cylinder at y = −½: both crossings lie outside the quarter.
    assert!(c.intersect(DVec3::new(-3.0, -0.5, 0.5), DVec3::X).is_none());
    // From the third quadrant diagonally: the far crossing is the quarter's concave side.
    let (lambda, (u, _)) = c.intersect(DVec3::new(-3.0, -3.0, 0.5), -dir).unwrap();
    assert!((lambda - (18f64.sqrt() + 1.0)).abs() < 1e-14 && (u - FRAC_PI_4).abs() < 1e-15);
    assert!(c.intersect(DVec3::new(3.0, 3.0, 5.0), dir).is_none());
}

// ---------------------------------------------------------------------------------------------
// Perspective-correct interpolation

#[test]
fn perspective_span_follows_the_projected_segment() {
    // Camera at the origin looking down −z, focal length 1: x_screen = X / (−Z). The segment
    // from P0 = (−1, 0, −2) to P1 = (3, 0, −10) carries (s, t) from (0, 0) to (1, 2).
    let (p0, p1) = (DVec3::new(-1.0, 0.0, -2.0), DVec3::new(3.0, 0.0, -10.0));
    let (st0, st1) = (DVec2::ZERO, DVec2::new(1.0, 2.0));
    let span = PerspectiveSpan::new(
        &SpanEnd {
            x: p0.x / -p0.z,
            st: st0,
            w: -p0.z,
        },
        &SpanEnd {
            x: p1.x / -p1.z,
            st: st1,
            w: -p1.z,
        },
    )
    .unwrap();
    let d = p1 - p0;
    let mut worst_affine = 0.0f64;
    for k in 0..=20 {
        let x = -0.5 + 0.8 * k as f64 / 20.0;
        // Solve x·(−Z0 − β ΔZ) = X0 + β ΔX for the segment parameter β.
        let beta = (-x * p0.z - p0.x) / (d.x + x * d.z);
        let want = st0 + beta * (st1 - st0);
        let (got, deriv) = span.at_with_derivative(x);
        assert!((got - want).length() < 1e-14, "x = {x}: {got} vs {want}");
        let dbeta = (-p0.z * d.x + p0.x * d.z) / (d.x + x * d.z).powi(2);
        assert!((deriv - dbeta * (st1 - st0)).length() < 1e-12 * dbeta.abs().max(1.0));
        worst_affine = worst_affine.max((span.affine(x) - want).length());
    }
    // The screen-linear form is visibly wrong in the middle (by ~0.5 in t here).
    assert!(worst_affine > 0.4, "{worst_affine}");
    // Barycentric weights: the same closed form for a triangle's edge (third weight zero).
    let x = 0.1;
    let alpha = (x + 0.5) / 0.8;
    let b = perspective_weights([1.0 - alpha, alpha, 0.0], [2.0, 10.0, 1.0]);
    let beta = (-x * p0.z - p0.x) / (d.x + x * d.z);
    assert!((b[1] - beta).abs() < 1e-14 && b[2] == 0.0);
}

// ---------------------------------------------------------------------------------------------
// Forward against inverse scanning

/// A square [−1, 1]² at z = 0 seen head-on from (0, 0, 2) by an 80 × 80 camera whose focal
/// length is 64 pixels: it covers exactly pixels 8 ..= 71 in x and y (x = 40 + 32 X).
fn head_on() -> (View, MappedSurface) {
    let view = View {
        eye: [0.0, 0.0, 2.0],
        look_at: [0.0, 0.0, 0.0],
        up: [0.0, 1.0, 0.0],
        fov_deg: 2.0 * (40.0f64 / 64.0).atan().to_degrees(),
        width: 80,
        height: 80,
    };
    let plane = MappedSurface::Plane {
        origin: [-1.0, -1.0, 0.0],
        edge_u: [2.0, 0.0, 0.0],
        edge_v: [0.0, 2.0, 0.0],
    };
    (view, plane)
}

#[test]
fn forward_scanning_leaves_the_holes_counted_by_hand() {
    let (view, plane) = head_on();
    let m_t = TextureSurface::default();
    // 20 × 20 texels over 64 × 64 pixels: centres 3.2 pixels apart, so every texel lands in its
    // own pixel — 400 written, 64² − 400 = 3696 holes.
    let coarse = Texture::from_fn(20, 20, |i, j| (i + 20 * j) as f32 / 400.0).unwrap();
    let f = forward_scan(&coarse, &m_t, &plane, &view).unwrap();
    assert_eq!(f.stats.pixels_covered, 4096);
    assert_eq!(f.stats.pixels_hit, 400);
    assert_eq!(f.stats.holes, 3696);
    assert_eq!(f.stats.overdraw, 0);
    // 256 × 256 texels: 4 × 4 land in every pixel — no holes, and 256² − 64² splats wasted.
    let fine = Texture::from_fn(256, 256, |i, _| i as f32).unwrap();
    let f = forward_scan(&fine, &m_t, &plane, &view).unwrap();
    assert_eq!(f.stats.holes, 0);
    assert_eq!(f.stats.pixels_hit, 4096);
    assert_eq!(f.stats.overdraw, 65536 - 4096);
    // Inverse scanning of the coarse texture covers every covered pixel, with the texel under
    // its centre: u = (x + ½ − 8)/64, i = ⌊20 u⌋; v = (72 − (y + ½))/64, j = ⌊20 v⌋.
    let p = Prepared::new(coarse.clone(), Wrap::Clamp, Method::Nearest);
    let inv = inverse_scan(&p, &m_t, &plane, &view).unwrap();
    assert_eq!(inv.stats.covered, 4096);
    for y in 0..80u32 {
        for x in 0..80u32 {
            let k = (y * 80 + x) as usize;
            let inside = (8..72).contains(&x) && (8..72).contains(&y);
            assert_eq!(inv.covered[k], inside, "({x}, {y})");
            if inside {
                let i = ((x as f64 + 0.5 - 8.0) / 64.0 * 20.0).floor() as usize;
                let j = ((72.0 - (y as f64 + 0.5)) / 64.0 * 20.0).floor() as usize;
                assert_eq!(inv.values[k], coarse.get(i, j), "({x}, {y})");
            }
        }
    }
}

#[test]
fn the_cylinder_scanned_both_ways() {
    let view = View::default();
    let surface = MappedSurface::QuarterCylinder {
        radius: 1.0,
        height: 1.0,
    };
    let m_t = surface.natural_m_t();
    let coarse = Texture::from_fn(16, 16, |i, j| ((i + j) % 2) as f32).unwrap();
    let f = forward_scan(&coarse, &m_t, &surface, &view).unwrap();
    assert!(f.stats.holes > f.stats.pixels_covered / 2, "{:?}", f.stats);
    let fine = Texture::from_fn(1024, 1024, |i, j| ((i / 64 + j / 64) % 2) as f32).unwrap();
    let f = forward_scan(&fine, &m_t, &surface, &view).unwrap();
    assert_eq!(f.stats.holes, 0, "{:?}", f.stats);
    assert!(f.stats.overdraw > 0);
    let p = Prepared::new(fine, Wrap::Clamp, Method::Mipmap);
    let inv = inverse_scan(&p, &m_t, &surface, &view).unwrap();
    assert_eq!(inv.stats.covered, f.stats.pixels_covered);
    // A traced pixel in the middle of the image lands on the surface with consistent numbers.
    let trace = trace_pixel(&view, &surface, &m_t, DVec2::new(64.5, 64.5)).unwrap();
    let mut point = None;
    let mut st = None;
    for s in &trace.steps {
        match s {
            MappingStep::SurfacePoint { point: p, .. } => point = Some(DVec3::from(*p)),
            MappingStep::SurfaceParams { u, u_acos, .. } => {
                assert!((u - u_acos.unwrap()).abs() < 1e-6);
            }
            MappingStep::TextureCoords { s, t, inside } => {
                assert!(inside);
                st = Some((*s, *t));
            }
            _ => {}
        }
    }
    let m = QuarterCylinder::new(1.0, 1.0)
        .unwrap()
        .to_texture(point.unwrap())
        .unwrap();
    let (s, t) = st.unwrap();
    assert!((m.s - s).abs() < 1e-12 && (m.t - t).abs() < 1e-12);
}

#[test]
fn bad_scans_are_errors() {
    let (view, plane) = head_on();
    let t = Texture::from_fn(4, 4, |_, _| 0.5f32).unwrap();
    let singular = TextureSurface {
        a_u: 1.0,
        b_u: 1.0,
        c_u: 0.0,
        a_v: 1.0,
        b_v: 1.0,
        c_v: 0.0,
    };
    assert!(forward_scan(&t, &singular, &plane, &view).is_err());
    let flat = MappedSurface::Plane {
        origin: [0.0; 3],
        edge_u: [1.0, 0.0, 0.0],
        edge_v: [2.0, 0.0, 0.0],
    };
    let e = forward_scan(&t, &TextureSurface::default(), &flat, &view).unwrap_err();
    assert!(e.to_string().starts_with("surface.edge_v"), "{e}");
    let blind = View {
        look_at: view.eye,
        ..view
    };
    assert!(forward_scan(&t, &TextureSurface::default(), &plane, &blind).is_err());
}
