//! Writing a bag's MCAP file.

use std::collections::BTreeMap;
use std::io::{Seek, Write};

use mcap::records::{MessageHeader, Metadata};
use mcap::{WriteOptions, Writer};
use rc_msgs::contract::Qos;
use rc_msgs::definitions::{MessageType, schema_text};
use thiserror::Error;

use crate::metadata::{BagMetadata, TopicRecord, offered_qos_yaml};

/// Why a bag could not be written.
#[derive(Debug, Error)]
pub enum BagError {
    /// A message type without a definition to write as its schema.
    #[error("type {0:?} has no definition in msgs/ (cannot write its schema)")]
    UnknownType(String),
    /// A topic added twice.
    #[error("topic {0:?} is already in the bag")]
    DuplicateTopic(String),
    /// A [`TopicId`] of another writer.
    #[error("no topic with id {0}")]
    UnknownTopic(usize),
    /// The MCAP writer's error, as it gave it.
    ///
    /// (No `#[from]`, which would make the MCAP error the source too: a report would
    /// print its message twice.)
    #[error("MCAP: {0}")]
    Mcap(mcap::McapError),
}

impl From<mcap::McapError> for BagError {
    fn from(e: mcap::McapError) -> Self {
        BagError::Mcap(e)
    }
}

/// A topic's index in the bag.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct TopicId(usize);

struct Topic {
    record: TopicRecord,
    channel: u16,
}

/// Writes one MCAP file of a rosbag2 bag: schemas, channels, messages, and at the end
/// the `rosbag2` metadata record.
pub struct BagWriter<W: Write + Seek> {
    mcap: Writer<W>,
    file: String,
    topics: Vec<Topic>,
    schemas: BTreeMap<String, u16>,
    bounds: Option<(u64, u64)>,
    sequence: u32,
}

impl<W: Write + Seek> BagWriter<W> {
    /// `file` is the MCAP file's name as `metadata.yaml` lists it.
    pub fn new(out: W, file: &str) -> Result<BagWriter<W>, BagError> {
        let options = WriteOptions::new()
            .profile("ros2")
            .library(concat!("rc-recorder ", env!("CARGO_PKG_VERSION")))
            .compression(Some(mcap::Compression::Zstd))
            .chunk_size(Some(1 << 20));
        Ok(BagWriter {
            mcap: options.create(out)?,
            file: file.into(),
            topics: Vec::new(),
            schemas: BTreeMap::new(),
            bounds: None,
            sequence: 0,
        })
    }

    /// Adds a topic of a type defined in `msgs/` (its schema once per type).
    pub fn add_topic(
        &mut self,
        name: &str,
        type_name: &str,
        qos: Qos,
    ) -> Result<TopicId, BagError> {
        let ty =
            MessageType::parse(type_name).ok_or_else(|| BagError::UnknownType(type_name.into()))?;
        let text = schema_text(ty).ok_or_else(|| BagError::UnknownType(type_name.into()))?;
        self.add_topic_with_schema(
            name,
            &ty.to_string(),
            text.as_bytes(),
            &offered_qos_yaml(&qos),
        )
    }

    /// Adds a topic with a given schema text and offered-QoS YAML (as found in another
    /// bag, when salvaging one).
    pub fn add_topic_with_schema(
        &mut self,
        name: &str,
        type_name: &str,
        schema: &[u8],
        offered_qos_profiles: &str,
    ) -> Result<TopicId, BagError> {
        if self.topics.iter().any(|t| t.record.name == name) {
            return Err(BagError::DuplicateTopic(name.into()));
        }
        let schema_id = match self.schemas.get(type_name) {
            Some(&id) => id,
            None => {
                let id = self.mcap.add_schema(type_name, "ros2msg", schema)?;
                self.schemas.insert(type_name.to_string(), id);
                id
            }
        };
        let mut meta = BTreeMap::new();
        meta.insert(
            "offered_qos_profiles".to_string(),
            offered_qos_profiles.to_string(),
        );
        let channel = self.mcap.add_channel(schema_id, name, "cdr", &meta)?;
        self.topics.push(Topic {
            record: TopicRecord {
                name: name.into(),
                type_name: type_name.into(),
                offered_qos_profiles: offered_qos_profiles.into(),
                message_count: 0,
            },
            channel,
        });
        Ok(TopicId(self.topics.len() - 1))
    }

    /// Writes one message: `cdr` is the serialized payload with its encapsulation
    /// header, as DDS carries it; `log_ns` the receive time, `publish_ns` the source's.
    pub fn write(
        &mut self,
        topic: TopicId,
        log_ns: u64,
        publish_ns: u64,
        cdr: &[u8],
    ) -> Result<(), BagError> {
        let t = self
            .topics
            .get_mut(topic.0)
            .ok_or(BagError::UnknownTopic(topic.0))?;
        self.mcap.write_to_known_channel(
            &MessageHeader {
                channel_id: t.channel,
                sequence: self.sequence,
                log_time: log_ns,
                publish_time: publish_ns,
            },
            cdr,
        )?;
        self.sequence = self.sequence.wrapping_add(1);
        t.record.message_count += 1;
        self.bounds = Some(match self.bounds {
            None => (log_ns, log_ns),
            Some((a, b)) => (a.min(log_ns), b.max(log_ns)),
        });
        Ok(())
    }

    /// Ends the current chunk and flushes it to the output: everything written so far
    /// is on disk in complete chunks.
    pub fn flush(&mut self) -> Result<(), BagError> {
        self.mcap.flush()?;
        Ok(())
    }

    /// The metadata of what has been written so far.
    pub fn metadata(&self) -> BagMetadata {
        let (start_ns, end_ns) = self.bounds.unwrap_or((0, 0));
        BagMetadata {
            file: self.file.clone(),
            start_ns,
            end_ns,
            topics: self.topics.iter().map(|t| t.record.clone()).collect(),
        }
    }

    /// Writes the `rosbag2` metadata record and the MCAP summary; the bag's metadata.
    pub fn finish(mut self) -> Result<(BagMetadata, W), BagError> {
        let meta = self.metadata();
        let mut map = BTreeMap::new();
        map.insert("serialized_metadata".to_string(), meta.to_yaml());
        map.insert("ROS_DISTRO".to_string(), "jazzy".to_string());
        self.mcap.write_metadata(&Metadata {
            name: "rosbag2".into(),
            metadata: map,
        })?;
        self.mcap.finish()?;
        Ok((meta, self.mcap.into_inner()))
    }
}
