//! Bump and displacement mapping: the slide's N' against the exact normal of an analytic height
//! field (exact on a plane up to the finite differences, which converge at second order; off by
//! the dropped b·n_u term on a curved surface, in proportion to b/R), zero-gradient and very
//! steep maps, a bump on the silhouette, the repairs of the four problems, and displacement
//! against the exact displaced outline.

use glam::{DVec3, Vec2, Vec3};
use illum::geometry::uv_sphere;
use illum::measure::{self, InstantClock};
use illum::texture::bump::{
    back_side_factor, bump_normal, bump_normal_at, face_viewer, height_field_shadow, parallax_uv,
    trace_bump, BumpMap, BumpStep,
};
use illum::texture::displacement::{
    self, displace, exact_outline, grid, silhouette_radii, DisplaceStats,
};
use illum::texture::{Texture, Wrap};
use std::collections::HashSet;
use std::f64::consts::TAU;

const A: f64 = 0.05;

/// The analytic height field b = A sin(2πu) cos(2πv) and its exact partial derivatives.
fn b(u: f64, v: f64) -> (f64, f64, f64) {
    (
        A * (TAU * u).sin() * (TAU * v).cos(),
        A * TAU * (TAU * u).cos() * (TAU * v).cos(),
        -A * TAU * (TAU * u).sin() * (TAU * v).sin(),
    )
}

fn angle(a: DVec3, b: DVec3) -> f64 {
    a.cross(b).length().atan2(a.dot(b))
}

fn raster_bump(w: u32) -> BumpMap {
    // Texel (i, j) holds b at its centre ((i + ½)/W, (j + ½)/W).
    let t = Texture::from_fn(w, w, |i, j| {
        b((i as f64 + 0.5) / w as f64, (j as f64 + 0.5) / w as f64).0 as f32
    })
    .unwrap();
    BumpMap::new(t, 1.0, Wrap::Repeat).unwrap()
}

#[test]
fn plane_bump_normals_converge_to_the_exact_height_field_normals() {
    // P = (u, v, 0): the bumped surface (u, v, b) has the exact normal (−b_u, −b_v, 1).
    let mut errors = Vec::new();
    for w in [16u32, 32, 64, 128] {
        let bump = raster_bump(w);
        let mut worst = 0.0f64;
        for k in 0..400 {
            let (u, v) = (
                (k % 20) as f64 / 20.0 + 0.013,
                (k / 20) as f64 / 20.0 + 0.029,
            );
            let (_, bu, bv) = b(u, v);
            let exact = DVec3::new(-bu, -bv, 1.0);
            let n = bump_normal_at(&bump, Vec3::X, Vec3::Y, Vec2::new(u as f32, v as f32));
            worst = worst.max(angle(n.as_dvec3(), exact));
        }
        errors.push(worst);
    }
    // Central differences and bilinear interpolation are both second order: halving the texel
    // quarters the error.
    for k in 1..errors.len() {
        let ratio = errors[k - 1] / errors[k];
        assert!((3.0..5.0).contains(&ratio), "{errors:?}");
    }
    assert!(errors[3] < 2e-3, "{errors:?}");
}

#[test]
fn curved_surface_error_is_the_dropped_b_n_u_term() {
    // A cylinder by arc length: P(u, v) = (R cos(u/R), R sin(u/R), v), P_u a unit tangent,
    // n_u = P_u/R. The exact bumped normal keeps b·n_u: (P_u (1 + b/R) + b_u n) × (P_v + b_v n).
    let err = |r: f64| {
        let mut worst = 0.0f64;
        for k in 0..200 {
            let (u, v) = (k as f64 * 0.0137, (k % 17) as f64 * 0.061);
            let (bb, bu, bv) = b(u, v);
            let phi = u / r;
            let n = DVec3::new(phi.cos(), phi.sin(), 0.0);
            let pu = DVec3::new(-phi.sin(), phi.cos(), 0.0);
            let pv = DVec3::Z;
            let exact = (pu * (1.0 + bb / r) + bu * n).cross(pv + bv * n);
            let slide = bump_normal(
                pu.as_vec3(),
                pv.as_vec3(),
                n.as_vec3(),
                bu as f32,
                bv as f32,
            );
            worst = worst.max(angle(slide.as_dvec3(), exact));
        }
        worst
    };
    let (e2, e8) = (err(2.0), err(8.0));
    assert!(e2 > 1e-5, "{e2}");
    assert!((3.5..4.5).contains(&(e2 / e8)), "{e2} {e8}");
}

#[test]
fn zero_gradient_and_very_steep_maps() {
    let flat = BumpMap::new(
        Texture::from_fn(8, 8, |_, _| 0.7f32).unwrap(),
        3.0,
        Wrap::Clamp,
    )
    .unwrap();
    for uv in [
        Vec2::ZERO,
        Vec2::splat(0.5),
        Vec2::ONE,
        Vec2::new(-3.0, 7.0),
    ] {
        assert_eq!(
            bump_normal_at(&flat, Vec3::X * 2.0, Vec3::Y * 0.5, uv),
            Vec3::Z
        );
    }
    // A cliff 0 → 1 between columns 3 and 4, scaled by 10⁴: at u = ½ the samples one texel
    // either side (x = 5 and x = 3) read 1 and 0, so b_u = 10⁴·1/(2/8) = 4·10⁴.
    let cliff = BumpMap::new(
        Texture::from_fn(8, 8, |i, _| if i < 4 { 0.0 } else { 1.0 }).unwrap(),
        1e4,
        Wrap::Clamp,
    )
    .unwrap();
    let uv = Vec2::new(0.5, 0.5);
    let (bu, bv) = cliff.gradient(uv);
    assert!((bu - 4e4).abs() < 1e-2 && bv == 0.0, "{bu}");
    let n = bump_normal_at(&cliff, Vec3::X, Vec3::Y, uv);
    assert!(
        n.is_finite() && (n.length() - 1.0).abs() < 1e-6 && n.x < -0.999,
        "{n}"
    );
    // At a clamped edge the difference is one-sided: a ramp keeps its full slope.
    let ramp = BumpMap::new(
        Texture::from_fn(8, 1, |i, _| i as f32).unwrap(),
        1.0,
        Wrap::Clamp,
    )
    .unwrap();
    let (bu, _) = ramp.gradient(Vec2::new(0.5 / 8.0, 0.5));
    assert!((bu - 8.0).abs() < 1e-4, "{bu}");
}

#[test]
fn a_bump_on_the_silhouette_and_its_repair() {
    // The unit sphere's silhouette seen from +x: the point (0, 0, 1) with n = z and V = x.
    let (pu, pv, n, v) = (Vec3::Y, -Vec3::X, Vec3::Z, Vec3::X);
    // N' = z + b_v (P_u × n) = z + b_v x: a bump with b_v < 0 tilts N' away from the viewer,
    // N'·V < 0 — the point would be shaded as if seen from behind.
    let np = bump_normal(pu, pv, n, 0.0, -0.8);
    assert!(np.dot(v) < -0.5, "{np}");
    let fixed = face_viewer(np, v, 0.02);
    assert!(fixed.dot(v) > 0.0 && (fixed.length() - 1.0).abs() < 1e-6);
    // Where the normal faces the viewer already, the repair changes nothing.
    let ok = bump_normal(pu, pv, n, 0.0, 0.8);
    assert_eq!(face_viewer(ok, v, 0.02), ok);
}

#[test]
fn light_on_the_back_side_is_cut_by_the_geometric_normal() {
    // The geometric surface faces +z, the light comes from slightly below the horizon, and a
    // bump tilts N' towards it: bump shading alone lights the back side.
    let l = Vec3::new(1.0, 0.0, -0.1).normalize();
    let np = bump_normal(Vec3::X, Vec3::Y, Vec3::Z, -1.5, 0.0);
    assert!(np.dot(l) > 0.5);
    assert_eq!(back_side_factor(Vec3::Z, l, 0.1) * np.dot(l).max(0.0), 0.0);
}

#[test]
fn height_field_shadows_and_parallax() {
    // A wall of height 0.2 on u ∈ [0.5, 0.6) of a 100-texel map; the point u = 0.4 is 0.1 in
    // front of it, so a light towards +u casts the wall's shadow on it below tan(e) = 0.2/0.1.
    let wall = BumpMap::new(
        Texture::from_fn(100, 4, |i, _| if (50..60).contains(&i) { 0.2 } else { 0.0 }).unwrap(),
        1.0,
        Wrap::Clamp,
    )
    .unwrap();
    let p = Vec2::new(0.4, 0.5);
    assert_eq!(
        height_field_shadow(&wall, p, Vec3::new(1.0, 0.0, 1.0), 100),
        0.0
    );
    assert_eq!(
        height_field_shadow(&wall, p, Vec3::new(1.0, 0.0, 4.0), 100),
        1.0
    );
    assert_eq!(
        height_field_shadow(&wall, p, Vec3::new(-1.0, 0.0, 1.0), 100),
        1.0
    );
    assert_eq!(
        height_field_shadow(&wall, p, Vec3::new(1.0, 0.0, -1.0), 100),
        0.0
    );
    assert_eq!(height_field_shadow(&wall, p, Vec3::Z, 100), 1.0);
    // Parallax on a constant height h: the viewing ray crosses the level h at
    // uv + h·(V_u, V_v)/V_n.
    let level = BumpMap::new(
        Texture::from_fn(4, 4, |_, _| 0.5f32).unwrap(),
        0.1,
        Wrap::Repeat,
    )
    .unwrap();
    let view = Vec3::new(0.6, -0.2, 0.3);
    let got = parallax_uv(&level, Vec2::splat(0.25), view);
    let want = Vec2::splat(0.25) + 0.05 * Vec2::new(0.6, -0.2) / 0.3;
    assert!((got - want).length() < 1e-6);
}

#[test]
fn the_traced_calculation_carries_the_slide_quantities() {
    let bump = raster_bump(32);
    let (pu, pv) = (Vec3::new(2.0, 0.0, 0.0), Vec3::new(0.0, 0.5, 0.5));
    let uv = Vec2::new(0.3, 0.7);
    let t = trace_bump(&bump, pu, pv, uv);
    let BumpStep::Surface { big_n, n, .. } = &t.steps[0] else {
        panic!()
    };
    assert_eq!(Vec3::from(*big_n), pu.cross(pv));
    assert!((Vec3::from(*n).length() - 1.0).abs() < 1e-6);
    let BumpStep::Differences(d) = &t.steps[1] else {
        panic!()
    };
    assert!((d.b_u - (d.b_u_plus - d.b_u_minus) / d.span_u).abs() < 1e-6);
    let BumpStep::Terms {
        b_v_pu_x_n,
        b_u_n_x_pv,
    } = &t.steps[2]
    else {
        panic!()
    };
    let BumpStep::Result {
        n_prime,
        n_prime_unit,
    } = &t.steps[3]
    else {
        panic!()
    };
    let sum = pu.cross(pv) + Vec3::from(*b_v_pu_x_n) + Vec3::from(*b_u_n_x_pv);
    assert!((sum - Vec3::from(*n_prime)).length() < 1e-6);
    assert_eq!(Vec3::from(*n_prime_unit), bump_normal_at(&bump, pu, pv, uv));
}

// ---------------------------------------------------------------------------------------------
// Displacement

#[test]
fn constant_displacement_grows_the_sphere_and_keeps_it_closed() {
    let s = uv_sphere(Vec3::ZERO, 1.0, 16, 8).unwrap();
    let mut stats = DisplaceStats::default();
    let d = displace(&s, |_| 0.25, &mut stats).unwrap();
    for (p, n) in d.positions.iter().zip(&d.normals) {
        assert!((p.length() - 1.25).abs() < 1e-6);
        assert!(n.dot(p.normalize()) > 0.97, "{n} at {p}");
    }
    // Shared positions (seam, poles) were displaced once each: as many distinct positions as
    // before, and the skipped evaluations are exactly the duplicates.
    let distinct = |ps: &[Vec3]| {
        ps.iter()
            .map(|p| p.to_array().map(f32::to_bits))
            .collect::<HashSet<_>>()
            .len()
    };
    assert_eq!(distinct(&d.positions), distinct(&s.positions));
    assert_eq!(stats.positions as usize, distinct(&s.positions));
    let dupes = (s.positions.len() - distinct(&s.positions)) as u64;
    assert_eq!(
        stats.skipped.count("evaluating the height at a vertex"),
        dupes
    );
    assert_eq!(stats.height_evaluations + dupes, s.positions.len() as u64);
}

#[test]
fn displaced_grid_normals_are_the_tilted_planes() {
    // z = 0.3·u on [0, 2]² with u = x/2: the plane z = 0.15 x, normal ∝ (−0.15, 0, 1).
    let g = grid(8, 2.0).unwrap();
    let d = displace(&g, |uv| 0.3 * uv.x, &mut DisplaceStats::default()).unwrap();
    let want = Vec3::new(-0.15, 0.0, 1.0).normalize();
    assert!(d.normals.iter().all(|n| (*n - want).length() < 1e-6));
    assert!(displace(&g, |_| f32::NAN, &mut DisplaceStats::default()).is_err());
}

#[test]
fn bump_silhouette_is_off_by_a_over_root_two_and_displacement_converges() {
    // The undisplaced (bump-mapped) sphere keeps the unit circle as its outline.
    let exact = exact_outline(displacement::OUTLINE_SAMPLES);
    let plain = uv_sphere(Vec3::ZERO, 1.0, 256, 128).unwrap();
    let r = silhouette_radii(&plain, displacement::OUTLINE_SAMPLES);
    let rmse = |r: &[f64]| {
        (r.iter()
            .zip(&exact)
            .map(|(a, b)| (a - b).powi(2))
            .sum::<f64>()
            / r.len() as f64)
            .sqrt()
    };
    let bump_error = rmse(&r);
    let a = displacement::EXPERIMENT_AMPLITUDE;
    assert!((bump_error - a / 2f64.sqrt()).abs() < 1e-3, "{bump_error}");
    let c = measure::run(&displacement::experiment(), &InstantClock::new());
    let e: Vec<f64> = c.points.iter().map(|p| p.error).collect();
    // Below 16 slices the 6 lobes alias (12 slices happen to sample only peaks and troughs);
    // from there on every refinement helps.
    assert!(e[2..].windows(2).all(|w| w[1] < w[0]), "{e:?}");
    assert!(*e.last().unwrap() < 0.02 * bump_error, "{e:?}");
    // Second order once the lobes are resolved: the chord's sagitta ∝ 1/slices².
    let order = measure::log_log_slope(c.points[4..].iter().map(|p| (p.setting, p.error))).unwrap();
    assert!((-2.4..-1.6).contains(&order), "{order}");
}
