//! Episodes farmed out to many worker groups (a world, decision and planner each, in
//! their own namespace or on their own host): which group plays which episode, the
//! deadlines and re-sends, and which groups are alive.
//!
//! No I/O and no clock: the evolver node gives it the time (milliseconds from any
//! origin), the results and what the ROS graph shows, and publishes the specs it
//! assigns. Episodes are known by a key that is their spec's content, so a result is
//! used for any wanted episode with the same spec, wherever and whenever it ran: an
//! episode's outcome is a function of its spec (the model is deterministic from a seed),
//! which is what keeps the run exact whatever the groups, their speeds and the order
//! results come back in.
//!
//! A group is `Waiting` until the graph shows its nodes, then `Ready`. An episode
//! without a result by its deadline is put back, and its group made `Suspect`: it is
//! given work again only after a back-off that doubles with each miss (from one
//! deadline up to [`MAX_BACKOFF`] deadlines), or at once when no group is `Ready` (one
//! group that lost a message on a best-effort topic is simply asked again). A result
//! from a suspect group, even a late one, makes it `Ready`. A group whose nodes leave the
//! graph is `Waiting` again, and its episode is put back at once.

use std::collections::{BTreeMap, HashMap};
use std::hash::Hash;

/// The longest back-off of a suspect group, in deadlines.
pub const MAX_BACKOFF: u64 = 16;

/// Whether a group is given work.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Health {
    /// Not (or no longer) seen in the graph.
    Waiting,
    /// Its nodes are seen and it keeps its deadlines.
    Ready,
    /// Missed a deadline; tried again at `retry_ms`.
    Suspect {
        /// Deadlines missed in a row.
        misses: u32,
        /// When it is given an episode again (the farm's clock, ms).
        retry_ms: u64,
    },
}

/// One worker group and what it has done.
#[derive(Clone, Debug)]
pub struct Group {
    /// Its namespace, as the evolver was given it.
    pub name: String,
    /// Whether it is given work.
    pub health: Health,
    /// The episode id it is playing.
    pub busy: Option<u64>,
    /// Results it returned (late ones included).
    pub played: u64,
    /// Deadlines it missed.
    pub missed: u64,
    /// A moving mean of its episodes' durations, to give the next one to the fastest.
    pub mean_ms: f64,
}

impl Group {
    fn new(name: String) -> Group {
        Group {
            name,
            health: Health::Waiting,
            busy: None,
            played: 0,
            missed: 0,
            mean_ms: 0.0,
        }
    }
}

/// A spec to publish: episode `id`, the episode `key`, to group `group`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Send<K> {
    /// The group's index.
    pub group: usize,
    /// The episode id the spec goes under.
    pub id: u64,
    /// The episode.
    pub key: K,
}

#[derive(Clone, Debug)]
struct Flight<K> {
    group: usize,
    key: K,
    sent_ms: u64,
}

/// Why the farm gave up.
#[derive(Debug, thiserror::Error, PartialEq, Eq)]
pub enum FarmError {
    #[error(
        "an episode had no result after {attempts} attempts (groups: {groups}); are the worker groups (world, decision, planner) running?"
    )]
    /// An episode failed on every attempt.
    GaveUp {
        /// Attempts made.
        attempts: u32,
        /// The groups and their health, for the message.
        groups: String,
    },
}

/// What happened to a result that came in.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Received<K> {
    /// The result of episode `key`, played by `group` (`late`: after its deadline).
    Result {
        /// The episode.
        key: K,
        /// The group that played it.
        group: usize,
        /// Whether it came after the deadline.
        late: bool,
    },
    /// An id this farm never sent, or one whose episode already has a result.
    Ignored,
}

/// The groups, the episodes in flight on them and the results so far.
#[derive(Clone, Debug)]
pub struct Farm<K, R> {
    groups: Vec<Group>,
    flights: BTreeMap<u64, Flight<K>>,
    /// Flights given up at their deadline or abandoned, by id: their group, so that a
    /// result coming in after all still counts (and revives the group).
    lapsed: BTreeMap<u64, (usize, K)>,
    wanted: Vec<K>,
    done: HashMap<K, R>,
    attempts: HashMap<K, u32>,
    next_id: u64,
    first_id: u64,
    timeout_ms: u64,
    retries: u32,
    resent: u64,
}

impl<K: Clone + Eq + Hash, R> Farm<K, R> {
    /// A farm without groups; episode ids start at `first_id` and only go up (the
    /// nodes refuse a lower id than one they played).
    pub fn new(first_id: u64, timeout_ms: u64, retries: u32) -> Farm<K, R> {
        Farm {
            groups: Vec::new(),
            flights: BTreeMap::new(),
            lapsed: BTreeMap::new(),
            wanted: Vec::new(),
            done: HashMap::new(),
            attempts: HashMap::new(),
            next_id: first_id,
            first_id,
            timeout_ms: timeout_ms.max(1),
            retries,
            resent: 0,
        }
    }

    /// Adds a group (waiting until [`Self::seen`] says its nodes are there); its index.
    pub fn add_group(&mut self, name: impl Into<String>) -> usize {
        self.groups.push(Group::new(name.into()));
        self.groups.len() - 1
    }

    /// The groups, by index.
    pub fn groups(&self) -> &[Group] {
        &self.groups
    }

    /// The first episode id this farm sends under.
    pub fn first_id(&self) -> u64 {
        self.first_id
    }

    /// Specs sent (each under its own episode id).
    pub fn sent(&self) -> u64 {
        self.next_id - self.first_id
    }

    /// Episodes re-sent after a missed deadline or a group that left.
    pub fn resent(&self) -> u64 {
        self.resent
    }

    /// What the graph shows of group `g`: whether all its nodes are there. A group that
    /// leaves has its episode put back at once.
    pub fn seen(&mut self, g: usize, present: bool) {
        let Some(group) = self.groups.get_mut(g) else {
            return;
        };
        match (present, group.health) {
            (true, Health::Waiting) => group.health = Health::Ready,
            (false, Health::Waiting) => {}
            (false, _) => {
                group.health = Health::Waiting;
                if let Some(id) = group.busy.take() {
                    self.lapse(id, true);
                }
            }
            (true, _) => {}
        }
    }

    /// The episodes wanted, most urgent first; replaces the previous list. Episodes in
    /// flight that are no longer wanted stop holding their group.
    pub fn want(&mut self, keys: Vec<K>) {
        self.wanted = keys;
        let wanted: std::collections::HashSet<&K> = self.wanted.iter().collect();
        let unwanted: Vec<u64> = self
            .flights
            .iter()
            .filter(|(_, f)| !wanted.contains(&f.key))
            .map(|(&id, _)| id)
            .collect();
        for id in unwanted {
            if let Some(f) = self.flights.get(&id) {
                self.groups[f.group].busy = None;
            }
            self.lapse(id, false);
        }
    }

    /// Forgets results and attempts of episodes not wanted now (call once a tournament
    /// is applied, so that memory stays bounded).
    pub fn forget_unwanted(&mut self) {
        let wanted: std::collections::HashSet<&K> = self.wanted.iter().collect();
        self.done.retain(|k, _| wanted.contains(k));
        self.attempts.retain(|k, _| wanted.contains(k));
        // Lapsed flights of forgotten episodes can only revive their group now; keep
        // the newest few hundred for that.
        while self.lapsed.len() > 256 {
            self.lapsed.pop_first();
        }
    }

    /// The result of episode `key`, once in.
    pub fn result(&self, key: &K) -> Option<&R> {
        self.done.get(key)
    }

    /// Whether every wanted episode has a result.
    pub fn all_done(&self) -> bool {
        self.wanted.iter().all(|k| self.done.contains_key(k))
    }

    fn flying(&self, key: &K) -> bool {
        self.flights.values().any(|f| &f.key == key)
    }

    /// Gives every free group that may take work the most urgent wanted episode that has
    /// neither a result nor a flight, the fastest group first.
    pub fn assign(&mut self, now_ms: u64) -> Vec<Send<K>> {
        let any_ready = self.groups.iter().any(|g| g.health == Health::Ready);
        let mut free: Vec<usize> = (0..self.groups.len())
            .filter(|&g| {
                let group = &self.groups[g];
                group.busy.is_none()
                    && match group.health {
                        Health::Ready => true,
                        Health::Suspect { retry_ms, .. } => !any_ready || now_ms >= retry_ms,
                        Health::Waiting => false,
                    }
            })
            .collect();
        // Fastest first; a group never measured counts as fastest (so it is measured).
        free.sort_by(|&a, &b| self.groups[a].mean_ms.total_cmp(&self.groups[b].mean_ms));
        let mut sends = Vec::new();
        let mut free = free.into_iter();
        for key in self.wanted.clone() {
            if self.done.contains_key(&key) || self.flying(&key) {
                continue;
            }
            let Some(g) = free.next() else { break };
            let id = self.next_id;
            self.next_id += 1;
            *self.attempts.entry(key.clone()).or_insert(0) += 1;
            self.groups[g].busy = Some(id);
            self.flights.insert(
                id,
                Flight {
                    group: g,
                    key: key.clone(),
                    sent_ms: now_ms,
                },
            );
            sends.push(Send { group: g, id, key });
        }
        sends
    }

    /// A result for episode `id` came in, carrying `result`.
    pub fn receive(&mut self, id: u64, result: R, now_ms: u64) -> Received<K> {
        let (group, key, late) = if let Some(f) = self.flights.remove(&id) {
            let group = &mut self.groups[f.group];
            let took = now_ms.saturating_sub(f.sent_ms) as f64;
            group.mean_ms = if group.played == 0 {
                took
            } else {
                0.8 * group.mean_ms + 0.2 * took
            };
            (f.group, f.key, false)
        } else if let Some((group, key)) = self.lapsed.remove(&id) {
            (group, key, true)
        } else {
            return Received::Ignored;
        };
        let g = &mut self.groups[group];
        if g.busy == Some(id) {
            g.busy = None;
        }
        g.played += 1;
        if matches!(g.health, Health::Suspect { .. }) {
            g.health = Health::Ready;
        }
        if self.done.contains_key(&key) {
            return Received::Ignored;
        }
        self.done.insert(key.clone(), result);
        Received::Result { key, group, late }
    }

    /// Puts back every episode past its deadline (its group made suspect); an error once
    /// an episode has had `retries` re-sends.
    pub fn expire(&mut self, now_ms: u64) -> Result<Vec<K>, FarmError> {
        let late: Vec<u64> = self
            .flights
            .iter()
            .filter(|(_, f)| now_ms >= f.sent_ms + self.timeout_ms)
            .map(|(&id, _)| id)
            .collect();
        let mut put_back = Vec::new();
        for id in late {
            let Some(f) = self.flights.get(&id) else {
                continue;
            };
            let (g, key) = (f.group, f.key.clone());
            let group = &mut self.groups[g];
            group.busy = None;
            group.missed += 1;
            let misses = match group.health {
                Health::Suspect { misses, .. } => misses + 1,
                _ => 1,
            };
            let backoff = self.timeout_ms * MAX_BACKOFF.min(1 << (misses - 1).min(63));
            if group.health != Health::Waiting {
                group.health = Health::Suspect {
                    misses,
                    retry_ms: now_ms + backoff,
                };
            }
            self.lapse(id, true);
            let attempts = self.attempts.get(&key).copied().unwrap_or(0);
            if attempts > self.retries {
                return Err(FarmError::GaveUp {
                    attempts,
                    groups: self.summary(),
                });
            }
            put_back.push(key);
        }
        Ok(put_back)
    }

    /// Moves a flight to the lapsed ones (`resend`: it is to be sent again).
    fn lapse(&mut self, id: u64, resend: bool) {
        if let Some(f) = self.flights.remove(&id) {
            if resend && !self.done.contains_key(&f.key) {
                self.resent += 1;
            }
            self.lapsed.insert(id, (f.group, f.key));
        }
    }

    /// One line on every group: its name, health and episodes played.
    pub fn summary(&self) -> String {
        self.groups
            .iter()
            .map(|g| {
                let health = match g.health {
                    Health::Waiting => "waiting",
                    Health::Ready => "ready",
                    Health::Suspect { .. } => "suspect",
                };
                format!("{} {health}, {} played", g.name, g.played)
            })
            .collect::<Vec<_>>()
            .join("; ")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn farm(groups: usize) -> Farm<&'static str, u32> {
        let mut f = Farm::new(100, 1_000, 2);
        for g in 0..groups {
            let g = f.add_group(format!("/g{g}"));
            f.seen(g, true);
        }
        f
    }

    fn sent(sends: &[Send<&'static str>]) -> Vec<(usize, u64, &'static str)> {
        sends.iter().map(|s| (s.group, s.id, s.key)).collect()
    }

    #[test]
    fn the_most_urgent_episodes_go_to_the_fastest_free_groups() {
        let mut f = farm(3);
        f.want(vec!["a", "b"]);
        assert_eq!(sent(&f.assign(0)), [(0, 100, "a"), (1, 101, "b")]);
        // Group 1 is quick, group 0 slow: the next two go to 1 then 0 (2 never measured
        // counts as fastest).
        assert_eq!(
            f.receive(101, 7, 10),
            Received::Result {
                key: "b",
                group: 1,
                late: false
            }
        );
        assert_eq!(
            f.receive(100, 8, 500),
            Received::Result {
                key: "a",
                group: 0,
                late: false
            }
        );
        assert!(f.all_done());
        f.want(vec!["c", "d", "e", "f"]);
        assert_eq!(
            sent(&f.assign(500)),
            [(2, 102, "c"), (1, 103, "d"), (0, 104, "e")]
        );
        assert_eq!(f.result(&"b"), Some(&7));
        f.forget_unwanted();
        assert_eq!(f.result(&"b"), None);
    }

    #[test]
    fn a_missed_deadline_puts_the_episode_back_and_backs_the_group_off() {
        let mut f = farm(2);
        f.want(vec!["a", "b", "c"]);
        assert_eq!(sent(&f.assign(0)), [(0, 100, "a"), (1, 101, "b")]);
        assert_eq!(
            f.receive(101, 1, 200),
            Received::Result {
                key: "b",
                group: 1,
                late: false
            }
        );
        assert_eq!(sent(&f.assign(200)), [(1, 102, "c")]);
        assert_eq!(f.expire(999), Ok(vec![]));
        assert_eq!(f.expire(1_000), Ok(vec!["a"]));
        assert_eq!(
            f.groups()[0].health,
            Health::Suspect {
                misses: 1,
                retry_ms: 2_000
            }
        );
        assert_eq!(f.resent(), 1);
        // Group 1 is ready, so suspect group 0 waits for its back-off.
        assert_eq!(
            f.receive(102, 2, 1_100),
            Received::Result {
                key: "c",
                group: 1,
                late: false
            }
        );
        assert_eq!(sent(&f.assign(1_100)), [(1, 103, "a")]);
        // A late result still counts, and revives its group.
        assert_eq!(
            f.receive(100, 3, 1_200),
            Received::Result {
                key: "a",
                group: 0,
                late: true
            }
        );
        assert_eq!(f.groups()[0].health, Health::Ready);
        assert_eq!(f.receive(103, 4, 1_300), Received::Ignored);
        assert_eq!(f.result(&"a"), Some(&3));
        assert!(f.all_done());
    }

    #[test]
    fn back_offs_double_and_a_lone_suspect_group_is_asked_again_at_once() {
        let mut f = farm(1);
        f.want(vec!["a"]);
        assert_eq!(sent(&f.assign(0)), [(0, 100, "a")]);
        assert_eq!(f.expire(1_000), Ok(vec!["a"]));
        // No group is ready: the suspect one is asked again at once.
        assert_eq!(sent(&f.assign(1_000)), [(0, 101, "a")]);
        assert_eq!(f.expire(2_000), Ok(vec!["a"]));
        assert_eq!(
            f.groups()[0].health,
            Health::Suspect {
                misses: 2,
                retry_ms: 4_000
            }
        );
        assert_eq!(sent(&f.assign(2_000)), [(0, 102, "a")]);
        // The third send was the last of 1 + 2 retries.
        assert!(matches!(
            f.expire(3_000),
            Err(FarmError::GaveUp { attempts: 3, .. })
        ));
    }

    #[test]
    fn a_group_that_leaves_the_graph_has_its_episode_put_back_at_once() {
        let mut f = farm(2);
        f.want(vec!["a", "b", "c"]);
        assert_eq!(sent(&f.assign(0)), [(0, 100, "a"), (1, 101, "b")]);
        f.seen(0, false);
        assert_eq!(f.groups()[0].health, Health::Waiting);
        assert_eq!(
            f.receive(101, 1, 10),
            Received::Result {
                key: "b",
                group: 1,
                late: false
            }
        );
        assert_eq!(sent(&f.assign(10)), [(1, 102, "a")]);
        f.seen(0, true);
        assert_eq!(sent(&f.assign(10)), [(0, 103, "c")]);
        assert_eq!(f.resent(), 1);
    }

    #[test]
    fn an_episode_no_longer_wanted_frees_its_group() {
        let mut f = farm(1);
        f.want(vec!["a", "b"]);
        assert_eq!(sent(&f.assign(0)), [(0, 100, "a")]);
        f.want(vec!["b"]);
        assert_eq!(sent(&f.assign(5)), [(0, 101, "b")]);
        // The abandoned episode's result, should it come, is still a result.
        assert_eq!(
            f.receive(100, 9, 6),
            Received::Result {
                key: "a",
                group: 0,
                late: true
            }
        );
        assert_eq!(f.groups()[0].busy, Some(101));
        assert_eq!(f.resent(), 0);
    }
}
