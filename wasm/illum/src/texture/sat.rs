//! The summed-area table (Crow 1984), the second speed-up of "Texture Mapping: Anti-aliasing":
//! `S(x, y) = ∫₀ˣ∫₀ʸ T`, tabulated at the texel corners, turns the box filter over any
//! axis-aligned rectangle into four lookups:
//! `∫∫_[x0,x1]×[y0,y1] T = S(x1, y1) − S(x0, y1) − S(x1, y0) + S(x0, y0)`.
//!
//! Fractional corners: inside one texel cell `S` is exactly bilinear in the corner position
//! (the texture is constant there), so bilinear interpolation of the table gives the exact
//! integral up to any real corner — the box filter is exact, not approximated. Outside the
//! texture, `repeat` adds whole periods (`S(x + W, y) = S(x, y) + S(W, y)`), and `clamp` is the
//! same bilinear form extrapolated from the edge cell (the edge texel continues).
//!
//! Precision: the table's entries grow to the texture's total sum (3.3·10⁷ for an 8k × 8k
//! texture of mean ½), and a small box is the difference of four such numbers. An f32 entry
//! (24 bits) there is a multiple of 2 or 4 — nothing is left of a one-texel box. The table is
//! f64: its entries carry about 10⁻⁸ absolute rounding there, so a box's average is off by
//! about `10⁻⁸ / area`. (A Kahan-compensated build was measured to give the same errors on 8k
//! tables: the rounding of the stored entries dominates, not that of their accumulation, so
//! the plain sums are kept.) A box thinner than [`MIN_EXTENT`] is widened to it, since that
//! rounding divided by the box's area would otherwise dominate.

use super::filter::{FilterStats, FilterStep};
use super::texels::{Texel, Texture, Wrap};
use super::trace::Recorder;
use glam::DVec2;

/// Smallest box side the table averages over, in texels.
pub const MIN_EXTENT: f64 = 1.0 / 16.0;

/// `S` at the `(W + 1) × (H + 1)` texel corners, row-major.
#[derive(Debug, Clone, PartialEq)]
pub struct SummedAreaTable<T: Texel> {
    width: u32,
    height: u32,
    table: Vec<T::Wide>,
}

impl<T: Texel> SummedAreaTable<T> {
    /// Builds the table in f64 (see the module comment): `S(i, j) = S(i, j−1) + R(i, j−1)`
    /// with `R` the running sum of row `j − 1` up to column `i`.
    pub fn build(tex: &Texture<T>) -> SummedAreaTable<T> {
        let (w, h) = (tex.width() as usize, tex.height() as usize);
        let stride = w + 1;
        let mut table = vec![T::Wide::default(); stride * (h + 1)];
        for j in 0..h {
            let (above, below) = table.split_at_mut((j + 1) * stride);
            let above = &above[j * stride..];
            let below = &mut below[..stride];
            let mut row = T::Wide::default();
            for i in 0..w {
                row = row + tex.get(i, j).widen();
                below[i + 1] = above[i + 1] + row;
            }
        }
        SummedAreaTable {
            width: tex.width(),
            height: tex.height(),
            table,
        }
    }

    pub fn width(&self) -> u32 {
        self.width
    }

    pub fn height(&self) -> u32 {
        self.height
    }

    /// The table entry at corner `(i, j)`, `0 ≤ i ≤ W`, `0 ≤ j ≤ H` (larger indices are
    /// clamped to the last corner).
    pub fn entry(&self, i: usize, j: usize) -> T::Wide {
        let i = i.min(self.width as usize);
        let j = j.min(self.height as usize);
        self.table[j * (self.width as usize + 1) + i]
    }

    /// `S(x, y)` inside or outside the texture, by bilinear interpolation (or, with `clamp`,
    /// extrapolation from the edge cell) of the table: with `i = clamp(⌊x⌋, 0, W−1)`,
    /// `f = x − i` (likewise `j`, `g`),
    /// `S = S_ij + f·(S_i+1,j − S_ij) + g·(S_i,j+1 − S_ij) + f·g·T_ij`,
    /// written with the neighbour differences so the small terms keep their digits.
    fn interpolate(&self, x: f64, y: f64, stats: &mut FilterStats) -> T::Wide {
        let i = (x.floor().clamp(0.0, self.width as f64 - 1.0)) as usize;
        let j = (y.floor().clamp(0.0, self.height as f64 - 1.0)) as usize;
        let (f, g) = (x - i as f64, y - j as f64);
        let s00 = self.entry(i, j);
        if f == 0.0 && g == 0.0 {
            stats.table_reads += 1;
            stats.skips.add(
                "interpolating a table corner",
                "the corner lies on the texel grid",
                1,
            );
            return s00;
        }
        let (s10, s01, s11) = (
            self.entry(i + 1, j),
            self.entry(i, j + 1),
            self.entry(i + 1, j + 1),
        );
        stats.table_reads += 4;
        let texel = (s11 - s10) - (s01 - s00);
        s00 + (s10 - s00) * f + (s01 - s00) * g + texel * (f * g)
    }

    /// `S(x, y)` for any corner under `wrap`.
    fn corner(&self, wrap: Wrap, x: f64, y: f64, stats: &mut FilterStats) -> T::Wide {
        match wrap {
            Wrap::Clamp => self.interpolate(x, y, stats),
            Wrap::Repeat => {
                // x = qx·W + rx with rx ∈ [0, W]: S = qx·qy·S(W,H) + qx·S(W,ry) + qy·S(rx,H)
                // + S(rx,ry). The box was reduced to start in the first period, so q is small.
                let (qx, rx) = periods(x, self.width);
                let (qy, ry) = periods(y, self.height);
                let (w, h) = (self.width as f64, self.height as f64);
                let mut s = self.interpolate(rx, ry, stats);
                if qx != 0.0 {
                    s = s + self.interpolate(w, ry, stats) * qx;
                }
                if qy != 0.0 {
                    s = s + self.interpolate(rx, h, stats) * qy;
                }
                if qx != 0.0 && qy != 0.0 {
                    s = s + self.interpolate(w, h, stats) * (qx * qy);
                }
                s
            }
        }
    }

    /// The average over the axis-aligned box `[lo, hi]` (texel units; reversed corners are
    /// swapped, sides thinner than [`MIN_EXTENT`] widened and sides longer than
    /// [`super::footprint::MAX_EXTENT`] shrunk about their centre, non-finite coordinates read
    /// as 0), in the wide type.
    pub fn box_average(&self, wrap: Wrap, lo: DVec2, hi: DVec2) -> T::Wide {
        self.box_average_rec(
            wrap,
            lo,
            hi,
            &mut FilterStats::default(),
            &mut super::trace::NoTrace,
        )
    }

    pub(crate) fn box_average_rec(
        &self,
        wrap: Wrap,
        lo: DVec2,
        hi: DVec2,
        stats: &mut FilterStats,
        rec: &mut impl Recorder<FilterStep>,
    ) -> T::Wide {
        let (lo, hi) = super::footprint::limit_box(lo, hi);
        // Near the texture first (whole periods, or slid along a clamped edge), then widened:
        // so a width lost to rounding far away is restored too.
        let (x0, x1) = wrap.reduce(lo.x, hi.x, self.width);
        let (y0, y1) = wrap.reduce(lo.y, hi.y, self.height);
        let (mut lo, mut hi) = (DVec2::new(x0, y0), DVec2::new(x1, y1));
        let mut widened = false;
        for a in 0..2 {
            if hi[a] - lo[a] < MIN_EXTENT {
                let c = 0.5 * (lo[a] + hi[a]);
                lo[a] = c - 0.5 * MIN_EXTENT;
                hi[a] = c + 0.5 * MIN_EXTENT;
                widened = true;
            }
        }
        if widened {
            stats.widened_boxes += 1;
        }
        let (x0, x1, y0, y1) = (lo.x, hi.x, lo.y, hi.y);
        let s11 = self.corner(wrap, x1, y1, stats);
        let s01 = self.corner(wrap, x0, y1, stats);
        let s10 = self.corner(wrap, x1, y0, stats);
        let s00 = self.corner(wrap, x0, y0, stats);
        let area = (x1 - x0) * (y1 - y0);
        let sum = (s11 - s01) - (s10 - s00);
        let value = sum * (1.0 / area);
        rec.record(|| FilterStep::SatBox {
            corners: [[x1, y1], [x0, y1], [x1, y0], [x0, y0]],
            sums: [s11, s01, s10, s00].map(T::wide_scalar),
            area,
            value: T::wide_scalar(value),
        });
        value
    }
}

/// `x = q·n + r` with `r ∈ [0, n]` and `q` a whole number (as f64).
fn periods(x: f64, n: u32) -> (f64, f64) {
    let n = n as f64;
    let q = (x / n).floor();
    let r = x - q * n;
    if r < 0.0 {
        (q - 1.0, r + n)
    } else if r > n {
        (q + 1.0, r - n)
    } else {
        (q, r)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_entries_by_hand() {
        // T = [[1, 2], [3, 4]]: S(1,1) = 1, S(2,1) = 3, S(1,2) = 4, S(2,2) = 10.
        let t = Texture::new(2, 2, vec![1.0f32, 2.0, 3.0, 4.0]).unwrap();
        let s = SummedAreaTable::build(&t);
        assert_eq!(s.entry(0, 0), 0.0);
        assert_eq!(s.entry(1, 1), 1.0);
        assert_eq!(s.entry(2, 1), 3.0);
        assert_eq!(s.entry(1, 2), 4.0);
        assert_eq!(s.entry(2, 2), 10.0);
        // The average over [0.5, 1.5]²: a quarter of each texel, (1+2+3+4)/4.
        let v = s.box_average(Wrap::Clamp, DVec2::splat(0.5), DVec2::splat(1.5));
        assert!((v - 2.5).abs() < 1e-15);
        // Repeat: [1.5, 3.5] × [0, 2] covers half of column 1 (sum 6), then column 0 (sum 4)
        // and half of column 1 of the next period, over an area of 4.
        let v = s.box_average(Wrap::Repeat, DVec2::new(1.5, 0.0), DVec2::new(3.5, 2.0));
        assert!(
            (v - (0.5 * 6.0 + 4.0 + 0.5 * 6.0) / 4.0).abs() < 1e-15,
            "{v}"
        );
        // Clamp beyond the right edge: column 1 continues, [2, 4] × [0, 2] averages (2 + 4)/2.
        let v = s.box_average(Wrap::Clamp, DVec2::new(2.0, 0.0), DVec2::new(4.0, 2.0));
        assert!((v - 3.0).abs() < 1e-15, "{v}");
    }

    #[test]
    fn periods_split() {
        assert_eq!(periods(9.0, 4), (2.0, 1.0));
        assert_eq!(periods(8.0, 4), (2.0, 0.0));
        assert_eq!(periods(-1.0, 4), (-1.0, 3.0));
    }
}
