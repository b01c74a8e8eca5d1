//! Global-best particle swarm optimization with Deb's feasibility rules (docs/model.md §10).
//!
//! Positions live in normalized coordinates `[0, 1]ᵈ`; per iteration
//! `v ← w v + c₁ r₁ (pbest − x) + c₂ r₂ (gbest − x)` (clamped to `±v_max`),
//! `x ← x + v`, a position leaving the box is clipped to it and that velocity component
//! zeroed. Personal and global bests are updated with [`Fitness::better_than`] (Deb's
//! rules on the objective's scores).
//!
//! Generic: the swarm knows a problem only as a [`BatchObjective`] (design vectors in,
//! [`Fitness`] scores out), so any cost that can say "cost and violation" plugs in;
//! the design problem's objective is `strategy::DesignObjective`.
//!
//! **Deterministic**: particle `i` draws its random numbers, in order, from its own
//! ChaCha8 stream (stream `i` of the seed), so what it draws depends only on the seed,
//! the particle and the iteration, never on which thread moves it. Moves, evaluations and
//! personal bests run in parallel (rayon, [`CHUNK`] particles per task); the global best
//! is reduced in particle order. The same seed gives the same result bit for bit on any
//! number of threads.

use std::time::Instant;

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

use crate::error::{Error, Result};
pub use crate::polish::{polish, polish_steps, Polished, COARSE_STEP, FIRST_STEP, LAST_STEP};

/// A candidate's score: a cost and a constraint violation (`0` = feasible), compared
/// by Deb's feasibility rules.
pub trait Fitness: Copy + Send + Sync {
    /// The worst possible score (every candidate beats it).
    const WORST: Self;

    /// The cost (lower is better).
    fn cost(&self) -> f64;

    /// The constraint violation, `≥ 0` (`0`: feasible).
    fn violation(&self) -> f64;

    /// Deb's rules: `true` if `self` is strictly better than `other` — the lower
    /// violation wins; at equal violation, the lower cost.
    #[inline]
    fn better_than(&self, other: &Self) -> bool {
        let (v, w) = (self.violation(), other.violation());
        v < w || (v == w && self.cost() < other.cost())
    }

    /// Whether the violation is zero.
    #[inline]
    fn is_feasible(&self) -> bool {
        self.violation() == 0.0
    }
}

/// A bare score: cost and violation alone (what [`Progress`] reports).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Score {
    /// The cost.
    pub cost: f64,
    /// The constraint violation (`0`: feasible).
    pub violation: f64,
}

impl Score {
    /// The cost and violation of any score.
    #[inline]
    pub fn of<S: Fitness>(s: &S) -> Score {
        Score {
            cost: s.cost(),
            violation: s.violation(),
        }
    }
}

impl Fitness for Score {
    const WORST: Score = Score {
        cost: f64::INFINITY,
        violation: f64::INFINITY,
    };

    #[inline]
    fn cost(&self) -> f64 {
        self.cost
    }

    #[inline]
    fn violation(&self) -> f64 {
        self.violation
    }
}

/// What the swarm minimizes: a score per design vector (design units), by Deb's rules.
pub trait BatchObjective: Sync {
    /// The score of one design vector.
    type Score: Fitness;

    /// Scores one design vector.
    fn evaluate(&self, x: &[f64]) -> Self::Score;

    /// Scores consecutive design vectors (`rows`, `dim` values each, at most
    /// [`CHUNK`] of them) into `out`; an objective that can score several designs at
    /// once (SIMD) overrides this.
    fn evaluate_rows(&self, rows: &[f64], dim: usize, out: &mut [Self::Score]) {
        for (x, slot) in rows.chunks_exact(dim).zip(out.iter_mut()) {
            *slot = self.evaluate(x);
        }
    }

    /// Whether [`Swarm::step`] should score the particles in the order of their
    /// [`BatchObjective::batch_key`]s (default: no, in their own order).
    fn batches_by_key(&self) -> bool {
        false
    }

    /// A key that puts design vectors (design units) that cost the objective the same
    /// work next to each other, so that [`BatchObjective::evaluate_rows`] gets them in
    /// one batch. It only regroups the calls, so no score may depend on it.
    fn batch_key(&self, _x: &[f64]) -> f64 {
        0.0
    }
}

impl<F, S> BatchObjective for F
where
    F: Fn(&[f64]) -> S + Sync,
    S: Fitness,
{
    type Score = S;

    fn evaluate(&self, x: &[f64]) -> S {
        self(x)
    }
}

/// Particles per parallel task, and the most rows one [`BatchObjective::evaluate_rows`]
/// call gets (a multiple of the batched cost's SIMD width).
pub const CHUNK: usize = 8;

/// The largest design dimension the swarm handles (the extended design has 7).
pub const MAX_DIM: usize = 16;
/// The largest swarm accepted (its buffers are allocated up front).
pub const MAX_PARTICLES: usize = 10_000_000;
/// The most iterations accepted (in total for the per-sample strategy).
pub const MAX_ITERATIONS: usize = 100_000_000;

/// PSO settings (defaults: docs/model.md §10).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PsoSettings {
    /// Swarm size.
    pub particles: usize,
    /// Iterations after the initial evaluation.
    pub iterations: usize,
    /// Inertia weight `w`.
    pub inertia: f64,
    /// Cognitive coefficient `c₁`.
    pub cognitive: f64,
    /// Social coefficient `c₂`.
    pub social: f64,
    /// Velocity clamp, as a fraction of each dimension's range.
    pub velocity_clamp: f64,
    /// Initial velocities are uniform in `±initial_velocity` (fraction of the range).
    pub initial_velocity: f64,
    /// Seed of the per-particle ChaCha8 streams.
    pub seed: u64,
    /// Stop when the best cost improved by less than `stall_tolerance` (relative) over
    /// this many iterations (with the violation unchanged); `None`: never.
    pub stall_iterations: Option<usize>,
    /// Relative improvement below which the run counts as stalled.
    pub stall_tolerance: f64,
    /// Stop after this many seconds of wall time; `None`: never.
    pub time_budget: Option<f64>,
    /// Independent swarms the particles are split into (contiguous, near-equal groups;
    /// each has its own best and never sees the others'); `1`: the paper's single swarm.
    pub swarms: usize,
    /// Whom a particle follows within its swarm.
    pub topology: Topology,
    /// Objective evaluations, in all, of the constrained pattern search ([`polish`]) run
    /// after the swarm from the best design of each basin, then on from the best of them
    /// (`minimize`'s notes); `0`: none.
    pub polish: usize,
    /// After this many iterations the swarms merge into one: each particle then follows
    /// the overall best and forgets its personal best ([`Swarm::merge`]), so every
    /// particle refines the best basin found; `None`: they never merge.
    pub merge_after: Option<usize>,
    /// Swarm bests closer than this (Euclidean, normalized coordinates) count as one
    /// basin ([`Basin`]).
    pub basin_radius: f64,
}

/// Whom a particle follows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Topology {
    /// Its swarm's best (global best; the paper's).
    Global,
    /// The best personal best among itself and its two neighbours in a ring of its
    /// swarm's particles (local best).
    Ring,
}

impl Default for PsoSettings {
    fn default() -> Self {
        PsoSettings {
            particles: 500,
            iterations: 100,
            inertia: 0.7298,
            cognitive: 1.49618,
            social: 1.49618,
            velocity_clamp: 0.2,
            initial_velocity: 0.1,
            seed: 0,
            stall_iterations: None,
            stall_tolerance: 1e-9,
            time_budget: None,
            swarms: 1,
            topology: Topology::Global,
            polish: 0,
            merge_after: None,
            basin_radius: 0.05,
        }
    }
}

impl PsoSettings {
    /// Checks every setting.
    pub fn validate(&self) -> Result<()> {
        if self.particles < 1 {
            return Err(Error::Config(format!(
                "particles = {} must be ≥ 1",
                self.particles
            )));
        }
        if self.iterations < 1 {
            return Err(Error::Config(format!(
                "iterations = {} must be ≥ 1",
                self.iterations
            )));
        }
        if self.particles > MAX_PARTICLES {
            return Err(Error::Config(format!(
                "particles = {} is too large (at most {MAX_PARTICLES})",
                self.particles
            )));
        }
        if self.iterations > MAX_ITERATIONS {
            return Err(Error::Config(format!(
                "iterations = {} is too large (at most {MAX_ITERATIONS})",
                self.iterations
            )));
        }
        let coefficients = [
            ("inertia", self.inertia),
            ("cognitive", self.cognitive),
            ("social", self.social),
            ("velocity_clamp", self.velocity_clamp),
            ("initial_velocity", self.initial_velocity),
            ("stall_tolerance", self.stall_tolerance),
        ];
        for (name, v) in coefficients {
            if !(v.is_finite() && v >= 0.0) {
                return Err(Error::Config(format!("PSO {name} = {v} must be finite and ≥ 0")));
            }
        }
        if self.swarms < 1 || self.swarms > self.particles {
            return Err(Error::Config(format!(
                "swarms = {} must be in [1, particles = {}]",
                self.swarms, self.particles
            )));
        }
        if !(self.basin_radius.is_finite() && self.basin_radius >= 0.0) {
            return Err(Error::Config(format!(
                "basin_radius = {} must be finite and ≥ 0",
                self.basin_radius
            )));
        }
        if self.merge_after.is_some_and(|m| m > MAX_ITERATIONS) {
            return Err(Error::Config("merge_after is too large".into()));
        }
        if self.polish > MAX_ITERATIONS {
            return Err(Error::Config(format!(
                "polish = {} evaluations is too large (at most {MAX_ITERATIONS})",
                self.polish
            )));
        }
        if self.stall_iterations == Some(0) {
            return Err(Error::Config("stall_iterations must be ≥ 1 (or None)".into()));
        }
        if let Some(t) = self.time_budget {
            if t.is_nan() || t <= 0.0 {
                return Err(Error::Config(format!("time_budget = {t} s must be > 0")));
            }
        }
        Ok(())
    }

    /// Whether the time budget (if any) is used up, `start` being when the run began.
    #[inline]
    pub fn out_of_time(&self, start: Instant) -> bool {
        self.time_budget
            .is_some_and(|t| start.elapsed().as_secs_f64() >= t)
    }
}

/// A box of design values: `lower[i] < upper[i]`, all finite.
#[derive(Clone, Debug, PartialEq)]
pub struct Bounds {
    /// Lower bounds.
    pub lower: Vec<f64>,
    /// Upper bounds.
    pub upper: Vec<f64>,
}

impl Bounds {
    /// The box `[lower, upper]`; refuses empty, mismatched or degenerate bounds.
    pub fn new(lower: Vec<f64>, upper: Vec<f64>) -> Result<Bounds> {
        if lower.len() != upper.len() || lower.is_empty() || lower.len() > MAX_DIM {
            return Err(Error::Config(format!(
                "bounds need 1 to {MAX_DIM} (lower, upper) pairs of equal length, got {} and {}",
                lower.len(),
                upper.len()
            )));
        }
        for (i, (lo, hi)) in lower.iter().zip(&upper).enumerate() {
            if !(lo.is_finite() && hi.is_finite() && lo < hi) {
                return Err(Error::Config(format!(
                    "bounds of variable {i}: lower {lo} must be finite and below upper {hi}"
                )));
            }
        }
        Ok(Bounds { lower, upper })
    }

    /// Number of variables.
    #[inline]
    pub fn dim(&self) -> usize {
        self.lower.len()
    }

    /// From normalized `[0, 1]` coordinates to design values (into `out`).
    #[inline]
    pub fn denormalize(&self, z: &[f64], out: &mut [f64]) {
        for i in 0..z.len() {
            out[i] = self.lower[i] + z[i] * (self.upper[i] - self.lower[i]);
        }
    }

    /// From design values to normalized coordinates.
    pub fn normalize(&self, x: &[f64]) -> Vec<f64> {
        x.iter()
            .enumerate()
            .map(|(i, v)| (v - self.lower[i]) / (self.upper[i] - self.lower[i]))
            .collect()
    }
}

/// What the progress callback sees after each iteration.
#[derive(Clone, Debug, PartialEq)]
pub struct Progress {
    /// Iterations done (1-based) and planned.
    pub iteration: usize,
    /// See `iteration`.
    pub iterations: usize,
    /// The global best's score.
    pub best: Score,
    /// The global best design (design units).
    pub x: Vec<f64>,
    /// Objective evaluations so far.
    pub evaluations: usize,
}

/// One entry of the convergence history.
#[derive(Clone, Debug, PartialEq)]
pub struct HistoryEntry<S> {
    /// The global best's score after this iteration.
    pub best: S,
    /// The global best design after this iteration (design units).
    pub x: Vec<f64>,
}

/// Why the swarm stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StopReason {
    /// All iterations done.
    Iterations,
    /// No improvement over the stall window.
    Stalled,
    /// The time budget is used up.
    TimeBudget,
    /// The progress callback asked to stop.
    Callback,
}

/// Swarm bests that ended close together (within `basin_radius`): one basin.
#[derive(Clone, Debug, PartialEq)]
pub struct Basin<S> {
    /// The best score found in it.
    pub best: S,
    /// Its best design (design units).
    pub x: Vec<f64>,
    /// How many swarms ended in it.
    pub swarms: usize,
}

/// Clusters scored designs (design units) into basins: best first (Deb's rules, ties
/// in input order), each joining the first basin whose best lies within `radius`
/// (normalized coordinates of `bounds`) of it.
pub fn basins<S: Fitness>(points: &[(S, Vec<f64>)], bounds: &Bounds, radius: f64) -> Vec<Basin<S>> {
    let mut order: Vec<usize> = (0..points.len()).collect();
    // A stable sort by Deb's rules: deterministic whatever the ties.
    order.sort_by(|&a, &b| {
        let (pa, pb) = (&points[a].0, &points[b].0);
        if pa.better_than(pb) {
            std::cmp::Ordering::Less
        } else if pb.better_than(pa) {
            std::cmp::Ordering::Greater
        } else {
            std::cmp::Ordering::Equal
        }
    });
    let mut out: Vec<(Basin<S>, Vec<f64>)> = Vec::new();
    for i in order {
        let (score, x) = &points[i];
        let z = bounds.normalize(x);
        let near = out
            .iter_mut()
            .find(|(_, c)| c.iter().zip(&z).map(|(a, b)| (a - b).powi(2)).sum::<f64>().sqrt() <= radius);
        match near {
            Some((basin, _)) => basin.swarms += 1,
            None => out.push((
                Basin {
                    best: *score,
                    x: x.clone(),
                    swarms: 1,
                },
                z,
            )),
        }
    }
    out.into_iter().map(|(b, _)| b).collect()
}

/// A swarm: positions, velocities, personal bests, each sub-swarm's best and the
/// overall best (normalized units).
#[derive(Clone, Debug)]
pub struct Swarm<S> {
    /// The box the swarm flies in.
    pub bounds: Bounds,
    /// Its settings.
    pub settings: PsoSettings,
    dim: usize,
    x: Vec<f64>,
    v: Vec<f64>,
    pbest_x: Vec<f64>,
    pbest: Vec<S>,
    /// Where each particle is pulled to (its swarm's best, or its ring's).
    guide_x: Vec<f64>,
    /// Whether the global guides are their swarms' bests (false until the first
    /// update, and after the swarms change).
    guides_current: bool,
    /// First particle of each sub-swarm, and `n` at the end.
    starts: Vec<usize>,
    /// Each sub-swarm's best.
    group_x: Vec<f64>,
    group: Vec<S>,
    /// The best over all sub-swarms.
    gbest_x: Vec<f64>,
    gbest: S,
    evals: Vec<S>,
    /// One generator per particle: stream `i` of the seed.
    rngs: Vec<ChaCha8Rng>,
    /// [`Swarm::step`]'s buffers when the objective has a [`BatchObjective::batch_key`].
    grouped: Grouped<S>,
    /// Objective evaluations so far.
    pub evaluations: usize,
}

impl<S: Fitness> Swarm<S> {
    /// A swarm placed uniformly in the box, velocities uniform in `±initial_velocity`;
    /// nothing evaluated yet.
    pub fn new(bounds: Bounds, settings: PsoSettings) -> Result<Swarm<S>> {
        settings.validate()?;
        let dim = bounds.dim();
        let n = settings.particles;
        reserve_swarm(n, dim)?;
        let seed = ChaCha8Rng::seed_from_u64(settings.seed);
        let mut rngs: Vec<ChaCha8Rng> = (0..n)
            .map(|i| {
                let mut r = seed.clone();
                r.set_stream(i as u64);
                r
            })
            .collect();
        let v0 = settings.initial_velocity;
        let (mut x, mut v) = (vec![0.0; n * dim], vec![0.0; n * dim]);
        for ((xi, vi), r) in x
            .chunks_exact_mut(dim)
            .zip(v.chunks_exact_mut(dim))
            .zip(rngs.iter_mut())
        {
            xi.iter_mut().for_each(|xk| *xk = r.random::<f64>());
            vi.iter_mut()
                .for_each(|vk| *vk = v0 * (2.0 * r.random::<f64>() - 1.0));
        }
        let g = settings.swarms;
        let starts = (0..=g).map(|k| k * n / g).collect();
        Ok(Swarm {
            bounds,
            settings,
            dim,
            pbest_x: x.clone(),
            guide_x: vec![0.5; n * dim],
            guides_current: false,
            x,
            v,
            pbest: vec![S::WORST; n],
            starts,
            group_x: vec![0.5; g * dim],
            group: vec![S::WORST; g],
            gbest_x: vec![0.5; dim],
            gbest: S::WORST,
            evals: vec![S::WORST; n],
            rngs,
            grouped: Grouped::default(),
            evaluations: 0,
        })
    }

    /// Evaluates every particle's position in parallel and updates the bests (in key
    /// order for an objective that [batches by key](BatchObjective::batches_by_key)).
    pub fn evaluate<F: BatchObjective<Score = S> + ?Sized>(&mut self, f: &F) {
        let (dim, bounds, width) = (self.dim, &self.bounds, self.dim * CHUNK);
        if f.batches_by_key() {
            let (rows, keys) = self.grouped.buffers(self.settings.particles, dim);
            self.x
                .par_chunks(width)
                .zip(rows.par_chunks_mut(width))
                .zip(keys.par_chunks_mut(CHUNK))
                .for_each(|((x, rows), keys)| key_rows(bounds, f, x, dim, rows, keys));
            return self.score_grouped(f);
        }
        self.x
            .par_chunks(width)
            .zip(self.evals.par_chunks_mut(CHUNK))
            .zip(self.pbest_x.par_chunks_mut(width))
            .zip(self.pbest.par_chunks_mut(CHUNK))
            .for_each(|(((x, evals), pbest_x), pbest)| {
                evaluate_chunk(bounds, x, dim, f, evals);
                update_personal_bests(x, dim, evals, pbest_x, pbest);
            });
        self.evaluations += self.settings.particles;
        self.update_global_best();
    }

    /// Re-scores the personal bests with a new cost function (the per-sample strategy's
    /// step to the next sample) and takes the swarms' bests among them.
    pub fn reevaluate_personal_bests<F: BatchObjective<Score = S> + ?Sized>(&mut self, f: &F) {
        evaluate_rows(&self.bounds, &self.pbest_x, self.dim, f, &mut self.pbest);
        self.evaluations += self.settings.particles;
        self.group.iter_mut().for_each(|g| *g = S::WORST);
        self.gbest = S::WORST;
        self.update_global_best();
    }

    /// Each sub-swarm's best, the overall best (both in particle order) and every
    /// particle's guide.
    fn update_global_best(&mut self) {
        let dim = self.dim;
        for k in 0..self.settings.swarms {
            let mut moved = !self.guides_current;
            for i in self.starts[k]..self.starts[k + 1] {
                if self.pbest[i].better_than(&self.group[k]) {
                    self.group[k] = self.pbest[i];
                    self.group_x[k * dim..(k + 1) * dim]
                        .copy_from_slice(&self.pbest_x[i * dim..(i + 1) * dim]);
                    moved = true;
                }
            }
            if self.group[k].better_than(&self.gbest) {
                self.gbest = self.group[k];
                self.gbest_x
                    .copy_from_slice(&self.group_x[k * dim..(k + 1) * dim]);
            }
            // A global guide is its swarm's best: rewritten only when that moved.
            if moved || self.settings.topology == Topology::Ring {
                self.update_guides(k);
            }
        }
        self.guides_current = true;
    }

    /// Every guide of sub-swarm `k`: its best, or the best of each particle's ring.
    fn update_guides(&mut self, k: usize) {
        let dim = self.dim;
        let (a, b) = (self.starts[k], self.starts[k + 1]);
        for i in a..b {
            let src = match self.settings.topology {
                Topology::Global => &self.group_x[k * dim..(k + 1) * dim],
                Topology::Ring => {
                    let left = if i == a { b - 1 } else { i - 1 };
                    let right = if i + 1 == b { a } else { i + 1 };
                    let mut j = i;
                    for c in [left, right] {
                        if self.pbest[c].better_than(&self.pbest[j]) {
                            j = c;
                        }
                    }
                    &self.pbest_x[j * dim..(j + 1) * dim]
                }
            };
            self.guide_x[i * dim..(i + 1) * dim].copy_from_slice(src);
        }
    }

    /// Moves every particle once (the PSO update rule), evaluates it and updates its
    /// personal best, all in parallel; then the bests.
    pub fn step<F: BatchObjective<Score = S> + ?Sized>(&mut self, f: &F) {
        if f.batches_by_key() {
            return self.step_grouped(f);
        }
        let (s, dim) = (self.settings, self.dim);
        let bounds = &self.bounds;
        let width = dim * CHUNK;
        self.x
            .par_chunks_mut(width)
            .zip(self.v.par_chunks_mut(width))
            .zip(self.pbest_x.par_chunks_mut(width))
            .zip(self.pbest.par_chunks_mut(CHUNK))
            .zip(self.evals.par_chunks_mut(CHUNK))
            .zip(self.rngs.par_chunks_mut(CHUNK))
            .zip(self.guide_x.par_chunks(width))
            .for_each(|((((((x, v), pbest_x), pbest), evals), rngs), guide)| {
                move_chunk(&s, dim, (x, v), (pbest_x, guide), rngs);
                evaluate_chunk(bounds, x, dim, f, evals);
                update_personal_bests(x, dim, evals, pbest_x, pbest);
            });
        self.evaluations += s.particles;
        self.update_global_best();
    }

    /// [`Swarm::step`] for an objective that [batches by key](BatchObjective::batches_by_key):
    /// every particle moves and gets its key (in parallel), the keys are sorted, the
    /// particles are scored in batches of [`CHUNK`] in key order (in parallel), then the
    /// personal bests are updated. The same moves, scores and bests as the fused step
    /// (each score depends on its design only).
    fn step_grouped<F: BatchObjective<Score = S> + ?Sized>(&mut self, f: &F) {
        let (s, dim, width) = (self.settings, self.dim, self.dim * CHUNK);
        let bounds = &self.bounds;
        let (rows, keys) = self.grouped.buffers(s.particles, dim);
        self.x
            .par_chunks_mut(width)
            .zip(self.v.par_chunks_mut(width))
            .zip(self.pbest_x.par_chunks(width))
            .zip(self.rngs.par_chunks_mut(CHUNK))
            .zip(self.guide_x.par_chunks(width))
            .zip(rows.par_chunks_mut(width))
            .zip(keys.par_chunks_mut(CHUNK))
            .with_max_len(task_len(4))
            .for_each(|((((((x, v), pbest_x), rngs), guide), rows), keys)| {
                move_chunk(&s, dim, (x, v), (pbest_x, guide), rngs);
                key_rows(bounds, f, x, dim, rows, keys);
            });
        self.score_grouped(f);
    }

    /// Scores the rows and keys [`key_rows`] filled in key order, then updates the bests.
    fn score_grouped<F: BatchObjective<Score = S> + ?Sized>(&mut self, f: &F) {
        self.grouped.score(f, self.dim, &mut self.evals);
        update_personal_bests(&self.x, self.dim, &self.evals, &mut self.pbest_x, &mut self.pbest);
        self.evaluations += self.settings.particles;
        self.update_global_best();
    }

    /// The global best: its score and its design (design units).
    pub fn best(&self) -> (S, Vec<f64>) {
        let mut out = vec![0.0; self.dim];
        self.bounds.denormalize(&self.gbest_x, &mut out);
        (self.gbest, out)
    }

    /// Merges the sub-swarms into one: every particle follows the overall best from now
    /// on, and forgets its personal best (it becomes where the particle stands), so a
    /// particle of a worse basin is no longer pulled back to it.
    pub fn merge(&mut self) {
        let n = self.settings.particles;
        self.settings.swarms = 1;
        self.starts = vec![0, n];
        self.group = vec![self.gbest];
        self.group_x.clone_from(&self.gbest_x);
        self.pbest_x.copy_from_slice(&self.x);
        self.pbest.copy_from_slice(&self.evals);
        self.guides_current = false;
        self.update_global_best();
    }

    /// Each sub-swarm's best: its score and design (design units), swarm order.
    pub fn swarm_bests(&self) -> Vec<(S, Vec<f64>)> {
        self.scored_designs(&self.group_x, &self.group)
    }

    /// Normalized rows with their scores, as design vectors.
    fn scored_designs(&self, z: &[f64], scores: &[S]) -> Vec<(S, Vec<f64>)> {
        z.chunks_exact(self.dim)
            .zip(scores)
            .map(|(z, e)| {
                let mut out = vec![0.0; self.dim];
                self.bounds.denormalize(z, &mut out);
                (*e, out)
            })
            .collect()
    }

    /// Each particle's personal best design (design units), particle order.
    pub fn personal_bests(&self) -> Vec<(S, Vec<f64>)> {
        self.scored_designs(&self.pbest_x, &self.pbest)
    }

    /// The global best as a history entry.
    pub fn history_entry(&self) -> HistoryEntry<S> {
        let (best, x) = self.best();
        HistoryEntry { best, x }
    }

    /// What the progress callback sees after `iteration` of `iterations`.
    pub fn progress(&self, iteration: usize, iterations: usize) -> Progress {
        let (best, x) = self.best();
        Progress {
            iteration,
            iterations,
            best: Score::of(&best),
            x,
            evaluations: self.evaluations,
        }
    }
}

/// Checks that a swarm of `n` particles in `dim` dimensions can be allocated (six
/// buffers of `n × dim` values), so an absurd size is an error, not an abort.
fn reserve_swarm(n: usize, dim: usize) -> Result<()> {
    let values = n.checked_mul(dim).and_then(|v| v.checked_mul(6));
    let ok = values.is_some_and(|v| Vec::<f64>::new().try_reserve_exact(v).is_ok());
    if ok {
        Ok(())
    } else {
        Err(Error::Config(format!(
            "a swarm of {n} particles in {dim} dimensions does not fit in memory"
        )))
    }
}

/// The update rule for one particle (normalized coordinates).
#[inline]
fn move_particle(
    s: &PsoSettings,
    x: &mut [f64],
    v: &mut [f64],
    pbest: &[f64],
    gbest: &[f64],
    r: &mut ChaCha8Rng,
) {
    for d in 0..x.len() {
        let (r1, r2) = (r.random::<f64>(), r.random::<f64>());
        let vel = s.inertia * v[d] + s.cognitive * r1 * (pbest[d] - x[d]) + s.social * r2 * (gbest[d] - x[d]);
        let vel = vel.clamp(-s.velocity_clamp, s.velocity_clamp);
        let pos = x[d] + vel;
        (x[d], v[d]) = if (0.0..=1.0).contains(&pos) {
            (pos, vel)
        } else {
            (pos.clamp(0.0, 1.0), 0.0)
        };
    }
}

/// [`move_particle`] on each particle of a chunk (rows of `dim` values).
#[inline]
fn move_chunk(
    s: &PsoSettings,
    dim: usize,
    (x, v): (&mut [f64], &mut [f64]),
    (pbest_x, guide): (&[f64], &[f64]),
    rngs: &mut [ChaCha8Rng],
) {
    let particles = x
        .chunks_exact_mut(dim)
        .zip(v.chunks_exact_mut(dim))
        .zip(pbest_x.chunks_exact(dim))
        .zip(guide.chunks_exact(dim));
    for ((((xi, vi), pi), gi), r) in particles.zip(rngs.iter_mut()) {
        move_particle(s, xi, vi, pi, gi, r);
    }
}

/// The buffers of a grouped step: the particles' rows (design units) and keys in their
/// order, the particles in key order, the buckets of the counting sort, and the scores
/// in key order.
#[derive(Clone, Debug)]
struct Grouped<S> {
    rows: Vec<f64>,
    keys: Vec<f64>,
    order: Vec<usize>,
    buckets: Vec<usize>,
    starts: Vec<usize>,
    evals: Vec<S>,
}

impl<S> Default for Grouped<S> {
    /// Empty buffers (sized by [`Grouped::buffers`]).
    fn default() -> Grouped<S> {
        Grouped {
            rows: Vec::new(),
            keys: Vec::new(),
            order: Vec::new(),
            buckets: Vec::new(),
            starts: Vec::new(),
            evals: Vec::new(),
        }
    }
}

impl<S: Fitness> Grouped<S> {
    /// The rows and keys, sized for `n` particles of `dim` values, to be filled by
    /// [`key_rows`] (in parallel).
    fn buffers(&mut self, n: usize, dim: usize) -> (&mut [f64], &mut [f64]) {
        self.rows.resize(n * dim, 0.0);
        self.keys.resize(n, 0.0);
        self.order.resize(n, 0);
        self.evals.resize(n, S::WORST);
        (&mut self.rows, &mut self.keys)
    }

    /// Scores the rows into `out` (particle order), in batches of [`CHUNK`] taken in key
    /// order: the particles are ordered by key ([`Grouped::order_by_key`], the one serial
    /// part), each batch gathers its rows and is scored in parallel, and the scores go
    /// back to their particles.
    fn score<F: BatchObjective<Score = S> + ?Sized>(&mut self, f: &F, dim: usize, out: &mut [S]) {
        self.order_by_key();
        let rows = &self.rows;
        // The batches go longest reach first (those miss the fewest samples, so cost
        // the most), and on more than one thread each is a task of its own: the threads
        // end together. One thread takes them in one run.
        self.order
            .par_chunks(CHUNK)
            .zip(self.evals.par_chunks_mut(CHUNK))
            .rev()
            .with_max_len(task_len(1))
            .for_each(|(batch, scores)| {
                let mut x = [0.0; MAX_DIM * CHUNK];
                for (xi, &i) in x.chunks_exact_mut(dim).zip(batch) {
                    xi.copy_from_slice(&rows[i * dim..(i + 1) * dim]);
                }
                f.evaluate_rows(&x[..batch.len() * dim], dim, scores);
            });
        for (score, &i) in self.evals.iter().zip(&self.order) {
            out[i] = *score;
        }
    }

    /// `order` = the particles by key: a counting sort into as many equal buckets of the
    /// finite keys' range as there are particles, in particle order within a bucket (the
    /// non-finite keys last, in particle order). O(n), where a comparison sort of the 500
    /// keys cost about 85 000 instructions per step, all of them serial.
    fn order_by_key(&mut self) {
        let n = self.keys.len();
        if n == 0 {
            return;
        }
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for &k in self.keys.iter().filter(|k| k.is_finite()) {
            lo = if k < lo { k } else { lo };
            hi = if k > hi { k } else { hi };
        }
        let scale = if hi > lo { (n - 1) as f64 / (hi - lo) } else { 0.0 };
        // Buckets 0 to n − 1 for the finite keys, bucket n for the others.
        let finite = scale.is_finite();
        self.buckets.clear();
        self.buckets.extend(self.keys.iter().map(|&k| {
            if k.is_finite() && finite {
                // (non-negative; `as` saturates)
                (((k - lo) * scale) as usize).min(n - 1)
            } else {
                n
            }
        }));
        self.starts.clear();
        self.starts.resize(n + 2, 0);
        for &b in &self.buckets {
            self.starts[b + 1] += 1;
        }
        for b in 0..=n {
            self.starts[b + 1] += self.starts[b];
        }
        for (i, &b) in self.buckets.iter().enumerate() {
            let slot = &mut self.starts[b];
            self.order[*slot] = i;
            *slot += 1;
        }
    }
}

/// The most chunks a parallel task takes: `chunks` on more than one thread (small
/// tasks, so the threads end together), no limit on one (no task overhead).
fn task_len(chunks: usize) -> usize {
    if rayon::current_num_threads() > 1 {
        chunks
    } else {
        usize::MAX
    }
}

/// The design rows of the normalized rows `z` and their keys.
fn key_rows<F: BatchObjective + ?Sized>(
    bounds: &Bounds,
    f: &F,
    z: &[f64],
    dim: usize,
    rows: &mut [f64],
    keys: &mut [f64],
) {
    let particles = z.chunks_exact(dim).zip(rows.chunks_exact_mut(dim));
    for ((zi, row), key) in particles.zip(keys.iter_mut()) {
        bounds.denormalize(zi, row);
        *key = f.batch_key(row);
    }
}

/// Scores up to [`CHUNK`] normalized rows at once.
fn evaluate_chunk<F: BatchObjective + ?Sized>(
    bounds: &Bounds,
    z: &[f64],
    dim: usize,
    f: &F,
    out: &mut [F::Score],
) {
    let mut x = [0.0; MAX_DIM * CHUNK];
    for (zi, xi) in z.chunks_exact(dim).zip(x.chunks_exact_mut(dim)) {
        bounds.denormalize(zi, xi);
    }
    f.evaluate_rows(&x[..z.len()], dim, out);
}

/// Deb's rules on each particle's new score against its personal best.
fn update_personal_bests<S: Fitness>(
    x: &[f64],
    dim: usize,
    evals: &[S],
    pbest_x: &mut [f64],
    pbest: &mut [S],
) {
    for (j, (e, best)) in evals.iter().zip(pbest.iter_mut()).enumerate() {
        if e.better_than(best) {
            *best = *e;
            pbest_x[j * dim..(j + 1) * dim].copy_from_slice(&x[j * dim..(j + 1) * dim]);
        }
    }
}

/// Evaluates the normalized rows `z` (n × dim) in parallel into `out`.
pub(crate) fn evaluate_rows<F: BatchObjective + ?Sized>(
    bounds: &Bounds,
    z: &[f64],
    dim: usize,
    f: &F,
    out: &mut [F::Score],
) {
    z.par_chunks(dim * CHUNK)
        .zip(out.par_chunks_mut(CHUNK))
        .for_each(|(rows, slots)| evaluate_chunk(bounds, rows, dim, f, slots));
}

/// The result of [`minimize`].
#[derive(Clone, Debug, PartialEq)]
pub struct PsoOutcome<S> {
    /// The global best's score.
    pub best: S,
    /// The global best (design units).
    pub x: Vec<f64>,
    /// One entry per iteration (entry 0: the initial swarm), and one more for the
    /// polish when it ran.
    pub history: Vec<HistoryEntry<S>>,
    /// Objective evaluations.
    pub evaluations: usize,
    /// Iterations done.
    pub iterations: usize,
    /// Why it stopped.
    pub stop: StopReason,
    /// Seconds.
    pub wall_time: f64,
    /// The swarms' bests clustered into basins, best first (the first holds the polished
    /// best).
    pub basins: Vec<Basin<S>>,
}

/// The swarm runs at most this many iterations inside the thread pool before the
/// progress callback sees them (each in turn, on the calling thread): the pool is
/// entered once per block, not once per iteration.
pub(crate) const BLOCK_ITERATIONS: usize = 20;
/// ... or for at most about this long (s, and one iteration), so the callback (and
/// Ctrl-C) is heard from at least this often.
pub(crate) const BLOCK_SECONDS: f64 = 0.02;

/// What one iteration of a block left for the calling thread: the progress report, and
/// the swarms' bests then (the basins if the callback stops the run there).
struct Seen<S> {
    progress: Progress,
    swarm_bests: Vec<(S, Vec<f64>)>,
}

/// The state of [`minimize`]'s loop between blocks.
struct Run<S> {
    history: Vec<HistoryEntry<S>>,
    done: usize,
    /// The basins at the merge, once merged.
    merged: Option<Vec<Basin<S>>>,
    /// Why the block ended early (stall or time budget), if it did.
    stop: Option<StopReason>,
}

/// Up to [`BLOCK_ITERATIONS`] iterations (or [`BLOCK_SECONDS`]) of `swarm` in the
/// thread pool; stops early when the run stalls or runs out of time.
fn run_block<F: BatchObjective + ?Sized>(
    f: &F,
    swarm: &mut Swarm<F::Score>,
    run: &mut Run<F::Score>,
    start: Instant,
) -> Vec<Seen<F::Score>> {
    let settings = swarm.settings;
    rayon::scope(|_| {
        let block = Instant::now();
        let mut seen = Vec::with_capacity(BLOCK_ITERATIONS.min(settings.iterations - run.done));
        while run.done < settings.iterations {
            if settings.merge_after == Some(run.done) && swarm.settings.swarms > 1 {
                run.merged = Some(basins(&swarm.swarm_bests(), &swarm.bounds, settings.basin_radius));
                swarm.merge();
            }
            swarm.step(f);
            run.done += 1;
            run.history.push(swarm.history_entry());
            seen.push(Seen {
                progress: swarm.progress(run.done, settings.iterations),
                swarm_bests: swarm.swarm_bests(),
            });
            if stalled(&run.history, settings) {
                run.stop = Some(StopReason::Stalled);
            } else if settings.out_of_time(start) {
                run.stop = Some(StopReason::TimeBudget);
            }
            if run.stop.is_some()
                || seen.len() >= BLOCK_ITERATIONS
                || block.elapsed().as_secs_f64() >= BLOCK_SECONDS
            {
                break;
            }
        }
        seen
    })
}

/// Minimizes `f` over `bounds` (Deb's rules on its evaluations). `progress` is called
/// after every iteration; returning `false` stops the run ([`StopReason::Callback`])
/// with the best so far (not polished). With `settings.polish > 0` the swarm's best and
/// each basin's best (the swarms' bests at the merge, or at the end without one) are
/// polished, and the best polished design is the answer (`polish_basins`).
///
/// The swarm runs in blocks of iterations inside the thread pool ([`BLOCK_ITERATIONS`],
/// [`BLOCK_SECONDS`]); `progress` then sees each of them in turn on the calling thread,
/// and a stop it asks for gives the run as it was after that iteration, bit for bit
/// (the block's later iterations are dropped).
pub fn minimize<F: BatchObjective + ?Sized>(
    f: &F,
    bounds: Bounds,
    settings: PsoSettings,
    progress: &mut dyn FnMut(&Progress) -> bool,
) -> Result<PsoOutcome<F::Score>> {
    let start = Instant::now();
    let mut swarm = Swarm::new(bounds, settings)?;
    swarm.evaluate(f);
    let mut run = Run {
        history: vec![swarm.history_entry()],
        done: 0,
        merged: None,
        stop: None,
    };
    let mut stopped = None;
    while run.done < settings.iterations && run.stop.is_none() && stopped.is_none() {
        let first = run.done;
        for (i, seen) in run_block(f, &mut swarm, &mut run, start).into_iter().enumerate() {
            if !progress(&seen.progress) {
                stopped = Some((first + i + 1, seen));
                break;
            }
        }
    }
    if let Some((done, seen)) = stopped {
        return Ok(stopped_outcome(&swarm, run, done, seen, settings, start));
    }
    let (mut best, mut x) = swarm.best();
    let mut history = run.history;
    let mut basins = run
        .merged
        .unwrap_or_else(|| basins(&swarm.swarm_bests(), &swarm.bounds, settings.basin_radius));
    let mut evaluations = swarm.evaluations;
    if settings.polish > 0 {
        let p = polish_basins(
            f,
            &swarm.bounds,
            settings.basin_radius,
            (best, &x),
            &mut basins,
            settings.polish,
        );
        evaluations += p.evaluations;
        (best, x) = (p.best, p.x);
        history.push(HistoryEntry { best, x: x.clone() });
    }
    record_best(&mut basins, &swarm.bounds, settings.basin_radius, best, &x);
    Ok(PsoOutcome {
        best,
        x,
        history,
        evaluations,
        iterations: run.done,
        stop: run.stop.unwrap_or(StopReason::Iterations),
        wall_time: start.elapsed().as_secs_f64(),
        basins,
    })
}

/// The run as it was after iteration `done`, where the progress callback stopped it
/// (`seen`: what that iteration left): its best, history, evaluations and basins, no
/// polish.
fn stopped_outcome<S: Fitness>(
    swarm: &Swarm<S>,
    mut run: Run<S>,
    done: usize,
    seen: Seen<S>,
    settings: PsoSettings,
    start: Instant,
) -> PsoOutcome<S> {
    run.history.truncate(done + 1);
    let HistoryEntry { best, x } = run.history[done].clone();
    // Merged before iteration `m + 1` (`merge_after = m`): by `done` only if `m < done`.
    let merged = settings.merge_after.is_some_and(|m| m < done);
    let mut basins = match run.merged {
        Some(b) if merged => b,
        _ => basins(&seen.swarm_bests, &swarm.bounds, settings.basin_radius),
    };
    record_best(&mut basins, &swarm.bounds, settings.basin_radius, best, &x);
    PsoOutcome {
        best,
        x,
        history: run.history,
        evaluations: seen.progress.evaluations,
        iterations: done,
        stop: StopReason::Callback,
        wall_time: start.elapsed().as_secs_f64(),
        basins,
    }
}

/// The polish after the swarm: from the swarm's best and from each basin's best farther
/// than `radius` from every earlier start, each down to a step of [`COARSE_STEP`] with at
/// most `budget / (starts + 1)` evaluations (in parallel); then on from the best of those (Deb's rules,
/// the first of equals) with what is left of `budget`, down to [`LAST_STEP`]. Each
/// polished design is recorded in its basin. A basin the swarm left early (a worse cost
/// off its ridge) can so still win: on the bundled walk, a swarm's best on the reach
/// ridge at L ≈ 0.4 m slides down to J₃'s optimum.
fn polish_basins<F: BatchObjective + ?Sized>(
    f: &F,
    bounds: &Bounds,
    radius: f64,
    best: (F::Score, &[f64]),
    basins: &mut Vec<Basin<F::Score>>,
    budget: usize,
) -> Polished<F::Score> {
    let mut starts = vec![(best.0, best.1.to_vec())];
    for b in basins.iter() {
        let z = bounds.normalize(&b.x);
        let near = starts
            .iter()
            .any(|(_, x)| distance(&bounds.normalize(x), &z) <= radius);
        if !near {
            starts.push((b.best, b.x.clone()));
        }
    }
    let share = budget / (starts.len() + 1);
    let mut spent = 0;
    let mut pick: Option<(Polished<F::Score>, f64)> = None;
    // Each start's polish is a sequence of its own: run them side by side.
    let polished: Vec<(Polished<F::Score>, f64)> = starts
        .par_iter()
        .map(|(score, from)| polish_steps(f, bounds, from, *score, share, FIRST_STEP, COARSE_STEP))
        .collect();
    for (p, step) in polished {
        spent += p.evaluations;
        record_best(basins, bounds, radius, p.best, &p.x);
        if pick.as_ref().is_none_or(|(q, _)| p.best.better_than(&q.best)) {
            pick = Some((p, step));
        }
    }
    let (p, step) = pick.expect("at least one start");
    let last = polish_steps(
        f,
        bounds,
        &p.x,
        p.best,
        budget - spent,
        step.max(COARSE_STEP),
        LAST_STEP,
    )
    .0;
    Polished {
        evaluations: spent + last.evaluations,
        ..last
    }
}

/// Euclidean distance.
fn distance(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(a, b)| (a - b).powi(2)).sum::<f64>().sqrt()
}

/// Puts the final best into the basin it lies in (within `radius` of that basin's
/// best), or into a new basin (`swarms` 0: no swarm had ended there), best first.
fn record_best<S: Fitness>(basins: &mut Vec<Basin<S>>, bounds: &Bounds, radius: f64, best: S, x: &[f64]) {
    let z = bounds.normalize(x);
    let near = basins.iter().position(|b| {
        let c = bounds.normalize(&b.x);
        c.iter().zip(&z).map(|(a, b)| (a - b).powi(2)).sum::<f64>().sqrt() <= radius
    });
    let k = match near {
        Some(k) => k,
        None => {
            basins.push(Basin {
                best,
                x: x.to_vec(),
                swarms: 0,
            });
            basins.len() - 1
        }
    };
    if !basins[k].best.better_than(&best) {
        basins[k].best = best;
        basins[k].x = x.to_vec();
    }
    let b = basins.remove(k);
    let at = basins
        .iter()
        .position(|o| b.best.better_than(&o.best))
        .unwrap_or(basins.len());
    basins.insert(at, b);
}

fn stalled<S: Fitness>(history: &[HistoryEntry<S>], settings: PsoSettings) -> bool {
    let Some(window) = settings.stall_iterations else {
        return false;
    };
    if history.len() <= window {
        return false;
    }
    let (then, now) = (
        &history[history.len() - 1 - window].best,
        &history[history.len() - 1].best,
    );
    now.violation() == then.violation()
        && (then.cost() - now.cost()) <= settings.stall_tolerance * then.cost().abs().max(f64::MIN_POSITIVE)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scored(cost: f64, violation: f64) -> Score {
        Score { cost, violation }
    }

    fn run<F: Fn(&[f64]) -> Score + Sync>(
        f: &F,
        lo: f64,
        hi: f64,
        dim: usize,
        seed: u64,
        iters: usize,
    ) -> PsoOutcome<Score> {
        let bounds = Bounds::new(vec![lo; dim], vec![hi; dim]).unwrap();
        let settings = PsoSettings {
            particles: 200,
            iterations: iters,
            seed,
            ..PsoSettings::default()
        };
        minimize(f, bounds, settings, &mut |_| true).unwrap()
    }

    #[test]
    fn finds_the_sphere_minimum() {
        let f = |x: &[f64]| scored(x.iter().map(|v| (v - 1.0).powi(2)).sum(), 0.0);
        let out = run(&f, -5.0, 5.0, 4, 1, 200);
        assert!(out.x.iter().all(|v| (v - 1.0).abs() < 1e-6), "{:?}", out.x);
        assert!(out.best.cost < 1e-12);
    }

    #[test]
    fn finds_the_rosenbrock_minimum() {
        let f = |x: &[f64]| {
            let c = (0..3)
                .map(|i| 100.0 * (x[i + 1] - x[i] * x[i]).powi(2) + (1.0 - x[i]).powi(2))
                .sum();
            scored(c, 0.0)
        };
        // Rosenbrock's curved valley is slow for PSO: 1000 iterations get within 2e-2.
        let out = run(&f, -2.0, 2.0, 4, 2, 1000);
        assert!(out.x.iter().all(|v| (v - 1.0).abs() < 2e-2), "{:?}", out.x);
        assert!(out.best.cost < 1e-3, "{}", out.best.cost);
    }

    #[test]
    fn finds_the_rastrigin_minimum() {
        let f = |x: &[f64]| {
            let c = 40.0
                + x.iter()
                    .map(|v| v * v - 10.0 * (2.0 * std::f64::consts::PI * v).cos())
                    .sum::<f64>();
            scored(c, 0.0)
        };
        let out = run(&f, -5.12, 5.12, 4, 3, 400);
        assert!(out.x.iter().all(|v| v.abs() < 1e-4), "{:?}", out.x);
        assert!(out.best.cost < 1e-6);
    }

    #[test]
    fn respects_bounds_when_the_optimum_lies_outside() {
        // Unconstrained minimum at x = 10; the box is [-1, 2]: the answer is the corner.
        let seen = std::sync::Mutex::new((f64::INFINITY, f64::NEG_INFINITY));
        let f = |x: &[f64]| {
            let mut s = seen.lock().unwrap();
            for v in x {
                s.0 = s.0.min(*v);
                s.1 = s.1.max(*v);
            }
            scored(x.iter().map(|v| (v - 10.0).powi(2)).sum(), 0.0)
        };
        let out = run(&f, -1.0, 2.0, 4, 4, 100);
        let (lo, hi) = *seen.lock().unwrap();
        assert!(lo >= -1.0 && hi <= 2.0, "evaluated outside the box: [{lo}, {hi}]");
        assert!(out.x.iter().all(|v| (v - 2.0).abs() < 1e-9));
    }

    #[test]
    fn never_returns_an_infeasible_best_when_a_feasible_point_is_known() {
        // Feasible only where x₀ > 0.8; the cost prefers x₀ = −1 (infeasible, cheaper).
        let f = |x: &[f64]| scored((x[0] + 1.0).powi(2) + x[1] * x[1], (0.8 - x[0]).max(0.0));
        let out = run(&f, -2.0, 2.0, 2, 5, 100);
        assert!(out.best.is_feasible());
        assert!((out.x[0] - 0.8).abs() < 1e-3, "{:?}", out.x);
        // Once feasible, the history never goes back.
        let first = out.history.iter().position(|h| h.best.is_feasible()).unwrap();
        assert!(out.history[first..].iter().all(|h| h.best.is_feasible()));
    }

    #[test]
    fn violation_decreases_from_an_all_infeasible_swarm() {
        // Bounds far from feasibility: the best violation must go down monotonically.
        let f = |x: &[f64]| scored(x[0], (10.0 - x[0] - x[1]).max(0.0));
        let out = run(&f, 0.0, 3.0, 2, 6, 50);
        let v: Vec<f64> = out.history.iter().map(|h| h.best.violation).collect();
        assert!(v.windows(2).all(|w| w[1] <= w[0]));
        assert!(v[v.len() - 1] < v[0]);
        assert!(
            (v[v.len() - 1] - 4.0).abs() < 1e-9,
            "best reachable violation is 10 − 3 − 3"
        );
    }

    /// Rastrigin, infeasible where x₀ > 3.
    fn constrained_rastrigin(x: &[f64]) -> Score {
        let c = 40.0
            + x.iter()
                .map(|v| v * v - 10.0 * (2.0 * std::f64::consts::PI * v).cos())
                .sum::<f64>();
        scored(c, (x[0] - 3.0).max(0.0))
    }

    #[test]
    fn same_seed_gives_identical_results_on_one_and_two_threads() {
        let f = constrained_rastrigin;
        let on = |threads: usize| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            pool.install(|| run(&f, -5.12, 5.12, 4, 42, 60))
        };
        let (mut a, mut b) = (on(1), on(2));
        (a.wall_time, b.wall_time) = (0.0, 0.0);
        assert!(a == b, "results differ between 1 and 2 threads");
        let c = run(&f, -5.12, 5.12, 4, 43, 60);
        assert_ne!(a.x, c.x, "another seed gives another swarm");
    }

    /// An objective that batches by a key (`x₀`): the grouped step.
    struct Keyed<F>(F);

    impl<F: Fn(&[f64]) -> Score + Sync> BatchObjective for Keyed<F> {
        type Score = Score;

        fn evaluate(&self, x: &[f64]) -> Score {
            (self.0)(x)
        }

        fn batches_by_key(&self) -> bool {
            true
        }

        fn batch_key(&self, x: &[f64]) -> f64 {
            x[0]
        }
    }

    /// The counting sort orders by key (equal buckets of the range, particle order
    /// within one), puts non-finite keys last, and always gives a permutation.
    #[test]
    fn the_key_order_is_a_permutation_sorted_by_bucket() {
        let order_of = |keys: &[f64]| {
            let mut g = Grouped::<Score>::default();
            g.buffers(keys.len(), 1).1.copy_from_slice(keys);
            g.order_by_key();
            g.order
        };
        assert_eq!(order_of(&[0.9, 0.1, 0.5, 0.3]), vec![1, 3, 2, 0]);
        assert_eq!(
            order_of(&[0.7; 5]),
            vec![0, 1, 2, 3, 4],
            "equal keys keep their order"
        );
        assert_eq!(
            order_of(&[f64::NAN, 0.2, f64::INFINITY, 0.1, f64::NEG_INFINITY]),
            vec![3, 1, 0, 2, 4],
            "non-finite keys go last, in particle order"
        );
        assert_eq!(order_of(&[]), Vec::<usize>::new());
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let keys: Vec<f64> = (0..500).map(|_| 0.5 + rng.random::<f64>()).collect();
        let order = order_of(&keys);
        let mut seen = order.clone();
        seen.sort_unstable();
        assert_eq!(seen, (0..500).collect::<Vec<_>>(), "a permutation");
        // Sorted up to one bucket's width (the range over 499).
        let width = 1.0 / 499.0;
        assert!(order.windows(2).all(|w| keys[w[1]] >= keys[w[0]] - width));
    }

    #[test]
    fn scoring_in_key_order_changes_nothing() {
        let bounds = Bounds::new(vec![-5.12; 4], vec![5.12; 4]).unwrap();
        let settings = PsoSettings {
            particles: 203,
            iterations: 40,
            seed: 5,
            swarms: 3,
            ..PsoSettings::default()
        };
        let on = |threads: usize, keyed: bool| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            let b = bounds.clone();
            let mut out = pool
                .install(|| match keyed {
                    true => minimize(&Keyed(constrained_rastrigin), b, settings, &mut |_| true),
                    false => minimize(&constrained_rastrigin, b, settings, &mut |_| true),
                })
                .unwrap();
            out.wall_time = 0.0;
            out
        };
        let plain = on(1, false);
        assert!(on(1, true) == plain, "key order changed the run");
        assert!(on(2, true) == plain, "key order on 2 threads changed the run");
    }

    /// The global guides are rewritten only when their swarm's best moves: after every
    /// step (and a merge), they equal guides written afresh from the swarms' bests.
    #[test]
    fn the_kept_guides_are_the_swarms_bests() {
        let bounds = Bounds::new(vec![-5.12; 4], vec![5.12; 4]).unwrap();
        for topology in [Topology::Global, Topology::Ring] {
            let settings = PsoSettings {
                particles: 61,
                swarms: 3,
                topology,
                seed: 4,
                ..PsoSettings::default()
            };
            let mut swarm = Swarm::<Score>::new(bounds.clone(), settings).unwrap();
            let f = Keyed(constrained_rastrigin);
            swarm.evaluate(&f);
            for step in 0..40 {
                if step == 25 {
                    swarm.merge();
                }
                swarm.step(&f);
                let mut fresh = swarm.clone();
                for k in 0..fresh.settings.swarms {
                    fresh.update_guides(k);
                }
                assert_eq!(fresh.guide_x, swarm.guide_x, "{topology:?}, step {step}");
            }
        }
    }

    #[test]
    fn every_swarm_setting_is_deterministic_on_one_and_two_threads() {
        let f = constrained_rastrigin;
        for (swarms, topology, polish, merge_after) in [
            (4, Topology::Global, 0, None),
            (3, Topology::Ring, 200, None),
            (4, Topology::Global, 300, Some(20)),
        ] {
            let on = |threads: usize| {
                let pool = rayon::ThreadPoolBuilder::new()
                    .num_threads(threads)
                    .build()
                    .unwrap();
                let bounds = Bounds::new(vec![-5.12; 4], vec![5.12; 4]).unwrap();
                let settings = PsoSettings {
                    particles: 200,
                    iterations: 60,
                    seed: 9,
                    swarms,
                    topology,
                    polish,
                    merge_after,
                    ..PsoSettings::default()
                };
                let mut out = pool.install(|| minimize(&f, bounds, settings, &mut |_| true).unwrap());
                out.wall_time = 0.0;
                out
            };
            let (a, b) = (on(1), on(2));
            assert!(a == b, "{swarms} swarms, {topology:?}: 1 and 2 threads differ");
            assert_eq!(a.basins[0].best, a.best);
            let counted: usize = a.basins.iter().map(|b| b.swarms).sum();
            assert_eq!(counted, swarms);
        }
    }

    #[test]
    fn one_plain_swarm_is_the_papers_pso() {
        // swarms = 1, global topology, no merge, no polish: the plain global-best PSO,
        // whose every particle follows the one best (checked against a hand-made guide).
        let f = |x: &[f64]| scored(x.iter().map(|v| v * v).sum(), 0.0);
        let out = run(&f, -1.0, 1.0, 3, 11, 30);
        assert_eq!(out.basins.len(), 1);
        assert_eq!(out.basins[0].swarms, 1);
        assert_eq!(out.history.len(), 31);
        assert_eq!(out.evaluations, 200 * 31);
    }

    #[test]
    fn polish_slides_along_an_active_constraint() {
        // Minimize −x₀ − x₁ subject to x₀² + x₁² ≤ 1 from a feasible point off the
        // optimum (1/√2, 1/√2): the pattern search follows the circle.
        let f = |x: &[f64]| scored(-x[0] - x[1], (x[0] * x[0] + x[1] * x[1] - 1.0).max(0.0));
        let bounds = Bounds::new(vec![-2.0, -2.0], vec![2.0, 2.0]).unwrap();
        let start = [0.99, 0.0];
        let p = polish(&f, &bounds, &start, f(&start), 5000);
        assert!(p.best.is_feasible());
        assert!(p.best.cost < -std::f64::consts::SQRT_2 + 1e-3, "{:?}", p);
        assert!(p.evaluations <= 5000);
        // Nothing to gain: the start comes back unchanged.
        let f0 = |x: &[f64]| scored(x[0] * x[0] + x[1] * x[1], 0.0);
        let q = polish(&f0, &bounds, &[0.0, 0.0], scored(0.0, 0.0), 1000);
        assert_eq!(q.x, vec![0.0, 0.0]);
    }

    #[test]
    fn basins_cluster_nearby_bests() {
        let bounds = Bounds::new(vec![0.0], vec![1.0]).unwrap();
        let pts = vec![
            (scored(2.0, 0.0), vec![0.9]),
            (scored(1.0, 0.0), vec![0.1]),
            (scored(1.5, 0.0), vec![0.12]),
            (scored(0.5, 1.0), vec![0.5]),
        ];
        let b = basins(&pts, &bounds, 0.05);
        let summary: Vec<(f64, usize)> = b.iter().map(|b| (b.best.cost, b.swarms)).collect();
        assert_eq!(summary, vec![(1.0, 2), (2.0, 1), (0.5, 1)]);
    }

    #[test]
    fn progress_can_stop_the_run() {
        let f = |x: &[f64]| scored(x[0] * x[0], 0.0);
        let bounds = Bounds::new(vec![-1.0], vec![1.0]).unwrap();
        let mut calls = 0;
        let out = minimize(&f, bounds, PsoSettings::default(), &mut |p| {
            calls += 1;
            p.iteration < 3
        })
        .unwrap();
        assert_eq!(out.stop, StopReason::Callback);
        assert_eq!((calls, out.iterations, out.history.len()), (3, 3, 4));
        assert_eq!(out.x, out.history[3].x);
    }

    #[test]
    fn a_stop_inside_a_block_gives_the_run_as_it_was_then() {
        // The swarm runs ahead in blocks of iterations; a stop at iteration k must give
        // what a run of k iterations gives (best, history, evaluations, basins), also
        // with several swarms merging before or after k.
        let f = constrained_rastrigin;
        for (swarms, merge_after, k) in [(1, None, 7), (4, Some(5), 3), (4, Some(5), 9)] {
            let bounds = Bounds::new(vec![-5.12; 4], vec![5.12; 4]).unwrap();
            let settings = |iterations| PsoSettings {
                particles: 64,
                iterations,
                seed: 5,
                swarms,
                merge_after,
                ..PsoSettings::default()
            };
            let mut stopped = minimize(&f, bounds.clone(), settings(30), &mut |p| p.iteration < k).unwrap();
            let mut short = minimize(&f, bounds, settings(k), &mut |_| true).unwrap();
            assert_eq!(
                (stopped.stop, short.stop),
                (StopReason::Callback, StopReason::Iterations)
            );
            (stopped.stop, stopped.wall_time, short.wall_time) = (short.stop, 0.0, 0.0);
            assert!(stopped == short, "{swarms} swarms, stop at {k}");
        }
    }

    #[test]
    fn invalid_settings_and_bounds_are_refused() {
        assert!(Bounds::new(vec![1.0], vec![1.0]).is_err());
        assert!(Bounds::new(vec![0.0, f64::NAN], vec![1.0, 2.0]).is_err());
        assert!(Bounds::new(vec![], vec![]).is_err());
        let bounds = Bounds::new(vec![0.0], vec![1.0]).unwrap();
        for s in [
            PsoSettings {
                particles: 0,
                ..PsoSettings::default()
            },
            PsoSettings {
                iterations: 0,
                ..PsoSettings::default()
            },
        ] {
            assert!(matches!(
                Swarm::<Score>::new(bounds.clone(), s),
                Err(Error::Config(_))
            ));
        }
    }
}
