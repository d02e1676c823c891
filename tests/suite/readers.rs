//! Dead and frozen readers: a recorder or an rclpy viewer SIGKILLed or SIGSTOPped in the
//! middle of an evolution over topics holds the suite up for less than the bound (the
//! `stall` binary's four fault scenarios; its baseline and longer runs are
//! `cargo run --release -p rc_suite_tests --bin stall`), run at once, each its own suite,
//! to be done in the time of one. The test runs alone (.config/nextest.toml), so that no
//! other test's load adds to the four's.

use std::time::Duration;

use rc_suite_tests::Procs;

#[test]
fn a_dead_or_frozen_reader_holds_the_suite_up_less_than_five_seconds() {
    let mut p = Procs::new("readers", 111);
    let mut cmd = std::process::Command::new(rc_suite_tests::bin("stall"));
    // Domains 112 to 115, one per scenario.
    cmd.args(["--only", "2,3,4,5", "--bound-ms", "5000", "--at-once"])
        .env("ROS_DOMAIN_ID", "111");
    let out = p.run("stall", cmd, Duration::from_secs(600));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success() && text.contains("stall: passed"),
        "{text}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for scenario in [
        "recorder SIGKILLed",
        "recorder SIGSTOPped",
        "rclpy viewer SIGKILLed",
        "rclpy viewer SIGSTOPped",
    ] {
        let row = text
            .lines()
            .find(|l| l.starts_with(&format!("| {scenario} |")))
            .unwrap_or_else(|| panic!("no row for {scenario}:\n{text}"));
        // The gap is bounded by the binary; here, the result stands.
        assert!(row.ends_with(" | identical |"), "{row}");
    }
}
