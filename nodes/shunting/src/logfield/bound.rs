//! The single-path bound and Dijkstra's order kept with a field, and repaired for a
//! changed map instead of computed again: a warm re-settle needs both for the new map,
//! and a fresh Dijkstra over the whole map was a fifth of its time at 1024 x 1024.

use super::*;

/// A settle's single-path bound (step 1 of the method) and the order Dijkstra settled
/// the cells in.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Bound {
    /// Each cell's bound: `-inf` where no activity reaches.
    pub(super) log: Vec<f64>,
    /// Every cell, in the order [`single_path_bound`] returns them.
    pub(super) order: Vec<u32>,
    /// How many cells of `order` were reached.
    pub(super) reached: usize,
    /// The rule's constants it was computed with (`ln A`, `ln E` and the two
    /// log-weights, as bits): a bound under other parameters is not repaired.
    constants: [u64; 4],
}

fn constants(rule: &LogRule) -> [u64; 4] {
    [rule.ln_a, rule.ln_e, rule.steps[0].2, rule.steps[1].2].map(f64::to_bits)
}

/// The new map of a repair: its rule (and attenuations), signs and corner masks, what
/// the bound depends on besides the neighbours' bounds.
pub(super) struct MapRule<'a> {
    pub(super) rule: &'a LogRule,
    pub(super) signs: &'a [Sign],
    pub(super) removed: Option<&'a [u8]>,
}

impl MapRule<'_> {
    /// The bound cell `i` takes from its neighbours' `log` and its own input: the
    /// largest of the values [`single_path_bound`] offers it, computed as it does.
    fn best(&self, log: &[f64], i: usize) -> f64 {
        let rule = self.rule;
        if !self.signs[i].conducts() {
            return f64::NEG_INFINITY;
        }
        let mut best = if self.signs[i] == Sign::Positive {
            rule.ln_e - rule.ln_a - rule.attenuation(i)
        } else {
            f64::NEG_INFINITY
        };
        for (_, j, lw) in rule.links(i, self.removed) {
            if self.signs[j].conducts() && log[j].is_finite() {
                let v = log[j] + lw - rule.ln_a - rule.attenuation(i);
                if v > best {
                    best = v;
                }
            }
        }
        best
    }
}

impl Bound {
    /// The bound of a fresh Dijkstra under `rule`: `log`, `order` and `reached` as
    /// [`single_path_bound`] left and returned them.
    pub(super) fn new(rule: &LogRule, log: Vec<f64>, order: Vec<u32>, reached: usize) -> Bound {
        Bound {
            log,
            order,
            reached,
            constants: constants(rule),
        }
    }

    /// [`Self::repaired`] where this bound was computed under `new`'s constants, else a
    /// fresh Dijkstra.
    pub(super) fn for_map(&self, old_signs: &[Sign], changed: &[usize], new: &MapRule) -> Bound {
        if constants(new.rule) == self.constants && self.log.len() == new.signs.len() {
            return self.repaired(old_signs, changed, new);
        }
        let mut log = vec![f64::NEG_INFINITY; new.signs.len()];
        let (order, reached) = single_path_bound(new.rule, new.signs, new.removed, &mut log);
        Bound::new(new.rule, log, order, reached)
    }

    /// The bound and order of the map `new` from this bound's map, whose signs were
    /// `old_signs` and which differs from `new` in the `changed` cells' signs,
    /// attenuations or corner masks: the same as [`single_path_bound`] gives on `new`,
    /// to the bit (tested), touching only the cells whose bound the change moves (and
    /// one pass over the order).
    ///
    /// A cell's bound is the largest of its input and what each neighbour offers it,
    /// each computed by the same additions as in the fresh Dijkstra, so equal inputs
    /// give equal bits. Values the change may have lowered are checked from the most
    /// active down: a cell that no neighbour (and no input of its own) still gives its
    /// value loses it, and its less active neighbours are checked in turn. Then a
    /// Dijkstra from the cells that lost their value and those beside the change gives
    /// every cell its new largest value. The order is Dijkstra's: the reached cells that
    /// conduct by falling bound, ties by index (the fresh Dijkstra's, its costs all
    /// positive), each obstacle right after its first neighbour there, then the rest.
    fn repaired(&self, old_signs: &[Sign], changed: &[usize], new: &MapRule) -> Bound {
        let n = self.log.len();
        let (w, h) = (new.rule.w, new.rule.h);
        let neighbours = |i: usize| cells_beside(w, h, i);
        let mut log = self.log.clone();

        // 1. The values the new map no longer gives, from the most active down (a value
        // is only ever given by a more active neighbour, which is decided first).
        let mut heap = BinaryHeap::new();
        for &i in changed {
            for j in std::iter::once(i).chain(neighbours(i)) {
                if log[j].is_finite() {
                    heap.push(Entry(log[j], j));
                }
            }
        }
        let mut lost: Vec<usize> = Vec::new();
        while let Some(Entry(v, i)) = heap.pop() {
            if log[i] != v || new.best(&log, i) == v {
                continue; // already lost, or still given
            }
            log[i] = f64::NEG_INFINITY;
            lost.push(i);
            for j in neighbours(i) {
                if log[j].is_finite() && log[j] < v {
                    heap.push(Entry(log[j], j));
                }
            }
        }

        // 2. Dijkstra from the cells that lost their value and those beside the change.
        let mut heap = BinaryHeap::new();
        for &i in changed {
            for j in std::iter::once(i).chain(neighbours(i)) {
                let best = new.best(&log, j);
                if best > log[j] {
                    log[j] = best;
                    heap.push(Entry(best, j));
                }
            }
        }
        for &i in &lost {
            let best = new.best(&log, i);
            if best > log[i] {
                log[i] = best;
                heap.push(Entry(best, i));
            }
        }
        let rule = new.rule;
        while let Some(Entry(y, i)) = heap.pop() {
            if y < log[i] {
                continue;
            }
            for (_, j, lw) in rule.links(i, new.removed) {
                if !new.signs[j].conducts() {
                    continue;
                }
                let v = y + lw - rule.ln_a - rule.attenuation(j);
                if v > log[j] {
                    log[j] = v;
                    heap.push(Entry(v, j));
                }
            }
        }

        // 3. The order: the kept cells in their old order, merged with the moved ones.
        // An obstacle follows its first neighbour in the order; away from the change (two
        // cells and more from a moved or changed cell) that is the old one, so a cell
        // there brings the obstacles that followed it before, and only the cells near
        // the change look their obstacles up.
        let moved = |i: usize| log[i].to_bits() != self.log[i].to_bits();
        let mut near = vec![false; n];
        let mut mark = |i: usize| {
            let (x0, y0) = (i % w, i / w);
            for y in y0.saturating_sub(2)..(y0 + 3).min(h) {
                near[y * w + x0.saturating_sub(2)..y * w + (x0 + 3).min(w)].fill(true);
            }
        };
        let mut fresh: Vec<usize> = Vec::new();
        for (i, v) in log.iter().enumerate() {
            if v.to_bits() != self.log[i].to_bits() {
                mark(i);
                if v.is_finite() {
                    fresh.push(i);
                }
            }
        }
        changed.iter().for_each(|&i| mark(i));
        // Dijkstra's: by falling bound, ties by index.
        let dijkstra = |a: &usize, b: &usize| log[*a].total_cmp(&log[*b]).reverse().then(a.cmp(b));
        fresh.sort_unstable_by(dijkstra);
        let mut order: Vec<u32> = Vec::with_capacity(n);
        let mut queued = vec![false; n];
        // A cell near the change, and the obstacles it is the first neighbour of.
        let emit_near = |i: usize, order: &mut Vec<u32>, queued: &mut [bool]| {
            order.push(i as u32);
            queued[i] = true;
            for (_, j, _) in rule.links(i, new.removed) {
                if new.signs[j] == Sign::Negative && !queued[j] {
                    queued[j] = true;
                    order.push(j as u32);
                }
            }
        };
        let mut fresh = fresh.into_iter().peekable();
        let old_order = &self.order[..self.reached];
        let mut at = 0;
        while at < old_order.len() {
            let i = old_order[at] as usize;
            at += 1;
            if !old_signs[i].conducts() || !new.signs[i].conducts() || moved(i) {
                continue; // an obstacle (placed with its neighbour), or a moved cell
            }
            while let Some(&f) = fresh.peek().filter(|&f| dijkstra(f, &i).is_lt()) {
                emit_near(f, &mut order, &mut queued);
                fresh.next();
            }
            if near[i] {
                emit_near(i, &mut order, &mut queued);
            } else {
                order.push(i as u32);
                queued[i] = true;
                while let Some(&j) = old_order
                    .get(at)
                    .filter(|&&j| !old_signs[j as usize].conducts())
                {
                    queued[j as usize] = true;
                    order.push(j);
                    at += 1;
                }
            }
        }
        for f in fresh {
            emit_near(f, &mut order, &mut queued);
        }
        let reached = order.len();
        order.extend((0..n).filter(|&i| !queued[i]).map(|i| i as u32));
        Bound {
            log,
            order,
            reached,
            constants: self.constants,
        }
    }
}
