//! Gauss-Seidel sweeps that visit only the cells that may still change: a warm re-settle
//! after a local change of the map touches the cells the change can reach, not the grid.
//!
//! Cells are numbered by their position in a sweep order. A pass visits the dirty
//! positions in order (forward) or in reverse (backward); a cell that has drifted by more
//! than the tolerance since it last did so dirties its neighbours, which the same pass
//! visits if they lie ahead of it and the next pass if behind. So a pass updates each
//! dirty cell once, in the order a full sweep would, and skips only cells none of whose
//! neighbours drifted: their inputs are within the tolerance of what they last saw. (The
//! drift, not the last step: steps below the tolerance add up over many passes.)

/// A set of positions, as bits.
pub struct Dirty {
    words: Vec<u64>,
}

impl Dirty {
    /// An empty set over positions `0..len`.
    pub fn new(len: usize) -> Dirty {
        Dirty {
            words: vec![0; len.div_ceil(64)],
        }
    }

    /// Adds position `at`.
    pub fn insert(&mut self, at: usize) {
        self.words[at / 64] |= 1 << (at % 64);
    }

    /// Takes out and returns the first position at or after `from`.
    fn take_from(&mut self, from: usize) -> Option<usize> {
        let mut w = from / 64;
        let mut bits = *self.words.get(w)? & (!0u64 << (from % 64));
        loop {
            if bits != 0 {
                let at = w * 64 + bits.trailing_zeros() as usize;
                self.words[w] &= !(1 << (at % 64));
                return Some(at);
            }
            w += 1;
            bits = *self.words.get(w)?;
        }
    }

    /// Takes out and returns the last position before `before`.
    fn take_before(&mut self, before: usize) -> Option<usize> {
        if before == 0 {
            return None;
        }
        let last = before - 1;
        let mut w = last / 64;
        let mut bits = self.words[w] & (!0u64 >> (63 - last % 64));
        loop {
            if bits != 0 {
                let at = w * 64 + 63 - bits.leading_zeros() as usize;
                self.words[w] &= !(1 << (at % 64));
                return Some(at);
            }
            if w == 0 {
                return None;
            }
            w -= 1;
            bits = self.words[w];
        }
    }
}

/// Whether `change` exceeds `tolerance`; a NaN does (it never counts as settled).
pub fn beyond(change: f64, tolerance: f64) -> bool {
    !matches!(
        change.partial_cmp(&tolerance),
        Some(std::cmp::Ordering::Less | std::cmp::Ordering::Equal)
    )
}

/// How the dirty sweeps went.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Swept {
    /// Forward-and-backward pairs of passes.
    pub pairs: u32,
    /// Cell updates, over all passes.
    pub updates: u64,
    /// Whether the last backward pass met the tolerance within `max` pairs.
    pub converged: bool,
}

/// Pairs of passes over the `dirty` positions, at most `max`, until a backward pass moves
/// no cell by more than `tolerance`. `update(q)` updates the cell at position `q` and
/// returns how far it has drifted since it last spread (and counts a return above the
/// tolerance as a spread; `forward` tells the passes apart); `spread(q, dirty)` marks its
/// neighbours.
pub fn dirty_pairs(
    dirty: &mut Dirty,
    max: u32,
    tolerance: f64,
    mut update: impl FnMut(usize, bool) -> f64,
    mut spread: impl FnMut(usize, &mut Dirty),
) -> Swept {
    let mut updates = 0;
    for pair in 1..=max {
        let mut from = 0;
        while let Some(q) = dirty.take_from(from) {
            updates += 1;
            if beyond(update(q, true), tolerance) {
                spread(q, dirty);
            }
            from = q + 1;
        }
        let (mut before, mut settled) = (usize::MAX, true);
        while let Some(q) = dirty.take_before(before.min(dirty.words.len() * 64)) {
            updates += 1;
            if beyond(update(q, false), tolerance) {
                settled = false;
                spread(q, dirty);
            }
            before = q;
        }
        if settled {
            return Swept {
                pairs: pair,
                updates,
                converged: true,
            };
        }
    }
    Swept {
        pairs: max,
        updates,
        converged: false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn positions_come_out_in_order_both_ways() {
        let mut d = Dirty::new(200);
        for at in [0, 5, 63, 64, 130, 199] {
            d.insert(at);
        }
        assert_eq!(d.take_from(6), Some(63));
        assert_eq!(d.take_from(64), Some(64));
        assert_eq!(d.take_before(130), Some(5));
        assert_eq!(d.take_before(200), Some(199));
        assert_eq!(d.take_from(0), Some(0));
        assert_eq!(d.take_from(0), Some(130));
        assert_eq!(d.take_from(0), None);
        assert_eq!(d.take_before(200), None);
    }

    /// A chain relaxing to the average of its neighbours (fixed ends 0 and 1): the dirty
    /// sweeps started at one moved cell reach the full sweeps' answer.
    #[test]
    fn dirty_sweeps_reach_what_full_sweeps_reach() {
        let n = 20;
        let settle = |x: &mut Vec<f64>, dirty: &mut Dirty| {
            let x = std::cell::RefCell::new(x);
            dirty_pairs(
                dirty,
                100_000,
                1e-12,
                |q, _| {
                    let mut x = x.borrow_mut();
                    if q == 0 || q == n - 1 {
                        return 0.0;
                    }
                    let new = (x[q - 1] + x[q + 1]) / 2.0;
                    let change = (new - x[q]).abs();
                    x[q] = new;
                    change
                },
                |q, d| {
                    if q > 0 {
                        d.insert(q - 1);
                    }
                    if q + 1 < n {
                        d.insert(q + 1);
                    }
                },
            )
        };
        let mut all = Dirty::new(n);
        (0..n).for_each(|q| all.insert(q));
        let mut line: Vec<f64> = (0..n).map(|q| q as f64 / (n - 1) as f64).collect();
        let mut bumped = line.clone();
        bumped[8] += 0.5;
        let mut one = Dirty::new(n);
        one.insert(8);
        let local = settle(&mut bumped, &mut one);
        let full = settle(&mut line, &mut all);
        assert!(local.converged && full.converged);
        for (a, b) in bumped.iter().zip(&line) {
            assert!((a - b).abs() < 1e-9, "{a} {b}");
        }
        // The straight line is settled already: one pair of passes over every cell.
        assert_eq!(full.pairs, 1);
        assert!(local.updates > 0);
    }
}
