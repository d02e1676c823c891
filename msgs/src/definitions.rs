//! The `.msg` text of every type, as written in `msgs/`, and the full schema text (the
//! type's definition followed by every definition it depends on) that rosbag2 stores.

use std::fmt;

/// A ROS 2 message type name: package and type.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct MessageType {
    /// The package, e.g. `nav_msgs`.
    pub package: &'static str,
    /// The type's name in it, e.g. `OccupancyGrid`.
    pub name: &'static str,
}

impl MessageType {
    /// `package/msg/name`.
    pub const fn new(package: &'static str, name: &'static str) -> MessageType {
        MessageType { package, name }
    }

    /// The name DDS carries: `pkg::msg::dds_::Type_`.
    pub fn dds_name(&self) -> String {
        format!("{}::msg::dds_::{}_", self.package, self.name)
    }

    /// The `.msg` text of this type alone.
    pub fn definition(&self) -> Option<&'static str> {
        DEFINITIONS
            .iter()
            .find(|(t, _)| t == self)
            .map(|(_, text)| *text)
    }

    /// Looks a type up by `pkg/msg/Type` or `pkg/Type`.
    pub fn parse(name: &str) -> Option<MessageType> {
        let mut parts = name.split('/');
        let (package, ty) = match (parts.next(), parts.next(), parts.next(), parts.next()) {
            (Some(p), Some("msg"), Some(t), None) | (Some(p), Some(t), None, None) => (p, t),
            _ => return None,
        };
        DEFINITIONS
            .iter()
            .map(|(t, _)| *t)
            .find(|t| t.package == package && t.name == ty)
    }
}

impl fmt::Display for MessageType {
    /// `pkg/msg/Type`, as `ros2 topic` and rosbag2 write it.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/msg/{}", self.package, self.name)
    }
}

macro_rules! definitions {
    ($($dir:literal => $pkg:literal / $name:literal),* $(,)?) => {
        /// Every definition in `msgs/`, by type.
        pub const DEFINITIONS: &[(MessageType, &str)] = &[$(
            (MessageType::new($pkg, $name),
             include_str!(concat!("../", $dir, "/", $pkg, "/msg/", $name, ".msg"))),
        )*];
    };
}

definitions! {
    "std" => "builtin_interfaces" / "Time",
    "std" => "builtin_interfaces" / "Duration",
    "std" => "std_msgs" / "Header",
    "std" => "std_msgs" / "ColorRGBA",
    "std" => "geometry_msgs" / "Point",
    "std" => "geometry_msgs" / "Quaternion",
    "std" => "geometry_msgs" / "Pose",
    "std" => "geometry_msgs" / "PoseStamped",
    "std" => "geometry_msgs" / "Vector3",
    "std" => "geometry_msgs" / "Transform",
    "std" => "geometry_msgs" / "TransformStamped",
    "std" => "tf2_msgs" / "TFMessage",
    "std" => "nav_msgs" / "MapMetaData",
    "std" => "nav_msgs" / "OccupancyGrid",
    "std" => "nav_msgs" / "Path",
    "std" => "map_msgs" / "OccupancyGridUpdate",
    "std" => "rosgraph_msgs" / "Clock",
    "std" => "rcl_interfaces" / "Log",
    "std" => "rcl_interfaces" / "ParameterEvent",
    "std" => "rcl_interfaces" / "Parameter",
    "std" => "rcl_interfaces" / "ParameterValue",
    "std" => "bond" / "Status",
    "std" => "lifecycle_msgs" / "State",
    "std" => "lifecycle_msgs" / "Transition",
    "std" => "lifecycle_msgs" / "TransitionDescription",
    "std" => "lifecycle_msgs" / "TransitionEvent",
    "std" => "type_description_interfaces" / "FieldType",
    "std" => "type_description_interfaces" / "Field",
    "std" => "type_description_interfaces" / "IndividualTypeDescription",
    "std" => "type_description_interfaces" / "TypeDescription",
    "std" => "type_description_interfaces" / "TypeSource",
    "std" => "type_description_interfaces" / "KeyValue",
    "std" => "sensor_msgs" / "CompressedImage",
    "std" => "visualization_msgs" / "Marker",
    "std" => "visualization_msgs" / "MarkerArray",
    "std" => "visualization_msgs" / "UVCoordinate",
    "std" => "visualization_msgs" / "MeshFile",
    "." => "rc_msgs" / "ObjectGrid",
    "." => "rc_msgs" / "AnimatState",
    "." => "rc_msgs" / "Decision",
    "." => "rc_msgs" / "ActivityLandscape",
    "." => "rc_msgs" / "NextCell",
    "." => "rc_msgs" / "EpisodeSpec",
    "." => "rc_msgs" / "EpisodeEvent",
    "." => "rc_msgs" / "EpisodeResult",
    "." => "rc_msgs" / "WindowStats",
}

const PRIMITIVES: &[&str] = &[
    "bool", "byte", "char", "float32", "float64", "int8", "uint8", "int16", "uint16", "int32",
    "uint32", "int64", "uint64", "string", "wstring",
];

/// The message types a definition's fields use, in order of first use.
pub fn dependencies(of: MessageType) -> Vec<MessageType> {
    let mut out = Vec::new();
    for line in of.definition().unwrap_or("").lines() {
        let line = line.split('#').next().unwrap_or("").trim();
        let Some(field_type) = line.split_whitespace().next() else {
            continue;
        };
        // Strip array and bound suffixes: `T[]`, `T[3]`, `T[<=3]`, `string<=5`.
        // (Constants have primitive types, so they fall out below.)
        let base = field_type.split(['[', '<']).next().unwrap_or(field_type);
        if PRIMITIVES.contains(&base) {
            continue;
        }
        let qualified = if base.contains('/') {
            base.to_string()
        } else {
            format!("{}/{}", of.package, base)
        };
        if let Some(t) = MessageType::parse(&qualified)
            && !out.contains(&t)
        {
            out.push(t);
        }
    }
    out
}

/// The full `ros2msg` schema text of a type, as rosbag2 writes it: the type's own
/// definition, then each dependency (depth first, each once) after a line of 80 `=` and
/// a `MSG: pkg/Type` line.
pub fn schema_text(of: MessageType) -> Option<String> {
    let mut text = of.definition()?.to_string();
    let mut seen = vec![of];
    let mut stack: Vec<MessageType> = dependencies(of).into_iter().rev().collect();
    while let Some(t) = stack.pop() {
        if seen.contains(&t) {
            continue;
        }
        seen.push(t);
        if !text.ends_with('\n') {
            text.push('\n');
        }
        text.push_str(&"=".repeat(80));
        text.push_str(&format!("\nMSG: {}/{}\n", t.package, t.name));
        text.push_str(t.definition().unwrap_or(""));
        stack.extend(dependencies(t).into_iter().rev());
    }
    Some(text)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::MIRRORED;

    #[test]
    fn every_mirrored_type_has_a_definition() {
        for t in MIRRORED {
            assert!(t.definition().is_some(), "{t} has no .msg file");
        }
    }

    #[test]
    fn dependencies_follow_the_fields() {
        let grid = MessageType::parse("nav_msgs/msg/OccupancyGrid").unwrap();
        let deps: Vec<String> = dependencies(grid).iter().map(|t| t.to_string()).collect();
        assert_eq!(deps, ["std_msgs/msg/Header", "nav_msgs/msg/MapMetaData"]);
        let result = MessageType::parse("rc_msgs/EpisodeResult").unwrap();
        assert_eq!(
            dependencies(result)
                .iter()
                .map(|t| t.to_string())
                .collect::<Vec<_>>(),
            ["std_msgs/msg/Header", "rc_msgs/msg/EpisodeEvent"]
        );
    }

    #[test]
    fn schema_text_lists_each_dependency_once_depth_first() {
        let t = MessageType::parse("nav_msgs/msg/OccupancyGrid").unwrap();
        let text = schema_text(t).unwrap();
        let heads: Vec<&str> = text.lines().filter(|l| l.starts_with("MSG: ")).collect();
        assert_eq!(
            heads,
            [
                "MSG: std_msgs/Header",
                "MSG: builtin_interfaces/Time",
                "MSG: nav_msgs/MapMetaData",
                "MSG: geometry_msgs/Pose",
                "MSG: geometry_msgs/Point",
                "MSG: geometry_msgs/Quaternion",
            ]
        );
        assert_eq!(text.matches(&"=".repeat(80)).count(), 6);
    }

    #[test]
    fn dds_names_are_as_ros2_writes_them() {
        let t = MessageType::parse("rc_msgs/msg/AnimatState").unwrap();
        assert_eq!(t.dds_name(), "rc_msgs::msg::dds_::AnimatState_");
        assert_eq!(t.to_string(), "rc_msgs/msg/AnimatState");
        assert_eq!(MessageType::parse("rc_msgs/msg/Nope"), None);
        assert_eq!(MessageType::parse("a/b/c/d"), None);
    }
}
