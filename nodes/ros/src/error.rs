//! What can go wrong in the suite's ROS plumbing: ros2-client's and RustDDS's errors, each
//! with the thing that was being made or read, so a node's message names the topic.

use rc_msgs::contract::Topic;
use rc_msgs::lockstep::Dropped;
use ros2_client::NodeCreateError;
use ros2_client::error::{CreateError, ReadError};
use ros2_client::names::NameError;
use thiserror::Error;

use crate::args::ArgsError;
use crate::network::NetworkError;
use crate::security::SecurityError;
use crate::settings::SettingsError;

/// What can go wrong in a node's ROS 2 plumbing, each with what it was about.
#[derive(Debug, Error)]
#[allow(missing_docs)] // the fields: what the message names
pub enum Error {
    /// Bad `--ros-args`.
    #[error(transparent)]
    Args(#[from] ArgsError),
    /// Bad discovery settings (`ROS_AUTOMATIC_DISCOVERY_RANGE`, `ROS_STATIC_PEERS`).
    #[error(transparent)]
    Network(#[from] NetworkError),
    /// Parameters the node's settings refuse.
    #[error(transparent)]
    Settings(#[from] SettingsError),
    /// SROS2 settings or credentials that do not work.
    #[error(transparent)]
    Security(#[from] SecurityError),
    /// A `--params-file` that cannot be read or does not parse.
    #[error("--params-file {path}: {reason}")]
    ParamsFile { path: String, reason: String },
    /// Settings that do not turn into parameters.
    #[error("the settings as parameters: {0}")]
    SettingsValue(#[from] serde_json::Error),
    /// A node, namespace or topic name ROS 2 refuses.
    #[error("bad {what} name {name:?}: {source}")]
    Name {
        what: &'static str,
        name: String,
        source: NameError,
    },
    /// A DDS participant that cannot be made.
    #[error("cannot join DDS domain {domain}: {source}")]
    Domain {
        domain: u16,
        source: ros2_client::dds::rustdds::dds::CreateError,
    },
    /// A ROS 2 node that cannot be made.
    #[error("cannot create node {name}: {source}")]
    Node {
        name: String,
        source: NodeCreateError,
    },
    /// A context, topic, reader, writer, spinner or action endpoint.
    #[error("cannot create {what}: {source}")]
    Create { what: String, source: CreateError },
    /// A topic opened with another type than the contract's.
    #[error("topic {topic} carries {contract}, not {asked} (msgs/topics.json)")]
    WrongType {
        topic: String,
        contract: String,
        asked: String,
    },
    /// A sample that does not decode as its topic's type.
    #[error("undecodable message: {0}")]
    Undecodable(#[source] ReadError),
    /// A signal handler that cannot be installed.
    #[error("cannot watch {signal}: {source}")]
    Signal {
        signal: &'static str,
        source: std::io::Error,
    },
}

/// A result with this crate's [`enum@Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// What became of one message read from a subscription and given to a node's handler.
#[derive(Debug)]
pub enum Inbound<T> {
    /// The handler's output (messages to send).
    Handled(T),
    /// Decoded, and refused by the handler with its reason.
    Dropped(Topic, Dropped),
    /// The bytes did not decode as the topic's type.
    Undecodable(Topic, Error),
}

impl<T> Inbound<T> {
    /// Decodes one read from `topic` and hands the message to `handle`.
    pub fn read<M>(
        topic: Topic,
        r: ros2_client::ReadResult<(M, ros2_client::MessageInfo)>,
        handle: impl FnOnce(M) -> std::result::Result<T, Dropped>,
    ) -> Inbound<T> {
        match received(r) {
            Ok(m) => match handle(m) {
                Ok(out) => Inbound::Handled(out),
                Err(d) => Inbound::Dropped(topic, d),
            },
            Err(e) => Inbound::Undecodable(topic, e),
        }
    }
}

/// A received message, or why it could not be read.
pub fn received<M>(r: ros2_client::ReadResult<(M, ros2_client::MessageInfo)>) -> Result<M> {
    r.map(|(m, _)| m).map_err(Error::Undecodable)
}
