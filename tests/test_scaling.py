"""Scaled subjects (docs/population.md §1–2): OpenSim's ScaleTool, and dynamic similarity.

The model check runs OpenSim 4.6's own ScaleTool (manual, uniform scale factors on every
body, ``preserve_mass_distribution``) on the bundled ``subject01_ideal.osim``, reads the
file it writes with ``HumanModel.from_osim`` and compares its inverse dynamics with
``HumanModel.scaled``'s on random states, to round-off.
"""

from __future__ import annotations

import math
import pickle

import numpy as np
import pytest

import robowalk
from robowalk import datasets, scaling

#: (length ratio, new mass in kg) of the subjects checked against OpenSim.
SIZES = ((1.1, 85.0), (0.9, 55.0), (1.0, 72.6))


@pytest.fixture(scope="module")
def model() -> robowalk.HumanModel:
    return robowalk.HumanModel.from_osim(datasets.path("subject01_ideal.osim"), joints="ideal")


@pytest.fixture(scope="module")
def gait(model: robowalk.HumanModel) -> robowalk.Gait:
    return robowalk.Gait.default(model)


def _states(n: int = 40, seed: int = 0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    q = rng.uniform(-1.0, 1.0, (n, 10))
    q[:, 2] += 0.95
    return q, rng.normal(0.0, 2.0, (n, 10)), rng.normal(0.0, 5.0, (n, 10))


def _opensim_scale(source: str, factor: float, mass: float, out: str) -> None:
    osim = pytest.importorskip("opensim")
    osim.Logger.setLevelString("error")
    generic = osim.Model(source)  # kept alive while its BodySet is read
    bodies = generic.getBodySet()
    tool = osim.ScaleTool()
    tool.setSubjectMass(mass)
    tool.getGenericModelMaker().setModelFileName(source)
    scaler = tool.getModelScaler()
    scaler.setApply(True)
    order = osim.ArrayStr()
    order.append("manualScale")
    scaler.setScalingOrder(order)
    for i in range(bodies.getSize()):
        scale = osim.Scale()
        scale.setSegmentName(bodies.get(i).getName())
        scale.setScaleFactors(osim.Vec3(factor, factor, factor))
        scale.setApply(True)
        scaler.addScale(scale)
    scaler.setPreserveMassDist(True)
    scaler.setOutputModelFileName(out)
    # The ScaleTool's scaling step (ScaleTool::run without its marker placement, which
    # needs a marker file): the tool's generic model, its ModelScaler, its subject mass.
    assert scaler.processModel(tool.createModel(), "", tool.getSubjectMass()), "ScaleTool failed"


@pytest.mark.parametrize(("factor", "mass"), SIZES)
def test_scaled_equals_opensims_scale_tool(model, tmp_path, factor, mass):
    out = tmp_path / "scaled.osim"
    _opensim_scale(str(datasets.path("subject01_ideal.osim")), factor, mass, str(out))
    reference = robowalk.HumanModel.from_osim(out, joints="ideal")
    ours = model.scaled(height=model.height * factor, mass=mass)
    assert ours.total_mass == pytest.approx(reference.total_mass, rel=1e-13)
    q, qd, qdd = _states()
    expected = reference.inverse_dynamics(q, qd, qdd)
    got = ours.inverse_dynamics(q, qd, qdd)
    scale = np.abs(expected).max()
    assert np.abs(got - expected).max() <= 1e-12 * scale
    # the pieces too: every body's mass, COM and Izz, every joint offset
    for a, b in zip(ours.spec.bodies, reference.spec.bodies, strict=True):
        assert a.mass == pytest.approx(b.mass, rel=1e-13)
        assert np.allclose(a.com, b.com, rtol=1e-13, atol=1e-15)
        assert a.izz == pytest.approx(b.izz, rel=1e-12)
    for a, b in zip(ours.spec.joints, reference.spec.joints, strict=True):
        assert (a.x, a.y) == pytest.approx((b.x, b.y), rel=1e-13, abs=1e-15)
    # the head marker scales with the torso: OpenSim's file gives the same height
    assert reference.height == pytest.approx(ours.height, rel=1e-12)


def test_identity_reproduces_the_model(model):
    same = model.scaled(height=model.height, mass=model.total_mass)
    q, qd, qdd = _states()
    a, b = same.inverse_dynamics(q, qd, qdd), model.inverse_dynamics(q, qd, qdd)
    assert np.abs(a - b).max() <= 1e-13 * np.abs(b).max()
    assert model.scaled().height == model.height


def test_height_estimate_and_stated_height(model):
    # subject01's Top.Head marker in the default pose, above the lowest toe point
    assert model.height == pytest.approx(1.7788, abs=1e-4)
    generic = robowalk.HumanModel.from_osim(datasets.GENERIC_MODEL, joints="ideal")  # no markers
    q = np.zeros(generic.dof)
    hip = generic.body_poses(q)["femur_r"][1]
    floor = min(generic.point_kinematics(f, (0, 0), q)[1] for f in ("calcn_r", "toes_r"))
    assert generic.height == pytest.approx((hip - floor) / 0.530, rel=1e-12)
    stated = robowalk.HumanModel.from_osim(datasets.DEFAULT_MODEL, joints="ideal", height=1.80)
    assert stated.height == 1.80
    half = stated.scaled(height=0.90)
    assert half.height == 0.90
    l1 = model.scaled(height=1.60, reference_height=1.80)
    knee = next(j for j in model.spec.joints if j.name.startswith("knee_r"))
    knee1 = next(j for j in l1.spec.joints if j.name.startswith("knee_r"))
    assert knee1.y == pytest.approx(knee.y * 1.6 / 1.8, rel=1e-14)
    with pytest.raises(robowalk.ConfigError):
        model.scaled(height=-1.0)
    with pytest.raises(robowalk.ConfigError):
        model.scaled(mass=float("nan"))


def test_static_torques_scale_as_m_l(model):
    lam, mu = 1.13, 1.4
    big = model.scaled(height=model.height * lam, mass=model.total_mass * mu)
    q, _, _ = _states()
    zero = np.zeros_like(q)
    rot = model.is_rotational()
    small_tau = model.inverse_dynamics(q * np.where(rot, 1, 1), zero, zero)
    q_big = q * np.where(rot, 1.0, lam)
    big_tau = big.inverse_dynamics(q_big, zero, zero)
    np.testing.assert_allclose(big_tau[:, rot], mu * lam * small_tau[:, rot], rtol=1e-11, atol=1e-9)
    np.testing.assert_allclose(big_tau[:, ~rot], mu * small_tau[:, ~rot], rtol=1e-11, atol=1e-9)


@pytest.mark.parametrize(("lam", "mu"), [(1.2, 1.5), (0.85, 0.7)])
def test_dynamic_similarity_inverse_dynamics(model, gait, lam, mu):
    """ID of the scaled walk on the scaled model = (m·l) × the original's, exactly."""
    big = model.scaled(height=model.height * lam, mass=model.total_mass * mu)
    walk = gait.scaled(lam, mu, model)
    original = robowalk.inverse_dynamics(model, gait)
    scaled = robowalk.inverse_dynamics(big, walk)
    rot = model.is_rotational()
    a, b = np.asarray(scaled.tau), np.asarray(original.tau)
    np.testing.assert_allclose(
        a[:, rot], mu * lam * b[:, rot], rtol=0, atol=1e-11 * np.abs(b).max()
    )
    np.testing.assert_allclose(a[:, ~rot], mu * b[:, ~rot], rtol=0, atol=1e-11 * np.abs(b).max())
    np.testing.assert_allclose(walk.time, gait.time * math.sqrt(lam))
    assert (walk.phase == gait.phase).all()


def _body_weight_ratio(model: robowalk.HumanModel, gait: robowalk.Gait) -> float:
    fy = sum(np.asarray(load.force)[:, 1] for load in gait.loads)
    t = gait.time
    return float(np.trapezoid(fy, t) / (t[-1] - t[0]) / model.weight)


def test_grf_body_weight_keeps_its_ratio(model, gait):
    ratio = _body_weight_ratio(model, gait)
    assert ratio == pytest.approx(1.005, abs=0.005)
    lam, mu = 1.07, 1.25
    big = model.scaled(height=model.height * lam, mass=model.total_mass * mu)
    assert _body_weight_ratio(big, gait.scaled(lam, mu, model)) == pytest.approx(ratio, rel=1e-13)


def test_gait_identity(model, gait):
    same = gait.scaled(1.0, 1.0, model)
    for attr in ("time", "q", "qd", "qdd"):
        np.testing.assert_array_equal(getattr(same, attr), getattr(gait, attr))
    for a, b in zip(same.loads, gait.loads, strict=True):
        np.testing.assert_array_equal(a.force, b.force)
        np.testing.assert_array_equal(a.point, b.point)
    with pytest.raises(robowalk.ConfigError):
        gait.scaled(0.0, 1.0, model)


def test_model_pickles(model):
    again = pickle.loads(pickle.dumps(model))
    q, qd, qdd = _states(5)
    np.testing.assert_array_equal(
        again.inverse_dynamics(q, qd, qdd), model.inverse_dynamics(q, qd, qdd)
    )
    assert again.height == model.height
    scaled = model.scaled(height=1.7, mass=60.0)
    assert pickle.loads(pickle.dumps(scaled)).height == 1.7


def test_scale_spec_refuses_bad_ratios(model):
    with pytest.raises(robowalk.ConfigError):
        scaling.scale_spec(model.spec, float("inf"), 1.0)
