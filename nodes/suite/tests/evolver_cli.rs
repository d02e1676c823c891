//! The `evolver` command line: JSON shape, byte-identical output whatever `--jobs`, and
//! errors that name the bad value.

use std::path::PathBuf;
use std::process::{Command, Output};

fn evolver(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_evolver"))
        .args(args)
        .output()
        .expect("the evolver binary runs")
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("rc-evolver-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn single_run_json_has_the_documented_fields() {
    let path = scratch("single.json");
    let o = evolver(&[
        "run",
        "--seed",
        "1",
        "--max-tournaments",
        "600",
        "--json",
        path.to_str().unwrap(),
        "-q",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    assert_eq!(v["seed"], 1);
    assert_eq!(v["tournaments"], 600);
    assert_eq!(v["stopped"], "limit");
    assert_eq!(v["params"]["ga"]["population"], 250);
    assert_eq!(v["params"]["shunting"]["e"], 15.0);
    let windows = v["windows"].as_array().unwrap();
    assert_eq!(windows.len(), 2);
    assert_eq!(windows[1]["tournaments"], 500);
    assert_eq!(windows[0]["solved"].as_array().unwrap().len(), 3);
    assert!(windows[0]["solved_all"].is_u64());
    let reached = v["reached_80"].as_array().unwrap();
    assert_eq!(reached.len(), 3);
    assert!(
        reached.iter().all(|r| r.is_null()),
        "600 tournaments are too few: {reached:?}"
    );
}

#[test]
fn parallel_runs_are_byte_identical_whatever_the_jobs() {
    let one = scratch("jobs1.json");
    let two = scratch("jobs2.json");
    let runs = |path: &PathBuf, jobs: &str, extra: &[&str]| {
        let mut args = vec![
            "run",
            "--seed",
            "7",
            "--runs",
            "3",
            "--jobs",
            jobs,
            "--max-tournaments",
            "500",
            "--json",
            path.to_str().unwrap(),
            "-q",
        ];
        args.extend(extra);
        let o = evolver(&args);
        assert!(o.status.success(), "{}", stderr(&o));
        std::fs::read(path).unwrap()
    };
    let (a, b) = (runs(&one, "1", &[]), runs(&two, "2", &[]));
    assert_eq!(a, b);
    // With random move ties (the default) each episode draws from its own stream: still
    // exact, and other windows than with first ties.
    let first = ["--move-ties", "first"];
    let (c, d) = (runs(&one, "1", &first), runs(&two, "2", &first));
    assert_eq!(c, d);
    let windows = |bytes: &[u8]| {
        let v: serde_json::Value = serde_json::from_slice(bytes).unwrap();
        v["runs"][0]["windows"].clone()
    };
    assert_ne!(windows(&a), windows(&c));
    let v: serde_json::Value = serde_json::from_slice(&a).unwrap();
    let seeds: Vec<u64> = v["runs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["seed"].as_u64().unwrap())
        .collect();
    assert_eq!(seeds, vec![7, 8, 9]);
    assert_eq!(v["summary"]["runs"], 3);
    assert_eq!(v["summary"]["maps"][2]["never"], 3);
}

#[test]
fn bad_values_are_named_in_the_error() {
    let o = evolver(&["run", "--seed", "1", "--decay", "5"]);
    assert!(!o.status.success());
    assert!(
        stderr(&o).contains("A = 5 would let activity diverge"),
        "{}",
        stderr(&o)
    );
    let o = evolver(&["run", "--seed", "1", "--stones", "1"]);
    assert!(
        stderr(&o).contains("map3: 1 stones cannot bridge a river 2 cells wide"),
        "{}",
        stderr(&o)
    );
    let o = evolver(&["run", "--seed", "1", "--config", "/nonexistent/config.json"]);
    assert!(
        stderr(&o).contains("reading config /nonexistent/config.json"),
        "{}",
        stderr(&o)
    );
    let bad = scratch("bad.json");
    std::fs::write(&bad, r#"{"ga": {"populaton": 10}}"#).unwrap();
    let o = evolver(&["run", "--seed", "1", "--config", bad.to_str().unwrap()]);
    assert!(
        stderr(&o).contains("unknown field `populaton`"),
        "{}",
        stderr(&o)
    );
    let o = evolver(&["run", "--seed", "1", "--population", "2"]);
    assert!(
        stderr(&o).contains("ga.population = 2 is invalid: must be at least 3"),
        "{}",
        stderr(&o)
    );
    let o = evolver(&["run", "--seed", "1", "--runs", "0"]);
    assert!(
        stderr(&o).contains("--runs must be between 1 and 100000, got 0"),
        "{}",
        stderr(&o)
    );
    let o = evolver(&["run", "--seed", "x"]);
    assert!(stderr(&o).contains("invalid value 'x'"), "{}", stderr(&o));
}

#[test]
fn a_config_file_is_read_and_echoed_in_params() {
    let cfg = scratch("small.json");
    std::fs::write(&cfg, r#"{"ga": {"population": 30}, "map": {"stones": 12}}"#).unwrap();
    let out = scratch("small-out.json");
    let o = evolver(&[
        "run",
        "--seed",
        "2",
        "--max-tournaments",
        "10",
        "--config",
        cfg.to_str().unwrap(),
        "--traps",
        "5",
        "--json",
        out.to_str().unwrap(),
        "-q",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    assert_eq!(v["params"]["ga"]["population"], 30);
    assert_eq!(v["params"]["map"]["stones"], 12);
    assert_eq!(v["params"]["map"]["traps"], 5);
    assert!(
        String::from_utf8_lossy(&o.stdout)
            .contains("seed 2: stopped by Limit after 10 tournaments")
    );
}

#[test]
fn replicate_writes_table1_beside_the_papers() {
    let out = scratch("replicate");
    let o = evolver(&[
        "replicate",
        "--runs",
        "2",
        "--seed",
        "2",
        "--max-tournaments",
        "4000",
        "--out",
        out.to_str().unwrap(),
        "-q",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let csv = std::fs::read_to_string(out.join("table1.csv")).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 7);
    assert_eq!(
        lines[0],
        "map,source,runs,reached,never,mean,best,worst,stdev,median"
    );
    // Seeds 2 and 3 learn map 1 at 3,750 and 3,250 tournaments (see the README).
    assert_eq!(lines[1], "1,ours,2,2,0,3500.0,3250,3750,353.6,3500.0");
    assert_eq!(lines[2], "1,paper,15,15,0,5700.0,4000,8250,1203.4,");
    assert_eq!(lines[3], "2,ours,2,0,2,,,,,");
    let md = std::fs::read_to_string(out.join("table1.md")).unwrap();
    assert!(
        md.contains(
            "| 1 | 2 of 2 | 3500.0 | 3500.0 | 3250 | 3750 | 353.6 | 5700.0 | 4000 | 8250 | 1203.4 |"
        ),
        "{md}"
    );
    assert!(md.contains("| 3 | 3250 | - | - | 4000 | Limit |"), "{md}");
    assert!(md.contains("not reached within 4000 tournaments"));
    assert!(md.contains("\"population\": 250"));
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("replicate.json")).unwrap())
            .unwrap();
    assert_eq!(v["runs"].as_array().unwrap().len(), 2);
    assert_eq!(v["summary"]["maps"][0]["reached"], 2);
}

/// Width and height from a PNG's header.
fn png_size(path: &std::path::Path) -> (u32, u32) {
    let bytes = std::fs::read(path).unwrap();
    assert_eq!(
        &bytes[..8],
        b"\x89PNG\r\n\x1a\n",
        "{} is not a PNG",
        path.display()
    );
    let be = |i: usize| u32::from_be_bytes(bytes[i..i + 4].try_into().unwrap());
    (be(16), be(20))
}

#[test]
fn figures_are_drawn_from_replicated_runs() {
    let out = scratch("figures");
    // Seeds 2 and 3 meet the stopping rule within 9,500 tournaments.
    let o = evolver(&[
        "replicate",
        "--runs",
        "2",
        "--seed",
        "2",
        "--max-tournaments",
        "9500",
        "--out",
        out.to_str().unwrap(),
        "-q",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = evolver(&[
        "figures",
        "--runs",
        out.join("replicate.json").to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let said = String::from_utf8_lossy(&o.stdout);
    assert!(
        said.contains("champion_map3.png (champion of seed 3)"),
        "{said}"
    );
    assert_eq!(png_size(&out.join("fig3_maps.png")), (3 * 440 + 40, 468));
    assert_eq!(
        png_size(&out.join("fig2_landscapes.png")),
        (3 * 440 + 40, 492)
    );
    assert_eq!(png_size(&out.join("fig4_solves.png")), (1100, 420));
    assert_eq!(png_size(&out.join("champion_map3.png")), (440, 468));
    assert!(
        said.contains("fig5_dynamic.png (champion of seed 3)"),
        "{said}"
    );
    assert_eq!(png_size(&out.join("fig5_dynamic.png")), (3 * 440 + 40, 468));
    // Both champions play the paper's correct strategy (the table's exact rows).
    let o = evolver(&[
        "strategies",
        "--runs",
        out.join("replicate.json").to_str().unwrap(),
        "--out",
        out.join("strategies.md").to_str().unwrap(),
        "--instances",
        "20",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        String::from_utf8_lossy(&o.stdout),
        format!(
            "seed 2: correct\nseed 3: correct\nwrote {}\n",
            out.join("strategies.md").display()
        )
    );
    let md = std::fs::read_to_string(out.join("strategies.md")).unwrap();
    assert!(
        md.contains("| 3 | 7000 | **correct** | yes, yes, yes, yes | no |"),
        "{md}"
    );
    assert!(
        md.ends_with("Split over the runs: correct 2 (of 2).\n"),
        "{md}"
    );
    let o = evolver(&[
        "figures",
        "--runs",
        "/nonexistent.json",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(
        stderr(&o).contains("reading /nonexistent.json"),
        "{}",
        stderr(&o)
    );
    let o = evolver(&["figures", "--font", "/nonexistent.ttf"]);
    assert!(
        stderr(&o).contains("install fonts-dejavu-core"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn results_regenerates_every_table_and_figure() {
    let out = scratch("results");
    let dir = out.to_str().unwrap();
    let o = evolver(&[
        "results",
        "--runs",
        "3",
        "--max-tournaments",
        "9000",
        "--out",
        dir,
        "-q",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    for f in [
        "table1.md",
        "table1.csv",
        "replicate.json",
        "fig2_landscapes.png",
        "fig3_maps.png",
        "fig4_solves.png",
        "champion_map3.png",
        "fig5_dynamic.png",
        "strategies.md",
    ] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    let md = std::fs::read_to_string(out.join("strategies.md")).unwrap();
    assert!(md.contains("| 3 | 7000 | **correct** |"), "{md}");
    // With --choices, every row of the study gets its own replication.
    let small = scratch("results-choices");
    let o = evolver(&[
        "results",
        "--runs",
        "1",
        "--max-tournaments",
        "250",
        "--out",
        small.to_str().unwrap(),
        "-q",
        "--choices",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    // Each row's table records the configuration with its one change.
    for (name, change) in [
        ("first-ties-100", r#""move_ties": "first""#),
        ("plateau-stay", r#""plateau": "stay""#),
        ("until-failure", r#""evaluation": "until_failure""#),
        ("weights-distance", r#""weights": "distance""#),
        ("stones-20", r#""stones": 20"#),
        ("step-limit-200", r#""step_limit": 200"#),
        ("traps-5", r#""traps": 5"#),
        ("init-range-0.5", r#""init_range": 0.5"#),
        ("iota-zero-insulate", r#""zero_iota": "insulate""#),
        ("one-decision", r#""step_order": "one_decision""#),
        ("spare-all-tied", r#""ties": "spare_all_tied""#),
        ("staged", r#""curriculum": "staged""#),
        (
            "iota-zero-insulate-plateau-stay",
            r#""zero_iota": "insulate""#,
        ),
        ("random-ties", r#""step_limit": 100"#),
        ("random-ties-stay", r#""plateau": "stay""#),
        ("random-ties-peak", r#""plateau": "stay_at_peak""#),
        ("random-ties-stay-200", r#""step_limit": 200"#),
        ("random-ties-peak-200", r#""plateau": "stay_at_peak""#),
        ("random-ties-200-traps-5", r#""traps": 5"#),
        (
            "random-ties-200-until-failure",
            r#""evaluation": "until_failure""#,
        ),
        ("init-range-0.75", r#""init_range": 0.75"#),
        ("population-500", r#""population": 500"#),
    ] {
        let table =
            std::fs::read_to_string(small.join("choices").join(name).join("table1.md")).unwrap();
        assert!(
            table.contains("Made by `evolver replicate"),
            "{name}: {table}"
        );
        assert!(table.contains(change), "{name} lacks {change}: {table}");
        let dir = small.join("choices").join(name);
        assert!(
            dir.join("strategies.md").is_file(),
            "{name}: no strategies.md"
        );
        assert_eq!(
            dir.join("fig4_solves.png").exists(),
            name == "iota-zero-insulate",
            "{name}: figures"
        );
        // Candidates for the default are replicated on the fresh seeds too.
        let fresh = dir.join("seeds-101").join("table1.md");
        assert_eq!(
            fresh.is_file(),
            ["first-ties-100", "random-ties-peak-200", "population-500"].contains(&name),
            "{name}: seeds 101-"
        );
        if fresh.is_file() {
            let table = std::fs::read_to_string(&fresh).unwrap();
            assert!(table.contains("--seed 101"), "{table}");
            assert!(table.contains(change), "{name} lacks {change}: {table}");
            assert!(table.contains("| 101 |"), "{table}");
        }
    }
    // So is the default.
    let fresh = std::fs::read_to_string(small.join("seeds-101").join("table1.md")).unwrap();
    assert!(fresh.contains("| 101 |"), "{fresh}");
}

#[test]
fn a_killed_run_resumed_from_its_checkpoint_ends_as_the_undisturbed_run() {
    let args = |json: &PathBuf| {
        vec![
            "run".to_string(),
            "--seed".into(),
            "3".into(),
            "--max-tournaments".into(),
            "6000".into(),
            "--json".into(),
            json.to_str().unwrap().into(),
            "-q".into(),
        ]
    };
    let whole = scratch("whole.json");
    let o = evolver(&args(&whole).iter().map(String::as_str).collect::<Vec<_>>());
    assert!(o.status.success(), "{}", stderr(&o));
    // The same run, checkpointed every 2 windows, SIGKILLed once a checkpoint exists.
    let (ck, resumed) = (scratch("run.ck.json"), scratch("resumed.json"));
    let _ = std::fs::remove_file(&ck);
    let mut child = Command::new(env!("CARGO_BIN_EXE_evolver"))
        .args(args(&resumed))
        .args([
            "--checkpoint",
            ck.to_str().unwrap(),
            "--checkpoint-every",
            "2",
        ])
        .spawn()
        .unwrap();
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(60);
    while !ck.exists() {
        assert!(
            std::time::Instant::now() < deadline,
            "no checkpoint within 60 s"
        );
        if let Some(status) = child.try_wait().unwrap() {
            panic!("the run ended ({status}) before it was killed");
        }
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    assert!(!resumed.exists(), "killed before it finished");
    let at: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&ck).unwrap()).unwrap();
    let at = at["tournaments"].as_u64().unwrap();
    assert!(
        at > 0 && at < 6000 && at.is_multiple_of(500),
        "checkpoint at {at}"
    );
    let o = evolver(&[
        "run",
        "--resume",
        ck.to_str().unwrap(),
        "--json",
        resumed.to_str().unwrap(),
        "-q",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        std::fs::read_to_string(&resumed).unwrap(),
        std::fs::read_to_string(&whole).unwrap()
    );
    // Resuming is refused with the reason when the options would change the run.
    let o = evolver(&["run", "--resume", ck.to_str().unwrap(), "--stones", "20"]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("--resume takes its configuration from the checkpoint"));
    let o = evolver(&["run", "--resume", "/nonexistent/ck.json"]);
    assert!(
        stderr(&o).contains("reading checkpoint /nonexistent/ck.json"),
        "{}",
        stderr(&o)
    );
    let o = evolver(&["run", "--resume", ck.to_str().unwrap(), "--seed", "4"]);
    assert!(stderr(&o).contains("cannot be used with"), "{}", stderr(&o));
}

#[test]
fn anatomy_reports_each_window_and_the_single_entry_changes() {
    let out = scratch("anatomy.md");
    let o = evolver(&[
        "anatomy",
        "--seed",
        "3",
        "--max-tournaments",
        "500",
        "--every",
        "1",
        "--instances",
        "2",
        "--move-ties",
        "random",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let md = std::fs::read_to_string(&out).unwrap();
    assert!(md.contains("Made by `evolver anatomy --seed 3"), "{md}");
    // One row per window, each with 250 births.
    for t in [250, 500] {
        assert!(md.contains(&format!("\n| {t} | ")), "no row for {t}: {md}");
    }
    assert_eq!(md.matches(" | 250 / ").count(), 2, "{md}");
    assert!(md.contains("Stopped after 500 tournaments (the tournament limit)."));
    assert!(md.contains("each of its 2420 single-entry"), "{md}");
    assert_eq!(md.lines().filter(|l| l.contains("(was ")).count(), 10);
}
