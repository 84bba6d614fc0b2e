//! `illum shade` and `illum fresnel` against values derived here by hand.

use crate::run::outcome;

fn num(v: &serde_json::Value, k: &str) -> f64 {
    v[k].as_f64().unwrap()
}

#[test]
fn shade_by_hand() {
    // N = z, L at 60° from N (N·L = ½), V on the mirror side: R = V and H = N, so both models
    // give I = k_a·I_a + I_l·(k_d·½ + k_s).
    let l = format!("{},0,0.5", 3f64.sqrt() / 2.0);
    let v = format!("{},0,1.5", -3f64.sqrt() * 1.5);
    for model in ["phong", "blinn"] {
        let (code, j, err) = outcome(&[
            "shade", "--model", model, "--normal", "0,0,3", "--light", &l, "--view", &v, "--ka",
            "0.2", "--ia", "0.5", "--kd", "0.6", "--ks", "0.3", "--ns", "50", "--il", "2",
            "--json",
        ]);
        assert_eq!(code, Some(0), "{err}");
        assert!((num(&j, "ambient") - 0.1).abs() < 1e-15);
        assert!((num(&j, "diffuse") - 0.6).abs() < 1e-12);
        assert!((num(&j, "specular") - 0.6).abs() < 1e-12, "{model}: {j}");
        assert!((num(&j, "intensity") - 1.3).abs() < 1e-12);
    }
    // Phong and Blinn differ off the mirror direction: V 30° from R.
    // Phong: (V·R)^n = cos(30°)^n; Blinn: H halfway between L (60°) and V (−30°) is 15° from N.
    let v = format!(
        "{},0,{}",
        -(30f64.to_radians().sin()),
        30f64.to_radians().cos()
    );
    let spec = |model: &str| {
        let (_, j, _) = outcome(&[
            "shade", "--model", model, "--normal", "0,0,1", "--light", &l, "--view", &v, "--ks",
            "1", "--ns", "10", "--kd", "0", "--ka", "0", "--json",
        ]);
        num(&j, "specular")
    };
    assert!((spec("phong") - 30f64.to_radians().cos().powi(10)).abs() < 1e-12);
    assert!((spec("blinn") - 15f64.to_radians().cos().powi(10)).abs() < 1e-12);
}

#[test]
fn shade_degenerate_cases() {
    // Light behind the surface (L = −N): unlit, ambient only.
    let (_, j, _) = outcome(&[
        "shade", "--normal", "0,0,1", "--light", "0,0,-1", "--view", "0,0,1", "--json",
    ]);
    assert_eq!((num(&j, "diffuse"), num(&j, "specular")), (0.0, 0.0));
    assert!((num(&j, "intensity") - 0.1).abs() < 1e-15);
    // Grazing light: N·L = 0, unlit.
    let (_, j, _) = outcome(&[
        "shade", "--normal", "0,0,1", "--light", "1,0,0", "--view", "0,0,1", "--json",
    ]);
    assert_eq!(num(&j, "diffuse"), 0.0);
    // V = −L: no halfway vector, a finite answer.
    let (code, j, _) = outcome(&[
        "shade", "--model", "blinn", "--normal", "0,0,1", "--light", "0,1,1", "--view", "0,-1,-1",
        "--json",
    ]);
    assert_eq!(code, Some(0));
    assert!(num(&j, "intensity").is_finite());
    // A huge exponent and exponent 0 are finite.
    for ns in ["0", "1000000"] {
        let (code, j, _) = outcome(&[
            "shade", "--normal", "0,0,1", "--light", "0,1,1", "--view", "0,-1,1", "--ns", ns,
            "--json",
        ]);
        assert_eq!(code, Some(0));
        assert!((0.0..=2.0).contains(&num(&j, "intensity")));
    }
    for bad in [
        vec![
            "shade", "--normal", "0,0,0", "--light", "0,0,1", "--view", "0,0,1",
        ],
        vec![
            "shade", "--normal", "0,0,1", "--light", "0,0,1", "--view", "0,0,1", "--kd", "2",
        ],
        vec![
            "shade", "--normal", "1,2", "--light", "0,0,1", "--view", "0,0,1",
        ],
    ] {
        let (code, _, err) = outcome(&bad);
        assert_eq!(code, Some(2), "{bad:?}");
        assert_eq!(err.trim().lines().count(), 1, "{err}");
    }
}

/// The Fresnel equations from the angles, written out here again.
fn by_angles(theta_i: f64, n1: f64, n2: f64) -> f64 {
    let theta_t = (n1 / n2 * theta_i.sin()).asin();
    let rs = (theta_i - theta_t).sin() / (theta_i + theta_t).sin();
    let rp = (theta_i - theta_t).tan() / (theta_i + theta_t).tan();
    (rs * rs + rp * rp) / 2.0
}

#[test]
fn fresnel_by_hand() {
    let f = |args: &[&str]| {
        let mut all = vec!["fresnel"];
        all.extend_from_slice(args);
        all.push("--json");
        let (code, j, err) = outcome(&all);
        assert_eq!(code, Some(0), "{err}");
        (num(&j, "exact"), num(&j, "schlick"))
    };
    // Normal incidence on glass: ((1 − 1.5)/(1 + 1.5))² = 0.04 for both.
    let (e, s) = f(&["--n1", "1", "--n2", "1.5", "--angle", "0"]);
    assert!((e - 0.04).abs() < 1e-15 && (s - 0.04).abs() < 1e-15);
    for deg in ["30", "45", "70"] {
        let t = deg.parse::<f64>().unwrap().to_radians();
        let (e, s) = f(&["--n1", "1", "--n2", "1.5", "--angle", deg]);
        assert!((e - by_angles(t, 1.0, 1.5)).abs() < 1e-12, "{deg}");
        assert!((s - (0.04 + 0.96 * (1.0 - t.cos()).powi(5))).abs() < 1e-12);
    }
    // Glass to air past the critical angle (41.8°): total reflection for both.
    assert_eq!(
        f(&["--n1", "1.5", "--n2", "1", "--angle", "45"]),
        (1.0, 1.0)
    );
    // Below it, Schlick uses the transmitted angle's cosine.
    let t = 30f64.to_radians();
    let (e, s) = f(&["--n1", "1.5", "--n2", "1", "--angle", "30"]);
    assert!((e - by_angles(t, 1.5, 1.0)).abs() < 1e-12);
    let ct = (1.0 - (1.5 * t.sin()).powi(2)).sqrt();
    assert!((s - (0.04 + 0.96 * (1.0 - ct).powi(5))).abs() < 1e-12);
    // A conductor at normal incidence: ((n − 1)² + k²)/((n + 1)² + k²).
    let (e, s) = f(&["--n1", "1", "--n2", "0.155", "--k", "4.828", "--angle", "0"]);
    let want =
        ((0.155f64 - 1.0).powi(2) + 4.828f64.powi(2)) / ((1.155f64).powi(2) + 4.828f64.powi(2));
    assert!((e - want).abs() < 1e-14 && (s - want).abs() < 1e-14);
    // At 89.9° a metal reflects nearly all, never more.
    let (e, _) = f(&[
        "--n1", "1", "--n2", "0.155", "--k", "4.828", "--angle", "89.9",
    ]);
    assert!(e > 0.99 && e < 1.0);
    for bad in [
        vec!["fresnel", "--n1", "0", "--n2", "1.5", "--angle", "10"],
        vec!["fresnel", "--n1", "1", "--n2", "1.5", "--angle", "95"],
        vec![
            "fresnel", "--n1", "1", "--n2", "1.5", "--k", "-1", "--angle", "10",
        ],
        vec!["fresnel", "--n1", "nan", "--n2", "1.5", "--angle", "10"],
    ] {
        let (code, _, err) = outcome(&bad);
        assert_eq!(code, Some(2), "{bad:?}");
        assert_eq!(err.trim().lines().count(), 1);
    }
}
