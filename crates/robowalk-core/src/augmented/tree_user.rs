//! The augmented model on a 3D user (docs/model.md §16.10).
//!
//! The device stays planar, in the ground's x-y plane: O is fixed in the pelvis body and
//! E in each foot body (3D points), and the device sees their positions, velocities and
//! accelerations projected onto x-y. Its forces act on the user at the 3D points O and E
//! with zero z. The user's response is that of the 3D model: RNEA, then the ground
//! contact from the dynamics (§16.9; the stance foot's 6-D wrench, the minimum-norm split
//! in double support), then the knee reactions.
//!
//! The result is a [`Precompute`] like the planar user's, so the costs, the swarm, the
//! strategies and the analysis run unchanged. Its map `M` has, per anchor (O on the
//! pelvis, E on each foot), the response to a free moment about z and to unit forces
//! along x and y *at the anchor*. So the planar frames of its [`SampleContext`] (`pelvis`,
//! `feet`) are the anchors themselves, translated to O and E with no rotation: the
//! moment input `(P − anchor) × F` of a design's loads is then zero, and `y = y₀ + M w`
//! equals the slow path ([`TreeUser::slow_response`]) to round-off. Designs that move O
//! or E (§12) are refused: their offsets live in the planar model's body frames.

use super::device::RobotLoads;
use super::phase::{Phase, LEFT, N_INPUT, RIGHT};
use super::precompute::{
    validate_settings, Attachment, AugmentedSettings, Contact, Precompute, ResponseLayout, SampleContext,
};
use crate::error::{Error, Result};
use crate::human::batch::States;
use crate::human::{BodyKinematics, PointKinematics};
use crate::robot::Chord;
use crate::spatial::{Transform, Vec2};
use crate::spatial3::{Force, Vec3};
use crate::tree::contact::{base_coordinates, solve_contact_with, ContactMap};
use crate::tree::kinematics::{point_kinematics, update_kinematics};
use crate::tree::rnea::joint_reaction;
use crate::tree::{BodyForces, TreeData, TreeModel};

/// Where the device attaches to a 3D user (indices into the [`TreeModel`]).
#[derive(Clone, Debug, PartialEq)]
pub struct TreeAttachment {
    /// The pelvis body (carries the seat and O).
    pub pelvis: usize,
    /// The bodies carrying E `(left, right)` (the tali: their origins are the ankles).
    pub feet: [usize; 2],
    /// The bodies on the ground `(left, right)` (the calcanei, which the measured GRF
    /// loads in OpenSim's files).
    pub contacts: [usize; 2],
    /// The knee coordinates `(left, right)`.
    pub knees: [usize; 2],
    /// The knee joints `(left, right)` (OpenSim's joint order).
    pub knee_joints: [usize; 2],
    /// O in the pelvis frame (m).
    pub o_local: Vec3,
    /// E in each foot frame `(left, right)` (m).
    pub e_local: [Vec3; 2],
}

/// A 3D user with the device attached: the model, where the device attaches, the base
/// coordinates and the rows of a response.
#[derive(Clone, Debug)]
pub struct TreeUser {
    /// The user's 3D model.
    pub model: TreeModel,
    /// Where the device attaches.
    pub attach: TreeAttachment,
    /// The six coordinates of the ground joint.
    pub base: Vec<usize>,
    /// The rows of a response `y`: the non-base coordinates' torques, then each foot's
    /// `(fx, fy, mz)` contact (about the contact body's origin), then each knee's
    /// reaction force `(x, y)` (ground axes).
    pub layout: ResponseLayout,
}

impl TreeUser {
    /// Attaches the device to `model`; checks the indices and finds the base.
    pub fn new(model: TreeModel, attach: TreeAttachment) -> Result<TreeUser> {
        let nb = model.body_count();
        let bodies = [
            attach.pelvis,
            attach.feet[0],
            attach.feet[1],
            attach.contacts[0],
            attach.contacts[1],
        ];
        if bodies.iter().any(|&b| b >= nb) || attach.contacts[0] == attach.contacts[1] {
            return Err(Error::Config(format!(
                "attachment bodies {bodies:?}: expected indices below {nb}, two different contact bodies"
            )));
        }
        if attach.knees.iter().any(|&c| c >= model.dof())
            || attach.knee_joints.iter().any(|&j| j >= model.joints.len())
        {
            return Err(Error::Config(
                "knee coordinate or joint index out of range".into(),
            ));
        }
        let points = [attach.o_local, attach.e_local[0], attach.e_local[1]];
        if points.iter().any(|p| !p.iter().all(|v| v.is_finite())) {
            return Err(Error::Config(format!(
                "attachment points must be finite, got {points:?}"
            )));
        }
        let base = base_coordinates(&model)?;
        let actuated: Vec<usize> = (0..model.dof()).filter(|c| !base.contains(c)).collect();
        if attach.knees.iter().any(|k| !actuated.contains(k)) {
            return Err(Error::Config("a knee coordinate is a base coordinate".into()));
        }
        Ok(TreeUser {
            model,
            attach,
            base,
            layout: ResponseLayout { actuated },
        })
    }

    /// The per-sample, design-free part over a trial (contact from the dynamics only).
    pub fn precompute(
        &self,
        states: &States<'_>,
        phase: &[Phase],
        settings: AugmentedSettings,
    ) -> Result<Precompute> {
        if phase.len() != states.n {
            return Err(Error::Gait(format!(
                "{} phase labels for {} samples",
                phase.len(),
                states.n
            )));
        }
        if settings.contact != Contact::Dynamics {
            return Err(Error::Config(
                "a 3D user's baseline takes the contact from the dynamics (contact='dynamics')".into(),
            ));
        }
        validate_settings(&settings)?;
        let mut data = TreeData::new(&self.model);
        let samples = (0..states.n)
            .map(|k| {
                self.sample_context(&mut data, states, k, phase[k])
                    .map_err(|e| Error::Gait(format!("sample {k}: {e}")))
            })
            .collect::<Result<Vec<_>>>()?;
        let g = self.model.gravity;
        Ok(Precompute {
            samples,
            attach: self.planar_attachment(),
            settings,
            layout: self.layout.clone(),
            gravity: Vec2::new(g.x, g.y),
            weight: self.model.total_mass() * g.norm(),
            tree_user: true,
        })
    }

    /// The planar [`Attachment`] a [`Precompute`] carries: the same bodies and knees,
    /// the attachment points at the anchors' own origins (see the module's notes).
    fn planar_attachment(&self) -> Attachment {
        let a = &self.attach;
        Attachment {
            pelvis: a.pelvis,
            feet: a.feet,
            knees: a.knees,
            knee_joints: a.knee_joints,
            o_local: Vec2::ZERO,
            e_local: [Vec2::ZERO; 2],
        }
    }

    /// O and E (left, right) in 3D: position, velocity, acceleration (after the
    /// kinematics of the state are in `data`).
    fn anchors(&self, data: &TreeData) -> [[Vec3; 3]; 3] {
        let a = &self.attach;
        [
            point_kinematics(&self.model, data, a.pelvis, &a.o_local),
            point_kinematics(&self.model, data, a.feet[LEFT], &a.e_local[LEFT]),
            point_kinematics(&self.model, data, a.feet[RIGHT], &a.e_local[RIGHT]),
        ]
    }

    fn sample_context(
        &self,
        data: &mut TreeData,
        states: &States<'_>,
        k: usize,
        phase: Phase,
    ) -> Result<SampleContext> {
        let state = states.sample(k, self.model.dof());
        update_kinematics(&self.model, data, state[0], state[1], state[2]);
        let anchors = self.anchors(data);
        let planar = anchors.map(|[p, v, a]| PointKinematics {
            pos: Vec2::new(p.x, p.y),
            vel: Vec2::new(v.x, v.y),
            acc: Vec2::new(a.x, a.y),
        });
        let frame = |p: &PointKinematics| BodyKinematics {
            pose: Transform {
                cos: 1.0,
                sin: 0.0,
                pos: p.pos,
            },
            ..BodyKinematics::default()
        };
        // the contact's map depends on the configuration alone: once for y₀ and M
        let contact = self.contact_map(data, state[0], phase);
        let none = BodyForces::zeros(self.model.body_count());
        let y0 = self.response(data, state, -self.model.gravity, phase, &contact, &none)?;
        let map = self.response_map(data, state[0], phase, &contact, &anchors)?;
        let knee_rows = self
            .attach
            .knees
            .map(|c| self.layout.torque(c).expect("knees are actuated"));
        let row = |r: usize| -> [f64; N_INPUT] {
            map[r * N_INPUT..(r + 1) * N_INPUT]
                .try_into()
                .expect("N_INPUT wide")
        };
        // forces at the anchors: the moment inputs are zero, the force columns remain
        let point_row = |r: usize| {
            let m = row(r);
            [m[1], m[2], m[4], m[5], m[7], m[8]]
        };
        let (o, e) = (planar[0], [planar[1], planar[2]]);
        Ok(SampleContext {
            index: k,
            phase,
            pelvis: frame(&o),
            feet: [frame(&e[LEFT]), frame(&e[RIGHT])],
            o,
            e,
            reach: [(e[LEFT].pos - o.pos).norm(), (e[RIGHT].pos - o.pos).norm()],
            chords: [Chord::new(&o, &e[LEFT]), Chord::new(&o, &e[RIGHT])],
            knee_tau0: knee_rows.map(|r| y0[r]),
            knee_map: knee_rows.map(row),
            knee_point_map: knee_rows.map(point_row),
            y0,
            map,
        })
    }

    /// `M` (row-major, `len × N_INPUT`): per anchor, the response to a unit free moment
    /// about z on its body and to unit forces along x and y at the anchor, from the
    /// motionless, gravity-free state (the part of the response linear in the loads).
    fn response_map(
        &self,
        data: &mut TreeData,
        q: &[f64],
        phase: Phase,
        contact: &ContactMap,
        anchors: &[[Vec3; 3]; 3],
    ) -> Result<Vec<f64>> {
        let zeros = vec![0.0; self.model.dof()];
        let bodies = [
            self.attach.pelvis,
            self.attach.feet[LEFT],
            self.attach.feet[RIGHT],
        ];
        let mut map = vec![0.0; self.layout.len() * N_INPUT];
        let mut loads = BodyForces::zeros(self.model.body_count());
        for input in 0..N_INPUT {
            let (which, component) = (input / 3, input % 3);
            let mut w = [0.0; 3];
            w[component] = 1.0;
            loads.per_body.iter_mut().for_each(|f| *f = Force::ZERO);
            let at = anchors[which][0];
            loads.per_body[bodies[which]] = Force::new(Vec3::new(0.0, 0.0, w[0]), Vec3::zeros())
                + Force::at_point(at, Vec3::new(w[1], w[2], 0.0));
            let still = [q, &zeros[..], &zeros[..]];
            let column = self.response(data, still, Vec3::zeros(), phase, contact, &loads)?;
            for (r, v) in column.iter().enumerate() {
                map[r * N_INPUT + input] = *v;
            }
        }
        Ok(map)
    }

    /// The [`ContactMap`] of the phase's stance feet at configuration `q`.
    pub fn contact_map(&self, data: &mut TreeData, q: &[f64], phase: Phase) -> ContactMap {
        let feet: Vec<usize> = stance_legs(phase)
            .iter()
            .map(|&l| self.attach.contacts[l])
            .collect();
        ContactMap::new(&self.model, data, q, &feet)
    }

    /// The user's response `y` at one state with the ground accelerating at `a_ground`
    /// (`−g`, or zero for the linear part) under `loads`: RNEA, the contact of the phase,
    /// then the rows of [`TreeUser::layout`].
    pub fn response(
        &self,
        data: &mut TreeData,
        state: [&[f64]; 3],
        a_ground: Vec3,
        phase: Phase,
        contact: &ContactMap,
        loads: &BodyForces,
    ) -> Result<Vec<f64>> {
        let legs = stance_legs(phase);
        let sol = solve_contact_with(&self.model, data, state, a_ground, loads, contact, &self.base)?;
        let mut y = vec![0.0; self.layout.len()];
        for (r, &coord) in self.layout.actuated.iter().enumerate() {
            y[r] = sol.tau[coord];
        }
        for (&leg, w) in legs.iter().zip(&sol.wrenches) {
            let row = self.layout.contact(leg);
            y[row..row + 3].copy_from_slice(&[w.f.x, w.f.y, w.n.z]);
        }
        for leg in [LEFT, RIGHT] {
            // the last RNEA had the contact applied: the reaction includes it
            let f = joint_reaction(&self.model, data, self.attach.knee_joints[leg])
                .map_or(Vec3::zeros(), |w| w.f);
            let row = self.layout.knee_force(leg);
            y[row..row + 2].copy_from_slice(&[f.x, f.y]);
        }
        Ok(y)
    }

    /// The slow path: the response to the device's loads as point forces at the 3D O
    /// and E (zero z), by the full RNEA and contact solve.
    pub fn slow_response(
        &self,
        data: &mut TreeData,
        states: &States<'_>,
        ctx: &SampleContext,
        loads: &RobotLoads,
    ) -> Result<Vec<f64>> {
        let state = states.sample(ctx.index, self.model.dof());
        update_kinematics(&self.model, data, state[0], state[1], state[2]);
        let anchors = self.anchors(data);
        let mut ext = BodyForces::zeros(self.model.body_count());
        let forces = [loads.seat, loads.feet[LEFT], loads.feet[RIGHT]];
        let bodies = [
            self.attach.pelvis,
            self.attach.feet[LEFT],
            self.attach.feet[RIGHT],
        ];
        for ((&b, f), [p, _, _]) in bodies.iter().zip(forces).zip(anchors) {
            ext.per_body[b] += Force::at_point(p, Vec3::new(f.x, f.y, 0.0));
        }
        let contact = self.contact_map(data, state[0], ctx.phase);
        self.response(data, state, -self.model.gravity, ctx.phase, &contact, &ext)
    }
}

/// The legs on the ground in a phase (left first).
fn stance_legs(phase: Phase) -> &'static [usize] {
    match phase {
        Phase::SspL => &[LEFT],
        Phase::SspR => &[RIGHT],
        Phase::Dsp => &[LEFT, RIGHT],
        Phase::Flight => &[],
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::augmented::{device_sample, DeviceSample};
    use crate::robot::{Design, LegGeometry};
    use crate::test_models::trees::gait2392;
    use crate::test_models::{assert_fast_equals_slow, quarters, spread_design};

    /// gait2392 with the device: O 5 cm behind and 3 cm above the pelvis origin, E 5 cm
    /// ahead of each ankle, the calcanei on the ground.
    fn user() -> TreeUser {
        let model = TreeModel::new(&gait2392()).unwrap();
        let b = |n: &str| model.body_index(n).unwrap();
        let c = |n: &str| model.coordinates.iter().position(|x| x == n).unwrap();
        let j = |n: &str| model.joints.iter().position(|x| x == n).unwrap();
        let attach = TreeAttachment {
            pelvis: b("pelvis"),
            feet: [b("talus_l"), b("talus_r")],
            contacts: [b("calcn_l"), b("calcn_r")],
            knees: [c("knee_angle_l"), c("knee_angle_r")],
            knee_joints: [j("knee_l"), j("knee_r")],
            o_local: Vec3::new(-0.05, 0.03, 0.0),
            e_local: [Vec3::new(0.05, 0.0, 0.0); 2],
        };
        TreeUser::new(model, attach).unwrap()
    }

    /// A smooth walk-like 3D motion: every coordinate swings about a standing pose
    /// (pelvis 0.93 m up, knees bent) at its own frequency and phase, `n` samples over 1 s.
    fn motion(model: &TreeModel, n: usize) -> [Vec<f64>; 3] {
        let dof = model.dof();
        let (mut q, mut qd, mut qdd) = (vec![], vec![], vec![]);
        for k in 0..n {
            let t = k as f64 / n as f64;
            for (i, name) in model.coordinates.iter().enumerate() {
                let (mean, amp) = match name.as_str() {
                    "pelvis_ty" => (0.93, 0.02),
                    "pelvis_tx" => (0.0, 0.3),
                    n if n.starts_with("knee") => (-0.4, 0.3),
                    n if n.starts_with("hip_flexion") => (0.1, 0.3),
                    _ => (0.0, 0.05),
                };
                let w = std::f64::consts::TAU * (1.0 + (i % 3) as f64 * 0.5);
                let phi = i as f64 * 0.7;
                q.push(mean + amp * (w * t + phi).sin());
                qd.push(amp * w * (w * t + phi).cos());
                qdd.push(-amp * w * w * (w * t + phi).sin());
            }
        }
        assert_eq!(q.len(), n * dof);
        [q, qd, qdd]
    }

    #[test]
    fn fast_path_equals_slow_path_on_a_3d_user() {
        let user = user();
        let [q, qd, qdd] = motion(&user.model, 40);
        let states = States {
            q: &q,
            qd: &qd,
            qdd: &qdd,
            n: 40,
        };
        let pre = user
            .precompute(&states, &quarters(40), AugmentedSettings::default())
            .unwrap();
        let mut data = TreeData::new(&user.model);
        let designs = (0..12).map(|i| spread_design(i, false));
        let checked = assert_fast_equals_slow(&pre, designs, |ctx, loads| {
            user.slow_response(&mut data, &states, ctx, loads).unwrap()
        });
        assert!(checked > 200, "only {checked} reachable samples checked");
    }

    #[test]
    fn standing_still_the_seat_carries_p_w_and_the_ground_carries_everyone() {
        let user = user();
        let dof = user.model.dof();
        let mut q = vec![0.0; dof];
        let c = |n: &str| user.model.coordinates.iter().position(|x| x == n).unwrap();
        q[c("pelvis_ty")] = 0.93;
        q[c("hip_flexion_l")] = 0.5; // left leg lifted: right single support
        q[c("knee_angle_l")] = -0.8;
        let zeros = vec![0.0; dof];
        let states = States {
            q: &q,
            qd: &zeros,
            qdd: &zeros,
            n: 1,
        };
        let settings = AugmentedSettings::default();
        let pre = user.precompute(&states, &[Phase::SspR], settings).unwrap();
        let design = Design::intuitive();
        let geom = LegGeometry::new(&design, &settings.device);
        let ctx = &pre.samples[0];
        let DeviceSample::Reached { loads, .. } = device_sample(
            ctx,
            &geom,
            &design,
            &pre.attach,
            pre.gravity,
            pre.support_target(),
        ) else {
            panic!("the intuitive design must reach");
        };
        let w = pre.weight;
        assert!((loads.seat.y - 0.33 * w).abs() < 1e-9 * w);
        let mut data = TreeData::new(&user.model);
        let y = user.slow_response(&mut data, &states, ctx, &loads).unwrap();
        let robot = 2.0 * (settings.device.m1 + settings.device.m2) * user.model.gravity.norm();
        let r = pre.layout.contact(RIGHT);
        assert!(y[r].abs() < 1e-9 * w, "horizontal ground force {}", y[r]);
        assert!(
            (y[r + 1] - (w + robot)).abs() < 1e-9 * w,
            "ground {} vs {}",
            y[r + 1],
            w + robot
        );
        assert_eq!(
            &y[pre.layout.contact(LEFT)..pre.layout.contact(LEFT) + 3],
            &[0.0; 3]
        );
    }

    #[test]
    fn designs_that_move_o_or_e_are_refused() {
        let user = user();
        let [q, qd, qdd] = motion(&user.model, 4);
        let states = States {
            q: &q,
            qd: &qd,
            qdd: &qdd,
            n: 4,
        };
        let pre = user
            .precompute(&states, &quarters(4), AugmentedSettings::default())
            .unwrap();
        assert!(pre.check_offsets(false).is_ok());
        let err = pre.check_offsets(true).unwrap_err().to_string();
        assert!(err.contains("planar"), "{err}");
    }
}
