//! Gradient ascent on the landscape.
//!
//! The animat moves to the most active of its in-grid 8-neighbours. Neighbours are
//! scanned in [`rc_world::NEIGHBOURS`] order (N, NE, E, SE, S, SW, W, NW) and a later one
//! displaces the best so far only if it is clearly higher: by more than `tie_tolerance`
//! times the best's magnitude. Activities that a settle leaves different only through
//! its own rounding and convergence noise (as at exact symmetries) therefore count as
//! tied, and a tie goes to the first in that order: deterministic, free of any random
//! stream, and the same for every planner whose error is below the tolerance. When no
//! neighbour is clearly higher than the current cell, [`Plateau`] decides: move to the
//! best neighbour anyway (default) or stay.

use rc_world::Cell;

use crate::field::Landscape;
use crate::params::{Plateau, ShuntingParams};

/// Whether `v` is clearly above `best` under the tie tolerance.
fn clearly_above(v: f64, best: f64, tie: f64) -> bool {
    v > best + tie * best.abs()
}

/// The next cell from `at`.
pub fn next_cell(land: &Landscape, at: Cell, params: &ShuntingParams) -> Cell {
    let tie = params.tie_tolerance;
    let mut best: Option<(Cell, f64)> = None;
    for (c, v) in land.neighbours(at) {
        if best.is_none_or(|(_, b)| clearly_above(v, b, tie)) {
            best = Some((c, v));
        }
    }
    match best {
        None => at, // a 1x1 world has nowhere to go
        Some((c, v)) => {
            if params.plateau == Plateau::Stay && !clearly_above(v, land.get(at), tie) {
                at
            } else {
                c
            }
        }
    }
}
