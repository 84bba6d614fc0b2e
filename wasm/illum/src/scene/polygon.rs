//! The polygon scene of the polygon-rendering widgets (`polygon-scene`, `shading-compare`, the
//! scanline profile) and of `illum render --scene teapot`: one mesh — the teapot, a sphere or a
//! cylinder at a chosen tessellation — under one material and a few lights, shaded by one method.
//! Its parameters are a preset: [`PolygonScene::scene`] turns them into a [`Scene`].

use super::object::{Normals, Object};
use super::Scene;
use crate::error::Error;
use crate::geometry::Mesh;
use crate::image::Rows;
use crate::light::{Light, MAX_INTENSITY};
use crate::raster::{render_meshes, Camera, Frame, Options, Shading};
use crate::shading::{Material, Rgb, Specular, MAX_EXPONENT};
use crate::spec::{choice, colour, field, integer, list, number, object, optional, Kind, Params};
use serde::{Deserialize, Serialize};

/// Which mesh to draw.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default, ts_rs::TS)]
#[serde(rename_all = "snake_case")]
pub enum MeshKind {
    #[default]
    Teapot,
    Sphere,
    Cylinder,
}

/// How the mesh kind is framed when no camera is given: for a square image (the default), or
/// filling a 2:1 image (the Mach-band widget's, slides 28–29).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default, ts_rs::TS)]
#[serde(rename_all = "snake_case")]
pub enum Framing {
    #[default]
    Square,
    Wide,
}

/// The material coefficients of the polygon scene (grey or RGB each).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct PolygonMaterial {
    pub ka: Rgb,
    pub kd: Rgb,
    pub ks: Rgb,
    /// The specular exponent n.
    pub ns: f64,
}

impl Default for PolygonMaterial {
    fn default() -> Self {
        PolygonMaterial {
            ka: Rgb::grey(0.1),
            kd: Rgb::grey(0.6),
            ks: Rgb::grey(0.4),
            ns: 40.0,
        }
    }
}

/// Ambient light, material and lights: everything the model needs besides the geometry.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct Illumination {
    /// The ambient intensity `I_a`.
    pub ia: Rgb,
    pub material: PolygonMaterial,
    pub lights: Vec<Light>,
}

impl Default for Illumination {
    fn default() -> Self {
        Illumination {
            ia: Rgb::grey(1.0),
            material: PolygonMaterial::default(),
            lights: vec![Light::Directional {
                direction: [-0.4, -1.0, 1.2],
                intensity: Rgb::grey(1.0),
            }],
        }
    }
}

impl Illumination {
    pub fn spec() -> Kind {
        object(vec![
            field("ia", colour(0.0, MAX_INTENSITY)),
            field(
                "material",
                object(vec![
                    field("ka", colour(0.0, 1.0)),
                    field("kd", colour(0.0, 1.0)),
                    field("ks", colour(0.0, 1.0)),
                    field("ns", number(0.0, MAX_EXPONENT)),
                ]),
            ),
            field("lights", list(Light::spec(), super::MAX_LIGHTS)),
        ])
    }

    /// A scene of this illumination lighting `objects` with its one material (Blinn specular).
    pub fn scene(&self, camera: Camera, objects: Vec<Object>) -> Scene {
        let m = &self.material;
        let mut s = Scene {
            camera,
            ambient: self.ia,
            specular: Specular::Blinn,
            lights: self.lights.clone(),
            objects,
            ..Scene::default()
        };
        s.materials.insert(
            super::object::DEFAULT_MATERIAL.into(),
            Material {
                ka: m.ka,
                kd: m.kd,
                ks: m.ks,
                ns: m.ns,
                ..Material::default()
            }
            .into(),
        );
        s
    }
}

/// The polygon scene's parameters; every field has a default, so `{}` is valid.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct PolygonScene {
    pub mesh: MeshKind,
    /// Teapot: quads per patch side (1 ..= 64, default 10 → 6,320 triangles). Sphere: slices
    /// (3 ..= 1024, stacks = slices/2, default 16). Cylinder: segments (3 ..= 1024, default 16).
    pub tessellation: Option<u32>,
    pub normals: Normals,
    pub shading: Shading,
    /// The camera; absent, the mesh kind's own framing ([`PolygonScene::framing`]).
    pub camera: Option<Camera>,
    /// Which of the mesh kind's framings an absent camera takes.
    pub framing: Framing,
    pub illumination: Illumination,
    pub cull_back_faces: bool,
}

impl Default for PolygonScene {
    fn default() -> Self {
        PolygonScene {
            mesh: MeshKind::Teapot,
            tessellation: None,
            normals: Normals::Surface,
            shading: Shading::Phong,
            camera: None,
            framing: Framing::Square,
            illumination: Illumination::default(),
            cull_back_faces: true,
        }
    }
}

/// The sphere and cylinder are sized and placed like the teapot (centred at height 1.4), so one
/// camera frames all three.
const CENTRE_Z: f64 = 1.4;

impl Params for PolygonScene {
    fn spec() -> Kind {
        object(vec![
            field("mesh", choice(&["teapot", "sphere", "cylinder"])),
            field(
                "tessellation",
                optional(integer(1, crate::geometry::sphere::MAX_DIVISIONS as u64)),
            ),
            field("normals", choice(&["surface", "averaged"])),
            field("shading", choice(&["flat", "gouraud", "phong", "exact"])),
            field("camera", optional(Camera::spec())),
            field("framing", choice(&["square", "wide"])),
            field("illumination", Illumination::spec()),
            field("cull_back_faces", Kind::Boolean),
        ])
    }

    /// The tessellation's range depends on the mesh kind; the camera must look somewhere.
    fn check(&self) -> Result<(), Error> {
        self.camera().check()?;
        let (lo, hi) = self.tessellation_range();
        let n = self.tessellation();
        if n < lo || n > hi {
            return Err(Error::param(
                "tessellation",
                format!("must be an integer in [{lo}, {hi}], got {n}"),
            ));
        }
        Ok(())
    }
}

impl PolygonScene {
    /// The camera in effect: the one given, or the mesh kind's framing.
    pub fn camera(&self) -> Camera {
        self.camera
            .unwrap_or_else(|| Self::framing(self.mesh, self.framing))
    }

    /// A camera that frames the mesh kind (the teapot's square framing is [`Camera::default`]).
    /// The wide framings come closer and lower, so that the mesh fills a 2:1 image.
    pub fn framing(mesh: MeshKind, framing: Framing) -> Camera {
        let camera = |position: [f64; 3], look_at: [f64; 3], fov_deg: f64| Camera {
            position,
            look_at,
            up: [0.0, 0.0, 1.0],
            fov_deg,
            near: 0.01,
        };
        let centre = [0.0, 0.0, CENTRE_Z];
        match (framing, mesh) {
            (Framing::Square, MeshKind::Teapot) => Camera::default(),
            (Framing::Square, MeshKind::Sphere) => camera([1.2, -7.0, 3.4], centre, 30.0),
            (Framing::Square, MeshKind::Cylinder) => camera([1.2, -8.6, 5.2], centre, 30.0),
            (Framing::Wide, MeshKind::Teapot) => camera([0.5, -7.6, 3.9], [0.2, 0.0, 1.3], 40.0),
            (Framing::Wide, MeshKind::Sphere) => camera([0.0, -5.4, 2.4], centre, 40.0),
            (Framing::Wide, MeshKind::Cylinder) => camera([0.0, -5.6, 3.4], [0.0, 0.0, 1.3], 40.0),
        }
    }

    /// The accepted tessellations of the mesh kind.
    pub fn tessellation_range(&self) -> (u32, u32) {
        match self.mesh {
            MeshKind::Teapot => (1, crate::geometry::teapot::MAX_TESSELLATION),
            MeshKind::Sphere | MeshKind::Cylinder => (3, crate::geometry::sphere::MAX_DIVISIONS),
        }
    }

    /// The tessellation in effect (the default of the mesh kind when unset).
    pub fn tessellation(&self) -> u32 {
        self.tessellation.unwrap_or(match self.mesh {
            MeshKind::Teapot => 10,
            MeshKind::Sphere | MeshKind::Cylinder => 16,
        })
    }

    /// The one object of the scene.
    pub fn object(&self) -> Object {
        let (n, normals) = (self.tessellation(), self.normals);
        let material = super::object::DEFAULT_MATERIAL.to_string();
        match self.mesh {
            MeshKind::Teapot => Object::Teapot {
                tessellation: n,
                normals,
                material,
            },
            MeshKind::Sphere => Object::Sphere {
                center: [0.0, 0.0, CENTRE_Z],
                radius: 1.6,
                tessellation: n,
                normals,
                material,
            },
            MeshKind::Cylinder => Object::Cylinder {
                base: [0.0; 3],
                radius: 1.3,
                height: 2.0 * CENTRE_Z,
                tessellation: n,
                caps: true,
                normals,
                material,
            },
        }
    }

    /// The scene these parameters describe.
    pub fn scene(&self) -> Scene {
        self.illumination.scene(self.camera(), vec![self.object()])
    }

    pub fn options(&self) -> Options {
        Options {
            cull_back_faces: self.cull_back_faces,
        }
    }

    /// The mesh these parameters describe (an error naming the field when out of range).
    pub fn build_mesh(&self) -> Result<Mesh, Error> {
        crate::spec::validate(self)?;
        self.object().tessellate()
    }

    /// Renders an already built mesh of the scene with `shading` into the band `rows` (so a
    /// caller comparing methods, or drawing frame after frame, builds the mesh once).
    pub fn render_mesh(
        &self,
        mesh: &Mesh,
        shading: Shading,
        width: u32,
        height: u32,
        rows: Rows,
    ) -> Result<Frame, Error> {
        crate::spec::validate(self)?;
        render_meshes(
            &self.scene(),
            &[mesh],
            shading,
            &self.options(),
            width,
            height,
            rows,
        )
    }

    /// Renders the whole scene with its own method, building the mesh.
    pub fn render(&self, width: u32, height: u32) -> Result<Frame, Error> {
        let mesh = self.build_mesh()?;
        self.render_mesh(&mesh, self.shading, width, height, Rows::all(height))
    }
}
