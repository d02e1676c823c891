//! `evolver replicate`: independent runs and Table 1 beside the paper's.

use std::io::Write;

use anyhow::Result;
use rc_evolver::stats::Summary;
use rc_evolver::table1;

use crate::batch::{Checkpointing, evolve_seeds, multi_run_json, report, seeds};
use crate::cli::ReplicateArgs;
use crate::files::write_atomically;

pub(crate) fn replicate(args: ReplicateArgs, command: &str) -> Result<()> {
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
