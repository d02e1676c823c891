//! The shortest planner node: the RC task's side of `planner_node` (no maps, no nav2
//! action), serving the lockstep protocol over ROS 2 topics. `cargo run --release -p
//! rc_suite --example serve_planner -- --ros-args -p method:=wavefront`, then
//! `launch_scripts/suite.sh demo --planner "target/release/examples/serve_planner"`.
use std::pin::pin;

use futures::StreamExt;
use rc_episode::planner::{PlannerNode, PlannerSettings};
use rc_msgs::contract::Topic;
use rc_msgs::rc::{ActivityLandscape, AnimatState, Decision, EpisodeSpec, NextCell, ObjectGrid};
use rc_ros::error::Inbound;
use rc_ros::node::{SuiteNode, run_main, shutdown_signal, start};

/// The node's name, unless `-r __node:=` renames it.
const NODE_NAME: &str = "planner";

fn main() -> std::process::ExitCode {
    run_main("serve_planner", run)
}

async fn run() -> anyhow::Result<()> {
    // `--ros-args` (names, remaps, `-p` parameters) as every node of the suite takes them.
    let (_own, ros, settings) = start::<PlannerSettings>(NODE_NAME)?;
    let mut planner = PlannerNode::new(settings.clone())?; // the pure state machine
    let mut node = SuiteNode::new(NODE_NAME, &ros, &settings)?; // the DDS side
    let specs = node.subscription::<EpisodeSpec>(Topic::Spec)?;
    let grids = node.subscription::<ObjectGrid>(Topic::Objects)?;
    let decisions = node.subscription::<Decision>(Topic::Decision)?;
    let moves = node.subscription::<AnimatState>(Topic::Move)?;
    let landscapes = node.publisher::<ActivityLandscape>(Topic::Landscape)?;
    let next_cells = node.publisher::<NextCell>(Topic::NextCell)?;
    let (mut specs, mut grids) = (pin!(specs.async_stream()), pin!(grids.async_stream()));
    let (mut decisions, mut moves) = (pin!(decisions.async_stream()), pin!(moves.async_stream()));
    let mut stop = pin!(shutdown_signal());
    let mut undecodable = 0;
    loop {
        // Each message goes to the state machine, which answers with what to send.
        let handled = tokio::select! {
            r = &mut stop => { r?; break; }
            Some(m) = specs.next() => Inbound::read(Topic::Spec, m, |s| planner.on_spec(&s)),
            Some(m) = grids.next() => Inbound::read(Topic::Objects, m, |g| planner.on_grid(&g).map(|a| a.into_iter().collect())),
            Some(m) = decisions.next() => Inbound::read(Topic::Decision, m, |d| planner.on_decision(&d).map(|a| a.into_iter().collect())),
            Some(m) = moves.next() => Inbound::read(Topic::Move, m, |s| planner.on_state(&s).map(|a| a.into_iter().collect())),
        };
        for (landscape, next) in node.handled(handled, &mut undecodable).unwrap_or_default() {
            next_cells
                .publish(next)
                .map_err(|e| anyhow::anyhow!("{e:?}"))?;
            landscapes
                .publish(landscape)
                .map_err(|e| anyhow::anyhow!("{e:?}"))?;
        }
    }
    node.info(&format!("stopping; dropped: {}", planner.drops()));
    Ok(())
}
