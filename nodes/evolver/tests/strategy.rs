//! The strategy classification on hand-made tables: the bridge builder plays the
//! paper's correct strategy; the same table attracted to the river while carrying is
//! brute force; a table that never picks up stones is neither.

use rc_core::{Action, Class, Percept};
use rc_core::{ClassIota, Iota};
use rc_decision::{Choice, DecisionTable, Genome};
use rc_evolver::runner::Runner;
use rc_evolver::strategy::{Strategy, classify};
use rc_world::{EpisodeRules, MapConfig};

fn runner() -> Runner {
    Runner::new(20, 20, Default::default(), EpisodeRules::default()).unwrap()
}

#[test]
fn the_bridge_builder_is_correct() {
    let table = DecisionTable::new(&Genome::bridge_builder());
    let r = classify(&table, &mut runner(), &MapConfig::default(), 40, 1);
    assert_eq!(r.strategy, Strategy::Correct, "{r:?}");
    assert_eq!(r.correct_entries, [true; 4]);
    assert!(!r.carries_to_water);
    assert_eq!(r.solved, [40, 40, 40]);
    // It lays a few more bridge cells than the minimum (diagonal crossings), exactly
    // this many over these 40 instances.
    assert_eq!(r.excess_bridges, [Some(0.325), Some(1.025)]);
}

#[test]
fn attraction_to_the_river_while_carrying_is_brute_force() {
    let carrying = Percept {
        class: Class::Grass,
        carrying: true,
    };
    let table = DecisionTable::new(&Genome::bridge_builder()).with(
        carrying,
        Choice {
            iota: ClassIota {
                resource: Iota::Positive,
                stone: Iota::Zero,
                water: Iota::Positive,
                trap: Iota::Negative,
            },
            action: Action::None,
        },
    );
    let r = classify(&table, &mut runner(), &MapConfig::default(), 40, 1);
    assert_eq!(r.strategy, Strategy::BruteForce, "{r:?}");
    assert!(r.carries_to_water);
    assert_eq!(r.correct_entries, [true, true, false, true]);
}

#[test]
fn a_table_that_never_picks_up_is_neither() {
    let on_stone = Percept {
        class: Class::Stone,
        carrying: false,
    };
    let table = DecisionTable::new(&Genome::bridge_builder()).with(
        on_stone,
        Choice {
            iota: ClassIota::FIG2_A,
            action: Action::None,
        },
    );
    let r = classify(&table, &mut runner(), &MapConfig::default(), 20, 1);
    assert_eq!(r.strategy, Strategy::Other, "{r:?}");
    assert_eq!(r.solved[1..], [0, 0]);
}
