//! Two suites on one machine at once, apart by domain id or by namespace: each plays
//! its own demo, and each recorder records its own suite's messages and nothing of the
//! other's.

use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use rc_suite_tests::{read_bag, scratch};
use serde_json::Value;

const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/..");

/// `suite.sh demo` on `domain` in namespace `ns`, the champion on seed `seed`'s
/// instances, recorded into `bag`.
fn demo(domain: u16, ns: &str, seed: u64, bag: &Path, log: &Path) -> Child {
    let log = std::fs::File::create(log).unwrap();
    Command::new(format!("{ROOT}/launch_scripts/suite.sh"))
        .args([
            "demo",
            "--debug",
            "--no-build",
            "--domain",
            &domain.to_string(),
        ])
        .args(["--ns", ns, "--record"])
        .arg(bag)
        .args(["--", "--seed", &seed.to_string()])
        .env_remove("ROS_AUTOMATIC_DISCOVERY_RANGE")
        .env_remove("ROS_LOCALHOST_ONLY")
        .stdin(Stdio::null())
        .stdout(log.try_clone().unwrap())
        .stderr(log)
        .spawn()
        .unwrap()
}

/// Waits for both, bounded; fails with their logs.
fn finish(mut children: Vec<(Child, &Path)>) {
    let deadline = Instant::now() + Duration::from_secs(180);
    for (child, log) in &mut children {
        loop {
            if let Some(status) = child.try_wait().unwrap() {
                assert!(
                    status.success(),
                    "a suite failed ({status}):\n{}",
                    std::fs::read_to_string(&log).unwrap_or_default()
                );
                break;
            }
            if Instant::now() > deadline {
                // suite.sh stops its own processes on SIGTERM.
                Command::new("kill")
                    .args(["-TERM", &child.id().to_string()])
                    .status()
                    .ok();
                child.wait().ok();
                panic!(
                    "a suite did not finish within 180 s:\n{}",
                    std::fs::read_to_string(&log).unwrap_or_default()
                );
            }
            std::thread::sleep(Duration::from_millis(50));
        }
    }
}

/// The champion's paths on seed `seed`'s instances of maps 1-3 and Fig. 5, in process.
fn paths(seed: u64) -> Vec<Value> {
    rc_suite_tests::demo_in_process(
        &rc_suite_tests::champion(),
        seed,
        rc_shunting::PlannerKind::Shunting,
    )
    .iter()
    .map(|(_, _, path)| rc_suite_tests::path_json(path))
    .collect()
}

/// The bag holds exactly its own suite's four episodes, under its namespace only.
fn check(bag: &Path, ns: &str, other_ns: Option<&str>, seed: u64) {
    let r = read_bag(bag);
    let meta = r["metadata"].as_object().unwrap();
    assert_eq!(
        meta[&format!("{ns}/episode/result")],
        4,
        "{}: {meta:?}",
        bag.display()
    );
    if let Some(other) = other_ns {
        assert!(
            meta.keys().all(|t| !t.starts_with(&format!("{other}/"))),
            "{} recorded the other suite: {meta:?}",
            bag.display()
        );
    }
    let got: Vec<Value> = r["results"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| e["path"].clone())
        .collect();
    assert_eq!(
        got,
        paths(seed),
        "{}: seed {seed}'s episodes",
        bag.display()
    );
}

#[test]
fn suites_on_different_domains_or_namespaces_never_see_each_other() {
    let dir = scratch("isolation");
    let _claims: Vec<_> = [73, 74, 75]
        .map(|d| rc_suite_tests::claim_domain("isolation", d))
        .into();
    // The same namespace on two domains.
    let (a, b) = (dir.join("domain-73"), dir.join("domain-74"));
    let (la, lb) = (dir.join("domain-73.log"), dir.join("domain-74.log"));
    finish(vec![
        (demo(73, "/iso", 2, &a, &la), &la),
        (demo(74, "/iso", 3, &b, &lb), &lb),
    ]);
    check(&a, "/iso", None, 2);
    check(&b, "/iso", None, 3);
    // Two namespaces on one domain.
    let (a, b) = (dir.join("ns-a"), dir.join("ns-b"));
    let (la, lb) = (dir.join("ns-a.log"), dir.join("ns-b.log"));
    finish(vec![
        (demo(75, "/a", 2, &a, &la), &la),
        (demo(75, "/b", 3, &b, &lb), &lb),
    ]);
    check(&a, "/a", Some("/b"), 2);
    check(&b, "/b", Some("/a"), 3);
}
