//! The square lattice the suite's grids live on: a [`Cell`] and its 8-neighbourhood
//! ([`NEIGHBOURS`]), in the fixed order that is also gradient ascent's tie-break order.
//! Below both the river-crossing vocabulary (`rc_core`) and the shunting field
//! (`rc_shunting`), which share nothing else.
//!
//! ```
//! use rc_lattice::{Cell, NEIGHBOURS};
//!
//! let c = Cell::new(3, 4);
//! let north = Cell::new(3, 3);
//! assert!(c.is_neighbour(north));
//! assert_eq!(NEIGHBOURS[0], (0, -1));
//! assert_eq!(c.to_string(), "(3, 4)");
//! ```

#![warn(missing_docs)]

use serde::{Deserialize, Serialize};

/// A grid cell: `x` is the column (0 = left), `y` the row (0 = top).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct Cell {
    /// The column, from 0 at the left.
    pub x: u16,
    /// The row, from 0 at the top.
    pub y: u16,
}

/// `(x, y)`, as messages and errors show a cell.
impl std::fmt::Display for Cell {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "({}, {})", self.x, self.y)
    }
}

impl Cell {
    /// The cell in column `x`, row `y`.
    pub const fn new(x: u16, y: u16) -> Cell {
        Cell { x, y }
    }

    /// Chebyshev distance: the number of 8-neighbour moves between two cells.
    pub fn chebyshev(self, other: Cell) -> u16 {
        self.x.abs_diff(other.x).max(self.y.abs_diff(other.y))
    }

    /// Whether `other` is one of the 8 cells around this one.
    pub fn is_neighbour(self, other: Cell) -> bool {
        self.chebyshev(other) == 1
    }
}

/// The 8-neighbourhood as (dx, dy), clockwise from north. This order is a contract:
/// the planner breaks ties between equally active neighbours by taking the first in it.
pub const NEIGHBOURS: [(i8, i8); 8] = [
    (0, -1),  // N
    (1, -1),  // NE
    (1, 0),   // E
    (1, 1),   // SE
    (0, 1),   // S
    (-1, 1),  // SW
    (-1, 0),  // W
    (-1, -1), // NW
];
