//! The in-process episode runner: exact trajectories, the hand-written bridge builder on
//! every map type, and a cache that changes no result.

use rc_lattice::Cell;

use rc_core::Grid;
use rc_decision::{DecisionTable, Genome, NetworkShape};
use rc_evolver::config::Config;
use rc_evolver::runner::Runner;
use rc_evolver::streams::{Purpose, stream};
use rc_shunting::{MoveTies, Plateau, ShuntingParams};
use rc_world::{EpisodeRules, Event, Instance, MapConfig, MapKind, Outcome};

fn corridor(rows: &[&str], start: Cell) -> Instance {
    Instance::custom(Grid::parse(rows).unwrap(), start).unwrap()
}

fn runner(w: u16, h: u16, step_limit: u32) -> Runner {
    Runner::new(
        w,
        h,
        ShuntingParams::default(),
        EpisodeRules::with_limit(step_limit),
    )
    .unwrap()
}

fn cells(xs: &[(u16, u16)]) -> Vec<Cell> {
    xs.iter().map(|&(x, y)| Cell::new(x, y)).collect()
}

#[test]
fn bridge_builder_in_a_corridor_follows_the_papers_strategy_exactly() {
    // s . w . r   start at column 1: fetch the stone, bridge the river, reach the resource.
    let i = corridor(&["s.w.r"], Cell::new(1, 0));
    let table = DecisionTable::new(&Genome::bridge_builder());
    let mut path = Vec::new();
    let report = runner(5, 1, 100).run(&i, &table, 0, Some(&mut path));
    assert_eq!(
        path,
        cells(&[(1, 0), (0, 0), (1, 0), (2, 0), (3, 0), (4, 0)])
    );
    assert_eq!(report.outcome, Outcome::Success);
    assert_eq!(report.steps, 5);
    assert_eq!(report.bridges, 1);
    assert_eq!(
        report.events,
        vec![
            Event::PickedUp {
                step: 1,
                cell: Cell::new(0, 0)
            },
            Event::Bridged {
                step: 3,
                cell: Cell::new(2, 0)
            },
        ]
    );
}

#[test]
fn an_animat_that_ignores_everything_walks_north_then_east_into_the_river() {
    // All-zero weights: every iota 0, a flat landscape, first ties go north, then east along
    // the top row (N is outside), onto the water: drowned at the third move.
    let i = corridor(&["..w.r", "....."], Cell::new(0, 1));
    let zero = DecisionTable::new(&Genome::new(NetworkShape::default(), vec![0.0; 44]).unwrap());
    let mut path = Vec::new();
    let first = ShuntingParams {
        move_ties: MoveTies::First,
        ..ShuntingParams::default()
    };
    let mut r = Runner::new(5, 2, first, EpisodeRules::with_limit(100)).unwrap();
    let report = r.run(&i, &zero, 0, Some(&mut path));
    assert_eq!(path, cells(&[(0, 1), (0, 0), (1, 0), (2, 0)]));
    assert_eq!(report.outcome, Outcome::Drowned);
}

#[test]
fn staying_on_a_plateau_stalls_the_episode() {
    let i = corridor(&["..w.r", "....."], Cell::new(0, 1));
    let zero = DecisionTable::new(&Genome::new(NetworkShape::default(), vec![0.0; 44]).unwrap());
    let params = ShuntingParams {
        plateau: Plateau::Stay,
        ..ShuntingParams::default()
    };
    let mut r = Runner::new(5, 2, params, EpisodeRules::with_limit(100)).unwrap();
    let report = r.run(&i, &zero, 0, None);
    assert_eq!((report.outcome, report.steps), (Outcome::Stalled, 1));
}

/// Successes of the bridge builder over the first `n` instances of a map type.
fn builder_outcomes(kind: MapKind, n: usize, step_limit: u32) -> (usize, Vec<u32>) {
    let config = MapConfig::default();
    let table = DecisionTable::new(&Genome::bridge_builder());
    let mut r = runner(20, 20, step_limit);
    let mut rng = stream(11, Purpose::Maps);
    let mut bridges = Vec::new();
    let mut solved = 0;
    for _ in 0..n {
        let i = Instance::generate(kind, &config, &mut rng).unwrap();
        let report = r.run(&i, &table, 0, None);
        if report.outcome == Outcome::Success {
            solved += 1;
            bridges.push(report.bridges);
        }
    }
    (solved, bridges)
}

#[test]
fn bridge_builder_solves_the_training_maps() {
    // Regression values of this implementation (seed 11), not the paper's: they pin the
    // world rules, the landscape and gradient ascent together.
    let (m1, b1) = builder_outcomes(MapKind::Bridged, 300, 100);
    let (m2, b2) = builder_outcomes(MapKind::Narrow, 300, 100);
    let (m3, b3) = builder_outcomes(MapKind::Wide, 300, 100);
    assert_eq!((m1, m2, m3), (300, 300, 297));
    // Crossing maps 2 and 3 takes at least their width in bridge cells; this policy may
    // lay more (it returns for a stone whenever one is nearer than the resource, then
    // enters the river wherever the way to the resource meets it).
    assert!(b2.iter().all(|&b| b >= 1));
    assert!(b3.iter().all(|&b| b >= 2));
    let exact = |b: &[u32], w| b.iter().filter(|&&x| x == w).count();
    assert_eq!(
        (exact(&b1, 0), exact(&b2, 1), exact(&b3, 2)),
        (180, 248, 135)
    );
}

#[test]
fn bridge_builder_reroutes_round_the_moving_wall() {
    // Fig. 5: the wall moves after two bridge cells and blocks the bridge's row, so a
    // success needs more bridge cells than the river is wide.
    let (solved, bridges) = builder_outcomes(MapKind::Dynamic, 100, 300);
    assert!(solved >= 95, "{solved}");
    let rerouted = bridges.iter().filter(|&&b| b > 3).count();
    assert!(
        rerouted * 2 > bridges.len(),
        "{rerouted} of {} re-routed",
        bridges.len()
    );
}

#[test]
fn the_landscape_cache_changes_no_result() {
    let config = Config::default();
    let mut rng = stream(5, Purpose::Population);
    let tables: Vec<DecisionTable> = (0..20)
        .map(|_| {
            DecisionTable::new(&rc_evolver::ga::random_genome(
                config.network,
                &config.ga,
                &mut rng,
            ))
        })
        .chain([DecisionTable::new(&Genome::bridge_builder())])
        .collect();
    let mut maps = stream(5, Purpose::Maps);
    let instances: Vec<Instance> = (0..9)
        .map(|k| Instance::generate(MapKind::TRAINING[k % 3], &config.map, &mut maps).unwrap())
        .collect();
    let mut shared = runner(20, 20, 100);
    // A cache of one or two landscapes starts afresh in the middle of episodes.
    let mut tiny: Vec<Runner> = [1, 2]
        .map(|n| {
            let mut r = runner(20, 20, 100);
            r.set_cache_limit(n);
            r
        })
        .into();
    let mut cold_settles = 0;
    for i in &instances {
        for t in &tables {
            let (mut a, mut b) = (Vec::new(), Vec::new());
            let warm = shared.run(i, t, 0, Some(&mut a));
            let mut fresh = runner(20, 20, 100);
            let cold = fresh.run(i, t, 0, Some(&mut b));
            cold_settles += fresh.settle_counts().0;
            assert_eq!(warm, cold);
            assert_eq!(a, b);
            for r in &mut tiny {
                let mut c = Vec::new();
                assert_eq!(r.run(i, t, 0, Some(&mut c)), cold);
                assert_eq!(c, b);
            }
        }
    }
    let (settles, _) = shared.settle_counts();
    assert!(
        settles < cold_settles,
        "the cache was not used: {settles} of {cold_settles}"
    );
}
