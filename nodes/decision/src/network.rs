//! The forward pass: one-hot state and carrying flag in, five thresholded tanh outputs.
//!
//! The network is a pure function of the animat's state, and there are only ten states,
//! so a genome reduces to a [`DecisionTable`] that is built once per genome. Consulting
//! the network "whenever the state changes" and looking it up at every step are then the
//! same thing.
//!
//! `tanh` comes from `libm` (a port of musl's), not the platform's C library, so that the
//! table, and everything downstream, is bit-identical on every machine.

use rc_core::{Action, Class, Percept};
use serde::{Deserialize, Serialize};

use crate::genome::Genome;
use rc_core::{ClassIota, Iota};

/// Inputs: one-hot class underfoot (g, r, s, w, t) and carrying.
pub const INPUTS: usize = 6;
/// Outputs: P (pick up / put down), then the iota of R, S, W, T.
pub const OUTPUTS: usize = 5;
/// Activations above this resolve to +1, below its negative to -1 (the paper's 0.3).
pub const THRESHOLD: f64 = 0.3;

/// The network's verdict for one percept: the iota values and the action (the `rc_msgs`
/// `Decision` message carries it on the wire, with the episode and seq).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct Choice {
    /// How the planner is to treat each object class.
    pub iota: ClassIota,
    /// What the animat does with a stone.
    pub action: Action,
}

/// The input vector of a state (bias input not included).
pub fn inputs(state: Percept) -> [f64; INPUTS] {
    let mut x = [0.0; INPUTS];
    x[state.class.index()] = 1.0;
    x[5] = if state.carrying { 1.0 } else { 0.0 };
    x
}

fn threshold(activation: f64) -> Iota {
    if activation > THRESHOLD {
        Iota::Positive
    } else if activation < -THRESHOLD {
        Iota::Negative
    } else {
        Iota::Zero
    }
}

/// The raw output activations (after tanh, before thresholding), for inspection.
pub fn activations(genome: &Genome, state: Percept) -> [f64; OUTPUTS] {
    let shape = genome.shape();
    let x = inputs(state);
    let hidden: Vec<f64> = (0..shape.hidden)
        .map(|k| {
            let w = genome.chromosome(k);
            let mut sum: f64 = x.iter().zip(w).map(|(x, w)| x * w).sum();
            if shape.biases {
                sum += w[INPUTS];
            }
            libm::tanh(sum)
        })
        .collect();
    let mut out = [0.0; OUTPUTS];
    for (j, o) in out.iter_mut().enumerate() {
        let w = genome.chromosome(shape.hidden + j);
        let mut sum: f64 = hidden.iter().zip(w).map(|(h, w)| h * w).sum();
        if shape.biases {
            sum += w[shape.hidden];
        }
        *o = libm::tanh(sum);
    }
    out
}

/// The network's decision for one state.
pub fn decide(genome: &Genome, state: Percept) -> Choice {
    let [p, r, s, w, t] = activations(genome, state).map(threshold);
    Choice {
        iota: ClassIota {
            resource: r,
            stone: s,
            water: w,
            trap: t,
        },
        action: match p {
            Iota::Positive => Action::PickUp,
            Iota::Negative => Action::PutDown,
            Iota::Zero => Action::None,
        },
    }
}

/// A genome's decision for each of the ten states.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct DecisionTable {
    entries: [Choice; Percept::COUNT],
}

impl DecisionTable {
    /// The genome's network evaluated once for each of the ten states: what it
    /// decides there, whatever the episode.
    pub fn new(genome: &Genome) -> DecisionTable {
        let mut entries = [Choice {
            iota: ClassIota::ZERO,
            action: Action::None,
        }; Percept::COUNT];
        for class in Class::ALL {
            for carrying in [false, true] {
                let s = Percept { class, carrying };
                entries[s.index()] = decide(genome, s);
            }
        }
        DecisionTable { entries }
    }

    /// The same table with one state's decision replaced (to study a strategy).
    pub fn with(mut self, state: Percept, decision: Choice) -> DecisionTable {
        self.entries[state.index()] = decision;
        self
    }

    /// The decision for `state`.
    pub fn get(&self, state: Percept) -> Choice {
        self.entries[state.index()]
    }

    /// Every (state, decision) pair, in state-index order.
    pub fn iter(&self) -> impl Iterator<Item = (Percept, Choice)> + '_ {
        Class::ALL.into_iter().flat_map(move |class| {
            [false, true].into_iter().map(move |carrying| {
                let s = Percept { class, carrying };
                (s, self.get(s))
            })
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::genome::NetworkShape;
    use Iota::{Negative as N, Positive as P, Zero as Z};

    fn st(class: Class, carrying: bool) -> Percept {
        Percept { class, carrying }
    }

    #[test]
    fn forward_pass_matches_a_hand_computation() {
        // Hidden k has weight 0.1 * (k + 1) from every input; outputs sum hidden with +-1.
        let hidden: Vec<Vec<f64>> = (0..4).map(|k| vec![0.1 * (k + 1) as f64; 6]).collect();
        let output = vec![
            vec![1.0, 1.0, 1.0, 1.0],
            vec![-1.0, -1.0, -1.0, -1.0],
            vec![0.1, 0.0, 0.0, 0.0],
            vec![1.0, -1.0, 0.0, 0.0],
            vec![0.0, 0.0, 0.0, -0.5],
        ];
        let g = Genome::from_neurons(&hidden, &output).unwrap();
        // Grass, carrying: two active inputs, so hidden k sums 0.2 * (k + 1).
        let h: Vec<f64> = (0..4).map(|k| (0.2 * (k + 1) as f64).tanh()).collect();
        let a = activations(&g, st(Class::Grass, true));
        let expect = [
            h.iter().sum::<f64>().tanh(),
            (-h.iter().sum::<f64>()).tanh(),
            (0.1 * h[0]).tanh(),
            (h[0] - h[1]).tanh(),
            (-0.5 * h[3]).tanh(),
        ];
        for (a, e) in a.iter().zip(expect) {
            assert!((a - e).abs() < 1e-15, "{a} vs {e}");
        }
        let d = decide(&g, st(Class::Grass, true));
        assert_eq!(d.action, Action::PickUp);
        assert_eq!(
            d.iota,
            ClassIota {
                resource: N,
                stone: Z,
                water: Z,
                trap: N
            }
        );
    }

    #[test]
    fn thresholds_are_strict_at_0_3() {
        assert_eq!(threshold(0.3), Z);
        assert_eq!(threshold(-0.3), Z);
        assert_eq!(threshold(0.300_000_000_000_1), P);
        assert_eq!(threshold(-0.300_000_000_000_1), N);
    }

    #[test]
    fn zero_weights_give_zero_everything() {
        let g = Genome::new(NetworkShape::default(), vec![0.0; 44]).unwrap();
        for (_, d) in DecisionTable::new(&g).iter() {
            assert_eq!(
                d,
                Choice {
                    iota: ClassIota::ZERO,
                    action: Action::None
                }
            );
        }
    }

    #[test]
    fn biases_act_without_inputs() {
        let shape = NetworkShape {
            hidden: 4,
            biases: true,
        };
        let mut w = vec![0.0; shape.weights()];
        w[shape.chromosome(0).end - 1] = 1.0; // hidden 0 bias
        w[shape.chromosome(4).start] = 1.0; // P from hidden 0
        let g = Genome::new(shape, w).unwrap();
        assert_eq!(decide(&g, st(Class::Water, false)).action, Action::PickUp);
    }

    #[test]
    fn bridge_builder_table_is_the_papers_correct_strategy() {
        let t = DecisionTable::new(&Genome::bridge_builder());
        let d = |c, carrying| t.get(st(c, carrying));
        let seek_stone = ClassIota::FIG2_B;
        let seek_resource = ClassIota::FIG2_A;
        assert_eq!(d(Class::Grass, false).iota, seek_stone);
        assert_eq!(d(Class::Stone, false).action, Action::PickUp);
        assert_eq!(
            d(Class::Grass, true),
            Choice {
                iota: seek_resource,
                action: Action::None
            }
        );
        assert_eq!(
            d(Class::Stone, true),
            Choice {
                iota: seek_resource,
                action: Action::None
            }
        );
        assert_eq!(d(Class::Water, true).action, Action::PutDown);
    }
}
