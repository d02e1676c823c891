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

#[derive(Debug, Error)]
pub enum Error {
    #[error(transparent)]
    Args(#[from] ArgsError),
    #[error(transparent)]
    Network(#[from] NetworkError),
    #[error(transparent)]
    Settings(#[from] SettingsError),
    #[error(transparent)]
    Security(#[from] SecurityError),
    #[error("the settings as parameters: {0}")]
    SettingsValue(#[from] serde_json::Error),
    #[error("bad {what} name {name:?}: {source}")]
    Name {
        what: &'static str,
        name: String,
        source: NameError,
    },
    #[error("cannot join DDS domain {domain}: {source}")]
    Domain {
        domain: u16,
        source: ros2_client::dds::rustdds::dds::CreateError,
    },
    #[error("cannot create node {name}: {source}")]
    Node {
        name: String,
        source: NodeCreateError,
    },
    /// A context, topic, reader, writer, spinner or action endpoint.
    #[error("cannot create {what}: {source}")]
    Create { what: String, source: CreateError },
    #[error("topic {topic} carries {contract}, not {asked} (msgs/topics.json)")]
    WrongType {
        topic: String,
        contract: String,
        asked: String,
    },
    #[error("undecodable message: {0}")]
    Undecodable(#[source] ReadError),
    #[error("cannot watch {signal}: {source}")]
    Signal {
        signal: &'static str,
        source: std::io::Error,
    },
}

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
