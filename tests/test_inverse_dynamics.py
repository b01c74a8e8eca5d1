"""End to end: ``robowalk.inverse_dynamics`` against OpenSim's own InverseDynamicsTool.

The tool runs here, through the opensim package, with ``walk_Setup_ID.xml``'s settings
(low-pass 6 Hz on the coordinates, time range 0–2.5 s, Muscles excluded) and only the
file names replaced by the bundled files (the ExternalLoads' ``datafile`` is relative to
its .xml, which OpenSim resolves). Our side reads the same files with
``Gait.from_opensim`` and ``HumanModel.from_osim``. Columns are matched by name: the tool
writes them in Simbody's mobility order.

Also: against the ``subject01_walk_ID.sto`` shipped with OpenSim's example (spline knee:
differs by the ideal-knee simplification, only loose bounds asserted, the numbers are in
``docs/validation.md``); the ``.sto`` we write is read by OpenSim; the single-support
contact solved from dynamics against the measured ground reaction.
"""

from __future__ import annotations

import numpy as np
import pytest

import robowalk
from robowalk import datasets
from robowalk.io.storage import Storage, read_storage

osim = pytest.importorskip("opensim")
osim.Logger.setLevelString("error")

IDEAL = datasets.path("subject01_ideal.osim")
#: The tool prints 8 decimals: agreement to the printed precision (half a unit in the
#: 8th decimal, plus slack for the tool's own round-off).
PRINTED = 1e-7


def _rms(x: np.ndarray, axis=0) -> np.ndarray:
    return np.sqrt(np.mean(np.square(x), axis=axis))


def _run_tool(out_dir, model_file, cutoff: float | None = None) -> Storage:
    """OpenSim's InverseDynamicsTool with walk_Setup_ID.xml's settings on bundled files."""
    tool = osim.InverseDynamicsTool(str(datasets.WALK_ID_SETUP))
    assert tool.getLowpassCutoffFrequency() == 6.0
    assert (tool.getStartTime(), tool.getEndTime()) == (0.0, 2.5)
    assert "Muscles" in tool.getPropertyByName("forces_to_exclude").toString()
    tool.setModelFileName(str(model_file))
    tool.setCoordinatesFileName(str(datasets.WALK_MOTION))
    tool.setExternalLoadsFileName(str(datasets.WALK_GRF))
    if cutoff is not None:
        tool.setLowpassCutoffFrequency(cutoff)
    tool.setResultsDir(str(out_dir))
    tool.setOutputGenForceFileName("id.sto")
    assert tool.run()
    return read_storage(out_dir / "id.sto")


@pytest.fixture(scope="module")
def tool_output(tmp_path_factory) -> Storage:
    return _run_tool(tmp_path_factory.mktemp("opensim_id"), IDEAL)


@pytest.fixture(scope="module")
def ours(subject01_ideal) -> robowalk.InverseDynamics:
    gait = robowalk.Gait.from_opensim(datasets.WALK_MOTION, datasets.WALK_GRF, subject01_ideal)
    return robowalk.inverse_dynamics(subject01_ideal, gait)


def _differences(ours: robowalk.InverseDynamics, ref) -> dict[str, np.ndarray]:
    assert set(ours.labels) == set(ref.labels[1:])
    return {label: ours.column(label) - ref.column(label) for label in ours.labels}


# --------------------------------------------------------------------------------------
# against the InverseDynamicsTool on the same (ideal-knee) model
# --------------------------------------------------------------------------------------
def test_output_times_are_the_tool_output_times(ours, tool_output):
    assert ours.time.shape == tool_output.time.shape == (151,)
    assert np.abs(ours.time - tool_output.time).max() <= 1e-8  # printed with 8 decimals


def test_knee_moments_equal_opensim_tool_within_0_01_nm_rms(ours, tool_output):
    diff = _differences(ours, tool_output)
    for knee in ("knee_angle_r_moment", "knee_angle_l_moment"):
        assert _rms(diff[knee]) < 0.01, knee
        assert np.abs(diff[knee]).max() <= PRINTED, knee


def test_every_generalized_force_equals_opensim_tool_to_printed_precision(ours, tool_output):
    diff = _differences(ours, tool_output)
    for label, d in diff.items():
        assert _rms(d) < 0.1, label
        assert np.abs(d).max() <= PRINTED, label
    # and the comparison is not trivial: the columns are tens of N·m / N
    assert min(_rms(tool_output.column(label)) for label in diff) > 5.0


def test_unfiltered_inverse_dynamics_equals_opensim_tool_without_filter(subject01_ideal, tmp_path):
    """``lowpass_hz=0`` is the tool's ``lowpass_cutoff_frequency_for_coordinates = -1``."""
    ref = _run_tool(tmp_path, IDEAL, cutoff=-1.0)
    gait = robowalk.Gait.from_opensim(
        datasets.WALK_MOTION, datasets.WALK_GRF, subject01_ideal, lowpass_hz=0.0
    )
    res = robowalk.inverse_dynamics(subject01_ideal, gait)
    assert np.abs(res.time - ref.time).max() <= 1e-8
    for label, d in _differences(res, ref).items():
        assert np.abs(d).max() <= PRINTED, label


# --------------------------------------------------------------------------------------
# against OpenSim's reference result (spline knee)
# --------------------------------------------------------------------------------------
def test_ideal_knee_stays_within_a_few_nm_of_opensims_spline_knee_result(subject01, walk_gait):
    """The default model (subject01.osim, knee frozen at its knee-angle-0 centre) against
    ``subject01_walk_ID.sto``, OpenSim's output with the moving (spline) knee centre."""
    ref = read_storage(datasets.WALK_ID_REFERENCE)
    res = robowalk.inverse_dynamics(subject01, walk_gait)
    assert np.abs(res.time - ref.time).max() <= 1e-8
    diff = _differences(res, ref)
    for knee in ("knee_angle_r_moment", "knee_angle_l_moment"):
        assert 0.1 < _rms(diff[knee]) < 5.0, knee  # the simplification shows, but mildly
    for label, d in diff.items():
        assert _rms(d) < 10.0, label  # N·m or N; the columns themselves reach 100s
    # the torso hangs off the pelvis: its moment cannot depend on the knee model (the
    # shipped file was made by another OpenSim build: OpenSim 4.6 run here on the same
    # spline-knee model differs from it by up to 1e-4, its lumbar column by 1e-5 N·m)
    lumbar = "lumbar_extension_moment"
    assert np.abs(diff[lumbar]).max() <= 1e-6 * np.abs(ref.column(lumbar)).max() * 10


# --------------------------------------------------------------------------------------
# the .sto we write
# --------------------------------------------------------------------------------------
def test_saved_sto_is_read_back_by_opensim_with_identical_labels_and_values(ours, tmp_path):
    path = tmp_path / "ours_id.sto"
    ours.save_sto(path)
    sto = osim.Storage(str(path))
    labels = sto.getColumnLabels()
    assert [labels.get(i) for i in range(labels.getSize())] == ["time", *ours.labels]
    assert sto.getSize() == ours.time.size
    t = osim.ArrayDouble()
    sto.getTimeColumn(t)
    assert np.array_equal([t.get(i) for i in range(t.getSize())], ours.time)
    for j, label in enumerate(ours.labels):
        col = osim.ArrayDouble()
        sto.getDataColumn(label, col)
        assert np.array_equal([col.get(i) for i in range(col.getSize())], ours.tau[:, j]), label

    table = osim.TimeSeriesTable(str(path))
    assert list(table.getColumnLabels()) == list(ours.labels)
    assert np.array_equal(np.asarray(table.getIndependentColumn()), ours.time)
    assert np.array_equal(table.getMatrix().to_numpy(), ours.tau)


# --------------------------------------------------------------------------------------
# single support: the contact solved from dynamics vs the measured ground reaction
# --------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def single_support(subject01, walk_gait):
    core, g = subject01._core, walk_gait
    feet = {"SSP_L": core.body_index("talus_l"), "SSP_R": core.body_index("talus_r")}
    stance = [feet.get(p, -1) for p in g.phase]
    solved = core.single_support(g.q, g.qd, g.qdd, stance)
    measured = {ld.body: np.asarray(ld.force, dtype=float) for ld in g.loads}
    return solved, measured


def test_solved_contact_force_tracks_the_measured_grf_in_single_support(
    subject01, walk_gait, single_support
):
    solved, measured = single_support
    weight = subject01.weight
    for phase, foot in (("SSP_L", "calcn_l"), ("SSP_R", "calcn_r")):
        idx = walk_gait.window(phase)
        f_solved, f_meas = solved[idx, 10:12], measured[foot][idx]
        rms = _rms(f_solved - f_meas)
        assert rms[1] < 0.10 * weight, phase  # vertical
        assert rms[0] < 0.05 * weight, phase  # fore-aft
        for k in range(2):
            assert np.corrcoef(f_solved[:, k], f_meas[:, k])[0, 1] > 0.9, (phase, k)
        # the other foot is (nearly) unloaded: the phase labels come from the GRF
        other = measured["calcn_r" if foot == "calcn_l" else "calcn_l"][idx]
        assert other[:, 1].max() <= 20.0
    off = ~np.isin(walk_gait.phase, ("SSP_L", "SSP_R"))
    assert np.isnan(solved[off]).all()


def test_solved_contact_minus_measured_grf_is_the_pelvis_residual_force(
    subject01, walk_gait, single_support
):
    """Both solve the same base rows: F_c − ΣF_measured = the ID's pelvis_tx/ty residual."""
    solved, measured = single_support
    base = [subject01.coordinate_index(c) for c in ("pelvis_tx", "pelvis_ty")]
    residual = robowalk.inverse_dynamics(subject01, walk_gait).tau[:, base]
    total = measured["calcn_l"] + measured["calcn_r"]
    idx = walk_gait.window("SSP")
    assert np.abs(solved[idx, 10:12] - total[idx] - residual[idx]).max() <= 1e-8


def test_base_joint_reaction_is_the_pelvis_residual_force(subject01, walk_gait):
    """With the measured GRF, what ground must still push on the pelvis is the residual."""
    res = robowalk.inverse_dynamics(subject01, walk_gait)
    base = [subject01.coordinate_index(c) for c in ("pelvis_tx", "pelvis_ty")]
    reaction = subject01.joint_reactions(walk_gait.q, walk_gait.qd, walk_gait.qdd, walk_gait.loads)
    assert np.abs(reaction["ground_pelvis"] - res.tau[:, base]).max() <= 1e-9
