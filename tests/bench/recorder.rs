//! The recorder benchmark: one process publishes small messages (`NextCell`, 46 bytes
//! of CDR) as fast as it can on one topic; `recorder_node` records them with zstd
//! chunks; the count in the bag is compared with the count published.
//!
//! `cargo build --release --workspace --bins && cargo run --release -p rc_suite_tests --bin recorder_bench -- [N] [--rate=R] [--best-effort]`
//! (200,000 messages at 50,000/s by default; domain 92 unless ROS_DOMAIN_ID is set).
//! The publisher is reliable with the suite's keep-last history; the recorder's reader
//! reliable unless `--best-effort`. Prints the publish rate and the count recorded.

use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use anyhow::{Context as _, Result, bail};
use rc_msgs::rc::NextCell;
use rc_ros::node::context;
use rc_ros::ros2_client::qos::{History, WhenFull};
use rc_ros::ros2_client::{MessageTypeName, Name, NodeName, NodeOptions, QosProfile};

/// Records small messages published as fast as a rate allows and counts what the bag got.
#[derive(clap::Parser)]
struct Cli {
    /// Messages to publish.
    #[arg(default_value_t = 200_000)]
    messages: u32,
    /// Messages a second, paced in 1 ms batches.
    #[arg(long, default_value_t = 50_000)]
    rate: u32,
    /// Best-effort recorder readers (the recorder's default is reliable).
    #[arg(long)]
    best_effort: bool,
}

fn main() -> Result<()> {
    let cli = <Cli as clap::Parser>::parse();
    if std::env::var_os("ROS_DOMAIN_ID").is_none() {
        // SAFETY: single-threaded here, before any runtime or DDS thread starts.
        unsafe { std::env::set_var("ROS_DOMAIN_ID", "92") };
    }
    let (n, rate, reliable) = (cli.messages, cli.rate, !cli.best_effort);
    let dir = std::env::current_exe()?
        .parent()
        .context("binary directory")?
        .to_path_buf();
    let bag = std::env::temp_dir().join(format!("recorder-bench-{}", std::process::id()));
    let mut recorder = Command::new(dir.join("recorder_node"))
        .args([
            "--ros-args",
            "-p",
            &format!("out:={}", bag.display()),
            "-p",
            "topics:=/bench/load",
        ])
        .args(["-p", &format!("reliable:={reliable}")])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .context("cannot start recorder_node (cargo build --release --workspace --bins)")?;

    let rt = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()?;
    let result = rt.block_on(async {
        let (ctx, _, _) = context()?;
        let mut node = ctx
            .new_node(
                NodeName::new("/bench", "load")?,
                NodeOptions::new()
                    .enable_rosout(false)
                    .start_parameter_services(false),
            )
            .map_err(|e| anyhow::anyhow!("{e:?}"))?;
        let spinner = node.spinner().map_err(|e| anyhow::anyhow!("{e:?}"))?;
        tokio::spawn(spinner.spin());
        let qos = QosProfile::publisher_default()
            .reliability_reliable(WhenFull::Block)
            .history(History::KeepLast { depth: 64 });
        let topic = node
            .create_topic(
                &Name::new("/bench", "load")?,
                MessageTypeName::new("rc_msgs", "NextCell"),
                &qos,
            )
            .map_err(|e| anyhow::anyhow!("{e:?}"))?;
        let publisher = node
            .create_publisher::<NextCell>(&topic, None)
            .map_err(|e| anyhow::anyhow!("{e:?}"))?;
        // Wait until the recorder has discovered the topic and matched.
        let deadline = Instant::now() + Duration::from_secs(30);
        while publisher.get_subscription_count(&node) < 1 {
            if Instant::now() > deadline {
                bail!("the recorder never subscribed to /bench/load");
            }
            tokio::time::sleep(Duration::from_millis(20)).await;
        }
        tokio::time::sleep(Duration::from_millis(500)).await;
        let t = Instant::now();
        let per_ms = (rate / 1000).max(1);
        for i in 0..n {
            if i % per_ms == 0 {
                // Wait for this batch's slot in the schedule.
                let due = t + Duration::from_micros(u64::from(i / per_ms) * 1000);
                while Instant::now() < due {
                    std::hint::spin_loop();
                }
            }
            let m = NextCell {
                episode_id: 1,
                step: i,
                seq: i,
                x: (i % 20) as u16,
                y: 3,
                ..Default::default()
            };
            publisher
                .async_publish(m)
                .await
                .map_err(|e| anyhow::anyhow!("publish {i}: {e:?}"))?;
        }
        let secs = t.elapsed().as_secs_f64();
        // Let the last ones arrive.
        tokio::time::sleep(Duration::from_millis(1500)).await;
        anyhow::Ok(secs)
    });
    let stop = Command::new("kill")
        .args(["-TERM", &recorder.id().to_string()])
        .status();
    let status = recorder.wait()?;
    let secs = result?;
    stop?;
    if !status.success() {
        bail!("recorder_node exited with {status}");
    }
    let file = bag.join(format!(
        "{}_0.mcap",
        bag.file_name().and_then(|s| s.to_str()).unwrap_or("")
    ));
    let bytes = std::fs::read(&file).with_context(|| format!("no bag at {}", file.display()))?;
    let info = rc_recorder::read_info(&bytes);
    std::fs::remove_dir_all(&bag).ok();
    let recorded = info
        .topics
        .iter()
        .find(|t| t.name == "/bench/load")
        .map_or(0, |t| t.messages);
    println!(
        "published {n} in {secs:.2} s = {:.0} messages/s; recorded {recorded} ({} dropped), {} recorder readers, {} bytes",
        n as f64 / secs,
        n as u64 - recorded.min(n as u64),
        if reliable { "reliable" } else { "best-effort" },
        bytes.len()
    );
    Ok(())
}
