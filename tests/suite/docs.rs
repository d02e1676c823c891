//! Every relative link in the project's Markdown (README.md, docs/, and the READMEs of
//! the crates, launch scripts and bags) resolves: the file exists, and an anchor names a
//! heading of the file it points into (GitHub's slugs).

use std::path::{Path, PathBuf};

use rc_suite_tests::{ROOT, documents, files_under};

/// The targets of the inline links `[text](target)` outside code blocks and code spans.
fn links(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut fenced = false;
    for line in text.lines() {
        if line.trim_start().starts_with("```") {
            fenced = !fenced;
            continue;
        }
        if fenced {
            continue;
        }
        // Drop code spans, whose brackets are not links.
        let plain: String = line.split('`').step_by(2).collect::<Vec<_>>().join("");
        let mut rest = plain.as_str();
        while let Some(i) = rest.find("](") {
            let after = &rest[i + 2..];
            let Some(j) = after.find(')') else { break };
            out.push(after[..j].to_string());
            rest = &after[j..];
        }
    }
    out
}

/// GitHub's anchor for a heading: lower case, punctuation but `-` and `_` dropped,
/// spaces as `-`.
fn slug(heading: &str) -> String {
    heading
        .trim()
        .to_lowercase()
        .chars()
        .filter(|c| c.is_alphanumeric() || matches!(c, ' ' | '-' | '_'))
        .map(|c| if c == ' ' { '-' } else { c })
        .collect()
}

fn anchors(text: &str) -> Vec<String> {
    let mut fenced = false;
    let mut out = Vec::new();
    for line in text.lines() {
        if line.trim_start().starts_with("```") {
            fenced = !fenced;
        } else if !fenced && line.starts_with('#') {
            out.push(slug(line.trim_start_matches('#')));
        }
    }
    out
}

#[test]
fn every_relative_link_in_the_docs_resolves() {
    let docs = documents();
    assert!(docs.len() >= 8, "only {docs:?}");
    let mut bad = Vec::new();
    let mut checked = 0;
    for doc in &docs {
        let text = std::fs::read_to_string(Path::new(ROOT).join(doc)).unwrap();
        for link in links(&text) {
            if link.contains("://") || link.starts_with("mailto:") {
                continue;
            }
            checked += 1;
            let (file, anchor) = match link.split_once('#') {
                Some((f, a)) => (f, Some(a)),
                None => (link.as_str(), None),
            };
            let target = if file.is_empty() {
                doc.clone()
            } else {
                doc.parent().unwrap().join(file)
            };
            let full = Path::new(ROOT).join(&target);
            if !full.exists() {
                bad.push(format!(
                    "{}: {link} (no {})",
                    doc.display(),
                    target.display()
                ));
                continue;
            }
            if let Some(a) = anchor {
                let into = std::fs::read_to_string(&full).unwrap_or_default();
                if !anchors(&into).iter().any(|h| h == a) {
                    bad.push(format!("{}: {link} (no heading #{a})", doc.display()));
                }
            }
        }
    }
    assert!(bad.is_empty(), "broken links:\n{}", bad.join("\n"));
    assert!(checked > 50, "only {checked} links checked");
}

/// `path` with `.` and `..` resolved (the files exist; links use no symlinks).
fn normal(path: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for c in path.components() {
        match c {
            std::path::Component::CurDir => {}
            std::path::Component::ParentDir => {
                out.pop();
            }
            other => out.push(other),
        }
    }
    out
}

#[test]
fn every_page_and_crate_readme_is_reachable_from_the_readme() {
    let docs: Vec<PathBuf> = documents().iter().map(|d| normal(d)).collect();
    let mut seen = vec![PathBuf::from("README.md")];
    let mut todo = seen.clone();
    while let Some(doc) = todo.pop() {
        let text = std::fs::read_to_string(Path::new(ROOT).join(&doc)).unwrap();
        for link in links(&text) {
            let file = link.split('#').next().unwrap_or("");
            if file.is_empty() || link.contains("://") {
                continue;
            }
            let mut target = normal(&doc.parent().unwrap().join(file));
            if Path::new(ROOT).join(&target).is_dir() {
                target.push("README.md");
            }
            if docs.contains(&target) && !seen.contains(&target) {
                seen.push(target.clone());
                todo.push(target);
            }
        }
    }
    let unreachable: Vec<String> = docs
        .iter()
        .filter(|d| !seen.contains(d))
        .map(|d| d.display().to_string())
        .collect();
    assert!(
        unreachable.is_empty(),
        "not reachable by links from README.md: {unreachable:?}"
    );
}

#[test]
fn the_link_reader_finds_links_and_slugs_headings() {
    assert_eq!(
        links("see [a](x.md#b-c), `[not](y)` and\n```\n[no](z)\n```\n[c](#d)"),
        ["x.md#b-c", "#d"]
    );
    assert_eq!(slug(" The `evolver` command"), "the-evolver-command");
    assert_eq!(
        slug(" Planners: the wavefront, maps, nav2 and a conformance kit"),
        "planners-the-wavefront-maps-nav2-and-a-conformance-kit"
    );
}

/// Each node's README, the heading of its section there ("" for a README of one node),
/// its binary and its name in the contract.
const NODES: &[(&str, &str, &str, Option<&str>)] = &[
    ("suite", "## `world_node`", "world_node", Some("world")),
    (
        "suite",
        "## `decision_node`",
        "decision_node",
        Some("decision"),
    ),
    (
        "suite",
        "## `planner_node`",
        "planner_node",
        Some("planner"),
    ),
    (
        "suite",
        "## `evolver_node`",
        "evolver_node",
        Some("evolver"),
    ),
    ("suite", "## `recorder_node`", "recorder_node", None),
];

/// The lines of the first fenced block of `lang` after the heading `section`.
fn block<'a>(text: &'a str, section: &str, lang: &str) -> Vec<&'a str> {
    text.lines()
        .skip_while(|l| *l != section)
        .skip_while(|l| *l != format!("```{lang}"))
        .skip(1)
        .take_while(|l| *l != "```")
        .collect()
}

/// The part of a README under `heading` (the whole README for ""), to the next heading
/// of the same level.
fn section(text: &str, heading: &str) -> String {
    if heading.is_empty() {
        return text.to_string();
    }
    let level = heading.split(' ').next().unwrap_or("");
    let mut lines = text.lines().skip_while(|l| *l != heading);
    let first = lines
        .next()
        .unwrap_or_else(|| panic!("no heading {heading}"));
    std::iter::once(first)
        .chain(lines.take_while(|l| l.split(' ').next() != Some(level)))
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn each_node_crate_readme_has_its_parameters_and_topics() {
    let contract = rc_msgs::contract::Contract::get();
    for &(dir, heading, binary, node) in NODES {
        let path = format!("{ROOT}/nodes/{dir}/README.md");
        let whole = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
        let readme = section(&whole, heading);
        let sub = if heading.is_empty() { "##" } else { "###" };
        let out = std::process::Command::new(rc_suite_tests::bin(binary))
            .arg("--print-parameters")
            .output()
            .unwrap_or_else(|e| panic!("{binary}: {e}"));
        assert!(out.status.success(), "{binary} --print-parameters failed");
        let printed = String::from_utf8(out.stdout).unwrap();
        assert_eq!(
            block(&readme, &format!("{sub} Parameters"), "yaml"),
            printed.lines().collect::<Vec<_>>(),
            "{path} {heading}: the parameter block is not {binary}'s"
        );
        let rows: Vec<&str> = readme
            .lines()
            .skip_while(|l| *l != format!("{sub} Topics"))
            .filter(|l| l.starts_with("| `"))
            .collect();
        let want: Vec<String> = contract
            .topics
            .iter()
            .filter_map(|t| {
                let node = node?;
                let roles: Vec<&str> = [
                    t.publishers
                        .iter()
                        .any(|p| p == node)
                        .then_some("publishes"),
                    t.subscribers
                        .iter()
                        .any(|s| s == node)
                        .then_some("subscribes"),
                ]
                .into_iter()
                .flatten()
                .collect();
                (!roles.is_empty()).then(|| {
                    format!(
                        "| `{}` | `{}` | {} |",
                        t.name,
                        t.type_name,
                        roles.join(", ")
                    )
                })
            })
            .collect();
        assert_eq!(
            rows, want,
            "{path} {heading}: the topics are not the contract's"
        );
        assert_eq!(node.is_some(), !want.is_empty(), "{binary}");
    }
}

/// The repository paths named in code spans of `text` (`nodes/...`, `docs/...`), with
/// their line numbers; placeholders (`<seed>`, `*`, `{a,b}`) are not paths.
fn quoted_paths(text: &str) -> Vec<(usize, String)> {
    const DIRS: &[&str] = &[
        "nodes/",
        "msgs/",
        "docs/",
        "tests/",
        "results/",
        "launch_scripts/",
        "bags/",
        "vendor/",
    ];
    let mut out = Vec::new();
    for (n, line) in text.lines().enumerate() {
        for span in line.split('`').skip(1).step_by(2) {
            let Some(word) = span.split_whitespace().next() else {
                continue;
            };
            let word = word.trim_end_matches(['.', ',', ':', ';', ')']);
            if DIRS.iter().any(|d| word.starts_with(d))
                && !word.contains(['<', '*', '{', '[', '$'])
                && !word.contains("...")
            {
                out.push((n + 1, word.to_string()));
            }
        }
    }
    out
}

/// Whether `path` is in a clean clone: tracked by git (a file, or a folder holding one), or
/// ignored, which is what the commands' outputs are (`results/replicate.json`), so that a
/// file that exists only here does not pass.
fn in_a_clean_clone(path: &str) -> bool {
    let git = |args: &[&str]| {
        std::process::Command::new("git")
            .current_dir(ROOT)
            .args(args)
            .output()
            .expect("git runs")
    };
    let tracked = git(&["ls-files", "--", path]);
    !tracked.stdout.is_empty() || git(&["check-ignore", "-q", "--", path]).status.success()
}

#[test]
fn every_file_the_docs_name_exists() {
    let mut missing = Vec::new();
    // Rust sources too: their doc comments name files.
    for doc in documents()
        .into_iter()
        .chain(files_under(&["msgs", "nodes", "tests"], "rs"))
    {
        let text = std::fs::read_to_string(Path::new(ROOT).join(&doc)).unwrap();
        for (line, path) in quoted_paths(&text) {
            if !in_a_clean_clone(&path) {
                missing.push(format!("{}:{line}: {path}", doc.display()));
            }
        }
    }
    assert!(
        missing.is_empty(),
        "named in the docs, missing:\n{}",
        missing.join("\n")
    );
    assert_eq!(
        quoted_paths("see `docs/nodes.md`, `docs/a/<b>.md` and `cargo run`; `tests/run.sh -q`."),
        [
            (1, "docs/nodes.md".to_string()),
            (1, "tests/run.sh".to_string())
        ]
    );
}

/// The numbers in `text` (`1,146`, `0.35`, `4096`), as written; link targets are skipped
/// by the caller.
fn numbers(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut cur = String::new();
    let chars: Vec<char> = text.chars().collect();
    for (i, &c) in chars.iter().enumerate() {
        let joins = matches!(c, '.' | ',')
            && !cur.is_empty()
            && chars.get(i + 1).is_some_and(|n| n.is_ascii_digit());
        if c.is_ascii_digit() || joins {
            cur.push(c);
        } else if !cur.is_empty() {
            out.push(std::mem::take(&mut cur));
        }
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}

/// The status page summarises: each figure in a row is one that a page the row links to
/// states (its own command is there), so a figure re-measured there and not here fails.
#[test]
fn every_figure_on_the_status_page_is_on_a_page_its_row_links_to() {
    let status = std::fs::read_to_string(format!("{ROOT}/docs/status.md")).unwrap();
    let mut stale = Vec::new();
    let mut rows = 0;
    for row in status
        .lines()
        .filter(|l| l.starts_with("| ") && !l.starts_with("| part"))
    {
        rows += 1;
        let mut pages = String::new();
        for link in links(row) {
            let file = link.split('#').next().unwrap_or("");
            if let Ok(text) = std::fs::read_to_string(format!("{ROOT}/docs/{file}")) {
                pages.push_str(&text);
            }
        }
        // The row without its link targets, whose numbers are file names.
        let mut plain = row.to_string();
        for link in links(row) {
            plain = plain.replace(&format!("]({link})"), "]");
        }
        let stated = numbers(&pages);
        for n in numbers(&plain) {
            if !stated.contains(&n) {
                stale.push(format!("{n} in: {}", &row[..row.len().min(60)]));
            }
        }
    }
    assert!(rows >= 6, "only {rows} rows");
    assert!(
        stale.is_empty(),
        "figures no linked page states:\n{}",
        stale.join("\n")
    );
}

#[test]
fn numbers_are_read_as_written() {
    assert_eq!(
        numbers("1,146 messages, 0.35 s, 4096 x 4096, 2.8-3.6x, end."),
        ["1,146", "0.35", "4096", "4096", "2.8", "3.6"]
    );
}

/// Topics outside the contract that the docs may name: ROS 2's own.
const ROS_TOPICS: &[&str] = &[
    "/rosout",
    "/parameter_events",
    "/clock",
    "/tf",
    "/tf_static",
];

/// The backticked words of `line` outside code blocks (the caller skips those).
fn spans(line: &str) -> Vec<&str> {
    line.split('`').skip(1).step_by(2).collect()
}

/// Every topic the docs quote is one of the contract's (`msgs/topics.json`) or ROS 2's
/// own: a path under a contract node's prefix (`planner/start`, `/g1/world/move`), and
/// each name in a parenthesised list after the word "topics" (`topics (map, goal_pose)`).
#[test]
fn every_topic_the_docs_name_is_in_the_contract() {
    let contract = rc_msgs::contract::Contract::get();
    let names: Vec<&str> = contract.topics.iter().map(|t| t.name.as_str()).collect();
    let prefixes: Vec<&str> = names
        .iter()
        .filter_map(|n| n.split_once('/'))
        .map(|p| p.0)
        .collect();
    let known = |tok: &str| {
        ROS_TOPICS.contains(&tok)
            || names.iter().any(|n| {
                let t = tok.trim_start_matches('/');
                t == *n || t.ends_with(&format!("/{n}"))
            })
    };
    let topic_like = |tok: &str| {
        !tok.is_empty()
            && tok.trim_start_matches('/').split('/').all(|s| {
                !s.is_empty()
                    && s.chars()
                        .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_')
            })
    };
    let mut unknown = Vec::new();
    let mut quoted = 0;
    for doc in documents() {
        let text = std::fs::read_to_string(Path::new(ROOT).join(&doc)).unwrap();
        let mut fenced = false;
        for (i, line) in text.lines().enumerate() {
            if line.trim_start().starts_with("```") {
                fenced = !fenced;
            }
            if fenced {
                continue;
            }
            let mut candidates: Vec<&str> = spans(line)
                .into_iter()
                .filter(|t| topic_like(t))
                .filter(|t| {
                    let segs: Vec<&str> = t.trim_start_matches('/').split('/').collect();
                    segs.len() >= 2 && segs[..segs.len() - 1].iter().any(|s| prefixes.contains(s))
                })
                .collect();
            for (k, _) in line.match_indices("topics (") {
                if line[..k].ends_with("over ") {
                    continue; // "over topics (`bench`)": a way of running, not a list
                }
                let list = &line[k + "topics (".len()..];
                let list = &list[..list.find(')').unwrap_or(list.len())];
                candidates.extend(spans(list).into_iter().filter(|t| topic_like(t)));
            }
            for tok in candidates {
                quoted += 1;
                if !known(tok) {
                    unknown.push(format!("{}:{}: `{tok}`", doc.display(), i + 1));
                }
            }
        }
    }
    assert!(quoted > 30, "only {quoted} topic names quoted");
    assert!(
        unknown.is_empty(),
        "topics the docs name that msgs/topics.json does not:\n{}",
        unknown.join("\n")
    );
}

/// The long options (`--name`) in `text`.
fn long_options(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let b = text.as_bytes();
    for (i, _) in text.match_indices("--") {
        let before = i.checked_sub(1).map(|j| b[j]);
        if before.is_some_and(|c| c.is_ascii_alphanumeric() || c == b'-') {
            continue;
        }
        let name: String = text[i + 2..]
            .chars()
            .take_while(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || *c == '-')
            .collect();
        if name.starts_with(|c: char| c.is_ascii_lowercase()) {
            out.push(format!("--{name}"));
        }
    }
    out
}

/// `--help` of `cmd` (and of each of its subcommands), stdout and stderr.
fn help_of(program: &Path, args: &[&str]) -> String {
    let out = std::process::Command::new(program)
        .args(args)
        .arg("--help")
        .output()
        .unwrap_or_else(|e| panic!("{}: {e}", program.display()));
    let mut text = String::from_utf8_lossy(&out.stdout).into_owned();
    text.push_str(&String::from_utf8_lossy(&out.stderr));
    if args.is_empty()
        && let Some(rest) = text.split("Commands:\n").nth(1)
    {
        let subs: Vec<String> = rest
            .lines()
            .take_while(|l| !l.trim().is_empty())
            .filter_map(|l| l.split_whitespace().next())
            .filter(|s| *s != "help")
            .map(String::from)
            .collect();
        for sub in subs {
            text.push_str(&help_of(program, &[&sub]));
        }
    }
    text
}

/// Every workspace binary's name (`cargo metadata`).
fn binaries() -> Vec<String> {
    let meta = rc_suite_tests::workspace_metadata();
    let mut bins = Vec::new();
    for package in meta["packages"].as_array().expect("packages") {
        for target in package["targets"].as_array().expect("targets") {
            if target["kind"]
                .as_array()
                .is_some_and(|k| k.iter().any(|k| k == "bin"))
            {
                bins.push(target["name"].as_str().expect("a name").to_string());
            }
        }
    }
    bins
}

/// Options of tools that are not ours, which the docs' commands use.
const OTHER_TOOLS: &[(&str, &[&str])] = &[
    (
        "cargo",
        &[
            "--release",
            "--workspace",
            "--bins",
            "--bin",
            "--example",
            "--test",
            "--bench",
            "--doc",
        ],
    ),
    (
        "git format-patch",
        &["--zero-commit", "--no-signature", "--no-numbered"],
    ),
    ("valgrind", &["--tool"]),
    ("colcon build", &["--cargo-args"]),
    ("cargo test", &["--lib", "--ignored", "--nocapture"]),
    ("cargo-ament-build", &["--features"]),
];

/// Every option the docs quote is one that some binary or script of ours prints in its
/// `--help`, or one of another tool's that the docs' commands use.
#[test]
fn every_option_the_docs_quote_is_in_a_help_text() {
    let mut helps = String::new();
    for bin in binaries() {
        helps.push_str(&help_of(&rc_suite_tests::bin(&bin), &[]));
    }
    for script in [
        "launch_scripts/suite.sh",
        "launch_scripts/keystore.sh",
        "launch_scripts/planner_bench.sh",
    ] {
        helps.push_str(&help_of(Path::new("bash"), &[&format!("{ROOT}/{script}")]));
    }
    let mut known = long_options(&helps);
    known.extend(
        OTHER_TOOLS
            .iter()
            .flat_map(|(_, o)| o.iter().map(|o| o.to_string())),
    );
    let mut unknown = Vec::new();
    for doc in documents() {
        let text = std::fs::read_to_string(Path::new(ROOT).join(&doc)).unwrap();
        for (i, line) in text.lines().enumerate() {
            for option in long_options(line) {
                if !known.contains(&option) {
                    unknown.push(format!("{}:{}: {option}", doc.display(), i + 1));
                }
            }
        }
    }
    assert!(
        unknown.is_empty(),
        "options no --help prints:\n{}",
        unknown.join("\n")
    );
}

/// The pages that list a command's options list all of them.
#[test]
fn the_option_lists_are_whole() {
    for (page, program, args) in [
        ("docs/evolver.md", rc_suite_tests::bin("evolver"), vec![]),
        (
            "launch_scripts/README.md",
            "bash".into(),
            vec![format!("{ROOT}/launch_scripts/suite.sh")],
        ),
    ] {
        let text = std::fs::read_to_string(format!("{ROOT}/{page}")).unwrap();
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let listed = long_options(&text);
        let missing: Vec<String> = long_options(&help_of(&program, &args))
            .into_iter()
            .filter(|o| o != "--help" && o != "--version" && !listed.contains(o))
            .collect();
        assert!(missing.is_empty(), "{page} lacks {missing:?}");
    }
}

#[test]
fn long_options_are_read_as_written() {
    assert_eq!(
        long_options("a --seed S, `--max-tournaments`, x--y, ---z, --Big, -- --eval"),
        ["--seed", "--max-tournaments", "--eval"]
    );
}

/// Nothing a build or an interpreter makes is tracked (`git ls-files`).
#[test]
fn no_generated_file_is_tracked() {
    let out = std::process::Command::new("git")
        .args(["ls-files"])
        .current_dir(ROOT)
        .output()
        .expect("git runs");
    let files = String::from_utf8_lossy(&out.stdout);
    assert!(
        files.lines().count() > 100,
        "git ls-files listed too little"
    );
    let generated: Vec<&str> = files
        .lines()
        .filter(|f| {
            f.contains("__pycache__/")
                || f.ends_with(".pyc")
                || f.starts_with("target/")
                || f.ends_with(".tmp")
        })
        .collect();
    assert!(
        generated.is_empty(),
        "generated files tracked: {generated:?}"
    );
}

/// The docs and the code's comments speak to readers of this repository: they point to
/// pages, records and tests, never to the issues, the brief or the design notes that
/// only the project's developers see.
#[test]
fn nothing_points_at_what_readers_cannot_see() {
    let mut files = documents();
    for dir in ["msgs", "nodes", "tests"] {
        files.extend(files_under(&[dir], "rs"));
    }
    let mut bad = Vec::new();
    // This file names what it looks for.
    files.retain(|f| !f.ends_with("tests/suite/docs.rs"));
    for file in &files {
        let text = std::fs::read_to_string(Path::new(ROOT).join(file)).unwrap();
        for (i, line) in text.lines().enumerate() {
            let lower = line.to_lowercase();
            let issue = lower
                .match_indices("issue ")
                .any(|(k, _)| lower[k + 6..].starts_with(|c: char| c.is_ascii_digit()));
            if issue || line.contains("DESIGN") || lower.contains("the brief") {
                bad.push(format!("{}:{}: {}", file.display(), i + 1, line.trim()));
            }
        }
    }
    assert!(
        bad.is_empty(),
        "pointers readers cannot follow:\n{}",
        bad.join("\n")
    );
}

/// The bag page links every message the suite defines, so a new one cannot go unexplained.
#[test]
fn the_bag_page_explains_every_message() {
    let page = std::fs::read_to_string(format!("{ROOT}/docs/inspect-a-bag.md")).unwrap();
    let mut missing = Vec::new();
    for e in std::fs::read_dir(format!("{ROOT}/msgs/rc_msgs/msg")).unwrap() {
        let name = e.unwrap().file_name().to_string_lossy().into_owned();
        if !page.contains(&format!("(../msgs/rc_msgs/msg/{name})")) {
            missing.push(name);
        }
    }
    assert!(
        missing.is_empty(),
        "docs/inspect-a-bag.md does not link {missing:?}"
    );
}

/// Every Rust path the docs quote (`rc_shunting::LogField::resettle`, `rc_ros::throttle`)
/// names public items of that crate: each segment after the crate is declared `pub` (or
/// is an enum's variant) in the crate's sources (a private module is not).
#[test]
fn every_rust_path_the_docs_quote_is_public() {
    let meta = rc_suite_tests::workspace_metadata();
    let mut src = std::collections::BTreeMap::new();
    for package in meta["packages"].as_array().expect("packages") {
        let dir = std::path::Path::new(package["manifest_path"].as_str().expect("a path"))
            .parent()
            .expect("a folder")
            .join("src");
        let mut text = String::new();
        let mut stack = vec![dir];
        while let Some(d) = stack.pop() {
            for entry in std::fs::read_dir(&d).into_iter().flatten().flatten() {
                let p = entry.path();
                if p.is_dir() {
                    stack.push(p);
                } else if p.extension().is_some_and(|e| e == "rs") {
                    text += &std::fs::read_to_string(&p).expect("a source file");
                    text += "\n";
                }
            }
        }
        let name = package["name"].as_str().expect("a name").replace('-', "_");
        src.insert(name, text);
    }
    let declared = |text: &str, seg: &str| {
        text.lines().any(|l| {
            let t = l.trim_start();
            let words: Vec<&str> = t
                .split(|c: char| !c.is_alphanumeric() && c != '_')
                .collect();
            (t.starts_with("pub ")
                && [
                    "mod", "struct", "enum", "fn", "trait", "type", "const", "static",
                ]
                .iter()
                .any(|k| {
                    t.match_indices(&format!(" {k} {seg}")).any(|(i, m)| {
                        !t[i + m.len()..].starts_with(|c: char| c.is_alphanumeric() || c == '_')
                    })
                }))
                || (words.first() == Some(&seg)
                    && l.starts_with("    ")
                    && !l.starts_with("        ")
                    && t[seg.len()..].starts_with([',', ' ', '(', '{']))
        })
    };
    let (mut bad, mut checked) = (Vec::new(), 0);
    for page in rc_suite_tests::documents() {
        let text = std::fs::read_to_string(format!("{ROOT}/{}", page.display())).unwrap();
        for (n, line) in text.lines().enumerate() {
            for span in line.split('`').skip(1).step_by(2) {
                let path = span.trim_end_matches("()");
                let mut segs = path.split("::");
                let Some(krate) = segs.next() else { continue };
                let Some(code) = src.get(krate) else { continue };
                // DDS type names (`rc_msgs::msg::dds_::AnimatState_`) are not Rust paths.
                if path.contains("::dds_::")
                    || path.contains(|c: char| !c.is_alphanumeric() && c != '_' && c != ':')
                {
                    continue;
                }
                checked += 1;
                for seg in segs {
                    if !declared(code, seg) {
                        bad.push(format!("{}:{}: {path} ({seg})", page.display(), n + 1));
                        break;
                    }
                }
            }
        }
    }
    assert!(checked > 20, "found only {checked} Rust paths in the docs");
    assert!(
        bad.is_empty(),
        "Rust paths in the docs that name no public item: {bad:?}"
    );
}
