//! The human model (docs/model.md §1): a tree of rigid bodies joined by one-degree-of-freedom
//! joints, built from plain data ([`ModelSpec`]).
//!
//! Conventions (Featherstone): body `i` is carried by joint `i`; joints are stored in
//! topological order (a parent before its children); body `i`'s frame is joint `i`'s
//! child frame, so the joint centre is the body origin. The planar floating base of a
//! spec (`ground → pelvis`) is expanded into three joints in series from ground —
//! slider along x, slider along y (both along the parent's axes), then the rotation —
//! with two massless virtual bodies between them, so the pelvis origin sits at
//! `(tx, ty)` in ground whatever the tilt, as in OpenSim.

use crate::error::{Error, Result};
use crate::spatial::{Inertia, Transform, Vec2};

/// A joint's single degree of freedom, in the joint (child) frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointKind {
    /// Rotation about +z; motion subspace `S = (1, 0, 0)`.
    Revolute,
    /// Translation along the joint frame's x axis; `S = (0, 1, 0)`.
    SliderX,
    /// Translation along the joint frame's y axis; `S = (0, 0, 1)`.
    SliderY,
}

/// One joint of the expanded tree.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    /// Joint name.
    pub name: String,
    /// Its motion type.
    pub kind: JointKind,
    /// Parent body index (`None` = ground).
    pub parent: Option<usize>,
    /// Pose of the joint frame in the parent body frame at zero coordinate (`X_tree`).
    pub tree: Transform,
    /// Index of the joint's coordinate in `q`.
    pub coordinate: usize,
    /// Its kind and where its parent lies, fixed when the model is built (the sweeps
    /// compile each plan as its own straight-line code).
    pub(crate) plan: Plan,
}

/// A joint's kind and where its parent body lies (the ground, the body just before, or
/// body `p` further back), one discriminant for the sweeps to branch on (see
/// `human::data::with_plan`; RNEA's backward pass passes the force to the body just
/// before in registers).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Plan {
    RevoluteGround,
    RevolutePrevious,
    RevoluteOther(usize),
    SliderXGround,
    SliderXPrevious,
    SliderXOther(usize),
    SliderYGround,
    SliderYPrevious,
    SliderYOther(usize),
}

/// One rigid body of the expanded tree (virtual base bodies have zero inertia).
#[derive(Clone, Debug, PartialEq)]
pub struct Body {
    /// Body name.
    pub name: String,
    /// Spatial inertia about the body origin, in body coordinates.
    pub inertia: Inertia,
    /// `true` for the massless bodies inside an expanded planar base.
    pub is_virtual: bool,
}

/// A named frame fixed in a body (every OpenSim body name maps to one).
#[derive(Clone, Debug, PartialEq)]
pub struct Frame {
    /// Frame name.
    pub name: String,
    /// The body it is fixed in.
    pub body: usize,
    /// Pose of the frame in the body frame.
    pub pose: Transform,
}

/// Plain-data body description (see `python/robowalk/model_spec.py`).
#[derive(Clone, Debug, PartialEq)]
pub struct BodySpec {
    /// Body name.
    pub name: String,
    /// kg.
    pub mass: f64,
    /// COM in the body frame (m).
    pub com: [f64; 2],
    /// Moment of inertia about the COM (kg·m²).
    pub izz: f64,
}

/// Plain-data joint kind of a spec.
#[derive(Clone, Debug, PartialEq)]
pub enum JointSpecKind {
    /// One rotation coordinate.
    Revolute {
        /// The coordinate's name.
        coordinate: String,
    },
    /// The floating base: rotation, then translations along the parent's x and y.
    Planar {
        /// The rotation coordinate.
        rotation: String,
        /// The x translation coordinate.
        tx: String,
        /// The y translation coordinate.
        ty: String,
    },
}

/// Plain-data joint description: its pose `(x, y, angle)` in the parent body frame.
#[derive(Clone, Debug, PartialEq)]
pub struct JointSpec {
    /// Joint name.
    pub name: String,
    /// Its kind and coordinates.
    pub kind: JointSpecKind,
    /// Parent body index in the spec's `bodies` (`None` = ground).
    pub parent: Option<usize>,
    /// Child body index in the spec's `bodies`.
    pub child: usize,
    /// Position x of the joint frame in the parent (m).
    pub x: f64,
    /// Position y (m).
    pub y: f64,
    /// Rotation (rad).
    pub angle: f64,
}

/// Plain-data frame description.
#[derive(Clone, Debug, PartialEq)]
pub struct FrameSpec {
    /// Frame name.
    pub name: String,
    /// Body index in the spec's `bodies`.
    pub body: usize,
    /// Position x in the body frame (m).
    pub x: f64,
    /// Position y (m).
    pub y: f64,
    /// Rotation (rad).
    pub angle: f64,
}

/// Everything needed to build a [`HumanModel`].
#[derive(Clone, Debug, PartialEq)]
pub struct ModelSpec {
    /// Model name.
    pub name: String,
    /// m/s², ground axes.
    pub gravity: [f64; 2],
    /// Coordinate names in `q` order.
    pub coordinates: Vec<String>,
    /// The bodies.
    pub bodies: Vec<BodySpec>,
    /// In topological order (parent before child).
    pub joints: Vec<JointSpec>,
    /// Named frames fixed in bodies.
    pub frames: Vec<FrameSpec>,
}

/// The planar floating base's coordinates (indices into `q`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BaseCoordinates {
    /// Index of the rotation in `q`.
    pub rotation: usize,
    /// Index of the x translation.
    pub tx: usize,
    /// Index of the y translation.
    pub ty: usize,
}

impl BaseCoordinates {
    /// `[rotation, tx, ty]`.
    pub fn as_array(&self) -> [usize; 3] {
        [self.rotation, self.tx, self.ty]
    }
}

/// A planar multibody model (what does not change during a computation).
#[derive(Clone, Debug, PartialEq)]
pub struct HumanModel {
    /// Model name.
    pub name: String,
    /// Joint i carries body i.
    pub joints: Vec<Joint>,
    /// The bodies of the expanded tree.
    pub bodies: Vec<Body>,
    /// Named frames.
    pub frames: Vec<Frame>,
    /// Coordinate names in `q` order.
    pub coordinates: Vec<String>,
    /// Gravity in ground axes (m/s²).
    pub gravity: Vec2,
    /// The floating base's coordinates, if the tree's root is a planar joint.
    pub base: Option<BaseCoordinates>,
    /// For each coordinate, the joint that moves it.
    pub joint_of_coordinate: Vec<usize>,
    /// The revolute joints' coordinates, in joint order (the angles the sweeps take
    /// the sines and cosines of).
    pub(crate) revolute_coordinates: Vec<usize>,
}

impl HumanModel {
    /// Builds the model from plain data, checking every number and reference.
    pub fn from_spec(spec: &ModelSpec) -> Result<HumanModel> {
        validate_spec(spec)?;
        let coordinate_index = |name: &str| -> Result<usize> {
            spec.coordinates
                .iter()
                .position(|c| c == name)
                .ok_or_else(|| Error::Model(format!("joint uses unknown coordinate '{name}'")))
        };
        let mut builder = TreeBuilder::new(spec.bodies.len());
        let mut base = None;
        for joint in &spec.joints {
            let parent = joint
                .parent
                .map(|p| builder.body_of_spec[p].expect("validated order"));
            let tree = Transform::new(joint.angle, Vec2::new(joint.x, joint.y));
            let child = &spec.bodies[joint.child];
            let inertia =
                Inertia::from_mass_com(child.mass, Vec2::new(child.com[0], child.com[1]), child.izz);
            match &joint.kind {
                JointSpecKind::Revolute { coordinate } => {
                    let c = coordinate_index(coordinate)?;
                    builder.push(&joint.name, JointKind::Revolute, parent, tree, c);
                    builder.push_body(&child.name, inertia, false, joint.child);
                }
                JointSpecKind::Planar { rotation, tx, ty } => {
                    let coords = BaseCoordinates {
                        rotation: coordinate_index(rotation)?,
                        tx: coordinate_index(tx)?,
                        ty: coordinate_index(ty)?,
                    };
                    if parent.is_none() {
                        base = Some(coords);
                    }
                    let x_name = format!("{}:{}", joint.name, tx);
                    let y_name = format!("{}:{}", joint.name, ty);
                    builder.push(&x_name, JointKind::SliderX, parent, tree, coords.tx);
                    builder.push_virtual_body(&x_name);
                    let px = Some(builder.joints.len() - 1);
                    builder.push(&y_name, JointKind::SliderY, px, Transform::IDENTITY, coords.ty);
                    builder.push_virtual_body(&y_name);
                    let py = Some(builder.joints.len() - 1);
                    builder.push(
                        &joint.name,
                        JointKind::Revolute,
                        py,
                        Transform::IDENTITY,
                        coords.rotation,
                    );
                    builder.push_body(&child.name, inertia, false, joint.child);
                }
            }
        }
        let frames = spec
            .frames
            .iter()
            .map(|f| Frame {
                name: f.name.clone(),
                body: builder.body_of_spec[f.body].expect("validated"),
                pose: Transform::new(f.angle, Vec2::new(f.x, f.y)),
            })
            .collect();
        let mut joint_of_coordinate = vec![usize::MAX; spec.coordinates.len()];
        for (j, joint) in builder.joints.iter().enumerate() {
            joint_of_coordinate[joint.coordinate] = j;
        }
        let revolute_coordinates = builder
            .joints
            .iter()
            .filter(|j| j.kind == JointKind::Revolute)
            .map(|j| j.coordinate)
            .collect();
        Ok(HumanModel {
            name: spec.name.clone(),
            joints: builder.joints,
            bodies: builder.bodies,
            frames,
            coordinates: spec.coordinates.clone(),
            gravity: Vec2::new(spec.gravity[0], spec.gravity[1]),
            base,
            joint_of_coordinate,
            revolute_coordinates,
        })
    }

    /// Number of degrees of freedom (length of `q`).
    #[inline]
    pub fn dof(&self) -> usize {
        self.coordinates.len()
    }

    /// Number of bodies of the expanded tree (including virtual base bodies).
    #[inline]
    pub fn body_count(&self) -> usize {
        self.bodies.len()
    }

    /// Index of the coordinate called `name`.
    pub fn coordinate(&self, name: &str) -> Result<usize> {
        self.coordinates
            .iter()
            .position(|c| c == name)
            .ok_or_else(|| Error::Config(format!("no coordinate named '{name}' in model '{}'", self.name)))
    }

    /// Index of the body called `name`, or of the body carrying the frame called `name`.
    pub fn body(&self, name: &str) -> Result<usize> {
        if let Some(i) = self.bodies.iter().position(|b| b.name == name && !b.is_virtual) {
            return Ok(i);
        }
        self.frame(name).map(|f| f.body).ok_or_else(|| {
            Error::Config(format!(
                "no body or frame named '{name}' in model '{}'",
                self.name
            ))
        })
    }

    /// The named frame (an OpenSim body name), if any.
    pub fn frame(&self, name: &str) -> Option<&Frame> {
        self.frames.iter().find(|f| f.name == name)
    }

    /// Total mass (kg).
    pub fn total_mass(&self) -> f64 {
        self.bodies.iter().map(|b| b.inertia.m).sum()
    }

    /// Body weight `m |g|` (N).
    pub fn weight(&self) -> f64 {
        self.total_mass() * self.gravity.norm()
    }

    /// The joints from the root to body `i` (inclusive), root first.
    pub fn chain(&self, body: usize) -> Vec<usize> {
        let mut chain = vec![body];
        let mut j = body;
        while let Some(p) = self.joints[j].parent {
            chain.push(p);
            j = p;
        }
        chain.reverse();
        chain
    }

    /// `true` if joint `j` lies on the path from the root to body `i`.
    pub fn supports(&self, j: usize, body: usize) -> bool {
        let mut k = Some(body);
        while let Some(b) = k {
            if b == j {
                return true;
            }
            k = self.joints[b].parent;
        }
        false
    }
}

struct TreeBuilder {
    joints: Vec<Joint>,
    bodies: Vec<Body>,
    body_of_spec: Vec<Option<usize>>,
}

impl TreeBuilder {
    fn new(n_spec_bodies: usize) -> Self {
        TreeBuilder {
            joints: Vec::new(),
            bodies: Vec::new(),
            body_of_spec: vec![None; n_spec_bodies],
        }
    }

    fn push(
        &mut self,
        name: &str,
        kind: JointKind,
        parent: Option<usize>,
        tree: Transform,
        coordinate: usize,
    ) {
        let previous = parent.is_some_and(|p| p + 1 == self.joints.len());
        let plan = match (kind, parent) {
            (JointKind::Revolute, None) => Plan::RevoluteGround,
            (JointKind::Revolute, Some(_)) if previous => Plan::RevolutePrevious,
            (JointKind::Revolute, Some(p)) => Plan::RevoluteOther(p),
            (JointKind::SliderX, None) => Plan::SliderXGround,
            (JointKind::SliderX, Some(_)) if previous => Plan::SliderXPrevious,
            (JointKind::SliderX, Some(p)) => Plan::SliderXOther(p),
            (JointKind::SliderY, None) => Plan::SliderYGround,
            (JointKind::SliderY, Some(_)) if previous => Plan::SliderYPrevious,
            (JointKind::SliderY, Some(p)) => Plan::SliderYOther(p),
        };
        self.joints.push(Joint {
            name: name.to_string(),
            kind,
            parent,
            tree,
            coordinate,
            plan,
        });
    }

    fn push_body(&mut self, name: &str, inertia: Inertia, is_virtual: bool, spec_index: usize) {
        self.body_of_spec[spec_index] = Some(self.bodies.len());
        self.bodies.push(Body {
            name: name.to_string(),
            inertia,
            is_virtual,
        });
    }

    fn push_virtual_body(&mut self, name: &str) {
        self.bodies.push(Body {
            name: name.to_string(),
            inertia: Inertia::ZERO,
            is_virtual: true,
        });
    }
}

fn validate_spec(spec: &ModelSpec) -> Result<()> {
    let err = |msg: String| Err(Error::Model(msg));
    if spec.bodies.is_empty() {
        return err("the model has no bodies".into());
    }
    if !(spec.gravity[0].is_finite() && spec.gravity[1].is_finite()) {
        return err(format!("gravity {:?} is not finite", spec.gravity));
    }
    for b in &spec.bodies {
        let numbers = [b.mass, b.com[0], b.com[1], b.izz];
        if numbers.iter().any(|v| !v.is_finite()) {
            return err(format!(
                "body '{}': mass, COM and Izz must be finite, got {numbers:?}",
                b.name
            ));
        }
        if b.mass < 0.0 {
            return err(format!("body '{}': mass {} kg is negative", b.name, b.mass));
        }
        if b.izz < 0.0 || (b.mass > 0.0 && b.izz == 0.0) {
            return err(format!(
                "body '{}': Izz {} kg·m² must be positive for a body with mass",
                b.name, b.izz
            ));
        }
        if b.mass == 0.0 && b.izz != 0.0 {
            return err(format!(
                "body '{}': a massless body cannot have Izz = {} kg·m²",
                b.name, b.izz
            ));
        }
    }
    let weight = spec.bodies.iter().map(|b| b.mass).sum::<f64>() * spec.gravity[0].hypot(spec.gravity[1]);
    if !weight.is_finite() {
        return err(format!(
            "the total weight {weight} N is not finite (masses in kg?)"
        ));
    }
    let mut seen_coordinate = vec![false; spec.coordinates.len()];
    let mut placed = vec![false; spec.bodies.len()];
    for j in &spec.joints {
        if ![j.x, j.y, j.angle].iter().all(|v| v.is_finite()) {
            return err(format!(
                "joint '{}': pose ({}, {}, {}) is not finite",
                j.name, j.x, j.y, j.angle
            ));
        }
        if j.child >= spec.bodies.len() {
            return err(format!(
                "joint '{}': child body index {} out of range",
                j.name, j.child
            ));
        }
        if placed[j.child] {
            return err(format!(
                "joint '{}': body '{}' already has a parent joint",
                j.name, spec.bodies[j.child].name
            ));
        }
        if let Some(p) = j.parent {
            if p >= spec.bodies.len() || !placed[p] {
                return err(format!(
                    "joint '{}': parent body index {p} is unknown or comes after its child (joints must be in topological order)",
                    j.name
                ));
            }
        }
        let names: Vec<&String> = match &j.kind {
            JointSpecKind::Revolute { coordinate } => vec![coordinate],
            JointSpecKind::Planar { rotation, tx, ty } => vec![rotation, tx, ty],
        };
        for name in names {
            let Some(c) = spec.coordinates.iter().position(|c| c == name) else {
                return err(format!(
                    "joint '{}': coordinate '{name}' is not in the coordinate list",
                    j.name
                ));
            };
            if seen_coordinate[c] {
                return err(format!(
                    "joint '{}': coordinate '{name}' is used by two joints",
                    j.name
                ));
            }
            seen_coordinate[c] = true;
        }
        placed[j.child] = true;
    }
    if let Some(b) = placed.iter().position(|p| !p) {
        return err(format!(
            "body '{}' is not connected by any joint",
            spec.bodies[b].name
        ));
    }
    if let Some(c) = seen_coordinate.iter().position(|s| !s) {
        return err(format!(
            "coordinate '{}' is not used by any joint",
            spec.coordinates[c]
        ));
    }
    for f in &spec.frames {
        if f.body >= spec.bodies.len() || ![f.x, f.y, f.angle].iter().all(|v| v.is_finite()) {
            return err(format!("frame '{}': body index or pose is invalid", f.name));
        }
    }
    Ok(())
}
