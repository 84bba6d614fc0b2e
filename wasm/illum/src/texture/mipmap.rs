//! Mip-mapping (Williams 1983), the first speed-up of "Texture Mapping: Anti-aliasing": the
//! texture prefiltered once into a pyramid of ever coarser levels, and each lookup reads the
//! level whose texels are about as large as the pixel's footprint.
//!
//! Levels: level 0 is the texture; level `k + 1` has `max(1, ⌊w_k/2⌋) × max(1, ⌊h_k/2⌋)`
//! texels. Each texel is the exact box average of the level-0 texels under it: texel `i` of a
//! level `w_k` wide covers level-0 columns `[i·W/w_k, (i+1)·W/w_k)`. For a power-of-two side
//! that is the familiar 2 × 2 average of the level above. For other sides (non-power-of-two
//! textures) a coarse texel covers 2.5 or 3 finer ones, and averaging the finer *level* would
//! smear: a partly covered fine texel brings its whole average, not the part under the coarse
//! texel. So a level is reduced from the finest level whose grid refines it (each side a whole
//! multiple), which is the previous level for powers of two and level 0 itself otherwise, with
//! fractional weights for partly covered texels (a polyphase box). Every level is then a
//! partition of the same texture space and no row or column is dropped.
//!
//! Lookup (trilinear): the footprint size `ρ = max(|dx|, |dy|)` in level-0 texels is compared
//! with each level's texel size `σ_k = max(W/w_k, H/h_k)`. For `σ_k ≤ ρ < σ_{k+1}` the two
//! levels are sampled bilinearly and blended by `f = ln(ρ/σ_k) / ln(σ_{k+1}/σ_k)` (for powers of
//! two, `λ = log₂ ρ`, `k = ⌊λ⌋`, `f = λ − k`). Work left out: the second level when `ρ ≤ 1`
//! (magnification), when `ρ` is at or beyond the coarsest level, or when `f = 0`.

use super::filter::{FilterStats, FilterStep};
use super::footprint::Footprint;
use super::sampling::bilinear_rec;
use super::texels::{Texel, Texture, Wrap};
use super::trace::Recorder;
use glam::DVec2;

/// The pyramid of a texture, level 0 first.
#[derive(Debug, Clone, PartialEq)]
pub struct MipMap<T: Texel> {
    levels: Vec<Texture<T>>,
    /// The level each level was reduced from (level 0: itself).
    sources: Vec<usize>,
}

/// Which levels a footprint reads and how they blend.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, ts_rs::TS)]
pub struct LevelChoice {
    /// The finer level `k`.
    pub level: usize,
    /// Weight of level `k + 1` (0 when only level `k` is read).
    pub fraction: f64,
    /// The continuous level `λ = k + f`.
    pub lambda: f64,
}

impl<T: Texel> MipMap<T> {
    /// Builds every level down to 1 × 1 (accumulating in the wide type), each from the finest
    /// level whose grid refines it (see the module comment).
    pub fn build(tex: &Texture<T>) -> MipMap<T> {
        let mut levels = vec![tex.clone()];
        let mut sources = vec![0];
        loop {
            let last = levels.last().expect("level 0 exists");
            let (w, h) = (last.width(), last.height());
            if w == 1 && h == 1 {
                break;
            }
            let (nw, nh) = ((w / 2).max(1), (h / 2).max(1));
            let source = (1..levels.len())
                .rev()
                .find(|&j| levels[j].width() % nw == 0 && levels[j].height() % nh == 0)
                .unwrap_or(0);
            let next = reduce(&levels[source], nw, nh);
            levels.push(next);
            sources.push(source);
        }
        MipMap { levels, sources }
    }

    pub fn levels(&self) -> &[Texture<T>] {
        &self.levels
    }

    /// The level each level was reduced from: the previous one for power-of-two sides, level 0
    /// where the previous grid does not refine the new one.
    pub fn sources(&self) -> &[usize] {
        &self.sources
    }

    /// The size of a texel of level `k` in level-0 texels, by its larger side.
    pub fn texel_size(&self, k: usize) -> f64 {
        let (w0, h0) = (
            self.levels[0].width() as f64,
            self.levels[0].height() as f64,
        );
        let l = &self.levels[k.min(self.levels.len() - 1)];
        (w0 / l.width() as f64).max(h0 / l.height() as f64)
    }

    /// The levels for a footprint of size `rho` (level-0 texels; non-finite or ≤ 1 is
    /// magnification: level 0 alone).
    pub fn choose_level(&self, rho: f64) -> LevelChoice {
        let last = self.levels.len() - 1;
        if rho.is_nan() || rho <= 1.0 {
            return LevelChoice {
                level: 0,
                fraction: 0.0,
                lambda: 0.0,
            };
        }
        let mut k = 0;
        while k < last && self.texel_size(k + 1) <= rho {
            k += 1;
        }
        if k == last {
            return LevelChoice {
                level: last,
                fraction: 0.0,
                lambda: last as f64,
            };
        }
        let (a, b) = (self.texel_size(k), self.texel_size(k + 1));
        let fraction = ((rho / a).ln() / (b / a).ln()).clamp(0.0, 1.0);
        LevelChoice {
            level: k,
            fraction,
            lambda: k as f64 + fraction,
        }
    }

    /// Trilinear lookup over the footprint (see the module comment).
    pub fn sample(&self, wrap: Wrap, fp: &Footprint) -> T {
        self.sample_rec(
            wrap,
            fp.center,
            fp.size(),
            &mut FilterStats::default(),
            &mut super::trace::NoTrace,
        )
    }

    pub(crate) fn sample_rec(
        &self,
        wrap: Wrap,
        center: DVec2,
        rho: f64,
        stats: &mut FilterStats,
        rec: &mut impl Recorder<FilterStep>,
    ) -> T {
        let choice = self.choose_level(rho);
        let skipped = if choice.fraction > 0.0 {
            None
        } else if choice.level == 0 {
            Some("the footprint is at most one texel (magnification)")
        } else if choice.level == self.levels.len() - 1 {
            Some("the footprint is at or beyond the coarsest level")
        } else {
            Some("the footprint matches the level's texel size exactly")
        };
        rec.record(|| FilterStep::Level {
            rho,
            lambda: choice.lambda,
            level: choice.level,
            fraction: choice.fraction,
            second_level_skipped: skipped,
        });
        let fine = self.level_sample(wrap, choice.level, center, stats, rec);
        match skipped {
            Some(reason) => {
                stats.skips.add("second mip level", reason, 1);
                fine
            }
            None => {
                let coarse = self.level_sample(wrap, choice.level + 1, center, stats, rec);
                let f = choice.fraction as f32;
                let value = fine * (1.0 - f) + coarse * f;
                rec.record(|| FilterStep::Blend {
                    values: [fine.scalar(), coarse.scalar()],
                    fraction: choice.fraction,
                    value: value.scalar(),
                });
                value
            }
        }
    }

    fn level_sample(
        &self,
        wrap: Wrap,
        k: usize,
        center: DVec2,
        stats: &mut FilterStats,
        rec: &mut impl Recorder<FilterStep>,
    ) -> T {
        let l = &self.levels[k];
        let l0 = &self.levels[0];
        let scale = DVec2::new(
            l.width() as f64 / l0.width() as f64,
            l.height() as f64 / l0.height() as f64,
        );
        stats.texel_reads += 4;
        stats.level_reads[k.min(super::filter::MAX_LEVELS - 1)] += 1;
        bilinear_rec(l, wrap, center * scale, k, rec)
    }

    /// Anisotropic lookup for long thin footprints (a surface seen at a grazing angle): up to
    /// `max_probes` trilinear probes spaced along the longer edge, each at the level of the
    /// footprint's width across it (its area over its length) or of the probe spacing, whichever
    /// is larger, averaged. With one probe (a square footprint) it is [`MipMap::sample`].
    pub fn sample_anisotropic(
        &self,
        wrap: Wrap,
        fp: &Footprint,
        max_probes: u32,
        stats: &mut FilterStats,
    ) -> T {
        let major = if fp.dx.length() >= fp.dy.length() {
            fp.dx
        } else {
            fp.dy
        };
        let len = major.length();
        let width = if len > 0.0 { fp.area() / len } else { 0.0 };
        let n = if width > 0.0 {
            (len / width).ceil().clamp(1.0, max_probes.max(1) as f64) as u32
        } else {
            max_probes.max(1)
        };
        let rho = width.max(len / n as f64);
        if n > 1 {
            stats.anisotropic_probes += n as u64;
        }
        let mut sum = T::default();
        for k in 0..n {
            let offset = (k as f64 + 0.5) / n as f64 - 0.5;
            let p = fp.center + major * offset;
            sum = sum + self.sample_rec(wrap, p, rho, stats, &mut super::trace::NoTrace);
        }
        sum * (1.0 / n as f32)
    }
}

/// The exact box reduction of `src` to `w × h` texels, one axis at a time.
fn reduce<T: Texel>(src: &Texture<T>, w: u32, h: u32) -> Texture<T> {
    let (sw, sh) = (src.width() as usize, src.height() as usize);
    // Horizontal pass into a wide intermediate, so the result is rounded once.
    let wx = box_weights(sw, w as usize);
    let mut mid = vec![T::Wide::default(); w as usize * sh];
    for j in 0..sh {
        for (i, taps) in wx.iter().enumerate() {
            let mut acc = T::Wide::default();
            for &(c, weight) in taps {
                acc = acc + src.get(c, j).widen() * weight;
            }
            mid[j * w as usize + i] = acc;
        }
    }
    let wy = box_weights(sh, h as usize);
    let mut texels = Vec::with_capacity(w as usize * h as usize);
    for taps in &wy {
        for i in 0..w as usize {
            let mut acc = T::Wide::default();
            for &(r, weight) in taps {
                acc = acc + mid[r * w as usize + i] * weight;
            }
            texels.push(T::narrow(acc));
        }
    }
    Texture::new(w, h, texels).expect("a reduced level is smaller than its source")
}

/// For each of `m` new texels over `n` old ones, the old texels it covers and their weights
/// (coverage / ratio): new texel i covers `[i·n/m, (i+1)·n/m)`. Exact rational breakpoints are
/// computed in integers (`i·n` over `m`), so the weights sum to one.
fn box_weights(n: usize, m: usize) -> Vec<Vec<(usize, f64)>> {
    (0..m)
        .map(|i| {
            // The interval in units of 1/m old texels: [i·n, (i+1)·n).
            let (a, b) = (i * n, (i + 1) * n);
            let (c0, c1) = (a / m, b.div_ceil(m));
            (c0..c1)
                .map(|c| {
                    let lo = a.max(c * m);
                    let hi = b.min((c + 1) * m);
                    (c, (hi - lo) as f64 / n as f64)
                })
                .filter(|&(_, w)| w > 0.0)
                .collect()
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn odd_sides_use_fractional_weights() {
        // 5 → 2: each new texel covers 2.5 old ones: weights 1, 1, ½ and ½, 1, 1 (over 2.5).
        let w = box_weights(5, 2);
        assert_eq!(w[0], vec![(0, 0.4), (1, 0.4), (2, 0.2)]);
        assert_eq!(w[1], vec![(2, 0.2), (3, 0.4), (4, 0.4)]);
        assert_eq!(box_weights(4, 2)[1], vec![(2, 0.5), (3, 0.5)]);
        assert_eq!(box_weights(3, 1)[0].len(), 3);
    }

    #[test]
    fn level_sizes_and_choice() {
        let t = Texture::from_fn(12, 5, |i, j| (i * j) as f32).unwrap();
        let m = MipMap::build(&t);
        let sizes: Vec<(u32, u32)> = m.levels().iter().map(|l| (l.width(), l.height())).collect();
        assert_eq!(sizes, [(12, 5), (6, 2), (3, 1), (1, 1)]);
        // 6 × 2 refines 3 × 1, which refines 1 × 1; 12 × 5 → 6 × 2 starts from the texture.
        assert_eq!(m.sources(), [0, 0, 1, 2]);
        assert_eq!(m.texel_size(1), 2.5); // 5/2 rows against 12/6 columns
        assert_eq!(m.choose_level(0.5).level, 0);
        let c = m.choose_level(2.5);
        assert_eq!((c.level, c.fraction), (1, 0.0));
        let c = m.choose_level(1000.0);
        assert_eq!((c.level, c.fraction), (3, 0.0));
        assert_eq!(m.choose_level(f64::NAN).level, 0);
    }
}
