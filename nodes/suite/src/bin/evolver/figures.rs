//! The paper's figures, drawn from this implementation's own runs and model (the
//! `figures` subcommand). Plotting is I/O, so it lives in the binary, not the library.

use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use plotters::prelude::*;
use rand::Rng;
use rc_core::ClassIota;
use rc_core::{Class, Grid};
use rc_decision::DecisionTable;
use rc_draw::{Area, CELL, centre, draw_grid, draw_landscape};
use rc_evolver::config::Config;
use rc_evolver::evolution::RunResult;
use rc_evolver::runner::Runner;
use rc_evolver::streams::{Purpose, stream};
use rc_lattice::Cell;
use rc_shunting::Shunting;
use rc_world::{Event, Instance, MapKind};

use crate::cli::FiguresArgs;

const FONT: &str = "sans-serif";

fn to_anyhow<E: std::fmt::Display>(e: E) -> anyhow::Error {
    anyhow::anyhow!("{e}")
}

/// Registers the font used for every label. plotters draws text only with a font it
/// has been given; the default is Debian's DejaVu Sans (package fonts-dejavu-core).
pub fn load_font(path: &Path) -> Result<()> {
    let bytes = std::fs::read(path).with_context(|| {
        format!(
            "reading the font {} (install fonts-dejavu-core, or pass --font with any .ttf file)",
            path.display()
        )
    })?;
    let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
    plotters::style::register_font(FONT, FontStyle::Normal, bytes)
        .map_err(|_| anyhow::anyhow!("{} is not a font plotters can read", path.display()))
}

/// Pixel size of one titled grid panel.
fn panel_size(config: &Config) -> (u32, u32) {
    (
        config.map.width as u32 * CELL,
        config.map.height as u32 * CELL + 28,
    )
}

fn titled<'a>(area: &Area<'a>, title: &str) -> Result<Area<'a>> {
    let (top, rest) = area.split_vertically(28);
    top.draw(&Text::new(
        title.to_string(),
        (4, 6),
        (FONT, 16).into_font(),
    ))
    .map_err(to_anyhow)?;
    Ok(rest)
}

/// The instances the figures show: the first of each map type from seed `seed`'s map
/// stream, the same as that run's first tournament.
fn instances(config: &Config, seed: u64) -> Result<Vec<Instance>> {
    let mut rng = stream(seed, Purpose::Maps);
    let mut out = Vec::new();
    for kind in MapKind::TRAINING {
        out.push(Instance::generate(kind, &config.map, &mut rng)?);
    }
    Ok(out)
}

/// Fig. 3: an instance of each training map.
pub fn fig3(config: &Config, path: &Path) -> Result<()> {
    let maps = instances(config, 1)?;
    let side = panel_size(config);
    let root = BitMapBackend::new(path, (3 * side.0 + 40, side.1)).into_drawing_area();
    root.fill(&WHITE).map_err(to_anyhow)?;
    let panels = root.split_evenly((1, 3));
    let names = [
        "Map 1: bridge in place",
        "Map 2: river 1 wide",
        "Map 3: river 2 wide",
    ];
    for ((panel, i), name) in panels.iter().zip(&maps).zip(names) {
        let inner = titled(panel, name)?;
        draw_grid(&inner, &i.grid, Some(i.start))?;
    }
    root.present().map_err(to_anyhow)?;
    Ok(())
}

/// Fig. 2: one environment and its landscapes under the paper's two iota settings.
pub fn fig2(config: &Config, path: &Path) -> Result<()> {
    let env = instances(config, 1)?.remove(2);
    let net = Shunting::new(config.map.width, config.map.height, config.shunting)?;
    let settings = [
        (
            "a: resource +15, stone 0, water 0, trap -15",
            ClassIota::FIG2_A,
        ),
        (
            "b: resource +15, stone +15, water -15, trap -15",
            ClassIota::FIG2_B,
        ),
    ];
    let side = panel_size(config);
    let root = BitMapBackend::new(path, (3 * side.0 + 40, side.1 + 24)).into_drawing_area();
    root.fill(&WHITE).map_err(to_anyhow)?;
    let (main, legend) = root.split_vertically(side.1);
    let panels = main.split_evenly((1, 3));
    draw_grid(
        &titled(&panels[0], "Environment (map 3)")?,
        &env.grid,
        Some(env.start),
    )?;
    for (panel, (name, iota)) in panels[1..].iter().zip(settings) {
        let mut land = net.landscape();
        net.settle(
            &rc_planner::inputs_from_grid(&env.grid, &iota, net.params()),
            &mut land,
        );
        draw_landscape(&titled(panel, name)?, &land)?;
    }
    legend
        .draw(&Text::new(
            "Landscapes: log scale, yellow = peak, dark = 1e-12 of the peak or less, purple = negative",
            (4, 4),
            (FONT, 14).into_font(),
        ))
        .map_err(to_anyhow)?;
    root.present().map_err(to_anyhow)?;
    Ok(())
}

/// The run that met the stopping rule first, if any did.
fn fastest(runs: &[RunResult]) -> Option<&RunResult> {
    runs.iter()
        .filter(|r| r.reached_all.is_some())
        .min_by_key(|r| r.reached_all)
}

/// Fig. 4: solves per 250-tournament window, for the fastest run, and for every run.
pub fn fig4(runs: &[RunResult], path: &Path) -> Result<()> {
    let root = BitMapBackend::new(path, (1100, 420)).into_drawing_area();
    root.fill(&WHITE).map_err(to_anyhow)?;
    let (left, right) = root.split_horizontally(520);
    let colours = [
        RGBColor(30, 120, 30),
        RGBColor(30, 90, 200),
        RGBColor(200, 60, 30),
    ];
    // Solves per window against tournaments, with integer axis labels.
    let solves_chart = |area, caption: String, end: f64| {
        let mut chart = ChartBuilder::on(area)
            .caption(caption, (FONT, 18))
            .margin(10)
            .x_label_area_size(36)
            .y_label_area_size(48)
            .build_cartesian_2d(0.0..end, 0.0..750.0)
            .map_err(to_anyhow)?;
        chart
            .configure_mesh()
            .x_desc("tournaments")
            .y_desc("evaluations solved per window (of 750)")
            .x_label_formatter(&|v| format!("{v:.0}"))
            .y_label_formatter(&|v| format!("{v:.0}"))
            .label_style((FONT, 12))
            .draw()
            .map_err(to_anyhow)?;
        Ok::<_, anyhow::Error>(chart)
    };
    let points = |r: &RunResult, m: usize| -> Vec<(f64, f64)> {
        r.windows
            .iter()
            .map(|w| (w.tournaments as f64, w.solved[m] as f64))
            .collect()
    };
    if let Some(best) = fastest(runs) {
        let caption = format!("Fastest run (seed {})", best.seed);
        let mut chart = solves_chart(&left, caption, best.tournaments as f64)?;
        for (m, colour) in colours.iter().enumerate() {
            chart
                .draw_series(LineSeries::new(points(best, m), colour.stroke_width(2)))
                .map_err(to_anyhow)?
                .label(format!("map {}", m + 1))
                .legend(move |(x, y)| {
                    PathElement::new([(x, y), (x + 18, y)], colour.stroke_width(2))
                });
        }
        chart
            .configure_series_labels()
            .label_font((FONT, 12))
            .background_style(WHITE)
            .border_style(BLACK)
            .position(SeriesLabelPosition::LowerRight)
            .draw()
            .map_err(to_anyhow)?;
    }
    let end = runs.iter().map(|r| r.tournaments).max().unwrap_or(1) as f64;
    let caption = format!("Map 3 solves per window, all {} runs", runs.len());
    let mut chart = solves_chart(&right, caption, end)?;
    for r in runs {
        let style = colours[2].mix(0.6).stroke_width(1);
        chart
            .draw_series(LineSeries::new(points(r, 2), style))
            .map_err(to_anyhow)?;
    }
    root.present().map_err(to_anyhow)?;
    Ok(())
}

/// A champion's path on map 3: the cells it visits, the stones it picks up (white
/// dots) and the bridge cells it lays (dark squares).
pub fn champion_path(runs: &[RunResult], config: &Config, path: &Path) -> Result<Option<u64>> {
    let Some(best) = fastest(runs) else {
        return Ok(None);
    };
    let Some(genome) = &best.champion else {
        return Ok(None);
    };
    let table = DecisionTable::new(genome);
    let mut runner = Runner::for_config(config, config.episode)?;
    // The first map-3 instance (from seed 1's map stream) that the champion solves.
    let mut rng = stream(1, Purpose::Maps);
    let mut ties = stream(1, Purpose::MoveTies);
    for _ in 0..100 {
        let i = Instance::generate(MapKind::Wide, &config.map, &mut rng)?;
        let mut cells = Vec::new();
        let report = runner.run(&i, &table, ties.random(), Some(&mut cells));
        if !report.outcome.solved() {
            continue;
        }
        let side = panel_size(config);
        let root = BitMapBackend::new(path, side).into_drawing_area();
        root.fill(&WHITE).map_err(to_anyhow)?;
        let title = format!(
            "Champion of seed {}, map 3: {} moves, {} bridge cells",
            best.seed, report.steps, report.bridges
        );
        let area = titled(&root, &title)?;
        draw_grid(&area, &i.grid, Some(i.start))?;
        area.draw(&PathElement::new(
            cells.iter().map(|&c| centre(c)).collect::<Vec<_>>(),
            BLACK.stroke_width(2),
        ))
        .map_err(to_anyhow)?;
        for e in &report.events {
            match *e {
                Event::PickedUp { cell, .. } => area
                    .draw(&Circle::new(centre(cell), 5, WHITE.filled()))
                    .map_err(to_anyhow)?,
                Event::Bridged { cell, .. } | Event::PutDown { cell, .. } => {
                    let (x, y) = centre(cell);
                    area.draw(&Rectangle::new(
                        [(x - 6, y - 6), (x + 6, y + 6)],
                        RGBColor(60, 40, 20).filled(),
                    ))
                    .map_err(to_anyhow)?
                }
                Event::WallMoved { .. } => {}
            }
        }
        root.present().map_err(to_anyhow)?;
        return Ok(Some(best.seed));
    }
    Ok(None)
}

/// The world after move `k`: the instance's grid with every event of steps up to `k`.
fn world_after(i: &Instance, events: &[Event], k: u32) -> Grid {
    let mut g = i.grid.clone();
    let mut top = i.wall.map(|w| w.top);
    for e in events {
        match *e {
            Event::PickedUp { step, cell } | Event::Bridged { step, cell } if step <= k => {
                g.set(cell, Class::Grass)
            }
            Event::PutDown { step, cell } if step <= k => g.set(cell, Class::Stone),
            Event::WallMoved { step, top: new } if step <= k => {
                if let (Some(w), Some(old)) = (i.wall, top) {
                    for y in old..old + w.length {
                        g.set(Cell::new(w.column, y), Class::Grass);
                    }
                    for y in new..new + w.length {
                        g.set(Cell::new(w.column, y), Class::Trap);
                    }
                }
                top = Some(new);
            }
            _ => {}
        }
    }
    g
}

/// Fig. 5: the champion on the dynamic map: before the wall moves, as it moves, and at
/// the end, with its path so far.
pub fn fig5(runs: &[RunResult], config: &Config, path: &Path) -> Result<Option<u64>> {
    let Some(best) = fastest(runs) else {
        return Ok(None);
    };
    let Some(genome) = &best.champion else {
        return Ok(None);
    };
    let table = DecisionTable::new(genome);
    let rules = rc_world::EpisodeRules {
        step_limit: 300,
        ..config.episode
    };
    let mut runner = Runner::for_config(config, rules)?;
    let mut rng = stream(1, Purpose::Maps);
    let mut ties = stream(1, Purpose::MoveTies);
    for _ in 0..100 {
        let i = Instance::generate(MapKind::Dynamic, &config.map, &mut rng)?;
        let mut cells = Vec::new();
        let report = runner.run(&i, &table, ties.random(), Some(&mut cells));
        let moved = report.events.iter().find_map(|e| match *e {
            Event::WallMoved { step, .. } => Some(step),
            _ => None,
        });
        let Some(moved) = moved.filter(|_| report.outcome.solved()) else {
            continue;
        };
        if report.bridges <= i.river_width as u32 {
            continue;
        }
        let side = panel_size(config);
        let root = BitMapBackend::new(path, (3 * side.0 + 40, side.1)).into_drawing_area();
        root.fill(&WHITE).map_err(to_anyhow)?;
        let panels = root.split_evenly((1, 3));
        let moments = [
            (
                moved - 1,
                format!("A: move {}, the wall still up", moved - 1),
            ),
            (moved, format!("B: move {moved}, the wall has moved")),
            (
                report.steps,
                format!(
                    "C: move {}, across ({} bridge cells)",
                    report.steps, report.bridges
                ),
            ),
        ];
        for (panel, (k, title)) in panels.iter().zip(moments) {
            let area = titled(panel, &title)?;
            draw_grid(&area, &world_after(&i, &report.events, k), Some(i.start))?;
            let trail: Vec<_> = cells[..=k as usize].iter().map(|&c| centre(c)).collect();
            area.draw(&PathElement::new(trail, BLACK.stroke_width(2)))
                .map_err(to_anyhow)?;
        }
        root.present().map_err(to_anyhow)?;
        return Ok(Some(best.seed));
    }
    Ok(None)
}

/// Reads the runs written by `replicate` (or `run --runs`).
pub fn read_runs(path: &PathBuf) -> Result<Vec<RunResult>> {
    #[derive(serde::Deserialize)]
    struct Runs {
        runs: Vec<RunResult>,
    }
    let text =
        std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    let runs: Runs = serde_json::from_str(&text).with_context(|| {
        format!(
            "{} is not the JSON of `evolver replicate` or `run --runs`",
            path.display()
        )
    })?;
    if runs.runs.is_empty() {
        bail!("{} holds no runs", path.display());
    }
    Ok(runs.runs)
}

/// `evolver figures`: every figure into `--out`.
pub(crate) fn command(args: FiguresArgs) -> Result<()> {
    load_font(&args.font)?;
    let runs = read_runs(&args.runs)?;
    let config = runs[0].params.clone();
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("creating {}", args.out.display()))?;
    let mut out = std::io::stdout().lock();
    let path = |name: &str| args.out.join(name);
    fig2(&config, &path("fig2_landscapes.png"))?;
    fig3(&config, &path("fig3_maps.png"))?;
    fig4(&runs, &path("fig4_solves.png"))?;
    for name in ["fig2_landscapes.png", "fig3_maps.png", "fig4_solves.png"] {
        writeln!(out, "wrote {}", path(name).display())?;
    }
    match champion_path(&runs, &config, &path("champion_map3.png"))? {
        Some(seed) => writeln!(
            out,
            "wrote {} (champion of seed {seed})",
            path("champion_map3.png").display()
        )?,
        None => writeln!(
            out,
            "no run met the stopping rule, so there is no champion path to draw"
        )?,
    }
    match fig5(&runs, &config, &path("fig5_dynamic.png"))? {
        Some(seed) => writeln!(
            out,
            "wrote {} (champion of seed {seed})",
            path("fig5_dynamic.png").display()
        )?,
        None => writeln!(
            out,
            "no champion re-routed round the moving wall in 100 instances, so no Fig. 5"
        )?,
    }
    Ok(())
}
