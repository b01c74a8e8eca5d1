"""``robowalk.HumanModel``'s public API, and the physics it must obey on the real models.

Invariants (no reference numbers from our own output): RNEA = Newton–Euler = M q̈ + C + G
on arbitrary states; a motionless body held up by its weight at the COM leaves no pelvis
residual; point Jacobians are the derivatives of point positions; the knee reaction
balances the shank + foot; the paper's full SSP/DSP contact systems equal the 3×3 form
and the minimum-norm solution; the model's masses are the file's.
"""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

import robowalk
from robowalk import datasets

REL = 1e-9
BODIES = ("pelvis", "femur_r", "tibia_l", "calcn_r", "toes_l", "talus_r", "torso")


def _close(a, b, rel: float = REL) -> bool:
    """|a − b| ≤ rel · (1 + max |b|): relative to the size of the answer."""
    a, b = np.asarray(a), np.asarray(b)
    return bool(np.abs(a - b).max() <= rel * (1.0 + np.abs(b).max()))


_q = arrays(np.float64, 10, elements=st.floats(-3.0, 3.0))
_qd = arrays(np.float64, 10, elements=st.floats(-10.0, 10.0))
_qdd = arrays(np.float64, 10, elements=st.floats(-100.0, 100.0))
_xy = arrays(np.float64, 2, elements=st.floats(-2.0, 2.0))
_force = arrays(np.float64, 2, elements=st.floats(-2e3, 2e3))
_loads = st.lists(
    st.builds(robowalk.PointLoad, st.sampled_from(BODIES), _xy, _force, st.floats(-100.0, 100.0)),
    max_size=3,
)


# --------------------------------------------------------------------------------------
# API: shapes and dtypes
# --------------------------------------------------------------------------------------
def test_every_form_of_one_state_gives_the_trials_numbers_bit_for_bit(subject01):
    # float64 arrays go straight to the core; lists, other dtypes and strided views take
    # the checked path: the same numbers either way, with and without raw loads.
    m = subject01
    rng = np.random.default_rng(5)
    q, qd, qdd = rng.uniform(-1.0, 1.0, (3, m.dof))
    loads = rng.uniform(-100.0, 100.0, (1, m._core.body_count, 3))
    trial = m.inverse_dynamics(q[None], qd[None], qdd[None])[0]
    loaded = m.inverse_dynamics(q[None], qd[None], qdd[None], loads)[0]
    strided = np.repeat(q, 2)[::2]
    for state in [(q, qd, qdd), (q.tolist(), qd, qdd), (strided, qd, qdd), (q, qd.tolist(), qdd)]:
        np.testing.assert_array_equal(m.inverse_dynamics(*state), trial)
        np.testing.assert_array_equal(m.inverse_dynamics(*state, loads), loaded)
    whole = np.round(q * 10)
    np.testing.assert_array_equal(
        m.inverse_dynamics(whole.astype(np.int64), qd, qdd), m.inverse_dynamics(whole, qd, qdd)
    )


def test_one_state_errors_name_what_is_wrong(subject01):
    m = subject01
    q = np.zeros(m.dof)
    with pytest.raises(robowalk.ConfigError, match="10"):
        m.inverse_dynamics(q[:5], q[:5], q[:5])
    with pytest.raises(robowalk.ConfigError, match="same shape"):
        m.inverse_dynamics(np.zeros((2, m.dof)), np.zeros((3, m.dof)), np.zeros((2, m.dof)))
    bad = q.copy()
    bad[3] = np.nan
    with pytest.raises(robowalk.GaitDataError, match=m.coordinate_names[3]):
        m.inverse_dynamics(bad, q, q)
    with pytest.raises(robowalk.ConfigError, match="loads"):
        m.inverse_dynamics(q, q, q, np.zeros((2, m._core.body_count, 3)))


def test_one_state_calls_from_many_threads_give_the_same_numbers(subject01):
    # A few states run in the model's own work buffers; a call that finds them taken by
    # another thread builds its own.
    m = subject01
    states = np.random.default_rng(6).uniform(-1.0, 1.0, (16, 3, m.dof))
    expected = [m.inverse_dynamics(*s) for s in states]

    def run(k: int) -> bool:
        return all(
            np.array_equal(m.inverse_dynamics(*states[(k + i) % 16]), expected[(k + i) % 16])
            for i in range(200)
        )

    with ThreadPoolExecutor(max_workers=4) as pool:
        assert all(pool.map(run, range(8)))


def test_one_state_in_gives_one_state_out_and_a_batch_gives_a_batch(subject01, walk_gait):
    m, g = subject01, walk_gait
    q, qd, qdd = g.q[:7], g.qd[:7], g.qdd[:7]
    shapes = {
        "inverse_dynamics": (m.inverse_dynamics(q[0], qd[0], qdd[0]), (10,)),
        "inverse_dynamics batch": (m.inverse_dynamics(q, qd, qdd), (7, 10)),
        "mass_matrix": (m.mass_matrix(q[0]), (10, 10)),
        "mass_matrix batch": (m.mass_matrix(q), (7, 10, 10)),
        "com": (m.center_of_mass(q[0]), (2,)),
        "com batch": (m.center_of_mass(q), (7, 2)),
        "com full": (m.center_of_mass(q[0], qd[0], qdd[0]), (6,)),
        "com full batch": (m.center_of_mass(q, qd, qdd), (7, 6)),
        "point": (m.point_kinematics("calcn_r", (0.0, 0.0), q[0], qd[0], qdd[0]), (6,)),
        "point batch": (m.point_kinematics("calcn_r", (0.0, 0.0), q, qd, qdd), (7, 6)),
        "jacobian": (m.point_jacobian("toes_l", (0.01, 0.0), q[0]), (2, 10)),
        "bias": (m.bias_forces(q[0], qd[0]), (10,)),
        "gravity": (m.gravity_forces(q[0]), (10,)),
        "newton_euler tau": (m.newton_euler(q[0], qd[0], qdd[0])[0], (10,)),
        "newton_euler wrench": (m.newton_euler(q[0], qd[0], qdd[0])[1], (m._core.body_count, 3)),
    }
    for name, (value, shape) in shapes.items():
        assert isinstance(value, np.ndarray) and value.dtype == np.float64, name
        assert value.shape == shape, name
    for one, many, shape in (
        (m.body_poses(q[0]), m.body_poses(q), 3),
        (m.joint_reactions(q[0], qd[0], qdd[0]), m.joint_reactions(q, qd, qdd), 2),
    ):
        assert set(one) == set(many)
        for key in one:
            assert one[key].shape == (shape,) and many[key].shape == (7, shape), key
            assert np.allclose(one[key], many[key][0], rtol=1e-14, atol=1e-12), key
    assert set(m.body_poses(q[0])) == set(m.body_names)
    assert _close(shapes["inverse_dynamics"][0], shapes["inverse_dynamics batch"][0][0], 1e-14)
    assert m.coordinate_names == walk_gait.coordinate_names
    assert m.coordinate_names[:3] == ("pelvis_tilt", "pelvis_tx", "pelvis_ty")


def test_wrong_shapes_are_refused_with_config_error(subject01):
    z = np.zeros(10)
    with pytest.raises(robowalk.ConfigError, match="shape"):
        subject01.inverse_dynamics(np.zeros(9), z, z)
    with pytest.raises(robowalk.ConfigError):
        subject01.inverse_dynamics(np.zeros((3, 10)), np.zeros((2, 10)), np.zeros((3, 10)))
    with pytest.raises(robowalk.ConfigError):
        subject01.mass_matrix(np.zeros((2, 3, 10)))


# --------------------------------------------------------------------------------------
# three ways to the same generalized forces
# --------------------------------------------------------------------------------------
@settings(max_examples=200, deadline=None)
@given(q=_q, qd=_qd, qdd=_qdd, loads=_loads)
def test_rnea_equals_newton_euler_and_equation_of_motion(subject01, q, qd, qdd, loads):
    m = subject01
    loads = loads or None
    tau = m.inverse_dynamics(q, qd, qdd, loads)
    tau_ne, wrench = m.newton_euler(q, qd, qdd, loads)
    assert _close(tau_ne, tau)
    reactions = m.joint_reactions(q, qd, qdd, loads)
    for k, name in enumerate(m._core.joint_names):
        if name in reactions:
            assert _close(wrench[k, 1:], reactions[name]), name
    if loads is None:
        eom = m.mass_matrix(q) @ qdd + m.bias_forces(q, qd)
        assert _close(eom, tau)


@settings(max_examples=100, deadline=None)
@given(q=_q, qd=_qd)
def test_bias_is_gravity_plus_a_quadratic_velocity_term(subject01, q, qd):
    m = subject01
    g = m.gravity_forces(q)
    zero = np.zeros(10)
    assert _close(m.bias_forces(q, zero), g)
    assert _close(m.inverse_dynamics(q, zero, zero), g)
    c = m.bias_forces(q, qd) - g
    assert _close(m.bias_forces(q, 2.0 * qd) - g, 4.0 * c)
    assert _close(m.bias_forces(q, -qd) - g, c)


def test_mass_matrix_is_symmetric_positive_definite_and_gives_the_total_mass(generic):
    rng = np.random.default_rng(0)
    q = rng.uniform(-3.0, 3.0, (200, 10))
    mm = generic.mass_matrix(q)
    assert np.abs(mm - np.transpose(mm, (0, 2, 1))).max() <= 1e-12
    assert (np.linalg.eigvalsh(mm)[:, 0] > 0).all()
    tx, ty = generic.coordinate_index("pelvis_tx"), generic.coordinate_index("pelvis_ty")
    assert np.allclose(mm[:, tx, tx], generic.total_mass, rtol=1e-14)
    assert np.allclose(mm[:, ty, ty], generic.total_mass, rtol=1e-14)
    assert np.allclose(mm[:, tx, ty], 0.0, atol=1e-12)


# --------------------------------------------------------------------------------------
# statics, Jacobians, reactions
# --------------------------------------------------------------------------------------
@settings(max_examples=100, deadline=None)
@given(q=_q, body=st.sampled_from(BODIES))
def test_motionless_body_held_by_its_weight_at_the_com_has_no_pelvis_residual(subject01, q, body):
    m = subject01
    zero = np.zeros(10)
    support = robowalk.PointLoad(body, m.center_of_mass(q), -m.total_mass * m.gravity)
    tau = m.inverse_dynamics(q, zero, zero, [support])
    assert np.abs(tau[:3]).max() <= 1e-9 * m.weight
    assert np.abs(m.inverse_dynamics(q, zero, zero)[:3]).max() > 0.01 * m.weight


@settings(max_examples=50, deadline=None)
@given(q=_q, qd=_qd, body=st.sampled_from(BODIES), point=_xy)
def test_point_jacobian_is_the_derivative_of_the_point_position(subject01, q, qd, body, point):
    m = subject01
    jac = m.point_jacobian(body, point, q)
    h = 1e-6
    fd = np.empty((2, 10))
    for j in range(10):
        dq = np.zeros(10)
        dq[j] = h
        up = m.point_kinematics(body, point, q + dq)[:2]
        down = m.point_kinematics(body, point, q - dq)[:2]
        fd[:, j] = (up - down) / (2 * h)
    assert np.abs(jac - fd).max() <= 1e-7
    velocity = m.point_kinematics(body, point, q, qd, np.zeros(10))[2:4]
    assert _close(jac @ qd, velocity, 1e-12)


@settings(max_examples=100, deadline=None)
@given(q=_q, qd=_qd, qdd=_qdd, point=_xy, force=_force, side=st.sampled_from("lr"))
def test_knee_reaction_balances_the_shank_and_foot(subject01, q, qd, qdd, point, force, side):
    """Parent-on-child knee force = Σ m a_G − Σ m g − external force, over tibia + foot."""
    m = subject01
    load = robowalk.PointLoad(f"calcn_{side}", point, force, 7.0)
    reaction = m.joint_reactions(q, qd, qdd, [load])[f"knee_{side}"]
    bodies = {b.name: b for b in m.spec.bodies}
    expected = -np.asarray(force, dtype=float)
    for name in (f"tibia_{side}", f"talus_{side}"):
        b = bodies[name]
        a_com = m.point_kinematics(name, b.com, q, qd, qdd)[4:]
        expected = expected + b.mass * (a_com - m.gravity)
    assert _close(reaction, expected)


# --------------------------------------------------------------------------------------
# the paper's contact model (docs/model.md §3.5)
# --------------------------------------------------------------------------------------
def _contact_cases(model, gait, seed: int = 0):
    """Walk samples in single support (with their stance foot) and random states."""
    core = model._core
    feet = {"SSP_L": core.body_index("talus_l"), "SSP_R": core.body_index("talus_r")}
    idx = gait.window("SSP")[::4]
    rng = np.random.default_rng(seed)
    n = 20
    q = np.vstack([gait.q[idx], rng.uniform(-2, 2, (n, 10))])
    qd = np.vstack([gait.qd[idx], rng.uniform(-5, 5, (n, 10))])
    qdd = np.vstack([gait.qdd[idx], rng.uniform(-50, 50, (n, 10))])
    stance = [feet[p] for p in gait.phase[idx]] + [
        feet["SSP_L" if k % 2 else "SSP_R"] for k in range(n)
    ]
    return q, qd, qdd, stance


def test_single_support_3x3_form_equals_the_full_10x10_form(subject01, walk_gait):
    core = subject01._core
    q, qd, qdd, stance = _contact_cases(subject01, walk_gait)
    fast = core.single_support(q, qd, qdd, stance)
    for k, foot in enumerate(stance):
        tau, contact = core.contact_solve_full(q[k], qd[k], qdd[k], [foot])
        assert _close(fast[k, :10], tau)
        assert _close(fast[k, 10:], contact[0])
        assert np.abs(tau[:3]).max() <= REL * (1 + np.abs(tau).max())  # D has no base rows


def test_solved_contact_wrench_applied_as_a_load_reproduces_the_torques(subject01, walk_gait):
    """With or without other loads (a device's seat and shoe forces, say)."""
    core, m = subject01._core, subject01
    q, qd, qdd, stance = _contact_cases(subject01, walk_gait, seed=1)
    n = len(stance)
    device = [
        robowalk.PointLoad("pelvis", (0.3, 1.0), (15.0, 200.0), 2.0),
        robowalk.PointLoad("calcn_r", (0.5, 0.1), (-5.0, -80.0)),
    ]
    names = core.body_names
    for others in ([], device):
        wrenches = m._wrenches(others, n) if others else None
        sol = core.single_support(q, qd, qdd, stance, (0.0, 0.0), wrenches)
        for k, foot in enumerate(stance):
            fx, fy, mz, x, y = sol[k, 10:]
            load = robowalk.PointLoad(names[foot], (x, y), (fx, fy), mz)
            tau = m.inverse_dynamics(q[k], qd[k], qdd[k], [load, *others])
            assert _close(tau, sol[k, :10])
            # reported at the stance foot's ankle centre (the foot body's origin)
            ankle = m.point_kinematics(names[foot], (0.0, 0.0), q[k])[:2]
            assert np.abs(np.array([x, y]) - ankle).max() <= 1e-12


def test_single_support_torques_do_not_depend_on_the_contact_point(subject01, walk_gait):
    """docs/model.md §3.5: the wrench is only re-expressed (same force, moment shifted by r × f)."""
    core = subject01._core
    q, qd, qdd, stance = _contact_cases(subject01, walk_gait, seed=2)
    at_ankle = core.single_support(q, qd, qdd, stance)
    offset = core.single_support(q, qd, qdd, stance, (0.11, -0.05))
    assert _close(offset[:, :10], at_ankle[:, :10])
    assert _close(offset[:, 10:12], at_ankle[:, 10:12])
    r = offset[:, 13:15] - at_ankle[:, 13:15]  # the new point minus the ankle, ground axes
    f = at_ankle[:, 10:12]
    shifted = at_ankle[:, 12] - (r[:, 0] * f[:, 1] - r[:, 1] * f[:, 0])
    assert _close(offset[:, 12], shifted)
    assert np.allclose(np.hypot(*r.T), np.hypot(0.11, -0.05), rtol=1e-12)


def test_double_support_solution_is_the_minimum_norm_solution_of_the_10x13_system(
    subject01, walk_gait
):
    core, m = subject01._core, subject01
    feet = [core.body_index("talus_l"), core.body_index("talus_r")]
    names = core.body_names
    d = np.zeros((10, 7))
    d[3:] = np.eye(7)
    for i in walk_gait.window("DSP")[::5]:
        q, qd, qdd = walk_gait.q[i], walk_gait.qd[i], walk_gait.qdd[i]
        tau, contacts = core.contact_solve_full(q, qd, qdd, feet)
        b = m.inverse_dynamics(q, qd, qdd)
        columns = []  # Jᵀ of each unit contact wrench component, from RNEA's linearity
        for foot, c in zip(feet, contacts, strict=True):
            for unit in np.eye(3):
                load = robowalk.PointLoad(names[foot], c[3:5], unit[:2], unit[2])
                columns.append(b - m.inverse_dynamics(q, qd, qdd, [load]))
        a = np.hstack([d, np.array(columns).T])
        x = np.concatenate([tau[3:], contacts[0, :3], contacts[1, :3]])
        assert _close(a @ x, b)  # the equations of motion hold
        assert _close(x, np.linalg.pinv(a) @ b, 1e-8)  # and x is the minimum-norm solution
        assert np.abs(tau[:3]).max() <= REL * (1 + np.abs(tau).max())


# --------------------------------------------------------------------------------------
# the models' masses (docs/model.md §1)
# --------------------------------------------------------------------------------------
def test_total_masses_are_72_6_and_75_16_kg_and_the_generic_foot_1_5666_kg(subject01, generic):
    assert subject01.total_mass == pytest.approx(72.6, abs=5e-3)
    assert generic.total_mass == pytest.approx(75.16, abs=5e-3)
    feet = {b.name: b.mass for b in generic.spec.bodies if b.name.startswith("talus")}
    assert feet == pytest.approx({"talus_l": 1.5666, "talus_r": 1.5666}, abs=5e-5)
    assert subject01.weight == pytest.approx(subject01.total_mass * 9.80665, rel=1e-14)


def test_spline_knee_file_and_ideal_knee_file_give_the_same_model(subject01, subject01_ideal):
    a, b = subject01._core, subject01_ideal._core
    assert a.coordinate_names == b.coordinate_names and a.body_names == b.body_names
    assert np.allclose(a.inertias, b.inertias, rtol=1e-12, atol=1e-15)
    assert np.allclose(a.joint_placements, b.joint_placements, rtol=1e-12, atol=1e-15)
    rng = np.random.default_rng(3)
    q, qd, qdd = rng.uniform(-2, 2, (3, 50, 10))
    assert _close(
        subject01.inverse_dynamics(q, qd, qdd), subject01_ideal.inverse_dynamics(q, qd, qdd)
    )


def test_generic_model_reads_the_same_ideal_knee_as_its_ideal_file(generic):
    ideal = robowalk.HumanModel.from_osim(
        datasets.path("gait10dof18musc_ideal.osim"), joints="ideal"
    )
    assert np.allclose(generic._core.joint_placements, ideal._core.joint_placements, atol=1e-15)
    knee = generic._core.joint_placements[generic._core.joint_names.index("knee_r")]
    assert knee[1:3] == pytest.approx((-0.0045, -0.3958), abs=5e-5)  # docs/model.md §1


def test_joint_reactions_in_child_axes_are_the_ground_ones_rotated(subject01, walk_gait):
    g = walk_gait
    ground = subject01.joint_reactions(g.q, g.qd, g.qdd, g.loads)
    child = subject01.joint_reactions(g.q, g.qd, g.qdd, g.loads, frame="child")
    poses = subject01.body_poses(g.q)
    for joint, body in (("knee_r", "tibia_r"), ("hip_l", "femur_l"), ("ankle_r", "talus_r")):
        c, s = np.cos(poses[body][:, 2]), np.sin(poses[body][:, 2])
        back = np.column_stack(
            (
                c * child[joint][:, 0] - s * child[joint][:, 1],
                s * child[joint][:, 0] + c * child[joint][:, 1],
            )
        )
        np.testing.assert_allclose(back, ground[joint], atol=1e-9)
        np.testing.assert_allclose(
            np.linalg.norm(child[joint], axis=1), np.linalg.norm(ground[joint], axis=1), rtol=1e-12
        )
