//! `illum intersect sphere`: both roots in the named precision against closed forms, the
//! documented `t` of a miss, and one-line errors with exit status 2.

use crate::run::illum;

fn sphere(
    center: &str,
    radius: &str,
    origin: &str,
    dir: &str,
    extra: &[&str],
) -> serde_json::Value {
    let mut args = vec![
        "intersect",
        "sphere",
        "--center",
        center,
        "--radius",
        radius,
        "--origin",
        origin,
        "--dir",
        dir,
        "--json",
    ];
    args.extend_from_slice(extra);
    let out = illum(&args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    assert_eq!(text.trim().lines().count(), 1);
    serde_json::from_str(text.trim()).unwrap()
}

fn roots(v: &serde_json::Value) -> Vec<f64> {
    v["t"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

#[test]
fn unit_sphere_and_direction_length() {
    for p in ["f32", "f64"] {
        for m in ["naive", "stable"] {
            let v = sphere(
                "0,0,0",
                "1",
                "0,0,-5",
                "0,0,1",
                &["--precision", p, "--method", m],
            );
            assert_eq!(v["hit"], true);
            assert_eq!(roots(&v), [4.0, 6.0], "{p} {m}");
            assert_eq!(v["precision"], p);
            // Length 2: t is in units of the direction.
            let v = sphere(
                "0,0,0",
                "1",
                "0,0,-5",
                "0,0,2",
                &["--precision", p, "--method", m],
            );
            assert_eq!(roots(&v), [2.0, 3.0]);
        }
    }
    // Defaults: f64, stable.
    let v = sphere("1,2,3", "2", "1,2,-3", "0,0,1", &[]);
    assert_eq!(roots(&v), [4.0, 8.0]);
    assert_eq!(
        (v["precision"].as_str(), v["method"].as_str()),
        (Some("f64"), Some("stable"))
    );
}

#[test]
fn f32_far_sphere_stable_against_naive() {
    // A unit sphere 10⁴ along z, hit centrally: the roots are 10⁴ ∓ 1 exactly. In f32,
    // c = |ΔP|² − r² = 10⁸ − 1 rounds to 10⁸ (ulp 8), so the naive discriminant b² − c is 0 and
    // both of its roots land on 10⁴; the stable form gets them to within an ulp of 10⁴.
    let stable = sphere("0,0,10000", "1", "0,0,0", "0,0,1", &["--precision", "f32"]);
    let naive = sphere(
        "0,0,10000",
        "1",
        "0,0,0",
        "0,0,1",
        &["--precision", "f32", "--method", "naive"],
    );
    let ulp = 2f64.powi(-10); // of 10⁴ in f32
    for (got, want) in roots(&stable).iter().zip([9999.0, 10001.0]) {
        assert!((got - want).abs() <= ulp, "{got} vs {want}");
    }
    let n = roots(&naive);
    assert!(
        (n[0] - 9999.0).abs() > 0.5 && (n[1] - 10001.0).abs() > 0.5,
        "{n:?}"
    );
    // The same in f64 is right either way.
    let f64_naive = sphere("0,0,10000", "1", "0,0,0", "0,0,1", &["--method", "naive"]);
    assert_eq!(roots(&f64_naive), [9999.0, 10001.0]);
    // An off-centre ray, impact parameter 0.6 (as rounded to f32): the roots are 10⁴ ∓ √(1 − b²)
    // = 10⁴ ∓ 0.8; the stable f32 roots are within two ulps of 10⁴, the naive ones are not.
    let b = 0.6f32 as f64;
    let half = (1.0 - b * b).sqrt();
    for (m, close) in [("stable", true), ("naive", false)] {
        let v = sphere(
            "0.6,0,10000",
            "1",
            "0,0,0",
            "0,0,1",
            &["--precision", "f32", "--method", m],
        );
        let t = roots(&v);
        let err = (t[0] - (1e4 - half)).abs().max((t[1] - (1e4 + half)).abs());
        assert_eq!(err <= 2.0 * ulp, close, "{m}: {t:?}");
    }
}

#[test]
fn misses_have_no_roots_and_inside_has_a_negative_one() {
    // The line misses: hit false, t = [].
    let v = sphere("0,0,0", "1", "2,0,-5", "0,0,1", &[]);
    assert_eq!(v["hit"], false);
    assert_eq!(roots(&v), Vec::<f64>::new());
    assert!(v["discriminant"].as_f64().unwrap() < 0.0);
    // The sphere lies behind the origin: the line meets it at t = −6, −4, the ray does not.
    let v = sphere("0,0,-5", "1", "0,0,0", "0,0,1", &["--precision", "f32"]);
    assert_eq!(v["hit"], false);
    assert_eq!(roots(&v), Vec::<f64>::new());
    // From inside: both roots, the first negative.
    let v = sphere("0,0,0", "2", "0,0,1", "0,0,1", &[]);
    assert_eq!(v["hit"], true);
    assert_eq!(roots(&v), [-3.0, 1.0]);
    // Tangent: the double root.
    let v = sphere("0,0,0", "1", "1,0,-5", "0,0,1", &[]);
    assert_eq!(roots(&v), [5.0, 5.0]);
}

#[test]
fn bad_input_exits_2_with_one_line() {
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (vec!["--dir", "0,0,0"], "--dir"),
        (vec!["--dir", "0,0"], "--dir"),
        (vec!["--dir", "0,0,x"], "--dir"),
        (vec!["--radius", "-1"], "--radius"),
        (vec!["--radius", "0"], "--radius"),
        (vec!["--center", "nan,0,0"], "--center"),
        (
            vec!["--center", "1e39,0,0", "--precision", "f32"],
            "--center",
        ),
        (vec!["--dir", "1e-46,0,0", "--precision", "f32"], "--dir"),
        (vec!["--precision", "f16"], "precision"),
    ];
    for (over, flag) in cases {
        let mut args = vec!["intersect", "sphere"];
        let defaults = [
            ("--center", "0,0,0"),
            ("--radius", "1"),
            ("--origin", "0,0,-5"),
            ("--dir", "0,0,1"),
        ];
        for (k, v) in defaults {
            if !over.contains(&k) {
                args.extend([k, v]);
            }
        }
        args.extend(&over);
        args.push("--json");
        let out = illum(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8(out.stderr).unwrap();
        assert_eq!(err.trim().lines().count(), 1, "{err}");
        assert!(err.contains(flag), "{args:?}: {err}");
        assert!(out.stdout.is_empty());
    }
}
