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

/// Asserts that two fields settled on `map` for `goal` give the same plan from every
/// `step`-th cell each way; returns how many of those plans reached the goal.
fn same_plans(
    map: &MapFrame,
    (a, b): (&SettledGoal, &SettledGoal),
    goal: &Pose,
    step: usize,
) -> usize {
    let mut planned = 0;
    for y in (0..map.grid.height).step_by(step) {
        for x in (0..map.grid.width).step_by(step) {
            let start = map.pose_of(Cell::new(x, y));
            let (p, q) = (
                map.follow(a, &start, goal, Time::default()),
                map.follow(b, &start, goal, Time::default()),
            );
            assert_eq!(p, q, "from ({x}, {y})");
            planned += usize::from(p.is_ok());
        }
    }
    planned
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
    assert!(same_plans(&after, (&warm, &cold), &goal, 3) > 150);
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
        .with_update(&update(2, 0, 1, 4, vec![0, 100, 100, 100]))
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
        .with_update(&update(4, 2, 2, 2, vec![100, 0, 0, 100]))
        .unwrap();
    let corner: Vec<bool> = [(4, 2), (5, 2), (4, 3), (5, 3)]
        .iter()
        .map(|&(x, y)| u.grid.is_blocked(Cell::new(x, y)))
        .collect();
    assert_eq!(corner, [true, false, false, true]);
    assert_eq!(
        m.with_update(&update(5, 0, 2, 1, vec![0, 0]))
            .unwrap_err()
            .to_string(),
        "the update's 2 x 1 cells from (5, 0) do not lie on the 6 x 4 map"
    );
    assert!(matches!(
        m.with_update(&update(-1, 0, 1, 1, vec![0])),
        Err(OccupancyError::UpdateOutside { .. })
    ));
    assert_eq!(
        m.with_update(&update(0, 0, 2, 2, vec![0, 0, 0])),
        Err(OccupancyError::UpdateLength {
            len: 3,
            width: 2,
            height: 2
        })
    );
    assert_eq!(
        m.with_update(&update(0, 0, 1, 1, vec![-2])),
        Err(OccupancyError::Value {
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
        Err(OccupancyError::Value {
            index: 3,
            value: 101
        })
    );
    let mut m = map();
    m.info.resolution = f32::NAN;
    assert!(matches!(
        MapFrame::from_msg(&m, &rules),
        Err(OccupancyError::Resolution(_))
    ));
    let mut m = map();
    m.info.width = 70_000;
    assert!(matches!(
        MapFrame::from_msg(&m, &rules),
        Err(OccupancyError::TooLarge { .. })
    ));
    let mut m = map();
    m.info.origin.position.x = f64::INFINITY;
    assert_eq!(MapFrame::from_msg(&m, &rules), Err(OccupancyError::Origin));
}

#[test]
fn with_grid_shortcut_each_path_is_the_field_path_tightened() {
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
        let want = tighten(&field_plan, &grid, Corners::Avoid);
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
    // A plugin's allow_unknown reads the same map again.
    let m0 = MapFrame::from_msg(&map(), &rules).unwrap();
    assert_eq!(m0.with_unknown(false), s);
    assert_eq!(s.with_unknown(true), m0);
    assert!(!s.allows_unknown());
    assert_eq!(
        s.plan(w, &p, &start, &goal, Time::default())
            .err()
            .expect("refused")
            .code(),
        Codes::GOAL_OCCUPIED
    );
}

#[test]
fn a_goal_tolerance_ends_at_the_nearest_reachable_free_cell() {
    let rules = OccupancyRules::default();
    let m = MapFrame::from_msg(&map(), &rules).unwrap();
    let start = at(10.25, 20.25);
    let wall = at(11.25, 20.75); // cell (2, 1)
    let within = |m: &MapFrame, goal: Pose, t: f64| m.goal_within(&start, &goal, t);
    // No tolerance, or a goal that can be reached: the goal itself.
    assert_eq!(within(&m, wall, 0.0), Ok(wall));
    let free = at(12.1, 20.6);
    assert_eq!(within(&m, free, 0.5), Ok(free));
    // On the wall: (1, 1) and (3, 1) are both 0.5 m away; the lower column wins.
    assert_eq!(
        within(&m, wall, 0.5).unwrap().position,
        at(10.75, 20.75).position
    );
    assert_eq!(
        within(&m, wall, 0.4),
        Err(PlanError::GoalOccupied(Cell::new(2, 1)))
    );
    assert_eq!(
        within(&m, at(99.0, 20.0), 5.0),
        Err(PlanError::GoalOutside(99.0, 20.0))
    );
    // The gap closed: the right side cannot be reached; within 1.6 m of (4, 1)'s centre
    // the nearest cell on the left is (1, 1), 1.5 m away.
    let mut closed = map();
    closed.data[3 * 6 + 2] = 100;
    let c = MapFrame::from_msg(&closed, &rules).unwrap();
    let right = at(12.25, 20.75);
    assert_eq!(
        within(&c, right, 1.0),
        Err(PlanError::NoPath(Cell::new(0, 0), Cell::new(4, 1)))
    );
    let mut oriented = right;
    oriented.orientation.z = 1.0;
    oriented.orientation.w = 0.0;
    let got = within(&c, oriented, 1.6).unwrap();
    assert_eq!(got.position, at(10.75, 20.75).position);
    assert_eq!(got.orientation, oriented.orientation);
    // The plan there ends at the substitute, reached.
    let (_, plan) = c
        .plan(
            PlannerKind::Wavefront,
            &ShuntingParams::default(),
            &start,
            &got,
            Time::default(),
        )
        .unwrap();
    assert_eq!(plan.cells.last(), Some(&Cell::new(1, 1)));
}

/// A field of pillars at 5 cm, inflated as nav2's costmaps are, read as a costmap and
/// as a binary map with the same obstacles (lethal and inscribed cells): read as a
/// costmap, both planners' paths cross cheaper cells and keep farther from the pillars,
/// and the shunting field's mean cost is within 1.2x of the cost-aware wavefront's.
#[test]
fn on_a_costmap_paths_keep_off_the_walls() {
    use crate::inflation::{Inflation, inflate, path_clearance};
    use rand::SeedableRng;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(21);
    let grid = GridMap::random(160, 120, 0.004, &mut rng);
    let inflation = Inflation::default();
    let msg = OccupancyGrid {
        info: MapMetaData {
            resolution: 0.05,
            width: 160,
            height: 120,
            ..Default::default()
        },
        data: inflate(&grid, &inflation),
        ..Default::default()
    };
    let costed = MapFrame::from_msg(
        &msg,
        &OccupancyRules {
            costmap: true,
            ..OccupancyRules::default()
        },
    )
    .unwrap();
    let binary = MapFrame::from_msg(
        &msg,
        &OccupancyRules {
            occupied: 99,
            ..OccupancyRules::default()
        },
    )
    .unwrap();
    assert_eq!(costed.grid, binary.grid);
    // The free cell (cost 0) nearest (x, y).
    let free = |x: u16, y: u16| {
        let d = |c: &Cell| (c.x as i32 - x as i32).pow(2) + (c.y as i32 - y as i32).pow(2);
        let c = (0..120u16)
            .flat_map(|y| (0..160u16).map(move |x| Cell::new(x, y)))
            .filter(|c| msg.data[c.y as usize * 160 + c.x as usize] == 0)
            .min_by_key(d)
            .unwrap();
        costed.pose_of(c)
    };
    let p = ShuntingParams::default();
    let mut means = Vec::new();
    for (s, g) in [
        ((2, 2), (157, 117)),
        ((2, 117), (157, 2)),
        ((80, 2), (80, 117)),
    ] {
        let (start, goal) = (free(s.0, s.1), free(g.0, g.1));
        let measure = |m: &MapFrame, kind| {
            let (_, plan) = m.plan(kind, &p, &start, &goal, Time::default()).unwrap();
            path_clearance(&msg.data, 160, 0.05, 1.0, &plan.cells)
        };
        for kind in [PlannerKind::Wavefront, PlannerKind::Shunting] {
            let (near_c, mean_c) = measure(&costed, kind);
            let (near_b, mean_b) = measure(&binary, kind);
            assert!(
                near_c > inflation.inscribed_radius,
                "{kind:?} {s:?}: {near_c}"
            );
            assert!(near_c >= near_b, "{kind:?} {s:?}: {near_c} < {near_b}");
            assert!(
                mean_c < 0.5 * mean_b,
                "{kind:?} {s:?}: mean cost {mean_c:.2} read as a costmap, {mean_b:.2} as binary"
            );
            means.push(mean_c);
        }
    }
    for pair in means.chunks(2) {
        assert!(
            pair[1] <= 1.2 * pair[0],
            "shunting {} against the wavefront's {}",
            pair[1],
            pair[0]
        );
    }
}

/// On a costmap, an update (a pillar and its inflation appearing, as costmap_updates
/// sends it) changes the costs as well as the obstacles, and the warm re-settle from the
/// kept field plans as a cold settle of the updated costmap does.
#[test]
fn a_costmap_update_changes_the_costs_and_resettles_warm() {
    use crate::inflation::{Inflation, inflate};
    use rand::SeedableRng;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(22);
    let mut grid = GridMap::random(80, 60, 0.004, &mut rng);
    let msg = |grid: &GridMap| OccupancyGrid {
        info: MapMetaData {
            resolution: 0.05,
            width: 80,
            height: 60,
            ..Default::default()
        },
        data: inflate(grid, &Inflation::default()),
        ..Default::default()
    };
    let rules = OccupancyRules {
        costmap: true,
        ..OccupancyRules::default()
    };
    let p = ShuntingParams::default();
    let before = MapFrame::from_msg(&msg(&grid), &rules).unwrap();
    let goal = before.pose_of(Cell::new(76, 56));
    let kept = before
        .settle(PlannerKind::Shunting, &p, &goal, Time::default())
        .unwrap();
    grid.blocked[30 * 80 + 40] = true;
    let whole = msg(&grid);
    // The rectangle the new pillar's inflation covers, as an update.
    let (x0, y0, w, h) = (28usize, 18usize, 25usize, 25usize);
    let data = (y0..y0 + h)
        .flat_map(|y| (x0..x0 + w).map(move |x| (x, y)))
        .map(|(x, y)| whole.data[y * 80 + x])
        .collect();
    let update = OccupancyGridUpdate {
        header: whole.header.clone(),
        x: x0 as i32,
        y: y0 as i32,
        width: w as u32,
        height: h as u32,
        data,
    };
    let after = before.with_update(&update).unwrap();
    assert_eq!(after, MapFrame::from_msg(&whole, &rules).unwrap());
    let warm = after
        .resettle(&kept, &p, &goal, Time::default())
        .unwrap()
        .unwrap();
    let cold = after
        .settle(PlannerKind::Shunting, &p, &goal, Time::default())
        .unwrap();
    assert!(same_plans(&after, (&warm, &cold), &goal, 4) > 150);
}
