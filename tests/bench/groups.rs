//! The worker-groups benchmark: one evolver over topics serving 1, 2 and 4 groups of
//! our nodes, and 1 and 4 groups of a slow planner (`answer_delay_ms`, 5 ms before each
//! move), each run's episodes a second against the one-group run of its kind, measured
//! in the same run on the same machine.
//!
//! `cargo run --release -p rc_suite_tests --bin groups_bench [-- TOURNAMENTS SLOW_TOURNAMENTS]`
//! (it builds nothing itself: run `cargo build --release --workspace --bins` first).
//! It starts its own processes on domain 93 (override with ROS_DOMAIN_ID), in
//! namespaces /bench/g1 ... /bench/gN, and stops them by id.

use std::process::{Child, Command, Stdio};

use anyhow::{Context as _, Result, bail};

#[path = "kill.rs"]
mod kill;
use kill::Kill;

/// The CPU time of this process's waited-for children, from `/proc/self/stat`
/// (cutime and cstime, in clock ticks of 100 a second).
fn children_cpu_s() -> Result<f64> {
    let stat = std::fs::read_to_string("/proc/self/stat")?;
    let fields: Vec<&str> = stat
        .rsplit_once(')')
        .context("/proc/self/stat")?
        .1
        .split_whitespace()
        .collect();
    let tick = |i: usize| -> Result<f64> {
        Ok(fields.get(i).context("/proc/self/stat")?.parse::<u64>()? as f64 / 100.0)
    };
    Ok(tick(13)? + tick(14)?)
}

/// What one run measured.
struct Run {
    /// The evolution's episodes (nine a tournament) a second.
    episodes_per_s: f64,
    /// Results received a second (the episodes played ahead on a wrong guess too).
    played_per_s: f64,
    secs: f64,
    /// CPU seconds per result received: the evolver's, and the groups' nodes'.
    evolver_cpu_per_played: f64,
    nodes_cpu_per_played: f64,
}

fn run(dir: &std::path::Path, groups: usize, delay_ms: u64, tournaments: u64) -> Result<Run> {
    let spawn = |name: &str, args: &[String]| -> Result<Child> {
        Command::new(dir.join(name))
            .args(args)
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .with_context(|| {
                format!("cannot start {name} (cargo build --release --workspace --bins)")
            })
    };
    let cpu_before = children_cpu_s()?;
    let mut nodes = Kill(Vec::new());
    let mut names = Vec::new();
    for k in 1..=groups {
        let ns = format!("/bench/g{k}");
        let ros = vec!["--ros-args".into(), "-r".into(), format!("__ns:={ns}")];
        nodes.0.push(spawn("world_node", &ros)?);
        nodes.0.push(spawn("decision_node", &ros)?);
        let mut planner = ros.clone();
        planner.extend(["-p".into(), format!("answer_delay_ms:={delay_ms}")]);
        nodes.0.push(spawn("planner_node", &planner)?);
        names.push(format!("\"{ns}\""));
    }
    let out = std::env::temp_dir().join(format!("groups-bench-{}.json", std::process::id()));
    let output = Command::new(dir.join("evolver_node"))
        .args(["evolve", "--eval", "topics", "--seed", "3"])
        .args(["--max-tournaments", &tournaments.to_string(), "--json"])
        .arg(&out)
        .args([
            "--ros-args",
            "-p",
            &format!("groups:=[{}]", names.join(",")),
        ])
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .output()?;
    drop(nodes);
    let children_cpu = children_cpu_s()? - cpu_before;
    std::fs::remove_file(&out).ok();
    let log = String::from_utf8_lossy(&output.stderr);
    if !output.status.success() {
        bail!("evolver_node failed:\n{log}");
    }
    // "over topics: 1810 episodes, 108000 steps in 40.312 s (45 episodes/s, ...)"
    let line = log
        .lines()
        .find_map(|l| l.split_once("over topics: ").map(|(_, r)| r))
        .context("the evolver did not report its episodes")?;
    let played: f64 = line
        .split(' ')
        .next()
        .and_then(|n| n.parse().ok())
        .context("no episode count")?;
    let secs: f64 = line
        .split_once(" in ")
        .and_then(|(_, r)| r.split(' ').next())
        .and_then(|s| s.parse().ok())
        .context("no duration")?;
    let evolver_cpu: f64 = line
        .split_once("the evolver's CPU time ")
        .and_then(|(_, r)| r.split(' ').next())
        .and_then(|s| s.parse().ok())
        .context("no CPU time of the evolver")?;
    Ok(Run {
        episodes_per_s: tournaments as f64 * 9.0 / secs,
        played_per_s: played / secs,
        secs,
        evolver_cpu_per_played: evolver_cpu / played,
        nodes_cpu_per_played: (children_cpu - evolver_cpu) / played,
    })
}

/// Episodes a second of one evolver over 1, 2 and 4 worker groups, ours and a slow
/// planner's.
#[derive(clap::Parser)]
struct Cli {
    /// Tournaments of each run with our planner.
    #[arg(default_value_t = 200)]
    tournaments: u64,
    /// Tournaments of each run with the slow planner.
    #[arg(default_value_t = 30)]
    slow_tournaments: u64,
}

fn main() -> Result<()> {
    let cli = <Cli as clap::Parser>::parse();
    if std::env::var_os("ROS_DOMAIN_ID").is_none() {
        // SAFETY: single-threaded at this point, before any runtime or DDS thread.
        unsafe { std::env::set_var("ROS_DOMAIN_ID", "93") };
    }
    let (fast, slow) = (cli.tournaments, cli.slow_tournaments);
    // What crosses the network between the evolver and a group on another host, per
    // episode: one spec and one result (the group's own traffic stays on its host).
    let config = rc_evolver::config::Config::default();
    let mut evolution = rc_evolver::evolution::Evolution::new(3, &config)?;
    let t = evolution.draw();
    let spec = rc_evolver::remote::spec_for(
        0,
        &t.instances[0],
        &evolution.genomes()[t.contestants[0]],
        config.episode,
        t.tie_seeds[0][0],
    );
    let result = rc_msgs::rc::EpisodeResult {
        path_x: vec![0; 61],
        path_y: vec![0; 61],
        ..Default::default()
    };
    println!(
        "per episode between evolver and group: a spec of {} bytes and a result of {} bytes with a 60-step path (CDR)",
        rc_msgs::cdr::to_cdr(&spec)?.len(),
        rc_msgs::cdr::to_cdr(&result)?.len()
    );
    let exe = std::env::current_exe()?;
    let dir = exe.parent().context("binary directory")?.to_path_buf();
    for (delay_ms, tournaments, counts) in [(0, fast, &[1, 2, 4][..]), (5, slow, &[1, 4][..])] {
        let mut base = None;
        for &groups in counts.iter().filter(|_| tournaments > 0) {
            let r = run(&dir, groups, delay_ms, tournaments)?;
            let base = *base.get_or_insert(r.episodes_per_s);
            println!(
                "{groups} group(s), planner delay {delay_ms} ms, {tournaments} tournaments: {:.1} episodes/s of the evolution ({:.1} played/s, {:.1} s); ratio to 1 group: {:.2}; CPU per episode played: evolver {:.2} ms, groups {:.2} ms",
                r.episodes_per_s,
                r.played_per_s,
                r.secs,
                r.episodes_per_s / base,
                r.evolver_cpu_per_played * 1e3,
                r.nodes_cpu_per_played * 1e3
            );
        }
    }
    Ok(())
}
