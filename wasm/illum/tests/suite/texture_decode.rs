//! Image files under limits: crafted headers that lie about their size, truncated and garbage
//! files are refused with one line; real PNG, JPEG and HDR files decode to the values written.

use illum::texture::{decode, decode_luminance, decode_with_limits, DecodeLimits};
use image::{codecs, ExtendedColorType, ImageEncoder};

use crate::texture_png_crafted::png_claiming;

fn png_gray(w: u32, h: u32, pixels: &[u8]) -> Vec<u8> {
    let mut out = Vec::new();
    codecs::png::PngEncoder::new(&mut out)
        .write_image(pixels, w, h, ExtendedColorType::L8)
        .unwrap();
    out
}

fn jpeg_rgb(w: u32, h: u32) -> Vec<u8> {
    let pixels: Vec<u8> = (0..w * h)
        .flat_map(|k| {
            let (x, y) = (k % w, k / w);
            [(x * 4) as u8, (y * 4) as u8, 128]
        })
        .collect();
    let mut out = Vec::new();
    codecs::jpeg::JpegEncoder::new_with_quality(&mut out, 95)
        .write_image(&pixels, w, h, ExtendedColorType::Rgb8)
        .unwrap();
    out
}

fn assert_one_line_refusal(bytes: &[u8], must_contain: &str) {
    // (Never `unwrap_err`: its panic would print the whole decoded texture.)
    let Err(e) = decode(bytes).map(|_| ()) else {
        panic!("accepted a file that should be refused ({must_contain})");
    };
    let e = e.to_string();
    assert!(e.starts_with("image: "), "{e}");
    assert!(!e.contains('\n'), "{e}");
    assert!(e.contains(must_contain), "{e}");
}

#[test]
fn crafted_header_of_50000_by_50000_is_refused_before_decoding() {
    // The CRC is right, so the decoder believes the header; 50,000² RGBA pixels would be 9.3 GB.
    let f = png_claiming(50_000, 50_000);
    assert_one_line_refusal(&f, "header claims");
    // One side too long is enough.
    assert_one_line_refusal(&png_claiming(9000, 4), "header claims");
    // Within the side limit but above the byte limit of a stricter policy.
    let strict = DecodeLimits {
        max_side: 8192,
        max_bytes: 1 << 20,
    };
    let Err(e) = decode_with_limits(&png_claiming(1024, 1024), &strict).map(|_| ()) else {
        panic!("1024 × 1024 RGBA accepted under a 1 MiB limit");
    };
    assert!(e.to_string().contains("MiB"), "{e}");
}

#[test]
fn a_header_within_limits_without_pixel_data_is_malformed() {
    // A 4 × 4 header whose IDAT holds no pixels: refused by the decoder, one line.
    assert_one_line_refusal(&png_claiming(4, 4), "image: ");
}

#[test]
fn truncated_jpeg_and_garbage_are_refused() {
    let full = jpeg_rgb(64, 64);
    assert!(decode(&full).is_ok());
    for cut in [full.len() - 2, full.len() / 2, 200, 20, 3] {
        assert_one_line_refusal(&full[..cut], "image: ");
    }
    assert_one_line_refusal(&full[..full.len() / 2], "truncated");
    // A truncated PNG: its pixel data and end chunk are cut off.
    let png = png_gray(32, 32, &[7; 1024]);
    assert!(decode(&png).is_ok());
    assert_one_line_refusal(&png[..png.len() - 20], "image: ");
    assert_one_line_refusal(b"", "empty");
    assert_one_line_refusal(b"definitely not an image at all", "not a PNG");
    let garbage: Vec<u8> = (0..4096u32)
        .map(|k| (k.wrapping_mul(2654435761) >> 13) as u8)
        .collect();
    assert_one_line_refusal(&garbage, "image: ");
    // A GIF header is recognised, but only PNG, JPEG and HDR are accepted.
    assert_one_line_refusal(b"GIF89a\x01\x00\x01\x00\x00\x00\x00;", "not supported");
}

#[test]
fn png_values_are_the_stored_values_over_255() {
    let pixels: Vec<u8> = vec![0, 51, 102, 255, 1, 254];
    let t = decode_luminance(&png_gray(3, 2, &pixels)).unwrap();
    assert_eq!((t.width(), t.height()), (3, 2));
    for (k, &p) in pixels.iter().enumerate() {
        // A grey pixel has R = G = B, and the Rec. 709 weights sum to 1.
        assert!((t.texels()[k] - p as f32 / 255.0).abs() < 1e-6, "{k}");
    }
    // 16-bit grey: 65535ths.
    let mut out = Vec::new();
    let words: Vec<u8> = [0u16, 1000, 65535]
        .iter()
        .flat_map(|v| v.to_ne_bytes())
        .collect();
    codecs::png::PngEncoder::new(&mut out)
        .write_image(&words, 3, 1, ExtendedColorType::L16)
        .unwrap();
    let t = decode_luminance(&out).unwrap();
    assert!((t.texels()[1] - 1000.0 / 65535.0).abs() < 1e-6);
}

#[test]
fn rgb_luminance_uses_the_rec_709_weights_and_alpha_is_kept() {
    let mut out = Vec::new();
    codecs::png::PngEncoder::new(&mut out)
        .write_image(
            &[255, 0, 0, 255, 0, 255, 0, 128, 0, 0, 255, 0],
            3,
            1,
            ExtendedColorType::Rgba8,
        )
        .unwrap();
    let d = decode(&out).unwrap();
    let y = d.rgb.luminance();
    for (k, w) in [0.2126f32, 0.7152, 0.0722].iter().enumerate() {
        assert!((y.texels()[k] - w).abs() < 1e-6);
    }
    let a = d.alpha.unwrap();
    assert_eq!(a.texels(), &[1.0, 128.0 / 255.0, 0.0]);
    // An opaque format has no alpha texture.
    assert!(decode(&jpeg_rgb(8, 8)).unwrap().alpha.is_none());
}

#[test]
fn jpeg_decodes_close_to_what_was_encoded() {
    let d = decode(&jpeg_rgb(64, 64)).unwrap();
    // Quality 95 on a smooth ramp: every channel within a few levels of the original.
    for (k, c) in d.rgb.texels().iter().enumerate() {
        let (x, y) = ((k % 64) as f32, (k / 64) as f32);
        let want = [x * 4.0 / 255.0, y * 4.0 / 255.0, 128.0 / 255.0];
        for (got, want) in c.to_array().iter().zip(want) {
            assert!((got - want).abs() < 0.04, "{k}: {got} vs {want}");
        }
    }
}

#[test]
fn hdr_keeps_radiances_above_one() {
    let pixels = [
        image::Rgb([0.5f32, 2.0, 16.0]),
        image::Rgb([0.0, 0.25, 1000.0]),
    ];
    let mut out = Vec::new();
    codecs::hdr::HdrEncoder::new(&mut out)
        .encode(&pixels, 2, 1)
        .unwrap();
    let d = decode(&out).unwrap();
    assert_eq!(d.format, illum::texture::decode::FileFormat::Hdr);
    // RGBE stores an 8-bit mantissa per channel with a shared exponent: relative error ≤ 2⁻⁸ of
    // the largest channel.
    for (c, want) in d.rgb.texels().iter().zip(&pixels) {
        let max = want.0.iter().cloned().fold(0.0, f32::max);
        for (got, w) in c.to_array().iter().zip(want.0) {
            assert!((got - w).abs() <= max / 128.0, "{got} vs {w}");
        }
    }
    // Luminance is clamped to [0, 1].
    assert_eq!(d.rgb.luminance().texels()[1], 1.0);
}
