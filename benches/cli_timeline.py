"""Where the time of one ``robowalk compare`` goes: a timeline of the parent and the workers.

Runs ``robowalk compare`` in this process with the command line's own code, timing its
stages (the import, reading the files, each optimization, writing the results, waiting
for the figures) in the parent and, in each figure worker, its start-up (matplotlib's
import) and every figure it draws. The times are seconds since this script started, so
the critical path can be read off: a figure cannot start before its worker is ready
and its result exists.

    python benches/cli_timeline.py                  # default compare
    python benches/cli_timeline.py --no-figures     # any compare options after the script

Timings depend on the machine's load: run ``python benches/calibrate_cpu.py`` beside it
(about 0.9 s when the machine is quiet).
"""

from __future__ import annotations

import importlib
import os
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

T0 = time.time()
_LOG = Path(tempfile.gettempdir()) / f"robowalk-timeline-{os.getpid()}.log"


def _log(what: str) -> None:
    with _LOG.open("a") as f:  # one line per event, appended by every process
        f.write(f"{time.time() - T0:7.3f}  {os.getpid():>7}  {what}\n")


def _timed(owner: Any, name: str) -> None:
    """Replaces ``owner.name`` with a wrapper that logs its begin and end."""
    inner = getattr(owner, name)

    def wrapper(*args: Any, **kwargs: Any) -> Any:
        _log(f"{name} begin")
        try:
            return inner(*args, **kwargs)
        finally:
            _log(f"{name} end")

    setattr(owner, name, wrapper)


def _instrument() -> Any:
    from robowalk import _figures, cli

    optimize = importlib.import_module("robowalk.optimize")
    draw = _figures.draw

    def traced_draw(spec: Any) -> Any:
        _log(f"draw {Path(spec.path).name} begin")
        try:
            return draw(spec)
        finally:
            _log(f"draw {Path(spec.path).name} end")

    _figures.draw = traced_draw  # the workers are forked after this: they inherit it
    _timed(_figures, "_init_worker")
    _timed(optimize, "optimize")
    for name in ("_load", "_write_comparison", "_finish_folder"):
        _timed(cli, name)
    _timed(_figures.FigurePool, "wait")
    return cli


def main() -> int:
    _LOG.write_text("")
    _log("start")
    import robowalk  # noqa: F401

    _log("import robowalk end")
    cli = _instrument()
    with tempfile.TemporaryDirectory() as tmp:
        code = cli.main(["compare", "-q", *sys.argv[1:], "--out", str(Path(tmp) / "out")])
    _log("end")
    lines = _LOG.read_text().splitlines()
    _LOG.unlink()
    print("   time      pid  event")
    print("\n".join(sorted(lines, key=lambda line: float(line.split()[0]))))
    return code


if __name__ == "__main__":
    raise SystemExit(main())
