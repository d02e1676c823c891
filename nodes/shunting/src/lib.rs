//! Yang & Meng's shunting neural field on a grid, Eq. 1 of Robinson, Ellis & Channon
//! (ECAL 2007):
//!
//! ```text
//! dx_i/dt = -A x_i + I_i + sum_{j in 8-neighbourhood(i)} w_ij [x_j]^+
//! ```
//!
//! Inputs per cell in (a [`Sign`] each: target, free, obstacle or held), a field out.
//! Nothing here knows what the cells stand for: the river-crossing task's classes become
//! signs in `rc_planner`, occupancy maps in `rc_maps`.
//!
//! - [`ShuntingParams`]: A, E, the weight rule and the convergence rule, validated so that a
//!   setting whose activity would diverge is refused with the reason.
//! - [`Shunting`]: the landscape: settling to the steady state and integrating in time.
//! - [`LogField`]: the same steady state as log-activities, for grids of any size, and its
//!   warm re-settle after a change ([`LogField::resettle`]).
//! - [`next_cell`]: gradient ascent, with the tie and plateau rules and a tie stream
//!   indexed by the move ([`tie_draw`]).
//! - [`Wavefront`]: a second planner (exact path lengths) with the same contract.
//! - [`Planner`]: one type for either planner.
//! - [`distances`], [`octile_distances`]: the breadth-first and Dijkstra references the
//!   field is measured against.
//! - [`Corners`]: whether diagonal steps may cut corners (the paper's animat) or not (a
//!   robot's).
//! - [`Dirty`]: sweeps over only the cells that may still change (warm re-settles).
//!
//! ```
//! use rc_lattice::Cell;
//! use rc_shunting::{Inputs, Shunting, ShuntingParams, Sign, next_cell};
//!
//! // A corridor 5 cells long, the target at its east end, the walker at the west.
//! let params = ShuntingParams::default();
//! let mut inputs = Inputs::zeros(5, 1);
//! inputs.fill_from_signs(&[Sign::Zero, Sign::Zero, Sign::Zero, Sign::Zero, Sign::Positive], params.e);
//! let field = Shunting::new(5, 1, params)?;
//! let mut landscape = field.landscape();
//! assert!(field.settle(&inputs, &mut landscape).converged);
//! // Activity spreads from the target and fades with distance; ascent climbs it.
//! assert!(landscape.get(Cell::new(1, 0)) > landscape.get(Cell::new(0, 0)));
//! assert_eq!(next_cell(&landscape, Cell::new(0, 0), &params, 0), Cell::new(1, 0));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

#![warn(missing_docs)]

mod ascent;
mod bfs;
mod corners;
mod field;
mod levels;
mod logfield;
mod params;
mod planner;
mod scaled;
mod wavefront;
mod worklist;

pub use ascent::*;
pub use bfs::*;
pub use corners::*;
pub use field::*;
pub use logfield::*;
pub use params::*;
pub use planner::*;
pub use wavefront::*;
pub use worklist::*;

/// Inputs from rows of signs, one character a cell: `+` target, `.` free, `-` obstacle,
/// `h` held.
#[cfg(test)]
pub(crate) fn test_inputs(rows: &[&str], e: f64) -> Inputs {
    let (w, h) = (rows[0].len() as u16, rows.len() as u16);
    let signs: Vec<Sign> = rows
        .iter()
        .flat_map(|r| r.bytes())
        .map(|b| match b {
            b'+' => Sign::Positive,
            b'-' => Sign::Negative,
            b'h' => Sign::Held,
            _ => Sign::Zero,
        })
        .collect();
    let mut inputs = Inputs::zeros(w, h);
    inputs.fill_from_signs(&signs, e);
    inputs
}
