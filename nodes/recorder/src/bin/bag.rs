//! Bag tools: `bag info BAG`, `bag recover IN OUT`, `bag play BAG`.

use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};

use std::time::{Duration, Instant};

use anyhow::{Context, Result, anyhow, bail};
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
    /// Publish the bag's messages again on their topics (the recorded `/clock`, the
    /// suite's simulated time, included), at the recorded pace times `--rate`.
    Play {
        bag: PathBuf,
        /// Speed: 2 plays twice as fast; 0 as fast as possible.
        #[arg(long, default_value_t = 1.0)]
        rate: f64,
        /// Wait this long for subscribers to discover the topics before playing.
        #[arg(long, default_value_t = 1000)]
        wait_ms: u64,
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
        Command::Play { bag, rate, wait_ms } => {
            if !(rate >= 0.0 && rate.is_finite()) {
                bail!("--rate {rate} must be a finite number, 0 or more");
            }
            let file = mcap_file(&bag)?;
            let bytes =
                std::fs::read(&file).with_context(|| format!("cannot read {}", file.display()))?;
            play(&bytes, rate, Duration::from_millis(wait_ms))?;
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

/// Publishes every readable message of the file in log-time order.
fn play(bytes: &[u8], rate: f64, wait: Duration) -> Result<()> {
    use rc_ros::raw::{RawCdr, RawWriterAdapter, dds_type_name};
    use rc_ros::ros2_client::dds::rustdds::{QosPolicies, TopicKind};

    let mut messages: Vec<(usize, u64, Vec<u8>)> = Vec::new();
    let mut topics: Vec<(String, String)> = Vec::new();
    let info = rc_recorder::inspect::for_each_message(bytes, |topic, ty, log_ns, cdr| {
        let i = match topics.iter().position(|(t, _)| t == topic) {
            Some(i) => i,
            None => {
                topics.push((topic.to_string(), ty.to_string()));
                topics.len() - 1
            }
        };
        messages.push((i, log_ns, cdr.to_vec()));
    });
    if let Some(why) = &info.stopped {
        eprintln!("bag play: the file is damaged (reading stopped {why}); playing what was read");
    }
    messages.sort_by_key(|&(_, t, _)| t);
    let rt = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()?;
    rt.block_on(async {
        let (ctx, domain, _) = rc_ros::node::context()?;
        let participant = ctx.domain_participant();
        let publisher = participant
            .create_publisher(&QosPolicies::qos_none())
            .map_err(|e| anyhow!("cannot create a publisher: {e:?}"))?;
        let qos = rc_ros::ros2_client::QosProfile::publisher_default()
            .reliability_reliable(rc_ros::ros2_client::qos::WhenFull::DEFAULT)
            .history(rc_ros::ros2_client::qos::History::KeepLast { depth: 64 });
        let dds_qos: QosPolicies = (&qos).into();
        let mut writers = Vec::new();
        for (name, ty) in &topics {
            let dds_type =
                dds_type_name(ty).ok_or_else(|| anyhow!("{name}: {ty:?} is not a message type"))?;
            let topic = participant
                .create_topic(format!("rt{name}"), dds_type, &dds_qos, TopicKind::NoKey)
                .map_err(|e| anyhow!("cannot open {name}: {e:?}"))?;
            let w = publisher
                .create_datawriter_no_key::<RawCdr, RawWriterAdapter>(&topic, Some(dds_qos.clone()))
                .map_err(|e| anyhow!("cannot publish {name}: {e:?}"))?;
            writers.push(w);
        }
        println!(
            "playing {} messages on {} topics (domain {domain}, rate {rate})",
            messages.len(),
            topics.len()
        );
        tokio::time::sleep(wait).await;
        let start = Instant::now();
        let first = messages.first().map_or(0, |m| m.1);
        let mut skipped = 0u64;
        for (i, log_ns, cdr) in messages {
            if rate > 0.0 {
                let due = Duration::from_nanos(((log_ns - first) as f64 / rate) as u64);
                if let Some(wait) = due.checked_sub(start.elapsed()) {
                    tokio::time::sleep(wait).await;
                }
            }
            if cdr.get(..2) != Some(&[0, 1]) {
                skipped += 1; // not little-endian CDR: cannot be sent as is
                continue;
            }
            if let Err(e) = writers[i].write(RawCdr(cdr), None) {
                eprintln!("bag play: {}: {e:?}", topics[i].0);
            }
        }
        // Give reliable readers time to take the last messages.
        tokio::time::sleep(Duration::from_millis(300)).await;
        if skipped > 0 {
            eprintln!("bag play: skipped {skipped} big-endian messages");
        }
        println!("played in {:.2} s", start.elapsed().as_secs_f64());
        anyhow::Ok(())
    })
}
