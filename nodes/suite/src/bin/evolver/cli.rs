//! The `evolver` command line: its subcommands and their options (clap).

use std::path::PathBuf;

use anyhow::{Context, Result};
use clap::{Parser, Subcommand};
use rc_evolver::config::{Config, Curriculum, Evaluation, Ties};
use rc_shunting::{MoveTies, PlannerKind, Plateau, WeightRule, ZeroIota};
use rc_world::StepOrder;

#[derive(Parser)]
#[command(
    name = "evolver",
    version,
    about = "Evolve river-crossing animats (Robinson, Ellis & Channon 2007)"
)]
pub(crate) struct Cli {
    #[command(subcommand)]
    pub(crate) command: Command,
}

#[derive(Subcommand)]
pub(crate) enum Command {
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
pub(crate) struct AnatomyArgs {
    #[arg(long)]
    pub(crate) seed: u64,
    /// Stop after this many tournaments if the paper's criterion was not met.
    #[arg(long, default_value_t = 100_000)]
    pub(crate) max_tournaments: u64,
    /// Windows between the report's rows.
    #[arg(long, default_value_t = 8, value_parser = clap::value_parser!(u64).range(1..))]
    pub(crate) every: u64,
    /// Fresh instances of each map for the single-entry changes.
    #[arg(long, default_value_t = 50, value_parser = clap::value_parser!(u32).range(1..))]
    pub(crate) instances: u32,
    /// The report [default: results/anatomy/seed-S.md, S the seed].
    #[arg(long)]
    pub(crate) out: Option<PathBuf>,
    #[command(flatten)]
    pub(crate) model: ModelArgs,
}

#[derive(clap::Args)]
pub(crate) struct ResultsArgs {
    /// Also re-run every configuration of the study of the open choices (each as long
    /// as the main replication).
    #[arg(long)]
    pub(crate) choices: bool,
    #[arg(long, default_value = "results")]
    pub(crate) out: PathBuf,
    /// Runs per replication (the paper's 15).
    #[arg(long, default_value_t = 15)]
    pub(crate) runs: u64,
    #[arg(long, default_value_t = DEFAULT_MAX_TOURNAMENTS)]
    pub(crate) max_tournaments: u64,
    #[arg(long, short)]
    pub(crate) quiet: bool,
}

#[derive(clap::Args)]
pub(crate) struct StrategiesArgs {
    /// The runs, as written by `replicate` (or `run --runs --json`).
    #[arg(long, default_value = "results/replicate.json")]
    pub(crate) runs: PathBuf,
    /// Where the table goes.
    #[arg(long, default_value = "results/strategies.md")]
    pub(crate) out: PathBuf,
    /// Fresh instances of each training map per champion.
    #[arg(long, default_value_t = 200)]
    pub(crate) instances: u32,
}

#[derive(clap::Args)]
pub(crate) struct FiguresArgs {
    /// The runs, as written by `replicate` (or `run --runs --json`).
    #[arg(long, default_value = "results/replicate.json")]
    pub(crate) runs: PathBuf,
    /// Folder for the PNG files.
    #[arg(long, default_value = "results")]
    pub(crate) out: PathBuf,
    /// A TrueType font for the labels.
    #[arg(
        long,
        default_value = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"
    )]
    pub(crate) font: PathBuf,
}

/// Parses a command-line word into one of the configuration's enums by its JSON name
/// (`until-failure` or `until_failure`), so that the option's values are the config
/// file's and are written once, in the library.
pub(crate) fn choice<T: serde::de::DeserializeOwned>(word: &str) -> Result<T, String> {
    serde_json::from_value(serde_json::Value::String(word.replace('-', "_")))
        .map_err(|e| e.to_string())
}

#[derive(clap::Args)]
pub(crate) struct RunArgs {
    /// Seed of the (first) run.
    #[arg(long, required_unless_present = "resume", conflicts_with = "resume")]
    pub(crate) seed: Option<u64>,
    /// Stop a run after this many tournaments if the criterion was not met [default:
    /// 500000, or a resumed run's own limit].
    #[arg(long)]
    pub(crate) max_tournaments: Option<u64>,
    /// Save the run's state here (atomically) every `--checkpoint-every` windows, for
    /// `--resume`. One run only.
    #[arg(long, conflicts_with = "runs")]
    pub(crate) checkpoint: Option<PathBuf>,
    /// Closed windows between checkpoints.
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u64).range(1..))]
    pub(crate) checkpoint_every: u64,
    /// Go on from a checkpoint (its seed, configuration and limit), saving further
    /// checkpoints to the same file unless `--checkpoint` says otherwise. The result is
    /// the one the interrupted run would have had.
    #[arg(long, conflicts_with = "runs")]
    pub(crate) resume: Option<PathBuf>,
    /// Write the result as JSON here.
    #[arg(long)]
    pub(crate) json: Option<PathBuf>,
    /// Number of runs, with seeds seed, seed+1, ...; the JSON then holds `runs` and a
    /// Table-1 `summary`.
    #[arg(long)]
    pub(crate) runs: Option<u64>,
    #[command(flatten)]
    pub(crate) parallel: ParallelArgs,
    #[command(flatten)]
    pub(crate) model: ModelArgs,
}

#[derive(clap::Args)]
pub(crate) struct ReplicateArgs {
    /// Seed of the first run; the others follow it.
    #[arg(long, default_value_t = 1)]
    pub(crate) seed: u64,
    /// Independent runs (the paper's Table 1 has 15).
    #[arg(long, default_value_t = 15)]
    pub(crate) runs: u64,
    /// Stop a run after this many tournaments if the criterion was not met.
    #[arg(long, default_value_t = DEFAULT_MAX_TOURNAMENTS)]
    pub(crate) max_tournaments: u64,
    /// Folder for table1.md, table1.csv and replicate.json.
    #[arg(long, default_value = "results")]
    pub(crate) out: PathBuf,
    #[command(flatten)]
    pub(crate) parallel: ParallelArgs,
    #[command(flatten)]
    pub(crate) model: ModelArgs,
}

#[derive(clap::Args)]
pub(crate) struct ParallelArgs {
    /// Runs evaluated at once (default: one per core). Results do not depend on it.
    #[arg(long)]
    pub(crate) jobs: Option<usize>,
    /// No progress bar.
    #[arg(long, short)]
    pub(crate) quiet: bool,
}

/// The model and GA settings a command line can change.
#[derive(clap::Args)]
pub(crate) struct ModelArgs {
    /// Start from this configuration (JSON, the `params` of a result; missing fields
    /// take their defaults). The options below override it.
    #[arg(long)]
    pub(crate) config: Option<PathBuf>,
    /// The planner the animat steers by: shunting (the paper's) | wavefront.
    #[arg(long, value_parser = choice::<PlannerKind>)]
    pub(crate) planner: Option<PlannerKind>,
    /// What gradient ascent does when no neighbour is clearly more active: move (to
    /// the best anyway) | stay | stay-at-peak (stay only where every neighbour is
    /// clearly less active).
    #[arg(long, value_parser = choice::<Plateau>)]
    pub(crate) plateau: Option<Plateau>,
    /// Which of the equally active best neighbours gradient ascent moves to: first
    /// (clockwise from north) | random (from the episode's own tie stream). Not the
    /// GA's --ties.
    #[arg(long, value_parser = choice::<MoveTies>)]
    pub(crate) move_ties: Option<MoveTies>,
    /// Lateral weight rule: Yang & Meng's mu/d (inverse-distance), or the paper's
    /// literal "distance".
    #[arg(long, value_parser = choice::<WeightRule>)]
    pub(crate) weights: Option<WeightRule>,
    /// What iota 0 on an object class does: conduct activity like grass, or insulate
    /// (held at zero activity).
    #[arg(long, value_parser = choice::<ZeroIota>)]
    pub(crate) iota_zero: Option<ZeroIota>,
    /// Which decision steers a step whose action changed the state: act-then-steer (a
    /// second decision) or one-decision.
    #[arg(long, value_parser = choice::<StepOrder>)]
    pub(crate) step_order: Option<StepOrder>,
    /// Passive decay rate A of the shunting equation.
    #[arg(long)]
    pub(crate) decay: Option<f64>,
    /// Stones per training map.
    #[arg(long)]
    pub(crate) stones: Option<u16>,
    /// Traps per map.
    #[arg(long)]
    pub(crate) traps: Option<u16>,
    /// Moves per episode.
    #[arg(long)]
    pub(crate) step_limit: Option<u32>,
    /// Initial weights are uniform in [-R, R].
    #[arg(long)]
    pub(crate) init_range: Option<f64>,
    /// Animats in the population (the paper's 250).
    #[arg(long)]
    pub(crate) population: Option<usize>,
    /// Evaluate all maps every time (all-maps), or stop at an animat's first failure
    /// (until-failure).
    #[arg(long, value_parser = choice::<Evaluation>)]
    pub(crate) evaluation: Option<Evaluation>,
    /// Play all three maps from the start (all-at-once), or map 1 alone until it is
    /// learnt (staged).
    #[arg(long, value_parser = choice::<Curriculum>)]
    pub(crate) curriculum: Option<Curriculum>,
    /// With all three contestants tied: replace one at random (random), or nobody
    /// (spare-all-tied).
    #[arg(long, value_parser = choice::<Ties>)]
    pub(crate) ties: Option<Ties>,
    /// Give every neuron a bias weight (the paper has none).
    #[arg(long)]
    pub(crate) biases: bool,
}

impl ModelArgs {
    pub(crate) fn config(&self) -> Result<Config> {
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
pub(crate) const DEFAULT_MAX_TOURNAMENTS: u64 = 500_000;

/// More runs than anyone needs, few enough that their seeds and results fit in memory.
pub(crate) const MAX_RUNS: u64 = 100_000;
