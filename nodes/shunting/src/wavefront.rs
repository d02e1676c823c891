//! A wavefront planner with the shunting planner's contract: the same inputs (a sign
//! per cell), the same landscape and the same gradient ascent.
//!
//! Its landscape is `1 / (1 + d)`, `d` the exact 8-connected path length (orthogonal
//! steps 1, diagonal sqrt 2, corners may be cut, as the paper's animat moves) from the
//! cell to the nearest target ([`Sign::Positive`](crate::Sign)) through passable cells.
//! Passable are the cells of no external input ([`Sign::Zero`](crate::Sign)).
//! Obstacles ([`Sign::Negative`](crate::Sign)) are never passed and read -1; held cells
//! ([`Sign::Held`](crate::Sign)) are never passed and
//! read 0, as do cells from which no target can be reached. So gradient ascent climbs
//! along a shortest path, steps onto an obstacle only when every neighbour is one, and
//! on a target (1, above every neighbour) follows the [`Plateau`](crate::Plateau) rule
//! exactly as on the shunting field. Where the shunting field adds up the pull of
//! several targets, the wavefront goes to the nearest one.

use std::cmp::Reverse;
use std::collections::BinaryHeap;

use rc_lattice::NEIGHBOURS;

use crate::field::{Inputs, Landscape, Settle, stride};
use crate::params::{ParamError, ShuntingParams};

/// A wavefront planner for one grid size (it reads the tie and plateau rules from
/// `params`; A, E and the weights do not matter to it).
#[derive(Clone, Debug)]
pub struct Wavefront {
    params: ShuntingParams,
    width: u16,
    height: u16,
}

impl Wavefront {
    /// A wavefront for a `width` x `height` grid; `params` are validated as for the
    /// shunting field, whose plateau, tie and corner rules it shares.
    pub fn new(width: u16, height: u16, params: ShuntingParams) -> Result<Wavefront, ParamError> {
        params.validate()?;
        Ok(Wavefront {
            params,
            width,
            height,
        })
    }

    /// The grid size it serves: (width, height).
    pub fn size(&self) -> (u16, u16) {
        (self.width, self.height)
    }

    /// The parameters it was made with.
    pub fn params(&self) -> &ShuntingParams {
        &self.params
    }

    /// Writes the landscape for `inputs` into `out` (Dijkstra from every target at
    /// once). It is exact, so the [`Settle`] says 0 sweeps, converged.
    pub fn settle(&self, inputs: &Inputs, out: &mut Landscape) -> Settle {
        assert_eq!(
            (inputs.width, inputs.height, out.width(), out.height()),
            (self.width, self.height, self.width, self.height),
            "grid size differs from the planner's"
        );
        let s = stride(self.width);
        let (w, h) = (self.width as usize, self.height as usize);
        let input = &inputs.values;
        let interior = |i: usize| {
            let (x, y) = (i % s, i / s);
            x >= 1 && x <= w && y >= 1 && y <= h
        };
        // Padded distances: the border and every impassable cell stay infinite.
        let mut dist = vec![f64::INFINITY; input.len()];
        let mut heap = BinaryHeap::new();
        for (i, &v) in input.iter().enumerate() {
            if v > 0.0 && interior(i) {
                dist[i] = 0.0;
                // Distances are non-negative, so their bits order like the numbers.
                heap.push(Reverse((0f64.to_bits(), i)));
            }
        }
        let steps: Vec<(isize, f64)> = NEIGHBOURS
            .iter()
            .map(|&(dx, dy)| {
                let offset = dy as isize * s as isize + dx as isize;
                let length = if dx != 0 && dy != 0 {
                    std::f64::consts::SQRT_2
                } else {
                    1.0
                };
                (offset, length)
            })
            .collect();
        while let Some(Reverse((bits, i))) = heap.pop() {
            let d = f64::from_bits(bits);
            if d > dist[i] {
                continue;
            }
            for &(offset, length) in &steps {
                let j = i.wrapping_add_signed(offset);
                // Held cells carry input -E, so "no input" is exactly the passable set.
                if input[j] != 0.0 || !interior(j) {
                    continue;
                }
                if d + length < dist[j] {
                    dist[j] = d + length;
                    heap.push(Reverse(((d + length).to_bits(), j)));
                }
            }
        }
        for (i, x) in out.values.iter_mut().enumerate() {
            *x = if !interior(i) {
                0.0
            } else if dist[i].is_finite() {
                1.0 / (1.0 + dist[i])
            } else if input[i] < 0.0 {
                -1.0
            } else {
                0.0
            };
        }
        for &i in &inputs.held {
            out.values[i] = 0.0;
        }
        Settle {
            sweeps: 0,
            converged: true,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ascent::next_cell;
    use crate::params::Plateau;
    use crate::test_inputs;
    use rc_lattice::Cell;

    #[test]
    fn the_landscape_is_one_over_one_plus_the_path_length() {
        // A target, a free cell and an obstacle over a free row whose middle is
        // labelled (a river of iota 0, in the task's terms).
        let rows = ["+.-", "..."];
        let p = ShuntingParams::default();
        let wf = Wavefront::new(3, 2, p).unwrap();
        let mut land = Landscape::zeros(3, 2);
        let s = wf.settle(&test_inputs(&rows, p.e), &mut land);
        assert_eq!(
            s,
            Settle {
                sweeps: 0,
                converged: true
            }
        );
        let r2 = std::f64::consts::SQRT_2;
        // The labelled cell is passed; the obstacle is not; (2, 1) is reached through
        // the labelled cell diagonally.
        let expect = [1.0, 0.5, -1.0, 0.5, 1.0 / (1.0 + r2), 1.0 / (2.0 + r2)];
        assert_eq!(land.to_vec(), expect);
        // Held (as ZeroIota::Insulate makes it) the labelled cell reads 0 and the far
        // cell is reached by cutting the corner past it, from (1, 0).
        wf.settle(&test_inputs(&["+.-", ".h."], p.e), &mut land);
        assert_eq!(land.to_vec(), [1.0, 0.5, -1.0, 0.5, 0.0, 1.0 / (2.0 + r2)]);
    }

    #[test]
    fn gradient_ascent_follows_a_shortest_path_round_a_wall() {
        // The target behind a wall of obstacles with one gap at the bottom.
        let rows = [".-..+", ".-...", ".-...", "....."];
        let p = ShuntingParams {
            plateau: Plateau::Stay,
            ..ShuntingParams::default()
        };
        let wf = Wavefront::new(5, 4, p).unwrap();
        let mut land = Landscape::zeros(5, 4);
        wf.settle(&test_inputs(&rows, p.e), &mut land);
        let mut at = Cell::new(0, 0);
        let mut path = vec![at];
        while at != Cell::new(4, 0) && path.len() < 20 {
            at = next_cell(&land, at, &p, 0);
            path.push(at);
        }
        let cells: Vec<(u16, u16)> = path.iter().map(|c| (c.x, c.y)).collect();
        // Down the left column, diagonally through the gap, then up to the target;
        // ties go to the first neighbour clockwise from north.
        assert_eq!(
            cells,
            [(0, 0), (0, 1), (0, 2), (1, 3), (2, 2), (3, 1), (4, 0)]
        );
        // At the target, Stay holds it there.
        assert_eq!(next_cell(&land, at, &p, 0), at);
    }
}
