//! ROS 2's own `ros2` command (ros2cli 0.32.2 from its jazzy tag, carried in
//! tests/interop/ros2_tools, on rclpy and rmw_fastrtps_cpp) against the suite's nodes:
//! what a ROS 2 user types first, judged by a tool nobody here wrote. Each command runs
//! without the ros2 daemon (`--no-daemon` where it has one), so that nothing outlives
//! the test, and again until discovery has shown it what it looks for.

use std::collections::{BTreeMap, BTreeSet};
use std::time::{Duration, Instant};

use rc_msgs::contract::Contract;
use rc_suite_tests::{Procs, bin, printed_parameters, ros2};

const MINUTE: Duration = Duration::from_secs(60);

/// `ros2 ARGS`, again until it exits 0 and its output satisfies `done`, within `limit`;
/// its output.
fn ros2_until(
    p: &mut Procs,
    args: &[&str],
    done: impl Fn(&str) -> bool,
    limit: Duration,
) -> String {
    p.ros2_until(args, done, limit).0
}

/// `ros2 ARGS`, again until it exits 0, within a minute; what it printed.
fn ros2_ok(p: &mut Procs, args: &[&str]) -> String {
    ros2_printed(p, args).0
}

/// `ros2 ARGS`, again until it exits 0, within a minute; what it printed on stdout and
/// on stderr.
fn ros2_printed(p: &mut Procs, args: &[&str]) -> (String, String) {
    p.ros2_until(args, |_| true, MINUTE)
}

/// The sections of `ros2 node info` (`Subscribers`, `Publishers`, `Service Servers`,
/// ...), each a map of name to type.
fn node_info(text: &str) -> BTreeMap<String, BTreeMap<String, String>> {
    let mut sections: BTreeMap<String, BTreeMap<String, String>> = BTreeMap::new();
    let mut current = None;
    for line in text.lines() {
        if let Some(section) = line.strip_prefix("  ").and_then(|l| l.strip_suffix(':'))
            && !section.starts_with(' ')
        {
            current = Some(section.to_string());
            sections.entry(section.to_string()).or_default();
            continue;
        }
        if let (Some(section), Some((name, ty))) = (&current, line.trim().split_once(": ")) {
            sections
                .get_mut(section)
                .unwrap()
                .insert(name.to_string(), ty.to_string());
        }
    }
    sections
}

/// What the contract (`msgs/topics.json`) says `node` publishes (`publishers`) or
/// subscribes, as `ros2 node info` names them, with ROS 2's own topics every node has.
fn contract_topics(node: &str, publishes: bool) -> BTreeMap<String, String> {
    let mut want: BTreeMap<String, String> = Contract::get()
        .topics
        .iter()
        .filter(|t| {
            let who = if publishes {
                &t.publishers
            } else {
                &t.subscribers
            };
            who.iter().any(|w| w == node)
        })
        .map(|t| (format!("/{}", t.name), t.type_name.clone()))
        .collect();
    if publishes {
        want.insert("/rosout".into(), "rcl_interfaces/msg/Log".into());
        want.insert(
            "/parameter_events".into(),
            "rcl_interfaces/msg/ParameterEvent".into(),
        );
    } else if node == "planner" {
        // The robot's pose for nav2's `use_start: false`, as nav2's planner server reads it.
        for tf in ["/tf", "/tf_static"] {
            want.insert(tf.into(), "tf2_msgs/msg/TFMessage".into());
        }
    }
    want
}

/// What `ros2 node info` must show of `node`, by section.
fn expected_info(node: &str) -> BTreeMap<String, BTreeMap<String, String>> {
    let mut services: BTreeMap<String, String> = rc_suite_tests::PARAMETER_SERVICES
        .iter()
        .map(|(s, t)| (format!("/{node}/{s}"), format!("rcl_interfaces/srv/{t}")))
        .collect();
    services.insert(
        format!("/{node}/get_type_description"),
        "type_description_interfaces/srv/GetTypeDescription".into(),
    );
    let actions: BTreeMap<String, String> = if node == "planner" {
        [
            ("/compute_path_through_poses", "ComputePathThroughPoses"),
            ("/compute_path_to_pose", "ComputePathToPose"),
        ]
        .iter()
        .map(|(a, t)| (a.to_string(), format!("nav2_msgs/action/{t}")))
        .collect()
    } else {
        BTreeMap::new()
    };
    BTreeMap::from([
        ("Publishers".to_string(), contract_topics(node, true)),
        ("Subscribers".to_string(), contract_topics(node, false)),
        ("Service Servers".to_string(), services),
        ("Action Servers".to_string(), actions),
    ])
}

/// How many of the three nodes publish and subscribe `topic`.
fn endpoints(topic: &str) -> (usize, usize) {
    let count = |publishes| {
        ["world", "decision", "planner"]
            .iter()
            .filter(|n| contract_topics(n, publishes).contains_key(topic))
            .count()
    };
    (count(true), count(false))
}

#[test]
fn ros2_node_topic_and_service_commands_see_the_suite_as_the_contract_says() {
    let mut p = Procs::new("ros2-cli-graph", 155);
    p.suite();
    let nodes = ros2_until(
        &mut p,
        &["node", "list", "--no-daemon"],
        |t| t.lines().count() == 3,
        MINUTE,
    );
    assert_eq!(nodes, "/decision\n/planner\n/world\n");

    // `ros2 node info`: each node's topics are the contract's, with their types; the
    // parameter services of every node; nav2's two actions on the planner. (Again until
    // the fresh process has discovered all of them.)
    for node in ["world", "decision", "planner"] {
        let want = expected_info(node);
        let text = ros2_until(
            &mut p,
            &["node", "info", &format!("/{node}"), "--no-daemon"],
            |t| {
                let info = node_info(t);
                want.iter()
                    .all(|(section, entries)| info.get(section) == Some(entries))
            },
            MINUTE,
        );
        let info = node_info(&text);
        for (section, entries) in &want {
            assert_eq!(&info[section], entries, "{node} {section}:\n{text}");
        }
    }

    // `ros2 topic list -t`: the union of the above, one type a topic.
    let mut want = BTreeMap::new();
    for node in ["world", "decision", "planner"] {
        want.extend(contract_topics(node, true));
        want.extend(contract_topics(node, false));
    }
    let topic_list = |t: &str| -> BTreeMap<String, String> {
        t.lines()
            .filter_map(|l| {
                let (name, ty) = l.split_once(' ')?;
                Some((name.to_string(), ty.trim_matches(['[', ']']).to_string()))
            })
            .collect()
    };
    let text = ros2_until(
        &mut p,
        &["topic", "list", "-t", "--no-daemon"],
        |t| topic_list(t) == want,
        MINUTE,
    );
    let listed = topic_list(&text);
    assert_eq!(listed, want);

    // `ros2 topic info -v`: each writer's QoS as the contract gives it.
    let contract = Contract::get();
    for key in ["occupancy", "objects", "next_cell", "plan"] {
        let t = contract.topics.iter().find(|t| t.key == key).unwrap();
        let topic = format!("/{}", t.name);
        let text = ros2_until(
            &mut p,
            &["topic", "info", "-v", &topic, "--no-daemon"],
            |text| text.contains("Publisher count: 1\n"),
            MINUTE,
        );
        assert!(text.contains(&format!("Type: {}\n", t.type_name)), "{text}");
        let reliability = format!("{:?}", t.qos.reliability).to_uppercase();
        let durability = match format!("{:?}", t.qos.durability).as_str() {
            "TransientLocal" => "TRANSIENT_LOCAL".to_string(),
            d => d.to_uppercase(),
        };
        assert!(
            text.contains(&format!("  Reliability: {reliability}\n")),
            "{key}: {text}"
        );
        assert!(
            text.contains(&format!("  Durability: {durability}\n")),
            "{key}: {text}"
        );
    }

    // `ros2 topic info -v` of every topic: each endpoint, the suite's and ROS 2's own,
    // announces its type's RIHS01 hash (rc_msgs::type_hash, the one rosidl computes).
    // All at once, one ros2 process a topic; again, one by one, where a process had not
    // yet discovered every endpoint of the three nodes.
    let complete = |topic: &str, text: &str| {
        let count = |label: &str| {
            text.lines()
                .find_map(|l| l.strip_prefix(label)?.trim().parse::<usize>().ok())
                .unwrap_or(0)
        };
        let (publishers, subscribers) = endpoints(topic);
        let hashes = text
            .lines()
            .filter(|l| l.starts_with("Topic type hash: "))
            .count();
        count("Publisher count:") >= publishers
            && count("Subscription count:") >= subscribers
            && hashes == count("Publisher count:") + count("Subscription count:")
    };
    let infos: Vec<(String, String, std::process::Child)> = listed
        .iter()
        .map(|(topic, ty)| {
            let child = ros2(p.domain)
                .args(["topic", "info", "-v", topic, "--no-daemon"])
                .stdout(std::process::Stdio::piped())
                .stderr(std::process::Stdio::null())
                .spawn()
                .expect("ros2 runs");
            (topic.clone(), ty.clone(), child)
        })
        .collect();
    for (topic, ty, child) in infos {
        let out = child.wait_with_output().expect("ros2 topic info ends");
        let mut text = String::from_utf8_lossy(&out.stdout).into_owned();
        if !complete(&topic, &text) {
            text = ros2_until(
                &mut p,
                &["topic", "info", "-v", &topic, "--no-daemon"],
                |t| complete(&topic, t),
                MINUTE,
            );
        }
        let want = rc_msgs::definitions::MessageType::parse(&ty)
            .and_then(|t| rc_msgs::type_hash::type_hash(t).ok())
            .unwrap_or_else(|| panic!("{ty} is not a type of msgs/"));
        let hashes: Vec<&str> = text
            .lines()
            .filter_map(|l| l.strip_prefix("Topic type hash: "))
            .collect();
        assert!(
            hashes.iter().all(|h| *h == want),
            "{topic}: not {want}:\n{text}"
        );
    }

    // `<node>/get_type_description` (REP 2011), asked with `ros2 service call`: the
    // planner describes the type of its answers by its hash, with the sources.
    let next_cell = rc_msgs::definitions::MessageType::parse("rc_msgs/msg/NextCell").unwrap();
    let hash = rc_msgs::type_hash::type_hash(next_cell).unwrap();
    let request = format!("{{type_hash: {hash}, include_type_sources: true}}");
    let answer = ros2_ok(
        &mut p,
        &[
            "service",
            "call",
            "/planner/get_type_description",
            "type_description_interfaces/srv/GetTypeDescription",
            &request,
        ],
    );
    assert!(answer.contains("successful=True"), "{answer}");
    assert!(
        answer.contains("type_name='rc_msgs/msg/NextCell', fields=["),
        "{answer}"
    );
    assert!(
        answer.contains("encoding='msg'") && answer.contains("uint32 seq"),
        "{answer}"
    );

    // `ros2 service list -t` has the parameter services of the three nodes (and
    // the planner's actions' services, which it hides).
    let services = ros2_ok(&mut p, &["service", "list", "-t", "--no-daemon"]);
    for node in ["world", "decision", "planner"] {
        assert!(
            services.contains(&format!(
                "/{node}/get_parameters [rcl_interfaces/srv/GetParameters]\n"
            )),
            "{services}"
        );
    }
    assert!(!services.contains("_action"), "{services}");

    // `ros2 action list -t` and `ros2 action info`.
    let actions = ros2_ok(&mut p, &["action", "list", "-t"]);
    assert_eq!(
        actions,
        "/compute_path_through_poses [nav2_msgs/action/ComputePathThroughPoses]\n\
         /compute_path_to_pose [nav2_msgs/action/ComputePathToPose]\n"
    );
    let info = ros2_ok(&mut p, &["action", "info", "/compute_path_to_pose"]);
    assert_eq!(
        info,
        "Action: /compute_path_to_pose\nAction clients: 0\nAction servers: 1\n    /planner\n"
    );

    // A late joiner's `ros2 topic echo --once` gets the world's last occupancy grid
    // (transient local) once an episode has run.
    let mut demo = p.command("evolver_node");
    demo.args(["demo", "--seed", "1"]);
    p.run_ok("evolver demo", demo, MINUTE);
    let grid = ros2_ok(
        &mut p,
        &[
            "topic",
            "echo",
            "--once",
            "--field",
            "info.width",
            "/world/occupancy",
        ],
    );
    assert_eq!(
        grid,
        format!("{}\n---\n", rc_world::MapConfig::default().width)
    );
}

#[test]
fn ros2_param_reads_every_parameter_and_is_refused_a_change_with_the_reason() {
    let mut p = Procs::new("ros2-cli-param", 156);
    let planner = p.command("planner_node");
    p.spawn("planner", planner);
    let printed = printed_parameters("planner_node");
    let names = ros2_until(
        &mut p,
        &["param", "list", "/planner", "--no-daemon"],
        |t| !t.is_empty(),
        MINUTE,
    );
    let listed: BTreeSet<&str> = names.lines().map(str::trim).collect();
    let want: BTreeSet<&str> = printed.keys().map(String::as_str).collect();
    assert!(want.contains("use_sim_time"));
    assert_eq!(listed, want);

    let got = ros2_ok(
        &mut p,
        &["param", "get", "/planner", "method", "--no-daemon"],
    );
    assert_eq!(got, "String value is: shunting\n");
    let text = ros2_ok(
        &mut p,
        &[
            "param",
            "describe",
            "/planner",
            "grid.costmap",
            "--no-daemon",
        ],
    );
    let (_, description) = &printed["grid.costmap"];
    assert_eq!(
        text,
        format!(
            "Parameter name: grid.costmap\n  Type: boolean\n  Description: {description}\n  \
             Constraints:\n    Read only: true\n"
        )
    );
    // (ros2param says so on stderr, and exits 0.)
    let (_, set) = ros2_printed(
        &mut p,
        &[
            "param",
            "set",
            "/planner",
            "method",
            "wavefront",
            "--no-daemon",
        ],
    );
    assert_eq!(
        set,
        "Setting parameter failed: method is read at start-up; restart the node with -p method:=VALUE\n"
    );
    // ROS 2's own too (the node reads /clock, or not, from the start).
    let (_, set) = ros2_printed(
        &mut p,
        &[
            "param",
            "set",
            "/planner",
            "use_sim_time",
            "true",
            "--no-daemon",
        ],
    );
    assert_eq!(
        set,
        "Setting parameter failed: use_sim_time is read at start-up; restart the node with -p use_sim_time:=VALUE\n"
    );

    // `ros2 param dump` writes a params file that the node reads back as it was.
    let dump = ros2_ok(&mut p, &["param", "dump", "/planner", "--no-daemon"]);
    let file = p.dir.join("planner.yaml");
    std::fs::write(&file, &dump).unwrap();
    let out = std::process::Command::new(bin("planner_node"))
        .arg("--print-parameters")
        .args(["--ros-args", "--params-file"])
        .arg(&file)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}\n{dump}",
        String::from_utf8_lossy(&out.stderr)
    );
    let plain = std::process::Command::new(bin("planner_node"))
        .arg("--print-parameters")
        .output()
        .unwrap();
    assert_eq!(
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&plain.stdout),
        "{dump}"
    );
}

/// A 4 x 3 map with a wall across its middle row but for its last cell, as `ros2 topic
/// pub` takes it (YAML), and a start and a goal on either side of the wall.
const MAP_YAML: &str = "{header: {frame_id: map}, info: {resolution: 1.0, width: 4, height: 3}, \
    data: [0, 0, 0, 0, 100, 100, 100, 0, 0, 0, 0, 0]}";
const START_YAML: &str =
    "{header: {frame_id: map}, pose: {position: {x: 0.5, y: 0.5}, orientation: {w: 1.0}}}";
const GOAL_YAML: &str =
    "{header: {frame_id: map}, pose: {position: {x: 0.5, y: 2.5}, orientation: {w: 1.0}}}";

/// `ros2 topic pub --once` of `yaml` on `topic`, reliable and with `durability`, or best
/// effort, as a user sends a map, a start or a goal from a terminal: a fresh writer that
/// writes once the moment it matches the planner, and exits.
fn pub_once(topic: &str, ty: &str, yaml: &str, reliable: bool, durability: &str) -> Vec<String> {
    let reliability = if reliable { "reliable" } else { "best_effort" };
    [
        "topic",
        "pub",
        "--once",
        "--qos-reliability",
        reliability,
        "--qos-durability",
        durability,
        topic,
        ty,
        yaml,
    ]
    .map(String::from)
    .to_vec()
}

/// The map and the start for [`MAP_YAML`], as `ros2 topic pub --once` sends them:
/// reliable and transient local, as the planner reads them.
fn map_and_start() -> [Vec<String>; 2] {
    let latched = |topic, ty, yaml| pub_once(topic, ty, yaml, true, "transient_local");
    [
        latched("/map", "nav_msgs/msg/OccupancyGrid", MAP_YAML),
        latched(
            "/planner/start",
            "geometry_msgs/msg/PoseStamped",
            START_YAML,
        ),
    ]
}

/// One plan asked of a fresh planner by `ros2 topic pub --once` alone: the map and the
/// start (reliable, transient local, as the planner reads them), then the goal, best
/// effort or reliable. Whether the planner planned, or what it said instead.
fn one_shot_plan(p: &mut Procs, trial: usize, reliable_goal: bool) -> Result<(), String> {
    let label = format!("planner-{trial}");
    let planner = p.command("planner_node");
    p.spawn(&label, planner);
    let sends = map_and_start();
    // The map and the start at once, each from its own process.
    let mut children: Vec<std::process::Child> = sends
        .iter()
        .map(|args| {
            ros2(p.domain)
                .args(args)
                .stdout(std::process::Stdio::null())
                .stderr(std::process::Stdio::null())
                .spawn()
                .expect("ros2 runs")
        })
        .collect();
    let start = Instant::now();
    while children.iter_mut().any(|c| c.try_wait().unwrap().is_none()) {
        if start.elapsed() > MINUTE {
            children.iter_mut().for_each(|c| {
                c.kill().ok();
                c.wait().ok();
            });
            panic!(
                "`ros2 topic pub --once` of the map and start did not end within a minute\n{}",
                p.log(&label)
            );
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    let taken = |log: &str| log.contains("map: 4 x 3 cells");
    let until = Instant::now() + Duration::from_secs(20);
    while !taken(&p.log(&label)) && Instant::now() < until {
        std::thread::sleep(Duration::from_millis(20));
    }
    let log = p.log(&label);
    if !taken(&log) {
        p.kill(&label);
        return Err(format!("trial {trial}: the map was lost:\n{log}"));
    }
    let goal = pub_once(
        "/goal_pose",
        "geometry_msgs/msg/PoseStamped",
        GOAL_YAML,
        reliable_goal,
        "volatile",
    );
    let goal: Vec<&str> = goal.iter().map(String::as_str).collect();
    ros2_ok(p, &goal);
    let done = |log: &str| log.contains("plan: ") || log.contains("WARN");
    let until = Instant::now() + Duration::from_secs(20);
    while !done(&p.log(&label)) && Instant::now() < until {
        std::thread::sleep(Duration::from_millis(20));
    }
    let log = p.log(&label);
    p.kill(&label);
    if log.contains("plan: 9 poses, 8.00 m") {
        Ok(())
    } else {
        Err(format!(
            "trial {trial} ({} goal): no plan:\n{log}",
            if reliable_goal {
                "reliable"
            } else {
                "best effort"
            }
        ))
    }
}

/// Thirty plans asked of fresh planners by `ros2 topic pub --once` alone, the goal best
/// effort in half of them and reliable in the other half (three lanes of ten, each on a
/// domain of its own): every map, start and goal arrives. (Before RustDDS patch 0007 the
/// planner dropped a sample from a writer its discovery had not matched yet, and in 19
/// of 36 such runs at least one was lost.)
#[test]
fn ros2_topic_pub_once_reaches_a_fresh_planner_thirty_times_in_thirty() {
    let lanes: Vec<_> = (0..3u16)
        .map(|lane| {
            std::thread::spawn(move || {
                let mut p = Procs::new(&format!("ros2-cli-once-{lane}"), 157 + lane);
                (0..10)
                    .filter_map(|k| {
                        let trial = usize::from(lane) * 10 + k;
                        one_shot_plan(&mut p, trial, k % 2 == 1).err()
                    })
                    .collect::<Vec<String>>()
            })
        })
        .collect();
    let lost: Vec<String> = lanes
        .into_iter()
        .flat_map(|l| l.join().expect("a lane ran"))
        .collect();
    assert!(
        lost.is_empty(),
        "{} of 30 lost:\n{}",
        lost.len(),
        lost.join("\n")
    );
}

/// With `-p use_sim_time:=true` the planner's time is `/clock`'s: the plan it publishes
/// is stamped with the time a `ros2 topic pub` of `/clock` gives it.
#[test]
fn with_use_sim_time_the_planner_stamps_its_plan_with_clock_time() {
    let mut p = Procs::new("ros2-cli-sim-time", 160);
    let mut planner = p.command("planner_node");
    planner.args(["--ros-args", "-p", "use_sim_time:=true"]);
    p.spawn("planner", planner);
    let mut clock = ros2(p.domain);
    clock.args([
        "topic",
        "pub",
        "--rate",
        "20",
        "/clock",
        "rosgraph_msgs/msg/Clock",
        "{clock: {sec: 1234, nanosec: 5}}",
    ]);
    p.spawn("clock", clock);
    let got = ros2_until(
        &mut p,
        &["param", "get", "/planner", "use_sim_time", "--no-daemon"],
        |t| !t.is_empty(),
        MINUTE,
    );
    assert_eq!(got, "Boolean value is: True\n");
    for args in map_and_start() {
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        ros2_ok(&mut p, &args);
    }
    p.wait_for_log("planner", |l| l.contains("map: 4 x 3 cells"), MINUTE);
    // The clock's first samples may still be on their way: ask again until the plan
    // has its time (a late joiner's echo gets the last plan: transient local).
    let goal = pub_once(
        "/goal_pose",
        "geometry_msgs/msg/PoseStamped",
        GOAL_YAML,
        true,
        "volatile",
    );
    let goal: Vec<&str> = goal.iter().map(String::as_str).collect();
    let start = Instant::now();
    let stamp = loop {
        ros2_ok(&mut p, &goal);
        let stamp = ros2_ok(
            &mut p,
            &[
                "topic",
                "echo",
                "--once",
                "--timeout",
                "20",
                "--field",
                "header.stamp",
                "/plan",
            ],
        );
        if stamp.contains("sec: 1234") || start.elapsed() > MINUTE {
            break stamp;
        }
    };
    assert_eq!(
        stamp,
        "sec: 1234\nnanosec: 5\n---\n",
        "{}",
        p.log("planner")
    );
}
