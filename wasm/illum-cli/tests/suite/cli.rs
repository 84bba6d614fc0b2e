//! The CLI's contract: `--json` prints exactly one JSON object; bad input exits 2 with one line.

use crate::run::{illum, one_json};
use std::process::Command;

#[test]
fn render_writes_a_png_and_reports_json() {
    let dir = crate::run::scratch("illum-cli");
    let file = dir.join("sphere.png");
    let f = file.to_str().unwrap();
    let out = illum(&[
        "render",
        "--scene",
        "lambert-sphere",
        "--width",
        "40",
        "--height",
        "30",
        "--out",
        f,
        "--json",
    ]);
    let v = one_json(&out);
    assert_eq!(v["width"], 40);
    assert_eq!(v["height"], 30);
    let bytes = std::fs::read(&file).unwrap();
    assert_eq!(&bytes[1..4], b"PNG");
}

#[test]
fn report_lists_the_supersampling_curve() {
    let v = one_json(&illum(&["report", "--json", "--only", "lambert"]));
    let e = &v["experiments"][0];
    assert_eq!(e["name"], "lambert-supersampling");
    let points = e["points"].as_array().unwrap();
    assert!(points.len() >= 5);
    for p in points {
        assert!(p["seconds"].as_f64().unwrap() > 0.0);
        assert!(p["error"].as_f64().unwrap() > 0.0);
    }
}

#[test]
fn bad_input_exits_2_with_one_line() {
    for args in [
        vec!["render", "--scene", "nope", "--out", "/tmp/x.png"],
        vec![
            "render",
            "--scene",
            "lambert-sphere",
            "--width",
            "-3",
            "--out",
            "/tmp/x.png",
        ],
        vec![
            "render",
            "--scene",
            "lambert-sphere",
            "--width",
            "0",
            "--out",
            "/tmp/x.png",
        ],
        vec![
            "render",
            "--scene",
            "lambert-sphere",
            "--params",
            "{\"kd\":7}",
            "--out",
            "/tmp/x.png",
        ],
        vec![
            "render",
            "--scene",
            "lambert-sphere",
            "--params",
            "not json",
            "--out",
            "/tmp/x.png",
        ],
        vec![
            "render",
            "--scene",
            "lambert-sphere",
            "--out",
            "/nonexistent-dir/x.png",
        ],
        vec!["render"],
        vec!["frobnicate"],
        vec![],
    ] {
        let out = illum(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8(out.stderr).unwrap();
        assert_eq!(err.trim().lines().count(), 1, "{args:?}: {err}");
        assert!(err.starts_with("illum: "), "{err}");
        assert!(!err.contains("panicked"), "{err}");
        assert!(out.stdout.is_empty());
    }
}

fn temp_dir(name: &str) -> std::path::PathBuf {
    crate::run::scratch(&format!("illum-cli-{name}"))
}

#[test]
fn catalog_lists_every_entry_with_its_defaults() {
    let v = one_json(&illum(&["catalog", "--json"]));
    let names = |k: &str| -> Vec<String> {
        v[k].as_array()
            .unwrap()
            .iter()
            .map(|e| e["name"].as_str().unwrap().to_string())
            .collect()
    };
    for s in [
        "lambert-sphere",
        "polygon-scene",
        "teapot",
        "shading-compare",
        "scene-file",
    ] {
        assert!(names("scenes").contains(&s.to_string()), "{s}");
    }
    for t in [
        "gouraud",
        "phong-normals",
        "scanline-profile",
        "highlight-light",
    ] {
        assert!(names("traces").contains(&t.to_string()), "{t}");
    }
    assert!(names("experiments").contains(&"lambert-supersampling".to_string()));
    let lambert = &v["scenes"][0];
    assert_eq!(lambert["defaults"]["kd"], 0.8);
    assert!(lambert["spec"]["fields"].is_array());
}

#[test]
fn every_trace_reproduces_from_the_shell() {
    let v = one_json(&illum(&["trace", "--name", "gouraud", "--json"]));
    assert_eq!(v["name"], "gouraud");
    assert!(v["trace"]["pixels"].as_array().unwrap().len() > 10);
    let p = r#"{"scene": {"mesh": "cylinder", "tessellation": 6}, "width": 64, "height": 48, "row": 24}"#;
    let v = one_json(&illum(&[
        "trace",
        "--name",
        "scanline-profile",
        "--params",
        p,
        "--json",
    ]));
    assert_eq!(v["trace"]["row"], 24);
    assert_eq!(v["trace"]["intensity"].as_array().unwrap().len(), 64);
}

#[test]
fn render_takes_every_catalog_scene_and_scene_files() {
    let dir = temp_dir("render");
    // A scene with several images writes them all.
    let out = dir.join("compare.png");
    let v = one_json(&illum(&[
        "render",
        "--scene",
        "shading-compare",
        "--width",
        "32",
        "--height",
        "32",
        "--out",
        out.to_str().unwrap(),
        "--json",
    ]));
    let images = v["images"].as_array().unwrap();
    assert_eq!(images.len(), 6);
    for p in images {
        assert!(std::fs::metadata(p.as_str().unwrap()).unwrap().len() > 0);
    }
    // A scene file, with its errors naming the field.
    let file = dir.join("scene.json");
    std::fs::write(
        &file,
        r#"{"lights": [{"type": "point", "position": [0, -6, 6]}],
            "objects": [{"type": "sphere", "center": [0, 0, 1], "radius": 1}]}"#,
    )
    .unwrap();
    let png = dir.join("scene.png");
    let v = one_json(&illum(&[
        "render",
        "--scene",
        file.to_str().unwrap(),
        "--shading",
        "gouraud",
        "--width",
        "40",
        "--height",
        "30",
        "--out",
        png.to_str().unwrap(),
        "--json",
    ]));
    assert_eq!(v["stats"]["shading"], "gouraud");
    assert_eq!(v["stats"]["objects"], 1);
    std::fs::write(
        &file,
        r#"{"objects": [{"type": "sphere", "center": [0, 0, 1], "radius": 1}, {"type": "sphere", "center": [0, 0, 1], "radius": -2}]}"#,
    )
    .unwrap();
    let bad = illum(&[
        "render",
        "--scene",
        file.to_str().unwrap(),
        "--out",
        png.to_str().unwrap(),
    ]);
    assert_eq!(bad.status.code(), Some(2));
    let err = String::from_utf8(bad.stderr).unwrap();
    assert!(
        err.contains("scene.objects[1].radius: must be > 0"),
        "{err}"
    );
}

#[test]
fn out_is_checked_before_rendering_and_never_left_half_written() {
    let dir = temp_dir("out");
    for (out, want) in [
        ("/nonexistent-dir/x.png", "does not exist"),
        (dir.join("x.jpg").to_str().unwrap(), "must name a .png file"),
    ] {
        let r = illum(&["render", "--scene", "lambert-sphere", "--out", out]);
        assert_eq!(r.status.code(), Some(2));
        assert!(String::from_utf8_lossy(&r.stderr).contains(want));
    }
    // A failing render leaves no file behind.
    let target = dir.join("never.png");
    let r = illum(&[
        "render",
        "--scene",
        "lambert-sphere",
        "--params",
        r#"{"kd": 3}"#,
        "--out",
        target.to_str().unwrap(),
    ]);
    assert_eq!(r.status.code(), Some(2));
    assert!(!target.exists());
    assert!(std::fs::read_dir(&dir).unwrap().all(|e| !e
        .unwrap()
        .file_name()
        .to_string_lossy()
        .contains("tmp")));
    let r = illum(&[
        "render",
        "--scene",
        "lambert-sphere",
        "--shading",
        "flat",
        "--out",
        target.to_str().unwrap(),
    ]);
    assert!(String::from_utf8_lossy(&r.stderr).contains("--shading: only the polygon scenes"));
}

/// Runs the CLI through a shell with a limit on its virtual memory.
fn illum_limited(kib: u64, args: &[&str]) -> std::process::Output {
    let quoted: Vec<String> = args.iter().map(|a| format!("'{a}'")).collect();
    Command::new("sh")
        .arg("-c")
        .arg(format!(
            "ulimit -v {kib}; exec '{}' {}",
            env!("CARGO_BIN_EXE_illum"),
            quoted.join(" ")
        ))
        .output()
        .expect("run sh")
}

#[test]
fn work_is_bounded_and_running_out_of_memory_is_one_line() {
    // 256 × 256 samples per pixel at 512 × 512 would take minutes: refused before any work.
    let t = std::time::Instant::now();
    let r = illum(&[
        "render",
        "--scene",
        "lambert-sphere",
        "--params",
        r#"{"samples":256}"#,
        "--out",
        "/tmp/illum-never.png",
    ]);
    assert_eq!(r.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&r.stderr).contains("samples:"));
    assert!(t.elapsed().as_secs_f64() < 5.0);
    // Six 4096 × 4096 images do not fit in 1 GiB: exit 2 with one line, not an abort.
    let dir = temp_dir("oom");
    let out = dir.join("big.png");
    let r = illum_limited(
        1 << 20,
        &[
            "render",
            "--scene",
            "shading-compare",
            "--width",
            "4096",
            "--height",
            "4096",
            "--out",
            out.to_str().unwrap(),
        ],
    );
    assert_eq!(r.status.code(), Some(2), "{:?}", r.status);
    let err = String::from_utf8(r.stderr).unwrap();
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(err.starts_with("illum: out of memory"), "{err}");
    assert!(!out.exists());
}

#[test]
fn messages_stay_short_and_failed_writes_fail() {
    // As long as one argument may be (the kernel refuses more than 128 KiB per argument).
    let huge = "9".repeat(100_000);
    let r = illum(&[
        "render",
        "--scene",
        "lambert-sphere",
        "--width",
        &huge,
        "--out",
        "/tmp/x.png",
    ]);
    assert_eq!(r.status.code(), Some(2));
    assert!(r.stderr.len() < 400, "{} bytes", r.stderr.len());
    let r = illum(&["render", "--scene", &huge, "--out", "/tmp/x.png"]);
    assert!(r.stderr.len() < 400, "{} bytes", r.stderr.len());
    // Output to a full disk is an error, not a success.
    let full = std::fs::OpenOptions::new().write(true).open("/dev/full");
    if let Ok(full) = full {
        let r = Command::new(env!("CARGO_BIN_EXE_illum"))
            .args(["catalog", "--json"])
            .stdout(full)
            .output()
            .unwrap();
        assert_eq!(r.status.code(), Some(2));
        assert!(String::from_utf8_lossy(&r.stderr).contains("could not write"));
    }
}
