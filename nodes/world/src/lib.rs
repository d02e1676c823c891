//! The river-crossing (RC) world of Robinson, Ellis & Channon (ECAL 2007).
//!
//! Pure logic only: no ROS, no I/O, no clocks. Randomness comes in as an explicit
//! RNG so that an instance is a function of its seed.
//!
//! The vocabulary it shares with the decision network and the planner (classes, cells,
//! grids, percepts, actions) is `rc_core`'s.
//!
//! - [`Instance`]: the three training maps and the Fig. 5 map, and seeded instances of them.
//! - [`Episode`]: the episode rules as a state machine driven by decisions and moves,
//!   so the in-process runner and the world node apply exactly the same rules.
//!
//! The world's types on the wire and the world node's side of the lockstep protocol are
//! `rc_episode`'s, where the world, the decision network and the planner meet.
//!
//! ```
//! use rand::SeedableRng;
//! use rc_core::{Action, Class};
//! use rc_world::{Episode, EpisodeRules, Instance, MapConfig, MapKind, Outcome, Request};
//!
//! // Map 1 from seed 1, played by hand: decide nothing, then stay where the animat is.
//! let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
//! let instance = Instance::generate(MapKind::Bridged, &MapConfig::default(), &mut rng)?;
//! let mut episode = Episode::new(&instance, EpisodeRules::default());
//! while let Request::Decide(percept) = episode.request() {
//!     assert_eq!(percept.class, Class::Grass);
//!     episode.decide(Action::None)?;
//! }
//! assert_eq!(episode.request(), Request::Move);
//! episode.move_to(episode.position())?;
//! // A step that changes nothing would repeat until the limit: the episode ends there.
//! assert_eq!(episode.request(), Request::Done(Outcome::Stalled));
//! assert_eq!(episode.step(), 1);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

#![warn(missing_docs)]

mod episode;
mod maps;

pub use episode::*;
pub use maps::*;
