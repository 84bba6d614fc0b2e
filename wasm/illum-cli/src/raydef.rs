//! `illum raydef --scene OUT.json --rays OUT.rays [--json]`: writes the benchmark of the
//! acceleration structures as files `illum cast` and `illum raybench` read: the Stanford bunny
//! as a scene file (one mesh, positions as float32 values) and the 512 × 512 primary rays of
//! `raydef.json` by its float64 formula (shortest round-trip decimals, so they read back as the
//! same doubles). 110,668 of the rays hit.

use crate::Output;
use illum::ray::accel::raydef::{bunny_flat, RayDef, BUNNY_HITS};
use serde_json::json;
use std::fmt::Write;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// The scene file to write.
    #[arg(long)]
    pub scene: PathBuf,
    /// The rays file to write.
    #[arg(long)]
    pub rays: PathBuf,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
}

/// Writes `text` to `path` through a temporary file beside it.
fn write(path: &PathBuf, text: &str, flag: &str) -> Result<(), String> {
    let tmp = path.with_extension("tmp-illum");
    std::fs::write(&tmp, text)
        .and_then(|_| std::fs::rename(&tmp, path))
        .map_err(|e| format!("--{flag}: cannot write {}: {e}", path.display()))
}

pub fn run(a: &Args) -> Result<Output, String> {
    let (positions, indices) = bunny_flat();
    let scene = json!({"objects": [{"type": "mesh", "positions": positions, "indices": indices}]});
    let def = RayDef::get();
    let rays = def.all_rays();
    let mut text = String::with_capacity(rays.len() * 80);
    for r in &rays {
        let (o, d) = (r.origin, r.direction);
        let _ = writeln!(text, "{} {} {} {} {} {}", o.x, o.y, o.z, d.x, d.y, d.z);
    }
    write(&a.scene, &scene.to_string(), "scene")?;
    write(&a.rays, &text, "rays")?;
    Ok(Output {
        json: json!({
            "scene": a.scene,
            "rays": a.rays,
            "ray_count": rays.len(),
            "triangles": indices.len() / 3,
            "expected_hits": BUNNY_HITS,
        }),
        text: format!(
            "wrote {} ({} triangles) and {} ({} rays; {BUNNY_HITS} hit)\n",
            a.scene.display(),
            indices.len() / 3,
            a.rays.display(),
            rays.len()
        ),
    })
}
