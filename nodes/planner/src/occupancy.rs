//! Planning on a ROS map (`nav_msgs/OccupancyGrid`) between two poses, for the `map`,
//! `goal_pose` and `plan` topics and nav2's `ComputePathToPose` action. Pure: the
//! node hands it messages and publishes what it returns.
//!
//! Geometry: cell `(x, y)` is data index `y * width + x`; its centre in the map's frame
//! is the origin pose applied to `((x + 1/2) r, (y + 1/2) r)` (`r` the resolution, the
//! origin's yaw honoured). A pose is in the cell whose square holds it; poses are taken
//! to be in the map's frame (the suite has no TF).

use rc_core::Cell;
use rc_msgs::parameters::{Described, leaves};
use rc_msgs::standard::builtin_interfaces::Time;
use rc_msgs::standard::geometry_msgs::{Point, Pose, PoseStamped, Quaternion};
use rc_msgs::standard::map_msgs::OccupancyGridUpdate;
use rc_msgs::standard::nav_msgs::{MapMetaData, OccupancyGrid, Path};
use rc_msgs::standard::nav2_msgs::ComputePathToPoseResult as Codes;
use rc_msgs::standard::std_msgs::Header;
use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::corners::Corners;
use crate::movingai::GridMap;
use crate::params::{ParamError, ShuntingParams};
use crate::planner::PlannerKind;
use crate::route::GoalField;
use crate::shortcut::shortcut;

/// The largest map accepted, in cells (4096 x 4096; a cold settle of the log-space field
/// there peaks at 914 MB, about 54 bytes a cell, and takes minutes:
/// `examples/large_settle -- --once 4096`).
pub const MAX_CELLS: u64 = 1 << 24;

/// The planner node's `grid.*` parameters: how occupancy values become obstacles, and how
/// a map is planned on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct OccupancyRules {
    /// Cells at or above this occupancy (percent) are obstacles: nav2 map_server's
    /// default `occupied_thresh` of 0.65.
    pub occupied: i8,
    /// Whether unknown cells (-1) may be crossed (nav2's `allow_unknown`, default true).
    pub allow_unknown: bool,
    /// Whether a diagonal step may pass an obstacle's corner. False (the default), as
    /// for nav2's grid planners and the Moving AI benchmarks: a robot a cell wide cannot
    /// squeeze between two diagonal obstacles. The RC task keeps the animat's moves.
    pub cut_corners: bool,
    /// Threads for a cold settle of the shunting field, 0 for one per core: the field is
    /// the same to the bit for any number, so this only trades the settle's time against
    /// the other work on the machine.
    pub threads: u16,
    /// Whether each path is shortcut within line of sight ([`crate::shortcut`]): the
    /// field's route with its stair steps straightened. False (the default): the path
    /// is gradient ascent's own, the model's.
    pub shortcut: bool,
}

impl Default for OccupancyRules {
    fn default() -> Self {
        OccupancyRules {
            occupied: 65,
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
        } else {
            v >= self.occupied
        }
    }

    /// The threads a cold settle uses: `threads`, or one per core.
    pub fn settle_threads(&self) -> usize {
        match self.threads {
            0 => std::thread::available_parallelism().map_or(1, |n| n.get()),
            n => n as usize,
        }
    }

    pub fn corners(&self) -> Corners {
        if self.cut_corners {
            Corners::Cut
        } else {
            Corners::Avoid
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
                "allow_unknown",
                "Whether unknown map cells (-1) may be crossed.",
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
                "Whether each map path is straightened within line of sight, keeping its route past the obstacles (false: gradient ascent's own path).",
            ),
        ])
        .collect()
    }
}

/// Why a map message was refused.
#[derive(Debug, Error, PartialEq)]
pub enum MapError {
    #[error("the map is {width} x {height} cells: it must have at least one")]
    Empty { width: u32, height: u32 },
    #[error(
        "the map is {width} x {height} cells: at most 65535 a side and {MAX_CELLS} in all are planned"
    )]
    TooLarge { width: u32, height: u32 },
    #[error("the map has {len} values for {width} x {height} cells")]
    Length { len: usize, width: u32, height: u32 },
    #[error("the map's resolution {0} is not a positive number of metres")]
    Resolution(f32),
    #[error("the map's origin is not finite")]
    Origin,
    #[error("cell {index} holds {value}: occupancy is -1 (unknown) or 0 to 100")]
    Value { index: usize, value: i8 },
    #[error(
        "the update's {width} x {height} cells from ({x}, {y}) do not lie on the {map_width} x {map_height} map"
    )]
    UpdateOutside {
        x: i32,
        y: i32,
        width: u32,
        height: u32,
        map_width: u16,
        map_height: u16,
    },
    #[error("the update has {len} values for {width} x {height} cells")]
    UpdateLength { len: usize, width: u32, height: u32 },
}

/// Why no path was planned, with nav2's error code for each.
#[derive(Debug, Error, PartialEq)]
pub enum PlanError {
    #[error("the start pose ({0}, {1}) is outside the map")]
    StartOutside(f64, f64),
    #[error("the goal pose ({0}, {1}) is outside the map")]
    GoalOutside(f64, f64),
    #[error("the start cell {0} is an obstacle")]
    StartOccupied(Cell),
    #[error("the goal cell {0} is an obstacle")]
    GoalOccupied(Cell),
    #[error("no path from {0} to {1}")]
    NoPath(Cell, Cell),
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
    pub grid: GridMap,
    header: Header,
    info: MapMetaData,
    /// The origin's position and yaw.
    origin: (f64, f64, f64),
    corners: Corners,
    threads: usize,
    shortcut: bool,
}

fn yaw_of(q: &Quaternion) -> f64 {
    (2.0 * (q.w * q.z + q.x * q.y)).atan2(1.0 - 2.0 * (q.y * q.y + q.z * q.z))
}

impl MapFrame {
    pub fn from_msg(msg: &OccupancyGrid, rules: &OccupancyRules) -> Result<MapFrame, MapError> {
        let info = msg.info;
        let (width, height) = (info.width, info.height);
        if width == 0 || height == 0 {
            return Err(MapError::Empty { width, height });
        }
        if width > u16::MAX as u32
            || height > u16::MAX as u32
            || width as u64 * height as u64 > MAX_CELLS
        {
            return Err(MapError::TooLarge { width, height });
        }
        if msg.data.len() != width as usize * height as usize {
            return Err(MapError::Length {
                len: msg.data.len(),
                width,
                height,
            });
        }
        if !(info.resolution.is_finite() && info.resolution > 0.0) {
            return Err(MapError::Resolution(info.resolution));
        }
        let p = info.origin.position;
        let q = info.origin.orientation;
        if ![p.x, p.y, q.x, q.y, q.z, q.w].iter().all(|v| v.is_finite()) {
            return Err(MapError::Origin);
        }
        if let Some((index, &value)) = msg
            .data
            .iter()
            .enumerate()
            .find(|(_, v)| !(-1..=100).contains(*v))
        {
            return Err(MapError::Value { index, value });
        }
        let blocked = msg.data.iter().map(|&v| rules.blocks(v)).collect();
        Ok(MapFrame {
            grid: GridMap {
                width: width as u16,
                height: height as u16,
                blocked,
            },
            header: msg.header.clone(),
            info,
            origin: (p.x, p.y, yaw_of(&q)),
            corners: rules.corners(),
            threads: rules.settle_threads(),
            shortcut: rules.shortcut,
        })
    }

    /// This map with the rectangle of `update` (nav2's costmap updates) written over it,
    /// its values read by `rules` as the map's were. An update that does not lie on the
    /// map, or whose values are not one per cell or out of range, is refused.
    pub fn with_update(
        &self,
        update: &OccupancyGridUpdate,
        rules: &OccupancyRules,
    ) -> Result<MapFrame, MapError> {
        let (mw, mh) = (self.grid.width, self.grid.height);
        let outside = MapError::UpdateOutside {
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
            return Err(MapError::UpdateLength {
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
            return Err(MapError::Value { index, value });
        }
        let mut next = self.clone();
        let (x0, y0) = (update.x as usize, update.y as usize);
        for (row, values) in update.data.chunks(w.max(1)).enumerate().take(h) {
            let start = (y0 + row) * mw as usize + x0;
            for (cell, &v) in next.grid.blocked[start..start + w].iter_mut().zip(values) {
                *cell = rules.blocks(v);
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
        let field = GoalField::settle(kind, &self.grid, to, params, self.corners, self.threads)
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
            .resettle(&self.grid, to, params, self.corners)?;
        Some(
            field
                .map_err(PlanError::Params)
                .map(|field| self.settled(previous.kind, to, field, stamp)),
        )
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
            plan = shortcut(&plan, &self.grid, self.corners);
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
    pub path: Path,
    /// The cells of the path, start first.
    pub cells: Vec<Cell>,
    /// In metres.
    pub length: f64,
}

/// A field settled towards one goal on one map, for plans from any start.
pub struct SettledGoal {
    pub goal: Cell,
    pub kind: PlannerKind,
    field: GoalField,
    /// The field as the `planner/map_landscape` costmap.
    pub landscape: OccupancyGrid,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::route::Plan;

    /// A 6 x 4 map at 0.5 m with its origin at (10, 20): a wall at x = 2 except y = 3.
    fn map() -> OccupancyGrid {
        let mut data = vec![0i8; 24];
        for y in 0..3 {
            data[y * 6 + 2] = 100;
        }
        data[5] = -1;
        OccupancyGrid {
            header: Header {
                frame_id: "map".into(),
                ..Default::default()
            },
            info: MapMetaData {
                resolution: 0.5,
                width: 6,
                height: 4,
                origin: Pose {
                    position: Point {
                        x: 10.0,
                        y: 20.0,
                        z: 0.0,
                    },
                    ..Default::default()
                },
                ..Default::default()
            },
            data,
        }
    }

    /// `grid` as a map message on `map()`'s geometry, blocked cells 100 and free ones 0.
    fn map_of(grid: &GridMap) -> OccupancyGrid {
        OccupancyGrid {
            header: map().header,
            info: MapMetaData {
                width: grid.width as u32,
                height: grid.height as u32,
                ..map().info
            },
            data: grid
                .blocked
                .iter()
                .map(|&b| if b { 100 } else { 0 })
                .collect(),
        }
    }

    fn at(x: f64, y: f64) -> Pose {
        Pose {
            position: Point { x, y, z: 0.0 },
            ..Default::default()
        }
    }

    #[test]
    fn poses_and_cells_agree_with_and_without_yaw() {
        let m = MapFrame::from_msg(&map(), &OccupancyRules::default()).unwrap();
        assert_eq!(m.cell_of(&at(10.1, 20.1)), Some(Cell::new(0, 0)));
        assert_eq!(m.cell_of(&at(12.9, 21.9)), Some(Cell::new(5, 3)));
        assert_eq!(m.cell_of(&at(13.0, 20.0)), None);
        assert_eq!(m.cell_of(&at(9.99, 20.0)), None);
        assert_eq!(
            m.pose_of(Cell::new(1, 2)).position,
            Point {
                x: 10.75,
                y: 21.25,
                z: 0.0
            }
        );
        // The same map turned a quarter left about its origin.
        let mut turned = map();
        let h = std::f64::consts::FRAC_1_SQRT_2;
        turned.info.origin.orientation = Quaternion {
            x: 0.0,
            y: 0.0,
            z: h,
            w: h,
        };
        let t = MapFrame::from_msg(&turned, &OccupancyRules::default()).unwrap();
        let p = t.pose_of(Cell::new(1, 2)).position;
        assert!(
            (p.x - 8.75).abs() < 1e-12 && (p.y - 20.75).abs() < 1e-12,
            "{p:?}"
        );
        assert_eq!(t.cell_of(&at(p.x, p.y)), Some(Cell::new(1, 2)));
    }

    #[test]
    fn a_kept_field_plans_from_every_start_as_a_cold_settle_does() {
        use rand::SeedableRng;
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        let grid = GridMap::random(48, 40, 0.15, &mut rng);
        let msg = map_of(&grid);
        let m = MapFrame::from_msg(&msg, &OccupancyRules::default()).unwrap();
        let p = ShuntingParams::default();
        let free: Vec<Cell> = (0..40)
            .flat_map(|y| (0..48).map(move |x| Cell::new(x, y)))
            .filter(|&c| !grid.is_blocked(c))
            .collect();
        let goal = m.pose_of(free[free.len() / 2]);
        for kind in [PlannerKind::Shunting, PlannerKind::Wavefront] {
            let kept = m.settle(kind, &p, &goal, Time::default()).unwrap();
            let mut planned = 0;
            for &c in free.iter().step_by(7) {
                let start = m.pose_of(c);
                let cold = m.plan(kind, &p, &start, &goal, Time::default());
                let again = m.follow(&kept, &start, &goal, Time::default());
                match (cold, again) {
                    (Ok((settled, cold)), Ok(again)) => {
                        assert_eq!(again, cold, "{kind:?} from {c}");
                        assert_eq!(settled.landscape, kept.landscape);
                        planned += 1;
                    }
                    (Err(cold), Err(again)) => assert_eq!(again, cold, "{kind:?} from {c}"),
                    (cold, again) => panic!(
                        "{kind:?} from {c}: cold {:?}, kept {:?}",
                        cold.map(|(_, p)| p.length),
                        again.map(|p| p.length)
                    ),
                }
            }
            assert!(planned > 100, "{kind:?}: {planned} plans");
        }
    }

    #[test]
    fn after_a_map_change_the_warm_field_plans_as_a_cold_one() {
        use rand::SeedableRng;
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(6);
        let grid = GridMap::random(48, 40, 0.1, &mut rng);
        let msg = |blocked: &[bool]| OccupancyGrid {
            header: map().header,
            info: MapMetaData {
                width: 48,
                height: 40,
                ..map().info
            },
            data: blocked.iter().map(|&b| if b { 100 } else { 0 }).collect(),
        };
        let rules = OccupancyRules::default();
        let p = ShuntingParams::default();
        let mut blocked = grid.blocked.clone();
        blocked[3 * 48 + 3] = false;
        let before = MapFrame::from_msg(&msg(&blocked), &rules).unwrap();
        let goal = before.pose_of(Cell::new(3, 3));
        let kept = before
            .settle(PlannerKind::Shunting, &p, &goal, Time::default())
            .unwrap();
        // A 5 x 5 obstacle appears in the middle.
        for y in 18..23 {
            for x in 22..27 {
                blocked[y * 48 + x] = true;
            }
        }
        let after = MapFrame::from_msg(&msg(&blocked), &rules).unwrap();
        let warm = after
            .resettle(&kept, &p, &goal, Time::default())
            .unwrap()
            .unwrap();
        let cold = after
            .settle(PlannerKind::Shunting, &p, &goal, Time::default())
            .unwrap();
        assert_eq!(warm.landscape.info, cold.landscape.info);
        let mut planned = 0;
        for y in (0..40).step_by(3) {
            for x in (0..48).step_by(3) {
                let start = after.pose_of(Cell::new(x, y));
                let (a, b) = (
                    after.follow(&warm, &start, &goal, Time::default()),
                    after.follow(&cold, &start, &goal, Time::default()),
                );
                assert_eq!(a, b, "from ({x}, {y})");
                planned += usize::from(a.is_ok());
            }
        }
        assert!(planned > 150, "{planned}");
        // Not for another goal, nor for the wavefront.
        let other = after.pose_of(Cell::new(40, 30));
        assert!(after.resettle(&kept, &p, &other, Time::default()).is_none());
        let wave = before
            .settle(PlannerKind::Wavefront, &p, &goal, Time::default())
            .unwrap();
        assert!(after.resettle(&wave, &p, &goal, Time::default()).is_none());
    }

    #[test]
    fn an_update_writes_its_rectangle_and_a_bad_one_is_refused() {
        let rules = OccupancyRules::default();
        let m = MapFrame::from_msg(&map(), &rules).unwrap();
        let update = |x, y, width, height, data: Vec<i8>| OccupancyGridUpdate {
            header: map().header,
            x,
            y,
            width,
            height,
            data,
        };
        // Close the gap at (2, 3) and open (2, 0): a 1 x 4 column at x = 2.
        let u = m
            .with_update(&update(2, 0, 1, 4, vec![0, 100, 100, 100]), &rules)
            .unwrap();
        let column: Vec<bool> = (0..4).map(|y| u.grid.is_blocked(Cell::new(2, y))).collect();
        assert_eq!(column, [false, true, true, true]);
        // Nothing else changed.
        let others = |f: &MapFrame| -> Vec<bool> {
            (0..24)
                .filter(|i| i % 6 != 2)
                .map(|i| f.grid.blocked[i])
                .collect()
        };
        assert_eq!(others(&u), others(&m));
        // A 2 x 2 rectangle in the corner, row-major.
        let u = m
            .with_update(&update(4, 2, 2, 2, vec![100, 0, 0, 100]), &rules)
            .unwrap();
        let corner: Vec<bool> = [(4, 2), (5, 2), (4, 3), (5, 3)]
            .iter()
            .map(|&(x, y)| u.grid.is_blocked(Cell::new(x, y)))
            .collect();
        assert_eq!(corner, [true, false, false, true]);
        assert_eq!(
            m.with_update(&update(5, 0, 2, 1, vec![0, 0]), &rules)
                .unwrap_err()
                .to_string(),
            "the update's 2 x 1 cells from (5, 0) do not lie on the 6 x 4 map"
        );
        assert!(matches!(
            m.with_update(&update(-1, 0, 1, 1, vec![0]), &rules),
            Err(MapError::UpdateOutside { .. })
        ));
        assert_eq!(
            m.with_update(&update(0, 0, 2, 2, vec![0, 0, 0]), &rules),
            Err(MapError::UpdateLength {
                len: 3,
                width: 2,
                height: 2
            })
        );
        assert_eq!(
            m.with_update(&update(0, 0, 1, 1, vec![-2]), &rules),
            Err(MapError::Value {
                index: 0,
                value: -2
            })
        );
    }

    #[test]
    fn bad_maps_are_refused_with_the_reason() {
        let rules = OccupancyRules::default();
        let mut m = map();
        m.data.pop();
        assert_eq!(
            MapFrame::from_msg(&m, &rules).unwrap_err().to_string(),
            "the map has 23 values for 6 x 4 cells"
        );
        let mut m = map();
        m.data[3] = 101;
        assert_eq!(
            MapFrame::from_msg(&m, &rules),
            Err(MapError::Value {
                index: 3,
                value: 101
            })
        );
        let mut m = map();
        m.info.resolution = f32::NAN;
        assert!(matches!(
            MapFrame::from_msg(&m, &rules),
            Err(MapError::Resolution(_))
        ));
        let mut m = map();
        m.info.width = 70_000;
        assert!(matches!(
            MapFrame::from_msg(&m, &rules),
            Err(MapError::TooLarge { .. })
        ));
        let mut m = map();
        m.info.origin.position.x = f64::INFINITY;
        assert_eq!(MapFrame::from_msg(&m, &rules), Err(MapError::Origin));
    }

    #[test]
    fn with_grid_shortcut_each_path_is_the_field_path_straightened() {
        use rand::SeedableRng;
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        let grid = GridMap::random(40, 40, 0.1, &mut rng);
        let msg = map_of(&grid);
        let rules = OccupancyRules::default();
        let plain = MapFrame::from_msg(&msg, &rules).unwrap();
        let straight = MapFrame::from_msg(
            &msg,
            &OccupancyRules {
                shortcut: true,
                ..rules
            },
        )
        .unwrap();
        let p = ShuntingParams::default();
        let free: Vec<Cell> = (0..40)
            .flat_map(|y| (0..40).map(move |x| Cell::new(x, y)))
            .filter(|&c| !grid.is_blocked(c))
            .collect();
        let goal = plain.pose_of(free[free.len() - 1]);
        let settled = plain
            .settle(PlannerKind::Shunting, &p, &goal, Time::default())
            .unwrap();
        let mut shorter = 0;
        for &c in free.iter().step_by(37) {
            let start = plain.pose_of(c);
            let (Ok(a), Ok(b)) = (
                plain.follow(&settled, &start, &goal, Time::default()),
                straight.follow(&settled, &start, &goal, Time::default()),
            ) else {
                continue;
            };
            let field_plan = Plan {
                path: a.cells.clone(),
                reached: true,
                length: a.length / plain.resolution(),
            };
            let want = shortcut(&field_plan, &grid, Corners::Avoid);
            assert_eq!(b.cells, want.path, "from {c}");
            assert!((b.length - want.length * plain.resolution()).abs() < 1e-9);
            assert_eq!(b.path.poses.len(), b.cells.len());
            shorter += usize::from(b.length < a.length - 1e-9);
        }
        assert!(shorter > 0, "no path was shortened");
    }

    #[test]
    fn both_planners_go_round_the_wall_and_report_nav2_codes() {
        let rules = OccupancyRules::default();
        let m = MapFrame::from_msg(&map(), &rules).unwrap();
        let p = ShuntingParams::default();
        let (start, goal) = (at(10.25, 20.25), at(12.75, 20.25));
        for kind in [PlannerKind::Shunting, PlannerKind::Wavefront] {
            let (settled, plan) = m.plan(kind, &p, &start, &goal, Time::default()).unwrap();
            let cells: Vec<(u16, u16)> = plan.cells.iter().map(|c| (c.x, c.y)).collect();
            // Up the left side, through the gap at y = 3, down to the goal.
            assert_eq!(cells.first(), Some(&(0, 0)), "{kind:?}");
            assert_eq!(cells.last(), Some(&(5, 0)), "{kind:?}");
            assert!(cells.contains(&(2, 3)), "{kind:?}: {cells:?}");
            assert_eq!(plan.path.poses.len(), cells.len());
            assert_eq!(plan.path.header.frame_id, "map");
            // Cell (2, 0) is a wall: 100; the goal pulls hardest: 0.
            assert_eq!(settled.landscape.data[2], 100);
            assert_eq!(settled.landscape.data[5], 0);
            assert_eq!(settled.landscape.info, map().info);
        }
        let w = PlannerKind::Wavefront;
        let err = |s: Pose, g: Pose| {
            m.plan(w, &p, &s, &g, Time::default())
                .err()
                .expect("refused")
        };
        assert_eq!(err(at(0.0, 0.0), goal).code(), Codes::START_OUTSIDE_MAP);
        assert_eq!(err(start, at(99.0, 20.0)).code(), Codes::GOAL_OUTSIDE_MAP);
        assert_eq!(err(at(11.25, 20.25), goal).code(), Codes::START_OCCUPIED);
        assert_eq!(err(start, at(11.25, 20.75)).code(), Codes::GOAL_OCCUPIED);
        // Unknown cells are crossed unless told otherwise; closing the gap leaves no path.
        let mut closed = map();
        closed.data[3 * 6 + 2] = 100;
        let c = MapFrame::from_msg(&closed, &rules).unwrap();
        let e = c
            .plan(w, &p, &start, &goal, Time::default())
            .err()
            .expect("no path");
        assert_eq!(e.code(), Codes::NO_VALID_PATH);
        assert_eq!(e.to_string(), "no path from (0, 0) to (5, 0)");
        let strict = OccupancyRules {
            allow_unknown: false,
            ..rules
        };
        let s = MapFrame::from_msg(&map(), &strict).unwrap();
        assert_eq!(
            s.plan(w, &p, &start, &goal, Time::default())
                .err()
                .expect("refused")
                .code(),
            Codes::GOAL_OCCUPIED
        );
    }
}
