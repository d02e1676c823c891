//! Evolution over many worker groups, simulated on a virtual clock: groups of
//! different speeds, groups that die, join late, lose results or lose their link, and
//! the run's result always that of the in-process evolution of the same seed.

use std::cmp::Reverse;
use std::collections::BinaryHeap;

use rc_decision::{DecisionTable, Genome, NetworkShape};
use rc_episode::wire::instance_from_spec;
use rc_evolver::config::{Config, Curriculum, Evaluation};
use rc_evolver::evolution::{Evolution, RunResult, StopReason};
use rc_evolver::farm::{Farm, Received};
use rc_evolver::remote::EpisodeKey;
use rc_evolver::rounds::{LOOK_AHEAD, Round};
use rc_evolver::runner::Runner;

/// One simulated worker group.
#[derive(Clone, Copy, Default)]
struct Sim {
    /// Virtual milliseconds per step of an episode.
    ms_per_step: u64,
    /// It is seen and answers from this time on.
    joins_ms: u64,
    /// From this time on it neither answers nor leaves the graph (a SIGKILL within the
    /// lease).
    dies_ms: Option<u64>,
    /// Its link is down (specs and results lost) in this span, and it stays in the graph.
    cut_ms: Option<(u64, u64)>,
    /// Every this many results, one is lost.
    loses_every: Option<u64>,
}

impl Sim {
    fn speed(ms_per_step: u64) -> Sim {
        Sim {
            ms_per_step,
            ..Sim::default()
        }
    }

    fn reachable(&self, now: u64) -> bool {
        now >= self.joins_ms
            && self.dies_ms.is_none_or(|d| now < d)
            && self.cut_ms.is_none_or(|(a, b)| now < a || now >= b)
    }
}

struct Outcome {
    farm_resent: u64,
    played: Vec<u64>,
    elapsed_ms: u64,
    result: RunResult,
}

const TIMEOUT_MS: u64 = 2_000;

/// Plays `tournaments` tournaments of seed `seed` on the simulated groups.
fn farmed(seed: u64, config: &Config, tournaments: u64, sims: &[Sim]) -> Outcome {
    let mut evolution = Evolution::new(seed, config).unwrap();
    let mut runner = Runner::for_config(config, config.episode).unwrap();
    let mut farm: Farm<EpisodeKey, bool> = Farm::new(1, TIMEOUT_MS, 30);
    for i in 0..sims.len() {
        farm.add_group(format!("/g{i}"));
    }
    // Completions: (time, group, id, solved); a group plays one episode at a time, a
    // newer spec abandoning the one it plays (as the world node does).
    let mut events = BinaryHeap::new();
    let mut playing: Vec<Option<u64>> = vec![None; sims.len()];
    let mut answered = vec![0u64; sims.len()];
    let mut now = 0u64;
    let mut stopped = StopReason::Limit;
    while !evolution.done() && evolution.tournaments() < tournaments {
        let t = evolution.draw();
        let mut round = Round::new(&evolution, &t, LOOK_AHEAD);
        let mut first = true;
        let solved = loop {
            let outcome = |e: &EpisodeKey| farm.result(e).copied();
            let wanted = round.wanted(&evolution, &t, &outcome, tournaments);
            if let Some(s) = round.solved(&outcome) {
                break s;
            }
            farm.want(wanted);
            if first {
                farm.forget_unwanted();
                first = false;
            }
            for (g, sim) in sims.iter().enumerate() {
                // The graph: a group is seen once joined, and a dead one stays.
                farm.seen(g, now >= sim.joins_ms);
            }
            for send in farm.assign(now) {
                let sim = &sims[send.group];
                if !sim.reachable(now) {
                    continue;
                }
                let spec = send.key.spec(send.id);
                let genome = Genome::new(
                    NetworkShape {
                        hidden: spec.hidden as usize,
                        biases: spec.biases,
                    },
                    spec.genome.clone(),
                )
                .unwrap();
                let instance = instance_from_spec(&spec, &config.map).unwrap();
                let report =
                    runner.run(&instance, &DecisionTable::new(&genome), spec.tie_seed, None);
                let done = now + 1 + u64::from(report.steps) * sim.ms_per_step;
                playing[send.group] = Some(send.id);
                events.push(Reverse((
                    done,
                    send.group,
                    send.id,
                    report.outcome.solved(),
                )));
            }
            // On to the next completion, or the next deadline check.
            let tick = now + 100;
            match events.peek() {
                Some(&Reverse((at, ..))) if at <= tick => {
                    let Reverse((at, g, id, solved)) = events.pop().unwrap();
                    now = at;
                    if playing[g] != Some(id) || !sims[g].reachable(now) {
                        continue;
                    }
                    playing[g] = None;
                    answered[g] += 1;
                    if sims[g]
                        .loses_every
                        .is_some_and(|n| answered[g].is_multiple_of(n))
                    {
                        continue;
                    }
                    let _: Received<EpisodeKey> = farm.receive(id, solved, now);
                }
                _ => {
                    now = tick;
                    farm.expire(now).unwrap();
                }
            }
        };
        let applied = evolution.apply(&t, &solved);
        if applied.done {
            stopped = StopReason::Criterion;
        }
    }
    Outcome {
        farm_resent: farm.resent(),
        played: farm.groups().iter().map(|g| g.played).collect(),
        elapsed_ms: now,
        result: evolution.result(stopped, (0, 0)),
    }
}

/// The in-process run's result, its settle counts as an evaluation elsewhere reports
/// them (none).
fn in_process(seed: u64, config: &Config, tournaments: u64) -> RunResult {
    let mut r = Evolution::new(seed, config)
        .unwrap()
        .run(tournaments, &mut |_| {})
        .unwrap();
    (r.settles, r.settle_sweeps) = (0, 0);
    r
}

fn check(seed: u64, config: &Config, tournaments: u64, sims: &[Sim]) -> Outcome {
    let farmed = farmed(seed, config, tournaments, sims);
    assert_eq!(
        serde_json::to_string(&farmed.result).unwrap(),
        serde_json::to_string(&in_process(seed, config, tournaments)).unwrap()
    );
    farmed
}

fn until_failure() -> Config {
    let mut c = Config::default();
    c.ga.evaluation = Evaluation::UntilFailure;
    c.ga.curriculum = Curriculum::Staged;
    c
}

#[test]
fn one_group_plays_nothing_ahead_and_gives_the_in_process_result() {
    let c = Config::default();
    let o = check(3, &c, 60, &[Sim::speed(1)]);
    // 60 tournaments of 9 episodes, not one more, none re-sent.
    assert_eq!(o.played, [540]);
    assert_eq!(o.farm_resent, 0);
}

#[test]
fn groups_of_any_speeds_give_the_in_process_result() {
    for config in [Config::default(), until_failure()] {
        let o = check(
            5,
            &config,
            60,
            &[Sim::speed(1), Sim::speed(1), Sim::speed(10)],
        );
        assert!(o.played[2] > 0, "{:?}", o.played);
        assert!(
            o.played[2] < o.played[0],
            "the slow group played {:?}",
            o.played
        );
    }
}

#[test]
fn four_groups_play_nearly_four_times_as_fast_as_one() {
    let c = Config::default();
    let one = check(7, &c, 60, &[Sim::speed(5)]);
    let four = check(7, &c, 60, &[Sim::speed(5); 4]);
    let ratio = one.elapsed_ms as f64 / four.elapsed_ms as f64;
    assert!(
        ratio >= 3.5,
        "4 groups: {ratio:.2}x one ({} vs {} ms)",
        one.elapsed_ms,
        four.elapsed_ms
    );
}

#[test]
fn a_group_that_dies_silently_costs_re_sends_not_the_result() {
    let c = Config::default();
    let dying = Sim {
        dies_ms: Some(3_000),
        ..Sim::speed(1)
    };
    let o = check(3, &c, 60, &[Sim::speed(1), dying, Sim::speed(1)]);
    assert!(o.farm_resent >= 1);
    // After its one missed deadline it is tried again only after a back-off.
    let after = o.played[1];
    let o2 = farmed(
        3,
        &c,
        60,
        &[
            Sim::speed(1),
            Sim {
                dies_ms: None,
                ..dying
            },
            Sim::speed(1),
        ],
    );
    assert!(after < o2.played[1], "{after} vs {}", o2.played[1]);
}

#[test]
fn a_group_that_joins_late_is_used() {
    let c = Config::default();
    let late = Sim {
        joins_ms: 4_000,
        ..Sim::speed(1)
    };
    let o = check(3, &c, 60, &[Sim::speed(1), late]);
    assert!(o.played[1] > 0, "{:?}", o.played);
}

#[test]
fn lost_results_and_a_cut_link_cost_re_sends_not_the_result() {
    let c = until_failure();
    let lossy = Sim {
        loses_every: Some(7),
        ..Sim::speed(1)
    };
    let cut = Sim {
        cut_ms: Some((2_000, 7_000)),
        ..Sim::speed(1)
    };
    let o = check(9, &c, 60, &[lossy, cut]);
    assert!(o.farm_resent >= 2, "{} re-sent", o.farm_resent);
    // A lone lossy group: each loss is asked again, the run goes on.
    let alone = check(9, &c, 30, &[lossy]);
    assert!(alone.farm_resent >= 1);
}
