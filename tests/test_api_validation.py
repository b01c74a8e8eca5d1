"""Input validation at the public API: every bad argument is a RobowalkError subclass
whose message names the argument (or sample/column) and what was expected.

Explicit cases first (one per kind of mistake a user makes), then hypothesis: random
shapes, dtypes and values (NaN, ±Inf, huge, negative, strings, dicts...) for every public
function, whose outcome must be a result or a package exception, never anything else.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable
from typing import Any

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

import robowalk as rw
from robowalk import (
    ConfigError,
    Design,
    GaitDataError,
    InfeasibleDesignError,
    LoadsFileError,
    ModelFileError,
    MotionFileError,
    RobowalkError,
)
from strategies import FUZZ, SPECIAL_FLOATS, outcome


def raises(cls: type[Exception], fragment: str, f: Callable[[], Any]) -> RobowalkError:
    with pytest.raises(cls) as info:
        f()
    assert fragment in str(info.value), str(info.value)
    return info.value


# -- HumanModel ------------------------------------------------------------------------

Z = np.zeros(10)
Q = np.array([0, 0, 0.95, 0, 0, 0, 0, 0, 0, 0], dtype=float)


@pytest.mark.parametrize(
    ("q", "cls", "fragment"),
    [
        (np.full(10, np.nan), GaitDataError, "q[0, 0] = nan is not finite (sample 0, coordinate"),
        ({}, ConfigError, "q must be an array of real numbers, got dict"),
        ("abc", ConfigError, "q must be an array of real numbers"),
        (None, ConfigError, "q must be an array of real numbers"),
        (Q + 1j, ConfigError, "complex"),
        ([[1, 2], [3]], ConfigError, "q must be an array of real numbers"),
        (np.zeros((2, 2, 10)), ConfigError, "expected (10,) or (n, 10)"),
        (np.zeros(9), ConfigError, "q has shape (9,); expected (10,) or (n, 10)"),
        (np.array([object()] * 10), ConfigError, "dtype object"),
    ],
)
def test_inverse_dynamics_rejects_bad_q(model, q, cls, fragment) -> None:
    raises(cls, fragment, lambda: model.inverse_dynamics(q, Z, Z))


def test_nan_is_located_by_sample_and_coordinate(model) -> None:
    q = np.tile(Q, (5, 1))
    q[3, model.coordinate_index("knee_angle_r")] = np.inf
    e = raises(GaitDataError, "sample 3, coordinate 'knee_angle_r'", lambda: model.mass_matrix(q))
    assert "qd" not in str(e)
    raises(GaitDataError, "qd[3, 4]", lambda: model.center_of_mass(np.tile(Q, (5, 1)), q, q))


def test_mismatched_state_shapes(model) -> None:
    raises(
        ConfigError,
        "q, qd, qdd must have the same shape",
        lambda: model.inverse_dynamics(np.zeros((3, 10)), np.zeros((2, 10)), np.zeros((3, 10))),
    )


def test_integer_and_boolean_arrays_are_numbers(model) -> None:
    a = model.mass_matrix(np.zeros(10, dtype=int))
    np.testing.assert_array_equal(a, model.mass_matrix(np.zeros(10, dtype=bool)))


def test_empty_trial_gives_empty_answer(model) -> None:
    e = np.zeros((0, 10))
    assert model.inverse_dynamics(e, e, e).shape == (0, 10)


@pytest.mark.parametrize(
    ("loads", "cls", "fragment"),
    [
        ("abc", ConfigError, "loads: expected a list of PointLoad"),
        ([{}], ConfigError, "loads[0]: expected a PointLoad, got dict"),
        ([rw.PointLoad("nobody", (0, 0), (0, 0))], ConfigError, "no body or frame named"),
        ([rw.PointLoad("calcn_r", (np.nan, 0), (0, 0))], GaitDataError, "loads[0].point"),
        ([rw.PointLoad("calcn_r", (0, 0), (0, 0), np.zeros(5))], ConfigError, "loads[0].torque"),
        ([rw.PointLoad("calcn_r", (0, 0), "x")], ConfigError, "loads[0].force must be an array"),
        ([rw.PointLoad(3, (0, 0), (0, 0))], ConfigError, "expected a body or frame name"),
        (np.zeros(3), ConfigError, "loads array has shape (3,)"),
    ],
)
def test_bad_loads(model, loads, cls, fragment) -> None:
    raises(cls, fragment, lambda: model.inverse_dynamics(Q, Z, Z, loads))


def test_newton_euler_takes_point_loads(model) -> None:
    load = [rw.PointLoad("calcn_r", (0.1, 0.0), (0.0, 300.0))]
    tau, _ = model.newton_euler(Q, Z, Z, load)
    np.testing.assert_allclose(tau, model.inverse_dynamics(Q, Z, Z, load), atol=1e-9)


@pytest.mark.parametrize(
    ("call", "fragment"),
    [
        (lambda m: m.point_kinematics("calcn_r", (np.nan, 0), Q), "point[0] = nan"),
        (lambda m: m.point_kinematics("calcn_r", (0, 0, 0), Q), "point has shape (3,)"),
        (lambda m: m.point_kinematics(3, (0, 0), Q), "body 3: expected a body or frame name"),
        (lambda m: m.body_index(None), "expected a body or frame name"),
        (lambda m: m.point_jacobian("calcn_r", (0, 0), np.zeros(9)), "q has shape (9,)"),
        (lambda m: m.bias_forces(Q, "x"), "qd must be an array of real numbers"),
        (lambda m: m.gravity_forces([np.inf] * 10), "q[0, 0] = inf"),
        (lambda m: m.coordinate_index("knee"), "has no coordinate 'knee'"),
    ],
)
def test_kinematics_arguments(model, call, fragment) -> None:
    with pytest.raises(RobowalkError) as info:
        call(model)
    assert fragment in str(info.value)


def test_from_osim_needs_a_path() -> None:
    raises(ModelFileError, "expected a file path", lambda: rw.HumanModel.from_osim(None))
    raises(ModelFileError, "cannot read", lambda: rw.HumanModel.from_osim("/no/such.osim"))


# -- Gait ------------------------------------------------------------------------------


def test_gait_checks_its_arrays(gait) -> None:
    def remake(**kw: Any) -> rw.Gait:
        fields = {
            "time": gait.time,
            "q": gait.q,
            "qd": gait.qd,
            "qdd": gait.qdd,
            "phase": gait.phase,
            "coordinate_names": gait.coordinate_names,
        }
        fields.update(kw)
        return rw.Gait(**fields)

    q = gait.q.copy()
    q[7, 4] = np.nan
    raises(GaitDataError, "Gait.q[7, 4] = nan is not finite (sample 7", lambda: remake(q=q))
    t = gait.time.copy()
    t[5] = t[4]
    raises(GaitDataError, "sample 5", lambda: remake(time=t))
    raises(GaitDataError, "Gait.qd has shape (151, 9)", lambda: remake(qd=gait.qd[:, :9]))
    raises(GaitDataError, "Gait.phase[0] = 'WALK'", lambda: remake(phase=["WALK"] * 151))
    raises(GaitDataError, "Gait.time must be a 1-D array", lambda: remake(time=np.zeros(0)))
    assert remake().n_samples == gait.n_samples


@pytest.mark.parametrize(
    ("which", "fragment"),
    [
        ("x", "window 'x': expected one of DSP, SSP_L, SSP_R, FLIGHT, 'SSP', 'all'"),
        ("FLIGHT", "window 'FLIGHT' has no samples in this gait"),
        ([], "the index list is empty"),
        (np.zeros(151, bool), "the boolean mask has no samples"),
        (np.zeros(3, bool), "a boolean window needs shape (151,)"),
        ([1.5], "1-D integer indices"),
        ([[1]], "1-D integer indices"),
        ([3, -1], "window index -1 (position 1) is outside the gait's samples [0, 150]"),
        ([151], "window index 151"),
        ({}, "a window is a phase name"),
        (None, "a window is a phase name"),
    ],
)
def test_bad_windows(gait, which, fragment) -> None:
    raises(ConfigError, fragment, lambda: gait.window(which))


def test_window_accepts_lists(gait) -> None:
    np.testing.assert_array_equal(gait.window([3, 1]), [3, 1])
    assert gait.window([True] * 151).size == 151


@pytest.mark.parametrize(
    ("kw", "cls", "fragment"),
    [
        ({"lowpass_hz": "a"}, ConfigError, "lowpass_hz = 'a' must be a real number"),
        ({"lowpass_hz": math.nan}, GaitDataError, "cutoff_hz must be finite"),
        ({"resample_hz": 0}, ConfigError, "resample_hz = 0.0 must be a positive rate"),
        ({"resample_hz": 1e-3}, ConfigError, "fewer than 2 samples"),
        ({"resample_hz": 1e9}, ConfigError, "at most"),
        ({"method": "x"}, ConfigError, "method 'x'"),
        ({"phase_from": "grf"}, ConfigError, "needs a GRF"),
        ({"contact_tolerance": -1}, ConfigError, "contact_tolerance = -1.0 m must be ≥ 0"),
        ({"model": "m"}, ConfigError, "model: expected a HumanModel or ExactModel, got str"),
    ],
)
def test_from_opensim_settings(model, kw, cls, fragment) -> None:
    kw = {"model": model, **kw}
    raises(cls, fragment, lambda: rw.Gait.from_opensim(rw.datasets.WALK_MOTION, **kw))


def test_from_opensim_paths(model) -> None:
    raises(MotionFileError, "motion_path: expected a file path", lambda: rw.Gait.from_opensim(None))
    raises(
        LoadsFileError,
        "grf: expected an ExternalLoads .xml path",
        lambda: rw.Gait.from_opensim(rw.datasets.WALK_MOTION, grf=3, model=model),
    )


# -- Design, Device, Attachment, bounds ------------------------------------------------


@pytest.mark.parametrize(
    ("kw", "fragment"),
    [
        ({"L": -1}, "Design.L = -1.0 m must be positive"),
        ({"r": 0}, "Design.r = 0.0 m must be positive"),
        ({"L": "a"}, "Design.L = 'a' must be a finite number"),
        ({"R": math.nan}, "Design.R = nan must be a finite number"),
        ({"theta_opt_deg": math.inf}, "Design.theta_opt_deg = inf"),
        ({"L": True}, "Design.L = True must be a finite number"),
        ({"L": 440.0}, "lengths are in metres"),
        ({"o_dx": 50.0}, "Design.o_dx = 50.0 m is not a plausible offset"),
        ({"L": None}, "Design.L = None"),
    ],
)
def test_bad_designs(kw, fragment) -> None:
    args = {"L": 0.5, "r": 0.5, "R": 0.3, "theta_opt_deg": 30.0, **kw}
    raises(ConfigError, fragment, lambda: Design(**args))


def test_design_accepts_numpy_numbers() -> None:
    d = Design(np.float32(0.5), np.array(0.5), np.int64(1), 30)
    assert (d.L, d.r, d.R) == (0.5, 0.5, 1.0)
    raises(ConfigError, "a design vector has 4 or 7 entries", lambda: Design.from_vector([1, 2]))
    raises(ConfigError, "design vector must be an array", lambda: Design.from_vector("abc"))


@pytest.mark.parametrize(
    ("make", "fragment"),
    [
        (lambda: rw.Device(theta_r_deg="a"), "Device.theta_r_deg = 'a' must be a real number"),
        (lambda: rw.Device(theta_r_deg=180), "must lie in (0, 180)"),
        (lambda: rw.Device(m1=-1), "Device.m1 = -1.0 (kg) must be ≥ 0"),
        (lambda: rw.Device(m2=math.nan), "Device.m2 = nan must be finite"),
        (lambda: rw.Attachment(o="ab"), "Attachment.o must be an array of real numbers"),
        (lambda: rw.Attachment(e=(0.0, math.nan)), "Attachment.e = (0.0, nan)"),
        (lambda: rw.Attachment(e=(0.0, 0.0, 0.0)), "must be two finite numbers"),
        (lambda: rw.Attachment(o=(100.0, 0.0)), "lengths are in metres"),
    ],
)
def test_bad_device_settings(make, fragment) -> None:
    raises(ConfigError, fragment, make)


# -- AugmentedModel, analyze, evaluate -------------------------------------------------


def test_augmented_model_arguments(model, gait) -> None:
    raises(ConfigError, "gait: expected a Gait, got str", lambda: rw.AugmentedModel(model, "g"))
    raises(ConfigError, "model: expected a HumanModel", lambda: rw.AugmentedModel(None, gait))
    raises(ConfigError, "p = 1.5 must lie in [0, 1]", lambda: rw.AugmentedModel(model, gait, 1.5))
    raises(
        ConfigError, "p = nan must lie in [0, 1]", lambda: rw.AugmentedModel(model, gait, math.nan)
    )
    raises(
        ConfigError, "p = 'a' must be a real number", lambda: rw.AugmentedModel(model, gait, "a")
    )
    raises(
        ConfigError,
        "device: expected a Device",
        lambda: rw.AugmentedModel(model, gait, device={"m1": 3}),
    )


@pytest.mark.parametrize(
    ("kw", "fragment"),
    [
        ({"objective": "x"}, "objective 'x': expected 'hmil' or 'force_torque'"),
        ({"weights": (-1, 1, 1, 1)}, "weights['knee'] = -1.0 must be ≥ 0"),
        ({"weights": {"fx": math.nan}}, "weights['fx'] = nan must be finite"),
        ({"weights": {"zz": 1}}, "unknown weight 'zz'"),
        ({"weights": "ab"}, "weights must be a dict by name or a tuple"),
        ({"weights": (1, 1, 1, 1, 1)}, "takes 4 weights in this order, got 5"),
        ({"weights": (1, 1)}, "takes 4 weights in this order, got 2"),
        ({"weights": ("a", 1, 1, 1)}, "weights['knee'] = 'a' must be a real number"),
        ({"weights": (0, 0, 0, 0)}, "every weight of hmil"),
        ({"weights": {"knee": 0, "tm_left": 0, "tm_right": 0}}, "every weight of hmil"),
        ({"weights": (1e300, 1, 1, 1)}, "weights['knee'] = 1e+300 is too large"),
        ({"objective": "force_torque", "weights": (1, 1, 1)}, "J₁/J₂"),
        ({"constraints": {"zz": 1}}, "unknown constraint 'zz'"),
        ({"constraints": {"theta2_min_deg": "a"}}, "constraints['theta2_min_deg'] = 'a'"),
        ({"constraints": {"reach_scale": 0}}, "constraints['reach_scale'] = 0.0 must be > 0"),
        ({"constraints": {"seat": "no"}}, "constraints['seat'] = 'no' must be True or False"),
        ({"constraints": [1]}, "constraints must be a dict"),
        ({"window": "xx"}, "window 'xx'"),
        ({"design": [1, 2]}, "a design vector has 4 or 7 entries"),
    ],
)
def test_analyze_arguments(aug, kw, fragment) -> None:
    raises(ConfigError, fragment, lambda: rw.analyze(aug, **kw))


def test_analyze_model_argument(gait) -> None:
    raises(
        ConfigError,
        "model: expected a HumanModel, an ExactModel or an AugmentedModel",
        lambda: rw.analyze("m"),
    )


@pytest.mark.parametrize(
    ("designs", "fragment"),
    [
        (np.full((2, 4), np.nan), "designs[0, 0] = nan is not finite"),
        (np.zeros((2, 5)), "designs has shape (2, 5); expected (4,), (7,), (m, 4) or (m, 7)"),
        (np.zeros((3, 0)), "designs has shape (3, 0)"),
        (np.zeros((1, 2, 4)), "designs has shape (1, 2, 4)"),
        (-np.ones((2, 4)), "designs[0, 0] (L) = -1.0 m must be positive"),
        ({"L": 1}, "designs must be an array of real numbers, got dict"),
    ],
)
def test_evaluate_arguments(aug, designs, fragment) -> None:
    raises(ConfigError, fragment, lambda: aug.evaluate(designs))


# -- infeasible designs ----------------------------------------------------------------


def test_unreachable_design_names_first_sample_and_reason(aug) -> None:
    window = aug.window("SSP_L")
    e = raises(
        InfeasibleDesignError,
        "cannot reach the user's foot at any of the",
        lambda: rw.analyze(aug, design=Design(0.3, 0.3, 0.3, 30)),
    )
    k = int(window[0])
    assert e.sample == k
    assert e.time == pytest.approx(aug.gait.time[k])
    reach = aug.reach()[k]
    assert f"first at sample {k} (t = {aug.gait.time[k]:.4f} s)" in str(e)
    assert f"|E − O| = {reach[0]:.3f} m > L + r = 0.600 m at the left leg" in str(e)
    assert e.reason and e.reason in str(e)


def test_too_long_links_are_the_other_bound(aug) -> None:
    e = raises(
        InfeasibleDesignError,
        "< |L − r| = 1.500 m",
        lambda: rw.analyze(aug, design=Design(2.0, 0.5, 0.3, 30)),
    )
    assert e.sample == int(aug.window("SSP_L")[0])


def test_extended_design_reach_includes_offsets(aug) -> None:
    # O moved 5 m forward: |E − O| is about 5 m, which the default reach() does not know.
    d = Design(0.55, 0.55, 0.2, 30, o_dx=5.0)
    e = raises(InfeasibleDesignError, "L + r = 1.100 m", lambda: rw.analyze(aug, design=d))
    k = e.sample
    assert 4.5 < aug.reach(d)[k].min() < 6.0
    # With zero offsets, the Python computation equals the core's.
    plain = Design(0.55, 0.55, 0.2, 30, o_dx=1e-300)
    np.testing.assert_allclose(aug.reach(plain), aug.reach(), atol=1e-12)


def test_partly_reachable_design_is_analyzed(aug, tmp_path) -> None:
    reach = aug.reach().max(axis=1)
    window = aug.window("all")
    # L + r between the smallest and largest per-sample reach: some samples reach.
    total = float(np.median(reach[window]))
    a = rw.analyze(aug, design=Design(total / 2, total / 2 + 1e-3, 0.3, 30), window="all")
    assert 0 < a.reachable.sum() < a.reachable.size
    assert np.all(np.isnan(a.motor_torque[~a.reachable]))
    assert not a.feasible[~a.reachable].any()
    out = a.save(tmp_path / "partial")
    sto = rw.io.storage.read_storage(out / "analysis.sto")
    assert sto.data.shape[0] == a.reachable.sum()
    assert len((out / "analysis.csv").read_text().splitlines()) == a.reachable.size + 1


def test_evaluate_scores_or_refuses_unreachable(aug) -> None:
    x = np.array([[0.1, 0.1, 0.3, 0.5], [0.55, 0.55, 0.2, 0.52]])
    scores = aug.evaluate(x)
    assert scores["samples"][0] == 0 and scores["violation"][0] > 0
    e = raises(
        InfeasibleDesignError, "designs[0]: design", lambda: aug.evaluate(x, require_reachable=True)
    )
    assert e.sample == int(aug.window("SSP_L")[0])
    aug.evaluate(x[1:], require_reachable=True)


# -- optimize --------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("kw", "cls", "fragment"),
    [
        ({"particles": 0}, ConfigError, "particles = 0 must be an integer ≥ 1"),
        ({"iterations": 0}, ConfigError, "iterations = 0 must be an integer ≥ 1"),
        ({"particles": 2.5}, ConfigError, "particles = 2.5"),
        ({"particles": True}, ConfigError, "particles = True"),
        ({"particles": 10**9}, ConfigError, "particles = 1000000000 is too large"),
        ({"iterations": 2**64}, ConfigError, "is too large"),
        (
            {"strategy": "per-sample", "iterations_per_sample": 10**7},
            ConfigError,
            "window samples",
        ),
        ({"iterations_per_sample": 0}, ConfigError, "iterations_per_sample = 0"),
        ({"strategy": "x"}, ConfigError, "strategy 'x': expected one of"),
        ({"strategy": None}, ConfigError, "strategy None"),
        ({"bounds": {"L": (0.5, 0.5)}}, ConfigError, "the lower bound must be below the upper"),
        ({"bounds": {"L": (0.6, 0.5)}}, ConfigError, "bounds['L'] = (0.6, 0.5)"),
        ({"bounds": {"L": (math.nan, 0.5)}}, ConfigError, "bounds['L'] lower = nan must be finite"),
        ({"bounds": {"r": (0.1, math.inf)}}, ConfigError, "bounds['r'] upper = inf"),
        ({"bounds": {"L": "ab"}}, ConfigError, "expected a (lower, upper) pair"),
        ({"bounds": [1, 2]}, ConfigError, "bounds must be a dict"),
        ({"bounds": {"q": (1, 2)}}, ConfigError, "unknown design variable 'q'"),
        ({"bounds": {"o_dx": (0, 0.1)}}, ConfigError, "set extended=True"),
        ({"bounds": {"L": (-0.1, 0.5)}}, ConfigError, "lengths must stay positive"),
        ({"bounds": {"L": (250, 650)}}, ConfigError, "bounds are in metres"),
        ({"weights": (-1, 1, 1, 1)}, ConfigError, "weights['knee'] = -1.0 must be ≥ 0"),
        ({"weights": (1,)}, ConfigError, "takes 4 weights in this order, got 1"),
        ({"bounds": {"theta_opt_deg": (0, 180)}}, ConfigError, "outside the geometric range"),
        ({"bounds": {"theta_opt_deg": (10, 155)}}, ConfigError, "(0°, 150°)"),
        ({"weights": {"knee": math.inf}}, ConfigError, "weights['knee'] = inf must be finite"),
        ({"window": []}, ConfigError, "the index list is empty"),
        ({"window": "FLIGHT"}, ConfigError, "has no samples"),
        ({"seed": -1}, ConfigError, "seed = -1"),
        ({"seed": 2**64}, ConfigError, "seed = 18446744073709551616"),
        ({"progress": "yes"}, ConfigError, "progress = 'yes'"),
        ({"time_budget": -1}, ConfigError, "time_budget = -1.0 must be > 0"),
        ({"stall_iterations": 0}, ConfigError, "stall_iterations = 0"),
        ({"inertia": -1}, ConfigError, "PSO inertia = -1"),
        ({"swarms": 0}, ConfigError, "swarms = 0 must be an integer ≥ 1"),
        ({"swarms": 5}, ConfigError, "swarms = 5 must be in [1, particles = 4]"),
        ({"topology": "star"}, ConfigError, "topology = 'star'"),
        ({"polish": -1}, ConfigError, "polish = -1"),
        ({"callback": 3}, ConfigError, "callback = 3"),
        ({"progress": print}, ConfigError, "a function goes to callback="),
        (
            {"bounds": {"L": (0.25, 0.3), "r": (0.25, 0.3)}},
            InfeasibleDesignError,
            "|E − O| = 0.972 m > L + r ≤ 0.600 m at the left leg",
        ),
        (
            {"bounds": {"L": (2.0, 3.0), "r": (0.25, 0.3)}},
            InfeasibleDesignError,
            "< |L − r| ≥ 1.700 m",
        ),
    ],
)
def test_optimize_arguments(aug, kw, cls, fragment) -> None:
    args = {"particles": 4, "iterations": 2, "progress": False, **kw}
    raises(cls, fragment, lambda: rw.optimize(aug, **args))


def test_optimize_with_p_outside_unit_interval(model, gait) -> None:
    raises(ConfigError, "p = 2.0 must lie in [0, 1]", lambda: rw.optimize(model, gait, p=2))
    raises(ConfigError, "p = -0.1", lambda: rw.optimize(model, gait, p=-0.1))


def test_optimize_unreachable_extended_box(aug) -> None:
    e = raises(
        InfeasibleDesignError,
        "no design within the bounds reaches the user's feet",
        lambda: rw.optimize(
            aug,
            particles=6,
            iterations=2,
            progress=False,
            extended=True,
            bounds={"L": (0.25, 0.3), "r": (0.25, 0.3)},
        ),
    )
    assert e.sample is not None and e.reason


def test_inverse_dynamics_arguments(model, gait) -> None:
    raises(ConfigError, "loads 'x'", lambda: rw.inverse_dynamics(model, gait, loads="x"))
    raises(ConfigError, "gait: expected a Gait", lambda: rw.inverse_dynamics(model, {}))
    raises(ConfigError, "model: expected a HumanModel", lambda: rw.inverse_dynamics(None, gait))


# -- hypothesis: random shapes and values ----------------------------------------------

_FLOATS = st.one_of(st.floats(allow_nan=True, allow_infinity=True, width=64), SPECIAL_FLOATS)
_SHAPES = hnp.array_shapes(min_dims=0, max_dims=3, min_side=0, max_side=12)
_DTYPES = st.sampled_from([np.float64, np.float32, np.int64, np.bool_, np.complex128, np.str_])


def _arrays() -> st.SearchStrategy[Any]:
    numeric = hnp.arrays(np.float64, _SHAPES, elements=_FLOATS)
    typed = _DTYPES.flatmap(lambda dt: hnp.arrays(dt, _SHAPES))
    gaitlike = st.integers(0, 6).flatmap(
        lambda n: hnp.arrays(np.float64, st.sampled_from([(10,), (n, 10)]), elements=_FLOATS)
    )
    odd = st.sampled_from([None, {}, "q", [[1.0, 2.0], [3.0]], object(), 3.0, [np.nan] * 10])
    return st.one_of(numeric, typed, gaitlike, gaitlike, odd)


@FUZZ
@given(_arrays(), _arrays(), _arrays())
def test_random_states_for_every_model_method(model, q, qd, qdd) -> None:
    for call in (
        lambda: model.inverse_dynamics(q, qd, qdd),
        lambda: model.joint_reactions(q, qd, qdd),
        lambda: model.newton_euler(q, qd, qdd),
        lambda: model.mass_matrix(q),
        lambda: model.bias_forces(q, qd),
        lambda: model.gravity_forces(q),
        lambda: model.center_of_mass(q, qd, qdd),
        lambda: model.point_kinematics("calcn_r", (0.1, 0.0), q, qd, qdd),
        lambda: model.point_jacobian("toes_l", (0.0, 0.0), q),
        lambda: model.body_poses(q),
    ):
        result = outcome(call)
        if isinstance(result, np.ndarray) and result.size:
            # Finite states in, an answer out (huge states may overflow to inf, not crash).
            assert result.dtype == np.float64


@FUZZ
@given(
    st.one_of(
        st.text(max_size=8),
        st.sampled_from(["SSP", "all", "SSP_L", "SSP_R", "DSP", "FLIGHT"]),
        hnp.arrays(np.int64, st.integers(0, 8), elements=st.integers(-200, 200)),
        hnp.arrays(np.bool_, st.sampled_from([(151,), (5,)])),
        _arrays(),
    )
)
def test_random_windows(gait, which) -> None:
    result = outcome(lambda: gait.window(which))
    if isinstance(result, np.ndarray):
        assert result.size > 0 and result.min() >= 0 and result.max() < gait.n_samples


_PARAM = st.one_of(
    _FLOATS, st.integers(-(10**6), 10**6), st.sampled_from([None, "a", True, (), {}, [0.5]])
)


@FUZZ
@given(_PARAM, _PARAM, _PARAM, _PARAM, st.sampled_from([(), (0.0, 0.0, 0.0)]))
def test_random_design_parameters(length, r, radius, theta, extra) -> None:
    kw = dict(zip(("o_dx", "o_dy", "e_dx"), extra, strict=False))
    result = outcome(lambda: Design(length, r, radius, theta, **kw))
    if isinstance(result, Design):
        assert result.L > 0 and math.isfinite(result.theta_opt_deg)


@FUZZ
@given(
    st.floats(0.01, 3.0),
    st.floats(0.01, 3.0),
    st.floats(0.01, 3.0),
    st.floats(-720, 720),
    st.lists(st.floats(-0.5, 0.5), min_size=3, max_size=3),
    st.sampled_from(["SSP_L", "SSP_R", "SSP", "all", "DSP"]),
    st.sampled_from(["hmil", "force_torque"]),
    st.booleans(),
)
def test_random_designs_analyze(aug, length, r, radius, theta, offsets, window, objective, slow):
    o_dx, o_dy, e_dx = offsets if slow else (0.0, 0.0, 0.0)
    d = outcome(lambda: Design(length, r, radius, theta, o_dx, o_dy, e_dx))
    if not isinstance(d, Design):
        assert not 0 < theta < 180 and "outside its geometric range" in str(d)
        return
    result = outcome(
        lambda: rw.analyze(aug, design=d, window=window, objective=objective, slow=slow)
    )
    if isinstance(result, InfeasibleDesignError):
        assert result.sample in aug.window(window)
        assert "cannot reach" in str(result)
    elif isinstance(result, rw.Analysis):
        assert result.reachable.any()
        assert np.all(np.isfinite(result.motor_torque[result.reachable]))


@FUZZ
@given(
    st.fixed_dictionaries(
        {},
        optional={
            "particles": st.one_of(st.integers(-2, 6), _PARAM),
            "iterations": st.one_of(st.integers(-2, 3), _PARAM),
            "seed": st.one_of(st.integers(-5, 2**65), _PARAM),
            "strategy": st.sampled_from(["hmil", "whole-gait", "per-sample", "x", None]),
            "bounds": st.one_of(
                st.dictionaries(
                    st.sampled_from(["L", "r", "R", "theta_opt_deg", "o_dx", "zz"]),
                    st.tuples(_PARAM, _PARAM),
                    max_size=3,
                ),
                _PARAM,
            ),
            "weights": st.one_of(st.lists(_FLOATS, max_size=5).map(tuple), _PARAM),
            "p": _PARAM,
            "window": st.one_of(st.sampled_from(["SSP_L", "SSP", "all", "xx", []]), _PARAM),
            "iterations_per_sample": st.one_of(st.integers(-1, 2), _PARAM),
            "extended": st.booleans(),
            "time_budget": st.one_of(st.none(), _PARAM),
            "stall_iterations": st.one_of(st.none(), st.integers(-1, 3)),
        },
    )
)
def test_random_optimize_arguments(model, gait, kw) -> None:
    kw = {"particles": 3, "iterations": 2, **kw, "progress": False}
    if kw.get("strategy") == "per-sample":
        kw["window"] = [int(gait.window("SSP_L")[0])]  # keep strategy 1 to one sample
    result = outcome(lambda: rw.optimize(model, gait, **kw))
    if isinstance(result, rw.OptimizeResult):
        assert math.isfinite(result.fun) or result.violation > 0
        assert result.nit >= 1


def test_unreachable_analysis_on_request(aug, tmp_path) -> None:
    a = rw.analyze(aug, design=Design(0.3, 0.3, 0.3, 30), require_reachable=False)
    assert not a.reachable.any() and not a.feasible.any()
    assert math.isnan(a.peak_motor_torque) and math.isnan(a.summary()["rms_motor_torque"])
    out = a.save(tmp_path / "unreachable")
    assert sorted(p.name for p in out.iterdir()) == [
        ".robowalk-results.json",
        "analysis.csv",
        "summary.json",
    ]


def test_a_cutoff_near_nyquist_warns(model) -> None:
    """29.9 Hz on 60 Hz data is accepted by OpenSim's rule but gives knee moments of tens
    of thousands of N·m: a warning says the result is mostly noise."""
    with pytest.warns(UserWarning, match="close to the Nyquist frequency 30 Hz"):
        noisy = rw.Gait.from_opensim(
            rw.datasets.WALK_MOTION, rw.datasets.WALK_GRF, model=model, lowpass_hz=29.9
        )
    assert np.abs(rw.inverse_dynamics(model, noisy).column("knee_angle_r")).max() > 1000
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        rw.Gait.from_opensim(
            rw.datasets.WALK_MOTION, rw.datasets.WALK_GRF, model=model, lowpass_hz=6
        )


def test_reprs_are_short_and_exact(model, gait) -> None:
    text = repr(rw.inverse_dynamics(model, gait))
    assert len(text) < 120 and "151 samples" in text and "-0.000" not in text
    assert "0.000–2.500 s" in repr(gait)
