//! Smoothing a planned path: optional steps after gradient ascent that keep the field's
//! route (which side of each obstacle it passes) and straighten its stretches.
//!
//! Gradient ascent on the shunting field takes, at each cell, the most active
//! neighbour. The activity sums every path to the goal, so it is highest along broad
//! open ways and the climb drifts towards them, stair-stepping where a straight line
//! would do; the wavefront descends exact distances and needs none of this. The
//! shortcut replaces each stretch of the path by a straight grid line between its ends
//! (the octile-shortest 8-connected line, diagonal and straight steps spread evenly)
//! where every step of that line is free under the corner rule.
//!
//! [`tighten`], what the planner node's `grid.shortcut` does, goes further: it pulls
//! the path taut within its route first (the shortest path within two cells of it,
//! again from each result while that shortens it), then shortcuts the result. A round
//! moves the path by two cells at most, so it keeps the field's route at that scale:
//! it may take the path to the far side of a small obstacle (one whose far side lies
//! within two cells of the path), never round a larger one. Decision record 0012 has
//! what each form leaves of the excess.
//!
//! [`route_optimum`] measures what the route itself costs: the shortest path that stays
//! near the planned one. A path's excess over the map's optimum splits into its route's
//! (the route optimum over the optimum) and its shape's (the path over the route
//! optimum); `planner bench` reports both.

use rc_lattice::Cell;

use crate::movingai::GridMap;
use crate::route::{Plan, step_length};
use rc_shunting::Corners;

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

/// How far [`tighten`] moves a path in one round (in both axes), and the radius of
/// [`route_optimum`] in `planner bench`: the scale at which both keep the field's route
/// (the module docs).
pub const ROUTE_RADIUS: u16 = 2;

/// Rounds of [`tighten`] at most: a cap well above what paths take (each round must
/// shorten the path; on the bench's maps they stop after a few).
const TIGHTEN_ROUNDS: usize = 64;

/// `plan` pulled taut within its route, then [`shortcut`]: the shortest path through free
/// cells within [`ROUTE_RADIUS`] cells (in both axes) of the planned one, again from each
/// result while that shortens it, and the last straightened within line of sight. Never
/// longer than the best within [`ROUTE_RADIUS`] of `plan` ([`route_optimum`]), every
/// step one the corner rule allows; a plan that did not reach its goal is kept as it is.
pub fn tighten(plan: &Plan, map: &GridMap, corners: Corners) -> Plan {
    if !plan.reached || plan.path.len() < 3 {
        return plan.clone();
    }
    let mut taut = plan.clone();
    for _ in 0..TIGHTEN_ROUNDS {
        // The path lies within its own corridor, so the best there is never longer; a
        // tie keeps the path as it is.
        match near_shortest(map, &taut.path, ROUTE_RADIUS, corners) {
            Some(next) if next.length < taut.length - 1e-9 => taut = next,
            _ => break,
        }
    }
    shortcut(&taut, map, corners)
}

/// The shortest path from the first cell of `path` (at least one) to its last through
/// free cells within `radius` (in both axes) of one of its cells, under `corners`: a
/// Dijkstra over those cells alone, ties to the lower index. `None` where an end is
/// blocked or the ends are not connected.
fn near_shortest(map: &GridMap, path: &[Cell], radius: u16, corners: Corners) -> Option<Plan> {
    use std::cmp::Reverse;
    use std::collections::BinaryHeap;
    let w = map.width as usize;
    let mut near: Vec<usize> = Vec::with_capacity(path.len() * 9);
    for c in path {
        let (x0, y0) = (c.x.saturating_sub(radius), c.y.saturating_sub(radius));
        let x1 = (c.x as usize + radius as usize).min(w - 1) as u16;
        let y1 = (c.y as usize + radius as usize).min(map.height as usize - 1) as u16;
        for y in y0..=y1 {
            for x in x0..=x1 {
                if !map.is_blocked(Cell::new(x, y)) {
                    near.push(y as usize * w + x as usize);
                }
            }
        }
    }
    near.sort_unstable();
    near.dedup();
    let cell = |k: usize| Cell::new((near[k] % w) as u16, (near[k] / w) as u16);
    let index = |c: Cell| near.binary_search(&(c.y as usize * w + c.x as usize)).ok();
    let (start, end) = (path[0], path[path.len() - 1]);
    let mut dist = vec![f64::INFINITY; near.len()];
    let mut from = vec![usize::MAX; near.len()];
    let mut heap = BinaryHeap::new();
    let first = index(start)?;
    let last = index(end)?;
    dist[first] = 0.0;
    heap.push((Reverse(Length(0.0)), Reverse(first)));
    while let Some((Reverse(Length(d)), Reverse(k))) = heap.pop() {
        if d > dist[k] {
            continue;
        }
        let at = cell(k);
        if at == end {
            break;
        }
        for (dx, dy) in rc_lattice::NEIGHBOURS {
            let (x, y) = (at.x as i32 + dx as i32, at.y as i32 + dy as i32);
            if x < 0 || y < 0 || x >= map.width as i32 || y >= map.height as i32 {
                continue;
            }
            let to = Cell::new(x as u16, y as u16);
            let Some(j) = index(to) else { continue };
            if !may_step(map, corners, at, to) {
                continue;
            }
            let v = d + step_length(at, to);
            if v < dist[j] {
                dist[j] = v;
                from[j] = k;
                heap.push((Reverse(Length(v)), Reverse(j)));
            }
        }
    }
    if dist[last].is_infinite() {
        return None;
    }
    let mut out = vec![end];
    let mut k = last;
    while from[k] != usize::MAX {
        k = from[k];
        out.push(cell(k));
    }
    out.reverse();
    Some(Plan {
        length: out.windows(2).map(|s| step_length(s[0], s[1])).sum(),
        path: out,
        reached: true,
    })
}

/// A path length ordered totally (lengths are finite sums of 1 and sqrt 2).
#[derive(Clone, Copy, PartialEq)]
struct Length(f64);
impl Eq for Length {}
impl PartialOrd for Length {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Length {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.0.total_cmp(&other.0)
    }
}

/// The length of the shortest path from the first cell of `path` to its last through
/// free cells within `radius` (in both axes) of one of its cells, under `corners`; `None`
/// for an empty path, or ends that are blocked or not connected there.
pub fn route_optimum(map: &GridMap, path: &[Cell], radius: u16, corners: Corners) -> Option<f64> {
    if path.is_empty() {
        return None;
    }
    near_shortest(map, path, radius, corners).map(|p| p.length)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::movingai::generate_scenarios;
    use crate::route::plan;
    use rand::SeedableRng;
    use rc_shunting::PlannerKind;
    use rc_shunting::ShuntingParams;
    use rc_shunting::octile_distances_from;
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
    fn tightening_passes_a_small_obstacle_either_side_and_a_large_one_as_planned() {
        // The wall at x = 4, y 1 and 2 of the test above is a cell wide: from the path
        // over its top the tightened path goes below, the best route there.
        let mut small = GridMap {
            width: 9,
            height: 5,
            blocked: vec![false; 45],
        };
        for y in [1, 2] {
            small.blocked[y * 9 + 4] = true;
        }
        let over = plan_of(cells(&[
            (2, 4),
            (3, 3),
            (3, 2),
            (3, 1),
            (3, 0),
            (4, 0),
            (5, 1),
            (6, 1),
            (7, 1),
        ]));
        let t = tighten(&over, &small, Corners::Avoid);
        assert!((t.length - (3.0 * SQRT_2 + 2.0)).abs() < 1e-12, "{t:?}");
        assert!(t.path.iter().all(|c| c.x != 4 || c.y >= 3), "{t:?}");
        // A block 10 x 5: below it is shorter, but three cells and more from a path over
        // its top, which the tightened path keeps to, at that route's best.
        let (w, h) = (20u16, 10u16);
        let mut large = GridMap {
            width: w,
            height: h,
            blocked: vec![false; w as usize * h as usize],
        };
        for y in 2..=6 {
            for x in 5..=14 {
                large.blocked[y * w as usize + x] = true;
            }
        }
        let mut path = cells(&[(3, 6), (4, 5), (4, 4), (4, 3), (4, 2), (4, 1)]);
        // Along its top with a detour through row 0.
        path.extend((5..=8).map(|x| Cell::new(x, 1)));
        path.extend(cells(&[(9, 0), (10, 0)]));
        path.extend((11..=15).map(|x| Cell::new(x, 1)));
        path.extend(cells(&[(15, 2), (15, 3), (15, 4), (15, 5), (16, 6)]));
        let planned = plan_of(path);
        let t = tighten(&planned, &large, Corners::Avoid);
        let mut over_only = large.clone();
        for y in 7..h as usize {
            for x in 5..=14 {
                over_only.blocked[y * w as usize + x] = true;
            }
        }
        let best_over =
            octile_distances_from(w, h, &over_only.blocked, Corners::Avoid, [Cell::new(16, 6)])
                [6 * w as usize + 3];
        let best = octile_distances_from(w, h, &large.blocked, Corners::Avoid, [Cell::new(16, 6)])
            [6 * w as usize + 3];
        assert!(best < best_over - 1.0, "{best} {best_over}");
        assert!(
            (t.length - best_over).abs() < 1e-12,
            "{} {best_over}",
            t.length
        );
        assert!(t.length < planned.length - 1e-9);
        assert!(
            t.path.iter().all(|c| !(5..=14).contains(&c.x) || c.y <= 1),
            "{t:?}"
        );
    }

    #[test]
    fn shortcut_and_tightened_paths_are_legal_never_longer_and_never_below_the_optimum() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(8);
        let p = ShuntingParams::default();
        let (mut shortened, mut tightened) = (0, 0);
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
                    let t = tighten(&field, &map, corners);
                    let route = route_optimum(&map, &field.path, ROUTE_RADIUS, corners).unwrap();
                    assert!(t.length <= route + 1e-9, "{} > {route}", t.length);
                    for pair in t.path.windows(2) {
                        let (a, b) = (pair[0], pair[1]);
                        assert!(a.x.abs_diff(b.x) <= 1 && a.y.abs_diff(b.y) <= 1 && a != b);
                        assert!(may_step(&map, corners, a, b), "{corners:?}: {a} to {b}");
                    }
                    let length: f64 = t.path.windows(2).map(|s| step_length(s[0], s[1])).sum();
                    assert!((length - t.length).abs() < 1e-9);
                    assert_eq!((t.path[0], *t.path.last().unwrap()), ends);
                    tightened += usize::from(t.length < s.length - 1e-9);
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
                    assert!(t.length >= optimum - 1e-9);
                    shortened += usize::from(s.length < field.length - 1e-9);
                }
            }
        }
        assert!(shortened > 0, "no path was shortened");
        assert!(tightened > 0, "no path was tightened beyond the shortcut");
    }
}
