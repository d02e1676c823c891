//! `metadata.yaml`, rosbag2's description of a bag (version 8).

use rc_msgs::contract::{Durability, Qos, Reliability};

/// rosbag2's marker for an infinite duration in QoS profiles (`sec`, `nsec`).
const INFINITE: (i64, i64) = (9_223_372_036, 854_775_807);

/// One topic of a bag and its message count.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TopicRecord {
    /// Fully qualified, e.g. `/world/occupancy`.
    pub name: String,
    /// `pkg/msg/Type`.
    pub type_name: String,
    /// The offered QoS as rosbag2 stores it ([`offered_qos_yaml`]).
    pub offered_qos_profiles: String,
    /// Messages recorded on it.
    pub message_count: u64,
}

/// What `metadata.yaml` says about a bag.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BagMetadata {
    /// The MCAP file's name, relative to the bag directory.
    pub file: String,
    /// Earliest and latest log time, in nanoseconds since the epoch (0, 0 when empty).
    pub start_ns: u64,
    /// See `start_ns`.
    pub end_ns: u64,
    /// Every topic recorded, in the order they were added.
    pub topics: Vec<TopicRecord>,
}

/// The offered QoS as rosbag2 version 8 stores it: a YAML list, in a string, with the
/// policies as numbers (history 1 keep last; reliability 1 reliable, 2 best effort;
/// durability 1 transient local, 2 volatile; liveliness 1 automatic).
pub fn offered_qos_yaml(q: &Qos) -> String {
    let reliability = match q.reliability {
        Reliability::Reliable => 1,
        Reliability::BestEffort => 2,
    };
    let durability = match q.durability {
        Durability::TransientLocal => 1,
        Durability::Volatile => 2,
    };
    let (s, n) = INFINITE;
    format!(
        "- history: 1\n  depth: {}\n  reliability: {reliability}\n  durability: {durability}\n  \
         deadline:\n    sec: {s}\n    nsec: {n}\n  lifespan:\n    sec: {s}\n    nsec: {n}\n  \
         liveliness: 1\n  liveliness_lease_duration:\n    sec: {s}\n    nsec: {n}\n  \
         avoid_ros_namespace_conventions: false",
        q.depth
    )
}

/// A YAML double-quoted scalar.
fn quoted(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 2);
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\t' => out.push_str("\\t"),
            c if (c as u32) < 0x20 => out.push_str(&format!("\\x{:02x}", c as u32)),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

impl BagMetadata {
    /// Messages recorded on all topics.
    pub fn message_count(&self) -> u64 {
        self.topics.iter().map(|t| t.message_count).sum()
    }

    /// From the first message's log time to the last's.
    pub fn duration_ns(&self) -> u64 {
        self.end_ns.saturating_sub(self.start_ns)
    }

    /// `metadata.yaml` (version 8, MCAP storage, chunk compression inside the file, so
    /// no bag-level compression).
    pub fn to_yaml(&self) -> String {
        let count = self.message_count();
        let mut y = String::new();
        y.push_str("rosbag2_bagfile_information:\n");
        y.push_str("  version: 8\n");
        y.push_str("  storage_identifier: mcap\n");
        y.push_str(&format!(
            "  relative_file_paths:\n    - {}\n",
            quoted(&self.file)
        ));
        y.push_str(&format!(
            "  duration:\n    nanoseconds: {}\n",
            self.duration_ns()
        ));
        y.push_str(&format!(
            "  starting_time:\n    nanoseconds_since_epoch: {}\n",
            self.start_ns
        ));
        y.push_str(&format!("  message_count: {count}\n"));
        if self.topics.is_empty() {
            y.push_str("  topics_with_message_count: []\n");
        } else {
            y.push_str("  topics_with_message_count:\n");
        }
        for t in &self.topics {
            y.push_str("    - topic_metadata:\n");
            y.push_str(&format!("        name: {}\n", quoted(&t.name)));
            y.push_str(&format!("        type: {}\n", quoted(&t.type_name)));
            y.push_str("        serialization_format: cdr\n");
            y.push_str(&format!(
                "        offered_qos_profiles: {}\n",
                quoted(&t.offered_qos_profiles)
            ));
            y.push_str("        type_description_hash: \"\"\n");
            y.push_str(&format!("      message_count: {}\n", t.message_count));
        }
        y.push_str("  compression_format: \"\"\n");
        y.push_str("  compression_mode: \"\"\n");
        y.push_str("  files:\n");
        y.push_str(&format!("    - path: {}\n", quoted(&self.file)));
        y.push_str(&format!(
            "      starting_time:\n        nanoseconds_since_epoch: {}\n",
            self.start_ns
        ));
        y.push_str(&format!(
            "      duration:\n        nanoseconds: {}\n",
            self.duration_ns()
        ));
        y.push_str(&format!("      message_count: {count}\n"));
        y.push_str("  custom_data: ~\n");
        y.push_str("  ros_distro: jazzy\n");
        y
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn yaml_for_one_topic_is_exact() {
        let m = BagMetadata {
            file: "b_0.mcap".into(),
            start_ns: 1_000,
            end_ns: 4_500,
            topics: vec![TopicRecord {
                name: "/world/occupancy".into(),
                type_name: "nav_msgs/msg/OccupancyGrid".into(),
                offered_qos_profiles: offered_qos_yaml(&Qos {
                    reliability: Reliability::Reliable,
                    durability: Durability::TransientLocal,
                    depth: 1,
                }),
                message_count: 3,
            }],
        };
        let y = m.to_yaml();
        assert!(y.starts_with(
            "rosbag2_bagfile_information:\n  version: 8\n  storage_identifier: mcap\n  \
             relative_file_paths:\n    - \"b_0.mcap\"\n  duration:\n    nanoseconds: 3500\n"
        ));
        assert!(y.contains(
            "        offered_qos_profiles: \"- history: 1\\n  depth: 1\\n  reliability: 1\\n  durability: 1\\n"
        ));
        assert!(y.contains("      message_count: 3\n"));
        assert_eq!(quoted("a\"b\\c\n"), "\"a\\\"b\\\\c\\n\"");
    }
}
