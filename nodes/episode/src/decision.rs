//! The decision node's side of the lockstep protocol, without ROS: it answers every
//! decision request of the current episode exactly once, from the genome the episode's
//! spec carries (or the node's own, when the spec carries none).

use rc_core::{Action, Class, Percept};
use rc_msgs::lockstep::{DropCounts, DropReason, Dropped, EpisodeGate, EpisodeOrder, Waiting};
use rc_msgs::rc::{AnimatState, Decision, EpisodeSpec};
use rc_msgs::standard::std_msgs::Header;

use rc_decision::DecisionTable;
use rc_decision::{Genome, NetworkShape};

/// Requests of a newer episode kept until its spec arrives.
const WAITING: usize = 16;

/// The decision node's state: the current episode's decision table and what it has
/// answered.
pub struct DecisionNode {
    own: Option<DecisionTable>,
    table: Option<DecisionTable>,
    gate: EpisodeGate,
    /// The latest answer of the current episode (re-sent if its request is repeated).
    last: Option<Decision>,
    reanswered: u64,
    waiting: Waiting<AnimatState>,
    drops: DropCounts,
}

impl DecisionNode {
    /// `own`: the genome used for specs that carry none.
    pub fn new(own: Option<&Genome>) -> DecisionNode {
        DecisionNode {
            own: own.map(DecisionTable::new),
            table: None,
            gate: EpisodeGate::default(),
            last: None,
            reanswered: 0,
            waiting: Waiting::new(WAITING),
            drops: DropCounts::default(),
        }
    }

    /// Messages dropped so far, by reason.
    pub fn drops(&self) -> DropCounts {
        self.drops
    }

    /// Repeated requests answered again (the world repeats a request whose answer it
    /// did not get; the answer is the same).
    pub fn reanswered(&self) -> u64 {
        self.reanswered
    }

    /// Takes the spec's genome; answers the requests that came before it.
    pub fn on_spec(&mut self, spec: &EpisodeSpec) -> Result<Vec<Decision>, Dropped> {
        let mut gate = self.gate;
        gate.start(spec.episode_id)
            .map_err(|d| self.drops.count(d))?;
        crate::wire::admit_spec(spec).map_err(|d| self.drops.count(d))?;
        let table = if spec.genome.is_empty() {
            match &self.own {
                Some(t) => *t,
                None => {
                    let d = Dropped::new(
                        DropReason::Invalid,
                        format!(
                            "spec {} carries no genome and this node has none (-p genome:=FILE)",
                            spec.episode_id
                        ),
                    );
                    return Err(self.drops.count(d));
                }
            }
        } else {
            let shape = NetworkShape {
                hidden: spec.hidden as usize,
                biases: spec.biases,
            };
            match Genome::new(shape, spec.genome.clone()) {
                Ok(g) => DecisionTable::new(&g),
                Err(e) => {
                    let d = Dropped::new(
                        DropReason::Invalid,
                        format!("spec {}: {e}", spec.episode_id),
                    );
                    return Err(self.drops.count(d));
                }
            }
        };
        self.gate = gate;
        self.table = Some(table);
        self.last = None;
        let (early, others) = self.waiting.take(spec.episode_id);
        for _ in 0..others {
            self.drops.add(DropReason::Foreign);
        }
        Ok(early
            .iter()
            .filter_map(|s| self.on_state(s).ok().flatten())
            .collect())
    }

    /// Answers a decision request; a move request is not for this node (`Ok(None)`).
    pub fn on_state(&mut self, s: &AnimatState) -> Result<Option<Decision>, Dropped> {
        if s.phase == AnimatState::PHASE_MOVE {
            return Ok(None);
        }
        if s.phase > AnimatState::PHASE_WATER {
            let d = Dropped::new(
                DropReason::Invalid,
                format!("request phase {} is not 0-3", s.phase),
            );
            return Err(self.drops.count(d));
        }
        match self.gate.order(s.episode_id) {
            EpisodeOrder::Newer => {
                if let Some(d) = self.waiting.push(s.episode_id, s.clone()) {
                    self.drops.add(d.reason);
                }
                return Ok(None);
            }
            EpisodeOrder::Older => {
                let d = self.gate.check(s.episode_id, "request").unwrap_err();
                return Err(self.drops.count(d));
            }
            EpisodeOrder::Current => {}
        }
        if let Some(last) = self.last.as_ref().filter(|l| l.seq == s.seq) {
            self.reanswered += 1;
            return Ok(Some(last.clone()));
        }
        if self.last.as_ref().is_some_and(|l| s.seq < l.seq) {
            let d = Dropped::new(
                DropReason::Duplicate,
                format!("request seq {} already answered", s.seq),
            );
            return Err(self.drops.count(d));
        }
        let Some(class) = Class::from_index(s.underfoot as usize) else {
            let d = Dropped::new(
                DropReason::Invalid,
                format!("underfoot class {} is not 0-4", s.underfoot),
            );
            return Err(self.drops.count(d));
        };
        let table = self.table.as_ref().expect("a current episode has a table");
        let d = table.get(Percept {
            class,
            carrying: s.carrying,
        });
        let answer = Decision {
            header: Header {
                stamp: s.header.stamp,
                frame_id: s.header.frame_id.clone(),
            },
            episode_id: s.episode_id,
            step: s.step,
            seq: s.seq,
            action: match d.action {
                Action::None => Decision::NONE,
                Action::PickUp => Decision::PICK_UP,
                Action::PutDown => Decision::PUT_DOWN,
            },
            iota_resource: d.iota.resource.value(),
            iota_stone: d.iota.stone.value(),
            iota_water: d.iota.water.value(),
            iota_trap: d.iota.trap.value(),
        };
        self.last = Some(answer.clone());
        Ok(Some(answer))
    }
}
