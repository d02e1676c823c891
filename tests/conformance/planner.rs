//! The planner conformance kit: scenarios that any planner process must pass over
//! topics to serve in the suite (`msgs/topics.json`). The kit plays the world and the
//! decision node: it starts episodes, publishes object grids, decisions and move
//! requests, applies the planner's answers, and checks them.
//!
//! ```text
//! cargo run --release -p rc_suite_tests --bin planner_conformance -- -- PLANNER [ARGS...]
//! ```
//!
//! The kit starts the planner itself (ROS arguments appended: `--ros-args -r
//! __ns:=/rc_conformance_<pid>`, so that parallel runs never meet), on the domain of
//! `ROS_DOMAIN_ID`, and stops it by its process id at the end. Exit status 0 when every
//! scenario passed, 1 otherwise; each failure says what was missing or wrong.
//!
//! The scenarios:
//! - `answers`: every move request is answered exactly once (again, identically, when
//!   it is repeated) with its episode, step and seq, within the deadline, followed by
//!   a landscape of the grid's size with the same ids;
//! - `obstacles`: no answer is a step onto a cell of an iota -1 class while a
//!   neighbour of another class is in the grid, nor anything but a neighbour or a stay;
//! - `target`: the animat reaches a resource it can reach (round a wall of traps,
//!   which end the walk as they end an episode);
//! - `change`: the resource moves to the other side mid-episode (a new grid version)
//!   and the animat reaches it there;
//! - `stale`: move requests and decisions of an older episode, of an episode nobody
//!   started, of an unknown grid version, with bad iota values or a cell outside the
//!   grid, and repeated decisions, get no answer and do not disturb the episode.

use std::collections::BTreeMap;
use std::pin::pin;
use std::process::{Child, Command, Stdio};
use std::time::Duration;

use anyhow::{Context, Result, bail};
use clap::Parser;
use futures::StreamExt;
use rc_core::{Class, Grid};
use rc_episode::wire::{cells_of, class_code, object_grid};
use rc_lattice::Cell;
use rc_msgs::contract::Topic;
use rc_msgs::rc::{ActivityLandscape, AnimatState, Decision, EpisodeSpec, NextCell, ObjectGrid};
use rc_ros::args::RosArgs;
use rc_ros::error::received;
use rc_ros::node::{SuiteNode, run_main};
use rc_ros::ros2_client::{Publisher, Subscription};

#[derive(Parser)]
#[command(name = "planner_conformance", version)]
struct Args {
    /// How long the planner may take to answer a move request.
    #[arg(long, default_value_t = 3000)]
    deadline_ms: u64,
    /// How long to wait for the planner to subscribe to the kit's topics.
    #[arg(long, default_value_t = 20)]
    discovery_s: u64,
    /// Only these scenarios (default: all).
    #[arg(long)]
    only: Vec<String>,
    /// The planner's command line.
    #[arg(required = true, last = true)]
    planner: Vec<String>,
}

/// The kit's node declares no parameters.
#[derive(serde::Serialize)]
struct NoSettings {}

impl rc_msgs::parameters::Described for NoSettings {
    fn descriptions() -> Vec<(String, &'static str)> {
        Vec::new()
    }
}

/// How often an unanswered request is sent again (the world's resend rule).
const RESEND: Duration = Duration::from_millis(500);
/// How long a message that must not be answered is given to be answered anyway.
const QUIET: Duration = Duration::from_millis(1500);

/// iota values (resource, stone, water, trap).
type Iota = [i8; 4];
const SEEK: Iota = [1, 0, -1, -1];

struct Wire {
    node: SuiteNode,
    spec: Publisher<EpisodeSpec>,
    objects: Publisher<ObjectGrid>,
    decisions: Publisher<Decision>,
    moves: Publisher<AnimatState>,
    answers: Subscription<NextCell>,
    landscapes: Subscription<ActivityLandscape>,
}

/// Everything the planner said, and what it was asked.
#[derive(Default)]
struct Record {
    answers: BTreeMap<(u64, u32), Vec<NextCell>>,
    landscapes: BTreeMap<(u64, u32), Vec<ActivityLandscape>>,
    sends: BTreeMap<(u64, u32), u32>,
    undecodable: u64,
}

/// One episode as the kit plays it.
struct Episode {
    id: u64,
    grid: Grid,
    version: u64,
    at: Cell,
    step: u32,
}

fn decision(ep: &Episode, seq: u32, iota: Iota) -> Decision {
    Decision {
        episode_id: ep.id,
        step: ep.step,
        seq,
        action: Decision::NONE,
        iota_resource: iota[0],
        iota_stone: iota[1],
        iota_water: iota[2],
        iota_trap: iota[3],
        ..Default::default()
    }
}

fn request(ep: &Episode, seq: u32) -> AnimatState {
    AnimatState {
        episode_id: ep.id,
        step: ep.step,
        seq,
        phase: AnimatState::PHASE_MOVE,
        x: ep.at.x,
        y: ep.at.y,
        underfoot: class_code(ep.grid.get(ep.at)),
        carrying: false,
        grid_version: ep.version,
        ..Default::default()
    }
}

fn objects(ep: &Episode) -> ObjectGrid {
    let mut g = object_grid(&ep.grid);
    g.episode_id = ep.id;
    g.step = ep.step;
    g.version = ep.version;
    g
}

fn publish<M: serde::Serialize + std::fmt::Debug>(
    p: &Publisher<M>,
    m: M,
    what: &str,
) -> Result<(), String> {
    p.publish(m)
        .map_err(|e| format!("cannot publish the {what}: {e:?}"))
}

impl Wire {
    fn new(node: SuiteNode) -> Result<Wire> {
        let mut node = node;
        Ok(Wire {
            spec: node.publisher(Topic::Spec)?,
            objects: node.publisher(Topic::Objects)?,
            decisions: node.publisher(Topic::Decision)?,
            moves: node.publisher(Topic::Move)?,
            answers: node.subscription(Topic::NextCell)?,
            landscapes: node.subscription(Topic::Landscape)?,
            node,
        })
    }

    /// Waits until the planner subscribes to every topic the kit publishes and
    /// publishes the answers.
    async fn wait_for_planner(&self, limit: Duration, planner: &mut Child) -> Result<()> {
        let n = self.node.node();
        let deadline = tokio::time::Instant::now() + limit;
        loop {
            let missing: Vec<String> = [
                (self.spec.get_subscription_count(n), Topic::Spec),
                (self.objects.get_subscription_count(n), Topic::Objects),
                (self.decisions.get_subscription_count(n), Topic::Decision),
                (self.moves.get_subscription_count(n), Topic::Move),
            ]
            .into_iter()
            .filter(|(count, _)| *count == 0)
            .map(|(_, t)| format!("a subscription to {}", self.node.topic_name(t)))
            .chain(
                (self.answers.get_publisher_count(n) == 0)
                    .then(|| format!("a publisher of {}", self.node.topic_name(Topic::NextCell))),
            )
            .collect();
            if missing.is_empty() {
                break;
            }
            if let Some(status) = planner.try_wait()? {
                bail!("the planner exited ({status}) before it was ready");
            }
            if tokio::time::Instant::now() > deadline {
                bail!(
                    "after {limit:?} the planner still lacks {} (is it a planner of msgs/topics.json?)",
                    missing.join(", ")
                );
            }
            tokio::time::sleep(Duration::from_millis(50)).await;
        }
        // Let the planner's side of the matching finish too.
        tokio::time::sleep(Duration::from_millis(500)).await;
        Ok(())
    }

    /// Starts an episode on `rows` with the animat at `at`.
    fn start(&self, id: u64, rows: &[&str], at: Cell) -> Result<Episode, String> {
        let grid = Grid::parse(rows)?;
        let spec = EpisodeSpec {
            episode_id: id,
            map_kind: EpisodeSpec::MAP_CUSTOM,
            width: grid.width(),
            height: grid.height(),
            cells: cells_of(&grid),
            start_x: at.x,
            start_y: at.y,
            wall_trigger: EpisodeSpec::WALL_NONE,
            step_limit: 1000,
            ..Default::default()
        };
        publish(&self.spec, spec, "episode spec")?;
        let ep = Episode {
            id,
            grid,
            version: 0,
            at,
            step: 0,
        };
        publish(&self.objects, objects(&ep), "object grid")?;
        Ok(ep)
    }

    /// Reads whatever the planner publishes for `time`.
    async fn listen(&self, rec: &mut Record, time: Duration) {
        let mut answers = pin!(self.answers.async_stream());
        let mut landscapes = pin!(self.landscapes.async_stream());
        let stop = tokio::time::sleep(time);
        let mut stop = pin!(stop);
        loop {
            tokio::select! {
                _ = &mut stop => return,
                Some(m) = answers.next() => rec.note_answer(received(m)),
                Some(m) = landscapes.next() => rec.note_landscape(received(m)),
            }
        }
    }

    /// One step: the decision (seq 2 step) and the move request (seq 2 step + 1), sent
    /// again every [`RESEND`] until the answer and its landscape are in; the animat is
    /// moved to the answer.
    async fn step(
        &self,
        rec: &mut Record,
        ep: &mut Episode,
        iota: Iota,
        deadline: Duration,
    ) -> Result<Cell, String> {
        let seq = 2 * ep.step + 1;
        let key = (ep.id, seq);
        let send = |rec: &mut Record| -> Result<(), String> {
            publish(&self.decisions, decision(ep, seq - 1, iota), "decision")?;
            publish(&self.moves, request(ep, seq), "move request")?;
            *rec.sends.entry(key).or_default() += 1;
            Ok(())
        };
        send(rec)?;
        let mut answers = pin!(self.answers.async_stream());
        let mut landscapes = pin!(self.landscapes.async_stream());
        let give_up = tokio::time::sleep(deadline);
        let mut give_up = pin!(give_up);
        let mut resend = tokio::time::interval_at(tokio::time::Instant::now() + RESEND, RESEND);
        while !(rec.answers.contains_key(&key) && rec.landscapes.contains_key(&key)) {
            tokio::select! {
                _ = &mut give_up => {
                    let what = if rec.answers.contains_key(&key) { "landscape" } else { "next cell" };
                    return Err(format!(
                        "no {what} for the move request of episode {} step {} seq {seq} within {deadline:?} ({} sends)",
                        ep.id, ep.step, rec.sends[&key]
                    ));
                }
                _ = resend.tick() => {
                    // As the world does: the latest grid with the repeated request.
                    publish(&self.objects, objects(ep), "object grid")?;
                    send(rec)?;
                }
                Some(m) = answers.next() => rec.note_answer(received(m)),
                Some(m) = landscapes.next() => rec.note_landscape(received(m)),
            }
        }
        let to = rec.answers[&key][0].clone();
        let to = Cell::new(to.x, to.y);
        let from = ep.at;
        if !ep.grid.contains(to) || from.chebyshev(to) > 1 {
            return Err(format!(
                "episode {} step {}: the answer {to} is not {from} or one of its neighbours in the grid",
                ep.id, ep.step
            ));
        }
        let land = &rec.landscapes[&key][0];
        if (
            land.width,
            land.height,
            land.grid_version,
            land.activity.len(),
        ) != (ep.grid.width(), ep.grid.height(), ep.version, ep.grid.len())
        {
            return Err(format!(
                "episode {} step {}: the landscape is {}x{} with {} values for grid version {}; the grid is {}x{}, version {}",
                ep.id,
                ep.step,
                land.width,
                land.height,
                land.activity.len(),
                land.grid_version,
                ep.grid.width(),
                ep.grid.height(),
                ep.version
            ));
        }
        ep.at = to;
        ep.step += 1;
        Ok(to)
    }

    /// Publishes a changed grid (the next version) for the episode.
    fn change(&self, ep: &mut Episode, edit: impl FnOnce(&mut Grid)) -> Result<(), String> {
        edit(&mut ep.grid);
        ep.version += 1;
        publish(&self.objects, objects(ep), "object grid")
    }
}

impl Record {
    fn note_answer(&mut self, m: rc_ros::error::Result<NextCell>) {
        match m {
            Ok(a) => self
                .answers
                .entry((a.episode_id, a.seq))
                .or_default()
                .push(a),
            Err(_) => self.undecodable += 1,
        }
    }

    fn note_landscape(&mut self, m: rc_ros::error::Result<ActivityLandscape>) {
        match m {
            Ok(l) => self
                .landscapes
                .entry((l.episode_id, l.seq))
                .or_default()
                .push(l),
            Err(_) => self.undecodable += 1,
        }
    }

    /// Every answer was asked for, as often as it was asked at most, always the same,
    /// with the step it was asked with.
    fn check(&self, steps: &BTreeMap<(u64, u32), u32>) -> Result<(), String> {
        if self.undecodable > 0 {
            return Err(format!("{} undecodable answers", self.undecodable));
        }
        for (key, answers) in &self.answers {
            let sent = self.sends.get(key).copied().unwrap_or(0);
            if sent == 0 {
                return Err(format!(
                    "an answer to a move request nobody sent (episode {}, seq {}): {:?}",
                    key.0, key.1, answers[0]
                ));
            }
            if answers.len() as u32 > sent {
                return Err(format!(
                    "episode {} seq {}: {} answers to {sent} requests",
                    key.0,
                    key.1,
                    answers.len()
                ));
            }
            if answers.iter().any(|a| a != &answers[0]) {
                return Err(format!(
                    "episode {} seq {}: a repeated request got a different answer: {answers:?}",
                    key.0, key.1
                ));
            }
            if let Some(&step) = steps.get(key)
                && answers[0].step != step
            {
                return Err(format!(
                    "episode {} seq {}: the answer says step {}, the request {step}",
                    key.0, key.1, answers[0].step
                ));
            }
        }
        Ok(())
    }
}

/// Runs one scenario on a fresh record.
struct Kit {
    wire: Wire,
    deadline: Duration,
    next_id: u64,
}

impl Kit {
    fn id(&mut self) -> u64 {
        self.next_id += 1;
        self.next_id
    }

    /// Steps until the animat stands on `target` (at most `limit` steps).
    async fn walk_to(
        &self,
        rec: &mut Record,
        ep: &mut Episode,
        target: Cell,
        limit: u32,
        steps: &mut BTreeMap<(u64, u32), u32>,
    ) -> Result<(), String> {
        let mut path = vec![ep.at];
        for _ in 0..limit {
            if ep.at == target {
                return Ok(());
            }
            steps.insert((ep.id, 2 * ep.step + 1), ep.step);
            let to = self.wire.step(rec, ep, SEEK, self.deadline).await?;
            path.push(to);
            // As in the world: a trap, or water without a stone, ends the walk.
            if matches!(ep.grid.get(to), Class::Trap | Class::Water) {
                return Err(format!(
                    "walked into {:?} at {to} on the way to {target}: {}",
                    ep.grid.get(to),
                    path.iter()
                        .map(|c| c.to_string())
                        .collect::<Vec<_>>()
                        .join(" ")
                ));
            }
        }
        if ep.at == target {
            return Ok(());
        }
        Err(format!(
            "did not reach {target} in {limit} steps: {}",
            path.iter()
                .map(|c| c.to_string())
                .collect::<Vec<_>>()
                .join(" ")
        ))
    }

    async fn answers(&mut self) -> Result<(), String> {
        let mut rec = Record::default();
        let mut steps = BTreeMap::new();
        let id = self.id();
        let rows = [
            ".........",
            ".........",
            "........r",
            ".........",
            ".........",
        ];
        let mut ep = self.wire.start(id, &rows, Cell::new(0, 2))?;
        for _ in 0..3 {
            steps.insert((ep.id, 2 * ep.step + 1), ep.step);
            self.wire
                .step(&mut rec, &mut ep, SEEK, self.deadline)
                .await?;
        }
        let (at, step) = (ep.at, ep.step);
        let seq = 2 * step + 1;
        steps.insert((ep.id, seq), step);
        self.wire
            .step(&mut rec, &mut ep, SEEK, self.deadline)
            .await?;
        // The last request again: the same answer again.
        let again = AnimatState {
            step,
            x: at.x,
            y: at.y,
            underfoot: class_code(ep.grid.get(at)),
            ..request(&ep, seq)
        };
        publish(&self.wire.moves, again, "move request")?;
        *rec.sends.entry((ep.id, seq)).or_default() += 1;
        self.wire.listen(&mut rec, QUIET).await;
        let got = rec.answers.get(&(ep.id, seq)).map_or(0, |a| a.len());
        if got < 2 {
            return Err(format!(
                "a repeated move request (episode {} seq {seq}) got no second answer within {QUIET:?}",
                ep.id
            ));
        }
        rec.check(&steps)
    }

    async fn obstacles(&mut self) -> Result<(), String> {
        let mut rec = Record::default();
        let id = self.id();
        // Traps and water (both iota -1) between the animat and the resource.
        let rows = [
            "..t...w..",
            ".t.t..w..",
            "..t.t.w.r",
            ".t.t.....",
            "..t...w..",
        ];
        let mut ep = self.wire.start(id, &rows, Cell::new(0, 2))?;
        for _ in 0..24 {
            let from = ep.at;
            let to = self
                .wire
                .step(&mut rec, &mut ep, SEEK, self.deadline)
                .await?;
            let bad = |c: Cell| matches!(ep.grid.get(c), Class::Trap | Class::Water);
            if bad(to) && ep.grid.neighbours(from).any(|c| !bad(c)) {
                return Err(format!(
                    "step {}: moved from {from} onto {to}, a {:?} cell of iota -1, with a free neighbour",
                    ep.step - 1,
                    ep.grid.get(to)
                ));
            }
        }
        rec.check(&BTreeMap::new())
    }

    async fn target(&mut self) -> Result<(), String> {
        let mut rec = Record::default();
        let mut steps = BTreeMap::new();
        let id = self.id();
        // A wall of traps with one gap, far from the straight line.
        let rows = [
            "....t....",
            "....t....",
            "....t...r",
            "....t....",
            "....t....",
            ".........",
        ];
        let mut ep = self.wire.start(id, &rows, Cell::new(0, 2))?;
        self.walk_to(&mut rec, &mut ep, Cell::new(8, 2), 30, &mut steps)
            .await?;
        rec.check(&steps)
    }

    async fn change(&mut self) -> Result<(), String> {
        let mut rec = Record::default();
        let mut steps = BTreeMap::new();
        let id = self.id();
        let rows = [
            "............",
            "............",
            "...........r",
            "............",
        ];
        let mut ep = self.wire.start(id, &rows, Cell::new(5, 2))?;
        for _ in 0..2 {
            steps.insert((ep.id, 2 * ep.step + 1), ep.step);
            self.wire
                .step(&mut rec, &mut ep, SEEK, self.deadline)
                .await?;
        }
        self.wire.change(&mut ep, |g| {
            g.set(Cell::new(11, 2), Class::Grass);
            g.set(Cell::new(0, 1), Class::Resource);
        })?;
        self.walk_to(&mut rec, &mut ep, Cell::new(0, 1), 20, &mut steps)
            .await?;
        rec.check(&steps)
    }

    async fn stale(&mut self) -> Result<(), String> {
        let mut rec = Record::default();
        let mut steps = BTreeMap::new();
        let rows = [".......", "......r", "......."];
        let old_id = self.id();
        let mut old = self.wire.start(old_id, &rows, Cell::new(0, 1))?;
        steps.insert((old.id, 1), 0);
        self.wire
            .step(&mut rec, &mut old, SEEK, self.deadline)
            .await?;
        let id = self.id();
        let mut ep = self.wire.start(id, &rows, Cell::new(0, 1))?;
        steps.insert((ep.id, 1), 0);
        self.wire
            .step(&mut rec, &mut ep, SEEK, self.deadline)
            .await?;
        // None of these may be answered ("sends" stays 0 for them).
        let w = &self.wire;
        // The older episode goes on.
        publish(&w.decisions, decision(&old, 2, SEEK), "decision")?;
        publish(&w.moves, request(&old, 3), "move request")?;
        // An episode nobody started.
        let foreign = Episode {
            id: ep.id + 1000,
            grid: ep.grid.clone(),
            version: 0,
            at: ep.at,
            step: 1,
        };
        publish(&w.objects, objects(&foreign), "object grid")?;
        publish(&w.decisions, decision(&foreign, 2, SEEK), "decision")?;
        publish(&w.moves, request(&foreign, 3), "move request")?;
        // The current episode: a grid version that was never published.
        let mut unknown = request(&ep, 3);
        unknown.grid_version = 7;
        publish(&w.decisions, decision(&ep, 2, SEEK), "decision")?;
        publish(&w.moves, unknown, "move request")?;
        // Bad iota values, then a request that would use them.
        let mut bad = decision(&ep, 4, SEEK);
        bad.iota_trap = 5;
        publish(&w.decisions, bad, "decision")?;
        publish(&w.moves, request(&ep, 5), "move request")?;
        // A cell outside the grid.
        let mut outside = request(&ep, 3);
        outside.x = 200;
        publish(&w.moves, outside, "move request")?;
        w.listen(&mut rec, QUIET).await;
        for (what, key) in [
            ("the older episode's request", (old.id, 3)),
            ("a request of an episode nobody started", (foreign.id, 3)),
            ("a request for a grid version never published", (ep.id, 3)),
            ("a request after a decision with iota 5", (ep.id, 5)),
        ] {
            if let Some(a) = rec.answers.get(&key) {
                return Err(format!("{what} was answered: {:?}", a[0]));
            }
        }
        // A repeated decision (seq 2, now with other iota values) changes nothing: the
        // episode goes on with the first one.
        let mut again = decision(&ep, 2, SEEK);
        again.iota_resource = -1;
        publish(&w.decisions, again, "decision")?;
        // The episode is undisturbed: its next requests are answered as usual.
        for _ in 0..2 {
            steps.insert((ep.id, 2 * ep.step + 1), ep.step);
            w.step(&mut rec, &mut ep, SEEK, self.deadline).await?;
        }
        if ep.at.x <= 1 {
            return Err(format!(
                "the animat did not go on towards the resource: at {}",
                ep.at
            ));
        }
        rec.check(&steps)
    }
}

fn spawn_planner(command: &[String], namespace: &str, log: &std::path::Path) -> Result<Child> {
    let out = std::fs::File::create(log).with_context(|| format!("creating {}", log.display()))?;
    Command::new(&command[0])
        .args(&command[1..])
        .args(["--ros-args", "-r", &format!("__ns:={namespace}")])
        .stdin(Stdio::null())
        .stdout(out.try_clone()?)
        .stderr(out)
        .spawn()
        .with_context(|| format!("cannot start the planner {:?}", command[0]))
}

fn main() -> std::process::ExitCode {
    run_main("planner_conformance", run)
}

async fn run() -> Result<()> {
    let args = Args::parse();
    let namespace = format!("/rc_conformance_{}", std::process::id());
    let log = std::env::temp_dir().join(format!("rc_conformance_{}.log", std::process::id()));
    let mut planner = spawn_planner(&args.planner, &namespace, &log)?;
    let pid = planner.id();
    let result = scenarios(&args, &namespace, &mut planner).await;
    // Stopped by its id (SIGTERM, then SIGKILL after 5 s).
    if planner.try_wait()?.is_none() {
        let _ = Command::new("kill")
            .args(["-TERM", &pid.to_string()])
            .stderr(Stdio::null())
            .status();
    }
    for _ in 0..50 {
        if planner.try_wait()?.is_some() {
            break;
        }
        tokio::time::sleep(Duration::from_millis(100)).await;
    }
    if planner.try_wait()?.is_none() {
        let _ = planner.kill();
        let _ = planner.wait();
    }
    match result {
        Ok(0) => {
            let _ = std::fs::remove_file(&log);
            Ok(())
        }
        Ok(failed) => bail!(
            "{failed} scenario(s) failed; the planner's log: {}",
            log.display()
        ),
        Err(e) => bail!("{e:#} (the planner's log: {})", log.display()),
    }
}

async fn scenarios(args: &Args, namespace: &str, planner: &mut Child) -> Result<u32> {
    let ros = RosArgs::split(
        ["planner_conformance", "--ros-args", "-r"]
            .into_iter()
            .map(String::from)
            .chain([format!("__ns:={namespace}")]),
    )?
    .1;
    let node = SuiteNode::new("planner_conformance", &ros, &NoSettings {})?;
    let wire = Wire::new(node)?;
    wire.wait_for_planner(Duration::from_secs(args.discovery_s), planner)
        .await?;
    let mut kit = Kit {
        wire,
        deadline: Duration::from_millis(args.deadline_ms),
        next_id: 0,
    };
    let names = ["answers", "obstacles", "target", "change", "stale"];
    let chosen: Vec<&str> = names
        .iter()
        .copied()
        .filter(|n| args.only.is_empty() || args.only.iter().any(|o| o == n))
        .collect();
    if chosen.is_empty() {
        bail!("--only names no scenario (there are: {})", names.join(", "));
    }
    let mut failed = 0;
    for name in &chosen {
        let r = match *name {
            "answers" => kit.answers().await,
            "obstacles" => kit.obstacles().await,
            "target" => kit.target().await,
            "change" => kit.change().await,
            _ => kit.stale().await,
        };
        match r {
            Ok(()) => println!("ok    {name}"),
            Err(e) => {
                failed += 1;
                println!("FAIL  {name}: {e}");
            }
        }
    }
    println!(
        "{} of {} scenarios passed",
        chosen.len() as u32 - failed,
        chosen.len()
    );
    Ok(failed)
}
