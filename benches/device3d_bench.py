"""HMIL on the 3D user against the planar one: the optimizer's cost per particle-sample.

The device's fast path is design-free (docs/model.md §8, §16.10): the 3D user's size
(23 coordinates, the 6-D contact) lives in the precompute, so a particle-sample should
cost the same on both. Runs ``robowalk.optimize(aug, strategy="hmil")`` with the default
search for several seeds, alternating

* the 3D user (gait2354's subject01 on the bundled 3D walk, its complete right single
  support: 27 samples),
* the planar user (the paper's model on the bundled planar walk) on the first 27 samples
  of its right single support (the same window length), and
* the planar user on its whole right single support (53 samples),

and prints, per case, the minimum and median over seeds of ``wall_time / (nfev ·
samples)`` and the ratio of each planar case to the 3D one. The same number of samples
compares like with like: a shorter window spends more of each evaluation on the
per-design work (the leg geometry, the swarm's update).

Run::

    python benches/device3d_bench.py --seeds 10 --rounds 3
"""

from __future__ import annotations

import argparse
import os

import numpy as np

import robowalk as rw
from robowalk import datasets


def _per_particle_sample(aug: rw.AugmentedModel, window: object, seeds: range) -> list[float]:
    n = len(aug.window(window))
    out = []
    for seed in seeds:
        r = rw.optimize(aug, strategy="hmil", window=window, seed=seed)
        out.append(r.wall_time / (r.nfev * n) * 1e9)
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=8, help="seeds per case and round")
    parser.add_argument("--rounds", type=int, default=3, help="rounds of the alternation")
    args = parser.parse_args()
    model3 = rw.ExactModel.from_osim(datasets.WALK3D_MODEL)
    gait3 = rw.Gait.from_opensim(datasets.WALK3D_MOTION, datasets.WALK3D_GRF, model=model3)
    planar = rw.HumanModel.default()
    aug_p = rw.AugmentedModel(planar, rw.Gait.default(planar))
    cases = {
        "3D user, SSP_R (27)": (rw.AugmentedModel(model3, gait3), "SSP_R"),
        "planar, 27 of SSP_R": (aug_p, aug_p.window("SSP_R")[:27]),
        "planar, SSP_R (53)": (aug_p, "SSP_R"),
    }
    times: dict[str, list[float]] = {name: [] for name in cases}
    seeds = range(args.seeds)
    for _ in range(args.rounds):
        for name, (aug, window) in cases.items():
            times[name] += _per_particle_sample(aug, window, seeds)
    load = os.getloadavg()[0]
    base = float(np.median(times["3D user, SSP_R (27)"]))
    print(f"{args.rounds} rounds × {args.seeds} seeds, load average {load:.2f}")
    print("| case | min (ns) | median (ns) | median / 3D |")
    print("|---|---:|---:|---:|")
    for name, t in times.items():
        med = float(np.median(t))
        print(f"| {name} | {min(t):.1f} | {med:.1f} | {med / base:.2f} |")


if __name__ == "__main__":
    main()
