//! Episode and tournament throughput, in process, on one core.
//!
//! `cargo bench -p rc_suite_tests --bench throughput` prints criterion's timings, then a
//! summary: tournaments per second for a random initial population and for a population
//! of hand-written bridge builders, each also as a multiple of a breadth-first distance
//! map on a 20x20 RC grid timed in the same run (a machine-independent unit).

use std::hint::black_box;
use std::time::Instant;

use criterion::{BatchSize, Criterion, criterion_group};
use rc_core::{ClassIota, Iota};
use rc_decision::{DecisionTable, Genome};
use rc_evolver::config::Config;
use rc_evolver::evolution::Evolution;
use rc_evolver::runner::Runner;
use rc_evolver::streams::{Purpose, stream};
use rc_shunting::distances;
use rc_world::{Instance, MapKind};

/// Tournaments per measured batch: short enough that a random population stays random.
const BATCH: u64 = 100;

fn populations(config: &Config) -> [(&'static str, Evolution); 2] {
    let random = Evolution::new(1, config).unwrap();
    let builders = vec![Genome::bridge_builder(); config.ga.population];
    let builders = Evolution::with_population(1, config, builders).unwrap();
    [("random", random), ("bridge_builders", builders)]
}

fn tournaments(e: &mut Evolution, runner: &mut Runner, n: u64) {
    for _ in 0..n {
        let t = e.draw();
        let solved = e.evaluate(&t, runner);
        black_box(e.apply(&t, &solved));
    }
}

fn bench(c: &mut Criterion) {
    let config = Config::default();
    let mut runner = Runner::new(20, 20, config.shunting, config.episode).unwrap();
    let mut group = c.benchmark_group("tournaments_x100");
    for (name, initial) in populations(&config) {
        group.bench_function(name, |b| {
            b.iter_batched(
                || initial.clone(),
                |mut e| tournaments(&mut e, &mut runner, BATCH),
                BatchSize::SmallInput,
            )
        });
    }
    group.finish();

    let mut group = c.benchmark_group("episodes_x90");
    let mut maps = stream(3, Purpose::Maps);
    let instances: Vec<Instance> = (0..90)
        .map(|k| Instance::generate(MapKind::TRAINING[k % 3], &config.map, &mut maps).unwrap())
        .collect();
    let mut rng = stream(3, Purpose::Population);
    let random = DecisionTable::new(&rc_evolver::ga::random_genome(
        config.network,
        &config.ga,
        &mut rng,
    ));
    let builder = DecisionTable::new(&Genome::bridge_builder());
    for (name, table) in [("random", random), ("bridge_builder", builder)] {
        group.bench_function(name, |b| {
            b.iter(|| {
                runner.forget();
                for i in &instances {
                    black_box(runner.run(i, &table, 0, None));
                }
            })
        });
    }
    group.finish();
}

/// Seconds per BFS distance map on a 20x20 RC instance (resource target, traps and water
/// impassable), the unit the tournament rates are also given in.
fn bfs_seconds(config: &Config) -> f64 {
    let mut maps = stream(4, Purpose::Maps);
    let instances: Vec<Instance> = (0..30)
        .map(|k| Instance::generate(MapKind::TRAINING[k % 3], &config.map, &mut maps).unwrap())
        .collect();
    let iota = ClassIota {
        resource: Iota::Positive,
        stone: Iota::Zero,
        water: Iota::Negative,
        trap: Iota::Negative,
    };
    let reps = 300;
    let mut best = f64::INFINITY;
    for _ in 0..5 {
        let t = Instant::now();
        for _ in 0..reps {
            for i in &instances {
                let g = &i.grid;
                black_box(distances(g.width(), g.height(), [i.resource], |c| {
                    iota.get(g.get(c)) != Iota::Negative
                }));
            }
        }
        best = best.min(t.elapsed().as_secs_f64());
    }
    best / (reps * instances.len()) as f64
}

fn summary() {
    let config = Config::default();
    let bfs = bfs_seconds(&config);
    let mut runner = Runner::new(20, 20, config.shunting, config.episode).unwrap();
    for (name, initial) in populations(&config) {
        let mut best = f64::INFINITY;
        let mut settles = 0;
        for _ in 0..5 {
            let mut e = initial.clone();
            let before = runner.settle_counts().0;
            let t = Instant::now();
            tournaments(&mut e, &mut runner, 10 * BATCH);
            best = best.min(t.elapsed().as_secs_f64());
            settles = runner.settle_counts().0 - before;
        }
        let per = best / (10 * BATCH) as f64;
        println!(
            "summary: {name}: {:.0} tournaments/s on one core ({:.1} us each = {:.1} BFS maps; {:.1} settles per tournament)",
            1.0 / per,
            per * 1e6,
            per / bfs,
            settles as f64 / (10 * BATCH) as f64
        );
    }
    println!("summary: BFS distance map on 20x20: {:.2} us", bfs * 1e6);
}

criterion_group!(benches, bench);

fn main() {
    benches();
    Criterion::default().configure_from_args().final_summary();
    summary();
}
