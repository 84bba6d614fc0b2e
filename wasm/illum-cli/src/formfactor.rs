//! `illum formfactor --from PATCH --to PATCH --method analytic|hemicube|montecarlo
//! [--resolution N] [--hemicubes K] [--samples N] [--seed S] [--json]`: the form factor from the
//! first patch to the second, in f64. Patches are `ox,oy,oz;ux,uy,uz;vx,vy,vz`.

use crate::Output;
use illum::radiosity::form_factor::analytic::{self, AnalyticOptions};
use illum::radiosity::form_factor::hemicube::{self, HemicubeOptions};
use illum::radiosity::form_factor::monte_carlo::{self, Estimator};
use illum::radiosity::Patch;
use serde_json::json;
use std::time::Instant;

#[derive(clap::Args)]
pub struct Args {
    /// The source patch `ox,oy,oz;ux,uy,uz;vx,vy,vz` (front along u × v).
    #[arg(long, allow_hyphen_values = true)]
    pub from: String,
    /// The receiving patch.
    #[arg(long, allow_hyphen_values = true)]
    pub to: String,
    /// analytic, hemicube or montecarlo.
    #[arg(long, default_value = "analytic")]
    pub method: String,
    /// Hemicube resolution (pixels per side of the top face, even).
    #[arg(long, default_value_t = 64)]
    pub resolution: u32,
    /// K × K hemicubes over the source patch.
    #[arg(long, default_value_t = 1)]
    pub hemicubes: u32,
    /// Monte Carlo samples.
    #[arg(long, default_value_t = 1024)]
    pub samples: u32,
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
}

pub fn run(a: &Args) -> Result<Output, String> {
    let from = Patch::parse(&a.from, "--from").map_err(|e| e.to_string())?;
    let to = Patch::parse(&a.to, "--to").map_err(|e| e.to_string())?;
    let start = Instant::now();
    let (f, extra) = match a.method.as_str() {
        "analytic" => {
            let r = analytic::patch_to_patch(&from, &to, &AnalyticOptions::default())
                .map_err(|e| e.to_string())?;
            (
                r.form_factor,
                json!({"evaluations": r.evaluations, "converged": r.converged}),
            )
        }
        "hemicube" => {
            let (f, stats) = hemicube::patch_to_patch(
                &from,
                &to,
                &HemicubeOptions {
                    resolution: a.resolution,
                    hemicubes: a.hemicubes,
                },
            )
            .map_err(|e| format!("--{e}"))?;
            (
                f,
                json!({"resolution": a.resolution, "hemicubes": a.hemicubes, "fragments": stats.fragments}),
            )
        }
        "montecarlo" => {
            let e =
                monte_carlo::patch_to_patch(&from, &to, a.samples, a.seed, Estimator::PointPolygon)
                    .map_err(|e| format!("--{e}"))?;
            (
                e.form_factor,
                json!({"samples": e.samples, "standard_error": e.standard_error}),
            )
        }
        other => {
            return Err(format!(
                "--method: unknown method '{other}' (known: analytic, hemicube, montecarlo)"
            ))
        }
    };
    let seconds = start.elapsed().as_secs_f64();
    let mut object = json!({"form_factor": f, "seconds": seconds, "method": a.method});
    if let (Some(o), Some(x)) = (object.as_object_mut(), extra.as_object()) {
        o.extend(x.clone());
    }
    Ok(Output {
        json: object,
        text: format!("F = {f:.12} ({}, {seconds:.3e} s)\n", a.method),
    })
}
