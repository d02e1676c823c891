//! `planner clearance`: how far paths keep from the walls on an inflated costmap. Each
//! cell of a Moving AI map becomes `--scale` x `--scale` costmap cells of `--resolution`
//! m, its obstacles are inflated as nav2's costmaps inflate them
//! ([`rc_maps::inflation`]), and every scenario is planned by both planners on the
//! costmap read as costs (`grid.costmap`) and read as obstacles only (the same lethal
//! and inscribed cells, the rest free), as the planner node reads it.

use std::path::PathBuf;

use anyhow::{Context, Result};
use rc_lattice::Cell;
use rc_maps::inflation::{Inflation, inflate, path_clearance};
use rc_maps::{GridMap, MapFrame, OccupancyRules, parse_scenarios};
use rc_msgs::standard::builtin_interfaces::Time;
use rc_msgs::standard::nav_msgs::{MapMetaData, OccupancyGrid};
use rc_shunting::{PlannerKind, ShuntingParams};
use serde::Serialize;

/// The options of `planner clearance`.
#[derive(clap::Args)]
pub struct Args {
    #[arg(long)]
    map: PathBuf,
    #[arg(long)]
    scen: PathBuf,
    /// Costmap cells a side for each map cell.
    #[arg(long, default_value_t = 12)]
    scale: u16,
    /// Metres per costmap cell.
    #[arg(long, default_value_t = 0.05)]
    resolution: f64,
    /// The robot's inscribed radius (m).
    #[arg(long, default_value_t = 0.22)]
    inscribed_radius: f64,
    /// nav2's inflation_radius (m).
    #[arg(long, default_value_t = 0.55)]
    inflation_radius: f64,
    /// nav2's cost_scaling_factor (per m).
    #[arg(long, default_value_t = 10.0)]
    cost_scaling_factor: f64,
    /// Plan at most this many scenarios (the first ones). The worst scenario's ratio of
    /// mean costs counts those whose wavefront path has a mean cost of 1 or more.
    #[arg(long)]
    scenarios: Option<usize>,
    /// Threads for each cold settle (0: one per core).
    #[arg(long, default_value_t = 0)]
    threads: u16,
    /// Write every plan's figures and the summary as JSON here.
    #[arg(long)]
    json: Option<PathBuf>,
}

/// One plan's figures.
#[derive(Serialize, Clone, Copy)]
struct Figures {
    reached: bool,
    /// The least distance (m) from a cell of the path to a lethal cell.
    clearance: f64,
    /// The mean costmap value (0-98) of the path's cells.
    mean_cost: f64,
    /// In metres.
    length: f64,
    /// The plan's time (settle and climb), seconds.
    seconds: f64,
}

/// One scenario's four plans: the shunting field and the wavefront, each on the costmap
/// read as costs and as obstacles only.
#[derive(Serialize)]
struct Row {
    scenario: usize,
    shunting_costs: Figures,
    wavefront_costs: Figures,
    shunting_binary: Figures,
    wavefront_binary: Figures,
}

/// A map's cells each made `k` x `k`.
fn scaled(map: &GridMap, k: u16) -> Result<GridMap> {
    let (w, h) = (map.width as u32 * k as u32, map.height as u32 * k as u32);
    anyhow::ensure!(
        w <= u16::MAX as u32 && h <= u16::MAX as u32,
        "--scale {k} makes the map {w} x {h}: at most 65535 a side"
    );
    let k = k as usize;
    let blocked = (0..h as usize)
        .flat_map(|y| (0..w as usize).map(move |x| (x, y)))
        .map(|(x, y)| map.blocked[(y / k) * map.width as usize + x / k])
        .collect();
    Ok(GridMap {
        width: w as u16,
        height: h as u16,
        blocked,
    })
}

pub fn run(a: Args) -> Result<()> {
    let text =
        std::fs::read_to_string(&a.map).with_context(|| format!("reading {}", a.map.display()))?;
    let map = GridMap::parse(&text).with_context(|| format!("parsing {}", a.map.display()))?;
    let text = std::fs::read_to_string(&a.scen)
        .with_context(|| format!("reading {}", a.scen.display()))?;
    let scenarios =
        parse_scenarios(&text).with_context(|| format!("parsing {}", a.scen.display()))?;
    anyhow::ensure!(a.scale >= 1, "--scale must be at least 1");
    let inflation = Inflation {
        resolution: a.resolution,
        inscribed_radius: a.inscribed_radius,
        inflation_radius: a.inflation_radius,
        cost_scaling_factor: a.cost_scaling_factor,
    };
    let big = scaled(&map, a.scale)?;
    let msg = OccupancyGrid {
        info: MapMetaData {
            resolution: a.resolution as f32,
            width: big.width as u32,
            height: big.height as u32,
            ..Default::default()
        },
        data: inflate(&big, &inflation),
        ..Default::default()
    };
    let base = OccupancyRules {
        threads: a.threads,
        ..OccupancyRules::default()
    };
    let costs = MapFrame::from_msg(
        &msg,
        &OccupancyRules {
            costmap: true,
            ..base
        },
    )?;
    let binary = MapFrame::from_msg(
        &msg,
        &OccupancyRules {
            occupied: rc_maps::INSCRIBED,
            ..base
        },
    )?;
    let params = ShuntingParams::default();
    let (k, reach) = (a.scale, 2.0 * a.inflation_radius);
    let centre = |c: Cell| Cell::new(c.x * k + k / 2, c.y * k + k / 2);
    let mut rows = Vec::new();
    let mut skipped = 0;
    let count = a.scenarios.unwrap_or(scenarios.len()).min(scenarios.len());
    for (n, s) in scenarios.iter().take(count).enumerate() {
        let (from, to) = (centre(s.start), centre(s.goal));
        if binary.grid.is_blocked(from) || binary.grid.is_blocked(to) {
            skipped += 1;
            continue;
        }
        let (start, goal) = (costs.pose_of(from), costs.pose_of(to));
        let plan = |frame: &MapFrame, kind| -> Figures {
            let t = std::time::Instant::now();
            let planned = frame.plan(kind, &params, &start, &goal, Time::default());
            let seconds = t.elapsed().as_secs_f64();
            match planned {
                Ok((_, p)) => {
                    let (clearance, mean_cost) =
                        path_clearance(&msg.data, big.width, a.resolution, reach, &p.cells);
                    Figures {
                        reached: true,
                        clearance,
                        mean_cost,
                        length: p.length,
                        seconds,
                    }
                }
                Err(_) => Figures {
                    reached: false,
                    clearance: f64::NAN,
                    mean_cost: f64::NAN,
                    length: f64::NAN,
                    seconds,
                },
            }
        };
        let row = Row {
            scenario: n + 1,
            shunting_costs: plan(&costs, PlannerKind::Shunting),
            wavefront_costs: plan(&costs, PlannerKind::Wavefront),
            shunting_binary: plan(&binary, PlannerKind::Shunting),
            wavefront_binary: plan(&binary, PlannerKind::Wavefront),
        };
        eprintln!(
            "scenario {}: mean cost {:.2} (wavefront {:.2}; read as obstacles {:.2}, {:.2})",
            n + 1,
            row.shunting_costs.mean_cost,
            row.wavefront_costs.mean_cost,
            row.shunting_binary.mean_cost,
            row.wavefront_binary.mean_cost
        );
        rows.push(row);
    }
    let both: Vec<&Row> = rows
        .iter()
        .filter(|r| r.shunting_costs.reached && r.wavefront_costs.reached)
        .collect();
    let mean = |f: &dyn Fn(&Row) -> f64| {
        (!both.is_empty()).then(|| both.iter().map(|r| f(r)).sum::<f64>() / both.len() as f64)
    };
    // Per scenario where the wavefront's path has a mean cost of 1 or more (nearer 0 a
    // ratio says nothing).
    let ratios: Vec<f64> = both
        .iter()
        .filter(|r| r.wavefront_costs.mean_cost >= 1.0)
        .map(|r| r.shunting_costs.mean_cost / r.wavefront_costs.mean_cost)
        .collect();
    let summary = serde_json::json!({
        "map": a.map.display().to_string(),
        "costmap": [big.width, big.height],
        "resolution": a.resolution,
        "inscribed_radius": a.inscribed_radius,
        "inflation_radius": a.inflation_radius,
        "cost_scaling_factor": a.cost_scaling_factor,
        "scenarios": count,
        "skipped_start_or_goal_blocked": skipped,
        "planned_by_both": both.len(),
        "shunting_least_clearance": both.iter().map(|r| r.shunting_costs.clearance).reduce(f64::min),
        "mean_cost": {
            "shunting_costs": mean(&|r| r.shunting_costs.mean_cost),
            "wavefront_costs": mean(&|r| r.wavefront_costs.mean_cost),
            "shunting_binary": mean(&|r| r.shunting_binary.mean_cost),
            "wavefront_binary": mean(&|r| r.wavefront_binary.mean_cost),
        },
        "shunting_over_wavefront_mean_cost": {
            "of_means": mean(&|r| r.shunting_costs.mean_cost)
                .zip(mean(&|r| r.wavefront_costs.mean_cost))
                .map(|(s, w)| s / w),
            "worst": ratios.iter().copied().reduce(f64::max),
        },
        "seconds_per_plan": {
            "shunting_costs": mean(&|r| r.shunting_costs.seconds),
            "wavefront_costs": mean(&|r| r.wavefront_costs.seconds),
            "shunting_binary": mean(&|r| r.shunting_binary.seconds),
            "wavefront_binary": mean(&|r| r.wavefront_binary.seconds),
        },
        "length_m": {
            "shunting_costs": mean(&|r| r.shunting_costs.length),
            "wavefront_costs": mean(&|r| r.wavefront_costs.length),
            "shunting_binary": mean(&|r| r.shunting_binary.length),
            "wavefront_binary": mean(&|r| r.wavefront_binary.length),
        },
    });
    let f = |v: &serde_json::Value| v.as_f64().map_or("-".into(), |v| format!("{v:.3}"));
    println!(
        "{} as a {} x {} costmap: {} of {} scenarios planned by both (start or goal blocked: {skipped}); \
         mean cost shunting {} wavefront {} (read as obstacles: {} and {}); shunting / wavefront {} \
         (worst scenario {}); least clearance of a shunting path {} m (inscribed radius {} m); \
         mean length shunting {} m, wavefront {} m; seconds a plan: shunting {} (read as \
         obstacles {}), wavefront {}",
        summary["map"].as_str().unwrap_or(""),
        big.width,
        big.height,
        both.len(),
        count,
        f(&summary["mean_cost"]["shunting_costs"]),
        f(&summary["mean_cost"]["wavefront_costs"]),
        f(&summary["mean_cost"]["shunting_binary"]),
        f(&summary["mean_cost"]["wavefront_binary"]),
        f(&summary["shunting_over_wavefront_mean_cost"]["of_means"]),
        f(&summary["shunting_over_wavefront_mean_cost"]["worst"]),
        f(&summary["shunting_least_clearance"]),
        a.inscribed_radius,
        f(&summary["length_m"]["shunting_costs"]),
        f(&summary["length_m"]["wavefront_costs"]),
        f(&summary["seconds_per_plan"]["shunting_costs"]),
        f(&summary["seconds_per_plan"]["shunting_binary"]),
        f(&summary["seconds_per_plan"]["wavefront_costs"]),
    );
    if let Some(path) = a.json {
        super::write_results(&path, &summary, &rows)?;
    }
    Ok(())
}
