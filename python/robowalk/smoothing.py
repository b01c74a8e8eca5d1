"""Coordinate smoothing and differentiation, and load evaluation, as OpenSim does them.

:func:`smooth_opensim` reproduces, step by step, what OpenSim 4.6's
``InverseDynamicsTool`` does to the ``coordinates_file`` before it solves inverse
dynamics, so that q, q̇ and q̈ (and the times they are reported at) agree with the
tool to round-off. :func:`loads_at` reproduces how an ``ExternalForce`` evaluates
its force/point/torque columns at a time. :func:`smooth_scipy` is a plain
alternative (zero-phase Butterworth + cubic spline).

What OpenSim does (source references are to ``opensim-org/opensim-core``,
``simbody/simbody``; ``docs/smoothing.md`` has the details):

1. ``InverseDynamicsTool::run`` (OpenSim/Tools/InverseDynamicsTool.cpp): if
   ``lowpass_cutoff_frequency_for_coordinates >= 0`` it calls
   ``Storage::pad(getSize()/2)`` then ``Storage::lowpassIIR(cutoff)``; *then*
   converts degrees to radians (``SimbodyEngine::convertDegreesToRadians``); then
   fits ``GCVSplineSet(5, storage)`` and evaluates value, 1st and 2nd derivative.
2. ``Storage::pad`` → ``Signal::Pad`` (OpenSim/Common/Signal.cpp): the time column
   and every data column get ``N/2`` (integer division) samples prepended and
   appended, each the point reflection ``2·x₀ − x_k`` (``2·x_{N−1} − x_{N−1−k}``).
3. ``Storage::lowpassIIR`` (OpenSim/Common/Storage.cpp): ``dt = getMinTimeStep()``;
   if ``avgDt − dt > SimTK::Eps`` the storage is **resampled** first
   (``Storage::resample(dt, 5)``): quintic ``GCVSpline`` through every column,
   evaluated by ``GCVSplineSet::constructStorage(0, dt)`` at
   ``x = t_first; x <= t_last; x += dt`` (accumulated sums). Timestamps printed
   with 8 decimals (0.01666667, 0.01666666...) are practically never exactly
   uniform, so this happens for OpenSim's own .mot files, and it is why the tool's
   output times are ``-0.0000005, 0.01666616, ...`` (``-1.25 + 75·dt_min``...).
4. ``Signal::LowpassIIR``: 3rd-order Butterworth low-pass by the bilinear
   transform with pre-warping (``wa = tan(π·fc·T)``), run forward, the result
   reversed, run again, reversed back. Each pass starts by copying the first three
   input samples to the output (no other initial state). ``fc >= fs/2`` is
   silently clamped to ``0.49·fs`` (we raise instead).
5. ``GCVSpline`` (OpenSim/Common/GCVSpline.cpp) is ``SimTK::SplineFitter::
   fitFromErrorVariance(degree, x, y, 0.0)`` (Simbody GCVSPL port, mode 3, unit
   weights). With error variance 0 the smoothing parameter search stops at
   ``p·el < 1e-15`` and uses ``p = 1e-15/el``: a natural interpolating spline of
   order 2m (degree 2m−1; the m-th…(2m−2)-th derivatives vanish at both end knots)
   up to a relative regularisation of 1e-15. ``splder`` continues it outside the
   knots as the polynomial of degree m−1 (natural extension).
6. Output times: ``start = max(first_time, time_range[0])``,
   ``final = min(last_time, time_range[1])`` over the *padded, resampled* storage,
   ``Storage::findIndex`` (last sample with time ≤ t) of each, and every sample in
   between.

Loads (OpenSim/Simulation/Model/ExternalForce.cpp, ``extendConnectToModel``): each
force/point/torque column of the raw data file becomes a ``GCVSpline`` of degree 3
(natural cubic interpolating spline) when there are ≥ 4 rows, a
``PiecewiseLinearFunction`` for 2–3 rows, a ``Constant`` for 1. Nothing filters the
loads: in OpenSim 4.x ``ExternalLoads`` ignores
``lowpass_cutoff_frequency_for_load_kinematics`` (ExternalLoads.cpp,
``updateFromXMLNode``) and the ID tool never re-expresses points
(DynamicsTool.cpp, ``createExternalLoads``).
"""

from __future__ import annotations

import contextlib
import importlib
import math
import signal as signal_module
import sys
import threading
import warnings
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, TypeVar

import numpy as np
from numpy.typing import ArrayLike

from robowalk._arrays import read_only_fields
from robowalk.errors import GaitDataError, check_increasing

__all__ = ["Smoothed", "loads_at", "smooth_opensim", "smooth_scipy"]

# SimTK::Eps = std::numeric_limits<double>::epsilon(), used by Storage::lowpassIIR
# to decide whether the series must be resampled.
_SIMTK_EPS = float(np.finfo(float).eps)
# Storage::MAX_RESAMPLE_SIZE (Storage.cpp): resample() never makes more samples.
_MAX_RESAMPLE_SIZE = 100000
# Half order of the coordinate splines: GCVSplineSet(5, ...) in InverseDynamicsTool.
_COORD_HALF_ORDER = 3
# Half order of ExternalForce's splines: GCVSpline(3, ...).
_LOAD_HALF_ORDER = 2
_COORD_SPLINE = "OpenSim's quintic GCVSpline"
_RESAMPLE_SPLINE = "OpenSim's resampling spline"
_LOAD_SPLINE = "ExternalForce's cubic GCVSpline"
_T = TypeVar("_T")


@dataclass(frozen=True, eq=False)
class Smoothed:
    """Smoothed coordinates and their time derivatives at the evaluation times.

    Parameters
    ----------
    time : numpy.ndarray
        ``(n,)`` evaluation times (s).
    q : numpy.ndarray
        ``(n, k)`` values, in the units of the input columns.
    qd : numpy.ndarray
        ``(n, k)`` first time derivatives (input units per second).
    qdd : numpy.ndarray
        ``(n, k)`` second time derivatives (input units per second squared).
    """

    time: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray

    def __post_init__(self) -> None:
        read_only_fields(self)


# --------------------------------------------------------------------------- #
# Validation
# --------------------------------------------------------------------------- #
def _as_time(time: ArrayLike, name: str = "time") -> np.ndarray:
    t = np.asarray(time, dtype=float)
    if t.ndim != 1:
        raise GaitDataError(f"{name} must be a 1-D array of seconds, got shape {t.shape}")
    bad = np.flatnonzero(~np.isfinite(t))
    if bad.size:
        raise GaitDataError(f"{name} is not finite at sample {int(bad[0])} ({float(t[bad[0]])!r})")
    return t


def _as_values(values: ArrayLike, n: int, name: str = "values") -> tuple[np.ndarray, bool]:
    """Return ``values`` as an ``(n, k)`` float array and whether the input was 1-D."""
    y = np.asarray(values, dtype=float)
    was_1d = y.ndim == 1
    if was_1d:
        y = y[:, None]
    if y.ndim != 2:
        raise GaitDataError(f"{name} must be an (n, k) array, got shape {y.shape}")
    if y.shape[0] != n:
        raise GaitDataError(f"{name} has {y.shape[0]} rows but time has {n} samples")
    bad = np.argwhere(~np.isfinite(y))
    if bad.size:
        i, j = (int(v) for v in bad[0])
        raise GaitDataError(f"{name} is not finite at sample {i}, column {j} ({float(y[i, j])!r})")
    return y, was_1d


def _fit(make: Callable[[], _T], what: str) -> _T:
    """``make()`` (a spline fit), or a :class:`GaitDataError` if the data defeat it: values
    or times near the float limit (1e308) pass the checks but overflow in the pipeline's
    reflections, filters or spline systems."""
    try:
        with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
            return make()
    except (ValueError, np.linalg.LinAlgError) as exc:
        raise GaitDataError(
            f"{what} cannot be fitted to the data ({exc}): values or times this large overflow"
        ) from None


def _check_count(n: int, needed: int, why: str) -> None:
    if n < needed:
        raise GaitDataError(f"{why} needs at least {needed} samples, got {n}")


#: Background imports of scipy modules started by :func:`preload_scipy`.
_PRELOADING: dict[str, threading.Thread] = {}


def preload_scipy(*names: str) -> None:
    """Starts importing ``scipy.<name>`` for each name in a background thread.

    The command line calls it as a run starts, so the import overlaps other work and a
    Ctrl-C meanwhile interrupts the main thread at once (a KeyboardInterrupt inside
    scipy's import makes Python end by SIGINT at exit even when it is caught).

    Parameters
    ----------
    *names : str
        scipy submodules, e.g. ``"interpolate"``.
    """
    for name in names:
        if f"scipy.{name}" in sys.modules or name in _PRELOADING:
            continue
        thread = threading.Thread(
            target=_import_quietly, args=(f"scipy.{name}",), name=f"import scipy.{name}"
        )
        thread.daemon = True
        _PRELOADING[name] = thread
        thread.start()


def _import_quietly(module: str) -> None:
    with contextlib.suppress(Exception):  # the main thread imports again and reports it
        importlib.import_module(module)


def _scipy(name: str) -> Any:
    """``scipy.<name>``, imported on first use (``import robowalk`` stays fast; scipy's
    modules take ~0.3 s each), or the module :func:`preload_scipy` imported. An import
    here holds Ctrl-C until it is done: a KeyboardInterrupt inside scipy's import makes
    Python end by SIGINT at exit even when the command catches it (-2, not 130)."""
    for thread in list(_PRELOADING.values()):  # (a module they import may be half done)
        thread.join()  # interruptible, and the interrupt is raised here, not in scipy
    module = sys.modules.get(f"scipy.{name}")
    if module is not None:
        return module
    held = hasattr(signal_module, "pthread_sigmask")
    if held:
        previous = signal_module.pthread_sigmask(
            signal_module.SIG_BLOCK, (signal_module.SIGINT, signal_module.SIGTERM)
        )
    try:
        return importlib.import_module(f"scipy.{name}")
    finally:
        if held:
            signal_module.pthread_sigmask(signal_module.SIG_SETMASK, previous)


# --------------------------------------------------------------------------- #
# Natural interpolating splines (GCVSpline with error variance 0)
# --------------------------------------------------------------------------- #
class _NaturalSpline:
    """Natural interpolating spline of degree ``2m−1`` through ``(x, Y)`` (columns).

    This is the spline Woltring's GCVSPL computes for a zero error variance
    (``GCVSpline`` → ``SplineFitter::fitFromErrorVariance(degree, x, y, 0)``): knots at
    the data abscissae, ``C^{2m−2}``, and derivatives ``m … 2m−2`` zero at both end
    knots. Outside ``[x₀, x_{n−1}]`` it continues as the Taylor polynomial of degree
    ``m−1`` at the nearer end, as ``splder`` (Simbody gcvspl.cpp) does. The fit and the
    evaluation are the core's (``robowalk._core.NaturalSpline``, docs/model.md §4): a
    banded B-spline system, agreeing with ``scipy.interpolate.make_interp_spline`` with
    the same end conditions to round-off.
    """

    def __init__(self, x: np.ndarray, y: np.ndarray, half_order: int) -> None:
        from robowalk import _core

        self._spl = _core.NaturalSpline(
            np.ascontiguousarray(x, dtype=float), np.ascontiguousarray(y, dtype=float), half_order
        )

    def __call__(self, t: np.ndarray, nu: int = 0) -> np.ndarray:
        return np.asarray(self._spl(np.ascontiguousarray(t, dtype=float), nu))


# --------------------------------------------------------------------------- #
# OpenSim's filter chain
# --------------------------------------------------------------------------- #
def _pad(x: np.ndarray, npad: int) -> np.ndarray:
    """``Signal::Pad``: prepend/append ``npad`` point-reflected samples (axis 0)."""
    if npad == 0:
        return x
    head = 2.0 * x[0] - x[npad:0:-1]
    tail = 2.0 * x[-1] - x[-2 : -npad - 2 : -1]
    return np.concatenate([head, x, tail], axis=0)


def _butter3_coefficients(dt: float, fc: float) -> tuple[np.ndarray, np.ndarray]:
    """Numerator ``a`` and denominator ``b`` of ``Signal::LowpassIIR`` (OpenSim naming)."""
    wc = 2.0 * math.pi * fc
    wa = math.tan(wc * dt / 2.0)
    wa2 = wa * wa
    wa3 = wa * wa * wa
    denom = (wa + 1.0) * (wa * wa + wa + 1.0)
    num = np.array([wa3, 3.0 * wa3, 3.0 * wa3, wa3]) / denom
    den = np.array(
        [
            1.0,
            (3.0 * wa3 + 2.0 * wa2 - 2.0 * wa - 3.0) / denom,
            (3.0 * wa3 - 2.0 * wa2 - 2.0 * wa + 3.0) / denom,
            (wa - 1.0) * (wa2 - wa + 1.0) / denom,
        ]
    )
    return num, den


def _iir_pass(num: np.ndarray, den: np.ndarray, x: np.ndarray) -> np.ndarray:
    """One pass of ``Signal::LowpassIIR``: ``y[:3] = x[:3]``, then the recursion.

    The recursion restarts from the first three samples (past inputs = past outputs =
    ``x[0..2]``); scipy's transposed direct form needs that history as its state
    ``zi`` (the ``lfiltic`` formula, vectorised over columns).
    """
    order = 3
    xp = x[order - 1 :: -1]  # x[2], x[1], x[0]: the history seen by sample 3
    zi = np.zeros((order, x.shape[1]))
    for m in range(order):
        for i in range(m + 1, order + 1):
            zi[m] += num[i] * xp[i - m - 1] - den[i] * xp[i - m - 1]
    y = np.empty_like(x)
    y[:order] = x[:order]
    y[order:] = _lfilter(num, den, x[order:], zi)
    return y


def _lfilter(num: np.ndarray, den: np.ndarray, x: np.ndarray, zi: np.ndarray) -> np.ndarray:
    """``scipy.signal.lfilter(num, den, x, axis=0, zi=zi)[0]`` for ``den[0] == 1``: the
    transposed direct form II, with scipy's operations in scipy's order (so the same
    bits), vectorised over the columns. Here so the default pipeline does not import
    ``scipy.signal`` (~0.4 s)."""
    order = den.size - 1
    z = [zi[m].copy() for m in range(order)]
    y = np.empty_like(x)
    for k in range(x.shape[0]):
        xk = x[k]
        yk = z[0] + num[0] * xk
        for m in range(order - 1):
            z[m] = z[m + 1] + xk * num[m + 1] - yk * den[m + 1]
        z[order - 1] = xk * num[order] - yk * den[order]
        y[k] = yk
    return y


def _lowpass_iir(x: np.ndarray, dt: float, fc: float) -> np.ndarray:
    """``Signal::LowpassIIR``: forward pass, reverse, pass, reverse (per column)."""
    num, den = _butter3_coefficients(dt, fc)
    y = _iir_pass(num, den, x)
    y = _iir_pass(num, den, y[::-1])
    return y[::-1].copy()


def _uniform_grid(t0: float, t1: float, dt: float) -> np.ndarray:
    """``GCVSplineSet::constructStorage``: ``for (x = t0; x <= t1; x += dt)``."""
    n = math.floor((t1 - t0) / dt) + 3
    while True:
        grid = np.add.accumulate(np.concatenate([[t0], np.full(n, dt)]))
        if grid[-1] > t1:
            return grid[grid <= t1]
        n *= 2


def _opensim_series(
    time: np.ndarray, y: np.ndarray, cutoff_hz: float
) -> tuple[np.ndarray, np.ndarray]:
    """The series (times, values) OpenSim fits its final GCVSplineSet to."""
    if cutoff_hz <= 0.0:
        return time, y
    n = time.size
    npad = n // 2  # Storage::pad(getSize()/2)
    tp = _pad(time, npad)
    yp = _pad(y, npad)
    # Storage::lowpassIIR
    size = tp.size
    dtmin = float(np.min(np.diff(tp)))
    avg_dt = (tp[-1] - tp[0]) / (size - 1)
    if dtmin < _SIMTK_EPS:  # OpenSim logs "storage cannot be resampled", skips the filter
        raise GaitDataError(
            f"the smallest time step ({dtmin:.3g} s) is too small to resample the data"
        )
    if avg_dt - dtmin > _SIMTK_EPS:
        # Storage::resample(dtmin, 5)
        dt = dtmin
        if (tp[-1] - tp[0]) / dt > _MAX_RESAMPLE_SIZE:
            dt = (tp[-1] - tp[0]) / _MAX_RESAMPLE_SIZE
        spline = _fit(lambda: _NaturalSpline(tp, yp, _COORD_HALF_ORDER), _RESAMPLE_SPLINE)
        tp = _uniform_grid(float(tp[0]), float(tp[-1]), dt)
        yp = spline(tp)
        dtmin = dt
    _check_cutoff(cutoff_hz, 1.0 / dtmin, "; OpenSim would silently use 0.49·fs")
    return tp, _lowpass_iir(yp, dtmin, cutoff_hz)


#: Above this fraction of the sampling rate a low-pass cut-off keeps mostly noise.
NEAR_NYQUIST = 0.4


def _check_cutoff(cutoff_hz: float, fs: float, note: str = "") -> None:
    """Refuses a cut-off at or above Nyquist; warns above :data:`NEAR_NYQUIST` · fs, where
    the differentiated signal is mostly noise (29.9 Hz on 60 Hz data gives knee moments of
    tens of thousands of N·m, in OpenSim's tool as here)."""
    if cutoff_hz >= 0.5 * fs:
        raise GaitDataError(
            f"cutoff_hz={cutoff_hz:g} Hz is not below the Nyquist frequency {0.5 * fs:.6g} Hz "
            f"of the data (sampling step {1.0 / fs:.6g} s){note}"
        )
    if cutoff_hz > NEAR_NYQUIST * fs:
        warnings.warn(
            f"low-pass cut-off {cutoff_hz:g} Hz is close to the Nyquist frequency "
            f"{0.5 * fs:.6g} Hz of the data (above {NEAR_NYQUIST:g}·fs = {NEAR_NYQUIST * fs:.6g} "
            "Hz): the filter then removes little, and the accelerations and joint moments are "
            "mostly noise; gait data are usually filtered at 6 Hz",
            stacklevel=4,
        )


def _tool_times(series_t: np.ndarray, t_first: float, t_last: float) -> np.ndarray:
    """InverseDynamicsTool's time frames: ``findIndex(start)`` … ``findIndex(final)``."""
    start = max(float(series_t[0]), t_first)
    final = min(float(series_t[-1]), t_last)

    def find_index(t: float) -> int:  # Storage::findIndex: last index with time <= t
        return max(int(np.searchsorted(series_t, t, side="right")) - 1, 0)

    i0, i1 = find_index(start), find_index(final)
    return series_t[i0 : i1 + 1].copy()


def smooth_opensim(
    time: ArrayLike,
    values: ArrayLike,
    cutoff_hz: float = 6.0,
    *,
    eval_time: ArrayLike | None = None,
    time_range: tuple[float, float] | None = None,
) -> Smoothed:
    """OpenSim InverseDynamicsTool's coordinate pipeline: q, q̇, q̈ at its time frames.

    Pads ``N//2`` point-reflected samples at each end, resamples to the smallest time
    step if the sampling is not exactly uniform (it never is for timestamps printed
    with 8 decimals), runs OpenSim's 3rd-order Butterworth forward and backward, fits
    a natural quintic interpolating spline to the whole padded series and evaluates it
    and its first two derivatives. With ``cutoff_hz <= 0`` nothing is padded, resampled
    or filtered: the spline goes through the raw samples (OpenSim's negative cutoff).

    Units: the pipeline is linear, so the columns may be in any unit. OpenSim
    converts degrees to radians *after* filtering and *before* the spline; converting
    before calling this function (or scaling the results) gives the same numbers up
    to round-off (≈1e-16 relative).

    Parameters
    ----------
    time : array_like
        ``(n,)`` sample times (s), strictly increasing, n ≥ 6.
    values : array_like
        ``(n, k)`` (or ``(n,)``) samples.
    cutoff_hz : float, optional
        Low-pass cut-off (Hz), default 6; ``<= 0``: no filter. Note OpenSim filters for
        any cutoff ``>= 0`` (0 gives a degenerate filter); here 0 means no filter. Must
        be below the Nyquist frequency of the (resampled) data.
    eval_time : array_like, optional
        Times (s) at which to evaluate (then ``time_range`` is ignored). Default:
        exactly the time frames the InverseDynamicsTool reports for ``time_range``.
        Outside the padded series the spline continues as a quadratic (natural
        extension), as OpenSim's does.
    time_range : tuple of (float, float), optional
        The tool's ``time_range`` (s). Default ``(time[0], time[-1])``; pass
        ``(-inf, inf)`` for the tool's own default (which then also reports the padded
        frames).

    Returns
    -------
    Smoothed
        ``q``, ``qd`` (per s), ``qdd`` (per s²), each ``(m, k)`` (``(m,)`` if ``values``
        was 1-D).

    Raises
    ------
    GaitDataError
        For non-finite input, time not strictly increasing, fewer than 6 samples,
        ``cutoff_hz`` not below the Nyquist frequency, or a ``time_range`` that selects
        no frames.
    """
    t = _as_time(time)
    check_increasing(t)
    y, was_1d = _as_values(values, t.size)
    _check_count(t.size, 2 * _COORD_HALF_ORDER, _COORD_SPLINE)
    cutoff = float(cutoff_hz)
    if not math.isfinite(cutoff):
        raise GaitDataError(f"cutoff_hz must be finite, got {cutoff_hz!r}")

    series_t, series_y = _opensim_series(t, y, cutoff)
    if eval_time is None:
        lo, hi = (t[0], t[-1]) if time_range is None else (float(v) for v in time_range)
        if not (lo <= hi and lo <= series_t[-1] and hi >= series_t[0]):
            raise GaitDataError(
                f"time_range ({lo}, {hi}) s selects no frames of the data "
                f"({series_t[0]:.6g} … {series_t[-1]:.6g} s)"
            )
        te = _tool_times(series_t, lo, hi)
    else:
        te = _as_time(eval_time, "eval_time")
    spline = _fit(lambda: _NaturalSpline(series_t, series_y, _COORD_HALF_ORDER), _COORD_SPLINE)
    q, qd, qdd = (spline(te, nu) for nu in range(3))
    if was_1d:
        q, qd, qdd = q[:, 0], qd[:, 0], qdd[:, 0]
    return Smoothed(time=te, q=q, qd=qd, qdd=qdd)


def smooth_scipy(
    time: ArrayLike,
    values: ArrayLike,
    cutoff_hz: float = 6.0,
    *,
    order: int = 3,
    eval_time: ArrayLike | None = None,
) -> Smoothed:
    """Zero-phase Butterworth low-pass (scipy) and cubic-spline derivatives.

    ``scipy.signal.butter(order, cutoff_hz, fs=1/dt, output="sos")`` applied forward
    and backward by ``sosfiltfilt`` (odd padding; the effective order is ``2·order``
    and the gain at ``cutoff_hz`` is 1/2), then a not-a-knot
    ``scipy.interpolate.CubicSpline`` through the filtered samples, differentiated.

    Parameters
    ----------
    time : array_like
        ``(n,)`` sample times (s), strictly increasing and uniform (within 0.1 % of the
        mean step, so that rounded timestamps pass).
    values : array_like
        ``(n, k)`` (or ``(n,)``) samples, any units.
    cutoff_hz : float, optional
        Cut-off (Hz), default 6; ``<= 0`` means no filter. Must be below Nyquist.
    order : int, optional
        Butterworth order of one pass (≥ 1), default 3.
    eval_time : array_like, optional
        Evaluation times (s); default ``time``.

    Returns
    -------
    Smoothed
        ``q``, ``qd`` (per s), ``qdd`` (per s²).

    Raises
    ------
    GaitDataError
        For non-finite input, time not strictly increasing or not uniform, too few
        samples for the filter's padding, cutoff not below Nyquist, or ``order < 1``.
    """
    interpolate, signal = _scipy("interpolate"), _scipy("signal")
    t = _as_time(time)
    check_increasing(t)
    y, was_1d = _as_values(values, t.size)
    _check_count(t.size, 4, "A cubic spline")
    cutoff = float(cutoff_hz)
    if not math.isfinite(cutoff):
        raise GaitDataError(f"cutoff_hz must be finite, got {cutoff_hz!r}")
    if cutoff > 0.0:
        if int(order) != order or order < 1:
            raise GaitDataError(f"order must be a positive integer, got {order!r}")
        steps = np.diff(t)
        dt = float(np.mean(steps))
        worst = int(np.argmax(np.abs(steps - dt)))
        if abs(steps[worst] - dt) > 1e-3 * dt:
            raise GaitDataError(
                "smooth_scipy's filter needs uniform sampling, but the step from sample "
                f"{worst} to {worst + 1} is {steps[worst]:.6g} s against a mean of {dt:.6g} s; "
                "resample the data first or use smooth_opensim (which resamples as OpenSim does)"
            )
        fs = 1.0 / dt
        _check_cutoff(cutoff, fs)
        sos = signal.butter(int(order), cutoff, btype="low", fs=fs, output="sos")
        ntaps = 2 * len(sos) + 1
        ntaps -= min(int((sos[:, 2] == 0).sum()), int((sos[:, 5] == 0).sum()))
        padlen = 3 * ntaps
        _check_count(t.size, padlen + 1, f"scipy's sosfiltfilt (order {order})")
        y = signal.sosfiltfilt(sos, y, axis=0)
    te = t.copy() if eval_time is None else _as_time(eval_time, "eval_time")
    spline = _fit(lambda: interpolate.CubicSpline(t, y, axis=0), "A cubic spline")
    q, qd, qdd = (spline(te, nu) for nu in range(3))
    if was_1d:
        q, qd, qdd = q[:, 0], qd[:, 0], qdd[:, 0]
    return Smoothed(time=te, q=q, qd=qd, qdd=qdd)


def loads_at(time_data: ArrayLike, values: ArrayLike, times: ArrayLike) -> np.ndarray:
    """ExternalLoads columns evaluated at ``times`` as OpenSim's ExternalForce does.

    ``ExternalForce::extendConnectToModel`` turns every force, point and torque column
    of the (raw, unfiltered) data file into a ``GCVSpline`` of degree 3 with zero error
    variance — a natural cubic interpolating spline, continued linearly outside the
    data — when there are ≥ 4 rows; a ``PiecewiseLinearFunction`` (linear
    extrapolation of the end segments) for 2–3 rows; a ``Constant`` for 1 row.

    Parameters
    ----------
    time_data : array_like
        ``(n,)`` data times (s), strictly increasing.
    values : array_like
        ``(n, m)`` (or ``(n,)``) data columns (N, m, N·m...).
    times : array_like
        ``(p,)`` evaluation times (s).

    Returns
    -------
    numpy.ndarray
        ``(p, m)`` (or ``(p,)``) values at ``times``.

    Raises
    ------
    GaitDataError
        For non-finite input, data time not strictly increasing, or no rows.
    """
    td = _as_time(time_data, "time_data")
    check_increasing(td, "time_data")
    y, was_1d = _as_values(values, td.size)
    _check_count(td.size, 1, "ExternalForce")
    te = _as_time(times, "times")
    n = td.size
    if n == 1:
        out = np.repeat(y[:1], te.size, axis=0)
    elif n < 2 * _LOAD_HALF_ORDER:
        slopes = np.diff(y, axis=0) / np.diff(td)[:, None]
        k = np.clip(np.searchsorted(td, te, side="right") - 1, 0, n - 2)
        out = y[k] + (te - td[k])[:, None] * slopes[k]
    else:
        out = _fit(lambda: _NaturalSpline(td, y, _LOAD_HALF_ORDER), _LOAD_SPLINE)(te)
    return out[:, 0] if was_1d else out
