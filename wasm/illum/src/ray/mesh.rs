//! A triangle mesh as one object, intersected by the watertight test behind a bounding-sphere
//! rejection test — the shape `illum cast` traces the bunny with.

use super::bounding_sphere::BoundingSphere;
use super::counts::Counts;
use super::hit::{Hit, Intersect};
use super::moller_trumbore;
use super::ray::Ray64;
use super::watertight::{intersect_sheared, Sheared, TriangleHit, WatertightRay};
use crate::error::Error;
use glam::{DVec2, DVec3};
use serde::Serialize;

/// Which ray-triangle test a mesh uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum TriangleTest {
    /// Woop, Benthin and Wald with exact tie-breaking: no leaks, no double hits.
    #[default]
    Watertight,
    /// Möller–Trumbore, for comparison.
    MollerTrumbore,
}

/// An indexed triangle mesh (f64 positions; the f32 data of a file converts exactly).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TriangleMesh {
    pub positions: Vec<DVec3>,
    pub triangles: Vec<[u32; 3]>,
    pub bounding_sphere: BoundingSphere,
    pub test: TriangleTest,
}

impl TriangleMesh {
    /// A mesh from positions and index triples. Errors name the field: a non-finite position
    /// (`positions[k]`), an index out of range (`indices[k]`, the flat index of the offending
    /// entry), or an empty mesh. Zero-area triangles are kept and never hit.
    pub fn new(positions: Vec<DVec3>, triangles: Vec<[u32; 3]>) -> Result<TriangleMesh, Error> {
        if let Some(k) = positions.iter().position(|p| !p.is_finite()) {
            return Err(Error::param(format!("positions[{k}]"), "must be finite"));
        }
        for (t, tri) in triangles.iter().enumerate() {
            for (j, &i) in tri.iter().enumerate() {
                if i as usize >= positions.len() {
                    return Err(Error::param(
                        format!("indices[{}]", 3 * t + j),
                        format!("vertex index {i} out of range (0..{})", positions.len()),
                    ));
                }
            }
        }
        let bounding_sphere = BoundingSphere::from_points(&positions)
            .ok_or_else(|| Error::param("positions", "the mesh has no vertices"))?;
        if triangles.is_empty() {
            return Err(Error::param("indices", "the mesh has no triangles"));
        }
        Ok(TriangleMesh {
            positions,
            triangles,
            bounding_sphere,
            test: TriangleTest::Watertight,
        })
    }

    /// A mesh from flat `x, y, z, …` positions and flat `i, j, k, …` indices (the scene file's
    /// form). A length that is not a multiple of 3 is an error naming `positions` or `indices`.
    pub fn from_flat(positions: &[f64], indices: &[u32]) -> Result<TriangleMesh, Error> {
        if !positions.len().is_multiple_of(3) {
            return Err(Error::param("positions", "length must be a multiple of 3"));
        }
        if !indices.len().is_multiple_of(3) {
            return Err(Error::param("indices", "length must be a multiple of 3"));
        }
        TriangleMesh::new(
            positions
                .chunks_exact(3)
                .map(|c| DVec3::new(c[0], c[1], c[2]))
                .collect(),
            indices
                .chunks_exact(3)
                .map(|c| [c[0], c[1], c[2]])
                .collect(),
        )
    }

    /// The vertices of triangle `k`, `None` for `k` out of range (indices are checked by
    /// [`TriangleMesh::new`]).
    pub fn triangle(&self, k: usize) -> Option<[DVec3; 3]> {
        let [i, j, l] = *self.triangles.get(k)?;
        let p = |i: u32| self.positions.get(i as usize).copied();
        Some([p(i)?, p(j)?, p(l)?])
    }

    /// The per-ray work shared by all triangles: for the watertight test every vertex sheared
    /// into ray space once (a vertex is shared by about six triangles, so this is about a
    /// sixth of shearing per triangle, and bit-identical to it).
    fn prepare(&self, ray: &Ray64) -> Prepared {
        match self.test {
            TriangleTest::Watertight => {
                let w = WatertightRay::new(ray);
                Prepared::Watertight(self.positions.iter().map(|&p| w.shear(p)).collect())
            }
            TriangleTest::MollerTrumbore => Prepared::MollerTrumbore,
        }
    }

    /// Triangle `k` against the ray by the mesh's test.
    fn test_triangle(
        &self,
        prepared: &Prepared,
        ray: &Ray64,
        k: usize,
        t_min: f64,
        t_max: f64,
    ) -> Option<TriangleHit<f64>> {
        // Indices are checked by `new`; `get` keeps a mesh edited afterwards from panicking.
        let [i, j, l] = self.triangles.get(k)?.map(|i| i as usize);
        match prepared {
            Prepared::Watertight(s) => {
                intersect_sheared(*s.get(i)?, *s.get(j)?, *s.get(l)?, t_min, t_max)
            }
            Prepared::MollerTrumbore => {
                let p = &self.positions;
                moller_trumbore::intersect(ray, *p.get(i)?, *p.get(j)?, *p.get(l)?, t_min, t_max)
            }
        }
    }

    /// Every hit along the ray in `(t_min, t_max)`, as (t, triangle) in ascending t: what a
    /// parity (inside/outside) count or a leak test needs.
    pub fn all_hits(&self, ray: &Ray64, t_min: f64, t_max: f64) -> Vec<(f64, u32)> {
        let prepared = self.prepare(ray);
        let mut out: Vec<(f64, u32)> = (0..self.triangles.len())
            .filter_map(|k| {
                self.test_triangle(&prepared, ray, k, t_min, t_max)
                    .map(|h| (h.t, k as u32))
            })
            .collect();
        out.sort_by(|x, y| x.0.total_cmp(&y.0));
        out
    }
}

/// What [`TriangleMesh::prepare`] computes once per ray.
enum Prepared {
    Watertight(Vec<Sheared<f64>>),
    MollerTrumbore,
}

/// The [`Hit`] of a triangle test: the point from the barycentric weights (accurate to the
/// vertices' rounding, whatever the ray's origin), the face normal `(B − A) × (C − A)`, and
/// `uv` = the weights of vertices 1 and 2.
pub fn triangle_hit(
    ray: &Ray64,
    [a, b, c]: [DVec3; 3],
    h: &TriangleHit<f64>,
    primitive: u32,
) -> Hit {
    let [b0, b1, b2] = h.barycentric();
    Hit::at_point(
        ray,
        h.t,
        a * b0 + b * b1 + c * b2,
        (b - a).cross(c - a),
        primitive,
        Some(DVec2::new(b1, b2)),
    )
}

impl Intersect for TriangleMesh {
    /// The closest hit, `primitive` = triangle index (see [`triangle_hit`]), counting the
    /// bounding-sphere test (and the triangles it saved) and every triangle test.
    fn intersect_counted(
        &self,
        ray: &Ray64,
        t_min: f64,
        t_max: f64,
        counts: &mut Counts,
    ) -> Option<Hit> {
        counts.bounding_sphere += 1;
        if !self.bounding_sphere.hits(ray, t_min, t_max) {
            counts.saved_by_bounding_sphere += self.triangles.len() as u64;
            return None;
        }
        let prepared = self.prepare(ray);
        let mut best: Option<(usize, TriangleHit<f64>)> = None;
        for k in 0..self.triangles.len() {
            let limit = best.map_or(t_max, |(_, h)| h.t);
            if let Some(h) = self.test_triangle(&prepared, ray, k, t_min, limit) {
                best = Some((k, h));
            }
        }
        counts.triangle += self.triangles.len() as u64;
        let (k, h) = best?;
        Some(triangle_hit(ray, self.triangle(k)?, &h, k as u32))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flat_input_is_checked_by_name() {
        let e = TriangleMesh::from_flat(&[0.0, 0.0, 0.0, 1.0], &[0, 1, 2]).unwrap_err();
        assert!(e.to_string().starts_with("positions"));
        let e = TriangleMesh::from_flat(&[0.0; 9], &[0, 1, 3]).unwrap_err();
        assert!(e.to_string().starts_with("indices[2]"), "{e}");
        let m = TriangleMesh::from_flat(&[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0], &[0, 1, 2])
            .unwrap();
        let r = Ray64::new(DVec3::new(0.2, 0.2, 1.0), -DVec3::Z).unwrap();
        let h = m.intersect(&r, 0.0, f64::INFINITY).unwrap();
        assert_eq!((h.t, h.normal, h.front), (1.0, DVec3::Z, true));
    }
}
