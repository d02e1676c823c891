//! A costmap as nav2's global costmap publishes one: a map's obstacles inflated as
//! costmap_2d's inflation layer inflates them, in `nav_msgs/OccupancyGrid` values. The
//! tests and the clearance benchmark plan on these; the planner node reads whatever
//! costmap it is given.

use rc_lattice::Cell;

use crate::movingai::GridMap;

/// costmap_2d's inflation layer's parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inflation {
    /// Metres per cell.
    pub resolution: f64,
    /// The robot's inscribed radius (m): cells this near an obstacle are
    /// `INSCRIBED_INFLATED_OBSTACLE`.
    pub inscribed_radius: f64,
    /// Cells this near (m) an obstacle get an inflation cost (nav2's default 0.55).
    pub inflation_radius: f64,
    /// How fast the cost falls with distance beyond the inscribed radius (nav2's
    /// default 10, per metre).
    pub cost_scaling_factor: f64,
}

impl Default for Inflation {
    /// nav2's defaults on 5 cm cells, with the inscribed radius of nav2's example
    /// robot (`robot_radius: 0.22`).
    fn default() -> Self {
        Inflation {
            resolution: 0.05,
            inscribed_radius: 0.22,
            inflation_radius: 0.55,
            cost_scaling_factor: 10.0,
        }
    }
}

/// costmap_2d's cost of a cell at `distance` metres from the nearest obstacle: 254 on
/// it, 253 within the inscribed radius, `252 e^(-factor (d - inscribed))` out to the
/// inflation radius (truncated, as costmap_2d stores it), 0 beyond.
pub fn inflation_cost(distance: f64, inflation: &Inflation) -> u8 {
    if distance == 0.0 {
        254
    } else if distance <= inflation.inscribed_radius {
        253
    } else if distance > inflation.inflation_radius {
        0
    } else {
        let factor =
            (-inflation.cost_scaling_factor * (distance - inflation.inscribed_radius)).exp();
        (252.0 * factor) as u8
    }
}

/// A costmap_2d cost as its `OccupancyGrid` value (its publisher's translation table:
/// 0 free, 1-252 to 1-98, 253 inscribed 99, 254 lethal 100, 255 unknown -1).
pub fn occupancy_of(cost: u8) -> i8 {
    match cost {
        0 => 0,
        253 => 99,
        254 => 100,
        255 => -1,
        c => (1 + (97 * (c as i32 - 1)) / 251) as i8,
    }
}

/// `map`'s obstacles inflated, as a costmap's `OccupancyGrid` data (row-major, row 0
/// first): each cell's cost by its Euclidean distance to the nearest blocked cell.
pub fn inflate(map: &GridMap, inflation: &Inflation) -> Vec<i8> {
    let (w, h) = (map.width as i64, map.height as i64);
    let reach = (inflation.inflation_radius / inflation.resolution).ceil() as i64;
    let mut nearest = vec![f64::INFINITY; map.blocked.len()];
    for (i, _) in map.blocked.iter().enumerate().filter(|(_, b)| **b) {
        let (x, y) = (i as i64 % w, i as i64 / w);
        for v in (y - reach).max(0)..=(y + reach).min(h - 1) {
            for u in (x - reach).max(0)..=(x + reach).min(w - 1) {
                let d = (((u - x).pow(2) + (v - y).pow(2)) as f64).sqrt() * inflation.resolution;
                let j = (v * w + u) as usize;
                if d < nearest[j] {
                    nearest[j] = d;
                }
            }
        }
    }
    nearest
        .iter()
        .map(|&d| occupancy_of(inflation_cost(d, inflation)))
        .collect()
}

/// What a path keeps from the walls on a costmap (`values`, `width` columns, `resolution`
/// m a cell): the least distance (m) from its cells to a lethal cell (100), searched
/// within `reach` m (infinite beyond), and the mean cost of its cells (their values,
/// 0-98).
pub fn path_clearance(
    values: &[i8],
    width: u16,
    resolution: f64,
    reach: f64,
    cells: &[Cell],
) -> (f64, f64) {
    let w = width as i64;
    let h = values.len() as i64 / w.max(1);
    let r = (reach / resolution).ceil() as i64;
    let mut least = f64::INFINITY;
    for c in cells {
        let (x, y) = (c.x as i64, c.y as i64);
        for v in (y - r).max(0)..=(y + r).min(h - 1) {
            for u in (x - r).max(0)..=(x + r).min(w - 1) {
                if values[(v * w + u) as usize] >= 100 {
                    let d = (((u - x).pow(2) + (v - y).pow(2)) as f64).sqrt() * resolution;
                    least = least.min(d);
                }
            }
        }
    }
    let at = |c: &Cell| values[c.y as usize * width as usize + c.x as usize].max(0) as f64;
    let mean = cells.iter().map(at).sum::<f64>() / cells.len().max(1) as f64;
    (least, mean)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn costs_fall_off_as_costmap_2ds() {
        let i = Inflation::default();
        assert_eq!(inflation_cost(0.0, &i), 254);
        assert_eq!(inflation_cost(0.05, &i), 253);
        assert_eq!(inflation_cost(0.22, &i), 253);
        // 252 e^(-10 x 0.03) = 186.7
        assert_eq!(inflation_cost(0.25, &i), 186);
        assert_eq!(inflation_cost(0.55, &i), 9);
        assert_eq!(inflation_cost(0.56, &i), 0);
        assert_eq!(
            [0, 1, 128, 252, 253, 254, 255].map(occupancy_of),
            [0, 1, 50, 98, 99, 100, -1]
        );
    }

    #[test]
    fn a_wall_is_inflated_on_both_sides() {
        // One blocked cell in the middle of a row of 25 at 5 cm.
        let mut blocked = vec![false; 25];
        blocked[12] = true;
        let map = GridMap {
            width: 25,
            height: 1,
            blocked,
        };
        let row = inflate(&map, &Inflation::default());
        assert_eq!(row[12], 100);
        assert_eq!(&row[8..12], &[99, 99, 99, 99]); // 0.2 m and nearer
        let at = |cells: f64| occupancy_of(inflation_cost(cells * 0.05, &Inflation::default()));
        assert_eq!(row[7], at(5.0));
        assert_eq!(row[7], 72);
        assert_eq!(row[2], at(10.0));
        assert_eq!((row[0], row[24]), (0, 0));
        assert_eq!(&row[13..17], &[99, 99, 99, 99]);
        let (least, mean) =
            path_clearance(&row, 25, 0.05, 1.0, &[Cell::new(7, 0), Cell::new(2, 0)]);
        assert!((least - 0.25).abs() < 1e-12, "{least}");
        assert_eq!(mean, (72 + row[2]) as f64 / 2.0);
    }
}
