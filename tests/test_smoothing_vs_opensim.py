"""robowalk.smoothing against OpenSim 4.6 itself (the truth is OpenSim's own code).

The reference for the coordinates is the exact sequence ``InverseDynamicsTool::run``
performs, driven through OpenSim's Python bindings: ``Storage.pad(size/2)``,
``Storage.lowpassIIR(cutoff)`` (which resamples), ``convertDegreesToRadians``,
``GCVSplineSet(5, storage)`` evaluated for value and two derivatives at the tool's
frames. The reference for the loads is ``ExternalForce.getForceAtTime`` /
``getPointAtTime`` / ``getTorqueAtTime`` on a connected model. One end-to-end test
runs the real ``InverseDynamicsTool`` and shows that OpenSim's solver fed with *our*
q, q̇, q̈ reproduces its output to the printed precision.

Achieved (bundled walk, radians): q ≈ 2e-15, q̇ ≈ 3e-13, q̈ ≈ 2e-12 relative to each
column's largest value; loads ≈ 1e-14 relative; evaluation times bit-identical.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from robowalk.errors import GaitDataError
from robowalk.smoothing import Smoothed, loads_at, smooth_opensim, smooth_scipy

osim = pytest.importorskip("opensim")

DATA = Path(__file__).resolve().parents[1] / "python" / "robowalk" / "data"
IK = DATA / "subject01_walk_IK.mot"
GRF = DATA / "subject01_walk_grf.mot"
GRF_XML = DATA / "subject01_walk_grf.xml"
ID_STO = DATA / "subject01_walk_ID.sto"
MODEL = DATA / "subject01_ideal.osim"

# Relative to each column's largest |value| (OpenSim side).
TOL_BUNDLED = {"q": 1e-13, "qd": 1e-11, "qdd": 1e-10}
TOL_RANDOM = 1e-9
TOL_LOADS = 1e-12
PRINT_HALF_ULP = 0.5e-8 + 1e-12  # the .sto files print 8 decimals


# --------------------------------------------------------------------------- #
# helpers
# --------------------------------------------------------------------------- #
def _read_storage_file(path: Path) -> tuple[np.ndarray, np.ndarray, list[str]]:
    """Minimal .mot/.sto reader (header up to ``endheader``, then labels and rows)."""
    lines = path.read_text().splitlines()
    end = next(i for i, line in enumerate(lines) if line.strip().lower() == "endheader")
    body = [line for line in lines[end + 1 :] if line.strip()]
    labels = body[0].split()
    rows = np.array([[float(v) for v in line.split()] for line in body[1:]])
    return rows[:, 0], rows[:, 1:], labels[1:]


def _make_storage(t: np.ndarray, y: np.ndarray, labels: list[str] | None = None):
    sto = osim.Storage()
    labels = labels or [f"c{j}" for j in range(y.shape[1])]
    lab = osim.ArrayStr()
    lab.append("time")
    for name in labels:
        lab.append(name)
    sto.setColumnLabels(lab)
    for i in range(t.size):
        v = osim.Vector(y.shape[1], 0.0)
        for j in range(y.shape[1]):
            v.set(j, float(y[i, j]))
        sto.append(float(t[i]), v)
    sto.setName("data")
    return sto


def _storage_times(sto) -> np.ndarray:
    a = osim.ArrayDouble()
    sto.getTimeColumn(a)
    return np.array([a.get(i) for i in range(a.getSize())])


def _opensim_pipeline(sto, cutoff: float, t_range: tuple[float, float], model=None):
    """InverseDynamicsTool::run's coordinate handling, step by step, on a Storage."""
    if cutoff >= 0:
        sto.pad(sto.getSize() // 2)
        sto.lowpassIIR(cutoff)
    if model is not None and sto.isInDegrees():
        model.getSimbodyEngine().convertDegreesToRadians(sto)
    splines = osim.GCVSplineSet(5, sto)
    first, last = sto.getFirstTime(), sto.getLastTime()
    start, final = max(first, t_range[0]), min(last, t_range[1])
    i0, i1 = sto.findIndex(start), sto.findIndex(final)
    times = _storage_times(sto)[i0 : i1 + 1]
    out = np.array(
        [
            [[splines.evaluate(j, d, t) for j in range(splines.getSize())] for d in range(3)]
            for t in times
        ]
    )
    return times, out[:, 0], out[:, 1], out[:, 2]


def _rel_err(ours: np.ndarray, ref: np.ndarray) -> np.ndarray:
    scale = np.max(np.abs(ref), axis=0)
    return np.max(np.abs(ours - ref), axis=0) / np.where(scale > 0, scale, 1.0)


def _assert_matches(res: Smoothed, ref, tol: dict[str, float] | float) -> None:
    times, q, qd, qdd = ref
    np.testing.assert_array_equal(res.time, times)
    for name, ours, theirs in (
        ("q", res.q, q),
        ("qd", res.qd, qd),
        ("qdd", res.qdd, qdd),
    ):
        limit = tol[name] if isinstance(tol, dict) else tol
        err = _rel_err(ours, theirs)
        assert err.max() <= limit, f"{name}: relative error {err.max():.3g} > {limit:.1g} ({err})"


@pytest.fixture(scope="module")
def walk():
    t, y, labels = _read_storage_file(IK)
    model = osim.Model(str(MODEL))
    model.initSystem()
    cs = model.getCoordinateSet()
    rotational = np.array([cs.get(name).getMotionType() == 1 for name in labels])
    return t, y, labels, model, rotational


# --------------------------------------------------------------------------- #
# (1) coordinates: q, q̇, q̈ of the bundled walk
# --------------------------------------------------------------------------- #
def test_bundled_walk_q_qd_qdd_equal_inverse_dynamics_tool_pipeline(walk):
    t, y, _, model, rot = walk
    ref = _opensim_pipeline(osim.Storage(str(IK)), 6.0, (0.0, 2.5), model)
    to_rad = np.where(rot, math.pi / 180.0, 1.0)
    # OpenSim converts after filtering; the pipeline is linear, so either order works.
    after = smooth_opensim(t, y, 6.0)
    after = Smoothed(after.time, after.q * to_rad, after.qd * to_rad, after.qdd * to_rad)
    _assert_matches(after, ref, TOL_BUNDLED)
    before = smooth_opensim(t, y * to_rad, 6.0)
    _assert_matches(before, ref, TOL_BUNDLED)


def test_bundled_walk_time_range_subset_matches_tool(walk):
    t, y, *_ = walk
    ref = _opensim_pipeline(osim.Storage(str(IK)), 6.0, (0.4, 1.7))
    _assert_matches(smooth_opensim(t, y, 6.0, time_range=(0.4, 1.7)), ref, TOL_BUNDLED)


def test_explicit_eval_time_matches_gcvspline_evaluation(walk):
    t, y, *_ = walk
    sto = osim.Storage(str(IK))
    sto.pad(sto.getSize() // 2)
    sto.lowpassIIR(6.0)
    splines = osim.GCVSplineSet(5, sto)
    te = np.linspace(-1.4, 3.9, 37)  # beyond both ends of the padded series, too
    res = smooth_opensim(t, y, 6.0, eval_time=te)
    for d, ours in enumerate((res.q, res.qd, res.qdd)):
        ref = np.array([[splines.evaluate(j, d, x) for j in range(splines.getSize())] for x in te])
        assert _rel_err(ours, ref).max() <= 1e-10


# --------------------------------------------------------------------------- #
# (2) evaluation times = the tool's output time column
# --------------------------------------------------------------------------- #
def test_evaluation_times_are_the_tool_output_times(walk):
    t, y, *_ = walk
    res = smooth_opensim(t, y, 6.0)
    t_id, _, _ = _read_storage_file(ID_STO)
    assert res.time.shape == t_id.shape == (151,)
    assert np.max(np.abs(res.time - t_id)) <= PRINT_HALF_ULP
    # -0.0000005 = -1.25 + 75·dt_min, the padded series resampled at the smallest step
    assert res.time[0] < 0.0 and res.time[0] == pytest.approx(-5.000000125e-07, abs=1e-15)


# --------------------------------------------------------------------------- #
# (3) no filter
# --------------------------------------------------------------------------- #
@pytest.mark.parametrize("cutoff", [-1.0, 0.0])
def test_no_filter_path_equals_opensim_unfiltered(walk, cutoff):
    t, y, *_ = walk
    ref = _opensim_pipeline(osim.Storage(str(IK)), -1.0, (0.0, 2.5))
    res = smooth_opensim(t, y, cutoff)
    np.testing.assert_array_equal(res.time, t)
    _assert_matches(res, ref, TOL_BUNDLED)


# --------------------------------------------------------------------------- #
# other samplings: exactly uniform (no resampling), jittered (resampling)
# --------------------------------------------------------------------------- #
def _synthetic(n: int, t: np.ndarray, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    base = np.column_stack(
        [np.sin(2 * np.pi * 1.3 * t + 0.2), np.cos(2 * np.pi * 0.7 * t) * 3.0 + 0.5 * t]
    )
    return base + 0.02 * rng.normal(size=(n, 2))


@pytest.mark.parametrize("n", [6, 7, 40, 151])
def test_exactly_uniform_sampling_without_resampling_matches_opensim(n):
    t = np.arange(n) * 0.015625  # dyadic step: avgDt == dtMin, lowpassIIR skips resample
    y = _synthetic(n, t, n)
    ref = _opensim_pipeline(_make_storage(t, y), 8.0, (t[0], t[-1]))
    res = smooth_opensim(t, y, 8.0)
    _assert_matches(res, ref, TOL_RANDOM)
    np.testing.assert_array_equal(res.time, t)


# Cut-offs up to 0.9 x Nyquist are the point here: the near-Nyquist warning is expected.
@pytest.mark.filterwarnings("ignore:low-pass cut-off .* is close to the Nyquist frequency")
@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    n=st.integers(6, 90),
    dt=st.floats(0.004, 0.03),
    jitter=st.floats(0.0, 0.3),
    frac=st.floats(0.05, 0.9),
    seed=st.integers(0, 2**31 - 1),
)
def test_jittered_sampling_matches_opensim(n, dt, jitter, frac, seed):
    rng = np.random.default_rng(seed)
    t = 0.3 + np.cumsum(dt * (1.0 + jitter * rng.uniform(-1.0, 1.0, n)))
    y = _synthetic(n, t, seed)
    dt_min = float(np.min(np.diff(t)))  # the pad adds only reflected copies of steps
    cutoff = frac * 0.5 / dt_min
    ref = _opensim_pipeline(_make_storage(t, y), cutoff, (t[0], t[-1]))
    _assert_matches(smooth_opensim(t, y, cutoff), ref, TOL_RANDOM)


def test_jittered_unfiltered_matches_opensim():
    rng = np.random.default_rng(3)
    t = np.cumsum(0.01 * (1.0 + 0.4 * rng.uniform(-1.0, 1.0, 50)))
    y = _synthetic(50, t, 3)
    ref = _opensim_pipeline(_make_storage(t, y), -1.0, (t[0], t[-1]))
    _assert_matches(smooth_opensim(t, y, -1.0), ref, TOL_RANDOM)


# --------------------------------------------------------------------------- #
# (4) loads
# --------------------------------------------------------------------------- #
def _external_force_values(ef, times: np.ndarray) -> dict[str, np.ndarray]:
    return {
        "force": np.array([[ef.getForceAtTime(x).get(c) for c in range(3)] for x in times]),
        "point": np.array([[ef.getPointAtTime(x).get(c) for c in range(3)] for x in times]),
        "torque": np.array([[ef.getTorqueAtTime(x).get(c) for c in range(3)] for x in times]),
    }


def test_loads_at_equals_external_force_on_bundled_grf(walk):
    t, y, *_ = walk
    td, yd, labels = _read_storage_file(GRF)
    model = osim.Model(str(MODEL))
    loads = osim.ExternalLoads(str(GRF_XML), True)
    model.addModelComponent(loads)
    model.initSystem()
    times = np.concatenate(
        [smooth_opensim(t, y, 6.0).time, [-0.01, 0.0, 0.0017, 1.23456, 2.5, 2.51]]
    )
    ours = loads_at(td, yd, times)
    for k in range(loads.getSize()):
        ef = loads.get(k)
        ref = _external_force_values(ef, times)
        for kind, ident in (
            ("force", ef.getForceIdentifier()),
            ("point", ef.getPointIdentifier()),
            ("torque", ef.getTorqueIdentifier()),
        ):
            cols = [j for j, name in enumerate(labels) if name.startswith(ident)]
            assert len(cols) == 3
            err = _rel_err(ours[:, cols], ref[kind])
            assert err.max() <= TOL_LOADS, f"{ef.getName()} {kind}: {err}"


@pytest.mark.parametrize("n", [1, 2, 3, 4, 5, 30])
def test_loads_at_equals_external_force_for_few_rows(n):
    rng = np.random.default_rng(n)
    td = 0.1 + np.cumsum(rng.uniform(0.5, 1.5, n))
    yd = rng.normal(size=(n, 9)) * [100, 800, 50, 0.3, 0.01, 0.2, 5, 10, 2]
    labels = ["F_x", "F_y", "F_z", "P_x", "P_y", "P_z", "T_x", "T_y", "T_z"]
    sto = _make_storage(td, yd, labels)
    model = osim.Model()
    body = osim.Body("b", 1.0, osim.Vec3(0), osim.Inertia(1, 1, 1))
    model.addBody(body)
    model.addJoint(osim.FreeJoint("j", model.getGround(), body))
    ef = osim.ExternalForce(sto, "F_", "P_", "T_", "b", "ground", "ground")
    ef.setName("ef")
    model.addForce(ef)
    model.initSystem()
    ef = osim.ExternalForce.safeDownCast(model.getForceSet().get("ef"))
    times = np.concatenate(
        [[td[0] - 0.7, td[0], td[-1], td[-1] + 0.4], np.linspace(td[0], td[-1], 23)]
    )
    ref = _external_force_values(ef, times)
    ours = loads_at(td, yd, times)
    for kind, cols in (
        ("force", [0, 1, 2]),
        ("point", [3, 4, 5]),
        ("torque", [6, 7, 8]),
    ):
        assert _rel_err(ours[:, cols], ref[kind]).max() <= TOL_LOADS
    assert loads_at(td, yd[:, 0], times).shape == times.shape


# --------------------------------------------------------------------------- #
# end to end: OpenSim's own tool vs OpenSim's solver fed with our kinematics
# --------------------------------------------------------------------------- #
def test_tool_generalized_forces_reproduced_from_our_kinematics(walk, tmp_path, monkeypatch):
    t, y, labels, _, rot = walk
    import shutil

    for f in (MODEL, IK, GRF, GRF_XML):
        shutil.copy(f, tmp_path)
    monkeypatch.chdir(tmp_path)
    tool = osim.InverseDynamicsTool()
    tool.setModelFileName(MODEL.name)
    tool.setCoordinatesFileName(IK.name)
    tool.setExternalLoadsFileName(GRF_XML.name)
    tool.setLowpassCutoffFrequency(6.0)
    tool.setStartTime(0.0)
    tool.setEndTime(2.5)
    excluded = osim.ArrayStr()
    excluded.append("Muscles")
    tool.setExcludedForces(excluded)
    tool.setResultsDir(str(tmp_path))
    tool.setOutputGenForceFileName("id.sto")
    assert tool.run()
    t_tool, tau_tool, tool_labels = _read_storage_file(tmp_path / "id.sto")

    res = smooth_opensim(t, y, 6.0)
    to_rad = np.where(rot, math.pi / 180.0, 1.0)
    q, qd, qdd = res.q * to_rad, res.qd * to_rad, res.qdd * to_rad
    model = osim.Model(MODEL.name)
    model.addModelComponent(osim.ExternalLoads(GRF_XML.name, True))
    state = model.initSystem()
    cs = model.getCoordinateSet()
    u_index = []
    for name in labels:  # where each coordinate's speed sits in the state's u
        for other in labels:
            cs.get(other).setSpeedValue(state, 0.0)
        cs.get(name).setSpeedValue(state, 1.0)
        u_index.append(int(np.argmax([state.getU().get(i) for i in range(state.getNU())])))
    solver = osim.InverseDynamicsSolver(model)
    tau = np.empty_like(q)
    for i, time in enumerate(res.time):
        state.setTime(float(time))
        for j, name in enumerate(labels):
            cs.get(name).setValue(state, float(q[i, j]), False)
            cs.get(name).setSpeedValue(state, float(qd[i, j]))
        udot = osim.Vector(state.getNU(), 0.0)
        for j in range(len(labels)):
            udot.set(u_index[j], float(qdd[i, j]))
        out = solver.solve(state, udot)
        tau[i] = [out.get(u_index[j]) for j in range(len(labels))]
    order = [
        tool_labels.index(n + ("_moment" if r else "_force"))
        for n, r in zip(labels, rot, strict=True)
    ]
    assert np.max(np.abs(t_tool - res.time)) <= PRINT_HALF_ULP
    assert np.max(np.abs(tau_tool[:, order] - tau)) <= PRINT_HALF_ULP + 1e-9


# --------------------------------------------------------------------------- #
# (5) smooth_scipy sanity
# --------------------------------------------------------------------------- #
def test_smooth_scipy_derivatives_of_slow_sines_match_analytic():
    fs, cutoff = 100.0, 6.0
    t = np.arange(0.0, 4.0, 1.0 / fs)
    comps = [
        (0.8, 1.0, 0.3),
        (1.3, 0.4, 1.1),
    ]  # (Hz, amplitude, phase), well below cutoff

    def f(nu):
        total = np.zeros_like(t)
        for hz, amp, ph in comps:
            w = 2 * np.pi * hz
            total += amp * w**nu * np.sin(w * t + ph + nu * np.pi / 2)
        return total

    res = smooth_scipy(t, np.column_stack([f(0), -f(0)]), cutoff)
    inner = (t > 0.25) & (t < t[-1] - 0.25)
    for nu, ours, tol in ((0, res.q, 2e-3), (1, res.qd, 2e-3), (2, res.qdd, 1e-2)):
        ref = f(nu)
        scale = np.max(np.abs(ref))
        assert np.max(np.abs(ours[inner, 0] - ref[inner])) <= tol * scale
        assert np.max(np.abs(ours[inner, 1] + ref[inner])) <= tol * scale
    raw = smooth_scipy(t, f(0), 0.0)  # no filter: the cubic spline alone
    assert np.max(np.abs(raw.q - f(0))) == pytest.approx(0.0, abs=1e-12)
    assert raw.q.shape == t.shape


def test_smooth_scipy_accepts_rounded_timestamps(walk):
    t, y, *_ = walk
    res = smooth_scipy(t, y, 6.0, eval_time=t[10:20])
    assert res.q.shape == (10, y.shape[1])


# --------------------------------------------------------------------------- #
# (6) validation
# --------------------------------------------------------------------------- #
def test_validation_errors_name_the_problem():
    t = np.arange(20) / 60.0
    y = np.zeros((20, 3))
    bad = y.copy()
    bad[7, 2] = np.nan
    with pytest.raises(GaitDataError, match=r"sample 7, column 2"):
        smooth_opensim(t, bad)
    with pytest.raises(GaitDataError, match=r"sample 7, column 2"):
        smooth_scipy(t, bad)
    with pytest.raises(GaitDataError, match=r"sample 7, column 2"):
        loads_at(t, bad, t)
    t_bad = t.copy()
    t_bad[5] = t_bad[4]
    with pytest.raises(GaitDataError, match=r"strictly increasing.*sample 5"):
        smooth_opensim(t_bad, y)
    with pytest.raises(GaitDataError, match=r"strictly increasing.*sample 5"):
        loads_at(t_bad, y, t)
    t_inf = t.copy()
    t_inf[3] = np.inf
    with pytest.raises(GaitDataError, match=r"sample 3"):
        smooth_opensim(t_inf, y)
    with pytest.raises(GaitDataError, match=r"at least 6 samples, got 5"):
        smooth_opensim(t[:5], y[:5])
    with pytest.raises(GaitDataError, match=r"at least \d+ samples, got 10"):
        smooth_scipy(t[:10], y[:10])
    with pytest.raises(GaitDataError, match=r"Nyquist"):
        smooth_opensim(t, y, 30.5)
    with pytest.raises(GaitDataError, match=r"Nyquist"):
        smooth_scipy(t, y, 31.0)
    with pytest.raises(GaitDataError, match=r"rows"):
        smooth_opensim(t, y[:-1])
    t_nonuni = t.copy()
    t_nonuni[10:] += 0.004
    with pytest.raises(GaitDataError, match=r"uniform sampling.*sample 9 to 10"):
        smooth_scipy(t_nonuni, y)
    smooth_opensim(t_nonuni, y)  # resamples as OpenSim does
    with pytest.raises(GaitDataError, match=r"no frames"):
        smooth_opensim(t, y, time_range=(5.0, 6.0))
    with pytest.raises(GaitDataError, match=r"order"):
        smooth_scipy(t, y, order=0)
