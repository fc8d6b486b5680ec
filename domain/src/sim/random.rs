//! Seeds and draws: every random number of the simulator comes from a seeded ChaCha8 stream.
//!
//! Each device and each part of a sequence draws from its own stream, derived from the sequence's
//! seed, so a change in how one part draws does not shift the numbers of another. Nothing reads OS
//! entropy: the same seed gives the same recordings natively and in wasm32.

use rand::{Rng as _, SeedableRng as _};
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution as _, StandardNormal};

/// The simulator's generator.
pub(crate) type SimRng = ChaCha8Rng;

/// Tags that keep derived seeds of different purposes apart.
pub(crate) mod tag {
    pub(crate) const USER: u64 = 1;
    pub(crate) const DAY: u64 = 2;
    pub(crate) const SEQUENCE: u64 = 3;
    /// What changes between two sequences of a day.
    pub(crate) const BETWEEN_SEQUENCES: u64 = 4;
    pub(crate) const BEHAVIOUR: u64 = 10;
    pub(crate) const EXO: u64 = 11;
    pub(crate) const ARMBAND: u64 = 12;
    pub(crate) const TRACKER: u64 = 13;
}

/// A seed for a sub-stream: `seed` mixed with each of `parts` in turn.
pub(crate) fn derive_seed(seed: u64, parts: &[u64]) -> u64 {
    parts.iter().fold(splitmix(seed), |state, &part| {
        splitmix(state ^ splitmix(part))
    })
}

/// A generator seeded with `seed`.
pub(crate) fn rng(seed: u64) -> SimRng {
    ChaCha8Rng::seed_from_u64(seed)
}

/// A generator for the sub-stream `parts` of `seed`.
pub(crate) fn sub_rng(seed: u64, parts: &[u64]) -> SimRng {
    rng(derive_seed(seed, parts))
}

/// Uniform in `[lo, hi)`.
pub(crate) fn uniform(rng: &mut SimRng, (lo, hi): (f64, f64)) -> f64 {
    lo + (hi - lo) * rng.random::<f64>()
}

/// Standard normal.
pub(crate) fn normal(rng: &mut SimRng) -> f64 {
    StandardNormal.sample(rng)
}

/// Log-normal with median 1 and log-standard deviation `sigma`.
pub(crate) fn lognormal(rng: &mut SimRng, sigma: f64) -> f64 {
    (sigma * normal(rng)).exp()
}

/// True with probability `p`.
pub(crate) fn chance(rng: &mut SimRng, p: f64) -> bool {
    rng.random::<f64>() < p
}

/// The SplitMix64 finaliser: a bijective mix of 64 bits.
fn splitmix(value: u64) -> u64 {
    let mut z = value.wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derived_seeds_are_stable_and_distinct() {
        assert_eq!(derive_seed(7, &[1, 2]), derive_seed(7, &[1, 2]));
        assert_ne!(derive_seed(7, &[1, 2]), derive_seed(7, &[2, 1]));
        assert_ne!(derive_seed(7, &[1]), derive_seed(8, &[1]));
        assert_ne!(derive_seed(7, &[]), derive_seed(7, &[0]));
    }

    #[test]
    fn draws_have_the_documented_moments() {
        let mut rng = rng(42);
        let n = 20_000;
        let normals: Vec<f64> = (0..n).map(|_| normal(&mut rng)).collect();
        let mean = normals.iter().sum::<f64>() / n as f64;
        let var = normals.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64;
        assert!(mean.abs() < 0.03, "mean {mean}");
        assert!((var - 1.0).abs() < 0.05, "variance {var}");
        let uniforms: Vec<f64> = (0..n).map(|_| uniform(&mut rng, (2.0, 4.0))).collect();
        assert!(uniforms.iter().all(|&u| (2.0..4.0).contains(&u)));
        let mean = uniforms.iter().sum::<f64>() / n as f64;
        assert!((mean - 3.0).abs() < 0.02, "mean {mean}");
        let hits = (0..n).filter(|_| chance(&mut rng, 0.1)).count();
        assert!((1_800..2_200).contains(&hits), "{hits} hits");
    }
}
