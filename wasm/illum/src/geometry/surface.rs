//! The smooth surfaces meshes are tessellated from, and their exact normals: what the
//! exact-normal reference shades with. Meshes refer to a surface; the surface knows nothing of
//! meshes.

use super::bezier::BicubicPatch;
use glam::{DVec3, Vec2, Vec3};
use std::f32::consts::{PI, TAU};

/// The smooth surface a mesh was tessellated from, so that its exact normal can be looked up at
/// any surface parameter `(u, v)` of any part.
#[derive(Debug, Clone, PartialEq)]
pub enum Surface {
    /// No smooth surface: the flat faces are the surface, so the exact normal is the face normal.
    Polyhedron,
    /// `p(u, v) = center + radius · (sin θ cos φ, sin θ sin φ, cos θ)` with `φ = 2πu`, `θ = πv`.
    Sphere { center: Vec3, radius: f32 },
    /// A cylinder around the z axis: part 0 is the side (`u` = angle / 2π), part 1 the top cap
    /// (normal +z), part 2 the bottom cap (normal −z).
    Cylinder,
    /// Bicubic Bézier patches; the part of a triangle is its patch index.
    Patches(Vec<BicubicPatch>),
}

impl Surface {
    /// The exact unit normal at parameter `uv` of part `part`, or `None` when the surface has no
    /// smooth normal there (a polyhedron, an unknown part, or a non-finite `uv`); renderers then
    /// use the face normal.
    pub fn normal(&self, part: u32, uv: Vec2) -> Option<Vec3> {
        if !uv.is_finite() {
            return None;
        }
        match self {
            Surface::Polyhedron => None,
            Surface::Sphere { .. } => Some(sphere_normal_at(uv)),
            Surface::Cylinder => cylinder_normal_at(part, uv),
            Surface::Patches(patches) => {
                let patch = patches.get(part as usize)?;
                let n = patch.normal(uv.x as f64, uv.y as f64);
                (n != DVec3::ZERO).then(|| n.as_vec3())
            }
        }
    }
}

/// The exact unit normal of the UV sphere ([`super::uv_sphere`]) at surface parameter `uv` (`φ = 2πu`, `θ = πv`).
pub fn sphere_normal_at(uv: Vec2) -> Vec3 {
    let (phi, theta) = (TAU * uv.x, PI * uv.y);
    Vec3::new(
        theta.sin() * phi.cos(),
        theta.sin() * phi.sin(),
        theta.cos(),
    )
}

/// Part index of the side in [`super::Mesh::parts`]; the caps are [`TOP`] and [`BOTTOM`].
pub const SIDE: u32 = 0;
pub const TOP: u32 = 1;
pub const BOTTOM: u32 = 2;

/// The exact normal of the cylinder of [`super::cylinder`] on part `part` at parameter `uv`: radial on
/// the side (`φ = 2πu`), ±z on the caps; `None` for an unknown part.
pub fn cylinder_normal_at(part: u32, uv: Vec2) -> Option<Vec3> {
    match part {
        SIDE => {
            let phi = TAU * uv.x;
            Some(Vec3::new(phi.cos(), phi.sin(), 0.0))
        }
        TOP => Some(Vec3::Z),
        BOTTOM => Some(-Vec3::Z),
        _ => None,
    }
}
