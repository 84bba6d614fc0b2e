//! The built-in scenes of the ray-tracing widgets, as scene descriptions: the catalog's ray
//! traced entries take them as their defaults, the experiments render them.

use super::{Fog, Object, Scene};
use crate::light::{Attenuation, Light, Sampling};
use crate::raster::Camera;
use crate::shading::{Checker, Material, Rgb};

fn camera(position: [f64; 3], look_at: [f64; 3], fov_deg: f64) -> Camera {
    Camera {
        position,
        look_at,
        fov_deg,
        ..Camera::default()
    }
}

fn sphere(center: [f64; 3], radius: f64, material: &str) -> Object {
    Object::Sphere {
        center,
        radius,
        material: material.into(),
        tessellation: 32,
        normals: Default::default(),
    }
}

fn plane(point: [f64; 3], normal: [f64; 3], size: f64, material: &str) -> Object {
    Object::Plane {
        point,
        normal,
        size,
        tessellation: 8,
        material: material.into(),
    }
}

fn point(position: [f64; 3], intensity: Rgb) -> Light {
    Light::Point {
        position,
        intensity,
        attenuation: Attenuation::default(),
    }
}

fn with_materials(mut s: Scene, materials: &[(&str, Material)]) -> Scene {
    for (name, m) in materials {
        s.materials.insert((*name).into(), (*m).into());
    }
    s
}

/// `k_a`, `k_d`, `k_s`, `n_s` with the rest of the default material.
fn m(ka: f64, kd: Rgb, ks: f64, ns: f64) -> Material {
    Material {
        ka: Rgb::grey(ka),
        kd,
        ks: Rgb::grey(ks),
        ns,
        ..Material::default()
    }
}

fn checkered(kd: f64, dark: f64, size: f64) -> Material {
    Material {
        checker: Some(Checker {
            kd: Rgb::grey(dark),
            size,
        }),
        ..m(0.1, Rgb::grey(kd), 0.05, 8.0)
    }
}

fn mirror() -> Material {
    Material {
        kr: Rgb::grey(0.85),
        ..m(0.05, Rgb::grey(0.1), 0.6, 200.0)
    }
}

fn glass() -> Material {
    Material {
        kr: Rgb::grey(0.1),
        kt: Rgb::grey(0.85),
        eta: 1.5,
        ..m(0.02, Rgb::grey(0.05), 0.7, 300.0)
    }
}

/// Mirror and glass spheres over a checkered plane under several lights (the `raytrace-basic`
/// and `ray-tree` widgets).
pub fn spheres() -> Scene {
    let s = Scene {
        camera: camera([0.0, -7.5, 3.2], [0.0, 0.0, 0.9], 42.0),
        ambient: Rgb::grey(1.0),
        lights: vec![
            point([-4.0, -3.0, 6.0], Rgb::grey(0.75)),
            point([4.0, -2.0, 5.0], Rgb([0.5, 0.45, 0.4])),
            Light::Directional {
                direction: [1.0, -1.0, 2.0],
                intensity: Rgb::grey(0.2),
            },
        ],
        objects: vec![
            plane([0.0; 3], [0.0, 0.0, 1.0], 8.0, "floor"),
            sphere([-1.6, 0.8, 1.1], 1.1, "mirror"),
            sphere([0.9, -1.0, 0.8], 0.8, "glass"),
            sphere([2.3, 1.4, 0.6], 0.6, "red"),
            Object::Box {
                min: [-0.4, 2.4, 0.0],
                max: [0.6, 3.4, 1.0],
                material: "blue".into(),
            },
        ],
        ..Scene::default()
    };
    with_materials(
        s,
        &[
            (
                "floor",
                Material {
                    kr: Rgb::grey(0.15),
                    ..checkered(0.7, 0.12, 1.0)
                },
            ),
            ("mirror", mirror()),
            ("glass", glass()),
            ("red", m(0.1, Rgb([0.8, 0.15, 0.1]), 0.4, 40.0)),
            ("blue", m(0.1, Rgb([0.15, 0.3, 0.8]), 0.3, 20.0)),
        ],
    )
}

/// A ball and a box on a floor under a directional, a point and an area light (lights 0, 1,
/// 2: the `light-sources` widget shows one at a time).
pub fn light_sources() -> Scene {
    let s = Scene {
        camera: camera([0.0, -7.0, 4.5], [0.0, 0.0, 0.6], 40.0),
        ambient: Rgb::grey(0.15),
        lights: vec![
            Light::Directional {
                direction: [-0.6, -0.5, 1.0],
                intensity: Rgb::grey(1.0),
            },
            point([-1.5, -1.5, 3.5], Rgb::grey(1.0)),
            Light::Area {
                corner: [-1.2, 1.2, 3.6],
                u: [2.4, 0.0, 0.0],
                v: [0.0, -2.4, 0.0],
                intensity: Rgb::grey(1.4),
                samples: 6,
                sampling: Sampling::Stratified,
            },
        ],
        objects: vec![
            plane([0.0; 3], [0.0, 0.0, 1.0], 6.0, "floor"),
            sphere([0.0, 0.0, 1.0], 0.7, "ball"),
            Object::Box {
                min: [1.4, -0.4, 0.0],
                max: [2.2, 0.4, 0.8],
                material: "box".into(),
            },
        ],
        ..Scene::default()
    };
    with_materials(
        s,
        &[
            ("floor", m(1.0, Rgb::grey(0.8), 0.0, 1.0)),
            ("ball", m(1.0, Rgb([0.8, 0.3, 0.2]), 0.3, 30.0)),
            ("box", m(1.0, Rgb([0.2, 0.4, 0.8]), 0.2, 20.0)),
        ],
    )
}

/// The object whose material the `lighting-effects` widget changes, in [`effects`].
pub const EFFECTS_SUBJECT: usize = 3;

/// A ball before a wall on a checkered floor, with the materials `matte`, `shiny`, `glass` and
/// `mirror` for the ball (slide "Surface Lighting Effects").
pub fn effects() -> Scene {
    let s = Scene {
        camera: camera([0.0, -5.0, 2.2], [0.0, 0.0, 0.9], 40.0),
        lights: vec![point([-2.5, -2.5, 4.5], Rgb::grey(1.0))],
        objects: vec![
            plane([0.0; 3], [0.0, 0.0, 1.0], 4.0, "floor"),
            Object::Box {
                min: [-3.0, 1.8, 0.0],
                max: [3.0, 2.0, 3.0],
                material: "wall".into(),
            },
            Object::Box {
                min: [1.1, -0.3, 0.0],
                max: [1.7, 0.3, 0.6],
                material: "red".into(),
            },
            sphere([-0.2, 0.0, 0.9], 0.9, "matte"),
        ],
        ..Scene::default()
    };
    with_materials(
        s,
        &[
            ("floor", checkered(0.7, 0.2, 0.5)),
            ("wall", m(0.1, Rgb([0.3, 0.5, 0.8]), 0.0, 1.0)),
            ("red", m(0.1, Rgb([0.85, 0.2, 0.15]), 0.2, 20.0)),
            ("matte", m(0.1, Rgb::grey(0.8), 0.0, 1.0)),
            ("shiny", m(0.1, Rgb([0.7, 0.55, 0.2]), 0.8, 120.0)),
            ("glass", glass()),
            (
                "mirror",
                Material {
                    kr: Rgb::grey(0.9),
                    ..m(0.02, Rgb::grey(0.05), 0.5, 200.0)
                },
            ),
        ],
    )
}

/// Spheres in a row going back over a checkered floor under a point light (light 0) or a Warn
/// spotlight (light 1), with the fog the `other-aspects` widget turns on (slide "Other
/// Aspects").
pub fn aspects() -> Scene {
    let s = Scene {
        camera: camera([0.0, -8.0, 3.0], [0.0, 0.0, 0.8], 40.0),
        lights: vec![
            Light::Point {
                position: [0.0, -1.0, 4.0],
                intensity: Rgb::grey(1.2),
                attenuation: Attenuation([0.3, 0.1, 0.02]),
            },
            Light::Spot {
                position: [0.0, -1.0, 4.0],
                direction: [0.0, 1.0, -4.0],
                intensity: Rgb::grey(1.4),
                exponent: 8.0,
                cutoff_deg: 28.0,
                attenuation: Attenuation::default(),
            },
        ],
        objects: vec![
            plane([0.0, 2.0, 0.0], [0.0, 0.0, 1.0], 7.0, "floor"),
            sphere([-2.0, -1.0, 0.7], 0.7, "ball"),
            sphere([0.0, 1.0, 0.7], 0.7, "glass"),
            sphere([2.0, 3.0, 0.7], 0.7, "ball"),
        ],
        fog: Some(Fog {
            colour: Rgb::grey(0.65),
            density: 0.12,
        }),
        ..Scene::default()
    };
    with_materials(
        s,
        &[
            ("floor", checkered(0.7, 0.2, 1.0)),
            ("ball", m(0.1, Rgb([0.8, 0.35, 0.2]), 0.4, 40.0)),
            (
                "glass",
                Material {
                    kt: Rgb::grey(0.7),
                    eta: 1.3,
                    ..m(0.05, Rgb([0.2, 0.4, 0.8]), 0.5, 100.0)
                },
            ),
        ],
    )
}

/// A box room with a red and a green wall, a diffuse and a mirror ball and a light under the
/// ceiling (slide "True Global Illumination Example"): where the path tracer's indirect light
/// and colour bleeding differ most from Whitted's constant ambient term.
pub fn cornell() -> Scene {
    let s = Scene {
        camera: camera([0.0, -6.2, 1.5], [0.0, 0.0, 1.4], 38.0),
        lights: vec![point([0.0, 0.2, 2.7], Rgb::grey(1.1))],
        objects: vec![
            plane([0.0, 0.0, 0.0], [0.0, 0.0, 1.0], 2.0, "white"),
            plane([0.0, 0.0, 3.0], [0.0, 0.0, -1.0], 2.0, "white"),
            plane([0.0, 2.0, 1.5], [0.0, -1.0, 0.0], 2.0, "white"),
            plane([-2.0, 0.0, 1.5], [1.0, 0.0, 0.0], 2.0, "red"),
            plane([2.0, 0.0, 1.5], [-1.0, 0.0, 0.0], 2.0, "green"),
            sphere([-0.8, 0.6, 0.7], 0.7, "white"),
            sphere([0.9, -0.4, 0.55], 0.55, "mirror"),
        ],
        ..Scene::default()
    };
    with_materials(
        s,
        &[
            ("white", m(0.1, Rgb::grey(0.75), 0.0, 1.0)),
            ("red", m(0.1, Rgb([0.75, 0.15, 0.1]), 0.0, 1.0)),
            ("green", m(0.1, Rgb([0.15, 0.7, 0.2]), 0.0, 1.0)),
            ("mirror", mirror()),
        ],
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spec::validate;

    #[test]
    fn every_preset_is_a_valid_scene() {
        for s in [spheres(), light_sources(), effects(), aspects(), cornell()] {
            validate(&s).unwrap();
        }
        assert_eq!(effects().objects[EFFECTS_SUBJECT].material(), "matte");
    }
}
