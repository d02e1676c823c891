//! The shunting network's parameters and why they are what they are
//! (`docs/decisions/0001-shunting-parameters.md`).

use serde::{Deserialize, Serialize};
use thiserror::Error;

/// How the lateral weight `w_ij` depends on the distance `d` between two cells.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum WeightRule {
    /// Yang & Meng: `w = mu / d` (orthogonal `mu`, diagonal `mu / sqrt 2`). Default.
    InverseDistance,
    /// The paper's literal text, "the Euclidean distance": `w = mu * d`.
    Distance,
}

/// What gradient ascent does when no neighbour is more active than the current cell.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Plateau {
    /// Move to the most active neighbour anyway: the paper's text ("picks the one with the
    /// highest value"). Default.
    Move,
    /// Stay when no neighbour is clearly more active (Yang & Meng's robot at its target),
    /// on a flat neighbourhood too.
    Stay,
    /// Stay only at a strict local maximum, where every neighbour is clearly less active;
    /// on a flat neighbourhood move to the most active neighbour.
    StayAtPeak,
}

/// How gradient ascent picks among neighbours equally active within `tie_tolerance`
/// (not the GA's tie rule between equally fit contestants).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MoveTies {
    /// The first in [`rc_lattice::NEIGHBOURS`] order, clockwise from north.
    First,
    /// Uniformly at random, from the episode's own tie stream
    /// ([`crate::ascent::tie_draw`]). Plans between poses on maps keep
    /// [`MoveTies::First`]: they have no episode, and a plan stays a function of the map,
    /// the start and the goal. Default (decision record 0004).
    #[default]
    Random,
}

/// What an input sign ("iota", as the paper names it) of 0 means on a labelled cell, one
/// that is not background: the caller that turns its labels into [`Sign`](crate::Sign)s
/// reads it (the river-crossing task's object classes, `rc_planner::class_signs`); the
/// solvers take signs and never read it. Background cells always conduct.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ZeroIota {
    /// No external input: the cell conducts activity as background does (the paper's
    /// Fig. 2a, where activity from the resource flows through a river of iota 0).
    /// Default.
    Conduct,
    /// The cell is held at zero activity ([`Sign::Held`](crate::Sign::Held)): it neither
    /// attracts nor repels, and passes no activity on ("switched off" rather than ignored).
    Insulate,
}

/// The shunting network's settings: Eq. 1's constants, how settling converges, and
/// gradient ascent's rules. The `shunting.*` parameters of the nodes and the evolver.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ShuntingParams {
    /// Passive decay rate A. Must exceed the row sum of the weights (see [`ShuntingParams::validate`]).
    pub a: f64,
    /// Magnitude E of the external input: +E for targets, -E for obstacles (paper: 15).
    pub e: f64,
    /// Weight scale mu.
    pub mu: f64,
    /// How a lateral weight depends on the distance between two cells.
    pub weights: WeightRule,
    /// Settling stops after the first forward-and-backward sweep pair whose backward
    /// sweep changed no cell's activity by more than `tolerance` times that cell's own
    /// activity (in log space: no log-activity by more than `tolerance`), so that the far
    /// field, many orders of magnitude below the peak, is as right as the near field.
    pub tolerance: f64,
    /// Over-relaxation factor of the Gauss-Seidel sweeps (1 = plain Gauss-Seidel); it
    /// changes how fast the steady state is reached, not the steady state.
    pub relaxation: f64,
    /// Settling gives up (reporting `converged: false`) after this many sweeps.
    pub max_sweeps: u32,
    /// What gradient ascent does where no neighbour is more active.
    pub plateau: Plateau,
    /// Which of several equally active neighbours gradient ascent takes.
    pub move_ties: MoveTies,
    /// Gradient ascent treats two activities as tied unless they differ by more than
    /// this fraction of the larger magnitude (see [`crate::next_cell`]). It must be well
    /// above `tolerance`, the settle's own error.
    pub tie_tolerance: f64,
    /// What an input sign of 0 means on a labelled cell (read by the task's
    /// `rc_planner::class_signs`, never by the solvers).
    pub zero_iota: ZeroIota,
}

impl Default for ShuntingParams {
    fn default() -> Self {
        ShuntingParams {
            a: 10.0,
            e: 15.0,
            mu: 1.0,
            weights: WeightRule::InverseDistance,
            tolerance: 1e-8,
            relaxation: 1.2,
            max_sweeps: 10_000,
            plateau: Plateau::Move,
            move_ties: MoveTies::Random,
            tie_tolerance: 1e-6,
            zero_iota: ZeroIota::Conduct,
        }
    }
}

impl ShuntingParams {
    /// One line on each field, by name: what a node's `--print-parameters` and a ROS
    /// parameter description say under `shunting.`.
    pub const DESCRIPTIONS: &'static [(&'static str, &'static str)] = &[
        (
            "a",
            "Passive decay rate A; must exceed the weights' row sum.",
        ),
        ("e", "External input E: +E on targets, -E on obstacles."),
        ("mu", "Weight scale mu."),
        (
            "weights",
            "inverse_distance: w = mu / d (Yang & Meng); distance: w = mu * d (the paper's text).",
        ),
        (
            "tolerance",
            "Settling stops when a sweep pair changes no cell's activity by more than tolerance times its own.",
        ),
        (
            "relaxation",
            "Over-relaxation of the sweeps (1: plain Gauss-Seidel); changes the speed, not the steady state.",
        ),
        (
            "max_sweeps",
            "Settling gives up (not converged) after this many sweeps.",
        ),
        (
            "plateau",
            "With no neighbour more active: move (to the most active), stay, or stay_at_peak.",
        ),
        (
            "move_ties",
            "Among equally active neighbours: first (clockwise from north) or random (the episode's tie stream).",
        ),
        (
            "tie_tolerance",
            "Two activities tie unless they differ by more than this fraction of the larger.",
        ),
        (
            "zero_iota",
            "An object class of iota 0: conduct (as grass) or insulate (held at zero activity).",
        ),
    ];
}

/// A setting refused, with the bound it broke.
#[derive(Debug, Error, PartialEq)]
pub enum ParamError {
    /// A, E or mu is not a finite positive number.
    #[error("{name} = {value} is invalid: it must be a finite number above 0")]
    NotPositive {
        /// The setting's name as the paper writes it.
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// A at or below the weights' row sum, where activity can grow without bound.
    #[error(
        "A = {a} would let activity diverge: A must exceed the weights' row sum {row_sum:.4} (4 orthogonal weights {orth:.4} and 4 diagonal weights {diag:.4}); choose A > {row_sum:.4} or a smaller mu"
    )]
    Unstable {
        /// The decay rate given.
        a: f64,
        /// The bound it must exceed: 4 orthogonal and 4 diagonal weights.
        row_sum: f64,
        /// One orthogonal weight.
        orth: f64,
        /// One diagonal weight.
        diag: f64,
    },
    /// A tolerance outside (0, 1).
    #[error("tolerance = {0} is invalid: it must be above 0 and below 1")]
    Tolerance(f64),
    /// An over-relaxation factor outside (0, 2).
    #[error("relaxation = {0} is invalid: over-relaxation converges only for 0 < relaxation < 2")]
    Relaxation(f64),
    /// A tie tolerance so small that the settle's own error would decide ties.
    #[error(
        "tie_tolerance = {tie} is invalid: it must be below 1 and at least 10 x tolerance ({tolerance}), or settling noise would decide ties"
    )]
    TieTolerance {
        /// The tie tolerance given.
        tie: f64,
        /// The settle's tolerance it must be ten times.
        tolerance: f64,
    },
    /// A cell's attenuation ([`crate::LogField::settle_costed`]) that is not a finite
    /// number at or above 0, or a list of them not one per cell.
    #[error(
        "the attenuation of cell {index} is {value}: it must be a finite number at or above 0, one per cell"
    )]
    Attenuation {
        /// The cell's index (the list's length when it has the wrong length).
        index: usize,
        /// Its value (NaN for a list of the wrong length).
        value: f64,
    },
    /// No sweeps allowed at all.
    #[error("max_sweeps must be at least 1")]
    NoSweeps,
    /// An Euler step too long for the explicit integration to be stable.
    #[error(
        "dt = {dt} is invalid: explicit Euler on this network is stable only for 0 < dt < 2 / (A + row sum) = {limit:.6}"
    )]
    TimeStep {
        /// The step given.
        dt: f64,
        /// The stability bound `2 / (A + row sum)`.
        limit: f64,
    },
}

impl ShuntingParams {
    /// The (orthogonal, diagonal) weights.
    pub fn weights(&self) -> (f64, f64) {
        let s2 = std::f64::consts::SQRT_2;
        match self.weights {
            WeightRule::InverseDistance => (self.mu, self.mu / s2),
            WeightRule::Distance => (self.mu, self.mu * s2),
        }
    }

    /// The largest sum of a neuron's incoming weights (an interior cell's).
    pub fn row_sum(&self) -> f64 {
        let (o, d) = self.weights();
        4.0 * o + 4.0 * d
    }

    /// Refuses settings under which Eq. 1 has no unique, reachable steady state.
    ///
    /// With `S` the row sum, the map `x -> (I + W [x]^+) / A` is a contraction in the max
    /// norm with factor `S / A` whenever `A > S`; then the steady state exists, is unique,
    /// and Gauss-Seidel sweeps converge to it from any start, on any grid size. For
    /// `A <= S` activity grows without bound on a large enough open grid (on a finite
    /// grid the exact limit is the spectral radius, a little below `S`), so the bound is
    /// taken as the contract.
    pub fn validate(&self) -> Result<(), ParamError> {
        for (name, value) in [("A", self.a), ("E", self.e), ("mu", self.mu)] {
            if !(value.is_finite() && value > 0.0) {
                return Err(ParamError::NotPositive { name, value });
            }
        }
        let (orth, diag) = self.weights();
        let row_sum = self.row_sum();
        if self.a <= row_sum {
            return Err(ParamError::Unstable {
                a: self.a,
                row_sum,
                orth,
                diag,
            });
        }
        if !(self.tolerance > 0.0 && self.tolerance < 1.0) {
            return Err(ParamError::Tolerance(self.tolerance));
        }
        if !(self.tie_tolerance >= 0.0 && self.tie_tolerance < 1.0)
            || self.tie_tolerance < 10.0 * self.tolerance
        {
            return Err(ParamError::TieTolerance {
                tie: self.tie_tolerance,
                tolerance: self.tolerance,
            });
        }
        if !(self.relaxation > 0.0 && self.relaxation < 2.0) {
            return Err(ParamError::Relaxation(self.relaxation));
        }
        if self.max_sweeps == 0 {
            return Err(ParamError::NoSweeps);
        }
        Ok(())
    }

    /// Refuses an Euler step that would oscillate out of control: the network's
    /// eigenvalues lie in `[-(A + S), -(A - S)]`, and explicit Euler is stable for
    /// `dt < 2 / (A + S)`.
    pub fn validate_dt(&self, dt: f64) -> Result<(), ParamError> {
        let limit = 2.0 / (self.a + self.row_sum());
        if !(dt.is_finite() && dt > 0.0 && dt < limit) {
            return Err(ParamError::TimeStep { dt, limit });
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid_for_both_weight_rules() {
        let p = ShuntingParams::default();
        p.validate().unwrap();
        ShuntingParams {
            weights: WeightRule::Distance,
            ..p
        }
        .validate()
        .unwrap();
        assert!((p.row_sum() - (4.0 + 2.0 * std::f64::consts::SQRT_2)).abs() < 1e-12);
    }

    #[test]
    fn diverging_a_is_refused_with_the_bound() {
        let p = ShuntingParams {
            a: 6.5,
            ..ShuntingParams::default()
        };
        let e = p.validate().unwrap_err();
        assert!(matches!(e, ParamError::Unstable { a, .. } if a == 6.5));
        assert!(e.to_string().contains("row sum 6.8284"), "{e}");
        let p = ShuntingParams {
            a: 9.6,
            weights: WeightRule::Distance,
            ..ShuntingParams::default()
        };
        assert!(
            p.validate()
                .unwrap_err()
                .to_string()
                .contains("row sum 9.6569")
        );
        let p = ShuntingParams {
            e: f64::NAN,
            ..ShuntingParams::default()
        };
        assert!(matches!(
            p.validate(),
            Err(ParamError::NotPositive { name: "E", .. })
        ));
    }

    #[test]
    fn euler_step_bound() {
        let p = ShuntingParams::default();
        let limit = 2.0 / (10.0 + p.row_sum());
        p.validate_dt(limit * 0.99).unwrap();
        assert!(p.validate_dt(limit).is_err());
        assert!(p.validate_dt(0.0).is_err());
        assert!(p.validate_dt(f64::INFINITY).is_err());
    }
}
