//! Comparing a rendered frame with a reference frame of the same mesh: the difference image,
//! and the one RMSE definition every widget and experiment uses — over the pixels the method
//! covers, every colour channel counted.

use super::Metric;
use crate::image::RgbaImage;
use crate::raster::Frame;
use glam::Vec3;

/// A method's frame next to the reference of the same mesh (same coverage, so the difference is
/// the shading error alone).
#[derive(Debug, Clone, PartialEq)]
pub struct Comparison {
    pub frame: Frame,
    pub reference: Frame,
    /// `frame − reference` per pixel, 0 where nothing was drawn.
    pub difference: Vec<Vec3>,
    /// See [`covered_rmse`].
    pub rmse: f64,
    pub covered_pixels: u64,
}

/// The channel differences `frame − reference` of the pixels `frame` covers, in order: what the
/// RMSE of a shading method is taken over. Frames of different sizes compare as far as the
/// shorter one reaches.
pub fn covered_differences(frame: &Frame, reference: &Frame) -> Vec<f64> {
    frame
        .intensities
        .iter()
        .zip(&reference.intensities)
        .zip(&frame.covered)
        .filter(|(_, &c)| c)
        .flat_map(|((a, r), _)| (*a - *r).to_array().map(f64::from))
        .collect()
}

/// The RMSE of a method's frame against its reference: over the covered pixels, all three
/// channels (for a grey image the same as over the intensities); 0 when nothing is covered.
pub fn covered_rmse(frame: &Frame, reference: &Frame) -> f64 {
    let d = covered_differences(frame, reference);
    if d.is_empty() {
        0.0
    } else {
        Metric::Rmse.error(&d, &vec![0.0; d.len()])
    }
}

/// Compares a method's frame with a reference frame of the same mesh and size (a caller showing
/// several methods renders the reference once).
pub fn compare_frames(frame: Frame, reference: Frame) -> Comparison {
    let difference: Vec<Vec3> = frame
        .intensities
        .iter()
        .zip(&reference.intensities)
        .map(|(a, r)| *a - *r)
        .collect();
    Comparison {
        covered_pixels: frame.covered.iter().filter(|&&c| c).count() as u64,
        rmse: covered_rmse(&frame, &reference),
        frame,
        reference,
        difference,
    }
}

impl Comparison {
    /// The difference as a picture: black where equal, red where the method is brighter, blue
    /// where it is darker (the mean over the channels); `gain` scales the difference before
    /// clamping (e.g. 4 shows 0.25 as full colour). A non-finite or negative gain is treated as 1.
    pub fn difference_image(&self, gain: f32) -> RgbaImage {
        let gain = if gain.is_finite() && gain >= 0.0 {
            gain
        } else {
            1.0
        };
        let (w, h) = (self.frame.width, self.frame.rows.len());
        let mut img = RgbaImage::new(w, h);
        for (k, d) in self.difference.iter().enumerate() {
            let v = d.element_sum() / 3.0 * gain;
            img.set_rgb(k as u32 % w, k as u32 / w, [v.max(0.0), 0.0, (-v).max(0.0)]);
        }
        img
    }
}
