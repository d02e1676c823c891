//! Which strategy a champion plays: the paper's "correct" one or its "brute force" one
//! (footnote 1), from its decision table and from its episodes.
//!
//! The paper's correct strategy: on grass, not carrying, head for the nearest stone
//! while avoiding the river and traps; on a stone, pick it up; carrying, head for the
//! resource ignoring the river ("water 0") and avoiding traps; on water, put the stone
//! down. Brute force: carrying, the animat is attracted to the river too, so it keeps
//! dropping stones on it until the gap lets the resource's activity through; it lays
//! more bridge cells than the river is wide.
//!
//! Rules (a choice of ours, the paper gives none), on the decision table, which is the
//! strategy; the episodes are reported beside it:
//! - `Correct`: the table has the four correct entries above.
//! - `BruteForce`: carrying on grass, it is attracted to water (iota +1), the
//!   footnote's "attracted to both the resource and the river".
//! - `Other`: neither (e.g. a champion that does not pick up stones).
//!
//! Extra bridge cells are no test of the strategy: the correct strategy enters the river
//! wherever its path to the resource meets it, often diagonally, and a two-wide river
//! crossed diagonally takes three cells or more (the hand-written bridge builder lays
//! about one cell more than the minimum on map 3).

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rc_core::Iota;
use rc_core::{Action, Class, Percept};
use rc_decision::DecisionTable;
use rc_world::{Instance, MapConfig, MapKind};
use serde::{Deserialize, Serialize};

use crate::runner::Runner;

/// The paper's names for how an animat crosses (Sect. 3).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Strategy {
    /// The table has the four correct entries (module docs).
    Correct,
    /// Carrying on grass, it is attracted to water as well as to the resource.
    BruteForce,
    /// Neither (e.g. a champion that does not pick up stones).
    Other,
}

impl Strategy {
    /// How reports print it.
    pub fn name(self) -> &'static str {
        match self {
            Strategy::Correct => "correct",
            Strategy::BruteForce => "brute force",
            Strategy::Other => "other",
        }
    }
}

/// How a champion plays, over fresh instances of each training map.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StrategyReport {
    /// Which strategy the decision table is.
    pub strategy: Strategy,
    /// The table's entries that make the correct strategy, each true or false:
    /// seek stones, pick up, carry to the resource ignoring water, bridge.
    pub correct_entries: [bool; 4],
    /// Carrying on grass, attracted to water.
    pub carries_to_water: bool,
    /// Instances per map, and successes on maps 1, 2, 3.
    pub instances: u32,
    /// Successes on maps 1, 2, 3.
    pub solved: [u32; 3],
    /// Mean bridge cells laid beyond the river's width, over successes on maps 2 and 3
    /// (`null` without successes).
    pub excess_bridges: [Option<f64>; 2],
}

fn state(class: Class, carrying: bool) -> Percept {
    Percept { class, carrying }
}

/// The four table entries of the paper's correct strategy.
pub fn correct_entries(table: &DecisionTable) -> [bool; 4] {
    let seek = table.get(state(Class::Grass, false)).iota;
    let carry = table.get(state(Class::Grass, true)).iota;
    [
        seek.stone == Iota::Positive && seek.water == Iota::Negative && seek.trap == Iota::Negative,
        table.get(state(Class::Stone, false)).action == Action::PickUp,
        carry.resource == Iota::Positive
            && carry.water == Iota::Zero
            && carry.trap == Iota::Negative,
        table.get(state(Class::Water, true)).action == Action::PutDown,
    ]
}

/// Plays `table` on `instances` fresh instances of each training map (from `seed`)
/// and classifies it.
pub fn classify(
    table: &DecisionTable,
    runner: &mut Runner,
    map: &MapConfig,
    instances: u32,
    seed: u64,
) -> StrategyReport {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut ties = crate::streams::stream(seed, crate::streams::Purpose::MoveTies);
    let mut solved = [0u32; 3];
    let mut excess = [(0u64, 0u32); 2];
    for _ in 0..instances {
        for (m, kind) in MapKind::TRAINING.iter().enumerate() {
            let instance = Instance::generate(*kind, map, &mut rng).expect("validated map config");
            runner.forget();
            let report = runner.run(&instance, table, ties.random(), None);
            if report.outcome.solved() {
                solved[m] += 1;
                if m > 0 {
                    let extra = report
                        .bridges
                        .saturating_sub(u32::from(instance.river_width));
                    excess[m - 1].0 += u64::from(extra);
                    excess[m - 1].1 += 1;
                }
            }
        }
    }
    let excess_bridges = excess.map(|(sum, n)| (n > 0).then(|| sum as f64 / f64::from(n)));
    let entries = correct_entries(table);
    let carries_to_water = table.get(state(Class::Grass, true)).iota.water == Iota::Positive;
    let strategy = if entries.iter().all(|&e| e) {
        Strategy::Correct
    } else if carries_to_water {
        Strategy::BruteForce
    } else {
        Strategy::Other
    };
    StrategyReport {
        strategy,
        correct_entries: entries,
        carries_to_water,
        instances,
        solved,
        excess_bridges,
    }
}
