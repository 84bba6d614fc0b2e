//! Raster textures from image files: PNG, JPEG and Radiance HDR, decoded under explicit limits.
//!
//! A file comes from a user (an upload in the browser, a path on the command line), so nothing
//! in it is trusted: the header is read first, its dimensions and the bytes the decoded pixels
//! would take are checked against [`DecodeLimits`], and only then are the pixels decoded (with
//! the same limits handed to the decoder, which enforces them on its own allocations too). A
//! header that claims 50,000 × 50,000 pixels is refused before anything of that size exists; a
//! truncated or malformed file is refused by the decoder. Every refusal is one line.
//!
//! Texel values are the file's stored values scaled to [0, 1] (8 and 16 bit) — no transfer
//! function is undone — or, for Radiance HDR, its linear radiances (non-negative, unbounded).

use super::texels::{Texture, MAX_TEXTURE_SIDE};
use crate::error::Error;
use ::image::{DynamicImage, ImageBuffer, ImageDecoder, ImageFormat, ImageReader, Pixel};
use glam::Vec3;
use serde::Serialize;
use std::io::Cursor;

/// The limits a decode runs under.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct DecodeLimits {
    /// Largest accepted width and height.
    pub max_side: u32,
    /// Largest number of bytes the decoded pixels may take in the file's own pixel format.
    pub max_bytes: u64,
}

impl Default for DecodeLimits {
    /// 8192 × 8192 pixels (the largest texture) and 512 MiB (an 8k RGBA8 image fits; an 8k
    /// floating-point HDR image, 768 MiB, does not).
    fn default() -> Self {
        DecodeLimits {
            max_side: MAX_TEXTURE_SIDE,
            max_bytes: 512 << 20,
        }
    }
}

/// The file formats accepted.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum FileFormat {
    Png,
    Jpeg,
    Hdr,
}

/// A decoded image: its colour texels, and its opacity when the file has an alpha channel.
#[derive(Debug, Clone, PartialEq)]
pub struct Decoded {
    pub format: FileFormat,
    pub rgb: Texture<Vec3>,
    pub alpha: Option<Texture<f32>>,
}

/// Decodes a PNG, JPEG or Radiance HDR file under the default limits.
pub fn decode(bytes: &[u8]) -> Result<Decoded, Error> {
    decode_with_limits(bytes, &DecodeLimits::default())
}

/// Decodes a file and keeps its luminance in [0, 1] (see [`Texture::luminance`]).
pub fn decode_luminance(bytes: &[u8]) -> Result<Texture<f32>, Error> {
    Ok(decode(bytes)?.rgb.luminance())
}

/// Decodes `bytes` under `limits`. Errors (each one line, starting with `image: `): an empty or
/// unrecognised file, a format other than PNG/JPEG/HDR, a header whose dimensions or pixel
/// bytes exceed the limits, a truncated or malformed file (a JPEG without its end marker counts
/// as truncated).
pub fn decode_with_limits(bytes: &[u8], limits: &DecodeLimits) -> Result<Decoded, Error> {
    if bytes.is_empty() {
        return Err(fail("the file is empty"));
    }
    let reader = ImageReader::new(Cursor::new(bytes))
        .with_guessed_format()
        .map_err(|e| fail(&e.to_string()))?;
    let format = match reader.format() {
        Some(ImageFormat::Png) => FileFormat::Png,
        Some(ImageFormat::Jpeg) => FileFormat::Jpeg,
        Some(ImageFormat::Hdr) => FileFormat::Hdr,
        Some(other) => {
            return Err(fail(&format!(
                "{other:?} files are not supported (PNG, JPEG or Radiance HDR)"
            )))
        }
        None => {
            return Err(fail(
                "not a PNG, JPEG or Radiance HDR file (unrecognised header)",
            ))
        }
    };
    if format == FileFormat::Jpeg && !jpeg_has_end_marker(bytes) {
        // The JPEG decoder fills a file cut short with grey and reports success; a texture that
        // is half grey is worse than a refusal.
        return Err(fail(
            "the JPEG file is truncated (no end-of-image marker after its last scan)",
        ));
    }
    let mut image_limits = ::image::Limits::default();
    image_limits.max_image_width = Some(limits.max_side);
    image_limits.max_image_height = Some(limits.max_side);
    image_limits.max_alloc = Some(limits.max_bytes);
    let mut reader = reader;
    reader.limits(image_limits);
    // Reads the header only; the decoder checks the dimensions against the limits here.
    let decoder = reader
        .into_decoder()
        .map_err(|e| header_error(&e, limits))?;
    let (w, h) = decoder.dimensions();
    if w == 0 || h == 0 || w > limits.max_side || h > limits.max_side {
        return Err(fail(&format!(
            "the header claims {w} × {h} pixels; accepted are 1 to {m} × 1 to {m}",
            m = limits.max_side
        )));
    }
    let bytes_needed = decoder.total_bytes();
    if bytes_needed > limits.max_bytes {
        return Err(fail(&format!(
            "the header claims {w} × {h} pixels, {} MiB decoded; the limit is {} MiB",
            bytes_needed >> 20,
            limits.max_bytes >> 20
        )));
    }
    let img = DynamicImage::from_decoder(decoder).map_err(|e| fail(&e.to_string()))?;
    let (rgb, alpha) = match &img {
        DynamicImage::ImageLuma8(b) => convert(b, 1.0 / 255.0),
        DynamicImage::ImageLumaA8(b) => convert(b, 1.0 / 255.0),
        DynamicImage::ImageRgb8(b) => convert(b, 1.0 / 255.0),
        DynamicImage::ImageRgba8(b) => convert(b, 1.0 / 255.0),
        DynamicImage::ImageLuma16(b) => convert(b, 1.0 / 65535.0),
        DynamicImage::ImageLumaA16(b) => convert(b, 1.0 / 65535.0),
        DynamicImage::ImageRgb16(b) => convert(b, 1.0 / 65535.0),
        DynamicImage::ImageRgba16(b) => convert(b, 1.0 / 65535.0),
        DynamicImage::ImageRgb32F(b) => convert(b, 1.0),
        DynamicImage::ImageRgba32F(b) => convert(b, 1.0),
        other => convert(&other.to_rgba32f(), 1.0),
    };
    let rgb = Texture::new(w, h, rgb).map_err(|e| fail(&e.to_string()))?;
    let alpha = match alpha {
        Some(a) => Some(Texture::new(w, h, a).map_err(|e| fail(&e.to_string()))?),
        None => None,
    };
    Ok(Decoded { format, rgb, alpha })
}

/// The bytes of a file sent as base64 text (how a widget's upload travels inside the JSON
/// parameters): the standard alphabet, padding optional, whitespace ignored, and a leading
/// `data:…;base64,` of a data URL skipped. Anything else is a one-line error.
pub fn decode_base64(text: &str) -> Result<Vec<u8>, Error> {
    let body = match text.find(";base64,") {
        Some(k) if text.starts_with("data:") => &text[k + 8..],
        _ => text,
    };
    let mut out = Vec::with_capacity(body.len() / 4 * 3);
    let (mut acc, mut bits) = (0u32, 0u32);
    let mut padding = false;
    for (k, c) in body.bytes().enumerate() {
        let v = match c {
            b'A'..=b'Z' => c - b'A',
            b'a'..=b'z' => c - b'a' + 26,
            b'0'..=b'9' => c - b'0' + 52,
            b'+' => 62,
            b'/' => 63,
            b'=' => {
                padding = true;
                continue;
            }
            b' ' | b'\n' | b'\r' | b'\t' => continue,
            _ => {
                return Err(fail(&format!(
                    "the upload is not base64 text (byte {k} is {c:#04x})"
                )))
            }
        };
        if padding {
            return Err(fail(
                "the upload is not base64 text (data after its padding)",
            ));
        }
        acc = (acc << 6) | v as u32;
        bits += 6;
        if bits >= 8 {
            bits -= 8;
            out.push((acc >> bits) as u8);
            acc &= (1 << bits) - 1;
        }
    }
    Ok(out)
}

fn fail(message: &str) -> Error {
    // Decoder messages may span lines; the CLI and the widgets show one.
    let one_line: String = message.split_whitespace().collect::<Vec<_>>().join(" ");
    Error::Invalid(format!("image: {one_line}"))
}

fn header_error(e: &::image::ImageError, limits: &DecodeLimits) -> Error {
    match e {
        ::image::ImageError::Limits(_) => fail(&format!(
            "the header claims more than {m} × {m} pixels or {b} MiB ({e})",
            m = limits.max_side,
            b = limits.max_bytes >> 20
        )),
        _ => fail(&e.to_string()),
    }
}

/// Whether a JPEG file's end-of-image marker `FF D9` follows its last start-of-scan `FF DA`.
/// Inside entropy-coded data every `FF` byte is followed by `00` or a restart marker, so neither
/// pair can occur there: the last `FF DA` starts the last scan, and a complete file has `FF D9`
/// after it (an embedded thumbnail's markers all come before the main image's scans).
fn jpeg_has_end_marker(bytes: &[u8]) -> bool {
    let last = |marker: u8| bytes.windows(2).rposition(|w| w == [0xFF, marker]);
    match (last(0xDA), last(0xD9)) {
        (Some(sos), Some(eoi)) => eoi > sos,
        _ => false,
    }
}

/// RGB (and alpha when the format has it) as f32, each channel times `scale`. Non-finite values
/// (an HDR file can hold them) become zero.
fn convert<P>(buf: &ImageBuffer<P, Vec<P::Subpixel>>, scale: f32) -> (Vec<Vec3>, Option<Vec<f32>>)
where
    P: Pixel,
    P::Subpixel: Into<f32>,
{
    let n = buf.width() as usize * buf.height() as usize;
    let mut rgb = Vec::with_capacity(n);
    let mut alpha = P::HAS_ALPHA.then(|| Vec::with_capacity(n));
    for p in buf.pixels() {
        let [r, g, b, a] = p.to_rgba().0.map(|c| c.into() * scale);
        let c = Vec3::new(r, g, b);
        rgb.push(if c.is_finite() {
            c.max(Vec3::ZERO)
        } else {
            Vec3::ZERO
        });
        if let Some(alpha) = alpha.as_mut() {
            alpha.push(if a.is_finite() {
                a.clamp(0.0, 1.0)
            } else {
                0.0
            });
        }
    }
    (rgb, alpha)
}
