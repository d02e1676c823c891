//! Episodes as messages: the spec the evolver sends for (instance, genome) and the
//! report it reads back from the world's result. The waiting (deadlines, re-sends)
//! is the node binary's; this is the pure part both it and the tests use.

use std::hash::{Hash, Hasher};
use std::sync::Arc;

use rc_decision::Genome;
use rc_episode::wire::{event, outcome, spec_of_instance};
use rc_lattice::Cell;
use rc_msgs::rc::{EpisodeResult, EpisodeSpec};
use rc_world::{EpisodeRules, Instance};

use crate::runner::EpisodeReport;

/// The spec that runs `genome` on `instance` with the tie stream `tie_seed` (the whole
/// instance travels, so that the world needs no map parameters to reproduce it).
pub fn spec_for(
    episode_id: u64,
    instance: &Instance,
    genome: &Genome,
    rules: EpisodeRules,
    tie_seed: u64,
) -> EpisodeSpec {
    let shape = genome.shape();
    EpisodeSpec {
        episode_id,
        step_limit: rules.step_limit,
        genome: genome.weights().to_vec(),
        hidden: shape.hidden.min(u8::MAX as usize) as u8,
        biases: shape.biases,
        tie_seed,
        ..spec_of_instance(instance)
    }
}

/// What the world's result says, in the in-process runner's terms, and the path.
pub fn report_of(result: &EpisodeResult) -> Result<(EpisodeReport, Vec<Cell>), String> {
    let outcome =
        outcome(result.outcome).ok_or_else(|| format!("outcome {} is not 0-4", result.outcome))?;
    if result.path_x.len() != result.path_y.len() {
        return Err(format!(
            "path has {} x and {} y coordinates",
            result.path_x.len(),
            result.path_y.len()
        ));
    }
    let events = result
        .events
        .iter()
        .map(|e| event(e).ok_or_else(|| format!("event kind {} is not 0-3", e.kind)))
        .collect::<Result<Vec<_>, _>>()?;
    let path = result
        .path_x
        .iter()
        .zip(&result.path_y)
        .map(|(&x, &y)| Cell::new(x, y))
        .collect();
    Ok((
        EpisodeReport {
            outcome,
            steps: result.steps,
            bridges: result.bridges,
            events,
        },
        path,
    ))
}

/// An episode known by its spec's content: the spec's CDR bytes with episode id 0 and
/// an empty header. Two episodes with the same key have the same outcome, wherever and
/// whenever they run, so a result found for one serves the other.
#[derive(Clone, Debug)]
pub struct EpisodeKey {
    bytes: Arc<[u8]>,
    spec: Arc<EpisodeSpec>,
}

impl EpisodeKey {
    /// The key of `spec`, its episode id cleared: two specs that differ only in id
    /// are one episode.
    pub fn new(spec: EpisodeSpec) -> EpisodeKey {
        let spec = EpisodeSpec {
            episode_id: 0,
            header: Default::default(),
            ..spec
        };
        let bytes = rc_msgs::cdr::to_cdr(&spec)
            .expect("an EpisodeSpec always encodes")
            .into();
        EpisodeKey {
            bytes,
            spec: Arc::new(spec),
        }
    }

    /// The spec to publish as episode `id`.
    pub fn spec(&self, id: u64) -> EpisodeSpec {
        EpisodeSpec {
            episode_id: id,
            ..(*self.spec).clone()
        }
    }
}

impl PartialEq for EpisodeKey {
    fn eq(&self, other: &Self) -> bool {
        self.bytes == other.bytes
    }
}

impl Eq for EpisodeKey {}

impl Hash for EpisodeKey {
    fn hash<H: Hasher>(&self, state: &mut H) {
        self.bytes.hash(state);
    }
}
