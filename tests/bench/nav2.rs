//! The planner as a nav2 user drives it, timed: an rclpy client on Fast DDS
//! (`tests/interop/rclpy_nav2_bench.py`) serves a random map (10% obstacles, seed 1),
//! asks nav2's `ComputePathToPose` for a path from one corner to the far one (a cold
//! settle), from another start to the same goal (the kept field), then after a 10 x 10
//! block of obstacles appears on the middle of the path and after it moves by 5 cells
//! (costmap updates on `map_updates`: warm re-settles), and finally to a goal one cell
//! away on the changed map (a cold settle of the same map, in the same run). Beside them,
//! a BFS distance map of the same map timed in this process. Prints each request's time
//! at the client and the planner's own account from its log.
//!
//! `cargo run --release -p rc_suite_tests --bin nav2_bench -- [SIZE]` (1024 by default),
//! after `cargo build --release --workspace --bins` and with `RC_PYTHON` and `RC_ROS_MSGS`
//! set as `tests/run.sh` sets them (it builds both); on domain 88 (override with
//! ROS_DOMAIN_ID). Processes it starts are stopped by their id.

use std::time::{Duration, Instant};

use anyhow::{Context as _, Result, bail};
use rand::SeedableRng;
use rc_core::{Class, Grid};
use rc_lattice::Cell;
use rc_maps::GridMap;
use rc_suite_tests::Procs;

const NS: &str = "/nav2_bench";
const RESOLUTION: f64 = 0.05;

/// nav2's ComputePathToPose from rclpy: cold, kept-field and warm plans, timed.
#[derive(clap::Parser)]
struct Cli {
    /// Width and height of the random map, in cells (at least 64).
    #[arg(default_value_t = 1024)]
    size: u16,
}

fn main() -> Result<()> {
    let size = <Cli as clap::Parser>::parse().size;
    if size < 64 {
        bail!("the size must be at least 64");
    }
    let domain = std::env::var("ROS_DOMAIN_ID")
        .ok()
        .and_then(|d| d.parse().ok())
        .unwrap_or(88);
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
    let mut map = GridMap::random(size, size, 0.1, &mut rng);
    let last = size - 1;
    let corner = |x: u16, y: u16| Cell::new(x, y);
    let (start, other, goal, moved) = (
        corner(0, 0),
        corner(size / 10, size / 20),
        corner(last, last),
        corner(last - 1, last),
    );
    for c in [start, other, goal, moved] {
        map.blocked[c.y as usize * size as usize + c.x as usize] = false;
    }
    let bfs = time_bfs(&map, goal)?;
    let centre = |c: Cell| {
        serde_json::json!([
            (c.x as f64 + 0.5) * RESOLUTION,
            (c.y as f64 + 0.5) * RESOLUTION
        ])
    };
    let plan = |label: &str, from: Cell, to: Cell| serde_json::json!({ "label": label, "plan": [centre(from), centre(to)] });
    let request = serde_json::json!({
        "map": {
            "width": size,
            "height": size,
            "resolution": RESOLUTION,
            "data": map.blocked.iter().map(|&b| if b { 100 } else { 0 }).collect::<Vec<i8>>(),
        },
        "steps": [
            plan("cold: corner to corner", start, goal),
            plan("the same goal from another start", other, goal),
            { "label": "a 10 x 10 block appears on the path", "block": [-5, -5], "size": 10, "clear": null },
            plan("replan after the block appeared", other, goal),
            { "label": "the block moves by 5 cells", "block": [0, -5], "size": 10, "clear": [-5, -5] },
            plan("replan after the block moved", other, goal),
            plan("cold: a goal one cell away, the changed map", other, moved),
        ],
    });
    let mut p = Procs::new("nav2-bench", domain);
    let request_path = p.dir.join("request.json");
    let report_path = p.dir.join("report.json");
    std::fs::write(&request_path, request.to_string())?;
    let mut planner = p.command("planner_node");
    planner.args(["--ros-args", "-r", &format!("__ns:={NS}")]);
    p.spawn("planner", planner);
    let mut client = rc_suite_tests::rclpy("rclpy_nav2_bench.py", domain);
    client.arg(NS).arg(&request_path).arg(&report_path);
    eprintln!(
        "{size} x {size}: planning over topics (logs in {})",
        p.dir.display()
    );
    let t = Instant::now();
    p.run_ok("rclpy nav2 bench", client, Duration::from_secs(1800));
    let report: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&report_path)?)?;
    if report["errors"] != serde_json::json!([]) {
        bail!("the client reported {}", report["errors"]);
    }
    let log = p.log("planner");
    let accounts: Vec<&str> = log
        .lines()
        .filter_map(|l| l.split_once("plan: ").map(|(_, rest)| rest))
        .collect();
    println!(
        "{size} x {size} map, 10% obstacles, {RESOLUTION} m cells, over Fast DDS (rclpy) in {:.1} s; a BFS distance map of it in this process: {:.1} ms",
        t.elapsed().as_secs_f64(),
        bfs.as_secs_f64() * 1e3
    );
    let mut plans = accounts.iter();
    for step in report["steps"].as_array().context("steps")? {
        let label = step["label"].as_str().unwrap_or("?");
        let seconds = step["seconds"].as_f64().unwrap_or(f64::NAN);
        if step.get("poses").is_some() {
            println!(
                "  {label}: {:.3} s at the client ({:.0}x the BFS map), code {}, {} poses; the planner: {}",
                seconds,
                seconds / bfs.as_secs_f64(),
                step["error_code"],
                step["poses"],
                plans.next().unwrap_or(&"(no log line)")
            );
        } else {
            println!(
                "  {label}: {:.1} ms to acknowledge, rectangle {}",
                seconds * 1e3,
                step["rect"]
            );
        }
    }
    Ok(())
}

/// A breadth-first distance map of `map` towards `goal`, timed.
fn time_bfs(map: &GridMap, goal: Cell) -> Result<Duration> {
    let cells = map
        .blocked
        .iter()
        .map(|&b| if b { Class::Trap } else { Class::Grass })
        .collect();
    let grid = Grid::from_cells(map.width, map.height, cells)?;
    let t = Instant::now();
    let d = rc_shunting::distances(grid.width(), grid.height(), [goal], |c| {
        grid.get(c) != Class::Trap
    });
    let elapsed = t.elapsed();
    std::hint::black_box(d);
    Ok(elapsed)
}
