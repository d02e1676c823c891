//! The two planners behind one contract: the shunting field (Eq. 1) and the wavefront.
//! Everything that plans (the planner node, the in-process runner, the figures) holds a
//! [`Planner`], so one setting chooses between them everywhere.

use serde::{Deserialize, Serialize};

use crate::field::{Inputs, Landscape, Settle, Shunting};
use crate::params::{ParamError, ShuntingParams};
use crate::wavefront::Wavefront;

/// Which planner.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PlannerKind {
    /// Gradient ascent on Eq. 1's steady state: the paper's planner. Default.
    #[default]
    Shunting,
    /// Gradient ascent on `1 / (1 + path length)` to the nearest target (Dijkstra):
    /// optimal paths, the same iota semantics ([`crate::Wavefront`]).
    Wavefront,
}

/// A planner for one grid size and parameter set.
#[derive(Clone, Debug)]
pub enum Planner {
    /// Eq. 1 settled by sweeps.
    Shunting(Shunting),
    /// Exact path lengths by Dijkstra.
    Wavefront(Wavefront),
}

impl Planner {
    /// A planner of `kind` for a `width` x `height` grid, refused if `params` are.
    pub fn new(
        kind: PlannerKind,
        width: u16,
        height: u16,
        params: ShuntingParams,
    ) -> Result<Planner, ParamError> {
        Ok(match kind {
            PlannerKind::Shunting => Planner::Shunting(Shunting::new(width, height, params)?),
            PlannerKind::Wavefront => Planner::Wavefront(Wavefront::new(width, height, params)?),
        })
    }

    /// Which planner this is.
    pub fn kind(&self) -> PlannerKind {
        match self {
            Planner::Shunting(_) => PlannerKind::Shunting,
            Planner::Wavefront(_) => PlannerKind::Wavefront,
        }
    }

    /// The grid size it serves: (width, height).
    pub fn size(&self) -> (u16, u16) {
        match self {
            Planner::Shunting(n) => n.size(),
            Planner::Wavefront(n) => n.size(),
        }
    }

    /// The parameters it was made with.
    pub fn params(&self) -> &ShuntingParams {
        match self {
            Planner::Shunting(n) => n.params(),
            Planner::Wavefront(n) => n.params(),
        }
    }

    /// An all-zero landscape of the planner's size.
    pub fn landscape(&self) -> Landscape {
        let (w, h) = self.size();
        Landscape::zeros(w, h)
    }

    /// The landscape for `inputs`, a function of the inputs alone.
    pub fn settle(&self, inputs: &Inputs, out: &mut Landscape) -> Settle {
        match self {
            Planner::Shunting(n) => n.settle(inputs, out),
            Planner::Wavefront(n) => n.settle(inputs, out),
        }
    }
}
