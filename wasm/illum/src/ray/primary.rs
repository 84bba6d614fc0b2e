//! Primary rays (slide "Ray-Surface Intersection"): from the eye `P_prp` through a point `P_pix`
//! of the pixel, `u = (P_pix − P_prp)/|P_pix − P_prp|` — through the pixel centre, or through
//! `n × n` points per pixel for supersampling: the centres of an `n × n` grid of cells
//! (regular) or one random point in each cell (jittered, stratified).
//!
//! The view is the rasterizer's ([`crate::raster::Camera::projection`]): pixel `(x, y)` (y down)
//! has its centre at `(x + ½, y + ½)`, the vertical field of view spans the height, so a ray
//! traced image and a rasterized one of the same scene line up pixel for pixel.

use super::ray::Ray64;
use crate::raster::Camera;
use crate::sample::Rng;
use glam::DVec3;
use serde::{Deserialize, Serialize};

/// Where the samples of a supersampled pixel lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, ts_rs::TS)]
#[serde(rename_all = "snake_case")]
pub enum Supersampling {
    /// The centres of the `n × n` cells: aliasing in a regular pattern.
    Regular,
    /// One random point in each cell: noise instead of aliasing.
    #[default]
    Jittered,
}

/// The camera prepared for one screen.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Eye {
    pub position: DVec3,
    right: DVec3,
    up: DVec3,
    forward: DVec3,
    /// Half the screen's extent at distance 1: `(aspect·tan(fov/2), tan(fov/2))`.
    half: (f64, f64),
    width: f64,
    height: f64,
}

impl Eye {
    pub fn new(camera: &Camera, width: u32, height: u32) -> Eye {
        let (position, right, up, forward) = camera.frame();
        let t = camera.tan_half_fov();
        let (w, h) = (width.max(1) as f64, height.max(1) as f64);
        Eye {
            position,
            right,
            up,
            forward,
            half: (t * w / h, t),
            width: w,
            height: h,
        }
    }

    /// The ray through the screen point `(sx, sy)` in pixels (y down), unit direction.
    pub fn ray(&self, sx: f64, sy: f64) -> Ray64 {
        let a = (2.0 * sx / self.width - 1.0) * self.half.0;
        let b = (1.0 - 2.0 * sy / self.height) * self.half.1;
        let u = (self.forward + self.right * a + self.up * b).normalize();
        Ray64 {
            origin: self.position,
            direction: u,
        }
    }

    /// The ray through the centre of pixel `(x, y)`.
    pub fn through_centre(&self, x: u32, y: u32) -> Ray64 {
        self.ray(x as f64 + 0.5, y as f64 + 0.5)
    }
}

/// Sample `k` (`0 ≤ k < n²`) of pixel `(x, y)` in screen coordinates; `rng` jitters.
pub fn sample_point(
    x: u32,
    y: u32,
    k: u32,
    n: u32,
    how: Supersampling,
    rng: &mut Rng,
) -> (f64, f64) {
    let n = n.max(1);
    let (i, j) = (k % n, k / n);
    let (dx, dy) = match how {
        Supersampling::Regular => (0.5, 0.5),
        Supersampling::Jittered => (rng.next_f64(), rng.next_f64()),
    };
    (
        x as f64 + (i as f64 + dx) / n as f64,
        y as f64 + (j as f64 + dy) / n as f64,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_centre_ray_looks_at_the_target_and_corners_span_the_fov() {
        let cam = Camera {
            position: [0.0, -5.0, 0.0],
            look_at: [0.0, 0.0, 0.0],
            up: [0.0, 0.0, 1.0],
            fov_deg: 90.0,
            near: 0.01,
        };
        let eye = Eye::new(&cam, 200, 100);
        let c = eye.ray(100.0, 50.0);
        assert!((c.direction - DVec3::Y).length() < 1e-15);
        // Top edge: 45° up; right edge: atan(2) to the right (aspect 2).
        let top = eye.ray(100.0, 0.0).direction;
        assert!((top.z - 45f64.to_radians().sin()).abs() < 1e-15 && top.x.abs() < 1e-15);
        let right = eye.ray(200.0, 50.0).direction;
        assert!((right.x / right.y - 2.0).abs() < 1e-14);
        // The rasterizer's projection puts the ray's points at the same pixel.
        let proj = cam.projection(200, 100);
        let r = eye.through_centre(37, 81);
        let (sx, sy, _) = proj.to_screen(proj.to_view(r.at(3.0).as_vec3()));
        assert!(
            (sx - 37.5).abs() < 1e-3 && (sy - 81.5).abs() < 1e-3,
            "{sx} {sy}"
        );
    }

    #[test]
    fn samples_stay_in_their_cells() {
        let mut rng = Rng::new(2);
        for k in 0..9 {
            let (sx, sy) = sample_point(4, 7, k, 3, Supersampling::Jittered, &mut rng);
            assert_eq!(
                (((sx - 4.0) * 3.0) as u32, ((sy - 7.0) * 3.0) as u32),
                (k % 3, k / 3)
            );
            let (rx, ry) = sample_point(4, 7, k, 3, Supersampling::Regular, &mut rng);
            let want = (
                4.0 + ((k % 3) as f64 + 0.5) / 3.0,
                7.0 + ((k / 3) as f64 + 0.5) / 3.0,
            );
            assert!((rx - want.0).abs() < 1e-15 && (ry - want.1).abs() < 1e-15);
        }
        assert_eq!(
            sample_point(0, 0, 0, 1, Supersampling::Regular, &mut rng),
            (0.5, 0.5)
        );
    }
}
