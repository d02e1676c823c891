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
//! - [`grid_plan`]: start-to-goal paths on a general grid, by the field or a wavefront.
//! - [`wavefront`]: a second planner (exact path lengths) with the same contract.
//! - [`method`]: one type for either planner.
//! - [`logfield`]: the same steady state as log-activities, for grids of any size.
//! - [`movingai`]: the Moving AI `.map`/`.scen` formats and a map and scenario generator.
//! - [`occupancy`]: planning on a ROS map between two poses (topics and nav2's action).
//! - [`navigate`]: gradient ascent, with the tie and plateau rules and the episode's tie
//!   stream.
//! - [`bfs`]: a breadth-first distance map, the reference the field is measured against.

pub mod bfs;
pub mod field;
pub mod grid_plan;
pub mod logfield;
pub mod method;
pub mod movingai;
pub mod navigate;
pub mod occupancy;
pub mod params;
pub mod session;
pub mod wavefront;

pub use field::{HELD, Inputs, Landscape, Settle, Shunting, class_signs};
pub use logfield::{Activity, LogField, LogSettle};
pub use method::{Planner, PlannerKind};
pub use navigate::{next_cell, tie_draw};
pub use params::{MoveTies, ParamError, Plateau, ShuntingParams, WeightRule, ZeroIota};
pub use wavefront::Wavefront;
