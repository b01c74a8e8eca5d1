"""Whole-process timings of the ``robowalk`` command line.

Each case is run as a fresh process (``python -m robowalk ...``, interpreter start,
imports, the work, the figures, report.html, exit), several times, alternating the
cases so that a change in the machine's load hits them alike; the table gives the
median, the fastest and the slowest run of the wall time, the same of the CPU time
(user + system of the process and of every worker it waited for, from ``wait4``: on a
shared machine the load inflates it much less than the wall time), and the load average
before and after.

    python benches/cli_timing.py                 # 5 runs of each case
    python benches/cli_timing.py --runs 3 --json /tmp/cli_timing.json
    python benches/cli_timing.py --case compare --versions old=/tmp/old/python new=python

robowalk's modules are compiled to bytecode first (as an installed wheel has them;
``--no-bytecode`` to time the first run of a fresh checkout where
``PYTHONDONTWRITEBYTECODE`` is set).

Cases: ``robowalk compare`` (default: tables, the five summary figures, report.html),
``--no-figures``, ``--all-figures`` (also each design's four figures), and
``python -c "import robowalk"``. Every compare writes into a fresh temporary folder.
``--versions NAME=DIR ...`` runs each case once per version (``PYTHONPATH=DIR``, the
versions alternated run by run): an A/B of two checkouts in the same minutes.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

CASES: dict[str, list[str]] = {
    "compare": ["-m", "robowalk", "compare", "-q"],
    "compare --no-figures": ["-m", "robowalk", "compare", "-q", "--no-figures"],
    "compare --all-figures": ["-m", "robowalk", "compare", "-q", "--all-figures"],
    "import robowalk": ["-c", "import robowalk"],
}


HEADINGS = ("wall median (s)", "wall min (s)", "wall max (s)", "CPU median (s)", "CPU min (s)")


def _once(argv: list[str], out: Path | None, env: dict[str, str] | None) -> tuple[float, float]:
    """Wall and CPU seconds of one whole process (fails loudly if the process fails).

    The CPU time is the user + system time of the process and of the children it
    waited for (the figure workers), as ``wait4`` reports it."""
    command = [sys.executable, *argv] + (["--out", str(out)] if out is not None else [])
    with tempfile.TemporaryFile() as err:
        start = time.perf_counter()
        process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=err, env=env)
        _, status, usage = os.wait4(process.pid, 0)
        wall = time.perf_counter() - start
        process.returncode = os.waitstatus_to_exitcode(status)
        if process.returncode != 0:
            err.seek(0)
            raise RuntimeError(
                f"{' '.join(command)} failed ({process.returncode}):\n"
                + err.read().decode(errors="replace")
            )
    return wall, usage.ru_utime + usage.ru_stime


def measure(
    runs: int, cases: list[str], versions: dict[str, str | None]
) -> dict[str, dict[str, list[float]]]:
    """``runs`` timings of every case (and version), the cases alternated.

    Parameters
    ----------
    runs : int
        Runs per case.
    cases : list of str
        The names of the cases (keys of :data:`CASES`).
    versions : dict of str to (str or None)
        Version name → its ``PYTHONPATH`` (None: the environment's).

    Returns
    -------
    dict of str to dict
        Row name → ``{"wall": [...], "cpu": [...]}`` (s).
    """
    rows = [(case, version) for case in cases for version in versions]
    times: dict[str, dict[str, list[float]]] = {}
    with tempfile.TemporaryDirectory(prefix="robowalk-cli-timing-") as tmp:
        for i in range(runs):
            for case, version in rows:
                name = case if len(versions) == 1 else f"{case} [{version}]"
                env = None
                if versions[version] is not None:
                    env = dict(os.environ, PYTHONPATH=str(versions[version]))
                slug = f"{case}-{version}".replace(" ", "_").replace("-", "")
                out = None if case.startswith("import") else Path(tmp) / f"run{i}-{slug}"
                wall, cpu = _once(CASES[case], out, env)
                row = times.setdefault(name, {"wall": [], "cpu": []})
                row["wall"].append(wall)
                row["cpu"].append(cpu)
    return times


def _version(text: str) -> tuple[str, str]:
    name, sep, path = text.partition("=")
    if not sep or not name:
        raise argparse.ArgumentTypeError(f"expected NAME=DIR, got {text!r}")
    return name, str(Path(path).absolute())


def _compile_bytecode(env: dict[str, str] | None) -> None:
    """Compiles the robowalk package the runs will import to ``__pycache__``, as a wheel's
    installation does (pip compiles at install). Without it, where
    ``PYTHONDONTWRITEBYTECODE`` is set (this machine's shell sets it), every run would
    compile robowalk's modules again: 0.1–0.3 s of CPU time no installed copy pays."""
    code = "import os, robowalk; print(os.path.dirname(robowalk.__file__))"
    where = subprocess.run(
        [sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True
    ).stdout.strip()
    subprocess.run([sys.executable, "-m", "compileall", "-q", where], env=env, check=True)


def main(argv: list[str] | None = None) -> int:
    """Runs the timings and prints the table.

    Parameters
    ----------
    argv : list of str, optional
        Command-line arguments (``--runs``, ``--case``, ``--versions``, ``--json``).

    Returns
    -------
    int
        0.
    """
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", type=int, default=5, help="runs per case (default 5)")
    parser.add_argument(
        "--case",
        action="append",
        choices=sorted(CASES),
        default=None,
        help="time only this case (repeatable; default: every case)",
    )
    parser.add_argument(
        "--versions",
        nargs="+",
        type=_version,
        default=None,
        metavar="NAME=DIR",
        help="A/B: run every case with PYTHONPATH=DIR for each version, alternated",
    )
    parser.add_argument("--json", type=Path, default=None, help="also save the results here")
    parser.add_argument(
        "--no-bytecode",
        dest="bytecode",
        action="store_false",
        help="do not compile robowalk's modules first (each run then compiles them again "
        "where PYTHONDONTWRITEBYTECODE is set, as in this machine's shell)",
    )
    args = parser.parse_args(argv)
    cases = args.case or list(CASES)
    versions: dict[str, str | None] = dict(args.versions) if args.versions else {"": None}
    for path in versions.values():
        env = None if path is None else dict(os.environ, PYTHONPATH=path)
        if args.bytecode:
            _compile_bytecode(env)
        _once(CASES["import robowalk"], None, env)  # warm the file cache once
    load_before = os.getloadavg()
    times = measure(args.runs, cases, versions)
    load_after = os.getloadavg()
    print(f"{args.runs} runs each, {sys.executable}, {os.cpu_count()} cores")
    print(
        f"load average before {load_before[0]:.2f} {load_before[1]:.2f} {load_before[2]:.2f}, "
        f"after {load_after[0]:.2f} {load_after[1]:.2f} {load_after[2]:.2f}"
    )
    width = max(24, *(len(name) for name in times))
    print(f"| {'case':<{width}} | " + " | ".join(HEADINGS) + " |")
    print(f"|{'-' * (width + 2)}|" + "|".join("-" * (len(h) + 1) + ":" for h in HEADINGS) + "|")
    summary = {}
    for name, row in times.items():
        wall, cpu = row["wall"], row["cpu"]
        med, lo, hi = statistics.median(wall), min(wall), max(wall)
        cmed, clo = statistics.median(cpu), min(cpu)
        summary[name] = {
            "median": med,
            "min": lo,
            "max": hi,
            "runs": wall,
            "cpu_median": cmed,
            "cpu_min": clo,
            "cpu_runs": cpu,
        }
        values = (med, lo, hi, cmed, clo)
        cells = [f"{v:{len(h)}.2f}" for v, h in zip(values, HEADINGS, strict=True)]
        print(f"| {name:<{width}} | " + " | ".join(cells) + " |")
    if args.json is not None:
        data = {"cases": summary, "load_before": load_before, "load_after": load_after}
        args.json.write_text(json.dumps(data, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
