//! The polyhedron of slides 59–61: a bounding sphere eliminates the easy cases, front-face
//! selection `u·N < 0` halves the rest, each remaining face is solved as a plane and tested
//! inside-outside, and "the smallest s to an inside point is the first intersection point".

use super::bounding_sphere::BoundingSphere;
use super::counts::Counts;
use super::hit::{Hit, Intersect};
use super::polygon::{FaceSelection, FillRule, Polygon};
use super::ray::Ray64;
use super::within;
use crate::error::Error;
use glam::DVec3;
use serde::Serialize;

/// A polyhedron as a list of planar faces (each counter-clockwise seen from outside) with its
/// bounding sphere.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Polyhedron {
    pub faces: Vec<Polygon>,
    pub bounding_sphere: BoundingSphere,
    /// The slide's front-face selection, or both sides (needed for rays starting inside).
    pub selection: FaceSelection,
    /// Whether the bounding sphere rejects rays before the faces are tested (on by default;
    /// off to show what it saves).
    pub rejection: bool,
}

impl Polyhedron {
    /// A polyhedron from shared vertices and faces given as vertex index lists. Errors name the
    /// field: an index out of range (`faces[2][1]`), a bad face (`faces[2].vertices`, see
    /// [`Polygon::new`]), no faces, or a non-finite vertex (`vertices[k]`).
    pub fn new(
        vertices: &[DVec3],
        faces: &[Vec<usize>],
        selection: FaceSelection,
    ) -> Result<Polyhedron, Error> {
        if let Some(k) = vertices.iter().position(|v| !v.is_finite()) {
            return Err(Error::param(format!("vertices[{k}]"), "must be finite"));
        }
        if faces.is_empty() {
            return Err(Error::param("faces", "need at least one face"));
        }
        let mut polygons = Vec::with_capacity(faces.len());
        for (f, face) in faces.iter().enumerate() {
            let mut pts = Vec::with_capacity(face.len());
            for (j, &i) in face.iter().enumerate() {
                let v = vertices.get(i).ok_or_else(|| {
                    Error::param(
                        format!("faces[{f}][{j}]"),
                        format!("vertex index {i} out of range (0..{})", vertices.len()),
                    )
                })?;
                pts.push(*v);
            }
            polygons.push(
                Polygon::new(pts, FillRule::EvenOdd)
                    .map_err(|e| within(&format!("faces[{f}]"), e))?,
            );
        }
        let used: Vec<DVec3> = polygons.iter().flat_map(|p| p.vertices.clone()).collect();
        let bounding_sphere = BoundingSphere::from_points(&used)
            .ok_or_else(|| Error::param("vertices", "need at least one finite vertex"))?;
        Ok(Polyhedron {
            faces: polygons,
            bounding_sphere,
            selection,
            rejection: true,
        })
    }

    /// The axis-aligned cube `center ± half` with six square faces.
    pub fn cube(center: DVec3, half: f64, selection: FaceSelection) -> Result<Polyhedron, Error> {
        if !(half > 0.0 && half.is_finite()) {
            return Err(Error::param("half", "must be > 0 and finite"));
        }
        let v: Vec<DVec3> = (0..8)
            .map(|i| {
                let s = |bit: usize| if i & bit != 0 { half } else { -half };
                center + DVec3::new(s(1), s(2), s(4))
            })
            .collect();
        let faces = [
            vec![0, 4, 6, 2], // x = −half
            vec![1, 3, 7, 5], // x = +half
            vec![0, 1, 5, 4], // y = −half
            vec![2, 6, 7, 3], // y = +half
            vec![0, 2, 3, 1], // z = −half
            vec![4, 5, 7, 6], // z = +half
        ];
        Polyhedron::new(&v, &faces, selection)
    }
}

impl Intersect for Polyhedron {
    /// The first hit (`primitive` = face index), counting the bounding-sphere test, the faces
    /// it saved, the faces skipped by the front-face selection, and the plane and
    /// inside-outside tests performed.
    fn intersect_counted(
        &self,
        ray: &Ray64,
        t_min: f64,
        t_max: f64,
        counts: &mut Counts,
    ) -> Option<Hit> {
        if self.rejection {
            counts.bounding_sphere += 1;
            if !self.bounding_sphere.hits(ray, t_min, t_max) {
                counts.saved_by_bounding_sphere += self.faces.len() as u64;
                return None;
            }
        }
        let mut best: Option<Hit> = None;
        for (k, face) in self.faces.iter().enumerate() {
            let limit = best.map_or(t_max, |h| h.t);
            if let Some(mut h) = face.intersect_counted(ray, t_min, limit, self.selection, counts) {
                h.primitive = k as u32;
                best = Some(h);
            }
        }
        best
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cube_faces_point_outwards_and_counts_add_up() {
        let c = Polyhedron::cube(DVec3::ZERO, 1.0, FaceSelection::FrontOnly).unwrap();
        for f in &c.faces {
            let centre = f.vertices.iter().sum::<DVec3>() / 4.0;
            assert!((f.plane.normal - centre).length() < 1e-15);
        }
        let r = Ray64::new(DVec3::new(0.2, 0.3, 5.0), -DVec3::Z).unwrap();
        let mut counts = Counts::default();
        let h = c
            .intersect_counted(&r, 0.0, f64::INFINITY, &mut counts)
            .unwrap();
        assert_eq!((h.t, h.primitive), (4.0, 5));
        // Only the +z face faces the ray; x and y faces are parallel (u·N = 0) and skipped too.
        assert_eq!(counts.saved_by_front_face, 5);
        assert_eq!(counts.plane, 1);
        let miss = Ray64::new(DVec3::new(5.0, 5.0, 5.0), -DVec3::Z).unwrap();
        assert!(c
            .intersect_counted(&miss, 0.0, f64::INFINITY, &mut counts)
            .is_none());
        assert_eq!(counts.saved_by_bounding_sphere, 6);
        // Without the rejection the miss costs the face tests.
        let plain = Polyhedron {
            rejection: false,
            ..c
        };
        let mut more = Counts::default();
        assert!(plain
            .intersect_counted(&miss, 0.0, f64::INFINITY, &mut more)
            .is_none());
        assert_eq!((more.bounding_sphere, more.plane), (0, 1));
        assert!(Polyhedron::new(&[DVec3::ZERO], &[vec![0, 1, 2]], FaceSelection::Both).is_err());
    }
}
