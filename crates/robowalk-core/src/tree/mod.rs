//! The 3D human model (docs/model.md §16): OpenSim's joints as Simbody's function-based
//! mobilizers, expanded into one-axis nodes, with RNEA, CRBA and kinematics over them.
//!
//! The planar model of [`crate::human`] is the planar specialisation kept for speed; a
//! test runs the planar models through this path and holds the two equal.

pub mod ball;
pub mod batch;
pub mod contact;
pub mod crba;
pub mod data;
pub mod function;
mod invariants;
pub mod kinematics;
pub mod model;
pub mod planar;
pub mod rnea;

pub use data::TreeData;
pub use function::{Function, NaturalSpline, SimmSpline};
pub use model::{AxisKind, AxisSpec, BodySpec, JointSpec, TreeModel, TreeSpec};
pub use rnea::{rnea, BodyForces};
