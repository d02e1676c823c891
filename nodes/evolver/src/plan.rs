//! Which episodes a tournament plays and how their outcomes make its result, whatever
//! order the outcomes arrive in: the in-process evaluation plays the episodes one after
//! another, and an evaluation over topics can have them all in flight at once and still
//! give the same `solved` table, because an episode's outcome depends on its spec alone
//! (its instance, genome and tie seed), not on when or where it ran.

use crate::config::TOURNAMENT;

/// What each episode of a tournament came to, as far as known: `[contestant][map]`.
pub type Outcomes = [[Option<bool>; 3]; TOURNAMENT];

/// The episodes of one tournament: the first `maps` maps of every contestant, and under
/// `until_failure` none of a contestant's maps after one it failed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TournamentPlan {
    /// Training maps each contestant plays, in curriculum order.
    pub maps: usize,
    /// Whether a contestant's maps stop at its first failure.
    pub until_failure: bool,
}

impl TournamentPlan {
    /// Every episode that may count, `(contestant, map)`, in the order the in-process
    /// evaluation plays them.
    pub fn episodes(&self) -> impl Iterator<Item = (usize, usize)> + use<> {
        let maps = self.maps.min(3);
        (0..TOURNAMENT).flat_map(move |c| (0..maps).map(move |m| (c, m)))
    }

    /// Whether episode `(c, m)` still counts given what is known: it is in play, and
    /// under `until_failure` no earlier map of `c` is known to have failed. (One that
    /// no longer counts may still be running elsewhere; its outcome is then ignored.)
    pub fn counts(&self, known: &Outcomes, c: usize, m: usize) -> bool {
        c < TOURNAMENT
            && m < self.maps.min(3)
            && !(self.until_failure && known[c][..m].contains(&Some(false)))
    }

    /// The tournament's `solved[c][m]` once every episode that counts is known (maps
    /// out of play, or after a failure under `until_failure`, are unsolved); `None`
    /// while one is missing.
    pub fn solved(&self, known: &Outcomes) -> Option<[[bool; 3]; TOURNAMENT]> {
        let mut solved = [[false; 3]; TOURNAMENT];
        for (c, m) in self.episodes() {
            if self.counts(known, c, m) {
                solved[c][m] = known[c][m]?;
            }
        }
        Some(solved)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::seq::SliceRandom;
    use rand::{Rng, SeedableRng};

    const ALL: TournamentPlan = TournamentPlan {
        maps: 3,
        until_failure: false,
    };
    const UNTIL_FAILURE: TournamentPlan = TournamentPlan {
        maps: 3,
        until_failure: true,
    };

    /// The in-process evaluation's loop, written out: one episode after another.
    fn in_order(
        plan: TournamentPlan,
        outcome: &[[bool; 3]; TOURNAMENT],
    ) -> [[bool; 3]; TOURNAMENT] {
        let mut solved = [[false; 3]; TOURNAMENT];
        for (c, row) in outcome.iter().enumerate() {
            for m in 0..plan.maps {
                solved[c][m] = row[m];
                if !row[m] && plan.until_failure {
                    break;
                }
            }
        }
        solved
    }

    #[test]
    fn a_failure_ends_a_contestants_maps_only_until_failure() {
        let mut known: Outcomes = [[None; 3]; TOURNAMENT];
        known[0] = [Some(true), Some(false), None];
        known[1] = [Some(true), Some(true), Some(true)];
        known[2] = [Some(false), None, None];
        assert!(!UNTIL_FAILURE.counts(&known, 0, 2));
        assert!(!UNTIL_FAILURE.counts(&known, 2, 1));
        assert!(UNTIL_FAILURE.counts(&known, 0, 1));
        assert_eq!(
            UNTIL_FAILURE.solved(&known),
            Some([
                [true, false, false],
                [true, true, true],
                [false, false, false]
            ])
        );
        // Playing every map, the unknown ones are still wanted.
        assert!(ALL.counts(&known, 0, 2));
        assert_eq!(ALL.solved(&known), None);
        // Only map 1 in play (the staged curriculum before map 1 is learnt).
        let first = TournamentPlan {
            maps: 1,
            until_failure: false,
        };
        assert_eq!(
            first.episodes().collect::<Vec<_>>(),
            [(0, 0), (1, 0), (2, 0)]
        );
        assert!(!first.counts(&known, 0, 1));
        assert_eq!(
            first.solved(&known),
            Some([
                [true, false, false],
                [true, false, false],
                [false, false, false]
            ])
        );
    }

    /// Outcomes arriving in any order, each episode run whether or not it still counts
    /// (as episodes already in flight are): the first complete table is the one the
    /// episodes played in order give, and it is never complete before every episode
    /// that counts has arrived.
    #[test]
    fn outcomes_in_any_order_give_the_in_order_result() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        for _ in 0..2_000 {
            let plan = TournamentPlan {
                maps: rng.random_range(1..=3),
                until_failure: rng.random_bool(0.5),
            };
            let outcome: [[bool; 3]; TOURNAMENT] =
                std::array::from_fn(|_| std::array::from_fn(|_| rng.random_bool(0.6)));
            let want = in_order(plan, &outcome);
            let mut order: Vec<(usize, usize)> = plan.episodes().collect();
            order.shuffle(&mut rng);
            let mut known: Outcomes = [[None; 3]; TOURNAMENT];
            let mut got = None;
            for &(c, m) in &order {
                known[c][m] = Some(outcome[c][m]);
                if let Some(s) = plan.solved(&known) {
                    got = Some(s);
                    break;
                }
            }
            assert_eq!(got, Some(want), "{plan:?}, {outcome:?}, order {order:?}");
            // Every episode that counts in the end had arrived.
            for (c, m) in plan.episodes() {
                if plan.counts(&known, c, m) {
                    assert!(known[c][m].is_some(), "{plan:?}: ({c}, {m}) missing");
                }
            }
        }
    }
}
