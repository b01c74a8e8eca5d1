//! # robowalk-core
//!
//! The pure-Rust core of robowalk: planar multibody dynamics of a human model, the
//! RoboWalk device, their augmented model, and the design optimization of the paper
//! *RoboWalk: augmented human-robot mathematical modelling for design optimization*
//! (Moosavian et al.). Section numbers (§) refer to the project's `docs/model.md`.
//!
//! Data flows one way:
//!
//! ```text
//! gait (q, q̇, q̈, phases) ──► human (FK, RNEA) ──► augmented::Precompute (per sample, design-free)
//!                                                        │
//!      pso ◄── strategy (per-sample / whole-gait / HMIL) ◄── cost (J₁ J₂ J₃ + violation) ◄── robot
//! ```
//!
//! SI units everywhere (m, kg, s, N, N·m, rad); axes are OpenSim's (x forward, y up,
//! rotations about +z). The core knows nothing of files or Python.
//!
//! ## Example
//!
//! A device design and the geometry the per-sample equations use:
//!
//! ```
//! use robowalk_core::robot::{Design, DeviceSettings, LegGeometry};
//!
//! // the paper's intuitive design: L 0.55 m, r 0.55 m, R 0.20 m, θopt 30°
//! let design = Design::new(0.55, 0.55, 0.20, 30f64.to_radians());
//! assert_eq!(design, Design::intuitive());
//! design.validate()?;
//!
//! // the rods from O to the two rail bearings (LL₁, LL₂ in the paper), in m
//! let leg = LegGeometry::new(&design, &DeviceSettings::default());
//! assert!((leg.ll1 - 0.390).abs() < 1e-3 && leg.ll2 > leg.ll1);
//!
//! // a design vector [L, r, R, θopt] as the optimizers see it; bad lengths are refused
//! assert!(Design::from_vector(&[0.26, 0.72, 0.15, 0.87])?.validate().is_ok());
//! assert!(Design::new(-0.1, 0.5, 0.2, 0.5).validate().is_err());
//! # Ok::<(), robowalk_core::error::Error>(())
//! ```
//!
//! The human model comes from a [`human::ModelSpec`] (the Python package builds it from
//! an OpenSim `.osim` file), the gait from [`augmented::Precompute`], and
//! [`strategy::run`] runs one of the paper's three optimization strategies.

pub mod analysis;
pub mod augmented;
pub mod cost;
pub mod cost_batch;
mod dispatch;
pub mod error;
pub mod human;
pub mod polish;
pub mod population;
pub mod pso;
pub mod robot;
mod samples;
pub mod simd;
pub mod spatial;
pub mod spatial3;
pub mod spline;
pub mod strategy;
#[cfg(any(test, feature = "fixtures"))]
pub mod test_models;
pub mod tree;
pub mod trig;

pub use error::{Error, Result};
