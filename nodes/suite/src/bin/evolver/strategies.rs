//! `evolver strategies`: which strategy each run's champion plays.

use std::io::Write;

use anyhow::Result;

use crate::cli::StrategiesArgs;
use crate::figures::read_runs;
use crate::files::write_atomically;

pub(crate) fn strategies(args: StrategiesArgs) -> Result<()> {
    use rc_evolver::strategy::classify;
    let runs = read_runs(&args.runs)?;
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
        let mut runner = rc_evolver::runner::Runner::for_config(c, c.episode)?;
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
