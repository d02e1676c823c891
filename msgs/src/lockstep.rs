//! The rules every node applies to episode ids and request numbers (the protocol in
//! `msgs/topics.json`), so that late, duplicated and foreign messages are recognised
//! the same way everywhere.

use std::fmt;

/// Why a message was dropped.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum DropReason {
    /// For an episode older than the current one, or already over.
    Late,
    /// A second answer to a request already answered.
    Duplicate,
    /// For an episode this node was never given.
    Foreign,
    /// An answer to a request not made (wrong seq or phase).
    Unexpected,
    /// Malformed: out-of-range values, wrong sizes.
    Invalid,
}

impl DropReason {
    /// Every reason, in the order the nodes report them.
    pub const ALL: [DropReason; 5] = [
        DropReason::Late,
        DropReason::Duplicate,
        DropReason::Foreign,
        DropReason::Unexpected,
        DropReason::Invalid,
    ];

    /// The reason as the logs and `/rosout` name it.
    pub fn name(self) -> &'static str {
        match self {
            DropReason::Late => "late",
            DropReason::Duplicate => "duplicate",
            DropReason::Foreign => "foreign",
            DropReason::Unexpected => "unexpected",
            DropReason::Invalid => "invalid",
        }
    }
}

/// A dropped message: the reason and what exactly was wrong.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Dropped {
    /// Which rule refused it.
    pub reason: DropReason,
    /// What exactly was wrong, for the log.
    pub why: String,
}

impl Dropped {
    /// A drop for `reason`, saying `why`.
    pub fn new(reason: DropReason, why: impl Into<String>) -> Dropped {
        Dropped {
            reason,
            why: why.into(),
        }
    }
}

impl fmt::Display for Dropped {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "dropped ({}): {}", self.reason.name(), self.why)
    }
}

/// Dropped messages by reason.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct DropCounts([u64; 5]);

impl DropCounts {
    /// One more drop for `reason`.
    pub fn add(&mut self, reason: DropReason) {
        self.0[reason as usize] += 1;
    }

    /// Counts `d` and hands it back, for `map_err(|d| drops.count(d))`.
    pub fn count(&mut self, d: Dropped) -> Dropped {
        self.add(d.reason);
        d
    }

    /// The drops for `reason`.
    pub fn get(&self, reason: DropReason) -> u64 {
        self.0[reason as usize]
    }

    /// The drops for every reason.
    pub fn total(&self) -> u64 {
        self.0.iter().sum()
    }
}

impl fmt::Display for DropCounts {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let parts: Vec<String> = DropReason::ALL
            .iter()
            .map(|&r| format!("{} {}", self.get(r), r.name()))
            .collect();
        write!(f, "{}", parts.join(", "))
    }
}

/// Where a message's episode stands against the node's current one.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EpisodeOrder {
    /// The current episode.
    Current,
    /// Lower than the current episode.
    Older,
    /// Higher than the current one (or there is none yet): not started here.
    Newer,
}

/// Tracks the current episode id. Ids only grow: a spec for an id at or below the
/// current one is late (or a duplicate) and never restarts anything.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct EpisodeGate {
    current: Option<u64>,
}

impl EpisodeGate {
    /// The current episode's id, once one has started.
    pub fn current(&self) -> Option<u64> {
        self.current
    }

    /// Where episode `id` stands against the current one.
    pub fn order(&self, id: u64) -> EpisodeOrder {
        match self.current {
            Some(c) if id == c => EpisodeOrder::Current,
            Some(c) if id < c => EpisodeOrder::Older,
            _ => EpisodeOrder::Newer,
        }
    }

    /// Moves to episode `id` if it is newer than the current one.
    pub fn start(&mut self, id: u64) -> Result<(), Dropped> {
        match self.order(id) {
            EpisodeOrder::Newer => {
                self.current = Some(id);
                Ok(())
            }
            EpisodeOrder::Current => Err(Dropped::new(
                DropReason::Duplicate,
                format!("episode {id} has already started"),
            )),
            EpisodeOrder::Older => Err(Dropped::new(
                DropReason::Late,
                format!(
                    "episode {id} is older than the current {}",
                    self.current.unwrap_or(0)
                ),
            )),
        }
    }

    /// Checks that a message belongs to the current episode.
    pub fn check(&self, id: u64, what: &str) -> Result<(), Dropped> {
        match self.order(id) {
            EpisodeOrder::Current => Ok(()),
            EpisodeOrder::Older => Err(Dropped::new(
                DropReason::Late,
                format!(
                    "{what} for episode {id}, older than the current {}",
                    self.current.unwrap_or(0)
                ),
            )),
            EpisodeOrder::Newer => Err(Dropped::new(
                DropReason::Foreign,
                format!("{what} for episode {id}, which was never started here"),
            )),
        }
    }
}

/// Messages of a newer episode that arrived before its spec (DDS orders messages per
/// writer only, so the world's first request can overtake the evolver's spec). Bounded:
/// past `capacity` the oldest is dropped as foreign.
#[derive(Clone, Debug)]
pub struct Waiting<T> {
    items: std::collections::VecDeque<(u64, T)>,
    capacity: usize,
}

impl<T> Waiting<T> {
    /// Room for `capacity` messages.
    pub fn new(capacity: usize) -> Waiting<T> {
        Waiting {
            items: Default::default(),
            capacity: capacity.max(1),
        }
    }

    /// Keeps `item` for episode `id`; returns the evicted one's drop, if any.
    pub fn push(&mut self, id: u64, item: T) -> Option<Dropped> {
        let evicted = (self.items.len() == self.capacity).then(|| {
            let (old, _) = self.items.pop_front().expect("full");
            Dropped::new(
                DropReason::Foreign,
                format!("message for episode {old} waited for a spec that never came"),
            )
        });
        self.items.push_back((id, item));
        evicted
    }

    /// The messages kept for `id`, in arrival order, and how many others were dropped
    /// (they belong to episodes that will now never start here).
    pub fn take(&mut self, id: u64) -> (Vec<T>, u64) {
        let mut mine = Vec::new();
        let mut others = 0;
        for (i, item) in self.items.drain(..) {
            if i == id {
                mine.push(item);
            } else {
                others += 1;
            }
        }
        (mine, others)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn waiting_is_bounded_and_sorted_by_episode() {
        let mut w = Waiting::new(2);
        assert!(w.push(7, "a").is_none());
        assert!(w.push(8, "b").is_none());
        assert_eq!(w.push(7, "c").unwrap().reason, DropReason::Foreign);
        assert_eq!(w.take(7), (vec!["c"], 1));
        assert_eq!(w.take(7), (vec![], 0));
    }

    #[test]
    fn ids_only_grow() {
        let mut g = EpisodeGate::default();
        assert_eq!(g.check(5, "x").unwrap_err().reason, DropReason::Foreign);
        g.start(5).unwrap();
        assert_eq!(g.check(5, "x"), Ok(()));
        assert_eq!(g.start(5).unwrap_err().reason, DropReason::Duplicate);
        assert_eq!(g.start(4).unwrap_err().reason, DropReason::Late);
        assert_eq!(g.check(4, "x").unwrap_err().reason, DropReason::Late);
        assert_eq!(g.check(6, "x").unwrap_err().reason, DropReason::Foreign);
        g.start(9).unwrap();
        assert_eq!(g.current(), Some(9));
        let mut c = DropCounts::default();
        c.add(DropReason::Late);
        c.add(DropReason::Late);
        c.add(DropReason::Invalid);
        assert_eq!((c.get(DropReason::Late), c.total()), (2, 3));
        assert_eq!(
            c.to_string(),
            "2 late, 0 duplicate, 0 foreign, 0 unexpected, 1 invalid"
        );
    }
}
