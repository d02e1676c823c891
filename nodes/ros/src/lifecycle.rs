//! A managed node on the wire: the lifecycle services an rclcpp `LifecycleNode` offers
//! (`<node>/change_state`, `get_state`, `get_available_states`,
//! `get_available_transitions`, `get_transition_graph`) and its `transition_event`
//! topic, on [`rc_msgs::lifecycle::Machine`]. nav2's `lifecycle_manager` and `ros2
//! lifecycle` drive a node through these.
//!
//! The node's task owns the [`Lifecycle`]: [`Lifecycle::next`] takes each request and
//! [`Lifecycle::answer`] answers it, running a `change_state` with the node's own
//! callbacks, so that a transition and the node's work never interleave.

use rc_msgs::lifecycle::{CallbackReturn, Machine};
use rc_msgs::standard::lifecycle_msgs::srv::{
    self, ChangeStateRequest, ChangeStateResponse, GetAvailableStatesResponse,
    GetAvailableTransitionsResponse, GetStateResponse,
};
use rc_msgs::standard::lifecycle_msgs::{Empty, Transition, TransitionEvent};
use ros2_client::{
    Name, Publisher, ReadResult, RmwRequestId, Server, ServiceMapping, ServiceTypeName,
};
use serde::{Serialize, de::DeserializeOwned};

use crate::action::{Wire, service_qos};
use crate::error::{Error, Result};
use crate::node::SuiteNode;

/// A service on typed parts.
pub(crate) type Service<Req, Resp> = Server<Wire<Req>, Wire<Resp>>;

/// A request to one of the services, taken but not answered yet: [`Lifecycle::next`]
/// takes it (cancel-safe, for a `select!`), [`Lifecycle::answer`] answers it.
pub enum LifecycleRequest {
    /// `change_state`, with the transition asked for.
    Change(RmwRequestId, Transition),
    /// `get_state`.
    State(RmwRequestId),
    /// `get_available_states`.
    States(RmwRequestId),
    /// `get_available_transitions`.
    Transitions(RmwRequestId),
    /// `get_transition_graph`.
    Graph(RmwRequestId),
}

/// The lifecycle services and events of one node, and its state.
pub struct Lifecycle {
    machine: Machine,
    change_state: Service<ChangeStateRequest, ChangeStateResponse>,
    get_state: Service<Empty, GetStateResponse>,
    get_available_states: Service<Empty, GetAvailableStatesResponse>,
    get_available_transitions: Service<Empty, GetAvailableTransitionsResponse>,
    get_transition_graph: Service<Empty, GetAvailableTransitionsResponse>,
    events: Publisher<TransitionEvent>,
}

impl SuiteNode {
    /// The name `<node>/<leaf>` of one of the node's own services or topics.
    fn private(&self, leaf: &str) -> String {
        format!("{}/{leaf}", self.node().fully_qualified_name())
    }

    /// A service of the node's own, `<node>/<leaf>`, of type `<package>/srv/<ty>`, with
    /// rcl's QoS.
    pub(crate) fn private_server<Req, Resp>(
        &mut self,
        package: &str,
        (ty, leaf): (&str, &str),
    ) -> Result<Service<Req, Resp>>
    where
        Req: Serialize + DeserializeOwned + Clone + 'static,
        Resp: Serialize + DeserializeOwned + 'static,
    {
        let full = self.private(leaf);
        let name = Name::parse(&full).map_err(|source| Error::Name {
            what: "service",
            name: full.clone(),
            source,
        })?;
        self.node_mut()
            .create_server(
                ServiceMapping::Enhanced,
                &name,
                &ServiceTypeName::new(package, ty),
                service_qos(),
                service_qos(),
            )
            .map_err(|source| Error::Create {
                what: format!("the service {leaf}"),
                source,
            })
    }

    fn lifecycle_server<Req, Resp>(&mut self, service: (&str, &str)) -> Result<Service<Req, Resp>>
    where
        Req: Serialize + DeserializeOwned + Clone + 'static,
        Resp: Serialize + DeserializeOwned + 'static,
    {
        self.private_server("lifecycle_msgs", service)
    }

    /// Makes the node a managed one: it starts unconfigured.
    pub fn lifecycle(&mut self) -> Result<Lifecycle> {
        // rcl's: reliable, volatile, the last 10.
        let events = self.publisher_named(&self.private(srv::TRANSITION_EVENT), service_qos())?;
        Ok(Lifecycle {
            machine: Machine::default(),
            change_state: self.lifecycle_server(srv::CHANGE_STATE)?,
            get_state: self.lifecycle_server(srv::GET_STATE)?,
            get_available_states: self.lifecycle_server(srv::GET_AVAILABLE_STATES)?,
            get_available_transitions: self.lifecycle_server(srv::GET_AVAILABLE_TRANSITIONS)?,
            get_transition_graph: self.lifecycle_server(srv::GET_TRANSITION_GRAPH)?,
            events,
        })
    }
}

fn taken<T>(
    service: &str,
    r: ReadResult<(RmwRequestId, T)>,
) -> std::result::Result<(RmwRequestId, T), String> {
    r.map_err(|e| format!("{service}: {e:?}"))
}

async fn respond<Req, Resp>(
    service: &Service<Req, Resp>,
    id: RmwRequestId,
    response: Resp,
) -> std::result::Result<(), String>
where
    Req: Serialize + DeserializeOwned + Clone + 'static,
    Resp: Serialize + DeserializeOwned + 'static,
{
    service
        .async_send_response(id, Wire(response))
        .await
        .map_err(|e| format!("{e:?}"))
}

impl Lifecycle {
    /// Whether the node is active: the only state in which it does its work.
    pub fn is_active(&self) -> bool {
        self.machine.is_active()
    }

    /// The current state's label.
    pub fn state_label(&self) -> String {
        self.machine.state().label
    }

    /// Waits for the next request to any of the services and takes it. Cancel-safe: a
    /// request is taken only when this returns.
    pub async fn next(&self) -> std::result::Result<LifecycleRequest, String> {
        tokio::select! {
            biased;
            r = self.change_state.async_receive_request() => {
                let (id, Wire(q)) = taken("change_state", r)?;
                Ok(LifecycleRequest::Change(id, q.transition))
            }
            r = self.get_state.async_receive_request() => {
                let (id, _) = taken("get_state", r)?;
                Ok(LifecycleRequest::State(id))
            }
            r = self.get_available_states.async_receive_request() => {
                let (id, _) = taken("get_available_states", r)?;
                Ok(LifecycleRequest::States(id))
            }
            r = self.get_available_transitions.async_receive_request() => {
                let (id, _) = taken("get_available_transitions", r)?;
                Ok(LifecycleRequest::Transitions(id))
            }
            r = self.get_transition_graph.async_receive_request() => {
                let (id, _) = taken("get_transition_graph", r)?;
                Ok(LifecycleRequest::Graph(id))
            }
        }
    }

    /// Answers `request`; a `change_state` runs first, with the node's `callback` (given
    /// the transition's id; error processing always recovers to unconfigured), and its
    /// events are published before the answer. Returns the transition asked for and
    /// whether it succeeded, for a `change_state`.
    pub async fn answer(
        &mut self,
        request: LifecycleRequest,
        callback: impl FnMut(u8) -> CallbackReturn,
    ) -> std::result::Result<Option<(Transition, bool)>, String> {
        let m = &self.machine;
        match request {
            LifecycleRequest::State(id) => {
                let current_state = m.state();
                respond(&self.get_state, id, GetStateResponse { current_state }).await?
            }
            LifecycleRequest::States(id) => {
                let available_states = Machine::states();
                let r = GetAvailableStatesResponse { available_states };
                respond(&self.get_available_states, id, r).await?
            }
            LifecycleRequest::Transitions(id) => {
                let available_transitions = m.available();
                let r = GetAvailableTransitionsResponse {
                    available_transitions,
                };
                respond(&self.get_available_transitions, id, r).await?
            }
            LifecycleRequest::Graph(id) => {
                let available_transitions = Machine::graph();
                let r = GetAvailableTransitionsResponse {
                    available_transitions,
                };
                respond(&self.get_transition_graph, id, r).await?
            }
            LifecycleRequest::Change(id, transition) => {
                let (success, events) = self
                    .machine
                    .change(&transition, callback, || CallbackReturn::Success);
                for e in events {
                    self.events
                        .async_publish(e)
                        .await
                        .map_err(|e| format!("transition_event: {e:?}"))?;
                }
                respond(&self.change_state, id, ChangeStateResponse { success })
                    .await
                    .map_err(|e| format!("change_state: {e}"))?;
                return Ok(Some((transition, success)));
            }
        }
        Ok(None)
    }
}
