//! The scene description of ARCHITECTURE.md ("Scene files") as a core type, the built-in scenes
//! as presets that produce one, and [`plan`]: what a scene needs, computed once.
//!
//! ```json
//! {"camera": {"position": [x,y,z], "look_at": [x,y,z], "up": [x,y,z], "fov_deg": 45},
//!  "ambient": 1.0,
//!  "lights": [{"type": "point", "position": [x,y,z], "intensity": 1.0}],
//!  "materials": {"NAME": {"ka": 0.1, "kd": 0.7, "ks": 0.2, "ns": 32}},
//!  "objects": [{"type": "sphere", "center": [x,y,z], "radius": 1, "material": "NAME"}]}
//! ```
//!
//! Coefficients and intensities are a number (grey) or an `[r, g, b]` triple; every field but
//! `objects` has a default; an unknown field, a wrong type or an out-of-range value is an error
//! naming the field's path (see [`crate::spec`]).

pub mod detail;
pub mod lambert_sphere;
pub mod mapping;
pub mod object;
pub mod plan;
pub mod polygon;
pub mod presets;
pub mod spheres;

pub use object::{Normals, Object};
pub use plan::{plan, Plan};

use crate::error::Error;
use crate::image::Tone;
use crate::light::{Light, MAX_INTENSITY};
use crate::raster::Camera;
use crate::shading::{Material, Rgb, Specular};
use crate::spec::{self, choice, colour, field, list, object, required, Kind, Params};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// Most lights, materials and objects a scene may have.
pub const MAX_LIGHTS: u32 = 64;
pub const MAX_MATERIALS: u32 = 1024;
pub const MAX_OBJECTS: u32 = 100_000;

/// A pass that a renderer left out because the scene did not need it, with the reason.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize, ts_rs::TS)]
pub struct Skipped {
    pub pass: String,
    pub reason: String,
}

impl Skipped {
    pub fn new(pass: &str, reason: impl Into<String>) -> Skipped {
        Skipped {
            pass: pass.into(),
            reason: reason.into(),
        }
    }
}

/// A scene: camera, ambient light, lights, named materials and objects.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct Scene {
    pub camera: Camera,
    /// The ambient intensity `I_a` (grey or RGB).
    pub ambient: Rgb,
    /// The specular term of the model: `blinn` (N·H)^n_s or `phong` (V·R)^n_s.
    pub specular: Specular,
    pub lights: Vec<Light>,
    /// The materials by name: the model's coefficients and their surface detail (textures,
    /// bump, environment; see [`detail`]).
    pub materials: BTreeMap<String, detail::SceneMaterial>,
    pub objects: Vec<Object>,
    /// Depth fog (an atmospheric effect of "Other Aspects"), none by default.
    pub fog: Option<Fog>,
    /// How intensities above 1 are shown.
    pub tone: Tone,
}

/// Depth fog: a point at distance `d` from the eye keeps the fraction `f = e^(−density·d)` of its
/// own intensity, and the rest is the fog's colour: `I' = f·I + (1 − f)·I_fog`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct Fog {
    pub colour: Rgb,
    pub density: f64,
}

impl Default for Fog {
    fn default() -> Self {
        Fog {
            colour: Rgb::grey(0.7),
            density: 0.1,
        }
    }
}

impl Default for Scene {
    fn default() -> Self {
        Scene {
            camera: Camera::default(),
            ambient: Rgb::grey(1.0),
            specular: Specular::Blinn,
            lights: vec![Light::Directional {
                direction: [-0.4, -1.0, 1.2],
                intensity: Rgb::grey(1.0),
            }],
            materials: BTreeMap::new(),
            objects: Vec::new(),
            fog: None,
            tone: Tone::Clamp,
        }
    }
}

impl Params for Scene {
    fn spec() -> Kind {
        object(vec![
            field("camera", Camera::spec()),
            field("ambient", colour(0.0, MAX_INTENSITY)),
            field("specular", choice(&["blinn", "phong"])),
            field("lights", list(Light::spec(), MAX_LIGHTS)),
            field(
                "materials",
                Kind::Map {
                    value: Box::new(detail::SceneMaterial::spec()),
                    max_len: MAX_MATERIALS,
                },
            ),
            required("objects", list(Object::spec(), MAX_OBJECTS)),
            field(
                "fog",
                crate::spec::optional(object(vec![
                    field("colour", colour(0.0, MAX_INTENSITY)),
                    field("density", crate::spec::number(0.0, 1e3)),
                ])),
            ),
            field("tone", choice(&["clamp", "reinhard"])),
        ])
    }

    fn check(&self) -> Result<(), Error> {
        self.camera.check()?;
        for (name, m) in &self.materials {
            m.check(&format!("materials.{name}"))?;
        }
        for (k, l) in self.lights.iter().enumerate() {
            l.check(&format!("lights[{k}]"))?;
        }
        for (k, o) in self.objects.iter().enumerate() {
            let name = o.material();
            if name != object::DEFAULT_MATERIAL && !self.materials.contains_key(name) {
                let known: Vec<&str> = self.materials.keys().map(String::as_str).collect();
                return Err(Error::param(
                    format!("objects[{k}].material"),
                    format!(
                        "no material is called '{}' (known: {})",
                        name.chars().take(40).collect::<String>(),
                        if known.is_empty() {
                            "none; 'default' is always there".to_string()
                        } else {
                            known.join(", ")
                        }
                    ),
                ));
            }
            o.check(&format!("objects[{k}]"))?;
        }
        Ok(())
    }
}

impl Scene {
    /// Parses a scene file (see the module documentation); errors name the field's path.
    pub fn from_json(text: &str) -> Result<Scene, Error> {
        spec::parse("scene", text)
    }

    /// The material called `name`: one of `materials`, or the default material for `default`
    /// (unless the scene defines its own `default`).
    pub fn material(&self, name: &str) -> Material {
        self.materials
            .get(name)
            .map(|m| m.model)
            .unwrap_or_default()
    }

    /// The material of object `k` with its surface detail (the default material, without
    /// detail, for `default` or an index out of range).
    pub fn scene_material_of(&self, k: usize) -> detail::SceneMaterial {
        self.objects
            .get(k)
            .and_then(|o| self.materials.get(o.material()))
            .cloned()
            .unwrap_or_default()
    }

    /// The material of object `k` (the default one for an index out of range).
    pub fn material_of(&self, k: usize) -> Material {
        self.objects
            .get(k)
            .map_or_else(Material::default, |o| self.material(o.material()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn err(text: &str) -> String {
        Scene::from_json(text).unwrap_err().to_string()
    }

    #[test]
    fn a_scene_file_parses_with_its_defaults() {
        let s = Scene::from_json(
            r#"{"lights": [{"type": "point", "position": [0, 5, 5], "intensity": [1, 0.9, 0.8]}],
                "materials": {"glass": {"kd": 0.1, "kt": 0.8, "eta": 1.5}},
                "objects": [{"type": "sphere", "center": [0, 0, 1], "radius": 1, "material": "glass"},
                            {"type": "mesh", "positions": [0,0,0, 1,0,0, 0,1,0], "indices": [0, 1, 2]}]}"#,
        )
        .unwrap();
        assert_eq!(s.objects.len(), 2);
        assert_eq!(s.material_of(0).kt, Rgb::grey(0.8));
        assert!(!s.scene_material_of(0).has_detail());
        assert_eq!(s.material_of(0).ks, Material::default().ks);
        assert_eq!(s.material_of(1), Material::default());
        assert_eq!(s.camera, Camera::default());
        assert_eq!(s.lights[0].intensity(), Rgb([1.0, 0.9, 0.8]));
    }

    #[test]
    fn errors_name_the_field_path() {
        assert_eq!(
            err(
                r#"{"objects": [{"type": "sphere", "center": [0,0,0], "radius": 1},
                                {"type": "sphere", "center": [0,0,0], "radius": 2},
                                {"type": "sphere", "center": [0,0,0], "radius": -1}]}"#
            ),
            "objects[2].radius: must be > 0, got -1"
        );
        assert!(
            err(r#"{"materials": {"glass": {"kdd": 0.5}}, "objects": []}"#)
                .starts_with("materials.glass.kdd: unknown field"),
        );
        assert_eq!(
            err(r#"{"objects": [{"type": "sphere", "center": [0,0,0], "radius": 1, "material": "glas"}]}"#),
            "objects[0].material: no material is called 'glas' (known: none; 'default' is always there)"
        );
        assert_eq!(
            err(
                r#"{"objects": [{"type": "mesh", "positions": [0,0,0, 1,0,0, 0,1,0], "indices": [0, 1, 3]}]}"#
            ),
            "objects[0].indices[2]: vertex 3 does not exist (the mesh has 3)"
        );
        assert_eq!(
            err(r#"{"lights": [{"type": "directional", "direction": [0, 0, 0]}], "objects": []}"#),
            "lights[0].direction: must be a non-zero direction"
        );
        assert_eq!(
            err(r#"{"camera": {"near": 0}, "objects": []}"#),
            "camera.near: must lie in [1e-6, 1000], got 0"
        );
        assert_eq!(err("{}"), "objects: missing (it has no default)");
        assert_eq!(
            err(r#"{"objects": [{"type": "torus"}]}"#),
            "objects[0].type: unknown type 'torus' (known: sphere, mesh, teapot, cylinder, plane, box, cone)"
        );
        // The documented limits themselves are accepted.
        assert!(Scene::from_json(r#"{"camera": {"near": 1e-6}, "objects": []}"#).is_ok());
        assert!(Scene::from_json(r#"{"camera": {"fov_deg": 170}, "objects": []}"#).is_ok());
    }
}
