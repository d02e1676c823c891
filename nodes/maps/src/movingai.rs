//! The Moving AI grid benchmark formats (Sturtevant, "Benchmarks for Grid-Based
//! Pathfinding", 2012): `.map` files (an octile map of passable and blocked cells) and
//! `.scen` files (start, goal and optimal length per scenario), read and written, and
//! a generator of maps with scenarios whose optimal lengths come from an exact search.
//!
//! Movement here is the animat's: any of the 8 neighbours that is passable, diagonal
//! steps costing sqrt 2, corners may be cut. The benchmark's own optimal lengths forbid
//! cutting corners, so on its published scenarios a planner that cuts them can come in
//! below "optimal"; the generator's scenarios use the animat's rule.

use rand::Rng;
use thiserror::Error;

use rc_lattice::Cell;
use rc_shunting::octile_distances_from;
use rc_shunting::{Corners, Sign};

/// A grid of passable and blocked cells.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct GridMap {
    /// Columns.
    pub width: u16,
    /// Rows.
    pub height: u16,
    /// Row-major, `true` where blocked.
    pub blocked: Vec<bool>,
}

/// One scenario: a start, a goal and the optimal path length between them.
#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    /// The benchmark's difficulty bucket (optimal length / 4, rounded down).
    pub bucket: u32,
    /// The map file the scenario is on.
    pub map: String,
    /// Where the path starts.
    pub start: Cell,
    /// Where it ends.
    pub goal: Cell,
    /// The shortest path's length (orthogonal steps 1, diagonal sqrt 2).
    pub optimal: f64,
}

/// A `.map` or `.scen` file that cannot be read, and where.
#[derive(Debug, Error, PartialEq)]
pub enum FormatError {
    /// A line that is not what the format allows there.
    #[error("line {line}: {why}")]
    Line {
        /// 1-based.
        line: usize,
        /// What is wrong with it.
        why: String,
    },
    /// Fewer or more rows of cells than the header's height.
    #[error("the map has {found} rows of cells, its header says {height}")]
    Rows {
        /// Rows read.
        found: usize,
        /// Rows the header promised.
        height: u16,
    },
}

fn bad(line: usize, why: impl Into<String>) -> FormatError {
    FormatError::Line {
        line,
        why: why.into(),
    }
}

impl GridMap {
    /// Whether `c` is blocked.
    pub fn is_blocked(&self, c: Cell) -> bool {
        self.blocked[c.y as usize * self.width as usize + c.x as usize]
    }

    /// Eq. 1's inputs for planning to `goal`: the goal the only target, blocked cells
    /// obstacles, the rest free.
    pub fn goal_signs(&self, goal: Cell) -> Vec<Sign> {
        let goal_index = goal.y as usize * self.width as usize + goal.x as usize;
        (0..self.blocked.len())
            .map(|i| {
                if i == goal_index {
                    Sign::Positive
                } else if self.blocked[i] {
                    Sign::Negative
                } else {
                    Sign::Zero
                }
            })
            .collect()
    }

    /// Reads a `.map` file: `type octile`, `height H`, `width W`, `map`, then H rows of
    /// W characters. `.`, `G` and `S` are passable; `@`, `O`, `T` and `W` (water, which
    /// only water-walkers cross) are blocked.
    pub fn parse(text: &str) -> Result<GridMap, FormatError> {
        let mut lines = text.lines().enumerate().map(|(i, l)| (i + 1, l.trim_end()));
        let mut header = |key: &str| -> Result<String, FormatError> {
            let (n, l) = lines
                .next()
                .ok_or_else(|| bad(0, format!("the file ends before `{key}`")))?;
            let mut words = l.split_whitespace();
            match words.next() {
                Some(k) if k == key => Ok(words.collect::<Vec<_>>().join(" ")),
                _ => Err(bad(n, format!("expected `{key}`, found {l:?}"))),
            }
        };
        let kind = header("type")?;
        if kind != "octile" {
            return Err(bad(1, format!("map type {kind:?} is not octile")));
        }
        let size = |v: String, what: &str, line: usize| -> Result<u16, FormatError> {
            v.parse::<u16>().ok().filter(|&n| n > 0).ok_or_else(|| {
                bad(
                    line,
                    format!("{what} {v:?} is not a number from 1 to 65535"),
                )
            })
        };
        let height = size(header("height")?, "height", 2)?;
        let width = size(header("width")?, "width", 3)?;
        header("map")?;
        let mut blocked = Vec::with_capacity(width as usize * height as usize);
        let mut rows = 0usize;
        for (n, l) in lines {
            if l.is_empty() {
                continue;
            }
            if l.len() != width as usize {
                return Err(bad(
                    n,
                    format!("{} cells in a row of a map {width} wide", l.len()),
                ));
            }
            for (x, ch) in l.chars().enumerate() {
                blocked.push(match ch {
                    '.' | 'G' | 'S' => false,
                    '@' | 'O' | 'T' | 'W' => true,
                    other => {
                        return Err(bad(n, format!("unknown terrain {other:?} at column {x}")));
                    }
                });
            }
            rows += 1;
        }
        if rows != height as usize {
            return Err(FormatError::Rows {
                found: rows,
                height,
            });
        }
        Ok(GridMap {
            width,
            height,
            blocked,
        })
    }

    /// The `.map` text of this grid (`.` passable, `@` blocked).
    pub fn to_text(&self) -> String {
        let mut s = format!(
            "type octile\nheight {}\nwidth {}\nmap\n",
            self.height, self.width
        );
        for row in self.blocked.chunks(self.width as usize) {
            s.extend(row.iter().map(|&b| if b { '@' } else { '.' }));
            s.push('\n');
        }
        s
    }

    /// Random obstacles with probability `density` per cell.
    pub fn random<R: Rng + ?Sized>(width: u16, height: u16, density: f64, rng: &mut R) -> GridMap {
        let n = width as usize * height as usize;
        GridMap {
            width,
            height,
            blocked: (0..n).map(|_| rng.random_bool(density)).collect(),
        }
    }

    /// A maze of one-cell corridors (a depth-first carve over the odd cells), so that
    /// paths wind through the whole map.
    pub fn maze<R: Rng + ?Sized>(width: u16, height: u16, rng: &mut R) -> GridMap {
        let (w, h) = (width as usize, height as usize);
        let mut blocked = vec![true; w * h];
        let (cw, ch) = (w.saturating_sub(1) / 2, h.saturating_sub(1) / 2);
        if cw > 0 && ch > 0 {
            let cell = |cx: usize, cy: usize| (2 * cy + 1) * w + 2 * cx + 1;
            let mut seen = vec![false; cw * ch];
            let mut stack = vec![(0usize, 0usize)];
            seen[0] = true;
            blocked[cell(0, 0)] = false;
            while let Some(&(cx, cy)) = stack.last() {
                let mut next = Vec::with_capacity(4);
                if cx > 0 && !seen[cy * cw + cx - 1] {
                    next.push((cx - 1, cy));
                }
                if cx + 1 < cw && !seen[cy * cw + cx + 1] {
                    next.push((cx + 1, cy));
                }
                if cy > 0 && !seen[(cy - 1) * cw + cx] {
                    next.push((cx, cy - 1));
                }
                if cy + 1 < ch && !seen[(cy + 1) * cw + cx] {
                    next.push((cx, cy + 1));
                }
                if next.is_empty() {
                    stack.pop();
                    continue;
                }
                let (nx, ny) = next[rng.random_range(0..next.len())];
                seen[ny * cw + nx] = true;
                blocked[cell(nx, ny)] = false;
                // The wall between the two cells.
                blocked[(cy + ny + 1) * w + cx + nx + 1] = false;
                stack.push((nx, ny));
            }
        }
        GridMap {
            width,
            height,
            blocked,
        }
    }

    /// Square rooms of `room` cells a side, walled, each wall with one door at a random
    /// place.
    pub fn rooms<R: Rng + ?Sized>(width: u16, height: u16, room: u16, rng: &mut R) -> GridMap {
        let (w, h, r) = (width as usize, height as usize, room.max(2) as usize + 1);
        let mut blocked = vec![false; w * h];
        for y in 0..h {
            for x in 0..w {
                if x % r == 0 || y % r == 0 {
                    blocked[y * w + x] = true;
                }
            }
        }
        // A door in each room's east and south wall.
        for ry in (0..h).step_by(r) {
            for rx in (0..w).step_by(r) {
                let (ex, ey) = (rx + r, ry + 1 + rng.random_range(0..r - 1));
                if ex < w && ey < h {
                    blocked[ey * w + ex] = false;
                }
                let (sx, sy) = (rx + 1 + rng.random_range(0..r - 1), ry + r);
                if sx < w && sy < h {
                    blocked[sy * w + sx] = false;
                }
            }
        }
        GridMap {
            width,
            height,
            blocked,
        }
    }
}

/// Reads a `.scen` file: `version 1`, then per line `bucket map width height start_x
/// start_y goal_x goal_y optimal`.
pub fn parse_scenarios(text: &str) -> Result<Vec<Scenario>, FormatError> {
    let mut out = Vec::new();
    for (i, l) in text.lines().enumerate() {
        let n = i + 1;
        let l = l.trim();
        if l.is_empty() || (n == 1 && l.starts_with("version")) {
            continue;
        }
        let f: Vec<&str> = l.split_whitespace().collect();
        if f.len() != 9 {
            return Err(bad(n, format!("{} fields, a scenario has 9", f.len())));
        }
        let num = |k: usize, what: &str| -> Result<u32, FormatError> {
            f[k].parse::<u32>()
                .map_err(|_| bad(n, format!("{what} {:?} is not a whole number", f[k])))
        };
        let coord = |k: usize, what: &str| -> Result<u16, FormatError> {
            f[k].parse::<u16>()
                .map_err(|_| bad(n, format!("{what} {:?} is not a cell coordinate", f[k])))
        };
        let optimal: f64 = f[8]
            .parse()
            .ok()
            .filter(|v: &f64| v.is_finite() && *v >= 0.0)
            .ok_or_else(|| bad(n, format!("optimal length {:?} is not a number", f[8])))?;
        out.push(Scenario {
            bucket: num(0, "bucket")?,
            map: f[1].to_string(),
            start: Cell::new(coord(4, "start x")?, coord(5, "start y")?),
            goal: Cell::new(coord(6, "goal x")?, coord(7, "goal y")?),
            optimal,
        });
    }
    Ok(out)
}

/// The `.scen` text of these scenarios on `map` (a file name) of this size.
pub fn scenarios_text(map: &GridMap, scenarios: &[Scenario]) -> String {
    let mut s = String::from("version 1\n");
    for sc in scenarios {
        s.push_str(&format!(
            "{}\t{}\t{}\t{}\t{}\t{}\t{}\t{}\t{:.8}\n",
            sc.bucket,
            sc.map,
            map.width,
            map.height,
            sc.start.x,
            sc.start.y,
            sc.goal.x,
            sc.goal.y,
            sc.optimal
        ));
    }
    s
}

/// `count` scenarios with a random passable start and goal joined by a path, with the
/// exact optimal length (Dijkstra) under `corners` ([`Corners::Avoid`] is the rule of the
/// Moving AI benchmark's own scenarios); bucket = optimal / 4, as the benchmark groups
/// its scenarios.
pub fn generate_scenarios<R: Rng + ?Sized>(
    map: &GridMap,
    name: &str,
    corners: Corners,
    count: usize,
    rng: &mut R,
) -> Vec<Scenario> {
    let free: Vec<usize> = (0..map.blocked.len())
        .filter(|&i| !map.blocked[i])
        .collect();
    let mut out = Vec::with_capacity(count);
    if free.len() < 2 {
        return out;
    }
    let w = map.width as usize;
    let cell = |i: usize| Cell::new((i % w) as u16, (i / w) as u16);
    let mut attempts = 0;
    while out.len() < count && attempts < 100 * count {
        attempts += 1;
        let goal = free[rng.random_range(0..free.len())];
        let dist =
            octile_distances_from(map.width, map.height, &map.blocked, corners, [cell(goal)]);
        let start = free[rng.random_range(0..free.len())];
        let optimal = dist[start];
        if start == goal || !optimal.is_finite() {
            continue;
        }
        out.push(Scenario {
            bucket: (optimal / 4.0) as u32,
            map: name.to_string(),
            start: cell(start),
            goal: cell(goal),
            optimal,
        });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rc_shunting::octile_distances;

    #[test]
    fn maps_and_scenarios_round_trip_through_their_text() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
        for map in [
            GridMap::random(13, 7, 0.3, &mut rng),
            GridMap::maze(15, 9, &mut rng),
            GridMap::rooms(20, 12, 4, &mut rng),
        ] {
            assert_eq!(GridMap::parse(&map.to_text()).unwrap(), map);
            let sc = generate_scenarios(&map, "m.map", Corners::Avoid, 5, &mut rng);
            assert!(!sc.is_empty());
            let back = parse_scenarios(&scenarios_text(&map, &sc)).unwrap();
            for (a, b) in sc.iter().zip(&back) {
                assert_eq!((a.start, a.goal, &a.map), (b.start, b.goal, &b.map));
                assert!((a.optimal - b.optimal).abs() < 1e-7);
            }
        }
    }

    #[test]
    fn the_published_format_reads_and_bad_files_say_where() {
        let text = "type octile\nheight 2\nwidth 3\nmap\n.@T\nGSW\n";
        let m = GridMap::parse(text).unwrap();
        assert_eq!(m.blocked, vec![false, true, true, false, false, true]);
        assert_eq!(
            GridMap::parse("type octile\nheight 2\nwidth 3\nmap\n...\n..x\n").unwrap_err(),
            bad(6, "unknown terrain 'x' at column 2")
        );
        assert_eq!(
            GridMap::parse("type octile\nheight 3\nwidth 3\nmap\n...\n...\n").unwrap_err(),
            FormatError::Rows {
                found: 2,
                height: 3
            }
        );
        let sc = parse_scenarios("version 1\n0\tm.map\t3\t2\t0\t0\t2\t1\t2.41421356\n").unwrap();
        assert_eq!(
            (sc[0].start, sc[0].goal),
            (Cell::new(0, 0), Cell::new(2, 1))
        );
        assert_eq!(
            parse_scenarios("version 1\n0 m.map 3 2 0 0 2\n").unwrap_err(),
            bad(2, "7 fields, a scenario has 9")
        );
    }

    #[test]
    fn a_maze_is_connected() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(2);
        let m = GridMap::maze(21, 21, &mut rng);
        let free: Vec<usize> = (0..m.blocked.len()).filter(|&i| !m.blocked[i]).collect();
        let d = octile_distances(21, 21, &m.blocked, Cell::new(1, 1));
        assert!(
            free.iter().all(|&i| d[i].is_finite()),
            "every corridor cell is reachable"
        );
        // A perfect maze of 10 x 10 rooms: 100 room cells and 99 openings between them.
        assert_eq!(free.len(), 199);
    }
}
