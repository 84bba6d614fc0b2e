//! A cylinder around the z axis from `z = 0` to `z = height`, optionally closed by two caps.

use super::mesh::Mesh;
use super::sphere::check_divisions;
use super::surface::Surface;
pub use super::surface::{BOTTOM, SIDE, TOP};
use crate::error::Error;
use glam::{Vec2, Vec3};
use std::f32::consts::TAU;

/// A cylinder of `segments ≥ 3` around the axis and `rings ≥ 1` bands along it. The side has
/// radial normals (exact at the vertices); with `caps`, each end gets a fan of `segments`
/// triangles with normal ±z. The rim between side and cap is a crease, so its vertices are not
/// shared with the side's (positions are identical, so the mesh stays watertight). On the side,
/// `uv = (φ / 2π, z / height)`; on a cap, `uv` is the point's offset from the axis over `radius`.
/// A radius or height that is not positive and finite, or divisions out of range, are errors.
pub fn cylinder(
    radius: f32,
    height: f32,
    segments: u32,
    rings: u32,
    caps: bool,
) -> Result<Mesh, Error> {
    for (name, v) in [("radius", radius), ("height", height)] {
        if !(v > 0.0 && v.is_finite()) {
            return Err(Error::param(
                name,
                format!("must be positive and finite, got {v}"),
            ));
        }
    }
    check_divisions("segments", segments, 3)?;
    check_divisions("rings", rings, 1)?;
    let ring_point = |j: u32| {
        // The seam j = segments repeats j = 0 exactly.
        let phi = TAU * (j % segments) as f32 / segments as f32;
        Vec2::new(phi.cos(), phi.sin())
    };
    let mut m = Mesh {
        positions: Vec::new(),
        normals: Vec::new(),
        uvs: Vec::new(),
        triangles: Vec::new(),
        parts: Vec::new(),
        surface: Surface::Cylinder,
    };
    let row = segments as usize + 1;
    for k in 0..=rings {
        let v = k as f32 / rings as f32;
        for j in 0..=segments {
            let c = ring_point(j);
            m.positions.push((radius * c).extend(height * v));
            m.normals.push(c.extend(0.0));
            m.uvs.push(Vec2::new(j as f32 / segments as f32, v));
        }
    }
    for k in 0..rings as usize {
        for j in 0..segments as usize {
            let a = (k * row + j) as u32;
            let (b, c, d) = (a + 1, a + row as u32, a + row as u32 + 1);
            // Counter-clockwise seen from outside: φ grows to the right, z upwards.
            m.triangles.push([a, b, d]);
            m.triangles.push([a, d, c]);
            m.parts.extend([SIDE, SIDE]);
        }
    }
    if caps {
        for (part, z, n) in [(TOP, height, Vec3::Z), (BOTTOM, 0.0, -Vec3::Z)] {
            let centre = m.positions.len() as u32;
            m.positions.push(Vec3::new(0.0, 0.0, z));
            m.normals.push(n);
            m.uvs.push(Vec2::ZERO);
            for j in 0..segments {
                let c = ring_point(j);
                m.positions.push((radius * c).extend(z));
                m.normals.push(n);
                m.uvs.push(c);
            }
            for j in 0..segments {
                let a = centre + 1 + j;
                let b = centre + 1 + (j + 1) % segments;
                m.triangles.push(if part == TOP {
                    [centre, a, b]
                } else {
                    [centre, b, a]
                });
                m.parts.push(part);
            }
        }
    }
    Ok(m)
}
