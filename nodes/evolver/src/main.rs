//! `evolver`: evolves decision networks for the river-crossing task, in process.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Instant;

use anyhow::{Context, Result, bail};
use clap::{Parser, Subcommand, ValueEnum};
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use rc_evolver::{Config, Evaluation, RunResult, Summary, evolve};
use rc_planner::{Plateau, WeightRule};
use serde::Serialize;

#[derive(Parser)]
#[command(
    name = "evolver",
    version,
    about = "Evolve river-crossing animats (Robinson, Ellis & Channon 2007)"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run one evolution (or several consecutive seeds in parallel) to the paper's
    /// stopping rule or a tournament limit.
    Run(RunArgs),
}

#[derive(Clone, Copy, ValueEnum)]
enum PlateauArg {
    Move,
    Stay,
}

#[derive(Clone, Copy, ValueEnum)]
enum WeightsArg {
    InverseDistance,
    Distance,
}

#[derive(Clone, Copy, ValueEnum)]
enum EvaluationArg {
    AllMaps,
    UntilFailure,
}

#[derive(clap::Args)]
struct RunArgs {
    /// Seed of the (first) run.
    #[arg(long)]
    seed: u64,
    /// Stop a run after this many tournaments if the criterion was not met.
    #[arg(long, default_value_t = 500_000)]
    max_tournaments: u64,
    /// Write the result as JSON here.
    #[arg(long)]
    json: Option<PathBuf>,
    /// Number of runs, with seeds seed, seed+1, ...; the JSON then holds `runs` and a
    /// Table-1 `summary`.
    #[arg(long)]
    runs: Option<u64>,
    /// Runs evaluated at once (default: one per core). Results do not depend on it.
    #[arg(long)]
    jobs: Option<usize>,
    /// Start from this configuration (JSON, the `params` of a result; missing fields
    /// take their defaults). The options below override it.
    #[arg(long)]
    config: Option<PathBuf>,
    /// What gradient ascent does when no neighbour is more active.
    #[arg(long, value_enum)]
    plateau: Option<PlateauArg>,
    /// Lateral weight rule: Yang & Meng's mu/d, or the paper's literal "distance".
    #[arg(long, value_enum)]
    weights: Option<WeightsArg>,
    /// Passive decay rate A of the shunting equation.
    #[arg(long)]
    decay: Option<f64>,
    /// Stones per training map.
    #[arg(long)]
    stones: Option<u16>,
    /// Traps per map.
    #[arg(long)]
    traps: Option<u16>,
    /// Moves per episode.
    #[arg(long)]
    step_limit: Option<u32>,
    /// Evaluate all maps every time, or stop at an animat's first failure.
    #[arg(long, value_enum)]
    evaluation: Option<EvaluationArg>,
    /// Give every neuron a bias weight (the paper has none).
    #[arg(long)]
    biases: bool,
    /// No progress bar.
    #[arg(long, short)]
    quiet: bool,
}

impl RunArgs {
    fn config(&self) -> Result<Config> {
        let mut c = match &self.config {
            Some(p) => {
                let text = std::fs::read_to_string(p)
                    .with_context(|| format!("reading config {}", p.display()))?;
                serde_json::from_str::<Config>(&text)
                    .with_context(|| format!("parsing config {}", p.display()))?
            }
            None => Config::default(),
        };
        if let Some(p) = self.plateau {
            c.shunting.plateau = match p {
                PlateauArg::Move => Plateau::Move,
                PlateauArg::Stay => Plateau::Stay,
            };
        }
        if let Some(w) = self.weights {
            c.shunting.weights = match w {
                WeightsArg::InverseDistance => WeightRule::InverseDistance,
                WeightsArg::Distance => WeightRule::Distance,
            };
        }
        if let Some(a) = self.decay {
            c.shunting.a = a;
        }
        if let Some(s) = self.stones {
            c.map.stones = s;
        }
        if let Some(t) = self.traps {
            c.map.traps = t;
        }
        if let Some(l) = self.step_limit {
            c.episode.step_limit = l;
        }
        if let Some(e) = self.evaluation {
            c.ga.evaluation = match e {
                EvaluationArg::AllMaps => Evaluation::AllMaps,
                EvaluationArg::UntilFailure => Evaluation::UntilFailure,
            };
        }
        if self.biases {
            c.network.biases = true;
        }
        c.validate().context("invalid configuration")?;
        Ok(c)
    }
}

/// More runs than anyone needs, few enough that their seeds and results fit in memory.
const MAX_RUNS: u64 = 100_000;

#[derive(Serialize)]
struct MultiRun<'a> {
    runs: &'a [RunResult],
    summary: Summary,
}

fn main() -> Result<()> {
    let cli = Cli::parse();
    match cli.command {
        Command::Run(args) => run(args),
    }
}

fn reached(r: &RunResult) -> String {
    let f = |x: Option<u64>| x.map_or("never".to_string(), |t| t.to_string());
    format!(
        "map1 {}, map2 {}, map3 {}",
        f(r.reached_80[0]),
        f(r.reached_80[1]),
        f(r.reached_80[2])
    )
}

fn run(args: RunArgs) -> Result<()> {
    let config = args.config()?;
    if args.max_tournaments == 0 {
        bail!("--max-tournaments must be at least 1");
    }
    let runs = args.runs.unwrap_or(1);
    if !(1..=MAX_RUNS).contains(&runs) {
        bail!("--runs must be between 1 and {MAX_RUNS}, got {runs}");
    }
    let seeds: Vec<u64> = (0..runs)
        .map(|i| args.seed.checked_add(i))
        .collect::<Option<_>>()
        .context("--seed + --runs overflows a 64-bit seed")?;
    let jobs = args
        .jobs
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    if jobs == 0 {
        bail!("--jobs must be at least 1");
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs)
        .build()
        .context("starting the worker threads")?;

    let bar = if args.quiet {
        ProgressBar::hidden()
    } else {
        ProgressBar::new(runs.saturating_mul(args.max_tournaments))
    };
    bar.set_style(
        ProgressStyle::with_template(
            "{elapsed_precise} [{bar:30}] {human_pos}/{human_len} tournaments {msg}",
        )
        .expect("static template")
        .progress_chars("=> "),
    );
    let start = Instant::now();
    // Tournaments actually run (the bar also counts the unused budget of finished runs).
    let ran = AtomicU64::new(0);
    let finished = AtomicU64::new(0);
    let results: Vec<Result<RunResult>> = pool.install(|| {
        seeds
            .par_iter()
            .map(|&seed| {
                let mut done = 0u64;
                let result = evolve(seed, &config, args.max_tournaments, &mut |p| {
                    let total = ran.fetch_add(p.tournaments - done, Ordering::Relaxed) + p.tournaments - done;
                    bar.inc(p.tournaments - done);
                    done = p.tournaments;
                    if p.tournaments % 50 == 0 {
                        let rate = total as f64 / start.elapsed().as_secs_f64().max(1e-9);
                        let w = p.last.unwrap_or(p.current);
                        bar.set_message(if runs == 1 {
                            format!(
                                "| {rate:.0}/s | last window solved map1 {} map2 {} map3 {} all {} of 750",
                                w.solved[0], w.solved[1], w.solved[2], w.solved_all
                            )
                        } else {
                            format!("| {rate:.0}/s | {}/{runs} runs done", finished.load(Ordering::Relaxed))
                        });
                    }
                })
                .with_context(|| format!("run with seed {seed}"))?;
                finished.fetch_add(1, Ordering::Relaxed);
                // A run that met the criterion early frees its share of the bar.
                bar.inc(args.max_tournaments - done);
                if runs > 1 && !args.quiet {
                    let line = format!(
                        "seed {seed} done: {} tournaments, stopped by {:?}; 80% reached at {}",
                        result.tournaments,
                        result.stopped,
                        reached(&result)
                    );
                    // Without a terminal the bar is hidden; say it plainly instead.
                    if bar.is_hidden() {
                        eprintln!("{line}");
                    } else {
                        bar.println(line);
                    }
                }
                Ok(result)
            })
            .collect()
    });
    bar.finish_and_clear();
    let results: Vec<RunResult> = results.into_iter().collect::<Result<_>>()?;
    let elapsed = start.elapsed().as_secs_f64();
    let total: u64 = results.iter().map(|r| r.tournaments).sum();
    let mut out = std::io::stdout().lock();
    for r in &results {
        writeln!(
            out,
            "seed {}: stopped by {:?} after {} tournaments; 80% reached at {}",
            r.seed,
            r.stopped,
            r.tournaments,
            reached(r)
        )?;
    }
    writeln!(
        out,
        "{total} tournaments in {elapsed:.1} s ({:.0}/s on {jobs} thread{})",
        total as f64 / elapsed.max(1e-9),
        if jobs == 1 { "" } else { "s" }
    )?;
    if let Some(path) = &args.json {
        let text = if args.runs.is_some() {
            let reached: Vec<_> = results.iter().map(|r| r.reached_80).collect();
            serde_json::to_string_pretty(&MultiRun {
                runs: &results,
                summary: Summary::of(&reached),
            })?
        } else {
            serde_json::to_string_pretty(&results[0])?
        };
        write_atomically(path, &(text + "\n"))?;
        writeln!(out, "wrote {}", path.display())?;
    }
    Ok(())
}

/// Writes via a temporary file and a rename, so a reader never sees half a file.
fn write_atomically(path: &Path, text: &str) -> Result<()> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    let tmp = path.with_extension("json.tmp");
    std::fs::write(&tmp, text).with_context(|| format!("writing {}", tmp.display()))?;
    std::fs::rename(&tmp, path)
        .with_context(|| format!("renaming {} to {}", tmp.display(), path.display()))?;
    Ok(())
}
