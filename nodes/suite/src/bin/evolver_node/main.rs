//! The evolver node: runs the GA and orchestrates episodes over topics.
//!
//! `evolve --eval topics`: every episode goes through the world, decision and planner
//! nodes (any planner that honours the contract serves), with the same result as an
//! in-process run of the same seed. `evolve --eval local`: episodes run in process at
//! full speed; every closed window is published, and every `champion_every` windows
//! the latest champion plays one episode of each training map through the nodes, to be
//! watched and recorded. `demo`: a genome plays maps 1, 2, 3 and the Fig. 5 map through
//! the nodes.

use std::pin::pin;
use std::time::Duration;

use anyhow::{Context, Result};
use clap::{Parser, Subcommand, ValueEnum};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rc_decision::Genome;
use rc_evolver::config::Config;
use rc_evolver::config::TOURNAMENT;
use rc_evolver::evolution::{Checkpoint, Evolution, RunResult, StopReason};
use rc_evolver::remote::{EpisodeKey, report_of, spec_for};
use rc_evolver::rounds::{LOOK_AHEAD, Round};
use rc_evolver::runner::Runner;
use rc_msgs::contract::Topic;
use rc_msgs::parameters::{Described, leaves, nested};
use rc_msgs::rc::WindowStats;
use rc_msgs::standard::std_msgs::Header;
use rc_ros::node::{SuiteNode, run_main, shutdown_signal, start};
use rc_ros::ros2_client::Publisher;
use rc_world::{Instance, MapKind};
use serde::{Deserialize, Serialize};

#[path = "../evolver/files.rs"]
mod files;
mod groups;

use groups::{Patience, Remote, Wanted};

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, ValueEnum)]
#[serde(rename_all = "snake_case")]
enum Eval {
    Topics,
    Local,
}

/// The evolver's settings (its ROS parameters; the command-line flags override them).
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
struct Settings {
    seed: u64,
    max_tournaments: u64,
    eval: Eval,
    /// Local mode: a champion episode through the nodes every this many windows.
    champion_every: u32,
    /// How long an episode may take over topics before it is re-sent.
    episode_timeout_ms: u64,
    /// Re-sends of one episode before the run gives up.
    retries: u32,
    /// How long to wait at start for the world, decision and planner to appear, and
    /// mid-run for a group once none is left in the graph.
    discovery_timeout_ms: u64,
    /// How many nodes must subscribe to the episode specs before the first is sent
    /// (world, decision, planner; 2 when the decision node is a peer that reads no
    /// specs).
    expect_nodes: u32,
    /// The first episode id; 0: microseconds since the Unix epoch, so that a restarted
    /// evolver's ids are above any earlier run's (nodes never go back to a lower id).
    first_episode_id: u64,
    /// The worker groups' namespaces (relative ones under the evolver's); `NS/*`: every
    /// namespace directly under NS in which the graph shows a world; none: the
    /// evolver's own namespace.
    groups: Vec<String>,
    /// How many groups must be ready before the first episode is sent.
    expect_groups: u32,
    /// Over topics, tournaments whose episodes are played ahead on free groups (guessed;
    /// a wrong guess costs episodes, never the result).
    look_ahead: u32,
    /// How often the episodes/s of each group are logged.
    progress_every_ms: u64,
    config: Config,
    /// `--max-tournaments` as given on the command line (it overrides a resumed run's).
    #[serde(skip)]
    max_override: Option<u64>,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            seed: 1,
            max_tournaments: 500_000,
            eval: Eval::Local,
            champion_every: 4,
            episode_timeout_ms: 2_000,
            retries: 30,
            discovery_timeout_ms: 30_000,
            expect_nodes: 3,
            first_episode_id: 0,
            groups: Vec::new(),
            expect_groups: 1,
            look_ahead: LOOK_AHEAD as u32,
            progress_every_ms: 10_000,
            config: Config::default(),
            max_override: None,
        }
    }
}

impl Described for Settings {
    fn descriptions() -> Vec<(String, &'static str)> {
        leaves(&[
            ("seed", "The run's seed: same seed, same run."),
            ("max_tournaments", "The run stops after this many tournaments (or at the criterion)."),
            ("eval", "local: episodes in process, champions through the nodes; topics: every episode through the nodes."),
            ("champion_every", "Local mode: a champion episode through the nodes every this many windows."),
            ("episode_timeout_ms", "An episode over topics without a result within this many milliseconds is re-sent."),
            ("retries", "Re-sends of one episode before the run gives up."),
            ("discovery_timeout_ms", "How long to wait for the world, decision and planner nodes: at start, and mid-run once no group is left."),
            ("expect_nodes", "Nodes of a group that must subscribe to its episode/spec before it is sent one."),
            ("first_episode_id", "The first episode id; 0: microseconds since the Unix epoch."),
            ("groups", "Worker group namespaces (NS/*: every one under NS that the graph shows); []: the evolver's own."),
            ("expect_groups", "Worker groups that must be ready before the first episode is sent."),
            ("look_ahead", "Over topics, tournaments played ahead on free groups (guessed; never changes the result)."),
            ("progress_every_ms", "How often each group's episodes/s are logged."),
        ])
        .chain(nested::<Config>("config"))
        .collect()
    }
}

/// The GA as a ROS 2 node (settings also as `--ros-args -p name:=value`).
#[derive(Parser)]
#[command(name = "evolver_node", version, after_help = rc_ros::node::NODE_ARGS_HELP)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Evolve, with episodes over topics or in process.
    Evolve {
        #[arg(long)]
        eval: Option<Eval>,
        #[arg(long)]
        seed: Option<u64>,
        #[arg(long)]
        max_tournaments: Option<u64>,
        /// Write the run's result (as `evolver run --json` does) here.
        #[arg(long)]
        json: Option<std::path::PathBuf>,
        /// Save the run's state here (atomically) every `--checkpoint-every` windows.
        #[arg(long)]
        checkpoint: Option<std::path::PathBuf>,
        /// Closed windows between checkpoints.
        #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u64).range(1..))]
        checkpoint_every: u64,
        /// Go on from a checkpoint (its seed, configuration and limit; `--max-tournaments`
        /// overrides the limit), checkpointing to the same file unless `--checkpoint`
        /// says otherwise. The result is the one the interrupted run would have had.
        #[arg(long, conflicts_with = "seed")]
        resume: Option<std::path::PathBuf>,
    },
    /// Play a genome on one instance of maps 1, 2, 3 and the Fig. 5 map through the nodes.
    Demo {
        /// A genome JSON file (default: the hand-written bridge builder).
        #[arg(long)]
        genome: Option<std::path::PathBuf>,
        /// Seed of the instances.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Write each episode's result as one JSON line here.
        #[arg(long)]
        json: Option<std::path::PathBuf>,
    },
}

/// The node's name, unless `-r __node:=` renames it.
const NODE_NAME: &str = "evolver";

fn main() -> std::process::ExitCode {
    run_main("evolver_node", run)
}

async fn run() -> Result<()> {
    let (own, ros, mut settings) = start::<Settings>(NODE_NAME)?;
    let cli = Cli::parse_from(own);
    if let Command::Evolve {
        eval,
        seed,
        max_tournaments,
        ..
    } = &cli.command
    {
        settings.eval = eval.unwrap_or(settings.eval);
        settings.seed = seed.unwrap_or(settings.seed);
        settings.max_tournaments = max_tournaments.unwrap_or(settings.max_tournaments);
        settings.max_override = *max_tournaments;
    }
    settings.config.validate()?;
    // Files first: a bad one is reported at once, not after waiting for the suite.
    let genome = match &cli.command {
        Command::Demo { genome, .. } => Some(load_genome(genome.as_deref())?),
        Command::Evolve { .. } => None,
    };
    let start = match &cli.command {
        Command::Evolve {
            resume: Some(path), ..
        } => Some(files::read_checkpoint(path)?),
        _ => None,
    };
    let mut node = SuiteNode::new(NODE_NAME, &ros, &settings)?;
    let windows = node.publisher::<WindowStats>(Topic::Window)?;
    let wanted = Wanted::parse(node.namespace(), &settings.groups)?;
    let first_id = match settings.first_episode_id {
        0 => std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map(|d| d.as_micros() as u64)
            .unwrap_or(1),
        id => id,
    };
    let needs_nodes = !matches!(cli.command, Command::Evolve { .. })
        || settings.eval == Eval::Topics
        || settings.champion_every > 0;
    let mut remote = Remote::new(
        node,
        wanted,
        first_id,
        Patience {
            timeout: Duration::from_millis(settings.episode_timeout_ms),
            retries: settings.retries,
            alone_limit: Duration::from_millis(settings.discovery_timeout_ms),
        },
        settings.expect_nodes as usize,
        Duration::from_millis(settings.progress_every_ms),
    )?;
    if needs_nodes {
        remote
            .wait_for_groups(
                settings.expect_groups.max(1) as usize,
                Duration::from_millis(settings.discovery_timeout_ms),
            )
            .await?;
    }
    let stop = pin!(shutdown_signal());
    let started = std::time::Instant::now();
    let work = async {
        match &cli.command {
            Command::Demo { seed, json, .. } => {
                let genome = genome.as_ref().expect("loaded above for a demo");
                demo(&mut remote, &settings, genome, *seed, json.as_deref()).await?
            }
            Command::Evolve {
                json,
                checkpoint,
                checkpoint_every,
                resume,
                ..
            } => {
                let saving = Saving {
                    path: checkpoint.clone().or_else(|| resume.clone()),
                    every: *checkpoint_every,
                };
                evolve(
                    &mut remote,
                    &windows,
                    &settings,
                    start.clone(),
                    &saving,
                    json.as_deref(),
                )
                .await?
            }
        }
        anyhow::Ok(())
    };
    let interrupted = tokio::select! {
        r = stop => { r?; true }
        r = work => { r?; false }
    };
    let node = &remote.node;
    if interrupted {
        node.info("interrupted");
    }
    node.flush_warnings();
    let (episodes, steps) = (remote.episodes, remote.steps);
    let secs = started.elapsed().as_secs_f64();
    let local = matches!(cli.command, Command::Evolve { .. }) && settings.eval == Eval::Local;
    if local {
        node.info(&format!(
            "{episodes} champion episodes over topics ({steps} steps)"
        ));
    } else {
        // Every second of the run went to episodes over topics: a throughput figure.
        node.info(&format!(
            "over topics: {episodes} episodes, {steps} steps in {secs:.3} s ({:.0} episodes/s, {:.1} us per step){}",
            episodes as f64 / secs.max(1e-9),
            secs * 1e6 / (steps.max(1) as f64),
            cpu_seconds()
                .map(|c| format!("; the evolver's CPU time {c:.2} s"))
                .unwrap_or_default()
        ));
    }
    let groups = remote.per_group();
    if groups.len() > 1 {
        for g in groups {
            node.info(&g);
        }
    }
    Ok(())
}

/// This process's CPU time so far (user and system), where Linux's `/proc` says it.
fn cpu_seconds() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    // The fields after the command name's closing parenthesis; utime and stime are the
    // 14th and 15th of the line, in clock ticks (100 a second on Linux).
    let fields: Vec<&str> = stat.rsplit_once(')')?.1.split_whitespace().collect();
    let ticks: u64 = fields.get(11)?.parse::<u64>().ok()? + fields.get(12)?.parse::<u64>().ok()?;
    Some(ticks as f64 / 100.0)
}

fn load_genome(path: Option<&std::path::Path>) -> Result<Genome> {
    match path {
        None => Ok(Genome::bridge_builder()),
        Some(p) => {
            let text = std::fs::read_to_string(p)
                .with_context(|| format!("cannot read {}", p.display()))?;
            serde_json::from_str(&text).with_context(|| format!("{} is not a genome", p.display()))
        }
    }
}

async fn demo(
    remote: &mut Remote,
    settings: &Settings,
    genome: &Genome,
    seed: u64,
    json: Option<&std::path::Path>,
) -> Result<()> {
    let config = &settings.config;
    let mut lines = String::new();
    for kind in [
        MapKind::Bridged,
        MapKind::Narrow,
        MapKind::Wide,
        MapKind::Dynamic,
    ] {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let instance = Instance::generate(kind, &config.map, &mut rng)?;
        let result = remote
            .run(spec_for(0, &instance, genome, config.episode, seed))
            .await?;
        let (report, path) = report_of(&result).map_err(anyhow::Error::msg)?;
        remote.node.info(&format!(
            "{}: {:?} after {} steps, {} bridge cells",
            kind.name(),
            report.outcome,
            report.steps,
            report.bridges
        ));
        let line =
            serde_json::json!({ "map": kind.name(), "seed": seed, "report": report, "path": path });
        lines.push_str(&line.to_string());
        lines.push('\n');
    }
    if let Some(p) = json {
        std::fs::write(p, lines).with_context(|| format!("cannot write {}", p.display()))?;
    }
    Ok(())
}

/// Where an evolution's checkpoints go, and how often (in closed windows).
struct Saving {
    path: Option<std::path::PathBuf>,
    every: u64,
}

async fn evolve(
    remote: &mut Remote,
    windows: &Publisher<WindowStats>,
    settings: &Settings,
    start: Option<Checkpoint>,
    saving: &Saving,
    json: Option<&std::path::Path>,
) -> Result<()> {
    let (mut evolution, max_tournaments) = match start {
        Some(c) => {
            let limit = c.max_tournaments;
            let e = Evolution::resume(c).context("resuming")?;
            remote.node.info(&format!(
                "resuming seed {} after {} tournaments",
                e.seed(),
                e.tournaments()
            ));
            (e, limit)
        }
        None => (
            Evolution::new(settings.seed, &settings.config)?,
            settings.max_tournaments,
        ),
    };
    // A resumed run's limit and configuration are its checkpoint's, unless the command
    // line gave a limit.
    let max_tournaments = settings.max_override.unwrap_or(max_tournaments);
    let config = &evolution.config().clone();
    let seed = evolution.seed();
    let mut runner = Runner::for_config(config, config.episode)?;
    let mut stopped = if evolution.done() {
        StopReason::Criterion
    } else {
        StopReason::Limit
    };
    let mut closed = evolution.windows().len() as u32;
    let first = match settings.eval {
        Eval::Topics => format!("; the first episode id {}", remote.first_id()),
        Eval::Local => String::new(),
    };
    remote.node.info(&format!(
        "evolving seed {seed} with episodes {:?}{first}",
        settings.eval
    ));
    while !evolution.done() && evolution.tournaments() < max_tournaments {
        let t = evolution.draw();
        let solved = match settings.eval {
            Eval::Local => evolution.evaluate(&t, &mut runner),
            Eval::Topics => {
                let mut round = Round::new(&evolution, &t, settings.look_ahead as usize);
                let mut solved = None;
                remote
                    .play(true, &mut |farm| {
                        let outcome = |e: &EpisodeKey| farm.result(e).map(|p| p.solved);
                        let wanted = round.wanted(&evolution, &t, &outcome, max_tournaments);
                        solved = round.solved(&outcome);
                        solved.is_none().then_some(wanted)
                    })
                    .await?;
                solved.context("a tournament's episode that counts has no result")?
            }
        };
        let applied = evolution.apply(&t, &solved);
        if let Some(w) = applied.closed {
            let msg = WindowStats {
                header: Header::default(),
                seed,
                window: closed,
                tournaments: w.tournaments,
                evaluations: (config.ga.window * TOURNAMENT as u64).min(u32::MAX as u64) as u32,
                maps: MapKind::TRAINING
                    .iter()
                    .map(|k| k.name().to_string())
                    .collect(),
                solved: w.solved.to_vec(),
                solved_all: w.solved_all,
            };
            if let Err(e) = windows.publish(msg) {
                remote
                    .node
                    .warn(&format!("cannot publish window stats: {e:?}"));
            }
            remote.node.info(&format!(
                "{} tournaments: solved {:?} of {}, all three {}",
                w.tournaments,
                w.solved,
                config.ga.window * TOURNAMENT as u64,
                w.solved_all
            ));
            closed += 1;
            if settings.eval == Eval::Local
                && settings.champion_every > 0
                && closed.is_multiple_of(settings.champion_every)
            {
                show_champion(remote, &evolution, config, seed, closed).await?;
            }
            if let Some(path) = &saving.path
                && u64::from(closed).is_multiple_of(saving.every)
            {
                let c = evolution.checkpoint(max_tournaments, counts(settings, &runner));
                files::write_checkpoint(path, &c)?;
            }
        }
        if applied.done {
            stopped = StopReason::Criterion;
        }
    }
    let counts = counts(settings, &runner);
    let result: RunResult = evolution.result(stopped, counts);
    remote.node.info(&format!(
        "stopped ({:?}) after {} tournaments; reached 80%: {:?}; {} specs sent, {} episodes re-sent, {} late or foreign results dropped, {} invalid, {} undecodable",
        result.stopped,
        result.tournaments,
        result.reached_80,
        remote.sent(),
        remote.resent(),
        remote.ignored,
        remote.invalid,
        remote.undecodable
    ));
    if let Some(p) = json {
        let text = serde_json::to_string_pretty(&result)?;
        files::write_atomically(p, &(text + "\n"))?;
    }
    Ok(())
}

/// The settles to report: the in-process runner's in local mode (over topics the
/// planner node settles, and the run reports none).
fn counts(settings: &Settings, runner: &Runner) -> (u64, u64) {
    if settings.eval == Eval::Local {
        runner.settle_counts()
    } else {
        (0, 0)
    }
}

/// The latest champion on a fresh instance of each training map, through the nodes.
/// Its instances come from their own seed (seed, window), so that showing champions
/// changes nothing in the evolution.
async fn show_champion(
    remote: &mut Remote,
    evolution: &Evolution,
    config: &Config,
    seed: u64,
    window: u32,
) -> Result<()> {
    let Some(champion) = evolution.champion() else {
        return Ok(());
    };
    let mut rng = ChaCha8Rng::seed_from_u64(seed.rotate_left(32) ^ u64::from(window));
    for kind in MapKind::TRAINING {
        let instance = Instance::generate(kind, &config.map, &mut rng)?;
        let tie_seed = rng.random();
        let r = remote
            .run(spec_for(0, &instance, champion, config.episode, tie_seed))
            .await?;
        let (report, _) = report_of(&r).map_err(anyhow::Error::msg)?;
        remote.node.info(&format!(
            "champion on {}: {:?} in {} steps",
            kind.name(),
            report.outcome,
            report.steps
        ));
    }
    Ok(())
}
