//! Seeded randomness for every Monte Carlo method of the core (area-light samples, jittered
//! supersampling, Monte Carlo form factors, stochastic radiosity, the path tracer): one small
//! generator, so a seed reproduces a picture bit for bit on every platform.
//!
//! The generator is PCG32 (O'Neill 2014, the XSH-RR output function over a 64-bit LCG): tiny,
//! fast in wasm (no 128-bit arithmetic), statistically sound for rendering, and fully specified
//! by its seed and stream, so native and browser runs draw the same numbers.

/// A PCG32 generator. `Rng::new(seed)` and `Rng::with_stream(seed, stream)` are reproducible;
/// distinct streams of one seed are independent sequences (one per pixel row, tile or patch).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Rng {
    state: u64,
    inc: u64,
}

const MULTIPLIER: u64 = 6_364_136_223_846_793_005;

impl Rng {
    /// The generator of `seed` on stream 0.
    pub fn new(seed: u64) -> Rng {
        Rng::with_stream(seed, 0)
    }

    /// The generator of `seed` on `stream` (any value; streams differ by their odd increment).
    pub fn with_stream(seed: u64, stream: u64) -> Rng {
        let mut r = Rng {
            state: 0,
            inc: (stream << 1) | 1,
        };
        r.next_u32();
        r.state = r.state.wrapping_add(seed);
        r.next_u32();
        r
    }

    /// The next 32 uniformly distributed bits.
    pub fn next_u32(&mut self) -> u32 {
        let old = self.state;
        self.state = old.wrapping_mul(MULTIPLIER).wrapping_add(self.inc);
        let xorshifted = (((old >> 18) ^ old) >> 27) as u32;
        let rot = (old >> 59) as u32;
        xorshifted.rotate_right(rot)
    }

    /// Uniform in `[0, 1)` with 53 random bits (two draws).
    pub fn next_f64(&mut self) -> f64 {
        let hi = (self.next_u32() >> 5) as u64; // 27 bits
        let lo = (self.next_u32() >> 6) as u64; // 26 bits
        ((hi << 26) | lo) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Uniform in `[0, 1)` with 24 random bits (one draw); never rounds up to 1.
    pub fn next_f32(&mut self) -> f32 {
        (self.next_u32() >> 8) as f32 * (1.0 / (1u32 << 24) as f32)
    }

    /// Uniform integer in `[0, n)`; 0 when `n = 0`. Unbiased (rejection of the short tail).
    pub fn below(&mut self, n: u32) -> u32 {
        if n == 0 {
            return 0;
        }
        let threshold = n.wrapping_neg() % n;
        loop {
            let r = self.next_u32();
            if r >= threshold {
                return r % n;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reference_sequence_of_the_pcg32_paper() {
        // pcg32_srandom_r(42, 54) then six draws, as printed by the reference implementation's
        // pcg32-demo: 0xa15c02b7 0x7b47f409 0xba1d3330 0x83d2f293 0xbfa4784b 0xcbed606e.
        let mut r = Rng::with_stream(42, 54);
        let got: Vec<u32> = (0..6).map(|_| r.next_u32()).collect();
        assert_eq!(
            got,
            [0xa15c02b7, 0x7b47f409, 0xba1d3330, 0x83d2f293, 0xbfa4784b, 0xcbed606e]
        );
    }

    #[test]
    fn floats_are_in_the_unit_interval_with_the_right_mean() {
        let mut r = Rng::new(7);
        let n = 100_000;
        let (mut s64, mut s32) = (0.0, 0.0);
        for _ in 0..n {
            let a = r.next_f64();
            let b = r.next_f32();
            assert!((0.0..1.0).contains(&a) && (0.0..1.0).contains(&b));
            s64 += a;
            s32 += b as f64;
        }
        // The mean of n uniforms has standard deviation 1/sqrt(12 n) ≈ 0.0009.
        assert!((s64 / n as f64 - 0.5).abs() < 0.005);
        assert!((s32 / n as f64 - 0.5).abs() < 0.005);
    }

    #[test]
    fn below_is_in_range_and_streams_differ() {
        let mut r = Rng::new(1);
        assert_eq!(r.below(0), 0);
        assert!((0..1000).all(|_| r.below(7) < 7));
        let a: Vec<u32> = (0..4).map(|_| Rng::with_stream(5, 1).next_u32()).collect();
        let b = Rng::with_stream(5, 2).next_u32();
        assert_ne!(a[0], b);
        assert_eq!(a[0], a[1]);
    }
}
