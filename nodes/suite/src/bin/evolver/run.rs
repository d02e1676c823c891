//! `evolver run`: one evolution, or several consecutive seeds, with checkpoints.

use std::io::Write;

use anyhow::{Result, bail};
use rc_evolver::config::Config;

use crate::batch::{Checkpointing, evolve_seeds, multi_run_json, report, seeds};
use crate::cli::{DEFAULT_MAX_TOURNAMENTS, RunArgs};
use crate::files::{read_checkpoint, write_atomically};

pub(crate) fn run(args: RunArgs) -> Result<()> {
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
