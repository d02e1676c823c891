//! `planner generate` and `planner bench`: maps and scenarios written, read back and
//! planned; the wavefront is optimal on every scenario, the field reaches every goal;
//! bad files are refused with the line that is wrong.

use std::process::Command;

fn planner(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_planner"))
        .args(args)
        .env("RUST_BACKTRACE", "0")
        .output()
        .unwrap()
}

#[test]
fn generated_scenarios_are_planned_and_reported() {
    let dir = std::env::temp_dir().join(format!("rc-planner-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("rooms");
    let o = planner(&[
        "generate",
        "--kind",
        "rooms",
        "--size",
        "33",
        "--room",
        "6",
        "--scenarios",
        "8",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (map, scen) = (dir.join("rooms.map"), dir.join("rooms.map.scen"));
    let text = std::fs::read_to_string(&map).unwrap();
    assert!(
        text.starts_with("type octile\nheight 33\nwidth 33\nmap\n"),
        "{text}"
    );
    for (planner_name, want) in [
        (
            "wavefront",
            "reached 8 of 8; length / optimal mean 1.0000 worst 1.0000",
        ),
        ("shunting", "reached 8 of 8; length / optimal mean"),
    ] {
        let json = dir.join(format!("{planner_name}.json"));
        let o = planner(&[
            "bench",
            "--map",
            map.to_str().unwrap(),
            "--scen",
            scen.to_str().unwrap(),
            "--planner",
            planner_name,
            "--json",
            json.to_str().unwrap(),
        ]);
        let stdout = String::from_utf8_lossy(&o.stdout);
        assert!(
            o.status.success() && stdout.contains(want),
            "{planner_name}: {stdout}"
        );
        let v: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
        assert_eq!(v["summary"]["reached"], 8);
        assert_eq!(v["scenarios"].as_array().unwrap().len(), 8);
    }
    // A bad map names its line.
    std::fs::write(&map, "type octile\nheight 1\nwidth 2\nmap\n.x\n").unwrap();
    let o = planner(&[
        "bench",
        "--map",
        map.to_str().unwrap(),
        "--scen",
        scen.to_str().unwrap(),
    ]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        !o.status.success() && err.contains("line 5: unknown terrain 'x' at column 1"),
        "{err}"
    );
}
