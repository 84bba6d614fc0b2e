//! What the mapping widgets' scenes (slides 99–134) have in common: the objects they put a
//! texture on, each centred for an orbiting camera, and that camera.

use crate::error::Error;
use crate::geometry::{self, Mesh};
use crate::raster::Camera;
use crate::spec::{field, number, object, Kind};
use glam::{DVec3, Vec3};
use serde::{Deserialize, Serialize};

/// An object of the mapping scenes. Each is about two units across, centred at
/// [`MappingObject::centre`]; its surface parameters are those of its tessellation (the
/// teapot's per patch, the sphere's `φ = 2πu`, `θ = πv`, a face's `[0, 1]²`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default, ts_rs::TS)]
#[serde(rename_all = "snake_case")]
pub enum MappingObject {
    #[default]
    Teapot,
    Sphere,
    Cylinder,
    Cube,
    /// A square facing +z.
    Plane,
    /// The cube with one octant removed (see [`geometry::cut_cube`]).
    CutCube,
    /// The sphere with one octant removed (see [`geometry::cut_sphere`]).
    CutSphere,
}

impl MappingObject {
    pub const NAMES: [&'static str; 7] = [
        "teapot",
        "sphere",
        "cylinder",
        "cube",
        "plane",
        "cut_cube",
        "cut_sphere",
    ];

    /// Where an orbiting camera looks.
    pub fn centre(self) -> DVec3 {
        match self {
            MappingObject::Teapot => DVec3::new(0.0, 0.0, 1.4),
            _ => DVec3::ZERO,
        }
    }

    /// A camera distance that frames the object at a 40° field of view.
    pub fn framing_distance(self) -> f64 {
        match self {
            MappingObject::Teapot => 9.0,
            MappingObject::Plane => 5.5,
            _ => 5.0,
        }
    }

    /// The object's tessellation at `tessellation` (quads per teapot patch side, sphere and
    /// cylinder slices, plane grid cells; the cubes have fixed faces).
    pub fn mesh(self, tessellation: u32) -> Result<Mesh, Error> {
        let n = tessellation;
        match self {
            MappingObject::Teapot => {
                geometry::teapot(n.clamp(1, geometry::teapot::MAX_TESSELLATION))
            }
            MappingObject::Sphere => geometry::uv_sphere(Vec3::ZERO, 1.2, n.max(3), (n / 2).max(2)),
            MappingObject::Cylinder => {
                let mut m = geometry::cylinder(1.0, 2.0, n.max(3), 1, true)?;
                m.positions.iter_mut().for_each(|p| p.z -= 1.0);
                Ok(m)
            }
            MappingObject::Cube => geometry::aabb_box(Vec3::splat(-1.0), Vec3::splat(1.0)),
            MappingObject::Plane => {
                let mut m = crate::texture::displacement::grid(n.clamp(1, 1024), 4.0)?;
                m.positions
                    .iter_mut()
                    .for_each(|p| *p -= Vec3::new(2.0, 2.0, 0.0));
                Ok(m)
            }
            MappingObject::CutCube => geometry::cut_cube(1.0),
            MappingObject::CutSphere => {
                let slices = (n.max(8) / 4) * 4;
                geometry::cut_sphere(1.2, slices, slices / 2 + slices / 2 % 2)
            }
        }
    }

    /// The tessellation each object is drawn at unless a scene says otherwise.
    pub fn default_tessellation(self) -> u32 {
        match self {
            MappingObject::Teapot => 8,
            MappingObject::Plane => 8,
            _ => 64,
        }
    }
}

/// A camera orbiting an object's centre: azimuth about the vertical axis (0° looks from the
/// front, along +y), elevation above the horizontal, and the distance as a multiple of the
/// object's framing distance.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
#[ts(rename = "MappingOrbit")]
pub struct Orbit {
    pub azimuth_deg: f64,
    pub elevation_deg: f64,
    /// Distance over the object's framing distance.
    pub zoom: f64,
    pub fov_deg: f64,
}

impl Default for Orbit {
    fn default() -> Self {
        Orbit {
            azimuth_deg: 20.0,
            elevation_deg: 25.0,
            zoom: 1.0,
            fov_deg: 40.0,
        }
    }
}

impl Orbit {
    pub fn spec() -> Kind {
        object(vec![
            field("azimuth_deg", number(-360.0, 360.0)),
            field("elevation_deg", number(-89.0, 89.0)),
            field("zoom", number(0.2, 20.0)),
            field("fov_deg", number(5.0, 120.0)),
        ])
    }

    /// The camera for `object`: at `zoom · framing distance` from its centre.
    pub fn camera(&self, object: MappingObject) -> Camera {
        let c = object.centre();
        let (az, el) = (
            self.azimuth_deg.to_radians(),
            self.elevation_deg.to_radians(),
        );
        let d = object.framing_distance() * self.zoom;
        // Azimuth 0 looks from −y (the teapot's front); positive turns to the right.
        let dir = DVec3::new(az.sin() * el.cos(), -az.cos() * el.cos(), el.sin());
        Camera {
            position: (c + d * dir).to_array(),
            look_at: c.to_array(),
            up: [0.0, 0.0, 1.0],
            fov_deg: self.fov_deg,
            near: 0.01,
        }
    }
}

impl MappingObject {
    /// The object of the scene description that stands for this one in the scene's plan (the
    /// same bounds; the cut-open objects are planned as the whole cube and sphere).
    pub fn stand_in(self, material: &str) -> super::Object {
        let material = material.to_string();
        match self {
            MappingObject::Teapot => super::Object::Teapot {
                tessellation: 1,
                normals: Default::default(),
                material,
            },
            MappingObject::Sphere | MappingObject::CutSphere => super::Object::Sphere {
                center: [0.0; 3],
                radius: 1.2,
                material,
                tessellation: 8,
                normals: Default::default(),
            },
            MappingObject::Cylinder => super::Object::Cylinder {
                base: [0.0, 0.0, -1.0],
                radius: 1.0,
                height: 2.0,
                tessellation: 8,
                caps: true,
                normals: Default::default(),
                material,
            },
            MappingObject::Cube | MappingObject::CutCube => super::Object::Box {
                min: [-1.0; 3],
                max: [1.0; 3],
                material,
            },
            MappingObject::Plane => super::Object::Plane {
                point: [0.0; 3],
                normal: [0.0, 0.0, 1.0],
                size: 2.0,
                tessellation: 1,
                material,
            },
        }
    }
}

/// The direction towards a directional light by its angles, as the orbit's: azimuth about the
/// vertical axis (0° from the front, along +y), elevation above the horizon.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct LightAngles {
    pub azimuth_deg: f64,
    pub elevation_deg: f64,
}

impl Default for LightAngles {
    fn default() -> Self {
        LightAngles::new(-22.0, 48.0)
    }
}

impl LightAngles {
    pub const fn new(azimuth_deg: f64, elevation_deg: f64) -> LightAngles {
        LightAngles {
            azimuth_deg,
            elevation_deg,
        }
    }

    pub fn spec() -> Kind {
        object(vec![
            field("azimuth_deg", number(-360.0, 360.0)),
            field("elevation_deg", number(-90.0, 90.0)),
        ])
    }

    /// The unit direction towards the light.
    pub fn direction(&self) -> [f64; 3] {
        let (az, el) = (
            self.azimuth_deg.to_radians(),
            self.elevation_deg.to_radians(),
        );
        [az.sin() * el.cos(), -az.cos() * el.cos(), el.sin()]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_object_tessellates_and_the_orbit_looks_at_it() {
        for (k, name) in MappingObject::NAMES.iter().enumerate() {
            let o: MappingObject = serde_json::from_str(&format!("\"{name}\"")).unwrap();
            let m = o.mesh(o.default_tessellation()).unwrap();
            assert!(!m.triangles.is_empty(), "{k}");
            let cam = Orbit::default().camera(o);
            cam.validate().unwrap();
        }
        let cam = Orbit {
            azimuth_deg: 0.0,
            elevation_deg: 0.0,
            zoom: 1.0,
            fov_deg: 40.0,
        }
        .camera(MappingObject::Sphere);
        assert!((cam.position[1] + 5.0).abs() < 1e-12 && cam.position[0].abs() < 1e-12);
    }
}
