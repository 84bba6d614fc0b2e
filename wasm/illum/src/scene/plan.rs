//! The plan: what a scene needs, decided once before any pixel is drawn (promise 3 of the brief:
//! leave out what a scene does not need). Renderers obey it and report what it skipped.

use super::{Scene, Skipped};
use crate::light::Light;
use crate::shading::{Lighting, Passes, Vector};
use serde::Serialize;

/// Which passes of the illumination model a scene needs, and which lights contribute.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Plan {
    pub diffuse: bool,
    pub specular: bool,
    /// Indices (into `scene.lights`) of the lights that can contribute.
    pub lights: Vec<usize>,
    /// What was left out, with the reason.
    pub skipped: Vec<Skipped>,
}

/// Decides the passes of `scene`:
/// - a light of intensity 0 in every channel contributes nothing and is dropped;
/// - the diffuse pass runs only if some object's material has `k_d > 0` (in some channel) and
///   some light contributes;
/// - the specular pass likewise with `k_s`.
///
/// A scene without objects needs nothing but is still a valid (black) scene.
pub fn plan(scene: &Scene) -> Plan {
    let mut skipped = Vec::new();
    let mut lights = Vec::new();
    for (k, l) in scene.lights.iter().enumerate() {
        if l.intensity().max() > 0.0 {
            lights.push(k);
        } else {
            skipped.push(Skipped::new(
                &format!("light {k}"),
                "its intensity I_l is 0",
            ));
        }
    }
    let materials: Vec<_> = (0..scene.objects.len())
        .map(|k| scene.material_of(k))
        .collect();
    let mut pass = |name: &str, symbol: &str, any_coefficient: bool| {
        if lights.is_empty() {
            skipped.push(Skipped::new(name, "no light has an intensity I_l > 0"));
            false
        } else if !any_coefficient {
            skipped.push(Skipped::new(name, format!("{symbol} = 0 on every surface")));
            false
        } else {
            true
        }
    };
    let diffuse = pass("diffuse", "k_d", materials.iter().any(|m| m.kd.max() > 0.0));
    let specular = pass(
        "specular",
        "k_s",
        materials.iter().any(|m| m.ks.max() > 0.0),
    );
    Plan {
        diffuse,
        specular,
        lights,
        skipped,
    }
}

impl Plan {
    /// The scene's lighting in precision `V`, holding only the lights and passes the plan keeps.
    pub fn lighting<V: Vector>(&self, scene: &Scene) -> Lighting<V> {
        let lights: Vec<Light> = self.lights.iter().map(|&k| scene.lights[k]).collect();
        Lighting::new(
            scene.ambient,
            &lights,
            scene.specular,
            Passes {
                diffuse: self.diffuse,
                specular: self.specular,
            },
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::Object;
    use crate::shading::{Material, Rgb};

    fn scene(kd: f64, ks: f64, intensities: &[f64]) -> Scene {
        let mut s = Scene {
            lights: intensities
                .iter()
                .map(|&i| Light::Directional {
                    direction: [0.0, 0.0, 1.0],
                    intensity: Rgb::grey(i),
                })
                .collect(),
            objects: vec![Object::Teapot {
                tessellation: 2,
                normals: Default::default(),
                material: "m".into(),
            }],
            ..Scene::default()
        };
        s.materials.insert(
            "m".into(),
            Material {
                kd: Rgb::grey(kd),
                ks: Rgb::grey(ks),
                ..Material::default()
            },
        );
        s
    }

    #[test]
    fn passes_follow_the_coefficients_and_lights() {
        let p = plan(&scene(0.5, 0.2, &[1.0, 0.0, 2.0]));
        assert!(p.diffuse && p.specular);
        assert_eq!(p.lights, [0, 2]);
        assert_eq!(
            p.skipped,
            [Skipped::new("light 1", "its intensity I_l is 0")]
        );

        let p = plan(&scene(0.5, 0.0, &[1.0]));
        assert!(p.diffuse && !p.specular);
        assert_eq!(
            p.skipped,
            [Skipped::new("specular", "k_s = 0 on every surface")]
        );

        let p = plan(&scene(0.5, 0.3, &[0.0]));
        assert!(!p.diffuse && !p.specular);
        assert_eq!(p.skipped.len(), 3);
        assert_eq!(
            p.lighting::<glam::DVec3>(&scene(0.5, 0.3, &[0.0]))
                .lights
                .len(),
            0
        );
    }
}
