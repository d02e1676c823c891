//! Dead and frozen readers: how long a reliable reader that stops answering (SIGKILL, or
//! SIGSTOP) holds the suite up. Each scenario starts the suite afresh with one reliable
//! reader beside it, the recorder or a viewer (rclpy on Fast DDS, `rclpy_probe.py`),
//! runs an evolution over topics, and signals the reader `--after-ms` into it. It prints,
//! per scenario, the run's time, the longest time without an episode finishing (from the
//! evolver's progress lines, every 250 ms) and whether the result equals the in-process
//! one, and fails when a gap exceeds `--bound-ms` or a result differs.
//!
//! `cargo run --release -p rc_suite_tests --bin stall [-- --tournaments 40]` (build the
//! node binaries first: `cargo build --release --workspace --bins`; the viewer needs
//! `RC_PYTHON` and `RC_ROS_MSGS` as tests/run.sh sets them). It starts its own processes on
//! domains 93 to 97 (the first of them from ROS_DOMAIN_ID), on loopback, and stops them by
//! id.

use std::time::Duration;

use anyhow::{Result, bail};
use clap::Parser;
use rc_suite_tests::Procs;

#[derive(Parser)]
#[command(name = "stall")]
struct Args {
    /// Tournaments of each evolution over topics (with 4-tournament windows).
    /// (A dead reader's writer fills its 8,192-sample window about 12 s after the
    /// fault in a debug build: 40 tournaments run well past it.)
    #[arg(long, default_value_t = 40)]
    tournaments: u64,
    #[arg(long, default_value_t = 3)]
    seed: u64,
    /// When the reader is signalled, after the evolution started.
    #[arg(long, default_value_t = 3000)]
    after_ms: u64,
    /// The longest time without an episode finishing that passes.
    #[arg(long, default_value_t = 5000)]
    bound_ms: u64,
    /// Only these scenarios (by number, 1 the baseline), comma-separated.
    #[arg(long, value_delimiter = ',')]
    only: Vec<usize>,
    /// Runs the scenarios at once (each its own suite on its own domain), sharing the
    /// machine: what the test does, to be done sooner. The figures in the docs come from
    /// scenarios run one after another.
    #[arg(long)]
    at_once: bool,
}

/// The reader beside the suite, and what happens to it.
#[derive(Clone, Copy, PartialEq)]
enum Reader {
    Recorder,
    Viewer,
}

#[derive(Clone, Copy, PartialEq)]
enum Fault {
    None,
    Kill,
    Stop,
}

struct Outcome {
    secs: f64,
    gap: f64,
    identical: bool,
    resent: String,
}

fn run(args: &Args, domain: u16, reader: Reader, fault: Fault) -> Result<Outcome> {
    let mut p = Procs::new(&format!("stall-{domain}"), domain);
    p.suite();
    let label = match reader {
        Reader::Recorder => {
            let mut cmd = p.command("recorder_node");
            cmd.args(["--ros-args", "-p"])
                .arg(format!("out:={}", p.dir.join("bag").display()));
            p.spawn("reader", cmd);
            p.wait_for_log(
                "reader",
                |l| l.contains("recording /world/state"),
                Duration::from_secs(60),
            );
            "the recorder"
        }
        Reader::Viewer => {
            let report = p.dir.join("viewer.json");
            let mut cmd = rc_suite_tests::rclpy("rclpy_probe.py", domain);
            cmd.arg(&report).args(["world", "decision", "planner"]);
            p.spawn("reader", cmd);
            p.wait_for_file(
                &report.with_extension("json.ready"),
                "reader",
                Duration::from_secs(90),
            );
            "the viewer"
        }
    };
    let (mut cmd, out) = rc_suite_tests::evolve_over_topics(&p, args.seed, args.tournaments, &[]);
    cmd.args(["-p", "progress_every_ms:=250"]);
    let start = std::time::Instant::now();
    p.spawn("evolver", cmd);
    std::thread::sleep(Duration::from_millis(args.after_ms));
    let pid = p.pid("reader").expect("the reader runs").to_string();
    match fault {
        Fault::None => {}
        Fault::Kill => p.kill("reader"),
        Fault::Stop => {
            std::process::Command::new("kill")
                .args(["-STOP", &pid])
                .status()?;
        }
    }
    if fault != Fault::None {
        eprintln!(
            "stall: {label} {}",
            if fault == Fault::Kill {
                "SIGKILLed"
            } else {
                "SIGSTOPped"
            }
        );
    }
    let limit = Duration::from_secs(120 + 5 * args.tournaments);
    let status = p.finished("evolver", limit);
    let secs = start.elapsed().as_secs_f64();
    if fault == Fault::Stop {
        std::process::Command::new("kill")
            .args(["-CONT", &pid])
            .status()?;
    }
    let log = p.log("evolver");
    if !status.success() {
        bail!("the evolver failed ({status}):\n{log}");
    }
    let got: rc_evolver::evolution::RunResult =
        serde_json::from_str(&std::fs::read_to_string(&out)?)?;
    let identical = got == rc_suite_tests::in_process_evolution(args.seed, args.tournaments);
    let resent = rc_suite_tests::count_before(&log, " episodes re-sent");
    // A frozen reader, thawed, is still a working process.
    if fault == Fault::Stop && reader == Reader::Recorder {
        let status = p.terminate("reader", Duration::from_secs(20));
        if !status.success() {
            bail!(
                "the recorder, thawed, exited with {status}:\n{}",
                p.log("reader")
            );
        }
    }
    Ok(Outcome {
        secs,
        gap: rc_suite_tests::longest_progress_gap(&log),
        identical,
        resent,
    })
}

fn main() -> Result<()> {
    let args = Args::parse();
    let first: u16 = std::env::var("ROS_DOMAIN_ID")
        .ok()
        .and_then(|d| d.parse().ok())
        .unwrap_or(93);
    let scenarios = [
        (Reader::Recorder, Fault::None, "recorder alive (baseline)"),
        (Reader::Recorder, Fault::Kill, "recorder SIGKILLed"),
        (Reader::Recorder, Fault::Stop, "recorder SIGSTOPped"),
        (Reader::Viewer, Fault::Kill, "rclpy viewer SIGKILLed"),
        (Reader::Viewer, Fault::Stop, "rclpy viewer SIGSTOPped"),
    ];
    println!(
        "{} tournaments over topics each, the reader signalled {} ms in\n",
        args.tournaments, args.after_ms
    );
    println!("| scenario | run | longest without an episode | episodes re-sent | result |");
    println!("|---|---|---|---|---|");
    let chosen: Vec<_> = scenarios
        .into_iter()
        .enumerate()
        .filter(|(i, _)| args.only.is_empty() || args.only.contains(&(i + 1)))
        .map(|(i, (reader, fault, name))| (first + i as u16, reader, fault, name))
        .collect();
    let outcomes: Vec<Result<Outcome>> = if args.at_once {
        let args = &args;
        std::thread::scope(|s| {
            let runs: Vec<_> = chosen
                .iter()
                .map(|&(domain, reader, fault, _)| {
                    s.spawn(move || run(args, domain, reader, fault))
                })
                .collect();
            runs.into_iter()
                .map(|r| r.join().unwrap_or_else(|_| bail!("a scenario panicked")))
                .collect()
        })
    } else {
        chosen
            .iter()
            .map(|&(domain, reader, fault, _)| run(&args, domain, reader, fault))
            .collect()
    };
    let mut failures = Vec::new();
    for ((_, _, _, name), o) in chosen.iter().zip(outcomes) {
        let o = o?;
        println!(
            "| {name} | {:.1} s | {:.2} s | {} | {} |",
            o.secs,
            o.gap,
            o.resent,
            if o.identical {
                "identical"
            } else {
                "DIFFERENT"
            }
        );
        if o.gap * 1000.0 > args.bound_ms as f64 {
            failures.push(format!(
                "{name}: {:.2} s without an episode (bound {} ms)",
                o.gap, args.bound_ms
            ));
        }
        if !o.identical {
            failures.push(format!(
                "{name}: the result differs from the in-process one"
            ));
        }
    }
    if !failures.is_empty() {
        bail!("{}", failures.join("\n"));
    }
    println!("\nstall: passed");
    Ok(())
}
