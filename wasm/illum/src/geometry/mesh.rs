//! Triangle meshes with per-vertex normals, and the averaged vertex normal of slide 24.

use super::surface::Surface;
use glam::{DVec3, Vec2, Vec3};

/// An indexed triangle mesh. Triangles are counter-clockwise seen from the front, i.e. the face
/// normal `(b − a) × (c − a)` points out of the surface.
#[derive(Debug, Clone, PartialEq)]
pub struct Mesh {
    pub positions: Vec<Vec3>,
    /// One unit normal per vertex (or zero where none is defined, see [`vertex_normals`]).
    pub normals: Vec<Vec3>,
    /// The surface parameter `(u, v)` of each vertex on [`Mesh::surface`].
    pub uvs: Vec<Vec2>,
    pub triangles: Vec<[u32; 3]>,
    /// For each triangle, the part of the surface it samples (patch index, cylinder side/cap).
    pub parts: Vec<u32>,
    pub surface: Surface,
}

impl Mesh {
    /// A polyhedral mesh from positions and triangles, with averaged vertex normals (slide 24)
    /// and zero surface parameters. Triangles with an index out of range are dropped, so the
    /// result is always consistent.
    pub fn from_triangles(positions: Vec<Vec3>, triangles: Vec<[u32; 3]>) -> Mesh {
        let n = positions.len();
        let triangles: Vec<[u32; 3]> = triangles
            .into_iter()
            .filter(|t| t.iter().all(|&i| (i as usize) < n))
            .collect();
        let normals = vertex_normals(&positions, &triangles);
        Mesh {
            uvs: vec![Vec2::ZERO; n],
            parts: vec![0; triangles.len()],
            positions,
            normals,
            triangles,
            surface: Surface::Polyhedron,
        }
    }

    /// Replaces the vertex normals by the averages of slide 24 (see [`vertex_normals`]).
    pub fn average_normals(&mut self) {
        self.normals = vertex_normals(&self.positions, &self.triangles);
    }

    /// Makes positions that lie within `eps` of each other bit-identical (each takes the value of
    /// the first such vertex), without merging the vertices: normals and surface parameters stay
    /// per vertex, but triangles meeting along a seam now share exactly the same edge, which the
    /// rasterizer's fill rule needs to leave no gaps. `eps ≤ 0` or non-finite does nothing.
    pub fn snap_positions(&mut self, eps: f32) {
        if !(eps > 0.0 && eps.is_finite()) {
            return;
        }
        let cell = |p: Vec3| (p / eps).round().as_ivec3();
        let mut grid: std::collections::HashMap<glam::IVec3, Vec<Vec3>> = Default::default();
        for p in self.positions.iter_mut() {
            if !p.is_finite() {
                continue;
            }
            let c = cell(*p);
            let mut found = None;
            'search: for dz in -1..=1 {
                for dy in -1..=1 {
                    for dx in -1..=1 {
                        let key = c + glam::IVec3::new(dx, dy, dz);
                        if let Some(reps) = grid.get(&key) {
                            if let Some(r) = reps.iter().find(|r| r.distance(*p) <= eps) {
                                found = Some(*r);
                                break 'search;
                            }
                        }
                    }
                }
            }
            match found {
                Some(r) => *p = r,
                None => grid.entry(c).or_default().push(*p),
            }
        }
    }
}

/// The unit normal `(b − a) × (c − a) / |…|` of a triangle, or zero for a zero-area triangle.
pub fn face_normal(a: Vec3, b: Vec3, c: Vec3) -> Vec3 {
    (b - a).cross(c - a).normalize_or_zero()
}

/// The averaged vertex normals of slide 24: `N_v = Σ_k N_k / |Σ_k N_k|` over the unit normals
/// `N_k` of the triangles that use vertex index `v` (each face counts once, whatever its area).
///
/// Degenerate cases have a defined result:
/// - zero-area triangles have no normal and contribute nothing;
/// - when the sum is zero (faces that cancel, e.g. the two sides of a folded sheet), `N_v` is the
///   normal of the first non-degenerate face that uses `v`;
/// - a vertex used by no non-degenerate face gets the zero vector, which renderers replace by the
///   face normal of the triangle being drawn.
///
/// Indices out of range are skipped. The sums are taken in f64.
pub fn vertex_normals(positions: &[Vec3], triangles: &[[u32; 3]]) -> Vec<Vec3> {
    let mut sums = vec![DVec3::ZERO; positions.len()];
    let mut first = vec![Vec3::ZERO; positions.len()];
    for t in triangles {
        if t.iter().any(|&i| i as usize >= positions.len()) {
            continue;
        }
        let [a, b, c] = t.map(|i| positions[i as usize]);
        let n = face_normal(a, b, c);
        if n == Vec3::ZERO || !n.is_finite() {
            continue;
        }
        for &i in t {
            sums[i as usize] += n.as_dvec3();
            if first[i as usize] == Vec3::ZERO {
                first[i as usize] = n;
            }
        }
    }
    sums.iter()
        .zip(&first)
        .map(|(s, f)| {
            // A sum shorter than a rounding error of its terms is "zero": it has no direction.
            if s.length() > 1e-9 {
                s.normalize().as_vec3()
            } else {
                *f
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn snapping_joins_near_positions_only() {
        let mut m = Mesh::from_triangles(
            vec![
                Vec3::ZERO,
                Vec3::new(1e-7, 0.0, 0.0),
                Vec3::new(1.0, 0.0, 0.0),
                Vec3::new(0.0, 1.0, 0.0),
            ],
            vec![[0, 2, 3], [1, 2, 3]],
        );
        m.snap_positions(1e-5);
        assert_eq!(m.positions[0], m.positions[1]);
        assert_ne!(m.positions[2], m.positions[3]);
        assert_eq!(m.positions.len(), 4);
    }

    #[test]
    fn out_of_range_triangles_are_dropped() {
        let m = Mesh::from_triangles(vec![Vec3::ZERO; 3], vec![[0, 1, 2], [0, 1, 9]]);
        assert_eq!(m.triangles.len(), 1);
        assert_eq!(m.parts.len(), 1);
    }
}
