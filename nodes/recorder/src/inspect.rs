//! Reading a bag's MCAP file back, complete or truncated: what it holds, and a salvage
//! of every message in its complete chunks.

use std::collections::BTreeMap;
use std::io::{Seek, Write};

use mcap::read::{MessageStream, Options};
use rc_msgs::from_cdr;
use rc_msgs::rc::EpisodeResult;

use crate::metadata::BagMetadata;
use crate::writer::{BagError, BagWriter, TopicId};

/// One topic as the file describes it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TopicInfo {
    pub name: String,
    pub type_name: String,
    pub messages: u64,
    pub schema: Vec<u8>,
    pub offered_qos_profiles: String,
}

/// An episode result found in the bag.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct EpisodeInfo {
    pub topic: String,
    pub episode_id: u64,
    pub outcome: &'static str,
    pub steps: u32,
    pub bridges: u32,
}

/// What a bag's MCAP file holds, read in file order.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct BagInfo {
    pub topics: Vec<TopicInfo>,
    pub messages: u64,
    /// Log-time bounds, nanoseconds since the epoch.
    pub start_ns: u64,
    pub end_ns: u64,
    pub episodes: Vec<EpisodeInfo>,
    /// Why reading stopped before the end of the file (a truncated or corrupt file),
    /// after how many messages.
    pub stopped: Option<String>,
}

fn outcome_name(code: u8) -> &'static str {
    match code {
        EpisodeResult::SUCCESS => "success",
        EpisodeResult::DROWNED => "drowned",
        EpisodeResult::TRAPPED => "trapped",
        EpisodeResult::TIMED_OUT => "timed out",
        EpisodeResult::STALLED => "stalled",
        _ => "unknown outcome",
    }
}

/// Reads every message it can, calling `each` with the topic index and the message.
fn scan(bytes: &[u8], mut each: impl FnMut(usize, &mcap::Message<'_>)) -> BagInfo {
    let mut info = BagInfo::default();
    let mut index: BTreeMap<u16, usize> = BTreeMap::new();
    let stream = match MessageStream::new_with_options(bytes, Options::IgnoreEndMagic.into()) {
        Ok(s) => s,
        Err(e) => {
            info.stopped = Some(format!("not an MCAP file: {e}"));
            return info;
        }
    };
    for m in stream {
        let m = match m {
            Ok(m) => m,
            Err(e) => {
                info.stopped = Some(format!("after {} messages: {e}", info.messages));
                break;
            }
        };
        let i = *index.entry(m.channel.id).or_insert_with(|| {
            let schema = m.channel.schema.as_ref();
            info.topics.push(TopicInfo {
                name: m.channel.topic.clone(),
                type_name: schema.map(|s| s.name.clone()).unwrap_or_default(),
                messages: 0,
                schema: schema.map(|s| s.data.to_vec()).unwrap_or_default(),
                offered_qos_profiles: m
                    .channel
                    .metadata
                    .get("offered_qos_profiles")
                    .cloned()
                    .unwrap_or_default(),
            });
            info.topics.len() - 1
        });
        info.topics[i].messages += 1;
        if info.messages == 0 {
            (info.start_ns, info.end_ns) = (m.log_time, m.log_time);
        }
        info.start_ns = info.start_ns.min(m.log_time);
        info.end_ns = info.end_ns.max(m.log_time);
        info.messages += 1;
        if info.topics[i].type_name == "rc_msgs/msg/EpisodeResult"
            && let Ok(r) = from_cdr::<EpisodeResult>(&m.data)
        {
            info.episodes.push(EpisodeInfo {
                topic: m.channel.topic.clone(),
                episode_id: r.episode_id,
                outcome: outcome_name(r.outcome),
                steps: r.steps,
                bridges: r.bridges,
            });
        }
        each(i, &m);
    }
    info
}

/// Calls `each(topic, type, log_ns, cdr)` for every readable message, in file order;
/// what the file holds.
pub fn for_each_message(bytes: &[u8], mut each: impl FnMut(&str, &str, u64, &[u8])) -> BagInfo {
    let mut types: Vec<String> = Vec::new();
    scan(bytes, |i, m| {
        if types.len() <= i {
            types.push(
                m.channel
                    .schema
                    .as_ref()
                    .map(|s| s.name.clone())
                    .unwrap_or_default(),
            );
        }
        each(&m.channel.topic, &types[i], m.log_time, &m.data)
    })
}

/// What the file holds (never fails: a damaged file reports where reading stopped).
pub fn read_info(bytes: &[u8]) -> BagInfo {
    scan(bytes, |_, _| {})
}

/// Copies every message that can be read (those of complete chunks) into a new bag;
/// the new bag's metadata and where reading of the old one stopped.
pub fn salvage<W: Write + Seek>(
    bytes: &[u8],
    out: W,
    file: &str,
) -> Result<(BagMetadata, Option<String>), BagError> {
    let mut bag = BagWriter::new(out, file)?;
    let mut ids: Vec<TopicId> = Vec::new();
    let mut error = None;
    let info = scan(bytes, |i, m| {
        if error.is_some() {
            return;
        }
        let r = (|| {
            while ids.len() <= i {
                // Topics appear in first-message order, so `i` is at most ids.len().
                let t = &m.channel;
                let schema = t.schema.as_ref();
                let id = bag.add_topic_with_schema(
                    &t.topic,
                    &schema.map(|s| s.name.clone()).unwrap_or_default(),
                    &schema.map(|s| s.data.to_vec()).unwrap_or_default(),
                    t.metadata
                        .get("offered_qos_profiles")
                        .map_or("", String::as_str),
                )?;
                ids.push(id);
            }
            bag.write(ids[i], m.log_time, m.publish_time, &m.data)
        })();
        if let Err(e) = r {
            error = Some(e);
        }
    });
    if let Some(e) = error {
        return Err(e);
    }
    let (meta, _) = bag.finish()?;
    Ok((meta, info.stopped))
}
