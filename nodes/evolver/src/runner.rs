//! Runs one animat through one instance, in process.
//!
//! The loop answers the episode's requests: decisions come from the genome's
//! [`DecisionTable`], moves from gradient ascent on the shunting landscape for the current
//! grid and iota values. Landscapes are cached by their sign image (the iota of every
//! cell): the three animats of a tournament share each map instance, and
//! an animat often returns to a world and iota setting it has seen, so most "resettles"
//! are lookups. A landscape is a pure function of its key (settling starts from rest),
//! so the cache changes no result.

use std::collections::HashMap;

use rc_core::ClassIota;
use rc_core::Grid;
use rc_decision::{Choice, DecisionTable};
use rc_lattice::Cell;
use rc_planner::class_signs;
use rc_shunting::{
    Inputs, Landscape, ParamError, Planner, PlannerKind, ShuntingParams, Sign, next_cell, tie_draw,
};
use rc_world::{Episode, EpisodeRules, Event, Instance, Outcome, Request};
use serde::{Deserialize, Serialize};

/// What happened in one episode.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct EpisodeReport {
    /// How it ended.
    pub outcome: Outcome,
    /// Moves made.
    pub steps: u32,
    /// Bridge cells laid.
    pub bridges: u32,
    /// Pick-ups, put-downs, bridge cells and wall moves, in order.
    pub events: Vec<Event>,
}

/// Past this many cached landscapes the cache starts afresh (bounds memory on very long
/// episodes; it never changes a result).
const CACHE_LIMIT: usize = 4096;

struct Slot {
    signs: Vec<Sign>,
    land: Landscape,
}

/// Landscapes keyed by their sign image: `iota(class)` of every cell, which is all a
/// landscape depends on. Keying on it rather than on (grid, iota) also shares the
/// landscape between worlds that differ only in classes of iota 0 (moving a stone that
/// does not matter, say).
#[derive(Default)]
struct Cache {
    index: HashMap<u64, usize>,
    slots: Vec<Slot>,
    used: usize,
    /// Counts clears: a slot index is valid only within one generation.
    generation: u64,
}

impl Cache {
    fn clear(&mut self) {
        self.index.clear();
        self.used = 0;
        self.generation += 1;
    }
}

/// FNV-1a over the signs, 8 cells at a time.
fn signs_hash(signs: &[Sign]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for chunk in signs.chunks(8) {
        let word = chunk
            .iter()
            .fold(0u64, |w, &s| (w << 8) | u64::from(s as i8 as u8));
        h = (h ^ word).wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// An in-process episode runner for one grid size and one set of planner parameters.
pub struct Runner {
    net: Planner,
    rules: EpisodeRules,
    inputs: Inputs,
    signs: Vec<Sign>,
    cache: Cache,
    cache_limit: usize,
    settles: u64,
    settle_sweeps: u64,
}

impl Runner {
    /// A runner with the shunting planner.
    pub fn new(
        width: u16,
        height: u16,
        shunting: ShuntingParams,
        rules: EpisodeRules,
    ) -> Result<Runner, ParamError> {
        Runner::with_planner(PlannerKind::Shunting, width, height, shunting, rules)
    }

    /// A runner for `config`'s grid, planner and parameters, under `rules`.
    pub fn for_config(
        config: &crate::config::Config,
        rules: EpisodeRules,
    ) -> Result<Runner, ParamError> {
        let m = &config.map;
        Runner::with_planner(config.planner, m.width, m.height, config.shunting, rules)
    }

    /// As [`Runner::new`], with the planner `kind` instead of the shunting field.
    pub fn with_planner(
        kind: PlannerKind,
        width: u16,
        height: u16,
        shunting: ShuntingParams,
        rules: EpisodeRules,
    ) -> Result<Runner, ParamError> {
        Ok(Runner {
            net: Planner::new(kind, width, height, shunting)?,
            rules,
            inputs: Inputs::zeros(width, height),
            signs: Vec::with_capacity(width as usize * height as usize),
            cache: Cache::default(),
            cache_limit: CACHE_LIMIT,
            settles: 0,
            settle_sweeps: 0,
        })
    }

    /// The episode rules it plays by.
    pub fn rules(&self) -> EpisodeRules {
        self.rules
    }

    /// Drops cached landscapes (call when the instances change, e.g. per tournament).
    pub fn forget(&mut self) {
        self.cache.clear();
    }

    /// Caps the landscapes kept (default 4096, at least 1); past it the cache starts
    /// afresh. Results do not depend on it.
    pub fn set_cache_limit(&mut self, limit: usize) {
        self.cache_limit = limit.max(1);
        self.cache.clear();
    }

    /// Landscapes actually settled so far (cache misses), and their sweeps.
    pub fn settle_counts(&self) -> (u64, u64) {
        (self.settles, self.settle_sweeps)
    }

    /// The landscape for `grid` under `iota`, from the cache or settled now.
    pub fn landscape(&mut self, grid: &Grid, iota: &ClassIota) -> &Landscape {
        let slot = self.slot(grid, iota);
        &self.cache.slots[slot].land
    }

    fn slot(&mut self, grid: &Grid, iota: &ClassIota) -> usize {
        let per_class = class_signs(iota, self.net.params());
        self.signs.clear();
        self.signs
            .extend(grid.cells().iter().map(|c| per_class[c.index()]));
        let hash = signs_hash(&self.signs);
        if let Some(&i) = self.cache.index.get(&hash)
            && self.cache.slots[i].signs == self.signs
        {
            return i;
        }
        if self.cache.used >= self.cache_limit {
            self.cache.clear();
        }
        let i = self.cache.used;
        if i == self.cache.slots.len() {
            self.cache.slots.push(Slot {
                signs: Vec::new(),
                land: self.net.landscape(),
            });
        }
        self.cache.used += 1;
        self.inputs
            .fill_from_signs(&self.signs, self.net.params().e);
        let slot = &mut self.cache.slots[i];
        slot.signs.clone_from(&self.signs);
        let s = self.net.settle(&self.inputs, &mut slot.land);
        self.settles += 1;
        self.settle_sweeps += s.sweeps as u64;
        // On a hash collision the older entry simply loses its index.
        self.cache.index.insert(hash, i);
        i
    }

    /// Runs `table`'s animat on `instance`, breaking ties between neighbours with the
    /// tie stream `tie_seed` (under `MoveTies::Random`). When `path` is given, it
    /// receives the start cell and then the cell after every move.
    pub fn run(
        &mut self,
        instance: &Instance,
        table: &DecisionTable,
        tie_seed: u64,
        mut path: Option<&mut Vec<Cell>>,
    ) -> EpisodeReport {
        let mut ep = Episode::new(instance, self.rules);
        if let Some(p) = path.as_deref_mut() {
            p.push(ep.position());
        }
        let mut latest: Option<Choice> = None;
        // Landscapes already looked up for the current world version, by iota code:
        // an animat often alternates between a few iota settings between world changes,
        // and this spares recomputing the sign image for each.
        let mut version = (ep.version(), self.cache.generation);
        let mut known: Vec<(usize, usize)> = Vec::new();
        loop {
            match ep.request() {
                Request::Decide(state) => {
                    let d = table.get(state);
                    ep.decide(d.action)
                        .expect("a decision answers a decision request");
                    latest = Some(d);
                }
                Request::Move => {
                    let iota = latest.expect("a move always follows a decision").iota;
                    if (ep.version(), self.cache.generation) != version {
                        version = (ep.version(), self.cache.generation);
                        known.clear();
                    }
                    let code = iota.code();
                    let slot = match known.iter().find(|&&(c, _)| c == code) {
                        Some(&(_, s)) => s,
                        None => {
                            let s = self.slot(ep.grid(), &iota);
                            if self.cache.generation != version.1 {
                                // The cache started afresh: earlier slots are gone.
                                version.1 = self.cache.generation;
                                known.clear();
                            }
                            known.push((code, s));
                            s
                        }
                    };
                    let next = next_cell(
                        &self.cache.slots[slot].land,
                        ep.position(),
                        self.net.params(),
                        tie_draw(tie_seed, ep.step()),
                    );
                    ep.move_to(next)
                        .expect("gradient ascent moves to a neighbour or stays");
                    if let Some(p) = path.as_deref_mut() {
                        p.push(next);
                    }
                }
                Request::Done(outcome) => {
                    return EpisodeReport {
                        outcome,
                        steps: ep.step(),
                        bridges: ep.bridges(),
                        events: ep.events().to_vec(),
                    };
                }
            }
        }
    }
}
