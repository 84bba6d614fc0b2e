//! The tessellations of the flat-faced and conical objects of the scene description: a square
//! piece of a plane (a grid, so per-vertex shading has vertices to work with), an axis-aligned
//! box (its faces do not share vertices: the edges are creases) and a cone with its base.

use super::mesh::Mesh;
use super::sphere::check_divisions;
use super::surface::Surface;
use crate::error::Error;
use glam::{Vec2, Vec3};
use std::f32::consts::TAU;

/// The square `|a|, |b| ≤ half` of the plane through `point` with unit normal `normal`, as an
/// `n × n` grid of quads. Its in-plane axes are chosen from the normal alone, so the same plane
/// always gives the same grid. A zero normal or a non-positive `half` is an error.
pub fn plane_patch(point: Vec3, normal: Vec3, half: f32, n: u32) -> Result<Mesh, Error> {
    let normal = normal
        .try_normalize()
        .ok_or_else(|| Error::param("normal", "must be a non-zero direction"))?;
    if !(half > 0.0 && half.is_finite()) {
        return Err(Error::param(
            "size",
            format!("must be positive, got {half}"),
        ));
    }
    check_divisions("tessellation", n, 1)?;
    let a = normal.any_orthonormal_vector();
    let b = normal.cross(a);
    let mut m = empty(Surface::Polyhedron);
    for j in 0..=n {
        for i in 0..=n {
            let (s, t) = (i as f32 / n as f32, j as f32 / n as f32);
            m.positions
                .push(point + a * ((2.0 * s - 1.0) * half) + b * ((2.0 * t - 1.0) * half));
            m.normals.push(normal);
            m.uvs.push(Vec2::new(s, t));
        }
    }
    let at = |i: u32, j: u32| j * (n + 1) + i;
    for j in 0..n {
        for i in 0..n {
            // a × b = normal: counter-clockwise seen from the front.
            let (p, q, r, s) = (at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
            m.triangles.extend([[p, q, r], [p, r, s]]);
            m.parts.extend([0, 0]);
        }
    }
    Ok(m)
}

/// The axis-aligned box `[min, max]`: six faces of two triangles each, every face with its own
/// four vertices and its outward normal. `min > max` on an axis is an error; a flat box (zero
/// thickness) keeps its degenerate faces, which renderers skip.
pub fn aabb_box(min: Vec3, max: Vec3) -> Result<Mesh, Error> {
    for (k, name) in ["x", "y", "z"].iter().enumerate() {
        if min[k] > max[k] || min[k].is_nan() || max[k].is_nan() {
            return Err(Error::param(
                "max",
                format!(
                    "must not be below min on {name}, got {} < {}",
                    max[k], min[k]
                ),
            ));
        }
    }
    let mut m = empty(Surface::Polyhedron);
    let c = |x: bool, y: bool, z: bool| {
        Vec3::new(
            if x { max.x } else { min.x },
            if y { max.y } else { min.y },
            if z { max.z } else { min.z },
        )
    };
    // Each face: its normal and its corners counter-clockwise seen from outside.
    let faces: [(Vec3, [Vec3; 4]); 6] = [
        (
            Vec3::X,
            [
                c(true, false, false),
                c(true, true, false),
                c(true, true, true),
                c(true, false, true),
            ],
        ),
        (
            -Vec3::X,
            [
                c(false, false, false),
                c(false, false, true),
                c(false, true, true),
                c(false, true, false),
            ],
        ),
        (
            Vec3::Y,
            [
                c(false, true, false),
                c(false, true, true),
                c(true, true, true),
                c(true, true, false),
            ],
        ),
        (
            -Vec3::Y,
            [
                c(false, false, false),
                c(true, false, false),
                c(true, false, true),
                c(false, false, true),
            ],
        ),
        (
            Vec3::Z,
            [
                c(false, false, true),
                c(true, false, true),
                c(true, true, true),
                c(false, true, true),
            ],
        ),
        (
            -Vec3::Z,
            [
                c(false, false, false),
                c(false, true, false),
                c(true, true, false),
                c(true, false, false),
            ],
        ),
    ];
    for (k, (normal, corners)) in faces.iter().enumerate() {
        let base = m.positions.len() as u32;
        for (q, p) in corners.iter().enumerate() {
            m.positions.push(*p);
            m.normals.push(*normal);
            m.uvs.push(Vec2::new(
                (q == 1 || q == 2) as u32 as f32,
                (q >= 2) as u32 as f32,
            ));
        }
        m.triangles
            .extend([[base, base + 1, base + 2], [base, base + 2, base + 3]]);
        m.parts.extend([k as u32, k as u32]);
    }
    Ok(m)
}

/// A cone standing on `base` along +z: radius `radius` at the base, apex `height` above it,
/// `segments ≥ 3` around; with `cap`, the base disc. The side's vertex normals are the cone's
/// exact normals `(h·cos φ, h·sin φ, r)/|…|`; the apex gets one vertex per segment, with the
/// normal of the middle of its segment, since the apex has no normal of its own.
pub fn cone(base: Vec3, radius: f32, height: f32, segments: u32, cap: bool) -> Result<Mesh, Error> {
    for (name, v) in [("radius", radius), ("height", height)] {
        if !(v > 0.0 && v.is_finite()) {
            return Err(Error::param(
                name,
                format!("must be positive and finite, got {v}"),
            ));
        }
    }
    check_divisions("tessellation", segments, 3)?;
    let mut m = empty(Surface::Polyhedron);
    let normal_at =
        |phi: f32| Vec3::new(height * phi.cos(), height * phi.sin(), radius).normalize();
    let rim = |j: u32| {
        let phi = TAU * (j % segments) as f32 / segments as f32;
        (
            base + Vec3::new(radius * phi.cos(), radius * phi.sin(), 0.0),
            phi,
        )
    };
    let apex = base + Vec3::new(0.0, 0.0, height);
    for j in 0..segments {
        let (a, phi_a) = rim(j);
        let (b, _) = rim(j + 1);
        let phi_b = phi_a + TAU / segments as f32;
        let mid = 0.5 * (phi_a + phi_b);
        let k = m.positions.len() as u32;
        m.positions.extend([a, b, apex]);
        m.normals
            .extend([normal_at(phi_a), normal_at(phi_b), normal_at(mid)]);
        m.uvs.extend([
            Vec2::new(j as f32 / segments as f32, 0.0),
            Vec2::new((j + 1) as f32 / segments as f32, 0.0),
            Vec2::new((j as f32 + 0.5) / segments as f32, 1.0),
        ]);
        m.triangles.push([k, k + 1, k + 2]);
        m.parts.push(0);
    }
    if cap {
        let centre = m.positions.len() as u32;
        m.positions.push(base);
        m.normals.push(-Vec3::Z);
        m.uvs.push(Vec2::ZERO);
        for j in 0..segments {
            let (p, _) = rim(j);
            m.positions.push(p);
            m.normals.push(-Vec3::Z);
            m.uvs.push(Vec2::ZERO);
        }
        for j in 0..segments {
            let (a, b) = (centre + 1 + j, centre + 1 + (j + 1) % segments);
            // Seen from below (−z), counter-clockwise means decreasing angle.
            m.triangles.push([centre, b, a]);
            m.parts.push(1);
        }
    }
    m.snap_positions(1e-6 * (radius + height));
    Ok(m)
}

fn empty(surface: Surface) -> Mesh {
    Mesh {
        positions: Vec::new(),
        normals: Vec::new(),
        uvs: Vec::new(),
        triangles: Vec::new(),
        parts: Vec::new(),
        surface,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::face_normal;

    /// Every face normal points along the stored vertex normals' side (outwards).
    fn faces_agree_with_normals(m: &Mesh) {
        for t in &m.triangles {
            let [a, b, c] = t.map(|i| m.positions[i as usize]);
            let f = face_normal(a, b, c);
            let vn =
                (m.normals[t[0] as usize] + m.normals[t[1] as usize] + m.normals[t[2] as usize])
                    .normalize();
            assert!(f.dot(vn) > 0.2, "face {f} against vertex normals {vn}");
        }
    }

    #[test]
    fn a_box_is_closed_and_faces_outwards() {
        let m = aabb_box(Vec3::new(-1.0, 0.0, 2.0), Vec3::new(1.0, 3.0, 5.0)).unwrap();
        assert_eq!(m.triangles.len(), 12);
        faces_agree_with_normals(&m);
        // The faces' signed volume (divergence theorem) is the box's: 2 · 3 · 3 = 18.
        let v: f32 = m
            .triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| m.positions[i as usize]);
                a.dot(b.cross(c)) / 6.0
            })
            .sum();
        assert!((v - 18.0).abs() < 1e-4, "{v}");
        assert!(aabb_box(Vec3::ONE, Vec3::ZERO).is_err());
        assert!(aabb_box(Vec3::ZERO, Vec3::new(1.0, 0.0, 1.0)).is_ok());
    }

    #[test]
    fn a_plane_patch_faces_its_normal() {
        let m = plane_patch(Vec3::new(0.0, 0.0, -1.0), Vec3::new(0.0, 0.0, 2.0), 5.0, 4).unwrap();
        assert_eq!(m.triangles.len(), 32);
        faces_agree_with_normals(&m);
        assert!(m
            .positions
            .iter()
            .all(|p| (p.z + 1.0).abs() < 1e-6 && p.x.abs() <= 5.0 + 1e-5));
        assert!(plane_patch(Vec3::ZERO, Vec3::ZERO, 1.0, 2).is_err());
    }

    #[test]
    fn a_cone_has_its_volume_and_exact_side_normals() {
        let (r, h) = (1.5f32, 2.0f32);
        let m = cone(Vec3::ZERO, r, h, 256, true).unwrap();
        faces_agree_with_normals(&m);
        let v: f32 = m
            .triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| m.positions[i as usize]);
                a.dot(b.cross(c)) / 6.0
            })
            .sum();
        let want = std::f32::consts::PI * r * r * h / 3.0;
        assert!((v - want).abs() / want < 1e-3, "{v} vs {want}");
        // At a rim vertex the normal is perpendicular to the slant line towards the apex.
        let slant = Vec3::new(0.0, 0.0, h) - m.positions[0];
        assert!(m.normals[0].dot(slant).abs() < 1e-5);
    }
}
