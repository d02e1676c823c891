//! `evolver`: evolves decision networks for the river-crossing task, in process, and
//! makes the tables and figures of the docs. One module per subcommand; the options are
//! in [`cli`].

use anyhow::Result;
use clap::Parser;

mod anatomy;
mod batch;
mod cli;
mod figures;
mod files;
mod replicate;
mod results;
mod run;
mod strategies;

use cli::{Cli, Command};

fn main() -> Result<()> {
    let command = std::iter::once("evolver".to_string())
        .chain(std::env::args().skip(1))
        .collect::<Vec<_>>()
        .join(" ");
    dispatch(Cli::parse(), command)
}

/// Runs a parsed command; `command` is its command line, recorded in what it writes.
fn dispatch(cli: Cli, command: String) -> Result<()> {
    match cli.command {
        Command::Run(args) => run::run(args),
        Command::Replicate(args) => replicate::replicate(args, &command),
        Command::Figures(args) => figures::command(args),
        Command::Strategies(args) => strategies::strategies(args),
        Command::Anatomy(args) => anatomy::command(args, &command),
        Command::Results(args) => results::results(args),
    }
}

/// Runs one `evolver` command line given as words (the subcommands `results` chains).
pub(crate) fn sub(words: &[String]) -> Result<()> {
    let mut argv = vec!["evolver".to_string()];
    argv.extend(words.iter().cloned());
    let cli =
        Cli::try_parse_from(&argv).map_err(|e| anyhow::anyhow!("{}: {e}", words.join(" ")))?;
    dispatch(cli, argv.join(" "))
}
