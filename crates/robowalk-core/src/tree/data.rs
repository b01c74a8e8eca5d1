//! Work buffers of the 3D model (Pinocchio's *data*) and the forward sweep every
//! algorithm shares (docs/model.md §16.4): node poses, velocities and accelerations.

use super::model::{AxisKind, SimbodyHdot, TreeModel};
use crate::spatial3::{
    add_along, add_cross_axis, axis_angle_sin_cos, axis_rotation, component, cross, mat_mul, mat_mul_axis,
    mul, mul_axis_add, Force, Inertia, Motion, Pose, Vec3,
};

/// Per-node buffers, allocated once per model and per thread.
#[derive(Clone, Debug)]
pub struct TreeData {
    /// Node frame in its parent node (`X_up`). The entries a node's plan keeps constant
    /// (an axis rotation's row and column `k`, a rotation's zero translation, a
    /// translation's unit axes) are the identity's, set once by [`TreeData::new`]; the
    /// sweep stores the others ([`store_xup`]).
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
    /// (`0 · d` for a translation, whose sine and cosine are not read), and its sine
    /// and cosine, computed together ([`crate::trig::sin_cos_slice`]).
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
    sweep::<false>(model, data, [q, qd, qdd], base_acceleration, true);
}

/// The forward sweep; `poses`: also each node's pose in ground (RNEA without loads and
/// without Simbody's CustomJoint term does not need them). `FORCES`: also each node's
/// inertial force `f = I a + v ×* I v` into `data.f` (zero for a massless node), while
/// its `v` and `a` are at hand (RNEA).
#[inline(always)]
pub fn sweep<const FORCES: bool>(
    model: &TreeModel,
    data: &mut TreeData,
    state: [&[f64]; 3],
    base_acceleration: Vec3,
    poses: bool,
) {
    if model.balls.is_empty() {
        sweep_shaped::<FORCES>(model, data, state, base_acceleration, poses);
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
    sweep_shaped::<FORCES>(model, data, [q, &rates, &accels], base_acceleration, poses);
    data.rates = rates;
    data.accels = accels;
}

/// [`sweep_rates`] compiled with and without the poses (without, the compiler drops
/// every pose product and keeps fewer values live).
#[inline(always)]
fn sweep_shaped<const FORCES: bool>(
    model: &TreeModel,
    data: &mut TreeData,
    state: [&[f64]; 3],
    base_acceleration: Vec3,
    poses: bool,
) {
    if poses {
        sweep_rates::<FORCES, true>(model, data, state, base_acceleration);
    } else {
        sweep_rates::<FORCES, false>(model, data, state, base_acceleration);
    }
}

/// The sweep on the chain's own coordinate rates.
#[inline(always)]
fn sweep_rates<const FORCES: bool, const POSES: bool>(
    model: &TreeModel,
    data: &mut TreeData,
    state: [&[f64]; 3],
    base_acceleration: Vec3,
) {
    let [q, qd, qdd] = state;
    let a0 = Motion::new(Vec3::zeros(), base_acceleration);
    node_values(model, data, q);
    // Cut to one length: one bounds check covers both reads of a coordinate.
    let len = qd.len().min(qdd.len());
    let (qd, qdd) = (&qd[..len], &qdd[..len]);
    // Every per-node buffer cut to the node count once (no bounds checks, no reloads of
    // the buffers' addresses after each store).
    let nodes = &model.nodes[..];
    let n = nodes.len();
    let (values, slopes, curvatures) = (&data.value[..n], &data.slope[..n], &data.curvature[..n]);
    let (sines, cosines) = (&data.sin[..n], &data.cos[..n]);
    let (xups, ground, vs, accs) = (
        &mut data.xup[..n],
        &mut data.pose[..n],
        &mut data.v[..n],
        &mut data.a[..n],
    );
    let (rates, forces, hdots) = (&mut data.rate[..n], &mut data.f[..n], &model.simbody_hdot[..n]);
    let mut out = Outputs {
        nodes,
        xups,
        ground,
        vs,
        accs,
        rates,
        forces,
        hdots,
    };
    // The previous node's motion, kept in registers: in a chain the parent is usually
    // the node just before, and reading back what was just stored, in pieces of other
    // widths, would stall on the store. Its pose is read back (carrying it too spills
    // more than the load costs: Rajagopal's sweep, which needs the poses, is faster so).
    let mut previous = (Motion::ZERO, a0);
    // (by index: the compiler then knows `i < n` for every buffer)
    for i in 0..n {
        let node = &nodes[i];
        let c = node.coordinate;
        let (d, d1, d2) = (values[i], slopes[i], curvatures[i]);
        let (qd_c, qdd_c) = (qd[c], qdd[c]);
        let rate = d1 * qd_c;
        let accel = d1 * qdd_c + d2 * qd_c * qd_c;
        let (vp, ap) = match node.parent {
            None => (Motion::ZERO, a0),
            Some(p) if p + 1 == i => previous,
            Some(p) => (out.vs[p], out.accs[p]),
        };
        // (read only when used: a bounds check is not dropped with an unused value)
        let parent = if POSES {
            node.parent.map(|p| out.ground[p])
        } else {
            None
        };
        let joint = Joint {
            d,
            sin_cos: (sines[i], cosines[i]),
            rate,
            accel,
        };
        previous = with_plan!(
            node.plan,
            node_step::<{ FORCES }, { POSES }>(&mut out, i, node, &joint, [&vp, &ap], parent.as_ref())
        );
    }
}

/// The sweep's per-node outputs, cut to the node count.
struct Outputs<'a> {
    nodes: &'a [super::model::Node],
    xups: &'a mut [Pose],
    ground: &'a mut [Pose],
    vs: &'a mut [Motion],
    accs: &'a mut [Motion],
    rates: &'a mut [f64],
    forces: &'a mut [Force],
    hdots: &'a [Option<SimbodyHdot>],
}

/// Node `i` of the sweep, [`node_motion`] and what follows it compiled per plan (the
/// results go to their buffers from registers, not through one merged value): stores
/// `X_up`, the rate, the pose, Simbody's term, `v`, `a` and the inertial force; returns
/// `(v, a)` for the next node.
#[inline(always)]
fn node_step<const F: u8, const K: usize, const FORCES: bool, const POSES: bool>(
    out: &mut Outputs<'_>,
    i: usize,
    node: &super::model::Node,
    joint: &Joint,
    parents: [&Motion; 2],
    parent: Option<&Pose>,
) -> (Motion, Motion) {
    let (xup, v, mut a, pose) = node_motion::<F, K>(node, joint, parents, parent);
    store_xup::<F, K>(&mut out.xups[i], &xup);
    out.rates[i] = joint.rate;
    if POSES {
        out.ground[i] = pose;
        // (a model with Simbody's term always has the poses: `needs_poses`)
        if let Some(h) = &out.hdots[i] {
            let delta = simbody_hdot_term(out.nodes, out.ground, out.rates, h);
            a.w += pose.r.transpose() * delta;
        }
    }
    out.vs[i] = v;
    out.accs[i] = a;
    if FORCES {
        out.forces[i] = if node.massless {
            Force::ZERO
        } else {
            let iv = node.inertia.apply(&v);
            node.inertia.apply(&a) + v.cross_force(&iv)
        };
    }
    (v, a)
}

/// `X_up` of a node of [`family`] `F` about or along `e_K` into `to`, but the entries
/// its plan keeps constant (the identity's, which `to` holds from [`TreeData::new`]).
#[inline(always)]
fn store_xup<const F: u8, const K: usize>(to: &mut Pose, x: &Pose) {
    use family::*;
    match F {
        TURN_AXIS => {
            // The plane of e_K: rows and columns (K + 1, K + 2) mod 3.
            let (i, j) = ((K + 1) % 3, (K + 2) % 3);
            let (t, r) = (&mut to.r.data.0, &x.r.data.0);
            (t[i][i], t[i][j], t[j][i], t[j][j]) = (r[i][i], r[i][j], r[j][i], r[j][j]);
        }
        TURN => to.r = x.r,
        SLIDE_AXIS | SLIDE => to.p = x.p,
        _ => *to = *x,
    }
}

/// A node's displacement `d = f(q)`, the sine and cosine of its rotation's angle
/// ([`node_values`]), its rate `ḋ` and acceleration `d̈`.
struct Joint {
    d: f64,
    sin_cos: (f64, f64),
    rate: f64,
    accel: f64,
}

/// The families of [`Plan`], as [`node_motion`]'s and [`node_force`]'s constant
/// parameter (with the axis `k` as the other), so that each plan and axis gets its own
/// straight-line code.
pub(crate) mod family {
    pub const TURN_AXIS: u8 = 0;
    pub const TURN: u8 = 1;
    pub const TURN_AXIS_AFTER: u8 = 2;
    pub const TURN_AFTER: u8 = 3;
    pub const SLIDE_AXIS: u8 = 4;
    pub const SLIDE: u8 = 5;
    pub const SLIDE_AXIS_AFTER: u8 = 6;
    pub const SLIDE_AFTER: u8 = 7;
}

/// `f::<FAMILY, K>(args)` for the node's [`Plan`] (see [`family`]);
/// `f::<G, ...>(args)` calls `f::<FAMILY, K, G, ...>(args)`.
macro_rules! with_plan {
    ($plan:expr, $f:ident $(::<$($g:tt),*>)?($($arg:expr),*)) => {{
        use $crate::tree::data::family::*;
        use $crate::tree::model::Plan;
        match $plan {
            Plan::TurnAxis(0) => $f::<TURN_AXIS, 0 $($(, $g)*)?>($($arg),*),
            Plan::TurnAxis(1) => $f::<TURN_AXIS, 1 $($(, $g)*)?>($($arg),*),
            Plan::TurnAxis(_) => $f::<TURN_AXIS, 2 $($(, $g)*)?>($($arg),*),
            Plan::Turn => $f::<TURN, 0 $($(, $g)*)?>($($arg),*),
            Plan::TurnAxisAfter(0) => $f::<TURN_AXIS_AFTER, 0 $($(, $g)*)?>($($arg),*),
            Plan::TurnAxisAfter(1) => $f::<TURN_AXIS_AFTER, 1 $($(, $g)*)?>($($arg),*),
            Plan::TurnAxisAfter(_) => $f::<TURN_AXIS_AFTER, 2 $($(, $g)*)?>($($arg),*),
            Plan::TurnAfter => $f::<TURN_AFTER, 0 $($(, $g)*)?>($($arg),*),
            Plan::SlideAxis(0) => $f::<SLIDE_AXIS, 0 $($(, $g)*)?>($($arg),*),
            Plan::SlideAxis(1) => $f::<SLIDE_AXIS, 1 $($(, $g)*)?>($($arg),*),
            Plan::SlideAxis(_) => $f::<SLIDE_AXIS, 2 $($(, $g)*)?>($($arg),*),
            Plan::Slide => $f::<SLIDE, 0 $($(, $g)*)?>($($arg),*),
            Plan::SlideAxisAfter(0) => $f::<SLIDE_AXIS_AFTER, 0 $($(, $g)*)?>($($arg),*),
            Plan::SlideAxisAfter(1) => $f::<SLIDE_AXIS_AFTER, 1 $($(, $g)*)?>($($arg),*),
            Plan::SlideAxisAfter(_) => $f::<SLIDE_AXIS_AFTER, 2 $($(, $g)*)?>($($arg),*),
            Plan::SlideAfter => $f::<SLIDE_AFTER, 0 $($(, $g)*)?>($($arg),*),
        }
    }};
}
pub(crate) use with_plan;

/// One node's `X_up`, velocity, acceleration and pose in ground (`parent ∘ X_up`; `X_up`
/// without a parent pose) from its parent's `[v_p, a_p]`, for a node of [`family`] `F`
/// about or along `e_K`: `X_up = X_tree ∘ E(d)` with the elementary motion's zeros
/// skipped (a rotation keeps the tree's origin, `R_tree · 0 + p_tree`; a translation
/// keeps its axes, `R_tree · 1`), the same values as the full composition; then
/// `v = X v_p + S ḋ`, `a = X a_p + S d̈ + v ×ₘ S ḋ` ([`add_joint_motion`]).
#[inline(always)]
fn node_motion<const F: u8, const K: usize>(
    node: &super::model::Node,
    joint: &Joint,
    [vp, ap]: [&Motion; 2],
    parent: Option<&Pose>,
) -> (Pose, Motion, Motion, Pose) {
    use family::*;
    let (tree, axis, d, (s, c)) = (&node.tree, &node.axis, joint.d, joint.sin_cos);
    let (xup, vc, ac, pose) = match F {
        TURN_AXIS => {
            let e = axis_rotation(K, s, c);
            let x = Pose::new(e, Vec3::zeros());
            let pose = parent.map_or(x, |p| Pose::new(mat_mul_axis(&p.r, K, &e), p.p));
            (
                x,
                x.motion_to_child_about(K, vp),
                x.motion_to_child_about(K, ap),
                pose,
            )
        }
        TURN => {
            let e = axis_angle_sin_cos(axis, s, c);
            let x = Pose::new(e, Vec3::zeros());
            let pose = parent.map_or(x, |p| Pose::new(mat_mul(&p.r, &e), p.p));
            (
                x,
                x.motion_to_child_rotated(vp),
                x.motion_to_child_rotated(ap),
                pose,
            )
        }
        TURN_AXIS_AFTER => general_step(
            Pose::new(mat_mul_axis(&tree.r, K, &axis_rotation(K, s, c)), tree.p),
            [vp, ap],
            parent,
        ),
        TURN_AFTER => general_step(
            Pose::new(mat_mul(&tree.r, &axis_angle_sin_cos(axis, s, c)), tree.p),
            [vp, ap],
            parent,
        ),
        SLIDE_AXIS => {
            let x = Pose::translation(axis * d);
            let along = component(&x.p, K);
            let pose = parent.map_or(x, |p| Pose::new(p.r, mul_axis_add(&p.r, K, along, &p.p)));
            (
                x,
                x.motion_to_child_along(K, vp),
                x.motion_to_child_along(K, ap),
                pose,
            )
        }
        SLIDE => {
            let x = Pose::translation(axis * d);
            let pose = parent.map_or(x, |p| Pose::new(p.r, mul(&p.r, &x.p) + p.p));
            (
                x,
                x.motion_to_child_shifted(vp),
                x.motion_to_child_shifted(ap),
                pose,
            )
        }
        SLIDE_AXIS_AFTER => general_step(
            Pose::new(tree.r, mul_axis_add(&tree.r, K, component(axis, K) * d, &tree.p)),
            [vp, ap],
            parent,
        ),
        _ => general_step(
            Pose::new(tree.r, mul(&tree.r, &(axis * d)) + tree.p),
            [vp, ap],
            parent,
        ),
    };
    let (rate, accel) = (joint.rate, joint.accel);
    let (v, a) = match F {
        TURN_AXIS | TURN_AXIS_AFTER => {
            add_joint_motion_axis(AxisKind::Rotation, K, axis, vc, ac, rate, accel)
        }
        TURN | TURN_AFTER => add_joint_motion(AxisKind::Rotation, axis, vc, ac, rate, accel),
        SLIDE_AXIS | SLIDE_AXIS_AFTER => {
            add_joint_motion_axis(AxisKind::Translation, K, axis, vc, ac, rate, accel)
        }
        _ => add_joint_motion(AxisKind::Translation, axis, vc, ac, rate, accel),
    };
    (xup, v, a, pose)
}

/// [`node_motion`]'s `X_up`, `X v_p`, `X a_p` and pose for any `X_up`.
#[inline(always)]
fn general_step(x: Pose, [vp, ap]: [&Motion; 2], parent: Option<&Pose>) -> (Pose, Motion, Motion, Pose) {
    let pose = match parent {
        Some(p) => p.compose(&x),
        None => x,
    };
    (x, x.motion_to_child(vp), x.motion_to_child(ap), pose)
}

/// A node's `Sᵀ f` (for a unit axis `s`, the moment or force along it) and `X f` (the
/// force it passes to its parent), for a node of [`family`] `F` about or along `e_K`,
/// with the products [`node_motion`] skips skipped too (the same values).
#[inline(always)]
pub(crate) fn node_force<const F: u8, const K: usize>(s: &Vec3, x: &Pose, f: &Force) -> (f64, Force) {
    use family::*;
    let along = match F {
        TURN_AXIS | TURN_AXIS_AFTER => component(s, K) * component(&f.n, K),
        SLIDE_AXIS | SLIDE_AXIS_AFTER => component(s, K) * component(&f.f, K),
        TURN | TURN_AFTER => s.dot(&f.n),
        _ => s.dot(&f.f),
    };
    let to_parent = match F {
        TURN_AXIS => x.force_to_parent_about(K, f),
        TURN => x.force_to_parent_rotated(f),
        SLIDE_AXIS => x.force_to_parent_along(K, f),
        SLIDE => x.force_to_parent_shifted(f),
        _ => x.force_to_parent(f),
    };
    (along, to_parent)
}

/// Each node's `(f(q), f′(q), f″(q))` into `value`, `slope`, `curvature`, and the sine
/// and cosine of each rotation's angle (`turn · d`: `±d` about a coordinate axis, else
/// `d`), all rotations at once.
///
/// A function of its own (one per target, [`crate::dispatch::multiversion`]): inlined
/// into the sweep, its loop shared the registers of the sweep's loop and kept its
/// buffers' addresses on the stack.
#[inline(always)]
fn node_values_body(model: &TreeModel, data: &mut TreeData, q: &[f64]) {
    let n = model.nodes.len();
    let (values, slopes, curvatures, angles) = (
        &mut data.value[..n],
        &mut data.slope[..n],
        &mut data.curvature[..n],
        &mut data.angle[..n],
    );
    for i in 0..n {
        let node = &model.nodes[i];
        let (d, d1, d2) = node.function.eval_inline(q[node.coordinate]);
        (values[i], slopes[i], curvatures[i]) = (d, d1, d2);
        // (`1 · d = d` exactly; a translation's value is not read)
        angles[i] = node.turn * d;
    }
    crate::trig::sin_cos_slice(&data.angle, &mut data.sin, &mut data.cos);
}

crate::dispatch::multiversion! {
    targets = ["avx2"];
    /// [`node_values_body`], compiled for each target.
    fn node_values(model: &TreeModel, data: &mut TreeData, q: &[f64]) = node_values_body, baseline node_values_baseline;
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

/// [`add_joint_motion`] for an axis `s = ±e_k`: `s ḋ` and `s d̈` have one component that
/// is not zero, `s_k ḋ` and `s_k d̈`, and each product by `s ḋ` two
/// ([`add_cross_axis`]); the same values, up to the sign of a zero.
#[inline(always)]
fn add_joint_motion_axis(
    kind: AxisKind,
    k: usize,
    s: &Vec3,
    vc: Motion,
    ac: Motion,
    rate: f64,
    accel: f64,
) -> (Motion, Motion) {
    let sk = component(s, k);
    let (t, u) = (sk * rate, sk * accel);
    match kind {
        AxisKind::Rotation => {
            let v = Motion::new(add_along(&vc.w, k, t), vc.v);
            let a = Motion::new(
                add_cross_axis(&add_along(&ac.w, k, u), &v.w, k, t),
                add_cross_axis(&ac.v, &v.v, k, t),
            );
            (v, a)
        }
        AxisKind::Translation => {
            let v = Motion::new(vc.w, add_along(&vc.v, k, t));
            let a = Motion::new(ac.w, add_cross_axis(&add_along(&ac.v, k, u), &v.w, k, t));
            (v, a)
        }
    }
}

/// Simbody's extra angular acceleration of a CustomJoint ([`SimbodyHdot`]), ground axes.
fn simbody_hdot_term(nodes: &[super::model::Node], ground: &[Pose], rates: &[f64], h: &SimbodyHdot) -> Vec3 {
    // W_k ṙ_k (the axis in ground times its rate) and W_k per rotation slot.
    let mut w = [Vec3::zeros(); 3];
    let mut wr = [Vec3::zeros(); 3];
    let mut coord = [usize::MAX; 3];
    for (k, node) in h.rotations.iter().enumerate() {
        if let Some(n) = *node {
            w[k] = ground[n].r * nodes[n].axis;
            wr[k] = w[k] * rates[n];
            coord[k] = nodes[n].coordinate;
        }
    }
    let omega1: Vec3 = (0..3).filter(|&k| coord[k] == h.first).map(|k| wr[k]).sum();
    let omega2: Vec3 = (0..3)
        .filter(|&k| coord[k] != usize::MAX && Some(coord[k]) != h.third)
        .map(|k| wr[k])
        .sum();
    (omega1 - wr[0]).cross(&wr[1]) + (omega2 - wr[0] - wr[1]).cross(&wr[2])
}
