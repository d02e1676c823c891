//! Every setting of a run, in one tree. Its JSON form is the `params` of a run's output
//! and the `--config` file the evolver reads; defaults live here and nowhere else.

use rc_decision::NetworkShape;
use rc_msgs::parameters::{Described, leaves, nested, under};
use rc_shunting::{ParamError, PlannerKind, ShuntingParams};
use rc_world::{EpisodeRules, MapConfig, MapError};
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// Which maps an animat is evaluated on in a tournament.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Evaluation {
    /// All three maps, every time (the paper: "for each task the animats solved out of
    /// the three they received a score of 100"). Default.
    AllMaps,
    /// In curriculum order, stopping at the first failure.
    UntilFailure,
}

/// Which of the three maps a tournament plays.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Curriculum {
    /// All three from the first tournament (the paper: "we exposed the animats to three
    /// trials of increasing difficulty"). Default.
    AllAtOnce,
    /// Map 1 alone until it has been learnt (its first window at the threshold), then
    /// all three.
    Staged,
}

/// Who is replaced when the lowest fitness of a tournament is shared.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Ties {
    /// One of the tied worst, at random (with all three tied, any of them). Default.
    Random,
    /// As `Random`, except that with all three tied there is no worst and nobody is
    /// replaced.
    SpareAllTied,
}

/// The steady-state GA's settings (paper, Sect. 2.2 and 3).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GaParams {
    /// Animats in the population.
    pub population: usize,
    /// Initial weights are uniform in `[-init_range, init_range]`.
    pub init_range: f64,
    /// Probability that a chromosome is copied whole from one parent (else crossover).
    pub p_whole: f64,
    /// Per-weight probability of a mutation.
    pub p_mutation: f64,
    /// Standard deviation of the N(0, sigma) mutation.
    pub mutation_sigma: f64,
    /// Mutated weights are clamped to `[-weight_bound, weight_bound]`.
    pub weight_bound: f64,
    /// Reward per solved map.
    pub fitness_per_map: u32,
    /// Which maps an animat plays in a tournament.
    pub evaluation: Evaluation,
    /// Which maps tournaments play as the run goes.
    pub curriculum: Curriculum,
    /// Who is replaced when the lowest fitness is shared.
    pub ties: Ties,
    /// Tournaments per statistics window.
    pub window: u64,
    /// A map counts as learnt when at least this many of a window's evaluations solve it
    /// (600 of 750: the paper's 80%); the run stops when this many solved all maps.
    pub solved_threshold: u32,
}

impl Default for GaParams {
    fn default() -> Self {
        GaParams {
            population: 250,
            init_range: 1.0,
            p_whole: 0.95,
            p_mutation: 0.001,
            mutation_sigma: 0.4,
            weight_bound: 1.0,
            fitness_per_map: 100,
            evaluation: Evaluation::AllMaps,
            curriculum: Curriculum::AllAtOnce,
            ties: Ties::Random,
            window: 250,
            solved_threshold: 600,
        }
    }
}

impl Described for GaParams {
    fn descriptions() -> Vec<(String, &'static str)> {
        leaves(&[
            ("population", "Animats in the population."),
            (
                "init_range",
                "Initial weights are uniform in [-init_range, init_range].",
            ),
            (
                "p_whole",
                "Probability that a child copies a chromosome whole from one parent.",
            ),
            ("p_mutation", "Per-weight probability of a mutation."),
            (
                "mutation_sigma",
                "Standard deviation of a mutation, N(0, sigma).",
            ),
            (
                "weight_bound",
                "Mutated weights are clamped to [-weight_bound, weight_bound].",
            ),
            ("fitness_per_map", "Fitness per map solved."),
            (
                "evaluation",
                "all_maps: every map every time; until_failure: in order, up to the first failure.",
            ),
            (
                "curriculum",
                "all_at_once: the three maps from the start; staged: map 1 alone until learnt.",
            ),
            (
                "ties",
                "Who is replaced when the worst fitness is shared: random, or spare_all_tied.",
            ),
            ("window", "Tournaments per statistics window."),
            (
                "solved_threshold",
                "Evaluations of a window that must solve a map for it to count as learnt.",
            ),
        ])
        .collect()
    }
}

impl Described for Config {
    fn descriptions() -> Vec<(String, &'static str)> {
        nested::<MapConfig>("map")
            .chain(nested::<EpisodeRules>("episode"))
            .chain(leaves(&[(
                "planner",
                "The planner the animat steers by: shunting or wavefront.",
            )]))
            .chain(under("shunting", ShuntingParams::DESCRIPTIONS))
            .chain(nested::<NetworkShape>("network"))
            .chain(nested::<GaParams>("ga"))
            .collect()
    }
}

/// Animats per tournament (the paper's 3; the worst is replaced by a child of the others).
pub const TOURNAMENT: usize = 3;

/// Everything an evolution is run with besides its seed: the `config.*` parameters, and
/// the `params` of a result's JSON.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields, default)]
pub struct Config {
    /// The maps' size and layout.
    pub map: MapConfig,
    /// The episode rules.
    pub episode: EpisodeRules,
    /// The planner the animat steers by (the paper's shunting field by default).
    pub planner: PlannerKind,
    /// The planner's settings.
    pub shunting: ShuntingParams,
    /// The decision network's size.
    pub network: NetworkShape,
    /// The GA's settings.
    pub ga: GaParams,
}

/// A configuration refused, with the setting and why.
#[derive(Debug, Error)]
pub enum ConfigError {
    // Not `#[from]`: that would also make the inner error the source, and a report
    // would print its message twice.
    /// The map settings are refused.
    #[error("map: {0}")]
    Map(MapError),
    /// The planner's settings are refused.
    #[error("shunting: {0}")]
    Shunting(ParamError),
    /// A GA setting out of its range.
    #[error("ga.{name} = {value} is invalid: {why}")]
    Ga {
        /// The setting under `ga.`.
        name: &'static str,
        /// Its value, as given.
        value: String,
        /// The range it must lie in.
        why: &'static str,
    },
    /// A network without hidden neurons.
    #[error("network.hidden must be at least 1")]
    NoHidden,
}

impl From<MapError> for ConfigError {
    fn from(e: MapError) -> Self {
        ConfigError::Map(e)
    }
}

impl From<ParamError> for ConfigError {
    fn from(e: ParamError) -> Self {
        ConfigError::Shunting(e)
    }
}

impl Config {
    /// Refuses a configuration no run can use, naming the setting.
    pub fn validate(&self) -> Result<(), ConfigError> {
        self.map.validate()?;
        self.shunting.validate()?;
        if self.network.hidden == 0 {
            return Err(ConfigError::NoHidden);
        }
        let g = &self.ga;
        let bad = |name, value: String, why| Err(ConfigError::Ga { name, value, why });
        let prob = |p: f64| (0.0..=1.0).contains(&p);
        if g.population < TOURNAMENT {
            return bad("population", g.population.to_string(), "must be at least 3");
        }
        if !(g.init_range.is_finite() && g.init_range >= 0.0) {
            return bad(
                "init_range",
                g.init_range.to_string(),
                "must be finite and >= 0",
            );
        }
        if !prob(g.p_whole) {
            return bad("p_whole", g.p_whole.to_string(), "must be a probability");
        }
        if !prob(g.p_mutation) {
            return bad(
                "p_mutation",
                g.p_mutation.to_string(),
                "must be a probability",
            );
        }
        if !(g.mutation_sigma.is_finite() && g.mutation_sigma >= 0.0) {
            return bad(
                "mutation_sigma",
                g.mutation_sigma.to_string(),
                "must be finite and >= 0",
            );
        }
        if !(g.weight_bound.is_finite() && g.weight_bound > 0.0) {
            return bad(
                "weight_bound",
                g.weight_bound.to_string(),
                "must be finite and > 0",
            );
        }
        if g.window == 0 {
            return bad("window", "0".into(), "must be at least 1");
        }
        let most = g.window * TOURNAMENT as u64;
        if g.solved_threshold == 0 || g.solved_threshold as u64 > most {
            return bad(
                "solved_threshold",
                g.solved_threshold.to_string(),
                "must be between 1 and 3 x window (the evaluations in a window)",
            );
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_validate_and_round_trip_through_json() {
        let c = Config::default();
        c.validate().unwrap();
        let text = serde_json::to_string(&c).unwrap();
        let back: Config = serde_json::from_str(&text).unwrap();
        assert_eq!(back, c);
        // A partial file takes the defaults for what it leaves out.
        let partial: Config = serde_json::from_str(r#"{"ga": {"population": 50}}"#).unwrap();
        assert_eq!(partial.ga.population, 50);
        assert_eq!(partial.map, MapConfig::default());
    }

    #[test]
    fn unknown_fields_and_bad_values_are_named() {
        let e = serde_json::from_str::<Config>(r#"{"gaa": {}}"#)
            .unwrap_err()
            .to_string();
        assert!(e.contains("unknown field `gaa`"), "{e}");
        let mut c = Config::default();
        c.ga.p_whole = 1.5;
        assert_eq!(
            c.validate().unwrap_err().to_string(),
            "ga.p_whole = 1.5 is invalid: must be a probability"
        );
        let mut c = Config::default();
        c.shunting.a = 5.0;
        assert!(
            c.validate()
                .unwrap_err()
                .to_string()
                .starts_with("shunting: A = 5 would let activity diverge")
        );
    }
}
