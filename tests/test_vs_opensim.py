"""Our dynamics and kinematics against OpenSim 4.6 itself, on exactly our models.

``gait10dof18musc_ideal.osim`` and ``subject01_ideal.osim`` are the bundled models with
their knee centres written as constants, so OpenSim runs the very model we run (they have
no forces: gravity is the only model force). The reference for generalized forces is
``InverseDynamicsSolver(model).solve(state, udot)``.

External point forces in OpenSim: the bindings do not expose the system's rigid-body force
vector, so ``solve(state, udot)`` (all model forces, i.e. gravity) is combined with the
4-argument overload ``solve(state, udot, appliedMobilityForces, appliedBodyForces)``,
which computes ``M u̇ + C − applied`` without any model force. It is linear in the
applied forces, so ``solve(s, u̇) + solve(s, u̇, 0, F) − solve(s, u̇, 0, 0)`` is the ID
with gravity and the body forces ``F``. ``F`` is a ``VectorOfSpatialVec`` indexed by
MobilizedBodyIndex (ground = 0), each entry ``(moment about the body origin, force)``
in ground axes, i.e. Simbody's ``addInStationForce`` done by hand: moment
``(p − o) × f`` for a force ``f`` at ground point ``p`` on a body with origin ``o``.
(The end-to-end test in ``test_inverse_dynamics.py`` applies the measured GRF through
OpenSim's own ``ExternalForce`` objects instead.)

Order: ``solve()`` answers in Simbody's mobility order (pelvis ×3, hip_r, hip_l,
lumbar, knee_r, knee_l, ankle_r, ankle_l), not in CoordinateSet order. The map is found
by setting one coordinate's speed at a time and seeing which entry of the state's u
moves, and cross-checked with (MobilizedBodyIndex, mobilizer q index).

Station accelerations for a *given* u̇ (OpenSim's ``findStationAccelerationInGround``
needs a forward-dynamics acceleration stage): Simbody's station Jacobian,
``a = J u̇ + J̇ u`` (``multiplyByStationJacobian`` + ``calcBiasForStationJacobian``).

Joint reactions: OpenSim reports them only after forward dynamics
(``Joint.calcReactionOnChildExpressedInGround`` at the Acceleration stage). So a copy of
each model gets a constant ``PrescribedForce`` on the right heel, OpenSim integrates
nothing but computes u̇ at random (q, q̇) (no actuators: free motion under gravity and
that load), and our RNEA fed with that u̇ and the same load must need zero generalized
force and give OpenSim's reaction at every joint; the same states check
``findStationAccelerationInGround`` and ``calcMassCenterAcceleration`` directly.

Tolerance 1e-8 (N·m, N, m, m/s, m/s²); achieved ≤ 3e-12 (``docs/validation.md``).
"""

from __future__ import annotations

import re

import numpy as np
import pytest

osim = pytest.importorskip("opensim")

import robowalk  # noqa: E402
from robowalk import datasets  # noqa: E402

osim.Logger.setLevelString("error")

TOL = 1e-8
MODELS = ("subject01_ideal.osim", "gait10dof18musc_ideal.osim")
#: docs/model.md §1's statement of Simbody's mobility order for these models.
MOBILITY_ORDER = (
    "pelvis_tilt",
    "pelvis_tx",
    "pelvis_ty",
    "hip_flexion_r",
    "hip_flexion_l",
    "lumbar_extension",
    "knee_angle_r",
    "knee_angle_l",
    "ankle_angle_r",
    "ankle_angle_l",
)


#: A constant load for the forward-dynamics tests: force (ground axes, N) at a point of
#: calcn_r (its own frame, m), plus a free moment about z (N·m).
SUPPORT = {"body": "calcn_r", "force": (-120.0, 650.0), "point": (0.12, -0.01), "torque": 9.0}


def _prescribed_support(model) -> object:
    force = osim.PrescribedForce("support", model.getBodySet().get(SUPPORT["body"]))
    force.setForceIsInGlobalFrame(True)
    force.setPointIsInGlobalFrame(False)
    force.setForceFunctions(*(osim.Constant(v) for v in (*SUPPORT["force"], 0.0)))
    force.setPointFunctions(*(osim.Constant(v) for v in (*SUPPORT["point"], 0.0)))
    force.setTorqueFunctions(*(osim.Constant(v) for v in (0.0, 0.0, SUPPORT["torque"])))
    return force


def _v3(v) -> np.ndarray:
    return np.array([v.get(0), v.get(1), v.get(2)])


class Rig:
    """An OpenSim model with its state and solver, driven in our coordinate order."""

    def __init__(self, path, support: bool = False):
        self.ours = robowalk.HumanModel.from_osim(path, joints="ideal")
        self.model = osim.Model(str(path))
        if support:  # a constant OpenSim PrescribedForce on the right heel (see SUPPORT)
            self.model.addForce(_prescribed_support(self.model))
        self.state = self.model.initSystem()
        self.coords = self.model.getCoordinateSet()
        self.names = tuple(self.coords.get(i).getName() for i in range(self.coords.getSize()))
        self.n = len(self.names)
        self.bodies = {b.getName(): b for b in self.model.getBodySet()}
        self.solver = osim.InverseDynamicsSolver(self.model)
        self.matter = self.model.getMatterSubsystem()
        self.n_mobod = self.model.getNumBodies() + 1  # + ground
        self.u_index = self._probe_u_index()

    def _probe_u_index(self) -> list[int]:
        """``u_index[i]``: where coordinate i's speed sits in the state's u (and in solve())."""
        out = []
        for name in self.names:
            for other in self.names:
                self.coords.get(other).setSpeedValue(self.state, 0.0)
            self.coords.get(name).setSpeedValue(self.state, 1.0)
            u = np.array([self.state.getU().get(i) for i in range(self.state.getNU())])
            (hit,) = np.flatnonzero(u)
            out.append(int(hit))
        return out

    def set_state(self, q, qd) -> None:
        for j, name in enumerate(self.names):
            c = self.coords.get(name)
            c.setValue(self.state, float(q[j]), False)
            c.setSpeedValue(self.state, float(qd[j]))
        self.model.realizeVelocity(self.state)

    def udot(self, qdd) -> object:
        v = osim.Vector(self.n, 0.0)
        for j in range(self.n):
            v.set(self.u_index[j], float(qdd[j]))
        return v

    def _ours_order(self, v) -> np.ndarray:
        return np.array([v.get(self.u_index[j]) for j in range(self.n)])

    def body_forces(self, loads: list[tuple[str, np.ndarray, np.ndarray, float]]) -> object:
        """Point loads (body, ground point, ground force, free moment) as Simbody body forces."""
        acc = np.zeros((self.n_mobod, 6))
        for body, p, f, torque in loads:
            b = self.bodies[body]
            r = np.array([p[0], p[1], 0.0]) - _v3(b.getPositionInGround(self.state))
            f3 = np.array([f[0], f[1], 0.0])
            k = int(b.getMobilizedBodyIndex())
            acc[k, :3] += np.cross(r, f3) + np.array([0.0, 0.0, torque])
            acc[k, 3:] += f3
        out = osim.VectorOfSpatialVec(self.n_mobod, osim.SpatialVec(osim.Vec3(0), osim.Vec3(0)))
        for k, row in enumerate(acc):
            out.set(k, osim.SpatialVec(osim.Vec3(*row[:3]), osim.Vec3(*row[3:])))
        return out

    def solve(self, q, qd, qdd, loads=()) -> np.ndarray:
        """OpenSim's generalized forces (gravity + point loads), our coordinate order."""
        self.set_state(q, qd)
        udot = self.udot(qdd)
        tau = self._ours_order(self.solver.solve(self.state, udot))
        if loads:
            zero = osim.Vector(self.n, 0.0)
            with_f = self.solver.solve(self.state, udot, zero, self.body_forces(loads))
            without = self.solver.solve(self.state, udot, zero, self.body_forces([]))
            tau += self._ours_order(with_f) - self._ours_order(without)
        return tau


@pytest.fixture(scope="module", params=MODELS)
def rig(request) -> Rig:
    return Rig(datasets.path(request.param))


@pytest.fixture(scope="module")
def rig_walk(rig: Rig) -> robowalk.Gait:
    """The bundled walk (OpenSim's ID pipeline, measured GRF) read for this model."""
    return robowalk.Gait.from_opensim(datasets.WALK_MOTION, datasets.WALK_GRF, rig.ours)


def _random_states(seed: int, n: int):
    rng = np.random.default_rng(seed)
    return (
        rng.uniform(-2.0, 2.0, (n, 10)),
        rng.uniform(-5.0, 5.0, (n, 10)),
        rng.uniform(-50.0, 50.0, (n, 10)),
    )


def _as_point_loads(loads) -> list[robowalk.PointLoad]:
    return [robowalk.PointLoad(b, p, f, t) for b, p, f, t in loads]


# --------------------------------------------------------------------------------------
# coordinate order
# --------------------------------------------------------------------------------------
def test_solver_output_comes_in_mobilized_body_order_not_coordinate_set_order(rig):
    assert rig.names == rig.ours.coordinate_names  # our q order is the CoordinateSet's
    by_mobod = sorted(
        range(rig.n),
        key=lambda j: (
            int(rig.coords.get(j).getBodyIndex()),
            int(rig.coords.get(j).getMobilizerQIndex()),
        ),
    )
    assert [by_mobod.index(j) for j in range(rig.n)] == rig.u_index
    assert tuple(rig.names[by_mobod[k]] for k in range(rig.n)) == MOBILITY_ORDER
    assert rig.u_index != list(range(rig.n))


# --------------------------------------------------------------------------------------
# generalized forces
# --------------------------------------------------------------------------------------
def test_generalized_forces_equal_opensim_solver_on_every_walk_sample(rig, rig_walk):
    g = rig_walk
    ours = rig.ours.inverse_dynamics(g.q, g.qd, g.qdd)
    ref = np.array([rig.solve(*s) for s in zip(g.q, g.qd, g.qdd, strict=True)])
    assert np.abs(ours - ref).max() <= TOL


def test_generalized_forces_with_measured_grf_equal_opensim_solver_on_the_walk(rig, rig_walk):
    g = rig_walk
    ours = rig.ours.inverse_dynamics(g.q, g.qd, g.qdd, g.loads)
    torques = [np.broadcast_to(np.asarray(ld.torque, float), (g.n_samples,)) for ld in g.loads]
    worst = 0.0
    for i in range(0, g.n_samples, 3):
        loads = [
            (ld.body, np.asarray(ld.point)[i], np.asarray(ld.force)[i], float(t[i]))
            for ld, t in zip(g.loads, torques, strict=True)
        ]
        ref = rig.solve(g.q[i], g.qd[i], g.qdd[i], loads)
        worst = max(worst, float(np.abs(ours[i] - ref).max()))
    assert worst <= TOL
    # with the GRF applied the pelvis rows are only residuals: far below body weight
    assert np.sqrt(np.mean(ours[:, 1:3] ** 2)) < 0.1 * rig.ours.weight


def test_generalized_forces_equal_opensim_solver_on_random_states(rig):
    q, qd, qdd = _random_states(21, 200)
    ours = rig.ours.inverse_dynamics(q, qd, qdd)
    ref = np.array([rig.solve(*s) for s in zip(q, qd, qdd, strict=True)])
    assert np.abs(ref).max() > 1e3
    assert np.abs(ours - ref).max() <= TOL


def test_point_forces_enter_like_opensim_body_forces_on_random_states(rig):
    rng = np.random.default_rng(22)
    q, qd, qdd = _random_states(23, 120)
    names = sorted(rig.bodies)  # every OpenSim body, welded ones (calcn, toes) included
    worst = 0.0
    for a, b, c in zip(q, qd, qdd, strict=True):
        loads = [
            (
                names[rng.integers(len(names))],
                rng.uniform(-1.5, 1.5, 2),
                rng.uniform(-800.0, 800.0, 2),
                float(rng.uniform(-50.0, 50.0)),
            )
            for _ in range(3)
        ]
        ours = rig.ours.inverse_dynamics(a, b, c, _as_point_loads(loads))
        worst = max(worst, float(np.abs(ours - rig.solve(a, b, c, loads)).max()))
    assert worst <= TOL


def test_mass_matrix_equals_opensim_calc_m(rig):
    q, qd, _ = _random_states(24, 40)
    ours = rig.ours.mass_matrix(q)
    u = np.asarray(rig.u_index)
    for k, (a, b) in enumerate(zip(q, qd, strict=True)):
        rig.set_state(a, b)
        m = osim.Matrix()
        rig.matter.calcM(rig.state, m)
        ref = np.array([[m.get(i, j) for j in range(rig.n)] for i in range(rig.n)])
        assert np.abs(ours[k] - ref[np.ix_(u, u)]).max() <= TOL


# --------------------------------------------------------------------------------------
# kinematics
# --------------------------------------------------------------------------------------
def _walk_and_random_states(g: robowalk.Gait, seed: int, n: int):
    q, qd, qdd = _random_states(seed, n)
    idx = np.arange(0, g.n_samples, 5)
    return (
        np.vstack([g.q[idx], q]),
        np.vstack([g.qd[idx], qd]),
        np.vstack([g.qdd[idx], qdd]),
    )


def test_body_origins_orientations_and_com_equal_opensim(rig, rig_walk):
    q, qd, qdd = _walk_and_random_states(rig_walk, 25, 40)
    ours_com = rig.ours.center_of_mass(q, qd, qdd)
    poses = rig.ours.body_poses(q)
    for k, (a, b) in enumerate(zip(q, qd, strict=True)):
        rig.set_state(a, b)
        for name, body in rig.bodies.items():
            x = body.getTransformInGround(rig.state)
            origin = rig.ours.point_kinematics(name, (0.0, 0.0), a)
            assert np.abs(origin[:2] - _v3(x.p())[:2]).max() <= TOL, name
            if name in poses:  # canonical bodies (welded ones share the talus frame)
                angle = np.arctan2(x.R().get(1, 0), x.R().get(0, 0))
                assert abs(np.angle(np.exp(1j * (poses[name][k, 2] - angle)))) <= TOL, name
                assert np.abs(poses[name][k, :2] - _v3(x.p())[:2]).max() <= TOL, name
        com = _v3(rig.model.calcMassCenterPosition(rig.state))[:2]
        vcom = _v3(rig.model.calcMassCenterVelocity(rig.state))[:2]
        assert np.abs(ours_com[k, :4] - np.concatenate([com, vcom])).max() <= TOL


def test_station_position_velocity_acceleration_equal_opensim(rig, rig_walk):
    rng = np.random.default_rng(26)
    q, qd, qdd = _walk_and_random_states(rig_walk, 27, 40)
    names = sorted(rig.bodies)
    for a, b, c in zip(q, qd, qdd, strict=True):
        rig.set_state(a, b)
        udot = rig.udot(c)
        for name in (names[rng.integers(len(names))] for _ in range(3)):
            body = rig.bodies[name]
            local = rng.uniform(-0.3, 0.3, 2)
            station = osim.Vec3(local[0], local[1], 0.0)
            mobod = body.getMobilizedBodyIndex()
            acc = _v3(rig.matter.multiplyByStationJacobian(rig.state, mobod, station, udot))
            acc += _v3(rig.matter.calcBiasForStationJacobian(rig.state, mobod, station))
            ref = np.concatenate(
                [
                    _v3(body.findStationLocationInGround(rig.state, station))[:2],
                    _v3(body.findStationVelocityInGround(rig.state, station))[:2],
                    acc[:2],
                ]
            )
            ours = rig.ours.point_kinematics(name, local, a, b, c)
            assert np.abs(ours - ref).max() <= TOL, name


def test_com_acceleration_equals_mass_weighted_opensim_station_accelerations(rig, rig_walk):
    q, qd, qdd = _walk_and_random_states(rig_walk, 28, 20)
    ours = rig.ours.center_of_mass(q, qd, qdd)
    total = sum(b.getMass() for b in rig.bodies.values())
    for k, (a, b, c) in enumerate(zip(q, qd, qdd, strict=True)):
        rig.set_state(a, b)
        udot = rig.udot(c)
        acc = np.zeros(3)
        for body in rig.bodies.values():
            mobod, com = body.getMobilizedBodyIndex(), body.getMassCenter()
            a_com = _v3(rig.matter.multiplyByStationJacobian(rig.state, mobod, com, udot))
            a_com += _v3(rig.matter.calcBiasForStationJacobian(rig.state, mobod, com))
            acc += body.getMass() * a_com
        assert np.abs(ours[k, 4:] - acc[:2] / total).max() <= TOL
    assert rig.ours.total_mass == pytest.approx(total, rel=1e-14)


# --------------------------------------------------------------------------------------
# forward dynamics in OpenSim: reactions, accelerations
# --------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def fd_rig(rig: Rig) -> Rig:
    """The same model with a constant PrescribedForce on the right heel and no actuators:
    OpenSim's forward dynamics gives u̇, and with it joint reactions and accelerations."""
    return Rig(rig.model.getInputFileName(), support=True)


def _forward_dynamics_states(fd_rig: Rig, seed: int, n: int):
    """(q, q̇, OpenSim's q̈ in our order) per state, the state left realized to Acceleration."""
    q, qd, _ = _random_states(seed, n)
    for a, b in zip(q, qd, strict=True):
        fd_rig.set_state(a, b)
        fd_rig.model.realizeAcceleration(fd_rig.state)
        udot = fd_rig.state.getUDot()
        yield a, b, np.array([udot.get(fd_rig.u_index[j]) for j in range(fd_rig.n)])


def _support_load(model: robowalk.HumanModel, q) -> robowalk.PointLoad:
    point = model.point_kinematics(SUPPORT["body"], SUPPORT["point"], q)[:2]
    return robowalk.PointLoad(SUPPORT["body"], point, SUPPORT["force"], SUPPORT["torque"])


def test_joint_reactions_equal_opensim_reaction_on_child_in_forward_dynamics(fd_rig):
    """Free motion under gravity and the heel load: OpenSim's accelerations need zero
    generalized force from us, and every joint's parent-on-child force is OpenSim's
    ``Joint.calcReactionOnChildExpressedInGround`` (at the child frame = joint centre)."""
    ours = fd_rig.ours
    joints = {j.getName(): j for j in fd_rig.model.getJointSet()}
    largest = 0.0
    for q, qd, qdd in _forward_dynamics_states(fd_rig, 31, 40):
        load = [_support_load(ours, q)]
        assert np.abs(ours.inverse_dynamics(q, qd, qdd, load)).max() <= TOL
        reactions = ours.joint_reactions(q, qd, qdd, load)
        for name, force in reactions.items():
            ref = _v3(joints[name].calcReactionOnChildExpressedInGround(fd_rig.state).get(1))
            assert np.abs(force - ref[:2]).max() <= TOL, name
            largest = max(largest, float(np.abs(ref[:2]).max()))
    assert largest > 100.0  # the reactions compared are not trivially small


def test_station_and_com_accelerations_equal_opensim_after_forward_dynamics(fd_rig):
    ours = fd_rig.ours
    rng = np.random.default_rng(32)
    names = sorted(fd_rig.bodies)
    for q, qd, qdd in _forward_dynamics_states(fd_rig, 33, 30):
        com = _v3(fd_rig.model.calcMassCenterAcceleration(fd_rig.state))[:2]
        assert np.abs(ours.center_of_mass(q, qd, qdd)[4:] - com).max() <= TOL
        for name in (names[rng.integers(len(names))] for _ in range(3)):
            local = rng.uniform(-0.3, 0.3, 2)
            station = osim.Vec3(local[0], local[1], 0.0)
            ref = _v3(fd_rig.bodies[name].findStationAccelerationInGround(fd_rig.state, station))
            assert np.abs(ours.point_kinematics(name, local, q, qd, qdd)[4:] - ref[:2]).max() <= TOL


# --------------------------------------------------------------------------------------
# a model with in-plane rotated and shifted joint frames (docs/model.md §1: honoured)
# --------------------------------------------------------------------------------------
def _rotated_variant(path, out, seed: int = 0) -> int:
    """subject01_ideal.osim with every joint offset frame (ground's included) turned about
    z by up to ±0.6 rad and moved by up to ±3 cm in x, y. Returns how many were changed."""
    rng = np.random.default_rng(seed)
    text = path.read_text()
    start, end = text.index("<JointSet"), text.index("</JointSet>")
    joints, n_rot = re.subn(
        r"<orientation>0 0 0</orientation>",
        lambda _: f"<orientation>0 0 {rng.uniform(-0.6, 0.6):.6f}</orientation>",
        text[start:end],
    )

    def shift(m: re.Match) -> str:
        x, y, z = (float(v) for v in m.group(1).split())
        dx, dy = rng.uniform(-0.03, 0.03, 2)
        return f"<translation>{x + dx:.6f} {y + dy:.6f} {z}</translation>"

    joints, n_shift = re.subn(r"<translation>([^<]*)</translation>", shift, joints)
    out.write_text(text[:start] + joints + text[end:])
    return min(n_rot, n_shift)


@pytest.fixture(scope="module")
def rotated_rig(tmp_path_factory) -> Rig:
    path = tmp_path_factory.mktemp("variant") / "subject01_rotated_frames.osim"
    assert _rotated_variant(datasets.path("subject01_ideal.osim"), path) >= 20
    return Rig(path)


def test_rotated_and_shifted_joint_frames_give_opensims_dynamics(rotated_rig):
    r = rotated_rig
    q, qd, qdd = _random_states(41, 60)
    ours = r.ours.inverse_dynamics(q, qd, qdd)
    assert np.abs(ours - np.array([r.solve(*s) for s in zip(q, qd, qdd, strict=True)])).max() <= TOL
    rng = np.random.default_rng(42)
    names = sorted(r.bodies)
    for a, b, c in zip(q[:30], qd[:30], qdd[:30], strict=True):
        loads = [
            (names[rng.integers(len(names))], rng.uniform(-1, 1, 2), rng.uniform(-800, 800, 2), 5.0)
            for _ in range(2)
        ]
        tau = r.ours.inverse_dynamics(a, b, c, _as_point_loads(loads))
        assert np.abs(tau - r.solve(a, b, c, loads)).max() <= TOL


def test_rotated_and_shifted_joint_frames_give_opensims_kinematics(rotated_rig):
    r = rotated_rig
    rng = np.random.default_rng(43)
    q, qd, qdd = _random_states(44, 20)
    for a, b, c in zip(q, qd, qdd, strict=True):
        r.set_state(a, b)
        udot = r.udot(c)
        for name, body in r.bodies.items():
            local = rng.uniform(-0.2, 0.2, 2)
            station = osim.Vec3(local[0], local[1], 0.0)
            mobod = body.getMobilizedBodyIndex()
            acc = _v3(r.matter.multiplyByStationJacobian(r.state, mobod, station, udot))
            acc += _v3(r.matter.calcBiasForStationJacobian(r.state, mobod, station))
            ref = np.concatenate(
                [
                    _v3(body.findStationLocationInGround(r.state, station))[:2],
                    _v3(body.findStationVelocityInGround(r.state, station))[:2],
                    acc[:2],
                ]
            )
            assert np.abs(r.ours.point_kinematics(name, local, a, b, c) - ref).max() <= TOL, name
