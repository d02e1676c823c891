//! Breadth-first distance maps on the 8-connected grid: the reference the shunting field
//! is compared with, in tests (path lengths) and benchmarks (speed).

use rc_world::{Cell, Grid, NEIGHBOURS};

/// Unreachable cells.
pub const UNREACHABLE: u32 = u32::MAX;

/// Moves from every cell to the nearest target, moving only through cells for which
/// `passable` holds (targets count as passable). Row-major, [`UNREACHABLE`] where no path.
///
/// `passable` is asked once per cell; the queue is a plain vector (every cell enters it
/// at most once).
pub fn distances(
    grid: &Grid,
    targets: impl IntoIterator<Item = Cell>,
    passable: impl Fn(Cell) -> bool,
) -> Vec<u32> {
    let (w, h) = (grid.width() as i32, grid.height() as i32);
    let mut open = Vec::with_capacity(grid.len());
    for y in 0..grid.height() {
        for x in 0..grid.width() {
            open.push(passable(Cell::new(x, y)));
        }
    }
    let mut dist = vec![UNREACHABLE; grid.len()];
    // Cells as (x, y), so that no index is ever divided back into coordinates.
    let mut queue: Vec<(i32, i32)> = Vec::with_capacity(grid.len());
    for t in targets {
        let i = grid.index(t);
        if dist[i] != 0 {
            dist[i] = 0;
            queue.push((t.x as i32, t.y as i32));
        }
    }
    let mut head = 0;
    while head < queue.len() {
        let (x, y) = queue[head];
        head += 1;
        let d = dist[(y * w + x) as usize] + 1;
        for &(dx, dy) in &NEIGHBOURS {
            let (nx, ny) = (x + dx as i32, y + dy as i32);
            if nx < 0 || ny < 0 || nx >= w || ny >= h {
                continue;
            }
            let j = (ny * w + nx) as usize;
            if dist[j] == UNREACHABLE && open[j] {
                dist[j] = d;
                queue.push((nx, ny));
            }
        }
    }
    dist
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distances_round_a_wall() {
        let g = Grid::parse(&["r.t..", "..t..", "....."]).unwrap();
        let d = distances(&g, [Cell::new(0, 0)], |c| g.get(c) != rc_world::Class::Trap);
        #[rustfmt::skip]
        let expect = [
            0, 1, UNREACHABLE, 4, 4,
            1, 1, UNREACHABLE, 3, 4,
            2, 2, 2, 3, 4,
        ];
        assert_eq!(d, expect);
    }
}
