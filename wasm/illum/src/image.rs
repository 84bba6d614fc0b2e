//! An RGBA8 image: what every renderer hands to the CLI (as PNG) and to the browser (as pixels).

use crate::error::Error;

/// Largest accepted side of a rendered image.
pub const MAX_SIDE: u32 = 4096;

/// Checks image dimensions (1 ..= [`MAX_SIDE`] on each side), naming `width` or `height`.
pub fn check_size(width: u32, height: u32) -> Result<(), Error> {
    for (name, v) in [("width", width), ("height", height)] {
        if v == 0 || v > MAX_SIDE {
            return Err(Error::param(
                name,
                format!("must be an integer in [1, {MAX_SIDE}], got {v}"),
            ));
        }
    }
    Ok(())
}

/// A band of image rows `[begin, end)`: the chunk of a frame one request renders, so that a
/// frame can be shared by several workers and a newer request can preempt between bands.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize, ts_rs::TS)]
pub struct Rows {
    pub begin: u32,
    pub end: u32,
}

impl Rows {
    /// Every row of an image `height` rows high.
    pub fn all(height: u32) -> Rows {
        Rows {
            begin: 0,
            end: height,
        }
    }

    /// Checks `begin < end ≤ height`, naming `rows` otherwise.
    pub fn check(&self, height: u32) -> Result<(), Error> {
        if self.begin >= self.end || self.end > height {
            return Err(Error::param(
                "rows",
                format!(
                    "must be a band [begin, end) with begin < end ≤ {height}, got [{}, {})",
                    self.begin, self.end
                ),
            ));
        }
        Ok(())
    }

    pub fn len(&self) -> u32 {
        self.end.saturating_sub(self.begin)
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The band holds the image's first row: frame-wide work (per triangle, per vertex) is
    /// counted there only, so the counts of all bands add up to the frame's.
    pub fn is_first(&self) -> bool {
        self.begin == 0
    }

    pub fn range(&self) -> std::ops::Range<u32> {
        self.begin..self.end
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct RgbaImage {
    pub width: u32,
    pub height: u32,
    /// Row-major, top row first, 4 bytes per pixel.
    pub pixels: Vec<u8>,
}

impl RgbaImage {
    pub fn new(width: u32, height: u32) -> Self {
        RgbaImage {
            width,
            height,
            pixels: vec![0; width as usize * height as usize * 4],
        }
    }

    /// Writes a grey intensity (clamped to [0, 1], NaN treated as 0) with full opacity.
    pub fn set_grey(&mut self, x: u32, y: u32, intensity: f32) {
        let v = to_byte(intensity);
        let i = (y as usize * self.width as usize + x as usize) * 4;
        self.pixels[i..i + 4].copy_from_slice(&[v, v, v, 255]);
    }

    /// Writes an RGB colour (each channel clamped to [0, 1]) with full opacity.
    pub fn set_rgb(&mut self, x: u32, y: u32, rgb: [f32; 3]) {
        let i = (y as usize * self.width as usize + x as usize) * 4;
        self.pixels[i..i + 4].copy_from_slice(&[
            to_byte(rgb[0]),
            to_byte(rgb[1]),
            to_byte(rgb[2]),
            255,
        ]);
    }
}

/// Maps [0, 1] to [0, 255] with rounding; values outside are clamped and NaN becomes 0.
pub fn to_byte(v: f32) -> u8 {
    if v.is_nan() {
        return 0;
    }
    (v.clamp(0.0, 1.0) * 255.0 + 0.5) as u8
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bytes_are_clamped_and_finite() {
        assert_eq!(to_byte(f32::NAN), 0);
        assert_eq!(to_byte(-1.0), 0);
        assert_eq!(to_byte(2.0), 255);
        assert_eq!(to_byte(0.5), 128);
        assert_eq!(to_byte(f32::INFINITY), 255);
    }
}
