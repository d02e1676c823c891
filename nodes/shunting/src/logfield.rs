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
//! 2. Gauss-Seidel sweeps of the linear equations over the free and target cells the
//!    bound reaches, in the order Dijkstra settled them (most active first) and back,
//!    with each activity kept as `m 2^(512 k)`, an integer scale `k` per cell (it
//!    starts at the bound). A cell whose neighbours share its scale, nearly every cell,
//!    is updated from their `m` alone: eight additions and two multiplications instead
//!    of the log-space update's eight exponentials; the few on a contour where the
//!    scale steps take each term relative to the largest scale around them. So nothing
//!    underflows or overflows, and on these cells this is the log-space iteration step
//!    for step (the same equations, rescaled by powers of two). Each forward pass
//!    takes the neighbours it has not reached yet as risen by nine tenths of what the
//!    ones it has just updated rose by (`Scaled::update_forward`), which carries a
//!    correction across the map in a few passes instead of a few cells a pass (undamped,
//!    it carried disturbances across too); the backward passes, which
//!    decide when to stop, are plain. Holding the obstacles at no activity keeps the
//!    limit below Eq. 1's fixed point.
//! 3. Gauss-Seidel sweeps of the log-space equations over all cells, in the same order
//!    and back, until a backward pass changes no log-activity by more than `tolerance`
//!    (a relative change of the activity): they settle the obstacles (which pass
//!    nothing in step 2) and polish the rest, usually in one sweep pair. The iteration
//!    is a contraction, so it reaches the fixed point from step 2's result whether a
//!    predicted pass left a cell a little above it or below.
//!
//! # Cost
//!
//! The sweeps needed grow with the grid (`tests/bench/large_settle.rs` prints them; 94
//! sweep pairs at 1024 with corners cut, where plain Gauss-Seidel needed 363), and this
//! module controls the cost of a sweep (step 2 is in `crate::scaled`, and runs on
//! several threads by depth level, `crate::levels`, with the same result to the bit).
//! The earlier forms of step 2, and the methods tried to need fewer sweeps
//! (over-relaxation, fast sweeping, Newton with multigrid, two-level corrections,
//! the prediction), with their measurements, are in decision records
//! `docs/decisions/0006-large-map-settle.md` and `0008-predicted-sweeps.md`.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use rc_lattice::{Cell, NEIGHBOURS};

use crate::corners::{self, Corners};
use crate::field::Sign;
use crate::levels::{Levels, sweep_pairs};
use crate::params::{MoveTies, ParamError, ShuntingParams};
use crate::scaled::{Linear, Scaled, scaled_sweeps};
use crate::worklist::{self, Dirty};

/// Grids of fewer cells than this settle on one thread whatever they are given: at 256
/// x 256 (65,536 cells) two threads gained nothing measurable (`tests/bench/large_settle.rs`),
/// and on a busy machine each meeting of the threads can wait for one the scheduler has
/// put aside.
pub const MIN_PARALLEL_CELLS: usize = 1 << 17;

/// Eq. 1's steady state on a grid, as log-activities.
#[derive(Clone, Debug, PartialEq)]
pub struct LogField {
    width: u16,
    height: u16,
    /// `ln x` where the activity is positive, `-inf` elsewhere.
    log: Vec<f64>,
    /// The activity where it is negative (obstacles), 0 elsewhere.
    negative: Vec<f64>,
    /// The steps [`Corners::Avoid`] removed ([`corners::removed_steps`]); `None` when
    /// corners may be cut.
    removed: Option<Vec<u8>>,
    /// What it was settled for: a warm re-settle compares the new signs with these.
    signs: Vec<Sign>,
    /// And the cells' attenuations ([`Self::settle_costed`]; empty for none).
    attenuation: Vec<f64>,
    /// The single-path bound and Dijkstra's order it was settled with, which a warm
    /// re-settle repairs for the new map.
    bound: Bound,
}

/// How a log-space settle went.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LogSettle {
    /// Forward-and-backward sweep pairs of the linear equations, in scaled form (for a
    /// local re-settle, pairs of passes over the cells it visits).
    pub linear_sweeps: u32,
    /// Forward-and-backward sweep pairs in log space after them (the two together stay
    /// within `max_sweeps`).
    pub sweeps: u32,
    /// Whether the settle met the tolerance within `max_sweeps`.
    pub converged: bool,
    /// How many scales of `2^512` the linear sweeps' activities spanned at the end (1
    /// when they all fit one `f64` range; 0 without linear sweeps). A local re-settle
    /// counts the cells it touched only.
    pub scales: u32,
    /// Cell updates, linear and log-space: the settle's work.
    pub updates: u64,
}

/// A cell's activity in an order that compares like the activity itself: positive
/// (by log), zero, negative (by value).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Activity {
    /// Above zero, by its natural log (far activities underflow an `f64` otherwise).
    Positive {
        /// `ln x`.
        log: f64,
    },
    /// Exactly zero: a held cell, or one no target reaches.
    Zero,
    /// Below zero: the activity itself (obstacles, which pass nothing on).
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
    /// Settles Eq. 1 for one sign per cell (row-major), every cell connected to its 8
    /// neighbours (the animat's moves).
    pub fn settle(
        params: &ShuntingParams,
        width: u16,
        height: u16,
        signs: &[Sign],
    ) -> Result<(LogField, LogSettle), ParamError> {
        Self::settle_with(params, width, height, signs, &[], Corners::Cut, true, 1)
    }

    /// [`Self::settle`] under a corner rule, on `threads` threads: with
    /// [`Corners::Avoid`], two diagonal neighbours are not connected where a cell beside
    /// the step conducts nothing (an obstacle), and gradient ascent never takes that
    /// step. The field is the same to the bit for any number of threads (the linear
    /// sweeps split each depth level, `crate::levels`; the rest runs on one); grids of
    /// fewer than 2^17 cells settle on one.
    pub fn settle_on(
        params: &ShuntingParams,
        width: u16,
        height: u16,
        signs: &[Sign],
        corners: Corners,
        threads: usize,
    ) -> Result<(LogField, LogSettle), ParamError> {
        Self::settle_costed(params, width, height, signs, &[], corners, threads)
    }

    /// [`Self::settle_on`] where cells cost more to cross than others (a costmap's
    /// inflation): each free or target cell's activity decays by `A e^(a_i)` instead of
    /// `A`, `a_i = attenuation[i]` (at least 0; empty: all 0, the field of
    /// [`Self::settle_on`] to the bit). In log space a path through the cell loses `a_i`
    /// more, so the field's pull runs round costly cells as a path cost would, and it
    /// is still a contraction (no decay is below A). Decision record 0011.
    #[allow(clippy::too_many_arguments)] // Eq. 1's grid, its inputs and the settle's rules
    pub fn settle_costed(
        params: &ShuntingParams,
        width: u16,
        height: u16,
        signs: &[Sign],
        attenuation: &[f64],
        corners: Corners,
        threads: usize,
    ) -> Result<(LogField, LogSettle), ParamError> {
        let cells = width as usize * height as usize;
        check_attenuation(attenuation, cells)?;
        let threads = if cells >= MIN_PARALLEL_CELLS {
            threads
        } else {
            1
        };
        Self::settle_with(
            params,
            width,
            height,
            signs,
            attenuation,
            corners,
            true,
            threads,
        )
    }

    /// [`Self::settle_costed`] with or without the linear sweeps: the tests' handle on
    /// the accelerator.
    #[allow(clippy::too_many_arguments)]
    fn settle_with(
        params: &ShuntingParams,
        width: u16,
        height: u16,
        signs: &[Sign],
        attenuation: &[f64],
        corners: Corners,
        accelerate: bool,
        threads: usize,
    ) -> Result<(LogField, LogSettle), ParamError> {
        params.validate()?;
        let (w, h) = (width as usize, height as usize);
        assert_eq!(signs.len(), w * h, "one sign per cell");
        let removed = corners::removed_steps(corners, w, h, |i| !signs[i].conducts());
        let rule = LogRule::new(params, w, h, attenuation);
        let mut log = vec![f64::NEG_INFINITY; w * h];
        let mut negative = vec![0.0; w * h];

        // 1. The single-path lower bound, and the order in which Dijkstra settled the
        // cells (most active first): the sweeps below visit cells in it.
        let (order, reached) = single_path_bound(&rule, signs, removed.as_deref(), &mut log);
        let bound = Bound::new(&rule, log.clone(), order, reached);
        for (i, &s) in signs.iter().enumerate() {
            if s == Sign::Negative {
                negative[i] = -params.e / params.a;
            }
        }

        // 2. Gauss-Seidel sweeps of the linear equations, each activity a multiple of its
        // own scale: most of the way to the fixed point at a fraction of the cost.
        let linear = if accelerate {
            scaled_sweeps(
                params,
                (w, h),
                signs,
                attenuation,
                removed.as_deref(),
                &bound.order[..bound.reached],
                &mut log,
                threads,
            )
        } else {
            Linear::default()
        };

        // 3. Gauss-Seidel sweeps in log space to the fixed point.
        // The linear sweeps' pairs count against the same budget.
        let polish = sweep_pairs(
            &bound.order,
            params.max_sweeps.saturating_sub(linear.sweeps),
            params.tolerance,
            |i, _| {
                rule.update(
                    signs,
                    removed.as_deref(),
                    &mut log,
                    &mut negative,
                    i as usize,
                )
            },
        );
        let settle = LogSettle {
            linear_sweeps: linear.sweeps,
            sweeps: polish.sweeps,
            converged: polish.converged,
            scales: linear.scales,
            updates: 2
                * (linear.sweeps as u64 * linear.cells as u64
                    + polish.sweeps as u64 * bound.order.len() as u64),
        };
        Ok((
            LogField {
                width,
                height,
                log,
                negative,
                removed,
                signs: signs.to_vec(),
                attenuation: attenuation.to_vec(),
                bound,
            },
            settle,
        ))
    }

    /// The grid width in cells.
    pub fn width(&self) -> u16 {
        self.width
    }

    /// The grid height in cells.
    pub fn height(&self) -> u16 {
        self.height
    }

    fn index(&self, c: Cell) -> usize {
        c.y as usize * self.width as usize + c.x as usize
    }

    /// The activity of `c`.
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

    /// Gradient ascent from `at` with the plateau rule of [`crate::next_cell`] and ties
    /// to the first neighbour (these fields plan between poses on maps, which have no
    /// episode tie stream: [`crate::params::MoveTies`]).
    pub fn next_cell(&self, at: Cell, params: &ShuntingParams) -> Cell {
        let tie = params.tie_tolerance;
        let here = self.index(at);
        let neighbours = NEIGHBOURS.iter().enumerate().filter_map(|(k, &(dx, dy))| {
            let (x, y) = (at.x as i32 + dx as i32, at.y as i32 + dy as i32);
            let on = x >= 0 && y >= 0 && x < self.width as i32 && y < self.height as i32;
            (on && corners::allowed(self.removed.as_deref(), here, k)).then(|| {
                let c = Cell::new(x as u16, y as u16);
                (c, self.get(c))
            })
        });
        crate::ascent::ascend(
            self.get(at),
            neighbours,
            |v: Activity, w, tie| v.clearly_above(w, tie.ln_1p(), tie),
            MoveTies::First,
            params.plateau,
            tie,
            0,
        )
        .unwrap_or(at)
    }
}

/// Refuses attenuations that are not one finite, non-negative number per cell (or none).
fn check_attenuation(attenuation: &[f64], cells: usize) -> Result<(), ParamError> {
    if !attenuation.is_empty() && attenuation.len() != cells {
        return Err(ParamError::Attenuation {
            index: attenuation.len(),
            value: f64::NAN,
        });
    }
    match attenuation
        .iter()
        .enumerate()
        .find(|(_, a)| !(a.is_finite() && **a >= 0.0))
    {
        Some((index, &value)) => Err(ParamError::Attenuation { index, value }),
        None => Ok(()),
    }
}

/// The log-space form of Eq. 1's steady state at one cell (the module docs' equations).
struct LogRule {
    w: usize,
    h: usize,
    /// Each cell's attenuation, by which its log-activity falls below the equations'
    /// (empty: none).
    attenuation: Vec<f64>,
    /// Neighbour offsets with their log-weights, in [`NEIGHBOURS`] order.
    steps: [(i32, i32, f64); 8],
    ln_a: f64,
    ln_e: f64,
    e: f64,
    a: f64,
}

impl LogRule {
    fn new(params: &ShuntingParams, w: usize, h: usize, attenuation: &[f64]) -> LogRule {
        let (wo, wd) = params.weights();
        LogRule {
            w,
            h,
            attenuation: attenuation.to_vec(),
            steps: NEIGHBOURS.map(|(dx, dy)| {
                let diagonal = dx != 0 && dy != 0;
                (
                    dx as i32,
                    dy as i32,
                    if diagonal { wd.ln() } else { wo.ln() },
                )
            }),
            ln_a: params.a.ln(),
            ln_e: params.e.ln(),
            e: params.e,
            a: params.a,
        }
    }

    /// Cell `i`'s attenuation (0 without any: subtracting it is then exact).
    #[inline(always)]
    fn attenuation(&self, i: usize) -> f64 {
        self.attenuation.get(i).copied().unwrap_or(0.0)
    }

    /// Cell `i`'s connections: (neighbour index in [`NEIGHBOURS`] order, its cell, the
    /// log-weight), on the grid and not removed by the corner rule.
    fn links<'a>(
        &'a self,
        i: usize,
        removed: Option<&'a [u8]>,
    ) -> impl Iterator<Item = (usize, usize, f64)> + 'a {
        let (w, h) = (self.w, self.h);
        let (x0, y0) = ((i % w) as i32, (i / w) as i32);
        self.steps
            .iter()
            .enumerate()
            .filter_map(move |(k, &(dx, dy, lw))| {
                let (x, y) = (x0 + dx, y0 + dy);
                let on = x >= 0 && y >= 0 && x < w as i32 && y < h as i32;
                (on && corners::allowed(removed, i, k))
                    .then(|| (k, y as usize * w + x as usize, lw))
            })
    }

    /// One Gauss-Seidel update of cell `i`; returns the change of its log-activity (1
    /// where it turns positive or an obstacle turns negative).
    fn update(
        &self,
        signs: &[Sign],
        removed: Option<&[u8]>,
        log: &mut [f64],
        negative: &mut [f64],
        i: usize,
    ) -> f64 {
        let (ln_a, ln_e) = (self.ln_a, self.ln_e);
        let s = signs[i];
        if s == Sign::Held {
            return 0.0;
        }
        let mut terms = [f64::NEG_INFINITY; 8];
        let mut top = f64::NEG_INFINITY;
        for (k, j, lw) in self.links(i, removed) {
            let t = log[j] + lw;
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
        let new = match s {
            Sign::Positive => log_add(ln_e, sum) - ln_a - self.attenuation(i),
            Sign::Negative => {
                if sum > ln_e {
                    negative[i] = 0.0;
                    sum + (-(ln_e - sum).exp()).ln_1p() - ln_a
                } else {
                    negative[i] = (sum.exp() - self.e) / self.a;
                    f64::NEG_INFINITY
                }
            }
            Sign::Zero | Sign::Held => sum - ln_a - self.attenuation(i),
        };
        log[i] = new;
        if new == old {
            0.0
        } else if old == f64::NEG_INFINITY || new == f64::NEG_INFINITY {
            // Turning positive, or an obstacle turning negative: not converged.
            1.0
        } else {
            (new - old).abs()
        }
    }
}

/// Dijkstra from the targets through conducting cells with step cost `ln A - ln w`
/// (and the attenuation of the cell stepped onto):
/// `log` (all `-inf` but what it sets) raised to each reached cell's largest single-path
/// contribution, a lower bound of the fixed point. Returns every cell in the order it was
/// settled (most active first; an obstacle right after its first active neighbour;
/// then the cells never reached) and how many were reached.
fn single_path_bound(
    rule: &LogRule,
    signs: &[Sign],
    removed: Option<&[u8]>,
    log: &mut [f64],
) -> (Vec<u32>, usize) {
    let (w, h) = (rule.w, rule.h);
    // Grids are at most 65,535 cells a side: a cell's index fits a `u32`.
    let mut order: Vec<u32> = Vec::with_capacity(w * h);
    let mut queued = vec![false; w * h];
    let mut heap = BinaryHeap::new();
    for (i, &s) in signs.iter().enumerate() {
        if s == Sign::Positive {
            log[i] = rule.ln_e - rule.ln_a - rule.attenuation(i);
            heap.push(Entry(log[i], i));
        }
    }
    while let Some(Entry(y, i)) = heap.pop() {
        if y < log[i] || queued[i] {
            continue;
        }
        queued[i] = true;
        order.push(i as u32);
        for (_, j, lw) in rule.links(i, removed) {
            if !signs[j].conducts() {
                // An obstacle next to activity: updated right after this cell.
                if signs[j] == Sign::Negative && !queued[j] {
                    queued[j] = true;
                    order.push(j as u32);
                }
                continue;
            }
            let v = y + lw - rule.ln_a - rule.attenuation(j);
            if v > log[j] {
                log[j] = v;
                heap.push(Entry(v, j));
            }
        }
    }
    let reached = order.len();
    // The rest (behind obstacles that may turn positive, or never reached).
    order.extend((0..w * h).filter(|&i| !queued[i]).map(|i| i as u32));
    (order, reached)
}

/// The cells beside cell `i` of a `w` x `h` grid: each of the eight that lies on it.
fn cells_beside(w: usize, h: usize, i: usize) -> impl Iterator<Item = usize> {
    let (x0, y0) = ((i % w) as i32, (i / w) as i32);
    NEIGHBOURS.iter().filter_map(move |&(dx, dy)| {
        let (x, y) = (x0 + dx as i32, y0 + dy as i32);
        (x >= 0 && y >= 0 && x < w as i32 && y < h as i32).then(|| y as usize * w + x as usize)
    })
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

mod bound;
mod warm;

use bound::{Bound, MapRule};

#[cfg(test)]
mod tests;
