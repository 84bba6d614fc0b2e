//! Flat, Gouraud and Phong shading against the exact-normal reference, as the tessellation grows
//! (the `shading-compare` widget's curve): one experiment per method and mesh.
//!
//! The reference of a setting is the same mesh shaded with the exact surface normal per pixel
//! ([`Shading::Exact`]), so coverage is identical and the error is the shading error alone; the
//! values compared are the per-pixel differences (method − reference) against zero. The
//! references (and meshes) are built once, in `compute_reference`, so the timed part is the
//! method's render alone.

use super::compare::covered_differences;
use super::{Experiment, Metric, Values};
use crate::error::Error;
use crate::geometry::Mesh;
use crate::image::Rows;
use crate::raster::{Frame, Shading};
use crate::scene::polygon::{MeshKind, PolygonScene as Params};
use std::cell::RefCell;
use std::collections::HashMap;
use std::rc::Rc;

/// Side of the square image the experiments render.
pub const SIDE: u32 = 64;
/// Sphere slices (stacks = slices / 2).
pub const SPHERE_LADDER: [u32; 7] = [4, 6, 8, 12, 16, 24, 32];
/// Teapot quads per patch side.
pub const TEAPOT_LADDER: [u32; 6] = [1, 2, 3, 4, 6, 8];
/// The methods compared.
pub const METHODS: [Shading; 3] = [Shading::Flat, Shading::Gouraud, Shading::Phong];

/// Experiment name for a method and mesh, e.g. `shading-phong-sphere`.
pub fn name(method: Shading, mesh: MeshKind) -> String {
    let mesh = match mesh {
        MeshKind::Teapot => "teapot",
        MeshKind::Sphere => "sphere",
        MeshKind::Cylinder => "cylinder",
    };
    format!("shading-{}-{mesh}", method.name())
}

/// The six experiments: flat, Gouraud and Phong on the sphere and on the teapot.
pub fn all() -> Vec<Experiment> {
    let mut out = Vec::new();
    for mesh in [MeshKind::Sphere, MeshKind::Teapot] {
        for method in METHODS {
            let base = Params {
                mesh,
                ..Params::default()
            };
            out.push(experiment(&base, method, ladder(mesh)));
        }
    }
    out
}

/// The ladder of tessellations a mesh kind is measured over (the cylinder shares the sphere's).
pub fn ladder(mesh: MeshKind) -> &'static [u32] {
    match mesh {
        MeshKind::Teapot => &TEAPOT_LADDER,
        MeshKind::Sphere | MeshKind::Cylinder => &SPHERE_LADDER,
    }
}

/// The method and mesh of an experiment name of [`all`] (`shading-phong-sphere` → Phong on the
/// sphere); `None` for any other name.
pub fn parse_name(name: &str) -> Option<(Shading, MeshKind)> {
    [MeshKind::Sphere, MeshKind::Teapot]
        .into_iter()
        .flat_map(|mesh| METHODS.map(|method| (method, mesh)))
        .find(|&(method, mesh)| self::name(method, mesh) == name)
}

/// The experiment of `method` on `mesh`, built on a widget's scene parameters (a JSON object of
/// [`Params`]: camera, illumination, normals, tessellation, …), so the curve belongs to the scene
/// the widget shows. `mesh` may be omitted; given, it must be the experiment's. The ladder is the
/// mesh kind's, with the parameters' own tessellation added when it is not on it, so the
/// widget's current setting always has its point on the curve. Bad JSON, a mismatched mesh or
/// an out-of-range field is an error naming the field.
pub fn with_params(
    method: Shading,
    mesh: MeshKind,
    params_json: &str,
) -> Result<Experiment, Error> {
    let mut value: serde_json::Value = serde_json::from_str(params_json)
        .map_err(|e| Error::Invalid(format!("{} parameters: {e}", name(method, mesh))))?;
    let obj = value.as_object_mut().ok_or_else(|| {
        Error::Invalid(format!(
            "{} parameters: must be a JSON object",
            name(method, mesh)
        ))
    })?;
    let want = serde_json::to_value(mesh).map_err(|e| Error::Invalid(e.to_string()))?;
    match obj.get("mesh") {
        None => {
            obj.insert("mesh".into(), want);
        }
        Some(given) if *given == want => {}
        Some(given) => {
            return Err(Error::param(
                "mesh",
                format!(
                    "{given} does not match the experiment {}",
                    name(method, mesh)
                ),
            ))
        }
    }
    let base: Params = crate::spec::from_value(&name(method, mesh), value)?;
    let mut settings = ladder(mesh).to_vec();
    if let Some(n) = base.tessellation {
        if !settings.contains(&n) {
            settings.push(n);
            settings.sort_unstable();
        }
    }
    Ok(experiment(&base, method, &settings))
}

/// The mesh of one setting and its reference frame.
type Cache = Rc<RefCell<HashMap<u32, (Mesh, Frame)>>>;

fn reference_of(base: &Params, n: u32, cache: &Cache) -> Option<()> {
    if cache.borrow().contains_key(&n) {
        return Some(());
    }
    let p = Params {
        tessellation: Some(n),
        ..base.clone()
    };
    let mesh = p.build_mesh().ok()?;
    let frame = p
        .render_mesh(&mesh, Shading::Exact, SIDE, SIDE, Rows::all(SIDE))
        .ok()?;
    cache.borrow_mut().insert(n, (mesh, frame));
    Some(())
}

/// `method` on `base`'s mesh at each tessellation of `ladder`, against the exact-normal reference.
/// A setting the mesh rejects gives an empty value list, which the metric scores as infinite.
pub fn experiment(base: &Params, method: Shading, ladder: &[u32]) -> Experiment {
    let cache: Cache = Rc::default();
    let knob = match base.mesh {
        MeshKind::Teapot => "tessellation (quads per patch side)",
        MeshKind::Sphere => "tessellation (sphere slices)",
        MeshKind::Cylinder => "tessellation (cylinder segments)",
    };
    let settings: Vec<f64> = ladder.iter().map(|&n| n as f64).collect();
    let compute_reference = {
        let (base, cache, ladder) = (base.clone(), cache.clone(), ladder.to_vec());
        move || -> Values {
            for &n in &ladder {
                reference_of(&base, n, &cache);
            }
            // Each setting has its own reference: `approximate` returns the differences.
            Vec::new()
        }
    };
    let approximate = {
        let base = base.clone();
        move |setting: f64| -> Values {
            let n = setting.round().clamp(0.0, u32::MAX as f64) as u32;
            if reference_of(&base, n, &cache).is_none() {
                return Vec::new();
            }
            let cache = cache.borrow();
            let (mesh, reference) = &cache[&n];
            let p = Params {
                tessellation: Some(n),
                ..base.clone()
            };
            match p.render_mesh(mesh, method, SIDE, SIDE, Rows::all(SIDE)) {
                Ok(frame) => covered_differences(&frame, reference),
                Err(_) => Vec::new(),
            }
        }
    };
    Experiment {
        name: name(method, base.mesh),
        knob: knob.into(),
        reference: format!(
            "the same mesh shaded with the exact surface normal per pixel; RMSE over the pixels \
             the mesh covers in a {SIDE}×{SIDE} image, every channel"
        ),
        metric: Metric::Rmse,
        settings,
        compute_reference: Box::new(compute_reference),
        approximate: Box::new(approximate),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::measure::{run, InstantClock};

    #[test]
    fn phong_beats_gouraud_beats_flat_on_the_sphere() {
        let base = Params {
            mesh: MeshKind::Sphere,
            ..Params::default()
        };
        let errors: Vec<Vec<f64>> = METHODS
            .iter()
            .map(|&m| {
                let c = run(&experiment(&base, m, &[8, 32]), &InstantClock::new());
                c.points.iter().map(|p| p.error).collect()
            })
            .collect();
        for k in 0..2 {
            assert!(errors[0][k] > errors[1][k], "{errors:?}");
            assert!(errors[1][k] > errors[2][k], "{errors:?}");
        }
        // Refining the mesh helps every method.
        for e in &errors {
            assert!(e[1] < e[0], "{errors:?}");
        }
    }

    #[test]
    fn names_parse_back_to_their_method_and_mesh() {
        for e in all() {
            let (method, mesh) = parse_name(&e.name).unwrap();
            assert_eq!(name(method, mesh), e.name);
        }
        assert_eq!(parse_name("shading-exact-sphere"), None);
        assert_eq!(parse_name("lambert-supersampling"), None);
    }

    #[test]
    fn with_params_uses_the_widget_scene() {
        // Ambient light only: every method is exact, so the whole curve must be zero up to the
        // f32 rounding of interpolating a constant — which it can only be if the parameters
        // reached the renderer (the default model has a light, and errors of 10⁻² and more).
        let json = r#"{"tessellation": 10, "illumination": {"ia": 1, "lights": []}}"#;
        for method in METHODS {
            let e = with_params(method, MeshKind::Sphere, json).unwrap();
            assert_eq!(e.settings, [4.0, 6.0, 8.0, 10.0, 12.0, 16.0, 24.0, 32.0]);
            let c = run(&e, &InstantClock::new());
            assert!(c.points.iter().all(|p| p.error < 1e-6), "{:?}", c.points);
        }
        // The default parameters give the registry's experiment, with its ladder.
        let e = with_params(Shading::Flat, MeshKind::Teapot, "{}").unwrap();
        assert_eq!(e.name, "shading-flat-teapot");
        assert_eq!(e.settings, [1.0, 2.0, 3.0, 4.0, 6.0, 8.0]);
        // A tessellation already on the ladder is not repeated.
        let e = with_params(Shading::Flat, MeshKind::Sphere, r#"{"tessellation": 8}"#).unwrap();
        assert_eq!(e.settings.len(), SPHERE_LADDER.len());
    }

    #[test]
    fn with_params_rejects_bad_parameters_by_name() {
        let err = |json: &str| {
            with_params(Shading::Phong, MeshKind::Sphere, json)
                .err()
                .unwrap()
                .to_string()
        };
        assert!(err(r#"{"mesh": "teapot"}"#).starts_with("mesh: "));
        assert!(err(r#"{"tessellation": 2}"#).starts_with("tessellation: "));
        assert!(err("[1]").contains("must be a JSON object"));
        assert!(err("{").contains("shading-phong-sphere parameters"));
        assert!(err(r#"{"colour": 1}"#).contains("colour"));
        assert!(with_params(Shading::Phong, MeshKind::Sphere, r#"{"mesh": "sphere"}"#).is_ok());
    }

    #[test]
    fn rejected_settings_score_infinite() {
        let e = experiment(&Params::default(), Shading::Phong, &[0]);
        let c = run(&e, &InstantClock::new());
        assert_eq!(c.points[0].error, f64::INFINITY);
    }
}
