"""The device on a 3D user (docs/model.md §16.10): the bundled 3D walk (gait2354's
subject01) with its exact model, the device attached to the 3D bodies.

The device stays in the ground's x-y plane; O sits in the pelvis frame and E in each
talus frame, their positions projected for the device's kinematics; its forces act on
the 3D bodies at O and E with zero z; the user's ground contact comes from the
dynamics (the stance foot's 6-D wrench, the minimum-norm split in double support).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import robowalk as rw
from robowalk import datasets


@pytest.fixture(scope="module")
def model() -> rw.ExactModel:
    return rw.ExactModel.from_osim(datasets.WALK3D_MODEL)


@pytest.fixture(scope="module")
def gait(model) -> rw.Gait:
    return rw.Gait.from_opensim(datasets.WALK3D_MOTION, datasets.WALK3D_GRF, model=model)


@pytest.fixture(scope="module")
def aug(model, gait) -> rw.AugmentedModel:
    return rw.AugmentedModel(model, gait)


def _designs(n: int) -> list[rw.Design]:
    rng = np.random.default_rng(3)
    return [
        rw.Design(*rng.uniform([0.26, 0.45, 0.15, 10.0], [0.6, 0.75, 0.5, 50.0])) for _ in range(n)
    ]


def _reachable_where_fast_equals_slow(aug: rw.AugmentedModel, window: str, n: int) -> int:
    """Checks the fast path against the slow one to 1e-9 on ``n`` designs; the number
    of (design, sample) pairs the robot reached."""
    checked = 0
    for design in _designs(n):
        fast = rw.analyze(aug, design, window=window, require_reachable=False)
        slow = rw.analyze(aug, design, window=window, slow=True, require_reachable=False)
        for name in ("joint_torques", "contact_wrench", "knee_force_vector"):
            a, b = getattr(fast, name), getattr(slow, name)
            ok = np.isfinite(b)
            scale = 1.0 + np.abs(b[ok]).max()
            assert np.abs(a[ok] - b[ok]).max() <= 1e-9 * scale, name
        checked += int(fast.reachable.sum())
    return checked


@pytest.mark.parametrize("window", ["SSP_L", "SSP_R", "DSP"])
def test_fast_path_equals_slow_path_on_the_3d_walk(aug, window):
    assert _reachable_where_fast_equals_slow(aug, window, 6) > 50


def test_without_the_robot_the_response_is_the_contact_solved_inverse_dynamics(model, gait, aug):
    a = rw.analyze(aug, rw.Design(0.55, 0.55, 0.2, 30.0), window="SSP_R")
    idx = a.window
    tau, wrenches = model.contact_solve(gait.q[idx], gait.qd[idx], gait.qdd[idx], gait.phase[idx])
    columns = [model.coordinate_index(n) for n in a.joint_torque_names]
    np.testing.assert_allclose(a.joint_torques_without, tau[:, columns], rtol=0, atol=1e-9)
    # the right foot's (fx, fy, mz) about the calcaneus origin, ground axes
    right = wrenches[:, 1][:, [3, 4, 2]]
    np.testing.assert_allclose(a.contact_wrench_without[:, 1], right, rtol=0, atol=1e-9)
    assert "pelvis_tilt" not in a.joint_torque_names and len(a.joint_torque_names) == 17


def test_the_seat_carries_p_w_and_the_robot_loads_reach_the_ground(aug):
    a = rw.analyze(aug, rw.Design(0.55, 0.55, 0.2, 30.0), window="SSP_R")
    ok = a.reachable
    np.testing.assert_allclose(a.seat_force[ok, 1], 0.33 * aug.weight, rtol=1e-9)
    # Newton's third law: the ground under the user supplies, beyond what it did
    # without the robot, the opposite of what the robot puts on the user (seat force on
    # the pelvis, -B on the feet), so that the user's own motion is unchanged
    added = (a.contact_wrench - a.contact_wrench_without)[ok][:, :, :2].sum(axis=1)
    robot_on_user = a.seat_force[ok] + a.ankle_force[ok].sum(axis=1)
    np.testing.assert_allclose(added, -robot_on_user, atol=1e-8 * aug.weight)
    # and the robot's weight reaches the ground through the user's feet
    assert np.all(-robot_on_user[:, 1] > 0)


def test_optimize_runs_on_the_3d_user_deterministically(aug):
    r = rw.optimize(aug, strategy="hmil", window="SSP_R", seed=4)
    assert r.violation == 0 and np.isfinite(r.fun)
    assert r.analysis.knee_torque.shape[1] == 2
    # the optimum sits on the paper's constraints as on the planar walk (§13)
    assert abs(r.x.R - 0.15) < 1e-3
    code = (
        "import robowalk as rw; from robowalk import datasets as d\n"
        "m = rw.ExactModel.from_osim(d.WALK3D_MODEL)\n"
        "g = rw.Gait.from_opensim(d.WALK3D_MOTION, d.WALK3D_GRF, model=m)\n"
        "r = rw.optimize(rw.AugmentedModel(m, g), strategy='hmil', window='SSP_R', seed=4)\n"
        "print(repr(r.fun), r.x.to_vector().tolist())"
    )
    env = {**os.environ, "RAYON_NUM_THREADS": "1"}
    one = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env)
    assert one.returncode == 0, one.stderr
    assert one.stdout.split()[0] == repr(r.fun)


def test_what_a_3d_user_cannot_take_is_refused_by_name(model, gait, aug):
    with pytest.raises(rw.ConfigError, match="contact='dynamics'"):
        rw.AugmentedModel(model, gait, contact="measured")
    with pytest.raises(rw.ConfigError, match="planar model only"):
        rw.optimize(aug, strategy="hmil", window="SSP_R", extended=True, iterations=2)
    with pytest.raises(rw.ConfigError, match="needs its walk"):
        rw.AugmentedModel.build(model)


def test_the_device_acts_on_rajagopals_walker_knees():
    # Rajagopal 2016 (39 coordinates: walker knees, patellae coupled) on a synthetic
    # stepping motion: its knees turn about -z, which its sagittal reduction cannot keep
    # (docs/model.md §16.8); the 3D user needs no such reduction
    path = Path(__file__).parent / "data" / "opensim3d" / "Rajagopal2016.osim"
    model = rw.ExactModel.from_osim(path)
    n, names = 30, model.coordinate_names
    t = np.linspace(0.0, 0.5, n)
    q, qd, qdd = (np.zeros((n, model.dof)) for _ in range(3))
    q[:, names.index("pelvis_ty")] = 0.95
    w = 2 * np.pi * 2
    for side, lag in (("l", 0.0), ("r", np.pi)):
        for coord, mean, amp in (("hip_flexion", 0.0, 0.3), ("knee_angle", 0.4, 0.3)):
            c = names.index(f"{coord}_{side}")
            q[:, c] = mean + amp * np.sin(w * t + lag)
            qd[:, c] = amp * w * np.cos(w * t + lag)
            qdd[:, c] = -amp * w * w * np.sin(w * t + lag)
    phase = np.array(["SSP_L"] * 10 + ["DSP"] * 10 + ["SSP_R"] * 10)
    aug = rw.AugmentedModel(model, rw.Gait(t, q, qd, qdd, phase, names))
    design = rw.Design(0.5, 0.6, 0.2, 30.0)
    for window in ("SSP_L", "DSP", "SSP_R"):
        fast = rw.analyze(aug, design, window=window, require_reachable=False)
        slow = rw.analyze(aug, design, window=window, slow=True, require_reachable=False)
        ok = np.isfinite(slow.joint_torques)
        assert ok.any()
        scale = 1.0 + np.abs(slow.joint_torques[ok]).max()
        assert np.abs(fast.joint_torques[ok] - slow.joint_torques[ok]).max() < 1e-9 * scale
    assert rw.optimize(aug, strategy="hmil", window="SSP_R", seed=0, iterations=10).violation == 0


# -- a planar model read exactly (the default of HumanModel.from_osim and --model) ------


@pytest.fixture(scope="module")
def planar_exact() -> tuple[rw.ExactModel, rw.Gait, rw.AugmentedModel]:
    model = rw.HumanModel.from_osim(datasets.DEFAULT_MODEL)
    gait = rw.Gait.from_opensim(datasets.WALK_MOTION, datasets.WALK_GRF, model=model)
    return model, gait, rw.AugmentedModel(model, gait)


def test_from_osim_reads_exact_joints_by_default_and_ideal_on_request():
    exact = rw.HumanModel.from_osim(datasets.DEFAULT_MODEL)
    ideal = rw.HumanModel.from_osim(datasets.DEFAULT_MODEL, joints="ideal")
    assert isinstance(exact, rw.ExactModel) and isinstance(ideal, rw.HumanModel)
    assert exact.coordinate_names == ideal.coordinate_names
    # the paper's model is the ideal reduction of the bundled file
    assert rw.HumanModel.default().spec == ideal.spec
    with pytest.raises(rw.ConfigError, match="joints='ideal'"):
        rw.HumanModel.from_osim(datasets.DEFAULT_MODEL, height=1.8)
    with pytest.raises(rw.ConfigError, match="expected 'exact' or 'ideal'"):
        rw.HumanModel.from_osim(datasets.DEFAULT_MODEL, joints="spline")


@pytest.mark.parametrize("window", ["SSP_L", "SSP_R", "DSP"])
def test_fast_path_equals_slow_path_on_the_planar_exact_user(planar_exact, window):
    assert _reachable_where_fast_equals_slow(planar_exact[2], window, 4) > 20


def test_the_planar_exact_user_is_balanced_by_its_three_base_residuals(planar_exact):
    model, gait, aug = planar_exact
    a = rw.analyze(aug, rw.Design(0.55, 0.55, 0.2, 30.0))
    idx = a.window
    tau, wrenches = model.contact_solve(gait.q[idx], gait.qd[idx], gait.qdd[idx], gait.phase[idx])
    # the base rows are balanced; the wrench lies in the sagittal plane
    for name in ("pelvis_tilt", "pelvis_tx", "pelvis_ty"):
        assert np.abs(tau[:, model.coordinate_index(name)]).max() < 1e-8 * model.weight
    assert np.abs(wrenches[..., [0, 1, 5]]).max() < 1e-9 * model.weight
    columns = [model.coordinate_index(n) for n in a.joint_torque_names]
    np.testing.assert_allclose(a.joint_torques_without, tau[:, columns], rtol=0, atol=1e-9)
    ok = a.reachable
    np.testing.assert_allclose(a.seat_force[ok, 1], 0.33 * aug.weight, rtol=1e-9)
    added = (a.contact_wrench - a.contact_wrench_without)[ok][:, :, :2].sum(axis=1)
    np.testing.assert_allclose(
        added, -(a.seat_force[ok] + a.ankle_force[ok].sum(axis=1)), atol=1e-8 * aug.weight
    )
    # the spline knee's moving centre against the ideal knee: close, not equal
    ideal = rw.analyze(rw.HumanModel.default(), gait, rw.Design(0.55, 0.55, 0.2, 30.0))
    diff = np.abs(a.knee_torque_without - ideal.knee_torque_without)
    assert 0.1 < np.nanmax(diff) < 10.0


def test_the_command_line_reads_a_given_model_exactly(tmp_path):
    mine = tmp_path / "my_subject.osim"
    mine.write_bytes(Path(datasets.DEFAULT_MODEL).read_bytes())
    env = {**os.environ, "MPLBACKEND": "Agg"}
    runs = {}
    for flags in ((), ("--joints", "ideal")):
        out = tmp_path / f"out{len(runs)}"
        cmd = [sys.executable, "-m", "robowalk", "analyze", "--model", str(mine)]
        cmd += [*flags, "--out", str(out), "--no-figures"]
        run = subprocess.run(cmd, capture_output=True, text=True, env=env)
        assert run.returncode == 0, run.stderr
        runs[flags] = (run.stderr, (out / "summary.json").read_text())
    assert "read with its exact joints" in runs[()][0]
    assert "read with its exact joints" not in runs[("--joints", "ideal")][0]
    # --joints ideal on a copy of the bundled file is the paper's model
    design = rw.Design(0.55, 0.55, 0.2, 30.0)
    paper = rw.analyze(rw.HumanModel.default(), rw.Gait.default(), design).summary()
    ideal = json.loads(runs[("--joints", "ideal")][1])
    exact = json.loads(runs[()][1])
    key = "mean_knee_torque_left"
    assert ideal["L"] == design.L and exact["L"] == design.L
    assert ideal[key] == pytest.approx(paper[key], rel=1e-12)
    assert exact[key] != pytest.approx(paper[key], rel=1e-3)
