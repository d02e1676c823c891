//! The shunting planner node's side of the lockstep protocol, without ROS.
//!
//! A move request (`AnimatState` with phase MOVE, seq n) is answered once the planner
//! holds the decision with seq n - 1 (its iota values) and the object grid with the
//! request's grid version: DDS orders messages per writer only, so these three may
//! arrive in any order. The answer is the landscape and the next cell by gradient
//! ascent, exactly as the in-process runner computes them (ties drawn, under
//! `shunting.move_ties: random`, from the spec's tie seed and the request's step).

use rc_lattice::Cell;

use rc_core::Grid;
use rc_core::{ClassIota, Iota};
use rc_msgs::lockstep::{DropCounts, DropReason, Dropped, EpisodeGate, EpisodeOrder, Waiting};
use std::collections::BTreeMap;

use rc_msgs::parameters::{Described, Sections, leaves, nested, under};
use rc_msgs::rc::{ActivityLandscape, AnimatState, Decision, EpisodeSpec, NextCell, ObjectGrid};
use rc_msgs::standard::geometry_msgs::Pose;
use rc_msgs::standard::nav_msgs::{MapMetaData, OccupancyGrid};
use serde::{Deserialize, Serialize};

use rc_shunting::Landscape;
use rc_shunting::{ParamError, ShuntingParams};
use rc_shunting::{Planner, PlannerKind};
use rc_shunting::{next_cell, tie_draw};

/// The planner node's settings (its ROS parameters). Unknown parameters are refused
/// when they are assigned (`rc_ros`'s settings), not here: the plugins' sections are
/// open names.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct PlannerSettings {
    /// Which planner answers the RC task's moves: `-p method:=wavefront` makes this
    /// node the wavefront planner there. Plans on a map use `planner_plugins`.
    pub method: PlannerKind,
    /// Eq. 1's parameters and the ascent's rules.
    pub shunting: ShuntingParams,
    /// How a `map`'s occupancy values become obstacles (`-p grid.occupied:=50`).
    pub grid: rc_maps::OccupancyRules,
    /// Publish each landscape also as a standard grid ([`landscape_grid`]), for viewers;
    /// off, an evolution over topics sends a message less per move.
    pub viewer_topics: bool,
    /// The node waits this long before each answer: a stand-in for a slower planner
    /// (how many worker groups pay off is measured with it).
    pub answer_delay_ms: u64,
    /// A managed (lifecycle) node: it starts unconfigured and serves only while a
    /// lifecycle manager (nav2's, `ros2 lifecycle set`) has it active. Off by default,
    /// so that the RC suite, which has no manager, starts as it always has.
    pub managed: bool,
    /// A managed node's heartbeat to nav2's lifecycle_manager while active, every this
    /// many seconds (0: no bond): nav2's servers' parameter of that name and default.
    pub bond_heartbeat_period: f64,
    /// The frame the map is in and plans are made in (nav2's costmap parameter and
    /// default).
    pub global_frame: String,
    /// The robot's frame: a plan without a start (`use_start: false`, `goal_pose`)
    /// starts at its pose in `global_frame`, from `/tf` and `/tf_static`.
    pub robot_base_frame: String,
    /// How old, in seconds, a moving transform may be for the robot's pose (nav2's
    /// costmap default).
    pub transform_tolerance: f64,
    /// nav2's planner_server parameter: a plan that takes longer than one period of
    /// this rate (Hz) is warned about; 0 or less, never. nav2's default, 1.0.
    pub expected_planner_frequency: f64,
    /// The planners that plan on maps, by the names `planner_id` gives (nav2's layout:
    /// each name is a section of parameters, `GridBased.plugin`, ...). A `goal_pose`
    /// plans with the first.
    pub planner_plugins: Vec<String>,
    /// The sections `planner_plugins` names.
    #[serde(flatten)]
    pub plugins: BTreeMap<String, PlannerPlugin>,
}

/// A planner plugin's section, as nav2's planner_server configures each of its
/// plugins.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PlannerPlugin {
    /// Which planner: `rc_planner::Shunting` (the paper's field) or
    /// `rc_planner::Wavefront` (exact path lengths).
    pub plugin: PluginKind,
    /// NavFn's goal tolerance (m): a goal that cannot be reached is replaced by the
    /// reachable free cell nearest it within this distance ([`MapFrame::goal_within`]).
    /// 0 here, where NavFn's default is 0.5: a goal on an obstacle is refused unless a
    /// tolerance is asked for.
    ///
    /// [`MapFrame::goal_within`]: rc_maps::MapFrame::goal_within
    pub tolerance: f64,
    /// Whether unknown cells (-1) may be crossed (NavFn's parameter and default).
    pub allow_unknown: bool,
}

impl Default for PlannerPlugin {
    fn default() -> Self {
        PlannerPlugin {
            plugin: PluginKind::Shunting,
            tolerance: 0.0,
            allow_unknown: true,
        }
    }
}

/// A planner plugin's `plugin` value: nav2 names plugins `package::Class` (or, in older
/// files, `package/Class`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum PluginKind {
    /// The shunting field.
    #[default]
    #[serde(rename = "rc_planner::Shunting", alias = "rc_planner/Shunting")]
    Shunting,
    /// The wavefront.
    #[serde(rename = "rc_planner::Wavefront", alias = "rc_planner/Wavefront")]
    Wavefront,
}

impl PluginKind {
    /// The planner the plugin is.
    pub fn planner(self) -> PlannerKind {
        match self {
            PluginKind::Shunting => PlannerKind::Shunting,
            PluginKind::Wavefront => PlannerKind::Wavefront,
        }
    }
}

impl Described for PlannerPlugin {
    fn descriptions() -> Vec<(String, &'static str)> {
        leaves(&[
            (
                "plugin",
                "The planner: rc_planner::Shunting (the paper's field) or rc_planner::Wavefront (exact path lengths).",
            ),
            (
                "tolerance",
                "How far (m) a plan may end from a goal it cannot reach: at the nearest reachable free cell within it (0: the goal or nothing).",
            ),
            (
                "allow_unknown",
                "Whether unknown map cells (-1) may be crossed.",
            ),
        ])
        .collect()
    }
}

impl PlannerSettings {
    /// The plugin a `planner_id` names, as nav2's planner_server chooses: the plugin of
    /// that name, or with an empty id the only one; refused with the reason else.
    pub fn plugin(&self, id: &str) -> Result<(&str, &PlannerPlugin), String> {
        let named = |name: &str| {
            self.plugins
                .get_key_value(name)
                .map(|(n, p)| (n.as_str(), p))
        };
        match (named(id), self.planner_plugins.as_slice()) {
            (Some(found), _) => Ok(found),
            (None, [only]) if id.is_empty() => {
                named(only).ok_or_else(|| format!("planner {only:?} has no parameters"))
            }
            (None, all) => Err(format!(
                "planner_id {id:?} is not a planner of this server; its planners are: {}{}",
                all.join(", "),
                if id.is_empty() && all.len() > 1 {
                    " (an empty id chooses only where there is one)"
                } else {
                    ""
                }
            )),
        }
    }

    /// The plugin that plans for `goal_pose`: the first.
    pub fn first_plugin(&self) -> Option<(&str, &PlannerPlugin)> {
        let first = self.planner_plugins.first()?;
        self.plugins
            .get_key_value(first)
            .map(|(n, p)| (n.as_str(), p))
    }
}

impl Default for PlannerSettings {
    fn default() -> Self {
        PlannerSettings {
            method: PlannerKind::default(),
            shunting: ShuntingParams::default(),
            grid: rc_maps::OccupancyRules::default(),
            viewer_topics: true,
            answer_delay_ms: 0,
            managed: false,
            bond_heartbeat_period: 0.1,
            global_frame: "map".into(),
            robot_base_frame: "base_link".into(),
            transform_tolerance: 0.3,
            expected_planner_frequency: 1.0,
            planner_plugins: vec!["GridBased".into()],
            plugins: [("GridBased".into(), PlannerPlugin::default())].into(),
        }
    }
}

impl Described for PlannerSettings {
    fn descriptions() -> Vec<(String, &'static str)> {
        leaves(&[(
            "method",
            "The planner that answers: shunting (the paper's field) or wavefront (exact path lengths).",
        )])
        .chain(under("shunting", ShuntingParams::DESCRIPTIONS))
        .chain(nested::<rc_maps::OccupancyRules>("grid"))
        .chain(leaves(&[
            (
                "viewer_topics",
                "Publish each landscape also on planner/landscape_grid (a grid RViz and Foxglove draw).",
            ),
            (
                "answer_delay_ms",
                "Wait this long before each answer: a stand-in for a slower planner (benchmarks).",
            ),
            (
                "managed",
                "A managed (lifecycle) node: start unconfigured and serve only while active, as nav2's lifecycle_manager brings its servers up.",
            ),
            (
                "bond_heartbeat_period",
                "A managed node's bond heartbeat to nav2's lifecycle_manager, every this many seconds while active (0: no bond).",
            ),
            ("global_frame", "The frame maps and plans are in."),
            (
                "robot_base_frame",
                "The robot's frame: plans without a start begin at its pose in global_frame, from /tf and /tf_static (else the pose on planner/start).",
            ),
            (
                "transform_tolerance",
                "How old (s) a moving transform may be for the robot's pose.",
            ),
            (
                "expected_planner_frequency",
                "Warn about a map plan that takes longer than one period of this rate (Hz; 0: never), as nav2's planner_server does.",
            ),
            (
                "planner_plugins",
                "The planners for map plans, by the names planner_id gives; each name is a section of parameters (NAME.plugin, ...). goal_pose plans with the first.",
            ),
        ]))
        .collect()
    }

    fn sections() -> Option<Sections> {
        Some(Sections::of::<PlannerPlugin>("planner_plugins"))
    }
}

/// Messages of a newer episode kept until its spec arrives.
const WAITING: usize = 64;

#[derive(Clone, Debug)]
enum Early {
    Grid(ObjectGrid),
    Decision(Decision),
    State(AnimatState),
}

/// The planner node's state: the current episode, the grid versions and decisions it
/// holds, and the move requests waiting for them.
pub struct PlannerNode {
    params: ShuntingParams,
    method: PlannerKind,
    net: Option<Planner>,
    gate: EpisodeGate,
    /// The current episode's tie stream (`EpisodeSpec.tie_seed`).
    tie_seed: u64,
    grid: Option<(u64, Grid)>,
    /// Recent decisions of the current episode: (seq, iota).
    decisions: Vec<(u32, ClassIota)>,
    request: Option<AnimatState>,
    /// The latest answer of the current episode (re-sent if its request is repeated).
    answered: Option<Answer>,
    reanswered: u64,
    /// The last landscape, by (grid version, iota): a steer after a pick-up often
    /// needs the same one again.
    last: Option<(u64, ClassIota, Landscape)>,
    waiting: Waiting<Early>,
    drops: DropCounts,
}

/// Decades below the peak that [`landscape_grid`] spans.
const DECADES: f64 = 12.0;

/// A landscape as a standard grid that RViz and Foxglove draw, aligned with the world's
/// `world/occupancy` (`crate::world::occupancy`: its header, 1 m cells, the origin at
/// the corner, rows from the bottom): 0 at the peak activity to 99 at `1e-12` of it or
/// less, on a log scale, as the paper's Fig. 2 shades it; 100 where the activity is
/// negative; -1 (unknown) where it is zero.
pub fn landscape_grid(l: &ActivityLandscape) -> OccupancyGrid {
    let (w, h) = (l.width as usize, l.height as usize);
    let peak = l.activity.iter().copied().fold(0.0f64, f64::max);
    let mut data = Vec::with_capacity(w * h);
    for row in (0..h).rev() {
        for &v in l.activity.get(row * w..(row + 1) * w).unwrap_or(&[]) {
            data.push(if v < 0.0 {
                100
            } else if v > 0.0 && peak > 0.0 {
                let decades = -(v / peak).log10();
                (99.0 * (decades / DECADES).min(1.0)).round() as i8
            } else {
                -1
            });
        }
    }
    OccupancyGrid {
        info: MapMetaData {
            map_load_time: l.header.stamp,
            resolution: 1.0,
            width: u32::from(l.width),
            height: u32::from(l.height),
            origin: Pose::default(),
        },
        header: l.header.clone(),
        data,
    }
}

/// An answer: the landscape, then the next cell.
pub type Answer = (ActivityLandscape, NextCell);

impl PlannerNode {
    /// A planner with no episode yet; refuses parameters that would let activity
    /// diverge.
    pub fn new(settings: PlannerSettings) -> Result<PlannerNode, ParamError> {
        settings.shunting.validate()?;
        Ok(PlannerNode {
            params: settings.shunting,
            method: settings.method,
            net: None,
            gate: EpisodeGate::default(),
            tie_seed: 0,
            grid: None,
            decisions: Vec::new(),
            request: None,
            answered: None,
            reanswered: 0,
            last: None,
            waiting: Waiting::new(WAITING),
            drops: DropCounts::default(),
        })
    }

    /// Messages dropped so far, by reason.
    pub fn drops(&self) -> DropCounts {
        self.drops
    }

    /// Repeated move requests answered again with the same answer.
    pub fn reanswered(&self) -> u64 {
        self.reanswered
    }

    /// A spec: starts its episode, and answers the requests of it that came first.
    pub fn on_spec(&mut self, spec: &EpisodeSpec) -> Result<Vec<Answer>, Dropped> {
        // Refused by the same rule as in the world and the decision node, so that all
        // three start the same episodes.
        let mut gate = self.gate;
        gate.start(spec.episode_id)
            .map_err(|d| self.drops.count(d))?;
        crate::wire::admit_spec(spec).map_err(|d| self.drops.count(d))?;
        self.gate = gate;
        self.tie_seed = spec.tie_seed;
        self.grid = None;
        self.decisions.clear();
        self.request = None;
        self.answered = None;
        self.last = None;
        let (early, others) = self.waiting.take(spec.episode_id);
        for _ in 0..others {
            self.drops.add(DropReason::Foreign);
        }
        let mut answers = Vec::new();
        for m in early {
            let r = match m {
                Early::Grid(g) => self.on_grid(&g),
                Early::Decision(d) => self.on_decision(&d),
                Early::State(s) => self.on_state(&s),
            };
            answers.extend(r.ok().flatten());
        }
        Ok(answers)
    }

    /// `Ok(true)` if the message is for the current episode; a newer one waits.
    fn admit(
        &mut self,
        id: u64,
        what: &str,
        early: impl FnOnce() -> Early,
    ) -> Result<bool, Dropped> {
        match self.gate.order(id) {
            EpisodeOrder::Current => Ok(true),
            EpisodeOrder::Newer => {
                if let Some(d) = self.waiting.push(id, early()) {
                    self.drops.add(d.reason);
                }
                Ok(false)
            }
            EpisodeOrder::Older => {
                let d = self.gate.check(id, what).unwrap_err();
                Err(self.drops.count(d))
            }
        }
    }

    /// An object grid: kept by version, and the request waiting for it answered.
    pub fn on_grid(&mut self, g: &ObjectGrid) -> Result<Option<Answer>, Dropped> {
        if !self.admit(g.episode_id, "object grid", || Early::Grid(g.clone()))? {
            return Ok(None);
        }
        if self.grid.as_ref().is_some_and(|(v, _)| g.version <= *v) {
            let d = Dropped::new(
                DropReason::Duplicate,
                format!("object grid version {} is not newer", g.version),
            );
            return Err(self.drops.count(d));
        }
        let grid =
            match crate::wire::grid_from_cells("ObjectGrid.cells", g.width, g.height, &g.cells) {
                Ok(grid) => grid,
                Err(e) => {
                    return Err(self
                        .drops
                        .count(Dropped::new(DropReason::Invalid, e.to_string())));
                }
            };
        if self
            .net
            .as_ref()
            .is_none_or(|n| n.size() != (g.width, g.height))
        {
            let net = Planner::new(self.method, g.width, g.height, self.params)
                .expect("parameters validated at start");
            self.net = Some(net);
        }
        self.grid = Some((g.version, grid));
        Ok(self.try_answer())
    }

    /// A decision: its iota values kept by seq, and the request waiting for it answered.
    pub fn on_decision(&mut self, d: &Decision) -> Result<Option<Answer>, Dropped> {
        if !self.admit(d.episode_id, "decision", || Early::Decision(d.clone()))? {
            return Ok(None);
        }
        let iota = |v: i8| Iota::from_value(v);
        let (Some(resource), Some(stone), Some(water), Some(trap)) = (
            iota(d.iota_resource),
            iota(d.iota_stone),
            iota(d.iota_water),
            iota(d.iota_trap),
        ) else {
            let e = Dropped::new(
                DropReason::Invalid,
                format!("decision seq {}: an iota is not -1, 0 or 1", d.seq),
            );
            return Err(self.drops.count(e));
        };
        if self.decisions.iter().any(|&(s, _)| s == d.seq) {
            let e = Dropped::new(
                DropReason::Duplicate,
                format!("decision seq {} already received", d.seq),
            );
            return Err(self.drops.count(e));
        }
        // Only the latest few matter: a move uses the decision just before it.
        if self.decisions.len() == 8 {
            self.decisions.remove(0);
        }
        self.decisions.push((
            d.seq,
            ClassIota {
                resource,
                stone,
                water,
                trap,
            },
        ));
        let answer = self.try_answer();
        if answer.is_none() && self.request.is_none() {
            // The move request usually follows: settle its landscape now, while the
            // world is still applying this decision.
            if let Some(version) = self.grid.as_ref().map(|(v, _)| *v) {
                let iota = self.decisions.last().expect("just pushed").1;
                self.ensure_landscape(version, iota);
            }
        }
        Ok(answer)
    }

    /// Makes `self.last` the landscape of the current grid (at `version`) under `iota`.
    fn ensure_landscape(&mut self, version: u64, iota: ClassIota) {
        if self
            .last
            .as_ref()
            .is_some_and(|(v, i, _)| *v == version && *i == iota)
        {
            return;
        }
        let (Some((_, grid)), Some(net)) = (self.grid.as_ref(), self.net.as_ref()) else {
            return;
        };
        let inputs = rc_planner::inputs_from_grid(grid, &iota, &self.params);
        let mut land = match self.last.take() {
            Some((_, _, land))
                if land.width() == grid.width() && land.height() == grid.height() =>
            {
                land
            }
            _ => net.landscape(),
        };
        net.settle(&inputs, &mut land);
        self.last = Some((version, iota, land));
    }

    /// A move request: answered once its decision and grid are here (again, the same,
    /// when it is repeated).
    pub fn on_state(&mut self, s: &AnimatState) -> Result<Option<Answer>, Dropped> {
        if s.phase != AnimatState::PHASE_MOVE {
            return Ok(None);
        }
        if !self.admit(s.episode_id, "request", || Early::State(s.clone()))? {
            return Ok(None);
        }
        if let Some(a) = self.answered.as_ref().filter(|a| a.1.seq == s.seq) {
            self.reanswered += 1;
            return Ok(Some(a.clone()));
        }
        if self.answered.as_ref().is_some_and(|a| s.seq < a.1.seq)
            || self.request.as_ref().is_some_and(|r| r.seq == s.seq)
        {
            let d = Dropped::new(
                DropReason::Duplicate,
                format!("move request seq {} already seen", s.seq),
            );
            return Err(self.drops.count(d));
        }
        if s.seq == 0 {
            let d = Dropped::new(
                DropReason::Invalid,
                "a move request cannot be seq 0 (it follows a decision)",
            );
            return Err(self.drops.count(d));
        }
        self.request = Some(s.clone());
        Ok(self.try_answer())
    }

    fn try_answer(&mut self) -> Option<Answer> {
        let s = self.request.as_ref()?;
        let &(_, iota) = self.decisions.iter().find(|&&(q, _)| q == s.seq - 1)?;
        let (version, grid) = self.grid.as_ref().filter(|(v, _)| *v == s.grid_version)?;
        let at = Cell::new(s.x, s.y);
        if !grid.contains(at) {
            // The request's cell is outside the grid it refers to.
            self.request = None;
            self.drops.add(DropReason::Invalid);
            return None;
        }
        let version = *version;
        let draw = tie_draw(self.tie_seed, s.step);
        let (width, height) = (grid.width(), grid.height());
        self.ensure_landscape(version, iota);
        let land = &self.last.as_ref().expect("just set").2;
        let to = next_cell(land, at, &self.params, draw);
        let s = self.request.take().expect("present");
        let landscape = ActivityLandscape {
            header: s.header.clone(),
            episode_id: s.episode_id,
            step: s.step,
            seq: s.seq,
            grid_version: version,
            width,
            height,
            activity: land.to_vec(),
        };
        let next = NextCell {
            header: s.header.clone(),
            episode_id: s.episode_id,
            step: s.step,
            seq: s.seq,
            x: to.x,
            y: to.y,
        };
        self.answered = Some((landscape.clone(), next.clone()));
        Some((landscape, next))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rc_core::Class;
    use rc_core::{ClassIota, Iota};
    use rc_msgs::standard::builtin_interfaces::Time;
    use rc_msgs::standard::std_msgs::Header;

    use rc_shunting::Shunting;

    fn header() -> Header {
        Header {
            stamp: Time::from_nanos(1_300_000_000),
            frame_id: "map".into(),
        }
    }

    #[test]
    fn the_landscape_grid_lies_on_the_worlds_occupancy_grid() {
        // A river down column 2, the resource at the east end of row 0.
        let mut grid = Grid::new(5, 3, Class::Grass).unwrap();
        for y in 0..3 {
            grid.set(Cell::new(2, y), Class::Water);
        }
        grid.set(Cell::new(4, 0), Class::Resource);
        let iota = ClassIota {
            resource: Iota::Positive,
            stone: Iota::Zero,
            water: Iota::Negative,
            trap: Iota::Negative,
        };
        let params = ShuntingParams::default();
        let field = Shunting::new(5, 3, params).unwrap();
        let mut land = field.landscape();
        field.settle(
            &rc_planner::inputs_from_grid(&grid, &iota, &params),
            &mut land,
        );
        let msg = ActivityLandscape {
            header: header(),
            width: 5,
            height: 3,
            activity: land.to_vec(),
            ..ActivityLandscape::default()
        };
        let g = landscape_grid(&msg);
        let o = crate::world::occupancy(&grid, header());
        assert_eq!((&g.header, &g.info), (&o.header, &o.info));
        // The river is negative where the world draws it; the resource is the peak.
        for (i, (&a, &b)) in g.data.iter().zip(&o.data).enumerate() {
            assert_eq!(a == 100, b == 100, "cell {i}: {a} against {b}");
        }
        let resource = (3 - 1) * 5 + 4;
        assert_eq!(g.data[resource], 0);
    }

    #[test]
    fn the_landscape_grid_shades_twelve_decades() {
        let msg = ActivityLandscape {
            header: header(),
            width: 6,
            height: 1,
            activity: vec![2.0, 2e-6, 0.0, -1.0, 2e-13, 2.0 * 10f64.powf(-0.5)],
            ..ActivityLandscape::default()
        };
        assert_eq!(landscape_grid(&msg).data, [0, 50, -1, 100, 99, 4]);
        let flat = ActivityLandscape {
            activity: vec![0.0; 6],
            ..msg
        };
        assert_eq!(landscape_grid(&flat).data, [-1; 6]);
    }
}
