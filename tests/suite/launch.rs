//! The launch scripts: `suite.sh demo` runs the committed champion through the nodes
//! (here steered by the wavefront planner) and exits 0; ROS 2's own `ros2 launch`
//! (launch 3.4.3, launch_ros 0.26.6, from tests/interop/ros2_tools) runs each launch file
//! of `launch_scripts/`, as colcon installed it (docs/colcon.md), with its defaults and
//! with each argument it documents.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

use rc_shunting::PlannerKind;
use rc_suite_tests::{
    Procs, bin, champion, demo_in_process, path_json, read_bag, ros2, ros2_installed,
};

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

/// `suite.sh MODE --planner "python3 examples/rclpy_planner.py" ARGS`, the template
/// planner (rclpy on Fast DDS) steering every episode; what it printed.
fn suite_sh_with_the_rclpy_planner(p: &mut Procs, mode: &str, args: &[&str]) -> String {
    let python = std::env::var("RC_PYTHON").unwrap_or_else(|_| "python3".into());
    let mut cmd = std::process::Command::new(format!("{ROOT}/launch_scripts/suite.sh"));
    rc_suite_tests::ros_env(&mut cmd, p.domain);
    cmd.args([mode, "--debug", "--no-build", "--no-record", "--domain"])
        .arg(p.domain.to_string())
        .args(["--ns", "/rclpy_planner", "--planner"])
        .arg(format!("{python} {ROOT}/examples/rclpy_planner.py"))
        .arg("--")
        .args(args);
    let run = p.run_ok(&format!("suite.sh {mode}"), cmd, Duration::from_secs(300));
    let text = String::from_utf8_lossy(&run.stdout).into_owned();
    assert!(text.contains("planner /"), "{text}");
    assert!(text.contains("/examples/rclpy_planner.py"), "{text}");
    text
}

/// The demo steered by the Python template: every episode, path and all, the one the
/// in-process wavefront plays (whose rules the template follows), not the shunting
/// field's.
#[test]
fn suite_sh_demo_with_the_rclpy_planner_plays_the_wavefronts_episodes() {
    let mut p = Procs::new("suite-sh-rclpy-demo", 170);
    let text = suite_sh_with_the_rclpy_planner(&mut p, "demo", &[]);
    let file = text
        .lines()
        .find_map(|l| l.strip_prefix("== episodes: "))
        .unwrap_or_else(|| panic!("no episodes file named in:\n{text}"));
    let played = rc_suite_tests::json_lines(Path::new(file));
    let on = |planner| rc_suite_tests::demo_lines_on(&champion(), 1, planner);
    assert_eq!(played, on(PlannerKind::Wavefront));
    assert_ne!(played, on(PlannerKind::Shunting));
}

/// An evolution over topics with the Python template planning every episode: the run is
/// the in-process one with the wavefront. (Four tournaments' result depends little on
/// the paths; the demo above checks them.)
#[test]
fn suite_sh_evolves_with_the_rclpy_planner_as_in_process_with_the_wavefront() {
    let mut p = Procs::new("suite-sh-rclpy", 169);
    let out = p.dir.join("run.json");
    let out_arg = out.display().to_string();
    let args = [
        "--eval",
        "topics",
        "--seed",
        "5",
        "--max-tournaments",
        "4",
        "--json",
        &out_arg,
        "--ros-args",
        "-p",
        "config.planner:=wavefront",
    ];
    suite_sh_with_the_rclpy_planner(&mut p, "evolve", &args);
    assert_eq!(written_run(&out), wavefront_run(5, 4));
}

/// `ros2 launch` of a launch file. Dropped, it kills (by their ids, from its log) every
/// process the launch started that is still running, so that a failed test leaves no
/// node behind (Procs kills the launch itself).
struct Launch {
    label: String,
    log: PathBuf,
}

impl Drop for Launch {
    fn drop(&mut self) {
        let log = std::fs::read_to_string(&self.log).unwrap_or_default();
        for pid in started(&log) {
            Command::new("kill")
                .args(["-KILL", &pid.to_string()])
                .status()
                .ok();
        }
    }
}

/// The ids of the processes a launch says it started.
fn started(log: &str) -> Vec<u32> {
    log.lines()
        .filter_map(|l| l.split("process started with pid [").nth(1))
        .filter_map(|rest| rest.split(']').next()?.parse().ok())
        .collect()
}

/// Starts `ros2 launch ARGS` (a package and a file of it, or a file, then the launch
/// arguments) in the background as `label`, in a shell that has sourced the colcon
/// install, its log directory `<dir>/<label>-log`.
fn launch(p: &mut Procs, label: &str, args: &[&str]) -> Launch {
    let mut cmd = ros2_installed(p.domain);
    cmd.arg("launch")
        .args(args)
        .env("ROS_LOG_DIR", p.dir.join(format!("{label}-log")));
    p.spawn(label, cmd);
    Launch {
        label: label.to_string(),
        log: p.dir.join(format!("{label}.log")),
    }
}

/// Waits (bounded) for a launch to end by itself; its exit status, and fails unless
/// every process it started has ended too.
fn ended(p: &mut Procs, launch: &Launch, limit: Duration) -> std::process::ExitStatus {
    let status = p.finished(&launch.label, limit);
    let log = p.log(&launch.label);
    let started = started(&log);
    assert!(!started.is_empty(), "the launch started nothing:\n{log}");
    let left: Vec<&u32> = started
        .iter()
        .filter(|pid| Path::new(&format!("/proc/{pid}")).exists())
        .collect();
    assert!(
        left.is_empty(),
        "processes {left:?} outlived the launch:\n{log}"
    );
    status
}

/// The one file directly or below `dir` named `name`.
fn found(dir: &Path, name: &str) -> PathBuf {
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap_or_else(|e| panic!("{}: {e}", d.display())) {
            let path = e.unwrap().path();
            if path.is_dir() {
                stack.push(path);
            } else if path.file_name().is_some_and(|n| n == name) {
                return path;
            }
        }
    }
    panic!("no {name} under {}", dir.display())
}

/// The run result an evolver wrote to `path` (JSON).
fn written_run(path: &Path) -> serde_json::Value {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).unwrap()
}

/// The in-process evolution of `seed` for `tournaments` with the wavefront planner and
/// the default configuration, as the evolver writes it (settle counters zeroed: the
/// nodes' settles are not the evolver's to count).
fn wavefront_run(seed: u64, tournaments: u64) -> serde_json::Value {
    let config = rc_evolver::config::Config {
        planner: PlannerKind::Wavefront,
        ..Default::default()
    };
    let mut e = rc_evolver::evolution::Evolution::new(seed, &config).unwrap();
    let mut run = e.run(tournaments, &mut |_| {}).unwrap();
    (run.settles, run.settle_sweeps) = (0, 0);
    serde_json::to_value(&run).unwrap()
}

/// With every default, `ros2 launch rc_suite suite.launch.xml` plays the committed
/// champion on maps 1, 2, 3 and the Fig. 5 map through the nodes, writes the episodes
/// as the in-process demo plays them into the launch's log directory, and ends by itself
/// (exit 0) with every node it started.
#[test]
fn ros2_launch_of_the_suite_with_its_defaults_plays_the_demo_and_ends() {
    let mut p = Procs::new("ros2-launch-defaults", 161);
    let l = launch(&mut p, "launch", &["rc_suite", "suite.launch.xml"]);
    let status = ended(&mut p, &l, Duration::from_secs(180));
    let log = p.log("launch");
    assert!(status.success(), "{status}\n{log}");
    for map in ["map1", "map2", "map3", "fig5"] {
        assert!(
            log.contains(&format!("{map}: ")),
            "no {map} episode in:\n{log}"
        );
    }
    let written = found(&p.dir.join("launch-log"), "evolver-demo.json");
    assert_eq!(
        rc_suite_tests::json_lines(&written),
        rc_suite_tests::demo_lines(&champion(), 1)
    );
}

/// The arguments for an evolution: `evolver:=evolve` over topics with `seed`,
/// `max_tournaments`, `json`, `method` (the wavefront, for the planner node and the
/// evolver alike), `namespace`, `planner` (the debug build's planner node, as any
/// command) and `groups`: the run's result is the in-process one's.
#[test]
fn ros2_launch_of_the_suite_runs_an_evolution_with_the_documented_arguments() {
    let mut p = Procs::new("ros2-launch-evolve", 162);
    let out = p.dir.join("run.json");
    let args = [
        "rc_suite".to_string(),
        "suite.launch.xml".into(),
        "evolver:=evolve".into(),
        "eval:=topics".into(),
        "seed:=5".into(),
        "max_tournaments:=4".into(),
        format!("json:={}", out.display()),
        "method:=wavefront".into(),
        "namespace:=/rc1".into(),
        format!("planner:={}", bin("planner_node").display()),
        "groups:=[]".into(),
    ];
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let l = launch(&mut p, "launch", &args);
    let status = ended(&mut p, &l, Duration::from_secs(300));
    assert!(status.success(), "{status}\n{}", p.log("launch"));
    assert_eq!(written_run(&out), wavefront_run(5, 4));
    assert!(
        p.log("launch").contains("node /rc1/world"),
        "{}",
        p.log("launch")
    );
}

/// `genome` and `seed` for the demo; an unknown `evolver` is refused with the reason (by
/// the repository's copy of the file, which is the installed one).
#[test]
fn ros2_launch_plays_a_given_genome_and_refuses_an_unknown_subcommand() {
    let mut p = Procs::new("ros2-launch-genome", 163);
    let genome = rc_decision::Genome::bridge_builder();
    let file = p.dir.join("bridge_builder.json");
    std::fs::write(&file, serde_json::to_string(&genome).unwrap()).unwrap();
    let out = p.dir.join("demo.jsonl");
    let args = [
        "rc_suite".to_string(),
        "suite.launch.xml".into(),
        format!("genome:={}", file.display()),
        "seed:=7".into(),
        format!("json:={}", out.display()),
    ];
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let l = launch(&mut p, "launch", &args);
    let status = ended(&mut p, &l, Duration::from_secs(180));
    assert!(status.success(), "{status}\n{}", p.log("launch"));
    assert_eq!(
        rc_suite_tests::json_lines(&out),
        rc_suite_tests::demo_lines(&genome, 7)
    );

    let mut cmd = ros2_installed(p.domain);
    cmd.arg("launch")
        .arg(format!("{ROOT}/launch_scripts/suite.launch.xml"))
        .arg("evolver:=run")
        .env("ROS_LOG_DIR", p.dir.join("refused-log"));
    let out = p.run("ros2 launch evolver:=run", cmd, Duration::from_secs(60));
    let text =
        String::from_utf8_lossy(&out.stdout).into_owned() + &String::from_utf8_lossy(&out.stderr);
    assert!(
        text.contains("evolver:=run: it is demo or evolve"),
        "{text}"
    );
    assert!(!text.contains("evolver_node"), "{text}");
}

/// `ros2 launch -s` lists each file's arguments with their descriptions, and the
/// defaults the suite file gives the evolver are the evolver node's own.
#[test]
fn the_launch_files_arguments_are_listed_and_their_evolver_defaults_are_the_nodes() {
    let mut p = Procs::new("ros2-launch-args", 164);
    for (file, names) in [
        (
            "suite.launch.xml",
            &[
                "namespace",
                "planner",
                "method",
                "evolver",
                "genome",
                "seed",
                "eval",
                "max_tournaments",
                "json",
                "groups",
            ][..],
        ),
        ("group.launch.xml", &["namespace", "planner", "method"][..]),
        ("nav2_planner.launch.xml", &["params_file"][..]),
    ] {
        let mut cmd = ros2(p.domain);
        cmd.args(["launch", "-s"])
            .arg(format!("{ROOT}/launch_scripts/{file}"));
        let out = p.run_ok(
            &format!("ros2 launch -s {file}"),
            cmd,
            Duration::from_secs(60),
        );
        let text = String::from_utf8_lossy(&out.stdout);
        let listed: Vec<&str> = text
            .lines()
            .filter_map(|l| l.strip_prefix("    '")?.split('\'').next())
            .collect();
        assert_eq!(listed, names, "{file}:\n{text}");
    }
    let printed = rc_suite_tests::printed_parameters("evolver_node");
    let xml = std::fs::read_to_string(format!("{ROOT}/launch_scripts/suite.launch.xml")).unwrap();
    for name in ["seed", "eval", "max_tournaments"] {
        let default = xml
            .split(&format!("<arg name=\"{name}\" default=\""))
            .nth(1)
            .and_then(|rest| rest.split('"').next())
            .unwrap_or_else(|| panic!("no argument {name}"));
        let node = match &printed[name].0 {
            serde_json::Value::String(s) => s.clone(),
            v => v.to_string(),
        };
        assert_eq!(default, node, "{name}");
    }
}

/// One worker group from `group.launch.xml` in `/groups/g1` (every argument given:
/// the wavefront planner) and the suite file's evolver playing every episode on it
/// (`groups:=[/groups/*]`, `method:=wavefront`): the in-process result.
#[test]
fn ros2_launch_of_a_group_serves_an_evolver_launched_beside_it() {
    let mut p = Procs::new("ros2-launch-group", 165);
    let group_args = [
        "rc_suite".to_string(),
        "group.launch.xml".into(),
        "namespace:=/groups/g1".into(),
        format!("planner:={}", bin("planner_node").display()),
        "method:=wavefront".into(),
    ];
    let group_args: Vec<&str> = group_args.iter().map(String::as_str).collect();
    let group = launch(&mut p, "group", &group_args);
    let out = p.dir.join("run.json");
    let args = [
        "rc_suite".to_string(),
        "suite.launch.xml".into(),
        "evolver:=evolve".into(),
        "eval:=topics".into(),
        "seed:=2".into(),
        "max_tournaments:=4".into(),
        format!("json:={}", out.display()),
        "groups:=[/groups/*]".into(),
        "namespace:=/solo".into(),
        "method:=wavefront".into(),
    ];
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let suite = launch(&mut p, "suite", &args);
    let status = ended(&mut p, &suite, Duration::from_secs(300));
    assert!(status.success(), "{status}\n{}", p.log("suite"));
    assert_eq!(written_run(&out), wavefront_run(2, 4));
    // The group's launch ends on Ctrl-C (SIGINT), with its nodes. (On SIGTERM launch
    // leaves them running, and says so.)
    let pid = p.pid("group").unwrap();
    Command::new("kill")
        .args(["-INT", &pid.to_string()])
        .status()
        .unwrap();
    let status = ended(&mut p, &group, Duration::from_secs(60));
    assert_eq!(status.code(), Some(0), "{}", p.log("group"));
}

/// `nav2_planner.launch.xml`, with its defaults and then with its arguments given: the
/// planner under planner_server's name, configured from the example params file, a
/// managed node that ROS 2's own `ros2 lifecycle` brings up as nav2's lifecycle manager
/// would.
#[test]
fn ros2_launch_of_the_nav2_planner_is_brought_up_by_ros2_lifecycle() {
    let mut p = Procs::new("ros2-launch-nav2", 166);
    let file = ["rc_suite", "nav2_planner.launch.xml"];
    let defaults = launch(&mut p, "defaults", &file);
    brought_up(&mut p, defaults);
    let params = p.dir.join("my_params.yaml");
    std::fs::copy(format!("{ROOT}/launch_scripts/nav2_params.yaml"), &params).unwrap();
    let params = format!("params_file:={}", params.display());
    let given = launch(&mut p, "given", &[file[0], file[1], &params]);
    brought_up(&mut p, given);
}

/// `ros2 ARGS`, again until it exits 0, within a minute; what it printed.
fn ros2_ok(p: &mut Procs, args: &[&str]) -> String {
    p.ros2_until(args, |_| true, Duration::from_secs(60)).0
}

/// Configures and activates the launch's planner_server with `ros2 lifecycle`, then
/// ends the launch with Ctrl-C (exit 0, its node with it).
fn brought_up(p: &mut Procs, l: Launch) {
    let start = std::time::Instant::now();
    while !ros2_ok(p, &["node", "list", "--no-daemon"]).contains("/planner_server") {
        assert!(
            start.elapsed() < Duration::from_secs(60),
            "{}",
            p.log(&l.label)
        );
    }
    let tolerance = [
        "param",
        "get",
        "/planner_server",
        "GridBased.tolerance",
        "--no-daemon",
    ];
    assert_eq!(ros2_ok(p, &tolerance), "Double value is: 0.5\n");
    let get = ["lifecycle", "get", "/planner_server"];
    assert_eq!(ros2_ok(p, &get), "unconfigured [1]\n");
    for (transition, state) in [("configure", "inactive [2]"), ("activate", "active [3]")] {
        assert_eq!(
            ros2_ok(p, &["lifecycle", "set", "/planner_server", transition]),
            "Transitioning successful\n"
        );
        assert_eq!(ros2_ok(p, &get), format!("{state}\n"));
    }
    let pid = p.pid(&l.label).unwrap();
    Command::new("kill")
        .args(["-INT", &pid.to_string()])
        .status()
        .unwrap();
    let status = ended(p, &l, Duration::from_secs(60));
    assert_eq!(status.code(), Some(0), "{}", p.log(&l.label));
}
