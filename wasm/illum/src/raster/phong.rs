//! Phong shading's normal interpolation on one screen triangle (slides 30–34), in f64, recorded
//! for the `phong-normals` widget: along the edges by y,
//! `N = (y − y_2)/(y_1 − y_2) · N_1 + (y_1 − y)/(y_1 − y_2) · N_2`, then along each scanline by x
//! with the same weights as Gouraud's `I_p`; each pixel's normal before and after renormalisation
//! and the intensity the model gives with it.

use super::gouraud;
use super::scanline::{for_each_span, Crossing, Span};
use crate::error::Error;
use crate::scene::polygon::Illumination;
use crate::scene::{plan, Object};
use crate::shading::luminance;
use glam::{DVec2, DVec3};
use serde::{Deserialize, Serialize};

/// A vertex of the screen triangle with its normal `N_i` (any length; it is interpolated as
/// given, as the slide does, and only the pixel normals are renormalised).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ts_rs::TS)]
pub struct NormalVertex {
    pub x: f64,
    pub y: f64,
    pub n: [f64; 3],
}

/// One pixel: the interpolated normal, its length, the renormalised normal and the intensity.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, ts_rs::TS)]
pub struct NormalPixel {
    pub x: u32,
    pub xp: f64,
    /// `(x_5 − x_p)/(x_5 − x_4) · N_4 + (x_p − x_4)/(x_5 − x_4) · N_5`.
    pub n: [f64; 3],
    /// `|N|`: below 1 between unit vertex normals that differ, the reason for renormalising.
    pub length: f64,
    /// `N/|N|` (zero when `N` is zero: opposite normals that cancel).
    pub unit: [f64; 3],
    /// `|N/|N||`: 1 after renormalising, 0 where the normals cancelled.
    pub unit_length: f64,
    /// The model with `unit` (ambient only where `unit` is zero); for a coloured illumination
    /// its luminance.
    pub i: f64,
}

/// One scanline: the edge normals `N_4`, `N_5` at the crossings and the pixels.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, ts_rs::TS)]
pub struct NormalScanline {
    pub row: u32,
    pub ys: f64,
    pub x4: f64,
    pub x5: f64,
    /// Vertex indices of the edges crossed at points 4 and 5 (upper endpoint first).
    pub edge4: [usize; 2],
    pub edge5: [usize; 2],
    pub n4: [f64; 3],
    pub n5: [f64; 3],
    pub pixels: Vec<NormalPixel>,
}

fn along_edge(tri: &[NormalVertex; 3], c: &Crossing) -> DVec3 {
    c.w_upper * DVec3::from(tri[c.upper].n) + c.w_lower * DVec3::from(tri[c.lower].n)
}

/// Interpolates the vertex normals over the triangle scanline by scanline under the top-left
/// rule (the same pixels as [`gouraud::rasterize`]) and shades each pixel with `model`, seen
/// from far along +z (the screen's viewer) at surface point 0, which is exact for directional
/// lights. The model is evaluated in f64.
///
/// Degenerate input: a zero-area triangle gives no scanlines; normals that cancel give a zero
/// `unit` and the ambient intensity; the coordinate and screen limits and errors are those of
/// [`gouraud::validate`], and a non-finite or huge normal component (|n| > 10⁶) is an error.
pub fn rasterize_normals(
    tri: &[NormalVertex; 3],
    width: u32,
    height: u32,
    model: &Illumination,
) -> Result<Vec<NormalScanline>, Error> {
    let as_gouraud = tri.map(|v| gouraud::Vertex {
        x: v.x,
        y: v.y,
        i: 0.0,
    });
    gouraud::validate(&as_gouraud, width, height)?;
    for (k, v) in tri.iter().enumerate() {
        for (j, c) in v.n.iter().enumerate() {
            crate::error::check_range(&format!("tri[{k}].n[{j}]"), *c, -1e6, 1e6)?;
        }
    }
    crate::spec::Kind::check(&Illumination::spec(), "illumination", &to_value(model)?)?;
    // The model and its plan for the illumination's material, on a stand-in object.
    let scene = model.scene(crate::raster::Camera::default(), vec![stand_in()]);
    let plan = plan(&scene);
    let lighting = plan.lighting::<DVec3>(&scene);
    let material = scene.material_of(0).coefficients::<DVec3>();
    let eye = DVec3::new(0.0, 0.0, 1e6);
    let points = tri.map(|v| DVec2::new(v.x, v.y));
    let mut out = Vec::new();
    for_each_span(&points, width, height, |s: &Span| {
        let (n4, n5) = (along_edge(tri, &s.left), along_edge(tri, &s.right));
        let (x4, x5) = (s.left.x, s.right.x);
        let w = x5 - x4;
        let pixels = (s.x_begin..s.x_end)
            .map(|x| {
                let xp = x as f64 + 0.5;
                let (w4, w5) = if w > 0.0 {
                    ((x5 - xp) / w, (xp - x4) / w)
                } else {
                    (1.0, 0.0)
                };
                let n = w4 * n4 + w5 * n5;
                let unit = n.normalize_or_zero();
                NormalPixel {
                    x,
                    xp,
                    n: n.into(),
                    length: n.length(),
                    unit: unit.into(),
                    unit_length: unit.length(),
                    i: luminance(lighting.shade(&material, DVec3::ZERO, unit, eye).to_array()),
                }
            })
            .collect();
        out.push(NormalScanline {
            row: s.row,
            ys: s.ys,
            x4,
            x5,
            edge4: [s.left.upper, s.left.lower],
            edge5: [s.right.upper, s.right.lower],
            n4: n4.into(),
            n5: n5.into(),
            pixels,
        });
    });
    Ok(out)
}

fn to_value(m: &Illumination) -> Result<serde_json::Value, Error> {
    serde_json::to_value(m).map_err(|e| Error::Invalid(e.to_string()))
}

/// The object the trace's material is attached to (its geometry plays no part).
fn stand_in() -> Object {
    Object::Sphere {
        center: [0.0; 3],
        radius: 1.0,
        material: crate::scene::object::DEFAULT_MATERIAL.into(),
        tessellation: 3,
        normals: Default::default(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tri(n: [[f64; 3]; 3]) -> [NormalVertex; 3] {
        let p = [(1.5, 1.5), (20.5, 4.5), (6.5, 17.5)];
        std::array::from_fn(|k| NormalVertex {
            x: p[k].0,
            y: p[k].1,
            n: n[k],
        })
    }

    #[test]
    fn normals_are_the_linear_interpolant_renormalised() {
        let n = [[0.6, 0.0, 0.8], [-0.6, 0.0, 0.8], [0.0, 0.6, 0.8]];
        let t = tri(n);
        let lines = rasterize_normals(&t, 24, 20, &Illumination::default()).unwrap();
        assert!(!lines.is_empty());
        // Barycentric interpolation, computed independently.
        let area = (t[1].x - t[0].x) * (t[2].y - t[0].y) - (t[2].x - t[0].x) * (t[1].y - t[0].y);
        for s in &lines {
            for p in &s.pixels {
                let (x, y) = (p.xp, s.ys);
                let l0 = ((t[1].x - x) * (t[2].y - y) - (t[2].x - x) * (t[1].y - y)) / area;
                let l1 = ((t[2].x - x) * (t[0].y - y) - (t[0].x - x) * (t[2].y - y)) / area;
                let l2 = 1.0 - l0 - l1;
                let want = l0 * DVec3::from(n[0]) + l1 * DVec3::from(n[1]) + l2 * DVec3::from(n[2]);
                assert!((DVec3::from(p.n) - want).length() < 1e-12);
                assert!(p.length <= 1.0 + 1e-12);
                assert!((DVec3::from(p.unit).length() - 1.0).abs() < 1e-12);
                assert!(p.i.is_finite());
            }
        }
    }

    #[test]
    fn cancelling_normals_fall_back_to_ambient() {
        let t = tri([[0.0, 0.0, 1.0], [0.0, 0.0, -1.0], [0.0, 0.0, 0.0]]);
        let model = Illumination::default();
        let lines = rasterize_normals(&t, 24, 20, &model).unwrap();
        let ambient = model.material.ka.0[0] * model.ia.0[0];
        for p in lines.iter().flat_map(|s| &s.pixels) {
            assert!(p.i.is_finite());
            if p.length == 0.0 {
                assert_eq!(p.unit, [0.0; 3]);
                assert_eq!(p.i, ambient);
            }
        }
        let mut bad = t;
        bad[0].n[1] = f64::NAN;
        assert!(rasterize_normals(&bad, 24, 20, &model).is_err());
    }
}
