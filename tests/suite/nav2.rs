//! The release build of the planner node (the one a robot runs) where nav2's
//! `planner_server` stands, driven as nav2 drives it, from rclpy on Fast DDS (ROS 2's
//! default middleware): `tests/interop/`.

use std::time::Duration;

use rc_maps::{MapFrame, OccupancyRules};
use rc_msgs::standard::geometry_msgs::{Point, Pose};
use rc_msgs::standard::nav_msgs::{MapMetaData, OccupancyGrid};
use rc_shunting::{PlannerKind, ShuntingParams};
use rc_suite_tests::{Procs, ROOT};
use serde_json::{Value, json};

/// The node under nav2's name, in a namespace of the test's own.
const NS: &str = "/nav2_test";

fn report(p: &mut Procs, script: &str, target: &str, request: Value) -> Value {
    let request_path = p.dir.join("request.json");
    let report_path = p.dir.join("report.json");
    std::fs::write(&request_path, request.to_string()).unwrap();
    let mut client = rc_suite_tests::rclpy(script, p.domain);
    client.arg(target).arg(&request_path).arg(&report_path);
    p.run_ok(script, client, Duration::from_secs(180));
    serde_json::from_str(&std::fs::read_to_string(&report_path).unwrap()).unwrap()
}

/// nav2's example params file for the planner (`launch_scripts/nav2_params.yaml`) with
/// its section moved under `ns`, as nav2's launch files rewrite theirs for a namespace.
fn namespaced(p: &Procs, ns: &str) -> std::path::PathBuf {
    let text = std::fs::read_to_string(format!("{ROOT}/launch_scripts/nav2_params.yaml")).unwrap();
    assert!(text.contains("\nplanner_server:\n"));
    let moved = text.replace("\nplanner_server:\n", &format!("\n{ns}/planner_server:\n"));
    let path = p.dir.join("nav2_params.yaml");
    std::fs::write(&path, moved).unwrap();
    path
}

/// nav2's lifecycle_manager's part, from rclpy: `-p managed:=true` makes the planner a
/// managed node that answers the lifecycle services exactly as ROS 2's own
/// (`rclpy.lifecycle.LifecycleNode`, on the same rcl_lifecycle) does, step for step, with
/// the same transition events; it refuses what rclcpp refuses; it keeps a bond with the
/// manager while active, which bond_core's own bondpy sees formed within nav2's 2 s and
/// broken at once on deactivation and shutdown; and it plans only while active (an
/// inactive server rejects ComputePathToPose goals, as nav2's do).
#[test]
fn a_managed_planner_answers_as_ros_2s_lifecycle_node_and_plans_only_when_active() {
    let mut p = Procs::new("nav2-lifecycle", 150);
    let mut planner = p.release_command("planner_node");
    planner.args([
        "--ros-args",
        "-r",
        &format!("__ns:={NS}"),
        "-r",
        "__node:=planner_server",
    ]);
    // The example file, in the namespace (managed from it): as nav2's launch files
    // rewrite theirs, its section is put under the namespace.
    planner.arg("--params-file").arg(namespaced(&p, NS));
    p.spawn("planner", planner);
    let request = json!({
        "map": { "width": 20, "height": 20, "resolution": 0.5, "data": vec![0; 400] },
        "start": [0.75, 0.75],
        "goal": [8.25, 6.25],
        "reference": true,
    });
    let r = report(
        &mut p,
        "rclpy_lifecycle_manager.py",
        &format!("{NS}/planner_server"),
        request,
    );
    assert_eq!(r["errors"], json!([]), "{r}");
    let steps = r["steps"].as_array().unwrap();
    assert_eq!(steps[2], json!(["state", [1, "unconfigured"]]));
    // The refused requests: no success, nothing changed.
    let refused: Vec<&Value> = steps
        .iter()
        .filter(|s| s[0] == "change" && s[3] == false)
        .collect();
    assert_eq!(refused.len(), 2, "{steps:?}");
    assert_eq!(
        (&refused[0][1], &refused[0][4]),
        (&json!(3), &json!("active"))
    );
    assert_eq!(
        (&refused[1][1], &refused[1][4]),
        (&json!(5), &json!("active"))
    );
    // Every other answer is rcl_lifecycle's, in order.
    let ours: Vec<&Value> = steps
        .iter()
        .filter(|s| ["states", "graph", "state", "change"].contains(&s[0].as_str().unwrap()))
        .filter(|s| !(s[0] == "change" && s[3] == false))
        .collect();
    let reference: Vec<&Value> = r["reference"].as_array().unwrap().iter().collect();
    assert_eq!(ours.len(), 10);
    assert_eq!(ours, reference);
    assert_eq!(r["events"].as_array().unwrap().len(), 14);
    assert_eq!(r["events"], r["reference_events"]);
    // Plans: only while active (the third and the fifth), from the robot's pose on
    // planner/start (use_start false).
    let plans: Vec<&Value> = steps
        .iter()
        .filter(|s| s[0] == "plan")
        .map(|s| &s[1])
        .collect();
    let rejected = json!({ "accepted": false });
    assert_eq!(plans.len(), 6);
    for k in [0, 1, 3, 5] {
        assert_eq!(plans[k], &rejected, "plan {k}: {plans:?}");
    }
    for k in [2, 4] {
        assert_eq!(plans[k]["accepted"], true, "plan {k}: {plans:?}");
        assert_eq!(plans[k]["error_code"], 0, "plan {k}: {plans:?}");
        assert_eq!(plans[k]["poses"], 16, "plan {k}: {plans:?}");
    }
    let bonds: Vec<(&str, &Value)> = steps
        .iter()
        .filter(|s| s[0].as_str().unwrap().starts_with("bond"))
        .map(|s| (s[0].as_str().unwrap(), &s[1]))
        .collect();
    let t = &json!(true);
    assert_eq!(
        bonds,
        [
            ("bond formed", t),
            ("bond broken", t),
            ("bond formed", t),
            ("bond broken", t)
        ]
    );
    let log = p.log("planner");
    assert!(
        log.contains("bond: heartbeat every 100ms while active"),
        "{log}"
    );
    assert!(
        log.contains("lifecycle: transition 0 \"activate\" from inactive: done, now active"),
        "{log}"
    );
}

/// nav2's BT navigator asks for paths with `use_start: false`: the start is the robot's
/// pose from TF. An rclpy robot publishes map -> odom (static, turned a quarter) and
/// odom -> base_link (20 Hz): each path starts at the cell TF puts the robot in, and
/// once the robot's transforms stop, the next request is refused as stale, with nav2's
/// TF_ERROR and the reason.
#[test]
fn use_start_false_plans_from_the_robots_pose_on_tf_and_refuses_a_stale_one() {
    let mut p = Procs::new("nav2-tf", 151);
    let ns = format!("{NS}_tf");
    let mut planner = p.release_command("planner_node");
    planner.args(["--ros-args", "-r", &format!("__ns:={ns}")]);
    p.spawn("planner", planner);
    let quarter = std::f64::consts::FRAC_PI_2;
    let request = json!({
        "map": { "width": 20, "height": 20, "resolution": 0.5, "data": vec![0; 400] },
        "odom": [1.0, 0.5, quarter],
        // base_link in odom; in map (odom turned a quarter, moved by (1, 0.5)):
        // (1.0, 1.5) and (2.0, 2.5).
        "robot": [[1.0, 0.0, 0.0], [2.0, -1.0, 0.0]],
        "goal": [8.25, 6.25],
        "stale_after": 1.0,
    });
    let r = report(&mut p, "rclpy_tf_client.py", &ns, request);
    assert_eq!(r["errors"], json!([]), "{r}");
    let plans = r["plans"].as_array().unwrap();
    // The centres of cells (2, 3) and (4, 5) at 0.5 m.
    for (plan, first) in plans.iter().zip([[1.25, 1.75], [2.25, 2.75]]) {
        assert_eq!(plan["error_code"], 0, "{plan}");
        assert_eq!(plan["first"], json!(first), "{plan}");
    }
    assert_eq!(plans.len(), 2);
    let stale = &r["stale"];
    assert_eq!(stale["error_code"], 202, "{stale}");
    let why = stale["error_msg"].as_str().unwrap();
    assert!(
        why.starts_with("the robot's pose: the transform odom -> base_link is ")
            && why.ends_with(" s old, more than transform_tolerance (0.300 s)"),
        "{why}"
    );
}

/// A 20 x 10 map at 0.5 m: free, but for a wall at column 10 whose cell in row 5 is
/// unknown (-1).
fn walled() -> OccupancyGrid {
    let (w, h) = (20usize, 10usize);
    let mut data = vec![0i8; w * h];
    for y in 0..h {
        data[y * w + 10] = if y == 5 { -1 } else { 100 };
    }
    OccupancyGrid {
        info: MapMetaData {
            resolution: 0.5,
            width: w as u32,
            height: h as u32,
            ..Default::default()
        },
        data,
        ..Default::default()
    }
}

fn centre(x: u16, y: u16) -> [f64; 2] {
    [(x as f64 + 0.5) * 0.5, (y as f64 + 0.5) * 0.5]
}

/// The path the library plans in process on [`walled`] with the shunting field, read as
/// the example file reads maps (a costmap), unknown cells crossed or not, with the
/// tolerance of the example file: as the report gives
/// paths, `[x, y, z, qx, qy, qz, qw]` a pose.
fn in_process(allow_unknown: bool, start: [f64; 2], goal: [f64; 2], tolerance: f64) -> Value {
    // The example file reads maps as costmaps.
    let rules = OccupancyRules {
        costmap: true,
        ..OccupancyRules::default()
    };
    let frame = MapFrame::from_msg(&walled(), &rules)
        .unwrap()
        .with_unknown(allow_unknown);
    let at = |[x, y]: [f64; 2]| Pose {
        position: Point { x, y, z: 0.0 },
        ..Default::default()
    };
    let (start, goal) = (at(start), at(goal));
    let goal = frame.goal_within(&start, &goal, tolerance).unwrap();
    let (_, plan) = frame
        .plan(
            PlannerKind::Shunting,
            &ShuntingParams::default(),
            &start,
            &goal,
            Default::default(),
        )
        .unwrap();
    plan.path
        .poses
        .iter()
        .map(|p| {
            let (q, o) = (p.pose.position, p.pose.orientation);
            json!([q.x, q.y, q.z, o.x, o.y, o.z, o.w])
        })
        .collect()
}

/// nav2's planner_server parameters, from the example params file with a second plugin
/// added on the command line: `planner_id` chooses the plugin; the example's `GridBased`
/// crosses the unknown gap in a wall and, with its 0.5 m tolerance, ends a plan for a
/// goal on the wall at the nearest free cell; `Strict` (`allow_unknown: false`, no
/// tolerance) finds no way through and refuses the goal on the wall, with nav2's codes;
/// and a plan slower than `expected_planner_frequency` is warned about, as nav2 does.
#[test]
fn the_example_params_file_configures_the_plugins_their_tolerance_and_unknown_cells() {
    let mut p = Procs::new("nav2-params", 152);
    let ns = format!("{NS}_params");
    let mut planner = p.release_command("planner_node");
    planner
        .args([
            "--ros-args",
            "-r",
            &format!("__ns:={ns}"),
            "-r",
            "__node:=planner_server",
        ])
        .arg("--params-file")
        .arg(namespaced(&p, &ns))
        .args([
            "-p",
            "managed:=false",
            "-p",
            "planner_plugins:=[GridBased, Strict]",
            "-p",
            "Strict.allow_unknown:=false",
            "-p",
            "expected_planner_frequency:=1000000.0",
        ]);
    p.spawn("planner", planner);
    let m = walled();
    let (start, across, on_wall) = (centre(2, 5), centre(17, 5), centre(10, 2));
    let goals = [
        ("GridBased", across),
        ("Strict", across),
        ("GridBased", on_wall),
        ("Strict", on_wall),
    ];
    let request = json!({ "maps": [{
        "width": m.info.width, "height": m.info.height, "resolution": m.info.resolution,
        "data": m.data,
        "goals": goals.iter().map(|(id, goal)| json!({ "start": start, "goal": goal, "planner_id": id })).collect::<Vec<_>>(),
        "topic_goal": null,
    }]});
    let r = report(&mut p, "rclpy_nav2_client.py", &ns, request);
    assert_eq!(r["errors"], json!([]), "{r}");
    let a = r["action"].as_array().unwrap();
    assert_eq!(a.len(), 4);
    // Through the unknown cell (10, 5).
    assert_eq!(
        (&a[0]["error_code"], &a[0]["error_msg"]),
        (&json!(0), &json!(""))
    );
    assert_eq!(a[0]["path"], in_process(true, start, across, 0.5));
    assert!(
        a[0]["path"]
            .as_array()
            .unwrap()
            .contains(&json!([5.25, 2.75, 0.0, 0.0, 0.0, 0.0, 1.0]))
    );
    // The gap is a wall to Strict.
    assert_eq!(a[1]["error_code"], 208, "{}", a[1]);
    assert_eq!(a[1]["error_msg"], "no path from (2, 5) to (17, 5)");
    // On the wall: (9, 2) and (11, 2) are both 0.5 m away; the lower column wins.
    assert_eq!(a[2]["error_code"], 0, "{}", a[2]);
    assert_eq!(a[2]["path"], in_process(true, start, on_wall, 0.5));
    let last = a[2]["path"].as_array().unwrap().last().unwrap().clone();
    assert_eq!(last, json!([4.75, 1.25, 0.0, 0.0, 0.0, 0.0, 1.0]));
    assert_eq!(a[3]["error_code"], 206, "{}", a[3]);
    assert_eq!(a[3]["error_msg"], "the goal cell (10, 2) is an obstacle");
    let log = p.log("planner");
    assert!(
        log.contains("compute_path_to_pose: planner loop missed its desired rate of 1000000.0000 Hz; current loop rate is "),
        "{log}"
    );
}

/// nav2's global costmap, from rclpy on its own topic: the planner remapped to
/// `global_costmap/costmap` and reading it as costs (`grid.costmap`) plans, with both
/// plugins, exactly the paths the library plans in process on that costmap; they cross
/// cheaper cells than the same costmap read as obstacles only gives, and the field's
/// mean cost is within 1.2x of the cost-aware wavefront's.
#[test]
fn an_inflated_costmap_on_nav2s_topic_keeps_both_planners_off_the_pillars() {
    use rand::SeedableRng;
    use rc_maps::inflation::{Inflation, inflate, path_clearance};
    let mut p = Procs::new("nav2-costmap", 153);
    let ns = format!("{NS}_costmap");
    let mut planner = p.release_command("planner_node");
    planner.args([
        "--ros-args",
        "-r",
        &format!("__ns:={ns}"),
        "-r",
        "map:=global_costmap/costmap",
        "-p",
        "grid.costmap:=true",
        "-p",
        "planner_plugins:=[GridBased, Wave]",
        "-p",
        "Wave.plugin:=rc_planner::Wavefront",
    ]);
    p.spawn("planner", planner);
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(23);
    let grid = rc_maps::GridMap::random(80, 60, 0.004, &mut rng);
    let m = OccupancyGrid {
        info: MapMetaData {
            resolution: 0.05,
            width: 80,
            height: 60,
            ..Default::default()
        },
        data: inflate(&grid, &Inflation::default()),
        ..Default::default()
    };
    let rules = OccupancyRules {
        costmap: true,
        ..OccupancyRules::default()
    };
    let costs = MapFrame::from_msg(&m, &rules).unwrap();
    let binary = MapFrame::from_msg(
        &m,
        &OccupancyRules {
            occupied: rc_maps::INSCRIBED,
            ..OccupancyRules::default()
        },
    )
    .unwrap();
    // The free cells nearest two corners.
    let free_near = |x: i32, y: i32| {
        let c = (0..60u16)
            .flat_map(|y| (0..80u16).map(move |x| rc_lattice::Cell::new(x, y)))
            .filter(|c| m.data[c.y as usize * 80 + c.x as usize] == 0)
            .min_by_key(|c| (c.x as i32 - x).pow(2) + (c.y as i32 - y).pow(2))
            .unwrap();
        let q = costs.pose_of(c).position;
        [q.x, q.y]
    };
    let (start, goal) = (free_near(2, 2), free_near(77, 57));
    let goals: Vec<Value> = ["GridBased", "Wave"]
        .iter()
        .map(|id| json!({ "start": start, "goal": goal, "planner_id": id }))
        .collect();
    let request = json!({ "map_topic": "global_costmap/costmap", "maps": [{
        "width": 80, "height": 60, "resolution": 0.05, "data": m.data,
        "goals": goals, "topic_goal": null,
    }]});
    let r = report(&mut p, "rclpy_nav2_client.py", &ns, request);
    assert_eq!(r["errors"], json!([]), "{r}");
    let a = r["action"].as_array().unwrap();
    assert_eq!(a.len(), 2);
    let at = |[x, y]: [f64; 2]| Pose {
        position: Point { x, y, z: 0.0 },
        ..Default::default()
    };
    let mut means = Vec::new();
    for (got, kind) in a
        .iter()
        .zip([PlannerKind::Shunting, PlannerKind::Wavefront])
    {
        assert_eq!(got["error_code"], 0, "{got}");
        let plan = |frame: &MapFrame| {
            frame
                .plan(
                    kind,
                    &ShuntingParams::default(),
                    &at(start),
                    &at(goal),
                    Default::default(),
                )
                .unwrap()
                .1
        };
        let want = plan(&costs);
        let poses: Vec<Value> = want
            .path
            .poses
            .iter()
            .map(|q| {
                let (v, o) = (q.pose.position, q.pose.orientation);
                json!([v.x, v.y, v.z, o.x, o.y, o.z, o.w])
            })
            .collect();
        assert_eq!(got["path"], json!(poses), "{kind:?}");
        let (near, mean) = path_clearance(&m.data, 80, 0.05, 1.0, &want.cells);
        let (near_b, mean_b) = path_clearance(&m.data, 80, 0.05, 1.0, &plan(&binary).cells);
        assert!(near > 0.22 && near >= near_b, "{kind:?}: {near} {near_b}");
        assert!(mean < mean_b, "{kind:?}: mean cost {mean} against {mean_b}");
        means.push(mean);
    }
    // And against each other: the field's mean cost within 1.2x of the wavefront's.
    assert!(means[0] <= 1.2 * means[1], "{means:?}");
}

/// A 40 x 30 map at 0.25 m, a wall across it at row 15 but for its last four columns.
fn walled_room() -> OccupancyGrid {
    let (w, h) = (40usize, 30usize);
    let mut data = vec![0i8; w * h];
    for x in 0..w - 4 {
        data[15 * w + x] = 100;
    }
    OccupancyGrid {
        info: MapMetaData {
            resolution: 0.25,
            width: w as u32,
            height: h as u32,
            ..Default::default()
        },
        data,
        ..Default::default()
    }
}

/// nav2's navigator beyond one goal, from rclpy: ComputePathThroughPoses over three
/// waypoints is the in-process legs joined as nav2 joins them (each leg from the end of
/// the last, the meeting pose once), and asked again every leg is the kept field; no
/// waypoints is NO_VIAPOINTS_GIVEN; a goal given in `odom` is brought into the map by
/// TF, and one in a frame TF does not know is refused with TF_ERROR and the reason; and
/// a goal on a 1024 x 1024 map cancelled while its field settles is answered and ends
/// cancelled before the settle could have (the answer's time is printed).
#[test]
fn waypoints_frames_and_a_cancel_during_a_large_settle_are_answered_as_nav2s_are() {
    let mut p = Procs::new("nav2-waypoints", 154);
    let ns = format!("{NS}_waypoints");
    let mut planner = p.release_command("planner_node");
    planner.args(["--ros-args", "-r", &format!("__ns:={ns}")]);
    p.spawn("planner", planner);
    let m = walled_room();
    let frame = MapFrame::from_msg(&m, &OccupancyRules::default()).unwrap();
    let xy = |x: f64, y: f64| Pose {
        position: Point { x, y, z: 0.0 },
        ..Default::default()
    };
    let (start, waypoints) = ([0.6, 0.6], [[8.6, 1.4], [9.4, 6.6], [1.1, 6.9]]);
    let quarter = std::f64::consts::FRAC_PI_2;
    let large =
        json!({ "width": 1024, "height": 1024, "resolution": 0.05, "data": vec![0; 1024 * 1024] });
    let request = json!({
        "map": { "width": 40, "height": 30, "resolution": 0.25, "data": m.data },
        "start": start, "waypoints": waypoints,
        "odom": [1.0, 0.5, quarter], "odom_goal": [2.0, 1.0],
        "large": large, "large_start": [0.025, 0.025], "large_goal": [51.175, 51.175],
        "settling_wait": 1.0,
    });
    let r = report(&mut p, "rclpy_nav2_waypoints.py", &ns, request);
    assert_eq!(r["errors"], json!([]), "{r}");
    // The legs in process, joined.
    let params = ShuntingParams::default();
    let plan = |from: Pose, to: Pose| {
        frame
            .plan(
                PlannerKind::Shunting,
                &params,
                &from,
                &to,
                Default::default(),
            )
            .unwrap()
            .1
            .path
    };
    let mut joined: Vec<Value> = Vec::new();
    let mut from = xy(start[0], start[1]);
    for (i, w) in waypoints.iter().enumerate() {
        let leg = plan(from, xy(w[0], w[1]));
        for q in leg.poses.iter().skip(usize::from(i > 0)) {
            joined.push(json!([q.pose.position.x, q.pose.position.y]));
        }
        from = leg.poses.last().unwrap().pose;
    }
    let routes = r["routes"].as_array().unwrap();
    assert_eq!(routes.len(), 2);
    for route in routes {
        assert_eq!(
            (&route["error_code"], &route["error_msg"]),
            (&json!(0), &json!(""))
        );
        assert_eq!(route["path"], json!(joined));
    }
    let log = p.log("planner");
    let legs = |how: &str| {
        log.lines()
            .filter(|l| l.contains("compute_path_through_poses: leg ") && l.contains(how))
            .count()
    };
    assert_eq!(
        (legs("(cold:"), legs("(same map and goal:")),
        (3, 3),
        "{log}"
    );
    assert_eq!(
        r["no_waypoints"],
        json!({ "error_code": 309, "error_msg": "no viapoints given" })
    );
    // (2, 1) in odom, turned a quarter and moved by (1, 0.5): (0, 2.5) in the map.
    let odom = &r["odom_goal"];
    assert_eq!(odom["error_code"], 0, "{odom}");
    let mut goal = xy(0.0, 2.5);
    goal.orientation.z = (quarter / 2.0).sin();
    goal.orientation.w = (quarter / 2.0).cos();
    let want: Vec<Value> = plan(xy(start[0], start[1]), goal)
        .poses
        .iter()
        .map(|q| json!([q.pose.position.x, q.pose.position.y]))
        .collect();
    assert_eq!(odom["path"], json!(want));
    let unknown = &r["unknown_frame"];
    assert_eq!(unknown["error_code"], 202, "{unknown}");
    let why = unknown["error_msg"].as_str().unwrap();
    assert!(why.starts_with("the goal in frame \"nowhere\": "), "{why}");
    // The cancel.
    let cancel = &r["cancel"];
    assert_eq!(
        (&cancel["accepted"], &cancel["canceled"]),
        (&json!(true), &json!(true)),
        "{cancel}"
    );
    let log = p.log("planner");
    // After the large map's settle began: the cancel, and no plan.
    let (_, after) = log
        .split_once("settling: GridBased's shunting field on the 1024 x 1024 map")
        .unwrap_or_else(|| panic!("no settle of the large map: {log}"));
    assert!(after.contains("compute_path_to_pose: cancelled"), "{log}");
    assert!(
        !after.contains("compute_path_to_pose: plan:"),
        "the settle ended first: {log}"
    );
    println!(
        "cancel answered in {:.1} ms",
        cancel["latency_s"].as_f64().unwrap() * 1e3
    );
}
