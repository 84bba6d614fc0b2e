//! A pixel's footprint in texture space: what "project pixel area into texture space" of the
//! anti-aliasing slide produces, and what every filter averages over.
//!
//! To first order the square pixel maps to a parallelogram: its centre `c` is where the pixel
//! centre maps to, and its edges are the screen derivatives `dx = ∂(x_tex, y_tex)/∂x_pixel` and
//! `dy = ∂(x_tex, y_tex)/∂y_pixel`, all in texel units of the full-resolution texture. It covers
//! `c + a·dx + b·dy` for `a, b ∈ [−½, ½]`.

use glam::DVec2;

/// The parallelogram `centre ± dx/2 ± dy/2`, in texel units of level 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Footprint {
    pub center: DVec2,
    pub dx: DVec2,
    pub dy: DVec2,
}

impl Footprint {
    /// The general footprint. Non-finite components are replaced by zero, so every filter sees
    /// a defined (possibly degenerate) parallelogram.
    pub fn new(center: DVec2, dx: DVec2, dy: DVec2) -> Footprint {
        let finite = |v: DVec2| DVec2::new(finite_or_zero(v.x), finite_or_zero(v.y));
        Footprint {
            center: finite(center),
            dx: finite(dx),
            dy: finite(dy),
        }
    }

    /// An axis-aligned `size.x × size.y` rectangle (texels) around `center`; negative sizes are
    /// taken by their magnitude.
    pub fn rect(center: DVec2, size: DVec2) -> Footprint {
        Footprint::new(
            center,
            DVec2::new(size.x.abs(), 0.0),
            DVec2::new(0.0, size.y.abs()),
        )
    }

    /// A square of `side` texels around `center`.
    pub fn square(center: DVec2, side: f64) -> Footprint {
        Footprint::rect(center, DVec2::splat(side))
    }

    /// The footprint from texture space: the point `st` and its screen derivatives `dst_dx`,
    /// `dst_dy` (in `(s, t)` units per pixel, as a rasterizer computes them), on a texture of
    /// `width × height` texels.
    pub fn from_st(st: DVec2, dst_dx: DVec2, dst_dy: DVec2, width: u32, height: u32) -> Footprint {
        let scale = DVec2::new(width as f64, height as f64);
        Footprint::new(st * scale, dst_dx * scale, dst_dy * scale)
    }

    /// The lower and upper corners of the axis-aligned bounding box.
    pub fn bounding_box(&self) -> (DVec2, DVec2) {
        let half = (self.dx.abs() + self.dy.abs()) * 0.5;
        (self.center - half, self.center + half)
    }

    /// Whether the parallelogram is an axis-aligned rectangle (then the box filters are exact).
    pub fn is_axis_aligned(&self) -> bool {
        (self.dx.y == 0.0 && self.dy.x == 0.0) || (self.dx.x == 0.0 && self.dy.y == 0.0)
    }

    /// `ρ = max(|dx|, |dy|)`: the footprint's size in texels by its longer edge, which picks
    /// the mip level (the isotropic choice: a long thin footprint is blurred along its short
    /// axis too).
    pub fn size(&self) -> f64 {
        self.dx.length().max(self.dy.length())
    }

    /// The area `|dx × dy|` in texels².
    pub fn area(&self) -> f64 {
        self.dx.perp_dot(self.dy).abs()
    }
}

/// Largest box side (texels) a filter averages over; a larger side is shrunk about its centre.
/// A billion texels is a million periods of a 1k texture — the average has long converged —
/// and keeps the summed-area table's corner sums far from overflow.
pub const MAX_EXTENT: f64 = 1e9;

/// An axis-aligned box made safe for the box filters: non-finite coordinates read as 0, the
/// corners ordered, each side at most [`MAX_EXTENT`].
pub(crate) fn limit_box(lo: DVec2, hi: DVec2) -> (DVec2, DVec2) {
    let finite = |v: DVec2| DVec2::new(finite_or_zero(v.x), finite_or_zero(v.y));
    let (a, b) = (finite(lo), finite(hi));
    let (mut lo, mut hi) = (a.min(b), a.max(b));
    for k in 0..2 {
        if hi[k] - lo[k] > MAX_EXTENT {
            let c = 0.5 * lo[k] + 0.5 * hi[k];
            lo[k] = c - 0.5 * MAX_EXTENT;
            hi[k] = c + 0.5 * MAX_EXTENT;
        }
    }
    (lo, hi)
}

fn finite_or_zero(v: f64) -> f64 {
    if v.is_finite() {
        v
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn boxes_sizes_and_degenerate_input() {
        let f = Footprint::new(
            DVec2::new(5.0, 5.0),
            DVec2::new(2.0, 1.0),
            DVec2::new(-1.0, 3.0),
        );
        let (lo, hi) = f.bounding_box();
        assert_eq!((lo, hi), (DVec2::new(3.5, 3.0), DVec2::new(6.5, 7.0)));
        assert!((f.size() - 10f64.sqrt()).abs() < 1e-15);
        assert_eq!(f.area(), 7.0);
        assert!(!f.is_axis_aligned());
        assert!(Footprint::square(DVec2::ZERO, 4.0).is_axis_aligned());
        let g = Footprint::new(
            DVec2::new(f64::NAN, 1.0),
            DVec2::splat(f64::INFINITY),
            DVec2::Y,
        );
        assert_eq!(g.center, DVec2::new(0.0, 1.0));
        assert_eq!(g.dx, DVec2::ZERO);
        let h = Footprint::from_st(
            DVec2::new(0.5, 0.25),
            DVec2::new(0.01, 0.0),
            DVec2::new(0.0, 0.02),
            100,
            50,
        );
        assert_eq!(h.center, DVec2::new(50.0, 12.5));
        assert_eq!((h.dx.x, h.dy.y), (1.0, 1.0));
    }
}
