//! The Utah teapot: Martin Newell's 32 bicubic Bézier patches (data in `data/utah-teapot.json`,
//! embedded at compile time), tessellated here into a triangle mesh with normals from the patch
//! derivatives.

use super::bezier::BicubicPatch;
use super::mesh::Mesh;
use super::surface::Surface;
use crate::error::Error;
use glam::{DVec3, Vec2};
use serde::Deserialize;
use std::sync::OnceLock;

/// Number of patches in Newell's data set.
pub const PATCH_COUNT: usize = 32;
/// Largest accepted tessellation (quads per patch side): 32 · 2 · 64² ≈ 262 000 triangles.
pub const MAX_TESSELLATION: u32 = 64;

const DATA: &str = include_str!("../../data/utah-teapot.json");

#[derive(Deserialize)]
struct TeapotData {
    patches: Vec<[usize; 16]>,
    vertices: Vec<[f64; 3]>,
    patch_groups: Vec<String>,
}

struct Teapot {
    patches: Vec<BicubicPatch>,
    groups: Vec<String>,
}

fn parse(text: &str) -> Result<Teapot, Error> {
    let d: TeapotData =
        serde_json::from_str(text).map_err(|e| Error::Invalid(format!("teapot data: {e}")))?;
    let mut patches = Vec::with_capacity(d.patches.len());
    for (k, idx) in d.patches.iter().enumerate() {
        let mut control = [[DVec3::ZERO; 4]; 4];
        for (n, &i) in idx.iter().enumerate() {
            let v = d.vertices.get(i).ok_or_else(|| {
                Error::Invalid(format!("teapot data: patch {k} refers to vertex {i}"))
            })?;
            // Transposed: in Newell's data ∂P/∂u × ∂P/∂v points into the teapot for every patch;
            // swapping u and v turns all 32 fronts outwards.
            control[n % 4][n / 4] = DVec3::from(*v);
        }
        patches.push(BicubicPatch { control });
    }
    if patches.len() != PATCH_COUNT || d.patch_groups.len() != PATCH_COUNT {
        return Err(Error::Invalid(format!(
            "teapot data: expected {PATCH_COUNT} patches, got {}",
            patches.len()
        )));
    }
    Ok(Teapot {
        patches,
        groups: d.patch_groups,
    })
}

fn data() -> &'static Teapot {
    static TEAPOT: OnceLock<Teapot> = OnceLock::new();
    // The data is part of the binary and checked by the tests, so failing here is a build bug.
    TEAPOT.get_or_init(|| parse(DATA).expect("embedded teapot data is valid"))
}

/// Newell's 32 patches (z up, the body's radius 2, height 3.15). Each patch's 16 indices in the
/// data list its grid row by row; here that grid is transposed (`control[c][r]` is the data's row
/// `r`, column `c`), so that the front `∂P/∂u × ∂P/∂v` faces out of the teapot.
pub fn teapot_patches() -> &'static [BicubicPatch] {
    &data().patches
}

/// The group ("rim", "body", "handle", "spout", "lid", "bottom") of each patch, by index.
pub fn teapot_patch_groups() -> Vec<&'static str> {
    data().groups.iter().map(String::as_str).collect()
}

/// The teapot tessellated into `n × n` quads per patch (`1 ≤ n ≤ 64`), each split into two
/// triangles; quads that collapse to a triangle where a patch edge is a single point (the lid's
/// knob, the bottom centre) keep only their one non-degenerate triangle. At `n = 10` that is
/// 6,320 triangles.
///
/// Vertex normals come from the patch derivatives (with the limit normal at collapsed edges, see
/// [`BicubicPatch::normal`]); `uvs` are the patch parameters and `parts` the patch indices, so
/// [`Surface::normal`] gives the exact normal anywhere. Each patch keeps its own vertices, but
/// positions along shared patch edges are made bit-identical so the mesh is watertight.
pub fn teapot(n: u32) -> Result<Mesh, Error> {
    if n == 0 || n > MAX_TESSELLATION {
        return Err(Error::param(
            "tessellation",
            format!("must be an integer in [1, {MAX_TESSELLATION}], got {n}"),
        ));
    }
    let patches = teapot_patches();
    let side = n as usize + 1;
    let mut m = Mesh {
        positions: Vec::with_capacity(PATCH_COUNT * side * side),
        normals: Vec::with_capacity(PATCH_COUNT * side * side),
        uvs: Vec::with_capacity(PATCH_COUNT * side * side),
        triangles: Vec::with_capacity(PATCH_COUNT * 2 * (n * n) as usize),
        parts: Vec::with_capacity(PATCH_COUNT * 2 * (n * n) as usize),
        surface: Surface::Patches(patches.to_vec()),
    };
    for (k, patch) in patches.iter().enumerate() {
        let base = m.positions.len() as u32;
        for i in 0..side {
            let u = i as f64 / n as f64;
            for j in 0..side {
                let v = j as f64 / n as f64;
                m.positions.push(patch.point(u, v).as_vec3());
                m.normals.push(patch.normal(u, v).as_vec3());
                m.uvs.push(Vec2::new(u as f32, v as f32));
            }
        }
        let at = |i: usize, j: usize| base + (i * side + j) as u32;
        for i in 0..n as usize {
            for j in 0..n as usize {
                let (a, b, c, d) = (at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
                // (a, b, c) runs along +u then +v, so its normal is along ∂P/∂u × ∂P/∂v.
                for t in [[a, b, c], [a, c, d]] {
                    let [p, q, r] = t.map(|x| m.positions[x as usize]);
                    if (q - p).cross(r - p) != glam::Vec3::ZERO {
                        m.triangles.push(t);
                        m.parts.push(k as u32);
                    }
                }
            }
        }
    }
    // Patches that meet along an edge in opposite directions evaluate its points at u and 1 − u,
    // which can differ in the last bit: snap them together (the teapot is about 6 units wide).
    m.snap_positions(1e-5);
    Ok(m)
}

#[cfg(test)]
mod tests {
    #[test]
    fn embedded_data_parses() {
        let t = super::parse(super::DATA).unwrap();
        assert_eq!(t.patches.len(), 32);
        assert!(super::parse("{}").is_err());
    }
}
