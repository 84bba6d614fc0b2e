//! Surface detail (slides 99–134): texture mapping and its anti-aliasing, procedural and solid
//! textures, environment maps, bump and displacement mapping, multitexturing.
//!
//! The mapping chain of "Texture Mapping: Principle" is texture space `(s, t)` → surface
//! parameters `(u, v)` (the texture-surface transformation `M_T`) → pixel `(x, y)` (viewing and
//! projection, `M_VP`). Conventions of the whole module are in [`texels`].
//!
//! What a renderer calls, per sample: [`Prepared::sample`] (a texture at a pixel's
//! [`Footprint`]), and the functions of the modules below for mappings, bumps, environments
//! and combinations.

pub mod bump;
pub mod cylinder;
pub mod decode;
pub mod displacement;
pub mod environment;
pub mod filter;
pub mod footprint;
pub mod mapping;
pub mod mipmap;
pub mod multitexture;
pub mod noise;
pub mod perspective;
pub mod prefilter;
pub mod procedural;
pub mod reference;
pub mod sampling;
pub mod sat;
pub mod scanning;
pub mod solid;
pub mod texels;
pub mod trace;
pub mod work;

pub use bump::{bump_normal, BumpMap};
pub use cylinder::QuarterCylinder;
pub use decode::{decode, decode_luminance, decode_with_limits, DecodeLimits, Decoded};
pub use environment::{reflect, CubeMap, DirectionMap, Environment};
pub use filter::{FilterStats, Method, Prepared};
pub use footprint::Footprint;
pub use mapping::TextureSurface;
pub use mipmap::MipMap;
pub use perspective::{PerspectiveSpan, SpanEnd};
pub use sampling::{bilinear, nearest};
pub use sat::SummedAreaTable;
pub use solid::{Solid, SolidTexture};
pub use texels::{Texel, Texture, Wrap, MAX_TEXTURE_SIDE};
pub use work::{Skipped, Skips};

use crate::error::Error;
use crate::measure::Experiment;

/// Every experiment of the module with its default parameters, for `illum report`.
pub fn experiments() -> Vec<Experiment> {
    let mut all =
        filter::experiments(&filter::FilterExperimentParams::default()).unwrap_or_default();
    all.extend(prefilter::experiments());
    all.push(displacement::experiment());
    all
}

/// The names of [`experiments`].
pub fn experiment_names() -> Vec<&'static str> {
    let mut names: Vec<&'static str> = filter::MEASURED
        .iter()
        .map(|&m| filter::experiment_name(m))
        .collect();
    names.extend([
        "envmap-prefilter-cosine",
        "envmap-prefilter-box",
        "displacement-tessellation",
    ]);
    names
}

/// One experiment of [`experiment_names`], built with the widget's JSON parameters.
pub fn experiment_by_name(name: &str, params_json: &str) -> Result<Experiment, Error> {
    if let Some(method) = filter::parse_experiment_name(name) {
        let params = filter::FilterExperimentParams::from_json(params_json)?;
        return filter::experiment(&params, method, Default::default());
    }
    let no_params = || -> Result<(), Error> {
        match serde_json::from_str::<serde_json::Value>(params_json) {
            Ok(serde_json::Value::Object(m)) if m.is_empty() => Ok(()),
            _ => Err(Error::Invalid(format!(
                "{name} parameters: the experiment takes none (expected {{}})"
            ))),
        }
    };
    match name {
        "envmap-prefilter-cosine" => return no_params().map(|_| prefilter::cosine_experiment()),
        "envmap-prefilter-box" => return no_params().map(|_| prefilter::box_experiment()),
        "displacement-tessellation" => return no_params().map(|_| displacement::experiment()),
        _ => {}
    }
    Err(Error::Invalid(format!("unknown experiment '{name}'")))
}
