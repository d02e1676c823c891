//! Yang & Meng's shunting neural field as a grid planner, after Robinson, Ellis & Channon
//! (ECAL 2007), Eq. 1:
//!
//! ```text
//! dx_i/dt = -A x_i + I_i + sum_{j in 8-neighbourhood(i)} w_ij [x_j]^+
//! ```
//!
//! - [`ShuntingParams`]: A, E, the weight rule and the convergence rule, validated so that a
//!   setting whose activity would diverge is refused with the reason.
//! - [`Shunting`]: the landscape: settling to the steady state and integrating in time.
//! - [`LogField`]: the same steady state as log-activities, for grids of any size.
//! - [`next_cell`]: gradient ascent, with the tie and plateau rules and the episode's tie
//!   stream.
//! - [`Wavefront`]: a second planner (exact path lengths) with the same contract.
//! - [`Planner`]: one type for either planner.
//! - [`GoalField`]: start-to-goal paths on a general grid, by the field or a wavefront.
//! - [`GridMap`]: the Moving AI `.map`/`.scen` formats and a map and scenario generator.
//! - [`MapFrame`]: planning on a ROS map between two poses (topics and nav2's action).
//! - [`distances`]: a breadth-first distance map, the reference the field is measured against.
//! - [`Corners`]: whether diagonal steps may cut corners (the animat's) or not (a robot's).
//! - [`Dirty`]: sweeps over only the cells that may still change (warm re-settles).
//!
//! The planner node's side of the lockstep protocol is `rc_episode`'s.
//!
//! ```
//! use rc_core::{Cell, Class, ClassIota, Grid, Iota};
//! use rc_planner::{Inputs, Shunting, ShuntingParams, next_cell};
//!
//! // A corridor 5 cells long, the resource at its east end, the animat at the west.
//! let mut grid = Grid::new(5, 1, Class::Grass)?;
//! grid.set(Cell::new(4, 0), Class::Resource);
//! let iota = ClassIota { resource: Iota::Positive, stone: Iota::Zero, water: Iota::Zero, trap: Iota::Zero };
//! let params = ShuntingParams::default();
//! let field = Shunting::new(5, 1, params)?;
//! let mut landscape = field.landscape();
//! let settle = field.settle(&Inputs::from_grid(&grid, &iota, &params), &mut landscape);
//! assert!(settle.converged);
//! // Activity spreads from the resource and fades with distance; the animat climbs it.
//! assert!(landscape.get(Cell::new(1, 0)) > landscape.get(Cell::new(0, 0)));
//! assert_eq!(next_cell(&landscape, Cell::new(0, 0), &params, 0), Cell::new(1, 0));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod ascent;
mod bfs;
mod corners;
mod field;
mod levels;
mod logfield;
mod movingai;
mod occupancy;
mod params;
mod planner;
mod route;
mod scaled;
mod shortcut;
mod wavefront;
mod worklist;

pub use ascent::*;
pub use bfs::*;
pub use corners::*;
pub use field::*;
pub use logfield::*;
pub use movingai::*;
pub use occupancy::*;
pub use params::*;
pub use planner::*;
pub use route::*;
pub use shortcut::*;
pub use wavefront::*;
pub use worklist::*;
