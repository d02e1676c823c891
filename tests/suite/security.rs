//! DDS Security (SROS2): with `launch_scripts/suite.sh --secure` every node joins with its
//! enclave's credentials from a keystore `launch_scripts/keystore.sh` made; the nodes work
//! as before and the recorder records, while participants without credentials, ROS 2
//! itself (rclpy on Fast DDS) and Cyclone DDS, can neither read nor write any suite topic.

use std::time::Duration;

use rc_suite_tests::{Procs, read_bag};
use serde_json::{Value, json};

const MINUTE: Duration = Duration::from_secs(60);
const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/..");

#[test]
fn with_credentials_the_suite_works_and_without_nothing_is_read_or_written() {
    let domain = 132;
    let mut p = Procs::new("security", domain);
    let keystore = p.dir.join("keystore");
    let bag = p.dir.join("bag");

    // The suite's nodes and its recorder, secure; suite.sh makes the keystore.
    let mut suite = std::process::Command::new(format!("{ROOT}/launch_scripts/suite.sh"));
    suite
        .args(["nodes", "--secure", "--debug", "--no-build", "--domain"])
        .arg(domain.to_string())
        .arg("--record")
        .arg(&bag)
        .env("ROS_SECURITY_KEYSTORE", &keystore);
    p.spawn("suite", suite);
    p.wait_for_log(
        "suite",
        |l| l.contains("nodes running"),
        Duration::from_secs(30),
    );
    for enclave in ["world", "decision", "planner", "evolver", "recorder"] {
        let dir = keystore.join("enclaves/rc").join(enclave);
        for file in rc_ros::security::ENCLAVE_FILES {
            assert!(dir.join(file).exists(), "{} has no {file}", dir.display());
        }
    }

    // ROS 2 itself without credentials: it looks for the nodes briefly (what shows that
    // it cannot see them is the graph and the samples while the demo runs), then listens.
    let report = p.dir.join("rclpy.json");
    let mut probe = rc_suite_tests::rclpy("rclpy_probe.py", domain);
    probe
        .args(["--patience", "3"])
        .arg(&report)
        .args(["world", "decision", "planner"]);
    p.spawn("rclpy", probe);
    p.wait_for_file(&report.with_extension("json.ready"), "rclpy", 2 * MINUTE);

    // Cyclone DDS without credentials, while the demo runs, matches no suite reader to
    // write to.
    let corpus = p.dir.join("corpus.json");
    let spec: Vec<_> = rc_suite_tests::hostile::corpus(3, 1)
        .into_iter()
        .filter(|s| s.topic == "rt/episode/spec")
        .collect();
    std::fs::write(&corpus, serde_json::to_string(&spec).unwrap()).unwrap();
    let python = std::env::var("RC_PYTHON").unwrap_or_else(|_| "python3".into());
    let mut flood = std::process::Command::new(python);
    flood
        .arg(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/interop/cyclone_flood.py"
        ))
        .arg(domain.to_string())
        .arg(&corpus)
        .arg(p.dir.join("flood.json"))
        .args(["--seconds", "2", "--match-timeout", "10"]);
    p.spawn("cyclone", flood);

    // The demo, its evolver holding credentials too: the in-process episodes.
    let demo = p.dir.join("demo.jsonl");
    let mut cmd = p.command("evolver_node");
    cmd.args(["demo", "--seed", "1", "--json"])
        .arg(&demo)
        .args([
            "--ros-args",
            "--enclave",
            "/rc/evolver",
            "-p",
            "expect_nodes:=4",
        ])
        .env("ROS_SECURITY_ENABLE", "true")
        .env("ROS_SECURITY_STRATEGY", "Enforce")
        .env("ROS_SECURITY_KEYSTORE", &keystore);
    let run = p.run_ok("evolver demo", cmd, 2 * MINUTE);
    assert_eq!(
        rc_suite_tests::json_lines(&demo),
        rc_suite_tests::demo_lines(&rc_decision::Genome::bridge_builder(), 1),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );

    let status = p.finished("cyclone", MINUTE);
    assert_eq!(status.code(), Some(2), "{}", p.log("cyclone"));
    assert!(
        p.log("cyclone")
            .contains("no suite reader matched within 10.0 s on: rt/episode/spec"),
        "{}",
        p.log("cyclone")
    );

    // rclpy saw no suite node, no topic of theirs and no message.
    std::fs::write(report.with_extension("json.stop"), "").unwrap();
    p.wait_for_file(&report, "rclpy", MINUTE);
    let r: Value = serde_json::from_str(&std::fs::read_to_string(&report).unwrap()).unwrap();
    // The graph as the probe began to listen, and after the demo (when it shows the
    // probe's own subscriptions and the Cyclone writer's topic too).
    let at_start = ["/world/state", "/episode/result", "/clock", "/world/animat"];
    for (graph, topics) in [("graph", &at_start[..]), ("graph_at_end", &at_start[..2])] {
        assert_eq!(
            r[graph]["nodes"],
            json!([["rclpy_probe", "/"]]),
            "{}",
            p.log("rclpy")
        );
        for topic in topics {
            assert!(r[graph]["topics"].get(topic).is_none(), "{}", r[graph]);
        }
    }
    assert_eq!(
        r["errors"],
        json!([
            "nodes missing after 3 s: ['decision', 'planner', 'world']",
            "a late joiner got no /world/occupancy within 3 s"
        ])
    );
    for heard in ["clock", "markers", "landscape_grids", "rosout", "occupancy"] {
        assert_eq!(r[heard], json!([]), "rclpy heard {heard}: {}", r[heard]);
    }

    // The recorder, with credentials, has the demo's four results.
    // (suite.sh stops its nodes, the recorder first, and exits 143 on SIGTERM.)
    let status = p.terminate("suite", MINUTE);
    assert_eq!(status.code(), Some(143), "{}", p.log("suite"));
    // Each episode the evolver re-sent (a spec sent before a node's secure handshake with
    // the evolver had finished is lost, and sent again at the deadline) is one spec more.
    let demo_log = String::from_utf8_lossy(&run.stderr);
    let resent: u64 = demo_log
        .lines()
        .filter_map(|l| {
            let head = &l[..l.find(" episode(s) without a result within ")?];
            head.rsplit(' ').next()?.parse::<u64>().ok()
        })
        .sum();
    let b = read_bag(&bag);
    let (specs, results) = (
        b["metadata"]["/episode/spec"].as_u64().unwrap_or_default(),
        b["metadata"]["/episode/result"]
            .as_u64()
            .unwrap_or_default(),
    );
    // The recorder's own handshake with the evolver can end after the first specs went
    // out (the evolver waits for the graph to show the readers, not for the handshake,
    // and nothing re-sends a spec the recorder alone missed): those it has not. The
    // results, sent at the episodes' end, it has.
    assert!(specs <= 4 + resent, "{}\n{demo_log}", b["metadata"]);
    assert!(
        (4..=4 + resent).contains(&results),
        "{results} results: {}\n{demo_log}",
        b["metadata"]
    );
}

#[test]
fn an_enforced_enclave_without_credentials_is_refused_with_the_file_it_lacks() {
    let mut p = Procs::new("security-missing", 133);
    let mut cmd = p.command("world_node");
    cmd.args(["--ros-args", "--enclave", "/rc/nobody"])
        .env("ROS_SECURITY_ENABLE", "true")
        .env("ROS_SECURITY_STRATEGY", "Enforce")
        .env("ROS_SECURITY_KEYSTORE", p.dir.join("keystore"));
    let out = p.run("world", cmd, MINUTE);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains(
            "ROS_SECURITY_STRATEGY=Enforce: enclave /rc/nobody has no identity_ca.cert.pem in "
        ) && err.contains(
            "keystore/enclaves/rc/nobody (make the keystore with launch_scripts/keystore.sh)"
        ),
        "{err}"
    );
}
