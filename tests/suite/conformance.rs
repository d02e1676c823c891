//! The planner conformance kit (`planner_conformance`) run on both of our planners and
//! on the Python template (`examples/rclpy_planner.py`, rclpy on Fast DDS), which must
//! pass every scenario, and on two planners that must not: a naive one on an
//! independent DDS implementation (`tests/interop/naive_planner.py`, Cyclone DDS), and a
//! process that is no planner at all.

use std::time::Duration;

use rc_suite_tests::{Procs, bin, ros_env};

const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/..");

/// Runs the kit on `planner` on `domain`; its exit status and report.
fn kit(label: &str, domain: u16, planner: &[&str], extra: &[&str]) -> (bool, String) {
    let mut p = Procs::new(label, domain);
    let mut cmd = p.command("planner_conformance");
    ros_env(&mut cmd, domain); // for an rclpy planner; the others ignore it
    cmd.args(extra).arg("--").args(planner);
    let out = p.run(label, cmd, Duration::from_secs(120));
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    (out.status.success(), text)
}

const ALL_PASS: &str = "ok    answers
ok    obstacles
ok    target
ok    change
ok    stale
5 of 5 scenarios passed
";

#[test]
fn the_shunting_planner_passes_the_conformance_kit() {
    let planner = bin("planner_node");
    let (ok, text) = kit(
        "conformance-shunting",
        145,
        &[planner.to_str().unwrap()],
        &[],
    );
    assert!(ok, "{text}");
    assert_eq!(text, ALL_PASS);
}

#[test]
fn the_wavefront_planner_passes_the_conformance_kit() {
    let planner = bin("planner_node");
    let command = [
        planner.to_str().unwrap(),
        "--ros-args",
        "-p",
        "method:=wavefront",
    ];
    let (ok, text) = kit("conformance-wavefront", 146, &command, &[]);
    assert!(ok, "{text}");
    assert_eq!(text, ALL_PASS);
}

#[test]
fn the_rclpy_planner_template_passes_the_conformance_kit() {
    let python = std::env::var("RC_PYTHON").unwrap_or_else(|_| "python3".into());
    let script = format!("{ROOT}/examples/rclpy_planner.py");
    let (ok, text) = kit("conformance-rclpy", 168, &[&python, &script], &[]);
    assert!(ok, "{text}");
    assert_eq!(text, ALL_PASS);
}

#[test]
fn a_naive_planner_fails_exactly_where_it_is_naive() {
    let python = std::env::var("RC_PYTHON").unwrap_or_else(|_| "python3".into());
    let script = format!("{ROOT}/tests/interop/naive_planner.py");
    let (ok, text) = kit("conformance-naive", 147, &[&python, &script], &[]);
    assert!(!ok, "{text}");
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], "ok    answers", "{text}");
    assert_eq!(
        lines[1],
        "FAIL  obstacles: step 1: moved from (1, 2) onto (2, 2), a Trap cell of iota -1, with a free neighbour",
        "{text}"
    );
    assert_eq!(
        lines[2],
        "FAIL  target: walked into Trap at (4, 2) on the way to (8, 2): (0, 2) (1, 2) (2, 2) (3, 2) (4, 2)",
        "{text}"
    );
    assert_eq!(lines[3], "ok    change", "{text}");
    assert!(
        lines[4].starts_with("FAIL  stale: the older episode's request was answered"),
        "{text}"
    );
    assert_eq!(lines[5], "2 of 5 scenarios passed", "{text}");
    assert!(
        lines[6].contains("3 scenario(s) failed; the planner's log: "),
        "{text}"
    );
}

#[test]
fn a_process_that_is_no_planner_is_named_as_such() {
    let (ok, text) = kit(
        "conformance-none",
        148,
        &["sh", "-c", "exec sleep 60", "sh"],
        &["--discovery-s", "2"],
    );
    assert!(!ok, "{text}");
    assert!(
        text.contains("after 2s the planner still lacks a subscription to /rc_conformance_"),
        "{text}"
    );
    assert!(text.contains("/episode/spec"), "{text}");
}

/// The template's plan is the wavefront's, bit for bit: on 200 random grids (obstacles,
/// a few targets, and grids with symmetric targets, where neighbours tie), its landscape
/// and its next cell under the episode's tie stream are `rc_shunting`'s.
#[test]
fn the_rclpy_planner_template_plans_as_the_wavefront_bit_for_bit() {
    use rand::{Rng, SeedableRng};
    use rc_shunting::{Inputs, Landscape, ShuntingParams, Sign, Wavefront, next_cell, tie_draw};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    let params = ShuntingParams::default();
    let mut cases = Vec::new();
    let mut want = Vec::new();
    for k in 0..200 {
        let (w, h) = (rng.random_range(3..14u16), rng.random_range(3..11u16));
        let n = usize::from(w) * usize::from(h);
        let mut signs: Vec<i8> = (0..n)
            .map(|_| match rng.random_range(0..10) {
                0 | 1 => -1,
                _ => 0,
            })
            .collect();
        if k % 4 == 0 {
            // Targets in the four corners: from the middle, tied ways to each.
            for i in [0, usize::from(w) - 1, n - usize::from(w), n - 1] {
                signs[i] = 1;
            }
        } else {
            for _ in 0..rng.random_range(1..4) {
                signs[rng.random_range(0..n)] = 1;
            }
        }
        let at = (w / 2, h / 2);
        let (seed, step) = (rng.random::<u64>(), rng.random_range(0..500u32));
        let of = |s: i8| match s {
            1 => Sign::Positive,
            -1 => Sign::Negative,
            _ => Sign::Zero,
        };
        let mut inputs = Inputs::zeros(w, h);
        inputs.fill_from_signs(&signs.iter().map(|&s| of(s)).collect::<Vec<_>>(), params.e);
        let mut land = Landscape::zeros(w, h);
        Wavefront::new(w, h, params)
            .unwrap()
            .settle(&inputs, &mut land);
        let to = next_cell(
            &land,
            rc_lattice::Cell::new(at.0, at.1),
            &params,
            tie_draw(seed, step),
        );
        cases.push(serde_json::json!({"w": w, "h": h, "signs": signs, "at": [at.0, at.1], "seed": seed, "step": step}));
        want.push(serde_json::json!({"land": land.to_vec(), "next": [to.x, to.y]}));
    }
    let program = "import json, sys\n\
        sys.path.insert(0, sys.argv[1])\n\
        import rclpy_planner as p\n\
        out = []\n\
        for c in json.load(sys.stdin):\n\
        \x20   land = p.landscape(c['w'], c['h'], c['signs'])\n\
        \x20   x, y = p.next_cell(land, c['w'], c['h'], c['at'][0], c['at'][1], p.tie_draw(c['seed'], c['step']))\n\
        \x20   out.append({'land': land, 'next': [x, y]})\n\
        print(json.dumps(out))\n";
    let python = std::env::var("RC_PYTHON").unwrap_or_else(|_| "python3".into());
    let mut cmd = std::process::Command::new(python);
    ros_env(&mut cmd, 0);
    let mut child = cmd
        .args(["-c", program, &format!("{ROOT}/examples")])
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // Fed and awaited on a thread of its own, so that a template that hangs fails the
    // test after a bounded wait instead of holding it.
    let (pid, input) = (child.id(), serde_json::to_vec(&cases).unwrap());
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        use std::io::Write;
        let mut stdin = child.stdin.take().unwrap();
        let fed = stdin.write_all(&input);
        drop(stdin);
        tx.send((fed, child.wait_with_output())).ok();
    });
    let limit = Duration::from_secs(120);
    let Ok((fed, out)) = rx.recv_timeout(limit) else {
        std::process::Command::new("kill")
            .args(["-KILL", &pid.to_string()])
            .status()
            .ok();
        panic!("the template answered no case within {limit:?}");
    };
    fed.expect("the cases reach the template");
    let out = out.expect("the template's output");
    assert!(out.status.success());
    let got: Vec<serde_json::Value> = serde_json::from_slice(&out.stdout).unwrap();
    for (i, (g, w)) in got.iter().zip(&want).enumerate() {
        assert_eq!(g, w, "case {i}: {}", cases[i]);
    }
    assert_eq!(got.len(), want.len());
}
