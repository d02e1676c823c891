//! Gradient ascent on the landscape.
//!
//! The animat moves to the most active of its in-grid 8-neighbours. Ties go to the first
//! in [`rc_world::NEIGHBOURS`] order (N, NE, E, SE, S, SW, W, NW): deterministic, and
//! reproducible by any planner without a random stream. When no neighbour is more active
//! than the current cell, [`Plateau`] decides: move anyway (default) or stay.

use rc_world::Cell;

use crate::field::Landscape;
use crate::params::Plateau;

/// The next cell from `at`.
pub fn next_cell(land: &Landscape, at: Cell, plateau: Plateau) -> Cell {
    let mut best: Option<(Cell, f64)> = None;
    for (c, v) in land.neighbours(at) {
        if best.is_none_or(|(_, b)| v > b) {
            best = Some((c, v));
        }
    }
    match best {
        None => at, // a 1x1 world has nowhere to go
        Some((c, v)) => {
            if plateau == Plateau::Stay && v <= land.get(at) {
                at
            } else {
                c
            }
        }
    }
}
