//! One evolution: a seeded population evolved by 3-animat tournaments until the paper's
//! stopping rule or a tournament limit.
//!
//! A tournament: three distinct animats are drawn; one fresh instance of each training
//! map is generated and shared by the three; each animat is evaluated on the maps
//! (fitness = `fitness_per_map` per map solved); the worst (ties broken at random, see
//! [`Ties`]) is replaced by a child of the other two. [`Curriculum`] says which maps are
//! in play. Every `window` tournaments the solve counts are
//! closed into a [`Window`]; the run stops at the end of the first window in which at
//! least `solved_threshold` evaluations solved all maps.
//!
//! [`Evolution`] keeps the GA apart from how episodes are evaluated: a tournament is
//! drawn with [`Evolution::draw`], its episodes run anywhere (in process with
//! [`Evolution::evaluate`], or over topics), and the outcome applied with
//! [`Evolution::apply`]. [`evolve`] is the in-process loop.

use rand::Rng;
use rand_chacha::ChaCha8Rng;
use rc_decision::{DecisionTable, Genome};
use rc_world::{Instance, MapKind};
use serde::{Deserialize, Serialize};

use crate::config::{Config, ConfigError, Curriculum, Evaluation, TOURNAMENT, Ties};
use crate::ga::{breed, pick_three, random_genome};
use crate::plan::{Outcomes, TournamentPlan};
use crate::runner::Runner;
use crate::stats::Window;
use crate::streams::{Purpose, stream, tie_seed};

/// Why a run stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StopReason {
    /// A window in which `solved_threshold` evaluations solved every map.
    Criterion,
    /// The tournament limit.
    Limit,
}

/// Everything a run produced; its JSON is the output of `evolver run --json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunResult {
    /// The run's seed: with `params`, all that decides it.
    pub seed: u64,
    /// The configuration it ran with.
    pub params: Config,
    /// Tournaments played.
    pub tournaments: u64,
    /// Why it stopped.
    pub stopped: StopReason,
    /// Closed windows only; a partial last window is not reported.
    pub windows: Vec<Window>,
    /// For each map, the tournament count at the end of the first window in which it was
    /// solved `solved_threshold` times; `null` where never.
    pub reached_80: [Option<u64>; 3],
    /// The same for all three maps at once (the stopping rule).
    pub reached_all: Option<u64>,
    /// Landscapes settled (cache misses) over the run, and the sweep pairs they took
    /// (a settle without positive input takes none).
    pub settles: u64,
    /// Sweep pairs of those settles.
    pub settle_sweeps: u64,
    /// The most recent animat that solved all three maps of a tournament, if any.
    pub champion: Option<Genome>,
}

/// One drawn tournament: who meets on which instances.
#[derive(Clone, Debug)]
pub struct Tournament {
    /// Population indices.
    pub contestants: [usize; TOURNAMENT],
    /// One instance per training map, in curriculum order.
    pub instances: Vec<Instance>,
    /// The tie stream of each episode, `[contestant][map]` ([`crate::streams::tie_seed`]).
    pub tie_seeds: [[u64; 3]; TOURNAMENT],
}

/// What applying a tournament did.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Applied {
    /// Each contestant's fitness in this tournament.
    pub fitness: [u32; TOURNAMENT],
    /// Index into the contestants of the one replaced (`None`: all three tied under
    /// [`Ties::SpareAllTied`]).
    pub loser: Option<usize>,
    /// The window this tournament closed, if it closed one.
    pub closed: Option<Window>,
    /// Whether the stopping rule is met.
    pub done: bool,
}

/// A snapshot for progress displays, after every tournament.
#[derive(Clone, Copy, Debug)]
pub struct Progress {
    /// Tournaments so far.
    pub tournaments: u64,
    /// The window being filled.
    pub current: Window,
    /// The last closed window.
    pub last: Option<Window>,
}

/// The state of one evolution.
#[derive(Clone)]
pub struct Evolution {
    seed: u64,
    config: Config,
    genomes: Vec<Genome>,
    tables: Vec<DecisionTable>,
    select: ChaCha8Rng,
    maps: ChaCha8Rng,
    breeding: ChaCha8Rng,
    tournaments: u64,
    windows: Vec<Window>,
    current: Window,
    reached_80: [Option<u64>; 3],
    reached_all: Option<u64>,
    champion: Option<Genome>,
    /// Settles and sweeps done before a resume (added to the evaluator's own counts).
    settle_base: (u64, u64),
}

/// Everything an evolution needs to go on exactly where it was: the population, the
/// random streams' positions and the statistics so far. Its JSON is the file
/// `--checkpoint` writes and `--resume` reads.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Checkpoint {
    /// The file's format; [`Checkpoint::FORMAT`].
    pub format: u32,
    /// The run's seed.
    pub seed: u64,
    /// The run's configuration.
    pub config: Config,
    /// The run's tournament limit, so that a resumed run stops where the original would.
    pub max_tournaments: u64,
    /// Tournaments played.
    pub tournaments: u64,
    /// The population, in order.
    pub genomes: Vec<Genome>,
    /// The contestant-drawing stream, where it is.
    pub select: ChaCha8Rng,
    /// The instance-drawing stream, where it is.
    pub maps: ChaCha8Rng,
    /// The crossover and mutation stream, where it is.
    pub breeding: ChaCha8Rng,
    /// Windows closed so far.
    pub windows: Vec<Window>,
    /// The window being filled.
    pub current: Window,
    /// As [`RunResult::reached_80`], so far.
    pub reached_80: [Option<u64>; 3],
    /// As [`RunResult::reached_all`], so far.
    pub reached_all: Option<u64>,
    /// As [`RunResult::champion`], so far.
    pub champion: Option<Genome>,
    /// Settles so far.
    pub settles: u64,
    /// Their sweep pairs.
    pub settle_sweeps: u64,
}

impl Checkpoint {
    /// The format this version writes and reads.
    pub const FORMAT: u32 = 1;
}

/// Why a checkpoint cannot be resumed.
#[derive(Debug, thiserror::Error)]
pub enum ResumeError {
    /// Written by a version with another format.
    #[error("checkpoint format {0} is not {FORMAT} (written by another version)", FORMAT = Checkpoint::FORMAT)]
    Format(u32),
    /// Its configuration is refused.
    #[error("checkpoint configuration")]
    Config(#[from] ConfigError),
    /// Its parts do not fit together (say, the population's size and the config's).
    #[error("checkpoint is inconsistent: {0}")]
    Inconsistent(String),
}

impl Evolution {
    /// A random initial population (weights uniform in `[-init_range, init_range]`).
    pub fn new(seed: u64, config: &Config) -> Result<Evolution, ConfigError> {
        config.validate()?;
        let mut rng = stream(seed, Purpose::Population);
        let genomes = (0..config.ga.population)
            .map(|_| random_genome(config.network, &config.ga, &mut rng))
            .collect();
        Evolution::with_population(seed, config, genomes)
    }

    /// A given initial population (its size overrides `ga.population`).
    pub fn with_population(
        seed: u64,
        config: &Config,
        genomes: Vec<Genome>,
    ) -> Result<Evolution, ConfigError> {
        let mut config = config.clone();
        config.ga.population = genomes.len();
        config.validate()?;
        if let Some(g) = genomes.iter().find(|g| g.shape() != config.network) {
            return Err(ConfigError::Ga {
                name: "population",
                value: format!("{:?}", g.shape()),
                why: "every genome must have the configured network shape",
            });
        }
        Ok(Evolution {
            seed,
            tables: genomes.iter().map(DecisionTable::new).collect(),
            genomes,
            select: stream(seed, Purpose::Selection),
            maps: stream(seed, Purpose::Maps),
            breeding: stream(seed, Purpose::Breeding),
            config,
            tournaments: 0,
            windows: Vec::new(),
            current: Window::default(),
            reached_80: [None; 3],
            reached_all: None,
            champion: None,
            settle_base: (0, 0),
        })
    }

    /// The state after the last applied tournament; `settle_counts` are the evaluator's
    /// since this evolution was made or resumed (as for [`Evolution::result`]).
    pub fn checkpoint(&self, max_tournaments: u64, settle_counts: (u64, u64)) -> Checkpoint {
        let (settles, settle_sweeps) = self.settle_total(settle_counts);
        Checkpoint {
            format: Checkpoint::FORMAT,
            seed: self.seed,
            config: self.config.clone(),
            max_tournaments,
            tournaments: self.tournaments,
            genomes: self.genomes.clone(),
            select: self.select.clone(),
            maps: self.maps.clone(),
            breeding: self.breeding.clone(),
            windows: self.windows.clone(),
            current: self.current,
            reached_80: self.reached_80,
            reached_all: self.reached_all,
            champion: self.champion.clone(),
            settles,
            settle_sweeps,
        }
    }

    /// Goes on from a checkpoint: the rest of the run is the one the checkpointed run
    /// would have had.
    pub fn resume(c: Checkpoint) -> Result<Evolution, ResumeError> {
        if c.format != Checkpoint::FORMAT {
            return Err(ResumeError::Format(c.format));
        }
        let bad = |why: String| Err(ResumeError::Inconsistent(why));
        if c.genomes.len() != c.config.ga.population {
            return bad(format!(
                "{} genomes for a population of {}",
                c.genomes.len(),
                c.config.ga.population
            ));
        }
        if c.windows.len() as u64 != c.tournaments / c.config.ga.window.max(1) {
            return bad(format!(
                "{} windows after {} tournaments of windows of {}",
                c.windows.len(),
                c.tournaments,
                c.config.ga.window
            ));
        }
        let mut e = Evolution::with_population(c.seed, &c.config, c.genomes)?;
        e.select = c.select;
        e.maps = c.maps;
        e.breeding = c.breeding;
        e.tournaments = c.tournaments;
        e.windows = c.windows;
        e.current = c.current;
        e.reached_80 = c.reached_80;
        e.reached_all = c.reached_all;
        e.champion = c.champion;
        e.settle_base = (c.settles, c.settle_sweeps);
        Ok(e)
    }

    fn settle_total(&self, (settles, sweeps): (u64, u64)) -> (u64, u64) {
        (self.settle_base.0 + settles, self.settle_base.1 + sweeps)
    }

    /// Whether the stopping rule has been met (a resumed finished run has nothing to do).
    pub fn done(&self) -> bool {
        self.reached_all.is_some()
    }

    /// The configuration it runs with.
    pub fn config(&self) -> &Config {
        &self.config
    }

    /// Its seed.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// The windows closed so far.
    pub fn windows(&self) -> &[Window] {
        &self.windows
    }

    /// The population, in order.
    pub fn genomes(&self) -> &[Genome] {
        &self.genomes
    }

    /// Animat `index`'s decision table.
    pub fn table(&self, index: usize) -> &DecisionTable {
        &self.tables[index]
    }

    /// The most recent animat that solved all three maps of a tournament.
    pub fn champion(&self) -> Option<&Genome> {
        self.champion.as_ref()
    }

    /// Tournaments played.
    pub fn tournaments(&self) -> u64 {
        self.tournaments
    }

    /// Draws the next tournament's contestants, instances and tie streams (the latter
    /// numbered by the tournaments applied so far: apply one before drawing the next).
    pub fn draw(&mut self) -> Tournament {
        let contestants = pick_three(self.genomes.len(), &mut self.select);
        let instances = MapKind::TRAINING
            .iter()
            .map(|&kind| {
                Instance::generate(kind, &self.config.map, &mut self.maps)
                    .expect("the map config was validated")
            })
            .collect();
        let tie_seeds = std::array::from_fn(|c| {
            std::array::from_fn(|m| tie_seed(self.seed, self.tournaments, c, m))
        });
        Tournament {
            contestants,
            instances,
            tie_seeds,
        }
    }

    /// How many of a tournament's instances (in curriculum order) are played now: all
    /// three, or under [`Curriculum::Staged`] only map 1 until it has been learnt.
    pub fn maps_in_play(&self) -> usize {
        match self.config.ga.curriculum {
            Curriculum::Staged if self.reached_80[0].is_none() => 1,
            _ => MapKind::TRAINING.len(),
        }
    }

    /// Whether an animat's remaining maps are skipped after it fails one
    /// ([`Evaluation::UntilFailure`]).
    pub fn stops_at_failure(&self) -> bool {
        self.config.ga.evaluation == Evaluation::UntilFailure
    }

    /// Runs a tournament's episodes in process: `solved[c][m]` for contestant `c` and map
    /// `m`. Maps out of play, and under [`Evaluation::UntilFailure`] maps after a
    /// failure, are not run (and count as unsolved).
    pub fn evaluate(&self, t: &Tournament, runner: &mut Runner) -> [[bool; 3]; TOURNAMENT] {
        runner.forget();
        let plan = self.plan();
        let mut known: Outcomes = [[None; 3]; TOURNAMENT];
        for (c, m) in plan.episodes() {
            if plan.counts(&known, c, m) {
                let who = t.contestants[c];
                let report =
                    runner.run(&t.instances[m], &self.tables[who], t.tie_seeds[c][m], None);
                known[c][m] = Some(report.outcome.solved());
            }
        }
        plan.solved(&known)
            .expect("every episode that counts was played")
    }

    /// The episodes the next tournament plays and how they make its result
    /// ([`Self::evaluate`] plays them in order; over topics they may run at once).
    pub fn plan(&self) -> TournamentPlan {
        TournamentPlan {
            maps: self.maps_in_play(),
            until_failure: self.stops_at_failure(),
        }
    }

    /// Scores a tournament, replaces its worst animat by a child of the other two, and
    /// updates the statistics.
    pub fn apply(&mut self, t: &Tournament, solved: &[[bool; 3]; TOURNAMENT]) -> Applied {
        let ga = self.config.ga;
        let mut fitness = [0u32; TOURNAMENT];
        for (c, maps) in solved.iter().enumerate() {
            for (m, &s) in maps.iter().enumerate() {
                if s {
                    self.current.solved[m] += 1;
                    fitness[c] += ga.fitness_per_map;
                }
            }
            if maps.iter().all(|&s| s) {
                self.current.solved_all += 1;
                self.champion = Some(self.genomes[t.contestants[c]].clone());
            }
        }
        // The worst, ties broken at random (a draw only when there is a tie).
        let low = *fitness.iter().min().expect("three contestants");
        let tied: Vec<usize> = (0..TOURNAMENT).filter(|&i| fitness[i] == low).collect();
        let loser = if tied.len() == TOURNAMENT && ga.ties == Ties::SpareAllTied {
            None
        } else if tied.len() == 1 {
            Some(tied[0])
        } else {
            Some(tied[self.select.random_range(0..tied.len())])
        };
        if let Some(loser) = loser {
            let parents: Vec<usize> = (0..TOURNAMENT)
                .filter(|&i| i != loser)
                .map(|i| t.contestants[i])
                .collect();
            let child = breed(
                &self.genomes[parents[0]],
                &self.genomes[parents[1]],
                &ga,
                &mut self.breeding,
            );
            let replaced = t.contestants[loser];
            self.tables[replaced] = DecisionTable::new(&child);
            self.genomes[replaced] = child;
        }
        self.tournaments += 1;

        let mut closed = None;
        let mut done = false;
        if self.tournaments.is_multiple_of(ga.window) {
            let mut w = std::mem::take(&mut self.current);
            w.tournaments = self.tournaments;
            for (reached, &n) in self.reached_80.iter_mut().zip(&w.solved) {
                if reached.is_none() && n >= ga.solved_threshold {
                    *reached = Some(self.tournaments);
                }
            }
            if w.solved_all >= ga.solved_threshold {
                self.reached_all.get_or_insert(self.tournaments);
                done = true;
            }
            self.windows.push(w);
            closed = Some(w);
        }
        Applied {
            fitness,
            loser,
            closed,
            done,
        }
    }

    /// Where it is, for a progress display.
    pub fn progress(&self) -> Progress {
        Progress {
            tournaments: self.tournaments,
            current: self.current,
            last: self.windows.last().copied(),
        }
    }

    /// The run's result; `settle_counts` are the evaluator's (settles, sweep pairs), as
    /// [`Runner::settle_counts`] gives them (zero when episodes ran elsewhere).
    pub fn result(&self, stopped: StopReason, settle_counts: (u64, u64)) -> RunResult {
        let (settles, settle_sweeps) = self.settle_total(settle_counts);
        RunResult {
            seed: self.seed,
            params: self.config.clone(),
            tournaments: self.tournaments,
            stopped,
            windows: self.windows.clone(),
            reached_80: self.reached_80,
            reached_all: self.reached_all,
            settles,
            settle_sweeps,
            champion: self.champion.clone(),
        }
    }

    /// Runs in process until the stopping rule or `max_tournaments`; `progress` is
    /// called after every tournament.
    pub fn run(
        &mut self,
        max_tournaments: u64,
        progress: &mut dyn FnMut(&Progress),
    ) -> Result<RunResult, ConfigError> {
        self.run_checkpointed(max_tournaments, progress, 0, &mut |_| Ok(()))
            .map_err(|e| match e {
                RunError::Config(c) => c,
                RunError::Checkpoint(_) => unreachable!("the no-op saver never fails"),
            })
    }

    /// As [`Evolution::run`], handing `save` a checkpoint after every `every` closed
    /// windows (never when `every` is 0). A run resumed from one of them ends with the
    /// same result as this one.
    pub fn run_checkpointed(
        &mut self,
        max_tournaments: u64,
        progress: &mut dyn FnMut(&Progress),
        every: u64,
        save: &mut dyn FnMut(&Checkpoint) -> Result<(), String>,
    ) -> Result<RunResult, RunError> {
        let c = &self.config;
        let mut runner =
            Runner::for_config(c, c.episode).map_err(|e| RunError::Config(e.into()))?;
        let mut stopped = if self.done() {
            StopReason::Criterion
        } else {
            StopReason::Limit
        };
        while !self.done() && self.tournaments < max_tournaments {
            let t = self.draw();
            let solved = self.evaluate(&t, &mut runner);
            let applied = self.apply(&t, &solved);
            progress(&self.progress());
            if applied.done {
                stopped = StopReason::Criterion;
            }
            if applied.closed.is_some()
                && every > 0
                && (self.windows.len() as u64).is_multiple_of(every)
            {
                save(&self.checkpoint(max_tournaments, runner.settle_counts()))
                    .map_err(RunError::Checkpoint)?;
            }
        }
        Ok(self.result(stopped, runner.settle_counts()))
    }
}

/// Why an in-process run stopped early.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// The configuration is refused.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// A checkpoint could not be written.
    #[error("writing a checkpoint: {0}")]
    Checkpoint(String),
}

/// One in-process evolution from a random population.
pub fn evolve(
    seed: u64,
    config: &Config,
    max_tournaments: u64,
    progress: &mut dyn FnMut(&Progress),
) -> Result<RunResult, ConfigError> {
    Evolution::new(seed, config)?.run(max_tournaments, progress)
}
