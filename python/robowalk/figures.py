"""Seeing the augmented model: stick figures (paper Figure 12a), animations, the
Newton–Euler check (paper Figure 12b), and redrawing a results folder's figures.

>>> import robowalk, robowalk.figures as rf                           # doctest: +SKIP
>>> model = robowalk.HumanModel.default(); gait = robowalk.Gait.default(model)  # doctest: +SKIP
>>> a = robowalk.analyze(model, gait)                                  # doctest: +SKIP
>>> fig = rf.stick_figure(a, model, gait, samples=[0, 27, 54])         # doctest: +SKIP
>>> rf.animate(a, "walk.gif", model, gait)                             # doctest: +SKIP

The device is drawn from the analysis' own joint angles θ₁, θ₂ and the design, exactly
as docs/model.md §5–6 define it: ``K = O + L u(θ₁)``, ``E = K + r u(θ₁ + θ₂)`` with
``u(θ) = (sin θ, −cos θ)``, the bearings B₁, B₂ on the rail arc of radius R about O at
``θ₁ − θopt`` and ``θ₁ − θopt − θR``. The user's segments come from the model's body
poses. Figures follow :mod:`robowalk.plots`: left = blue, right = red, metres on equal
axes, forces in N; nothing is shown or saved unless asked (:func:`robowalk.plots.save`).
"""

from __future__ import annotations

import csv
import json
import math
import os
import tempfile
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, cast

import numpy as np
from matplotlib import pyplot as plt
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from robowalk import plots
from robowalk._arrays import read_only_fields
from robowalk.analysis import Analysis
from robowalk.augmented import AugmentedModel
from robowalk.design import Attachment, Design, Device
from robowalk.errors import ConfigError, RobowalkError
from robowalk.gait import Gait, is_exact
from robowalk.io.atomic import atomic_write_bytes, check_output_file
from robowalk.model import HumanModel

if TYPE_CHECKING:
    from robowalk.exact_model import ExactModel

__all__ = [
    "ANIMATION_FORMATS",
    "DeviceGeometry",
    "ResultsFileError",
    "StoredAnalysis",
    "StoredPerSample",
    "StoredResult",
    "animate",
    "device_geometry",
    "newton_euler_check",
    "newton_euler_differences",
    "read_analysis",
    "read_result",
    "stick_figure",
]

#: The user's segments, per side (left, right, neither).
_USER_COLORS = {"l": "tab:blue", "r": "tab:red", "": "0.15"}
#: The robot's legs: darker shades of the side colours.
_ROBOT_COLORS = ("#17365d", "#7b1e1e")
_RAIL_COLOR = "0.55"
_SEAT_FORCE_COLOR = "tab:green"
_ANKLE_FORCE_COLOR = "tab:orange"
_COM_STYLE = {"color": "k", "lw": 1.3, "ls": "-."}
#: The animation formats :func:`animate` writes.
ANIMATION_FORMATS = ("gif", "mp4")
#: Extra angle (rad) the drawn rail arc extends beyond the bearings' travel.
_RAIL_MARGIN = math.radians(6.0)


def _u(theta: np.ndarray) -> np.ndarray:
    """``u(θ) = (sin θ, −cos θ)`` (docs/model.md §0), stacked on the last axis."""
    theta = np.asarray(theta, dtype=float)
    return np.stack((np.sin(theta), -np.cos(theta)), axis=-1)


# -- geometry -----------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class DeviceGeometry:
    """Where every point of the device is at each window sample (ground, m).

    Per-leg arrays have shape ``(n, 2, 2)``: sample, leg ``(left, right)``, ``(x, y)``.
    Samples the design cannot reach are NaN in ``k``, ``e``, ``b1``, ``b2``.

    Parameters
    ----------
    o : numpy.ndarray
        ``(n, 2)`` the rail-arc centre O (pelvis-fixed).
    k : numpy.ndarray
        The robot knee K, ``O + L u(θ₁)``.
    e : numpy.ndarray
        The chain's end, ``K + r u(θ₁ + θ₂)`` (the robot ankle E as the links place it).
    b1, b2 : numpy.ndarray
        The bearings on the rail arc, ``O + R u(θ₁ − θopt)`` and
        ``O + R u(θ₁ − θopt − θR)``.
    e_foot : numpy.ndarray
        E as the foot carries it (the attachment point on the shoe, from the core's
        point kinematics); equals ``e`` wherever the design reaches.
    pelvis_angle : numpy.ndarray
        ``(n,)`` the pelvis' angle (rad), which turns the pelvis-fixed rail arc.
    rail_range : tuple of float
        The bearings' angular travel over the window in the pelvis frame (rad, from the
        downward vertical), widened by a small margin: the rail arc to draw.
    design_radius : float
        The rail-arc radius R (m).
    """

    o: np.ndarray
    k: np.ndarray
    e: np.ndarray
    b1: np.ndarray
    b2: np.ndarray
    e_foot: np.ndarray
    pelvis_angle: np.ndarray
    rail_range: tuple[float, float]
    design_radius: float

    def __post_init__(self) -> None:
        read_only_fields(self)

    def rail_arc(self, i: int, points: int = 40) -> np.ndarray:
        """The rail arc at window position ``i`` as a polyline.

        Parameters
        ----------
        i : int
            The window position.
        points : int, default 40
            How many points the polyline has.

        Returns
        -------
        numpy.ndarray
            ``(points, 2)`` ground coordinates (m).

        Raises
        ------
        IndexError
            ``i`` is outside the window.
        """
        lo, hi = self.rail_range
        angles = np.linspace(lo, hi, points) + self.pelvis_angle[i]
        return self.o[i] + self.design_radius * _u(angles)


def _augmented(
    model: HumanModel | AugmentedModel,
    gait: Gait | None,
    attachment: Attachment | None,
    device: Device | None,
) -> AugmentedModel:
    if isinstance(model, AugmentedModel):
        if gait is not None and gait is not model.gait:
            raise ConfigError(
                "give either an AugmentedModel (which holds its gait) or a HumanModel and a "
                "Gait, not an AugmentedModel and another gait"
            )
        return model
    if not isinstance(model, HumanModel) and not is_exact(model):
        raise ConfigError(
            "model: expected a HumanModel, an ExactModel or an AugmentedModel, got "
            f"{type(model).__name__}"
        )
    if gait is None:
        raise ConfigError("gait: the walk the analysis was computed on is needed to draw it")
    return AugmentedModel(model, gait, device=device, attachment=attachment)


def _check_on_gait(analysis: Analysis, gait: Gait) -> None:
    if not isinstance(analysis, Analysis):
        raise ConfigError(f"expected an Analysis, got {type(analysis).__name__}")
    idx = np.asarray(analysis.window)
    if idx.size and (idx.max() >= gait.n_samples or idx.min() < 0):
        raise ConfigError(
            f"the analysis' window reaches sample {int(idx.max())}, but the gait has "
            f"{gait.n_samples} samples: it was computed on another gait"
        )
    if not np.allclose(gait.time[idx], analysis.time, rtol=0.0, atol=1e-9):
        raise ConfigError(
            "the analysis' sample times differ from the gait's: it was computed on another gait"
        )


def device_geometry(
    analysis: Analysis,
    model: HumanModel | AugmentedModel,
    gait: Gait | None = None,
    *,
    attachment: Attachment | None = None,
    device: Device | None = None,
) -> DeviceGeometry:
    """The device's points at every window sample, from the analysis' θ₁, θ₂ and design.

    Parameters
    ----------
    analysis : Analysis
        The design's analysis (its ``theta1``, ``theta2`` and ``design``).
    model : HumanModel or AugmentedModel
        The user (an AugmentedModel also gives the gait, attachments and device).
    gait : Gait, optional
        The walk the analysis was computed on (with a HumanModel).
    attachment : Attachment, optional
        Where O and E sit, if not the defaults (with a HumanModel; as given to
        :func:`robowalk.analyze`).
    device : Device, optional
        The device settings (θR), if not the defaults (with a HumanModel).

    Returns
    -------
    DeviceGeometry
        O, K, E, B₁, B₂ and the foot's E per window sample.

    Raises
    ------
    ConfigError
        The analysis was not computed on this gait, or the inputs are of the wrong type.
    """
    aug = _augmented(model, gait, attachment, device)
    _check_on_gait(analysis, aug.gait)
    design = analysis.design
    idx = np.asarray(analysis.window)
    o, e_foot = aug.attachment_points(idx, design)
    theta1 = np.asarray(analysis.theta1, dtype=float)
    theta12 = theta1 + np.asarray(analysis.theta2, dtype=float)
    k = o[:, None, :] + design.L * _u(theta1)
    e = k + design.r * _u(theta12)
    theta_r = math.radians(aug.device.theta_r_deg)
    phi1 = theta1 - design.theta_opt
    phi2 = phi1 - theta_r
    b1 = o[:, None, :] + design.R * _u(phi1)
    b2 = o[:, None, :] + design.R * _u(phi2)
    pelvis_angle = aug.pelvis_angle(idx)
    local = np.concatenate([phi1, phi2], axis=1) - pelvis_angle[:, None]
    finite = local[np.isfinite(local)]
    if finite.size:
        rail = (float(finite.min()) - _RAIL_MARGIN, float(finite.max()) + _RAIL_MARGIN)
    else:  # the design reaches no sample: draw the arc where the bearings would start
        rail = (-design.theta_opt - theta_r - _RAIL_MARGIN, -design.theta_opt + _RAIL_MARGIN)
    return DeviceGeometry(
        o=o,
        k=k,
        e=e,
        b1=b1,
        b2=b2,
        e_foot=e_foot,
        pelvis_angle=pelvis_angle,
        rail_range=rail,
        design_radius=design.R,
    )


@dataclass(frozen=True)
class _Segment:
    """A rigid polyline fixed in one body (points in the body frame)."""

    body: str
    side: str
    local: np.ndarray
    closed: bool


def _side(name: str) -> str:
    for s in ("l", "r"):
        if name.endswith("_" + s):
            return s
    return ""


def _skeleton(model: HumanModel | ExactModel) -> list[_Segment]:
    """The user's segments: each body from its joint to its children's joints; a body
    carrying other OpenSim frames (the foot: calcn, toes) as the polygon through them;
    a terminal body (the torso) from its joint through its COM to twice the COM. A 3D
    user's segments are 3D polylines (projected onto x-y when drawn)."""
    if is_exact(model):
        return _skeleton_3d(cast("ExactModel", model))
    spec = cast(HumanModel, model).spec
    out = []
    for b, body in enumerate(spec.bodies):
        children = [(j.x, j.y) for j in spec.joints if j.parent == b]
        frames = [(f.x, f.y) for f in spec.frames if f.body == b and (f.x, f.y) != (0.0, 0.0)]
        if frames:
            pts, closed = [(0.0, 0.0), *frames], True
        elif children:
            pts, closed = [p for c in children for p in ((0.0, 0.0), c)], False
        elif body.com != (0.0, 0.0):
            pts, closed = [(0.0, 0.0), (2.0 * body.com[0], 2.0 * body.com[1])], False
        else:
            continue
        out.append(_Segment(body.name, _side(body.name), np.array(pts, dtype=float), closed))
    return out


def _skeleton_3d(model: ExactModel) -> list[_Segment]:
    """:func:`_skeleton` of a 3D model: each body from its origin to each child body's
    origin (the joint centre, placed where the default pose puts it: a CustomJoint's
    translations move it with the coordinates, the knee's by a few millimetres), a
    terminal body through twice its COM."""
    spec = model.spec
    poses = model.body_poses(np.zeros(model.dof))
    out = []
    for b, body in enumerate(spec.bodies):
        inverse = np.linalg.inv(poses[body.name])
        children = [
            (inverse @ poses[spec.bodies[j.child].name][:, 3])[:3]
            for j in spec.joints
            if j.parent == b
        ]
        if children:
            pts = [p for c in children for p in (np.zeros(3), c)]
        elif any(body.com):
            pts = [np.zeros(3), 2.0 * np.asarray(body.com, dtype=float)]
        else:
            continue
        out.append(_Segment(body.name, _side(body.name), np.array(pts, dtype=float), False))
    return out


def _segment_points(seg: _Segment, pose: np.ndarray) -> np.ndarray:
    """A segment's points in ground at one pose: ``(x, y, angle)``, or a 3D body's
    ``(4, 4)`` pose (the points projected onto x-y)."""
    if pose.shape == (4, 4):
        pts3 = seg.local @ pose[:3, :3].T + pose[:3, 3]
        return pts3[:, :2]
    c, s = math.cos(pose[2]), math.sin(pose[2])
    rot = np.array([[c, -s], [s, c]])
    pts = pose[:2] + seg.local @ rot.T
    if seg.closed:
        pts = np.vstack([pts, pts[:1]])
    return pts


# -- drawing one pose ---------------------------------------------------------------


class _Pose:
    """The artists of one pose (user, device, forces), updatable to any window sample."""

    def __init__(
        self,
        ax: Any,
        skeleton: list[_Segment],
        poses: dict[str, np.ndarray],
        geom: DeviceGeometry,
        analysis: Analysis,
        force_scale: float,
        alpha: float = 1.0,
        forces: bool = True,
    ):
        self.skeleton = skeleton
        self.poses = poses
        self.geom = geom
        self.analysis = analysis
        self.scale = force_scale
        self.user = []
        for seg in skeleton:
            (line,) = ax.plot(
                [], [], color=_USER_COLORS[seg.side], lw=2.4, alpha=alpha, solid_capstyle="round"
            )
            self.user.append(line)
        self.head = ax.plot([], [], "o", ms=9, mfc="white", mec="0.15", mew=1.5, alpha=alpha)[0]
        self.joints = ax.plot([], [], "o", ms=3.2, color="0.15", alpha=alpha, zorder=4)[0]
        self.rail = ax.plot([], [], color=_RAIL_COLOR, lw=3.0, alpha=0.8 * alpha, zorder=2)[0]
        self.rods = []
        self.lower = []
        self.rollers = []
        self.motor = []
        self.ankle = []
        for leg in (0, 1):
            c = _ROBOT_COLORS[leg]
            self.rods.append(ax.plot([], [], color=c, lw=1.3, alpha=alpha, zorder=5)[0])
            self.lower.append(ax.plot([], [], color=c, lw=2.0, alpha=alpha, zorder=5)[0])
            self.rollers.append(
                ax.plot([], [], "o", ms=4.5, mfc="white", mec=c, mew=1.2, alpha=alpha, zorder=6)[0]
            )
            self.motor.append(
                ax.plot([], [], "s", ms=6.5, mfc=c, mec="k", mew=0.7, alpha=alpha, zorder=7)[0]
            )
            self.ankle.append(
                ax.plot([], [], "D", ms=4.5, mfc="white", mec=c, mew=1.2, alpha=alpha, zorder=7)[0]
            )
        self.o = ax.plot([], [], "o", ms=6, mfc="k", mec="white", mew=1.0, alpha=alpha, zorder=8)[0]
        self.forces = None
        if forces:
            self.forces = ax.quiver(
                np.zeros(3),
                np.zeros(3),
                np.zeros(3),
                np.zeros(3),
                color=[_SEAT_FORCE_COLOR, _ANKLE_FORCE_COLOR, _ANKLE_FORCE_COLOR],
                angles="xy",
                scale_units="xy",
                scale=1.0 / force_scale,
                width=0.006,
                headwidth=3.5,
                headlength=4.5,
                alpha=alpha,
                zorder=9,
            )

    def update(self, i: int) -> None:
        """Moves every artist to window position ``i``."""
        joints = []
        for seg, line in zip(self.skeleton, self.user, strict=True):
            pts = _segment_points(seg, self.poses[seg.body][i])
            line.set_data(pts[:, 0], pts[:, 1])
            joints.append(pts[0])
            if seg.side == "" and not seg.closed and len(seg.local) == 2:
                self.head.set_data([pts[-1, 0]], [pts[-1, 1]])
        joints = np.array(joints)
        self.joints.set_data(joints[:, 0], joints[:, 1])
        g = self.geom
        arc = g.rail_arc(i)
        self.rail.set_data(arc[:, 0], arc[:, 1])
        for leg in (0, 1):
            k, b1, b2, e = g.k[i, leg], g.b1[i, leg], g.b2[i, leg], g.e[i, leg]
            self.rods[leg].set_data([b1[0], k[0], b2[0]], [b1[1], k[1], b2[1]])
            self.lower[leg].set_data([k[0], e[0]], [k[1], e[1]])
            self.rollers[leg].set_data([b1[0], b2[0]], [b1[1], b2[1]])
            self.motor[leg].set_data([k[0]], [k[1]])
            self.ankle[leg].set_data([g.e_foot[i, leg, 0]], [g.e_foot[i, leg, 1]])
        self.o.set_data([g.o[i, 0]], [g.o[i, 1]])
        if self.forces is not None:
            a = self.analysis
            points = np.vstack([g.o[i], g.e_foot[i]])
            vectors = np.vstack([a.seat_force[i], a.ankle_force[i]])
            vectors = np.where(np.isfinite(vectors), vectors, 0.0)
            self.forces.set_offsets(points)
            self.forces.set_UVC(vectors[:, 0], vectors[:, 1])

    def extent(self, positions: Sequence[int] | None = None) -> np.ndarray:
        """``(m, 2)`` every point the pose occupies at ``positions`` (default: the whole
        window), arrow tips included (for axis limits)."""
        sel = slice(None) if positions is None else list(positions)
        g = self.geom
        pts = [g.o[sel], g.k[sel].reshape(-1, 2), g.e_foot[sel].reshape(-1, 2)]
        pts += [g.b1[sel].reshape(-1, 2), g.b2[sel].reshape(-1, 2)]
        for seg in self.skeleton:
            for pose in self.poses[seg.body][sel]:
                pts.append(_segment_points(seg, pose))
        if self.forces is not None:
            a = self.analysis
            pts.append(g.o[sel] + self.scale * a.seat_force[sel])
            pts.append((g.e_foot[sel] + self.scale * a.ankle_force[sel]).reshape(-1, 2))
        out = np.vstack(pts)
        return out[np.all(np.isfinite(out), axis=1)]


def _nice(value: float) -> float:
    """A round number (1, 2 or 5 × 10ᵏ) near ``value``."""
    if not (math.isfinite(value) and value > 0):
        return 100.0
    k = math.floor(math.log10(value))
    for m in (1.0, 2.0, 5.0, 10.0):
        if m * 10**k >= value * 0.75:
            return m * 10**k
    return 10.0 ** (k + 1)


def _force_scale(analyses: Sequence[Analysis], length: float = 0.3) -> tuple[float, float]:
    """``(m per N, scale-bar force N)``: the largest force on the user drawn ``length`` m."""
    peak = 0.0
    for a in analyses:
        f = np.concatenate(
            [
                np.linalg.norm(a.seat_force, axis=-1).ravel(),
                np.linalg.norm(a.ankle_force, axis=-1).ravel(),
            ]
        )
        f = f[np.isfinite(f)]
        if f.size:
            peak = max(peak, float(f.max()))
    if peak <= 0:
        return length / 100.0, 100.0
    bar = _nice(peak / 2.0)
    return length / peak, bar


def _legend_handles(com: bool, forces: bool) -> list[Any]:
    h = [
        Line2D([], [], color=_USER_COLORS["l"], lw=2.4, label="user, left leg"),
        Line2D([], [], color=_USER_COLORS["r"], lw=2.4, label="user, right leg"),
        Line2D([], [], color=_USER_COLORS[""], lw=2.4, label="user, pelvis and trunk"),
        Line2D([], [], color=_ROBOT_COLORS[0], lw=2.0, label="robot, left leg"),
        Line2D([], [], color=_ROBOT_COLORS[1], lw=2.0, label="robot, right leg"),
        Line2D([], [], color=_RAIL_COLOR, lw=3.0, label="guide-rail arc (radius R about O)"),
        Line2D(
            [], [], marker="o", ls="none", mfc="white", mec="0.3", ms=4.5, label="rollers B₁, B₂"
        ),
        Line2D([], [], marker="s", ls="none", mfc="0.4", mec="k", ms=6.5, label="knee motor at K"),
        Line2D(
            [],
            [],
            marker="o",
            ls="none",
            mfc="k",
            mec="white",
            ms=6,
            label="O, rail-arc centre (seat)",
        ),
        Line2D([], [], marker="D", ls="none", mfc="white", mec="0.3", ms=4.5, label="E (shoe)"),
    ]
    if com:
        h.append(Line2D([], [], **_COM_STYLE, label="user's COM over the window"))
    if forces:
        h.append(
            Line2D([], [], color=_SEAT_FORCE_COLOR, lw=2.0, label="seat force on the user at O")
        )
        h.append(
            Line2D([], [], color=_ANKLE_FORCE_COLOR, lw=2.0, label="robot force on the foot at E")
        )
    return h


def _as_mapping(analyses: Analysis | Mapping[str, Analysis]) -> dict[str, Analysis]:
    if isinstance(analyses, Analysis):
        return {"": analyses}
    if not isinstance(analyses, Mapping) or not analyses:
        raise ConfigError(
            "expected an Analysis or a non-empty mapping of design name → Analysis, got "
            f"{type(analyses).__name__}"
        )
    for name, a in analyses.items():
        if not isinstance(a, Analysis):
            raise ConfigError(f"analyses[{name!r}]: expected an Analysis, got {type(a).__name__}")
    return dict(analyses)


def _positions(samples: int | Sequence[int] | None, n: int) -> list[int]:
    if samples is None:
        return sorted(set(np.linspace(0, n - 1, min(n, 5)).round().astype(int).tolist()))
    values = [samples] if isinstance(samples, (int, np.integer)) else list(samples)
    if not values:
        raise ConfigError("samples: give at least one window position")
    out = []
    for s in values:
        if isinstance(s, (bool, np.bool_)) or not isinstance(s, (int, np.integer)):
            raise ConfigError(f"samples: {s!r} is not a window position (an integer)")
        if not -n <= s < n:
            raise ConfigError(f"samples: position {s} is outside the window's {n} samples")
        out.append(int(s) % n)
    return out


def _limits(ax: Any, points: np.ndarray, pad: float = 0.06) -> None:
    lo = points.min(axis=0) - pad
    hi = points.max(axis=0) + pad
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])


def _floor(ax: Any, y: float) -> None:
    ax.axhline(y, color="0.45", lw=0.8)


def stick_figure(
    analyses: Analysis | Mapping[str, Analysis],
    model: HumanModel | AugmentedModel,
    gait: Gait | None = None,
    *,
    samples: int | Sequence[int] | None = None,
    attachment: Attachment | None = None,
    device: Device | None = None,
    forces: bool = True,
    com: bool = True,
    force_scale: float | None = None,
    title: str | None = None,
) -> Figure:
    """Paper Figure 12a: the user and the device at chosen samples of the window.

    Each panel (one per design) overlays the chosen poses, earlier ones fainter: the
    user's segments (left blue, right red, pelvis and trunk black), both robot legs —
    the upper link's two rods from the knee motor K to the rollers B₁, B₂ on the
    seat's guide-rail arc about O, the lower link K→E — the user's COM over the window
    (dash-dot) and the forces on the user at O (the total seat force) and at E (each
    robot leg's force on the foot), with a scale bar in N. Samples the design cannot
    reach show the user only.

    Parameters
    ----------
    analyses : Analysis or mapping of str to Analysis
        One design's analysis, or several (design name → analysis, one panel each, all
        on the same window).
    model : HumanModel or AugmentedModel
        The user the analyses were computed for (an AugmentedModel also gives the gait,
        attachments and device settings).
    gait : Gait, optional
        The walk (needed with a HumanModel).
    samples : int or sequence of int, optional
        Positions in the window (0 = its first sample; negative from the end) to draw;
        default five evenly spaced from the first to the last.
    attachment : Attachment, optional
        The attachment points the analyses used, if not the defaults (with a HumanModel).
    device : Device, optional
        The device settings the analyses used, if not the defaults (with a HumanModel).
    forces : bool, default True
        Draw the force arrows.
    com : bool, default True
        Draw the COM locus.
    force_scale : float, optional
        Arrow length per force (m/N); default: the largest force is drawn 0.3 m long.
    title : str, optional
        The figure's title.

    Returns
    -------
    matplotlib.figure.Figure
        The figure.

    Raises
    ------
    ConfigError
        Bad arguments, analyses on different windows, or an analysis that does not
        belong to the gait.
    """
    named = _as_mapping(analyses)
    if len(named) > 1:
        plots._common_axis(named, "sample")
    first = next(iter(named.values()))
    aug = _augmented(model, gait, attachment, device)
    positions = _positions(samples, int(np.asarray(first.window).size))
    scale, bar = _force_scale(list(named.values()))
    if force_scale is not None:
        if not (isinstance(force_scale, (int, float)) and math.isfinite(force_scale)):
            raise ConfigError(f"force_scale = {force_scale!r} must be a positive number (m/N)")
        if force_scale <= 0:
            raise ConfigError(f"force_scale = {force_scale!r} must be a positive number (m/N)")
        scale = float(force_scale)
        bar = _nice(0.15 / scale)
    skeleton = _skeleton(aug.model)
    idx = np.asarray(first.window)
    poses = _poses(aug, idx)
    com_xy = np.atleast_2d(aug.model.center_of_mass(aug.gait.q[idx]))[:, :2]
    n = len(named)
    fig = plots._figure(5.6, 5.8) if n == 1 else plots._figure(3.1 * n + 0.6, 6.0)
    axes = np.atleast_1d(fig.subplots(1, n, sharex=True, sharey=True, squeeze=False)[0])
    floor = _floor_height(aug.model, aug.gait.q[idx])
    extents = []
    for ax, (name, a) in zip(axes, named.items(), strict=True):
        plots._style(ax)
        geom = device_geometry(a, aug)
        alphas = np.linspace(0.35, 1.0, len(positions)) if len(positions) > 1 else [1.0]
        for pos, alpha in zip(positions, alphas, strict=True):
            pose = _Pose(ax, skeleton, poses, geom, a, scale, float(alpha), forces)
            pose.update(pos)
            extents.append(pose.extent(positions))
        if com:
            breaks = np.flatnonzero(np.diff(idx) != 1) + 1
            locus = np.insert(com_xy, breaks, np.nan, axis=0)
            ax.plot(locus[:, 0], locus[:, 1], **_COM_STYLE, zorder=10)
        _floor(ax, floor)
        ax.set_aspect("equal", adjustable="box")
        ax.set_xlabel("x, forward (m)", fontsize=8.5)
        label = name or "design"
        ax.set_title(f"{label}\n{a.design}" if name else str(a.design), fontsize=8)
        reach = [p for p in positions if not a.reachable[p]]
        if reach:
            ax.annotate(
                f"robot cannot reach at window sample{'s' if len(reach) > 1 else ''} "
                + ", ".join(map(str, reach)),
                xy=(0.02, 0.02),
                xycoords="axes fraction",
                fontsize=7,
                color="tab:red",
            )
    axes[0].set_ylabel("y, up (m)", fontsize=8.5)
    everything = np.vstack([com_xy, *(e for e in extents if e.size)])
    _limits(axes[0], everything)
    if forces:
        _scale_bar(axes[-1], scale, bar)
    fig.legend(
        handles=_legend_handles(com, forces),
        loc="outside right center" if n == 1 else "outside lower center",
        ncol=1 if n == 1 else 4,
        fontsize=7,
        frameon=False,
    )
    t = first.time
    shown = ", ".join(f"{t[p]:.2f}" for p in positions)
    fig.suptitle(
        title
        or f"User and RoboWalk at window samples {', '.join(map(str, positions))} "
        f"(paper Fig. 12a)\nt = {shown} s; earlier poses fainter",
        fontsize=9,
    )
    return fig


def _poses(aug: AugmentedModel, idx: np.ndarray) -> dict[str, np.ndarray]:
    """Every body's pose at the window samples: ``(n, 3)`` planar, ``(n, 4, 4)`` 3D."""
    return {k: np.asarray(v) for k, v in aug.model.body_poses(aug.gait.q[idx]).items()}


def _floor_height(model: HumanModel | ExactModel, q: np.ndarray) -> float:
    """The lowest heel or toe point over the samples (m): where the floor line is drawn."""
    sides = model.sides
    if is_exact(model):
        origin = (0.0, 0.0, 0.0)
        return float(
            min(
                np.min(model.point_kinematics(p, origin, q)[:, 0, 1])
                for p in (*sides.heels, *sides.toes)
            )
        )
    lows = [
        np.min(np.atleast_2d(model.point_kinematics(p, (0.0, 0.0), q))[:, 1])
        for p in (*sides.heels, *sides.toes)
    ]
    return float(min(lows))


def _scale_bar(ax: Any, scale: float, bar: float) -> None:
    """A horizontal arrow of ``bar`` N in the axes' upper left corner."""
    x0, x1 = ax.get_xlim()
    y0, y1 = ax.get_ylim()
    x = x0 + 0.05 * (x1 - x0)
    y = y1 - 0.05 * (y1 - y0)
    ax.annotate(
        "",
        xy=(x + bar * scale, y),
        xytext=(x, y),
        arrowprops={"arrowstyle": "-|>", "color": "0.2", "lw": 1.4},
    )
    ax.text(
        x + 0.5 * bar * scale,
        y - 0.015 * (y1 - y0),
        f"{bar:g} N",
        ha="center",
        va="top",
        fontsize=7.5,
        color="0.2",
    )


# -- paper Figure 12b ---------------------------------------------------------------


def newton_euler_check(model: HumanModel, gait: Gait, *, loads: bool = True) -> Figure:
    """Paper Figure 12b: ``|τ_NE − τ_RNEA|`` per coordinate over a trial (log scale).

    At every sample of the gait the non-recursive Newton–Euler solution
    (:meth:`~robowalk.HumanModel.newton_euler`, docs/model.md §3.2) and RNEA
    (:meth:`~robowalk.HumanModel.inverse_dynamics`, §3.1) are computed from the same
    state; the figure shows their difference, which is round-off. Exact zeros cannot be
    drawn on a log scale and are counted in the title.

    Parameters
    ----------
    model : HumanModel
        The user.
    gait : Gait
        The trial (every sample is checked).
    loads : bool, default True
        Apply the gait's measured external loads (if it has any) in both solutions.

    Returns
    -------
    matplotlib.figure.Figure
        The figure; each line's data are the differences of one coordinate (N·m, or N
        for the pelvis translations) against time (s).

    Raises
    ------
    ConfigError
        The gait's coordinates are not the model's.
    """
    if not isinstance(model, HumanModel) or not isinstance(gait, Gait):
        raise ConfigError("newton_euler_check(model, gait): a HumanModel and a Gait")
    if tuple(gait.coordinate_names) != tuple(model.coordinate_names):
        raise ConfigError("the gait's coordinates do not match the model's")
    err = newton_euler_differences(model, gait, loads=loads)
    names = model.coordinate_names
    fig = plots._figure(7.0, 4.2)
    ax = fig.add_subplot()
    plots._style(ax)
    ax.set_yscale("log", nonpositive="mask")
    cmap = plt.get_cmap("tab10")
    stems = list(dict.fromkeys(n[:-2] if _side(n) else n for n in names))
    for j, name in enumerate(names):
        side = _side(name)
        color = cmap(stems.index(name[:-2] if side else name) % 10)
        ls = "--" if side == "r" else "-"
        ax.plot(gait.time, err[:, j], color=color, lw=1.1, ls=ls, label=name)
    peak = float(np.max(err)) if err.size else 0.0
    zeros = int(np.sum(err == 0.0))
    ax.set_xlabel("time (s)", fontsize=8.5)
    ax.set_ylabel(r"$|\tau_{NE} - \tau_{RNEA}|$ (N·m; N for translations)", fontsize=8.5)
    ax.legend(fontsize=7, frameon=False, ncol=1, loc="center left", bbox_to_anchor=(1.0, 0.5))
    what = "with the measured loads" if loads and gait.loads else "without external loads"
    note = f"; {zeros} exact zeros not drawn" if zeros else ""
    fig.suptitle(
        f"Newton–Euler against RNEA on every sample of the trial, {what} (paper Fig. 12b)\n"
        f"{model.name}: largest difference {peak:.2e}{note}",
        fontsize=9,
    )
    return fig


def newton_euler_differences(model: HumanModel, gait: Gait, *, loads: bool = True) -> np.ndarray:
    """``|τ_NE − τ_RNEA|`` at every sample of a gait, per coordinate.

    Parameters
    ----------
    model : HumanModel
        The user.
    gait : Gait
        The trial.
    loads : bool, default True
        Apply the gait's measured external loads (if any) in both solutions.

    Returns
    -------
    numpy.ndarray
        ``(n, dof)`` absolute differences (N·m, or N for translations).

    Raises
    ------
    ConfigError
        The gait's states do not fit the model.
    """
    wrenches = gait.load_wrenches(model) if loads else None
    rnea = model.inverse_dynamics(gait.q, gait.qd, gait.qdd, wrenches)
    ne = np.empty_like(rnea)
    for i in range(gait.n_samples):
        w = None if wrenches is None else wrenches[i]
        ne[i], _ = model.newton_euler(gait.q[i], gait.qd[i], gait.qdd[i], w)
    return np.abs(ne - rnea)


# -- animation ----------------------------------------------------------------------


def _animation_format(path: Path, fmt: str | None) -> str:
    if fmt is None:
        suffix = path.suffix.lower().lstrip(".")
        fmt = suffix if suffix in ANIMATION_FORMATS else "gif"
    if fmt not in ANIMATION_FORMATS:
        raise ConfigError(f"format {fmt!r}: expected one of {', '.join(ANIMATION_FORMATS)}")
    return fmt


def _writer(fmt: str, fps: float) -> tuple[Any, dict[str, Any]]:
    """The matplotlib movie writer for ``fmt`` and the rc settings it needs."""
    from matplotlib import animation

    if fmt == "gif":
        return animation.PillowWriter(fps=fps), {}
    try:
        import imageio_ffmpeg
    except ImportError:
        imageio_ffmpeg = None
    if imageio_ffmpeg is not None:
        rc = {"animation.ffmpeg_path": imageio_ffmpeg.get_ffmpeg_exe()}
    elif animation.writers.is_available("ffmpeg"):
        rc = {}
    else:
        raise ConfigError(
            "MP4 needs an ffmpeg encoder: install robowalk's 'video' extra "
            "(pip install 'robowalk[video]', which brings imageio-ffmpeg and its bundled "
            "ffmpeg), or write a GIF (format='gif', --format gif)"
        )
    writer = animation.FFMpegWriter(
        fps=fps, codec="libx264", extra_args=["-pix_fmt", "yuv420p", "-preset", "medium"]
    )
    return writer, rc


def _fps(fps: float) -> float:
    ok = isinstance(fps, (int, float, np.integer, np.floating)) and not isinstance(fps, bool)
    if not ok or not (math.isfinite(fps) and 0.5 <= fps <= 120.0):
        raise ConfigError(f"fps = {fps!r} must be a number of frames per second in [0.5, 120]")
    return float(fps)


def animate(
    analysis: Analysis,
    path: str | os.PathLike[str],
    model: HumanModel | AugmentedModel,
    gait: Gait | None = None,
    *,
    format: str | None = None,
    fps: float = 20.0,
    dpi: int = 100,
    attachment: Attachment | None = None,
    device: Device | None = None,
) -> Path:
    """The whole window as an animation of the user and the device.

    The user and the device at each sample, beside the motor-torque and knee-torque
    traces with a moving time cursor.

    One frame per window sample. GIF is written with Pillow (always available); MP4
    (H.264) with the ffmpeg that the ``video`` extra (imageio-ffmpeg) bundles, or an
    ffmpeg matplotlib finds. The file is rendered in a temporary folder, then written
    to ``path`` atomically (a previous file there stays intact on any error).

    Parameters
    ----------
    analysis : Analysis
        The design's analysis.
    path : str or os.PathLike
        The file to write.
    model : HumanModel or AugmentedModel
        The user (an AugmentedModel also gives the gait, attachments and device).
    gait : Gait, optional
        The walk (needed with a HumanModel).
    format : {"gif", "mp4"}, optional
        Default: from the suffix of ``path``, else GIF.
    fps : float, default 20
        Frames per second (the bundled walk is sampled at 60 Hz: 20 fps is a third of
        real time).
    dpi : int, default 100
        Resolution of the frames (the figure is 9 × 5 in).
    attachment : Attachment, optional
        The attachment points the analysis used, if not the defaults (with a HumanModel).
    device : Device, optional
        The device settings the analysis used, if not the defaults (with a HumanModel).

    Returns
    -------
    pathlib.Path
        The file written.

    Raises
    ------
    ConfigError
        A bad format or fps, MP4 without an encoder, or an analysis of another gait.
    OutputPathError
        ``path`` cannot be written (a folder, an empty path...).
    """
    target = check_output_file(path)
    fmt = _animation_format(target, format)
    fps = _fps(fps)
    if isinstance(dpi, bool) or not isinstance(dpi, (int, np.integer)) or not 20 <= dpi <= 600:
        raise ConfigError(f"dpi = {dpi!r} must be an integer in [20, 600]")
    writer, rc = _writer(fmt, fps)
    aug = _augmented(model, gait, attachment, device)
    fig, update = _animation_figure(analysis, aug)
    from matplotlib import animation

    try:
        movie = animation.FuncAnimation(
            fig, update, frames=int(np.asarray(analysis.window).size), blit=False, repeat=False
        )
        with tempfile.TemporaryDirectory(prefix="robowalk-animation-") as tmp:
            out = Path(tmp) / f"animation.{fmt}"
            with plt.rc_context(rc):
                movie.save(out, writer=writer, dpi=dpi)
            atomic_write_bytes(target, out.read_bytes())
    finally:
        plt.close(fig)
    return target


def _animation_figure(analysis: Analysis, aug: AugmentedModel) -> tuple[Figure, Any]:
    """The animation's figure and its ``update(frame)``."""
    geom = device_geometry(analysis, aug)
    idx = np.asarray(analysis.window)
    n = idx.size
    skeleton = _skeleton(aug.model)
    q = aug.gait.q[idx]
    poses = _poses(aug, idx)
    com_xy = np.atleast_2d(aug.model.center_of_mass(q))[:, :2]
    scale, bar = _force_scale([analysis])
    fig = plots._figure(9.0, 5.0)
    grid = fig.add_gridspec(2, 2, width_ratios=(1.0, 1.35))
    ax = fig.add_subplot(grid[:, 0])
    ax_tm = fig.add_subplot(grid[0, 1])
    ax_tau = fig.add_subplot(grid[1, 1], sharex=ax_tm)
    for a in (ax, ax_tm, ax_tau):
        plots._style(a)
    pose = _Pose(ax, skeleton, poses, geom, analysis, scale)
    breaks = np.flatnonzero(np.diff(idx) != 1) + 1
    locus = np.insert(com_xy, breaks, np.nan, axis=0)
    ax.plot(locus[:, 0], locus[:, 1], **_COM_STYLE, zorder=10)
    (com_dot,) = ax.plot([], [], "o", ms=4, color="k", zorder=11)
    _floor(ax, _floor_height(aug.model, q))
    _limits(ax, np.vstack([pose.extent(), com_xy]))
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel("x, forward (m)", fontsize=8.5)
    ax.set_ylabel("y, up (m)", fontsize=8.5)
    _scale_bar(ax, scale, bar)
    axis = plots._analysis_axis(analysis, "time")
    patches = axis.decorate(ax_tm)
    axis.decorate(ax_tau)
    for leg in (0, 1):
        color = plots._LEG_COLORS[leg]
        side = plots._LEG_NAMES[leg]
        ax_tm.plot(*axis.gapped(analysis.motor_torque[:, leg]), color=color, lw=1.4, label=side)
        ax_tau.plot(
            *axis.gapped(analysis.knee_torque[:, leg]), color=color, lw=1.4, label=f"{side}, with"
        )
        ax_tau.plot(
            *axis.gapped(analysis.knee_torque_without[:, leg]),
            color=color,
            lw=1.1,
            ls="-.",
            label=f"{side}, without",
        )
    for a in (ax_tm, ax_tau):
        a.axhline(0.0, color="0.6", lw=0.6)
    ax_tm.set_ylabel("motor torque $T_m$ (N·m)", fontsize=8.5)
    ax_tau.set_ylabel("user's knee torque (N·m)", fontsize=8.5)
    ax_tau.set_xlabel("time (s)", fontsize=8.5)
    ax_tm.legend(fontsize=7, frameon=False, loc="best", ncol=2)
    ax_tau.legend(
        handles=ax_tau.get_legend_handles_labels()[0] + patches,
        fontsize=7,
        frameon=False,
        loc="best",
        ncol=2,
    )
    cursors = [a.axvline(analysis.time[0], color="k", lw=1.0, alpha=0.8) for a in (ax_tm, ax_tau)]
    title = fig.suptitle("", fontsize=9)

    def update(i: int) -> list[Any]:
        pose.update(i)
        com_dot.set_data([com_xy[i, 0]], [com_xy[i, 1]])
        for c in cursors:
            c.set_xdata([analysis.time[i], analysis.time[i]])
        phase = plots._PHASE_WORDS.get(str(analysis.phase[i]), str(analysis.phase[i]))
        reach = "" if analysis.reachable[i] else "; the robot cannot reach"
        title.set_text(
            f"RoboWalk {analysis.design}\n"
            f"t = {analysis.time[i]:.3f} s, sample {int(idx[i])} ({i + 1}/{n} of the window), "
            f"{phase}{reach}"
        )
        return []

    update(0)
    # lay the figure out once: the frames only move artists (and the layout solver
    # would otherwise run on every frame)
    fig.canvas.draw()
    fig.set_layout_engine("none")
    return fig, update


# -- reading a results folder back --------------------------------------------------


class ResultsFileError(RobowalkError, ValueError):
    """A results folder's file that cannot be read back (missing, malformed)."""


@dataclass(frozen=True, eq=False)
class StoredAnalysis:
    """An analysis read back from a results folder's ``analysis.csv`` and ``summary.json``.

    The series the figures of :mod:`robowalk.plots` draw.

    Parameters
    ----------
    design : Design
        The design analysed.
    window, time, phase : numpy.ndarray
        ``(n,)`` gait sample indices, times (s) and phase labels.
    motor_torque, motor_speed_rpm, theta1, theta2 : numpy.ndarray
        ``(n, 2)`` per leg (N·m, rpm, rad, rad).
    knee_torque, knee_torque_without, knee_force, knee_force_without : numpy.ndarray
        ``(n, 2)`` the user's knee torques (N·m) and bone-on-bone forces (N).
    horizontal_force : numpy.ndarray
        ``(n,)`` Fx (N).
    seat_force : numpy.ndarray
        ``(n, 2)`` (N).
    ankle_force : numpy.ndarray
        ``(n, 2, 2)`` (N).
    feasible, reachable : numpy.ndarray
        ``(n,)`` booleans (reachable: the "with robot" series are finite).
    summary : dict
        ``summary.json``.
    """

    design: Design
    window: np.ndarray
    time: np.ndarray
    phase: np.ndarray
    motor_torque: np.ndarray
    motor_speed_rpm: np.ndarray
    theta1: np.ndarray
    theta2: np.ndarray
    knee_torque: np.ndarray
    knee_torque_without: np.ndarray
    knee_force: np.ndarray
    knee_force_without: np.ndarray
    horizontal_force: np.ndarray
    seat_force: np.ndarray
    ankle_force: np.ndarray
    feasible: np.ndarray
    reachable: np.ndarray
    summary: dict[str, Any]

    def __post_init__(self) -> None:
        read_only_fields(self)

    @property
    def rms_horizontal_force(self) -> float:
        """RMS of Fx over the window (N), as :attr:`~robowalk.Analysis.rms_horizontal_force`."""
        fx = self.horizontal_force[np.isfinite(self.horizontal_force)]
        return float(np.sqrt(np.mean(fx**2))) if fx.size else math.nan


@dataclass(frozen=True, eq=False)
class StoredPerSample:
    """Strategy 1's outputs read back from ``optima.csv`` and ``result.json``.

    Parameters
    ----------
    optima : numpy.ndarray
        ``(n, d)`` the optimum at each window sample (θopt in degrees).
    optima_cost, optima_violation : numpy.ndarray
        ``(n,)`` J₁ and violation of each optimum.
    mean : Design
        The mean of the optima.
    mean_violation : float
        Its violation.
    representative : int
        The window position of the representative optimum.
    """

    optima: np.ndarray
    optima_cost: np.ndarray
    optima_violation: np.ndarray
    mean: Design
    mean_violation: float
    representative: int

    def __post_init__(self) -> None:
        read_only_fields(self)


@dataclass(frozen=True, eq=False)
class StoredResult:
    """An optimization read back from ``result.json``, ``history.csv`` (and ``optima.csv``).

    What :func:`robowalk.plots.convergence` draws.

    Parameters
    ----------
    strategy : str
        ``"hmil"``, ``"whole-gait"`` or ``"per-sample"``.
    x : Design
        The best design.
    violation : float
        Its violation.
    nfev : int
        Cost evaluations.
    wall_time : float
        The optimizer's time (s).
    history : dict of str to numpy.ndarray
        Per iteration: ``x`` ``(k, d)``, ``cost``, ``violation`` and the other columns.
    variables : tuple of str
        The design variables (columns of ``history["x"]``).
    bounds : dict
        The search box recorded in ``result.json`` (θopt in degrees).
    analysis : StoredAnalysis
        The best design's analysis.
    per_sample : StoredPerSample or None
        Strategy 1's outputs.
    """

    strategy: str
    x: Design
    violation: float
    nfev: int
    wall_time: float
    history: dict[str, np.ndarray]
    variables: tuple[str, ...]
    bounds: dict[str, tuple[float, float]]
    analysis: StoredAnalysis
    per_sample: StoredPerSample | None = None

    def __post_init__(self) -> None:
        read_only_fields(self)


#: The design variables a results file may hold, in the design vector's order.
_DESIGN_VARIABLES = ("L", "r", "R", "theta_opt_deg", "o_dx", "o_dy", "e_dx")


def _read_json(path: Path) -> dict[str, Any]:
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise ResultsFileError(f"{path}: missing (the results folder is incomplete)") from None
    except (OSError, UnicodeDecodeError, ValueError) as e:
        raise ResultsFileError(f"{path}: not readable JSON ({e})") from None
    if not isinstance(data, dict):
        raise ResultsFileError(f"{path}: expected a JSON object")
    return data


def _read_csv(path: Path) -> tuple[list[str], list[list[str]]]:
    try:
        with path.open(newline="", encoding="utf-8") as f:
            rows = list(csv.reader(f))
    except FileNotFoundError:
        raise ResultsFileError(f"{path}: missing (the results folder is incomplete)") from None
    except (OSError, UnicodeDecodeError, csv.Error) as e:
        raise ResultsFileError(f"{path}: not readable CSV ({e})") from None
    if not rows:
        raise ResultsFileError(f"{path}: empty")
    header, body = rows[0], [r for r in rows[1:] if r]
    for i, row in enumerate(body, start=2):
        if len(row) != len(header):
            raise ResultsFileError(f"{path}, line {i}: {len(row)} values for {len(header)} columns")
    if not body:
        raise ResultsFileError(f"{path}: no rows")
    return header, body


class _Table:
    """A CSV file's columns by name."""

    def __init__(self, path: Path):
        self.path = path
        self.header, self.rows = _read_csv(path)

    def text(self, name: str) -> np.ndarray:
        if name not in self.header:
            raise ResultsFileError(f"{self.path}: no column {name!r}")
        j = self.header.index(name)
        return np.array([r[j] for r in self.rows])

    def number(self, *names: str) -> np.ndarray:
        cols = []
        for name in names:
            try:
                cols.append(self.text(name).astype(float))
            except ValueError:
                raise ResultsFileError(f"{self.path}: column {name!r} holds text") from None
        return cols[0] if len(cols) == 1 else np.column_stack(cols)

    def legs(self, stem: str) -> np.ndarray:
        return self.number(f"{stem}_l", f"{stem}_r")


def _number(value: Any) -> float:
    """A JSON number (``null`` is how robowalk writes NaN)."""
    return math.nan if value is None else float(value)


def _design(data: Mapping[str, Any], where: Path) -> Design:
    try:
        return Design(**{k: data[k] for k in _DESIGN_VARIABLES if k in data})
    except (TypeError, RobowalkError) as e:
        raise ResultsFileError(f"{where}: no valid design ({e})") from None


def read_analysis(folder: str | os.PathLike[str]) -> StoredAnalysis:
    """Reads the analysis a results folder holds (``analysis.csv``, ``summary.json``).

    Parameters
    ----------
    folder : str or os.PathLike
        A folder written by :meth:`~robowalk.Analysis.save`, ``robowalk analyze``, ``optimize`` or a
        design's subfolder of ``compare``.

    Returns
    -------
    StoredAnalysis
        The per-sample series the figures draw; nothing is recomputed.

    Raises
    ------
    ResultsFileError
        A file is missing or malformed.
    """
    folder = Path(folder)
    summary = _read_json(folder / "summary.json")
    t = _Table(folder / "analysis.csv")
    try:
        window = t.text("sample").astype(np.int64)
    except ValueError:
        raise ResultsFileError(f"{t.path}: column 'sample' holds non-integers") from None
    motor = t.legs("motor_torque")
    ankle = np.stack(
        [t.number(f"ankle_force_{s}_x", f"ankle_force_{s}_y") for s in ("l", "r")], axis=1
    )
    return StoredAnalysis(
        design=_design(summary, folder / "summary.json"),
        window=window,
        time=t.number("time"),
        phase=t.text("phase").astype("<U6"),
        motor_torque=motor,
        motor_speed_rpm=t.legs("motor_speed_rpm"),
        theta1=t.legs("theta1"),
        theta2=t.legs("theta2"),
        knee_torque=t.legs("knee_torque"),
        knee_torque_without=t.legs("knee_torque_without"),
        knee_force=t.legs("knee_force"),
        knee_force_without=t.legs("knee_force_without"),
        horizontal_force=t.number("horizontal_force"),
        seat_force=t.number("seat_force_x", "seat_force_y"),
        ankle_force=ankle,
        feasible=t.number("feasible") > 0.5,
        reachable=np.all(np.isfinite(motor), axis=1),
        summary=summary,
    )


def read_result(folder: str | os.PathLike[str]) -> StoredResult:
    """Reads an optimization's results folder back.

    ``result.json``, ``history.csv``, ``optima.csv`` for strategy 1, and the best
    design's analysis.

    Parameters
    ----------
    folder : str or os.PathLike
        A folder written by :meth:`~robowalk.OptimizeResult.save`, ``robowalk optimize`` or a
        strategy's subfolder of ``compare``.

    Returns
    -------
    StoredResult
        What :func:`robowalk.plots.convergence` draws; nothing is recomputed.

    Raises
    ------
    ResultsFileError
        A file is missing or malformed.
    """
    folder = Path(folder)
    data = _read_json(folder / "result.json")
    hist = _Table(folder / "history.csv")
    variables = tuple(v for v in _DESIGN_VARIABLES if v in hist.header)
    if not variables:
        raise ResultsFileError(f"{hist.path}: no design-variable columns")
    history: dict[str, np.ndarray] = {"x": np.atleast_2d(hist.number(*variables))}
    if len(variables) == 1:
        history["x"] = history["x"].reshape(-1, 1)
    for name in hist.header:
        if name not in (*variables, "iteration", "window_position"):
            history[name] = hist.number(name)
    for name in ("cost", "violation"):
        if name not in history:
            raise ResultsFileError(f"{hist.path}: no column {name!r}")
    analysis = read_analysis(folder)
    per_sample = None
    ps = data.get("per_sample")
    if isinstance(ps, dict):
        opt = _Table(folder / "optima.csv")
        try:
            rep = int(ps["representative"]["window_position"])
            mean_violation = _number(ps["mean_violation"])
        except (KeyError, TypeError, ValueError):
            raise ResultsFileError(f"{folder / 'result.json'}: incomplete 'per_sample'") from None
        per_sample = StoredPerSample(
            optima=np.atleast_2d(opt.number(*variables)).reshape(-1, len(variables)),
            optima_cost=opt.number("J1"),
            optima_violation=opt.number("violation"),
            mean=_design(ps.get("mean") or {}, folder / "result.json"),
            mean_violation=mean_violation,
            representative=rep,
        )
    settings = data.get("settings") if isinstance(data.get("settings"), dict) else {}
    bounds = {
        k: (float(v[0]), float(v[1]))
        for k, v in (settings.get("bounds") or {}).items()
        if isinstance(v, (list, tuple)) and len(v) == 2
    }
    try:
        return StoredResult(
            strategy=str(data["strategy"]),
            x=_design(data["design"], folder / "result.json"),
            violation=_number(data["violation"]),
            nfev=int(data["nfev"]),
            wall_time=_number(data["wall_time_s"]),
            history=history,
            variables=variables,
            bounds=bounds,
            analysis=analysis,
            per_sample=per_sample,
        )
    except (KeyError, TypeError, ValueError) as e:
        raise ResultsFileError(f"{folder / 'result.json'}: missing or bad entry {e}") from None
