//! Per-sample series of one design over a window (docs/model.md §6–8): the device's angles,
//! speeds, torques and forces, and the user's response with and without the robot.
//! Samples the robot cannot reach are NaN in every "with robot" series.

use crate::augmented::TreeUser;
use crate::augmented::{
    device_sample, fast_response, slow_response, DeviceSample, Precompute, ResponseLayout, LEFT, RIGHT,
};
use crate::cost::{evaluate, CostSpec, Evaluation};
use crate::error::Result;
use crate::human::batch::States;
use crate::human::{Data, HumanModel};
use crate::robot::dynamics::rail_forces;
use crate::robot::{Design, LegGeometry};
use crate::strategy::window_samples;
use crate::tree::TreeData;

/// One robot leg's series (one entry per window sample).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct LegSeries {
    /// θ₁, θ₂ (rad); θ̇₂, the motor speed (rad/s); θ̈₂ (rad/s²).
    pub theta1: Vec<f64>,
    /// θ₂ (rad).
    pub theta2: Vec<f64>,
    /// θ̇₂, the motor speed (rad/s).
    pub theta2_rate: Vec<f64>,
    /// θ̈₂ (rad/s²).
    pub theta2_accel: Vec<f64>,
    /// Motor torque Tm (N·m).
    pub tm: Vec<f64>,
    /// Rail-force magnitudes F₁, F₂ (N, positive pushes the bearing toward O).
    pub f1: Vec<f64>,
    /// F₂ (N).
    pub f2: Vec<f64>,
    /// Knee force A (lower on upper link), ankle force B (shoe on lower link), the
    /// leg's seat force on the user (N, ground axes), `[x, y]` per sample.
    pub knee_force: Vec<[f64; 2]>,
    /// Ankle force B (N).
    pub ankle_force: Vec<[f64; 2]>,
    /// The leg's seat force on the user (N).
    pub seat_force: Vec<[f64; 2]>,
}

impl LegSeries {
    fn push_nan(&mut self) {
        let nan = f64::NAN;
        for v in [
            &mut self.theta1,
            &mut self.theta2,
            &mut self.theta2_rate,
            &mut self.theta2_accel,
            &mut self.tm,
            &mut self.f1,
            &mut self.f2,
        ] {
            v.push(nan);
        }
        for v in [&mut self.knee_force, &mut self.ankle_force, &mut self.seat_force] {
            v.push([nan; 2]);
        }
    }
}

/// Everything about one design over a window.
#[derive(Clone, Debug, PartialEq)]
pub struct Analysis {
    /// The window's sample indices.
    pub samples: Vec<usize>,
    /// Whether both legs reach E at each sample.
    pub reachable: Vec<bool>,
    /// `(left, right)`.
    pub legs: [LegSeries; 2],
    /// Total seat force on the user (N, ground), `[x, y]`; `x` is the disturbing force Fx.
    pub seat_force: Vec<[f64; 2]>,
    /// The user's response (rows of [`ResponseLayout`]) with and without the robot,
    /// row-major `n × layout.len()`.
    pub with_robot: Vec<f64>,
    /// The response without the robot (`y₀`), same layout.
    pub without_robot: Vec<f64>,
    /// The rows of a response.
    pub layout: ResponseLayout,
    /// The design's score on `spec` over the window.
    pub evaluation: Evaluation,
}

/// The model and states the slow path runs on: the planar user's or a 3D user's.
#[derive(Clone, Copy)]
pub enum SlowPath<'a> {
    /// The planar model.
    Planar(&'a HumanModel, &'a States<'a>),
    /// A 3D user ([`TreeUser`]).
    Tree(&'a TreeUser, &'a States<'a>),
}

/// The slow path's work buffers.
enum SlowData {
    Planar(Data),
    Tree(TreeData),
}

impl SlowPath<'_> {
    fn data(self) -> SlowData {
        match self {
            SlowPath::Planar(model, _) => SlowData::Planar(Data::new(model)),
            SlowPath::Tree(user, _) => SlowData::Tree(TreeData::new(&user.model)),
        }
    }
}

/// Analyzes `design` on the window `window` of `pre`. With `slow = Some((model,
/// states))` the user's response comes from the full RNEA (the slow path) instead of
/// the precomputed linear map.
pub fn analyze(
    pre: &Precompute,
    window: &[usize],
    design: &Design,
    spec: &CostSpec,
    slow: Option<SlowPath<'_>>,
) -> Result<Analysis> {
    design.validate()?;
    pre.check_offsets(design.has_offsets())?;
    spec.validate()?;
    let samples = window_samples(pre, window)?;
    let geom = LegGeometry::new(design, &pre.settings.device);
    let mut data = slow.map(SlowPath::data);
    let n_out = pre.layout.len();
    let mut out = Analysis {
        samples: window.to_vec(),
        reachable: Vec::with_capacity(samples.len()),
        legs: [LegSeries::default(), LegSeries::default()],
        seat_force: Vec::with_capacity(samples.len()),
        with_robot: Vec::with_capacity(samples.len() * n_out),
        without_robot: Vec::with_capacity(samples.len() * n_out),
        layout: pre.layout.clone(),
        evaluation: evaluate(pre, &samples, design, spec),
    };
    for ctx in &samples {
        out.without_robot.extend_from_slice(&ctx.y0);
        match device_sample(ctx, &geom, design, &pre.attach, pre.gravity, pre.support_target()) {
            DeviceSample::Unreachable { .. } => {
                out.reachable.push(false);
                out.legs.iter_mut().for_each(LegSeries::push_nan);
                out.seat_force.push([f64::NAN; 2]);
                out.with_robot.extend(std::iter::repeat_n(f64::NAN, n_out));
            }
            DeviceSample::Reached { legs, loads } => {
                out.reachable.push(true);
                for leg in [LEFT, RIGHT] {
                    let (k, f) = (&legs[leg].kin, &legs[leg].forces);
                    let s = &mut out.legs[leg];
                    let (f1, f2) = rail_forces(&geom, k, f.seat);
                    s.theta1.push(k.theta1());
                    s.theta2.push(k.theta2());
                    s.theta2_rate.push(k.theta2_rate());
                    s.theta2_accel.push(k.theta2_accel());
                    s.tm.push(f.tm);
                    s.f1.push(f1);
                    s.f2.push(f2);
                    s.knee_force.push([f.a.x, f.a.y]);
                    s.ankle_force.push([f.b.x, f.b.y]);
                    s.seat_force.push([f.seat.x, f.seat.y]);
                }
                out.seat_force.push([loads.seat.x, loads.seat.y]);
                let y = match (slow, data.as_mut()) {
                    (Some(SlowPath::Planar(model, states)), Some(SlowData::Planar(data))) => {
                        slow_response(model, data, states, pre, ctx, &loads)?
                    }
                    (Some(SlowPath::Tree(user, states)), Some(SlowData::Tree(data))) => {
                        user.slow_response(data, states, ctx, &loads)?
                    }
                    _ => fast_response(ctx, &loads),
                };
                out.with_robot.extend_from_slice(&y);
            }
        }
    }
    Ok(out)
}
