//! Eq. 1's linear equations in scaled form (`m 2^(512 k)` per cell), the log-space
//! settle's accelerator ([`crate::logfield`], step 2 of its method), and their sweeps.

use std::cell::UnsafeCell;
use std::sync::atomic::Ordering::Relaxed;
use std::sync::atomic::{AtomicI32, AtomicU16};

use crate::field::{Settle, Sign};
use crate::levels::Levels;
use crate::params::ShuntingParams;

/// Activities are kept as `m 2^(SPAN k)`: a scale step spans this many binary orders.
const SPAN: i32 = 512;
/// `m` stays within `2^-(SPAN/2) .. 2^(SPAN/2)`, so a neighbour one scale step above or
/// below is still a normal, finite `f64` in a cell's own scale.
const HALF: i32 = SPAN / 2;
const HIGH: f64 = pow2(HALF);
/// Log-activity spanned by one scale step.
const STEP: f64 = SPAN as f64 * std::f64::consts::LN_2;

/// `2^n` as an `f64`, built from its exponent bits: 0 for `n` below -1022 (such a term
/// is far below the sum it joins, which is taken in the largest scale around it), and
/// `2^1023` for `n` above 1023 (never asked for: a rescale moves by one scale step, as a
/// sum is at least the share of its largest neighbour, whose `m` is at least `2^-HALF`).
const fn pow2(n: i32) -> f64 {
    let n = if n < -1023 {
        -1023
    } else if n > 1023 {
        1023
    } else {
        n
    };
    f64::from_bits(((n + 1023) as u64) << 52)
}

/// A cell that takes the general update: a target, or one with a neighbour in
/// another scale.
const GENERAL: u16 = 1;
const TARGET: u16 = 2;
/// A cell with an attenuation ([`crate::LogField::settle_costed`]): it takes the general
/// update, which applies its factor, so the fast one is unchanged.
const COSTED: u16 = 4;
/// Bits 4 to 7 of a cell's flags: its diagonal steps NE, SE, SW and NW that
/// [`crate::Corners::Avoid`] removed (neighbours `NEIGHBOURS[1]`, `[3]`, `[5]`, `[7]`).
const REMOVED_SHIFT: u32 = 4;

/// For each mask of `B` bits (`N` = 2^B of them), a factor per bit: `set` where the bit
/// is set, `clear` where not.
const fn bit_factors<const B: usize, const N: usize>(set: f64, clear: f64) -> [[f64; B]; N] {
    let mut t = [[clear; B]; N];
    let mut i = 0;
    while i < N {
        let mut b = 0;
        while b < B {
            if i >> b & 1 == 1 {
                t[i][b] = set;
            }
            b += 1;
        }
        i += 1;
    }
    t
}

/// The factors of the diagonal terms NE, SE, SW, NW for each set of removed diagonals:
/// 0 for a removed one, else 1 (exact: a term times 1 is the term).
const KEEP: [[f64; 4]; 16] = bit_factors(0.0, 1.0);

/// A forward pass predicts that a neighbour it has not reached yet will move as the ones
/// it has (see [`Scaled::update_forward`]), by a factor kept within `1 / PREDICTION` ..
/// `PREDICTION`: where a region has just opened, a cell's first update can multiply it
/// by many orders, and such a prediction overshoots and oscillates.
const PREDICTION: f64 = 4.0;

/// The share of the earlier neighbours' mean rise that a forward update predicts for the
/// later ones. At 1 a rise is carried downstream undamped (a cell that takes its
/// earlier neighbours' mean passes it on whole), so a disturbance anywhere reaches the
/// map's far side every forward pass, fanning out, and the backward pass must undo it:
/// at 4096 x 4096 wedges of about 640,000 cells stayed unsettled for over a thousand
/// pairs. At 0.9 a disturbance fades within a few dozen cells (decision record 0008).
const DAMPING: f64 = 0.9;

/// For each mask of later neighbours ([`rc_lattice::NEIGHBOURS`] order, bit `n` for
/// neighbour `n`), each neighbour's factor: 1 for a later one, else 0.
const LATER: [[f64; 8]; 256] = bit_factors(1.0, 0.0);

/// Bits 8 to 15: the neighbours after the cell in the sweep order (bit `8 + n` for
/// neighbour `n`).
const LATER_SHIFT: u32 = 8;

/// The removed diagonals in a cell's flags, as bits 0 to 3.
fn removed_of(flags: u16) -> u8 {
    (flags >> REMOVED_SHIFT & 0xf) as u8
}

/// Whether neighbour `k` (in [`rc_lattice::NEIGHBOURS`] order) is connected, given the removed
/// diagonals `removed` ([`removed_of`] a cell's flags).
fn connected(removed: u8, k: usize) -> bool {
    k.is_multiple_of(2) || removed >> (k / 2) & 1 == 0
}

/// Eq. 1's linear equations over the free and target cells that activity reaches
/// (obstacles, held and unreached cells are 0 here and pass nothing; the log-space
/// sweeps settle them), on a grid with a border of empty cells.
///
/// Each activity is `m 2^(SPAN k)` with `m` within `2^-256 .. 2^256` and `k` an integer
/// scale per cell. Activity changes by at most `A / w` from a cell to a neighbour at the
/// fixed point and in the bound, so a scale changes only along a few contours of the
/// landscape: a cell whose eight neighbours share its scale (99% of them on a random
/// 1024 x 1024 map) is updated with eight additions and two multiplications, from no
/// stored row; the rest take every term relative to the largest scale around them.
/// Nothing overflows or underflows whatever the range of activities.
///
/// Each cell also keeps which of its neighbours come after it in the sweep order, and
/// by how much its last forward update moved it: the forward passes' prediction
/// ([`Self::update_forward`]).
///
/// Threads sweeping one depth level ([`crate::levels`]) share the grid through
/// [`Shared`]. The scales and flags are atomics (relaxed: plain moves; the levels'
/// barriers order them), and the activities plain cells: as atomics they made a sweep
/// about 1.4x slower on one thread (measured at 256, `tests/bench/large_settle.rs`).
pub(crate) struct Scaled {
    pub(crate) stride: usize,
    /// Each cell's `m`, and the factor of its last forward update less 1 (its rise,
    /// which a forward update reads beside each earlier neighbour's `m`: kept apart they
    /// cost the update twice the cache lines).
    values: Vec<Slot<[f64; 2]>>,
    k: Vec<AtomicI32>,
    flags: Vec<AtomicU16>,
    /// Orthogonal and diagonal `w / A`.
    wo: f64,
    wd: f64,
    e_over_a: f64,
    /// Each costed cell's factor `e^-a` by bordered index (empty while no cell has one).
    factor: Vec<f64>,
}

impl Scaled {
    /// An empty grid of `w` x `h` cells (and its border).
    pub(crate) fn new(params: &ShuntingParams, w: usize, h: usize) -> Scaled {
        let size = (w + 2) * (h + 2);
        let (wo, wd) = params.weights();
        Scaled {
            stride: w + 2,
            values: (0..size).map(|_| Slot(UnsafeCell::new([0.0; 2]))).collect(),
            k: (0..size).map(|_| AtomicI32::new(0)).collect(),
            flags: (0..size).map(|_| AtomicU16::new(0)).collect(),
            wo: wo / params.a,
            wd: wd / params.a,
            e_over_a: params.e / params.a,
            factor: Vec::new(),
        }
    }

    /// Bordered cells.
    pub(crate) fn len(&self) -> usize {
        self.values.len()
    }

    /// The mantissa-like factor of bordered cell `p` (0: not a cell of the system).
    #[inline(always)]
    pub(crate) fn m(&self, p: usize) -> f64 {
        // SAFETY: `Scaled` is not `Sync`; only `Shared` gives other threads a view,
        // under its rule that no cell is written while another thread reads it.
        unsafe { (*self.values[p].0.get())[0] }
    }

    #[inline(always)]
    fn set_m(&self, p: usize, v: f64) {
        // SAFETY: as in `m`.
        unsafe { (*self.values[p].0.get())[0] = v }
    }

    /// Records that `p`'s forward update multiplied it by `factor` (a NaN or an infinite
    /// factor is kept as a bound, so that a term times the rise is never a NaN: a later
    /// neighbour's term is multiplied by 0).
    #[inline(always)]
    fn set_rise(&self, p: usize, factor: f64) {
        let rise = if factor.is_nan() {
            -1.0
        } else {
            (factor - 1.0).clamp(-1.0, 1e30)
        };
        // SAFETY: as in `m` (a cell's rise is written by its own update only).
        unsafe { (*self.values[p].0.get())[1] = rise }
    }

    /// Sets every cell's later neighbours from its place in the sweep order (`place`
    /// indexed by bordered cell, for the cells of the system).
    pub(crate) fn set_order<T: PartialOrd>(&mut self, cells: &[u32], place: impl Fn(usize) -> T) {
        for &p in cells {
            let p = p as usize;
            let here = place(p);
            let mut mask = 0u16;
            for (n, q) in self.neighbours(p).into_iter().enumerate() {
                if self.m(q) != 0.0 && place(q) > here {
                    mask |= 1 << n;
                }
            }
            let flags = self.flags[p].get_mut();
            *flags = (*flags & !(0xff << LATER_SHIFT)) | mask << LATER_SHIFT;
        }
    }

    /// Forgets the factor of `p`'s last forward update: a pass over some cells only must
    /// see the others as unmoved.
    pub(crate) fn forget_rise(&self, p: usize) {
        self.set_rise(p, 1.0);
    }

    /// The scale of bordered cell `p`.
    #[inline(always)]
    pub(crate) fn k(&self, p: usize) -> i32 {
        self.k[p].load(Relaxed)
    }

    #[inline(always)]
    fn flags(&self, p: usize) -> u16 {
        self.flags[p].load(Relaxed)
    }

    /// The bordered index of cell `i` of a grid `w` wide.
    pub(crate) fn at(&self, i: usize, w: usize) -> usize {
        (i / w + 1) * self.stride + i % w + 1
    }

    /// Cell `i`'s index in a grid `w` wide from its bordered index `p`.
    pub(crate) fn cell(&self, p: usize, w: usize) -> usize {
        (p / self.stride - 1) * w + p % self.stride - 1
    }

    /// In [`rc_lattice::NEIGHBOURS`] order.
    pub(crate) fn neighbours(&self, p: usize) -> [usize; 8] {
        let s = self.stride;
        [
            p - s,
            p - s + 1,
            p + 1,
            p + s + 1,
            p + s,
            p + s - 1,
            p - 1,
            p - s - 1,
        ]
    }

    /// Puts cell `i` (bordered `p`) into the system at log-activity `y`, with its
    /// target flag, removed diagonals and attenuation (flags of the neighbours are
    /// refreshed later).
    pub(crate) fn place(
        &mut self,
        p: usize,
        y: f64,
        target: bool,
        removed_mask: u8,
        attenuation: f64,
    ) {
        let k = (y / STEP).round();
        *self.k[p].get_mut() = k as i32;
        self.values[p].0.get_mut()[0] = (y - k * STEP).exp();
        // Bits 1, 3, 5, 7 of the mask to bits 4 to 7 of the flags.
        let m = u16::from(removed_mask);
        let diagonals = (m >> 1 & 1) | (m >> 3 & 1) << 1 | (m >> 5 & 1) << 2 | (m >> 7 & 1) << 3;
        let costed = attenuation != 0.0;
        if costed {
            if self.factor.is_empty() {
                self.factor = vec![1.0; self.values.len()];
            }
            self.factor[p] = (-attenuation).exp();
        }
        *self.flags[p].get_mut() = if target { TARGET } else { 0 }
            | if costed { COSTED } else { 0 }
            | diagonals << REMOVED_SHIFT;
    }

    /// The log-activity of bordered cell `p`.
    pub(crate) fn log(&self, p: usize) -> f64 {
        self.k(p) as f64 * STEP + self.m(p).ln()
    }

    /// Whether `p` takes the general update: whether a connected neighbour has another
    /// scale.
    pub(crate) fn refresh_flag(&self, p: usize) {
        let m = self.m(p);
        if m == 0.0 {
            return; // not a cell of the system
        }
        let k = self.k(p);
        let flags = self.flags(p);
        let removed = removed_of(flags);
        let mixed = self
            .neighbours(p)
            .iter()
            .enumerate()
            .any(|(n, &q)| connected(removed, n) && self.m(q) != 0.0 && self.k(q) != k);
        self.flags[p].store(
            (flags & !GENERAL) | if mixed { GENERAL } else { 0 },
            Relaxed,
        );
    }

    /// The flags of `p` and its neighbours, after `p`'s scale changed.
    pub(crate) fn refresh_around(&self, p: usize) {
        self.refresh_flag(p);
        for q in self.neighbours(p) {
            self.refresh_flag(q);
        }
    }

    /// Part `part` (0: `m`, 1: the rise) of cells `q - 1 ..= q + 1`: a row of a cell's
    /// neighbourhood, bounds-checked once.
    #[inline(always)]
    fn row(&self, q: usize, part: usize) -> [f64; 3] {
        let r: &[Slot<[f64; 2]>; 3] = self.values[q - 1..q + 2].try_into().unwrap();
        // SAFETY: as in `m`.
        r.each_ref().map(|v| unsafe { (*v.0.get())[part] })
    }

    /// [`Self::update_forward`] in a forward pass, else [`Self::update`].
    #[inline(always)]
    pub(crate) fn update_in_pass<const MASKED: bool>(
        &self,
        p: usize,
        forward: bool,
        rescaled: &mut Vec<u32>,
    ) -> f64 {
        if forward {
            self.update_forward::<MASKED>(p, rescaled)
        } else {
            self.update::<MASKED>(p, rescaled)
        }
    }

    /// One Gauss-Seidel update of cell p; returns the relative change of its activity,
    /// and names p in `rescaled` if its scale changed (then the flags around it need
    /// [`Self::refresh_around`] before a neighbour's update). `MASKED`: some cells have
    /// removed diagonals ([`crate::Corners::Avoid`]); without them the loop carries no factors
    /// at all.
    #[inline(always)]
    pub(crate) fn update<const MASKED: bool>(&self, p: usize, rescaled: &mut Vec<u32>) -> f64 {
        let flags = self.flags(p);
        if flags & (GENERAL | TARGET | COSTED) != 0 {
            return self.update_general(p, false, rescaled);
        }
        let s = self.stride;
        let row = |q| self.row(q, 0);
        let ([nw, n, ne], [w, here, e], [sw, so, se]) = (row(p - s), row(p), row(p + s));
        let orth = self.wo * ((n + so) + (w + e));
        let sum = if MASKED {
            let [kne, kse, ksw, knw] = KEEP[removed_of(flags) as usize];
            orth + self.wd * ((nw * knw + ne * kne) + (sw * ksw + se * kse))
        } else {
            orth + self.wd * ((nw + ne) + (sw + se))
        };
        let change = (sum - here).abs() / sum;
        self.set_m(p, sum);
        if sum >= HIGH {
            self.lift(p, rescaled);
        }
        change
    }

    /// [`Self::update`] in a forward pass, predicting the neighbours the pass has not
    /// reached yet. In Dijkstra's order a cell takes most of its input from the earlier
    /// neighbours, which this pass has just updated, and the rest from later ones, which
    /// still hold the last pass's values. In log space an update is invariant to moving
    /// every neighbour by one factor, so an error that is smooth over a region decays only
    /// as fast as the correction is carried outward, a few cells a pass, by those stale
    /// inputs. Taking each later neighbour as moved by the mean factor the earlier ones
    /// just moved by (weighted by their terms, and damped: [`DAMPING`]) carries it on in
    /// the same pass. At the fixed point every factor is 1, so the fixed point is
    /// unchanged, and the backward passes, which decide when the sweeps stop, stay plain
    /// Gauss-Seidel.
    #[inline(always)]
    pub(crate) fn update_forward<const MASKED: bool>(
        &self,
        p: usize,
        rescaled: &mut Vec<u32>,
    ) -> f64 {
        let flags = self.flags(p);
        if flags & (GENERAL | TARGET | COSTED) != 0 {
            return self.update_general(p, true, rescaled);
        }
        let s = self.stride;
        let (row, rises) = (|q| self.row(q, 0), |q| self.row(q, 1));
        let ([nw, n, ne], [w, here, e], [sw, so, se]) = (row(p - s), row(p), row(p + s));
        let ([rnw, rn, rne], [rw, _, re], [rsw, rso, rse]) = (rises(p - s), rises(p), rises(p + s));
        let (wo, wd) = (self.wo, self.wd);
        let terms = if MASKED {
            let [kne, kse, ksw, knw] = KEEP[removed_of(flags) as usize];
            [
                wo * n,
                wd * ne * kne,
                wo * e,
                wd * se * kse,
                wo * so,
                wd * sw * ksw,
                wo * w,
                wd * nw * knw,
            ]
        } else {
            [
                wo * n,
                wd * ne,
                wo * e,
                wd * se,
                wo * so,
                wd * sw,
                wo * w,
                wd * nw,
            ]
        };
        let moved = [rn, rne, re, rse, rso, rsw, rw, rnw];
        let later = &LATER[(flags >> LATER_SHIFT) as usize];
        // Sums as trees: a chain of eight additions each would bound the update by
        // their latency.
        let tree = |v: [f64; 8]| ((v[0] + v[4]) + (v[6] + v[2])) + ((v[7] + v[1]) + (v[5] + v[3]));
        let late = tree(std::array::from_fn(|i| terms[i] * later[i]));
        let early = tree(std::array::from_fn(|i| terms[i] - terms[i] * later[i]));
        let early_rise = tree(std::array::from_fn(|i| {
            (terms[i] - terms[i] * later[i]) * moved[i]
        }));
        let sum = early + predicted(early, early_rise) * late;
        let change = (sum - here).abs() / sum;
        self.set_m(p, sum);
        self.set_rise(p, sum / here);
        if sum >= HIGH {
            self.lift(p, rescaled);
        }
        change
    }

    #[inline(never)]
    fn update_general(&self, p: usize, forward: bool, rescaled: &mut Vec<u32>) -> f64 {
        let nb = self.neighbours(p);
        let flags = self.flags(p);
        let removed = removed_of(flags);
        // The largest scale among the connected neighbours (a removed one's must not
        // set it: the others would underflow against it).
        let top = (0..8)
            .filter(|&n| connected(removed, n) && self.m(nb[n]) != 0.0)
            .map(|n| self.k(nb[n]))
            .fold(self.k(p), i32::max);
        let rel = |q: usize| self.m(q) * pow2(SPAN.saturating_mul(self.k(q) - top));
        let term = |n: usize| {
            if connected(removed, n) {
                rel(nb[n])
            } else {
                0.0
            }
        };
        let orth = (term(0) + term(4)) + (term(6) + term(2));
        let diag = (term(7) + term(1)) + (term(5) + term(3));
        let mut sum = self.wo * orth + self.wd * diag;
        // As in `update_forward`, but for a costed cell: predicting across attenuated
        // cells made the passes oscillate (2,326 pairs where 140 do without, on a 576 x
        // 576 costmap; decision record 0011).
        if forward && flags & COSTED == 0 {
            let (mut early, mut early_rise, mut late) = (0.0, 0.0, 0.0);
            for (n, &q) in nb.iter().enumerate() {
                let t = term(n) * if n % 2 == 0 { self.wo } else { self.wd };
                if flags >> (LATER_SHIFT + n as u32) & 1 == 1 {
                    late += t;
                } else {
                    early += t;
                    // SAFETY: as in `m`.
                    early_rise += t * unsafe { (*self.values[q].0.get())[1] };
                }
            }
            sum = early + predicted(early, early_rise) * late;
        }
        if flags & TARGET != 0 {
            sum += self.e_over_a * pow2(SPAN.saturating_mul(-top));
        }
        if flags & COSTED != 0 {
            sum *= self.factor[p];
        }
        let change = (sum - rel(p)).abs() / sum;
        if forward {
            self.set_rise(p, sum / rel(p));
        }
        let before = self.k(p);
        self.set_m(p, sum);
        self.k[p].store(top, Relaxed);
        if self.rescale(p) != before {
            rescaled.push(p as u32);
        }
        change
    }

    /// [`Self::rescale`] after a fast update passed `2^HALF` (always a new scale); a
    /// call of its own, out of line, because passing the scale from the hot loop cost it
    /// about 12% at 1024.
    #[inline(never)]
    fn lift(&self, p: usize, rescaled: &mut Vec<u32>) {
        self.rescale(p);
        rescaled.push(p as u32);
    }

    /// Brings `m[p]` back within `2^-HALF .. 2^HALF` by whole scale steps (exact: a
    /// power of two); returns the scale.
    fn rescale(&self, p: usize) -> i32 {
        let m = self.m(p);
        let exponent = ((m.to_bits() >> 52) & 0x7ff) as i32 - 1023;
        let steps = (exponent + HALF).div_euclid(SPAN);
        self.set_m(p, m * pow2(-SPAN * steps));
        let k = self.k(p) + steps;
        self.k[p].store(k, Relaxed);
        k
    }
}

/// The factor by which a forward update takes the later neighbours to have moved: the
/// earlier ones' mean, damped (`1 + DAMPING * early_rise / early`), within
/// `1 / PREDICTION .. PREDICTION`; 1 without earlier neighbours.
#[inline(always)]
fn predicted(early: f64, early_rise: f64) -> f64 {
    if early > 0.0 {
        (1.0 + DAMPING * early_rise / early).clamp(1.0 / PREDICTION, PREDICTION)
    } else {
        1.0
    }
}

impl Scaled {
    /// Sweep pairs over `levels` (cells of this grid) on `threads` threads, forward passes
    /// predicting ([`Self::update_forward`]), until a backward pass changes no cell by
    /// more than `tolerance`; `masked`: some cells have removed diagonals.
    pub(crate) fn sweep_levels(
        &self,
        levels: &Levels,
        threads: usize,
        max: u32,
        tolerance: f64,
        masked: bool,
    ) -> Settle {
        let shared = Shared(self);
        let refresh = |p: u32| shared.grid().refresh_around(p as usize);
        if masked {
            let update = |p: u32, forward, r: &mut Vec<u32>| {
                shared.grid().update_in_pass::<true>(p as usize, forward, r)
            };
            levels.sweep_pairs(threads, max, tolerance, update, refresh)
        } else {
            let update = |p: u32, forward, r: &mut Vec<u32>| {
                shared
                    .grid()
                    .update_in_pass::<false>(p as usize, forward, r)
            };
            levels.sweep_pairs(threads, max, tolerance, update, refresh)
        }
    }
}

/// A cell's activity (or rise), read and written in place by the threads of one level.
struct Slot<T>(UnsafeCell<T>);

/// A [`Scaled`] grid shared by the threads of [`Levels::sweep_pairs`], which updates the
/// cells of one depth level at once and no others: an update writes its own cell and
/// reads its neighbours, which lie in other levels, and a refresh writes flags
/// (atomics) and reads activities no thread is writing. So no activity is written while
/// another thread reads it.
struct Shared<'a>(&'a Scaled);

// SAFETY: the sharing rule above; `Scaled::sweep_levels` hands it only to
// `Levels::sweep_pairs`.
unsafe impl Sync for Shared<'_> {}

impl Shared<'_> {
    fn grid(&self) -> &Scaled {
        self.0
    }
}

/// How the linear sweeps went.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Linear {
    pub(crate) sweeps: u32,
    /// How many scales the settled activities span (1 when no cell needed another).
    pub(crate) scales: u32,
    /// The cells swept.
    pub(crate) cells: usize,
}

/// Gauss-Seidel sweeps of [`Scaled`], forward and back over Dijkstra's `order`, until a
/// backward pass changes no activity by more than `tolerance`; then `log` is raised to
/// the result. The iterates start at `log`, a sub-solution; the forward passes predict
/// ([`Scaled::update_forward`]), so they may pass the limit on the way, which the
/// backward passes and the log-space sweeps after this correct.
///
/// The cells are visited not in `order` itself but by their depth in it
/// ([`crate::levels`]): the same sweeps to the bit, with the cells of one depth in
/// memory order, and on `threads` threads.
#[allow(clippy::too_many_arguments)] // the grid, its inputs and the settle's state
pub(crate) fn scaled_sweeps(
    params: &ShuntingParams,
    (w, h): (usize, usize),
    signs: &[Sign],
    attenuation: &[f64],
    removed: Option<&[u8]>,
    order: &[u32],
    log: &mut [f64],
    threads: usize,
) -> Linear {
    let mut grid = Scaled::new(params, w, h);
    let mut depth = vec![0u32; grid.len()];
    let mut cells: Vec<u32> = Vec::with_capacity(order.len());
    for &i in order {
        let i = i as usize;
        if signs[i].conducts() && log[i].is_finite() {
            let p = grid.at(i, w);
            grid.place(
                p,
                log[i],
                signs[i] == Sign::Positive,
                removed.map_or(0, |r| r[i]),
                attenuation.get(i).copied().unwrap_or(0.0),
            );
            // Neighbours already placed are the ones before p in `order`.
            depth[p] = grid
                .neighbours(p)
                .iter()
                .filter(|&&q| grid.m(q) != 0.0)
                .map(|&q| depth[q] + 1)
                .max()
                .unwrap_or(0);
            cells.push(p as u32);
        }
    }
    for &p in &cells {
        grid.refresh_flag(p as usize);
    }
    // Two neighbours never share a depth, and the earlier one has the smaller.
    grid.set_order(&cells, |p| depth[p]);
    let levels = Levels::new(cells, |p| depth[p as usize]);
    drop(depth);
    let (max, tolerance) = (params.max_sweeps, params.tolerance);
    let sweeps = grid
        .sweep_levels(&levels, threads, max, tolerance, removed.is_some())
        .sweeps;
    let (mut low, mut high) = (i32::MAX, i32::MIN);
    for &p in levels.cells() {
        let p = p as usize;
        let v = grid.log(p);
        let i = grid.cell(p, w);
        if v > log[i] {
            log[i] = v;
        }
        low = low.min(grid.k(p));
        high = high.max(grid.k(p));
    }
    Linear {
        sweeps,
        scales: if low <= high {
            (high - low + 1) as u32
        } else {
            0
        },
        cells: levels.cells().len(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rc_lattice::NEIGHBOURS;

    #[test]
    fn the_grids_neighbours_are_in_neighbours_order() {
        let grid = Scaled::new(&ShuntingParams::default(), 10, 10);
        let p = 5 * 12 + 7;
        for (slot, &(dx, dy)) in NEIGHBOURS.iter().enumerate() {
            let q = p as isize + dy as isize * 12 + dx as isize;
            assert_eq!(grid.neighbours(p)[slot], q as usize, "slot {slot}");
        }
    }

    #[test]
    fn the_factor_tables_follow_the_bits() {
        assert_eq!(KEEP[0b0101], [0.0, 1.0, 0.0, 1.0]);
        assert_eq!(KEEP[0], [1.0; 4]);
        assert_eq!(LATER[0b1000_0001], [1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]);
        assert_eq!(LATER[0xff], [1.0; 8]);
    }

    #[test]
    fn pow2_is_exact_and_clamped() {
        assert_eq!(pow2(0), 1.0);
        assert_eq!(pow2(512), 2f64.powi(512));
        assert_eq!(pow2(-512), 2f64.powi(-512));
        assert_eq!(pow2(1023), f64::MAX / (2.0 - f64::EPSILON));
        assert_eq!(pow2(-1023), 0.0);
        assert_eq!(pow2(-5000), 0.0);
        assert_eq!(pow2(5000), pow2(1023));
    }
}
