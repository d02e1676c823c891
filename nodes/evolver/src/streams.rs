//! Seeded random streams, one per purpose, so that changing how one is used (say, a new
//! mutation operator) does not shift what another draws (say, the map instances).
//!
//! Each stream is ChaCha8 keyed by the run's seed with its own stream number; ChaCha is
//! portable and its output is fixed by its specification, so a seed means the same run on
//! every machine.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rc_world::MapKind;

use crate::config::TOURNAMENT;

/// What a stream is for. The discriminant is the ChaCha stream number.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u64)]
pub enum Purpose {
    /// The initial population's weights.
    Population = 0,
    /// Which animats meet in a tournament, and tie-breaks between equally bad ones.
    Selection = 1,
    /// The map instances of each tournament.
    Maps = 2,
    /// Crossover and mutation.
    Breeding = 3,
    /// Each episode's tie stream (read at a position, never in sequence: [`tie_seed`]).
    MoveTies = 4,
}

/// The random stream for `purpose` of the run seeded `seed`: one ChaCha8 key, a stream
/// per purpose, so that no use of randomness shifts another's.
pub fn stream(seed: u64, purpose: Purpose) -> ChaCha8Rng {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(purpose as u64);
    rng
}

/// The tie stream of contestant `contestant`'s episode on map `map` (curriculum order)
/// in tournament `tournament` (the number applied before it) of the run `seed`: the
/// word at that episode's own position of the [`Purpose::MoveTies`] stream, so it is
/// the same whichever order, process or host the episodes run in, and needs no state.
pub fn tie_seed(seed: u64, tournament: u64, contestant: usize, map: usize) -> u64 {
    let maps = MapKind::TRAINING.len();
    assert!(
        contestant < TOURNAMENT && map < maps,
        "episode index out of range"
    );
    let episode = (u128::from(tournament) * TOURNAMENT as u128 + contestant as u128) * maps as u128
        + map as u128;
    let mut rng = stream(seed, Purpose::MoveTies);
    rng.set_word_pos(2 * episode);
    rng.random()
}

/// A draw from N(0, sigma) by Marsaglia's polar method, with `libm`'s logarithm so the
/// value is the same on every platform (the standard library's `ln` is the C library's).
pub fn normal<R: Rng + ?Sized>(rng: &mut R, sigma: f64) -> f64 {
    loop {
        let u: f64 = rng.random_range(-1.0..1.0);
        let v: f64 = rng.random_range(-1.0..1.0);
        let s = u * u + v * v;
        if s > 0.0 && s < 1.0 {
            return sigma * u * libm::sqrt(-2.0 * libm::log(s) / s);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn streams_differ_by_purpose_and_repeat_by_seed() {
        let a: u64 = stream(7, Purpose::Maps).random();
        let b: u64 = stream(7, Purpose::Maps).random();
        let c: u64 = stream(7, Purpose::Breeding).random();
        let d: u64 = stream(8, Purpose::Maps).random();
        assert_eq!(a, b);
        assert_ne!(a, c);
        assert_ne!(a, d);
    }

    #[test]
    fn tie_seeds_are_the_stream_words_at_each_episodes_position() {
        let mut words = stream(5, Purpose::MoveTies);
        let mut seen = Vec::new();
        for t in 0..2 {
            for c in 0..TOURNAMENT {
                for m in 0..3 {
                    let want: u64 = words.random();
                    assert_eq!(tie_seed(5, t, c, m), want, "tournament {t} {c} {m}");
                    seen.push(want);
                }
            }
        }
        seen.sort_unstable();
        seen.dedup();
        assert_eq!(seen.len(), 18);
        assert_ne!(tie_seed(6, 0, 0, 0), tie_seed(5, 0, 0, 0));
    }

    #[test]
    fn normal_has_the_asked_spread() {
        let mut rng = stream(1, Purpose::Breeding);
        let n = 200_000;
        let xs: Vec<f64> = (0..n).map(|_| normal(&mut rng, 0.4)).collect();
        let mean = xs.iter().sum::<f64>() / n as f64;
        let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
        assert!(mean.abs() < 0.005, "{mean}");
        assert!((var.sqrt() - 0.4).abs() < 0.005, "{}", var.sqrt());
    }
}
