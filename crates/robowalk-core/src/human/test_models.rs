//! Models for the core's unit tests: a gait10dof18musc-like planar human (numbers of
//! the same size as OpenSim's model; the cross-checks against OpenSim itself live in
//! the Python tests) and random trees for property tests.

use super::model::{BodySpec, FrameSpec, HumanModel, JointSpec, JointSpecKind, ModelSpec};

fn body(name: &str, mass: f64, com: [f64; 2], izz: f64) -> BodySpec {
    BodySpec {
        name: name.into(),
        mass,
        com,
        izz,
    }
}

fn revolute(name: &str, coordinate: &str, parent: usize, child: usize, x: f64, y: f64) -> JointSpec {
    JointSpec {
        name: name.into(),
        kind: JointSpecKind::Revolute {
            coordinate: coordinate.into(),
        },
        parent: Some(parent),
        child,
        x,
        y,
        angle: 0.0,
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
    let mut joints = vec![JointSpec {
        name: "ground_pelvis".into(),
        kind: JointSpecKind::Planar {
            rotation: "pelvis_tilt".into(),
            tx: "pelvis_tx".into(),
            ty: "pelvis_ty".into(),
        },
        parent: None,
        child: 0,
        x: 0.0,
        y: 0.0,
        angle: 0.0,
    }];
    joints.push(revolute("hip_r", "hip_flexion_r", 0, 1, -0.0707, -0.0661));
    joints.push(revolute("knee_r", "knee_angle_r", 1, 2, -0.0045, -0.3958));
    joints.push(revolute("ankle_r", "ankle_angle_r", 2, 3, 0.0, -0.43));
    joints.push(revolute("hip_l", "hip_flexion_l", 0, 4, -0.0707, -0.0661));
    joints.push(revolute("knee_l", "knee_angle_l", 4, 5, -0.0045, -0.3958));
    joints.push(revolute("ankle_l", "ankle_angle_l", 5, 6, 0.0, -0.43));
    joints.push(revolute("back", "lumbar_extension", 0, 7, -0.1007, 0.0815));
    let frames = vec![
        FrameSpec {
            name: "calcn_r".into(),
            body: 3,
            x: -0.04877,
            y: -0.04195,
            angle: 0.0,
        },
        FrameSpec {
            name: "calcn_l".into(),
            body: 6,
            x: -0.04877,
            y: -0.04195,
            angle: 0.0,
        },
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
    let mut joints = vec![JointSpec {
        name: "base".into(),
        kind: JointSpecKind::Planar {
            rotation: "rz".into(),
            tx: "tx".into(),
            ty: "ty".into(),
        },
        parent: None,
        child: 0,
        x: next() - 0.5,
        y: next() - 0.5,
        angle: 3.0 * (next() - 0.5),
    }];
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
        let mut j = revolute(&format!("j{i}"), &name, parent, i, next() - 0.5, next() - 0.5);
        j.angle = 3.0 * (next() - 0.5);
        joints.push(j);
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
