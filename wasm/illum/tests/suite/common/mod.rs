//! Helpers shared by the integration tests: one mesh under one material, drawn by the renderer.

#![allow(dead_code)]

use glam::Vec3;
use illum::error::Error;
use illum::geometry::Mesh;
use illum::image::Rows;
use illum::raster::{Camera, Frame, Options, Renderer, Shading};
use illum::shading::{Coefficients, Lighting};

/// One material under some lights, as the renderer takes them.
pub struct Model {
    pub lighting: Lighting<Vec3>,
    pub material: Coefficients<Vec3>,
}

impl Model {
    /// The model's (grey) intensity at one point.
    pub fn intensity(&self, p: Vec3, n: Vec3, eye: Vec3) -> f32 {
        self.lighting.shade(&self.material, p, n, eye).x
    }
}

/// One mesh drawn by the renderer into a fresh full-screen frame.
pub fn render(
    mesh: &Mesh,
    cam: &Camera,
    model: &Model,
    s: Shading,
    opts: &Options,
    w: u32,
    h: u32,
) -> Result<Frame, Error> {
    let mut r = Renderer::new(w, h, Rows::all(h))?;
    let stats = r.draw(mesh, &model.material, cam, &model.lighting, s, opts)?;
    Ok(Frame {
        width: w,
        height: h,
        rows: Rows::all(h),
        covered: (0..(w * h) as usize).map(|k| r.is_covered(k)).collect(),
        intensities: r.intensities().to_vec(),
        stats,
        skipped: Vec::new(),
    })
}

/// The grey intensity of pixel `k` (asserting that the channels agree).
pub fn grey(f: &Frame, k: usize) -> f32 {
    let c = f.intensities[k];
    assert!(c.x == c.y && c.y == c.z, "pixel {k} is not grey: {c}");
    c.x
}
