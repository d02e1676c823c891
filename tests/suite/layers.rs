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

/// Every crate of the workspace on its layer (docs/architecture.md): a crate imports
/// only crates on layers below its own, never one beside it, so that world, decision and
/// planner are siblings that meet only in rc_episode. A new crate fails the test until
/// it is given a layer here and on that page.
const LAYERS: &[(&str, u8)] = &[
    ("rc_msgs", 0),
    ("rc_lattice", 0),
    ("rc_core", 1),
    ("rc_shunting", 1),
    ("rc_ros", 1),
    ("rc_world", 2),
    ("rc_decision", 2),
    ("rc_planner", 2),
    ("rc_maps", 2),
    ("rc_draw", 2),
    ("rc_episode", 3),
    ("rc_evolver", 4),
    ("rc_recorder", 4),
    ("rc_suite", 5),
    ("rc_suite_tests", 5),
];

/// The crates of the river-crossing task, which the shunting field and map planning
/// never import (directly or through another crate): they serve any grid.
const TASK: &[&str] = &[
    "rc_core",
    "rc_world",
    "rc_decision",
    "rc_planner",
    "rc_episode",
];
const TASK_FREE: &[&str] = &["rc_lattice", "rc_shunting", "rc_maps"];

/// Every workspace crate `name` depends on, directly or through others (features on).
fn reach(crates: &BTreeMap<String, Deps>, name: &str) -> Vec<String> {
    let mut seen: Vec<String> = Vec::new();
    let mut todo = vec![name.to_string()];
    while let Some(c) = todo.pop() {
        for dep in crates.get(&c).into_iter().flat_map(|d| d.keys()) {
            if crates.contains_key(dep) && !seen.contains(dep) {
                seen.push(dep.clone());
                todo.push(dep.clone());
            }
        }
    }
    seen
}

/// The task crates each task-free crate reaches.
fn task_imports(crates: &BTreeMap<String, Deps>) -> Vec<String> {
    let mut bad = Vec::new();
    for free in TASK_FREE {
        for dep in reach(crates, free) {
            if TASK.contains(&dep.as_str()) {
                bad.push(format!("{free} -> {dep}"));
            }
        }
    }
    bad
}

/// The imports among `crates` that do not go down a layer (or whose crate has none).
fn upward_or_sideways(crates: &BTreeMap<String, Deps>) -> Vec<String> {
    let layer = |c: &str| LAYERS.iter().find(|(n, _)| *n == c).map(|(_, l)| *l);
    let mut bad = Vec::new();
    for (name, deps) in crates {
        let Some(own) = layer(name) else {
            bad.push(format!("{name} has no layer"));
            continue;
        };
        for dep in deps.keys().filter(|d| crates.contains_key(*d)) {
            match layer(dep) {
                Some(l) if l < own => {}
                _ => bad.push(format!("{name} -> {dep}")),
            }
        }
    }
    bad
}

/// The crates that may pull these in without a feature: the ones they are for.
const HEAVY: &[(&str, &[&str])] = &[
    ("ros2-client", &["rc_ros"]),
    ("rc_ros", &["rc_suite"]),
    ("tokio", &["rc_ros", "rc_suite"]),
    ("clap", &["rc_suite"]),
    ("plotters", &["rc_draw", "rc_suite"]),
];

#[test]
fn every_crate_imports_only_crates_on_the_layers_below_it() {
    let bad = upward_or_sideways(&workspace());
    assert!(
        bad.is_empty(),
        "against the layers (docs/architecture.md): {bad:?}"
    );
}

#[test]
fn the_field_and_map_planning_know_nothing_of_river_crossing() {
    let crates = workspace();
    for free in TASK_FREE {
        assert!(crates.contains_key(*free), "{free} is not in the workspace");
    }
    let bad = task_imports(&crates);
    assert!(bad.is_empty(), "task crates imported: {bad:?}");
}

#[test]
fn libraries_pull_in_ros_tokio_clap_and_plotters_only_behind_a_feature() {
    let crates = workspace();
    let mut bad = Vec::new();
    for (name, deps) in &crates {
        if name == "rc_suite_tests" {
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

/// The checks themselves fail on what they guard (a sibling imported, a crate without a
/// layer, a heavy dependency outside a feature), on a made-up workspace.
#[test]
fn the_rules_see_what_they_forbid() {
    let mut crates = BTreeMap::new();
    crates.insert("rc_core".to_string(), Deps::new());
    crates.insert("rc_decision".to_string(), Deps::new());
    let mut planner = Deps::new();
    planner.insert("rc_core".into(), false);
    crates.insert("rc_planner".to_string(), planner.clone());
    assert!(upward_or_sideways(&crates).is_empty());
    planner.insert("rc_decision".into(), true);
    crates.insert("rc_planner".to_string(), planner);
    assert_eq!(upward_or_sideways(&crates), ["rc_planner -> rc_decision"]);
    crates.insert("rc-new".to_string(), Deps::new());
    assert_eq!(upward_or_sideways(&crates)[0], "rc-new has no layer");
    // Map planning reaching the task's vocabulary through the field.
    let mut shunting = Deps::new();
    shunting.insert("rc_core".into(), false);
    crates.insert("rc_shunting".to_string(), shunting);
    let mut maps = Deps::new();
    maps.insert("rc_shunting".into(), false);
    crates.insert("rc_maps".to_string(), maps);
    assert_eq!(
        task_imports(&crates),
        ["rc_shunting -> rc_core", "rc_maps -> rc_core"]
    );

    let mut evolver = Deps::new();
    evolver.insert("clap".into(), false);
    let heavy_ok = |name: &str, deps: &Deps| {
        HEAVY
            .iter()
            .all(|(h, allowed)| deps.get(*h) != Some(&false) || allowed.contains(&name))
    };
    assert!(!heavy_ok("rc_evolver", &evolver));
    evolver.insert("clap".into(), true);
    assert!(heavy_ok("rc_evolver", &evolver));
}

/// docs/architecture.md draws the same layers as [`LAYERS`]: each crate on the line of
/// its layer in the page's picture.
#[test]
fn the_architecture_page_draws_these_layers() {
    let page = std::fs::read_to_string(format!("{}/docs/architecture.md", rc_suite_tests::ROOT))
        .expect("docs/architecture.md");
    let mut drawn = Vec::new();
    let mut layer = None;
    for line in page
        .lines()
        .skip_while(|l| *l != "```text")
        .skip(1)
        .take_while(|l| *l != "```")
    {
        let mut words = line.split_whitespace().peekable();
        if words.peek() == Some(&"layer") {
            words.next();
            layer = words.next().and_then(|n| n.parse::<u8>().ok());
        }
        if let (Some(name), Some(l)) = (words.next().filter(|w| w.starts_with("rc_")), layer) {
            drawn.push((name.to_string(), l));
        }
    }
    let mut want: Vec<(String, u8)> = LAYERS.iter().map(|(n, l)| (n.to_string(), *l)).collect();
    want.sort_by_key(|(n, l)| (std::cmp::Reverse(*l), n.clone()));
    drawn.sort_by_key(|(n, l)| (std::cmp::Reverse(*l), n.clone()));
    assert_eq!(
        drawn, want,
        "docs/architecture.md's picture is not the test's layers"
    );
}

/// The longest a source file of a crate (`src/`, unit tests in their own `tests.rs`
/// apart) may grow before it is split: each part small enough to read alone.
const MAX_LINES: usize = 800;

/// The `.rs` files under `dir`, recursively.
fn sources(dir: &std::path::Path, out: &mut Vec<std::path::PathBuf>) {
    for entry in std::fs::read_dir(dir).expect("a readable folder").flatten() {
        let path = entry.path();
        if path.is_dir() {
            sources(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// Every `.rs` file under the `src/` of the workspace's library crates (msgs/, nodes/*).
fn crate_sources() -> Vec<std::path::PathBuf> {
    let root = std::path::Path::new(rc_suite_tests::ROOT);
    let mut files = Vec::new();
    sources(&root.join("msgs/src"), &mut files);
    for entry in std::fs::read_dir(root.join("nodes"))
        .expect("nodes/")
        .flatten()
    {
        if entry.path().join("src").is_dir() {
            sources(&entry.path().join("src"), &mut files);
        }
    }
    files
}

#[test]
fn no_source_file_is_longer_than_a_reader_takes_in() {
    let files = crate_sources();
    assert!(files.len() > 50, "found only {} files", files.len());
    let long: Vec<String> = files
        .iter()
        .filter(|f| f.file_name().is_some_and(|n| n != "tests.rs"))
        .filter_map(|f| {
            let lines = std::fs::read_to_string(f)
                .expect("a source file")
                .lines()
                .count();
            (lines > MAX_LINES).then(|| format!("{} ({lines} lines)", f.display()))
        })
        .collect();
    assert!(long.is_empty(), "over {MAX_LINES} lines: {long:?}");
}

/// Whether the binary whose main file is `main` declares `module` (beside it) its own.
fn declares(main: &std::path::Path, module: &std::path::Path) -> bool {
    let text = std::fs::read_to_string(main).expect("a main file");
    let stem = module.file_stem().and_then(|s| s.to_str()).unwrap_or("");
    text.lines().any(|l| l.trim() == format!("mod {stem};"))
}

/// Every file under a crate's `src/bin/` is a binary's main file or one of its own
/// modules: in the folder of a binary whose main file is `src/bin/<name>/main.rs`, and
/// declared by it (a module only another binary uses belongs in that one's folder).
#[test]
fn binaries_keep_their_modules_beside_them() {
    let meta = rc_suite_tests::workspace_metadata();
    let mut mains = Vec::new();
    let mut bin_dirs = Vec::new();
    for package in meta["packages"].as_array().expect("packages") {
        let dir = std::path::Path::new(package["manifest_path"].as_str().expect("a path"))
            .parent()
            .expect("a folder")
            .to_path_buf();
        if dir.join("src/bin").is_dir() {
            bin_dirs.push(dir.join("src/bin"));
        }
        for target in package["targets"].as_array().expect("targets") {
            if target["kind"]
                .as_array()
                .expect("kinds")
                .iter()
                .any(|k| k == "bin")
            {
                mains.push(std::path::PathBuf::from(
                    target["src_path"].as_str().expect("a path"),
                ));
            }
        }
    }
    let mut files = Vec::new();
    for dir in &bin_dirs {
        sources(dir, &mut files);
    }
    assert!(!files.is_empty(), "no binaries found");
    let stray: Vec<String> = files
        .iter()
        .filter(|f| {
            !mains.contains(f)
                && !mains.iter().any(|m| {
                    m.file_name().is_some_and(|n| n == "main.rs")
                        && f.parent() == m.parent()
                        && declares(m, f)
                })
        })
        .map(|f| f.display().to_string())
        .collect();
    assert!(
        stray.is_empty(),
        "not a binary's main file nor a module its main file declares: {stray:?}"
    );
}

/// One meaning per type name: no two public types (struct, enum, type alias, trait) of
/// the workspace's crates share a name, so a name read anywhere means one thing.
#[test]
fn no_two_public_types_share_a_name() {
    let root = std::path::Path::new(rc_suite_tests::ROOT);
    let files = crate_sources();
    let mut seen: BTreeMap<String, Vec<String>> = BTreeMap::new();
    for f in &files {
        let text = std::fs::read_to_string(f).expect("a source file");
        for line in text.lines() {
            let mut words = line.split_whitespace();
            if words.next() != Some("pub") {
                continue;
            }
            let (Some(kind), Some(name)) = (words.next(), words.next()) else {
                continue;
            };
            if ["struct", "enum", "type", "trait"].contains(&kind) {
                let name: String = name
                    .chars()
                    .take_while(|c| c.is_alphanumeric() || *c == '_')
                    .collect();
                let at = f.strip_prefix(root).unwrap_or(f).display().to_string();
                seen.entry(name).or_default().push(at);
            }
        }
    }
    assert!(seen.len() > 100, "found only {} public types", seen.len());
    let shared: Vec<String> = seen
        .iter()
        .filter(|(_, at)| at.len() > 1)
        .map(|(name, at)| format!("{name}: {at:?}"))
        .collect();
    assert!(
        shared.is_empty(),
        "public types that share a name: {shared:?}"
    );
}

/// The `lib.rs` of every library of the workspace: `msgs/` and each crate under `nodes/`
/// that has one.
fn library_roots() -> Vec<std::path::PathBuf> {
    let root = std::path::Path::new(rc_suite_tests::ROOT);
    let mut libs = vec![root.join("msgs/src/lib.rs")];
    for entry in std::fs::read_dir(root.join("nodes"))
        .expect("nodes/")
        .flatten()
    {
        libs.push(entry.path().join("src/lib.rs"));
    }
    libs.retain(|l| l.is_file());
    libs
}

/// One public path per item: a crate either makes a module public or re-exports its
/// items at the root, never both (`pub mod x;` with `pub use x::...;` gives each item
/// two names).
#[test]
fn each_item_has_one_public_path() {
    let libs = library_roots();
    let mut twice = Vec::new();
    for lib in &libs {
        let text = std::fs::read_to_string(lib).expect("a lib.rs");
        for line in text.lines() {
            let Some(name) = line
                .strip_prefix("pub mod ")
                .and_then(|l| l.strip_suffix(';'))
            else {
                continue;
            };
            if text
                .lines()
                .any(|l| l.starts_with(&format!("pub use {name}::")))
            {
                twice.push(format!("{}: {name}", lib.display()));
            }
        }
    }
    assert!(libs.len() > 8, "found only {} libraries", libs.len());
    assert!(
        twice.is_empty(),
        "public modules whose items are also re-exported: {twice:?}"
    );
}

/// Every library of the workspace warns on an undocumented public item (and the lint
/// step, `-D warnings`, makes that an error): its `lib.rs` says so at the top.
#[test]
fn every_library_warns_on_missing_docs() {
    let libs = library_roots();
    assert!(libs.len() >= 13, "libraries found: {libs:?}");
    let silent: Vec<_> = libs
        .iter()
        .filter(|l| {
            !std::fs::read_to_string(l)
                .expect("a lib.rs")
                .lines()
                .any(|line| line.trim() == "#![warn(missing_docs)]")
        })
        .collect();
    assert!(
        silent.is_empty(),
        "without #![warn(missing_docs)]: {silent:?}"
    );
}
