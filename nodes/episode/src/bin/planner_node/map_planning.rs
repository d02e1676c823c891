//! The planner node's general-grid side: plans on a ROS map (and its updates on
//! `map_updates`) for `goal_pose` (answered on `plan`) and for nav2's
//! `ComputePathToPose` action, and publishes each field it
//! settles on `planner/map_landscape`.
//! It runs as its own task, so that the RC task's lockstep answers never wait for a
//! plan on a large map; the planning itself runs on a blocking thread. Its log lines go
//! to the node's task, which owns the node, and from there to the terminal and
//! `/rosout` like every other line of the node.

use std::pin::pin;
use std::sync::Arc;
use std::time::{Duration, Instant};

use anyhow::Result;
use futures::StreamExt;
use rc_episode::planner::{PlannerPlugin, PlannerSettings};
use rc_maps::tf::TfBuffer;
use rc_maps::{MapFrame, MapPlan, SettledGoal};
use rc_msgs::contract::Topic;
use rc_msgs::standard::builtin_interfaces::Duration as RosDuration;
use rc_msgs::standard::geometry_msgs::{Pose, PoseStamped};
use rc_msgs::standard::map_msgs::OccupancyGridUpdate;
use rc_msgs::standard::nav_msgs::{OccupancyGrid, Path};
use rc_msgs::standard::nav2_msgs::{
    COMPUTE_PATH_TO_POSE, COMPUTE_PATH_TO_POSE_NAME, ComputePathToPoseFeedback as Feedback,
    ComputePathToPoseGoal as Goal, ComputePathToPoseResult as Outcome,
};
use rc_msgs::standard::tf2_msgs::{TF, TF_STATIC, TFMessage};
use rc_ros::action::{Server, Wire};
use rc_ros::error::received;
use rc_ros::node::{SuiteNode, now};
use rc_ros::ros2_client::action::GoalEndStatus;
use rc_ros::ros2_client::ros2::LogLevel;
use rc_ros::ros2_client::{Publisher, Subscription};
use tokio::sync::mpsc::UnboundedSender;
use tokio::sync::watch;

/// A log line for the node's task to write.
pub type Line = (LogLevel, String);

/// Everything the task owns: its subscriptions, and the state they change.
pub struct MapPlanning {
    tf: Subscription<TFMessage>,
    tf_static: Subscription<TFMessage>,
    maps: Subscription<OccupancyGrid>,
    updates: Subscription<OccupancyGridUpdate>,
    goals: Subscription<PoseStamped>,
    starts: Subscription<PoseStamped>,
    state: State,
}

struct State {
    settings: PlannerSettings,
    plans: Publisher<Path>,
    landscapes: Publisher<OccupancyGrid>,
    action: Server<Goal, Outcome, Feedback>,
    /// The map as taken, unknown cells crossed.
    map: Option<Arc<MapFrame>>,
    /// The same map with unknown cells blocked, for plugins that do not allow them;
    /// made on their first plan.
    strict_map: Option<Arc<MapFrame>>,
    /// Counts the maps taken: a kept field belongs to one of them.
    map_version: u64,
    /// The last field settled, the map version it was settled on, and whether unknown
    /// cells were crossed. A request for a goal in the same cell, with the same planner
    /// and reading of the map, follows it again on the same map (the field depends on
    /// the map and the goal, not on the start), and starts the settle from it on a
    /// changed one.
    kept: Option<(u64, bool, Arc<SettledGoal>)>,
    start: Option<Pose>,
    /// The robot's transforms.
    tf: TfBuffer,
    /// Whether the node serves: a managed node only while it is active.
    active: watch::Receiver<bool>,
    log: UnboundedSender<Line>,
}

/// How a plan's field was had.
#[derive(Clone, Copy, PartialEq)]
enum Field {
    /// Settled from the single-path bound.
    Cold,
    /// The map changed since the kept field (same goal, same size): settled from it.
    Warm,
    /// The kept field itself: same map, same goal.
    Kept,
}

/// A plan, how it was made, and what it took.
struct Planned {
    plan: MapPlan,
    field: Field,
    settle_time: Duration,
    follow_time: Duration,
    /// All the plan took, the goal's search and the path included.
    took: Duration,
}

impl Planned {
    /// The log line: the path, how the field was had, and the times.
    fn describe(&self) -> String {
        let (settle, path) = (self.settle_time, self.follow_time);
        let how = match self.field {
            Field::Cold => format!("cold: settled in {settle:?}, path in {path:?}"),
            Field::Warm => format!(
                "warm: the map changed, re-settled from the last field in {settle:?}, path in {path:?}"
            ),
            Field::Kept => format!("same map and goal: the kept field, path in {path:?}"),
        };
        format!(
            "plan: {} poses, {:.2} m ({how})",
            self.plan.path.poses.len(),
            self.plan.length
        )
    }
}

/// Why a managed node that is not active does not plan.
const INACTIVE: &str =
    "the node is not active (a managed node plans only while a lifecycle manager has it active)";

/// How long a finished action goal waits for its client to ask for the result.
const RESULT_WAIT: Duration = Duration::from_secs(10);

/// Why a request was not planned: nav2's code and the reason.
struct Refusal(u16, String);

impl MapPlanning {
    pub fn new(
        node: &mut SuiteNode,
        settings: PlannerSettings,
        active: watch::Receiver<bool>,
        log: UnboundedSender<Line>,
    ) -> Result<MapPlanning> {
        if settings.planner_plugins.is_empty() {
            anyhow::bail!("planner_plugins is empty: name at least one planner");
        }
        for (name, plugin) in &settings.plugins {
            if !(plugin.tolerance.is_finite() && plugin.tolerance >= 0.0) {
                anyhow::bail!(
                    "{name}.tolerance {} is not a distance (0 or more metres)",
                    plugin.tolerance
                );
            }
        }
        // tf2's listeners': reliable, the last 100; the fixed ones transient local.
        let tf_qos = rc_ros::ros2_client::QosProfile::publisher_default()
            .history(rc_ros::ros2_client::qos::History::KeepLast { depth: 100 });
        Ok(MapPlanning {
            tf: node.subscription_named(
                TF,
                tf_qos
                    .clone()
                    .durability(rc_ros::ros2_client::qos::Durability::Volatile),
            )?,
            tf_static: node.subscription_named(
                TF_STATIC,
                tf_qos.durability(rc_ros::ros2_client::qos::Durability::TransientLocal),
            )?,
            maps: node.latched_subscription(Topic::Map)?,
            // Reliable: an update lost would leave the map wrong until the next whole one.
            updates: node.latched_subscription(Topic::MapUpdates)?,
            goals: node.subscription(Topic::Goal)?,
            starts: node.latched_subscription(Topic::Start)?,
            state: State {
                settings,
                plans: node.publisher(Topic::Plan)?,
                landscapes: node.publisher(Topic::MapLandscape)?,
                action: node.action_server(COMPUTE_PATH_TO_POSE_NAME, COMPUTE_PATH_TO_POSE)?,
                map: None,
                strict_map: None,
                map_version: 0,
                kept: None,
                start: None,
                tf: TfBuffer::default(),
                active,
                log,
            },
        })
    }

    /// Serves until the task is dropped.
    pub async fn run(self) {
        let MapPlanning {
            tf,
            tf_static,
            maps,
            updates,
            goals,
            starts,
            mut state,
        } = self;
        let mut tf = pin!(tf.async_stream());
        let mut tf_static = pin!(tf_static.async_stream());
        let mut maps = pin!(maps.async_stream());
        let mut updates = pin!(updates.async_stream());
        let mut goals = pin!(goals.async_stream());
        let mut starts = pin!(starts.async_stream());
        loop {
            tokio::select! {
                // Maps and their updates before goals: a goal plans on every map message
                // that had arrived when it did (DDS orders messages per writer only, so
                // a client that wants its update planned on waits for its
                // acknowledgement before sending the goal).
                biased;
                Some(m) = maps.next() => match received(m) {
                    Ok(m) => state.on_map(&m),
                    Err(e) => state.warn(format!("map: {e}")),
                },
                Some(u) = updates.next() => match received(u) {
                    Ok(u) => state.on_update(&u),
                    Err(e) => state.warn(format!("map_updates: {e}")),
                },
                Some(m) = tf_static.next() => match received(m) {
                    Ok(m) => state.on_tf(&m, true),
                    Err(e) => state.warn(format!("{TF_STATIC}: {e}")),
                },
                Some(m) = tf.next() => match received(m) {
                    Ok(m) => state.on_tf(&m, false),
                    Err(e) => state.warn(format!("{TF}: {e}")),
                },
                Some(m) = starts.next() => match received(m) {
                    Ok(s) => state.start = Some(s.pose),
                    Err(e) => state.warn(format!("planner/start: {e}")),
                },
                Some(m) = goals.next() => match received(m) {
                    Ok(g) => state.on_goal_pose(g).await,
                    Err(e) => state.warn(format!("goal_pose: {e}")),
                },
                handle = state.action.receive_new_goal() => match handle {
                    Ok(h) => state.on_action_goal(h).await,
                    Err(e) => state.warn(format!("{COMPUTE_PATH_TO_POSE_NAME}: {e:?}")),
                },
            }
        }
    }
}

impl State {
    fn info(&self, line: String) {
        // The node's task has gone only when the node is stopping.
        let _ = self.log.send((LogLevel::Info, line));
    }

    fn warn(&self, line: String) {
        let _ = self.log.send((LogLevel::Warn, line));
    }

    fn on_tf(&mut self, m: &TFMessage, fixed: bool) {
        for t in &m.transforms {
            // tf2 names frames without a leading slash; some publishers still send one.
            let (parent, child) = (
                t.header.frame_id.trim_start_matches('/'),
                t.child_frame_id.trim_start_matches('/'),
            );
            let stamp = t.header.stamp.to_nanos();
            self.tf.insert(parent, child, t.transform, stamp, fixed);
        }
    }

    /// Where a plan without a start begins: the robot's pose from TF when TF has its
    /// frame, else the latest pose on `planner/start`.
    fn robot_pose(&self) -> Result<Pose, Refusal> {
        let s = &self.settings;
        if self.tf.knows(&s.robot_base_frame) {
            let tolerance = (s.transform_tolerance.max(0.0) * 1e9).min(i64::MAX as f64) as i64;
            return self
                .tf
                .pose(
                    &s.global_frame,
                    &s.robot_base_frame,
                    now().to_nanos(),
                    tolerance,
                )
                .map_err(|e| Refusal(Outcome::TF_ERROR, format!("the robot's pose: {e}")));
        }
        self.start.ok_or_else(|| {
            Refusal(
                Outcome::TF_ERROR,
                format!(
                    "no start: no transform {} -> {} on {TF} or {TF_STATIC}, and no pose on planner/start",
                    s.global_frame, s.robot_base_frame
                ),
            )
        })
    }

    fn on_map(&mut self, m: &OccupancyGrid) {
        match MapFrame::from_msg(m, &self.settings.grid) {
            Ok(frame) => {
                self.info(format!(
                    "map: {} x {} cells at {} m",
                    m.info.width, m.info.height, m.info.resolution
                ));
                self.map = Some(Arc::new(frame));
                self.strict_map = None;
                // The kept field stays: for its goal on the new map it is a warm start.
                self.map_version += 1;
            }
            Err(e) => self.warn(format!("map refused (the previous one stays): {e}")),
        }
    }

    fn on_update(&mut self, u: &OccupancyGridUpdate) {
        let Some(map) = &self.map else {
            return self.warn("map update refused: no map has been received to update".into());
        };
        match map.with_update(u) {
            Ok(frame) => {
                self.info(format!(
                    "map update: {} x {} cells from ({}, {})",
                    u.width, u.height, u.x, u.y
                ));
                self.map = Some(Arc::new(frame));
                self.strict_map = None;
                self.map_version += 1;
            }
            Err(e) => self.warn(format!("map update refused (the map stays as it was): {e}")),
        }
    }

    /// The map as `plugin` reads it.
    fn map_for(&mut self, plugin: &PlannerPlugin) -> Option<Arc<MapFrame>> {
        let map = self.map.clone()?;
        if plugin.allow_unknown {
            return Some(map);
        }
        Some(
            self.strict_map
                .get_or_insert_with(|| Arc::new(map.with_unknown(false)))
                .clone(),
        )
    }

    /// Plans from `start` to `goal` with the plugin `name`, on blocking threads: on the
    /// kept field when it is this map's and this goal's; else on a field settled now
    /// (warm from the kept one when only the map changed) and kept.
    async fn plan(
        &mut self,
        (name, plugin): (&str, PlannerPlugin),
        start: Pose,
        goal: Pose,
    ) -> Result<Planned, Refusal> {
        let Some(map) = self.map_for(&plugin) else {
            return Err(Refusal(
                Outcome::UNKNOWN,
                "no map has been received on the map topic".into(),
            ));
        };
        let failed =
            |e: tokio::task::JoinError| Refusal(Outcome::UNKNOWN, format!("planning failed: {e}"));
        let refused = |e: rc_maps::PlanError| Refusal(e.code(), e.to_string());
        let (kind, began) = (plugin.plugin.planner(), Instant::now());
        // The goal as the plugin's tolerance has it (a search of the map: off the task).
        let m = map.clone();
        let goal =
            tokio::task::spawn_blocking(move || m.goal_within(&start, &goal, plugin.tolerance))
                .await
                .map_err(failed)?
                .map_err(refused)?;
        let same_goal = self.kept.as_ref().filter(|(_, unknown, settled)| {
            settled.kind == kind
                && *unknown == plugin.allow_unknown
                && map.cell_of(&goal) == Some(settled.goal)
        });
        let (field, how, settle_time) = match same_goal {
            Some((version, _, settled)) if *version == self.map_version => {
                (settled.clone(), Field::Kept, Duration::ZERO)
            }
            previous => {
                let previous = previous.map(|(_, _, settled)| settled.clone());
                // Said before it starts: a cold settle of a large map takes seconds to
                // minutes, and the line after it says how it went.
                self.info(format!(
                    "settling: {name}'s {} field on the {} x {} map for the goal at ({:.2}, {:.2})",
                    super::method_name(kind),
                    map.grid.width,
                    map.grid.height,
                    goal.position.x,
                    goal.position.y
                ));
                let params = self.settings.shunting;
                let (m, t) = (map.clone(), Instant::now());
                let (field, how) = tokio::task::spawn_blocking(move || {
                    let warm = previous.and_then(|p| m.resettle(&p, &params, &goal, now()));
                    match warm {
                        Some(field) => field.map(|f| (f, Field::Warm)),
                        None => m
                            .settle(kind, &params, &goal, now())
                            .map(|f| (f, Field::Cold)),
                    }
                })
                .await
                .map_err(failed)?
                .map_err(refused)?;
                let field = Arc::new(field);
                self.kept = Some((self.map_version, plugin.allow_unknown, field.clone()));
                // Every field settled goes out once, for goal_pose and the action alike;
                // a kept field's is already there (the topic is latched).
                if let Err(e) = self.landscapes.publish(field.landscape.clone()) {
                    self.warn(format!("planner/map_landscape: publish failed: {e:?}"));
                }
                (field, how, t.elapsed())
            }
        };
        let t = Instant::now();
        let plan = tokio::task::spawn_blocking(move || map.follow(&field, &start, &goal, now()))
            .await
            .map_err(failed)?
            .map_err(refused)?;
        Ok(Planned {
            plan,
            field: how,
            settle_time,
            follow_time: t.elapsed(),
            took: began.elapsed(),
        })
    }

    async fn on_goal_pose(&mut self, goal: PoseStamped) {
        if !*self.active.borrow() {
            return self.warn(format!("goal_pose: ignored: {INACTIVE}"));
        }
        let start = match self.robot_pose() {
            Ok(start) => start,
            Err(Refusal(_, why)) => return self.warn(format!("goal_pose: {why}")),
        };
        // As nav2's planner server: only a plan is published, on the latched `plan`
        // topic, so a failure never replaces a viewer's last good path.
        let Some((name, plugin)) = self
            .settings
            .first_plugin()
            .map(|(n, p)| (n.to_string(), *p))
        else {
            return self.warn("goal_pose: no planner: planner_plugins is empty".into());
        };
        let planned = match self.plan((&name, plugin), start, goal.pose).await {
            Ok(planned) => planned,
            Err(Refusal(code, why)) => {
                self.warn(format!("goal_pose: no plan (code {code}): {why}"));
                return;
            }
        };
        self.info(planned.describe());
        self.check_rate("goal_pose", &planned);
        if let Err(e) = self.plans.publish(planned.plan.path) {
            self.warn(format!("plan: publish failed: {e:?}"));
        }
    }

    /// As nav2's planner_server: a warning when a plan took longer than a period of
    /// `expected_planner_frequency`.
    fn check_rate(&self, what: &str, planned: &Planned) {
        let rate = self.settings.expected_planner_frequency;
        let took = planned.took.as_secs_f64();
        if rate > 0.0 && took > 1.0 / rate {
            self.warn(format!(
                "{what}: planner loop missed its desired rate of {rate:.4} Hz; current loop rate is {:.4} Hz",
                1.0 / took
            ));
        }
    }

    async fn answer(&mut self, goal: &Goal) -> Outcome {
        let refused = |Refusal(error_code, error_msg)| Outcome {
            error_code,
            error_msg,
            ..Default::default()
        };
        let (name, plugin) = match self.settings.plugin(&goal.planner_id) {
            Ok((name, plugin)) => (name.to_string(), *plugin),
            Err(why) => return refused(Refusal(Outcome::INVALID_PLANNER, why)),
        };
        let start = if goal.use_start {
            goal.start.pose
        } else {
            match self.robot_pose() {
                Ok(s) => s,
                Err(r) => return refused(r),
            }
        };
        match self.plan((&name, plugin), start, goal.goal.pose).await {
            Ok(planned) => {
                self.info(format!(
                    "{COMPUTE_PATH_TO_POSE_NAME}: {}",
                    planned.describe()
                ));
                self.check_rate(COMPUTE_PATH_TO_POSE_NAME, &planned);
                let took = planned.took;
                Outcome {
                    path: planned.plan.path,
                    planning_time: RosDuration {
                        sec: took.as_secs().min(i32::MAX as u64) as i32,
                        nanosec: took.subsec_nanos(),
                    },
                    error_code: Outcome::NONE,
                    error_msg: String::new(),
                }
            }
            Err(r) => refused(r),
        }
    }

    async fn on_action_goal(
        &mut self,
        handle: rc_ros::ros2_client::action::NewGoalHandle<Wire<Goal>>,
    ) {
        let Some(Wire(goal)) = self.action.get_new_goal(handle.clone()) else {
            return;
        };
        // As nav2's action servers: an inactive server rejects goals.
        if !*self.active.borrow() {
            self.warn(format!(
                "{COMPUTE_PATH_TO_POSE_NAME}: goal rejected: {INACTIVE}"
            ));
            if let Err(e) = self.action.reject_goal(handle).await {
                self.warn(format!("{COMPUTE_PATH_TO_POSE_NAME}: cannot reject: {e:?}"));
            }
            return;
        }
        let accepted = match self.action.accept_goal(handle).await {
            Ok(a) => a,
            Err(e) => {
                return self.warn(format!("{COMPUTE_PATH_TO_POSE_NAME}: cannot accept: {e:?}"));
            }
        };
        let executing = match self.action.start_executing_goal(accepted).await {
            Ok(x) => x,
            Err(e) => {
                return self.warn(format!("{COMPUTE_PATH_TO_POSE_NAME}: cannot start: {e:?}"));
            }
        };
        let outcome = self.answer(&goal).await;
        let status = if outcome.error_code == Outcome::NONE {
            // As nav2's planner server does, every plan also goes out on `plan`.
            if let Err(e) = self.plans.publish(outcome.path.clone()) {
                self.warn(format!("plan: publish failed: {e:?}"));
            }
            GoalEndStatus::Succeeded
        } else {
            self.warn(format!(
                "{COMPUTE_PATH_TO_POSE_NAME}: code {}: {}",
                outcome.error_code, outcome.error_msg
            ));
            GoalEndStatus::Aborted
        };
        let sent = tokio::time::timeout(
            RESULT_WAIT,
            self.action
                .send_result_response(executing, status, Wire(outcome)),
        )
        .await;
        match sent {
            Ok(Ok(())) => {}
            Ok(Err(e)) => self.warn(format!(
                "{COMPUTE_PATH_TO_POSE_NAME}: result not sent: {e:?}"
            )),
            Err(_) => self.warn(format!(
                "{COMPUTE_PATH_TO_POSE_NAME}: no client asked for the result within {RESULT_WAIT:?}"
            )),
        }
    }
}
