"""Hit rate of the swarm's settings: how often each search ends at the best known optimum.

For each candidate setting and each strategy, runs :func:`robowalk.optimize` with 500
particles and the candidate's settings (the paper's size is 100 iterations; strategy 1:
20 iterations per window sample) for every seed of ``--seeds`` and counts the runs
whose answer is within ``--tolerance`` (relative, default 0.1 %) of the best known
value: J₃ for HMIL, J₂ for whole-gait, the representative's J₂ for per-sample. HMIL
and whole-gait run ``--candidates``; strategy 1 runs ``--per-sample-candidates`` (its
defaults differ: one ring swarm, then its refinement, docs/model.md §11). The best
known value is the best over every run of every candidate and seed, checked for HMIL
and whole-gait against a dense ``robowalk.landscape`` (L, r) through the best design
(its best cell must not beat it). Wall time is the optimizer's own
(``OptimizeResult.wall_time``), minimum, median and maximum over the seeds, on
``RAYON_NUM_THREADS`` threads.

Run::

    RAYON_NUM_THREADS=2 python benches/hit_rate.py --seeds 100 --markdown
    RAYON_NUM_THREADS=2 python benches/hit_rate.py --seeds 100 --markdown --strategies per-sample
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from typing import Any

import numpy as np

import robowalk as rw

#: name → settings given to :func:`robowalk.optimize` (its defaults otherwise: 500
#: particles, 80 iterations, 8 swarms, no merge, a 10 000-evaluation polish).
CANDIDATES: dict[str, dict[str, Any]] = {
    "paper": {"swarms": 1, "polish": 0, "merge_after": -1, "iterations": 100},
    "paper+polish": {"swarms": 1, "polish": 10000, "merge_after": -1, "iterations": 100},
    "4 merge@30 150 it polish 1k": {
        "swarms": 4,
        "merge_after": 30,
        "iterations": 150,
        "polish": 1000,
    },
    "4 merge@30 100 it": {"swarms": 4, "merge_after": 30, "iterations": 100},
    "4 swarms 100 it": {"swarms": 4, "iterations": 100},
    "8 swarms 80 it no polish": {"polish": 0},
    "8 swarms 60 it": {"iterations": 60},
    "6 swarms 80 it": {"swarms": 6},
    "default (8 swarms 80 it)": {},
}
#: Strategy 1's candidates (no commas in the names: ``--per-sample-candidates`` is a
#: comma-separated list), name → settings given to :func:`robowalk.optimize` (its
#: defaults otherwise: 500 particles, 20 iterations per sample, one swarm in a ring, the
#: refinement with a 16 000-evaluation polish; ``polish`` 0: unrefined).
PER_SAMPLE_CANDIDATES: dict[str, dict[str, Any]] = {
    "paper (1 global swarm; unrefined)": {"swarms": 1, "topology": "global", "polish": 0},
    "former default (4 global swarms; unrefined)": {
        "swarms": 4,
        "topology": "global",
        "polish": 0,
    },
    "1 global swarm; refined": {"swarms": 1, "topology": "global"},
    "4 global swarms; refined": {"swarms": 4, "topology": "global"},
    "1 ring swarm; unrefined": {"polish": 0},
    "1 ring swarm; refined; polish 8000": {"polish": 8000},
    "default (1 ring swarm; refined)": {},
    "default; 10 iterations per sample": {"iterations_per_sample": 10},
}
STRATEGIES = ("hmil", "whole-gait", "per-sample")


def run(aug: rw.AugmentedModel, strategy: str, seeds: range, settings: dict[str, Any]) -> list:
    out = []
    for seed in seeds:
        r = rw.optimize(aug, strategy=strategy, seed=seed, **settings)
        out.append((r.fun if r.violation == 0 else np.inf, r.wall_time, len(r.basins)))
    return out


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=100)
    parser.add_argument("--tolerance", type=float, default=1e-3)
    parser.add_argument("--candidates", default=",".join(CANDIDATES))
    parser.add_argument("--per-sample-candidates", default=",".join(PER_SAMPLE_CANDIDATES))
    parser.add_argument("--strategies", default=",".join(STRATEGIES))
    parser.add_argument("--markdown", action="store_true")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    strategies = [s for s in args.strategies.split(",") if s]
    chosen = {"per-sample": args.per_sample_candidates}
    names = {s: [c for c in chosen.get(s, args.candidates).split(",") if c] for s in strategies}
    table = {s: PER_SAMPLE_CANDIDATES if s == "per-sample" else CANDIDATES for s in strategies}
    model = rw.HumanModel.default()
    aug = rw.AugmentedModel(model, rw.Gait.default(model), 0.33)
    seeds = range(args.seeds)
    start = time.perf_counter()
    runs = {(n, s): run(aug, s, seeds, table[s][n]) for s in strategies for n in names[s]}
    best = {s: min(f for n in names[s] for f, _, _ in runs[(n, s)]) for s in strategies}
    checks = {}
    for s in strategies:
        if s == "per-sample":
            continue
        land = rw.landscape(aug, strategy=s, resolution=(161, 161), fixed=_best_design(aug, s))
        checks[s] = float(land.best_cost)
    rows = []
    for s in strategies:
        for n in names[s]:
            fun = np.array([f for f, _, _ in runs[(n, s)]])
            wall = np.array([w for _, w, _ in runs[(n, s)]])
            hits = int(np.sum(fun <= best[s] * (1 + args.tolerance)))
            rows.append(
                {
                    "candidate": n,
                    "strategy": s,
                    "hits": hits,
                    "seeds": len(seeds),
                    "wall_min_ms": 1e3 * float(wall.min()),
                    "wall_median_ms": 1e3 * float(np.median(wall)),
                    "wall_max_ms": 1e3 * float(wall.max()),
                    "worst": float(fun.max()),
                }
            )
    if args.json:
        print(json.dumps({"best": best, "landscape_best": checks, "rows": rows}, indent=2))
        return 0
    print(f"best known: {best}; landscape best cells: {checks}")
    if args.markdown:
        print("| candidate | strategy | hits | min (ms) | median (ms) | max (ms) | worst / best |")
        print("|---|---|---|---|---|---|---|")
    for r in rows:
        ratio = r["worst"] / best[r["strategy"]]
        if args.markdown:
            print(
                f"| {r['candidate']} | {r['strategy']} | {r['hits']}/{r['seeds']} | "
                f"{r['wall_min_ms']:.1f} | {r['wall_median_ms']:.1f} | {r['wall_max_ms']:.1f} | "
                f"{ratio:.4f} |"
            )
        else:
            print(
                f"{r['candidate']:44s} {r['strategy']:11s} {r['hits']:3d}/{r['seeds']} "
                f"{r['wall_min_ms']:7.1f} {r['wall_median_ms']:7.1f} {r['wall_max_ms']:7.1f} ms"
                f"  worst/best {ratio:.4f}"
            )
    print(f"total {time.perf_counter() - start:.1f} s", file=sys.stderr)
    return 0


def _best_design(aug: rw.AugmentedModel, strategy: str) -> rw.Design:
    r = rw.optimize(
        aug, strategy=strategy, swarms=8, merge_after=50, particles=2000, iterations=300
    )
    return r.x


if __name__ == "__main__":
    sys.exit(main())
