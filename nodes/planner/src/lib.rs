//! The river-crossing task's use of the shunting field (`rc_shunting`): the sign each
//! object class puts into Eq. 1 under the decision network's iota ([`class_signs`]), and
//! the inputs of a whole grid ([`inputs_from_grid`]). The field itself, gradient ascent
//! and the wavefront know nothing of classes; the task's tests of them on the world's
//! maps (navigation, the reference landscapes, the log-space field) are this crate's.
//!
//! ```
//! use rc_core::{Class, ClassIota, Grid, Iota};
//! use rc_lattice::Cell;
//! use rc_planner::inputs_from_grid;
//! use rc_shunting::{Shunting, ShuntingParams, next_cell};
//!
//! // A corridor 5 cells long, the resource at its east end, the animat at the west.
//! let mut grid = Grid::new(5, 1, Class::Grass)?;
//! grid.set(Cell::new(4, 0), Class::Resource);
//! let iota = ClassIota { resource: Iota::Positive, stone: Iota::Zero, water: Iota::Zero, trap: Iota::Zero };
//! let params = ShuntingParams::default();
//! let field = Shunting::new(5, 1, params)?;
//! let mut landscape = field.landscape();
//! let settle = field.settle(&inputs_from_grid(&grid, &iota, &params), &mut landscape);
//! assert!(settle.converged);
//! // Activity spreads from the resource and fades with distance; the animat climbs it.
//! assert!(landscape.get(Cell::new(1, 0)) > landscape.get(Cell::new(0, 0)));
//! assert_eq!(next_cell(&landscape, Cell::new(0, 0), &params, 0), Cell::new(1, 0));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

#![warn(missing_docs)]

mod task;

pub use task::*;
