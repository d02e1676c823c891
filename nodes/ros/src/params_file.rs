//! ROS 2 parameter files (`--ros-args --params-file FILE`), as rcl reads them:
//!
//! ```yaml
//! planner_server:            # a node's name, or its namespace and then its name
//!   ros__parameters:
//!     expected_planner_frequency: 20.0
//!     planner_plugins: ["GridBased"]
//!     GridBased:             # nested maps are dotted names: GridBased.plugin
//!       plugin: "rc_planner::Shunting"
//! /**:                       # every node
//!   ros__parameters:
//!     transform_tolerance: 0.5
//! ```
//!
//! A section applies to a node when its name matches the node's fully qualified name as
//! rclcpp matches it: a name without a leading `/` is taken from the root, `/*` stands
//! for one name and `/**` for any number (none included). Sections apply in rclcpp's
//! order, sorted by their names, so `/planner_server` overrides `/**`. Each value
//! becomes an assignment as `-p` makes one (its text, read by the setting's type),
//! lists as JSON arrays. What rcl refuses is refused here too: aliases, several
//! documents, lists of lists or maps, a section without `ros__parameters`.

use std::collections::BTreeMap;

use saphyr_parser::{Event, Parser, ScalarStyle};
use thiserror::Error;

/// A parameter file that does not read.
#[derive(Debug, Error, PartialEq, Eq)]
pub enum ParamsFileError {
    /// Not YAML.
    #[error("not YAML: {0}")]
    Yaml(String),
    /// YAML, but not laid out as a ROS 2 parameter file.
    #[error("{0}")]
    Layout(String),
}

/// A YAML node as rcl's parser sees one.
#[derive(Debug)]
enum Node {
    /// A scalar's text, and whether it was quoted (a quoted scalar is always a string).
    Scalar(String, bool),
    List(Vec<Node>),
    Map(Vec<(String, Node)>),
}

/// The assignments of `text` for the node named `node_fqn` (`/ns/name`), in the order
/// rclcpp applies them (a later one overrides an earlier one).
pub fn assignments(text: &str, node_fqn: &str) -> Result<Vec<(String, String)>, ParamsFileError> {
    let Some(root) = document(text)? else {
        return Ok(Vec::new());
    };
    let Node::Map(entries) = root else {
        return Err(layout("the file must be a map of node names"));
    };
    let mut sections = BTreeMap::<String, Vec<(String, String)>>::new();
    for (key, node) in entries {
        collect(&key, node, &mut sections)?;
    }
    Ok(sections
        .into_iter()
        .filter(|(pattern, _)| matches(pattern, node_fqn))
        .flat_map(|(_, params)| params)
        .collect())
}

fn layout(why: impl Into<String>) -> ParamsFileError {
    ParamsFileError::Layout(why.into())
}

/// The one document of `text` as a tree; `None` for an empty file.
fn document(text: &str) -> Result<Option<Node>, ParamsFileError> {
    let mut events = Vec::new();
    for e in Parser::new_from_str(text) {
        let (event, span) = e.map_err(|e| ParamsFileError::Yaml(e.to_string()))?;
        events.push((event, span.start.line()));
    }
    let mut it = events.into_iter().peekable();
    let mut root = None;
    while let Some((event, line)) = it.next() {
        match event {
            Event::StreamStart | Event::StreamEnd | Event::DocumentEnd | Event::Nothing => {}
            Event::DocumentStart(_) => {
                if root.is_some() {
                    return Err(layout(format!(
                        "line {line}: a second document; a parameter file holds one"
                    )));
                }
                if it
                    .peek()
                    .is_some_and(|(e, _)| matches!(e, Event::DocumentEnd))
                {
                    continue;
                }
                let (first, line) = it.next().ok_or_else(|| layout("the file ends early"))?;
                root = Some(node(first, line, &mut it)?);
            }
            other => return Err(layout(format!("line {line}: unexpected {other:?}"))),
        }
    }
    Ok(root)
}

fn node<'a>(
    event: Event<'a>,
    line: usize,
    it: &mut impl Iterator<Item = (Event<'a>, usize)>,
) -> Result<Node, ParamsFileError> {
    Ok(match event {
        Event::Scalar(text, style, _, _) => {
            Node::Scalar(text.into_owned(), style != ScalarStyle::Plain)
        }
        Event::SequenceStart(..) => {
            let mut items = Vec::new();
            loop {
                let (e, l) = it.next().ok_or_else(|| layout("the file ends in a list"))?;
                if matches!(e, Event::SequenceEnd) {
                    break;
                }
                items.push(node(e, l, it)?);
            }
            Node::List(items)
        }
        Event::MappingStart(..) => {
            let mut entries = Vec::new();
            loop {
                let (e, l) = it.next().ok_or_else(|| layout("the file ends in a map"))?;
                let key = match e {
                    Event::MappingEnd => break,
                    Event::Scalar(k, ..) => k.into_owned(),
                    _ => return Err(layout(format!("line {l}: a map key must be a name"))),
                };
                let (e, l) = it
                    .next()
                    .ok_or_else(|| layout("the file ends after a key"))?;
                entries.push((key, node(e, l, it)?));
            }
            Node::Map(entries)
        }
        Event::Alias(_) => {
            return Err(layout(format!(
                "line {line}: an alias (*name); ROS 2 parameter files do not take them"
            )));
        }
        other => return Err(layout(format!("line {line}: unexpected {other:?}"))),
    })
}

/// The sections under `path` (a node name so far), into `out` by node name.
fn collect(
    path: &str,
    node: Node,
    out: &mut BTreeMap<String, Vec<(String, String)>>,
) -> Result<(), ParamsFileError> {
    let Node::Map(entries) = node else {
        return Err(layout(format!(
            "{path}: a node's entry must be a map holding ros__parameters"
        )));
    };
    for (key, value) in entries {
        if key == "ros__parameters" {
            let name = format!("/{}", path.trim_start_matches('/'));
            let params = out.entry(name).or_default();
            flatten("", value, params).map_err(|e| layout(format!("{path}: {e}")))?;
        } else {
            let deeper = format!(
                "{}/{}",
                path.trim_end_matches('/'),
                key.trim_start_matches('/')
            );
            collect(&deeper, value, out)?;
        }
    }
    Ok(())
}

/// `node`'s parameters under `prefix`, as `-p` assignments.
fn flatten(prefix: &str, node: Node, out: &mut Vec<(String, String)>) -> Result<(), String> {
    let name = |key: &str| match prefix {
        "" => key.to_string(),
        p => format!("{p}.{key}"),
    };
    match node {
        Node::Map(entries) => {
            for (key, value) in entries {
                flatten(&name(&key), value, out)?;
            }
        }
        _ if prefix.is_empty() => return Err("ros__parameters must be a map".into()),
        Node::Scalar(text, _) => out.push((prefix.to_string(), text)),
        Node::List(items) => {
            let items = items
                .into_iter()
                .map(|item| match item {
                    Node::Scalar(text, true) => Ok(serde_json::Value::String(text)),
                    Node::Scalar(text, false) => Ok(plain(&text)),
                    _ => Err(format!("{prefix}: a list's items must be plain values")),
                })
                .collect::<Result<Vec<_>, _>>()?;
            out.push((
                prefix.to_string(),
                serde_json::Value::Array(items).to_string(),
            ));
        }
    }
    Ok(())
}

/// A plain list item: a number or boolean as itself, anything else as a string.
fn plain(text: &str) -> serde_json::Value {
    match text {
        "true" | "True" | "TRUE" => serde_json::Value::Bool(true),
        "false" | "False" | "FALSE" => serde_json::Value::Bool(false),
        _ => serde_json::from_str::<serde_json::Number>(text)
            .map(serde_json::Value::Number)
            .unwrap_or_else(|_| serde_json::Value::String(text.into())),
    }
}

/// Whether a section's name matches a node's fully qualified name, as rclcpp's regex
/// (`/*` one name, `/**` any number of names) does.
fn matches(pattern: &str, fqn: &str) -> bool {
    fn go(pattern: &[&str], names: &[&str]) -> bool {
        match (pattern.split_first(), names.split_first()) {
            (None, None) => true,
            (Some((&"**", rest)), _) => {
                go(rest, names) || names.split_first().is_some_and(|(_, n)| go(pattern, n))
            }
            (Some((&p, rest)), Some((&n, more))) => (p == "*" || p == n) && go(rest, more),
            _ => false,
        }
    }
    fn names(s: &str) -> Vec<&str> {
        s.split('/').filter(|t| !t.is_empty()).collect()
    }
    go(&names(pattern), &names(fqn))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pairs(v: &[(&str, &str)]) -> Vec<(String, String)> {
        v.iter()
            .map(|(a, b)| (a.to_string(), b.to_string()))
            .collect()
    }

    const NAV2: &str = r#"
planner_server:
  ros__parameters:
    expected_planner_frequency: 20.0
    planner_plugins: ["GridBased", Fast]
    GridBased:
      plugin: "rc_planner::Shunting"
      tolerance: 0.5
      allow_unknown: true
controller_server:
  ros__parameters:
    controller_frequency: 20.0
"#;

    #[test]
    fn reads_a_nav2_section_as_dotted_assignments() {
        assert_eq!(
            assignments(NAV2, "/planner_server").unwrap(),
            pairs(&[
                ("expected_planner_frequency", "20.0"),
                ("planner_plugins", r#"["GridBased","Fast"]"#),
                ("GridBased.plugin", "rc_planner::Shunting"),
                ("GridBased.tolerance", "0.5"),
                ("GridBased.allow_unknown", "true"),
            ])
        );
        assert_eq!(assignments(NAV2, "/planner").unwrap(), []);
        // In a namespace, `planner_server` (from the root) no longer names the node.
        assert_eq!(assignments(NAV2, "/robot1/planner_server").unwrap(), []);
        assert_eq!(assignments("", "/planner_server").unwrap(), []);
    }

    #[test]
    fn matches_namespaces_and_wildcards_in_rclcpps_order() {
        let text = r#"
/**:
  ros__parameters:
    a: 1
    b: 1
robot1:
  planner_server:
    ros__parameters:
      a: 3
/robot1/*:
  ros__parameters:
    b: 2
    list: [1, 2.5, "x", y, True]
"#;
        assert_eq!(
            assignments(text, "/robot1/planner_server").unwrap(),
            pairs(&[
                ("a", "1"),
                ("b", "1"),
                ("b", "2"),
                ("list", r#"[1,2.5,"x","y",true]"#),
                ("a", "3"),
            ])
        );
        assert_eq!(
            assignments(text, "/planner").unwrap(),
            pairs(&[("a", "1"), ("b", "1")])
        );
        assert!(matches("/**", "/"));
        assert!(matches("/**/planner", "/a/b/planner"));
        assert!(matches("/**/planner", "/planner"));
        assert!(!matches("/*/planner", "/planner"));
        assert!(!matches("/a/*", "/a/b/c"));
    }

    #[test]
    fn refuses_what_rcl_refuses() {
        let cases = [
            ("a: [", "not YAML"),
            ("- a\n- b\n", "the file must be a map of node names"),
            ("n:\n  x: 1\n", "n/x: a node's entry must be a map"),
            (
                "n:\n  ros__parameters: 3\n",
                "ros__parameters must be a map",
            ),
            (
                "n:\n  ros__parameters:\n    l: [[1]]\n",
                "n: l: a list's items",
            ),
            (
                "n:\n  ros__parameters:\n    a: &x 1\n    b: *x\n",
                "line 4: an alias",
            ),
            (
                "n:\n  ros__parameters:\n    a: 1\n---\nm:\n  ros__parameters: {}\n",
                "a second document",
            ),
        ];
        for (text, want) in cases {
            let e = assignments(text, "/n").unwrap_err().to_string();
            assert!(e.contains(want), "{text:?}: {e}");
        }
    }
}
