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
//! The sweeps needed grow with the grid (`examples/large_settle.rs` prints them; 94
//! sweep pairs at 1024 with corners cut, where plain Gauss-Seidel needed 363), and this
//! module controls the cost of a sweep (step 2 is in `crate::scaled`, and runs on
//! several threads by depth level, `crate::levels`, with the same result to the bit).
//! The earlier forms of step 2, and the methods tried to need fewer sweeps
//! (over-relaxation, fast sweeping, Newton with multigrid, two-level corrections,
//! the prediction), with their measurements, are in decision records
//! `docs/decisions/0006-large-map-settle.md` and `0008-predicted-sweeps.md`.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use rc_core::{Cell, NEIGHBOURS};

use crate::corners::{self, Corners};
use crate::field::Sign;
use crate::levels::{Levels, sweep_pairs};
use crate::params::{MoveTies, ParamError, ShuntingParams};
use crate::scaled::{Linear, Scaled, scaled_sweeps};
use crate::worklist::{self, Dirty};

/// Grids of fewer cells than this settle on one thread whatever they are given: at 256
/// x 256 (65,536 cells) two threads gained nothing measurable (`examples/large_settle`),
/// and on a busy machine each meeting of the threads can wait for one the scheduler has
/// put aside.
pub const MIN_PARALLEL_CELLS: usize = 1 << 17;

/// A warm re-settle's first pairs of passes over the dirty cells, which find the region
/// the change reaches.
const FINDING_PAIRS: u32 = 2;
/// At most this many pairs of full sweeps over that region then (measured with the
/// undamped prediction at 1024 x 1024 after a block appeared, `examples/warm_settle`: 0,
/// 8, 16, 24 and 40 pairs took the re-settle 693, 566, 474, 435 and 457 ms; at 256 x 256,
/// 24 pairs took 27-29 ms against 34-37; not re-tuned for the damped one). On one thread:
/// the region's depth levels are short, and two gained nothing.
const REGION_PAIRS: u32 = 24;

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
    /// Settles Eq. 1 for one sign per cell (row-major), every cell connected to its 8
    /// neighbours (the animat's moves).
    pub fn settle(
        params: &ShuntingParams,
        width: u16,
        height: u16,
        signs: &[Sign],
    ) -> Result<(LogField, LogSettle), ParamError> {
        Self::settle_with(params, width, height, signs, Corners::Cut, true, 1)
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
        let cells = width as usize * height as usize;
        let threads = if cells >= MIN_PARALLEL_CELLS {
            threads
        } else {
            1
        };
        Self::settle_with(params, width, height, signs, corners, true, threads)
    }

    /// Settles Eq. 1 for new `signs` (a changed map: obstacles appeared, vanished or
    /// moved) starting from this field instead of from the single-path bound: the
    /// same fixed point within the settle's tolerance (the iteration is a contraction
    /// from any start), updating only the cells the change reaches. `None` when the
    /// grid's size or the targets differ: from another goal's field nearly every cell
    /// changes, and a start from it was measured no faster than a cold settle (decision
    /// record 0007), so that takes a cold settle.
    pub fn resettle(
        &self,
        params: &ShuntingParams,
        signs: &[Sign],
        corners: Corners,
    ) -> Option<Result<(LogField, LogSettle), ParamError>> {
        if signs.len() != self.log.len() {
            return None;
        }
        if let Err(e) = params.validate() {
            return Some(Err(e));
        }
        self.resettle_locally(params, signs, corners).map(Ok)
    }

    /// [`Self::resettle`] touching only the cells the change can reach
    /// ([`crate::worklist`]), in the new map's Dijkstra order (the old order would carry
    /// the correction against the flow: in a maze whose corridor a block cuts, twenty
    /// times the sweeps): the changed cells and their neighbours first, then whatever
    /// moves by more than the tolerance spreads to its neighbours; after the first
    /// passes, full sweeps by depth level over the region they reached (cheaper an
    /// update), then the worklist again for the tail. `None` when the targets changed.
    fn resettle_locally(
        &self,
        params: &ShuntingParams,
        signs: &[Sign],
        corners: Corners,
    ) -> Option<(LogField, LogSettle)> {
        let (w, h) = (self.width as usize, self.height as usize);
        let n = w * h;
        let targets = |s: &[Sign]| s.iter().map(|&x| x == Sign::Positive).collect::<Vec<_>>();
        if targets(signs) != targets(&self.signs) {
            return None;
        }
        let removed = corners::removed_steps(corners, w, h, |i| !signs[i].conducts());
        let mask = |r: &Option<Vec<u8>>, i: usize| r.as_ref().map_or(0, |m| m[i]);
        let rule = LogRule::new(params, w, h);
        // The cells beside cell i (every one of the eight: a removed diagonal's cell
        // only takes an update too many).
        let neighbours = |i: usize| {
            let (x0, y0) = ((i % w) as i32, (i / w) as i32);
            NEIGHBOURS.iter().filter_map(move |&(dx, dy)| {
                let (x, y) = (x0 + dx as i32, y0 + dy as i32);
                (x >= 0 && y >= 0 && x < w as i32 && y < h as i32)
                    .then(|| y as usize * w + x as usize)
            })
        };
        // The new map's bound and order: from the old field, cells start at their old
        // values where the new bound reaches them, at the bound where only it does, and
        // at no activity where it does not (a region the change closed off); obstacles
        // keep theirs, and new ones start as in a cold settle.
        let mut log = vec![f64::NEG_INFINITY; n];
        let (order, _) = single_path_bound(&rule, signs, removed.as_deref(), &mut log);
        let mut negative = vec![0.0; n];
        for i in 0..n {
            if signs[i].conducts() && log[i].is_finite() && self.log[i].is_finite() {
                log[i] = self.log[i];
            } else if signs[i] == Sign::Negative {
                (log[i], negative[i]) = if self.signs[i] == Sign::Negative {
                    (self.log[i], self.negative[i])
                } else {
                    (f64::NEG_INFINITY, -params.e / params.a)
                };
            }
        }
        let mut position = vec![0u32; n];
        for (q, &i) in order.iter().enumerate() {
            position[i] = q as u32;
        }
        // Where the start is not the old field, or the cell changed, sweeping begins.
        let starts: Vec<usize> = (0..n)
            .filter(|&i| {
                log[i].to_bits() != self.log[i].to_bits()
                    || signs[i] != self.signs[i]
                    || mask(&removed, i) != mask(&self.removed, i)
            })
            .collect();

        // The linear sweeps, on every reached cell that conducts, from the old values.
        let mut grid = Scaled::new(params, w, h);
        for i in 0..n {
            if signs[i].conducts() && log[i].is_finite() {
                let p = grid.at(i, w);
                grid.place(p, log[i], signs[i] == Sign::Positive, mask(&removed, i));
            }
        }
        for i in 0..n {
            grid.refresh_flag(grid.at(i, w));
        }
        let seed = |dirty: &mut Dirty| {
            for &i in &starts {
                dirty.insert(position[i] as usize);
                for j in neighbours(i) {
                    dirty.insert(position[j] as usize);
                }
            }
        };
        let spread = |q: usize, dirty: &mut Dirty| {
            for j in neighbours(order[q]) {
                dirty.insert(position[j] as usize);
            }
        };
        // The linear sweeps' hot loop works on bordered indices: each position's cell,
        // and each bordered cell's position (none on the border), so that spreading needs
        // no bounds checks.
        let bordered: Vec<u32> = order.iter().map(|&i| grid.at(i, w) as u32).collect();
        let mut position_of = vec![u32::MAX; grid.len()];
        for (q, &p) in bordered.iter().enumerate() {
            position_of[p as usize] = q as u32;
        }
        let stride = grid.stride;
        let spread_bordered = |q: usize, dirty: &mut Dirty| {
            let p = bordered[q] as usize;
            for r in [
                p - stride - 1,
                p - stride,
                p - stride + 1,
                p - 1,
                p + 1,
                p + stride - 1,
                p + stride,
                p + stride + 1,
            ] {
                let at = position_of[r];
                if at != u32::MAX {
                    dirty.insert(at as usize);
                }
            }
        };
        grid.set_order(&bordered, |p| position_of[p]);
        let mut dirty = Dirty::new(n);
        seed(&mut dirty);
        // A tenth of the tolerance: a cell skipped because no neighbour drifted is not
        // checked as a full sweep checks every cell, and at the full tolerance the fixed
        // point came out about ten times less accurate than a cold settle's (1.2e-6 in log
        // against 9e-8 on a 63 x 63 maze; a tenth: 1.3e-7).
        let (max, tolerance) = (params.max_sweeps, params.tolerance * 0.1);
        let mut passes = WarmPasses::new(&grid, tolerance);
        let masked = removed.is_some();
        let worklist = |dirty: &mut Dirty, passes: &mut WarmPasses, max: u32| {
            let update = |q: usize, forward: bool| {
                let p = bordered[q] as usize;
                if masked {
                    passes.update::<true>(&grid, p, forward)
                } else {
                    passes.update::<false>(&grid, p, forward)
                }
            };
            worklist::dirty_pairs(dirty, max, tolerance, update, spread_bordered)
        };
        // The first passes find the region the change reaches (with the forward passes'
        // prediction, nearly all of it in the first pair); full sweeps over that region
        // by depth level then cost an update about a third of what the worklist's does,
        // which needs a few dozen pairs in which nearly every cell of the region moves;
        // the worklist takes the tail, where few do, and stops only as it does.
        let linear = {
            let first = worklist(&mut dirty, &mut passes, FINDING_PAIRS.min(max));
            if first.converged {
                first
            } else {
                let levels = region_levels(&grid, &bordered, &position_of, &passes.touched);
                let region = levels.cells();
                let region_max = REGION_PAIRS.min(max.saturating_sub(first.pairs));
                let swept = grid.sweep_levels(&levels, 1, region_max, tolerance, masked);
                // Every cell of the region and each neighbour is dirty again, so nothing
                // the sweeps moved goes unchecked; and the worklist's forward passes see
                // the region as unmoved until they move it.
                for &p in region {
                    grid.forget_rise(p as usize);
                    let q = position_of[p as usize] as usize;
                    dirty.insert(q);
                    spread_bordered(q, &mut dirty);
                }
                let rest = worklist(
                    &mut dirty,
                    &mut passes,
                    max.saturating_sub(first.pairs + swept.sweeps),
                );
                worklist::Swept {
                    pairs: first.pairs + swept.sweeps + rest.pairs,
                    updates: first.updates
                        + 2 * swept.sweeps as u64 * region.len() as u64
                        + rest.updates,
                    converged: rest.converged,
                }
            }
        };
        let touched = passes.touched;
        let (mut low, mut high) = (i32::MAX, i32::MIN);
        let touched: Vec<usize> = (0..n).filter(|&i| touched[grid.at(i, w)]).collect();
        for &i in &touched {
            let p = grid.at(i, w);
            log[i] = grid.log(p);
            (low, high) = (low.min(grid.k(p)), high.max(grid.k(p)));
        }
        drop(grid);

        // The log-space sweeps over what the linear ones touched, their neighbours and
        // the changed cells (obstacles pass nothing in the linear sweeps).
        let mut dirty = Dirty::new(n);
        seed(&mut dirty);
        for &i in &touched {
            dirty.insert(position[i] as usize);
            for j in neighbours(i) {
                dirty.insert(position[j] as usize);
            }
        }
        let mut spread_at = log.clone();
        let polish = worklist::dirty_pairs(
            &mut dirty,
            max.saturating_sub(linear.pairs),
            tolerance,
            |q, _| {
                let i = order[q];
                rule.update(signs, removed.as_deref(), &mut log, &mut negative, i);
                let drift = if log[i] == spread_at[i] {
                    0.0
                } else if log[i].is_finite() && spread_at[i].is_finite() {
                    (log[i] - spread_at[i]).abs()
                } else {
                    1.0
                };
                if worklist::beyond(drift, tolerance) {
                    spread_at[i] = log[i];
                }
                drift
            },
            spread,
        );
        Some((
            LogField {
                width: self.width,
                height: self.height,
                log,
                negative,
                removed,
                signs: signs.to_vec(),
            },
            LogSettle {
                linear_sweeps: linear.pairs,
                sweeps: polish.pairs,
                converged: linear.converged && polish.converged,
                scales: if low <= high {
                    (high - low + 1) as u32
                } else {
                    0
                },
                updates: linear.updates + polish.updates,
            },
        ))
    }

    /// [`Self::settle_on`] with or without the linear sweeps: the tests' handle on the
    /// accelerator.
    fn settle_with(
        params: &ShuntingParams,
        width: u16,
        height: u16,
        signs: &[Sign],
        corners: Corners,
        accelerate: bool,
        threads: usize,
    ) -> Result<(LogField, LogSettle), ParamError> {
        params.validate()?;
        let (w, h) = (width as usize, height as usize);
        assert_eq!(signs.len(), w * h, "one sign per cell");
        let removed = corners::removed_steps(corners, w, h, |i| !signs[i].conducts());
        let rule = LogRule::new(params, w, h);
        let mut log = vec![f64::NEG_INFINITY; w * h];
        let mut negative = vec![0.0; w * h];

        // 1. The single-path lower bound, and the order in which Dijkstra settled the
        // cells (most active first): the sweeps below visit cells in it.
        let (order, reached) = single_path_bound(&rule, signs, removed.as_deref(), &mut log);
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
                removed.as_deref(),
                &order[..reached],
                &mut log,
                threads,
            )
        } else {
            Linear::default()
        };

        // 3. Gauss-Seidel sweeps in log space to the fixed point.
        // The linear sweeps' pairs count against the same budget.
        let polish = sweep_pairs(
            &order,
            params.max_sweeps.saturating_sub(linear.sweeps),
            params.tolerance,
            |i, _| rule.update(signs, removed.as_deref(), &mut log, &mut negative, i),
        );
        let settle = LogSettle {
            linear_sweeps: linear.sweeps,
            sweeps: polish.sweeps,
            converged: polish.converged,
            scales: linear.scales,
            updates: 2
                * (linear.sweeps as u64 * linear.cells as u64
                    + polish.sweeps as u64 * order.len() as u64),
        };
        Ok((
            LogField {
                width,
                height,
                log,
                negative,
                removed,
                signs: signs.to_vec(),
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

/// The log-space form of Eq. 1's steady state at one cell (the module docs' equations).
struct LogRule {
    w: usize,
    h: usize,
    /// Neighbour offsets with their log-weights, in [`NEIGHBOURS`] order.
    steps: [(i32, i32, f64); 8],
    ln_a: f64,
    ln_e: f64,
    e: f64,
    a: f64,
}

impl LogRule {
    fn new(params: &ShuntingParams, w: usize, h: usize) -> LogRule {
        let (wo, wd) = params.weights();
        LogRule {
            w,
            h,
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
            Sign::Positive => log_add(ln_e, sum) - ln_a,
            Sign::Negative => {
                if sum > ln_e {
                    negative[i] = 0.0;
                    sum + (-(ln_e - sum).exp()).ln_1p() - ln_a
                } else {
                    negative[i] = (sum.exp() - self.e) / self.a;
                    f64::NEG_INFINITY
                }
            }
            Sign::Zero | Sign::Held => sum - ln_a,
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

/// The `touched` cells of `grid` by depth level, their depths taken among themselves in
/// the sweep order (`bordered` by position, `position_of` by bordered cell): a sweep of
/// them alone in that order.
fn region_levels(grid: &Scaled, bordered: &[u32], position_of: &[u32], touched: &[bool]) -> Levels {
    let region: Vec<u32> = bordered
        .iter()
        .copied()
        .filter(|&p| touched[p as usize])
        .collect();
    let mut depth = vec![0u32; grid.len()];
    for &p in &region {
        let p = p as usize;
        depth[p] = grid
            .neighbours(p)
            .iter()
            .filter(|&&r| touched[r] && position_of[r] < position_of[p])
            .map(|&r| depth[r] + 1)
            .max()
            .unwrap_or(0);
    }
    Levels::new(region, |p| depth[p as usize])
}

/// The state of a warm re-settle's linear passes over the dirty cells.
struct WarmPasses {
    tolerance: f64,
    /// The cells updated so far.
    touched: Vec<bool>,
    /// The cells the current forward pass moved: the next one must see as unmoved those
    /// it does not reach (`Scaled::update_forward`).
    moved: Vec<u32>,
    forward_pass: bool,
    /// Each cell's value when it last dirtied its neighbours: a cell spreads when it
    /// has drifted from it by more than the tolerance, however small its steps, so
    /// no neighbour's input is ever staler than the tolerance.
    spread_at: Vec<(f64, i32)>,
    rescaled: Vec<u32>,
}

impl WarmPasses {
    fn new(grid: &Scaled, tolerance: f64) -> WarmPasses {
        WarmPasses {
            tolerance,
            touched: vec![false; grid.len()],
            moved: Vec::new(),
            forward_pass: false,
            spread_at: (0..grid.len()).map(|p| (grid.m(p), grid.k(p))).collect(),
            rescaled: Vec::new(),
        }
    }

    /// Updates bordered cell `p`; returns how far it has drifted since it last spread.
    fn update<const MASKED: bool>(&mut self, grid: &Scaled, p: usize, forward: bool) -> f64 {
        if grid.m(p) == 0.0 {
            return 0.0;
        }
        self.touched[p] = true;
        if forward && !self.forward_pass {
            self.moved
                .drain(..)
                .for_each(|c| grid.forget_rise(c as usize));
        }
        self.forward_pass = forward;
        grid.update_in_pass::<MASKED>(p, forward, &mut self.rescaled);
        if forward {
            self.moved.push(p as u32);
        }
        for r in self.rescaled.drain(..) {
            grid.refresh_around(r as usize);
        }
        let (m, k) = self.spread_at[p];
        let drift = if k == grid.k(p) {
            (grid.m(p) - m).abs() / grid.m(p)
        } else {
            1.0
        };
        if worklist::beyond(drift, self.tolerance) {
            self.spread_at[p] = (grid.m(p), grid.k(p));
        }
        drift
    }
}

/// Dijkstra from the targets through conducting cells with step cost `ln A - ln w`:
/// `log` (all `-inf` but what it sets) raised to each reached cell's largest single-path
/// contribution, a lower bound of the fixed point. Returns every cell in the order it was
/// settled (most active first; an obstacle right after its first active neighbour;
/// then the cells never reached) and how many were reached.
fn single_path_bound(
    rule: &LogRule,
    signs: &[Sign],
    removed: Option<&[u8]>,
    log: &mut [f64],
) -> (Vec<usize>, usize) {
    let (w, h) = (rule.w, rule.h);
    let mut order: Vec<usize> = Vec::with_capacity(w * h);
    let mut queued = vec![false; w * h];
    let mut heap = BinaryHeap::new();
    for (i, &s) in signs.iter().enumerate() {
        if s == Sign::Positive {
            log[i] = rule.ln_e - rule.ln_a;
            heap.push(Entry(log[i], i));
        }
    }
    while let Some(Entry(y, i)) = heap.pop() {
        if y < log[i] || queued[i] {
            continue;
        }
        queued[i] = true;
        order.push(i);
        for (_, j, lw) in rule.links(i, removed) {
            if !signs[j].conducts() {
                // An obstacle next to activity: updated right after this cell.
                if signs[j] == Sign::Negative && !queued[j] {
                    queued[j] = true;
                    order.push(j);
                }
                continue;
            }
            let v = y + lw - rule.ln_a;
            if v > log[j] {
                log[j] = v;
                heap.push(Entry(v, j));
            }
        }
    }
    let reached = order.len();
    // The rest (behind obstacles that may turn positive, or never reached).
    order.extend((0..w * h).filter(|&i| !queued[i]));
    (order, reached)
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

#[cfg(test)]
mod tests {
    use super::*;

    /// A `size` x `size` map, 10% obstacles, the target in one corner.
    fn random_signs(size: u16, seed: u64) -> Vec<Sign> {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        let n = size as usize * size as usize;
        let mut signs: Vec<Sign> = (0..n)
            .map(|_| {
                if rng.random_bool(0.1) {
                    Sign::Negative
                } else {
                    Sign::Zero
                }
            })
            .collect();
        signs[0] = Sign::Positive;
        signs
    }

    #[test]
    fn both_steps_share_one_sweep_budget() {
        let p = ShuntingParams {
            max_sweeps: 10,
            ..ShuntingParams::default()
        };
        let signs = random_signs(96, 3);
        let (_, settle) = LogField::settle(&p, 96, 96, &signs).unwrap();
        // The map needs more than 20 pairs; the linear ones use the whole budget.
        assert!(
            (20 * 96 * 96 * 8 / 10..20 * 96 * 96).contains(&(settle.updates as usize)),
            "{settle:?}"
        );
        assert_eq!(
            settle,
            LogSettle {
                linear_sweeps: 10,
                sweeps: 0,
                converged: false,
                scales: 1,
                // Ten pairs over the cells the bound reached (about 90% of them).
                updates: settle.updates,
            }
        );
    }

    /// A `size` x `size` serpentine: walls on every other row, open at alternate ends,
    /// the target in one corner; the corridor is about `size * size / 2` cells long.
    fn serpentine_signs(size: u16) -> Vec<Sign> {
        let n = size as usize;
        let mut signs = vec![Sign::Zero; n * n];
        for y in (1..n).step_by(2) {
            let gap = if y % 4 == 1 { n - 1 } else { 0 };
            for x in (0..n).filter(|&x| x != gap) {
                signs[y * n + x] = Sign::Negative;
            }
        }
        signs[0] = Sign::Positive;
        signs
    }

    /// Asserts that two settles of one map agree: positive logs within 1e-6 (each settled
    /// to the tolerance, from different starts), negative activities within
    /// `negative_within`, zeros alike, and the same move from every cell.
    fn assert_same_field(
        plain: &LogField,
        fast: &LogField,
        p: &ShuntingParams,
        negative_within: f64,
        name: &str,
    ) {
        for y in 0..plain.height() {
            for x in 0..plain.width() {
                let c = Cell::new(x, y);
                match (plain.get(c), fast.get(c)) {
                    (Activity::Positive { log: a }, Activity::Positive { log: b }) => {
                        assert!((a - b).abs() < 1e-6, "{name}: at {c:?}, logs {a} and {b}")
                    }
                    (Activity::Negative(a), Activity::Negative(b)) => assert!(
                        (a - b).abs() <= negative_within,
                        "{name}: at {c:?}, activities {a} and {b}"
                    ),
                    (a, b) => assert_eq!(a, b, "{name}: at {c:?}"),
                }
                assert_eq!(
                    plain.next_cell(c, p),
                    fast.next_cell(c, p),
                    "{name}: from {c:?}"
                );
            }
        }
    }

    #[test]
    fn the_linear_sweeps_reach_the_log_space_fixed_point_in_every_scale() {
        let p = ShuntingParams::default();
        // On the random map all activities end in one scale (the far corner is about
        // e^-166), though the bound starts some in the next; along the serpentine's
        // 2,000 cells of corridor activity falls to about e^-4,634: 14 scales of
        // 2^512 (e^355) each, with cells on every contour between them.
        for (name, size, signs, scales) in [
            ("random", 96, random_signs(96, 3), 1),
            ("serpentine", 64, serpentine_signs(64), 14),
        ] {
            for corners in [Corners::Cut, Corners::Avoid] {
                let name = &format!("{name}, {corners:?}");
                let (plain, plain_settle) =
                    LogField::settle_with(&p, size, size, &signs, corners, false, 1).unwrap();
                assert!(plain_settle.converged, "{name}: {plain_settle:?}");
                let (fast, settle) =
                    LogField::settle_with(&p, size, size, &signs, corners, true, 1).unwrap();
                assert!(settle.converged, "{name}: {settle:?}");
                // The log-space sweeps find nothing left to do.
                assert_eq!(settle.sweeps, 1, "{name}: {settle:?}");
                if corners == Corners::Cut {
                    assert_eq!(settle.scales, scales, "{name}: {settle:?}");
                }
                assert_same_field(&plain, &fast, &p, 0.0, name);
            }
        }
    }

    #[test]
    fn a_warm_resettle_after_a_map_change_is_the_cold_settle() {
        use crate::movingai::GridMap;
        use rand::SeedableRng;
        let p = ShuntingParams::default();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(4);
        for (name, map) in [
            ("random", GridMap::random(80, 80, 0.1, &mut rng)),
            ("rooms", GridMap::rooms(80, 80, 10, &mut rng)),
            ("maze", GridMap::maze(63, 63, &mut rng)),
        ] {
            let (w, h) = (map.width, map.height);
            let n = w as usize;
            let signs_of = |blocked: &[bool]| -> Vec<Sign> {
                let mut s: Vec<Sign> = blocked
                    .iter()
                    .map(|&b| if b { Sign::Negative } else { Sign::Zero })
                    .collect();
                s[n + 1] = Sign::Positive;
                s
            };
            // A 6 x 6 block of obstacles placed at (x, y), the goal's cell kept free.
            let with_block = |x: usize, y: usize| {
                let mut b = map.blocked.clone();
                for yy in y..y + 6 {
                    for xx in x..x + 6 {
                        b[yy * n + xx] = true;
                    }
                }
                b[n + 1] = false;
                b
            };
            let (c, m) = (n / 2, n / 2 + 4);
            let changes = [
                ("appears", map.blocked.clone(), with_block(c, c)),
                ("vanishes", with_block(c, c), map.blocked.clone()),
                ("moves", with_block(c, c), with_block(m, c)),
            ];
            for corners in [Corners::Cut, Corners::Avoid] {
                for (change, before, after) in &changes {
                    let label = format!("{name}, {corners:?}, a block {change}");
                    let (old, _) =
                        LogField::settle_on(&p, w, h, &signs_of(before), corners, 1).unwrap();
                    let signs = signs_of(after);
                    let (cold, cold_settle) =
                        LogField::settle_on(&p, w, h, &signs, corners, 1).unwrap();
                    let (warm, warm_settle) = old.resettle(&p, &signs, corners).unwrap().unwrap();
                    assert!(warm_settle.converged, "{label}: {warm_settle:?}");
                    assert_same_field(&cold, &warm, &p, 1e-6, &label);
                    // Where the change is local it does less work than the cold settle
                    // (not always fewer sweeps: on an 80 x 80 map the cold one needs
                    // about 20). In the maze a block opening corridors reaches most of
                    // it, and the cold settle needs 8 sweeps there.
                    assert!(
                        name == "maze" || warm_settle.updates < cold_settle.updates,
                        "{label}: warm {warm_settle:?}, cold {cold_settle:?}"
                    );
                }
            }
        }
        // Another grid's field is no start, nor another goal's.
        let (small, _) = LogField::settle(&p, 4, 4, &[Sign::Positive; 16]).unwrap();
        assert!(
            small
                .resettle(&p, &[Sign::Zero; 25], Corners::Cut)
                .is_none()
        );
        let mut moved = [Sign::Positive; 16];
        moved[5] = Sign::Zero;
        assert!(small.resettle(&p, &moved, Corners::Cut).is_none());
    }

    #[test]
    fn the_field_is_the_same_to_the_bit_on_any_number_of_threads() {
        use crate::movingai::GridMap;
        use rand::SeedableRng;
        let p = ShuntingParams::default();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        // Levels wide enough to split over threads (the random map's reach 300 cells),
        // with activities over two scales, so that updates in a split level rescale
        // cells; the maze's levels are too small to split.
        for (name, map, corners, threads) in [
            (
                "random",
                GridMap::random(256, 256, 0.1, &mut rng),
                Corners::Avoid,
                &[2, 3][..],
            ),
            (
                "rooms",
                GridMap::rooms(300, 200, 12, &mut rng),
                Corners::Cut,
                &[2],
            ),
            (
                "maze",
                GridMap::maze(127, 127, &mut rng),
                Corners::Avoid,
                &[2],
            ),
        ] {
            let n = map.width as usize;
            let mut signs: Vec<Sign> = map
                .blocked
                .iter()
                .map(|&b| if b { Sign::Negative } else { Sign::Zero })
                .collect();
            signs[n + 1] = Sign::Positive;
            // Below `MIN_PARALLEL_CELLS`: `settle_with` takes the threads it is given.
            let settle = |threads| {
                LogField::settle_with(&p, map.width, map.height, &signs, corners, true, threads)
                    .unwrap()
            };
            let (one, one_settle) = settle(1);
            assert!(one_settle.converged, "{name}: {one_settle:?}");
            assert!(one_settle.scales >= 2, "{name}: {one_settle:?}");
            for &threads in threads {
                let (many, many_settle) = settle(threads);
                assert_eq!(many_settle, one_settle, "{name}, {threads} threads");
                assert!(
                    many.log
                        .iter()
                        .zip(&one.log)
                        .all(|(a, b)| a.to_bits() == b.to_bits())
                        && many == one,
                    "{name}: the field on {threads} threads differs"
                );
            }
        }
    }

    #[test]
    fn without_corner_cutting_no_step_passes_an_obstacle() {
        let p = ShuntingParams::default();
        let signs = random_signs(64, 9);
        let blocked = |x: i32, y: i32| {
            (0..64).contains(&x)
                && (0..64).contains(&y)
                && signs[y as usize * 64 + x as usize] == Sign::Negative
        };
        let (cut, _) = LogField::settle_on(&p, 64, 64, &signs, Corners::Cut, 1).unwrap();
        let (avoid, _) = LogField::settle_on(&p, 64, 64, &signs, Corners::Avoid, 1).unwrap();
        let (mut passed, mut differ) = (0, 0);
        for y in 0..64u16 {
            for x in 0..64u16 {
                let c = Cell::new(x, y);
                if signs[y as usize * 64 + x as usize] == Sign::Negative {
                    continue;
                }
                let (dx, dy) = {
                    let n = avoid.next_cell(c, &p);
                    (n.x as i32 - x as i32, n.y as i32 - y as i32)
                };
                if dx != 0 && dy != 0 {
                    let (x, y) = (x as i32, y as i32);
                    assert!(
                        !blocked(x + dx, y) && !blocked(x, y + dy),
                        "{c:?} steps by ({dx}, {dy}) past a corner"
                    );
                }
                let n = cut.next_cell(c, &p);
                let (ex, ey) = (n.x as i32 - x as i32, n.y as i32 - y as i32);
                if ex != 0
                    && ey != 0
                    && (blocked(x as i32 + ex, y as i32) || blocked(x as i32, y as i32 + ey))
                {
                    passed += 1;
                }
                differ += usize::from(cut.get(c) != avoid.get(c));
            }
        }
        // The rule matters here: with corners cut, some moves pass one.
        assert!(
            passed > 0 && differ > 0,
            "{passed} corner moves, {differ} cells differ"
        );
        // Without obstacles there is no corner to keep off: the same field, bit for bit.
        let open: Vec<Sign> = signs
            .iter()
            .map(|&s| if s == Sign::Negative { Sign::Zero } else { s })
            .collect();
        let (a, a_settle) = LogField::settle_on(&p, 64, 64, &open, Corners::Avoid, 1).unwrap();
        let (c, c_settle) = LogField::settle_on(&p, 64, 64, &open, Corners::Cut, 1).unwrap();
        assert_eq!(a_settle, c_settle);
        assert!(
            a.log == c.log && a.negative == c.negative,
            "the open fields differ"
        );
    }

    #[test]
    fn thin_and_empty_grids_settle_as_in_log_space() {
        let p = ShuntingParams::default();
        use Sign::{Held as H, Negative as N, Positive as P, Zero as Z};
        let cases: [(u16, u16, Vec<Sign>); 6] = [
            (1, 1, vec![P]),
            (1, 1, vec![Z]),
            (1, 6, vec![Z, Z, N, Z, Z, P]),
            (7, 1, vec![P, Z, Z, Z, Z, Z, Z]),
            (3, 3, vec![Z; 9]),
            (3, 2, vec![N, P, N, H, Z, N]),
        ];
        for (w, h, signs) in cases {
            let (plain, _) =
                LogField::settle_with(&p, w, h, &signs, Corners::Cut, false, 1).unwrap();
            let (fast, settle) =
                LogField::settle_with(&p, w, h, &signs, Corners::Cut, true, 1).unwrap();
            assert!(settle.converged, "{w}x{h} {signs:?}: {settle:?}");
            // Obstacles next to the target settle up to about 2e-9 apart here.
            assert_same_field(&plain, &fast, &p, 1e-6, &format!("{w}x{h} {signs:?}"));
        }
    }
}
