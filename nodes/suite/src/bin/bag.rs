//! Bag tools: `bag info BAG`, `bag recover IN OUT`, `bag play BAG`,
//! `bag export BAG --episode N --out DIR`.

use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};

use std::time::{Duration, Instant};

use anyhow::{Context, Result, anyhow, bail};
use clap::{Parser, Subcommand};
use rc_recorder::{read_info, salvage};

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
    /// Draw one episode: a PNG per move (the world with the path so far, and the
    /// landscape the planner climbed), and the final landscape.
    Export {
        bag: PathBuf,
        /// The episode: its place in `bag info`'s list (from 1), or its id.
        #[arg(long)]
        episode: u64,
        #[arg(long)]
        out: PathBuf,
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

/// What a bag directory's metadata.yaml says against the file, if it disagrees (a
/// recorder killed between flushes leaves one that lags the file).
fn metadata_note(bag: &Path, messages: u64) -> Option<String> {
    let path = bag.join("metadata.yaml");
    if !bag.is_dir() {
        return None;
    }
    let Ok(text) = std::fs::read_to_string(&path) else {
        return Some(format!(
            "{} is missing or unreadable (`bag recover` writes one)",
            path.display()
        ));
    };
    let count = text
        .lines()
        .find_map(|l| l.strip_prefix("  message_count: "))
        .and_then(|n| n.trim().parse::<u64>().ok());
    match count {
        None => Some(format!(
            "{} has no message_count: it is not rosbag2 metadata (`bag recover` writes one)",
            path.display()
        )),
        Some(n) if n != messages => Some(format!(
            "{} says {n} messages, the file holds {messages} that can be read",
            path.display()
        )),
        Some(_) => None,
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
                println!("episodes by namespace:");
                for g in info.episodes_by_namespace() {
                    println!(
                        "  {:width$}  {:>7} episodes  {} successes",
                        g.namespace, g.episodes, g.successes
                    );
                }
            }
            if let Some(note) = metadata_note(&bag, info.messages) {
                println!("note:     {note}");
            }
            if let Some(why) = info.stopped {
                println!(
                    "damaged:  reading stopped {why}, in a file of {} bytes; `bag recover` salvages what was read",
                    bytes.len()
                );
                // Damaged, and said so: not a failure to read, not a clean bill either.
                std::process::exit(2);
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
        Command::Export { bag, episode, out } => {
            let file = mcap_file(&bag)?;
            let bytes =
                std::fs::read(&file).with_context(|| format!("cannot read {}", file.display()))?;
            export(&bytes, episode, &out)?;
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
    let info = rc_recorder::for_each_message(bytes, |topic, ty, log_ns, cdr| {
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

/// Draws an episode of the bag into `out`.
fn export(bytes: &[u8], which: u64, out: &Path) -> Result<()> {
    use std::collections::HashMap;

    use plotters::prelude::*;
    use rc_draw::{CELL, draw_grid, draw_landscape, draw_path};
    use rc_episode::wire::grid_from_cells;
    use rc_lattice::Cell;
    use rc_msgs::cdr::from_cdr;
    use rc_msgs::rc::{ActivityLandscape, AnimatState, EpisodeResult, ObjectGrid};
    use rc_shunting::Landscape;

    let mut results: Vec<EpisodeResult> = Vec::new();
    let mut grids: HashMap<(u64, u64), ObjectGrid> = HashMap::new();
    let mut lands: Vec<ActivityLandscape> = Vec::new();
    let mut moves: HashMap<(u64, u32), AnimatState> = HashMap::new();
    let info = rc_recorder::for_each_message(bytes, |_, ty, _, cdr| match ty {
        "rc_msgs/msg/EpisodeResult" => results.extend(from_cdr::<EpisodeResult>(cdr).ok()),
        "rc_msgs/msg/ObjectGrid" => {
            if let Ok(g) = from_cdr::<ObjectGrid>(cdr) {
                grids.insert((g.episode_id, g.version), g);
            }
        }
        "rc_msgs/msg/ActivityLandscape" => lands.extend(from_cdr::<ActivityLandscape>(cdr).ok()),
        "rc_msgs/msg/AnimatState" => {
            if let Ok(s) = from_cdr::<AnimatState>(cdr) {
                moves.insert((s.episode_id, s.seq), s);
            }
        }
        _ => {}
    });
    if let Some(why) = info.stopped {
        eprintln!("bag export: the file is damaged (reading stopped {why}); using what was read");
    }
    let result = match results.iter().find(|r| r.episode_id == which) {
        Some(r) => r,
        None => match usize::try_from(which)
            .ok()
            .and_then(|i| i.checked_sub(1))
            .and_then(|i| results.get(i))
        {
            Some(r) => r,
            None => bail!(
                "no episode {which}: the bag has {} (see `bag info`)",
                results.len()
            ),
        },
    };
    let id = result.episode_id;
    let path: Vec<Cell> = result
        .path_x
        .iter()
        .zip(&result.path_y)
        .map(|(&x, &y)| Cell::new(x, y))
        .collect();
    let mut frames: Vec<&ActivityLandscape> = lands.iter().filter(|l| l.episode_id == id).collect();
    frames.sort_by_key(|l| l.seq);
    frames.dedup_by_key(|l| l.seq);
    if frames.is_empty() {
        bail!("episode {id} has no recorded landscapes (was /planner/landscape recorded?)");
    }
    std::fs::create_dir_all(out).with_context(|| format!("cannot create {}", out.display()))?;
    let draw = |file: &Path,
                grid: &ObjectGrid,
                land: &ActivityLandscape,
                upto: usize,
                carrying: bool|
     -> Result<()> {
        let g = grid_from_cells("ObjectGrid.cells", grid.width, grid.height, &grid.cells)?;
        let l = Landscape::from_values(land.width, land.height, &land.activity)
            .context("a landscape whose size does not match its values")?;
        let (w, h) = (g.width() as u32 * CELL, g.height() as u32 * CELL);
        let root = BitMapBackend::new(file, (2 * w + 10, h)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| anyhow!("{e}"))?;
        let (left, right) = root.split_horizontally(w + 10);
        draw_grid(&left, &g, path.first().copied())?;
        draw_path(&left, &path[..upto.min(path.len())], carrying)?;
        draw_landscape(&right, &l)?;
        root.present()
            .map_err(|e| anyhow!("cannot write {}: {e}", file.display()))?;
        Ok(())
    };
    let mut written = 0;
    for (k, land) in frames.iter().enumerate() {
        let grid = grids.get(&(id, land.grid_version)).with_context(|| {
            format!(
                "no object grid version {} for episode {id}",
                land.grid_version
            )
        })?;
        let carrying = moves.get(&(id, land.seq)).is_some_and(|s| s.carrying);
        draw(
            &out.join(format!("step_{k:03}.png")),
            grid,
            land,
            land.step as usize + 1,
            carrying,
        )?;
        written += 1;
    }
    let last = frames.last().expect("not empty");
    let final_grid = grids
        .iter()
        .filter(|((e, _), _)| *e == id)
        .max_by_key(|((_, v), _)| *v)
        .map(|(_, g)| g)
        .expect("the frames found grids");
    draw(&out.join("final.png"), final_grid, last, path.len(), false)?;
    println!(
        "episode {id}: {written} steps drawn into {} (step_NNN.png, final.png)",
        out.display()
    );
    Ok(())
}
