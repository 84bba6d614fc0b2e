//! Perspective-correct interpolation of texture coordinates along a scanline span.
//!
//! Under perspective, a point that moves evenly across the screen does not move evenly over the
//! surface: `(s, t)` is not linear in screen `x`, but `s/w`, `t/w` and `1/w` are (w = the
//! point's depth along the view axis). So the span interpolates those three linearly and
//! divides: `s(x) = lerp(s₀/w₀, s₁/w₁, α) / lerp(1/w₀, 1/w₁, α)`, `α = (x − x₀)/(x₁ − x₀)`. The
//! naive screen-linear form [`PerspectiveSpan::affine`] is kept beside it: it is what makes a
//! checkerboard floor bend along the triangle's diagonal.

use crate::error::{check_range, Error};
use glam::DVec2;

/// One end of a span: its screen `x`, texture coordinates and view depth `w > 0`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpanEnd {
    pub x: f64,
    pub st: DVec2,
    pub w: f64,
}

/// A span prepared for interpolation (the reciprocals computed once).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PerspectiveSpan {
    x0: f64,
    dx: f64,
    st0: DVec2,
    st1: DVec2,
    /// `(s, t)/w` at both ends.
    p0: DVec2,
    p1: DVec2,
    /// `1/w` at both ends.
    q0: f64,
    q1: f64,
}

impl PerspectiveSpan {
    /// Prepares the span from `a` to `b`. Depths must be positive and finite (a span is clipped
    /// to the near plane before it is drawn), coordinates finite; otherwise an error naming the
    /// end (`span.a.w`). Ends at the same `x` give a span of one point: every `x` then gets
    /// `a`'s values.
    pub fn new(a: &SpanEnd, b: &SpanEnd) -> Result<PerspectiveSpan, Error> {
        for (name, e) in [("a", a), ("b", b)] {
            check_range(&format!("span.{name}.x"), e.x, -1e15, 1e15)?;
            check_range(&format!("span.{name}.st[0]"), e.st.x, -1e15, 1e15)?;
            check_range(&format!("span.{name}.st[1]"), e.st.y, -1e15, 1e15)?;
            check_range(&format!("span.{name}.w"), e.w, f64::MIN_POSITIVE, 1e300)?;
        }
        Ok(PerspectiveSpan {
            x0: a.x,
            dx: b.x - a.x,
            st0: a.st,
            st1: b.st,
            p0: a.st / a.w,
            p1: b.st / b.w,
            q0: 1.0 / a.w,
            q1: 1.0 / b.w,
        })
    }

    /// `α = (x − x₀)/(x₁ − x₀)`; 0 for a one-point span or a non-finite `x`.
    fn alpha(&self, x: f64) -> f64 {
        if self.dx == 0.0 || !x.is_finite() {
            0.0
        } else {
            (x - self.x0) / self.dx
        }
    }

    /// `(s, t)` at screen `x`, perspective-correct (a non-finite `x` reads the span's start).
    /// Beyond the ends it extrapolates; `x` far enough beyond an end that `1/w` would reach 0
    /// is the caller's clipping error, but the value stays finite up to that point.
    pub fn at(&self, x: f64) -> DVec2 {
        let a = self.alpha(x);
        let q = self.q0 + a * (self.q1 - self.q0);
        (self.p0 + a * (self.p1 - self.p0)) / q
    }

    /// `(s, t)` and its derivative `∂(s, t)/∂x` at screen `x` (the footprint's `dx` in texture
    /// space): with `p = (s, t)/w` and `q = 1/w` linear in x, `∂(p/q)/∂x = (p' − (p/q)·q')/q`.
    pub fn at_with_derivative(&self, x: f64) -> (DVec2, DVec2) {
        let a = self.alpha(x);
        let q = self.q0 + a * (self.q1 - self.q0);
        let st = (self.p0 + a * (self.p1 - self.p0)) / q;
        if self.dx == 0.0 {
            return (st, DVec2::ZERO);
        }
        let dp = (self.p1 - self.p0) / self.dx;
        let dq = (self.q1 - self.q0) / self.dx;
        (st, (dp - st * dq) / q)
    }

    /// The naive screen-linear interpolation `lerp(st₀, st₁, α)`, correct only when both ends
    /// have the same depth.
    pub fn affine(&self, x: f64) -> DVec2 {
        let a = self.alpha(x);
        self.st0 + a * (self.st1 - self.st0)
    }
}

/// Perspective-correct barycentric weights inside a screen triangle: from the screen-space
/// weights `l` and the vertices' depths `w`, `b_i = (l_i/w_i) / Σ_j (l_j/w_j)`. Depths must be
/// positive; a non-positive or non-finite depth, or weights summing to a non-positive value,
/// give the screen weights back unchanged (the defined answer for a degenerate input).
pub fn perspective_weights(l: [f64; 3], w: [f64; 3]) -> [f64; 3] {
    if w.iter().any(|&w| !(w.is_finite() && w > 0.0)) {
        return l;
    }
    let r = [l[0] / w[0], l[1] / w[1], l[2] / w[2]];
    let sum = r[0] + r[1] + r[2];
    if !(sum.is_finite() && sum > 0.0) {
        return l;
    }
    r.map(|v| v / sum)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equal_depths_are_affine_and_errors_name_the_end() {
        let a = SpanEnd {
            x: 0.0,
            st: DVec2::new(0.0, 1.0),
            w: 3.0,
        };
        let b = SpanEnd {
            x: 10.0,
            st: DVec2::new(1.0, 0.0),
            w: 3.0,
        };
        let s = PerspectiveSpan::new(&a, &b).unwrap();
        assert!((s.at(2.5) - DVec2::new(0.25, 0.75)).length() < 1e-15);
        assert_eq!(s.affine(2.5), DVec2::new(0.25, 0.75));
        let bad = SpanEnd { w: 0.0, ..b };
        let e = PerspectiveSpan::new(&a, &bad).unwrap_err().to_string();
        assert!(e.starts_with("span.b.w"), "{e}");
        let point = PerspectiveSpan::new(&a, &SpanEnd { x: 0.0, ..b }).unwrap();
        assert_eq!(point.at(7.0), a.st);
        assert_eq!(point.at_with_derivative(7.0).1, DVec2::ZERO);
    }

    #[test]
    fn weights_by_hand() {
        // Equal screen weights, depths 1, 1, 2: the far vertex counts half: (2/5, 2/5, 1/5).
        let b = perspective_weights([1.0 / 3.0; 3], [1.0, 1.0, 2.0]);
        for (got, want) in b.iter().zip([0.4, 0.4, 0.2]) {
            assert!((got - want).abs() < 1e-15);
        }
        assert_eq!(
            perspective_weights([0.2, 0.3, 0.5], [1.0, 0.0, 1.0]),
            [0.2, 0.3, 0.5]
        );
    }
}
