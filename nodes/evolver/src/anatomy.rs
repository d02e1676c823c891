//! The anatomy of a run: how varied the population's decision tables are, whether
//! children that carry more of the paper's correct strategy than their parents appear
//! and how long they live, and which single entry of a table would unlock maps 2 and 3.
//! `evolver anatomy` prints these for one seed; the README's account of locked runs is
//! drawn from them.

use std::collections::HashMap;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rc_core::{Action, Class, Percept};
use rc_core::{ClassIota, Iota};
use rc_decision::{Choice, DecisionTable};
use rc_world::{Instance, MapConfig, MapKind};
use serde::Serialize;

use crate::evolution::{Applied, Evolution, Tournament};
use crate::runner::Runner;
use crate::stats::Window;
use crate::strategy::correct_entries;
use crate::streams::{Purpose, stream};

/// The population at the end of a window, and the births since the last census.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Census {
    /// Tournaments so far.
    pub tournaments: u64,
    /// The window's solves of maps 1, 2, 3.
    pub solved: [u32; 3],
    /// Distinct decision tables among the animats.
    pub distinct: usize,
    /// Animats with the most common table, and that table's correct entries.
    pub modal_count: usize,
    /// The modal table's correct entries.
    pub modal_entries: [bool; 4],
    /// Animats with each of the four entries of the correct strategy, and with all four.
    pub with_entry: [usize; 4],
    /// Animats with all four.
    pub correct: usize,
    /// Children born, those whose table differs from both parents', and those of them
    /// with more correct entries than either parent ("better").
    pub births: u32,
    /// Children whose table differs from both parents'.
    pub novel: u32,
    /// Novel children with more correct entries than either parent.
    pub better: u32,
    /// Better children replaced since the last census, and their mean life in
    /// tournaments.
    pub better_died: u32,
    /// Their mean life in tournaments (`None`: none died).
    pub better_mean_life: Option<f64>,
    /// The longest-lived better child alive now (tournaments since its birth).
    pub better_oldest: Option<u64>,
}

fn entries(table: &DecisionTable) -> usize {
    correct_entries(table).iter().filter(|&&e| e).count()
}

/// Follows one evolution's births (call [`Tracker::applied`] after every tournament).
pub struct Tracker {
    born: Vec<u64>,
    better: Vec<bool>,
    births: u32,
    novel: u32,
    better_born: u32,
    better_died: u32,
    better_life: u64,
}

impl Tracker {
    /// A tracker of `evolution`'s population as it is now (every animat born at 0).
    pub fn new(evolution: &Evolution) -> Tracker {
        let n = evolution.genomes().len();
        Tracker {
            born: vec![0; n],
            better: vec![false; n],
            births: 0,
            novel: 0,
            better_born: 0,
            better_died: 0,
            better_life: 0,
        }
    }

    /// Records the child `applied` put in place of the loser, if any.
    pub fn applied(&mut self, evolution: &Evolution, t: &Tournament, applied: &Applied) {
        let Some(loser) = applied.loser else {
            return;
        };
        let now = evolution.tournaments();
        let slot = t.contestants[loser];
        if self.better[slot] {
            self.better_died += 1;
            self.better_life += now - self.born[slot];
        }
        let child = evolution.table(slot);
        let parents: Vec<&DecisionTable> = (0..t.contestants.len())
            .filter(|&i| i != loser)
            .map(|i| evolution.table(t.contestants[i]))
            .collect();
        let novel = parents.iter().all(|p| *p != child);
        let child_entries = entries(child);
        let better = novel && parents.iter().all(|p| child_entries > entries(p));
        self.births += 1;
        self.novel += u32::from(novel);
        self.better_born += u32::from(better);
        self.born[slot] = now;
        self.better[slot] = better;
    }

    /// The census at the end of `window`; the birth counts start again.
    pub fn census(&mut self, evolution: &Evolution, window: &Window) -> Census {
        let n = evolution.genomes().len();
        let (distinct, modal, modal_count) = tally(evolution);
        let mut with_entry = [0; 4];
        let mut correct = 0;
        for i in 0..n {
            let e = correct_entries(evolution.table(i));
            for (w, &has) in with_entry.iter_mut().zip(&e) {
                *w += usize::from(has);
            }
            correct += usize::from(e.iter().all(|&x| x));
        }
        let now = evolution.tournaments();
        let better_oldest = (0..n)
            .filter(|&i| self.better[i])
            .map(|i| now - self.born[i])
            .max();
        let c = Census {
            tournaments: window.tournaments,
            solved: window.solved,
            distinct,
            modal_count,
            modal_entries: correct_entries(&modal),
            with_entry,
            correct,
            births: self.births,
            novel: self.novel,
            better: self.better_born,
            better_died: self.better_died,
            better_mean_life: (self.better_died > 0)
                .then(|| self.better_life as f64 / f64::from(self.better_died)),
            better_oldest,
        };
        (
            self.births,
            self.novel,
            self.better_born,
            self.better_died,
            self.better_life,
        ) = (0, 0, 0, 0, 0);
        c
    }
}

/// The number of distinct tables, the most common one (the first animat's among
/// equally common ones) and how many animats have it.
fn tally(evolution: &Evolution) -> (usize, DecisionTable, usize) {
    let n = evolution.genomes().len();
    let mut counts: HashMap<DecisionTable, usize> = HashMap::new();
    for i in 0..n {
        *counts.entry(*evolution.table(i)).or_default() += 1;
    }
    let mut best = (*evolution.table(0), 0);
    for i in 0..n {
        let t = *evolution.table(i);
        if counts[&t] > best.1 {
            best = (t, counts[&t]);
        }
    }
    (counts.len(), best.0, best.1)
}

/// The most common table of the population (the first animat's among equals).
pub fn modal_table(evolution: &Evolution) -> DecisionTable {
    tally(evolution).1
}

/// A table with one state's decision changed, and how it played.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Variant {
    /// The state whose decision changed.
    pub state: Percept,
    /// The decision it got instead.
    pub decision: Choice,
    /// Successes on maps 1, 2, 3 over the same instances as the base table.
    pub solved: [u32; 3],
}

/// Every decision an entry can hold: three actions times 81 iota settings.
fn all_decisions() -> Vec<Choice> {
    let iotas = [Iota::Negative, Iota::Zero, Iota::Positive];
    let mut out = Vec::with_capacity(243);
    for action in [Action::None, Action::PickUp, Action::PutDown] {
        for resource in iotas {
            for stone in iotas {
                for water in iotas {
                    for trap in iotas {
                        let iota = ClassIota {
                            resource,
                            stone,
                            water,
                            trap,
                        };
                        out.push(Choice { iota, action });
                    }
                }
            }
        }
    }
    out
}

/// Successes of `table` on each of the training instances `sets` (one list per map),
/// with tie streams `ties` (one per instance, the same for every table).
fn play(table: &DecisionTable, runner: &mut Runner, sets: &[Vec<(Instance, u64)>]) -> [u32; 3] {
    let mut solved = [0; 3];
    for (m, set) in sets.iter().enumerate() {
        for (instance, tie) in set {
            solved[m] += u32::from(runner.run(instance, table, *tie, None).outcome.solved());
        }
    }
    solved
}

/// How `table` plays `instances` fresh instances of each training map, and how each
/// of its single-entry variants (every other decision in one of the ten states) plays
/// the same instances, sorted by successes on maps 2 and 3, then map 1 (best first).
pub fn single_changes(
    table: &DecisionTable,
    runner: &mut Runner,
    map: &MapConfig,
    instances: u32,
    seed: u64,
) -> ([u32; 3], Vec<Variant>) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut ties = stream(seed, Purpose::MoveTies);
    let sets: Vec<Vec<(Instance, u64)>> = MapKind::TRAINING
        .iter()
        .map(|&kind| {
            (0..instances)
                .map(|_| {
                    let i = Instance::generate(kind, map, &mut rng).expect("validated map config");
                    (i, ties.random())
                })
                .collect()
        })
        .collect();
    let base = play(table, runner, &sets);
    let decisions = all_decisions();
    let mut variants = Vec::new();
    for class in Class::ALL {
        for carrying in [false, true] {
            let state = Percept { class, carrying };
            for &d in &decisions {
                if d == table.get(state) {
                    continue;
                }
                let solved = play(&table.with(state, d), runner, &sets);
                variants.push(Variant {
                    state,
                    decision: d,
                    solved,
                });
            }
        }
    }
    variants.sort_by_key(|v| std::cmp::Reverse((v.solved[1] + v.solved[2], v.solved[0])));
    (base, variants)
}

/// A decision in the README's words: `R+ S0 W- T-, pick up`.
pub fn describe(d: &Choice) -> String {
    let sign = |i: Iota| match i {
        Iota::Negative => "-",
        Iota::Zero => "0",
        Iota::Positive => "+",
    };
    let i = d.iota;
    let action = match d.action {
        Action::None => "",
        Action::PickUp => ", pick up",
        Action::PutDown => ", put down",
    };
    format!(
        "R{} S{} W{} T{}{action}",
        sign(i.resource),
        sign(i.stone),
        sign(i.water),
        sign(i.trap)
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Config;

    #[test]
    fn every_decision_is_listed_once() {
        let all = all_decisions();
        assert_eq!(all.len(), 243);
        let distinct: std::collections::HashSet<_> = all.iter().collect();
        assert_eq!(distinct.len(), 243);
    }

    #[test]
    fn a_census_counts_the_population_and_every_birth() {
        let config = Config::default();
        let mut e = Evolution::new(3, &config).unwrap();
        let mut runner = Runner::for_config(&config, config.episode).unwrap();
        let mut tracker = Tracker::new(&e);
        let mut censuses = Vec::new();
        let mut losers = 0;
        while censuses.len() < 4 {
            let t = e.draw();
            let solved = e.evaluate(&t, &mut runner);
            let applied = e.apply(&t, &solved);
            losers += u32::from(applied.loser.is_some());
            tracker.applied(&e, &t, &applied);
            if let Some(w) = applied.closed {
                let c = tracker.census(&e, &w);
                // Counted independently of the tracker.
                let tables: Vec<DecisionTable> = (0..250).map(|i| *e.table(i)).collect();
                let distinct: std::collections::HashSet<_> = tables.iter().collect();
                assert_eq!(c.distinct, distinct.len());
                let modal = modal_table(&e);
                assert_eq!(
                    c.modal_count,
                    tables.iter().filter(|&&t| t == modal).count()
                );
                assert!(
                    tables
                        .iter()
                        .all(|t| tables.iter().filter(|&u| u == t).count() <= c.modal_count)
                );
                let full = tables.iter().filter(|t| entries(t) == 4).count();
                assert_eq!(c.correct, full);
                assert_eq!(c.births, losers);
                assert!(c.better <= c.novel && c.novel <= c.births);
                assert_eq!(c.solved, w.solved);
                losers = 0;
                censuses.push(c);
            }
        }
        // Random ties among the worst always replace someone: 250 births a window.
        assert!(censuses.iter().all(|c| c.births == 250));
    }

    #[test]
    fn the_bridge_builder_loses_maps_2_and_3_without_its_put_down() {
        let table = DecisionTable::new(&rc_decision::Genome::bridge_builder());
        let config = Config::default();
        let mut runner = Runner::for_config(&config, config.episode).unwrap();
        // Without putting down on water it drowns: the single change that unlocks it
        // again is the put-down itself, at the top of the list.
        let water = Percept {
            class: Class::Water,
            carrying: true,
        };
        let broken = table.with(
            water,
            Choice {
                action: Action::None,
                ..table.get(water)
            },
        );
        let (base, variants) = single_changes(&broken, &mut runner, &config.map, 20, 3);
        assert_eq!(base[1] + base[2], 0, "{base:?}");
        let best = &variants[0];
        assert_eq!(best.state, water);
        assert_eq!(best.decision.action, Action::PutDown);
        assert!(best.solved[1] + best.solved[2] >= 38, "{best:?}");
        assert_eq!(variants.len(), 10 * 242);
    }
}
