//! The activity landscape of Eq. 1 on a grid.
//!
//! Arrays are stored with a one-cell border of zeros, so that every interior cell has
//! eight neighbours and the inner loop needs no bounds tests; the border stands for
//! "outside the world", which never has activity.

use rc_lattice::{Cell, NEIGHBOURS};
use serde::{Deserialize, Serialize};

use crate::params::{ParamError, ShuntingParams};

/// What one cell puts into Eq. 1: the sign of its external input (times E), or held at
/// zero activity. A landscape is a function of its cells' signs, so they are also a
/// natural cache key.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[repr(i8)]
pub enum Sign {
    /// Input -E: an obstacle.
    Negative = -1,
    /// No input: activity only from the neighbours.
    Zero = 0,
    /// Input +E: a target.
    Positive = 1,
    /// Pinned at zero activity: neither attracts nor repels, and passes nothing on
    /// (what [`ZeroIota::Insulate`](crate::ZeroIota::Insulate) makes of a labelled cell of no input).
    Held = 2,
}

impl Sign {
    /// Whether activity can spread through the cell (free or a target).
    pub fn conducts(self) -> bool {
        matches!(self, Sign::Zero | Sign::Positive)
    }
}

/// The external input `I_i` of every cell (padded), and the cells held at zero.
#[derive(Clone, Debug, PartialEq)]
pub struct Inputs {
    pub(crate) width: u16,
    pub(crate) height: u16,
    pub(crate) values: Vec<f64>,
    /// Padded indices of the cells held at zero activity.
    pub(crate) held: Vec<usize>,
    any_positive: bool,
}

/// The activity `x_i` of every cell (padded).
#[derive(Clone, Debug, PartialEq)]
pub struct Landscape {
    width: u16,
    height: u16,
    pub(crate) values: Vec<f64>,
    /// Settling's working space: `[x]^+` of every cell, and one row.
    positive: Vec<f64>,
    scratch: Vec<f64>,
}

/// How a settle went.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Settle {
    /// Forward-and-backward sweep pairs done (0 when the steady state is known exactly).
    pub sweeps: u32,
    /// Whether the last sweep pair met the tolerance (false: `max_sweeps` ran out first).
    pub converged: bool,
}

pub(crate) fn stride(width: u16) -> usize {
    width as usize + 2
}

pub(crate) fn padded_index(width: u16, cell: Cell) -> usize {
    (cell.y as usize + 1) * stride(width) + cell.x as usize + 1
}

impl Inputs {
    /// Zero input everywhere.
    pub fn zeros(width: u16, height: u16) -> Inputs {
        Inputs {
            width,
            height,
            values: vec![0.0; stride(width) * (height as usize + 2)],
            held: Vec::new(),
            any_positive: false,
        }
    }

    /// Inputs from one sign per cell (row-major): `sign * E`, or a held cell for
    /// [`Sign::Held`]. The sign image is what a landscape depends on, so it is also the natural
    /// cache key.
    ///
    /// A held cell gets the input `-E` and its activity is set to 0 after settling: a
    /// negative cell passes nothing on (only `[x_j]^+` enters Eq. 1), so every other
    /// cell's steady state is exactly that of a network in which the held cell is pinned
    /// at 0.
    pub fn fill_from_signs(&mut self, signs: &[Sign], e: f64) {
        let w = self.width as usize;
        assert_eq!(signs.len(), w * self.height as usize);
        let mut any = false;
        self.held.clear();
        for (y, row) in signs.chunks(w).enumerate() {
            let start = (y + 1) * stride(self.width) + 1;
            for (k, (v, &sign)) in self.values[start..start + w]
                .iter_mut()
                .zip(row)
                .enumerate()
            {
                if sign == Sign::Held {
                    *v = -e;
                    self.held.push(start + k);
                } else {
                    *v = f64::from(sign as i8) * e;
                    any |= sign == Sign::Positive;
                }
            }
        }
        self.any_positive = any;
    }

    /// The grid size: (width, height).
    pub fn size(&self) -> (u16, u16) {
        (self.width, self.height)
    }

    /// Gives `cell` the external input `value` (and releases it if it was held).
    pub fn set(&mut self, cell: Cell, value: f64) {
        let i = padded_index(self.width, cell);
        self.values[i] = value;
        self.held.retain(|&h| h != i);
        self.any_positive = self.any_positive || value > 0.0;
    }

    /// Whether `cell` is held at zero activity.
    pub fn is_held(&self, cell: Cell) -> bool {
        self.held.contains(&padded_index(self.width, cell))
    }

    fn release_held(&self, x: &mut [f64]) {
        for &i in &self.held {
            x[i] = 0.0;
        }
    }

    /// The external input of `cell`.
    pub fn get(&self, cell: Cell) -> f64 {
        self.values[padded_index(self.width, cell)]
    }
}

impl Landscape {
    /// Zero activity everywhere: the state settling starts from.
    pub fn zeros(width: u16, height: u16) -> Landscape {
        Landscape {
            width,
            height,
            values: vec![0.0; stride(width) * (height as usize + 2)],
            positive: vec![0.0; stride(width) * (height as usize + 2)],
            scratch: vec![0.0; stride(width)],
        }
    }

    /// A landscape with these row-major activities (for tests, and for landscapes that
    /// come from elsewhere). `None` if the count is not `width * height`.
    pub fn from_values(width: u16, height: u16, values: &[f64]) -> Option<Landscape> {
        if values.len() != width as usize * height as usize {
            return None;
        }
        let mut land = Landscape::zeros(width, height);
        for (k, &v) in values.iter().enumerate() {
            let c = Cell::new((k % width as usize) as u16, (k / width as usize) as u16);
            land.values[padded_index(width, c)] = v;
        }
        Some(land)
    }

    /// The grid width in cells.
    pub fn width(&self) -> u16 {
        self.width
    }

    /// The grid height in cells.
    pub fn height(&self) -> u16 {
        self.height
    }

    /// The activity of `cell`.
    pub fn get(&self, cell: Cell) -> f64 {
        self.values[padded_index(self.width, cell)]
    }

    /// Row-major activities without the border.
    pub fn to_vec(&self) -> Vec<f64> {
        let s = stride(self.width);
        (0..self.height as usize)
            .flat_map(|y| {
                self.values[(y + 1) * s + 1..(y + 1) * s + 1 + self.width as usize]
                    .iter()
                    .copied()
            })
            .collect()
    }

    /// The in-grid neighbours of `cell` in [`NEIGHBOURS`] order, with their activity.
    pub fn neighbours(&self, cell: Cell) -> impl Iterator<Item = (Cell, f64)> + '_ {
        NEIGHBOURS.iter().filter_map(move |&(dx, dy)| {
            let x = cell.x as i32 + dx as i32;
            let y = cell.y as i32 + dy as i32;
            (x >= 0 && y >= 0 && x < self.width as i32 && y < self.height as i32).then(|| {
                let c = Cell::new(x as u16, y as u16);
                (c, self.get(c))
            })
        })
    }
}

/// `[v]^+`. Written as a comparison, which compiles to one `maxsd`; `f64::max` also
/// handles NaN, which cannot occur here (inputs and weights are finite), at several
/// instructions more on the hottest line of the suite.
#[inline(always)]
fn positive(v: f64) -> f64 {
    if v > 0.0 { v } else { 0.0 }
}

/// Symmetric sweep pairs until a backward sweep changes no cell by more than `tolerance`
/// times its activity.
///
/// Compiled twice, for the x86-64 baseline and for AVX2 (chosen at run time), because
/// the row sums vectorise four wide with AVX2. Both do the same IEEE operations in the
/// same order (no fused multiply-add is enabled), so the results are bit-identical.
#[multiversion::multiversion(targets("x86_64+avx2"))]
fn sweep_until<'a>(
    b: &mut SweepBuffers<'a>,
    k: &SweepConstants,
    h: usize,
    max_sweeps: u32,
) -> Settle {
    for sweep in 1..=max_sweeps {
        let mut change = Change::default();
        for y in 1..=h {
            sweep_row(b, y, false, k, &mut change);
        }
        for y in (1..=h).rev() {
            sweep_row(b, y, true, k, &mut change);
        }
        if change.excess <= 0.0 {
            return Settle {
                sweeps: sweep,
                converged: true,
            };
        }
    }
    Settle {
        sweeps: max_sweeps,
        converged: false,
    }
}

struct SweepConstants {
    stride: usize,
    width: usize,
    wo: f64,
    wd: f64,
    inv_a: f64,
    omega: f64,
    tolerance: f64,
}

/// The largest amount by which a cell's change in a backward sweep exceeded
/// `tolerance` times its activity (zero or less when converged).
#[derive(Default)]
struct Change {
    excess: f64,
}

/// Working buffers for one row sweep: the activities, their positive parts `[x]^+`
/// (kept beside them so that each is computed once per update, not once per reader),
/// the inputs, and one row of scratch.
struct SweepBuffers<'a> {
    x: &'a mut [f64],
    pos: &'a mut [f64],
    input: &'a [f64],
    base: &'a mut [f64],
}

/// One (over-relaxed) Gauss-Seidel pass over interior row `y`, left to right or right to
/// left. Row `y` is updated in place from its own neighbours and rows `y - 1`, `y + 1`.
///
/// Two passes: the first sums, for every cell of the row (no dependencies, so it
/// pipelines and vectorises), everything except the neighbour updated just before it;
/// the second walks the row along that one dependency: a multiply, an add and a max per
/// cell. (A zebra ordering of rows, which would allow several such chains at once, was
/// measured: it needs about 65% more sweeps, which costs more than it saves.)
#[inline(always)]
fn sweep_row(
    b: &mut SweepBuffers<'_>,
    y: usize,
    backward: bool,
    k: &SweepConstants,
    change: &mut Change,
) {
    let (s, w) = (k.stride, k.width);
    let row = y * s;
    {
        let up = &b.pos[row - s..row];
        let mid = &b.pos[row..row + s];
        let down = &b.pos[row + s..row + 2 * s];
        // Exact-length views so that the loop carries no bounds checks.
        let (ul, uc, ur) = (&up[..w], &up[1..w + 1], &up[2..w + 2]);
        let (dl, dc, dr) = (&down[..w], &down[1..w + 1], &down[2..w + 2]);
        // The row neighbour not yet updated when a cell is: the next one in sweep order.
        let ahead = if backward { &mid[..w] } else { &mid[2..w + 2] };
        let old = &b.x[row + 1..row + 1 + w];
        let inp = &b.input[row + 1..row + 1 + w];
        let out = &mut b.base[..w];
        let (keep, gain) = (1.0 - k.omega, k.omega);
        for j in 0..w {
            let rest = inp[j] * k.inv_a
                + k.wo * (uc[j] + dc[j] + ahead[j])
                + k.wd * (ul[j] + ur[j] + dl[j] + dr[j]);
            out[j] = keep * old[j] + gain * rest;
        }
    }
    let chain = k.omega * k.wo;
    let x = &mut b.x[row + 1..row + 1 + w];
    let pos = &mut b.pos[row + 1..row + 1 + w];
    let base = &b.base[..w];
    let mut prev = 0.0; // the border
    let mut walk = |j: usize| {
        let new = base[j] + chain * prev;
        if backward {
            // Relative to the cell's own activity: the far field, many orders of
            // magnitude below the peak, must be as right as the near field.
            let d = (new - x[j]).abs() - k.tolerance * new.abs();
            if d > change.excess {
                change.excess = d;
            }
        }
        x[j] = new;
        prev = positive(new);
        pos[j] = prev;
    };
    if backward {
        for j in (0..w).rev() {
            walk(j);
        }
    } else {
        for j in 0..w {
            walk(j);
        }
    }
}

/// A shunting network for one grid size and parameter set.
#[derive(Clone, Debug)]
pub struct Shunting {
    params: ShuntingParams,
    width: u16,
    height: u16,
    /// Weights and input pre-divided by A: `x = I/A + (wo/A) orth + (wd/A) diag`.
    wo: f64,
    wd: f64,
    inv_a: f64,
}

impl Shunting {
    /// A network for a `width` x `height` grid, refused if `params` would let activity
    /// diverge or cannot converge ([`ShuntingParams::validate`]).
    pub fn new(width: u16, height: u16, params: ShuntingParams) -> Result<Shunting, ParamError> {
        params.validate()?;
        let (o, d) = params.weights();
        Ok(Shunting {
            params,
            width,
            height,
            wo: o / params.a,
            wd: d / params.a,
            inv_a: 1.0 / params.a,
        })
    }

    /// The grid size this network serves: (width, height).
    pub fn size(&self) -> (u16, u16) {
        (self.width, self.height)
    }

    /// The parameters the network was made with.
    pub fn params(&self) -> &ShuntingParams {
        &self.params
    }

    /// A zero landscape of the network's size, to settle into.
    pub fn landscape(&self) -> Landscape {
        Landscape::zeros(self.width, self.height)
    }

    fn check(&self, w: u16, h: u16) {
        assert_eq!(
            (w, h),
            (self.width, self.height),
            "grid size differs from the network's"
        );
    }

    /// Settles `out` to the steady state of Eq. 1 for `inputs`, from rest (all zero), so
    /// that the result is a function of the inputs alone.
    ///
    /// Method: symmetric Gauss-Seidel, over-relaxed by `relaxation` (a forward then a
    /// backward row-major sweep of `x_i <- (I_i + sum_j w_ij [x_j]^+) / A`), until a
    /// backward sweep changes no cell by more than `tolerance` times its own activity.
    /// Without any positive input the steady state is exactly `I / A` and is written
    /// directly.
    /// Row-major sweeps carry activity across the whole grid in one pass, which is what
    /// makes the far field (activity many orders of magnitude below the peak) right
    /// relative to itself: polynomial methods such as Jacobi or Chebyshev reach a cell
    /// only after as many iterations as it is far from a target.
    pub fn settle(&self, inputs: &Inputs, out: &mut Landscape) -> Settle {
        self.check(inputs.width, inputs.height);
        self.check(out.width, out.height);
        let (w, h) = (self.width as usize, self.height as usize);
        let s = stride(self.width);
        let input = &inputs.values;
        if !inputs.any_positive {
            for (x, i) in out.values.iter_mut().zip(input) {
                *x = i * self.inv_a;
            }
            inputs.release_held(&mut out.values);
            return Settle {
                sweeps: 0,
                converged: true,
            };
        }
        out.values.fill(0.0);
        out.positive.fill(0.0);
        let mut buffers = SweepBuffers {
            x: &mut out.values,
            pos: &mut out.positive,
            input,
            base: &mut out.scratch,
        };
        let k = SweepConstants {
            stride: s,
            width: w,
            wo: self.wo,
            wd: self.wd,
            inv_a: self.inv_a,
            omega: self.params.relaxation,
            tolerance: self.params.tolerance,
        };
        let settle = sweep_until(&mut buffers, &k, h, self.params.max_sweeps);
        inputs.release_held(&mut out.values);
        settle
    }

    /// Advances `state` by `steps` explicit Euler steps of length `dt` (model time), to
    /// show the network's real-time response to a changing world. `dt` is validated
    /// against the stability bound.
    pub fn integrate(
        &self,
        inputs: &Inputs,
        state: &mut Landscape,
        dt: f64,
        steps: u32,
    ) -> Result<(), ParamError> {
        self.params.validate_dt(dt)?;
        self.check(inputs.width, inputs.height);
        self.check(state.width, state.height);
        let (w, h) = (self.width as usize, self.height as usize);
        let s = stride(self.width);
        let (o, d) = self.params.weights();
        let a = self.params.a;
        let mut next = state.values.clone();
        for _ in 0..steps {
            let x = &state.values;
            for y in 1..=h {
                for i in y * s + 1..=y * s + w {
                    let p = positive;
                    let orth = p(x[i - 1]) + p(x[i + 1]) + p(x[i - s]) + p(x[i + s]);
                    let diag =
                        p(x[i - s - 1]) + p(x[i - s + 1]) + p(x[i + s - 1]) + p(x[i + s + 1]);
                    let dx = -a * x[i] + inputs.values[i] + o * orth + d * diag;
                    next[i] = x[i] + dt * dx;
                }
            }
            inputs.release_held(&mut next);
            std::mem::swap(&mut state.values, &mut next);
        }
        Ok(())
    }

    /// The largest `|dx/dt|` of Eq. 1 at `state`, relative to `A * max |x|`: how far a
    /// landscape is from being a steady state (0 at the exact fixed point).
    pub fn residual(&self, inputs: &Inputs, state: &Landscape) -> f64 {
        let (o, d) = self.params.weights();
        let a = self.params.a;
        let (mut worst, mut size) = (0.0f64, 0.0f64);
        for y in 0..self.height {
            for x in 0..self.width {
                let c = Cell::new(x, y);
                if inputs.is_held(c) {
                    continue;
                }
                let (mut orth, mut diag) = (0.0, 0.0);
                for (n, v) in state.neighbours(c) {
                    if n.x == c.x || n.y == c.y {
                        orth += v.max(0.0);
                    } else {
                        diag += v.max(0.0);
                    }
                }
                let xi = state.get(c);
                let dx = -a * xi + inputs.get(c) + o * orth + d * diag;
                worst = worst.max(dx.abs());
                size = size.max(xi.abs());
            }
        }
        if size == 0.0 {
            worst
        } else {
            worst / (a * size)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::WeightRule;

    fn point_target(w: u16, h: u16, at: Cell) -> Inputs {
        let mut i = Inputs::zeros(w, h);
        i.set(at, 15.0);
        i
    }

    #[test]
    fn settle_reaches_the_fixed_point_of_eq_1() {
        for rule in [WeightRule::InverseDistance, WeightRule::Distance] {
            let params = ShuntingParams {
                weights: rule,
                ..ShuntingParams::default()
            };
            let net = Shunting::new(20, 20, params).unwrap();
            let mut inputs = point_target(20, 20, Cell::new(3, 4));
            inputs.set(Cell::new(10, 10), -15.0);
            let mut land = net.landscape();
            let s = net.settle(&inputs, &mut land);
            assert!(s.converged && s.sweeps > 1 && s.sweeps < 100, "{s:?}");
            assert!(net.residual(&inputs, &land) < 1e-8);
            assert!(land.get(Cell::new(10, 10)) < 0.0);
            // Activity falls off monotonically with distance along a row from the target.
            let row: Vec<f64> = (3..20).map(|x| land.get(Cell::new(x, 4))).collect();
            assert!(row.windows(2).all(|p| p[0] > p[1] && p[1] > 0.0), "{row:?}");
        }
    }

    /// What `shunting.tolerance` promises: each cell's activity right relative to itself,
    /// even far below the peak (a stop relative to the peak, `tolerance * E / A`, leaves
    /// the far corner of this map wrong by orders of magnitude more).
    #[test]
    fn tolerance_is_relative_to_each_cells_own_activity() {
        let (w, h) = (60, 60);
        let inputs = point_target(w, h, Cell::new(0, 0));
        let settled = |tolerance: f64| {
            let params = ShuntingParams {
                tolerance,
                ..ShuntingParams::default()
            };
            let net = Shunting::new(w, h, params).unwrap();
            let mut land = net.landscape();
            assert!(net.settle(&inputs, &mut land).converged);
            land
        };
        let (loose, exact) = (settled(1e-7), settled(1e-15));
        let far = Cell::new(w - 1, h - 1);
        let peak = exact.get(Cell::new(0, 0));
        assert!(
            exact.get(far) < 1e-12 * peak,
            "{} of {peak}",
            exact.get(far)
        );
        for y in 0..h {
            for x in 0..w {
                let c = Cell::new(x, y);
                let error = (loose.get(c) - exact.get(c)).abs() / exact.get(c);
                assert!(error < 1e-5, "{c:?}: relative error {error:e}");
            }
        }
    }

    #[test]
    fn without_positive_input_the_steady_state_is_exact() {
        let net = Shunting::new(5, 5, ShuntingParams::default()).unwrap();
        let mut inputs = Inputs::zeros(5, 5);
        inputs.set(Cell::new(2, 2), -15.0);
        let mut land = net.landscape();
        assert_eq!(
            net.settle(&inputs, &mut land),
            Settle {
                sweeps: 0,
                converged: true
            }
        );
        assert_eq!(land.get(Cell::new(2, 2)), -1.5);
        assert_eq!(land.get(Cell::new(2, 1)), 0.0);
        assert_eq!(net.residual(&inputs, &land), 0.0);
    }

    #[test]
    fn settle_is_a_function_of_the_inputs_alone() {
        let net = Shunting::new(20, 20, ShuntingParams::default()).unwrap();
        let inputs = point_target(20, 20, Cell::new(17, 10));
        let mut a = net.landscape();
        net.settle(&inputs, &mut a);
        let mut b = net.landscape();
        net.settle(&point_target(20, 20, Cell::new(1, 1)), &mut b);
        net.settle(&inputs, &mut b);
        assert_eq!(a.to_vec(), b.to_vec());
    }

    #[test]
    fn euler_integration_approaches_the_settled_landscape() {
        let net = Shunting::new(12, 9, ShuntingParams::default()).unwrap();
        let mut inputs = point_target(12, 9, Cell::new(2, 2));
        inputs.set(Cell::new(4, 4), -15.0);
        let mut settled = net.landscape();
        net.settle(&inputs, &mut settled);
        let mut live = net.landscape();
        // Early on, activity has not reached far cells yet: the real-time dynamics.
        net.integrate(&inputs, &mut live, 0.01, 5).unwrap();
        assert!(live.get(Cell::new(11, 8)) < 1e-3 * settled.get(Cell::new(11, 8)));
        net.integrate(&inputs, &mut live, 0.01, 2000).unwrap();
        // Both agree to within the settle's tolerance (relative to the peak activity).
        let peak = settled.get(Cell::new(2, 2));
        for (a, b) in live.to_vec().iter().zip(settled.to_vec()) {
            assert!((a - b).abs() <= 1e-8 * peak, "{a} vs {b}");
        }
        assert!(matches!(
            net.integrate(&inputs, &mut live, 0.2, 1),
            Err(ParamError::TimeStep { .. })
        ));
    }
}
