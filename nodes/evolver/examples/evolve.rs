//! One evolution in process, as the paper ran it: `cargo run --release -p rc_evolver
//! --example evolve [SEED]`. Prints each closed window of 250 tournaments and where the
//! run reached the paper's criterion, then plays the champion on a fresh map 3.
use rand::SeedableRng;
use rc_decision::DecisionTable;
use rc_evolver::config::Config;
use rc_evolver::evolution::evolve;
use rc_evolver::runner::Runner;
use rc_world::{Instance, MapKind};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let seed = std::env::args().nth(1).map_or(Ok(3), |s| s.parse())?;
    let config = Config::default(); // the paper's model and GA (docs/model.md)
    let mut last = 0;
    let result = evolve(seed, &config, 100_000, &mut |p| {
        if let Some(w) = p.last.as_ref().filter(|_| p.tournaments / 250 != last) {
            last = p.tournaments / 250;
            println!(
                "{:>6} tournaments: solved {:?} of 750",
                p.tournaments, w.solved
            );
        }
    })?;
    println!(
        "stopped ({:?}); 80% reached at {:?}",
        result.stopped, result.reached_80
    );

    // The champion on an instance of map 3 it never saw.
    let Some(champion) = result.champion else {
        return Ok(());
    };
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed + 1000);
    let instance = Instance::generate(MapKind::Wide, &config.map, &mut rng)?;
    let mut runner = Runner::for_config(&config, config.episode)?;
    let report = runner.run(&instance, &DecisionTable::new(&champion), seed, None);
    println!(
        "the champion on a fresh map 3: {:?} in {} moves",
        report.outcome, report.steps
    );
    Ok(())
}
