//! `evolver anatomy`: one run's population window by window, and what single table
//! change would unlock its final modal table (a Markdown report).

use std::fmt::Write as _;
use std::path::Path;

use anyhow::{Context, Result};
use rc_core::{Class, Percept};
use rc_evolver::anatomy::{Census, Tracker, describe, modal_table, single_changes};
use rc_evolver::config::Config;
use rc_evolver::evolution::Evolution;
use rc_evolver::runner::Runner;
use rc_evolver::strategy::correct_entries;

use crate::cli::AnatomyArgs;

/// `evolver anatomy`: the report into `--out` (default `results/anatomy/seed-<S>.md`).
pub fn command(args: AnatomyArgs, command: &str) -> Result<()> {
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| format!("results/anatomy/seed-{}.md", args.seed).into());
    let request = Report {
        seed: args.seed,
        tournaments: args.max_tournaments,
        every: args.every,
        instances: args.instances,
        command,
    };
    write(&args.model.config()?, &request, &out)?;
    println!("wrote {}", out.display());
    Ok(())
}

/// What the report is of, from the command line.
pub struct Report<'a> {
    pub seed: u64,
    pub tournaments: u64,
    /// Windows between census rows.
    pub every: u64,
    pub instances: u32,
    pub command: &'a str,
}

fn state_name(s: Percept) -> String {
    let class = match s.class {
        Class::Grass => "grass",
        Class::Resource => "resource",
        Class::Stone => "stone",
        Class::Water => "water",
        Class::Trap => "trap",
    };
    format!("{class}, {}", if s.carrying { "carrying" } else { "empty" })
}

fn yes(entries: [bool; 4]) -> String {
    entries.map(|e| if e { "y" } else { "n" }).concat()
}

fn census_row(c: &Census, population: usize) -> String {
    let life = c
        .better_mean_life
        .map_or("-".to_string(), |l| format!("{l:.0}"));
    let oldest = c.better_oldest.map_or("-".to_string(), |o| o.to_string());
    format!(
        "| {} | {} / {} / {} | {} | {} ({}) | {} / {} / {} / {} | {} of {population} | {} / {} / {} | {} ({life}) | {oldest} |\n",
        c.tournaments,
        c.solved[0],
        c.solved[1],
        c.solved[2],
        c.distinct,
        c.modal_count,
        yes(c.modal_entries),
        c.with_entry[0],
        c.with_entry[1],
        c.with_entry[2],
        c.with_entry[3],
        c.correct,
        c.births,
        c.novel,
        c.better,
        c.better_died,
    )
}

/// Runs the seed to its stopping rule or `tournaments`, and writes the report to `out`.
pub fn write(config: &Config, r: &Report, out: &Path) -> Result<()> {
    let mut evolution = Evolution::new(r.seed, config)?;
    let mut runner = Runner::for_config(config, config.episode)?;
    let mut tracker = Tracker::new(&evolution);
    let population = evolution.genomes().len();
    let mut md = format!(
        "# Anatomy of seed {}\n\nMade by `{}`. Every {} windows: the window's solves of \
         maps 1 / 2 / 3 (of {}); distinct decision tables in the population; animats with \
         the most common table (its correct entries: seek stones avoiding water and traps, \
         pick up, carry to the resource ignoring water, put down on water, y or n); \
         animats with each correct entry, and with all four; children born since the last \
         row, those whose table differs from both parents' (novel), and novel ones with \
         more correct entries than both parents (better); better children replaced since \
         the last row (their mean life in tournaments); the oldest better child alive.\n\n\
         | tournaments | solved | tables | modal | with each entry | correct | born / novel / better | better died (life) | oldest better |\n\
         |---|---|---|---|---|---|---|---|---|\n",
        r.seed,
        r.command,
        r.every,
        config.ga.window * 3,
    );
    let mut windows = 0u64;
    while !evolution.done() && evolution.tournaments() < r.tournaments {
        let t = evolution.draw();
        let solved = evolution.evaluate(&t, &mut runner);
        let applied = evolution.apply(&t, &solved);
        tracker.applied(&evolution, &t, &applied);
        if let Some(w) = applied.closed {
            windows += 1;
            if windows.is_multiple_of(r.every) || applied.done {
                let c = tracker.census(&evolution, &w);
                md.push_str(&census_row(&c, population));
            }
        }
    }
    let modal = modal_table(&evolution);
    let _ = write!(
        md,
        "\nStopped after {} tournaments ({}).\n\n## The modal table at the end\n\n\
         Correct entries: {}.\n\n| state | decision |\n|---|---|\n",
        evolution.tournaments(),
        if evolution.done() {
            "the paper's criterion"
        } else {
            "the tournament limit"
        },
        yes(correct_entries(&modal)),
    );
    for (s, d) in modal.iter() {
        let _ = writeln!(md, "| {} | {} |", state_name(s), describe(&d));
    }
    let (base, variants) = single_changes(&modal, &mut runner, &config.map, r.instances, r.seed);
    let _ = write!(
        md,
        "\n## Single-entry changes\n\nThe modal table and each of its {} single-entry \
         variants on the same {} fresh instances of each map: the table solves {} / {} / {}; \
         the ten variants that solve most of maps 2 and 3:\n\n\
         | state | decision instead of | solved maps 1 / 2 / 3 |\n|---|---|---|\n",
        variants.len(),
        r.instances,
        base[0],
        base[1],
        base[2],
    );
    for v in variants.iter().take(10) {
        let _ = writeln!(
            md,
            "| {} | {} (was {}) | {} / {} / {} |",
            state_name(v.state),
            describe(&v.decision),
            describe(&modal.get(v.state)),
            v.solved[0],
            v.solved[1],
            v.solved[2]
        );
    }
    if let Some(dir) = out.parent() {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    std::fs::write(out, md).with_context(|| format!("writing {}", out.display()))?;
    Ok(())
}
