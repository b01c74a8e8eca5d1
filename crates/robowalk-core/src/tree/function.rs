//! OpenSim's functions of one coordinate (docs/model.md §16.2): what a CustomJoint's
//! TransformAxis maps its coordinate through, with the first and second derivatives the
//! velocity and acceleration need (`ḋ = f′(q) q̇`, `d̈ = f′(q) q̈ + f″(q) q̇²`).
//!
//! Each is evaluated with OpenSim 4.6's own operations: `SimmSpline` (and its old name
//! `NaturalCubicSpline`) follows `SimmSpline::calcCoefficients`, `calcValue` and
//! `calcDerivative`; `PolynomialFunction` is SimTK's `Function::Polynomial` (highest power
//! first, Horner's rule); `MultiplierFunction` scales its inner function.

use crate::error::{Error, Result};

/// SimmMacros.h: `TINY_NUMBER` and `ROUNDOFF_ERROR`.
const TINY_NUMBER: f64 = 0.0000001;
const ROUNDOFF_ERROR: f64 = 0.0000000000002;
/// Deepest nesting of `MultiplierFunction`s accepted.
pub const MAX_NESTING: usize = 16;

/// A function of one coordinate.
#[derive(Clone, Debug, PartialEq)]
pub enum Function {
    /// `f(q) = c`.
    Constant(f64),
    /// `f(q) = slope q + intercept` (SimTK evaluates `c1 + x c0`: the same operations).
    Linear {
        /// Value per unit coordinate.
        slope: f64,
        /// Value at 0.
        intercept: f64,
    },
    /// OpenSim's interpolating cubic spline.
    Spline(SimmSpline),
    /// OpenSim's `GCVSpline` with no smoothing (error variance 0): the natural spline of
    /// odd degree `2m − 1` through the points.
    Natural(NaturalSpline),
    /// `Σ cᵢ q^(n−i)`, coefficients highest power first.
    Polynomial(Vec<f64>),
    /// `scale · f(q)`.
    Multiplier {
        /// The factor.
        scale: f64,
        /// The scaled function.
        inner: Box<Function>,
    },
}

impl Function {
    /// Whether the function does not depend on its coordinate.
    pub fn is_constant(&self) -> bool {
        match self {
            Function::Constant(_) => true,
            Function::Linear { slope, .. } => *slope == 0.0,
            Function::Spline(_) | Function::Natural(_) => false,
            Function::Polynomial(c) => c.len() <= 1,
            Function::Multiplier { scale, inner } => *scale == 0.0 || inner.is_constant(),
        }
    }

    /// Checks the coefficients (finite, nesting depth).
    pub fn validate(&self, what: &str) -> Result<()> {
        self.validate_at(what, 0)
    }

    fn validate_at(&self, what: &str, depth: usize) -> Result<()> {
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        let ok = match self {
            Function::Constant(c) => c.is_finite(),
            Function::Linear { slope, intercept } => slope.is_finite() && intercept.is_finite(),
            Function::Spline(s) => finite(&s.b) && finite(&s.c) && finite(&s.d),
            Function::Natural(_) => true, // checked when fitted
            Function::Polynomial(c) => !c.is_empty() && finite(c),
            Function::Multiplier { scale, inner } => {
                if depth >= MAX_NESTING {
                    return Err(Error::Model(format!(
                        "{what}: functions nested more than {MAX_NESTING} deep"
                    )));
                }
                inner.validate_at(what, depth + 1)?;
                scale.is_finite()
            }
        };
        if ok {
            Ok(())
        } else {
            Err(Error::Model(format!(
                "{what}: the function has non-finite coefficients"
            )))
        }
    }

    /// [`Function::eval`] with the common case, a linear function (every rotation of
    /// gait2392 and Rajagopal's but the knee's), inlined into the caller's loop.
    #[inline(always)]
    pub fn eval_inline(&self, q: f64) -> (f64, f64, f64) {
        match self {
            Function::Linear { slope, intercept } => (intercept + q * slope, *slope, 0.0),
            other => other.eval(q),
        }
    }

    /// `(f(q), f′(q), f″(q))`.
    pub fn eval(&self, q: f64) -> (f64, f64, f64) {
        match self {
            Function::Constant(c) => (*c, 0.0, 0.0),
            Function::Linear { slope, intercept } => (intercept + q * slope, *slope, 0.0),
            Function::Spline(s) => s.eval(q),
            Function::Natural(s) => s.eval(q),
            Function::Polynomial(c) => polynomial(c, q),
            Function::Multiplier { scale, inner } => {
                let (f, d1, d2) = inner.eval(q);
                (f * scale, d1 * scale, d2 * scale)
            }
        }
    }
}

fn polynomial(c: &[f64], x: f64) -> (f64, f64, f64) {
    let (mut f, mut d1, mut d2) = (0.0, 0.0, 0.0);
    for &ci in c {
        d2 = d2 * x + 2.0 * d1;
        d1 = d1 * x + f;
        f = f * x + ci;
    }
    (f, d1, d2)
}

/// OpenSim's `SimmSpline`: knots `x`, values `y` and the per-interval coefficients.
#[derive(Clone, Debug, PartialEq)]
pub struct SimmSpline {
    x: Vec<f64>,
    y: Vec<f64>,
    b: Vec<f64>,
    c: Vec<f64>,
    d: Vec<f64>,
}

impl SimmSpline {
    /// The spline through `(x, y)`: at least 2 finite points, `x` strictly increasing.
    pub fn new(x: Vec<f64>, y: Vec<f64>) -> Result<Self> {
        let n = x.len();
        if n != y.len() {
            return Err(Error::Model(format!(
                "SimmSpline: {n} x values but {} y values",
                y.len()
            )));
        }
        if n < 2 {
            return Err(Error::Model(format!(
                "SimmSpline: needs at least 2 points, got {n}"
            )));
        }
        if x.iter().chain(&y).any(|v| !v.is_finite()) {
            return Err(Error::Model("SimmSpline: x and y values must be finite".into()));
        }
        if x.windows(2).any(|w| w[1] <= w[0]) {
            return Err(Error::Model(
                "SimmSpline: x values must be strictly increasing".into(),
            ));
        }
        let (b, c, d) = simm_coefficients(&x, &y);
        Ok(SimmSpline { x, y, b, c, d })
    }

    /// The interval `k` holding `q` (binary search as `SimmSpline::calcValue`).
    fn interval(&self, q: f64) -> usize {
        let n = self.x.len();
        if n < 3 {
            return 0;
        }
        let (mut i, mut j) = (0, n);
        loop {
            let k = (i + j) / 2;
            if q < self.x[k] {
                j = k;
            } else if q > self.x[k + 1] {
                i = k;
            } else {
                return k;
            }
        }
    }

    /// `(f, f′, f″)`: linear extrapolation outside the knots, the end values within
    /// `ROUNDOFF_ERROR` of an end, the cubic of the interval otherwise.
    pub fn eval(&self, q: f64) -> (f64, f64, f64) {
        let (x, y, b, c, d) = (&self.x, &self.y, &self.b, &self.c, &self.d);
        let last = x.len() - 1;
        if q < x[0] {
            return (y[0] + (q - x[0]) * b[0], b[0], 0.0);
        }
        if q > x[last] {
            return (y[last] + (q - x[last]) * b[last], b[last], 0.0);
        }
        if (q - x[0]).abs() <= ROUNDOFF_ERROR {
            return (y[0], b[0], 2.0 * c[0]);
        }
        if (q - x[last]).abs() <= ROUNDOFF_ERROR {
            return (y[last], b[last], 2.0 * c[last]);
        }
        let k = self.interval(q);
        let dx = q - x[k];
        let f = y[k] + dx * (b[k] + dx * (c[k] + dx * d[k]));
        let d1 = b[k] + dx * (2.0 * c[k] + 3.0 * dx * d[k]);
        let d2 = 2.0 * c[k] + 6.0 * dx * d[k];
        (f, d1, d2)
    }
}

/// OpenSim's `GCVSpline` without smoothing (error variance 0): the natural spline of
/// degree `2m − 1` through its points, [`crate::spline::NaturalSpline`] (docs/model.md
/// §16.2), continued outside as a polynomial of degree `m − 1`.
#[derive(Clone, Debug, PartialEq)]
pub struct NaturalSpline(crate::spline::NaturalSpline);

impl NaturalSpline {
    /// The spline of half order `m` (degree `2m − 1`) through `(x, y)`: `n ≥ 2m` finite
    /// points, `x` strictly increasing (OpenSim requires `n ≥ 2m` too).
    pub fn new(x: Vec<f64>, y: Vec<f64>, m: usize) -> Result<Self> {
        if y.len() != x.len() {
            return Err(Error::Model(format!(
                "GCVSpline: {} x and {} y values",
                x.len(),
                y.len()
            )));
        }
        crate::spline::NaturalSpline::fit(&x, &y, 1, m)
            .map(NaturalSpline)
            .map_err(|e| Error::Model(format!("GCVSpline: {e}")))
    }

    /// `(s, s′, s″)` at `t`.
    pub fn eval(&self, t: f64) -> (f64, f64, f64) {
        self.0.eval_scalar(t)
    }
}

/// `SimmSpline::calcCoefficients`, in OpenSim's operation order: a tridiagonal system
/// whose end conditions match the third derivative at each end to the cubic through the
/// four end points, then `b`, `c`, `d` per interval.
fn simm_coefficients(x: &[f64], y: &[f64]) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let n = x.len();
    let (mut b, mut c, mut d) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    if n == 2 {
        let t = TINY_NUMBER.max(x[1] - x[0]);
        b[0] = (y[1] - y[0]) / t;
        b[1] = b[0];
        return (b, c, d);
    }
    let (nm1, nm2) = (n - 1, n - 2);
    d[0] = TINY_NUMBER.max(x[1] - x[0]);
    c[1] = (y[1] - y[0]) / d[0];
    for i in 1..nm1 {
        d[i] = TINY_NUMBER.max(x[i + 1] - x[i]);
        b[i] = 2.0 * (d[i - 1] + d[i]);
        c[i + 1] = (y[i + 1] - y[i]) / d[i];
        c[i] = c[i + 1] - c[i];
    }
    b[0] = -d[0];
    b[nm1] = -d[nm2];
    c[0] = 0.0;
    c[nm1] = 0.0;
    if n > 3 {
        let d31 = TINY_NUMBER.max(x[3] - x[1]);
        let d20 = TINY_NUMBER.max(x[2] - x[0]);
        let d1 = TINY_NUMBER.max(x[nm1] - x[n - 3]);
        let d2 = TINY_NUMBER.max(x[nm2] - x[n - 4]);
        let d30 = TINY_NUMBER.max(x[3] - x[0]);
        let d3 = TINY_NUMBER.max(x[nm1] - x[n - 4]);
        c[0] = c[2] / d31 - c[1] / d20;
        c[nm1] = c[nm2] / d1 - c[n - 3] / d2;
        c[0] = c[0] * d[0] * d[0] / d30;
        c[nm1] = -c[nm1] * d[nm2] * d[nm2] / d3;
    }
    for i in 1..n {
        let t = d[i - 1] / b[i - 1];
        b[i] -= t * d[i - 1];
        c[i] -= t * c[i - 1];
    }
    c[nm1] /= b[nm1];
    for i in (0..nm1).rev() {
        c[i] = (c[i] - d[i] * c[i + 1]) / b[i];
    }
    b[nm1] = (y[nm1] - y[nm2]) / d[nm2] + d[nm2] * (c[nm2] + 2.0 * c[nm1]);
    for i in 0..nm1 {
        b[i] = (y[i + 1] - y[i]) / d[i] - d[i] * (c[i + 1] + 2.0 * c[i]);
        d[i] = (c[i + 1] - c[i]) / d[i];
        c[i] *= 3.0;
    }
    c[nm1] *= 3.0;
    d[nm1] = d[nm2];
    (b, c, d)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn finite_difference(f: &Function, q: f64) -> (f64, f64) {
        let h = 1e-5;
        let (fp, d1p, _) = f.eval(q + h);
        let (fm, d1m, _) = f.eval(q - h);
        ((fp - fm) / (2.0 * h), (d1p - d1m) / (2.0 * h))
    }

    #[test]
    fn derivatives_match_finite_differences() {
        let knots = vec![-2.0, -1.2, -0.5, 0.0, 0.3, 1.1];
        let vals = vec![0.1, -0.3, 0.25, 0.0, 0.4, -0.2];
        let spline = Function::Spline(SimmSpline::new(knots, vals).unwrap());
        let poly = Function::Polynomial(vec![0.5, -1.0, 2.0, 0.3]);
        let scaled = Function::Multiplier {
            scale: 1.7,
            inner: Box::new(spline.clone()),
        };
        for f in [&spline, &poly, &scaled] {
            for q in [-1.7, -0.9, -0.2, 0.1, 0.8] {
                let (_, d1, d2) = f.eval(q);
                let (fd1, fd2) = finite_difference(f, q);
                assert!((d1 - fd1).abs() < 1e-7, "{f:?} at {q}: {d1} vs {fd1}");
                assert!((d2 - fd2).abs() < 1e-6, "{f:?} at {q}: {d2} vs {fd2}");
            }
        }
    }

    #[test]
    fn the_spline_interpolates_its_knots_and_extrapolates_linearly() {
        let s = SimmSpline::new(vec![0.0, 1.0, 2.0, 4.0], vec![1.0, 3.0, 2.0, 5.0]).unwrap();
        for (x, y) in [(0.0, 1.0), (1.0, 3.0), (2.0, 2.0), (4.0, 5.0)] {
            assert!((s.eval(x).0 - y).abs() < 1e-14);
        }
        let (f, d1, d2) = s.eval(6.0);
        assert!((f - (5.0 + 2.0 * s.b[3])).abs() < 1e-14 && d1 == s.b[3] && d2 == 0.0);
        assert!(SimmSpline::new(vec![0.0, 0.0], vec![1.0, 2.0]).is_err());
    }
}
