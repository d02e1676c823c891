//! ROS 2 actions on the suite's nodes, for message types that live in `rc_msgs`
//! (which knows nothing of ros2-client): [`Wire`] carries them with the same CDR.

use ros2_client::action::{
    ActionClient, ActionClientQosPolicies, ActionServerQosPolicies, AsyncActionServer,
};
use ros2_client::qos::{Durability, History};
use ros2_client::{ActionTypeName, Name, QosProfile, ServiceMapping};
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::names::resolve;
use crate::node::SuiteNode;

/// A message as an action part: serialised exactly as the message itself.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(transparent)]
pub struct Wire<T>(pub T);

impl<T: Serialize + serde::de::DeserializeOwned> ros2_client::Message for Wire<T> {}

/// An action server or client on typed parts.
pub type Server<G, R, F> = AsyncActionServer<Wire<G>, Wire<R>, Wire<F>>;
/// An action client on typed parts (the tests' nav2 client).
pub type Client<G, R, F> = ActionClient<Wire<G>, Wire<R>, Wire<F>>;

/// ROS 2's defaults: the services and the feedback volatile, the status transient
/// local (a client asks for that, and a volatile writer would not match it).
pub(crate) fn service_qos() -> QosProfile {
    QosProfile::publisher_default()
        .durability(Durability::Volatile)
        .history(History::KeepLast { depth: 10 })
}

fn status_qos() -> QosProfile {
    QosProfile::publisher_default()
        .durability(Durability::TransientLocal)
        .history(History::KeepLast { depth: 1 })
}

impl SuiteNode {
    fn action_name(&self, name: &str) -> Result<Name> {
        let full = resolve(self.namespace(), name, self.remaps());
        Name::parse(&full).map_err(|source| Error::Name {
            what: "action",
            name: full.clone(),
            source,
        })
    }

    /// Serves the action `name` (resolved like a topic) of type `package/type_name`.
    pub fn action_server<G, R, F>(
        &mut self,
        name: &str,
        (package, type_name): (&str, &str),
    ) -> Result<Server<G, R, F>>
    where
        G: Serialize + serde::de::DeserializeOwned + Clone + 'static,
        R: Serialize + serde::de::DeserializeOwned + Clone + 'static,
        F: Serialize + serde::de::DeserializeOwned + 'static,
    {
        let full = self.action_name(name)?;
        let qos = ActionServerQosPolicies {
            goal_service: service_qos(),
            result_service: service_qos(),
            cancel_service: service_qos(),
            feedback_publisher: service_qos(),
            status_publisher: status_qos(),
        };
        let server = self
            .node_mut()
            .create_action_server(
                ServiceMapping::Enhanced,
                &full,
                &ActionTypeName::new(package, type_name),
                qos,
            )
            .map_err(|source| Error::Create {
                what: format!("a server of the action {full}"),
                source,
            })?;
        Ok(AsyncActionServer::new(server))
    }

    /// A client of the action `name` of type `package/type_name`.
    pub fn action_client<G, R, F>(
        &mut self,
        name: &str,
        (package, type_name): (&str, &str),
    ) -> Result<Client<G, R, F>>
    where
        G: Serialize + serde::de::DeserializeOwned + Clone + 'static,
        R: Serialize + serde::de::DeserializeOwned + Clone + 'static,
        F: Serialize + serde::de::DeserializeOwned + 'static,
    {
        let full = self.action_name(name)?;
        let qos = ActionClientQosPolicies {
            goal_service: service_qos(),
            result_service: service_qos(),
            cancel_service: service_qos(),
            feedback_subscription: service_qos(),
            status_subscription: status_qos(),
        };
        self.node_mut()
            .create_action_client(
                ServiceMapping::Enhanced,
                &full,
                &ActionTypeName::new(package, type_name),
                qos,
            )
            .map_err(|source| Error::Create {
                what: format!("a client of the action {full}"),
                source,
            })
    }
}
