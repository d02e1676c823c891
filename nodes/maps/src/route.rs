//! Planning on a general grid (a Moving AI map, an occupancy grid): from a start to a
//! goal, by the shunting field or by a wavefront, as a path of cells.

use rc_lattice::{Cell, NEIGHBOURS};

use crate::movingai::GridMap;
use rc_shunting::{
    Corners, LogField, ParamError, PlannerKind, ShuntingParams, costed_distances_from,
};

/// A planned path.
#[derive(Clone, Debug, PartialEq)]
pub struct Plan {
    /// Start, then every cell moved to.
    pub path: Vec<Cell>,
    /// Whether the path ends on the goal (false: the step limit ran out, or ascent
    /// stayed).
    pub reached: bool,
    /// Orthogonal steps 1, diagonal sqrt 2.
    pub length: f64,
}

pub(crate) fn step_length(a: Cell, b: Cell) -> f64 {
    if a.x != b.x && a.y != b.y {
        std::f64::consts::SQRT_2
    } else if a == b {
        0.0
    } else {
        1.0
    }
}

/// Follows `next` from `start` until `goal`, a stay, or `limit` moves.
fn follow(start: Cell, goal: Cell, limit: usize, mut next: impl FnMut(Cell) -> Cell) -> Plan {
    let mut path = vec![start];
    let mut length = 0.0;
    let mut at = start;
    while at != goal && path.len() <= limit {
        let n = next(at);
        if n == at {
            break;
        }
        length += step_length(at, n);
        path.push(n);
        at = n;
    }
    Plan {
        reached: at == goal,
        path,
        length,
    }
}

/// A planner's field towards one goal on a general grid, settled once for any number of
/// starts.
pub enum GoalField {
    /// Eq. 1's steady state in log space, climbed by gradient ascent.
    Shunting {
        /// The settled field.
        field: LogField,
        /// Its settings (ascent's rules among them).
        params: ShuntingParams,
    },
    /// Exact path lengths to the goal, descended.
    Wavefront {
        /// Columns.
        width: u16,
        /// Rows.
        height: u16,
        /// Row-major, `true` where blocked.
        blocked: Vec<bool>,
        /// Path length from each cell to the goal (infinite where unreachable).
        dist: Vec<f64>,
        /// The steps the corner rule removed ([`rc_shunting::removed_steps`]).
        removed: Option<Vec<u8>>,
        /// Each cell's cost ([`GoalField::settle_costed`]; empty for none).
        costs: Vec<f64>,
    },
}

/// Each cell's attenuation of the shunting field for its cost: `cost` times the
/// log-decay of one orthogonal step of a single path (`ln A - ln w`, 2.30 at the
/// defaults), so that on the path that pulls hardest a cell of cost `c` weakens the pull
/// as `1 + c` free cells do, as NavFn weighs a cell. (Across open floor the field falls
/// only about half as fast a cell, since the other paths add to it, so on such floor
/// it keeps off costly cells more than the wavefront does: decision record 0011.)
pub fn attenuation(costs: &[f64], params: &ShuntingParams) -> Vec<f64> {
    let step = params.a.ln() - params.weights().0.ln();
    costs.iter().map(|&c| c * step).collect()
}

impl GoalField {
    /// Settles `kind`'s field on `map` with `goal` the only target and blocked cells
    /// obstacles, diagonal steps under `corners`, the shunting field's sweeps on
    /// `threads` threads (the same field for any number).
    pub fn settle(
        kind: PlannerKind,
        map: &GridMap,
        goal: Cell,
        params: &ShuntingParams,
        corners: Corners,
        threads: usize,
    ) -> Result<GoalField, ParamError> {
        Self::settle_costed(kind, map, &[], goal, params, corners, threads)
    }

    /// [`Self::settle`] where crossing cell `i` costs `1 + costs[i]` times what a free
    /// cell costs (a costmap's inflation; empty: all free, the same field to the bit):
    /// the wavefront's distances are those path costs, and the shunting field is
    /// attenuated by them ([`attenuation`]).
    #[allow(clippy::too_many_arguments)] // the map, its costs, the goal and the rules
    pub fn settle_costed(
        kind: PlannerKind,
        map: &GridMap,
        costs: &[f64],
        goal: Cell,
        params: &ShuntingParams,
        corners: Corners,
        threads: usize,
    ) -> Result<GoalField, ParamError> {
        let w = map.width as usize;
        Ok(match kind {
            PlannerKind::Shunting => {
                let signs = map.goal_signs(goal);
                let (field, _) = LogField::settle_costed(
                    params,
                    map.width,
                    map.height,
                    &signs,
                    &attenuation(costs, params),
                    corners,
                    threads,
                )?;
                GoalField::Shunting {
                    field,
                    params: *params,
                }
            }
            PlannerKind::Wavefront => {
                params.validate()?;
                GoalField::Wavefront {
                    width: map.width,
                    height: map.height,
                    blocked: map.blocked.clone(),
                    dist: costed_distances_from(
                        map.width,
                        map.height,
                        &map.blocked,
                        costs,
                        corners,
                        [goal],
                    ),
                    costs: costs.to_vec(),
                    removed: rc_shunting::removed_steps(corners, w, map.height as usize, |i| {
                        map.blocked[i]
                    }),
                }
            }
        })
    }

    /// The field towards the same `goal` on a changed `map` (and `costs`, as in
    /// [`Self::settle_costed`]) of the same size, settled from this one
    /// ([`LogField::resettle`]); `None` where there is no warm form (the wavefront's
    /// distance map is one Dijkstra) or the size differs.
    pub fn resettle(
        &self,
        map: &GridMap,
        costs: &[f64],
        goal: Cell,
        params: &ShuntingParams,
        corners: Corners,
    ) -> Option<Result<GoalField, ParamError>> {
        let GoalField::Shunting { field, .. } = self else {
            return None;
        };
        let resettled = field.resettle(
            params,
            &map.goal_signs(goal),
            &attenuation(costs, params),
            corners,
        )?;
        Some(resettled.map(|(field, _)| GoalField::Shunting {
            field,
            params: *params,
        }))
    }

    /// How strongly `cell` is drawn to the goal, in an order that gradient ascent
    /// climbs (the log-activity, or minus the path length); `None` where the goal's
    /// pull does not reach.
    pub fn pull(&self, cell: Cell) -> Option<f64> {
        match self {
            GoalField::Shunting { field, .. } => match field.get(cell) {
                rc_shunting::Activity::Positive { log } => Some(log),
                _ => None,
            },
            GoalField::Wavefront { width, dist, .. } => {
                let d = dist[cell.y as usize * *width as usize + cell.x as usize];
                d.is_finite().then_some(-d)
            }
        }
    }

    /// The next cell from `at`.
    pub fn next_cell(&self, at: Cell) -> Cell {
        match self {
            GoalField::Shunting { field, params } => field.next_cell(at, params),
            GoalField::Wavefront {
                width,
                height,
                blocked,
                dist,
                removed,
                costs,
            } => {
                let w = *width as usize;
                let here = at.y as usize * w + at.x as usize;
                let leave = 1.0 + costs.get(here).copied().unwrap_or(0.0);
                // The neighbour nearest the goal; ties to the first clockwise from north.
                let mut best = (at, f64::INFINITY);
                for (k, &(dx, dy)) in NEIGHBOURS.iter().enumerate() {
                    let (x, y) = (at.x as i32 + dx as i32, at.y as i32 + dy as i32);
                    if x < 0
                        || y < 0
                        || x >= *width as i32
                        || y >= *height as i32
                        || !rc_shunting::allowed(removed.as_deref(), here, k)
                    {
                        continue;
                    }
                    let c = Cell::new(x as u16, y as u16);
                    let i = y as usize * w + x as usize;
                    let d = dist[i] + step_length(at, c) * leave;
                    if d < best.1 - 1e-9 && !blocked[i] {
                        best = (c, d);
                    }
                }
                // On a shortest path the best neighbour accounts for all of the distance.
                if best.1 <= dist[here] + 1e-9 {
                    best.0
                } else {
                    at
                }
            }
        }
    }

    /// Gradient ascent from `start` until `goal`, a stay, or `limit` moves.
    pub fn follow(&self, start: Cell, goal: Cell, limit: usize) -> Plan {
        follow(start, goal, limit, |at| self.next_cell(at))
    }
}

/// Eq. 1's signs on `map` towards `goal`: the goal the only target, blocked cells
/// obstacles.
/// Plans from `start` to `goal` on `map` under `corners`, at most `limit` moves.
pub fn plan(
    kind: PlannerKind,
    map: &GridMap,
    (start, goal): (Cell, Cell),
    params: &ShuntingParams,
    corners: Corners,
    limit: usize,
) -> Result<Plan, ParamError> {
    Ok(GoalField::settle(kind, map, goal, params, corners, 1)?.follow(start, goal, limit))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::movingai::generate_scenarios;
    use rand::SeedableRng;

    /// A moving obstacle as in the paper's Fig. 5, on a corridor map: a wall 10 cells
    /// long slides down across the corridor, a cell a step, while a robot follows the
    /// plan, replanning after every step on the field re-settled warm from the last
    /// one. Each move is the one a cold settle of that step's map gives, the robot never
    /// stands on an obstacle, and it reaches the goal.
    #[test]
    fn a_robot_follows_warm_replans_past_a_sliding_wall() {
        let (w, h) = (48u16, 20u16);
        let p = ShuntingParams::default();
        let goal = Cell::new(44, 10);
        let map_at = |step: u16, robot: Cell| {
            let mut map = GridMap {
                width: w,
                height: h,
                blocked: vec![false; w as usize * h as usize],
            };
            // The wall: x = 24, from row `step - 10` to `step`, sliding down and wrapping.
            for k in 0..10 {
                let y = (step + k) % (h + 10);
                let c = Cell::new(24, y.saturating_sub(10));
                if y >= 10 && c != robot {
                    map.blocked[c.y as usize * w as usize + c.x as usize] = true;
                }
            }
            map
        };
        for corners in [Corners::Cut, Corners::Avoid] {
            let mut robot = Cell::new(3, 10);
            let mut map = map_at(0, robot);
            let mut field =
                GoalField::settle(PlannerKind::Shunting, &map, goal, &p, corners, 1).unwrap();
            let mut step = 0;
            let mut rows = Vec::new();
            let mut blocked_ahead = 0;
            while robot != goal {
                rows.push(robot.y);
                if robot.x < 24 && map.is_blocked(Cell::new(24, robot.y)) {
                    blocked_ahead += 1;
                }
                assert!(
                    step < 200,
                    "{corners:?}: still at {robot} after {step} steps"
                );
                let next = field.next_cell(robot);
                let cold = GoalField::settle(PlannerKind::Shunting, &map, goal, &p, corners, 1)
                    .unwrap()
                    .next_cell(robot);
                assert_eq!(next, cold, "{corners:?}, step {step}, at {robot}");
                assert!(
                    !map.is_blocked(next),
                    "{corners:?}: onto the wall at {next}"
                );
                robot = next;
                step += 1;
                map = map_at(step, robot);
                field = field
                    .resettle(&map, &[], goal, &p, corners)
                    .unwrap()
                    .unwrap();
            }
            // The wall was in the way: it stood in the robot's row ahead of it for a
            // while, and the robot went down round its lower end, by the bottom row, in
            // 46 steps where the straight run is 41.
            assert!(blocked_ahead >= 6, "{corners:?}: {blocked_ahead}");
            assert_eq!(
                (step, rows.iter().max()),
                (46, Some(&19)),
                "{corners:?}: {rows:?}"
            );
        }
    }

    #[test]
    fn both_planners_reach_the_goal_and_the_wavefront_is_optimal() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        let map = GridMap::random(40, 30, 0.2, &mut rng);
        let p = ShuntingParams::default();
        for corners in [Corners::Cut, Corners::Avoid] {
            for sc in generate_scenarios(&map, "r.map", corners, 10, &mut rng) {
                let ends = (sc.start, sc.goal);
                let wave = plan(PlannerKind::Wavefront, &map, ends, &p, corners, 10_000).unwrap();
                assert!(wave.reached);
                assert!(
                    (wave.length - sc.optimal).abs() < 1e-9,
                    "{corners:?}: {} vs {}",
                    wave.length,
                    sc.optimal
                );
                let field = plan(PlannerKind::Shunting, &map, ends, &p, corners, 10_000).unwrap();
                assert!(
                    field.reached,
                    "{corners:?}: {:?} to {:?}",
                    sc.start, sc.goal
                );
                assert!(field.length >= sc.optimal - 1e-9, "{corners:?}");
                assert!(field.path.iter().all(|&c| !map.is_blocked(c)));
                if corners == Corners::Avoid {
                    for path in [&wave.path, &field.path] {
                        for pair in path.windows(2) {
                            let (a, b) = (pair[0], pair[1]);
                            assert!(
                                !map.is_blocked(Cell::new(b.x, a.y))
                                    && !map.is_blocked(Cell::new(a.x, b.y)),
                                "{a} to {b} cuts a corner"
                            );
                        }
                    }
                }
            }
        }
    }
}
