//! Hostile samples: what a foreign participant on the domain sends under the suite's own
//! topic and type names (`tests/interop/cyclone_flood.py` sends them with Cyclone DDS).
//!
//! Every sample is refused by the node that reads it: truncated or undecodable bytes,
//! lengths of 2^31, enums and cells out of range, NaN and infinite weights, and ids of
//! episodes that are not running (long past, or far in the future). What it leaves out on
//! purpose: a well-formed spec with an id above the running one is a command, which any
//! client on the domain may give (the contract's first rule); telling a forged command
//! from a real one takes DDS Security, not checks.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rc_msgs::contract::Topic;
use rc_msgs::rc::{AnimatState, Decision, EpisodeResult, EpisodeSpec, NextCell, ObjectGrid};
use rc_msgs::standard::geometry_msgs::PoseStamped;
use rc_msgs::standard::map_msgs::OccupancyGridUpdate;
use rc_msgs::standard::nav_msgs::{MapMetaData, OccupancyGrid};
use rc_msgs::{Message, cdr::to_cdr};
use serde::Serialize;

/// One sample: the topic, what is wrong with it, and its serialized payload (with the
/// encapsulation header, or without one for some of the random bytes).
#[derive(Clone, Debug, Serialize)]
pub struct Sample {
    pub topic: String,
    /// The DDS type name the contract gives the topic (`rc_msgs::msg::dds_::EpisodeSpec_`).
    pub dds_type: String,
    /// The contract's QoS of the topic: a writer must offer at least what the readers
    /// request (reliable, transient local) to be matched.
    pub qos: rc_msgs::contract::Qos,
    pub kind: &'static str,
    #[serde(serialize_with = "hex")]
    pub payload: Vec<u8>,
}

fn hex<S: serde::Serializer>(bytes: &[u8], s: S) -> Result<S::Ok, S::Error> {
    s.serialize_str(&bytes.iter().map(|b| format!("{b:02x}")).collect::<String>())
}

/// The kinds of damage, as the flood reports them.
pub const KINDS: [&str; 7] = [
    "truncated",
    "length 2^31",
    "out of range",
    "not finite",
    "foreign id",
    "future id",
    "random bytes",
];

/// The topics the suite's nodes subscribe to (the contract's topics whose subscribers
/// include one of them): the ones a flood aims at.
pub fn targets() -> Vec<Topic> {
    Topic::ALL
        .iter()
        .copied()
        .filter(|t| {
            t.spec()
                .subscribers
                .iter()
                .any(|s| ["world", "decision", "planner", "evolver"].contains(&s.as_str()))
        })
        .collect()
}

/// `rt/<name>` with the name resolved in the root namespace, as DDS carries it.
fn dds_topic(topic: Topic) -> String {
    format!("rt/{}", topic.spec().name)
}

/// `pkg::msg::dds_::Name_` for `pkg/msg/Name`.
pub fn dds_type(ros_type: &str) -> String {
    let (package, name) = ros_type.split_once("/msg/").expect("a message type");
    format!("{package}::msg::dds_::{name}_")
}

/// `per_kind` samples of each kind that applies to each target topic, drawn from `seed`.
pub fn corpus(seed: u64, per_kind: usize) -> Vec<Sample> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut out = Vec::new();
    for topic in targets() {
        for _ in 0..per_kind {
            for (kind, payload) in damaged(topic, &mut rng) {
                out.push(Sample {
                    topic: dds_topic(topic),
                    dds_type: dds_type(&topic.spec().type_name),
                    qos: topic.spec().qos,
                    kind,
                    payload,
                });
            }
        }
    }
    out
}

/// Ids no episode has: long past (below the evolver's first, the time in microseconds),
/// or far in the future.
fn foreign_id(rng: &mut ChaCha8Rng) -> u64 {
    rng.random_range(1..1_000_000)
}

fn future_id(rng: &mut ChaCha8Rng) -> u64 {
    u64::MAX - rng.random_range(0..1_000_000)
}

fn cdr<M: Message>(m: &M) -> Vec<u8> {
    to_cdr(m).expect("a message serializes")
}

/// The damaged samples of one topic, one of each kind that applies.
fn damaged(topic: Topic, rng: &mut ChaCha8Rng) -> Vec<(&'static str, Vec<u8>)> {
    let id = rng.random_range(1u64 << 50..1 << 51);
    let mut out: Vec<(&'static str, Vec<u8>)> = match topic {
        Topic::Spec => {
            let good = spec(id, rng);
            let mut enums = good.clone();
            match rng.random_range(0..3) {
                0 => enums.map_kind = rng.random_range(5..=255),
                1 => enums.wall_trigger = rng.random_range(3..=255),
                _ => {
                    let i = rng.random_range(0..enums.cells.len());
                    enums.cells[i] = rng.random_range(5..=255);
                }
            }
            let mut nan = good.clone();
            let i = rng.random_range(0..nan.genome.len());
            nan.genome[i] = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY][rng.random_range(0..3)];
            // Ids with a flaw: a spec with a good id and good contents is a command.
            let mut past = good.clone();
            past.episode_id = foreign_id(rng);
            let mut future = good.clone();
            future.episode_id = future_id(rng);
            future.genome.pop();
            vec![
                ("out of range", cdr(&enums)),
                ("not finite", cdr(&nan)),
                ("foreign id", cdr(&past)),
                ("future id", cdr(&future)),
            ]
        }
        Topic::State | Topic::Move => {
            let good = AnimatState {
                episode_id: id,
                step: rng.random_range(0..500),
                seq: rng.random_range(0..1000),
                phase: if topic == Topic::Move {
                    AnimatState::PHASE_MOVE
                } else {
                    AnimatState::PHASE_ACT
                },
                x: rng.random_range(0..20),
                y: rng.random_range(0..20),
                ..Default::default()
            };
            let mut bad = good.clone();
            match rng.random_range(0..3) {
                0 => bad.phase = rng.random_range(4..=255),
                1 => bad.underfoot = rng.random_range(5..=255),
                _ => bad.x = rng.random_range(100..=u16::MAX),
            }
            ids(&good, rng, |m, i| m.episode_id = i, bad)
        }
        Topic::Decision => {
            let good = Decision {
                episode_id: id,
                step: rng.random_range(0..500),
                seq: rng.random_range(0..1000),
                action: 1,
                iota_resource: 1,
                ..Default::default()
            };
            let mut bad = good.clone();
            match rng.random_range(0..2) {
                0 => bad.action = [2, -2, 100, -128][rng.random_range(0..4)],
                _ => bad.iota_trap = [2, -2, 127][rng.random_range(0..3)],
            }
            ids(&good, rng, |m, i| m.episode_id = i, bad)
        }
        Topic::NextCell => {
            let good = NextCell {
                episode_id: id,
                step: rng.random_range(0..500),
                seq: rng.random_range(0..1000),
                x: rng.random_range(0..20),
                y: rng.random_range(0..20),
                ..Default::default()
            };
            let mut bad = good.clone();
            bad.x = rng.random_range(1000..=u16::MAX);
            ids(&good, rng, |m, i| m.episode_id = i, bad)
        }
        Topic::Objects => {
            let good = ObjectGrid {
                episode_id: id,
                width: 20,
                height: 20,
                cells: vec![0; 400],
                ..Default::default()
            };
            let mut bad = good.clone();
            match rng.random_range(0..2) {
                0 => bad.width = rng.random_range(21..=u16::MAX),
                _ => bad.cells[rng.random_range(0..400)] = rng.random_range(5..=255),
            }
            ids(&good, rng, |m, i| m.episode_id = i, bad)
        }
        Topic::Result => {
            let good = EpisodeResult {
                episode_id: id,
                steps: 3,
                path_x: vec![1, 2, 3, 4],
                path_y: vec![1, 1, 1, 1],
                ..Default::default()
            };
            let mut bad = good.clone();
            match rng.random_range(0..2) {
                0 => bad.outcome = rng.random_range(9..=255),
                _ => {
                    bad.path_y.pop();
                }
            }
            ids(&good, rng, |m, i| m.episode_id = i, bad)
        }
        // The planner's map mode: its inputs carry no episode id.
        Topic::Map => {
            let good = OccupancyGrid {
                info: MapMetaData {
                    resolution: 0.5,
                    width: 20,
                    height: 20,
                    ..Default::default()
                },
                data: vec![0; 400],
                ..Default::default()
            };
            let mut short = good.clone();
            short.data.truncate(rng.random_range(0..400));
            let mut nan = good.clone();
            nan.info.resolution = f32::NAN;
            vec![("out of range", cdr(&short)), ("not finite", cdr(&nan))]
        }
        Topic::MapUpdates => {
            // Refused whatever its contents while no map has come (none does here).
            let update = OccupancyGridUpdate {
                x: rng.random_range(-1000..1000),
                y: rng.random_range(-1000..1000),
                width: 2,
                height: 2,
                data: vec![0; 4],
                ..Default::default()
            };
            vec![("out of range", cdr(&update))]
        }
        Topic::Goal | Topic::Start => {
            let mut pose = PoseStamped::default();
            pose.pose.position.x = f64::NAN;
            vec![("not finite", cdr(&pose))]
        }
        other => panic!("{other:?} is not a topic the suite's nodes read"),
    };
    // Damage to the bytes themselves, on a well-formed sample of the topic.
    let base = out[0].1.clone();
    let cut = rng.random_range(4..base.len());
    out.push(("truncated", base[..cut].to_vec()));
    // Every message starts with a header: its frame_id's length is the word after the
    // stamp (offset 4 + 8).
    let mut huge = base.clone();
    huge[12..16].copy_from_slice(&(1u32 << 31).to_le_bytes());
    out.push(("length 2^31", huge));
    let len = rng.random_range(0..256);
    let mut random: Vec<u8> = (0..len).map(|_| rng.random()).collect();
    if len >= 4 && rng.random_bool(0.5) {
        random[..4].copy_from_slice(&[0, 1, 0, 0]);
    }
    out.push(("random bytes", random));
    out
}

/// A message with an out-of-range field, and copies of `good` with a past and a future id.
fn ids<M: Message + Clone>(
    good: &M,
    rng: &mut ChaCha8Rng,
    set_id: impl Fn(&mut M, u64),
    bad: M,
) -> Vec<(&'static str, Vec<u8>)> {
    let mut past = good.clone();
    set_id(&mut past, foreign_id(rng));
    let mut future = good.clone();
    set_id(&mut future, future_id(rng));
    vec![
        ("out of range", cdr(&bad)),
        ("foreign id", cdr(&past)),
        ("future id", cdr(&future)),
    ]
}

/// A well-formed spec: a random genome on a map 3 instance.
fn spec(id: u64, rng: &mut ChaCha8Rng) -> EpisodeSpec {
    let config = rc_evolver::config::Config::default();
    let genome = rc_evolver::ga::random_genome(config.network, &config.ga, rng);
    let instance = rc_world::Instance::generate(rc_world::MapKind::Wide, &config.map, rng)
        .expect("default maps generate");
    rc_evolver::remote::spec_for(id, &instance, &genome, config.episode, rng.random())
}
