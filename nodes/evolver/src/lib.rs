//! The evolutionary side of the RC task, in process and at full speed.
//!
//! - [`anatomy`]: the population of one run over time, and single-entry changes of a
//!   table (what keeps a run locked).
//! - [`config`]: every model and GA setting in one serialisable tree (the `params` of a
//!   run's JSON), with the defaults `docs/model.md` gives.
//! - [`runner`]: runs one animat through one instance: world rules, decision table,
//!   shunting landscape (cached by world content and iota), gradient ascent.
//! - [`ga`]: the steady-state GA: initial population, 3-animat tournaments, breeding.
//! - [`stats`]: 250-tournament windows, the 80% criterion, and the Table-1 summary.
//! - [`evolution`]: one seeded run from start to stop.
//! - [`plan`]: a tournament's episodes and how their outcomes, in any order, make its
//!   result.
//! - [`streams`]: the seeded random streams, one per purpose.
//! - [`study`]: the configurations of the study of the open choices.
//! - [`table1`]: the paper's Table 1 and ours beside it, as Markdown and CSV.
//! - [`strategy`]: which strategy a champion plays (footnote 1's "correct" or "brute
//!   force").
//! - [`remote`]: episodes as messages, for the evolver node that plays them over topics.
//! - [`farm`]: episodes farmed out to many worker groups: deadlines, re-sends, which
//!   groups are alive.
//! - [`rounds`]: a tournament's episodes as that work, and the next one's played ahead.
//!
//! ```
//! use rc_evolver::config::Config;
//! use rc_evolver::evolution::evolve;
//!
//! // Twenty tournaments of the paper's GA from seed 3, twice: same seed, same run.
//! let config = Config::default();
//! let a = evolve(3, &config, 20, &mut |_| {})?;
//! let b = evolve(3, &config, 20, &mut |_| {})?;
//! assert_eq!(a.tournaments, 20);
//! assert_eq!(serde_json::to_string(&a)?, serde_json::to_string(&b)?);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

#![warn(missing_docs)]

pub mod anatomy;
pub mod config;
pub mod evolution;
pub mod farm;
pub mod ga;
pub mod plan;
pub mod remote;
pub mod rounds;
pub mod runner;
pub mod stats;
pub mod strategy;
pub mod streams;
pub mod study;
pub mod table1;
