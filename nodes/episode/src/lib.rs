//! Where the RC world, the decision network and the planner meet: an episode played
//! across the nodes, without ROS.
//!
//! - [`wire`]: the world's types as `rc_msgs` messages, checked on the way in, and the
//!   check every node makes of a spec before it starts an episode.
//! - [`world`], [`decision`], [`planner`]: each node's side of the lockstep protocol
//!   (`msgs/topics.json`), a pure state machine from received messages to messages to
//!   send; the node binaries only move them over topics.

#![warn(missing_docs)]

pub mod decision;
pub mod planner;
pub mod wire;
pub mod world;
