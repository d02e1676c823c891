//! The planner node's general-grid side: plans on a ROS map (and its updates on
//! `map_updates`) for `goal_pose` (answered on `plan`) and for nav2's
//! `ComputePathToPose` and `ComputePathThroughPoses` actions, and publishes each field
//! it settles on `planner/map_landscape`.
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
use rc_msgs::standard::geometry_msgs::{Pose, PoseStamped};
use rc_msgs::standard::map_msgs::OccupancyGridUpdate;
use rc_msgs::standard::nav_msgs::{OccupancyGrid, Path};
use rc_msgs::standard::nav2_msgs::{
    COMPUTE_PATH_THROUGH_POSES, COMPUTE_PATH_THROUGH_POSES_NAME, COMPUTE_PATH_TO_POSE,
    COMPUTE_PATH_TO_POSE_NAME, ComputePathThroughPosesGoal as WaypointsGoal,
    ComputePathThroughPosesResult as WaypointsOutcome, ComputePathToPoseFeedback as Feedback,
    ComputePathToPoseGoal as Goal, ComputePathToPoseResult as Outcome,
};
use rc_msgs::standard::tf2_msgs::{TF, TF_STATIC, TFMessage};
use rc_ros::action::{Server, Wire};
use rc_ros::error::received;
use rc_ros::node::{NodeTime, SuiteNode};
use rc_ros::ros2_client::action::{ExecutingGoalHandle, GoalEndStatus, NewGoalHandle};
use rc_ros::ros2_client::ros2::LogLevel;

use crate::actions::{Part, PlannerResult, cancellable, refuse_cancel};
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
    action: Arc<Server<Goal, Outcome, Feedback>>,
    waypoints: Arc<Server<WaypointsGoal, WaypointsOutcome, Feedback>>,
    /// The map as taken, unknown cells crossed.
    map: Option<Arc<MapFrame>>,
    /// The same map with unknown cells blocked, for plugins that do not allow them;
    /// made on their first plan.
    strict_map: Option<Arc<MapFrame>>,
    /// Counts the maps taken: a kept field belongs to one of them.
    map_version: u64,
    /// The fields settled last, newest first ([`KEPT_FIELDS`], [`KEPT_CELLS`]). A
    /// request for a goal in the same cell, with the same planner and reading of the
    /// map, follows its field again on the same map (the field depends on the map and
    /// the goal, not on the start), and starts the settle from it on a changed one: so
    /// each leg of a route through waypoints asked again is warm or kept.
    kept: Vec<Kept>,
    /// The field whose landscape went out last on `planner/map_landscape`.
    shown: Option<Arc<SettledGoal>>,
    start: Option<Pose>,
    /// The robot's transforms.
    tf: TfBuffer,
    /// Whether the node serves: a managed node only while it is active.
    active: watch::Receiver<bool>,
    log: UnboundedSender<Line>,
    /// The node's time (`use_sim_time`): plans' stamps, and when transforms are looked up.
    clock: NodeTime,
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
                action: Arc::new(
                    node.action_server(COMPUTE_PATH_TO_POSE_NAME, COMPUTE_PATH_TO_POSE)?,
                ),
                waypoints: Arc::new(
                    node.action_server(
                        COMPUTE_PATH_THROUGH_POSES_NAME,
                        COMPUTE_PATH_THROUGH_POSES,
                    )?,
                ),
                map: None,
                strict_map: None,
                map_version: 0,
                kept: Vec::new(),
                shown: None,
                start: None,
                tf: TfBuffer::default(),
                active,
                log,
                clock: node.clock(),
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
                handle = state.waypoints.receive_new_goal() => match handle {
                    Ok(h) => state.on_waypoints_goal(h).await,
                    Err(e) => state.warn(format!("{COMPUTE_PATH_THROUGH_POSES_NAME}: {e:?}")),
                },
                // Cancel requests between plans: nothing is running to cancel.
                c = state.action.receive_cancel_request() => {
                    refuse_cancel(&state.action, c, &state.log).await;
                }
                c = state.waypoints.receive_cancel_request() => {
                    refuse_cancel(&state.waypoints, c, &state.log).await;
                }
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

    /// `transform_tolerance` in nanoseconds.
    fn tolerance_ns(&self) -> i64 {
        (self.settings.transform_tolerance.max(0.0) * 1e9).min(i64::MAX as f64) as i64
    }

    /// Where a plan without a start begins: the robot's pose from TF when TF has its
    /// frame, else the latest pose on `planner/start`.
    fn robot_pose(&self) -> Result<Pose, Refusal> {
        let s = &self.settings;
        if self.tf.knows(&s.robot_base_frame) {
            let tolerance = self.tolerance_ns();
            return self
                .tf
                .pose(
                    &s.global_frame,
                    &s.robot_base_frame,
                    self.clock.now().to_nanos(),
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
                // The kept fields stay: for their goals on the new map they are warm
                // starts.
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
        // The goal as the plugin's tolerance has it (with one, a search of the map: off
        // the task).
        let goal = if plugin.tolerance > 0.0 {
            let m = map.clone();
            tokio::task::spawn_blocking(move || m.goal_within(&start, &goal, plugin.tolerance))
                .await
                .map_err(failed)?
        } else {
            map.goal_within(&start, &goal, plugin.tolerance)
        }
        .map_err(refused)?;
        let cell = map.cell_of(&goal);
        let same_goal = self.kept.iter().position(|k| {
            k.field.kind == kind
                && k.allow_unknown == plugin.allow_unknown
                && cell == Some(k.field.goal)
        });
        let (field, how, settle_time) = match same_goal.map(|i| &self.kept[i]) {
            Some(k) if k.map_version == self.map_version => {
                let k = k.clone();
                let field = k.field.clone();
                // Used again: the newest.
                self.keep(k);
                self.show(&field);
                (field, Field::Kept, Duration::ZERO)
            }
            previous => {
                let previous = previous.map(|k| k.field.clone());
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
                let (m, t, clock) = (map.clone(), Instant::now(), self.clock.clone());
                let (field, how) = tokio::task::spawn_blocking(move || {
                    let warm = previous.and_then(|p| m.resettle(&p, &params, &goal, clock.now()));
                    match warm {
                        Some(field) => field.map(|f| (f, Field::Warm)),
                        None => m
                            .settle(kind, &params, &goal, clock.now())
                            .map(|f| (f, Field::Cold)),
                    }
                })
                .await
                .map_err(failed)?
                .map_err(refused)?;
                let field = Arc::new(field);
                self.keep(Kept {
                    map_version: self.map_version,
                    allow_unknown: plugin.allow_unknown,
                    field: field.clone(),
                    cells: map.grid.blocked.len(),
                });
                self.show(&field);
                (field, how, t.elapsed())
            }
        };
        let t = Instant::now();
        let clock = self.clock.clone();
        let plan =
            tokio::task::spawn_blocking(move || map.follow(&field, &start, &goal, clock.now()))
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
        self.check_rate("goal_pose", planned.took);
        if let Err(e) = self.plans.publish(planned.plan.path) {
            self.warn(format!("plan: publish failed: {e:?}"));
        }
    }

    /// As nav2's planner_server: a warning when a plan took longer than a period of
    /// `expected_planner_frequency`.
    fn check_rate(&self, what: &str, took: Duration) {
        let rate = self.settings.expected_planner_frequency;
        let took = took.as_secs_f64();
        if rate > 0.0 && took > 1.0 / rate {
            self.warn(format!(
                "{what}: planner loop missed its desired rate of {rate:.4} Hz; current loop rate is {:.4} Hz",
                1.0 / took
            ));
        }
    }

    /// A pose of a request in the map's frame: as it is where its frame is
    /// `global_frame` (or unnamed), else brought there by TF, or refused with the reason.
    fn in_global(&self, what: &str, p: &PoseStamped) -> Result<Pose, Refusal> {
        let frame = p.header.frame_id.trim_start_matches('/');
        let global = &self.settings.global_frame;
        if frame.is_empty() || frame == global {
            return Ok(p.pose);
        }
        let tolerance = self.tolerance_ns();
        self.tf
            .pose_in(
                global,
                frame,
                (&p.pose, p.header.stamp.to_nanos()),
                self.clock.now().to_nanos(),
                tolerance,
            )
            .map_err(|e| {
                Refusal(
                    Outcome::TF_ERROR,
                    format!("the {what} in frame {frame:?}: {e}"),
                )
            })
    }

    /// The plugin a request names and where it starts (its own start, or the robot's).
    fn plugin_and_start(
        &self,
        planner_id: &str,
        use_start: bool,
        start: &PoseStamped,
    ) -> Result<((String, PlannerPlugin), Pose), Refusal> {
        let (name, plugin) = self
            .settings
            .plugin(planner_id)
            .map(|(n, p)| (n.to_string(), *p))
            .map_err(|why| Refusal(Outcome::INVALID_PLANNER, why))?;
        let start = if use_start {
            self.in_global("start", start)?
        } else {
            self.robot_pose()?
        };
        Ok(((name, plugin), start))
    }

    async fn answer(&mut self, goal: &Goal) -> Outcome {
        let planned = async {
            let ((name, plugin), start) =
                self.plugin_and_start(&goal.planner_id, goal.use_start, &goal.start)?;
            let to = self.in_global("goal", &goal.goal)?;
            self.plan((&name, plugin), start, to).await
        }
        .await;
        match planned {
            Ok(planned) => {
                self.info(format!(
                    "{COMPUTE_PATH_TO_POSE_NAME}: {}",
                    planned.describe()
                ));
                self.check_rate(COMPUTE_PATH_TO_POSE_NAME, planned.took);
                Outcome::done(planned.plan.path, planned.took)
            }
            Err(Refusal(code, why)) => Outcome::failed(code, why),
        }
    }

    /// nav2's ComputePathThroughPoses: a leg from the start to the first goal, then from
    /// the end of each leg to the next goal, concatenated without repeating the pose
    /// where two legs meet, as nav2's planner_server joins them.
    async fn answer_waypoints(&mut self, goal: &WaypointsGoal) -> WaypointsOutcome {
        let began = Instant::now();
        let planned = async {
            if goal.goals.is_empty() {
                return Err((
                    WaypointsOutcome::NO_VIAPOINTS_GIVEN,
                    "no viapoints given".to_string(),
                ));
            }
            let to_pose = |Refusal(code, why)| (WaypointsOutcome::code_of(code), why);
            let (planner, start) = self
                .plugin_and_start(&goal.planner_id, goal.use_start, &goal.start)
                .map_err(to_pose)?;
            let mut path = Path::default();
            let mut from = start;
            for (i, leg) in goal.goals.iter().enumerate() {
                let leg_failed = |Refusal(code, why)| {
                    (
                        WaypointsOutcome::code_of(code),
                        format!("leg {} of {}: {why}", i + 1, goal.goals.len()),
                    )
                };
                let to = self.in_global("goal", leg).map_err(leg_failed)?;
                let planned = self
                    .plan((&planner.0, planner.1), from, to)
                    .await
                    .map_err(leg_failed)?;
                self.info(format!(
                    "{COMPUTE_PATH_THROUGH_POSES_NAME}: leg {} of {}: {}",
                    i + 1,
                    goal.goals.len(),
                    planned.describe()
                ));
                let poses = planned.plan.path.poses;
                let skip = usize::from(i > 0);
                path.poses.extend(poses.into_iter().skip(skip));
                path.header = planned.plan.path.header;
                if let Some(end) = path.poses.last() {
                    from = end.pose;
                }
            }
            Ok(path)
        }
        .await;
        let took = began.elapsed();
        match planned {
            Ok(path) => {
                self.check_rate(COMPUTE_PATH_THROUGH_POSES_NAME, took);
                WaypointsOutcome::done(path, took)
            }
            Err((code, why)) => WaypointsOutcome::failed(code, why),
        }
    }

    async fn on_action_goal(&mut self, handle: NewGoalHandle<Wire<Goal>>) {
        let server = self.action.clone();
        let name = COMPUTE_PATH_TO_POSE_NAME;
        let Some((goal, executing)) = self.begin(&server, name, handle).await else {
            return;
        };
        let outcome = cancellable(
            &server,
            name,
            executing.goal_id(),
            &self.log.clone(),
            self.answer(&goal),
        )
        .await;
        self.finish(&server, name, executing, outcome).await;
    }

    async fn on_waypoints_goal(&mut self, handle: NewGoalHandle<Wire<WaypointsGoal>>) {
        let server = self.waypoints.clone();
        let name = COMPUTE_PATH_THROUGH_POSES_NAME;
        let Some((goal, executing)) = self.begin(&server, name, handle).await else {
            return;
        };
        let log = self.log.clone();
        let outcome = cancellable(
            &server,
            name,
            executing.goal_id(),
            &log,
            self.answer_waypoints(&goal),
        )
        .await;
        self.finish(&server, name, executing, outcome).await;
    }

    /// A new goal taken on: refused while the node is not active, as nav2's action
    /// servers refuse one; else accepted and executing.
    async fn begin<G: Part, R: Part>(
        &self,
        server: &Server<G, R, Feedback>,
        name: &str,
        handle: NewGoalHandle<Wire<G>>,
    ) -> Option<(G, ExecutingGoalHandle<Wire<G>>)> {
        let Wire(goal) = server.get_new_goal(handle.clone())?;
        if !*self.active.borrow() {
            self.warn(format!("{name}: goal rejected: {INACTIVE}"));
            if let Err(e) = server.reject_goal(handle).await {
                self.warn(format!("{name}: cannot reject: {e:?}"));
            }
            return None;
        }
        let accepted = server
            .accept_goal(handle)
            .await
            .map_err(|e| self.warn(format!("{name}: cannot accept: {e:?}")))
            .ok()?;
        let executing = server
            .start_executing_goal(accepted)
            .await
            .map_err(|e| self.warn(format!("{name}: cannot start: {e:?}")))
            .ok()?;
        Some((goal, executing))
    }

    /// Ends a goal with its outcome (`None`: cancelled), publishing a plan also on
    /// `plan` as nav2's planner server does.
    async fn finish<G: Part, R: Part + PlannerResult>(
        &self,
        server: &Server<G, R, Feedback>,
        name: &str,
        executing: ExecutingGoalHandle<Wire<G>>,
        outcome: Option<R>,
    ) {
        let (status, outcome) = match outcome {
            None => {
                self.info(format!("{name}: cancelled"));
                (GoalEndStatus::Canceled, R::default())
            }
            Some(o) if o.code() == Outcome::NONE => {
                if let Err(e) = self.plans.publish(o.path().clone()) {
                    self.warn(format!("plan: publish failed: {e:?}"));
                }
                (GoalEndStatus::Succeeded, o)
            }
            Some(o) => {
                self.warn(format!("{name}: code {}: {}", o.code(), o.message()));
                (GoalEndStatus::Aborted, o)
            }
        };
        let sent = tokio::time::timeout(
            RESULT_WAIT,
            server.send_result_response(executing, status, Wire(outcome)),
        )
        .await;
        match sent {
            Ok(Ok(())) => {}
            Ok(Err(e)) => self.warn(format!("{name}: result not sent: {e:?}")),
            Err(_) => self.warn(format!(
                "{name}: no client asked for the result within {RESULT_WAIT:?}"
            )),
        }
    }

    /// Publishes `field`'s landscape unless it is the one last published: every field
    /// settled goes out once, for goal_pose and the action alike, and a kept one again
    /// when another went out since (the topic is latched, so it holds the last one).
    fn show(&mut self, field: &Arc<SettledGoal>) {
        if self.shown.as_ref().is_some_and(|s| Arc::ptr_eq(s, field)) {
            return;
        }
        self.shown = Some(field.clone());
        if let Err(e) = self.landscapes.publish(field.landscape.clone()) {
            self.warn(format!("planner/map_landscape: publish failed: {e:?}"));
        }
    }

    /// Keeps `k` as the newest field, in place of an older one for its goal; the oldest
    /// go beyond [`KEPT_FIELDS`] or [`KEPT_CELLS`].
    fn keep(&mut self, k: Kept) {
        self.kept.retain(|o| {
            !(o.field.kind == k.field.kind
                && o.allow_unknown == k.allow_unknown
                && o.field.goal == k.field.goal)
        });
        self.kept.insert(0, k);
        let mut cells = 0;
        let mut n = 0;
        for o in &self.kept {
            if n == KEPT_FIELDS || (n > 0 && cells + o.cells > KEPT_CELLS) {
                break;
            }
            cells += o.cells;
            n += 1;
        }
        self.kept.truncate(n);
    }
}

/// A field kept for the next request for its goal.
#[derive(Clone)]
struct Kept {
    /// The map it was settled on.
    map_version: u64,
    /// Whether unknown cells were crossed.
    allow_unknown: bool,
    field: Arc<SettledGoal>,
    /// The map's cells: what keeping it costs (about 50 bytes a cell).
    cells: usize,
}

/// At most this many fields are kept: a route through a few waypoints, asked again,
/// finds every leg's.
const KEPT_FIELDS: usize = 8;
/// And at most this many cells among them (one 4096 x 4096 field, sixteen of 1024 x
/// 1024; the newest is kept whatever its size).
const KEPT_CELLS: usize = 1 << 24;
