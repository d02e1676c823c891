//! Times the log-space settle on random maps of growing size:
//! `cargo run --release -p rc-planner --example large_settle -- [SIZE...]`.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rc_planner::{LogField, ShuntingParams};

fn main() {
    let sizes: Vec<u16> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    for size in if sizes.is_empty() {
        vec![128, 256, 512]
    } else {
        sizes
    } {
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let n = size as usize * size as usize;
        let mut signs: Vec<i8> = (0..n)
            .map(|_| if rng.random_bool(0.1) { -1 } else { 0 })
            .collect();
        signs[0] = 1;
        signs[n - 1] = 0;
        let t = std::time::Instant::now();
        let (_, s) = LogField::settle(&ShuntingParams::default(), size, size, &signs).unwrap();
        println!("{size}x{size}: {:?}, {s:?}", t.elapsed());
    }
}
