//! The episode rules as a state machine.
//!
//! The episode says what it needs next ([`Request`]): a decision for the animat's current
//! state, a move, or nothing because it is over. The caller answers with
//! [`Episode::decide`] (the action part of the decision network's output) and
//! [`Episode::move_to`] (the planner's next cell). The in-process runner and the world
//! node both drive this one machine, so both apply exactly the same rules.
//!
//! One step (see `docs/decisions/0003-episode-step.md`):
//! 1. Decide for the state at the start of the step, and attempt that decision's action
//!    (pick up: only on a stone while not carrying; put down: only on grass while carrying).
//! 2. If the action changed the state, decide again for the new state; this second
//!    decision only steers (its action waits for the next step), so a step holds at most
//!    one action and can never loop.
//! 3. Move one cell (to the planner's choice, which is a neighbour or, when the planner
//!    stays, the same cell). Onto a trap: trapped. Onto the resource: success. Onto water:
//!    decide at once; put down while carrying bridges the cell (it becomes grass),
//!    anything else drowns.
//! 4. The Fig. 5 wall may move; then the step limit ends the episode.
//!
//! A step that changed nothing (no action, a stay, no wall still to move) repeats for ever,
//! because the decision network and the landscape are functions of what did not change;
//! the episode ends there as [`Outcome::Stalled`], with the same (zero) reward a time-out
//! would have given.

use rc_msgs::parameters::{Described, leaves};
use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::maps::{Instance, Wall, WallTrigger};
use rc_core::{Action, Class, Grid, Percept};
use rc_lattice::Cell;

/// How an episode ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Outcome {
    /// Reached the resource.
    Success,
    /// Moved onto water without bridging it.
    Drowned,
    /// Moved onto a trap (or the moving wall landed on the animat).
    Trapped,
    /// Used up the step limit.
    TimedOut,
    /// Reached a step that changes nothing and so would repeat until the limit.
    Stalled,
}

impl Outcome {
    /// Whether the animat reached the resource.
    pub fn solved(self) -> bool {
        self == Outcome::Success
    }
}

/// What the episode needs next.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Request {
    /// A decision for this state.
    Decide(Percept),
    /// A move: the next cell, from the latest decision's iota values.
    Move,
    /// Nothing: the episode is over, with this outcome.
    Done(Outcome),
}

/// Something that changed the world or the animat, for logs and analysis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "kind")]
#[allow(missing_docs)] // the fields: the step it happened in, and where
pub enum Event {
    /// A stone picked up from `cell`.
    PickedUp { step: u32, cell: Cell },
    /// A stone put down on grass at `cell`.
    PutDown { step: u32, cell: Cell },
    /// A stone put down on water at `cell`, which became a bridge cell.
    Bridged { step: u32, cell: Cell },
    /// The Fig. 5 wall slid down to start at row `top`.
    WallMoved { step: u32, top: u16 },
}

/// The rules of an episode that the paper leaves open.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct EpisodeRules {
    /// Moves before the episode ends with no reward (decision record 0002: 200, which
    /// the paper does not state).
    pub step_limit: u32,
    /// Which decision steers a step whose action changed the animat's state.
    pub step_order: StepOrder,
}

impl Default for EpisodeRules {
    fn default() -> Self {
        EpisodeRules {
            step_limit: 200,
            step_order: StepOrder::ActThenSteer,
        }
    }
}

impl Described for EpisodeRules {
    fn descriptions() -> Vec<(String, &'static str)> {
        leaves(&[
            ("step_limit", "Moves before an episode ends unsolved (timed out)."),
            (
                "step_order",
                "act_then_steer: act, then decide again to steer the move; one_decision: one decision acts and steers.",
            ),
        ])
        .collect()
    }
}

impl EpisodeRules {
    /// The default rules with another step limit.
    pub fn with_limit(step_limit: u32) -> EpisodeRules {
        EpisodeRules {
            step_limit,
            ..EpisodeRules::default()
        }
    }
}

/// Which decision steers a step in which an action changed the animat's state.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StepOrder {
    /// Act, then decide again for the new state; that decision steers the move (so an
    /// animat that picks up a stone leaves with the carrying state's iota values in the
    /// same step). Default.
    ActThenSteer,
    /// One decision per step: the decision made at the start of the step both acts and
    /// steers, with the iota values of the state before its action.
    OneDecision,
}

/// Input the episode cannot take now.
#[derive(Debug, Error, PartialEq, Eq)]
pub enum EpisodeError {
    /// Any input after the end.
    #[error("the episode is over ({0:?}) and takes no more input")]
    Finished(Outcome),
    /// A move where a decision is due.
    #[error("the episode expects a decision, not a move")]
    ExpectsDecision,
    /// A decision where a move is due.
    #[error("the episode expects a move, not a decision")]
    ExpectsMove,
    /// A move that is not a step to a neighbour on the grid, nor a stay.
    #[error("move from {from} to {to} is not to an 8-neighbour inside the grid or a stay")]
    BadMove {
        /// Where the animat is.
        from: Cell,
        /// Where the move would take it.
        to: Cell,
    },
}

/// Where the episode is within a step (what [`Episode::request`] asks for, and why).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    /// Start of a step: the decision's action is attempted.
    Act,
    /// After an action changed the state: the decision only steers.
    Steer,
    /// The decision is in: the planner's next cell is due.
    Move,
    /// Just moved onto water: bridge or drown.
    Water,
    /// Over, with this outcome.
    Done(Outcome),
}

/// One animat in one instance.
#[derive(Clone, Debug)]
pub struct Episode {
    grid: Grid,
    position: Cell,
    carrying: bool,
    step: u32,
    rules: EpisodeRules,
    phase: Phase,
    acted: bool,
    version: u64,
    bridges: u32,
    first_bridge_row: Option<u16>,
    wall: Option<Wall>,
    wall_moved: bool,
    resource_row: u16,
    events: Vec<Event>,
}

impl Episode {
    /// The episode at step 0 on `instance`, asking for the first decision.
    pub fn new(instance: &Instance, rules: EpisodeRules) -> Episode {
        Episode {
            grid: instance.grid.clone(),
            position: instance.start,
            carrying: false,
            step: 0,
            rules,
            phase: if rules.step_limit == 0 {
                Phase::Done(Outcome::TimedOut)
            } else {
                Phase::Act
            },
            acted: false,
            version: 0,
            bridges: 0,
            first_bridge_row: None,
            wall: instance.wall,
            wall_moved: false,
            resource_row: instance.resource.y,
            events: Vec::new(),
        }
    }

    /// What the episode needs next.
    pub fn request(&self) -> Request {
        match self.phase {
            Phase::Act | Phase::Steer | Phase::Water => Request::Decide(self.state()),
            Phase::Move => Request::Move,
            Phase::Done(o) => Request::Done(o),
        }
    }

    /// Where in its step the episode is.
    pub fn phase(&self) -> Phase {
        self.phase
    }

    /// What the animat perceives: the class underfoot and whether it carries a stone.
    pub fn state(&self) -> Percept {
        Percept {
            class: self.grid.get(self.position),
            carrying: self.carrying,
        }
    }

    /// The grid as it is now (stones moved, bridges laid, the wall where it is).
    pub fn grid(&self) -> &Grid {
        &self.grid
    }

    /// The animat's cell.
    pub fn position(&self) -> Cell {
        self.position
    }

    /// Whether the animat carries a stone.
    pub fn carrying(&self) -> bool {
        self.carrying
    }

    /// Moves made so far.
    pub fn step(&self) -> u32 {
        self.step
    }

    /// Incremented at every change of the grid: a landscape is valid for one version.
    pub fn version(&self) -> u64 {
        self.version
    }

    /// Bridge cells laid so far.
    pub fn bridges(&self) -> u32 {
        self.bridges
    }

    /// How the episode ended, once it has.
    pub fn outcome(&self) -> Option<Outcome> {
        match self.phase {
            Phase::Done(o) => Some(o),
            _ => None,
        }
    }

    /// Everything that changed the world or the animat, in order.
    pub fn events(&self) -> &[Event] {
        &self.events
    }

    /// Answers a [`Request::Decide`] with the decision's action.
    pub fn decide(&mut self, action: Action) -> Result<(), EpisodeError> {
        match self.phase {
            Phase::Done(o) => Err(EpisodeError::Finished(o)),
            Phase::Move => Err(EpisodeError::ExpectsMove),
            Phase::Steer => {
                self.phase = Phase::Move;
                Ok(())
            }
            Phase::Act => {
                self.acted = self.act(action);
                self.phase = if self.acted && self.rules.step_order == StepOrder::ActThenSteer {
                    Phase::Steer
                } else {
                    Phase::Move
                };
                Ok(())
            }
            Phase::Water => {
                if action == Action::PutDown && self.carrying {
                    self.carrying = false;
                    self.set(self.position, Class::Grass);
                    self.bridges += 1;
                    self.first_bridge_row.get_or_insert(self.position.y);
                    self.events.push(Event::Bridged {
                        step: self.step,
                        cell: self.position,
                    });
                    self.end_step();
                } else {
                    self.phase = Phase::Done(Outcome::Drowned);
                }
                Ok(())
            }
        }
    }

    /// Answers a [`Request::Move`] with the next cell: an 8-neighbour, or the current cell
    /// to stay.
    pub fn move_to(&mut self, to: Cell) -> Result<(), EpisodeError> {
        match self.phase {
            Phase::Done(o) => return Err(EpisodeError::Finished(o)),
            Phase::Move => {}
            _ => return Err(EpisodeError::ExpectsDecision),
        }
        let from = self.position;
        if !self.grid.contains(to) || from.chebyshev(to) > 1 {
            return Err(EpisodeError::BadMove { from, to });
        }
        self.position = to;
        self.step += 1;
        match self.grid.get(to) {
            Class::Trap => self.phase = Phase::Done(Outcome::Trapped),
            Class::Resource => self.phase = Phase::Done(Outcome::Success),
            Class::Water => self.phase = Phase::Water,
            Class::Grass | Class::Stone => {
                if to == from && !self.acted && !self.wall_pending() {
                    self.phase = Phase::Done(Outcome::Stalled);
                } else {
                    self.end_step();
                }
            }
        }
        Ok(())
    }

    fn act(&mut self, action: Action) -> bool {
        let here = self.grid.get(self.position);
        match action {
            Action::PickUp if here == Class::Stone && !self.carrying => {
                self.carrying = true;
                self.set(self.position, Class::Grass);
                self.events.push(Event::PickedUp {
                    step: self.step,
                    cell: self.position,
                });
                true
            }
            Action::PutDown if here == Class::Grass && self.carrying => {
                self.carrying = false;
                self.set(self.position, Class::Stone);
                self.events.push(Event::PutDown {
                    step: self.step,
                    cell: self.position,
                });
                true
            }
            _ => false,
        }
    }

    fn set(&mut self, cell: Cell, class: Class) {
        self.grid.set(cell, class);
        self.version += 1;
    }

    /// True while a wall is still to move at a future step, so a stay is not a stall.
    fn wall_pending(&self) -> bool {
        !self.wall_moved
            && matches!(self.wall, Some(Wall { trigger: WallTrigger::AtStep(n), .. }) if n >= self.step)
    }

    fn end_step(&mut self) {
        self.acted = false;
        if let Some(wall) = self.wall {
            let due = match wall.trigger {
                WallTrigger::AtStep(n) => self.step >= n,
                WallTrigger::AfterBridgeCells(n) => self.bridges >= n,
            };
            if due && !self.wall_moved {
                self.wall_moved = true;
                self.move_wall(wall);
                if self.grid.get(self.position) == Class::Trap {
                    self.phase = Phase::Done(Outcome::Trapped);
                    return;
                }
            }
        }
        self.phase = if self.step >= self.rules.step_limit {
            Phase::Done(Outcome::TimedOut)
        } else {
            Phase::Act
        };
    }

    fn move_wall(&mut self, wall: Wall) {
        for y in wall.top..wall.top + wall.length {
            self.set(Cell::new(wall.column, y), Class::Grass);
        }
        let centre = self.first_bridge_row.unwrap_or(self.resource_row);
        let top = centre
            .saturating_sub(wall.length / 2)
            .min(self.grid.height() - wall.length);
        for y in top..top + wall.length {
            self.set(Cell::new(wall.column, y), Class::Trap);
        }
        self.events.push(Event::WallMoved {
            step: self.step,
            top,
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A hand-made instance: `rows` of class letters, the animat starting at `start`.
    fn instance(rows: &[&str], start: (u16, u16)) -> Instance {
        Instance::custom(Grid::parse(rows).unwrap(), Cell::new(start.0, start.1)).unwrap()
    }

    fn rules(step_limit: u32) -> EpisodeRules {
        EpisodeRules::with_limit(step_limit)
    }

    fn state(class: Class, carrying: bool) -> Request {
        Request::Decide(Percept { class, carrying })
    }

    #[test]
    fn drowning_without_a_stone() {
        let mut ep = Episode::new(&instance(&["..w.r"], (1, 0)), rules(10));
        assert_eq!(ep.request(), state(Class::Grass, false));
        ep.decide(Action::None).unwrap();
        assert_eq!(ep.request(), Request::Move);
        ep.move_to(Cell::new(2, 0)).unwrap();
        // Onto water: the network is consulted at once.
        assert_eq!(ep.request(), state(Class::Water, false));
        // Putting down without a stone does not help.
        ep.decide(Action::PutDown).unwrap();
        assert_eq!(ep.request(), Request::Done(Outcome::Drowned));
        assert_eq!(ep.step(), 1);
        assert_eq!(
            ep.decide(Action::None),
            Err(EpisodeError::Finished(Outcome::Drowned))
        );
    }

    #[test]
    fn drowning_while_carrying_but_not_putting_down() {
        let mut ep = Episode::new(&instance(&["s.w.r"], (0, 0)), rules(10));
        ep.decide(Action::PickUp).unwrap();
        ep.decide(Action::None).unwrap();
        ep.move_to(Cell::new(1, 0)).unwrap();
        ep.decide(Action::None).unwrap();
        ep.move_to(Cell::new(2, 0)).unwrap();
        assert_eq!(ep.request(), state(Class::Water, true));
        ep.decide(Action::PickUp).unwrap();
        assert_eq!(ep.outcome(), Some(Outcome::Drowned));
    }

    #[test]
    fn pick_up_then_bridge_turns_water_into_grass() {
        let mut ep = Episode::new(&instance(&["sw.r"], (0, 0)), rules(10));
        // On a stone, not carrying: pick up works, and the cell becomes grass.
        assert_eq!(ep.request(), state(Class::Stone, false));
        ep.decide(Action::PickUp).unwrap();
        assert!(ep.carrying());
        assert_eq!(ep.grid().get(Cell::new(0, 0)), Class::Grass);
        assert_eq!(ep.version(), 1);
        // The state changed, so the network is consulted again (for steering only).
        assert_eq!(ep.request(), state(Class::Grass, true));
        ep.decide(Action::PutDown).unwrap();
        assert_eq!(
            ep.request(),
            Request::Move,
            "the steering decision's action waits"
        );
        assert!(ep.carrying());
        ep.move_to(Cell::new(1, 0)).unwrap();
        assert_eq!(ep.request(), state(Class::Water, true));
        ep.decide(Action::PutDown).unwrap();
        // Bridged: the water is grass now, the stone is used up, the episode goes on.
        assert_eq!(ep.grid().get(Cell::new(1, 0)), Class::Grass);
        assert!(!ep.carrying());
        assert_eq!(ep.bridges(), 1);
        assert_eq!(ep.request(), state(Class::Grass, false));
        assert_eq!(
            ep.events(),
            &[
                Event::PickedUp {
                    step: 0,
                    cell: Cell::new(0, 0)
                },
                Event::Bridged {
                    step: 1,
                    cell: Cell::new(1, 0)
                }
            ]
        );
        ep.decide(Action::None).unwrap();
        ep.move_to(Cell::new(2, 0)).unwrap();
        ep.decide(Action::None).unwrap();
        ep.move_to(Cell::new(3, 0)).unwrap();
        assert_eq!(ep.request(), Request::Done(Outcome::Success));
        assert_eq!(ep.step(), 3);
    }

    #[test]
    fn one_decision_per_step_acts_and_steers() {
        let one = EpisodeRules {
            step_order: StepOrder::OneDecision,
            ..rules(10)
        };
        let mut ep = Episode::new(&instance(&["sw.r"], (0, 0)), one);
        assert_eq!(ep.request(), state(Class::Stone, false));
        ep.decide(Action::PickUp).unwrap();
        assert!(ep.carrying());
        // No second decision: the move follows straight away.
        assert_eq!(ep.request(), Request::Move);
        ep.move_to(Cell::new(1, 0)).unwrap();
        // Water still asks at once, and the next step starts with a decision.
        assert_eq!(ep.request(), state(Class::Water, true));
        ep.decide(Action::PutDown).unwrap();
        assert_eq!(ep.request(), state(Class::Grass, false));
        // A stay after an action is not a stall in either order.
        let mut ep = Episode::new(&instance(&["s.r"], (0, 0)), one);
        ep.decide(Action::PickUp).unwrap();
        ep.move_to(Cell::new(0, 0)).unwrap();
        assert_eq!(ep.request(), state(Class::Grass, true));
    }

    #[test]
    fn pick_up_only_on_a_stone_and_only_when_not_carrying() {
        // On grass: nothing to pick up.
        let mut ep = Episode::new(&instance(&[".s..r"], (0, 0)), rules(10));
        ep.decide(Action::PickUp).unwrap();
        assert_eq!(ep.request(), Request::Move);
        assert!(!ep.carrying());
        assert_eq!(ep.version(), 0);
        // On a stone while carrying: the second stone stays.
        let mut ep = Episode::new(&instance(&["ss..r"], (0, 0)), rules(10));
        ep.decide(Action::PickUp).unwrap();
        ep.decide(Action::None).unwrap();
        ep.move_to(Cell::new(1, 0)).unwrap();
        assert_eq!(ep.request(), state(Class::Stone, true));
        ep.decide(Action::PickUp).unwrap();
        assert_eq!(ep.request(), Request::Move);
        assert_eq!(ep.grid().get(Cell::new(1, 0)), Class::Stone);
    }

    #[test]
    fn put_down_on_grass_leaves_a_stone_and_nowhere_else() {
        let mut ep = Episode::new(&instance(&["s...r"], (0, 0)), rules(10));
        ep.decide(Action::PickUp).unwrap();
        ep.decide(Action::None).unwrap();
        ep.move_to(Cell::new(1, 0)).unwrap();
        assert_eq!(ep.request(), state(Class::Grass, true));
        ep.decide(Action::PutDown).unwrap();
        assert_eq!(ep.grid().get(Cell::new(1, 0)), Class::Stone);
        assert!(!ep.carrying());
        assert_eq!(ep.request(), state(Class::Stone, false));
        assert_eq!(
            ep.events()[1],
            Event::PutDown {
                step: 1,
                cell: Cell::new(1, 0)
            }
        );
        // Not carrying: put down does nothing.
        ep.decide(Action::PutDown).unwrap();
        assert_eq!(ep.request(), Request::Move);
        // Carrying, on a stone: nothing either.
        let mut ep = Episode::new(&instance(&["ss..r"], (0, 0)), rules(10));
        ep.decide(Action::PickUp).unwrap();
        ep.decide(Action::None).unwrap();
        ep.move_to(Cell::new(1, 0)).unwrap();
        ep.decide(Action::PutDown).unwrap();
        assert_eq!(ep.request(), Request::Move);
        assert!(ep.carrying());
    }

    #[test]
    fn a_trap_kills() {
        let mut ep = Episode::new(&instance(&[".t.r"], (0, 0)), rules(10));
        ep.decide(Action::None).unwrap();
        ep.move_to(Cell::new(1, 0)).unwrap();
        assert_eq!(ep.request(), Request::Done(Outcome::Trapped));
        assert_eq!(
            ep.move_to(Cell::new(2, 0)),
            Err(EpisodeError::Finished(Outcome::Trapped))
        );
    }

    #[test]
    fn the_step_limit_ends_the_episode_without_reward() {
        let mut ep = Episode::new(&instance(&["...r"], (0, 0)), rules(3));
        for (n, x) in [1, 0, 1].into_iter().enumerate() {
            assert_eq!(ep.request(), state(Class::Grass, false));
            ep.decide(Action::None).unwrap();
            ep.move_to(Cell::new(x, 0)).unwrap();
            assert_eq!(ep.step(), n as u32 + 1);
        }
        assert_eq!(ep.request(), Request::Done(Outcome::TimedOut));
        // Reaching the resource on the last allowed move still counts.
        let mut ep = Episode::new(&instance(&[".r"], (0, 0)), rules(1));
        ep.decide(Action::None).unwrap();
        ep.move_to(Cell::new(1, 0)).unwrap();
        assert_eq!(ep.outcome(), Some(Outcome::Success));
        assert!(
            Episode::new(&instance(&[".r"], (0, 0)), rules(0)).outcome() == Some(Outcome::TimedOut)
        );
    }

    #[test]
    fn a_step_that_changes_nothing_is_a_stall() {
        let mut ep = Episode::new(&instance(&["s..r"], (1, 0)), rules(100));
        ep.decide(Action::None).unwrap();
        ep.move_to(Cell::new(1, 0)).unwrap();
        assert_eq!(ep.request(), Request::Done(Outcome::Stalled));
        assert_eq!(ep.step(), 1);
        // A stay in a step that acted is not a stall: the next step sees a new state.
        let mut ep = Episode::new(&instance(&["s..r"], (0, 0)), rules(100));
        ep.decide(Action::PickUp).unwrap();
        ep.decide(Action::None).unwrap();
        ep.move_to(Cell::new(0, 0)).unwrap();
        assert_eq!(ep.request(), state(Class::Grass, true));
    }

    #[test]
    fn moves_must_be_to_a_neighbour_and_answer_the_request() {
        let mut ep = Episode::new(&instance(&["...r", "...."], (0, 0)), rules(10));
        assert_eq!(
            ep.move_to(Cell::new(1, 0)),
            Err(EpisodeError::ExpectsDecision)
        );
        ep.decide(Action::None).unwrap();
        assert_eq!(ep.decide(Action::None), Err(EpisodeError::ExpectsMove));
        let far = Cell::new(2, 0);
        assert_eq!(
            ep.move_to(far),
            Err(EpisodeError::BadMove {
                from: Cell::new(0, 0),
                to: far
            })
        );
        let outside = Cell::new(0, 5);
        assert!(matches!(
            ep.move_to(outside),
            Err(EpisodeError::BadMove { .. })
        ));
        // A rejected move changes nothing; a diagonal one is fine.
        assert_eq!(ep.request(), Request::Move);
        ep.move_to(Cell::new(1, 1)).unwrap();
        assert_eq!(ep.position(), Cell::new(1, 1));
    }

    fn fig5(trigger: WallTrigger) -> Instance {
        // River in columns 1-3, wall column 4 with a 3-cell wall at the top, resource at
        // (6, 3) on a 7x7 grid.
        let rows = [
            ".wwwt..", ".wwwt..", ".wwwt..", ".www..r", ".www...", ".www...", ".www...",
        ];
        let mut i = instance(&rows, (0, 3));
        i.river_x = 1;
        i.river_width = 3;
        i.wall = Some(Wall {
            column: 4,
            top: 0,
            length: 3,
            trigger,
        });
        i
    }

    /// Paces between (0, 3) and (0, 4).
    fn walk_in_place(ep: &mut Episode, steps: u32) {
        for _ in 0..steps {
            ep.decide(Action::None).unwrap();
            let y = if ep.position().y == 3 { 4 } else { 3 };
            ep.move_to(Cell::new(0, y)).unwrap();
        }
    }

    #[test]
    fn the_wall_moves_at_its_step_to_the_resource_row_without_a_bridge() {
        let mut ep = Episode::new(&fig5(WallTrigger::AtStep(2)), rules(50));
        walk_in_place(&mut ep, 1);
        assert_eq!(ep.grid().get(Cell::new(4, 0)), Class::Trap);
        let v = ep.version();
        walk_in_place(&mut ep, 1);
        // Centred on row 3 (the resource's): rows 2, 3, 4.
        let column: Vec<Class> = (0..7).map(|y| ep.grid().get(Cell::new(4, y))).collect();
        use Class::{Grass as G, Trap as T};
        assert_eq!(column, vec![G, G, T, T, T, G, G]);
        assert!(ep.version() > v);
        assert_eq!(ep.events(), &[Event::WallMoved { step: 2, top: 2 }]);
        // It moves once.
        walk_in_place(&mut ep, 3);
        assert_eq!(ep.events().len(), 1);
    }

    #[test]
    fn the_wall_moves_after_bridge_cells_and_blocks_the_first_bridge_row() {
        // Stones at (0, 5) and (0, 6); bridge from (1, 6).
        let mut inst = fig5(WallTrigger::AfterBridgeCells(1));
        inst.grid.set(Cell::new(0, 6), Class::Stone);
        inst.start = Cell::new(0, 6);
        let mut ep = Episode::new(&inst, rules(50));
        ep.decide(Action::PickUp).unwrap();
        ep.decide(Action::None).unwrap();
        ep.move_to(Cell::new(1, 6)).unwrap();
        ep.decide(Action::PutDown).unwrap();
        // First bridge cell on row 6: the wall (3 long) is clamped to rows 4-6.
        let column: Vec<Class> = (0..7).map(|y| ep.grid().get(Cell::new(4, y))).collect();
        use Class::{Grass as G, Trap as T};
        assert_eq!(column, vec![G, G, G, G, T, T, T]);
        assert_eq!(ep.events()[2], Event::WallMoved { step: 1, top: 4 });
    }

    #[test]
    fn a_wall_landing_on_the_animat_kills_it() {
        let mut inst = fig5(WallTrigger::AtStep(1));
        inst.grid = Grid::parse(&[
            ".wwwt..", ".wwwt..", ".wwwt..", ".www..r", ".www...", ".www...", ".www...",
        ])
        .unwrap();
        inst.start = Cell::new(5, 3);
        let mut ep = Episode::new(&inst, rules(50));
        ep.decide(Action::None).unwrap();
        ep.move_to(Cell::new(4, 3)).unwrap();
        assert_eq!(ep.outcome(), Some(Outcome::Trapped));
    }

    #[test]
    fn a_pending_wall_turns_a_stay_into_waiting_not_a_stall() {
        let mut ep = Episode::new(&fig5(WallTrigger::AtStep(3)), rules(50));
        for _ in 0..3 {
            ep.decide(Action::None).unwrap();
            ep.move_to(Cell::new(0, 3)).unwrap();
        }
        assert_eq!(ep.request(), state(Class::Grass, false));
        assert_eq!(ep.events().len(), 1);
        ep.decide(Action::None).unwrap();
        ep.move_to(Cell::new(0, 3)).unwrap();
        assert_eq!(ep.outcome(), Some(Outcome::Stalled));
    }
}
