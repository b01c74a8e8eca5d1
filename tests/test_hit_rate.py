"""The default search ends at the optimum whatever the seed (issue 11).

Over seeds 0–99 at the default size (500 particles in 8 independent swarms, 80
iterations, then the polish from each basin's best, docs/model.md §10), HMIL's and
whole-gait's best cost must be within 0.1 % of the best known value for at least 99
seeds (measured: 100 of 100 each, and 300 of 300 each on seeds 100–399). The best
known values are the best over every run of ``benches/hit_rate.py`` and of the default
search with a 40 000-evaluation polish (seeds 0–99; the best: HMIL seed 43, whole-gait
seed 84), checked against dense ``robowalk.landscape`` grids through those designs
(1001 × 1001 cells of 20 × 60 µm in (L, r) around the optimum, and of (R, θopt) near
their bounds): no cell is better. The table is in ``benches/README.md``. The paper's
plain PSO (one swarm, 100 iterations) ends in J₃'s worse basin (L = 0.65 m, r = 0.33 m,
J₃ ≈ 107 205) for about half the seeds.

Strategy 1 (per-sample; 1 swarm in a ring, 20 iterations per sample, then its
refinement: the optima shared among the samples and the two best on the window polished
on their own sample, docs/model.md §11) is held to the same goal over seeds 0–99: its
representative's J₂ within 0.1 % of the best known for at least 99 (measured: 100 of
100, and 200 of 200 on seeds 100–299). Its best known value is still the best over
every run, refined or not: 185 553.93, from the paper's unrefined PSO (one global
swarm, seed 75), whose optimum at the 22nd window sample was only a local optimum of
that sample's J₁ (799.57; the sample's best is 437.58, at L = 0.65 m), close to J₂'s
optimum (185 549.13, a lower bound for any representative). The refined runs (seeds
0–299) all end at the 24th window sample's optimum, J₂ 185 638.9–185 649.1 (median
185 639.5), at most 0.051 % above it: the exact optimum of J₁ at that sample (a
401 × 401 (L, r) grid refined five times around it, R and θopt on their bounds, ends at
J₁ 6 385.0024, J₂ 185 639.395; no cell of a 41⁴ grid of the whole box is better at that
sample).

The whole module takes about 21 s (the 300 runs, straight from the core, no analysis;
per-sample's 100 about 7.5 s).
"""

from __future__ import annotations

import inspect

import numpy as np
import pytest

import robowalk as rw

#: Best known costs on the bundled walk (SSP_L window, p = 0.33, default bounds): J₃,
#: J₂, and the J₂ of strategy 1's representative design.
BEST_KNOWN = {
    "hmil": 95286.64229510876,
    "whole-gait": 185549.12979323787,
    "per-sample": 185553.92651510722,
}
TOLERANCE = 1e-3


def _core_runs(aug: rw.AugmentedModel, strategy: str, seeds: range) -> np.ndarray:
    """The best cost of each seed's run (inf when infeasible) with optimize's defaults,
    straight from the core (no analysis of the best design: the test is about the
    search)."""
    from robowalk.augmented import cost_spec
    from robowalk.design import bounds_arrays
    from robowalk.optimize import (
        PER_SAMPLE_POLISH,
        PER_SAMPLE_SWARMS,
        PER_SAMPLE_TOPOLOGY,
        STRATEGIES,
        SWARM_DEFAULTS,
    )

    defaults = inspect.signature(rw.optimize).parameters
    _, lower, upper = bounds_arrays(None, False, aug.device)
    idx = aug.window("SSP_L").tolist()
    spec = cost_spec(STRATEGIES[strategy], None, None)
    per_sample = defaults["iterations_per_sample"].default
    out = []
    for seed in seeds:
        settings = {
            "particles": defaults["particles"].default,
            "iterations": defaults["iterations"].default,
            "seed": seed,
            **SWARM_DEFAULTS,
        }
        if strategy == "per-sample":
            settings.update(
                swarms=PER_SAMPLE_SWARMS, topology=PER_SAMPLE_TOPOLOGY, polish=PER_SAMPLE_POLISH
            )
        raw = aug._core.optimize(strategy, idx, (lower, upper), spec, settings, per_sample, None)
        ev = raw["evaluation"]
        out.append(ev["cost"] if ev["violation"] == 0 else np.inf)
    return np.array(out)


# Measured (benches/README.md, "Hit rate"): 100 hits in seeds 0–99 for each strategy
# (the paper's PSO: 52, 90 and 55; strategy 1's former default, 4 global swarms
# unrefined: 59).
@pytest.mark.parametrize(
    ("strategy", "seeds", "misses"),
    [("hmil", 100, 1), ("whole-gait", 100, 1), ("per-sample", 100, 1)],
)
def test_the_default_search_finds_the_best_known_optimum_for_almost_every_seed(
    aug, strategy, seeds, misses
):
    cost = _core_runs(aug, strategy, range(seeds))
    best = BEST_KNOWN[strategy]
    # Nothing beats the best known value by more than the tolerance (else update it).
    assert cost.min() >= best * (1 - TOLERANCE)
    missed = np.flatnonzero(cost > best * (1 + TOLERANCE))
    assert missed.size <= misses, (strategy, missed.tolist(), cost[missed].tolist())
