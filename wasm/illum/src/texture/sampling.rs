//! Point sampling: the texel nearest to a point, and the bilinear blend of the four texels
//! around it. Both ignore the footprint, which is why they alias under minification.
//!
//! Points are in texel units (see [`super::texels`]); a point far outside the texture is first
//! brought near it by [`Wrap::reduce_point`], so the fraction survives even at `s = 10⁹`.

use super::filter::FilterStep;
use super::texels::{Texel, Texture, Wrap};
use super::trace::{NoTrace, Recorder};
use glam::DVec2;

/// The texel containing `p`: `(⌊x⌋, ⌊y⌋)` after `wrap`. A point exactly on a texel border
/// belongs to the texel right of / below it.
pub fn nearest<T: Texel>(tex: &Texture<T>, wrap: Wrap, p: DVec2) -> T {
    nearest_rec(tex, wrap, p, &mut NoTrace)
}

pub(crate) fn nearest_rec<T: Texel>(
    tex: &Texture<T>,
    wrap: Wrap,
    p: DVec2,
    rec: &mut impl Recorder<FilterStep>,
) -> T {
    let x = wrap.reduce_point(p.x, tex.width()).floor() as i64;
    let y = wrap.reduce_point(p.y, tex.height()).floor() as i64;
    let (i, j) = (wrap.index(x, tex.width()), wrap.index(y, tex.height()));
    let value = tex.get(i, j);
    rec.record(|| FilterStep::Nearest {
        texel: [i, j],
        value: value.scalar(),
    });
    value
}

/// The bilinear interpolation of the four texel centres around `p`: with
/// `(x, y) = p − (½, ½)`, `i = ⌊x⌋`, `f = x − i` (likewise `j`, `g`), the value is
/// `(1−f)(1−g)·T(i,j) + f(1−g)·T(i+1,j) + (1−f)g·T(i,j+1) + fg·T(i+1,j+1)`, neighbours taken
/// through `wrap`. At a texel centre it is that texel's value.
pub fn bilinear<T: Texel>(tex: &Texture<T>, wrap: Wrap, p: DVec2) -> T {
    bilinear_rec(tex, wrap, p, 0, &mut NoTrace)
}

pub(crate) fn bilinear_rec<T: Texel>(
    tex: &Texture<T>,
    wrap: Wrap,
    p: DVec2,
    level: usize,
    rec: &mut impl Recorder<FilterStep>,
) -> T {
    let x = wrap.reduce_point(p.x, tex.width()) - 0.5;
    let y = wrap.reduce_point(p.y, tex.height()) - 0.5;
    let (xf, yf) = (x.floor(), y.floor());
    let (f, g) = ((x - xf) as f32, (y - yf) as f32);
    let (i0, j0) = (xf as i64, yf as i64);
    let ix = [wrap.index(i0, tex.width()), wrap.index(i0 + 1, tex.width())];
    let jy = [
        wrap.index(j0, tex.height()),
        wrap.index(j0 + 1, tex.height()),
    ];
    let t = [
        tex.get(ix[0], jy[0]),
        tex.get(ix[1], jy[0]),
        tex.get(ix[0], jy[1]),
        tex.get(ix[1], jy[1]),
    ];
    let w = [(1.0 - f) * (1.0 - g), f * (1.0 - g), (1.0 - f) * g, f * g];
    let value = t[0] * w[0] + t[1] * w[1] + t[2] * w[2] + t[3] * w[3];
    rec.record(|| FilterStep::Bilinear {
        level,
        x: x + 0.5,
        y: y + 0.5,
        texels: [
            [ix[0], jy[0]],
            [ix[1], jy[0]],
            [ix[0], jy[1]],
            [ix[1], jy[1]],
        ],
        values: t.map(|v| v.scalar()),
        weights: w.map(|v| v as f64),
        value: value.scalar(),
    });
    value
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ramp() -> Texture<f32> {
        // T(i, j) = i + 10 j on a 4 × 3 texture.
        Texture::from_fn(4, 3, |i, j| (i + 10 * j) as f32).unwrap()
    }

    #[test]
    fn nearest_picks_the_containing_texel() {
        let t = ramp();
        assert_eq!(nearest(&t, Wrap::Repeat, DVec2::new(1.99, 0.0)), 1.0);
        assert_eq!(nearest(&t, Wrap::Repeat, DVec2::new(2.0, 1.0)), 12.0);
        assert_eq!(nearest(&t, Wrap::Repeat, DVec2::new(-0.5, -0.5)), 23.0);
        assert_eq!(nearest(&t, Wrap::Clamp, DVec2::new(-7.0, 99.0)), 20.0);
        assert_eq!(
            nearest(&t, Wrap::Repeat, DVec2::new(4e9 + 1.5, 3e9 + 2.5)),
            21.0
        );
        assert_eq!(nearest(&t, Wrap::Repeat, DVec2::new(f64::NAN, 0.0)), 0.0);
    }

    #[test]
    fn bilinear_is_exact_on_a_linear_ramp_inside() {
        let t = ramp();
        // Between centres the ramp i + 10 j is reproduced exactly: value = (x − ½) + 10 (y − ½).
        for (x, y) in [(0.5, 0.5), (1.25, 1.75), (3.5, 2.5), (2.0, 1.0)] {
            let v = bilinear(&t, Wrap::Clamp, DVec2::new(x, y));
            assert!(
                (v as f64 - ((x - 0.5) + 10.0 * (y - 0.5))).abs() < 1e-5,
                "{x} {y} {v}"
            );
        }
        // Across the repeat seam the last column blends with the first: at x = 4, half of
        // T(3, 0) = 3 and half of T(0, 0) = 0.
        assert_eq!(bilinear(&t, Wrap::Repeat, DVec2::new(4.0, 0.5)), 1.5);
        // Clamped, the edge texel continues.
        assert_eq!(bilinear(&t, Wrap::Clamp, DVec2::new(4.0, 0.5)), 3.0);
        assert_eq!(bilinear(&t, Wrap::Clamp, DVec2::new(-100.0, -100.0)), 0.0);
    }
}
