//! ROS 2's managed-node ("lifecycle") state machine, as ROS 2 Jazzy's `rcl_lifecycle`
//! has it: the states and transitions with its ids and labels, what `change_state`
//! accepts from each state, and the transition events it publishes. nav2's
//! `lifecycle_manager` drives its servers through exactly this graph.
//!
//! The labels and events are the ones an rclpy `LifecycleNode` (Jazzy, the same
//! `rcl_lifecycle`) reports, which `tests/suite/nav2.rs` compares: the callbacks'
//! transitions are labelled `transition_success`, `_failure` and `_error`, and every
//! event has timestamp 0 and an empty transition (rcl fills in only the states).
//!
//! ```
//! use rc_msgs::lifecycle::{CallbackReturn, Machine};
//! use rc_msgs::standard::lifecycle_msgs::{State, Transition};
//!
//! let mut node = Machine::default();
//! let ok = || CallbackReturn::Success;
//! let configure = Transition { id: Transition::TRANSITION_CONFIGURE, label: String::new() };
//! let (success, events) = node.change(&configure, |_| ok(), ok);
//! assert!(success);
//! assert_eq!(node.state().id, State::PRIMARY_STATE_INACTIVE);
//! // unconfigured -> configuring -> inactive
//! assert_eq!(events.len(), 2);
//! // By label, as `ros2 lifecycle set /planner_server activate` asks.
//! let activate = Transition { id: 0, label: "activate".into() };
//! assert!(node.change(&activate, |_| ok(), ok).0);
//! assert!(node.is_active());
//! ```

use crate::standard::lifecycle_msgs::{State, Transition, TransitionDescription, TransitionEvent};

/// Every state: its id and label.
pub const STATES: [(u8, &str); 11] = [
    (State::PRIMARY_STATE_UNKNOWN, "unknown"),
    (State::PRIMARY_STATE_UNCONFIGURED, "unconfigured"),
    (State::PRIMARY_STATE_INACTIVE, "inactive"),
    (State::PRIMARY_STATE_ACTIVE, "active"),
    (State::PRIMARY_STATE_FINALIZED, "finalized"),
    (State::TRANSITION_STATE_CONFIGURING, "configuring"),
    (State::TRANSITION_STATE_CLEANINGUP, "cleaningup"),
    (State::TRANSITION_STATE_SHUTTINGDOWN, "shuttingdown"),
    (State::TRANSITION_STATE_ACTIVATING, "activating"),
    (State::TRANSITION_STATE_DEACTIVATING, "deactivating"),
    (State::TRANSITION_STATE_ERRORPROCESSING, "errorprocessing"),
];

/// One edge of the graph: the transition's id and label, its start and goal states.
type Edge = (u8, &'static str, u8, u8);

const SUCCESS: &str = "transition_success";
const FAILURE: &str = "transition_failure";
const ERROR: &str = "transition_error";

/// The whole graph, in `rcl_lifecycle`'s order (`get_transition_graph` lists it so).
/// Ids below 10 are the public transitions a client may ask for; the rest follow a
/// callback's outcome.
pub const GRAPH: [Edge; 25] = {
    use State as S;
    use Transition as T;
    [
        (
            T::TRANSITION_CONFIGURE,
            "configure",
            S::PRIMARY_STATE_UNCONFIGURED,
            S::TRANSITION_STATE_CONFIGURING,
        ),
        (
            T::TRANSITION_ON_CONFIGURE_SUCCESS,
            SUCCESS,
            S::TRANSITION_STATE_CONFIGURING,
            S::PRIMARY_STATE_INACTIVE,
        ),
        (
            T::TRANSITION_ON_CONFIGURE_FAILURE,
            FAILURE,
            S::TRANSITION_STATE_CONFIGURING,
            S::PRIMARY_STATE_UNCONFIGURED,
        ),
        (
            T::TRANSITION_ON_CONFIGURE_ERROR,
            ERROR,
            S::TRANSITION_STATE_CONFIGURING,
            S::TRANSITION_STATE_ERRORPROCESSING,
        ),
        (
            T::TRANSITION_CLEANUP,
            "cleanup",
            S::PRIMARY_STATE_INACTIVE,
            S::TRANSITION_STATE_CLEANINGUP,
        ),
        (
            T::TRANSITION_ON_CLEANUP_SUCCESS,
            SUCCESS,
            S::TRANSITION_STATE_CLEANINGUP,
            S::PRIMARY_STATE_UNCONFIGURED,
        ),
        (
            T::TRANSITION_ON_CLEANUP_FAILURE,
            FAILURE,
            S::TRANSITION_STATE_CLEANINGUP,
            S::PRIMARY_STATE_INACTIVE,
        ),
        (
            T::TRANSITION_ON_CLEANUP_ERROR,
            ERROR,
            S::TRANSITION_STATE_CLEANINGUP,
            S::TRANSITION_STATE_ERRORPROCESSING,
        ),
        (
            T::TRANSITION_ACTIVATE,
            "activate",
            S::PRIMARY_STATE_INACTIVE,
            S::TRANSITION_STATE_ACTIVATING,
        ),
        (
            T::TRANSITION_ON_ACTIVATE_SUCCESS,
            SUCCESS,
            S::TRANSITION_STATE_ACTIVATING,
            S::PRIMARY_STATE_ACTIVE,
        ),
        (
            T::TRANSITION_ON_ACTIVATE_FAILURE,
            FAILURE,
            S::TRANSITION_STATE_ACTIVATING,
            S::PRIMARY_STATE_INACTIVE,
        ),
        (
            T::TRANSITION_ON_ACTIVATE_ERROR,
            ERROR,
            S::TRANSITION_STATE_ACTIVATING,
            S::TRANSITION_STATE_ERRORPROCESSING,
        ),
        (
            T::TRANSITION_DEACTIVATE,
            "deactivate",
            S::PRIMARY_STATE_ACTIVE,
            S::TRANSITION_STATE_DEACTIVATING,
        ),
        (
            T::TRANSITION_ON_DEACTIVATE_SUCCESS,
            SUCCESS,
            S::TRANSITION_STATE_DEACTIVATING,
            S::PRIMARY_STATE_INACTIVE,
        ),
        (
            T::TRANSITION_ON_DEACTIVATE_FAILURE,
            FAILURE,
            S::TRANSITION_STATE_DEACTIVATING,
            S::PRIMARY_STATE_ACTIVE,
        ),
        (
            T::TRANSITION_ON_DEACTIVATE_ERROR,
            ERROR,
            S::TRANSITION_STATE_DEACTIVATING,
            S::TRANSITION_STATE_ERRORPROCESSING,
        ),
        (
            T::TRANSITION_UNCONFIGURED_SHUTDOWN,
            "shutdown",
            S::PRIMARY_STATE_UNCONFIGURED,
            S::TRANSITION_STATE_SHUTTINGDOWN,
        ),
        (
            T::TRANSITION_INACTIVE_SHUTDOWN,
            "shutdown",
            S::PRIMARY_STATE_INACTIVE,
            S::TRANSITION_STATE_SHUTTINGDOWN,
        ),
        (
            T::TRANSITION_ACTIVE_SHUTDOWN,
            "shutdown",
            S::PRIMARY_STATE_ACTIVE,
            S::TRANSITION_STATE_SHUTTINGDOWN,
        ),
        (
            T::TRANSITION_ON_SHUTDOWN_SUCCESS,
            SUCCESS,
            S::TRANSITION_STATE_SHUTTINGDOWN,
            S::PRIMARY_STATE_FINALIZED,
        ),
        (
            T::TRANSITION_ON_SHUTDOWN_FAILURE,
            FAILURE,
            S::TRANSITION_STATE_SHUTTINGDOWN,
            S::PRIMARY_STATE_FINALIZED,
        ),
        (
            T::TRANSITION_ON_SHUTDOWN_ERROR,
            ERROR,
            S::TRANSITION_STATE_SHUTTINGDOWN,
            S::TRANSITION_STATE_ERRORPROCESSING,
        ),
        (
            T::TRANSITION_ON_ERROR_SUCCESS,
            SUCCESS,
            S::TRANSITION_STATE_ERRORPROCESSING,
            S::PRIMARY_STATE_UNCONFIGURED,
        ),
        (
            T::TRANSITION_ON_ERROR_FAILURE,
            FAILURE,
            S::TRANSITION_STATE_ERRORPROCESSING,
            S::PRIMARY_STATE_FINALIZED,
        ),
        (
            T::TRANSITION_ON_ERROR_ERROR,
            ERROR,
            S::TRANSITION_STATE_ERRORPROCESSING,
            S::PRIMARY_STATE_FINALIZED,
        ),
    ]
};

/// What a transition's callback returned (`TRANSITION_CALLBACK_SUCCESS`, `_FAILURE`,
/// `_ERROR`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CallbackReturn {
    /// Done: on to the transition's goal state.
    Success,
    /// Not done: back to the state it started from (shutting down ends anyway).
    Failure,
    /// Broken: to error processing, whose own callback decides what follows.
    Error,
}

impl CallbackReturn {
    fn label(self) -> &'static str {
        match self {
            CallbackReturn::Success => SUCCESS,
            CallbackReturn::Failure => FAILURE,
            CallbackReturn::Error => ERROR,
        }
    }
}

/// A managed node's place in the graph. It starts unconfigured, as every managed node
/// does.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Machine {
    current: u8,
}

impl Default for Machine {
    fn default() -> Machine {
        Machine {
            current: State::PRIMARY_STATE_UNCONFIGURED,
        }
    }
}

fn state(id: u8) -> State {
    let label = STATES.iter().find(|s| s.0 == id).map_or("", |s| s.1);
    State {
        id,
        label: label.to_string(),
    }
}

fn describe(&(id, label, start, goal): &Edge) -> TransitionDescription {
    TransitionDescription {
        transition: Transition {
            id,
            label: label.to_string(),
        },
        start_state: state(start),
        goal_state: state(goal),
    }
}

/// The event of a move from `start` to `goal`, as rcl publishes it.
fn event(start: u8, goal: u8) -> TransitionEvent {
    TransitionEvent {
        timestamp: 0,
        transition: Transition::default(),
        start_state: state(start),
        goal_state: state(goal),
    }
}

impl Machine {
    /// The current state.
    pub fn state(&self) -> State {
        state(self.current)
    }

    /// Whether the node does its work: only when active.
    pub fn is_active(&self) -> bool {
        self.current == State::PRIMARY_STATE_ACTIVE
    }

    /// Every state (`get_available_states`).
    pub fn states() -> Vec<State> {
        STATES.iter().map(|s| state(s.0)).collect()
    }

    /// The whole graph (`get_transition_graph`).
    pub fn graph() -> Vec<TransitionDescription> {
        GRAPH.iter().map(describe).collect()
    }

    /// What a client may ask for now (`get_available_transitions`).
    pub fn available(&self) -> Vec<TransitionDescription> {
        GRAPH
            .iter()
            .filter(|e| e.2 == self.current && e.0 < 10)
            .map(describe)
            .collect()
    }

    /// The public transition `request` names from the current state: by its label if
    /// it has one (as rclcpp looks it up), else by its id.
    fn public(&self, request: &Transition) -> Option<&'static Edge> {
        GRAPH.iter().find(|e| {
            e.2 == self.current
                && e.0 < 10
                && if request.label.is_empty() {
                    e.0 == request.id
                } else {
                    e.1 == request.label
                }
        })
    }

    /// Moves on from the transition state the machine is in, by `outcome`.
    fn finish(&mut self, outcome: CallbackReturn) -> TransitionEvent {
        let edge = GRAPH
            .iter()
            .find(|e| e.2 == self.current && e.0 >= 10 && e.1 == outcome.label());
        let start = self.current;
        // Every transition state has all three outcomes; a primary state none.
        self.current = edge.map_or(start, |e| e.3);
        event(start, self.current)
    }

    /// `change_state`: the transition `request` names, if the current state has it,
    /// with `callback` (given the transition's id) doing the node's part, and
    /// `on_error` the node's error processing when a callback returns
    /// [`CallbackReturn::Error`]. Returns whether the transition succeeded (a refused request
    /// and a failed or broken callback do not) and the events of every state change,
    /// in order.
    pub fn change(
        &mut self,
        request: &Transition,
        mut callback: impl FnMut(u8) -> CallbackReturn,
        mut on_error: impl FnMut() -> CallbackReturn,
    ) -> (bool, Vec<TransitionEvent>) {
        let Some(&(id, _, start, goal)) = self.public(request) else {
            return (false, Vec::new());
        };
        self.current = goal;
        let mut events = vec![event(start, goal)];
        let outcome = callback(id);
        events.push(self.finish(outcome));
        if self.current == State::TRANSITION_STATE_ERRORPROCESSING {
            let recovered = on_error();
            events.push(self.finish(recovered));
        }
        (outcome == CallbackReturn::Success, events)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn by_id(id: u8) -> Transition {
        Transition {
            id,
            label: String::new(),
        }
    }

    fn labels(events: &[TransitionEvent]) -> Vec<(String, String)> {
        events
            .iter()
            .map(|e| (e.start_state.label.clone(), e.goal_state.label.clone()))
            .collect()
    }

    fn pairs(list: &[(&str, &str)]) -> Vec<(String, String)> {
        list.iter()
            .map(|(a, b)| (a.to_string(), b.to_string()))
            .collect()
    }

    #[test]
    fn the_graph_names_every_state_and_each_transition_state_has_three_outcomes() {
        for (id, label, start, goal) in GRAPH {
            assert!(!state(start).label.is_empty() && !state(goal).label.is_empty());
            assert!(!label.is_empty(), "transition {id}");
        }
        for s in [10, 11, 12, 13, 14, 15] {
            let outcomes: Vec<&str> = GRAPH.iter().filter(|e| e.2 == s).map(|e| e.1).collect();
            assert_eq!(outcomes, [SUCCESS, FAILURE, ERROR], "state {s}");
        }
    }

    #[test]
    fn nav2s_bring_up_and_a_restart_go_through_the_states_rcl_reports() {
        let mut m = Machine::default();
        let ok = |_| CallbackReturn::Success;
        let mut all = Vec::new();
        for t in [1, 3, 4, 2, 1, 6] {
            let (success, events) = m.change(&by_id(t), ok, || CallbackReturn::Success);
            assert!(success, "transition {t}");
            all.extend(events);
        }
        assert_eq!(m.state(), state(State::PRIMARY_STATE_FINALIZED));
        assert_eq!(
            labels(&all),
            pairs(&[
                ("unconfigured", "configuring"),
                ("configuring", "inactive"),
                ("inactive", "activating"),
                ("activating", "active"),
                ("active", "deactivating"),
                ("deactivating", "inactive"),
                ("inactive", "cleaningup"),
                ("cleaningup", "unconfigured"),
                ("unconfigured", "configuring"),
                ("configuring", "inactive"),
                ("inactive", "shuttingdown"),
                ("shuttingdown", "finalized"),
            ])
        );
        assert!(
            all.iter()
                .all(|e| e.timestamp == 0 && e.transition == Transition::default())
        );
        // Nothing leaves finalized.
        assert!(m.available().is_empty());
        assert_eq!(
            m.change(&by_id(1), ok, || CallbackReturn::Success),
            (false, Vec::new())
        );
    }

    #[test]
    fn a_request_the_state_lacks_is_refused_and_changes_nothing() {
        let mut m = Machine::default();
        let called = std::cell::Cell::new(false);
        let cb = |_| {
            called.set(true);
            CallbackReturn::Success
        };
        // activate before configure; a private transition; a label from another state;
        // shutdown by the id of another state's shutdown.
        for t in [
            by_id(3),
            by_id(10),
            Transition {
                id: 1,
                label: "deactivate".into(),
            },
            by_id(Transition::TRANSITION_ACTIVE_SHUTDOWN),
        ] {
            assert_eq!(
                m.change(&t, cb, || CallbackReturn::Success),
                (false, Vec::new()),
                "{t:?}"
            );
        }
        assert!(!called.get());
        assert_eq!(m, Machine::default());
        let available: Vec<(u8, String)> = m
            .available()
            .into_iter()
            .map(|d| (d.transition.id, d.transition.label))
            .collect();
        assert_eq!(available, [(1, "configure".into()), (5, "shutdown".into())]);
    }

    #[test]
    fn a_failed_callback_returns_and_a_broken_one_goes_through_error_processing() {
        let mut m = Machine::default();
        let (success, events) = m.change(
            &by_id(1),
            |_| CallbackReturn::Failure,
            || CallbackReturn::Success,
        );
        assert!(!success);
        assert_eq!(m.state().label, "unconfigured");
        assert_eq!(
            labels(&events),
            pairs(&[
                ("unconfigured", "configuring"),
                ("configuring", "unconfigured")
            ])
        );
        let (success, events) = m.change(
            &by_id(1),
            |_| CallbackReturn::Error,
            || CallbackReturn::Success,
        );
        assert!(!success);
        assert_eq!(
            labels(&events),
            pairs(&[
                ("unconfigured", "configuring"),
                ("configuring", "errorprocessing"),
                ("errorprocessing", "unconfigured"),
            ])
        );
        let (_, events) = m.change(
            &by_id(1),
            |_| CallbackReturn::Error,
            || CallbackReturn::Failure,
        );
        assert_eq!(events.last().unwrap().goal_state.label, "finalized");
    }

    #[test]
    fn the_callback_is_told_which_transition_runs() {
        let mut m = Machine::default();
        let mut seen = Vec::new();
        for t in [
            Transition {
                id: 0,
                label: "configure".into(),
            },
            by_id(3),
            by_id(7),
        ] {
            m.change(
                &t,
                |id| {
                    seen.push(id);
                    CallbackReturn::Success
                },
                || CallbackReturn::Success,
            );
        }
        assert_eq!(seen, [1, 3, 7]);
    }
}
