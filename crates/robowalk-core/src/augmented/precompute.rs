//! The per-sample, design-free part of the augmented model (docs/model.md §8): the
//! kinematics of the pelvis, feet, O and E, the response without the robot `y₀` and
//! the map `M` from the robot's loads to the response.

use super::phase::{Phase, LEFT, N_INPUT, RIGHT};
use super::response::{human_response, measured_response, response_in_field};
use crate::error::{Error, Result};
use crate::human::batch::States;
use crate::human::kinematics::{body_kinematics, update_kinematics};
use crate::human::{BodyKinematics, Data, ExternalForces, HumanModel, PointKinematics};
use crate::robot::{Chord, Design, DeviceSettings};
use crate::spatial::{Force, Motion, Vec2};

/// Where the device attaches to the user.
#[derive(Clone, Debug, PartialEq)]
pub struct Attachment {
    /// The pelvis body (carries the seat and O).
    pub pelvis: usize,
    /// The foot bodies `(left, right)` (carry E; their origins are the ankle centres).
    pub feet: [usize; 2],
    /// The knee coordinates `(left, right)`.
    pub knees: [usize; 2],
    /// The knee joints `(left, right)` (whose reaction is the bone-on-bone force).
    pub knee_joints: [usize; 2],
    /// O in the pelvis frame (m).
    pub o_local: Vec2,
    /// E in each foot frame `(left, right)` (m).
    pub e_local: [Vec2; 2],
}

/// Where the no-robot baseline `y₀` gets the user's ground contact from.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Contact {
    /// Solved from the dynamics (docs/model.md §3.5): the stance foot (both feet in
    /// DSP, minimum norm) carries what the motion needs, so the pelvis residuals land
    /// in the stance contact and vanish.
    #[default]
    Dynamics,
    /// The measured ground reaction forces: `y₀` is the inverse dynamics with the
    /// measured loads, as OpenSim's InverseDynamicsTool and JointReaction compute it
    /// (and `robowalk id`): the pelvis residuals stay where the data put them, and the
    /// contact rows are the measured loads on each foot. The device's effect is still
    /// added through the same map `M` (its loads redistributed by the contact solve),
    /// so `y = y₀ᵐ + M w`. Needs [`Precompute::with_measured_loads`].
    Measured,
}

impl std::str::FromStr for Contact {
    type Err = Error;

    /// `"dynamics"` or `"measured"` (the names the bindings and the CLI use).
    fn from_str(name: &str) -> Result<Contact> {
        match name {
            "dynamics" => Ok(Contact::Dynamics),
            "measured" => Ok(Contact::Measured),
            other => Err(Error::Config(format!(
                "contact '{other}': expected 'dynamics' or 'measured'"
            ))),
        }
    }
}

/// Settings of the augmented analysis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AugmentedSettings {
    /// The device's fixed parameters.
    pub device: DeviceSettings,
    /// Fraction of the user's weight the seat carries in single support (paper: 0.33).
    pub support_fraction: f64,
    /// The no-robot baseline's ground contact (default: [`Contact::Dynamics`]).
    pub contact: Contact,
}

impl Default for AugmentedSettings {
    fn default() -> Self {
        AugmentedSettings {
            device: DeviceSettings::default(),
            support_fraction: 0.33,
            contact: Contact::Dynamics,
        }
    }
}

/// Layout of a human-response vector `y`.
#[derive(Clone, Debug, PartialEq)]
pub struct ResponseLayout {
    /// The actuated coordinates, in coordinate order (`τ` rows `0..n_act`).
    pub actuated: Vec<usize>,
}

impl ResponseLayout {
    /// Length of `y`: actuated torques, contact wrench `(fx, fy, mz)` at each ankle
    /// (left, right; zero when not in contact), knee reaction force (left, right; ground).
    pub fn len(&self) -> usize {
        self.actuated.len() + 6 + 4
    }

    /// Never empty (the contact and knee rows are always there).
    pub fn is_empty(&self) -> bool {
        false
    }

    /// Row of the contact wrench of foot `leg` (3 rows).
    pub fn contact(&self, leg: usize) -> usize {
        self.actuated.len() + 3 * leg
    }

    /// Row of the knee reaction force of leg `leg` (2 rows).
    pub fn knee_force(&self, leg: usize) -> usize {
        self.actuated.len() + 6 + 2 * leg
    }

    /// Row of the torque of coordinate `c`, if actuated.
    pub fn torque(&self, c: usize) -> Option<usize> {
        self.actuated.iter().position(|&a| a == c)
    }
}

/// Everything about one sample that does not depend on the design.
#[derive(Clone, Debug, PartialEq)]
pub struct SampleContext {
    /// Index of the sample in the trial.
    pub index: usize,
    /// Its gait phase.
    pub phase: Phase,
    /// The pelvis pose and motion.
    pub pelvis: BodyKinematics,
    /// The feet (left, right).
    pub feet: [BodyKinematics; 2],
    /// O and E at their default places.
    pub o: PointKinematics,
    /// E per foot (left, right).
    pub e: [PointKinematics; 2],
    /// `|E − O|` per leg at the defaults (m).
    pub reach: [f64; 2],
    /// E relative to O per leg at the defaults (the robot IK's design-free input).
    pub chords: [Chord; 2],
    /// Knee torques without the robot and their rows of `M` (left, right): the cost's
    /// compact copy.
    pub knee_tau0: [f64; 2],
    /// The knee rows of `M` (left, right).
    pub knee_map: [[f64; N_INPUT]; 2],
    /// The same knee rows for point forces at the default O and E, folded: inputs
    /// `(S_x, S_y, F_L,x, F_L,y, F_R,x, F_R,y)`.
    pub knee_point_map: [[f64; 6]; 2],
    /// The whole response without the robot, and `M` row-major (`len × N_INPUT`).
    pub y0: Vec<f64>,
    /// `M`, row-major (`len × N_INPUT`).
    pub map: Vec<f64>,
}

impl SampleContext {
    /// O and E (left, right) of a design, moved by its offsets (§12).
    #[inline]
    pub fn attachment_points(
        &self,
        design: &Design,
        attach: &Attachment,
    ) -> (PointKinematics, [PointKinematics; 2]) {
        if !design.has_offsets() {
            return (self.o, self.e);
        }
        let o = self.pelvis.point(attach.o_local + design.o_offset);
        let shift = Vec2::new(design.e_offset, 0.0);
        let e = [
            self.feet[LEFT].point(attach.e_local[LEFT] + shift),
            self.feet[RIGHT].point(attach.e_local[RIGHT] + shift),
        ];
        (o, e)
    }
}

/// The per-sample, design-free part of the augmented model over a whole trial.
#[derive(Clone, Debug)]
pub struct Precompute {
    /// One context per sample of the trial.
    pub samples: Vec<SampleContext>,
    /// Where the device attaches.
    pub attach: Attachment,
    /// The settings it was built with.
    pub settings: AugmentedSettings,
    /// The rows of a response `y`.
    pub layout: ResponseLayout,
    /// Gravity (m/s², ground).
    pub gravity: Vec2,
    /// The user's weight (N).
    pub weight: f64,
    /// Whether the user is a 3D model ([`super::tree_user`]): the planar frames are then
    /// the anchors O and E, and designs that move them are refused.
    pub tree_user: bool,
}

impl Precompute {
    /// Precomputes every sample of `states` with phases `phase` (no measured loads: the
    /// settings' contact must be [`Contact::Dynamics`]).
    pub fn new(
        model: &HumanModel,
        states: &States<'_>,
        phase: &[Phase],
        attach: Attachment,
        settings: AugmentedSettings,
    ) -> Result<Precompute> {
        Precompute::with_measured_loads(model, states, phase, attach, settings, None)
    }

    /// [`Precompute::new`] with the measured external loads of every sample (one
    /// [`ExternalForces`] per sample, as `human::batch::loads_from_rows` reads them),
    /// which [`Contact::Measured`] needs for its baseline; [`Contact::Dynamics`]
    /// ignores them.
    pub fn with_measured_loads(
        model: &HumanModel,
        states: &States<'_>,
        phase: &[Phase],
        attach: Attachment,
        settings: AugmentedSettings,
        measured: Option<&[ExternalForces]>,
    ) -> Result<Precompute> {
        validate(model, states, phase, &attach, &settings)?;
        let measured = match settings.contact {
            Contact::Dynamics => None,
            Contact::Measured => Some(validate_measured(model, states, measured)?),
        };
        let base = model.base.expect("validated").as_array();
        let layout = ResponseLayout {
            actuated: (0..model.dof()).filter(|c| !base.contains(c)).collect(),
        };
        let trial = Trial {
            model,
            states,
            attach: &attach,
            layout: &layout,
            measured,
        };
        let mut data = Data::new(model);
        let samples = (0..states.n)
            .map(|k| sample_context(&trial, &mut data, k, phase[k]))
            .collect::<Result<Vec<_>>>()?;
        Ok(Precompute {
            samples,
            attach,
            settings,
            layout,
            gravity: model.gravity,
            weight: model.weight(),
            tree_user: false,
        })
    }

    /// Refuses designs that move O or E (`offsets`) on a 3D user: the offsets are
    /// defined in the planar model's body frames (docs/model.md §12, §16.10).
    pub fn check_offsets(&self, offsets: bool) -> Result<()> {
        if offsets && self.tree_user {
            return Err(Error::Config(
                "the attachment offsets (o_dx, o_dy, e_dx) are design variables of the planar \
                 model only; a 3D user takes the four-variable design (L, r, R, θopt)"
                    .into(),
            ));
        }
        Ok(())
    }

    /// The seat's vertical support target in single support, `p W` (N).
    #[inline]
    pub fn support_target(&self) -> f64 {
        self.settings.support_fraction * self.weight
    }
}

fn validate(
    model: &HumanModel,
    states: &States<'_>,
    phase: &[Phase],
    attach: &Attachment,
    settings: &AugmentedSettings,
) -> Result<()> {
    if model.base.is_none() {
        return Err(Error::Model(format!(
            "model '{}' has no planar floating base",
            model.name
        )));
    }
    if phase.len() != states.n {
        return Err(Error::Gait(format!(
            "{} phase labels for {} samples",
            phase.len(),
            states.n
        )));
    }
    let nb = model.body_count();
    if attach.pelvis >= nb
        || attach.feet.iter().any(|&f| f >= nb)
        || attach.knee_joints.iter().any(|&j| j >= nb)
    {
        return Err(Error::Config("attachment body index out of range".into()));
    }
    if attach.knees.iter().any(|&c| c >= model.dof()) {
        return Err(Error::Config("knee coordinate index out of range".into()));
    }
    let points = [attach.o_local, attach.e_local[0], attach.e_local[1]];
    if points.iter().any(|p| !p.is_finite()) {
        return Err(Error::Config(format!(
            "attachment points must be finite, got {points:?}"
        )));
    }
    validate_settings(settings)
}

/// The support fraction in [0, 1] and the device's parameters (every user's check).
pub(crate) fn validate_settings(settings: &AugmentedSettings) -> Result<()> {
    let p = settings.support_fraction;
    if !(p.is_finite() && (0.0..=1.0).contains(&p)) {
        return Err(Error::Config(format!(
            "support fraction p = {p} must lie in [0, 1]"
        )));
    }
    settings.device.validate()
}

/// The measured loads of [`Contact::Measured`]: one finite set per sample, one force
/// per body.
fn validate_measured<'a>(
    model: &HumanModel,
    states: &States<'_>,
    measured: Option<&'a [ExternalForces]>,
) -> Result<&'a [ExternalForces]> {
    let loads = measured.ok_or_else(|| {
        Error::Config("the measured-contact baseline needs the measured loads (a GRF)".into())
    })?;
    if loads.len() != states.n {
        return Err(Error::Gait(format!(
            "measured loads for {} samples, the gait has {}",
            loads.len(),
            states.n
        )));
    }
    let nb = model.body_count();
    for (k, l) in loads.iter().enumerate() {
        if l.per_body.len() != nb {
            return Err(Error::Gait(format!(
                "measured loads of sample {k} have {} bodies, the model has {nb}",
                l.per_body.len()
            )));
        }
        if l.per_body.iter().any(|f| !f.is_finite()) {
            return Err(Error::Gait(format!(
                "measured loads of sample {k} are not finite"
            )));
        }
    }
    Ok(loads)
}

/// What every sample's precompute reads.
struct Trial<'a> {
    model: &'a HumanModel,
    states: &'a States<'a>,
    attach: &'a Attachment,
    layout: &'a ResponseLayout,
    /// The measured loads per sample for [`Contact::Measured`].
    measured: Option<&'a [ExternalForces]>,
}

fn sample_context(trial: &Trial<'_>, data: &mut Data, k: usize, phase: Phase) -> Result<SampleContext> {
    let Trial {
        model,
        states,
        attach,
        layout,
        measured,
    } = *trial;
    let state = states.sample(k, model.dof());
    update_kinematics(model, data, state[0], state[1], state[2]);
    let pelvis = body_kinematics(data, attach.pelvis);
    let feet = [
        body_kinematics(data, attach.feet[LEFT]),
        body_kinematics(data, attach.feet[RIGHT]),
    ];
    let o = pelvis.point(attach.o_local);
    let e = [
        feet[LEFT].point(attach.e_local[LEFT]),
        feet[RIGHT].point(attach.e_local[RIGHT]),
    ];
    let y0 = match measured {
        None => human_response(model, data, state, phase, attach, layout, None)
            .map_err(|err| Error::Gait(format!("sample {k}: {err}")))?,
        Some(loads) => measured_response(model, data, state, attach, layout, &loads[k]),
    };
    let map = response_map(
        model,
        data,
        state[0],
        phase,
        attach,
        layout,
        &[pelvis, feet[LEFT], feet[RIGHT]],
    )?;
    let knee_rows = attach
        .knees
        .map(|c| layout.torque(c).expect("knees are actuated"));
    let row = |r: usize| -> [f64; N_INPUT] {
        map[r * N_INPUT..(r + 1) * N_INPUT]
            .try_into()
            .expect("N_INPUT wide")
    };
    Ok(SampleContext {
        index: k,
        phase,
        pelvis,
        feet,
        o,
        e,
        reach: [(e[LEFT].pos - o.pos).norm(), (e[RIGHT].pos - o.pos).norm()],
        chords: [Chord::new(&o, &e[LEFT]), Chord::new(&o, &e[RIGHT])],
        knee_tau0: knee_rows.map(|r| y0[r]),
        knee_map: knee_rows.map(row),
        knee_point_map: knee_rows.map(|r| {
            fold_points(
                &row(r),
                [
                    o.pos - pelvis.pose.pos,
                    e[LEFT].pos - feet[LEFT].pose.pos,
                    e[RIGHT].pos - feet[RIGHT].pose.pos,
                ],
            )
        }),
        y0,
        map,
    })
}

/// A row of `M` for point forces at fixed offsets `r` from the three body origins: the
/// moment input `r × F = r.x F.y − r.y F.x` folded into the force columns.
fn fold_points(row: &[f64; N_INPUT], r: [Vec2; 3]) -> [f64; 6] {
    let mut out = [0.0; 6];
    for (b, rb) in r.iter().enumerate() {
        let (m, fx, fy) = (row[3 * b], row[3 * b + 1], row[3 * b + 2]);
        out[2 * b] = fx - rb.y * m;
        out[2 * b + 1] = fy + rb.x * m;
    }
    out
}

/// The linear map `M` (row-major, `len × N_INPUT`): the response to a unit wrench about
/// each body origin, from a motionless, gravity-free state (the part linear in loads).
fn response_map(
    model: &HumanModel,
    data: &mut Data,
    q: &[f64],
    phase: Phase,
    attach: &Attachment,
    layout: &ResponseLayout,
    bodies: &[BodyKinematics; 3],
) -> Result<Vec<f64>> {
    let zeros = vec![0.0; model.dof()];
    let body_index = [attach.pelvis, attach.feet[LEFT], attach.feet[RIGHT]];
    let mut map = vec![0.0; layout.len() * N_INPUT];
    let mut loads = ExternalForces::zeros(model.body_count());
    for input in 0..N_INPUT {
        let (which, component) = (input / 3, input % 3);
        let origin = bodies[which].pose.pos;
        let mut w = [0.0; 3];
        w[component] = 1.0;
        loads.clear();
        // A wrench (n about the body origin, F) is the ground-origin force (n + o × F, F).
        loads.per_body[body_index[which]] =
            Force::new(w[0] + origin.cross(Vec2::new(w[1], w[2])), w[1], w[2]);
        let column = response_in_field(
            model,
            data,
            [q, &zeros, &zeros],
            Motion::ZERO,
            phase,
            attach,
            layout,
            &loads,
        )?;
        for (r, v) in column.iter().enumerate() {
            map[r * N_INPUT + input] = *v;
        }
    }
    Ok(map)
}
