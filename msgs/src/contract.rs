//! The topic contract, read from `msgs/topics.json` (the one machine-readable source:
//! the nodes take every name, type and QoS from it, the table of `docs/nodes.md` is checked
//! against it).

use std::sync::OnceLock;

use serde::{Deserialize, Serialize};

use crate::definitions::MessageType;

/// DDS reliability, as the contract's `qos.reliability` names it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Reliability {
    /// Samples are repaired until acknowledged.
    Reliable,
    /// Samples are sent once.
    BestEffort,
}

/// DDS durability, as the contract's `qos.durability` names it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Durability {
    /// A late reader gets only what is written after it joined.
    Volatile,
    /// A late reader also gets the writer's last samples (latched, as ROS 2 says).
    TransientLocal,
}

/// Keep-last QoS: the history depth bounds the burst a reader can absorb.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Qos {
    /// Whether samples are repaired.
    pub reliability: Reliability,
    /// Whether a late reader gets earlier samples.
    pub durability: Durability,
    /// The keep-last history depth.
    pub depth: u32,
}

/// One topic of the contract.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TopicSpec {
    /// Its key, the name of its [`Topic`] variant in snake case.
    pub key: String,
    /// Relative to the node's namespace.
    pub name: String,
    /// Its message type, `pkg/msg/Type`.
    #[serde(rename = "type")]
    pub type_name: String,
    /// The QoS its writers offer.
    pub qos: Qos,
    /// The nodes that write it (by their names in the contract).
    pub publishers: Vec<String>,
    /// The nodes that read it.
    pub subscribers: Vec<String>,
    /// What it carries.
    pub about: String,
}

impl TopicSpec {
    /// Its message type, parsed (`None` for a malformed name, which a test rules out).
    pub fn message_type(&self) -> Option<MessageType> {
        MessageType::parse(&self.type_name)
    }
}

/// `msgs/topics.json`, parsed.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Contract {
    /// What the contract is.
    pub about: String,
    /// The lockstep protocol, rule by rule (`docs/nodes.md` quotes them).
    pub protocol: Vec<String>,
    /// Every topic, in the file's order.
    pub topics: Vec<TopicSpec>,
}

/// The contract file's text.
pub const CONTRACT_JSON: &str = include_str!("../topics.json");

/// Declares [`Topic`] from one list of variants and contract keys, so the enum, [`Topic::ALL`]
/// and [`Topic::key`] cannot drift apart (the file's order is tested against `ALL`).
macro_rules! topics {
    ($($variant:ident => $key:literal),* $(,)?) => {
        /// The suite's topics, as typed handles on the contract's entries: each variant
        /// is the entry whose key is its name in snake case, and that entry's `about`
        /// says what it carries (one text, in `msgs/topics.json`).
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub enum Topic {
            $(#[allow(missing_docs)] $variant),*
        }

        impl Topic {
            /// Every topic, in the contract file's order.
            pub const ALL: &'static [Topic] = &[$(Topic::$variant),*];

            /// The contract's key for this topic.
            pub fn key(self) -> &'static str {
                match self {
                    $(Topic::$variant => $key),*
                }
            }
        }
    };
}

topics! {
    Spec => "spec",
    Result => "result",
    Occupancy => "occupancy",
    Objects => "objects",
    State => "state",
    Move => "move",
    Animat => "animat",
    Clock => "clock",
    Decision => "decision",
    Landscape => "landscape",
    LandscapeGrid => "landscape_grid",
    NextCell => "next_cell",
    Window => "window",
    Map => "map",
    MapUpdates => "map_updates",
    Goal => "goal",
    Start => "start",
    Plan => "plan",
    MapLandscape => "map_landscape",
}

impl Topic {
    /// This topic's entry in the contract.
    pub fn spec(self) -> &'static TopicSpec {
        Contract::get()
            .topics
            .iter()
            .find(|t| t.key == self.key())
            .expect("every Topic has an entry (tested)")
    }
}

impl Contract {
    /// The contract, parsed once.
    pub fn get() -> &'static Contract {
        static CONTRACT: OnceLock<Contract> = OnceLock::new();
        CONTRACT.get_or_init(|| {
            serde_json::from_str(CONTRACT_JSON).expect("msgs/topics.json parses (tested)")
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_typed_handles_and_the_file_agree() {
        let c = Contract::get();
        let keys: Vec<&str> = c.topics.iter().map(|t| t.key.as_str()).collect();
        let handles: Vec<&str> = Topic::ALL.iter().map(|t| t.key()).collect();
        assert_eq!(keys, handles);
    }

    #[test]
    fn every_topic_has_a_known_type_and_a_unique_name() {
        let c = Contract::get();
        for t in &c.topics {
            let ty = t
                .message_type()
                .unwrap_or_else(|| panic!("{}: unknown type", t.key));
            assert!(ty.definition().is_some());
            assert!(!t.name.starts_with('/'), "{}: names are relative", t.key);
            assert!(t.qos.depth >= 1);
        }
        let mut names: Vec<&str> = c.topics.iter().map(|t| t.name.as_str()).collect();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), c.topics.len());
    }

    #[test]
    fn the_occupancy_grid_is_where_viewers_look() {
        let t = Topic::Occupancy.spec();
        assert_eq!(t.name, "world/occupancy");
        assert_eq!(t.type_name, "nav_msgs/msg/OccupancyGrid");
        assert_eq!(t.qos.reliability, Reliability::Reliable);
        assert_eq!(t.qos.durability, Durability::TransientLocal);
        assert_eq!(Topic::Clock.spec().type_name, "rosgraph_msgs/msg/Clock");
    }
}
