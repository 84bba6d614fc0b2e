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

    /// The tangents `(P_u, P_v) = (∂P/∂u, ∂P/∂v)` of the surface at parameter `uv` of part
    /// `part`, where the surface has them in closed form (the sphere, Bézier patches), or `None`
    /// (a polyhedron, the cylinder, an unknown part, a non-finite `uv`); a renderer then takes
    /// them from the mesh's surface parameters (see [`uv_tangents`]). At the sphere's poles
    /// `P_u` is zero (the parametrization is singular there), which bump mapping handles.
    pub fn tangents(&self, part: u32, uv: Vec2) -> Option<(Vec3, Vec3)> {
        if !uv.is_finite() {
            return None;
        }
        match self {
            Surface::Sphere { radius, .. } => {
                // p = c + r (sin θ cos φ, sin θ sin φ, cos θ), φ = 2πu, θ = πv.
                let (phi, theta) = (TAU * uv.x, PI * uv.y);
                let (sp, cp) = phi.sin_cos();
                let (st, ct) = theta.sin_cos();
                let p_u = TAU * radius * Vec3::new(-st * sp, st * cp, 0.0);
                let p_v = PI * radius * Vec3::new(ct * cp, ct * sp, -st);
                Some((p_u, p_v))
            }
            Surface::Patches(patches) => {
                let e = patches
                    .get(part as usize)?
                    .evaluate(uv.x as f64, uv.y as f64);
                Some((e.du.as_vec3(), e.dv.as_vec3()))
            }
            Surface::Polyhedron | Surface::Cylinder => None,
        }
    }
}

/// The tangents `(P_u, P_v)` of the flat triangle `p` whose vertices have surface parameters
/// `uv`: the linear map with `P_u·Δu + P_v·Δv = Δp` along both edges, i.e.
/// `[P_u P_v] = [e₁ e₂]·[Δuv₁ Δuv₂]⁻¹`. Exact on a plane (and on any affinely parametrized
/// triangle); `None` when the parameters of the triangle are degenerate (collinear in uv).
pub fn uv_tangents(p: [Vec3; 3], uv: [Vec2; 3]) -> Option<(Vec3, Vec3)> {
    let (e1, e2) = (p[1] - p[0], p[2] - p[0]);
    let (d1, d2) = (uv[1] - uv[0], uv[2] - uv[0]);
    let det = d1.x * d2.y - d2.x * d1.y;
    if det == 0.0 || !det.is_finite() {
        return None;
    }
    let r = 1.0 / det;
    let p_u = (e1 * d2.y - e2 * d1.y) * r;
    let p_v = (e2 * d1.x - e1 * d2.x) * r;
    (p_u.is_finite() && p_v.is_finite()).then_some((p_u, p_v))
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sphere_tangents_are_the_derivatives() {
        let s = Surface::Sphere {
            center: Vec3::ZERO,
            radius: 2.0,
        };
        let at = |uv: Vec2| {
            let n = sphere_normal_at(uv);
            2.0 * n
        };
        let uv = Vec2::new(0.3, 0.4);
        let (p_u, p_v) = s.tangents(0, uv).unwrap();
        let h = 1e-3;
        let du = (at(uv + Vec2::X * h) - at(uv - Vec2::X * h)) / (2.0 * h);
        let dv = (at(uv + Vec2::Y * h) - at(uv - Vec2::Y * h)) / (2.0 * h);
        assert!((p_u - du).length() < 1e-2 * p_u.length(), "{p_u} {du}");
        assert!((p_v - dv).length() < 1e-2 * p_v.length(), "{p_v} {dv}");
        assert!(Surface::Polyhedron.tangents(0, uv).is_none());
        assert!(s.tangents(0, Vec2::splat(f32::NAN)).is_none());
    }

    #[test]
    fn triangle_tangents_by_hand() {
        // P = (2u, 3v, u + v): P_u = (2, 0, 1), P_v = (0, 3, 1).
        let f = |u: f32, v: f32| Vec3::new(2.0 * u, 3.0 * v, u + v);
        let uv = [
            Vec2::new(0.1, 0.2),
            Vec2::new(0.7, 0.3),
            Vec2::new(0.2, 0.9),
        ];
        let (p_u, p_v) = uv_tangents(uv.map(|q| f(q.x, q.y)), uv).unwrap();
        assert!((p_u - Vec3::new(2.0, 0.0, 1.0)).length() < 1e-5, "{p_u}");
        assert!((p_v - Vec3::new(0.0, 3.0, 1.0)).length() < 1e-5, "{p_v}");
        assert!(uv_tangents([Vec3::ZERO; 3], [Vec2::ZERO; 3]).is_none());
    }
}
