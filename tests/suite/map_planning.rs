//! The planner node as a general grid planner: a map on `map` (latched, as nav2's
//! map_server sends it), a start on `planner/start` and a goal on `goal_pose` give a
//! `nav_msgs/Path` on `plan` and the landscape on `planner/map_landscape`; and nav2's
//! `ComputePathToPose` action, under nav2's name, answers goals with the path and
//! nav2's error codes. Every path is the one the library plans in process.

use std::pin::pin;
use std::time::Duration;

use futures::StreamExt;
use rc_maps::{MapFrame, OccupancyRules};
use rc_msgs::contract::Topic;
use rc_msgs::standard::builtin_interfaces::Time;
use rc_msgs::standard::geometry_msgs::{Point, Pose, PoseStamped, Quaternion};
use rc_msgs::standard::nav_msgs::{OccupancyGrid, Path};
use rc_msgs::standard::nav2_msgs::{
    COMPUTE_PATH_TO_POSE, COMPUTE_PATH_TO_POSE_NAME, ComputePathToPoseFeedback as Feedback,
    ComputePathToPoseGoal as Goal, ComputePathToPoseResult as Outcome,
};
use rc_msgs::standard::std_msgs::Header;
use rc_ros::action::{Client, Wire};
use rc_ros::args::RosArgs;
use rc_ros::node::SuiteNode;
use rc_ros::ros2_client::Publisher;
use rc_shunting::PlannerKind;
use rc_suite_tests::Procs;
use rc_suite_tests::maps::{cell_pose as at, map_json, map_plan, path_json, random_map, xy};

const NS: &str = "/map_planning_test";
const LIMIT: Duration = Duration::from_secs(30);

/// A 64 x 48 map, 10% obstacles, a few unknown cells, 0.25 m cells, its origin at
/// (-3, 2) turned by 0.3 rad; (1, 1), (60, 44) and (30, 3) free.
fn map() -> OccupancyGrid {
    random_map(64, 48, &[(1, 1), (60, 44), (30, 3)])
}

fn stamped(pose: Pose) -> PoseStamped {
    PoseStamped {
        header: Header {
            frame_id: "map".into(),
            ..Default::default()
        },
        pose,
    }
}

/// The paths the library plans in process on [`map`] (headers aside: they carry the
/// time).
fn planned(kind: PlannerKind, start: &Pose, goal: &Pose) -> Result<Path, u16> {
    planned_on(&map(), kind, start, goal)
}

fn planned_on(
    map: &OccupancyGrid,
    kind: PlannerKind,
    start: &Pose,
    goal: &Pose,
) -> Result<Path, u16> {
    map_plan(map, kind, start, goal).map(|(_, p)| p.path)
}

fn unstamped(mut p: Path) -> Path {
    p.header.stamp = Time::default();
    for pose in &mut p.poses {
        pose.header.stamp = Time::default();
    }
    p
}

async fn timeout<T>(what: &str, f: impl std::future::Future<Output = T>) -> T {
    tokio::time::timeout(LIMIT, f)
        .await
        .unwrap_or_else(|_| panic!("no {what} within {LIMIT:?}"))
}

/// A planner node started with `planner_args` in namespace `ns` on `domain`, and the
/// test's own node beside it (on a runtime of its own).
struct Session {
    p: Procs,
    runtime: tokio::runtime::Runtime,
    node: SuiteNode,
}

/// A planner's arguments for two plugins, nav2's `GridBased` the shunting field and
/// `Wavefront` the wavefront.
const TWO_PLANNERS: &[&str] = &[
    "-p",
    "planner_plugins:=[GridBased, Wavefront]",
    "-p",
    "Wavefront.plugin:=rc_planner::Wavefront",
];

fn session(label: &str, domain: u16, ns: &str, planner_args: &[&str]) -> Session {
    let mut p = Procs::new(label, domain);
    let mut planner = p.command("planner_node");
    planner
        .args(["--ros-args", "-r", &format!("__ns:={ns}")])
        .args(planner_args);
    p.spawn("planner", planner);
    test_node(p, ns)
}

/// The test's own node in namespace `ns` on `p`'s domain, beside `p`'s processes.
fn test_node(p: Procs, ns: &str) -> Session {
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .unwrap();
    let args = ["t", "--ros-args", "-r"].map(String::from);
    let ros = RosArgs::split(args.into_iter().chain([format!("__ns:={ns}")]))
        .unwrap()
        .1;
    #[derive(serde::Serialize)]
    struct NoSettings {}
    impl rc_msgs::parameters::Described for NoSettings {
        fn descriptions() -> Vec<(String, &'static str)> {
            Vec::new()
        }
    }
    // The node's spinner is a task of this runtime.
    let node = runtime
        .block_on(async {
            SuiteNode::on_domain("map_planning_test", &ros, &NoSettings {}, Some(p.domain))
        })
        .unwrap();
    Session { p, runtime, node }
}

/// A client of nav2's action, once the planner serves it.
async fn nav2_client(node: &mut SuiteNode) -> Client<Goal, Outcome, Feedback> {
    let client = node
        .action_client::<Goal, Outcome, Feedback>(COMPUTE_PATH_TO_POSE_NAME, COMPUTE_PATH_TO_POSE)
        .unwrap();
    let n = node.node();
    timeout(
        "compute_path_to_pose",
        client.goal_client().wait_for_service(n),
    )
    .await;
    timeout("its results", client.result_client().wait_for_service(n)).await;
    client
}

/// The first line on `/rosout` from the node `name` that starts with `start`, read by a
/// plain ros2-client node of the test's own on `domain`.
async fn rosout(domain: u16, name: &str, start: &str) -> rc_ros::ros2_client::log::Log {
    use rc_ros::ros2_client::{NodeName, NodeOptions};
    let (context, _, _) = rc_ros::node::context_on(Some(domain), None).unwrap();
    let reader = context
        .new_node(
            NodeName::new("/", "rosout_reader").unwrap(),
            NodeOptions::new().read_rosout(true),
        )
        .unwrap();
    let lines = reader.rosout_subscription().unwrap();
    let mut lines = pin!(lines.async_stream());
    timeout(&format!("{name}'s {start:?} line on /rosout"), async {
        loop {
            match lines.next().await {
                Some(Ok((log, _))) if log.name == name && log.msg.starts_with(start) => {
                    return log;
                }
                Some(_) => {}
                // An ended stream would answer at once, forever: never spin on it.
                None => panic!("/rosout ended before {name}'s {start:?} line"),
            }
        }
    })
    .await
}

/// Waits (bounded) until the planner has logged that it took a map.
async fn map_taken(p: &Procs) {
    timeout("the map in the planner's log", async {
        while !p.log("planner").contains("map: ") {
            tokio::time::sleep(Duration::from_millis(50)).await;
        }
    })
    .await;
}

#[test]
fn the_planner_plans_on_a_map_over_topics_and_nav2s_action() {
    let mut s = session("map-planning", 87, NS, TWO_PLANNERS);
    let node = &mut s.node;
    s.runtime.block_on(async {
        let maps = node.publisher::<OccupancyGrid>(Topic::Map).unwrap();
        let starts = node.publisher::<PoseStamped>(Topic::Start).unwrap();
        let goals = node.publisher::<PoseStamped>(Topic::Goal).unwrap();
        let plans = node.latched_subscription::<Path>(Topic::Plan).unwrap();
        let landscapes = node
            .latched_subscription::<OccupancyGrid>(Topic::MapLandscape)
            .unwrap();
        let client = nav2_client(node).await;
        let n = node.node();
        timeout("planner subscribing to goal_pose", async {
            while goals.get_subscription_count(n) == 0 || maps.get_subscription_count(n) == 0 {
                tokio::time::sleep(Duration::from_millis(50)).await;
            }
        })
        .await;

        let frame = MapFrame::from_msg(&map(), &OccupancyRules::default()).unwrap();
        let free = |x, y| {
            let c = rc_lattice::Cell::new(x, y);
            assert!(!frame.grid.is_blocked(c), "{c} is blocked");
            frame.pose_of(c)
        };
        let (start, goal) = (free(1, 1), free(60, 44));
        maps.publish(map()).unwrap();
        starts.publish(stamped(start)).unwrap();
        tokio::time::sleep(Duration::from_millis(500)).await;

        // The map task's log lines reach /rosout under the node's name.
        let taken = rosout(s.p.domain, "planner", "map: ").await;
        assert_eq!(taken.msg, "map: 64 x 48 cells at 0.25 m");
        assert_eq!(taken.level, rc_ros::ros2_client::log::Log::INFO);

        // Topics: goal_pose in, plan and the landscape out.
        let mut goal_pose = stamped(goal);
        goal_pose.pose.orientation = Quaternion {
            x: 0.0,
            y: 0.0,
            z: 1.0,
            w: 0.0,
        };
        goals.publish(goal_pose.clone()).unwrap();
        let mut plans = pin!(plans.async_stream());
        let path = timeout("plan", plans.next()).await.unwrap().unwrap().0;
        let want = planned(PlannerKind::Shunting, &start, &goal_pose.pose).unwrap();
        assert!(want.poses.len() > 50, "{}", want.poses.len());
        assert_eq!(unstamped(path), want);
        let mut landscapes = pin!(landscapes.async_stream());
        let land = timeout("planner/map_landscape", landscapes.next())
            .await
            .unwrap()
            .unwrap()
            .0;
        assert_eq!(land.info, map().info);
        let goal_cell = frame.cell_of(&goal).unwrap();
        assert_eq!(
            land.data[goal_cell.y as usize * 64 + goal_cell.x as usize],
            0
        );
        // A goal that cannot be planned publishes nothing on the latched plan (nav2's
        // planner server publishes successful plans only): the next plan is the next
        // good one, and the failure is in the log.
        let blocked = (0..64u16)
            .flat_map(|x| (0..48u16).map(move |y| rc_lattice::Cell::new(x, y)))
            .find(|&c| frame.grid.is_blocked(c))
            .unwrap();
        goals.publish(stamped(frame.pose_of(blocked))).unwrap();
        let refused = rosout(s.p.domain, "planner", "goal_pose: no plan").await;
        assert_eq!(refused.level, rc_ros::ros2_client::log::Log::WARN);
        goals.publish(goal_pose.clone()).unwrap();
        let again = timeout("plan", plans.next()).await.unwrap().unwrap().0;
        assert_eq!(unstamped(again), want);
        // A new start for the same goal on the same map: the kept field answers, with
        // the path a cold settle gives, and no new landscape.
        let moved = free(30, 3);
        starts.publish(stamped(moved)).unwrap();
        tokio::time::sleep(Duration::from_millis(300)).await;
        goals.publish(goal_pose.clone()).unwrap();
        let from_moved = timeout("plan", plans.next()).await.unwrap().unwrap().0;
        assert_eq!(
            unstamped(from_moved),
            planned(PlannerKind::Shunting, &moved, &goal_pose.pose).unwrap()
        );
        assert_eq!(
            plan_kinds(&s.p, 3).await,
            ["cold", "same map and goal", "same map and goal"]
        );
        assert!(
            tokio::time::timeout(Duration::from_millis(500), landscapes.next())
                .await
                .is_err(),
            "a kept field's landscape was sent again"
        );
        // The action's goals without a start of their own start here.
        starts.publish(stamped(start)).unwrap();
        tokio::time::sleep(Duration::from_millis(300)).await;

        // The action: each goal's result, as nav2's planner server would give it.
        let call = |g: Goal| {
            let client = &client;
            async move {
                let (id, response) = timeout("goal response", client.async_send_goal(Wire(g)))
                    .await
                    .expect("send goal");
                assert!(response.accepted);
                let (_, Wire(outcome)) = timeout("result", client.async_request_result(id))
                    .await
                    .expect("result");
                outcome
            }
        };
        let goal_of = |start: Pose, goal: Pose, planner_id: &str, use_start: bool| Goal {
            goal: stamped(goal),
            start: stamped(start),
            planner_id: planner_id.into(),
            use_start,
        };
        for (planner_id, kind) in [
            ("GridBased", PlannerKind::Shunting),
            ("Wavefront", PlannerKind::Wavefront),
        ] {
            let o = call(goal_of(start, goal, planner_id, true)).await;
            assert_eq!((o.error_code, o.error_msg.as_str()), (Outcome::NONE, ""));
            assert_eq!(unstamped(o.path), planned(kind, &start, &goal).unwrap());
        }
        // The wavefront's field was settled for the action: its landscape went out.
        let wave = timeout("the wavefront's landscape", landscapes.next())
            .await
            .unwrap()
            .unwrap()
            .0;
        assert_eq!(
            wave.data,
            map_plan(&map(), PlannerKind::Wavefront, &start, &goal)
                .unwrap()
                .0
                .landscape
                .data
        );
        // use_start false: the robot's pose from planner/start (here: the same start).
        let elsewhere = free(30, 3);
        let o = call(goal_of(elsewhere, goal, "Wavefront", false)).await;
        assert_eq!(
            unstamped(o.path),
            planned(PlannerKind::Wavefront, &start, &goal).unwrap()
        );
        // The errors, with nav2's codes.
        let outside = Pose {
            position: Point {
                x: 100.0,
                y: 0.0,
                z: 0.0,
            },
            ..Default::default()
        };
        let blocked = (0..64u16)
            .flat_map(|x| (0..48u16).map(move |y| rc_lattice::Cell::new(x, y)))
            .find(|&c| frame.grid.is_blocked(c))
            .unwrap();
        let wall = frame.pose_of(blocked);
        for (g, code) in [
            (
                goal_of(start, goal, "astar", true),
                Outcome::INVALID_PLANNER,
            ),
            // Two planners: as in nav2, an empty id names neither.
            (goal_of(start, goal, "", true), Outcome::INVALID_PLANNER),
            (
                goal_of(outside, goal, "GridBased", true),
                Outcome::START_OUTSIDE_MAP,
            ),
            (
                goal_of(start, outside, "GridBased", true),
                Outcome::GOAL_OUTSIDE_MAP,
            ),
            (
                goal_of(wall, goal, "GridBased", true),
                Outcome::START_OCCUPIED,
            ),
            (
                goal_of(start, wall, "GridBased", true),
                Outcome::GOAL_OCCUPIED,
            ),
        ] {
            let o = call(g).await;
            assert_eq!(o.error_code, code, "{}", o.error_msg);
            assert!(o.path.poses.is_empty());
            assert!(!o.error_msg.is_empty());
        }
        let o = call(goal_of(start, wall, "GridBased", true)).await;
        assert_eq!(
            o.error_msg,
            format!("the goal cell {blocked} is an obstacle")
        );
        let o = call(goal_of(start, goal, "", true)).await;
        assert_eq!(
            o.error_msg,
            "planner_id \"\" is not a planner of this server; its planners are: GridBased, Wavefront (an empty id chooses only where there is one)"
        );
    });
}

/// A real-size map (1024 x 1024, 1 MB of occupancy) through the wire: the wavefront's
/// path from corner to corner on `plan` (1,169 poses, about 85 KB) is the one planned in
/// process. (The shunting field of such a map takes seconds in a release build and far
/// longer in the debug build these tests run: `nodes/shunting/tests/large.rs` settles
/// one, and `the_rc_task_is_answered_while_a_large_map_settles` makes use of the wait.)
#[test]
fn a_1024_map_goes_over_the_wire_and_is_planned() {
    let (big, start, goal) = corner_to_corner_1024();
    let want = planned_on(&big, PlannerKind::Wavefront, &start, &goal).unwrap();
    assert_eq!(want.poses.len(), 1169);
    let got = plan_over_topics(88, &big, start, goal, "Wavefront");
    assert_eq!(unstamped(got), want);
}

/// The RC task's answers never wait for map planning: while the planner settles the
/// shunting field of a 1024 x 1024 map (it says so as it starts, and says again when it
/// has a plan), the world, the decision node and the same planner play a demo's
/// episodes over topics, step for step as in process, and the demo ends with the plan
/// still to come.
#[test]
fn the_rc_task_is_answered_while_a_large_map_settles() {
    let mut p = Procs::new("map-planning-busy", 94);
    p.suite();
    let s = test_node(p, "/");
    let (mut p, runtime, mut node) = (s.p, s.runtime, s.node);
    let (big, start, goal) = corner_to_corner_1024();
    let settling = "INFO rc_ros::node: settling: GridBased's shunting field on the 1024 x 1024 map";
    let planned = "INFO rc_ros::node: plan: ";
    let _client = runtime.block_on(async {
        let client = ask_for_a_plan(&mut node, &p, big, start, goal).await;
        timeout("the planner's settling line", async {
            while !p.log("planner").contains(settling) {
                tokio::time::sleep(Duration::from_millis(50)).await;
            }
        })
        .await;
        client
    });
    let out = p.dir.join("demo.jsonl");
    let mut cmd = p.command("evolver_node");
    cmd.args(["demo", "--seed", "1", "--json"]).arg(&out);
    p.run_ok("evolver demo", cmd, 2 * Duration::from_secs(60));
    let log = p.log("planner");
    assert!(
        !log.contains(planned),
        "the settle ended before the demo, which proves nothing: make the map larger\n{log}"
    );
    assert_eq!(
        rc_suite_tests::json_lines(&out),
        rc_suite_tests::demo_lines(&rc_decision::Genome::bridge_builder(), 1)
    );
}

/// How the planner had the field of each of its first `n` plans on `goal_pose`, from
/// its log lines (`plan: ... (cold: ...)`): waits (bounded) until there are `n`.
async fn plan_kinds(p: &Procs, n: usize) -> Vec<String> {
    timeout(&format!("{n} plans in the planner's log"), async {
        loop {
            let kinds: Vec<String> = p
                .log("planner")
                .lines()
                .filter_map(|l| l.split_once("INFO rc_ros::node: plan: ").map(|(_, r)| r))
                .filter_map(|r| {
                    r.split_once(" (")
                        .map(|(_, k)| k.split(':').next().unwrap().to_string())
                })
                .collect();
            if kinds.len() >= n {
                return kinds;
            }
            tokio::time::sleep(Duration::from_millis(50)).await;
        }
    })
    .await
}

/// A block of obstacles across the plan, first as an update on `map_updates` (as nav2's
/// costmaps send them), then in a whole new map: each time the goal's kept field is the
/// warm start of the settle, and the path is the one a cold settle of the changed map
/// gives; the same goal again is the kept field; another goal settles cold; a bad update
/// is refused with the reason and changes nothing.
#[test]
fn a_changed_map_resettles_from_the_kept_field() {
    use rc_msgs::standard::map_msgs::OccupancyGridUpdate;
    let mut s = session("map-planning-warm", 93, &format!("{NS}_warm"), &[]);
    let (p, node) = (&s.p, &mut s.node);
    s.runtime.block_on(async {
        let maps = node.publisher::<OccupancyGrid>(Topic::Map).unwrap();
        let updates = node
            .publisher::<OccupancyGridUpdate>(Topic::MapUpdates)
            .unwrap();
        let starts = node.publisher::<PoseStamped>(Topic::Start).unwrap();
        let goals = node.publisher::<PoseStamped>(Topic::Goal).unwrap();
        let plans = node.latched_subscription::<Path>(Topic::Plan).unwrap();
        let n = node.node();
        timeout("planner subscribing", async {
            while goals.get_subscription_count(n) == 0
                || maps.get_subscription_count(n) == 0
                || updates.get_subscription_count(n) == 0
            {
                tokio::time::sleep(Duration::from_millis(50)).await;
            }
        })
        .await;
        let before = map();
        let frame = MapFrame::from_msg(&before, &OccupancyRules::default()).unwrap();
        let cell = |x, y| frame.pose_of(rc_lattice::Cell::new(x, y));
        let (a, b, c) = (cell(1, 1), cell(60, 44), cell(30, 3));
        let block = |x: i32, y: i32| OccupancyGridUpdate {
            header: before.header.clone(),
            x,
            y,
            width: 6,
            height: 6,
            data: vec![100; 36],
        };
        let apply = |m: &OccupancyGrid, u: &OccupancyGridUpdate| {
            let mut m = m.clone();
            for row in 0..6 {
                for col in 0..6 {
                    m.data[(u.y as usize + row) * 64 + u.x as usize + col] = 100;
                }
            }
            m
        };
        // The first block on the middle of the first path, so that the path must change.
        let first = planned_on(&before, PlannerKind::Shunting, &a, &b).unwrap();
        let mid = frame.cell_of(&first.poses[first.poses.len() / 2].pose).unwrap();
        let (bx, by) = (mid.x as i32 - 3, mid.y as i32 - 3);
        let once = apply(&before, &block(bx, by));
        let twice = apply(&once, &block(40, 30));
        assert_ne!(
            planned_on(&once, PlannerKind::Shunting, &a, &b).unwrap(),
            first,
            "the block is not in the way"
        );
        let mut plans = pin!(plans.async_stream());
        let wait_for = |line: &'static str, count: usize| async move {
            timeout(&format!("{count} x {line:?} in the planner's log"), async {
                while p.log("planner").matches(line).count() < count {
                    tokio::time::sleep(Duration::from_millis(50)).await;
                }
            })
            .await
        };
        enum Change<'a> {
            Map(&'a OccupancyGrid),
            Update(OccupancyGridUpdate),
            None,
        }
        // (the change first; start; goal; the map as it then is)
        for (k, (change, start, goal, on)) in [
            (Change::Map(&before), a, b, &before),
            (Change::Update(block(bx, by)), a, b, &once),
            (Change::None, c, b, &once),
            (Change::None, a, c, &once),
            (Change::Map(&twice), a, c, &twice),
        ]
        .into_iter()
        .enumerate()
        {
            match change {
                Change::Map(m) => {
                    maps.publish(m.clone()).unwrap();
                    wait_for("map: ", if k == 0 { 1 } else { 2 }).await;
                }
                Change::Update(u) => {
                    updates.publish(u).unwrap();
                    wait_for("map update: 6 x 6 cells from (", 1).await;
                }
                Change::None => {}
            }
            starts.publish(stamped(start)).unwrap();
            tokio::time::sleep(Duration::from_millis(300)).await;
            goals.publish(stamped(goal)).unwrap();
            let got = timeout("plan", plans.next()).await.unwrap().unwrap().0;
            let want = planned_on(on, PlannerKind::Shunting, &start, &goal).unwrap();
            assert_eq!(unstamped(got), want, "plan {k}");
        }
        assert_eq!(
            plan_kinds(p, 5).await,
            ["cold", "warm", "same map and goal", "cold", "warm"]
        );
        // An update off the map is refused, and the map stays as it was.
        updates.publish(block(60, 0)).unwrap();
        wait_for("map update refused (the map stays as it was): the update's 6 x 6 cells from (60, 0) do not lie on the 64 x 48 map", 1).await;
        goals.publish(stamped(c)).unwrap();
        let got = timeout("plan", plans.next()).await.unwrap().unwrap().0;
        assert_eq!(
            unstamped(got),
            planned_on(&twice, PlannerKind::Shunting, &a, &c).unwrap()
        );
        assert_eq!(plan_kinds(p, 6).await[5], "same map and goal");
    });
}

/// A 1024 x 1024 map with 10% obstacles, and poses in its opposite corners.
fn corner_to_corner_1024() -> (OccupancyGrid, Pose, Pose) {
    // Three by three free at both corners: without corner cutting, a corner cell can be
    // boxed in by diagonal obstacles (this map's far corner is, with two free cells
    // beside it).
    let free: Vec<(usize, usize)> = (0..3)
        .flat_map(|x| (0..3).map(move |y| (x, y)))
        .flat_map(|(x, y)| [(x, y), (1023 - x, 1023 - y)])
        .collect();
    let map = random_map(1024, 1024, &free);
    let frame = MapFrame::from_msg(&map, &OccupancyRules::default()).unwrap();
    let (start, goal) = (
        frame.pose_of(rc_lattice::Cell::new(0, 0)),
        frame.pose_of(rc_lattice::Cell::new(1023, 1023)),
    );
    (map, start, goal)
}

/// The publishers of [`ask_for_a_plan`], which must live while the planner works.
struct MapClient {
    _maps: Publisher<OccupancyGrid>,
    _starts: Publisher<PoseStamped>,
    _goals: Publisher<PoseStamped>,
}

/// Sends `map` and `start` from `node` once the planner subscribes, waits until the
/// planner has taken the map, then sends `goal`.
async fn ask_for_a_plan(
    node: &mut SuiteNode,
    p: &Procs,
    map: OccupancyGrid,
    start: Pose,
    goal: Pose,
) -> MapClient {
    let maps = node.publisher::<OccupancyGrid>(Topic::Map).unwrap();
    let starts = node.publisher::<PoseStamped>(Topic::Start).unwrap();
    let goals = node.publisher::<PoseStamped>(Topic::Goal).unwrap();
    let n = node.node();
    timeout("planner subscribing to goal_pose", async {
        while goals.get_subscription_count(n) == 0 || maps.get_subscription_count(n) == 0 {
            tokio::time::sleep(Duration::from_millis(50)).await;
        }
    })
    .await;
    maps.publish(map).unwrap();
    starts.publish(stamped(start)).unwrap();
    // Both are latched: the planner has them once it says so in its log.
    map_taken(p).await;
    tokio::time::sleep(Duration::from_millis(300)).await;
    goals.publish(stamped(goal)).unwrap();
    MapClient {
        _maps: maps,
        _starts: starts,
        _goals: goals,
    }
}

/// Starts a planner whose `GridBased` is the `rc_planner::{plugin}` on `domain`, gives
/// it `map`, a start and a goal over topics, and returns the path it publishes on `plan`.
fn plan_over_topics(
    domain: u16,
    map: &OccupancyGrid,
    start: Pose,
    goal: Pose,
    plugin: &str,
) -> Path {
    let mut s = session(
        &format!("map-planning-{plugin}"),
        domain,
        &format!("{NS}_{plugin}"),
        &["-p", &format!("GridBased.plugin:=rc_planner::{plugin}")],
    );
    let (p, node) = (&s.p, &mut s.node);
    s.runtime.block_on(async {
        let plans = node.latched_subscription::<Path>(Topic::Plan).unwrap();
        let _client = ask_for_a_plan(node, p, map.clone(), start, goal).await;
        let mut plans = pin!(plans.async_stream());
        timeout("plan", plans.next()).await.unwrap().unwrap().0
    })
}

/// A result too large for one datagram (here 1,025 poses, about 74 KB) goes out in
/// fragments with the request's identity in inline QoS, which RustDDS 0.15.1 as
/// published mis-serialised (one byte too many: lost). With the patched copy in
/// `vendor/rustdds` it arrives.
#[test]
fn an_action_result_above_64_kib_arrives() {
    let m = random_map(900, 900, &[(0, 0), (899, 899)]);
    let frame = MapFrame::from_msg(&m, &OccupancyRules::default()).unwrap();
    let (start, goal) = (
        frame.pose_of(rc_lattice::Cell::new(0, 0)),
        frame.pose_of(rc_lattice::Cell::new(899, 899)),
    );
    let mut s = session("map-planning-64k", 89, &format!("{NS}_64k"), TWO_PLANNERS);
    let (p, node) = (&s.p, &mut s.node);
    s.runtime.block_on(async {
        let maps = node.publisher::<OccupancyGrid>(Topic::Map).unwrap();
        let client = nav2_client(node).await;
        maps.publish(m.clone()).unwrap();
        map_taken(p).await;
        let g = Goal {
            goal: stamped(goal),
            start: stamped(start),
            planner_id: "Wavefront".into(),
            use_start: true,
        };
        let (id, _) = timeout("goal response", client.async_send_goal(Wire(g)))
            .await
            .expect("send goal");
        let (_, Wire(o)) = timeout("result", client.async_request_result(id))
            .await
            .expect("result");
        assert_eq!(
            unstamped(o.path),
            planned_on(&m, PlannerKind::Wavefront, &start, &goal).unwrap()
        );
    });
}

/// A path's positions as the Python clients report them: `[x, y]` of each pose.
fn positions(path: &Path) -> Vec<serde_json::Value> {
    path.poses
        .iter()
        .map(|q| serde_json::json!([q.pose.position.x, q.pose.position.y]))
        .collect()
}

/// Cyclone DDS (Python) in the roles of nav2's map_server, a costmap and RViz: it
/// publishes the map, the start and the goal, and reads the path on `plan`, which is the
/// one the library plans in process (`tests/interop/cyclone_map_client.py`); then it
/// sends 20 updates on `map_updates` at up to 10 a second, each a block on the latest
/// path, and gets a fresh path after each: the one planned in process on the map with
/// every update so far, from a warm re-settle. Last, ten goals as `ros2 topic pub --once`
/// sends them, each from a fresh writer the moment it matches the planner (half of them
/// in fresh participants): each gets its path. (Before RustDDS patch 0007 the planner
/// dropped the sample of a writer whose announcement it had not processed yet: 7 of 20
/// such goals were lost from fresh writers, 9 of 10 from fresh participants.)
#[test]
fn cyclone_dds_serves_the_map_and_gets_the_plan() {
    let mut p = Procs::new("map-planning-cyclone", 90);
    let ns = format!("{NS}_cyclone");
    let mut planner = p.command("planner_node");
    planner.args(["--ros-args", "-r", &format!("__ns:={ns}")]);
    p.spawn("planner", planner);
    let m = map();
    let frame = MapFrame::from_msg(&m, &OccupancyRules::default()).unwrap();
    let (start, goal) = (
        frame.pose_of(rc_lattice::Cell::new(1, 1)),
        frame.pose_of(rc_lattice::Cell::new(60, 44)),
    );
    let o = m.info.origin;
    let request = serde_json::json!({
        "width": m.info.width,
        "height": m.info.height,
        "resolution": m.info.resolution,
        "origin": [o.position.x, o.position.y, o.orientation.z, o.orientation.w],
        "data": m.data,
        "start": [start.position.x, start.position.y],
        "goal": [goal.position.x, goal.position.y],
        "updates": [],
    });
    // Each update a 3 x 3 block on the middle of the path before it (never on the start
    // or the goal), and the path it leaves.
    let (mut updates, mut paths_after) = (Vec::new(), Vec::new());
    let (mut current, mut path) = (
        m.clone(),
        planned(PlannerKind::Shunting, &start, &goal).unwrap(),
    );
    for _ in 0..20 {
        let cells: Vec<rc_lattice::Cell> = path
            .poses
            .iter()
            .map(|q| frame.cell_of(&q.pose).unwrap())
            .collect();
        let ends = [cells[0], *cells.last().unwrap()];
        // The first of a few places along the path where a block leaves a way round.
        let mut along: Vec<usize> = (2..cells.len().saturating_sub(2)).collect();
        along.sort_by_key(|&i| (i as i64 - cells.len() as i64 / 2).abs());
        let (update, next, after) = along
            .iter()
            .find_map(|&i| {
                let mid = cells[i];
                let (x, y) = ((mid.x as i32 - 1).max(0), (mid.y as i32 - 1).max(0));
                let mut next = current.clone();
                let mut data = Vec::new();
                for yy in y..y + 3 {
                    for xx in x..x + 3 {
                        let c = rc_lattice::Cell::new(xx as u16, yy as u16);
                        let v = if ends.contains(&c) { 0 } else { 100 };
                        next.data[yy as usize * 64 + xx as usize] = v;
                        data.push(v);
                    }
                }
                let after = planned_on(&next, PlannerKind::Shunting, &start, &goal).ok()?;
                Some((serde_json::json!([x, y, 3, 3, data]), next, after))
            })
            .expect("somewhere to put a block");
        updates.push(update);
        (current, path) = (next, after);
        paths_after.push(positions(&path));
    }
    // Ten reachable goals along the map's diagonal, each a cold settle on the final map.
    let one_shot: Vec<(Pose, Path)> = (0..48)
        .map(|k| frame.pose_of(rc_lattice::Cell::new(8 + k, 4 + k * 40 / 48)))
        .filter_map(|g| {
            Some((
                g,
                planned_on(&current, PlannerKind::Shunting, &start, &g).ok()?,
            ))
        })
        .step_by(3)
        .take(10)
        .collect();
    assert_eq!(one_shot.len(), 10);
    let mut request = request;
    request["updates"] = serde_json::Value::Array(updates);
    request["one_shot_goals"] = one_shot
        .iter()
        .map(|(g, _)| serde_json::json!([g.position.x, g.position.y]))
        .collect();
    let request_path = p.dir.join("request.json");
    let report_path = p.dir.join("report.json");
    std::fs::write(&request_path, request.to_string()).unwrap();
    let python = std::env::var("RC_PYTHON").unwrap_or_else(|_| "python3".into());
    let mut client = std::process::Command::new(&python);
    client
        .arg(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/interop/cyclone_map_client.py"
        ))
        .arg(p.domain.to_string())
        .arg(&ns)
        .arg(&request_path)
        .arg(&report_path);
    p.run_ok("cyclone map client", client, Duration::from_secs(90));
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&report_path).unwrap()).unwrap();
    assert_eq!(report["frame"], "map");
    let want = positions(&planned(PlannerKind::Shunting, &start, &goal).unwrap());
    assert!(want.len() > 50);
    assert_eq!(report["positions"].as_array().unwrap(), &want);
    let after = report["after_updates"].as_array().unwrap();
    assert_eq!(after.len(), 20);
    for (k, (got, want)) in after.iter().zip(&paths_after).enumerate() {
        assert_eq!(got.as_array().unwrap(), want, "the path after update {k}");
    }
    // The blocks lie on the paths: they keep changing.
    assert!(paths_after.windows(2).filter(|w| w[0] != w[1]).count() >= 15);
    let one_shot_paths = report["one_shot_paths"].as_array().unwrap();
    assert_eq!(one_shot_paths.len(), one_shot.len());
    for (k, (got, (_, want))) in one_shot_paths.iter().zip(&one_shot).enumerate() {
        assert_eq!(
            got.as_array().unwrap(),
            &positions(want),
            "one-shot goal {k}"
        );
    }
    // The planner logs each plan as it publishes it: wait (bounded) for the 31 lines.
    p.wait_for_log(
        "planner",
        |log| log.matches("INFO rc_ros::node: plan: ").count() >= 31,
        LIMIT,
    );
    let kinds = p.log("planner");
    let warm = kinds.matches("(warm: the map changed").count();
    assert_eq!(
        (kinds.matches("(cold: ").count(), warm),
        (11, 20),
        "{kinds}"
    );
    eprintln!(
        "map updates: {:.1} a second with a fresh path after each",
        report["updates_per_second"].as_f64().unwrap()
    );
}

/// rclpy (ROS 2 Jazzy on Fast DDS) as nav2's map server, as a navigator calling
/// `ComputePathToPose` with its `ActionClient` (nav2_msgs built by rosidl), and as RViz
/// planning over `planner/start`, `goal_pose` and `plan` (and reading the field on
/// `planner/map_landscape`): every path and grid is the one planned in process, on a 60 x 60 map (a result in one datagram) and on a 900 x 900 one (a result
/// above 64 KiB, fragmented).
#[test]
fn rclpy_serves_maps_and_calls_nav2s_action() {
    let mut p = Procs::new("map-planning-rclpy", 91);
    let ns = format!("{NS}_rclpy");
    let mut planner = p.command("planner_node");
    planner
        .args(["--ros-args", "-r", &format!("__ns:={ns}")])
        .args(TWO_PLANNERS);
    p.spawn("planner", planner);
    let small = random_map(60, 60, &[(1, 1), (58, 57)]);
    let big = random_map(900, 900, &[(0, 0), (899, 899)]);
    // The poses the client sends: cell centres, no rotation.
    let (s0, g0) = (at(&small, 1, 1), at(&small, 58, 57));
    let (s1, g1) = (at(&big, 0, 0), at(&big, 899, 899));
    let request = serde_json::json!({ "maps": [
        map_json(
            &small,
            serde_json::json!([{ "start": xy(&s0), "goal": xy(&g0), "planner_id": "GridBased" }]),
            serde_json::json!([xy(&s0), xy(&g0)]),
        ),
        map_json(
            &big,
            serde_json::json!([{ "start": xy(&s1), "goal": xy(&g1), "planner_id": "Wavefront" }]),
            serde_json::Value::Null,
        ),
    ]});
    let request_path = p.dir.join("request.json");
    let report_path = p.dir.join("report.json");
    std::fs::write(&request_path, request.to_string()).unwrap();
    let mut client = rc_suite_tests::rclpy("rclpy_nav2_client.py", p.domain);
    client.arg(&ns).arg(&request_path).arg(&report_path);
    p.run_ok("rclpy nav2 client", client, Duration::from_secs(240));
    let r: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&report_path).unwrap()).unwrap();
    assert_eq!(r["errors"], serde_json::json!([]));
    let (small_field, small_plan) = map_plan(&small, PlannerKind::Shunting, &s0, &g0).unwrap();
    let small_plan = small_plan.path;
    let big_plan = planned_on(&big, PlannerKind::Wavefront, &s1, &g1).unwrap();
    // The result does not fit one datagram: RustDDS fragments it.
    let bytes = rc_msgs::cdr::to_cdr(&big_plan).unwrap().len();
    assert!(bytes > 65_536, "{bytes} bytes");
    let action = r["action"].as_array().unwrap();
    assert_eq!(action.len(), 2);
    for (got, want) in action.iter().zip([&small_plan, &big_plan]) {
        assert_eq!(
            (got["error_code"].as_u64(), got["error_msg"].as_str()),
            (Some(0), Some(""))
        );
        assert_eq!(got["frame"], "map");
        assert_eq!(got["path"], path_json(want));
    }
    let topic = r["topic"].as_array().unwrap();
    assert_eq!(topic.len(), 1);
    assert_eq!(topic[0]["path"], path_json(&small_plan));
    // The field as a grid, cell for cell, on the map's geometry (rclpy's landscape was
    // taken from the map message: the same geometry as the map the client sent).
    let land = &small_field.landscape;
    assert!(
        land.data.iter().any(|&v| v > 0 && v < 100),
        "a graded field"
    );
    assert_eq!(
        topic[0]["landscape"],
        serde_json::json!({
            "frame": "map",
            "width": 60,
            "height": 60,
            "resolution": small.info.resolution,
            "origin": map_json(&small, serde_json::Value::Null, serde_json::Value::Null)["origin"],
            "data": land.data,
        })
    );
}
