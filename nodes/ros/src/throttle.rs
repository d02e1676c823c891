//! Throttled warnings: one line per reason and topic per interval, with a count.
//!
//! Every refused message is worth a warning, but a flood of them (a foreign participant
//! sending garbage at 10,000 samples a second) must not fill the terminal, the disk or
//! the transient-local `/rosout`. As ROS 2's `RCLCPP_WARN_THROTTLE`, a key (a reason and a
//! topic) logs at most once per interval; unlike it, what was held back is counted and
//! said when the interval ends, so a flood shows in the log as its size.
//!
//! Pure: the caller passes the time, so the behaviour is exact in tests.

use std::collections::BTreeMap;
use std::time::{Duration, Instant};

/// How long a key stays quiet after it logged: the nodes' interval.
pub const WARN_INTERVAL: Duration = Duration::from_secs(5);

/// The open intervals, by key.
#[derive(Debug)]
pub struct Throttle {
    interval: Duration,
    open: BTreeMap<String, Window>,
}

#[derive(Debug)]
struct Window {
    since: Instant,
    held: u64,
    last: String,
}

impl Throttle {
    /// One line per key per `interval`.
    pub fn new(interval: Duration) -> Throttle {
        Throttle {
            interval,
            open: BTreeMap::new(),
        }
    }

    /// What to log now of `detail` under `key` at `now`: `key: detail` when the key is
    /// quiet (and the key's interval starts), nothing while the interval runs (the line
    /// is counted). Call [`Self::due`] first, so that an interval that ran out is closed.
    pub fn admit(&mut self, key: &str, detail: &str, now: Instant) -> Option<String> {
        match self.open.get_mut(key) {
            Some(w) => {
                w.held += 1;
                w.last = detail.to_string();
                None
            }
            None => {
                self.open.insert(
                    key.to_string(),
                    Window {
                        since: now,
                        held: 0,
                        last: String::new(),
                    },
                );
                Some(format!("{key}: {detail}"))
            }
        }
    }

    /// The summaries of the intervals that have run out by `now` (all of them when `now`
    /// is `None`, as at exit), in key order. An interval that held lines back says how
    /// many and the last one, and a new interval starts, so that a steady flood logs one
    /// line per interval; one that held nothing closes silently.
    pub fn due(&mut self, now: Option<Instant>) -> Vec<String> {
        let mut lines = Vec::new();
        let interval = self.interval;
        self.open.retain(|key, w| {
            let end = w.since + interval;
            if now.is_some_and(|t| t < end) {
                return true;
            }
            if w.held == 0 {
                return false;
            }
            // Every held line came within the interval: a line after its end is
            // admitted only after this call closed it.
            lines.push(format!(
                "{key}: {} more within {:.1} s, the last: {}",
                w.held,
                interval.as_secs_f64(),
                w.last
            ));
            w.held = 0;
            if let Some(t) = now {
                w.since = t;
            }
            now.is_some()
        });
        lines
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(t0: Instant, ms: u64) -> Instant {
        t0 + Duration::from_millis(ms)
    }

    #[test]
    fn a_flood_logs_once_per_interval_with_its_count() {
        let t0 = Instant::now();
        let mut t = Throttle::new(Duration::from_secs(5));
        let mut log = Vec::new();
        // 10,000 a second for 12 s on one key, and one line on another.
        for i in 0..120_000u64 {
            let now = at(t0, i / 10);
            log.extend(t.due(Some(now)));
            log.extend(t.admit("invalid on /a", &format!("bad {i}"), now));
            if i == 60_000 {
                log.extend(t.admit("undecodable on /b", "short", now));
            }
        }
        log.extend(t.due(None));
        assert_eq!(
            log,
            [
                "invalid on /a: bad 0",
                "invalid on /a: 49999 more within 5.0 s, the last: bad 49999",
                "undecodable on /b: short",
                "invalid on /a: 50000 more within 5.0 s, the last: bad 99999",
                "invalid on /a: 20000 more within 5.0 s, the last: bad 119999",
            ]
        );
    }

    #[test]
    fn a_quiet_key_logs_each_line_and_closes_silently() {
        let t0 = Instant::now();
        let mut t = Throttle::new(Duration::from_secs(5));
        assert_eq!(t.admit("k", "one", t0).as_deref(), Some("k: one"));
        assert!(t.due(Some(at(t0, 4_999))).is_empty());
        // The interval ran out with nothing held: nothing to say, and the key is quiet.
        assert!(t.due(Some(at(t0, 5_000))).is_empty());
        assert_eq!(
            t.admit("k", "two", at(t0, 6_000)).as_deref(),
            Some("k: two")
        );
        assert_eq!(t.admit("k", "three", at(t0, 6_001)), None);
        assert_eq!(
            t.due(Some(at(t0, 11_000))),
            ["k: 1 more within 5.0 s, the last: three"]
        );
        // A new interval started at 11 s; it holds nothing yet.
        assert!(t.due(None).is_empty());
        assert_eq!(
            t.admit("k", "four", at(t0, 11_500)).as_deref(),
            Some("k: four")
        );
    }
}
