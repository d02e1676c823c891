//! Link faults between hosts: an evolution over topics with its worker groups on other
//! hosts (network namespaces on a bridge, private test addresses, subnet discovery) while
//! a group's link goes down for `--cuts` seconds and comes back, while a second group's
//! host goes for good (its link down, its nodes SIGKILLed), and while the only group's
//! host goes for good. Each scenario must end with the in-process result, or, with no
//! group left, stop with an error that says so; a run that outlasts its bound is a hang.
//!
//! `cargo run --release -p rc_suite_tests --bin links` (build the node binaries first:
//! `cargo build --release --workspace --bins`; it needs root for its namespaces, as
//! tests/run.sh has). It starts its own processes on domains 120 on (the first from
//! ROS_DOMAIN_ID), and stops them by id.

use std::time::{Duration, Instant};

use anyhow::{Result, bail};
use clap::Parser;
use rc_suite_tests::{Hosts, Procs};

#[derive(Parser)]
#[command(name = "links")]
struct Args {
    /// How long the only group's link is down, one scenario each (seconds).
    #[arg(long, value_delimiter = ',', default_values_t = [1, 5, 30])]
    cuts: Vec<u64>,
    #[arg(long, default_value_t = 40)]
    tournaments: u64,
    #[arg(long, default_value_t = 5)]
    seed: u64,
    /// The evolver's `retries` (its default when not given).
    #[arg(long)]
    retries: Option<u32>,
    /// The evolver's `discovery_timeout_ms`, also how long it waits mid-run with no
    /// group in the graph (its default when not given).
    #[arg(long)]
    discovery_timeout_ms: Option<u64>,
    /// Only these scenarios (by number: the cuts first, then the second group's host
    /// gone, then the only group's host gone), comma-separated.
    #[arg(long, value_delimiter = ',')]
    only: Vec<usize>,
}

#[derive(Clone, Copy)]
enum Fault {
    /// The only group's link down for this many seconds.
    Cut(u64),
    /// Two groups; the second one's host gone for good.
    SecondGone,
    /// The only group's host gone for good.
    OnlyGone,
}

const SUBNET: (&str, &str) = ("ROS_AUTOMATIC_DISCOVERY_RANGE", "SUBNET");

struct Outcome {
    secs: f64,
    gap: f64,
    resent: String,
    /// "identical", "DIFFERENT", or the error the evolver stopped with.
    result: String,
    /// Whether the outcome is the one the scenario must have.
    passed: bool,
}

/// A worker group on host `k`, in namespace `ns`, on the subnet.
fn group_on(p: &mut Procs, hosts: &Hosts, k: usize, ns: &str) {
    for (label, mut cmd) in p.group_commands(ns, &[]) {
        cmd.env(SUBNET.0, SUBNET.1);
        p.spawn(&label, hosts.on(k, &cmd));
    }
}

fn run(args: &Args, domain: u16, lan: u8, fault: Fault) -> Result<Outcome> {
    let hosts = Hosts::new(lan, 3);
    let mut p = Procs::new(&format!("links-{domain}"), domain);
    let groups = match fault {
        Fault::SecondGone => r#"["/g1","/g2"]"#,
        _ => r#"["/g1"]"#,
    };
    group_on(&mut p, &hosts, 1, "/g1");
    if let Fault::SecondGone = fault {
        group_on(&mut p, &hosts, 2, "/g2");
    }
    let (mut cmd, out) = rc_suite_tests::evolve_over_topics(&p, args.seed, args.tournaments, &[]);
    cmd.args(["-p", &format!("groups:={groups}")])
        .args(["-p", "progress_every_ms:=250"])
        .args([
            "-p",
            &format!("expect_groups:={}", groups.matches('/').count()),
        ])
        .env(SUBNET.0, SUBNET.1);
    if let Some(r) = args.retries {
        cmd.args(["-p", &format!("retries:={r}")]);
    }
    if let Some(t) = args.discovery_timeout_ms {
        cmd.args(["-p", &format!("discovery_timeout_ms:={t}")]);
    }
    let start = Instant::now();
    p.spawn("evolver", hosts.on(0, &cmd));
    p.wait_for_log(
        "evolver",
        |l| l.contains("4 tournaments: solved"),
        Duration::from_secs(120),
    );
    let mut bound = Duration::from_secs(120 + 5 * args.tournaments);
    match fault {
        Fault::Cut(secs) => {
            hosts.sh(1, "ip link set eth0 down");
            eprintln!("links: host 1's link down for {secs} s");
            std::thread::sleep(Duration::from_secs(secs));
            hosts.sh(1, "ip link set eth0 up");
            bound += Duration::from_secs(secs);
        }
        Fault::SecondGone | Fault::OnlyGone => {
            let (host, ns) = match fault {
                Fault::SecondGone => (2, "-g2"),
                _ => (1, "-g1"),
            };
            hosts.sh(host, "ip link set eth0 down");
            for node in ["world", "decision", "planner"] {
                p.kill(&format!("{node}{ns}"));
            }
            eprintln!("links: host {host} gone");
            // The participants' lease (50 s), then the wait for a group.
            bound += Duration::from_secs(50)
                + Duration::from_millis(args.discovery_timeout_ms.unwrap_or(30_000));
        }
    }
    let status = p.finished("evolver", bound);
    let secs = start.elapsed().as_secs_f64();
    let log = p.log("evolver");
    let (result, passed) = if let Fault::OnlyGone = fault {
        if status.success() {
            ("finished with no group".to_string(), false)
        } else {
            let error = log
                .lines()
                .rev()
                .find(|l| l.starts_with("evolver_node: error: "))
                .unwrap_or("(no error line)")
                .trim()
                .to_string();
            let said = error.contains("no result after") || error.contains("no worker group");
            (format!("stopped: {error}"), said)
        }
    } else if !status.success() {
        bail!("the evolver failed ({status}):\n{log}");
    } else {
        let got: rc_evolver::evolution::RunResult =
            serde_json::from_str(&std::fs::read_to_string(&out)?)?;
        let same = got == rc_suite_tests::in_process_evolution(args.seed, args.tournaments);
        (
            if same { "identical" } else { "DIFFERENT" }.to_string(),
            same,
        )
    };
    Ok(Outcome {
        secs,
        gap: rc_suite_tests::longest_progress_gap(&log),
        resent: rc_suite_tests::count_before(&log, " episodes re-sent"),
        result,
        passed,
    })
}

fn main() -> Result<()> {
    let args = Args::parse();
    let first: u16 = std::env::var("ROS_DOMAIN_ID")
        .ok()
        .and_then(|d| d.parse().ok())
        .unwrap_or(120);
    let mut scenarios: Vec<(Fault, String)> = args
        .cuts
        .iter()
        .map(|&s| (Fault::Cut(s), format!("the group's link down {s} s")))
        .collect();
    scenarios.push((Fault::SecondGone, "a second group's host gone".into()));
    scenarios.push((Fault::OnlyGone, "the only group's host gone".into()));
    println!(
        "{} tournaments over topics each, the fault after 4\n",
        args.tournaments
    );
    println!("| scenario | run | longest without an episode | episodes re-sent | result |");
    println!("|---|---|---|---|---|");
    let mut failures = Vec::new();
    for (i, (fault, name)) in scenarios.into_iter().enumerate() {
        if !args.only.is_empty() && !args.only.contains(&(i + 1)) {
            continue;
        }
        let o = run(&args, first + i as u16, 20 + i as u8, fault)?;
        println!(
            "| {name} | {:.1} s | {:.2} s | {} | {} |",
            o.secs, o.gap, o.resent, o.result
        );
        if !o.passed {
            failures.push(format!("{name}: {}", o.result));
        }
    }
    if !failures.is_empty() {
        bail!("{}", failures.join("\n"));
    }
    println!("\nlinks: passed");
    Ok(())
}
