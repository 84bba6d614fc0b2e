//! Geometry for polygon rendering (slides 22–35): triangle meshes with vertex normals, the
//! averaged vertex normal `N_v = ΣN_k / |ΣN_k|` of slide 24, tessellated primitives (UV sphere,
//! cylinder) and the Utah teapot from Newell's 32 bicubic Bézier patches.
//!
//! Every mesh remembers the smooth [`Surface`] it approximates, so a renderer can shade a pixel
//! with the *exact* normal of that surface — the reference against which flat, Gouraud and Phong
//! shading are measured.
//!
//! Coordinates are right-handed with z up (the teapot data's convention).

pub mod bezier;
pub mod cut;
pub mod cylinder;
pub mod mesh;
pub mod solids;
pub mod sphere;
pub mod surface;
pub mod teapot;

pub use bezier::BicubicPatch;
pub use cut::{cut_cube, cut_sphere};
pub use cylinder::cylinder;
pub use mesh::{face_normal, vertex_normals, Mesh};
pub use solids::{aabb_box, cone, plane_patch};
pub use sphere::uv_sphere;
pub use surface::{uv_tangents, Surface};
pub use teapot::{teapot, teapot_patches};
