//! `illum radiosity --scene cornell|furnace|FILE.json --solver direct|jacobi|gauss-seidel|
//! progressive|hierarchical|stochastic [--rho R] [--emission E] [--subdivide N] [--tolerance T]
//! [--max-iterations K] [--bounces N] [--per-surface] [--form-factors analytic|hemicube|montecarlo]
//! [--resolution N] [--json]`: solves a radiosity scene in f64.
//!
//! JSON: `{"patches", "iterations", "seconds", "residual", "converged", "radiosity": {"min",
//! "max", "mean"}}` (min and max over every element and channel, mean area-weighted over the
//! elements' channel average), with `--per-surface` also `"surfaces": {NAME: {"area",
//! "radiosity": [r, g, b]}}`. A singular system exits 2 with why; running out of iterations is
//! `"converged": false` with a `"message"`.

use crate::Output;
use illum::radiosity::form_factor::Method;
use illum::radiosity::solve::SolveOptions;
use illum::radiosity::{cornell_box, furnace, run as solve_scene, Params, Scene, SolverKind};
use serde_json::{json, Map, Value};
use std::time::Instant;

#[derive(clap::Args)]
pub struct Args {
    /// cornell, furnace, or a scene file (JSON).
    #[arg(long, default_value = "cornell")]
    pub scene: String,
    #[arg(long, default_value = "progressive")]
    pub solver: String,
    /// The furnace's reflectance (every patch).
    #[arg(long)]
    pub rho: Option<f64>,
    /// The furnace's emission E (every patch).
    #[arg(long)]
    pub emission: Option<f64>,
    /// Each scene patch into N × N elements.
    #[arg(long, default_value_t = 4)]
    pub subdivide: u32,
    #[arg(long, default_value_t = 1e-6)]
    pub tolerance: f64,
    #[arg(long, default_value_t = 100_000)]
    pub max_iterations: u32,
    /// Stop after N bounces of light (jacobi, hierarchical, stochastic).
    #[arg(long)]
    pub bounces: Option<u32>,
    /// Also report the area-averaged radiosity of each named surface.
    #[arg(long)]
    pub per_surface: bool,
    /// How the form factors are computed.
    #[arg(long, default_value = "analytic")]
    pub form_factors: String,
    /// Hemicube resolution when --form-factors hemicube.
    #[arg(long, default_value_t = 64)]
    pub resolution: u32,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
}

fn scene_of(a: &Args) -> Result<Scene, String> {
    match a.scene.as_str() {
        "cornell" => {
            if a.rho.is_some() || a.emission.is_some() {
                return Err("--rho/--emission: only the furnace takes them".into());
            }
            Ok(cornell_box())
        }
        "furnace" => furnace(a.rho.unwrap_or(0.5), a.emission.unwrap_or(1.0), 1.0)
            .map_err(|e| format!("--{e}")),
        file => {
            let text = std::fs::read_to_string(file)
                .map_err(|e| format!("--scene: cannot read '{file}': {e}"))?;
            Scene::from_json(&text).map_err(|e| format!("--scene {file}: {e}"))
        }
    }
}

pub fn run(a: &Args) -> Result<Output, String> {
    let scene = scene_of(a)?;
    let solver = SolverKind::from_name(&a.solver).map_err(|e| format!("--{e}"))?;
    let form_factors = match a.form_factors.as_str() {
        "analytic" => Method::default(),
        "hemicube" => Method::Hemicube {
            resolution: a.resolution,
            hemicubes: 1,
        },
        "montecarlo" => Method::MonteCarlo {
            samples: 64,
            seed: 0,
        },
        other => {
            return Err(format!(
                "--form-factors: unknown method '{other}' (known: analytic, hemicube, montecarlo)"
            ))
        }
    };
    let params = Params {
        subdivide: a.subdivide,
        solver,
        form_factors,
        solve: SolveOptions {
            tolerance: a.tolerance,
            max_iterations: a.max_iterations,
            bounces: a.bounces,
            ..SolveOptions::default()
        },
        ..Params::default()
    };
    let start = Instant::now();
    let r = solve_scene(&scene, &params).map_err(|e| match e {
        illum::Error::InvalidParameter { .. } => format!("--{}", e.to_string().replace('_', "-")),
        other => other.to_string(),
    })?;
    let seconds = start.elapsed().as_secs_f64();
    let s = r.summary();
    let finite = |x: f64| if x.is_finite() { x } else { f64::MAX };
    let mut object = json!({
        "scene": a.scene,
        "solver": solver.name(),
        "patches": r.patches.len(),
        "iterations": r.solution.iterations,
        "seconds": seconds,
        "residual": finite(r.solution.residual),
        "converged": r.solution.converged,
        "radiosity": {"min": finite(s.min), "max": finite(s.max), "mean": finite(s.mean)},
    });
    if let Some(m) = &r.solution.message {
        object["message"] = json!(m);
    }
    let mut text = format!(
        "{} patches, {} {} iterations, residual {:.3e}, {}converged, {seconds:.3} s; radiosity min {:.6} max {:.6} mean {:.6}\n",
        r.patches.len(),
        r.solution.iterations,
        solver.name(),
        r.solution.residual,
        if r.solution.converged { "" } else { "not " },
        s.min,
        s.max,
        s.mean
    );
    if a.per_surface {
        let mut surfaces = Map::new();
        for sr in r.surfaces() {
            text += &format!(
                "{:<12} area {:>12.3} radiosity {:.6} {:.6} {:.6}\n",
                sr.name, sr.area, sr.radiosity[0], sr.radiosity[1], sr.radiosity[2]
            );
            surfaces.insert(
                sr.name.clone(),
                json!({"area": sr.area, "radiosity": sr.radiosity.map(finite)}),
            );
        }
        object["surfaces"] = Value::Object(surfaces);
    }
    Ok(Output { json: object, text })
}
