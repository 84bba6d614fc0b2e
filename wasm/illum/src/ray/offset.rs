//! Self-intersection: a secondary ray (shadow feeler, reflected or transmitted ray) starting at
//! a computed hit point `P` can hit the very surface it starts on at some tiny `t`, because `P`
//! is off the surface by rounding — "surface acne" and speckled shadows.
//!
//! The remedy here: move the origin off the surface, along the normal to the side the new ray
//! travels to, by a distance proportional to the magnitude of `P` — the hit routines compute `P`
//! from the surface (see [`super::Hit::at_point`]), so its error is a few ulps of `‖P‖∞`, and the
//! re-intersection of a ray starting at `P` carries an error of the same order. The offset is
//! `OFFSET_ULPS · ε · ‖P‖∞ · ‖N‖₁` along the unit normal (the ‖N‖₁ factor turns a per-component
//! error box into a distance along `N`, as pbrt does), and each moved component is then rounded
//! one ulp further away, so the point always moves even where the offset is below an ulp.
//!
//! Degenerate input: a zero or non-finite normal uses the direction instead; a zero direction
//! as well returns `P` unchanged. A grazing direction (`N·u = 0`) moves to the front side.

use super::real::{Real, Vector};

/// The offset in units of `ε · ‖P‖∞`: large enough for the rounding of the f32 and f64 hit
/// routines at any magnitude (tested with coordinates of 3·10⁴ in f32 and up to 10¹² in f64),
/// small enough (about 10⁻¹⁴ relative in f64, 8·10⁻⁶ in f32) to leave no visible gap.
pub const OFFSET_ULPS: f64 = 64.0;

/// The origin for a secondary ray leaving the surface point `p` (normal `n`, either facing) in
/// `direction`: `p` moved off the surface to the side `direction` points to.
pub fn offset_origin<V: Vector>(p: V, n: V, direction: V) -> V {
    let zero = <V::R as Real>::ZERO;
    let unit = |v: V| {
        let l2 = v.length_squared();
        (l2 > zero && l2.is_finite() && v.is_finite())
            .then(|| v * (<V::R as Real>::ONE / l2.sqrt()))
    };
    let Some(n) = unit(n).or_else(|| unit(direction)) else {
        return p;
    };
    let l1 = n.get(0).abs() + n.get(1).abs() + n.get(2).abs();
    let scale = p.max_abs().max(<V::R as Real>::MIN_POSITIVE);
    let mut d = <V::R as Real>::from_f64(OFFSET_ULPS) * <V::R as Real>::EPSILON * scale * l1;
    if n.dot(direction) < zero {
        d = -d;
    }
    let offset = n * d;
    let moved = p + offset;
    let bump = |i: usize| {
        let (x, o) = (moved.get(i), offset.get(i));
        if o > zero {
            x.next_up()
        } else if o < zero {
            x.next_down()
        } else {
            x
        }
    };
    V::new(bump(0), bump(1), bump(2))
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::{DVec3, Vec3};

    #[test]
    fn moves_to_the_side_of_the_direction() {
        let p = DVec3::new(1e6, 0.0, 0.0);
        let up = offset_origin(p, DVec3::X, DVec3::new(1.0, 1.0, 0.0));
        assert!(up.x > p.x && up.y == 0.0);
        let down = offset_origin(p, DVec3::X, DVec3::new(-1.0, 1.0, 0.0));
        assert!(down.x < p.x);
        // About 64 ulps of 10⁶ (ulp = 2⁻³³ ≈ 1.2·10⁻¹⁰ there).
        assert!((up.x - p.x) < 1e-7 && (up.x - p.x) > 1e-9, "{}", up.x - p.x);
        assert_eq!(offset_origin(p, DVec3::ZERO, DVec3::ZERO), p);
        let q = offset_origin(Vec3::ZERO, Vec3::ZERO, Vec3::Y);
        assert!(q.y > 0.0, "at the origin the point still moves by one ulp");
    }
}
