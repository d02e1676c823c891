//! Gradient ascent on the landscape (`docs/decisions/0004-navigation.md`).
//!
//! A step goes to the most active of the in-grid 8-neighbours (the paper's animat's move). Two activities count
//! as tied unless one is above the other by more than `tie_tolerance` times its
//! magnitude, so that differences a settle leaves only through its own rounding and
//! convergence noise (as at exact symmetries) never decide a move, for any planner whose
//! error is below the tolerance. [`MoveTies`] says which of the tied best neighbours is
//! taken: the first clockwise from north, or one drawn uniformly from a tie stream indexed
//! by the move ([`tie_draw`]; each episode of the task has its own). [`Plateau`] says when
//! the walker stays instead.

use rc_lattice::Cell;

use crate::field::Landscape;
use crate::params::{MoveTies, Plateau, ShuntingParams};

/// Whether `v` is clearly above `best` under the tie tolerance.
fn clearly_above(v: f64, best: f64, tie: f64) -> bool {
    v > best + tie * best.abs()
}

/// The random word for move `step` (moves made so far) of an episode whose tie stream
/// is `seed`: SplitMix64's output number `step` from that seed. A stream indexed by the
/// move rather than drawn in sequence lets any planner process answer any move request
/// alone, and a repeated request gets the same answer.
pub fn tie_draw(seed: u64, step: u32) -> u64 {
    const GAMMA: u64 = 0x9e37_79b9_7f4a_7c15;
    let mut z = seed.wrapping_add(GAMMA.wrapping_mul(u64::from(step) + 1));
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// An index in `0..n` from a uniform word (the high bits of `draw * n`; its bias, at
/// most `n / 2^64`, is far below anything an evolution can show).
fn pick(draw: u64, n: usize) -> usize {
    ((u128::from(draw) * n as u128) >> 64) as usize
}

/// The rule over any kind of activity: `here` is the current cell's, `neighbours` the
/// in-grid neighbours' in [`rc_lattice::NEIGHBOURS`] order, and `above(v, w, tie)` whether
/// `v` exceeds `w` by more than the relative tolerance `tie` (0: at all). `None`: stay.
pub(crate) fn ascend<T: Copy>(
    here: T,
    neighbours: impl Iterator<Item = (Cell, T)>,
    above: impl Fn(T, T, f64) -> bool,
    ties: MoveTies,
    plateau: Plateau,
    tie: f64,
    draw: u64,
) -> Option<Cell> {
    let mut all = [(Cell::new(0, 0), here); 8];
    let mut n = 0;
    for (c, v) in neighbours.take(8) {
        all[n] = (c, v);
        n += 1;
    }
    let all = &all[..n];
    let (cell, best) = match ties {
        MoveTies::First => {
            // A later neighbour displaces the best so far only if clearly higher.
            let mut best = *all.first()?;
            for &(c, v) in &all[1..] {
                if above(v, best.1, tie) {
                    best = (c, v);
                }
            }
            best
        }
        MoveTies::Random => {
            let mut max = all.first()?.1;
            for &(_, v) in &all[1..] {
                if above(v, max, 0.0) {
                    max = v;
                }
            }
            let mut tied = [Cell::new(0, 0); 8];
            let mut k = 0;
            for &(c, v) in all {
                if !above(max, v, tie) {
                    tied[k] = c;
                    k += 1;
                }
            }
            (tied[pick(draw, k)], max)
        }
    };
    let stay = match plateau {
        Plateau::Move => false,
        Plateau::Stay => !above(best, here, tie),
        Plateau::StayAtPeak => above(here, best, tie),
    };
    (!stay).then_some(cell)
}

/// The next cell from `at`. `draw` is this move's word of the episode's tie stream
/// ([`tie_draw`]); only [`MoveTies::Random`] reads it.
pub fn next_cell(land: &Landscape, at: Cell, params: &ShuntingParams, draw: u64) -> Cell {
    ascend(
        land.get(at),
        land.neighbours(at),
        clearly_above,
        params.move_ties,
        params.plateau,
        params.tie_tolerance,
        draw,
    )
    .unwrap_or(at)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tie_draw_is_splitmix64() {
        // SplitMix64 (Steele, Lea & Flood 2014) from seed 0: its published first outputs.
        assert_eq!(tie_draw(0, 0), 0xe220_a839_7b1d_cdaf);
        assert_eq!(tie_draw(0, 1), 0x6e78_9e6a_a1b9_65f4);
        assert_eq!(tie_draw(0, 2), 0x06c4_5d18_8009_454f);
    }

    #[test]
    fn pick_covers_the_range_evenly() {
        assert_eq!(pick(0, 5), 0);
        assert_eq!(pick(u64::MAX, 5), 4);
        assert_eq!(pick(u64::MAX / 2, 2), 0);
        assert_eq!(pick(u64::MAX / 2 + 1, 2), 1);
    }
}
