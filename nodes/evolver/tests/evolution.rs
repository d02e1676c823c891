//! The steady-state GA end to end: determinism, tournaments, windows and the stopping rule.

use rc_decision::{Genome, NetworkShape};
use rc_evolver::config::{Config, Curriculum, Evaluation, Ties};
use rc_evolver::evolution::{Checkpoint, Evolution, StopReason, evolve};
use rc_evolver::runner::Runner;

fn config() -> Config {
    Config::default()
}

#[test]
fn same_seed_same_run_and_another_seed_another() {
    let a = evolve(3, &config(), 1000, &mut |_| {}).unwrap();
    let b = evolve(3, &config(), 1000, &mut |_| {}).unwrap();
    assert_eq!(a, b);
    let c = evolve(4, &config(), 1000, &mut |_| {}).unwrap();
    assert_ne!(a.windows, c.windows);
}

#[test]
fn windows_close_every_250_tournaments_and_count_out_of_750() {
    let r = evolve(5, &config(), 1100, &mut |_| {}).unwrap();
    assert_eq!(r.tournaments, 1100);
    assert_eq!(r.stopped, StopReason::Limit);
    let ends: Vec<u64> = r.windows.iter().map(|w| w.tournaments).collect();
    assert_eq!(ends, vec![250, 500, 750, 1000]);
    for w in &r.windows {
        assert!(w.solved.iter().all(|&s| s <= 750));
        assert!(w.solved_all <= *w.solved.iter().min().unwrap());
    }
    // Reached-80 is the end of the first window with 600 solves of that map.
    for m in 0..3 {
        let first = r
            .windows
            .iter()
            .find(|w| w.solved[m] >= 600)
            .map(|w| w.tournaments);
        assert_eq!(r.reached_80[m], first);
    }
}

#[test]
fn a_population_of_bridge_builders_meets_the_stopping_rule_in_the_first_window() {
    let genomes = vec![Genome::bridge_builder(); 250];
    let mut e = Evolution::with_population(9, &config(), genomes).unwrap();
    let r = e.run(100_000, &mut |_| {}).unwrap();
    assert_eq!(r.stopped, StopReason::Criterion);
    assert_eq!(r.tournaments, 250);
    assert_eq!(r.reached_80, [Some(250), Some(250), Some(250)]);
    assert_eq!(r.reached_all, Some(250));
    assert!(r.windows[0].solved_all >= 600);
    assert_eq!(r.champion, Some(Genome::bridge_builder()));
}

#[test]
fn the_worst_is_replaced_by_a_child_of_the_other_two() {
    let zero = Genome::new(NetworkShape::default(), vec![0.0; 44]).unwrap();
    let mut cfg = config();
    cfg.ga.p_mutation = 0.0;
    for seed in 0..20 {
        let genomes = vec![Genome::bridge_builder(), zero.clone(), zero.clone()];
        let mut e = Evolution::with_population(seed, &cfg, genomes).unwrap();
        let mut runner = Runner::new(20, 20, cfg.shunting, cfg.episode).unwrap();
        let t = e.draw();
        let mut sorted = t.contestants;
        sorted.sort();
        assert_eq!(sorted, [0, 1, 2]);
        let solved = e.evaluate(&t, &mut runner);
        let applied = e.apply(&t, &solved);
        let builder = t.contestants.iter().position(|&i| i == 0).unwrap();
        for (c, (maps, &fitness)) in solved.iter().zip(&applied.fitness).enumerate() {
            let wins = maps.iter().filter(|&&s| s).count() as u32;
            assert_eq!(fitness, if c == builder { wins * 100 } else { 0 });
        }
        assert!(
            applied.fitness[builder] > 0,
            "seed {seed}: the builder failed every map"
        );
        // One of the two (tied) zero genomes goes; the builder stays.
        let loser = applied
            .loser
            .expect("the builder solved a map, so someone loses");
        assert_ne!(loser, builder);
        assert_eq!(e.genomes()[0], Genome::bridge_builder());
        // The child: each chromosome whole from a parent, or one cut between them.
        let child = &e.genomes()[t.contestants[loser]];
        for k in 0..9 {
            let (c, a, z) = (
                child.chromosome(k),
                Genome::bridge_builder(),
                zero.chromosome(k),
            );
            let a = a.chromosome(k);
            let from = |j: usize| {
                if c[j] == a[j] && c[j] == z[j] {
                    0
                } else if c[j] == a[j] {
                    1
                } else {
                    2
                }
            };
            assert!(c.iter().enumerate().all(|(j, &w)| w == a[j] || w == z[j]));
            let sources: Vec<u8> = (0..c.len()).map(from).filter(|&s| s != 0).collect();
            assert!(
                sources.windows(2).filter(|p| p[0] != p[1]).count() <= 1,
                "{k}: {c:?}"
            );
        }
        assert_eq!(e.tournaments(), 1);
    }
}

#[test]
fn until_failure_evaluation_never_solves_a_later_map_without_the_earlier_ones() {
    let mut cfg = config();
    cfg.ga.evaluation = Evaluation::UntilFailure;
    let r = evolve(2, &cfg, 3000, &mut |_| {}).unwrap();
    for w in &r.windows {
        assert!(
            w.solved[2] <= w.solved[1] && w.solved[1] <= w.solved[0],
            "{w:?}"
        );
        assert_eq!(w.solved_all, w.solved[2]);
    }
    assert!(r.windows.last().unwrap().solved[0] > 0);
}

#[test]
fn all_tied_tournaments_replace_nobody_when_spared() {
    let zero = Genome::new(NetworkShape::default(), vec![0.0; 44]).unwrap();
    let zeros = vec![zero.clone(), zero.clone(), zero.clone()];
    for (ties, replaced) in [(Ties::Random, true), (Ties::SpareAllTied, false)] {
        let mut cfg = config();
        cfg.ga.ties = ties;
        cfg.ga.p_mutation = 1.0;
        let mut e = Evolution::with_population(1, &cfg, zeros.clone()).unwrap();
        let t = e.draw();
        // Nobody solves anything: all three tie at 0.
        let applied = e.apply(&t, &[[false; 3]; 3]);
        assert_eq!(applied.fitness, [0, 0, 0]);
        assert_eq!(applied.loser.is_some(), replaced, "{ties:?}");
        let changed = e.genomes().iter().filter(|g| **g != zero).count();
        assert_eq!(changed, usize::from(replaced), "{ties:?}");
        // Two tied worst: one of them goes under either rule.
        let applied = e.apply(&t, &[[true, false, false], [false; 3], [false; 3]]);
        assert!(matches!(applied.loser, Some(1 | 2)), "{ties:?}");
        assert_eq!(e.tournaments(), 2);
    }
}

#[test]
fn a_staged_curriculum_plays_map_1_alone_until_it_is_learnt() {
    let mut cfg = config();
    cfg.ga.curriculum = Curriculum::Staged;
    let mut e = Evolution::new(3, &cfg).unwrap();
    assert_eq!(e.maps_in_play(), 1);
    let r = e.run(6000, &mut |_| {}).unwrap();
    let learnt = r.reached_80[0].expect("seed 3 learns map 1 within 6000 tournaments");
    for w in &r.windows {
        if w.tournaments <= learnt {
            assert_eq!((w.solved[1], w.solved[2]), (0, 0), "{w:?}");
        }
    }
    assert!(
        r.windows
            .iter()
            .any(|w| w.tournaments > learnt && w.solved[1] > 0),
        "maps 2 and 3 come into play after map 1 is learnt"
    );
    assert_eq!(e.maps_in_play(), 3);
    // The default plays all three from the start.
    assert_eq!(Evolution::new(3, &config()).unwrap().maps_in_play(), 3);
}

#[test]
fn bad_populations_are_refused() {
    let biased = Genome::new(
        NetworkShape {
            hidden: 4,
            biases: true,
        },
        vec![0.0; 53],
    )
    .unwrap();
    let e = Evolution::with_population(1, &config(), vec![biased; 3]);
    assert!(e.err().unwrap().to_string().contains("network shape"));
    let e = Evolution::with_population(1, &config(), vec![Genome::bridge_builder(); 2]);
    assert!(e.err().unwrap().to_string().contains("ga.population = 2"));
}

#[test]
fn seed_3_reproduces_the_readme_run_bit_for_bit() {
    // The README's and Table 1's seed 3: map 1 at 3,250 tournaments, map 2 at 6,750,
    // map 3 at 7,000, and all three in one window at 7,250, where the stopping rule ends
    // the run. Any change to the model, the GA or the random streams shows here, on
    // every machine.
    let r = evolve(3, &config(), 20_000, &mut |_| {}).unwrap();
    assert_eq!(r.reached_80, [Some(3250), Some(6750), Some(7000)]);
    assert_eq!((r.tournaments, r.stopped), (7250, StopReason::Criterion));
    let last = r.windows.last().unwrap();
    assert!(last.solved_all >= 600, "{last:?}");
}

#[test]
fn a_run_resumed_from_any_checkpoint_ends_as_the_undisturbed_run() {
    let mut cfg = config();
    cfg.ga.window = 50;
    cfg.ga.solved_threshold = 120;
    let limit = 900;
    let mut saved = Vec::new();
    let whole = Evolution::new(3, &cfg)
        .unwrap()
        .run_checkpointed(limit, &mut |_| {}, 4, &mut |c| {
            // Through the file format: JSON, read back.
            saved.push(serde_json::to_string(c).map_err(|e| e.to_string())?);
            Ok(())
        })
        .unwrap();
    assert_eq!(whole, evolve(3, &cfg, limit, &mut |_| {}).unwrap());
    // Every 4th window of 50 tournaments: after 200, 400, 600 and 800.
    let at: Vec<u64> = saved
        .iter()
        .map(|s| serde_json::from_str::<Checkpoint>(s).unwrap().tournaments)
        .collect();
    assert_eq!(at, vec![200, 400, 600, 800]);
    for text in &saved {
        let c: Checkpoint = serde_json::from_str(text).unwrap();
        assert_eq!(c.max_tournaments, limit);
        let mut e = Evolution::resume(c).unwrap();
        let resumed = e.run(limit, &mut |_| {}).unwrap();
        assert_eq!(resumed, whole);
    }
    // A checkpoint that does not add up is refused with the reason.
    let mut c: Checkpoint = serde_json::from_str(&saved[0]).unwrap();
    c.genomes.pop();
    let e = Evolution::resume(c).err().unwrap().to_string();
    assert_eq!(
        e,
        "checkpoint is inconsistent: 249 genomes for a population of 250"
    );
    let mut c: Checkpoint = serde_json::from_str(&saved[0]).unwrap();
    c.format = 7;
    assert!(
        Evolution::resume(c)
            .err()
            .unwrap()
            .to_string()
            .contains("format 7")
    );
}
