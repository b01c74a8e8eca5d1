//! The augmented human–robot model (docs/model.md §8, paper Eq. 10).
//!
//! The human's motion is data, so at every sample everything except the robot's
//! forces is fixed. The human's response to the robot — joint torques, contact
//! wrenches and knee reaction forces from the contact solve of §3.5 — is *linear* in
//! the robot's loads. [`Precompute`] stores per sample the response without the robot
//! `y₀` and the map `M` from the robot's loads to it, so a design's human response is
//! `y = y₀ + M w` (the **fast path**). The loads `w` are three wrenches about body
//! origins, ground axes: the seat force on the pelvis and `−B` on each foot, each
//! `(n, fx, fy)` with `n = (P − body origin) × F` for the application point P. The
//! **slow path** ([`human_response`] with the robot's point forces) runs the full RNEA
//! and contact solve instead; both agree to round-off.
//!
//! The baseline `y₀` takes the user's ground contact from the dynamics (default) or,
//! with [`Contact::Measured`], from the measured ground reaction forces (the inverse
//! dynamics OpenSim computes); the device's effect is `M w` either way.
//!
//! Also design-free and precomputed: the kinematics of the pelvis and feet, and of the
//! default attachment points O (pelvis) and E (feet).
//!
//! One job per module:
//!
//! * [`phase`]: the gait phases and the per-leg constants;
//! * [`precompute`]: the per-sample, design-free part ([`Precompute`], `y₀` and `M`);
//! * [`response`]: the human's response, by the fast and the slow path;
//! * [`device`]: the device at one sample of a design, and its loads on the user;
//! * [`tree_user`]: the same [`Precompute`] and slow path for a 3D user (docs/model.md §16.10).

pub mod device;
pub mod phase;
pub mod precompute;
pub mod response;
pub mod tree_user;

pub use device::{device_sample, DeviceSample, LegState, RobotLoads};
pub use phase::{Phase, LEFT, N_INPUT, RIGHT};
pub use precompute::{Attachment, AugmentedSettings, Contact, Precompute, ResponseLayout, SampleContext};
pub use response::{fast_knee_torques, fast_response, human_response, measured_response, slow_response};
pub use tree_user::{TreeAttachment, TreeUser};
