//! The planner node where nav2's `planner_server` stands, driven as nav2 drives it, from
//! rclpy on Fast DDS (ROS 2's default middleware): `tests/interop/`.

use std::time::Duration;

use rc_suite_tests::Procs;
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
    let mut planner = p.command("planner_node");
    planner.args([
        "--ros-args",
        "-r",
        &format!("__ns:={NS}"),
        "-r",
        "__node:=planner_server",
        "-p",
        "managed:=true",
    ]);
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
    let mut planner = p.command("planner_node");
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
