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
    let open: Vec<bool> = (0..grid.len()).map(|i| passable(grid.cell(i))).collect();
    let mut dist = vec![UNREACHABLE; grid.len()];
    let mut queue: Vec<u32> = Vec::with_capacity(grid.len());
    for t in targets {
        let i = grid.index(t);
        if dist[i] != 0 {
            dist[i] = 0;
            queue.push(i as u32);
        }
    }
    let mut head = 0;
    while head < queue.len() {
        let i = queue[head] as usize;
        head += 1;
        let (x, y) = ((i as i32) % w, (i as i32) / w);
        let d = dist[i] + 1;
        for &(dx, dy) in &NEIGHBOURS {
            let (nx, ny) = (x + dx as i32, y + dy as i32);
            if nx < 0 || ny < 0 || nx >= w || ny >= h {
                continue;
            }
            let j = (ny * w + nx) as usize;
            if dist[j] == UNREACHABLE && open[j] {
                dist[j] = d;
                queue.push(j as u32);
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
