//! One evolver, many worker groups (world, decision and planner each, in a namespace of
//! their own): the run's result is the in-process one whatever the groups, their speeds,
//! the groups that die or join on the way.

use std::time::Duration;

use rc_evolver::evolution::RunResult;
use rc_suite_tests::{Hosts, Procs, in_process_evolution};

const MINUTE: Duration = Duration::from_secs(60);
const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/..");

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
    let (mut cmd, out) = rc_suite_tests::evolve_over_topics(p, seed, tournaments, &[]);
    cmd.args(["-p", &format!("groups:={groups}")])
        .args(["-p", "progress_every_ms:=2000"]);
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
    let (cmd, out) = evolve(&p, 5, 16, r#"["/g1","/g2","/g3"]"#, &["expect_groups:=3"]);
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
        &["episode_timeout_ms:=1500", "expect_groups:=3"],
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

/// A worker group on host `k`, in namespace `ns`, with `env` set on its nodes.
fn group_on(p: &mut Procs, hosts: &Hosts, k: usize, ns: &str, env: &[(&str, &str)]) {
    for (label, mut cmd) in p.group_commands(ns, &[]) {
        for (key, value) in env {
            cmd.env(key, value);
        }
        p.spawn(&label, hosts.on(k, &cmd));
    }
}

const SUBNET: (&str, &str) = ("ROS_AUTOMATIC_DISCOVERY_RANGE", "SUBNET");

#[test]
fn groups_on_two_other_hosts_give_the_in_process_result_through_a_link_cut() {
    if !rc_suite_tests::namespaces_or_skip(
        "groups_on_two_other_hosts_give_the_in_process_result_through_a_link_cut",
    ) {
        return;
    }
    // The evolver on host 0, one group on each of hosts 1 and 2, all on the subnet;
    // host 2's link goes down for 4 s mid-run while /g1 plays on, and as it comes back
    // host 1's goes down for good: the rest of the run can only be played by /g2, so
    // the run's end is what shows that /g2 came back (whatever the machine's speed).
    let hosts = Hosts::new(3, 3);
    let mut p = Procs::new("groups-hosts", 104);
    group_on(&mut p, &hosts, 1, "/g1", &[SUBNET]);
    group_on(&mut p, &hosts, 2, "/g2", &[SUBNET]);
    let (mut cmd, out) = evolve(
        &p,
        5,
        40,
        r#"["/g1","/g2"]"#,
        &["episode_timeout_ms:=1000", "expect_groups:=2"],
    );
    cmd.env(SUBNET.0, SUBNET.1);
    p.spawn("evolver", hosts.on(0, &cmd));
    let solved = |log: &str| -> u64 {
        log.lines()
            .filter_map(|l| {
                let head = &l[..l.find(" tournaments: solved")?];
                head.rsplit(' ').next()?.parse().ok()
            })
            .max()
            .unwrap_or(0)
    };
    p.wait_for_log("evolver", |l| solved(l) >= 8, 2 * MINUTE);
    let before = solved(&p.log("evolver"));
    hosts.sh(2, "ip link set eth0 down");
    let cut = std::time::Instant::now();
    // /g1 carries the run while /g2's link is down: a further window is solved.
    p.wait_for_log("evolver", |l| solved(l) > before, 2 * MINUTE);
    std::thread::sleep(Duration::from_secs(4).saturating_sub(cut.elapsed()));
    assert!(
        !out.exists(),
        "the run ended during the cut, before /g2 could come back: give it more tournaments"
    );
    hosts.sh(2, "ip link set eth0 up");
    hosts.sh(1, "ip link set eth0 down");
    p.wait_for_file(&out, "evolver", 4 * MINUTE);
    assert_eq!(result(&out), in_process_evolution(5, 40));
    let log = p.log("evolver");
    assert!(
        log.contains("re-sending"),
        "the cut cost no re-send:\n{log}"
    );
}

#[test]
fn static_peers_find_groups_where_multicast_does_not_reach() {
    if !rc_suite_tests::namespaces_or_skip(
        "static_peers_find_groups_where_multicast_does_not_reach",
    ) {
        return;
    }
    // Multicast off on every host's link: without ROS_STATIC_PEERS the evolver finds no
    // group; with it (the evolver naming the groups' hosts, each group naming the
    // evolver's, as ROS 2 asks of both sides; one side would do), the run is the
    // in-process one.
    let lan = 4;
    let hosts = Hosts::new(lan, 3);
    for k in 0..3 {
        hosts.sh(k, "ip link set eth0 multicast off");
    }
    let mut p = Procs::new("groups-static-peers", 106);
    let evolver_host = Hosts::address(lan, 0);
    let peers = format!("{};{}", Hosts::address(lan, 1), Hosts::address(lan, 2));

    // Neither side names the other: nothing is found.
    group_on(&mut p, &hosts, 1, "/g1", &[SUBNET]);
    let (mut cmd, _) = evolve(&p, 3, 4, r#"["/g1"]"#, &["discovery_timeout_ms:=4000"]);
    cmd.env(SUBNET.0, SUBNET.1);
    let lost = p.run("evolver without peers", hosts.on(0, &cmd), MINUTE);
    let text = String::from_utf8_lossy(&lost.stderr);
    assert!(
        !lost.status.success(),
        "found a group without multicast:\n{text}"
    );
    assert!(text.contains("fewer than 1 worker group(s)"), "{text}");
    for node in ["world-g1", "decision-g1", "planner-g1"] {
        p.kill(node);
    }

    let own = [("ROS_STATIC_PEERS", evolver_host.as_str())];
    group_on(&mut p, &hosts, 1, "/g1", &own);
    group_on(&mut p, &hosts, 2, "/g2", &own);
    let (mut cmd, out) = evolve(&p, 3, 16, r#"["/g1","/g2"]"#, &["expect_groups:=2"]);
    cmd.env("ROS_STATIC_PEERS", &peers);
    let run = p.run_ok("evolver", hosts.on(0, &cmd), 3 * MINUTE);
    assert_eq!(result(&out), in_process_evolution(3, 16));
    let log = String::from_utf8_lossy(&run.stderr);
    assert!(played(&log, "/g1") > 0 && played(&log, "/g2") > 0, "{log}");
}

#[test]
fn suite_sh_starts_groups_and_the_bag_keeps_each_groups_episodes_apart() {
    let mut p = Procs::new("groups-suite-sh", 107);
    let bag = p.dir.join("bag");
    let out = p.dir.join("run.json");
    let mut cmd = std::process::Command::new(format!("{ROOT}/launch_scripts/suite.sh"));
    cmd.args([
        "evolve",
        "--debug",
        "--no-build",
        "--groups",
        "2",
        "--domain",
        "107",
    ])
    .arg("--record")
    .arg(&bag)
    .args([
        "--",
        "--eval",
        "topics",
        "--seed",
        "3",
        "--max-tournaments",
        "8",
    ])
    .arg("--json")
    .arg(&out)
    .args(["--ros-args", "-p", "expect_groups:=2"]);
    let run = p.run_ok("suite.sh evolve --groups 2", cmd, 3 * MINUTE);
    let text = String::from_utf8_lossy(&run.stdout);
    assert!(
        text.contains("2 worker groups in /groups/g1 ... /groups/g2"),
        "{text}"
    );
    let mut want = rc_evolver::evolution::Evolution::new(3, &rc_evolver::config::Config::default())
        .unwrap()
        .run(8, &mut |_| {})
        .unwrap();
    (want.settles, want.settle_sweeps) = (0, 0);
    assert_eq!(result(&out), want);
    // `bag info` gives each group's episodes.
    let info = std::process::Command::new(rc_suite_tests::bin("bag"))
        .arg("info")
        .arg(&bag)
        .output()
        .unwrap();
    let info = String::from_utf8_lossy(&info.stdout);
    let by_ns: Vec<(String, u64)> = info
        .lines()
        .skip_while(|l| !l.starts_with("episodes by namespace:"))
        .skip(1)
        .filter_map(|l| {
            let w: Vec<&str> = l.split_whitespace().collect();
            Some((w.first()?.to_string(), w.get(1)?.parse().ok()?))
        })
        .collect();
    // The counts are the bag's own, as an independent reader (rosbags) finds them, and
    // every result recorded is one of this run's episodes, played in its group.
    let read = rc_suite_tests::read_bag(&bag);
    let names: Vec<&str> = by_ns.iter().map(|(ns, _)| ns.as_str()).collect();
    assert_eq!(names, ["/groups/g1", "/groups/g2"], "{info}");
    for (ns, in_bag) in &by_ns {
        let topic = format!("{ns}/episode/result");
        assert_eq!(read["rosbags"][&topic].as_u64(), Some(*in_bag), "{topic}");
        assert!(*in_bag > 0 && played(&text, ns) > 0, "{ns}\n{info}\n{text}");
    }
    let first: u64 = text
        .lines()
        .find_map(|l| l.split_once("the first episode id ")?.1.trim().parse().ok())
        .expect("the evolver names its first episode id");
    let sent: u64 = text
        .lines()
        .find_map(|l| {
            let end = l.find(" specs sent")?;
            l[..end].rsplit(' ').next()?.parse().ok()
        })
        .expect("the evolver says how many specs it sent");
    for line in info.lines().filter(|l| l.contains("/episode/result)")) {
        let id: u64 = line.split_whitespace().next().unwrap().parse().unwrap();
        assert!(
            (first..first + sent).contains(&id),
            "{line}: not this run's"
        );
    }
}
