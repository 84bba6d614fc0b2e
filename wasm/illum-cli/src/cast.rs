//! `illum cast --scene FILE.json --rays FILE [--accel none|bvh|grid|octree] [--json]`: the
//! closest hit with `t > 0` of every ray in the rays file (one ray per line, `ox oy oz dx dy dz`,
//! any non-zero direction length), in order, over the scene's objects; meshes use the
//! watertight test. `--accel` picks the acceleration structure (`none`: brute force); without
//! it the plan picks one by the scene's size. Every structure gives exactly brute force's hits.
//!
//! Prints `{"hits": [{"t": t, "object": i, "primitive": j} or null, …], "tests": n, "seconds":
//! s, "accel": a, "build_seconds": b}`: `object` indexes the scene's `objects`, `primitive` is
//! the triangle of a mesh (0 for other objects), `t` is in units of the ray's direction; `tests`
//! counts the ray–primitive intersection tests, `seconds` the casting (not reading the files,
//! not building the structure: `build_seconds`). A malformed line exits 2 naming its line
//! number.
//!
//! The scene file is the full scene description (ARCHITECTURE.md "Scene files"; every object
//! type, errors naming the field's path), turned into the ray tracer's shapes by the core
//! ([`illum::ray::Geometry`]): a plane is its square of half side `size`, the teapot its Bézier
//! patches, a cylinder or cone its clipped quadric. Rays are cast through the same one function
//! as the tracer's ([`illum::ray::Geometry::closest`]).

use crate::Output;
use glam::DVec3;
use illum::ray::accel::parallel::{self, CastHit};
use illum::ray::accel::{choose, primitive_count, Accelerated, Structure};
use illum::ray::{Counts, Geometry, Ray64, Shape};
use illum::scene::Scene;
use serde_json::json;
use std::path::{Path, PathBuf};

#[derive(clap::Args)]
pub struct Args {
    /// The scene file (JSON, with `objects`).
    #[arg(long)]
    pub scene: PathBuf,
    /// The rays file: one ray per line, `ox oy oz dx dy dz`.
    #[arg(long)]
    pub rays: PathBuf,
    /// The acceleration structure (default: the plan's choice for the scene's size).
    #[arg(long, value_parser = ["none", "bvh", "grid", "octree"])]
    pub accel: Option<String>,
    /// Print one JSON object instead of one line per ray.
    #[arg(long)]
    pub json: bool,
}

/// The structure `--accel` names, or the plan's for `shapes`.
pub fn structure(accel: &Option<String>, shapes: &[Shape]) -> Result<Structure, String> {
    match accel {
        Some(name) => Structure::parse(name).map_err(|e| format!("--{e}")),
        None => Ok(choose(primitive_count(shapes)).structure),
    }
}

/// The scene built with `structure`, and the seconds the build took.
pub fn build(shapes: Vec<Shape>, structure: Structure) -> (Accelerated, f64) {
    let t0 = std::time::Instant::now();
    let a = Accelerated::build(shapes, structure);
    (a, t0.elapsed().as_secs_f64())
}

/// Reads the rays file.
pub fn load_rays(path: &Path) -> Result<Vec<Ray64>, String> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("--rays: cannot read {}: {e}", path.display()))?;
    parse_rays(&text)
}

/// The scene file's objects as shapes, in file order.
pub fn load_shapes(path: &Path) -> Result<Vec<Shape>, String> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("--scene: cannot read {}: {e}", path.display()))?;
    parse_shapes(&text)
        .map(|g| g.shapes)
        .map_err(|e| format!("--scene {}: {e}", path.display()))
}

/// The shapes of a scene given as JSON text.
pub fn parse_shapes(text: &str) -> Result<Geometry, String> {
    let scene = Scene::from_json(text).map_err(|e| e.to_string())?;
    Geometry::from_scene(&scene).map_err(|e| e.to_string())
}

/// Parses the rays file: six numbers per line; a line of anything else (including a blank
/// line or a zero or non-finite vector) is an error naming its 1-based line number.
pub fn parse_rays(text: &str) -> Result<Vec<Ray64>, String> {
    text.lines()
        .enumerate()
        .map(|(k, line)| {
            let n = k + 1;
            let v: Vec<f64> = line
                .split_whitespace()
                .map(|s| s.parse::<f64>())
                .collect::<Result<_, _>>()
                .map_err(|_| {
                    format!("--rays line {n}: '{line}' holds something other than numbers")
                })?;
            if v.len() != 6 {
                return Err(format!(
                    "--rays line {n}: expected 6 numbers 'ox oy oz dx dy dz', got {}",
                    v.len()
                ));
            }
            Ray64::new(DVec3::new(v[0], v[1], v[2]), DVec3::new(v[3], v[4], v[5]))
                .map_err(|e| format!("--rays line {n}: {e}"))
        })
        .collect()
}

pub fn run(a: &Args) -> Result<Output, String> {
    let shapes = load_shapes(&a.scene)?;
    let rays = load_rays(&a.rays)?;
    let structure = structure(&a.accel, &shapes)?;
    // The triangle of a mesh; other objects (a teapot's patches too) are one primitive.
    let mesh: Vec<bool> = shapes.iter().map(|s| matches!(s, Shape::Mesh(_))).collect();
    let (scene, build_seconds) = build(shapes, structure);
    let t0 = std::time::Instant::now();
    let (mut hits, counts): (Vec<Option<CastHit>>, Counts) = parallel::cast(&scene, &rays, 1);
    let seconds = t0.elapsed().as_secs_f64();
    for h in hits.iter_mut().flatten() {
        if !mesh.get(h.object as usize).copied().unwrap_or(false) {
            h.primitive = 0;
        }
    }
    let mut out_text = String::new();
    for h in &hits {
        match h {
            Some(h) => out_text += &format!("{} {} {}\n", h.t, h.object, h.primitive),
            None => out_text += "miss\n",
        }
    }
    let json = json!({
        "hits": hits,
        "tests": counts.primitive_tests(),
        "seconds": seconds,
        "accel": structure.name(),
        "build_seconds": build_seconds,
    });
    Ok(Output {
        json,
        text: out_text,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scene_errors_name_the_field() {
        let err = |s: &str| parse_shapes(s).err().unwrap();
        assert_eq!(
            err(r#"{"objects": [{"type": "sphere", "center": [0,0,0], "radius": -1}]}"#),
            "objects[0].radius: must be > 0, got -1"
        );
        assert!(
            err(r#"{"objects": [{"type": "sphere", "center": [0,0], "radius": 1}]}"#)
                .starts_with("objects[0].center")
        );
        assert!(
            err(r#"{"objects": [{"type": "sphere", "center": [0,0,0], "radius": "1"}]}"#)
                .starts_with("objects[0].radius")
        );
        assert!(err(r#"{"objects": [{"type": "torus"}]}"#).starts_with("objects[0].type"));
        assert!(err(r#"{"objects": [], "colour": 1}"#).starts_with("colour: unknown"));
        assert!(err(
            r#"{"objects": [{"type": "mesh", "positions": [0,0,0], "indices": [0,0,1]}]}"#
        )
        .starts_with("objects[0].indices[2]"));
        assert!(err(
            r#"{"objects": [{"type": "sphere", "center": [0,0,0], "radius": 1, "r": 2}]}"#
        )
        .starts_with("objects[0].r: unknown field"));
        assert!(err("[]").contains("JSON object"));
        let ok = parse_shapes(
            r#"{"camera": {}, "materials": {"glass": {"kt": 0.9}},
               "objects": [{"type": "sphere", "center": [0,0,0], "radius": 1, "material": "glass"},
                           {"type": "cone", "radius": 1, "height": 2}]}"#,
        )
        .unwrap();
        assert_eq!(ok.shapes.len(), 2);
    }

    #[test]
    fn ray_lines_are_checked_by_number() {
        assert_eq!(parse_rays("0 0 0 1 0 0\n1 2 3 0 0 -1\n").unwrap().len(), 2);
        assert!(parse_rays("0 0 0 1 0 0\n0 0 0 1 0\n")
            .unwrap_err()
            .starts_with("--rays line 2: expected 6"));
        assert!(parse_rays("0 0 0 1 0 x")
            .unwrap_err()
            .starts_with("--rays line 1"));
        assert!(parse_rays("0 0 0 1 0 0\n\n0 0 0 1 0 0")
            .unwrap_err()
            .starts_with("--rays line 2"));
        assert!(parse_rays("0 0 0 0 0 0")
            .unwrap_err()
            .contains("line 1: direction: must be a non-zero vector"));
        assert!(parse_rays("nan 0 0 1 0 0").unwrap_err().contains("origin"));
    }
}
