//! `planner`: the planners on general grids, without ROS.
//!
//! - `planner generate --kind random|maze|rooms|rc --size N --out PREFIX`: a Moving AI
//!   `.map` and `.map.scen` with exact optimal lengths.
//! - `planner bench --map F.map --scen F.scen [--planner shunting|wavefront] [--json OUT]`:
//!   plans every scenario and reports the success rate, path length against the
//!   scenario's optimal length, and time per plan.

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Context, Result, bail};
use clap::{Parser, Subcommand, ValueEnum};
use rand::SeedableRng;
use rc_planner::PlannerKind;
use rc_planner::ShuntingParams;
use rc_planner::movingai::{GridMap, generate_scenarios, parse_scenarios, scenarios_text};
use rc_planner::route::plan;
use rc_world::{Class, Instance, MapConfig, MapKind};
use serde::Serialize;

#[derive(Parser)]
#[command(name = "planner", version)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Clone, Copy, ValueEnum)]
enum Kind {
    /// Random obstacles (`--density`).
    Random,
    /// A maze of one-cell corridors.
    Maze,
    /// Walled rooms with one door per wall (`--room`).
    Rooms,
    /// An RC map-1 instance (20 x 20; water and traps blocked, the bridge open); the
    /// scenarios start anywhere and end at the resource.
    Rc,
}

#[derive(Clone, Copy, ValueEnum)]
enum Planner {
    Shunting,
    Wavefront,
}

#[derive(Subcommand)]
enum Command {
    /// Write a map and scenarios (`PREFIX.map`, `PREFIX.map.scen`).
    Generate {
        #[arg(long, value_enum)]
        kind: Kind,
        /// Cells a side (not for `rc`).
        #[arg(long, default_value_t = 256)]
        size: u16,
        #[arg(long, default_value_t = 0.1)]
        density: f64,
        #[arg(long, default_value_t = 8)]
        room: u16,
        #[arg(long, default_value_t = 20)]
        scenarios: usize,
        #[arg(long, default_value_t = 1)]
        seed: u64,
        #[arg(long)]
        out: PathBuf,
    },
    /// Plan every scenario of a `.scen` file on its `.map`.
    Bench {
        #[arg(long)]
        map: PathBuf,
        #[arg(long)]
        scen: PathBuf,
        #[arg(long, value_enum, default_value_t = Planner::Shunting)]
        planner: Planner,
        /// Write the per-scenario results and the summary as JSON here.
        #[arg(long)]
        json: Option<PathBuf>,
    },
}

#[derive(Serialize)]
struct Row {
    start: [u16; 2],
    goal: [u16; 2],
    optimal: f64,
    reached: bool,
    length: f64,
    seconds: f64,
}

#[derive(Serialize)]
struct Summary {
    planner: PlannerKind,
    map: String,
    width: u16,
    height: u16,
    scenarios: usize,
    reached: usize,
    mean_ratio: Option<f64>,
    worst_ratio: Option<f64>,
    mean_seconds: f64,
}

fn main() -> Result<()> {
    match Cli::parse().command {
        Command::Generate {
            kind,
            size,
            density,
            room,
            scenarios,
            seed,
            out,
        } => {
            if !(0.0..1.0).contains(&density) {
                bail!("--density {density} must be at least 0 and below 1");
            }
            let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
            let map = match kind {
                Kind::Random => GridMap::random(size, size, density, &mut rng),
                Kind::Maze => GridMap::maze(size, size, &mut rng),
                Kind::Rooms => GridMap::rooms(size, size, room, &mut rng),
                Kind::Rc => {
                    let i = Instance::generate(MapKind::Bridged, &MapConfig::default(), &mut rng)?;
                    GridMap {
                        width: i.grid.width(),
                        height: i.grid.height(),
                        blocked: i
                            .grid
                            .cells()
                            .iter()
                            .map(|&c| c == Class::Water || c == Class::Trap)
                            .collect(),
                    }
                }
            };
            let name = out
                .file_name()
                .and_then(|n| n.to_str())
                .context("--out needs a file name")?
                .to_string()
                + ".map";
            let mut sc = generate_scenarios(&map, &name, scenarios, &mut rng);
            if let Kind::Rc = kind {
                // Every scenario ends at the resource.
                let mut r2 = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
                let i = Instance::generate(MapKind::Bridged, &MapConfig::default(), &mut r2)?;
                let dist = rc_planner::bfs::octile_distances(
                    map.width,
                    map.height,
                    &map.blocked,
                    i.resource,
                );
                sc.retain(|s| s.start != i.resource);
                for s in &mut sc {
                    s.goal = i.resource;
                    s.optimal = dist[s.start.y as usize * map.width as usize + s.start.x as usize];
                }
                sc.retain(|s| s.optimal.is_finite());
            }
            let map_path = out.with_file_name(&name);
            std::fs::write(&map_path, map.to_text())
                .with_context(|| format!("writing {}", map_path.display()))?;
            let scen_path = out.with_file_name(format!("{name}.scen"));
            std::fs::write(&scen_path, scenarios_text(&map, &sc))
                .with_context(|| format!("writing {}", scen_path.display()))?;
            println!(
                "wrote {} ({}x{}) and {} ({} scenarios)",
                map_path.display(),
                map.width,
                map.height,
                scen_path.display(),
                sc.len()
            );
        }
        Command::Bench {
            map,
            scen,
            planner,
            json,
        } => {
            let text = std::fs::read_to_string(&map)
                .with_context(|| format!("reading {}", map.display()))?;
            let grid =
                GridMap::parse(&text).with_context(|| format!("parsing {}", map.display()))?;
            let text = std::fs::read_to_string(&scen)
                .with_context(|| format!("reading {}", scen.display()))?;
            let scenarios =
                parse_scenarios(&text).with_context(|| format!("parsing {}", scen.display()))?;
            let kind = match planner {
                Planner::Shunting => PlannerKind::Shunting,
                Planner::Wavefront => PlannerKind::Wavefront,
            };
            let params = ShuntingParams::default();
            let mut rows = Vec::new();
            for (k, s) in scenarios.iter().enumerate() {
                for c in [s.start, s.goal] {
                    if c.x >= grid.width || c.y >= grid.height || grid.is_blocked(c) {
                        bail!(
                            "scenario {}: cell ({}, {}) is outside the map or blocked",
                            k + 1,
                            c.x,
                            c.y
                        );
                    }
                }
                let limit = (4.0 * s.optimal) as usize + 100;
                let t = Instant::now();
                let p = plan(kind, &grid, s.start, s.goal, &params, limit)?;
                let seconds = t.elapsed().as_secs_f64();
                eprintln!(
                    "scenario {}/{}: {} {:.1} (optimal {:.1}) in {:.3} s",
                    k + 1,
                    scenarios.len(),
                    if p.reached {
                        "reached,"
                    } else {
                        "failed after"
                    },
                    p.length,
                    s.optimal,
                    seconds
                );
                rows.push(Row {
                    start: [s.start.x, s.start.y],
                    goal: [s.goal.x, s.goal.y],
                    optimal: s.optimal,
                    reached: p.reached,
                    length: p.length,
                    seconds,
                });
            }
            let ratios: Vec<f64> = rows
                .iter()
                .filter(|r| r.reached && r.optimal > 0.0)
                .map(|r| r.length / r.optimal)
                .collect();
            let summary = Summary {
                planner: kind,
                map: map.display().to_string(),
                width: grid.width,
                height: grid.height,
                scenarios: rows.len(),
                reached: rows.iter().filter(|r| r.reached).count(),
                mean_ratio: (!ratios.is_empty())
                    .then(|| ratios.iter().sum::<f64>() / ratios.len() as f64),
                worst_ratio: ratios.iter().copied().reduce(f64::max),
                mean_seconds: rows.iter().map(|r| r.seconds).sum::<f64>()
                    / rows.len().max(1) as f64,
            };
            println!(
                "{:?} on {} ({}x{}): reached {} of {}; length / optimal mean {} worst {}; {:.4} s per plan",
                kind,
                summary.map,
                summary.width,
                summary.height,
                summary.reached,
                summary.scenarios,
                summary.mean_ratio.map_or("-".into(), |v| format!("{v:.4}")),
                summary
                    .worst_ratio
                    .map_or("-".into(), |v| format!("{v:.4}")),
                summary.mean_seconds
            );
            if let Some(path) = json {
                let text = serde_json::to_string_pretty(
                    &serde_json::json!({ "summary": summary, "scenarios": rows }),
                )?;
                std::fs::write(&path, text + "\n")
                    .with_context(|| format!("writing {}", path.display()))?;
            }
        }
    }
    Ok(())
}
