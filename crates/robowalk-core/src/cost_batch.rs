//! [`cost::evaluate`](crate::cost::evaluate) for eight designs at once: the PSO's hot loop.
//!
//! The window's samples are walked once for a batch of [`LANES`] designs; the
//! per-sample robot solve of docs/model.md §6–7 (two-circle IK, rates, both legs'
//! dynamics with the control law) is the robot's own kernel
//! ([`lane_kinematics`], [`lane_forces`]) on [`F8`] lanes, which compile to vector
//! instructions (AVX-512 or AVX2 when the CPU has them, detected at run time); the
//! folded knee map of §8 and the §9 terms follow lane by lane. The scalar cost runs the
//! same kernel on `f64`, and each lane repeats its floating-point operations in the
//! same order, so every [`Evaluation`] is **bit-identical** to `cost::evaluate`'s
//! (tested on random designs); the scalar code stays the reference.
//! Designs that move the attachment points (§12) go through the scalar path.

use crate::augmented::{Precompute, SampleContext, LEFT, RIGHT};
use crate::cost::{evaluate, Constraints, CostSpec, CostTerms, Evaluation, Objective};
use crate::robot::design::link_geometry;
use crate::robot::dynamics::{lane_forces, LaneForces, LaneGeometry};
use crate::robot::kinematics::{lane_kinematics, LaneKinematics, LaneLengths};
use crate::robot::{Chord, Design};
use crate::simd::{LaneMask, Real, F8, LANES, M8};
use crate::spatial::Vec2;
use crate::trig::{acos_lanes, sin_cos_slice};
use rayon::prelude::*;

/// Scores `designs` (any number) over `window` into `out`, eight at a time.
pub fn evaluate_many(
    pre: &Precompute,
    window: &[SampleContext],
    designs: &[Design],
    spec: &CostSpec,
    out: &mut [Evaluation],
) {
    for (chunk, slots) in designs.chunks(LANES).zip(out.chunks_mut(LANES)) {
        if chunk.iter().any(Design::has_offsets) {
            for (d, slot) in chunk.iter().zip(slots.iter_mut()) {
                *slot = evaluate(pre, window, d, spec);
            }
        } else {
            evaluate_lanes(pre, window, chunk, spec, slots);
        }
    }
}

/// [`evaluate_many`] of any number of designs in parallel, in batches of designs of
/// similar reach `L + r` (docs/model.md §10, "Scoring order": designs that miss the
/// same samples share a batch, and a sample no design of a batch reaches is skipped).
/// The evaluations come back in `designs`' order, each the same bits as on its own.
pub fn evaluate_all(
    pre: &Precompute,
    window: &[SampleContext],
    designs: &[Design],
    spec: &CostSpec,
) -> Vec<Evaluation> {
    let mut order: Vec<usize> = (0..designs.len()).collect();
    let reach = |i: usize| designs[i].l + designs[i].r;
    // A stable sort: equal reaches keep their order, so the batches are the same on
    // any number of threads.
    order.sort_by(|&a, &b| reach(a).total_cmp(&reach(b)));
    let sorted: Vec<Design> = order.iter().map(|&i| designs[i]).collect();
    let mut scored = vec![Evaluation::WORST; designs.len()];
    sorted
        .par_chunks(LANES)
        .zip(scored.par_chunks_mut(LANES))
        .for_each(|(batch, out)| evaluate_many(pre, window, batch, spec, out));
    let mut out = vec![Evaluation::WORST; designs.len()];
    for (&i, e) in order.iter().zip(scored) {
        out[i] = e;
    }
    out
}

crate::dispatch::multiversion! {
    targets = ["avx512f", "avx2"];
    /// Up to [`LANES`] designs without attachment offsets, with the best kernel the CPU
    /// runs.
    fn evaluate_lanes(
        pre: &Precompute,
        window: &[SampleContext],
        designs: &[Design],
        spec: &CostSpec,
        out: &mut [Evaluation],
    ) = kernel, baseline portable;
}

crate::dispatch::multiversion! {
    targets = ["avx512f", "avx2"];
    /// The designs' geometry, lane by lane (unused lanes repeat the first design), and
    /// their sitting clearances `LL₁`: [`link_geometry`] on lanes, with the bearing
    /// angles' sines and cosines by [`sin_cos_slice`] (the bits of
    /// [`trig::sin_cos`](crate::trig::sin_cos), which
    /// [`LegGeometry::new`](crate::robot::LegGeometry::new) takes).
    fn lane_geometry(pre: &Precompute, designs: &[Design]) -> (LaneGeometry<F8>, LaneLengths<F8>, [f64; LANES])
        = designs_on_lanes, baseline lane_geometry_portable;
}

/// The body of [`lane_geometry`]'s versions.
#[inline(always)]
fn designs_on_lanes(
    pre: &Precompute,
    designs: &[Design],
) -> (LaneGeometry<F8>, LaneLengths<F8>, [f64; LANES]) {
    let device = &pre.settings.device;
    let design = |i: usize| &designs[i.min(designs.len() - 1)];
    let (l, r) = (F8::from_fn(|i| design(i).l), F8::from_fn(|i| design(i).r));
    let big_r = F8::from_fn(|i| design(i).big_r);
    // φ₁ of every lane, then φ₂ = φ₁ + θR.
    let mut phi = [0.0; 2 * LANES];
    for (k, phi) in phi.iter_mut().enumerate() {
        *phi = design(k % LANES).theta_opt + if k < LANES { 0.0 } else { device.theta_r };
    }
    let (mut sin, mut cos) = ([0.0; 2 * LANES], [0.0; 2 * LANES]);
    sin_cos_slice(&phi, &mut sin, &mut cos);
    let lane = |v: &[f64; 2 * LANES], k: usize| F8::from_fn(|i| v[k * LANES + i]);
    let trig = [0, 1].map(|k| (lane(&cos, k), lane(&sin, k)));
    let g = link_geometry(l, r, big_r, trig, device);
    let lanes = LaneGeometry::new(l, r, g.g1, g.i1, g.i2, device.m1, device.m2);
    (lanes, LaneLengths::new(l, r), g.ll1.0)
}

crate::dispatch::multiversion! {
    targets = ["avx512f", "avx2"];
    /// [`acos_lanes`] of eight lanes, a function of its own (only the samples where a
    /// lane is over the θ₂ limit need it) with the best vector instructions the CPU has.
    fn acos8(x: [f64; LANES]) -> [f64; LANES] = acos_lanes, baseline acos8_portable;
}

/// One leg's kinematics per lane and where it reaches.
struct LegLanes {
    kin: LaneKinematics<F8>,
    reaches: M8,
}

/// `robot::leg_kinematics` on lanes, reach included ([`reaches`]).
#[inline(always)]
fn leg_lanes(len: &LaneLengths<F8>, chord: &Chord) -> LegLanes {
    LegLanes {
        kin: lane_kinematics(len, chord),
        reaches: reaches(len, chord),
    }
}

/// Where a leg of lengths `len` (per lane) reaches over `chord`: unless `P > L + r`,
/// `P < |L − r|` or `P = 0`. That is where its [`shortfall`](LaneLengths::shortfall) is
/// not `> 0` and `P ≠ 0` (for `P < |L − r|`, `|L − r| − P > 0`: a difference of two
/// unequal doubles is never 0), tested without computing the shortfall, which only the
/// samples that some lane misses need.
#[inline(always)]
fn reaches(len: &LaneLengths<F8>, chord: &Chord) -> M8 {
    let p = F8::splat(chord.p);
    !(p.gt(len.sum) | p.lt(len.diff)) & M8::splat(chord.p != 0.0)
}

/// §9's reach violation of sample `ctx` per lane: both legs' shortfalls over the
/// scale, at least the smallest positive double (so a miss by round-off still counts).
#[inline(always)]
fn reach_violation(len: &LaneLengths<F8>, ctx: &SampleContext, c: &Constraints) -> F8 {
    let sl = len.shortfall(F8::splat(ctx.chords[LEFT].p));
    let sr = len.shortfall(F8::splat(ctx.chords[RIGHT].p));
    (sl + sr).max(F8::splat(f64::MIN_POSITIVE)) / F8::splat(c.reach_scale)
}

/// `robot::leg_forces` of leg `leg` at sample `ctx`; `target` = `Some(seat support)`
/// for the stance leg.
#[inline(always)]
fn solve_leg(
    g: &LaneGeometry<F8>,
    k: &LegLanes,
    ctx: &SampleContext,
    leg: usize,
    gravity: Vec2,
    target: Option<F8>,
) -> LaneForces<F8> {
    let seat = target.map(|t| (t, ctx.chords[leg].d));
    lane_forces(g, &k.kin, ctx.o.acc, ctx.e[leg].acc, gravity, seat)
}

/// Both legs' forces `(left, right)` at sample `ctx`: the swing leg first (motor off),
/// then the stance leg holding the seat support `target` less the swing leg's share
/// (docs/model.md §7); both free in double support. Both legs' kinematics come in
/// computed (the two independent chains overlap in the pipeline).
#[inline(always)]
fn solve_legs(
    g: &LaneGeometry<F8>,
    (kl, kr): (&LegLanes, &LegLanes),
    ctx: &SampleContext,
    gravity: Vec2,
    target: f64,
) -> (LaneForces<F8>, LaneForces<F8>) {
    // Direct calls, no closures: a closure is compiled apart, without the kernel's
    // target features.
    match ctx.phase.stance() {
        Some(LEFT) => {
            let free = solve_leg(g, kr, ctx, RIGHT, gravity, None);
            let held = solve_leg(g, kl, ctx, LEFT, gravity, Some(F8::splat(target) - free.seat.y));
            (held, free)
        }
        Some(_) => {
            let free = solve_leg(g, kl, ctx, LEFT, gravity, None);
            let held = solve_leg(g, kr, ctx, RIGHT, gravity, Some(F8::splat(target) - free.seat.y));
            (free, held)
        }
        None => (
            solve_leg(g, kl, ctx, LEFT, gravity, None),
            solve_leg(g, kr, ctx, RIGHT, gravity, None),
        ),
    }
}

/// The knee torques of the folded point map (as `augmented::fast_knee_torques` at the
/// default attachments): `τ₀ + Σ row_i f_i`, summed in the same order.
#[inline(always)]
fn knee_torque(tau0: f64, row: &[f64; 6], f: [F8; 6]) -> F8 {
    let mut s = F8::splat(row[0]) * f[0];
    for i in 1..6 {
        s = s + F8::splat(row[i]) * f[i];
    }
    F8::splat(tau0) + s
}

/// [`CostTerms`] and the violation of a batch, one lane per design, accumulated in the
/// scalar cost's order (docs/model.md §9). A term is added where `ok` (the lanes that
/// reach) and `+0` elsewhere, and `x + 0 = x` for every `x` but `−0`. No sum is ever
/// `−0`: each starts at `+0` (or a positive LL₁ shortfall), and in round-to-nearest a
/// sum is `−0` only if both addends are, so each lane's sums are bit-identical to the
/// scalar ones.
///
/// The scalar cost's finiteness test (`Fx`, `Tm,L`, `Tm,R` finite at every reached
/// sample) is not repeated: a non-finite `Fx` or stance `Tm` makes its sum of squares
/// `+∞` or NaN for good (squares are `≥ 0`), and that sum enters the cost of either
/// objective (`Fx²` both, `Tm,stance²` J₁/J₂, `Tm,L²` or `Tm,R²` J₃) as `w · (+∞ or
/// NaN)`, never finite; a free leg's `Tm` is `+0`. So the cost is not finite exactly
/// when the test would fail too, and [`CostSpec::finish`] scores both worst alike.
struct LaneTerms {
    fx2: F8,
    tm_stance2: F8,
    knee2: F8,
    tm_left2: F8,
    tm_right2: F8,
    /// Counts, exact in `f64`.
    samples: F8,
    stance_samples: F8,
    violation: F8,
}

impl LaneTerms {
    /// No samples yet; the violation starts at the LL₁ shortfall (`c.ll1`).
    fn new(ll1: &[f64; LANES], c: &Constraints) -> LaneTerms {
        let zero = F8::splat(0.0);
        LaneTerms {
            fx2: zero,
            tm_stance2: zero,
            knee2: zero,
            tm_left2: zero,
            tm_right2: zero,
            samples: zero,
            stance_samples: zero,
            violation: F8::from_fn(|i| {
                if c.ll1 && ll1[i] < c.ll1_min {
                    (c.ll1_min - ll1[i]) / c.ll1_scale
                } else {
                    0.0
                }
            }),
        }
    }

    /// `x` added where `mask`.
    #[inline(always)]
    fn add(sum: &mut F8, mask: M8, x: F8) {
        *sum = *sum + F8::select(mask, x, F8::splat(0.0));
    }

    /// §9's θ₂ limit on each leg (left, then right) where `ok`: `(θ₂,min − |θ₂|)/scale`
    /// with `|θ₂| = acos(cos θ₂)` ([`acos_lanes`], the scalar cost's `acos` on lanes),
    /// only when a lane is over the limit.
    #[inline(always)]
    fn theta2(&mut self, legs: [&LegLanes; 2], ok: M8, c: &Constraints, cos_min: F8) {
        for k in legs {
            let cos2 = k.kin.cos_theta2;
            let over = ok & cos2.gt(cos_min);
            if over.any() {
                let theta2 = F8(acos8(cos2.0.map(|v| v.min(1.0))));
                let v = (F8::splat(c.theta2_min) - theta2) / F8::splat(c.theta2_scale);
                Self::add(&mut self.violation, over, v);
            }
        }
    }

    /// The stance leg's motor torque `tm`: its square, and §9's seat limit
    /// `(Tm,min − |Tm|)/scale` where `|Tm| < Tm,min`.
    #[inline(always)]
    fn stance(&mut self, tm: F8, ok: M8, c: &Constraints) {
        Self::add(&mut self.stance_samples, ok, F8::splat(1.0));
        Self::add(&mut self.tm_stance2, ok, tm * tm);
        if c.seat {
            let short = ok & tm.abs().lt(F8::splat(c.tm_min));
            if short.any() {
                let v = (F8::splat(c.tm_min) - tm.abs()) / F8::splat(c.tm_scale);
                Self::add(&mut self.violation, short, v);
            }
        }
    }

    /// Lane `i`'s terms and violation.
    fn lane(&self, i: usize) -> (CostTerms, f64) {
        let t = CostTerms {
            fx2: self.fx2.0[i],
            tm_stance2: self.tm_stance2.0[i],
            knee2: self.knee2.0[i],
            tm_left2: self.tm_left2.0[i],
            tm_right2: self.tm_right2.0[i],
            samples: self.samples.0[i] as usize,
            stance_samples: self.stance_samples.0[i] as usize,
        };
        (t, self.violation.0[i])
    }
}

/// The body of every kernel: `cost::evaluate` for up to [`LANES`] designs.
#[inline(always)]
fn kernel(
    pre: &Precompute,
    window: &[SampleContext],
    designs: &[Design],
    spec: &CostSpec,
    out: &mut [Evaluation],
) {
    let (g, len, ll1) = lane_geometry(pre, designs);
    let c = &spec.constraints;
    let mut t = LaneTerms::new(&ll1, c);
    let cos_theta2_min = F8::splat(c.theta2_min.cos());
    let with_knees = spec.objective == Objective::HumanInTheLoop && spec.weights.knee != 0.0;
    let target = pre.support_target();
    for ctx in window {
        // A sample no lane reaches adds only its reach shortfalls (as below, where every
        // lane is `!ok`), before any kinematics.
        if !(reaches(&len, &ctx.chords[LEFT]) & reaches(&len, &ctx.chords[RIGHT])).any() {
            if c.reach {
                t.violation = t.violation + reach_violation(&len, ctx, c);
            }
            continue;
        }
        let kl = leg_lanes(&len, &ctx.chords[LEFT]);
        let kr = leg_lanes(&len, &ctx.chords[RIGHT]);
        let ok = kl.reaches & kr.reaches;
        // Where a leg cannot reach, only the reach shortfall counts.
        if c.reach && (!ok).any() {
            LaneTerms::add(&mut t.violation, !ok, reach_violation(&len, ctx, c));
        }
        if !ok.any() {
            continue;
        }
        // One test of both legs first, the loop over the legs only where a lane is over.
        let bent = kl.kin.cos_theta2.gt(cos_theta2_min) | kr.kin.cos_theta2.gt(cos_theta2_min);
        if c.theta2 && (ok & bent).any() {
            t.theta2([&kl, &kr], ok, c, cos_theta2_min);
        }
        let (fl, fr) = solve_legs(&g, (&kl, &kr), ctx, pre.gravity, target);
        let seat = fl.seat + fr.seat;
        let fx = seat.x;
        LaneTerms::add(&mut t.samples, ok, F8::splat(1.0));
        LaneTerms::add(&mut t.fx2, ok, fx * fx);
        // A free leg's `Tm` is `+0` (`lane_forces`): its square adds `+0` to its sum,
        // which leaves it unchanged (no sum is `−0`). So only the stance leg's torque is
        // added.
        match ctx.phase.stance() {
            Some(LEFT) => {
                LaneTerms::add(&mut t.tm_left2, ok, fl.tm * fl.tm);
                t.stance(fl.tm, ok, c);
            }
            Some(_) => {
                LaneTerms::add(&mut t.tm_right2, ok, fr.tm * fr.tm);
                t.stance(fr.tm, ok, c);
            }
            None => {}
        }
        if with_knees {
            let (feet_l, feet_r) = (-fl.b, -fr.b);
            let f = [seat.x, seat.y, feet_l.x, feet_l.y, feet_r.x, feet_r.y];
            let kl = knee_torque(ctx.knee_tau0[LEFT], &ctx.knee_point_map[LEFT], f);
            let kr = knee_torque(ctx.knee_tau0[RIGHT], &ctx.knee_point_map[RIGHT], f);
            LaneTerms::add(&mut t.knee2, ok, kl * kl + kr * kr);
        }
    }
    for (i, slot) in out.iter_mut().enumerate().take(designs.len()) {
        let (terms, violation) = t.lane(i);
        *slot = spec.finish(terms, violation, true);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::augmented::phase::Phase;
    use crate::test_models::{precompute, quarters};
    use rand::{RngExt, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// `n` random designs from `seed` over the search box and beyond; those `offset`
    /// picks move O (the scalar path).
    fn random_designs(n: usize, seed: u64, offset: impl Fn(usize) -> bool) -> Vec<Design> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        (0..n)
            .map(|i| {
                let mut d = Design::new(
                    0.2 + 0.5 * rng.random::<f64>(),
                    0.2 + 0.6 * rng.random::<f64>(),
                    0.1 + 0.5 * rng.random::<f64>(),
                    (5.0 + 50.0 * rng.random::<f64>()).to_radians(),
                );
                if offset(i) {
                    d.o_offset = Vec2::new(0.02, -0.01);
                }
                d
            })
            .collect()
    }

    #[test]
    fn batched_evaluations_are_bit_identical_to_the_scalar_ones() {
        let pre = precompute(quarters(40));
        // 25 whole chunks without offsets (the SIMD kernel), one chunk with an offset
        // design (the scalar path for all eight), then a partial chunk of three (SIMD,
        // unused lanes): all but one chunk compare the SIMD kernel with the scalar cost.
        let designs = random_designs(211, 9, |i| i == 203);
        let simd_chunks = designs
            .chunks(LANES)
            .filter(|c| !c.iter().any(Design::has_offsets))
            .count();
        assert_eq!((simd_chunks, designs.chunks(LANES).len()), (26, 27));
        for objective in [Objective::HumanInTheLoop, Objective::ForceAndTorque] {
            let mut spec = CostSpec::new(objective);
            spec.weights.fx = 0.3;
            let mut batched = vec![Evaluation::WORST; designs.len()];
            evaluate_many(&pre, &pre.samples, &designs, &spec, &mut batched);
            let mut reached = 0;
            for (d, b) in designs.iter().zip(&batched) {
                let s = evaluate(&pre, &pre.samples, d, &spec);
                assert_eq!(
                    s.cost.to_bits(),
                    b.cost.to_bits(),
                    "{d:?}: {} vs {}",
                    s.cost,
                    b.cost
                );
                assert_eq!(s.violation.to_bits(), b.violation.to_bits(), "{d:?}");
                assert_eq!(s.terms, b.terms);
                reached += (s.terms.samples > 0) as usize;
            }
            assert!(reached > 50, "too few designs reach: {reached}");
        }
    }

    /// Batching by reach reorders the work only: every evaluation is the one of the
    /// design alone, in the designs' order, on one thread and on two.
    #[test]
    fn evaluate_all_batches_by_reach_and_keeps_the_order() {
        let pre = precompute(quarters(40));
        let designs = random_designs(203, 21, |i| i % 50 == 7);
        let spec = CostSpec::new(Objective::HumanInTheLoop);
        let alone: Vec<Evaluation> = designs
            .iter()
            .map(|d| evaluate(&pre, &pre.samples, d, &spec))
            .collect();
        for threads in [1, 2] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            let all = pool.install(|| evaluate_all(&pre, &pre.samples, &designs, &spec));
            assert_eq!(all.len(), designs.len());
            for (a, b) in alone.iter().zip(&all) {
                assert_eq!(a.cost.to_bits(), b.cost.to_bits());
                assert_eq!(a.violation.to_bits(), b.violation.to_bits());
                assert_eq!(a.terms, b.terms);
            }
        }
        assert!(evaluate_all(&pre, &pre.samples, &[], &spec).is_empty());
    }

    /// The kernel has no finiteness test of its own (see [`LaneTerms`]): a non-finite
    /// acceleration of O in one single-support sample, or in one double-support sample,
    /// scores every design that reaches it worst, as the scalar cost does, bit for bit.
    #[test]
    fn a_non_finite_sample_scores_worst_as_in_the_scalar_cost() {
        let clean = precompute(quarters(40));
        let designs: Vec<Design> = (0..2 * LANES)
            .map(|i| Design::new(0.5 + 0.01 * i as f64, 0.55, 0.2, 0.5))
            .collect();
        let spec_of = |objective| CostSpec::new(objective);
        for (phase, bad) in [(Phase::SspL, f64::INFINITY), (Phase::Dsp, f64::NAN)] {
            let mut pre = clean.clone();
            let k = pre
                .samples
                .iter()
                .position(|s| s.phase == phase)
                .expect("phase in fixture");
            pre.samples[k].o.acc.x = bad;
            for objective in [Objective::HumanInTheLoop, Objective::ForceAndTorque] {
                let spec = spec_of(objective);
                let mut batched = vec![Evaluation::WORST; designs.len()];
                evaluate_many(&pre, &pre.samples, &designs, &spec, &mut batched);
                let mut worst = 0;
                for (d, b) in designs.iter().zip(&batched) {
                    let s = evaluate(&pre, &pre.samples, d, &spec);
                    assert_eq!(s.cost.to_bits(), b.cost.to_bits(), "{phase:?} {d:?}");
                    assert_eq!(s.violation.to_bits(), b.violation.to_bits(), "{phase:?} {d:?}");
                    worst += (b.cost == f64::INFINITY && b.violation == f64::INFINITY) as usize;
                }
                assert_eq!(
                    worst,
                    designs.len(),
                    "{phase:?} {objective:?}: every design reaches"
                );
            }
        }
    }

    #[test]
    fn the_portable_kernel_equals_the_dispatched_one() {
        let pre = precompute(quarters(40));
        let designs: Vec<Design> = (0..LANES)
            .map(|i| Design::new(0.5 + 0.01 * i as f64, 0.55, 0.2, 0.5))
            .collect();
        let spec = CostSpec::new(Objective::HumanInTheLoop);
        let mut a = vec![Evaluation::WORST; LANES];
        let mut b = vec![Evaluation::WORST; LANES];
        portable(&pre, &pre.samples, &designs, &spec, &mut a);
        evaluate_lanes(&pre, &pre.samples, &designs, &spec, &mut b);
        assert_eq!(a, b);
    }
}
