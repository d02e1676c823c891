//! Windows of tournaments, the 80% criterion, and the Table-1 summary over runs.

use serde::{Deserialize, Serialize};

/// Solve counts over one window of tournaments (3 evaluations per tournament and map).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Window {
    /// Tournaments done when the window closed.
    pub tournaments: u64,
    /// Evaluations that solved map 1, 2, 3.
    pub solved: [u32; 3],
    /// Evaluations that solved all three maps.
    pub solved_all: u32,
}

/// Table 1's statistics for one map over several runs: tournaments to reach 80%.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MapSummary {
    /// Runs that reached 80% on this map.
    pub reached: usize,
    /// Runs that never did (excluded from the statistics).
    pub never: usize,
    /// Mean tournaments over the runs that reached 80%.
    pub mean: Option<f64>,
    /// The middle run (the mean of the two middle ones for an even count): with a heavy
    /// tail, closer to a typical run than the mean. Absent from results made before it.
    #[serde(default)]
    pub median: Option<f64>,
    /// The fastest run's tournaments.
    pub best: Option<u64>,
    /// The slowest run's tournaments.
    pub worst: Option<u64>,
    /// Sample standard deviation (n - 1); `None` for fewer than two runs.
    pub stdev: Option<f64>,
}

impl MapSummary {
    /// The statistics of one map's tournaments-to-80% per run (`None`: never).
    pub fn of(values: &[Option<u64>]) -> MapSummary {
        let mut xs: Vec<u64> = values.iter().flatten().copied().collect();
        xs.sort_unstable();
        let n = xs.len();
        let median = (n > 0).then(|| (xs[(n - 1) / 2] + xs[n / 2]) as f64 / 2.0);
        let mean = (n > 0).then(|| xs.iter().sum::<u64>() as f64 / n as f64);
        let stdev = mean.filter(|_| n > 1).map(|m| {
            let ss: f64 = xs.iter().map(|&x| (x as f64 - m).powi(2)).sum();
            (ss / (n - 1) as f64).sqrt()
        });
        MapSummary {
            reached: n,
            never: values.len() - n,
            mean,
            median,
            best: xs.first().copied(),
            worst: xs.last().copied(),
            stdev,
        }
    }
}

/// Table 1 for a set of runs, map by map.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Summary {
    /// Runs summarised.
    pub runs: usize,
    /// Maps 1, 2, 3.
    pub maps: [MapSummary; 3],
}

impl Summary {
    /// The table of runs' tournaments-to-80%, `[run][map]`.
    pub fn of(reached: &[[Option<u64>; 3]]) -> Summary {
        let per_map = |m: usize| MapSummary::of(&reached.iter().map(|r| r[m]).collect::<Vec<_>>());
        Summary {
            runs: reached.len(),
            maps: [per_map(0), per_map(1), per_map(2)],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn summary_matches_a_hand_computation() {
        let s = MapSummary::of(&[Some(4000), Some(8000), None, Some(6000)]);
        assert_eq!(s.reached, 3);
        assert_eq!(s.never, 1);
        assert_eq!(s.mean, Some(6000.0));
        assert_eq!(s.median, Some(6000.0));
        assert_eq!((s.best, s.worst), (Some(4000), Some(8000)));
        let even = MapSummary::of(&[Some(9000), Some(1000), Some(4000), Some(5000)]);
        assert_eq!((even.mean, even.median), (Some(4750.0), Some(4500.0)));
        assert_eq!(s.stdev, Some(2000.0));
        let one = MapSummary::of(&[Some(5)]);
        assert_eq!(
            (one.mean, one.median, one.stdev),
            (Some(5.0), Some(5.0), None)
        );
        let none = MapSummary::of(&[None, None]);
        assert_eq!(
            (none.reached, none.never, none.mean, none.median),
            (0, 2, None, None)
        );
    }
}
