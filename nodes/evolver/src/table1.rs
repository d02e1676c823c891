//! Table 1 of the paper, and ours beside it, as Markdown and CSV.

use std::fmt::Write;

use crate::config::Config;
use crate::evolution::RunResult;
use crate::stats::{MapSummary, Summary};

/// One map's row of the paper's Table 1 (15 runs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PaperRow {
    /// Mean tournaments to reach 80%.
    pub mean: f64,
    /// The fastest run's tournaments.
    pub best: u64,
    /// The slowest run's tournaments.
    pub worst: u64,
    /// Their standard deviation.
    pub stdev: f64,
}

/// The paper's Table 1. The source text garbles map 3's row ("99083.3 13000 437750
/// 1203.4 139542.4 139544.4"); read as mean 99,083.3, best 13,000, worst 437,750 and
/// stdev 139,544.4, the one value that differs from map 2's.
pub const PAPER: [PaperRow; 3] = [
    PaperRow {
        mean: 5700.0,
        best: 4000,
        worst: 8250,
        stdev: 1203.4,
    },
    PaperRow {
        mean: 99084.6,
        best: 13000,
        worst: 437750,
        stdev: 139542.4,
    },
    PaperRow {
        mean: 99083.3,
        best: 13000,
        worst: 437750,
        stdev: 139544.4,
    },
];

/// Runs in the paper's Table 1.
pub const PAPER_RUNS: usize = 15;

fn opt_u(v: Option<u64>) -> String {
    v.map_or("-".into(), |v| v.to_string())
}

fn opt_f(v: Option<f64>) -> String {
    v.map_or("-".into(), |v| format!("{v:.1}"))
}

/// The table as CSV: one row per map and source (`ours`, `paper`).
pub fn csv(summary: &Summary) -> String {
    let mut out = String::from("map,source,runs,reached,never,mean,best,worst,stdev,median\n");
    for (m, (ours, paper)) in summary.maps.iter().zip(PAPER).enumerate() {
        let MapSummary {
            reached,
            never,
            mean,
            median,
            best,
            worst,
            stdev,
        } = ours;
        let f = |v: Option<f64>| v.map_or(String::new(), |v| format!("{v:.1}"));
        let u = |v: Option<u64>| v.map_or(String::new(), |v| v.to_string());
        let _ = writeln!(
            out,
            "{},ours,{},{reached},{never},{},{},{},{},{}",
            m + 1,
            summary.runs,
            f(*mean),
            u(*best),
            u(*worst),
            f(*stdev),
            f(*median)
        );
        let _ = writeln!(
            out,
            "{},paper,{PAPER_RUNS},{PAPER_RUNS},0,{:.1},{},{},{:.1},",
            m + 1,
            paper.mean,
            paper.best,
            paper.worst,
            paper.stdev
        );
    }
    out
}

/// What produced a table, for its header.
pub struct Provenance<'a> {
    /// The command line that made the table.
    pub command: &'a str,
    /// Wall-clock seconds it took.
    pub seconds: f64,
    /// Threads the runs shared.
    pub threads: usize,
    /// The tournament limit of each run.
    pub cap: u64,
}

/// The table as Markdown, with the per-run figures, the seeds and the configuration.
pub fn markdown(
    runs: &[RunResult],
    summary: &Summary,
    config: &Config,
    made: &Provenance<'_>,
) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "# Table 1: tournaments until a map is solved by 80% of a window\n"
    );
    let _ = writeln!(
        out,
        "Made by `{}` in {:.0} s on {} thread{}. A map counts as learnt at the end of the first \
         window of 250 tournaments in which at least 600 of its 750 evaluations solved it. Runs \
         that never got there are counted under *never* and left out of mean, median, best, \
         worst and the (sample) standard deviation. The paper gives no median.\n",
        made.command,
        made.seconds,
        made.threads,
        if made.threads == 1 { "" } else { "s" }
    );
    let _ = writeln!(
        out,
        "| map | runs reaching 80% | mean | median | best | worst | stdev | paper: mean | best | worst | stdev |"
    );
    let _ = writeln!(out, "|---|---|---|---|---|---|---|---|---|---|---|");
    for (m, (ours, paper)) in summary.maps.iter().zip(PAPER).enumerate() {
        let _ = writeln!(
            out,
            "| {} | {} of {} | {} | {} | {} | {} | {} | {:.1} | {} | {} | {:.1} |",
            m + 1,
            ours.reached,
            summary.runs,
            opt_f(ours.mean),
            opt_f(ours.median),
            opt_u(ours.best),
            opt_u(ours.worst),
            opt_f(ours.stdev),
            paper.mean,
            paper.best,
            paper.worst,
            paper.stdev
        );
    }
    let _ = writeln!(
        out,
        "\nThe paper's runs all reached 80% on every map ({PAPER_RUNS} of {PAPER_RUNS}); its row for \
         map 3 is garbled in the source text and read as documented in `table1.rs`.\n"
    );
    let _ = writeln!(out, "## Runs\n");
    let _ = writeln!(
        out,
        "| seed | map 1 | map 2 | map 3 | tournaments run | stopped by |"
    );
    let _ = writeln!(out, "|---|---|---|---|---|---|");
    for r in runs {
        let _ = writeln!(
            out,
            "| {} | {} | {} | {} | {} | {:?} |",
            r.seed,
            opt_u(r.reached_80[0]),
            opt_u(r.reached_80[1]),
            opt_u(r.reached_80[2]),
            r.tournaments,
            r.stopped
        );
    }
    let _ = writeln!(
        out,
        "\n(\"-\": not reached within {} tournaments.)\n",
        made.cap
    );
    let _ = writeln!(out, "## Configuration\n");
    let _ = writeln!(
        out,
        "Every run used this configuration (the `params` of each run's JSON):\n"
    );
    let _ = writeln!(out, "```json");
    let _ = writeln!(
        out,
        "{}",
        serde_json::to_string_pretty(config).expect("a config serialises")
    );
    let _ = writeln!(out, "```");
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_has_ours_and_the_papers_rows() {
        let s = Summary::of(&[[Some(3000), Some(9000), None], [Some(4000), None, None]]);
        assert_eq!(
            csv(&s),
            "map,source,runs,reached,never,mean,best,worst,stdev,median\n\
             1,ours,2,2,0,3500.0,3000,4000,707.1,3500.0\n\
             1,paper,15,15,0,5700.0,4000,8250,1203.4,\n\
             2,ours,2,1,1,9000.0,9000,9000,,9000.0\n\
             2,paper,15,15,0,99084.6,13000,437750,139542.4,\n\
             3,ours,2,0,2,,,,,\n\
             3,paper,15,15,0,99083.3,13000,437750,139544.4,\n"
        );
    }
}
