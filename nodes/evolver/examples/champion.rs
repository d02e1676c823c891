//! A genome's decision table, and how it does on 1,000 (or `instances`) instances of each
//! map type: a run's champion, or the hand-written bridge builder.
//! `cargo run --release -p rc_evolver --example champion -- results/replicate.json 3 [instances]`
//! (the runs file of `evolver replicate` and a seed in it), or
//! `cargo run --release -p rc_evolver --example champion -- builder [instances]`.
use std::collections::BTreeMap;

use rand::Rng;
use rc_decision::{DecisionTable, Genome};
use rc_evolver::config::Config;
use rc_evolver::runner::Runner;
use rc_evolver::streams::{Purpose, stream};
use rc_world::{EpisodeRules, Instance, MapKind};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let usage = "usage: champion (RUNS.json SEED | builder) [instances]";
    let count = |a: Option<&String>| a.and_then(|a| a.parse().ok()).unwrap_or(1000u64);
    let (genome, n) = if args.first().map(String::as_str) == Some("builder") {
        (Genome::bridge_builder(), count(args.get(1)))
    } else {
        #[derive(serde::Deserialize)]
        struct Runs {
            runs: Vec<rc_evolver::evolution::RunResult>,
        }
        let path = args.first().expect(usage);
        let seed: u64 = args.get(1).and_then(|a| a.parse().ok()).expect(usage);
        let runs: Runs = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
        let run = runs
            .runs
            .into_iter()
            .find(|r| r.seed == seed)
            .expect("no run with that seed");
        (
            run.champion.expect("that run has no champion"),
            count(args.get(2)),
        )
    };
    let genome = &genome;
    let table = DecisionTable::new(genome);
    for (s, d) in table.iter() {
        println!("{:?} carrying {}: {:?}", s.class, s.carrying, d);
    }
    let config = Config::default();
    for kind in [
        MapKind::Bridged,
        MapKind::Narrow,
        MapKind::Wide,
        MapKind::Dynamic,
    ] {
        let rules = if kind == MapKind::Dynamic {
            EpisodeRules {
                step_limit: 300,
                ..config.episode
            }
        } else {
            config.episode
        };
        let mut runner = Runner::new(20, 20, config.shunting, rules).unwrap();
        let mut outcomes = BTreeMap::new();
        let mut bridges = BTreeMap::new();
        let mut rng = stream(1, Purpose::Maps);
        let mut ties = stream(1, Purpose::MoveTies);
        for _ in 0..n {
            let i = Instance::generate(kind, &config.map, &mut rng).unwrap();
            let r = runner.run(&i, &table, ties.random(), None);
            *outcomes.entry(format!("{:?}", r.outcome)).or_insert(0) += 1;
            if r.outcome.solved() {
                *bridges.entry(r.bridges).or_insert(0) += 1;
            }
        }
        println!(
            "{}: {outcomes:?}; bridge cells per success {bridges:?}",
            kind.name()
        );
    }
}
