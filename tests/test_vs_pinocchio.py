"""Our dynamics against Pinocchio's (``pin.rnea``, ``pin.crba``, ...), model for model.

Two ways of building the Pinocchio model, so that both the algorithms and the model
reduction are checked by an independent implementation:

* ``core``: from our own ``_core.Model`` tree (placements, inertias): checks the Rust
  algorithms (RNEA, CRBA, COM, Jacobians) alone.
* ``opensim``: from the ``.osim`` file through **OpenSim's API** (3-D body frames in
  ground at q = 0, full 3-D inertia tensors about the COM, out-of-plane z offsets, one
  Pinocchio body per OpenSim body with the welded talus/calcn/toes appended to the
  ankle joint): checks, in addition, our reading of the file (weld merging, the ideal
  knee, frame conventions). With ``subject01_ideal.osim`` it is also compared with our
  model read from the *spline-knee* ``subject01.osim``: freezing the knee splines at
  knee angle 0 must give exactly the ideal-knee model.

Pinocchio's q is in tree order (pelvis_tx, pelvis_ty, pelvis_tilt, hip_r, ...), ours in
OpenSim's CoordinateSet order: every comparison maps the two by coordinate name.
Pinocchio's joint frames are 3-D; our planar quantities are the z moments and the x, y
forces (every axis is parallel to z and the motion planar, so the out-of-plane offsets
and products of inertia do not enter them).

Tolerance: 1e-8 absolute (N·m, N, kg·m², m, m/s, m/s²) on states with generalized forces
up to ~6e3; achieved ≤ 2e-12 (see ``docs/validation.md``).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

pin = pytest.importorskip("pinocchio")

import robowalk  # noqa: E402
from robowalk import datasets  # noqa: E402

TOL = 1e-8
N_STATES = 300


# --------------------------------------------------------------------------------------
# building Pinocchio models
# --------------------------------------------------------------------------------------
@dataclass
class Case:
    """A Pinocchio model next to ours, with the maps between them."""

    label: str
    ours: robowalk.HumanModel
    pm: object  # pin.Model
    #: ``perm[i]`` = Pinocchio's q index of our coordinate i.
    perm: list[int]
    #: OpenSim body (or frame) name -> (Pinocchio joint id, pose of that frame in the joint)
    frames: dict[str, tuple[int, object]]

    def to_pin(self, x: np.ndarray) -> np.ndarray:
        y = np.zeros(self.pm.nv)
        y[self.perm] = x
        return y

    def from_pin(self, y: np.ndarray) -> np.ndarray:
        return np.asarray(y)[self.perm]


def _rz(angle: float) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _from_core(ours: robowalk.HumanModel) -> tuple[object, dict[str, tuple[int, object]]]:
    """Pinocchio model from our expanded tree (joint i carries body i; base = Px, Py, Rz)."""
    core = ours._core
    pm = pin.Model()
    gx, gy = core.gravity
    pm.gravity = pin.Motion(np.array([gx, gy, 0.0]), np.zeros(3))
    kinds = {"slider_x": pin.JointModelPX, "slider_y": pin.JointModelPY}
    names = core.coordinate_names
    for i, ((parent, x, y, angle), kind, coord, (m, cx, cy, izz)) in enumerate(
        zip(
            core.joint_placements,
            core.joint_kinds,
            core.joint_coordinates,
            core.inertias,
            strict=True,
        )
    ):
        joint = kinds.get(kind, pin.JointModelRZ)()
        placement = pin.SE3(_rz(angle), np.array([x, y, 0.0]))
        jid = pm.addJoint(int(parent) + 1, joint, placement, names[coord])
        assert jid == i + 1
        inertia = pin.Inertia(m, np.array([cx, cy, 0.0]), np.diag([izz, izz, izz]))
        pm.appendBodyToJoint(jid, inertia, pin.SE3.Identity())
    frames = {}
    for name in ours.spec.frames:
        body, x, y, angle = core.frame(name.name)
        frames[name.name] = (body + 1, pin.SE3(_rz(angle), np.array([x, y, 0.0])))
    return pm, frames


def _from_opensim(path) -> tuple[object, dict[str, tuple[int, object]]]:
    """Pinocchio model from the .osim through OpenSim's API (independent of our reader)."""
    osim = pytest.importorskip("opensim")
    osim.Logger.setLevelString("error")
    model = osim.Model(str(path))
    state = model.initSystem()
    for c in model.getCoordinateSet():
        c.setValue(state, 0.0, False)
    model.realizePosition(state)

    def se3(x) -> object:
        r = np.array([[x.R().get(i, j) for j in range(3)] for i in range(3)])
        return pin.SE3(r, np.array([x.p().get(i) for i in range(3)]))

    pm = pin.Model()
    g = model.getGravity()
    pm.gravity = pin.Motion(np.array([g.get(0), g.get(1), g.get(2)]), np.zeros(3))
    frames: dict[str, tuple[int, object]] = {"ground": (0, pin.SE3.Identity())}
    joint_frame = {0: pin.SE3.Identity()}  # Pinocchio joint id -> its frame in ground at q=0
    for joint in model.getJointSet():
        kind = joint.getConcreteClassName()
        parent = joint.getParentFrame().findBaseFrame().getName()
        child = joint.getChildFrame().findBaseFrame().getName()
        body = model.getBodySet().get(child)
        x_child = se3(joint.getChildFrame().getTransformInGround(state))
        x_body = se3(body.getTransformInGround(state))
        pid = frames[parent][0]
        if kind == "WeldJoint":
            jid = pid
        else:
            coords = [joint.get_coordinates(i).getName() for i in range(joint.numCoordinates())]
            placement = joint_frame[pid].inverse() * x_child
            if len(coords) == 3:
                # ground_pelvis: rotation1 = z (pelvis_tilt), translation1/2 = parent x/y
                st_ = osim.CustomJoint.safeDownCast(joint).getSpatialTransform()
                axes = [st_.getTransformAxis(k) for k in (0, 3, 4)]
                assert [a.getCoordinateNamesInArray().get(0) for a in axes] == coords
                assert [[a.getAxis().get(k) for k in range(3)] for a in axes] == [
                    [0, 0, 1],
                    [1, 0, 0],
                    [0, 1, 0],
                ]
                jid = pm.addJoint(pid, pin.JointModelPX(), placement, coords[1])
                jid = pm.addJoint(jid, pin.JointModelPY(), pin.SE3.Identity(), coords[2])
                jid = pm.addJoint(jid, pin.JointModelRZ(), pin.SE3.Identity(), coords[0])
            else:
                assert len(coords) == 1, joint.getName()
                jid = pm.addJoint(pid, pin.JointModelRZ(), placement, coords[0])
            joint_frame[jid] = x_child
        frames[child] = (jid, joint_frame[jid].inverse() * x_body)
        c = body.getMassCenter()
        i6 = body.get_inertia()  # Ixx Iyy Izz Ixy Ixz Iyz about the COM, body axes
        ic = np.array(
            [
                [i6.get(0), i6.get(3), i6.get(4)],
                [i6.get(3), i6.get(1), i6.get(5)],
                [i6.get(4), i6.get(5), i6.get(2)],
            ]
        )
        inertia = pin.Inertia(body.getMass(), np.array([c.get(i) for i in range(3)]), ic)
        pm.appendBodyToJoint(jid, inertia, frames[child][1])
    del frames["ground"]
    return pm, frames


CASES = {
    # label: (builder, file Pinocchio is built from, file our model is read from)
    "core-subject01": ("core", "subject01.osim", "subject01.osim"),
    "core-gait10dof18musc": ("core", "gait10dof18musc.osim", "gait10dof18musc.osim"),
    "opensim-subject01_ideal": ("opensim", "subject01_ideal.osim", "subject01_ideal.osim"),
    "opensim-subject01_ideal-vs-spline-file": (
        "opensim",
        "subject01_ideal.osim",
        "subject01.osim",
    ),
    "opensim-gait10dof18musc_ideal": (
        "opensim",
        "gait10dof18musc_ideal.osim",
        "gait10dof18musc_ideal.osim",
    ),
}


def _make_case(label: str) -> Case:
    builder, pin_file, our_file = CASES[label]
    ours = robowalk.HumanModel.from_osim(datasets.path(our_file), joints="ideal")
    build = _from_core if builder == "core" else _from_opensim
    pm, frames = build(ours if builder == "core" else datasets.path(pin_file))
    names = [pm.names[j] for j in range(pm.njoints)]
    perm = [pm.idx_qs[names.index(c)] for c in ours.coordinate_names]
    assert sorted(perm) == list(range(pm.nq)) and pm.nq == pm.nv == ours.dof
    return Case(label, ours, pm, perm, frames)


@pytest.fixture(scope="module", params=list(CASES))
def case(request) -> Case:
    return _make_case(request.param)


def _pin_fext(c: Case, data, loads: list[robowalk.PointLoad]) -> list:
    """Ground-axes point loads as Pinocchio's fext: per joint, in the joint's LOCAL frame."""
    world = [np.zeros(6) for _ in range(c.pm.njoints)]  # (force, moment about ground origin)
    for load in loads:
        jid = c.frames[load.body][0]
        p = np.array([*np.asarray(load.point, dtype=float), 0.0])
        f = np.array([*np.asarray(load.force, dtype=float), 0.0])
        world[jid][:3] += f
        world[jid][3:] += np.cross(p, f) + np.array([0.0, 0.0, float(load.torque)])
    fext = pin.StdVec_Force()
    for jid, w in enumerate(world):
        fext.append(data.oMi[jid].actInv(pin.Force(w[:3], w[3:])))
    return fext


def _random_loads(c: Case, rng: np.random.Generator, k: int) -> list[robowalk.PointLoad]:
    names = sorted(c.frames)
    return [
        robowalk.PointLoad(
            names[rng.integers(len(names))],
            rng.uniform(-1.5, 1.5, 2),
            rng.uniform(-800.0, 800.0, 2),
            float(rng.uniform(-50.0, 50.0)),
        )
        for _ in range(k)
    ]


def _states(seed: int, n: int = N_STATES):
    rng = np.random.default_rng(seed)
    return (
        rng.uniform(-2.0, 2.0, (n, 10)),
        rng.uniform(-5.0, 5.0, (n, 10)),
        rng.uniform(-50.0, 50.0, (n, 10)),
    )


# --------------------------------------------------------------------------------------
# generalized forces
# --------------------------------------------------------------------------------------
def test_rnea_generalized_forces_equal_pinocchio_rnea_on_random_states(case):
    q, qd, qdd = _states(1)
    ours = case.ours.inverse_dynamics(q, qd, qdd)
    data = case.pm.createData()
    ref = np.array(
        [
            case.from_pin(pin.rnea(case.pm, data, case.to_pin(a), case.to_pin(b), case.to_pin(c)))
            for a, b, c in zip(q, qd, qdd, strict=True)
        ]
    )
    assert np.abs(ref).max() > 1e3  # the states exercise large forces
    assert np.abs(ours - ref).max() <= TOL


def test_rnea_with_external_point_forces_equals_pinocchio_rnea_with_fext(case):
    rng = np.random.default_rng(2)
    q, qd, qdd = _states(3)
    data = case.pm.createData()
    worst = 0.0
    for a, b, c in zip(q, qd, qdd, strict=True):
        loads = _random_loads(case, rng, 3)
        ours = case.ours.inverse_dynamics(a, b, c, loads)
        pa, pb, pc = case.to_pin(a), case.to_pin(b), case.to_pin(c)
        pin.forwardKinematics(case.pm, data, pa)
        ref = case.from_pin(pin.rnea(case.pm, data, pa, pb, pc, _pin_fext(case, data, loads)))
        worst = max(worst, float(np.abs(ours - ref).max()))
    assert worst <= TOL


_vec = arrays(np.float64, 10, elements=st.floats(-3.0, 3.0))


@settings(max_examples=60, deadline=None)
@given(
    q=_vec,
    qd=_vec,
    qdd=_vec,
    body=st.integers(0, 50),
    point=arrays(np.float64, 2, elements=st.floats(-2.0, 2.0)),
    force=arrays(np.float64, 2, elements=st.floats(-1e3, 1e3)),
    torque=st.floats(-100.0, 100.0),
)
def test_rnea_equals_pinocchio_for_any_state_and_point_load(
    case, q, qd, qdd, body, point, force, torque
):
    names = sorted(case.frames)
    loads = [robowalk.PointLoad(names[body % len(names)], point, force, torque)]
    data = case.pm.createData()
    pq = case.to_pin(q)
    pin.forwardKinematics(case.pm, data, pq)
    fext = _pin_fext(case, data, loads)
    ref = case.from_pin(pin.rnea(case.pm, data, pq, case.to_pin(qd), case.to_pin(qdd), fext))
    ours = case.ours.inverse_dynamics(q, qd, qdd, loads)
    assert np.abs(ours - ref).max() <= TOL


# --------------------------------------------------------------------------------------
# equation-of-motion terms
# --------------------------------------------------------------------------------------
def test_mass_matrix_equals_pinocchio_crba(case):
    q, _, _ = _states(4, 100)
    ours = case.ours.mass_matrix(q)
    data = case.pm.createData()
    p = np.asarray(case.perm)
    for k, a in enumerate(q):
        m = np.array(pin.crba(case.pm, data, case.to_pin(a)))
        m = np.triu(m) + np.triu(m, 1).T  # Pinocchio fills the upper triangle
        assert np.abs(ours[k] - m[np.ix_(p, p)]).max() <= TOL
    assert np.allclose(ours, np.transpose(ours, (0, 2, 1)), rtol=0, atol=1e-12)


def test_gravity_forces_equal_pinocchio_generalized_gravity(case):
    q, _, _ = _states(5, 100)
    data = case.pm.createData()
    for a in q:
        ref = case.from_pin(pin.computeGeneralizedGravity(case.pm, data, case.to_pin(a)))
        assert np.abs(case.ours.gravity_forces(a) - ref).max() <= TOL


def test_bias_forces_equal_pinocchio_nonlinear_effects(case):
    q, qd, _ = _states(6, 100)
    data = case.pm.createData()
    for a, b in zip(q, qd, strict=True):
        ref = case.from_pin(pin.nonLinearEffects(case.pm, data, case.to_pin(a), case.to_pin(b)))
        assert np.abs(case.ours.bias_forces(a, b) - ref).max() <= TOL


def test_center_of_mass_position_velocity_acceleration_equal_pinocchio(case):
    q, qd, qdd = _states(7, 100)
    ours = case.ours.center_of_mass(q, qd, qdd)
    data = case.pm.createData()
    for k, (a, b, c) in enumerate(zip(q, qd, qdd, strict=True)):
        pin.centerOfMass(case.pm, data, case.to_pin(a), case.to_pin(b), case.to_pin(c))
        ref = np.concatenate([data.com[0][:2], data.vcom[0][:2], data.acom[0][:2]])
        assert np.abs(ours[k] - ref).max() <= TOL
    assert ours.shape == (100, 6)
    assert pin.computeTotalMass(case.pm) == pytest.approx(case.ours.total_mass, rel=1e-14)


# --------------------------------------------------------------------------------------
# kinematics of body-fixed points
# --------------------------------------------------------------------------------------
def _pin_point(case: Case, data, body: str, local: np.ndarray) -> np.ndarray:
    """Position, velocity, classical acceleration (ground x, y) of a point of ``body``."""
    jid, x = case.frames[body]
    p = x.act(np.array([local[0], local[1], 0.0]))  # in the joint frame
    v, a, m = data.v[jid], data.a[jid], data.oMi[jid]
    vp = v.linear + np.cross(v.angular, p)
    ap = a.linear + np.cross(a.angular, p) + np.cross(v.angular, vp)
    return np.concatenate(
        [(m.translation + m.rotation @ p)[:2], (m.rotation @ vp)[:2], (m.rotation @ ap)[:2]]
    )


def test_point_kinematics_and_jacobian_equal_pinocchio(case):
    rng = np.random.default_rng(8)
    q, qd, qdd = _states(9, 60)
    data = case.pm.createData()
    names = sorted(case.frames)
    for a, b, c in zip(q, qd, qdd, strict=True):
        body = names[rng.integers(len(names))]
        local = rng.uniform(-0.3, 0.3, 2)
        pa = case.to_pin(a)
        pin.forwardKinematics(case.pm, data, pa, case.to_pin(b), case.to_pin(c))
        ref = _pin_point(case, data, body, local)
        ours = case.ours.point_kinematics(body, local, a, b, c)
        assert np.abs(ours - ref).max() <= TOL
        # Jacobian: Pinocchio's joint Jacobian shifted to the point
        pin.computeJointJacobians(case.pm, data, pa)
        jid = case.frames[body][0]
        jac = pin.getJointJacobian(case.pm, data, jid, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
        r = ref[:2] - data.oMi[jid].translation[:2]
        jp = jac[:2] + np.outer([-r[1], r[0]], jac[5])  # v + ω × r, planar
        assert np.abs(case.ours.point_jacobian(body, local, a) - jp[:, case.perm]).max() <= TOL


def test_body_frame_poses_equal_pinocchio(case):
    q, _, _ = _states(10, 50)
    data = case.pm.createData()
    poses = case.ours.body_poses(q)
    for k, a in enumerate(q):
        pin.forwardKinematics(case.pm, data, case.to_pin(a))
        for body, (pose) in poses.items():
            jid, x = case.frames[body]
            m = data.oMi[jid] * x
            assert np.abs(m.translation[:2] - pose[k, :2]).max() <= TOL, body
            angle = np.arctan2(m.rotation[1, 0], m.rotation[0, 0])
            assert abs(np.angle(np.exp(1j * (angle - pose[k, 2])))) <= TOL, body


# --------------------------------------------------------------------------------------
# speed (reported in docs/validation.md, not asserted)
# --------------------------------------------------------------------------------------
def _best(f, repeats: int = 5) -> float:
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        f()
        times.append(time.perf_counter() - t0)
    return min(times)


def test_batch_rnea_equals_a_loop_of_pinocchio_rnea_and_report_timing(capsys):
    """One state at a time from Python and a batch of 10 000 states; prints µs per state."""
    case = _make_case("core-subject01")
    n, k = 10_000, 2_000
    q, qd, qdd = _states(11, n)
    pq, pqd, pqdd = (np.array([case.to_pin(r) for r in x]) for x in (q, qd, qdd))
    data = case.pm.createData()
    core, api = case.ours._core, case.ours
    single = [x[:, None, :] for x in (q, qd, qdd)]
    t_pin = _best(lambda: [pin.rnea(case.pm, data, pq[i], pqd[i], pqdd[i]) for i in range(k)]) / k
    t_api = _best(lambda: [api.inverse_dynamics(q[i], qd[i], qdd[i]) for i in range(k)]) / k
    t_core = _best(lambda: [core.inverse_dynamics(*(s[i] for s in single)) for i in range(k)]) / k
    t_batch = _best(lambda: core.inverse_dynamics(q, qd, qdd)) / n
    batch, _ = core.inverse_dynamics(q, qd, qdd)
    ref = np.array([pin.rnea(case.pm, data, pq[i], pqd[i], pqdd[i]) for i in range(n)])
    assert np.abs(batch - ref[:, case.perm]).max() <= TOL
    with capsys.disabled():
        print(
            f"\n[timing] per state: pin.rnea (Python loop) {t_pin * 1e6:.2f} µs; "
            f"HumanModel.inverse_dynamics (one state) {t_api * 1e6:.2f} µs; "
            f"_core.Model.inverse_dynamics (one state) {t_core * 1e6:.2f} µs; "
            f"_core batch of {n} {t_batch * 1e6:.3f} µs "
            f"(pin loop / batch = {t_pin / t_batch:.1f}×)"
        )


# -- the 3D model's nodes against Pinocchio --------------------------------------------


@pytest.mark.parametrize("name", ["gait2354", "hamner2010"])
def test_exact_model_nodes_give_pinocchios_rnea(name):
    """Our 3D tree (docs/model.md §16.3) exported node by node to Pinocchio: Pinocchio's
    rnea on the nodes' displacements, folded by f′, is our inverse dynamics (these models'
    CustomJoints give each rotation its own coordinate, so Simbody's term is zero)."""
    from pinocchio_tree import pinocchio_inverse_dynamics, pinocchio_tree

    paths = {
        "gait2354": robowalk.datasets.WALK3D_MODEL,
        "hamner2010": Path(__file__).parent
        / "data"
        / "opensim3d"
        / "FullBodyModel_Hamner2010_v2_0.osim",
    }
    model = robowalk.ExactModel.from_osim(paths[name])
    pm, coords = pinocchio_tree(model)
    rng = np.random.default_rng(7)
    for _ in range(10):
        q, qd, qdd = (rng.uniform(-1, 1, model.dof) * s for s in (1.0, 3.0, 8.0))
        ours = model.inverse_dynamics(q, qd, qdd)
        theirs = pinocchio_inverse_dynamics(model, pm, coords, q, qd, qdd)
        np.testing.assert_allclose(ours, theirs, rtol=0, atol=1e-10 * (1 + np.abs(theirs).max()))
