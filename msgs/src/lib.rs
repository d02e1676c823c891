//! The suite's ROS 2 interfaces.
//!
//! Every definition exists once, as a `.msg` file under `msgs/` (the suite's own in
//! `rc_msgs/msg/`, the standard ones it uses in `std/`, copied from the ROS 2 Jazzy
//! interfaces). The Rust types here mirror them field for field, so that their CDR
//! bytes are the bytes a ROS 2 node would send; [`definitions`] serves the same text to
//! anything that needs a schema (bags, tests). [`contract`] holds the topic contract,
//! read from `msgs/topics.json`.
//!
//! No ROS client library is linked here: the types are plain serde structs, usable by
//! the pure libraries, the nodes and the bag tools alike.
//!
//! - [`rc`], [`standard`]: the mirrors of `rc_msgs` and of the standard messages.
//! - [`definitions`]: the `.msg` texts and the schema texts rosbag2 stores.
//! - [`cdr`]: payloads as DDS and rosbag2 carry them.
//! - [`contract`]: the topics, their types and QoS (`msgs/topics.json`).
//! - [`lockstep`]: the episode-id and request-number rules every node applies.
//! - [`lifecycle`]: ROS 2's managed-node state machine, as `rcl_lifecycle` has it.
//! - [`parameters`]: what each of a node's parameters means.
//! - [`type_hash`]: ROS 2's type hashes (RIHS01), from the `.msg` texts.
//!
//! ```
//! use rc_msgs::contract::Topic;
//! use rc_msgs::rc::NextCell;
//! use rc_msgs::cdr::{from_cdr, to_cdr};
//!
//! // The planner's answer: its topic and type as the contract gives them...
//! let spec = Topic::NextCell.spec();
//! assert_eq!(spec.name, "planner/next_cell");
//! assert_eq!(spec.type_name, "rc_msgs/msg/NextCell");
//! // ...and its bytes as a ROS 2 node sends them: the CDR little-endian header, then
//! // the fields (an empty header: stamp 0 0, frame_id "").
//! let answer = NextCell { episode_id: 7, step: 3, seq: 5, x: 2, y: 1, ..NextCell::default() };
//! let bytes = to_cdr(&answer)?;
//! assert_eq!(bytes[..4], [0, 1, 0, 0]);
//! assert_eq!(bytes.len(), 4 + 8 + 4 + 4 + 8 + 4 + 4 + 2 + 2);
//! assert_eq!(from_cdr::<NextCell>(&bytes)?, answer);
//! # Ok::<(), rc_msgs::cdr::CdrError>(())
//! ```

#![warn(missing_docs)]

pub mod cdr;
pub mod contract;
pub mod definitions;
pub mod lifecycle;
pub mod lockstep;
pub mod parameters;
// The mirrors' fields and constants are the `.msg` definitions' (one text, in `msgs/`,
// which docs/inspect-a-bag.md explains); their docs are the definitions.
#[allow(missing_docs)]
pub mod rc;
#[allow(missing_docs)]
pub mod standard;
pub mod type_hash;

/// A Rust type that mirrors one ROS 2 message definition.
pub trait Message: serde::Serialize + serde::de::DeserializeOwned + Clone + Send + 'static {
    /// Its ROS 2 type (`pkg/msg/Type`).
    const TYPE: definitions::MessageType;
}

/// Declares the ROS type of each Rust mirror.
macro_rules! message_types {
    ($($ty:ty => $pkg:literal / $name:literal),* $(,)?) => {
        $(impl $crate::Message for $ty {
            const TYPE: $crate::definitions::MessageType = $crate::definitions::MessageType::new($pkg, $name);
        })*
        /// The ROS types that have a Rust mirror here.
        pub const MIRRORED: &[$crate::definitions::MessageType] = &[$($crate::definitions::MessageType::new($pkg, $name)),*];
    };
}

message_types! {
    standard::builtin_interfaces::Time => "builtin_interfaces" / "Time",
    standard::builtin_interfaces::Duration => "builtin_interfaces" / "Duration",
    standard::std_msgs::Header => "std_msgs" / "Header",
    standard::std_msgs::ColorRGBA => "std_msgs" / "ColorRGBA",
    standard::geometry_msgs::Point => "geometry_msgs" / "Point",
    standard::geometry_msgs::Quaternion => "geometry_msgs" / "Quaternion",
    standard::geometry_msgs::Pose => "geometry_msgs" / "Pose",
    standard::geometry_msgs::PoseStamped => "geometry_msgs" / "PoseStamped",
    standard::geometry_msgs::Vector3 => "geometry_msgs" / "Vector3",
    standard::geometry_msgs::Transform => "geometry_msgs" / "Transform",
    standard::geometry_msgs::TransformStamped => "geometry_msgs" / "TransformStamped",
    standard::tf2_msgs::TFMessage => "tf2_msgs" / "TFMessage",
    standard::nav_msgs::MapMetaData => "nav_msgs" / "MapMetaData",
    standard::nav_msgs::OccupancyGrid => "nav_msgs" / "OccupancyGrid",
    standard::nav_msgs::Path => "nav_msgs" / "Path",
    standard::map_msgs::OccupancyGridUpdate => "map_msgs" / "OccupancyGridUpdate",
    standard::rosgraph_msgs::Clock => "rosgraph_msgs" / "Clock",
    standard::bond::Status => "bond" / "Status",
    standard::lifecycle_msgs::State => "lifecycle_msgs" / "State",
    standard::lifecycle_msgs::Transition => "lifecycle_msgs" / "Transition",
    standard::lifecycle_msgs::TransitionDescription => "lifecycle_msgs" / "TransitionDescription",
    standard::lifecycle_msgs::TransitionEvent => "lifecycle_msgs" / "TransitionEvent",
    standard::type_description_interfaces::FieldType => "type_description_interfaces" / "FieldType",
    standard::type_description_interfaces::Field => "type_description_interfaces" / "Field",
    standard::type_description_interfaces::IndividualTypeDescription => "type_description_interfaces" / "IndividualTypeDescription",
    standard::type_description_interfaces::TypeDescription => "type_description_interfaces" / "TypeDescription",
    standard::type_description_interfaces::TypeSource => "type_description_interfaces" / "TypeSource",
    standard::type_description_interfaces::KeyValue => "type_description_interfaces" / "KeyValue",
    standard::sensor_msgs::CompressedImage => "sensor_msgs" / "CompressedImage",
    standard::visualization_msgs::Marker => "visualization_msgs" / "Marker",
    standard::visualization_msgs::MarkerArray => "visualization_msgs" / "MarkerArray",
    standard::visualization_msgs::UVCoordinate => "visualization_msgs" / "UVCoordinate",
    standard::visualization_msgs::MeshFile => "visualization_msgs" / "MeshFile",
    rc::ObjectGrid => "rc_msgs" / "ObjectGrid",
    rc::AnimatState => "rc_msgs" / "AnimatState",
    rc::Decision => "rc_msgs" / "Decision",
    rc::ActivityLandscape => "rc_msgs" / "ActivityLandscape",
    rc::NextCell => "rc_msgs" / "NextCell",
    rc::EpisodeSpec => "rc_msgs" / "EpisodeSpec",
    rc::EpisodeEvent => "rc_msgs" / "EpisodeEvent",
    rc::EpisodeResult => "rc_msgs" / "EpisodeResult",
    rc::WindowStats => "rc_msgs" / "WindowStats",
}
