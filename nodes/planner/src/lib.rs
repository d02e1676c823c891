//! Yang & Meng's shunting neural field as a grid planner, after Robinson, Ellis & Channon
//! (ECAL 2007), Eq. 1:
//!
//! ```text
//! dx_i/dt = -A x_i + I_i + sum_{j in 8-neighbourhood(i)} w_ij [x_j]^+
//! ```
//!
//! - [`params`]: A, E, the weight rule and the convergence rule, validated so that a
//!   setting whose activity would diverge is refused with the reason.
//! - [`field`]: the landscape: settling to the steady state and integrating in time.
//! - [`logfield`]: the same steady state as log-activities, for grids of any size.
//! - [`ascent`]: gradient ascent, with the tie and plateau rules and the episode's tie
//!   stream.
//! - [`wavefront`]: a second planner (exact path lengths) with the same contract.
//! - [`planner`]: one type for either planner.
//! - [`route`]: start-to-goal paths on a general grid, by the field or a wavefront.
//! - [`movingai`]: the Moving AI `.map`/`.scen` formats and a map and scenario generator.
//! - [`occupancy`]: planning on a ROS map between two poses (topics and nav2's action).
//! - [`bfs`]: a breadth-first distance map, the reference the field is measured against.
//! - [`corners`]: whether diagonal steps may cut corners (the animat's) or not (a robot's).
//! - [`worklist`]: sweeps over only the cells that may still change (warm re-settles).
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

pub mod ascent;
pub mod bfs;
pub mod corners;
pub mod field;
mod levels;
pub mod logfield;
pub mod movingai;
pub mod occupancy;
pub mod params;
pub mod planner;
pub mod route;
mod scaled;
pub mod shortcut;
pub mod wavefront;
pub mod worklist;

pub use ascent::{next_cell, tie_draw};
pub use corners::Corners;
pub use field::{Inputs, Landscape, Settle, Shunting, Sign, class_signs};
pub use logfield::{Activity, LogField, LogSettle};
pub use params::{MoveTies, ParamError, Plateau, ShuntingParams, WeightRule, ZeroIota};
pub use planner::{Planner, PlannerKind};
pub use wavefront::Wavefront;
