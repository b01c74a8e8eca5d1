//! The fixtures of the core's unit tests and of the benches (compiled for the tests and
//! with the `fixtures` feature, which `benches/core.rs` enables):
//!
//! * a gait10dof18musc-like planar human (numbers of the same size as OpenSim's model;
//!   the cross-checks against OpenSim itself live in the Python tests) and a smooth
//!   synthetic walk-like motion of it ([`Trial::synthetic`]);
//! * random trees for property tests;
//! * the bundled subject01 walk ([`subject01`], [`Trial::subject01`]): the benches' setting.

use crate::augmented::{Attachment, AugmentedSettings, Phase, Precompute, LEFT, RIGHT};
use crate::human::batch::States;
use crate::human::{BodySpec, ExternalForces, FrameSpec, HumanModel, JointSpec, JointSpecKind, ModelSpec};
use crate::spatial::Vec2;

#[rustfmt::skip]
#[allow(missing_docs)]
pub mod subject01;
#[rustfmt::skip]
pub mod trees;

/// A body of a model spec.
pub fn body(name: &str, mass: f64, com: [f64; 2], izz: f64) -> BodySpec {
    BodySpec {
        name: name.into(),
        mass,
        com,
        izz,
    }
}

/// A revolute joint of a model spec.
pub fn revolute(
    name: &str,
    coordinate: &str,
    parent: Option<usize>,
    child: usize,
    x: f64,
    y: f64,
    angle: f64,
) -> JointSpec {
    JointSpec {
        name: name.into(),
        kind: JointSpecKind::Revolute {
            coordinate: coordinate.into(),
        },
        parent,
        child,
        x,
        y,
        angle,
    }
}

/// A planar joint (the floating base) of a model spec: coordinates `[rotation, tx, ty]`.
pub fn planar(
    name: &str,
    [rotation, tx, ty]: [&str; 3],
    parent: Option<usize>,
    child: usize,
    x: f64,
    y: f64,
    angle: f64,
) -> JointSpec {
    JointSpec {
        name: name.into(),
        kind: JointSpecKind::Planar {
            rotation: rotation.into(),
            tx: tx.into(),
            ty: ty.into(),
        },
        parent,
        child,
        x,
        y,
        angle,
    }
}

/// A frame of a model spec, fixed on `body`.
pub fn frame(name: &str, body: usize, x: f64, y: f64, angle: f64) -> FrameSpec {
    FrameSpec {
        name: name.into(),
        body,
        x,
        y,
        angle,
    }
}

/// The coordinate names of gait10dof18musc, in its CoordinateSet order.
pub const COORDINATES: [&str; 10] = [
    "pelvis_tilt",
    "pelvis_tx",
    "pelvis_ty",
    "hip_flexion_r",
    "knee_angle_r",
    "ankle_angle_r",
    "hip_flexion_l",
    "knee_angle_l",
    "ankle_angle_l",
    "lumbar_extension",
];

/// A 10-DoF, 8-body planar human shaped like gait10dof18musc (pelvis, femurs,
/// tibias, feet, torso), with the feet's OpenSim frames `calcn_*`.
pub fn gait_like_spec() -> ModelSpec {
    let bodies = vec![
        body("pelvis", 11.777, [-0.0707, 0.0], 0.0577),
        body("femur_r", 9.3014, [0.0, -0.17], 0.1412),
        body("tibia_r", 3.7075, [0.0, -0.1867], 0.0504),
        body("talus_r", 1.5666, [0.0623, -0.0226], 0.0067),
        body("femur_l", 9.3014, [0.0, -0.17], 0.1412),
        body("tibia_l", 3.7075, [0.0, -0.1867], 0.0504),
        body("talus_l", 1.5666, [0.0623, -0.0226], 0.0067),
        body("torso", 34.2366, [-0.03, 0.32], 1.4745),
    ];
    let joints = vec![
        planar(
            "ground_pelvis",
            ["pelvis_tilt", "pelvis_tx", "pelvis_ty"],
            None,
            0,
            0.0,
            0.0,
            0.0,
        ),
        revolute("hip_r", "hip_flexion_r", Some(0), 1, -0.0707, -0.0661, 0.0),
        revolute("knee_r", "knee_angle_r", Some(1), 2, -0.0045, -0.3958, 0.0),
        revolute("ankle_r", "ankle_angle_r", Some(2), 3, 0.0, -0.43, 0.0),
        revolute("hip_l", "hip_flexion_l", Some(0), 4, -0.0707, -0.0661, 0.0),
        revolute("knee_l", "knee_angle_l", Some(4), 5, -0.0045, -0.3958, 0.0),
        revolute("ankle_l", "ankle_angle_l", Some(5), 6, 0.0, -0.43, 0.0),
        revolute("back", "lumbar_extension", Some(0), 7, -0.1007, 0.0815, 0.0),
    ];
    let frames = vec![
        frame("calcn_r", 3, -0.04877, -0.04195, 0.0),
        frame("calcn_l", 6, -0.04877, -0.04195, 0.0),
    ];
    ModelSpec {
        name: "gait_like".into(),
        gravity: [0.0, -9.80665],
        coordinates: COORDINATES.iter().map(|s| s.to_string()).collect(),
        bodies,
        joints,
        frames,
    }
}

/// The model of [`gait_like_spec`].
pub fn gait_like() -> HumanModel {
    HumanModel::from_spec(&gait_like_spec()).expect("valid fixture")
}

/// A random planar tree with a floating base and `n_revolute` revolute joints, from
/// a stream of numbers in [0, 1) (so proptest can shrink it).
pub fn random_tree(n_revolute: usize, u: &[f64]) -> HumanModel {
    let mut k = 0;
    let mut next = || {
        let v = u[k % u.len()];
        k += 1;
        v
    };
    let mut coordinates = vec!["rz".to_string(), "tx".to_string(), "ty".to_string()];
    let mut bodies = vec![body(
        "b0",
        1.0 + 10.0 * next(),
        [next() - 0.5, next() - 0.5],
        0.01 + next(),
    )];
    let (x, y, angle) = (next() - 0.5, next() - 0.5, 3.0 * (next() - 0.5));
    let mut joints = vec![planar("base", ["rz", "tx", "ty"], None, 0, x, y, angle)];
    for i in 1..=n_revolute {
        let parent = ((next() * i as f64) as usize).min(i - 1);
        let name = format!("q{i}");
        coordinates.push(name.clone());
        bodies.push(body(
            &format!("b{i}"),
            0.1 + 5.0 * next(),
            [next() - 0.5, next() - 0.5],
            0.001 + next(),
        ));
        let (x, y, angle) = (next() - 0.5, next() - 0.5, 3.0 * (next() - 0.5));
        joints.push(revolute(&format!("j{i}"), &name, Some(parent), i, x, y, angle));
    }
    // Shuffle the coordinate order so that q order ≠ joint order, as in OpenSim.
    coordinates.rotate_left(1);
    let spec = ModelSpec {
        name: "random".into(),
        gravity: [2.0 * (next() - 0.5), -9.81],
        coordinates,
        bodies,
        joints,
        frames: vec![],
    };
    HumanModel::from_spec(&spec).expect("valid random tree")
}

/// The attachment of the device to a gait-like model (pelvis, `talus_*` feet, knees,
/// `tibia_*` knee joints) with O at `o_local` on the pelvis and E at (0.05, 0) on each
/// foot: what `robowalk.AugmentedModel` builds by default.
pub fn attachment_at(model: &HumanModel, o_local: Vec2) -> Attachment {
    let b = |name: &str| model.body(name).expect("fixture body");
    let c = |name: &str| model.coordinate(name).expect("fixture coordinate");
    Attachment {
        pelvis: b("pelvis"),
        feet: [b("talus_l"), b("talus_r")],
        knees: [c("knee_angle_l"), c("knee_angle_r")],
        knee_joints: [b("tibia_l"), b("tibia_r")],
        o_local,
        e_local: [Vec2::new(0.05, 0.0); 2],
    }
}

/// [`attachment_at`] with O at (−0.05, 0.03).
pub fn attachment(model: &HumanModel) -> Attachment {
    attachment_at(model, Vec2::new(-0.05, 0.03))
}

/// A smooth synthetic walk-like motion of the gait-like model: `n` samples over 1 s,
/// row-major `(q, q̇, q̈)`.
pub fn synthetic_states(n: usize) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let (mut q, mut qd, mut qdd) = (vec![], vec![], vec![]);
    let amp = [0.05, 0.0, 0.02, 0.4, 0.3, 0.2, 0.4, 0.3, 0.2, 0.05];
    let mean = [0.0, 0.0, 0.93, 0.1, -0.3, 0.0, 0.1, -0.3, 0.0, -0.05];
    for k in 0..n {
        let t = k as f64 / n as f64;
        for c in 0..10 {
            let w = 2.0 * std::f64::consts::PI * (1.0 + (c % 3) as f64 * 0.5);
            let phi = c as f64
                + if (6..9).contains(&c) {
                    std::f64::consts::PI
                } else {
                    0.0
                };
            let extra = if c == 1 {
                (1.2 * t, 1.2, 0.0)
            } else {
                (0.0, 0.0, 0.0)
            };
            q.push(mean[c] + amp[c] * (w * t + phi).sin() + extra.0);
            qd.push(amp[c] * w * (w * t + phi).cos() + extra.1);
            qdd.push(-amp[c] * w * w * (w * t + phi).sin() + extra.2);
        }
    }
    (q, qd, qdd)
}

/// `n` phases in four quarters: left single support, double support, right single
/// support, flight.
pub fn quarters(n: usize) -> Vec<Phase> {
    (0..n)
        .map(|k| match (k * 4) / n {
            0 => Phase::SspL,
            1 => Phase::Dsp,
            2 => Phase::SspR,
            _ => Phase::Flight,
        })
        .collect()
}

/// A model, a motion of it with its phases, and the device's attachment.
pub struct Trial {
    /// The human model.
    pub model: HumanModel,
    /// Row-major `n × dof` coordinates, velocities and accelerations.
    pub q: Vec<f64>,
    /// See `q`.
    pub qd: Vec<f64>,
    /// See `q`.
    pub qdd: Vec<f64>,
    /// One phase per sample.
    pub phase: Vec<Phase>,
    /// Where the device attaches.
    pub attach: Attachment,
}

impl Trial {
    /// The synthetic motion of the gait-like model ([`synthetic_states`]) with `phase`
    /// (one per sample) and the default [`attachment`].
    pub fn synthetic(phase: Vec<Phase>) -> Trial {
        let model = gait_like();
        let (q, qd, qdd) = synthetic_states(phase.len());
        let attach = attachment(&model);
        Trial {
            model,
            q,
            qd,
            qdd,
            phase,
            attach,
        }
    }

    /// The bundled subject01 walk (151 samples, 60 Hz) on its model, O at
    /// [`subject01::O_LOCAL`].
    pub fn subject01() -> Trial {
        let model = HumanModel::from_spec(&subject01::spec()).expect("fixture model builds");
        let flat = |a: &[[f64; 10]]| a.iter().flatten().copied().collect::<Vec<f64>>();
        let phase = subject01::PHASE
            .iter()
            .map(|&c| Phase::from_code(c).expect("fixture phase code"))
            .collect();
        let [ox, oy] = subject01::O_LOCAL;
        let attach = attachment_at(&model, Vec2::new(ox, oy));
        Trial {
            q: flat(&subject01::Q),
            qd: flat(&subject01::QD),
            qdd: flat(&subject01::QDD),
            model,
            phase,
            attach,
        }
    }

    /// The trial's states.
    pub fn states(&self) -> States<'_> {
        States::new(&self.model, &self.q, &self.qd, &self.qdd).expect("fixture states")
    }

    /// Synthetic measured ground reaction forces, one set per sample: a force on each
    /// foot in contact (by the phase) at a ground point near it, with a free moment.
    /// Not in balance with the motion, so the pelvis residuals are not zero.
    pub fn measured_loads(&self) -> Vec<ExternalForces> {
        let n = self.phase.len();
        (0..n)
            .map(|k| {
                let mut loads = ExternalForces::zeros(self.model.body_count());
                let t = k as f64 / n as f64;
                let feet: &[usize] = match self.phase[k] {
                    Phase::SspL => &[LEFT],
                    Phase::SspR => &[RIGHT],
                    Phase::Dsp => &[LEFT, RIGHT],
                    Phase::Flight => &[],
                };
                for &leg in feet {
                    let share = 1.0 / feet.len() as f64;
                    let force = Vec2::new(60.0 * (7.0 * t).sin(), share * (700.0 + 90.0 * (5.0 * t).cos()));
                    let at = Vec2::new(1.2 * t + 0.1 * leg as f64, 0.0);
                    loads.add_point_force(self.attach.feet[leg], at, force, 2.0 * (3.0 * t).cos());
                }
                loads
            })
            .collect()
    }

    /// The augmented model's precompute of the trial with `settings` (with
    /// [`Trial::measured_loads`] for [`Contact::Measured`](crate::augmented::Contact)).
    pub fn precompute(&self, settings: AugmentedSettings) -> Precompute {
        Precompute::with_measured_loads(
            &self.model,
            &self.states(),
            &self.phase,
            self.attach.clone(),
            settings,
            Some(&self.measured_loads()),
        )
        .expect("fixture precompute")
    }
}

/// The precompute of the synthetic motion with `phase` and the default settings.
pub fn precompute(phase: Vec<Phase>) -> Precompute {
    Trial::synthetic(phase).precompute(AugmentedSettings::default())
}

/// The `i`-th design of a fixed spread over the box (L 0.45–0.65 m, r 0.45–0.75 m, R
/// 0.15–0.55 m, θopt 10–50°); with `offsets`, every other one also moves O and E.
pub fn spread_design(i: usize, offsets: bool) -> crate::robot::Design {
    let f = |k: usize| ((i * 7 + k * 13) % 17) as f64 / 17.0;
    let mut design = crate::robot::Design::new(
        0.45 + 0.2 * f(1),
        0.45 + 0.3 * f(2),
        0.15 + 0.4 * f(3),
        (10.0 + 40.0 * f(4)).to_radians(),
    );
    if offsets && i % 2 == 1 {
        design.o_offset = Vec2::new(0.1 * (f(5) - 0.5), 0.1 * (f(6) - 0.5));
        design.e_offset = 0.1 * f(7);
    }
    design
}

/// Holds the fast path `y₀ + M w` (and the cost's knee torques) equal to `slow` at every
/// sample of `pre` each design reaches, to 1e-9 of the response's scale; returns how
/// many samples were checked.
pub fn assert_fast_equals_slow(
    pre: &Precompute,
    designs: impl IntoIterator<Item = crate::robot::Design>,
    mut slow: impl FnMut(&crate::augmented::SampleContext, &crate::augmented::RobotLoads) -> Vec<f64>,
) -> usize {
    use crate::augmented::{device_sample, fast_knee_torques, fast_response, DeviceSample};
    let mut checked = 0;
    for design in designs {
        let geom = crate::robot::LegGeometry::new(&design, &pre.settings.device);
        for ctx in &pre.samples {
            let DeviceSample::Reached { loads, .. } = device_sample(
                ctx,
                &geom,
                &design,
                &pre.attach,
                pre.gravity,
                pre.support_target(),
            ) else {
                continue;
            };
            let fast = fast_response(ctx, &loads);
            let slow = slow(ctx, &loads);
            let scale = slow.iter().fold(1.0f64, |m, v| m.max(v.abs()));
            for (a, b) in fast.iter().zip(&slow) {
                assert!(
                    (a - b).abs() < 1e-9 * scale,
                    "sample {}: fast {a} vs slow {b}",
                    ctx.index
                );
            }
            let knees = fast_knee_torques(ctx, &loads, !design.has_offsets());
            let folded = fast_knee_torques(ctx, &loads, false);
            assert!((knees[0] - folded[0]).abs() + (knees[1] - folded[1]).abs() < 1e-9 * scale);
            for leg in [LEFT, RIGHT] {
                let r = pre.layout.torque(pre.attach.knees[leg]).unwrap();
                assert!((knees[leg] - slow[r]).abs() < 1e-9 * scale);
            }
            checked += 1;
        }
    }
    checked
}
