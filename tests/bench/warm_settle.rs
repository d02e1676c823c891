//! A changed map settled warm (from the previous field, `LogField::resettle`) against
//! cold (from the single-path bound), on a random map with 10% obstacles and the goal in
//! a corner, corners avoided as in map planning: a 10 x 10 block appearing in the middle,
//! vanishing, and moving by 5 cells. For each: both times, the sweep
//! pairs and cell updates (a warm re-settle updates only the cells the change reaches),
//! the largest difference of the two fields in log-activity, the cells from which
//! the move differs, and the share of cells the change moved by more than 1e-8 in log:
//! `cargo run --release -p rc_suite_tests --bin warm_settle -- [SIZE]` (256 by default).

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rc_lattice::Cell;
use rc_maps::GridMap;
use rc_shunting::{Activity, Corners, LogField, ShuntingParams, Sign};

/// A changed map settled warm against cold.
#[derive(clap::Parser)]
#[command(name = "warm_settle")]
struct Cli {
    /// The square map's side.
    #[arg(default_value_t = 256)]
    size: u16,
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let Cli { size } = clap::Parser::parse();
    if size < 64 {
        return Err("the size must be at least 64".into());
    }
    let n = size as usize;
    let map = GridMap::random(size, size, 0.1, &mut ChaCha8Rng::seed_from_u64(1));
    let open = map.goal_signs(Cell::new(0, 0));
    let with_block = |at: usize| {
        let mut s = open.clone();
        for y in at..at + 10 {
            for x in at..at + 10 {
                s[y * n + x] = Sign::Negative;
            }
        }
        s
    };
    let blocked = with_block(n / 2);
    let p = ShuntingParams::default();
    // Cold settles as the planner node makes them, on every core.
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let settle = |s: &[Sign]| LogField::settle_on(&p, size, size, s, Corners::Avoid, threads);
    let (without, _) = settle(&open)?;
    let (with, _) = settle(&blocked)?;
    let cases = [
        ("a block appears", &without, blocked.clone()),
        ("the block vanishes", &with, open.clone()),
        ("the block moves 5 cells", &with, with_block(n / 2 + 5)),
    ];
    for (label, previous, signs) in cases {
        let t = std::time::Instant::now();
        let (cold, cs) = settle(&signs)?;
        let cold_time = t.elapsed();
        let t = std::time::Instant::now();
        let (warm, ws) = previous
            .resettle(&p, &signs, &[], Corners::Avoid)
            .ok_or("no warm form")??;
        let warm_time = t.elapsed();
        let (mut worst, mut moves, mut changed) = (0f64, 0, 0);
        for y in 0..size {
            for x in 0..size {
                let c = Cell::new(x, y);
                if let (Activity::Positive { log: a }, Activity::Positive { log: b }) =
                    (cold.get(c), warm.get(c))
                {
                    worst = worst.max((a - b).abs());
                }
                moves += usize::from(cold.next_cell(c, &p) != warm.next_cell(c, &p));
                changed += usize::from(match (previous.get(c), cold.get(c)) {
                    (Activity::Positive { log: a }, Activity::Positive { log: b }) => {
                        (a - b).abs() > 1e-8
                    }
                    (a, b) => a != b,
                });
            }
        }
        println!(
            "{size} x {size}, {label}: cold {cold_time:.1?} ({} + {} pairs, {:.1}M updates), warm {warm_time:.1?} ({} + {} pairs, {:.1}M updates): {:.2}x; fields within {worst:.1e} in log, {moves} moves differ; {:.0}% of cells changed",
            cs.linear_sweeps,
            cs.sweeps,
            cs.updates as f64 / 1e6,
            ws.linear_sweeps,
            ws.sweeps,
            ws.updates as f64 / 1e6,
            cold_time.as_secs_f64() / warm_time.as_secs_f64(),
            100.0 * changed as f64 / (n * n) as f64
        );
    }
    Ok(())
}
