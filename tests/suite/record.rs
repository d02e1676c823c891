//! Recording: `suite.sh demo` records every topic of its namespace into a rosbag2 bag
//! that the independent readers (rosbags, strict, and mcap + mcap-ros2-support) decode
//! in full, with the counts of metadata.yaml, and whose episode results are the
//! in-process trajectories.

use std::process::Command;
use std::time::Duration;

use rc_suite_tests::{Procs, read_bag};
use rc_world::{EpisodeRules, MapConfig};
use serde_json::Value;

const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/..");

#[test]
fn the_demo_is_recorded_and_the_bag_opens_in_independent_readers() {
    let mut p = Procs::new("record", 141);
    let bag = p.dir.join("demo_bag");
    let mut cmd = Command::new(format!("{ROOT}/launch_scripts/suite.sh"));
    cmd.args([
        "demo",
        "--debug",
        "--no-build",
        "--domain",
        "141",
        "--ns",
        "/rec",
        "--record",
    ])
    .arg(&bag);
    p.run_ok("suite.sh demo", cmd, Duration::from_secs(120));

    let r: Value = read_bag(&bag);
    let meta = r["metadata"].as_object().unwrap();
    for topic in ["state", "move", "objects", "occupancy", "animat"] {
        assert!(
            meta.contains_key(&format!("/rec/world/{topic}")),
            "{meta:?}"
        );
    }
    // Every message the metadata counts, both readers decoded.
    for (topic, n) in meta {
        let n = n.as_u64().unwrap();
        for reader in ["rosbags", "mcap"] {
            assert_eq!(
                r[reader][topic].as_u64().unwrap_or(0),
                n,
                "{reader} on {topic}"
            );
        }
    }
    assert_eq!(r["metadata"]["/rec/episode/result"], 4);
    assert!(r["metadata"]["/rec/planner/landscape"].as_u64().unwrap() > 100);

    // The recorded episodes are the champion's in-process ones (seed 1 instances).
    let results = r["results"].as_array().unwrap();
    let want = rc_suite_tests::demo_in_process(
        &rc_suite_tests::champion(),
        1,
        rc_shunting::PlannerKind::Shunting,
    );
    for ((kind, report, path), rec) in want.iter().zip(results) {
        assert_eq!(rec["path"], rc_suite_tests::path_json(path), "{kind:?}");
        assert_eq!(rec["steps"], report.steps);
    }
}

#[test]
fn a_killed_recorder_loses_at_most_its_flush_interval_and_recover_salvages_the_bag() {
    let mut p = Procs::new("kill-recorder", 142);
    p.suite();
    let bag = p.dir.join("killed");
    let mut rec = p.command("recorder_node");
    rec.args(["--ros-args", "-p", "flush_ms:=200", "-p"])
        .arg(format!("out:={}", bag.display()));
    p.spawn("recorder", rec);
    let mut evolve = p.command("evolver_node");
    evolve
        .args([
            "evolve",
            "--eval",
            "topics",
            "--seed",
            "2",
            "--max-tournaments",
            "100000",
        ])
        .args(["--ros-args", "-p", "expect_nodes:=4"]);
    p.spawn("evolver", evolve);
    let deadline = std::time::Instant::now() + Duration::from_secs(60);
    while !p.log("evolver").contains("evolving seed 2") {
        assert!(
            std::time::Instant::now() < deadline,
            "no run:\n{}",
            p.log("evolver")
        );
        std::thread::sleep(Duration::from_millis(20));
    }
    std::thread::sleep(Duration::from_millis(2500));
    p.kill("recorder");
    let killed_ns = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .unwrap()
        .as_nanos() as u64;
    p.kill("evolver");

    // metadata.yaml was rewritten whole at every flush: it is valid YAML naming the file.
    let meta = std::fs::read_to_string(bag.join("metadata.yaml")).unwrap();
    assert!(
        meta.starts_with("rosbag2_bagfile_information:\n  version: 8\n"),
        "{meta}"
    );
    assert!(meta.contains("killed_0.mcap"));

    // The truncated file: `bag info` reads what it can, says it is damaged, and exits 2.
    let info = Command::new(rc_suite_tests::bin("bag"))
        .arg("info")
        .arg(&bag)
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&info.stdout);
    assert!(
        info.status.code() == Some(2) && text.contains("damaged:"),
        "{text}"
    );

    let fixed = p.dir.join("fixed");
    let out = Command::new(rc_suite_tests::bin("bag"))
        .arg("recover")
        .arg(&bag)
        .arg(&fixed)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let r: Value = read_bag(&fixed);
    let total: u64 = r["metadata"]
        .as_object()
        .unwrap()
        .values()
        .map(|v| v.as_u64().unwrap())
        .sum();
    let decoded: u64 = r["rosbags"]
        .as_object()
        .unwrap()
        .values()
        .map(|v| v.as_u64().unwrap())
        .sum();
    assert!(total > 1000, "{total} messages recovered");
    assert_eq!(decoded, total);
    // Lost: at most the flush interval (200 ms), plus slack for a loaded machine (the
    // kill landing, the timer firing late while the other tests run).
    let last = r["last_log_ns"].as_u64().unwrap();
    let lost_ms = killed_ns.saturating_sub(last) / 1_000_000;
    assert!(
        lost_ms <= 200 + 500,
        "the last recovered message is {lost_ms} ms before the kill"
    );
}

#[test]
fn the_committed_sample_opens_in_independent_readers() {
    let bag = format!("{ROOT}/bags/sample");
    let r: Value = read_bag(std::path::Path::new(&bag));
    let meta = r["metadata"].as_object().unwrap();
    assert!(meta.len() >= 12, "{meta:?}");
    for (topic, n) in meta {
        for reader in ["rosbags", "mcap"] {
            assert_eq!(
                r[reader][topic].as_u64().unwrap_or(0),
                n.as_u64().unwrap(),
                "{reader} {topic}"
            );
        }
    }
    // A champion building a bridge on map 3 and crossing the Fig. 5 map.
    let results = r["results"].as_array().unwrap();
    assert_eq!(results.len(), 4);
    assert!(results.iter().all(|x| x["outcome"] == 0), "{results:?}");
}

#[test]
fn replaying_the_recorded_decisions_in_process_gives_the_recorded_trajectories() {
    use rc_core::Action;
    use rc_episode::wire::instance_from_spec;
    use rc_lattice::Cell;
    use rc_msgs::rc::{Decision, EpisodeResult, EpisodeSpec, NextCell};
    use rc_shunting::{Shunting, next_cell};
    use rc_world::{Episode, Request};
    use std::collections::HashMap;

    let bytes = std::fs::read(format!("{ROOT}/bags/sample/sample_0.mcap")).unwrap();
    let mut specs: Vec<EpisodeSpec> = Vec::new();
    let mut decisions: HashMap<(u64, u32), Decision> = HashMap::new();
    let mut moves: HashMap<(u64, u32), NextCell> = HashMap::new();
    let mut results: Vec<EpisodeResult> = Vec::new();
    let info = rc_recorder::for_each_message(&bytes, |_, ty, _, cdr| match ty {
        "rc_msgs/msg/EpisodeSpec" => specs.push(rc_msgs::cdr::from_cdr(cdr).unwrap()),
        "rc_msgs/msg/Decision" => {
            let d: Decision = rc_msgs::cdr::from_cdr(cdr).unwrap();
            decisions.insert((d.episode_id, d.seq), d);
        }
        "rc_msgs/msg/NextCell" => {
            let n: NextCell = rc_msgs::cdr::from_cdr(cdr).unwrap();
            moves.insert((n.episode_id, n.seq), n);
        }
        "rc_msgs/msg/EpisodeResult" => results.push(rc_msgs::cdr::from_cdr(cdr).unwrap()),
        _ => {}
    });
    assert!(info.stopped.is_none());
    assert_eq!(results.len(), 4);
    let c = MapConfig::default();
    let params = rc_shunting::ShuntingParams::default();
    let net = Shunting::new(c.width, c.height, params).unwrap();
    for result in &results {
        let spec = specs
            .iter()
            .find(|s| s.episode_id == result.episode_id)
            .unwrap();
        let instance = instance_from_spec(spec, &c).unwrap();
        let mut ep = Episode::new(&instance, EpisodeRules::with_limit(spec.step_limit));
        let mut path = vec![ep.position()];
        let mut seq = 0u32;
        let mut last: Option<Decision> = None;
        loop {
            match ep.request() {
                Request::Decide(_) => {
                    let d = decisions[&(result.episode_id, seq)].clone();
                    let action = match d.action {
                        1 => Action::PickUp,
                        -1 => Action::PutDown,
                        _ => Action::None,
                    };
                    ep.decide(action).unwrap();
                    last = Some(d);
                }
                Request::Move => {
                    let d = last.as_ref().unwrap();
                    let iota = rc_core::ClassIota {
                        resource: rc_core::Iota::from_value(d.iota_resource).unwrap(),
                        stone: rc_core::Iota::from_value(d.iota_stone).unwrap(),
                        water: rc_core::Iota::from_value(d.iota_water).unwrap(),
                        trap: rc_core::Iota::from_value(d.iota_trap).unwrap(),
                    };
                    let mut land = net.landscape();
                    net.settle(
                        &rc_planner::inputs_from_grid(ep.grid(), &iota, net.params()),
                        &mut land,
                    );
                    let draw = rc_shunting::tie_draw(spec.tie_seed, ep.step());
                    let to = next_cell(&land, ep.position(), &params, draw);
                    let recorded = &moves[&(result.episode_id, seq)];
                    assert_eq!(
                        Cell::new(recorded.x, recorded.y),
                        to,
                        "episode {} seq {seq}",
                        result.episode_id
                    );
                    ep.move_to(to).unwrap();
                    path.push(to);
                }
                Request::Done(_) => break,
            }
            seq += 1;
        }
        let recorded: Vec<Cell> = result
            .path_x
            .iter()
            .zip(&result.path_y)
            .map(|(&x, &y)| Cell::new(x, y))
            .collect();
        assert_eq!(path, recorded, "episode {}", result.episode_id);
        assert_eq!(ep.step(), result.steps);
    }
}

#[test]
fn bag_play_republishes_the_sample_and_a_recorder_gets_it_all_back() {
    let mut p = Procs::new("play", 143);
    let again = p.dir.join("again");
    let mut rec = p.command("recorder_node");
    rec.args(["--ros-args", "-p"])
        .arg(format!("out:={}", again.display()));
    p.spawn("recorder", rec);
    let mut play = p.command("bag");
    play.args(["play", "--rate", "20", "--wait-ms", "1500"])
        .arg(format!("{ROOT}/bags/sample"));
    let out = p.run_ok("bag play", play, Duration::from_secs(60));
    assert!(String::from_utf8_lossy(&out.stdout).contains("played in"));
    std::thread::sleep(Duration::from_millis(300));
    let status = p.terminate("recorder", Duration::from_secs(10));
    assert!(status.success());
    let count = |bag: &std::path::Path| -> std::collections::BTreeMap<String, u64> {
        let file = std::fs::read_dir(bag)
            .unwrap()
            .map(|e| e.unwrap().path())
            .find(|p| p.extension().is_some_and(|x| x == "mcap"))
            .unwrap();
        let info = rc_recorder::read_info(&std::fs::read(file).unwrap());
        info.topics
            .into_iter()
            .filter(|t| t.name != "/rosout" && t.messages > 0)
            .map(|t| (t.name, t.messages))
            .collect()
    };
    let original = count(std::path::Path::new(&format!("{ROOT}/bags/sample")));
    assert_eq!(count(&again), original);
}

#[test]
fn bag_export_draws_every_step_of_an_episode() {
    let p = Procs::new("export", 144);
    let out = p.dir.join("frames");
    let run = Command::new(rc_suite_tests::bin("bag"))
        .args(["export", "--episode", "3", "--out"])
        .arg(&out)
        .arg(format!("{ROOT}/bags/sample"))
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    // Map 3 in the sample: 48 moves, a frame each, and the final picture.
    let mut names: Vec<String> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    names.sort();
    assert_eq!(names.len(), 49);
    assert_eq!(
        (names[0].as_str(), names[47].as_str(), names[48].as_str()),
        ("final.png", "step_046.png", "step_047.png")
    );
    for name in ["final.png", "step_000.png"] {
        let png = std::fs::read(out.join(name)).unwrap();
        assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
        let width = u32::from_be_bytes(png[16..20].try_into().unwrap());
        let height = u32::from_be_bytes(png[20..24].try_into().unwrap());
        assert_eq!((width, height), (2 * 20 * 22 + 10, 20 * 22), "{name}");
    }
    let bad = Command::new(rc_suite_tests::bin("bag"))
        .args(["export", "--episode", "9", "--out"])
        .arg(&out)
        .arg(format!("{ROOT}/bags/sample"))
        .output()
        .unwrap();
    assert!(!bad.status.success());
    assert!(String::from_utf8_lossy(&bad.stderr).contains("no episode 9: the bag has 4"));
}

/// The Foxglove layout of the docs (`docs/foxglove/river-crossing.json`) names only what
/// the committed sample holds, each topic in a panel that draws its type, each 3D panel
/// in the frame the grids and markers are in and centred on the world; and its tree
/// holds exactly the panels it configures. (Foxglove itself is not run here: this is
/// what can go wrong in the file without it.)
#[test]
fn the_foxglove_layout_shows_what_the_sample_holds() {
    use rc_msgs::standard::nav_msgs::OccupancyGrid;
    use rc_msgs::standard::visualization_msgs::MarkerArray;
    use std::collections::{BTreeMap, BTreeSet};

    let layout: Value = serde_json::from_str(
        &std::fs::read_to_string(format!("{ROOT}/docs/foxglove/river-crossing.json")).unwrap(),
    )
    .unwrap();
    let bytes = std::fs::read(format!("{ROOT}/bags/sample/sample_0.mcap")).unwrap();
    let mut types = BTreeMap::new();
    let mut frames = BTreeMap::<String, BTreeSet<String>>::new();
    let mut grid_size = BTreeSet::new();
    rc_recorder::for_each_message(&bytes, |topic, ty, _, cdr| {
        types.insert(topic.to_string(), ty.to_string());
        let frame = match ty {
            "nav_msgs/msg/OccupancyGrid" => {
                let g: OccupancyGrid = rc_msgs::cdr::from_cdr(cdr).unwrap();
                grid_size.insert((g.info.width, g.info.height, g.info.resolution.to_bits()));
                g.header.frame_id
            }
            "visualization_msgs/msg/MarkerArray" => {
                let m: MarkerArray = rc_msgs::cdr::from_cdr(cdr).unwrap();
                m.markers
                    .into_iter()
                    .map(|m| m.header.frame_id)
                    .next()
                    .unwrap_or_default()
            }
            _ => return,
        };
        frames.entry(topic.to_string()).or_default().insert(frame);
    });
    let (w, h, res) = *grid_size.iter().next().unwrap();
    assert_eq!(grid_size.len(), 1, "one grid geometry: {grid_size:?}");
    let res = f64::from(f32::from_bits(res));
    let centre = vec![w as f64 * res / 2.0, h as f64 * res / 2.0, 0.0];

    fn leaves(node: &Value, out: &mut Vec<String>) {
        match node {
            Value::String(id) => out.push(id.clone()),
            Value::Object(split) => {
                leaves(&split["first"], out);
                leaves(&split["second"], out);
            }
            other => panic!("not a layout node: {other}"),
        }
    }
    let mut placed = Vec::new();
    leaves(&layout["layout"], &mut placed);
    let configs = layout["configById"].as_object().unwrap();
    assert_eq!(
        placed.iter().collect::<BTreeSet<_>>(),
        configs.keys().collect::<BTreeSet<_>>()
    );
    assert_eq!(placed.len(), configs.len(), "a panel placed twice");

    let type_of = |topic: &str| {
        types
            .get(topic)
            .unwrap_or_else(|| panic!("the layout names {topic}, which the sample lacks"))
            .as_str()
    };
    let mut shown = BTreeSet::new();
    for (id, config) in configs {
        let (panel, _) = id.split_once('!').expect("Foxglove ids are Type!id");
        match panel {
            "3D" => {
                let offset: Vec<f64> =
                    serde_json::from_value(config["cameraState"]["targetOffset"].clone()).unwrap();
                assert_eq!(offset, centre, "{id}: the camera on the world's centre");
                for topic in config["topics"].as_object().unwrap().keys() {
                    let ty = type_of(topic);
                    assert!(
                        ty == "nav_msgs/msg/OccupancyGrid"
                            || ty == "visualization_msgs/msg/MarkerArray",
                        "{id}: {topic} is {ty}, which the 3D panel does not draw"
                    );
                    assert_eq!(
                        frames[topic],
                        BTreeSet::from([config["followTf"].as_str().unwrap().to_string()]),
                        "{id}: {topic}'s frame"
                    );
                    shown.insert(topic.clone());
                }
            }
            "StateTransitions" => {
                for path in config["paths"].as_array().unwrap() {
                    let (topic, field) = path["value"].as_str().unwrap().split_once('.').unwrap();
                    let ty = type_of(topic);
                    let name = ty.strip_prefix("rc_msgs/msg/").expect("one of ours");
                    let msg =
                        std::fs::read_to_string(format!("{ROOT}/msgs/rc_msgs/msg/{name}.msg"))
                            .unwrap();
                    assert!(
                        msg.lines()
                            .any(|l| l.split_whitespace().nth(1) == Some(field)),
                        "{id}: {ty} has no field {field}"
                    );
                    shown.insert(topic.to_string());
                }
            }
            "RawMessages" => {
                let topic = config["topicPath"].as_str().unwrap();
                type_of(topic);
                shown.insert(topic.to_string());
            }
            "RosOut" => assert_eq!(type_of("/rosout"), "rcl_interfaces/msg/Log"),
            other => panic!("{id}: {other} is not a panel this layout is meant to use"),
        }
    }
    // Map, animat and landscape are in place.
    for topic in [
        "/world/occupancy",
        "/world/animat",
        "/planner/landscape_grid",
    ] {
        assert!(shown.contains(topic), "{topic} is in no panel");
    }
}
