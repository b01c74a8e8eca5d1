//! The population objective (docs/model.md §17): one design scored over several
//! subjects, each with its own precompute and window.
//!
//! For a design `x` and subjects `i = 1…n` with their own evaluations `(cᵢ, vᵢ)` (the
//! strategy's window cost and violation, [`cost::evaluate`](crate::cost::evaluate)):
//!
//! * the **cost** is `Σ wᵢ cᵢ` (weights normalized to sum 1; `Mean`: `wᵢ = 1/n`) or
//!   `max cᵢ` (`Worst`);
//! * the **violation** is `Σ vᵢ`, the sum over subjects: the design is feasible only if it
//!   is feasible for every subject (a zero weight removes a subject from the cost, never
//!   from the constraints), and every subject's shortfall guides the swarm;
//! * the **terms** are `Σ wᵢ termsᵢ` (`Worst`: the worst subject's), the sample counts
//!   summed over subjects.
//!
//! With one subject the objective *is* the single-subject one ([`DesignObjective`]):
//! every evaluation is that subject's, so [`run`] returns what
//! [`strategy::run`] returns, bit for bit. With several, the
//! subjects of each batch of particles are scored in parallel (rayon) and combined in
//! subject order, so the result does not depend on the thread count either.

use rayon::prelude::*;

use crate::augmented::{Precompute, SampleContext};
use crate::cost::{CostSpec, CostTerms, Evaluation};
use crate::error::{Error, Result};
use crate::pso::{minimize, BatchObjective, Bounds, Progress, PsoSettings, CHUNK};
use crate::robot::Design;
use crate::strategy::{self, objective, window_samples, DesignObjective, Strategy, StrategyResult};

/// How the subjects' costs combine into the population's.
#[derive(Clone, Debug, PartialEq)]
pub enum Aggregate {
    /// The mean cost, `Σ cᵢ / n` (as weights `1/n`).
    Mean,
    /// The largest cost, `max cᵢ`.
    Worst,
    /// `Σ wᵢ cᵢ / Σ wᵢ`: one finite weight ≥ 0 per subject, not all zero.
    Weights(Vec<f64>),
}

impl Aggregate {
    /// The normalized weights for `n` subjects (`None` for [`Aggregate::Worst`]).
    fn weights(&self, n: usize) -> Result<Option<Vec<f64>>> {
        match self {
            Aggregate::Worst => Ok(None),
            Aggregate::Mean => Ok(Some(vec![1.0 / n as f64; n])),
            Aggregate::Weights(w) => {
                if w.len() != n {
                    return Err(Error::Config(format!(
                        "{} weights for {n} subjects: give one weight per subject",
                        w.len()
                    )));
                }
                if let Some((i, v)) = w.iter().enumerate().find(|(_, v)| !(v.is_finite() && **v >= 0.0)) {
                    return Err(Error::Config(format!(
                        "weight of subject {i} = {v} must be finite and ≥ 0"
                    )));
                }
                let total: f64 = w.iter().sum();
                if !(total > 0.0 && total.is_finite()) {
                    return Err(Error::Config(format!(
                        "the subjects' weights sum to {total}; at least one must be > 0"
                    )));
                }
                Ok(Some(w.iter().map(|v| v / total).collect()))
            }
        }
    }
}

/// One subject: its precompute and its window (indices into `pre.samples`).
#[derive(Clone, Copy, Debug)]
pub struct Subject<'a> {
    /// The subject's augmented model.
    pub pre: &'a Precompute,
    /// Its optimization window.
    pub window: &'a [usize],
}

/// Scores design vectors over every subject's window (see the module docs).
pub struct PopulationObjective<'a> {
    members: Vec<DesignObjective<'a>>,
    /// Normalized weights; `None`: the worst cost.
    weights: Option<Vec<f64>>,
}

impl<'a> PopulationObjective<'a> {
    /// The population objective of `members` (each subject's objective, same cost spec).
    pub fn new(members: Vec<DesignObjective<'a>>, aggregate: &Aggregate) -> Result<Self> {
        if members.is_empty() {
            return Err(Error::Config("a population needs at least one subject".into()));
        }
        let weights = aggregate.weights(members.len())?;
        Ok(PopulationObjective { members, weights })
    }

    /// How many subjects.
    pub fn len(&self) -> usize {
        self.members.len()
    }

    /// Always `false` (a population has a subject).
    pub fn is_empty(&self) -> bool {
        self.members.is_empty()
    }

    /// Each subject's evaluation of one design vector (an invalid vector scores worst).
    pub fn per_subject(&self, x: &[f64]) -> Vec<Evaluation> {
        self.members.iter().map(|m| m.evaluate(x)).collect()
    }

    /// The population's score from the subjects' evaluations, in subject order.
    pub fn combine(&self, evals: &[Evaluation]) -> Evaluation {
        let violation = evals
            .iter()
            .skip(1)
            .fold(evals[0].violation, |v, e| v + e.violation);
        let mut terms = CostTerms::default();
        let cost = match &self.weights {
            None => {
                let mut worst = 0;
                for (i, e) in evals.iter().enumerate().skip(1) {
                    if e.cost > evals[worst].cost {
                        worst = i;
                    }
                }
                terms = evals[worst].terms;
                terms.samples = evals.iter().map(|e| e.terms.samples).sum();
                terms.stance_samples = evals.iter().map(|e| e.terms.stance_samples).sum();
                evals[worst].cost
            }
            Some(w) => {
                let mut cost = 0.0;
                for (e, &wi) in evals.iter().zip(w) {
                    terms.samples += e.terms.samples;
                    terms.stance_samples += e.terms.stance_samples;
                    if wi == 0.0 {
                        // Not in the cost (0 × ∞ would be NaN); still in the violation.
                        continue;
                    }
                    let t = &e.terms;
                    cost += wi * e.cost;
                    terms.fx2 += wi * t.fx2;
                    terms.tm_stance2 += wi * t.tm_stance2;
                    terms.knee2 += wi * t.knee2;
                    terms.tm_left2 += wi * t.tm_left2;
                    terms.tm_right2 += wi * t.tm_right2;
                }
                cost
            }
        };
        if !(violation.is_finite() && cost.is_finite()) {
            return Evaluation {
                cost: f64::INFINITY,
                violation: f64::INFINITY,
                terms,
            };
        }
        Evaluation {
            cost,
            violation,
            terms,
        }
    }
}

impl BatchObjective for PopulationObjective<'_> {
    type Score = Evaluation;

    fn evaluate(&self, x: &[f64]) -> Evaluation {
        if let [one] = self.members.as_slice() {
            return one.evaluate(x);
        }
        self.combine(&self.per_subject(x))
    }

    fn evaluate_rows(&self, rows: &[f64], dim: usize, out: &mut [Evaluation]) {
        if let [one] = self.members.as_slice() {
            // One subject: exactly the single-subject objective.
            return one.evaluate_rows(rows, dim, out);
        }
        let k = rows.len() / dim;
        // Particles × subjects: each subject scores this batch of particles in parallel.
        let per_subject: Vec<[Evaluation; CHUNK]> = self
            .members
            .par_iter()
            .map(|m| {
                let mut o = [Evaluation::WORST; CHUNK];
                m.evaluate_rows(rows, dim, &mut o[..k]);
                o
            })
            .collect();
        let mut evals = Vec::with_capacity(self.members.len());
        for (j, slot) in out.iter_mut().enumerate().take(k) {
            evals.clear();
            evals.extend(per_subject.iter().map(|o| o[j]));
            *slot = self.combine(&evals);
        }
    }
}

/// What [`run`] returns: the strategy's result on the population objective, and each
/// subject's evaluation of the chosen design.
#[derive(Clone, Debug, PartialEq)]
pub struct PopulationResult {
    /// The run (its `best` is the population's score of `x`).
    pub result: StrategyResult,
    /// Each subject's own evaluation of `result.x`, in subject order.
    pub subjects: Vec<Evaluation>,
}

/// Runs `strategy` on the population objective of `subjects` (one design for all).
///
/// The subjects must share the device settings (link masses, θR); their windows and
/// support fractions may differ. Strategy 1 (per sample) has no population form and is
/// refused for more than one subject; with one subject it is [`strategy::run`].
pub fn run(
    subjects: &[Subject<'_>],
    strategy: Strategy,
    mut spec: CostSpec,
    aggregate: &Aggregate,
    bounds: Bounds,
    settings: PsoSettings,
    progress: &mut dyn FnMut(&Progress) -> bool,
) -> Result<PopulationResult> {
    let Some(first) = subjects.first() else {
        return Err(Error::Config("a population needs at least one subject".into()));
    };
    aggregate.weights(subjects.len())?;
    if let Some(i) = subjects
        .iter()
        .position(|s| s.pre.settings.device != first.pre.settings.device)
    {
        return Err(Error::Config(format!(
            "subject {i} has other device settings (link masses, θR) than subject 0: one \
             device serves the population"
        )));
    }
    if let Strategy::PerSample { .. } = strategy {
        if subjects.len() > 1 {
            return Err(Error::Config(
                "the per-sample strategy has no population form (its samples are one \
                 subject's): use 'hmil' or 'whole-gait'"
                    .into(),
            ));
        }
        let result = strategy::run(
            first.pre,
            first.window,
            strategy,
            spec,
            bounds,
            settings,
            progress,
        )?;
        let samples = window_samples(first.pre, first.window)?;
        let one = objective(first.pre, &samples, &spec).evaluate(&result.x);
        return Ok(PopulationResult {
            subjects: vec![one],
            result,
        });
    }
    // The same checks, in the same order, as `strategy::run`.
    spec.objective = strategy.objective();
    spec.validate()?;
    if bounds.dim() != 4 && bounds.dim() != 7 {
        return Err(Error::Config(format!(
            "design bounds need 4 variables (L, r, R, theta_opt) or 7 (+ O dx, O dy, E dx), got {}",
            bounds.dim()
        )));
    }
    let samples: Vec<Vec<SampleContext>> = subjects
        .iter()
        .enumerate()
        .map(|(i, s)| {
            window_samples(s.pre, s.window).map_err(|e| match e {
                Error::Config(m) if subjects.len() > 1 => Error::Config(format!("subject {i}: {m}")),
                other => other,
            })
        })
        .collect::<Result<_>>()?;
    let members = subjects
        .iter()
        .zip(&samples)
        .map(|(s, w)| objective(s.pre, w, &spec))
        .collect();
    let f = PopulationObjective::new(members, aggregate)?;
    let out = minimize(&f, bounds, settings, progress)?;
    let per_subject = f.per_subject(&out.x);
    Ok(PopulationResult {
        result: StrategyResult {
            x: out.x,
            best: out.best,
            history: out.history,
            evaluations: out.evaluations,
            iterations: out.iterations,
            stop: out.stop,
            wall_time: out.wall_time,
            per_sample: None,
            basins: out.basins,
        },
        subjects: per_subject,
    })
}

/// Scores `designs` on every subject: `out[i][j]` is subject `i`'s evaluation of design
/// `j` (in parallel over subjects × batches of designs; the same bits as
/// [`cost::evaluate`](crate::cost::evaluate)).
pub fn evaluate_subjects(
    subjects: &[Subject<'_>],
    designs: &[Design],
    spec: &CostSpec,
) -> Result<Vec<Vec<Evaluation>>> {
    subjects
        .par_iter()
        .map(|s| {
            let samples = window_samples(s.pre, s.window)?;
            let mut out = vec![Evaluation::WORST; designs.len()];
            designs
                .par_chunks(CHUNK)
                .zip(out.par_chunks_mut(CHUNK))
                .for_each(|(d, o)| crate::cost_batch::evaluate_many(s.pre, &samples, d, spec, o));
            Ok(out)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::augmented::{AugmentedSettings, Phase};
    use crate::cost::{evaluate, Objective};
    use crate::test_models::{precompute, quarters, Trial};

    fn bounds() -> Bounds {
        Bounds::new(
            vec![0.25, 0.25, 0.15, 10f64.to_radians()],
            vec![0.65, 0.75, 0.55, 50f64.to_radians()],
        )
        .unwrap()
    }

    fn settings() -> PsoSettings {
        PsoSettings {
            particles: 40,
            iterations: 20,
            seed: 11,
            swarms: 2,
            merge_after: Some(8),
            polish: 200,
            ..PsoSettings::default()
        }
    }

    fn without_time(mut r: StrategyResult) -> StrategyResult {
        r.wall_time = 0.0;
        r
    }

    #[test]
    fn one_subject_is_the_single_subject_run_bit_for_bit() {
        let pre = precompute(quarters(40));
        let window: Vec<usize> = (0..40).collect();
        for strategy in [Strategy::Hmil, Strategy::WholeGait] {
            let spec = CostSpec::new(strategy.objective());
            let single =
                strategy::run(&pre, &window, strategy, spec, bounds(), settings(), &mut |_| true).unwrap();
            for aggregate in [Aggregate::Mean, Aggregate::Worst, Aggregate::Weights(vec![2.5])] {
                let subjects = [Subject {
                    pre: &pre,
                    window: &window,
                }];
                let pop = run(
                    &subjects,
                    strategy,
                    spec,
                    &aggregate,
                    bounds(),
                    settings(),
                    &mut |_| true,
                )
                .unwrap();
                assert_eq!(
                    without_time(pop.result),
                    without_time(single.clone()),
                    "{aggregate:?}"
                );
                let samples = window_samples(&pre, &window).unwrap();
                let d = Design::from_vector(&single.x).unwrap();
                assert_eq!(pop.subjects, vec![evaluate(&pre, &samples, &d, &spec)]);
            }
        }
    }

    #[test]
    fn the_general_aggregation_of_one_subject_changes_no_bit() {
        // The delegation for one subject aside, `combine` itself returns a lone
        // subject's evaluation unchanged, and the mean of a subject twice is the subject.
        let pre = precompute(quarters(40));
        let window: Vec<usize> = (0..40).collect();
        let samples = window_samples(&pre, &window).unwrap();
        let spec = CostSpec::new(Objective::HumanInTheLoop);
        let designs = [
            vec![0.45, 0.5, 0.3, 0.5],
            vec![0.2, 0.2, 0.2, 0.3], // too short: infeasible
            vec![0.62, 0.7, 0.5, 0.8],
        ];
        for aggregate in [Aggregate::Mean, Aggregate::Worst] {
            let one = PopulationObjective::new(vec![objective(&pre, &samples, &spec)], &aggregate).unwrap();
            let two = PopulationObjective::new(
                vec![objective(&pre, &samples, &spec), objective(&pre, &samples, &spec)],
                &aggregate,
            )
            .unwrap();
            for x in &designs {
                let e = one.evaluate(x);
                assert_eq!(one.combine(&[e]), e);
                let both = two.evaluate(x);
                assert_eq!(both.cost.to_bits(), e.cost.to_bits());
                assert_eq!(both.violation, 2.0 * e.violation);
                assert_eq!(both.terms.samples, 2 * e.terms.samples);
                assert_eq!(both.terms.knee2.to_bits(), e.terms.knee2.to_bits());
            }
        }
    }

    #[test]
    fn a_subject_twice_finds_the_same_design() {
        // Mean of two equal costs is the cost, and doubling every violation keeps Deb's
        // order: the swarm moves exactly as on one subject.
        let pre = precompute(quarters(40));
        let window: Vec<usize> = (0..40).collect();
        let spec = CostSpec::new(Objective::HumanInTheLoop);
        let single = strategy::run(
            &pre,
            &window,
            Strategy::Hmil,
            spec,
            bounds(),
            settings(),
            &mut |_| true,
        )
        .unwrap();
        let s = Subject {
            pre: &pre,
            window: &window,
        };
        let pop = run(
            &[s, s],
            Strategy::Hmil,
            spec,
            &Aggregate::Mean,
            bounds(),
            settings(),
            &mut |_| true,
        )
        .unwrap();
        assert_eq!(pop.result.x, single.x);
        assert_eq!(pop.result.best.cost.to_bits(), single.best.cost.to_bits());
        assert_eq!(pop.subjects, vec![single.best, single.best]);
    }

    fn two_subjects() -> (Precompute, Precompute) {
        let a = precompute(quarters(40));
        let settings = AugmentedSettings {
            support_fraction: 0.25,
            ..AugmentedSettings::default()
        };
        let b = Trial::synthetic(vec![Phase::SspL; 30]).precompute(settings);
        (a, b)
    }

    #[test]
    fn the_population_score_combines_the_subjects() {
        let (a, b) = two_subjects();
        let (wa, wb): (Vec<usize>, Vec<usize>) = ((0..40).collect(), (5..30).collect());
        let subjects = [Subject { pre: &a, window: &wa }, Subject { pre: &b, window: &wb }];
        let spec = CostSpec::new(Objective::HumanInTheLoop);
        let (sa, sb) = (window_samples(&a, &wa).unwrap(), window_samples(&b, &wb).unwrap());
        let member = |s| {
            if s == 0 {
                objective(&a, &sa, &spec)
            } else {
                objective(&b, &sb, &spec)
            }
        };
        let x = [0.45, 0.5, 0.3, 0.5];
        let (ea, eb) = (member(0).evaluate(&x), member(1).evaluate(&x));
        let mean = PopulationObjective::new(vec![member(0), member(1)], &Aggregate::Mean).unwrap();
        let worst = PopulationObjective::new(vec![member(0), member(1)], &Aggregate::Worst).unwrap();
        let weighted =
            PopulationObjective::new(vec![member(0), member(1)], &Aggregate::Weights(vec![3.0, 1.0]))
                .unwrap();
        assert_eq!(mean.evaluate(&x).cost, 0.5 * ea.cost + 0.5 * eb.cost);
        assert_eq!(worst.evaluate(&x).cost, ea.cost.max(eb.cost));
        assert_eq!(weighted.evaluate(&x).cost, 0.75 * ea.cost + 0.25 * eb.cost);
        assert_eq!(mean.evaluate(&x).violation, ea.violation + eb.violation);
        assert_eq!(
            mean.evaluate(&x).terms.samples,
            ea.terms.samples + eb.terms.samples
        );
        // The batched scores are the scalar ones.
        let rows: Vec<f64> = (0..CHUNK)
            .flat_map(|i| [0.4 + 0.02 * i as f64, 0.5, 0.3, 0.5])
            .collect();
        let mut out = [Evaluation::WORST; CHUNK];
        mean.evaluate_rows(&rows, 4, &mut out);
        for (x, o) in rows.chunks_exact(4).zip(&out) {
            assert_eq!(mean.evaluate(x), *o);
        }
        // Every subject's own scores.
        let all = evaluate_subjects(&subjects, &[Design::from_vector(&x).unwrap()], &spec).unwrap();
        assert_eq!(all, vec![vec![ea], vec![eb]]);
        // A design infeasible for one subject is infeasible for the population.
        let e = |v| Evaluation {
            cost: 1.0,
            violation: v,
            terms: CostTerms::default(),
        };
        assert!(!mean.combine(&[e(0.0), e(0.5)]).is_feasible());
        assert!(mean.combine(&[e(0.0), e(0.0)]).is_feasible());
    }

    #[test]
    fn populations_are_deterministic_on_one_and_two_threads() {
        let (a, b) = two_subjects();
        let (wa, wb): (Vec<usize>, Vec<usize>) = ((0..40).collect(), (5..30).collect());
        let go = |threads| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            pool.install(|| {
                let subjects = [Subject { pre: &a, window: &wa }, Subject { pre: &b, window: &wb }];
                let mut r = run(
                    &subjects,
                    Strategy::Hmil,
                    CostSpec::new(Objective::HumanInTheLoop),
                    &Aggregate::Worst,
                    bounds(),
                    settings(),
                    &mut |_| true,
                )
                .unwrap();
                r.result.wall_time = 0.0;
                r
            })
        };
        let one = go(1);
        assert_eq!(one, go(2));
        assert!(one.result.best.is_feasible());
        assert!(one.subjects.iter().all(Evaluation::is_feasible));
        assert_eq!(
            one.result.best.cost,
            one.subjects[0].cost.max(one.subjects[1].cost)
        );
    }

    #[test]
    fn bad_populations_are_refused() {
        let pre = precompute(quarters(40));
        let window: Vec<usize> = (0..40).collect();
        let s = Subject {
            pre: &pre,
            window: &window,
        };
        let spec = CostSpec::new(Objective::HumanInTheLoop);
        let go = |subjects: &[Subject<'_>], aggregate: Aggregate, strategy| {
            run(
                subjects,
                strategy,
                spec,
                &aggregate,
                bounds(),
                settings(),
                &mut |_| true,
            )
        };
        let refused = |r: Result<PopulationResult>| matches!(r, Err(Error::Config(_)));
        assert!(refused(go(&[], Aggregate::Mean, Strategy::Hmil)));
        assert!(refused(go(
            &[s, s],
            Aggregate::Weights(vec![1.0]),
            Strategy::Hmil
        )));
        assert!(refused(go(
            &[s, s],
            Aggregate::Weights(vec![1.0, -1.0]),
            Strategy::Hmil
        )));
        assert!(refused(go(
            &[s, s],
            Aggregate::Weights(vec![1.0, f64::NAN]),
            Strategy::Hmil
        )));
        assert!(refused(go(
            &[s, s],
            Aggregate::Weights(vec![0.0, 0.0]),
            Strategy::Hmil
        )));
        let per_sample = Strategy::PerSample {
            iterations_per_sample: 2,
        };
        assert!(refused(go(&[s, s], Aggregate::Mean, per_sample)));
        let empty: [usize; 0] = [];
        let e = Subject {
            pre: &pre,
            window: &empty,
        };
        assert!(refused(go(&[s, e], Aggregate::Mean, Strategy::Hmil)));
        let other = Trial::synthetic(quarters(40)).precompute(AugmentedSettings {
            device: crate::robot::DeviceSettings {
                m1: 2.0,
                ..Default::default()
            },
            ..AugmentedSettings::default()
        });
        let o = Subject {
            pre: &other,
            window: &window,
        };
        assert!(refused(go(&[s, o], Aggregate::Mean, Strategy::Hmil)));
    }
}
