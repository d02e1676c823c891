//! Gauss-Seidel sweeps by depth level, on one thread or several, the same to the bit.
//!
//! A cell's depth in a sweep order is one more than the deepest of its neighbours before
//! it, so two neighbours never share a depth: the cells of one level are updated from
//! values no other cell of the level writes, and their updates may run in any order or
//! at once. Sorted by depth, a sweep is the sweep in the original order (every
//! neighbour pair keeps its order); split over threads that meet at a barrier after each
//! level, it is still that sweep, update for update, whatever the number of threads.
//!
//! An update may also have to redo state beside its cell that other cells of the level
//! read (the scale flags of [`crate::scaled`]): it names the cell in `pending` instead,
//! and `refresh` runs on it before the next level. On one thread that is done after
//! each update, which the same argument makes the same.

use std::sync::OnceLock;
use std::sync::atomic::{AtomicBool, AtomicU32, AtomicUsize, Ordering};
use std::thread::Thread;

use crate::field::Settle;

/// Levels of fewer cells than this run on the first thread alone (the others wait at
/// the barrier): splitting them would cost more in meeting than it saves.
const MIN_SPLIT: usize = 48;

/// Cells sorted by depth, cut into phases.
pub(crate) struct Levels {
    cells: Vec<u32>,
    /// Consecutive ranges of `cells`: one level split over the threads, or a run of
    /// small levels on the first thread.
    phases: Vec<Phase>,
}

#[derive(Clone, Copy, Debug)]
struct Phase {
    start: usize,
    end: usize,
    split: bool,
}

impl Levels {
    /// `cells` with their depths (both in the sweep order, `depth` indexed by cell).
    pub(crate) fn new(mut cells: Vec<u32>, depth: impl Fn(u32) -> u32) -> Levels {
        cells.sort_unstable_by_key(|&c| (depth(c), c));
        let mut phases: Vec<Phase> = Vec::new();
        let mut start = 0;
        while start < cells.len() {
            let d = depth(cells[start]);
            let end = start + cells[start..].partition_point(|&c| depth(c) == d);
            let split = end - start >= MIN_SPLIT;
            match phases.last_mut() {
                Some(last) if !split && !last.split => last.end = end,
                _ => phases.push(Phase { start, end, split }),
            }
            start = end;
        }
        Levels { cells, phases }
    }

    pub(crate) fn cells(&self) -> &[u32] {
        &self.cells
    }

    /// Forward-and-backward pairs, at most `max`, until a backward pass changes no cell
    /// by more than `tolerance` (`update(cell, forward, pending)` returns a cell's
    /// change), on `threads` threads.
    pub(crate) fn sweep_pairs(
        &self,
        threads: usize,
        max: u32,
        tolerance: f64,
        update: impl Fn(u32, bool, &mut Vec<u32>) -> f64 + Sync,
        refresh: impl Fn(u32) + Sync,
    ) -> Settle {
        let threads = if self.phases.iter().any(|p| p.split) {
            threads.max(1)
        } else {
            1
        };
        if threads == 1 {
            return self.sweep_alone(max, tolerance, &update, &refresh);
        }
        let barrier = Barrier::new(threads);
        let run = |t: usize| {
            barrier.register(t);
            self.sweep_share(t, threads, &barrier, max, tolerance, &update, &refresh)
        };
        std::thread::scope(|s| {
            for t in 1..threads {
                let run = &run;
                s.spawn(move || run(t));
            }
            run(0)
        })
    }

    fn sweep_alone(
        &self,
        max: u32,
        tolerance: f64,
        update: &impl Fn(u32, bool, &mut Vec<u32>) -> f64,
        refresh: &impl Fn(u32),
    ) -> Settle {
        let mut pending = Vec::new();
        let step = |c: u32, forward: bool| {
            let change = update(c, forward, &mut pending);
            if !pending.is_empty() {
                pending.drain(..).for_each(refresh);
            }
            change
        };
        sweep_pairs(&self.cells, max, tolerance, step)
    }

    /// Thread `t`'s part of [`Self::sweep_pairs`]: its share of each split level, and
    /// the runs of small levels if it is the first; every thread meets the others after
    /// each phase, and they agree on when to stop.
    #[allow(clippy::too_many_arguments)]
    fn sweep_share(
        &self,
        t: usize,
        threads: usize,
        barrier: &Barrier,
        max: u32,
        tolerance: f64,
        update: &impl Fn(u32, bool, &mut Vec<u32>) -> f64,
        refresh: &impl Fn(u32),
    ) -> Settle {
        let mut pending = Vec::new();
        let share = |phase: &Phase| -> std::ops::Range<usize> {
            if phase.split {
                let len = phase.end - phase.start;
                phase.start + len * t / threads..phase.start + len * (t + 1) / threads
            } else if t == 0 {
                phase.start..phase.end
            } else {
                0..0
            }
        };
        // One phase: the updates, then (when any thread's updates asked for it) the
        // refreshes, each set of writes seen by every thread before the next phase.
        let mut phase = |phase: &Phase, forward: bool, settled: &mut bool| {
            let cells = &self.cells[share(phase)];
            let mut step = |c: u32| {
                let change = update(c, forward, &mut pending);
                if !phase.split && !pending.is_empty() {
                    pending.drain(..).for_each(refresh);
                }
                change
            };
            if forward {
                cells.iter().for_each(|&c| {
                    step(c);
                });
            } else {
                for &c in cells.iter().rev() {
                    *settled &= step(c) <= tolerance;
                }
            }
            if barrier.wait(!pending.is_empty()) {
                pending.drain(..).for_each(refresh);
                barrier.wait(false);
            }
        };
        pairs(max, || {
            let mut settled = true;
            for p in &self.phases {
                phase(p, true, &mut settled);
            }
            for p in self.phases.iter().rev() {
                phase(p, false, &mut settled);
            }
            !barrier.wait(!settled)
        })
    }
}

/// Forward-and-backward Gauss-Seidel pairs over `order`, at most `max`, until a backward
/// pass changes no cell by more than `tolerance` (`update(cell, forward)` returns a
/// cell's change).
pub(crate) fn sweep_pairs<T: Copy>(
    order: &[T],
    max: u32,
    tolerance: f64,
    mut update: impl FnMut(T, bool) -> f64,
) -> Settle {
    pairs(max, || {
        // Most active first carries each cell's upstream activity in one pass; the
        // reverse pass carries back what its less active neighbours add.
        for &i in order {
            update(i, true);
        }
        let mut settled = true;
        for &i in order.iter().rev() {
            // A flag, not a running maximum: the loop then carries no floating-point
            // chain from one update to the next, and a NaN (false here) never counts
            // as settled.
            settled &= update(i, false) <= tolerance;
        }
        settled
    })
}

/// Runs `pair` (one forward-and-backward pair, returning whether it settled) at most
/// `max` times, until it settles.
fn pairs(max: u32, mut pair: impl FnMut() -> bool) -> Settle {
    match (1..=max).find(|_| pair()) {
        Some(sweeps) => Settle {
            sweeps,
            converged: true,
        },
        None => Settle {
            sweeps: max,
            converged: false,
        },
    }
}

/// A barrier for a few threads that spin before they sleep: the sweeps meet thousands of
/// times a second, where a sleeping barrier's wake-up costs more than a level's work;
/// but a thread that has spun for a few microseconds parks, so that on a busy machine
/// the one it waits for gets the core. Each meeting also tells every thread whether any
/// of them passed `true`.
struct Barrier {
    threads: usize,
    /// Each thread's handle, to wake it from `park`.
    parked: Vec<OnceLock<Thread>>,
    arrived: AtomicUsize,
    generation: AtomicU32,
    /// Whether any thread passed `true`, per generation's parity: the last to arrive
    /// clears the other slot, which no thread reads again before the next meeting.
    any: [AtomicBool; 2],
}

impl Barrier {
    fn new(threads: usize) -> Barrier {
        Barrier {
            threads,
            parked: (0..threads).map(|_| OnceLock::new()).collect(),
            arrived: AtomicUsize::new(0),
            generation: AtomicU32::new(0),
            any: [AtomicBool::new(false), AtomicBool::new(false)],
        }
    }

    /// Names the calling thread as thread `t`, before its first [`Self::wait`].
    fn register(&self, t: usize) {
        let _ = self.parked[t].set(std::thread::current());
    }

    /// Waits for every thread; returns whether any passed `flag`. Every write before a
    /// thread's call is seen by every thread after it returns.
    fn wait(&self, flag: bool) -> bool {
        let generation = self.generation.load(Ordering::Acquire);
        let slot = &self.any[generation as usize & 1];
        if flag {
            slot.store(true, Ordering::Relaxed);
        }
        if self.arrived.fetch_add(1, Ordering::AcqRel) + 1 == self.threads {
            self.arrived.store(0, Ordering::Relaxed);
            self.any[(generation as usize + 1) & 1].store(false, Ordering::Relaxed);
            self.generation
                .store(generation.wrapping_add(1), Ordering::Release);
            // Every thread has arrived, so every one has registered. Waking one that is
            // not parked leaves it a token: its next park returns at once.
            // (This one's own token costs it one more look at the generation.)
            self.parked
                .iter()
                .filter_map(OnceLock::get)
                .for_each(Thread::unpark);
        } else {
            let mut spins = 0u32;
            while self.generation.load(Ordering::Acquire) == generation {
                if spins < 1 << 12 {
                    spins += 1;
                    std::hint::spin_loop();
                } else {
                    std::thread::park();
                }
            }
        }
        slot.load(Ordering::Relaxed)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_levels_run_together_and_large_ones_alone() {
        // Depths 0 (1 cell), 1 (2 cells), 2 (MIN_SPLIT cells), 3 (1 cell).
        let n = 4 + MIN_SPLIT as u32;
        let depth = |c: u32| match c {
            0 => 0,
            1 | 2 => 1,
            c if c < n - 1 => 2,
            _ => 3,
        };
        let cells: Vec<u32> = (0..n).rev().collect();
        let levels = Levels::new(cells, depth);
        assert_eq!(levels.cells(), (0..n).collect::<Vec<_>>());
        let phases: Vec<_> = levels
            .phases
            .iter()
            .map(|p| (p.start, p.end, p.split))
            .collect();
        let big = 3 + MIN_SPLIT;
        assert_eq!(
            phases,
            [(0, 3, false), (3, big, true), (big, big + 1, false)]
        );
    }

    #[test]
    fn the_barrier_tells_every_thread_whether_any_passed_true() {
        let barrier = Barrier::new(2);
        let rounds = 2_000u32;
        let answers = |t: u32| -> Vec<bool> {
            barrier.register(t as usize);
            (0..rounds)
                .map(|r| barrier.wait(r % 3 == 0 && (r / 3) % 2 == t))
                .collect()
        };
        let (a, b) = std::thread::scope(|s| {
            let other = s.spawn(|| answers(1));
            (answers(0), other.join().unwrap())
        });
        let expected: Vec<bool> = (0..rounds).map(|r| r % 3 == 0).collect();
        assert_eq!(a, expected);
        assert_eq!(b, expected);
    }
}
