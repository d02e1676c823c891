//! One evolution: a seeded population evolved by 3-animat tournaments until the paper's
//! stopping rule or a tournament limit.
//!
//! A tournament: three distinct animats are drawn; one fresh instance of each training
//! map is generated and shared by the three; each animat is evaluated on the maps
//! (fitness = `fitness_per_map` per map solved); the worst (ties broken at random) is
//! replaced by a child of the other two. Every `window` tournaments the solve counts are
//! closed into a [`Window`]; the run stops at the end of the first window in which at
//! least `solved_threshold` evaluations solved all maps.

use rand::Rng;
use rc_decision::{DecisionTable, Genome};
use rc_world::{Instance, MapKind};
use serde::{Deserialize, Serialize};

use crate::config::{Config, ConfigError, Evaluation, TOURNAMENT};
use crate::ga::{breed, pick_three, random_genome};
use crate::runner::Runner;
use crate::stats::Window;
use crate::streams::{Purpose, stream};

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
    pub seed: u64,
    pub params: Config,
    pub tournaments: u64,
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
    pub settle_sweeps: u64,
    /// The most recent animat that solved all three maps of a tournament, if any.
    pub champion: Option<Genome>,
}

/// A snapshot for progress displays, after every tournament.
#[derive(Clone, Copy, Debug)]
pub struct Progress {
    pub tournaments: u64,
    /// The window being filled.
    pub current: Window,
    /// The last closed window.
    pub last: Option<Window>,
}

/// Runs one evolution. `progress` is called after every tournament.
pub fn evolve(
    seed: u64,
    config: &Config,
    max_tournaments: u64,
    progress: &mut dyn FnMut(&Progress),
) -> Result<RunResult, ConfigError> {
    config.validate()?;
    let ga = &config.ga;
    let mut population_rng = stream(seed, Purpose::Population);
    let mut select = stream(seed, Purpose::Selection);
    let mut maps = stream(seed, Purpose::Maps);
    let mut breeding = stream(seed, Purpose::Breeding);

    let mut genomes: Vec<Genome> = (0..ga.population)
        .map(|_| random_genome(config.network, ga, &mut population_rng))
        .collect();
    let mut tables: Vec<DecisionTable> = genomes.iter().map(DecisionTable::new).collect();
    let mut runner = Runner::new(
        config.map.width,
        config.map.height,
        config.shunting,
        config.episode,
    )?;

    let mut windows = Vec::new();
    let mut current = Window::default();
    let mut reached_80 = [None; 3];
    let mut reached_all = None;
    let mut champion = None;
    let mut tournaments = 0;
    let mut stopped = StopReason::Limit;

    while tournaments < max_tournaments {
        let contestants = pick_three(ga.population, &mut select);
        let mut instances = Vec::with_capacity(3);
        for kind in MapKind::TRAINING {
            instances.push(Instance::generate(kind, &config.map, &mut maps)?);
        }
        runner.forget();
        let mut fitness = [0u32; TOURNAMENT];
        let mut solved_all_by = None;
        for (slot, &who) in contestants.iter().enumerate() {
            let mut all = true;
            for (m, instance) in instances.iter().enumerate() {
                if !all && ga.evaluation == Evaluation::UntilFailure {
                    break;
                }
                let solved = runner.run(instance, &tables[who], None).outcome.solved();
                if solved {
                    current.solved[m] += 1;
                    fitness[slot] += ga.fitness_per_map;
                } else {
                    all = false;
                }
            }
            if all {
                current.solved_all += 1;
                solved_all_by = Some(who);
            }
        }
        if let Some(who) = solved_all_by {
            champion = Some(genomes[who].clone());
        }

        // The worst, ties broken at random (a draw only when there is a tie).
        let low = *fitness.iter().min().expect("three contestants");
        let tied: Vec<usize> = (0..TOURNAMENT).filter(|&i| fitness[i] == low).collect();
        let loser = if tied.len() == 1 {
            tied[0]
        } else {
            tied[select.random_range(0..tied.len())]
        };
        let parents: Vec<usize> = (0..TOURNAMENT)
            .filter(|&i| i != loser)
            .map(|i| contestants[i])
            .collect();
        let child = breed(
            &genomes[parents[0]],
            &genomes[parents[1]],
            ga,
            &mut breeding,
        );
        let replaced = contestants[loser];
        tables[replaced] = DecisionTable::new(&child);
        genomes[replaced] = child;
        tournaments += 1;

        let mut closed = None;
        if tournaments % ga.window == 0 {
            current.tournaments = tournaments;
            for (reached, &solved) in reached_80.iter_mut().zip(&current.solved) {
                if reached.is_none() && solved >= ga.solved_threshold {
                    *reached = Some(tournaments);
                }
            }
            windows.push(current);
            closed = Some(current);
            current = Window::default();
        }
        progress(&Progress {
            tournaments,
            current,
            last: windows.last().copied(),
        });
        if let Some(w) = closed {
            if w.solved_all >= ga.solved_threshold {
                reached_all = Some(tournaments);
                stopped = StopReason::Criterion;
                break;
            }
        }
    }
    let (settles, settle_sweeps) = runner.settle_counts();
    Ok(RunResult {
        seed,
        params: config.clone(),
        tournaments,
        stopped,
        windows,
        reached_80,
        reached_all,
        settles,
        settle_sweeps,
        champion,
    })
}
