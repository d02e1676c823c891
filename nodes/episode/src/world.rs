//! The world node's side of the lockstep protocol (`msgs/topics.json`), without ROS:
//! messages in, messages out. The node binary only moves them over topics.
//!
//! One request is outstanding at a time. An answer is applied only if it is for the
//! current episode and echoes the outstanding request's seq and step; anything else is
//! dropped with a reason and counted, and the episode goes on as if it never came.

use rc_msgs::lockstep::{DropCounts, DropReason, Dropped, EpisodeGate};
use rc_msgs::parameters::{Described, leaves, nested};
use rc_msgs::rc::{AnimatState, Decision, EpisodeResult, EpisodeSpec, NextCell, ObjectGrid};
use rc_msgs::standard::builtin_interfaces::Time;
use rc_msgs::standard::geometry_msgs::{Point, Pose, Quaternion, Vector3};
use rc_msgs::standard::nav_msgs::{MapMetaData, OccupancyGrid};
use rc_msgs::standard::rosgraph_msgs::Clock;
use rc_msgs::standard::std_msgs::{ColorRGBA, Header};
use rc_msgs::standard::visualization_msgs::{Marker, MarkerArray};
use serde::{Deserialize, Serialize};

use crate::wire::{
    check_genome, class_code, event_msg, instance_from_spec, object_grid, outcome_code,
};
use rc_core::Action;
use rc_core::{Class, Grid};
use rc_lattice::Cell;
use rc_world::{Episode, EpisodeRules, Event, Phase, Request};
use rc_world::{Instance, MapConfig};

/// The world node's settings (its ROS parameters).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct WorldSettings {
    /// Map parameters for specs that give a map kind and seed instead of the cells.
    pub map: MapConfig,
    /// Rules for specs whose step_limit is 0.
    pub episode: EpisodeRules,
    /// Simulated time per step on `/clock`, in milliseconds.
    pub step_ms: u32,
    /// The frame of the occupancy grid and the markers.
    pub frame_id: String,
    /// An unanswered request is sent again after this many milliseconds (the suite's
    /// subscriptions are best effort; see the contract in `docs/nodes.md`).
    pub resend_ms: u32,
    /// Publish what only viewers use: the occupancy grid and the animat's markers
    /// (`/clock` is always published). Off, an evolution over topics runs faster.
    pub viewer_topics: bool,
}

impl Default for WorldSettings {
    fn default() -> Self {
        WorldSettings {
            map: MapConfig::default(),
            episode: EpisodeRules::default(),
            step_ms: 100,
            frame_id: "map".into(),
            resend_ms: 100,
            viewer_topics: true,
        }
    }
}

impl Described for WorldSettings {
    fn descriptions() -> Vec<(String, &'static str)> {
        nested::<MapConfig>("map")
            .chain(nested::<EpisodeRules>("episode"))
            .chain(leaves(&[
                ("step_ms", "Simulated time per step on /clock, in milliseconds."),
                ("frame_id", "Frame of the occupancy grid and the markers."),
                ("resend_ms", "An unanswered request is sent again after this many milliseconds."),
                (
                    "viewer_topics",
                    "Publish world/occupancy and world/animat (only viewers read them; /clock is always published).",
                ),
            ]))
            .collect()
    }
}

/// A message for the node to publish.
#[derive(Clone, Debug, PartialEq)]
pub enum Out {
    /// On `world/occupancy`, for viewers.
    Occupancy(OccupancyGrid),
    /// On `world/objects`: the grid the planner plans on.
    Objects(ObjectGrid),
    /// A request: on `world/state` (a decision) or `world/move` (a move), by its phase.
    State(AnimatState),
    /// On `world/animat`, for viewers.
    Animat(MarkerArray),
    /// On `clock`: the episode's simulated time.
    Clock(Clock),
    /// On `episode/result`: how the episode ended.
    Result(EpisodeResult),
}

struct Live {
    id: u64,
    wall_column: u16,
    episode: Episode,
    seq: u32,
    /// The outstanding request, `None` once the episode is over.
    request: Option<AnimatState>,
    path: Vec<Cell>,
    published_version: Option<u64>,
    /// The latest object grid sent, repeated with an unanswered request.
    objects: Option<ObjectGrid>,
    last_step: u32,
    drops_at_start: u64,
}

/// The world: at most one live episode.
pub struct World {
    settings: WorldSettings,
    gate: EpisodeGate,
    live: Option<Live>,
    drops: DropCounts,
    /// Steps over all episodes: the simulated clock.
    steps: u64,
    requests: u64,
}

impl World {
    /// A world with no episode yet.
    pub fn new(settings: WorldSettings) -> World {
        World {
            settings,
            gate: EpisodeGate::default(),
            live: None,
            drops: DropCounts::default(),
            steps: 0,
            requests: 0,
        }
    }

    /// Messages dropped so far, by reason.
    pub fn drops(&self) -> DropCounts {
        self.drops
    }

    /// Steps (moves) and requests made over all episodes.
    pub fn totals(&self) -> (u64, u64) {
        (self.steps, self.requests)
    }

    /// The outstanding request, if any.
    pub fn request(&self) -> Option<&AnimatState> {
        self.live.as_ref().and_then(|l| l.request.as_ref())
    }

    /// What to send again when a request has gone unanswered for a while (a message
    /// was lost, or a node restarted): the latest object grid and the request. The
    /// answerers recognise the repeat by its seq and answer it again, identically.
    pub fn resend(&self) -> Vec<Out> {
        let Some(live) = &self.live else {
            return Vec::new();
        };
        let Some(request) = &live.request else {
            return Vec::new();
        };
        let mut out = Vec::new();
        if let Some(g) = &live.objects {
            out.push(Out::Objects(g.clone()));
        }
        out.push(Out::State(request.clone()));
        out
    }

    /// Simulated time now.
    pub fn now(&self) -> Time {
        let nanos = self.steps as i128 * self.settings.step_ms as i128 * 1_000_000;
        Time::from_nanos(nanos.min(i64::MAX as i128) as i64)
    }

    fn header(&self) -> Header {
        Header {
            stamp: self.now(),
            frame_id: self.settings.frame_id.clone(),
        }
    }

    /// Starts the spec's episode (abandoning any live one).
    pub fn on_spec(&mut self, spec: &EpisodeSpec) -> Result<Vec<Out>, Dropped> {
        // Only a newer id may start; commit to it once the spec is known to be good.
        let mut gate = self.gate;
        if let Err(d) = gate.start(spec.episode_id) {
            return Err(self.drops.count(d));
        }
        let instance =
            match check_genome(spec).and_then(|()| instance_from_spec(spec, &self.settings.map)) {
                Ok(i) => i,
                Err(e) => {
                    let d = Dropped::new(
                        DropReason::Invalid,
                        format!("spec {}: {e}", spec.episode_id),
                    );
                    return Err(self.drops.count(d));
                }
            };
        self.gate = gate;
        let rules = if spec.step_limit == 0 {
            self.settings.episode
        } else {
            // The step order is the node's own parameter, like the map's.
            EpisodeRules {
                step_limit: spec.step_limit,
                ..self.settings.episode
            }
        };
        Ok(self.begin(spec.episode_id, &instance, rules))
    }

    fn begin(&mut self, id: u64, instance: &Instance, rules: EpisodeRules) -> Vec<Out> {
        let episode = Episode::new(instance, rules);
        self.live = Some(Live {
            id,
            wall_column: instance.wall.map_or(0, |w| w.column),
            path: vec![episode.position()],
            episode,
            seq: 0,
            request: None,
            published_version: None,
            objects: None,
            last_step: 0,
            drops_at_start: self.drops.total(),
        });
        let mut out = vec![Out::Clock(Clock { clock: self.now() })];
        self.advance(&mut out, true);
        out
    }

    /// Applies a decision to the outstanding decision request.
    pub fn on_decision(&mut self, d: &Decision) -> Result<Vec<Out>, Dropped> {
        self.answerable("decision", d.episode_id, d.step, d.seq, true)
            .map_err(|e| self.drops.count(e))?;
        let action = match d.action {
            Decision::PICK_UP => Action::PickUp,
            Decision::PUT_DOWN => Action::PutDown,
            Decision::NONE => Action::None,
            a => {
                let e = Dropped::new(
                    DropReason::Invalid,
                    format!("decision action {a} is not -1, 0 or 1"),
                );
                return Err(self.drops.count(e));
            }
        };
        if let Some(bad) = [d.iota_resource, d.iota_stone, d.iota_water, d.iota_trap]
            .into_iter()
            .find(|v| !(-1..=1).contains(v))
        {
            let e = Dropped::new(
                DropReason::Invalid,
                format!("decision iota {bad} is not -1, 0 or 1"),
            );
            return Err(self.drops.count(e));
        }
        let live = self.live.as_mut().expect("answerable checked it");
        live.episode
            .decide(action)
            .expect("a decision request accepts any action");
        let mut out = Vec::new();
        self.advance(&mut out, false);
        Ok(out)
    }

    /// Applies the planner's next cell to the outstanding move request.
    pub fn on_next_cell(&mut self, n: &NextCell) -> Result<Vec<Out>, Dropped> {
        self.answerable("next cell", n.episode_id, n.step, n.seq, false)
            .map_err(|e| self.drops.count(e))?;
        let live = self.live.as_mut().expect("answerable checked it");
        if let Err(e) = live.episode.move_to(Cell::new(n.x, n.y)) {
            let e = Dropped::new(
                DropReason::Invalid,
                format!("next cell ({}, {}): {e}", n.x, n.y),
            );
            return Err(self.drops.count(e));
        }
        live.path.push(live.episode.position());
        let mut out = Vec::new();
        self.advance(&mut out, true);
        Ok(out)
    }

    /// Is this an answer to the outstanding request?
    fn answerable(
        &self,
        what: &str,
        id: u64,
        step: u32,
        seq: u32,
        decision: bool,
    ) -> Result<(), Dropped> {
        self.gate.check(id, what)?;
        let live = self.live.as_ref().expect("a current episode is live");
        let Some(req) = &live.request else {
            return Err(Dropped::new(
                DropReason::Late,
                format!("{what} for episode {id}, which is over"),
            ));
        };
        if seq < req.seq {
            return Err(Dropped::new(
                DropReason::Duplicate,
                format!("{what} for seq {seq}, already answered"),
            ));
        }
        if seq > req.seq {
            return Err(Dropped::new(
                DropReason::Unexpected,
                format!("{what} for seq {seq}, not yet asked (asking {})", req.seq),
            ));
        }
        if step != req.step {
            return Err(Dropped::new(
                DropReason::Invalid,
                format!(
                    "{what} for seq {seq} says step {step}, the request was step {}",
                    req.step
                ),
            ));
        }
        if decision != (req.phase != AnimatState::PHASE_MOVE) {
            return Err(Dropped::new(
                DropReason::Unexpected,
                format!(
                    "{what} for seq {seq}, which asks for a {}",
                    if decision { "move" } else { "decision" }
                ),
            ));
        }
        Ok(())
    }

    /// Publishes what changed and the next request (or the result). What the answerers
    /// need (the object grid, the request) goes first; what only viewers use (clock,
    /// occupancy, markers) after it, off the lockstep's critical path.
    fn advance(&mut self, out: &mut Vec<Out>, moved: bool) {
        let mut later = Vec::new();
        let live = self.live.as_mut().expect("advance runs on a live episode");
        let step = live.episode.step();
        if step != live.last_step {
            self.steps += u64::from(step - live.last_step);
            live.last_step = step;
            later.push(Out::Clock(Clock { clock: self.now() }));
        }
        let header = self.header();
        let viewers = self.settings.viewer_topics;
        let live = self.live.as_mut().expect("advance runs on a live episode");
        let ep = &live.episode;
        if live.published_version != Some(ep.version()) {
            live.published_version = Some(ep.version());
            let mut objects = object_grid(ep.grid());
            objects.header = header.clone();
            objects.episode_id = live.id;
            objects.step = ep.step();
            objects.version = ep.version();
            live.objects = Some(objects.clone());
            out.push(Out::Objects(objects));
            if viewers {
                later.push(Out::Occupancy(occupancy(ep.grid(), header.clone())));
            }
        }
        if moved && viewers {
            later.push(Out::Animat(markers(ep, &live.path, &header)));
        }
        let request = match ep.request() {
            Request::Done(o) => {
                let result = EpisodeResult {
                    header: header.clone(),
                    episode_id: live.id,
                    outcome: outcome_code(o),
                    steps: ep.step(),
                    bridges: ep.bridges(),
                    path_x: live.path.iter().map(|c| c.x).collect(),
                    path_y: live.path.iter().map(|c| c.y).collect(),
                    events: ep
                        .events()
                        .iter()
                        .map(|e| {
                            let mut m = event_msg(e);
                            if let Event::WallMoved { .. } = e {
                                m.x = live.wall_column;
                            }
                            m
                        })
                        .collect(),
                    dropped: (self.drops.total() - live.drops_at_start).min(u32::MAX as u64) as u32,
                };
                out.push(Out::Result(result));
                None
            }
            Request::Decide(_) | Request::Move => {
                let phase = match ep.phase() {
                    Phase::Act => AnimatState::PHASE_ACT,
                    Phase::Steer => AnimatState::PHASE_STEER,
                    Phase::Water => AnimatState::PHASE_WATER,
                    Phase::Move | Phase::Done(_) => AnimatState::PHASE_MOVE,
                };
                let state = ep.state();
                // The first request of an episode is seq 0; each answer moves it on.
                live.seq = if live.request.is_some() {
                    live.seq + 1
                } else {
                    0
                };
                Some(AnimatState {
                    header: header.clone(),
                    episode_id: live.id,
                    step: ep.step(),
                    seq: live.seq,
                    phase,
                    x: ep.position().x,
                    y: ep.position().y,
                    underfoot: class_code(state.class),
                    carrying: state.carrying,
                    grid_version: ep.version(),
                })
            }
        };
        if let Some(r) = &request {
            self.requests += 1;
            out.push(Out::State(r.clone()));
        }
        out.append(&mut later);
        live.request = request;
    }
}

/// Occupancy for viewers: water and traps 100, stones 50, the rest 0; rows bottom-up
/// so that the map is drawn as the paper draws it (row 0 at the top).
pub fn occupancy(grid: &Grid, header: Header) -> OccupancyGrid {
    let (w, h) = (grid.width(), grid.height());
    let mut data = Vec::with_capacity(grid.len());
    for row in (0..h).rev() {
        for x in 0..w {
            data.push(match grid.get(Cell::new(x, row)) {
                Class::Water | Class::Trap => 100,
                Class::Stone => 50,
                Class::Grass | Class::Resource => 0,
            });
        }
    }
    OccupancyGrid {
        info: MapMetaData {
            map_load_time: header.stamp,
            resolution: 1.0,
            width: w as u32,
            height: h as u32,
            origin: Pose::default(),
        },
        header,
        data,
    }
}

/// A cell's centre in the map frame (1 m cells, y up).
pub fn cell_centre(grid: &Grid, c: Cell) -> Point {
    Point {
        x: c.x as f64 + 0.5,
        y: (grid.height() - 1 - c.y) as f64 + 0.5,
        z: 0.0,
    }
}

fn markers(ep: &Episode, path: &[Cell], header: &Header) -> MarkerArray {
    let grid = ep.grid();
    let at = cell_centre(grid, ep.position());
    let colour = if ep.carrying() {
        ColorRGBA {
            r: 1.0,
            g: 0.55,
            b: 0.0,
            a: 1.0,
        }
    } else {
        ColorRGBA {
            r: 0.1,
            g: 0.3,
            b: 1.0,
            a: 1.0,
        }
    };
    let animat = Marker {
        header: header.clone(),
        ns: "animat".into(),
        id: 0,
        type_: Marker::SPHERE,
        action: Marker::ADD,
        pose: Pose {
            position: Point { z: 0.5, ..at },
            orientation: Quaternion::default(),
        },
        scale: Vector3 {
            x: 0.8,
            y: 0.8,
            z: 0.8,
        },
        color: colour,
        ..Marker::default()
    };
    let trail = Marker {
        header: header.clone(),
        ns: "path".into(),
        id: 1,
        type_: Marker::LINE_STRIP,
        action: Marker::ADD,
        pose: Pose::default(),
        scale: Vector3 {
            x: 0.15,
            y: 0.0,
            z: 0.0,
        },
        color: ColorRGBA {
            r: 0.1,
            g: 0.3,
            b: 1.0,
            a: 0.6,
        },
        points: path
            .iter()
            .map(|&c| Point {
                z: 0.3,
                ..cell_centre(grid, c)
            })
            .collect(),
        ..Marker::default()
    };
    MarkerArray {
        markers: vec![animat, trail],
    }
}
