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

/// The node crates' READMEs, their binaries and their names in the contract.
const CRATES: &[(&str, &str, Option<&str>)] = &[
    ("world", "world_node", Some("world")),
    ("decision", "decision_node", Some("decision")),
    ("planner", "planner_node", Some("planner")),
    ("evolver", "evolver_node", Some("evolver")),
    ("recorder", "recorder_node", None),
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

#[test]
fn each_node_crate_readme_has_its_parameters_and_topics() {
    let contract = rc_msgs::contract::Contract::get();
    for &(dir, binary, node) in CRATES {
        let path = format!("{ROOT}/nodes/{dir}/README.md");
        let readme = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
        let out = std::process::Command::new(rc_suite_tests::bin(binary))
            .arg("--print-parameters")
            .output()
            .unwrap_or_else(|e| panic!("{binary}: {e}"));
        assert!(out.status.success(), "{binary} --print-parameters failed");
        let printed = String::from_utf8(out.stdout).unwrap();
        assert_eq!(
            block(&readme, "## Parameters", "yaml"),
            printed.lines().collect::<Vec<_>>(),
            "{path}: the parameter block is not {binary}'s"
        );
        let rows: Vec<&str> = readme
            .lines()
            .skip_while(|l| *l != "## Topics")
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
        assert_eq!(rows, want, "{path}: the topics are not the contract's");
        assert_eq!(node.is_some(), !want.is_empty(), "{dir}");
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
