//! The objects of the scene description. Every renderer reads the same objects: the rasterizer
//! draws their tessellations, the ray tracer (later) intersects the analytic ones directly.

use crate::error::Error;
use crate::geometry::{cylinder, teapot, uv_sphere, Mesh};
use crate::spec::{choice, field, integer, point, positive, required, Kind, Variant};
use glam::Vec3;
use serde::{Deserialize, Serialize};

/// Largest accepted |coordinate| in an object.
pub const MAX_COORDINATE: f64 = 1e6;
/// Largest accepted number of numbers in a mesh's `positions` or `indices`.
pub const MAX_MESH_NUMBERS: u32 = 30_000_000;
/// The material an object uses when it names none.
pub const DEFAULT_MATERIAL: &str = "default";

/// Where the vertex normals of a tessellated surface come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default, ts_rs::TS)]
#[serde(rename_all = "snake_case")]
pub enum Normals {
    /// The exact surface normal at each vertex.
    #[default]
    Surface,
    /// The averages `N_v = ΣN_k/|ΣN_k|` of slide "Gouraud Shading Overview" over the faces that
    /// share the vertex (for the teapot, over the faces of the vertex's own patch).
    Averaged,
}

fn default_material() -> String {
    DEFAULT_MATERIAL.into()
}
fn sphere_tessellation() -> u32 {
    32
}
fn teapot_tessellation() -> u32 {
    10
}
fn cylinder_tessellation() -> u32 {
    32
}
fn yes() -> bool {
    true
}

/// An object of the scene description.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum Object {
    /// A sphere; the rasterizer draws it as a UV sphere of `tessellation` slices.
    Sphere {
        center: [f64; 3],
        radius: f64,
        #[serde(default = "default_material")]
        material: String,
        #[serde(default = "sphere_tessellation")]
        tessellation: u32,
        #[serde(default)]
        normals: Normals,
    },
    /// A triangle mesh: `positions` are x, y, z triples, `indices` three vertex indices per
    /// triangle, counter-clockwise seen from the front. Vertex normals are the averages.
    Mesh {
        positions: Vec<f64>,
        indices: Vec<u32>,
        #[serde(default = "default_material")]
        material: String,
    },
    /// Newell's teapot from its 32 Bézier patches, `tessellation` quads per patch side.
    Teapot {
        #[serde(default = "teapot_tessellation")]
        tessellation: u32,
        #[serde(default)]
        normals: Normals,
        #[serde(default = "default_material")]
        material: String,
    },
    /// A cylinder standing on `base` along +z.
    Cylinder {
        #[serde(default)]
        base: [f64; 3],
        radius: f64,
        height: f64,
        #[serde(default = "cylinder_tessellation")]
        tessellation: u32,
        #[serde(default = "yes")]
        caps: bool,
        #[serde(default)]
        normals: Normals,
        #[serde(default = "default_material")]
        material: String,
    },
}

impl Object {
    /// The spec of an object's JSON form.
    pub fn spec() -> Kind {
        let material = || field("material", Kind::Text { max_len: 200 });
        let normals = || field("normals", choice(&["surface", "averaged"]));
        let variant = |name: &str, fields| Variant {
            name: name.into(),
            fields,
        };
        let divisions = crate::geometry::sphere::MAX_DIVISIONS as u64;
        Kind::Tagged {
            tag: "type".into(),
            variants: vec![
                variant(
                    "sphere",
                    vec![
                        required("center", point(MAX_COORDINATE)),
                        required("radius", positive(MAX_COORDINATE)),
                        material(),
                        field("tessellation", integer(3, divisions)),
                        normals(),
                    ],
                ),
                variant(
                    "mesh",
                    vec![
                        required(
                            "positions",
                            Kind::Numbers {
                                max_len: MAX_MESH_NUMBERS,
                                min: -MAX_COORDINATE,
                                max: MAX_COORDINATE,
                                integer: false,
                            },
                        ),
                        required(
                            "indices",
                            Kind::Numbers {
                                max_len: MAX_MESH_NUMBERS,
                                min: 0.0,
                                max: u32::MAX as f64,
                                integer: true,
                            },
                        ),
                        material(),
                    ],
                ),
                variant(
                    "teapot",
                    vec![
                        field(
                            "tessellation",
                            integer(1, crate::geometry::teapot::MAX_TESSELLATION as u64),
                        ),
                        normals(),
                        material(),
                    ],
                ),
                variant(
                    "cylinder",
                    vec![
                        field("base", point(MAX_COORDINATE)),
                        required("radius", positive(MAX_COORDINATE)),
                        required("height", positive(MAX_COORDINATE)),
                        field("tessellation", integer(3, divisions)),
                        field("caps", Kind::Boolean),
                        normals(),
                        material(),
                    ],
                ),
            ],
        }
    }

    /// The name of the material the object uses.
    pub fn material(&self) -> &str {
        match self {
            Object::Sphere { material, .. }
            | Object::Mesh { material, .. }
            | Object::Teapot { material, .. }
            | Object::Cylinder { material, .. } => material,
        }
    }

    /// Rules beyond single fields; `path` names the object (`objects[2]`).
    pub fn check(&self, path: &str) -> Result<(), Error> {
        if let Object::Mesh {
            positions, indices, ..
        } = self
        {
            if positions.len() % 3 != 0 {
                return Err(Error::param(
                    format!("{path}.positions"),
                    format!(
                        "must hold whole x, y, z triples, got {} numbers",
                        positions.len()
                    ),
                ));
            }
            if indices.len() % 3 != 0 {
                return Err(Error::param(
                    format!("{path}.indices"),
                    format!(
                        "must hold three vertex indices per triangle, got {} numbers",
                        indices.len()
                    ),
                ));
            }
            let vertices = positions.len() / 3;
            if let Some(k) = indices.iter().position(|&i| i as usize >= vertices) {
                return Err(Error::param(
                    format!("{path}.indices[{k}]"),
                    format!(
                        "vertex {} does not exist (the mesh has {vertices})",
                        indices[k]
                    ),
                ));
            }
        }
        Ok(())
    }

    /// The key under which the object's tessellation can be kept between frames: equal keys give
    /// the same mesh.
    pub fn mesh_key(&self) -> String {
        match self {
            // A mesh's data is its own key only when small; large meshes are identified by
            // their size and a hash of their numbers.
            Object::Mesh {
                positions, indices, ..
            } => {
                let mut h = 0xcbf2_9ce4_8422_2325u64;
                let mut eat = |x: u64| {
                    h ^= x;
                    h = h.wrapping_mul(0x0100_0000_01b3);
                };
                positions.iter().for_each(|p| eat(p.to_bits()));
                indices.iter().for_each(|&i| eat(i as u64));
                format!("mesh:{}:{}:{h:016x}", positions.len(), indices.len())
            }
            other => {
                let mut o = other.clone();
                o.set_material(String::new());
                serde_json::to_string(&o).unwrap_or_default()
            }
        }
    }

    fn set_material(&mut self, name: String) {
        match self {
            Object::Sphere { material, .. }
            | Object::Mesh { material, .. }
            | Object::Teapot { material, .. }
            | Object::Cylinder { material, .. } => *material = name,
        }
    }

    /// The triangle mesh the rasterizer draws. Errors name the object's fields (after
    /// [`Object::check`] nothing but allocation limits can fail).
    pub fn tessellate(&self) -> Result<Mesh, Error> {
        let v3 = |p: &[f64; 3]| glam::DVec3::from(*p).as_vec3();
        let (mut mesh, normals) = match self {
            Object::Sphere {
                center,
                radius,
                tessellation,
                normals,
                ..
            } => (
                uv_sphere(
                    v3(center),
                    *radius as f32,
                    *tessellation,
                    (*tessellation / 2).max(2),
                )?,
                *normals,
            ),
            Object::Mesh {
                positions, indices, ..
            } => {
                let p: Vec<Vec3> = positions
                    .chunks_exact(3)
                    .map(|c| glam::DVec3::new(c[0], c[1], c[2]).as_vec3())
                    .collect();
                let t: Vec<[u32; 3]> = indices
                    .chunks_exact(3)
                    .map(|c| [c[0], c[1], c[2]])
                    .collect();
                (Mesh::from_triangles(p, t), Normals::Averaged)
            }
            Object::Teapot {
                tessellation,
                normals,
                ..
            } => (teapot(*tessellation)?, *normals),
            Object::Cylinder {
                base,
                radius,
                height,
                tessellation,
                caps,
                normals,
                ..
            } => {
                let mut m = cylinder(*radius as f32, *height as f32, *tessellation, 1, *caps)?;
                let offset = v3(base);
                if offset != Vec3::ZERO {
                    m.positions.iter_mut().for_each(|p| *p += offset);
                }
                (m, *normals)
            }
        };
        if normals == Normals::Averaged && !matches!(self, Object::Mesh { .. }) {
            mesh.average_normals();
        }
        Ok(mesh)
    }
}
