"""Publication figures of the paper (Figures 13–20) and of inverse dynamics.

>>> import robowalk, robowalk.plots as rp                          # doctest: +SKIP
>>> a = robowalk.analyze(model, gait)                               # doctest: +SKIP
>>> fig = rp.knee_force(a)                                          # doctest: +SKIP
>>> rp.save(fig, "knee_force.png")                                  # doctest: +SKIP

Every function takes robowalk's data objects and returns a
``matplotlib.figure.Figure``; none of them shows a window or picks a backend (call
``plt.show()``, display it in a notebook, or :func:`save` it: 150 dpi, written atomically,
the figure closed). Per-leg series are drawn
as left = blue, right = red; designs keep one colour across figures (intuitive grey,
per-sample blue, whole-gait orange, HMIL green).

Optimization windows are usually not contiguous (the bundled walk's left single support
is two separate stance periods), so window series are drawn against the **sample number
within the window** by default, with the line broken and a dashed divider between
separate stance periods (each labelled with its time span); ``x="time"`` draws them
against time (s), with the same breaks. Where a window mixes gait phases, the
single-support periods are shaded.
"""

from __future__ import annotations

import io
import itertools
import math
import os
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from matplotlib import pyplot as plt
from matplotlib.figure import Figure
from matplotlib.layout_engine import LayoutEngine
from matplotlib.patches import Patch
from matplotlib.text import Text
from matplotlib.ticker import Locator, NullLocator
from matplotlib.transforms import Bbox

from robowalk.errors import ConfigError, RobowalkError
from robowalk.io.atomic import atomic_write_bytes

__all__ = [
    "DPI",
    "adjustable_links",
    "convergence",
    "design_colors",
    "joint_moments",
    "knee_force",
    "knee_torque",
    "motor_and_horizontal_force",
    "population_design",
    "save",
    "speed_torque",
    "sweep_against_height",
]

#: Resolution of saved raster figures (dots per inch).
DPI = 150

_LEG_NAMES = ("left", "right")
_LEG_COLORS = ("tab:blue", "tab:red")
_PHASE_SHADES = {
    "SSP_L": ("#dbe9f6", "left single support (SSP_L)"),
    "SSP_R": ("#fbe3d0", "right single support (SSP_R)"),
    "FLIGHT": ("#e6e6e6", "flight"),
}
_PHASE_WORDS = {
    "SSP_L": "left single support",
    "SSP_R": "right single support",
    "DSP": "double support",
    "FLIGHT": "flight",
}
_DESIGN_COLORS = {
    "intuitive": "0.35",
    "per-sample": "tab:blue",
    "whole-gait": "tab:orange",
    "hmil": "tab:green",
}
_STRATEGY_TITLES = {
    "per-sample": "Strategy 1, per sample (J₁ at each window sample)",
    "whole-gait": "Strategy 2, whole gait (J₂ over the window)",
    "hmil": "Strategy 3, human model in the loop (J₃ over the window)",
}
_VARIABLES = {
    "L": ("L", "m"),
    "r": ("r", "m"),
    "R": ("R", "m"),
    "theta_opt_deg": ("θopt", "°"),
    "o_dx": ("O offset x", "m"),
    "o_dy": ("O offset y", "m"),
    "e_dx": ("E offset x", "m"),
}
_DEFAULT_VARIABLES = ("L", "r", "R", "theta_opt_deg", "o_dx", "o_dy", "e_dx")


def design_colors() -> dict[str, str]:
    """The colour of each named design in :func:`knee_torque` and :func:`speed_torque`.

    Returns
    -------
    dict of str to str
        Design name (``"intuitive"``, ``"per-sample"``, ``"whole-gait"``, ``"hmil"``)
        to a matplotlib colour.
    """
    return dict(_DESIGN_COLORS)


# -- helpers ------------------------------------------------------------------------


def _figure(
    width: float, height: float, layout: str | LayoutEngine | None = "constrained"
) -> Figure:
    # at the saving resolution, so the layout computed in the one draw of save() holds
    fig = plt.figure(figsize=(width, height), dpi=DPI, layout=layout)
    return fig


#: The padding of :class:`_GridLayout` (points) around the figure and on each side of
#: each axes' decorations and of the suptitle: the constrained layout's default
#: ``w_pad``/``h_pad`` (0.04167 in). (Its ``wspace``/``hspace``, 0.02 of the figure
#: shared by the columns or rows, is below this in the figures that use the grid.)
_LAYOUT_PAD = 3.0


def _spec(ax: Any) -> Any:
    """The subplot spec of an axes on a grid (the layout keeps only those)."""
    spec = ax.get_subplotspec()
    assert spec is not None, "an axes on a grid"
    return spec


class _GridLayout(LayoutEngine):
    """The layout of a figure's one grid of axes, measured without drawing it.

    A stand-in for ``layout="constrained"`` at a fraction of its cost (that one takes
    the tight box of every axes, i.e. lays out all their ticks, twice: ~0.2 s of a
    five-panel figure) that leaves the same room: each row and column of the grid gets
    the largest decorations of its axes plus :data:`_LAYOUT_PAD` on each side, the
    axes share what is left evenly. Only the texts that set the margins are measured,
    not drawn: left of each axes, its y tick labels (formatted as the draw will) and
    y label; below, its x tick labels (plain text, assumed as tall as ``"0"``) and x
    label; above, its title, its texts (the run labels of :meth:`_Axis.decorate`) and
    its y offset text (``1e5``, which a title that would overlap is lifted clear of).
    The figure's texts (the suptitle) go at the top, its legends (``"outside lower
    center"``) at the bottom. X axes are assumed to have no offset text, and x tick
    labels to overhang the axes only at the right of the last column.

    The draw is spared work the layout makes redundant: the axis labels are put where
    it would put them (so it need not lay out every tick label again to find out),
    the axes make no ticks outside the view (:class:`_InView`), and titles given a
    ``y`` (``set_title(..., y=1.0)``) stay there instead of being placed again.

    It runs at every draw of a figure that has it (a resized window is laid out
    again); :func:`save` runs it once and draws without it.
    """

    _adjust_compatible = True
    _colorbar_gridspec = False

    def execute(self, fig: Figure) -> None:
        """Place the axes of ``fig`` and their axis labels.

        Parameters
        ----------
        fig : matplotlib.figure.Figure
            A figure whose visible axes are on one grid (``subplot_mosaic``,
            ``add_subplot``).
        """
        axes = [ax for ax in fig.axes if ax.get_visible() and ax.get_subplotspec() is not None]
        if not axes:
            return
        for ax in axes:
            _InView.wrap(ax.xaxis)
            _InView.wrap(ax.yaxis)
        renderer = _renderer(fig)
        pt = fig.dpi / 72.0  # pixels per point; all the lengths below are in pixels
        pad = _LAYOUT_PAD * pt
        nrows, ncols = _spec(axes[0]).get_gridspec().get_geometry()
        top = bottom = 0.0
        for text in fig.texts:
            if text.get_visible() and text.get_text():
                if text.get_va() == "top":
                    text.set_y(1.0 - pad / fig.bbox.height)
                top = max(top, fig.bbox.height - text.get_window_extent(renderer).y0 + pad)
        for legend in fig.legends:
            bottom = max(bottom, legend.get_window_extent(renderer).y1 + pad)
        above, below = np.zeros(nrows), np.zeros(nrows)
        x_ticks = {}
        for ax in axes:
            rows = _spec(ax).rowspan
            x_ticks[ax], label = _below(ax, renderer)
            above[rows.start] = max(above[rows.start], _above(ax, renderer))
            below[rows.stop - 1] = max(below[rows.stop - 1], x_ticks[ax] + label)
        # the rows first: the y ticks (so the left margins) depend on the axes' heights
        for _ in range(2):  # a second time only if a y offset text needs more room
            _place(fig, axes, (top, bottom, above + pad, below + pad), None)
            left, needed, y_ticks = np.zeros(ncols), above.copy(), {}
            for ax in axes:
                spec = _spec(ax)
                y_ticks[ax], label, offset = _y_decorations(ax, renderer)
                left[spec.colspan.start] = max(left[spec.colspan.start], y_ticks[ax] + label)
                needed[spec.rowspan.start] = max(needed[spec.rowspan.start], offset)
            if np.all(needed <= above):
                break
            above = needed
        right = np.zeros(ncols)
        last = [ax for ax in axes if _spec(ax).colspan.stop == ncols]
        for _ in range(2):  # a second time only if an x tick label overhangs the right
            _place(fig, axes, None, (0.0, 0.0, left + pad, right + pad))
            overhang = max(_x_overhang(ax, renderer) for ax in last)
            if overhang <= right[-1]:
                break
            right[-1] = overhang
        for ax in axes:  # as Axis._update_label_position would
            box = ax.bbox
            ax.yaxis.set_label_coords(-(y_ticks[ax] + ax.yaxis.labelpad * pt) / box.width, 0.5)
            ax.xaxis.set_label_coords(0.5, -(x_ticks[ax] + ax.xaxis.labelpad * pt) / box.height)


class _InView(Locator):
    """The ticks of another locator that are in the view.

    An axis makes a tick (five artists) for each location its locator gives and
    updates them at each draw, but draws only those in the view; the locators give
    one or more outside it at each end (a third of them in a convergence figure).
    """

    def __init__(self, base: Locator):
        self.base = base

    @classmethod
    def wrap(cls, axis: Any) -> None:
        """Wrap the major and minor locators of ``axis`` (once)."""
        for get, put, flag in (
            (axis.get_major_locator, axis.set_major_locator, "isDefault_majloc"),
            (axis.get_minor_locator, axis.set_minor_locator, "isDefault_minloc"),
        ):
            locator = get()
            if not isinstance(locator, (cls, NullLocator)):
                default = getattr(axis, flag)
                put(cls(locator))
                setattr(axis, flag, default)  # units may still replace a default one

    def set_axis(self, axis: Any) -> None:
        super().set_axis(axis)
        self.base.set_axis(axis)

    def set_params(self, **kwargs: Any) -> None:
        self.base.set_params(**kwargs)

    def __call__(self) -> Any:
        locs = np.asarray(self.base(), dtype=float)
        return locs[_in_view(self.axis, locs)]

    def tick_values(self, vmin: float, vmax: float) -> Any:
        return self.base.tick_values(vmin, vmax)

    def nonsingular(self, v0: float, v1: float) -> tuple[float, float]:
        return self.base.nonsingular(v0, v1)

    def view_limits(self, vmin: float, vmax: float) -> tuple[float, float]:
        return self.base.view_limits(vmin, vmax)


def _in_view(axis: Any, locs: Any) -> Any:
    """Which tick locations are in the view of ``axis`` (on its scale, with a margin
    wider than the draw's, so that none it would draw is left out)."""
    transform = axis.get_transform()
    with np.errstate(invalid="ignore", divide="ignore"):
        lo, hi = sorted(transform.transform(np.asarray(axis.get_view_interval(), dtype=float)))
        at = transform.transform(np.asarray(locs, dtype=float))
    tol = 1e-6 * (hi - lo)
    return (at >= lo - tol) & (at <= hi + tol)


def _place(fig: Figure, axes: list[Any], rows: Any, columns: Any) -> None:
    """Set the axes' extents along the rows (from the top) or columns (from the left).

    ``rows``/``columns``: ``(start, end, before, after)`` in pixels, the room at the
    figure's top (left) and bottom (right) edge outside the grid, and above (left of)
    and below (right of) the axes of each row (column); ``None`` keeps that direction.
    """
    for spacing, vertical in ((rows, True), (columns, False)):
        if spacing is None:
            continue
        start, end, before, after = spacing
        n = len(before)
        size = fig.bbox.height if vertical else fig.bbox.width
        gaps = [after[k] + before[k + 1] for k in range(n - 1)]
        cell = (size - start - before[0] - end - after[-1] - sum(gaps)) / n
        if cell <= 0:
            continue  # too small a figure for its decorations: leave it as it is
        lo = start + before[0] + np.concatenate([[0.0], np.cumsum(np.add(gaps, cell))])
        for ax in axes:
            spec = ax.get_subplotspec()
            span = spec.rowspan if vertical else spec.colspan
            a, b = lo[span.start] / size, (lo[span.stop - 1] + cell) / size
            box = ax.get_position(original=True)
            if vertical:
                box = Bbox.from_extents(box.x0, 1.0 - b, box.x1, 1.0 - a)
            else:
                box = Bbox.from_extents(a, box.y0, b, box.y1)
            ax.set_position(box)
            ax.set_in_layout(True)  # set_position takes it out of layout engines


def _renderer(fig: Figure) -> Any:
    """The renderer the figure will be drawn with: Agg's (which the draw then reuses,
    with the sizes of the texts measured), or the vector backend's it is printed with,
    as matplotlib's own layout engines get it."""
    get = getattr(fig.canvas, "get_renderer", None) or getattr(fig, "_get_renderer", None)
    if get is not None:
        return get()
    from matplotlib.backends.backend_agg import RendererAgg

    return RendererAgg(int(fig.bbox.width), int(fig.bbox.height), fig.dpi)


def _text_box(fig: Figure, renderer: Any, s: str, prop: Any, va: str = "baseline") -> Any:
    """The box (pixels) of the text ``s`` in the font ``prop`` drawn at the origin."""
    text = Text(0.0, 0.0, s, fontproperties=prop, va=va)
    text.set_figure(fig)
    return text.get_window_extent(renderer)


def _tick_labels(axis: Any) -> list[tuple[Any, list[tuple[float, str]]]]:
    """Per tick group (major, minor) of ``axis``, a tick of it and its labelled ticks
    as the draw will label them (``Axis._update_ticks``): ``(location, label)``."""
    groups = []
    for locs, formatter, ticks in (
        (axis.get_majorticklocs(), axis.get_major_formatter(), axis.majorTicks),
        (axis.get_minorticklocs(), axis.get_minor_formatter(), axis.minorTicks),
    ):
        if len(locs) == 0:
            continue
        labels = formatter.format_ticks(locs)
        inside = _in_view(axis, locs)
        shown = [(v, s) for v, s, i in zip(locs, labels, inside, strict=True) if s and i]
        if shown and ticks[0].label1.get_visible():
            groups.append((ticks[0], shown))
    return groups


def _y_decorations(ax: Any, renderer: Any) -> tuple[float, float, float]:
    """How far (pixels) the y ticks and their labels, then the y label reach left of
    ``ax``; how far its y offset text (or a title lifted clear of it) reaches above."""
    fig = ax.get_figure()
    pt = fig.dpi / 72.0
    axis = ax.yaxis
    ticks = axis.majorTicks[0].get_tick_padding() * pt
    for tick, shown in _tick_labels(axis):
        prop = tick.label1.get_fontproperties()
        widest = max(_text_box(fig, renderer, s, prop).width for _, s in shown)
        ticks = max(ticks, (tick.get_tick_padding() + tick.get_pad()) * pt + widest)
    label = 0.0
    if ax.get_ylabel():
        label = axis.labelpad * pt + axis.label.get_window_extent(renderer).width
    above = 0.0
    offset = axis.get_major_formatter().get_offset()
    if offset and axis.offsetText.get_visible():
        box = _text_box(fig, renderer, offset, axis.offsetText.get_fontproperties())
        above = axis.OFFSETTEXTPAD * pt + box.y1
        title = ax.title.get_window_extent(renderer) if ax.get_title() else None
        if title is not None and title.x0 < ax.bbox.x0 + box.x1 and title.y0 < ax.bbox.y1 + above:
            # as Axes._update_title_position would (for a title whose y was given)
            lift = ax.bbox.y1 + above - title.y0
            ax.title.set_y(ax.title.get_position()[1] + lift / ax.bbox.height)
            above = max(above, title.y1 + lift - ax.bbox.y1)
    return ticks, label, above


def _above(ax: Any, renderer: Any) -> float:
    """How far (pixels) the title and the texts of ``ax`` reach above it."""
    top = ax.bbox.y1
    reach = [
        text.get_window_extent(renderer).y1 - top
        for text in (ax.title, *ax.texts)
        if text.get_visible() and text.get_text()
    ]
    return max([0.0, *reach])


def _below(ax: Any, renderer: Any) -> tuple[float, float]:
    """How far (pixels) the x ticks and their labels, then the x label reach below
    ``ax``."""
    fig = ax.get_figure()
    pt = fig.dpi / 72.0
    tick = ax.xaxis.majorTicks[0]
    ticks = tick.get_tick_padding() * pt
    if tick.label1.get_visible():
        box = _text_box(fig, renderer, "0", tick.label1.get_fontproperties(), va="top")
        ticks += tick.get_pad() * pt - box.y0
    label = 0.0
    if ax.get_xlabel():
        label = ax.xaxis.labelpad * pt + ax.xaxis.label.get_window_extent(renderer).height
    return ticks, label


def _x_overhang(ax: Any, renderer: Any) -> float:
    """How far (pixels) the rightmost x tick label reaches right of ``ax``."""
    shown = [(v, s, tick) for tick, group in _tick_labels(ax.xaxis) for v, s in group]
    if not shown:
        return 0.0
    v, s, tick = max(shown, key=lambda item: item[0])
    x = ax.transData.transform((v, ax.get_ylim()[0]))[0]
    box = _text_box(ax.get_figure(), renderer, s, tick.label1.get_fontproperties())
    return max(0.0, x + 0.5 * box.width - ax.bbox.x1)


def _style(ax: Any) -> None:
    ax.grid(True, color="0.88", linewidth=0.6)
    ax.set_axisbelow(True)
    ax.tick_params(labelsize=8)


def _leg_index(leg: str | int) -> int:
    if leg in (0, "left", "l", "L"):
        return 0
    if leg in (1, "right", "r", "R"):
        return 1
    raise ConfigError(f"leg {leg!r}: expected 'left' or 'right'")


class _Axis:
    """The x axis of window series: positions, breaks between separate runs, phases."""

    def __init__(self, window: np.ndarray, time: np.ndarray, phase: np.ndarray, x: str):
        window = np.asarray(window)
        self.time = np.asarray(time, dtype=float)
        self.phase = np.asarray(phase)
        #: positions (in the window) where a new run of consecutive samples starts
        self.breaks = np.flatnonzero(np.diff(window) != 1) + 1
        if x == "sample":
            self.x = np.arange(window.size, dtype=float)
            self.label = "sample in the window"
        elif x == "time":
            self.x = self.time.copy()
            self.label = "time (s)"
        else:
            raise ConfigError(f"x {x!r}: expected 'sample' or 'time'")
        self.kind = x
        phases = [p for p in dict.fromkeys(self.phase.tolist())]
        if len(phases) == 1:
            self.label += f" ({_PHASE_WORDS.get(phases[0], phases[0])})"
        self.mixed = len(phases) > 1

    def gapped(self, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``(x, y)`` with NaN inserted between separate runs so no line crosses a gap."""
        y = np.asarray(y, dtype=float)
        if self.breaks.size == 0:
            return self.x, y
        return np.insert(self.x, self.breaks, np.nan), np.insert(y, self.breaks, np.nan, axis=0)

    def runs(self) -> list[slice]:
        edges = [0, *self.breaks.tolist(), self.x.size]
        return [slice(a, b) for a, b in itertools.pairwise(edges)]

    def step(self) -> float:
        d = np.diff(self.x)
        d = d[np.isfinite(d) & (d > 0)]
        return float(np.median(d)) if d.size else 1.0

    def decorate(self, ax: Any, label_runs: bool = False) -> list[Patch]:
        """Dividers between runs (sample axis), shaded phases; returns legend patches."""
        half = 0.5 * self.step()
        patches: dict[str, Patch] = {}
        if self.mixed:
            for run in self.runs():
                ph = self.phase[run]
                xs = self.x[run]
                start = 0
                for k in range(1, ph.size + 1):
                    if k == ph.size or ph[k] != ph[start]:
                        shade = _PHASE_SHADES.get(str(ph[start]))
                        if shade is not None:
                            ax.axvspan(
                                xs[start] - half, xs[k - 1] + half, color=shade[0], lw=0, zorder=0
                            )
                            patches[str(ph[start])] = Patch(color=shade[0], label=shade[1])
                        start = k
        if self.kind == "sample":
            for b in self.breaks:
                ax.axvline(b - 0.5, color="0.55", lw=0.8, ls=(0, (4, 3)), zorder=1)
        if label_runs and self.breaks.size:
            for run in self.runs():
                t = self.time[run]
                mid = 0.5 * (self.x[run][0] + self.x[run][-1])
                ax.annotate(
                    f"{t[0]:.2f}–{t[-1]:.2f} s",
                    xy=(mid, 1.0),
                    xycoords=("data", "axes fraction"),
                    xytext=(0, 2),
                    textcoords="offset points",
                    ha="center",
                    va="bottom",
                    fontsize=7,
                    color="0.35",
                )
        return list(patches.values())


def _analysis_axis(analysis: Any, x: str) -> _Axis:
    return _Axis(analysis.window, analysis.time, analysis.phase, x)


def _common_axis(analyses: Mapping[str, Any], x: str) -> _Axis:
    if not analyses:
        raise ConfigError("no analyses to plot (give a mapping of design name → Analysis)")
    items = list(analyses.items())
    first_name, first = items[0]
    for name, a in items[1:]:
        if not np.array_equal(np.asarray(a.window), np.asarray(first.window)):
            raise ConfigError(
                f"analyses {first_name!r} and {name!r} cover different windows; "
                "analyze every design on the same window to compare them"
            )
    return _analysis_axis(first, x)


def _design_color(name: str, k: int) -> str:
    key = name.lower()
    if key in _DESIGN_COLORS:
        return _DESIGN_COLORS[key]
    cycle = ("tab:purple", "tab:brown", "tab:pink", "tab:olive", "tab:cyan")
    return cycle[k % len(cycle)]


def _is_intuitive(name: str) -> bool:
    return name.lower().startswith("intuitive")


# -- inverse dynamics ---------------------------------------------------------------


def _reference_series(reference: Any, label: str) -> tuple[np.ndarray, np.ndarray] | None:
    if reference is None:
        return None
    has = getattr(reference, "has", None)
    if has is not None and not has(label):
        return None
    try:
        y = np.asarray(reference.column(label), dtype=float)
    except (RobowalkError, KeyError, ValueError):
        return None
    return np.asarray(reference.time, dtype=float), y


def _panel_layout(labels: Sequence[str]) -> list[tuple[int | None, int | None]]:
    """Rows of (column 0, column 1) label indices: whole-body coordinates two per row
    (moments first), then each joint as (left, right)."""
    coords = [lab.rsplit("_", 1)[0] for lab in labels]
    singles = [i for i, c in enumerate(coords) if not c.endswith(("_l", "_r"))]
    singles.sort(key=lambda i: (not labels[i].endswith("_moment"), i))
    rows: list[tuple[int | None, int | None]] = []
    for k in range(0, len(singles), 2):
        pair = singles[k : k + 2]
        rows.append((pair[0], pair[1] if len(pair) > 1 else None))
    seen: set[int] = set(singles)
    for i, c in enumerate(coords):
        if i in seen:
            continue
        stem = c[:-2]
        left = next((j for j, d in enumerate(coords) if d == stem + "_l"), None)
        right = next((j for j, d in enumerate(coords) if d == stem + "_r"), None)
        rows.append((left, right))
        seen.update(j for j in (left, right) if j is not None)
    return rows


def joint_moments(
    id_result: Any,
    reference: Any = None,
    model: Any = None,
    *,
    gait: Any = None,
    reference_label: str = "OpenSim",
) -> Figure:
    """Inverse-dynamics generalized forces over time, one panel per coordinate.

    Whole-body coordinates fill the first rows; each joint is a row (left, right).
    Moments are in N·m, the pelvis translations' forces in N.

    Parameters
    ----------
    id_result : InverseDynamics
        The result to draw (``.time``, ``.tau``, ``.labels``).
    reference : Storage or InverseDynamics, optional
        Another result to overlay dashed, e.g. OpenSim's own ID output read with
        :func:`robowalk.io.storage.read_storage` (matched by column name).
    model : HumanModel, optional
        Names the planar base's coordinates (whose generalized forces are the
        residuals) and titles the figure.
    gait : Gait, optional
        The gait the result came from, to shade single support.
    reference_label : str, optional
        The legend entry of ``reference`` (default ``"OpenSim"``).

    Returns
    -------
    matplotlib.figure.Figure
        The figure (not shown; see :func:`save`).
    """
    labels = list(id_result.labels)
    time = np.asarray(id_result.time, dtype=float)
    tau = np.asarray(id_result.tau, dtype=float)
    base = _base_coordinates(model, labels)
    layout = _panel_layout(labels)
    fig = _figure(7.0, 1.55 * len(layout) + 0.9)
    axes = np.atleast_2d(fig.subplots(len(layout), 2, sharex=True, squeeze=False))
    gait_phase = None if gait is None else getattr(gait, "phase", None)
    phase = None
    if gait_phase is not None and len(gait_phase) == time.size:
        phase = np.asarray(gait_phase)
    shown = phase if phase is not None else np.full(time.size, "-")
    axis = _Axis(np.arange(time.size), time, shown, "time")
    patches: list[Patch] = []
    handles: dict[str, Any] = {}
    for row, pair in enumerate(layout):
        for col, index in enumerate(pair):
            ax = axes[row, col]
            if index is None:
                ax.set_visible(False)
                continue
            _style(ax)
            label = labels[index]
            if phase is not None:
                patches = axis.decorate(ax) or patches
            (line,) = ax.plot(time, tau[:, index], color="k", lw=1.3, label="robowalk")
            handles.setdefault("robowalk", line)
            ref = _reference_series(reference, label)
            if ref is not None:
                (rline,) = ax.plot(*ref, color="tab:orange", lw=1.2, ls="--", label=reference_label)
                handles.setdefault(reference_label, rline)
            ax.axhline(0.0, color="0.6", lw=0.6)
            coord = label.rsplit("_", 1)[0]
            title = label + (" (residual)" if coord in base else "")
            ax.set_title(title, fontsize=8.5)
            unit = "N" if label.endswith("_force") else "N·m"
            what = "force" if unit == "N" else "moment"
            ax.set_ylabel(f"{what} ({unit})", fontsize=8)
    for ax in axes[-1]:
        ax.set_xlabel("time (s)", fontsize=8.5)
    # the last visible panel of each column carries the x label
    for col in range(2):
        visible = [axes[r, col] for r in range(len(layout)) if axes[r, col].get_visible()]
        if visible:
            visible[-1].set_xlabel("time (s)", fontsize=8.5)
            visible[-1].xaxis.set_tick_params(labelbottom=True)
    entries = list(handles.values()) + patches
    fig.legend(
        handles=entries,
        loc="outside lower center",
        ncol=min(len(entries), 4),
        fontsize=8,
        frameon=False,
    )
    name = getattr(model, "name", None)
    loads = getattr(id_result, "loads", "measured")
    what = "measured ground reaction forces" if loads == "measured" else "no external loads"
    fig.suptitle(
        "Inverse dynamics" + (f" of {name}" if name else "") + f" with {what}\n"
        "joints: left leg in the left column, right leg in the right column",
        fontsize=9.5,
    )
    return fig


def _base_coordinates(model: Any, labels: Sequence[str]) -> set[str]:
    spec = getattr(model, "spec", None)
    if spec is not None:
        for joint in spec.joints:
            if getattr(joint, "kind", None) == "planar":
                return set(joint.coordinates)
            if hasattr(joint, "axes") and joint.parent == -1:  # an ExactModel's base joint
                return {spec.coordinates[a.coordinate] for a in joint.axes if a.coordinate >= 0}
    return {lab.rsplit("_", 1)[0] for lab in labels[:3] if lab.startswith("pelvis_")}


# -- one design ---------------------------------------------------------------------


def knee_force(analysis: Any, *, x: str = "sample") -> Figure:
    """Paper Figure 13: each knee's bone-on-bone force, with and without RoboWalk.

    The joint reaction force magnitude (N) with the device (solid) and without it
    (dash-dot), over the analysis window.

    Parameters
    ----------
    analysis : Analysis
        What :func:`robowalk.analyze` returned.
    x : {"sample", "time"}, optional
        The x axis: the sample number within the window (default; separate stance
        periods are broken apart) or time (s).

    Returns
    -------
    matplotlib.figure.Figure
        The figure (not shown; see :func:`save`).

    Raises
    ------
    ConfigError
        If ``x`` is not ``"sample"`` or ``"time"``.
    """
    axis = _analysis_axis(analysis, x)
    fig = _figure(7.0, 4.6)
    axes = fig.subplots(2, 1, sharex=True)
    patches: list[Patch] = []
    for leg, ax in enumerate(axes):
        _style(ax)
        patches = axis.decorate(ax, label_runs=leg == 0) or patches
        color = _LEG_COLORS[leg]
        ax.plot(
            *axis.gapped(analysis.knee_force[:, leg]), color=color, lw=1.6, label="with RoboWalk"
        )
        ax.plot(
            *axis.gapped(analysis.knee_force_without[:, leg]),
            color=color,
            lw=1.3,
            ls="-.",
            label="without RoboWalk",
        )
        side = "F_KL" if leg == 0 else "F_KR"
        ax.set_ylabel(f"{_LEG_NAMES[leg]} knee ${side[0]}_{{{side[2:]}}}$ (N)", fontsize=8.5)
        ax.set_ylim(bottom=0)
        ax.legend(fontsize=7.5, loc="upper right", frameon=False)
    axes[-1].set_xlabel(axis.label, fontsize=8.5)
    if patches:
        fig.legend(handles=patches, loc="outside lower center", ncol=len(patches), fontsize=7.5)
    fig.suptitle(f"Knee joint (bone-on-bone) force, design {analysis.design}", fontsize=9.5)
    return fig


def motor_and_horizontal_force(
    analysis: Any, title: str | None = None, *, x: str = "sample"
) -> Figure:
    """Paper Figures 15 and 17: each robot leg's motor torque and the horizontal force.

    The motor torque Tm (N·m) and the disturbing horizontal force Fx on the user (N,
    + forward) over the window. The grey ±8 N·m band is the seat-attachment limit (the
    seat stays on while the stance ``|Tm| ≥ 8`` N·m); a swing leg's Tm is 0 by the
    control law.

    Parameters
    ----------
    analysis : Analysis
        What :func:`robowalk.analyze` returned.
    title : str, optional
        The figure's title (default: none).
    x : {"sample", "time"}, optional
        The x axis: the sample number within the window (default; separate stance
        periods are broken apart) or time (s).

    Returns
    -------
    matplotlib.figure.Figure
        The figure (not shown; see :func:`save`).

    Raises
    ------
    ConfigError
        If ``x`` is not ``"sample"`` or ``"time"``.
    """
    axis = _analysis_axis(analysis, x)
    fig = _figure(7.0, 4.8)
    ax_tm, ax_fx = fig.subplots(2, 1, sharex=True)
    for ax in (ax_tm, ax_fx):
        _style(ax)
    patches = axis.decorate(ax_tm, label_runs=True)
    axis.decorate(ax_fx)
    role = _leg_roles(analysis.phase)
    for leg in (0, 1):
        ax_tm.plot(
            *axis.gapped(analysis.motor_torque[:, leg]),
            color=_LEG_COLORS[leg],
            lw=1.5,
            ls="-" if leg == 0 else "--",
            label=f"$T_m$ {_LEG_NAMES[leg]} leg{role[leg]}",
        )
    ax_tm.axhspan(-8.0, 8.0, color="0.5", alpha=0.15, lw=0, label="|Tm| < 8 N·m: seat may lift")
    ax_tm.axhline(0.0, color="0.6", lw=0.6)
    ax_tm.set_ylabel("motor torque $T_m$ (N·m)", fontsize=8.5)
    rms = analysis.rms_horizontal_force
    fx_label = "$F_x$" + (f" (RMS {rms:.1f} N)" if math.isfinite(rms) else "")
    ax_fx.plot(*axis.gapped(analysis.horizontal_force), color="k", lw=1.5, label=fx_label)
    ax_fx.axhline(0.0, color="0.6", lw=0.6)
    ax_fx.set_ylabel("horizontal force $F_x$ (N)", fontsize=8.5)
    ax_fx.set_xlabel(axis.label, fontsize=8.5)
    handles = ax_tm.get_legend_handles_labels()[0] + ax_fx.get_legend_handles_labels()[0]
    fig.legend(
        handles=handles + patches,
        loc="outside lower center",
        ncol=3 if len(handles + patches) > 4 else len(handles + patches),
        fontsize=7.5,
        frameon=False,
    )
    fig.suptitle(
        title or f"RoboWalk motor torque and horizontal force on the user\n{analysis.design}",
        fontsize=9.5,
    )
    return fig


def _leg_roles(phase: np.ndarray) -> tuple[str, str]:
    """`` (stance)``/`` (swing)`` per leg when the whole window is one single support."""
    phases = set(np.asarray(phase).tolist())
    if phases == {"SSP_L"}:
        return " (stance)", " (swing)"
    if phases == {"SSP_R"}:
        return " (swing)", " (stance)"
    return "", ""


# -- several designs ----------------------------------------------------------------


def knee_torque(
    analyses: Mapping[str, Any],
    leg: str = "left",
    *,
    hatch: str | None = None,
    x: str = "sample",
) -> Figure:
    """Paper Figure 19: the user's knee torque (N·m) without and with each design.

    Without the robot (dotted), with the intuitive design (dashed) and with the
    optimized designs (solid).

    Parameters
    ----------
    analyses : mapping of str to Analysis
        Design name to its analysis, all on the same window. A name starting with
        ``"intuitive"`` is drawn dashed; the no-robot torque is taken from the first
        analysis.
    leg : {"left", "right"}, optional
        The leg (default ``"left"``).
    hatch : str, optional
        The design whose improvement on the no-robot torque is hatched (where its
        ``|τ|`` is below the no-robot ``|τ|``); default ``"hmil"`` if present, else the
        last design that is not the intuitive one.
    x : {"sample", "time"}, optional
        The x axis: the sample number within the window (default; separate stance
        periods are broken apart) or time (s).

    Returns
    -------
    matplotlib.figure.Figure
        The figure (not shown; see :func:`save`).

    Raises
    ------
    ConfigError
        If ``leg``, ``x`` or ``hatch`` is unknown, ``analyses`` is empty, or the
        analyses cover different windows.
    """
    k = _leg_index(leg)
    axis = _common_axis(analyses, x)
    names = list(analyses)
    if hatch is None:
        optimized = [n for n in names if not _is_intuitive(n)]
        hatch = "hmil" if "hmil" in names else (optimized[-1] if optimized else None)
    elif hatch not in analyses:
        raise ConfigError(f"hatch {hatch!r} is not one of the designs: {', '.join(names)}")
    fig = _figure(7.0, 4.0, layout=_GridLayout())
    ax = fig.add_subplot()
    _style(ax)
    patches = axis.decorate(ax, label_runs=True)
    without = analyses[names[0]].knee_torque_without[:, k]
    ax.plot(*axis.gapped(without), color="k", lw=1.6, ls=":", label="without robot")
    for j, name in enumerate(names):
        a = analyses[name]
        color = _design_color(name, j)
        ls = "--" if _is_intuitive(name) else "-"
        ax.plot(*axis.gapped(a.knee_torque[:, k]), color=color, lw=1.5, ls=ls, label=name)
    if hatch is not None:
        xs, opt = axis.gapped(analyses[hatch].knee_torque[:, k])
        _, wo = axis.gapped(without)
        with np.errstate(invalid="ignore"):
            better = np.abs(opt) < np.abs(wo)
        color = _design_color(hatch, names.index(hatch))
        ax.fill_between(
            xs,
            wo,
            opt,
            where=better,
            interpolate=True,
            facecolor="none",
            edgecolor=color,
            hatch="////",
            lw=0.0,
            label="|τ| below no robot" + ("" if len(names) == 1 else f" ({hatch})"),
        )
    ax.axhline(0.0, color="0.6", lw=0.6)
    ax.set_xlabel(axis.label, fontsize=8.5)
    ax.set_ylabel(f"{_LEG_NAMES[k]} knee torque τ (N·m)", fontsize=8.5)
    handles, _ = ax.get_legend_handles_labels()
    ax.legend(handles=handles + patches, fontsize=7.5, frameon=False, ncol=2, loc="best")
    fig.suptitle(f"User's {_LEG_NAMES[k]} knee torque with and without RoboWalk", fontsize=9.5)
    return fig


def speed_torque(analyses: Mapping[str, Any], leg: str = "left") -> Figure:
    """Paper Figure 20: the actuator's speed–torque diagram, per design.

    ``|Tm|`` (N·m) against ``|motor speed|`` (rpm) over the leg's single-support
    samples (its stance, where the motor works; in DSP the torque is 0). Each design's
    peak ``|Tm|`` is starred and labelled.

    Parameters
    ----------
    analyses : mapping of str to Analysis
        Design name to its analysis (same window).
    leg : {"left", "right"}, optional
        The leg (default ``"left"``).

    Returns
    -------
    matplotlib.figure.Figure
        The figure (not shown; see :func:`save`).

    Raises
    ------
    ConfigError
        If ``leg`` is unknown, ``analyses`` is empty or cover different windows, or
        the robot reaches no single-support sample of the leg.
    """
    k = _leg_index(leg)
    axis = _common_axis(analyses, "sample")
    stance_label = ("SSP_L", "SSP_R")[k]
    fig = _figure(7.0, 4.0, layout=_GridLayout())
    ax = fig.add_subplot()
    _style(ax)
    any_points = False
    for j, (name, a) in enumerate(analyses.items()):
        color = _design_color(name, j)
        tm = np.abs(np.asarray(a.motor_torque[:, k], dtype=float))
        rpm = np.abs(np.asarray(a.motor_speed_rpm[:, k], dtype=float))
        keep = (np.asarray(a.phase) == stance_label) & np.isfinite(tm) & np.isfinite(rpm)
        tm_g = np.where(keep, tm, np.nan)
        rpm_g = np.where(keep, rpm, np.nan)
        _, tm_line = axis.gapped(tm_g)
        _, rpm_line = axis.gapped(rpm_g)
        ls = "--" if _is_intuitive(name) else "-"
        label = name
        if keep.any():
            any_points = True
            i = int(np.nanargmax(tm_g))
            label = f"{name}: peak {tm[i]:.1f} N·m at {rpm[i]:.1f} rpm"
            ax.plot(
                rpm[i],
                tm[i],
                marker="*",
                ms=13,
                color=color,
                mec="k",
                mew=0.6,
                ls="none",
                zorder=5,
            )
        ax.plot(rpm_line, tm_line, color=color, lw=1.0, ls=ls, marker="o", ms=2.5, label=label)
    if not any_points:
        raise ConfigError(
            f"no {_LEG_NAMES[k]} single-support ({stance_label}) samples the robot reaches "
            "in these analyses; analyze a window that contains them"
        )
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=0)
    ax.set_xlabel("|motor speed| (rpm)", fontsize=8.5)
    ax.set_ylabel("|motor torque $T_m$| (N·m)", fontsize=8.5)
    star = plt.Line2D([], [], marker="*", ms=10, color="0.5", mec="k", ls="none", label="peak")
    handles, _ = ax.get_legend_handles_labels()
    ax.legend(handles=[*handles, star], fontsize=7.5, frameon=False, loc="best")
    fig.suptitle(
        f"Speed–torque diagram of the {_LEG_NAMES[k]} actuator in {_LEG_NAMES[k]} single support",
        fontsize=9.5,
    )
    return fig


# -- optimization -------------------------------------------------------------------


def _variable_names(result: Any, width: int) -> list[str]:
    names = list(getattr(result, "variables", ()) or ())
    if len(names) != width:
        names = list(_DEFAULT_VARIABLES[:width])
    return names


def _variable_label(name: str) -> str:
    sym, unit = _VARIABLES.get(name, (name, ""))
    return f"{sym} ({unit})" if unit else sym


def _cost_axes(fig: Figure, n_vars: int, cost_first: bool) -> tuple[Any, list[Any]]:
    """A full-width cost panel and the variables two per row below (or above) it."""
    rows = [["cost", "cost"]]
    var_rows = [[f"v{j}", f"v{j + 1}" if j + 1 < n_vars else "."] for j in range(0, n_vars, 2)]
    mosaic = rows + var_rows if cost_first else var_rows + rows
    axes = fig.subplot_mosaic(mosaic, empty_sentinel=".")
    return axes["cost"], [axes[f"v{j}"] for j in range(n_vars)]


def _cost_scale(ax: Any, cost: np.ndarray) -> None:
    finite = cost[np.isfinite(cost)]
    if finite.size and np.all(finite > 0) and finite.max() > 10.0 * finite.min():
        ax.set_yscale("log")
    else:
        ax.ticklabel_format(axis="y", style="sci", scilimits=(-3, 4))


def _bottom_labels(axes: list[Any], label: str) -> None:
    """Same x range everywhere; the x label on each column's lowest panel."""
    lo = min(ax.get_xlim()[0] for ax in axes)
    hi = max(ax.get_xlim()[1] for ax in axes)
    for ax in axes:
        ax.set_xlim(lo, hi)
        if _nothing_below(ax, axes):
            ax.set_xlabel(label, fontsize=8.5)


def _nothing_below(ax: Any, axes: list[Any]) -> bool:
    box = ax.get_subplotspec()
    for other in axes:
        o = other.get_subplotspec()
        if (
            other is not ax
            and o.rowspan.start >= box.rowspan.stop
            and set(o.colspan) & set(box.colspan)
        ):
            return False
    return True


def convergence(
    result: Any,
    *,
    bounds: Mapping[str, tuple[float, float]] | None = None,
    x: str = "sample",
) -> Figure:
    """Paper Figures 16 and 18 (and 14): how the optimization converged.

    The best cost and the best design variables (L, r, R in m, θopt in degrees)
    against the PSO iteration; for strategy 1 (``result.per_sample``), paper Figure
    14: the optimum at every window sample and its J₁, with the mean of the optima
    (dashed) and the representative optimum (starred) marked.

    Parameters
    ----------
    result : OptimizeResult
        What :func:`robowalk.optimize` returned.
    bounds : mapping of str to tuple of (float, float), optional
        The search box by variable name (θopt in degrees), drawn as dotted lines so a
        variable pinned to a bound is obvious.
    x : {"sample", "time"}, optional
        Strategy 1's x axis: the sample number in the window (default) or time (s).

    Returns
    -------
    matplotlib.figure.Figure
        The figure (not shown; see :func:`save`).
    """
    if getattr(result, "per_sample", None) is not None:
        return _per_sample_convergence(result, bounds, x)
    hist = result.history
    xs = np.asarray(hist["x"], dtype=float)
    cost = np.asarray(hist["cost"], dtype=float)
    violation = np.asarray(hist["violation"], dtype=float)
    names = _variable_names(result, xs.shape[1])
    fig = _figure(7.0, 1.5 * (math.ceil(len(names) / 2) + 1) + 1.0, layout=_GridLayout())
    ax_cost, ax_vars = _cost_axes(fig, len(names), cost_first=True)
    it = np.arange(cost.size)
    color = _design_color(result.strategy, 0)
    for j, name in enumerate(names):
        ax = ax_vars[j]
        _style(ax)
        ax.plot(it, xs[:, j], color=color, lw=1.5, drawstyle="steps-post")
        _draw_bounds(ax, bounds, name)
        ax.set_ylabel(_variable_label(name), fontsize=8.5)
        sym, unit = _VARIABLES.get(name, (name, ""))
        value = f"{xs[-1, j]:.3g}" + (unit if unit == "°" else f" {unit}")
        # y given: the draw keeps it there (_GridLayout lifts it clear of an offset text)
        ax.set_title(f"best {sym} = {value}".rstrip(), fontsize=8.5, y=1.0)
    _style(ax_cost)
    objective = "J₃" if result.strategy == "hmil" else "J₂"
    ax_cost.plot(it, cost, color="k", lw=1.5, drawstyle="steps-post", label=f"best {objective}")
    infeasible = violation > 0
    if infeasible.any():
        ax_cost.plot(
            it[infeasible], cost[infeasible], "x", color="tab:red", ms=4, label="still infeasible"
        )
        ax_cost.legend(fontsize=7.5, frameon=False)
    _cost_scale(ax_cost, cost)
    ax_cost.set_ylabel(f"best cost {objective}", fontsize=8.5)
    state = "feasible" if result.violation == 0 else f"violation {result.violation:.3g}"
    ax_cost.set_title(f"final {objective} = {cost[-1]:.5g} ({state})", fontsize=8.5, y=1.0)
    _bottom_labels([ax_cost, *ax_vars], "PSO iteration")
    fig.suptitle(
        _STRATEGY_TITLES.get(result.strategy, result.strategy)
        + f"\nbest design per iteration; {result.nfev} evaluations in {result.wall_time:.2f} s",
        fontsize=9,
    )
    return fig


def _draw_bounds(ax: Any, bounds: Mapping[str, tuple[float, float]] | None, name: str) -> None:
    if bounds and name in bounds:
        for b in bounds[name]:
            ax.axhline(b, color="0.6", lw=0.8, ls=(0, (1, 2)))


def _per_sample_convergence(
    result: Any, bounds: Mapping[str, tuple[float, float]] | None, x: str
) -> Figure:
    ps = result.per_sample
    a = result.analysis
    axis = _analysis_axis(a, x)
    optima = np.asarray(ps.optima, dtype=float)
    names = _variable_names(result, optima.shape[1])
    mean = np.nanmean(optima, axis=0)
    mean_design = getattr(ps, "mean", None)
    if mean_design is not None:
        mean = np.array([getattr(mean_design, n, mean[j]) for j, n in enumerate(names)])
    rep = int(ps.representative)
    fig = _figure(7.0, 1.5 * (math.ceil(len(names) / 2) + 1) + 1.4, layout=_GridLayout())
    ax_cost, ax_vars = _cost_axes(fig, len(names), cost_first=False)
    color = _design_color("per-sample", 0)
    patches: list[Patch] = []
    for j, name in enumerate(names):
        ax = ax_vars[j]
        _style(ax)
        patches = axis.decorate(ax, label_runs=j < 2) or patches
        ax.plot(
            *axis.gapped(optima[:, j]),
            color=color,
            lw=1.3,
            marker="o",
            ms=2.5,
            label="optimum at the sample",
        )
        ax.axhline(mean[j], color="k", lw=1.0, ls="--", label="mean of the optima")
        ax.plot(
            axis.x[rep],
            optima[rep, j],
            marker="*",
            ms=12,
            color="tab:red",
            mec="k",
            mew=0.5,
            ls="none",
            zorder=5,
            label="representative optimum",
        )
        _draw_bounds(ax, bounds, name)
        ax.set_ylabel(_variable_label(name), fontsize=8.5)
    _style(ax_cost)
    axis.decorate(ax_cost)
    cost = np.asarray(ps.optima_cost, dtype=float)
    viol = np.asarray(ps.optima_violation, dtype=float)
    ax_cost.plot(*axis.gapped(cost), color=color, lw=1.3, marker="o", ms=2.5)
    ax_cost.plot(axis.x[rep], cost[rep], marker="*", ms=12, color="tab:red", mec="k", mew=0.5)
    bad = viol > 0
    if bad.any():
        ax_cost.plot(
            axis.x[bad],
            cost[bad],
            "x",
            color="tab:red",
            ms=5,
            ls="none",
            label="infeasible at its sample",
        )
        ax_cost.legend(fontsize=7.5, frameon=False)
    _cost_scale(ax_cost, cost)
    ax_cost.set_ylabel("J₁ at the sample", fontsize=8.5)
    _bottom_labels([ax_cost, *ax_vars], axis.label)
    handles, _ = ax_vars[0].get_legend_handles_labels()
    fig.legend(
        handles=handles + patches,
        loc="outside lower center",
        ncol=3,
        fontsize=7.5,
        frameon=False,
    )
    t_rep = float(a.time[rep])
    mean_state = (
        "feasible" if ps.mean_violation == 0 else f"infeasible (violation {ps.mean_violation:.3g})"
    )
    fig.suptitle(
        _STRATEGY_TITLES["per-sample"]
        + f"\nrepresentative: window sample {rep} (t = {t_rep:.3f} s); "
        f"mean of the optima {mean_state}",
        fontsize=9,
    )
    return fig


# -- populations --------------------------------------------------------------------

_POPULATION_COLOR = "tab:purple"
_METRICS = {
    "fun": "cost",
    "peak_motor_torque": "peak |Tm| (N·m)",
    "rms_motor_torque": "RMS stance Tm (N·m)",
    "rms_knee": "RMS knee torque (N·m)",
    "rms_horizontal_force": "RMS Fx (N)",
    "mean_knee_torque_left": "mean |τ knee L| (N·m)",
}
_OWN_COLOR = "0.25"


def _height_axes(fig: Figure, panels: Sequence[str]) -> dict[str, Any]:
    """Two panels per row, a shared height axis."""
    rows = [
        list(panels[j : j + 2]) + (["."] if j + 1 >= len(panels) else [])
        for j in range(0, len(panels), 2)
    ]
    axes = fig.subplot_mosaic(rows, empty_sentinel=".", sharex=True)
    for ax in axes.values():
        _style(ax)
        if _nothing_below(ax, list(axes.values())):
            ax.set_xlabel("subject height (m)", fontsize=8.5)
    return axes


def population_design(result: Any, own: Sequence[Any] | None = None) -> Figure:
    """A population design against each subject's own optimum, by subject height.

    Panels: the design variables (L, r, R, θopt) — the population design one line, each
    subject's own optimum a marker — and, per subject, the cost, the RMS knee torque and
    the RMS stance motor torque of both.

    Parameters
    ----------
    result : PopulationResult
        What ``robowalk.optimize(subjects=...)`` returned.
    own : sequence of OptimizeResult, optional
        Each subject's own optimum, in the order of ``result.subjects``
        (``robowalk.optimize(model, gait)`` per subject); without it only the population
        design is drawn.

    Returns
    -------
    matplotlib.figure.Figure
        The figure (not shown; see :func:`save`).

    Raises
    ------
    ConfigError
        ``own`` has another length than the subjects.
    """
    subjects = list(result.subjects)
    if own is not None and len(own) != len(subjects):
        raise ConfigError(f"own has {len(own)} results for {len(subjects)} subjects")
    order = np.argsort([s.height for s in subjects], kind="stable")
    h = np.array([subjects[i].height for i in order])
    panels = ["L", "r", "R", "theta_opt_deg", "cost", "rms_knee", "rms_tm_stance"]
    fig = _figure(7.0, 8.0)
    axes = _height_axes(fig, panels)
    x = result.x
    for name in ("L", "r", "R", "theta_opt_deg"):
        ax = axes[name]
        ax.axhline(getattr(x, name), color=_POPULATION_COLOR, lw=1.6, label="population design")
        if own is not None:
            ys = [getattr(own[i].x, name) for i in order]
            ax.plot(h, ys, "o", color=_OWN_COLOR, ms=4, label="own optimum")
        _draw_bounds(ax, result.bounds, name)
        ax.set_ylabel(_variable_label(name), fontsize=8.5)
    metrics = {
        "cost": ("cost", lambda r: r.fun),
        "rms_knee": ("RMS knee torque (N·m)", lambda r: r.terms["rms_knee"]),
        "rms_tm_stance": ("RMS stance motor torque (N·m)", lambda r: r.terms["rms_tm_stance"]),
    }
    for name, (label, get) in metrics.items():
        ax = axes[name]
        ax.plot(
            h,
            [get(subjects[i]) for i in order],
            "-x",
            color=_POPULATION_COLOR,
            ms=5,
            lw=1.2,
            label="population design",
        )
        if own is not None:
            ax.plot(
                h, [get(own[i]) for i in order], "o", color=_OWN_COLOR, ms=4, label="own optimum"
            )
        ax.set_ylabel(label, fontsize=8.5)
    axes["cost"].ticklabel_format(axis="y", style="sci", scilimits=(-3, 4))
    axes["L"].legend(fontsize=7.5, frameon=False)
    aggregate = result.aggregate if isinstance(result.aggregate, str) else "weighted"
    objective = "J₃" if result.strategy == "hmil" else "J₂"
    fig.suptitle(
        f"One design for {len(subjects)} subjects ({aggregate} {objective}): {x}", fontsize=9
    )
    return fig


def adjustable_links(result: Any) -> Figure:
    """An adjustable device by user height: the shared frame, each user's L and r within
    the adjustment ranges, their own optima, and what each user gives up.

    Parameters
    ----------
    result : AdjustableResult
        What :func:`robowalk.adjustable` returned.

    Returns
    -------
    matplotlib.figure.Figure
        The figure (not shown; see :func:`save`).
    """
    users = sorted(result.users, key=lambda u: u.height)
    h = np.array([u.height for u in users])
    panels = ["L", "r", "R", "theta_opt_deg", "cost", "loss"]
    fig = _figure(7.0, 7.0)
    axes = _height_axes(fig, panels)
    for name in ("L", "r", "R", "theta_opt_deg"):
        ax = axes[name]
        if name in result.ranges:
            lo, hi = result.ranges[name]
            ax.axhspan(lo, hi, color=_POPULATION_COLOR, alpha=0.12, lw=0, label="adjustment range")
            ax.plot(
                h,
                [getattr(u.design, name) for u in users],
                "-x",
                color=_POPULATION_COLOR,
                ms=5,
                lw=1.2,
                label="user's setting",
            )
        else:
            shared = result.R if name == "R" else result.theta_opt_deg
            ax.axhline(shared, color=_POPULATION_COLOR, lw=1.6, label="shared frame")
        ax.plot(
            h,
            [getattr(u.own, name) for u in users],
            "o",
            color=_OWN_COLOR,
            ms=4,
            label="own optimum",
        )
        ax.set_ylabel(_variable_label(name), fontsize=8.5)
        ax.legend(fontsize=7, frameon=False)
    ax = axes["cost"]
    ax.plot(
        h,
        [u.fun for u in users],
        "-x",
        color=_POPULATION_COLOR,
        ms=5,
        lw=1.2,
        label="adjustable device",
    )
    ax.plot(h, [u.own_fun for u in users], "o", color=_OWN_COLOR, ms=4, label="own optimum")
    ax.ticklabel_format(axis="y", style="sci", scilimits=(-3, 4))
    ax.set_ylabel("cost", fontsize=8.5)
    ax.legend(fontsize=7, frameon=False)
    ax = axes["loss"]
    ax.bar(h, [100 * u.loss for u in users], width=0.012, color=_POPULATION_COLOR)
    ax.axhline(100 * result.tolerance, color="tab:red", lw=1.0, ls="--", label="tolerance")
    ax.set_ylabel("cost above own optimum (%)", fontsize=8.5)
    ax.legend(fontsize=7, frameon=False)
    (l_lo, l_hi), (r_lo, r_hi) = result.ranges["L"], result.ranges["r"]
    fig.suptitle(
        f"Adjustable links: R {result.R:.3f} m, θopt {result.theta_opt_deg:.1f}° shared; "
        f"L {l_lo:.3f}–{l_hi:.3f} m, r {r_lo:.3f}–{r_hi:.3f} m\n{result.message}",
        fontsize=9,
    )
    return fig


def sweep_against_height(
    table: Any,
    *,
    metrics: Sequence[str] = ("fun", "peak_motor_torque", "rms_knee", "rms_horizontal_force"),
) -> Figure:
    """A sweep's designs and metrics against subject height, one line per strategy and p.

    For each subject height, strategy and p the best run is drawn (feasible first, then the
    lowest cost, over seeds and device settings); failed tasks are left out.

    Parameters
    ----------
    table : pandas.DataFrame or mapping of str to array_like
        What :func:`robowalk.sweep` returned (or its columns): ``height``, ``p``,
        ``strategy``, ``L``, ``r``, ``R``, ``theta_opt_deg``, ``fun``, ``violation`` and
        the ``metrics``; ``status`` when present.
    metrics : sequence of str, optional
        The metric columns drawn after the four design variables.

    Returns
    -------
    matplotlib.figure.Figure
        The figure (not shown; see :func:`save`).

    Raises
    ------
    ConfigError
        A column is missing, or no task succeeded.
    """
    names = ["L", "r", "R", "theta_opt_deg", *metrics]
    need = ["height", "p", "fun", "violation", *names]
    try:
        cols = {k: np.asarray(table[k]) for k in dict.fromkeys(need)}
    except (KeyError, TypeError) as e:
        raise ConfigError(f"the sweep table lacks a column: {e}") from None
    n = cols["height"].size
    strategy = np.asarray(table["strategy"]) if "strategy" in table else np.full(n, "")
    ok = np.asarray(table["status"]) == "ok" if "status" in table else np.ones(n, dtype=bool)
    if not ok.any():
        raise ConfigError("no task of the sweep succeeded: nothing to draw")
    best: dict[tuple[str, float, float], int] = {}
    for i in np.flatnonzero(ok):
        key = (str(strategy[i]), float(cols["p"][i]), float(cols["height"][i]))
        rank = (float(cols["violation"][i]) > 0, float(cols["fun"][i]))
        j = best.get(key)
        if j is None or rank < (float(cols["violation"][j]) > 0, float(cols["fun"][j])):
            best[key] = int(i)
    groups = sorted({k[:2] for k in best})
    fig = _figure(7.0, 1.9 * math.ceil(len(names) / 2) + 1.0)
    axes = _height_axes(fig, names)
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for g, (strat, p) in enumerate(groups):
        rows = sorted((h, i) for (s_, p_, h), i in best.items() if (s_, p_) == (strat, p))
        h = np.array([r[0] for r in rows])
        idx = np.array([r[1] for r in rows])
        label = f"{strat} p = {p:g}" if strat else f"p = {p:g}"
        for name in names:
            axes[name].plot(
                h,
                cols[name][idx].astype(float),
                "-o",
                ms=3.5,
                lw=1.2,
                color=colors[g % len(colors)],
                label=label,
            )
    for name in names:
        ax = axes[name]
        label = _variable_label(name) if name in _VARIABLES else _METRICS.get(name, name)
        ax.set_ylabel(label, fontsize=8.5)
    axes[names[0]].legend(fontsize=7, frameon=False)
    fig.suptitle(
        f"Sweep: the best design per subject height ({len(best)} of {int(ok.sum())} runs)",
        fontsize=9,
    )
    return fig


# -- output -------------------------------------------------------------------------


def save(fig: Figure, path: str | os.PathLike[str], *, dpi: int = DPI) -> None:
    """Write a figure to a file atomically and close it.

    The figure is rendered in memory, then written to a temporary file and renamed,
    so a failure never leaves a partial file under ``path``.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure (closed afterwards).
    path : str or os.PathLike
        The file; the format follows the suffix (``.png``, ``.pdf``, ``.svg``...).
    dpi : int, optional
        Resolution of raster formats (dots per inch), default :data:`DPI` (150).
    """
    try:
        suffix = os.fspath(path).rsplit(".", 1)[-1].lower() if "." in os.path.basename(path) else ""
        fmt = suffix if suffix in fig.canvas.get_supported_filetypes() else "png"
        atomic_write_bytes(path, _png(fig, dpi) if fmt == "png" else _render(fig, fmt, dpi))
    finally:
        plt.close(fig)


#: zlib level of saved PNGs: 1 draws the five figures of a compare ~14 % faster than
#: Pillow's default 6, for files ~10 % larger (the pixels are the same).
_PNG_COMPRESSION = 1


def _render(fig: Figure, fmt: str, dpi: int) -> bytes:
    buf = io.BytesIO()
    extra = {"pil_kwargs": {"compress_level": _PNG_COMPRESSION}} if fmt == "png" else {}
    fig.savefig(buf, format=fmt, dpi=dpi, **extra)
    return buf.getvalue()


def _png(fig: Figure, dpi: int) -> bytes:
    """The PNG of ``fig``, laid out once and drawn once: with a layout engine set,
    ``savefig`` would lay the figure out in a dry-run draw first, then draw it again."""
    if fig.get_dpi() != dpi:
        fig.set_dpi(dpi)  # text is measured at the resolution it is drawn at
    engine = fig.get_layout_engine()
    if engine is not None:
        engine.execute(fig)
        fig.set_layout_engine(None)
    return _render(fig, "png", dpi)
