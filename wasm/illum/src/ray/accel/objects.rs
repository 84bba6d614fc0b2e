//! The scene of the comparison widget: `n` small octahedra (eight triangles each) scattered
//! through the cube `[−1, 1]³`, each with its bounding sphere — objects made of several faces,
//! for which a bounding volume (slide 63) saves real work. Their size shrinks as `n^(−1/3)`, so
//! the scene looks alike at every count.

use super::{Found, Primitives};
use crate::ray::aabb::Aabb;
use crate::ray::bounding_sphere::BoundingSphere;
use crate::ray::counts::Counts;
use crate::ray::hit::Hit;
use crate::ray::mesh::triangle_hit;
use crate::ray::ray::Ray64;
use crate::ray::watertight::{intersect_sheared, TriangleHit, WatertightRay};
use crate::sample::Rng;
use glam::DVec3;
use serde::Serialize;

/// The eight faces of an octahedron over its vertices `±a, ±b, ±c` (stored `+a, −a, +b, −b,
/// +c, −c`), counter-clockwise from outside.
pub const FACES: [[usize; 3]; 8] = [
    [0, 2, 4],
    [2, 1, 4],
    [1, 3, 4],
    [3, 0, 4],
    [2, 0, 5],
    [1, 2, 5],
    [3, 1, 5],
    [0, 3, 5],
];

/// One object.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ts_rs::TS)]
pub struct Octahedron {
    pub center: [f64; 3],
    pub radius: f64,
    #[serde(skip)]
    #[ts(skip)]
    pub vertices: [DVec3; 6],
}

impl Octahedron {
    fn sphere(&self) -> BoundingSphere {
        BoundingSphere {
            center: DVec3::from_array(self.center),
            // The vertices are at distance `radius` (up to rounding, which this covers).
            radius: self.radius * (1.0 + 1e-12),
        }
    }

    /// The nearest face hit in `(t_min, t_max)`, with its index.
    fn faces(
        &self,
        w: &WatertightRay<DVec3>,
        t_min: f64,
        t_max: f64,
        counts: &mut Counts,
    ) -> Option<(usize, TriangleHit<f64>)> {
        let s = self.vertices.map(|v| w.shear(v));
        let mut best: Option<(usize, TriangleHit<f64>)> = None;
        for (f, [a, b, c]) in FACES.iter().enumerate() {
            let limit = best.map_or(t_max, |(_, h)| h.t);
            if let Some(h) = intersect_sheared(s[*a], s[*b], s[*c], t_min, limit) {
                best = Some((f, h));
            }
        }
        counts.triangle += FACES.len() as u64;
        best
    }
}

/// The scattered objects; object `i` keeps its index as its id whatever order a structure
/// puts them in.
#[derive(Debug, Clone, PartialEq)]
pub struct Objects {
    pub items: Vec<Octahedron>,
    ids: Vec<u32>,
}

fn unit(rng: &mut Rng) -> DVec3 {
    loop {
        let v = DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) * 2.0 - 1.0;
        let l = v.length_squared();
        if l > 1e-6 && l <= 1.0 {
            return v / l.sqrt();
        }
    }
}

impl Objects {
    /// `n` objects from `seed`: uniformly through the cube, or around a few cluster centres.
    pub fn random(n: usize, seed: u64, clustered: bool) -> Objects {
        let mut rng = Rng::new(seed);
        let radius = 0.5 / (n.max(1) as f64).cbrt();
        let centres: Vec<DVec3> = (0..4).map(|_| unit(&mut rng) * 0.6).collect();
        let items = (0..n)
            .map(|i| {
                let c = if clustered {
                    let spread = 0.25 * rng.next_f64().powi(2);
                    (centres[i % centres.len()] + unit(&mut rng) * spread)
                        .clamp(DVec3::splat(-1.0), DVec3::ONE)
                } else {
                    DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) * 2.0 - 1.0
                };
                let r = radius * if clustered { 0.5 } else { 1.0 };
                let a = unit(&mut rng);
                let b = a.any_orthonormal_vector();
                let b = (b + a.cross(b) * (rng.next_f64() * 2.0 - 1.0)).normalize();
                let cc = a.cross(b);
                let vertices = [
                    c + a * r,
                    c - a * r,
                    c + b * r,
                    c - b * r,
                    c + cc * r,
                    c - cc * r,
                ];
                Octahedron {
                    center: c.to_array(),
                    radius: vertices.iter().map(|v| v.distance(c)).fold(0.0, f64::max),
                    vertices,
                }
            })
            .collect();
        Objects {
            items,
            ids: (0..n as u32).collect(),
        }
    }

    pub fn triangles(&self) -> usize {
        self.items.len() * FACES.len()
    }

    /// Brute force without bounding volumes: every face of every object.
    pub fn every_face(&self, ray: &Ray64, counts: &mut Counts) -> Option<Hit> {
        let w = WatertightRay::new(ray);
        let mut best: Option<(usize, usize, TriangleHit<f64>)> = None;
        for (i, o) in self.items.iter().enumerate() {
            let limit = best.map_or(f64::INFINITY, |b| b.2.t);
            if let Some((f, h)) = o.faces(&w, 0.0, limit, counts) {
                best = Some((i, f, h));
            }
        }
        best.map(|(i, f, h)| self.face_hit(ray, i, f, &h))
    }

    /// Brute force with bounding volumes: each object's bounding sphere first.
    pub fn bounding_volumes(&self, ray: &Ray64, counts: &mut Counts) -> Option<Hit> {
        super::brute_force(self, ray, 0.0, f64::INFINITY, counts)
    }

    fn face_hit(&self, ray: &Ray64, i: usize, f: usize, h: &TriangleHit<f64>) -> Hit {
        let v = &self.items[i].vertices;
        let [a, b, c] = FACES[f];
        let mut hit = triangle_hit(ray, [v[a], v[b], v[c]], h, f as u32);
        hit.object = self.ids[i];
        hit
    }
}

impl Primitives for Objects {
    type Prepared = WatertightRay<DVec3>;

    fn len(&self) -> usize {
        self.items.len()
    }

    fn bounds(&self, k: usize) -> Aabb {
        Aabb::from_points(self.items[k].vertices)
    }

    fn prepare(&self, ray: &Ray64) -> WatertightRay<DVec3> {
        WatertightRay::new(ray)
    }

    /// The bounding sphere, then (if the ray meets it) the eight faces.
    fn test(
        &self,
        w: &WatertightRay<DVec3>,
        ray: &Ray64,
        k: usize,
        t_min: f64,
        t_max: f64,
        counts: &mut Counts,
    ) -> Option<Found> {
        let o = &self.items[k];
        counts.bounding_sphere += 1;
        if !o.sphere().hits(ray, t_min, t_max) {
            counts.saved_by_bounding_sphere += FACES.len() as u64;
            return None;
        }
        let (f, h) = o.faces(w, t_min, t_max, counts)?;
        Some(Found::Hit(self.face_hit(ray, k, f, &h)))
    }

    fn hit(&self, ray: &Ray64, _: usize, found: &Found) -> Hit {
        match found {
            Found::Hit(h) => *h,
            // Objects only report whole hits; this pairing does not occur.
            Found::Triangle(h) => Hit::new(ray, h.t, -ray.direction, 0, None),
        }
    }

    fn key(&self, k: usize) -> u64 {
        (self.ids[k] as u64) << 32
    }

    fn reorder(&mut self, order: &[u32]) {
        self.items = order.iter().map(|&i| self.items[i as usize]).collect();
        self.ids = order.iter().map(|&i| self.ids[i as usize]).collect();
    }
}
