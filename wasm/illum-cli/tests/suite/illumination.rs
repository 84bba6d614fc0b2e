//! The illumination slides' stiff cases through the CLI, end to end: N·L → 0 from both sides,
//! the Brewster angle, n_s from 0 to 10⁶ on the highlight scene, and zero-length vectors in a
//! scene file, each an error naming its field.

use crate::run::outcome;

#[test]
fn the_diffuse_term_goes_to_zero_from_both_sides_of_grazing_light() {
    let mut last = f64::INFINITY;
    for z in ["1e-3", "1e-6", "1e-9", "0", "-1e-9", "-1e-3"] {
        let light = format!("1,0,{z}");
        let (code, j, err) = outcome(&[
            "shade", "--normal", "0,0,1", "--light", &light, "--view", "0,0,1", "--kd", "1",
            "--ks", "0.5", "--json",
        ]);
        assert_eq!(code, Some(0), "{err}");
        let d = j["diffuse"].as_f64().unwrap();
        let s = j["specular"].as_f64().unwrap();
        let want =
            z.parse::<f64>().unwrap().max(0.0) / (1.0 + z.parse::<f64>().unwrap().powi(2)).sqrt();
        assert!(
            (d - want).abs() < 1e-15 && d >= 0.0 && d <= last,
            "{z}: {d}"
        );
        assert!(s >= 0.0 && s.is_finite());
        last = d;
    }
}

#[test]
fn at_the_brewster_angle_only_the_s_polarized_part_is_reflected() {
    // tan θ_B = n₂/n₁; there r_p = 0 and R = r_s²/2 with r_s = (cos θ_i − n cos θ_t)/(cos θ_i + n cos θ_t).
    let n = 1.5f64;
    let b = n.atan();
    let deg = b.to_degrees().to_string();
    let (code, j, err) = outcome(&[
        "fresnel", "--n1", "1", "--n2", "1.5", "--angle", &deg, "--json",
    ]);
    assert_eq!(code, Some(0), "{err}");
    let t = (b.sin() / n).asin();
    let rs = (b.cos() - n * t.cos()) / (b.cos() + n * t.cos());
    assert!(
        (j["exact"].as_f64().unwrap() - rs * rs / 2.0).abs() < 1e-12,
        "{j}"
    );
}

#[test]
fn the_highlight_scene_renders_every_exponent_from_zero_to_a_million() {
    let dir = crate::run::scratch("illum-highlight");
    let out = dir.join("h.png");
    let mut last = u64::MAX;
    for ns in ["0", "1", "30", "1000", "1e6"] {
        let params = format!(r#"{{"shiny_ns": {ns}}}"#);
        let (code, j, err) = outcome(&[
            "render",
            "--scene",
            "highlight",
            "--params",
            &params,
            "--width",
            "64",
            "--height",
            "64",
            "--out",
            out.to_str().unwrap(),
            "--json",
        ]);
        assert_eq!(code, Some(0), "{err}");
        let shiny = &j["stats"]["spheres"][1];
        assert!(shiny["peak"].as_f64().unwrap().is_finite());
        let area = shiny["highlight_pixels"].as_u64().unwrap();
        assert!(area <= last, "{ns}: {area} > {last}");
        last = area;
        assert_eq!(j["images"].as_array().unwrap().len(), 2);
    }
    let (code, _, err) = outcome(&[
        "render",
        "--scene",
        "highlight",
        "--params",
        r#"{"shiny_ns": 2e6}"#,
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(2));
    assert!(
        err.trim_start_matches("illum: ")
            .starts_with("shiny_ns: must lie in [0, "),
        "{err}"
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn zero_length_vectors_in_a_scene_file_name_their_field() {
    let dir = crate::run::scratch("illum-zero");
    let cases = [
        (
            r#"{"objects": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 0]}]}"#,
            "objects[0].normal: must be a non-zero direction",
        ),
        (
            r#"{"lights": [{"type": "spot", "position": [0, 0, 5], "direction": [0, 0, 0]}], "objects": []}"#,
            "lights[0].direction: must be a non-zero direction",
        ),
        (
            r#"{"lights": [{"type": "area", "corner": [0, 0, 5], "u": [0, 0, 0], "v": [0, 1, 0]}], "objects": []}"#,
            "lights[0].u: must be a non-zero direction",
        ),
        (
            r#"{"lights": [{"type": "area", "corner": [0, 0, 5], "u": [1, 0, 0], "v": [2, 0, 0]}], "objects": []}"#,
            "lights[0].v: must not be parallel to u",
        ),
        (
            r#"{"lights": [{"type": "directional", "direction": [0, 0, 0]}], "objects": []}"#,
            "lights[0].direction: must be a non-zero direction",
        ),
    ];
    for (k, (scene, want)) in cases.iter().enumerate() {
        let file = dir.join(format!("s{k}.json"));
        std::fs::write(&file, scene).unwrap();
        let (code, _, err) = outcome(&[
            "render",
            "--scene",
            file.to_str().unwrap(),
            "--out",
            dir.join("x.png").to_str().unwrap(),
        ]);
        assert_eq!(code, Some(2), "{scene}");
        assert!(err.contains(want), "{scene}: {err}");
        assert_eq!(err.trim().lines().count(), 1);
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn render_json_lists_the_passes_the_plan_left_out() {
    let dir = crate::run::scratch("illum-plan");
    let render = |scene: &str| {
        let file = dir.join("scene.json");
        std::fs::write(&file, scene).unwrap();
        let out = dir.join("plan.png");
        let (code, j, err) = outcome(&[
            "render",
            "--scene",
            file.to_str().unwrap(),
            "--width",
            "32",
            "--height",
            "32",
            "--out",
            out.to_str().unwrap(),
            "--json",
        ]);
        assert_eq!(code, Some(0), "{err}");
        let skipped: Vec<(String, String)> = j["stats"]["skipped"]
            .as_array()
            .unwrap()
            .iter()
            .map(|s| {
                (
                    s["pass"].as_str().unwrap().to_string(),
                    s["reason"].as_str().unwrap().to_string(),
                )
            })
            .collect();
        (skipped, j["stats"]["work"].clone())
    };
    // A spotlight at z = 5 aimed further up (+z) cannot reach the sphere at the origin; a point
    // light of intensity 0 adds nothing; k_s = 0 everywhere leaves no specular pass. One sphere is
    // convex and alone, so nothing can shadow it.
    let lights = r#""lights": [
        {"type": "spot", "position": [0, 0, 5], "direction": [0, 0, 1], "intensity": 1},
        {"type": "directional", "direction": [0, 1, 1], "intensity": 0.8},
        {"type": "point", "position": [3, 3, 3], "intensity": 0}],
        "materials": {"m": {"ka": 0.1, "kd": 0.7, "ks": 0}}"#;
    let sphere = r#"{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"}"#;
    let (one, work) = render(&format!(r#"{{{lights}, "objects": [{sphere}]}}"#));
    let passes: Vec<&str> = one.iter().map(|(p, _)| p.as_str()).collect();
    assert_eq!(passes, ["light 0", "light 2", "specular"], "{one:?}");
    assert_eq!(one[0].1, "its cone reaches no object");
    assert_eq!(one[1].1, "its intensity I_l is 0");
    assert_eq!(one[2].1, "k_s = 0 on every surface");
    assert!(work["pixel_shadings"].as_u64().unwrap() > 0, "{work}");
    // A second object can cast a shadow, so the scene goes to the ray tracer, which sends shadow
    // feelers (no "shadows" skip); with k_s > 0 the specular pass runs, and the tracer names the
    // ray passes this scene does not need: no k_t, no k_r, one ray per pixel.
    let box_ = r#"{"type": "box", "min": [-3, -3, -3], "max": [-2, -2, -2], "material": "m"}"#;
    let shiny = lights.replace(r#""ks": 0"#, r#""ks": 0.4"#);
    let (two, _) = render(&format!(r#"{{{shiny}, "objects": [{sphere}, {box_}]}}"#));
    let passes: Vec<&str> = two.iter().map(|(p, _)| p.as_str()).collect();
    assert_eq!(
        passes,
        [
            "light 0",
            "light 2",
            "refraction rays",
            "reflection rays",
            "supersampling"
        ],
        "{two:?}"
    );
    assert_eq!(two[2].1, "k_t = 0 on every surface");
    assert_eq!(two[3].1, "k_r = 0 on every surface");
    std::fs::remove_dir_all(&dir).ok();
}
