//! RNEA on the 3D model (docs/model.md §16.4): generalized forces and the force each node
//! transmits, with external forces on bodies.

use super::data::{sweep, TreeData};
use super::model::TreeModel;
use super::model::{AxisKind, Shape};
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

/// [`rnea`] with the ground accelerating at `a_ground` instead of `−g` (zero: no
/// gravity; with `q̇ = q̈ = 0` the result is then the part linear in the loads).
pub fn rnea_in_field(
    model: &TreeModel,
    data: &mut TreeData,
    state: [&[f64]; 3],
    a_ground: crate::spatial3::Vec3,
    fext: Option<&BodyForces>,
) {
    let [q, qd, qdd] = state;
    let poses = fext.is_some() || model.needs_poses;
    sweep(model, data, [q, qd, qdd], a_ground, poses);
    for (i, node) in model.nodes.iter().enumerate() {
        data.f[i] = if node.massless {
            Force::ZERO
        } else {
            let iv = node.inertia.apply(&data.v[i]);
            node.inertia.apply(&data.a[i]) + data.v[i].cross_force(&iv)
        };
    }
    if let Some(ext) = fext {
        for (b, body) in model.bodies.iter().enumerate() {
            if let Some(n) = body.node {
                let f = data.pose[n].force_to_child(&ext.per_body[b]);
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
pub fn backward_pass(model: &TreeModel, data: &mut TreeData) {
    data.tau.iter_mut().for_each(|t| *t = 0.0);
    for i in (0..model.nodes.len()).rev() {
        let node = &model.nodes[i];
        // Sᵀ f for a unit axis: the moment (rotation) or force (translation) along it.
        let along = match node.kind {
            AxisKind::Rotation => node.axis.dot(&data.f[i].n),
            AxisKind::Translation => node.axis.dot(&data.f[i].f),
        };
        data.tau[node.coordinate] += data.slope[i] * along;
        if let Some(p) = node.parent {
            let x = &data.xup[i];
            let fp = match node.shape {
                Shape::Rotation => x.force_to_parent_rotated(&data.f[i]),
                Shape::AxisRotation(k) => x.force_to_parent_about(k, &data.f[i]),
                Shape::Translation => x.force_to_parent_shifted(&data.f[i]),
                Shape::General => x.force_to_parent(&data.f[i]),
            };
            data.f[p] += fp;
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
