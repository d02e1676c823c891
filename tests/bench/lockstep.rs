//! The lockstep benchmark: one ros2-client ping-pong round trip against one lockstep
//! request (world -> decision or planner -> world) and whole episodes, measured in the
//! same run on the same machine.
//!
//! `cargo run --release -p rc_suite_tests --bin lockstep_bench` (it builds nothing
//! itself: run `cargo build --release --workspace --bins` first). It starts its own
//! processes on domain 90 (override with ROS_DOMAIN_ID) and stops them by id.

use std::pin::pin;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use anyhow::{Context as _, Result, bail};
use futures::StreamExt;
use rc_msgs::rc::NextCell;
use rc_ros::node::context;
use rc_ros::ros2_client::{MessageTypeName, Name, NodeName, NodeOptions};

const ROUND_TRIPS: u32 = 5_000;

fn qos() -> rc_ros::ros2_client::QosProfile {
    use rc_ros::ros2_client::qos::{History, WhenFull};
    rc_ros::ros2_client::QosProfile::publisher_default()
        .reliability_reliable(WhenFull::DEFAULT)
        .history(History::KeepLast { depth: 64 })
}

/// One side of the ping-pong: answers every message on `ping` on `pong` (or the
/// reverse), the same small message type the lockstep uses.
async fn ping_pong(pinger: bool) -> Result<Option<Duration>> {
    let (ctx, _, _) = context()?;
    let name = if pinger { "pinger" } else { "ponger" };
    let mut node = ctx
        .new_node(
            NodeName::new("/bench", name)?,
            NodeOptions::new()
                .enable_rosout(false)
                .start_parameter_services(false),
        )
        .map_err(|e| anyhow::anyhow!("{e:?}"))?;
    let spinner = node.spinner().map_err(|e| anyhow::anyhow!("{e:?}"))?;
    tokio::spawn(spinner.spin());
    let ty = || MessageTypeName::new("rc_msgs", "NextCell");
    let (out_name, in_name) = if pinger {
        ("ping", "pong")
    } else {
        ("pong", "ping")
    };
    let out_t = node
        .create_topic(&Name::new("/bench", out_name)?, ty(), &qos())
        .map_err(|e| anyhow::anyhow!("{e:?}"))?;
    let in_t = node
        .create_topic(&Name::new("/bench", in_name)?, ty(), &qos())
        .map_err(|e| anyhow::anyhow!("{e:?}"))?;
    let publisher = node
        .create_publisher::<NextCell>(&out_t, None)
        .map_err(|e| anyhow::anyhow!("{e:?}"))?;
    let sub = node
        .create_subscription::<NextCell>(&in_t, Some(qos().reliability_best_effort()))
        .map_err(|e| anyhow::anyhow!("{e:?}"))?;
    let mut stream = pin!(sub.async_stream());
    if !pinger {
        while let Some(m) = stream.next().await {
            let (m, _) = m.map_err(|e| anyhow::anyhow!("{e:?}"))?;
            let last = m.seq == u32::MAX;
            publisher.publish(m).map_err(|e| anyhow::anyhow!("{e:?}"))?;
            if last {
                break;
            }
        }
        return Ok(None);
    }
    // Wait for the ponger, then warm up and measure.
    let deadline = Instant::now() + Duration::from_secs(30);
    loop {
        publisher
            .publish(NextCell {
                seq: 0,
                ..Default::default()
            })
            .map_err(|e| anyhow::anyhow!("{e:?}"))?;
        if let Ok(Some(_)) = tokio::time::timeout(Duration::from_millis(200), stream.next()).await {
            break;
        }
        if Instant::now() > deadline {
            bail!("no ponger answered within 30 s");
        }
    }
    let mut rtt = Duration::ZERO;
    for i in 1..=ROUND_TRIPS {
        let t = Instant::now();
        publisher
            .publish(NextCell {
                seq: i,
                ..Default::default()
            })
            .map_err(|e| anyhow::anyhow!("{e:?}"))?;
        loop {
            let m = tokio::time::timeout(Duration::from_secs(5), stream.next())
                .await
                .context("ping-pong answer lost")?
                .context("stream ended")?
                .map_err(|e| anyhow::anyhow!("{e:?}"))?;
            if m.0.seq == i {
                break;
            }
        }
        if i > 500 {
            rtt += t.elapsed();
        }
    }
    publisher
        .publish(NextCell {
            seq: u32::MAX,
            ..Default::default()
        })
        .ok();
    Ok(Some(rtt / (ROUND_TRIPS - 500)))
}

#[path = "kill.rs"]
mod kill;
use kill::Kill;

/// A lockstep step split into the nodes' own work, two round trips and the rest.
#[derive(clap::Parser)]
struct Cli {
    /// Be the other end of the ping-pong (the benchmark starts itself so).
    #[arg(long, hide = true)]
    pong: bool,
}

fn main() -> Result<()> {
    if std::env::var_os("ROS_DOMAIN_ID").is_none() {
        // SAFETY: single-threaded at this point, before any runtime or DDS thread.
        unsafe { std::env::set_var("ROS_DOMAIN_ID", "90") };
    }
    let cli = <Cli as clap::Parser>::parse();
    let rt = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()?;
    if cli.pong {
        rt.block_on(ping_pong(false))?;
        return Ok(());
    }
    let exe = std::env::current_exe()?;
    let dir = exe.parent().context("binary directory")?.to_path_buf();
    let spawn = |path: &std::path::Path, args: &[&str]| -> Result<Child> {
        Command::new(path)
            .args(args)
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .with_context(|| {
                format!(
                    "cannot start {} (cargo build --release --workspace --bins)",
                    path.display()
                )
            })
    };
    let ponger = Kill(vec![spawn(&exe, &["--pong"])?]);
    let rtt = rt.block_on(ping_pong(true))?.context("pinger measures")?;
    drop(ponger);
    println!(
        "ping-pong round trip (ros2-client, small message): {:.1} us",
        rtt.as_secs_f64() * 1e6
    );

    // The nodes log their busy time when stopped with SIGTERM.
    let logs = std::env::temp_dir().join(format!("lockstep-bench-{}", std::process::id()));
    std::fs::create_dir_all(&logs)?;
    let logged = |name: &str| -> Result<Child> {
        let log = std::fs::File::create(logs.join(format!("{name}.log")))?;
        Command::new(dir.join(name))
            .stdout(Stdio::null())
            .stderr(log)
            .spawn()
            .with_context(|| {
                format!("cannot start {name} (cargo build --release --workspace --bins)")
            })
    };
    let mut suite = Kill(vec![
        logged("world_node")?,
        logged("decision_node")?,
        logged("planner_node")?,
    ]);
    let tournaments = 200;
    let out = std::env::temp_dir().join(format!("lockstep-bench-{}.json", std::process::id()));
    let t = Instant::now();
    let status = Command::new(dir.join("evolver_node"))
        .args([
            "evolve",
            "--eval",
            "topics",
            "--seed",
            "3",
            "--max-tournaments",
            &tournaments.to_string(),
            "--json",
        ])
        .arg(&out)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .output()?;
    let elapsed = t.elapsed();
    if !status.status.success() {
        bail!(
            "evolver_node failed: {}",
            String::from_utf8_lossy(&status.stderr)
        );
    }
    std::fs::remove_file(&out).ok();
    let log = String::from_utf8_lossy(&status.stderr);
    let line = log
        .lines()
        .find(|l| l.contains("over topics:"))
        .context("the evolver did not report its episodes")?;
    let summary = &line[line.find("over topics:").unwrap_or(0)..];
    let step_us: f64 = summary
        .rsplit_once(", ")
        .and_then(|(_, t)| t.split_whitespace().next())
        .and_then(|v| v.parse().ok())
        .context("no per-step time in the evolver's report")?;
    println!(
        "evolver (seed 3, {tournaments} tournaments, whole command {:.2} s) {summary}",
        elapsed.as_secs_f64()
    );
    println!(
        "ratio: one lockstep step / one ping-pong round trip = {:.2}",
        step_us / (rtt.as_secs_f64() * 1e6)
    );
    // Where a step's time goes: the nodes' own work on their messages (from a message in
    // hand to its answers published), the two round trips a step needs at the least,
    // and the rest (waking, scheduling, the messages' way through DDS beyond a bare
    // ping-pong).
    for c in &suite.0 {
        Command::new("kill")
            .args(["-TERM", &c.id().to_string()])
            .status()?;
    }
    // Bounded: a node that does not stop within 10 s fails the benchmark (Kill then
    // stops it by id).
    let deadline = Instant::now() + Duration::from_secs(10);
    for c in &mut suite.0 {
        while c.try_wait()?.is_none() {
            if Instant::now() > deadline {
                bail!("a node did not stop within 10 s of SIGTERM");
            }
            std::thread::sleep(Duration::from_millis(20));
        }
    }
    let steps: f64 = summary
        .split(", ")
        .nth(1)
        .and_then(|s| s.split(' ').next())
        .and_then(|v| v.parse().ok())
        .context("no step count in the evolver's report")?;
    let mut parts = Vec::new();
    let mut busy_us = 0.0;
    for name in ["world_node", "decision_node", "planner_node"] {
        let log = std::fs::read_to_string(logs.join(format!("{name}.log")))?;
        let (mean, count) = log
            .lines()
            .find_map(|l| {
                let rest = l.split_once("busy ")?.1;
                let mut w = rest.split(' ');
                let mean: f64 = w.next()?.parse().ok()?;
                let count: f64 = rest
                    .split_once(" over ")?
                    .1
                    .split(' ')
                    .next()?
                    .parse()
                    .ok()?;
                Some((mean, count))
            })
            .with_context(|| format!("{name} logged no busy time:\n{log}"))?;
        let per_step = mean * count / steps;
        busy_us += per_step;
        parts.push(format!(
            "{} {per_step:.1} us",
            name.trim_end_matches("_node")
        ));
    }
    std::fs::remove_dir_all(&logs).ok();
    let trips = 2.0 * rtt.as_secs_f64() * 1e6;
    println!(
        "a step's {step_us:.1} us: the nodes' own work {busy_us:.1} us ({}), two ping-pong round trips {trips:.1} us, the rest {:.1} us",
        parts.join(", "),
        step_us - busy_us - trips
    );
    Ok(())
}
