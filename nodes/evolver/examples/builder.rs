//! How the hand-written bridge builder does on each map type:
//! `cargo run --release -p rc-evolver --example builder [instances]`.
use std::collections::BTreeMap;

use rc_decision::{DecisionTable, Genome};
use rc_evolver::streams::{Purpose, stream};
use rc_evolver::{Config, Runner};
use rc_world::{EpisodeRules, Instance, MapKind};

fn main() {
    let n: u64 = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(1000);
    let config = Config::default();
    let table = DecisionTable::new(&Genome::bridge_builder());
    for kind in [
        MapKind::Bridged,
        MapKind::Narrow,
        MapKind::Wide,
        MapKind::Dynamic,
    ] {
        let rules = if kind == MapKind::Dynamic {
            EpisodeRules { step_limit: 300 }
        } else {
            config.episode
        };
        let mut runner = Runner::new(20, 20, config.shunting, rules).unwrap();
        let mut outcomes = BTreeMap::new();
        let mut rng = stream(1, Purpose::Maps);
        let mut steps = 0;
        for _ in 0..n {
            let i = Instance::generate(kind, &config.map, &mut rng).unwrap();
            let r = runner.run(&i, &table, None);
            steps += r.steps;
            *outcomes.entry(format!("{:?}", r.outcome)).or_insert(0) += 1;
        }
        println!(
            "{}: {outcomes:?}, mean steps {:.1}",
            kind.name(),
            steps as f64 / n as f64
        );
    }
}
