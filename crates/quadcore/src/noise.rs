//! Seeded pseudo-random numbers that are bit-identical on every platform: integer arithmetic
//! for the generator, and for the normal sampler only IEEE-754 `+ − × ÷`, `sqrt` (correctly
//! rounded by definition) and the `libm` crate's `log` (pure Rust, compiled into the binary: no
//! C runtime's transcendental functions, whose last bits differ between glibc and msvcrt).
//!
//! - [`SplitMix64`]: Steele, Lea and Flood's 64-bit mixer (*Fast splittable pseudorandom number
//!   generators*, OOPSLA 2014), used only to expand a 64-bit seed into a generator state.
//! - [`Xoshiro256StarStar`]: Blackman and Vigna's xoshiro256** 1.0 (*Scrambled linear
//!   pseudorandom number generators*, 2018), period 2²⁵⁶ − 1, seeded with four SplitMix64
//!   outputs as its authors recommend.
//! - [`Normal`]: standard normal deviates by Marsaglia's polar method (Marsaglia and Bray, 1964):
//!   draw `u, v` uniform in `[−1, 1)` until `0 < s = u² + v² < 1`, then `u·f` and `v·f` with
//!   `f = √(−2 ln s / s)` are two independent N(0, 1) deviates; the second is kept for the next
//!   call.
//!
//! Every state is a plain value (`Copy`, serde), so a model that holds one saves and restores
//! its random stream with the rest of its state.

use serde::{Deserialize, Serialize};

/// SplitMix64: the state advances by the golden-ratio increment [`SplitMix64::GAMMA`] and each
/// output is the state passed through a bijective mixer, so consecutive outputs differ.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct SplitMix64 {
    /// The state `x`: the `k`-th output (from 1) mixes `seed + k·GAMMA` (mod 2⁶⁴).
    pub state: u64,
}

impl SplitMix64 {
    /// The increment, `⌊2⁶⁴/φ⌋` made odd.
    pub const GAMMA: u64 = 0x9e37_79b9_7f4a_7c15;

    pub const fn new(seed: u64) -> Self {
        Self { state: seed }
    }

    /// The next output: `x += GAMMA`, then `z = x`, `z = (z ⊕ z≫30)·M1`, `z = (z ⊕ z≫27)·M2`,
    /// `z ⊕ z≫31` (wrapping products, `M1 = 0xbf58476d1ce4e5b9`, `M2 = 0x94d049bb133111eb`).
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(Self::GAMMA);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
}

/// xoshiro256**: a 256-bit xorshift-rotate linear state `s[0..4]` with the `**` scrambler
/// (`rotl(s₁·5, 7)·9`). Never all zero (the one state it cannot leave).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Xoshiro256StarStar {
    /// The state words `s₀ … s₃`.
    pub s: [u64; 4],
}

impl Xoshiro256StarStar {
    /// The generator whose state is the first four outputs of [`SplitMix64::new`]`(seed)`. Those
    /// four are outputs of a bijection on four distinct states, so at most one is zero: the
    /// state is never all zero, for every seed.
    pub fn from_seed(seed: u64) -> Self {
        let mut sm = SplitMix64::new(seed);
        Self {
            s: [sm.next_u64(), sm.next_u64(), sm.next_u64(), sm.next_u64()],
        }
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        let s = &mut self.s;
        let result = s[1].wrapping_mul(5).rotate_left(7).wrapping_mul(9);
        let t = s[1] << 17;
        s[2] ^= s[0];
        s[3] ^= s[1];
        s[1] ^= s[2];
        s[0] ^= s[3];
        s[2] ^= t;
        s[3] = s[3].rotate_left(45);
        result
    }

    /// Uniform in `[0, 1)` on the grid `k·2⁻⁵³`: the top 53 bits of [`Self::next_u64`] (exact:
    /// a 53-bit integer and a power-of-two scale convert and multiply without rounding).
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
}

/// Standard normal deviates N(0, 1) by the polar method over a [`Xoshiro256StarStar`] stream.
/// The stream is a function of the seed alone: deviate `n` is the same on every platform, and
/// after [`Normal::sample`] has been called `n` times the state is the same too.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Normal {
    /// The uniform source.
    pub rng: Xoshiro256StarStar,
    /// The second deviate of the last accepted pair, returned by the next call.
    pub spare: Option<f64>,
}

impl Normal {
    /// The stream of `seed` ([`Xoshiro256StarStar::from_seed`]).
    pub fn from_seed(seed: u64) -> Self {
        Self {
            rng: Xoshiro256StarStar::from_seed(seed),
            spare: None,
        }
    }

    /// The next N(0, 1) deviate. Uniforms `u = 2·U − 1`, `v = 2·U − 1` (`U` from
    /// [`Xoshiro256StarStar::next_f64`], `u` first) are drawn until `0 < s = u² + v² < 1`
    /// (accepted with probability π/4); the call returns `u·f` and keeps `v·f`,
    /// `f = √(−2 ln s / s)`. Bounded: `u` and `v` are multiples of 2⁻⁵², so `s ≥ 2⁻¹⁰⁴`, and
    /// `|u·f| ≤ √(−2 ln s) < 12.1`.
    pub fn sample(&mut self) -> f64 {
        if let Some(z) = self.spare.take() {
            return z;
        }
        loop {
            let u = 2.0 * self.rng.next_f64() - 1.0;
            let v = 2.0 * self.rng.next_f64() - 1.0;
            let s = u * u + v * v;
            if s > 0.0 && s < 1.0 {
                let f = libm::sqrt(-2.0 * libm::log(s) / s);
                self.spare = Some(v * f);
                return u * f;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // Reference values: an independent implementation of the three algorithms in Python
    // (arbitrary-precision integers masked to 64 bits, `math.log`/`math.sqrt`), written from the
    // papers' definitions, not from this code. SplitMix64(0)'s outputs are also the published
    // test values of the reference C code.

    #[test]
    fn splitmix64_seed_0() {
        let mut sm = SplitMix64::new(0);
        assert_eq!(sm.next_u64(), 0xe220_a839_7b1d_cdaf);
        assert_eq!(sm.next_u64(), 0x6e78_9e6a_a1b9_65f4);
        assert_eq!(sm.next_u64(), 0x06c4_5d18_8009_454f);
    }

    #[test]
    fn xoshiro256starstar_from_splitmix_seeds() {
        let mut x = Xoshiro256StarStar::from_seed(0);
        assert_eq!(x.next_u64(), 0x99ec_5f36_cb75_f2b4);
        assert_eq!(x.next_u64(), 0xbf6e_1f78_4956_452a);
        assert_eq!(x.next_u64(), 0x1a5f_849d_4933_e6e0);
        assert_eq!(x.next_u64(), 0x6aa5_94f1_262d_2d2c);
        let mut x = Xoshiro256StarStar::from_seed(12345);
        assert_eq!(x.next_u64(), 0xbe6a_3637_4160_d49b);
        assert_eq!(x.next_u64(), 0x214a_aa06_37a6_88c6);
    }

    #[test]
    fn uniforms_lie_in_the_unit_interval_on_the_53_bit_grid() {
        let mut x = Xoshiro256StarStar::from_seed(3);
        for _ in 0..10_000 {
            let u = x.next_f64();
            assert!((0.0..1.0).contains(&u));
            assert_eq!(u * (1u64 << 53) as f64, (u * (1u64 << 53) as f64).trunc());
        }
    }

    #[test]
    fn first_normals_of_seed_0_and_7() {
        // The Python reference's values (glibc's correctly rounded `log` there). `libm::log` is
        // accurate to < 1 ulp but not correctly rounded, so a deviate may differ from these in
        // the last bits (the third one of seed 0 does, by 2 ulp): the tolerance allows 1e-15.
        let want0 = [
            0.598_102_648_362_609_4,
            1.463_459_919_220_439_2,
            -0.895_052_553_237_991_4,
            -0.188_062_766_038_874_2,
            -2.415_606_685_712_082,
            1.107_209_416_728_970_6,
        ];
        let want7 = [
            0.964_361_852_725_518_4,
            -1.063_753_197_479_847_5,
            -0.303_930_123_865_656_7,
            -1.098_969_321_001_346_7,
        ];
        for (seed, want) in [(0, &want0[..]), (7, &want7[..])] {
            let mut n = Normal::from_seed(seed);
            for (k, w) in want.iter().enumerate() {
                let z = n.sample();
                assert!(
                    (z - w).abs() < 1e-15,
                    "seed {seed}, deviate {k}: {z} != {w}"
                );
            }
        }
    }

    #[test]
    fn the_stream_of_seed_0_to_the_bit() {
        // What this code gives, on every platform (the win64 build under Wine is compared with
        // linux64 bit for bit): pinned, so that a change of algorithm, draw order, constant or
        // `log` shows here as a changed stream.
        let bits: [u64; 6] = [
            0x3fe3_23a8_2a4b_c9e5,
            0x3ff7_6a54_f2c0_effa,
            0xbfec_a445_408b_789c,
            0xbfc8_1270_d2dd_bad6,
            0xc003_5329_9919_0f0a,
            0x3ff1_b721_38aa_c960,
        ];
        let mut n = Normal::from_seed(0);
        for (k, b) in bits.iter().enumerate() {
            assert_eq!(n.sample().to_bits(), *b, "deviate {k}");
        }
    }

    #[test]
    fn a_copied_state_continues_the_same_stream() {
        let mut a = Normal::from_seed(99);
        a.sample(); // leaves a spare
        let mut b = a;
        for _ in 0..101 {
            assert_eq!(a.sample().to_bits(), b.sample().to_bits());
        }
        assert_ne!(Normal::from_seed(1).sample(), Normal::from_seed(2).sample());
    }

    /// Moments of 200 000 deviates. Tolerances are about 5 standard errors of each estimate
    /// for N(0, 1) (mean: 1/√n ≈ 0.0022; variance: √(2/n) ≈ 0.0032; fourth moment:
    /// √(96/n) ≈ 0.022; P(|z| > 2) = 0.0455: √(p(1−p)/n) ≈ 0.00047), and far below what a wrong
    /// sampler gives: a uniform deviate of variance 1 has fourth moment 1.8 and P(|z| > 2) = 0;
    /// forgetting the −2 in f halves the variance; returning u·f twice correlates neighbours.
    #[test]
    fn moments_are_those_of_a_standard_normal() {
        const N: usize = 200_000;
        let mut n = Normal::from_seed(2024);
        let (mut s1, mut s2, mut s4, mut tail, mut lag1) = (0.0, 0.0, 0.0, 0usize, 0.0);
        let mut prev = 0.0;
        for _ in 0..N {
            let z = n.sample();
            assert!(z.is_finite());
            s1 += z;
            s2 += z * z;
            s4 += z * z * z * z;
            tail += usize::from(z.abs() > 2.0);
            lag1 += z * prev;
            prev = z;
        }
        let nf = N as f64;
        let mean = s1 / nf;
        let var = s2 / nf - mean * mean;
        assert!(mean.abs() < 0.011, "mean {mean}");
        assert!((var - 1.0).abs() < 0.016, "variance {var}");
        assert!((s4 / nf - 3.0).abs() < 0.11, "fourth moment {}", s4 / nf);
        let p = tail as f64 / nf;
        assert!((p - 0.0455).abs() < 0.0024, "P(|z| > 2) = {p}");
        assert!((lag1 / nf).abs() < 0.011, "lag-1 correlation {}", lag1 / nf);
    }
}
