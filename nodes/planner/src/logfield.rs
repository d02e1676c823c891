//! Eq. 1's steady state kept as logarithms, for grids of any size.
//!
//! Activity falls by about `A / w`, tenfold at A = 10, per cell away from a target, so
//! in `f64` it reaches zero after about 300 cells of corridor and gradient ascent then
//! meets a plateau of zeros. Here every positive activity `x_i` is kept as
//! `y_i = ln x_i`, which for the same decay loses 2.3 per cell and stays finite over any
//! grid a `u16` can address.
//!
//! # The same fixed point
//!
//! The steady state of Eq. 1 is the unique solution (A above the weights' row sum makes
//! the map a contraction) of `x_i = (I_i + sum_j w_ij [x_j]^+) / A`. For a cell whose
//! activity is positive, taking logarithms of both sides is an identity:
//!
//! ```text
//! free cell    y_i = ln(sum_j exp(ln w_ij + y_j)) - ln A
//! target       y_i = ln(E + sum_j exp(ln w_ij + y_j)) - ln A
//! obstacle     y_i = ln(sum_j exp(ln w_ij + y_j) - E) - ln A   when the sum exceeds E
//! ```
//!
//! with the sums over positive neighbours only (the `[x_j]^+`), each computed as a
//! log-sum-exp (the largest term factored out), so nothing underflows. An obstacle whose
//! sum is below E is negative; its value `(sum - E) / A` lies in `[-E/A, 0)` and is kept
//! as it is (it never underflows, and a negative cell passes nothing on). A cell no
//! activity reaches is exactly 0 in both forms. So a solution of these equations is a
//! solution of Eq. 1 and the other way round: the fixed point is the same one, and since
//! `ln` is increasing, gradient ascent picks the same neighbour (ties are compared as
//! `y_b > y_a + ln(1 + tie_tolerance)`, the linear rule's `x_b > x_a (1 + tie_tolerance)`).
//!
//! # Method
//!
//! 1. A lower bound: the largest single-path contribution to each cell, by Dijkstra
//!    from the targets through free cells with step cost `ln A - ln w` (a path of
//!    products is a sum of logs). Since a log-sum-exp is at least its largest term,
//!    this is a sub-solution of the equations above.
//! 2. Gauss-Seidel sweeps of the equations over the cells in the order Dijkstra settled
//!    them (most active first) and back, until a backward pass changes no log-activity
//!    by more than `tolerance` (a relative change of the activity). The update is
//!    increasing in every neighbour, so from a sub-solution the sweeps rise
//!    monotonically to the fixed point, in any order.
//!
//! # Cost
//!
//! In log space the update of a free cell is invariant to adding a constant to all its
//! neighbours, so the sweeps close the gap between the single-path bound and the
//! multi-path fixed point (about 1,100 in log at the far corner of a 1024 x 1024 map)
//! at a bounded rate per sweep: the sweeps needed grow with the grid (measured with
//! `examples/large_settle.rs` on random maps with 10% obstacles: 44, 70, 118, 211 and
//! 363 sweep pairs at 64, 128, 256, 512 and 1024 cells a side; 43-49 s at 1024 on one
//! core of this machine, where gradient ascent then crosses the map along a path 1.0055
//! times the shortest: `tests/large.rs`). Neither visiting cells in the field's own
//! order, nor a seed with the open-space decay rate, nor over-relaxation (capped or
//! not: the uncapped runs that seemed to converge in 12 sweeps had gone NaN) changed
//! that; nor did raster sweeps in the four diagonal orders of fast sweeping (68 cycles of
//! four at 256, no faster), nor shifting, in the forward pass, each not-yet-updated
//! neighbour by the rise its updated neighbours just had (118 sweep pairs at 256 became
//! 112), nor marching through the Dijkstra order in windows each iterated to the
//! tolerance, earlier cells frozen (1,000 to 3,500 updates a cell at 256, and 109 sweep
//! pairs still to do after it: the slow rise is local, not only a matter of distance).
//! A settle fast
//! enough for real-size maps is still to come (multigrid on the log-activities is the
//! next idea).

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use rc_world::{Cell, NEIGHBOURS};

use crate::field::HELD;
use crate::params::{ParamError, Plateau, ShuntingParams};

/// Eq. 1's steady state on a grid, as log-activities.
#[derive(Clone, Debug, PartialEq)]
pub struct LogField {
    width: u16,
    height: u16,
    /// `ln x` where the activity is positive, `-inf` elsewhere.
    log: Vec<f64>,
    /// The activity where it is negative (obstacles), 0 elsewhere.
    negative: Vec<f64>,
}

/// How a log-space settle went.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LogSettle {
    /// Forward-and-backward sweep pairs after the Dijkstra lower bound.
    pub sweeps: u32,
    pub converged: bool,
}

/// A cell's activity in an order that compares like the activity itself: positive
/// (by log), zero, negative (by value).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Activity {
    Positive { log: f64 },
    Zero,
    Negative(f64),
}

impl Activity {
    /// Whether `self` is clearly above `other` under the tie tolerance: the linear
    /// rule `a > b + tie * |b|`, with positive values compared by their logs.
    fn clearly_above(self, other: Activity, ln_tie: f64, tie: f64) -> bool {
        use Activity::*;
        match (self, other) {
            (Positive { log: a }, Positive { log: b }) => a > b + ln_tie,
            (Positive { .. }, _) => true,
            (_, Positive { .. }) => false,
            (Zero, Zero) => false,
            (Zero, Negative(_)) => true,
            (Negative(_), Zero) => false,
            (Negative(a), Negative(b)) => a > b + tie * b.abs(),
        }
    }
}

#[derive(PartialEq)]
struct Entry(f64, usize);
impl Eq for Entry {}
impl PartialOrd for Entry {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Entry {
    fn cmp(&self, other: &Self) -> Ordering {
        self.0.total_cmp(&other.0).then(other.1.cmp(&self.1))
    }
}

impl LogField {
    /// Settles Eq. 1 for one sign per cell (row-major): -1 obstacle, 0 free, +1 target,
    /// or [`HELD`] (pinned at zero activity).
    pub fn settle(
        params: &ShuntingParams,
        width: u16,
        height: u16,
        signs: &[i8],
    ) -> Result<(LogField, LogSettle), ParamError> {
        params.validate()?;
        let (w, h) = (width as usize, height as usize);
        assert_eq!(signs.len(), w * h, "one sign per cell");
        let (wo, wd) = params.weights();
        let (ln_a, ln_e) = (params.a.ln(), params.e.ln());
        let (ln_wo, ln_wd) = (wo.ln(), wd.ln());
        let mut log = vec![f64::NEG_INFINITY; w * h];
        let mut negative = vec![0.0; w * h];
        // Neighbour offsets with their log-weights, in NEIGHBOURS order.
        let steps: Vec<(i32, i32, f64)> = NEIGHBOURS
            .iter()
            .map(|&(dx, dy)| {
                let diagonal = dx != 0 && dy != 0;
                (dx as i32, dy as i32, if diagonal { ln_wd } else { ln_wo })
            })
            .collect();

        // 1. The single-path lower bound, and the order in which Dijkstra settled the
        // cells (most active first): the sweeps below visit cells in it.
        let mut order: Vec<usize> = Vec::with_capacity(w * h);
        let mut queued = vec![false; w * h];
        let mut heap = BinaryHeap::new();
        for (i, &s) in signs.iter().enumerate() {
            if s == 1 {
                log[i] = ln_e - ln_a;
                heap.push(Entry(log[i], i));
            }
        }
        while let Some(Entry(y, i)) = heap.pop() {
            if y < log[i] || queued[i] {
                continue;
            }
            queued[i] = true;
            order.push(i);
            let (x0, y0) = ((i % w) as i32, (i / w) as i32);
            for &(dx, dy, lw) in &steps {
                let (x, yy) = (x0 + dx, y0 + dy);
                if x < 0 || yy < 0 || x >= w as i32 || yy >= h as i32 {
                    continue;
                }
                let j = yy as usize * w + x as usize;
                if signs[j] != 0 && signs[j] != 1 {
                    // An obstacle next to activity: updated right after this cell.
                    if signs[j] == -1 && !queued[j] {
                        queued[j] = true;
                        order.push(j);
                    }
                    continue;
                }
                let v = y + lw - ln_a;
                if v > log[j] {
                    log[j] = v;
                    heap.push(Entry(v, j));
                }
            }
        }
        for (i, &s) in signs.iter().enumerate() {
            if s == -1 {
                negative[i] = -params.e / params.a;
            }
            // The rest (behind obstacles that may turn positive, or never reached).
            if !queued[i] {
                order.push(i);
            }
        }

        // 2. Gauss-Seidel sweeps to the fixed point.
        let update = |log: &mut [f64], negative: &mut [f64], i: usize| -> f64 {
            let s = signs[i];
            if s == HELD {
                return 0.0;
            }
            let (x0, y0) = ((i % w) as i32, (i / w) as i32);
            let mut terms = [f64::NEG_INFINITY; 8];
            let mut top = f64::NEG_INFINITY;
            for (k, &(dx, dy, lw)) in steps.iter().enumerate() {
                let (x, yy) = (x0 + dx, y0 + dy);
                if x < 0 || yy < 0 || x >= w as i32 || yy >= h as i32 {
                    continue;
                }
                let t = log[yy as usize * w + x as usize] + lw;
                terms[k] = t;
                if t > top {
                    top = t;
                }
            }
            // ln(sum_j w_ij x_j^+), or -inf when no neighbour is positive.
            let sum = if top == f64::NEG_INFINITY {
                f64::NEG_INFINITY
            } else {
                top + terms.iter().map(|&t| (t - top).exp()).sum::<f64>().ln()
            };
            let old = log[i];
            let target = match s {
                1 => log_add(ln_e, sum) - ln_a,
                -1 => {
                    if sum > ln_e {
                        negative[i] = 0.0;
                        sum + (-(ln_e - sum).exp()).ln_1p() - ln_a
                    } else {
                        negative[i] = (sum.exp() - params.e) / params.a;
                        f64::NEG_INFINITY
                    }
                }
                _ => sum - ln_a,
            };
            let new = target;
            log[i] = new;
            if new == old {
                0.0
            } else if old == f64::NEG_INFINITY || new == f64::NEG_INFINITY {
                // Turning positive, or an obstacle turning negative: not converged.
                1.0
            } else {
                (new - old).abs()
            }
        };
        let mut settle = LogSettle {
            sweeps: 0,
            converged: false,
        };
        for sweep in 1..=params.max_sweeps {
            // Most active first carries each cell's upstream activity in one pass; the
            // reverse pass carries back what its less active neighbours add.
            for &i in &order {
                update(&mut log, &mut negative, i);
            }
            let mut change = 0.0f64;
            for &i in order.iter().rev() {
                let c = update(&mut log, &mut negative, i);
                // A NaN would slip through `max`: it must never count as converged.
                change = if c.is_nan() {
                    f64::INFINITY
                } else {
                    change.max(c)
                };
            }
            settle.sweeps = sweep;
            if change <= params.tolerance {
                settle.converged = true;
                break;
            }
        }
        Ok((
            LogField {
                width,
                height,
                log,
                negative,
            },
            settle,
        ))
    }

    pub fn width(&self) -> u16 {
        self.width
    }

    pub fn height(&self) -> u16 {
        self.height
    }

    fn index(&self, c: Cell) -> usize {
        c.y as usize * self.width as usize + c.x as usize
    }

    pub fn get(&self, c: Cell) -> Activity {
        let i = self.index(c);
        if self.log[i] > f64::NEG_INFINITY {
            Activity::Positive { log: self.log[i] }
        } else if self.negative[i] < 0.0 {
            Activity::Negative(self.negative[i])
        } else {
            Activity::Zero
        }
    }

    /// The activity as a number (it underflows to 0 where the log is below about -745).
    pub fn linear(&self, c: Cell) -> f64 {
        match self.get(c) {
            Activity::Positive { log } => log.exp(),
            Activity::Zero => 0.0,
            Activity::Negative(v) => v,
        }
    }

    /// Gradient ascent from `at` with the tie and plateau rules of [`crate::next_cell`].
    pub fn next_cell(&self, at: Cell, params: &ShuntingParams) -> Cell {
        let tie = params.tie_tolerance;
        let ln_tie = tie.ln_1p();
        let mut best: Option<(Cell, Activity)> = None;
        for &(dx, dy) in NEIGHBOURS.iter() {
            let (x, y) = (at.x as i32 + dx as i32, at.y as i32 + dy as i32);
            if x < 0 || y < 0 || x >= self.width as i32 || y >= self.height as i32 {
                continue;
            }
            let c = Cell::new(x as u16, y as u16);
            let v = self.get(c);
            if best.is_none_or(|(_, b)| v.clearly_above(b, ln_tie, tie)) {
                best = Some((c, v));
            }
        }
        match best {
            None => at,
            Some((c, v)) => {
                if params.plateau == Plateau::Stay && !v.clearly_above(self.get(at), ln_tie, tie) {
                    at
                } else {
                    c
                }
            }
        }
    }
}

/// `ln(e^a + e^b)` without overflow or underflow.
fn log_add(a: f64, b: f64) -> f64 {
    let (hi, lo) = if a >= b { (a, b) } else { (b, a) };
    if lo == f64::NEG_INFINITY {
        hi
    } else {
        hi + (lo - hi).exp().ln_1p()
    }
}
