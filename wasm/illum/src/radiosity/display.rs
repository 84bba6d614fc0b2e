//! Display ("Radiosity Aspects (1)": radiosity is viewpoint-independent and needs a rendering
//! step): constant element radiosities turned into vertex radiosities by averaging over the
//! elements that share a vertex, for Gouraud interpolation by the polygon renderer.
//!
//! Vertices are shared only within one surface (elements of the same name): averaging across
//! the corner between the floor and a wall would smear two differently lit surfaces into each
//! other.

use super::patch::Patch;
use super::scene::Rgb;
use serde::Serialize;
use std::collections::HashMap;

/// A triangle mesh with one RGB radiosity per vertex (f32: it is for pixels).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DisplayMesh {
    pub positions: Vec<[f32; 3]>,
    pub triangles: Vec<[u32; 3]>,
    /// The averaged radiosity of each vertex.
    pub vertex_rgb: Vec<[f32; 3]>,
    /// The element each triangle belongs to (for flat display: its `B_i`).
    pub triangle_element: Vec<u32>,
    /// Adjacency: the elements sharing each vertex.
    pub vertex_elements: Vec<Vec<u32>>,
    /// Which edges of each triangle are edges of its element (bit `k`: the edge from the
    /// triangle's vertex `k` to vertex `k + 1`), so the patch mesh can be drawn without the
    /// diagonals that split a parallelogram into two triangles.
    pub element_edges: Vec<u8>,
}

/// Builds the display mesh of `patches` (elements) with surface ids `surface` and radiosities
/// `b` (all three of one length; extra entries of the longer ones are ignored). Vertices are
/// merged when they coincide to 10⁻⁹ of the scene's size within one surface; an empty input
/// gives an empty mesh.
pub fn display_mesh(patches: &[Patch], surface: &[usize], b: &[Rgb]) -> DisplayMesh {
    let n = patches.len().min(surface.len()).min(b.len());
    let scale = patches[..n]
        .iter()
        .flat_map(|p| p.vertices().points)
        .map(|v| v.abs().max_element())
        .fold(0.0f64, f64::max)
        .max(1e-300);
    let quantum = 1e-9 * scale;
    let mut index: HashMap<(usize, [i64; 3]), u32> = HashMap::new();
    let mut mesh = DisplayMesh {
        positions: Vec::new(),
        triangles: Vec::new(),
        vertex_rgb: Vec::new(),
        triangle_element: Vec::new(),
        vertex_elements: Vec::new(),
        element_edges: Vec::new(),
    };
    let mut sums: Vec<[f64; 3]> = Vec::new();
    for k in 0..n {
        let v = patches[k].vertices();
        let ids: Vec<u32> = v
            .as_slice()
            .iter()
            .map(|p| {
                let key = (
                    surface[k],
                    [p.x, p.y, p.z].map(|c| (c / quantum).round() as i64),
                );
                *index.entry(key).or_insert_with(|| {
                    mesh.positions.push([p.x as f32, p.y as f32, p.z as f32]);
                    sums.push([0.0; 3]);
                    mesh.vertex_elements.push(Vec::new());
                    (mesh.positions.len() - 1) as u32
                })
            })
            .collect();
        for &id in &ids {
            for c in 0..3 {
                sums[id as usize][c] += b[k][c];
            }
            mesh.vertex_elements[id as usize].push(k as u32);
        }
        let last = ids.len() - 1;
        for t in 1..last {
            mesh.triangles.push([ids[0], ids[t], ids[t + 1]]);
            mesh.triangle_element.push(k as u32);
            // The fan's middle edge is always on the element's boundary; the first and the last
            // edge only at the fan's ends (elsewhere they are the diagonals).
            mesh.element_edges
                .push(0b010 | (t == 1) as u8 | (((t + 1 == last) as u8) << 2));
        }
    }
    mesh.vertex_rgb = sums
        .iter()
        .zip(&mesh.vertex_elements)
        .map(|(s, e)| s.map(|x| (x / e.len() as f64) as f32))
        .collect();
    mesh
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec3;

    #[test]
    fn shared_vertices_average_their_elements() {
        // A 2 × 2 grid: the centre vertex averages all four, a corner has one, an edge midpoint two.
        let p = Patch::parallelogram(DVec3::ZERO, DVec3::X * 2.0, DVec3::Y * 2.0);
        let e = p.subdivide(2);
        let b = [
            [1.0, 0.0, 0.0],
            [2.0, 0.0, 0.0],
            [3.0, 0.0, 0.0],
            [6.0, 0.0, 0.0],
        ];
        let m = display_mesh(&e, &[0; 4], &b);
        assert_eq!(m.positions.len(), 9);
        assert_eq!(m.triangles.len(), 8);
        // Each parallelogram's two triangles share the diagonal, which is not drawn.
        assert_eq!(&m.element_edges[..2], &[0b011, 0b110]);
        let tri = display_mesh(
            &[Patch::triangle(DVec3::ZERO, DVec3::X, DVec3::Y)],
            &[0],
            &b,
        );
        assert_eq!(tri.element_edges, vec![0b111]);
        let at = |x: f32, y: f32| {
            m.positions
                .iter()
                .position(|p| p[0] == x && p[1] == y)
                .unwrap()
        };
        assert_eq!(m.vertex_rgb[at(1.0, 1.0)][0], 3.0);
        assert_eq!(m.vertex_rgb[at(0.0, 0.0)][0], 1.0);
        assert_eq!(m.vertex_rgb[at(1.0, 0.0)][0], 2.0); // elements (0,0) and (1,0): 1 and 3
                                                        // Another surface does not share the vertices.
        let m2 = display_mesh(&e, &[0, 0, 1, 1], &b);
        assert_eq!(m2.positions.len(), 12);
        assert!(display_mesh(&[], &[], &[]).positions.is_empty());
    }
}
