//! Mirrors of the standard ROS 2 (Jazzy) messages the suite uses; their definitions are
//! the `.msg` files under `msgs/std/`.

pub mod builtin_interfaces {
    use serde::{Deserialize, Serialize};

    #[derive(
        Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize,
    )]
    pub struct Time {
        pub sec: i32,
        pub nanosec: u32,
    }

    impl Time {
        /// Nanoseconds since the epoch; saturates outside the representable range.
        pub fn from_nanos(nanos: i64) -> Time {
            let sec = nanos.div_euclid(1_000_000_000);
            let nanosec = nanos.rem_euclid(1_000_000_000) as u32;
            match i32::try_from(sec) {
                Ok(sec) => Time { sec, nanosec },
                Err(_) if sec < 0 => Time {
                    sec: i32::MIN,
                    nanosec: 0,
                },
                Err(_) => Time {
                    sec: i32::MAX,
                    nanosec: 999_999_999,
                },
            }
        }

        pub fn to_nanos(self) -> i64 {
            i64::from(self.sec) * 1_000_000_000 + i64::from(self.nanosec)
        }
    }

    #[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
    pub struct Duration {
        pub sec: i32,
        pub nanosec: u32,
    }
}

pub mod std_msgs {
    use serde::{Deserialize, Serialize};

    use super::builtin_interfaces::Time;

    #[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
    pub struct Header {
        pub stamp: Time,
        pub frame_id: String,
    }

    #[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
    pub struct ColorRGBA {
        pub r: f32,
        pub g: f32,
        pub b: f32,
        pub a: f32,
    }
}

pub mod geometry_msgs {
    use serde::{Deserialize, Serialize};

    use super::std_msgs::Header;

    #[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
    pub struct Point {
        pub x: f64,
        pub y: f64,
        pub z: f64,
    }

    #[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
    pub struct Quaternion {
        pub x: f64,
        pub y: f64,
        pub z: f64,
        pub w: f64,
    }

    impl Default for Quaternion {
        /// The identity rotation (the definition's default `w = 1`).
        fn default() -> Self {
            Quaternion {
                x: 0.0,
                y: 0.0,
                z: 0.0,
                w: 1.0,
            }
        }
    }

    #[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
    pub struct Pose {
        pub position: Point,
        pub orientation: Quaternion,
    }

    #[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
    pub struct PoseStamped {
        pub header: Header,
        pub pose: Pose,
    }

    #[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
    pub struct Vector3 {
        pub x: f64,
        pub y: f64,
        pub z: f64,
    }

    #[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
    pub struct Transform {
        pub translation: Vector3,
        pub rotation: Quaternion,
    }

    #[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
    pub struct TransformStamped {
        pub header: Header,
        pub child_frame_id: String,
        pub transform: Transform,
    }
}

/// `tf2_msgs`: the transforms on `/tf` and `/tf_static`.
pub mod tf2_msgs {
    use serde::{Deserialize, Serialize};

    use super::geometry_msgs::TransformStamped;

    /// The topics of moving and of fixed transforms (absolute: TF is one tree per
    /// robot, and nav2 remaps these for namespaced robots).
    pub const TF: &str = "/tf";
    pub const TF_STATIC: &str = "/tf_static";

    #[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
    pub struct TFMessage {
        pub transforms: Vec<TransformStamped>,
    }
}

pub mod nav_msgs {
    use serde::{Deserialize, Serialize};

    use super::builtin_interfaces::Time;
    use super::geometry_msgs::{Pose, PoseStamped};
    use super::std_msgs::Header;

    #[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
    pub struct MapMetaData {
        pub map_load_time: Time,
        /// Metres per cell.
        pub resolution: f32,
        pub width: u32,
        pub height: u32,
        /// The pose of cell (0, 0)'s corner in the map frame.
        pub origin: Pose,
    }

    /// Occupancy in percent (0 free, 100 occupied, -1 unknown), row-major from the
    /// origin (which is the bottom-left corner when drawn with y up).
    #[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
    pub struct OccupancyGrid {
        pub header: Header,
        pub info: MapMetaData,
        pub data: Vec<i8>,
    }

    #[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
    pub struct Path {
        pub header: Header,
        pub poses: Vec<PoseStamped>,
    }
}

pub mod map_msgs {
    use serde::{Deserialize, Serialize};

    use super::std_msgs::Header;

    /// A rectangle of new occupancy values for a map already sent: `width` x `height`
    /// cells from cell (`x`, `y`), row-major (nav2's costmaps publish these on
    /// `<costmap>/costmap_updates` between full maps).
    #[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
    pub struct OccupancyGridUpdate {
        pub header: Header,
        pub x: i32,
        pub y: i32,
        pub width: u32,
        pub height: u32,
        pub data: Vec<i8>,
    }
}

pub mod rosgraph_msgs {
    use serde::{Deserialize, Serialize};

    use super::builtin_interfaces::Time;

    #[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
    pub struct Clock {
        pub clock: Time,
    }
}

pub mod sensor_msgs {
    use serde::{Deserialize, Serialize};

    use super::std_msgs::Header;

    #[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
    pub struct CompressedImage {
        pub header: Header,
        pub format: String,
        #[serde(with = "serde_bytes")]
        pub data: Vec<u8>,
    }
}

pub mod visualization_msgs {
    use serde::{Deserialize, Serialize};

    use super::builtin_interfaces::Duration;
    use super::geometry_msgs::{Point, Pose, Vector3};
    use super::sensor_msgs::CompressedImage;
    use super::std_msgs::{ColorRGBA, Header};

    #[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
    pub struct UVCoordinate {
        pub u: f32,
        pub v: f32,
    }

    #[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
    pub struct MeshFile {
        pub filename: String,
        #[serde(with = "serde_bytes")]
        pub data: Vec<u8>,
    }

    /// The Jazzy layout (with texture and mesh_file; Humble's lacks them).
    #[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
    pub struct Marker {
        pub header: Header,
        pub ns: String,
        pub id: i32,
        #[serde(rename = "type")]
        pub type_: i32,
        pub action: i32,
        pub pose: Pose,
        pub scale: Vector3,
        pub color: ColorRGBA,
        pub lifetime: Duration,
        pub frame_locked: bool,
        pub points: Vec<Point>,
        pub colors: Vec<ColorRGBA>,
        pub texture_resource: String,
        pub texture: CompressedImage,
        pub uv_coordinates: Vec<UVCoordinate>,
        pub text: String,
        pub mesh_resource: String,
        pub mesh_file: MeshFile,
        pub mesh_use_embedded_materials: bool,
    }

    impl Marker {
        pub const CUBE: i32 = 1;
        pub const SPHERE: i32 = 2;
        pub const LINE_STRIP: i32 = 4;
        pub const ADD: i32 = 0;
        pub const DELETEALL: i32 = 3;
    }

    #[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
    pub struct MarkerArray {
        pub markers: Vec<Marker>,
    }
}

pub mod lifecycle_msgs;
pub mod type_description_interfaces;

/// `bond` (bond_core): the heartbeats by which nav2's lifecycle_manager watches its
/// servers.
pub mod bond {
    use serde::{Deserialize, Serialize};

    use super::std_msgs::Header;

    /// The topic both sides of a bond publish on, relative to the namespace.
    pub const TOPIC: &str = "bond";

    #[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
    pub struct Status {
        pub header: Header,
        /// The bond's id: nav2 names it after the server node.
        pub id: String,
        /// This side's own id, new for each bond it forms.
        pub instance_id: String,
        pub active: bool,
        pub heartbeat_timeout: f32,
        pub heartbeat_period: f32,
    }

    /// nav2's servers' heartbeat timeout (nav2_util's LifecycleNode::createBond).
    pub const SERVER_HEARTBEAT_TIMEOUT: f32 = 4.0;
}

/// nav2's planner interface (Jazzy): the `nav2_msgs/action/ComputePathToPose` and
/// `ComputePathThroughPoses` actions, defined in `msgs/std/nav2_msgs/action/`.
pub mod nav2_msgs {
    use serde::{Deserialize, Serialize};

    use super::builtin_interfaces::Duration;
    use super::geometry_msgs::PoseStamped;
    use super::nav_msgs::Path;

    /// The action's type name.
    pub const COMPUTE_PATH_TO_POSE: (&str, &str) = ("nav2_msgs", "ComputePathToPose");
    /// nav2's planner server's name for it, relative (so `/compute_path_to_pose` in the
    /// root namespace).
    pub const COMPUTE_PATH_TO_POSE_NAME: &str = "compute_path_to_pose";

    #[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
    pub struct ComputePathToPoseGoal {
        pub goal: PoseStamped,
        pub start: PoseStamped,
        pub planner_id: String,
        /// If false, plan from the robot's current pose instead of `start`.
        pub use_start: bool,
    }

    #[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
    pub struct ComputePathToPoseResult {
        pub path: Path,
        pub planning_time: Duration,
        pub error_code: u16,
        pub error_msg: String,
    }

    impl ComputePathToPoseResult {
        pub const NONE: u16 = 0;
        pub const UNKNOWN: u16 = 200;
        pub const INVALID_PLANNER: u16 = 201;
        pub const TF_ERROR: u16 = 202;
        pub const START_OUTSIDE_MAP: u16 = 203;
        pub const GOAL_OUTSIDE_MAP: u16 = 204;
        pub const START_OCCUPIED: u16 = 205;
        pub const GOAL_OCCUPIED: u16 = 206;
        pub const TIMEOUT: u16 = 207;
        pub const NO_VALID_PATH: u16 = 208;
    }

    /// The feedback has no fields; rosidl gives an empty structure this one byte.
    #[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
    pub struct ComputePathToPoseFeedback {
        pub structure_needs_at_least_one_member: u8,
    }

    /// The action's definition text.
    pub const COMPUTE_PATH_TO_POSE_ACTION: &str =
        include_str!("../std/nav2_msgs/action/ComputePathToPose.action");

    /// The waypoints action's type name.
    pub const COMPUTE_PATH_THROUGH_POSES: (&str, &str) = ("nav2_msgs", "ComputePathThroughPoses");
    /// nav2's planner server's name for it, relative.
    pub const COMPUTE_PATH_THROUGH_POSES_NAME: &str = "compute_path_through_poses";

    #[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
    pub struct ComputePathThroughPosesGoal {
        pub goals: Vec<PoseStamped>,
        pub start: PoseStamped,
        pub planner_id: String,
        /// If false, plan from the robot's current pose instead of `start`.
        pub use_start: bool,
    }

    /// The fields of [`ComputePathToPoseResult`], under codes of their own (300 up).
    #[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
    pub struct ComputePathThroughPosesResult {
        pub path: Path,
        pub planning_time: Duration,
        pub error_code: u16,
        pub error_msg: String,
    }

    impl ComputePathThroughPosesResult {
        pub const NONE: u16 = 0;
        pub const UNKNOWN: u16 = 300;
        pub const INVALID_PLANNER: u16 = 301;
        pub const TF_ERROR: u16 = 302;
        pub const START_OUTSIDE_MAP: u16 = 303;
        pub const GOAL_OUTSIDE_MAP: u16 = 304;
        pub const START_OCCUPIED: u16 = 305;
        pub const GOAL_OCCUPIED: u16 = 306;
        pub const TIMEOUT: u16 = 307;
        pub const NO_VALID_PATH: u16 = 308;
        pub const NO_VIAPOINTS_GIVEN: u16 = 309;

        /// This action's code for `ComputePathToPose`'s `code`: the same error 100 up
        /// (nav2 lists them in the same order).
        pub fn code_of(code: u16) -> u16 {
            match code {
                ComputePathToPoseResult::NONE => Self::NONE,
                c => c + 100,
            }
        }
    }

    /// No fields, as [`ComputePathToPoseFeedback`].
    pub type ComputePathThroughPosesFeedback = ComputePathToPoseFeedback;

    /// The waypoints action's definition text.
    pub const COMPUTE_PATH_THROUGH_POSES_ACTION: &str =
        include_str!("../std/nav2_msgs/action/ComputePathThroughPoses.action");

    #[cfg(test)]
    mod tests {
        use super::*;

        /// Field names of one section of the `.action` text, in order.
        fn fields(section: &str) -> Vec<String> {
            section
                .lines()
                .map(|l| l.split('#').next().unwrap_or("").trim())
                .filter(|l| !l.is_empty() && !l.contains('='))
                .map(|l| l.split_whitespace().nth(1).unwrap().to_string())
                .collect()
        }

        fn keys<T: Serialize + Default>() -> Vec<String> {
            match serde_json::to_value(T::default()).unwrap() {
                serde_json::Value::Object(m) => m.keys().cloned().collect(),
                _ => unreachable!(),
            }
        }

        #[test]
        fn the_mirror_has_the_definitions_fields_and_error_codes() {
            let parts: Vec<&str> = COMPUTE_PATH_TO_POSE_ACTION.split("---").collect();
            assert_eq!(parts.len(), 3);
            assert_eq!(fields(parts[0]), keys::<ComputePathToPoseGoal>());
            assert_eq!(fields(parts[1]), keys::<ComputePathToPoseResult>());
            assert!(fields(parts[2]).is_empty());
            let codes: Vec<(String, u16)> = parts[1]
                .lines()
                .filter_map(|l| l.strip_prefix("uint16 "))
                .filter_map(|l| l.split_once('='))
                .map(|(n, v)| (n.to_string(), v.trim().parse().unwrap()))
                .collect();
            type R = ComputePathToPoseResult;
            let ours = [
                ("NONE", R::NONE),
                ("UNKNOWN", R::UNKNOWN),
                ("INVALID_PLANNER", R::INVALID_PLANNER),
                ("TF_ERROR", R::TF_ERROR),
                ("START_OUTSIDE_MAP", R::START_OUTSIDE_MAP),
                ("GOAL_OUTSIDE_MAP", R::GOAL_OUTSIDE_MAP),
                ("START_OCCUPIED", R::START_OCCUPIED),
                ("GOAL_OCCUPIED", R::GOAL_OCCUPIED),
                ("TIMEOUT", R::TIMEOUT),
                ("NO_VALID_PATH", R::NO_VALID_PATH),
            ];
            let ours: Vec<(String, u16)> = ours.iter().map(|&(n, v)| (n.to_string(), v)).collect();
            assert_eq!(codes, ours);
        }

        #[test]
        fn the_waypoints_mirror_has_its_fields_and_codes() {
            let parts: Vec<&str> = COMPUTE_PATH_THROUGH_POSES_ACTION.split("---").collect();
            assert_eq!(parts.len(), 3);
            assert_eq!(fields(parts[0]), keys::<ComputePathThroughPosesGoal>());
            assert_eq!(fields(parts[1]), keys::<ComputePathThroughPosesResult>());
            let codes: Vec<(String, u16)> = parts[1]
                .lines()
                .filter_map(|l| l.strip_prefix("uint16 "))
                .filter_map(|l| l.split_once('='))
                .map(|(n, v)| (n.to_string(), v.trim().parse().unwrap()))
                .collect();
            type T = ComputePathThroughPosesResult;
            type P = ComputePathToPoseResult;
            // Each ComputePathToPose code maps to the code of the same name.
            for (name, to_pose) in [
                ("NONE", P::NONE),
                ("UNKNOWN", P::UNKNOWN),
                ("INVALID_PLANNER", P::INVALID_PLANNER),
                ("TF_ERROR", P::TF_ERROR),
                ("START_OUTSIDE_MAP", P::START_OUTSIDE_MAP),
                ("GOAL_OUTSIDE_MAP", P::GOAL_OUTSIDE_MAP),
                ("START_OCCUPIED", P::START_OCCUPIED),
                ("GOAL_OCCUPIED", P::GOAL_OCCUPIED),
                ("TIMEOUT", P::TIMEOUT),
                ("NO_VALID_PATH", P::NO_VALID_PATH),
            ] {
                let listed = codes.iter().find(|(n, _)| n == name).unwrap().1;
                assert_eq!(T::code_of(to_pose), listed, "{name}");
            }
            assert_eq!(
                codes.last(),
                Some(&("NO_VIAPOINTS_GIVEN".to_string(), T::NO_VIAPOINTS_GIVEN))
            );
            assert_eq!(codes.len(), 11);
        }
    }
}
