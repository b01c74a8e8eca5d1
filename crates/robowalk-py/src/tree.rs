//! `_core.Tree`: the 3D human model (OpenSim's exact joints) and its batched algorithms.

use numpy::{PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::prelude::*;
use robowalk_core::spatial3::{Mat3, Pose, Vec3};
use robowalk_core::tree::batch;
use robowalk_core::tree::kinematics::{body_pose, point_jacobian, point_kinematics, update_kinematics};
use robowalk_core::tree::{
    AxisKind, AxisSpec, BodyForces, BodySpec, Function, JointSpec, NaturalSpline, SimmSpline, TreeData,
    TreeModel, TreeSpec,
};
use robowalk_core::Error;

use crate::convert::{
    array, dict_struct, expect_shape, flat, run_detached, state_shape, to_py_err, StateShape,
};

/// A 3D model built from a spec dict (see `robowalk.tree_spec`).
#[pyclass(module = "robowalk._core", frozen)]
pub struct Tree {
    pub inner: TreeModel,
    /// Work buffers for calls on a few states (building them costs about an RNEA); a
    /// call that finds them taken (another thread) builds its own.
    scratch: std::sync::Mutex<TreeData>,
}

/// Up to this many states, `inverse_dynamics` runs on the calling thread with
/// [`Tree::scratch`] instead of the batch's per-chunk buffers.
const FEW_STATES: usize = 4;

dict_struct! {
    /// A function of one coordinate: `kind` is constant, linear, simmspline, gcvspline
    /// (with `half_order`) or polynomial; `scales` the factors of enclosing MultiplierFunctions, innermost first.
    struct FunctionDict ("function field", Error::Model) {
        kind: String,
        value: Option<f64>,
        slope: Option<f64>,
        intercept: Option<f64>,
        x: Option<Vec<f64>>,
        y: Option<Vec<f64>>,
        coefficients: Option<Vec<f64>>,
        scales: Option<Vec<f64>>,
        half_order: Option<usize>,
    }
}

dict_struct! {
    /// One axis of a SpatialTransform (`coordinate` −1: none).
    struct AxisDict ("axis field", Error::Model) {
        kind: String,
        axis: [f64; 3],
        coordinate: i64,
        function: FunctionDict,
    }
}

dict_struct! {
    /// A body: mass, COM, `Ixx Iyy Izz Ixy Ixz Iyz` about the COM.
    struct TreeBodyDict ("body field", Error::Model) {
        name: String,
        mass: f64,
        com: [f64; 3],
        inertia: [f64; 6],
    }
}

dict_struct! {
    /// A joint: frames as 12 numbers (rotation row-major, then translation).
    struct TreeJointDict ("joint field", Error::Model) {
        name: String,
        parent: i64,
        child: usize,
        parent_frame: Vec<f64>,
        child_frame: Vec<f64>,
        axes: Vec<AxisDict>,
        custom: bool,
        angular_speeds: Option<bool>,
    }
}

dict_struct! {
    /// `robowalk.tree_spec.TreeSpec` as a dict; `source`, `notes`, `coordinate_kinds`
    /// and `output_order` are informational.
    struct TreeDict ("model field", Error::Model) {
        name: String,
        gravity: [f64; 3],
        coordinates: Vec<String>,
        bodies: Vec<TreeBodyDict>,
        joints: Vec<TreeJointDict>,
        #[allow(dead_code)]
        source: Option<String>,
        #[allow(dead_code)]
        notes: Option<Vec<String>>,
        #[allow(dead_code)]
        coordinate_kinds: Option<Vec<String>>,
        #[allow(dead_code)]
        output_order: Option<Vec<String>>,
    }
}

fn model_error(message: String) -> PyErr {
    to_py_err(Error::Model(message))
}

fn pose_of(v: &[f64], what: &str) -> PyResult<Pose> {
    if v.len() != 12 {
        return Err(model_error(format!(
            "{what}: expected 12 numbers (rotation, translation), got {}",
            v.len()
        )));
    }
    let r = Mat3::from_row_slice(&v[..9]);
    Ok(Pose::new(r, Vec3::new(v[9], v[10], v[11])))
}

impl FunctionDict {
    fn function(self, what: &str) -> PyResult<Function> {
        let need = |v: Option<f64>, key: &str| {
            v.ok_or_else(|| model_error(format!("{what}: a {} function needs '{key}'", self.kind)))
        };
        let base = match self.kind.as_str() {
            "constant" => Function::Constant(need(self.value, "value")?),
            "linear" => Function::Linear {
                slope: need(self.slope, "slope")?,
                intercept: need(self.intercept, "intercept")?,
            },
            "simmspline" => {
                let (Some(x), Some(y)) = (self.x.clone(), self.y.clone()) else {
                    return Err(model_error(format!("{what}: a simmspline needs 'x' and 'y'")));
                };
                Function::Spline(SimmSpline::new(x, y).map_err(|e| model_error(format!("{what}: {e}")))?)
            }
            "gcvspline" => {
                let (Some(x), Some(y)) = (self.x.clone(), self.y.clone()) else {
                    return Err(model_error(format!("{what}: a gcvspline needs 'x' and 'y'")));
                };
                let m = self.half_order.unwrap_or(3);
                Function::Natural(NaturalSpline::new(x, y, m).map_err(|e| model_error(format!("{what}: {e}")))?)
            }
            "polynomial" => Function::Polynomial(
                self.coefficients
                    .clone()
                    .ok_or_else(|| model_error(format!("{what}: a polynomial needs 'coefficients'")))?,
            ),
            other => {
                return Err(model_error(format!(
                    "{what}: unknown function kind '{other}' (constant, linear, simmspline, gcvspline, polynomial)"
                )))
            }
        };
        let mut f = base;
        for scale in self.scales.unwrap_or_default() {
            f = Function::Multiplier {
                scale,
                inner: Box::new(f),
            };
        }
        Ok(f)
    }
}

impl TreeDict {
    fn spec(self) -> PyResult<TreeSpec> {
        let bodies = self
            .bodies
            .into_iter()
            .map(|b| BodySpec {
                name: b.name,
                mass: b.mass,
                com: b.com,
                inertia: b.inertia,
            })
            .collect();
        let mut joints = Vec::with_capacity(self.joints.len());
        for j in self.joints {
            let what = format!("joint '{}'", j.name);
            let mut axes = Vec::with_capacity(j.axes.len());
            for a in j.axes {
                let kind = match a.kind.as_str() {
                    "rotation" => AxisKind::Rotation,
                    "translation" => AxisKind::Translation,
                    k => {
                        return Err(model_error(format!(
                            "{what}: axis kind '{k}' (rotation, translation)"
                        )))
                    }
                };
                axes.push(AxisSpec {
                    kind,
                    axis: a.axis,
                    coordinate: usize::try_from(a.coordinate).ok(),
                    function: a.function.function(&what)?,
                });
            }
            joints.push(JointSpec {
                parent_frame: pose_of(&j.parent_frame, &what)?,
                child_frame: pose_of(&j.child_frame, &what)?,
                name: j.name,
                parent: usize::try_from(j.parent).ok(),
                child: j.child,
                axes,
                custom: j.custom,
                angular_speeds: j.angular_speeds.unwrap_or(false),
            });
        }
        Ok(TreeSpec {
            name: self.name,
            gravity: self.gravity,
            coordinates: self.coordinates,
            bodies,
            joints,
        })
    }
}

/// `(q, q̇, q̈, shape)`: a trial's states as flat slices and their shape ([`state_shape`]).
type StateSlices<'a> = (&'a [f64], &'a [f64], &'a [f64], StateShape);

impl Tree {
    fn states<'a>(
        &self,
        q: &'a PyReadonlyArrayDyn<'_, f64>,
        qd: &'a PyReadonlyArrayDyn<'_, f64>,
        qdd: &'a PyReadonlyArrayDyn<'_, f64>,
    ) -> PyResult<StateSlices<'a>> {
        let shape = state_shape([(q, "q"), (qd, "qd"), (qdd, "qdd")], self.inner.dof())?;
        let n = shape.n;
        for (a, name) in [(qd, "qd"), (qdd, "qdd")] {
            let rows = if shape.one { 1 } else { a.shape()[0] };
            if rows != n {
                return Err(to_py_err(Error::Gait(format!(
                    "{name} has {rows} rows but q has {n}"
                ))));
            }
        }
        Ok((flat(q, "q")?, flat(qd, "qd")?, flat(qdd, "qdd")?, shape))
    }

    /// `(n, body_count, 6)` loads (checked) as the core's body forces, or None.
    fn loads(
        &self,
        loads: Option<&PyReadonlyArrayDyn<'_, f64>>,
        n: usize,
    ) -> PyResult<Option<Vec<BodyForces>>> {
        let Some(l) = loads else { return Ok(None) };
        let m = &self.inner;
        expect_shape(l, "loads", &[Some(n), Some(m.body_count()), Some(6)])?;
        batch::loads_from_rows(m, flat(l, "loads")?, n)
            .map(Some)
            .map_err(to_py_err)
    }

    fn check_body(&self, body: usize) -> PyResult<()> {
        if body < self.inner.body_count() {
            return Ok(());
        }
        Err(to_py_err(Error::Config(format!(
            "body index {body} out of range (the model has {} bodies)",
            self.inner.body_count()
        ))))
    }
}

#[pymethods]
impl Tree {
    #[new]
    fn new(spec: TreeDict) -> PyResult<Self> {
        let inner = TreeModel::new(&spec.spec()?).map_err(to_py_err)?;
        let scratch = std::sync::Mutex::new(TreeData::new(&inner));
        Ok(Tree { inner, scratch })
    }

    #[getter]
    fn name(&self) -> String {
        self.inner.name.clone()
    }

    #[getter]
    fn coordinate_names(&self) -> Vec<String> {
        self.inner.coordinates.clone()
    }

    #[getter]
    fn body_names(&self) -> Vec<String> {
        self.inner.bodies.iter().map(|b| b.name.clone()).collect()
    }

    #[getter]
    fn joint_names(&self) -> Vec<String> {
        self.inner.joints.clone()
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
    fn node_count(&self) -> usize {
        self.inner.nodes.len()
    }

    #[getter]
    fn total_mass(&self) -> f64 {
        self.inner.total_mass()
    }

    /// The ground joint's coordinates the contact solve balances (six, or a planar
    /// base's three); an error naming the joint for any other base.
    fn base_coordinates(&self) -> PyResult<Vec<usize>> {
        robowalk_core::tree::contact::base_coordinates(&self.inner).map_err(to_py_err)
    }

    #[getter]
    fn gravity(&self) -> (f64, f64, f64) {
        let g = self.inner.gravity;
        (g.x, g.y, g.z)
    }

    /// Generalized forces `(n, dof)`; `loads`: `(n, body_count, 6)` ground-frame spatial
    /// forces `(moment about the ground origin, force)`. One state may come as `(dof,)`
    /// arrays (loads `(1, body_count, 6)`); the result is then `(dof,)`.
    #[pyo3(signature = (q, qd, qdd, loads=None))]
    fn inverse_dynamics<'py>(
        &self,
        py: Python<'py>,
        q: PyReadonlyArrayDyn<'py, f64>,
        qd: PyReadonlyArrayDyn<'py, f64>,
        qdd: PyReadonlyArrayDyn<'py, f64>,
        loads: Option<PyReadonlyArrayDyn<'py, f64>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let m = &self.inner;
        let (q, qd, qdd, shape) = self.states(&q, &qd, &qdd)?;
        let n = shape.n;
        // The loads are read in place (no per-sample copy into the core's BodyForces).
        let rows = match loads.as_ref() {
            None => None,
            Some(l) => {
                expect_shape(l, "loads", &[Some(n), Some(m.body_count()), Some(6)])?;
                Some(flat(l, "loads")?)
            }
        };
        let scratch = if n <= FEW_STATES {
            self.scratch.try_lock().ok()
        } else {
            None
        };
        let tau = match scratch {
            Some(mut data) => {
                let data = &mut *data;
                run_detached(py, || {
                    batch::inverse_dynamics_rows_in(m, data, [q, qd, qdd], rows)
                })?
            }
            None => run_detached(py, || batch::inverse_dynamics_rows(m, [q, qd, qdd], rows))?,
        };
        array(py, tau, &shape.of(&[m.dof()]))
    }

    /// Each joint's reaction on its child per sample: `(n, joints, 6)` = moment about the
    /// child body's origin and force, ground axes; `loads` as for `inverse_dynamics`.
    #[pyo3(signature = (q, qd, qdd, loads=None))]
    fn joint_reactions<'py>(
        &self,
        py: Python<'py>,
        q: PyReadonlyArrayDyn<'py, f64>,
        qd: PyReadonlyArrayDyn<'py, f64>,
        qdd: PyReadonlyArrayDyn<'py, f64>,
        loads: Option<PyReadonlyArrayDyn<'py, f64>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let m = &self.inner;
        let (q, qd, qdd, shape) = self.states(&q, &qd, &qdd)?;
        let n = shape.n;
        let loads = self.loads(loads.as_ref(), n)?;
        let out = run_detached(py, || batch::reactions(m, q, qd, qdd, loads.as_deref()))?;
        array(py, out, &[n, m.joints.len(), 6])
    }

    /// The ground contact solved from the dynamics (docs/model.md §16.9): `contact`
    /// `(n,)` uint8 per sample says which of `feet` (two body indices) touch the ground
    /// (1 the first, 2 the second, 3 both, 0 none). Returns `(tau, wrenches)`: the
    /// generalized forces with the contact applied `(n, dof)` (base rows ≈ 0 where a
    /// foot is down) and each foot's wrench `(n, 2, 6)` (moment about the foot's origin,
    /// force; ground axes; zeros off the ground).
    #[pyo3(signature = (q, qd, qdd, feet, contact, loads=None))]
    #[allow(clippy::too_many_arguments)]
    fn contact_solve<'py>(
        &self,
        py: Python<'py>,
        q: PyReadonlyArrayDyn<'py, f64>,
        qd: PyReadonlyArrayDyn<'py, f64>,
        qdd: PyReadonlyArrayDyn<'py, f64>,
        feet: (usize, usize),
        contact: Vec<u8>,
        loads: Option<PyReadonlyArrayDyn<'py, f64>>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
        let m = &self.inner;
        let (q, qd, qdd, shape) = self.states(&q, &qd, &qdd)?;
        let n = shape.n;
        let loads = self.loads(loads.as_ref(), n)?;
        let rows = run_detached(py, || {
            batch::contacts(m, [q, qd, qdd], loads.as_deref(), [feet.0, feet.1], &contact)
        })?;
        let (dof, width) = (m.dof(), m.dof() + 12);
        let mut tau = Vec::with_capacity(n * dof);
        let mut wrenches = Vec::with_capacity(n * 12);
        for row in rows.chunks_exact(width) {
            tau.extend_from_slice(&row[..dof]);
            wrenches.extend_from_slice(&row[dof..]);
        }
        Ok((array(py, tau, &[n, dof])?, array(py, wrenches, &[n, 2, 6])?))
    }

    /// `M(q)` per sample: `(n, dof, dof)`.
    fn mass_matrix<'py>(
        &self,
        py: Python<'py>,
        q: PyReadonlyArrayDyn<'py, f64>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let m = &self.inner;
        expect_shape(&q, "q", &[None, Some(m.dof())])?;
        let (qs, n) = (flat(&q, "q")?, q.shape()[0]);
        let out = run_detached(py, || batch::mass_matrices(m, qs))?;
        array(py, out, &[n, m.dof(), m.dof()])
    }

    /// Whole-body COM position, velocity and acceleration per sample: `(n, 3, 3)`.
    fn center_of_mass<'py>(
        &self,
        py: Python<'py>,
        q: PyReadonlyArrayDyn<'py, f64>,
        qd: PyReadonlyArrayDyn<'py, f64>,
        qdd: PyReadonlyArrayDyn<'py, f64>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let m = &self.inner;
        let (q, qd, qdd, shape) = self.states(&q, &qd, &qdd)?;
        let n = shape.n;
        let out = run_detached(py, || batch::centers_of_mass(m, q, qd, qdd))?;
        array(py, out, &[n, 3, 3])
    }

    /// Every body's pose in ground per sample: `(n, body_count, 4, 4)` homogeneous.
    fn body_poses<'py>(
        &self,
        py: Python<'py>,
        q: PyReadonlyArrayDyn<'py, f64>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let m = &self.inner;
        expect_shape(&q, "q", &[None, Some(m.dof())])?;
        let (qs, n) = (flat(&q, "q")?, q.shape()[0]);
        let dof = m.dof();
        let out = run_detached(py, || {
            batch::check_states(m, "q", qs)?;
            let zeros = vec![0.0; dof];
            let mut data = TreeData::new(m);
            let mut out = Vec::with_capacity(n * m.body_count() * 16);
            for k in 0..n {
                update_kinematics(m, &mut data, &qs[k * dof..(k + 1) * dof], &zeros, &zeros);
                for b in 0..m.body_count() {
                    let p = body_pose(m, &data, b);
                    for r in 0..3 {
                        out.extend([p.r[(r, 0)], p.r[(r, 1)], p.r[(r, 2)], p.p[r]]);
                    }
                    out.extend([0.0, 0.0, 0.0, 1.0]);
                }
            }
            Ok(out)
        })?;
        array(py, out, &[n, m.body_count(), 4, 4])
    }

    /// Position, velocity and acceleration in ground of the point `local` of `body`:
    /// `(n, 3, 3)`.
    fn point_kinematics<'py>(
        &self,
        py: Python<'py>,
        q: PyReadonlyArrayDyn<'py, f64>,
        qd: PyReadonlyArrayDyn<'py, f64>,
        qdd: PyReadonlyArrayDyn<'py, f64>,
        body: usize,
        local: (f64, f64, f64),
    ) -> PyResult<Bound<'py, PyAny>> {
        self.check_body(body)?;
        let m = &self.inner;
        let (q, qd, qdd, shape) = self.states(&q, &qd, &qdd)?;
        let n = shape.n;
        let x = Vec3::new(local.0, local.1, local.2);
        let dof = m.dof();
        let out = run_detached(py, || {
            batch::check_states(m, "q", q)?;
            let mut data = TreeData::new(m);
            let mut out: Vec<f64> = Vec::with_capacity(n * 9);
            for k in 0..n {
                let r = k * dof..(k + 1) * dof;
                update_kinematics(m, &mut data, &q[r.clone()], &qd[r.clone()], &qdd[r]);
                for v in point_kinematics(m, &data, body, &x) {
                    out.extend(v.iter());
                }
            }
            Ok(out)
        })?;
        array(py, out, &[n, 3, 3])
    }

    /// The `(3, dof)` Jacobian of the ground velocity of the point `local` of `body` at
    /// one configuration `q` `(dof,)`.
    fn point_jacobian<'py>(
        &self,
        py: Python<'py>,
        q: PyReadonlyArrayDyn<'py, f64>,
        body: usize,
        local: (f64, f64, f64),
    ) -> PyResult<Bound<'py, PyAny>> {
        self.check_body(body)?;
        let m = &self.inner;
        expect_shape(&q, "q", &[Some(m.dof())])?;
        let qs = flat(&q, "q")?;
        let x = Vec3::new(local.0, local.1, local.2);
        let out = run_detached(py, || {
            batch::check_states(m, "q", qs)?;
            let zeros = vec![0.0; m.dof()];
            let mut data = TreeData::new(m);
            update_kinematics(m, &mut data, qs, &zeros, &zeros);
            let mut jac = vec![0.0; 3 * m.dof()];
            point_jacobian(m, &data, qs, body, &x, &mut jac);
            Ok(jac)
        })?;
        array(py, out, &[3, m.dof()])
    }

    /// The expanded nodes: `(parent or −1, joint frame in the parent node (12 numbers),
    /// "rotation" | "translation", unit axis, coordinate, mass, first moment (3),
    /// rotational inertia about the node origin (9, row-major))`.
    #[allow(clippy::type_complexity)]
    fn nodes(
        &self,
    ) -> Vec<(
        i64,
        Vec<f64>,
        &'static str,
        (f64, f64, f64),
        usize,
        f64,
        Vec<f64>,
        Vec<f64>,
    )> {
        self.inner
            .nodes
            .iter()
            .map(|n| {
                let t = &n.tree;
                let mut pose: Vec<f64> = (0..3)
                    .flat_map(|r| (0..3).map(move |c| (r, c)))
                    .map(|(r, c)| t.r[(r, c)])
                    .collect();
                pose.extend(t.p.iter());
                let kind = match n.kind {
                    AxisKind::Rotation => "rotation",
                    AxisKind::Translation => "translation",
                };
                let i = &n.inertia;
                let rot: Vec<f64> = (0..3)
                    .flat_map(|r| (0..3).map(move |c| (r, c)))
                    .map(|(r, c)| i.i[(r, c)])
                    .collect();
                (
                    n.parent.map_or(-1, |p| p as i64),
                    pose,
                    kind,
                    (n.axis.x, n.axis.y, n.axis.z),
                    n.coordinate,
                    i.m,
                    i.h.iter().copied().collect(),
                    rot,
                )
            })
            .collect()
    }

    /// Each node's displacement, rate and acceleration `(n, nodes, 3)` = `(d, ḋ, d̈)` and
    /// the slopes `f′(q)` `(n, nodes)`.
    fn node_motion<'py>(
        &self,
        py: Python<'py>,
        q: PyReadonlyArrayDyn<'py, f64>,
        qd: PyReadonlyArrayDyn<'py, f64>,
        qdd: PyReadonlyArrayDyn<'py, f64>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
        let m = &self.inner;
        let (q, qd, qdd, shape) = self.states(&q, &qd, &qdd)?;
        let n = shape.n;
        let dof = m.dof();
        let nn = m.nodes.len();
        let (motion, slopes) = run_detached(py, || {
            batch::check_states(m, "q", q)?;
            let mut motion = Vec::with_capacity(n * nn * 3);
            let mut slopes = Vec::with_capacity(n * nn);
            for k in 0..n {
                for node in &m.nodes {
                    let c = k * dof + node.coordinate;
                    let (d, d1, d2) = node.function.eval(q[c]);
                    motion.extend([d, d1 * qd[c], d1 * qdd[c] + d2 * qd[c] * qd[c]]);
                    slopes.push(d1);
                }
            }
            Ok((motion, slopes))
        })?;
        Ok((array(py, motion, &[n, nn, 3])?, array(py, slopes, &[n, nn])?))
    }

    fn __repr__(&self) -> String {
        format!(
            "Tree('{}': {} coordinates, {} bodies, {} nodes, {:.3} kg)",
            self.inner.name,
            self.inner.dof(),
            self.inner.body_count(),
            self.inner.nodes.len(),
            self.inner.total_mass()
        )
    }
}
