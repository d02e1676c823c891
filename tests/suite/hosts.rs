//! The suite across hosts: network namespaces joined by a bridge stand in for machines on
//! one LAN (private test addresses, `rc_suite_tests::Hosts`). With
//! `ROS_AUTOMATIC_DISCOVERY_RANGE=SUBNET` on both sides, ROS 2 (rclpy on Fast DDS) on one
//! host sees and reads the suite on another and plans with its planner, and the suite's own nodes work split over
//! three hosts; with the default, loopback only, the other host sees nothing of it.

use std::process::Command;
use std::time::Duration;

use rc_suite_tests::maps::{cell_pose, map_json, map_plan, path_json, random_map, xy};
use rc_suite_tests::{Hosts, Procs};
use serde_json::Value;

const MINUTE: Duration = Duration::from_secs(60);

/// A node binary as [`Procs::command`] starts it, discovering on the subnet.
fn on_subnet(p: &Procs, binary: &str) -> Command {
    let mut cmd = p.command(binary);
    cmd.env("ROS_AUTOMATIC_DISCOVERY_RANGE", "SUBNET");
    cmd
}

/// The node names rclpy on host `k` (subnet discovery) sees within five seconds.
fn seen_from(hosts: &Hosts, k: usize, p: &mut Procs) -> Vec<String> {
    let mut cmd = rc_suite_tests::rclpy("rclpy_list_nodes.py", p.domain);
    cmd.env("ROS_AUTOMATIC_DISCOVERY_RANGE", "SUBNET");
    let out = p.run_ok("rclpy viewer", hosts.on(k, &cmd), MINUTE);
    serde_json::from_slice(&out.stdout).expect("the viewer prints JSON")
}

#[test]
fn a_viewer_on_another_host_sees_the_suite_only_on_the_subnet() {
    if !rc_suite_tests::namespaces_or_skip(
        "a_viewer_on_another_host_sees_the_suite_only_on_the_subnet",
    ) {
        return;
    }
    let hosts = Hosts::new(1, 2);
    let mut p = Procs::new("hosts-viewer", 84);

    // The default, loopback only: the other host sees nothing of the suite.
    let world = p.command("world_node");
    p.spawn("world-loopback", hosts.on(0, &world));
    std::thread::sleep(Duration::from_secs(1));
    let seen = seen_from(&hosts, 1, &mut p);
    assert_eq!(
        seen,
        ["rclpy_viewer"],
        "loopback only, yet seen from the other host"
    );
    p.kill("world-loopback");

    // On the subnet: rclpy on host 1 reads the suite on host 0 while it plays a demo.
    for (label, binary) in [
        ("world", "world_node"),
        ("decision", "decision_node"),
        ("planner", "planner_node"),
    ] {
        let cmd = on_subnet(&p, binary);
        p.spawn(label, hosts.on(0, &cmd));
    }
    let report = p.dir.join("rclpy.json");
    let mut probe = rc_suite_tests::rclpy("rclpy_probe.py", p.domain);
    probe
        .arg(&report)
        .args(["world", "decision", "planner"])
        .env("ROS_AUTOMATIC_DISCOVERY_RANGE", "SUBNET");
    p.spawn("rclpy", hosts.on(1, &probe));
    let ready = report.with_extension("json.ready");
    p.wait_for_file(&ready, "rclpy", MINUTE);
    let demo = p.dir.join("demo.jsonl");
    let mut cmd = on_subnet(&p, "evolver_node");
    cmd.args(["demo", "--seed", "1", "--json"]).arg(&demo);
    p.run_ok("evolver demo", hosts.on(0, &cmd), MINUTE);
    std::fs::write(report.with_extension("json.stop"), "").unwrap();
    p.wait_for_file(&report, "rclpy", MINUTE);
    let r: Value = serde_json::from_str(&std::fs::read_to_string(&report).unwrap()).unwrap();
    assert_eq!(r["errors"], serde_json::json!([]), "{}", p.log("rclpy"));
    assert!(p.finished("rclpy", MINUTE).success(), "{}", p.log("rclpy"));
    let steps: u64 = rc_suite_tests::json_lines(&demo)
        .iter()
        .map(|e| e["report"]["steps"].as_u64().unwrap())
        .sum();
    let clock = r["clock"].as_array().unwrap();
    assert_eq!(
        clock.last().and_then(Value::as_u64),
        Some(steps * 100_000_000)
    );
    assert!(!r["markers"].as_array().unwrap().is_empty());
    let grids = r["occupancy"].as_array().unwrap();
    assert_eq!(grids.len(), 1, "{grids:?}");
    assert_eq!(grids[0]["frame"], "map");
    assert_eq!(
        r["parameters"]["values"]["method"],
        serde_json::json!(["string", "shunting"])
    );

    // And it plans there as RViz and nav2 would: rclpy on host 1 serves a map, sets a start
    // and a goal, and calls ComputePathToPose; both paths are the in-process plan.
    let map = random_map(60, 60, &[(1, 1), (58, 57)]);
    let (start, goal) = (cell_pose(&map, 1, 1), cell_pose(&map, 58, 57));
    let request = serde_json::json!({ "maps": [map_json(
        &map,
        serde_json::json!([{ "start": xy(&start), "goal": xy(&goal), "planner_id": "" }]),
        serde_json::json!([xy(&start), xy(&goal)]),
    )]});
    let (request_path, report_path) = (p.dir.join("request.json"), p.dir.join("plans.json"));
    std::fs::write(&request_path, request.to_string()).unwrap();
    let mut client = rc_suite_tests::rclpy("rclpy_nav2_client.py", p.domain);
    client
        .arg("")
        .arg(&request_path)
        .arg(&report_path)
        .env("ROS_AUTOMATIC_DISCOVERY_RANGE", "SUBNET");
    p.run_ok("rclpy nav2 client", hosts.on(1, &client), 2 * MINUTE);
    let plans: Value =
        serde_json::from_str(&std::fs::read_to_string(&report_path).unwrap()).unwrap();
    assert_eq!(plans["errors"], serde_json::json!([]));
    let want = path_json(
        &map_plan(&map, rc_shunting::PlannerKind::Shunting, &start, &goal)
            .unwrap()
            .1
            .path,
    );
    assert_eq!(plans["action"][0]["path"], want);
    assert_eq!(plans["topic"][0]["path"], want);
}

/// World and planner on one host, decision on another, evolver and recorder on a third:
/// a demo and an evolution over topics as in process, and the bag on the third host holds
/// every episode.
#[test]
fn the_suite_split_over_three_hosts_plays_as_in_process() {
    if !rc_suite_tests::namespaces_or_skip("the_suite_split_over_three_hosts_plays_as_in_process") {
        return;
    }
    let hosts = Hosts::new(2, 3);
    let mut p = Procs::new("hosts-split", 85);
    for (label, binary, host) in [
        ("world", "world_node", 0),
        ("planner", "planner_node", 0),
        ("decision", "decision_node", 1),
    ] {
        let cmd = on_subnet(&p, binary);
        p.spawn(label, hosts.on(host, &cmd));
    }
    let demo = p.dir.join("demo.jsonl");
    let mut cmd = on_subnet(&p, "evolver_node");
    cmd.args(["demo", "--seed", "1", "--json"]).arg(&demo);
    p.run_ok("evolver demo", hosts.on(2, &cmd), 2 * MINUTE);
    assert_eq!(
        rc_suite_tests::json_lines(&demo),
        rc_suite_tests::demo_lines(&rc_decision::Genome::bridge_builder(), 1)
    );

    let bag = p.dir.join("bag");
    let mut recorder = on_subnet(&p, "recorder_node");
    recorder
        .args(["--ros-args", "-p"])
        .arg(format!("out:={}", bag.display()));
    p.spawn("recorder", hosts.on(2, &recorder));
    let run = p.dir.join("evolve.json");
    let mut cmd = on_subnet(&p, "evolver_node");
    cmd.args(["evolve", "--eval", "topics", "--seed", "5"])
        .args(["--max-tournaments", "8", "--json"])
        .arg(&run)
        .args(["--ros-args", "-p", "expect_nodes:=4"])
        .args(rc_suite_tests::SMALL_CONFIG_PARAMETERS);
    let evolved = p.run_ok("evolver evolve", hosts.on(2, &cmd), 2 * MINUTE);
    let got: rc_evolver::evolution::RunResult =
        serde_json::from_str(&std::fs::read_to_string(&run).unwrap()).unwrap();
    assert_eq!(got, rc_suite_tests::in_process_evolution(5, 8));
    let status = p.terminate("recorder", MINUTE);
    assert!(
        status.success(),
        "recorder: {status}\n{}",
        p.log("recorder")
    );
    let bytes = std::fs::read(bag.join("bag_0.mcap")).unwrap();
    let (mut specs, mut results) = (0, 0);
    let info = rc_recorder::for_each_message(&bytes, |topic, _, _, _| match topic {
        "/episode/spec" => specs += 1,
        "/episode/result" => results += 1,
        _ => {}
    });
    assert_eq!(info.stopped, None);
    // Eight tournaments of nine episodes, each started once and again for each re-send
    // (on a busy machine a result can miss its deadline): every spec the evolver says
    // it sent, and every episode finished at least once.
    let log = String::from_utf8_lossy(&evolved.stderr);
    let sent: usize = log
        .lines()
        .find_map(|l| {
            let end = l.find(" specs sent")?;
            l[..end].rsplit(' ').next()?.parse().ok()
        })
        .unwrap_or_else(|| panic!("no specs-sent count in:\n{log}"));
    assert!(sent >= 72, "{log}");
    assert_eq!(specs, sent, "{log}");
    assert!((72..=sent).contains(&results), "{results} results\n{log}");
}
