//! Bad configuration, command lines and files: every binary refuses them at once, with
//! an error that names the bad value and why (exit status non-zero, no panic, no wait
//! for the rest of the suite).

use std::time::Duration;

use rc_suite_tests::Procs;

/// (binary, arguments, what the error must say).
const CASES: &[(&str, &[&str], &str)] = &[
    (
        "planner_node",
        &["--ros-args", "-p", "shunting.a:=5"],
        "A = 5 would let activity diverge: A must exceed the weights' row sum 6.8284",
    ),
    (
        "world_node",
        &["--ros-args", "-p", "map.stones:=1"],
        "map3: 1 stones cannot bridge a river 2 cells wide",
    ),
    (
        "world_node",
        &["--ros-args", "-p", "map.width:=10"],
        "resource = (17, 10) is outside the 10x20 grid",
    ),
    (
        "world_node",
        &["--ros-args", "-p", "map.width:=abc"],
        "parameter map.width: \"abc\" is not a non-negative integer",
    ),
    (
        "world_node",
        &["--ros-args", "-p", "nonsense:=1"],
        "unknown parameter \"nonsense\"; the parameters are: map.width,",
    ),
    (
        "world_node",
        &["--bogus"],
        "unexpected argument '--bogus' found",
    ),
    (
        "decision_node",
        &["--ros-args", "-p", "genome:=/nonexistent/genome.json"],
        "cannot read genome file /nonexistent/genome.json",
    ),
    (
        "evolver_node",
        &["demo", "--genome", "/nonexistent/genome.json"],
        "cannot read /nonexistent/genome.json",
    ),
    (
        "evolver_node",
        &["evolve", "--resume", "/nonexistent/ck.json"],
        "reading checkpoint /nonexistent/ck.json",
    ),
    (
        "evolver",
        &["run", "--seed", "1", "--decay", "5"],
        "A = 5 would let activity diverge",
    ),
    (
        "evolver",
        &["run", "--seed", "1", "--stones", "1"],
        "map: map3: 1 stones cannot bridge a river 2 cells wide",
    ),
    (
        "evolver",
        &["run", "--seed", "1", "--plateau", "sideways"],
        "invalid value 'sideways' for '--plateau <PLATEAU>': unknown variant `sideways`, expected one of `move`, `stay`, `stay_at_peak`",
    ),
    (
        "evolver",
        &["run", "--seed", "1", "--config", "/nonexistent/c.json"],
        "reading config /nonexistent/c.json",
    ),
    (
        "evolver",
        &["figures", "--runs", "/nonexistent/r.json"],
        "/nonexistent/r.json",
    ),
    ("bag", &["info", "/nonexistent/bag"], "/nonexistent/bag"),
];

#[test]
fn bad_values_are_refused_with_the_value_and_the_reason() {
    let p = Procs::new("errors", 72);
    for (i, (binary, args, says)) in CASES.iter().enumerate() {
        let mut cmd = p.command(binary);
        cmd.args(*args).env("RUST_BACKTRACE", "0");
        let mut child = cmd
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        let deadline = std::time::Instant::now() + Duration::from_secs(10);
        while child.try_wait().unwrap().is_none() {
            if std::time::Instant::now() > deadline {
                child.kill().ok();
                child.wait().ok();
                panic!("case {i}: {binary} {args:?} did not exit within 10 s");
            }
            std::thread::sleep(Duration::from_millis(10));
        }
        let out = child.wait_with_output().unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(
            !out.status.success(),
            "case {i}: {binary} {args:?} succeeded"
        );
        assert!(
            stderr.contains(says),
            "case {i}: {binary} {args:?} says:\n{stderr}\nnot: {says}"
        );
        assert!(!stderr.contains("panicked"), "case {i}: {stderr}");
    }
}
