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
fn plane_size() -> f64 {
    10.0
}
fn plane_tessellation() -> u32 {
    8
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
    /// The plane through `point` with normal `normal`; the rasterizer draws the square of half
    /// side `size` around `point`, as a `tessellation × tessellation` grid.
    Plane {
        point: [f64; 3],
        normal: [f64; 3],
        #[serde(default = "plane_size")]
        size: f64,
        #[serde(default = "plane_tessellation")]
        tessellation: u32,
        #[serde(default = "default_material")]
        material: String,
    },
    /// The axis-aligned box `[min, max]`.
    Box {
        min: [f64; 3],
        max: [f64; 3],
        #[serde(default = "default_material")]
        material: String,
    },
    /// A cone standing on `base` along +z, apex `height` above it.
    Cone {
        #[serde(default)]
        base: [f64; 3],
        radius: f64,
        height: f64,
        #[serde(default = "cylinder_tessellation")]
        tessellation: u32,
        #[serde(default = "yes")]
        caps: bool,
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
                variant(
                    "plane",
                    vec![
                        required("point", point(MAX_COORDINATE)),
                        required("normal", crate::spec::direction(MAX_COORDINATE)),
                        field("size", positive(MAX_COORDINATE)),
                        field("tessellation", integer(1, 256)),
                        material(),
                    ],
                ),
                variant(
                    "box",
                    vec![
                        required("min", point(MAX_COORDINATE)),
                        required("max", point(MAX_COORDINATE)),
                        material(),
                    ],
                ),
                variant(
                    "cone",
                    vec![
                        field("base", point(MAX_COORDINATE)),
                        required("radius", positive(MAX_COORDINATE)),
                        required("height", positive(MAX_COORDINATE)),
                        field("tessellation", integer(3, divisions)),
                        field("caps", Kind::Boolean),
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
            | Object::Cylinder { material, .. }
            | Object::Plane { material, .. }
            | Object::Box { material, .. }
            | Object::Cone { material, .. } => material,
        }
    }

    /// Whether the object is convex (then it cannot shadow itself: where it faces away from a
    /// light, `N·L ≤ 0` already leaves that light out). Meshes and the teapot may not be.
    pub fn is_convex(&self) -> bool {
        !matches!(self, Object::Mesh { .. } | Object::Teapot { .. })
    }

    /// A sphere `(centre, radius)` holding the object, or `None` for an unbounded plane.
    pub fn bounding_sphere(&self) -> Option<(glam::DVec3, f64)> {
        use glam::DVec3;
        let from_points = |pts: &mut dyn Iterator<Item = DVec3>| {
            let pts: Vec<DVec3> = pts.collect();
            let (lo, hi) = pts.iter().fold(
                (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
                |(lo, hi), p| (lo.min(*p), hi.max(*p)),
            );
            let c = 0.5 * (lo + hi);
            let r = pts.iter().map(|p| p.distance(c)).fold(0.0, f64::max);
            if pts.is_empty() {
                None
            } else {
                Some((c, r))
            }
        };
        match self {
            Object::Sphere { center, radius, .. } => Some((DVec3::from(*center), *radius)),
            Object::Plane { .. } => None,
            Object::Box { min, max, .. } => {
                let (a, b) = (DVec3::from(*min), DVec3::from(*max));
                Some((0.5 * (a + b), 0.5 * a.distance(b)))
            }
            Object::Cylinder {
                base,
                radius,
                height,
                ..
            } => Some((
                DVec3::from(*base) + DVec3::new(0.0, 0.0, height / 2.0),
                radius.hypot(height / 2.0),
            )),
            Object::Cone {
                base,
                radius,
                height,
                ..
            } => Some((
                DVec3::from(*base) + DVec3::new(0.0, 0.0, height / 2.0),
                radius.hypot(height / 2.0),
            )),
            Object::Mesh { positions, .. } => from_points(
                &mut positions
                    .chunks_exact(3)
                    .map(|c| DVec3::new(c[0], c[1], c[2])),
            ),
            Object::Teapot { .. } => from_points(
                &mut crate::geometry::teapot_patches()
                    .iter()
                    .flat_map(|p| p.control.iter().flatten().copied()),
            ),
        }
    }

    /// Rules beyond single fields; `path` names the object (`objects[2]`).
    pub fn check(&self, path: &str) -> Result<(), Error> {
        if let Object::Box { min, max, .. } = self {
            if let Some(k) = (0..3).find(|&k| max[k] < min[k]) {
                return Err(Error::param(
                    format!("{path}.max[{k}]"),
                    format!(
                        "must not be below min[{k}] = {}",
                        crate::error::fmt_num(min[k])
                    ),
                ));
            }
        }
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
            | Object::Cylinder { material, .. }
            | Object::Plane { material, .. }
            | Object::Box { material, .. }
            | Object::Cone { material, .. } => *material = name,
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
            Object::Plane {
                point,
                normal,
                size,
                tessellation,
                ..
            } => (
                crate::geometry::plane_patch(v3(point), v3(normal), *size as f32, *tessellation)?,
                Normals::Surface,
            ),
            Object::Box { min, max, .. } => (
                crate::geometry::aabb_box(v3(min), v3(max))?,
                Normals::Surface,
            ),
            Object::Cone {
                base,
                radius,
                height,
                tessellation,
                caps,
                ..
            } => (
                crate::geometry::cone(
                    v3(base),
                    *radius as f32,
                    *height as f32,
                    *tessellation,
                    *caps,
                )?,
                Normals::Surface,
            ),
        };
        if normals == Normals::Averaged && !matches!(self, Object::Mesh { .. }) {
            mesh.average_normals();
        }
        Ok(mesh)
    }
}
