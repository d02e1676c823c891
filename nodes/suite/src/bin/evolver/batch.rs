//! Evolving a batch of seeds in process (`run` and `replicate`): in parallel, with a
//! progress bar, and the report and JSON both commands write.

use std::io::Write;
use std::path::PathBuf;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Instant;

use anyhow::{Context, Result, bail};
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use rc_evolver::config::Config;
use rc_evolver::evolution::{Checkpoint, Evolution, RunResult};
use rc_evolver::stats::Summary;
use serde::Serialize;

use crate::cli::{MAX_RUNS, ParallelArgs};
use crate::files::write_checkpoint;

#[derive(Serialize)]
struct MultiRun<'a> {
    runs: &'a [RunResult],
    summary: Summary,
}

pub(crate) fn reached(r: &RunResult) -> String {
    let f = |x: Option<u64>| x.map_or("never".to_string(), |t| t.to_string());
    format!(
        "map1 {}, map2 {}, map3 {}",
        f(r.reached_80[0]),
        f(r.reached_80[1]),
        f(r.reached_80[2])
    )
}

/// Runs finished by [`evolve_seeds`], with what it took.
pub(crate) struct Batch {
    pub(crate) results: Vec<RunResult>,
    pub(crate) seconds: f64,
    pub(crate) jobs: usize,
}

/// Seeds `first, first + 1, ...`, checked.
pub(crate) fn seeds(first: u64, runs: u64) -> Result<Vec<u64>> {
    if !(1..=MAX_RUNS).contains(&runs) {
        bail!("--runs must be between 1 and {MAX_RUNS}, got {runs}");
    }
    (0..runs)
        .map(|i| first.checked_add(i))
        .collect::<Option<_>>()
        .context("--seed + --runs overflows a 64-bit seed")
}

/// A single run's checkpoints: where they go, how often, and the one it starts from.
#[derive(Default)]
pub(crate) struct Checkpointing {
    pub(crate) path: Option<PathBuf>,
    pub(crate) every: u64,
    pub(crate) resume: Option<Checkpoint>,
}

/// Evolves every seed in process, `jobs` at a time, with a progress bar on a terminal.
/// Results come back in seed order, whatever the scheduling.
pub(crate) fn evolve_seeds(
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
                let progress = &mut |p: &rc_evolver::evolution::Progress| {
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
pub(crate) fn report(batch: &Batch, out: &mut impl Write) -> Result<()> {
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

pub(crate) fn multi_run_json(results: &[RunResult]) -> Result<String> {
    let reached: Vec<_> = results.iter().map(|r| r.reached_80).collect();
    Ok(serde_json::to_string_pretty(&MultiRun {
        runs: results,
        summary: Summary::of(&reached),
    })? + "\n")
}
