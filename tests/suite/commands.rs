//! Every command the docs quote parses: its binary exists and accepts the subcommand and
//! options as quoted. Commands are taken from code spans and shell blocks of the project's
//! Markdown; a command counts when it starts with one of the suite's binaries (or
//! `cargo run ... --bin B --`, `target/release/B`, `launch_scripts/suite.sh`).
//!
//! How each is parsed without running it: the clap tools (`evolver`, `planner`, `bag`
//! and the evolver node's own arguments) get `--help` appended, which clap honours only
//! once everything before it parsed; `--ros-args` go through the nodes' own grammar
//! (`RosArgs::split`), and each `-p` must name a parameter the node prints with
//! `--print-parameters`; `suite.sh` options must be ones its `--help` lists, and what it
//! passes on after `--` parses as the evolver node's. Upper-case placeholders (`N`,
//! `FILE`) stand for values and become `1`; `[...]` brackets and `...` are dropped, and of
//! alternatives `a|b` the first is checked.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;
use std::process::Command;

use rc_suite_tests::{ROOT, bin, documents};

/// The clap tools, whose first word is a subcommand.
const TOOLS: &[&str] = &["evolver", "planner", "bag"];
/// The ROS nodes (`evolver_node` also has clap subcommands).
const NODES: &[&str] = &[
    "world_node",
    "decision_node",
    "planner_node",
    "evolver_node",
    "recorder_node",
];

/// One quoted command: where, and its words with the binary first.
#[derive(Debug)]
struct Quoted {
    at: String,
    words: Vec<String>,
}

/// The words of `text` as a command of ours, or None when it is not one.
fn command(text: &str) -> Option<Vec<String>> {
    // Optional parts lose their brackets, alternatives `a|b` become the first.
    let mut words: Vec<String> = text
        .split_whitespace()
        .map(|w| w.trim_matches(|c| c == '[' || c == ']'))
        .map(|w| w.split('|').next().unwrap_or(w).to_string())
        .filter(|w| !w.is_empty() && w != "...")
        .collect();
    if words.first().is_some_and(|w| w == "cargo") {
        // cargo run [--release] [-p CRATE] --bin B [-- ARGS]
        let b = words.iter().position(|w| w == "--bin")?;
        let name = words.get(b + 1)?.clone();
        let rest = match words.iter().position(|w| w == "--") {
            Some(i) => words[i + 1..].to_vec(),
            None => Vec::new(),
        };
        words = std::iter::once(name).chain(rest).collect();
    }
    let head = words.first()?.clone();
    let head = head
        .strip_prefix("target/release/")
        .or_else(|| head.strip_prefix("launch_scripts/"))
        .unwrap_or(&head)
        .to_string();
    if head.contains('/') {
        return None;
    }
    words[0] = head;
    let known = TOOLS.contains(&words[0].as_str())
        || NODES.contains(&words[0].as_str())
        || words[0] == "suite.sh";
    known.then_some(words)
}

/// Every command quoted in the project's Markdown: the lines of shell blocks, and code
/// spans elsewhere (which may run across a line break).
fn quoted() -> Vec<Quoted> {
    let mut out = Vec::new();
    for doc in documents() {
        let text = std::fs::read_to_string(Path::new(ROOT).join(&doc)).unwrap();
        // The text outside fences, line for line (fenced lines left empty).
        let mut prose = String::new();
        let mut fence: Option<String> = None;
        for (n, line) in text.lines().enumerate() {
            let at = format!("{}:{}", doc.display(), n + 1);
            if let Some(lang) = line.trim_start().strip_prefix("```") {
                fence = match fence {
                    Some(_) => None,
                    None => Some(lang.trim().to_string()),
                };
            } else if matches!(fence.as_deref(), Some("sh" | "bash" | "console")) {
                if let Some(words) = command(line) {
                    out.push(Quoted { at, words });
                }
            } else if fence.is_none() {
                prose.push_str(line);
            }
            prose.push('\n');
        }
        let mut line = 1;
        for (k, part) in prose.split('`').enumerate() {
            if k % 2 == 1
                && let Some(words) = command(part)
            {
                out.push(Quoted {
                    at: format!("{}:{line}", doc.display()),
                    words,
                });
            }
            line += part.matches('\n').count();
        }
    }
    out
}

/// Placeholders become a value every option of ours takes.
fn value(word: &str) -> String {
    let placeholder = word
        .chars()
        .all(|c| c.is_ascii_uppercase() || c.is_ascii_digit() || c == '_')
        && word.chars().next().is_some_and(|c| c.is_ascii_uppercase());
    if placeholder { "1".into() } else { word.into() }
}

/// Runs `binary args... --help` and returns the error, if clap refused the words.
fn clap_refuses(binary: &str, args: &[String]) -> Option<String> {
    let out = Command::new(bin(binary))
        .args(args.iter().map(|w| value(w)))
        .arg("--help")
        .env("RUST_LOG", "error")
        .output()
        .unwrap_or_else(|e| panic!("{binary}: {e}"));
    (!out.status.success()).then(|| String::from_utf8_lossy(&out.stderr).into_owned())
}

/// The parameter names a node declares.
fn parameters(node: &str, cache: &mut BTreeMap<String, BTreeSet<String>>) -> BTreeSet<String> {
    cache
        .entry(node.to_string())
        .or_insert_with(|| {
            let out = Command::new(bin(node))
                .arg("--print-parameters")
                .output()
                .unwrap_or_else(|e| panic!("{node}: {e}"));
            assert!(out.status.success(), "{node} --print-parameters failed");
            String::from_utf8_lossy(&out.stdout)
                .lines()
                .filter(|l| !l.starts_with('#'))
                .filter_map(|l| l.split_once(':').map(|(k, _)| k.trim().to_string()))
                .collect()
        })
        .clone()
}

/// Why `q` does not parse, or None when it does.
fn refusal(q: &Quoted, cache: &mut BTreeMap<String, BTreeSet<String>>) -> Option<String> {
    let (head, args) = (q.words[0].as_str(), &q.words[1..]);
    if TOOLS.contains(&head) {
        return clap_refuses(head, args);
    }
    if head == "suite.sh" {
        let help = Command::new(Path::new(ROOT).join("launch_scripts/suite.sh"))
            .arg("--help")
            .output()
            .expect("suite.sh runs");
        let help = String::from_utf8_lossy(&help.stdout).into_owned();
        let split = args.iter().position(|w| w == "--").unwrap_or(args.len());
        let (own, passed) = (&args[..split], &args[(split + 1).min(args.len())..]);
        let mode = match own.first().map(String::as_str) {
            Some(m @ ("demo" | "evolve" | "nodes")) => m,
            Some(w) if !w.starts_with('-') => return Some(format!("no mode {w}")),
            _ => "demo",
        };
        if let Some(o) = own
            .iter()
            .find(|w| w.starts_with("--") && !help.contains(w.as_str()))
        {
            return Some(format!("suite.sh --help does not list {o}"));
        }
        if passed.is_empty() || mode == "nodes" {
            return None;
        }
        let mut evolver_args = vec![mode.to_string()];
        evolver_args.extend(passed.iter().cloned());
        return clap_refuses("evolver_node", &evolver_args);
    }
    // A node: its own words (clap, for the evolver node), then --ros-args.
    let ros = args.iter().position(|w| w == "--ros-args");
    let own = &args[..ros.unwrap_or(args.len())];
    if own
        .iter()
        .any(|w| w.starts_with('-') && !w.starts_with("--"))
    {
        return Some(format!(
            "{own:?}: ROS arguments need --ros-args before them"
        ));
    }
    if head == "evolver_node" && own.iter().any(|w| w != "--print-parameters") {
        if let Some(e) = clap_refuses(head, own) {
            return Some(e);
        }
    } else if let Some(w) = own.iter().find(|w| *w != "--print-parameters") {
        return Some(format!("{head} takes no argument {w}"));
    }
    let ros = ros?;
    let words = std::iter::once(head.to_string()).chain(args[ros..].iter().map(|w| value(w)));
    match rc_ros::args::RosArgs::split(words) {
        Err(e) => Some(e.to_string()),
        Ok((_, parsed)) => {
            let known = parameters(head, cache);
            parsed
                .params
                .iter()
                .find(|(name, _)| !known.contains(name))
                .map(|(name, _)| format!("{head} has no parameter {name}"))
        }
    }
}

#[test]
fn every_command_the_docs_quote_parses() {
    let commands = quoted();
    let mut cache = BTreeMap::new();
    let refused: Vec<String> = commands
        .iter()
        .filter_map(|q| {
            refusal(q, &mut cache)
                .map(|e| format!("{}: `{}`: {}", q.at, q.words.join(" "), e.trim()))
        })
        .collect();
    assert!(
        refused.is_empty(),
        "commands that do not parse:\n{}",
        refused.join("\n")
    );
    // The docs quote these; a reader that found none would pass vacuously.
    for head in [
        "evolver",
        "planner",
        "bag",
        "evolver_node",
        "planner_node",
        "suite.sh",
    ] {
        assert!(
            commands.iter().any(|q| q.words[0] == head),
            "no quoted command of {head} was found"
        );
    }
}

#[test]
fn a_command_that_does_not_parse_is_refused() {
    let mut cache = BTreeMap::new();
    for (text, why) in [
        ("evolver run --no-such-option 3", "unexpected argument"),
        ("evolver fly", "unrecognized subcommand"),
        ("planner_node -p method:=wavefront", "need --ros-args"),
        (
            "world_node --ros-args -p map.wdth:=10",
            "no parameter map.wdth",
        ),
        ("world_node --ros-args -p", "needs a value"),
        ("suite.sh evolve --no-such", "does not list --no-such"),
        ("suite.sh evolve -- --no-such", "unexpected argument"),
        ("bag export BAG --episode lots", "invalid value"),
    ] {
        let q = Quoted {
            at: "here".into(),
            words: command(text).unwrap(),
        };
        let e = refusal(&q, &mut cache).unwrap_or_else(|| panic!("`{text}` was accepted"));
        assert!(e.contains(why), "`{text}`: {e}");
    }
    for text in [
        "cargo run --release --bin evolver -- run --seed 3 --json F",
        "evolver results [--choices]",
        "world_node --ros-args -p map.width:=10",
        "launch_scripts/suite.sh evolve -- --seed 3 --json results/x.json",
    ] {
        let q = Quoted {
            at: "here".into(),
            words: command(text).unwrap(),
        };
        assert_eq!(refusal(&q, &mut cache), None, "`{text}`");
    }
    assert_eq!(
        command("cargo run --release -p rc_suite_tests --bin large_settle"),
        None
    );
    assert_eq!(command("tests/run.sh"), None);
}
