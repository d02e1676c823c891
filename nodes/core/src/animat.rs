//! What the animat perceives and does: the decision network's input and its
//! pick-up/put-down output, shared by the world's rules, the network and the planner.

use serde::{Deserialize, Serialize};

use crate::grid::Class;

/// The pick-up/put-down output P of the decision network.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Action {
    /// P = 0.
    None,
    /// P = +1: pick up what the animat stands on.
    PickUp,
    /// P = -1: put down what the animat carries.
    PutDown,
}

/// What the animat perceives, the decision network's input: the class underfoot and
/// whether a stone is carried (the `rc_msgs` `AnimatState` message carries it on the wire,
/// with the episode, step and position).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct Percept {
    /// The class of the cell underfoot.
    pub class: Class,
    /// Whether the animat carries a stone.
    pub carrying: bool,
}

impl Percept {
    /// The number of distinct states.
    pub const COUNT: usize = 10;

    /// A dense index in `0..COUNT`: `2 * class + carrying`.
    pub fn index(self) -> usize {
        self.class.index() * 2 + usize::from(self.carrying)
    }
}
