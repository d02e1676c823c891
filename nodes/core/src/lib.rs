//! The river-crossing vocabulary that the world, the decision network and the planner
//! share: object classes and the grids they fill, what the animat
//! perceives and does, and iota, the sign of a class's input to the shunting field.
//!
//! Pure data and its rules, no ROS, no I/O; each of `rc_world`, `rc_decision` and
//! `rc_planner` builds on it without importing another; cells and the
//! neighbourhood are `rc_lattice`'s, shared with the field and map planning that know
//! nothing of the task (docs/architecture.md).
//!
//! ```
//! use rc_lattice::Cell;
//! use rc_core::{Class, ClassIota, Grid, Iota};
//!
//! let grid = Grid::parse(&["r.", "ws"])?;
//! assert_eq!(grid.get(Cell::new(0, 1)), Class::Water);
//! // Fig. 2 a of the paper: the resource attracts, the traps repel, the rest is 0.
//! assert_eq!(ClassIota::FIG2_A.get(Class::Resource), Iota::Positive);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

#![warn(missing_docs)]

mod animat;
mod grid;
mod iota;

pub use animat::*;
pub use grid::*;
pub use iota::*;
