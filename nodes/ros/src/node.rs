//! A ROS 2 node of the suite: context, node, spinner, typed topics, logging, shutdown.

use rc_msgs::Message;
use rc_msgs::contract::{Durability, Reliability, Topic};
use rc_msgs::parameters::{Described, all_descriptions};
use ros2_client::dds::rustdds::{DomainParticipantBuilder, Topic as DdsTopic};
use ros2_client::qos::{self as rqos, History, WhenFull};
use ros2_client::ros2::LogLevel;
use ros2_client::{
    Context, MessageTypeName, Name, Node, NodeName, NodeOptions, ParameterValue, Publisher,
    QosProfile, RosoutRaw, Subscription,
};
use serde::Serialize;
use serde::de::DeserializeOwned;
use serde_json::Value;

use crate::args::RosArgs;
use crate::error::{Error, Inbound, Result};
use crate::names::resolve;
use crate::network::{self, Range};
use crate::security::{self, Credentials};
use crate::settings::{apply, described};
use crate::throttle::{Throttle, WARN_INTERVAL};

/// One node: its DDS participant, the ROS node on it, and what it was started with.
pub struct SuiteNode {
    node: Node,
    namespace: String,
    remaps: Vec<(String, String)>,
    throttle: std::cell::RefCell<Throttle>,
    // Dropped after the node, so that the participant says goodbye on exit.
    context: Context,
}

impl SuiteNode {
    /// Creates the node `default_name` (or the `__node` remap) with `settings` declared as
    /// its parameters, and starts its spinner on the current tokio runtime.
    pub fn new<T: Serialize + Described>(
        default_name: &str,
        ros: &RosArgs,
        settings: &T,
    ) -> Result<SuiteNode> {
        Self::on_domain(default_name, ros, settings, None)
    }

    /// [`Self::new`] on `domain` instead of `ROS_DOMAIN_ID`'s (`None`: that one), for a
    /// process that joins several domains, as tests do.
    pub fn on_domain<T: Serialize + Described>(
        default_name: &str,
        ros: &RosArgs,
        settings: &T,
        domain: Option<u16>,
    ) -> Result<SuiteNode> {
        let (context, domain, range) = context_on(domain, ros.enclave.as_deref())?;
        let namespace = ros.namespace.clone().unwrap_or_else(|| "/".into());
        let name = ros.node_name.as_deref().unwrap_or(default_name);
        let node_name = NodeName::new(&namespace, name).map_err(|source| Error::Name {
            what: "node",
            name: format!("{name} in namespace {namespace}"),
            source,
        })?;
        let mut options = NodeOptions::new()
            .enable_rosout(true)
            .start_parameter_services(true);
        // Every parameter is read at start-up, so `ros2 param describe` says read only.
        let value = serde_json::to_value(settings)?;
        let leaves = described(&value, &all_descriptions::<T>(&value))?;
        for (path, _, description) in &leaves {
            options = options.describe_parameter(path, description, true);
        }
        let declared: Vec<(String, ParameterValue)> = leaves
            .into_iter()
            .map(|(path, value, _)| (path, parameter_value(&value)))
            .collect();
        for (path, value) in &declared {
            options = options.declare_parameter(path, value.clone());
        }
        // ROS 2's own; ros2-client reads /clock for the node's time when it is true
        // at the start, and refuses a later change.
        options = options
            .describe_parameter(
                crate::settings::USE_SIM_TIME,
                crate::settings::USE_SIM_TIME_ABOUT,
                true,
            )
            .declare_parameter(
                crate::settings::USE_SIM_TIME,
                ParameterValue::Boolean(ros.use_sim_time),
            );
        // Settings are read once, at start-up: refuse a change (it would have no effect)
        // instead of accepting it silently. The declared values themselves pass.
        let options = options.parameter_validator(Box::new(move |name, value| {
            let same = declared
                .iter()
                .any(|(n, v)| n == name && format!("{v:?}") == format!("{value:?}"));
            if same {
                Ok(())
            } else {
                Err(format!(
                    "{name} is read at start-up; restart the node with -p {name}:=VALUE"
                ))
            }
        }));
        let mut node = context
            .new_node(node_name, options)
            .map_err(|source| Error::Node {
                name: name.into(),
                source,
            })?;
        let spinner = node.spinner().map_err(|source| Error::Create {
            what: "the spinner".into(),
            source,
        })?;
        tokio::spawn(async move {
            if let Err(e) = spinner.spin().await {
                tracing::error!("spinner stopped: {e:?}");
            }
        });
        tracing::info!(
            "node {} on domain {domain}, {}",
            node.fully_qualified_name(),
            match range {
                Range::Localhost => "loopback only",
                Range::Subnet =>
                    "all networks (ROS_AUTOMATIC_DISCOVERY_RANGE / ROS_LOCALHOST_ONLY)",
            }
        );
        let mut suite_node = SuiteNode {
            node,
            namespace,
            remaps: ros.remaps.clone(),
            throttle: std::cell::RefCell::new(Throttle::new(WARN_INTERVAL)),
            context,
        };
        suite_node.serve_type_descriptions()?;
        Ok(suite_node)
    }

    /// The node's time: `/clock`'s with `use_sim_time`, else the system clock's.
    pub fn clock(&self) -> NodeTime {
        NodeTime(self.node.clock())
    }

    /// The ros2-client node, for what the suite's wrapper does not offer.
    pub fn node(&self) -> &Node {
        &self.node
    }

    pub(crate) fn node_mut(&mut self) -> &mut Node {
        &mut self.node
    }

    /// The node's namespace (`/` for the root).
    pub fn namespace(&self) -> &str {
        &self.namespace
    }

    pub(crate) fn remaps(&self) -> &[(String, String)] {
        &self.remaps
    }

    /// The ros2-client context (the DDS participant).
    pub fn context(&self) -> &Context {
        &self.context
    }

    /// The fully qualified name a contract topic has for this node.
    pub fn topic_name(&self, topic: Topic) -> String {
        self.topic_name_in(&self.namespace, topic)
    }

    /// The fully qualified name a contract topic has in `namespace`: for a node that
    /// serves several groups of nodes, each in its own namespace (the node's remaps
    /// apply there too).
    pub fn topic_name_in(&self, namespace: &str, topic: Topic) -> String {
        resolve(namespace, &topic.spec().name, &self.remaps)
    }

    fn topic<M: Message>(
        &mut self,
        namespace: &str,
        topic: Topic,
    ) -> Result<(DdsTopic, QosProfile, String)> {
        let spec = topic.spec();
        if spec.type_name != M::TYPE.to_string() {
            return Err(Error::WrongType {
                topic: spec.name.clone(),
                contract: spec.type_name.clone(),
                asked: M::TYPE.to_string(),
            });
        }
        let full = self.topic_name_in(namespace, topic);
        let qos = qos(topic);
        let t = self.dds_topic(&full, M::TYPE, &qos)?;
        Ok((t, qos, full))
    }

    /// The DDS topic of the fully qualified name `full` and type `ty`.
    fn dds_topic(
        &mut self,
        full: &str,
        ty: rc_msgs::definitions::MessageType,
        qos: &QosProfile,
    ) -> Result<DdsTopic> {
        let name = Name::parse(full).map_err(|source| Error::Name {
            what: "topic",
            name: full.to_string(),
            source,
        })?;
        self.node
            .create_topic(&name, MessageTypeName::new(ty.package, ty.name), qos)
            .map_err(|source| Error::Create {
                what: format!("topic {full}"),
                source,
            })
    }

    /// A writer of a contract topic, in the node's namespace, with the contract's type
    /// and QoS.
    pub fn publisher<M: Message>(&mut self, topic: Topic) -> Result<Publisher<M>> {
        let ns = self.namespace.clone();
        self.publisher_in(&ns, topic)
    }

    /// A publisher of the contract topic in `namespace`.
    pub fn publisher_in<M: Message>(
        &mut self,
        namespace: &str,
        topic: Topic,
    ) -> Result<Publisher<M>> {
        let (t, qos, full) = self.topic::<M>(namespace, topic)?;
        self.node
            .create_publisher(&t, Some(qos))
            .map_err(|source| Error::Create {
                what: format!("a publisher of {full}"),
                source,
            })
    }

    /// A best-effort, volatile subscription, whatever the writer offers: RustDDS holds
    /// a reliable writer's samples until every reliable reader acknowledges them
    /// (blocking writes past 8192 outstanding, and for 2 s after a reader died), so
    /// with reliable readers each node would hold back the others. The protocol
    /// recovers lost messages itself (the world repeats unanswered requests, the
    /// evolver re-sends episodes without a result); docs/nodes.md has the reasons.
    pub fn subscription<M: Message + DeserializeOwned>(
        &mut self,
        topic: Topic,
    ) -> Result<Subscription<M>> {
        let ns = self.namespace.clone();
        self.subscription_in(&ns, topic)
    }

    /// [`Self::subscription`] to the contract topic in `namespace`.
    pub fn subscription_in<M: Message + DeserializeOwned>(
        &mut self,
        namespace: &str,
        topic: Topic,
    ) -> Result<Subscription<M>> {
        let (t, qos, full) = self.topic::<M>(namespace, topic)?;
        let qos = qos
            .reliability_best_effort()
            .durability(rqos::Durability::Volatile);
        self.node
            .create_subscription(&t, Some(qos))
            .map_err(|source| Error::Create {
                what: format!("a subscription to {full}"),
                source,
            })
    }

    /// The namespaces directly under `prefix` (`/` or `/a/b`) in which DDS discovery has
    /// seen the contract topic `topic` with its type, sorted: how a node finds the
    /// groups it may serve from the graph.
    pub fn namespaces_with(&self, prefix: &str, topic: Topic) -> Vec<String> {
        let spec = topic.spec();
        let dds_type = spec
            .type_name
            .split_once("/msg/")
            .map(|(p, n)| MessageTypeName::new(p, n).dds_msg_type());
        let prefix = prefix.trim_end_matches('/');
        let tail = format!("/{}", spec.name);
        let mut found: Vec<String> = self
            .context
            .discovered_topics()
            .into_iter()
            .filter(|t| Some(&t.type_name) == dds_type.as_ref())
            .filter_map(|t| {
                let name = t.name.strip_prefix("rt")?.strip_suffix(&tail)?;
                let rest = name.strip_prefix(prefix)?.strip_prefix('/')?;
                (!rest.is_empty() && !rest.contains('/')).then(|| name.to_string())
            })
            .collect();
        found.sort();
        found.dedup();
        found
    }

    /// A subscription with the contract's QoS as it is (reliable, transient local for a
    /// latched topic such as `map`): for messages published once, which a volatile
    /// reader that joins later would never see, or that must not be lost (`map_updates`,
    /// reliable and volatile). Only for topics whose writers are not the suite's
    /// lockstep nodes.
    pub fn latched_subscription<M: Message + DeserializeOwned>(
        &mut self,
        topic: Topic,
    ) -> Result<Subscription<M>> {
        let ns = self.namespace.clone();
        let (t, qos, full) = self.topic::<M>(&ns, topic)?;
        self.node
            .create_subscription(&t, Some(qos))
            .map_err(|source| Error::Create {
                what: format!("a subscription to {full}"),
                source,
            })
    }

    /// A DDS topic outside the contract (ROS's own: `/tf`, `bond`), by name (resolved
    /// against the namespace and the remaps) and type.
    fn named_topic(
        &mut self,
        name: &str,
        ty: rc_msgs::definitions::MessageType,
        qos: &QosProfile,
    ) -> Result<(DdsTopic, String)> {
        let full = resolve(&self.namespace, name, &self.remaps);
        let t = self.dds_topic(&full, ty, qos)?;
        Ok((t, full))
    }

    /// A publisher of a topic outside the contract, with the QoS given.
    pub fn publisher_named<M: Message>(
        &mut self,
        name: &str,
        qos: QosProfile,
    ) -> Result<Publisher<M>> {
        let (t, full) = self.named_topic(name, M::TYPE, &qos)?;
        self.node
            .create_publisher(&t, Some(qos))
            .map_err(|source| Error::Create {
                what: format!("a publisher of {full}"),
                source,
            })
    }

    /// A subscription to a topic outside the contract, with the QoS given.
    pub fn subscription_named<M: Message + DeserializeOwned>(
        &mut self,
        name: &str,
        qos: QosProfile,
    ) -> Result<Subscription<M>> {
        let (t, full) = self.named_topic(name, M::TYPE, &qos)?;
        self.node
            .create_subscription(&t, Some(qos))
            .map_err(|source| Error::Create {
                what: format!("a subscription to {full}"),
                source,
            })
    }

    /// Logs to the terminal (tracing) and to `/rosout`. Debug messages go to `/rosout`
    /// only when debug logging is on (as in rcl, where the logger level filters both):
    /// `/rosout` is transient local, and RustDDS keeps up to 8,192 samples of such a
    /// writer, so a debug line per message would grow every node by megabytes.
    pub fn log(&self, level: LogLevel, message: &str) {
        match level {
            LogLevel::Fatal | LogLevel::Error => tracing::error!("{message}"),
            LogLevel::Warn => tracing::warn!("{message}"),
            LogLevel::Info => tracing::info!("{message}"),
            LogLevel::Debug => {
                tracing::debug!("{message}");
                if !tracing::enabled!(tracing::Level::DEBUG) {
                    return;
                }
            }
        }
        self.node.rosout_raw(
            ros2_client::builtin_interfaces::Time::now(),
            level,
            self.node.base_name(),
            message,
            file!(),
            "",
            line!(),
        );
    }

    /// Logs at INFO, to stderr and `/rosout`.
    pub fn info(&self, message: &str) {
        self.log(LogLevel::Info, message);
    }

    /// Logs at DEBUG (stderr only: `/rosout` is transient local).
    pub fn debug(&self, message: &str) {
        self.log(LogLevel::Debug, message);
    }

    /// Logs at WARN, to stderr and `/rosout`.
    pub fn warn(&self, message: &str) {
        self.log(LogLevel::Warn, message);
    }

    /// Logs a warning about something received from outside (a refused message, a bad
    /// request), throttled by `key` (say the reason and the topic): the first at once,
    /// then at most one line per [`WARN_INTERVAL`] with how many were held back, so that
    /// a flood cannot flood the logs or `/rosout`. Intervals that ran out are closed
    /// here; [`Self::flush_warnings`] closes the rest (at exit).
    pub fn warn_throttled(&self, key: &str, detail: &str) {
        let now = std::time::Instant::now();
        let mut throttle = self.throttle.borrow_mut();
        let mut lines = throttle.due(Some(now));
        lines.extend(throttle.admit(key, detail, now));
        drop(throttle);
        for line in lines {
            self.warn(&line);
        }
    }

    /// Says what the throttled warnings still hold back: the node calls it before its
    /// closing lines.
    pub fn flush_warnings(&self) {
        let lines = self.throttle.borrow_mut().due(None);
        for line in lines {
            self.warn(&line);
        }
    }

    /// Logs a dropped message: malformed and foreign ones as throttled warnings, the
    /// late and duplicated ones that retries and restarts produce as a matter of course
    /// at debug level.
    pub fn log_drop(&self, topic: Topic, d: &rc_msgs::lockstep::Dropped) {
        use rc_msgs::lockstep::DropReason::*;
        match d.reason {
            Late | Duplicate => self.debug(&format!("{d} (on {})", self.topic_name(topic))),
            Foreign | Unexpected | Invalid => self.warn_throttled(
                &format!(
                    "dropped ({}) on {}",
                    d.reason.name(),
                    self.topic_name(topic)
                ),
                &d.why,
            ),
        }
    }

    /// The output of one inbound message; a dropped message is logged with its reason, an
    /// undecodable one is logged and counted in `undecodable`.
    pub fn handled<T>(&self, inbound: Inbound<T>, undecodable: &mut u64) -> Option<T> {
        match inbound {
            Inbound::Handled(out) => Some(out),
            Inbound::Dropped(topic, d) => {
                self.log_drop(topic, &d);
                None
            }
            Inbound::Undecodable(topic, e) => {
                *undecodable += 1;
                self.warn_throttled(
                    &format!("undecodable on {}", self.topic_name(topic)),
                    &e.to_string(),
                );
                None
            }
        }
    }
}

/// The time a node spends on its messages, from one in hand to its answers published:
/// what a lockstep step costs in the nodes themselves, apart from the transport
/// (`lockstep_bench` sets the two side by side).
#[derive(Clone, Copy, Debug, Default)]
pub struct Busy {
    total: std::time::Duration,
    count: u64,
}

impl Busy {
    /// Counts one message handled since `since`.
    pub fn add(&mut self, since: std::time::Instant) {
        self.total += since.elapsed();
        self.count += 1;
    }

    /// `busy N us a message over M messages`, as the nodes' closing lines say it.
    pub fn line(&self) -> String {
        format!(
            "busy {:.1} us a message over {} messages",
            self.total.as_secs_f64() * 1e6 / self.count.max(1) as f64,
            self.count
        )
    }
}

/// A ROS context on the domain and networks the environment asks for (loopback only
/// by default, see [`network`]), with the credentials it names ([`security`]; the
/// enclave from `ROS_SECURITY_ENCLAVE_OVERRIDE`, else `/`).
pub fn context() -> Result<(Context, u16, Range)> {
    context_on(None, None)
}

/// [`context`] on `domain` instead of `ROS_DOMAIN_ID`'s (`None`: that one), with the
/// credentials of `enclave` (`--ros-args --enclave`) when security is on.
pub fn context_on(domain: Option<u16>, enclave: Option<&str>) -> Result<(Context, u16, Range)> {
    let (domain, range) = match domain {
        Some(d) => (d, network::range_from_env()?),
        None => network::from_env()?,
    };
    let peers = network::static_peers_from_env()?;
    let range = if peers.is_empty() {
        range
    } else {
        Range::Subnet
    };
    let mut builder = DomainParticipantBuilder::new(domain).with_type_user_data(type_user_data());
    if let Some(nets) = network::only_networks(range) {
        builder = builder.with_only_networks(nets);
    }
    if !peers.is_empty() {
        tracing::info!("ROS_STATIC_PEERS: discovery also by unicast to {peers:?}");
        builder = builder.with_static_peers(peers);
    }
    match security::credentials_from_env(enclave)? {
        Credentials::None => {}
        Credentials::Lacking { enclave, file } => tracing::warn!(
            "ROS_SECURITY_ENABLE=true, but enclave {enclave} has no {file}: joining without security (ROS_SECURITY_STRATEGY=Enforce refuses)"
        ),
        Credentials::Enclave { enclave, dir } => {
            builder = secure(builder, &dir)?;
            tracing::info!("DDS Security on, enclave {enclave} ({})", dir.display());
        }
    }
    let participant = builder
        .build()
        .map_err(|source| Error::Domain { domain, source })?;
    let context =
        Context::from_domain_participant(participant).map_err(|source| Error::Create {
            what: "the ROS context".into(),
            source,
        })?;
    Ok((context, domain, range))
}

/// Each message type's RIHS01 hash as rmw announces it in an endpoint's USER_DATA
/// (`typehash=RIHS01_...;`), by DDS type name: `ros2 topic info -v` shows it.
fn type_user_data() -> std::collections::HashMap<String, Vec<u8>> {
    rc_msgs::definitions::DEFINITIONS
        .iter()
        .filter_map(|(ty, _)| {
            let hash = rc_msgs::type_hash::type_hash(*ty).ok()?;
            Some((ty.dds_name(), format!("typehash={hash};").into_bytes()))
        })
        .collect()
}

/// `builder` with the credentials in `dir` (SROS2 keys are not encrypted: no password).
#[cfg(feature = "security")]
fn secure(
    builder: DomainParticipantBuilder,
    dir: &std::path::Path,
) -> Result<DomainParticipantBuilder> {
    use ros2_client::dds::rustdds::DomainParticipantSecurityConfigFiles;
    Ok(builder.builtin_security(
        DomainParticipantSecurityConfigFiles::with_ros_default_names(dir, String::new()),
    ))
}

#[cfg(not(feature = "security"))]
fn secure(_: DomainParticipantBuilder, _: &std::path::Path) -> Result<DomainParticipantBuilder> {
    Err(security::SecurityError::NotBuilt.into())
}

/// A node's time ([`SuiteNode::clock`]): `/clock`'s with `use_sim_time`, else the
/// system clock's; cheap to clone into a task or a blocking thread.
#[derive(Clone)]
pub struct NodeTime(ros2_client::NodeClock);

impl NodeTime {
    /// Now, as ROS stamps carry it.
    pub fn now(&self) -> rc_msgs::standard::builtin_interfaces::Time {
        let nanos = self.0.now().to_nanos();
        rc_msgs::standard::builtin_interfaces::Time::from_nanos(nanos)
    }
}

/// The contract's QoS for a topic, as ros2-client takes it.
pub fn qos(topic: Topic) -> QosProfile {
    let q = topic.spec().qos;
    let base = QosProfile::publisher_default().history(History::KeepLast {
        depth: q.depth as usize,
    });
    let base = match q.reliability {
        Reliability::Reliable => base.reliability_reliable(WhenFull::DEFAULT),
        Reliability::BestEffort => base.reliability_best_effort(),
    };
    base.durability(match q.durability {
        Durability::Volatile => rqos::Durability::Volatile,
        Durability::TransientLocal => rqos::Durability::TransientLocal,
    })
}

fn parameter_value(v: &Value) -> ParameterValue {
    match v {
        Value::Bool(b) => ParameterValue::Boolean(*b),
        Value::Number(n) if n.is_f64() => ParameterValue::Double(n.as_f64().unwrap_or(0.0)),
        Value::Number(n) => ParameterValue::Integer(n.as_i64().unwrap_or(i64::MAX)),
        Value::String(s) => ParameterValue::String(s.clone()),
        Value::Null => ParameterValue::String(String::new()),
        // A list as ROS 2's array of its items' type (nav2's planner_plugins is a string
        // array); an empty one as strings; a list of mixed items as its JSON text.
        Value::Array(items) => {
            let all = |f: fn(&Value) -> bool| items.iter().all(f);
            if all(Value::is_string) {
                ParameterValue::StringArray(
                    items
                        .iter()
                        .filter_map(|i| i.as_str().map(String::from))
                        .collect(),
                )
            } else if all(Value::is_boolean) {
                ParameterValue::BooleanArray(items.iter().filter_map(Value::as_bool).collect())
            } else if all(|i| i.is_i64()) {
                ParameterValue::IntegerArray(items.iter().filter_map(Value::as_i64).collect())
            } else if all(Value::is_number) {
                ParameterValue::DoubleArray(items.iter().filter_map(Value::as_f64).collect())
            } else {
                ParameterValue::String(v.to_string())
            }
        }
        other => ParameterValue::String(other.to_string()),
    }
}

/// What every node's `--help` adds to its own options: the arguments [`start`] reads.
pub const NODE_ARGS_HELP: &str = "\
Node arguments (every node of the suite):
      --print-parameters  Print every parameter with its value and what it means (YAML), then exit
      --ros-args ...      ROS 2's arguments: -p NAME:=VALUE, --params-file FILE, -r FROM:=TO,
                          -r __ns:=/NS, -r __node:=NAME, --log-level LEVEL, --enclave /NAME
                          (docs/nodes.md)";

/// Reads the command line: the node's own arguments and its settings (defaults with
/// the sections of every `--params-file` for the node named `default_name` or
/// `-r __node:=`, then every `-p`, applied). Also starts terminal logging at
/// `--log-level` (default info, or `RUST_LOG`). With `--print-parameters` among its own
/// arguments the node prints its parameters with their values as YAML and exits.
pub fn start<T: Serialize + DeserializeOwned + Default + Described>(
    default_name: &str,
) -> Result<(Vec<String>, RosArgs, T)> {
    let (own, ros) = RosArgs::split(std::env::args())?;
    let filter = match (&ros.log_level, std::env::var("RUST_LOG")) {
        (Some(l), _) => l.replace("fatal", "error"),
        (None, Ok(env)) => env,
        (None, Err(_)) => "info".into(),
    };
    // ros2-client echoes every /rosout message to the terminal too; the suite already
    // logged it there.
    use std::io::IsTerminal;
    tracing_subscriber::fmt()
        .with_env_filter(tracing_subscriber::EnvFilter::new(format!(
            "{filter},ros2_client::rosout=off"
        )))
        .with_writer(std::io::stderr)
        .with_ansi(std::io::stderr().is_terminal())
        .init();
    let fqn = format!(
        "{}/{}",
        ros.namespace.as_deref().unwrap_or("").trim_end_matches('/'),
        ros.node_name.as_deref().unwrap_or(default_name)
    );
    let mut assignments = Vec::new();
    for path in &ros.params_files {
        let failed = |reason: String| Error::ParamsFile {
            path: path.clone(),
            reason,
        };
        let text = std::fs::read_to_string(path).map_err(|e| failed(e.to_string()))?;
        let found =
            crate::params_file::assignments(&text, &fqn).map_err(|e| failed(e.to_string()))?;
        if found.is_empty() {
            tracing::warn!("--params-file {path}: no section for node {fqn}");
        }
        assignments.extend(found);
    }
    assignments.extend(ros.params.iter().cloned());
    let mut ros = ros;
    ros.use_sim_time = crate::settings::take_use_sim_time(&mut assignments)?;
    let settings = apply::<T>(&assignments)?;
    if own.iter().any(|a| a == "--print-parameters") {
        let value = serde_json::to_value(&settings)?;
        print!(
            "# {}\n{}: {}\n{}",
            crate::settings::USE_SIM_TIME_ABOUT,
            crate::settings::USE_SIM_TIME,
            ros.use_sim_time,
            crate::settings::yaml(&value, &all_descriptions::<T>(&value))?
        );
        std::process::exit(0);
    }
    Ok((own, ros, settings))
}

/// Completes on SIGINT or SIGTERM.
pub async fn shutdown_signal() -> Result<()> {
    use tokio::signal::unix::SignalKind;
    let watch = |kind, signal: &'static str| {
        tokio::signal::unix::signal(kind).map_err(|source| Error::Signal { signal, source })
    };
    let mut term = watch(SignalKind::terminate(), "SIGTERM")?;
    let mut int = watch(SignalKind::interrupt(), "SIGINT")?;
    tokio::select! {
        _ = term.recv() => {}
        _ = int.recv() => {}
    }
    Ok(())
}

/// Runs a node's async body on a single-threaded runtime and turns its error into a
/// message and exit code 1 (a node never panics on what it was given). The error is
/// shown with `{:#}`, which prints an `anyhow` error's whole chain of context.
pub fn run_main<F, Fut, E>(name: &str, body: F) -> std::process::ExitCode
where
    F: FnOnce() -> Fut,
    Fut: std::future::Future<Output = std::result::Result<(), E>>,
    E: std::fmt::Display,
{
    let runtime = match tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
    {
        Ok(r) => r,
        Err(e) => {
            eprintln!("{name}: cannot start the runtime: {e}");
            return std::process::ExitCode::FAILURE;
        }
    };
    match runtime.block_on(body()) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("{name}: error: {e:#}");
            std::process::ExitCode::FAILURE
        }
    }
}
