//! Link faults between hosts (the `links` binary at CI size: the 30 s cut and the
//! defaults' waits are `cargo run --release -p rc_suite_tests --bin links`), and a run
//! whose last worker group leaves: it stops and says so, it never waits for ever.

use std::time::Duration;

use rc_suite_tests::Procs;

const MINUTE: Duration = Duration::from_secs(60);

#[test]
fn link_cuts_and_a_lost_host_give_the_result_or_say_what_was_lost() {
    if !rc_suite_tests::namespaces_or_skip(
        "link_cuts_and_a_lost_host_give_the_result_or_say_what_was_lost",
    ) {
        return;
    }
    let mut p = Procs::new("links", 121);
    let mut cmd = std::process::Command::new(rc_suite_tests::bin("links"));
    // Domains 121 to 124, one per scenario; the only group's lost host costs five
    // deadlines (2 s each) instead of thirty.
    cmd.args(["--cuts", "1,5", "--tournaments", "24", "--retries", "5"])
        .env("ROS_DOMAIN_ID", "121");
    let out = p.run("links", cmd, 10 * MINUTE);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success() && text.contains("links: passed"),
        "{text}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let row = |scenario: &str| -> String {
        text.lines()
            .find(|l| l.starts_with(&format!("| {scenario} |")))
            .unwrap_or_else(|| panic!("no row for {scenario}:\n{text}"))
            .to_string()
    };
    for scenario in [
        "the group's link down 1 s",
        "the group's link down 5 s",
        "a second group's host gone",
    ] {
        assert!(row(scenario).ends_with(" | identical |"), "{text}");
    }
    // The 5 s cut cost re-sends (deadlines of 2 s passed in it).
    let resent: u64 = row("the group's link down 5 s")
        .split(" | ")
        .nth(3)
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("{text}"));
    assert!(resent >= 1, "{text}");
    assert!(
        row("the only group's host gone").contains(
            "evolver_node: error: over topics: an episode had no result after 6 attempts"
        ),
        "{text}"
    );
}

#[test]
fn a_run_whose_last_group_leaves_stops_and_says_why() {
    let mut p = Procs::new("links-alone", 125);
    p.group("/g1", &[]);
    let (mut cmd, out) = rc_suite_tests::evolve_over_topics(&p, 5, 200, &[]);
    cmd.args([
        "-p",
        "groups:=[\"/g1\"]",
        "-p",
        "discovery_timeout_ms:=3000",
    ]);
    p.spawn("evolver", cmd);
    p.wait_for_log(
        "evolver",
        |l| l.contains("4 tournaments: solved"),
        2 * MINUTE,
    );
    // Stopped, the group's nodes leave the graph at once.
    for node in ["world-g1", "decision-g1", "planner-g1"] {
        let status = p.terminate(node, Duration::from_secs(10));
        assert!(status.success(), "{node}: {status}");
    }
    let status = p.finished("evolver", MINUTE);
    let log = p.log("evolver");
    assert!(!status.success(), "{log}");
    assert!(!out.exists(), "{log}");
    assert!(
        log.contains("worker group /g1 left the graph")
            && log.contains(
                "no worker group is in the graph; waiting up to 3s (discovery_timeout_ms) for one"
            )
            && log.contains(
                "evolver_node: error: no worker group (world, decision, planner) has been in the graph for 3s (/g1 waiting, "
            ),
        "{log}"
    );
}
