//! Shortcutting a planned path within line of sight: an optional step after gradient
//! ascent that keeps the field's route (which side of each obstacle it passes) and
//! straightens its stretches.
//!
//! Gradient ascent on the shunting field takes, at each cell, the most active
//! neighbour. The activity sums every path to the goal, so it is highest along broad
//! open ways and the climb drifts towards them, stair-stepping where a straight line
//! would do; the wavefront descends exact distances and needs none of this. The
//! shortcut replaces each stretch of the path by a straight grid line between its ends
//! (the octile-shortest 8-connected line, diagonal and straight steps spread evenly)
//! where every step of that line is free under the corner rule.
//!
//! [`route_optimum`] measures what the route itself costs: the shortest path that stays
//! near the planned one. A path's excess over the map's optimum splits into its route's
//! (the route optimum over the optimum) and its shape's (the path over the route
//! optimum); `planner bench` reports both.

use rc_lattice::Cell;

use crate::movingai::GridMap;
use crate::route::{Plan, step_length};
use rc_shunting::Corners;
use rc_shunting::octile_distances_from;

/// The cells after `a` of the straight grid line from `a` to `b`: one step along the
/// longer axis each, and along the shorter one where the rounded line moves, so its
/// length is the octile distance.
pub fn line(a: Cell, b: Cell) -> impl Iterator<Item = Cell> {
    let (dx, dy) = (b.x as i64 - a.x as i64, b.y as i64 - a.y as i64);
    let major = dx.abs().max(dy.abs());
    // Rounded to nearest, halves away from zero: the line is symmetric in its ends.
    let along = move |d: i64, t: i64| (2 * d * t + d.signum() * major) / (2 * major);
    (1..=major).map(move |t| {
        Cell::new(
            (a.x as i64 + along(dx, t)) as u16,
            (a.y as i64 + along(dy, t)) as u16,
        )
    })
}

/// Whether a robot may step from `a` to its neighbour `b`: `b` free and, for a diagonal
/// step under [`Corners::Avoid`], both cells beside it free.
fn may_step(map: &GridMap, corners: Corners, a: Cell, b: Cell) -> bool {
    if map.is_blocked(b) {
        return false;
    }
    let diagonal = a.x != b.x && a.y != b.y;
    !(diagonal
        && corners == Corners::Avoid
        && (map.is_blocked(Cell::new(b.x, a.y)) || map.is_blocked(Cell::new(a.x, b.y))))
}

/// Whether every step of the line from `a` to `b` may be taken.
fn clear(map: &GridMap, corners: Corners, a: Cell, b: Cell) -> bool {
    let mut at = a;
    line(a, b).all(|c| {
        let ok = may_step(map, corners, at, c);
        at = c;
        ok
    })
}

/// `plan` with its stretches straightened: from each kept cell, the line to the
/// farthest later cell of the path such that the lines to it and to every cell between
/// are clear, then on from there. Never longer (a stretch is replaced only by a line of
/// its ends' octile distance, which no 8-connected path between them undercuts), and
/// every step is one the corner rule allows. A plan that did not reach its goal is kept
/// as it is.
pub fn shortcut(plan: &Plan, map: &GridMap, corners: Corners) -> Plan {
    let path = &plan.path;
    if !plan.reached || path.len() < 3 {
        return plan.clone();
    }
    let mut out = vec![path[0]];
    let mut i = 0;
    while i + 1 < path.len() {
        let mut j = i + 1;
        while j + 1 < path.len() && clear(map, corners, path[i], path[j + 1]) {
            j += 1;
        }
        out.extend(line(path[i], path[j]));
        i = j;
    }
    let length = out.windows(2).map(|s| step_length(s[0], s[1])).sum();
    Plan {
        path: out,
        reached: true,
        length,
    }
}

/// The length of the shortest path from the first cell of `path` to its last through
/// free cells within `radius` (in both axes) of one of its cells, under `corners`; `None`
/// for an empty path.
pub fn route_optimum(map: &GridMap, path: &[Cell], radius: u16, corners: Corners) -> Option<f64> {
    let (&start, &end) = (path.first()?, path.last()?);
    let (w, h) = (map.width as usize, map.height as usize);
    let mut near = vec![false; w * h];
    for c in path {
        let (x0, y0) = (
            c.x.saturating_sub(radius) as usize,
            c.y.saturating_sub(radius) as usize,
        );
        let (x1, y1) = (
            (c.x as usize + radius as usize).min(w - 1),
            (c.y as usize + radius as usize).min(h - 1),
        );
        for y in y0..=y1 {
            near[y * w + x0..=y * w + x1].fill(true);
        }
    }
    let blocked: Vec<bool> = map
        .blocked
        .iter()
        .zip(&near)
        .map(|(&b, &n)| b || !n)
        .collect();
    let d = octile_distances_from(map.width, map.height, &blocked, corners, [end]);
    Some(d[start.y as usize * w + start.x as usize])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::movingai::generate_scenarios;
    use crate::route::plan;
    use rand::SeedableRng;
    use rc_shunting::PlannerKind;
    use rc_shunting::ShuntingParams;
    use std::f64::consts::SQRT_2;

    fn cells(v: &[(u16, u16)]) -> Vec<Cell> {
        v.iter().map(|&(x, y)| Cell::new(x, y)).collect()
    }

    #[test]
    fn a_line_spreads_its_diagonal_steps_evenly() {
        let from = Cell::new(2, 3);
        let l: Vec<Cell> = line(from, Cell::new(8, 6)).collect();
        assert_eq!(
            l,
            cells(&[(3, 4), (4, 4), (5, 5), (6, 5), (7, 6), (8, 6)]),
            "six steps east, three of them also south"
        );
        let back: Vec<Cell> = line(Cell::new(8, 6), from).collect();
        assert_eq!(
            back,
            cells(&[(7, 5), (6, 5), (5, 4), (4, 4), (3, 3), (2, 3)])
        );
        assert_eq!(line(from, from).count(), 0);
        assert_eq!(
            line(from, Cell::new(2, 0)).collect::<Vec<_>>(),
            cells(&[(2, 2), (2, 1), (2, 0)])
        );
    }

    fn plan_of(path: Vec<Cell>) -> Plan {
        Plan {
            length: path.windows(2).map(|s| step_length(s[0], s[1])).sum(),
            path,
            reached: true,
        }
    }

    #[test]
    fn stair_steps_become_a_line_and_corners_are_kept_off_under_the_rule() {
        let open = GridMap {
            width: 9,
            height: 5,
            blocked: vec![false; 45],
        };
        let zigzag = plan_of(cells(&[
            (0, 0),
            (1, 1),
            (2, 0),
            (3, 1),
            (4, 0),
            (5, 1),
            (6, 0),
        ]));
        let straight = shortcut(&zigzag, &open, Corners::Avoid);
        assert_eq!(
            straight.path,
            cells(&[(0, 0), (1, 0), (2, 0), (3, 0), (4, 0), (5, 0), (6, 0)])
        );
        assert_eq!(straight.length, 6.0);
        // An obstacle at (4, 1) and (4, 2), passed below. With corners cut, the line
        // from (2, 4) to the end clears it by stepping from (4, 3) to (5, 2), past the
        // obstacle's corner; under the rule that step is not allowed, and the path is
        // straightened on either side of it instead.
        let mut map = open.clone();
        for y in [1, 2] {
            map.blocked[y * 9 + 4] = true;
        }
        let round = plan_of(cells(&[(2, 4), (3, 3), (4, 3), (5, 3), (6, 2), (7, 1)]));
        assert_eq!(
            shortcut(&round, &map, Corners::Cut).path,
            cells(&[(2, 4), (3, 3), (4, 3), (5, 2), (6, 2), (7, 1)])
        );
        assert_eq!(
            shortcut(&round, &map, Corners::Avoid).path,
            cells(&[(2, 4), (3, 4), (4, 3), (5, 3), (6, 2), (7, 1)])
        );
        // Round the obstacle's lower side the best route is 6.24 (three diagonal steps
        // and two straight); within one cell of a path over its top, which may not
        // round the obstacle's corners diagonally, it is 8.83.
        let over = cells(&[
            (2, 4),
            (3, 3),
            (3, 2),
            (3, 1),
            (4, 0),
            (5, 1),
            (6, 1),
            (7, 1),
        ]);
        let best = |p: &[Cell]| route_optimum(&map, p, 1, Corners::Avoid).unwrap();
        assert!((best(&round.path) - (3.0 * SQRT_2 + 2.0)).abs() < 1e-12);
        assert!((best(&over) - (2.0 * SQRT_2 + 6.0)).abs() < 1e-12);
        assert_eq!(route_optimum(&map, &[], 1, Corners::Avoid), None);
        // Not reached: kept as it is.
        let lost = Plan {
            reached: false,
            ..zigzag.clone()
        };
        assert_eq!(shortcut(&lost, &open, Corners::Avoid), lost);
    }

    #[test]
    fn shortcut_paths_are_legal_never_longer_and_never_below_the_optimum() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(8);
        let p = ShuntingParams::default();
        let mut shortened = 0;
        for map in [
            GridMap::random(64, 64, 0.15, &mut rng),
            GridMap::rooms(64, 64, 8, &mut rng),
        ] {
            for corners in [Corners::Cut, Corners::Avoid] {
                for sc in generate_scenarios(&map, "m.map", corners, 8, &mut rng) {
                    let ends = (sc.start, sc.goal);
                    let field =
                        plan(PlannerKind::Shunting, &map, ends, &p, corners, 10_000).unwrap();
                    let s = shortcut(&field, &map, corners);
                    assert_eq!((s.path[0], *s.path.last().unwrap()), ends);
                    for pair in s.path.windows(2) {
                        let (a, b) = (pair[0], pair[1]);
                        assert!(a.x.abs_diff(b.x) <= 1 && a.y.abs_diff(b.y) <= 1 && a != b);
                        assert!(may_step(&map, corners, a, b), "{corners:?}: {a} to {b}");
                    }
                    assert!(s.length <= field.length + 1e-9);
                    let optimum = octile_distances_from(
                        map.width,
                        map.height,
                        &map.blocked,
                        corners,
                        [sc.goal],
                    )[sc.start.y as usize * map.width as usize + sc.start.x as usize];
                    assert!(
                        s.length >= optimum - 1e-9,
                        "{corners:?}: {} < {optimum}",
                        s.length
                    );
                    shortened += usize::from(s.length < field.length - 1e-9);
                }
            }
        }
        assert!(shortened > 0, "no path was shortened");
    }
}
