//! ROS 2 itself as the judge: rclpy 7.1.6 on rmw_fastrtps_cpp (ROS 2 Jazzy's default
//! middleware, from PyPI), looking at the suite as `ros2 node list`, `ros2 topic list -t`,
//! `ros2 service list -t`, `ros2 param` and `ros2 topic echo` do
//! (`tests/interop/rclpy_probe.py`).

use std::collections::BTreeMap;
use std::time::Duration;

use rc_msgs::contract::Contract;
use rc_suite_tests::{Procs, printed_parameters};
use serde_json::Value;

const MINUTE: Duration = Duration::from_secs(60);

/// rclpy's `[kind, value]` for a parameter value as `--print-parameters` prints it.
fn as_rclpy(v: &Value) -> Value {
    match v {
        Value::Bool(b) => serde_json::json!(["bool", b]),
        Value::Number(n) if n.is_f64() => serde_json::json!(["double", n]),
        Value::Number(n) => serde_json::json!(["integer", n]),
        Value::String(s) => serde_json::json!(["string", s]),
        Value::Array(items) if items.iter().all(Value::is_string) => {
            serde_json::json!(["string_array", items])
        }
        other => panic!("no parameter is {other}"),
    }
}

#[test]
fn rclpy_on_fast_dds_sees_the_graph_the_parameters_and_the_topics() {
    let mut p = Procs::new("rclpy", 81);
    p.suite();
    let report = p.dir.join("rclpy.json");
    let mut probe = rc_suite_tests::rclpy("rclpy_probe.py", p.domain);
    probe.arg(&report).args(["world", "decision", "planner"]);
    p.spawn("rclpy", probe);
    let ready = report.with_extension("json.ready");
    p.wait_for_file(&ready, "rclpy", MINUTE);
    let demo = p.dir.join("demo.jsonl");
    let mut cmd = p.command("evolver_node");
    cmd.args(["demo", "--seed", "1", "--json"]).arg(&demo);
    p.run_ok("evolver demo", cmd, MINUTE);
    std::fs::write(report.with_extension("json.stop"), "").unwrap();
    p.wait_for_file(&report, "rclpy", MINUTE);
    let r: Value = serde_json::from_str(&std::fs::read_to_string(&report).unwrap()).unwrap();
    assert_eq!(r["errors"], serde_json::json!([]), "{}", p.log("rclpy"));

    // `ros2 node list`: every node under its name, in the root namespace.
    let nodes = r["graph"]["nodes"].as_array().unwrap();
    for name in ["world", "decision", "planner"] {
        assert!(
            nodes.contains(&serde_json::json!([name, "/"])),
            "{name} not in {nodes:?}"
        );
    }

    // `ros2 topic list -t`: exactly one type per topic (a second type on /clock was
    // ros2-client's own subscription, vendor/README.md).
    for (topic, types) in r["graph"]["topics"].as_object().unwrap() {
        assert_eq!(types.as_array().unwrap().len(), 1, "{topic}: {types}");
    }
    assert_eq!(
        r["graph"]["topics"]["/clock"],
        serde_json::json!(["rosgraph_msgs/msg/Clock"])
    );

    // Every node publishes and subscribes exactly the contract's topics, with their types,
    // besides what every ROS 2 node publishes (/rosout, /parameter_events), the
    // planner's nav2 action, and ROS's TF topics, which the planner reads for the robot's
    // pose as nav2's planner server does. (ros2-client's /clock reader for sim time belongs to the
    // participant, not the node, so the graph lists it under no node.)
    let contract = Contract::get();
    for name in ["world", "decision", "planner"] {
        let by = &r["graph"]["by_node"][name];
        for (role, side) in [("publishes", true), ("subscribes", false)] {
            let mut want: BTreeMap<String, Value> = contract
                .topics
                .iter()
                .filter(|t| {
                    let who = if side { &t.publishers } else { &t.subscribers };
                    who.iter().any(|w| w == name)
                })
                .map(|t| (format!("/{}", t.name), serde_json::json!([t.type_name])))
                .collect();
            if side {
                want.insert(
                    "/rosout".into(),
                    serde_json::json!(["rcl_interfaces/msg/Log"]),
                );
                want.insert(
                    "/parameter_events".into(),
                    serde_json::json!(["rcl_interfaces/msg/ParameterEvent"]),
                );
            } else if name == "planner" {
                use rc_msgs::standard::tf2_msgs::{TF, TF_STATIC};
                for tf in [TF, TF_STATIC] {
                    want.insert(tf.into(), serde_json::json!(["tf2_msgs/msg/TFMessage"]));
                }
            }
            let got: BTreeMap<String, Value> = by[role]
                .as_object()
                .unwrap()
                .iter()
                .filter(|(t, _)| !t.contains("/_action/"))
                .map(|(t, ty)| (t.clone(), ty.clone()))
                .collect();
            assert_eq!(got, want, "{name} {role}");
        }
        // `ros2 service list -t`: the parameter services, with rcl_interfaces' types.
        let services = by["services"].as_object().unwrap();
        for (service, ty) in rc_suite_tests::PARAMETER_SERVICES {
            assert_eq!(
                services[&format!("/{name}/{service}")],
                serde_json::json!([format!("rcl_interfaces/srv/{ty}")]),
                "{name}: {services:?}"
            );
        }
    }

    // `ros2 param list/get/describe/set` on the planner: the declared parameters with the
    // values, types and descriptions it prints, and a change refused with the reason.
    let printed = printed_parameters("planner_node");
    let params = &r["parameters"];
    let listed: Vec<&str> = params["names"]
        .as_array()
        .unwrap()
        .iter()
        .map(|n| n.as_str().unwrap())
        .collect();
    let mut want: Vec<&str> = printed.keys().map(String::as_str).collect();
    let mut sorted = listed.clone();
    sorted.sort();
    want.sort();
    assert_eq!(sorted, want);
    for (name, (value, description)) in &printed {
        assert_eq!(params["values"][name], as_rclpy(value), "{name}");
        // `ros2 param describe`: the line --print-parameters prints, and read only
        // (settings are read at start-up).
        assert_eq!(
            params["descriptors"][name]["description"], *description,
            "{name}"
        );
        assert_eq!(params["descriptors"][name]["read_only"], true, "{name}");
        let type_code = match value {
            Value::Bool(_) => 1,
            Value::Number(n) if n.is_f64() => 3,
            Value::Number(_) => 2,
            Value::Array(_) => 9,
            _ => 4,
        };
        assert_eq!(params["descriptors"][name]["type"], type_code, "{name}");
    }
    assert_eq!(
        params["set"],
        serde_json::json!([[
            false,
            "shunting.a is read at start-up; restart the node with -p shunting.a:=VALUE"
        ]])
    );

    // `ros2 topic echo /clock`: sim time moves with the steps, 100 ms a step, and ends at
    // the demo's total.
    let episodes = rc_suite_tests::json_lines(&demo);
    let steps: u64 = episodes
        .iter()
        .map(|e| e["report"]["steps"].as_u64().unwrap())
        .sum();
    let clock: Vec<u64> = r["clock"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c.as_u64().unwrap())
        .collect();
    assert!(clock.windows(2).all(|w| w[0] <= w[1]), "{clock:?}");
    assert!(clock.iter().all(|c| c % 100_000_000 == 0), "{clock:?}");
    assert_eq!(clock.last().copied(), Some(steps * 100_000_000));
    assert!(clock.len() as u64 > steps / 2, "{} of {steps}", clock.len());

    // /planner/landscape_grid: a standard grid per move, on the world's 20 x 20 geometry.
    let landscapes = r["landscape_grids"].as_array().unwrap();
    assert!(
        landscapes.len() as u64 > steps / 2,
        "{} of {steps}",
        landscapes.len()
    );
    assert!(
        landscapes
            .iter()
            .all(|l| l[0] == "map" && l[1] == 20 && l[2] == 20 && l[3] == 400)
    );

    // /world/animat: markers in frame map; /rosout: each node's start-up line.
    let markers = r["markers"].as_array().unwrap();
    assert!(!markers.is_empty());
    assert!(markers.iter().all(|m| *m == serde_json::json!(["map"])));
    let rosout = r["rosout"].as_array().unwrap();
    assert!(
        rosout.contains(&serde_json::json!(["world", 20, "world ready"])),
        "{rosout:?}"
    );
    for name in ["decision", "planner"] {
        assert!(
            rosout.iter().any(|l| l[0] == name
                && l[1] == 20
                && l[2].as_str().unwrap().starts_with(&format!("{name} ready"))),
            "{name}: {rosout:?}"
        );
    }

    // /world/occupancy is latched: a reader that joins after the demo gets the last grid.
    let grids = r["occupancy"].as_array().unwrap();
    assert_eq!(grids.len(), 1, "{grids:?}");
    let g = &grids[0];
    assert_eq!(
        (g["width"].as_u64(), g["height"].as_u64()),
        (Some(20), Some(20))
    );
    assert_eq!(g["frame"], "map");
    let stamp = g["stamp"].as_u64().unwrap();
    assert!(stamp > 0 && stamp <= steps * 100_000_000, "{stamp}");
    assert_eq!(g["values"], serde_json::json!([0, 50, 100]));
}

#[test]
fn an_rclpy_decision_node_on_rosidl_generated_rc_msgs_plays_as_in_process() {
    let mut p = Procs::new("rclpy-decision", 82);
    for (label, binary) in [("world", "world_node"), ("planner", "planner_node")] {
        let cmd = p.command(binary);
        p.spawn(label, cmd);
    }
    let genome = rc_decision::Genome::bridge_builder();
    let table = p.dir.join("table.json");
    std::fs::write(&table, rc_suite_tests::table_json(&genome)).unwrap();
    let report = p.dir.join("rclpy.json");
    let mut peer = rc_suite_tests::rclpy("rclpy_peer.py", p.domain);
    peer.arg(&table).arg(&report).arg("4");
    p.spawn("rclpy", peer);
    let demo = p.dir.join("demo.jsonl");
    let mut cmd = p.command("evolver_node");
    cmd.args(["demo", "--seed", "1", "--json"])
        .arg(&demo)
        .args([
            "--ros-args",
            "-p",
            "expect_nodes:=2",
            "-p",
            "discovery_timeout_ms:=60000",
        ]);
    p.run_ok("evolver demo", cmd, 2 * MINUTE);
    // rclpy answered every decision request: the episodes are the in-process ones.
    let got = rc_suite_tests::json_lines(&demo);
    assert_eq!(got, rc_suite_tests::demo_lines(&genome, 1));
    p.wait_for_file(&report, "rclpy", MINUTE);
    let r: Value = serde_json::from_str(&std::fs::read_to_string(&report).unwrap()).unwrap();
    // It decoded every rc_msgs topic of the demo with the generated types.
    for topic in [
        "/episode/spec",
        "/episode/result",
        "/world/objects",
        "/world/state",
        "/world/move",
        "/animat/decision",
        "/planner/landscape",
        "/planner/next_cell",
    ] {
        assert!(
            r["received"][topic].as_u64().unwrap_or(0) > 0,
            "nothing decoded on {topic}: {r}"
        );
    }
    assert!(
        r["landscape_cells"]
            .as_array()
            .unwrap()
            .iter()
            .all(|ok| *ok == true)
    );
    // The results it decoded are the episodes the evolver reported, path and events.
    let results = r["results"].as_array().unwrap();
    assert_eq!(results.len(), 4);
    for (res, d) in results.iter().zip(&got) {
        assert_eq!(res["steps"], d["report"]["steps"]);
        assert_eq!(res["bridges"], d["report"]["bridges"]);
        assert_eq!(res["path"], rc_suite_tests::path_pairs(d));
        assert_eq!(
            res["events"].as_array().unwrap().len(),
            d["report"]["events"].as_array().unwrap().len()
        );
    }
    assert_eq!(
        r["decisions_sent"].as_u64().unwrap(),
        r["received"]["/world/state"].as_u64().unwrap()
    );
}

/// Every type's description and RIHS01 hash (`rc_msgs::type_hash`) are the ones ROS 2's
/// rosidl wrote for it: the Jazzy wheels' `.json` for ROS 2's own packages, and rosidl's build of the
/// suite's definitions (tests/interop/build_ros_msgs.sh) for rc_msgs and the copies of
/// map_msgs, tf2_msgs and bond.
#[test]
fn every_type_hash_is_the_one_rosidl_writes() {
    let (venv, built) = (rc_suite_tests::ros_venv(), rc_suite_tests::ros_msgs());
    let mut compared = 0;
    for (ty, _) in rc_msgs::definitions::DEFINITIONS {
        let file = [&venv, &built]
            .iter()
            .map(|root| root.join(format!("share/{}/msg/{}.json", ty.package, ty.name)))
            .find(|f| f.exists())
            .unwrap_or_else(|| panic!("no rosidl description of {ty}"));
        let json: Value = serde_json::from_str(&std::fs::read_to_string(&file).unwrap()).unwrap();
        let want = &json["type_hashes"][0];
        assert_eq!(want["type_name"], ty.to_string(), "{}", file.display());
        assert_eq!(
            rc_msgs::type_hash::type_hash(*ty).unwrap(),
            want["hash_string"].as_str().unwrap(),
            "{ty} ({})",
            file.display()
        );
        // The description itself, default values too (what get_type_description serves).
        assert_eq!(
            serde_json::to_value(rc_msgs::type_hash::type_description(*ty).unwrap()).unwrap(),
            json["type_description_msg"],
            "{ty} ({})",
            file.display()
        );
        compared += 1;
    }
    assert_eq!(compared, rc_msgs::definitions::DEFINITIONS.len());
}
