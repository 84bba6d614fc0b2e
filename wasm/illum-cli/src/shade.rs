//! `illum shade --model phong|blinn --normal x,y,z --light x,y,z --view x,y,z --ka A --ia I
//! --kd D --ks S --ns N --il L --json`: the illumination model of the slides at one point, in
//! f64 — `I = k_a·I_a + I_l·[k_d·(N·L) + k_s·(V·R)^n_s]` (Phong) or with `(N·H)^n_s` (Blinn).

use crate::args::{clip, parse_vec3};
use crate::Output;
use glam::DVec3;
use illum::light::Light;
use illum::shading::{Lighting, Material, Passes, Rgb, Specular};
use serde_json::json;

#[derive(clap::Args)]
pub struct Args {
    /// The specular term: phong (V·R)^n_s or blinn (N·H)^n_s.
    #[arg(long, value_parser = ["phong", "blinn"], default_value = "phong")]
    pub model: String,
    /// The surface normal N (any non-zero length).
    #[arg(long, allow_hyphen_values = true)]
    pub normal: String,
    /// The direction from the surface towards the light (any non-zero length).
    #[arg(long, allow_hyphen_values = true)]
    pub light: String,
    /// The direction from the surface towards the viewer (any non-zero length).
    #[arg(long, allow_hyphen_values = true)]
    pub view: String,
    #[arg(long, default_value_t = 0.1, allow_hyphen_values = true)]
    pub ka: f64,
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    pub ia: f64,
    #[arg(long, default_value_t = 0.7, allow_hyphen_values = true)]
    pub kd: f64,
    #[arg(long, default_value_t = 0.2, allow_hyphen_values = true)]
    pub ks: f64,
    #[arg(long, default_value_t = 32.0, allow_hyphen_values = true)]
    pub ns: f64,
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    pub il: f64,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
}

/// A direction flag: finite, not zero.
fn direction(flag: &str, text: &str) -> Result<DVec3, String> {
    let v = parse_vec3(flag, text)?;
    if v.length_squared() == 0.0 || !v.length_squared().is_finite() {
        return Err(format!(
            "{flag}: must be a non-zero direction, got '{}'",
            clip(text)
        ));
    }
    Ok(v)
}

pub fn run(a: &Args) -> Result<Output, String> {
    let n = direction("--normal", &a.normal)?;
    let l = direction("--light", &a.light)?;
    let v = direction("--view", &a.view)?;
    let material = Material {
        ka: Rgb::grey(a.ka),
        kd: Rgb::grey(a.kd),
        ks: Rgb::grey(a.ks),
        ns: a.ns,
        ..Material::default()
    };
    // The ranges the scene description accepts, checked the same way.
    let check = |name: &str, value: f64, lo: f64, hi: f64| {
        illum::error::check_range(&format!("--{name}"), value, lo, hi).map_err(|e| e.to_string())
    };
    for (name, value) in [("ka", a.ka), ("kd", a.kd), ("ks", a.ks)] {
        check(name, value, 0.0, 1.0)?;
    }
    check("ns", a.ns, 0.0, illum::shading::MAX_EXPONENT)?;
    check("ia", a.ia, 0.0, illum::light::MAX_INTENSITY)?;
    check("il", a.il, 0.0, illum::light::MAX_INTENSITY)?;
    let specular = if a.model == "blinn" {
        Specular::Blinn
    } else {
        Specular::Phong
    };
    let lighting = Lighting::<DVec3>::new(
        Rgb::grey(a.ia),
        &[Light::Directional {
            direction: l.to_array(),
            intensity: Rgb::grey(a.il),
        }],
        specular,
        Passes::default(),
    );
    // The surface point at the origin, the viewer along `view`.
    let t = lighting.terms(&material.coefficients(), DVec3::ZERO, n, v);
    let (ambient, diffuse, specular) = (t.ambient.x, t.diffuse.x, t.specular.x);
    let intensity = ambient + diffuse + specular;
    Ok(Output {
        json: json!({
            "intensity": intensity,
            "ambient": ambient,
            "diffuse": diffuse,
            "specular": specular,
            "model": a.model,
        }),
        text: format!(
            "I = {intensity} (ambient {ambient} + diffuse {diffuse} + specular {specular}, {})\n",
            a.model
        ),
    })
}
