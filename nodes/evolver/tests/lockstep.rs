//! The lockstep protocol without DDS: the world, decision and planner sessions wired by
//! an in-memory bus that delivers messages in a random order across writers (DDS keeps
//! order per writer only), delivers some twice and loses some (the suite subscribes
//! best effort). Every episode must come out exactly as the in-process runner plays
//! it: duplicates are dropped or answered identically, losses are repaired by the
//! world repeating its unanswered request.

use std::collections::VecDeque;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rc_decision::{DecisionTable, Genome};
use rc_episode::decision::DecisionNode;
use rc_episode::planner::{PlannerNode, PlannerSettings};
use rc_episode::world::{Out, World, WorldSettings};
use rc_evolver::config::Config;
use rc_evolver::ga::random_genome;
use rc_evolver::remote::{report_of, spec_for};
use rc_evolver::runner::{EpisodeReport, Runner};
use rc_lattice::Cell;
use rc_msgs::rc::{AnimatState, Decision, EpisodeResult, EpisodeSpec, NextCell, ObjectGrid};
use rc_shunting::{MoveTies, Plateau, ShuntingParams};
use rc_world::{EpisodeRules, Instance, MapConfig, MapKind, Outcome};

#[derive(Clone, Debug)]
enum Msg {
    Spec(EpisodeSpec),
    Objects(ObjectGrid),
    State(AnimatState),
    Decision(Decision),
    Next(NextCell),
}

/// One FIFO per writer (spec: the client; world; decision; planner).
struct Bus {
    queues: [VecDeque<Msg>; 4],
    rng: ChaCha8Rng,
    duplicate_every: u32,
    lose_every: u32,
    /// Before one delivery in this many, a corrupted copy of the message goes first.
    junk_every: u32,
}

/// A copy of `msg` that every node must refuse: a foreign or stale episode id, an enum
/// out of range, a cell outside the grid or not next to the animat, sizes that do not
/// add up, a genome that is not finite or of the wrong length. (A well-formed message
/// with the right ids and wrong content would be a forgery, which no check can catch.)
fn corrupt(msg: &Msg, rng: &mut ChaCha8Rng) -> Msg {
    // Older ids, or newer ones that no episode will have (episodes are 10 apart). A
    // message with the id of a future episode is indistinguishable from one that
    // overtook its spec, and is kept for that episode by design.
    let foreign = |id: u64, rng: &mut ChaCha8Rng| {
        if id > 1 && rng.random_bool(0.5) {
            id - rng.random_range(1..id.min(50))
        } else {
            id + rng.random_range(2..10)
        }
    };
    let mut m = msg.clone();
    let pick = rng.random_range(0..4u8);
    match &mut m {
        Msg::Spec(s) => match pick {
            // Stale (the current episode is at or above this id).
            0 => s.episode_id = s.episode_id.saturating_sub(rng.random_range(0..5)),
            1 => {
                s.episode_id += 1;
                s.cells.pop();
            }
            2 => {
                s.episode_id += 1;
                let i = rng.random_range(0..s.genome.len());
                s.genome[i] = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY][rng.random_range(0..3)];
            }
            _ => {
                s.episode_id += 1;
                s.genome.push(0.5);
            }
        },
        Msg::Objects(g) => match pick {
            0 => g.episode_id = foreign(g.episode_id, rng),
            1 => {
                g.cells.pop();
            }
            2 => g.width = g.width.wrapping_add(rng.random_range(1..100)),
            _ => {
                let i = rng.random_range(0..g.cells.len());
                g.cells[i] = rng.random_range(5..=255);
            }
        },
        Msg::State(st) => match pick {
            0 => st.episode_id = foreign(st.episode_id, rng),
            1 => st.underfoot = rng.random_range(5..=255),
            2 => st.phase = rng.random_range(4..=255),
            _ => st.x = st.x.wrapping_add(rng.random_range(100..60000)),
        },
        Msg::Decision(d) => match pick {
            0 => d.episode_id = foreign(d.episode_id, rng),
            1 => d.action = [2, -2, 100, -128][rng.random_range(0..4)],
            2 => d.iota_water = [2, -2, 7, 127][rng.random_range(0..4)],
            _ => d.iota_trap = [3, -3][rng.random_range(0..2)],
        },
        Msg::Next(n) => match pick {
            0 => n.episode_id = foreign(n.episode_id, rng),
            // At least two columns off: never a neighbour of the animat.
            1 => n.x = n.x.wrapping_add(rng.random_range(3..10)),
            2 => n.y = n.y.wrapping_add(rng.random_range(100..60000)),
            _ => n.x = u16::MAX,
        },
    }
    m
}

struct Nodes {
    world: World,
    decision: DecisionNode,
    planner: PlannerNode,
}

fn run_over_bus(
    nodes: &mut Nodes,
    spec: EpisodeSpec,
    seed: u64,
    duplicate_every: u32,
    lose_every: u32,
) -> (EpisodeResult, u64) {
    run_over_noisy_bus(nodes, spec, seed, duplicate_every, lose_every, 0).0
}

/// As [`run_over_bus`], with corrupted copies injected; also returns how many.
fn run_over_noisy_bus(
    nodes: &mut Nodes,
    spec: EpisodeSpec,
    seed: u64,
    duplicate_every: u32,
    lose_every: u32,
    junk_every: u32,
) -> ((EpisodeResult, u64), u64) {
    let mut bus = Bus {
        queues: Default::default(),
        rng: ChaCha8Rng::seed_from_u64(seed),
        duplicate_every,
        lose_every,
        junk_every,
    };
    let mut junk = 0u64;
    bus.queues[0].push_back(Msg::Spec(spec.clone()));
    // Every node gets the spec; the world's first request may overtake it elsewhere.
    let genuine = spec.clone();
    let mut spec_for_others = Some(spec);
    let mut duplicates = 0u64;
    let mut result = None;
    for _ in 0..1_000_000 {
        let ready: Vec<usize> = (0..4).filter(|&i| !bus.queues[i].is_empty()).collect();
        if ready.is_empty() {
            if result.is_some() {
                break;
            }
            // Nothing moves: the world's resend timer fires.
            for out in nodes.world.resend() {
                route(&mut bus, 1, out, &mut result);
            }
            continue;
        }
        let q = ready[bus.rng.random_range(0..ready.len())];
        let msg = bus.queues[q].pop_front().expect("non-empty");
        if q != 0 && bus.lose_every > 0 && bus.rng.random_ratio(1, bus.lose_every) {
            continue;
        }
        let twice = bus.duplicate_every > 0 && bus.rng.random_ratio(1, bus.duplicate_every);
        let bad = bus.junk_every > 0 && bus.rng.random_ratio(1, bus.junk_every);
        let mut deliveries = Vec::new();
        if bad {
            junk += 1;
            deliveries.push(corrupt(&msg, &mut bus.rng));
        }
        deliveries.push(msg.clone());
        if twice {
            duplicates += 1;
            deliveries.push(msg);
        }
        for msg in deliveries {
            match &msg {
                Msg::Spec(s) => {
                    for out in nodes.world.on_spec(s).into_iter().flatten() {
                        route(&mut bus, 1, out, &mut result);
                    }
                    // The others get the genuine spec once, and every corrupted one.
                    let other = if *s == genuine {
                        spec_for_others.take()
                    } else {
                        Some(s.clone())
                    };
                    if let Some(s) = other {
                        for d in nodes.decision.on_spec(&s).into_iter().flatten() {
                            bus.queues[2].push_back(Msg::Decision(d));
                        }
                        for (_, n) in nodes.planner.on_spec(&s).into_iter().flatten() {
                            bus.queues[3].push_back(Msg::Next(n));
                        }
                    }
                }
                Msg::Objects(g) => {
                    if let Ok(Some((_, n))) = nodes.planner.on_grid(g) {
                        bus.queues[3].push_back(Msg::Next(n));
                    }
                }
                Msg::State(s) => {
                    if let Ok(Some(d)) = nodes.decision.on_state(s) {
                        bus.queues[2].push_back(Msg::Decision(d));
                    }
                    if let Ok(Some((_, n))) = nodes.planner.on_state(s) {
                        bus.queues[3].push_back(Msg::Next(n));
                    }
                }
                Msg::Decision(d) => {
                    for out in nodes.world.on_decision(d).into_iter().flatten() {
                        route(&mut bus, 1, out, &mut result);
                    }
                    if let Ok(Some((_, n))) = nodes.planner.on_decision(d) {
                        bus.queues[3].push_back(Msg::Next(n));
                    }
                }
                Msg::Next(n) => {
                    for out in nodes.world.on_next_cell(n).into_iter().flatten() {
                        route(&mut bus, 1, out, &mut result);
                    }
                }
            }
        }
    }
    ((result.expect("the episode ended"), duplicates), junk)
}

fn route(bus: &mut Bus, q: usize, out: Out, result: &mut Option<EpisodeResult>) {
    match out {
        Out::Objects(g) => bus.queues[q].push_back(Msg::Objects(g)),
        Out::State(s) => bus.queues[q].push_back(Msg::State(s)),
        Out::Result(r) => *result = Some(r),
        Out::Occupancy(_) | Out::Animat(_) | Out::Clock(_) => {}
    }
}

fn nodes() -> Nodes {
    nodes_with(ShuntingParams::default())
}

fn nodes_with(shunting: ShuntingParams) -> Nodes {
    Nodes {
        world: World::new(WorldSettings::default()),
        decision: DecisionNode::new(None),
        planner: PlannerNode::new(PlannerSettings {
            shunting,
            ..PlannerSettings::default()
        })
        .unwrap(),
    }
}

fn in_process(instance: &Instance, genome: &Genome) -> (EpisodeReport, Vec<Cell>) {
    in_process_with(instance, genome, ShuntingParams::default(), 0)
}

fn in_process_with(
    instance: &Instance,
    genome: &Genome,
    shunting: ShuntingParams,
    tie_seed: u64,
) -> (EpisodeReport, Vec<Cell>) {
    let c = MapConfig::default();
    let mut runner = Runner::new(c.width, c.height, shunting, EpisodeRules::default()).unwrap();
    let mut path = Vec::new();
    let table = DecisionTable::new(genome);
    let report = runner.run(instance, &table, tie_seed, Some(&mut path));
    (report, path)
}

fn instance(kind: MapKind, seed: u64) -> Instance {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    Instance::generate(kind, &MapConfig::default(), &mut rng).unwrap()
}

#[test]
fn episodes_over_the_protocol_equal_the_in_process_runs() {
    let mut n = nodes();
    let mut id = 100;
    let config = Config::default();
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let mut genomes = vec![Genome::bridge_builder()];
    genomes.extend((0..6).map(|_| random_genome(config.network, &config.ga, &mut rng)));
    let mut outcomes = Vec::new();
    let mut total_duplicates = 0;
    for (g, genome) in genomes.iter().enumerate() {
        for kind in [
            MapKind::Bridged,
            MapKind::Narrow,
            MapKind::Wide,
            MapKind::Dynamic,
        ] {
            for seed in 0..3u64 {
                let inst = instance(kind, seed * 31 + g as u64);
                let (want, want_path) = in_process(&inst, genome);
                id += 1;
                let spec = spec_for(id, &inst, genome, EpisodeRules::default(), 0);
                let (result, dups) = run_over_bus(&mut n, spec, id, 5, 7);
                total_duplicates += dups;
                let (got, got_path) = report_of(&result).unwrap();
                assert_eq!(
                    got_path, want_path,
                    "genome {g} on {kind:?} seed {seed}: path"
                );
                assert_eq!(got, want, "genome {g} on {kind:?} seed {seed}");
                assert_eq!(result.episode_id, id);
                outcomes.push(got.outcome);
            }
        }
    }
    // The bridge builder solves every instance here, the three Fig. 5 ones too (with
    // the default 200 moves; with first ties and 100 moves it timed out on one);
    // random genomes mostly fail.
    use Outcome::*;
    let builder = [
        Success, Success, Success, Success, Success, Success, Success, Success,
    ];
    assert_eq!(outcomes[..8], builder);
    assert_eq!(outcomes[8..12], [Success, Success, Success, Success]);
    assert!(outcomes[12..].iter().filter(|&&o| o != Success).count() > 60);
    // Every duplicate delivery was dropped somewhere, none acted on (the paths agree).
    let dropped = n.world.drops().total() + n.decision.drops().total() + n.planner.drops().total();
    assert!(total_duplicates > 100, "{total_duplicates}");
    assert!(
        dropped >= total_duplicates,
        "{dropped} drops for {total_duplicates} duplicates"
    );
}

#[test]
fn random_ties_over_the_protocol_equal_the_in_process_runs() {
    // Random genomes (whose flat landscapes are where ties happen) and the bridge
    // builder, under both plateau rules that random ties are studied with: the planner
    // takes each move's draw from the spec's tie seed and the request's step alone.
    let config = Config::default();
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let mut genomes = vec![Genome::bridge_builder()];
    genomes.extend((0..5).map(|_| random_genome(config.network, &config.ga, &mut rng)));
    let mut id = 5000;
    let mut differ = 0;
    for plateau in [Plateau::Move, Plateau::StayAtPeak] {
        let shunting = ShuntingParams {
            move_ties: MoveTies::Random,
            plateau,
            ..ShuntingParams::default()
        };
        let mut n = nodes_with(shunting);
        for (g, genome) in genomes.iter().enumerate() {
            for kind in [MapKind::Bridged, MapKind::Narrow, MapKind::Wide] {
                let inst = instance(kind, 40 + g as u64);
                let tie_seed = rng.random();
                let (want, want_path) = in_process_with(&inst, genome, shunting, tie_seed);
                let (_, first_path) = in_process_with(
                    &inst,
                    genome,
                    ShuntingParams {
                        move_ties: MoveTies::First,
                        ..shunting
                    },
                    tie_seed,
                );
                differ += usize::from(first_path != want_path);
                id += 1;
                let spec = spec_for(id, &inst, genome, EpisodeRules::default(), tie_seed);
                let (result, _) = run_over_bus(&mut n, spec, id, 5, 7);
                let (got, got_path) = report_of(&result).unwrap();
                assert_eq!(
                    (got, got_path),
                    (want, want_path),
                    "{plateau:?} genome {g} on {kind:?}"
                );
            }
        }
    }
    // The tie rule decided many of these paths (otherwise the test would prove nothing).
    assert!(
        differ >= 10,
        "random ties changed only {differ} of 36 paths"
    );
}

#[test]
fn corrupted_messages_are_refused_and_change_no_episode() {
    let mut n = nodes();
    let config = Config::default();
    let mut rng = ChaCha8Rng::seed_from_u64(21);
    let mut genomes = vec![Genome::bridge_builder()];
    genomes.extend((0..3).map(|_| random_genome(config.network, &config.ga, &mut rng)));
    let (mut id, mut junk, mut episodes) = (1000, 0, 0);
    for (g, genome) in genomes.iter().enumerate() {
        for kind in [MapKind::Narrow, MapKind::Wide, MapKind::Dynamic] {
            for seed in 0..3u64 {
                let inst = instance(kind, seed * 17 + g as u64);
                let (want, want_path) = in_process(&inst, genome);
                // Ids 10 apart leave room for the corrupted ones.
                id += 10;
                let spec = spec_for(id, &inst, genome, EpisodeRules::default(), 0);
                let ((result, _), bad) = run_over_noisy_bus(&mut n, spec, id, 5, 7, 3);
                junk += bad;
                episodes += 1;
                let (got, got_path) = report_of(&result).unwrap();
                assert_eq!(
                    (got, got_path),
                    (want, want_path),
                    "genome {g} {kind:?} {seed}"
                );
                assert_eq!(result.episode_id, id);
            }
        }
    }
    // Every corrupted copy was refused by each node it reached, and counted.
    let invalid = n.world.drops().get(rc_msgs::lockstep::DropReason::Invalid)
        + n.decision
            .drops()
            .get(rc_msgs::lockstep::DropReason::Invalid)
        + n.planner
            .drops()
            .get(rc_msgs::lockstep::DropReason::Invalid);
    let total = n.world.drops().total() + n.decision.drops().total() + n.planner.drops().total();
    eprintln!(
        "{junk} corrupted copies in {episodes} episodes: {invalid} invalid, {total} dropped in all"
    );
    assert!(junk > 500, "{junk} corrupted copies in {episodes} episodes");
    assert!(
        invalid > junk / 4,
        "{invalid} invalid drops for {junk} corrupted copies"
    );
    assert!(total >= junk, "{total} drops for {junk} corrupted copies");
}

#[test]
fn late_and_foreign_messages_change_nothing() {
    let mut n = nodes();
    let genome = Genome::bridge_builder();
    let inst = instance(MapKind::Wide, 3);
    let (want, _) = in_process(&inst, &genome);
    let (first, _) = run_over_bus(
        &mut n,
        spec_for(10, &inst, &genome, EpisodeRules::default(), 0),
        1,
        0,
        0,
    );
    assert_eq!(report_of(&first).unwrap().0, want);
    // A stale spec does not restart anything.
    assert!(
        n.world
            .on_spec(&spec_for(9, &inst, &genome, EpisodeRules::default(), 0))
            .is_err()
    );
    assert!(
        n.world
            .on_spec(&spec_for(10, &inst, &genome, EpisodeRules::default(), 0))
            .is_err()
    );
    // Answers for an episode that is over, or was never started, are dropped.
    let stale = Decision {
        episode_id: 10,
        seq: 0,
        ..Decision::default()
    };
    assert!(n.world.on_decision(&stale).is_err());
    let foreign = NextCell {
        episode_id: 77,
        seq: 1,
        ..NextCell::default()
    };
    assert!(n.world.on_next_cell(&foreign).is_err());
    let counts = n.world.drops();
    use rc_msgs::lockstep::DropReason::*;
    assert_eq!(
        (counts.get(Late), counts.get(Duplicate), counts.get(Foreign)),
        (2, 1, 1)
    );
    // The next episode still comes out right.
    let (second, _) = run_over_bus(
        &mut n,
        spec_for(11, &inst, &genome, EpisodeRules::default(), 0),
        2,
        0,
        0,
    );
    assert_eq!(report_of(&second).unwrap().0, want);
}
