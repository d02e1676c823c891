//! The paper's Fig. 5 at robot scale: on a corridor map SIZE wide and SIZE / 4 high
//! (no other obstacles), a wall SIZE / 8 long slides down across the corridor a cell a
//! step while a robot follows the plan from one end to the other, replanning every step;
//! each step's field is settled warm from the last one (what the planner node does when
//! `map_updates` move an obstacle) and, for comparison, cold, in the same run. Prints
//! the mean time of each and their ratio, and checks the two agree on every move:
//! `cargo run --release -p rc_suite_tests --bin sliding_wall -- [SIZE] [STEPS]`
//! (256 and 30 by default).

use std::time::{Duration, Instant};

use rc_lattice::Cell;
use rc_maps::GoalField;
use rc_maps::GridMap;
use rc_shunting::{Corners, PlannerKind, ShuntingParams};

/// A wall sliding across a corridor, replanned warm and cold every step.
#[derive(clap::Parser)]
#[command(name = "sliding_wall")]
struct Cli {
    /// The corridor's length (its height is a quarter of it).
    #[arg(default_value_t = 256)]
    size: u16,
    /// Steps of the robot (and the wall).
    #[arg(default_value_t = 30)]
    steps: u64,
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let Cli { size, steps } = clap::Parser::parse();
    if size < 32 {
        return Err("SIZE must be at least 32".into());
    }
    let (w, h, wall) = (size, size / 4, size / 8);
    let goal = Cell::new(w - 4, h / 2);
    let map_at = |step: u16, robot: Cell| {
        let mut map = GridMap {
            width: w,
            height: h,
            blocked: vec![false; w as usize * h as usize],
        };
        for k in 0..wall {
            let y = (step + k) % (h + wall);
            let c = Cell::new(w / 2, y.saturating_sub(wall));
            if y >= wall && c != robot {
                map.blocked[c.y as usize * w as usize + c.x as usize] = true;
            }
        }
        map
    };
    let p = ShuntingParams::default();
    // Cold settles as the planner node makes them, on every core.
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let settle = |map: &GridMap| {
        GoalField::settle(
            PlannerKind::Shunting,
            map,
            goal,
            &p,
            Corners::Avoid,
            threads,
        )
    };
    let mut robot = Cell::new(3, h / 2);
    let mut map = map_at(0, robot);
    let mut field = settle(&map)?;
    let (mut warm_time, mut cold_time) = (Duration::ZERO, Duration::ZERO);
    for step in 1..=steps {
        robot = field.next_cell(robot);
        map = map_at(step as u16, robot);
        let t = Instant::now();
        field = field
            .resettle(&map, &[], goal, &p, Corners::Avoid)
            .ok_or("no warm form")??;
        warm_time += t.elapsed();
        let t = Instant::now();
        let cold = settle(&map)?;
        cold_time += t.elapsed();
        if cold.next_cell(robot) != field.next_cell(robot) {
            return Err(format!("step {step}: warm and cold disagree at {robot}").into());
        }
    }
    let (warm, cold) = (warm_time / steps as u32, cold_time / steps as u32);
    println!(
        "{w} x {h} corridor, a wall of {wall} sliding, {steps} steps: warm re-settle {warm:.1?} a step, cold {cold:.1?}: {:.2}x; every move the same; the robot at {robot}",
        cold.as_secs_f64() / warm.as_secs_f64()
    );
    Ok(())
}
