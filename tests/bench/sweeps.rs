//! Prints the sweeps and time a settle takes on RC maps, per relaxation factor: how the
//! default `relaxation` was chosen. `cargo run --release -p rc_suite_tests --bin sweeps`
use std::time::Instant;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rc_core::{ClassIota, Iota};
use rc_shunting::{Inputs, Shunting, ShuntingParams};
use rc_world::{Instance, MapConfig, MapKind};

/// Sweeps and time of a settle on RC maps, per relaxation factor.
#[derive(clap::Parser)]
#[command(name = "sweeps")]
struct Cli {}

fn main() {
    let Cli {} = clap::Parser::parse();
    let config = MapConfig::default();
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let instances: Vec<Instance> = (0..30)
        .map(|i| Instance::generate(MapKind::TRAINING[i % 3], &config, &mut rng).unwrap())
        .collect();
    let (p, z) = (Iota::Positive, Iota::Zero);
    let settings = [
        ClassIota::FIG2_A,
        ClassIota::FIG2_B,
        ClassIota {
            resource: z,
            stone: p,
            water: z,
            trap: z,
        },
    ];
    for omega in [1.0, 1.1, 1.2, 1.25, 1.3, 1.35, 1.4, 1.5] {
        let params = ShuntingParams {
            relaxation: omega,
            ..ShuntingParams::default()
        };
        let net = Shunting::new(20, 20, params).unwrap();
        let inputs: Vec<Inputs> = instances
            .iter()
            .flat_map(|i| {
                settings
                    .iter()
                    .map(|s| rc_planner::inputs_from_grid(&i.grid, s, net.params()))
            })
            .collect();
        let mut land = net.landscape();
        let mut sweeps = 0;
        let t = Instant::now();
        let reps = 20;
        for _ in 0..reps {
            for i in &inputs {
                sweeps += net.settle(i, &mut land).sweeps;
            }
        }
        let per = t.elapsed().as_secs_f64() / (reps * inputs.len()) as f64;
        println!(
            "relaxation {omega:.2}: {:.1} sweep pairs, {:.1} us per settle",
            sweeps as f64 / (reps * inputs.len()) as f64,
            per * 1e6
        );
    }
}
