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
#[inline]
pub fn to_byte(v: f32) -> u8 {
    // Comparisons, not `clamp` (which keeps a NaN) nor `max`/`min`: in wasm those are calls to
    // `fmaxf`/`fminf` (Rust's NaN rules are not the instruction's), six per pixel. A NaN fails
    // `v > 0` and becomes 0.
    let c = if v > 0.0 {
        if v < 1.0 {
            v
        } else {
            1.0
        }
    } else {
        0.0
    };
    let x = c * 255.0 + 0.5;
    // SAFETY: `x` lies in [0.5, 255.5] (`c` in [0, 1]), and `x < 255` picks 255 for the top of
    // the range, so the truncation to u8 is exact. (The checked `as` cast costs as much again as
    // the rest of the conversion, and every renderer converts every channel of every frame.)
    unsafe { (if x < 255.0 { x } else { 255.0 }).to_int_unchecked::<u8>() }
}

/// How intensities above 1 are shown: clamped (the default: over-exposed pixels saturate), or
/// mapped by Reinhard's `c/(1 + c)` per channel, which keeps every intensity distinguishable.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize, ts_rs::TS,
)]
#[serde(rename_all = "snake_case")]
pub enum Tone {
    #[default]
    Clamp,
    Reinhard,
}

/// [`from_rgb`] with a tone mapping; also returns how many pixels had a channel above 1 (the
/// pixels clamping clips).
pub fn from_rgb_tone<T: AsRef<[f32; 3]>>(
    width: u32,
    height: u32,
    values: &[T],
    tone: Tone,
) -> (RgbaImage, u64) {
    let clipped = values
        .iter()
        .filter(|v| v.as_ref().iter().any(|&c| c > 1.0))
        .count() as u64;
    let img = match tone {
        Tone::Clamp => from_rgb(width, height, values),
        Tone::Reinhard => {
            let mapped: Vec<glam::Vec3> = values
                .iter()
                .map(|v| {
                    glam::Vec3::from(
                        v.as_ref()
                            .map(|c| if c > 0.0 { c / (1.0 + c) } else { 0.0 }),
                    )
                })
                .collect();
            from_rgb(width, height, &mapped)
        }
    };
    (img, clipped)
}

/// Row-major RGB values (each channel clamped to [0, 1]) as opaque pixels of a `width × height`
/// image; missing values stay black. The per-frame conversion of every renderer, so it runs over
/// the pixels in one pass.
pub fn from_rgb<T: AsRef<[f32; 3]>>(width: u32, height: u32, values: &[T]) -> RgbaImage {
    let mut img = RgbaImage::new(width, height);
    let n = values.len().min(img.pixels.len() / 4);
    let mut pixels = img.pixels[..n * 4].chunks_exact_mut(16);
    let mut groups = values[..n].chunks_exact(4);
    for (px, v) in (&mut pixels).zip(&mut groups) {
        // Most of a frame is often background, black (+0.0 in every channel): four such pixels
        // are found by one test of their bits and written as one store.
        let bits = v.iter().fold(0u32, |a, t| {
            let t = t.as_ref();
            a | t[0].to_bits() | t[1].to_bits() | t[2].to_bits()
        });
        if bits == 0 {
            px.copy_from_slice(&[0, 0, 0, 255, 0, 0, 0, 255, 0, 0, 0, 255, 0, 0, 0, 255]);
        } else {
            for (p, t) in px.chunks_exact_mut(4).zip(v) {
                p.copy_from_slice(&rgba(t.as_ref()));
            }
        }
    }
    for (p, t) in pixels
        .into_remainder()
        .chunks_exact_mut(4)
        .zip(groups.remainder())
    {
        p.copy_from_slice(&rgba(t.as_ref()));
    }
    for px in img.pixels[n * 4..].chunks_exact_mut(4) {
        px[3] = 255;
    }
    img
}

/// One opaque pixel of a clamped RGB value.
#[inline]
fn rgba(v: &[f32; 3]) -> [u8; 4] {
    [to_byte(v[0]), to_byte(v[1]), to_byte(v[2]), 255]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conversion_matches_a_pixel_by_pixel_one_for_any_mix_of_background() {
        // Runs of black (+0.0) of every length and phase against the groups of four, with -0.0,
        // NaN, negative, above-1 and ordinary values between them, and a remainder.
        let odd = [-0.0, f32::NAN, -0.3, 1.7, 0.25, 0.999, 1e-9];
        let mut values = Vec::new();
        let mut r = 12345u32;
        for k in 0..203 {
            r = r.wrapping_mul(1664525).wrapping_add(1013904223);
            let v = if r >> 29 < 5 {
                [0.0; 3]
            } else {
                [
                    odd[k % odd.len()],
                    (r >> 8) as f32 / 16777216.0,
                    odd[(k + 3) % odd.len()],
                ]
            };
            values.push(glam::Vec3::from(v));
        }
        let by_hand = |c: f32| -> u8 {
            if c.is_nan() {
                0
            } else {
                (c.clamp(0.0, 1.0) * 255.0 + 0.5).floor() as u8
            }
        };
        for len in [0, 1, 3, 4, 5, 8, 101, 203] {
            let img = from_rgb(210, 1, &values[..len]);
            for (i, px) in img.pixels.chunks_exact(4).enumerate() {
                let want = values
                    .get(i)
                    .filter(|_| i < len)
                    .map_or([0, 0, 0, 255], |v| {
                        [by_hand(v[0]), by_hand(v[1]), by_hand(v[2]), 255]
                    });
                assert_eq!(px, want, "pixel {i} of {len}");
            }
        }
    }

    #[test]
    fn tone_mapping_counts_the_clipped_pixels() {
        let v = [
            glam::Vec3::new(0.5, 0.5, 0.5),
            glam::Vec3::new(2.0, 0.1, 0.1),
            glam::Vec3::new(1.0, 1.0, 1.0),
        ];
        let (img, clipped) = from_rgb_tone(3, 1, &v, Tone::Clamp);
        assert_eq!(clipped, 1);
        assert_eq!(&img.pixels[4..8], &[255, 26, 26, 255]);
        let (img, _) = from_rgb_tone(3, 1, &v, Tone::Reinhard);
        // 2/(1 + 2) = 2/3 → 170; 1/(1 + 1) = 1/2 → 128.
        assert_eq!(&img.pixels[4..7], &[170, 23, 23]);
        assert_eq!(img.pixels[8], 128);
    }

    #[test]
    fn bytes_are_clamped_and_finite() {
        assert_eq!(to_byte(f32::NAN), 0);
        assert_eq!(to_byte(-1.0), 0);
        assert_eq!(to_byte(2.0), 255);
        assert_eq!(to_byte(0.5), 128);
        assert_eq!(to_byte(f32::INFINITY), 255);
        assert_eq!(to_byte(f32::NEG_INFINITY), 0);
        assert_eq!(to_byte(0.998), 254);
        let img = from_rgb(
            2,
            2,
            &[
                glam::Vec3::new(1.0, 0.5, f32::NAN),
                glam::Vec3::new(-1.0, 2.0, 0.25),
            ],
        );
        assert_eq!(
            img.pixels,
            [255, 128, 0, 255, 0, 255, 64, 255, 0, 0, 0, 255, 0, 0, 0, 255]
        );
    }
}
