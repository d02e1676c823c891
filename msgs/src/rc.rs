//! Mirrors of the suite's own messages (package `rc_msgs`, defined in
//! `msgs/rc_msgs/msg/*.msg`; the constants here are the definitions' constants).

use serde::{Deserialize, Serialize};

use crate::standard::std_msgs::Header;

#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct ObjectGrid {
    pub header: Header,
    pub episode_id: u64,
    pub step: u32,
    pub version: u64,
    pub width: u16,
    pub height: u16,
    #[serde(with = "serde_bytes")]
    pub cells: Vec<u8>,
}

impl ObjectGrid {
    pub const GRASS: u8 = 0;
    pub const RESOURCE: u8 = 1;
    pub const STONE: u8 = 2;
    pub const WATER: u8 = 3;
    pub const TRAP: u8 = 4;
}

#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct AnimatState {
    pub header: Header,
    pub episode_id: u64,
    pub step: u32,
    pub seq: u32,
    pub phase: u8,
    pub x: u16,
    pub y: u16,
    pub underfoot: u8,
    pub carrying: bool,
    pub grid_version: u64,
}

impl AnimatState {
    pub const PHASE_ACT: u8 = 0;
    pub const PHASE_STEER: u8 = 1;
    pub const PHASE_MOVE: u8 = 2;
    pub const PHASE_WATER: u8 = 3;
}

#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Decision {
    pub header: Header,
    pub episode_id: u64,
    pub step: u32,
    pub seq: u32,
    pub action: i8,
    pub iota_resource: i8,
    pub iota_stone: i8,
    pub iota_water: i8,
    pub iota_trap: i8,
}

impl Decision {
    pub const PUT_DOWN: i8 = -1;
    pub const NONE: i8 = 0;
    pub const PICK_UP: i8 = 1;
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ActivityLandscape {
    pub header: Header,
    pub episode_id: u64,
    pub step: u32,
    pub seq: u32,
    pub grid_version: u64,
    pub width: u16,
    pub height: u16,
    pub activity: Vec<f64>,
}

#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct NextCell {
    pub header: Header,
    pub episode_id: u64,
    pub step: u32,
    pub seq: u32,
    pub x: u16,
    pub y: u16,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct EpisodeSpec {
    pub header: Header,
    pub episode_id: u64,
    pub map_kind: u8,
    pub map_seed: u64,
    pub width: u16,
    pub height: u16,
    #[serde(with = "serde_bytes")]
    pub cells: Vec<u8>,
    pub start_x: u16,
    pub start_y: u16,
    pub wall_trigger: u8,
    pub wall_trigger_value: u32,
    pub wall_column: u16,
    pub wall_top: u16,
    pub wall_length: u16,
    pub step_limit: u32,
    pub genome: Vec<f64>,
    pub hidden: u8,
    pub biases: bool,
    pub tie_seed: u64,
}

impl EpisodeSpec {
    pub const MAP_CUSTOM: u8 = 0;
    pub const MAP_BRIDGED: u8 = 1;
    pub const MAP_NARROW: u8 = 2;
    pub const MAP_WIDE: u8 = 3;
    pub const MAP_DYNAMIC: u8 = 4;
    pub const WALL_NONE: u8 = 0;
    pub const WALL_AFTER_BRIDGE_CELLS: u8 = 1;
    pub const WALL_AT_STEP: u8 = 2;
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct EpisodeEvent {
    pub kind: u8,
    pub step: u32,
    pub x: u16,
    pub y: u16,
}

impl EpisodeEvent {
    pub const PICKED_UP: u8 = 0;
    pub const PUT_DOWN: u8 = 1;
    pub const BRIDGED: u8 = 2;
    pub const WALL_MOVED: u8 = 3;
}

#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct EpisodeResult {
    pub header: Header,
    pub episode_id: u64,
    pub outcome: u8,
    pub steps: u32,
    pub bridges: u32,
    pub path_x: Vec<u16>,
    pub path_y: Vec<u16>,
    pub events: Vec<EpisodeEvent>,
    pub dropped: u32,
}

impl EpisodeResult {
    pub const SUCCESS: u8 = 0;
    pub const DROWNED: u8 = 1;
    pub const TRAPPED: u8 = 2;
    pub const TIMED_OUT: u8 = 3;
    pub const STALLED: u8 = 4;
}

#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct WindowStats {
    pub header: Header,
    pub seed: u64,
    pub window: u32,
    pub tournaments: u64,
    pub evaluations: u32,
    pub maps: Vec<String>,
    pub solved: Vec<u32>,
    pub solved_all: u32,
}
