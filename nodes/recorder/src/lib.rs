//! rosbag2 bags in MCAP, as the suite records them.
//!
//! A bag is a directory `<bag>/` holding `<bag>_0.mcap` and `metadata.yaml`. The MCAP
//! file has the `ros2` profile, one schema per message type (`pkg/msg/Type`, encoding
//! `ros2msg`, the full definition text with its dependencies, from `rc_msgs`), one
//! channel per topic (message encoding `cdr`, metadata `offered_qos_profiles`), and at
//! its end the `rosbag2` metadata record holding the same YAML as `metadata.yaml`
//! (version 8, QoS as numbers: the newest that Humble reads).
//!
//! [`BagWriter`] writes into any `Write + Seek`; where the bytes go and what time it is
//! are the caller's. [`read_info`] reads a bag back (`bag info`), [`salvage`] a damaged one;
//! [`BagMetadata`] is `metadata.yaml`.
//!
//! ```
//! use rc_msgs::contract::Topic;
//! use rc_msgs::rc::NextCell;
//! use rc_recorder::BagWriter;
//!
//! let mut bag = BagWriter::new(std::io::Cursor::new(Vec::new()), "demo_0.mcap")?;
//! let spec = Topic::NextCell.spec();
//! let topic = bag.add_topic("/planner/next_cell", &spec.type_name, spec.qos)?;
//! let cdr = rc_msgs::cdr::to_cdr(&NextCell { episode_id: 1, x: 2, ..NextCell::default() })?;
//! bag.write(topic, 1_000, 1_000, &cdr)?;
//! let (metadata, file) = bag.finish()?;
//! assert_eq!(metadata.message_count(), 1);
//!
//! let info = rc_recorder::read_info(file.get_ref());
//! assert_eq!(info.messages, 1);
//! assert_eq!(info.topics[0].type_name, "rc_msgs/msg/NextCell");
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

#![warn(missing_docs)]

mod inspect;
mod metadata;
mod writer;

pub use inspect::*;
pub use metadata::*;
pub use writer::*;
