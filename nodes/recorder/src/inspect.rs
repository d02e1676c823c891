//! Reading a bag's MCAP file back, complete or truncated: what it holds, and a salvage
//! of every message in its complete chunks.

use std::collections::BTreeMap;
use std::io::{Seek, Write};

use mcap::records::Record;
use mcap::sans_io::linear_reader::{LinearReadEvent, LinearReader, LinearReaderOptions};
use rc_msgs::cdr::from_cdr;
use rc_msgs::rc::EpisodeResult;

use crate::metadata::BagMetadata;
use crate::writer::{BagError, BagWriter, TopicId};

/// One topic as the file describes it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TopicInfo {
    /// Its channel's topic name.
    pub name: String,
    /// Its schema's name, `pkg/msg/Type`.
    pub type_name: String,
    /// Messages read on it.
    pub messages: u64,
    /// Its schema's data: the definition text.
    pub schema: Vec<u8>,
    /// The channel's `offered_qos_profiles` metadata, as written.
    pub offered_qos_profiles: String,
}

/// An episode result found in the bag.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct EpisodeInfo {
    /// The `episode/result` topic it was on (one per namespace).
    pub topic: String,
    /// The episode's id.
    pub episode_id: u64,
    /// How it ended, by name (`solved`, `drowned`, ...).
    pub outcome: &'static str,
    /// Moves made.
    pub steps: u32,
    /// Bridge cells laid.
    pub bridges: u32,
}

/// What a bag's MCAP file holds, read in file order.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct BagInfo {
    /// Every channel, in file order.
    pub topics: Vec<TopicInfo>,
    /// Messages read, on every topic.
    pub messages: u64,
    /// Log-time bounds, nanoseconds since the epoch.
    pub start_ns: u64,
    /// See `start_ns`.
    pub end_ns: u64,
    /// Every episode result, in file order.
    pub episodes: Vec<EpisodeInfo>,
    /// Why reading stopped before the end of the file (a truncated or corrupt file),
    /// after how many messages and where: the last message read.
    pub stopped: Option<String>,
    /// The last message read: its topic and log time.
    pub last: Option<(String, u64)>,
}

/// The episodes of one namespace's `episode/result` (one worker group's).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct GroupEpisodes {
    /// The namespace (`/` for the root).
    pub namespace: String,
    /// Episode results recorded.
    pub episodes: usize,
    /// Of them, solved.
    pub successes: usize,
}

impl BagInfo {
    /// The episodes each namespace played (each worker group, when one evolver served
    /// several), in namespace order.
    pub fn episodes_by_namespace(&self) -> Vec<GroupEpisodes> {
        let mut out: Vec<GroupEpisodes> = Vec::new();
        for e in &self.episodes {
            let ns = e
                .topic
                .strip_suffix("/episode/result")
                .filter(|n| !n.is_empty())
                .unwrap_or("/");
            let i = match out.binary_search_by(|g| g.namespace.as_str().cmp(ns)) {
                Ok(i) => i,
                Err(i) => {
                    out.insert(
                        i,
                        GroupEpisodes {
                            namespace: ns.to_string(),
                            episodes: 0,
                            successes: 0,
                        },
                    );
                    i
                }
            };
            out[i].episodes += 1;
            out[i].successes += usize::from(e.outcome == "success");
        }
        out
    }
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

/// The largest record the reader takes (a message, or a chunk's uncompressed content).
/// Lengths come from the file: a corrupt one must be refused, not allocated. (The mcap
/// crate's own message stream sets no limit inside chunks, and a flipped byte there made
/// it try to allocate 2 EB; found by `nodes/suite/tests/damaged_bags.rs`.)
const RECORD_LIMIT: usize = 1 << 30;

/// A channel as the file declares it.
struct Channel {
    topic: String,
    schema_name: String,
    schema_data: Vec<u8>,
    qos: String,
}

/// One message read, with its channel.
struct Read<'a> {
    channel: &'a Channel,
    log_time: u64,
    publish_time: u64,
    data: &'a [u8],
}

/// Walks the file's records (chunks flattened, CRCs checked), calling `each` per
/// message in file order; the error that stopped it, if any.
fn walk(bytes: &[u8], mut each: impl FnMut(u16, Read<'_>)) -> Result<(), String> {
    let mut reader = LinearReader::new_with_options(
        LinearReaderOptions::default()
            .with_skip_end_magic(true)
            .with_validate_chunk_crcs(true)
            .with_record_length_limit(RECORD_LIMIT),
    );
    let mut rest = bytes;
    let (mut header, mut footer) = (false, false);
    let mut schemas: BTreeMap<u16, (String, Vec<u8>)> = BTreeMap::new();
    let mut channels: BTreeMap<u16, Channel> = BTreeMap::new();
    while let Some(event) = reader.next_event() {
        let (opcode, data) = match event.map_err(|e| e.to_string())? {
            LinearReadEvent::ReadRequest(need) => {
                let n = need.min(rest.len());
                reader.insert(n).copy_from_slice(&rest[..n]);
                reader.notify_read(n);
                rest = &rest[n..];
                continue;
            }
            LinearReadEvent::Record { opcode, data } => (opcode, data),
        };
        let record = mcap::read::parse_record(opcode, data).map_err(|e| e.to_string())?;
        if !header && !matches!(record, Record::Header(_)) {
            return Err("the first record is not the MCAP header".into());
        }
        match record {
            Record::Header(_) => header = true,
            Record::Footer(_) => footer = true,
            Record::Schema { header, data } => {
                schemas.insert(header.id, (header.name, data.into_owned()));
            }
            Record::Channel(c) => {
                let (schema_name, schema_data) =
                    schemas.get(&c.schema_id).cloned().unwrap_or_default();
                let qos = c.metadata.get("offered_qos_profiles").cloned();
                channels.insert(
                    c.id,
                    Channel {
                        topic: c.topic,
                        schema_name,
                        schema_data,
                        qos: qos.unwrap_or_default(),
                    },
                );
            }
            Record::Message { header, data } => {
                let Some(channel) = channels.get(&header.channel_id) else {
                    return Err(format!(
                        "message {} names channel {}, which the file never declared",
                        header.sequence, header.channel_id
                    ));
                };
                each(
                    header.channel_id,
                    Read {
                        channel,
                        log_time: header.log_time,
                        publish_time: header.publish_time,
                        data: &data,
                    },
                );
            }
            _ => {}
        }
    }
    if !header {
        return Err("the file ends before the MCAP header record".into());
    }
    // A writer killed between two chunks leaves a file that ends on a whole record.
    if !footer {
        return Err(
            "MCAP file ended between two records, before its footer (it was never finished)".into(),
        );
    }
    Ok(())
}

/// Reads every message it can, calling `each` with the topic index and the message.
fn scan(bytes: &[u8], mut each: impl FnMut(usize, &Read<'_>)) -> BagInfo {
    let mut info = BagInfo::default();
    if bytes.len() < 8 || &bytes[..8] != b"\x89MCAP0\r\n" {
        info.stopped = Some("before any message: not an MCAP file (no MCAP magic)".into());
        return info;
    }
    let mut index: BTreeMap<u16, usize> = BTreeMap::new();
    let r = walk(bytes, |channel_id, m| {
        let i = *index.entry(channel_id).or_insert_with(|| {
            info.topics.push(TopicInfo {
                name: m.channel.topic.clone(),
                type_name: m.channel.schema_name.clone(),
                messages: 0,
                schema: m.channel.schema_data.clone(),
                offered_qos_profiles: m.channel.qos.clone(),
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
        info.last = Some((m.channel.topic.clone(), m.log_time));
        if info.topics[i].type_name == "rc_msgs/msg/EpisodeResult"
            && let Ok(r) = from_cdr::<EpisodeResult>(m.data)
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
    });
    if let Err(e) = r {
        let at = match &info.last {
            Some((topic, ns)) => format!(" (the last read: {topic} at log time {ns} ns)"),
            None => String::new(),
        };
        info.stopped = Some(format!("after {} messages{at}: {e}", info.messages));
    }
    info
}

/// Calls `each(topic, type, log_ns, cdr)` for every readable message, in file order;
/// what the file holds.
pub fn for_each_message(bytes: &[u8], mut each: impl FnMut(&str, &str, u64, &[u8])) -> BagInfo {
    scan(bytes, |_, m| {
        each(&m.channel.topic, &m.channel.schema_name, m.log_time, m.data)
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
                let t = m.channel;
                let id =
                    bag.add_topic_with_schema(&t.topic, &t.schema_name, &t.schema_data, &t.qos)?;
                ids.push(id);
            }
            bag.write(ids[i], m.log_time, m.publish_time, m.data)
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn episodes_are_counted_per_namespace() {
        let e = |topic: &str, outcome| EpisodeInfo {
            topic: topic.to_string(),
            episode_id: 1,
            outcome,
            steps: 1,
            bridges: 0,
        };
        let info = BagInfo {
            episodes: vec![
                e("/groups/g2/episode/result", "success"),
                e("/episode/result", "drowned"),
                e("/groups/g1/episode/result", "trapped"),
                e("/groups/g2/episode/result", "drowned"),
            ],
            ..BagInfo::default()
        };
        let got: Vec<(String, usize, usize)> = info
            .episodes_by_namespace()
            .into_iter()
            .map(|g| (g.namespace, g.episodes, g.successes))
            .collect();
        assert_eq!(
            got,
            [
                ("/".to_string(), 1, 0),
                ("/groups/g1".to_string(), 1, 0),
                ("/groups/g2".to_string(), 2, 1)
            ]
        );
    }
}
