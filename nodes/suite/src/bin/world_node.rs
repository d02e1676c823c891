//! The world node: runs episodes as the lockstep protocol's world (`msgs/topics.json`).
//!
//! Parameters (`-p name:=value`): the fields of `WorldSettings`, dotted
//! (`map.stones`, `episode.step_limit`, `step_ms`, `frame_id`).

use std::pin::pin;

use anyhow::Result;
use clap::Parser;
use futures::StreamExt;
use rc_episode::world::{Out, World, WorldSettings};
use rc_msgs::contract::Topic;
use rc_msgs::rc::{AnimatState, Decision, EpisodeResult, EpisodeSpec, NextCell, ObjectGrid};
use rc_msgs::standard::nav_msgs::OccupancyGrid;
use rc_msgs::standard::rosgraph_msgs::Clock;
use rc_msgs::standard::visualization_msgs::MarkerArray;
use rc_ros::error::Inbound;
use rc_ros::node::{SuiteNode, run_main, shutdown_signal, start};
use rc_ros::ros2_client::Publisher;

/// The river-crossing world as a ROS 2 node. Settings are ROS parameters: pass them as
/// `--ros-args -p name:=value` (see `docs/nodes.md`).
#[derive(Parser)]
#[command(name = "world_node", version, after_help = rc_ros::node::NODE_ARGS_HELP)]
struct Cli {}

struct Pubs {
    occupancy: Publisher<OccupancyGrid>,
    /// The latest occupancy grid, held back while nobody subscribes: the topic is
    /// transient local (a viewer joining late gets the map, as from a map server), and
    /// RustDDS keeps up to 8,192 samples of such a writer that no reader has acked.
    /// Sent when a subscriber appears.
    held: Option<OccupancyGrid>,
    objects: Publisher<ObjectGrid>,
    state: Publisher<AnimatState>,
    moves: Publisher<AnimatState>,
    animat: Publisher<MarkerArray>,
    clock: Publisher<Clock>,
    result: Publisher<EpisodeResult>,
}

impl Pubs {
    fn send(&mut self, node: &SuiteNode, outs: Vec<Out>) {
        for out in outs {
            let r = match out {
                Out::Occupancy(m) => {
                    self.held = Some(m);
                    self.occupancy_if_watched(node);
                    Ok(())
                }
                Out::Objects(m) => self.objects.publish(m).map_err(|e| format!("{e:?}")),
                Out::State(m) if m.phase == AnimatState::PHASE_MOVE => {
                    self.moves.publish(m).map_err(|e| format!("{e:?}"))
                }
                Out::State(m) => self.state.publish(m).map_err(|e| format!("{e:?}")),
                Out::Animat(m) => self.animat.publish(m).map_err(|e| format!("{e:?}")),
                Out::Clock(m) => self.clock.publish(m).map_err(|e| format!("{e:?}")),
                Out::Result(m) => {
                    // Per episode: debug (an evolution runs hundreds of thousands).
                    node.debug(&format!(
                        "episode {} ended: outcome {} after {} steps",
                        m.episode_id, m.outcome, m.steps
                    ));
                    self.result.publish(m).map_err(|e| format!("{e:?}"))
                }
            };
            if let Err(e) = r {
                node.warn(&format!("publish failed: {e}"));
            }
        }
    }

    /// Publishes the held occupancy grid if anyone subscribes to it.
    fn occupancy_if_watched(&mut self, node: &SuiteNode) {
        if self.held.is_some() && self.occupancy.get_subscription_count(node.node()) > 0 {
            let m = self.held.take().expect("checked");
            if let Err(e) = self.occupancy.publish(m) {
                node.warn(&format!("publish failed: {e:?}"));
            }
        }
    }
}

/// The node's name, unless `-r __node:=` renames it.
const NODE_NAME: &str = "world";

fn main() -> std::process::ExitCode {
    run_main("world_node", run)
}

async fn run() -> Result<()> {
    let (own, ros, settings) = start::<WorldSettings>(NODE_NAME)?;
    Cli::parse_from(own);
    settings.map.validate()?;
    let mut node = SuiteNode::new(NODE_NAME, &ros, &settings)?;
    let specs = node.subscription::<EpisodeSpec>(Topic::Spec)?;
    let decisions = node.subscription::<Decision>(Topic::Decision)?;
    let next_cells = node.subscription::<NextCell>(Topic::NextCell)?;
    let mut pubs = Pubs {
        occupancy: node.publisher(Topic::Occupancy)?,
        held: None,
        objects: node.publisher(Topic::Objects)?,
        state: node.publisher(Topic::State)?,
        moves: node.publisher(Topic::Move)?,
        animat: node.publisher(Topic::Animat)?,
        clock: node.publisher(Topic::Clock)?,
        result: node.publisher(Topic::Result)?,
    };
    let resend = std::time::Duration::from_millis(settings.resend_ms.max(1) as u64);
    let mut world = World::new(settings);
    let mut resends = 0u64;
    let mut last_progress = tokio::time::Instant::now();
    let mut undecodable = 0u64;
    let mut busy = rc_ros::node::Busy::default();
    let mut since: std::time::Instant;
    let mut specs = pin!(specs.async_stream());
    let mut decisions = pin!(decisions.async_stream());
    let mut next_cells = pin!(next_cells.async_stream());
    let mut stop = pin!(shutdown_signal());
    // How often a held occupancy grid looks for a subscriber.
    let mut watch = tokio::time::interval(std::time::Duration::from_millis(250));
    node.info("world ready");
    loop {
        let waiting = world.request().is_some();
        let handled = tokio::select! {
            r = &mut stop => { r?; break; }
            _ = watch.tick(), if pubs.held.is_some() => {
                pubs.occupancy_if_watched(&node);
                continue;
            }
            _ = tokio::time::sleep_until(last_progress + resend), if waiting => {
                since = std::time::Instant::now();
                resends += 1;
                Inbound::Handled(world.resend())
            }
            Some(m) = specs.next() => { since = std::time::Instant::now(); Inbound::read(Topic::Spec, m, |s| world.on_spec(&s)) },
            Some(m) = decisions.next() => { since = std::time::Instant::now(); Inbound::read(Topic::Decision, m, |d| world.on_decision(&d)) },
            Some(m) = next_cells.next() => { since = std::time::Instant::now(); Inbound::read(Topic::NextCell, m, |n| world.on_next_cell(&n)) },
        };
        if let Some(outs) = node.handled(handled, &mut undecodable) {
            last_progress = tokio::time::Instant::now();
            pubs.send(&node, outs);
            busy.add(since);
        }
    }
    node.flush_warnings();
    let (steps, requests) = world.totals();
    node.info(&format!("world ran {steps} steps, {requests} requests"));
    node.info(&format!(
        "world stopping; dropped: {}, undecodable: {undecodable}, requests re-sent: {resends}; {}",
        world.drops(),
        busy.line()
    ));
    Ok(())
}
