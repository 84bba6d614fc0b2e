//! The error-against-run-time experiments of the tracers, each on a small image so that a run
//! stays short natively (about a second) and in the browser:
//!
//! - `trace-supersampling-regular`, `trace-supersampling-jittered`: n × n primary rays per
//!   pixel (1 … 64) on the spheres over the checkered floor, 16 × 12 pixels, against 32 × 32 =
//!   1,024 jittered rays per pixel; RMSE over the linear RGB values;
//! - `path-samples`: the path tracer's paths per pixel (1 … 256) in the box room, 8 × 6 pixels,
//!   against 4,096 paths;
//! - `area-light-random`, `area-light-stratified` (slide "Light Sources"): the area light's
//!   n × n samples (1 … 256) for the soft shadow of the ball, 24 × 18 pixels, against 32 × 32
//!   stratified samples;
//! - `trace-depth` (slides "Ray-Tracing Concepts", "Rays & Ray Tree"): the depth limit (1 … 8)
//!   on the mirror and glass spheres, 32 × 24 pixels, no cutoff, against the limit 16.
//!
//! Each takes the widget's `{"scene": …, "options": …}` (either may be left out: the preset and
//! the default options).

use super::path::PathTracer;
use super::primary::Supersampling;
use super::trace::{TraceOptions, Tracer};
use super::world::{Geometry, World};
use crate::error::Error;
use crate::image::Rows;
use crate::light::{Light, Sampling};
use crate::measure::{Experiment, Metric, Values};
use crate::scene::{presets, Scene};
use serde_json::Value;

pub const SUPERSAMPLING_REGULAR: &str = "trace-supersampling-regular";
pub const SUPERSAMPLING_JITTERED: &str = "trace-supersampling-jittered";
pub const PATH_SAMPLES: &str = "path-samples";
pub const AREA_RANDOM: &str = "area-light-random";
pub const AREA_STRATIFIED: &str = "area-light-stratified";
pub const DEPTH: &str = "trace-depth";
pub const NAMES: [&str; 6] = [
    SUPERSAMPLING_REGULAR,
    SUPERSAMPLING_JITTERED,
    PATH_SAMPLES,
    AREA_RANDOM,
    AREA_STRATIFIED,
    DEPTH,
];

/// n of the n × n supersampling ladder and its reference.
pub const SUPERSAMPLING_LADDER: [u32; 6] = [1, 2, 3, 4, 6, 8];
pub const SUPERSAMPLING_REFERENCE: u32 = 32;
pub const PATH_LADDER: [u32; 9] = [1, 2, 4, 8, 16, 32, 64, 128, 256];
pub const PATH_REFERENCE: u32 = 4096;
pub const AREA_LADDER: [u32; 8] = [1, 2, 3, 4, 6, 8, 12, 16];
pub const DEPTH_LADDER: [u32; 7] = [1, 2, 3, 4, 5, 6, 8];
pub const DEPTH_REFERENCE: u32 = 16;

/// Every experiment with its preset and default options.
pub fn experiments() -> Vec<Experiment> {
    NAMES
        .iter()
        .filter_map(|n| by_name(n, "{}").and_then(Result::ok))
        .collect()
}

/// The experiment `name` with the widget's parameters, `None` for a name not of this file.
pub fn by_name(name: &str, params_json: &str) -> Option<Result<Experiment, Error>> {
    NAMES.contains(&name).then(|| {
        let v: Value = serde_json::from_str(params_json)
            .map_err(|e| Error::Invalid(format!("{name} parameters: {e}")))?;
        let preset = match name {
            PATH_SAMPLES => presets::cornell(),
            AREA_RANDOM | AREA_STRATIFIED => presets::light_sources(),
            _ => presets::spheres(),
        };
        let scene = match v.get("scene") {
            Some(s) => crate::spec::from_value::<Scene>("scene", s.clone())
                .map_err(|e| super::within("scene", e))?,
            None => preset,
        };
        let options = match v.get("options") {
            Some(o) => serde_json::from_value::<TraceOptions>(o.clone())
                .map_err(|e| Error::param("options", e.to_string()))?,
            None => TraceOptions::default(),
        };
        Ok(match name {
            SUPERSAMPLING_REGULAR => supersampling(scene, options, Supersampling::Regular),
            SUPERSAMPLING_JITTERED => supersampling(scene, options, Supersampling::Jittered),
            PATH_SAMPLES => path_samples(scene, options),
            AREA_RANDOM => area_light(scene, options, Sampling::Random),
            DEPTH => depth_limit(scene, options),
            _ => area_light(scene, options, Sampling::Stratified),
        })
    })
}

fn flatten(values: Vec<glam::Vec3>) -> Values {
    values
        .into_iter()
        .flat_map(|v| v.to_array().map(f64::from))
        .collect()
}

/// Renders `scene` at `w × h` with `options` (Whitted).
fn whitted(scene: &Scene, options: TraceOptions, w: u32, h: u32) -> Values {
    let Ok(g) = Geometry::from_scene(scene) else {
        return Vec::new();
    };
    let world = World::of_scene(&g, scene);
    flatten(
        Tracer::new(&world, scene, options)
            .trace(w, h, Rows::all(h))
            .0,
    )
}

fn supersampling(scene: Scene, options: TraceOptions, sampling: Supersampling) -> Experiment {
    let (w, h) = (16, 12);
    let base = TraceOptions {
        block: 1,
        ..options
    };
    let reference = {
        let s = scene.clone();
        move || {
            whitted(
                &s,
                TraceOptions {
                    samples: SUPERSAMPLING_REFERENCE,
                    sampling: Supersampling::Jittered,
                    ..base
                },
                w,
                h,
            )
        }
    };
    let how = if sampling == Supersampling::Regular {
        "regular"
    } else {
        "jittered"
    };
    Experiment {
        name: if sampling == Supersampling::Regular {
            SUPERSAMPLING_REGULAR
        } else {
            SUPERSAMPLING_JITTERED
        }
        .into(),
        knob: format!("primary rays per pixel (n×n, {how})"),
        reference: format!(
            "{n}×{n} = {} jittered rays per pixel, {w}×{h} image; RMSE of linear RGB",
            SUPERSAMPLING_REFERENCE * SUPERSAMPLING_REFERENCE,
            n = SUPERSAMPLING_REFERENCE
        ),
        metric: Metric::Rmse,
        settings: SUPERSAMPLING_LADDER
            .iter()
            .map(|&n| (n * n) as f64)
            .collect(),
        compute_reference: Box::new(reference),
        approximate: Box::new(move |spp| {
            let n = (spp.sqrt().round() as u32).max(1);
            whitted(
                &scene,
                TraceOptions {
                    samples: n,
                    sampling,
                    ..base
                },
                w,
                h,
            )
        }),
    }
}

fn path_samples(scene: Scene, options: TraceOptions) -> Experiment {
    let (w, h) = (8, 6);
    let base = TraceOptions {
        block: 1,
        ..options
    };
    let render = move |paths: u32| -> Values {
        let Ok(g) = Geometry::from_scene(&scene) else {
            return Vec::new();
        };
        let world = World::of_scene(&g, &scene);
        flatten(
            PathTracer::new(&world, &scene, base)
                .trace(w, h, Rows::all(h), paths)
                .0,
        )
    };
    let reference = render.clone();
    Experiment {
        name: PATH_SAMPLES.into(),
        knob: "paths per pixel".into(),
        reference: format!("{PATH_REFERENCE} paths per pixel, {w}×{h} image; RMSE of linear RGB"),
        metric: Metric::Rmse,
        settings: PATH_LADDER.iter().map(|&n| n as f64).collect(),
        compute_reference: Box::new(move || reference(PATH_REFERENCE)),
        approximate: Box::new(move |n| render(n as u32)),
    }
}

/// The depth limit of the recursion: each limit against a far deeper one, every secondary ray
/// traced however weak (no cutoff), one ray per pixel centre.
fn depth_limit(scene: Scene, options: TraceOptions) -> Experiment {
    let (w, h) = (32, 24);
    let base = TraceOptions {
        block: 1,
        samples: 1,
        cutoff: 0.0,
        ..options
    };
    let reference = {
        let s = scene.clone();
        move || {
            whitted(
                &s,
                TraceOptions {
                    max_depth: DEPTH_REFERENCE,
                    ..base
                },
                w,
                h,
            )
        }
    };
    Experiment {
        name: DEPTH.into(),
        knob: "depth limit (deepest secondary ray)".into(),
        reference: format!(
            "the depth limit {DEPTH_REFERENCE}, {w}×{h} image, no cutoff; RMSE of linear RGB"
        ),
        metric: Metric::Rmse,
        settings: DEPTH_LADDER.iter().map(|&d| d as f64).collect(),
        compute_reference: Box::new(reference),
        approximate: Box::new(move |d| {
            whitted(
                &scene,
                TraceOptions {
                    max_depth: d as u32,
                    ..base
                },
                w,
                h,
            )
        }),
    }
}

/// The scene's area lights (all other lights dropped) with `n × n` samples placed by `how`.
fn area_only(scene: &Scene, n: u32, how: Sampling) -> Scene {
    let lights = scene
        .lights
        .iter()
        .filter_map(|l| match *l {
            Light::Area {
                corner,
                u,
                v,
                intensity,
                ..
            } => Some(Light::Area {
                corner,
                u,
                v,
                intensity,
                samples: n,
                sampling: how,
            }),
            _ => None,
        })
        .collect();
    Scene {
        lights,
        ..scene.clone()
    }
}

fn area_light(scene: Scene, options: TraceOptions, how: Sampling) -> Experiment {
    let (w, h) = (24, 18);
    let base = TraceOptions {
        block: 1,
        samples: 1,
        reflection: false,
        refraction: false,
        ..options
    };
    let reference = {
        let s = area_only(&scene, crate::light::MAX_AREA_SAMPLES, Sampling::Stratified);
        move || whitted(&s, base, w, h)
    };
    let random = how == Sampling::Random;
    Experiment {
        name: if random { AREA_RANDOM } else { AREA_STRATIFIED }.into(),
        knob: format!("area-light samples (n×n, {})", if random { "random" } else { "stratified" }),
        reference: format!(
            "{n}×{n} stratified samples of the area light, {w}×{h} image, one ray per pixel centre; RMSE of linear RGB",
            n = crate::light::MAX_AREA_SAMPLES
        ),
        metric: Metric::Rmse,
        settings: AREA_LADDER.iter().map(|&n| (n * n) as f64).collect(),
        compute_reference: Box::new(reference),
        approximate: Box::new(move |samples| {
            let n = (samples.sqrt().round() as u32).max(1);
            whitted(&area_only(&scene, n, how), base, w, h)
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::measure::{run, InstantClock};

    #[test]
    fn errors_fall_with_samples_and_stratification_wins() {
        let clock = InstantClock::new();
        let curve = |name: &str| run(&by_name(name, "{}").unwrap().unwrap(), &clock);
        let strat = curve(AREA_STRATIFIED);
        let random = curve(AREA_RANDOM);
        for c in [&strat, &random] {
            let (first, last) = (c.points[0].error, c.points.last().unwrap().error);
            assert!(last < first / 4.0, "{}: {first} → {last}", c.name);
        }
        // Stratified converges faster than random at the same sample count.
        assert!(
            strat.points[5].error < random.points[5].error,
            "{:?} {:?}",
            strat.points[5],
            random.points[5]
        );
        assert!(strat.order.unwrap() < random.order.unwrap());
        // A deeper limit is closer to the reference, and the deepest of the ladder is close.
        let depth = curve(DEPTH);
        assert!(depth.points[0].error > depth.points.last().unwrap().error * 4.0);
        assert!(depth
            .points
            .windows(2)
            .all(|p| p[1].error <= p[0].error + 1e-12));
        let jittered = curve(SUPERSAMPLING_JITTERED);
        assert!(jittered.points.last().unwrap().error < jittered.points[0].error / 2.0);
        assert!(by_name("nope", "{}").is_none());
        assert!(by_name(
            PATH_SAMPLES,
            r#"{"scene": {"objects": [{"type": "sphere"}]}}"#
        )
        .unwrap()
        .is_err());
    }
}
