//! The river-crossing (RC) world of Robinson, Ellis & Channon (ECAL 2007).
//!
//! Pure logic only: no ROS, no I/O, no clocks. Randomness comes in as an explicit
//! RNG so that an instance is a function of its seed.
//!
//! - [`grid`]: object classes, cells and the 8-neighbourhood (with its fixed order,
//!   which is also the planner's tie-break order).
//! - [`maps`]: the three training maps and the Fig. 5 map, and seeded instances of them.
//! - [`episode`]: the episode rules as a state machine driven by decisions and moves,
//!   so the in-process runner and the world node apply exactly the same rules.
//! - [`wire`]: the world's types as `rc_msgs` messages, checked on the way in.
//! - [`session`]: the world node's side of the lockstep protocol, as a pure state
//!   machine from received messages to messages to send.

pub mod episode;
pub mod grid;
pub mod maps;
pub mod session;
pub mod wire;

pub use episode::{
    Action, AnimatState, Episode, EpisodeError, EpisodeRules, Event, Outcome, Phase, Request,
    StepOrder,
};
pub use grid::{Cell, Class, Grid, GridError, NEIGHBOURS};
pub use maps::{Instance, MapConfig, MapError, MapKind, WallConfig, WallTrigger};
