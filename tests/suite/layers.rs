//! The crates' layers (docs/architecture.md), read from `cargo metadata`: which crate of
//! the workspace may import which, and which libraries may pull in ROS 2, tokio, clap or
//! plotters without a feature.

use std::collections::BTreeMap;

/// A workspace crate's dependencies: name -> whether it is optional (behind a feature).
type Deps = BTreeMap<String, bool>;

/// Every workspace crate's normal (not dev or build) dependencies.
fn workspace() -> BTreeMap<String, Deps> {
    let meta = rc_suite_tests::workspace_metadata();
    let mut crates = BTreeMap::new();
    for package in meta["packages"].as_array().expect("packages") {
        let mut deps = Deps::new();
        for dep in package["dependencies"].as_array().expect("dependencies") {
            if dep["kind"].is_null() {
                deps.insert(
                    dep["name"].as_str().expect("a name").to_string(),
                    dep["optional"].as_bool().unwrap_or(false),
                );
            }
        }
        crates.insert(package["name"].as_str().expect("a name").to_string(), deps);
    }
    crates
}

/// The imports that break the layers: (crate, crate it must not import).
const FORBIDDEN: &[(&str, &str)] = &[
    ("rc-world", "rc-decision"),
    ("rc-world", "rc-planner"),
    ("rc-planner", "rc-decision"),
    ("rc-decision", "rc-planner"),
];

/// What world, decision and planner still import of one another, until the episode layer
/// (the spec on the wire and the lockstep modules) is a crate above them: nothing else
/// may join this list.
const STILL_ALLOWED: &[(&str, &str)] = &[("rc-decision", "rc-world"), ("rc-planner", "rc-world")];

/// The crates that may pull these in without a feature: the ones they are for.
const HEAVY: &[(&str, &[&str])] = &[
    ("ros2-client", &["rc-ros"]),
    ("rc-ros", &[]),
    ("tokio", &["rc-ros"]),
    ("clap", &[]),
    ("plotters", &["rc-draw"]),
];

#[test]
fn the_vocabulary_and_the_interfaces_import_no_crate_of_ours() {
    let crates = workspace();
    for base in ["rc-core", "rc-msgs"] {
        let ours: Vec<&String> = crates[base]
            .keys()
            .filter(|d| crates.contains_key(*d))
            .collect();
        assert!(ours.is_empty(), "{base} imports {ours:?}");
    }
}

#[test]
fn world_decision_and_planner_do_not_import_one_another() {
    let crates = workspace();
    let siblings = ["rc-world", "rc-decision", "rc-planner"];
    for a in siblings {
        for b in siblings {
            let Some(_) = crates[a].get(b) else { continue };
            assert!(
                !FORBIDDEN.contains(&(a, b)) && STILL_ALLOWED.contains(&(a, b)),
                "{a} imports {b} (docs/architecture.md)"
            );
        }
    }
    // The exceptions are still needed: one that is not is taken off the list.
    for (a, b) in STILL_ALLOWED {
        assert!(
            crates[*a].contains_key(*b),
            "{a} no longer imports {b}: drop it from STILL_ALLOWED"
        );
    }
}

#[test]
fn libraries_pull_in_ros_tokio_clap_and_plotters_only_behind_a_feature() {
    let crates = workspace();
    let mut bad = Vec::new();
    for (name, deps) in &crates {
        if name == "rc-suite-tests" {
            continue; // the tests' own crate starts nodes: it needs them all
        }
        for (heavy, allowed) in HEAVY {
            if deps.get(*heavy) == Some(&false) && !allowed.contains(&name.as_str()) {
                bad.push(format!("{name} -> {heavy}"));
            }
        }
    }
    assert!(bad.is_empty(), "not behind a feature: {bad:?}");
}

/// The checks themselves fail on what they guard (a forbidden import, a heavy dependency
/// outside a feature), on a made-up workspace.
#[test]
fn the_rules_see_what_they_forbid() {
    let forbidden = |a: &str, b: &str| FORBIDDEN.contains(&(a, b));
    assert!(forbidden("rc-planner", "rc-decision"));
    assert!(!STILL_ALLOWED.contains(&("rc-planner", "rc-decision")));
    let mut evolver = Deps::new();
    evolver.insert("clap".into(), false);
    let heavy_ok = |name: &str, deps: &Deps| {
        HEAVY
            .iter()
            .all(|(h, allowed)| deps.get(*h) != Some(&false) || allowed.contains(&name))
    };
    assert!(!heavy_ok("rc-evolver", &evolver));
    evolver.insert("clap".into(), true);
    assert!(heavy_ok("rc-evolver", &evolver));
}
