"""Many independent optimizations — subjects × p × strategy × seed × device — in one table.

>>> import robowalk
>>> tasks = robowalk.sweep_tasks(subjects=["female_p05", "male_p95"], p=[0.25, 0.33],
...                              seed=[0, 1], particles=32, iterations=10)
>>> table = robowalk.sweep(tasks, progress=False)          # doctest: +SKIP
>>> table[["subject", "p", "seed", "L", "r", "fun"]]       # doctest: +SKIP

Each :class:`Task` is one :func:`robowalk.optimize` run; :func:`sweep` returns a pandas
DataFrame, one row per task (the task's settings, the subject's height and mass, the
best design, its cost and the analysis summary, or the error of a failed task). Runs go
sequentially in this process by default, on a process pool (``workers=N``), on any
``concurrent.futures.Executor``, or on a ``dask.distributed`` cluster (a ``Client``),
where each subject's model and walk are scattered to the workers once and every task is
one Dask task, retried elsewhere if its worker dies (docs/population.md §4).

With ``out=DIR`` the sweep is **resumable**: the folder is a robowalk results folder
(:func:`robowalk.io.atomic.results_directory`) holding ``sweep.json`` (the settings),
one ``tasks/<key>.json`` per finished task (each written atomically as it finishes) and,
at the end, ``table.csv`` and ``table.parquet``. Running the same sweep into the same
folder again skips the finished tasks; a failed task is recorded with its error and does
not stop the others (``retry_failed=True`` runs the failed ones again).
"""

from __future__ import annotations

import concurrent.futures
import copyreg
import hashlib
import io
import itertools
import json
import math
import multiprocessing
import os
import socket
import sys
import time
import traceback
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from robowalk import datasets
from robowalk.augmented import AugmentedModel
from robowalk.design import Attachment, Device
from robowalk.errors import ConfigError, OutputPathError
from robowalk.gait import Gait
from robowalk.io import atomic
from robowalk.model import HumanModel
from robowalk.scaling import Subject, population

if TYPE_CHECKING:  # pragma: no cover
    import pandas as pd

__all__ = ["REFERENCE", "SweepConfig", "Task", "read_config", "sweep", "sweep_tasks"]

#: The subject label of the unscaled model and walk the population is scaled from.
REFERENCE = "reference"
#: The sweep folder's settings file, and its folder of per-task records.
SETTINGS_FILE = "sweep.json"
TASKS_FOLDER = "tasks"
#: Columns that differ between runs of the same task (times, where it ran).
RUN_COLUMNS = ("wall_time", "elapsed", "worker")
#: How often (s) the sweep folder's manifest is brought up to date during a run.
_MANIFEST_INTERVAL = 2.0


@dataclass(frozen=True)
class Task:
    """One optimization of a sweep.

    Parameters
    ----------
    subject : str
        The subject's label: ``"reference"`` (the unscaled model) or a population label
        (``"female_p05"``, ``"male_p95"``: see :func:`robowalk.population`).
    strategy : {"hmil", "whole-gait", "per-sample"}, default "hmil"
        The strategy (see :func:`robowalk.optimize`).
    p : float, default 0.33
        The seat's share of body weight in single support.
    seed : int, default 0
        The PSO's seed.
    particles : int, default 100
        Swarm size.
    iterations : int, default 50
        PSO iterations.
    device : mapping of str to float, optional
        :class:`~robowalk.Device` settings (``m1``, ``m2``, ``theta_r_deg``).
    options : mapping of str to Any, optional
        Other :func:`robowalk.optimize` keywords (``weights``, ``bounds``, ``window``,
        ``constraints``, ``iterations_per_sample``...), JSON-serialisable.
    """

    subject: str
    strategy: str = "hmil"
    p: float = 0.33
    seed: int = 0
    particles: int = 100
    iterations: int = 50
    device: Mapping[str, float] = field(default_factory=dict)
    options: Mapping[str, Any] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        """The task as plain JSON data.

        Returns
        -------
        dict of str to Any
            Every field (``device`` and ``options`` as dicts).
        """
        out = asdict(self)
        out["device"] = dict(self.device)
        out["options"] = dict(self.options)
        return out

    @property
    def key(self) -> str:
        """A stable name of the task: the first 16 hex digits of its settings' SHA-256."""
        text = json.dumps(self.to_dict(), sort_keys=True, separators=(",", ":"))
        return hashlib.sha256(text.encode("utf-8")).hexdigest()[:16]


def sweep_tasks(
    subjects: Sequence[str] = (REFERENCE,),
    p: Sequence[float] = (0.33,),
    strategy: Sequence[str] = ("hmil",),
    seed: Sequence[int] = (0,),
    device: Sequence[Mapping[str, float]] = ({},),
    *,
    particles: int = 100,
    iterations: int = 50,
    options: Mapping[str, Any] | None = None,
) -> list[Task]:
    """Every combination of subjects × p × strategy × seed × device settings.

    Parameters
    ----------
    subjects : sequence of str, default ("reference",)
        Subject labels (see :class:`Task`).
    p : sequence of float, default (0.33,)
        Seat shares of body weight.
    strategy : sequence of str, default ("hmil",)
        Strategies.
    seed : sequence of int, default (0,)
        PSO seeds.
    device : sequence of mapping, default ({},)
        Device settings (each a dict of :class:`~robowalk.Device` fields).
    particles : int, default 100
        Swarm size of every task.
    iterations : int, default 50
        PSO iterations of every task.
    options : mapping, optional
        Other :func:`robowalk.optimize` keywords, the same for every task.

    Returns
    -------
    list of Task
        In the order subject, p, strategy, seed, device (the last varies fastest).
    """
    return [
        Task(
            str(s),
            str(st),
            float(pp),
            int(sd),
            int(particles),
            int(iterations),
            dict(dv),
            dict(options or {}),
        )
        for s, pp, st, sd, dv in itertools.product(subjects, p, strategy, seed, device)
    ]


@dataclass(frozen=True)
class SweepConfig:
    """A sweep described by a TOML file (``robowalk sweep --config``).

    Parameters
    ----------
    tasks : list of Task
        The runs.
    model : HumanModel or None
        The base model (``[model] osim``), or ``None`` for the bundled subject01.
    gait : Gait or None
        The base walk (``[model] motion`` and ``grf``), or ``None`` for the bundled walk.
    """

    tasks: list[Task]
    model: HumanModel | None = None
    gait: Gait | None = None


#: The keys a sweep's TOML file may have at its top level, and in its [model] table.
CONFIG_KEYS = (
    "subjects",
    "percentiles",
    "sexes",
    "p",
    "strategy",
    "seed",
    "device",
    "particles",
    "iterations",
    "options",
    "model",
)
MODEL_KEYS = ("osim", "motion", "grf", "height")


def read_config(path: str | os.PathLike[str]) -> SweepConfig:
    """Reads a sweep's TOML file (the format is in docs/population.md §4).

    Parameters
    ----------
    path : str or os.PathLike
        The file. Paths in its ``[model]`` table are relative to it.

    Returns
    -------
    SweepConfig
        The tasks and the base model and walk.

    Raises
    ------
    ConfigError
        The file cannot be read or parsed, or has an unknown key or a value of the
        wrong type (the message names it).
    """
    if sys.version_info >= (3, 11):
        import tomllib
    else:  # pragma: no cover - Python 3.10
        import tomli as tomllib

    source = Path(path)
    try:
        data = tomllib.loads(source.read_text(encoding="utf-8"))
    except OSError as e:
        raise ConfigError(f"{source}: cannot read the sweep file ({e.strerror})") from None
    except tomllib.TOMLDecodeError as e:
        raise ConfigError(f"{source}: not valid TOML ({e})") from None
    unknown = sorted(set(data) - set(CONFIG_KEYS))
    if unknown:
        raise ConfigError(
            f"{source}: unknown key(s) {', '.join(unknown)}; valid: {', '.join(CONFIG_KEYS)}"
        )

    def listed(key: str, default: Sequence[Any]) -> list[Any]:
        value = data.get(key, default)
        return list(value) if isinstance(value, list) else [value]

    subjects = listed("subjects", [])
    if "percentiles" in data or not subjects:
        pcts = listed("percentiles", [5, 50, 95] if not subjects else [])
        sexes = listed("sexes", ["female", "male"])
        subjects += [f"{sex}_p{float(q):02.0f}" for sex in sexes for q in pcts]
    devices = listed("device", [{}])
    options = data.get("options", {})
    if not isinstance(options, dict) or not all(isinstance(d, dict) for d in devices):
        raise ConfigError(f"{source}: 'options' must be a table and 'device' tables")
    try:
        tasks = sweep_tasks(
            subjects,
            listed("p", [0.33]),
            listed("strategy", ["hmil"]),
            listed("seed", [0]),
            devices,
            particles=int(data.get("particles", 100)),
            iterations=int(data.get("iterations", 50)),
            options=options,
        )
    except (TypeError, ValueError) as e:
        raise ConfigError(f"{source}: {e}") from None
    model, gait = _config_model(source, data.get("model", {}))
    return SweepConfig(tasks, model, gait)


def _config_model(source: Path, table: Any) -> tuple[HumanModel | None, Gait | None]:
    if not isinstance(table, dict) or set(table) - set(MODEL_KEYS):
        raise ConfigError(f"{source}: [model] takes only {', '.join(MODEL_KEYS)}")
    if not table:
        return None, None
    here = source.parent
    height = table.get("height")
    osim = table.get("osim")
    # the population tools scale the paper's planar model (docs/population.md §1)
    model = HumanModel.from_osim(
        datasets.DEFAULT_MODEL if osim is None else here / osim, joints="ideal", height=height
    )
    motion = table.get("motion")
    gait = None
    if motion is not None:
        grf = table.get("grf")
        gait = Gait.from_opensim(here / motion, None if grf is None else here / grf, model=model)
    return model, gait


# -- the worker side ----------------------------------------------------------------------

#: Per worker process: augmented models already built, by (subject key, p, device).
_AUGMENTED: dict[tuple[str, float, str], AugmentedModel] = {}
#: Most augmented models a worker keeps.
_CACHE_SIZE = 16
#: Subjects shipped to a process-pool worker once, by label (see ``_init_worker``).
_SUBJECTS: dict[str, tuple[HumanModel, Gait]] = {}


def _init_worker(subjects: Mapping[str, tuple[HumanModel, Gait]], threads: int | None) -> None:
    """A process-pool worker's start: the subjects, once, and its rayon thread count."""
    _limit_threads(threads)
    _SUBJECTS.update(subjects)


def _limit_threads(threads: int | None) -> None:
    # rayon reads RAYON_NUM_THREADS when its pool first starts, i.e. at the first
    # optimization in the process: set here, before it, unless the worker's own
    # environment already says
    if threads is not None and "RAYON_NUM_THREADS" not in os.environ:
        os.environ["RAYON_NUM_THREADS"] = str(int(threads))


def _run_task(
    task: Mapping[str, Any], subject: tuple[HumanModel, Gait] | None, threads: int | None
) -> dict[str, Any]:
    """Runs one task and returns its record (an error record if it fails)."""
    from robowalk.optimize import optimize

    _limit_threads(threads)
    start = time.perf_counter()
    record: dict[str, Any] = {"key": Task(**task).key, **_flat_task(task)}
    record["worker"] = f"{socket.gethostname()}:{os.getpid()}"
    try:
        model, gait = subject if subject is not None else _SUBJECTS[task["subject"]]
        record["height"], record["mass"] = model.height, model.total_mass
        device = Device(**task["device"])
        cache = (f"{task['subject']}:{id(model)}", float(task["p"]), repr(device))
        aug = _AUGMENTED.get(cache)
        if aug is None or aug.model is not model:
            if len(_AUGMENTED) >= _CACHE_SIZE:
                _AUGMENTED.clear()
            aug = AugmentedModel(model, gait, task["p"], device)
            _AUGMENTED[cache] = aug
        result = optimize(
            aug,
            strategy=task["strategy"],
            particles=task["particles"],
            iterations=task["iterations"],
            seed=task["seed"],
            p=task["p"],
            progress=False,
            **dict(task["options"]),
        )
        summary = {
            k: v for k, v in result.analysis.summary().items() if k not in ("cost", "violation")
        }
        record.update(summary)
        record.update(
            status="ok",
            error="",
            fun=result.fun,
            violation=result.violation,
            success=result.success,
            nfev=result.nfev,
            nit=result.nit,
            message=result.message,
            wall_time=result.wall_time,
            **result.terms,
        )
    except Exception as e:  # a failed task is a row, not the end of the sweep
        record.update(status="error", error=f"{type(e).__name__}: {e}", traceback=_tail(e))
    record["elapsed"] = time.perf_counter() - start
    return record


def _tail(e: BaseException) -> str:
    return "".join(traceback.format_exception(type(e), e, e.__traceback__)[-3:])


def _flat_task(task: Mapping[str, Any]) -> dict[str, Any]:
    out = {k: v for k, v in task.items() if k not in ("device", "options")}
    device = Device(**task["device"]) if _valid_device(task["device"]) else None
    for name in ("m1", "m2", "theta_r_deg"):
        value = getattr(device, name) if device is not None else task["device"].get(name)
        out[f"device_{name}"] = value
    out["options"] = json.dumps(task["options"], sort_keys=True)
    return out


def _valid_device(settings: Mapping[str, Any]) -> bool:
    try:
        Device(**settings)
    except (ConfigError, TypeError):
        return False
    return True


# -- the driver ---------------------------------------------------------------------------


def sweep(
    tasks: Iterable[Task],
    executor: Any = None,
    *,
    subjects: Mapping[str, Subject | tuple[HumanModel, Gait]] | None = None,
    model: HumanModel | None = None,
    gait: Gait | None = None,
    out: str | os.PathLike[str] | None = None,
    workers: int | None = None,
    threads_per_worker: int | None = 1,
    progress: bool | Callable[[int, int, Mapping[str, Any]], bool | None] = True,
    retry_failed: bool = False,
    retries: int = 2,
) -> pd.DataFrame:
    """Runs many independent optimizations and returns one table.

    Parameters
    ----------
    tasks : iterable of Task
        The runs (see :func:`sweep_tasks`); duplicates run once.
    executor : concurrent.futures.Executor or dask.distributed.Client, optional
        Where to run them: ``None`` (this process, one after another, or a process pool
        of ``workers``), any ``concurrent.futures.Executor`` (each task's subject is
        pickled with it; a process pool must ``spawn`` or ``forkserver`` its workers, as
        a forked child of a process that already ran an optimization hangs in rayon), or
        a ``dask.distributed.Client`` (each subject scattered to
        the workers once, one Dask task per run, ``retries`` on failure).
    subjects : mapping of str to Subject or (HumanModel, Gait), optional
        The subjects by label; labels not given are made by :func:`robowalk.population`
        from ``model`` and ``gait`` (``"reference"`` is those themselves).
    model : HumanModel, optional
        The model the population is scaled from (default: the bundled subject01).
    gait : Gait, optional
        Its walk (default: the bundled walk).
    out : str or os.PathLike, optional
        A sweep folder to write and resume (see the module's documentation).
    workers : int, optional
        With no ``executor``: run on a process pool of this many processes (the subjects
        are sent to each once, as the pool starts).
    threads_per_worker : int or None, default 1
        ``RAYON_NUM_THREADS`` of every worker process (pool or Dask) that does not set
        it itself, so that workers do not oversubscribe the cores; ``None`` leaves it.
        Sequential runs in this process are not limited.
    progress : bool or callable, default True
        A progress bar over the tasks (``True``), nothing (``False``), or a callable
        ``f(done, total, record)`` called as each task finishes; returning ``False``
        stops the sweep (``KeyboardInterrupt``; finished tasks stay in ``out``).
    retry_failed : bool, default False
        Run again the tasks that ``out`` records as failed.
    retries : int, default 2
        Dask only: how many times a task whose worker raised is resubmitted.

    Returns
    -------
    pandas.DataFrame
        One row per task, in the order of ``tasks``: the task's settings, ``key``,
        ``status`` (``"ok"``/``"error"``), ``error``, the subject's ``height`` (m) and
        ``mass`` (kg), the best design and its analysis summary (``L``, ``r``, ``R``,
        ``theta_opt_deg``, ``LL1``, ``LL2``, ``fun``, ``violation``, ``success``,
        ``peak_motor_torque``, ``mean_knee_torque_left``...), ``nfev``, ``wall_time``
        (s), ``elapsed`` (s) and ``worker``.

    Raises
    ------
    ConfigError
        A task of the wrong type, an unknown subject, or a sweep folder written for
        another base model.
    OutputPathError
        ``out`` is refused (see :func:`robowalk.io.atomic.results_directory`).
    KeyboardInterrupt
        Ctrl-C, or ``progress`` returned ``False``.
    """
    import pandas as pd

    ordered = _unique(tasks)
    subject_data = _subjects(ordered, subjects, model, gait)
    folder = None if out is None else _open_folder(Path(out), ordered, subject_data)
    done: dict[str, dict[str, Any]] = {} if folder is None else folder.finished(retry_failed)
    todo = [t for t in ordered if t.key not in done]
    reporter = _Progress(progress, len(ordered), len(ordered) - len(todo))
    try:
        for record in _execute(todo, subject_data, executor, workers, threads_per_worker, retries):
            done[record["key"]] = record
            if folder is not None:
                folder.add(record)
            if not reporter(record):
                raise KeyboardInterrupt("the sweep's progress callback asked to stop")
    finally:
        reporter.close()
        if folder is not None:
            folder.sync_manifest()
    rows = [done[t.key] for t in ordered]
    table = pd.DataFrame.from_records(rows)
    if folder is not None:
        folder.write_table(table)
    return table


def _unique(tasks: Iterable[Task]) -> list[Task]:
    out: dict[str, Task] = {}
    for i, task in enumerate(tasks):
        if not isinstance(task, Task):
            raise ConfigError(f"tasks[{i}]: expected a robowalk.Task, got {type(task).__name__}")
        out.setdefault(task.key, task)
    return list(out.values())


def _subjects(
    tasks: Sequence[Task],
    given: Mapping[str, Subject | tuple[HumanModel, Gait]] | None,
    model: HumanModel | None,
    gait: Gait | None,
) -> dict[str, tuple[HumanModel, Gait]]:
    """The (model, gait) of every subject the tasks name."""
    out: dict[str, tuple[HumanModel, Gait]] = {}
    for label, value in (given or {}).items():
        m, g = value
        if not isinstance(m, HumanModel) or not isinstance(g, Gait):
            raise ConfigError(f"subjects[{label!r}]: expected (HumanModel, Gait) or a Subject")
        out[label] = (m, g)
    wanted = sorted({t.subject for t in tasks} - set(out))
    if not wanted:
        return out
    base_model = model or HumanModel.default()
    base_gait = gait or Gait.default(base_model)
    if REFERENCE in wanted:
        out[REFERENCE] = (base_model, base_gait)
    rest = [w for w in wanted if w != REFERENCE]
    for label in rest:
        sex, _, pct = label.rpartition("_p")
        try:
            made = population([float(pct)], [sex], model=base_model, gait=base_gait)
        except (ConfigError, ValueError):
            raise ConfigError(
                f"task subject {label!r}: not given in subjects= and not a population label "
                "('reference', or '<sex>_p<percentile>' such as 'female_p05', 'male_p95')"
            ) from None
        out[label] = (made[0].model, made[0].gait)
    return out


def _execute(
    tasks: Sequence[Task],
    subjects: Mapping[str, tuple[HumanModel, Gait]],
    executor: Any,
    workers: int | None,
    threads: int | None,
    retries: int,
) -> Iterable[dict[str, Any]]:
    """Yields each task's record as it finishes."""
    if not tasks:
        return
    if executor is None and workers is None:
        for task in tasks:
            yield _run_task(task.to_dict(), subjects[task.subject], None)
        return
    if executor is None:
        used = {t.subject: subjects[t.subject] for t in tasks}
        # spawned, not forked: a fork of a process whose rayon pool runs hangs in the child
        with concurrent.futures.ProcessPoolExecutor(
            max_workers=int(workers or 1),
            mp_context=multiprocessing.get_context("spawn"),
            initializer=_init_worker,
            initargs=(used, threads),
        ) as pool:
            yield from _futures(pool, tasks, lambda t: None, threads)
        return
    if _is_dask_client(executor):
        yield from _dask(executor, tasks, subjects, threads, retries)
        return
    if not isinstance(executor, concurrent.futures.Executor):
        raise ConfigError(
            "executor: expected a concurrent.futures.Executor or a dask.distributed.Client, "
            f"got {type(executor).__name__}"
        )
    yield from _futures(executor, tasks, lambda t: subjects[t.subject], threads)


def _futures(
    pool: concurrent.futures.Executor,
    tasks: Sequence[Task],
    payload: Callable[[Task], tuple[HumanModel, Gait] | None],
    threads: int | None,
) -> Iterable[dict[str, Any]]:
    futures = {pool.submit(_run_task, t.to_dict(), payload(t), threads): t for t in tasks}
    try:
        for future in concurrent.futures.as_completed(futures):
            yield _record_of(future, futures[future])
    finally:
        for future in futures:
            future.cancel()


def _record_of(future: Any, task: Task) -> dict[str, Any]:
    """A future's record; a lost worker or other failure outside the task is an error row."""
    try:
        return dict(future.result())
    except Exception as e:  # e.g. BrokenProcessPool, KilledWorker
        record = {"key": task.key, **_flat_task(task.to_dict())}
        record.update(status="error", error=f"{type(e).__name__}: {e}", traceback=_tail(e))
        return record


def _is_dask_client(executor: Any) -> bool:
    return type(executor).__module__.startswith("distributed") and hasattr(executor, "scatter")


def _dask(
    client: Any,
    tasks: Sequence[Task],
    subjects: Mapping[str, tuple[HumanModel, Gait]],
    threads: int | None,
    retries: int,
) -> Iterable[dict[str, Any]]:
    from distributed import as_completed

    used = sorted({t.subject for t in tasks})
    # each subject's model and walk go to the workers once; tasks refer to them
    scattered = {s: client.scatter(subjects[s], broadcast=True, hash=False) for s in used}
    futures = {
        client.submit(
            _run_task,
            t.to_dict(),
            scattered[t.subject],
            threads,
            key=f"robowalk-task-{t.key}-{os.urandom(4).hex()}",
            pure=False,
            retries=retries,
        ): t
        for t in tasks
    }
    try:
        for future in as_completed(futures):
            yield _record_of(future, futures[future])
    finally:
        client.cancel(list(futures))


class _Progress:
    """A tqdm bar over the tasks, or the user's callback."""

    def __init__(self, progress: Any, total: int, skipped: int):
        if not (isinstance(progress, bool) or callable(progress)):
            raise ConfigError(
                f"progress = {progress!r}: expected True, False or a callable "
                "f(done, total, record)"
            )
        self._callback = progress if callable(progress) and progress is not True else None
        self._done, self._total = skipped, total
        self._bar: Any = None
        if progress is True:
            from tqdm.auto import tqdm

            self._bar = tqdm(total=total, initial=skipped, desc="robowalk sweep", unit="task")

    def __call__(self, record: Mapping[str, Any]) -> bool:
        self._done += 1
        if self._bar is not None:
            failed = record.get("status") != "ok"
            self._bar.set_postfix(last=record.get("subject"), failed=failed, refresh=False)
            self._bar.update(1)
        if self._callback is not None:
            answer = self._callback(self._done, self._total, record)
            return answer is None or bool(answer)
        return True

    def close(self) -> None:
        if self._bar is not None:
            self._bar.close()


# -- the sweep folder ---------------------------------------------------------------------


class _Folder:
    """A resumable sweep folder: settings, one atomic file per finished task, the table."""

    def __init__(self, path: Path):
        self.path = path.absolute()
        self._files = atomic._robowalk_files(self.path) or set()
        self._last_sync = 0.0

    def finished(self, retry_failed: bool) -> dict[str, dict[str, Any]]:
        out = {}
        for item in sorted((self.path / TASKS_FOLDER).glob("*.json")):
            try:
                record = json.loads(item.read_text(encoding="utf-8"))
            except (OSError, ValueError):
                continue  # unreadable: the task runs again
            if record.get("key") != item.stem or (retry_failed and record["status"] != "ok"):
                continue
            out[item.stem] = _from_json(record)
        return out

    def add(self, record: Mapping[str, Any]) -> None:
        name = f"{TASKS_FOLDER}/{record['key']}.json"
        atomic.atomic_write_text(self.path / name, json.dumps(_to_json(record), indent=1) + "\n")
        self._files.add(name)
        if time.monotonic() - self._last_sync > _MANIFEST_INTERVAL:
            self.sync_manifest()

    def sync_manifest(self) -> None:
        atomic.atomic_write_text(self.path / atomic.MANIFEST, atomic._manifest_text(self._files))
        self._last_sync = time.monotonic()

    def write_table(self, table: pd.DataFrame) -> None:
        atomic.atomic_write_text(self.path / "table.csv", table.to_csv(index=False))
        self._files.add("table.csv")
        try:
            buffer = io.BytesIO()
            table.to_parquet(buffer, index=False)
        except ImportError:
            pass  # no pyarrow: the CSV only
        else:
            atomic.atomic_write_bytes(self.path / "table.parquet", buffer.getvalue())
            self._files.add("table.parquet")
        self.sync_manifest()


def _open_folder(
    path: Path, tasks: Sequence[Task], subjects: Mapping[str, tuple[HumanModel, Gait]]
) -> _Folder:
    """Creates the sweep folder, or reopens one written for the same subjects."""
    settings: dict[str, Any] = {
        "kind": "robowalk-sweep",
        "subjects": {
            label: {
                "height": m.height,
                "mass": m.total_mass,
                "model": m.name,
                "samples": g.n_samples,
            }
            for label, (m, g) in sorted(subjects.items())
        },
    }
    settings_file = path / SETTINGS_FILE
    if not (settings_file.is_file() and atomic._robowalk_files(path) is not None):
        with atomic.results_directory(path) as tmp:
            (tmp / TASKS_FOLDER).mkdir()
            _write_settings(tmp / SETTINGS_FILE, settings, tasks)
        return _Folder(path)
    try:
        old = json.loads(settings_file.read_text(encoding="utf-8"))
    except (OSError, ValueError) as e:
        raise OutputPathError(path, f"its {SETTINGS_FILE} cannot be read ({e})") from None
    for label, facts in settings["subjects"].items():
        before = old.get("subjects", {}).get(label)
        if before is not None and _jsonish(before) != _jsonish(facts):
            raise ConfigError(
                f"sweep folder {path}: subject {label!r} was {before} there, now {facts}; "
                "give another folder for another base model or walk"
            )
    folder = _Folder(path)
    # adopt the task files of a run killed before it brought the manifest up to date
    for item in (path / TASKS_FOLDER).glob("*.json"):
        folder._files.add(f"{TASKS_FOLDER}/{item.name}")
    merged = {**old.get("subjects", {}), **settings["subjects"]}
    known = {t["key"]: t for t in old.get("tasks", [])}
    known.update({t.key: {"key": t.key, **t.to_dict()} for t in tasks})
    atomic.atomic_write_text(
        settings_file,
        json.dumps({**settings, "subjects": merged, "tasks": list(known.values())}, indent=1)
        + "\n",
    )
    folder.sync_manifest()
    return folder


def _write_settings(path: Path, settings: Mapping[str, Any], tasks: Sequence[Task]) -> None:
    data = {**settings, "tasks": [{"key": t.key, **t.to_dict()} for t in tasks]}
    path.write_text(json.dumps(data, indent=1) + "\n", encoding="utf-8")


def _jsonish(value: Any) -> Any:
    return json.loads(json.dumps(value))


def _to_json(record: Mapping[str, Any]) -> dict[str, Any]:
    from robowalk.results import jsonable

    out = dict(jsonable(record))
    # JSON has no NaN: keep which floats were not finite, so a resumed row is the same
    out["_nonfinite"] = {
        k: repr(v) for k, v in record.items() if isinstance(v, float) and not math.isfinite(v)
    }
    return out


def _from_json(record: Mapping[str, Any]) -> dict[str, Any]:
    out = {k: v for k, v in record.items() if k != "_nonfinite"}
    for k, text in record.get("_nonfinite", {}).items():
        out[k] = float(text)
    return out


# -- pickling of the augmented model ------------------------------------------------------


def _reduce_augmented(aug: AugmentedModel) -> tuple[Any, tuple[Any, ...]]:
    """Pickles an AugmentedModel as its inputs (its core precompute is rebuilt)."""
    o, e = (float(v) for v in aug.o_local), (float(v) for v in aug.e_local)
    attachment = Attachment(o=tuple(o), e=tuple(e))  # type: ignore[arg-type]
    return (AugmentedModel, (aug.model, aug.gait, aug.p, aug.device, attachment, aug.contact))


copyreg.pickle(AugmentedModel, _reduce_augmented)
