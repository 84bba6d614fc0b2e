//! The plan: what a scene needs, decided once before any pixel is drawn (promise 3 of the brief:
//! leave out what a scene does not need). Renderers obey it and report what it skipped.

use super::{Scene, Skipped};
use crate::light::Light;
use crate::shading::{Lighting, Passes, Vector};
use glam::DVec3;
use serde::Serialize;

/// Which passes of the illumination model a scene needs, and which lights contribute.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Plan {
    pub diffuse: bool,
    pub specular: bool,
    /// Indices (into `scene.lights`) of the lights that can contribute.
    pub lights: Vec<usize>,
    /// For each of `lights`: whether something in the scene can block it, so that shadow
    /// feelers are needed.
    pub shadows: Vec<bool>,
    /// What was left out, with the reason.
    pub skipped: Vec<Skipped>,
    /// Reflection rays are needed: some surface has `k_r > 0` (only a ray tracer casts them).
    pub reflection: bool,
    /// Refraction rays are needed: some surface has `k_t > 0`.
    pub refraction: bool,
    /// The passes only a ray tracer has (reflection and refraction rays) that this scene leaves
    /// out, with the reason; kept apart from `skipped`, which every renderer reports.
    pub ray_skipped: Vec<Skipped>,
}

/// Decides the passes of `scene`:
/// - a light of intensity 0 in every channel contributes nothing and is dropped, and so is a
///   spotlight whose cone reaches no object's bounding sphere and an area light with every
///   object behind its emitting side;
/// - shadow feelers are needed only where something can block a light: with a single convex
///   object nothing can (it faces away from a light exactly where `N·L ≤ 0` leaves it out);
/// - the diffuse pass runs only if some object's material has `k_d > 0` (in some channel) and
///   some light contributes;
/// - the specular pass likewise with `k_s`;
/// - a ray tracer's reflection rays only if some object's material has `k_r > 0`, its refraction
///   rays only if some has `k_t > 0` (these do not depend on the lights: a mirror shows the
///   ambient-lit scene even without them).
///
/// A scene without objects needs nothing but is still a valid (black) scene.
pub fn plan(scene: &Scene) -> Plan {
    let mut skipped = Vec::new();
    let mut lights = Vec::new();
    let spheres: Option<Vec<(DVec3, f64)>> =
        scene.objects.iter().map(|o| o.bounding_sphere()).collect();
    for (k, l) in scene.lights.iter().enumerate() {
        let name = format!("light {k}");
        if l.intensity().max() <= 0.0 {
            skipped.push(Skipped::new(&name, "its intensity I_l is 0"));
        } else if let Some(why) = spheres.as_deref().and_then(|s| reaches_nothing(l, s)) {
            skipped.push(Skipped::new(&name, why));
        } else {
            lights.push(k);
        }
    }
    let can_occlude = scene.objects.len() >= 2 || scene.objects.iter().any(|o| !o.is_convex());
    if !can_occlude && !lights.is_empty() && !scene.objects.is_empty() {
        skipped.push(Skipped::new(
            "shadow feelers",
            "nothing can block a light: the scene is a single convex object",
        ));
    }
    let shadows = vec![can_occlude; lights.len()];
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
    // A material whose specular coefficient is its medium's W(θ) has a specular term whatever its
    // k_s.
    let specular = pass(
        "specular",
        "k_s",
        materials
            .iter()
            .any(|m| m.ks.max() > 0.0 || m.fresnel != crate::shading::Medium::None),
    );
    let mut ray_skipped = Vec::new();
    let mut secondary = |name: &str, symbol: &str, any_coefficient: bool| {
        if !any_coefficient {
            ray_skipped.push(Skipped::new(name, format!("{symbol} = 0 on every surface")));
        }
        any_coefficient
    };
    let reflection = secondary(
        "reflection rays",
        "k_r",
        materials.iter().any(|m| m.kr.max() > 0.0),
    );
    let refraction = secondary(
        "refraction rays",
        "k_t",
        materials.iter().any(|m| m.kt.max() > 0.0),
    );
    Plan {
        diffuse,
        specular,
        lights,
        shadows,
        skipped,
        reflection,
        refraction,
        ray_skipped,
    }
}

/// Why `light` reaches none of the objects bounded by `spheres`, if it provably does not.
fn reaches_nothing(light: &Light, spheres: &[(DVec3, f64)]) -> Option<&'static str> {
    match *light {
        Light::Spot {
            position,
            direction,
            cutoff_deg,
            ..
        } => {
            let (apex, axis) = (
                DVec3::from(position),
                DVec3::from(direction).normalize_or_zero(),
            );
            // Warn's beam never reaches past 90° from its axis, whatever the cutoff.
            let alpha = cutoff_deg.clamp(0.0, 90.0).to_radians();
            let touches = |&(c, r): &(DVec3, f64)| {
                let v = c - apex;
                let d = v.length();
                if d <= r {
                    return true;
                }
                // The angle from the axis to the sphere's centre, less the sphere's half-angle.
                let beta = (axis.dot(v) / d).clamp(-1.0, 1.0).acos();
                beta - (r / d).min(1.0).asin() <= alpha
            };
            (!spheres.iter().any(touches)).then_some("its cone reaches no object")
        }
        Light::Area { corner, u, v, .. } => {
            let n = DVec3::from(u).cross(DVec3::from(v)).normalize_or_zero();
            let behind = |&(c, r): &(DVec3, f64)| (c - DVec3::from(corner)).dot(n) < -r;
            spheres
                .iter()
                .all(behind)
                .then_some("every object is behind its emitting side")
        }
        _ => None,
    }
}

impl Plan {
    /// The scene's lighting in precision `V`, holding only the lights and passes the plan keeps.
    pub fn lighting<V: Vector>(&self, scene: &Scene) -> Lighting<V> {
        let lights: Vec<Light> = self.lights.iter().map(|&k| scene.lights[k]).collect();
        let mut l = Lighting::new(
            scene.ambient,
            &lights,
            scene.specular,
            Passes {
                diffuse: self.diffuse,
                specular: self.specular,
            },
        );
        l.occludable = self.shadows.clone();
        l.fog = scene.fog.map(|f| {
            (
                V::from_f64s(f.colour.0),
                <V::S as crate::shading::Real>::from_f64(f.density),
            )
        });
        l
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
            }
            .into(),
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

    #[test]
    fn secondary_rays_only_where_a_coefficient_asks_for_them() {
        let mut s = scene(0.5, 0.2, &[1.0]);
        let p = plan(&s);
        assert!(!p.reflection && !p.refraction);
        assert_eq!(
            p.ray_skipped,
            [
                Skipped::new("reflection rays", "k_r = 0 on every surface"),
                Skipped::new("refraction rays", "k_t = 0 on every surface")
            ]
        );
        s.materials.get_mut("m").unwrap().model.kt = Rgb([0.0, 0.0, 0.3]);
        let p = plan(&s);
        assert!(!p.reflection && p.refraction);
        assert_eq!(p.ray_skipped.len(), 1);
        // Without lights the mirror still reflects the ambient-lit scene.
        let mut dark = scene(0.5, 0.2, &[0.0]);
        dark.materials.get_mut("m").unwrap().model.kr = Rgb::grey(0.5);
        assert!(plan(&dark).reflection);
    }

    #[test]
    fn shadow_feelers_only_where_something_can_block() {
        let mut s = scene(0.5, 0.2, &[1.0]);
        s.objects = vec![Object::Sphere {
            center: [0.0; 3],
            radius: 1.0,
            material: "m".into(),
            tessellation: 16,
            normals: Default::default(),
        }];
        let p = plan(&s);
        assert_eq!(p.shadows, [false]);
        assert!(p.skipped.iter().any(|k| k.pass == "shadow feelers"));
        s.objects.push(Object::Plane {
            point: [0.0, 0.0, -1.0],
            normal: [0.0, 0.0, 1.0],
            size: 5.0,
            tessellation: 2,
            material: "m".into(),
        });
        assert_eq!(plan(&s).shadows, [true]);
        // One teapot may shadow itself.
        assert_eq!(plan(&scene(0.5, 0.2, &[1.0])).shadows, [true]);
    }

    #[test]
    fn lights_that_reach_nothing_are_left_out() {
        let mut s = scene(0.5, 0.2, &[]);
        s.objects = vec![Object::Sphere {
            center: [0.0; 3],
            radius: 1.0,
            material: "m".into(),
            tessellation: 16,
            normals: Default::default(),
        }];
        let spot = |dir: [f64; 3], cutoff: f64| Light::Spot {
            position: [0.0, 0.0, 10.0],
            direction: dir,
            intensity: Rgb::grey(1.0),
            exponent: 1.0,
            cutoff_deg: cutoff,
            attenuation: Default::default(),
        };
        // Pointing straight at the sphere: it reaches it.
        s.lights = vec![spot([0.0, 0.0, -1.0], 5.0)];
        assert_eq!(plan(&s).lights, [0]);
        // Pointing away from it along +x with a 10° cone: the sphere is 90° off axis.
        s.lights = vec![spot([1.0, 0.0, 0.0], 10.0)];
        let p = plan(&s);
        assert!(p.lights.is_empty());
        assert_eq!(
            p.skipped[0],
            Skipped::new("light 0", "its cone reaches no object")
        );
        // A 6° cone aimed 10° off: the sphere (radius 1 at distance 10) spans asin(0.1) ≈ 5.7°.
        let off = [10f64.to_radians().sin(), 0.0, -10f64.to_radians().cos()];
        s.lights = vec![spot(off, 6.0)];
        assert_eq!(plan(&s).lights, [0]);
        s.lights = vec![spot(off, 4.0)];
        assert!(plan(&s).lights.is_empty());
        // An area light facing away from the sphere.
        s.lights = vec![Light::Area {
            corner: [-1.0, -1.0, 5.0],
            u: [2.0, 0.0, 0.0],
            v: [0.0, 2.0, 0.0],
            intensity: Rgb::grey(1.0),
            samples: 2,
            sampling: Default::default(),
        }];
        assert!(plan(&s).lights.is_empty());
    }
}
