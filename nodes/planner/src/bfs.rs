//! Breadth-first distance maps on the 8-connected grid: the reference the shunting field
//! is compared with, in tests (path lengths) and benchmarks (speed).

use std::collections::VecDeque;

use rc_world::{Cell, Grid};

/// Unreachable cells.
pub const UNREACHABLE: u32 = u32::MAX;

/// Moves from every cell to the nearest target, moving only through cells for which
/// `passable` holds (targets count as passable). Row-major, [`UNREACHABLE`] where no path.
pub fn distances(
    grid: &Grid,
    targets: impl IntoIterator<Item = Cell>,
    passable: impl Fn(Cell) -> bool,
) -> Vec<u32> {
    let mut dist = vec![UNREACHABLE; grid.len()];
    let mut queue = VecDeque::with_capacity(grid.len());
    for t in targets {
        let i = grid.index(t);
        if dist[i] != 0 {
            dist[i] = 0;
            queue.push_back(t);
        }
    }
    while let Some(c) = queue.pop_front() {
        let d = dist[grid.index(c)] + 1;
        for n in grid.neighbours(c) {
            let j = grid.index(n);
            if dist[j] == UNREACHABLE && passable(n) {
                dist[j] = d;
                queue.push_back(n);
            }
        }
    }
    dist
}
