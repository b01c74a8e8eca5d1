//! `_core.NaturalSpline`: the natural interpolating spline of the gait pipeline.

use numpy::{PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::prelude::*;
use robowalk_core::spline;

use crate::convert::{array, expect_shape, flat, run_detached};

/// The natural spline of degree `2m − 1` through the columns of `(x, y)`.
#[pyclass(module = "robowalk._core", frozen)]
pub struct NaturalSpline {
    inner: spline::NaturalSpline,
}

#[pymethods]
impl NaturalSpline {
    /// Fits the spline of half order `half_order` through `x` (`(n,)`, strictly
    /// increasing) and `y` (`(n, cols)`).
    #[new]
    fn new(
        py: Python<'_>,
        x: PyReadonlyArrayDyn<'_, f64>,
        y: PyReadonlyArrayDyn<'_, f64>,
        half_order: usize,
    ) -> PyResult<Self> {
        expect_shape(&x, "x", &[None])?;
        let n = x.shape()[0];
        expect_shape(&y, "y", &[Some(n), None])?;
        let cols = y.shape()[1];
        let (xs, ys) = (flat(&x, "x")?, flat(&y, "y")?);
        let inner = run_detached(py, || spline::NaturalSpline::fit(xs, ys, cols, half_order))?;
        Ok(NaturalSpline { inner })
    }

    /// The `nu`-th derivative at `t` (`(m,)`): an `(m, cols)` array.
    #[pyo3(signature = (t, nu = 0))]
    fn __call__<'py>(
        &self,
        py: Python<'py>,
        t: PyReadonlyArrayDyn<'py, f64>,
        nu: usize,
    ) -> PyResult<Bound<'py, PyAny>> {
        expect_shape(&t, "t", &[None])?;
        let ts = flat(&t, "t")?;
        let s = &self.inner;
        let out = run_detached(py, || Ok(s.eval(ts, nu)))?;
        array(py, out, &[ts.len(), s.cols()])
    }

    /// Columns of the series.
    #[getter]
    fn cols(&self) -> usize {
        self.inner.cols()
    }

    /// Half order `m` (degree `2m − 1`).
    #[getter]
    fn half_order(&self) -> usize {
        self.inner.half_order()
    }
}
