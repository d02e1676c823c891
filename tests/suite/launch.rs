//! The launch scripts: `suite.sh demo` runs the committed champion through the nodes
//! (here steered by the wavefront planner) and exits 0; the ROS 2 launch file starts binaries this workspace builds, with ROS
//! arguments the nodes accept.

use std::time::Duration;

use rc_shunting::PlannerKind;
use rc_suite_tests::{Procs, bin, champion, demo_in_process, path_json, read_bag};

const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/..");

#[test]
fn suite_sh_demo_plays_the_champion_and_exits_0() {
    let mut p = Procs::new("suite-sh", 66);
    let bag = p.dir.join("bag");
    let mut cmd = std::process::Command::new(format!("{ROOT}/launch_scripts/suite.sh"));
    cmd.args([
        "demo",
        "--debug",
        "--no-build",
        "--record",
        bag.to_str().unwrap(),
        "--domain",
        "66",
        "--ns",
        "/launch_test",
        "--planner",
        "wavefront",
    ]);
    let out = p.run_ok("suite.sh demo", cmd, Duration::from_secs(120));
    let text = String::from_utf8_lossy(&out.stdout);
    for map in ["map1", "map2", "map3", "fig5"] {
        assert!(
            text.contains(&format!("{map}: ")),
            "no {map} episode in:\n{text}"
        );
    }
    assert!(text.contains("/launch_test/world/occupancy"), "{text}");
    assert!(text.contains("planner wavefront"), "{text}");
    assert!(
        text.contains("== stopping"),
        "the script did not stop its nodes:\n{text}"
    );
    // The recorder took the wavefront's episodes: the independent readers find the
    // paths the wavefront steers in process, which are not the shunting field's.
    let paths = |planner| -> Vec<serde_json::Value> {
        demo_in_process(&champion(), 1, planner)
            .iter()
            .map(|(_, _, path)| path_json(path))
            .collect()
    };
    let recorded: Vec<serde_json::Value> = read_bag(&bag)["results"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| e["path"].clone())
        .collect();
    assert_eq!(recorded, paths(PlannerKind::Wavefront));
    assert_ne!(recorded, paths(PlannerKind::Shunting));
}

/// `$(var name)` substituted with the launch file's defaults.
fn substitute(s: &str, args: &[(String, String)]) -> String {
    let mut out = s.to_string();
    for _ in 0..4 {
        for (k, v) in args {
            out = out.replace(&format!("$(var {k})"), v);
        }
    }
    out
}

fn attr<'a>(tag: &'a str, name: &str) -> Option<&'a str> {
    let start = tag.find(&format!("{name}=\""))? + name.len() + 2;
    let len = tag[start..].find('"')?;
    Some(&tag[start..start + len])
}

/// A launch file's executables, `$(var ...)` replaced by the arguments' defaults.
fn executables(file: &str) -> Vec<String> {
    let xml = std::fs::read_to_string(format!("{ROOT}/launch_scripts/{file}")).unwrap();
    let tags: Vec<&str> = xml
        .split('<')
        .skip(1)
        .map(|t| t.split('>').next().unwrap())
        .collect();
    let args: Vec<(String, String)> = tags
        .iter()
        .filter(|t| t.starts_with("arg "))
        .map(|t| {
            (
                attr(t, "name").unwrap().to_string(),
                attr(t, "default").unwrap().to_string(),
            )
        })
        .collect();
    tags.iter()
        .filter(|t| t.starts_with("executable "))
        .map(|t| substitute(attr(t, "cmd").unwrap(), &args))
        .collect()
}

/// The binaries of `cmds`, each checked to be built by this workspace and to run in
/// namespace `ns`.
fn binaries(cmds: &[String], ns: &str) -> Vec<String> {
    cmds.iter()
        .map(|cmd| {
            let words: Vec<String> = cmd.split_whitespace().map(String::from).collect();
            let name = words[0].rsplit('/').next().unwrap().to_string();
            bin(&name); // built by this workspace
            let (own, ros) = rc_ros::args::RosArgs::split(words.clone()).unwrap();
            assert_eq!(ros.namespace.as_deref(), Some(ns), "{cmd}");
            assert_eq!(own[0], words[0]);
            name
        })
        .collect()
}

fn params(cmd: &str) -> Vec<(String, String)> {
    let words = cmd.split_whitespace().map(String::from);
    rc_ros::args::RosArgs::split(words).unwrap().1.params
}

#[test]
fn the_launch_file_starts_our_binaries_with_arguments_they_accept() {
    let cmds = executables("suite.launch.xml");
    assert_eq!(
        binaries(&cmds, "/"),
        [
            "world_node",
            "decision_node",
            "planner_node",
            "evolver_node"
        ]
    );
    assert!(cmds[3].contains("demo --genome launch_scripts/champion.json"));
    // One argument chooses the planner for the planner node and the evolver alike.
    let method = ("method".to_string(), "shunting".to_string());
    assert_eq!(params(&cmds[2]), [method]);
    let planner = ("config.planner".to_string(), "shunting".to_string());
    let groups = ("groups".to_string(), "[]".to_string());
    assert_eq!(params(&cmds[3]), [planner, groups]);
    // The evolver takes the defaults as given.
    let words: Vec<&str> = cmds[3].split_whitespace().collect();
    let ros = &words[words.iter().position(|w| *w == "--ros-args").unwrap()..];
    assert!(evolver_parameters(ros).contains("\ngroups: []\n"));
    assert!(std::path::Path::new(&format!("{ROOT}/launch_scripts/champion.json")).exists());
}

#[test]
fn the_group_launch_file_starts_one_worker_group_in_its_namespace() {
    let cmds = executables("group.launch.xml");
    assert_eq!(
        binaries(&cmds, "/groups/g1"),
        ["world_node", "decision_node", "planner_node"]
    );
    let method = ("method".to_string(), "shunting".to_string());
    assert_eq!(params(&cmds[2]), [method]);
    // A group's list as a launch file hands it over (its double quotes split off).
    let printed = evolver_parameters(&["--ros-args", "-p", "groups:=[/groups/*, /g9]"]);
    assert!(
        printed.contains("\ngroups: [\"/groups/*\",\"/g9\"]\n"),
        "{printed}"
    );
}

/// What `evolver_node --print-parameters ROS_ARGS` prints.
fn evolver_parameters(ros: &[&str]) -> String {
    let out = std::process::Command::new(bin("evolver_node"))
        .arg("--print-parameters")
        .args(ros)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

#[test]
fn the_nav2_launch_file_starts_the_planner_as_planner_server_from_the_example_file() {
    let cmds = executables("nav2_planner.launch.xml");
    assert_eq!(cmds.len(), 1);
    let words: Vec<String> = cmds[0].split_whitespace().map(String::from).collect();
    assert_eq!(words[0].rsplit('/').next(), Some("planner_node"));
    let (_, ros) = rc_ros::args::RosArgs::split(words.clone()).unwrap();
    assert_eq!(ros.node_name.as_deref(), Some("planner_server"));
    assert_eq!(ros.params_files, ["launch_scripts/nav2_params.yaml"]);
    assert_eq!(
        ros.remaps,
        [
            ("map".to_string(), "global_costmap/costmap".to_string()),
            (
                "map_updates".to_string(),
                "global_costmap/costmap_updates".to_string()
            )
        ]
    );
    // The node takes the file under that name (from the repository's root, as the
    // launch file's default path is).
    let out = std::process::Command::new(bin("planner_node"))
        .current_dir(ROOT)
        .arg("--print-parameters")
        .args(&words[1..])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let printed = String::from_utf8(out.stdout).unwrap();
    for line in [
        "managed: true",
        "grid.costmap: true",
        "expected_planner_frequency: 20.0",
        "planner_plugins: [\"GridBased\"]",
        "GridBased.plugin: \"rc_planner::Shunting\"",
        "GridBased.tolerance: 0.5",
    ] {
        assert!(
            printed.lines().any(|l| l == line),
            "no {line:?} in\n{printed}"
        );
    }
}
