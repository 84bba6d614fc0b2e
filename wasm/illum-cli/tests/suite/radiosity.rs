//! `illum radiosity`: the furnace's exact B = E/(1 − ρ), the Cornell box per surface, singular
//! systems exit 2, running out of iterations is `"converged": false`.

use crate::run::{illum, one_json};

#[test]
fn furnace_is_e_over_one_minus_rho() {
    for solver in ["direct", "jacobi", "gauss-seidel", "progressive"] {
        let v = one_json(&illum(&[
            "radiosity",
            "--scene",
            "furnace",
            "--rho",
            "0.9",
            "--emission",
            "2",
            "--subdivide",
            "2",
            "--solver",
            solver,
            "--tolerance",
            "1e-10",
            "--json",
        ]));
        assert_eq!(v["patches"], 24);
        assert_eq!(v["converged"], true);
        for k in ["min", "max", "mean"] {
            let b = v["radiosity"][k].as_f64().unwrap();
            assert!((b - 20.0).abs() < 1e-7, "{solver} {k}: {b}");
        }
    }
}

#[test]
fn cornell_per_surface_and_bounces() {
    let v = one_json(&illum(&[
        "radiosity",
        "--scene",
        "cornell",
        "--solver",
        "direct",
        "--subdivide",
        "2",
        "--per-surface",
        "--json",
    ]));
    let s = &v["surfaces"];
    for name in [
        "floor",
        "ceiling",
        "back",
        "left",
        "right",
        "light",
        "short_block",
        "tall_block",
    ] {
        assert!(s[name]["area"].as_f64().unwrap() > 0.0, "{name}");
        assert_eq!(s[name]["radiosity"].as_array().unwrap().len(), 3);
    }
    // The light: 130 × 105 mm emitting π·L; its own radiosity is at least that.
    assert!((s["light"]["area"].as_f64().unwrap() - 13650.0).abs() < 1e-6);
    assert!(s["light"]["radiosity"][0].as_f64().unwrap() >= std::f64::consts::PI * 18.387);
    // The red wall reflects red: its red radiosity exceeds its green.
    assert!(
        s["left"]["radiosity"][0].as_f64().unwrap()
            > 5.0 * s["left"]["radiosity"][1].as_f64().unwrap()
    );
    // Zero bounces: only the light shines.
    let z = one_json(&illum(&[
        "radiosity",
        "--solver",
        "jacobi",
        "--bounces",
        "0",
        "--subdivide",
        "1",
        "--per-surface",
        "--json",
    ]));
    assert_eq!(z["surfaces"]["floor"]["radiosity"][0], 0.0);
}

#[test]
fn singular_and_non_converged() {
    let out = illum(&[
        "radiosity",
        "--scene",
        "furnace",
        "--rho",
        "1",
        "--solver",
        "gauss-seidel",
        "--json",
    ]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(
        err.contains("singular") && err.trim().lines().count() == 1,
        "{err}"
    );
    let v = one_json(&illum(&[
        "radiosity",
        "--scene",
        "furnace",
        "--rho",
        "0.999",
        "--solver",
        "jacobi",
        "--max-iterations",
        "50",
        "--json",
    ]));
    assert_eq!(v["converged"], false);
    assert!(v["message"].as_str().unwrap().contains("more are needed"));
    for args in [
        vec!["radiosity", "--solver", "magic"],
        vec!["radiosity", "--scene", "furnace", "--rho", "2"],
        vec!["radiosity", "--subdivide", "0"],
        vec!["radiosity", "--scene", "/nonexistent.json"],
        vec!["radiosity", "--solver", "direct", "--bounces", "3"],
    ] {
        let out = illum(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8(out.stderr).unwrap();
        assert_eq!(err.trim().lines().count(), 1, "{err}");
    }
}
