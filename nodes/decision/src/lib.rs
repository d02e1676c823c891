//! The decision network of Robinson, Ellis & Channon (Fig. 1): a feed-forward network
//! from the animat's state to the iota values of the four object classes and the
//! pick-up/put-down action.
//!
//! - [`Genome`]: the weights, laid out as one chromosome per neuron.
//! - [`DecisionTable`]: the forward pass and the 10-entry decision table it reduces to.
//!
//! The decision node's side of the lockstep protocol is `rc_episode`'s.
//!
//! ```
//! use rc_core::{Action, Class, Iota, Percept};
//! use rc_decision::{DecisionTable, Genome, NetworkShape};
//!
//! // The paper's network (4 hidden neurons) with every weight 0: every output is
//! // tanh(0) = 0, inside the threshold, so every iota is 0 and the action is none.
//! let shape = NetworkShape::default();
//! let genome = Genome::new(shape, vec![0.0; shape.weights()])?;
//! let table = DecisionTable::new(&genome);
//! let choice = table.get(Percept { class: Class::Grass, carrying: false });
//! assert_eq!(choice.action, Action::None);
//! assert_eq!(choice.iota.resource, Iota::Zero);
//! # Ok::<(), rc_decision::GenomeError>(())
//! ```

#![warn(missing_docs)]

mod genome;
mod network;

pub use genome::*;
pub use network::*;
