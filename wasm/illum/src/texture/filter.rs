//! "Texture Mapping: Anti-aliasing": the five ways of turning a pixel's footprint into a texture
//! value, side by side — nearest and bilinear point samples (which ignore the footprint),
//! mip-mapping and the summed-area table (the slide's two speed-ups of the box filter), and the
//! exact reference they are measured against — plus the minification set-up of
//! `illum texfilter` and the error-against-time experiments.

use super::footprint::Footprint;
use super::mipmap::MipMap;
use super::procedural::checkerboard;
use super::reference;
use super::sampling::{bilinear_rec, nearest_rec};
use super::sat::SummedAreaTable;
use super::texels::{Texel, Texture, Wrap};
use super::trace::{NoTrace, Recorder};
use super::work::Skips;
use crate::error::{check_range, Error};
use crate::measure::{Experiment, Metric, Values};
use serde::{Deserialize, Serialize};
use std::cell::{OnceCell, RefCell};
use std::collections::HashMap;
use std::rc::Rc;

/// Levels counted per level in [`FilterStats::level_reads`] (an 8k texture has 14).
pub const MAX_LEVELS: usize = 16;

/// A filter of the anti-aliasing slide.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, ts_rs::TS)]
#[serde(rename_all = "snake_case")]
#[ts(rename = "FilterMethod")]
pub enum Method {
    /// The texel containing the footprint's centre.
    Nearest,
    /// The four texels around the centre, blended.
    Bilinear,
    /// Trilinear mip-mapping, level from the footprint's size.
    Mipmap,
    /// The box filter over the footprint's bounding box by the summed-area table.
    Sat,
    /// The exact area-weighted average over the footprint.
    Reference,
}

impl Method {
    pub const ALL: [Method; 5] = [
        Method::Nearest,
        Method::Bilinear,
        Method::Mipmap,
        Method::Sat,
        Method::Reference,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Method::Nearest => "nearest",
            Method::Bilinear => "bilinear",
            Method::Mipmap => "mipmap",
            Method::Sat => "sat",
            Method::Reference => "reference",
        }
    }

    /// Parses a method name, naming the field `method` otherwise.
    pub fn from_name(name: &str) -> Result<Method, Error> {
        Method::ALL
            .into_iter()
            .find(|m| m.name() == name)
            .ok_or_else(|| {
                Error::param(
                    "method",
                    format!(
                        "unknown method '{name}' (known: nearest, bilinear, mipmap, sat, reference)"
                    ),
                )
            })
    }
}

/// The work of a run of lookups, by kind.
#[derive(Debug, Clone, Default, PartialEq, Serialize, ts_rs::TS)]
pub struct FilterStats {
    /// Lookups made.
    pub samples: u64,
    /// Texels read (of the texture, or of a pyramid level).
    pub texel_reads: u64,
    /// Summed-area table entries read.
    pub table_reads: u64,
    /// Bilinear reads per mip level.
    pub level_reads: [u64; MAX_LEVELS],
    /// Probes of anisotropic mip lookups.
    pub anisotropic_probes: u64,
    /// Boxes the summed-area table widened to its minimum extent.
    pub widened_boxes: u64,
    /// Work left out, with the reason.
    #[serde(rename = "skipped")]
    pub skips: Skips,
}

/// One step of a traced lookup: the numbers the anti-aliasing widget shows.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum FilterStep {
    /// The footprint looked up (texel units of level 0) and its size `ρ`.
    Footprint {
        center: [f64; 2],
        dx: [f64; 2],
        dy: [f64; 2],
        size: f64,
        bounding_box: [[f64; 2]; 2],
    },
    /// The texel a nearest lookup read.
    Nearest { texel: [usize; 2], value: f64 },
    /// A bilinear lookup at `(x, y)` (texel units of `level`): the four texels, their values and
    /// weights.
    Bilinear {
        level: usize,
        x: f64,
        y: f64,
        texels: [[usize; 2]; 4],
        values: [f64; 4],
        weights: [f64; 4],
        value: f64,
    },
    /// The mip level chosen for footprint size `rho`, and why a second level was not read.
    Level {
        rho: f64,
        lambda: f64,
        level: usize,
        fraction: f64,
        second_level_skipped: Option<&'static str>,
    },
    /// The trilinear blend of the two levels' values.
    Blend {
        values: [f64; 2],
        fraction: f64,
        value: f64,
    },
    /// The summed-area table's four corners `(x1,y1), (x0,y1), (x1,y0), (x0,y0)`, their sums
    /// `S`, the box's area and the average `(S11 − S01 − S10 + S00)/area`.
    SatBox {
        corners: [[f64; 2]; 4],
        sums: [f64; 4],
        area: f64,
        value: f64,
    },
    /// The reference over an axis-aligned box: texels visited, area, average.
    Reference {
        lo: [f64; 2],
        hi: [f64; 2],
        texels: u64,
        area: f64,
        value: f64,
    },
    /// The reference over a parallelogram: its corners and the cells clipped or taken whole.
    ReferenceParallelogram {
        corners: [[f64; 2]; 4],
        cells_clipped: u64,
        cells_whole: u64,
        area: f64,
        value: f64,
    },
}

/// A traced lookup.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct FilterTrace {
    pub method: Method,
    pub steps: Vec<FilterStep>,
    pub value: f64,
}

/// A texture made ready for one method: the pyramid or the table built once, when (and only
/// when) the method reads it.
#[derive(Debug, Clone)]
pub struct Prepared<T: Texel> {
    texture: Texture<T>,
    wrap: Wrap,
    method: Method,
    mipmap: Option<MipMap<T>>,
    sat: Option<SummedAreaTable<T>>,
    build_skips: Skips,
}

impl<T: Texel> Prepared<T> {
    /// Builds what `method` needs: the pyramid for `mipmap`, the table for `sat`, nothing for
    /// the others (recorded in [`Prepared::build_skips`]).
    pub fn new(texture: Texture<T>, wrap: Wrap, method: Method) -> Prepared<T> {
        let mut build_skips = Skips::default();
        let mipmap = (method == Method::Mipmap).then(|| MipMap::build(&texture));
        let sat = (method == Method::Sat).then(|| SummedAreaTable::build(&texture));
        if mipmap.is_none() {
            build_skips.add("building the mip pyramid", "the method does not read it", 1);
        }
        if sat.is_none() {
            build_skips.add(
                "building the summed-area table",
                "the method does not read it",
                1,
            );
        }
        Prepared {
            texture,
            wrap,
            method,
            mipmap,
            sat,
            build_skips,
        }
    }

    pub fn texture(&self) -> &Texture<T> {
        &self.texture
    }

    pub fn method(&self) -> Method {
        self.method
    }

    pub fn wrap(&self) -> Wrap {
        self.wrap
    }

    /// The builds left out for this method.
    pub fn build_skips(&self) -> &Skips {
        &self.build_skips
    }

    /// The pyramid (built for `mipmap` only).
    pub fn mipmap(&self) -> Option<&MipMap<T>> {
        self.mipmap.as_ref()
    }

    /// The filtered value over `fp` in the wide type (the reference and the table keep their
    /// f64 result; the others are widened from the texel type).
    pub fn sample_wide(&self, fp: &Footprint, stats: &mut FilterStats) -> T::Wide {
        self.sample_rec(fp, stats, &mut NoTrace)
    }

    /// The filtered value over `fp`.
    pub fn sample(&self, fp: &Footprint, stats: &mut FilterStats) -> T {
        T::narrow(self.sample_wide(fp, stats))
    }

    /// One lookup with its step trace.
    pub fn trace(&self, fp: &Footprint) -> FilterTrace {
        let mut steps = Vec::new();
        let value = self.sample_rec(fp, &mut FilterStats::default(), &mut steps);
        FilterTrace {
            method: self.method,
            steps,
            value: T::wide_scalar(value),
        }
    }

    fn sample_rec(
        &self,
        fp: &Footprint,
        stats: &mut FilterStats,
        rec: &mut impl Recorder<FilterStep>,
    ) -> T::Wide {
        stats.samples += 1;
        let (lo, hi) = fp.bounding_box();
        rec.record(|| FilterStep::Footprint {
            center: fp.center.to_array(),
            dx: fp.dx.to_array(),
            dy: fp.dy.to_array(),
            size: fp.size(),
            bounding_box: [lo.to_array(), hi.to_array()],
        });
        let tex = &self.texture;
        match (self.method, &self.mipmap, &self.sat) {
            (Method::Nearest, ..) => {
                stats.texel_reads += 1;
                nearest_rec(tex, self.wrap, fp.center, rec).widen()
            }
            (Method::Bilinear, ..) => {
                stats.texel_reads += 4;
                bilinear_rec(tex, self.wrap, fp.center, 0, rec).widen()
            }
            (Method::Mipmap, Some(m), _) => m
                .sample_rec(self.wrap, fp.center, fp.size(), stats, rec)
                .widen(),
            (Method::Sat, _, Some(s)) => s.box_average_rec(self.wrap, lo, hi, stats, rec),
            (Method::Reference, ..) => reference::average_rec(tex, self.wrap, fp, stats, rec),
            // `new` builds the structure of its method, so these arms are never taken; the
            // reference is the defined answer should that change.
            (Method::Mipmap | Method::Sat, ..) => {
                reference::average_rec(tex, self.wrap, fp, stats, rec)
            }
        }
    }
}

/// The footprint of pixel `(x, y)` under `illum texfilter`'s mapping: it covers exactly the
/// texel square `[x·M, (x+1)·M) × [y·M, (y+1)·M)`.
pub fn minified_footprint(x: u32, y: u32, m: f64) -> Footprint {
    Footprint::square(
        glam::DVec2::new((x as f64 + 0.5) * m, (y as f64 + 0.5) * m),
        m,
    )
}

/// Checks a minification `M`: finite and in (0, 10⁹] (below 1 it is a magnification).
pub fn check_minification(m: f64) -> Result<(), Error> {
    check_range("minification", m, 0.0, 1e9)?;
    if m <= 0.0 {
        return Err(Error::param(
            "minification",
            format!("must be > 0, got {m}"),
        ));
    }
    Ok(())
}

/// The `width × height` image (row-major) of a luminance texture minified by `m` (see
/// [`minified_footprint`]), each pixel filtered over its footprint, in f64.
pub fn minified(
    prepared: &Prepared<f32>,
    width: u32,
    height: u32,
    m: f64,
    stats: &mut FilterStats,
) -> Result<Vec<f64>, Error> {
    check_minification(m)?;
    crate::image::check_size(width, height)?;
    let mut out = Vec::with_capacity(width as usize * height as usize);
    for y in 0..height {
        for x in 0..width {
            out.push(prepared.sample_wide(&minified_footprint(x, y, m), stats));
        }
    }
    Ok(out)
}

/// The parameters of the texture-filtering experiments (the widget's texture and image size).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FilterExperimentParams {
    /// Checkerboard side in texels.
    pub size: u32,
    /// Checker square side in texels.
    pub check: u32,
    /// Image side in pixels (the RMSE is over `side × side` pixels).
    pub side: u32,
    pub wrap: Wrap,
}

impl Default for FilterExperimentParams {
    fn default() -> Self {
        FilterExperimentParams {
            size: 512,
            check: 4,
            side: 64,
            wrap: Wrap::Repeat,
        }
    }
}

/// The ladder of minifications `M` (texels per pixel side) of the experiments: up to 100, i.e.
/// 10⁴ texels per pixel, on steps that keep the pixel centres off the checkerboard's square
/// borders (at multiples of 8 every centre sits on one, and bilinear sampling would score a
/// lucky zero).
pub const MINIFICATION_LADDER: [f64; 11] =
    [1.0, 1.5, 2.5, 3.7, 6.3, 10.0, 15.7, 25.0, 39.7, 63.0, 100.0];

/// The methods measured against the reference.
pub const MEASURED: [Method; 4] = [
    Method::Nearest,
    Method::Bilinear,
    Method::Mipmap,
    Method::Sat,
];

/// Experiment name of a method: `texfilter-mipmap`, …
pub fn experiment_name(method: Method) -> &'static str {
    match method {
        Method::Nearest => "texfilter-nearest",
        Method::Bilinear => "texfilter-bilinear",
        Method::Mipmap => "texfilter-mipmap",
        Method::Sat => "texfilter-sat",
        Method::Reference => "texfilter-reference",
    }
}

/// The method of an experiment name of [`MEASURED`].
pub fn parse_experiment_name(name: &str) -> Option<Method> {
    MEASURED.into_iter().find(|&m| experiment_name(m) == name)
}

impl FilterExperimentParams {
    /// Parses the widget's JSON parameters (every field optional).
    pub fn from_json(text: &str) -> Result<Self, Error> {
        serde_json::from_str(text).map_err(|e| Error::Invalid(format!("texfilter parameters: {e}")))
    }
}

/// Reference images per minification (keyed by the bits of `M`), shared by the methods.
type ReferenceCache = Rc<RefCell<HashMap<u64, Vec<f64>>>>;

/// The four filter experiments on one texture, sharing their references.
pub fn experiments(params: &FilterExperimentParams) -> Result<Vec<Experiment>, Error> {
    let cache = ReferenceCache::default();
    MEASURED
        .iter()
        .map(|&m| experiment(params, m, cache.clone()))
        .collect()
}

/// The experiment of one method: RMSE against the exact reference over the `side × side` image
/// at each minification of [`MINIFICATION_LADDER`]; the time is the filtering alone (the
/// pyramid or table is built once, before timing).
pub fn experiment(
    params: &FilterExperimentParams,
    method: Method,
    cache: ReferenceCache,
) -> Result<Experiment, Error> {
    let texture = checkerboard(params.size, params.check)?;
    crate::image::check_size(params.side, params.side).map_err(|e| match e {
        Error::InvalidParameter { message, .. } => Error::param("side", message),
        other => other,
    })?;
    let side = params.side;
    let wrap = params.wrap;
    let reference_of = {
        let (texture, cache) = (texture.clone(), cache.clone());
        let exact = OnceCell::new();
        move |m: f64| -> Vec<f64> {
            if let Some(v) = cache.borrow().get(&m.to_bits()) {
                return v.clone();
            }
            let exact: &Prepared<f32> =
                exact.get_or_init(|| Prepared::new(texture.clone(), wrap, Method::Reference));
            let v = minified(exact, side, side, m, &mut FilterStats::default()).unwrap_or_default();
            cache.borrow_mut().insert(m.to_bits(), v.clone());
            v
        }
    };
    let reference_of = Rc::new(reference_of);
    let compute_reference = {
        let reference_of = reference_of.clone();
        move || -> Values {
            for m in MINIFICATION_LADDER {
                reference_of(m);
            }
            vec![0.0; (side * side) as usize]
        }
    };
    let prepared = OnceCell::new();
    let approximate = move |m: f64| -> Values {
        let p: &Prepared<f32> =
            prepared.get_or_init(|| Prepared::new(texture.clone(), wrap, method));
        let reference = reference_of(m);
        match minified(p, side, side, m, &mut FilterStats::default()) {
            Ok(v) if v.len() == reference.len() => {
                v.iter().zip(&reference).map(|(a, r)| a - r).collect()
            }
            _ => Vec::new(),
        }
    };
    Ok(Experiment {
        name: experiment_name(method).into(),
        knob: "minification M (texels per pixel side)".into(),
        reference: format!(
            "the exact area-weighted average of the {n}×{n} checkerboard (squares of {k}) over \
             each pixel's M×M texel square; RMSE over {side}×{side} pixels",
            n = params.size,
            k = params.check
        ),
        metric: Metric::Rmse,
        settings: MINIFICATION_LADDER.to_vec(),
        compute_reference: Box::new(compute_reference),
        approximate: Box::new(approximate),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for m in Method::ALL {
            assert_eq!(Method::from_name(m.name()).unwrap(), m);
        }
        let e = Method::from_name("cubic").unwrap_err().to_string();
        assert!(e.starts_with("method: "), "{e}");
    }

    #[test]
    fn builds_only_what_the_method_reads() {
        let t = checkerboard(16, 2).unwrap();
        let p = Prepared::new(t.clone(), Wrap::Repeat, Method::Nearest);
        assert!(p.mipmap().is_none());
        assert_eq!(p.build_skips().0.len(), 2);
        let p = Prepared::new(t, Wrap::Repeat, Method::Mipmap);
        assert!(p.mipmap().is_some());
        assert_eq!(p.build_skips().count("building the mip pyramid"), 0);
        assert_eq!(p.build_skips().count("building the summed-area table"), 1);
    }

    #[test]
    fn minification_is_checked() {
        assert!(check_minification(0.0).is_err());
        assert!(check_minification(-1.0).is_err());
        assert!(check_minification(f64::NAN).is_err());
        assert!(check_minification(0.5).is_ok());
        assert!(check_minification(1e4).is_ok());
    }
}
