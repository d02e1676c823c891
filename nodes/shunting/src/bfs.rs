//! Breadth-first distance maps on the 8-connected grid: the reference the shunting field
//! is compared with, in tests (path lengths) and benchmarks (speed).

use rc_lattice::{Cell, NEIGHBOURS};

use crate::corners::{Corners, allowed, removed_steps};

/// Unreachable cells.
pub const UNREACHABLE: u32 = u32::MAX;

/// Moves from every cell of a `width` x `height` grid to the nearest target, moving only
/// through cells for which `passable` holds (targets count as passable). Row-major,
/// [`UNREACHABLE`] where no path.
///
/// `passable` is asked once per cell; the queue is a plain vector (every cell enters it
/// at most once).
pub fn distances(
    width: u16,
    height: u16,
    targets: impl IntoIterator<Item = Cell>,
    passable: impl Fn(Cell) -> bool,
) -> Vec<u32> {
    let (w, h) = (width as i32, height as i32);
    let len = width as usize * height as usize;
    let mut open = Vec::with_capacity(len);
    for y in 0..height {
        for x in 0..width {
            open.push(passable(Cell::new(x, y)));
        }
    }
    let mut dist = vec![UNREACHABLE; len];
    // Cells as (x, y), so that no index is ever divided back into coordinates.
    let mut queue: Vec<(i32, i32)> = Vec::with_capacity(len);
    for t in targets {
        let i = t.y as usize * width as usize + t.x as usize;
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

/// Shortest 8-connected path lengths to `target` (orthogonal steps 1, diagonal steps
/// sqrt 2, any move between free cells allowed, as the paper's animat moves) on a row-major
/// grid of `blocked` flags; `f64::INFINITY` where unreachable. Dijkstra: the exact
/// reference for path lengths.
pub fn octile_distances(width: u16, height: u16, blocked: &[bool], target: Cell) -> Vec<f64> {
    octile_distances_from(width, height, blocked, Corners::Cut, [target])
}

/// As [`octile_distances`], under `corners`, to the nearest of several targets (which
/// count as free).
pub fn octile_distances_from(
    width: u16,
    height: u16,
    blocked: &[bool],
    corners: Corners,
    targets: impl IntoIterator<Item = Cell>,
) -> Vec<f64> {
    costed_distances_from(width, height, blocked, &[], corners, targets)
}

/// [`octile_distances_from`] where leaving cell `i` costs `1 + costs[i]` times the
/// step's length (`costs` empty: all 0, the same distances to the bit): the cost-aware
/// wavefront on a costmap, as NavFn charges each cell it crosses by its cost.
pub fn costed_distances_from(
    width: u16,
    height: u16,
    blocked: &[bool],
    costs: &[f64],
    corners: Corners,
    targets: impl IntoIterator<Item = Cell>,
) -> Vec<f64> {
    use std::cmp::Reverse;
    let (w, h) = (width as i32, height as i32);
    assert_eq!(blocked.len(), (w * h) as usize, "one flag per cell");
    assert!(
        costs.is_empty() || costs.len() == blocked.len(),
        "one cost per cell, or none"
    );
    let removed = removed_steps(corners, w as usize, h as usize, |i| blocked[i]);
    let mut dist = vec![f64::INFINITY; blocked.len()];
    let mut heap = std::collections::BinaryHeap::new();
    for target in targets {
        let t = (target.y as i32 * w + target.x as i32) as usize;
        dist[t] = 0.0;
        // Distances are non-negative, so their bits order like the numbers.
        heap.push(Reverse((0f64.to_bits(), t)));
    }
    while let Some(Reverse((bits, i))) = heap.pop() {
        let d = f64::from_bits(bits);
        if d > dist[i] {
            continue;
        }
        let (x, y) = ((i as i32) % w, (i as i32) / w);
        for (k, &(dx, dy)) in NEIGHBOURS.iter().enumerate() {
            let (nx, ny) = (x + dx as i32, y + dy as i32);
            if nx < 0 || ny < 0 || nx >= w || ny >= h || !allowed(removed.as_deref(), i, k) {
                continue;
            }
            let j = (ny * w + nx) as usize;
            if blocked[j] {
                continue;
            }
            let length = if dx != 0 && dy != 0 {
                std::f64::consts::SQRT_2
            } else {
                1.0
            };
            // The step from j towards the targets leaves j.
            let step = length * (1.0 + costs.get(j).copied().unwrap_or(0.0));
            if d + step < dist[j] {
                dist[j] = d + step;
                heap.push(Reverse(((d + step).to_bits(), j)));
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
        let rows = ["+.#..", "..#..", "....."];
        let open = |c: Cell| rows[c.y as usize].as_bytes()[c.x as usize] != b'#';
        let d = distances(5, 3, [Cell::new(0, 0)], open);
        #[rustfmt::skip]
        let expect = [
            0, 1, UNREACHABLE, 4, 4,
            1, 1, UNREACHABLE, 3, 4,
            2, 2, 2, 3, 4,
        ];
        assert_eq!(d, expect);
    }

    #[test]
    fn octile_distances_count_diagonals_as_sqrt_2() {
        // . . #
        // . # .
        // . . .
        let blocked = [false, false, true, false, true, false, false, false, false];
        let d = octile_distances(3, 3, &blocked, Cell::new(0, 0));
        let r2 = std::f64::consts::SQRT_2;
        assert_eq!(d[1], 1.0);
        assert_eq!(d[2], f64::INFINITY);
        // Corners may be cut, as the paper's animat moves: (1, 0) to (2, 1) is one diagonal.
        assert_eq!(d[5], 1.0 + r2);
        assert_eq!(d[8], 2.0 + r2);
        // Without cutting corners (1, 0) to (2, 1) is not a step: all the way round.
        let d = octile_distances_from(3, 3, &blocked, Corners::Avoid, [Cell::new(0, 0)]);
        assert_eq!(d[1], 1.0);
        assert_eq!(d[5], 5.0);
        assert_eq!(d[8], 4.0);
        assert_eq!(d[4], f64::INFINITY);
    }
}
