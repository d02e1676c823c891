//! The decision node: answers the world's decision requests with the decision network
//! of the episode's genome (sent in the spec), or of its own genome.
//!
//! Parameters: `genome` — a genome JSON file (`{"hidden": [...], "output": [...]}`, as
//! `evolver run --json` writes champions), `bridge-builder` for the hand-written
//! bridge builder, or empty for none (then every spec must carry a genome).

use std::pin::pin;

use anyhow::{Context, Result};
use clap::Parser;
use futures::StreamExt;
use rc_decision::Genome;
use rc_episode::decision::DecisionNode;
use rc_msgs::contract::Topic;
use rc_msgs::parameters::{Described, leaves};
use rc_msgs::rc::{AnimatState, Decision, EpisodeSpec};
use rc_ros::error::Inbound;
use rc_ros::node::{SuiteNode, run_main, shutdown_signal, start};
use serde::{Deserialize, Serialize};

/// The decision network as a ROS 2 node. Settings are ROS parameters:
/// `--ros-args -p genome:=FILE`.
#[derive(Parser)]
#[command(name = "decision_node", version, after_help = rc_ros::node::NODE_ARGS_HELP)]
struct Cli {}

#[derive(Clone, Debug, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
struct Settings {
    /// A genome JSON file, `bridge-builder`, or empty.
    genome: String,
}

impl Described for Settings {
    fn descriptions() -> Vec<(String, &'static str)> {
        leaves(&[(
            "genome",
            "A genome JSON file, bridge-builder, or empty (then every spec must carry one).",
        )])
        .collect()
    }
}

fn load(spec: &str) -> Result<Option<Genome>> {
    match spec {
        "" => Ok(None),
        "bridge-builder" => Ok(Some(Genome::bridge_builder())),
        path => {
            let text = std::fs::read_to_string(path)
                .with_context(|| format!("cannot read genome file {path}"))?;
            let g =
                serde_json::from_str(&text).with_context(|| format!("{path} is not a genome"))?;
            Ok(Some(g))
        }
    }
}

/// The node's name, unless `-r __node:=` renames it.
const NODE_NAME: &str = "decision";

fn main() -> std::process::ExitCode {
    run_main("decision_node", run)
}

async fn run() -> Result<()> {
    let (own, ros, settings) = start::<Settings>(NODE_NAME)?;
    Cli::parse_from(own);
    let genome = load(&settings.genome)?;
    let mut node = SuiteNode::new(NODE_NAME, &ros, &settings)?;
    let specs = node.subscription::<EpisodeSpec>(Topic::Spec)?;
    let states = node.subscription::<AnimatState>(Topic::State)?;
    let out = node.publisher::<Decision>(Topic::Decision)?;
    let mut decider = DecisionNode::new(genome.as_ref());
    let mut undecodable = 0u64;
    let mut specs = pin!(specs.async_stream());
    let mut states = pin!(states.async_stream());
    let mut stop = pin!(shutdown_signal());
    node.info(&format!(
        "decision ready ({})",
        if genome.is_some() {
            "with its own genome"
        } else {
            "genomes from the specs"
        }
    ));
    let mut busy = rc_ros::node::Busy::default();
    let mut since: std::time::Instant;
    loop {
        let handled = tokio::select! {
            r = &mut stop => { r?; break; }
            Some(m) = specs.next() => { since = std::time::Instant::now(); Inbound::read(Topic::Spec, m, |s| decider.on_spec(&s)) },
            Some(m) = states.next() => { since = std::time::Instant::now(); Inbound::read(Topic::State, m, |s| decider.on_state(&s).map(|d| d.into_iter().collect())) },
        };
        if let Some(decisions) = node.handled(handled, &mut undecodable) {
            for d in decisions {
                if let Err(e) = out.publish(d) {
                    node.warn(&format!("publish failed: {e:?}"));
                }
            }
            busy.add(since);
        }
    }
    node.flush_warnings();
    node.info(&format!(
        "decision stopping; dropped: {}, undecodable: {undecodable}, re-answered: {}; {}",
        decider.drops(),
        decider.reanswered(),
        busy.line()
    ));
    Ok(())
}
