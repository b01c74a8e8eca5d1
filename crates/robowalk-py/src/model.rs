//! `_core.Model`: a built human model and its batched algorithms.

use numpy::{PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::prelude::*;
use robowalk_core::human::batch::{self, States};
use robowalk_core::human::contact::{solve_double_support, solve_single_support_full, ContactPoint};
use robowalk_core::human::kinematics::{point_jacobian, update_poses};
use robowalk_core::human::model::{BodySpec, FrameSpec, JointSpec, JointSpecKind, ModelSpec};
use robowalk_core::human::newton_euler::newton_euler;
use robowalk_core::human::{crba, Data, ExternalForces, HumanModel};
use robowalk_core::spatial::{Force, Vec2};
use robowalk_core::Error;

use crate::convert::{
    array, config_error, dict_struct, expect_shape, flat, run_detached, state_shape, to_py_err, StateShape,
};

/// A planar human model built from a canonical spec dict (see `robowalk.model_spec`).
#[pyclass(module = "robowalk._core", frozen)]
pub struct Model {
    pub inner: HumanModel,
    /// Work buffers for calls on a few states (building them costs about an RNEA); a
    /// call that finds them taken (another thread) builds its own.
    scratch: std::sync::Mutex<Data>,
}

/// Up to this many states, `inverse_dynamics` runs on the calling thread with
/// [`Model::scratch`] instead of the batch's per-chunk buffers.
const FEW_STATES: usize = 4;

dict_struct! {
    /// `robowalk.model_spec.BodySpec` as a dict.
    struct BodyDict ("body field", Error::Model) {
        name: String,
        mass: f64,
        com: [f64; 2],
        izz: f64,
    }
}

dict_struct! {
    /// `robowalk.model_spec.JointSpec` as a dict (`parent` −1: the ground).
    struct JointDict ("joint field", Error::Model) {
        name: String,
        kind: String,
        coordinates: Vec<String>,
        parent: i64,
        child: usize,
        x: f64,
        y: f64,
        angle: f64,
    }
}

dict_struct! {
    /// `robowalk.model_spec.FrameSpec` as a dict.
    struct FrameDict ("frame field", Error::Model) {
        name: String,
        body: usize,
        x: f64,
        y: f64,
        angle: f64,
    }
}

dict_struct! {
    /// `robowalk.model_spec.ModelSpec` as a dict; `source` and `notes` are informational
    /// (accepted, not used by the core).
    struct ModelDict ("model field", Error::Model) {
        name: String,
        gravity: [f64; 2],
        coordinates: Vec<String>,
        bodies: Vec<BodyDict>,
        joints: Vec<JointDict>,
        frames: Vec<FrameDict>,
        #[allow(dead_code)]
        source: Option<String>,
        #[allow(dead_code)]
        notes: Option<Vec<String>>,
    }
}

impl ModelDict {
    fn spec(self) -> PyResult<ModelSpec> {
        let bodies = self
            .bodies
            .into_iter()
            .map(|b| BodySpec {
                name: b.name,
                mass: b.mass,
                com: b.com,
                izz: b.izz,
            })
            .collect();
        let joints = self
            .joints
            .into_iter()
            .enumerate()
            .map(|(i, j)| j.spec(i))
            .collect::<PyResult<Vec<_>>>()?;
        let frames = self
            .frames
            .into_iter()
            .map(|f| FrameSpec {
                name: f.name,
                body: f.body,
                x: f.x,
                y: f.y,
                angle: f.angle,
            })
            .collect();
        Ok(ModelSpec {
            name: self.name,
            gravity: self.gravity,
            coordinates: self.coordinates,
            bodies,
            joints,
            frames,
        })
    }
}

impl JointDict {
    fn spec(self, i: usize) -> PyResult<JointSpec> {
        let kind = match (self.kind.as_str(), self.coordinates.as_slice()) {
            ("revolute", [c]) => JointSpecKind::Revolute {
                coordinate: c.clone(),
            },
            ("planar", [r, x, y]) => JointSpecKind::Planar {
                rotation: r.clone(),
                tx: x.clone(),
                ty: y.clone(),
            },
            _ => {
                return Err(to_py_err(Error::Model(format!(
                "joints[{i}]: kind '{}' with coordinates {:?}: expected 'revolute' with 1 or 'planar' with 3",
                self.kind, self.coordinates
            ))))
            }
        };
        Ok(JointSpec {
            name: self.name,
            kind,
            parent: usize::try_from(self.parent).ok(),
            child: self.child,
            x: self.x,
            y: self.y,
            angle: self.angle,
        })
    }
}

/// Reads `n × dof` arrays q, q̇, q̈ (checked) as core states.
pub fn states<'a>(
    model: &HumanModel,
    q: &'a PyReadonlyArrayDyn<'_, f64>,
    qd: &'a PyReadonlyArrayDyn<'_, f64>,
    qdd: &'a PyReadonlyArrayDyn<'_, f64>,
) -> PyResult<States<'a>> {
    shaped_states(model, q, qd, qdd).map(|(s, _)| s)
}

/// [`states`] and their shape (one `(dof,)` state or a trial, [`state_shape`]).
fn shaped_states<'a>(
    model: &HumanModel,
    q: &'a PyReadonlyArrayDyn<'_, f64>,
    qd: &'a PyReadonlyArrayDyn<'_, f64>,
    qdd: &'a PyReadonlyArrayDyn<'_, f64>,
) -> PyResult<(States<'a>, StateShape)> {
    let shape = state_shape([(q, "q"), (qd, "qd"), (qdd, "qdd")], model.dof())?;
    let s = States::new(model, flat(q, "q")?, flat(qd, "qd")?, flat(qdd, "qdd")?).map_err(to_py_err)?;
    Ok((s, shape))
}

/// An `(n, dof)` array of configurations (checked), and `n`.
fn configurations<'a>(
    model: &HumanModel,
    q: &'a PyReadonlyArrayDyn<'_, f64>,
) -> PyResult<(&'a [f64], usize)> {
    expect_shape(q, "q", &[None, Some(model.dof())])?;
    let qs = flat(q, "q")?;
    batch::check_rows(model, "q", qs).map_err(to_py_err)?;
    Ok((qs, q.shape()[0]))
}

fn one_state(model: &HumanModel, a: &PyReadonlyArrayDyn<'_, f64>, name: &str) -> PyResult<Vec<f64>> {
    expect_shape(a, name, &[Some(model.dof())])?;
    let v = flat(a, name)?.to_vec();
    batch::check_rows(model, name, &v).map_err(to_py_err)?;
    Ok(v)
}

pub(crate) fn loads_of(
    model: &HumanModel,
    loads: Option<&PyReadonlyArrayDyn<'_, f64>>,
    n: usize,
) -> PyResult<Option<Vec<ExternalForces>>> {
    let Some(l) = loads else { return Ok(None) };
    expect_shape(l, "loads", &[Some(n), Some(model.body_count()), Some(3)])?;
    batch::loads_from_rows(model, flat(l, "loads")?, n)
        .map(Some)
        .map_err(to_py_err)
}

#[pymethods]
impl Model {
    #[new]
    fn new(spec: ModelDict) -> PyResult<Self> {
        let inner = HumanModel::from_spec(&spec.spec()?).map_err(to_py_err)?;
        let scratch = std::sync::Mutex::new(Data::new(&inner));
        Ok(Model { inner, scratch })
    }

    #[getter]
    fn name(&self) -> String {
        self.inner.name.clone()
    }

    #[getter]
    fn coordinate_names(&self) -> Vec<String> {
        self.inner.coordinates.clone()
    }

    /// Names of the bodies of the expanded tree (virtual base bodies contain ':').
    #[getter]
    fn body_names(&self) -> Vec<String> {
        self.inner.bodies.iter().map(|b| b.name.clone()).collect()
    }

    /// Names of the joints of the expanded tree (joint i carries body i).
    #[getter]
    fn joint_names(&self) -> Vec<String> {
        self.inner.joints.iter().map(|j| j.name.clone()).collect()
    }

    #[getter]
    fn dof(&self) -> usize {
        self.inner.dof()
    }

    #[getter]
    fn body_count(&self) -> usize {
        self.inner.body_count()
    }

    #[getter]
    fn total_mass(&self) -> f64 {
        self.inner.total_mass()
    }

    #[getter]
    fn gravity(&self) -> (f64, f64) {
        (self.inner.gravity.x, self.inner.gravity.y)
    }

    /// `(rotation, tx, ty)` coordinate indices of the floating base, or None.
    #[getter]
    fn base_coordinates(&self) -> Option<(usize, usize, usize)> {
        self.inner.base.map(|b| (b.rotation, b.tx, b.ty))
    }

    /// Per body: (mass, com_x, com_y, izz about COM) in the body frame.
    #[getter]
    fn inertias(&self) -> Vec<(f64, f64, f64, f64)> {
        self.inner
            .bodies
            .iter()
            .map(|b| {
                let c = b.inertia.com();
                (b.inertia.m, c.x, c.y, b.inertia.izz_com())
            })
            .collect()
    }

    /// Per joint: (parent body or -1, x, y, angle of the joint frame in the parent).
    #[getter]
    fn joint_placements(&self) -> Vec<(i64, f64, f64, f64)> {
        self.inner
            .joints
            .iter()
            .map(|j| {
                (
                    j.parent.map_or(-1, |p| p as i64),
                    j.tree.pos.x,
                    j.tree.pos.y,
                    j.tree.angle(),
                )
            })
            .collect()
    }

    /// Per joint: 'revolute', 'slider_x' or 'slider_y'.
    #[getter]
    fn joint_kinds(&self) -> Vec<&'static str> {
        use robowalk_core::human::JointKind::*;
        self.inner
            .joints
            .iter()
            .map(|j| match j.kind {
                Revolute => "revolute",
                SliderX => "slider_x",
                SliderY => "slider_y",
            })
            .collect()
    }

    /// For each joint, the index of its coordinate.
    #[getter]
    fn joint_coordinates(&self) -> Vec<usize> {
        self.inner.joints.iter().map(|j| j.coordinate).collect()
    }

    /// Body index of a body or OpenSim frame name.
    fn body_index(&self, name: &str) -> PyResult<usize> {
        self.inner.body(name).map_err(to_py_err)
    }

    /// `(body, x, y, angle)` of a named frame, or None.
    fn frame(&self, name: &str) -> Option<(usize, f64, f64, f64)> {
        self.inner
            .frame(name)
            .map(|f| (f.body, f.pose.pos.x, f.pose.pos.y, f.pose.angle()))
    }

    /// Generalized forces `(n, dof)` and, if `reactions`, joint reaction forces in
    /// ground axes `(n, body_count, 2)`. `loads`: `(n, body_count, 3)` ground-frame
    /// spatial forces `(moment about the ground origin, fx, fy)`. One state may come as
    /// `(dof,)` arrays (loads `(1, body_count, 3)`); the results then drop the sample axis.
    #[pyo3(signature = (q, qd, qdd, loads=None, reactions=false))]
    fn inverse_dynamics<'py>(
        &self,
        py: Python<'py>,
        q: PyReadonlyArrayDyn<'py, f64>,
        qd: PyReadonlyArrayDyn<'py, f64>,
        qdd: PyReadonlyArrayDyn<'py, f64>,
        loads: Option<PyReadonlyArrayDyn<'py, f64>>,
        reactions: bool,
    ) -> PyResult<(Bound<'py, PyAny>, Option<Bound<'py, PyAny>>)> {
        let m = &self.inner;
        let (s, shape) = shaped_states(m, &q, &qd, &qdd)?;
        let loads = loads_of(m, loads.as_ref(), s.n)?;
        let scratch = if s.n <= FEW_STATES {
            self.scratch.try_lock().ok()
        } else {
            None
        };
        let loads = loads.as_deref();
        let (tau, rx) = match scratch {
            Some(mut data) => {
                let data = &mut *data;
                run_detached(py, || {
                    Ok(batch::inverse_dynamics_in(m, data, &s, loads, reactions))
                })?
            }
            None => run_detached(py, || Ok(batch::inverse_dynamics(m, &s, loads, reactions)))?,
        };
        let rx = rx
            .map(|r| array(py, r, &shape.of(&[m.body_count(), 2])))
            .transpose()?;
        Ok((array(py, tau, &shape.of(&[m.dof()]))?, rx))
    }

    /// The Newton–Euler check at one state: generalized forces `(dof,)` and joint
    /// wrenches in ground axes `(body_count, 3)` = (moment, fx, fy) at each joint centre.
    #[pyo3(signature = (q, qd, qdd, loads=None))]
    fn newton_euler<'py>(
        &self,
        py: Python<'py>,
        q: PyReadonlyArrayDyn<'py, f64>,
        qd: PyReadonlyArrayDyn<'py, f64>,
        qdd: PyReadonlyArrayDyn<'py, f64>,
        loads: Option<PyReadonlyArrayDyn<'py, f64>>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
        let m = &self.inner;
        let (q, qd, qdd) = (
            one_state(m, &q, "q")?,
            one_state(m, &qd, "qd")?,
            one_state(m, &qdd, "qdd")?,
        );
        let loads = match loads {
            None => None,
            Some(l) => {
                expect_shape(&l, "loads", &[Some(m.body_count()), Some(3)])?;
                Some(
                    batch::loads_from_rows(m, flat(&l, "loads")?, 1)
                        .map_err(to_py_err)?
                        .remove(0),
                )
            }
        };
        let sol = run_detached(py, || {
            newton_euler(m, &mut Data::new(m), &q, &qd, &qdd, loads.as_ref())
        })?;
        let w: Vec<f64> = sol.wrench.iter().flat_map(|f| [f.n, f.f.x, f.f.y]).collect();
        Ok((
            array(py, sol.tau, &[m.dof()])?,
            array(py, w, &[m.body_count(), 3])?,
        ))
    }

    /// `M(q)` per sample: `(n, dof, dof)`.
    fn mass_matrix<'py>(
        &self,
        py: Python<'py>,
        q: PyReadonlyArrayDyn<'py, f64>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let m = &self.inner;
        let (qs, n) = configurations(m, &q)?;
        let out = run_detached(py, || Ok(batch::mass_matrices(m, qs, n)))?;
        array(py, out, &[n, m.dof(), m.dof()])
    }

    /// Whole-body COM position, velocity, acceleration per sample: `(n, 6)`.
    fn center_of_mass<'py>(
        &self,
        py: Python<'py>,
        q: PyReadonlyArrayDyn<'py, f64>,
        qd: PyReadonlyArrayDyn<'py, f64>,
        qdd: PyReadonlyArrayDyn<'py, f64>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let m = &self.inner;
        let s = states(m, &q, &qd, &qdd)?;
        let out = run_detached(py, || Ok(batch::centers_of_mass(m, &s)))?;
        array(py, out, &[s.n, 6])
    }

    /// Kinematics of the point `local` (body coordinates) of `body`: `(n, 6)`.
    fn point_kinematics<'py>(
        &self,
        py: Python<'py>,
        q: PyReadonlyArrayDyn<'py, f64>,
        qd: PyReadonlyArrayDyn<'py, f64>,
        qdd: PyReadonlyArrayDyn<'py, f64>,
        body: usize,
        local: (f64, f64),
    ) -> PyResult<Bound<'py, PyAny>> {
        let m = &self.inner;
        self.check_body(body)?;
        let s = states(m, &q, &qd, &qdd)?;
        let out = run_detached(py, || {
            Ok(batch::point_kinematics(m, &s, body, Vec2::new(local.0, local.1)))
        })?;
        array(py, out, &[s.n, 6])
    }

    /// Every body's pose per sample: `(n, body_count, 3)` = (x, y, angle).
    fn body_poses<'py>(
        &self,
        py: Python<'py>,
        q: PyReadonlyArrayDyn<'py, f64>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let m = &self.inner;
        let (qs, n) = configurations(m, &q)?;
        let out = run_detached(py, || Ok(batch::body_poses(m, qs, n)))?;
        array(py, out, &[n, m.body_count(), 3])
    }

    /// The 2×dof Jacobian of the point `local` of `body` at one configuration.
    fn point_jacobian<'py>(
        &self,
        py: Python<'py>,
        q: PyReadonlyArrayDyn<'py, f64>,
        body: usize,
        local: (f64, f64),
    ) -> PyResult<Bound<'py, PyAny>> {
        let m = &self.inner;
        self.check_body(body)?;
        let q = one_state(m, &q, "q")?;
        let cols = run_detached(py, || {
            let mut data = Data::new(m);
            update_poses(m, &mut data, &q);
            let p = data.pose[body].point_to_parent(Vec2::new(local.0, local.1));
            Ok(point_jacobian(m, &data, body, p))
        })?;
        let rows: Vec<f64> = (0..2).flat_map(|r| cols.iter().map(move |c| c[r])).collect();
        array(py, rows, &[2, m.dof()])
    }

    /// SSP contact solve per sample (3×3 base form). `stance`: per sample the stance
    /// foot body (-1: skip, the row is NaN). Returns `(n, dof + 5)`: torques, then
    /// (fx, fy, mz) at the contact point and the point (x, y).
    #[pyo3(signature = (q, qd, qdd, stance, local=(0.0, 0.0), loads=None))]
    #[allow(clippy::too_many_arguments)]
    fn single_support<'py>(
        &self,
        py: Python<'py>,
        q: PyReadonlyArrayDyn<'py, f64>,
        qd: PyReadonlyArrayDyn<'py, f64>,
        qdd: PyReadonlyArrayDyn<'py, f64>,
        stance: Vec<i64>,
        local: (f64, f64),
        loads: Option<PyReadonlyArrayDyn<'py, f64>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let m = &self.inner;
        let s = states(m, &q, &qd, &qdd)?;
        let loads = loads_of(m, loads.as_ref(), s.n)?;
        let contacts = stance
            .iter()
            .map(|&b| {
                if b < 0 {
                    return Ok(None);
                }
                self.check_body(b as usize)?;
                Ok(Some(ContactPoint {
                    body: b as usize,
                    local: Vec2::new(local.0, local.1),
                }))
            })
            .collect::<PyResult<Vec<_>>>()?;
        let out = run_detached(py, || batch::single_support(m, &s, loads.as_deref(), &contacts))?;
        array(py, out, &[s.n, m.dof() + 5])
    }

    /// One state, the paper's full `[D Jcᵀ]` SSP form (or DSP minimum norm with two
    /// feet): `(tau (dof,), contacts (k, 5))`.
    #[pyo3(signature = (q, qd, qdd, feet, local=(0.0, 0.0)))]
    fn contact_solve_full<'py>(
        &self,
        py: Python<'py>,
        q: PyReadonlyArrayDyn<'py, f64>,
        qd: PyReadonlyArrayDyn<'py, f64>,
        qdd: PyReadonlyArrayDyn<'py, f64>,
        feet: Vec<usize>,
        local: (f64, f64),
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
        let m = &self.inner;
        let (q, qd, qdd) = (
            one_state(m, &q, "q")?,
            one_state(m, &qd, "qd")?,
            one_state(m, &qdd, "qdd")?,
        );
        for &b in &feet {
            self.check_body(b)?;
        }
        let point = |b: usize| ContactPoint {
            body: b,
            local: Vec2::new(local.0, local.1),
        };
        let sol = run_detached(py, || {
            let mut data = Data::new(m);
            match feet.as_slice() {
                [b] => solve_single_support_full(m, &mut data, [&q, &qd, &qdd], None, point(*b)),
                [l, r] => solve_double_support(m, &mut data, [&q, &qd, &qdd], None, [point(*l), point(*r)]),
                _ => Err(Error::Config(
                    "feet must list one (SSP) or two (DSP) foot bodies".into(),
                )),
            }
        })?;
        let c: Vec<f64> = sol
            .contacts
            .iter()
            .flat_map(|c| [c.force.x, c.force.y, c.moment, c.point.x, c.point.y])
            .collect();
        let k = sol.contacts.len();
        Ok((array(py, sol.tau, &[m.dof()])?, array(py, c, &[k, 5])?))
    }

    /// The bias `C(q, q̇) + G(q)` at one state: `(dof,)`.
    fn bias_forces<'py>(
        &self,
        py: Python<'py>,
        q: PyReadonlyArrayDyn<'py, f64>,
        qd: PyReadonlyArrayDyn<'py, f64>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let m = &self.inner;
        let (q, qd) = (one_state(m, &q, "q")?, one_state(m, &qd, "qd")?);
        let out = run_detached(py, || Ok(crba::bias_forces(m, &mut Data::new(m), &q, &qd)))?;
        array(py, out, &[m.dof()])
    }

    /// The gravity forces `G(q)` at one configuration: `(dof,)`.
    fn gravity_forces<'py>(
        &self,
        py: Python<'py>,
        q: PyReadonlyArrayDyn<'py, f64>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let m = &self.inner;
        let q = one_state(m, &q, "q")?;
        let out = run_detached(py, || Ok(crba::gravity_forces(m, &mut Data::new(m), &q)))?;
        array(py, out, &[m.dof()])
    }

    fn __repr__(&self) -> String {
        format!(
            "<robowalk._core.Model '{}': {} coordinates, {} bodies, {:.2} kg>",
            self.inner.name,
            self.inner.dof(),
            self.inner.body_count(),
            self.inner.total_mass()
        )
    }
}

impl Model {
    fn check_body(&self, body: usize) -> PyResult<()> {
        if body < self.inner.body_count() {
            Ok(())
        } else {
            Err(config_error(format!(
                "body index {body} out of range ({} bodies)",
                self.inner.body_count()
            )))
        }
    }
}

/// A ground-frame spatial force from a point force (helper for tests and callers).
#[pyfunction]
pub fn point_force_wrench(point: (f64, f64), force: (f64, f64), moment: f64) -> (f64, f64, f64) {
    let f = Force::at_point(Vec2::new(point.0, point.1), Vec2::new(force.0, force.1), moment);
    (f.n, f.f.x, f.f.y)
}
