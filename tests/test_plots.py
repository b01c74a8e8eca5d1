"""Tests of robowalk.plots: every figure is a labelled matplotlib Figure; save is atomic."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.image as mpimg
import numpy as np
import pytest
from matplotlib import pyplot as plt
from matplotlib.collections import PolyCollection
from matplotlib.figure import Figure

import robowalk
from robowalk import datasets
from robowalk import plots as rp
from robowalk.errors import ConfigError, OutputPathError
from robowalk.io.storage import read_storage

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


@pytest.fixture(scope="module")
def comparison(model: robowalk.HumanModel, gait: robowalk.Gait) -> robowalk.Comparison:
    return robowalk.compare(
        model, gait, particles=30, iterations=6, iterations_per_sample=2, progress=False
    )


@pytest.fixture(scope="module")
def analyses(comparison: robowalk.Comparison) -> dict[str, robowalk.Analysis]:
    out = {"intuitive": comparison.intuitive}
    out.update({name: r.analysis for name, r in comparison.results.items()})
    return out


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


def _visible_axes(fig: Figure) -> list:
    return [ax for ax in fig.axes if ax.get_visible()]


def _check_labelled(fig: Figure) -> None:
    """Every visible panel has a y label; every column's lowest panel an x label."""
    assert isinstance(fig, Figure)
    axes = _visible_axes(fig)
    assert axes
    for ax in axes:
        assert ax.get_ylabel().strip(), f"panel {ax.get_title()!r} has no y label"
    assert any(ax.get_xlabel().strip() for ax in axes)
    # units in parentheses somewhere in the labels
    labels = " ".join(ax.get_xlabel() + " " + ax.get_ylabel() for ax in axes)
    assert "(" in labels and ")" in labels
    w, h = fig.get_size_inches()
    assert 6.0 <= w <= 8.0 and 3.5 <= h <= 11.0


def _lines(fig: Figure) -> list:
    return [line for ax in fig.axes for line in ax.get_lines()]


# -- inverse dynamics ---------------------------------------------------------------


def test_joint_moments_panels_reference_and_phases(model, gait):
    result = robowalk.inverse_dynamics(model, gait)
    reference = read_storage(datasets.WALK_ID_REFERENCE)
    fig = rp.joint_moments(result, reference, model, gait=gait)
    _check_labelled(fig)
    axes = _visible_axes(fig)
    assert len(axes) == len(result.labels)
    titles = {ax.get_title() for ax in axes}
    assert "knee_angle_l_moment" in titles and "knee_angle_r_moment" in titles
    assert "pelvis_tx_force (residual)" in titles
    units = {ax.get_title(): ax.get_ylabel() for ax in axes}
    assert "N·m" in units["knee_angle_r_moment"]
    assert "(N)" in units["pelvis_ty_force (residual)"]
    # the reference is drawn dashed on every panel
    dashed = [line for line in _lines(fig) if line.get_linestyle() == "--"]
    assert len(dashed) == len(result.labels)
    legend_texts = [t.get_text() for leg in fig.legends for t in leg.get_texts()]
    assert "OpenSim" in legend_texts
    assert any("single support" in t for t in legend_texts)
    # the left leg sits in the left column
    left = next(ax for ax in axes if ax.get_title() == "knee_angle_l_moment")
    right = next(ax for ax in axes if ax.get_title() == "knee_angle_r_moment")
    assert left.get_position().x0 < right.get_position().x0


def test_joint_moments_without_reference_or_model(model, gait):
    result = robowalk.inverse_dynamics(model, gait)
    fig = rp.joint_moments(result)
    _check_labelled(fig)
    assert not [line for line in _lines(fig) if line.get_linestyle() == "--"]


# -- one design ---------------------------------------------------------------------


def test_knee_force_with_and_without(analyses):
    a = analyses["intuitive"]
    fig = rp.knee_force(a)
    _check_labelled(fig)
    axes = _visible_axes(fig)
    assert "left" in axes[0].get_ylabel() and "right" in axes[1].get_ylabel()
    for ax in axes:
        labels = [line.get_label() for line in ax.get_lines()]
        assert "with RoboWalk" in labels and "without RoboWalk" in labels


def test_window_gaps_break_the_lines(analyses):
    a = analyses["intuitive"]
    runs = 1 + int(np.sum(np.diff(a.window) != 1))
    assert runs == 2  # the bundled walk's two left-stance periods
    for x in ("sample", "time"):
        fig = rp.knee_force(a, x=x)
        line = next(li for li in fig.axes[0].get_lines() if li.get_label() == "with RoboWalk")
        xdata = np.asarray(line.get_xdata(), dtype=float)
        assert np.isnan(xdata).sum() == runs - 1
        assert np.sum(np.isfinite(xdata)) == a.window.size
        if x == "time":
            assert "time (s)" in fig.axes[-1].get_xlabel()


def test_motor_and_horizontal_force(analyses):
    a = analyses["whole-gait"]
    fig = rp.motor_and_horizontal_force(a, title="Figure 17")
    _check_labelled(fig)
    assert fig.get_suptitle() == "Figure 17"
    ylabels = [ax.get_ylabel() for ax in fig.axes]
    assert any("T_m" in y and "N·m" in y for y in ylabels)
    assert any("F_x" in y and "(N)" in y for y in ylabels)
    legend_texts = [t.get_text() for leg in fig.legends for t in leg.get_texts()]
    assert any("left leg (stance)" in t for t in legend_texts)
    assert any("right leg (swing)" in t for t in legend_texts)
    assert any("RMS" in t for t in legend_texts)


def test_whole_gait_window_shades_phases(model, gait):
    a = robowalk.analyze(model, gait, window="all")
    fig = rp.motor_and_horizontal_force(a, x="time")
    _check_labelled(fig)
    legend_texts = [t.get_text() for leg in fig.legends for t in leg.get_texts()]
    assert "left single support (SSP_L)" in legend_texts
    assert "right single support (SSP_R)" in legend_texts


# -- several designs ----------------------------------------------------------------


def test_knee_torque_styles_and_hatch(analyses):
    fig = rp.knee_torque(analyses, leg="left")
    _check_labelled(fig)
    ax = fig.axes[0]
    styles = {line.get_label(): line.get_linestyle() for line in ax.get_lines()}
    assert styles["without robot"] == ":"
    assert styles["intuitive"] == "--"
    for name in ("per-sample", "whole-gait", "hmil"):
        assert styles[name] == "-"
    hatched = [c for c in ax.collections if isinstance(c, PolyCollection) and c.get_hatch()]
    assert hatched and "hmil" in hatched[0].get_label()
    assert "left knee" in ax.get_ylabel() and "N·m" in ax.get_ylabel()


def test_knee_torque_right_leg_and_explicit_hatch(analyses):
    fig = rp.knee_torque(analyses, leg="right", hatch="whole-gait")
    assert "right knee" in fig.axes[0].get_ylabel()
    with pytest.raises(ConfigError, match="hatch"):
        rp.knee_torque(analyses, hatch="nope")
    with pytest.raises(ConfigError, match="leg"):
        rp.knee_torque(analyses, leg="middle")


def test_knee_torque_refuses_different_windows(model, gait, analyses):
    other = robowalk.analyze(model, gait, window="SSP_R")
    with pytest.raises(ConfigError, match="different windows"):
        rp.knee_torque({"intuitive": analyses["intuitive"], "other": other})
    with pytest.raises(ConfigError):
        rp.knee_torque({})


def test_speed_torque_marks_each_peak(analyses):
    fig = rp.speed_torque(analyses, leg="left")
    _check_labelled(fig)
    ax = fig.axes[0]
    assert "rpm" in ax.get_xlabel() and "N·m" in ax.get_ylabel()
    stars = [line for line in ax.get_lines() if line.get_marker() == "*"]
    assert len(stars) == len(analyses)
    for name, a in analyses.items():
        stance = a.phase == "SSP_L"
        peak = np.nanmax(np.abs(a.motor_torque[stance, 0]))
        assert any(np.isclose(s.get_ydata()[0], peak) for s in stars), name
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert any(t.startswith("hmil: peak") and "rpm" in t for t in labels)


def test_speed_torque_needs_stance_samples(model, gait):
    a = robowalk.analyze(model, gait, window="SSP_R")
    with pytest.raises(ConfigError, match="single-support"):
        rp.speed_torque({"intuitive": a}, leg="left")
    fig = rp.speed_torque({"intuitive": a}, leg="right")
    assert "right" in fig.get_suptitle()


# -- optimization -------------------------------------------------------------------


@pytest.mark.parametrize("strategy", ["whole-gait", "hmil"])
def test_convergence_pso(comparison, strategy):
    result = comparison.results[strategy]
    fig = rp.convergence(result, bounds=robowalk.DEFAULT_BOUNDS)
    _check_labelled(fig)
    ylabels = [ax.get_ylabel() for ax in fig.axes]
    for expected in ("L (m)", "r (m)", "R (m)", "θopt (°)"):
        assert expected in ylabels
    assert any("best cost" in y for y in ylabels)
    assert any(ax.get_xlabel() == "PSO iteration" for ax in fig.axes)
    cost_ax = next(ax for ax in fig.axes if "best cost" in ax.get_ylabel())
    y = cost_ax.get_lines()[0].get_ydata()
    np.testing.assert_array_equal(y, result.history["cost"])


def test_convergence_per_sample_marks_mean_and_representative(comparison):
    result = comparison.results["per-sample"]
    ps = result.per_sample
    fig = rp.convergence(result)
    _check_labelled(fig)
    legend_texts = [t.get_text() for leg in fig.legends for t in leg.get_texts()]
    assert "mean of the optima" in legend_texts
    assert "representative optimum" in legend_texts
    l_ax = next(ax for ax in fig.axes if ax.get_ylabel() == "L (m)")
    star = next(line for line in l_ax.get_lines() if line.get_marker() == "*")
    assert star.get_xdata()[0] == ps.representative
    assert np.isclose(star.get_ydata()[0], ps.optima[ps.representative, 0])
    mean_line = next(li for li in l_ax.get_lines() if li.get_label() == "mean of the optima")
    assert np.isclose(mean_line.get_ydata()[0], ps.mean.L)
    assert f"window sample {ps.representative}" in fig.get_suptitle()


def test_convergence_extended_variables(model, gait):
    result = robowalk.optimize(
        model, gait, strategy="hmil", particles=20, iterations=3, extended=True, progress=False
    )
    fig = rp.convergence(result)
    ylabels = [ax.get_ylabel() for ax in fig.axes]
    assert "O offset x (m)" in ylabels and "E offset x (m)" in ylabels


def _axes_boxes(fig: Figure) -> np.ndarray:
    engine = fig.get_layout_engine()
    engine.execute(fig)
    return np.array([ax.get_window_extent().extents for ax in fig.axes])


def test_compare_figures_are_laid_out_as_the_constrained_layout_would(comparison, analyses):
    """The five figures of every compare are laid out without a draw (rp._GridLayout),
    leaving the room the constrained layout leaves: the same axes boxes to 2 px."""

    def figures():
        for result in comparison.results.values():
            yield rp.convergence(result, bounds=robowalk.DEFAULT_BOUNDS)
        yield rp.knee_torque(analyses, leg="left")
        yield rp.speed_torque(analyses, leg="left")

    for fig, reference in zip(figures(), figures(), strict=True):
        assert isinstance(fig.get_layout_engine(), rp._GridLayout)
        reference.set_layout_engine("constrained")
        np.testing.assert_allclose(_axes_boxes(fig), _axes_boxes(reference), atol=2.0)
        for ax in fig.axes:  # the axis labels where the draw would have put them
            assert ax.yaxis.label.get_window_extent().x1 < ax.bbox.x0
            assert ax.xaxis.label.get_window_extent().y1 < ax.bbox.y0


# -- save ---------------------------------------------------------------------------


def test_save_writes_png_atomically_and_closes(tmp_path, analyses):
    fig = rp.knee_force(analyses["intuitive"])
    path = tmp_path / "knee_force.png"
    rp.save(fig, path)
    assert path.read_bytes()[:8] == PNG_SIGNATURE
    image = mpimg.imread(path)
    assert image.shape[1] == 7 * rp.DPI  # 7 in wide at 150 dpi
    assert not plt.fignum_exists(fig.number)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["knee_force.png"]


def test_save_other_formats(tmp_path, analyses):
    path = tmp_path / "knee_force.pdf"
    rp.save(rp.knee_force(analyses["intuitive"]), path)
    assert path.read_bytes()[:4] == b"%PDF"


def test_save_failure_keeps_previous_file(tmp_path, analyses, monkeypatch):
    path = tmp_path / "figure.png"
    path.write_bytes(b"previous")
    fig = rp.knee_force(analyses["intuitive"])

    def broken(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(fig, "savefig", broken)
    with pytest.raises(KeyboardInterrupt):
        rp.save(fig, path)
    assert path.read_bytes() == b"previous"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["figure.png"]
    assert not plt.fignum_exists(fig.number)


def test_save_creates_missing_folders_and_refuses_a_folder(tmp_path, analyses):
    fig = rp.knee_force(analyses["intuitive"])
    rp.save(fig, tmp_path / "missing" / "figure.png")
    assert [p.name for p in (tmp_path / "missing").iterdir()] == ["figure.png"]
    assert not plt.fignum_exists(fig.number)
    fig = rp.knee_force(analyses["intuitive"])
    with pytest.raises(OutputPathError, match="is a folder"):
        rp.save(fig, tmp_path / "missing")
    assert [p.name for p in (tmp_path / "missing").iterdir()] == ["figure.png"]
    assert not plt.fignum_exists(fig.number)


def test_import_does_not_choose_a_backend():
    code = "import matplotlib, robowalk.plots, robowalk.cli; print(matplotlib.get_backend())"
    env = dict(os.environ, MPLBACKEND="svg")
    out = subprocess.run(
        [sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True
    )
    assert out.stdout.strip().lower() == "svg"


def test_module_docstring_and_exports():
    assert rp.__doc__ and "Figure" in rp.__doc__
    for name in rp.__all__:
        assert hasattr(rp, name)
    assert Path(rp.__file__).name == "plots.py"
