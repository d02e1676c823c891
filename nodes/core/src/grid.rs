//! Object classes, cells and the grid they live on.

use rc_lattice::{Cell, NEIGHBOURS};
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// What occupies a cell. The discriminants are the wire/one-hot order used everywhere
/// (decision-network inputs, messages): grass, resource, stone, water, trap.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
#[repr(u8)]
pub enum Class {
    /// Empty ground: where objects are put, and what a bridged water cell becomes.
    Grass = 0,
    /// The reward: reaching it ends the episode with success.
    Resource = 1,
    /// Can be picked up, carried and put down (on water: a bridge cell).
    Stone = 2,
    /// The river: moving onto it without putting a stone down drowns the animat.
    Water = 3,
    /// Lethal: moving onto it ends the episode.
    Trap = 4,
}

impl Class {
    /// Every class, in code order.
    pub const ALL: [Class; 5] = [
        Class::Grass,
        Class::Resource,
        Class::Stone,
        Class::Water,
        Class::Trap,
    ];

    /// The class's code: its place in [`Class::ALL`], its one-hot input and its wire value.
    pub fn index(self) -> usize {
        self as usize
    }

    /// The class with this index, if any (for decoding external input).
    pub fn from_index(i: usize) -> Option<Class> {
        Class::ALL.get(i).copied()
    }

    /// One letter per class, as in the paper's Fig. 1 (g, r, s, w, t).
    pub fn letter(self) -> char {
        ['g', 'r', 's', 'w', 't'][self.index()]
    }
}

/// The largest side accepted, so that `width * height` and every index fit comfortably.
pub const MAX_SIDE: u16 = 4096;

/// A grid that cannot be made.
#[derive(Debug, Error, PartialEq, Eq)]
pub enum GridError {
    /// A side is 0 or above [`MAX_SIDE`].
    #[error("grid size {width}x{height} is invalid: each side must be between 1 and {MAX_SIDE}")]
    BadSize {
        /// The width asked for.
        width: u32,
        /// The height asked for.
        height: u32,
    },
    /// The cells given are not `width * height`.
    #[error("grid of {width}x{height} needs {expected} cells, got {got}")]
    WrongCellCount {
        /// The grid's width.
        width: u16,
        /// The grid's height.
        height: u16,
        /// `width * height`.
        expected: usize,
        /// The cells given.
        got: usize,
    },
}

/// A rectangular grid of classes, row-major.
#[derive(Clone, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct Grid {
    width: u16,
    height: u16,
    cells: Vec<Class>,
}

impl Grid {
    /// A `width` x `height` grid of `fill`.
    pub fn new(width: u16, height: u16, fill: Class) -> Result<Grid, GridError> {
        check_size(width as u32, height as u32)?;
        Ok(Grid {
            width,
            height,
            cells: vec![fill; width as usize * height as usize],
        })
    }

    /// A grid of `cells`, row-major from the top-left cell.
    pub fn from_cells(width: u16, height: u16, cells: Vec<Class>) -> Result<Grid, GridError> {
        check_size(width as u32, height as u32)?;
        let expected = width as usize * height as usize;
        if cells.len() != expected {
            return Err(GridError::WrongCellCount {
                width,
                height,
                expected,
                got: cells.len(),
            });
        }
        Ok(Grid {
            width,
            height,
            cells,
        })
    }

    /// Parses rows of class letters (`g r s w t`, or `.` for grass), one string per row.
    /// Meant for tests and hand-made maps.
    pub fn parse(rows: &[&str]) -> Result<Grid, String> {
        let height = rows.len();
        let width = rows.first().map_or(0, |r| r.chars().count());
        let mut cells = Vec::with_capacity(width * height);
        for (y, row) in rows.iter().enumerate() {
            if row.chars().count() != width {
                return Err(format!(
                    "row {y} has {} cells, expected {width}",
                    row.chars().count()
                ));
            }
            for (x, ch) in row.chars().enumerate() {
                cells.push(match ch {
                    'g' | '.' => Class::Grass,
                    'r' => Class::Resource,
                    's' => Class::Stone,
                    'w' => Class::Water,
                    't' => Class::Trap,
                    other => return Err(format!("unknown class {other:?} at ({x}, {y})")),
                });
            }
        }
        let w = u16::try_from(width).map_err(|_| "too wide".to_string())?;
        let h = u16::try_from(height).map_err(|_| "too tall".to_string())?;
        Grid::from_cells(w, h, cells).map_err(|e| e.to_string())
    }

    /// Cells across.
    pub fn width(&self) -> u16 {
        self.width
    }

    /// Cells down.
    pub fn height(&self) -> u16 {
        self.height
    }

    /// Cells in all (`width * height`).
    pub fn len(&self) -> usize {
        self.cells.len()
    }

    /// Never true for a grid that was made: each side is at least 1.
    pub fn is_empty(&self) -> bool {
        self.cells.is_empty()
    }

    /// Whether `cell` is inside the grid.
    pub fn contains(&self, cell: Cell) -> bool {
        cell.x < self.width && cell.y < self.height
    }

    /// Row-major index of a cell. The cell must be inside the grid.
    pub fn index(&self, cell: Cell) -> usize {
        debug_assert!(self.contains(cell));
        cell.y as usize * self.width as usize + cell.x as usize
    }

    /// The cell at row-major `index`, the inverse of [`Grid::index`].
    pub fn cell(&self, index: usize) -> Cell {
        Cell::new(
            (index % self.width as usize) as u16,
            (index / self.width as usize) as u16,
        )
    }

    /// The class at `cell`, which must be inside the grid.
    pub fn get(&self, cell: Cell) -> Class {
        self.cells[self.index(cell)]
    }

    /// Puts `class` at `cell`, which must be inside the grid.
    pub fn set(&mut self, cell: Cell, class: Class) {
        let i = self.index(cell);
        self.cells[i] = class;
    }

    /// Every cell's class, row-major.
    pub fn cells(&self) -> &[Class] {
        &self.cells
    }

    /// The in-grid 8-neighbours of `cell`, in [`NEIGHBOURS`] order.
    pub fn neighbours(&self, cell: Cell) -> impl Iterator<Item = Cell> + '_ {
        NEIGHBOURS.iter().filter_map(move |&(dx, dy)| {
            let x = cell.x as i32 + dx as i32;
            let y = cell.y as i32 + dy as i32;
            (x >= 0 && y >= 0 && x < self.width as i32 && y < self.height as i32)
                .then(|| Cell::new(x as u16, y as u16))
        })
    }

    /// How many cells hold `class`.
    pub fn count(&self, class: Class) -> usize {
        self.cells.iter().filter(|&&c| c == class).count()
    }

    /// The grid as rows of class letters (grass as `.`), the inverse of [`Grid::parse`].
    pub fn to_rows(&self) -> Vec<String> {
        self.cells
            .chunks(self.width as usize)
            .map(|row| {
                row.iter()
                    .map(|&c| if c == Class::Grass { '.' } else { c.letter() })
                    .collect()
            })
            .collect()
    }
}

fn check_size(width: u32, height: u32) -> Result<(), GridError> {
    if width == 0 || height == 0 || width > MAX_SIDE as u32 || height > MAX_SIDE as u32 {
        return Err(GridError::BadSize { width, height });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn neighbours_are_clockwise_from_north_and_clipped_at_edges() {
        let g = Grid::new(3, 3, Class::Grass).unwrap();
        let centre: Vec<_> = g.neighbours(Cell::new(1, 1)).collect();
        assert_eq!(
            centre,
            vec![
                Cell::new(1, 0),
                Cell::new(2, 0),
                Cell::new(2, 1),
                Cell::new(2, 2),
                Cell::new(1, 2),
                Cell::new(0, 2),
                Cell::new(0, 1),
                Cell::new(0, 0)
            ]
        );
        let corner: Vec<_> = g.neighbours(Cell::new(0, 0)).collect();
        assert_eq!(
            corner,
            vec![Cell::new(1, 0), Cell::new(1, 1), Cell::new(0, 1)]
        );
    }

    #[test]
    fn parse_round_trips_and_rejects_bad_input() {
        let rows = [".s.w", "t.rw"];
        let g = Grid::parse(&rows).unwrap();
        assert_eq!(g.get(Cell::new(1, 0)), Class::Stone);
        assert_eq!(g.get(Cell::new(0, 1)), Class::Trap);
        assert_eq!(g.to_rows(), rows);
        assert!(Grid::parse(&["..", "."]).unwrap_err().contains("row 1"));
        assert!(Grid::parse(&["x"]).unwrap_err().contains("unknown class"));
        assert_eq!(
            Grid::new(0, 5, Class::Grass).unwrap_err(),
            GridError::BadSize {
                width: 0,
                height: 5
            }
        );
    }
}
