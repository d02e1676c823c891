//! Pictures of worlds and landscapes, one square of [`CELL`] pixels per cell with row 0
//! at the top, as the paper draws them. Used by `evolver figures` and `bag export`; the
//! callers own the files.
//!
//! ```
//! use plotters::prelude::*;
//! use rc_lattice::Cell;
//! use rc_core::{Class, Grid};
//!
//! let mut grid = Grid::new(3, 2, Class::Grass)?;
//! grid.set(Cell::new(2, 0), Class::Resource);
//! let (w, h) = (3 * rc_draw::CELL, 2 * rc_draw::CELL);
//! let mut rgb = vec![0u8; (w * h * 3) as usize];
//! {
//!     let area = BitMapBackend::with_buffer(&mut rgb, (w, h)).into_drawing_area();
//!     rc_draw::draw_grid(&area, &grid, Some(Cell::new(0, 0)))?;
//!     area.present()?;
//! }
//! // The resource's disc is drawn at its cell's centre.
//! let (x, y) = rc_draw::centre(Cell::new(2, 0));
//! let i = ((y as u32 * w + x as u32) * 3) as usize;
//! assert_eq!(rgb[i..i + 3], [235, 180, 0]);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

#![warn(missing_docs)]

use plotters::coord::Shift;
use plotters::prelude::*;
use rc_core::{Class, Grid};
use rc_lattice::Cell;
use rc_shunting::Landscape;

/// Pixels per cell.
pub const CELL: u32 = 22;

/// A drawing area on a bitmap, what every function here draws on.
pub type Area<'a> = DrawingArea<BitMapBackend<'a>, Shift>;

/// A drawing error, as text (plotters' error types are generic over the backend).
#[derive(Debug, thiserror::Error)]
#[error("drawing failed: {0}")]
pub struct DrawError(pub String);

/// What a drawing function returns.
pub type DrawResult = Result<(), DrawError>;

fn text<E: std::fmt::Display>(e: E) -> DrawError {
    DrawError(e.to_string())
}

/// The pixel centre of a cell.
pub fn centre(c: Cell) -> (i32, i32) {
    let half = CELL as i32 / 2;
    (
        c.x as i32 * CELL as i32 + half,
        c.y as i32 * CELL as i32 + half,
    )
}

fn class_colour(c: Class) -> RGBColor {
    match c {
        Class::Water => RGBColor(80, 140, 225),
        Class::Grass | Class::Resource | Class::Stone | Class::Trap => RGBColor(205, 232, 185),
    }
}

/// Draws a world: coloured cells, a square per stone, a cross per trap, a circle for the
/// resource, a ring at the start.
pub fn draw_grid(area: &Area<'_>, grid: &Grid, start: Option<Cell>) -> DrawResult {
    for i in 0..grid.len() {
        let c = grid.cell(i);
        let (x, y) = (c.x as i32 * CELL as i32, c.y as i32 * CELL as i32);
        let (w, k) = (CELL as i32, grid.get(c));
        area.draw(&Rectangle::new(
            [(x, y), (x + w, y + w)],
            class_colour(k).filled(),
        ))
        .map_err(text)?;
        area.draw(&Rectangle::new(
            [(x, y), (x + w, y + w)],
            RGBColor(170, 200, 150),
        ))
        .map_err(text)?;
        let (cx, cy) = (x + w / 2, y + w / 2);
        match k {
            Class::Stone => area
                .draw(&Rectangle::new(
                    [(x + 5, y + 5), (x + w - 5, y + w - 5)],
                    RGBColor(110, 110, 110).filled(),
                ))
                .map_err(text)?,
            Class::Trap => area
                .draw(&Cross::new(
                    (cx, cy),
                    7,
                    RGBColor(200, 30, 30).stroke_width(3),
                ))
                .map_err(text)?,
            Class::Resource => area
                .draw(&Circle::new((cx, cy), 8, RGBColor(235, 180, 0).filled()))
                .map_err(text)?,
            Class::Grass | Class::Water => {}
        }
    }
    if let Some(s) = start {
        area.draw(&Circle::new(centre(s), 7, BLACK.stroke_width(3)))
            .map_err(text)?;
    }
    Ok(())
}

/// A landscape as colour: positive activity on a 12-decade log scale from dark
/// (1e-12 of the peak and below) to yellow (the peak); negative activity purple; zero
/// white.
pub fn draw_landscape(area: &Area<'_>, land: &Landscape) -> DrawResult {
    let peak = land.to_vec().iter().copied().fold(0.0f64, f64::max);
    for y in 0..land.height() {
        for x in 0..land.width() {
            let v = land.get(Cell::new(x, y));
            let colour = if v > 0.0 && peak > 0.0 {
                let t = ((v / peak).log10() / 12.0 + 1.0).clamp(0.0, 1.0);
                RGBColor(
                    (40.0 + 215.0 * t) as u8,
                    (20.0 + 210.0 * t * t) as u8,
                    (90.0 * (1.0 - t)) as u8,
                )
            } else if v < 0.0 {
                RGBColor(120, 60, 170)
            } else {
                WHITE
            };
            let (px, py) = (x as i32 * CELL as i32, y as i32 * CELL as i32);
            area.draw(&Rectangle::new(
                [(px, py), (px + CELL as i32, py + CELL as i32)],
                colour.filled(),
            ))
            .map_err(text)?;
        }
    }
    Ok(())
}

/// A path through cell centres, and the animat (a disc, orange while it carries a
/// stone) at its end.
pub fn draw_path(area: &Area<'_>, path: &[Cell], carrying: bool) -> DrawResult {
    let points: Vec<(i32, i32)> = path.iter().map(|&c| centre(c)).collect();
    area.draw(&PathElement::new(
        points,
        RGBColor(30, 60, 200).stroke_width(2),
    ))
    .map_err(text)?;
    if let Some(&last) = path.last() {
        let colour = if carrying {
            RGBColor(255, 140, 0)
        } else {
            RGBColor(30, 60, 200)
        };
        area.draw(&Circle::new(centre(last), 6, colour.filled()))
            .map_err(text)?;
    }
    Ok(())
}
