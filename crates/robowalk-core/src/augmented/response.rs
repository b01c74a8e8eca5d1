//! The human's response `y` to the robot's loads (docs/model.md §8): the fast path
//! `y = y₀ + M w` and the slow path (full RNEA and contact solve).

use super::device::RobotLoads;
use super::phase::{Phase, LEFT, N_INPUT, RIGHT};
use super::precompute::{Attachment, Contact, Precompute, ResponseLayout, SampleContext};
use crate::error::Result;
use crate::human::batch::States;
use crate::human::contact::{double_support_from, single_support_from, ContactPoint};
use crate::human::rnea::{joint_reaction_in_ground, rnea, rnea_in_field};
use crate::human::{ContactWrench, Data, ExternalForces, HumanModel};
use crate::spatial::{Force, Motion, Vec2};

/// The human's response `y` at one sample (the slow path when `loads` holds the
/// robot's forces): RNEA with the loads, then the contact solve of the phase (SSP 3×3,
/// DSP minimum norm, FLIGHT none), then the knee reactions including the contacts.
pub fn human_response(
    model: &HumanModel,
    data: &mut Data,
    state: [&[f64]; 3],
    phase: Phase,
    attach: &Attachment,
    layout: &ResponseLayout,
    loads: Option<&ExternalForces>,
) -> Result<Vec<f64>> {
    let g = model.gravity;
    let none = ExternalForces::zeros(model.body_count());
    let loads = loads.unwrap_or(&none);
    response_in_field(
        model,
        data,
        state,
        Motion::new(0.0, -g.x, -g.y),
        phase,
        attach,
        layout,
        loads,
    )
}

/// The no-robot response with the measured loads (the [`Contact::Measured`](super::Contact)
/// baseline): the inverse dynamics with `measured` as external forces (as OpenSim's
/// InverseDynamicsTool), the measured wrench on each foot (its subtree) about the
/// ankle, and the knee reactions with the measured loads (as OpenSim's JointReaction).
pub fn measured_response(
    model: &HumanModel,
    data: &mut Data,
    state: [&[f64]; 3],
    attach: &Attachment,
    layout: &ResponseLayout,
    measured: &ExternalForces,
) -> Vec<f64> {
    rnea(model, data, state[0], state[1], state[2], Some(measured));
    let mut y = vec![0.0; layout.len()];
    for (r, &c) in layout.actuated.iter().enumerate() {
        y[r] = data.tau[c];
    }
    for leg in [LEFT, RIGHT] {
        let foot = attach.feet[leg];
        let w = (0..model.body_count())
            .filter(|&b| model.supports(foot, b))
            .fold(Force::ZERO, |sum, b| sum + measured.per_body[b]);
        // About the ankle (the foot's origin) instead of the ground origin.
        let moment = w.n - data.pose[foot].pos.cross(w.f);
        let row = layout.contact(leg);
        y[row..row + 3].copy_from_slice(&[w.f.x, w.f.y, moment]);
        let f = joint_reaction_in_ground(data, attach.knee_joints[leg]);
        let row = layout.knee_force(leg);
        y[row..row + 2].copy_from_slice(&[f.x, f.y]);
    }
    y
}

#[allow(clippy::too_many_arguments)]
pub(crate) fn response_in_field(
    model: &HumanModel,
    data: &mut Data,
    state: [&[f64]; 3],
    a_ground: Motion,
    phase: Phase,
    attach: &Attachment,
    layout: &ResponseLayout,
    loads: &ExternalForces,
) -> Result<Vec<f64>> {
    rnea_in_field(model, data, state, a_ground, Some(loads));
    let b = data.tau.clone();
    let foot = |leg: usize| ContactPoint {
        body: attach.feet[leg],
        local: Vec2::ZERO,
    };
    let (tau, contacts): (Vec<f64>, Vec<(usize, ContactWrench)>) = match phase {
        Phase::SspL | Phase::SspR => {
            let leg = phase.stance().expect("single support");
            let sol = single_support_from(model, data, &b, foot(leg))?;
            (sol.tau, vec![(leg, sol.contacts[0])])
        }
        Phase::Dsp => {
            let sol = double_support_from(model, data, &b, [foot(LEFT), foot(RIGHT)])?;
            (sol.tau, vec![(LEFT, sol.contacts[0]), (RIGHT, sol.contacts[1])])
        }
        Phase::Flight => (b.clone(), vec![]),
    };
    let mut y = vec![0.0; layout.len()];
    for (r, &c) in layout.actuated.iter().enumerate() {
        y[r] = tau[c];
    }
    for &(leg, c) in &contacts {
        let row = layout.contact(leg);
        y[row..row + 3].copy_from_slice(&[c.force.x, c.force.y, c.moment]);
    }
    for leg in [LEFT, RIGHT] {
        let j = attach.knee_joints[leg];
        // The contact is one more external force on the bodies below the knee.
        let mut f = joint_reaction_in_ground(data, j);
        for &(foot_leg, c) in &contacts {
            if model.supports(j, attach.feet[foot_leg]) {
                f -= c.force;
            }
        }
        let row = layout.knee_force(leg);
        y[row] = f.x;
        y[row + 1] = f.y;
    }
    Ok(y)
}

/// The fast path: the human's full response to `loads` at a precomputed sample.
pub fn fast_response(ctx: &SampleContext, loads: &RobotLoads) -> Vec<f64> {
    let w = loads.wrenches(ctx);
    ctx.y0
        .iter()
        .enumerate()
        .map(|(r, y0)| y0 + (0..N_INPUT).map(|i| ctx.map[r * N_INPUT + i] * w[i]).sum::<f64>())
        .collect()
}

/// The fast path's knee torques `(left, right)` alone (N·m): the cost's inner product.
/// `at_defaults`: the loads act at the default O and E (no design offsets), so the
/// folded point map applies.
#[inline(always)]
pub fn fast_knee_torques(ctx: &SampleContext, loads: &RobotLoads, at_defaults: bool) -> [f64; 2] {
    if at_defaults {
        let f = [
            loads.seat.x,
            loads.seat.y,
            loads.feet[LEFT].x,
            loads.feet[LEFT].y,
            loads.feet[RIGHT].x,
            loads.feet[RIGHT].y,
        ];
        let dot = |row: &[f64; 6]| row.iter().zip(&f).map(|(m, w)| m * w).sum::<f64>();
        return [
            ctx.knee_tau0[LEFT] + dot(&ctx.knee_point_map[LEFT]),
            ctx.knee_tau0[RIGHT] + dot(&ctx.knee_point_map[RIGHT]),
        ];
    }
    let w = loads.wrenches(ctx);
    let dot = |row: &[f64; N_INPUT]| row.iter().zip(&w).map(|(m, w)| m * w).sum::<f64>();
    [
        ctx.knee_tau0[LEFT] + dot(&ctx.knee_map[LEFT]),
        ctx.knee_tau0[RIGHT] + dot(&ctx.knee_map[RIGHT]),
    ]
}

/// The slow path: the same response by a full RNEA and contact solve with the robot's
/// loads as point forces. With the [`Contact::Measured`](super::Contact) baseline, the
/// robot's part alone (the RNEA and contact solve of its loads from a motionless,
/// gravity-free state) is added to the measured `y₀`.
pub fn slow_response(
    model: &HumanModel,
    data: &mut Data,
    states: &States<'_>,
    pre: &Precompute,
    ctx: &SampleContext,
    loads: &RobotLoads,
) -> Result<Vec<f64>> {
    let ext = loads.as_external_forces(model, &pre.attach);
    let state = states.sample(ctx.index, model.dof());
    if pre.settings.contact == Contact::Measured {
        let zeros = vec![0.0; model.dof()];
        let robot = response_in_field(
            model,
            data,
            [state[0], &zeros, &zeros],
            Motion::ZERO,
            ctx.phase,
            &pre.attach,
            &pre.layout,
            &ext,
        )?;
        return Ok(ctx.y0.iter().zip(robot).map(|(y0, y)| y0 + y).collect());
    }
    human_response(
        model,
        data,
        state,
        ctx.phase,
        &pre.attach,
        &pre.layout,
        Some(&ext),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::augmented::device::{device_sample, DeviceSample};
    use crate::augmented::AugmentedSettings;
    use crate::error::Error;
    use crate::human::batch::inverse_dynamics;
    use crate::robot::{Design, DeviceSettings, LegGeometry};
    use crate::test_models::{assert_fast_equals_slow, quarters, spread_design, Trial};

    fn settings(contact: Contact) -> AugmentedSettings {
        AugmentedSettings {
            contact,
            ..AugmentedSettings::default()
        }
    }

    #[test]
    fn fast_path_equals_slow_path_on_random_designs() {
        fast_equals_slow(Contact::Dynamics);
    }

    #[test]
    fn fast_path_equals_slow_path_with_the_measured_baseline() {
        fast_equals_slow(Contact::Measured);
    }

    fn fast_equals_slow(contact: Contact) {
        let trial = Trial::synthetic(quarters(40));
        let (model, states) = (&trial.model, trial.states());
        let pre = trial.precompute(settings(contact));
        let mut data = Data::new(model);
        let designs = (0..30).map(|i| spread_design(i, true));
        let checked = assert_fast_equals_slow(&pre, designs, |ctx, loads| {
            slow_response(model, &mut data, &states, &pre, ctx, loads).unwrap()
        });
        assert!(checked > 500, "only {checked} reachable samples checked");
    }

    #[test]
    fn no_support_and_massless_links_change_nothing() {
        let settings = AugmentedSettings {
            device: DeviceSettings {
                m1: 0.0,
                m2: 0.0,
                ..DeviceSettings::default()
            },
            support_fraction: 0.0,
            ..AugmentedSettings::default()
        };
        let pre = Trial::synthetic(quarters(40)).precompute(settings);
        let design = Design::intuitive();
        let geom = LegGeometry::new(&design, &settings.device);
        for ctx in &pre.samples {
            if let DeviceSample::Reached { loads, .. } =
                device_sample(ctx, &geom, &design, &pre.attach, pre.gravity, 0.0)
            {
                let y = fast_response(ctx, &loads);
                for (a, b) in y.iter().zip(&ctx.y0) {
                    assert!(
                        (a - b).abs() < 1e-9 * (1.0 + b.abs()),
                        "sample {}: {a} vs {b}",
                        ctx.index
                    );
                }
            }
        }
    }

    #[test]
    fn the_measured_baseline_is_the_inverse_dynamics_with_the_measured_loads() {
        // A massless device carrying nothing (p = 0) leaves the user with the measured
        // loads alone: the knee torques and reactions are what `robowalk id` (the batch
        // RNEA with the measured loads) and OpenSim's JointReaction give.
        let trial = Trial::synthetic(quarters(40));
        let (model, states) = (&trial.model, trial.states());
        let mut s = settings(Contact::Measured);
        s.device.m1 = 0.0;
        s.device.m2 = 0.0;
        s.support_fraction = 0.0;
        let pre = trial.precompute(s);
        let measured = trial.measured_loads();
        let (tau, reactions) = inverse_dynamics(model, &states, Some(&measured), true);
        let reactions = reactions.unwrap();
        let (dof, nb) = (model.dof(), model.body_count());
        let design = Design::intuitive();
        let geom = LegGeometry::new(&design, &s.device);
        let mut residuals = 0.0f64;
        for ctx in &pre.samples {
            let k = ctx.index;
            let tau_k = &tau[k * dof..(k + 1) * dof];
            residuals = residuals.max(tau_k[0].abs() + tau_k[1].abs() + tau_k[2].abs());
            let scale = tau_k.iter().fold(1.0f64, |m, v| m.max(v.abs()));
            for (r, &c) in pre.layout.actuated.iter().enumerate() {
                assert!(
                    (ctx.y0[r] - tau_k[c]).abs() <= 1e-12 * scale,
                    "sample {k}, coordinate {c}"
                );
            }
            for leg in [LEFT, RIGHT] {
                let j = pre.attach.knee_joints[leg];
                let row = pre.layout.knee_force(leg);
                let expect = &reactions[(k * nb + j) * 2..(k * nb + j) * 2 + 2];
                assert!(
                    (ctx.y0[row] - expect[0]).abs() + (ctx.y0[row + 1] - expect[1]).abs() <= 1e-12 * scale
                );
                let w = measured[k].per_body[pre.attach.feet[leg]];
                let row = pre.layout.contact(leg);
                assert_eq!(&ctx.y0[row..row + 2], &[w.f.x, w.f.y], "sample {k}");
                // The moment about the ankle, as the dynamics baseline's contact wrench.
                let about_ankle = w.n - ctx.feet[leg].pose.pos.cross(w.f);
                assert!((ctx.y0[row + 2] - about_ankle).abs() <= 1e-12 * scale);
            }
            let DeviceSample::Reached { loads, .. } =
                device_sample(ctx, &geom, &design, &pre.attach, pre.gravity, 0.0)
            else {
                panic!("the intuitive design reaches sample {k}");
            };
            let knees = fast_knee_torques(ctx, &loads, true);
            for leg in [LEFT, RIGHT] {
                let c = pre.attach.knees[leg];
                assert!(
                    (knees[leg] - tau_k[c]).abs() <= 1e-9 * scale,
                    "sample {k}: {} vs {}",
                    knees[leg],
                    tau_k[c]
                );
            }
        }
        // The synthetic GRF is not in balance with the motion: the test has residuals.
        assert!(residuals > 10.0, "residuals {residuals}");
    }

    #[test]
    fn the_measured_baseline_needs_measured_loads() {
        let trial = Trial::synthetic(quarters(8));
        let pre = |s, loads: Option<&[ExternalForces]>| {
            Precompute::with_measured_loads(
                &trial.model,
                &trial.states(),
                &trial.phase,
                trial.attach.clone(),
                s,
                loads,
            )
        };
        assert!(matches!(
            pre(settings(Contact::Measured), None),
            Err(Error::Config(_))
        ));
        assert_eq!("measured".parse::<Contact>(), Ok(Contact::Measured));
        assert_eq!("dynamics".parse::<Contact>(), Ok(Contact::Dynamics));
        assert!(matches!("grf".parse::<Contact>(), Err(Error::Config(_))));
        let loads = trial.measured_loads();
        assert!(matches!(
            pre(settings(Contact::Measured), Some(&loads[1..])),
            Err(Error::Gait(_))
        ));
        // The dynamics baseline ignores them.
        let a = pre(settings(Contact::Dynamics), Some(&loads)).unwrap();
        let b = pre(settings(Contact::Dynamics), None).unwrap();
        assert_eq!(a.samples, b.samples);
    }
}
