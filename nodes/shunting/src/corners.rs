//! Which diagonal steps a grid allows: the animat's moves cut corners, a robot's do not.
//!
//! The paper's animat moves to any of its 8 neighbours that is free, so a diagonal step
//! may pass between two blocked cells or round the corner of one. A robot of a cell's
//! width cannot, and the planners robot users compare with (nav2's grid planners, the
//! Moving AI benchmarks and their scenarios' optimal lengths) allow a diagonal step only
//! where both cells beside it are free. [`Corners::Avoid`] applies that rule to the
//! field itself (the connection between the two diagonal cells is removed, in Eq. 1 as
//! in the moves), so gradient ascent never meets a step it may not take.

use rc_lattice::NEIGHBOURS;
use serde::{Deserialize, Serialize};

/// Whether a diagonal step may pass the corner of a cell that blocks.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Corners {
    /// Any step between free cells: the animat's moves, the paper's.
    #[default]
    Cut,
    /// A diagonal step only where both cells beside it are free.
    Avoid,
}

/// For each cell of a `width` x `height` grid (row-major), bit `k` set where the step to
/// `NEIGHBOURS[k]` is a diagonal that passes a cell for which `blocks` holds; `None` under
/// [`Corners::Cut`], where no step is removed.
pub fn removed_steps(
    corners: Corners,
    width: usize,
    height: usize,
    blocks: impl Fn(usize) -> bool,
) -> Option<Vec<u8>> {
    if corners == Corners::Cut {
        return None;
    }
    let mut masks = vec![0u8; width * height];
    for y in 0..height {
        for x in 0..width {
            let mut m = 0u8;
            // Diagonal k (odd) lies between the orthogonal steps k - 1 and k + 1.
            for k in [1usize, 3, 5, 7] {
                let beside = |j: usize| {
                    let (dx, dy) = NEIGHBOURS[j % 8];
                    let (nx, ny) = (x as i64 + dx as i64, y as i64 + dy as i64);
                    nx >= 0
                        && ny >= 0
                        && nx < width as i64
                        && ny < height as i64
                        && blocks(ny as usize * width + nx as usize)
                };
                if beside(k - 1) || beside(k + 1) {
                    m |= 1 << k;
                }
            }
            masks[y * width + x] = m;
        }
    }
    Some(masks)
}

/// Whether the step to `NEIGHBOURS[k]` is allowed from the cell whose mask (from
/// [`removed_steps`]) is `mask`.
pub fn allowed(mask: Option<&[u8]>, cell: usize, k: usize) -> bool {
    mask.is_none_or(|m| m[cell] >> k & 1 == 0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_diagonal_beside_a_blocked_cell_is_removed_both_ways() {
        // . # .
        // . . .
        // . . .
        let blocked = [false, true, false, false, false, false, false, false, false];
        assert_eq!(removed_steps(Corners::Cut, 3, 3, |i| blocked[i]), None);
        let m = removed_steps(Corners::Avoid, 3, 3, |i| blocked[i]).unwrap();
        let m = Some(&m[..]);
        // (0, 0) to (1, 1) south-east passes (1, 0): removed, and back from (1, 1)
        // north-west.
        assert!(!allowed(m, 0, 3));
        assert!(!allowed(m, 4, 7));
        // (2, 0) to (1, 1) south-west passes (1, 0) too; (1, 1) to (2, 2) passes nothing.
        assert!(!allowed(m, 2, 5));
        assert!(allowed(m, 4, 3));
        // Orthogonal steps are never removed.
        assert!((0..9).all(|i| [0, 2, 4, 6].iter().all(|&k| allowed(m, i, k))));
    }
}
