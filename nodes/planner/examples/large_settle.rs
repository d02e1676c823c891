//! Times the log-space settle on random maps of growing size (10% obstacles, the target
//! in one corner), with corners cut (the animat's moves) and without (map planning's
//! default), each against a breadth-first distance map of the same map timed right after
//! them in the same process:
//! `cargo run --release -p rc-planner --example large_settle -- [SIZE...]`.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rc_planner::{Corners, LogField, ShuntingParams, Sign, bfs};
use rc_world::{Cell, Class, Grid};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut sizes = Vec::new();
    for a in std::env::args().skip(1) {
        sizes.push(
            a.parse::<u16>()
                .map_err(|e| format!("size {a:?}: {e} (a side from 1 to 65535)"))?,
        );
    }
    if sizes.is_empty() {
        sizes = vec![128, 256, 512];
    }
    for size in sizes {
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let n = size as usize * size as usize;
        let mut signs: Vec<Sign> = (0..n)
            .map(|_| {
                if rng.random_bool(0.1) {
                    Sign::Negative
                } else {
                    Sign::Zero
                }
            })
            .collect();
        signs[0] = Sign::Positive;
        signs[n - 1] = Sign::Zero;
        let p = ShuntingParams::default();
        let t = std::time::Instant::now();
        let (_, s) = LogField::settle_on(&p, size, size, &signs, Corners::Cut)?;
        let settle = t.elapsed();
        let t = std::time::Instant::now();
        let (_, a) = LogField::settle_on(&p, size, size, &signs, Corners::Avoid)?;
        let avoid = t.elapsed();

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
        let d = bfs::distances(&grid, [Cell::new(0, 0)], |c| grid.get(c) != Class::Trap);
        let bfs = t.elapsed();
        std::hint::black_box(d);
        println!(
            "{size}x{size}: settle {settle:.2?} ({} linear and {} log-space sweep pairs, converged: {}), BFS {bfs:.2?}; settle/BFS = {:.0}x; corners avoided: {avoid:.2?} ({} + {} pairs, converged: {}), {:.0}x",
            s.linear_sweeps,
            s.sweeps,
            s.converged,
            settle.as_secs_f64() / bfs.as_secs_f64(),
            a.linear_sweeps,
            a.sweeps,
            a.converged,
            avoid.as_secs_f64() / bfs.as_secs_f64()
        );
    }
    Ok(())
}
