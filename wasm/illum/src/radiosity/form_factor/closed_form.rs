//! Closed-form form factors from the literature, the independent references the numerical
//! methods are tested against. Formulas as catalogued in J. R. Howell, *A Catalog of Radiation
//! Heat Transfer Configuration Factors* (configurations B-13, C-11 and C-14; also Siegel and
//! Howell, *Thermal Radiation Heat Transfer*, appendix C).

use std::f64::consts::PI;

/// Two parallel, directly opposed equal rectangles `a × b` at distance `c` (Howell C-11), with
/// `X = a/c`, `Y = b/c`:
/// `F = 2/(π X Y) · [ ln √((1+X²)(1+Y²)/(1+X²+Y²)) + X√(1+Y²) atan(X/√(1+Y²))
///      + Y√(1+X²) atan(Y/√(1+X²)) − X atan X − Y atan Y ]`.
/// Degenerate inputs: `a, b, c` must be positive and finite, otherwise 0.
pub fn parallel_rectangles(a: f64, b: f64, c: f64) -> f64 {
    if !(a > 0.0 && b > 0.0 && c > 0.0 && (a * b / c).is_finite()) {
        return 0.0;
    }
    let (x, y) = (a / c, b / c);
    let (x2, y2) = (x * x, y * y);
    let log_term = 0.5 * (((1.0 + x2) * (1.0 + y2)) / (1.0 + x2 + y2)).ln();
    let s = log_term
        + x * (1.0 + y2).sqrt() * (x / (1.0 + y2).sqrt()).atan()
        + y * (1.0 + x2).sqrt() * (y / (1.0 + x2).sqrt()).atan()
        - x * x.atan()
        - y * y.atan();
    2.0 / (PI * x * y) * s
}

/// From a rectangle of width `w` to a perpendicular rectangle of height `h` sharing its edge of
/// length `l` (Howell C-14), with `W = w/l`, `H = h/l`:
/// `F = 1/(π W) · [ W atan(1/W) + H atan(1/H) − √(H²+W²) atan(1/√(H²+W²))
///      + ¼ ln( (1+W²)(1+H²)/(1+W²+H²) · (W²(1+W²+H²)/((1+W²)(W²+H²)))^{W²}
///               · (H²(1+W²+H²)/((1+H²)(W²+H²)))^{H²} ) ]`.
/// The logarithm is expanded into a sum of logarithms so that large `W²`, `H²` exponents cannot
/// overflow. Positive finite inputs, otherwise 0.
pub fn perpendicular_rectangles(w: f64, h: f64, l: f64) -> f64 {
    if !(w > 0.0 && h > 0.0 && l > 0.0) {
        return 0.0;
    }
    let (ww, hh) = (w / l, h / l);
    let (w2, h2) = (ww * ww, hh * hh);
    let s2 = w2 + h2;
    let log = ((1.0 + w2) * (1.0 + h2) / (1.0 + s2)).ln()
        + w2 * (w2 * (1.0 + s2) / ((1.0 + w2) * s2)).ln()
        + h2 * (h2 * (1.0 + s2) / ((1.0 + h2) * s2)).ln();
    let f = (ww * (1.0 / ww).atan() + hh * (1.0 / hh).atan()
        - s2.sqrt() * (1.0 / s2.sqrt()).atan()
        + 0.25 * log)
        / (PI * ww);
    if f.is_finite() {
        f
    } else {
        0.0
    }
}

/// From a differential area to a parallel rectangle `a × b` at distance `c`, the element on the
/// normal through one corner (Howell B-3), with `X = a/c`, `Y = b/c`:
/// `F = 1/(2π) · [ X/√(1+X²) atan(Y/√(1+X²)) + Y/√(1+Y²) atan(X/√(1+Y²)) ]`.
pub fn point_to_parallel_rectangle_corner(a: f64, b: f64, c: f64) -> f64 {
    if !(a > 0.0 && b > 0.0 && c > 0.0) {
        return 0.0;
    }
    let (x, y) = (a / c, b / c);
    let (sx, sy) = ((1.0 + x * x).sqrt(), (1.0 + y * y).sqrt());
    (x / sx * (y / sx).atan() + y / sy * (x / sy).atan()) / (2.0 * PI)
}

/// From a differential area to a coaxial parallel disk of radius `r` at distance `h`
/// (Howell B-13): `F = r² / (h² + r²)`. Non-positive radius: 0; `h = 0`: 1.
pub fn point_to_coaxial_disk(r: f64, h: f64) -> f64 {
    if r.is_nan() || r <= 0.0 {
        return 0.0;
    }
    let q = h / r;
    1.0 / (1.0 + q * q)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tabulated_values() {
        // Unit cube: opposite faces 0.19982, adjacent faces 0.20004 (Howell's tables), and the
        // six faces' factors from one face sum to 1: 0.19982 + 4 · 0.20004 + 0 = 1.
        let opposite = parallel_rectangles(1.0, 1.0, 1.0);
        let adjacent = perpendicular_rectangles(1.0, 1.0, 1.0);
        assert!((opposite - 0.199825).abs() < 1e-6, "{opposite}");
        assert!((adjacent - 0.200044).abs() < 1e-6, "{adjacent}");
        assert!((opposite + 4.0 * adjacent - 1.0).abs() < 1e-12);
        // Four corner rectangles make one centred rectangle: a point under the centre of a
        // 2 × 2 square at height 1 sees 4 · F(1, 1, 1).
        let centre = 4.0 * point_to_parallel_rectangle_corner(1.0, 1.0, 1.0);
        assert!((centre - 0.5541).abs() < 1e-4, "{centre}");
        assert_eq!(point_to_coaxial_disk(1.0, 0.0), 1.0);
        assert!((point_to_coaxial_disk(1.0, 1.0) - 0.5).abs() < 1e-15);
        assert_eq!(parallel_rectangles(0.0, 1.0, 1.0), 0.0);
        assert!(perpendicular_rectangles(1e-8, 1e8, 1.0).is_finite());
    }
}
