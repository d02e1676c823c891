//! A server's side of a bond (bond_core), as nav2's servers keep one with their
//! lifecycle manager: while active, a `bond/msg/Status` heartbeat on `bond` every
//! `bond_heartbeat_period` (nav2's default 0.1 s), under the bond id of the node's name;
//! on deactivation one status with `active` false, which breaks the bond at once on the
//! manager's side (else it would wait out its `bond_timeout`).
//!
//! The manager forms the bond when it hears the first heartbeat and declares the server
//! dead when none comes for its timeout. A server's bondcpp also listens to the
//! manager, but nav2's servers do nothing with what it hears, so this side only speaks.

use std::time::Duration;

use rc_msgs::standard::bond::{SERVER_HEARTBEAT_TIMEOUT, Status, TOPIC};
use rc_msgs::standard::std_msgs::Header;
use ros2_client::qos::{Durability, History};
use ros2_client::{Publisher, QosProfile};

use crate::error::Result;
use crate::node::{NodeTime, SuiteNode};

/// The heartbeat of one node.
pub struct Heartbeat {
    publisher: Publisher<Status>,
    status: Status,
    clock: NodeTime,
    period: Duration,
    /// Bonds formed so far: each gets an instance id of its own.
    bonds: u64,
}

impl SuiteNode {
    /// The node's heartbeat, every `period_s` seconds while beating; none for a period
    /// of 0 or less (nav2's way to turn bonds off).
    pub fn heartbeat(&mut self, period_s: f64) -> Result<Option<Heartbeat>> {
        if !(period_s > 0.0 && period_s.is_finite()) {
            return Ok(None);
        }
        // bondcpp's: reliable, volatile, the last 5.
        let qos = QosProfile::publisher_default()
            .durability(Durability::Volatile)
            .history(History::KeepLast { depth: 5 });
        let publisher = self.publisher_named(TOPIC, qos)?;
        let fqn = self.node().fully_qualified_name();
        let id = fqn.rsplit('/').next().unwrap_or_default().to_string();
        Ok(Some(Heartbeat {
            publisher,
            status: Status {
                header: Header::default(),
                id,
                instance_id: String::new(),
                active: false,
                heartbeat_timeout: SERVER_HEARTBEAT_TIMEOUT,
                heartbeat_period: period_s as f32,
            },
            clock: self.clock(),
            period: Duration::from_secs_f64(period_s),
            bonds: 0,
        }))
    }
}

impl Heartbeat {
    /// How often it beats.
    pub fn period(&self) -> Duration {
        self.period
    }

    /// Whether it beats now.
    pub fn beating(&self) -> bool {
        self.status.active
    }

    /// Starts a new bond (beating) or ends the current one (one status with `active`
    /// false); nothing if it already is as asked.
    pub fn set(&mut self, beating: bool) -> std::result::Result<(), String> {
        if beating == self.status.active {
            return Ok(());
        }
        if beating {
            self.bonds += 1;
            self.status.instance_id =
                format!("{}-{}-{}", self.status.id, std::process::id(), self.bonds);
        }
        self.status.active = beating;
        self.send()
    }

    /// One heartbeat, if beating.
    pub fn beat(&mut self) -> std::result::Result<(), String> {
        if self.status.active {
            self.send()
        } else {
            Ok(())
        }
    }

    fn send(&mut self) -> std::result::Result<(), String> {
        self.status.header.stamp = self.clock.now();
        self.publisher
            .publish(self.status.clone())
            .map_err(|e| format!("bond: {e:?}"))
    }
}
