//! `illum render --json` on scene files, as the ray-tracing issue words it: `rays` by kind and
//! `skipped` passes with their reason. A scene with a mirror is ray traced (one primary ray per
//! pixel, n² with `--spp n²`, shadow feelers because a sphere can shadow the floor, reflection
//! rays, no refraction rays since k_t = 0); a diffuse single sphere is drawn by the polygon
//! renderer, casts no ray at all and says why; a bad field exits 2 naming it.

use serde_json::Value;
use std::path::PathBuf;
use std::process::Command;

fn dir() -> PathBuf {
    crate::run::scratch("illum-render-rays")
}

/// Renders `scene` (JSON text) at 40 × 30; the exit code, the JSON and stderr.
fn render(name: &str, scene: &str, extra: &[&str]) -> (Option<i32>, Value, String) {
    let d = dir();
    let file = d.join(format!("{name}.json"));
    std::fs::write(&file, scene).unwrap();
    let out = d.join(format!("{name}.png"));
    let mut args = vec![
        "render",
        "--scene",
        file.to_str().unwrap(),
        "--width",
        "40",
        "--height",
        "30",
        "--out",
        out.to_str().unwrap(),
        "--json",
    ];
    args.extend_from_slice(extra);
    let o = Command::new(env!("CARGO_BIN_EXE_illum"))
        .args(&args)
        .output()
        .expect("run illum");
    let stdout = String::from_utf8(o.stdout).unwrap();
    let v = serde_json::from_str(stdout.trim()).unwrap_or(Value::Null);
    (o.status.code(), v, String::from_utf8(o.stderr).unwrap())
}

fn passes(j: &Value) -> Vec<(String, String)> {
    j["skipped"]
        .as_array()
        .expect("skipped is a list")
        .iter()
        .map(|s| {
            (
                s["pass"].as_str().unwrap().to_string(),
                s["reason"].as_str().unwrap().to_string(),
            )
        })
        .collect()
}

const MIRROR: &str = r#"{"camera": {"position": [0, -6, 2], "look_at": [0, 0, 1]},
  "lights": [{"type": "point", "position": [3, -3, 6], "intensity": 1.0}],
  "materials": {"mirror": {"kd": 0.2, "kr": 0.7}, "floor": {"kd": 0.8}},
  "objects": [{"type": "sphere", "center": [0, 0, 1], "radius": 1, "material": "mirror"},
    {"type": "mesh", "positions": [-5, -5, 0, 5, -5, 0, 5, 5, 0, -5, 5, 0],
     "indices": [0, 1, 2, 0, 2, 3], "material": "floor"}]}"#;

#[test]
fn a_mirror_scene_is_ray_traced_and_counts_its_rays_by_kind() {
    let (code, j, err) = render("mirror", MIRROR, &[]);
    assert_eq!(code, Some(0), "{err}");
    let r = &j["rays"];
    assert_eq!(r["primary"], 40 * 30);
    assert!(r["shadow"].as_u64().unwrap() > 0, "{r}");
    assert!(r["reflection"].as_u64().unwrap() > 0, "{r}");
    assert_eq!(r["refraction"], 0);
    let p = passes(&j);
    assert!(
        p.contains(&("refraction rays".into(), "k_t = 0 on every surface".into())),
        "{p:?}"
    );
    assert!(
        !p.iter()
            .any(|(k, _)| k == "shadow feelers" || k == "reflection rays"),
        "{p:?}"
    );
    // 2 × 2 jittered samples: four primary rays per pixel, no "supersampling" skip.
    let (code, j, err) = render("mirror4", MIRROR, &["--spp", "4"]);
    assert_eq!(code, Some(0), "{err}");
    assert_eq!(j["rays"]["primary"], 4 * 40 * 30);
    assert!(!passes(&j).iter().any(|(k, _)| k == "supersampling"));
}

#[test]
fn a_diffuse_single_sphere_casts_no_ray_and_says_why() {
    let scene = r#"{"lights": [{"type": "directional", "direction": [0, -1, 1], "intensity": 1.0}],
      "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1}]}"#;
    let (code, j, err) = render("diffuse", scene, &[]);
    assert_eq!(code, Some(0), "{err}");
    for k in ["primary", "shadow", "reflection", "refraction"] {
        assert_eq!(j["rays"][k], 0, "{k}");
    }
    let p: Vec<String> = passes(&j).into_iter().map(|(k, _)| k).collect();
    for k in [
        "ray tracing",
        "shadow feelers",
        "reflection rays",
        "refraction rays",
    ] {
        assert!(p.contains(&k.to_string()), "{k} in {p:?}");
    }
    assert_eq!(
        p.len(),
        p.iter().collect::<std::collections::HashSet<_>>().len(),
        "{p:?}"
    );
}

#[test]
fn a_bad_field_exits_2_naming_it() {
    for (scene, field) in [
        (
            r#"{"objects": [{"type": "sphere", "center": [0, 0, 0], "radius": -1}]}"#,
            "objects[0].radius",
        ),
        (
            r#"{"objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "colour": 3}]}"#,
            "objects[0].colour",
        ),
        (
            r#"{"objects": [], "camera": {"fov_deg": "wide"}}"#,
            "camera.fov_deg",
        ),
    ] {
        let (code, _, err) = render("bad", scene, &[]);
        assert_eq!(code, Some(2), "{scene}");
        assert!(err.contains(field), "{field}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{err}");
    }
}
