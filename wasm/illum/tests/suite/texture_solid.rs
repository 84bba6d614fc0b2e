//! Procedural noise and solid textures: gradient noise's defining properties (zero at the
//! lattice, the lattice gradient as its derivative there, a provable bound, smoothness across
//! cell faces), and the coherence of a solid texture across the edge of a cube where a 2D
//! mapping shows a seam.

use glam::DVec3;
use illum::sample::Rng;
use illum::texture::noise::GradientNoise;
use illum::texture::solid::{Foam, Marble, Solid, SolidTexture, Wood};

#[test]
fn gradient_noise_vanishes_on_the_lattice_with_its_gradient_there() {
    let n = GradientNoise::new(42);
    // A power of two, so p ± h is exact even at x = 10⁶.
    let h = 2f64.powi(-20);
    for (i, j, k) in [
        (0i64, 0i64, 0i64),
        (3, -7, 12),
        (-100, 55, 1),
        (1_000_000, 2, -3),
    ] {
        let p = DVec3::new(i as f64, j as f64, k as f64);
        assert_eq!(n.noise(p), 0.0, "({i}, {j}, {k})");
        // Next to a lattice point only its own ramp g·(p − corner) has weight to first order
        // (the fade's derivative vanishes at 0), so the central difference gives g.
        let g = n.lattice_gradient(i, j, k);
        let d = DVec3::new(
            n.noise(p + DVec3::X * h) - n.noise(p - DVec3::X * h),
            n.noise(p + DVec3::Y * h) - n.noise(p - DVec3::Y * h),
            n.noise(p + DVec3::Z * h) - n.noise(p - DVec3::Z * h),
        ) / (2.0 * h);
        assert!((d - g).length() < 1e-6, "({i}, {j}, {k}): {d} vs {g}");
    }
}

#[test]
fn gradient_noise_is_bounded_and_smooth_across_cell_faces() {
    let n = GradientNoise::new(7);
    let mut rng = Rng::new(1);
    let (mut lo, mut hi) = (0.0f64, 0.0f64);
    for _ in 0..100_000 {
        let p = DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) * 64.0 - 32.0;
        let v = n.noise(p);
        lo = lo.min(v);
        hi = hi.max(v);
    }
    // The provable bound is √6; improved noise stays within about ±1.04.
    assert!(lo > -1.1 && hi < 1.1, "[{lo}, {hi}]");
    assert!(lo < -0.6 && hi > 0.6, "[{lo}, {hi}]: too flat");
    // Across a cell face the value and the slope continue: the jump over 2ε is O(ε).
    for _ in 0..1000 {
        let y = rng.next_f64() * 10.0;
        let z = rng.next_f64() * 10.0;
        let x = (rng.below(20) as f64) - 10.0;
        let eps = 1e-7;
        let a = n.noise(DVec3::new(x - eps, y, z));
        let b = n.noise(DVec3::new(x + eps, y, z));
        assert!((a - b).abs() < 1e-6, "{a} {b}");
    }
}

#[test]
fn fractal_sums_and_turbulence_by_their_definitions() {
    let n = GradientNoise::new(3);
    let p = DVec3::new(0.3, 1.7, -2.2);
    assert_eq!(n.fractal(p, 1, 2.0, 0.5), n.noise(p));
    assert_eq!(n.fractal(p, 0, 2.0, 0.5), 0.0);
    let want: f64 = (0..4)
        .map(|k| 0.5f64.powi(k) * n.noise(p * 2f64.powi(k)))
        .sum();
    assert!((n.fractal(p, 4, 2.0, 0.5) - want).abs() < 1e-15);
    let want: f64 = (0..4)
        .map(|k| n.noise(p * 2f64.powi(k)).abs() / 2f64.powi(k))
        .sum();
    assert!((n.turbulence(p, 4) - want).abs() < 1e-15);
    // Cellular: F1 ≤ F2, and the own cell's feature is within its diagonal √3.
    let mut rng = Rng::new(9);
    for _ in 0..1000 {
        let p = DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) * 20.0;
        let (f1, f2) = n.cellular(p);
        assert!(f1 <= f2 && f1 <= 3f64.sqrt(), "{f1} {f2}");
    }
}

#[test]
fn solid_texture_is_continuous_across_a_cube_edge_where_a_2d_mapping_shows_a_seam() {
    for solid in [
        Solid::Wood(Wood::default()),
        Solid::Marble(Marble::default()),
        Solid::Foam(Foam::default()),
    ] {
        let tex = SolidTexture::new(solid, 11).unwrap();
        // The cube [−1, 1]³; the edge between face +X (x = 1) and the top face +Z (z = 1),
        // running along y. The 2D mapping: face +X's texture image (its slice at x = 1, s along
        // +y, t along +z) is pasted on every face, on the top with s along +x and t along +y.
        let image_2d = |s: f64, t: f64| tex.eval(DVec3::new(1.0, 2.0 * s - 1.0, 2.0 * t - 1.0));
        let (mut solid_jump, mut seam_jump) = (0.0f64, 0.0f64);
        let e = 1e-7;
        for k in 0..200 {
            let y = -1.0 + 2.0 * (k as f64 + 0.5) / 200.0;
            // The solid texture at the two faces' points a distance e from the edge.
            let a = tex.eval(DVec3::new(1.0, y, 1.0 - e));
            let b = tex.eval(DVec3::new(1.0 - e, y, 1.0));
            solid_jump = solid_jump.max((a - b).abs() as f64);
            // The 2D mapping at the same two points: (s, t) = ((y+1)/2, (z+1)/2) on +X,
            // ((x+1)/2, (y+1)/2) on the top.
            let a2 = image_2d((y + 1.0) / 2.0, 1.0 - e / 2.0);
            let b2 = image_2d(1.0 - e / 2.0, (y + 1.0) / 2.0);
            seam_jump = seam_jump.max((a2 - b2).abs() as f64);
        }
        assert!(solid_jump < 1e-4, "{solid:?}: solid jump {solid_jump}");
        assert!(seam_jump > 0.1, "{solid:?}: 2D seam only {seam_jump}");
    }
}

#[test]
fn solid_textures_are_in_range_and_reproducible() {
    let mut rng = Rng::new(4);
    for solid in [
        Solid::Wood(Wood::default()),
        Solid::Marble(Marble::default()),
        Solid::Foam(Foam::default()),
    ] {
        let a = SolidTexture::new(solid, 5).unwrap();
        let b = SolidTexture::new(solid, 5).unwrap();
        let c = SolidTexture::new(solid, 6).unwrap();
        let mut differs = false;
        let (mut lo, mut hi) = (1.0f32, 0.0f32);
        for _ in 0..2000 {
            let p = DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) * 4.0 - 2.0;
            let v = a.eval(p);
            assert!((0.0..=1.0).contains(&v));
            assert_eq!(v, b.eval(p));
            differs |= v != c.eval(p);
            lo = lo.min(v);
            hi = hi.max(v);
        }
        assert!(differs, "{solid:?}: the seed changes nothing");
        assert!(hi - lo > 0.3, "{solid:?}: flat [{lo}, {hi}]");
        assert_eq!(a.eval(DVec3::splat(f64::NAN)), a.eval(DVec3::ZERO));
    }
}
