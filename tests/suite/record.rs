//! Recording: `suite.sh demo` records every topic of its namespace into a rosbag2 bag
//! that the independent readers (rosbags, strict, and mcap + mcap-ros2-support) decode
//! in full, with the counts of metadata.yaml, and whose episode results are the
//! in-process trajectories.

use std::process::Command;
use std::time::Duration;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rc_decision::{DecisionTable, Genome};
use rc_evolver::Runner;
use rc_suite_tests::Procs;
use rc_world::{EpisodeRules, Instance, MapConfig, MapKind};
use serde_json::Value;

const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/..");

#[test]
fn the_demo_is_recorded_and_the_bag_opens_in_independent_readers() {
    let mut p = Procs::new("record", 69);
    let bag = p.dir.join("demo_bag");
    let mut cmd = Command::new(format!("{ROOT}/launch_scripts/suite.sh"));
    cmd.args([
        "demo",
        "--debug",
        "--no-build",
        "--domain",
        "69",
        "--ns",
        "/rec",
        "--record",
    ])
    .arg(&bag);
    p.run_ok("suite.sh demo", cmd, Duration::from_secs(120));

    let python = std::env::var("RC_PYTHON").unwrap_or_else(|_| "python3".into());
    let out = Command::new(&python)
        .arg(format!("{ROOT}/nodes/recorder/tests/read_bag.py"))
        .arg(&bag)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "readers failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let r: Value = serde_json::from_slice(&out.stdout).unwrap();
    let meta = r["metadata"].as_object().unwrap();
    for topic in ["state", "move", "objects", "occupancy", "animat"] {
        assert!(
            meta.contains_key(&format!("/rec/world/{topic}")),
            "{meta:?}"
        );
    }
    // Every message the metadata counts, both readers decoded.
    for (topic, n) in meta {
        let n = n.as_u64().unwrap();
        for reader in ["rosbags", "mcap"] {
            assert_eq!(
                r[reader][topic].as_u64().unwrap_or(0),
                n,
                "{reader} on {topic}"
            );
        }
    }
    assert_eq!(r["metadata"]["/rec/episode/result"], 4);
    assert!(r["metadata"]["/rec/planner/landscape"].as_u64().unwrap() > 100);

    // The recorded episodes are the champion's in-process ones (seed 1 instances).
    let champion: Genome = serde_json::from_str(
        &std::fs::read_to_string(format!("{ROOT}/launch_scripts/champion.json")).unwrap(),
    )
    .unwrap();
    let c = MapConfig::default();
    let mut runner = Runner::new(
        c.width,
        c.height,
        Default::default(),
        EpisodeRules::default(),
    )
    .unwrap();
    let table = DecisionTable::new(&champion);
    let results = r["results"].as_array().unwrap();
    for (kind, rec) in [
        MapKind::Bridged,
        MapKind::Narrow,
        MapKind::Wide,
        MapKind::Dynamic,
    ]
    .iter()
    .zip(results)
    {
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let instance = Instance::generate(*kind, &c, &mut rng).unwrap();
        let mut path = Vec::new();
        let report = runner.run(&instance, &table, Some(&mut path));
        let want: Vec<Value> = path.iter().map(|c| serde_json::json!([c.x, c.y])).collect();
        assert_eq!(rec["path"], Value::Array(want), "{kind:?}");
        assert_eq!(rec["steps"], report.steps);
    }
}
