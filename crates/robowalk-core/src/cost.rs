//! Costs, constraints and Deb's feasibility rules (docs/model.md §9, paper Eqs. 25–34).
//!
//! Over a window of samples:
//! * J₁ (one sample) and J₂ (the window): `Σ (w_Fx Fx² + w_Tm Tm,stance²)`;
//! * J₃ (human model in the loop): `Σ (w_knee (τ²knee,L + τ²knee,R) + w_TmL Tm,L² +
//!   w_TmR Tm,R² + w_Fx Fx²)`.
//!
//! Next to the cost, every evaluation returns a **violation** `v ≥ 0`: the sum of each
//! constraint's shortfall divided by its scale (per sample, and once per design for
//! LL₁); `v = 0` is feasible. An unreachable sample adds only its reach shortfall. A
//! non-finite result makes `v = +∞`. Candidates are compared by Deb's rules: the lower
//! violation wins; at equal violation, the lower cost.

use crate::augmented::{
    device_sample, fast_knee_torques, DeviceSample, Precompute, SampleContext, LEFT, RIGHT,
};
use crate::error::{Error, Result};
use crate::pso::Fitness;
use crate::robot::{Design, LegGeometry};
use crate::trig::acos;

/// Which cost to minimize.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Objective {
    /// J₁/J₂: disturbing force and stance motor torque (per sample or over the window).
    ForceAndTorque,
    /// J₃: knee torques of the human model in the loop, both motor torques, optional Fx.
    HumanInTheLoop,
}

/// Weights of the cost terms (each multiplies a sum of squares).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Weights {
    /// `Fx²` (J₁, J₂: w₁; J₃: w₄).
    pub fx: f64,
    /// `Tm,stance²` (J₁, J₂: w₂).
    pub tm_stance: f64,
    /// `τ²knee,L + τ²knee,R` (J₃: w₁).
    pub knee: f64,
    /// `Tm,L²` (J₃: w₂).
    pub tm_left: f64,
    /// `Tm,R²` (J₃: w₃).
    pub tm_right: f64,
}

impl Weights {
    /// The paper's defaults for an objective: all ones, and no Fx term in J₃.
    pub fn defaults(objective: Objective) -> Weights {
        match objective {
            Objective::ForceAndTorque => Weights {
                fx: 1.0,
                tm_stance: 1.0,
                knee: 0.0,
                tm_left: 0.0,
                tm_right: 0.0,
            },
            Objective::HumanInTheLoop => Weights {
                fx: 0.0,
                tm_stance: 0.0,
                knee: 1.0,
                tm_left: 1.0,
                tm_right: 1.0,
            },
        }
    }

    fn validate(&self) -> Result<()> {
        let named = [
            ("fx", self.fx),
            ("tm_stance", self.tm_stance),
            ("knee", self.knee),
            ("tm_left", self.tm_left),
            ("tm_right", self.tm_right),
        ];
        for (name, w) in named {
            if !(w.is_finite() && w >= 0.0) {
                return Err(Error::Config(format!(
                    "weight {name} = {w} must be finite and ≥ 0"
                )));
            }
        }
        Ok(())
    }
}

/// The constraints of docs/model.md §9: limits, scales and switches.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Constraints {
    /// The robot reaches E: `|L − r| ≤ P ≤ L + r`; shortfall scale (m).
    pub reach: bool,
    /// Reach shortfall scale (m).
    pub reach_scale: f64,
    /// Sitting clearance `LL₁ ≥ ll1_min` (m), scale (m).
    pub ll1: bool,
    /// Least LL₁ (m).
    pub ll1_min: f64,
    /// LL₁ shortfall scale (m).
    pub ll1_scale: f64,
    /// Robot knees away from full extension, `|θ₂| ≥ theta2_min` (rad), scale (rad).
    pub theta2: bool,
    /// Least |θ₂| (rad).
    pub theta2_min: f64,
    /// θ₂ shortfall scale (rad).
    pub theta2_scale: f64,
    /// Seat stays attached: stance `|Tm| ≥ tm_min` (N·m), scale (N·m).
    pub seat: bool,
    /// Least stance |Tm| (N·m).
    pub tm_min: f64,
    /// Tm shortfall scale (N·m).
    pub tm_scale: f64,
}

impl Default for Constraints {
    fn default() -> Self {
        Constraints {
            reach: true,
            reach_scale: 0.01,
            ll1: true,
            ll1_min: 0.20,
            ll1_scale: 0.01,
            theta2: true,
            theta2_min: 15f64.to_radians(),
            theta2_scale: 1f64.to_radians(),
            seat: true,
            tm_min: 8.0,
            tm_scale: 1.0,
        }
    }
}

impl Constraints {
    fn validate(&self) -> Result<()> {
        let scales = [
            ("reach_scale", self.reach_scale),
            ("ll1_scale", self.ll1_scale),
            ("theta2_scale", self.theta2_scale),
            ("tm_scale", self.tm_scale),
        ];
        for (name, s) in scales {
            if !(s.is_finite() && s > 0.0) {
                return Err(Error::Config(format!(
                    "constraint {name} = {s} must be finite and > 0"
                )));
            }
        }
        let limits = [
            ("ll1_min", self.ll1_min),
            ("theta2_min", self.theta2_min),
            ("tm_min", self.tm_min),
        ];
        for (name, v) in limits {
            if !v.is_finite() {
                return Err(Error::Config(format!("constraint {name} = {v} must be finite")));
            }
        }
        Ok(())
    }
}

/// Sums of squares over the window's reachable samples, and their count.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CostTerms {
    /// `Σ Fx²`.
    pub fx2: f64,
    /// `Σ Tm,stance²` (stance samples).
    pub tm_stance2: f64,
    /// Both knees: `Σ (τ²L + τ²R)`.
    pub knee2: f64,
    /// `Σ Tm,L²`.
    pub tm_left2: f64,
    /// `Σ Tm,R²`.
    pub tm_right2: f64,
    /// Reachable samples that contributed.
    pub samples: usize,
    /// Samples with a stance leg among them.
    pub stance_samples: usize,
}

impl CostTerms {
    /// Root mean square of a sum of squares over `n` values (0 when `n` = 0).
    pub fn rms(sum_squares: f64, n: usize) -> f64 {
        if n == 0 {
            0.0
        } else {
            (sum_squares / n as f64).sqrt()
        }
    }
}

/// One candidate's score.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Evaluation {
    /// The weighted cost.
    pub cost: f64,
    /// The summed constraint violation (`0`: feasible).
    pub violation: f64,
    /// The sums the cost is made of.
    pub terms: CostTerms,
}

impl Evaluation {
    /// The worst possible score (every candidate beats it).
    pub const WORST: Evaluation = Evaluation {
        cost: f64::INFINITY,
        violation: f64::INFINITY,
        terms: CostTerms {
            fx2: 0.0,
            tm_stance2: 0.0,
            knee2: 0.0,
            tm_left2: 0.0,
            tm_right2: 0.0,
            samples: 0,
            stance_samples: 0,
        },
    };

    /// Deb's feasibility rules: `true` if `self` is strictly better than `other`
    /// ([`Fitness::better_than`]).
    #[inline]
    pub fn better_than(&self, other: &Evaluation) -> bool {
        Fitness::better_than(self, other)
    }

    /// Whether the violation is zero.
    #[inline]
    pub fn is_feasible(&self) -> bool {
        self.violation == 0.0
    }
}

/// The PSO compares evaluations by Deb's rules on their cost and violation.
impl Fitness for Evaluation {
    const WORST: Evaluation = Evaluation::WORST;

    #[inline]
    fn cost(&self) -> f64 {
        self.cost
    }

    #[inline]
    fn violation(&self) -> f64 {
        self.violation
    }
}

/// Everything that defines a cost function except the samples.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CostSpec {
    /// Which cost.
    pub objective: Objective,
    /// Its weights.
    pub weights: Weights,
    /// Its constraints.
    pub constraints: Constraints,
}

impl CostSpec {
    /// The paper's weights for `objective`, the default constraints.
    pub fn new(objective: Objective) -> CostSpec {
        CostSpec {
            objective,
            weights: Weights::defaults(objective),
            constraints: Constraints::default(),
        }
    }

    /// Checks the weights and constraints.
    pub fn validate(&self) -> Result<()> {
        self.weights.validate()?;
        self.constraints.validate()
    }

    /// The evaluation from a window's accumulated terms and violation; any non-finite
    /// result scores worst (`v = +∞`).
    pub(crate) fn finish(&self, t: CostTerms, violation: f64, finite: bool) -> Evaluation {
        let cost = self.cost_of(&t);
        if !finite || !cost.is_finite() || violation.is_nan() {
            return Evaluation {
                cost: f64::INFINITY,
                violation: f64::INFINITY,
                terms: t,
            };
        }
        Evaluation {
            cost,
            violation,
            terms: t,
        }
    }

    fn cost_of(&self, t: &CostTerms) -> f64 {
        let w = &self.weights;
        match self.objective {
            Objective::ForceAndTorque => w.fx * t.fx2 + w.tm_stance * t.tm_stance2,
            Objective::HumanInTheLoop => {
                w.knee * t.knee2 + w.tm_left * t.tm_left2 + w.tm_right * t.tm_right2 + w.fx * t.fx2
            }
        }
    }
}

/// Scores `design` over `window` (samples of `pre`) on the fast path.
pub fn evaluate(pre: &Precompute, window: &[SampleContext], design: &Design, spec: &CostSpec) -> Evaluation {
    let geom = LegGeometry::new(design, &pre.settings.device);
    let c = &spec.constraints;
    let mut violation = 0.0;
    if c.ll1 && geom.ll1 < c.ll1_min {
        violation += (c.ll1_min - geom.ll1) / c.ll1_scale;
    }
    let cos_theta2_min = c.theta2_min.cos();
    let with_knees = spec.objective == Objective::HumanInTheLoop && spec.weights.knee != 0.0;
    let at_defaults = !design.has_offsets();
    let target = pre.support_target();
    let mut t = CostTerms::default();
    let mut finite = true;
    for ctx in window {
        let (legs, loads) = match device_sample(ctx, &geom, design, &pre.attach, pre.gravity, target) {
            DeviceSample::Unreachable { shortfall } => {
                if c.reach {
                    violation += shortfall / c.reach_scale;
                }
                continue;
            }
            DeviceSample::Reached { legs, loads } => (legs, loads),
        };
        if c.theta2 {
            for leg in &legs {
                // On the knee-forward branch θ₂ ∈ [−π, 0], so |θ₂| = acos(cos θ₂).
                // The arc cosine is the crate's own (`trig::acos`), so that the batched
                // cost, which takes it on lanes, gives the same bits.
                if leg.kin.cos_theta2 > cos_theta2_min {
                    violation += (c.theta2_min - acos(leg.kin.cos_theta2.min(1.0))) / c.theta2_scale;
                }
            }
        }
        let tm = [legs[LEFT].forces.tm, legs[RIGHT].forces.tm];
        let fx = loads.seat.x;
        t.samples += 1;
        t.fx2 += fx * fx;
        t.tm_left2 += tm[LEFT] * tm[LEFT];
        t.tm_right2 += tm[RIGHT] * tm[RIGHT];
        if let Some(s) = ctx.phase.stance() {
            t.stance_samples += 1;
            t.tm_stance2 += tm[s] * tm[s];
            if c.seat && tm[s].abs() < c.tm_min {
                violation += (c.tm_min - tm[s].abs()) / c.tm_scale;
            }
        }
        if with_knees {
            let [kl, kr] = fast_knee_torques(ctx, &loads, at_defaults);
            t.knee2 += kl * kl + kr * kr;
        }
        finite &= fx.is_finite() && tm[LEFT].is_finite() && tm[RIGHT].is_finite();
    }
    spec.finish(t, violation, finite)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::augmented::Phase;
    use crate::test_models::precompute;

    #[test]
    fn deb_rules_prefer_feasibility_then_cost() {
        let e = |cost, violation| Evaluation {
            cost,
            violation,
            terms: CostTerms::default(),
        };
        assert!(e(1e9, 0.0).better_than(&e(1.0, 0.1)));
        assert!(e(1.0, 0.0).better_than(&e(2.0, 0.0)));
        assert!(e(5.0, 2.0).better_than(&e(1.0, 3.0)));
        assert!(e(1.0, 3.0).better_than(&e(5.0, 3.0)));
        assert!(!e(1.0, 0.0).better_than(&e(1.0, 0.0)));
        assert!(e(1.0, 0.0).better_than(&Evaluation::WORST));
    }

    #[test]
    fn cost_is_the_weighted_sum_of_its_terms() {
        let pre = precompute(vec![Phase::SspL; 30]);
        let design = Design::intuitive();
        let mut spec = CostSpec::new(Objective::HumanInTheLoop);
        spec.weights.fx = 0.5;
        let ev = evaluate(&pre, &pre.samples, &design, &spec);
        let t = ev.terms;
        assert!(t.samples == 30 && t.knee2 > 0.0 && t.fx2 > 0.0);
        let expect = t.knee2 + t.tm_left2 + t.tm_right2 + 0.5 * t.fx2;
        assert!((ev.cost - expect).abs() < 1e-12 * expect);
        // In a left-SSP window the right leg swings with Tm = 0, so w₃'s term is zero.
        assert_eq!(t.tm_right2, 0.0);
        assert!((t.tm_stance2 - t.tm_left2).abs() < 1e-12 * t.tm_left2);
        // J₂ on the same window uses Fx and the stance torque.
        let j2 = evaluate(
            &pre,
            &pre.samples,
            &design,
            &CostSpec::new(Objective::ForceAndTorque),
        );
        assert!((j2.cost - (t.fx2 + t.tm_stance2)).abs() < 1e-9 * j2.cost);
    }

    #[test]
    fn violation_adds_each_shortfall_over_its_scale() {
        let pre = precompute(vec![Phase::SspL; 30]);
        // LL₁ of (0.3, R 0.32, 20°) is 0.109 m: 9.1 scale units short of 0.20 m.
        let design = Design::new(0.3, 0.71, 0.32, 20f64.to_radians());
        let mut spec = CostSpec::new(Objective::ForceAndTorque);
        spec.constraints.reach = false;
        spec.constraints.theta2 = false;
        spec.constraints.seat = false;
        let geom = LegGeometry::new(&design, &pre.settings.device);
        let ev = evaluate(&pre, &pre.samples, &design, &spec);
        assert!((ev.violation - (0.20 - geom.ll1) / 0.01).abs() < 1e-12);
        // A design too short to reach any sample: only reach shortfalls, no cost terms.
        let tiny = Design::new(0.2, 0.2, 0.2, 0.3);
        let ev = evaluate(
            &pre,
            &pre.samples,
            &tiny,
            &CostSpec::new(Objective::ForceAndTorque),
        );
        let reach: f64 = pre
            .samples
            .iter()
            .map(|s| s.reach.iter().map(|p| (p - 0.4).max(0.0)).sum::<f64>())
            .sum();
        let ll1 = LegGeometry::new(&tiny, &pre.settings.device).ll1;
        assert!((ev.violation - (reach / 0.01 + (0.2 - ll1) / 0.01)).abs() < 1e-9);
        assert_eq!(ev.terms.samples, 0);
        assert_eq!(ev.cost, 0.0);
    }
}
