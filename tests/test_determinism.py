"""Determinism and thread safety.

* The same seed gives a bit-identical OptimizeResult (x, fun, history, analysis) with
  RAYON_NUM_THREADS=1 and =2, for the three strategies at reduced size (subprocesses:
  rayon's global pool is fixed per process).
* Concurrent calls from Python threads (ThreadPoolExecutor) give the same results as
  serial calls, and the core releases the GIL while it computes (a Python thread keeps
  running during a long core call).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

import robowalk as rw

# Reduced sizes: strategy 1 on the first 4 samples of the window.
RUN = r"""
import json, sys
import numpy as np
import robowalk as rw

model = rw.HumanModel.default()
gait = rw.Gait.default(model)
aug = rw.AugmentedModel(model, gait)
window = aug.window("SSP_L")
out = {}
for strategy, kw in (
    ("hmil", {"particles": 40, "iterations": 12}),
    ("whole-gait", {"particles": 40, "iterations": 12}),
    ("per-sample", {"particles": 20, "iterations": 1, "iterations_per_sample": 3,
                    "window": window[:4], "merge_after": 5, "swarms": 4}),
    # the default strategy 1: one ring swarm, then the refinement's polish
    ("per-sample-refined", {"particles": 20, "iterations": 1, "iterations_per_sample": 3,
                            "window": window[:6], "polish": 2000}),
    ("hmil-extended", {"particles": 30, "iterations": 8, "extended": True}),
    # Every swarm setting: swarms merging mid-run, the ring, the polish.
    ("hmil-merge-polish", {"particles": 40, "iterations": 12, "merge_after": 6,
                           "polish": 300}),
    ("whole-gait-ring", {"particles": 40, "iterations": 12, "swarms": 3,
                         "topology": "ring", "merge_after": -1}),
):
    name = strategy.removesuffix("-extended").removesuffix("-merge-polish")
    name = name.removesuffix("-ring").removesuffix("-refined")
    r = rw.optimize(aug, strategy=name, seed=7, progress=False, **kw)
    a = r.analysis
    out[strategy] = {
        "x": r.x.to_vector(extended=True).tobytes().hex(),
        "fun": float(r.fun).hex(),
        "violation": float(r.violation).hex(),
        "nfev": r.nfev,
        "basins": [(b.fun.hex(), b.swarms) for b in r.basins],
        "history": {k: np.ascontiguousarray(v).tobytes().hex() for k, v in r.history.items()},
        "motor_torque": np.ascontiguousarray(a.motor_torque).tobytes().hex(),
        "knee_torque": np.ascontiguousarray(a.knee_torque).tobytes().hex(),
        "per_sample": None if r.per_sample is None else
            np.ascontiguousarray(r.per_sample.optima).tobytes().hex(),
    }
# Batch inverse dynamics and a vectorized evaluation too (both parallel in Rust).
rng = np.random.default_rng(3)
q = rng.uniform(-1, 1, (5000, 10)); q[:, 2] += 1.0
tau = model.inverse_dynamics(q, q * 0.3, q * 2.0)
out["inverse_dynamics"] = tau.tobytes().hex()
designs = np.column_stack([rng.uniform(0.3, 0.6, 500), rng.uniform(0.3, 0.7, 500),
                           rng.uniform(0.15, 0.5, 500), rng.uniform(0.2, 0.8, 500)])
scores = aug.evaluate(designs, window="all")
out["evaluate"] = np.ascontiguousarray(scores["cost"]).tobytes().hex()
json.dump(out, sys.stdout)
"""


def _run(threads: int) -> dict:
    env = {**os.environ, "RAYON_NUM_THREADS": str(threads)}
    proc = subprocess.run(
        [sys.executable, "-c", RUN], capture_output=True, text=True, env=env, timeout=300
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    return json.loads(proc.stdout)


@pytest.fixture(scope="module")
def by_threads() -> dict[int, dict]:
    with ThreadPoolExecutor(2) as pool:
        one, two = pool.map(_run, (1, 2))
    return {1: one, 2: two}


@pytest.mark.parametrize(
    "key",
    [
        "hmil",
        "whole-gait",
        "per-sample",
        "per-sample-refined",
        "hmil-extended",
        "hmil-merge-polish",
        "whole-gait-ring",
    ],
)
def test_same_seed_same_result_on_1_and_2_threads(by_threads, key: str) -> None:
    one, two = by_threads[1][key], by_threads[2][key]
    assert one["x"] == two["x"]
    assert one["fun"] == two["fun"] and one["violation"] == two["violation"]
    assert one["nfev"] == two["nfev"]
    assert one["history"] == two["history"]
    assert one["motor_torque"] == two["motor_torque"]
    assert one["knee_torque"] == two["knee_torque"]
    assert one["per_sample"] == two["per_sample"]


@pytest.mark.parametrize("key", ["inverse_dynamics", "evaluate"])
def test_batched_core_calls_do_not_depend_on_threads(by_threads, key: str) -> None:
    assert by_threads[1][key] == by_threads[2][key]


# -- Python threads ------------------------------------------------------------------------


def _signature(r: rw.OptimizeResult) -> tuple:
    return (
        r.x.to_vector(extended=True).tobytes(),
        float(r.fun),
        r.nfev,
        tuple(np.ascontiguousarray(v).tobytes() for v in r.history.values()),
        np.ascontiguousarray(r.analysis.motor_torque).tobytes(),
    )


def test_concurrent_optimizations_equal_serial_ones(aug) -> None:
    jobs = [
        {"strategy": s, "seed": seed, "particles": 30, "iterations": 6}
        for s in ("hmil", "whole-gait")
        for seed in (0, 1, 2)
    ]
    jobs.append(
        {
            "strategy": "per-sample",
            "seed": 4,
            "particles": 15,
            "iterations": 1,
            "iterations_per_sample": 2,
            "window": aug.window("SSP_L")[:3],
        }
    )
    serial = [_signature(rw.optimize(aug, progress=False, **kw)) for kw in jobs]
    with ThreadPoolExecutor(4) as pool:
        parallel = list(
            pool.map(lambda kw: _signature(rw.optimize(aug, progress=False, **kw)), jobs)
        )
    assert parallel == serial


def test_concurrent_inverse_dynamics_equal_serial(model) -> None:
    rng = np.random.default_rng(0)
    batches = []
    for _ in range(8):
        q = rng.uniform(-1, 1, (2000, model.dof))
        batches.append((q, rng.uniform(-3, 3, q.shape), rng.uniform(-20, 20, q.shape)))
    serial = [model.inverse_dynamics(*b).tobytes() for b in batches]
    with ThreadPoolExecutor(4) as pool:
        parallel = list(pool.map(lambda b: model.inverse_dynamics(*b).tobytes(), batches))
    assert parallel == serial


def test_concurrent_gait_and_analysis(model, aug) -> None:
    design = rw.Design.intuitive()

    def work(i: int) -> bytes:
        if i % 2:
            g = rw.Gait.default(model)
            return np.ascontiguousarray(g.qdd).tobytes()
        return np.ascontiguousarray(
            rw.analyze(aug, design=design, window="all").knee_torque
        ).tobytes()

    serial = [work(i) for i in range(6)]
    with ThreadPoolExecutor(3) as pool:
        assert list(pool.map(work, range(6))) == serial


def test_core_releases_the_gil(aug) -> None:
    """While a long optimization runs in a thread, a pure-Python loop in this thread keeps
    running at a good fraction of its unhindered speed (it would stall on a held GIL)."""

    def count(seconds: float) -> int:
        n, end = 0, time.perf_counter() + seconds
        while time.perf_counter() < end:
            n += 1
        return n

    baseline = count(0.3)
    done = threading.Event()

    def optimize() -> None:
        try:
            # Big swarm: each PSO iteration is one long core call between the brief
            # GIL re-acquisitions for the progress check.
            rw.optimize(aug, particles=20000, iterations=20, progress=False, window="all")
        finally:
            done.set()

    worker = threading.Thread(target=optimize)
    start = time.perf_counter()
    worker.start()
    time.sleep(0.05)
    during = count(0.3)
    still_running = not done.is_set()
    worker.join()
    elapsed = time.perf_counter() - start
    assert still_running, f"the optimization finished too soon ({elapsed:.2f} s) to tell"
    # With the GIL held the loop would get only the slices between iterations.
    print(f"python loop during the core call: {during / baseline:.0%} of its unhindered speed")
    assert during > 0.15 * baseline, (during, baseline)
