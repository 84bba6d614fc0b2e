//! `illum texfilter --method nearest|bilinear|mipmap|sat|reference --minification M [--size N]
//! [--check K] [--texture FILE.png] [--width W] [--height H] [--json]`: one filter of the
//! anti-aliasing slide on a minified texture, its RMSE against the exact area average and its
//! time.
//!
//! Pixel `(x, y)` of the W × H image covers exactly the texel square
//! `[x·M, (x+1)·M) × [y·M, (y+1)·M)` of the texture repeated in both directions; point samples
//! are taken at its centre. `seconds` is the filtering of all pixels, `build_seconds` the
//! pyramid or table built before it (0 for the methods that need none).

use crate::Output;
use illum::measure::Metric;
use illum::texture::filter::{minified, FilterStats};
use illum::texture::procedural::checkerboard;
use illum::texture::{decode_luminance, Method, Prepared, Texture, Wrap};
use serde_json::json;
use std::path::PathBuf;
use std::time::Instant;

#[derive(clap::Args)]
pub struct Args {
    /// The filter.
    #[arg(long, value_parser = ["nearest", "bilinear", "mipmap", "sat", "reference"])]
    pub method: String,
    /// Texels per pixel side, a real number > 0 (≥ 1 minifies).
    #[arg(long, allow_hyphen_values = true)]
    pub minification: String,
    /// Side of the default checkerboard texture in texels.
    #[arg(long, default_value_t = 512, conflicts_with = "texture")]
    pub size: u32,
    /// Side of the checkerboard's squares in texels.
    #[arg(long, default_value_t = 4, conflicts_with = "texture")]
    pub check: u32,
    /// A PNG (or JPEG, Radiance HDR) file whose luminance is the texture.
    #[arg(long)]
    pub texture: Option<PathBuf>,
    #[arg(long, default_value_t = 256)]
    pub width: u32,
    #[arg(long, default_value_t = 256)]
    pub height: u32,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
}

/// The texture of the run: the file's luminance, or the checkerboard.
fn texture(a: &Args) -> Result<Texture<f32>, String> {
    match &a.texture {
        Some(path) => {
            let bytes =
                std::fs::read(path).map_err(|e| format!("--texture {}: {e}", path.display()))?;
            decode_luminance(&bytes).map_err(|e| format!("--texture {}: {e}", path.display()))
        }
        None => checkerboard(a.size, a.check).map_err(|e| format!("--{e}")),
    }
}

pub fn run(a: &Args) -> Result<Output, String> {
    let m: f64 = a
        .minification
        .trim()
        .parse()
        .map_err(|_| format!("--minification: '{}' is not a number", a.minification))?;
    illum::texture::filter::check_minification(m).map_err(|e| format!("--{e}"))?;
    illum::image::check_size(a.width, a.height).map_err(|e| format!("--{e}"))?;
    let method = Method::from_name(&a.method).map_err(|e| format!("--{e}"))?;
    let tex = texture(a)?;

    let start = Instant::now();
    let prepared = Prepared::new(tex.clone(), Wrap::Repeat, method);
    // For nearest, bilinear and the reference nothing is built; the time is that of nothing.
    let build_seconds = start.elapsed().as_secs_f64();
    let mut stats = FilterStats::default();
    let start = Instant::now();
    let values =
        minified(&prepared, a.width, a.height, m, &mut stats).map_err(|e| format!("--{e}"))?;
    let seconds = start.elapsed().as_secs_f64();

    let rmse = if method == Method::Reference {
        0.0
    } else {
        let exact = Prepared::new(tex, Wrap::Repeat, Method::Reference);
        let reference = minified(&exact, a.width, a.height, m, &mut FilterStats::default())
            .map_err(|e| format!("--{e}"))?;
        Metric::Rmse.error(&values, &reference)
    };
    let text = format!(
        "{}: RMSE {rmse:.6e} against the exact area average, filtering {:.3} ms, build {:.3} ms \
         ({}×{} pixels, M = {m}, {} texel and {} table reads)\n",
        method.name(),
        seconds * 1e3,
        build_seconds * 1e3,
        a.width,
        a.height,
        stats.texel_reads,
        stats.table_reads,
    );
    Ok(Output {
        json: json!({ "rmse": rmse, "seconds": seconds, "build_seconds": build_seconds }),
        text,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(method: &str, m: &str) -> Args {
        Args {
            method: method.into(),
            minification: m.into(),
            size: 64,
            check: 4,
            texture: None,
            width: 8,
            height: 8,
            json: true,
        }
    }

    #[test]
    fn reference_has_zero_error_and_sat_is_exact() {
        let r = run(&args("reference", "8")).unwrap();
        assert_eq!(r.json["rmse"], 0.0);
        assert!(r.json["build_seconds"].as_f64().unwrap() < 1e-2);
        let s = run(&args("sat", "3.7")).unwrap();
        assert!(s.json["rmse"].as_f64().unwrap() < 1e-9);
        // M = 8 covers two whole squares per pixel side: the exact value is ½ everywhere, and
        // the nearest texel is 0 or 1.
        let n = run(&args("nearest", "8")).unwrap();
        assert_eq!(n.json["rmse"], 0.5);
    }

    #[test]
    fn bad_minification_is_one_line() {
        for m in ["0", "-2", "abc", "nan", "inf", ""] {
            let Err(e) = run(&args("mipmap", m)) else {
                panic!("{m} accepted");
            };
            assert!(e.starts_with("--minification") && !e.contains('\n'), "{e}");
        }
    }
}
