//! The steady-state GA's operators (paper, Sect. 2.2).

use rand::Rng;
use rc_decision::{Genome, NetworkShape};

use crate::config::GaParams;
use crate::streams::normal;

/// A random genome: every weight uniform in `[-init_range, init_range]`.
pub fn random_genome<R: Rng + ?Sized>(
    shape: NetworkShape,
    params: &GaParams,
    rng: &mut R,
) -> Genome {
    let r = params.init_range;
    let weights = (0..shape.weights())
        .map(|_| rng.random_range(-r..=r))
        .collect();
    Genome::new(shape, weights).expect("random weights fit the shape and are finite")
}

/// A child of `a` and `b`. Per chromosome (one per neuron): with probability `p_whole` a
/// copy of one parent's, the parent chosen at random; otherwise single-point crossover of
/// both parents' versions, the parent giving the first part chosen at random and the cut
/// uniform over the `len - 1` inner points. Then every weight mutates with probability
/// `p_mutation` by N(0, sigma), clamped to `[-bound, bound]`.
///
/// Draw order (a reproducibility contract): per chromosome, the whole/mix draw, the parent
/// draw, then the cut (mix only); then per weight, the mutation draw and (if it fires) the
/// normal deviate.
pub fn breed<R: Rng + ?Sized>(a: &Genome, b: &Genome, params: &GaParams, rng: &mut R) -> Genome {
    let shape = a.shape();
    debug_assert_eq!(shape, b.shape());
    let mut child = a.clone();
    for k in 0..shape.chromosomes() {
        let range = shape.chromosome(k);
        let whole = rng.random::<f64>() < params.p_whole;
        let (first, second) = if rng.random::<bool>() { (a, b) } else { (b, a) };
        let w = child.weights_mut();
        if whole || range.len() < 2 {
            w[range.clone()].copy_from_slice(first.chromosome(k));
        } else {
            let cut = rng.random_range(1..range.len());
            w[range.start..range.start + cut].copy_from_slice(&first.chromosome(k)[..cut]);
            w[range.start + cut..range.end].copy_from_slice(&second.chromosome(k)[cut..]);
        }
    }
    mutate(&mut child, params, rng);
    child
}

/// Mutates each weight with probability `p_mutation` by N(0, `mutation_sigma`),
/// clamped to `weight_bound`.
pub fn mutate<R: Rng + ?Sized>(genome: &mut Genome, params: &GaParams, rng: &mut R) {
    let bound = params.weight_bound;
    for w in genome.weights_mut() {
        if rng.random::<f64>() < params.p_mutation {
            *w = (*w + normal(rng, params.mutation_sigma)).clamp(-bound, bound);
        }
    }
}

/// Three distinct indices in `0..n` (n >= 3), uniformly.
pub fn pick_three<R: Rng + ?Sized>(n: usize, rng: &mut R) -> [usize; 3] {
    let a = rng.random_range(0..n);
    let mut b = rng.random_range(0..n - 1);
    if b >= a {
        b += 1;
    }
    let mut c = rng.random_range(0..n - 2);
    for lo in [a.min(b), a.max(b)] {
        if c >= lo {
            c += 1;
        }
    }
    [a, b, c]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::streams::{Purpose, stream};

    fn genome(value: f64) -> Genome {
        Genome::new(NetworkShape::default(), vec![value; 44]).unwrap()
    }

    #[test]
    fn children_are_made_of_whole_chromosomes_or_one_cut() {
        let params = GaParams {
            p_mutation: 0.0,
            ..GaParams::default()
        };
        let (a, b) = (genome(0.5), genome(-0.5));
        let mut rng = stream(3, Purpose::Breeding);
        let (mut whole, mut mixed) = (0, 0);
        for _ in 0..2000 {
            let child = breed(&a, &b, &params, &mut rng);
            for k in 0..9 {
                let c = child.chromosome(k);
                let switches = c.windows(2).filter(|p| p[0] != p[1]).count();
                assert!(switches <= 1, "{c:?}");
                if switches == 0 {
                    whole += 1;
                } else {
                    mixed += 1;
                }
            }
        }
        let p_mix = mixed as f64 / (whole + mixed) as f64;
        assert!((p_mix - 0.05).abs() < 0.01, "{p_mix}");
    }

    #[test]
    fn whole_copies_come_from_either_parent() {
        let params = GaParams {
            p_mutation: 0.0,
            p_whole: 1.0,
            ..GaParams::default()
        };
        let mut rng = stream(4, Purpose::Breeding);
        let child = breed(&genome(0.5), &genome(-0.5), &params, &mut rng);
        let from_a = (0..9).filter(|&k| child.chromosome(k)[0] == 0.5).count();
        assert!(from_a > 0 && from_a < 9, "{from_a}");
    }

    #[test]
    fn mutation_rate_spread_and_bound() {
        let params = GaParams {
            p_mutation: 0.1,
            ..GaParams::default()
        };
        let mut rng = stream(5, Purpose::Breeding);
        let (mut changed, mut total, mut sq) = (0usize, 0usize, 0.0);
        for _ in 0..5000 {
            let mut g = genome(0.0);
            mutate(&mut g, &params, &mut rng);
            for &w in g.weights() {
                total += 1;
                assert!((-1.0..=1.0).contains(&w));
                if w != 0.0 {
                    changed += 1;
                    sq += w * w;
                }
            }
        }
        let rate = changed as f64 / total as f64;
        assert!((rate - 0.1).abs() < 0.005, "{rate}");
        // Clamping at 1 trims the tails of N(0, 0.4) only slightly.
        let sd = (sq / changed as f64).sqrt();
        assert!((sd - 0.39).abs() < 0.02, "{sd}");
        // Near the bound, mutations are clamped.
        let mut g = genome(0.99);
        mutate(
            &mut g,
            &GaParams {
                p_mutation: 1.0,
                mutation_sigma: 5.0,
                ..params
            },
            &mut rng,
        );
        assert!(g.weights().iter().all(|w| (-1.0..=1.0).contains(w)));
        assert!(g.weights().iter().any(|&w| w == 1.0 || w == -1.0));
    }

    #[test]
    fn random_genomes_span_the_init_range() {
        let params = GaParams::default();
        let mut rng = stream(6, Purpose::Population);
        let g = random_genome(NetworkShape::default(), &params, &mut rng);
        assert_eq!(g.weights().len(), 44);
        assert!(g.weights().iter().all(|w| (-1.0..=1.0).contains(w)));
        assert!(g.weights().iter().any(|&w| w < -0.5) && g.weights().iter().any(|&w| w > 0.5));
    }

    #[test]
    fn pick_three_is_distinct_and_uniform() {
        let mut rng = stream(7, Purpose::Selection);
        let mut counts = [0usize; 5];
        for _ in 0..30_000 {
            let [a, b, c] = pick_three(5, &mut rng);
            assert!(a != b && b != c && a != c);
            for i in [a, b, c] {
                counts[i] += 1;
            }
        }
        for n in counts {
            assert!((n as f64 / 90_000.0 - 0.2).abs() < 0.01, "{counts:?}");
        }
    }
}
