"""Design optimization: the paper's three strategies on a deterministic parallel PSO
(docs/model.md §9–11), and their comparison (the paper's Table 6).

>>> res = robowalk.optimize(model, gait, strategy="hmil", seed=0)     # doctest: +SKIP
>>> res.x, res.fun, res.nfev, res.wall_time                          # doctest: +SKIP

Strategies: ``"per-sample"`` (1: J₁ at each sample, warm-started swarm), ``"whole-gait"``
(2: J₂ over the window) and ``"hmil"`` (3: J₃, the human model in the loop). The same
seed gives bit-identical results on any number of threads (``RAYON_NUM_THREADS``).
"""

from __future__ import annotations

import math
import os
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike

from robowalk import _core
from robowalk._arrays import read_only_fields
from robowalk.analysis import Analysis, analyze
from robowalk.augmented import AugmentedModel, cost_spec
from robowalk.design import Attachment, Design, Device, bounds_arrays
from robowalk.errors import ConfigError, InfeasibleDesignError, real_number
from robowalk.gait import Gait
from robowalk.model import HumanModel

if TYPE_CHECKING:
    from robowalk.exact_model import ExactModel

__all__ = [
    "STRATEGIES",
    "Basin",
    "Comparison",
    "IntermediateResult",
    "OptimizeResult",
    "PerSampleResult",
    "compare",
    "optimize",
]

#: Strategy names, in the paper's order, with their cost.
STRATEGIES = {"per-sample": "force_torque", "whole-gait": "force_torque", "hmil": "hmil"}
#: Largest swarm accepted, and most PSO iterations (in total for strategy 1): the core's
#: limits, which it enforces.
MAX_PARTICLES: int = _core.MAX_PARTICLES
MAX_ITERATIONS: int = _core.MAX_ITERATIONS
#: The swarm's defaults (docs/model.md §10): the search :func:`robowalk.optimize` runs unless told
#: otherwise. ``swarms`` independent swarms share the particles, ``topology`` says whom
#: a particle follows (``"global"``: its swarm's best; ``"ring"``: its neighbours'),
#: ``merge_after`` the iteration after which the swarms merge into one (``None``: never),
#: ``polish`` the budget (evaluations, in all) of the constrained pattern search from
#: each basin's best design (it also walks along active constraints).
#: The paper's plain global-best PSO is :data:`~robowalk.optimize.PAPER_SWARM`.
SWARM_DEFAULTS: dict[str, Any] = {
    "swarms": 8,
    "topology": "global",
    "polish": 10000,
    "merge_after": None,
}
#: Strategy 1's swarms unless told otherwise: one swarm in a ring
#: (:data:`~robowalk.optimize.PER_SAMPLE_TOPOLOGY`), whose local bests keep the basins
#: apart along the stance, then the refinement of docs/model.md §11 (the optima shared
#: among the samples, the two best on the window polished on their own sample, with
#: :data:`~robowalk.optimize.PER_SAMPLE_POLISH` evaluations): its representative is within
#: 0.1 % of the best known for each of seeds 0–99 and 100–299 (4 global swarms, the
#: former default, unrefined: 59 of 0–99; benches/README.md, "Hit rate").
PER_SAMPLE_SWARMS: int = 1
#: Strategy 1's topology unless told otherwise (see :data:`~robowalk.optimize.PER_SAMPLE_SWARMS`).
PER_SAMPLE_TOPOLOGY: str = "ring"
#: Strategy 1's polish unless told otherwise: evaluations, in all, of the polish of its
#: two best per-sample optima (0: no refinement, the paper's strategy 1).
PER_SAMPLE_POLISH: int = 16000
#: The paper's plain global-best PSO (one swarm, no merge, no polish).
PAPER_SWARM: dict[str, Any] = {"swarms": 1, "topology": "global", "polish": 0, "merge_after": None}
#: Status codes of :class:`OptimizeResult` (scipy's ``99``: the callback stopped it).
STATUS = {"iterations": 0, "stalled": 1, "time_budget": 2, "callback": 99}


@dataclass(frozen=True)
class Basin:
    """A basin the search saw: swarm bests that ended close together.

    Parameters
    ----------
    x : Design
        The best design found in it.
    fun : float
        Its cost.
    violation : float
        Its constraint violation (0 = feasible).
    swarms : int
        How many swarms ended in it (strategy 1: how many per-sample optima).
    """

    x: Design
    fun: float
    violation: float
    swarms: int


@dataclass(frozen=True)
class IntermediateResult:
    """What :func:`robowalk.optimize`'s ``callback`` sees after every iteration (scipy's form).

    Parameters
    ----------
    x : Design
        The best design so far.
    fun : float
        Its cost.
    violation : float
        Its constraint violation (0 = feasible).
    nit : int
        Iterations done.
    nfev : int
        Cost evaluations so far.
    total : int
        Iterations planned.
    """

    x: Design
    fun: float
    violation: float
    nit: int
    nfev: int
    total: int


@dataclass(frozen=True, eq=False)
class PerSampleResult:
    """Strategy 1's outputs: an optimum per window sample (paper Figure 14).

    Its arrays are read-only.

    Parameters
    ----------
    optima : numpy.ndarray
        ``(n, d)`` design vectors (m; θopt in degrees) per window sample.
    optima_cost, optima_violation : numpy.ndarray
        ``(n,)`` J₁ and violation at each sample.
    mean : Design
        The mean of the optima.
    mean_cost, mean_violation : float
        The mean's J₂ score: its cost and violation over the window.
    representative : int
        Window position of the optimum best over the whole window (Deb's rules on
        violation, J₂).
    spread : numpy.ndarray
        ``(d,)`` std of each variable over the optima (m; θopt in degrees).
    """

    optima: np.ndarray
    optima_cost: np.ndarray
    optima_violation: np.ndarray
    mean: Design
    mean_cost: float
    mean_violation: float
    representative: int
    spread: np.ndarray

    def __post_init__(self) -> None:
        read_only_fields(self)


@dataclass(frozen=True, eq=False)
class OptimizeResult:
    """The outcome of :func:`~robowalk.optimize`, in scipy.optimize's idiom.

    Parameters
    ----------
    x : Design
        The best design.
    fun : float
        Its cost on the strategy's window cost (J₂ or J₃).
    violation : float
        Its constraint violation (0 = feasible).
    success : bool
        Whether it is feasible.
    terms : dict of str to float
        RMS of each cost term over the window (N, N·m): ``rms_fx``, ``rms_tm_stance``,
        ``rms_knee``, ``rms_tm_left``, ``rms_tm_right``.
    history : dict of str to numpy.ndarray
        Per iteration, the best design's evaluation (each of
        ``_core.EVALUATION_FIELDS``: ``cost``, ``violation``, the sums of squares of
        each term, the sample counts) and its design vector ``x`` (``(k, d)``, θopt in
        degrees) (paper Figures 14, 16, 18); strategy 1 adds ``sample``, the gait
        sample of each iteration. Its arrays are read-only.
    nfev : int
        Cost evaluations.
    nit : int
        PSO iterations.
    wall_time : float
        The optimizer's time (s).
    message : str
        Why the search stopped, and whether the best design is feasible.
    status : int
        Why it stopped: 0 all iterations done, 1 stalled, 2 time budget used up, 99 the
        callback raised ``StopIteration`` (see :data:`~robowalk.optimize.STATUS`).
    basins : tuple of Basin
        What the search saw, best first: the swarms' bests clustered by design distance,
        with how many swarms ended in each (strategy 1: its per-sample optima, scored on
        the window). One basin holding every swarm: a certain answer; several: a run
        that could have ended elsewhere.
    strategy : str
        ``"hmil"``, ``"whole-gait"`` or ``"per-sample"``.
    seed : int
        The PSO's seed.
    analysis : Analysis
        The best design's per-sample series over the window.
    per_sample : PerSampleResult, optional
        Strategy 1's extra outputs (``None`` for the other strategies).
    variables : tuple of str, optional
        The design variables, in the design vector's order.
    bounds : dict of str to (float, float), optional
        The search box used, by variable (θopt in degrees).
    settings : dict of str to Any, optional
        The run's settings, as recorded in ``result.json``.
    """

    x: Design
    fun: float
    violation: float
    success: bool
    terms: dict[str, float]
    history: dict[str, np.ndarray]
    nfev: int
    nit: int
    wall_time: float
    message: str
    status: int
    basins: tuple[Basin, ...]
    strategy: str
    seed: int
    analysis: Analysis
    per_sample: PerSampleResult | None = None
    variables: tuple[str, ...] = field(default=())
    bounds: dict[str, tuple[float, float]] = field(default_factory=dict)
    settings: dict[str, Any] = field(default_factory=dict)

    def save(
        self,
        directory: str | os.PathLike[str],
        *,
        settings: Mapping[str, Any] | None = None,
        force: bool = False,
    ) -> Path:
        """Writes the result into a results folder, atomically (all or nothing).

        The folder receives ``result.json`` (the best design, LL₁/LL₂, cost, violation,
        RMS terms, evaluations, wall time, seed, settings, summary), ``history.csv``,
        ``optima.csv`` (per-sample strategy only) and the best design's analysis files
        (see :meth:`Analysis.save`). It may replace only a results folder robowalk wrote.

        Parameters
        ----------
        directory : str or os.PathLike
            The results folder.
        settings : mapping, optional
            Extra settings to record in ``result.json``.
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
        from robowalk.io.atomic import results_directory
        from robowalk.results import write_result_files

        with results_directory(directory, force=force) as tmp:
            write_result_files(tmp, self, settings)
        return Path(directory)

    def __post_init__(self) -> None:
        read_only_fields(self)

    def __repr__(self) -> str:
        return (
            f"OptimizeResult(strategy={self.strategy!r}, x=Design({self.x}), fun={self.fun:.6g}, "
            f"violation={self.violation:.3g}, nfev={self.nfev}, nit={self.nit}, "
            f"wall_time={self.wall_time:.3f} s, message={self.message!r})"
        )


def optimize(
    model: HumanModel | AugmentedModel | None = None,
    gait: Gait | None = None,
    *,
    subjects: Sequence[Any] | None = None,
    aggregate: str | ArrayLike = "mean",
    strategy: str = "hmil",
    particles: int = 500,
    iterations: int = 80,
    seed: int = 0,
    swarms: int | None = None,
    topology: str | None = None,
    polish: int | None = None,
    merge_after: int | None = None,
    bounds: Mapping[str, tuple[float, float]] | None = None,
    weights: Mapping[str, float] | tuple[float, ...] | None = None,
    p: float = 0.33,
    window: str | ArrayLike = "SSP_L",
    progress: bool = False,
    callback: Callable[[IntermediateResult], Any] | None = None,
    iterations_per_sample: int = 20,
    constraints: Mapping[str, Any] | None = None,
    extended: bool = False,
    device: Device | None = None,
    attachment: Attachment | None = None,
    contact: str = "dynamics",
    inertia: float = 0.7298,
    cognitive: float = 1.49618,
    social: float = 1.49618,
    velocity_clamp: float = 0.2,
    initial_velocity: float = 0.1,
    time_budget: float | None = None,
    stall_iterations: int | None = None,
    stall_tolerance: float = 1e-9,
) -> OptimizeResult:
    """Searches the design space with one of the paper's strategies.

    Every argument after ``gait`` is keyword-only; the swarm's settings are all here
    (docs/model.md §10). Give either ``model`` (and ``gait``) for one user or
    ``subjects`` for one design shared by several (docs/model.md §17).

    Parameters
    ----------
    model : HumanModel or AugmentedModel
        The user (or an :class:`AugmentedModel`, with ``gait`` ``None``); required
        unless ``subjects`` is given.
    gait : Gait, optional
        The walk (default: the bundled walk; ignored when ``model`` is an
        AugmentedModel).
    subjects : sequence of (HumanModel, Gait), optional
        The population design: ``(model, gait)`` pairs (a ``gait`` of ``None`` is the
        bundled walk), :class:`~robowalk.Subject` objects from
        :func:`robowalk.population`, or :class:`AugmentedModel` objects. One design is
        scored over every subject's ``window`` (each resolved on that subject's gait), and
        is feasible only if feasible for every subject; ``p``, ``device``, ``attachment``
        and ``contact`` apply to each. The result is a
        :class:`~robowalk.population_design.PopulationResult` with per-subject metrics.
        With one subject it equals ``optimize(model, gait, ...)`` bit for bit.
    aggregate : {"mean", "worst"} or array_like of float, default "mean"
        With ``subjects``: the population's cost from the subjects' — their mean, their
        largest, or a weighted mean with one finite weight ≥ 0 per subject (normalized to
        sum 1; a zero weight keeps the subject in the constraints only).
    strategy : {"hmil", "whole-gait", "per-sample"}, default "hmil"
        The paper's strategy 3, 2 or 1 (see :data:`~robowalk.optimize.STRATEGIES`).
    particles : int, default 500
        Particles in all (shared by the swarms; strategy 1: at each window sample).
    iterations : int, default 80
        PSO iterations (strategy 1: its iterations are ``iterations_per_sample`` at
        each window sample). The default search runs them in 8 independent swarms, then
        polishes each basin's best (the paper ran 100 in one swarm, no polish).
    seed : int, default 0
        The PSO's seed; the same seed gives the same result on any thread count.
    swarms : int, optional
        Independent swarms the particles are split into (default:
        :data:`~robowalk.optimize.SWARM_DEFAULTS`; strategy 1:
        :data:`~robowalk.optimize.PER_SAMPLE_SWARMS`; 1 is the paper's single swarm).
    topology : {"global", "ring"}, optional
        Whom a particle follows: its swarm's best or its ring neighbours' (default:
        :data:`~robowalk.optimize.SWARM_DEFAULTS`; strategy 1:
        :data:`~robowalk.optimize.PER_SAMPLE_TOPOLOGY`).
    polish : int, optional
        Evaluations, in all, of the constrained pattern search from the best design of
        each basin after the swarm (docs/model.md §10; 0: none; default:
        :data:`~robowalk.optimize.SWARM_DEFAULTS`). Strategy 1: of the polish of its two
        per-sample optima best on the window, each on its own sample, after the optima
        are shared among the samples (docs/model.md §11; 0: neither, the paper's
        strategy 1; default :data:`~robowalk.optimize.PER_SAMPLE_POLISH`).
    merge_after : int, optional
        The iteration after which the swarms merge into one that follows the overall
        best (default: :data:`~robowalk.optimize.SWARM_DEFAULTS`: never; ``-1``:
        never).
    bounds : mapping of str to (float, float), optional
        Overrides of the search box by variable: ``L``, ``r``, ``R`` (m),
        ``theta_opt_deg`` (degrees); with ``extended``, also ``o_dx``, ``o_dy``,
        ``e_dx`` (m).
    weights : mapping of str to float or tuple of float, optional
        Cost weights (see :func:`robowalk.augmented.cost_spec`).
    p : float, default 0.33
        Fraction of body weight the seat carries in single support.
    window : str or array_like, default "SSP_L"
        The optimization window (default: every left single-support sample).
    progress : bool, default False
        Show a progress bar (the command line does). Ctrl-C stops cleanly.
    callback : callable, optional
        ``callback(intermediate_result)``, called after every iteration with an
        :class:`~robowalk.optimize.IntermediateResult` (``x``, ``fun``, ``violation``, ``nit``,
        ``nfev``); raising ``StopIteration`` ends the run with the best design so far
        (``status`` 99), any other exception propagates.
    iterations_per_sample : int, default 20
        Strategy 1's iterations at each window sample.
    constraints : mapping of str to bool or float, optional
        Overrides of the constraints (see :func:`robowalk.augmented.cost_spec`).
    extended : bool, default False
        Also optimize the attachment points (docs/model.md §12).
    device : Device, optional
        The device settings (ignored when ``model`` is an AugmentedModel).
    attachment : Attachment, optional
        Where O and E sit (ignored when ``model`` is an AugmentedModel).
    contact : {"dynamics", "measured"}, default "dynamics"
        The baseline without the robot (see :func:`robowalk.analyze`); ignored when
        ``model`` is an AugmentedModel.
    inertia, cognitive, social : float
        The PSO's inertia weight and acceleration coefficients (defaults 0.7298,
        1.49618, 1.49618).
    velocity_clamp, initial_velocity : float
        The velocity clamp and the initial velocities' range, as fractions of each
        variable's range (defaults 0.2, 0.1).
    time_budget : float, optional
        Stop after this many seconds (s).
    stall_iterations : int, optional
        Stop after this many iterations without improvement.
    stall_tolerance : float, default 1e-9
        The relative improvement below which an iteration counts as none.

    Returns
    -------
    OptimizeResult
        The best design, its cost and violation, the basins seen, the history and the
        best design's analysis.

    Raises
    ------
    ConfigError
        An invalid setting (strategy, counts, seed, bounds, weights, constraints,
        progress, callback, PSO settings), or too many iterations in total.
    InfeasibleDesignError
        No design within the bounds reaches the user's feet at any window sample.
    KeyboardInterrupt
        Ctrl-C.
    """
    if subjects is None and model is None:
        raise ConfigError("optimize needs a model (or subjects=[(model, gait), ...])")
    if subjects is not None and (model is not None or gait is not None):
        raise ConfigError("give either model (and gait) or subjects=, not both")
    if subjects is None and not (isinstance(aggregate, str) and aggregate == "mean"):
        raise ConfigError("aggregate= goes with subjects=[(model, gait), ...]")
    if not isinstance(strategy, str) or strategy not in STRATEGIES:
        raise ConfigError(f"strategy {strategy!r}: expected one of {', '.join(STRATEGIES)}")
    _check_count("particles", particles, MAX_PARTICLES)
    _check_count("iterations", iterations, MAX_ITERATIONS)
    _check_count("iterations_per_sample", iterations_per_sample, MAX_ITERATIONS)
    if not isinstance(progress, (bool, np.bool_)):
        raise ConfigError(
            f"progress = {progress!r}: expected True or False (a function goes to callback=)"
        )
    if callback is not None and not callable(callback):
        raise ConfigError(f"callback = {callback!r}: expected a callable or None")
    swarm = _swarm_settings(swarms, topology, polish, merge_after, particles)
    if strategy == "per-sample":
        if swarms is None:
            swarm["swarms"] = min(PER_SAMPLE_SWARMS, int(particles))
        if topology is None:
            swarm["topology"] = PER_SAMPLE_TOPOLOGY
        if polish is None:
            swarm["polish"] = PER_SAMPLE_POLISH
    coefficients = {
        "inertia": inertia,
        "cognitive": cognitive,
        "social": social,
        "velocity_clamp": velocity_clamp,
        "initial_velocity": initial_velocity,
        "stall_tolerance": stall_tolerance,
    }
    if subjects is not None:
        from robowalk.population_design import optimize_subjects

        return optimize_subjects(
            subjects,
            aggregate=aggregate,
            strategy=strategy,
            particles=particles,
            iterations=iterations,
            seed=seed,
            swarm=swarm,
            pso=coefficients,
            bounds=bounds,
            weights=weights,
            p=p,
            window=window,
            progress=progress,
            callback=callback,
            iterations_per_sample=iterations_per_sample,
            constraints=constraints,
            extended=extended,
            device=device,
            attachment=attachment,
            contact=contact,
            time_budget=time_budget,
            stall_iterations=stall_iterations,
        )
    assert model is not None
    aug = AugmentedModel.of(model, gait, p, device, attachment, contact)
    names, lower, upper = bounds_arrays(bounds, bool(extended), aug.device)
    idx = aug.window(window)
    spec = cost_spec(STRATEGIES[strategy], weights, constraints)
    settings = _pso_settings(
        particles, iterations, seed, {**swarm, **coefficients}, time_budget, stall_iterations
    )
    if not extended:
        _check_reachable_box(aug, idx, names, lower, upper)
    total = iterations_per_sample * idx.size if strategy == "per-sample" else iterations
    if total > MAX_ITERATIONS:
        raise ConfigError(
            f"iterations_per_sample = {iterations_per_sample} × {idx.size} window samples = "
            f"{total} iterations; at most {MAX_ITERATIONS}"
        )
    start = time.perf_counter()
    with _ProgressReporter(bool(progress), callback, total, strategy) as report:
        raw = aug._core.optimize(
            strategy, idx.tolist(), (lower, upper), spec, settings, iterations_per_sample, report
        )
    wall = time.perf_counter() - start
    best = Design.from_vector(raw["x"])
    try:
        analysis = analyze(
            aug,
            design=best,
            window=idx,
            objective=STRATEGIES[strategy],
            weights=weights,
            constraints=constraints,
        )
    except InfeasibleDesignError as e:
        raise InfeasibleDesignError(
            f"no design within the bounds reaches the user's feet at any window sample: the "
            f"best one found by {strategy!r}: {e}",
            sample=e.sample,
            time=e.time,
            reason=e.reason,
        ) from None
    return OptimizeResult(
        **_result_fields(raw, wall, idx, iterations_per_sample, strategy, seed),
        analysis=analysis,
        variables=tuple(names),
        bounds=_bounds_in_user_units(names, lower, upper),
        settings=_run_settings(
            strategy,
            particles,
            iterations,
            iterations_per_sample,
            seed,
            swarm,
            aug,
            window,
            idx,
            _bounds_in_user_units(names, lower, upper),
            spec,
            extended,
            time_budget,
        ),
    )


def _result_fields(
    raw: Mapping[str, Any],
    wall: float,
    idx: np.ndarray,
    iterations_per_sample: int,
    strategy: str,
    seed: int,
) -> dict[str, Any]:
    """The fields of an :class:`OptimizeResult` read from the core's result."""
    ev = raw["evaluation"]
    return {
        "x": Design.from_vector(raw["x"]),
        "fun": float(ev["cost"]),
        "violation": float(ev["violation"]),
        "success": bool(ev["violation"] == 0.0) and raw["stop"] != "callback",
        "terms": _rms_terms(ev),
        "history": _history(raw, idx, iterations_per_sample),
        "nfev": int(raw["evaluations"]),
        "nit": int(raw["iterations"]),
        "wall_time": float(raw["wall_time"]) if raw["wall_time"] > 0 else wall,
        "message": _message(raw["stop"], ev),
        "status": STATUS[raw["stop"]],
        "basins": _basins(raw["basins"]),
        "strategy": strategy,
        "seed": int(seed),
        "per_sample": _per_sample(raw.get("per_sample")),
    }


def _run_settings(
    strategy: str,
    particles: int,
    iterations: int,
    iterations_per_sample: int,
    seed: int,
    swarm: Mapping[str, Any],
    aug: AugmentedModel,
    window: str | ArrayLike,
    idx: np.ndarray,
    bounds: dict[str, tuple[float, float]],
    spec: Mapping[str, Any],
    extended: bool,
    time_budget: float | None,
) -> dict[str, Any]:
    """A run's settings, as recorded in ``result.json``."""
    return {
        "strategy": strategy,
        "particles": int(particles),
        "iterations": int(iterations),
        "iterations_per_sample": int(iterations_per_sample),
        "seed": int(seed),
        **swarm,
        "p": aug.p,
        "window": window if isinstance(window, str) else idx.tolist(),
        "bounds": bounds,
        "weights": spec["weights"],
        "extended": bool(extended),
        "time_budget_s": time_budget,
        "contact": aug.contact,
    }


def _swarm_settings(
    swarms: int | None,
    topology: str | None,
    polish: int | None,
    merge_after: int | None,
    particles: int,
) -> dict[str, Any]:
    out = dict(SWARM_DEFAULTS)
    # A swarm smaller than the default count of swarms runs as that many swarms of one.
    out["swarms"] = min(out["swarms"], int(particles))
    if merge_after is not None:
        if merge_after == -1:
            out["merge_after"] = None
        else:
            _check_count("merge_after", merge_after, MAX_ITERATIONS)
            out["merge_after"] = int(merge_after)
    if swarms is not None:
        _check_count("swarms", swarms, MAX_PARTICLES)
        out["swarms"] = int(swarms)
    if topology is not None:
        if topology not in ("global", "ring"):
            raise ConfigError(f"topology = {topology!r}: expected 'global' or 'ring'")
        out["topology"] = topology
    if polish is not None:
        if (
            not isinstance(polish, (int, np.integer))
            or isinstance(polish, (bool, np.bool_))
            or not 0 <= polish <= MAX_ITERATIONS
        ):
            raise ConfigError(f"polish = {polish!r} must be an integer in [0, {MAX_ITERATIONS}]")
        out["polish"] = int(polish)
    return out


def _basins(raw: Mapping[str, Any]) -> tuple[Basin, ...]:
    ev = raw["evaluation"]
    return tuple(
        Basin(
            x=Design.from_vector(x),
            fun=float(ev["cost"][k]),
            violation=float(ev["violation"][k]),
            swarms=int(raw["swarms"][k]),
        )
        for k, x in enumerate(np.asarray(raw["x"]))
    )


def _bounds_in_user_units(
    names: list[str], lower: list[float], upper: list[float]
) -> dict[str, tuple[float, float]]:
    """The search box by variable, θopt in degrees (as the user gives it)."""
    out = {}
    for name, lo, hi in zip(names, lower, upper, strict=True):
        if name == "theta_opt_deg":
            lo, hi = math.degrees(lo), math.degrees(hi)
        out[name] = (lo, hi)
    return out


def _check_count(name: str, value: int, maximum: int) -> None:
    if not isinstance(value, (int, np.integer)) or isinstance(value, (bool, np.bool_)):
        raise ConfigError(f"{name} = {value!r} must be an integer ≥ 1")
    if value < 1:
        raise ConfigError(f"{name} = {value!r} must be an integer ≥ 1")
    if value > maximum:
        raise ConfigError(f"{name} = {value!r} is too large (at most {maximum})")


def _check_reachable_box(
    aug: AugmentedModel, idx: np.ndarray, names: list[str], lower: list[float], upper: list[float]
) -> None:
    """Fails early when no (L, r) in the bounds reaches both feet at any window sample."""
    (l_lo, l_hi), (r_lo, r_hi) = (
        (lower[names.index(v)], upper[names.index(v)]) for v in ("L", "r")
    )
    # The box's legs reach from the smallest |L − r| (0 when the intervals overlap) to
    # the largest L + r: the range of one leg (a, b) with a + b = far, |a − b| = gap.
    gap, far = max(l_lo - r_hi, r_lo - l_hi, 0.0), l_hi + r_hi
    reach = aug.reach()[idx]
    shortfall = _core.reach_shortfall((far + gap) / 2, (far - gap) / 2, reach)
    if np.any(np.all(shortfall == 0, axis=1)):
        return
    k = int(idx[0])
    if np.any(shortfall[0] > 0):
        farthest = reach[0].max()
        leg = ("left", "right")[int(np.argmax(reach[0]))]
        reason = f"|E − O| = {farthest:.3f} m > L + r ≤ {far:.3f} m at the {leg} leg"
    else:
        near = reach[0].min()
        leg = ("left", "right")[int(np.argmin(reach[0]))]
        reason = f"|E − O| = {near:.3f} m < |L − r| ≥ {gap:.3f} m at the {leg} leg"
    t = float(aug.gait.time[k])
    raise InfeasibleDesignError(
        f"no design within the bounds L ∈ [{l_lo}, {l_hi}] m, r ∈ [{r_lo}, {r_hi}] m reaches "
        f"the user's feet at any of the {idx.size} window samples; first at sample {k} "
        f"(t = {t:.4f} s): {reason}",
        sample=k,
        time=t,
        reason=reason,
    )


def _pso_settings(
    particles: int,
    iterations: int,
    seed: int,
    pso: Mapping[str, float] | None,
    time_budget: float | None,
    stall_iterations: int | None,
) -> dict[str, Any]:
    if (
        not isinstance(seed, (int, np.integer))
        or isinstance(seed, (bool, np.bool_))
        or not 0 <= seed < 2**64
    ):
        raise ConfigError(f"seed = {seed!r} must be an integer in [0, 2**64)")
    settings: dict[str, Any] = {
        "particles": int(particles),
        "iterations": int(iterations),
        "seed": int(seed),
    }
    settings.update({k: v for k, v in (pso or {}).items() if v is not None})
    if time_budget is not None:
        settings["time_budget"] = real_number(time_budget, "time_budget", minimum=0.0, strict=True)
    if stall_iterations is not None:
        _check_count("stall_iterations", stall_iterations, MAX_ITERATIONS)
        settings["stall_iterations"] = int(stall_iterations)
    return settings


def _history(
    raw: Mapping[str, Any], window: np.ndarray, iterations_per_sample: int
) -> dict[str, np.ndarray]:
    """Per iteration: cost terms, the best design (θopt in degrees) and, for strategy 1,
    the gait sample the iteration worked on."""
    out: dict[str, np.ndarray] = dict(raw["history"])
    x = np.array(raw["history_x"], copy=True)
    x[:, 3] = np.degrees(x[:, 3])
    out["x"] = x
    if raw.get("per_sample") is not None:
        out["sample"] = window[np.arange(x.shape[0]) // iterations_per_sample]
    return out


def _rms_terms(ev: Mapping[str, float]) -> dict[str, float]:
    n, ns = max(int(ev["samples"]), 1), max(int(ev["stance_samples"]), 1)
    return {
        "rms_fx": math.sqrt(ev["fx2"] / n),
        "rms_tm_stance": math.sqrt(ev["tm_stance2"] / ns),
        "rms_knee": math.sqrt(ev["knee2"] / (2 * n)),
        "rms_tm_left": math.sqrt(ev["tm_left2"] / n),
        "rms_tm_right": math.sqrt(ev["tm_right2"] / n),
    }


def _message(stop: str, ev: Mapping[str, float]) -> str:
    why = {
        "iterations": "maximum number of iterations reached",
        "stalled": "best cost stalled",
        "time_budget": "time budget used up",
        "callback": "`callback` raised `StopIteration`",
    }[stop]
    state = (
        "feasible" if ev["violation"] == 0.0 else f"infeasible (violation {ev['violation']:.3g})"
    )
    return f"{why}; best design {state}"


def _per_sample(raw: dict[str, Any] | None) -> PerSampleResult | None:
    if raw is None:
        return None
    optima = np.array(raw["optima"], copy=True)
    optima[:, 3] = np.degrees(optima[:, 3])
    spread = np.array(raw["spread"], copy=True)
    spread[3] = np.degrees(spread[3])
    return PerSampleResult(
        optima=optima,
        optima_cost=raw["optima_evaluation"]["cost"],
        optima_violation=raw["optima_evaluation"]["violation"],
        mean=Design.from_vector(raw["mean"]),
        mean_cost=float(raw["mean_evaluation"]["cost"]),
        mean_violation=float(raw["mean_evaluation"]["violation"]),
        representative=int(raw["representative"]),
        spread=spread,
    )


class _ProgressReporter:
    """A tqdm bar and/or the user's callback, fed by the core after every iteration."""

    def __init__(
        self,
        progress: bool,
        callback: Callable[[IntermediateResult], Any] | None,
        total: int,
        label: str,
    ):
        self._callback = callback
        self._bar: Any = None
        if progress:
            from tqdm.auto import tqdm

            self._bar = tqdm(total=total, desc=f"robowalk {label}", unit="it", leave=False)

    def __enter__(self) -> Callable[[dict[str, Any]], bool] | None:
        if self._bar is None and self._callback is None:
            return None
        return self

    def __call__(self, info: dict[str, Any]) -> bool:
        if self._bar is not None:
            # tqdm redraws at most every `mininterval`: no output flood when redirected.
            self._bar.set_postfix(
                cost=f"{info['fun']:.4g}", violation=f"{info['violation']:.3g}", refresh=False
            )
            self._bar.update(info["nit"] - self._bar.n)
        if self._callback is not None:
            state = IntermediateResult(
                x=Design.from_vector(info["x"]),
                fun=float(info["fun"]),
                violation=float(info["violation"]),
                nit=int(info["nit"]),
                nfev=int(info["nfev"]),
                total=int(info["total"]),
            )
            try:
                self._callback(state)
            except StopIteration:
                return False
        return True

    def __exit__(self, *exc: object) -> None:
        if self._bar is not None:
            self._bar.close()


# -- the paper's Table 6 ---------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class Comparison:
    """The intuitive design and the three strategies side by side (paper Table 6).

    Parameters
    ----------
    intuitive : Analysis
        The analysis of :meth:`Design.intuitive`.
    results : dict of str to OptimizeResult
        ``{"per-sample": ..., "whole-gait": ..., "hmil": ...}``.
    rows : list of dict
        One dict per design with the table's numbers.
    """

    intuitive: Analysis
    results: dict[str, OptimizeResult]
    rows: list[dict[str, Any]]

    #: Columns shown whatever the window: (key, header, format).
    LEADING_COLUMNS = (
        ("design", "design", "{}"),
        ("L", "L (m)", "{:.3f}"),
        ("r", "r (m)", "{:.3f}"),
        ("R", "R (m)", "{:.3f}"),
        ("theta_opt_deg", "θopt (°)", "{:.1f}"),
        ("LL1", "LL₁ (m)", "{:.3f}"),
        ("LL2", "LL₂ (m)", "{:.3f}"),
        ("peak_motor_torque", "peak |Tm| (N·m)", "{:.1f}"),
        ("speed_at_peak_torque_rpm", "speed at peak (rpm)", "{:.1f}"),
        ("rms_motor_torque", "RMS Tm stance (N·m)", "{:.1f}"),
    )
    TRAILING_COLUMNS = (
        ("compared", "samples compared", "{}"),
        ("rms_horizontal_force", "RMS Fx (N)", "{:.1f}"),
        ("feasible", "feasible", "{}"),
        ("wall_time", "time (s)", "{:.3f}"),
        ("nfev", "evaluations", "{}"),
    )

    @property
    def knees(self) -> tuple[str, ...]:
        """The knees the table reports.

        The stance knee when the window is one single support (``("left",)`` for the
        paper's SSP_L), else both.
        """
        phases = set(np.asarray(self.intuitive.phase).tolist())
        if phases == {"SSP_L"}:
            return ("left",)
        if phases == {"SSP_R"}:
            return ("right",)
        return ("left", "right")

    @property
    def columns(self) -> tuple[tuple[str, str, str], ...]:
        """The table's columns ``(key, header, format)`` for this window."""
        knees: list[tuple[str, str, str]] = []
        for leg in self.knees:
            side = leg[0].upper()
            knees += [
                (f"mean_knee_torque_{leg}", f"mean |τ knee {side}| (N·m)", "{:.2f}"),
                (f"mean_knee_torque_{leg}_without", f"knee {side} without robot (N·m)", "{:.2f}"),
            ]
        return (*self.LEADING_COLUMNS, *knees, *self.TRAILING_COLUMNS)

    def to_markdown(self) -> str:
        """The table in Markdown (``|`` inside a cell is escaped).

        Returns
        -------
        str
            The table; every with/without pair is over the row's "samples compared".
        """
        cols = self.columns
        head = "| " + " | ".join(_escape(c[1]) for c in cols) + " |"
        sep = "|" + "|".join("---" for _ in cols) + "|"
        body = [
            "| " + " | ".join(_escape(_cell(row.get(k), fmt)) for k, _, fmt in cols) + " |"
            for row in self.rows
        ]
        return "\n".join([head, sep, *body]) + "\n"

    def to_csv(self) -> str:
        """The table as CSV text (full precision; both knees whatever the window).

        Returns
        -------
        str
            One header line of keys, one line per design.
        """
        keys = list(self.rows[0]) if self.rows else [c[0] for c in self.columns]
        lines = [",".join(keys)]
        lines += [
            ",".join("" if row.get(k) is None else str(row.get(k)) for k in keys)
            for row in self.rows
        ]
        return "\n".join(lines) + "\n"


def _escape(text: str) -> str:
    return text.replace("|", "\\|")


def _cell(value: Any, fmt: str) -> str:
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return "–"
    return fmt.format(value)


def _row(name: str, a: Analysis, result: OptimizeResult | None) -> dict[str, Any]:
    s = a.summary()
    knees = {
        f"mean_knee_torque_{leg}{suffix}": s[f"mean_knee_torque_{leg}{suffix}"]
        for leg in ("left", "right")
        for suffix in ("", "_without")
    }
    return {
        "design": name,
        **{k: s[k] for k in ("L", "r", "R", "theta_opt_deg", "LL1", "LL2")},
        "peak_motor_torque": s["peak_motor_torque"],
        "speed_at_peak_torque_rpm": s["speed_at_peak_torque_rpm"],
        "rms_motor_torque": s["rms_motor_torque"],
        **knees,
        "compared_samples": s["compared_samples"],
        "samples": s["samples"],
        "compared": f"{s['compared_samples']}/{s['samples']}",
        "rms_horizontal_force": s["rms_horizontal_force"],
        "feasible": (
            result.success if result is not None else bool(a.evaluation.get("violation", 1) == 0)
        ),
        "wall_time": None if result is None else result.wall_time,
        "nfev": None if result is None else result.nfev,
    }


def compare(
    model: HumanModel | ExactModel | None = None,
    gait: Gait | None = None,
    *,
    particles: int = 500,
    iterations: int = 80,
    seed: int = 0,
    p: float = 0.33,
    window: str | ArrayLike = "SSP_L",
    progress: bool = False,
    iterations_per_sample: int = 20,
    strategies: tuple[str, ...] = tuple(STRATEGIES),
    on_result: Callable[[str, OptimizeResult], None] | None = None,
    **kwargs: Any,
) -> Comparison:
    """Runs the intuitive design and every strategy on the same augmented model.

    Defaults: the bundled subject01 and its walk, :func:`optimize`'s search (500
    particles, 80 iterations; 20 per sample for strategy 1), the left single-support
    window.

    Parameters
    ----------
    model : HumanModel or ExactModel, optional
        The user (default: the bundled subject01); a 3D ExactModel puts the device on
        the 3D user (docs/model.md §16.10).
    gait : Gait, optional
        The walk (default: the bundled walk; a 3D model needs its own).
    particles : int, default 500
        Swarm size.
    iterations : int, default 80
        PSO iterations (strategies 2 and 3; see :func:`optimize`).
    seed : int, default 0
        The PSO's seed.
    p : float, default 0.33
        Fraction of body weight the seat carries in single support.
    window : str or array_like, default "SSP_L"
        The window every design is compared over.
    progress : bool, default False
        Show progress bars (the command line does).
    iterations_per_sample : int, default 20
        Strategy 1's iterations at each window sample.
    strategies : tuple of str, optional
        The strategies to run (default: all three, in the paper's order).
    on_result : callable, optional
        ``on_result(strategy, result)``, called with each strategy's result as soon as
        it is ready, before the next strategy runs (the command line starts drawing its
        convergence figure there).
    **kwargs
        Go to :func:`optimize` (bounds, weights, constraints...); ``device``,
        ``attachment`` and ``contact`` build the shared augmented model.

    Returns
    -------
    Comparison
        The intuitive design's analysis, every strategy's result, and the table's rows.

    Raises
    ------
    ConfigError
        An invalid setting (see :func:`optimize`).
    InfeasibleDesignError
        A strategy finds no design that reaches the user's feet.
    """
    model = model or HumanModel.default()
    if gait is None:
        if not isinstance(model, HumanModel):
            raise ConfigError("a 3D model needs its walk: pass gait=Gait.from_opensim(...)")
        gait = Gait.default(model)
    aug = AugmentedModel(
        model,
        gait,
        p,
        kwargs.pop("device", None),
        kwargs.pop("attachment", None),
        kwargs.pop("contact", "dynamics"),
    )
    # The intuitive design is a reference row: reported (NaN) even where it cannot reach.
    intuitive = analyze(aug, design=Design.intuitive(), window=window, require_reachable=False)
    results = {}
    for s in strategies:
        results[s] = optimize(
            aug,
            strategy=s,
            particles=particles,
            iterations=iterations,
            seed=seed,
            window=window,
            progress=progress,
            iterations_per_sample=iterations_per_sample,
            **kwargs,
        )
        if on_result is not None:
            on_result(s, results[s])
    rows = [_row("intuitive", intuitive, None)]
    rows += [_row(name, r.analysis, r) for name, r in results.items()]
    return Comparison(intuitive=intuitive, results=results, rows=rows)
