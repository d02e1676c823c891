//! The map types of the paper and seeded instances of them.
//!
//! River and resource are fixed per map type; the start, stones and traps are random.
//! Every choice the paper leaves open is a field of [`MapConfig`] with the default
//! documented there (see also `docs/decisions/0002-world-layout.md`).

use rand::Rng;
use rc_msgs::parameters::{Described, leaves};
use serde::{Deserialize, Serialize};
use thiserror::Error;

use rc_lattice::Cell;

use rc_core::{Class, Grid, GridError};

/// The map types: the three training maps of Fig. 3 and the dynamic map of Fig. 5.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MapKind {
    /// Map 1: a river with a completed bridge.
    Bridged,
    /// Map 2: a river one cell wide, no bridge.
    Narrow,
    /// Map 3: a river two cells wide, no bridge.
    Wide,
    /// Fig. 5: a river wider than in training and a wall of traps that moves.
    Dynamic,
    /// A hand-made grid ([`Instance::custom`]).
    Custom,
}

impl MapKind {
    /// The curriculum, in the order the paper numbers it.
    pub const TRAINING: [MapKind; 3] = [MapKind::Bridged, MapKind::Narrow, MapKind::Wide];

    /// The name used on command lines and in files: `map1`, `map2`, `map3`, `fig5`.
    pub fn name(self) -> &'static str {
        match self {
            MapKind::Bridged => "map1",
            MapKind::Narrow => "map2",
            MapKind::Wide => "map3",
            MapKind::Dynamic => "fig5",
            MapKind::Custom => "custom",
        }
    }

    /// The generated map kind of a name of [`MapKind::name`] (`None` for another).
    pub fn from_name(name: &str) -> Option<MapKind> {
        [
            MapKind::Bridged,
            MapKind::Narrow,
            MapKind::Wide,
            MapKind::Dynamic,
        ]
        .into_iter()
        .find(|k| k.name() == name)
    }
}

/// When the Fig. 5 wall moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum WallTrigger {
    /// At the end of this step (a move count), whatever the animat has done.
    AtStep(u32),
    /// At the end of the step in which this many bridge cells exist: "once the animat
    /// gets halfway across" for `river_width / 2 + 1`.
    AfterBridgeCells(u32),
}

/// The Fig. 5 wall: a vertical line of traps on the right bank, against the river.
/// It starts at the top of the grid and, when triggered, slides along its column so that
/// it is centred on the row of the first bridge cell (the resource's row if none), which
/// blocks the route the animat started to build.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct WallConfig {
    /// Traps in the wall.
    pub length: u16,
    /// When it moves.
    pub trigger: WallTrigger,
}

/// Everything that shapes an instance. Defaults are the suite's choices for the paper's
/// 20x20 world; [`MapConfig::validate`] refuses a layout that cannot work.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MapConfig {
    /// Cells across the grid.
    pub width: u16,
    /// Cells down the grid.
    pub height: u16,
    /// First (leftmost) river column of the training maps.
    pub river_x: u16,
    /// The resource's cell, the same in every instance and map type.
    pub resource: Cell,
    /// Row of map 1's completed (one cell high) bridge.
    pub bridge_row: u16,
    /// River width of map 1 (map 2 is always 1, map 3 always 2).
    pub bridged_river_width: u16,
    /// Stones on each training map.
    pub stones: u16,
    /// Traps on each training map.
    pub traps: u16,
    /// Fig. 5 map: its own river, stone count and wall.
    pub dynamic_river_x: u16,
    /// River width of the Fig. 5 map.
    pub dynamic_river_width: u16,
    /// Stones on the Fig. 5 map.
    pub dynamic_stones: u16,
    /// The Fig. 5 map's moving wall.
    pub wall: WallConfig,
}

impl Default for MapConfig {
    fn default() -> Self {
        MapConfig {
            width: 20,
            height: 20,
            river_x: 12,
            resource: Cell::new(17, 10),
            bridge_row: 10,
            bridged_river_width: 2,
            stones: 10,
            traps: 10,
            dynamic_river_x: 11,
            dynamic_river_width: 3,
            dynamic_stones: 20,
            wall: WallConfig {
                length: 7,
                trigger: WallTrigger::AfterBridgeCells(2),
            },
        }
    }
}

impl Described for MapConfig {
    fn descriptions() -> Vec<(String, &'static str)> {
        leaves(&[
            ("width", "Cells across the grid."),
            ("height", "Cells down the grid."),
            (
                "river_x",
                "First (leftmost) river column of the training maps.",
            ),
            (
                "resource.x",
                "Column of the resource, the same on every map.",
            ),
            ("resource.y", "Row of the resource, the same on every map."),
            ("bridge_row", "Row of map 1's bridge (one cell high)."),
            (
                "bridged_river_width",
                "River width of map 1 (map 2's is 1, map 3's 2).",
            ),
            ("stones", "Stones on each training map."),
            ("traps", "Traps on each training map."),
            ("dynamic_river_x", "First river column of the Fig. 5 map."),
            ("dynamic_river_width", "River width of the Fig. 5 map."),
            ("dynamic_stones", "Stones on the Fig. 5 map."),
            ("wall.length", "Traps in the Fig. 5 map's moving wall."),
            (
                "wall.trigger.after_bridge_cells",
                "The wall moves at the end of the step in which this many bridge cells exist.",
            ),
        ])
        .collect()
    }
}

/// Why a map configuration or a hand-made grid cannot make an instance.
#[derive(Debug, Error, PartialEq, Eq)]
#[allow(missing_docs)] // the fields: the values the message names
pub enum MapError {
    /// A grid of no cells or too many.
    #[error(transparent)]
    Grid(#[from] GridError),
    /// A cell of the configuration off the grid.
    #[error("{what} = {value} is outside the {width}x{height} grid")]
    Outside {
        what: &'static str,
        value: String,
        width: u16,
        height: u16,
    },
    #[error(
        "{map}: the river (columns {river_x}..{river_end}) must leave at least 2 columns on the left bank and have the resource to its right, not touching it (resource at column {resource_x})"
    )]
    /// A river that leaves no left bank or reaches the resource.
    BadRiver {
        map: &'static str,
        river_x: u16,
        river_end: u16,
        resource_x: u16,
    },
    #[error("{map}: {stones} stones cannot bridge a river {needed} cells wide")]
    /// Fewer stones than the river is wide.
    TooFewStones {
        map: &'static str,
        stones: u16,
        needed: u16,
    },
    #[error(
        "{map}: {wanted} stones and traps do not fit on {free} free grass cells ({left_free} of them left of the river)"
    )]
    /// More stones and traps than free cells to put them on.
    TooCrowded {
        map: &'static str,
        wanted: usize,
        free: usize,
        left_free: usize,
    },
    #[error("the start {start} is outside the {width}x{height} grid")]
    /// A hand-made instance's start off its grid.
    StartOutside {
        start: Cell,
        width: u16,
        height: u16,
    },
    #[error("the grid has no resource cell")]
    /// A hand-made grid without a resource.
    NoResource,
    #[error("custom maps are made with Instance::custom, not generated")]
    /// `MapKind::Custom` given to the generator.
    NotGenerated,
    #[error(
        "fig5: the wall ({length} cells) must be shorter than the grid height ({height}) and at least 1, and its column ({column}) must be inside the grid"
    )]
    /// A Fig. 5 wall that does not fit its column.
    BadWall {
        length: u16,
        height: u16,
        column: u16,
    },
}

/// The fixed geometry of one map type under a config.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Layout {
    river_x: u16,
    river_width: u16,
    bridge_row: Option<u16>,
    stones: u16,
    wall: Option<WallConfig>,
}

impl MapConfig {
    fn layout(&self, kind: MapKind) -> Result<Layout, MapError> {
        let (river_x, river_width, bridge_row, stones, wall) = match kind {
            MapKind::Bridged => (
                self.river_x,
                self.bridged_river_width,
                Some(self.bridge_row),
                self.stones,
                None,
            ),
            MapKind::Narrow => (self.river_x, 1, None, self.stones, None),
            MapKind::Wide => (self.river_x, 2, None, self.stones, None),
            MapKind::Dynamic => (
                self.dynamic_river_x,
                self.dynamic_river_width,
                None,
                self.dynamic_stones,
                Some(self.wall),
            ),
            MapKind::Custom => return Err(MapError::NotGenerated),
        };
        Ok(Layout {
            river_x,
            river_width,
            bridge_row,
            stones,
            wall,
        })
    }

    /// Checks that every map type can be generated, with a message naming the bad value.
    pub fn validate(&self) -> Result<(), MapError> {
        Grid::new(self.width, self.height, Class::Grass)?;
        let outside = |what: &'static str, value: String| MapError::Outside {
            what,
            value,
            width: self.width,
            height: self.height,
        };
        if self.resource.x >= self.width || self.resource.y >= self.height {
            return Err(outside("resource", self.resource.to_string()));
        }
        if self.bridge_row >= self.height {
            return Err(outside("bridge_row", self.bridge_row.to_string()));
        }
        for kind in [
            MapKind::Bridged,
            MapKind::Narrow,
            MapKind::Wide,
            MapKind::Dynamic,
        ] {
            let l = self.layout(kind)?;
            let river_end = l.river_x.saturating_add(l.river_width);
            // The resource must not touch the river: its column is at least one past the
            // river's right edge, plus the wall's column on the Fig. 5 map.
            let gap = if l.wall.is_some() { 2 } else { 1 };
            if l.river_width == 0 || l.river_x < 2 || river_end + gap > self.resource.x {
                return Err(MapError::BadRiver {
                    map: kind.name(),
                    river_x: l.river_x,
                    river_end,
                    resource_x: self.resource.x,
                });
            }
            if kind != MapKind::Bridged && l.stones < l.river_width {
                return Err(MapError::TooFewStones {
                    map: kind.name(),
                    stones: l.stones,
                    needed: l.river_width,
                });
            }
            if let Some(wall) = l.wall
                && (wall.length == 0 || wall.length >= self.height || river_end >= self.width)
            {
                return Err(MapError::BadWall {
                    length: wall.length,
                    height: self.height,
                    column: river_end,
                });
            }
            // One cell for the start, the rest for stones and traps.
            let left_free = l.river_x as usize * self.height as usize - 1;
            let right_cols =
                self.width as usize - river_end as usize - usize::from(l.wall.is_some());
            let free = left_free + right_cols * self.height as usize - 1;
            let wanted = l.stones as usize + self.traps as usize;
            if wanted > free || (l.river_width as usize) > left_free {
                return Err(MapError::TooCrowded {
                    map: kind.name(),
                    wanted,
                    free,
                    left_free,
                });
            }
        }
        Ok(())
    }
}

/// The wall of a Fig. 5 instance.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Wall {
    /// Its column.
    pub column: u16,
    /// Top row of the wall before it moves.
    pub top: u16,
    /// Traps in it.
    pub length: u16,
    /// When it moves.
    pub trigger: WallTrigger,
}

/// One generated environment: the grid at step 0 and where the animat starts.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Instance {
    /// Which map it is an instance of.
    pub kind: MapKind,
    /// The grid at step 0.
    pub grid: Grid,
    /// The animat's first cell.
    pub start: Cell,
    /// The resource's cell.
    pub resource: Cell,
    /// The river's first column.
    pub river_x: u16,
    /// The river's width in columns.
    pub river_width: u16,
    /// The Fig. 5 map's wall (`None` on the others).
    pub wall: Option<Wall>,
}

impl Instance {
    /// A hand-made instance: any grid, with the animat at `start`. The resource is the
    /// grid's first resource cell (row-major); there is no wall, and the river fields are
    /// empty (they describe generated maps only).
    pub fn custom(grid: Grid, start: Cell) -> Result<Instance, MapError> {
        if !grid.contains(start) {
            return Err(MapError::StartOutside {
                start,
                width: grid.width(),
                height: grid.height(),
            });
        }
        let resource = (0..grid.len())
            .map(|i| grid.cell(i))
            .find(|&c| grid.get(c) == Class::Resource)
            .ok_or(MapError::NoResource)?;
        Ok(Instance {
            kind: MapKind::Custom,
            grid,
            start,
            resource,
            river_x: 0,
            river_width: 0,
            wall: None,
        })
    }

    /// Generates an instance. Draw order (a contract for reproducibility): the start cell,
    /// then the stones (the first `river_width` of them on the left bank so that the river
    /// can always be bridged, the rest anywhere), then the traps. Stones and traps go on
    /// grass only, never on the river, the resource, the start or the wall's column.
    pub fn generate<R: Rng + ?Sized>(
        kind: MapKind,
        config: &MapConfig,
        rng: &mut R,
    ) -> Result<Instance, MapError> {
        config.validate()?;
        let l = config.layout(kind)?;
        let mut grid = Grid::new(config.width, config.height, Class::Grass)?;
        for y in 0..config.height {
            for x in l.river_x..l.river_x + l.river_width {
                if Some(y) != l.bridge_row {
                    grid.set(Cell::new(x, y), Class::Water);
                }
            }
        }
        grid.set(config.resource, Class::Resource);
        let wall = l.wall.map(|w| Wall {
            column: l.river_x + l.river_width,
            top: 0,
            length: w.length,
            trigger: w.trigger,
        });

        // Candidate cells: left-bank grass first (`cells[..left]`), then the rest of the
        // grass outside the river and the wall's column.
        let reserved = |c: Cell| wall.is_some_and(|w| w.column == c.x);
        let river = l.river_x..l.river_x + l.river_width;
        let free =
            |c: &Cell| grid.get(*c) == Class::Grass && !reserved(*c) && !river.contains(&c.x);
        let all = || (0..grid.len()).map(|i| grid.cell(i)).filter(free);
        let mut cells: Vec<Cell> = all().filter(|c| c.x < l.river_x).collect();
        let mut left = cells.len();
        cells.extend(all().filter(|c| c.x >= l.river_x));
        // Removes a random cell from the left-bank prefix, keeping the prefix intact.
        let mut take_left = |cells: &mut Vec<Cell>, rng: &mut R| {
            let j = rng.random_range(0..left);
            cells.swap(j, left - 1);
            left -= 1;
            cells.swap_remove(left)
        };
        let start = take_left(&mut cells, rng);
        for n in 0..l.stones {
            let c = if n < l.river_width {
                take_left(&mut cells, rng)
            } else {
                cells.swap_remove(rng.random_range(0..cells.len()))
            };
            grid.set(c, Class::Stone);
        }
        for _ in 0..config.traps {
            let c = cells.swap_remove(rng.random_range(0..cells.len()));
            grid.set(c, Class::Trap);
        }
        if let Some(w) = wall {
            for y in w.top..w.top + w.length {
                grid.set(Cell::new(w.column, y), Class::Trap);
            }
        }
        Ok(Instance {
            kind,
            grid,
            start,
            resource: config.resource,
            river_x: l.river_x,
            river_width: l.river_width,
            wall,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    fn make(kind: MapKind, seed: u64) -> Instance {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        Instance::generate(kind, &MapConfig::default(), &mut rng).unwrap()
    }

    #[test]
    fn river_and_resource_are_fixed_per_map_type() {
        for kind in MapKind::TRAINING {
            let a = make(kind, 1);
            let b = make(kind, 2);
            for i in 0..a.grid.len() {
                let (ca, cb) = (a.grid.cells()[i], b.grid.cells()[i]);
                if ca == Class::Water || ca == Class::Resource {
                    assert_eq!(ca, cb, "{kind:?} cell {i}");
                }
            }
            assert_ne!(a.grid, b.grid, "stones and traps must be random");
        }
    }

    #[test]
    fn map_types_have_the_documented_rivers() {
        let water_in_column = |i: &Instance, x: u16| {
            (0..20)
                .filter(|&y| i.grid.get(Cell::new(x, y)) == Class::Water)
                .count()
        };
        let m1 = make(MapKind::Bridged, 3);
        assert_eq!(
            (water_in_column(&m1, 12), water_in_column(&m1, 13)),
            (19, 19)
        );
        assert_eq!(m1.grid.get(Cell::new(12, 10)), Class::Grass);
        assert_eq!(m1.grid.get(Cell::new(13, 10)), Class::Grass);
        let m2 = make(MapKind::Narrow, 3);
        assert_eq!(
            (water_in_column(&m2, 12), water_in_column(&m2, 13)),
            (20, 0)
        );
        let m3 = make(MapKind::Wide, 3);
        assert_eq!(
            (water_in_column(&m3, 12), water_in_column(&m3, 13)),
            (20, 20)
        );
        let f5 = make(MapKind::Dynamic, 3);
        assert_eq!(
            (11..14)
                .map(|x| water_in_column(&f5, x))
                .collect::<Vec<_>>(),
            vec![20, 20, 20]
        );
        let wall: Vec<_> = (0..20).map(|y| f5.grid.get(Cell::new(14, y))).collect();
        assert!(wall[..7].iter().all(|&c| c == Class::Trap));
        assert!(wall[7..].iter().all(|&c| c == Class::Grass));
    }

    #[test]
    fn objects_are_counted_and_placed_on_grass_only() {
        for seed in 0..200 {
            for kind in MapKind::TRAINING {
                let i = make(kind, seed);
                assert_eq!(i.grid.count(Class::Stone), 10);
                assert_eq!(i.grid.count(Class::Trap), 10);
                assert_eq!(i.grid.count(Class::Resource), 1);
                assert_eq!(i.grid.get(i.start), Class::Grass);
                assert!(i.start.x < 12);
                let left_stones = (0..i.grid.len())
                    .map(|k| i.grid.cell(k))
                    .filter(|c| c.x < 12 && i.grid.get(*c) == Class::Stone)
                    .count();
                assert!(left_stones >= i.river_width as usize, "seed {seed}");
                // Nothing but water (and map 1's bridge) in the river columns.
                for y in 0..20 {
                    for x in 12..12 + i.river_width {
                        let c = i.grid.get(Cell::new(x, y));
                        assert!(
                            c == Class::Water
                                || (kind == MapKind::Bridged && y == 10 && c == Class::Grass)
                        );
                    }
                }
            }
            let f5 = make(MapKind::Dynamic, seed);
            assert_eq!(f5.grid.count(Class::Stone), 20);
            assert_eq!(f5.grid.count(Class::Trap), 10 + 7);
        }
    }

    #[test]
    fn same_seed_same_instance() {
        assert_eq!(make(MapKind::Wide, 42), make(MapKind::Wide, 42));
    }

    #[test]
    fn bad_configs_are_refused_with_the_reason() {
        let c = MapConfig {
            stones: 1,
            ..MapConfig::default()
        };
        let e = c.validate().unwrap_err();
        assert_eq!(
            e,
            MapError::TooFewStones {
                map: "map3",
                stones: 1,
                needed: 2
            }
        );
        assert_eq!(
            e.to_string(),
            "map3: 1 stones cannot bridge a river 2 cells wide"
        );
        let c = MapConfig {
            resource: Cell::new(13, 3),
            ..MapConfig::default()
        };
        assert!(matches!(
            c.validate(),
            Err(MapError::BadRiver { map: "map1", .. })
        ));
        let c = MapConfig {
            width: 5,
            ..MapConfig::default()
        };
        assert!(matches!(
            c.validate(),
            Err(MapError::Outside {
                what: "resource",
                ..
            })
        ));
        let c = MapConfig {
            traps: 300,
            ..MapConfig::default()
        };
        assert!(matches!(c.validate(), Err(MapError::TooCrowded { .. })));
    }

    #[test]
    fn custom_instances_find_their_resource_and_check_the_start() {
        let g = Grid::parse(&["..w.r", "....r"]).unwrap();
        let i = Instance::custom(g.clone(), Cell::new(0, 1)).unwrap();
        assert_eq!(
            (i.kind, i.resource, i.wall),
            (MapKind::Custom, Cell::new(4, 0), None)
        );
        assert_eq!(
            Instance::custom(g, Cell::new(5, 0))
                .unwrap_err()
                .to_string(),
            "the start (5, 0) is outside the 5x2 grid"
        );
        let none = Grid::parse(&["..w.."]).unwrap();
        assert_eq!(
            Instance::custom(none, Cell::new(0, 0)).unwrap_err(),
            MapError::NoResource
        );
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        assert_eq!(
            Instance::generate(MapKind::Custom, &MapConfig::default(), &mut rng).unwrap_err(),
            MapError::NotGenerated
        );
    }
}
