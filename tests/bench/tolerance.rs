//! How the settle tolerance affects trajectories and cost: runs the same episodes under
//! a very tight reference tolerance and under looser ones, and counts episodes whose
//! trajectory differs. `cargo run --release -p rc_suite_tests --bin tolerance [episodes]`
use std::time::Instant;

use rc_decision::{DecisionTable, Genome};
use rc_evolver::config::Config;
use rc_evolver::ga::random_genome;
use rc_evolver::runner::Runner;
use rc_evolver::streams::{Purpose, stream};
use rc_lattice::Cell;
use rc_shunting::ShuntingParams;
use rc_world::{Instance, MapKind};

/// Trajectories under looser settle tolerances against a very tight one.
#[derive(clap::Parser)]
#[command(name = "tolerance")]
struct Cli {
    /// Episodes to play under each tolerance.
    #[arg(default_value_t = 3000)]
    episodes: usize,
}

fn main() {
    let Cli { episodes: n } = clap::Parser::parse();
    let config = Config::default();
    let mut rng = stream(21, Purpose::Population);
    let mut tables: Vec<DecisionTable> = (0..n / 2)
        .map(|_| DecisionTable::new(&random_genome(config.network, &config.ga, &mut rng)))
        .collect();
    tables.extend(std::iter::repeat_n(
        DecisionTable::new(&Genome::bridge_builder()),
        n - n / 2,
    ));
    let mut maps = stream(21, Purpose::Maps);
    let instances: Vec<Instance> = (0..n)
        .map(|k| Instance::generate(MapKind::TRAINING[k % 3], &config.map, &mut maps).unwrap())
        .collect();
    let run = |tolerance: f64| -> (Vec<Vec<Cell>>, f64, f64) {
        let params = ShuntingParams {
            tolerance,
            ..config.shunting
        };
        let mut runner = Runner::new(20, 20, params, config.episode).unwrap();
        let t = Instant::now();
        let paths = instances
            .iter()
            .zip(&tables)
            .map(|(i, table)| {
                runner.forget();
                let mut p = Vec::new();
                runner.run(i, table, 0, Some(&mut p));
                p
            })
            .collect();
        let (settles, sweeps) = runner.settle_counts();
        (
            paths,
            sweeps as f64 / settles as f64,
            t.elapsed().as_secs_f64(),
        )
    };
    let (reference, _, _) = run(1e-13);
    for tol in [1e-7, 1e-8, 1e-9, 1e-10] {
        let (paths, sweeps, secs) = run(tol);
        let differ = paths.iter().zip(&reference).filter(|(a, b)| a != b).count();
        if std::env::var("DEBUG_TOL").is_ok() {
            for (k, (a, b)) in paths.iter().zip(&reference).enumerate() {
                if a != b {
                    let step = a.iter().zip(b).position(|(x, y)| x != y).unwrap();
                    eprintln!(
                        "episode {k}: diverges at move {step} from {:?}: {:?} vs {:?}",
                        a[step - 1],
                        a[step],
                        b[step]
                    );
                    debug_episode(&instances[k], &tables[k], &config, tol, step);
                }
            }
        }
        println!(
            "tolerance {tol:e}: {differ} of {n} trajectories differ from tolerance 1e-13; {sweeps:.2} sweep pairs per settle; {:.1} us per episode",
            secs / n as f64 * 1e6
        );
    }
}

/// Replays an episode to the move before `step` and prints the neighbour activities
/// under `tol` and under 1e-12.
fn debug_episode(i: &Instance, table: &DecisionTable, config: &Config, tol: f64, step: usize) {
    use rc_world::{Episode, Request};
    let mut ep = Episode::new(i, config.episode);
    let mut latest = None;
    loop {
        match ep.request() {
            Request::Decide(s) => {
                let d = table.get(s);
                ep.decide(d.action).unwrap();
                latest = Some(d);
            }
            Request::Move => {
                let iota = latest.unwrap().iota;
                let mut r1 = Runner::new(
                    20,
                    20,
                    ShuntingParams {
                        tolerance: tol,
                        ..config.shunting
                    },
                    config.episode,
                )
                .unwrap();
                let mut r2 = Runner::new(
                    20,
                    20,
                    ShuntingParams {
                        tolerance: 1e-12,
                        ..config.shunting
                    },
                    config.episode,
                )
                .unwrap();
                let l1 = r1.landscape(ep.grid(), &iota).clone();
                let l2 = r2.landscape(ep.grid(), &iota).clone();
                if ep.step() as usize + 1 == step {
                    for ((c, a), (_, b)) in l1
                        .neighbours(ep.position())
                        .zip(l2.neighbours(ep.position()))
                    {
                        eprintln!("  {c:?}: {a:e} vs {b:e} (rel diff {:e})", (a - b) / b);
                    }
                    return;
                }
                let next = rc_shunting::next_cell(&l2, ep.position(), &config.shunting, 0);
                ep.move_to(next).unwrap();
            }
            Request::Done(_) => return,
        }
    }
}
