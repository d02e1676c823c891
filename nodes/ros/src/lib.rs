//! The ROS 2 plumbing every node of the suite shares, on ros2-client and RustDDS.
//!
//! ros2-client leaves to its users what `rclcpp` nodes do for free, and the suite's
//! users expect: `ROS_DOMAIN_ID`, `--ros-args` (`-r from:=to`, `-r __ns:=`,
//! `-r __node:=`, `-p name:=value`), parameters, `/rosout`, clean exit on SIGINT and
//! SIGTERM. It also multicasts discovery out of every interface; the suite stays on
//! loopback unless told otherwise ([`network`]).
//!
//! The pure parts (argument grammar [`args`], name resolution [`names`], settings as
//! parameters [`settings`], the discovery range [`network`]) are plain functions with unit
//! tests; [`node::SuiteNode`] puts them on a real node, [`action`] adds nav2-style actions,
//! [`lifecycle`] the services of a managed node, [`bond`] its heartbeat to nav2's manager,
//! [`raw`] subscriptions that keep the bytes (for recording), [`security`] finds SROS2
//! credentials, [`throttle`] keeps a flood of
//! refused messages from flooding the logs, [`type_description`] serves each node's
//! `get_type_description`, and [`error`] says what went wrong.
//!
//! ```
//! use rc_ros::args::RosArgs;
//!
//! // A command line as `ros2 run` passes it: the node's own options, then ROS's.
//! let line = "planner_node --print-parameters --ros-args -r __ns:=/robot1 -p method:=wavefront";
//! let (own, ros) = RosArgs::split(line.split(' ').map(String::from))?;
//! assert_eq!(own, ["planner_node", "--print-parameters"]);
//! assert_eq!(ros.namespace.as_deref(), Some("/robot1"));
//! assert_eq!(ros.params, [("method".to_string(), "wavefront".to_string())]);
//! // The contract's relative names, resolved in that namespace.
//! assert_eq!(rc_ros::names::resolve("/robot1", "planner/next_cell", &ros.remaps), "/robot1/planner/next_cell");
//! # Ok::<(), rc_ros::args::ArgsError>(())
//! ```

#![warn(missing_docs)]

pub use ros2_client;

pub mod action;
pub mod args;
pub mod bond;
pub mod error;
pub mod lifecycle;
pub mod names;
pub mod network;
pub mod node;
pub mod params_file;
pub mod raw;
pub mod security;
pub mod settings;
pub mod throttle;
pub mod type_description;
