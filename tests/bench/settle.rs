//! Settling the shunting field on the 20x20 RC maps, against a breadth-first distance
//! map on the same grid (same targets, same obstacles) in the same run.
//!
//! `cargo bench -p rc_suite_tests --bench settle` prints criterion's timings for both and,
//! at the end, the ratio settle / BFS measured back to back over the same instances.

use std::hint::black_box;
use std::time::Instant;

use criterion::{Criterion, criterion_group};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rc_core::{ClassIota, Iota};
use rc_lattice::Cell;
use rc_shunting::{Inputs, Shunting, ShuntingParams, distances};
use rc_world::{Instance, MapConfig, MapKind};

struct Case {
    instance: Instance,
    iota: ClassIota,
    inputs: Inputs,
    targets: Vec<Cell>,
}

/// Instances of the three training maps under the paper's two Fig. 2 iota settings.
fn cases(net: &Shunting) -> Vec<Case> {
    let p = Iota::Positive;
    let settings = [ClassIota::FIG2_A, ClassIota::FIG2_B];
    let config = MapConfig::default();
    let mut rng = ChaCha8Rng::seed_from_u64(2007);
    let mut out = Vec::new();
    for i in 0..30 {
        let instance = Instance::generate(MapKind::TRAINING[i % 3], &config, &mut rng).unwrap();
        for iota in settings {
            let inputs = rc_planner::inputs_from_grid(&instance.grid, &iota, net.params());
            let g = &instance.grid;
            let targets = (0..g.len())
                .map(|k| g.cell(k))
                .filter(|&c| iota.get(g.get(c)) == p)
                .collect();
            out.push(Case {
                instance: instance.clone(),
                iota,
                inputs,
                targets,
            });
        }
    }
    out
}

fn bfs_map(case: &Case) -> Vec<u32> {
    let g = &case.instance.grid;
    distances(g.width(), g.height(), case.targets.iter().copied(), |c| {
        case.iota.get(g.get(c)) != Iota::Negative
    })
}

fn bench(c: &mut Criterion) {
    let net = Shunting::new(20, 20, ShuntingParams::default()).unwrap();
    let cases = cases(&net);
    let mut land = net.landscape();
    let mut group = c.benchmark_group("rc_20x20");
    group.bench_function("shunting_settle", |b| {
        b.iter(|| {
            for case in &cases {
                black_box(net.settle(black_box(&case.inputs), &mut land));
            }
        })
    });
    group.bench_function("bfs_distance_map", |b| {
        b.iter(|| {
            for case in &cases {
                black_box(bfs_map(black_box(case)));
            }
        })
    });
    group.finish();
}

/// Back-to-back timing of both over the same cases, for the ratio.
fn ratio() {
    let net = Shunting::new(20, 20, ShuntingParams::default()).unwrap();
    let cases = cases(&net);
    let mut land = net.landscape();
    let reps = 400;
    let mut best = (f64::INFINITY, f64::INFINITY);
    let mut sweeps = 0u64;
    for _ in 0..5 {
        let t = Instant::now();
        for _ in 0..reps {
            for case in &cases {
                sweeps += black_box(net.settle(black_box(&case.inputs), &mut land)).sweeps as u64;
            }
        }
        let settle = t.elapsed().as_secs_f64();
        let t = Instant::now();
        for _ in 0..reps {
            for case in &cases {
                black_box(bfs_map(black_box(case)));
            }
        }
        let bfs = t.elapsed().as_secs_f64();
        best = (best.0.min(settle), best.1.min(bfs));
    }
    let n = (reps * cases.len()) as f64;
    println!(
        "ratio: settle {:.2} us, BFS {:.2} us per 20x20 map; settle/BFS = {:.1}x ({:.1} sweep pairs per settle)",
        best.0 / n * 1e6,
        best.1 / n * 1e6,
        best.0 / best.1,
        sweeps as f64 / (5.0 * n)
    );
}

criterion_group!(benches, bench);

fn main() {
    benches();
    Criterion::default().configure_from_args().final_summary();
    ratio();
}
