//! `illum intersect sphere --center x,y,z --radius r --origin x,y,z --dir x,y,z
//! [--precision f32|f64] [--method naive|stable] [--json]`: the two ray-sphere formulas of
//! slides 57–58, computed entirely in the named precision.
//!
//! Prints `{"hit": bool, "t": [t0, t1], …}`. `t` holds both roots of the ray's line in
//! ascending order, in units of the given direction (which need not be unit length; a tangent
//! gives two equal roots). `hit` is true when the ray `P_0 + t·u`, `t > 0`, reaches the sphere,
//! i.e. the discriminant is non-negative and `t1 > 0`; then `t0` may be negative (the origin is
//! inside, or on the sphere with `t0 = 0`). Without a hit — the line misses, or the sphere lies
//! wholly behind the origin — `t` is `[]`. In f32 the roots are printed as the exact values of
//! the f32 results. Also printed: `discriminant` (as the method computes it, per unit length²),
//! `precision` and `method`.

use crate::args::{parse_number, parse_vec3};
use crate::Output;
use glam::{DVec3, Vec3};
use illum::ray::real::{Real, Vector};
use illum::ray::sphere::{roots, Method};
use illum::ray::Ray;
use serde_json::json;

#[derive(clap::Args)]
pub struct Args {
    #[command(subcommand)]
    pub shape: Shape,
}

#[derive(clap::Subcommand)]
pub enum Shape {
    /// Ray against sphere, by the naive or the stable formula, in f32 or f64.
    Sphere(SphereArgs),
}

impl Args {
    pub fn json(&self) -> bool {
        match &self.shape {
            Shape::Sphere(s) => s.json,
        }
    }
}

#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Precision {
    F32,
    F64,
}

#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum MethodArg {
    Naive,
    Stable,
}

#[derive(clap::Args)]
pub struct SphereArgs {
    /// The sphere's centre `x,y,z`.
    #[arg(long, allow_hyphen_values = true)]
    pub center: String,
    /// The radius (> 0).
    #[arg(long, allow_hyphen_values = true)]
    pub radius: String,
    /// The ray's origin `x,y,z`.
    #[arg(long, allow_hyphen_values = true)]
    pub origin: String,
    /// The ray's direction `x,y,z` (any non-zero length; t is in its units).
    #[arg(long, allow_hyphen_values = true)]
    pub dir: String,
    #[arg(long, value_enum, default_value = "f64")]
    pub precision: Precision,
    #[arg(long, value_enum, default_value = "stable")]
    pub method: MethodArg,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
}

/// The inputs in precision `V`, each checked to survive the rounding (finite, and the
/// direction non-zero, the radius positive).
fn solve<V: Vector>(
    center: DVec3,
    radius: f64,
    origin: DVec3,
    dir: DVec3,
    method: Method,
) -> Result<(bool, Vec<f64>, f64), String> {
    let name = <V::R as Real>::NAME;
    let vec = |flag: &str, v: DVec3| {
        let r = V::from_dvec3(v);
        if r.is_finite() {
            Ok(r)
        } else {
            Err(format!("{flag}: {v} is outside the {name} range"))
        }
    };
    let (c, o, u) = (
        vec("--center", center)?,
        vec("--origin", origin)?,
        vec("--dir", dir)?,
    );
    let r = <V::R as Real>::from_f64(radius);
    if !(r > <V::R as Real>::ZERO && r.is_finite()) {
        return Err(format!(
            "--radius: must be > 0 and finite in {name}, got {radius}"
        ));
    }
    let ray = Ray::new(o, u).map_err(|e| format!("--dir: {}", message_of(&e)))?;
    let result = roots(c, r, &ray, method);
    let t = result.t.map(|[t0, t1]| [t0.to_f64(), t1.to_f64()]);
    if let Some([t0, t1]) = t {
        if !(t0.is_finite() && t1.is_finite()) {
            return Err(format!(
                "--dir: the roots exceed the {name} range (direction too short for this distance)"
            ));
        }
    }
    let hit = t.is_some_and(|[_, t1]| t1 > 0.0);
    let t = if hit {
        t.map(|t| t.to_vec()).unwrap_or_default()
    } else {
        vec![]
    };
    Ok((hit, t, result.discriminant.to_f64()))
}

/// The message of a core error without its field path (the CLI names the flag instead).
fn message_of(e: &illum::Error) -> String {
    match e {
        illum::Error::InvalidParameter { message, .. } => message.clone(),
        illum::Error::Invalid(m) => m.clone(),
    }
}

pub fn run(a: &Args) -> Result<Output, String> {
    let Shape::Sphere(s) = &a.shape;
    let center = parse_vec3("--center", &s.center)?;
    let origin = parse_vec3("--origin", &s.origin)?;
    let dir = parse_vec3("--dir", &s.dir)?;
    let radius = parse_number("--radius", &s.radius)?;
    if dir == DVec3::ZERO {
        return Err("--dir: must be a non-zero vector".into());
    }
    let method = match s.method {
        MethodArg::Naive => Method::Naive,
        MethodArg::Stable => Method::Stable,
    };
    let (hit, t, discriminant) = match s.precision {
        Precision::F32 => solve::<Vec3>(center, radius, origin, dir, method)?,
        Precision::F64 => solve::<DVec3>(center, radius, origin, dir, method)?,
    };
    let (precision, method_name) = (
        match s.precision {
            Precision::F32 => "f32",
            Precision::F64 => "f64",
        },
        match method {
            Method::Naive => "naive",
            Method::Stable => "stable",
        },
    );
    let json = json!({
        "hit": hit,
        "t": t,
        "discriminant": discriminant,
        "precision": precision,
        "method": method_name,
    });
    let text = if hit {
        format!(
            "hit: t = {} and {} ({precision}, {method_name}; discriminant {discriminant})\n",
            t[0], t[1]
        )
    } else {
        format!("no hit ({precision}, {method_name}; discriminant {discriminant})\n")
    };
    Ok(Output { json, text })
}
