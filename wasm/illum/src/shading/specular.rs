//! The specular terms of the slides "Specular Reflection Model" to "Simplified Specular
//! Reflection": Phong's `k_s·I_l·(V·R)^n_s` with the mirror direction `R = (2N·L)N − L`, and the
//! Blinn form `k_s·I_l·(N·H)^n_s` with the halfway vector `H = (L + V)/|L + V|`.

use super::real::{Real, Vector};

/// The mirror direction of `l` about `n`: `R = (2N·L)N − L` (slide "Simple Specular
/// Reflection"). For unit `n` and `l`, `R` is a unit vector; a zero `n` gives `−l`.
pub fn reflect<V: Vector>(l: V, n: V) -> V {
    let two = V::S::ONE + V::S::ONE;
    n * (two * n.dot(l)) - l
}

/// The halfway vector `H = (L + V)/|L + V|`, or `None` when `L = −V` (light straight behind the
/// viewer's line of sight: `|L + V| = 0` and no direction is the halfway one).
pub fn halfway<V: Vector>(l: V, v: V) -> Option<V> {
    (l + v).try_normalize()
}

/// `cos^n φ` for the cosine `c` of the angle between the two directions of a specular term:
/// `c` is clamped to `[0, 1]` first, so light past 90° gives nothing and a cosine rounded a hair
/// above 1 cannot grow under a huge exponent (at `n_s = 10⁶`, `1 + 6·10⁻⁸` would give 1.06).
/// `n_s = 0` gives 1 (`0⁰ = 1`), so the term is then the constant `k_s·I_l`; any `n_s ≥ 0` gives a
/// value in `[0, 1]`, and a NaN cosine gives 0.
pub fn lobe<S: Real>(c: S, n_s: S) -> S {
    lobe_with(c, n_s, None)
}

/// [`lobe`] with the exponent also given as a whole number (see
/// [`crate::shading::Coefficients::ns_whole`]), which is then raised to by repeated squaring.
#[inline]
pub fn lobe_with<S: Real>(c: S, n_s: S, whole: Option<i32>) -> S {
    let c = if c > S::ZERO {
        if c < S::ONE {
            c
        } else {
            S::ONE
        }
    } else {
        S::ZERO
    };
    match whole {
        // 0⁰ = 1 here as in powf.
        Some(k) => whole_power(c, k.unsigned_abs()),
        None => c.powf(n_s),
    }
}

/// `c^k` by repeated squaring, written out: in wasm `powi` is a call to compiler-rt's
/// `__powisf2` (the same loop, so the same bits). A zero base ends at once, as most of a
/// highlight's surroundings are (`c` clamped to 0 where `R·V < 0`).
#[inline]
fn whole_power<S: Real>(c: S, mut k: u32) -> S {
    if c == S::ZERO {
        return if k == 0 { S::ONE } else { S::ZERO };
    }
    let (mut base, mut r) = (c, S::ONE);
    loop {
        if k & 1 == 1 {
            r = r * base;
        }
        k >>= 1;
        if k == 0 {
            return r;
        }
        base = base * base;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec3;

    #[test]
    fn reflection_by_hand() {
        // L at 45° in the x-z plane reflects to the mirror side.
        let n = DVec3::Z;
        let l = DVec3::new(1.0, 0.0, 1.0).normalize();
        let r = reflect(l, n);
        assert!((r - DVec3::new(-1.0, 0.0, 1.0).normalize()).length() < 1e-15);
        assert_eq!(reflect(l, DVec3::ZERO), -l);
        // Grazing light stays grazing; light from behind reflects to behind.
        assert!((reflect(DVec3::X, n) - (-DVec3::X)).length() < 1e-15);
    }

    #[test]
    fn halfway_by_hand_and_its_degenerate_case() {
        let h = halfway(DVec3::X, DVec3::Z).unwrap();
        assert!((h - DVec3::new(1.0, 0.0, 1.0).normalize()).length() < 1e-15);
        assert_eq!(halfway(DVec3::X, -DVec3::X), None);
    }

    #[test]
    fn lobe_is_bounded_for_every_exponent() {
        for n_s in [0.0, 1.0, 8.0, 128.0, 1e4, 1e6] {
            for c in [-1.0, -1e-9, 0.0, 0.3, 0.999, 1.0, 1.0 + 1e-7, f64::NAN] {
                let v = lobe(c, n_s);
                assert!((0.0..=1.0).contains(&v), "c {c} n {n_s}: {v}");
            }
        }
        assert_eq!(lobe(0.5f64, 0.0), 1.0);
        assert_eq!(lobe(0.0f64, 0.0), 1.0);
        assert_eq!(lobe(0.5f64, 2.0), 0.25);
        assert_eq!(lobe(1.0 + 1e-7, 1e6), 1.0);
        // Whole powers by squaring agree with powf to about k ulps (see MAX_WHOLE_POWER).
        for k in [0, 1, 2, 7, 40, 128, 256] {
            for c in [0.0f32, 0.1, 0.5, 0.93, 0.999, 1.0] {
                let (a, b) = (lobe_with(c, k as f32, Some(k)), lobe(c, k as f32));
                let ulps = (k.max(1) as f32) * f32::EPSILON;
                assert!((a - b).abs() <= ulps * b + 1e-38, "{c}^{k}: {a} vs {b}");
            }
        }
    }
}
