//! The decision network's weights, as the GA sees them: one chromosome per neuron, each
//! holding that neuron's input weights (hidden neurons first, then the outputs P, R, S,
//! W, T), all in one flat vector.

use rc_msgs::parameters::{Described, leaves};
use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::network::{INPUTS, OUTPUTS};

/// The network's size. The paper's is 4 hidden neurons and no biases.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct NetworkShape {
    /// Hidden neurons (at least one).
    pub hidden: usize,
    /// Adds one bias weight per neuron (the paper has none).
    pub biases: bool,
}

impl Default for NetworkShape {
    fn default() -> Self {
        NetworkShape {
            hidden: 4,
            biases: false,
        }
    }
}

impl Described for NetworkShape {
    fn descriptions() -> Vec<(String, &'static str)> {
        leaves(&[
            ("hidden", "Hidden neurons of the decision network."),
            ("biases", "One bias weight per neuron (the paper has none)."),
        ])
        .collect()
    }
}

impl NetworkShape {
    /// Inputs of one hidden neuron (with its bias, if any).
    pub fn hidden_fan_in(&self) -> usize {
        INPUTS + usize::from(self.biases)
    }

    /// Inputs of one output neuron: every hidden neuron (and its bias, if any).
    pub fn output_fan_in(&self) -> usize {
        self.hidden + usize::from(self.biases)
    }

    /// Chromosomes, one per neuron: the hidden ones, then the five outputs.
    pub fn chromosomes(&self) -> usize {
        self.hidden + OUTPUTS
    }

    /// Weights in all: the length of a genome of this shape.
    pub fn weights(&self) -> usize {
        self.hidden * self.hidden_fan_in() + OUTPUTS * self.output_fan_in()
    }

    /// The index range of chromosome `k` in the flat weight vector.
    pub fn chromosome(&self, k: usize) -> std::ops::Range<usize> {
        if k < self.hidden {
            let n = self.hidden_fan_in();
            k * n..(k + 1) * n
        } else {
            let start =
                self.hidden * self.hidden_fan_in() + (k - self.hidden) * self.output_fan_in();
            start..start + self.output_fan_in()
        }
    }
}

/// Why weights do not make a genome.
#[derive(Debug, Error, PartialEq)]
pub enum GenomeError {
    /// A shape without hidden neurons.
    #[error("the network needs at least one hidden neuron")]
    NoHidden,
    /// A hidden neuron with the wrong number of weights (per-neuron lists).
    #[error("hidden neuron {neuron} has {got} weights; every hidden neuron needs {INPUTS} (or {} with biases), all the same", INPUTS + 1)]
    HiddenFanIn {
        /// Which hidden neuron.
        neuron: usize,
        /// How many weights it had.
        got: usize,
    },
    /// An output neuron with the wrong number of weights (per-neuron lists).
    #[error(
        "output neuron {neuron} has {got} weights, expected {expected} (one per hidden neuron, plus a bias if the hidden neurons have one)"
    )]
    OutputFanIn {
        /// Which output neuron (P, R, S, W, T).
        neuron: usize,
        /// How many weights it had.
        got: usize,
        /// How many it needs.
        expected: usize,
    },
    /// Not five output neurons.
    #[error("expected {OUTPUTS} output neurons (P, R, S, W, T), got {0}")]
    OutputCount(usize),
    /// A flat weight vector of the wrong length for its shape.
    #[error("the network's shape needs {expected} weights, got {got}")]
    WrongLength {
        /// The shape's number of weights.
        expected: usize,
        /// The vector's.
        got: usize,
    },
    /// A weight that is NaN or infinite.
    #[error("weight {index} is {value}, but weights must be finite")]
    NotFinite {
        /// Its index in the flat vector.
        index: usize,
        /// Its value.
        value: f64,
    },
}

/// A decision network's weights.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "GenomeFile", into = "GenomeFile")]
pub struct Genome {
    shape: NetworkShape,
    weights: Vec<f64>,
}

impl Genome {
    /// A genome of `shape` from its flat weights (chromosome by chromosome, as
    /// [`NetworkShape::chromosome`] lays them out), checked.
    pub fn new(shape: NetworkShape, weights: Vec<f64>) -> Result<Genome, GenomeError> {
        if shape.hidden == 0 {
            return Err(GenomeError::NoHidden);
        }
        if weights.len() != shape.weights() {
            return Err(GenomeError::WrongLength {
                expected: shape.weights(),
                got: weights.len(),
            });
        }
        if let Some((index, &value)) = weights.iter().enumerate().find(|(_, w)| !w.is_finite()) {
            return Err(GenomeError::NotFinite { index, value });
        }
        Ok(Genome { shape, weights })
    }

    /// Builds a genome from per-neuron weight lists: `hidden[k][i]` is input `i`
    /// (g, r, s, w, t, carrying, then the bias if any) of hidden neuron `k`, `output[j][k]`
    /// is hidden neuron `k` (then the bias) of output `j` (P, R, S, W, T).
    pub fn from_neurons(hidden: &[Vec<f64>], output: &[Vec<f64>]) -> Result<Genome, GenomeError> {
        GenomeFile {
            hidden: hidden.to_vec(),
            output: output.to_vec(),
        }
        .try_into()
    }

    /// The network's size.
    pub fn shape(&self) -> NetworkShape {
        self.shape
    }

    /// Every weight, flat.
    pub fn weights(&self) -> &[f64] {
        &self.weights
    }

    /// Every weight, flat, for the GA's mutation (the caller keeps them finite).
    pub fn weights_mut(&mut self) -> &mut [f64] {
        &mut self.weights
    }

    /// Neuron `k`'s input weights.
    pub fn chromosome(&self, k: usize) -> &[f64] {
        &self.weights[self.shape.chromosome(k)]
    }

    /// The hand-written bridge builder: the paper's "correct" strategy (Sect. 3.1) set by
    /// hand, used by tests, benchmarks and demos as a known-good policy.
    ///
    /// Hidden neurons: carrying, on stone, on water, on grass (tanh(1) = 0.76 when on).
    /// - Not carrying, on grass: go for stones (S+), avoid water and traps, resource +.
    /// - On a stone, not carrying: pick it up (P+).
    /// - Carrying: head for the resource through the river (W 0, S 0), avoid traps.
    /// - Carrying, on water: put the stone down (P-), which bridges the cell.
    pub fn bridge_builder() -> Genome {
        let h = |c, s, w, g| vec![g, 0.0, s, w, 0.0, c];
        // Columns: carrying, on stone, on water, on grass.
        let o = |c: f64, s: f64, w: f64, g: f64| vec![c, s, w, g];
        Genome::from_neurons(
            &[
                h(1.0, 0.0, 0.0, 0.0),
                h(0.0, 1.0, 0.0, 0.0),
                h(0.0, 0.0, 1.0, 0.0),
                h(0.0, 0.0, 0.0, 1.0),
            ],
            &[
                o(-0.5, 0.5, -0.5, 0.5),  // P
                o(0.0, 1.0, 1.0, 1.0),    // R
                o(-1.0, 1.0, 0.0, 1.0),   // S
                o(1.0, -1.0, -1.0, -1.0), // W
                o(0.0, -1.0, -1.0, -1.0), // T
            ],
        )
        .expect("the hand-written genome is well-formed")
    }
}

/// The on-disk form: weights grouped per neuron, so a file can be read and edited.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct GenomeFile {
    hidden: Vec<Vec<f64>>,
    output: Vec<Vec<f64>>,
}

impl TryFrom<GenomeFile> for Genome {
    type Error = GenomeError;

    fn try_from(f: GenomeFile) -> Result<Genome, GenomeError> {
        if f.hidden.is_empty() {
            return Err(GenomeError::NoHidden);
        }
        let biases = f.hidden[0].len() == INPUTS + 1;
        let shape = NetworkShape {
            hidden: f.hidden.len(),
            biases,
        };
        for (neuron, w) in f.hidden.iter().enumerate() {
            if w.len() != shape.hidden_fan_in() {
                return Err(GenomeError::HiddenFanIn {
                    neuron,
                    got: w.len(),
                });
            }
        }
        if f.output.len() != OUTPUTS {
            return Err(GenomeError::OutputCount(f.output.len()));
        }
        for (neuron, w) in f.output.iter().enumerate() {
            if w.len() != shape.output_fan_in() {
                return Err(GenomeError::OutputFanIn {
                    neuron,
                    got: w.len(),
                    expected: shape.output_fan_in(),
                });
            }
        }
        Genome::new(
            shape,
            f.hidden.into_iter().chain(f.output).flatten().collect(),
        )
    }
}

impl From<Genome> for GenomeFile {
    fn from(g: Genome) -> GenomeFile {
        let chunks =
            |k: std::ops::Range<usize>| k.map(|k| g.chromosome(k).to_vec()).collect::<Vec<_>>();
        GenomeFile {
            hidden: chunks(0..g.shape.hidden),
            output: chunks(g.shape.hidden..g.shape.chromosomes()),
        }
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_wire_layout_of_a_genome_is_this_shape() {
        for hidden in 1..=20u8 {
            for biases in [false, true] {
                let shape = super::NetworkShape {
                    hidden: hidden as usize,
                    biases,
                };
                // Six inputs (four class one-hots, carrying, a bias when on) to each
                // hidden neuron, each hidden neuron (and a bias) to five outputs.
                let (h, b) = (hidden as usize, usize::from(biases));
                assert_eq!(shape.weights(), h * (6 + b) + 5 * (h + b), "{shape:?}");
            }
        }
    }

    #[test]
    fn json_round_trips_every_weight_bit_for_bit() {
        // Champions travel as JSON files (the demo genome, --genome); a parser that is
        // one ULP off would make a different animat. Weights from scattered bit patterns.
        let shape = NetworkShape::default();
        let mut x: u64 = 0x9e37_79b9_7f4a_7c15;
        let weights: Vec<f64> = (0..shape.weights())
            .map(|_| {
                x ^= x << 13;
                x ^= x >> 7;
                x ^= x << 17;
                (x >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
            })
            .collect();
        let g = Genome::new(shape, weights).unwrap();
        let back: Genome = serde_json::from_str(&serde_json::to_string(&g).unwrap()).unwrap();
        let bits = |g: &Genome| g.weights().iter().map(|w| w.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&back), bits(&g));
    }
    use super::*;

    #[test]
    fn paper_shape_is_9_chromosomes_and_44_weights() {
        let s = NetworkShape::default();
        assert_eq!(s.chromosomes(), 9);
        assert_eq!(s.weights(), 44);
        assert_eq!(s.chromosome(0), 0..6);
        assert_eq!(s.chromosome(3), 18..24);
        assert_eq!(s.chromosome(4), 24..28);
        assert_eq!(s.chromosome(8), 40..44);
        let b = NetworkShape {
            hidden: 4,
            biases: true,
        };
        assert_eq!(b.weights(), 4 * 7 + 5 * 5);
        assert_eq!(b.chromosome(8), 48..53);
    }

    #[test]
    fn json_round_trip_groups_weights_per_neuron() {
        let g = Genome::bridge_builder();
        let text = serde_json::to_string(&g).unwrap();
        assert!(
            text.starts_with("{\"hidden\":[[0.0,0.0,0.0,0.0,0.0,1.0],"),
            "{text}"
        );
        let back: Genome = serde_json::from_str(&text).unwrap();
        assert_eq!(back, g);
    }

    #[test]
    fn malformed_files_are_refused_with_the_reason() {
        let bad = r#"{"hidden":[[0,0,0,0,0,0],[0,0,0]],"output":[[0,0],[0,0],[0,0],[0,0],[0,0]]}"#;
        let e = serde_json::from_str::<Genome>(bad).unwrap_err().to_string();
        assert!(e.contains("hidden neuron 1 has 3 weights"), "{e}");
        let bad = r#"{"hidden":[[0,0,0,0,0,0]],"output":[[0],[0]]}"#;
        let e = serde_json::from_str::<Genome>(bad).unwrap_err().to_string();
        assert!(e.contains("expected 5 output neurons"), "{e}");
        assert!(matches!(
            Genome::new(NetworkShape::default(), vec![f64::NAN; 44]),
            Err(GenomeError::NotFinite { index: 0, .. })
        ));
        assert_eq!(
            Genome::new(NetworkShape::default(), vec![0.0; 43]).unwrap_err(),
            GenomeError::WrongLength {
                expected: 44,
                got: 43
            }
        );
    }
}
