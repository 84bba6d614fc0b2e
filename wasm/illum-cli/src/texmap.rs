//! `illum texmap cylinder --radius R --height H --point x,y,z [--json]` → `{u, v, s, t}` (the
//! surface point to texture space: `M_VP⁻¹`'s `(x, y, z) → (u, v)`, then `M_T⁻¹`), and
//! `illum texmap cylinder --radius R --height H --st s,t [--json]` → `{u, v, point}` (the other
//! way: `M_T`, then the surface point), on the quarter cylinder of the slides.

use crate::Output;
use illum::texture::QuarterCylinder;
use serde_json::json;

#[derive(clap::Args)]
pub struct Args {
    #[command(subcommand)]
    pub surface: Surface,
}

#[derive(clap::Subcommand)]
pub enum Surface {
    /// The quarter cylinder x² + y² = r², x, y ≥ 0, 0 ≤ z ≤ h (u = θ, v = z; s = 2u/π, t = v/h).
    Cylinder(CylinderArgs),
}

#[derive(clap::Args)]
pub struct CylinderArgs {
    /// The radius r > 0.
    #[arg(long, allow_hyphen_values = true)]
    pub radius: f64,
    /// The height h > 0.
    #[arg(long, allow_hyphen_values = true)]
    pub height: f64,
    /// A point x,y,z on the surface, mapped to (u, v) and (s, t).
    #[arg(
        long,
        allow_hyphen_values = true,
        required_unless_present = "st",
        conflicts_with = "st"
    )]
    pub point: Option<String>,
    /// Texture coordinates s,t in [0, 1], mapped to (u, v) and the surface point.
    #[arg(long, allow_hyphen_values = true)]
    pub st: Option<String>,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
}

impl Args {
    pub fn json(&self) -> bool {
        match &self.surface {
            Surface::Cylinder(c) => c.json,
        }
    }
}

/// Parses `n` comma-separated numbers for `flag`.
fn parse_numbers(flag: &str, text: &str, n: usize) -> Result<Vec<f64>, String> {
    let parts: Vec<&str> = text.split(',').collect();
    if parts.len() != n {
        return Err(format!(
            "--{flag}: expected {n} comma-separated numbers, got '{text}'"
        ));
    }
    parts
        .iter()
        .map(|p| {
            p.trim()
                .parse::<f64>()
                .map_err(|_| format!("--{flag}: '{}' is not a number", p.trim()))
        })
        .collect()
}

pub fn run(a: &Args) -> Result<Output, String> {
    let Surface::Cylinder(c) = &a.surface;
    let cyl = QuarterCylinder::new(c.radius, c.height).map_err(|e| format!("--{e}"))?;
    match (&c.point, &c.st) {
        (Some(p), None) => {
            let v = parse_numbers("point", p, 3)?;
            let m = cyl
                .to_texture([v[0], v[1], v[2]])
                .map_err(|e| format!("--{e}"))?;
            Ok(Output {
                json: json!({ "u": m.u, "v": m.v, "s": m.s, "t": m.t }),
                text: format!(
                    "(x, y, z) = ({}, {}, {}) → u = θ = {}, v = z = {} → s = 2u/π = {}, t = v/h = {}\n",
                    v[0], v[1], v[2], m.u, m.v, m.s, m.t
                ),
            })
        }
        (None, Some(st)) => {
            let v = parse_numbers("st", st, 2)?;
            // The core names the coordinates st[0] and st[1].
            let m = cyl.from_texture(v[0], v[1]).map_err(|e| format!("--{e}"))?;
            Ok(Output {
                json: json!({ "u": m.u, "v": m.v, "point": m.point }),
                text: format!(
                    "(s, t) = ({}, {}) → u = sπ/2 = {}, v = th = {} → (x, y, z) = ({}, {}, {})\n",
                    v[0], v[1], m.u, m.v, m.point[0], m.point[1], m.point[2]
                ),
            })
        }
        _ => Err("--point or --st: give exactly one of them".into()),
    }
}
