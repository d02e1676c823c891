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
//!    with each activity kept as `m e^s`, a multiple of its own scale `s` (it starts at
//!    the bound). A cell's coefficients `w / A e^(s_j - s_i)` are stored, so an update
//!    is eight multiply-adds instead of the log-space update's eight exponentials; when
//!    `m` grows past 1e100, or a neighbour's scale runs far ahead, the cell's scale is
//!    raised and its coefficients redone, so nothing underflows or overflows. On these
//!    cells this is the log-space iteration step for step (a diagonal rescaling changes
//!    no Gauss-Seidel iterate), at a fraction of the cost; holding the obstacles at no
//!    activity keeps its limit below the fixed point, so it stays a sub-solution.
//! 3. Gauss-Seidel sweeps of the log-space equations over all cells, in the same order
//!    and back, until a backward pass changes no log-activity by more than `tolerance`
//!    (a relative change of the activity): they settle the obstacles (which pass
//!    nothing in step 2) and polish the rest, usually in one sweep pair. Every update is
//!    increasing in every neighbour, so from a sub-solution the sweeps of both steps
//!    rise monotonically to the fixed point, in any order.
//!
//! # Cost
//!
//! In log space the update of a free cell is invariant to adding a constant to all its
//! neighbours, so the sweeps close the gap between the single-path bound and the
//! multi-path fixed point (about 1,100 in log at the far corner of a 1024 x 1024 map)
//! at a bounded rate per sweep: the sweeps needed grow with the grid (measured with
//! `examples/large_settle.rs` on random maps with 10% obstacles: 44, 70, 118, 203 and
//! 363 sweep pairs at 64, 128, 256, 512 and 1024 cells a side). The scaled linear
//! sweeps of step 2 need exactly as many as the log-space ones did, but cost a quarter
//! as much at 1024 (12-13 s instead of 43-49 s on one core of this machine, where
//! gradient ascent then crosses the map along a path 1.0055 times the shortest:
//! `tests/large.rs`) and a tenth at 512 (0.8 s instead of 8.2 s); at 1024 the 96 bytes
//! a cell's row takes make each sweep wait on memory. Over-relaxing the linear sweeps
//! (1.3: 118 sweep pairs at 256 became 93, but 512 no longer converged; 1.6 and 1.9:
//! slower) did not help. In log space, neither visiting cells in the field's own
//! order, nor a seed with the open-space decay rate, nor over-relaxation changed the
//! count; nor did raster sweeps in the four diagonal orders of fast sweeping (68 cycles
//! of four at 256, no faster), nor shifting, in the forward pass, each not-yet-updated
//! neighbour by the rise its updated neighbours just had (118 sweep pairs at 256 became
//! 112), nor marching through the Dijkstra order in windows each iterated to the
//! tolerance, earlier cells frozen (1,000 to 3,500 updates a cell at 256, and 109 sweep
//! pairs still to do after it: the slow rise is local, not only a matter of distance).
//! The count is Gauss-Seidel's own. Measured at 256 against the settled answer, the
//! error in log space is smooth in the distance from the target: after one sweep pair
//! a ramp (about 1.6 per fortieth of the distance, 65 at the far corner), whose start
//! moves outward by about half a fortieth a sweep pair while its slope shrinks (far
//! corner 51, 40, 25, 8, 1.6 after 5, 10, 20, 40, 60 pairs). A better seed would only
//! start that profile lower; extrapolating each cell's rise from one pair to the next
//! (heavy-ball momentum, 0.5 and 0.8, from the start or only while the change is above
//! 1e-2 or 1e-1) made it slower (118 sweep pairs at 256 became 132 and 164). An error
//! this smooth is what a coarse grid removes, so a settle of a 1024 x 1024 map in the
//! issue's 5 s needs a method that solves along the direction activity flows, not
//! cheaper sweeps: at 1024 one sweep pair of step 2 already costs about 31 ms, and 363
//! of them are 11 s. Prototypes of that, none kept:
//!
//! - Newton's method on the log-space equations (from the bound it stays a
//!   sub-solution), each linear step `(I - P) d = F(y) - y` (`P_ij` neighbour j's share
//!   of cell i's sum, row-stochastic away from targets) solved by V-cycles of multigrid
//!   with 2 x 2 aggregates, Galerkin coarse levels, Gauss-Seidel in Dijkstra order and
//!   a least-squares step length on each correction (without it the cycles diverged).
//!   It converged in 8 to 10 Newton steps to the same fixed point, but each cycle
//!   contracted only by 0.6 to 0.8 and the cycles grew with the map (about 100 at 256,
//!   195 at 512): 1.0 s and 10.7 s, against 0.12 s and 0.8 s for the sweeps. With
//!   aggregates of one band of the bound (as wide as the costliest step) and one tile,
//!   and the V-cycle as preconditioner of GMRES, 5 to 7 Newton steps of 14 to 18
//!   iterations each at 1024: still more work than the sweeps.
//! - The same aggregates (band and 4 x 4 tile) as a two-level correction of step 2:
//!   after each sweep pair, the log-space residuals and `I - P` summed over aggregates,
//!   one V-cycle over coarser levels (tiles halved each level, bands from the second;
//!   one forward sweep down, a backward and a forward one up; 20 sweep pairs on the
//!   last, about 500 unknowns), scaled by its least-squares step and added to the logs.
//!   It had to wait while any cell's log residual was above about 5 (after the first
//!   pair at 1024 they reach 223, and corrections from there overshot for dozens of
//!   sweeps). On random maps with 10% obstacles it needed 17, 23, 31, 42 and 53 sweep
//!   pairs at 64 to 1024 cells a side, and the 1024 settle took 5.3 to 5.5 s (12.1 to
//!   12.8 s for the sweeps alone in the same session), the nearest to the target so
//!   far. But a correction costs about three sweep pairs, and on structured maps the
//!   aggregates do not hold the slow error (against the same sweeps without
//!   corrections): `planner bench` on generated rooms of 16 at 1024 went from 254 to
//!   165 sweep pairs but from 7.1 s to 15.7 s a plan, on a 511 maze from 312-475 to
//!   252-388 pairs and from 1.1 s to 4.4 s, and random 256 from 0.13 s to 0.16-0.21 s.
//!   Splitting each aggregate into its connected parts (pieces on either side of a wall
//!   apart) changed little (maze 286-424 pairs, rooms of 16 at 512 59-115 against
//!   142-172 without corrections, slower still). Stopping the corrections once ten of
//!   them failed to divide the largest change by ten stopped them on the random maps
//!   too, and the sweeps after them needed nearly the full count (302 against 363 at
//!   1024): what the corrections leave is still the smooth error. Twice as fast on open
//!   maps and two to four times slower on structured ones is no default, and it still
//!   misses 5 s.
//! - Activities as `m 2^n` with each neighbour's factor an exact power of two in `f32`
//!   (64 bytes a row instead of 96, no exponentials when a cell is lifted): 1024 in
//!   10.1 s against 12.1 s, but 10 to 25% slower at 128 to 512 (lifting at `2^60`, the
//!   range `f32` factors allow, lifts more often); not kept either.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use rc_world::{Cell, NEIGHBOURS};

use crate::field::{HELD, Settle};
use crate::params::{ParamError, Plateau, ShuntingParams};

/// Where the linear sweeps lift a cell's scale: far from both ends of `f64`, with room
/// for eight neighbours' terms of up to its square.
const LIFT_ABOVE: f64 = 1e100;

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
    /// Forward-and-backward sweep pairs of the linear equations, in scaled form.
    pub linear_sweeps: u32,
    /// Forward-and-backward sweep pairs in log space after them (the two together stay
    /// within `max_sweeps`).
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
        let (field, settle, _) = Self::settle_with(params, width, height, signs, Some(LIFT_ABOVE))?;
        Ok((field, settle))
    }

    /// [`Self::settle`] with the linear sweeps lifting at `lift_above`, or without them
    /// (`None`): the tests' handles on the accelerator.
    fn settle_with(
        params: &ShuntingParams,
        width: u16,
        height: u16,
        signs: &[i8],
        lift_above: Option<f64>,
    ) -> Result<(LogField, LogSettle, Linear), ParamError> {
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
        let reached = order.len();
        for (i, &s) in signs.iter().enumerate() {
            if s == -1 {
                negative[i] = -params.e / params.a;
            }
            // The rest (behind obstacles that may turn positive, or never reached).
            if !queued[i] {
                order.push(i);
            }
        }

        // 2. Gauss-Seidel sweeps of the linear equations, each activity a multiple of its
        // own scale: most of the way to the fixed point at a fraction of the cost.
        let linear = match lift_above {
            Some(at) => scaled_sweeps(
                params,
                (w, h),
                signs,
                &steps,
                &order[..reached],
                at,
                &mut log,
            ),
            None => Linear::default(),
        };

        // 3. Gauss-Seidel sweeps in log space to the fixed point.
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
        // The linear sweeps' pairs count against the same budget.
        let polish = sweep_pairs(
            &order,
            params.max_sweeps.saturating_sub(linear.sweeps),
            params.tolerance,
            |i| update(&mut log, &mut negative, i),
        );
        let settle = LogSettle {
            linear_sweeps: linear.sweeps,
            sweeps: polish.sweeps,
            converged: polish.converged,
        };
        Ok((
            LogField {
                width,
                height,
                log,
                negative,
            },
            settle,
            linear,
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

/// Eq. 1's linear equations over the free and target cells that activity reaches
/// (obstacles and held cells pass nothing here; the log-space sweeps settle them), each
/// activity kept as `m[k] e^{scale[k]}`, positions `k` in Dijkstra's order.
struct Scaled<'a> {
    steps: &'a [(i32, i32, f64)],
    /// A cell whose `m` passes this is lifted; one whose update would pass its square
    /// (a neighbour ran far ahead) catches up first. Its square must stay finite.
    lift_above: f64,
    ln_a: f64,
    e_over_a: f64,
    target: Vec<bool>,
    rows: Vec<Row>,
    /// One more than there are cells: `m[none]` stays 0, the missing neighbour.
    m: Vec<f64>,
    scale: Vec<f64>,
    inputs: Vec<f64>,
    stats: Linear,
}

/// How the linear sweeps went.
#[derive(Clone, Copy, Debug, Default)]
struct Linear {
    sweeps: u32,
    lifts: u64,
    catch_ups: u64,
}

/// One cell's neighbours (positions, or `none`) and coefficients
/// `w_kj / A e^{scale_j - scale_k}`, side by side for the sweep's memory traffic.
#[derive(Clone, Copy)]
struct Row {
    nb: [u32; 8],
    coef: [f64; 8],
}

impl Scaled<'_> {
    fn none(&self) -> u32 {
        self.rows.len() as u32
    }

    fn coefficient(&self, k: usize, j: u32, slot: usize) -> f64 {
        if j == self.none() {
            0.0
        } else {
            (self.steps[slot].2 - self.ln_a + self.scale[j as usize] - self.scale[k]).exp()
        }
    }

    /// Cell k's coefficients and input from the scales.
    fn fill_row(&mut self, k: usize) {
        self.inputs[k] = if self.target[k] {
            self.e_over_a * (-self.scale[k]).exp()
        } else {
            0.0
        };
        for slot in 0..8 {
            self.rows[k].coef[slot] = self.coefficient(k, self.rows[k].nb[slot], slot);
        }
    }

    /// Raises cell k's scale by `d`, its activity unchanged: its row, its input, and
    /// its neighbours' entries for it (the opposite direction) are redone.
    fn lift(&mut self, k: usize, d: f64) {
        self.scale[k] += d;
        self.m[k] *= (-d).exp();
        self.fill_row(k);
        for slot in 0..8 {
            let j = self.rows[k].nb[slot];
            if j != self.none() {
                let back = (slot + 4) % 8;
                self.rows[j as usize].coef[back] = self.coefficient(j as usize, k as u32, back);
            }
        }
    }

    fn sum(&self, k: usize) -> f64 {
        let row = &self.rows[k];
        let mut sum = self.inputs[k];
        for slot in 0..8 {
            sum += row.coef[slot] * self.m[row.nb[slot] as usize];
        }
        sum
    }

    /// One Gauss-Seidel update; returns the relative change of the activity.
    fn update(&mut self, k: usize) -> f64 {
        let mut sum = self.sum(k);
        if sum.is_nan() || sum >= self.lift_above * self.lift_above {
            // A neighbour whose scale rose far above this one's while it waited (its
            // coefficient may even have overflowed): catch up, from the scales.
            let d = (0..8)
                .filter(|&slot| self.rows[k].nb[slot] != self.none())
                .map(|slot| {
                    let j = self.rows[k].nb[slot] as usize;
                    self.steps[slot].2 - self.ln_a + self.scale[j] - self.scale[k]
                })
                .fold(f64::NEG_INFINITY, f64::max);
            self.lift(k, d);
            self.stats.catch_ups += 1;
            sum = self.sum(k);
        }
        let change = (sum - self.m[k]).abs() / sum;
        self.m[k] = sum;
        if sum > self.lift_above {
            self.lift(k, sum.ln());
            self.stats.lifts += 1;
        }
        change
    }
}

/// Gauss-Seidel sweeps of [`Scaled`], forward and back over Dijkstra's `order`, until a
/// backward pass changes no activity by more than `tolerance`; then `log` is raised to
/// the result. An update is eight multiply-adds, not the log-space update's eight
/// exponentials; a cell is lifted when its `m` passes `lift_above` or a neighbour's
/// scale runs far above its own, so nothing overflows or underflows. The scales start at
/// `log`, a sub-solution, from which the iteration rises monotonically: `log` stays a
/// sub-solution, and the log-space sweeps after this only polish it.
fn scaled_sweeps(
    params: &ShuntingParams,
    (w, h): (usize, usize),
    signs: &[i8],
    steps: &[(i32, i32, f64)],
    order: &[usize],
    lift_above: f64,
    log: &mut [f64],
) -> Linear {
    let n = order.len();
    let none = n as u32;
    let active: Vec<bool> = order
        .iter()
        .map(|&i| (signs[i] == 0 || signs[i] == 1) && log[i].is_finite())
        .collect();
    let mut at = vec![none; w * h];
    for (k, &i) in order.iter().enumerate() {
        if active[k] {
            at[i] = k as u32;
        }
    }
    let mut rows = vec![
        Row {
            nb: [none; 8],
            coef: [0.0; 8],
        };
        n
    ];
    let cells: Vec<usize> = (0..n).filter(|&k| active[k]).collect();
    for &k in &cells {
        let i = order[k];
        let (x0, y0) = ((i % w) as i32, (i / w) as i32);
        for (slot, &(dx, dy, _)) in steps.iter().enumerate() {
            let (x, y) = (x0 + dx, y0 + dy);
            if x >= 0 && y >= 0 && x < w as i32 && y < h as i32 {
                rows[k].nb[slot] = at[y as usize * w + x as usize];
            }
        }
    }
    let mut m = vec![1.0; n + 1];
    m[n] = 0.0;
    let mut system = Scaled {
        steps,
        lift_above,
        ln_a: params.a.ln(),
        e_over_a: params.e / params.a,
        target: order.iter().map(|&i| signs[i] == 1).collect(),
        rows,
        m,
        scale: order.iter().map(|&i| log[i]).collect(),
        inputs: vec![0.0; n],
        stats: Linear::default(),
    };
    for &k in &cells {
        system.fill_row(k);
    }
    system.stats.sweeps = sweep_pairs(&cells, params.max_sweeps, params.tolerance, |k| {
        system.update(k)
    })
    .sweeps;
    for &k in &cells {
        if system.m[k] > 0.0 {
            let v = system.scale[k] + system.m[k].ln();
            let i = order[k];
            if v > log[i] {
                log[i] = v;
            }
        }
    }
    system.stats
}

/// Forward-and-backward Gauss-Seidel pairs over `order`, at most `max`, until a backward
/// pass changes no cell by more than `tolerance` (`update` returns a cell's change).
fn sweep_pairs(
    order: &[usize],
    max: u32,
    tolerance: f64,
    mut update: impl FnMut(usize) -> f64,
) -> Settle {
    for sweep in 1..=max {
        // Most active first carries each cell's upstream activity in one pass; the
        // reverse pass carries back what its less active neighbours add.
        for &i in order {
            update(i);
        }
        let mut change = 0.0f64;
        for &i in order.iter().rev() {
            let c = update(i);
            // A NaN would slip through `max`: it must never count as converged.
            change = if c.is_nan() {
                f64::INFINITY
            } else {
                change.max(c)
            };
        }
        if change <= tolerance {
            return Settle {
                sweeps: sweep,
                converged: true,
            };
        }
    }
    Settle {
        sweeps: max,
        converged: false,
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

#[cfg(test)]
mod tests {
    use super::*;

    /// A `size` x `size` map, 10% obstacles, the target in one corner.
    fn random_signs(size: u16, seed: u64) -> Vec<i8> {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        let n = size as usize * size as usize;
        let mut signs: Vec<i8> = (0..n)
            .map(|_| if rng.random_bool(0.1) { -1 } else { 0 })
            .collect();
        signs[0] = 1;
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
        assert_eq!(
            settle,
            LogSettle {
                linear_sweeps: 10,
                sweeps: 0,
                converged: false
            }
        );
    }

    #[test]
    fn the_linear_sweeps_reach_the_log_space_fixed_point_whenever_they_lift() {
        let p = ShuntingParams::default();
        let size = 96;
        let signs = random_signs(size, 3);
        let (plain, plain_settle, _) = LogField::settle_with(&p, size, size, &signs, None).unwrap();
        assert!(
            plain_settle.converged && plain_settle.sweeps > 20,
            "{plain_settle:?}"
        );
        // 1e100 never lifts on a map this small (the rise over the bound is about 100
        // in log); 1e3 lifts and catches up all the time.
        for (lift_above, lifts) in [(LIFT_ABOVE, false), (1e3, true)] {
            let (fast, settle, linear) =
                LogField::settle_with(&p, size, size, &signs, Some(lift_above)).unwrap();
            assert!(settle.converged, "{settle:?}");
            // The log-space sweeps find nothing left to do.
            assert_eq!(settle.sweeps, 1, "{settle:?}");
            assert_eq!(settle.linear_sweeps, linear.sweeps);
            assert_eq!(linear.lifts > 0, lifts, "{linear:?}");
            assert_eq!(linear.catch_ups > 0, lifts, "{linear:?}");
            let mut worst = 0.0f64;
            for y in 0..size {
                for x in 0..size {
                    let c = Cell::new(x, y);
                    match (plain.get(c), fast.get(c)) {
                        (Activity::Positive { log: a }, Activity::Positive { log: b }) => {
                            worst = worst.max((a - b).abs())
                        }
                        (a, b) => assert_eq!(a, b, "at {c:?}"),
                    }
                    assert_eq!(plain.next_cell(c, &p), fast.next_cell(c, &p), "from {c:?}");
                }
            }
            assert!(
                worst < 1e-6,
                "logs differ by {worst} (lift above {lift_above:e})"
            );
        }
    }
}
