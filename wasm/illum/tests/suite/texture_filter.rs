//! Texture anti-aliasing: every filter against the exact area average, and that average against
//! the closed-form integral of a checkerboard; wrap and clamp far outside [0, 1]; minification
//! of 10⁴ texels per pixel; grazing-angle footprints; non-power-of-two textures; the precision
//! of an 8k × 8k summed-area table.

use glam::DVec2;
use illum::measure::{self, InstantClock};
use illum::sample::Rng;
use illum::texture::filter::{
    self, minified, minified_footprint, FilterExperimentParams, FilterStats, FilterStep,
};
use illum::texture::procedural::checkerboard;
use illum::texture::{
    bilinear, nearest, reference, Footprint, Method, MipMap, Prepared, SummedAreaTable, Texture,
    Wrap,
};

// ---------------------------------------------------------------------------------------------
// Independent oracles

/// `∫₀ˣ a` for the square wave `a(x) = ⌊x/K⌋ mod 2` (0 on [0, K), 1 on [K, 2K), …), any real x.
fn square_wave_integral(x: f64, k: f64) -> f64 {
    let period = 2.0 * k;
    let q = (x / period).floor();
    q * k + (x - q * period - k).clamp(0.0, k)
}

/// The exact average of the infinite checkerboard `c = a(x) ⊕ b(y)` over a box: with
/// `A = ∫a`, `B = ∫b` over the box's sides of lengths `L_x`, `L_y`, `c = a + b − 2ab`
/// integrates to `A·L_y + B·L_x − 2AB`.
fn checker_average(lo: DVec2, hi: DVec2, k: f64) -> f64 {
    let a = square_wave_integral(hi.x, k) - square_wave_integral(lo.x, k);
    let b = square_wave_integral(hi.y, k) - square_wave_integral(lo.y, k);
    let (lx, ly) = (hi.x - lo.x, hi.y - lo.y);
    (a * ly + b * lx - 2.0 * a * b) / (lx * ly)
}

fn random_texture(w: u32, h: u32, seed: u64) -> Texture<f32> {
    let mut rng = Rng::new(seed);
    Texture::from_fn(w, h, |_, _| rng.below(256) as f32 / 255.0).unwrap()
}

fn rmse(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    (a.iter().zip(b).map(|(x, y)| (x - y).powi(2)).sum::<f64>() / a.len() as f64).sqrt()
}

/// The average over a parallelogram by the midpoint rule on an n × n grid of its own (a, b)
/// parameters: converges to the exact value as O(1/n) at texel edges.
fn parallelogram_by_samples(t: &Texture<f32>, wrap: Wrap, fp: &Footprint, n: usize) -> f64 {
    let mut sum = 0.0;
    for i in 0..n {
        for j in 0..n {
            let (a, b) = (
                (i as f64 + 0.5) / n as f64 - 0.5,
                (j as f64 + 0.5) / n as f64 - 0.5,
            );
            let p = fp.center + a * fp.dx + b * fp.dy;
            sum += nearest(t, wrap, p) as f64;
        }
    }
    sum / (n * n) as f64
}

// ---------------------------------------------------------------------------------------------
// The reference

#[test]
fn reference_matches_the_checkerboard_closed_form() {
    // 2K divides N, so the repeated texture is the infinite checkerboard.
    let (n, k) = (64u32, 4.0);
    let t = checkerboard(n, k as u32).unwrap();
    let mut rng = Rng::new(11);
    for case in 0..400 {
        let far = if case % 4 == 0 { 1e6 } else { 0.0 };
        let lo = DVec2::new(
            rng.next_f64() * 200.0 - 100.0 + far,
            rng.next_f64() * 200.0 - 100.0,
        );
        let size = DVec2::new(
            (rng.next_f64() * 3.0 - 1.0).exp() * 20.0,
            (rng.next_f64() * 3.0 - 1.0).exp() * 20.0,
        );
        let hi = lo + size;
        let want = checker_average(lo, hi, k);
        let got = reference::box_average(&t, Wrap::Repeat, lo, hi);
        assert!((got - want).abs() < 1e-9, "{lo} {hi}: {got} vs {want}");
    }
}

#[test]
fn reference_of_a_wide_box_folds_periods_without_more_work() {
    // A box 1000 texels wide on a 64-texel texture: weights are folded onto 64 columns, so the
    // texels read are at most 64 × 64 however large the box.
    let t = checkerboard(64, 4).unwrap();
    let mut stats = FilterStats::default();
    let p = Prepared::new(t, Wrap::Repeat, Method::Reference);
    let fp = Footprint::square(DVec2::new(12345.6, -789.1), 1000.0);
    let v = p.sample_wide(&fp, &mut stats);
    let (lo, hi) = fp.bounding_box();
    assert!((v - checker_average(lo, hi, 4.0)).abs() < 1e-12);
    assert!(stats.texel_reads <= 64 * 64, "{}", stats.texel_reads);
    assert_eq!(
        stats.skips.count("revisiting texels of repeated periods"),
        1
    );
}

#[test]
fn parallelogram_reference_agrees_with_dense_sampling() {
    let t = random_texture(16, 16, 5);
    let fp = Footprint::new(
        DVec2::new(7.3, 9.1),
        DVec2::new(5.0, 2.0),
        DVec2::new(-1.5, 3.5),
    );
    let exact = reference::average(&t, Wrap::Repeat, &fp);
    // The midpoint rule's error falls as 1/n along texel edges: at n = 2000 it is < 10⁻³.
    let sampled = parallelogram_by_samples(&t, Wrap::Repeat, &fp, 2000);
    assert!((exact - sampled).abs() < 1e-3, "{exact} vs {sampled}");
    // A parallelogram that is a rotated square of side 4 has area 16 and averages a constant
    // texture exactly.
    let c = Texture::from_fn(8, 8, |_, _| 0.25f32).unwrap();
    let r = Footprint::new(
        DVec2::splat(4.0),
        DVec2::new(2.0, 2.0) * 2f64.sqrt(),
        DVec2::new(-2.0, 2.0) * 2f64.sqrt(),
    );
    assert!((reference::average(&c, Wrap::Clamp, &r) - 0.25).abs() < 1e-15);
}

// ---------------------------------------------------------------------------------------------
// The summed-area table

#[test]
fn sat_box_filter_equals_the_exact_average_for_any_box() {
    for (w, h) in [(37u32, 23u32), (16, 16), (1, 9)] {
        let t = random_texture(w, h, (w * h) as u64);
        let s = SummedAreaTable::build(&t);
        let mut rng = Rng::new(3);
        for wrap in [Wrap::Repeat, Wrap::Clamp] {
            for _ in 0..300 {
                let lo = DVec2::new(rng.next_f64() * 120.0 - 60.0, rng.next_f64() * 120.0 - 60.0);
                let hi =
                    lo + DVec2::new(rng.next_f64() * 50.0 + 0.07, rng.next_f64() * 50.0 + 0.07);
                let a = s.box_average(wrap, lo, hi);
                let b = reference::box_average(&t, wrap, lo, hi);
                assert!(
                    (a - b).abs() < 1e-10,
                    "{w}x{h} {wrap:?} {lo} {hi}: {a} vs {b}"
                );
            }
        }
    }
}

#[test]
fn sat_8k_table_keeps_single_texel_precision() {
    // 8192 × 8192 texels of k/255: entries reach 3.3·10⁷; the far corner's one-texel boxes must
    // still return their texel (an f32 table would have an entry spacing of 2–4 there).
    let side = 8192;
    let mut rng = Rng::new(8);
    let t = Texture::from_fn(side, side, |_, _| rng.below(256) as f32 / 255.0).unwrap();
    let s = SummedAreaTable::build(&t);
    let mut worst = 0.0f64;
    for (i, j) in [
        (8191usize, 8191usize),
        (8190, 8191),
        (8191, 4000),
        (5000, 8190),
        (0, 0),
    ] {
        let lo = DVec2::new(i as f64, j as f64);
        let v = s.box_average(Wrap::Clamp, lo, lo + DVec2::ONE);
        worst = worst.max((v - t.get(i, j) as f64).abs());
        // A 2 × 2 box with fractional corners against the exact reference.
        let lo = lo - DVec2::splat(0.75);
        let v = s.box_average(Wrap::Clamp, lo, lo + DVec2::splat(1.5));
        let r = reference::box_average(&t, Wrap::Clamp, lo, lo + DVec2::splat(1.5));
        worst = worst.max((v - r).abs());
    }
    assert!(worst < 2e-8, "worst error {worst}");
    // The whole-texture average from the last entry alone: the mean of the texels, summed
    // exactly in fixed point (every f32 k/255 ≥ 2⁻⁸ is a whole multiple of 2⁻³²).
    let exact_sum: u128 = t
        .texels()
        .iter()
        .map(|&v| (v as f64 * 2f64.powi(32)) as u128)
        .sum();
    let mean = exact_sum as f64 / 2f64.powi(32) / (side as f64).powi(2);
    let all = s.box_average(Wrap::Clamp, DVec2::ZERO, DVec2::splat(side as f64));
    assert!((all - mean).abs() < 1e-14, "{all} vs {mean}");
}

// ---------------------------------------------------------------------------------------------
// The mip-map

#[test]
fn power_of_two_levels_are_block_averages() {
    let t = random_texture(16, 8, 21);
    let m = MipMap::build(&t);
    assert_eq!(m.levels().len(), 5); // 16×8, 8×4, 4×2, 2×1, 1×1
    for (k, level) in m.levels().iter().enumerate() {
        let (bx, by) = (16 / level.width() as usize, 8 / level.height() as usize);
        for j in 0..level.height() as usize {
            for i in 0..level.width() as usize {
                let mut sum = 0.0;
                for y in j * by..(j + 1) * by {
                    for x in i * bx..(i + 1) * bx {
                        sum += t.get(x, y) as f64;
                    }
                }
                let want = sum / (bx * by) as f64;
                assert!((level.get(i, j) as f64 - want).abs() < 1e-6, "level {k}");
            }
        }
    }
}

#[test]
fn non_power_of_two_levels_are_exact_box_averages_of_their_regions() {
    let t = random_texture(37, 23, 4);
    let m = MipMap::build(&t);
    let sizes: Vec<(u32, u32)> = m.levels().iter().map(|l| (l.width(), l.height())).collect();
    assert_eq!(sizes, [(37, 23), (18, 11), (9, 5), (4, 2), (2, 1), (1, 1)]);
    for level in m.levels() {
        let (sx, sy) = (37.0 / level.width() as f64, 23.0 / level.height() as f64);
        for j in 0..level.height() {
            for i in 0..level.width() {
                let lo = DVec2::new(i as f64 * sx, j as f64 * sy);
                let want = reference::box_average(&t, Wrap::Clamp, lo, lo + DVec2::new(sx, sy));
                let got = level.get(i as usize, j as usize) as f64;
                assert!(
                    (got - want).abs() < 1e-6,
                    "{}×{} ({i},{j}) {got} {want}",
                    level.width(),
                    level.height()
                );
            }
        }
    }
}

#[test]
fn trilinear_on_the_level_grid_is_the_exact_average() {
    // A footprint of exactly 2^k texels centred on a level-k texel reads that texel alone.
    let t = random_texture(64, 64, 9);
    let p = Prepared::new(t.clone(), Wrap::Repeat, Method::Mipmap);
    for k in 0..=6 {
        let size = (1u32 << k) as f64;
        let center = DVec2::new(3.0 * size + size / 2.0, size / 2.0);
        let fp = Footprint::square(center, size);
        let mut stats = FilterStats::default();
        let got = p.sample_wide(&fp, &mut stats);
        let (lo, hi) = fp.bounding_box();
        let want = reference::box_average(&t, Wrap::Repeat, lo, hi);
        assert!((got - want).abs() < 1e-6, "k = {k}: {got} vs {want}");
        assert_eq!(stats.skips.count("second mip level"), 1, "k = {k}");
    }
    // Halfway between levels in λ, both are read and blended equally.
    let trace = p.trace(&Footprint::square(DVec2::splat(20.0), 8.0 * 2f64.sqrt()));
    let level = trace.steps.iter().find_map(|s| match s {
        FilterStep::Level {
            lambda,
            fraction,
            level,
            ..
        } => Some((*lambda, *fraction, *level)),
        _ => None,
    });
    let (lambda, fraction, level) = level.unwrap();
    assert!((lambda - 3.5).abs() < 1e-12 && (fraction - 0.5).abs() < 1e-12 && level == 3);
    let blend = trace.steps.iter().find_map(|s| match s {
        FilterStep::Blend { values, value, .. } => Some((*values, *value)),
        _ => None,
    });
    let (values, value) = blend.unwrap();
    assert!((value - 0.5 * (values[0] + values[1])).abs() < 1e-6);
    assert!((trace.value - value).abs() < 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Point samples, wrap and clamp

#[test]
fn point_samples_reproduce_texels_and_ignore_the_footprint() {
    let t = random_texture(13, 7, 2);
    for j in 0..7 {
        for i in 0..13 {
            let c = DVec2::new(i as f64 + 0.5, j as f64 + 0.5);
            assert_eq!(nearest(&t, Wrap::Repeat, c), t.get(i, j));
            assert!((bilinear(&t, Wrap::Repeat, c) - t.get(i, j)).abs() < 1e-6);
        }
    }
}

#[test]
fn coordinates_far_outside_the_unit_square() {
    let t = random_texture(32, 32, 6);
    let mut stats = FilterStats::default();
    for method in Method::ALL {
        let p = Prepared::new(t.clone(), Wrap::Repeat, method);
        let near = Footprint::square(DVec2::new(10.3, 20.7), 3.5);
        let v0 = p.sample_wide(&near, &mut stats);
        // s = 10⁷ + …: whole periods away, the same value (to the rounding of the shift).
        for periods in [1.0, -3.0, 312_500.0, -1e7] {
            let far = Footprint::square(near.center + DVec2::splat(32.0 * periods), 3.5);
            let v = p.sample_wide(&far, &mut stats);
            assert!((v - v0).abs() < 1e-6, "{method:?} {periods}: {v} vs {v0}");
        }
        // Clamp far to the right and below: the texture is constant out there, so 10⁹ texels
        // away gives what 50 texels away gives — for every filter but the mip-map the corner
        // texel itself (a coarse level's corner texel averages a block of them).
        let p = Prepared::new(t.clone(), Wrap::Clamp, method);
        let far = p.sample_wide(&Footprint::square(DVec2::splat(1e9), 7.0), &mut stats);
        let out = p.sample_wide(&Footprint::square(DVec2::splat(82.0), 7.0), &mut stats);
        assert!(
            (far - out).abs() < 1e-12,
            "{method:?} clamp: {far} vs {out}"
        );
        if method != Method::Mipmap {
            assert!(
                (far - t.get(31, 31) as f64).abs() < 1e-6,
                "{method:?} clamp: {far}"
            );
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Minification, grazing angles and the CLI's set-up

#[test]
fn minification_of_ten_thousand_texels_per_pixel() {
    // M = 100 on the 512² checkerboard with squares of 4 (2K divides N): every pixel's exact
    // value is the closed form; the point samples alias to 0 or 1.
    let (n, k, side, m) = (512, 4u32, 32, 100.0);
    let t = checkerboard(n, k).unwrap();
    let exact: Vec<f64> = (0..side * side)
        .map(|q| {
            let fp = minified_footprint(q % side, q / side, m);
            let (lo, hi) = fp.bounding_box();
            checker_average(lo, hi, k as f64)
        })
        .collect();
    let mut errors = Vec::new();
    for method in Method::ALL {
        let p = Prepared::new(t.clone(), Wrap::Repeat, method);
        let mut stats = FilterStats::default();
        let img = minified(&p, side, side, m, &mut stats).unwrap();
        errors.push(rmse(&img, &exact));
    }
    let [near, bil, mip, sat, refr] = errors[..] else {
        unreachable!()
    };
    assert!(refr < 1e-12 && sat < 1e-9, "{errors:?}");
    // The footprint averages 0.5 ± 0.01 (a 100-texel box over squares of 4 is 12.5 periods):
    // a point sample is 0 or 1, off by about ½.
    assert!(near > 0.45 && bil > 0.3, "{errors:?}");
    // Mip-mapping reads levels 6 and 7 (texels of 64 and 128), which are ½ throughout.
    assert!(mip < 0.02, "{errors:?}");
}

#[test]
fn grazing_angle_footprint_is_long_and_thin() {
    // Vertical stripes of period 8 seen at a grazing angle: each pixel covers 1 texel across the
    // stripes and 64 along them. The exact average keeps the stripes; isotropic mip-mapping
    // (level from the long side) blurs them away; anisotropic probes and the table keep them.
    let t = Texture::from_fn(256, 256, |i, _| ((i / 4) % 2) as f32).unwrap();
    let mut stats = FilterStats::default();
    let fps: Vec<Footprint> = (0..64)
        .map(|x| Footprint::rect(DVec2::new(x as f64 + 0.5, 100.0), DVec2::new(1.0, 64.0)))
        .collect();
    let exact: Vec<f64> = fps
        .iter()
        .map(|fp| reference::average(&t, Wrap::Repeat, fp))
        .collect();
    let run = |method| {
        let p = Prepared::new(t.clone(), Wrap::Repeat, method);
        let mut stats = FilterStats::default();
        let v: Vec<f64> = fps.iter().map(|fp| p.sample_wide(fp, &mut stats)).collect();
        rmse(&v, &exact)
    };
    let iso = run(Method::Mipmap);
    let sat = run(Method::Sat);
    let m = MipMap::build(&t);
    let aniso_values: Vec<f64> = fps
        .iter()
        .map(|fp| m.sample_anisotropic(Wrap::Repeat, fp, 64, &mut stats) as f64)
        .collect();
    let aniso = rmse(&aniso_values, &exact);
    // Exact values are 0 or 1: isotropic level 6 averages 64 columns to ½.
    assert!(iso > 0.45, "iso {iso}");
    assert!(sat < 1e-12, "sat {sat}");
    assert!(aniso < 0.2, "aniso {aniso}");
    assert_eq!(stats.anisotropic_probes, 64 * 64);
}

#[test]
fn experiments_rank_the_filters() {
    let params = FilterExperimentParams {
        side: 16,
        size: 128,
        ..FilterExperimentParams::default()
    };
    let curves: Vec<_> = filter::experiments(&params)
        .unwrap()
        .iter()
        .map(|e| measure::run(e, &InstantClock::new()))
        .collect();
    let names: Vec<&str> = curves.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "texfilter-nearest",
            "texfilter-bilinear",
            "texfilter-mipmap",
            "texfilter-sat"
        ]
    );
    let last = |i: usize| curves[i].points.last().unwrap().error;
    // At M = 100: the table is exact, the mip-map close, the point samples alias.
    assert!(last(3) < 1e-9, "{}", last(3));
    assert!(last(2) < 0.05 && last(0) > 0.3, "{} {}", last(2), last(0));
    for c in &curves {
        assert_eq!(c.points.len(), filter::MINIFICATION_LADDER.len());
        assert!(c
            .points
            .iter()
            .all(|p| p.error.is_finite() && p.seconds > 0.0));
    }
}

#[test]
fn the_registry_knows_the_texture_experiments() {
    use illum::measure::experiments::{all, by_name};
    let names: Vec<String> = all().into_iter().map(|e| e.name).collect();
    for n in illum::texture::experiment_names() {
        assert_eq!(names.iter().filter(|m| m.as_str() == n).count(), 1, "{n}");
        assert_eq!(by_name(n, "{}").unwrap().name, n);
    }
    // The filter experiments take the widget's parameters; the others take none.
    let e = by_name(
        "texfilter-sat",
        r#"{"side": 8, "size": 64, "wrap": "clamp"}"#,
    )
    .unwrap();
    let c = measure::run(&e, &InstantClock::new());
    assert!(c.points.iter().all(|p| p.error < 1e-9));
    let err = |name: &str, json: &str| by_name(name, json).err().unwrap().to_string();
    assert!(err("texfilter-mipmap", r#"{"colour": 1}"#).contains("colour"));
    assert!(err("texfilter-mipmap", r#"{"check": 0}"#).starts_with("check"));
    assert!(err("texfilter-mipmap", r#"{"side": 0}"#).starts_with("side"));
    assert!(err("envmap-prefilter-box", r#"{"level": 2}"#).contains("takes none"));
}

#[test]
fn step_traces_serialize_with_their_kind() {
    use illum::texture::bump::{trace_bump, BumpMap};
    use illum::texture::scanning::{trace_pixel, MappedSurface, View};
    use illum::texture::TextureSurface;
    let kinds = |v: serde_json::Value| -> Vec<String> {
        v["steps"]
            .as_array()
            .unwrap()
            .iter()
            .map(|s| s["kind"].as_str().unwrap().to_string())
            .collect()
    };
    let p = Prepared::new(random_texture(32, 32, 1), Wrap::Repeat, Method::Mipmap);
    let t = serde_json::to_value(p.trace(&Footprint::square(DVec2::splat(9.0), 5.0))).unwrap();
    assert_eq!(
        kinds(t.clone()),
        ["footprint", "level", "bilinear", "bilinear", "blend"]
    );
    assert_eq!(t["method"], "mipmap");
    let level = &t["steps"][1];
    assert_eq!(level["level"], 2);
    assert!(level["second_level_skipped"].is_null());
    let p = Prepared::new(random_texture(32, 32, 1), Wrap::Repeat, Method::Sat);
    let t = serde_json::to_value(p.trace(&Footprint::square(DVec2::splat(9.0), 5.0))).unwrap();
    assert_eq!(kinds(t.clone()), ["footprint", "sat_box"]);
    assert_eq!(t["steps"][1]["sums"].as_array().unwrap().len(), 4);
    let bump = BumpMap::new(random_texture(8, 8, 2), 0.1, Wrap::Repeat).unwrap();
    let t = trace_bump(&bump, glam::Vec3::X, glam::Vec3::Y, glam::Vec2::splat(0.5));
    let v = serde_json::to_value(t).unwrap();
    assert_eq!(
        kinds(v.clone()),
        ["surface", "differences", "terms", "result"]
    );
    assert!(v["steps"][1]["b_u"].is_number());
    let surface = MappedSurface::QuarterCylinder {
        radius: 1.0,
        height: 1.0,
    };
    let m_t: TextureSurface = serde_json::from_str(r#"{"a_u": 1.5707963267948966}"#).unwrap();
    let t = trace_pixel(&View::default(), &surface, &m_t, DVec2::splat(64.5)).unwrap();
    let v = serde_json::to_value(t).unwrap();
    assert_eq!(
        kinds(v),
        [
            "pixel",
            "ray",
            "surface_point",
            "surface_params",
            "texture_coords"
        ]
    );
    assert!(serde_json::from_str::<TextureSurface>(r#"{"a_w": 1}"#).is_err());
}
