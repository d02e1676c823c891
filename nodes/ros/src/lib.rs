//! The ROS 2 plumbing every node of the suite shares, on ros2-client and RustDDS.
//!
//! ros2-client leaves to its users what `rclcpp` nodes do for free, and the suite's
//! users expect: `ROS_DOMAIN_ID`, `--ros-args` (`-r from:=to`, `-r __ns:=`,
//! `-r __node:=`, `-p name:=value`), parameters, `/rosout`, clean exit on SIGINT and
//! SIGTERM. It also multicasts discovery out of every interface; the suite stays on
//! loopback unless told otherwise ([`network`]).
//!
//! The pure parts (argument grammar, name resolution, settings as parameters) are
//! plain functions with unit tests; [`node::SuiteNode`] puts them on a real node.

pub use ros2_client;

pub mod action;
pub mod args;
pub mod error;
pub mod names;
pub mod network;
pub mod node;
pub mod raw;
pub mod settings;

pub use args::{ArgsError, RosArgs};
pub use error::{Error, Inbound, Result, received};
pub use node::{SuiteNode, shutdown_signal};
