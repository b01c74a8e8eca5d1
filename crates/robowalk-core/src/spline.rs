//! Natural interpolating splines of odd degree through a series (docs/model.md §4, step 4; docs/smoothing.md).
//!
//! OpenSim's inverse-dynamics pipeline differentiates coordinates and loads through
//! `GCVSpline`s fitted with a zero error variance: Woltring's natural spline of degree
//! `k = 2m − 1` (half order `m`) that interpolates every sample, is `C^{k−1}`, and has
//! derivatives `m … 2m − 2` equal to zero at both end points. Outside the data it
//! continues as the Taylor polynomial of degree `m − 1` at the nearer end.
//!
//! Here that spline is written in the B-spline basis on the knot vector
//!
//! ```text
//! t = (x₀ ×(k+1), x₁, …, x_{n−2}, x_{n−1} ×(k+1))        n + k − 1 basis functions
//! ```
//!
//! and its coefficients solve the `(n + k − 1)`-square banded system of the `n`
//! interpolation conditions between the `m − 1` end conditions at each end, by Gaussian
//! elimination with partial pivoting inside the band (`O(n k²)`; every column of the
//! series at once). Values and derivatives come from the basis functions' derivatives
//! (Piegl and Tiller, *The NURBS Book*, algorithm A2.3).

use crate::error::{Error, Result};

/// The highest half order accepted (degree 9, as OpenSim's GCVSpline allows).
pub const MAX_HALF_ORDER: usize = 5;

/// A natural interpolating spline of degree `2m − 1` through the columns of a series.
#[derive(Clone, Debug, PartialEq)]
pub struct NaturalSpline {
    /// The data abscissae (the interior knots and the two end knots).
    x: Vec<f64>,
    /// The B-spline coefficients, `basis × columns`, row-major.
    coef: Vec<f64>,
    /// Columns of the series.
    cols: usize,
    /// Half order `m`.
    m: usize,
    /// Derivatives `0 … m − 1` at `x₀` and at `x_{n−1}`, `m × columns` each: the
    /// Taylor coefficients of the natural extension.
    ends: [Vec<f64>; 2],
}

impl NaturalSpline {
    /// Fits the spline of half order `m` through `(x[i], y[i·cols + c])`.
    ///
    /// `x` must be finite and strictly increasing with `n ≥ 2m` samples; `y` holds
    /// `n × cols` finite values, row-major. A system that overflows or is singular
    /// (values or times near the float limit) is an error.
    pub fn fit(x: &[f64], y: &[f64], cols: usize, m: usize) -> Result<Self> {
        check_series(x, y, cols, m)?;
        let (mut band, mut rhs) = collocation(x, y, cols, m);
        band.solve(&mut rhs, cols)?;
        if rhs.iter().any(|v| !v.is_finite()) {
            return Err(Error::Gait(
                "the spline's coefficients overflow (values or times this large)".into(),
            ));
        }
        let mut spline = NaturalSpline {
            x: x.to_vec(),
            coef: rhs,
            cols,
            m,
            ends: [Vec::new(), Vec::new()],
        };
        spline.ends = [
            spline.end_derivatives(x[0]),
            spline.end_derivatives(x[x.len() - 1]),
        ];
        Ok(spline)
    }

    /// Columns of the series.
    pub fn cols(&self) -> usize {
        self.cols
    }

    /// Half order `m` (degree `2m − 1`).
    pub fn half_order(&self) -> usize {
        self.m
    }

    /// The `nu`-th derivative at each of `t`, written to `out` (`t.len() × cols`,
    /// row-major). Outside `[x₀, x_{n−1}]`: the natural extension.
    pub fn eval_into(&self, t: &[f64], nu: usize, out: &mut [f64]) {
        assert_eq!(out.len(), t.len() * self.cols, "output size");
        let mut work = BasisWork::new(2 * self.m - 1);
        for (&u, row) in t.iter().zip(out.chunks_exact_mut(self.cols)) {
            self.eval_row(u, nu, &mut work, row);
        }
    }

    fn eval_row(&self, u: f64, nu: usize, work: &mut BasisWork, row: &mut [f64]) {
        let n = self.x.len();
        if u < self.x[0] {
            self.extend(0, u - self.x[0], nu, row);
        } else if u > self.x[n - 1] {
            self.extend(1, u - self.x[n - 1], nu, row);
        } else {
            self.inside(u, nu, work, row);
        }
    }

    /// `(s, s′, s″)` at `u` of a one-column spline, without allocating.
    pub fn eval_scalar(&self, u: f64) -> (f64, f64, f64) {
        debug_assert_eq!(self.cols, 1);
        let mut work = BasisWork::new(2 * self.m - 1);
        let mut v = [[0.0]; 3];
        for (nu, row) in v.iter_mut().enumerate() {
            self.eval_row(u, nu, &mut work, row);
        }
        (v[0][0], v[1][0], v[2][0])
    }

    /// The `nu`-th derivative at `t` (a fresh `t.len() × cols` vector).
    pub fn eval(&self, t: &[f64], nu: usize) -> Vec<f64> {
        let mut out = vec![0.0; t.len() * self.cols];
        self.eval_into(t, nu, &mut out);
        out
    }

    /// `Σⱼ cⱼ Bⱼ^(nu)(u)` for `u` in the data range.
    fn inside(&self, u: f64, nu: usize, work: &mut BasisWork, row: &mut [f64]) {
        row.fill(0.0);
        let k = 2 * self.m - 1;
        if nu > k {
            return;
        }
        let knots = KnotView { x: &self.x, k };
        let interval = knots.interval(u);
        work.derivatives(&knots, interval, u, nu);
        // the span's basis functions are interval … interval + k
        for (i, &b) in work.ders[nu][..=k].iter().enumerate() {
            let c = &self.coef[(interval + i) * self.cols..(interval + i + 1) * self.cols];
            for (o, &ci) in row.iter_mut().zip(c) {
                *o += ci * b;
            }
        }
    }

    /// The natural extension: `Σ_{d=nu}^{m−1} s^(d)(end) h^(d−nu) / (d−nu)!`.
    fn extend(&self, end: usize, h: f64, nu: usize, row: &mut [f64]) {
        row.fill(0.0);
        let mut factorial = 1.0;
        for d in nu..self.m {
            if d > nu {
                factorial *= (d - nu) as f64;
            }
            let power = h.powi((d - nu) as i32);
            let coefs = &self.ends[end][d * self.cols..(d + 1) * self.cols];
            for (o, &c) in row.iter_mut().zip(coefs) {
                *o += c * power / factorial;
            }
        }
    }

    /// Derivatives `0 … m − 1` at `u` (`m × cols`).
    fn end_derivatives(&self, u: f64) -> Vec<f64> {
        let mut out = Vec::with_capacity(self.m * self.cols);
        let mut work = BasisWork::new(2 * self.m - 1);
        let mut row = vec![0.0; self.cols];
        for d in 0..self.m {
            self.inside(u, d, &mut work, &mut row);
            out.extend_from_slice(&row);
        }
        out
    }
}

fn check_series(x: &[f64], y: &[f64], cols: usize, m: usize) -> Result<()> {
    if m == 0 || m > MAX_HALF_ORDER {
        return Err(Error::Gait(format!(
            "spline half order {m}: expected 1 to {MAX_HALF_ORDER} (degree 1 to {})",
            2 * MAX_HALF_ORDER - 1
        )));
    }
    let n = x.len();
    if n < 2 * m {
        return Err(Error::Gait(format!(
            "a spline of degree {} needs at least {} samples, got {n}",
            2 * m - 1,
            2 * m
        )));
    }
    if cols == 0 || y.len() != n * cols {
        return Err(Error::Gait(format!(
            "{} values for {n} samples of {cols} columns",
            y.len()
        )));
    }
    if let Some(i) = x.iter().chain(y).position(|v| !v.is_finite()) {
        return Err(Error::Gait(format!(
            "the spline's data are not finite (entry {i})"
        )));
    }
    if let Some(i) = x.windows(2).position(|w| w[1] <= w[0]) {
        return Err(Error::Gait(format!(
            "the spline's times must increase strictly: sample {} ({}) after {} ({})",
            i + 1,
            x[i + 1],
            i,
            x[i]
        )));
    }
    Ok(())
}

/// The knot vector `(x₀ ×(k+1), x₁, …, x_{n−2}, x_{n−1} ×(k+1))`, read from the
/// abscissae without storing it.
struct KnotView<'a> {
    x: &'a [f64],
    k: usize,
}

impl KnotView<'_> {
    /// Knot `i` of `(x₀ ×(k+1), x₁, …, x_{n−2}, x_{n−1} ×(k+1))`.
    #[inline]
    fn at(&self, i: usize) -> f64 {
        let n = self.x.len();
        self.x[i.saturating_sub(self.k).min(n - 1)]
    }

    /// The data interval `j` with `x_j ≤ u < x_{j+1}` (the last one for `u = x_{n−1}`),
    /// clamped to `0 … n − 2`; its knot span is `j + k` and its basis functions are
    /// `j … j + k`.
    fn interval(&self, u: f64) -> usize {
        let n = self.x.len();
        self.x.partition_point(|&xi| xi <= u).saturating_sub(1).min(n - 2)
    }
}

/// The highest degree (`2 · MAX_HALF_ORDER − 1`) plus one: the scratch tables' size.
const TABLE: usize = 2 * MAX_HALF_ORDER;

/// Scratch space of the basis functions' derivatives at one point (on the stack: the
/// 3D model evaluates a GCVSpline joint function in every RNEA call).
struct BasisWork {
    k: usize,
    /// `ndu[j][r]`: basis values (upper triangle) and knot differences (lower).
    ndu: [[f64; TABLE]; TABLE],
    left: [f64; TABLE],
    right: [f64; TABLE],
    a: [[f64; TABLE]; 2],
    /// `ders[d][i]`: the `d`-th derivative of the span's `i`-th basis function.
    ders: [[f64; TABLE]; TABLE],
}

impl BasisWork {
    fn new(k: usize) -> Self {
        debug_assert!(k < TABLE);
        BasisWork {
            k,
            ndu: [[0.0; TABLE]; TABLE],
            left: [0.0; TABLE],
            right: [0.0; TABLE],
            a: [[0.0; TABLE]; 2],
            ders: [[0.0; TABLE]; TABLE],
        }
    }

    /// Derivatives `0 … nd` (`nd ≤ k`) of the `k + 1` basis functions that do not
    /// vanish on the span of data interval `interval`, at `u` (NURBS Book A2.3; its
    /// triangular tables are indexed as in the book).
    #[allow(clippy::needless_range_loop)]
    fn derivatives(&mut self, knots: &KnotView<'_>, interval: usize, u: f64, nd: usize) {
        let k = self.k;
        let span = interval + k;
        let ndu = &mut self.ndu;
        ndu[0][0] = 1.0;
        for j in 1..=k {
            self.left[j] = u - knots.at(span + 1 - j);
            self.right[j] = knots.at(span + j) - u;
            let mut saved = 0.0;
            for r in 0..j {
                ndu[j][r] = self.right[r + 1] + self.left[j - r];
                let temp = ndu[r][j - 1] / ndu[j][r];
                ndu[r][j] = saved + self.right[r + 1] * temp;
                saved = self.left[j - r] * temp;
            }
            ndu[j][j] = saved;
        }
        for j in 0..=k {
            self.ders[0][j] = ndu[j][k];
        }
        for r in 0..=k {
            let (mut s1, mut s2) = (0, 1);
            self.a[0][0] = 1.0;
            for kk in 1..=nd {
                let mut d = 0.0;
                let rk = r as isize - kk as isize;
                let pk = k - kk;
                if rk >= 0 {
                    let rk = rk as usize;
                    self.a[s2][0] = self.a[s1][0] / ndu[pk + 1][rk];
                    d = self.a[s2][0] * ndu[rk][pk];
                }
                let j1 = if rk >= -1 { 1 } else { (-rk) as usize };
                let j2 = if r as isize - 1 <= pk as isize {
                    kk - 1
                } else {
                    k - r
                };
                for j in j1..=j2 {
                    let c = (rk + j as isize) as usize;
                    self.a[s2][j] = (self.a[s1][j] - self.a[s1][j - 1]) / ndu[pk + 1][c];
                    d += self.a[s2][j] * ndu[c][pk];
                }
                if r <= pk {
                    self.a[s2][kk] = -self.a[s1][kk - 1] / ndu[pk + 1][r];
                    d += self.a[s2][kk] * ndu[r][pk];
                }
                self.ders[kk][r] = d;
                std::mem::swap(&mut s1, &mut s2);
            }
        }
        let mut factor = k as f64;
        for kk in 1..=nd {
            for v in &mut self.ders[kk][..=k] {
                *v *= factor;
            }
            factor *= (k - kk) as f64;
        }
    }
}

/// The collocation system: `m − 1` rows of zero derivatives `m … 2m − 2` at `x₀`, the
/// `n` interpolation rows, the `m − 1` end rows at `x_{n−1}`; and its right-hand sides.
fn collocation(x: &[f64], y: &[f64], cols: usize, m: usize) -> (Band, Vec<f64>) {
    let n = x.len();
    let k = 2 * m - 1;
    let size = n + k - 1;
    let mut band = Band::new(size, k, k);
    let mut rhs = vec![0.0; size * cols];
    let view = KnotView { x, k };
    let mut work = BasisWork::new(k);
    let mut row = 0;
    let put = |band: &mut Band, row: usize, interval: usize, d: usize, work: &BasisWork| {
        for (i, &b) in work.ders[d][..=k].iter().enumerate() {
            band.set(row, interval + i, b);
        }
    };
    for d in m..(2 * m - 1) {
        work.derivatives(&view, 0, x[0], d);
        put(&mut band, row, 0, d, &work);
        row += 1;
    }
    for (j, &xj) in x.iter().enumerate() {
        let interval = view.interval(xj);
        work.derivatives(&view, interval, xj, 0);
        put(&mut band, row, interval, 0, &work);
        rhs[row * cols..(row + 1) * cols].copy_from_slice(&y[j * cols..(j + 1) * cols]);
        row += 1;
    }
    for d in m..(2 * m - 1) {
        work.derivatives(&view, n - 2, x[n - 1], d);
        put(&mut band, row, n - 2, d, &work);
        row += 1;
    }
    debug_assert_eq!(row, size);
    (band, rhs)
}

/// A square band matrix with `kl` sub- and `ku` super-diagonals, stored by rows with
/// room for the fill-in of partial pivoting (`kl` more super-diagonals).
struct Band {
    size: usize,
    kl: usize,
    ku: usize,
    width: usize,
    a: Vec<f64>,
}

impl Band {
    fn new(size: usize, kl: usize, ku: usize) -> Self {
        let width = 2 * kl + ku + 1;
        Band {
            size,
            kl,
            ku,
            width,
            a: vec![0.0; size * width],
        }
    }

    /// The storage index of entry `(i, c)`, `i − kl ≤ c ≤ i + kl + ku`.
    #[inline]
    fn index(&self, i: usize, c: usize) -> usize {
        debug_assert!(c + self.kl >= i && c <= i + self.kl + self.ku);
        i * self.width + (c + self.kl - i)
    }

    fn set(&mut self, i: usize, c: usize, v: f64) {
        let at = self.index(i, c);
        self.a[at] = v;
    }

    #[inline]
    fn get(&self, i: usize, c: usize) -> f64 {
        self.a[self.index(i, c)]
    }

    /// Solves `A X = B` in place (`B`: `size × cols`, row-major) by Gaussian
    /// elimination with partial pivoting; `A` is destroyed.
    fn solve(&mut self, b: &mut [f64], cols: usize) -> Result<()> {
        let n = self.size;
        let reach = self.kl + self.ku;
        for j in 0..n {
            let last = (j + self.kl).min(n - 1);
            let end = (j + reach).min(n - 1);
            let pivot = (j..=last)
                .max_by(|&p, &q| self.get(p, j).abs().total_cmp(&self.get(q, j).abs()))
                .unwrap_or(j);
            let diagonal = self.get(pivot, j);
            if diagonal == 0.0 || !diagonal.is_finite() {
                return Err(Error::Gait(
                    "the spline's interpolation system is singular".into(),
                ));
            }
            if pivot != j {
                for c in j..=end {
                    let (p, q) = (self.index(pivot, c), self.index(j, c));
                    self.a.swap(p, q);
                }
                for c in 0..cols {
                    b.swap(pivot * cols + c, j * cols + c);
                }
            }
            for i in j + 1..=last {
                let factor = self.get(i, j) / diagonal;
                if factor == 0.0 {
                    continue;
                }
                let at = self.index(i, j);
                self.a[at] = 0.0;
                for c in j + 1..=end {
                    let v = self.get(j, c);
                    let at = self.index(i, c);
                    self.a[at] -= factor * v;
                }
                for c in 0..cols {
                    b[i * cols + c] -= factor * b[j * cols + c];
                }
            }
        }
        for j in (0..n).rev() {
            let end = (j + reach).min(n - 1);
            for c in 0..cols {
                let mut s = b[j * cols + c];
                for col in j + 1..=end {
                    s -= self.get(j, col) * b[col * cols + c];
                }
                b[j * cols + c] = s / self.get(j, j);
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn series(n: usize) -> (Vec<f64>, Vec<f64>) {
        // uneven steps, two columns
        let x: Vec<f64> = (0..n)
            .map(|i| i as f64 * 0.1 + 0.01 * (i as f64 * 1.7).sin())
            .collect();
        let y: Vec<f64> = x
            .iter()
            .flat_map(|&t| [(3.0 * t).sin(), t * t - 2.0 * t])
            .collect();
        (x, y)
    }

    #[test]
    fn interpolates_every_sample_for_every_degree() {
        for m in 1..=MAX_HALF_ORDER {
            let (x, y) = series(4 * m + 3);
            let s = NaturalSpline::fit(&x, &y, 2, m).unwrap();
            let v = s.eval(&x, 0);
            for (a, b) in v.iter().zip(&y) {
                assert!((a - b).abs() < 1e-11, "m {m}: {a} vs {b}");
            }
        }
    }

    #[test]
    fn natural_end_conditions_hold() {
        for m in 2..=4 {
            let (x, y) = series(20);
            let s = NaturalSpline::fit(&x, &y, 2, m).unwrap();
            let ends = [x[0], x[x.len() - 1]];
            for d in m..(2 * m - 1) {
                let v = s.eval(&ends, d);
                // the derivative's natural scale: the data's over the interval's powers
                assert!(v.iter().all(|e| e.abs() < 1e-6), "m {m} d {d}: {v:?}");
            }
        }
    }

    #[test]
    fn derivatives_match_finite_differences() {
        let (x, y) = series(30);
        let s = NaturalSpline::fit(&x, &y, 2, 3).unwrap();
        let h = 1e-5;
        for &u in &[0.37, 1.234, 2.5, -0.2, 3.1] {
            for nu in 0..3 {
                let d = s.eval(&[u], nu + 1);
                let fd: Vec<f64> = s
                    .eval(&[u + h], nu)
                    .iter()
                    .zip(s.eval(&[u - h], nu))
                    .map(|(a, b)| (a - b) / (2.0 * h))
                    .collect();
                for (a, b) in d.iter().zip(&fd) {
                    assert!(
                        (a - b).abs() < 1e-5 * (1.0 + b.abs()),
                        "u {u} nu {nu}: {a} vs {b}"
                    );
                }
            }
        }
    }

    #[test]
    fn continues_as_the_taylor_polynomial_of_degree_m_minus_1() {
        let (x, y) = series(25);
        let s = NaturalSpline::fit(&x, &y, 2, 3).unwrap();
        // quadratic outside: the third derivative vanishes, the second is constant
        let out = [-1.0, -0.5, 3.5, 4.0];
        assert!(s.eval(&out, 3).iter().all(|v| *v == 0.0));
        let d2 = s.eval(&out, 2);
        assert_eq!(d2[0], d2[2]);
        let at_end = s.eval(&[x[0]], 2);
        assert!((d2[0] - at_end[0]).abs() < 1e-9 * (1.0 + at_end[0].abs()));
    }

    #[test]
    fn reproduces_polynomials_of_degree_below_m() {
        // a natural spline of half order m reproduces polynomials of degree < m exactly
        let x: Vec<f64> = (0..15).map(|i| (i as f64).powf(1.3)).collect();
        let y: Vec<f64> = x.iter().map(|t| 1.0 - 0.5 * t + 0.25 * t * t).collect();
        let s = NaturalSpline::fit(&x, &y, 1, 3).unwrap();
        let u = [0.5, 3.3, 20.0, 30.0];
        for (v, &t) in s.eval(&u, 0).iter().zip(&u) {
            let want = 1.0 - 0.5 * t + 0.25 * t * t;
            assert!((v - want).abs() < 1e-9 * (1.0 + want.abs()), "{v} vs {want}");
        }
    }

    #[test]
    fn bad_series_are_refused() {
        let (x, y) = series(10);
        assert!(NaturalSpline::fit(&x[..5], &y[..10], 2, 3).is_err());
        let mut xb = x.clone();
        xb[4] = xb[3];
        assert!(NaturalSpline::fit(&xb, &y, 2, 3).is_err());
        let mut yb = y.clone();
        yb[3] = f64::NAN;
        assert!(NaturalSpline::fit(&x, &yb, 2, 3).is_err());
        assert!(NaturalSpline::fit(&x, &y, 2, 0).is_err());
        assert!(NaturalSpline::fit(&x, &y, 3, 3).is_err());
    }
}
