//! The Blinn exponent that matches a Phong exponent (slide "Simplified Specular Reflection"): the
//! angle between N and H is about half the angle φ between V and R, so `(N·H)^n'` needs a larger
//! exponent than `(V·R)^n` for a highlight of the same size — the classic rule is `n' = 4n`, from
//! `cos φ ≈ 1 − φ²/2` and `(1 − φ²/8)^{4n} ≈ (1 − φ²/2)^n` near the highlight's centre, exact only
//! where L, V and N lie in one plane.
//!
//! [`blinn_for_phong`] fits `n'` for the actual light and viewer: it samples the visible
//! hemisphere of a sphere seen along V (as the sphere widgets draw it), evaluates both lobes in
//! f64 at every lit sample, and minimises the RMSE between them over `n'` (a scan in log n'
//! followed by golden-section search). The error of the fit and of the rule `4n` come with it.

use super::specular::{halfway, lobe, reflect};
use glam::DVec3;
use serde::Serialize;

/// The fitted exponent and how well each candidate matches.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, ts_rs::TS)]
pub struct Fit {
    /// The Phong exponent n.
    pub phong_ns: f64,
    /// The fitted Blinn exponent n' and the RMSE of `(N·H)^n'` against `(V·R)^n` over the lit
    /// samples.
    pub blinn_ns: f64,
    pub rmse: f64,
    /// The classic rule: `4n` and its RMSE.
    pub classic_ns: f64,
    pub classic_rmse: f64,
    /// The same exponent `n` unchanged, and its RMSE.
    pub same_rmse: f64,
    /// `n'/n` (4 for the classic rule; 0 when n = 0).
    pub factor: f64,
    /// Lit samples compared.
    pub samples: u64,
}

/// Largest exponent the fit considers (the largest accepted `n_s`).
const MAX: f64 = super::MAX_EXPONENT;

/// The cosines of both lobes at the lit samples of a `grid × grid` sampling of the disc.
fn cosines(l: DVec3, v: DVec3, grid: u32) -> Vec<(f64, f64)> {
    let (l, v) = (l.normalize_or_zero(), v.normalize_or_zero());
    // A frame with V as its z axis: the disc seen along V.
    let (a, b) = v.any_orthonormal_pair();
    let mut out = Vec::new();
    let g = grid.max(1);
    for j in 0..g {
        for i in 0..g {
            let x = 2.0 * (i as f64 + 0.5) / g as f64 - 1.0;
            let y = 2.0 * (j as f64 + 0.5) / g as f64 - 1.0;
            let d = x * x + y * y;
            if d > 1.0 {
                continue;
            }
            let n = a * x + b * y + v * (1.0 - d).sqrt();
            if n.dot(l) <= 0.0 {
                continue;
            }
            let h = halfway(l, v).map_or(0.0, |h| n.dot(h));
            out.push((v.dot(reflect(l, n)), h));
        }
    }
    out
}

fn rmse(samples: &[(f64, f64)], phong: &[f64], n_blinn: f64) -> f64 {
    if samples.is_empty() {
        return 0.0;
    }
    let sum: f64 = samples
        .iter()
        .zip(phong)
        .map(|(&(_, cb), &p)| (lobe(cb, n_blinn) - p).powi(2))
        .sum();
    (sum / samples.len() as f64).sqrt()
}

/// Fits the Blinn exponent to the Phong exponent `phong_ns` (clamped to [0, 10⁶]) for the light
/// direction `l` and view direction `v` over a `grid × grid` sampling of the visible hemisphere.
///
/// Degenerate cases: `n = 0` gives `n' = 0` (both lobes are 1 everywhere); no lit sample (light
/// from behind) gives `n' = 4n` with zero errors; `L = −V` has no halfway vector, its Blinn lobe is
/// 0 and the fit takes the largest exponent that keeps the error least.
pub fn blinn_for_phong(phong_ns: f64, l: DVec3, v: DVec3, grid: u32) -> Fit {
    let n = if phong_ns.is_finite() {
        phong_ns.clamp(0.0, MAX)
    } else {
        0.0
    };
    let samples = cosines(l, v, grid);
    let phong: Vec<f64> = samples.iter().map(|&(cp, _)| lobe(cp, n)).collect();
    let err = |nb: f64| rmse(&samples, &phong, nb);
    let classic_ns = (4.0 * n).min(MAX);
    let mut best = (0.0, err(0.0));
    if n > 0.0 && !samples.is_empty() {
        // A scan over log n' from n/16 to 64n, then golden-section search between the best scan
        // point's neighbours (the error is smooth and unimodal there).
        let (lo, hi) = ((n / 16.0).max(1e-3).ln(), (64.0 * n).min(MAX).ln());
        let steps = 48;
        let at = |k: usize| (lo + (hi - lo) * k as f64 / steps as f64).exp();
        let k_best = (0..=steps)
            .min_by(|&a, &b| err(at(a)).total_cmp(&err(at(b))))
            .unwrap_or(0);
        let (mut a, mut b) = (
            at(k_best.saturating_sub(1)).ln(),
            at((k_best + 1).min(steps)).ln(),
        );
        let phi = (5f64.sqrt() - 1.0) / 2.0;
        for _ in 0..60 {
            let (c, d) = (b - phi * (b - a), a + phi * (b - a));
            if err(c.exp()) < err(d.exp()) {
                b = d;
            } else {
                a = c;
            }
        }
        for cand in [((a + b) / 2.0).exp(), at(k_best), classic_ns, n] {
            let e = err(cand);
            if e < best.1 || (e == best.1 && best.0 == 0.0) {
                best = (cand, e);
            }
        }
    } else if samples.is_empty() {
        best = (classic_ns, 0.0);
    }
    Fit {
        phong_ns: n,
        blinn_ns: best.0,
        rmse: best.1,
        classic_ns,
        classic_rmse: err(classic_ns),
        same_rmse: err(n),
        factor: if n > 0.0 { best.0 / n } else { 0.0 },
        samples: samples.len() as u64,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn head_on_the_classic_rule_holds_for_sharp_highlights() {
        // L = V: the plane of L, V and N contains every sample's N, so V·R = cos 2α and N·H = cos α,
        // and for a sharp highlight (α small) cos^n 2α ≈ cos^{4n} α.
        let fit = blinn_for_phong(200.0, DVec3::Z, DVec3::Z, 96);
        assert!((fit.factor - 4.0).abs() < 0.15, "{fit:?}");
        assert!(fit.rmse <= fit.classic_rmse && fit.rmse < fit.same_rmse);
        assert!(fit.rmse < 2e-3, "{fit:?}");
    }

    #[test]
    fn the_fit_is_no_worse_than_any_exponent_a_fine_scan_finds() {
        let l = DVec3::new(0.6, 0.3, 0.75);
        let v = DVec3::Z;
        for n in [2.0, 16.0, 100.0] {
            let fit = blinn_for_phong(n, l, v, 48);
            // An independent brute force over a fine ladder of exponents.
            let samples = cosines(l, v, 48);
            let phong: Vec<f64> = samples.iter().map(|s| s.0.max(0.0).powf(n)).collect();
            let brute = (0..4000)
                .map(|k| n / 16.0 * (1024f64).powf(k as f64 / 3999.0))
                .map(|nb| {
                    let s: f64 = samples
                        .iter()
                        .zip(&phong)
                        .map(|(c, p)| (c.1.max(0.0).powf(nb) - p).powi(2))
                        .sum();
                    (s / samples.len() as f64).sqrt()
                })
                .fold(f64::INFINITY, f64::min);
            assert!(fit.rmse <= brute + 1e-9, "n {n}: {} vs {brute}", fit.rmse);
            assert!(fit.rmse <= fit.classic_rmse + 1e-15);
            assert!(fit.factor > 1.0, "{fit:?}");
        }
    }

    #[test]
    fn degenerate_configurations_are_finite() {
        let z = blinn_for_phong(0.0, DVec3::X, DVec3::Z, 16);
        assert_eq!((z.blinn_ns, z.rmse), (0.0, 0.0));
        let behind = blinn_for_phong(10.0, -DVec3::Z, DVec3::Z, 16);
        assert_eq!(
            (behind.samples, behind.blinn_ns, behind.rmse),
            (0, 40.0, 0.0)
        );
        for (n, l, v) in [
            (1e6, DVec3::Z, DVec3::Z),
            (f64::NAN, DVec3::X, DVec3::Z),
            (50.0, DVec3::ZERO, DVec3::Z),
            (5.0, DVec3::new(1.0, 0.0, -1.0), DVec3::new(-1.0, 0.0, 1.0)),
        ] {
            let f = blinn_for_phong(n, l, v, 16);
            for x in [f.blinn_ns, f.rmse, f.classic_rmse, f.same_rmse, f.factor] {
                assert!(x.is_finite() && x >= 0.0, "{f:?}");
            }
        }
    }
}
