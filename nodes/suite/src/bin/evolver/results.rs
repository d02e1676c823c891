//! `evolver results`: every table and figure of the docs, by chaining the other
//! subcommands.

use anyhow::Result;
use rc_evolver::study::{CHOICES, DRAWN, FRESH_SEED};

use crate::cli::ResultsArgs;
use crate::sub;

pub(crate) fn results(args: ResultsArgs) -> Result<()> {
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
