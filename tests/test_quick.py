"""'Quick': ``import robowalk`` stays light, and what replaced scipy on the default path
gives scipy's bits."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from robowalk import smoothing


def test_import_robowalk_imports_neither_scipy_nor_matplotlib():
    code = (
        "import sys, robowalk, robowalk.cli, robowalk.report, robowalk.config; "
        "print(sorted(m for m in ('scipy', 'matplotlib') if m in sys.modules))"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == "[]"


@pytest.mark.parametrize("seed", range(5))
def test_iir_pass_is_scipy_lfilter_bit_for_bit(seed):
    signal = pytest.importorskip("scipy.signal")
    rng = np.random.default_rng(seed)
    x = rng.normal(size=(301, 11)) * rng.uniform(0.1, 100.0)
    num, den = smoothing._butter3_coefficients(1 / 60, rng.uniform(1.0, 20.0))
    zi = rng.normal(size=(3, 11))
    expected, _ = signal.lfilter(num, den, x, axis=0, zi=zi)
    assert np.array_equal(smoothing._lfilter(num, den, x, zi), expected)


def test_the_3d_model_is_imported_on_first_use():
    code = (
        "import sys, robowalk, robowalk.cli\n"
        "print('robowalk.exact_model' in sys.modules, 'robowalk.io.osim.exact' in sys.modules)\n"
        "from robowalk import ExactModel, InverseDynamicsSetup, PopulationResult, adjustable\n"
        "import robowalk.exact_model as em, robowalk.sweep\n"
        "print(ExactModel is em.ExactModel is robowalk.ExactModel, callable(robowalk.sweep))\n"
        "print(all(n in dir(robowalk) for n in robowalk.__all__))"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    assert result.stdout.split() == ["False", "False", "True", "True", "True"]
    import robowalk

    with pytest.raises(AttributeError, match="no attribute 'nothing'"):
        robowalk.nothing  # noqa: B018


def test_preloaded_scipy_is_the_module_smooth_scipy_uses():
    smoothing.preload_scipy("interpolate")
    module = smoothing._scipy("interpolate")
    assert module is sys.modules["scipy.interpolate"]
    assert hasattr(module, "make_interp_spline")


def test_compare_without_figures_never_imports_scipy(tmp_path):
    # OpenSim's pipeline (filter and natural splines) runs without scipy: its import
    # (~0.4 s) was the longest step of a compare before the optimizations
    code = (
        "import sys, robowalk.cli as cli\n"
        f"code = cli.main(['compare', '-q', '--no-figures', '--iterations', '5', "
        f"'--particles', '40', '--iterations-per-sample', '2', '--out', {str(tmp_path / 'c')!r}])\n"
        "print(sorted(m for m in ('scipy', 'matplotlib') if m in sys.modules))"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip().splitlines()[-1] == "[]"


def _scipy_natural_spline(x, y, m, t, nu):
    """The same natural spline through scipy: ``make_interp_spline`` of degree 2m−1 with
    derivatives m … 2m−2 zero at both ends, continued outside as the Taylor polynomial
    of degree m−1 at the nearer end."""
    import math

    interpolate = pytest.importorskip("scipy.interpolate")
    k = 2 * m - 1
    zero = np.zeros(y.shape[1])
    bc = [(d, zero) for d in range(m, k)] if m > 1 else None
    spl = interpolate.make_interp_spline(x, y, k=k, bc_type=(bc, bc) if bc else None, axis=0)
    out = np.asarray(spl(t, nu=nu))
    for mask, x0 in ((t < x[0], x[0]), (t > x[-1], x[-1])):
        h = (t[mask] - x0)[:, None]
        acc = np.zeros((int(mask.sum()), y.shape[1]))
        for d in range(nu, m):
            acc += spl(x0, nu=d)[None, :] * h ** (d - nu) / math.factorial(d - nu)
        out[mask] = acc
    return out


@pytest.mark.parametrize("m", [1, 2, 3])
@pytest.mark.parametrize("n", [6, 7, 40, 301, 2000])
def test_core_natural_spline_is_scipys_to_round_off(m, n):
    rng = np.random.default_rng(100 * m + n)
    x = np.cumsum(rng.uniform(0.005, 0.02, n))
    y = rng.normal(size=(n, 4)) * np.array([1.0, 10.0, 100.0, 0.01])
    t = np.concatenate([x, rng.uniform(x[0] - 0.3, x[-1] + 0.3, 200), x[[0, -1]]])
    spline = smoothing._NaturalSpline(x, y, m)
    for nu in range(3):
        ours = spline(t, nu)
        theirs = _scipy_natural_spline(x, y, m, t, nu)
        scale = np.abs(theirs).max(axis=0)
        assert np.all(np.abs(ours - theirs) <= 1e-13 * scale), (nu, np.abs(ours - theirs).max())


def test_core_natural_spline_refuses_bad_series():
    from robowalk.errors import GaitDataError

    x = np.linspace(0.0, 1.0, 10)
    with pytest.raises(GaitDataError, match="increase strictly"):
        smoothing._NaturalSpline(np.r_[x[:5], x[4], x[6:]], np.ones((10, 2)), 3)
    with pytest.raises(GaitDataError, match="at least 6 samples"):
        smoothing._NaturalSpline(x[:5], np.ones((5, 2)), 3)
    with pytest.raises(GaitDataError, match="not finite"):
        smoothing._NaturalSpline(x, np.full((10, 2), np.inf), 3)
