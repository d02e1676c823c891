//! A warm re-settle: the field after a change of the map, from the field before it.

use super::*;

/// A warm re-settle's first pairs of passes over the dirty cells, which find the region
/// the change reaches.
const FINDING_PAIRS: u32 = 2;
/// At most this many pairs of full sweeps over that region then (measured with the
/// undamped prediction at 1024 x 1024 after a block appeared, `tests/bench/warm_settle.rs`: 0,
/// 8, 16, 24 and 40 pairs took the re-settle 693, 566, 474, 435 and 457 ms; at 256 x 256,
/// 24 pairs took 27-29 ms against 34-37; not re-tuned for the damped one). On one thread:
/// the region's depth levels are short, and two gained nothing.
const REGION_PAIRS: u32 = 24;

impl LogField {
    /// Settles Eq. 1 for new `signs` and `attenuation` (a changed map: obstacles
    /// appeared, vanished or moved, costs changed; [`LogField::settle_costed`], empty
    /// for none) starting from this field instead of from the single-path bound: the
    /// same fixed point within the settle's tolerance (the iteration is a contraction
    /// from any start), updating only the cells the change reaches. `None` when the
    /// grid's size or the targets differ: from another goal's field nearly every cell
    /// changes, and a start from it was measured no faster than a cold settle (decision
    /// record 0007), so that takes a cold settle.
    pub fn resettle(
        &self,
        params: &ShuntingParams,
        signs: &[Sign],
        attenuation: &[f64],
        corners: Corners,
    ) -> Option<Result<(LogField, LogSettle), ParamError>> {
        if signs.len() != self.log.len() {
            return None;
        }
        if let Err(e) = params
            .validate()
            .and_then(|()| check_attenuation(attenuation, signs.len()))
        {
            return Some(Err(e));
        }
        self.resettle_locally(params, signs, attenuation, corners)
            .map(Ok)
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
        attenuation: &[f64],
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
        let rule = LogRule::new(params, w, h, attenuation);
        let old_attenuation = |i: usize| self.attenuation.get(i).copied().unwrap_or(0.0);
        // Every one of the eight: a removed diagonal's cell only takes an update too many.
        let neighbours = |i: usize| cells_beside(w, h, i);
        // The new map's bound and order: from the old field, cells start at their old
        // values where the new bound reaches them, at the bound where only it does, and
        // at no activity where it does not (a region the change closed off); obstacles
        // keep theirs, and new ones start as in a cold settle.
        // The cells whose own inputs changed: sign, attenuation or corner mask.
        let changed: Vec<usize> = (0..n)
            .filter(|&i| {
                signs[i] != self.signs[i]
                    || rule.attenuation(i) != old_attenuation(i)
                    || mask(&removed, i) != mask(&self.removed, i)
            })
            .collect();
        let bound = self.bound.for_map(
            &self.signs,
            &changed,
            &MapRule {
                rule: &rule,
                signs,
                removed: removed.as_deref(),
            },
        );
        let mut log = bound.log.clone();
        let order = &bound.order;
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
            position[i as usize] = q as u32;
        }
        // Where the start is not the old field, or the cell changed, sweeping begins.
        let starts: Vec<usize> = (0..n)
            .filter(|&i| log[i].to_bits() != self.log[i].to_bits())
            .chain(changed)
            .collect();

        // The linear sweeps, on every reached cell that conducts, from the old values.
        let mut grid = Scaled::new(params, w, h);
        for i in 0..n {
            if signs[i].conducts() && log[i].is_finite() {
                let p = grid.at(i, w);
                grid.place(
                    p,
                    log[i],
                    signs[i] == Sign::Positive,
                    mask(&removed, i),
                    rule.attenuation(i),
                );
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
            for j in neighbours(order[q] as usize) {
                dirty.insert(position[j] as usize);
            }
        };
        // The linear sweeps' hot loop works on bordered indices: each position's cell,
        // and each bordered cell's position (none on the border), so that spreading needs
        // no bounds checks.
        let bordered: Vec<u32> = order
            .iter()
            .map(|&i| grid.at(i as usize, w) as u32)
            .collect();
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
                let i = order[q] as usize;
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
                attenuation: attenuation.to_vec(),
                bound,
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
