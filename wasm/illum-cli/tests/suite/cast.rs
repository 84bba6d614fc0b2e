//! `illum cast`: closest hits against closed forms on a small scene, errors naming the line or
//! the field, and the Stanford bunny under the 512 × 512 rays of `raydef.json`, of which exactly
//! 110,668 hit (the count its README publishes); every `--accel` structure against brute force,
//! `illum raydef` and `illum raybench`.

use crate::run::illum;
use serde_json::{json, Value};
use std::path::{Path, PathBuf};

/// The project's copies of the shared data (unchanged; `wasm/illum/data/README.md` says where
/// each comes from), found from this crate's folder so that any checkout runs the tests.
const DATA: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../illum/data");

/// A fresh file in this test's temporary folder.
fn temp(name: &str, contents: &str) -> PathBuf {
    let dir = crate::run::scratch("illum-cast");
    let p = dir.join(name);
    std::fs::write(&p, contents).unwrap();
    p
}

fn run_cast(scene: &Path, rays: &Path) -> std::process::Output {
    illum(&[
        "cast",
        "--scene",
        scene.to_str().unwrap(),
        "--rays",
        rays.to_str().unwrap(),
        "--json",
    ])
}

fn cast(scene: &Path, rays: &Path) -> Vec<Value> {
    let out = run_cast(scene, rays);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    assert_eq!(text.trim().lines().count(), 1);
    let v: Value = serde_json::from_str(text.trim()).unwrap();
    v["hits"].as_array().unwrap().clone()
}

fn fails(scene: &Path, rays: &Path, needle: &str) {
    let out = run_cast(scene, rays);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(err.contains(needle), "{err}");
    assert!(out.stdout.is_empty());
}

#[test]
fn small_scene_against_closed_forms() {
    // A sphere of radius 2 at z = −10, and a mesh of two triangles (the square [−1, 1]² at z =
    // −5, split along its diagonal).
    let scene = temp(
        "small.json",
        &json!({
            "camera": {"position": [0, 0, 0]},
            "materials": {"m": {"kd": 0.5}},
            "objects": [
                {"type": "sphere", "center": [0, 0, -10], "radius": 2, "material": "m"},
                {"type": "mesh",
                 "positions": [-1, -1, -5, 1, -1, -5, 1, 1, -5, -1, 1, -5],
                 "indices": [0, 1, 2, 0, 2, 3]}
            ]
        })
        .to_string(),
    );
    let rays = temp(
        "small.rays",
        "0 0 0 0 0 -1\n\
         0.5 -0.5 0 0 0 -2\n\
         -0.5 0.5 0 0 0 -1\n\
         1.5 0 0 0 0 -1\n\
         3 0 0 0 0 -1\n\
         0 0 -10 0 0 1\n",
    );
    let hits = cast(&scene, &rays);
    assert_eq!(hits.len(), 6);
    let hit = |k: usize| {
        (
            hits[k]["t"].as_f64().unwrap(),
            hits[k]["object"].as_u64().unwrap(),
            hits[k]["primitive"].as_u64().unwrap(),
        )
    };
    // Through the square's diagonal (0, 0): exactly one of its two triangles.
    let (t, o, p) = hit(0);
    assert_eq!((t, o), (5.0, 1));
    assert!(p <= 1);
    // Below the diagonal: triangle 0, at t = 5/2 in units of the direction's length 2.
    assert_eq!(hit(1), (2.5, 1, 0));
    assert_eq!(hit(2), (5.0, 1, 1));
    // Beside the square, the sphere: 10 − √(4 − 1.5²).
    let (t, o, p) = hit(3);
    assert!((t - (10.0 - (4.0f64 - 2.25).sqrt())).abs() < 1e-12);
    assert_eq!((o, p), (0, 0));
    assert!(hits[4].is_null());
    // From the sphere's centre towards the square: out of the sphere at t = 2 first.
    assert_eq!(hit(5), (2.0, 0, 0));
}

#[test]
fn bad_lines_and_bad_scenes_exit_2_naming_them() {
    let scene = temp(
        "ok.json",
        r#"{"objects": [{"type": "sphere", "center": [0, 0, -10], "radius": 2}]}"#,
    );
    fails(
        &scene,
        &temp("bad1.rays", "0 0 0 0 0 -1\n0 0 0 0 0\n"),
        "line 2",
    );
    fails(
        &scene,
        &temp("bad2.rays", "0 0 0 0 0 -1\n0 0 0 0 0 -1\n0 0 0 a 0 -1\n"),
        "line 3",
    );
    fails(&scene, &temp("bad3.rays", "0 0 0 0 0 0\n"), "line 1");
    let rays = temp("ok.rays", "0 0 0 0 0 -1\n");
    let bad = |name: &str, text: &str| temp(name, text);
    fails(
        &bad(
            "neg.json",
            r#"{"objects": [{"type": "sphere", "center": [0,0,0], "radius": 1}, {"type": "sphere", "center": [0,0,0], "radius": -2}]}"#,
        ),
        &rays,
        "objects[1].radius",
    );
    fails(
        &bad(
            "field.json",
            r#"{"objects": [{"type": "sphere", "center": [0,0,0], "radius": 1, "colour": 3}]}"#,
        ),
        &rays,
        "objects[0].colour",
    );
    fails(
        &bad(
            "type.json",
            r#"{"objects": [{"type": "mesh", "positions": [0,0,"x"], "indices": []}]}"#,
        ),
        &rays,
        "objects[0].positions[2]",
    );
    fails(
        &bad("top.json", r#"{"objects": [], "lamps": []}"#),
        &rays,
        "lamps",
    );
    fails(Path::new("/nonexistent/scene.json"), &rays, "--scene");
}

/// The rays of `raydef.json`, by its float64 formula, one line each (shortest round-trip
/// decimal, so the binary reads back the same doubles).
fn raydef_rays() -> (String, usize) {
    let d: Value =
        serde_json::from_str(&std::fs::read_to_string(format!("{DATA}/raydef.json")).unwrap())
            .unwrap();
    let v3 = |k: &str| {
        let a = d["camera"][k].as_array().unwrap();
        [0, 1, 2].map(|i| a[i].as_f64().unwrap())
    };
    let (pos, target, up) = (v3("position"), v3("target"), v3("up"));
    let (w, h) = (
        d["width"].as_u64().unwrap() as usize,
        d["height"].as_u64().unwrap() as usize,
    );
    let vfov = d["camera"]["vfov_deg"].as_f64().unwrap();
    let sub = |a: [f64; 3], b: [f64; 3]| [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
    let cross = |a: [f64; 3], b: [f64; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let norm = |a: [f64; 3]| {
        let l = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
        [a[0] / l, a[1] / l, a[2] / l]
    };
    let f = norm(sub(target, pos));
    let r = norm(cross(f, up));
    let u = cross(r, f);
    let t = (vfov.to_radians() / 2.0).tan();
    let mut out = String::with_capacity(w * h * 80);
    for row in 0..h {
        for col in 0..w {
            let sx = (2.0 * (col as f64 + 0.5) / w as f64 - 1.0) * t * (w as f64 / h as f64);
            let sy = (1.0 - 2.0 * (row as f64 + 0.5) / h as f64) * t;
            let d = norm([0, 1, 2].map(|i| f[i] + sx * r[i] + sy * u[i]));
            out += &format!(
                "{} {} {} {} {} {}\n",
                pos[0], pos[1], pos[2], d[0], d[1], d[2]
            );
        }
    }
    assert_eq!(d["ray_count"].as_u64().unwrap() as usize, w * h);
    (out, w * h)
}

#[test]
fn bunny_primary_rays_hit_110668_times() {
    let bunny: Value =
        serde_json::from_str(&std::fs::read_to_string(format!("{DATA}/bunny.json")).unwrap())
            .unwrap();
    let scene = temp(
        "bunny.json",
        &json!({"objects": [{"type": "mesh", "positions": bunny["positions"], "indices": bunny["indices"]}]})
            .to_string(),
    );
    let (text, n) = raydef_rays();
    let rays = temp("bunny.rays", &text);
    let hits = cast(&scene, &rays);
    assert_eq!(hits.len(), n);
    let count = hits.iter().filter(|h| !h.is_null()).count();
    assert_eq!(count, 110_668);
    let triangles = bunny["indices"].as_array().unwrap().len() as u64 / 3;
    for h in hits.iter().filter(|h| !h.is_null()) {
        assert_eq!(h["object"], 0);
        assert!(h["primitive"].as_u64().unwrap() < triangles);
        // The camera is 20 from the bunny's centre; the bunny is a few units across.
        let t = h["t"].as_f64().unwrap();
        assert!(t > 10.0 && t < 30.0, "{t}");
    }
}

/// Runs `illum` with `args` and the one JSON object it prints.
fn json_of(args: &[&str]) -> Value {
    let out = illum(args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_str(String::from_utf8(out.stdout).unwrap().trim()).unwrap()
}

#[test]
fn every_structure_casts_brute_forces_hits() {
    let dir = crate::run::scratch("illum-accel");
    let (scene, rays) = (dir.join("bunny.json"), dir.join("bunny.rays"));
    let (s, r) = (scene.to_str().unwrap(), rays.to_str().unwrap());
    let written = json_of(&["raydef", "--scene", s, "--rays", r, "--json"]);
    assert_eq!(written["ray_count"], 262_144);
    assert_eq!(written["expected_hits"], 110_668);
    // The rays `illum raydef` writes are the ones this test derives from raydef.json itself.
    assert_eq!(std::fs::read_to_string(&rays).unwrap(), raydef_rays().0);
    // Every 37th ray, brute force against each structure.
    let some: String = std::fs::read_to_string(&rays)
        .unwrap()
        .lines()
        .step_by(37)
        .map(|l| format!("{l}\n"))
        .collect();
    let few = temp("few.rays", &some);
    let f = few.to_str().unwrap();
    let brute = json_of(&[
        "cast", "--scene", s, "--rays", f, "--accel", "none", "--json",
    ]);
    assert_eq!(brute["accel"], "none");
    let n = brute["hits"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|h| !h.is_null())
        .count();
    assert!(n > 2000, "{n}");
    for accel in ["bvh", "grid", "octree"] {
        let v = json_of(&[
            "cast", "--scene", s, "--rays", f, "--accel", accel, "--json",
        ]);
        assert_eq!(v["hits"], brute["hits"], "{accel}");
        assert_eq!(v["accel"], accel);
        assert!(v["seconds"].as_f64().unwrap() >= 0.0);
        let (tests, all) = (
            v["tests"].as_u64().unwrap(),
            brute["tests"].as_u64().unwrap(),
        );
        assert!(
            tests * 100 < all,
            "{accel}: {tests} tests against brute force's {all}"
        );
    }
    // Without --accel the plan picks a BVH for the bunny's 3,674 triangles.
    let planned = json_of(&["cast", "--scene", s, "--rays", f, "--json"]);
    assert_eq!(planned["accel"], "bvh");
    // raybench: the whole ray set, all its fields, on two threads.
    let b = json_of(&[
        "raybench",
        "--scene",
        s,
        "--rays",
        r,
        "--threads",
        "2",
        "--json",
    ]);
    assert_eq!(b["rays"], 262_144);
    assert_eq!(b["hits"], 110_668);
    for k in ["seconds", "rays_per_second", "build_seconds"] {
        assert!(b[k].as_f64().unwrap() > 0.0, "{k}");
    }
    assert_eq!(b["threads"], 2);
    // A malformed line of the rays file names its line.
    let bad = temp("bad.rays", "0 5 20 0 0 -1\n0 5 20 0 0\n");
    let out = illum(&[
        "raybench",
        "--scene",
        s,
        "--rays",
        bad.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("line 2"));
    let out = illum(&["cast", "--scene", s, "--rays", f, "--accel", "kd-tree"]);
    assert_eq!(out.status.code(), Some(2));
}
