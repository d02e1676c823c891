//! The places that restate the contract or the definitions agree with them: the topic
//! table and the lockstep protocol of `docs/nodes.md`, and the ROS 2 package's CMakeLists.

use rc_msgs::contract::{Contract, Durability, Reliability};
use rc_msgs::definitions::DEFINITIONS;

const NODES: &str = include_str!("../../docs/nodes.md");
const CMAKE: &str = include_str!("../rc_msgs/CMakeLists.txt");

#[test]
fn the_nodes_page_topic_table_is_the_contract() {
    let c = Contract::get();
    let table: Vec<&str> = NODES
        .lines()
        .filter(|l| l.starts_with("| `") && l.matches('|').count() == 6)
        .collect();
    assert_eq!(
        table.len(),
        c.topics.len(),
        "docs/nodes.md rows: {table:#?}"
    );
    for (row, t) in table.iter().zip(&c.topics) {
        let q = t.qos;
        let qos = format!(
            "{}, {}, depth {}",
            match q.reliability {
                Reliability::Reliable => "reliable",
                Reliability::BestEffort => "best effort",
            },
            match q.durability {
                Durability::Volatile => "volatile",
                Durability::TransientLocal => "transient local",
            },
            q.depth
        );
        let want = format!(
            "| `{}` | `{}` | {qos} | {} | {} |",
            t.name,
            t.type_name,
            t.publishers.join(", "),
            t.subscribers.join(", ")
        );
        assert_eq!(*row, want);
    }
}

#[test]
fn the_nodes_page_protocol_is_the_contract() {
    let steps: Vec<&str> = NODES
        .lines()
        .skip_while(|l| *l != "## The lockstep protocol")
        .skip(1)
        .skip_while(|l| l.is_empty())
        .take_while(|l| !l.is_empty())
        .collect();
    let want: Vec<String> = Contract::get()
        .protocol
        .iter()
        .enumerate()
        .map(|(i, step)| format!("{}. {step}", i + 1))
        .collect();
    assert!(!want.is_empty());
    assert_eq!(
        steps, want,
        "docs/nodes.md's protocol is not msgs/topics.json's"
    );
}

#[test]
fn the_ros_package_builds_every_definition() {
    let ours: Vec<String> = DEFINITIONS
        .iter()
        .filter(|(t, _)| t.package == "rc_msgs")
        .map(|(t, _)| format!("\"msg/{}.msg\"", t.name))
        .collect();
    let listed: Vec<String> = CMAKE
        .lines()
        .map(str::trim)
        .filter(|l| l.starts_with("\"msg/"))
        .map(String::from)
        .collect();
    let mut want = ours.clone();
    want.sort();
    assert_eq!(listed, want);
    let on_disk = std::fs::read_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/rc_msgs/msg"))
        .unwrap()
        .count();
    assert_eq!(
        on_disk,
        ours.len(),
        "a .msg file without a Rust mirror, or the reverse"
    );
}
