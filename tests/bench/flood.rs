//! The flood: a foreign participant (Cyclone DDS, `tests/interop/cyclone_flood.py`) writes
//! hostile samples (`rc_suite_tests::hostile`) under the suite's own topic and type names
//! at `--rate` samples a second, while the demo and a short evolution over topics run. It
//! passes when no node died, the demo's episodes and the evolution's result equal the
//! in-process ones, the nodes' warnings stayed throttled (at most one line per key and
//! interval, plus the summary at exit), and every node refused samples of the flood. It
//! prints what was written and what each node refused, by reason, with its resident memory
//! before the flood, at its peak and at the end.
//!
//! `cargo run --release -p rc_suite_tests --bin flood [-- --rate 10000 --tournaments 20]`
//! (build the node binaries first: `cargo build --release --workspace --bins`; `RC_PYTHON`
//! is the venv with `cyclonedds` that tests/run.sh makes). It starts its own processes on
//! domain 92 (override with ROS_DOMAIN_ID), on loopback, and stops them by id.

use std::collections::BTreeMap;
use std::time::{Duration, Instant};

use anyhow::{Context, Result, bail};
use clap::Parser;
use rc_suite_tests::Procs;
use rc_suite_tests::hostile::{KINDS, corpus};

#[derive(Parser)]
#[command(name = "flood")]
struct Args {
    /// Samples a second the foreign participant writes.
    #[arg(long, default_value_t = 10_000)]
    rate: u32,
    /// Tournaments of the evolution over topics (with 4-tournament windows).
    #[arg(long, default_value_t = 20)]
    tournaments: u64,
    /// The evolution's seed (the demo plays seed 1).
    #[arg(long, default_value_t = 3)]
    seed: u64,
    /// Samples of each kind and topic in the corpus the flood cycles through.
    #[arg(long, default_value_t = 16)]
    per_kind: usize,
}

/// The suite's nodes, as [`Procs`] labels them.
const NODES: [&str; 3] = ["world", "decision", "planner"];

/// Resident set size of a process, in kB (`VmRSS` of /proc/PID/status).
fn rss_kb(pid: u32) -> Option<u64> {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).ok()?;
    status
        .lines()
        .find_map(|l| l.strip_prefix("VmRSS:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
}

/// A node's refusals from its closing line: `dropped: 1 late, 2 duplicate, ...,
/// undecodable: 7` as (reason, count) in the line's order.
fn refusals(log: &str) -> Vec<(String, u64)> {
    let Some(line) = log
        .lines()
        .rev()
        .find(|l| l.contains("stopping; dropped: "))
    else {
        return Vec::new();
    };
    let rest = &line[line.find("stopping; dropped: ").expect("found") + 19..];
    let (dropped, rest) = rest.split_once(", undecodable: ").unwrap_or((rest, "0"));
    let undecodable = rest
        .split(|c: char| !c.is_ascii_digit())
        .next()
        .and_then(|n| n.parse().ok())
        .unwrap_or(0);
    let mut out: Vec<(String, u64)> = dropped
        .split(", ")
        .filter_map(|part| {
            let (n, reason) = part.split_once(' ')?;
            Some((reason.to_string(), n.parse().ok()?))
        })
        .collect();
    out.push(("undecodable".into(), undecodable));
    out
}

/// What a log's warnings say: how many lines, on how many keys (the message's text
/// before its first `: `), and how many refusals they tell of in all (a throttled key's
/// first line is one, its summaries say how many more), of the lockstep topics' keys
/// (`dropped (...) on` and `undecodable on`) and of the others.
#[derive(Default)]
struct Warnings {
    lines: usize,
    keys: usize,
    lockstep: u64,
    other: u64,
}

fn warnings(log: &str) -> Warnings {
    let mut w = Warnings::default();
    let mut keys = std::collections::BTreeSet::new();
    for line in log.lines() {
        // `<time>  WARN <target>: <key>: <detail>`
        let Some((_, text)) = line.split_once(" WARN ") else {
            continue;
        };
        let text = text.split_once(": ").map_or(text, |(_, t)| t);
        let (key, detail) = text.split_once(": ").unwrap_or((text, ""));
        let told = detail
            .split_once(" more within ")
            .and_then(|(n, _)| n.parse().ok())
            .unwrap_or(1);
        if key.starts_with("dropped (") || key.starts_with("undecodable on ") {
            w.lockstep += told;
        } else {
            w.other += told;
        }
        w.lines += 1;
        keys.insert(key.to_string());
    }
    w.keys = keys.len();
    w
}

/// How many samples were written to the topics `node` reads: (its lockstep topics, the
/// others: the planner's map mode).
fn written_to(sent: &serde_json::Value, node: &str) -> (u64, u64) {
    let mut out = (0, 0);
    for topic in rc_msgs::contract::Topic::ALL {
        let spec = topic.spec();
        if !spec.subscribers.iter().any(|s| s == node) {
            continue;
        }
        let prefix = format!("rt/{} ", spec.name);
        let n: u64 = sent
            .as_object()
            .into_iter()
            .flatten()
            .filter(|(k, _)| k.starts_with(&prefix))
            .map(|(_, n)| n.as_u64().unwrap_or(0))
            .sum();
        if spec.type_name.starts_with("rc_msgs/") {
            out.0 += n;
        } else {
            out.1 += n;
        }
    }
    out
}

fn main() -> Result<()> {
    let args = Args::parse();
    let domain: u16 = std::env::var("ROS_DOMAIN_ID")
        .ok()
        .and_then(|d| d.parse().ok())
        .unwrap_or(92);
    let python = std::env::var("RC_PYTHON").unwrap_or_else(|_| "python3".into());
    let mut p = Procs::new("flood", domain);
    p.suite();
    let pids: Vec<u32> = NODES
        .iter()
        .map(|l| p.pid(l).context("a node is missing"))
        .collect::<Result<_>>()?;
    let samples = corpus(args.seed, args.per_kind);
    let corpus_path = p.dir.join("corpus.json");
    std::fs::write(&corpus_path, serde_json::to_string(&samples)?)?;
    let report = p.dir.join("flood.json");
    let mut flood = std::process::Command::new(&python);
    flood
        .arg(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/interop/cyclone_flood.py"
        ))
        .arg(domain.to_string())
        .arg(&corpus_path)
        .arg(&report)
        .args(["--rate", &args.rate.to_string()])
        // The evolver, which reads results, comes later.
        .args(["--no-wait", "rt/episode/result"]);
    p.spawn("flood", flood);
    eprintln!(
        "flood: {} samples of {} kinds on domain {domain} at {} a second; waiting for the suite's readers",
        samples.len(),
        KINDS.len(),
        args.rate
    );
    p.wait_for_log(
        "flood",
        |l| l.contains("writing") || l.contains("no suite reader"),
        Duration::from_secs(60),
    );
    if p.log("flood").contains("no suite reader") {
        bail!("the flood did not start:\n{}", p.log("flood"));
    }
    let before: Vec<u64> = pids.iter().map(|&pid| rss_kb(pid).unwrap_or(0)).collect();
    let start = Instant::now();

    // Memory sampled beside the runs, as the soak does.
    let stop = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
    let sampler = {
        let (stop, pids) = (stop.clone(), pids.clone());
        std::thread::spawn(move || {
            let mut peak = vec![0u64; pids.len()];
            while !stop.load(std::sync::atomic::Ordering::Relaxed) {
                for (k, &pid) in peak.iter_mut().zip(&pids) {
                    *k = (*k).max(rss_kb(pid).unwrap_or(0));
                }
                std::thread::sleep(Duration::from_millis(250));
            }
            peak
        })
    };

    let demo = p.dir.join("demo.jsonl");
    let mut cmd = p.command("evolver_node");
    cmd.args(["demo", "--seed", "1", "--json"]).arg(&demo);
    p.run_ok("evolver demo", cmd, Duration::from_secs(300));
    let demo_ok = rc_suite_tests::json_lines(&demo)
        == rc_suite_tests::demo_lines(&rc_decision::Genome::bridge_builder(), 1);
    let (cmd, out) = rc_suite_tests::evolve_over_topics(&p, args.seed, args.tournaments, &[]);
    let evolved = p.run_ok(
        "evolver evolve",
        cmd,
        Duration::from_secs(120 + 10 * args.tournaments),
    );
    let evolver_log = String::from_utf8_lossy(&evolved.stderr).into_owned()
        + &String::from_utf8_lossy(&evolved.stdout);
    let got: rc_evolver::evolution::RunResult =
        serde_json::from_str(&std::fs::read_to_string(&out)?)?;
    let evolution_ok = got == rc_suite_tests::in_process_evolution(args.seed, args.tournaments);
    let secs = start.elapsed().as_secs_f64();

    let status = p.terminate("flood", Duration::from_secs(10));
    let written: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&report).with_context(|| {
            format!("the flood wrote no report ({status}):\n{}", p.log("flood"))
        })?)?;
    stop.store(true, std::sync::atomic::Ordering::Relaxed);
    let peak = sampler.join().expect("the sampler");
    let end: Vec<u64> = pids.iter().map(|&pid| rss_kb(pid).unwrap_or(0)).collect();
    let mut failures = Vec::new();
    for label in NODES {
        let status = p.terminate(label, Duration::from_secs(10));
        if !status.success() {
            failures.push(format!("{label} exited with {status}"));
        }
    }

    println!(
        "flood: {} samples written in {secs:.1} s ({:.0} a second) while the demo and {} tournaments ran",
        written["written"],
        written["rate"].as_f64().unwrap_or(0.0),
        args.tournaments
    );
    let mut by_kind: BTreeMap<&str, u64> = BTreeMap::new();
    for (key, n) in written["sent"].as_object().into_iter().flatten() {
        let kind = KINDS
            .iter()
            .find(|k| key.ends_with(&format!(" {k}")))
            .copied()
            .unwrap_or("?");
        *by_kind.entry(kind).or_default() += n.as_u64().unwrap_or(0);
    }
    println!("\n| kind | written |\n|---|---|");
    for (kind, n) in &by_kind {
        println!("| {kind} | {n} |");
    }
    println!(
        "\n| node | written to its topics | late | duplicate | foreign | unexpected | invalid | undecodable | warnings told | warning lines (keys) | resident before | peak | end |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    // One line per key and interval, the first of each key and its summary at exit.
    let bound = |keys: usize| keys * (secs / 5.0).ceil() as usize + 2 * keys;
    for (i, label) in NODES.iter().enumerate() {
        let log = p.log(label);
        let counts = refusals(&log);
        let w = warnings(&log);
        let (lockstep, other) = written_to(&written["sent"], label);
        let cells: Vec<String> = counts.iter().map(|(_, n)| n.to_string()).collect();
        let (written_cell, told_cell) = if other > 0 {
            (
                format!("{lockstep} (+{other} map mode)"),
                format!("{} (+{} map mode)", w.lockstep, w.other),
            )
        } else {
            (lockstep.to_string(), w.lockstep.to_string())
        };
        println!(
            "| {label} | {written_cell} | {} | {told_cell} | {} ({}) | {} kB | {} kB | {} kB |",
            cells.join(" | "),
            w.lines,
            w.keys,
            before[i],
            peak[i],
            end[i]
        );
        if counts.is_empty() {
            failures.push(format!("{label} gave no closing line:\n{log}"));
            continue;
        }
        let count = |reason: &str| {
            counts
                .iter()
                .find(|(r, _)| r == reason)
                .map_or(0, |(_, n)| *n)
        };
        // Every flood sample is refused as late, foreign, unexpected, invalid or
        // undecodable (never as a duplicate: its id is never the current one), or lost
        // on the way (the readers are reliable, but a writer that keeps one sample
        // replaces what a busy reader has not yet taken). The node's own late and
        // duplicate answers (re-sent requests) come in pairs.
        let refused: u64 = ["late", "foreign", "unexpected", "invalid", "undecodable"]
            .iter()
            .map(|r| count(r))
            .sum();
        if refused < lockstep / 2 || refused > lockstep + count("duplicate") {
            failures.push(format!(
                "{label} refused {refused} samples of the {lockstep} written to its topics"
            ));
        }
        // Warnings tell of every refusal but the late ones (at debug level) and, in the
        // nodes that keep early messages, those pushed out of the waiting room.
        let warned = refused - count("late");
        if w.lockstep > warned || (*label == "world" && w.lockstep != warned) {
            failures.push(format!(
                "{label}'s warnings tell of {} refusals, its counters of {warned}",
                w.lockstep
            ));
        }
        if w.lines > bound(w.keys) {
            failures.push(format!(
                "{label} wrote {} warning lines on {} keys in {secs:.0} s (at most {} throttled)",
                w.lines,
                w.keys,
                bound(w.keys)
            ));
        }
    }
    let w = warnings(&evolver_log);
    let tail = evolver_log
        .lines()
        .find_map(|l| {
            l.split_once("rc_ros::node: ")
                .filter(|(_, t)| t.contains("specs sent"))
        })
        .map_or("(no closing line)", |(_, t)| t);
    println!(
        "\nevolver (evolve): {} warning lines on {} keys, telling of {} refusals; {tail}",
        w.lines, w.keys, w.lockstep
    );
    if w.lines > bound(w.keys) {
        failures.push(format!(
            "the evolver wrote {} warning lines on {} keys",
            w.lines, w.keys
        ));
    }
    if !demo_ok {
        failures.push("the demo's episodes differ from the in-process ones".into());
    }
    if !evolution_ok {
        failures.push("the evolution's result differs from the in-process one".into());
    }
    println!(
        "\ndemo: {}; evolution: {}",
        if demo_ok {
            "identical to the in-process episodes"
        } else {
            "DIFFERENT"
        },
        if evolution_ok {
            "identical to the in-process result"
        } else {
            "DIFFERENT"
        }
    );
    if !failures.is_empty() {
        bail!("{}", failures.join("\n"));
    }
    println!("flood: passed");
    Ok(())
}
