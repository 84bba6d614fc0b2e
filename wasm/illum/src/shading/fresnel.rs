//! Fresnel's laws of reflection (slide "Fresnel Specular Reflection Coefficient"): the fraction
//! `W(θ)` of light a surface reflects specularly as a function of the angle of incidence θ, for
//! unpolarized light. Exact for dielectrics (glass, water, diamond: real refractive indices,
//! total internal reflection past the critical angle when light leaves the denser medium) and
//! for conductors (metals: complex indices `n + ik`, per colour channel), with Schlick's
//! approximation `R₀ + (1 − R₀)(1 − cos θ)⁵` beside them. Written once for f32 and f64.

use super::real::Real;
use serde::{Deserialize, Serialize};

/// A complex number, just enough for the conductor's Fresnel equations.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Complex<S: Real> {
    re: S,
    im: S,
}

impl<S: Real> Complex<S> {
    fn new(re: S, im: S) -> Self {
        Complex { re, im }
    }
    fn real(re: S) -> Self {
        Complex { re, im: S::ZERO }
    }
    fn add(self, o: Self) -> Self {
        Complex::new(self.re + o.re, self.im + o.im)
    }
    fn sub(self, o: Self) -> Self {
        Complex::new(self.re - o.re, self.im - o.im)
    }
    fn mul(self, o: Self) -> Self {
        Complex::new(
            self.re * o.re - self.im * o.im,
            self.re * o.im + self.im * o.re,
        )
    }
    fn norm_sqr(self) -> S {
        self.re * self.re + self.im * self.im
    }
    fn div(self, o: Self) -> Self {
        let d = o.norm_sqr();
        Complex::new(
            (self.re * o.re + self.im * o.im) / d,
            (self.im * o.re - self.re * o.im) / d,
        )
    }
    /// The principal square root (real part ≥ 0), in the form that avoids cancellation:
    /// `t = √((|z| + |re|)/2)`, then the other part as `im/(2t)`.
    fn sqrt(self) -> Self {
        let half = S::from_f64(0.5);
        let m = self.norm_sqr().sqrt();
        if m == S::ZERO {
            return Complex::real(S::ZERO);
        }
        let abs_re = if self.re < S::ZERO { -self.re } else { self.re };
        let t = ((m + abs_re) * half).sqrt();
        let two_t = t + t;
        if self.re >= S::ZERO {
            Complex::new(t, self.im / two_t)
        } else {
            let im = if self.im < S::ZERO { -t } else { t };
            let abs_im = if self.im < S::ZERO { -self.im } else { self.im };
            Complex::new(abs_im / two_t, im)
        }
    }
}

/// `cos θ` clamped to [0, 1] (a NaN to 0): light at or past grazing incidence counts as grazing.
fn clamp_cos<S: Real>(c: S) -> S {
    if c > S::ZERO {
        if c < S::ONE {
            c
        } else {
            S::ONE
        }
    } else {
        S::ZERO
    }
}

/// The unpolarized reflectance of the interface from a medium of index `n1` into one of index
/// `n2` (both real, > 0), for light arriving at `cos θ_i = cos_i`:
/// `R = (r_s² + r_p²)/2` with `r_s = (n₁cos θ_i − n₂cos θ_t)/(n₁cos θ_i + n₂cos θ_t)` and
/// `r_p = (n₂cos θ_i − n₁cos θ_t)/(n₂cos θ_i + n₁cos θ_t)`, Snell's `n₁ sin θ_i = n₂ sin θ_t`.
///
/// Degenerate cases: past the critical angle (`n1 > n2`) the reflection is total, `R = 1`; at
/// grazing incidence `R = 1`; equal indices are no interface, `R = 0`; `cos_i` is clamped to
/// [0, 1]. The result always lies in [0, 1].
pub fn dielectric<S: Real>(cos_i: S, n1: S, n2: S) -> S {
    let c = clamp_cos(cos_i);
    if n1 == n2 {
        return S::ZERO;
    }
    // sin²θ_i as (1 − c)(1 + c): no cancellation near normal incidence.
    let sin2_i = (S::ONE - c) * (S::ONE + c);
    let ratio = n1 / n2;
    let sin2_t = ratio * ratio * sin2_i;
    if !sin2_t.is_finite() || sin2_t >= S::ONE || c == S::ZERO {
        return S::ONE;
    }
    let cos_t = (S::ONE - sin2_t).sqrt();
    let rs = (n1 * c - n2 * cos_t) / (n1 * c + n2 * cos_t);
    let rp = (n2 * c - n1 * cos_t) / (n2 * c + n1 * cos_t);
    let r = (rs * rs + rp * rp) * S::from_f64(0.5);
    clamp_cos(r)
}

/// The s- and p-polarized amplitude coefficients `(r_s, r_p)` of [`dielectric`] (for plots of
/// the Brewster angle, where `r_p = 0`). Past the critical angle both are ±1.
pub fn dielectric_polarized<S: Real>(cos_i: S, n1: S, n2: S) -> (S, S) {
    let c = clamp_cos(cos_i);
    let sin2_t = (n1 / n2) * (n1 / n2) * (S::ONE - c) * (S::ONE + c);
    if !sin2_t.is_finite() || sin2_t >= S::ONE || c == S::ZERO {
        return (S::ONE, S::ONE);
    }
    let cos_t = (S::ONE - sin2_t).sqrt();
    (
        (n1 * c - n2 * cos_t) / (n1 * c + n2 * cos_t),
        (n2 * c - n1 * cos_t) / (n2 * c + n1 * cos_t),
    )
}

/// The unpolarized reflectance of a conductor of complex index `n + ik` seen from a dielectric of
/// index `n1`, at `cos θ_i = cos_i`: the same two amplitudes as for a dielectric with the complex
/// relative index `η = (n + ik)/n₁` and `cos θ_t = √(1 − sin²θ_i/η²)`.
///
/// `k = 0` gives the dielectric's answer (total reflection included); grazing incidence gives 1;
/// the result lies in [0, 1] for `n, k ≥ 0`.
pub fn conductor<S: Real>(cos_i: S, n1: S, n: S, k: S) -> S {
    let c = clamp_cos(cos_i);
    if c == S::ZERO {
        return S::ONE;
    }
    let eta = Complex::new(n / n1, k / n1);
    let sin2_i = Complex::real((S::ONE - c) * (S::ONE + c));
    let cos_t = Complex::real(S::ONE).sub(sin2_i.div(eta.mul(eta))).sqrt();
    let ci = Complex::real(c);
    let rs = ci.sub(eta.mul(cos_t)).div(ci.add(eta.mul(cos_t)));
    let rp = eta.mul(ci).sub(cos_t).div(eta.mul(ci).add(cos_t));
    clamp_cos((rs.norm_sqr() + rp.norm_sqr()) * S::from_f64(0.5))
}

/// Schlick's reflectance at normal incidence of a dielectric interface: `R₀ = ((n₁ − n₂)/(n₁ + n₂))²`.
pub fn schlick_r0<S: Real>(n1: S, n2: S) -> S {
    let r = (n1 - n2) / (n1 + n2);
    r * r
}

/// Schlick's approximation `R₀ + (1 − R₀)(1 − cos θ)⁵` of [`dielectric`]. When the light leaves
/// the denser medium (`n1 > n2`) the cosine is the transmitted angle's, and past the critical
/// angle the answer is 1, as the exact reflectance is.
pub fn schlick<S: Real>(cos_i: S, n1: S, n2: S) -> S {
    let mut c = clamp_cos(cos_i);
    if n1 > n2 {
        let sin2_t = (n1 / n2) * (n1 / n2) * (S::ONE - c) * (S::ONE + c);
        if !sin2_t.is_finite() || sin2_t >= S::ONE {
            return S::ONE;
        }
        c = (S::ONE - sin2_t).sqrt();
    }
    schlick_with_r0(c, schlick_r0(n1, n2))
}

/// `R₀ + (1 − R₀)(1 − cos θ)⁵` for a given `R₀` (a metal's from its normal-incidence reflectance).
pub fn schlick_with_r0<S: Real>(cos: S, r0: S) -> S {
    let m = S::ONE - clamp_cos(cos);
    let m2 = m * m;
    r0 + (S::ONE - r0) * m2 * m2 * m
}

/// Media with tabulated indices: dielectrics by their refractive index, metals by their complex
/// index at red, green and blue (about 650, 550 and 450 nm; values from measured optical
/// constants as commonly tabulated for rendering).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, ts_rs::TS)]
#[serde(rename_all = "snake_case")]
pub enum Medium {
    #[default]
    None,
    Glass,
    Water,
    Diamond,
    Gold,
    Silver,
    Aluminium,
    Copper,
}

impl Medium {
    pub const ALL: [Medium; 7] = [
        Medium::Glass,
        Medium::Water,
        Medium::Diamond,
        Medium::Gold,
        Medium::Silver,
        Medium::Aluminium,
        Medium::Copper,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Medium::None => "none",
            Medium::Glass => "glass",
            Medium::Water => "water",
            Medium::Diamond => "diamond",
            Medium::Gold => "gold",
            Medium::Silver => "silver",
            Medium::Aluminium => "aluminium",
            Medium::Copper => "copper",
        }
    }

    /// The complex index `(n, k)` per channel (k = 0 for dielectrics); `None` for no medium.
    pub fn index(self) -> Option<([f64; 3], [f64; 3])> {
        let grey = |n: f64| ([n; 3], [0.0; 3]);
        Some(match self {
            Medium::None => return None,
            Medium::Glass => grey(1.5),
            Medium::Water => grey(1.333),
            Medium::Diamond => grey(2.418),
            Medium::Gold => ([0.143, 0.374, 1.442], [3.983, 2.385, 1.603]),
            Medium::Silver => ([0.155, 0.117, 0.138], [4.828, 3.122, 2.147]),
            Medium::Aluminium => ([1.657, 0.880, 0.521], [9.224, 6.270, 4.837]),
            Medium::Copper => ([0.200, 0.924, 1.102], [3.912, 2.452, 2.142]),
        })
    }

    pub fn is_metal(self) -> bool {
        self.index().is_some_and(|(_, k)| k[0] > 0.0)
    }

    /// `W(θ)` per channel for light arriving from air (index 1) at `cos θ`: exact. 0 for no
    /// medium.
    pub fn reflectance<S: Real>(self, cos_i: S) -> [S; 3] {
        let Some((n, k)) = self.index() else {
            return [S::ZERO; 3];
        };
        std::array::from_fn(|c| {
            let (n, k) = (S::from_f64(n[c]), S::from_f64(k[c]));
            if k == S::ZERO {
                dielectric(cos_i, S::ONE, n)
            } else {
                conductor(cos_i, S::ONE, n, k)
            }
        })
    }

    /// Schlick's `W(θ)` per channel from air: `R₀` from the exact normal-incidence reflectance.
    pub fn schlick<S: Real>(self, cos_i: S) -> [S; 3] {
        let r0 = self.reflectance(S::ONE);
        std::array::from_fn(|c| schlick_with_r0(cos_i, r0[c]))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The Fresnel equations written out in f64 from the angles (not the cosines), the textbook
    /// form with Snell's law: an independent check of the cosine forms above.
    fn by_angles(theta_i: f64, n1: f64, n2: f64) -> f64 {
        let s = n1 / n2 * theta_i.sin();
        if s >= 1.0 {
            return 1.0;
        }
        let theta_t = s.asin();
        if theta_i == 0.0 {
            let r = (n1 - n2) / (n1 + n2);
            return r * r;
        }
        let rs = -(theta_i - theta_t).sin() / (theta_i + theta_t).sin();
        let rp = (theta_i - theta_t).tan() / (theta_i + theta_t).tan();
        (rs * rs + rp * rp) / 2.0
    }

    #[test]
    fn dielectric_matches_the_angle_form() {
        for (n1, n2) in [
            (1.0, 1.5),
            (1.0, 1.333),
            (1.0, 2.418),
            (1.5, 1.0),
            (1.333, 1.0),
        ] {
            for deg in [0.0, 5.0, 20.0, 40.0, 41.0, 48.0, 60.0, 75.0, 85.0, 89.0] {
                let t: f64 = f64::to_radians(deg);
                let got = dielectric(t.cos(), n1, n2);
                let want = by_angles(t, n1, n2);
                assert!(
                    (got - want).abs() < 1e-12,
                    "{n1}→{n2} at {deg}°: {got} vs {want}"
                );
            }
        }
        // Normal incidence of glass: 4 %.
        assert!((dielectric(1.0f64, 1.0, 1.5) - 0.04).abs() < 1e-15);
    }

    #[test]
    fn total_internal_reflection_and_the_brewster_angle() {
        // Glass to air: critical angle asin(1/1.5) ≈ 41.81°.
        let crit = (1.0f64 / 1.5).asin();
        assert!(dielectric((crit - 1e-6).cos(), 1.5, 1.0) < 1.0);
        assert_eq!(dielectric((crit + 1e-6).cos(), 1.5, 1.0), 1.0);
        assert_eq!(schlick((crit + 1e-6).cos(), 1.5, 1.0), 1.0);
        // Brewster: tan θ_B = n2/n1, where the p-polarized reflection vanishes.
        let brewster = (1.5f64).atan();
        let (rs, rp) = dielectric_polarized(brewster.cos(), 1.0, 1.5);
        assert!(rp.abs() < 1e-15, "{rp}");
        assert!(rs.abs() > 0.3);
    }

    #[test]
    fn conductors_reduce_to_dielectrics_and_match_the_normal_incidence_formula() {
        for deg in [0.0, 30.0, 60.0, 89.0] {
            let c: f64 = f64::to_radians(deg).cos();
            assert!((conductor(c, 1.0, 1.5, 0.0) - dielectric(c, 1.0, 1.5)).abs() < 1e-13);
            assert!((conductor(c, 1.5, 1.0, 0.0) - dielectric(c, 1.5, 1.0)).abs() < 1e-13);
        }
        // R(0) = ((n − 1)² + k²)/((n + 1)² + k²).
        let (n, k) = (0.143, 3.983);
        let want = ((n - 1.0f64).powi(2) + k * k) / ((n + 1.0f64).powi(2) + k * k);
        assert!((conductor(1.0, 1.0, n, k) - want).abs() < 1e-14);
        // Gold reflects red more than blue, and every metal near grazing reflects almost all.
        let gold = Medium::Gold.reflectance(1.0f64);
        assert!(gold[0] > gold[2] + 0.3, "{gold:?}");
        for m in Medium::ALL {
            for c in Medium::reflectance(m, 0.001f64) {
                assert!(c > 0.97, "{m:?}: {c}");
            }
        }
    }

    #[test]
    fn grazing_extreme_and_degenerate_inputs_are_bounded() {
        for m in Medium::ALL {
            for c in [-1.0, 0.0, 1e-12, 0.0017, 0.5, 1.0, 1.5, f64::NAN] {
                for v in m.reflectance(c).into_iter().chain(m.schlick(c)) {
                    assert!((0.0..=1.0).contains(&v), "{m:?} at cos {c}: {v}");
                }
            }
        }
        // Conductors at 89.9°: finite, near 1 and below it.
        let r = conductor(89.9f64.to_radians().cos(), 1.0, 0.155, 4.828);
        assert!(r > 0.99 && r < 1.0, "{r}");
        assert_eq!(dielectric(0.7, 1.2, 1.2), 0.0);
        assert_eq!(Medium::None.reflectance(0.5), [0.0; 3]);
    }

    #[test]
    fn schlick_is_close_to_exact_for_glass_and_the_f32_path_agrees() {
        let mut worst = 0f64;
        for k in 0..=900 {
            let c = (k as f64 / 10.0).to_radians().cos();
            worst = worst.max((schlick(c, 1.0, 1.5) - dielectric(c, 1.0, 1.5)).abs());
            let lo = dielectric(c as f32, 1.0, 1.5) as f64;
            assert!((lo - dielectric(c, 1.0, 1.5)).abs() < 1e-6);
            let lo = conductor(c as f32, 1.0, 0.143, 3.983) as f64;
            assert!((lo - conductor(c, 1.0, 0.143, 3.983)).abs() < 1e-5);
        }
        // For glass Schlick's curve stays within 0.04 of the exact one, its worst error lying
        // near grazing incidence (about 0.036 at 85°, from the formulas evaluated separately).
        assert!(worst > 0.03 && worst < 0.04, "{worst}");
    }

    #[test]
    fn complex_square_roots_are_principal() {
        for (re, im) in [
            (4.0f64, 0.0f64),
            (-4.0, 0.0),
            (0.0, 2.0),
            (-3.0, -4.0),
            (1e-300, 1e-300),
        ] {
            let z = Complex::new(re, im);
            let r = z.sqrt();
            assert!(r.re >= 0.0);
            let back = r.mul(r);
            assert!((back.re - re).abs() <= 1e-12 * (1.0 + re.abs()));
            assert!((back.im - im).abs() <= 1e-12 * (1.0 + im.abs()));
        }
    }
}
