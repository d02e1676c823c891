//! The world's types on the wire (`rc_msgs`): classes, instances as episode specs,
//! outcomes and events. Every conversion from a message checks what it reads, because
//! messages come from outside.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rc_msgs::rc::{EpisodeEvent, EpisodeResult, EpisodeSpec, ObjectGrid};
use thiserror::Error;

use rc_lattice::Cell;

use rc_core::{Class, Grid};

use rc_world::{Event, Outcome};
use rc_world::{Instance, MapConfig, MapError, MapKind, Wall, WallTrigger};

/// Why a message does not make a world's value: each names the field and what was wrong.
#[derive(Debug, Error, PartialEq)]
pub enum WireError {
    /// A `map_kind` code that is no map.
    #[error("map_kind {0} is not a map (0 custom, 1-3 training maps, 4 the Fig. 5 map)")]
    MapKind(u8),
    /// A custom map without its cells.
    #[error("map_kind 0 (custom) needs the cells")]
    CustomWithoutCells,
    /// Cells that do not fill the grid.
    #[error("{what}: {len} cells for a {width}x{height} grid")]
    Size {
        /// Which message's cells.
        what: &'static str,
        /// How many there were.
        len: usize,
        /// The grid's width.
        width: u16,
        /// The grid's height.
        height: u16,
    },
    /// A cell whose class code is no class.
    #[error("{what}: cell {index} has class {value}, not 0-4")]
    Class {
        /// Which message's cells.
        what: &'static str,
        /// The cell's index, row-major.
        index: usize,
        /// Its code.
        value: u8,
    },
    /// A `wall_trigger` code that is no trigger.
    #[error("wall_trigger {0} is not 0 (none), 1 (after bridge cells) or 2 (at step)")]
    WallTrigger(u8),
    /// A wall that leaves the grid.
    #[error("the wall (column {column}, rows {top}..{end}) is outside the grid")]
    WallOutside {
        /// Its column.
        column: u16,
        /// Its top row.
        top: u16,
        /// The row below its end.
        end: u32,
    },
    /// A map the world's rules refuse (no resource, the start on water, ...).
    #[error(transparent)]
    Map(#[from] MapError),
    /// A genome weight that is NaN or infinite.
    #[error("genome weight {index} is {value}, not a finite number")]
    GenomeWeight {
        /// Its index.
        index: usize,
        /// Its value.
        value: f64,
    },
    /// A genome whose length is not its shape's.
    #[error("genome has {len} weights; {hidden} hidden neurons{with} need {expected}")]
    GenomeLength {
        /// Its length.
        len: usize,
        /// The spec's hidden neurons.
        hidden: u8,
        /// " with biases", or "".
        with: &'static str,
        /// The shape's number of weights.
        expected: usize,
    },
    /// A genome with no hidden neurons.
    #[error("hidden = 0: the decision network needs at least one hidden neuron")]
    NoHidden,
}

/// The number of weights a spec's genome has for `hidden` neurons (and biases): the
/// decision network's own layout.
pub fn genome_len(hidden: u8, biases: bool) -> usize {
    rc_decision::NetworkShape {
        hidden: hidden as usize,
        biases,
    }
    .weights()
}

/// Whether every node of the suite can take this spec: the same check in each, so that
/// a spec one node refuses does not start an episode in the others (which would leave
/// them on an episode the world never plays). Generated instances are checked by their
/// map kind only: the world's map parameters were validated when it started.
pub fn check_spec(spec: &EpisodeSpec) -> Result<(), WireError> {
    check_genome(spec)?;
    if spec.cells.is_empty() {
        return match map_kind(spec.map_kind)? {
            MapKind::Custom => Err(WireError::CustomWithoutCells),
            _ => Ok(()),
        };
    }
    instance_from_spec(spec, &MapConfig::default()).map(|_| ())
}

/// [`check_spec`] as a node reports it: a refused spec is dropped as invalid, with the
/// reason.
pub fn admit_spec(spec: &EpisodeSpec) -> Result<(), rc_msgs::lockstep::Dropped> {
    check_spec(spec).map_err(|e| {
        rc_msgs::lockstep::Dropped::new(
            rc_msgs::lockstep::DropReason::Invalid,
            format!("spec {}: {e}", spec.episode_id),
        )
    })
}

/// The genome part of [`check_spec`] (an empty genome means the decision node's own).
pub fn check_genome(spec: &EpisodeSpec) -> Result<(), WireError> {
    if !spec.genome.is_empty() {
        if spec.hidden == 0 {
            return Err(WireError::NoHidden);
        }
        if let Some((index, &value)) = spec.genome.iter().enumerate().find(|(_, w)| !w.is_finite())
        {
            return Err(WireError::GenomeWeight { index, value });
        }
        let expected = genome_len(spec.hidden, spec.biases);
        if spec.genome.len() != expected {
            return Err(WireError::GenomeLength {
                len: spec.genome.len(),
                hidden: spec.hidden,
                with: if spec.biases { " with biases" } else { "" },
                expected,
            });
        }
    }
    Ok(())
}

/// A map kind's code in `EpisodeSpec.map_kind`.
pub fn map_kind_code(kind: MapKind) -> u8 {
    match kind {
        MapKind::Custom => EpisodeSpec::MAP_CUSTOM,
        MapKind::Bridged => EpisodeSpec::MAP_BRIDGED,
        MapKind::Narrow => EpisodeSpec::MAP_NARROW,
        MapKind::Wide => EpisodeSpec::MAP_WIDE,
        MapKind::Dynamic => EpisodeSpec::MAP_DYNAMIC,
    }
}

/// The map kind of an `EpisodeSpec.map_kind` code.
pub fn map_kind(code: u8) -> Result<MapKind, WireError> {
    Ok(match code {
        EpisodeSpec::MAP_CUSTOM => MapKind::Custom,
        EpisodeSpec::MAP_BRIDGED => MapKind::Bridged,
        EpisodeSpec::MAP_NARROW => MapKind::Narrow,
        EpisodeSpec::MAP_WIDE => MapKind::Wide,
        EpisodeSpec::MAP_DYNAMIC => MapKind::Dynamic,
        c => return Err(WireError::MapKind(c)),
    })
}

/// Classes by their `ObjectGrid` code (the enum order, tested).
pub fn class_code(c: Class) -> u8 {
    c.index() as u8
}

/// A grid from its wire form.
pub fn grid_from_cells(
    what: &'static str,
    width: u16,
    height: u16,
    cells: &[u8],
) -> Result<Grid, WireError> {
    if cells.len() != width as usize * height as usize || cells.is_empty() {
        return Err(WireError::Size {
            what,
            len: cells.len(),
            width,
            height,
        });
    }
    let classes = cells
        .iter()
        .enumerate()
        .map(|(index, &value)| {
            Class::from_index(value as usize).ok_or(WireError::Class { what, index, value })
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok(Grid::from_cells(width, height, classes).map_err(MapError::from)?)
}

/// A grid's cells as class codes, row-major (`ObjectGrid.cells`, `EpisodeSpec.cells`).
pub fn cells_of(grid: &Grid) -> Vec<u8> {
    grid.cells().iter().map(|&c| class_code(c)).collect()
}

/// A grid as an `ObjectGrid` (episode, step and version for the caller to set).
pub fn object_grid(grid: &Grid) -> ObjectGrid {
    ObjectGrid {
        width: grid.width(),
        height: grid.height(),
        cells: cells_of(grid),
        ..ObjectGrid::default()
    }
}

/// A spec's instance: given whole, or generated from its map kind and seed with
/// `config` (the world's map parameters).
pub fn instance_from_spec(spec: &EpisodeSpec, config: &MapConfig) -> Result<Instance, WireError> {
    let kind = map_kind(spec.map_kind)?;
    if spec.cells.is_empty() {
        if kind == MapKind::Custom {
            return Err(WireError::CustomWithoutCells);
        }
        let mut rng = ChaCha8Rng::seed_from_u64(spec.map_seed);
        return Ok(Instance::generate(kind, config, &mut rng)?);
    }
    let grid = grid_from_cells("EpisodeSpec.cells", spec.width, spec.height, &spec.cells)?;
    let mut instance = Instance::custom(grid, Cell::new(spec.start_x, spec.start_y))?;
    instance.kind = kind;
    let trigger = match spec.wall_trigger {
        EpisodeSpec::WALL_NONE => None,
        EpisodeSpec::WALL_AFTER_BRIDGE_CELLS => {
            Some(WallTrigger::AfterBridgeCells(spec.wall_trigger_value))
        }
        EpisodeSpec::WALL_AT_STEP => Some(WallTrigger::AtStep(spec.wall_trigger_value)),
        t => return Err(WireError::WallTrigger(t)),
    };
    if let Some(trigger) = trigger {
        let end = spec.wall_top as u32 + spec.wall_length as u32;
        if spec.wall_column >= spec.width || end > spec.height as u32 || spec.wall_length == 0 {
            return Err(WireError::WallOutside {
                column: spec.wall_column,
                top: spec.wall_top,
                end,
            });
        }
        instance.wall = Some(Wall {
            column: spec.wall_column,
            top: spec.wall_top,
            length: spec.wall_length,
            trigger,
        });
    }
    Ok(instance)
}

/// The spec that carries `instance` whole (the genome fields left empty).
pub fn spec_of_instance(instance: &Instance) -> EpisodeSpec {
    let (wall_trigger, wall_trigger_value) = match instance.wall.map(|w| w.trigger) {
        None => (EpisodeSpec::WALL_NONE, 0),
        Some(WallTrigger::AfterBridgeCells(n)) => (EpisodeSpec::WALL_AFTER_BRIDGE_CELLS, n),
        Some(WallTrigger::AtStep(n)) => (EpisodeSpec::WALL_AT_STEP, n),
    };
    let wall = instance.wall;
    EpisodeSpec {
        map_kind: map_kind_code(instance.kind),
        width: instance.grid.width(),
        height: instance.grid.height(),
        cells: cells_of(&instance.grid),
        start_x: instance.start.x,
        start_y: instance.start.y,
        wall_trigger,
        wall_trigger_value,
        wall_column: wall.map_or(0, |w| w.column),
        wall_top: wall.map_or(0, |w| w.top),
        wall_length: wall.map_or(0, |w| w.length),
        ..EpisodeSpec::default()
    }
}

/// An outcome's code in `EpisodeResult.outcome`.
pub fn outcome_code(o: Outcome) -> u8 {
    match o {
        Outcome::Success => EpisodeResult::SUCCESS,
        Outcome::Drowned => EpisodeResult::DROWNED,
        Outcome::Trapped => EpisodeResult::TRAPPED,
        Outcome::TimedOut => EpisodeResult::TIMED_OUT,
        Outcome::Stalled => EpisodeResult::STALLED,
    }
}

/// The outcome of an `EpisodeResult.outcome` code (`None` for an unknown code).
pub fn outcome(code: u8) -> Option<Outcome> {
    Some(match code {
        EpisodeResult::SUCCESS => Outcome::Success,
        EpisodeResult::DROWNED => Outcome::Drowned,
        EpisodeResult::TRAPPED => Outcome::Trapped,
        EpisodeResult::TIMED_OUT => Outcome::TimedOut,
        EpisodeResult::STALLED => Outcome::Stalled,
        _ => return None,
    })
}

/// An episode event as its message.
pub fn event_msg(e: &Event) -> EpisodeEvent {
    let (kind, step, x, y) = match *e {
        Event::PickedUp { step, cell } => (EpisodeEvent::PICKED_UP, step, cell.x, cell.y),
        Event::PutDown { step, cell } => (EpisodeEvent::PUT_DOWN, step, cell.x, cell.y),
        Event::Bridged { step, cell } => (EpisodeEvent::BRIDGED, step, cell.x, cell.y),
        // The wall's column is not in the event; the world fills it in.
        Event::WallMoved { step, top } => (EpisodeEvent::WALL_MOVED, step, 0, top),
    };
    EpisodeEvent { kind, step, x, y }
}

/// The event an `EpisodeEvent` carries (`None` for an unknown kind).
pub fn event(m: &EpisodeEvent) -> Option<Event> {
    let cell = Cell::new(m.x, m.y);
    Some(match m.kind {
        EpisodeEvent::PICKED_UP => Event::PickedUp { step: m.step, cell },
        EpisodeEvent::PUT_DOWN => Event::PutDown { step: m.step, cell },
        EpisodeEvent::BRIDGED => Event::Bridged { step: m.step, cell },
        EpisodeEvent::WALL_MOVED => Event::WallMoved {
            step: m.step,
            top: m.y,
        },
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn class_codes_are_the_definitions_constants() {
        assert_eq!(class_code(Class::Grass), ObjectGrid::GRASS);
        assert_eq!(class_code(Class::Resource), ObjectGrid::RESOURCE);
        assert_eq!(class_code(Class::Stone), ObjectGrid::STONE);
        assert_eq!(class_code(Class::Water), ObjectGrid::WATER);
        assert_eq!(class_code(Class::Trap), ObjectGrid::TRAP);
    }

    #[test]
    fn an_instance_survives_the_wire() {
        let config = MapConfig::default();
        for (kind, seed) in [(MapKind::Wide, 4u64), (MapKind::Dynamic, 9)] {
            let spec = EpisodeSpec {
                map_kind: map_kind_code(kind),
                map_seed: seed,
                ..EpisodeSpec::default()
            };
            let generated = instance_from_spec(&spec, &config).unwrap();
            let mut rng = ChaCha8Rng::seed_from_u64(seed);
            let direct = Instance::generate(kind, &config, &mut rng).unwrap();
            assert_eq!(generated, direct);
            let whole = instance_from_spec(&spec_of_instance(&direct), &config).unwrap();
            assert_eq!(whole.grid, direct.grid);
            assert_eq!(
                (whole.start, whole.wall, whole.kind),
                (direct.start, direct.wall, kind)
            );
        }
    }

    #[test]
    fn bad_specs_are_refused_with_a_reason() {
        let config = MapConfig::default();
        let bad = |f: &dyn Fn(&mut EpisodeSpec)| {
            let mut rng = ChaCha8Rng::seed_from_u64(1);
            let mut s =
                spec_of_instance(&Instance::generate(MapKind::Narrow, &config, &mut rng).unwrap());
            f(&mut s);
            instance_from_spec(&s, &config).unwrap_err()
        };
        assert_eq!(bad(&|s| s.map_kind = 9), WireError::MapKind(9));
        assert!(matches!(
            bad(&|s| {
                s.cells.pop();
            }),
            WireError::Size { len: 399, .. }
        ));
        assert!(matches!(
            bad(&|s| s.cells[5] = 7),
            WireError::Class {
                index: 5,
                value: 7,
                ..
            }
        ));
        assert!(matches!(
            bad(&|s| s.start_x = 20),
            WireError::Map(MapError::StartOutside { .. })
        ));
        assert_eq!(bad(&|s| s.wall_trigger = 3), WireError::WallTrigger(3));
        assert!(matches!(
            bad(&|s| {
                s.wall_trigger = 2;
                s.wall_top = 15;
                s.wall_length = 7;
            }),
            WireError::WallOutside { end: 22, .. }
        ));
        assert!(matches!(
            bad(&|s| {
                s.width = 0;
                s.height = 0;
                s.cells.clear();
                s.map_kind = 0;
            }),
            WireError::CustomWithoutCells
        ));
    }
}
