//! Recursive Newton–Euler inverse dynamics (docs/model.md §3.1; Featherstone, *Rigid Body
//! Dynamics Algorithms*, Table 5.1, in planar spatial vectors).
//!
//! Forward sweep (gravity as a ground acceleration `a₀ = −g`):
//! `vᵢ = Xᵢ v_λ(i) + Sᵢ q̇ᵢ`, `aᵢ = Xᵢ a_λ(i) + Sᵢ q̈ᵢ + vᵢ ×ₘ Sᵢ q̇ᵢ`,
//! `fᵢ = Iᵢ aᵢ + vᵢ ×* Iᵢ vᵢ − ⁱX₀* f_ext,ᵢ`.
//! Backward sweep: `τᵢ = Sᵢᵀ fᵢ`, `f_λ(i) += Xᵢᵀ fᵢ`.
//!
//! `fᵢ` is then the force that the parent transmits to body `i` across joint `i`, in
//! body-`i` coordinates with the moment about the joint centre: the joint reaction.

use super::data::{plan, subspace_component, sweep_with, with_plan, Data};
use super::model::HumanModel;
use crate::spatial::{Force, Motion, Transform, Vec2};

/// External loads on the bodies of a model: one spatial force per body, in **ground
/// coordinates with the moment about the ground origin** (so loads given at ground
/// points need no kinematics).
#[derive(Clone, Debug, PartialEq)]
pub struct ExternalForces {
    /// One spatial force per body (ground coordinates, moment about the ground origin).
    pub per_body: Vec<Force>,
}

impl ExternalForces {
    /// No loads on a model with `body_count` bodies.
    pub fn zeros(body_count: usize) -> Self {
        ExternalForces {
            per_body: vec![Force::ZERO; body_count],
        }
    }

    /// Adds the force `f` (N, ground axes) acting at ground point `p` (m) on `body`,
    /// plus a free moment `mz` (N·m).
    #[inline]
    pub fn add_point_force(&mut self, body: usize, p: Vec2, f: Vec2, mz: f64) {
        self.per_body[body] += Force::at_point(p, f, mz);
    }

    /// Sets every load to zero.
    pub fn clear(&mut self) {
        self.per_body.iter_mut().for_each(|f| *f = Force::ZERO);
    }
}

/// RNEA: fills `data.tau` (generalized forces, coordinate order; for the floating base
/// the residual moment and forces) and `data.f` (joint forces). `fext`: `None` or one
/// ground-frame spatial force per body.
pub fn rnea(
    model: &HumanModel,
    data: &mut Data,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
    fext: Option<&ExternalForces>,
) {
    let g = model.gravity;
    rnea_in_field(model, data, [q, qd, qdd], Motion::new(0.0, -g.x, -g.y), fext);
}

crate::dispatch::multiversion! {
    targets = ["avx2"];
    /// RNEA with the ground accelerating at `a_ground` instead of `−g` (`Motion::ZERO`:
    /// no gravity; with `q̇ = q̈ = 0` the result is then `−Σ Jᵀ f_ext` alone, the part
    /// linear in the loads).
    pub fn rnea_in_field(
        model: &HumanModel,
        data: &mut Data,
        state: [&[f64]; 3],
        a_ground: Motion,
        fext: Option<&ExternalForces>,
    ) = rnea_body, baseline rnea_baseline;
}

/// [`rnea_in_field`]'s body, compiled into each of its versions.
#[inline(always)]
fn rnea_body(
    model: &HumanModel,
    data: &mut Data,
    state: [&[f64]; 3],
    a_ground: Motion,
    fext: Option<&ExternalForces>,
) {
    // One forward pass (the sweep fused with the body forces, so each body's motion is
    // used while it is in registers), then the backward pass.
    let n = model.joints.len();
    let bodies = &model.bodies[..n];
    let inertial = |i: usize, v: Motion, a: Motion| {
        let inertia = &bodies[i].inertia;
        inertia.mul_motion(a) + v.cross_force(inertia.mul_motion(v))
    };
    // The sweep compiled with and without loads (no test per body).
    match fext {
        None => sweep_with(model, data, state, a_ground, |i, _, v, a| Some(inertial(i, v, a))),
        Some(e) => {
            let ext = &e.per_body[..n];
            sweep_with(model, data, state, a_ground, |i, pose, v, a| {
                Some(inertial(i, v, a) - pose.force_to_child(ext[i]))
            })
        }
    }
    // What body i − 1 receives from body i, kept in registers (the usual case; see the
    // sweep); other parents accumulate in `data.f`.
    let (xups, fs, tau) = (&data.xup[..n], &mut data.f[..n], &mut data.tau[..]);
    let mut from_next = Force::ZERO;
    let joints = &model.joints[..n];
    for i in (0..n).rev() {
        let joint = &joints[i];
        with_plan!(
            joint.plan,
            backward_node(i, joint.coordinate, xups, fs, tau, &mut from_next)
        );
    }
}

/// One joint of RNEA's backward pass, for a joint of kind `K` whose parent lies at `P`
/// (body `p` for [`plan::OTHER`]): `τᵢ = Sᵢᵀ fᵢ`, `f_λ(i) += Xᵢᵀ fᵢ`.
#[inline(always)]
fn backward_node<const K: u8, const P: u8>(
    p: usize,
    i: usize,
    coordinate: usize,
    xups: &[Transform],
    fs: &mut [Force],
    tau: &mut [f64],
    from_next: &mut Force,
) {
    let f = fs[i] + *from_next;
    fs[i] = f;
    tau[coordinate] = subspace_component(plan::kind(K), &f);
    *from_next = Force::ZERO;
    match P {
        plan::GROUND => {}
        plan::PREVIOUS => *from_next = xups[i].force_to_parent(f),
        _ => fs[p] += xups[i].force_to_parent(f),
    }
}

/// The reaction force across joint `i` (parent on child), ground axes (N), after [`rnea`].
#[inline]
pub fn joint_reaction_in_ground(data: &Data, i: usize) -> Vec2 {
    data.pose[i].rotate(data.f[i].f)
}

/// The reaction force across joint `i` (parent on child), child-body axes (N), after [`rnea`].
#[inline]
pub fn joint_reaction_in_child(data: &Data, i: usize) -> Vec2 {
    data.f[i].f
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::human::data::{joint_transform, motion_subspace};
    use crate::test_models::gait_like;
    use proptest::prelude::*;

    /// The general formulas RNEA used before it was specialised by joint kind and fused
    /// (`X_up = X_tree X_J(q)`, `v = X_up v_p + S q̇`, `a = X_up a_p + S q̈ + v ×ₘ S q̇`,
    /// then the body forces in a second loop), kept as the reference.
    fn reference(model: &HumanModel, state: [&[f64]; 3], fext: &ExternalForces) -> (Vec<f64>, Vec<Force>) {
        let [q, qd, qdd] = state;
        let n = model.joints.len();
        let g = model.gravity;
        let (mut xup, mut pose) = (vec![Transform::IDENTITY; n], vec![Transform::IDENTITY; n]);
        let (mut v, mut a, mut f) = (vec![Motion::ZERO; n], vec![Motion::ZERO; n], vec![Force::ZERO; n]);
        for (i, joint) in model.joints.iter().enumerate() {
            let c = joint.coordinate;
            let s = motion_subspace(joint.kind);
            let x = joint.tree.then(&joint_transform(joint.kind, q[c]));
            let vj = s.scaled(qd[c]);
            let (vp, ap, pp) = match joint.parent {
                None => (Motion::ZERO, Motion::new(0.0, -g.x, -g.y), Transform::IDENTITY),
                Some(p) => (v[p], a[p], pose[p]),
            };
            v[i] = x.motion_to_child(vp) + vj;
            a[i] = x.motion_to_child(ap) + s.scaled(qdd[c]) + v[i].cross_motion(vj);
            pose[i] = pp.then(&x);
            xup[i] = x;
            let inertia = &model.bodies[i].inertia;
            f[i] = inertia.mul_motion(a[i]) + v[i].cross_force(inertia.mul_motion(v[i]))
                - pose[i].force_to_child(fext.per_body[i]);
        }
        let mut tau = vec![0.0; model.dof()];
        for (i, joint) in model.joints.iter().enumerate().rev() {
            tau[joint.coordinate] = motion_subspace(joint.kind).dot(f[i]);
            if let Some(p) = joint.parent {
                let fp = xup[i].force_to_parent(f[i]);
                f[p] += fp;
            }
        }
        (tau, f)
    }

    /// A fixed-base tree whose joints take the plans a floating base does not: a
    /// revolute root, revolute and planar joints after the body just before and after
    /// another (the y slider always follows its planar joint's x slider).
    fn every_plan() -> HumanModel {
        use crate::human::ModelSpec;
        use crate::test_models::{body, planar, revolute};
        let bodies = (0..5)
            .map(|i| {
                body(
                    &format!("b{i}"),
                    1.0 + i as f64,
                    [0.1, -0.05 * i as f64],
                    0.02 + 0.01 * i as f64,
                )
            })
            .collect();
        let joints = vec![
            revolute("j0", "a0", None, 0, 0.1, 0.9, 0.2),
            revolute("j1", "a1", Some(0), 1, 0.0, -0.3, -0.4),
            planar("j2", ["a2", "x2", "y2"], Some(1), 2, 0.05, -0.2, 0.3),
            planar("j3", ["a3", "x3", "y3"], Some(0), 3, -0.1, 0.1, -0.6),
            revolute("j4", "a4", Some(1), 4, 0.2, -0.1, 0.5),
        ];
        let coordinates = ["a0", "a1", "a2", "x2", "y2", "a3", "x3", "y3", "a4"]
            .map(String::from)
            .to_vec();
        let spec = ModelSpec {
            name: "every plan".into(),
            gravity: [0.3, -9.81],
            coordinates,
            bodies,
            joints,
            frames: vec![],
        };
        HumanModel::from_spec(&spec).expect("valid fixture")
    }

    /// [`every_plan`] has six of the seven plans a spec can give (the seventh, an x
    /// slider from the ground, is [`gait_like`]'s floating base).
    #[test]
    fn the_fixture_takes_every_reachable_plan() {
        let plans: std::collections::BTreeSet<String> = every_plan()
            .joints
            .iter()
            .map(|j| format!("{:?}", j.plan).split('(').next().unwrap().to_string())
            .collect();
        let expected = [
            "RevoluteGround",
            "RevoluteOther",
            "RevolutePrevious",
            "SliderXOther",
            "SliderXPrevious",
            "SliderYPrevious",
        ];
        for plan in expected {
            assert!(plans.contains(plan), "{plan} missing from {plans:?}");
        }
    }

    /// The baseline build of the RNEA and the version the CPU
    /// runs (AVX2 where it has it) give the same bits.
    #[test]
    fn every_compiled_version_gives_the_same_bits() {
        let model = gait_like();
        let n = model.dof();
        for seed in 0..50 {
            let x = |i: usize| (((i * 7919 + seed * 104_729) % 2000) as f64 / 1000.0 - 1.0) * 2.5;
            let state: Vec<f64> = (0..3 * n).map(x).collect();
            let (q, rest) = state.split_at(n);
            let (qd, qdd) = rest.split_at(n);
            let mut loads = ExternalForces::zeros(model.body_count());
            loads.add_point_force(n - 1, Vec2::new(x(1), x(2)), Vec2::new(300.0 * x(3), 800.0), x(4));
            let (mut dispatched, mut baseline) = (Data::new(&model), Data::new(&model));
            let g = Motion::new(0.0, -model.gravity.x, -model.gravity.y);
            for fext in [None, Some(&loads)] {
                rnea_in_field(&model, &mut dispatched, [q, qd, qdd], g, fext);
                rnea_baseline(&model, &mut baseline, [q, qd, qdd], g, fext);
                let bits = |d: &Data| {
                    let f = d.f.iter().flat_map(|f| [f.n, f.f.x, f.f.y]);
                    d.tau
                        .iter()
                        .copied()
                        .chain(f)
                        .map(f64::to_bits)
                        .collect::<Vec<_>>()
                };
                assert_eq!(bits(&dispatched), bits(&baseline), "state {seed}");
            }
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(300))]

        #[test]
        fn specialised_rnea_agrees_with_the_general_formulas_to_1e_12(
            state in prop::collection::vec(-3.0f64..3.0, 42),
            u in prop::collection::vec(-1.0f64..1.0, 42),
            which in 0..2usize,
        ) {
            let model = if which == 0 { gait_like() } else { every_plan() };
            let n = model.dof();
            let (q, rest) = state.split_at(n);
            let (qd, qdd) = rest.split_at(n);
            let mut loads = ExternalForces::zeros(model.body_count());
            for (b, w) in u.chunks_exact(3).take(model.body_count()).enumerate() {
                loads.add_point_force(b, Vec2::new(w[0], w[1]), Vec2::new(300.0 * w[2], 800.0 * w[0]), 5.0 * w[1]);
            }
            let (tau, f) = reference(&model, [q, qd, qdd], &loads);
            let mut data = Data::new(&model);
            for fext in [Some(&loads), None] {
                rnea(&model, &mut data, q, qd, qdd, fext);
                let (tau, f) = match fext {
                    Some(_) => (tau.clone(), f.clone()),
                    None => reference(&model, [q, qd, qdd], &ExternalForces::zeros(model.body_count())),
                };
                let scale = tau.iter().fold(1.0f64, |m, t| m.max(t.abs()));
                for (c, (x, y)) in data.tau.iter().zip(&tau).enumerate() {
                    prop_assert!((x - y).abs() <= 1e-12 * scale, "tau[{}]: {} vs {}", c, x, y);
                }
                for (j, e) in f.iter().enumerate() {
                    let w = data.f[j];
                    for (x, y) in [(w.n, e.n), (w.f.x, e.f.x), (w.f.y, e.f.y)] {
                        prop_assert!((x - y).abs() <= 1e-12 * scale, "f[{}]: {} vs {}", j, x, y);
                    }
                }
            }
        }
    }
}
