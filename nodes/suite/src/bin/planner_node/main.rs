//! The planner node: answers the world's move requests with gradient ascent on the
//! settled shunting landscape (or, with `-p method:=wavefront`, the wavefront's), and
//! publishes the landscape it climbed; and plans on maps ([`map_planning`]) with the
//! planners `planner_plugins` names, as nav2's planner_server does.
//!
//! Parameters: `PlannerSettings` (`planner_node --print-parameters` lists them all).

use std::pin::pin;

use anyhow::Result;
use clap::Parser;
use futures::StreamExt;
use rc_episode::planner::{PlannerNode, PlannerSettings, landscape_grid};
use rc_msgs::contract::Topic;
use rc_msgs::lifecycle::CallbackReturn;
use rc_msgs::rc::{ActivityLandscape, AnimatState, Decision, EpisodeSpec, NextCell, ObjectGrid};
use rc_msgs::standard::lifecycle_msgs::Transition;
use rc_msgs::standard::nav_msgs::OccupancyGrid;
use rc_ros::error::Inbound;
use rc_ros::lifecycle::{Lifecycle, LifecycleRequest};
use rc_ros::node::{SuiteNode, run_main, shutdown_signal, start};
use rc_ros::ros2_client::ros2::LogLevel;
use tokio::sync::watch;

mod actions;
mod map_planning;

/// Yang & Meng's shunting planner as a ROS 2 node. Settings are ROS parameters:
/// `--ros-args -p shunting.a:=12`.
#[derive(Parser)]
#[command(name = "planner_node", version, after_help = rc_ros::node::NODE_ARGS_HELP)]
struct Cli {}

/// A method's parameter value (`shunting`, `wavefront`), from its serde name.
fn method_name(kind: rc_shunting::PlannerKind) -> String {
    serde_json::to_value(kind)
        .ok()
        .and_then(|v| v.as_str().map(String::from))
        .unwrap_or_default()
}

/// The next request to a managed node's lifecycle services; never, for a node that is
/// not managed.
async fn next_request(lifecycle: &Option<Lifecycle>) -> Result<LifecycleRequest, String> {
    match lifecycle {
        Some(l) => l.next().await,
        None => std::future::pending().await,
    }
}

/// What each transition does to the node: activation starts its service, deactivation
/// and shutdown stop it; configure and cleanup change nothing (its settings are fixed
/// at start, and the map it has is kept: `map` is latched, a fresh reader would get it
/// again).
fn on_transition(id: u8, active: &watch::Sender<bool>) -> CallbackReturn {
    match id {
        Transition::TRANSITION_ACTIVATE => {
            active.send_replace(true);
        }
        Transition::TRANSITION_DEACTIVATE
        | Transition::TRANSITION_UNCONFIGURED_SHUTDOWN
        | Transition::TRANSITION_INACTIVE_SHUTDOWN
        | Transition::TRANSITION_ACTIVE_SHUTDOWN => {
            active.send_replace(false);
        }
        _ => {}
    }
    CallbackReturn::Success
}

/// The node's name, unless `-r __node:=` renames it.
const NODE_NAME: &str = "planner";

fn main() -> std::process::ExitCode {
    run_main("planner_node", run)
}

async fn run() -> Result<()> {
    let (own, ros, settings) = start::<PlannerSettings>(NODE_NAME)?;
    Cli::parse_from(own);
    let mut planner = PlannerNode::new(settings.clone())?;
    let mut node = SuiteNode::new(NODE_NAME, &ros, &settings)?;
    let specs = node.subscription::<EpisodeSpec>(Topic::Spec)?;
    let grids = node.subscription::<ObjectGrid>(Topic::Objects)?;
    let decisions = node.subscription::<Decision>(Topic::Decision)?;
    let states = node.subscription::<AnimatState>(Topic::Move)?;
    let landscapes = node.publisher::<ActivityLandscape>(Topic::Landscape)?;
    let grids_out = node.publisher::<OccupancyGrid>(Topic::LandscapeGrid)?;
    let next_cells = node.publisher::<NextCell>(Topic::NextCell)?;
    // A managed node serves only while active; any other is active from the start.
    let mut lifecycle = settings.managed.then(|| node.lifecycle()).transpose()?;
    let mut heartbeat = match settings.managed {
        true => node.heartbeat(settings.bond_heartbeat_period)?,
        false => None,
    };
    let mut beats = tokio::time::interval(
        heartbeat
            .as_ref()
            .map_or(std::time::Duration::from_secs(3600), |h| h.period()),
    );
    beats.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Delay);
    let (active, is_active) = watch::channel(!settings.managed);
    // Plans on a map (map, goal_pose, nav2's compute_path_to_pose) beside the RC task.
    let (log, mut map_log) = tokio::sync::mpsc::unbounded_channel();
    let map_task = tokio::spawn(
        map_planning::MapPlanning::new(&mut node, settings.clone(), is_active.clone(), log)?.run(),
    );
    let mut undecodable = 0u64;
    let mut specs = pin!(specs.async_stream());
    let mut grids = pin!(grids.async_stream());
    let mut decisions = pin!(decisions.async_stream());
    let mut states = pin!(states.async_stream());
    let mut stop = pin!(shutdown_signal());
    node.info(&format!(
        "planner ready ({}{})",
        method_name(settings.method),
        if settings.managed {
            ", managed: unconfigured until a lifecycle manager configures and activates it"
        } else {
            ""
        }
    ));
    let mut busy = rc_ros::node::Busy::default();
    let mut since: std::time::Instant;
    loop {
        // Inactive, the RC task's messages wait in their readers.
        let serving = *is_active.borrow();
        let beating = heartbeat.as_ref().is_some_and(|h| h.beating());
        let handled = tokio::select! {
            r = &mut stop => { r?; break; }
            _ = beats.tick(), if beating => {
                if let Some(Err(e)) = heartbeat.as_mut().map(|h| h.beat()) {
                    node.warn_throttled("bond", &e);
                }
                continue;
            }
            r = next_request(&lifecycle) => {
                let request = match r {
                    Ok(request) => request,
                    Err(e) => {
                        node.warn_throttled("lifecycle", &e);
                        continue;
                    }
                };
                let Some(l) = lifecycle.as_mut() else { continue };
                let before = l.state_label();
                match l.answer(request, |id| on_transition(id, &active)).await {
                    Ok(Some((asked, done))) => node.info(&format!(
                        "lifecycle: transition {} {:?} from {before}: {}, now {}",
                        asked.id,
                        asked.label,
                        if done { "done" } else { "refused" },
                        l.state_label()
                    )),
                    Ok(None) => {}
                    Err(e) => node.warn(&format!("lifecycle: {e}")),
                }
                // As nav2's servers: a bond while active, broken on leaving it.
                if let Some(h) = heartbeat.as_mut().filter(|h| h.beating() != l.is_active()) {
                    match h.set(l.is_active()) {
                        Ok(()) if h.beating() => node.info(&format!(
                            "bond: heartbeat every {:?} while active",
                            h.period()
                        )),
                        Ok(()) => node.info("bond: ended (no longer active)"),
                        Err(e) => node.warn(&e),
                    }
                    beats.reset();
                }
                continue;
            }
            // The map task's lines: the node is this task's to log through.
            // Its warnings are about what came from outside (maps, goals): throttled by
            // what precedes their first colon (the topic, or what was refused).
            Some((level, line)) = map_log.recv() => {
                match (level, line.split_once(": ")) {
                    (LogLevel::Warn, Some((key, detail))) => node.warn_throttled(key, detail),
                    _ => node.log(level, &line),
                }
                continue;
            }
            Some(m) = specs.next(), if serving => { since = std::time::Instant::now(); Inbound::read(Topic::Spec, m, |s| planner.on_spec(&s)) },
            Some(m) = grids.next(), if serving => { since = std::time::Instant::now(); Inbound::read(Topic::Objects, m, |g| planner.on_grid(&g).map(|a| a.into_iter().collect())) },
            Some(m) = decisions.next(), if serving => { since = std::time::Instant::now(); Inbound::read(Topic::Decision, m, |d| planner.on_decision(&d).map(|a| a.into_iter().collect())) },
            Some(m) = states.next(), if serving => { since = std::time::Instant::now(); Inbound::read(Topic::Move, m, |s| planner.on_state(&s).map(|a| a.into_iter().collect())) },
        };
        if let Some(answers) = node.handled(handled, &mut undecodable) {
            for (landscape, next) in answers {
                if settings.answer_delay_ms > 0 {
                    tokio::time::sleep(std::time::Duration::from_millis(settings.answer_delay_ms))
                        .await;
                }
                // The answer first (the world waits for it), then the landscape, then
                // (for viewers) the landscape as a grid.
                let grid = settings.viewer_topics.then(|| landscape_grid(&landscape));
                let r = next_cells
                    .publish(next)
                    .map_err(|e| format!("{e:?}"))
                    .and_then(|()| landscapes.publish(landscape).map_err(|e| format!("{e:?}")))
                    .and_then(|()| match grid {
                        Some(g) => grids_out.publish(g).map_err(|e| format!("{e:?}")),
                        None => Ok(()),
                    });
                if let Err(e) = r {
                    node.warn(&format!("publish failed: {e}"));
                }
            }
            busy.add(since);
        }
    }
    node.flush_warnings();
    map_task.abort();
    node.info(&format!(
        "planner stopping; dropped: {}, undecodable: {undecodable}, re-answered: {}; {}",
        planner.drops(),
        planner.reanswered(),
        busy.line()
    ));
    Ok(())
}
