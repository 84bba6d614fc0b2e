//! `illum render --scene NAME|FILE.json [--params JSON] [--shading M] [--spp N] --width W
//! --height H --out FILE.png [--json]`: any scene of the catalog (`illum catalog` lists them), or
//! a scene file, rendered to PNG. A scene with several images writes `FILE.png`, `FILE-1.png`, …
//! A scene file with reflective, transparent, checkered or shadowing content is ray traced
//! (`raytrace`), any other one drawn by the polygon renderer (`scene-file`); the JSON output
//! holds the rays cast by kind and the passes left out with their reason (for a scene file the
//! polygon renderer draws: ray tracing itself, and the ray passes the scene would not need).

use crate::Output;
use illum::catalog::{Screen, Session};
use illum::image::RgbaImage;
use illum::measure::InstantClock;
use illum::scene::{plan, Skipped};
use serde_json::{json, Value};
use std::path::{Path, PathBuf};

#[derive(clap::Args)]
pub struct Args {
    /// A scene of the catalog (lambert-sphere, polygon-scene, teapot, shading-compare, …) or a
    /// scene file (`*.json`, see ARCHITECTURE.md "Scene files").
    #[arg(long)]
    pub scene: String,
    /// The polygon scenes and scene files: the shading method (default phong; `exact` is the
    /// exact-normal reference). With a scene file it asks for the polygon renderer even where
    /// the scene would be ray traced.
    #[arg(long, value_parser = ["flat", "gouraud", "phong", "exact"])]
    pub shading: Option<String>,
    /// Samples per pixel, a square number n² (1, 4, 9, …, 1024): the ray tracer's primary rays
    /// (n × n, jittered) or the lambert sphere's n × n samples.
    #[arg(long)]
    pub spp: Option<u32>,
    #[arg(long, default_value_t = 512)]
    pub width: u32,
    #[arg(long, default_value_t = 512)]
    pub height: u32,
    /// The PNG file to write.
    #[arg(long)]
    pub out: PathBuf,
    /// The scene's parameters as a JSON object, e.g. '{"kd":0.5,"samples":4}' (lambert-sphere)
    /// or '{"tessellation":4,"illumination":{"ia":0.5}}' (teapot); `illum catalog --json` lists
    /// every scene's defaults.
    #[arg(long, default_value = "{}")]
    pub params: String,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
}

/// What `--scene`, `--params` and `--shading` ask for: the catalog entry, its parameters, and
/// the ray-tracing passes a scene file sent to the polygon renderer leaves out, with the reason.
struct Request {
    name: String,
    params: Value,
    not_traced: Vec<Skipped>,
}

/// Why a scene file goes to the polygon renderer: no ray, and the ray passes the plan finds it
/// does not need (besides those the renderer reports itself).
fn not_traced(scene: &illum::scene::Scene) -> Vec<Skipped> {
    let p = plan(scene);
    let mut v = vec![Skipped::new(
        "ray tracing",
        "nothing reflective, transparent, checkered or able to cast a shadow: drawn by the polygon renderer",
    )];
    match p.skipped.iter().find(|s| s.pass == "shadow feelers") {
        Some(s) => v.push(s.clone()),
        None => v.push(Skipped::new("shadow feelers", "nothing can block a light")),
    }
    v.extend(p.ray_skipped);
    v
}

/// The catalog entry and parameters `--scene`, `--params` and `--shading` name.
fn request(a: &Args) -> Result<Request, String> {
    let mut not = Vec::new();
    let mut params: Value = serde_json::from_str(&a.params)
        .map_err(|e| format!("--params: not valid JSON ({})", short(&e.to_string())))?;
    if !params.is_object() {
        return Err("--params: must be a JSON object".into());
    }
    let name = if a.scene.ends_with(".json") {
        let text =
            std::fs::read_to_string(&a.scene).map_err(|e| format!("--scene {}: {e}", a.scene))?;
        let scene: Value = serde_json::from_str(&text).map_err(|e| {
            format!(
                "--scene {}: not valid JSON ({})",
                a.scene,
                short(&e.to_string())
            )
        })?;
        // The core decides which renderer the scene needs (a bad field is named here already).
        let parsed = illum::scene::Scene::from_json(&scene.to_string())
            .map_err(|e| format!("--scene {}: scene.{e}", a.scene))?;
        params["scene"] = scene;
        // `--shading` asks for the polygon renderer by name.
        if a.shading.is_some() {
            "scene-file".to_string()
        } else {
            let name = illum::catalog::renderer_for(&parsed);
            if name == "scene-file" {
                not = not_traced(&parsed);
            }
            name.to_string()
        }
    } else {
        a.scene.clone()
    };
    if let Some(spp) = a.spp {
        let n = (spp as f64).sqrt().round() as u32;
        if n * n != spp || n == 0 {
            return Err(format!(
                "--spp: must be a square number n² (1, 4, 9, …, 1024), got {spp}"
            ));
        }
        match name.as_str() {
            "lambert-sphere" => params["samples"] = json!(n),
            "raytrace"
            | "raytrace-light-sources"
            | "raytrace-effects"
            | "raytrace-aspects"
            | "global-illumination"
            | "surfaces" => {
                if !params["options"].is_object() {
                    params["options"] = json!({});
                }
                params["options"]["samples"] = json!(n);
            }
            _ => {
                return Err(format!(
                    "--spp: the scene '{}' takes no samples per pixel",
                    a.scene
                ))
            }
        }
    }
    if let Some(method) = &a.shading {
        if !["polygon-scene", "teapot", "scene-file"].contains(&name.as_str()) {
            return Err(format!(
                "--shading: only the polygon scenes and scene files have a shading method, not '{}'",
                a.scene
            ));
        }
        params["shading"] = json!(method);
    }
    Ok(Request {
        name,
        params,
        not_traced: not,
    })
}

fn short(s: &str) -> &str {
    s.split(" at line ").next().unwrap_or(s)
}

pub fn run(a: &Args) -> Result<Output, String> {
    let Request {
        name,
        params,
        not_traced,
    } = request(a)?;
    check_out(&a.out)?;
    let mut session = Session::new(Box::new(InstantClock::new()));
    let start = std::time::Instant::now();
    let out = session
        .render(&name, &params.to_string(), &Screen::new(a.width, a.height))
        .map_err(|e| e.to_string())?;
    let ms = start.elapsed().as_secs_f64() * 1000.0;
    let paths: Vec<PathBuf> = (0..out.images.len()).map(|k| numbered(&a.out, k)).collect();
    for (img, path) in out.images.iter().zip(&paths) {
        write_png(img, path)?;
    }
    let first = &out.images[0];
    // Rays by kind (0 for a scene drawn without rays) and the passes left out.
    let work = &out.stats["work"];
    let count = |k: &str| work.get(k).and_then(Value::as_u64).unwrap_or(0);
    let rays = json!({
        "primary": count("primary"),
        "shadow": count("shadow"),
        "reflection": count("reflection"),
        "refraction": count("refraction"),
    });
    let mut skipped: Vec<Value> = out
        .stats
        .get("skipped")
        .and_then(Value::as_array)
        .cloned()
        .unwrap_or_default();
    for s in not_traced {
        if !skipped.iter().any(|k| k["pass"] == s.pass.as_str()) {
            skipped.push(json!(s));
        }
    }
    Ok(Output {
        json: json!({
            "rays": rays,
            "skipped": skipped,
            "scene": a.scene,
            "width": first.width,
            "height": first.height,
            "out": a.out.display().to_string(),
            "images": paths.iter().map(|p| p.display().to_string()).collect::<Vec<_>>(),
            "ms": ms,
            "stats": out.stats,
        }),
        text: format!(
            "rendered {} at {}×{} in {:.1} ms → {}\n",
            a.scene,
            first.width,
            first.height,
            ms,
            paths
                .iter()
                .map(|p| p.display().to_string())
                .collect::<Vec<_>>()
                .join(", ")
        ),
    })
}

/// `FILE.png` for the first image, `FILE-k.png` for image k.
fn numbered(out: &Path, k: usize) -> PathBuf {
    if k == 0 {
        return out.to_path_buf();
    }
    let stem = out.file_stem().and_then(|s| s.to_str()).unwrap_or("image");
    out.with_file_name(format!("{stem}-{k}.png"))
}

/// Checks `--out` before any work: a `.png` name in a folder that exists.
fn check_out(out: &Path) -> Result<(), String> {
    if out.extension().and_then(|e| e.to_str()) != Some("png") {
        return Err(format!("--out {}: must name a .png file", out.display()));
    }
    let dir = match out.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    if !dir.is_dir() {
        return Err(format!(
            "--out {}: the folder {} does not exist",
            out.display(),
            dir.display()
        ));
    }
    Ok(())
}

/// Writes RGBA pixels as PNG through a temporary file renamed into place, so that a failed
/// write never leaves a partial file; the error names the file.
pub fn write_png(img: &RgbaImage, path: &Path) -> Result<(), String> {
    let tmp = path.with_extension(format!("png.tmp{}", std::process::id()));
    let written = image::save_buffer_with_format(
        &tmp,
        &img.pixels,
        img.width,
        img.height,
        image::ExtendedColorType::Rgba8,
        image::ImageFormat::Png,
    )
    .map_err(|e| format!("--out {}: {e}", path.display()))
    .and_then(|_| {
        std::fs::rename(&tmp, path).map_err(|e| format!("--out {}: {e}", path.display()))
    });
    if written.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    written
}
