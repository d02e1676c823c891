//! One evolver, many worker groups (world, decision and planner each, in a namespace of
//! their own): the run's result is the in-process one whatever the groups, their speeds,
//! the groups that die or join on the way.

use std::time::Duration;

use rc_evolver::RunResult;
use rc_suite_tests::{Procs, in_process_evolution};

const MINUTE: Duration = Duration::from_secs(60);

/// `evolver_node evolve --eval topics` of `seed` for `tournaments` with the small
/// windows, serving the groups `groups` (the `groups` parameter's JSON); the command and
/// the JSON file it will write.
fn evolve(
    p: &Procs,
    seed: u64,
    tournaments: u64,
    groups: &str,
    params: &[&str],
) -> (std::process::Command, std::path::PathBuf) {
    let out = p.dir.join(format!("evolve-{seed}.json"));
    let mut cmd = p.command("evolver_node");
    cmd.args(["evolve", "--eval", "topics", "--seed", &seed.to_string()])
        .args(["--max-tournaments", &tournaments.to_string(), "--json"])
        .arg(&out)
        .args(["--ros-args", "-p", &format!("groups:={groups}")])
        .args(["-p", "progress_every_ms:=2000"])
        .args(rc_suite_tests::SMALL_CONFIG_PARAMETERS);
    for a in params {
        cmd.args(["-p", a]);
    }
    (cmd, out)
}

fn result(out: &std::path::Path) -> RunResult {
    serde_json::from_str(&std::fs::read_to_string(out).unwrap()).unwrap()
}

/// The episodes group `ns` played and the deadlines it missed, from the evolver's
/// closing lines (`/g1: 40 episodes, 900 steps, 0 deadlines missed`).
fn closing(log: &str, ns: &str) -> (u64, u64) {
    let head = format!(" {ns}: ");
    log.lines()
        .find_map(|l| {
            let words: Vec<&str> = l[l.find(&head)? + head.len()..].split(' ').collect();
            Some((words.first()?.parse().ok()?, words.get(4)?.parse().ok()?))
        })
        .unwrap_or_else(|| panic!("no closing line for {ns} in:\n{log}"))
}

fn played(log: &str, ns: &str) -> u64 {
    closing(log, ns).0
}

#[test]
fn three_groups_one_of_them_slow_give_the_in_process_result() {
    let mut p = Procs::new("groups-three", 101);
    p.group("/g1", &[]);
    p.group("/g2", &[]);
    p.group("/g3", &["answer_delay_ms:=30"]);
    let (cmd, out) = evolve(&p, 5, 16, r#"["/g1","/g2","/g3"]"#, &[]);
    let run = p.run_ok("evolver", cmd, 3 * MINUTE);
    assert_eq!(result(&out), in_process_evolution(5, 16));
    let log = String::from_utf8_lossy(&run.stderr);
    let each: Vec<u64> = ["/g1", "/g2", "/g3"]
        .iter()
        .map(|g| played(&log, g))
        .collect();
    // Every group played; the slow one (30 ms a move) fewer than either other.
    assert!(each.iter().all(|&n| n > 0), "{each:?}\n{log}");
    assert!(each[2] < each[0].min(each[1]), "{each:?}\n{log}");
    // Progress names every group.
    assert!(
        log.lines()
            .any(|l| l.contains("episodes: ") && l.contains("/g3 ready")),
        "{log}"
    );
}

#[test]
fn groups_found_in_the_graph_and_one_started_mid_run_are_used() {
    let mut p = Procs::new("groups-joining", 102);
    p.group("/farm/a", &[]);
    let (cmd, out) = evolve(&p, 7, 24, r#"["/farm/*"]"#, &[]);
    p.spawn("evolver", cmd);
    p.wait_for_log(
        "evolver",
        |l| l.contains("4 tournaments: solved"),
        2 * MINUTE,
    );
    p.group("/farm/b", &[]);
    p.wait_for_file(&out, "evolver", 3 * MINUTE);
    assert_eq!(result(&out), in_process_evolution(7, 24));
    let log = p.log("evolver");
    assert!(
        log.contains("worker group /farm/b found in the graph"),
        "{log}"
    );
    assert!(played(&log, "/farm/b") > 0, "{log}");
}

#[test]
fn a_group_killed_mid_run_costs_re_sends_not_the_result() {
    // /g1 loses its planner (restarted a little later), /g2 all three nodes for good;
    // /g3 carries on.
    let mut p = Procs::new("groups-killed", 103);
    for g in ["/g1", "/g2", "/g3"] {
        p.group(g, &[]);
    }
    let (cmd, out) = evolve(
        &p,
        9,
        40,
        r#"["/g1","/g2","/g3"]"#,
        &["episode_timeout_ms:=1500"],
    );
    p.spawn("evolver", cmd);
    p.wait_for_log(
        "evolver",
        |l| l.contains("8 tournaments: solved"),
        2 * MINUTE,
    );
    p.kill("planner-g1");
    for node in ["world-g2", "decision-g2", "planner-g2"] {
        p.kill(node);
    }
    std::thread::sleep(Duration::from_millis(2_000));
    let mut planner = p.command("planner_node");
    planner.args(["--ros-args", "-r", "__ns:=/g1"]);
    p.spawn("planner-g1-again", planner);
    p.wait_for_file(&out, "evolver", 4 * MINUTE);
    assert_eq!(result(&out), in_process_evolution(9, 40));
    let log = p.log("evolver");
    assert!(
        log.contains("without a result within 1.5s; re-sending"),
        "no re-send:\n{log}"
    );
    // /g1 came back and played on, /g2 missed its deadline and played less.
    assert!(closing(&log, "/g2").1 >= 1, "{log}");
    assert!(played(&log, "/g1") > played(&log, "/g2"), "{log}");
}
