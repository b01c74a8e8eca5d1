//! `_core.Problem`: the augmented human–robot model of one gait (the per-sample
//! precompute), and what runs on it: analysis, cost evaluation, optimization.

use numpy::{PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rayon::prelude::*;
use robowalk_core::analysis::{analyze, Analysis, LegSeries};
use robowalk_core::augmented::{Attachment, AugmentedSettings, Phase, Precompute};
use robowalk_core::cost::{CostSpec, CostTerms, Evaluation, Objective};
use robowalk_core::cost_batch::evaluate_many;
use robowalk_core::pso::{Bounds, Progress, PsoSettings, StopReason};
use robowalk_core::robot::Design;
use robowalk_core::simd::LANES;
use robowalk_core::spatial::Vec2;
use robowalk_core::strategy::{self, window_samples, Strategy, StrategyResult};

use crate::convert::{array, expect_shape, flat, for_each_setting, package_error, run_detached, to_py_err};
use crate::model::{states, Model};

/// The augmented model of one gait: everything per sample that no design changes.
#[pyclass(module = "robowalk._core", frozen)]
pub struct Problem {
    pre: Precompute,
    model: Py<Model>,
    q: Vec<f64>,
    qd: Vec<f64>,
    qdd: Vec<f64>,
}

fn pair<T: Copy>(v: (T, T)) -> [T; 2] {
    [v.0, v.1]
}

fn parse_attachment(py: Python<'_>, d: &Bound<'_, PyDict>) -> PyResult<Attachment> {
    let get = |k: &str| -> PyResult<Bound<'_, PyAny>> {
        d.get_item(k)?
            .ok_or_else(|| package_error(py, "ConfigError", format!("attachment: missing '{k}'")))
    };
    let e_local: ((f64, f64), (f64, f64)) = get("e_local")?.extract()?;
    let o_local: (f64, f64) = get("o_local")?.extract()?;
    Ok(Attachment {
        pelvis: get("pelvis")?.extract()?,
        feet: pair(get("feet")?.extract()?),
        knees: pair(get("knees")?.extract()?),
        knee_joints: pair(get("knee_joints")?.extract()?),
        o_local: Vec2::new(o_local.0, o_local.1),
        e_local: [
            Vec2::new(e_local.0 .0, e_local.0 .1),
            Vec2::new(e_local.1 .0, e_local.1 .1),
        ],
    })
}

fn parse_settings(py: Python<'_>, d: Option<&Bound<'_, PyDict>>) -> PyResult<AugmentedSettings> {
    let mut s = AugmentedSettings::default();
    for_each_setting(py, d, "device", &["theta_r", "m1", "m2", "p"], |k, v| {
        let v: f64 = v.extract()?;
        match k {
            "theta_r" => s.device.theta_r = v,
            "m1" => s.device.m1 = v,
            "m2" => s.device.m2 = v,
            _ => s.support_fraction = v,
        }
        Ok(())
    })?;
    Ok(s)
}

/// A cost spec from `{"objective", "weights": {...}, "constraints": {...}}`.
fn parse_spec(py: Python<'_>, d: Option<&Bound<'_, PyDict>>) -> PyResult<CostSpec> {
    let objective = match d.and_then(|d| d.get_item("objective").ok().flatten()) {
        None => Objective::HumanInTheLoop,
        Some(o) => match o.extract::<String>()?.as_str() {
            "hmil" | "J3" => Objective::HumanInTheLoop,
            "force_torque" | "J1" | "J2" => Objective::ForceAndTorque,
            other => {
                return Err(package_error(
                    py,
                    "ConfigError",
                    format!("objective '{other}': expected 'hmil' (J3) or 'force_torque' (J1/J2)"),
                ))
            }
        },
    };
    let mut spec = CostSpec::new(objective);
    let sub = |k: &str| -> PyResult<Option<Bound<'_, PyDict>>> {
        match d.and_then(|d| d.get_item(k).ok().flatten()) {
            None => Ok(None),
            Some(v) if v.is_none() => Ok(None),
            Some(v) => Ok(Some(v.cast_into::<PyDict>().map_err(PyErr::from)?)),
        }
    };
    if let Some(extra) = d {
        for_each_setting(
            py,
            Some(extra),
            "cost",
            &["objective", "weights", "constraints"],
            |_, _| Ok(()),
        )?;
    }
    let w = &mut spec.weights;
    for_each_setting(
        py,
        sub("weights")?.as_ref(),
        "weight",
        &["fx", "tm_stance", "knee", "tm_left", "tm_right"],
        |k, v| {
            let v: f64 = v.extract()?;
            match k {
                "fx" => w.fx = v,
                "tm_stance" => w.tm_stance = v,
                "knee" => w.knee = v,
                "tm_left" => w.tm_left = v,
                _ => w.tm_right = v,
            }
            Ok(())
        },
    )?;
    let c = &mut spec.constraints;
    let names = [
        "reach",
        "reach_scale",
        "ll1",
        "ll1_min",
        "ll1_scale",
        "theta2",
        "theta2_min",
        "theta2_scale",
        "seat",
        "tm_min",
        "tm_scale",
    ];
    for_each_setting(py, sub("constraints")?.as_ref(), "constraint", &names, |k, v| {
        match k {
            "reach" => c.reach = v.extract()?,
            "ll1" => c.ll1 = v.extract()?,
            "theta2" => c.theta2 = v.extract()?,
            "seat" => c.seat = v.extract()?,
            "reach_scale" => c.reach_scale = v.extract()?,
            "ll1_min" => c.ll1_min = v.extract()?,
            "ll1_scale" => c.ll1_scale = v.extract()?,
            "theta2_min" => c.theta2_min = v.extract()?,
            "theta2_scale" => c.theta2_scale = v.extract()?,
            "tm_min" => c.tm_min = v.extract()?,
            _ => c.tm_scale = v.extract()?,
        }
        Ok(())
    })?;
    spec.validate().map_err(|e| to_py_err(py, e))?;
    Ok(spec)
}

fn parse_pso(py: Python<'_>, d: Option<&Bound<'_, PyDict>>) -> PyResult<PsoSettings> {
    let mut s = PsoSettings::default();
    let names = [
        "particles",
        "iterations",
        "inertia",
        "cognitive",
        "social",
        "velocity_clamp",
        "initial_velocity",
        "seed",
        "stall_iterations",
        "stall_tolerance",
        "time_budget",
    ];
    for_each_setting(py, d, "PSO", &names, |k, v| {
        match k {
            "particles" => s.particles = v.extract()?,
            "iterations" => s.iterations = v.extract()?,
            "inertia" => s.inertia = v.extract()?,
            "cognitive" => s.cognitive = v.extract()?,
            "social" => s.social = v.extract()?,
            "velocity_clamp" => s.velocity_clamp = v.extract()?,
            "initial_velocity" => s.initial_velocity = v.extract()?,
            "seed" => s.seed = v.extract()?,
            "stall_iterations" => s.stall_iterations = v.extract()?,
            "stall_tolerance" => s.stall_tolerance = v.extract()?,
            _ => s.time_budget = v.extract()?,
        }
        Ok(())
    })?;
    s.validate().map_err(|e| to_py_err(py, e))?;
    Ok(s)
}

fn parse_strategy(py: Python<'_>, name: &str, iterations_per_sample: usize) -> PyResult<Strategy> {
    match name {
        "hmil" => Ok(Strategy::Hmil),
        "whole-gait" => Ok(Strategy::WholeGait),
        "per-sample" => Ok(Strategy::PerSample {
            iterations_per_sample,
        }),
        other => Err(package_error(
            py,
            "ConfigError",
            format!("strategy '{other}': expected 'hmil', 'whole-gait' or 'per-sample'"),
        )),
    }
}

fn design_of(py: Python<'_>, x: &[f64]) -> PyResult<Design> {
    let d = Design::from_vector(x).map_err(|e| to_py_err(py, e))?;
    d.validate().map_err(|e| to_py_err(py, e))?;
    Ok(d)
}

/// `[cost, violation, fx2, tm_stance2, knee2, tm_left2, tm_right2, samples, stance_samples]`.
fn evaluation_row(e: &Evaluation) -> [f64; 9] {
    let t: &CostTerms = &e.terms;
    [
        e.cost,
        e.violation,
        t.fx2,
        t.tm_stance2,
        t.knee2,
        t.tm_left2,
        t.tm_right2,
        t.samples as f64,
        t.stance_samples as f64,
    ]
}

fn evaluation_dict<'py>(py: Python<'py>, e: &Evaluation) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let names = [
        "cost",
        "violation",
        "fx2",
        "tm_stance2",
        "knee2",
        "tm_left2",
        "tm_right2",
        "samples",
        "stance_samples",
    ];
    for (k, v) in names.iter().zip(evaluation_row(e)) {
        d.set_item(k, v)?;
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

fn analysis_dict<'py>(py: Python<'py>, a: Analysis) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let n = a.samples.len();
    let width = a.layout.len();
    d.set_item("samples", a.samples.clone())?;
    d.set_item("reachable", a.reachable.clone())?;
    d.set_item("left", leg_dict(py, &a.legs[0])?)?;
    d.set_item("right", leg_dict(py, &a.legs[1])?)?;
    d.set_item(
        "seat_force",
        array(py, a.seat_force.iter().flatten().copied().collect(), &[n, 2])?,
    )?;
    d.set_item("with_robot", array(py, a.with_robot, &[n, width])?)?;
    d.set_item("without_robot", array(py, a.without_robot, &[n, width])?)?;
    d.set_item("actuated", a.layout.actuated.clone())?;
    d.set_item("evaluation", evaluation_dict(py, &a.evaluation)?)?;
    Ok(d)
}

fn result_dict<'py>(py: Python<'py>, r: StrategyResult) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let dim = r.x.len();
    d.set_item("x", array(py, r.x.clone(), &[dim])?)?;
    d.set_item("evaluation", evaluation_dict(py, &r.best)?)?;
    let k = r.history.len();
    let rows: Vec<f64> = r.history.iter().flat_map(|h| evaluation_row(&h.best)).collect();
    d.set_item("history", array(py, rows, &[k, 9])?)?;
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
    };
    d.set_item("stop", stop)?;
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
        let rows: Vec<f64> = ps.optima.iter().flat_map(|(e, _)| evaluation_row(e)).collect();
        p.set_item("optima_evaluation", array(py, rows, &[m, 9])?)?;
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
    /// (0 DSP, 1 SSP_L, 2 SSP_R, 3 FLIGHT) and the device attachment.
    #[new]
    #[pyo3(signature = (model, q, qd, qdd, phase, attachment, settings=None))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        model: Py<Model>,
        q: PyReadonlyArrayDyn<'_, f64>,
        qd: PyReadonlyArrayDyn<'_, f64>,
        qdd: PyReadonlyArrayDyn<'_, f64>,
        phase: Vec<u8>,
        attachment: &Bound<'_, PyDict>,
        settings: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let m = &model.get().inner;
        let s = states(py, m, &q, &qd, &qdd)?;
        let phase = phase
            .into_iter()
            .map(Phase::from_code)
            .collect::<Result<Vec<_>, _>>()
            .map_err(|e| to_py_err(py, e))?;
        let attach = parse_attachment(py, attachment)?;
        let settings = parse_settings(py, settings)?;
        let pre = run_detached(py, || Precompute::new(m, &s, &phase, attach, settings))?;
        Ok(Problem {
            pre,
            q: s.q.to_vec(),
            qd: s.qd.to_vec(),
            qdd: s.qdd.to_vec(),
            model,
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

    /// `|E − O|` per sample and leg `(n, 2)` (left, right) at the default attachments.
    fn reach<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let v = self.pre.samples.iter().flat_map(|s| s.reach).collect();
        array(py, v, &[self.pre.samples.len(), 2])
    }

    /// Per-sample series of one design (4 or 7 values; θopt in rad) over `window`.
    #[pyo3(signature = (design, window, spec=None, slow=false))]
    fn analyze<'py>(
        &self,
        py: Python<'py>,
        design: Vec<f64>,
        window: Vec<usize>,
        spec: Option<&Bound<'py, PyDict>>,
        slow: bool,
    ) -> PyResult<Bound<'py, PyDict>> {
        let design = design_of(py, &design)?;
        let spec = parse_spec(py, spec)?;
        let model = &self.model.get().inner;
        let states = robowalk_core::human::batch::States::new(model, &self.q, &self.qd, &self.qdd)
            .map_err(|e| to_py_err(py, e))?;
        let slow_ctx = slow.then_some((model, &states));
        let a = run_detached(py, || analyze(&self.pre, &window, &design, &spec, slow_ctx))?;
        analysis_dict(py, a)
    }

    /// Scores many designs `(m, 4|7)` on `window`: `(m, 9)` rows of
    /// `[cost, violation, fx2, tm_stance2, knee2, tm_left2, tm_right2, samples, stance_samples]`.
    #[pyo3(signature = (designs, window, spec=None))]
    fn evaluate<'py>(
        &self,
        py: Python<'py>,
        designs: PyReadonlyArrayDyn<'py, f64>,
        window: Vec<usize>,
        spec: Option<&Bound<'py, PyDict>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        expect_shape(py, &designs, "designs", &[None, None])?;
        let flat_designs = flat(py, &designs, "designs")?;
        let dim = designs.shape()[1];
        if dim != 4 && dim != 7 {
            return Err(package_error(
                py,
                "ConfigError",
                format!(
                    "designs has {dim} columns; expected 4 (L, r, R, theta_opt) or 7 (+ O dx, O dy, E dx)"
                ),
            ));
        }
        let spec = parse_spec(py, spec)?;
        let parsed = flat_designs
            .chunks_exact(dim.max(1))
            .map(|x| design_of(py, x))
            .collect::<PyResult<Vec<_>>>()?;
        let rows = run_detached(py, || {
            let samples = window_samples(&self.pre, &window)?;
            let mut evals = vec![Evaluation::WORST; parsed.len()];
            parsed
                .par_chunks(LANES)
                .zip(evals.par_chunks_mut(LANES))
                .for_each(|(designs, out)| {
                    evaluate_many(&self.pre, &samples, designs, &spec, out);
                });
            Ok(evals.iter().flat_map(evaluation_row).collect::<Vec<f64>>())
        })?;
        array(py, rows, &[parsed.len(), 9])
    }

    /// Runs a strategy ('hmil', 'whole-gait', 'per-sample') on `window` within `bounds`
    /// (`(lower, upper)`, 4 or 7 values each). `progress(iteration, total, cost,
    /// violation, evaluations)` is called after every iteration; returning False stops.
    #[pyo3(signature = (strategy, window, bounds, spec=None, pso=None, iterations_per_sample=20, progress=None))]
    #[allow(clippy::too_many_arguments)]
    fn optimize<'py>(
        &self,
        py: Python<'py>,
        strategy: &str,
        window: Vec<usize>,
        bounds: (Vec<f64>, Vec<f64>),
        spec: Option<&Bound<'py, PyDict>>,
        pso: Option<&Bound<'py, PyDict>>,
        iterations_per_sample: usize,
        progress: Option<Py<PyAny>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let strategy = parse_strategy(py, strategy, iterations_per_sample)?;
        let spec = parse_spec(py, spec)?;
        let settings = parse_pso(py, pso)?;
        let bounds = Bounds::new(bounds.0, bounds.1).map_err(|e| to_py_err(py, e))?;
        let mut callback_error: Option<PyErr> = None;
        let result = {
            let mut report = |p: &Progress| -> bool {
                Python::attach(|py| match call_progress(py, progress.as_ref(), p) {
                    Ok(go_on) => go_on,
                    Err(e) => {
                        callback_error = Some(e);
                        false
                    }
                })
            };
            run_detached(py, || {
                strategy::run(&self.pre, &window, strategy, spec, bounds, settings, &mut report)
            })
        };
        match (result, callback_error) {
            (_, Some(e)) => Err(e),
            (Ok(r), None) => result_dict(py, r),
            (Err(e), None) => Err(e),
        }
    }
}

/// Checks for Ctrl-C, then calls the user's progress callback (if any).
fn call_progress(py: Python<'_>, callback: Option<&Py<PyAny>>, p: &Progress) -> PyResult<bool> {
    py.check_signals()?;
    let Some(cb) = callback else { return Ok(true) };
    let out = cb.call1(
        py,
        (
            p.iteration,
            p.iterations,
            p.best.cost,
            p.best.violation,
            p.evaluations,
        ),
    )?;
    let out = out.bind(py);
    Ok(out.is_none() || out.is_truthy()?)
}
