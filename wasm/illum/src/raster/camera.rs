//! The pinhole camera and its perspective projection onto the screen.

use crate::error::Error;
use crate::spec::{field, number, object, point, Kind};
use glam::{DVec3, Mat4, Vec3};
use serde::{Deserialize, Serialize};

/// Largest accepted |coordinate| of the camera.
pub const MAX_COORDINATE: f64 = 1e6;
/// The smallest and largest accepted near-plane distance.
pub const NEAR_RANGE: (f64, f64) = (1e-6, 1e3);

/// A perspective camera. The view looks from `position` towards `look_at`, `up` tilts it, and
/// `fov_deg` is the vertical field of view. Geometry closer than `near` (along the view
/// direction) is clipped away.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ts_rs::TS)]
#[serde(default, deny_unknown_fields)]
pub struct Camera {
    pub position: [f64; 3],
    pub look_at: [f64; 3],
    pub up: [f64; 3],
    pub fov_deg: f64,
    pub near: f64,
}

impl Default for Camera {
    fn default() -> Self {
        Camera {
            position: [0.5, -9.5, 4.5],
            look_at: [0.2, 0.0, 1.35],
            up: [0.0, 0.0, 1.0],
            fov_deg: 40.0,
            near: 0.01,
        }
    }
}

/// The camera prepared for one screen: the world-to-view matrix (camera at the origin looking
/// down −z, y up) and the scale factors of the projection.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Projection {
    pub view: Mat4,
    pub near: f32,
    /// `cot(fov/2)`: view-space slope 1 maps to the top of the screen.
    pub focal: f32,
    pub width: u32,
    pub height: u32,
}

impl Camera {
    /// The spec of the camera's JSON form: finite coordinates, `fov_deg` in [1, 170], `near` in
    /// [10⁻⁶, 10³].
    pub fn spec() -> Kind {
        object(vec![
            field("position", point(MAX_COORDINATE)),
            field("look_at", point(MAX_COORDINATE)),
            field("up", point(MAX_COORDINATE)),
            field("fov_deg", number(1.0, 170.0)),
            field("near", number(NEAR_RANGE.0, NEAR_RANGE.1)),
        ])
    }

    /// The rule beyond the ranges: the camera must look somewhere (`look_at ≠ position`).
    pub fn check(&self) -> Result<(), Error> {
        if self.position == self.look_at {
            return Err(Error::param(
                "camera.look_at",
                "must differ from camera.position",
            ));
        }
        Ok(())
    }

    /// Checks every field (the spec's ranges and [`Camera::check`]), naming the first one out of
    /// range.
    pub fn validate(&self) -> Result<(), Error> {
        let value = serde_json::to_value(self).map_err(|e| Error::Invalid(e.to_string()))?;
        Self::spec().check("camera", &value)?;
        self.check()
    }

    /// The view matrix and projection for a `width × height` screen. Degenerate cameras still
    /// give a usable view: when `look_at = position` the camera looks along −y; when `up` is zero
    /// or parallel to the view direction another axis (z, then y) is used as up; `fov_deg` is
    /// clamped to [1, 170] and `near` to at least 10⁻⁶.
    pub fn projection(&self, width: u32, height: u32) -> Projection {
        let (eye, forward, up) = self.eye_forward_up();
        let view = glam::DMat4::look_to_rh(eye, forward, up).as_mat4();
        Projection {
            view,
            near: self.near.max(NEAR_RANGE.0) as f32,
            focal: (1.0 / self.tan_half_fov()) as f32,
            width,
            height,
        }
    }

    /// The eye, the unit view direction and an up vector not parallel to it, with the
    /// degenerate cases of [`Camera::projection`].
    fn eye_forward_up(&self) -> (DVec3, DVec3, DVec3) {
        let eye = DVec3::from(self.position);
        let target = DVec3::from(self.look_at);
        let forward = (target - eye).try_normalize().unwrap_or(DVec3::NEG_Y);
        let up = [DVec3::from(self.up), DVec3::Z, DVec3::Y]
            .into_iter()
            .find(|u| u.cross(forward).length() > 1e-9 * u.length())
            .unwrap_or(DVec3::X);
        (eye, forward, up)
    }

    /// `tan(fov/2)` of the vertical field of view, clamped to [1°, 170°] as the projection does.
    pub fn tan_half_fov(&self) -> f64 {
        (self.fov_deg.clamp(1.0, 170.0).to_radians() / 2.0).tan()
    }

    /// The camera's orthonormal frame in f64 — the same view as [`Camera::projection`], for ray
    /// tracers: `(eye, right, up, forward)`.
    pub fn frame(&self) -> (DVec3, DVec3, DVec3, DVec3) {
        let (eye, forward, up) = self.eye_forward_up();
        let right = forward.cross(up).normalize();
        (eye, right, right.cross(forward), forward)
    }

    /// The camera position as a vector.
    pub fn eye(&self) -> Vec3 {
        DVec3::from(self.position).as_vec3()
    }
}

impl Projection {
    /// World point to view space.
    pub fn to_view(&self, p: Vec3) -> Vec3 {
        self.view.transform_point3(p)
    }

    /// A view-space point in front of the near plane (`z ≤ −near`) to screen coordinates `(x, y)`
    /// in pixels (y down, pixel centres at `+½`) and its depth value `1/(−z)`, which is linear in
    /// screen space (so it may be interpolated along edges and scanlines like any attribute) and
    /// larger for nearer points. Points behind the near plane must be clipped first; for them the
    /// result is still finite but meaningless.
    pub fn to_screen(&self, v: Vec3) -> (f64, f64, f32) {
        let depth = (-v.z).max(self.near);
        let (w, h) = (self.width as f64, self.height as f64);
        let aspect = w / h;
        let sx = (v.x as f64 * self.focal as f64) / (depth as f64 * aspect);
        let sy = (v.y as f64 * self.focal as f64) / depth as f64;
        ((1.0 + sx) * 0.5 * w, (1.0 - sy) * 0.5 * h, 1.0 / depth)
    }
}
