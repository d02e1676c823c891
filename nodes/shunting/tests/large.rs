//! A real-size map: 1024 x 1024 with 10% random obstacles, the target in one corner and
//! the start in the other. The linear field underflows to exactly 0 long before the far
//! corner; the log-space field does not, and gradient ascent on it reaches the target
//! along a path at most 1.05 times the shortest 8-connected path (measured: 1471.8
//! against 1463.7, 1.0055x, after a settle of 94 + 1 sweep pairs, about 5 s in the test
//! profile on one core here).

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rc_lattice::Cell;
use rc_shunting::octile_distances;
use rc_shunting::{LogField, ShuntingParams, Sign};

/// A random map of `size` x `size` with `density` obstacles, the two corners free.
fn random_map(size: u16, density: f64, seed: u64) -> Vec<bool> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let n = size as usize * size as usize;
    let mut blocked: Vec<bool> = (0..n).map(|_| rng.random_bool(density)).collect();
    blocked[0] = false;
    blocked[n - 1] = false;
    blocked
}

/// Gradient ascent from `start` until `target`, at most `limit` moves; the path length
/// (orthogonal 1, diagonal sqrt 2) and whether it arrived.
fn climb(
    field: &LogField,
    p: &ShuntingParams,
    start: Cell,
    target: Cell,
    limit: usize,
) -> (f64, bool) {
    let (mut at, mut length) = (start, 0.0);
    for _ in 0..limit {
        if at == target {
            return (length, true);
        }
        let next = field.next_cell(at, p);
        let diagonal = next.x != at.x && next.y != at.y;
        length += if diagonal {
            std::f64::consts::SQRT_2
        } else {
            1.0
        };
        at = next;
    }
    (length, at == target)
}

#[test]
fn gradient_ascent_crosses_a_1024_map_within_5_percent_of_the_shortest_path() {
    let size = 1024u16;
    let blocked = random_map(size, 0.10, 1);
    let target = Cell::new(0, 0);
    let start = Cell::new(size - 1, size - 1);
    let signs: Vec<Sign> = blocked
        .iter()
        .enumerate()
        .map(|(i, &b)| {
            if i == 0 {
                Sign::Positive
            } else if b {
                Sign::Negative
            } else {
                Sign::Zero
            }
        })
        .collect();
    let p = ShuntingParams::default();
    let t = std::time::Instant::now();
    let (field, settle) = LogField::settle(&p, size, size, &signs).unwrap();
    eprintln!("settle: {:?}, {settle:?}", t.elapsed());
    assert!(settle.converged, "{settle:?}");
    // Gauss-Seidel's own count on this map (the README's table): a change of order or
    // of arithmetic in the sweeps shows here first.
    assert_eq!((settle.linear_sweeps, settle.sweeps), (94, 1), "{settle:?}");
    // The far corner's activity is e^(log), far below f64's smallest number.
    let rc_shunting::Activity::Positive { log } = field.get(start) else {
        panic!("no activity reached the start");
    };
    // Below the log of f64's smallest positive number (about -744.4).
    assert!(log < -745.0, "ln x = {log} at the start");
    assert_eq!(
        field.linear(start),
        0.0,
        "linear activity would have underflowed"
    );
    let shortest = octile_distances(size, size, &blocked, target)
        [start.y as usize * size as usize + start.x as usize];
    let (length, arrived) = climb(&field, &p, start, target, 4 * size as usize);
    assert!(arrived, "gradient ascent did not reach the target");
    assert!(
        length <= 1.05 * shortest,
        "path {length:.1} against the shortest {shortest:.1} ({:.4}x)",
        length / shortest
    );
    eprintln!(
        "1024x1024: {} + {} sweep pairs; path {length:.1}, shortest {shortest:.1} ({:.4}x)",
        settle.linear_sweeps,
        settle.sweeps,
        length / shortest
    );
}
