//! `evolver`: evolves decision networks for the river-crossing task, in process.

use std::io::Write;
use std::path::PathBuf;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Instant;

use anyhow::{Context, Result, bail};

#[path = "cli/anatomy.rs"]
mod anatomy;
mod figures;
#[path = "cli/files.rs"]
mod files;
use clap::{Parser, Subcommand};
use files::{read_checkpoint, write_atomically, write_checkpoint};
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use rc_evolver::study::{CHOICES, DRAWN, FRESH_SEED};
use rc_evolver::{
    Checkpoint, Config, Curriculum, Evaluation, Evolution, RunResult, Summary, Ties, table1,
};
use rc_planner::{MoveTies, PlannerKind, Plateau, WeightRule, ZeroIota};
use rc_world::StepOrder;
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
    /// Reproduce Table 1: independent runs (15 by default, as in the paper), then
    /// `table1.md`, `table1.csv` and `replicate.json` in the output folder.
    Replicate(ReplicateArgs),
    /// Draw Figs. 2, 3 and 4 and a champion's path on map 3 as PNG files, from the
    /// model and from the runs of `replicate`.
    Figures(FiguresArgs),
    /// Classify each run's champion: the paper's "correct" strategy or its "brute
    /// force" one, from its decision table, with its play on fresh instances.
    Strategies(StrategiesArgs),
    /// Follow one run's population window by window (how varied its decision tables
    /// are, whether children with more of the correct strategy appear and survive), and
    /// try every single-entry change of its final modal table.
    Anatomy(AnatomyArgs),
    /// Regenerate the README's results: `replicate`, `figures` and `strategies` into
    /// `--out`, and with `--choices` every row of the study of the open choices (its
    /// replication and strategy table) into `<out>/choices/<name>`.
    Results(ResultsArgs),
}

#[derive(clap::Args)]
struct AnatomyArgs {
    #[arg(long)]
    seed: u64,
    /// Stop after this many tournaments if the paper's criterion was not met.
    #[arg(long, default_value_t = 100_000)]
    max_tournaments: u64,
    /// Windows between the report's rows.
    #[arg(long, default_value_t = 8, value_parser = clap::value_parser!(u64).range(1..))]
    every: u64,
    /// Fresh instances of each map for the single-entry changes.
    #[arg(long, default_value_t = 50, value_parser = clap::value_parser!(u32).range(1..))]
    instances: u32,
    /// The report [default: results/anatomy/seed-S.md, S the seed].
    #[arg(long)]
    out: Option<PathBuf>,
    #[command(flatten)]
    model: ModelArgs,
}

#[derive(clap::Args)]
struct ResultsArgs {
    /// Also re-run every configuration of the study of the open choices (each as long
    /// as the main replication).
    #[arg(long)]
    choices: bool,
    #[arg(long, default_value = "results")]
    out: PathBuf,
    /// Runs per replication (the paper's 15).
    #[arg(long, default_value_t = 15)]
    runs: u64,
    #[arg(long, default_value_t = DEFAULT_MAX_TOURNAMENTS)]
    max_tournaments: u64,
    #[arg(long, short)]
    quiet: bool,
}

#[derive(clap::Args)]
struct StrategiesArgs {
    /// The runs, as written by `replicate` (or `run --runs --json`).
    #[arg(long, default_value = "results/replicate.json")]
    runs: PathBuf,
    /// Where the table goes.
    #[arg(long, default_value = "results/strategies.md")]
    out: PathBuf,
    /// Fresh instances of each training map per champion.
    #[arg(long, default_value_t = 200)]
    instances: u32,
}

#[derive(clap::Args)]
struct FiguresArgs {
    /// The runs, as written by `replicate` (or `run --runs --json`).
    #[arg(long, default_value = "results/replicate.json")]
    runs: PathBuf,
    /// Folder for the PNG files.
    #[arg(long, default_value = "results")]
    out: PathBuf,
    /// A TrueType font for the labels.
    #[arg(
        long,
        default_value = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"
    )]
    font: PathBuf,
}

/// Parses a command-line word into one of the configuration's enums by its JSON name
/// (`until-failure` or `until_failure`), so that the option's values are the config
/// file's and are written once, in the library.
fn choice<T: serde::de::DeserializeOwned>(word: &str) -> Result<T, String> {
    serde_json::from_value(serde_json::Value::String(word.replace('-', "_")))
        .map_err(|e| e.to_string())
}

#[derive(clap::Args)]
struct RunArgs {
    /// Seed of the (first) run.
    #[arg(long, required_unless_present = "resume", conflicts_with = "resume")]
    seed: Option<u64>,
    /// Stop a run after this many tournaments if the criterion was not met [default:
    /// 500000, or a resumed run's own limit].
    #[arg(long)]
    max_tournaments: Option<u64>,
    /// Save the run's state here (atomically) every `--checkpoint-every` windows, for
    /// `--resume`. One run only.
    #[arg(long, conflicts_with = "runs")]
    checkpoint: Option<PathBuf>,
    /// Closed windows between checkpoints.
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u64).range(1..))]
    checkpoint_every: u64,
    /// Go on from a checkpoint (its seed, configuration and limit), saving further
    /// checkpoints to the same file unless `--checkpoint` says otherwise. The result is
    /// the one the interrupted run would have had.
    #[arg(long, conflicts_with = "runs")]
    resume: Option<PathBuf>,
    /// Write the result as JSON here.
    #[arg(long)]
    json: Option<PathBuf>,
    /// Number of runs, with seeds seed, seed+1, ...; the JSON then holds `runs` and a
    /// Table-1 `summary`.
    #[arg(long)]
    runs: Option<u64>,
    #[command(flatten)]
    parallel: ParallelArgs,
    #[command(flatten)]
    model: ModelArgs,
}

#[derive(clap::Args)]
struct ReplicateArgs {
    /// Seed of the first run; the others follow it.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Independent runs (the paper's Table 1 has 15).
    #[arg(long, default_value_t = 15)]
    runs: u64,
    /// Stop a run after this many tournaments if the criterion was not met.
    #[arg(long, default_value_t = DEFAULT_MAX_TOURNAMENTS)]
    max_tournaments: u64,
    /// Folder for table1.md, table1.csv and replicate.json.
    #[arg(long, default_value = "results")]
    out: PathBuf,
    #[command(flatten)]
    parallel: ParallelArgs,
    #[command(flatten)]
    model: ModelArgs,
}

#[derive(clap::Args)]
struct ParallelArgs {
    /// Runs evaluated at once (default: one per core). Results do not depend on it.
    #[arg(long)]
    jobs: Option<usize>,
    /// No progress bar.
    #[arg(long, short)]
    quiet: bool,
}

/// The model and GA settings a command line can change.
#[derive(clap::Args)]
struct ModelArgs {
    /// Start from this configuration (JSON, the `params` of a result; missing fields
    /// take their defaults). The options below override it.
    #[arg(long)]
    config: Option<PathBuf>,
    /// The planner the animat steers by: shunting (the paper's) | wavefront.
    #[arg(long, value_parser = choice::<PlannerKind>)]
    planner: Option<PlannerKind>,
    /// What gradient ascent does when no neighbour is clearly more active: move (to
    /// the best anyway) | stay | stay-at-peak (stay only where every neighbour is
    /// clearly less active).
    #[arg(long, value_parser = choice::<Plateau>)]
    plateau: Option<Plateau>,
    /// Which of the equally active best neighbours gradient ascent moves to: first
    /// (clockwise from north) | random (from the episode's own tie stream). Not the
    /// GA's --ties.
    #[arg(long, value_parser = choice::<MoveTies>)]
    move_ties: Option<MoveTies>,
    /// Lateral weight rule: Yang & Meng's mu/d (inverse-distance), or the paper's
    /// literal "distance".
    #[arg(long, value_parser = choice::<WeightRule>)]
    weights: Option<WeightRule>,
    /// What iota 0 on an object class does: conduct activity like grass, or insulate
    /// (held at zero activity).
    #[arg(long, value_parser = choice::<ZeroIota>)]
    iota_zero: Option<ZeroIota>,
    /// Which decision steers a step whose action changed the state: act-then-steer (a
    /// second decision) or one-decision.
    #[arg(long, value_parser = choice::<StepOrder>)]
    step_order: Option<StepOrder>,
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
    /// Initial weights are uniform in [-R, R].
    #[arg(long)]
    init_range: Option<f64>,
    /// Animats in the population (the paper's 250).
    #[arg(long)]
    population: Option<usize>,
    /// Evaluate all maps every time (all-maps), or stop at an animat's first failure
    /// (until-failure).
    #[arg(long, value_parser = choice::<Evaluation>)]
    evaluation: Option<Evaluation>,
    /// Play all three maps from the start (all-at-once), or map 1 alone until it is
    /// learnt (staged).
    #[arg(long, value_parser = choice::<Curriculum>)]
    curriculum: Option<Curriculum>,
    /// With all three contestants tied: replace one at random (random), or nobody
    /// (spare-all-tied).
    #[arg(long, value_parser = choice::<Ties>)]
    ties: Option<Ties>,
    /// Give every neuron a bias weight (the paper has none).
    #[arg(long)]
    biases: bool,
}

impl ModelArgs {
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
        if let Some(k) = self.planner {
            c.planner = k;
        }
        if let Some(p) = self.plateau {
            c.shunting.plateau = p;
        }
        if let Some(t) = self.move_ties {
            c.shunting.move_ties = t;
        }
        if let Some(w) = self.weights {
            c.shunting.weights = w;
        }
        if let Some(z) = self.iota_zero {
            c.shunting.zero_iota = z;
        }
        if let Some(o) = self.step_order {
            c.episode.step_order = o;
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
        if let Some(r) = self.init_range {
            c.ga.init_range = r;
        }
        if let Some(n) = self.population {
            c.ga.population = n;
        }
        if let Some(l) = self.step_limit {
            c.episode.step_limit = l;
        }
        if let Some(e) = self.evaluation {
            c.ga.evaluation = e;
        }
        if let Some(k) = self.curriculum {
            c.ga.curriculum = k;
        }
        if let Some(t) = self.ties {
            c.ga.ties = t;
        }
        if self.biases {
            c.network.biases = true;
        }
        c.validate().context("invalid configuration")?;
        Ok(c)
    }
}

/// A run's tournament limit unless told otherwise.
const DEFAULT_MAX_TOURNAMENTS: u64 = 500_000;

/// More runs than anyone needs, few enough that their seeds and results fit in memory.
const MAX_RUNS: u64 = 100_000;

#[derive(Serialize)]
struct MultiRun<'a> {
    runs: &'a [RunResult],
    summary: Summary,
}

fn main() -> Result<()> {
    let command = std::iter::once("evolver".to_string())
        .chain(std::env::args().skip(1))
        .collect::<Vec<_>>()
        .join(" ");
    dispatch(Cli::parse(), command)
}

/// Runs a parsed command; `command` is its command line, recorded in what it writes.
fn dispatch(cli: Cli, command: String) -> Result<()> {
    match cli.command {
        Command::Run(args) => run(args),
        Command::Replicate(args) => replicate(args, &command),
        Command::Figures(args) => figures(args),
        Command::Strategies(args) => strategies(args),
        Command::Anatomy(args) => {
            let out = args
                .out
                .clone()
                .unwrap_or_else(|| format!("results/anatomy/seed-{}.md", args.seed).into());
            let request = anatomy::Request {
                seed: args.seed,
                tournaments: args.max_tournaments,
                every: args.every,
                instances: args.instances,
                command: &command,
            };
            anatomy::write(&args.model.config()?, &request, &out)?;
            println!("wrote {}", out.display());
            Ok(())
        }
        Command::Results(args) => results(args),
    }
}

/// Runs one `evolver` command line given as words (the subcommands `results` chains).
fn sub(words: &[String]) -> Result<()> {
    let mut argv = vec!["evolver".to_string()];
    argv.extend(words.iter().cloned());
    let cli =
        Cli::try_parse_from(&argv).map_err(|e| anyhow::anyhow!("{}: {e}", words.join(" ")))?;
    dispatch(cli, argv.join(" "))
}

fn results(args: ResultsArgs) -> Result<()> {
    let out = args.out.display().to_string();
    let replicate = |dir: &str, extra: &[&str]| -> Result<()> {
        let mut w: Vec<String> = ["replicate", "--out", dir, "--runs", &args.runs.to_string()]
            .iter()
            .map(|s| s.to_string())
            .collect();
        w.extend([
            "--max-tournaments".to_string(),
            args.max_tournaments.to_string(),
        ]);
        if args.quiet {
            w.push("-q".into());
        }
        w.extend(extra.iter().map(|s| s.to_string()));
        sub(&w)
    };
    // The figures and the strategy table of the runs in `dir`.
    let analyse = |dir: &str, figures: bool| -> Result<()> {
        let runs = format!("{dir}/replicate.json");
        if figures {
            sub(&[
                "figures".into(),
                "--runs".into(),
                runs.clone(),
                "--out".into(),
                dir.to_string(),
            ])?;
        }
        sub(&[
            "strategies".into(),
            "--runs".into(),
            runs,
            "--out".into(),
            format!("{dir}/strategies.md"),
        ])
    };
    // A configuration on both seed sets: seeds 1.. in `dir`, the fresh ones beside.
    let both = |dir: &str, options: &[&str]| -> Result<()> {
        let fresh = format!("{dir}/seeds-{FRESH_SEED}");
        let seed = FRESH_SEED.to_string();
        let with_seed: Vec<&str> = ["--seed", &seed]
            .into_iter()
            .chain(options.iter().copied())
            .collect();
        replicate(&fresh, &with_seed)?;
        analyse(&fresh, false)
    };
    replicate(&out, &[])?;
    analyse(&out, true)?;
    both(&out, &[])?;
    if args.choices {
        for c in CHOICES {
            let dir = format!("{out}/choices/{}", c.name);
            replicate(&dir, c.options)?;
            analyse(&dir, DRAWN.contains(&c.name))?;
            if c.candidate {
                both(&dir, c.options)?;
            }
        }
    }
    Ok(())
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

/// Runs finished by [`evolve_seeds`], with what it took.
struct Batch {
    results: Vec<RunResult>,
    seconds: f64,
    jobs: usize,
}

/// Seeds `first, first + 1, ...`, checked.
fn seeds(first: u64, runs: u64) -> Result<Vec<u64>> {
    if !(1..=MAX_RUNS).contains(&runs) {
        bail!("--runs must be between 1 and {MAX_RUNS}, got {runs}");
    }
    (0..runs)
        .map(|i| first.checked_add(i))
        .collect::<Option<_>>()
        .context("--seed + --runs overflows a 64-bit seed")
}

/// Evolves every seed in process, `jobs` at a time, with a progress bar on a terminal.
/// Results come back in seed order, whatever the scheduling.
/// A single run's checkpoints: where they go, how often, and the one it starts from.
#[derive(Default)]
struct Checkpointing {
    path: Option<PathBuf>,
    every: u64,
    resume: Option<Checkpoint>,
}

fn evolve_seeds(
    seeds: &[u64],
    config: &Config,
    max_tournaments: u64,
    parallel: &ParallelArgs,
    checkpointing: &Checkpointing,
) -> Result<Batch> {
    if max_tournaments == 0 {
        bail!("--max-tournaments must be at least 1");
    }
    let runs = seeds.len() as u64;
    let jobs = parallel
        .jobs
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    if jobs == 0 {
        bail!("--jobs must be at least 1");
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs)
        .build()
        .context("starting the worker threads")?;
    let bar = if parallel.quiet {
        ProgressBar::hidden()
    } else {
        ProgressBar::new(runs.saturating_mul(max_tournaments))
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
                let mut evolution = match &checkpointing.resume {
                    Some(c) => Evolution::resume(c.clone()).context("resuming")?,
                    None => Evolution::new(seed, config)?,
                };
                let mut done = evolution.tournaments();
                ran.fetch_add(done, Ordering::Relaxed);
                bar.inc(done);
                let mut save = |c: &Checkpoint| match &checkpointing.path {
                    Some(path) => write_checkpoint(path, c).map_err(|e| format!("{e:#}")),
                    None => Ok(()),
                };
                let every = if checkpointing.path.is_some() {
                    checkpointing.every
                } else {
                    0
                };
                let progress = &mut |p: &rc_evolver::Progress| {
                    let step = p.tournaments - done;
                    let total = ran.fetch_add(step, Ordering::Relaxed) + step;
                    bar.inc(step);
                    done = p.tournaments;
                    if p.tournaments.is_multiple_of(50) {
                        let rate = total as f64 / start.elapsed().as_secs_f64().max(1e-9);
                        let w = p.last.unwrap_or(p.current);
                        bar.set_message(if runs == 1 {
                            format!(
                                "| {rate:.0}/s | last window solved map1 {} map2 {} map3 {} all {} of 750",
                                w.solved[0], w.solved[1], w.solved[2], w.solved_all
                            )
                        } else {
                            let f = finished.load(Ordering::Relaxed);
                            format!("| {rate:.0}/s | {f}/{runs} runs done")
                        });
                    }
                };
                let result = evolution
                    .run_checkpointed(max_tournaments, progress, every, &mut save)
                    .with_context(|| format!("run with seed {seed}"))?;
                finished.fetch_add(1, Ordering::Relaxed);
                // A run that met the criterion early frees its share of the bar.
                bar.inc(max_tournaments - done);
                if runs > 1 && !parallel.quiet {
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
    Ok(Batch {
        results: results.into_iter().collect::<Result<_>>()?,
        seconds: start.elapsed().as_secs_f64(),
        jobs,
    })
}

/// One line per run and a throughput line, on standard output.
fn report(batch: &Batch, out: &mut impl Write) -> Result<()> {
    for r in &batch.results {
        writeln!(
            out,
            "seed {}: stopped by {:?} after {} tournaments; 80% reached at {}",
            r.seed,
            r.stopped,
            r.tournaments,
            reached(r)
        )?;
    }
    let total: u64 = batch.results.iter().map(|r| r.tournaments).sum();
    writeln!(
        out,
        "{total} tournaments in {:.1} s ({:.0}/s on {} thread{})",
        batch.seconds,
        total as f64 / batch.seconds.max(1e-9),
        batch.jobs,
        if batch.jobs == 1 { "" } else { "s" }
    )?;
    Ok(())
}

fn multi_run_json(results: &[RunResult]) -> Result<String> {
    let reached: Vec<_> = results.iter().map(|r| r.reached_80).collect();
    Ok(serde_json::to_string_pretty(&MultiRun {
        runs: results,
        summary: Summary::of(&reached),
    })? + "\n")
}

fn run(args: RunArgs) -> Result<()> {
    let config = args.model.config()?;
    let mut checkpointing = Checkpointing {
        path: args.checkpoint.clone(),
        every: args.checkpoint_every,
        resume: None,
    };
    let (seeds, max_tournaments) = match &args.resume {
        Some(path) => {
            let c = read_checkpoint(path)?;
            if config != Config::default() && config != c.config {
                bail!(
                    "--resume takes its configuration from the checkpoint; drop the options that change it"
                );
            }
            checkpointing.path.get_or_insert_with(|| path.clone());
            let limit = args.max_tournaments.unwrap_or(c.max_tournaments);
            let seed = c.seed;
            checkpointing.resume = Some(c);
            (vec![seed], limit)
        }
        None => (
            seeds(
                args.seed.expect("clap requires --seed without --resume"),
                args.runs.unwrap_or(1),
            )?,
            args.max_tournaments.unwrap_or(DEFAULT_MAX_TOURNAMENTS),
        ),
    };
    let batch = evolve_seeds(
        &seeds,
        &config,
        max_tournaments,
        &args.parallel,
        &checkpointing,
    )?;
    let mut out = std::io::stdout().lock();
    report(&batch, &mut out)?;
    if let Some(path) = &args.json {
        let text = if args.runs.is_some() {
            multi_run_json(&batch.results)?
        } else {
            serde_json::to_string_pretty(&batch.results[0])? + "\n"
        };
        write_atomically(path, &text)?;
        writeln!(out, "wrote {}", path.display())?;
    }
    Ok(())
}

fn figures(args: FiguresArgs) -> Result<()> {
    figures::load_font(&args.font)?;
    let runs = figures::read_runs(&args.runs)?;
    let config = runs[0].params.clone();
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("creating {}", args.out.display()))?;
    let mut out = std::io::stdout().lock();
    let path = |name: &str| args.out.join(name);
    figures::fig2(&config, &path("fig2_landscapes.png"))?;
    figures::fig3(&config, &path("fig3_maps.png"))?;
    figures::fig4(&runs, &path("fig4_solves.png"))?;
    for name in ["fig2_landscapes.png", "fig3_maps.png", "fig4_solves.png"] {
        writeln!(out, "wrote {}", path(name).display())?;
    }
    match figures::champion_path(&runs, &config, &path("champion_map3.png"))? {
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
    match figures::fig5(&runs, &config, &path("fig5_dynamic.png"))? {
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

fn strategies(args: StrategiesArgs) -> Result<()> {
    use rc_evolver::strategy::classify;
    let runs = figures::read_runs(&args.runs)?;
    let mut md = String::from(
        "# Strategies of the champions\n\n\
         Made by `evolver strategies` from the runs of `evolver replicate`; rules in \
         `nodes/evolver/src/strategy.rs`. Entries: seek stones avoiding water and traps / \
         pick up / carry to the resource ignoring water / put down on water.\n\n\
         | seed | maps 2-3 reached at | strategy | entries | carrying, attracted to water | \
         solved of each map | extra bridge cells per success, maps 2 and 3 |\n\
         |---|---|---|---|---|---|---|\n",
    );
    let mut split = std::collections::BTreeMap::<&str, u32>::new();
    let mut out = std::io::stdout().lock();
    for run in &runs {
        let reached = run.reached_80[2].map_or("never".to_string(), |t| t.to_string());
        let Some(genome) = &run.champion else {
            md.push_str(&format!(
                "| {} | {reached} | no champion | | | | |\n",
                run.seed
            ));
            *split.entry("no champion").or_default() += 1;
            continue;
        };
        let c = &run.params;
        let mut runner = rc_evolver::Runner::for_config(c, c.episode)?;
        let table = rc_decision::DecisionTable::new(genome);
        let r = classify(&table, &mut runner, &c.map, args.instances, run.seed);
        let mark = |b: bool| if b { "yes" } else { "no" };
        let excess = |x: Option<f64>| x.map_or("-".to_string(), |v| format!("{v:.2}"));
        md.push_str(&format!(
            "| {} | {reached} | **{}** | {} | {} | {} / {} / {} of {} | {} / {} |\n",
            run.seed,
            r.strategy.name(),
            r.correct_entries.map(mark).join(", "),
            mark(r.carries_to_water),
            r.solved[0],
            r.solved[1],
            r.solved[2],
            r.instances,
            excess(r.excess_bridges[0]),
            excess(r.excess_bridges[1]),
        ));
        *split.entry(r.strategy.name()).or_default() += 1;
        writeln!(out, "seed {}: {}", run.seed, r.strategy.name())?;
    }
    md.push_str("\nSplit over the runs: ");
    md.push_str(
        &split
            .iter()
            .map(|(k, v)| format!("{k} {v}"))
            .collect::<Vec<_>>()
            .join(", "),
    );
    md.push_str(&format!(" (of {}).\n", runs.len()));
    write_atomically(&args.out, &md)?;
    writeln!(out, "wrote {}", args.out.display())?;
    Ok(())
}

fn replicate(args: ReplicateArgs, command: &str) -> Result<()> {
    let config = args.model.config()?;
    let seeds = seeds(args.seed, args.runs)?;
    let batch = evolve_seeds(
        &seeds,
        &config,
        args.max_tournaments,
        &args.parallel,
        &Checkpointing::default(),
    )?;
    let mut out = std::io::stdout().lock();
    report(&batch, &mut out)?;
    let reached: Vec<_> = batch.results.iter().map(|r| r.reached_80).collect();
    let summary = Summary::of(&reached);
    let made = table1::Provenance {
        command,
        seconds: batch.seconds,
        threads: batch.jobs,
        cap: args.max_tournaments,
    };
    let files = [
        (
            "table1.md",
            table1::markdown(&batch.results, &summary, &config, &made),
        ),
        ("table1.csv", table1::csv(&summary)),
        ("replicate.json", multi_run_json(&batch.results)?),
    ];
    for (name, text) in files {
        let path = args.out.join(name);
        write_atomically(&path, &text)?;
        writeln!(out, "wrote {}", path.display())?;
    }
    Ok(())
}
