//! `illum texmap cylinder`: hand-derived values both ways, the exact edges, and one-line
//! refusals (exit 2) of points off the quarter cylinder and of bad radii, heights and (s, t).

use std::f64::consts::{FRAC_PI_2, FRAC_PI_3, FRAC_PI_4};

use crate::run::{json, refused};

fn cyl(extra: &[&str]) -> Vec<String> {
    [
        "texmap", "cylinder", "--radius", "2", "--height", "4", "--json",
    ]
    .iter()
    .chain(extra)
    .map(|s| s.to_string())
    .collect()
}

fn num(v: &serde_json::Value) -> f64 {
    v.as_f64().unwrap()
}

#[test]
fn point_to_texture_by_hand() {
    // r = 2, h = 4: (1, √3, 1) is at θ = 60°: u = π/3, v = 1, s = 2/3, t = 1/4.
    let p = format!("1,{},1", 3f64.sqrt());
    let args = cyl(&["--point", &p]);
    let v = json(&args.iter().map(String::as_str).collect::<Vec<_>>());
    let keys: Vec<&String> = v.as_object().unwrap().keys().collect();
    assert_eq!(keys, ["s", "t", "u", "v"]);
    assert!((num(&v["u"]) - FRAC_PI_3).abs() < 1e-15);
    assert_eq!(num(&v["v"]), 1.0);
    assert!((num(&v["s"]) - 2.0 / 3.0).abs() < 1e-15);
    assert_eq!(num(&v["t"]), 0.25);
    // The edges: (2, 0, 0) and (0, 2, 4) are exactly the texture's corners.
    let v = json(&[
        "texmap", "cylinder", "--radius", "2", "--height", "4", "--point", "2,0,0", "--json",
    ]);
    assert_eq!([num(&v["s"]), num(&v["t"]), num(&v["u"])], [0.0, 0.0, 0.0]);
    let v = json(&[
        "texmap", "cylinder", "--radius", "2", "--height", "4", "--point", "0,2,4", "--json",
    ]);
    assert_eq!(
        [num(&v["s"]), num(&v["t"]), num(&v["u"])],
        [1.0, 1.0, FRAC_PI_2]
    );
}

#[test]
fn texture_to_point_by_hand() {
    let v = json(&[
        "texmap", "cylinder", "--radius", "2", "--height", "4", "--st", "0.5,0.25", "--json",
    ]);
    let keys: Vec<&String> = v.as_object().unwrap().keys().collect();
    assert_eq!(keys, ["point", "u", "v"]);
    assert!((num(&v["u"]) - FRAC_PI_4).abs() < 1e-15);
    assert_eq!(num(&v["v"]), 1.0);
    let p: Vec<f64> = v["point"].as_array().unwrap().iter().map(num).collect();
    let r2 = 2f64.sqrt();
    assert!(
        (p[0] - r2).abs() < 1e-15 && (p[1] - r2).abs() < 1e-15 && p[2] == 1.0,
        "{p:?}"
    );
    // s = 1 lands exactly on the plane x = 0 (cos(π/2) would leave 6·10⁻¹⁷ · r).
    let v = json(&[
        "texmap", "cylinder", "--radius", "2", "--height", "4", "--st", "1,1", "--json",
    ]);
    let p: Vec<f64> = v["point"].as_array().unwrap().iter().map(num).collect();
    assert_eq!(p, [0.0, 2.0, 4.0]);
}

#[test]
fn off_surface_and_bad_input_exit_2_with_one_line() {
    for extra in [
        &["--point", "1,1,1"][..], // x² + y² = 2 ≠ 4
        &["--point", "-2,0,1"],    // x < 0
        &["--point", "0,-2,1"],    // y < 0
        &["--point", "2,0,5"],     // z > h
        &["--point", "2,0,-0.5"],  // z < 0
        &["--point", "2,0"],       // two numbers
        &["--point", "a,b,c"],
        &["--point", "nan,0,0"],
        &["--st", "1.5,0"],
        &["--st", "0.5"],
        &["--st", "0.5,-0.1"],
        &["--point", "2,0,0", "--st", "0,0"],
        &[],
    ] {
        let args = cyl(extra);
        refused(&args.iter().map(String::as_str).collect::<Vec<_>>());
    }
    for (r, h) in [
        ("0", "1"),
        ("-1", "1"),
        ("1", "0"),
        ("1", "-3"),
        ("nan", "1"),
        ("x", "1"),
    ] {
        refused(&[
            "texmap", "cylinder", "--radius", r, "--height", h, "--point", "1,0,0",
        ]);
    }
}
