//! `illum fresnel --n1 A --n2 B [--k K] --angle DEG --json` → `{"exact": R, "schlick": S}`: the
//! unpolarized reflectance of the interface from medium `n1` into medium `n2` at the angle of
//! incidence, exact (the Fresnel equations) and by Schlick's approximation, in f64. With `--k`
//! the second medium is a conductor of complex index `B + i·K`; Schlick then uses the exact
//! reflectance at normal incidence as `R₀`.

use crate::Output;
use illum::shading::fresnel;
use serde_json::json;

#[derive(clap::Args)]
pub struct Args {
    /// Refractive index of the medium the light comes from.
    #[arg(long, allow_hyphen_values = true)]
    pub n1: f64,
    /// Refractive index of the medium it meets (the real part for a conductor).
    #[arg(long, allow_hyphen_values = true)]
    pub n2: f64,
    /// Extinction coefficient of a conductor (the imaginary part of its index).
    #[arg(long, allow_hyphen_values = true)]
    pub k: Option<f64>,
    /// Angle of incidence in degrees, from the normal (0 … 90).
    #[arg(long, allow_hyphen_values = true)]
    pub angle: f64,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
}

pub fn run(a: &Args) -> Result<Output, String> {
    let check = |name: &str, v: f64, lo: f64, hi: f64| {
        illum::error::check_range(&format!("--{name}"), v, lo, hi).map_err(|e| e.to_string())
    };
    check("n1", a.n1, 1e-6, 1e6)?;
    check("n2", a.n2, 1e-6, 1e6)?;
    check("angle", a.angle, 0.0, 90.0)?;
    if let Some(k) = a.k {
        check("k", k, 0.0, 1e6)?;
    }
    let cos = a.angle.to_radians().cos();
    let (exact, schlick) = match a.k {
        Some(k) => {
            let exact = fresnel::conductor(cos, a.n1, a.n2, k);
            let r0 = fresnel::conductor(1.0, a.n1, a.n2, k);
            (exact, fresnel::schlick_with_r0(cos, r0))
        }
        None => (
            fresnel::dielectric(cos, a.n1, a.n2),
            fresnel::schlick(cos, a.n1, a.n2),
        ),
    };
    Ok(Output {
        json: json!({"exact": exact, "schlick": schlick}),
        text: format!("exact {exact}, Schlick {schlick}\n"),
    })
}
