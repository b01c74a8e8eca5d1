"""Shared fixtures: the bundled models and walk, built once per test session."""

from __future__ import annotations

import signal

import pytest

import robowalk
from robowalk import datasets

# A test run started as a background job of a shell script starts with SIGINT ignored,
# and so would every command the tests start (an ignored signal stays ignored across
# exec): the tests that interrupt one with SIGINT would wait for it in vain. With a
# handler here, the commands start with SIGINT at its default.
if signal.getsignal(signal.SIGINT) is signal.SIG_IGN:
    signal.signal(signal.SIGINT, signal.default_int_handler)


@pytest.fixture(scope="session")
def subject01() -> robowalk.HumanModel:
    """The default model: subject01.osim (spline knees read as ideal revolute knees)."""
    return robowalk.HumanModel.default()


@pytest.fixture(scope="session")
def subject01_ideal() -> robowalk.HumanModel:
    """subject01_ideal.osim: the same model written with constant knee centres."""
    return robowalk.HumanModel.from_osim(datasets.path("subject01_ideal.osim"), joints="ideal")


@pytest.fixture(scope="session")
def generic() -> robowalk.HumanModel:
    """The generic gait10dof18musc.osim (75.16 kg, the paper's Table 1 model)."""
    return robowalk.HumanModel.from_osim(datasets.GENERIC_MODEL, joints="ideal")


@pytest.fixture(scope="session")
def walk_gait(subject01: robowalk.HumanModel) -> robowalk.Gait:
    """The bundled walk with its measured GRF, through OpenSim's ID pipeline (6 Hz)."""
    return robowalk.Gait.default(subject01)


@pytest.fixture(scope="session")
def model(subject01: robowalk.HumanModel) -> robowalk.HumanModel:
    """The default model, by the name most tests use."""
    return subject01


@pytest.fixture(scope="session")
def gait(walk_gait: robowalk.Gait) -> robowalk.Gait:
    """The bundled walk, by the name most tests use."""
    return walk_gait


@pytest.fixture(scope="session")
def aug(model: robowalk.HumanModel, gait: robowalk.Gait) -> robowalk.AugmentedModel:
    """The default model and walk with the default device (p = 0.33)."""
    return robowalk.AugmentedModel(model, gait)
