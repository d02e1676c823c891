//! Hostile traffic over the wire: a foreign participant (Cyclone DDS) on the suite's
//! domain writes damaged samples under the suite's own topic and type names while the
//! demo and an evolution over topics run (the `flood` binary, at CI size here; the full
//! run is `cargo run --release -p rc_suite_tests --bin flood`).

use std::time::Duration;

const MINUTE: Duration = Duration::from_secs(60);

use rc_msgs::contract::Topic;
use rc_msgs::rc::{AnimatState, Decision, EpisodeResult, EpisodeSpec, NextCell, ObjectGrid};
use rc_suite_tests::Procs;
use rc_suite_tests::hostile::{KINDS, corpus, targets};

#[test]
fn the_flood_aims_at_every_topic_the_nodes_read_with_every_kind_of_damage() {
    let samples = corpus(7, 2);
    let names: Vec<&str> = targets().iter().map(|t| t.spec().key.as_str()).collect();
    assert_eq!(
        names,
        [
            "spec",
            "result",
            "objects",
            "state",
            "move",
            "decision",
            "next_cell",
            "map",
            "map_updates",
            "goal",
            "start"
        ]
    );
    for kind in KINDS {
        assert!(samples.iter().any(|s| s.kind == kind), "no {kind} sample");
    }
    // Two of each kind that applies: 7 for specs, 6 for the other lockstep topics, and
    // the byte damage plus one or two for the map mode's.
    let count = |topic: &str| samples.iter().filter(|s| s.topic == topic).count();
    assert_eq!(count("rt/episode/spec"), 14);
    assert_eq!(count("rt/world/state"), 12);
    assert_eq!(count("rt/map"), 10);
    assert_eq!(count("rt/goal_pose"), 8);
    assert_eq!(samples.len(), 14 + 6 * 12 + 10 + 8 + 8 + 8);
    assert!(samples.iter().all(|s| s.topic.starts_with("rt/")));
    let spec = samples
        .iter()
        .find(|s| s.topic == "rt/episode/spec")
        .unwrap();
    assert_eq!(spec.dds_type, "rc_msgs::msg::dds_::EpisodeSpec_");
    // The same seed, the same bytes.
    assert_eq!(
        serde_json::to_string(&corpus(7, 2)).unwrap(),
        serde_json::to_string(&samples).unwrap()
    );
}

/// Whether `payload` decodes as `topic`'s lockstep message.
fn decodes(topic: Topic, payload: &[u8]) -> bool {
    use rc_msgs::cdr::from_cdr;
    match topic {
        Topic::Spec => from_cdr::<EpisodeSpec>(payload).is_ok(),
        Topic::Result => from_cdr::<EpisodeResult>(payload).is_ok(),
        Topic::Objects => from_cdr::<ObjectGrid>(payload).is_ok(),
        Topic::State | Topic::Move => from_cdr::<AnimatState>(payload).is_ok(),
        Topic::Decision => from_cdr::<Decision>(payload).is_ok(),
        Topic::NextCell => from_cdr::<NextCell>(payload).is_ok(),
        _ => unreachable!(),
    }
}

#[test]
fn damaged_bytes_do_not_decode_and_damaged_values_do() {
    // What reaches the nodes' checks and what stops at the decoder: the flood's counts of
    // undecodable samples rest on this split.
    for s in corpus(11, 8) {
        let Some(&topic) = targets()
            .iter()
            .find(|t| s.topic == format!("rt/{}", t.spec().name))
        else {
            panic!("{} is no target", s.topic);
        };
        if !topic.spec().type_name.starts_with("rc_msgs/") {
            continue;
        }
        let bytes_damaged = ["truncated", "length 2^31", "random bytes"].contains(&s.kind);
        assert_eq!(
            decodes(topic, &s.payload),
            !bytes_damaged,
            "{} {} ({} bytes)",
            s.topic,
            s.kind,
            s.payload.len()
        );
    }
}

#[test]
fn a_flood_of_hostile_samples_changes_no_episode_and_no_result() {
    let mut p = Procs::new("hostile", 108);
    let mut cmd = std::process::Command::new(rc_suite_tests::bin("flood"));
    cmd.args(["--tournaments", "4", "--rate", "10000"])
        .env("ROS_DOMAIN_ID", "108");
    let out = p.run("flood", cmd, Duration::from_secs(240));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success() && text.contains("flood: passed"),
        "{text}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // The table of what each node refused, and the evolver's closing line with its
    // refusals by reason.
    for node in ["world", "decision", "planner"] {
        assert!(text.contains(&format!("\n| {node} | ")), "{text}");
    }
    assert!(
        text.contains("demo: identical to the in-process episodes; evolution: identical to the in-process result"),
        "{text}"
    );
}

/// A Cyclone DDS configuration for host `k` of LAN `lan`: its own interface only, and
/// unicast discovery of host 0 (`Peers`), as a participant on another machine that knows
/// the robot's address would use.
fn cyclone_on_host(lan: u8) -> String {
    format!(
        r#"<CycloneDDS><Domain id="any"><General><Interfaces><NetworkInterface name="eth0"/></Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery><Peers><Peer address="{}"/></Peers><ParticipantIndex>auto</ParticipantIndex></Discovery></Domain></CycloneDDS>"#,
        rc_suite_tests::Hosts::address(lan, 0)
    )
}

/// The flood's Cyclone participant writing `corpus` for `seconds` on `domain`, waiting at
/// most `match_timeout` for the world's spec reader.
fn flood_command(
    p: &Procs,
    domain: u16,
    corpus: &std::path::Path,
    seconds: &str,
    match_timeout: &str,
) -> std::process::Command {
    let python = std::env::var("RC_PYTHON").unwrap_or_else(|_| "python3".into());
    let mut cmd = std::process::Command::new(python);
    cmd.arg(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/interop/cyclone_flood.py"
    ))
    .arg(domain.to_string())
    .arg(corpus)
    .arg(p.dir.join(format!("flood-{domain}.json")))
    .args([
        "--rate",
        "100",
        "--seconds",
        seconds,
        "--match-timeout",
        match_timeout,
    ]);
    cmd
}

/// Every UDP socket on host 0: (process id, bound address, port), from `ss -ulpnH`.
fn sockets(p: &mut Procs, hosts: &rc_suite_tests::Hosts) -> Vec<(u32, String, u16)> {
    let mut ss = std::process::Command::new("ss");
    ss.arg("-ulpnH");
    let out = p.run_ok("ss", hosts.on(0, &ss), Duration::from_secs(10));
    let text = String::from_utf8_lossy(&out.stdout).into_owned();
    text.lines()
        .filter_map(|l| {
            let local = l.split_whitespace().nth(3)?;
            let (host, port) = local.rsplit_once(':')?;
            let pid = l.split_once("pid=")?.1.split(',').next()?.parse().ok()?;
            Some((pid, host.to_string(), port.parse().ok()?))
        })
        .collect()
}

/// Whether each port of host 0, sent a datagram from host 1 at host 0's address, is
/// closed there (ICMP port unreachable, seen by a connected socket as a refusal). Three
/// tries a port, a second apart (the kernel rate-limits its ICMP errors).
fn probe(p: &mut Procs, hosts: &rc_suite_tests::Hosts, lan: u8, ports: &[u16]) -> Vec<bool> {
    let script = format!(
        "import json, socket\n\
         out = []\n\
         for port in {ports:?}:\n\
         \x20   s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)\n\
         \x20   s.connect(('{}', port))\n\
         \x20   s.settimeout(1.0)\n\
         \x20   closed = False\n\
         \x20   for _ in range(3):\n\
         \x20       try:\n\
         \x20           s.send(b'RTPS' + bytes(16))\n\
         \x20           s.recv(64)\n\
         \x20       except ConnectionRefusedError:\n\
         \x20           closed = True\n\
         \x20           break\n\
         \x20       except socket.timeout:\n\
         \x20           pass\n\
         \x20   out.append(closed)\n\
         print(json.dumps(out))\n",
        rc_suite_tests::Hosts::address(lan, 0)
    );
    let mut send = std::process::Command::new("python3");
    send.args(["-c", &script]);
    let out = p.run_ok("probe", hosts.on(1, &send), MINUTE);
    serde_json::from_slice(&out.stdout).expect("the probe prints JSON")
}

#[test]
fn loopback_only_nodes_receive_nothing_from_another_host() {
    if !rc_suite_tests::namespaces_or_skip("loopback_only_nodes_receive_nothing_from_another_host")
    {
        return;
    }
    let lan = 9;
    let hosts = rc_suite_tests::Hosts::new(lan, 2);
    let (loopback, subnet) = (109u16, 110u16);
    let mut p = Procs::new("hostile-loopback", loopback);
    // The world node, loopback only (the default) on one domain and on the subnet on
    // another, both on host 0.
    let world = p.command("world_node");
    p.spawn("world-loopback", hosts.on(0, &world));
    let mut world = p.command("world_node");
    world
        .env("ROS_DOMAIN_ID", subnet.to_string())
        .env("ROS_AUTOMATIC_DISCOVERY_RANGE", "SUBNET");
    p.spawn("world-subnet", hosts.on(0, &world));
    p.wait_for_log("world-loopback", |l| l.contains("world ready"), MINUTE);
    p.wait_for_log("world-subnet", |l| l.contains("world ready"), MINUTE);

    // Every socket of the loopback-only node is bound to loopback or to the multicast
    // group, none to every interface; the subnet node's are bound to every interface.
    let sockets = sockets(&mut p, &hosts);
    let of = |label: &str| -> Vec<(String, u16)> {
        let pid = p.pid(label).unwrap();
        sockets
            .iter()
            .filter(|s| s.0 == pid)
            .map(|s| (s.1.clone(), s.2))
            .collect()
    };
    let (mine, control) = (of("world-loopback"), of("world-subnet"));
    assert!(mine.len() >= 4, "the node's sockets: {mine:?}");
    for (host, port) in &mine {
        assert!(
            host == "127.0.0.1" || host == "239.255.0.1",
            "a loopback-only socket bound to {host}:{port}: {mine:?}"
        );
    }
    assert!(control.iter().any(|(h, _)| h == "0.0.0.0"), "{control:?}");

    // Datagrams from host 1 to those ports at host 0's address reach no socket: each
    // comes back as ICMP port unreachable. The subnet node's every-interface ports (the
    // control) take theirs.
    let ports = |s: &[(String, u16)], host: &str| -> Vec<u16> {
        s.iter()
            .filter(|(h, _)| h == host)
            .map(|(_, p)| *p)
            .collect()
    };
    let closed = probe(
        &mut p,
        &hosts,
        lan,
        &mine.iter().map(|s| s.1).collect::<Vec<_>>(),
    );
    assert!(closed.iter().all(|&c| c), "{mine:?} closed: {closed:?}");
    let open = probe(&mut p, &hosts, lan, &ports(&control, "0.0.0.0"));
    assert!(open.iter().all(|&c| !c), "{control:?} closed: {open:?}");

    // A foreign participant on host 1 that knows host 0's address: the loopback-only
    // node never matches it, the subnet one does and refuses its samples.
    let corpus_path = p.dir.join("corpus.json");
    let spec: Vec<_> = corpus(3, 1)
        .into_iter()
        .filter(|s| s.topic == "rt/episode/spec" && s.kind == "random bytes")
        .collect();
    std::fs::write(&corpus_path, serde_json::to_string(&spec).unwrap()).unwrap();
    let mut far = flood_command(&p, loopback, &corpus_path, "2", "8");
    far.env("CYCLONEDDS_URI", cyclone_on_host(lan));
    let out = p.run("cyclone far", hosts.on(1, &far), MINUTE);
    assert_eq!(
        out.status.code(),
        Some(2),
        "{}",
        String::from_utf8_lossy(&out.stdout)
    );
    assert!(
        String::from_utf8_lossy(&out.stderr)
            .contains("no suite reader matched within 8.0 s on: rt/episode/spec"),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let mut control = flood_command(&p, subnet, &corpus_path, "2", "30");
    control.env("CYCLONEDDS_URI", cyclone_on_host(lan));
    p.run_ok("cyclone far (subnet)", hosts.on(1, &control), MINUTE);

    // Loopback peers still work: the same participant on host 0's loopback matches.
    let near = flood_command(&p, loopback, &corpus_path, "2", "30");
    p.run_ok("cyclone near", hosts.on(0, &near), MINUTE);

    for label in ["world-loopback", "world-subnet"] {
        let status = p.terminate(label, Duration::from_secs(10));
        assert!(status.success(), "{label}: {status}");
        let log = p.log(label);
        let undecodable: u64 = log
            .lines()
            .find_map(|l| l.split_once(", undecodable: "))
            .and_then(|(_, r)| r.split(',').next()?.parse().ok())
            .unwrap_or_else(|| panic!("{label} gave no closing line:\n{log}"));
        assert!(
            undecodable > 0,
            "{label} received nothing of the flood:\n{log}"
        );
    }
}
