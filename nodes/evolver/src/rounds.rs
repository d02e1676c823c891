//! A tournament's episodes as work for many worker groups ([`crate::farm`]), and the
//! next tournament's played ahead while the last of this one's are still out.
//!
//! The next tournament depends on this one's result (who is replaced, by which child,
//! and whether a tie was broken by a draw from the selection stream), so the ones ahead
//! are guessed: a copy of the evolution applies this tournament with the outcomes known
//! so far (the unknown ones taken as failures), draws the next, applies it as all
//! failures, and so on for `depth` tournaments. A wrong guess costs the episodes played
//! on it, never the result: an episode is known by its spec ([`EpisodeKey`]), and a result
//! is used only for an episode with that very spec. This tournament's episodes come
//! first, map by map (under until-failure a contestant's first map always counts), then
//! those ahead in order, so with one group nothing is played ahead.

use crate::config::TOURNAMENT;
use crate::evolution::{Evolution, Tournament};
use crate::plan::{Outcomes, TournamentPlan};
use crate::remote::{EpisodeKey, spec_for};

/// How many tournaments ahead the evolver node plays by default: in a simulation of 4
/// equal groups (`nodes/evolver/tests/farm.rs`) 1 gives 3.44x the speed of one group,
/// 2 gives 3.57x, and more gives at most 3.60x.
pub const LOOK_AHEAD: usize = 2;

/// One tournament in play.
#[derive(Clone, Debug)]
pub struct Round {
    plan: TournamentPlan,
    /// `[contestant][map]`, for the episodes in play.
    episodes: [[Option<EpisodeKey>; 3]; TOURNAMENT],
    /// The guessed result the episodes ahead were drawn for, and those episodes.
    guess: Option<[[bool; 3]; TOURNAMENT]>,
    depth: usize,
    ahead: Vec<EpisodeKey>,
}

/// The episodes of `t` (drawn from `evolution`) that its plan puts in play.
fn episodes_of(evolution: &Evolution, t: &Tournament) -> [[Option<EpisodeKey>; 3]; TOURNAMENT] {
    let rules = evolution.config().episode;
    let mut out: [[Option<EpisodeKey>; 3]; TOURNAMENT] = Default::default();
    for (c, m) in evolution.plan().episodes() {
        let genome = &evolution.genomes()[t.contestants[c]];
        out[c][m] = Some(EpisodeKey::new(spec_for(
            0,
            &t.instances[m],
            genome,
            rules,
            t.tie_seeds[c][m],
        )));
    }
    out
}

fn map_major<T>(table: &[[T; 3]; TOURNAMENT]) -> impl Iterator<Item = (usize, usize, &T)> {
    (0..3).flat_map(move |m| (0..TOURNAMENT).map(move |c| (c, m, &table[c][m])))
}

impl Round {
    /// The round of `t`, the tournament `evolution` drew last, guessing `depth`
    /// tournaments ahead.
    pub fn new(evolution: &Evolution, t: &Tournament, depth: usize) -> Round {
        Round {
            plan: evolution.plan(),
            episodes: episodes_of(evolution, t),
            guess: None,
            depth,
            ahead: Vec::new(),
        }
    }

    /// What is known of the tournament's outcomes, given each episode's (if known).
    pub fn known(&self, outcome: &dyn Fn(&EpisodeKey) -> Option<bool>) -> Outcomes {
        let mut known: Outcomes = [[None; 3]; TOURNAMENT];
        for (c, m, e) in map_major(&self.episodes) {
            known[c][m] = e.as_ref().and_then(outcome);
        }
        known
    }

    /// The tournament's result, once every episode that counts is known.
    pub fn solved(
        &self,
        outcome: &dyn Fn(&EpisodeKey) -> Option<bool>,
    ) -> Option<[[bool; 3]; TOURNAMENT]> {
        self.plan.solved(&self.known(outcome))
    }

    /// The episodes to play, most urgent first: this tournament's that count and are not
    /// known, then those of the guessed tournaments ahead, up to `limit` tournaments in
    /// all (the run's limit).
    pub fn wanted(
        &mut self,
        evolution: &Evolution,
        t: &Tournament,
        outcome: &dyn Fn(&EpisodeKey) -> Option<bool>,
        limit: u64,
    ) -> Vec<EpisodeKey> {
        let known = self.known(outcome);
        let mut wanted: Vec<EpisodeKey> = map_major(&self.episodes)
            .filter(|&(c, m, _)| self.plan.counts(&known, c, m) && known[c][m].is_none())
            .filter_map(|(_, _, e)| e.clone())
            .collect();
        let guess = std::array::from_fn(|c| {
            std::array::from_fn(|m| self.plan.counts(&known, c, m) && known[c][m] == Some(true))
        });
        if self.depth > 0 && self.guess != Some(guess) {
            self.ahead = self.ahead_of(evolution, t, guess, limit);
            self.guess = Some(guess);
        }
        wanted.extend(self.ahead.iter().cloned());
        wanted
    }

    fn ahead_of(
        &self,
        evolution: &Evolution,
        t: &Tournament,
        guess: [[bool; 3]; TOURNAMENT],
        limit: u64,
    ) -> Vec<EpisodeKey> {
        let mut e = evolution.clone();
        let mut t = t.clone();
        let mut guess = guess;
        let mut ahead = Vec::new();
        for _ in 0..self.depth {
            if e.apply(&t, &guess).done || e.tournaments() >= limit {
                break;
            }
            t = e.draw();
            let table = episodes_of(&e, &t);
            ahead.extend(map_major(&table).filter_map(|(_, _, ep)| ep.clone()));
            guess = [[false; 3]; TOURNAMENT];
        }
        ahead
    }
}
