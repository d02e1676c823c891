//! The recorder node: records every topic of the suite it discovers into a rosbag2 bag
//! (MCAP), flushing complete chunks and a valid `metadata.yaml` at least every
//! `flush_ms`, and finishing the bag on SIGINT or SIGTERM.
//!
//! Its parameters, with what each means: `recorder_node --print-parameters`.
//!
//! Reliable by default, unlike the suite's other readers: best effort loses about 0.5%
//! of the messages at 50,000 messages/s here (`recorder_bench -- --best-effort`), and a
//! recorder must not. The price: a recorder killed or frozen while it lags behind holds
//! the suite's writers until the vendored RustDDS stops counting it, 2 s after it fell
//! silent (vendor/README.md, patch 0006; docs/reliability.md has the figures). Stop it
//! with SIGINT or SIGTERM (it then says goodbye), or record with `reliable:=false`.

use std::collections::HashSet;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::pin::pin;
use std::time::Duration;

use anyhow::{Context as _, Result, bail};
use clap::Parser;
use futures::StreamExt;
use rc_msgs::contract::{Contract, Durability, Qos, Reliability};
use rc_msgs::definitions::MessageType;
use rc_msgs::parameters::{Described, leaves};
use rc_recorder::{BagMetadata, BagWriter, TopicId};
use rc_ros::node::{SuiteNode, run_main, shutdown_signal, start};
use rc_ros::raw::{RawAdapter, RawCdr, ros_type_name, rtps_nanos};
use rc_ros::ros2_client::dds::rustdds::{QosPolicies, TopicKind};
use serde::{Deserialize, Serialize};

/// Records the suite's topics to a rosbag2 bag. Settings are ROS parameters:
/// `--ros-args -p out:=DIR -p topics:=/world/state,/clock`.
#[derive(Parser)]
#[command(name = "recorder_node", version, after_help = rc_ros::node::NODE_ARGS_HELP)]
struct Cli {}

#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
struct Settings {
    out: String,
    topics: String,
    flush_ms: u64,
    discover_ms: u64,
    reliable: bool,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            out: String::new(),
            topics: String::new(),
            flush_ms: 1000,
            discover_ms: 200,
            reliable: true,
        }
    }
}

impl Described for Settings {
    fn descriptions() -> Vec<(String, &'static str)> {
        leaves(&[
            ("out", "The bag directory; empty: bags/<UTC date-time>."),
            (
                "topics",
                "Comma-separated topics to record; empty: every topic discovered.",
            ),
            (
                "flush_ms",
                "Complete chunks and metadata.yaml reach the disk at least this often.",
            ),
            (
                "discover_ms",
                "How often to look for new topics, in milliseconds.",
            ),
            (
                "reliable",
                "Reliable readers (no loss; a dead or frozen recorder holds writers for up to 2 s).",
            ),
        ])
        .collect()
    }
}

/// One received message, from a reader task to the writer.
struct Received {
    topic: TopicId,
    log_ns: u64,
    publish_ns: u64,
    payload: RawCdr,
}

/// The node's name, unless `-r __node:=` renames it.
const NODE_NAME: &str = "recorder";

fn main() -> std::process::ExitCode {
    run_main("recorder_node", run)
}

/// Writes `metadata.yaml` atomically (a reader never sees half a file).
fn write_metadata(dir: &Path, meta: &BagMetadata) -> Result<()> {
    let tmp = dir.join("metadata.yaml.tmp");
    std::fs::write(&tmp, meta.to_yaml())
        .with_context(|| format!("cannot write {}", tmp.display()))?;
    std::fs::rename(&tmp, dir.join("metadata.yaml")).context("cannot replace metadata.yaml")?;
    Ok(())
}

/// The contract's entry for a fully qualified topic name, in any namespace.
fn contract_topic(name: &str) -> Option<&'static rc_msgs::contract::TopicSpec> {
    Contract::get()
        .topics
        .iter()
        .find(|t| name.ends_with(&format!("/{}", t.name)))
}

fn contract_type(name: &str) -> Option<&'static str> {
    contract_topic(name).map(|t| t.type_name.as_str())
}

/// The offered QoS to note for a topic: the contract's for the suite's own topics,
/// reliable and volatile for others.
fn offered_qos(name: &str) -> Qos {
    contract_topic(name).map(|t| t.qos).unwrap_or(Qos {
        reliability: Reliability::Reliable,
        durability: Durability::Volatile,
        depth: 10,
    })
}

async fn run() -> Result<()> {
    let (own, ros, settings) = start::<Settings>(NODE_NAME)?;
    Cli::parse_from(own);
    let node = SuiteNode::new(NODE_NAME, &ros, &settings)?;
    let dir = if settings.out.is_empty() {
        PathBuf::from("bags").join(chrono::Utc::now().format("%Y%m%d-%H%M%S").to_string())
    } else {
        PathBuf::from(&settings.out)
    };
    if dir.join("metadata.yaml").exists() {
        bail!(
            "{} already holds a bag; choose another -p out:=DIR",
            dir.display()
        );
    }
    std::fs::create_dir_all(&dir).with_context(|| format!("cannot create {}", dir.display()))?;
    let name = dir
        .file_name()
        .and_then(|n| n.to_str())
        .context("the bag directory needs a name")?
        .to_string();
    let file = format!("{name}_0.mcap");
    let out = File::create(dir.join(&file)).with_context(|| format!("cannot create {file}"))?;
    let mut bag = BagWriter::new(BufWriter::new(out), &file)?;
    write_metadata(&dir, &bag.metadata())?;
    // In a namespace, a recorder records that suite only (plus /rosout, which all share).
    let scope = ros
        .namespace
        .as_deref()
        .filter(|n| *n != "/")
        .map(|n| format!("{}/", n.trim_end_matches('/')));
    let wanted: HashSet<String> = settings
        .topics
        .split(',')
        .map(str::trim)
        .filter(|t| !t.is_empty())
        .map(String::from)
        .collect();
    node.info(&format!("recording to {}", dir.display()));

    let participant = node.context().domain_participant();
    let subscriber = participant
        .create_subscriber(&QosPolicies::qos_none())
        .map_err(|e| anyhow::anyhow!("cannot create a subscriber: {e:?}"))?;
    let (tx, mut rx) = tokio::sync::mpsc::unbounded_channel::<Received>();
    let mut known: HashSet<String> = HashSet::new();
    let mut discover = tokio::time::interval(Duration::from_millis(settings.discover_ms.max(10)));
    let mut flush = tokio::time::interval(Duration::from_millis(settings.flush_ms.max(10)));
    let mut stop = pin!(shutdown_signal());
    let mut received = 0u64;
    loop {
        tokio::select! {
            r = &mut stop => { r?; break; }
            Some(m) = rx.recv() => {
                bag.write(m.topic, m.log_ns, m.publish_ns, &m.payload.0)?;
                received += 1;
            }
            _ = flush.tick() => {
                bag.flush()?;
                write_metadata(&dir, &bag.metadata())?;
            }
            _ = discover.tick() => {
                for t in node.context().discovered_topics() {
                    // ROS topics only ("rt/"; services and actions are "rq/", "rr/").
                    let Some(rest) = t.name.strip_prefix("rt/") else { continue };
                    let topic_name = format!("/{rest}");
                    let Some(ros_type) = ros_type_name(&t.type_name) else { continue };
                    let in_scope = scope
                        .as_deref()
                        .is_none_or(|p| topic_name.starts_with(p) || topic_name == "/rosout");
                    if !in_scope
                        || known.contains(&topic_name)
                        || (!wanted.is_empty() && !wanted.contains(&topic_name))
                    {
                        continue;
                    }
                    // A suite topic is recorded with the contract's type only (ros2-client's
                    // own /clock reader announces builtin_interfaces/msg/Time there).
                    if contract_type(&topic_name).is_some_and(|c| c != ros_type) {
                        continue;
                    }
                    known.insert(topic_name.clone());
                    if MessageType::parse(&ros_type).is_none() {
                        node.warn(&format!("not recording {topic_name} ({ros_type}): its definition is not in msgs/"));
                        continue;
                    }
                    let qos = offered_qos(&topic_name);
                    let id = bag.add_topic(&topic_name, &ros_type, qos)?;
                    let profile = rc_ros::ros2_client::QosProfile::publisher_default()
                        .history(rc_ros::ros2_client::qos::History::KeepLast { depth: 1024 });
                    let profile = if settings.reliable {
                        profile.reliability_reliable(rc_ros::ros2_client::qos::WhenFull::DEFAULT)
                    } else {
                        profile.reliability_best_effort()
                    };
                    let dds_qos: QosPolicies = (&profile).into();
                    let topic = participant
                        .create_topic(t.name.clone(), t.type_name.clone(), &dds_qos, TopicKind::NoKey)
                        .map_err(|e| anyhow::anyhow!("cannot open topic {topic_name}: {e:?}"))?;
                    let reader = subscriber
                        .create_simple_datareader_no_key::<RawCdr, RawAdapter>(&topic, Some(dds_qos))
                        .map_err(|e| anyhow::anyhow!("cannot read {topic_name}: {e:?}"))?;
                    let tx = tx.clone();
                    // As rosbag2 records with --use-sim-time: the log time is /clock's.
                    let clock = ros.use_sim_time.then(|| node.clock());
                    tokio::spawn(async move {
                        let stream = reader.as_async_stream();
                        let mut stream = pin!(stream);
                        while let Some(Ok(change)) = stream.next().await {
                            let log_ns = match &clock {
                                Some(clock) => clock.now().to_nanos().max(0) as u64,
                                None => rtps_nanos(change.receive_instant.to_ticks()),
                            };
                            let publish_ns = change.source_timestamp().map_or(log_ns, |s| rtps_nanos(s.to_ticks()));
                            let m = Received { topic: id, log_ns, publish_ns, payload: change.into_value() };
                            if tx.send(m).is_err() {
                                break;
                            }
                        }
                    });
                    node.info(&format!("recording {topic_name} ({ros_type})"));
                }
            }
        }
    }
    // Whatever was sent before the signal goes in too: the readers go on until none
    // has had a message for QUIET (at most DRAIN). A recorder that lags (two worker
    // groups at full speed here) would otherwise lose its last second, as the suite's
    // nodes are stopped at the same time.
    const QUIET: Duration = Duration::from_millis(300);
    const DRAIN: Duration = Duration::from_secs(5);
    let draining = tokio::time::Instant::now();
    while draining.elapsed() < DRAIN {
        match tokio::time::timeout(QUIET, rx.recv()).await {
            Ok(Some(m)) => {
                bag.write(m.topic, m.log_ns, m.publish_ns, &m.payload.0)?;
                received += 1;
            }
            Ok(None) | Err(_) => break,
        }
    }
    let (meta, mut out) = bag.finish()?;
    out.flush().context("cannot flush the bag")?;
    write_metadata(&dir, &meta)?;
    node.info(&format!(
        "bag {} finished: {received} messages on {} topics",
        dir.display(),
        meta.topics.len()
    ));
    Ok(())
}
