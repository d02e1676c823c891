//! Planning on a ROS map (`nav_msgs/OccupancyGrid`) between two poses, for the `map`,
//! `goal_pose` and `plan` topics and nav2's `ComputePathToPose` action. Pure: the
//! node hands it messages and publishes what it returns.
//!
//! Geometry: cell `(x, y)` is data index `y * width + x`; its centre in the map's frame
//! is the origin pose applied to `((x + 1/2) r, (y + 1/2) r)` (`r` the resolution, the
//! origin's yaw honoured). A pose is in the cell whose square holds it; poses are taken
//! to be in the map's frame ([`crate::tf`] puts the robot's pose there).

use rc_lattice::Cell;
use rc_msgs::parameters::{Described, leaves};
use rc_msgs::standard::builtin_interfaces::Time;
use rc_msgs::standard::geometry_msgs::{Point, Pose, PoseStamped, Quaternion};
use rc_msgs::standard::map_msgs::OccupancyGridUpdate;
use rc_msgs::standard::nav_msgs::{MapMetaData, OccupancyGrid, Path};
use rc_msgs::standard::nav2_msgs::ComputePathToPoseResult as Codes;
use rc_msgs::standard::std_msgs::Header;
use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::movingai::GridMap;
use crate::route::GoalField;
use crate::shortcut::tighten;
use rc_shunting::Corners;
use rc_shunting::PlannerKind;
use rc_shunting::{ParamError, ShuntingParams};

/// The largest map accepted, in cells (4096 x 4096; a cold settle of the log-space field
/// there peaks at 914 MB, about 54 bytes a cell, and takes minutes:
/// `tests/bench/large_settle.rs -- --once 4096`).
pub const MAX_CELLS: u64 = 1 << 24;

/// The planner node's `grid.*` parameters: how occupancy values become obstacles, and how
/// a map is planned on.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct OccupancyRules {
    /// Cells at or above this occupancy (percent) are obstacles: nav2 map_server's
    /// default `occupied_thresh` of 0.65. Not read for a costmap.
    pub occupied: i8,
    /// Whether the map is a nav2 costmap (`global_costmap/costmap`: 100 lethal, 99
    /// inscribed, 1-98 inflation, 0 free, -1 unknown): lethal and inscribed cells are
    /// obstacles and the inflation costs shape the paths ([`cost_of`]). False (the
    /// default): a map, whose cells are obstacles or free by `occupied`.
    pub costmap: bool,
    /// On a costmap, how much more than a free cell the costliest inflated cell (98;
    /// 252 on costmap_2d's own scale) costs to cross: 4.03 as NavFn weighs costs (a cell
    /// of cost `c` is `50 + 0.8 c` to its 50 for a free one).
    pub cost_weight: f64,
    /// Whether unknown cells (-1) may be crossed (nav2's `allow_unknown`, default true).
    /// Not one of `grid.*`: as in nav2 each planner plugin has its own
    /// ([`MapFrame::with_unknown`]).
    #[serde(skip)]
    pub allow_unknown: bool,
    /// Whether a diagonal step may pass an obstacle's corner. False (the default), as
    /// for nav2's grid planners and the Moving AI benchmarks: a robot a cell wide cannot
    /// squeeze between two diagonal obstacles. The RC task keeps the animat's moves.
    pub cut_corners: bool,
    /// Threads for a cold settle of the shunting field, 0 for one per core: the field is
    /// the same to the bit for any number, so this only trades the settle's time against
    /// the other work on the machine.
    pub threads: u16,
    /// Whether each path is pulled taut within its route and straightened within line
    /// of sight ([`crate::tighten`]): the field's route without its detours and stair
    /// steps. False (the default): the path is gradient ascent's own, the model's.
    pub shortcut: bool,
}

impl Default for OccupancyRules {
    fn default() -> Self {
        OccupancyRules {
            occupied: 65,
            costmap: false,
            cost_weight: 0.8 * 252.0 / 50.0,
            allow_unknown: true,
            cut_corners: false,
            threads: 0,
            shortcut: false,
        }
    }
}

impl OccupancyRules {
    /// Whether a cell of occupancy `v` is an obstacle.
    pub fn blocks(&self, v: i8) -> bool {
        if v < 0 {
            !self.allow_unknown
        } else if self.costmap {
            v >= INSCRIBED
        } else {
            v >= self.occupied
        }
    }

    /// What crossing a passable cell of occupancy `v` costs beyond a free cell, in free
    /// cells: 0 on a map; on a costmap, [`cost_of`].
    pub fn cost(&self, v: i8) -> f64 {
        if self.costmap {
            cost_of(v, self.cost_weight)
        } else {
            0.0
        }
    }

    /// The threads a cold settle uses: `threads`, or one per core.
    pub fn settle_threads(&self) -> usize {
        match self.threads {
            0 => std::thread::available_parallelism().map_or(1, |n| n.get()),
            n => n as usize,
        }
    }

    /// The corner rule `cut_corners` stands for.
    pub fn corners(&self) -> Corners {
        if self.cut_corners {
            Corners::Cut
        } else {
            Corners::Avoid
        }
    }
}

/// The first of nav2's costmap values that are obstacles: a cell the robot's inscribed
/// circle would overlap an obstacle from (`INSCRIBED_INFLATED_OBSTACLE`, 253 in
/// costmap_2d, 99 in its `OccupancyGrid`).
pub const INSCRIBED: i8 = 99;

/// The cost beyond a free cell of crossing a cell whose costmap value is `v`, with
/// `weight` that of the costliest inflated cell: costmap_2d's publisher maps its costs
/// 1-252 to 1-98 (`1 + 97 (c - 1) / 251`), so `v` is taken back to
/// `c = 1 + 251 (v - 1) / 97` and costs `weight c / 252`; 0 for a free cell, and an
/// unknown one (-1, where crossed) costs as the costliest, as NavFn has it.
pub fn cost_of(v: i8, weight: f64) -> f64 {
    match v {
        ..0 => weight,
        0 => 0.0,
        v => {
            let c = 1.0 + 251.0 * (v.min(98) as f64 - 1.0) / 97.0;
            weight * c / 252.0
        }
    }
}

impl Described for OccupancyRules {
    fn descriptions() -> Vec<(String, &'static str)> {
        leaves(&[
            (
                "occupied",
                "Map cells at or above this occupancy (percent) are obstacles.",
            ),
            (
                "costmap",
                "Read the map as a nav2 costmap: 99 (inscribed) and 100 (lethal) are obstacles, 1-98 inflation costs that keep paths off walls (false: a map, obstacles by grid.occupied).",
            ),
            (
                "cost_weight",
                "On a costmap, how many free cells' worth more the costliest inflated cell (98) costs to cross (NavFn's weighting: 4.03).",
            ),
            (
                "cut_corners",
                "Whether a diagonal step on a map may pass an obstacle's corner (false: both cells beside it must be free, as in nav2's grid planners).",
            ),
            (
                "threads",
                "Threads for a cold settle of a map's shunting field (0: one per core); the field is the same for any number.",
            ),
            (
                "shortcut",
                "Whether each map path is pulled taut within two cells of the field's and straightened within line of sight, keeping the field's route (false: gradient ascent's own path).",
            ),
        ])
        .collect()
    }
}

/// Why a map message was refused.
#[derive(Debug, Error, PartialEq)]
pub enum OccupancyError {
    /// No cells.
    #[error("the map is {width} x {height} cells: it must have at least one")]
    Empty {
        /// The message's `info.width`.
        width: u32,
        /// The message's `info.height`.
        height: u32,
    },
    /// More cells than are planned on.
    #[error(
        "the map is {width} x {height} cells: at most 65535 a side and {MAX_CELLS} in all are planned"
    )]
    TooLarge {
        /// The message's `info.width`.
        width: u32,
        /// The message's `info.height`.
        height: u32,
    },
    /// `data` not one value per cell.
    #[error("the map has {len} values for {width} x {height} cells")]
    Length {
        /// Values in `data`.
        len: usize,
        /// The message's `info.width`.
        width: u32,
        /// The message's `info.height`.
        height: u32,
    },
    /// A resolution that is not a positive number.
    #[error("the map's resolution {0} is not a positive number of metres")]
    Resolution(f32),
    /// An origin pose with a NaN or infinite component.
    #[error("the map's origin is not finite")]
    Origin,
    /// An occupancy value outside -1 and 0 to 100.
    #[error("cell {index} holds {value}: occupancy is -1 (unknown) or 0 to 100")]
    Value {
        /// The cell's index in `data`.
        index: usize,
        /// What it holds.
        value: i8,
    },
    /// A `map_msgs/OccupancyGridUpdate` reaching past the map's edge.
    #[error(
        "the update's {width} x {height} cells from ({x}, {y}) do not lie on the {map_width} x {map_height} map"
    )]
    UpdateOutside {
        /// The update's first column.
        x: i32,
        /// The update's first row.
        y: i32,
        /// Its columns.
        width: u32,
        /// Its rows.
        height: u32,
        /// The map's columns.
        map_width: u16,
        /// The map's rows.
        map_height: u16,
    },
    /// An update whose `data` is not one value per cell.
    #[error("the update has {len} values for {width} x {height} cells")]
    UpdateLength {
        /// Values in `data`.
        len: usize,
        /// Its columns.
        width: u32,
        /// Its rows.
        height: u32,
    },
}

/// Why no path was planned, with nav2's error code for each.
#[derive(Debug, Error, PartialEq)]
pub enum PlanError {
    /// The start's (x, y) in the map frame lies on no cell.
    #[error("the start pose ({0}, {1}) is outside the map")]
    StartOutside(f64, f64),
    /// The goal's (x, y) in the map frame lies on no cell.
    #[error("the goal pose ({0}, {1}) is outside the map")]
    GoalOutside(f64, f64),
    /// The start's cell is occupied.
    #[error("the start cell {0} is an obstacle")]
    StartOccupied(Cell),
    /// The goal's cell is occupied.
    #[error("the goal cell {0} is an obstacle")]
    GoalOccupied(Cell),
    /// Gradient ascent from the start did not reach the goal.
    #[error("no path from {0} to {1}")]
    NoPath(Cell, Cell),
    /// The planner's parameters were refused.
    #[error("{0}")]
    Params(ParamError),
}

impl PlanError {
    /// The `ComputePathToPose` result's `error_code`.
    pub fn code(&self) -> u16 {
        match self {
            PlanError::StartOutside(..) => Codes::START_OUTSIDE_MAP,
            PlanError::GoalOutside(..) => Codes::GOAL_OUTSIDE_MAP,
            PlanError::StartOccupied(_) => Codes::START_OCCUPIED,
            PlanError::GoalOccupied(_) => Codes::GOAL_OCCUPIED,
            PlanError::NoPath(..) => Codes::NO_VALID_PATH,
            PlanError::Params(_) => Codes::UNKNOWN,
        }
    }
}

/// A map ready to plan on.
#[derive(Clone, Debug, PartialEq)]
pub struct MapFrame {
    /// The map's cells, blocked where the occupancy rules say.
    pub grid: GridMap,
    /// The occupancy of each cell, as the message gave it.
    values: Vec<i8>,
    /// What crossing each cell costs beyond a free one ([`OccupancyRules::cost`]);
    /// empty on a map that is not a costmap.
    costs: Vec<f64>,
    rules: OccupancyRules,
    header: Header,
    info: MapMetaData,
    /// The origin's position and yaw.
    origin: (f64, f64, f64),
    corners: Corners,
    threads: usize,
    shortcut: bool,
}

/// Each cell's cost under `rules`; empty where the map is not a costmap (no cell costs).
fn costs_of(values: &[i8], rules: &OccupancyRules) -> Vec<f64> {
    if rules.costmap {
        values.iter().map(|&v| rules.cost(v)).collect()
    } else {
        Vec::new()
    }
}

fn yaw_of(q: &Quaternion) -> f64 {
    (2.0 * (q.w * q.z + q.x * q.y)).atan2(1.0 - 2.0 * (q.y * q.y + q.z * q.z))
}

impl MapFrame {
    /// The map of a `nav_msgs/OccupancyGrid`, its cells blocked under `rules`; refused
    /// with the reason when the message describes no plannable map.
    pub fn from_msg(
        msg: &OccupancyGrid,
        rules: &OccupancyRules,
    ) -> Result<MapFrame, OccupancyError> {
        let info = msg.info;
        let (width, height) = (info.width, info.height);
        if width == 0 || height == 0 {
            return Err(OccupancyError::Empty { width, height });
        }
        if width > u16::MAX as u32
            || height > u16::MAX as u32
            || width as u64 * height as u64 > MAX_CELLS
        {
            return Err(OccupancyError::TooLarge { width, height });
        }
        if msg.data.len() != width as usize * height as usize {
            return Err(OccupancyError::Length {
                len: msg.data.len(),
                width,
                height,
            });
        }
        if !(info.resolution.is_finite() && info.resolution > 0.0) {
            return Err(OccupancyError::Resolution(info.resolution));
        }
        let p = info.origin.position;
        let q = info.origin.orientation;
        if ![p.x, p.y, q.x, q.y, q.z, q.w].iter().all(|v| v.is_finite()) {
            return Err(OccupancyError::Origin);
        }
        if let Some((index, &value)) = msg
            .data
            .iter()
            .enumerate()
            .find(|(_, v)| !(-1..=100).contains(*v))
        {
            return Err(OccupancyError::Value { index, value });
        }
        let blocked = msg.data.iter().map(|&v| rules.blocks(v)).collect();
        Ok(MapFrame {
            grid: GridMap {
                width: width as u16,
                height: height as u16,
                blocked,
            },
            values: msg.data.clone(),
            costs: costs_of(&msg.data, rules),
            rules: *rules,
            header: msg.header.clone(),
            info,
            origin: (p.x, p.y, yaw_of(&q)),
            corners: rules.corners(),
            threads: rules.settle_threads(),
            shortcut: rules.shortcut,
        })
    }

    /// Whether unknown cells are crossed on this map.
    pub fn allows_unknown(&self) -> bool {
        self.rules.allow_unknown
    }

    /// This map with unknown cells crossed or not, as a planner plugin's `allow_unknown`
    /// says.
    pub fn with_unknown(&self, allow: bool) -> MapFrame {
        let rules = OccupancyRules {
            allow_unknown: allow,
            ..self.rules
        };
        let mut next = self.clone();
        for (cell, &v) in next.grid.blocked.iter_mut().zip(&self.values) {
            *cell = rules.blocks(v);
        }
        next.costs = costs_of(&self.values, &rules);
        next.rules = rules;
        next
    }

    /// This map with the rectangle of `update` (nav2's costmap updates) written over it,
    /// its values read as the map's were. An update that does not lie on the map, or
    /// whose values are not one per cell or out of range, is refused.
    pub fn with_update(&self, update: &OccupancyGridUpdate) -> Result<MapFrame, OccupancyError> {
        let (mw, mh) = (self.grid.width, self.grid.height);
        let outside = OccupancyError::UpdateOutside {
            x: update.x,
            y: update.y,
            width: update.width,
            height: update.height,
            map_width: mw,
            map_height: mh,
        };
        let fits = |at: i32, len: u32, side: u16| at >= 0 && at as u64 + len as u64 <= side as u64;
        if !fits(update.x, update.width, mw) || !fits(update.y, update.height, mh) {
            return Err(outside);
        }
        let (w, h) = (update.width as usize, update.height as usize);
        if update.data.len() != w * h {
            return Err(OccupancyError::UpdateLength {
                len: update.data.len(),
                width: update.width,
                height: update.height,
            });
        }
        if let Some((index, &value)) = update
            .data
            .iter()
            .enumerate()
            .find(|(_, v)| !(-1..=100).contains(*v))
        {
            return Err(OccupancyError::Value { index, value });
        }
        let mut next = self.clone();
        let (x0, y0) = (update.x as usize, update.y as usize);
        for (row, values) in update.data.chunks(w.max(1)).enumerate().take(h) {
            let start = (y0 + row) * mw as usize + x0;
            next.values[start..start + w].copy_from_slice(values);
            for (cell, &v) in next.grid.blocked[start..start + w].iter_mut().zip(values) {
                *cell = self.rules.blocks(v);
            }
            if !next.costs.is_empty() {
                for (cost, &v) in next.costs[start..start + w].iter_mut().zip(values) {
                    *cost = self.rules.cost(v);
                }
            }
        }
        Ok(next)
    }

    fn resolution(&self) -> f64 {
        self.info.resolution as f64
    }

    /// The cell a pose is in, if it is on the map.
    pub fn cell_of(&self, pose: &Pose) -> Option<Cell> {
        let (ox, oy, yaw) = self.origin;
        let (dx, dy) = (pose.position.x - ox, pose.position.y - oy);
        // Into the grid's own axes.
        let (c, s) = (yaw.cos(), yaw.sin());
        let (u, v) = (c * dx + s * dy, -s * dx + c * dy);
        let r = self.resolution();
        let (x, y) = ((u / r).floor(), (v / r).floor());
        let inside =
            x >= 0.0 && y >= 0.0 && x < self.grid.width as f64 && y < self.grid.height as f64;
        inside.then(|| Cell::new(x as u16, y as u16))
    }

    /// The centre of a cell, with the map's orientation.
    pub fn pose_of(&self, cell: Cell) -> Pose {
        let (ox, oy, yaw) = self.origin;
        let r = self.resolution();
        let (u, v) = ((cell.x as f64 + 0.5) * r, (cell.y as f64 + 0.5) * r);
        let (c, s) = (yaw.cos(), yaw.sin());
        Pose {
            position: Point {
                x: ox + c * u - s * v,
                y: oy + s * u + c * v,
                z: self.info.origin.position.z,
            },
            orientation: self.info.origin.orientation,
        }
    }

    /// The cell of a start pose, if a plan can start there.
    fn start_cell(&self, start: &Pose) -> Result<Cell, PlanError> {
        let from = self
            .cell_of(start)
            .ok_or(PlanError::StartOutside(start.position.x, start.position.y))?;
        if self.grid.is_blocked(from) {
            return Err(PlanError::StartOccupied(from));
        }
        Ok(from)
    }

    /// Settles `kind`'s field towards `goal` (the costly part of a plan: seconds on a
    /// 1024 x 1024 map for the shunting field); `stamp` goes into the landscape's header.
    pub fn settle(
        &self,
        kind: PlannerKind,
        params: &ShuntingParams,
        goal: &Pose,
        stamp: Time,
    ) -> Result<SettledGoal, PlanError> {
        let to = self.goal_cell(goal)?;
        let field = GoalField::settle_costed(
            kind,
            &self.grid,
            &self.costs,
            to,
            params,
            self.corners,
            self.threads,
        )
        .map_err(PlanError::Params)?;
        Ok(self.settled(kind, to, field, stamp))
    }

    /// [`Self::settle`] for the goal of `previous`, a field settled on an earlier
    /// version of this map, from that field ([`GoalField::resettle`]): the same field
    /// in fewer sweeps. `None` where it does not apply: another goal cell, the
    /// wavefront, another size.
    pub fn resettle(
        &self,
        previous: &SettledGoal,
        params: &ShuntingParams,
        goal: &Pose,
        stamp: Time,
    ) -> Option<Result<SettledGoal, PlanError>> {
        if self.cell_of(goal) != Some(previous.goal) {
            return None;
        }
        let to = match self.goal_cell(goal) {
            Ok(to) => to,
            Err(e) => return Some(Err(e)),
        };
        let field = previous
            .field
            .resettle(&self.grid, &self.costs, to, params, self.corners)?;
        Some(
            field
                .map_err(PlanError::Params)
                .map(|field| self.settled(previous.kind, to, field, stamp)),
        )
    }

    /// Where a plan to `goal` from `start` ends, with nav2's goal `tolerance` (metres):
    /// `goal` itself where its cell is free and reachable or `tolerance` is 0; else, as
    /// NavFn does, the centre of the reachable free cell nearest the goal within
    /// `tolerance` (ties: the lower row, then column), with the goal's orientation. A
    /// goal off the map is refused whatever the tolerance, as in nav2.
    pub fn goal_within(
        &self,
        start: &Pose,
        goal: &Pose,
        tolerance: f64,
    ) -> Result<Pose, PlanError> {
        let own = self
            .cell_of(goal)
            .ok_or(PlanError::GoalOutside(goal.position.x, goal.position.y))?;
        if tolerance.is_nan() || tolerance <= 0.0 {
            return Ok(*goal);
        }
        let from = self.start_cell(start)?;
        let reached = self.reachable(from);
        let w = self.grid.width as usize;
        let at = |c: Cell| c.y as usize * w + c.x as usize;
        if reached[at(own)] {
            return Ok(*goal);
        }
        let r = self.resolution();
        let span = (tolerance / r).ceil().min(u16::MAX as f64) as i64 + 1;
        let (gx, gy) = (goal.position.x, goal.position.y);
        let mut best: Option<(f64, Cell)> = None;
        for y in
            (own.y as i64 - span).max(0)..=(own.y as i64 + span).min(self.grid.height as i64 - 1)
        {
            for x in (own.x as i64 - span).max(0)..=(own.x as i64 + span).min(w as i64 - 1) {
                let c = Cell::new(x as u16, y as u16);
                if !reached[at(c)] {
                    continue;
                }
                let p = self.pose_of(c).position;
                let d = (p.x - gx).hypot(p.y - gy);
                // Rows then columns ascend, so the first at a distance wins a tie.
                if d <= tolerance && best.is_none_or(|(b, _)| d < b) {
                    best = Some((d, c));
                }
            }
        }
        match best {
            Some((_, c)) => Ok(Pose {
                position: self.pose_of(c).position,
                orientation: goal.orientation,
            }),
            None if self.grid.is_blocked(own) => Err(PlanError::GoalOccupied(own)),
            None => Err(PlanError::NoPath(from, own)),
        }
    }

    /// The cells a path from `from` can reach under the map's corner rule (row-major):
    /// 8-connected where corners may be cut, 4-connected where not (a diagonal step is
    /// then allowed only beside two free cells, which connect the same two cells).
    fn reachable(&self, from: Cell) -> Vec<bool> {
        let (w, h) = (self.grid.width as i64, self.grid.height as i64);
        let steps: &[(i64, i64)] = match self.corners {
            Corners::Cut => &[
                (0, -1),
                (1, -1),
                (1, 0),
                (1, 1),
                (0, 1),
                (-1, 1),
                (-1, 0),
                (-1, -1),
            ],
            Corners::Avoid => &[(0, -1), (1, 0), (0, 1), (-1, 0)],
        };
        let mut seen = vec![false; self.grid.blocked.len()];
        let mut todo = vec![(from.x as i64, from.y as i64)];
        seen[(from.y as i64 * w + from.x as i64) as usize] = true;
        while let Some((x, y)) = todo.pop() {
            for (dx, dy) in steps {
                let (nx, ny) = (x + dx, y + dy);
                if nx < 0 || ny < 0 || nx >= w || ny >= h {
                    continue;
                }
                let i = (ny * w + nx) as usize;
                if !seen[i] && !self.grid.blocked[i] {
                    seen[i] = true;
                    todo.push((nx, ny));
                }
            }
        }
        seen
    }

    /// The cell of a goal pose, if a plan can end there.
    fn goal_cell(&self, goal: &Pose) -> Result<Cell, PlanError> {
        let to = self
            .cell_of(goal)
            .ok_or(PlanError::GoalOutside(goal.position.x, goal.position.y))?;
        if self.grid.is_blocked(to) {
            return Err(PlanError::GoalOccupied(to));
        }
        Ok(to)
    }

    fn settled(&self, kind: PlannerKind, goal: Cell, field: GoalField, stamp: Time) -> SettledGoal {
        let header = Header {
            stamp,
            frame_id: self.header.frame_id.clone(),
        };
        SettledGoal {
            goal,
            kind,
            landscape: self.costmap(&field, header),
            field,
        }
    }

    /// The path from `start` up `settled`'s field (settled on this map) to its goal,
    /// which `goal` gives the final orientation; `stamp` goes into the headers.
    /// Milliseconds where [`Self::settle`] takes seconds: the field depends on the map
    /// and the goal only, so every start shares it.
    pub fn follow(
        &self,
        settled: &SettledGoal,
        start: &Pose,
        goal: &Pose,
        stamp: Time,
    ) -> Result<MapPlan, PlanError> {
        let (from, to) = (self.start_cell(start)?, settled.goal);
        let field = &settled.field;
        if field.pull(from).is_none() {
            return Err(PlanError::NoPath(from, to));
        }
        let mut plan = field.follow(from, to, self.grid.blocked.len());
        if !plan.reached {
            return Err(PlanError::NoPath(from, to));
        }
        if self.shortcut {
            plan = tighten(&plan, &self.grid, self.corners);
        }
        let header = Header {
            stamp,
            frame_id: self.header.frame_id.clone(),
        };
        let mut poses: Vec<PoseStamped> = plan
            .path
            .iter()
            .map(|&c| PoseStamped {
                header: header.clone(),
                pose: self.pose_of(c),
            })
            .collect();
        if let Some(last) = poses.last_mut() {
            last.pose.orientation = goal.orientation;
        }
        Ok(MapPlan {
            path: Path { header, poses },
            cells: plan.path,
            length: plan.length * self.resolution(),
        })
    }

    /// Plans from `start` to `goal` with `kind`'s field: [`Self::settle`], then
    /// [`Self::follow`]. `stamp` goes into the headers.
    pub fn plan(
        &self,
        kind: PlannerKind,
        params: &ShuntingParams,
        start: &Pose,
        goal: &Pose,
        stamp: Time,
    ) -> Result<(SettledGoal, MapPlan), PlanError> {
        self.start_cell(start)?;
        let settled = self.settle(kind, params, goal, stamp)?;
        let plan = self.follow(&settled, start, goal, stamp)?;
        Ok((settled, plan))
    }

    /// The field as a costmap on the map's geometry (see the `planner/map_landscape`
    /// topic): 0 to 99 from the strongest pull to the weakest, 100 on obstacles, -1
    /// where no pull reaches.
    fn costmap(&self, field: &GoalField, header: Header) -> OccupancyGrid {
        let (w, h) = (self.grid.width, self.grid.height);
        let pulls: Vec<Option<f64>> = (0..h)
            .flat_map(|y| (0..w).map(move |x| Cell::new(x, y)))
            .map(|c| field.pull(c))
            .collect();
        let (lo, hi) = pulls
            .iter()
            .flatten()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
                (lo.min(v), hi.max(v))
            });
        let span = if hi > lo { hi - lo } else { 1.0 };
        let data = pulls
            .iter()
            .zip(&self.grid.blocked)
            .map(|(pull, &blocked)| match (blocked, pull) {
                (true, _) => 100,
                (false, Some(v)) => (99.0 * (hi - v) / span).round() as i8,
                (false, None) => -1,
            })
            .collect();
        OccupancyGrid {
            header,
            info: self.info,
            data,
        }
    }
}

/// A plan on a map.
#[derive(Clone, Debug, PartialEq)]
pub struct MapPlan {
    /// The `nav_msgs/Path` in the map's frame: a pose per cell centre, start to goal.
    pub path: Path,
    /// The cells of the path, start first.
    pub cells: Vec<Cell>,
    /// In metres.
    pub length: f64,
}

/// A field settled towards one goal on one map, for plans from any start.
pub struct SettledGoal {
    /// The goal's cell.
    pub goal: Cell,
    /// The planner that settled it.
    pub kind: PlannerKind,
    field: GoalField,
    /// The field as the `planner/map_landscape` costmap.
    pub landscape: OccupancyGrid,
}

#[cfg(test)]
mod tests;
