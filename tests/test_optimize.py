"""Design optimization on the bundled walk (docs/model.md §9–11, the paper's §4–5).

The qualitative results of the paper, checked at the paper's size (500 particles,
100 iterations; the whole comparison takes well under a second here): HMIL's optimum has
a lower mean knee torque than the whole-gait optimum, and both need a smaller motor than
the intuitive design.
"""

from __future__ import annotations

import re

import numpy as np
import pytest

import robowalk as rw


@pytest.fixture(scope="module")
def comparison(aug: rw.AugmentedModel) -> rw.Comparison:
    model, gait = aug.model, aug.gait
    return rw.compare(model, gait, progress=False)


def test_hmil_lowers_the_knee_torque_below_the_whole_gait_optimum(comparison):
    hmil = comparison.results["hmil"].analysis
    whole = comparison.results["whole-gait"].analysis
    assert hmil.mean_knee_torque[0] < whole.mean_knee_torque[0]


def test_optimized_designs_need_a_smaller_motor_than_the_intuitive_one(comparison):
    peak = comparison.intuitive.peak_motor_torque
    for name in ("hmil", "whole-gait", "per-sample"):
        assert comparison.results[name].analysis.peak_motor_torque < peak, name


def test_every_strategy_returns_a_feasible_design_inside_the_bounds(comparison):
    for name, res in comparison.results.items():
        assert res.success, (name, res.message)
        x = res.x
        for var, (lo, hi) in rw.DEFAULT_BOUNDS.items():
            assert lo <= getattr(x, var) <= hi, (name, var)
        assert x.LL1 >= 0.20 - 1e-12


def test_history_records_the_best_so_far(comparison):
    res = comparison.results["hmil"]
    cost, violation = res.history["cost"], res.history["violation"]
    # One entry per iteration after the initial swarm's, and one for the polish.
    n = res.settings["iterations"] + 1
    k = n + (res.settings["polish"] > 0)
    assert cost.shape == (k,) and res.history["x"].shape == (k, 4)
    feasible = violation == 0
    assert np.all(np.diff(cost[feasible]) <= 0)
    assert res.fun == cost[-1]
    np.testing.assert_allclose(
        res.history["x"][-1], [res.x.L, res.x.r, res.x.R, res.x.theta_opt_deg]
    )
    polish = res.settings["polish"]
    assert 500 * n <= res.nfev <= 500 * n + polish


def test_fun_is_the_analysis_cost_of_the_best_design(comparison):
    for res in comparison.results.values():
        assert res.analysis.evaluation["cost"] == pytest.approx(res.fun, rel=1e-12)


def test_per_sample_strategy_returns_one_optimum_per_window_sample(aug, comparison):
    res = comparison.results["per-sample"]
    ps = res.per_sample
    n = aug.window("SSP_L").size
    assert ps.optima.shape == (n, 4)
    assert ps.optima_cost.shape == (n,)
    assert 0 <= ps.representative < n
    np.testing.assert_allclose(ps.optima[ps.representative, :3], [res.x.L, res.x.r, res.x.R])
    # The mean of the optima falls between the two basins (docs/model.md §11).
    assert ps.mean_violation > 0
    assert np.all(ps.spread > 0)


def test_same_seed_same_result_other_seed_other_swarm(aug):
    kw = dict(strategy="hmil", particles=60, iterations=20, progress=False)
    a = rw.optimize(aug, seed=3, **kw)
    b = rw.optimize(aug, seed=3, **kw)
    c = rw.optimize(aug, seed=4, **kw)
    assert a.x == b.x and a.fun == b.fun
    np.testing.assert_array_equal(a.history["cost"], b.history["cost"])
    assert not np.array_equal(a.history["x"], c.history["x"])


def test_extended_design_moves_the_attachment_points_within_bounds(aug):
    res = rw.optimize(
        aug, strategy="whole-gait", particles=100, iterations=30, extended=True, progress=False
    )
    for var, (lo, hi) in rw.EXTENDED_BOUNDS.items():
        assert lo <= getattr(res.x, var) <= hi
    assert res.history["x"].shape[1] == 7


def test_callback_sees_every_iteration_and_stop_iteration_ends_the_run(aug):
    seen = []

    def callback(intermediate_result):
        r = intermediate_result
        seen.append((r.nit, r.total, r.fun, r.violation, r.nfev, r.x))
        if r.nit == 5:
            raise StopIteration

    res = rw.optimize(aug, particles=20, iterations=50, callback=callback)
    assert [s[:2] for s in seen] == [(i, 50) for i in range(1, 6)]
    # The run ends with the best so far, saying why (scipy's status 99).
    assert res.status == 99 and not res.success
    assert res.message.startswith("`callback` raised `StopIteration`")
    assert res.nit == 5 and res.fun == seen[-1][2] and res.x == seen[-1][5]
    assert res.nfev == seen[-1][4]


def test_a_callback_error_propagates(aug):
    def callback(intermediate_result):
        raise ValueError("boom")

    with pytest.raises(ValueError, match="boom"):
        rw.optimize(aug, particles=20, iterations=5, callback=callback)


def test_arguments_after_the_gait_are_keyword_only(aug):
    with pytest.raises(TypeError):
        rw.optimize(aug, None, "hmil")  # type: ignore[misc]
    with pytest.raises(TypeError):
        rw.compare(aug.model, aug.gait, 500)  # type: ignore[misc]


def test_weights_change_the_objective(aug):
    kw = dict(strategy="hmil", particles=100, iterations=40, progress=False)
    plain = rw.optimize(aug, **kw)
    with_fx = rw.optimize(aug, weights={"fx": 10.0}, **kw)
    assert with_fx.analysis.rms_horizontal_force < plain.analysis.rms_horizontal_force


def test_comparison_table_has_a_row_per_design(comparison):
    assert [r["design"] for r in comparison.rows] == [
        "intuitive",
        "per-sample",
        "whole-gait",
        "hmil",
    ]
    md = comparison.to_markdown()
    assert md.count("\n") == 6 and r"peak \|Tm\|" in md
    # A Markdown renderer splits rows at unescaped pipes: every row has the same cells.
    cells = [len(re.split(r"(?<!\\)\|", line)) for line in md.splitlines()]
    assert len(set(cells)) == 1, cells
    csv = comparison.to_csv().splitlines()
    assert len(csv) == 5 and csv[0].startswith("design,L,r,R")


def test_comparison_reports_the_stance_knee_over_the_same_samples(comparison):
    # The window is the left single support: the table names the left knee, and each
    # with/without pair is over the samples the design reaches.
    header = comparison.to_markdown().splitlines()[0]
    assert r"mean \|τ knee L\|" in header and "knee R" not in header
    for row, a in zip(
        comparison.rows,
        [comparison.intuitive, *(r.analysis for r in comparison.results.values())],
        strict=True,
    ):
        reach = a.reachable
        assert row["compared_samples"] == int(reach.sum())
        expected = np.mean(np.abs(a.knee_torque_without[reach, 0]))
        assert row["mean_knee_torque_left_without"] == pytest.approx(expected, rel=1e-12)


def test_the_default_run_reproduces_the_papers_claims(comparison):
    # The default search (seed 0, not the best of several seeds) ends in J₃'s best
    # basin: HMIL's knee torque and motor are below strategy 2's.
    hmil = comparison.results["hmil"].analysis
    whole = comparison.results["whole-gait"].analysis
    assert hmil.mean_knee_torque[0] < whole.mean_knee_torque[0]
    assert hmil.peak_motor_torque < whole.peak_motor_torque


def test_the_result_says_which_basins_the_swarms_ended_in(comparison):
    for name in ("hmil", "whole-gait"):
        res = comparison.results[name]
        basins = res.basins
        assert basins and sum(b.swarms for b in basins) == res.settings["swarms"]
        # Best first, and the first is the answer.
        assert basins[0].fun == res.fun and basins[0].x == res.x
        costs = [(b.violation, b.fun) for b in basins]
        assert costs == sorted(costs)
    ps = comparison.results["per-sample"]
    assert sum(b.swarms for b in ps.basins) == ps.per_sample.optima.shape[0]


def test_every_strategy_honours_the_time_budget(aug):
    """--particles 20000 --time-budget 0.2 ran 1.76 s in the per-sample strategy before."""
    for strategy in ("per-sample", "whole-gait", "hmil"):
        res = rw.optimize(aug, strategy=strategy, particles=20000, time_budget=0.2, progress=False)
        assert res.message.startswith("time budget used up"), (strategy, res.message)
        assert res.wall_time < 0.2 + 0.35, (strategy, res.wall_time)


def test_compare_hands_each_result_over_as_soon_as_it_is_ready(model, walk_gait):
    seen: list[tuple[str, float, int]] = []

    def on_result(name: str, result: rw.OptimizeResult) -> None:
        seen.append((name, result.fun, len(seen)))

    c = rw.compare(
        model, walk_gait, particles=40, iterations=5, iterations_per_sample=2, on_result=on_result
    )
    assert [s[0] for s in seen] == list(c.results)
    assert [s[1] for s in seen] == [r.fun for r in c.results.values()]
