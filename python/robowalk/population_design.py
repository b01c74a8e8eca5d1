"""One device for many users: the population objective and adjustable links
(docs/model.md §17).

>>> subjects = robowalk.population(percentiles=(5, 95))                # doctest: +SKIP
>>> res = robowalk.optimize(subjects=subjects, aggregate="worst")      # doctest: +SKIP
>>> [(s.label, s.fun, s.success) for s in res.subjects]                # doctest: +SKIP
>>> adj = robowalk.adjustable(subjects)                                # doctest: +SKIP
>>> adj.ranges, adj.table()                                            # doctest: +SKIP

:func:`robowalk.optimize` with ``subjects=[(model, gait), ...]`` scores one design over
every subject's window in the Rust core (parallel over particles × subjects): the cost is
the subjects' mean, their worst, or a weighted mean; the violation is the **sum** of the
subjects' violations, so a design is feasible only if it is feasible for every subject.
With one subject it returns what the single-subject call returns, bit for bit.

:func:`robowalk.adjustable` designs a device whose frame (R, θopt) is shared by everyone while each
user sets L and r within adjustment ranges, and finds the smallest ranges with which every
user is feasible and within a tolerance (2 %) of their own optimum's cost.
"""

from __future__ import annotations

import math
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from robowalk.analysis import Analysis, analyze
from robowalk.augmented import AugmentedModel, cost_spec
from robowalk.design import Attachment, Design, Device, bounds_arrays
from robowalk.errors import ConfigError, InfeasibleDesignError
from robowalk.gait import Gait
from robowalk.model import HumanModel
from robowalk.optimize import (
    MAX_ITERATIONS,
    STRATEGIES,
    OptimizeResult,
    _bounds_in_user_units,
    _check_reachable_box,
    _ProgressReporter,
    _pso_settings,
    _result_fields,
    _rms_terms,
    _run_settings,
)

__all__ = [
    "AGGREGATES",
    "AdjustableResult",
    "AdjustableUser",
    "PopulationResult",
    "SubjectResult",
    "adjustable",
    "population_subjects",
    "smallest_box",
]

#: The named aggregates of the subjects' costs (or give one weight per subject).
AGGREGATES = ("mean", "worst")


@dataclass(frozen=True, eq=False)
class SubjectResult:
    """One subject's view of a population design.

    Parameters
    ----------
    label : str
        The subject's name (a population label such as ``"male_p95"``, or
        ``"subject<i>"``).
    height : float
        Standing height (m, :attr:`robowalk.HumanModel.height`).
    mass : float
        Body mass (kg).
    fun : float
        The design's cost on this subject's window (the strategy's J₂ or J₃).
    violation : float
        Its constraint violation for this subject (0 = feasible).
    success : bool
        Whether the design is feasible for this subject.
    terms : dict of str to float
        RMS of each cost term over this subject's window (as ``terms`` of
        :class:`robowalk.OptimizeResult`).
    evaluation : dict of str to float
        The core's evaluation (each of ``_core.EVALUATION_FIELDS``).
    analysis : Analysis
        The design's per-sample series over this subject's window.
    """

    label: str
    height: float
    mass: float
    fun: float
    violation: float
    success: bool
    terms: dict[str, float]
    evaluation: dict[str, float]
    analysis: Analysis


@dataclass(frozen=True, eq=False)
class PopulationResult(OptimizeResult):
    """:class:`~robowalk.OptimizeResult` of a population design (``optimize(subjects=...)``).

    ``x``, ``fun``, ``violation``, ``success``, ``terms``, ``history``, ``nfev``, ``nit``
    and ``basins`` are the population's (``fun`` the aggregate cost, ``violation`` the sum
    over subjects, ``terms`` from the aggregated sums of squares); ``analysis`` is the
    first subject's.

    Parameters
    ----------
    x, fun, violation, success, terms, history, nfev, nit, wall_time : optional
        As :class:`~robowalk.OptimizeResult`, for the population.
    message, status, basins, strategy, seed, analysis, per_sample : optional
        As :class:`~robowalk.OptimizeResult` (``analysis``: the first subject's).
    variables, bounds, settings : optional
        As :class:`~robowalk.OptimizeResult` (``settings`` adds ``subjects`` and
        ``aggregate``).
    subjects : tuple of SubjectResult
        Each subject's cost, violation, RMS terms and analysis of the design, in the order
        given.
    aggregate : str or tuple of float
        ``"mean"``, ``"worst"``, or the weights (as given, before normalization).
    """

    subjects: tuple[SubjectResult, ...] = ()
    aggregate: str | tuple[float, ...] = "mean"

    def table(self) -> dict[str, np.ndarray]:
        """Per-subject metrics as columns (``pandas.DataFrame(result.table())``).

        Returns
        -------
        dict of str to numpy.ndarray
            ``label``, ``height``, ``mass``, ``fun``, ``violation``, ``success`` and each
            RMS term, one entry per subject.
        """
        cols: dict[str, list[Any]] = {"label": [], "height": [], "mass": [], "fun": []}
        cols.update({"violation": [], "success": []})
        for s in self.subjects:
            for k in ("label", "height", "mass", "fun", "violation", "success"):
                cols[k].append(getattr(s, k))
            for k, v in s.terms.items():
                cols.setdefault(k, []).append(v)
        return {k: np.asarray(v) for k, v in cols.items()}

    def __repr__(self) -> str:
        return (
            f"PopulationResult(strategy={self.strategy!r}, subjects={len(self.subjects)}, "
            f"aggregate={self.aggregate!r}, x=Design({self.x}), fun={self.fun:.6g}, "
            f"violation={self.violation:.3g}, nfev={self.nfev}, message={self.message!r})"
        )


def population_subjects(
    subjects: Any,
    p: float,
    device: Device | None,
    attachment: Attachment | None,
    contact: str,
) -> list[tuple[str, AugmentedModel]]:
    """Checks ``subjects`` and builds each one's augmented model, with its label.

    Parameters
    ----------
    subjects : sequence
        ``(model, gait)`` pairs, :class:`~robowalk.Subject` objects (from
        :func:`robowalk.population`), or :class:`~robowalk.AugmentedModel` objects.
    p, device, attachment, contact : optional
        As :func:`robowalk.optimize` (ignored for AugmentedModel entries).

    Returns
    -------
    list of (str, AugmentedModel)
        The subjects' labels and augmented models.

    Raises
    ------
    ConfigError
        An empty sequence, or an entry that is none of the above.
    """
    if isinstance(subjects, (str, bytes, Mapping)) or not isinstance(subjects, Sequence):
        raise ConfigError(
            f"subjects = {type(subjects).__name__}: expected a list of (model, gait) pairs "
            "(or robowalk.population() subjects, or AugmentedModels)"
        )
    if len(subjects) == 0:
        raise ConfigError("subjects is empty: give at least one (model, gait) pair")
    out = []
    for i, s in enumerate(subjects):
        label = getattr(s, "label", None) or f"subject{i}"
        if isinstance(s, AugmentedModel):
            out.append((label, s))
            continue
        try:
            model, gait = s
        except (TypeError, ValueError):
            raise ConfigError(
                f"subjects[{i}] = {type(s).__name__}: expected a (model, gait) pair"
            ) from None
        if not isinstance(model, HumanModel):
            raise ConfigError(f"subjects[{i}]: expected a HumanModel, got {type(model).__name__}")
        if gait is not None and not isinstance(gait, Gait):
            raise ConfigError(f"subjects[{i}]: expected a Gait, got {type(gait).__name__}")
        out.append((label, AugmentedModel.build(model, gait, p, device, attachment, contact)))
    return out


def _aggregate(aggregate: Any, n: int) -> tuple[str, list[float] | None, Any]:
    """The core's ``(aggregate, subject_weights)``, and the aggregate as recorded."""
    if isinstance(aggregate, str):
        if aggregate not in AGGREGATES:
            raise ConfigError(
                f"aggregate = {aggregate!r}: expected 'mean', 'worst' or one weight per subject"
            )
        return aggregate, None, aggregate
    try:
        w = np.asarray(aggregate, dtype=float)
    except (TypeError, ValueError):
        raise ConfigError(
            f"aggregate = {aggregate!r}: expected 'mean', 'worst' or one weight per subject"
        ) from None
    if w.ndim != 1 or w.size != n:
        raise ConfigError(f"aggregate has {w.size} weights for {n} subjects: give one per subject")
    if not np.all(np.isfinite(w)) or np.any(w < 0):
        raise ConfigError(f"aggregate weights {w.tolist()} must be finite and ≥ 0")
    if not w.sum() > 0:
        raise ConfigError("aggregate weights are all zero: at least one must be > 0")
    return "weights", w.tolist(), tuple(w.tolist())


def optimize_subjects(
    subjects: Any,
    *,
    aggregate: str | ArrayLike,
    strategy: str,
    particles: int,
    iterations: int,
    seed: int,
    swarm: dict[str, Any],
    pso: dict[str, Any],
    bounds: Mapping[str, tuple[float, float]] | None,
    weights: Mapping[str, float] | tuple[float, ...] | None,
    p: float,
    window: str | ArrayLike,
    progress: bool,
    callback: Any,
    iterations_per_sample: int,
    constraints: Mapping[str, Any] | None,
    extended: bool,
    device: Device | None,
    attachment: Attachment | None,
    contact: str,
    time_budget: float | None,
    stall_iterations: int | None,
) -> PopulationResult:
    """:func:`robowalk.optimize` with ``subjects=``: see its documentation."""
    from robowalk import _core

    members = population_subjects(subjects, p, device, attachment, contact)
    if strategy == "per-sample" and len(members) > 1:
        raise ConfigError(
            "strategy 'per-sample' has no population form (its samples are one subject's): "
            "use 'hmil' or 'whole-gait'"
        )
    core_aggregate, subject_weights, recorded = _aggregate(aggregate, len(members))
    devices = {aug.device for _, aug in members}
    if len(devices) > 1:
        raise ConfigError(
            "the subjects' augmented models have different devices: one device serves the "
            "population"
        )
    first = members[0][1]
    names, lower, upper = bounds_arrays(bounds, bool(extended), first.device)
    windows = []
    for label, aug in members:
        try:
            idx = aug.window(window)
        except ConfigError as e:
            raise ConfigError(f"subject {label}: {e}") from None
        if not extended:
            try:
                _check_reachable_box(aug, idx, names, lower, upper)
            except InfeasibleDesignError as e:
                raise InfeasibleDesignError(
                    f"subject {label}: {e}", sample=e.sample, time=e.time, reason=e.reason
                ) from None
        windows.append(idx)
    spec = cost_spec(STRATEGIES[strategy], weights, constraints)
    settings = _pso_settings(
        particles, iterations, seed, {**swarm, **pso}, time_budget, stall_iterations
    )
    total = iterations_per_sample * windows[0].size if strategy == "per-sample" else iterations
    if total > MAX_ITERATIONS:
        raise ConfigError(
            f"iterations_per_sample = {iterations_per_sample} × {windows[0].size} window "
            f"samples = {total} iterations; at most {MAX_ITERATIONS}"
        )
    start = time.perf_counter()
    with _ProgressReporter(bool(progress), callback, total, strategy) as report:
        raw = _core.optimize_population(
            [aug._core for _, aug in members],
            [idx.tolist() for idx in windows],
            strategy,
            (lower, upper),
            spec,
            settings,
            core_aggregate,
            subject_weights,
            iterations_per_sample,
            report,
        )
    wall = time.perf_counter() - start
    best = Design.from_vector(raw["x"])
    objective = STRATEGIES[strategy]
    per_subject = []
    columns = raw["subjects"]
    for k, ((label, aug), idx) in enumerate(zip(members, windows, strict=True)):
        ev = {name: float(col[k]) for name, col in columns.items()}
        analysis = analyze(
            aug,
            design=best,
            window=idx,
            objective=objective,
            weights=weights,
            constraints=constraints,
            require_reachable=False,
        )
        per_subject.append(
            SubjectResult(
                label=label,
                height=_height(aug),
                mass=float(aug.model.total_mass),
                fun=ev["cost"],
                violation=ev["violation"],
                success=ev["violation"] == 0.0,
                terms=_rms_terms(ev),
                evaluation=ev,
                analysis=analysis,
            )
        )
    bounds_used = _bounds_in_user_units(names, lower, upper)
    settings = _run_settings(
        strategy,
        particles,
        iterations,
        iterations_per_sample,
        seed,
        swarm,
        first,
        window,
        windows[0],
        bounds_used,
        spec,
        extended,
        time_budget,
    )
    settings["subjects"] = [label for label, _ in members]
    settings["aggregate"] = recorded if isinstance(recorded, str) else list(recorded)
    return PopulationResult(
        **_result_fields(raw, wall, windows[0], iterations_per_sample, strategy, seed),
        analysis=per_subject[0].analysis,
        variables=tuple(names),
        bounds=bounds_used,
        settings=settings,
        subjects=tuple(per_subject),
        aggregate=recorded,
    )


# -- adjustable links ---------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class AdjustableUser:
    """One user of an adjustable device: their setting and what it costs them.

    Parameters
    ----------
    label : str
        The user's name.
    height : float
        Standing height (m).
    mass : float
        Body mass (kg).
    design : Design
        The shared frame (R, θopt) with this user's L and r, the best setting within the
        adjustment ranges.
    fun : float
        Its cost on the user's window.
    own : Design
        The user's own optimum (all four variables free).
    own_fun : float
        Its cost.
    loss : float
        What the user gives up: ``fun / own_fun − 1`` (0.013 is 1.3 % more cost).
    feasible : bool
        Whether ``design`` is feasible for the user.
    """

    label: str
    height: float
    mass: float
    design: Design
    fun: float
    own: Design
    own_fun: float
    loss: float
    feasible: bool


@dataclass(frozen=True, eq=False)
class AdjustableResult:
    """What :func:`robowalk.adjustable` found: a shared frame, ranges, each user's setting.

    Parameters
    ----------
    R : float
        The shared rail radius (m).
    theta_opt_deg : float
        The shared bearing angle θopt (degrees).
    ranges : dict of str to (float, float)
        The adjustment ranges ``{"L": (lo, hi), "r": (lo, hi)}`` (m): the smallest box (by
        ``ΔL + Δr``, on the search grid) holding a setting for every user.
    users : tuple of AdjustableUser
        Each user's setting, cost and loss against their own optimum.
    tolerance : float
        The largest loss allowed (0.02: 2 %).
    achieved : float
        The largest loss of any user at the chosen settings.
    success : bool
        Whether every user is feasible within ``tolerance``. When no frame on the grid
        achieves it, the frame whose worst user loses least is returned, with the ranges
        for that loss, and ``success`` is False.
    step : float
        The grid's spacing in L and r (m): the ranges are exact to about one step.
    frames : int
        Frames (R, θopt) tried.
    evaluations : int
        Cost evaluations on the (L, r) lattices (one per user and setting); the PSOs of the
        own optima and of the frames are not counted.
    wall_time : float
        Seconds, own optima included.
    message : str
        A one-line summary.
    """

    R: float
    theta_opt_deg: float
    ranges: dict[str, tuple[float, float]]
    users: tuple[AdjustableUser, ...]
    tolerance: float
    achieved: float
    success: bool
    step: float
    frames: int
    evaluations: int
    wall_time: float
    message: str

    @property
    def widths(self) -> dict[str, float]:
        """The width of each adjustment range (m)."""
        return {k: hi - lo for k, (lo, hi) in self.ranges.items()}

    def table(self) -> dict[str, np.ndarray]:
        """Per-user columns (``pandas.DataFrame(result.table())``).

        Returns
        -------
        dict of str to numpy.ndarray
            ``label``, ``height``, ``mass``, ``L``, ``r``, ``fun``, ``own_L``, ``own_r``,
            ``own_R``, ``own_theta_opt_deg``, ``own_fun``, ``loss``, ``feasible``.
        """
        rows = [
            {
                "label": u.label,
                "height": u.height,
                "mass": u.mass,
                "L": u.design.L,
                "r": u.design.r,
                "fun": u.fun,
                "own_L": u.own.L,
                "own_r": u.own.r,
                "own_R": u.own.R,
                "own_theta_opt_deg": u.own.theta_opt_deg,
                "own_fun": u.own_fun,
                "loss": u.loss,
                "feasible": u.feasible,
            }
            for u in self.users
        ]
        return {k: np.asarray([row[k] for row in rows]) for k in rows[0]}

    def __repr__(self) -> str:
        (l_lo, l_hi), (r_lo, r_hi) = self.ranges["L"], self.ranges["r"]
        return (
            f"AdjustableResult(R={self.R:.3f} m, θopt={self.theta_opt_deg:.1f}°, "
            f"L ∈ [{l_lo:.3f}, {l_hi:.3f}] m, r ∈ [{r_lo:.3f}, {r_hi:.3f}] m, "
            f"users={len(self.users)}, worst loss={100 * self.achieved:.2f} %, "
            f"success={self.success})"
        )


def smallest_box(
    accept: np.ndarray, lv: np.ndarray, rv: np.ndarray
) -> tuple[int, int, int, int] | None:
    """The smallest box of a grid (by ``ΔL + Δr``) that holds an accepted point of each user.

    Parameters
    ----------
    accept : numpy.ndarray
        ``(k, nL, nr)`` booleans: which grid points each of ``k`` users accepts.
    lv, rv : numpy.ndarray
        ``(nL,)`` and ``(nr,)`` the grid's L and r values (increasing).

    Returns
    -------
    tuple of int or None
        ``(a, b, c, d)``: the box is ``lv[a]..lv[b]`` × ``rv[c]..rv[d]``; ``None`` when some
        user accepts no point. Ties go to the lowest ``a``, then ``b``, then ``c``.
    """
    k, nl, nr = accept.shape
    if not accept.reshape(k, -1).any(axis=1).all():
        return None
    never = nr
    best: tuple[float, tuple[int, int, int, int]] | None = None
    cols = np.arange(nr)
    for a in range(nl):
        # Which r each user accepts with L in lv[a..b], for every b ≥ a.
        seen = np.logical_or.accumulate(accept[:, a:, :], axis=1)
        idx = np.where(seen, cols, never)
        # The first accepted r at or above each c, per user and b.
        nxt = np.minimum.accumulate(idx[..., ::-1], axis=-1)[..., ::-1]
        d = nxt.max(axis=0)  # (nL − a, nr): the box's top for each (b, c)
        ok = d < never
        if not ok.any():
            continue
        top = rv[np.minimum(d, nr - 1)]
        width = np.where(ok, (lv[a:, None] - lv[a]) + (top - rv[None, :]), np.inf)
        j = int(np.argmin(width))
        b, c = divmod(j, nr)
        w = float(width[b, c])
        if best is None or w < best[0] - 1e-12:
            best = (w, (a, a + b, c, int(d[b, c])))
    return None if best is None else best[1]


def _refine_box(
    loss: np.ndarray, accept: np.ndarray, box: tuple[int, int, int, int], reach: int
) -> tuple[int, int, int, int] | None:
    """The smallest box whose edges lie within ``reach`` points of ``box``'s (prefix sums).

    ``loss``, ``accept`` are ``(k, nL, nr)`` on a fine lattice; ties go to the lower mean
    of the users' best losses in the box.
    """
    k, nl, nr = accept.shape
    a0, b0, c0, d0 = box
    lo_l = np.arange(max(a0 - reach, 0), min(a0 + reach, nl - 1) + 1)
    hi_l = np.arange(max(b0 - reach, 0), min(b0 + reach, nl - 1) + 1)
    lo_r = np.arange(max(c0 - reach, 0), min(c0 + reach, nr - 1) + 1)
    hi_r = np.arange(max(d0 - reach, 0), min(d0 + reach, nr - 1) + 1)
    s = np.zeros((k, nl + 1, nr + 1), dtype=np.int32)
    s[:, 1:, 1:] = accept.cumsum(axis=1).cumsum(axis=2)
    a, b, c, d = np.ix_(lo_l, hi_l, lo_r, hi_r)
    count = s[:, b + 1, d + 1] - s[:, a, d + 1] - s[:, b + 1, c] + s[:, a, c]
    ok = (count > 0).all(axis=0) & (a <= b) & (c <= d)
    if not ok.any():
        return None
    width = np.where(ok, (b - a) + (d - c), np.iinfo(np.int64).max)
    best = np.argwhere(width == width.min())
    choice = None
    for ia, ib, ic, id_ in best[:64]:
        bx = (int(lo_l[ia]), int(hi_l[ib]), int(lo_r[ic]), int(hi_r[id_]))
        inside = np.where(
            accept[:, bx[0] : bx[1] + 1, bx[2] : bx[3] + 1],
            loss[:, bx[0] : bx[1] + 1, bx[2] : bx[3] + 1],
            np.inf,
        )
        mean = float(inside.reshape(k, -1).min(axis=1).mean())
        if choice is None or mean < choice[0]:
            choice = (mean, bx)
    assert choice is not None
    return choice[1]


@dataclass
class _Lattice:
    """Every user's cost on one frame's (L, r) lattice (``inf``: infeasible or not scored)."""

    frame: int
    lv: np.ndarray
    rv: np.ndarray
    cost: np.ndarray
    evaluations: int


def _lattice(
    members: list[tuple[str, AugmentedModel]],
    windows: list[list[int]],
    spec: Mapping[str, Any],
    frame: tuple[float, float],
    f: int,
    own_fun: np.ndarray,
    limits: tuple[float, float, float, float],
    cell: float,
    factor: int,
    screen: float,
) -> _Lattice:
    """A coarse lattice (spacing ``cell``), refined ``factor`` times in the cells with a
    corner within ``screen`` of the user's own optimum, and in their neighbours."""
    big_r, th = frame
    l_lo, l_hi, r_lo, r_hi = limits
    nl = math.floor((l_hi - l_lo) / cell + 1e-9) + 1
    nr = math.floor((r_hi - r_lo) / cell + 1e-9) + 1
    k = len(members)
    step = cell / factor
    fl, fr = (nl - 1) * factor + 1, (nr - 1) * factor + 1
    lv, rv = l_lo + step * np.arange(fl), r_lo + step * np.arange(fr)
    cost = np.full((k, fl, fr), np.inf)
    evaluations = 0

    def evaluate(i: int, il: np.ndarray, ir: np.ndarray) -> np.ndarray:
        nonlocal evaluations
        x = np.column_stack([lv[il], rv[ir], np.full(il.size, big_r), np.full(il.size, th)])
        ev = members[i][1]._core.evaluate(np.ascontiguousarray(x), windows[i], spec)
        evaluations += il.size
        c = np.where(ev["violation"] == 0.0, ev["cost"], np.inf)
        cost[i, il, ir] = c
        return c

    corners = np.meshgrid(np.arange(nl) * factor, np.arange(nr) * factor, indexing="ij")
    ci, cj = corners[0].ravel(), corners[1].ravel()
    offsets = np.arange(factor + 1)
    for i in range(k):
        good = (evaluate(i, ci, cj) <= (1 + screen) * own_fun[i]).reshape(nl, nr)
        # Cells with a good corner, grown by one cell: refined on the fine lattice.
        cells = good[:-1, :-1] | good[1:, :-1] | good[:-1, 1:] | good[1:, 1:]
        grow = cells.copy()
        grow[1:] |= cells[:-1]
        grow[:-1] |= cells[1:]
        grow[:, 1:] |= cells[:, :-1]
        grow[:, :-1] |= cells[:, 1:]
        a_idx, c_idx = np.nonzero(grow)
        if a_idx.size == 0:
            continue
        il = np.broadcast_to(
            a_idx[:, None, None] * factor + offsets[None, :, None],
            (a_idx.size, factor + 1, factor + 1),
        )
        ir = np.broadcast_to(
            c_idx[:, None, None] * factor + offsets[None, None, :],
            (a_idx.size, factor + 1, factor + 1),
        )
        pts = np.unique(np.column_stack([il.ravel(), ir.ravel()]), axis=0)
        pts = pts[(pts[:, 0] % factor != 0) | (pts[:, 1] % factor != 0)]  # corners are done
        evaluate(i, pts[:, 0], pts[:, 1])
    return _Lattice(frame=f, lv=lv, rv=rv, cost=cost, evaluations=evaluations)


def _box_on(
    lat: _Lattice, own_fun: np.ndarray, tol: float, factor: int
) -> tuple[float, float, tuple[int, int, int, int], np.ndarray, np.ndarray] | None:
    """The smallest box on a lattice: ``(width, mean loss, box, loss, accept)``."""
    k = lat.cost.shape[0]
    loss = lat.cost / own_fun[:, None, None] - 1.0
    accept = loss <= tol
    if not accept.reshape(k, -1).any(axis=1).all():
        return None
    nl, nr = (lat.lv.size - 1) // factor + 1, (lat.rv.size - 1) // factor + 1
    # Cells that hold an accepted point of a user: the box on cells, then edges refined.
    cell_accept = np.zeros((k, nl - 1, nr - 1), dtype=bool)
    ui, pi, pj = np.nonzero(accept)
    cell_accept[ui, np.minimum(pi // factor, nl - 2), np.minimum(pj // factor, nr - 2)] = True
    coarse = smallest_box(cell_accept, lat.lv[::factor][:-1], lat.rv[::factor][:-1])
    if coarse is None:
        return None
    a, b, c, d = coarse
    box = _refine_box(
        loss, accept, (a * factor, (b + 1) * factor, c * factor, (d + 1) * factor), 2 * factor
    )
    if box is None:
        return None
    a, b, c, d = box
    inside = np.where(accept[:, a : b + 1, c : d + 1], loss[:, a : b + 1, c : d + 1], np.inf)
    width = float((lat.lv[b] - lat.lv[a]) + (lat.rv[d] - lat.rv[c]))
    return width, float(inside.reshape(k, -1).min(axis=1).mean()), box, loss, accept


def adjustable(
    subjects: Any = None,
    *,
    tolerance: float = 0.02,
    step: float = 0.0005,
    cell: float = 0.005,
    frames: int = 5,
    refine: int = 2,
    strategy: str = "hmil",
    p: float = 0.33,
    window: str | ArrayLike = "SSP_L",
    bounds: Mapping[str, tuple[float, float]] | None = None,
    weights: Mapping[str, float] | tuple[float, ...] | None = None,
    constraints: Mapping[str, Any] | None = None,
    device: Device | None = None,
    attachment: Attachment | None = None,
    contact: str = "dynamics",
    particles: int = 500,
    iterations: int = 150,
    inner_particles: int = 200,
    inner_iterations: int = 60,
    seed: int = 0,
) -> AdjustableResult:
    """Designs a device with a shared frame and per-user link lengths (docs/model.md §17).

    The frame (R, θopt) is built once; each user sets L and r within adjustment ranges.
    The search:

    1. each user's **own optimum** (:func:`robowalk.optimize`, all four variables free);
    2. the **frames**: a ``frames × frames`` grid of (R, θopt) over the bounds plus each
       user's own optimal frame; at each, every user's best (L, r) with the frame held
       (a small PSO in the core), and the frame's need: its worst user's loss;
    3. the **ranges**, at the ``refine`` frames of least need: each user's cost on a
       lattice of (L, r) spaced ``cell`` over the bounds, refined to ``step`` in the
       cells near their good settings. A user accepts a setting that is feasible and
       costs at most ``1 + tolerance`` times their own optimum (the best of every search
       above). The smallest box ``[L] × [r]`` (by ``ΔL + Δr``) holding an accepted
       setting of every user is found on the cells, then its edges are moved on the fine
       lattice (within two cells). The frame with the smallest box wins (ties: the lower
       mean loss); each user's setting is their cheapest accepted one in the box.

    When no frame keeps every user within ``tolerance``, the frame of least need is
    returned with the ranges for that need, and ``success`` is False.

    The optima of robowalk's costs lie on active constraints (the reach ``L + r``, LL₁),
    where the cost climbs steeply (about 2 % per mm of ``L + r`` on the bundled walk): the
    settings within 2 % form thin bands, hence the fine lattice.

    Parameters
    ----------
    subjects : sequence, optional
        The users, as :func:`robowalk.optimize`'s ``subjects`` (default: every row of
        the shipped ANSUR II table, :func:`robowalk.population` with percentiles 5, 25,
        50, 75, 95 of both sexes: from the 5th-percentile woman to the 95th-percentile
        man).
    tolerance : float, default 0.02
        The largest loss against a user's own optimum (0.02: 2 %).
    step : float, default 0.0005
        The fine lattice's spacing in L and r (m): the ranges are exact to about a step.
    cell : float, default 0.005
        The coarse lattice's spacing (m), 1 to 50 times ``step``.
    frames : int, default 5
        Grid points per frame variable (R, θopt) across their bounds.
    refine : int, default 2
        Frames searched for ranges.
    strategy : {"hmil", "whole-gait"}, default "hmil"
        The cost (J₃ or J₂ over the window).
    p, window, bounds, weights, constraints, device, attachment, contact : optional
        As :func:`robowalk.optimize` (the same for every user).
    particles, iterations, seed : int
        The PSO of each user's own optimum (and the seed of the frames' PSOs).
    inner_particles, inner_iterations : int
        The PSO of a user's (L, r) at a frame.

    Returns
    -------
    AdjustableResult
        The frame, the ranges, each user's setting and loss.

    Raises
    ------
    ConfigError
        Bad subjects, tolerance, step, cell, frames, refine or strategy, or any setting
        :func:`robowalk.optimize` refuses.
    InfeasibleDesignError
        No feasible design for some user.
    """
    from robowalk.optimize import optimize
    from robowalk.scaling import population

    start = time.perf_counter()
    if not isinstance(strategy, str) or strategy not in ("hmil", "whole-gait"):
        raise ConfigError(f"strategy = {strategy!r}: expected 'hmil' or 'whole-gait'")
    tol = _number(tolerance, "tolerance", positive=False)
    h = _number(step, "step", positive=True)
    big = _number(cell, "cell", positive=True)
    factor = round(big / h)
    if factor < 1 or abs(factor * h - big) > 1e-9 * big or factor > 50:
        raise ConfigError(f"cell = {cell} m must be 1 to 50 times step = {step} m")
    for name, value in (("frames", frames), ("refine", refine)):
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 1:
            raise ConfigError(f"{name} = {value!r} must be an integer ≥ 1")
    if subjects is None:
        subjects = population(percentiles=(5, 25, 50, 75, 95))
    members = population_subjects(subjects, p, device, attachment, contact)
    _, lower, upper = bounds_arrays(bounds, False, members[0][1].device)
    (l_lo, r_lo, big_r_lo, th_lo), (l_hi, r_hi, big_r_hi, th_hi) = lower, upper
    if ((l_hi - l_lo) / h + 1) * ((r_hi - r_lo) / h + 1) * len(members) > 5e7:
        raise ConfigError(f"step = {h} m makes too fine a lattice for {len(members)} users")
    common: dict[str, Any] = {"strategy": strategy, "window": window, "weights": weights}
    common["constraints"] = constraints
    own = [
        optimize(
            aug, particles=particles, iterations=iterations, seed=seed, bounds=bounds, **common
        )
        for _, aug in members
    ]
    own_fun = np.array([o.fun if o.success else math.inf for o in own])
    own_design = [o.x for o in own]
    frame_list = sorted(
        {
            (float(big_r), float(th))
            for big_r in np.linspace(big_r_lo, big_r_hi, frames)
            for th in np.linspace(th_lo, th_hi, frames)
        }
        | {(o.x.R, o.x.theta_opt) for o in own}
    )
    # Every user's best (L, r) at every frame (the frame held to within 1e-9).
    at_frame = np.full((len(members), len(frame_list)), math.inf)
    for f, (big_r, th) in enumerate(frame_list):
        held = {
            **(bounds or {}),
            "R": (big_r, big_r + 1e-9),
            "theta_opt_deg": (math.degrees(th), math.degrees(th) + 1e-7),
        }
        for i, (_, aug) in enumerate(members):
            r = optimize(
                aug,
                particles=inner_particles,
                iterations=inner_iterations,
                seed=seed,
                bounds=held,
                **common,
            )
            if r.success:
                at_frame[i, f] = r.fun
                if r.fun < own_fun[i]:
                    own_fun[i], own_design[i] = r.fun, r.x
    if not np.all(np.isfinite(own_fun)):
        bad = [members[i][0] for i in np.flatnonzero(~np.isfinite(own_fun))]
        raise InfeasibleDesignError(f"no feasible design found for {', '.join(bad)}")
    need = (at_frame / own_fun[:, None] - 1.0).max(axis=0)
    spec = cost_spec(STRATEGIES[strategy], weights, constraints)
    windows = [aug.window(window).tolist() for _, aug in members]
    limits = (l_lo, l_hi, r_lo, r_hi)
    # Cells whose corners come within this of a user's own optimum are refined.
    screen = max(0.25, 10 * tol)
    lattices = [
        _lattice(
            members,
            windows,
            spec,
            frame_list[f],
            int(f),
            own_fun,
            limits,
            big,
            factor,
            screen,
        )
        for f in np.argsort(need, kind="stable")[: int(refine)]
    ]
    # The lattices may hold a user's best design yet.
    for lat in lattices:
        for i in range(len(members)):
            j = int(np.argmin(lat.cost[i]))
            if lat.cost[i].flat[j] < own_fun[i]:
                own_fun[i] = lat.cost[i].flat[j]
                jl, jr = np.unravel_index(j, lat.cost[i].shape)
                big_r, th = frame_list[lat.frame]
                own_design[i] = Design.from_vector([lat.lv[jl], lat.rv[jr], big_r, th])
    lattice_need = [
        float((lat.cost.reshape(len(members), -1).min(axis=1) / own_fun - 1.0).max())
        for lat in lattices
    ]
    success = min(lattice_need) <= tol
    t = tol if success else min(lattice_need) * (1 + 1e-12) + 1e-15
    boxes = []
    for lat, lat_need in zip(lattices, lattice_need, strict=True):
        if lat_need > t:
            continue
        found = _box_on(lat, own_fun, t, factor)
        if found is not None:
            boxes.append((found, lat))
    if not boxes:
        raise InfeasibleDesignError(
            f"no (L, r) lattice setting within {100 * t:g} % for every user at the best "
            f"frames; try a finer step (now {h} m)"
        )
    (_, _, (a, b, c, d), loss, accept), lat = min(boxes, key=lambda x: x[0][:2])
    big_r, th = frame_list[lat.frame]
    users = []
    for i, (label, aug) in enumerate(members):
        inside = np.where(accept[i, a : b + 1, c : d + 1], loss[i, a : b + 1, c : d + 1], np.inf)
        jl, jr = np.unravel_index(int(np.argmin(inside)), inside.shape)
        il, ir = a + int(jl), c + int(jr)
        users.append(
            AdjustableUser(
                label=label,
                height=_height(aug),
                mass=float(aug.model.total_mass),
                design=Design.from_vector([lat.lv[il], lat.rv[ir], big_r, th]),
                fun=float(lat.cost[i, il, ir]),
                own=own_design[i],
                own_fun=float(own_fun[i]),
                loss=float(loss[i, il, ir]),
                feasible=bool(np.isfinite(loss[i, il, ir])),
            )
        )
    achieved = max(u.loss for u in users)
    ranges = {"L": (float(lat.lv[a]), float(lat.lv[b])), "r": (float(lat.rv[c]), float(lat.rv[d]))}
    message = (
        f"every user feasible within {100 * tol:g} % of their own optimum (worst "
        f"{100 * achieved:.2f} %)"
        if success
        else f"no frame keeps every user within {100 * tol:g} % of their own optimum: the "
        f"best found leaves its worst user {100 * achieved:.2f} % above"
    )
    return AdjustableResult(
        R=float(big_r),
        theta_opt_deg=math.degrees(th),
        ranges=ranges,
        users=tuple(users),
        tolerance=tol,
        achieved=float(achieved),
        success=bool(success),
        step=h,
        frames=len(frame_list),
        evaluations=sum(x.evaluations for x in lattices),
        wall_time=time.perf_counter() - start,
        message=message,
    )


def _number(value: Any, name: str, *, positive: bool) -> float:
    v = (
        float(value)
        if isinstance(value, (int, float, np.floating)) and not isinstance(value, bool)
        else math.nan
    )
    if not math.isfinite(v) or v < 0 or (positive and v == 0):
        raise ConfigError(
            f"{name} = {value!r} must be a finite number {'>' if positive else '≥'} 0"
        )
    return v


def _height(aug: AugmentedModel) -> float:
    """The subject's standing height (m): the planar model's, NaN for a 3D user (whose
    height robowalk does not compute)."""
    model = aug.model
    return float(model.height) if isinstance(model, HumanModel) else float("nan")
