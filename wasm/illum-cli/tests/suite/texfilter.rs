//! `illum texfilter`: one JSON object with exactly `rmse`, `seconds`, `build_seconds`; the RMSE
//! against values derived here in closed form; bad input exits 2 with one line.

use crate::run::{json, refused};

#[path = "../../../illum/tests/suite/texture_png_crafted.rs"]
mod crafted;

/// The RMSE of nearest sampling on the default checkerboard (squares of 4, repeating) at an
/// integer minification M, derived by hand: the point sample at the centre `(x+½)M` is the
/// checker value there, the exact value the closed-form box average; here both are evaluated
/// per pixel from the square-wave integral, independently of the core.
fn nearest_rmse_by_hand(m: f64, w: u32, h: u32) -> f64 {
    let k = 4.0;
    let wave = |x: f64| {
        let q = (x / (2.0 * k)).floor();
        q * k + (x - q * 2.0 * k - k).clamp(0.0, k)
    };
    let a = |x: f64| ((x / k).floor() as i64).rem_euclid(2) as f64;
    let mut sum = 0.0;
    for y in 0..h {
        for x in 0..w {
            let (x0, y0) = (x as f64 * m, y as f64 * m);
            let (ax, by) = (wave(x0 + m) - wave(x0), wave(y0 + m) - wave(y0));
            let exact = (ax * m + by * m - 2.0 * ax * by) / (m * m);
            let (cx, cy) = (x0 + m / 2.0, y0 + m / 2.0);
            let point = (a(cx) + a(cy)) % 2.0;
            sum += (point - exact).powi(2);
        }
    }
    (sum / (w * h) as f64).sqrt()
}

#[test]
fn exactly_the_three_fields() {
    for method in ["nearest", "bilinear", "mipmap", "sat", "reference"] {
        let v = json(&[
            "texfilter",
            "--method",
            method,
            "--minification",
            "3",
            "--width",
            "32",
            "--height",
            "16",
            "--json",
        ]);
        let keys: Vec<&String> = v.as_object().unwrap().keys().collect();
        assert_eq!(keys, ["build_seconds", "rmse", "seconds"], "{method}");
        assert!(v["seconds"].as_f64().unwrap() > 0.0);
        assert!(v["build_seconds"].as_f64().unwrap() >= 0.0);
        let rmse = v["rmse"].as_f64().unwrap();
        match method {
            "reference" => assert_eq!(rmse, 0.0),
            "sat" => assert!(rmse < 1e-9, "{rmse}"),
            _ => assert!(rmse > 0.01, "{method} {rmse}"),
        }
    }
}

#[test]
fn nearest_rmse_matches_the_hand_derivation() {
    // The 512-texel checkerboard with squares of 4 repeats exactly (8 divides 512), so the
    // infinite-checkerboard formulas hold everywhere.
    for m in ["1", "3", "7", "10", "100"] {
        let v = json(&[
            "texfilter",
            "--method",
            "nearest",
            "--minification",
            m,
            "--width",
            "40",
            "--height",
            "30",
            "--json",
        ]);
        let want = nearest_rmse_by_hand(m.parse().unwrap(), 40, 30);
        let got = v["rmse"].as_f64().unwrap();
        assert!((got - want).abs() < 1e-9, "M = {m}: {got} vs {want}");
    }
}

#[test]
fn a_png_texture_is_read() {
    let dir = crate::run::scratch("illum-texfilter");
    let file = dir.join("stripes.png");
    // Vertical stripes 0/255 of width 2 on 16 × 16.
    let pixels: Vec<u8> = (0..256)
        .map(|k| if (k % 16) / 2 % 2 == 0 { 0 } else { 255 })
        .collect();
    image::save_buffer(&file, &pixels, 16, 16, image::ExtendedColorType::L8).unwrap();
    let f = file.to_str().unwrap();
    // M = 4 covers two whole stripes per pixel: the exact value is ½, the nearest 0 or 1.
    let v = json(&[
        "texfilter",
        "--method",
        "nearest",
        "--minification",
        "4",
        "--texture",
        f,
        "--json",
    ]);
    assert_eq!(v["rmse"], 0.5);
    let v = json(&[
        "texfilter",
        "--method",
        "mipmap",
        "--minification",
        "4",
        "--texture",
        f,
        "--json",
    ]);
    assert!(v["rmse"].as_f64().unwrap() < 1e-6);
    // An image claiming 50,000 × 50,000 pixels, and a file that is no image at all.
    let big = dir.join("big.png");
    let bytes = crafted::png_claiming(50_000, 50_000);
    std::fs::write(&big, &bytes).unwrap();
    let sat_with = |path: &str| {
        refused(&[
            "texfilter",
            "--method",
            "sat",
            "--minification",
            "2",
            "--texture",
            path,
        ])
    };
    let e = sat_with(big.to_str().unwrap());
    assert!(e.contains("header claims"), "{e}");
    let junk = dir.join("junk.png");
    std::fs::write(&junk, b"not a png").unwrap();
    let e = sat_with(junk.to_str().unwrap());
    assert!(e.contains("not a PNG"), "{e}");
    sat_with("/nonexistent/x.png");
}

#[test]
fn bad_input_exits_2_with_one_line() {
    for m in ["0", "-1", "abc", "nan", "1e400"] {
        let e = refused(&["texfilter", "--method", "mipmap", "--minification", m]);
        assert!(e.contains("minification"), "{e}");
    }
    for extra in [
        &["--method", "cubic", "--minification", "2"][..],
        &["--minification", "2"],
        &["--method", "sat"],
        &["--method", "sat", "--minification", "2", "--size", "0"],
        &["--method", "sat", "--minification", "2", "--check", "0"],
        &["--method", "sat", "--minification", "2", "--width", "0"],
        &["--method", "sat", "--minification", "2", "--size", "9000"],
    ] {
        let args: Vec<&str> = std::iter::once("texfilter")
            .chain(extra.iter().copied())
            .collect();
        refused(&args);
    }
}
