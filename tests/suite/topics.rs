//! The suite over DDS: world, decision and planner nodes as processes, driven by the
//! evolver node. Episodes over topics must equal the in-process runs exactly.

use std::time::Duration;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rc_decision::Genome;
use rc_evolver::config::Config;
use rc_evolver::evolution::{Evolution, RunResult};
use rc_suite_tests::{Procs, in_process_evolution, small_config};
use serde_json::Value;

const MINUTE: Duration = Duration::from_secs(60);

#[test]
fn a_bridge_builder_over_topics_plays_exactly_as_in_process() {
    let mut p = Procs::new("demo", 61);
    p.suite();
    for seed in [1u64, 4] {
        let out = p.dir.join(format!("demo-{seed}.jsonl"));
        let mut cmd = p.command("evolver_node");
        cmd.args(["demo", "--seed", &seed.to_string(), "--json"])
            .arg(&out);
        p.run_ok("evolver demo", cmd, MINUTE);
        let got = rc_suite_tests::json_lines(&out);
        let want = rc_suite_tests::demo_lines(&Genome::bridge_builder(), seed);
        assert_eq!(got, want, "seed {seed}");
        // Map 3 is bridged and solved; the Fig. 5 wall moved during the episode.
        assert_eq!(got[2]["report"]["outcome"], "success");
        assert!(got[2]["report"]["bridges"].as_u64().unwrap() >= 2);
        let fig5 = got[3]["report"]["events"].as_array().unwrap();
        assert!(fig5.iter().any(|e| e["kind"] == "wall_moved"), "{fig5:?}");
    }
}

#[test]
fn several_genomes_over_topics_play_exactly_as_in_process() {
    // Random genomes (most fail in varied ways: drowned, trapped, stalled, timed out)
    // and the committed champion, each on one instance of every map, step for step.
    let mut p = Procs::new("genomes", 68);
    p.suite();
    let config = Config::default();
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let mut genomes: Vec<Genome> = (0..3)
        .map(|_| rc_evolver::ga::random_genome(config.network, &config.ga, &mut rng))
        .collect();
    genomes.push(rc_suite_tests::champion());
    let mut outcomes = Vec::new();
    for (i, genome) in genomes.iter().enumerate() {
        let file = p.dir.join(format!("genome-{i}.json"));
        std::fs::write(&file, serde_json::to_string(genome).unwrap()).unwrap();
        let out = p.dir.join(format!("genome-{i}.jsonl"));
        let mut cmd = p.command("evolver_node");
        cmd.args(["demo", "--seed", "5", "--genome"])
            .arg(&file)
            .arg("--json")
            .arg(&out);
        p.run_ok("evolver demo", cmd, MINUTE);
        let got = rc_suite_tests::json_lines(&out);
        assert_eq!(got, rc_suite_tests::demo_lines(genome, 5), "genome {i}");
        outcomes.extend(
            got.iter()
                .map(|l| l["report"]["outcome"].as_str().unwrap().to_string()),
        );
    }
    outcomes.sort();
    outcomes.dedup();
    assert!(
        outcomes.len() >= 3,
        "too little variety to mean much: {outcomes:?}"
    );
}

fn run_over_topics(p: &mut Procs, seed: u64, tournaments: u64) -> RunResult {
    let (cmd, out) = rc_suite_tests::evolve_over_topics(p, seed, tournaments, &[]);
    p.run_ok("evolver evolve", cmd, 3 * MINUTE);
    serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap()
}

#[test]
fn an_evolution_over_topics_equals_the_in_process_one() {
    let mut p = Procs::new("evolve", 62);
    p.suite();
    // 16 tournaments: 144 episodes of 40 different random genomes and their children.
    let got = run_over_topics(&mut p, 5, 16);
    let want = in_process_evolution(5, 16);
    assert_eq!(got, want);
    assert_eq!(got.windows.len(), 4);
    assert!(
        got.windows.iter().any(|w| w.solved.iter().any(|&n| n > 0)),
        "{:?}",
        got.windows
    );
}

/// `--ros-args -p a -p b ...`.
fn ros_params(assignments: &[&str]) -> Vec<String> {
    let mut out = vec!["--ros-args".to_string()];
    for a in assignments {
        out.extend(["-p".to_string(), a.to_string()]);
    }
    out
}

/// An evolution over topics with the planner node's parameters `planner` and the
/// evolver's `evolver`, and the in-process run of the same seed with `configure`
/// applied to the configuration: (over topics, in process).
fn evolve_both_ways(
    (name, domain, seed): (&str, u16, u64),
    planner: &[&str],
    evolver: &[&str],
    configure: impl Fn(&mut Config),
) -> (RunResult, RunResult) {
    let mut p = Procs::new(name, domain);
    let node_args = ros_params(planner);
    p.suite_with(&node_args.iter().map(String::as_str).collect::<Vec<_>>());
    let evolver_args = ros_params(evolver);
    let evolver_args: Vec<&std::ffi::OsStr> = evolver_args.iter().map(|a| a.as_ref()).collect();
    let (cmd, out) = rc_suite_tests::evolve_over_topics(&p, seed, 16, &evolver_args);
    p.run_ok("evolver evolve", cmd, 3 * MINUTE);
    let got: RunResult = serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    let mut config = small_config();
    configure(&mut config);
    let mut e = Evolution::new(seed, &config).unwrap();
    let mut want = e.run(16, &mut |_| {}).unwrap();
    (want.settles, want.settle_sweeps) = (0, 0);
    (got, want)
}

#[test]
fn an_evolution_with_the_wavefront_planner_over_topics_equals_the_in_process_one() {
    let (got, want) = evolve_both_ways(
        ("evolve-wavefront", 80, 4),
        &["method:=wavefront"],
        &["config.planner:=wavefront"],
        |c| c.planner = rc_shunting::PlannerKind::Wavefront,
    );
    assert_eq!(got, want);
    // The planner matters: with the shunting field this seed's windows differ.
    assert_ne!(got.windows, in_process_evolution(4, 16).windows);
}

#[test]
fn an_evolution_with_first_move_ties_and_stay_at_peak_over_topics_equals_the_in_process_one() {
    // The tie and plateau rules that are not the defaults (the defaults, random ties,
    // are the plain evolution test's): the planner node follows its parameters, the
    // in-process runner its configuration, and the runs must agree to the byte.
    let (got, want) = evolve_both_ways(
        ("evolve-first-ties", 83, 19),
        &[
            "shunting.move_ties:=first",
            "shunting.plateau:=stay_at_peak",
        ],
        &[
            "config.shunting.move_ties:=first",
            "config.shunting.plateau:=stay_at_peak",
        ],
        |c| {
            c.shunting.move_ties = rc_shunting::MoveTies::First;
            c.shunting.plateau = rc_shunting::Plateau::StayAtPeak;
        },
    );
    assert_eq!(got, want);
    // The rules matter: in these 16 tournaments the defaults solve 3 evaluations, these
    // rules 2.
    assert_ne!(got.windows, in_process_evolution(19, 16).windows);
}

/// Waits (bounded) until the evolver's log shows a closed window, or `file` exists.
fn wait_for(p: &Procs, what: &str, done: &dyn Fn() -> bool, limit: Duration) {
    let deadline = std::time::Instant::now() + limit;
    while !done() {
        assert!(
            std::time::Instant::now() < deadline,
            "{what} within {limit:?}:\n{}",
            p.log("evolver")
        );
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// SIGKILLs one node of the suite once an evolution over topics is under way, starts a
/// new one, and checks that the run ends exactly as an undisturbed one.
fn a_killed_node_does_not_lose_the_run(label: &str, binary: &str, domain: u16) {
    let mut p = Procs::new(&format!("kill-{label}"), domain);
    p.suite();
    let (mut cmd, out) = rc_suite_tests::evolve_over_topics(&p, 7, 40, &[]);
    cmd.args(["-p", "episode_timeout_ms:=1000"]);
    p.spawn("evolver", cmd);
    wait_for(
        &p,
        "the run never got going",
        &|| p.log("evolver").contains("tournaments: solved"),
        MINUTE,
    );
    p.kill(label);
    std::thread::sleep(Duration::from_millis(1500));
    let again = p.command(binary);
    p.spawn(&format!("{label}2"), again);
    wait_for(&p, "the run did not finish", &|| out.exists(), 3 * MINUTE);
    let log = p.log("evolver");
    // Noticed within the deadline: the first re-send comes one timeout after the kill.
    assert!(
        log.contains("without a result within 1s; re-sending"),
        "the evolver never noticed the dead {label}:\n{log}"
    );
    let got: RunResult = serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    assert_eq!(
        got,
        in_process_evolution(7, 40),
        "after killing the {label}"
    );
}

#[test]
fn a_killed_planner_does_not_lose_the_run() {
    a_killed_node_does_not_lose_the_run("planner", "planner_node", 63);
}

#[test]
fn a_killed_world_does_not_lose_the_run() {
    a_killed_node_does_not_lose_the_run("world", "world_node", 69);
}

#[test]
fn a_killed_decision_node_does_not_lose_the_run() {
    a_killed_node_does_not_lose_the_run("decision", "decision_node", 70);
}

#[test]
fn a_killed_evolver_resumes_from_its_checkpoint_with_the_same_result() {
    let mut p = Procs::new("kill-evolver", 71);
    p.suite();
    let ck = p.dir.join("evolve.ck.json");
    // Checkpoint every 2 windows of 4 tournaments.
    let (cmd, out) = rc_suite_tests::evolve_over_topics(
        &p,
        7,
        40,
        &[
            "--checkpoint".as_ref(),
            ck.as_ref(),
            "--checkpoint-every".as_ref(),
            "2".as_ref(),
        ],
    );
    let _ = std::fs::remove_file(&ck);
    p.spawn("evolver", cmd);
    wait_for(&p, "no checkpoint", &|| ck.exists(), MINUTE);
    p.kill("evolver");
    assert!(!out.exists(), "the run finished before it was killed");
    let at: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&ck).unwrap()).unwrap();
    assert!(at["tournaments"].as_u64().unwrap().is_multiple_of(8));
    let mut resume = p.command("evolver_node");
    resume
        .args(["evolve", "--eval", "topics", "--resume"])
        .arg(&ck)
        .arg("--json")
        .arg(&out);
    p.run_ok("evolver --resume", resume, 3 * MINUTE);
    let got: RunResult = serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    assert_eq!(got, in_process_evolution(7, 40));
}

#[test]
fn cyclone_dds_sees_the_topics_and_plays_the_decision_node() {
    let python = std::env::var("RC_PYTHON").unwrap_or_else(|_| "python3".into());
    let mut p = Procs::new("cyclone", 64);
    for (label, binary) in [("world", "world_node"), ("planner", "planner_node")] {
        let cmd = p.command(binary);
        p.spawn(label, cmd);
    }
    let genome = Genome::bridge_builder();
    let table = p.dir.join("table.json");
    std::fs::write(&table, rc_suite_tests::table_json(&genome)).unwrap();
    let report = p.dir.join("cyclone.json");
    let mut peer = std::process::Command::new(&python);
    peer.arg(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/interop/cyclone_peer.py"
    ))
    .arg(p.domain.to_string())
    .arg(&table)
    .arg(&report)
    .arg("4");
    p.spawn("cyclone", peer);
    let out = p.dir.join("demo.jsonl");
    let mut cmd = p.command("evolver_node");
    cmd.args(["demo", "--seed", "1", "--json"]).arg(&out).args([
        "--ros-args",
        "-p",
        "expect_nodes:=2",
    ]);
    p.run_ok("evolver demo", cmd, 2 * MINUTE);
    // Cyclone answered every decision request: the episodes are the in-process ones.
    assert_eq!(
        rc_suite_tests::json_lines(&out),
        rc_suite_tests::demo_lines(&genome, 1)
    );
    let deadline = std::time::Instant::now() + MINUTE;
    while !report.exists() {
        assert!(
            std::time::Instant::now() < deadline,
            "the Cyclone peer wrote no report:\n{}",
            p.log("cyclone")
        );
        std::thread::sleep(Duration::from_millis(50));
    }
    std::thread::sleep(Duration::from_millis(200));
    let r: Value = serde_json::from_str(&std::fs::read_to_string(&report).unwrap()).unwrap();
    // Cyclone matched readers typed with the ROS 2 names to the suite's writers.
    for topic in ["rt/world/objects", "rt/planner/next_cell", "rt/clock"] {
        assert!(
            r["received"][topic].as_u64().unwrap_or(0) > 0,
            "nothing on {topic}: {r}"
        );
    }
    // It decoded the occupancy grid: a 20x20 map with water and traps in it.
    let grids = r["occupancy"].as_array().unwrap();
    assert!(!grids.is_empty(), "no occupancy grid decoded");
    for g in grids {
        assert_eq!(
            (g["width"].as_u64(), g["height"].as_u64()),
            (Some(20), Some(20))
        );
        assert!(g["occupied"].as_u64().unwrap() >= 20, "{g}");
        assert_eq!(g["frame"], "map");
    }
    // And the results it decoded are the episodes the evolver saw.
    let demo = rc_suite_tests::json_lines(&out);
    let results = r["results"].as_array().unwrap();
    assert_eq!(results.len(), 4);
    for (res, d) in results.iter().zip(&demo) {
        assert_eq!(res["steps"], d["report"]["steps"]);
        assert_eq!(res["path"], rc_suite_tests::path_pairs(d));
    }
    assert!(r["decisions_sent"].as_u64().unwrap() > 100);
}

#[test]
fn local_evolution_publishes_windows_and_shows_champions_through_the_nodes() {
    let mut p = Procs::new("local", 65);
    p.suite();
    let out = p.dir.join("local.json");
    let mut cmd = p.command("evolver_node");
    // Seed 3 reaches map 1's criterion by 3,000 tournaments; windows of 250 as in the
    // paper, a champion episode through the nodes every 4 windows.
    cmd.args([
        "evolve",
        "--eval",
        "local",
        "--seed",
        "3",
        "--max-tournaments",
        "4000",
        "--json",
    ])
    .arg(&out);
    let run = p.run_ok("evolver local", cmd, 2 * MINUTE);
    let log = String::from_utf8_lossy(&run.stderr);
    let got: RunResult = serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    let mut want = Evolution::new(3, &Config::default())
        .unwrap()
        .run(4000, &mut |_| {})
        .unwrap();
    // Local mode counts its settles; the rest is the in-process run, champions or not.
    (want.settles, want.settle_sweeps) = (got.settles, got.settle_sweeps);
    assert_eq!(got, want);
    assert_eq!(log.matches("tournaments: solved").count(), 16);
    // Champions exist from early on; each showing is one episode per training map.
    let shown = log.matches("champion on map").count();
    assert!(
        shown >= 3 && shown.is_multiple_of(3),
        "{shown} champion episodes:\n{log}"
    );
}

#[test]
fn nodes_exit_cleanly_on_sigterm() {
    let mut p = Procs::new("sigterm", 67);
    p.suite();
    let mut cmd = p.command("evolver_node");
    cmd.args(["demo", "--seed", "2"]);
    p.run_ok("evolver demo", cmd, MINUTE);
    for label in ["world", "decision", "planner"] {
        let status = p.terminate(label, Duration::from_secs(10));
        assert!(
            status.success(),
            "{label} exited with {status}:\n{}",
            p.log(label)
        );
        assert!(
            p.log(label).contains("stopping; dropped"),
            "{}",
            p.log(label)
        );
    }
}

#[test]
fn a_short_soak_loses_no_episode() {
    // The soak binary's own check, at CI size: 50 tournaments over topics equal the
    // in-process run (`cargo run --release -p rc_suite_tests --bin soak` is the long one).
    let mut p = Procs::new("soak", 76);
    let mut cmd = std::process::Command::new(rc_suite_tests::bin("soak"));
    cmd.args(["--episodes", "450"]).env("ROS_DOMAIN_ID", "76");
    let out = p.run_ok("soak", cmd, 3 * MINUTE);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("soak: 450 episodes over topics")
            && text.contains("result: identical to the in-process evolution"),
        "{text}"
    );
}
