//! Plans on a Moving AI map with the shunting field and with the wavefront, and compares
//! each path with the map's own optimum: `cargo run --release -p rc_maps --example
//! plan_on_a_map [FILE.map]` (a random 64 x 64 map when no file is given).
use rand::SeedableRng;
use rc_maps::{GridMap, generate_scenarios, plan};
use rc_shunting::{Corners, PlannerKind, ShuntingParams};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
    let map = match std::env::args().nth(1) {
        Some(file) => GridMap::parse(&std::fs::read_to_string(file)?)?,
        None => GridMap::random(64, 64, 0.1, &mut rng),
    };
    // Scenarios as the Moving AI benchmark makes them: no step past an obstacle's corner,
    // and the exact optimal length of each.
    for s in generate_scenarios(&map, "map", Corners::Avoid, 3, &mut rng) {
        for kind in [PlannerKind::Shunting, PlannerKind::Wavefront] {
            let limit = 4 * (map.width as usize + map.height as usize);
            let path = plan(
                kind,
                &map,
                (s.start, s.goal),
                &ShuntingParams::default(),
                Corners::Avoid,
                limit,
            )?;
            println!(
                "{:?} -> {:?} {kind:?}: reached {}, {} cells, length {:.1} ({:.3} of the optimum)",
                s.start,
                s.goal,
                path.reached,
                path.path.len(),
                path.length,
                path.length / s.optimal
            );
        }
    }
    Ok(())
}
