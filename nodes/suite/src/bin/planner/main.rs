//! `planner`: the planners on general grids, without ROS.
//!
//! - `planner generate --kind random|maze|rooms|rc --size N --out PREFIX [--cut-corners]`:
//!   a Moving AI `.map` and `.map.scen` with exact optimal lengths.
//! - `planner bench --map F.map --scen F.scen [--planner shunting|wavefront] [--starts N]
//!   [--cut-corners] [--json OUT]`: plans every scenario and reports the success rate, path length
//!   against the scenario's optimal length, and time per plan: cold (the field settled
//!   for the goal), and for N more starts on the field kept for the same goal (what the
//!   planner node does when only the start moved); with `--changed-map`, also a replan
//!   after a 10 x 10 block appears on each path (warm for the shunting field).
//! - `planner clearance --map F.map --scen F.scen [--scale K] [--json OUT]`: the map
//!   inflated as nav2's costmaps are, each scenario planned on it read as costs and as
//!   obstacles only: how far the paths keep from the walls ([`clearance`]).

mod clearance;

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Context, Result, bail};
use clap::{Parser, Subcommand, ValueEnum};
use rand::SeedableRng;
use rc_core::Class;
use rc_maps::GoalField;
use rc_maps::OccupancyRules;
use rc_maps::{GridMap, generate_scenarios, parse_scenarios, scenarios_text};
use rc_maps::{ROUTE_RADIUS, route_optimum, tighten};
use rc_shunting::ShuntingParams;
use rc_shunting::{Corners, PlannerKind};
use rc_world::{Instance, MapConfig, MapKind};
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
        /// Optimal lengths with the animat's moves, corners cut (the default is the
        /// Moving AI rule: a diagonal step only where both cells beside it are free).
        #[arg(long)]
        cut_corners: bool,
    },
    /// Plan every scenario of a `.scen` file on its `.map`.
    Bench {
        #[arg(long)]
        map: PathBuf,
        #[arg(long)]
        scen: PathBuf,
        #[arg(long, value_enum, default_value_t = Planner::Shunting)]
        planner: Planner,
        /// After each cold plan, plan to the same goal from this many more starts (the
        /// next scenarios' starts) on the kept field.
        #[arg(long, default_value_t = 5)]
        starts: usize,
        /// After each cold plan, put a 10 x 10 block of obstacles on the middle of its
        /// path and replan: warm from the kept field where the planner has a warm form
        /// (the shunting field), cold otherwise.
        #[arg(long)]
        changed_map: bool,
        /// Write the per-scenario results and the summary as JSON here.
        #[arg(long)]
        json: Option<PathBuf>,
        /// Plan with the animat's moves, corners cut (the default is the Moving AI rule,
        /// which the `.scen` optimal lengths follow: compare like with like).
        #[arg(long)]
        cut_corners: bool,
        /// Threads for each cold settle (0: one per core, as the planner node's
        /// `grid.threads`); the fields are the same for any number.
        #[arg(long, default_value_t = 0)]
        threads: u16,
    },
    /// Plan every scenario on the map inflated as nav2's costmaps are, read as costs and
    /// as obstacles only: clearance and cost along each path.
    Clearance(clearance::Args),
}

#[derive(Serialize)]
struct Row {
    start: [u16; 2],
    goal: [u16; 2],
    optimal: f64,
    reached: bool,
    length: f64,
    /// The path as the planner node's `grid.shortcut` makes it: pulled taut within its
    /// route and straightened within line of sight (`rc_maps::tighten`).
    shortcut_length: f64,
    /// The shortest path within two cells of the planned one (`route_optimum`): what
    /// its route allows.
    route_length: Option<f64>,
    /// The cold plan: settle and climb.
    seconds: f64,
    /// Plans from other starts to the same goal on the kept field: how many reached
    /// the goal, and the mean time of one.
    kept_plans: usize,
    kept_reached: usize,
    kept_mean_seconds: Option<f64>,
    /// With `--changed-map`: the replan after the block appeared, whether it settled
    /// warm, and whether it reached the goal.
    changed: Option<Changed>,
}

#[derive(Serialize)]
struct Changed {
    seconds: f64,
    warm: bool,
    reached: bool,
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
    /// The same with each path as `grid.shortcut` makes it (`rc_maps::tighten`).
    shortcut_mean_ratio: Option<f64>,
    shortcut_worst_ratio: Option<f64>,
    /// The shortest paths within two cells of the planned ones over the optimum: the
    /// route's part of the excess.
    route_mean_ratio: Option<f64>,
    route_worst_ratio: Option<f64>,
    mean_seconds: f64,
    /// Over every plan on a kept field.
    kept_mean_seconds: Option<f64>,
    kept_worst_seconds: Option<f64>,
    /// Over every replan after a block appeared (`--changed-map`).
    changed_mean_seconds: Option<f64>,
}

fn corners_of(cut_corners: bool) -> Corners {
    if cut_corners {
        Corners::Cut
    } else {
        Corners::Avoid
    }
}

fn main() -> Result<()> {
    match Cli::parse().command {
        Command::Clearance(args) => clearance::run(args)?,
        Command::Generate {
            kind,
            size,
            density,
            room,
            scenarios,
            seed,
            out,
            cut_corners,
        } => {
            let corners = corners_of(cut_corners);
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
            let mut sc = generate_scenarios(&map, &name, corners, scenarios, &mut rng);
            if let Kind::Rc = kind {
                // Every scenario ends at the resource.
                let mut r2 = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
                let i = Instance::generate(MapKind::Bridged, &MapConfig::default(), &mut r2)?;
                let dist = rc_shunting::octile_distances_from(
                    map.width,
                    map.height,
                    &map.blocked,
                    corners,
                    [i.resource],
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
            starts,
            changed_map,
            json,
            cut_corners,
            threads,
        } => {
            let threads = OccupancyRules {
                threads,
                ..OccupancyRules::default()
            }
            .settle_threads();
            let corners = corners_of(cut_corners);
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
            let mut all_kept = Vec::new();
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
                let field = GoalField::settle(kind, &grid, s.goal, &params, corners, threads)?;
                let p = field.follow(s.start, s.goal, limit);
                let seconds = t.elapsed().as_secs_f64();
                // Other starts, same goal: the kept field, climbed again.
                let mut kept = Vec::new();
                for other in scenarios
                    .iter()
                    .cycle()
                    .skip(k + 1)
                    .take(starts.min(scenarios.len() - 1))
                {
                    let t = Instant::now();
                    let q = field.follow(other.start, s.goal, grid.blocked.len());
                    kept.push((q.reached, t.elapsed().as_secs_f64()));
                    all_kept.push(t.elapsed().as_secs_f64());
                }
                let kept_mean_seconds = (!kept.is_empty())
                    .then(|| kept.iter().map(|k| k.1).sum::<f64>() / kept.len() as f64);
                let changed = if changed_map && p.reached {
                    let mid = p.path[p.path.len() / 2];
                    let mut blocked = grid.clone();
                    let (x0, y0) = (mid.x.saturating_sub(5), mid.y.saturating_sub(5));
                    for y in y0..(y0 + 10).min(grid.height) {
                        for x in x0..(x0 + 10).min(grid.width) {
                            blocked.blocked[y as usize * grid.width as usize + x as usize] = true;
                        }
                    }
                    for c in [s.start, s.goal] {
                        blocked.blocked[c.y as usize * grid.width as usize + c.x as usize] = false;
                    }
                    let t = Instant::now();
                    let (field, warm) =
                        match field.resettle(&blocked, &[], s.goal, &params, corners) {
                            Some(f) => (f?, true),
                            None => (
                                GoalField::settle(
                                    kind, &blocked, s.goal, &params, corners, threads,
                                )?,
                                false,
                            ),
                        };
                    let q = field.follow(s.start, s.goal, blocked.blocked.len());
                    Some(Changed {
                        seconds: t.elapsed().as_secs_f64(),
                        warm,
                        reached: q.reached,
                    })
                } else {
                    None
                };
                eprintln!(
                    "scenario {}/{}: {} {:.1} (optimal {:.1}) in {:.3} s{}{}",
                    k + 1,
                    scenarios.len(),
                    if p.reached {
                        "reached,"
                    } else {
                        "failed after"
                    },
                    p.length,
                    s.optimal,
                    seconds,
                    kept_mean_seconds.map_or(String::new(), |m| format!(
                        "; {} more starts on the kept field: {:.3} ms each",
                        kept.len(),
                        m * 1e3
                    )),
                    changed.as_ref().map_or(String::new(), |c| format!(
                        "; a block on the path: replanned {} in {:.3} s",
                        if c.warm { "warm" } else { "cold" },
                        c.seconds
                    ))
                );
                rows.push(Row {
                    start: [s.start.x, s.start.y],
                    goal: [s.goal.x, s.goal.y],
                    optimal: s.optimal,
                    reached: p.reached,
                    length: p.length,
                    shortcut_length: tighten(&p, &grid, corners).length,
                    route_length: p
                        .reached
                        .then(|| route_optimum(&grid, &p.path, ROUTE_RADIUS, corners))
                        .flatten(),
                    seconds,
                    kept_plans: kept.len(),
                    kept_reached: kept.iter().filter(|k| k.0).count(),
                    kept_mean_seconds,
                    changed,
                });
            }
            let ratios_of = |length: fn(&Row) -> f64| -> Vec<f64> {
                rows.iter()
                    .filter(|r| r.reached && r.optimal > 0.0)
                    .map(|r| length(r) / r.optimal)
                    .collect()
            };
            let mean = |v: &[f64]| (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64);
            let (ratios, shortcut_ratios, route_ratios) = (
                ratios_of(|r| r.length),
                ratios_of(|r| r.shortcut_length),
                ratios_of(|r| r.route_length.unwrap_or(f64::NAN)),
            );
            let summary = Summary {
                planner: kind,
                map: map.display().to_string(),
                width: grid.width,
                height: grid.height,
                scenarios: rows.len(),
                reached: rows.iter().filter(|r| r.reached).count(),
                mean_ratio: mean(&ratios),
                worst_ratio: ratios.iter().copied().reduce(f64::max),
                shortcut_mean_ratio: mean(&shortcut_ratios),
                shortcut_worst_ratio: shortcut_ratios.iter().copied().reduce(f64::max),
                route_mean_ratio: mean(&route_ratios),
                route_worst_ratio: route_ratios.iter().copied().reduce(f64::max),
                mean_seconds: rows.iter().map(|r| r.seconds).sum::<f64>()
                    / rows.len().max(1) as f64,
                kept_mean_seconds: (!all_kept.is_empty())
                    .then(|| all_kept.iter().sum::<f64>() / all_kept.len() as f64),
                kept_worst_seconds: all_kept.iter().copied().reduce(f64::max),
                changed_mean_seconds: {
                    let c: Vec<f64> = rows
                        .iter()
                        .filter_map(|r| r.changed.as_ref())
                        .map(|c| c.seconds)
                        .collect();
                    (!c.is_empty()).then(|| c.iter().sum::<f64>() / c.len() as f64)
                },
            };
            println!(
                "{:?} on {} ({}x{}): reached {} of {}; length / optimal mean {} worst {} (shortcut, as grid.shortcut makes it: mean {} worst {}; best within {ROUTE_RADIUS} cells of the path: mean {} worst {}); {:.4} s per cold plan; {} per plan on a kept field (worst {}){}",
                kind,
                summary.map,
                summary.width,
                summary.height,
                summary.reached,
                summary.scenarios,
                ratio(summary.mean_ratio),
                ratio(summary.worst_ratio),
                ratio(summary.shortcut_mean_ratio),
                ratio(summary.shortcut_worst_ratio),
                ratio(summary.route_mean_ratio),
                ratio(summary.route_worst_ratio),
                summary.mean_seconds,
                summary
                    .kept_mean_seconds
                    .map_or("-".into(), |v| format!("{:.3} ms", v * 1e3)),
                summary
                    .kept_worst_seconds
                    .map_or("-".into(), |v| format!("{:.3} ms", v * 1e3)),
                summary
                    .changed_mean_seconds
                    .map_or(String::new(), |v| format!(
                        "; {v:.4} s per replan after a block appeared on the path"
                    )),
            );
            if let Some(path) = json {
                write_results(&path, &summary, &rows)?;
            }
        }
    }
    Ok(())
}

/// A length ratio as the summary lines print it (`-` for none).
fn ratio(v: Option<f64>) -> String {
    v.map_or("-".into(), |v| format!("{v:.4}"))
}

/// A run's results as `--json` writes them: its summary and one row per scenario.
fn write_results(
    path: &std::path::Path,
    summary: &impl Serialize,
    rows: &impl Serialize,
) -> Result<()> {
    let text = serde_json::to_string_pretty(
        &serde_json::json!({ "summary": summary, "scenarios": rows }),
    )?;
    std::fs::write(path, text + "\n").with_context(|| format!("writing {}", path.display()))
}
