//! rosbag2 bags in MCAP, as the suite records them.
//!
//! A bag is a directory `<bag>/` holding `<bag>_0.mcap` and `metadata.yaml`. The MCAP
//! file has the `ros2` profile, one schema per message type (`pkg/msg/Type`, encoding
//! `ros2msg`, the full definition text with its dependencies, from `rc-msgs`), one
//! channel per topic (message encoding `cdr`, metadata `offered_qos_profiles`), and at
//! its end the `rosbag2` metadata record holding the same YAML as `metadata.yaml`
//! (version 8, QoS as numbers: the newest that Humble reads).
//!
//! [`BagWriter`] writes into any `Write + Seek`; where the bytes go and what time it is
//! are the caller's.

pub mod inspect;
pub mod metadata;
pub mod writer;

pub use metadata::{BagMetadata, TopicRecord, offered_qos_yaml};
pub use writer::{BagError, BagWriter, TopicId};
