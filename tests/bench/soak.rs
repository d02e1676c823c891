//! The soak: an evolution of at least `--episodes` episodes over topics (default
//! 10,000), with the resident memory of every node sampled throughout. It passes when
//! the run's result equals the in-process evolution with the same seed (so no episode
//! was lost or counted twice: every tournament's solves are the same) and, for runs of
//! 5,000 episodes or more, no node's resident set grew by 10% or more from the end of
//! the warm-up (the first tenth) to the end.
//!
//! `cargo run --release -p rc_suite_tests --bin soak [-- --episodes N --seed S]` (build
//! the node binaries first: `cargo build --release --workspace --bins`). It starts its
//! own processes on domain 91 (override with ROS_DOMAIN_ID) and stops them by id.

use std::time::{Duration, Instant};

use anyhow::{Context, Result, bail};
use clap::Parser;
use rc_evolver::config::Config;
use rc_evolver::evolution::{Evolution, RunResult};
use rc_suite_tests::Procs;

#[derive(Parser)]
#[command(name = "soak")]
struct Args {
    /// Episodes over topics, at least (9 per tournament).
    #[arg(long, default_value_t = 10_000)]
    episodes: u64,
    #[arg(long, default_value_t = 3)]
    seed: u64,
    /// Write the samples (seconds, then each node's resident kB) as CSV here.
    #[arg(long)]
    csv: Option<std::path::PathBuf>,
}

/// Resident set size of a process, in kB (`VmRSS` of /proc/PID/status).
fn rss_kb(pid: u32) -> Option<u64> {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).ok()?;
    status
        .lines()
        .find_map(|l| l.strip_prefix("VmRSS:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
}

fn main() -> Result<()> {
    let args = Args::parse();
    let per_tournament = 9;
    let tournaments = args.episodes.div_ceil(per_tournament);
    let domain: u16 = std::env::var("ROS_DOMAIN_ID")
        .ok()
        .and_then(|d| d.parse().ok())
        .unwrap_or(91);
    let mut p = Procs::new("soak", domain);
    p.suite();
    let out = p.dir.join("soak.json");
    let mut cmd = p.command("evolver_node");
    cmd.args([
        "evolve",
        "--eval",
        "topics",
        "--seed",
        &args.seed.to_string(),
    ])
    .args(["--max-tournaments", &tournaments.to_string(), "--json"])
    .arg(&out);
    p.spawn("evolver", cmd);
    let labels = ["world", "decision", "planner", "evolver"];
    let pids: Vec<u32> = labels
        .iter()
        .map(|l| p.pid(l).context("a node is missing"))
        .collect::<Result<_>>()?;
    eprintln!(
        "soak: {tournaments} tournaments ({} episodes) over topics on domain {domain}, seed {}",
        tournaments * per_tournament,
        args.seed
    );
    let start = Instant::now();
    let mut samples: Vec<(f64, Vec<u64>)> = Vec::new();
    let deadline = start + Duration::from_secs(60 + tournaments);
    while !out.exists() {
        if Instant::now() > deadline {
            bail!("the run did not finish in time:\n{}", p.log("evolver"));
        }
        if p.exited("evolver") {
            std::thread::sleep(Duration::from_millis(200));
            if !out.exists() {
                bail!("the evolver exited without a result:\n{}", p.log("evolver"));
            }
        }
        let kb: Vec<u64> = pids.iter().map(|&pid| rss_kb(pid).unwrap_or(0)).collect();
        samples.push((start.elapsed().as_secs_f64(), kb));
        std::thread::sleep(Duration::from_millis(500));
    }
    let secs = start.elapsed().as_secs_f64();
    std::thread::sleep(Duration::from_millis(100));
    let got: RunResult = serde_json::from_str(&std::fs::read_to_string(&out)?)?;
    let mut want = Evolution::new(args.seed, &Config::default())?.run(tournaments, &mut |_| {})?;
    (want.settles, want.settle_sweeps) = (0, 0);
    let episodes = got.tournaments * per_tournament;
    println!(
        "soak: {episodes} episodes over topics in {secs:.0} s ({:.0} episodes/s)",
        episodes as f64 / secs
    );
    if let Some(path) = &args.csv {
        let mut text = format!("seconds,{}\n", labels.join(","));
        for (t, kb) in &samples {
            let row: Vec<String> = kb.iter().map(u64::to_string).collect();
            text.push_str(&format!("{t:.1},{}\n", row.join(",")));
        }
        std::fs::write(path, text)?;
    }
    // Memory: after warm-up (the first tenth of the samples) against the last tenth.
    let n = samples.len();
    let mut grew = Vec::new();
    println!("| node | resident after warm-up | at the end | growth |");
    println!("|---|---|---|---|");
    for (i, label) in labels.iter().enumerate() {
        let warm = n / 10;
        let after = samples[warm.min(n.saturating_sub(1))].1[i];
        let end = samples[n.saturating_sub(1 + n / 10)..]
            .iter()
            .map(|s| s.1[i])
            .max()
            .unwrap_or(0);
        let growth = if after > 0 {
            (end as f64 - after as f64) / after as f64
        } else {
            0.0
        };
        println!(
            "| {label} | {} kB | {} kB | {:+.1}% |",
            after,
            end,
            growth * 100.0
        );
        if growth >= 0.10 {
            grew.push(format!("{label} {:+.1}%", growth * 100.0));
        }
    }
    if got != want {
        bail!(
            "the result over topics differs from the in-process one (an episode lost or counted twice): {:?} against {:?}",
            got.windows,
            want.windows
        );
    }
    println!("result: identical to the in-process evolution (no episode lost or counted twice)");
    if args.episodes >= 5_000 && !grew.is_empty() {
        bail!("resident memory grew by 10% or more: {}", grew.join(", "));
    }
    Ok(())
}
