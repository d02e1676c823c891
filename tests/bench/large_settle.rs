//! Times the log-space settle on random maps of growing size (10% obstacles, the target
//! in one corner), with corners cut (the animat's moves) on one thread, and without
//! (map planning's default) on one thread and on every core (checking the fields are the
//! same to the bit), each against a breadth-first distance map of the same map timed
//! right after them in the same process:
//! `cargo run --release -p rc_suite_tests --bin large_settle -- [SIZE...]`.
//! With `--once`, only the settle map planning makes (corners avoided, every core) and
//! the BFS, then the process's peak resident memory: the 4096 x 4096 figure.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rc_core::{Class, Grid};
use rc_lattice::Cell;
use rc_maps::GridMap;
use rc_shunting::{Corners, LogField, ShuntingParams, Sign, distances};

/// Times the log-space settle on random maps of growing size against a BFS map.
#[derive(clap::Parser)]
#[command(name = "large_settle")]
struct Cli {
    /// Sides of the square maps [default: 128 256 512].
    sizes: Vec<u16>,
    /// Only the settle map planning makes (corners avoided, every core) and the BFS, then
    /// the peak resident memory.
    #[arg(long)]
    once: bool,
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let Cli { mut sizes, once } = clap::Parser::parse();
    if sizes.is_empty() {
        sizes = vec![128, 256, 512];
    }
    for size in sizes {
        let n = size as usize * size as usize;
        let map = GridMap::random(size, size, 0.1, &mut ChaCha8Rng::seed_from_u64(1));
        let mut signs = map.goal_signs(Cell::new(0, 0));
        signs[n - 1] = Sign::Zero;
        let p = ShuntingParams::default();
        let threads = if n >= rc_shunting::MIN_PARALLEL_CELLS {
            std::thread::available_parallelism().map_or(1, |n| n.get())
        } else {
            1 // what `settle_on` uses on a grid this small, whatever it is given
        };
        if once {
            let t = std::time::Instant::now();
            let (field, s) = LogField::settle_on(&p, size, size, &signs, Corners::Avoid, threads)?;
            let settle = t.elapsed();
            let bfs = time_bfs(size, &signs)?;
            println!(
                "{size}x{size}, corners avoided, on {threads} threads: settle {settle:.2?} ({} + {} pairs, converged: {}), BFS {bfs:.2?}; settle/BFS = {:.0}x; peak resident memory {}",
                s.linear_sweeps,
                s.sweeps,
                s.converged,
                settle.as_secs_f64() / bfs.as_secs_f64(),
                peak_memory().unwrap_or_else(|| "unknown".into()),
            );
            drop(field);
            continue;
        }
        let t = std::time::Instant::now();
        let (_, s) = LogField::settle_on(&p, size, size, &signs, Corners::Cut, 1)?;
        let settle = t.elapsed();
        let t = std::time::Instant::now();
        let (one, a) = LogField::settle_on(&p, size, size, &signs, Corners::Avoid, 1)?;
        let avoid = t.elapsed();
        let t = std::time::Instant::now();
        let (all, _) = LogField::settle_on(&p, size, size, &signs, Corners::Avoid, threads)?;
        let parallel = t.elapsed();
        if one != all {
            return Err(format!("{size}: the field on {threads} threads differs").into());
        }

        let bfs = time_bfs(size, &signs)?;
        let x = |t: std::time::Duration| t.as_secs_f64() / bfs.as_secs_f64();
        println!(
            "{size}x{size}: settle {settle:.2?} ({} linear and {} log-space sweep pairs, converged: {}), BFS {bfs:.2?}; settle/BFS = {:.0}x; corners avoided: {avoid:.2?} ({} + {} pairs, converged: {}), {:.0}x; on {threads} threads {parallel:.2?}, {:.0}x (the same field, {:.2}x faster)",
            s.linear_sweeps,
            s.sweeps,
            s.converged,
            x(settle),
            a.linear_sweeps,
            a.sweeps,
            a.converged,
            x(avoid),
            x(parallel),
            avoid.as_secs_f64() / parallel.as_secs_f64(),
        );
    }
    Ok(())
}

/// A breadth-first distance map of the same map from the same target, timed.
fn time_bfs(size: u16, signs: &[Sign]) -> Result<std::time::Duration, Box<dyn std::error::Error>> {
    let cells = signs
        .iter()
        .map(|&s| {
            if s == Sign::Negative {
                Class::Trap
            } else {
                Class::Grass
            }
        })
        .collect();
    let grid = Grid::from_cells(size, size, cells)?;
    let t = std::time::Instant::now();
    let d = distances(grid.width(), grid.height(), [Cell::new(0, 0)], |c| {
        grid.get(c) != Class::Trap
    });
    let bfs = t.elapsed();
    std::hint::black_box(d);
    Ok(bfs)
}

/// The process's peak resident memory so far (Linux's `VmHWM`).
fn peak_memory() -> Option<String> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    Some(line["VmHWM:".len()..].trim().to_string())
}
