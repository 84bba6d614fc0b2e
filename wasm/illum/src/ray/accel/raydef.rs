//! The benchmark of the acceleration structures: the Stanford bunny (`data/bunny.json`, 3,674
//! triangles) under the 512 × 512 primary rays defined exactly in `data/raydef.json`, so that our
//! ray casting, three-mesh-bvh's and Embree's run on identical rays (110,668 of them hit).
//!
//! The directions follow the definition's float64 formula operation by operation (a vector is
//! normalised by dividing each component by `√(x² + y² + z²)`), so they are the same doubles
//! in every implementation that follows it.

use crate::error::Error;
use crate::ray::mesh::TriangleMesh;
use crate::ray::ray::Ray64;
use glam::DVec3;
use serde::Deserialize;
use std::sync::OnceLock;

const BUNNY: &str = include_str!("../../../data/bunny.json");
const RAYDEF: &str = include_str!("../../../data/raydef.json");

/// The rays of the definition hit the bunny this often (its README's count).
pub const BUNNY_HITS: usize = 110_668;

#[derive(Deserialize)]
struct BunnyData {
    positions: Vec<f64>,
    indices: Vec<u32>,
}

#[derive(Deserialize)]
struct CameraDef {
    position: [f64; 3],
    target: [f64; 3],
    up: [f64; 3],
    vfov_deg: f64,
}

#[derive(Deserialize)]
struct RayDefData {
    width: u32,
    height: u32,
    camera: CameraDef,
}

/// The pinhole camera of the definition.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RayDef {
    pub width: u32,
    pub height: u32,
    pub position: [f64; 3],
    pub target: [f64; 3],
    pub up: [f64; 3],
    pub vfov_deg: f64,
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn normalize(a: [f64; 3]) -> [f64; 3] {
    let l = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
    [a[0] / l, a[1] / l, a[2] / l]
}

impl RayDef {
    /// The definition embedded from `data/raydef.json`.
    pub fn get() -> &'static RayDef {
        static DEF: OnceLock<RayDef> = OnceLock::new();
        DEF.get_or_init(|| {
            let d: RayDefData = serde_json::from_str(RAYDEF).expect("data/raydef.json parses");
            RayDef {
                width: d.width,
                height: d.height,
                position: d.camera.position,
                target: d.camera.target,
                up: d.camera.up,
                vfov_deg: d.camera.vfov_deg,
            }
        })
    }

    /// The camera's frame for a `width × height` screen (the definition's is 512 × 512; other
    /// sizes follow the same formula): what every ray shares, computed once.
    pub fn screen(&self, width: u32, height: u32) -> PrimaryRays {
        let f = normalize(sub(self.target, self.position));
        let r = normalize(cross(f, self.up));
        PrimaryRays {
            position: self.position,
            f,
            r,
            u: cross(r, f),
            t: (self.vfov_deg.to_radians() / 2.0).tan(),
            w: width as f64,
            h: height as f64,
        }
    }

    /// Every ray of rows `rows` of a `width × height` screen, in the definition's order
    /// (`k = row·width + col`).
    pub fn rays(&self, width: u32, height: u32, rows: std::ops::Range<u32>) -> Vec<Ray64> {
        let s = self.screen(width, height);
        rows.flat_map(|row| (0..width).map(move |col| (col, row)))
            .map(|(col, row)| s.ray(col, row))
            .collect()
    }

    /// The definition's own 262,144 rays.
    pub fn all_rays(&self) -> Vec<Ray64> {
        self.rays(self.width, self.height, 0..self.height)
    }
}

/// The definition's camera frame on one screen: `f` forward, `r` right, `u` up, `t =
/// tan(vfov/2)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PrimaryRays {
    position: [f64; 3],
    f: [f64; 3],
    r: [f64; 3],
    u: [f64; 3],
    t: f64,
    w: f64,
    h: f64,
}

impl PrimaryRays {
    /// The ray through pixel `(col, row)`, row 0 at the top.
    pub fn ray(&self, col: u32, row: u32) -> Ray64 {
        self.ray_at(self.sx(col), self.sy(row))
    }

    /// The screen offset `s_x` of column `col` (a column's rays share it: a caller casting
    /// many rows works it out once per column).
    pub fn sx(&self, col: u32) -> f64 {
        let (w, h, t) = (self.w, self.h, self.t);
        (2.0 * (col as f64 + 0.5) / w - 1.0) * t * (w / h)
    }

    /// The screen offset `s_y` of row `row`.
    pub fn sy(&self, row: u32) -> f64 {
        (1.0 - 2.0 * (row as f64 + 0.5) / self.h) * self.t
    }

    /// The ray at screen offsets `(s_x, s_y)`: `normalize(f + s_x·r + s_y·u)`.
    pub fn ray_at(&self, sx: f64, sy: f64) -> Ray64 {
        let d = normalize([0, 1, 2].map(|i| self.f[i] + sx * self.r[i] + sy * self.u[i]));
        Ray64 {
            origin: DVec3::from_array(self.position),
            direction: DVec3::from_array(d),
        }
    }
}

/// The bunny's flat positions (read as float32, as the definition prescribes) and indices.
pub fn bunny_flat() -> (Vec<f64>, Vec<u32>) {
    let b: BunnyData = serde_json::from_str(BUNNY).expect("data/bunny.json parses");
    let positions = b.positions.iter().map(|&x| x as f32 as f64).collect();
    (positions, b.indices)
}

/// The bunny as a watertight mesh.
pub fn bunny() -> Result<TriangleMesh, Error> {
    let (p, i) = bunny_flat();
    TriangleMesh::from_flat(&p, &i)
}
