//! Bag tools: `bag info BAG`, `bag recover IN OUT`.

use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use clap::{Parser, Subcommand};
use rc_recorder::inspect::{read_info, salvage};

/// Tools for the suite's rosbag2 bags (MCAP).
#[derive(Parser)]
#[command(name = "bag", version)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Topics, types, counts, duration, and the episodes with their outcomes.
    Info {
        /// A bag directory or its .mcap file.
        bag: PathBuf,
    },
    /// Copy every message of the complete chunks of a damaged or truncated bag (a
    /// recorder killed mid-write) into a new bag that opens.
    Recover {
        /// The damaged bag directory or .mcap file.
        input: PathBuf,
        /// The new bag directory (must not exist yet).
        output: PathBuf,
    },
}

/// The .mcap file of a bag directory (or the file itself).
fn mcap_file(bag: &Path) -> Result<PathBuf> {
    if bag.is_file() {
        return Ok(bag.to_path_buf());
    }
    let mut files: Vec<PathBuf> = std::fs::read_dir(bag)
        .with_context(|| format!("cannot read the bag directory {}", bag.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "mcap"))
        .collect();
    files.sort();
    match files.len() {
        0 => bail!("{} holds no .mcap file", bag.display()),
        1 => Ok(files.remove(0)),
        n => bail!("{} holds {n} .mcap files; name one", bag.display()),
    }
}

fn main() -> Result<()> {
    match Cli::parse().command {
        Command::Info { bag } => {
            let file = mcap_file(&bag)?;
            let bytes =
                std::fs::read(&file).with_context(|| format!("cannot read {}", file.display()))?;
            let info = read_info(&bytes);
            println!("file:     {} ({} bytes)", file.display(), bytes.len());
            println!("messages: {}", info.messages);
            println!(
                "duration: {:.3} s",
                info.end_ns.saturating_sub(info.start_ns) as f64 / 1e9
            );
            println!("topics:");
            let width = info.topics.iter().map(|t| t.name.len()).max().unwrap_or(0);
            for t in &info.topics {
                println!("  {:width$}  {:>7}  {}", t.name, t.messages, t.type_name);
            }
            if !info.episodes.is_empty() {
                println!("episodes:");
                for e in &info.episodes {
                    println!(
                        "  {:>20}  {:<9}  {:>3} steps  {} bridge cells  ({})",
                        e.episode_id, e.outcome, e.steps, e.bridges, e.topic
                    );
                }
            }
            if let Some(why) = info.stopped {
                println!("damaged:  reading stopped {why}; `bag recover` salvages what was read");
            }
        }
        Command::Recover { input, output } => {
            let file = mcap_file(&input)?;
            let bytes =
                std::fs::read(&file).with_context(|| format!("cannot read {}", file.display()))?;
            if output.exists() {
                bail!("{} exists; recover into a new directory", output.display());
            }
            std::fs::create_dir_all(&output)
                .with_context(|| format!("cannot create {}", output.display()))?;
            let name = output
                .file_name()
                .and_then(|n| n.to_str())
                .context("the output directory needs a name")?;
            let out_file = format!("{name}_0.mcap");
            let out = File::create(output.join(&out_file))?;
            let (meta, stopped) = salvage(&bytes, BufWriter::new(out), &out_file)?;
            std::fs::write(output.join("metadata.yaml"), meta.to_yaml())?;
            println!(
                "recovered {} messages on {} topics into {}",
                meta.message_count(),
                meta.topics.len(),
                output.display()
            );
            match stopped {
                Some(why) => println!("the input was damaged: reading stopped {why}"),
                None => println!("the input was complete"),
            }
        }
    }
    Ok(())
}
