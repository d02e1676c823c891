//! The study of the open choices (`docs/results.md`) quotes each row's counts from the
//! tables that `evolver replicate` wrote (`results/choices/<name>/table1.md`, and
//! `seeds-101/` for the candidates): they must agree, so that a re-run that changes a table cannot leave
//! the docs behind; the front page's Table 1 is the replication's.

use rc_evolver::study::CHOICES;

const README: &str = include_str!("../../../README.md");
const RESULTS: &str = include_str!("../../../docs/results.md");
const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");

/// "N of 15" for map `map` in a table1.md (`runs reaching 80%`).
fn reached(table: &str, map: u32) -> String {
    let prefix = format!("| {map} | ");
    let line = table
        .lines()
        .find(|l| l.starts_with(&prefix))
        .unwrap_or_else(|| panic!("no row for map {map}"));
    line.split(" | ").nth(1).unwrap().to_string()
}

/// The strategy split of a strategies.md, in the study table's words, sorted: "correct 7",
/// "none 2", "other 6".
fn split(strategies: &str) -> Vec<String> {
    let line = strategies
        .lines()
        .find_map(|l| l.strip_prefix("Split over the runs: "))
        .expect("a split line");
    let mut parts: Vec<String> = line
        .split(" (of ")
        .next()
        .unwrap()
        .split(", ")
        .map(|p| p.replace("no champion", "none"))
        .collect();
    parts.sort();
    parts
}

/// A study table cell's split, sorted.
fn quoted_split(cell: &str) -> Vec<String> {
    let mut parts: Vec<String> = cell.split(", ").map(str::to_string).collect();
    parts.sort();
    parts
}

fn read(path: &str) -> String {
    std::fs::read_to_string(format!("{ROOT}/{path}")).unwrap_or_else(|e| panic!("{path}: {e}"))
}

#[test]
fn every_study_row_quotes_its_tables_counts() {
    let mut rows = 0;
    for line in RESULTS
        .lines()
        .filter(|l| l.contains("--out results/choices/"))
    {
        let name = line
            .split("--out results/choices/")
            .nth(1)
            .unwrap()
            .split('`')
            .next()
            .unwrap();
        let cells: Vec<&str> = line.split(" | ").collect();
        let (map1, maps23) = (cells[2], cells[3]);
        let table = read(&format!("results/choices/{name}/table1.md"));
        assert_eq!(
            quoted_split(cells[5]),
            split(&read(&format!("results/choices/{name}/strategies.md"))),
            "{name}: strategies"
        );
        assert!(
            map1.starts_with(&reached(&table, 1)),
            "{name}: map 1 {map1} vs {}",
            reached(&table, 1)
        );
        let (m2, m3) = (reached(&table, 2), reached(&table, 3));
        let quoted = if m2 == m3 {
            m3.clone()
        } else {
            format!("{} / {m3}", m2.trim_end_matches(" of 15"))
        };
        assert!(
            maps23.trim_start_matches("**").starts_with(&quoted),
            "{name}: maps 2 and 3 {maps23} vs {quoted}"
        );
        if let Some(fresh) = maps23.split("seeds 101-115: ").nth(1) {
            let t = read(&format!("results/choices/{name}/seeds-101/table1.md"));
            assert!(
                fresh.starts_with(&reached(&t, 3)),
                "{name}: seeds 101-115 {fresh} vs {}",
                reached(&t, 3)
            );
        }
        rows += 1;
    }
    assert!(rows >= 18, "only {rows} study rows found");
    // The defaults' row quotes the main replication and its fresh seed set.
    let defaults = RESULTS
        .lines()
        .find(|l| l.contains(" | `evolver replicate` | "))
        .expect("the defaults' row");
    let cells: Vec<&str> = defaults.split(" | ").collect();
    let main = read("results/table1.md");
    let fresh = read("results/seeds-101/table1.md");
    let want = format!(
        "{}; seeds 101-115: {}",
        reached(&main, 3),
        reached(&fresh, 3)
    );
    assert!(
        cells[3].trim_start_matches("**").starts_with(&want),
        "defaults: {} vs {want}",
        cells[3]
    );
    assert_eq!(
        quoted_split(cells[5]),
        split(&read("results/strategies.md")),
        "defaults: strategies"
    );
}

/// The numbers of a Markdown table row after its first cell, as numbers ("15 of 15" is
/// 15, "3,100.0" is 3100).
fn numbers(row: &str) -> Vec<f64> {
    row.split('|')
        .skip(2)
        .filter(|c| !c.trim().is_empty())
        .map(|c| {
            let c = c.trim().split(" of ").next().unwrap().replace(',', "");
            c.parse()
                .unwrap_or_else(|e| panic!("{c:?} in {row:?} is not a number: {e}"))
        })
        .collect()
}

#[test]
fn the_readme_table_1_is_the_replications() {
    let table = read("results/table1.md");
    for map in 1..=3 {
        let quoted = README
            .lines()
            .find(|l| l.starts_with(&format!("| {map} (")))
            .unwrap_or_else(|| panic!("no Table 1 row for map {map} in the README"));
        let made = table
            .lines()
            .find(|l| l.starts_with(&format!("| {map} | ")))
            .unwrap();
        assert_eq!(numbers(quoted), numbers(made), "map {map}");
    }
}

#[test]
fn the_study_rows_are_the_choices_in_order() {
    let quoted: Vec<&str> = RESULTS
        .lines()
        .filter_map(|l| l.split(" | `evolver replicate ").nth(1))
        .filter(|c| c.contains("--out results/choices/"))
        .map(|c| c.split('`').next().unwrap())
        .collect();
    let made: Vec<String> = CHOICES
        .iter()
        .map(|c| format!("{} --out results/choices/{}", c.options.join(" "), c.name))
        .collect();
    assert_eq!(quoted, made);
    // The candidates, and only they, quote a fresh seed set.
    for c in CHOICES {
        let line = RESULTS
            .lines()
            .find(|l| l.contains(&format!("--out results/choices/{}`", c.name)))
            .unwrap();
        assert_eq!(
            line.contains("seeds 101-115: "),
            c.candidate,
            "{}: fresh seeds",
            c.name
        );
    }
}
