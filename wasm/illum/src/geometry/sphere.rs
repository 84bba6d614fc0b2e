//! The UV sphere: `slices` around the z axis, `stacks` from the north pole to the south pole.

use super::mesh::Mesh;
use super::surface::{sphere_normal_at as normal_at, Surface};
use crate::error::Error;
use glam::{Vec2, Vec3};

/// Largest accepted number of slices or stacks (a 1024 × 1024 sphere has two million triangles).
pub const MAX_DIVISIONS: u32 = 1024;

/// A UV sphere of `slices ≥ 3` around z and `stacks ≥ 2` from pole to pole, with the exact
/// sphere normal at every vertex (call [`Mesh::average_normals`] for the averaged ones of slide
/// 24). It has `2 · slices · (stacks − 1)` triangles. The pole and the seam `u = 0 = 1` use
/// separate vertices per slice so every vertex has one surface parameter; their positions are
/// identical, so the mesh is still watertight. A radius that is not positive and finite, or
/// divisions out of range, are errors naming the parameter.
pub fn uv_sphere(center: Vec3, radius: f32, slices: u32, stacks: u32) -> Result<Mesh, Error> {
    if !(radius > 0.0 && radius.is_finite()) {
        return Err(Error::param(
            "radius",
            format!("must be positive and finite, got {radius}"),
        ));
    }
    if !center.is_finite() {
        return Err(Error::param("center", "must be finite"));
    }
    check_divisions("slices", slices, 3)?;
    check_divisions("stacks", stacks, 2)?;
    let mut positions = Vec::new();
    let mut normals = Vec::new();
    let mut uvs = Vec::new();
    let mut push = |uv: Vec2| -> u32 {
        // The poles are exactly ±z whatever sin(π) rounds to.
        let n = if uv.y == 0.0 {
            Vec3::Z
        } else if uv.y == 1.0 {
            -Vec3::Z
        } else {
            normal_at(uv)
        };
        positions.push(center + radius * n);
        normals.push(n);
        uvs.push(uv);
        positions.len() as u32 - 1
    };
    // Row k (0 = north pole … stacks = south pole) and column j (0 ..= slices, the seam twice).
    let mut grid = vec![vec![0u32; slices as usize + 1]; stacks as usize + 1];
    for (k, row) in grid.iter_mut().enumerate() {
        let v = k as f32 / stacks as f32;
        for (j, idx) in row.iter_mut().enumerate() {
            let pole = k == 0 || k == stacks as usize;
            // A pole vertex sits in the middle of its slice so its normal interpolates evenly.
            let u = if pole {
                (j as f32 + 0.5) / slices as f32
            } else {
                j as f32 / slices as f32
            };
            *idx = if pole && j == slices as usize {
                0
            } else {
                push(Vec2::new(u, v))
            };
        }
    }
    let mut triangles = Vec::new();
    for k in 0..stacks as usize {
        for j in 0..slices as usize {
            let (a, b) = (grid[k][j], grid[k][j + 1]);
            let (c, d) = (grid[k + 1][j], grid[k + 1][j + 1]);
            // Counter-clockwise seen from outside: φ grows eastwards, θ southwards.
            if k == 0 {
                triangles.push([a, c, d]);
            } else if k + 1 == stacks as usize {
                triangles.push([a, c, b]);
            } else {
                triangles.push([a, c, d]);
                triangles.push([a, d, b]);
            }
        }
    }
    let parts = vec![0; triangles.len()];
    Ok(Mesh {
        positions,
        normals,
        uvs,
        triangles,
        parts,
        surface: Surface::Sphere { center, radius },
    })
}

pub(crate) fn check_divisions(name: &str, value: u32, min: u32) -> Result<(), Error> {
    if value < min || value > MAX_DIVISIONS {
        return Err(Error::param(
            name,
            format!("must be an integer in [{min}, {MAX_DIVISIONS}], got {value}"),
        ));
    }
    Ok(())
}
