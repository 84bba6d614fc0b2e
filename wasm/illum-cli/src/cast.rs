//! `illum cast --scene FILE.json --rays FILE [--json]`: the closest hit with `t > 0` of every
//! ray in the rays file (one ray per line, `ox oy oz dx dy dz`, any non-zero direction length),
//! in order, over the scene's objects by brute force; meshes use the watertight test.
//!
//! Prints `{"hits": [{"t": t, "object": i, "primitive": j} or null, …]}`: `object` indexes the
//! scene's `objects`, `primitive` is the triangle of a mesh (0 for other objects), `t` is in units
//! of the ray's direction. A malformed line exits 2 naming its line number.
//!
//! The scene is read by [`load_shapes`], which understands the part of the scene format that
//! casting needs — `objects` of type `sphere {center, radius}` and `mesh {positions, indices}`
//! — until the core's scene description replaces it. The other top-level fields of the format
//! (`camera`, `lights`, `materials`) and an object's `material` are accepted and not read;
//! anything else, and every wrong type or value, is an error naming the field's path
//! (`objects[2].radius`).

use crate::Output;
use glam::DVec3;
use illum::ray::{closest_hit, Counts, Ray64, Shape, Sphere, TriangleMesh};
use serde_json::{json, Map, Value};
use std::path::{Path, PathBuf};

#[derive(clap::Args)]
pub struct Args {
    /// The scene file (JSON, with `objects`).
    #[arg(long)]
    pub scene: PathBuf,
    /// The rays file: one ray per line, `ox oy oz dx dy dz`.
    #[arg(long)]
    pub rays: PathBuf,
    /// Print one JSON object instead of one line per ray.
    #[arg(long)]
    pub json: bool,
}

/// The scene file's objects as shapes, in file order.
pub fn load_shapes(path: &Path) -> Result<Vec<Shape>, String> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("--scene: cannot read {}: {e}", path.display()))?;
    parse_shapes(&text).map_err(|e| format!("--scene {}: {e}", path.display()))
}

/// The objects of a scene given as JSON text (see the module comment for what is read).
pub fn parse_shapes(text: &str) -> Result<Vec<Shape>, String> {
    let root: Value = serde_json::from_str(text).map_err(|e| format!("not valid JSON: {e}"))?;
    let root = root.as_object().ok_or("the scene must be a JSON object")?;
    for key in root.keys() {
        if !["objects", "camera", "lights", "materials"].contains(&key.as_str()) {
            return Err(format!("{key}: unknown field"));
        }
    }
    let objects = root
        .get("objects")
        .ok_or("objects: missing")?
        .as_array()
        .ok_or("objects: must be an array")?;
    objects
        .iter()
        .enumerate()
        .map(|(i, o)| parse_object(&format!("objects[{i}]"), o))
        .collect()
}

fn parse_object(path: &str, value: &Value) -> Result<Shape, String> {
    let obj = value
        .as_object()
        .ok_or(format!("{path}: must be an object"))?;
    let kind = obj
        .get("type")
        .ok_or(format!("{path}.type: missing"))?
        .as_str()
        .ok_or(format!("{path}.type: must be a string"))?;
    let allowed: &[&str] = match kind {
        "sphere" => &["type", "center", "radius", "material"],
        "mesh" => &["type", "positions", "indices", "material"],
        other => return Err(format!("{path}.type: unknown object type '{other}'")),
    };
    for key in obj.keys() {
        if !allowed.contains(&key.as_str()) {
            return Err(format!("{path}.{key}: unknown field for a {kind}"));
        }
    }
    if let Some(m) = obj.get("material") {
        if !m.is_string() {
            return Err(format!("{path}.material: must be a string"));
        }
    }
    let core_error = |e: illum::Error| format!("{path}.{e}");
    match kind {
        "sphere" => {
            let c = numbers(obj, path, "center")?;
            if c.len() != 3 {
                return Err(format!("{path}.center: must be [x, y, z]"));
            }
            let radius = number(obj, path, "radius")?;
            Sphere::new(DVec3::new(c[0], c[1], c[2]), radius)
                .map(Shape::Sphere)
                .map_err(core_error)
        }
        _ => {
            let positions = numbers(obj, path, "positions")?;
            let indices = field(obj, path, "indices")?
                .as_array()
                .ok_or(format!("{path}.indices: must be an array"))?
                .iter()
                .enumerate()
                .map(|(k, v)| {
                    v.as_u64()
                        .and_then(|i| u32::try_from(i).ok())
                        .ok_or(format!(
                            "{path}.indices[{k}]: must be a non-negative integer below 2^32"
                        ))
                })
                .collect::<Result<Vec<u32>, String>>()?;
            TriangleMesh::from_flat(&positions, &indices)
                .map(Shape::Mesh)
                .map_err(core_error)
        }
    }
}

fn field<'a>(obj: &'a Map<String, Value>, path: &str, key: &str) -> Result<&'a Value, String> {
    obj.get(key).ok_or(format!("{path}.{key}: missing"))
}

fn number(obj: &Map<String, Value>, path: &str, key: &str) -> Result<f64, String> {
    field(obj, path, key)?
        .as_f64()
        .ok_or(format!("{path}.{key}: must be a number"))
}

fn numbers(obj: &Map<String, Value>, path: &str, key: &str) -> Result<Vec<f64>, String> {
    field(obj, path, key)?
        .as_array()
        .ok_or(format!("{path}.{key}: must be an array of numbers"))?
        .iter()
        .enumerate()
        .map(|(k, v)| {
            v.as_f64()
                .ok_or(format!("{path}.{key}[{k}]: must be a number"))
        })
        .collect()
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
    let text = std::fs::read_to_string(&a.rays)
        .map_err(|e| format!("--rays: cannot read {}: {e}", a.rays.display()))?;
    let rays = parse_rays(&text)?;
    let mut counts = Counts::default();
    let hits: Vec<Option<(f64, u32, u32)>> = rays
        .iter()
        .map(|r| {
            closest_hit(&shapes, r, 0.0, f64::INFINITY, &mut counts)
                .map(|h| (h.t, h.object, h.primitive))
        })
        .collect();
    let mut out_text = String::new();
    for h in &hits {
        match h {
            Some((t, o, p)) => out_text += &format!("{t} {o} {p}\n"),
            None => out_text += "miss\n",
        }
    }
    let json = json!({
        "hits": hits
            .iter()
            .map(|h| h.map(|(t, o, p)| json!({"t": t, "object": o, "primitive": p})))
            .collect::<Vec<_>>(),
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
            "objects[0].radius: must be > 0 and finite, got -1"
        );
        assert!(
            err(r#"{"objects": [{"type": "sphere", "center": [0,0], "radius": 1}]}"#)
                .starts_with("objects[0].center")
        );
        assert!(
            err(r#"{"objects": [{"type": "sphere", "center": [0,0,0], "radius": "1"}]}"#)
                .starts_with("objects[0].radius: must be a number")
        );
        assert!(err(r#"{"objects": [{"type": "cone"}]}"#).starts_with("objects[0].type"));
        assert!(err(r#"{"objects": [], "colour": 1}"#).starts_with("colour: unknown"));
        assert!(err(
            r#"{"objects": [{"type": "mesh", "positions": [0,0,0], "indices": [0,0,-1]}]}"#
        )
        .starts_with("objects[0].indices[2]"));
        assert!(err(
            r#"{"objects": [{"type": "mesh", "positions": [0,0,0], "indices": [0,0,1]}]}"#
        )
        .starts_with("objects[0].indices[2]: vertex index 1"));
        assert!(err(
            r#"{"objects": [{"type": "sphere", "center": [0,0,0], "radius": 1, "r": 2}]}"#
        )
        .starts_with("objects[0].r: unknown field"));
        assert!(err("[]").contains("JSON object"));
        let ok = parse_shapes(
            r#"{"camera": {}, "objects": [{"type": "sphere", "center": [0,0,0], "radius": 1,
               "material": "glass"}]}"#,
        )
        .unwrap();
        assert_eq!(ok.len(), 1);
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
