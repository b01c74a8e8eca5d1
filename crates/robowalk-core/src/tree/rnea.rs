//! RNEA on the 3D model (docs/model.md §16.4): generalized forces and the force each node
//! transmits, with external forces on bodies.

use super::data::{node_force, sweep, with_plan, TreeData};
use super::model::TreeModel;
use crate::spatial3::Force;

/// External loads: one spatial force per OpenSim body, ground coordinates, moment about
/// the ground origin.
#[derive(Clone, Debug, PartialEq)]
pub struct BodyForces {
    /// `(n, f)` per body.
    pub per_body: Vec<Force>,
}

impl BodyForces {
    /// No loads.
    pub fn zeros(body_count: usize) -> Self {
        BodyForces {
            per_body: vec![Force::ZERO; body_count],
        }
    }
}

/// RNEA: fills `data.tau` (coordinate order) and `data.f` (force transmitted into each
/// node from its parent, node coordinates) for state `(q, q̇, q̈)` under gravity and
/// `fext`. Per node (backward): `f = I a + v ×* I v − f_ext`, `τ_node = Sᵀ f`,
/// `τ_q += f′ τ_node`, `f_parent += X f`.
pub fn rnea(
    model: &TreeModel,
    data: &mut TreeData,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
    fext: Option<&BodyForces>,
) {
    rnea_in_field(model, data, [q, qd, qdd], -model.gravity, fext);
}

crate::dispatch::multiversion! {
    targets = ["avx2"];
    /// [`rnea`] with the ground accelerating at `a_ground` instead of `−g` (zero: no
    /// gravity; with `q̇ = q̈ = 0` the result is then the part linear in the loads).
    pub fn rnea_in_field(
        model: &TreeModel,
        data: &mut TreeData,
        state: [&[f64]; 3],
        a_ground: crate::spatial3::Vec3,
        fext: Option<&BodyForces>,
    ) = rnea_body, baseline rnea_baseline;
}

/// [`rnea_in_field`]'s body, compiled into each of its versions.
#[inline(always)]
fn rnea_body(
    model: &TreeModel,
    data: &mut TreeData,
    state: [&[f64]; 3],
    a_ground: crate::spatial3::Vec3,
    fext: Option<&BodyForces>,
) {
    let [q, qd, qdd] = state;
    let poses = fext.is_some() || model.needs_poses;
    // The sweep leaves each node's inertial force `I a + v ×* I v` in `data.f`.
    sweep::<true>(model, data, [q, qd, qdd], a_ground, poses);
    if let Some(ext) = fext {
        for (body, load) in model.bodies.iter().zip(&ext.per_body) {
            // Most bodies carry no load (the walk's GRF act on the feet alone).
            if let (Some(n), false) = (body.node, *load == Force::ZERO) {
                let f = data.pose[n].force_to_child(load);
                data.f[n] = data.f[n] - f;
            }
        }
    }
    backward_pass(model, data);
    for b in &model.balls {
        b.to_speed_forces(q, &mut data.tau);
    }
}

/// The backward pass: projects and accumulates node forces into `tau`.
#[inline(always)]
pub fn backward_pass(model: &TreeModel, data: &mut TreeData) {
    data.tau.iter_mut().for_each(|t| *t = 0.0);
    let nodes = &model.nodes[..];
    let n = nodes.len();
    let (forces, xups, slopes, tau) = (
        &mut data.f[..n],
        &data.xup[..n],
        &data.slope[..n],
        &mut data.tau[..],
    );
    // What node i − 1 receives from node i, kept in registers (a chain's usual case;
    // see the forward sweep); other parents accumulate in `data.f`.
    let mut from_next = Force::ZERO;
    for i in (0..n).rev() {
        let node = &nodes[i];
        let f = forces[i] + from_next;
        forces[i] = f;
        let (along, fp) = with_plan!(node.plan, node_force(&node.axis, &xups[i], &f));
        tau[node.coordinate] += slopes[i] * along;
        from_next = Force::ZERO;
        if let Some(p) = node.parent {
            if p + 1 == i {
                from_next = fp;
            } else {
                forces[p] += fp;
            }
        }
    }
}

/// Each joint's reaction on its child (docs/model.md §16.4), after [`rnea`] with the
/// nodes' poses (`fext` given or [`TreeModel::needs_poses`]; [`joint_reactions`] makes
/// sure): the force the joint transmits into its child's subtree, in ground axes, moment
/// about the child body frame's origin. `None` for a joint with no node (a weld).
pub fn joint_reaction(model: &TreeModel, data: &TreeData, joint: usize) -> Option<Force> {
    let first = model.nodes.iter().position(|n| n.joint == joint)?;
    let in_ground = data.pose[first].force_to_parent(&data.f[first]);
    let body = &model.bodies[model.joint_child[joint]];
    let origin = data.pose[body.node?].compose(&body.pose).p;
    Some(crate::spatial3::Pose::translation(origin).force_to_child(&in_ground))
}

/// RNEA, then every joint's reaction into `out` (`joints × 6`: moment, force; zeros for
/// a weld).
pub fn joint_reactions(
    model: &TreeModel,
    data: &mut TreeData,
    state: [&[f64]; 3],
    fext: Option<&BodyForces>,
    out: &mut [f64],
) {
    let [q, qd, qdd] = state;
    let empty;
    let loads = match fext {
        Some(f) => f,
        None => {
            // an explicit zero load makes rnea keep the ground poses the reactions need
            empty = BodyForces::zeros(model.body_count());
            &empty
        }
    };
    rnea(model, data, q, qd, qdd, Some(loads));
    for j in 0..model.joints.len() {
        let w = joint_reaction(model, data, j).unwrap_or(Force::ZERO);
        out[6 * j..6 * j + 3].copy_from_slice(w.n.as_slice());
        out[6 * j + 3..6 * j + 6].copy_from_slice(w.f.as_slice());
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spatial3::{Motion, Pose, Vec3};
    use crate::test_models::trees;
    use crate::tree::data::subspace;
    use crate::tree::model::{elementary, tests::random_tree};

    /// The general formulas the sweep was specialised from (docs/model.md §16.4):
    /// `X_up = X_tree ∘ E(d)`, `v = X_up v_p + S ḋ`, `a = X_up a_p + S d̈ + v ×ₘ S ḋ`,
    /// `f = I a + v ×* I v − ⁱX₀* f_ext`, `τ += f′ Sᵀ f`, `f_p += X_upᵀ f`, with full
    /// 6-D products and every pose composed.
    fn reference(model: &TreeModel, state: [&[f64]; 3], fext: &BodyForces) -> (Vec<f64>, Vec<Force>) {
        let [q, qd, qdd] = state;
        let n = model.nodes.len();
        let (mut xup, mut pose) = (vec![Pose::IDENTITY; n], vec![Pose::IDENTITY; n]);
        let (mut v, mut a, mut slope) = (vec![Motion::ZERO; n], vec![Motion::ZERO; n], vec![0.0; n]);
        let a0 = Motion::new(Vec3::zeros(), -model.gravity);
        for (i, node) in model.nodes.iter().enumerate() {
            let c = node.coordinate;
            let (d, d1, d2) = node.function.eval(q[c]);
            let x = node.tree.compose(&elementary(node.kind, &node.axis, d));
            let s = subspace(node.kind, &node.axis);
            let vj = s.scale(d1 * qd[c]);
            let (vp, ap, pp) = match node.parent {
                None => (Motion::ZERO, a0, Pose::IDENTITY),
                Some(p) => (v[p], a[p], pose[p]),
            };
            v[i] = x.motion_to_child(&vp) + vj;
            let sdd = s.scale(d1 * qdd[c] + d2 * qd[c] * qd[c]);
            a[i] = x.motion_to_child(&ap) + sdd + v[i].cross_motion(&vj);
            (pose[i], xup[i], slope[i]) = (pp.compose(&x), x, d1);
        }
        let mut f: Vec<Force> = model
            .nodes
            .iter()
            .enumerate()
            .map(|(i, nd)| nd.inertia.apply(&a[i]) + v[i].cross_force(&nd.inertia.apply(&v[i])))
            .collect();
        for (body, load) in model.bodies.iter().zip(&fext.per_body) {
            if let Some(nd) = body.node {
                f[nd] = f[nd] - pose[nd].force_to_child(load);
            }
        }
        let mut tau = vec![0.0; model.dof()];
        for (i, node) in model.nodes.iter().enumerate().rev() {
            tau[node.coordinate] += slope[i] * subspace(node.kind, &node.axis).dot(&f[i]);
            if let Some(p) = node.parent {
                let fp = xup[i].force_to_parent(&f[i]);
                f[p] += fp;
            }
        }
        (tau, f)
    }

    fn check(model: &TreeModel, seed: u64) {
        let n = model.dof();
        let x = |i: usize| (((i as u64 * 7919 + seed * 104_729) % 2000) as f64 / 1000.0 - 1.0) * 1.5;
        let state: Vec<f64> = (0..3 * n).map(x).collect();
        let (q, rest) = state.split_at(n);
        let (qd, qdd) = rest.split_at(n);
        let mut loads = BodyForces::zeros(model.body_count());
        for (b, w) in loads.per_body.iter_mut().enumerate().skip(seed as usize % 2) {
            let k = 6 * b + n;
            *w = Force::new(
                Vec3::new(x(k), x(k + 1), x(k + 2)) * 20.0,
                Vec3::new(x(k + 3), x(k + 4), x(k + 5)) * 300.0,
            );
        }
        let (tau, f) = reference(model, [q, qd, qdd], &loads);
        let mut data = TreeData::new(model);
        rnea(model, &mut data, q, qd, qdd, Some(&loads));
        let scale = tau.iter().fold(1.0f64, |m, t| m.max(t.abs()));
        for (c, (got, want)) in data.tau.iter().zip(&tau).enumerate() {
            assert!((got - want).abs() <= 1e-12 * scale, "tau[{c}]: {got} vs {want}");
        }
        for (i, (got, want)) in data.f.iter().zip(&f).enumerate() {
            let e = (got.n - want.n).abs().max() + (got.f - want.f).abs().max();
            assert!(e <= 1e-12 * scale, "f[{i}]: {got:?} vs {want:?}");
        }
    }

    /// The baseline build of the RNEA and the version the CPU
    /// runs (AVX2 where it has it) give the same bits.
    #[test]
    fn every_compiled_version_gives_the_same_bits() {
        let models = (0..20).map(|seed| random_tree(8, seed));
        let fixtures = [trees::gait2392(), trees::rajagopal2016()].map(|s| TreeModel::new(&s).unwrap());
        for (seed, model) in models.chain(fixtures).enumerate() {
            let n = model.dof();
            let x = |i: usize| (((i * 7919 + seed * 104_729) % 2000) as f64 / 1000.0 - 1.0) * 1.5;
            let state: Vec<f64> = (0..3 * n).map(x).collect();
            let (q, rest) = state.split_at(n);
            let (qd, qdd) = rest.split_at(n);
            let mut loads = BodyForces::zeros(model.body_count());
            loads.per_body[0] = Force::new(Vec3::new(x(1), x(2), x(3)), Vec3::new(x(4), x(5), x(6)) * 300.0);
            let (mut dispatched, mut baseline) = (TreeData::new(&model), TreeData::new(&model));
            for fext in [None, Some(&loads)] {
                rnea_in_field(&model, &mut dispatched, [q, qd, qdd], -model.gravity, fext);
                rnea_baseline(&model, &mut baseline, [q, qd, qdd], -model.gravity, fext);
                let bits = |d: &TreeData| {
                    let f = d.f.iter().flat_map(|f| f.n.iter().chain(f.f.iter()).copied());
                    d.tau
                        .iter()
                        .copied()
                        .chain(f)
                        .map(f64::to_bits)
                        .collect::<Vec<_>>()
                };
                assert_eq!(bits(&dispatched), bits(&baseline), "model {seed}");
            }
        }
    }

    /// Every node plan's straight-line code against the general formulas.
    #[test]
    fn specialised_rnea_agrees_with_the_general_formulas_to_1e_12() {
        let mut plans = std::collections::BTreeSet::new();
        let mut seen = |model: &TreeModel| {
            plans.extend(model.nodes.iter().map(|n| format!("{:?}", n.plan)));
        };
        for seed in 0..40 {
            let model = random_tree(8, seed);
            check(&model, seed);
            seen(&model);
        }
        for spec in [trees::gait2392(), trees::rajagopal2016()] {
            let model = TreeModel::new(&spec).unwrap();
            if model.balls.is_empty() && !model.needs_poses {
                for seed in 0..4 {
                    check(&model, seed);
                }
                seen(&model);
            }
        }
        // Every plan (8 kinds, the axis ones for each of e_x, e_y, e_z) is checked.
        assert_eq!(plans.len(), 16, "plans checked: {plans:?}");
    }
}
