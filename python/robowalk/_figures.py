"""Figures of a results folder drawn in parallel worker processes.

A figure is described by a picklable :class:`FigureSpec` (the name of a
:mod:`robowalk.plots` function, its arguments and the file to write); a
:class:`FigurePool` draws the specs in up to two worker processes while the parent goes
on with its own work, and waits for them before the results folder is finished.

The workers die with the parent: they ignore Ctrl-C (the parent handles it and ends
them), end on SIGTERM, and on Linux get SIGKILL when the parent dies (even by SIGKILL);
elsewhere they poll their parent and exit when it is gone. An error or interrupt in the
parent ends every worker, and waits for them, before the ``with`` block is left, so no
worker writes into a folder after the parent removed it.
"""

from __future__ import annotations

import contextlib
import multiprocessing
import os
import signal
import sys
import threading
import time
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from types import TracebackType
from typing import Any

__all__ = ["FigurePool", "FigureSpec", "default_workers", "draw"]

#: At most this many worker processes (the development machine has two cores).
MAX_WORKERS = 2


@dataclass(frozen=True)
class FigureSpec:
    """One figure to draw: ``robowalk.plots.<function>(*args, **kwargs)`` saved to ``path``.

    Attributes
    ----------
    function : str
        The name of a :mod:`robowalk.plots` function returning a figure.
    path : pathlib.Path
        The file to write (its format follows the suffix).
    args : tuple
        Positional arguments (picklable: analyses, results, strings).
    kwargs : dict
        Keyword arguments.
    """

    function: str
    path: Path
    args: tuple[Any, ...] = ()
    kwargs: Mapping[str, Any] = field(default_factory=dict)


def draw(spec: FigureSpec) -> Path:
    """Draws one figure and writes it (atomically), in this process.

    Parameters
    ----------
    spec : FigureSpec
        What to draw and where.

    Returns
    -------
    pathlib.Path
        The file written.
    """
    import robowalk.plots as plots

    fig = getattr(plots, spec.function)(*spec.args, **dict(spec.kwargs))
    plots.save(fig, spec.path)
    return spec.path


def default_workers() -> int:
    """The number of worker processes to use: two, or none on a one-core machine."""
    try:
        cores = len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        cores = os.cpu_count() or 1
    return min(MAX_WORKERS, cores) if cores > 1 else 0


def _context() -> Any:
    """'fork' where it is safe (Linux): a worker starts in milliseconds and shares the
    parent's imports; elsewhere 'spawn'."""
    if sys.platform.startswith("linux"):
        return multiprocessing.get_context("fork")
    return multiprocessing.get_context("spawn")


def _die_with_parent(parent: int) -> None:
    """Ends this process when ``parent`` dies (SIGKILL on Linux, else a watch thread)."""
    if sys.platform.startswith("linux"):
        with contextlib.suppress(Exception):
            import ctypes

            libc = ctypes.CDLL(None, use_errno=True)
            pr_set_pdeathsig = 1
            libc.prctl(pr_set_pdeathsig, int(signal.SIGKILL), 0, 0, 0)
    if os.getppid() != parent:  # the parent died before the line above
        os._exit(1)

    def watch() -> None:
        while True:
            time.sleep(0.5)
            if os.getppid() != parent:
                os._exit(1)

    threading.Thread(target=watch, name="robowalk-parent-watch", daemon=True).start()


_HELD = (signal.SIGINT, signal.SIGTERM)


@contextlib.contextmanager
def _signals_held() -> Iterator[None]:
    """Blocks SIGINT and SIGTERM in this thread for the block (POSIX); a signal that
    arrives meanwhile is delivered when the block ends."""
    if not hasattr(signal, "pthread_sigmask"):
        yield
        return
    previous = signal.pthread_sigmask(signal.SIG_BLOCK, _HELD)
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, previous)


def _init_worker(parent: int) -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C: the parent ends us
    signal.signal(signal.SIGTERM, signal.SIG_DFL)  # not the parent's handler (fork)
    if hasattr(signal, "pthread_sigmask"):  # forked while the parent held them
        signal.pthread_sigmask(signal.SIG_UNBLOCK, _HELD)
    _die_with_parent(parent)
    import matplotlib

    if "matplotlib.pyplot" in sys.modules:
        import matplotlib.pyplot as plt

        plt.switch_backend("Agg")  # never a window, whatever the parent used
    else:
        matplotlib.use("Agg")
        _skip_setter_docstrings()
    import robowalk.plots  # noqa: F401  (imported once per worker, before any figure)


def _skip_setter_docstrings() -> None:
    """Before pyplot's import, in a worker: matplotlib writes every Artist subclass's
    ``set`` docstring (a table of all its setters, ``matplotlib.artist.kwdoc``) as the
    class is defined, a sixth to a quarter of its import's CPU time here. A worker
    never reads a docstring, so it gets an empty one; nothing drawn depends on it."""
    try:
        import matplotlib.artist as mpl_artist
    except ImportError:  # pragma: no cover - matplotlib is a dependency
        return

    def no_table(artist: Any) -> str:
        return ""

    if callable(getattr(mpl_artist, "kwdoc", None)):
        mpl_artist.kwdoc = no_table


def _draw_in_worker(spec: FigureSpec) -> tuple[bool, Any]:
    """:func:`draw` in a worker: ``(True, path)``, or ``(False, the exception)``, so any
    exception (KeyboardInterrupt too) is raised again in the parent."""
    try:
        return True, draw(spec)
    except BaseException as e:
        return False, e


def _zygote(parent: int, workers: int, tasks: Any, results: Any) -> None:
    """The first worker: imports matplotlib once, then (on Linux) forks the other
    workers, which share those imports; every worker then draws tasks until ``None``.

    On SIGTERM it kills its workers, waits for them, and exits, so the parent knows no
    worker is left once this process is gone."""
    _init_worker(parent)
    children: list[int] = []

    def end(signum: int, frame: Any) -> None:
        for pid in children:
            with contextlib.suppress(OSError):
                os.kill(pid, signal.SIGKILL)
        for pid in children:
            with contextlib.suppress(OSError):
                os.waitpid(pid, 0)
        os._exit(128 + signum)

    signal.signal(signal.SIGTERM, end)
    me = os.getpid()
    forked = False
    if sys.platform.startswith("linux"):
        for _ in range(workers - 1):
            pid = os.fork()
            if pid == 0:
                signal.signal(signal.SIGTERM, signal.SIG_DFL)
                children.clear()
                _die_with_parent(me)
                forked = True
                break
            children.append(pid)
    _serve(tasks, results)
    if forked:
        os._exit(0)  # a plain fork: leave without the parent's exit handlers
    for pid in children:
        with contextlib.suppress(OSError):
            os.waitpid(pid, 0)


def _serve(tasks: Any, results: Any) -> None:
    while True:
        item = tasks.get()
        if item is None:
            return
        index, spec = item
        ok, value = _draw_in_worker(spec)
        try:
            results.put((index, ok, value))
        except Exception:  # an exception that does not pickle
            results.put((index, False, RuntimeError(f"{type(value).__name__}: {value}")))


class FigurePool:
    """Draws :class:`FigureSpec` s in worker processes (or in this one, with 0 workers).

    Use as a context manager around the command: the workers start (and import
    matplotlib, once: the first worker imports it, then forks the others) as soon as the
    pool is entered, so enter it before the long computation; :meth:`submit` the
    figures; :meth:`wait` for them. Leaving the block by an exception (Ctrl-C, SIGTERM,
    an error) ends the workers and waits for them to exit; :meth:`drawing` does that
    inside a results folder's block, before the folder is removed.

    Parameters
    ----------
    workers : int, optional
        Worker processes (default :func:`default_workers`); 0 draws in this process.
    """

    def __init__(self, workers: int | None = None) -> None:
        self.workers = default_workers() if workers is None else max(0, int(workers))
        self._process: Any = None
        self._tasks: Any = None
        self._results: Any = None
        self._outstanding = 0
        self._done: dict[int, Path] = {}
        self._submitted = 0
        self._serial: list[FigureSpec] = []

    def __enter__(self) -> FigurePool:
        if self.workers > 0:
            try:
                self._start()
            except BaseException:  # a Ctrl-C held while starting arrives here
                self.cancel()
                raise
        return self

    def _start(self) -> None:
        """Starts the first worker (it forks the others once matplotlib is imported)."""
        # Ctrl-C or SIGTERM wait until the worker runs: an interrupt in the middle of
        # starting it would leave it half set up
        with _signals_held():
            context = _context()
            self._tasks = context.Queue()
            self._tasks.cancel_join_thread()  # never wait at exit for a dead reader
            self._results = context.SimpleQueue()
            workers = self.workers if sys.platform.startswith("linux") else 1
            self._process = context.Process(
                target=_zygote,
                args=(os.getpid(), workers, self._tasks, self._results),
                name="robowalk-figures",
                daemon=True,
            )
            self._process.start()

    def submit(self, spec: FigureSpec) -> None:
        """Queues one figure (without workers: draws it now).

        Parameters
        ----------
        spec : FigureSpec
            The figure.
        """
        if self._process is None:
            draw(spec)
            self._serial.append(spec)
            return
        self._tasks.put((self._submitted, spec))
        self._submitted += 1
        self._outstanding += 1

    def wait(self) -> list[Path]:
        """Waits for every queued figure; a worker's error is raised here.

        Returns
        -------
        list of pathlib.Path
            The files written, in the order submitted.
        """
        done = [spec.path for spec in self._serial]
        self._serial.clear()
        while self._outstanding:
            while self._results.empty():
                if not self._process.is_alive():
                    raise RuntimeError("the figure workers ended unexpectedly")
                time.sleep(0.005)
            index, ok, value = self._results.get()
            self._outstanding -= 1
            if not ok:
                raise value
            self._done[index] = value
        done += [self._done[i] for i in sorted(self._done)]
        self._done.clear()
        return done

    @contextlib.contextmanager
    def drawing(self) -> Iterator[FigurePool]:
        """Ends the workers at once if the block fails (before its folder is removed).

        Yields
        ------
        FigurePool
            This pool.
        """
        try:
            yield self
        except BaseException:
            self.cancel()
            raise

    def cancel(self) -> None:
        """Ends the workers now (queued figures are dropped) and waits for them; it
        finishes even if interrupted again."""
        process, self._process = self._process, None
        self._outstanding = 0
        self._serial.clear()
        if process is None:
            return
        try:
            _end(process)
        except BaseException:
            _end(process)
            raise
        finally:
            self._close()

    def _close(self) -> None:
        for queue in (self._tasks, self._results):
            with contextlib.suppress(Exception):
                queue.close()

    def __exit__(
        self,
        kind: type[BaseException] | None,
        error: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        if kind is not None or self._process is None:
            self.cancel()
            return
        process = self._process
        try:
            for _ in range(self.workers):
                self._tasks.put(None)
            process.join()
            self._process = None
            self._close()
        except BaseException:
            self.cancel()
            raise


def _end(process: Any) -> None:
    """SIGTERM to the first worker (it kills and waits for the others), then waits."""
    if process.is_alive():
        process.terminate()
    process.join(5.0)
    if process.is_alive():
        process.kill()
        process.join(5.0)
