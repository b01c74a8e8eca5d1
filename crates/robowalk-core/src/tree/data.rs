//! Work buffers of the 3D model (Pinocchio's *data*) and the forward sweep every
//! algorithm shares (docs/model.md §16.4): node poses, velocities and accelerations.

use super::model::{AxisKind, Shape, SimbodyHdot, TreeModel};
use crate::spatial3::{
    axis_angle_sin_cos, axis_rotation, cross, mat_mul, mat_mul_axis, mul, Force, Inertia, Motion, Pose, Vec3,
};

/// Per-node buffers, allocated once per model and per thread.
#[derive(Clone, Debug)]
pub struct TreeData {
    /// Node frame in its parent node (`X_up`).
    pub xup: Vec<Pose>,
    /// Node frame in ground.
    pub pose: Vec<Pose>,
    /// Spatial velocity, node coordinates.
    pub v: Vec<Motion>,
    /// Spatial acceleration, node coordinates (includes `−g` when gravity is on).
    pub a: Vec<Motion>,
    /// Force transmitted into the node from its parent, node coordinates.
    pub f: Vec<Force>,
    /// `f′(q)` of each node's function (the hinge matrix's entries).
    pub slope: Vec<f64>,
    /// `ḋ = f′(q) q̇` of each node.
    pub rate: Vec<f64>,
    /// Composite inertias (CRBA).
    pub ic: Vec<Inertia>,
    /// Generalized forces, coordinate order.
    pub tau: Vec<f64>,
    /// The chain's coordinate rates and accelerations when a Ball or Free joint's speeds
    /// are angular velocities (scratch of [`sweep`]).
    pub rates: Vec<f64>,
    /// See `rates`.
    pub accels: Vec<f64>,
    /// `dof` zeros (zero speeds and accelerations for the CRBA's sweep, no allocation).
    pub zeros: Vec<f64>,
    /// Scratch of the sweep, per node: `d = f(q)` and `f″(q)`, the rotation angle
    /// (zero for a translation), and its sine and cosine, computed together
    /// ([`crate::trig::sin_cos_slice`]).
    value: Vec<f64>,
    curvature: Vec<f64>,
    angle: Vec<f64>,
    sin: Vec<f64>,
    cos: Vec<f64>,
}

impl TreeData {
    /// Buffers for `model`.
    pub fn new(model: &TreeModel) -> TreeData {
        let n = model.nodes.len();
        TreeData {
            xup: vec![Pose::IDENTITY; n],
            pose: vec![Pose::IDENTITY; n],
            v: vec![Motion::ZERO; n],
            a: vec![Motion::ZERO; n],
            f: vec![Force::ZERO; n],
            slope: vec![0.0; n],
            rate: vec![0.0; n],
            ic: vec![Inertia::ZERO; n],
            tau: vec![0.0; model.dof()],
            rates: vec![0.0; model.dof()],
            accels: vec![0.0; model.dof()],
            zeros: vec![0.0; model.dof()],
            value: vec![0.0; n],
            curvature: vec![0.0; n],
            angle: vec![0.0; crate::trig::padded(n)],
            sin: vec![0.0; crate::trig::padded(n)],
            cos: vec![0.0; crate::trig::padded(n)],
        }
    }
}

/// The node's motion subspace: a unit rotation about, or translation along, its axis.
#[inline]
pub fn subspace(kind: AxisKind, axis: &Vec3) -> Motion {
    match kind {
        AxisKind::Rotation => Motion::new(*axis, Vec3::zeros()),
        AxisKind::Translation => Motion::new(Vec3::zeros(), *axis),
    }
}

/// Forward sweep: `xup`, `pose`, `v`, `a` and `slope` for state `(q, q̇, q̈)`.
/// `base_acceleration` is the ground's spatial acceleration in ground (`−g` for
/// dynamics, zero for kinematics).
///
/// Per node, with `d = f(q)`, `ḋ = f′ q̇`, `d̈ = f′ q̈ + f″ q̇²`:
/// `v = X v_parent + S ḋ`, `a = X a_parent + S d̈ + v × S ḋ`.
pub fn forward_sweep(
    model: &TreeModel,
    data: &mut TreeData,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
    base_acceleration: Vec3,
) {
    sweep(model, data, [q, qd, qdd], base_acceleration, true);
}

/// The forward sweep; `poses`: also each node's pose in ground (RNEA without loads and
/// without Simbody's CustomJoint term does not need them).
#[inline(always)]
pub fn sweep(
    model: &TreeModel,
    data: &mut TreeData,
    state: [&[f64]; 3],
    base_acceleration: Vec3,
    poses: bool,
) {
    if model.balls.is_empty() {
        sweep_rates(model, data, state, base_acceleration, poses);
        return;
    }
    // Ball and Free joints: OpenSim's speeds to the chain's rates (super::ball).
    let [q, u, udot] = state;
    let (mut rates, mut accels) = (std::mem::take(&mut data.rates), std::mem::take(&mut data.accels));
    rates.copy_from_slice(u);
    accels.copy_from_slice(udot);
    for b in &model.balls {
        b.to_rates(q, u, udot, &mut rates, &mut accels);
    }
    sweep_rates(model, data, [q, &rates, &accels], base_acceleration, poses);
    data.rates = rates;
    data.accels = accels;
}

/// The sweep on the chain's own coordinate rates.
#[inline(always)]
fn sweep_rates(
    model: &TreeModel,
    data: &mut TreeData,
    state: [&[f64]; 3],
    base_acceleration: Vec3,
    poses: bool,
) {
    let [q, qd, qdd] = state;
    let a0 = Motion::new(Vec3::zeros(), base_acceleration);
    node_values(model, data, q);
    // The previous node's motion and pose, kept in registers: in a chain the parent is
    // usually the node just before, and reading back what was just stored, in pieces of
    // other widths, would stall on the store.
    let mut previous = (Motion::ZERO, a0, Pose::IDENTITY);
    for (i, node) in model.nodes.iter().enumerate() {
        let c = node.coordinate;
        let (d, d1, d2) = (data.value[i], data.slope[i], data.curvature[i]);
        let (qd_c, qdd_c) = (qd[c], qdd[c]);
        let rate = d1 * qd_c;
        let accel = d1 * qdd_c + d2 * qd_c * qd_c;
        let xup = node_pose(node, d, (data.sin[i], data.cos[i]));
        let (vp, ap, pose_p) = match node.parent {
            None => (Motion::ZERO, a0, None),
            Some(p) if p + 1 == i => (previous.0, previous.1, Some(previous.2)),
            Some(p) => (data.v[p], data.a[p], Some(data.pose[p])),
        };
        let pose = match pose_p {
            Some(parent) if poses => compose_shaped(&parent, &xup, node.shape),
            _ => xup,
        };
        let (vc, ac) = match node.shape {
            Shape::Rotation => (xup.motion_to_child_rotated(&vp), xup.motion_to_child_rotated(&ap)),
            Shape::AxisRotation(k) => (
                xup.motion_to_child_about(k, &vp),
                xup.motion_to_child_about(k, &ap),
            ),
            Shape::Translation => (xup.motion_to_child_shifted(&vp), xup.motion_to_child_shifted(&ap)),
            Shape::General => (xup.motion_to_child(&vp), xup.motion_to_child(&ap)),
        };
        let (v, mut a) = add_joint_motion(node.kind, &node.axis, vc, ac, rate, accel);
        data.xup[i] = xup;
        data.rate[i] = rate;
        if poses {
            data.pose[i] = pose;
        }
        if let Some(h) = &model.simbody_hdot[i] {
            let delta = simbody_hdot_term(model, data, h);
            a.w += pose.r.transpose() * delta;
        }
        data.v[i] = v;
        data.a[i] = a;
        previous = (v, a, pose);
    }
}

/// Each node's `(f(q), f′(q), f″(q))` into `value`, `slope`, `curvature`, and the sine
/// and cosine of each rotation's angle (`±d` about a coordinate axis, else `d`), all
/// rotations at once.
#[inline(always)]
fn node_values(model: &TreeModel, data: &mut TreeData, q: &[f64]) {
    let n = model.nodes.len();
    let (values, slopes, curvatures) = (
        &mut data.value[..n],
        &mut data.slope[..n],
        &mut data.curvature[..n],
    );
    for (i, node) in model.nodes.iter().enumerate() {
        let (d, d1, d2) = node.function.eval_inline(q[node.coordinate]);
        (values[i], slopes[i], curvatures[i]) = (d, d1, d2);
        data.angle[i] = match (node.kind, node.aligned) {
            // Rot(±e_k, d) = Rot(e_k, ±d).
            (AxisKind::Rotation, Some(k)) => node.axis[k] * d,
            (AxisKind::Rotation, None) => d,
            (AxisKind::Translation, _) => 0.0,
        };
    }
    crate::trig::sin_cos_slice(&data.angle, &mut data.sin, &mut data.cos);
}

/// `parent ∘ xup` for an `xup` of the given shape, without the products by its zero
/// origin (rotations) or unit axes (translations): the same values as
/// [`Pose::compose`].
#[inline(always)]
fn compose_shaped(parent: &Pose, xup: &Pose, shape: Shape) -> Pose {
    match shape {
        Shape::AxisRotation(k) => Pose::new(mat_mul_axis(&parent.r, k, &xup.r), parent.p),
        Shape::Rotation => Pose::new(mat_mul(&parent.r, &xup.r), parent.p),
        Shape::Translation => Pose::new(parent.r, mul(&parent.r, &xup.p) + parent.p),
        Shape::General => parent.compose(xup),
    }
}

/// `X_up = X_tree ∘ E(d)` with the elementary motion's zeros skipped: a rotation keeps
/// the tree's origin (`R_tree · 0 + p_tree`), a translation keeps its axes (`R_tree · 1`),
/// so only `R_tree E` or `R_tree (a d)` is computed (the same values as the full
/// composition).
#[inline(always)]
fn node_pose(node: &super::model::Node, d: f64, (s, c): (f64, f64)) -> Pose {
    let tree = &node.tree;
    match node.kind {
        AxisKind::Rotation => {
            // `s`, `c`: of the rotation's angle, see [`node_values`].
            let e = match node.aligned {
                Some(k) => axis_rotation(k, s, c),
                None => axis_angle_sin_cos(&node.axis, s, c),
            };
            match (node.tree_is_identity, node.aligned) {
                (true, _) => Pose::new(e, Vec3::zeros()),
                (false, Some(k)) => Pose::new(mat_mul_axis(&tree.r, k, &e), tree.p),
                (false, None) => Pose::new(mat_mul(&tree.r, &e), tree.p),
            }
        }
        AxisKind::Translation => {
            let t = node.axis * d;
            if node.tree_is_identity {
                Pose::translation(t)
            } else {
                Pose::new(tree.r, mul(&tree.r, &t) + tree.p)
            }
        }
    }
}

/// The joint's own terms of `v = X v_p + S ḋ`, `a = X a_p + S d̈ + v ×ₘ S ḋ` for a unit
/// axis `s` (docs/model.md §16.4), without the products by the zero half of `S`:
/// rotation `S ḋ = (s ḋ, 0)`: `v ×ₘ S ḋ = (ω × s ḋ, v × s ḋ)`;
/// translation `S ḋ = (0, s ḋ)`: `v ×ₘ S ḋ = (0, ω × s ḋ)`.
#[inline(always)]
fn add_joint_motion(
    kind: AxisKind,
    s: &Vec3,
    vc: Motion,
    ac: Motion,
    rate: f64,
    accel: f64,
) -> (Motion, Motion) {
    let sd = s * rate;
    match kind {
        AxisKind::Rotation => {
            let v = Motion::new(vc.w + sd, vc.v);
            let a = Motion::new(ac.w + s * accel + cross(&v.w, &sd), ac.v + cross(&v.v, &sd));
            (v, a)
        }
        AxisKind::Translation => {
            let v = Motion::new(vc.w, vc.v + sd);
            let a = Motion::new(ac.w, ac.v + s * accel + cross(&v.w, &sd));
            (v, a)
        }
    }
}

/// Simbody's extra angular acceleration of a CustomJoint ([`SimbodyHdot`]), ground axes.
fn simbody_hdot_term(model: &TreeModel, data: &TreeData, h: &SimbodyHdot) -> Vec3 {
    // W_k ṙ_k (the axis in ground times its rate) and W_k per rotation slot.
    let mut w = [Vec3::zeros(); 3];
    let mut wr = [Vec3::zeros(); 3];
    let mut coord = [usize::MAX; 3];
    for (k, node) in h.rotations.iter().enumerate() {
        if let Some(n) = *node {
            w[k] = data.pose[n].r * model.nodes[n].axis;
            wr[k] = w[k] * data.rate[n];
            coord[k] = model.nodes[n].coordinate;
        }
    }
    let omega1: Vec3 = (0..3).filter(|&k| coord[k] == h.first).map(|k| wr[k]).sum();
    let omega2: Vec3 = (0..3)
        .filter(|&k| coord[k] != usize::MAX && Some(coord[k]) != h.third)
        .map(|k| wr[k])
        .sum();
    (omega1 - wr[0]).cross(&wr[1]) + (omega2 - wr[0] - wr[1]).cross(&wr[2])
}
