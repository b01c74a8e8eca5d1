"""A walk as the core needs it: q, q̇, q̈ at each sample, phases, measured loads (docs/model.md §4).

>>> gait = robowalk.Gait.default()               # subject01's walk, OpenSim's ID pipeline
>>> gait.q.shape, gait.phase[:3]                  # doctest: +SKIP
((151, 10), array(['DSP', 'DSP', 'DSP'], dtype='<U6'))

By default the coordinates go through OpenSim's own InverseDynamicsTool pipeline
(pad, 3rd-order Butterworth forward and backward at 6 Hz, natural quintic spline
derivatives, at the tool's own output times), so inverse dynamics here and in OpenSim
are comparable to round-off. ``method="scipy"`` uses ``filtfilt`` + cubic splines.
"""

from __future__ import annotations

import os
import sys
import warnings
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from robowalk import datasets
from robowalk._arrays import read_only
from robowalk.errors import (
    ConfigError,
    GaitDataError,
    LoadsFileError,
    MotionFileError,
    check_increasing,
    real_array,
    real_number,
)
from robowalk.io.loads import ExternalLoads, read_external_loads
from robowalk.io.storage import Storage, read_storage
from robowalk.model import HumanModel, PointLoad
from robowalk.smoothing import Smoothed, loads_at, smooth_opensim, smooth_scipy

if TYPE_CHECKING:
    from robowalk.exact_model import ExactModel

__all__ = ["PHASES", "Gait", "contact_from_kinematics", "phases_from_contact"]

#: Most samples a resampled gait may have.
_MAX_SAMPLES = 10_000_000

#: The phase labels, in the order of their codes (0..3) in the core.
PHASES = ("DSP", "SSP_L", "SSP_R", "FLIGHT")


def is_exact(model: object) -> bool:
    """Whether ``model`` is a :class:`~robowalk.ExactModel`, without importing the 3D
    model's modules (``import robowalk`` leaves them out until used: an ExactModel can
    exist only once its module is imported)."""
    module = sys.modules.get("robowalk.exact_model")
    return module is not None and isinstance(model, module.ExactModel)


@dataclass(frozen=True, eq=False)
class Gait:
    """A walk's samples: times, coordinates and their derivatives, phases, loads.

    Read one with :meth:`from_opensim` or :meth:`default`; the arrays are checked when
    it is made (shapes, finite values, increasing time, phase labels).

    Parameters
    ----------
    time : numpy.ndarray
        ``(n,)`` sample times (s), strictly increasing.
    q : numpy.ndarray
        ``(n, dof)`` coordinates in the model's coordinate order (rad, m).
    qd : numpy.ndarray
        ``(n, dof)`` their velocities (rad/s, m/s).
    qdd : numpy.ndarray
        ``(n, dof)`` their accelerations (rad/s², m/s²).
    phase : numpy.ndarray
        ``(n,)`` labels ``DSP``, ``SSP_L``, ``SSP_R``, ``FLIGHT`` (see :data:`PHASES`).
    coordinate_names : tuple of str
        The columns of ``q``.
    loads : tuple of PointLoad, optional
        Measured external loads at the samples (ground axes), if a GRF was given.
    source : dict of str to str, optional
        Where the data came from (paths and settings), for the record.

    Raises
    ------
    GaitDataError
        If the arrays disagree in shape, are not finite, the time does not increase or
        a phase label is unknown.

    Examples
    --------
    >>> import robowalk
    >>> gait = robowalk.Gait.default()
    >>> gait.q.shape
    (151, 10)
    >>> [b - a + 1 for a, b in gait.segments("SSP_L")]
    [28, 27]
    """

    time: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    phase: np.ndarray
    coordinate_names: tuple[str, ...]
    loads: tuple[PointLoad, ...] = ()
    source: dict[str, str] = field(default_factory=dict)

    def __post_init__(self) -> None:
        """Checks the arrays agree (shapes, finite values, increasing time, phase labels)."""
        names = tuple(self.coordinate_names)
        if not all(isinstance(c, str) for c in names):
            raise GaitDataError(f"Gait.coordinate_names must be strings, got {names!r}")
        time = real_array(self.time, "Gait.time", finite=False)
        if time.ndim != 1 or time.size == 0:
            raise GaitDataError(f"Gait.time must be a 1-D array of ≥ 1 samples, got {time.shape}")
        bad = np.flatnonzero(~np.isfinite(time))
        if bad.size:
            raise GaitDataError(f"Gait.time[{bad[0]}] = {time[bad[0]]} is not finite")
        check_increasing(time, "Gait.time")
        n, k = time.size, len(names)
        object.__setattr__(self, "time", read_only(np.array(time)))
        object.__setattr__(self, "coordinate_names", names)
        for attr in ("q", "qd", "qdd"):
            a = real_array(getattr(self, attr), f"Gait.{attr}", finite=False)
            if a.shape != (n, k):
                raise GaitDataError(
                    f"Gait.{attr} has shape {a.shape}; expected ({n}, {k}) (samples × coordinates)"
                )
            if not np.all(np.isfinite(a)):
                i, j = (int(v) for v in np.argwhere(~np.isfinite(a))[0])
                raise GaitDataError(
                    f"Gait.{attr}[{i}, {j}] = {a[i, j]} is not finite (sample {i}, "
                    f"t = {float(time[i])} s, coordinate {names[j]!r})"
                )
            object.__setattr__(self, attr, read_only(np.array(a)))
        phase = np.asarray(self.phase)
        if phase.shape != (n,):
            raise GaitDataError(f"Gait.phase has shape {phase.shape}; expected ({n},)")
        unknown = np.flatnonzero(~np.isin(phase, PHASES))
        if unknown.size:
            i = int(unknown[0])
            raise GaitDataError(
                f"Gait.phase[{i}] = {str(phase[i])!r}: expected one of {', '.join(PHASES)}"
            )
        object.__setattr__(self, "phase", read_only(phase.astype("<U6")))
        loads = tuple(self.loads)
        for i, load in enumerate(loads):
            if not isinstance(load, PointLoad):
                raise GaitDataError(f"Gait.loads[{i}]: expected a PointLoad, got {load!r}")
        object.__setattr__(self, "loads", loads)

    # -- construction ---------------------------------------------------------------

    @classmethod
    def from_opensim(
        cls,
        motion_path: str | os.PathLike[str],
        grf: str | os.PathLike[str] | None = None,
        model: HumanModel | ExactModel | None = None,
        lowpass_hz: float = 6.0,
        *,
        method: str = "opensim",
        resample_hz: float | None = None,
        phase_from: str = "auto",
        grf_threshold: float = 20.0,
        contact_tolerance: float = 0.02,
    ) -> Gait:
        """Reads an OpenSim motion (``.mot``/``.sto``) and, optionally, its ExternalLoads.

        Parameters
        ----------
        motion_path : str or os.PathLike
            The coordinates file (IK output). Its columns are matched to the model's
            coordinates by name; degrees are converted where ``inDegrees=yes``.
        grf : str or os.PathLike, optional
            The ExternalLoads ``.xml`` (its ``datafile`` holds the forces).
        model : HumanModel or ExactModel, optional
            The model whose coordinates to read (default: the bundled subject01). With an
            :class:`~robowalk.ExactModel` the loads keep their three components.
        lowpass_hz : float, optional
            Low-pass cut-off for the coordinates (Hz), default 6; ``<= 0``: no filter.
        method : {"opensim", "scipy"}, optional
            ``"opensim"`` (the InverseDynamicsTool's pipeline, the default) or
            ``"scipy"`` (zero-phase Butterworth + cubic spline).
        resample_hz : float, optional
            Evaluate at this uniform rate (Hz) instead of the source's times.
        phase_from : {"auto", "grf", "kinematics"}, optional
            ``"grf"``: a foot is in contact while its vertical force is above
            ``grf_threshold``; ``"kinematics"``: while its lowest heel/toe point is
            within ``contact_tolerance`` of the lowest point of either foot; ``"auto"``
            (the default): GRF when given.
        grf_threshold : float, optional
            Vertical force (N) above which a foot is loaded, default 20.
        contact_tolerance : float, optional
            Height (m) within which a foot touches, default 0.02.

        Returns
        -------
        Gait
            The samples, their phases and the measured loads at the sample times.

        Raises
        ------
        MotionFileError
            If the motion file (or the GRF's data file) is malformed, or the motion
            lacks a coordinate of the model.
        LoadsFileError
            If the ExternalLoads file or its data cannot be used (or do not overlap the
            motion's times).
        GaitDataError
            If a file's time is not strictly increasing (the message names the file),
            or there are too few samples to differentiate.
        ConfigError
            If a setting is out of range.
        """
        model = HumanModel.default() if model is None else model
        if not isinstance(model, HumanModel) and not is_exact(model):
            raise ConfigError(
                f"model: expected a HumanModel or ExactModel, got {type(model).__name__}"
            )
        if not isinstance(motion_path, (str, os.PathLike)):
            raise MotionFileError(
                None, f"motion_path: expected a file path (str or os.PathLike), got {motion_path!r}"
            )
        if grf is not None and not isinstance(grf, (str, os.PathLike)):
            raise LoadsFileError(
                None, f"grf: expected an ExternalLoads .xml path (or None), got {grf!r}"
            )
        lowpass_hz = real_number(lowpass_hz, "lowpass_hz", finite=False)
        grf_threshold = real_number(grf_threshold, "grf_threshold", finite=False)
        contact_tolerance = real_number(contact_tolerance, "contact_tolerance", finite=False)
        if resample_hz is not None:
            resample_hz = real_number(resample_hz, "resample_hz", finite=False)
        storage = read_storage(motion_path)
        check_increasing(storage.time, path=storage.path)
        values = _coordinates_from(storage, model)
        smoothed = _smooth(storage.time, values, lowpass_hz, method, resample_hz)
        external = None if grf is None else read_external_loads(grf)
        loads = () if external is None else _measured_loads(external, model, smoothed)
        phase = _phases(model, smoothed, loads, phase_from, grf_threshold, contact_tolerance)
        if loads and external is not None:
            t0 = max(float(ext.time[0]) for ext in external)
            t1 = min(float(ext.time[-1]) for ext in external)
            covered = (smoothed.time >= t0) & (smoothed.time <= t1)
            _check_weight(model, smoothed, loads, phase, covered, str(grf))
        _check_direction(model, smoothed.q, str(motion_path))
        source = {
            "motion": str(motion_path),
            "grf": "" if grf is None else str(grf),
            "model": model.name,
            "lowpass_hz": str(lowpass_hz),
            "method": method,
            "phase_from": phase_from,
        }
        return cls(
            time=smoothed.time,
            q=smoothed.q,
            qd=smoothed.qd,
            qdd=smoothed.qdd,
            phase=phase,
            coordinate_names=model.coordinate_names,
            loads=loads,
            source=source,
        )

    @classmethod
    def default(cls, model: HumanModel | None = None) -> Gait:
        """The bundled subject01 walk (two gait cycles at 60 Hz) with its measured GRF.

        Parameters
        ----------
        model : HumanModel or ExactModel, optional
            The model whose coordinates to read (default: the bundled subject01). With an
            :class:`~robowalk.ExactModel` the loads keep their three components.

        Returns
        -------
        Gait
            :data:`~robowalk.datasets.WALK_MOTION` with
            :data:`~robowalk.datasets.WALK_GRF`, through OpenSim's pipeline at 6 Hz.
        """
        return cls.from_opensim(datasets.WALK_MOTION, datasets.WALK_GRF, model=model)

    def scaled(
        self, length_ratio: float, mass_ratio: float, model: HumanModel | None = None
    ) -> Gait:
        """This walk for a subject ``λ`` times as tall and ``μ`` times as heavy.

        Under dynamic similarity (the same Froude number): joint angles kept, time ×
        ``√λ``, pelvis translations and centres of pressure × ``λ``, forces × ``μ``, free
        moments × ``μ λ`` (docs/population.md §2; :func:`robowalk.scaling.scaled_gait`).

        Parameters
        ----------
        length_ratio : float
            ``λ``, the new height over the walk's subject's.
        mass_ratio : float
            ``μ``, the new mass over the walk's subject's.
        model : HumanModel, optional
            A model with this gait's coordinates (it says which are translations);
            default: the bundled subject01.

        Returns
        -------
        Gait
            The scaled walk.

        Raises
        ------
        ConfigError
            If a ratio is not a positive finite number.
        """
        from robowalk import scaling

        model = HumanModel.default() if model is None else model
        return scaling.scaled_gait(self, length_ratio, mass_ratio, model)

    # -- queries --------------------------------------------------------------------

    @property
    def n_samples(self) -> int:
        """The number of samples ``n``."""
        return int(self.time.shape[0])

    @property
    def phase_codes(self) -> np.ndarray:
        """``(n,)`` uint8 phase codes (0 DSP, 1 SSP_L, 2 SSP_R, 3 FLIGHT)."""
        lookup = {p: i for i, p in enumerate(PHASES)}
        return np.array([lookup[p] for p in self.phase], dtype=np.uint8)

    def window(self, which: str | ArrayLike = "SSP_L") -> np.ndarray:
        """The sample indices of a window of the gait.

        Parameters
        ----------
        which : str or array_like, optional
            A phase label (default ``"SSP_L"``), ``"SSP"`` (both single supports),
            ``"all"`` (every sample but FLIGHT), explicit sample indices, or an
            ``(n,)`` boolean mask.

        Returns
        -------
        numpy.ndarray
            The sample indices (int64), in increasing order for a label or a mask.

        Raises
        ------
        ConfigError
            If the label is unknown, an index is outside the gait, or the window has
            no samples.
        """
        if isinstance(which, str):
            if which == "all":
                idx = np.flatnonzero(self.phase != "FLIGHT")
            elif which == "SSP":
                idx = np.flatnonzero(np.isin(self.phase, ("SSP_L", "SSP_R")))
            elif which in PHASES:
                idx = np.flatnonzero(self.phase == which)
            else:
                raise ConfigError(
                    f"window {which!r}: expected one of {', '.join(PHASES)}, 'SSP', 'all', "
                    "or sample indices"
                )
        else:
            try:
                explicit = np.asarray(which)
            except (TypeError, ValueError):
                explicit = np.asarray(None)
            if explicit.ndim == 1 and explicit.size == 0:
                raise ConfigError("window: the index list is empty (a window needs ≥ 1 sample)")
            idx = _explicit_window(explicit, self.n_samples)
        if idx.size == 0:
            what = repr(which) if isinstance(which, str) else "the boolean mask"
            raise ConfigError(f"window {what} has no samples in this gait")
        return idx.astype(np.int64)

    def segments(self, label: str) -> list[tuple[int, int]]:
        """The runs of consecutive samples in one phase.

        Parameters
        ----------
        label : str
            A phase label (see :data:`PHASES`).

        Returns
        -------
        list of tuple of (int, int)
            ``[(first, last), ...]`` sample indices of each run, both included.
        """
        mask = np.concatenate(([False], self.phase == label, [False]))
        edges = np.flatnonzero(np.diff(mask.astype(int)))
        return [(int(a), int(b) - 1) for a, b in zip(edges[::2], edges[1::2], strict=True)]

    def load_wrenches(self, model: HumanModel | ExactModel) -> np.ndarray | None:
        """The measured loads as the core's per-body spatial forces.

        Parameters
        ----------
        model : HumanModel or ExactModel
            The model the loads act on.

        Returns
        -------
        numpy.ndarray or None
            ``(n, n_core_bodies, 3)`` ground-frame spatial forces: moment about the
            ground origin (N·m), fx, fy (N) — ``(n, n_bodies, 6)`` (moment, force) for
            an :class:`~robowalk.ExactModel`; ``None`` without measured loads.
        """
        if not self.loads:
            return None
        return model._wrenches(self.loads, self.n_samples)

    def __repr__(self) -> str:
        counts = ", ".join(f"{p} {int(np.sum(self.phase == p))}" for p in PHASES)
        start = round(float(self.time[0]), 3) + 0.0  # no "-0.000"
        return (
            f"Gait({self.n_samples} samples, {start:.3f}–{self.time[-1]:.3f} s, "
            f"{counts}; loads: {len(self.loads)})"
        )


# -- reading ----------------------------------------------------------------------------


def _coordinates_from(storage: Storage, model: HumanModel | ExactModel) -> np.ndarray:
    """The model's coordinates from a storage, by name, in SI units (rad, m)."""
    missing = [c for c in model.coordinate_names if not storage.has(c)]
    if missing:
        raise MotionFileError(
            storage.path,
            f"missing coordinate column(s) {', '.join(missing)} needed by model "
            f"{model.name!r} (the file has {', '.join(storage.labels[1:])})",
        )
    values = storage.columns(model.coordinate_names)
    rotational = model.is_rotational()
    if storage.in_degrees:
        values[:, rotational] = np.deg2rad(values[:, rotational])
    _check_units(storage, values, rotational, model.coordinate_names)
    return values


def _check_units(
    storage: Storage, values: np.ndarray, rotational: np.ndarray, names: Sequence[str]
) -> None:
    """Warns when angles are implausible for their declared unit (a mislabelled file)."""
    if not rotational.any():
        return
    peak = np.abs(values[:, rotational]).max(axis=0)
    worst = int(np.argmax(peak))
    name = [n for n, r in zip(names, rotational, strict=True) if r][worst]
    if storage.in_degrees is True and 0.0 < peak[worst] < np.deg2rad(np.pi):
        # Every angle of the file is below π "degrees": a radians file marked inDegrees=yes.
        warnings.warn(
            f"{storage.path}: the file says inDegrees=yes but no angle exceeds "
            f"{np.rad2deg(peak[worst]):.2f}° ({name} peaks at that); angles this small suggest "
            "the file is in radians (set inDegrees=no in its header)",
            stacklevel=4,
        )
    if peak[worst] > np.pi:
        declared = "inDegrees=no" if storage.in_degrees is False else "no inDegrees header"
        if storage.in_degrees is not True:
            warnings.warn(
                f"{storage.path}: {name} reaches {peak[worst]:.1f} rad with {declared}; "
                "a human joint angle above π rad suggests the file is in degrees "
                "(set inDegrees=yes in its header)",
                stacklevel=4,
            )


def _smooth(
    time: np.ndarray, values: np.ndarray, lowpass_hz: float, method: str, resample_hz: float | None
) -> Smoothed:
    eval_time = None
    if resample_hz is not None:
        if not (np.isfinite(resample_hz) and resample_hz > 0):
            raise ConfigError(f"resample_hz = {resample_hz} must be a positive rate (Hz)")
        count = (time[-1] - time[0]) * resample_hz + 1
        if count < 2:
            raise ConfigError(
                f"resample_hz = {resample_hz} Hz gives fewer than 2 samples over the motion's "
                f"{time[-1] - time[0]:.4g} s"
            )
        if count > _MAX_SAMPLES:
            raise ConfigError(
                f"resample_hz = {resample_hz} Hz gives {count:.3g} samples over the motion's "
                f"{time[-1] - time[0]:.4g} s; at most {_MAX_SAMPLES}"
            )
        eval_time = np.arange(time[0], time[-1] + 0.5 / resample_hz, 1.0 / resample_hz)
        eval_time = eval_time[eval_time <= time[-1] + 1e-12]
    if method == "opensim":
        return smooth_opensim(time, values, lowpass_hz, eval_time=eval_time)
    if method == "scipy":
        return smooth_scipy(time, values, lowpass_hz, eval_time=eval_time)
    raise ConfigError(f"method {method!r}: expected 'opensim' or 'scipy'")


def _measured_loads(
    loads: ExternalLoads, model: HumanModel | ExactModel, smoothed: Smoothed
) -> tuple[PointLoad, ...]:
    """ExternalForces at the sample times as ground-frame point loads (docs/model.md §3.4);
    planar (x, y and the z moment) for a HumanModel, all three components for an
    ExactModel."""
    dims = getattr(model, "load_dims", 2)
    out = []
    for ext in loads:
        spec = ext.spec
        for role, frame in (
            ("force", spec.force_expressed_in_body),
            ("point", spec.point_expressed_in_body),
        ):
            if frame != "ground":
                raise LoadsFileError(
                    loads.path,
                    f"ExternalForce {spec.name!r}: {role} expressed in {frame!r}; only loads "
                    "expressed in ground are supported (as OpenSim's GRF files are)",
                )
        try:
            model.body_index(spec.applied_to_body)
        except ConfigError:
            raise LoadsFileError(
                loads.path,
                f"ExternalForce {spec.name!r} is applied to {spec.applied_to_body!r}, "
                f"which is not a body of model {model.name!r}",
            ) from None
        check_increasing(ext.time, path=loads.datafile)
        _check_coverage(loads.path, spec.name, ext.time, smoothed.time)
        force = loads_at(ext.time, ext.force[:, :dims], smoothed.time)
        point = (
            np.zeros_like(force)
            if ext.point is None
            else loads_at(ext.time, ext.point[:, :dims], smoothed.time)
        )
        moment = slice(0, 3) if dims == 3 else 2
        torque = (
            np.zeros((force.shape[0], 3) if dims == 3 else force.shape[0])
            if ext.torque is None
            else loads_at(ext.time, ext.torque[:, moment], smoothed.time)
        )
        out.append(PointLoad(spec.applied_to_body, point, force, torque))
    return tuple(out)


def _stance_cycles(phase: np.ndarray) -> slice | None:
    """The whole gait cycles of a trial: from the first heel strike of a foot to its
    last (a strike is the first sample of a contact), or None without two strikes."""
    for own in ("SSP_L", "SSP_R"):
        contact = (phase == own) | (phase == "DSP")
        strikes = np.flatnonzero(contact[1:] & ~contact[:-1]) + 1
        if strikes.size >= 2:
            return slice(int(strikes[0]), int(strikes[-1]))
    return None


def _check_weight(
    model: HumanModel | ExactModel,
    smoothed: Smoothed,
    loads: tuple[PointLoad, ...],
    phase: np.ndarray,
    covered: np.ndarray,
    grf: str,
) -> None:
    """Warns when the model's mass disagrees with the force plates by more than 10 %.

    Over the trial's whole gait cycles (or, without one, its single supports) the mean
    vertical ground force must equal ``m (|g| + a_y)``, with ``a_y`` the model's COM
    acceleration: Newton's law for the whole body."""
    cycles = _stance_cycles(phase)
    window = (
        np.arange(phase.size)[cycles]
        if cycles is not None
        else np.flatnonzero((phase == "SSP_L") | (phase == "SSP_R"))
    )
    window = window[covered[window]]  # only where the force plates recorded
    if window.size == 0:
        return
    grf_y = sum(np.asarray(load.force)[window, 1] for load in loads)
    com = model.center_of_mass(smoothed.q[window], smoothed.qd[window], smoothed.qdd[window])
    a_y = com[:, 2, 1] if com.ndim == 3 else com[:, 5]
    g = float(np.linalg.norm(model.gravity))
    needed = float(np.mean(model.total_mass * (g + a_y)))
    measured = float(np.mean(grf_y))
    if needed > 0 and abs(measured / needed - 1.0) > 0.10:
        span = "whole gait cycles" if cycles is not None else "single supports"
        warnings.warn(
            f"{grf}: the force plates carry {measured:.0f} N on average over the trial's "
            f"{span}, but model {model.name!r} ({model.total_mass:.1f} kg) needs "
            f"{needed:.0f} N there ({100 * (measured / needed - 1):+.0f} %): is the model "
            "scaled to this subject, and are the forces in N?",
            stacklevel=4,
        )


def _check_direction(model: HumanModel | ExactModel, q: np.ndarray, motion: str) -> None:
    """Warns when the walk goes mainly along ground z (robowalk walks along x): by the
    pelvis's travel when it travels (over 0.5 m), else by where the pelvis faces (its x
    axis, e.g. on a treadmill)."""
    if not is_exact(model) or q.shape[0] < 2:
        return
    poses = model.body_poses(q)[model.sides.pelvis]
    travel = np.abs(poses[-1, :3, 3] - poses[0, :3, 3])
    heading = np.abs(poses[:, :3, 0].mean(axis=0))
    along = travel if np.hypot(travel[0], travel[2]) > 0.5 else heading
    if along[2] > along[0]:
        how = "travels" if along is travel else "faces"
        warnings.warn(
            f"{motion}: the pelvis {how} mainly along ground z (x {along[0]:.2f}, z "
            f"{along[2]:.2f}); robowalk, like OpenSim's gait data, takes ground x as the "
            "walking direction (the device's sagittal plane is x-y)",
            stacklevel=4,
        )


def _check_coverage(path: str, name: str, data_time: np.ndarray, times: np.ndarray) -> None:
    """Refuses loads whose data do not overlap the motion; warns if they cover only part."""
    t0, t1 = float(data_time[0]), float(data_time[-1])
    m0, m1 = float(times[0]), float(times[-1])
    step = float(np.median(np.diff(data_time))) if data_time.size > 1 else 0.0
    if m1 < t0 - step or m0 > t1 + step:
        raise LoadsFileError(
            path,
            f"ExternalForce {name!r}: its data cover {t0:.4g}–{t1:.4g} s but the motion spans "
            f"{m0:.4g}–{m1:.4g} s (no overlap: is it the GRF of another trial?)",
        )
    if m0 < t0 - step or m1 > t1 + step:
        warnings.warn(
            f"{path}: ExternalForce {name!r} covers {t0:.4g}–{t1:.4g} s but the motion spans "
            f"{m0:.4g}–{m1:.4g} s; the loads are extrapolated outside their data "
            "(as OpenSim does)",
            stacklevel=5,
        )


# -- phases -----------------------------------------------------------------------------


def phases_from_contact(left: np.ndarray, right: np.ndarray) -> np.ndarray:
    """Phase labels from per-sample foot contact.

    Parameters
    ----------
    left : numpy.ndarray
        ``(n,)`` booleans: the left foot touches the ground.
    right : numpy.ndarray
        ``(n,)`` booleans: the right foot touches the ground.

    Returns
    -------
    numpy.ndarray
        ``(n,)`` labels: ``DSP`` (both), ``SSP_L``, ``SSP_R`` (one), ``FLIGHT`` (none).
    """
    out = np.full(left.shape, "FLIGHT", dtype="<U6")
    out[left & right] = "DSP"
    out[left & ~right] = "SSP_L"
    out[~left & right] = "SSP_R"
    return out


def contact_from_kinematics(
    model: HumanModel | ExactModel, q: np.ndarray, tolerance: float = 0.02
) -> tuple[np.ndarray, np.ndarray]:
    """Foot contact by the paper's rule, from the kinematics alone.

    A foot touches while its lowest heel or toe point is within ``tolerance`` of the
    lowest point of either foot.

    Parameters
    ----------
    model : HumanModel or ExactModel
        The model (its :attr:`~robowalk.HumanModel.sides` give the heels and toes).
    q : numpy.ndarray
        ``(n, dof)`` coordinates (rad, m).
    tolerance : float, optional
        Height (m) within which a foot touches, default 0.02.

    Returns
    -------
    left : numpy.ndarray
        ``(n,)`` booleans: the left foot touches.
    right : numpy.ndarray
        ``(n,)`` booleans: the right foot touches.
    """
    sides = model.sides
    lowest = []
    for heel, toe in zip(sides.heels, sides.toes, strict=True):
        if is_exact(model):
            heights = [model.point_kinematics(p, (0.0,) * 3, q)[:, 0, 1] for p in (heel, toe)]
        else:
            heights = [model.point_kinematics(p, (0.0, 0.0), q)[:, 1] for p in (heel, toe)]
        lowest.append(np.minimum(*heights))
    ground = np.minimum(*lowest)
    return lowest[0] <= ground + tolerance, lowest[1] <= ground + tolerance


def _phases(
    model: HumanModel | ExactModel,
    smoothed: Smoothed,
    loads: tuple[PointLoad, ...],
    phase_from: str,
    threshold: float,
    tolerance: float,
) -> np.ndarray:
    if phase_from not in ("auto", "grf", "kinematics"):
        raise ConfigError(f"phase_from {phase_from!r}: expected 'auto', 'grf' or 'kinematics'")
    if phase_from == "kinematics" or (phase_from == "auto" and not loads):
        if not (np.isfinite(tolerance) and tolerance >= 0):
            raise ConfigError(f"contact_tolerance = {tolerance} m must be ≥ 0")
        return phases_from_contact(*contact_from_kinematics(model, smoothed.q, tolerance))
    if not loads:
        raise ConfigError("phase_from='grf' needs a GRF (ExternalLoads .xml) file")
    if not (np.isfinite(threshold) and threshold >= 0):
        raise ConfigError(f"grf_threshold = {threshold} N must be ≥ 0")
    feet = [model.body_index(f) for f in model.sides.feet]
    loaded = [np.zeros(smoothed.time.shape, dtype=bool) for _ in feet]
    for load in loads:
        body = model.body_index(load.body)
        if body in feet:
            loaded[feet.index(body)] |= np.asarray(load.force)[:, 1] > threshold
    return phases_from_contact(*loaded)


def _explicit_window(which: np.ndarray, n: int) -> np.ndarray:
    if which.dtype == bool:
        if which.shape != (n,):
            raise ConfigError(f"a boolean window needs shape ({n},), got {which.shape}")
        return np.flatnonzero(which)
    if which.ndim != 1 or not np.issubdtype(which.dtype, np.integer):
        raise ConfigError("a window is a phase name, a boolean mask, or 1-D integer indices")
    outside = np.flatnonzero((which < 0) | (which >= n))
    if outside.size:
        raise ConfigError(
            f"window index {int(which[outside[0]])} (position {int(outside[0])}) is outside "
            f"the gait's samples [0, {n - 1}]"
        )
    return which
