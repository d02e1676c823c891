//! Property tests of the episode rules: any grid, any start, any sequence of decisions
//! and moves (legal or not) from outside. The machine never panics, refuses what it
//! cannot take without changing anything, and keeps its books: every stone is on the
//! grid, carried, or in a bridge.

use proptest::prelude::*;
use rc_core::{Action, Class, Grid};
use rc_episode::wire::{check_spec, instance_from_spec, spec_of_instance};
use rc_lattice::Cell;
use rc_world::{
    Episode, EpisodeError, EpisodeRules, Instance, MapConfig, MapKind, Request, StepOrder,
};

fn class(i: u8) -> Class {
    Class::from_index(i as usize % 5).unwrap()
}

#[derive(Clone, Debug)]
enum Input {
    Decide(u8),
    /// A move by (dx, dy) from the animat; most are neighbours, some are not.
    Move(i8, i8),
}

fn inputs() -> impl Strategy<Value = Vec<Input>> {
    proptest::collection::vec(
        prop_oneof![
            (0u8..3).prop_map(Input::Decide),
            (-1i8..=1, -1i8..=1).prop_map(|(x, y)| Input::Move(x, y)),
            (-3i8..=3, -3i8..=3).prop_map(|(x, y)| Input::Move(x, y)),
        ],
        0..400,
    )
}

thread_local! {
    /// Specs the property accepted on this thread (proptest runs a property's cases on
    /// the thread that calls it): it must exercise both sides.
    static ACCEPTED: std::cell::Cell<u32> = const { std::cell::Cell::new(0) };
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 1500,
        // The same cases every run: a failure is one anyone can re-run.
        rng_seed: proptest::test_runner::RngSeed::Fixed(1),
        ..ProptestConfig::default()
    })]

    #[test]
    fn any_input_keeps_the_rules(
        width in 1u16..12,
        height in 1u16..12,
        cells in proptest::collection::vec(0u8..5, 144),
        start in any::<prop::sample::Index>(),
        limit in 0u32..60,
        one_decision in any::<bool>(),
        inputs in inputs(),
    ) {
        let n = width as usize * height as usize;
        let mut classes: Vec<Class> = cells[..n].iter().map(|&c| class(c)).collect();
        let s = start.index(n);
        classes[s] = Class::Grass;
        let grid = Grid::from_cells(width, height, classes).unwrap();
        let start = Cell::new((s % width as usize) as u16, (s / width as usize) as u16);
        let Ok(instance) = Instance::custom(grid, start) else { return Ok(()) };
        let rules = EpisodeRules {
            step_limit: limit,
            step_order: if one_decision { StepOrder::OneDecision } else { StepOrder::ActThenSteer },
        };
        let mut ep = Episode::new(&instance, rules);
        let stones = instance.grid.count(Class::Stone);
        let water = instance.grid.count(Class::Water);
        for input in inputs {
            let before = (ep.position(), ep.step(), ep.carrying(), ep.version(), ep.request());
            let r = match input {
                Input::Decide(a) => ep.decide([Action::None, Action::PickUp, Action::PutDown][a as usize]),
                Input::Move(dx, dy) => {
                    let p = ep.position();
                    let to = Cell::new(
                        (p.x as i32 + dx as i32).clamp(0, u16::MAX as i32) as u16,
                        (p.y as i32 + dy as i32).clamp(0, u16::MAX as i32) as u16,
                    );
                    ep.move_to(to)
                }
            };
            let after = (ep.position(), ep.step(), ep.carrying(), ep.version(), ep.request());
            match r {
                // Refused: nothing changed, and the refusal names the reason.
                Err(e) => {
                    prop_assert_eq!(before, after);
                    match (e, before.4) {
                        (EpisodeError::Finished(_), Request::Done(_)) => {}
                        (EpisodeError::ExpectsMove, Request::Move) => {}
                        (EpisodeError::ExpectsDecision, Request::Decide(_)) => {}
                        (EpisodeError::BadMove { .. }, Request::Move) => {}
                        (e, req) => prop_assert!(false, "{e:?} while asking {req:?}"),
                    }
                }
                Ok(()) => prop_assert!(!matches!(before.4, Request::Done(_))),
            }
            prop_assert!(ep.step() <= limit);
            prop_assert!(ep.grid().contains(ep.position()));
            // The stones' books.
            let on_grid = ep.grid().count(Class::Stone);
            prop_assert_eq!(on_grid + usize::from(ep.carrying()) + ep.bridges() as usize, stones);
            prop_assert_eq!(ep.grid().count(Class::Water) + ep.bridges() as usize, water);
        }
    }

    #[test]
    fn specs_from_outside_are_checked_not_trusted(
        kind in 0u8..6,
        seed in any::<u64>(),
        width in 0u16..30,
        height in 0u16..30,
        cells in proptest::collection::vec(prop_oneof![9 => 0u8..5, 1 => any::<u8>()], 0..900),
        fit in 0u8..4,
        start in (any::<u16>(), any::<u16>()),
        wall in (0u8..4, any::<u32>(), 0u16..40, 0u16..40, 0u16..40),
        genome in prop_oneof![
            Just(Vec::new()),
            proptest::collection::vec(prop_oneof![1 => Just(f64::NAN), 20 => -1.0f64..1.0], 0..60),
            proptest::collection::vec(-1.0f64..1.0, 44),
        ],
        hidden in 0u8..8,
        biases in any::<bool>(),
    ) {
        // Three times in four, as many cells as the size says (when there are enough).
        let mut cells = cells;
        let n = width as usize * height as usize;
        if fit > 0 && cells.len() >= n {
            cells.truncate(n);
        }
        let spec = rc_msgs::rc::EpisodeSpec {
            map_kind: kind,
            map_seed: seed,
            width,
            height,
            cells,
            start_x: start.0 % (width.max(1) + 2),
            start_y: start.1 % (height.max(1) + 2),
            wall_trigger: wall.0,
            wall_trigger_value: wall.1,
            wall_column: wall.2,
            wall_top: wall.3,
            wall_length: wall.4,
            genome,
            hidden,
            biases,
            ..Default::default()
        };
        // Never a panic; an accepted spec's instance goes back to the same spec.
        let accepted = check_spec(&spec).is_ok();
        ACCEPTED.with(|a| a.set(a.get() + u32::from(accepted)));
        if accepted {
            let instance = instance_from_spec(&spec, &MapConfig::default()).unwrap();
            if !spec.cells.is_empty() {
                let back = spec_of_instance(&instance);
                prop_assert_eq!(&back.cells, &spec.cells);
                prop_assert_eq!((back.start_x, back.start_y), (spec.start_x, spec.start_y));
            } else {
                prop_assert!(instance.kind != MapKind::Custom);
            }
        }
    }
}

#[test]
fn the_spec_property_sees_accepted_specs_too() {
    // Runs the property on its own (with the fixed seed, the same cases as the test).
    specs_from_outside_are_checked_not_trusted();
    // Counted on this thread alone, so the other test's run of the same property does
    // not add to it (with the fixed seed, 20 of the 1,500 specs are valid).
    let n = ACCEPTED.with(|a| a.get());
    assert!(n >= 20, "only {n} of the generated specs were valid");
}
