"""What one design does to one person's walk (docs/model.md §6–8; paper Figures 13, 15, 17, 19, 20).

>>> a = robowalk.analyze(model, gait, robowalk.Design.intuitive())     # doctest: +SKIP
>>> a.peak_motor_torque, a.rms_horizontal_force                         # doctest: +SKIP

Every per-leg array has columns ``(left, right)``; SI units, radians; forces on the
user in ground axes. Samples the robot cannot reach are NaN in the "with robot" arrays
(``feasible`` tells which).
"""

from __future__ import annotations

import json
import math
import os
import warnings
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike

from robowalk._arrays import read_only_fields
from robowalk.augmented import CONTACTS, AugmentedModel, cost_spec
from robowalk.design import Attachment, Design, Device
from robowalk.errors import real_array, real_number
from robowalk.gait import Gait
from robowalk.io.atomic import atomic_write_text, results_directory
from robowalk.io.storage import write_storage
from robowalk.model import HumanModel

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.figure import Figure

__all__ = ["BASELINES", "UNITS", "Analysis", "analyze"]

#: Below this peak |Tm| (N·m) the motor counts as idle in the window (double support).
MOTOR_IDLE_TORQUE = 1e-9

#: How the user's joint moments without the robot (the baseline) are computed.
BASELINES = CONTACTS

#: What each baseline means, as written into ``analysis.sto``'s header.
BASELINE_NOTES = {
    "dynamics": (
        "joint moments: the stance contact is solved from the dynamics (the paper's way), "
        "so the pelvis residuals land in the stance foot; *_moment_without_robot differs "
        "from robowalk id --joints ideal / OpenSim's InverseDynamicsTool, which apply the "
        "measured GRF"
    ),
    "measured": (
        "joint moments: the baseline applies the measured GRF, as OpenSim's "
        "InverseDynamicsTool and JointReaction do (*_moment_without_robot equals robowalk "
        "id --joints ideal, the same planar model); the device's loads are added through the "
        "same per-sample linear map"
    ),
}

#: Units of every per-sample array of an :class:`Analysis`.
UNITS: dict[str, str] = {
    "time": "s",
    "motor_torque": "N·m",
    "motor_speed": "rad/s",
    "motor_speed_rpm": "rpm",
    "theta1": "rad",
    "theta2": "rad",
    "horizontal_force": "N",
    "seat_force": "N",
    "ankle_force": "N",
    "rail_forces": "N",
    "knee_torque": "N·m",
    "knee_torque_without": "N·m",
    "knee_force": "N",
    "knee_force_without": "N",
    "knee_force_vector": "N",
    "knee_force_vector_without": "N",
    "joint_torques": "N·m",
    "joint_torques_without": "N·m",
    "contact_wrench": "N, N, N·m",
    "contact_wrench_without": "N, N, N·m",
    "center_of_pressure": "m",
    "center_of_pressure_without": "m",
}


@dataclass(frozen=True, eq=False)
class Analysis:
    """Per-sample series of a design over a window, and summary metrics.

    ``n`` = window samples; ``[..., 0]`` left, ``[..., 1]`` right. The bone-on-bone
    force magnitudes ``knee_force``, ``knee_force_without`` ``(n, 2)`` (N) and
    ``motor_speed_rpm`` ``(n, 2)`` are derived properties. Its arrays are read-only
    (``.copy()`` gives a writable one).

    Parameters
    ----------
    design : Design
        The design analysed.
    p : float
        Fraction of body weight the seat carries in single support.
    window : numpy.ndarray
        ``(n,)`` the gait's sample indices.
    time : numpy.ndarray
        ``(n,)`` sample times (s).
    phase : numpy.ndarray
        ``(n,)`` phase labels.
    motor_torque : numpy.ndarray
        ``(n, 2)`` Tm (N·m, lower link/motor on upper link).
    motor_speed : numpy.ndarray
        ``(n, 2)`` θ̇₂ (rad/s).
    theta1, theta2 : numpy.ndarray
        ``(n, 2)`` link angles (rad; θ₁ from the downward vertical).
    horizontal_force : numpy.ndarray
        ``(n,)`` the disturbing force Fx (N, + forward) on the user.
    seat_force : numpy.ndarray
        ``(n, 2)`` total seat force on the user (x, y; N) at O.
    ankle_force : numpy.ndarray
        ``(n, 2, 2)`` force on each foot at E (x, y; N).
    rail_forces : numpy.ndarray
        ``(n, 2, 2)`` F₁, F₂ per leg (N).
    knee_torque, knee_torque_without : numpy.ndarray
        ``(n, 2)`` the user's knee torques (N·m).
    knee_force_vector, knee_force_vector_without : numpy.ndarray
        ``(n, 2, 2)`` bone-on-bone knee forces (x, y; N).
    joint_torques, joint_torques_without : numpy.ndarray
        ``(n, 7)``, columns ``joint_torque_names`` (N·m).
    joint_torque_names : tuple of str
        The actuated coordinates, columns of ``joint_torques``.
    contact_wrench, contact_wrench_without : numpy.ndarray
        ``(n, 2, 3)`` ground on each foot (fx, fy N; mz N·m about the ankle centre);
        zero off the ground.
    center_of_pressure, center_of_pressure_without : numpy.ndarray
        ``(n, 2)`` x of each foot's centre of pressure on the floor line ``y = y_floor``
        (m; NaN when the foot is unloaded).
    reachable : numpy.ndarray
        ``(n,)`` booleans: the robot reaches the user's feet (elsewhere the "with robot"
        arrays are NaN).
    feasible : numpy.ndarray
        ``(n,)``: the robot reaches, ``|θ₂| ≥ 15°``, stance ``|Tm| ≥ 8 N·m`` (per sample).
    evaluation : dict of str to float, optional
        Cost, violation and sums of squares over the window.
    baseline : {"dynamics", "measured"}, default "dynamics"
        How the joint moments without the robot were computed (see
        :data:`~robowalk.analysis.BASELINES`).
    links : tuple of float, optional
        ``(LL₁, LL₂)`` (m) of the design with the analysis's device (its θR).
    """

    design: Design
    p: float
    window: np.ndarray
    time: np.ndarray
    phase: np.ndarray
    motor_torque: np.ndarray
    motor_speed: np.ndarray
    theta1: np.ndarray
    theta2: np.ndarray
    horizontal_force: np.ndarray
    seat_force: np.ndarray
    ankle_force: np.ndarray
    rail_forces: np.ndarray
    knee_torque: np.ndarray
    knee_torque_without: np.ndarray
    knee_force_vector: np.ndarray
    knee_force_vector_without: np.ndarray
    joint_torques: np.ndarray
    joint_torques_without: np.ndarray
    joint_torque_names: tuple[str, ...]
    contact_wrench: np.ndarray
    contact_wrench_without: np.ndarray
    center_of_pressure: np.ndarray
    center_of_pressure_without: np.ndarray
    reachable: np.ndarray
    feasible: np.ndarray
    evaluation: dict[str, float] = field(default_factory=dict)
    baseline: str = "dynamics"
    links: tuple[float, float] = (math.nan, math.nan)

    def __post_init__(self) -> None:
        read_only_fields(self)

    # -- derived series -------------------------------------------------------------

    @property
    def motor_speed_rpm(self) -> np.ndarray:
        """``(n, 2)`` the motor speed θ̇₂ in revolutions per minute (rpm)."""
        return self.motor_speed * (60.0 / (2.0 * math.pi))

    @property
    def knee_force(self) -> np.ndarray:
        """``(n, 2)`` bone-on-bone knee force magnitudes with the robot (N)."""
        return np.linalg.norm(self.knee_force_vector, axis=2)

    @property
    def knee_force_without(self) -> np.ndarray:
        """``(n, 2)`` bone-on-bone knee force magnitudes without the robot (N)."""
        return np.linalg.norm(self.knee_force_vector_without, axis=2)

    @property
    def stance(self) -> np.ndarray:
        """``(n,)`` stance leg per sample: 0 left, 1 right, -1 none (DSP/FLIGHT)."""
        return np.select([self.phase == "SSP_L", self.phase == "SSP_R"], [0, 1], -1)

    @property
    def stance_motor_torque(self) -> np.ndarray:
        """``(n,)`` the stance leg's Tm (NaN outside single support)."""
        out = np.full(self.time.shape, np.nan)
        s = self.stance
        for leg in (0, 1):
            out[s == leg] = self.motor_torque[s == leg, leg]
        return out

    # -- summary metrics ------------------------------------------------------------

    @property
    def peak_motor_torque(self) -> float:
        """``max |Tm|`` over both legs and the window (N·m)."""
        return float(np.nanmax(np.abs(self.motor_torque))) if self.reachable.any() else math.nan

    @property
    def motor_runs(self) -> bool:
        """Whether the motor does any work in the window (it is idle in double support)."""
        return bool(self.reachable.any()) and self.peak_motor_torque > MOTOR_IDLE_TORQUE

    @property
    def speed_at_peak_torque_rpm(self) -> float:
        """``|θ̇₂|`` (rpm) of the leg and sample where ``|Tm|`` peaks.

        NaN when the motor never runs in the window (no torque, so no peak to speak of).
        """
        if not self.motor_runs:
            return math.nan
        k, leg = np.unravel_index(np.nanargmax(np.abs(self.motor_torque)), self.motor_torque.shape)
        return float(abs(self.motor_speed_rpm[k, leg]))

    @property
    def rms_motor_torque(self) -> float:
        """RMS of the stance leg's Tm over the window's single-support samples (N·m)."""
        return _rms(self.stance_motor_torque)

    @property
    def rms_horizontal_force(self) -> float:
        """RMS of Fx over the window (N)."""
        return _rms(self.horizontal_force)

    @property
    def compared_samples(self) -> int:
        """How many window samples the with/without pairs of the summary are taken over.

        The samples the robot reaches (elsewhere there is no "with robot" value).
        """
        return int(self.reachable.sum())

    def _paired(self, without: np.ndarray) -> np.ndarray:
        """A "without robot" series restricted to the samples where "with" exists, so
        that every with/without pair compares the same samples."""
        out = np.array(without, dtype=float, copy=True)
        out[~self.reachable] = np.nan
        return out

    @property
    def mean_knee_torque(self) -> np.ndarray:
        """``(2,)`` mean ``|τ_knee|`` with the robot (N·m), left and right.

        Over the samples the robot reaches.
        """
        return _nanmean(np.abs(self.knee_torque), axis=0)

    @property
    def mean_knee_torque_without(self) -> np.ndarray:
        """``(2,)`` mean ``|τ_knee|`` without the robot (N·m), left and right.

        Over the same samples as :attr:`mean_knee_torque` (those the robot reaches).
        """
        return _nanmean(np.abs(self._paired(self.knee_torque_without)), axis=0)

    @property
    def mean_knee_force(self) -> np.ndarray:
        """``(2,)`` mean bone-on-bone knee force with the robot (N), left and right.

        Over the samples the robot reaches.
        """
        return _nanmean(self.knee_force, axis=0)

    @property
    def mean_knee_force_without(self) -> np.ndarray:
        """``(2,)`` mean knee force without the robot (N), left and right.

        Over the same samples as :attr:`mean_knee_force`.
        """
        return _nanmean(self._paired(self.knee_force_without), axis=0)

    def summary(self) -> dict[str, Any]:
        """The headline numbers (SI; the motor speed in rpm).

        Every with/without pair (``mean_knee_*`` and ``mean_knee_*_without``) is taken
        over the same ``compared_samples`` window samples (those the robot reaches);
        ``speed_at_peak_torque_rpm`` is NaN when the motor never runs in the window.

        Returns
        -------
        dict of str to Any
            The design (its variables, LL₁, LL₂), the baseline, the sample counts, the
            motor's peak torque (N·m), speed at peak (rpm) and RMS torque (N·m), the RMS
            Fx (N), the mean knee torques (N·m) and forces (N) with and without the
            robot per leg, and the cost and violation.
        """
        return {
            "design": str(self.design),
            **self.design.to_dict(),
            "LL1": self.links[0],
            "LL2": self.links[1],
            "baseline": self.baseline,
            "samples": int(self.time.size),
            "reachable_samples": int(self.reachable.sum()),
            "feasible_samples": int(self.feasible.sum()),
            "compared_samples": self.compared_samples,
            "peak_motor_torque": self.peak_motor_torque,
            "speed_at_peak_torque_rpm": self.speed_at_peak_torque_rpm,
            "rms_motor_torque": self.rms_motor_torque,
            "rms_horizontal_force": self.rms_horizontal_force,
            "mean_knee_torque_left": float(self.mean_knee_torque[0]),
            "mean_knee_torque_right": float(self.mean_knee_torque[1]),
            "mean_knee_torque_left_without": float(self.mean_knee_torque_without[0]),
            "mean_knee_torque_right_without": float(self.mean_knee_torque_without[1]),
            "mean_knee_force_left": float(self.mean_knee_force[0]),
            "mean_knee_force_right": float(self.mean_knee_force[1]),
            "mean_knee_force_left_without": float(self.mean_knee_force_without[0]),
            "mean_knee_force_right_without": float(self.mean_knee_force_without[1]),
            "cost": self.evaluation.get("cost", math.nan),
            "violation": self.evaluation.get("violation", math.nan),
        }

    # -- export ---------------------------------------------------------------------

    def columns(self) -> dict[str, np.ndarray]:
        """Every per-sample series as named 1-D columns.

        Returns
        -------
        dict of str to numpy.ndarray
            ``(n,)`` columns by name, with ``_l``/``_r``, ``_x``/``_y`` suffixes per leg
            and axis (units: :data:`~robowalk.analysis.UNITS`; the joint moments as
            ``<coordinate>_moment_with_robot``/``_without_robot``, ``feasible`` as 0/1).
        """
        cols: dict[str, np.ndarray] = {"time": self.time}
        legs = ("l", "r")
        per_leg = {
            "motor_torque": self.motor_torque,
            "motor_speed_rpm": self.motor_speed_rpm,
            "theta1": self.theta1,
            "theta2": self.theta2,
            "knee_torque": self.knee_torque,
            "knee_torque_without": self.knee_torque_without,
            "knee_force": self.knee_force,
            "knee_force_without": self.knee_force_without,
            "center_of_pressure": self.center_of_pressure,
            "center_of_pressure_without": self.center_of_pressure_without,
        }
        for name, a in per_leg.items():
            for i, s in enumerate(legs):
                cols[f"{name}_{s}"] = a[:, i]
        cols["horizontal_force"] = self.horizontal_force
        cols["seat_force_x"], cols["seat_force_y"] = self.seat_force[:, 0], self.seat_force[:, 1]
        for i, s in enumerate(legs):
            cols[f"ankle_force_{s}_x"] = self.ankle_force[:, i, 0]
            cols[f"ankle_force_{s}_y"] = self.ankle_force[:, i, 1]
            cols[f"rail_force1_{s}"] = self.rail_forces[:, i, 0]
            cols[f"rail_force2_{s}"] = self.rail_forces[:, i, 1]
        # Not OpenSim's ``<coordinate>_moment``: these joint moments come from the
        # augmented model's contact solution (see ``baseline``), so they carry names of
        # their own.
        for j, name in enumerate(self.joint_torque_names):
            cols[f"{name}_moment_with_robot"] = self.joint_torques[:, j]
            cols[f"{name}_moment_without_robot"] = self.joint_torques_without[:, j]
        cols["feasible"] = self.feasible.astype(float)
        return cols

    def to_dataframe(self) -> Any:
        """The per-sample columns as a pandas DataFrame indexed by sample (needs pandas).

        Returns
        -------
        pandas.DataFrame
            :meth:`columns` and ``phase``, indexed by gait sample.

        Raises
        ------
        ImportError
            pandas is not installed.
        """
        try:
            import pandas as pd
        except ImportError as e:  # pragma: no cover - depends on the environment
            raise ImportError("to_dataframe() needs pandas: pip install pandas") from e
        frame = pd.DataFrame(self.columns(), index=pd.Index(self.window, name="sample"))
        frame.insert(1, "phase", self.phase)
        return frame

    def save(self, directory: str | os.PathLike[str], *, force: bool = False) -> Path:
        """Writes the analysis into a results folder, atomically (all or nothing).

        The folder receives ``analysis.csv`` (every window sample; NaN where the robot
        cannot reach), ``analysis.sto`` (OpenSim-readable; only the samples with finite
        values, since OpenSim reads no NaN) and ``summary.json``. It may replace only a
        results folder robowalk wrote (see :mod:`robowalk.io.atomic`).

        Parameters
        ----------
        directory : str or os.PathLike
            The results folder.
        force : bool, default False
            Add the files to a folder that also holds files robowalk did not write,
            replacing only robowalk's own.

        Returns
        -------
        pathlib.Path
            The folder.

        Raises
        ------
        OutputPathError
            The folder is refused (a file, the current directory, a folder of the
            user's...).
        """
        with results_directory(directory, force=force) as tmp:
            self.write_files(tmp)
        return Path(directory)

    def write_files(self, folder: str | os.PathLike[str]) -> None:
        """Writes ``analysis.csv``, ``analysis.sto`` and ``summary.json`` into ``folder``.

        A building block for results folders assembled by the caller (the CLI's); use
        :meth:`save` to write a results folder of its own.

        Parameters
        ----------
        folder : str or os.PathLike
            An existing folder (typically the temporary folder of
            :func:`robowalk.io.atomic.results_directory`).
        """
        folder = Path(folder)
        cols = self.columns()
        names = [k for k in cols if k != "time"]
        values = np.column_stack([cols[k] for k in names])
        lines = [",".join(["sample", "phase", *cols])]
        for i, k in enumerate(self.window):
            row = [str(int(k)), str(self.phase[i])] + [repr(float(cols[c][i])) for c in cols]
            lines.append(",".join(row))
        atomic_write_text(folder / "analysis.csv", "\n".join(lines) + "\n")
        _write_sto(
            folder / "analysis.sto",
            self.time,
            names,
            values,
            self.reachable,
            [BASELINE_NOTES[self.baseline]],
        )
        atomic_write_text(
            folder / "summary.json", json.dumps(_jsonable(self.summary()), indent=2) + "\n"
        )

    def __repr__(self) -> str:
        return (
            f"Analysis({self.design}; {self.time.size} samples, peak |Tm| "
            f"{self.peak_motor_torque:.1f} N·m, RMS Fx {self.rms_horizontal_force:.1f} N)"
        )

    # -- figures (robowalk.figures) ---------------------------------------------------

    def stick_figure(
        self, model: HumanModel | AugmentedModel, gait: Gait | None = None, **options: Any
    ) -> Figure:
        """Paper Figure 12a for this design: :func:`robowalk.figures.stick_figure`.

        Parameters
        ----------
        model : HumanModel or AugmentedModel
            The user the analysis was computed for.
        gait : Gait, optional
            The walk (needed with a HumanModel).
        **options
            ``samples``, ``forces``, ``com``, ``force_scale``, ``title``, ``attachment``,
            ``device`` (see :func:`robowalk.figures.stick_figure`).

        Returns
        -------
        matplotlib.figure.Figure
            The figure.

        Raises
        ------
        ConfigError
            Bad options, or the analysis does not belong to the gait.
        """
        from robowalk import figures

        return figures.stick_figure(self, model, gait, **options)

    def animate(
        self,
        path: str | os.PathLike[str],
        model: HumanModel | AugmentedModel,
        gait: Gait | None = None,
        **options: Any,
    ) -> Path:
        """The window as a GIF or MP4 animation: :func:`robowalk.figures.animate`.

        Parameters
        ----------
        path : str or os.PathLike
            The file to write (atomically); ``.mp4`` for MP4, else GIF.
        model : HumanModel or AugmentedModel
            The user the analysis was computed for.
        gait : Gait, optional
            The walk (needed with a HumanModel).
        **options
            ``format``, ``fps``, ``dpi``, ``attachment``, ``device`` (see
            :func:`robowalk.figures.animate`).

        Returns
        -------
        pathlib.Path
            The file written.

        Raises
        ------
        ConfigError
            A bad format or fps, MP4 without an encoder, or an analysis of another gait.
        OutputPathError
            ``path`` cannot be written.
        """
        from robowalk import figures

        return figures.animate(self, path, model, gait, **options)


def _write_sto(
    path: Path,
    time: np.ndarray,
    names: list[str],
    values: np.ndarray,
    reachable: np.ndarray,
    notes: list[str],
) -> None:
    """OpenSim storage holds finite numbers only: the .sto keeps the samples where the
    robot reaches and the columns finite there (a swing foot's centre of pressure is NaN);
    a header comment lists what was left out. Nothing is written if nothing remains."""
    rows = reachable & np.any(np.isfinite(values), axis=1)
    keep = np.all(np.isfinite(values[rows]), axis=0) if rows.any() else np.zeros(len(names), bool)
    if not (rows.any() and keep.any()):
        return
    comments = list(notes)
    if not rows.all():
        comments.append(f"{int((~rows).sum())} of {rows.size} samples omitted (robot cannot reach)")
    dropped = [n for n, k in zip(names, keep, strict=True) if not k]
    if dropped:
        comments.append("columns with NaN omitted (see analysis.csv): " + " ".join(dropped))
    kept = [n for n, k in zip(names, keep, strict=True) if k]
    write_storage(
        path, time[rows], kept, values[rows][:, keep], name="robowalk analysis", comments=comments
    )


def _nanmean(a: np.ndarray, axis: int) -> np.ndarray:
    """``np.nanmean`` without its warning for an all-NaN column (the robot never reaches)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        return np.nanmean(a, axis=axis)


def _rms(a: np.ndarray) -> float:
    a = a[np.isfinite(a)]
    return float(np.sqrt(np.mean(a**2))) if a.size else math.nan


def _jsonable(d: Mapping[str, Any]) -> dict[str, Any]:
    return {k: (None if isinstance(v, float) and not math.isfinite(v) else v) for k, v in d.items()}


def analyze(
    model: HumanModel | AugmentedModel,
    gait: Gait | None = None,
    design: Design | None = None,
    p: float = 0.33,
    window: str | ArrayLike = "SSP_L",
    *,
    device: Device | None = None,
    attachment: Attachment | None = None,
    contact: str = "dynamics",
    objective: str = "hmil",
    weights: Mapping[str, float] | tuple[float, ...] | None = None,
    constraints: Mapping[str, Any] | None = None,
    slow: bool = False,
    require_reachable: bool = True,
    y_floor: float = 0.0,
) -> Analysis:
    """Simulates the user and the device together over a window.

    Parameters
    ----------
    model : HumanModel or AugmentedModel
        The user (or an :class:`~robowalk.augmented.AugmentedModel` to reuse).
    gait : Gait, optional
        The walk (default: the bundled walk; ignored when ``model`` is an
        AugmentedModel).
    design : Design or array_like, optional
        The device (default: :meth:`Design.intuitive`), or its design vector (m; θopt
        in rad).
    p : float, default 0.33
        Fraction of body weight the seat carries in single support.
    window : str or array_like, default "SSP_L"
        ``"SSP_L"`` (the paper's), ``"SSP_R"``, ``"SSP"``, ``"all"``, or indices.
    device : Device, optional
        The device settings (ignored when ``model`` is an AugmentedModel).
    attachment : Attachment, optional
        Where O and E sit (ignored when ``model`` is an AugmentedModel).
    contact : {"dynamics", "measured"}, default "dynamics"
        The baseline without the robot: ``"dynamics"`` (the paper's: the stance
        contact solved from the dynamics, so the pelvis residuals land in the stance
        foot) or ``"measured"`` (the measured GRF, as OpenSim's InverseDynamicsTool
        and ``robowalk id --joints ideal``; the device's loads are added through the same
        per-sample linear map). Ignored when ``model`` is an AugmentedModel.
    objective : {"hmil", "force_torque"}, default "hmil"
        How ``evaluation`` scores the design (see
        :func:`robowalk.augmented.cost_spec`).
    weights : mapping of str to float or tuple of float, optional
        The cost weights for ``evaluation``.
    constraints : mapping of str to bool or float, optional
        The constraint overrides for ``evaluation``.
    slow : bool, default False
        Compute the user's response by a full RNEA per sample (the slow path)
        instead of the precomputed linear map; both agree to round-off.
    require_reachable : bool, default True
        Raise when the robot reaches the user's feet at none of the window's samples;
        ``False`` returns the all-NaN analysis instead.
    y_floor : float, default 0
        Height of the floor line for the centres of pressure (m; the bundled
        GRF's points lie at −0.0075 m).

    Returns
    -------
    Analysis
        The per-sample series and summary metrics. A design that reaches some samples
        is analyzed; the others are NaN and ``feasible`` is False there.

    Raises
    ------
    InfeasibleDesignError
        The robot reaches the user's feet at none of the window's samples (the message
        names the first sample, its time, the leg and the length bound), unless
        ``require_reachable=False``.
    ConfigError
        An invalid argument (design, θopt outside its range for the device, window,
        cost settings, ``y_floor``...).
    """
    aug = AugmentedModel.of(model, gait, p, device, attachment, contact)
    if design is None:
        design = Design.intuitive()
    elif not isinstance(design, Design):
        design = Design.from_vector(real_array(design, "design"))
    aug.device.check_theta_opt(design.theta_opt_deg, "design theta_opt_deg")
    idx = aug.window(window)
    spec = cost_spec(objective, weights, constraints)
    raw = aug._core.analyze(design.to_vector().tolist(), idx.tolist(), spec, bool(slow))
    if require_reachable and len(idx) and not np.any(raw["reachable"]):
        raise aug.unreachable_error(design, idx)
    return _from_core(aug, design, idx, raw, real_number(y_floor, "y_floor", unit="m"))


def _from_core(
    aug: AugmentedModel, design: Design, idx: np.ndarray, raw: dict[str, Any], y_floor: float
) -> Analysis:
    legs = (raw["left"], raw["right"])
    stack = lambda key: np.column_stack([leg[key] for leg in legs])  # noqa: E731
    stack3 = lambda key: np.stack([leg[key] for leg in legs], axis=1)  # noqa: E731
    actuated = [aug.model.coordinate_names[c] for c in raw["actuated"]]
    knees = [actuated.index(k) for k in aug.model.sides.knees]
    with_t, with_c, with_k = (raw["with_robot"][k] for k in ("torques", "contact", "knee_force"))
    wo_t, wo_c, wo_k = (raw["without_robot"][k] for k in ("torques", "contact", "knee_force"))
    motor = stack("tm")
    theta2 = stack("theta2")
    phase = aug.gait.phase[idx]
    feasible = _feasible_samples(np.asarray(raw["reachable"]), motor, theta2, phase)
    ankles = aug.contact_origins(idx)
    return Analysis(
        design=design,
        p=aug.p,
        window=idx,
        time=aug.gait.time[idx],
        phase=phase,
        motor_torque=motor,
        motor_speed=stack("theta2_rate"),
        theta1=stack("theta1"),
        theta2=theta2,
        horizontal_force=raw["seat_force"][:, 0],
        seat_force=raw["seat_force"],
        ankle_force=-stack3("ankle_force"),
        rail_forces=np.stack([np.column_stack((leg["f1"], leg["f2"])) for leg in legs], axis=1),
        knee_torque=with_t[:, knees],
        knee_torque_without=wo_t[:, knees],
        knee_force_vector=with_k,
        knee_force_vector_without=wo_k,
        joint_torques=with_t,
        joint_torques_without=wo_t,
        joint_torque_names=tuple(actuated),
        contact_wrench=with_c,
        contact_wrench_without=wo_c,
        center_of_pressure=_center_of_pressure(with_c, ankles, y_floor),
        center_of_pressure_without=_center_of_pressure(wo_c, ankles, y_floor),
        reachable=np.asarray(raw["reachable"], dtype=bool),
        feasible=feasible,
        evaluation=dict(raw["evaluation"]),
        links=tuple(raw["links"]),
        baseline=aug.contact,
    )


def _center_of_pressure(wrench: np.ndarray, ankle: np.ndarray, y_floor: float) -> np.ndarray:
    """x of the point of the floor line about which each foot's contact wrench has no
    moment (docs/model.md §3.5): ``x = a_x + (m_z − (a_y − y_floor) f_x) / f_y``."""
    fx, fy, mz = wrench[..., 0], wrench[..., 1], wrench[..., 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        x = ankle[..., 0] + (mz - (ankle[..., 1] - y_floor) * fx) / fy
    return np.where(np.abs(fy) > 1e-6, x, np.nan)


def _feasible_samples(
    reachable: np.ndarray, motor: np.ndarray, theta2: np.ndarray, phase: np.ndarray
) -> np.ndarray:
    """Per sample: reachable, both |θ₂| ≥ 15°, and stance |Tm| ≥ 8 N·m (default limits)."""
    with np.errstate(invalid="ignore"):
        ok = reachable & np.all(np.abs(theta2) >= math.radians(15.0), axis=1)
        for leg, label in ((0, "SSP_L"), (1, "SSP_R")):
            stance = phase == label
            ok[stance] &= np.abs(motor[stance, leg]) >= 8.0
    return ok
