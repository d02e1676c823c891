//! The evolver node's worker groups over DDS: one spec publisher and one result
//! subscription per group namespace, the groups found from a parameter and from the
//! ROS graph, and the farm ([`rc_evolver::farm`]) deciding who plays what.

use std::pin::Pin;
use std::time::{Duration, Instant};

use anyhow::{Context, Result, bail};
use futures::stream::{SelectAll, Stream, StreamExt};
use rc_evolver::farm::{Farm, Health, Received};
use rc_evolver::remote::{EpisodeKey, report_of};
use rc_msgs::contract::Topic;
use rc_msgs::rc::{EpisodeResult, EpisodeSpec};
use rc_ros::error::received;
use rc_ros::names::qualify;
use rc_ros::node::SuiteNode;
use rc_ros::ros2_client::{Publisher, Subscription};

/// A result as the farm keeps it: the message, and whether the episode was solved.
pub struct Played {
    pub result: EpisodeResult,
    pub solved: bool,
}

/// What the `groups` parameter names: a namespace, or every namespace directly under a
/// prefix that has the contract's result topic (`/farm/*`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Wanted {
    Exactly(String),
    Under(String),
}

impl Wanted {
    /// The entries of `groups`, relative ones against the evolver's `namespace`; none:
    /// the evolver's own namespace (one group, beside it).
    pub fn parse(namespace: &str, groups: &[String]) -> Result<Vec<Wanted>> {
        let own = if namespace.is_empty() { "/" } else { namespace };
        if groups.is_empty() {
            return Ok(vec![Wanted::Exactly(own.to_string())]);
        }
        groups
            .iter()
            .map(|g| {
                let g = g.trim();
                let (base, under) = match g.strip_suffix('*') {
                    Some(base) => (base.trim_end_matches('/'), true),
                    None => (g.trim_end_matches('/'), false),
                };
                if base.contains('*') || g.is_empty() {
                    bail!(
                        "groups: {g:?} is neither a namespace nor one followed by /* (every namespace under it)"
                    );
                }
                let ns = match base {
                    "" if g.starts_with('/') => "/".to_string(),
                    "" => own.to_string(),
                    b => qualify(own, b),
                };
                Ok(if under {
                    Wanted::Under(ns)
                } else {
                    Wanted::Exactly(ns)
                })
            })
            .collect()
    }
}

type Item = (
    usize,
    rc_ros::ros2_client::ReadResult<(EpisodeResult, rc_ros::ros2_client::MessageInfo)>,
);

struct Endpoint {
    specs: Publisher<EpisodeSpec>,
    results: &'static Subscription<EpisodeResult>,
    steps: u64,
    /// `played` at the last progress line.
    shown: u64,
    /// Since when the graph has shown all its nodes.
    seen_since: Option<Instant>,
    created: Instant,
}

/// How long a group's nodes must have been in the graph before it is sent an episode:
/// the evolver sees them before they have all matched each other.
const SETTLE: Duration = Duration::from_millis(300);

/// How long after the evolver made a group's publisher and subscription it is sent an
/// episode: until every reader of the group (a recorder's too) has learnt of the new
/// writer, it drops what the writer sends. Seen with 300 ms: a recorder started with
/// two groups (debug builds) missed the first six episodes.
const NEW_ENDPOINTS: Duration = Duration::from_millis(1_000);

/// The farm as the evolver node keeps it.
pub type Results = Farm<EpisodeKey, Played>;

/// Episodes over topics on every worker group.
pub struct Remote {
    pub node: SuiteNode,
    farm: Results,
    endpoints: Vec<Endpoint>,
    wanted: Vec<Wanted>,
    results: SelectAll<Pin<Box<dyn Stream<Item = Item>>>>,
    expect: usize,
    timeout: Duration,
    /// How long a run waits with every group gone from the graph before it stops.
    alone_limit: Duration,
    /// Since when no group has been in the graph (while episodes are wanted).
    alone_since: Option<Instant>,
    started: Instant,
    shown_at: Instant,
    progress_every: Duration,
    /// Results for no episode in flight (late, re-sent or foreign ids).
    pub ignored: u64,
    /// Results refused: decoded but inconsistent, or not decodable at all.
    pub invalid: u64,
    pub undecodable: u64,
    pub episodes: u64,
    pub steps: u64,
}

/// How long the evolver waits for the groups before it re-sends and before it gives up.
pub struct Patience {
    /// An episode without a result for this long is re-sent.
    pub timeout: Duration,
    /// Re-sends of one episode before the run gives up.
    pub retries: u32,
    /// How long a run waits with every group gone from the graph before it stops.
    pub alone_limit: Duration,
}

/// How often deadlines, the graph and progress are looked at.
const TICK: Duration = Duration::from_millis(100);

impl Remote {
    pub fn new(
        node: SuiteNode,
        wanted: Vec<Wanted>,
        first_id: u64,
        patience: Patience,
        expect: usize,
        progress_every: Duration,
    ) -> Result<Remote> {
        let Patience {
            timeout,
            retries,
            alone_limit,
        } = patience;
        let mut remote = Remote {
            node,
            farm: Farm::new(first_id, timeout.as_millis() as u64, retries),
            endpoints: Vec::new(),
            wanted,
            results: SelectAll::new(),
            expect,
            timeout,
            alone_limit,
            alone_since: None,
            started: Instant::now(),
            shown_at: Instant::now(),
            progress_every,
            ignored: 0,
            invalid: 0,
            undecodable: 0,
            episodes: 0,
            steps: 0,
        };
        for w in remote.wanted.clone() {
            if let Wanted::Exactly(ns) = w {
                remote.add_group(&ns)?;
            }
        }
        Ok(remote)
    }

    /// Opens group `ns`'s topics, unless it has them already; whether it was new.
    fn add_group(&mut self, ns: &str) -> Result<bool> {
        if self.farm.groups().iter().any(|g| g.name == ns) {
            return Ok(false);
        }
        let specs = self.node.publisher_in::<EpisodeSpec>(ns, Topic::Spec)?;
        // Leaked: a result stream borrows its subscription for as long as the node
        // runs, and groups are only ever added (a handful per run).
        let results: &'static Subscription<EpisodeResult> = Box::leak(Box::new(
            self.node
                .subscription_in::<EpisodeResult>(ns, Topic::Result)?,
        ));
        let g = self.farm.add_group(ns);
        self.results
            .push(Box::pin(results.async_stream().map(move |r| (g, r))));
        self.endpoints.push(Endpoint {
            specs,
            results,
            steps: 0,
            shown: 0,
            seen_since: None,
            created: Instant::now(),
        });
        Ok(true)
    }

    fn now_ms(&self) -> u64 {
        self.started.elapsed().as_millis() as u64
    }

    /// Adds the groups the graph shows under the wanted prefixes, and tells the farm
    /// which groups have all their nodes.
    fn look_at_graph(&mut self) -> Result<()> {
        for w in self.wanted.clone() {
            if let Wanted::Under(prefix) = w {
                for ns in self.node.namespaces_with(&prefix, Topic::Result) {
                    if self.add_group(&ns)? {
                        self.node
                            .info(&format!("worker group {ns} found in the graph"));
                    }
                }
            }
        }
        let n = self.node.node();
        let now = Instant::now();
        let present: Vec<bool> = self
            .endpoints
            .iter_mut()
            .map(|e| {
                let all = e.specs.get_subscription_count(n) >= self.expect
                    && e.results.get_publisher_count(n) >= 1;
                e.seen_since = if all {
                    e.seen_since.or(Some(now))
                } else {
                    None
                };
                e.seen_since.is_some_and(|t| now - t >= SETTLE) && now - e.created >= NEW_ENDPOINTS
            })
            .collect();
        for (g, p) in present.into_iter().enumerate() {
            let was = self.farm.groups()[g].health;
            self.farm.seen(g, p);
            let now = self.farm.groups()[g].health;
            if was != now && (was == Health::Waiting || now == Health::Waiting) {
                let name = &self.farm.groups()[g].name;
                match now {
                    Health::Waiting => self.node.warn(&format!(
                        "worker group {name} left the graph; its episode goes to another"
                    )),
                    _ => self.node.info(&format!("worker group {name} is ready")),
                }
            }
        }
        Ok(())
    }

    /// Waits until `count` groups have all their nodes.
    pub async fn wait_for_groups(&mut self, count: usize, timeout: Duration) -> Result<()> {
        let deadline = Instant::now() + timeout;
        loop {
            self.look_at_graph()?;
            let ready = self
                .farm
                .groups()
                .iter()
                .filter(|g| g.health == Health::Ready);
            if ready.count() >= count {
                break;
            }
            if Instant::now() >= deadline {
                let n = self.node.node();
                let seen: Vec<String> = self
                    .endpoints
                    .iter()
                    .zip(self.farm.groups())
                    .map(|(e, g)| {
                        format!(
                            "{}: {} of {} nodes subscribe to {}, {} publish {}",
                            g.name,
                            e.specs.get_subscription_count(n),
                            self.expect,
                            self.node.topic_name_in(&g.name, Topic::Spec),
                            e.results.get_publisher_count(n),
                            self.node.topic_name_in(&g.name, Topic::Result),
                        )
                    })
                    .collect();
                bail!(
                    "after {timeout:?} fewer than {count} worker group(s) (world, decision, planner) are there ({}); start them first (launch_scripts/suite.sh)",
                    if seen.is_empty() {
                        format!("none found under {:?}", self.wanted)
                    } else {
                        seen.join("; ")
                    }
                );
            }
            tokio::time::sleep(Duration::from_millis(50)).await;
        }
        Ok(())
    }

    /// Plays episodes until `wanted` says there is nothing left (`None`); it is asked
    /// again after every result, and gives the episodes wanted, most urgent first.
    /// `fresh`: results not wanted at the first ask are forgotten (a new tournament).
    pub async fn play(
        &mut self,
        fresh: bool,
        wanted: &mut dyn FnMut(&Results) -> Option<Vec<EpisodeKey>>,
    ) -> Result<()> {
        let mut first = true;
        let mut tick = tokio::time::interval(TICK);
        tick.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Delay);
        loop {
            let Some(list) = wanted(&self.farm) else {
                return Ok(());
            };
            self.farm.want(list);
            if first && fresh {
                self.farm.forget_unwanted();
            }
            first = false;
            for s in self.farm.assign(self.now_ms()) {
                if let Err(e) = self.endpoints[s.group].specs.publish(s.key.spec(s.id)) {
                    self.node
                        .warn(&format!("cannot publish spec {}: {e:?}", s.id));
                }
            }
            loop {
                tokio::select! {
                    m = self.results.next(), if !self.results.is_empty() => match m {
                        Some((g, r)) => {
                            if self.receive(g, r) {
                                break;
                            }
                        }
                        None => bail!("the result streams ended"),
                    },
                    _ = tick.tick() => {
                        let now = self.now_ms();
                        let before = self.farm.resent();
                        self.farm.expire(now).context("over topics")?;
                        if self.farm.resent() > before {
                            self.node.warn(&format!(
                                "{} episode(s) without a result within {:?}; re-sending ({})",
                                self.farm.resent() - before,
                                self.timeout,
                                self.farm.summary()
                            ));
                        }
                        self.look_at_graph()?;
                        self.check_alone()?;
                        self.show_progress(false);
                        break;
                    }
                }
            }
        }
    }

    /// Stops the run once no group has been in the graph for `alone_limit` (a host gone
    /// for good, the last group stopped): without one nothing would ever be played.
    fn check_alone(&mut self) -> Result<()> {
        let groups = self.farm.groups();
        if groups.iter().any(|g| g.health != Health::Waiting) {
            self.alone_since = None;
            return Ok(());
        }
        let since = *self.alone_since.get_or_insert_with(|| {
            self.node.warn(&format!(
                "no worker group is in the graph; waiting up to {:?} (discovery_timeout_ms) for one",
                self.alone_limit
            ));
            Instant::now()
        });
        if since.elapsed() >= self.alone_limit {
            bail!(
                "no worker group (world, decision, planner) has been in the graph for {:?} ({}); the run stops: start a group and resume from the last checkpoint (--resume), or wait longer with discovery_timeout_ms",
                self.alone_limit,
                self.farm.summary()
            );
        }
        Ok(())
    }

    /// Takes in one result; whether it changed anything.
    fn receive(
        &mut self,
        g: usize,
        r: rc_ros::ros2_client::ReadResult<(EpisodeResult, rc_ros::ros2_client::MessageInfo)>,
    ) -> bool {
        let topic = self
            .node
            .topic_name_in(&self.farm.groups()[g].name, Topic::Result);
        let result = match received(r) {
            Ok(r) => r,
            Err(e) => {
                self.undecodable += 1;
                self.node
                    .warn_throttled(&format!("undecodable on {topic}"), &e.to_string());
                return false;
            }
        };
        let solved = match report_of(&result) {
            Ok((report, _)) => report.outcome.solved(),
            Err(e) => {
                self.invalid += 1;
                self.node.warn_throttled(
                    &format!("dropped (invalid) on {topic}"),
                    &format!("result {}: {e}", result.episode_id),
                );
                return false;
            }
        };
        let (id, steps) = (result.episode_id, u64::from(result.steps));
        match self
            .farm
            .receive(id, Played { result, solved }, self.now_ms())
        {
            Received::Result { group, .. } => {
                self.episodes += 1;
                self.steps += steps;
                self.endpoints[group].steps += steps;
                true
            }
            Received::Ignored => {
                self.ignored += 1;
                false
            }
        }
    }

    /// Every `progress_every` (or at `force`): episodes/s per group and in all, and
    /// which groups are alive.
    pub fn show_progress(&mut self, force: bool) {
        let secs = self.shown_at.elapsed().as_secs_f64();
        if !force && secs < self.progress_every.as_secs_f64() {
            return;
        }
        let groups = self.farm.groups();
        let total: u64 = groups.iter().map(|g| g.played).sum();
        let before: u64 = self.endpoints.iter().map(|e| e.shown).sum();
        if total == before && !force {
            self.shown_at = Instant::now();
            return;
        }
        let each: Vec<String> = groups
            .iter()
            .zip(&self.endpoints)
            .map(|(g, e)| {
                let health = match g.health {
                    Health::Waiting => "waiting",
                    Health::Ready => "ready",
                    Health::Suspect { .. } => "suspect",
                };
                format!(
                    "{} {health} {:.1}/s ({} played, {} missed)",
                    g.name,
                    (g.played - e.shown) as f64 / secs.max(1e-9),
                    g.played,
                    g.missed
                )
            })
            .collect();
        self.node.info(&format!(
            "episodes: {:.1}/s in all; {}",
            (total - before) as f64 / secs.max(1e-9),
            each.join(", ")
        ));
        for (e, g) in self.endpoints.iter_mut().zip(groups) {
            e.shown = g.played;
        }
        self.shown_at = Instant::now();
    }

    pub fn resent(&self) -> u64 {
        self.farm.resent()
    }

    pub fn sent(&self) -> u64 {
        self.farm.sent()
    }

    pub fn first_id(&self) -> u64 {
        self.farm.first_id()
    }

    /// One line per group for the run's end: episodes and steps played, deadlines missed.
    pub fn per_group(&self) -> Vec<String> {
        self.farm
            .groups()
            .iter()
            .zip(&self.endpoints)
            .map(|(g, e)| {
                format!(
                    "{}: {} episodes, {} steps, {} deadlines missed",
                    g.name, g.played, e.steps, g.missed
                )
            })
            .collect()
    }

    /// Plays one episode and gives its result.
    pub async fn run(&mut self, spec: EpisodeSpec) -> Result<EpisodeResult> {
        let key = EpisodeKey::new(spec);
        self.play(false, &mut |farm| {
            farm.result(&key).is_none().then(|| vec![key.clone()])
        })
        .await?;
        let result = self
            .farm
            .result(&key)
            .map(|p| p.result.clone())
            .context("the episode's result");
        // Kept no longer than it is needed (champion episodes come for the whole run).
        self.farm.want(Vec::new());
        self.farm.forget_unwanted();
        result
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(ns: &str, groups: &[&str]) -> Result<Vec<Wanted>> {
        Wanted::parse(
            ns,
            &groups.iter().map(|g| g.to_string()).collect::<Vec<_>>(),
        )
    }

    #[test]
    fn groups_are_namespaces_or_prefixes_relative_to_the_evolver() {
        use Wanted::{Exactly, Under};
        let s = |x: &str| x.to_string();
        assert_eq!(parse("/", &[]).unwrap(), [Exactly(s("/"))]);
        assert_eq!(parse("/farm", &[]).unwrap(), [Exactly(s("/farm"))]);
        assert_eq!(
            parse("/", &["/g1", "g2/", "/groups/*", "*"]).unwrap(),
            [
                Exactly(s("/g1")),
                Exactly(s("/g2")),
                Under(s("/groups")),
                Under(s("/"))
            ]
        );
        assert_eq!(
            parse("/farm", &["g1", "/abs", "sub/*", "*", "/*"]).unwrap(),
            [
                Exactly(s("/farm/g1")),
                Exactly(s("/abs")),
                Under(s("/farm/sub")),
                Under(s("/farm")),
                Under(s("/"))
            ]
        );
        for bad in ["", "/a*/b", "/a/*/*"] {
            let e = parse("/", &[bad]).unwrap_err().to_string();
            assert!(e.contains("is neither a namespace"), "{bad}: {e}");
        }
    }
}
