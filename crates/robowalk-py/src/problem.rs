//! `_core.Problem`: the augmented human–robot model of one gait (the per-sample
//! precompute), and what runs on it: analysis, cost evaluation, optimization.

use numpy::{PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use robowalk_core::analysis::{analyze, Analysis, LegSeries, SlowPath};
use robowalk_core::augmented::{
    Attachment, AugmentedSettings, Phase, Precompute, ResponseLayout, TreeAttachment, TreeUser, LEFT, RIGHT,
};
use robowalk_core::cost::{CostSpec, Evaluation, Objective};
use robowalk_core::cost_batch::evaluate_all;
use robowalk_core::human::batch::States;
use robowalk_core::population::{self, Aggregate, Subject};
use robowalk_core::pso::{Bounds, Progress, PsoSettings, StopReason, Topology};
use robowalk_core::robot::{Design, LegGeometry};
use robowalk_core::spatial::Vec2;
use robowalk_core::spatial3::Vec3;
use robowalk_core::strategy::{self, window_samples, Strategy, StrategyResult};
use robowalk_core::Error;

use crate::convert::{
    array, config_error, dict_struct, expect_shape, flat, read_dict, run_detached, set, to_py_err,
};
use crate::model::{loads_of, states, Model};
use crate::tree::Tree;

/// The augmented model of one gait: everything per sample that no design changes.
#[pyclass(module = "robowalk._core", frozen)]
pub struct Problem {
    pre: Precompute,
    user: User,
    q: Vec<f64>,
    qd: Vec<f64>,
    qdd: Vec<f64>,
}

type Pair<T> = (T, T);

/// The user the problem was built on: the planar model, or a 3D one (docs/model.md §16.10).
enum User {
    Planar(Py<Model>),
    Tree(Box<TreeUser>),
}

dict_struct! {
    /// Where the device attaches to a 3D user (`Problem.for_tree(attachment=...)`): body,
    /// coordinate and joint indices of the tree, points in the body frames.
    struct TreeAttachmentDict ("attachment field", Error::Config) {
        pelvis: usize,
        feet: Pair<usize>,
        contacts: Pair<usize>,
        knees: Pair<usize>,
        knee_joints: Pair<usize>,
        o_local: [f64; 3],
        e_local: Pair<[f64; 3]>,
    }
}

impl From<TreeAttachmentDict> for TreeAttachment {
    fn from(d: TreeAttachmentDict) -> TreeAttachment {
        TreeAttachment {
            pelvis: d.pelvis,
            feet: d.feet.into(),
            contacts: d.contacts.into(),
            knees: d.knees.into(),
            knee_joints: d.knee_joints.into(),
            o_local: Vec3::from(d.o_local),
            e_local: [Vec3::from(d.e_local.0), Vec3::from(d.e_local.1)],
        }
    }
}

dict_struct! {
    /// Where the device attaches (`Problem(attachment=...)`): body and coordinate indices.
    struct AttachmentDict ("attachment field", Error::Config) {
        pelvis: usize,
        feet: Pair<usize>,
        knees: Pair<usize>,
        knee_joints: Pair<usize>,
        o_local: Pair<f64>,
        e_local: Pair<Pair<f64>>,
    }
}

impl From<AttachmentDict> for Attachment {
    fn from(d: AttachmentDict) -> Attachment {
        let v = |p: Pair<f64>| Vec2::new(p.0, p.1);
        Attachment {
            pelvis: d.pelvis,
            feet: d.feet.into(),
            knees: d.knees.into(),
            knee_joints: d.knee_joints.into(),
            o_local: v(d.o_local),
            e_local: [v(d.e_local.0), v(d.e_local.1)],
        }
    }
}

dict_struct! {
    /// The device and support settings (`Problem(settings=...)`); θR in rad.
    struct DeviceDict ("device setting", Error::Config) {
        theta_r: Option<f64>,
        m1: Option<f64>,
        m2: Option<f64>,
        p: Option<f64>,
        contact: Option<String>,
    }
}

impl DeviceDict {
    fn settings(self) -> PyResult<AugmentedSettings> {
        let DeviceDict {
            theta_r,
            m1,
            m2,
            p,
            contact,
        } = self;
        let mut s = AugmentedSettings::default();
        set(&mut s.device.theta_r, theta_r);
        set(&mut s.device.m1, m1);
        set(&mut s.device.m2, m2);
        set(&mut s.support_fraction, p);
        if let Some(name) = contact {
            s.contact = name.parse().map_err(to_py_err)?;
        }
        Ok(s)
    }
}

dict_struct! {
    /// Overrides of the cost weights.
    struct WeightsDict ("weight", Error::Config) {
        fx: Option<f64>,
        tm_stance: Option<f64>,
        knee: Option<f64>,
        tm_left: Option<f64>,
        tm_right: Option<f64>,
    }
}

dict_struct! {
    /// Overrides of the constraints of docs/model.md §9 (angles in rad).
    struct ConstraintsDict ("constraint", Error::Config) {
        reach: Option<bool>,
        reach_scale: Option<f64>,
        ll1: Option<bool>,
        ll1_min: Option<f64>,
        ll1_scale: Option<f64>,
        theta2: Option<bool>,
        theta2_min: Option<f64>,
        theta2_scale: Option<f64>,
        seat: Option<bool>,
        tm_min: Option<f64>,
        tm_scale: Option<f64>,
    }
}

dict_struct! {
    /// A cost spec: `{"objective", "weights": {...}, "constraints": {...}}`.
    struct CostDict ("cost setting", Error::Config) {
        objective: Option<String>,
        weights: Option<WeightsDict>,
        constraints: Option<ConstraintsDict>,
    }
}

impl CostDict {
    fn spec(self) -> PyResult<CostSpec> {
        let CostDict {
            objective,
            weights,
            constraints,
        } = self;
        let objective = match objective.as_deref() {
            None | Some("hmil" | "J3") => Objective::HumanInTheLoop,
            Some("force_torque" | "J1" | "J2") => Objective::ForceAndTorque,
            Some(other) => {
                return Err(config_error(format!(
                    "objective '{other}': expected 'hmil' (J3) or 'force_torque' (J1/J2)"
                )))
            }
        };
        let mut spec = CostSpec::new(objective);
        if let Some(WeightsDict {
            fx,
            tm_stance,
            knee,
            tm_left,
            tm_right,
        }) = weights
        {
            let w = &mut spec.weights;
            set(&mut w.fx, fx);
            set(&mut w.tm_stance, tm_stance);
            set(&mut w.knee, knee);
            set(&mut w.tm_left, tm_left);
            set(&mut w.tm_right, tm_right);
        }
        if let Some(ConstraintsDict {
            reach,
            reach_scale,
            ll1,
            ll1_min,
            ll1_scale,
            theta2,
            theta2_min,
            theta2_scale,
            seat,
            tm_min,
            tm_scale,
        }) = constraints
        {
            let c = &mut spec.constraints;
            set(&mut c.reach, reach);
            set(&mut c.reach_scale, reach_scale);
            set(&mut c.ll1, ll1);
            set(&mut c.ll1_min, ll1_min);
            set(&mut c.ll1_scale, ll1_scale);
            set(&mut c.theta2, theta2);
            set(&mut c.theta2_min, theta2_min);
            set(&mut c.theta2_scale, theta2_scale);
            set(&mut c.seat, seat);
            set(&mut c.tm_min, tm_min);
            set(&mut c.tm_scale, tm_scale);
        }
        spec.validate().map_err(to_py_err)?;
        Ok(spec)
    }
}

dict_struct! {
    /// PSO settings (docs/model.md §10).
    struct PsoDict ("PSO setting", Error::Config) {
        particles: Option<usize>,
        iterations: Option<usize>,
        inertia: Option<f64>,
        cognitive: Option<f64>,
        social: Option<f64>,
        velocity_clamp: Option<f64>,
        initial_velocity: Option<f64>,
        seed: Option<u64>,
        stall_iterations: Option<usize>,
        stall_tolerance: Option<f64>,
        time_budget: Option<f64>,
        swarms: Option<usize>,
        topology: Option<String>,
        polish: Option<usize>,
        basin_radius: Option<f64>,
        merge_after: Option<usize>,
    }
}

impl PsoDict {
    fn settings(self) -> PyResult<PsoSettings> {
        let PsoDict {
            particles,
            iterations,
            inertia,
            cognitive,
            social,
            velocity_clamp,
            initial_velocity,
            seed,
            stall_iterations,
            stall_tolerance,
            time_budget,
            swarms,
            topology,
            polish,
            basin_radius,
            merge_after,
        } = self;
        let mut s = PsoSettings::default();
        set(&mut s.swarms, swarms);
        set(&mut s.polish, polish);
        set(&mut s.basin_radius, basin_radius);
        set(&mut s.merge_after, merge_after.map(Some));
        match topology.as_deref() {
            None => {}
            Some("global") => s.topology = Topology::Global,
            Some("ring") => s.topology = Topology::Ring,
            Some(other) => {
                return Err(config_error(format!(
                    "topology '{other}': expected 'global' or 'ring'"
                )))
            }
        }
        set(&mut s.particles, particles);
        set(&mut s.iterations, iterations);
        set(&mut s.inertia, inertia);
        set(&mut s.cognitive, cognitive);
        set(&mut s.social, social);
        set(&mut s.velocity_clamp, velocity_clamp);
        set(&mut s.initial_velocity, initial_velocity);
        set(&mut s.seed, seed);
        set(&mut s.stall_iterations, stall_iterations.map(Some));
        set(&mut s.stall_tolerance, stall_tolerance);
        set(&mut s.time_budget, time_budget.map(Some));
        s.validate().map_err(to_py_err)?;
        Ok(s)
    }
}

fn cost_spec(d: Option<&Bound<'_, PyAny>>) -> PyResult<CostSpec> {
    match read_dict::<CostDict>(d)? {
        Some(c) => c.spec(),
        None => Ok(CostSpec::new(Objective::HumanInTheLoop)),
    }
}

fn parse_strategy(name: &str, iterations_per_sample: usize) -> PyResult<Strategy> {
    match name {
        "hmil" => Ok(Strategy::Hmil),
        "whole-gait" => Ok(Strategy::WholeGait),
        "per-sample" => Ok(Strategy::PerSample {
            iterations_per_sample,
        }),
        other => Err(config_error(format!(
            "strategy '{other}': expected 'hmil', 'whole-gait' or 'per-sample'"
        ))),
    }
}

/// A checked design from a 4- or 7-entry vector (θopt in rad).
pub fn design_of(x: &[f64]) -> PyResult<Design> {
    let d = Design::from_vector(x).map_err(to_py_err)?;
    d.validate().map_err(to_py_err)?;
    Ok(d)
}

// -- results ----------------------------------------------------------------------------

/// A field of an [`Evaluation`]: its name, its value, whether it is a count.
type EvaluationField = (&'static str, fn(&Evaluation) -> f64, bool);

/// The fields of an evaluation, in order: the one definition of every evaluation the
/// bindings return (a dict of scalars for one, a dict of `(m,)` columns for many).
const EVALUATION_FIELDS: [EvaluationField; 9] = [
    ("cost", |e| e.cost, false),
    ("violation", |e| e.violation, false),
    ("fx2", |e| e.terms.fx2, false),
    ("tm_stance2", |e| e.terms.tm_stance2, false),
    ("knee2", |e| e.terms.knee2, false),
    ("tm_left2", |e| e.terms.tm_left2, false),
    ("tm_right2", |e| e.terms.tm_right2, false),
    ("samples", |e| e.terms.samples as f64, true),
    ("stance_samples", |e| e.terms.stance_samples as f64, true),
];

/// The keys of every settings dict `Problem` reads (`_core.SETTINGS_KEYS`), by dict.
pub fn settings_keys() -> Vec<(&'static str, &'static [&'static str])> {
    vec![
        ("attachment", AttachmentDict::KEYS),
        ("device", DeviceDict::KEYS),
        ("cost", CostDict::KEYS),
        ("weights", WeightsDict::KEYS),
        ("constraints", ConstraintsDict::KEYS),
        ("pso", PsoDict::KEYS),
    ]
}

/// The names of [`EVALUATION_FIELDS`] (`_core.EVALUATION_FIELDS`).
pub fn evaluation_field_names() -> Vec<&'static str> {
    EVALUATION_FIELDS.iter().map(|f| f.0).collect()
}

/// One evaluation as `{name: value}` (counts as ints).
fn evaluation_dict<'py>(py: Python<'py>, e: &Evaluation) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (name, value, count) in EVALUATION_FIELDS {
        if count {
            d.set_item(name, value(e) as u64)?;
        } else {
            d.set_item(name, value(e))?;
        }
    }
    Ok(d)
}

/// Many evaluations as `{name: (m,) array}` (counts as int64).
fn evaluation_columns<'py, 'e>(
    py: Python<'py>,
    evals: impl Iterator<Item = &'e Evaluation> + Clone,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (name, value, count) in EVALUATION_FIELDS {
        let column: Vec<f64> = evals.clone().map(value).collect();
        let m = column.len();
        if count {
            let ints = column.into_iter().map(|v| v as i64).collect();
            d.set_item(name, array(py, ints, &[m])?)?;
        } else {
            d.set_item(name, array(py, column, &[m])?)?;
        }
    }
    Ok(d)
}

fn leg_dict<'py>(py: Python<'py>, s: &LegSeries) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let n = s.tm.len();
    for (k, v) in [
        ("theta1", &s.theta1),
        ("theta2", &s.theta2),
        ("theta2_rate", &s.theta2_rate),
        ("theta2_accel", &s.theta2_accel),
        ("tm", &s.tm),
        ("f1", &s.f1),
        ("f2", &s.f2),
    ] {
        d.set_item(k, array(py, v.clone(), &[n])?)?;
    }
    for (k, v) in [
        ("knee_force", &s.knee_force),
        ("ankle_force", &s.ankle_force),
        ("seat_force", &s.seat_force),
    ] {
        d.set_item(k, array(py, v.iter().flatten().copied().collect(), &[n, 2])?)?;
    }
    Ok(d)
}

fn analysis_dict<'py>(py: Python<'py>, a: Analysis, geometry: &LegGeometry) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let n = a.samples.len();
    d.set_item("samples", a.samples.clone())?;
    d.set_item("reachable", a.reachable.clone())?;
    d.set_item("left", leg_dict(py, &a.legs[0])?)?;
    d.set_item("right", leg_dict(py, &a.legs[1])?)?;
    d.set_item(
        "seat_force",
        array(py, a.seat_force.iter().flatten().copied().collect(), &[n, 2])?,
    )?;
    d.set_item("with_robot", response_dict(py, &a.with_robot, &a.layout, n)?)?;
    d.set_item(
        "without_robot",
        response_dict(py, &a.without_robot, &a.layout, n)?,
    )?;
    d.set_item("actuated", a.layout.actuated.clone())?;
    d.set_item("evaluation", evaluation_dict(py, &a.evaluation)?)?;
    d.set_item("links", (geometry.ll1, geometry.ll2))?;
    Ok(d)
}

/// The user's response `y` (`n` rows of `layout`) by part: `torques` `(n, actuated)`,
/// `contact` `(n, 2, 3)` (fx, fy, mz per foot), `knee_force` `(n, 2, 2)` (x, y per knee).
fn response_dict<'py>(
    py: Python<'py>,
    y: &[f64],
    layout: &ResponseLayout,
    n: usize,
) -> PyResult<Bound<'py, PyDict>> {
    let width = layout.len();
    let rows = || y.chunks_exact(width.max(1));
    let torques = rows()
        .flat_map(|r| {
            layout
                .actuated
                .iter()
                .map(|&c| r[layout.torque(c).expect("actuated")])
        })
        .collect();
    let part = |at: fn(&ResponseLayout, usize) -> usize, k: usize| -> Vec<f64> {
        rows()
            .flat_map(|r| {
                [LEFT, RIGHT]
                    .into_iter()
                    .flat_map(move |leg| r[at(layout, leg)..][..k].to_vec())
            })
            .collect()
    };
    let d = PyDict::new(py);
    d.set_item("torques", array(py, torques, &[n, layout.actuated.len()])?)?;
    d.set_item(
        "contact",
        array(py, part(ResponseLayout::contact, 3), &[n, 2, 3])?,
    )?;
    d.set_item(
        "knee_force",
        array(py, part(ResponseLayout::knee_force, 2), &[n, 2, 2])?,
    )?;
    Ok(d)
}

fn result_dict<'py>(py: Python<'py>, r: StrategyResult) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let dim = r.x.len();
    d.set_item("x", array(py, r.x.clone(), &[dim])?)?;
    d.set_item("evaluation", evaluation_dict(py, &r.best)?)?;
    let k = r.history.len();
    d.set_item(
        "history",
        evaluation_columns(py, r.history.iter().map(|h| &h.best))?,
    )?;
    d.set_item(
        "history_x",
        array(
            py,
            r.history.iter().flat_map(|h| h.x.clone()).collect(),
            &[k, dim],
        )?,
    )?;
    d.set_item("evaluations", r.evaluations)?;
    d.set_item("iterations", r.iterations)?;
    let stop = match r.stop {
        StopReason::Iterations => "iterations",
        StopReason::Stalled => "stalled",
        StopReason::TimeBudget => "time_budget",
        StopReason::Callback => "callback",
    };
    d.set_item("stop", stop)?;
    let nb = r.basins.len();
    let basins = PyDict::new(py);
    basins.set_item(
        "x",
        array(
            py,
            r.basins.iter().flat_map(|b| b.x.clone()).collect(),
            &[nb, dim],
        )?,
    )?;
    basins.set_item(
        "evaluation",
        evaluation_columns(py, r.basins.iter().map(|b| &b.best))?,
    )?;
    basins.set_item("swarms", r.basins.iter().map(|b| b.swarms).collect::<Vec<_>>())?;
    d.set_item("basins", basins)?;
    d.set_item("wall_time", r.wall_time)?;
    if let Some(ps) = r.per_sample {
        let p = PyDict::new(py);
        let m = ps.optima.len();
        p.set_item(
            "optima",
            array(
                py,
                ps.optima.iter().flat_map(|(_, x)| x.clone()).collect(),
                &[m, dim],
            )?,
        )?;
        p.set_item(
            "optima_evaluation",
            evaluation_columns(py, ps.optima.iter().map(|(e, _)| e))?,
        )?;
        p.set_item("mean", array(py, ps.mean.1.clone(), &[dim])?)?;
        p.set_item("mean_evaluation", evaluation_dict(py, &ps.mean.0)?)?;
        p.set_item("representative", ps.representative)?;
        p.set_item(
            "representative_evaluation",
            evaluation_dict(py, &ps.representative_eval)?,
        )?;
        p.set_item("spread", array(py, ps.spread, &[dim])?)?;
        d.set_item("per_sample", p)?;
    }
    Ok(d)
}

#[pymethods]
impl Problem {
    /// Precomputes the gait `(q, qd, qdd)` (each `(n, dof)`) with phase codes
    /// (0 DSP, 1 SSP_L, 2 SSP_R, 3 FLIGHT) and the device attachment; `loads`
    /// (`(n, bodies, 3)`, the measured ground forces) feed the `contact="measured"`
    /// baseline (docs/model.md §8).
    #[new]
    #[pyo3(signature = (model, q, qd, qdd, phase, attachment, settings=None, loads=None))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        model: Py<Model>,
        q: PyReadonlyArrayDyn<'_, f64>,
        qd: PyReadonlyArrayDyn<'_, f64>,
        qdd: PyReadonlyArrayDyn<'_, f64>,
        phase: Vec<u8>,
        attachment: AttachmentDict,
        settings: Option<DeviceDict>,
        loads: Option<PyReadonlyArrayDyn<'_, f64>>,
    ) -> PyResult<Self> {
        let m = &model.get().inner;
        let s = states(m, &q, &qd, &qdd)?;
        let measured = loads_of(m, loads.as_ref(), phase.len())?;
        let phase = phase
            .into_iter()
            .map(Phase::from_code)
            .collect::<Result<Vec<_>, _>>()
            .map_err(to_py_err)?;
        let attach = Attachment::from(attachment);
        let settings = match settings {
            Some(d) => d.settings()?,
            None => AugmentedSettings::default(),
        };
        let pre = run_detached(py, || {
            Precompute::with_measured_loads(m, &s, &phase, attach, settings, measured.as_deref())
        })?;
        Ok(Problem {
            pre,
            q: s.q.to_vec(),
            qd: s.qd.to_vec(),
            qdd: s.qdd.to_vec(),
            user: User::Planar(model),
        })
    }

    /// The problem on a 3D user (docs/model.md §16.10): `tree` a `_core.Tree`, the states
    /// `(n, dof)` in its coordinates, `attachment` a [`TreeAttachmentDict`]; the contact
    /// comes from the dynamics (`settings["contact"]` must be absent or `"dynamics"`).
    #[staticmethod]
    #[pyo3(signature = (tree, q, qd, qdd, phase, attachment, settings=None))]
    #[allow(clippy::too_many_arguments)]
    fn for_tree(
        py: Python<'_>,
        tree: PyRef<'_, Tree>,
        q: PyReadonlyArrayDyn<'_, f64>,
        qd: PyReadonlyArrayDyn<'_, f64>,
        qdd: PyReadonlyArrayDyn<'_, f64>,
        phase: Vec<u8>,
        attachment: TreeAttachmentDict,
        settings: Option<DeviceDict>,
    ) -> PyResult<Self> {
        let model = tree.inner.clone();
        let dof = Some(model.dof());
        for (a, name) in [(&q, "q"), (&qd, "qd"), (&qdd, "qdd")] {
            expect_shape(a, name, &[Some(phase.len()), dof])?;
        }
        let (qs, qds, qdds) = (flat(&q, "q")?, flat(&qd, "qd")?, flat(&qdd, "qdd")?);
        let phase = phase
            .into_iter()
            .map(Phase::from_code)
            .collect::<Result<Vec<_>, _>>()
            .map_err(to_py_err)?;
        let settings = match settings {
            Some(d) => d.settings()?,
            None => AugmentedSettings::default(),
        };
        let (user, pre) = run_detached(py, || {
            robowalk_core::tree::batch::check_states(&model, "q", qs)?;
            robowalk_core::tree::batch::check_states(&model, "qd", qds)?;
            robowalk_core::tree::batch::check_states(&model, "qdd", qdds)?;
            let user = TreeUser::new(model, attachment.into())?;
            let states = States {
                q: qs,
                qd: qds,
                qdd: qdds,
                n: phase.len(),
            };
            let pre = user.precompute(&states, &phase, settings)?;
            Ok((user, pre))
        })?;
        Ok(Problem {
            pre,
            q: qs.to_vec(),
            qd: qds.to_vec(),
            qdd: qdds.to_vec(),
            user: User::Tree(Box::new(user)),
        })
    }

    #[getter]
    fn n_samples(&self) -> usize {
        self.pre.samples.len()
    }

    /// The user's weight (N) and the seat's single-support target `p W` (N).
    #[getter]
    fn weight(&self) -> f64 {
        self.pre.weight
    }

    #[getter]
    fn support_target(&self) -> f64 {
        self.pre.support_target()
    }

    /// `|E − O|` per sample and leg `(n, 2)` (left, right): at the default attachments,
    /// or moved by the offsets of `design` (4 or 7 values; docs/model.md §12).
    #[pyo3(signature = (design=None))]
    fn reach<'py>(&self, py: Python<'py>, design: Option<Vec<f64>>) -> PyResult<Bound<'py, PyAny>> {
        let design = design.as_deref().map(design_of).transpose()?;
        let offsets = design.as_ref().is_some_and(Design::has_offsets);
        self.pre.check_offsets(offsets).map_err(to_py_err)?;
        let v = self
            .pre
            .samples
            .iter()
            .flat_map(|s| match &design {
                None => s.reach,
                Some(d) => {
                    let (o, e) = s.attachment_points(d, &self.pre.attach);
                    e.map(|e| (e.pos - o.pos).norm())
                }
            })
            .collect();
        array(py, v, &[self.pre.samples.len(), 2])
    }

    /// Per-sample series of one design (4 or 7 values; θopt in rad) over `window`.
    #[pyo3(signature = (design, window, spec=None, slow=false))]
    fn analyze<'py>(
        &self,
        py: Python<'py>,
        design: Vec<f64>,
        window: Vec<usize>,
        spec: Option<&Bound<'py, PyAny>>,
        slow: bool,
    ) -> PyResult<Bound<'py, PyDict>> {
        let design = design_of(&design)?;
        let spec = cost_spec(spec)?;
        let n = self.pre.samples.len();
        let states = States {
            q: &self.q,
            qd: &self.qd,
            qdd: &self.qdd,
            n,
        };
        let slow_ctx = slow.then_some(match &self.user {
            User::Planar(model) => SlowPath::Planar(&model.get().inner, &states),
            User::Tree(user) => SlowPath::Tree(user, &states),
        });
        let a = run_detached(py, || analyze(&self.pre, &window, &design, &spec, slow_ctx))?;
        analysis_dict(py, a, &LegGeometry::new(&design, &self.pre.settings.device))
    }

    /// Scores many designs `(m, 4|7)` on `window`: `{name: (m,) array}` for each of
    /// `EVALUATION_FIELDS`.
    #[pyo3(signature = (designs, window, spec=None))]
    fn evaluate<'py>(
        &self,
        py: Python<'py>,
        designs: PyReadonlyArrayDyn<'py, f64>,
        window: Vec<usize>,
        spec: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        expect_shape(&designs, "designs", &[None, None])?;
        let flat_designs = flat(&designs, "designs")?;
        let dim = designs.shape()[1];
        if dim != 4 && dim != 7 {
            return Err(config_error(format!(
                "designs has {dim} columns; expected 4 (L, r, R, theta_opt) or 7 (+ O dx, O dy, E dx)"
            )));
        }
        let spec = cost_spec(spec)?;
        self.pre.check_offsets(dim == 7).map_err(to_py_err)?;
        let parsed = flat_designs
            .chunks_exact(dim.max(1))
            .map(design_of)
            .collect::<PyResult<Vec<_>>>()?;
        let evals = run_detached(py, || {
            let samples = window_samples(&self.pre, &window)?;
            Ok(evaluate_all(&self.pre, &samples, &parsed, &spec))
        })?;
        evaluation_columns(py, evals.iter())
    }

    /// Runs a strategy ('hmil', 'whole-gait', 'per-sample') on `window` within `bounds`
    /// (`(lower, upper)`, 4 or 7 values each). `progress({"nit", "total", "fun",
    /// "violation", "nfev", "x"})` is called after every iteration; returning False stops
    /// the run with the best so far (`stop = "callback"`).
    #[pyo3(signature = (strategy, window, bounds, spec=None, pso=None, iterations_per_sample=20, progress=None))]
    #[allow(clippy::too_many_arguments)]
    fn optimize<'py>(
        &self,
        py: Python<'py>,
        strategy: &str,
        window: Vec<usize>,
        bounds: (Vec<f64>, Vec<f64>),
        spec: Option<&Bound<'py, PyAny>>,
        pso: Option<&Bound<'py, PyAny>>,
        iterations_per_sample: usize,
        progress: Option<Py<PyAny>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let (strategy, spec, settings, bounds) =
            run_inputs(strategy, iterations_per_sample, spec, pso, bounds)?;
        let r = with_progress(py, progress.as_ref(), |report| {
            strategy::run(&self.pre, &window, strategy, spec, bounds, settings, report)
        })?;
        result_dict(py, r)
    }
}

/// The population objective (docs/model.md §17): runs `strategy` ('hmil', 'whole-gait';
/// 'per-sample' for one subject only) for one design over every problem's window
/// (`windows[i]` for `problems[i]`). `aggregate` is 'mean', 'worst' or 'weights' (then
/// `subject_weights`, one per subject). The result is `Problem.optimize`'s with
/// `subjects`: each subject's evaluation of the best design (`{name: (n,) array}`).
#[pyfunction]
#[pyo3(signature = (problems, windows, strategy, bounds, spec=None, pso=None, aggregate="mean", subject_weights=None, iterations_per_sample=20, progress=None))]
#[allow(clippy::too_many_arguments)]
pub fn optimize_population<'py>(
    py: Python<'py>,
    problems: Vec<Py<Problem>>,
    windows: Vec<Vec<usize>>,
    strategy: &str,
    bounds: (Vec<f64>, Vec<f64>),
    spec: Option<&Bound<'py, PyAny>>,
    pso: Option<&Bound<'py, PyAny>>,
    aggregate: &str,
    subject_weights: Option<Vec<f64>>,
    iterations_per_sample: usize,
    progress: Option<Py<PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    if problems.len() != windows.len() {
        return Err(config_error(format!(
            "{} problems but {} windows: give one window per subject",
            problems.len(),
            windows.len()
        )));
    }
    let aggregate = match (aggregate, subject_weights) {
        ("mean", None) => Aggregate::Mean,
        ("worst", None) => Aggregate::Worst,
        ("weights", Some(w)) => Aggregate::Weights(w),
        ("weights", None) => return Err(config_error("aggregate 'weights' needs subject_weights")),
        ("mean" | "worst", Some(_)) => {
            return Err(config_error("subject_weights go with aggregate='weights'"))
        }
        (other, _) => {
            return Err(config_error(format!(
                "aggregate '{other}': expected 'mean', 'worst' or 'weights'"
            )))
        }
    };
    let (strategy, spec, settings, bounds) = run_inputs(strategy, iterations_per_sample, spec, pso, bounds)?;
    let subjects: Vec<Subject<'_>> = problems
        .iter()
        .zip(&windows)
        .map(|(p, w)| Subject {
            pre: &p.get().pre,
            window: w,
        })
        .collect();
    let r = with_progress(py, progress.as_ref(), |report| {
        population::run(&subjects, strategy, spec, &aggregate, bounds, settings, report)
    })?;
    let d = result_dict(py, r.result)?;
    d.set_item("subjects", evaluation_columns(py, r.subjects.iter())?)?;
    Ok(d)
}

/// A run's strategy, cost spec, PSO settings and bounds, read and checked.
fn run_inputs(
    strategy: &str,
    iterations_per_sample: usize,
    spec: Option<&Bound<'_, PyAny>>,
    pso: Option<&Bound<'_, PyAny>>,
    bounds: (Vec<f64>, Vec<f64>),
) -> PyResult<(Strategy, CostSpec, PsoSettings, Bounds)> {
    let strategy = parse_strategy(strategy, iterations_per_sample)?;
    let spec = cost_spec(spec)?;
    let settings = match read_dict::<PsoDict>(pso)? {
        Some(p) => p.settings()?,
        None => PsoSettings::default(),
    };
    let bounds = Bounds::new(bounds.0, bounds.1).map_err(to_py_err)?;
    Ok((strategy, spec, settings, bounds))
}

/// Runs `f` without the GIL, with a progress reporter that calls the user's callback
/// (and checks for Ctrl-C) after every iteration; the callback's error wins.
fn with_progress<T: Send>(
    py: Python<'_>,
    progress: Option<&Py<PyAny>>,
    f: impl FnOnce(&mut dyn FnMut(&Progress) -> bool) -> Result<T, Error> + Send,
) -> PyResult<T> {
    let mut callback_error: Option<PyErr> = None;
    let result = {
        let mut report = |p: &Progress| -> bool {
            Python::attach(|py| match call_progress(py, progress, p) {
                Ok(go_on) => go_on,
                Err(e) => {
                    callback_error = Some(e);
                    false
                }
            })
        };
        run_detached(py, || f(&mut report))
    };
    match callback_error {
        Some(e) => Err(e),
        None => result,
    }
}

/// `(LL₁, LL₂)` (m): the robot knee to each bearing of `design` (4 or 7 values, θopt in
/// rad) with the bearings `theta_r` (rad) apart (docs/model.md §5, paper Eqs. 29–30).
#[pyfunction]
pub fn leg_links(design: Vec<f64>, theta_r: f64) -> PyResult<(f64, f64)> {
    let design = design_of(&design)?;
    let device = robowalk_core::robot::DeviceSettings {
        theta_r,
        ..Default::default()
    };
    device.validate().map_err(to_py_err)?;
    let g = LegGeometry::new(&design, &device);
    Ok((g.ll1, g.ll2))
}

/// How far a leg of lengths `l`, `r` is from reaching each distance `|E − O|` of
/// `distance` (m, any shape): 0 where it reaches, positive beyond `L + r`, negative
/// inside `|L − r|`.
#[pyfunction]
pub fn reach_shortfall<'py>(
    py: Python<'py>,
    l: f64,
    r: f64,
    distance: PyReadonlyArrayDyn<'py, f64>,
) -> PyResult<Bound<'py, PyAny>> {
    let shape = distance.shape().to_vec();
    let v = distance
        .as_array()
        .iter()
        .map(|&p| robowalk_core::robot::kinematics::signed_reach_shortfall(l, r, p))
        .collect();
    array(py, v, &shape)
}

/// Checks for Ctrl-C, then calls the user's progress callback (if any).
fn call_progress(py: Python<'_>, callback: Option<&Py<PyAny>>, p: &Progress) -> PyResult<bool> {
    py.check_signals()?;
    let Some(cb) = callback else { return Ok(true) };
    let d = PyDict::new(py);
    d.set_item("nit", p.iteration)?;
    d.set_item("total", p.iterations)?;
    d.set_item("fun", p.best.cost)?;
    d.set_item("violation", p.best.violation)?;
    d.set_item("nfev", p.evaluations)?;
    d.set_item("x", array(py, p.x.clone(), &[p.x.len()])?)?;
    let out = cb.call1(py, (d,))?;
    let out = out.bind(py);
    Ok(out.is_none() || out.is_truthy()?)
}
