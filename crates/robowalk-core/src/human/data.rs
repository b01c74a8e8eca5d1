//! Work buffers for one evaluation (Pinocchio's *data*): allocated once per model and
//! per thread, reused by every algorithm so hot loops never allocate.

use super::model::{HumanModel, JointKind};
use crate::spatial::{Force, Inertia, Motion, Transform, Vec2};

/// Per-body buffers, indexed like the model's joints/bodies.
#[derive(Clone, Debug)]
pub struct Data {
    /// Pose of body `i` in its parent body (`X_up`, tree transform then joint motion).
    pub xup: Vec<Transform>,
    /// Pose of body `i` in ground.
    pub pose: Vec<Transform>,
    /// Spatial velocity of body `i`, body coordinates.
    pub v: Vec<Motion>,
    /// Spatial acceleration of body `i`, body coordinates (in RNEA it includes `−g`).
    pub a: Vec<Motion>,
    /// Force transmitted across joint `i` from parent to child, body-`i` coordinates,
    /// moment about the joint centre (the body origin).
    pub f: Vec<Force>,
    /// Composite inertias (CRBA).
    pub ic: Vec<Inertia>,
    /// Generalized forces in coordinate order.
    pub tau: Vec<f64>,
    /// Scratch of the forward sweep: the revolute joints' angles in joint order (padded
    /// with zeros to whole vector steps), and their sines and cosines, computed together
    /// ([`crate::trig::sin_cos_slice`]).
    angle: Vec<f64>,
    sin: Vec<f64>,
    cos: Vec<f64>,
}

impl Data {
    /// Work buffers sized for `model`.
    pub fn new(model: &HumanModel) -> Data {
        let n = model.body_count();
        Data {
            xup: vec![Transform::IDENTITY; n],
            pose: vec![Transform::IDENTITY; n],
            v: vec![Motion::ZERO; n],
            a: vec![Motion::ZERO; n],
            f: vec![Force::ZERO; n],
            ic: vec![Inertia::ZERO; n],
            tau: vec![0.0; model.dof()],
            angle: vec![0.0; crate::trig::padded(n)],
            sin: vec![0.0; crate::trig::padded(n)],
            cos: vec![0.0; crate::trig::padded(n)],
        }
    }
}

/// The joint's motion subspace `S` (a unit motion in the joint/child frame).
#[inline]
pub fn motion_subspace(kind: JointKind) -> Motion {
    match kind {
        JointKind::Revolute => Motion::new(1.0, 0.0, 0.0),
        JointKind::SliderX => Motion::new(0.0, 1.0, 0.0),
        JointKind::SliderY => Motion::new(0.0, 0.0, 1.0),
    }
}

/// Pose of the child frame in the joint frame at coordinate value `q` (`X_J`).
#[inline]
pub fn joint_transform(kind: JointKind, q: f64) -> Transform {
    match kind {
        JointKind::Revolute => Transform::rotation(q),
        JointKind::SliderX => Transform::translation(Vec2::new(q, 0.0)),
        JointKind::SliderY => Transform::translation(Vec2::new(0.0, q)),
    }
}

/// One joint of the forward sweep, specialised by joint kind (planar `S` has one unit
/// entry, so `S q̇`, `v ×ₘ S q̇` and `X_tree X_J` reduce to a few products): from the
/// parent's velocity `v_p` and acceleration `a_p`, the joint's `X_up` and the body's `v`
/// and `a`. The same quantities as the general formulas
/// `X_up = X_tree X_J(q)`, `v = X_up v_p + S q̇`, `a = X_up a_p + S q̈ + v ×ₘ S q̇`
/// (the terms dropped are exact zeros).
#[inline(always)]
pub(crate) fn joint_step(
    kind: JointKind,
    tree: &Transform,
    (q, sin_q, cos_q): (f64, f64, f64),
    qd: f64,
    qdd: f64,
    v_p: Motion,
    a_p: Motion,
) -> (Transform, Motion, Motion) {
    match kind {
        JointKind::Revolute => {
            let (s, c) = (sin_q, cos_q);
            let xup = Transform {
                cos: tree.cos * c - tree.sin * s,
                sin: tree.sin * c + tree.cos * s,
                pos: tree.pos,
            };
            let mut v = xup.motion_to_child(v_p);
            v.w += qd;
            let mut a = xup.motion_to_child(a_p);
            // v ×ₘ (q̇, 0, 0) = (0, v_y q̇, −v_x q̇).
            a.w += qdd;
            a.v.x += v.v.y * qd;
            a.v.y -= v.v.x * qd;
            (xup, v, a)
        }
        JointKind::SliderX => {
            let xup = Transform {
                pos: tree.pos + Vec2::new(tree.cos * q, tree.sin * q),
                ..*tree
            };
            let mut v = xup.motion_to_child(v_p);
            v.v.x += qd;
            let mut a = xup.motion_to_child(a_p);
            // v ×ₘ (0, q̇, 0) = (0, 0, ω q̇).
            a.v.x += qdd;
            a.v.y += v.w * qd;
            (xup, v, a)
        }
        JointKind::SliderY => {
            let xup = Transform {
                pos: tree.pos + Vec2::new(-tree.sin * q, tree.cos * q),
                ..*tree
            };
            let mut v = xup.motion_to_child(v_p);
            v.v.y += qd;
            let mut a = xup.motion_to_child(a_p);
            // v ×ₘ (0, 0, q̇) = (0, −ω q̇, 0).
            a.v.y += qdd;
            a.v.x -= v.w * qd;
            (xup, v, a)
        }
    }
}

/// `Sᵀ f` of a joint kind: the force component its coordinate feels.
#[inline(always)]
pub(crate) fn subspace_component(kind: JointKind, f: &Force) -> f64 {
    match kind {
        JointKind::Revolute => f.n,
        JointKind::SliderX => f.f.x,
        JointKind::SliderY => f.f.y,
    }
}

/// The forward sweep shared by kinematics and RNEA: poses, velocities and spatial
/// accelerations of every body, with the ground accelerating at `a_ground`
/// (zero for kinematics, `−g` for RNEA's gravity trick).
pub fn forward_sweep(
    model: &HumanModel,
    data: &mut Data,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
    a_ground: Motion,
) {
    sweep_with(model, data, [q, qd, qdd], a_ground, |_, _, _, _| None);
}

/// The constant parameters of [`with_plan`]'s functions: a joint's kind and where its
/// parent lies (`human::model::Plan`), so that each plan gets its own straight-line code.
pub(crate) mod plan {
    use crate::human::model::JointKind;

    pub const REVOLUTE: u8 = 0;
    pub const SLIDER_X: u8 = 1;
    pub const SLIDER_Y: u8 = 2;

    pub const GROUND: u8 = 0;
    pub const PREVIOUS: u8 = 1;
    pub const OTHER: u8 = 2;

    /// The [`JointKind`] of a kind constant.
    #[inline(always)]
    pub const fn kind(k: u8) -> JointKind {
        match k {
            REVOLUTE => JointKind::Revolute,
            SLIDER_X => JointKind::SliderX,
            _ => JointKind::SliderY,
        }
    }
}

/// `f::<KIND, PARENT>(p, args)` for a joint's `Plan` (see [`plan`]; `p` the parent's
/// index when it is not the ground or the body just before, else 0).
macro_rules! with_plan {
    ($plan:expr, $f:ident $(::<$g:tt>)? ($($arg:expr),*)) => {{
        use $crate::human::data::plan::*;
        use $crate::human::model::Plan;
        match $plan {
            Plan::RevoluteGround => $f::<REVOLUTE, GROUND $(, $g)?>(0, $($arg),*),
            Plan::RevolutePrevious => $f::<REVOLUTE, PREVIOUS $(, $g)?>(0, $($arg),*),
            Plan::RevoluteOther(p) => $f::<REVOLUTE, OTHER $(, $g)?>(p, $($arg),*),
            Plan::SliderXGround => $f::<SLIDER_X, GROUND $(, $g)?>(0, $($arg),*),
            Plan::SliderXPrevious => $f::<SLIDER_X, PREVIOUS $(, $g)?>(0, $($arg),*),
            Plan::SliderXOther(p) => $f::<SLIDER_X, OTHER $(, $g)?>(p, $($arg),*),
            Plan::SliderYGround => $f::<SLIDER_Y, GROUND $(, $g)?>(0, $($arg),*),
            Plan::SliderYPrevious => $f::<SLIDER_Y, PREVIOUS $(, $g)?>(0, $($arg),*),
            Plan::SliderYOther(p) => $f::<SLIDER_Y, OTHER $(, $g)?>(p, $($arg),*),
        }
    }};
}
pub(crate) use with_plan;

/// The buffers the forward sweep writes, cut to the body count once (no reloads of the
/// buffers' addresses after each store), and the revolute joints' sines and cosines.
/// (The parent's motion and pose are read back from the buffers even when the parent is
/// the body just before: carrying them in registers spilled more than it saved.)
struct Sweep<'a> {
    /// The revolute joints' sines and cosines in joint order, and the next one's index.
    sines: &'a [f64],
    cosines: &'a [f64],
    next_revolute: usize,
    xups: &'a mut [Transform],
    poses: &'a mut [Transform],
    vs: &'a mut [Motion],
    accs: &'a mut [Motion],
    fs: &'a mut [Force],
}

/// [`forward_sweep`] calling `per_body(i, pose, v, a)` as each body is reached; a
/// returned force is stored in `data.f[i]` (RNEA computes the body forces there, while
/// the motion is in registers).
#[inline(always)]
pub(crate) fn sweep_with<F: FnMut(usize, &Transform, Motion, Motion) -> Option<Force>>(
    model: &HumanModel,
    data: &mut Data,
    state: [&[f64]; 3],
    a_ground: Motion,
    mut per_body: F,
) {
    // The three cut to the coordinate count (every coordinate is some joint's, so a
    // shorter one would fail below anyway): one bounds check then covers all three.
    let dof = model.dof();
    let [q, qd, qdd] = state.map(|x| &x[..dof]);
    let n = model.joints.len();
    // The revolute joints' angles, in joint order (the sliders need no sines).
    let revolute = model.revolute_coordinates.len();
    for (a, &c) in data.angle[..revolute].iter_mut().zip(&model.revolute_coordinates) {
        *a = q[c];
    }
    let padded = crate::trig::padded(revolute);
    data.angle[revolute..padded].iter_mut().for_each(|a| *a = 0.0);
    crate::trig::sin_cos_slice(
        &data.angle[..padded],
        &mut data.sin[..padded],
        &mut data.cos[..padded],
    );
    let mut sweep = Sweep {
        sines: &data.sin[..revolute],
        cosines: &data.cos[..revolute],
        next_revolute: 0,
        xups: &mut data.xup[..n],
        poses: &mut data.pose[..n],
        vs: &mut data.v[..n],
        accs: &mut data.a[..n],
        fs: &mut data.f[..n],
    };
    // By index over the joints cut to `n`: the compiler then knows `i < n` for every
    // buffer of the sweep (an iterator's position it does not relate to their lengths).
    let joints = &model.joints[..n];
    #[allow(clippy::needless_range_loop)]
    for i in 0..n {
        let joint = &joints[i];
        let c = joint.coordinate;
        let coordinate = (q[c], qd[c], qdd[c]);
        with_plan!(
            joint.plan,
            sweep_node::<_>(i, joint, coordinate, a_ground, &mut sweep, &mut per_body)
        );
    }
}

/// One body of [`sweep_with`], for a joint of kind `K` whose parent lies at `P` (body
/// `p` for [`plan::OTHER`]).
#[inline(always)]
fn sweep_node<const K: u8, const P: u8, F: FnMut(usize, &Transform, Motion, Motion) -> Option<Force>>(
    p: usize,
    i: usize,
    joint: &super::model::Joint,
    (q, qd, qdd): (f64, f64, f64),
    a_ground: Motion,
    sweep: &mut Sweep<'_>,
    per_body: &mut F,
) {
    let (v_parent, a_parent, pose_parent) = match P {
        plan::GROUND => (Motion::ZERO, a_ground, Transform::IDENTITY),
        plan::PREVIOUS => (sweep.vs[i - 1], sweep.accs[i - 1], sweep.poses[i - 1]),
        _ => (sweep.vs[p], sweep.accs[p], sweep.poses[p]),
    };
    let trig = if K == plan::REVOLUTE {
        let r = sweep.next_revolute;
        sweep.next_revolute += 1;
        (q, sweep.sines[r], sweep.cosines[r])
    } else {
        (q, 0.0, 1.0)
    };
    let (xup, v, a) = joint_step(plan::kind(K), &joint.tree, trig, qd, qdd, v_parent, a_parent);
    let pose = pose_parent.then(&xup);
    if let Some(f) = per_body(i, &pose, v, a) {
        sweep.fs[i] = f;
    }
    sweep.accs[i] = a;
    sweep.vs[i] = v;
    sweep.poses[i] = pose;
    sweep.xups[i] = xup;
}

/// Poses only (no velocities): the cheap sweep for positions and Jacobians.
pub fn pose_sweep(model: &HumanModel, data: &mut Data, q: &[f64]) {
    for (i, joint) in model.joints.iter().enumerate() {
        let xup = joint.tree.then(&joint_transform(joint.kind, q[joint.coordinate]));
        data.pose[i] = match joint.parent {
            None => xup,
            Some(p) => data.pose[p].then(&xup),
        };
        data.xup[i] = xup;
    }
}
