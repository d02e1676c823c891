//! Starting the suite's node binaries as processes for tests: each test gets its own
//! DDS domain (and `tests/run.sh` runs them all inside a private network namespace),
//! every wait is bounded, and every process started is killed by its id on drop.

#[path = "support/hostile.rs"]
pub mod hostile;
#[path = "support/maps.rs"]
pub mod maps;
#[path = "support/ros.rs"]
mod ros;
pub use ros::{
    PARAMETER_SERVICES, colcon_install, rclpy, ros_env, ros_msgs, ros_venv, ros2, ros2_installed,
};

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::time::{Duration, Instant};

/// A node binary of this workspace: in `target/<profile>/`, beside this executable (a
/// bench binary) or above it (a test, in `target/<profile>/deps/`).
pub fn bin(name: &str) -> PathBuf {
    let exe = std::env::current_exe().expect("the test knows where it is");
    let mut dir = exe.parent().expect("an executable lives in a directory");
    if dir.file_name().is_some_and(|d| d == "deps") {
        dir = dir.parent().expect("deps lives in target/<profile>");
    }
    let path = dir.join(name);
    assert!(
        path.exists(),
        "{} is missing: build the node binaries first (cargo build --workspace --bins; tests/run.sh does)",
        path.display()
    );
    path
}

/// The parameters a node prints with `--print-parameters`, by name: each value (JSON)
/// and its description.
pub fn printed_parameters(
    binary: &str,
) -> std::collections::BTreeMap<String, (serde_json::Value, String)> {
    let out = Command::new(bin(binary))
        .arg("--print-parameters")
        .output()
        .expect("the node runs");
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let mut params = std::collections::BTreeMap::new();
    let mut description = String::new();
    for line in text.lines() {
        if let Some(d) = line.strip_prefix("# ") {
            description = d.to_string();
        } else if let Some((k, v)) = line.split_once(": ") {
            params.insert(
                k.to_string(),
                (serde_json::from_str(v).unwrap(), description.clone()),
            );
        }
    }
    params
}

/// The release build of a node binary of this workspace: `target/release/`, beside the
/// test build's `target/<profile>/`. It must be at least as new as the test build's (a
/// release build older than it would test code the sources no longer have).
pub fn release_bin(name: &str) -> PathBuf {
    let test_build = bin(name);
    let path = test_build
        .parent()
        .and_then(Path::parent)
        .expect("target/<profile>/NAME")
        .join("release")
        .join(name);
    let built = |p: &Path| std::fs::metadata(p).and_then(|m| m.modified()).ok();
    let hint = format!("cargo build --release --bin {name} (tests/run.sh does)");
    let release = built(&path).unwrap_or_else(|| panic!("{} is missing: {hint}", path.display()));
    assert!(
        built(&test_build).is_none_or(|t| release >= t),
        "{} is older than the test build's {}: {hint}",
        path.display(),
        test_build.display()
    );
    path
}

/// A scratch directory for one test's logs and outputs.
pub fn scratch(test: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("rc-suite-{test}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir
}

/// Processes of one test; killed (by id) when dropped.
pub struct Procs {
    pub domain: u16,
    pub dir: PathBuf,
    children: Vec<(String, Child)>,
    /// Held while the test runs: its domain is its own (see [`claim_domain`]).
    _domain_claim: std::fs::File,
}

/// The environment variable that tells a process started by a test the test's domain.
const PARENT_DOMAIN: &str = "RC_SUITE_PARENT_DOMAIN";

/// Claims DDS domain `domain` in this network namespace for the calling process, until
/// the file returned is dropped (or the process dies). The tests of all binaries run at
/// once (nextest), isolated by domain: two that were given the same one would see each
/// other's nodes, so the second panics here, naming the domain, instead.
pub fn claim_domain(test: &str, domain: u16) -> std::fs::File {
    // A benchmark binary that a test runs (`Procs::run`, `spawn`) works on the test's
    // own domain, which the test holds.
    if std::env::var(PARENT_DOMAIN).is_ok_and(|d| d == domain.to_string()) {
        return std::fs::File::open("/dev/null").expect("/dev/null opens");
    }
    let ns = std::fs::read_link("/proc/self/ns/net")
        .map(|l| {
            l.to_string_lossy()
                .replace(|c: char| !c.is_ascii_digit(), "")
        })
        .unwrap_or_default();
    let path = std::env::temp_dir().join(format!("rc-suite-domain-{ns}-{domain}.lock"));
    let file = std::fs::File::create(&path)
        .unwrap_or_else(|e| panic!("{test}: cannot create {}: {e}", path.display()));
    if file.try_lock().is_err() {
        panic!(
            "{test}: domain {domain} is taken by another test running now ({}): give each \
             test a domain of its own",
            path.display()
        );
    }
    file
}

impl Procs {
    pub fn new(test: &str, domain: u16) -> Procs {
        Procs {
            domain,
            dir: scratch(test),
            children: Vec::new(),
            _domain_claim: claim_domain(test, domain),
        }
    }

    pub fn command(&self, binary: &str) -> Command {
        self.command_at(&bin(binary))
    }

    /// [`Procs::command`] for the release build of `binary`, the one a robot runs
    /// (`target/release/`, which tests/run.sh builds beside the tests).
    pub fn release_command(&self, binary: &str) -> Command {
        self.command_at(&release_bin(binary))
    }

    fn command_at(&self, path: &Path) -> Command {
        let mut c = Command::new(path);
        c.env("ROS_DOMAIN_ID", self.domain.to_string())
            .env_remove("ROS_AUTOMATIC_DISCOVERY_RANGE")
            .env_remove("ROS_LOCALHOST_ONLY")
            .env("RUST_LOG", "info");
        c
    }

    /// Starts a node in the background, its output in `<dir>/<label>.log`.
    pub fn spawn(&mut self, label: &str, mut cmd: Command) {
        let log = std::fs::File::create(self.dir.join(format!("{label}.log"))).expect("log file");
        let child = cmd
            .env(PARENT_DOMAIN, self.domain.to_string())
            .stdin(Stdio::null())
            .stdout(log.try_clone().expect("log"))
            .stderr(log)
            .spawn()
            .unwrap_or_else(|e| panic!("cannot start {label}: {e}"));
        self.children.push((label.to_string(), child));
    }

    /// Starts the world, decision and planner nodes.
    pub fn suite(&mut self) {
        self.suite_with(&[]);
    }

    /// Starts the world, decision and planner nodes, the planner with these arguments
    /// (`["--ros-args", "-p", "method:=wavefront"]`).
    pub fn suite_with(&mut self, planner_args: &[&str]) {
        for (label, binary) in [("world", "world_node"), ("decision", "decision_node")] {
            let cmd = self.command(binary);
            self.spawn(label, cmd);
        }
        let mut planner = self.command("planner_node");
        planner.args(planner_args);
        self.spawn("planner", planner);
    }

    /// Starts a worker group (world, decision and planner nodes) in namespace `ns`, the
    /// planner with these ROS parameters (`["answer_delay_ms:=20"]`); their labels are
    /// `world<ns>`, `decision<ns>` and `planner<ns>` with every `/` a `-`
    /// (`planner-g1`).
    pub fn group(&mut self, ns: &str, planner_params: &[&str]) {
        for (label, cmd) in self.group_commands(ns, planner_params) {
            self.spawn(&label, cmd);
        }
    }

    /// The labels and commands [`Self::group`] starts.
    pub fn group_commands(&self, ns: &str, planner_params: &[&str]) -> Vec<(String, Command)> {
        [
            ("world", "world_node"),
            ("decision", "decision_node"),
            ("planner", "planner_node"),
        ]
        .into_iter()
        .map(|(label, binary)| {
            let mut cmd = self.command(binary);
            cmd.args(["--ros-args", "-r", &format!("__ns:={ns}")]);
            if label == "planner" {
                for p in planner_params {
                    cmd.args(["-p", p]);
                }
            }
            (format!("{label}{}", ns.replace('/', "-")), cmd)
        })
        .collect()
    }

    /// The process id of a background process.
    pub fn pid(&self, label: &str) -> Option<u32> {
        self.children
            .iter()
            .find(|(l, _)| l == label)
            .map(|(_, c)| c.id())
    }

    /// Whether a background process has exited.
    pub fn exited(&mut self, label: &str) -> bool {
        self.children
            .iter_mut()
            .find(|(l, _)| l == label)
            .is_some_and(|(_, c)| c.try_wait().ok().flatten().is_some())
    }

    /// Takes a background process out of the set (its caller now stops it).
    fn take(&mut self, label: &str) -> Child {
        let i = self
            .children
            .iter()
            .position(|(l, _)| l == label)
            .unwrap_or_else(|| panic!("no process {label}"));
        self.children.remove(i).1
    }

    /// Waits until the log of the child `label` satisfies `done`, at most `limit`; on
    /// timeout it fails with that log.
    pub fn wait_for_log(&self, label: &str, done: impl Fn(&str) -> bool, limit: Duration) {
        let start = Instant::now();
        while !done(&self.log(label)) {
            assert!(
                start.elapsed() < limit,
                "{label}: the log never showed what was awaited within {limit:?}\n{}",
                self.log(label)
            );
            std::thread::sleep(Duration::from_millis(50));
        }
    }

    /// Waits (bounded) for a background process that ends by itself; its status.
    pub fn finished(&mut self, label: &str, timeout: Duration) -> std::process::ExitStatus {
        let mut child = self.take(label);
        let start = Instant::now();
        loop {
            if let Some(status) = child.try_wait().expect("wait") {
                return status;
            }
            if start.elapsed() > timeout {
                child.kill().ok();
                child.wait().ok();
                panic!(
                    "{label} did not end within {timeout:?}\n{}",
                    self.log(label)
                );
            }
            std::thread::sleep(Duration::from_millis(20));
        }
    }

    /// SIGKILLs one node.
    pub fn kill(&mut self, label: &str) {
        let mut child = self.take(label);
        child.kill().expect("kill");
        child.wait().expect("reap");
    }

    /// Sends SIGTERM to one node and waits (bounded) for it to exit; its status.
    pub fn terminate(&mut self, label: &str, timeout: Duration) -> std::process::ExitStatus {
        let pid = self
            .pid(label)
            .unwrap_or_else(|| panic!("no process {label}"));
        let sent = Command::new("kill")
            .args(["-TERM", &pid.to_string()])
            .status()
            .expect("kill");
        assert!(sent.success());
        self.finished(label, timeout)
    }

    pub fn log(&self, label: &str) -> String {
        std::fs::read_to_string(self.dir.join(format!("{label}.log"))).unwrap_or_default()
    }

    /// Waits until `path` exists (a report or a ready mark a child writes), at most
    /// `limit`; on timeout it fails with the log of the child `label`.
    pub fn wait_for_file(&self, path: &Path, label: &str, limit: Duration) {
        let start = Instant::now();
        while !path.exists() {
            assert!(
                start.elapsed() < limit,
                "{label}: no {} within {limit:?}\n{}",
                path.display(),
                self.log(label)
            );
            std::thread::sleep(Duration::from_millis(50));
        }
    }

    fn logs(&self) -> String {
        let mut s = String::new();
        for (label, _) in &self.children {
            let log = self.log(label);
            let tail: Vec<&str> = log.lines().rev().take(15).collect();
            s.push_str(&format!("--- {label} (last lines)\n"));
            for l in tail.iter().rev() {
                s.push_str(l);
                s.push('\n');
            }
        }
        s
    }

    /// Runs a command to completion within `timeout`, or kills it and fails with what
    /// every process logged. Also fails as soon as a background process dies.
    pub fn run(&mut self, label: &str, mut cmd: Command, timeout: Duration) -> Output {
        let mut child = cmd
            .env(PARENT_DOMAIN, self.domain.to_string())
            .stdin(Stdio::null())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap_or_else(|e| panic!("cannot start {label}: {e}"));
        let start = Instant::now();
        loop {
            if child.try_wait().expect("wait").is_some() {
                return child.wait_with_output().expect("output");
            }
            let dead = self
                .children
                .iter_mut()
                .find_map(|(l, c)| c.try_wait().ok().flatten().map(|s| (l.clone(), s)));
            if let Some((dead, status)) = dead {
                child.kill().ok();
                child.wait().ok();
                panic!(
                    "{dead} exited ({status}) while {label} ran\n{}",
                    self.logs()
                );
            }
            if start.elapsed() > timeout {
                child.kill().ok();
                let out = child.wait_with_output().expect("output");
                panic!(
                    "{label} did not finish within {timeout:?}\n--- {label} stderr\n{}\n{}",
                    String::from_utf8_lossy(&out.stderr),
                    self.logs()
                );
            }
            std::thread::sleep(Duration::from_millis(20));
        }
    }

    /// Like [`Procs::run`], and fails unless the command exits 0.
    pub fn run_ok(&mut self, label: &str, cmd: Command, timeout: Duration) -> Output {
        let out = self.run(label, cmd, timeout);
        assert!(
            out.status.success(),
            "{label} failed ({})\n--- {label} stderr\n{}\n{}",
            out.status,
            String::from_utf8_lossy(&out.stderr),
            self.logs()
        );
        out
    }
}

impl Drop for Procs {
    fn drop(&mut self) {
        for (_, child) in &mut self.children {
            child.kill().ok();
            child.wait().ok();
        }
    }
}

/// What the independent readers (rosbags, strict; mcap + mcap-ros2-support) made of a
/// bag: `nodes/recorder/tests/read_bag.py`'s report. Fails with the readers' error.
pub fn read_bag(bag: &Path) -> serde_json::Value {
    let python = std::env::var("RC_PYTHON").unwrap_or_else(|_| "python3".into());
    let script = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../nodes/recorder/tests/read_bag.py"
    );
    let out = Command::new(&python)
        .arg(script)
        .arg(bag)
        .output()
        .unwrap_or_else(|e| panic!("cannot run {python}: {e} (tests/run.sh installs the readers)"));
    assert!(
        out.status.success(),
        "the readers failed on {}:\n{}",
        bag.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("read_bag.py prints JSON")
}

/// The demo's episodes in process: `genome` on seed `seed`'s instance of maps 1, 2, 3
/// and the Fig. 5 map (what `evolver_node demo --seed` plays through the nodes) steered
/// by `planner`, each with its report and path (the start cell, then the cell after every move).
pub fn demo_in_process(
    genome: &rc_decision::Genome,
    seed: u64,
    planner: rc_shunting::PlannerKind,
) -> Vec<(
    rc_world::MapKind,
    rc_evolver::runner::EpisodeReport,
    Vec<rc_lattice::Cell>,
)> {
    use rand::SeedableRng;
    use rc_world::{EpisodeRules, Instance, MapConfig, MapKind};
    let c = MapConfig::default();
    let mut runner = rc_evolver::runner::Runner::with_planner(
        planner,
        c.width,
        c.height,
        Default::default(),
        EpisodeRules::default(),
    )
    .expect("default parameters are valid");
    let table = rc_decision::DecisionTable::new(genome);
    [
        MapKind::Bridged,
        MapKind::Narrow,
        MapKind::Wide,
        MapKind::Dynamic,
    ]
    .into_iter()
    .map(|kind| {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        let instance = Instance::generate(kind, &c, &mut rng).expect("default maps");
        let mut path = Vec::new();
        let report = runner.run(&instance, &table, seed, Some(&mut path));
        (kind, report, path)
    })
    .collect()
}

/// A JSON-lines file (`evolver_node demo --json`), one value per line.
pub fn json_lines(path: &Path) -> Vec<serde_json::Value> {
    std::fs::read_to_string(path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .lines()
        .map(|l| serde_json::from_str(l).expect("one JSON value a line"))
        .collect()
}

/// A demo episode's path as the Python peers report it: `[[x, y], ...]`.
pub fn path_pairs(episode: &serde_json::Value) -> serde_json::Value {
    episode["path"]
        .as_array()
        .expect("an episode has a path")
        .iter()
        .map(|c| serde_json::json!([c["x"], c["y"]]))
        .collect()
}

/// The evolver's configuration with small windows (4 tournaments, solved at 10), so that a
/// few tournaments make several windows.
pub fn small_config() -> rc_evolver::config::Config {
    let mut c = rc_evolver::config::Config::default();
    c.ga.window = 4;
    c.ga.solved_threshold = 10;
    c
}

/// [`small_config`] as the evolver node's `-p` arguments (after `--ros-args`).
pub const SMALL_CONFIG_PARAMETERS: [&str; 4] = [
    "-p",
    "config.ga.window:=4",
    "-p",
    "config.ga.solved_threshold:=10",
];

/// `evolver_node evolve --eval topics` of `seed` for `tournaments` with the windows of
/// [`small_config`], `extra` before its ROS arguments; the command (append `-p
/// name:=value` to it) and the JSON file it will write.
pub fn evolve_over_topics(
    p: &Procs,
    seed: u64,
    tournaments: u64,
    extra: &[&std::ffi::OsStr],
) -> (Command, PathBuf) {
    let out = p.dir.join(format!("evolve-{seed}.json"));
    let mut cmd = p.command("evolver_node");
    cmd.args(["evolve", "--eval", "topics", "--seed", &seed.to_string()])
        .args(["--max-tournaments", &tournaments.to_string(), "--json"])
        .arg(&out)
        .args(extra)
        .args(["--ros-args"])
        .args(SMALL_CONFIG_PARAMETERS);
    (cmd, out)
}

/// The in-process run of `seed` with [`small_config`] for `tournaments`, its settle
/// counters zeroed (the nodes' settles are not the evolver's to count).
pub fn in_process_evolution(seed: u64, tournaments: u64) -> rc_evolver::evolution::RunResult {
    let mut e = rc_evolver::evolution::Evolution::new(seed, &small_config()).unwrap();
    let mut r = e.run(tournaments, &mut |_| {}).unwrap();
    (r.settles, r.settle_sweeps) = (0, 0);
    r
}

/// [`demo_in_process`] with the shunting planner as `evolver_node demo --json` writes it:
/// one JSON line per episode.
pub fn demo_lines(genome: &rc_decision::Genome, seed: u64) -> Vec<serde_json::Value> {
    demo_lines_on(genome, seed, rc_shunting::PlannerKind::Shunting)
}

/// As [`demo_lines`], the animat steered by `planner`.
pub fn demo_lines_on(
    genome: &rc_decision::Genome,
    seed: u64,
    planner: rc_shunting::PlannerKind,
) -> Vec<serde_json::Value> {
    demo_in_process(genome, seed, planner)
        .into_iter()
        .map(|(kind, report, path)| {
            serde_json::json!({ "map": kind.name(), "seed": seed, "report": report, "path": path })
        })
        .collect()
}

/// The committed champion genome (`launch_scripts/champion.json`).
pub fn champion() -> rc_decision::Genome {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../launch_scripts/champion.json"
    ))
    .expect("the committed champion");
    serde_json::from_str(&text).expect("the champion parses")
}

/// A path as the bag readers report it: `[[x, y], ...]`.
pub fn path_json(path: &[rc_lattice::Cell]) -> serde_json::Value {
    serde_json::Value::Array(path.iter().map(|c| serde_json::json!([c.x, c.y])).collect())
}

/// The project's root directory.
pub const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/..");

/// The project's Markdown, relative to [`ROOT`]: README.md, everything under docs/, and
/// the READMEs of the crates, launch scripts and bags.
pub fn documents() -> Vec<PathBuf> {
    let mut out = vec![PathBuf::from("README.md")];
    out.extend(files_under(&["docs"], "md"));
    for dir in ["nodes", "."] {
        for e in std::fs::read_dir(Path::new(ROOT).join(dir)).unwrap() {
            let p = Path::new(dir)
                .join(e.unwrap().file_name())
                .join("README.md");
            if Path::new(ROOT).join(&p).is_file() && p != Path::new("./README.md") {
                out.push(p);
            }
        }
    }
    out.sort();
    out
}

/// Every file ending in `.ext` below `dirs`, relative to [`ROOT`].
pub fn files_under(dirs: &[&str], ext: &str) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut todo: Vec<PathBuf> = dirs.iter().map(PathBuf::from).collect();
    while let Some(d) = todo.pop() {
        for e in std::fs::read_dir(Path::new(ROOT).join(&d)).unwrap() {
            let p = d.join(e.unwrap().file_name());
            if Path::new(ROOT).join(&p).is_dir() {
                todo.push(p);
            } else if p.extension().is_some_and(|x| x == ext) {
                out.push(p);
            }
        }
    }
    out.sort();
    out
}

/// A genome's decision table as the Python peers (Cyclone DDS, rclpy) read it: by state
/// index, [action, iota resource, stone, water, trap].
pub fn table_json(genome: &rc_decision::Genome) -> String {
    let table = rc_decision::DecisionTable::new(genome);
    let mut rows = vec![serde_json::Value::Null; 10];
    for (state, d) in table.iter() {
        let action = match d.action {
            rc_core::Action::None => 0,
            rc_core::Action::PickUp => 1,
            rc_core::Action::PutDown => -1,
        };
        rows[state.index()] = serde_json::json!([
            action,
            d.iota.resource.value(),
            d.iota.stone.value(),
            d.iota.water.value(),
            d.iota.trap.value()
        ]);
    }
    serde_json::Value::Array(rows).to_string()
}

/// Seconds since midnight of a log line's RFC 3339 time (`2026-12-22T05:56:46.872564Z`).
fn log_seconds(line: &str) -> Option<f64> {
    let time = line.split_whitespace().next()?.split_once('T')?.1;
    let mut parts = time.trim_end_matches('Z').split(':');
    let h: f64 = parts.next()?.parse().ok()?;
    let m: f64 = parts.next()?.parse().ok()?;
    let s: f64 = parts.next()?.parse().ok()?;
    Some(h * 3600.0 + m * 60.0 + s)
}

/// The longest time, in seconds, between an evolver's consecutive progress lines in
/// `log`: each says that episodes finished since the one before (run it with a short
/// `progress_every_ms`), so this is its longest time without an episode.
pub fn longest_progress_gap(log: &str) -> f64 {
    let times: Vec<f64> = log
        .lines()
        .filter(|l| l.contains("episodes: ") && l.contains("/s in all"))
        .filter_map(log_seconds)
        .collect();
    times.windows(2).map(|w| w[1] - w[0]).fold(0.0, f64::max)
}

/// The word before `what` on the first line of `log` that has it ("?" when none): a
/// count of an evolver's closing line, `count_before(log, " episodes re-sent")`.
pub fn count_before(log: &str, what: &str) -> String {
    log.lines()
        .find_map(|l| {
            let end = l.find(what)?;
            Some(l[..end].rsplit(' ').next()?.to_string())
        })
        .unwrap_or_else(|| "?".into())
}

/// The workspace's own packages as `cargo metadata --no-deps` describes them.
pub fn workspace_metadata() -> serde_json::Value {
    let out = Command::new(env!("CARGO"))
        .args([
            "metadata",
            "--no-deps",
            "--offline",
            "--format-version",
            "1",
        ])
        .current_dir(ROOT)
        .output()
        .expect("cargo metadata runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("metadata JSON")
}

/// Whether this process may make network namespaces (`unshare -n`, root): the tests that
/// make hosts begin with it, and without them say in one line that they are skipped.
pub fn namespaces_or_skip(test: &str) -> bool {
    let ok = Command::new("unshare")
        .args(["-n", "true"])
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success());
    if !ok {
        println!("skipped: {test} makes network namespaces, which needs root (unshare -n failed)");
    }
    ok
}

/// Hosts on a private LAN of their own, for one test: network namespaces, each held by a
/// sleeping process, joined by veth pairs to a bridge in a namespace of its own, with
/// private test addresses `10.77.<lan>.<k + 1>/24`. Nothing touches the test's own
/// namespace; dropping it kills the holders by id, which removes every interface with
/// them. Needs root (tests/run.sh runs the tests as root in a private namespace).
pub struct Hosts {
    switch: Child,
    hosts: Vec<Child>,
}

/// Starts a process holding a new network namespace, once it is in it.
#[expect(
    clippy::zombie_processes,
    reason = "the holder is returned; Hosts kills and reaps it on drop"
)]
fn holder() -> Child {
    let own = std::fs::read_link("/proc/self/ns/net").expect("a network namespace");
    let mut child = Command::new("unshare")
        .args(["-n", "sleep", "3600"])
        .stdin(Stdio::null())
        .spawn()
        .expect("unshare starts (util-linux)");
    let start = Instant::now();
    loop {
        let ns = std::fs::read_link(format!("/proc/{}/ns/net", child.id()));
        if ns.is_ok_and(|ns| ns != own) {
            return child;
        }
        if start.elapsed() > Duration::from_secs(10) {
            child.kill().ok();
            child.wait().ok();
            panic!("unshare -n made no network namespace within 10 s (the hosts tests need root)");
        }
        std::thread::sleep(Duration::from_millis(10));
    }
}

/// Runs a shell script in the network namespace of process `pid`.
fn in_namespace(pid: u32, script: &str) {
    let out = Command::new("nsenter")
        .args(["-t", &pid.to_string(), "-n", "sh", "-ec", script])
        .output()
        .expect("nsenter runs (util-linux)");
    assert!(
        out.status.success(),
        "{script}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

impl Hosts {
    pub fn new(lan: u8, count: usize) -> Hosts {
        let switch = holder();
        let hosts: Vec<Child> = (0..count).map(|_| holder()).collect();
        let run = in_namespace;
        run(
            switch.id(),
            "ip link set lo up; ip link add br0 type bridge; ip link set br0 up",
        );
        for (k, host) in hosts.iter().enumerate() {
            run(
                switch.id(),
                &format!(
                    "ip link add h{k} type veth peer name eth0 netns {}; \
                     ip link set h{k} master br0; ip link set h{k} up",
                    host.id()
                ),
            );
            run(
                host.id(),
                &format!(
                    "ip link set lo up; ip link set lo multicast on; \
                     ip addr add {}/24 dev eth0; ip link set eth0 up",
                    Hosts::address(lan, k)
                ),
            );
        }
        Hosts { switch, hosts }
    }

    /// The private test address of host `k` on LAN `lan`.
    pub fn address(lan: u8, k: usize) -> String {
        format!("10.77.{lan}.{}", k + 1)
    }

    /// Runs a shell script in host `k`'s network namespace (`ip link set eth0 down`).
    pub fn sh(&self, k: usize, script: &str) {
        in_namespace(self.hosts[k].id(), script);
    }

    /// `cmd` (its program, arguments, environment and folder) run on host `k`.
    pub fn on(&self, k: usize, cmd: &Command) -> Command {
        let mut out = Command::new("nsenter");
        out.args(["-t", &self.hosts[k].id().to_string(), "-n", "--"])
            .arg(cmd.get_program())
            .args(cmd.get_args());
        for (key, value) in cmd.get_envs() {
            match value {
                Some(v) => out.env(key, v),
                None => out.env_remove(key),
            };
        }
        if let Some(dir) = cmd.get_current_dir() {
            out.current_dir(dir);
        }
        out
    }
}

impl Drop for Hosts {
    fn drop(&mut self) {
        for child in self
            .hosts
            .iter_mut()
            .chain(std::iter::once(&mut self.switch))
        {
            child.kill().ok();
            child.wait().ok();
        }
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn progress_gaps_and_counts_come_from_the_evolver_log() {
        let log = "2026-12-22T05:56:46.500000Z  INFO rc_ros::node: episodes: 9.0/s in all; / ready\n\
                   2026-12-22T05:56:47.000000Z  INFO rc_ros::node: 1 episode(s) without a result\n\
                   2026-12-22T05:56:49.250000Z  INFO rc_ros::node: episodes: 2.0/s in all; / ready\n\
                   2026-12-22T05:56:49.500000Z  INFO rc_ros::node: episodes: 8.0/s in all; / ready\n\
                   2026-12-22T05:56:50.000000Z  INFO rc_ros::node: stopped; 180 specs sent, 3 episodes re-sent\n";
        assert!((super::longest_progress_gap(log) - 2.75).abs() < 1e-9);
        assert_eq!(super::count_before(log, " episodes re-sent"), "3");
        assert_eq!(super::count_before(log, " nothing"), "?");
        assert_eq!(super::longest_progress_gap(""), 0.0);
    }
}
