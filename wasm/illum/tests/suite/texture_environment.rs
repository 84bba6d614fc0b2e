//! Environment mapping: the reflection direction, the sphere, cube and latitude-longitude
//! parametrizations against hand-derived values and their inverses, the exact texel solid
//! angle against numerical integration, and the glossy prefilter against the closed form of a
//! linear environment and against the brute-force lobe integral.

use glam::{DVec2, DVec3, Vec3};
use illum::measure::{self, InstantClock};
use illum::sample::Rng;
use illum::texture::environment::{
    cube_direction, cube_face_st, cube_solid_angle, latlong_direction, latlong_st, reflect,
    sphere_map_direction, sphere_map_st, CubeMap, DirectionMap, Environment, Parametrization, Room,
    Sky,
};
use illum::texture::prefilter::{
    self, cosine_prefilter, fibonacci_directions, glossy_reference, PrefilterStats,
};
use std::f64::consts::{FRAC_1_SQRT_2, PI};

fn random_unit(rng: &mut Rng) -> DVec3 {
    let z = 2.0 * rng.next_f64() - 1.0;
    let phi = 2.0 * PI * rng.next_f64();
    let r = (1.0 - z * z).sqrt();
    DVec3::new(r * phi.cos(), r * phi.sin(), z)
}

#[test]
fn reflection_is_the_mirror_of_v_about_n() {
    let mut rng = Rng::new(1);
    for _ in 0..1000 {
        let (n, v) = (random_unit(&mut rng), random_unit(&mut rng));
        let r = reflect(n * 3.0, v * 0.5);
        // Unit length, the same angle to N as V, and N, V, R coplanar with N bisecting V and R.
        assert!((r.length() - 1.0).abs() < 1e-14);
        assert!((r.dot(n) - v.dot(n)).abs() < 1e-14);
        assert!(((r + v).cross(n)).length() < 1e-14);
    }
}

#[test]
fn sphere_map_by_hand_and_back() {
    // R = +z looks at the ball's centre; R = ±x, ±y at a distance 1/√2 of the radius from it.
    assert_eq!(sphere_map_st(DVec3::Z), DVec2::splat(0.5));
    let q = 0.5 * FRAC_1_SQRT_2;
    assert!((sphere_map_st(DVec3::X) - DVec2::new(0.5 + q, 0.5)).length() < 1e-15);
    assert!((sphere_map_st(DVec3::Y) - DVec2::new(0.5, 0.5 - q)).length() < 1e-15);
    assert_eq!(sphere_map_st(-DVec3::Z), DVec2::new(1.0, 0.5));
    // Near the rim: R at angle ε from −z maps to radius cos(ε/2) of the disc.
    let e: f64 = 1e-6;
    let st = sphere_map_st(DVec3::new(e.sin(), 0.0, -e.cos()));
    assert!((st.x - 0.5 * (1.0 + (e / 2.0).cos())).abs() < 1e-15);
    let mut rng = Rng::new(2);
    for _ in 0..1000 {
        let r = random_unit(&mut rng);
        if r.z < -0.999 {
            continue;
        }
        let back = sphere_map_direction(sphere_map_st(r));
        assert!((back - r).length() < 1e-9, "{r} → {back}");
    }
}

#[test]
fn cube_map_faces_by_hand_and_back() {
    // The centres of the six faces and a corner direction.
    for (k, d) in [
        DVec3::X,
        -DVec3::X,
        DVec3::Y,
        -DVec3::Y,
        DVec3::Z,
        -DVec3::Z,
    ]
    .iter()
    .enumerate()
    {
        assert_eq!(cube_face_st(*d), (k, DVec2::splat(0.5)));
    }
    // +x face: s from −z, t from −y: (1, 0.5, −0.25) → s = (0.25 + 1)/2, t = (−0.5 + 1)/2.
    let (f, st) = cube_face_st(DVec3::new(1.0, 0.5, -0.25));
    assert_eq!((f, st), (0, DVec2::new(0.625, 0.25)));
    let mut rng = Rng::new(3);
    for _ in 0..1000 {
        let r = random_unit(&mut rng);
        let (face, st) = cube_face_st(r);
        let back = cube_direction(face, 2.0 * st.x - 1.0, 2.0 * st.y - 1.0).normalize();
        assert!((back - r).length() < 1e-14);
    }
}

#[test]
fn texel_solid_angle_matches_numerical_integration() {
    // dΩ = da db / (1 + a² + b²)^{3/2} on a face; midpoint rule on a 400² grid.
    for (a0, a1, b0, b1) in [
        (-1.0, -0.75, -1.0, -0.75),
        (0.0, 0.125, 0.5, 0.625),
        (-1.0, 1.0, -1.0, 1.0),
    ] {
        let n = 400;
        let mut sum = 0.0;
        for i in 0..n {
            for j in 0..n {
                let a = a0 + (a1 - a0) * (i as f64 + 0.5) / n as f64;
                let b = b0 + (b1 - b0) * (j as f64 + 0.5) / n as f64;
                sum += (1.0 + a * a + b * b).powf(-1.5);
            }
        }
        let numeric = sum * (a1 - a0) * (b1 - b0) / (n * n) as f64;
        let exact = cube_solid_angle(a0, a1, b0, b1);
        assert!(
            (exact - numeric).abs() < 2e-6 * exact,
            "{exact} vs {numeric}"
        );
    }
}

#[test]
fn latlong_keeps_its_digits_at_the_poles() {
    for k in 1..=15 {
        let theta = 10f64.powi(-k);
        let d = DVec3::new(theta.sin(), 0.0, theta.cos());
        let st = latlong_st(d);
        assert!(
            (st.y - theta / PI).abs() <= 2e-16 * theta / PI,
            "θ = {theta}: {}",
            st.y
        );
    }
    let mut rng = Rng::new(4);
    for _ in 0..1000 {
        let r = random_unit(&mut rng);
        assert!((latlong_direction(latlong_st(r)) - r).length() < 1e-14);
    }
}

/// A linear environment L(ω) = a + B ω per channel, whose lobe average has the closed form
/// I_n(R) = a + B R (n+1)/(n+2): ∫ μⁿ·μ dω / ∫ μⁿ dω = (n+1)/(n+2), and the components of ω
/// across R average to zero.
fn linear_env(d: DVec3) -> DVec3 {
    DVec3::new(
        0.5 + 0.3 * d.x,
        0.4 - 0.2 * d.z,
        0.6 + 0.1 * d.y + 0.2 * d.z,
    )
}

fn linear_closed_form(r: DVec3, n: u32) -> DVec3 {
    // L is affine, so a + B·(k R) = L(k R).
    linear_env(r * ((n as f64 + 1.0) / (n as f64 + 2.0)))
}

#[test]
fn glossy_reference_is_exact_on_a_linear_environment() {
    for r in fibonacci_directions(20) {
        for n in [0u32, 1, 5, 20, 200] {
            let got = glossy_reference(&linear_env, r, n, 64, 64);
            let want = linear_closed_form(r, n);
            assert!((got - want).length() < 1e-12, "n = {n}: {got} vs {want}");
        }
    }
}

#[test]
fn cosine_prefilter_against_the_closed_form() {
    let src = CubeMap::from_fn(32, |d| linear_env(d).as_vec3()).unwrap();
    for n in [0u32, 8, 40] {
        let mut stats = PrefilterStats::default();
        let out = cosine_prefilter(&src, n, 8, &mut stats).unwrap();
        assert_eq!(stats.output_texels, 6 * 64);
        assert_eq!(stats.source_texels, 6 * 1024);
        // Exactly the back hemisphere of each output texel is skipped: about half.
        let skipped = stats.skipped.count("lobe weights of source texels");
        assert_eq!(skipped + stats.products, 6 * 64 * 6 * 1024);
        assert!((skipped as f64 / (6.0 * 64.0 * 6.0 * 1024.0) - 0.5).abs() < 0.02);
        let mut worst = 0.0f64;
        for face in 0..6 {
            for j in 0..8 {
                for i in 0..8 {
                    let a = 2.0 * (i as f64 + 0.5) / 8.0 - 1.0;
                    let b = 2.0 * (j as f64 + 0.5) / 8.0 - 1.0;
                    let r = cube_direction(face, a, b).normalize();
                    let got = out.levels()[0][face].get(i, j).as_dvec3();
                    worst = worst.max((got - linear_closed_form(r, n)).length());
                }
            }
        }
        // The source's texel-centre quadrature is second order: error ≪ the 0.3 amplitude.
        assert!(worst < 2e-3, "n = {n}: {worst}");
    }
    // A constant environment stays exactly constant (the weights are normalized).
    let c = CubeMap::from_fn(8, |_| Vec3::new(0.25, 0.5, 1.0)).unwrap();
    let out = cosine_prefilter(&c, 3, 4, &mut PrefilterStats::default()).unwrap();
    for f in &out.levels()[0] {
        assert!(f
            .texels()
            .iter()
            .all(|t| (*t - Vec3::new(0.25, 0.5, 1.0)).length() < 1e-6));
    }
    assert!(cosine_prefilter(&c, 1_000_000, 4, &mut PrefilterStats::default()).is_err());
    assert!(cosine_prefilter(&c, 3, 0, &mut PrefilterStats::default()).is_err());
}

#[test]
fn maps_of_a_constant_environment_read_it_everywhere() {
    let k = Vec3::new(0.2, 0.3, 0.4);
    let cube = CubeMap::from_fn(4, |_| k).unwrap();
    let sphere = DirectionMap::from_fn(Parametrization::Sphere, 16, 16, |_| k).unwrap();
    let ll = DirectionMap::from_fn(Parametrization::LatLong, 32, 16, |_| k).unwrap();
    let mut rng = Rng::new(5);
    for _ in 0..200 {
        let r = random_unit(&mut rng);
        for v in [
            cube.lookup(r),
            sphere.lookup(r),
            ll.lookup(r),
            cube.lookup_blurred(r, 1.5),
        ] {
            assert!((v - k).length() < 1e-6);
        }
    }
    assert!((cube.lookup(DVec3::ZERO) - k).length() < 1e-6);
    assert!((cube.lookup(DVec3::splat(f64::NAN)) - k).length() < 1e-6);
}

#[test]
fn environments_validate_and_stay_finite() {
    let sky = Environment::Sky(Sky::default());
    let room = Environment::Room(Room::default());
    assert!(sky.validate().is_ok() && room.validate().is_ok());
    let bad = Environment::Sky(Sky {
        sun_direction: [0.0; 3],
        ..Sky::default()
    });
    assert!(bad
        .validate()
        .unwrap_err()
        .to_string()
        .starts_with("sky.sun_direction"));
    let mut rng = Rng::new(6);
    for _ in 0..1000 {
        let d = random_unit(&mut rng);
        assert!(sky.radiance(d).is_finite() && room.radiance(d).is_finite());
    }
    // The sun is brightest towards its direction.
    let sun = DVec3::from(Sky::default().sun_direction).normalize();
    assert!(sky.radiance(sun).x > 5.0 && sky.radiance(-sun).x < 1.0);
}

#[test]
fn prefilter_experiments_converge_and_have_a_best_level() {
    let cosine = measure::run(&prefilter::cosine_experiment(), &InstantClock::new());
    let e: Vec<f64> = cosine.points.iter().map(|p| p.error).collect();
    assert!(e[e.len() - 1] < 0.3 * e[0], "{e:?}");
    assert!(e.iter().all(|x| x.is_finite()));
    let boxes = measure::run(&prefilter::box_experiment(), &InstantClock::new());
    let e: Vec<f64> = boxes.points.iter().map(|p| p.error).collect();
    let best = e
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.total_cmp(b.1))
        .unwrap()
        .0;
    // A mirror lookup (level 0) and the face average (the last level) are both worse than a
    // level in between, where a texel is about as wide as the lobe.
    assert!(best > 0 && best < e.len() - 1, "{e:?}");
}

#[test]
fn the_reference_quadrature_has_converged_on_the_sky() {
    // Doubling both rules changes the default sky's lobe integrals by less than 10⁻⁸: the
    // reference of the experiments is far more accurate than any approximation it ranks.
    let sky = Environment::Sky(Sky::default());
    let f = |d: DVec3| sky.radiance(d);
    let sun = DVec3::from(Sky::default().sun_direction).normalize();
    let mut probes = fibonacci_directions(6);
    probes.push(sun);
    probes.push((sun + DVec3::new(0.2, 0.0, 0.0)).normalize());
    for r in probes {
        let (m, k) = prefilter::REFERENCE_NODES;
        let a = glossy_reference(&f, r, 20, m, k);
        let b = glossy_reference(&f, r, 20, 2 * m, 2 * k);
        assert!((a - b).length() < 1e-8, "{r}: {a} vs {b}");
    }
}

#[test]
fn latlong_lookup_is_continuous_across_its_seam() {
    // φ = 0 and φ = 2π meet at the left and right edges of the map: directions just above and
    // below the +x axis read (nearly) the same colour, as they do from the function itself.
    let sky = Environment::Sky(Sky::default());
    let map = DirectionMap::from_fn(Parametrization::LatLong, 256, 128, |d| {
        sky.radiance(d).as_vec3()
    })
    .unwrap();
    for z in [-0.5, 0.0, 0.3, 0.9] {
        let r = (1.0f64 - z * z).sqrt();
        let e: f64 = 1e-6;
        let a = map.lookup(DVec3::new(r * e.cos(), r * e.sin(), z));
        let b = map.lookup(DVec3::new(r * e.cos(), -r * e.sin(), z));
        assert!((a - b).length() < 1e-4, "z = {z}: {a} vs {b}");
    }
}

#[test]
fn a_user_hdr_image_as_a_latitude_longitude_map() {
    use image::codecs::hdr::HdrEncoder;
    // 8 × 4 texels, each its own colour; radiances above 1 kept.
    let pixels: Vec<image::Rgb<f32>> = (0..32)
        .map(|k| image::Rgb([(k % 8) as f32 * 0.5, (k / 8) as f32, 4.0]))
        .collect();
    let mut bytes = Vec::new();
    HdrEncoder::new(&mut bytes).encode(&pixels, 8, 4).unwrap();
    let decoded = illum::texture::decode(&bytes).unwrap();
    let map = DirectionMap::new(Parametrization::LatLong, decoded.rgb).unwrap();
    // The direction at texel (i, j)'s centre reads that texel (RGBE rounding aside).
    for (i, j) in [(0usize, 0usize), (3, 1), (7, 3), (5, 2)] {
        let d = latlong_direction(DVec2::new((i as f64 + 0.5) / 8.0, (j as f64 + 0.5) / 4.0));
        let want = Vec3::new(i as f32 * 0.5, j as f32, 4.0);
        assert!(
            (map.lookup(d) - want).length() < 0.05,
            "({i}, {j}): {}",
            map.lookup(d)
        );
    }
}
