//! The planner conformance kit (`planner_conformance`) run on both of our planners,
//! which must pass every scenario, and on two planners that must not: a naive one on
//! an independent DDS implementation (`tests/interop/naive_planner.py`, Cyclone DDS),
//! and a process that is no planner at all.

use std::time::Duration;

use rc_suite_tests::{Procs, bin};

const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/..");

/// Runs the kit on `planner` on `domain`; its exit status and report.
fn kit(label: &str, domain: u16, planner: &[&str], extra: &[&str]) -> (bool, String) {
    let mut p = Procs::new(label, domain);
    let mut cmd = p.command("planner_conformance");
    cmd.args(extra).arg("--").args(planner);
    let out = p.run(label, cmd, Duration::from_secs(120));
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    (out.status.success(), text)
}

const ALL_PASS: &str = "ok    answers
ok    obstacles
ok    target
ok    change
ok    stale
5 of 5 scenarios passed
";

#[test]
fn the_shunting_planner_passes_the_conformance_kit() {
    let planner = bin("planner_node");
    let (ok, text) = kit(
        "conformance-shunting",
        145,
        &[planner.to_str().unwrap()],
        &[],
    );
    assert!(ok, "{text}");
    assert_eq!(text, ALL_PASS);
}

#[test]
fn the_wavefront_planner_passes_the_conformance_kit() {
    let planner = bin("planner_node");
    let command = [
        planner.to_str().unwrap(),
        "--ros-args",
        "-p",
        "method:=wavefront",
    ];
    let (ok, text) = kit("conformance-wavefront", 146, &command, &[]);
    assert!(ok, "{text}");
    assert_eq!(text, ALL_PASS);
}

#[test]
fn a_naive_planner_fails_exactly_where_it_is_naive() {
    let python = std::env::var("RC_PYTHON").unwrap_or_else(|_| "python3".into());
    let script = format!("{ROOT}/tests/interop/naive_planner.py");
    let (ok, text) = kit("conformance-naive", 147, &[&python, &script], &[]);
    assert!(!ok, "{text}");
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], "ok    answers", "{text}");
    assert_eq!(
        lines[1],
        "FAIL  obstacles: step 1: moved from (1, 2) onto (2, 2), a Trap cell of iota -1, with a free neighbour",
        "{text}"
    );
    assert_eq!(
        lines[2],
        "FAIL  target: walked into Trap at (4, 2) on the way to (8, 2): (0, 2) (1, 2) (2, 2) (3, 2) (4, 2)",
        "{text}"
    );
    assert_eq!(lines[3], "ok    change", "{text}");
    assert!(
        lines[4].starts_with("FAIL  stale: the older episode's request was answered"),
        "{text}"
    );
    assert_eq!(lines[5], "2 of 5 scenarios passed", "{text}");
    assert!(
        lines[6].contains("3 scenario(s) failed; the planner's log: "),
        "{text}"
    );
}

#[test]
fn a_process_that_is_no_planner_is_named_as_such() {
    let (ok, text) = kit(
        "conformance-none",
        148,
        &["sh", "-c", "exec sleep 60", "sh"],
        &["--discovery-s", "2"],
    );
    assert!(!ok, "{text}");
    assert!(
        text.contains("after 2s the planner still lacks a subscription to /rc_conformance_"),
        "{text}"
    );
    assert!(text.contains("/episode/spec"), "{text}");
}
