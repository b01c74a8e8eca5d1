//! The paper's three design-optimization strategies (docs/model.md §11, paper §4), on the
//! fast path of [`augmented`](crate::augmented).
//!
//! 1. **Per sample**: a PSO on J₁ at each window sample in turn, for a few iterations
//!    each, the swarm carried from one sample to the next with its personal bests
//!    re-scored on the new sample. With `polish > 0` the optima are then refined: each
//!    sample takes the best of all the samples' optima on its J₁ (they are shared),
//!    and the [`POLISHED_OPTIMA`] best of them on the window are polished on their own
//!    sample's J₁ ([`polish_reaching`], `polish` evaluations in all). Gives one
//!    optimum per sample, their mean, and a representative: the per-sample optimum best
//!    over the whole window by Deb's rules on (violation, J₂). The time budget covers
//!    the whole run: when it is used up the run stops after the current iteration, with
//!    the optima of the samples reached (refined; not when the callback stopped it).
//!    The swarm runs blocks of up to 20 iterations (or about 20 ms) inside the thread
//!    pool, and the progress callback then sees each of them in turn on the calling
//!    thread; a stop it asks for gives the run as it was after that iteration, bit for
//!    bit (the block's later iterations are dropped).
//! 2. **Whole gait**: one PSO on J₂ over the window.
//! 3. **Human model in the loop (HMIL)**: one PSO on J₃ over the window.

use std::time::Instant;

use crate::augmented::{Precompute, SampleContext};
use crate::cost::{evaluate, CostSpec, Evaluation, Objective as CostObjective};
use crate::cost_batch;
use crate::error::{Error, Result};
use crate::polish::polish_reaching;
use crate::pso::{
    basins, minimize, Basin, BatchObjective, Bounds, HistoryEntry, Polished, Progress, PsoSettings,
    StopReason, Swarm, BLOCK_ITERATIONS, BLOCK_SECONDS, CHUNK, FIRST_STEP, LAST_STEP,
};
use crate::robot::Design;
use crate::simd::LANES;
use rayon::prelude::*;

/// Which strategy to run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Strategy {
    /// Strategy 1, with this many PSO iterations per sample.
    PerSample {
        /// PSO iterations at each window sample.
        iterations_per_sample: usize,
    },
    /// Strategy 2 (J₂).
    WholeGait,
    /// Strategy 3 (J₃).
    Hmil,
}

impl Strategy {
    /// The cost a strategy minimizes.
    pub fn objective(self) -> CostObjective {
        match self {
            Strategy::Hmil => CostObjective::HumanInTheLoop,
            _ => CostObjective::ForceAndTorque,
        }
    }
}

/// Strategy 1's extra outputs.
#[derive(Clone, Debug, PartialEq)]
pub struct PerSampleOutcome {
    /// The optimum found at each window sample (refined, when `polish > 0`), scored by
    /// J₁ at that sample (only the samples reached when the time budget stopped the
    /// run).
    pub optima: Vec<(Evaluation, Vec<f64>)>,
    /// The mean of the optima, scored by J₂ over the window.
    pub mean: (Evaluation, Vec<f64>),
    /// Index (into `optima`) of the representative set, and its J₂ score.
    pub representative: usize,
    /// The representative's J₂ score.
    pub representative_eval: Evaluation,
    /// Standard deviation of each design variable over the optima.
    pub spread: Vec<f64>,
}

/// What every strategy returns.
#[derive(Clone, Debug, PartialEq)]
pub struct StrategyResult {
    /// The chosen design vector (design units; θopt in rad).
    pub x: Vec<f64>,
    /// Its score on the strategy's window cost (J₂ for strategies 1 and 2, J₃ for HMIL).
    pub best: Evaluation,
    /// Best so far after each iteration (strategy 1: each iteration at each sample).
    pub history: Vec<HistoryEntry<Evaluation>>,
    /// Objective evaluations.
    pub evaluations: usize,
    /// Iterations done.
    pub iterations: usize,
    /// Why the run stopped.
    pub stop: StopReason,
    /// Seconds.
    pub wall_time: f64,
    /// Strategy 1's extra outputs.
    pub per_sample: Option<PerSampleOutcome>,
    /// What the search saw, best first: strategies 2 and 3, the swarms' bests clustered
    /// by design distance (`swarms` counts the swarms that ended in each); strategy 1,
    /// the per-sample optima clustered, scored on the window (`swarms` counts samples).
    pub basins: Vec<Basin<Evaluation>>,
}

/// Scores design vectors over a window with a cost spec (an invalid vector scores
/// worst); batches of designs go through [`cost_batch`] (SIMD, bit-identical).
pub struct DesignObjective<'a> {
    /// The precompute.
    pub pre: &'a Precompute,
    /// The window's samples.
    pub window: &'a [SampleContext],
    /// The cost.
    pub spec: &'a CostSpec,
}

// The swarm hands the batched cost whole SIMD batches.
const _: () = assert!(CHUNK % LANES == 0);

impl BatchObjective for DesignObjective<'_> {
    type Score = Evaluation;

    fn evaluate(&self, x: &[f64]) -> Evaluation {
        match Design::from_vector(x) {
            Ok(d) => evaluate(self.pre, self.window, &d, self.spec),
            Err(_) => Evaluation::WORST,
        }
    }

    fn evaluate_rows(&self, rows: &[f64], dim: usize, out: &mut [Evaluation]) {
        // On the stack (no allocation per batch: strategy 1 scores one sample per call).
        let mut designs = [Design::new(0.0, 0.0, 0.0, 0.0); CHUNK];
        for (rows, out) in rows.chunks(CHUNK * dim.max(1)).zip(out.chunks_mut(CHUNK)) {
            let n = rows.len() / dim.max(1);
            let parsed = rows
                .chunks_exact(dim.max(1))
                .zip(designs.iter_mut())
                .try_for_each(|(x, d)| Design::from_vector(x).map(|x| *d = x));
            match parsed {
                Ok(()) => cost_batch::evaluate_many(self.pre, self.window, &designs[..n], self.spec, out),
                Err(_) => out.iter_mut().for_each(|o| *o = Evaluation::WORST),
            }
        }
    }

    /// Yes: the batched cost skips a sample where no lane reaches, and designs of a
    /// similar reach miss the same samples (docs/model.md §10, "Scoring order").
    fn batches_by_key(&self) -> bool {
        true
    }

    /// `L + r`, the reach (`x₀ = L`, `x₁ = r`, as [`Design::from_vector`] reads them).
    fn batch_key(&self, x: &[f64]) -> f64 {
        x[0] + x[1]
    }
}

/// The objective of `spec` over `window`.
pub fn objective<'a>(
    pre: &'a Precompute,
    window: &'a [SampleContext],
    spec: &'a CostSpec,
) -> DesignObjective<'a> {
    DesignObjective { pre, window, spec }
}

/// Runs `strategy` on the window samples `window` (indices into `pre.samples`).
/// `spec.objective` is set from the strategy; `progress` may stop the run.
pub fn run(
    pre: &Precompute,
    window: &[usize],
    strategy: Strategy,
    mut spec: CostSpec,
    bounds: Bounds,
    settings: PsoSettings,
    progress: &mut dyn FnMut(&Progress) -> bool,
) -> Result<StrategyResult> {
    spec.objective = strategy.objective();
    spec.validate()?;
    if bounds.dim() != 4 && bounds.dim() != 7 {
        return Err(Error::Config(format!(
            "design bounds need 4 variables (L, r, R, theta_opt) or 7 (+ O dx, O dy, E dx), got {}",
            bounds.dim()
        )));
    }
    pre.check_offsets(bounds.dim() == 7)?;
    let samples = window_samples(pre, window)?;
    match strategy {
        Strategy::PerSample {
            iterations_per_sample,
        } => per_sample(
            pre,
            &samples,
            spec,
            bounds,
            settings,
            iterations_per_sample,
            progress,
        ),
        _ => {
            let f = objective(pre, &samples, &spec);
            let out = minimize(&f, bounds, settings, progress)?;
            Ok(StrategyResult {
                x: out.x,
                best: out.best,
                history: out.history,
                evaluations: out.evaluations,
                iterations: out.iterations,
                stop: out.stop,
                wall_time: out.wall_time,
                per_sample: None,
                basins: out.basins,
            })
        }
    }
}

/// Copies the window's samples contiguously (cache-friendly for the hot loop).
pub fn window_samples(pre: &Precompute, window: &[usize]) -> Result<Vec<SampleContext>> {
    if window.is_empty() {
        return Err(Error::Config("the optimization window has no samples".into()));
    }
    window
        .iter()
        .map(|&k| {
            pre.samples.get(k).cloned().ok_or_else(|| {
                Error::Config(format!(
                    "window sample {k} is out of range (trial has {} samples)",
                    pre.samples.len()
                ))
            })
        })
        .collect()
}

fn per_sample(
    pre: &Precompute,
    samples: &[SampleContext],
    spec: CostSpec,
    bounds: Bounds,
    settings: PsoSettings,
    iterations_per_sample: usize,
    progress: &mut dyn FnMut(&Progress) -> bool,
) -> Result<StrategyResult> {
    if iterations_per_sample < 1 {
        return Err(Error::Config("iterations_per_sample must be ≥ 1".into()));
    }
    let start = Instant::now();
    let mut swarm = Swarm::new(bounds, settings)?;
    let total = samples.len().checked_mul(iterations_per_sample).ok_or_else(|| {
        Error::Config(format!(
            "{} samples × {iterations_per_sample} iterations per sample overflows",
            samples.len()
        ))
    })?;
    let mut history = Vec::new();
    let mut optima = Vec::with_capacity(samples.len());
    let mut done = 0;
    let mut stop = StopReason::Iterations;
    let mut evaluations_at_stop = None;
    for k in 0..samples.len() {
        let f = objective(pre, &samples[k..k + 1], &spec);
        let mut left = iterations_per_sample;
        let mut optimum = None;
        while left > 0 && stop == StopReason::Iterations {
            // A block of the sample's iterations runs inside the thread pool, with no
            // hand-over between the calling thread and the pool at each iteration; the
            // progress callback (which may not leave the calling thread) then sees each
            // of them in turn, and a stop it asks for takes the run as it was then.
            let (first, fresh) = (done, left == iterations_per_sample);
            let (seen, out_of_time) = rayon::scope(|_| {
                if fresh && k == 0 {
                    swarm.evaluate(&f);
                } else if fresh {
                    swarm.reevaluate_personal_bests(&f);
                }
                let block = Instant::now();
                let mut seen = Vec::with_capacity(left.min(BLOCK_ITERATIONS));
                let mut done = first;
                while seen.len() < left {
                    if settings.merge_after == Some(done) && settings.swarms > 1 {
                        // The forgotten personal bests become the positions, scored anew
                        // on this sample (their last scores may be the previous sample's).
                        swarm.merge();
                        swarm.reevaluate_personal_bests(&f);
                    }
                    swarm.step(&f);
                    done += 1;
                    seen.push((swarm.history_entry(), swarm.progress(done, total)));
                    if settings.out_of_time(start) {
                        return (seen, true);
                    }
                    if seen.len() >= BLOCK_ITERATIONS || block.elapsed().as_secs_f64() >= BLOCK_SECONDS {
                        break;
                    }
                }
                (seen, false)
            });
            left -= seen.len();
            for (entry, p) in seen {
                done += 1;
                let go_on = progress(&p);
                if !go_on {
                    // The run as it was after this iteration (the swarm's later
                    // iterations in the block are dropped).
                    stop = StopReason::Callback;
                    optimum = Some((entry.best, entry.x.clone()));
                    evaluations_at_stop = Some(p.evaluations);
                }
                history.push(entry);
                if !go_on {
                    break;
                }
            }
            if stop == StopReason::Iterations && out_of_time {
                stop = StopReason::TimeBudget;
            }
        }
        optima.push(optimum.unwrap_or_else(|| swarm.best()));
        if stop != StopReason::Iterations {
            break;
        }
    }
    // The refinement (docs/model.md §11): the optima shared among the samples, then the
    // best of them on the window polished on their own sample.
    let mut extra = 0;
    let refine = settings.polish > 0 && stop != StopReason::Callback;
    if refine {
        extra += share_optima(pre, samples, &spec, &mut optima);
    }
    let whole = objective(pre, samples, &spec);
    let mut scored = score_on_window(&whole, &optima);
    extra += scored.len();
    if refine {
        extra += polish_best_optima(
            pre,
            samples,
            &spec,
            &swarm.bounds,
            &mut optima,
            &mut scored,
            settings.polish,
        );
    }
    let representative = (0..scored.len())
        .reduce(|best, i| {
            if scored[i].better_than(&scored[best]) {
                i
            } else {
                best
            }
        })
        .expect("window is not empty");
    let mean_x = mean(optima.iter().map(|(_, x)| x.as_slice()));
    let seen: Vec<(Evaluation, Vec<f64>)> = scored
        .iter()
        .zip(&optima)
        .map(|(e, (_, x))| (*e, x.clone()))
        .collect();
    let basins = basins(&seen, &swarm.bounds, settings.basin_radius);
    let outcome = PerSampleOutcome {
        mean: (whole.evaluate(&mean_x), mean_x.clone()),
        spread: spread(optima.iter().map(|(_, x)| x.as_slice()), &mean_x),
        representative,
        representative_eval: scored[representative],
        optima,
    };
    Ok(StrategyResult {
        x: outcome.optima[representative].1.clone(),
        best: scored[representative],
        history,
        evaluations: evaluations_at_stop.unwrap_or(swarm.evaluations) + extra + 1,
        iterations: done,
        stop,
        wall_time: start.elapsed().as_secs_f64(),
        per_sample: Some(outcome),
        basins,
    })
}

/// How many of strategy 1's per-sample optima, the best on the window, are polished.
pub const POLISHED_OPTIMA: usize = 2;
/// How many times a restoration of strategy 1's polish may double its reach
/// ([`polish_reaching`]): up to 8 steps. J₁'s optimum at the sample that gives the
/// representative on the bundled walk lies on LL₁ = 0.20 m at a slope of 3.2 in (L,
/// θopt) (normalized), beyond the 2 steps of the plain polish, which stalls there.
pub const REACH_DOUBLINGS: usize = 2;

/// Each per-sample optimum scored on the whole window (in parallel, sample order).
fn score_on_window(whole: &DesignObjective<'_>, optima: &[(Evaluation, Vec<f64>)]) -> Vec<Evaluation> {
    optima.par_iter().map(|(_, x)| whole.evaluate(x)).collect()
}

/// The optima shared among the samples (a warm start of each from the others): each
/// sample's optimum becomes the best of all the samples' optima on that sample's J₁
/// (Deb's rules; its own, then the first in sample order, on ties). A swarm that ended
/// a sample in a worse basin so takes a neighbour's better design. Returns the
/// evaluations spent (one per optimum and sample).
fn share_optima(
    pre: &Precompute,
    samples: &[SampleContext],
    spec: &CostSpec,
    optima: &mut [(Evaluation, Vec<f64>)],
) -> usize {
    let n = optima.len();
    let Some(dim) = optima.first().map(|(_, x)| x.len()) else {
        return 0;
    };
    let rows: Vec<f64> = optima.iter().flat_map(|(_, x)| x.iter().copied()).collect();
    let picks: Vec<Option<(Evaluation, usize)>> = (0..n)
        .into_par_iter()
        .map(|k| {
            let f = objective(pre, &samples[k..k + 1], spec);
            let mut scores = vec![Evaluation::WORST; n];
            f.evaluate_rows(&rows, dim, &mut scores);
            let mut pick: Option<(Evaluation, usize)> = None;
            for (j, e) in scores.iter().enumerate() {
                if e.better_than(pick.as_ref().map_or(&optima[k].0, |p| &p.0)) {
                    pick = Some((*e, j));
                }
            }
            pick
        })
        .collect();
    for (k, pick) in picks.into_iter().enumerate() {
        if let Some((e, j)) = pick {
            optima[k] = (e, rows[j * dim..(j + 1) * dim].to_vec());
        }
    }
    n * n
}

/// Polishes the [`POLISHED_OPTIMA`] per-sample optima best on the window (`scored`,
/// Deb's rules, sample order on ties) on their own sample's J₁, side by side, with
/// `budget / POLISHED_OPTIMA` evaluations each (restorations reaching up to
/// [`REACH_DOUBLINGS`] doublings); a polished optimum replaces its sample's (it is
/// better on J₁ there) and is scored on the window anew. Returns the evaluations spent.
fn polish_best_optima(
    pre: &Precompute,
    samples: &[SampleContext],
    spec: &CostSpec,
    bounds: &Bounds,
    optima: &mut [(Evaluation, Vec<f64>)],
    scored: &mut [Evaluation],
    budget: usize,
) -> usize {
    let mut order: Vec<usize> = (0..optima.len()).collect();
    // A stable sort by Deb's rules: deterministic whatever the ties.
    order.sort_by(|&a, &b| {
        if scored[a].better_than(&scored[b]) {
            std::cmp::Ordering::Less
        } else if scored[b].better_than(&scored[a]) {
            std::cmp::Ordering::Greater
        } else {
            std::cmp::Ordering::Equal
        }
    });
    order.truncate(POLISHED_OPTIMA);
    let share = budget / order.len().max(1);
    // Each polish is a sequence of its own: run them side by side.
    let polished: Vec<(usize, Polished<Evaluation>)> = order
        .par_iter()
        .map(|&k| {
            let f = objective(pre, &samples[k..k + 1], spec);
            let (score, x) = &optima[k];
            let p = polish_reaching(
                &f,
                bounds,
                x,
                *score,
                share,
                FIRST_STEP,
                LAST_STEP,
                REACH_DOUBLINGS,
            );
            (k, p.0)
        })
        .collect();
    let whole = objective(pre, samples, spec);
    let mut spent = 0;
    for (k, p) in polished {
        spent += p.evaluations;
        if p.best.better_than(&optima[k].0) {
            scored[k] = whole.evaluate(&p.x);
            spent += 1;
            optima[k] = (p.best, p.x);
        }
    }
    spent
}

fn mean<'a>(rows: impl Iterator<Item = &'a [f64]> + Clone) -> Vec<f64> {
    let n = rows.clone().count() as f64;
    let dim = rows.clone().next().map_or(0, |r| r.len());
    (0..dim)
        .map(|d| rows.clone().map(|r| r[d]).sum::<f64>() / n)
        .collect()
}

fn spread<'a>(rows: impl Iterator<Item = &'a [f64]> + Clone, mean: &[f64]) -> Vec<f64> {
    let n = rows.clone().count() as f64;
    (0..mean.len())
        .map(|d| (rows.clone().map(|r| (r[d] - mean[d]).powi(2)).sum::<f64>() / n).sqrt())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::augmented::Phase;
    use crate::test_models::precompute;

    fn default_bounds() -> Bounds {
        Bounds::new(
            vec![0.25, 0.25, 0.15, 10f64.to_radians()],
            vec![0.65, 0.75, 0.55, 50f64.to_radians()],
        )
        .unwrap()
    }

    fn settings() -> PsoSettings {
        PsoSettings {
            particles: 60,
            iterations: 30,
            seed: 7,
            ..PsoSettings::default()
        }
    }

    #[test]
    fn per_sample_returns_one_optimum_per_window_sample() {
        let pre = precompute(vec![Phase::SspL; 24]);
        let window: Vec<usize> = (0..12).collect();
        let strategy = Strategy::PerSample {
            iterations_per_sample: 5,
        };
        let spec = CostSpec::new(CostObjective::ForceAndTorque);
        let out = run(
            &pre,
            &window,
            strategy,
            spec,
            default_bounds(),
            settings(),
            &mut |_| true,
        )
        .unwrap();
        let ps = out.per_sample.unwrap();
        assert_eq!(ps.optima.len(), 12);
        assert_eq!(out.history.len(), 12 * 5);
        assert_eq!(out.x, ps.optima[ps.representative].1);
        // The representative is the best optimum on the whole window.
        let samples = window_samples(&pre, &window).unwrap();
        let whole = objective(&pre, &samples, &spec);
        assert!(ps
            .optima
            .iter()
            .all(|(_, x)| !whole.evaluate(x).better_than(&out.best)));
    }

    #[test]
    fn per_sample_refinement_improves_each_optimum_and_keeps_the_swarm() {
        let pre = precompute(vec![Phase::SspL; 24]);
        let window: Vec<usize> = (0..12).collect();
        let strategy = Strategy::PerSample {
            iterations_per_sample: 5,
        };
        let spec = CostSpec::new(CostObjective::ForceAndTorque);
        let go = |polish: usize, threads: usize| {
            let settings = PsoSettings {
                polish,
                topology: crate::pso::Topology::Ring,
                ..settings()
            };
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            let mut out = pool.install(|| {
                run(
                    &pre,
                    &window,
                    strategy,
                    spec,
                    default_bounds(),
                    settings,
                    &mut |_| true,
                )
                .unwrap()
            });
            out.wall_time = 0.0;
            out
        };
        let (plain, refined) = (go(0, 2), go(2000, 2));
        // Bit for bit on 1 and 2 threads.
        assert_eq!(go(2000, 1), refined);
        // The swarm's run is the same; only the optima are refined after it.
        assert_eq!(refined.history, plain.history);
        assert_eq!(refined.iterations, plain.iterations);
        let (p, r) = (plain.per_sample.unwrap(), refined.per_sample.as_ref().unwrap());
        let samples = window_samples(&pre, &window).unwrap();
        for (k, ((pe, _), (re, rx))) in p.optima.iter().zip(&r.optima).enumerate() {
            // No worse at its sample than the swarm's optimum, and scored there.
            assert!(!pe.better_than(re), "sample {k}: {pe:?} beats {re:?}");
            let at_k = objective(&pre, &samples[k..k + 1], &spec);
            assert_eq!(at_k.evaluate(rx), *re);
            // No other swarm optimum is better there (the optima are shared).
            for (_, x) in &p.optima {
                assert!(!at_k.evaluate(x).better_than(re), "sample {k}");
            }
        }
        // The representative is the refined optima's best on the window.
        let whole = objective(&pre, &samples, &spec);
        assert_eq!(refined.x, r.optima[r.representative].1);
        assert_eq!(whole.evaluate(&refined.x), refined.best);
        assert!(r
            .optima
            .iter()
            .all(|(_, x)| !whole.evaluate(x).better_than(&refined.best)));
        // Sharing costs one evaluation per optimum and sample, the polish at most its
        // budget and one window score per polished optimum.
        let extra = refined.evaluations - plain.evaluations;
        assert!(
            (12 * 12..=12 * 12 + 2000 + POLISHED_OPTIMA).contains(&extra),
            "{extra}"
        );
    }

    #[test]
    fn a_callback_stop_inside_a_block_takes_the_run_as_it_was_then() {
        // The swarm runs a sample's iterations in a block before the callback sees them:
        // a stop at iteration 7 (the second sample's second) must give the run as it was
        // after iteration 7, as if the swarm had stopped there.
        let pre = precompute(vec![Phase::SspL; 24]);
        let window: Vec<usize> = (0..12).collect();
        let strategy = Strategy::PerSample {
            iterations_per_sample: 5,
        };
        let spec = CostSpec::new(CostObjective::ForceAndTorque);
        let go = |stop_at: usize| {
            let mut seen = Vec::new();
            let settings = PsoSettings {
                polish: 500,
                ..settings()
            };
            let out = run(
                &pre,
                &window,
                strategy,
                spec,
                default_bounds(),
                settings,
                &mut |p| {
                    seen.push(p.clone());
                    p.iteration < stop_at
                },
            )
            .unwrap();
            (out, seen)
        };
        let (full, all) = go(usize::MAX);
        let (out, seen) = go(7);
        assert_eq!(seen, all[..7]);
        assert_eq!(out.stop, StopReason::Callback);
        assert_eq!((out.iterations, out.history.len()), (7, 7));
        assert_eq!(out.history, full.history[..7]);
        let ps = out.per_sample.unwrap();
        assert_eq!(ps.optima.len(), 2);
        assert_eq!(ps.optima[1], (out.history[6].best, out.history[6].x.clone()));
        // No refinement after a callback's stop; the evaluations up to iteration 7, then
        // the window scores of the two optima and of their mean.
        assert_eq!(out.evaluations, seen[6].evaluations + 2 + 1);
    }

    #[test]
    fn per_sample_stops_when_the_whole_run_is_out_of_time() {
        let pre = precompute(vec![Phase::SspL; 24]);
        let window: Vec<usize> = (0..24).collect();
        let strategy = Strategy::PerSample {
            iterations_per_sample: 50,
        };
        let spec = CostSpec::new(CostObjective::ForceAndTorque);
        let go = |time_budget| {
            let settings = PsoSettings {
                time_budget,
                ..settings()
            };
            let mut out = run(
                &pre,
                &window,
                strategy,
                spec,
                default_bounds(),
                settings,
                &mut |_| true,
            )
            .unwrap();
            out.wall_time = 0.0;
            out
        };
        // Any run takes longer than a nanosecond: it stops after its first iteration.
        let short = go(Some(1e-9));
        assert_eq!(short.stop, StopReason::TimeBudget);
        assert_eq!((short.iterations, short.history.len()), (1, 1));
        let ps = short.per_sample.as_ref().unwrap();
        assert_eq!(ps.optima.len(), 1);
        assert_eq!(short.x, ps.optima[0].1);
        // A run that finishes within its budget is the run without one, bit for bit.
        let unlimited = go(None);
        assert_eq!(unlimited.stop, StopReason::Iterations);
        assert_eq!(unlimited.iterations, 24 * 50);
        assert_eq!(go(Some(1e6)), unlimited);
    }

    #[test]
    fn hmil_and_whole_gait_improve_on_their_initial_swarm() {
        let pre = precompute(vec![Phase::SspL; 24]);
        let window: Vec<usize> = (0..24).collect();
        let samples = window_samples(&pre, &window).unwrap();
        for strategy in [Strategy::WholeGait, Strategy::Hmil] {
            let spec = CostSpec::new(strategy.objective());
            let out = run(
                &pre,
                &window,
                strategy,
                spec,
                default_bounds(),
                settings(),
                &mut |_| true,
            )
            .unwrap();
            let first = out.history[0].best;
            assert!(out.best.is_feasible(), "{strategy:?}: {:?}", out.best);
            assert!(
                first.is_feasible(),
                "{strategy:?}: the initial swarm has a feasible design"
            );
            // 30 iterations cut the initial swarm's best cost by a clear margin (measured:
            // to 0.81× for J₂ and 0.93× for J₃; a swarm that did not move stays at 1×).
            const MARGIN: f64 = 0.97;
            assert!(
                out.best.cost < MARGIN * first.cost,
                "{strategy:?}: {} is not below {MARGIN} × the initial {}",
                out.best.cost,
                first.cost
            );
            // The reported best is the score of the returned design, by the scalar cost.
            let design = Design::from_vector(&out.x).unwrap();
            assert_eq!(evaluate(&pre, &samples, &design, &spec), out.best);
            assert_eq!(out.history.last().unwrap().x, out.x);
            assert_eq!(out.evaluations, 60 * 31);
        }
    }

    #[test]
    fn an_empty_window_is_refused() {
        let pre = precompute(vec![Phase::SspL; 24]);
        let err = run(
            &pre,
            &[],
            Strategy::Hmil,
            CostSpec::new(CostObjective::HumanInTheLoop),
            default_bounds(),
            settings(),
            &mut |_| true,
        );
        assert!(matches!(err, Err(Error::Config(_))));
    }
}
