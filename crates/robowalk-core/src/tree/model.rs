//! The 3D human model (docs/model.md §16.3): OpenSim's bodies and joints, each joint a
//! function-based mobilizer expanded into a chain of one-axis *nodes*.
//!
//! An OpenSim joint places its child frame M in its parent frame F by a SpatialTransform:
//! three translations along F's axes, then three rotations in a body-fixed sequence,
//! each by a function of one coordinate (`X_FM = T(Σ t_k(q) a_k) · R(a₁, r₁(q)) R(a₂,
//! r₂(q)) R(a₃, r₃(q))`, Simbody's FunctionBased mobilizer as OpenSim's CustomJoint
//! builds it). Every axis whose function varies becomes a node: a massless frame moved
//! along or about its axis by `d = f(q)`; constant axes are folded into the fixed pose
//! of the next node, and the child body is fixed in the joint's last node (a joint with
//! no varying axis, a WeldJoint, fixes its body in the parent's node). The algorithms
//! (RNEA, CRBA, kinematics) run over nodes; a coordinate's generalized force is
//! `τ_q = Σ_k f_k′(q) Sₖᵀ f_k` over the nodes it drives, exactly the mobility force of
//! a mobilizer whose hinge matrix has columns `f_k′ S_k`.

use super::function::Function;
use crate::error::{Error, Result};
use crate::spatial3::{Inertia, Mat3, Pose, Vec3};

/// Whether an axis rotates about or slides along its direction.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AxisKind {
    /// Rotation (rad) about the axis through the frame origin.
    Rotation,
    /// Translation (m) along the axis.
    Translation,
}

/// One axis of a joint's SpatialTransform (plain data).
#[derive(Clone, Debug, PartialEq)]
pub struct AxisSpec {
    /// Rotation or translation.
    pub kind: AxisKind,
    /// Direction (normalized when the model is built).
    pub axis: [f64; 3],
    /// The coordinate the function reads (`None` for a constant).
    pub coordinate: Option<usize>,
    /// The function of that coordinate.
    pub function: Function,
}

/// A body (plain data): mass, COM and inertia about the COM in the body frame.
#[derive(Clone, Debug, PartialEq)]
pub struct BodySpec {
    /// Name.
    pub name: String,
    /// kg.
    pub mass: f64,
    /// COM in the body frame (m).
    pub com: [f64; 3],
    /// `Ixx Iyy Izz Ixy Ixz Iyz` about the COM (kg·m²), OpenSim's order.
    pub inertia: [f64; 6],
}

/// A joint (plain data).
#[derive(Clone, Debug, PartialEq)]
pub struct JointSpec {
    /// Name.
    pub name: String,
    /// Parent body (`None` = ground).
    pub parent: Option<usize>,
    /// Child body.
    pub child: usize,
    /// Pose of the parent frame F in the parent body (or ground).
    pub parent_frame: Pose,
    /// Pose of the child frame M in the child body.
    pub child_frame: Pose,
    /// The SpatialTransform's axes in OpenSim's order: rotation1..3 then translation1..3
    /// (translations are applied first). A CustomJoint lists all six.
    pub axes: Vec<AxisSpec>,
    /// A CustomJoint (Simbody's FunctionBased mobilizer), whose velocity-product term is
    /// computed as Simbody computes it ([`SimbodyHdot`]); other joints are exact.
    pub custom: bool,
    /// A BallJoint or FreeJoint: its three rotations (x, y, z body-fixed, identity
    /// functions) are OpenSim's coordinates, but its speeds are the angular velocity in F,
    /// as Simbody's Ball and Free mobilizers have them ([`super::ball`]).
    pub angular_speeds: bool,
}

/// Simbody's FunctionBased mobilizer computes the rate of change of its rotation axes
/// (`Ẇ` in `Ḣ = [Ẇ F_q + W F_q̇; A F_q̇]`) from the angular velocity of the joint's first
/// mobility alone (column 2) and of all but its third (column 3), which is exact when
/// each rotation has its own coordinate in order and not when one coordinate drives
/// several rotations (Rajagopal's walker knee). The joint's angular acceleration then
/// differs from the exact one by
/// `Δ = (ω₁ − W₀ ṙ₀) × W₁ ṙ₁ + (ω₂ − W₀ ṙ₀ − W₁ ṙ₁) × W₂ ṙ₂` (docs/model.md §16.4),
/// which the forward sweep adds at the joint's last node so that accelerations and
/// generalized forces are OpenSim's.
#[derive(Clone, Debug, PartialEq)]
pub struct SimbodyHdot {
    /// The node of each rotation slot (rotation1..3), `None` when constant.
    pub rotations: [Option<usize>; 3],
    /// The joint's first mobility (coordinate index).
    pub first: usize,
    /// The joint's third mobility, when it has more than two.
    pub third: Option<usize>,
}

/// A whole model (plain data), joints in topological order.
#[derive(Clone, Debug, PartialEq)]
pub struct TreeSpec {
    /// Model name.
    pub name: String,
    /// Gravity in ground (m/s²).
    pub gravity: [f64; 3],
    /// Coordinate names: the order of every `q`.
    pub coordinates: Vec<String>,
    /// Bodies.
    pub bodies: Vec<BodySpec>,
    /// Joints, a parent body's joint before its children's.
    pub joints: Vec<JointSpec>,
}

/// One node of the expanded tree.
#[derive(Clone, Debug, PartialEq)]
pub struct Node {
    /// Parent node (`None` = ground).
    pub parent: Option<usize>,
    /// Pose of the node's joint frame in the parent node (or ground) at `d = 0`.
    pub tree: Pose,
    /// Rotation or translation.
    pub kind: AxisKind,
    /// Unit axis in the joint frame (the same in the node frame).
    pub axis: Vec3,
    /// The coordinate that drives it.
    pub coordinate: usize,
    /// `d = f(q)`.
    pub function: Function,
    /// Inertia of the bodies fixed in this node, node frame.
    pub inertia: Inertia,
    /// The OpenSim joint it belongs to.
    pub joint: usize,
    /// No body is fixed in this node (RNEA skips its inertial force).
    pub massless: bool,
    /// `Some(k)` when the node rotates about a coordinate axis, `axis = ±e_k` (most of
    /// OpenSim's axes): the sweep then builds `E(d)` directly, without Rodrigues' formula.
    pub aligned: Option<usize>,
    /// What the sweeps compute for this node (its kind, shape and axis in one value).
    pub plan: Plan,
    /// The rotation's angle per unit `d`: `±1` about `±e_k` (`Rot(±e_k, d) = Rot(e_k,
    /// ±d)`), 1 about an oblique axis; 0 for a translation (which has no angle).
    pub turn: f64,
}

/// A node's kind, the shape of its pose and whether its axis is a coordinate axis `±e_k`,
/// in one value: the sweeps' one match per node. With `X_up = X_tree ∘ E(d)`, `X_tree` the
/// identity or not ("after" a fixed pose), the products skip the terms that are exact
/// zeros (an axis rotation's zeros and one, a translation's unit axes, the `S ḋ` of an
/// axis `±e_k`), which gives the general products' values.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Plan {
    /// A rotation about `±e_k` with the identity tree.
    TurnAxis(usize),
    /// A rotation about an oblique axis with the identity tree.
    Turn,
    /// A rotation about `±e_k` after a fixed pose.
    TurnAxisAfter(usize),
    /// A rotation about an oblique axis after a fixed pose.
    TurnAfter,
    /// A translation along `±e_k` with the identity tree.
    SlideAxis(usize),
    /// A translation along an oblique axis with the identity tree.
    Slide,
    /// A translation along `±e_k` after a fixed pose.
    SlideAxisAfter(usize),
    /// A translation along an oblique axis after a fixed pose.
    SlideAfter,
}

impl Plan {
    /// The plan of a node of `kind` about or along `axis`, after the identity or not.
    pub fn new(kind: AxisKind, axis: &Vec3, identity: bool) -> Plan {
        match (kind, coordinate_axis(axis), identity) {
            (AxisKind::Rotation, Some(k), true) => Plan::TurnAxis(k),
            (AxisKind::Rotation, None, true) => Plan::Turn,
            (AxisKind::Rotation, Some(k), false) => Plan::TurnAxisAfter(k),
            (AxisKind::Rotation, None, false) => Plan::TurnAfter,
            (AxisKind::Translation, Some(k), true) => Plan::SlideAxis(k),
            (AxisKind::Translation, None, true) => Plan::Slide,
            (AxisKind::Translation, Some(k), false) => Plan::SlideAxisAfter(k),
            (AxisKind::Translation, None, false) => Plan::SlideAfter,
        }
    }
}

impl SimbodyHdot {
    /// Whether the term vanishes identically: the first mobility drives rotation 1 alone
    /// and the third mobility drives only rotation 3 (each rotation its own coordinate, in
    /// order: gait2354's pelvis, hips and lumbar joint), or fewer than two rotations vary.
    fn is_zero(&self, nodes: &[Node]) -> bool {
        let coord = self.rotations.map(|n| n.map(|n| nodes[n].coordinate));
        let varying = coord.iter().flatten().count();
        let first_alone = (0..3).all(|k| (coord[k] == Some(self.first)) == (k == 0 && coord[0].is_some()));
        let third_last = (0..3).all(|k| coord[k].is_none() || ((coord[k] == self.third) == (k == 2)));
        varying < 2 || (first_alone && third_last)
    }
}

/// Where an OpenSim body sits in the expanded tree.
#[derive(Clone, Debug, PartialEq)]
pub struct BodyPlacement {
    /// Name.
    pub name: String,
    /// The node it is fixed in (`None`: fixed in ground).
    pub node: Option<usize>,
    /// Pose of the body frame in that node.
    pub pose: Pose,
    /// kg.
    pub mass: f64,
    /// COM in the body frame.
    pub com: Vec3,
}

/// The model: nodes in topological order, bodies, gravity, coordinates.
#[derive(Clone, Debug, PartialEq)]
pub struct TreeModel {
    /// Model name.
    pub name: String,
    /// Gravity in ground.
    pub gravity: Vec3,
    /// Coordinate names.
    pub coordinates: Vec<String>,
    /// The expanded nodes.
    pub nodes: Vec<Node>,
    /// The OpenSim bodies.
    pub bodies: Vec<BodyPlacement>,
    /// Joint names (OpenSim's order).
    pub joints: Vec<String>,
    /// Each joint's child body.
    pub joint_child: Vec<usize>,
    /// Per node: Simbody's axis-rate term of the CustomJoint ending at this node.
    pub simbody_hdot: Vec<Option<SimbodyHdot>>,
    /// The Ball and Free joints, whose rotational speeds are angular velocities.
    pub balls: Vec<super::ball::Ball>,
    /// Whether the sweeps need the nodes' ground poses (Simbody's CustomJoint term).
    pub needs_poses: bool,
}

fn unit(v: [f64; 3], what: &str) -> Result<Vec3> {
    let a = Vec3::new(v[0], v[1], v[2]);
    let n = a.norm();
    if !(n.is_finite() && n > 0.0) {
        return Err(Error::Model(format!(
            "{what}: the axis {v:?} is zero or not finite"
        )));
    }
    Ok(a / n)
}

fn check_pose(p: &Pose, what: &str) -> Result<()> {
    if p.r.iter().chain(p.p.iter()).all(|v| v.is_finite()) {
        let orth = (p.r.transpose() * p.r - Mat3::identity()).abs().max();
        if orth < 1e-9 {
            return Ok(());
        }
    }
    Err(Error::Model(format!("{what}: not a finite rigid pose")))
}

fn body_inertia(b: &BodySpec) -> Result<Inertia> {
    let [ixx, iyy, izz, ixy, ixz, iyz] = b.inertia;
    let ok = b.mass.is_finite() && b.mass >= 0.0 && b.com.iter().chain(&b.inertia).all(|v| v.is_finite());
    if !ok {
        return Err(Error::Model(format!(
            "body '{}': mass, COM and inertia must be finite, mass >= 0",
            b.name
        )));
    }
    let ic = Mat3::new(ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz);
    Ok(Inertia::from_com(b.mass, Vec3::from(b.com), ic))
}

impl TreeModel {
    /// Builds the expanded tree from a spec (see the module docs).
    pub fn new(spec: &TreeSpec) -> Result<TreeModel> {
        let g = spec.gravity;
        if !g.iter().all(|v| v.is_finite()) {
            return Err(Error::Model("gravity must be finite".into()));
        }
        let nb = spec.bodies.len();
        let mut placed: Vec<Option<(Option<usize>, Pose)>> = vec![None; nb];
        let mut nodes: Vec<Node> = Vec::new();
        let mut used = vec![false; spec.coordinates.len()];
        let mut hdot: Vec<Option<SimbodyHdot>> = Vec::new();
        let mut balls = Vec::new();
        for (ji, j) in spec.joints.iter().enumerate() {
            let what = format!("joint '{}'", j.name);
            check_pose(&j.parent_frame, &what)?;
            check_pose(&j.child_frame, &what)?;
            if j.child >= nb || j.parent.is_some_and(|p| p >= nb) {
                return Err(Error::Model(format!("{what}: body index out of range")));
            }
            if placed[j.child].is_some() {
                return Err(Error::Model(format!(
                    "{what}: body '{}' is the child of two joints (closed loops are not supported)",
                    spec.bodies[j.child].name
                )));
            }
            let (mut base, base_pose) = match j.parent {
                None => (None, Pose::IDENTITY),
                Some(p) => placed[p].ok_or_else(|| {
                    Error::Model(format!(
                        "{what}: parent body '{}' has no joint before this one (joints must \
                         come in topological order)",
                        spec.bodies[p].name
                    ))
                })?,
            };
            let mut pending = base_pose.compose(&j.parent_frame);
            let mut mobilities: Vec<usize> = Vec::new();
            for c in j.axes.iter().filter_map(|a| a.coordinate) {
                if !mobilities.contains(&c) {
                    mobilities.push(c);
                }
            }
            let mut rotations = [None; 3];
            let translations = j.axes.iter().filter(|a| a.kind == AxisKind::Translation);
            let rots = j.axes.iter().filter(|a| a.kind == AxisKind::Rotation);
            let order = translations
                .map(|a| (None, a))
                .chain(rots.enumerate().map(|(k, a)| (Some(k), a)));
            for (slot, a) in order {
                a.function.validate(&what)?;
                let axis = unit(a.axis, &what)?;
                let coordinate = match a.coordinate {
                    Some(c) if !a.function.is_constant() => c,
                    _ => {
                        let d = a.function.eval(0.0).0;
                        pending = pending.compose(&elementary(a.kind, &axis, d));
                        continue;
                    }
                };
                if coordinate >= used.len() {
                    return Err(Error::Model(format!("{what}: coordinate index out of range")));
                }
                used[coordinate] = true;
                let identity = pending == Pose::IDENTITY;
                let aligned = match a.kind {
                    AxisKind::Rotation => coordinate_axis(&axis),
                    AxisKind::Translation => None,
                };
                let turn = match (a.kind, aligned) {
                    (AxisKind::Rotation, Some(k)) => axis[k],
                    (AxisKind::Rotation, None) => 1.0,
                    (AxisKind::Translation, _) => 0.0,
                };
                nodes.push(Node {
                    parent: base,
                    aligned,
                    turn,
                    plan: Plan::new(a.kind, &axis, identity),
                    tree: pending,
                    kind: a.kind,
                    axis,
                    coordinate,
                    function: a.function.clone(),
                    inertia: Inertia::ZERO,
                    massless: true,
                    joint: ji,
                });
                base = Some(nodes.len() - 1);
                pending = Pose::IDENTITY;
                if let Some(k) = slot.filter(|k| *k < 3) {
                    rotations[k] = base;
                }
            }
            if j.angular_speeds {
                balls.push(super::ball::Ball::new(j, &what)?);
            }
            let term = SimbodyHdot {
                rotations,
                first: mobilities.first().copied().unwrap_or(usize::MAX),
                third: mobilities.get(2).copied(),
            };
            if j.custom && !term.is_zero(&nodes) {
                hdot.resize(nodes.len(), None);
                hdot[nodes.len() - 1] = Some(term);
            }
            let body_pose = pending.compose(&j.child_frame.inverse());
            placed[j.child] = Some((base, body_pose));
            if let Some(n) = base {
                let inertia = body_inertia(&spec.bodies[j.child])?.to_parent(&body_pose);
                nodes[n].inertia = nodes[n].inertia + inertia;
                nodes[n].massless = false;
            }
        }
        if let Some(c) = used.iter().position(|u| !u) {
            return Err(Error::Model(format!(
                "coordinate '{}' drives no joint axis",
                spec.coordinates[c]
            )));
        }
        hdot.resize(nodes.len(), None);
        let mut bodies = Vec::with_capacity(nb);
        for (b, p) in spec.bodies.iter().zip(&placed) {
            let (node, pose) =
                p.ok_or_else(|| Error::Model(format!("body '{}' is the child of no joint", b.name)))?;
            bodies.push(BodyPlacement {
                name: b.name.clone(),
                node,
                pose,
                mass: b.mass,
                com: Vec3::from(b.com),
            });
        }
        Ok(TreeModel {
            name: spec.name.clone(),
            gravity: Vec3::from(g),
            coordinates: spec.coordinates.clone(),
            nodes,
            bodies,
            joints: spec.joints.iter().map(|j| j.name.clone()).collect(),
            joint_child: spec.joints.iter().map(|j| j.child).collect(),
            needs_poses: hdot.iter().any(Option::is_some),
            simbody_hdot: hdot,
            balls,
        })
    }

    /// Number of coordinates.
    pub fn dof(&self) -> usize {
        self.coordinates.len()
    }

    /// Number of OpenSim bodies.
    pub fn body_count(&self) -> usize {
        self.bodies.len()
    }

    /// Total mass (kg).
    pub fn total_mass(&self) -> f64 {
        self.bodies.iter().map(|b| b.mass).sum()
    }

    /// The body named `name`.
    pub fn body_index(&self, name: &str) -> Option<usize> {
        self.bodies.iter().position(|b| b.name == name)
    }
}

/// `Some(k)` when the unit `axis` is `±e_k` exactly.
fn coordinate_axis(axis: &Vec3) -> Option<usize> {
    let ones = axis.iter().filter(|v| v.abs() == 1.0).count();
    let zeros = axis.iter().filter(|v| **v == 0.0).count();
    (ones == 1 && zeros == 2).then(|| axis.iter().position(|v| v.abs() == 1.0))?
}

/// The pose of a node frame in its joint frame after displacement `d` along/about `axis`.
#[inline]
pub fn elementary(kind: AxisKind, axis: &Vec3, d: f64) -> Pose {
    match kind {
        AxisKind::Rotation => Pose::rotation(axis, d),
        AxisKind::Translation => Pose::translation(axis * d),
    }
}

#[cfg(test)]
pub(crate) mod tests {
    //! Random 3D trees with oblique axes, offset frames, splines and coupled rotations.
    use super::*;
    use crate::tree::function::SimmSpline;
    use rand::{RngExt, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn random_pose(rng: &mut ChaCha8Rng) -> Pose {
        let axis = Vec3::new(
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
        );
        let mut p = Pose::rotation(&axis.normalize(), rng.random_range(-1.0..1.0));
        p.p = Vec3::new(
            rng.random_range(-0.3..0.3),
            rng.random_range(-0.3..0.3),
            rng.random_range(-0.3..0.3),
        );
        p
    }

    fn random_function(rng: &mut ChaCha8Rng) -> Function {
        match rng.random_range(0..3) {
            0 => Function::Linear {
                slope: rng.random_range(0.5..1.5),
                intercept: rng.random_range(-0.2..0.2),
            },
            1 => {
                let x: Vec<f64> = (0..6).map(|i| -2.0 + 0.8 * i as f64).collect();
                let y: Vec<f64> = x.iter().map(|_| rng.random_range(-0.3..0.3)).collect();
                Function::Spline(SimmSpline::new(x, y).unwrap())
            }
            _ => Function::Polynomial(vec![
                rng.random_range(-0.1..0.1),
                rng.random_range(-0.5..0.5),
                1.0,
                0.0,
            ]),
        }
    }

    /// A random tree: a 6-axis base, then `n` CustomJoints of 1–6 axes; some share a
    /// coordinate between several rotations (a walker knee).
    pub(crate) fn random_tree(n: usize, seed: u64) -> TreeModel {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut coordinates: Vec<String> = (0..6).map(|i| format!("base{i}")).collect();
        let mut bodies = Vec::new();
        let mut joints = Vec::new();
        for b in 0..=n {
            let d = [
                rng.random_range(0.05..0.3),
                rng.random_range(0.05..0.3),
                rng.random_range(0.05..0.3),
            ];
            bodies.push(BodySpec {
                name: format!("b{b}"),
                mass: rng.random_range(0.5..8.0),
                com: [
                    rng.random_range(-0.2..0.2),
                    rng.random_range(-0.2..0.2),
                    rng.random_range(-0.2..0.2),
                ],
                inertia: [d[1] + d[2], d[0] + d[2], d[0] + d[1], 0.01, -0.02, 0.015],
            });
            let mut axes = Vec::new();
            if b == 0 {
                for (k, kind) in [
                    AxisKind::Rotation,
                    AxisKind::Rotation,
                    AxisKind::Rotation,
                    AxisKind::Translation,
                    AxisKind::Translation,
                    AxisKind::Translation,
                ]
                .into_iter()
                .enumerate()
                {
                    let mut axis = [0.0; 3];
                    axis[k % 3] = 1.0;
                    axes.push(AxisSpec {
                        kind,
                        axis,
                        coordinate: Some(k),
                        function: Function::Linear {
                            slope: 1.0,
                            intercept: 0.0,
                        },
                    });
                }
            } else {
                let own = coordinates.len();
                coordinates.push(format!("q{b}"));
                let shared = rng.random_range(0..2) == 0;
                if !shared {
                    coordinates.push(format!("q{b}b"));
                }
                for k in 0..6 {
                    if rng.random_range(0..3) == 0 && k != 0 {
                        continue;
                    }
                    let kind = if k < 3 {
                        AxisKind::Rotation
                    } else {
                        AxisKind::Translation
                    };
                    // One axis in three along ±e_j (the sweeps' own plans for those).
                    let axis = if rng.random_range(0..3) == 0 {
                        let mut e = [0.0; 3];
                        e[rng.random_range(0..3)] = if rng.random_range(0..2) == 0 { 1.0 } else { -1.0 };
                        e
                    } else {
                        [rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0), 1.0]
                    };
                    let c = if shared || k == 0 { own } else { own + 1 };
                    axes.push(AxisSpec {
                        kind,
                        axis,
                        coordinate: Some(c),
                        function: random_function(&mut rng),
                    });
                }
                if !shared && !axes.iter().any(|a| a.coordinate == Some(own + 1)) {
                    coordinates.pop();
                }
            }
            let parent = if b == 0 {
                None
            } else {
                Some(rng.random_range(0..b))
            };
            joints.push(JointSpec {
                name: format!("j{b}"),
                parent,
                child: b,
                parent_frame: random_pose(&mut rng),
                child_frame: random_pose(&mut rng),
                axes,
                custom: false,
                angular_speeds: false,
            });
        }
        let spec = TreeSpec {
            name: "random".into(),
            gravity: [0.3, -9.81, 0.2],
            coordinates,
            bodies,
            joints,
        };
        TreeModel::new(&spec).expect("valid random tree")
    }
}
