//! The decision network of Robinson, Ellis & Channon (Fig. 1): a feed-forward network
//! from the animat's state to the iota values of the four object classes and the
//! pick-up/put-down action.
//!
//! - [`iota`]: the three-valued iota and the per-class setting the planner reads.
//! - [`genome`]: the weights, laid out as one chromosome per neuron.
//! - [`network`]: the forward pass and the 10-entry decision table it reduces to.

pub mod genome;
pub mod iota;
pub mod network;
pub mod session;

pub use genome::{Genome, GenomeError, NetworkShape};
pub use iota::{ClassIota, Iota};
pub use network::{Decision, DecisionTable, INPUTS, OUTPUTS};
