//! Which DDS domain, and which networks discovery may use.
//!
//! Default: loopback only. RustDDS would otherwise announce itself on every
//! multicast-capable interface, the machine's outside network included, and a
//! simulation has no business there. Reaching a real network is an explicit opt-in
//! with the standard ROS 2 variables: `ROS_AUTOMATIC_DISCOVERY_RANGE=SUBNET` (or
//! `SYSTEM_DEFAULT`), or the older `ROS_LOCALHOST_ONLY=0`. (ROS 2 itself defaults to
//! the subnet; the suite departs from that on purpose.)

use std::net::{IpAddr, Ipv4Addr};

use thiserror::Error;

/// The highest domain id whose ports RustDDS computes without overflow.
pub const MAX_DOMAIN_ID: u16 = 232;

/// Discovery settings the suite cannot run with.
#[derive(Debug, Error, PartialEq, Eq)]
pub enum NetworkError {
    /// A `ROS_DOMAIN_ID` that is no domain id (or one RustDDS's ports overflow on).
    #[error("ROS_DOMAIN_ID={0:?} is not a domain id (0 to {MAX_DOMAIN_ID})")]
    DomainId(String),
    /// A `ROS_AUTOMATIC_DISCOVERY_RANGE` ROS 2 does not have.
    #[error(
        "ROS_AUTOMATIC_DISCOVERY_RANGE={0:?} is not one of LOCALHOST, SUBNET, SYSTEM_DEFAULT, OFF"
    )]
    Range(String),
    /// `ROS_AUTOMATIC_DISCOVERY_RANGE=OFF`.
    #[error("ROS_AUTOMATIC_DISCOVERY_RANGE=OFF: discovery is off, the suite cannot run")]
    Off,
    /// A static peer that is no address and does not resolve.
    #[error("ROS_STATIC_PEERS: {0:?} is neither an IP address nor a host name that resolves")]
    StaticPeer(String),
}

/// Where a node's DDS traffic goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Range {
    /// Loopback only: the suite's default.
    Localhost,
    /// Every interface (the machine's real networks).
    Subnet,
}

/// The domain from `ROS_DOMAIN_ID` (unset or empty: 0).
pub fn domain_id(var: Option<&str>) -> Result<u16, NetworkError> {
    match var.map(str::trim) {
        None | Some("") => Ok(0),
        Some(s) => s
            .parse::<u16>()
            .ok()
            .filter(|&d| d <= MAX_DOMAIN_ID)
            .ok_or_else(|| NetworkError::DomainId(s.into())),
    }
}

/// The discovery range from `ROS_AUTOMATIC_DISCOVERY_RANGE` and `ROS_LOCALHOST_ONLY`.
pub fn range(automatic: Option<&str>, localhost_only: Option<&str>) -> Result<Range, NetworkError> {
    match automatic.map(|s| s.trim().to_ascii_uppercase()).as_deref() {
        None | Some("") => {}
        Some("LOCALHOST") => return Ok(Range::Localhost),
        Some("SUBNET") | Some("SYSTEM_DEFAULT") => return Ok(Range::Subnet),
        Some("OFF") => return Err(NetworkError::Off),
        Some(_) => return Err(NetworkError::Range(automatic.unwrap_or("").into())),
    }
    Ok(match localhost_only.map(str::trim) {
        Some("0") => Range::Subnet,
        _ => Range::Localhost,
    })
}

/// The addresses to restrict RustDDS to, `None` for every interface.
pub fn only_networks(range: Range) -> Option<Vec<IpAddr>> {
    match range {
        Range::Localhost => Some(vec![IpAddr::V4(Ipv4Addr::LOCALHOST)]),
        Range::Subnet => None,
    }
}

/// The hosts of `ROS_STATIC_PEERS` (ROS 2 Jazzy's unicast discovery peers: addresses
/// or host names, separated by `;`), each resolved to its first address. Discovery
/// announcements also go to them by unicast, for networks multicast does not cross.
/// A peer must reach this host's unicast addresses, so with static peers a node uses
/// the machine's networks (as with `SUBNET`), whatever the range says.
pub fn static_peers(var: Option<&str>) -> Result<Vec<IpAddr>, NetworkError> {
    use std::net::ToSocketAddrs;
    var.unwrap_or("")
        .split(';')
        .map(str::trim)
        .filter(|p| !p.is_empty())
        .map(|p| {
            p.parse::<IpAddr>()
                .ok()
                .or_else(|| {
                    (p, 0)
                        .to_socket_addrs()
                        .ok()
                        .and_then(|mut a| a.next())
                        .map(|a| a.ip())
                })
                .ok_or_else(|| NetworkError::StaticPeer(p.into()))
        })
        .collect()
}

/// The static peers from this process's environment.
pub fn static_peers_from_env() -> Result<Vec<IpAddr>, NetworkError> {
    static_peers(std::env::var("ROS_STATIC_PEERS").ok().as_deref())
}

/// The domain and range from this process's environment.
pub fn from_env() -> Result<(u16, Range), NetworkError> {
    let domain = domain_id(std::env::var("ROS_DOMAIN_ID").ok().as_deref())?;
    Ok((domain, range_from_env()?))
}

/// The range from this process's environment.
pub fn range_from_env() -> Result<Range, NetworkError> {
    let var = |k| std::env::var(k).ok();
    range(
        var("ROS_AUTOMATIC_DISCOVERY_RANGE").as_deref(),
        var("ROS_LOCALHOST_ONLY").as_deref(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn domain_ids() {
        assert_eq!(domain_id(None), Ok(0));
        assert_eq!(domain_id(Some(" 42 ")), Ok(42));
        assert_eq!(domain_id(Some("232")), Ok(232));
        assert_eq!(
            domain_id(Some("233")),
            Err(NetworkError::DomainId("233".into()))
        );
        assert_eq!(
            domain_id(Some("x")),
            Err(NetworkError::DomainId("x".into()))
        );
    }

    #[test]
    fn static_peers_are_addresses_or_names() {
        assert_eq!(static_peers(None), Ok(vec![]));
        assert_eq!(static_peers(Some(" ; ")), Ok(vec![]));
        assert_eq!(
            static_peers(Some("10.77.1.2; 10.77.1.3;")),
            Ok(vec![
                "10.77.1.2".parse().unwrap(),
                "10.77.1.3".parse().unwrap()
            ])
        );
        assert_eq!(
            static_peers(Some("10.77.1.2;no host.invalid")),
            Err(NetworkError::StaticPeer("no host.invalid".into()))
        );
    }

    #[test]
    fn loopback_unless_asked() {
        assert_eq!(range(None, None), Ok(Range::Localhost));
        assert_eq!(range(None, Some("1")), Ok(Range::Localhost));
        assert_eq!(range(None, Some("0")), Ok(Range::Subnet));
        assert_eq!(range(Some("subnet"), None), Ok(Range::Subnet));
        assert_eq!(range(Some("LOCALHOST"), Some("0")), Ok(Range::Localhost));
        assert_eq!(range(Some("OFF"), None), Err(NetworkError::Off));
        assert_eq!(
            range(Some("moon"), None),
            Err(NetworkError::Range("moon".into()))
        );
        assert_eq!(
            only_networks(Range::Localhost),
            Some(vec![IpAddr::V4(Ipv4Addr::LOCALHOST)])
        );
    }
}
