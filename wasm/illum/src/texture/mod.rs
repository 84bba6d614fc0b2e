//! Surface detail (slides 99–134): texture mapping and its anti-aliasing, procedural and solid
//! textures, environment maps, bump and displacement mapping, multitexturing.
//!
//! The mapping chain of "Texture Mapping: Principle" is texture space `(s, t)` → surface
//! parameters `(u, v)` (the texture-surface transformation `M_T`) → pixel `(x, y)` (viewing and
//! projection, `M_VP`). Conventions of the whole module are in [`texels`].
//!
//! The files follow the slides:
//! - textures: [`texels`] (the array, wrap and clamp), [`mod@decode`] (PNG, JPEG, HDR under limits),
//!   [`procedural`] (checkerboard, bricks, text);
//! - the chain: [`mapping`] (`M_T` and its inverse), [`cylinder`] (the quarter cylinder of the
//!   slides), [`perspective`] (perspective-correct spans), [`scanning`] (forward against
//!   inverse scanning, with step traces);
//! - anti-aliasing: [`footprint`], [`sampling`] (nearest, bilinear), [`mipmap`], [`sat`],
//!   [`mod@reference`] (the exact area average), [`filter`] (the five methods, `illum texfilter`'s
//!   set-up, the experiments);
//! - procedural and solid: [`noise`], [`solid`];
//! - environment: [`environment`] (sphere, cube and latitude-longitude maps, sky and room),
//!   [`prefilter`] (blurred levels against the lobe integral);
//! - relief: [`bump`] (the slides' N' and the repairs of its problems), [`bump_fd`] (its finite
//!   differences against exact derivatives), [`horizon`] (bump shadows from a horizon map),
//!   [`displacement`];
//! - combinations: [`multitexture`];
//! - plumbing: [`trace`] (step recorders), [`work`] (skipped work, counted).
//!
//! What a renderer calls per fragment: [`Prepared::sample`] with the pixel's [`Footprint`]
//! (from `(s, t)` and its screen derivatives, [`Footprint::from_st`]; the derivatives along a
//! span from [`PerspectiveSpan::at_with_derivative`]); [`bump::bump_normal`] from
//! `(P_u, P_v, n, b_u, b_v)` with `b_u, b_v` from [`BumpMap::gradient`];
//! [`CubeMap::lookup`] / [`CubeMap::lookup_blurred`] or [`DirectionMap::lookup`] at the
//! reflection direction [`environment::reflect_f32`]; [`SolidTexture::eval`] at the object-space
//! point; the layers of [`multitexture`]. Per mesh: [`displacement::displace`] returns a
//! [`crate::geometry::Mesh`].

pub mod bump;
pub mod bump_fd;
pub mod cylinder;
pub mod decode;
pub mod displacement;
pub mod environment;
pub mod filter;
pub mod footprint;
pub mod horizon;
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
pub use decode::{
    decode, decode_base64, decode_luminance, decode_with_limits, DecodeLimits, Decoded,
};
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
    for scheme in [bump::Scheme::Forward, bump::Scheme::Central] {
        all.push(bump_fd::experiment(Default::default(), scheme));
    }
    for name in horizon::EXPERIMENT_NAMES {
        if let Ok(e) = horizon_experiment(name, "{}") {
            all.push(e);
        }
    }
    all
}

/// The parameters of the horizon-map experiments: the bump map (as a scene gives it) and the
/// light in its height-field coordinates (the widget reads it off `bump-horizon-compare`).
#[derive(Debug, Clone, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
struct HorizonParams {
    bump: crate::scene::detail::BumpSpec,
    light: [f32; 3],
}

impl Default for HorizonParams {
    fn default() -> Self {
        HorizonParams {
            bump: crate::scene::detail::BumpSpec::default(),
            light: [0.0, -1.0, 0.25],
        }
    }
}

fn horizon_experiment(name: &str, params_json: &str) -> Result<Experiment, Error> {
    let p: HorizonParams = serde_json::from_str(params_json)
        .map_err(|e| Error::Invalid(format!("{name} parameters: {e}")))?;
    let light = glam::Vec3::from(p.light);
    if !light.is_finite() {
        return Err(Error::Invalid(format!(
            "{name} parameters: light must be finite"
        )));
    }
    // Only the height field is wanted here, not the repairs' own maps.
    let mut bump = p.bump;
    bump.repairs = Default::default();
    let layer = bump.build("bump")?;
    horizon::experiment(name, layer.map, light)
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
    names.extend(bump_fd::EXPERIMENT_NAMES);
    names.extend(horizon::EXPERIMENT_NAMES);
    names
}

/// One experiment of [`experiment_names`], built with the widget's JSON parameters.
pub fn experiment_by_name(name: &str, params_json: &str) -> Result<Experiment, Error> {
    if let Some(method) = filter::parse_experiment_name(name) {
        let params = filter::FilterExperimentParams::from_json(params_json)?;
        return filter::experiment(&params, method, Default::default());
    }
    if let Some(scheme) = bump_fd::parse_experiment_name(name) {
        return bump_fd::experiment_from_json(scheme, params_json);
    }
    if horizon::EXPERIMENT_NAMES.contains(&name) {
        return horizon_experiment(name, params_json);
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
