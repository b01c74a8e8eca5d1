//! Sine and cosine of the joint angles, several at once (docs/model.md §16.4: every
//! rotation of a sweep needs `sin` and `cos` of its angle, and one `sincos` call per
//! joint was a quarter of a planar RNEA).
//!
//! The method is fdlibm's (Sun's freely distributable libm, the basis of most C
//! libraries' `sin`): reduce `x = n π/2 + y` with `|y| ≤ π/4`, evaluate the minimax
//! polynomials of `sin` and `cos` on `y`, and pick and sign them by `n mod 4`.
//!
//! * Reduction (Cody–Waite): `n = round(x · 2/π)`; `π/2 = P₁ + P₂ + P₂ₜ` where `P₁` and
//!   `P₂` carry 33 significant bits, so `n P₁` and `n P₂` are exact for `|n| < 2²⁰`;
//!   `y = (x − n P₁) − n P₂ − n P₂ₜ`, kept as a head `y₀` and a tail `y₁`
//!   (fdlibm's second iteration: about 118 bits of π/2).
//! * `sin(y₀ + y₁) ≈ y₀ + y₀³ S(y₀²) + y₁ (1 − y₀²/2)`, `cos(y₀ + y₁) ≈ 1 − y₀²/2 +
//!   y₀⁴ C(y₀²) − y₀ y₁` with fdlibm's `__kernel_sin` / `__kernel_cos` coefficients
//!   (error below 1 ulp on `|y| ≤ π/4`).
//!
//! Every lane performs the same IEEE operations in the same order (no fused
//! multiply-add, no lookup), so [`sin_cos`] on one value and [`sin_cos_slice`] on many
//! give the same bits on any CPU, whatever vector width the compiler chooses. Lanes the
//! reduction does not cover — `|x| > 2¹⁶` (no joint turns that far), a result close to
//! a multiple of π/2 where the reduction cancels more than 40 bits, or a non-finite
//! `x` — fall back to the C library's `sin_cos`, in both entry points alike.
//!
//! [`acos`] / [`acos_lanes`] is fdlibm's `e_acos.c` for the θ₂ limit of the cost
//! (docs/model.md §9): the same polynomials and the same IEEE operations, with its three
//! branches (`|x| < 1/2`, `x ≤ −1/2`, `x ≥ 1/2`) all computed and one picked by a bit mask,
//! so that lanes vectorize and one lane gives the bits of many (error below 1 ulp).

/// Values handled together by [`sin_cos_slice`] (one AVX2 register of `f64`).
const WIDTH: usize = 4;

// The constants are fdlibm's, given by their bits as fdlibm gives them.

/// `2/π`.
const INV_PIO2: f64 = std::f64::consts::FRAC_2_PI;
/// The first 33 bits of π/2.
const PIO2_1: f64 = f64::from_bits(0x3ff9_21fb_5440_0000);
/// The next 33 bits of π/2.
const PIO2_2: f64 = f64::from_bits(0x3dd0_b461_1a60_0000);
/// π/2 − P₁ − P₂.
const PIO2_2T: f64 = f64::from_bits(0x3ba3_198a_2e03_7073);
/// `1.5 · 2⁵²`: adding and subtracting it rounds a `|v| < 2⁵¹` to the nearest integer
/// (ties to even), and the sum's low mantissa bits hold that integer.
const ROUNDER: f64 = 6_755_399_441_055_744.0;
/// Largest `|x|` the reduction takes (`|n| < 2²⁰` keeps `n P₁`, `n P₂` exact).
const MAX_REDUCED: f64 = 65_536.0;
/// `2⁻⁴⁰`: a reduced `|y₀|` below `2⁻⁴⁰ |x|` has lost too many of the 118 bits.
const CANCELLED: f64 = f64::from_bits(0x3d70_0000_0000_0000);

/// `sin` minimax coefficients on `[−π/4, π/4]` (fdlibm `k_sin.c`, S1–S6).
const S: [f64; 6] = [
    f64::from_bits(0xbfc5_5555_5555_5549),
    f64::from_bits(0x3f81_1111_1110_f8a6),
    f64::from_bits(0xbf2a_01a0_19c1_61d5),
    f64::from_bits(0x3ec7_1de3_57b1_fe7d),
    f64::from_bits(0xbe5a_e5e6_8a2b_9ceb),
    f64::from_bits(0x3de5_d93a_5acf_d57c),
];
/// `cos` minimax coefficients on `[−π/4, π/4]` (fdlibm `k_cos.c`, C1–C6).
const C: [f64; 6] = [
    f64::from_bits(0x3fa5_5555_5555_554c),
    f64::from_bits(0xbf56_c16c_16c1_5177),
    f64::from_bits(0x3efa_01a0_19cb_1590),
    f64::from_bits(0xbe92_7e4f_809c_52ad),
    f64::from_bits(0x3e21_ee9e_bdb4_b1c4),
    f64::from_bits(0xbda8_fae9_be88_38d4),
];

/// `(sin x, cos x)`, the same bits as [`sin_cos_slice`] gives for `x`.
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    let ([s], [c], [covered]) = lanes([x]);
    if covered != 0 {
        (s, c)
    } else {
        x.sin_cos()
    }
}

/// `sin[i], cos[i] = sin x[i], cos x[i]` for every `i` of `x` (`sin` and `cos` at
/// least as long). The length must be a multiple of [`WIDTH`] (pad with zeros): the
/// values are taken [`WIDTH`] at a time, so that the compiler computes them in vector
/// registers.
#[inline(always)]
pub fn sin_cos_slice(x: &[f64], sin: &mut [f64], cos: &mut [f64]) {
    assert!(
        x.len() % WIDTH == 0,
        "sin_cos_slice takes whole steps of {WIDTH} values"
    );
    let steps = x
        .chunks_exact(WIDTH)
        .zip(sin.chunks_exact_mut(WIDTH))
        .zip(cos.chunks_exact_mut(WIDTH));
    for ((x, sin), cos) in steps {
        let x: [f64; WIDTH] = x.try_into().expect("a whole step");
        let (s, c, covered) = lanes(x);
        sin.copy_from_slice(&s);
        cos.copy_from_slice(&c);
        // One `&` over the lanes' masks (a vector test), not a test per lane.
        if covered.iter().fold(u64::MAX, |all, &m| all & m) == 0 {
            for k in (0..WIDTH).filter(|&k| covered[k] == 0) {
                (sin[k], cos[k]) = x[k].sin_cos();
            }
        }
    }
}

/// `n` rounded up to a whole number of [`sin_cos_slice`]'s steps.
pub const fn padded(n: usize) -> usize {
    n.div_ceil(WIDTH) * WIDTH
}

/// `W` lanes: `(sin x, cos x, covered)`; a lane's values are meaningless where
/// `covered` is 0 rather than all ones (see the module documentation). Each statement is one
/// element-wise operation over the lanes, without branches, so that it vectorizes.
#[inline(always)]
fn lanes<const W: usize>(x: [f64; W]) -> ([f64; W], [f64; W], [u64; W]) {
    // n = round(x · 2/π), as a float and, in the low bits of `shifted`, the quadrant.
    let shifted = each::<W>(|k| x[k] * INV_PIO2 + ROUNDER);
    let n = each::<W>(|k| shifted[k] - ROUNDER);
    // y₀ + y₁ = x − n π/2 (fdlibm's __ieee754_rem_pio2, second iteration).
    let r = each::<W>(|k| x[k] - n[k] * PIO2_1);
    let w = each::<W>(|k| n[k] * PIO2_2);
    let y = each::<W>(|k| r[k] - w[k]);
    let w = each::<W>(|k| n[k] * PIO2_2T - ((r[k] - y[k]) - w[k]));
    let y0 = each::<W>(|k| y[k] - w[k]);
    let y1 = each::<W>(|k| (y[k] - y0[k]) - w[k]);
    let (s, c) = kernel(y0, y1);
    // Quadrant 1: (cos, −sin); 2: (−sin, −cos); 3: (−cos, sin). Selected and signed
    // with bit masks (all-ones where the quadrant is odd; the sign bit where negated),
    // which vectorize where branches and comparisons of integers would not.
    let quadrant: [u64; W] = std::array::from_fn(|k| shifted[k].to_bits());
    let pick = |k: usize, odd: f64, even: f64, negate: u64| {
        let swap = (quadrant[k] & 1).wrapping_neg();
        let bits = (odd.to_bits() & swap) | (even.to_bits() & !swap);
        f64::from_bits(bits ^ ((negate & 2) << 62))
    };
    let sin = each::<W>(|k| pick(k, c[k], s[k], quadrant[k]));
    let cos = each::<W>(|k| pick(k, s[k], c[k], quadrant[k].wrapping_add(1)));
    // |y₀| ≥ 2⁻⁴⁰ |x| unless the reduction cancelled; y₀ = x exactly when n = 0.
    // (`&` and `|`, not `&&` and `||`: no branches.)
    // (A mask rather than a `bool`: a vector compare's result as it is.)
    let covered = std::array::from_fn(|k| {
        let ok = (x[k].abs() <= MAX_REDUCED) & ((n[k] == 0.0) | (y0[k].abs() >= x[k].abs() * CANCELLED));
        (ok as u64).wrapping_neg()
    });
    (sin, cos, covered)
}

/// `(sin(y₀ + y₁), cos(y₀ + y₁))` for `|y₀| ≤ π/4`, `|y₁| ≤ ulp(y₀)/2` (fdlibm
/// `__kernel_sin(y₀, y₁, 1)` and `__kernel_cos(y₀, y₁)`).
#[inline(always)]
fn kernel<const W: usize>(x: [f64; W], y: [f64; W]) -> ([f64; W], [f64; W]) {
    let z = each::<W>(|k| x[k] * x[k]);
    // sin: x + x³ (S₁ + z r), with the tail's first-order term.
    let v = each::<W>(|k| z[k] * x[k]);
    let r = each::<W>(|k| S[1] + z[k] * (S[2] + z[k] * (S[3] + z[k] * (S[4] + z[k] * S[5]))));
    let sin = each::<W>(|k| x[k] - ((z[k] * (0.5 * y[k] - v[k] * r[k]) - y[k]) - v[k] * S[0]));
    // cos: 1 − z/2 + z² C(z) − x y, with 1 − z/2 split so that its rounding is kept.
    let r = each::<W>(|k| {
        z[k] * (C[0] + z[k] * (C[1] + z[k] * (C[2] + z[k] * (C[3] + z[k] * (C[4] + z[k] * C[5])))))
    });
    let hz = each::<W>(|k| 0.5 * z[k]);
    let w = each::<W>(|k| 1.0 - hz[k]);
    let cos = each::<W>(|k| w[k] + (((1.0 - w[k]) - hz[k]) + (z[k] * r[k] - x[k] * y[k])));
    (sin, cos)
}

/// π/2 as a head and a tail, and π rounded (fdlibm `e_acos.c`).
const PIO2_HI: f64 = f64::from_bits(0x3ff9_21fb_5444_2d18);
/// See [`PIO2_HI`].
const PIO2_LO: f64 = f64::from_bits(0x3c91_a626_3314_5c07);
/// See [`PIO2_HI`].
const PI: f64 = f64::from_bits(0x4009_21fb_5444_2d18);
/// The numerator of fdlibm's rational `asin(√z)/√z − 1 ≈ z P(z)/Q(z)` (pS0–pS5).
const PS: [f64; 6] = [
    f64::from_bits(0x3fc5_5555_5555_5555),
    f64::from_bits(0xbfd4_d612_03eb_6f7d),
    f64::from_bits(0x3fc9_c155_0e88_4455),
    f64::from_bits(0xbfa4_8228_b568_8f3b),
    f64::from_bits(0x3f49_efe0_7501_b288),
    f64::from_bits(0x3f02_3de1_0dfd_f709),
];
/// Its denominator, `1 + z (qS1 + …)` (qS1–qS4).
const QS: [f64; 4] = [
    f64::from_bits(0xc003_3a27_1c8a_2d4b),
    f64::from_bits(0x4000_2ae5_9c59_8ac8),
    f64::from_bits(0xbfe6_066c_1b8d_0159),
    f64::from_bits(0x3fb3_b8c5_b12e_9282),
];

/// `acos x` (rad, in `[0, π]`; NaN outside `[−1, 1]`), the same bits as [`acos_lanes`]
/// gives for `x`.
#[inline]
pub fn acos(x: f64) -> f64 {
    acos_lanes([x])[0]
}

/// `acos` of every lane, fdlibm's `__ieee754_acos` without branches: all three of its
/// cases are computed (a few operations more than one case) and each lane takes its
/// own, so that every lane performs the IEEE operations of fdlibm's path for it. The
/// one special case fdlibm tests for, `x = 1` (where its `x ≥ 1/2` formula would give
/// `0/0`), is selected too; `|x| < 2⁻⁵⁷` needs none (the formula rounds to the same
/// `π/2`), and `|x| > 1` or NaN come out NaN through the square root.
#[inline(always)]
pub fn acos_lanes<const W: usize>(x: [f64; W]) -> [f64; W] {
    let ax = each::<W>(|k| x[k].abs());
    // z = x² for |x| < 1/2, else (1 − |x|)/2 (exact for |x| ≥ 1/2).
    let mut small = [false; W];
    for (k, m) in small.iter_mut().enumerate() {
        *m = ax[k] < 0.5;
    }
    let z = each::<W>(|k| blend(small[k], x[k] * x[k], (1.0 - ax[k]) * 0.5));
    let p = each::<W>(|k| {
        z[k] * (PS[0] + z[k] * (PS[1] + z[k] * (PS[2] + z[k] * (PS[3] + z[k] * (PS[4] + z[k] * PS[5])))))
    });
    let q = each::<W>(|k| 1.0 + z[k] * (QS[0] + z[k] * (QS[1] + z[k] * (QS[2] + z[k] * QS[3]))));
    let r = each::<W>(|k| p[k] / q[k]);
    let s = each::<W>(|k| z[k].sqrt());
    // |x| < 1/2: π/2 − (x − (π/2_lo − x r)).
    let near_zero = each::<W>(|k| PIO2_HI - (x[k] - (PIO2_LO - x[k] * r[k])));
    // x ≤ −1/2: π − 2 (s + (r s − π/2_lo)).
    let negative = each::<W>(|k| PI - 2.0 * (s[k] + (r[k] * s[k] - PIO2_LO)));
    // x ≥ 1/2: 2 (s₀ + (r s + c)), s₀ = s with its low 32 bits cleared and
    // c = (z − s₀²)/(s + s₀) the rest of √z.
    let s0 = each::<W>(|k| f64::from_bits(s[k].to_bits() & 0xffff_ffff_0000_0000));
    let c = each::<W>(|k| (z[k] - s0[k] * s0[k]) / (s[k] + s0[k]));
    let positive = each::<W>(|k| 2.0 * (s0[k] + (r[k] * s[k] + c[k])));
    each::<W>(|k| {
        let large = blend(x[k] < 0.0, negative[k], positive[k]);
        blend(x[k] == 1.0, 0.0, blend(small[k], near_zero[k], large))
    })
}

/// `a` if `m`, else `b`, as a bit mask (which vectorizes where a branch would not).
#[inline(always)]
fn blend(m: bool, a: f64, b: f64) -> f64 {
    let m = (m as u64).wrapping_neg();
    f64::from_bits((a.to_bits() & m) | (b.to_bits() & !m))
}

/// `[f(0), f(1), …]`: one element-wise step over the lanes (a plain loop, which is
/// inlined and vectorized where `std::array::from_fn` was left a call).
#[inline(always)]
fn each<const W: usize>(f: impl Fn(usize) -> f64) -> [f64; W] {
    let mut out = [0.0; W];
    for (k, o) in out.iter_mut().enumerate() {
        *o = f(k);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// Distance in units in the last place between two finite doubles.
    fn ulps(a: f64, b: f64) -> u64 {
        let key = |v: f64| {
            let bits = v.to_bits() as i64;
            if bits < 0 {
                i64::MIN - bits
            } else {
                bits
            }
        };
        key(a).abs_diff(key(b))
    }

    /// A double-double: the value `hi + lo`, `|lo| ≤ ulp(hi)/2`.
    type Dd = (f64, f64);

    /// Two-sum and two-product without FMA (Dekker), enough for a test.
    fn two_sum(a: f64, b: f64) -> Dd {
        let s = a + b;
        let bb = s - a;
        (s, (a - (s - bb)) + (b - bb))
    }

    fn split(a: f64) -> Dd {
        let t = 134_217_729.0 * a;
        let hi = t - (t - a);
        (hi, a - hi)
    }

    fn two_prod(a: f64, b: f64) -> Dd {
        let p = a * b;
        let ((ah, al), (bh, bl)) = (split(a), split(b));
        (p, ((ah * bh - p) + ah * bl + al * bh) + al * bl)
    }

    fn mul((ah, al): Dd, (bh, bl): Dd) -> Dd {
        let (p, e) = two_prod(ah, bh);
        two_sum(p, e + ah * bl + al * bh)
    }

    fn add((ah, al): Dd, (bh, bl): Dd) -> Dd {
        let (s, e) = two_sum(ah, bh);
        two_sum(s, e + al + bl)
    }

    /// A double-double over a double: the quotient's head, then the remainder's.
    fn div((ah, al): Dd, b: f64) -> Dd {
        let q = ah / b;
        let (p, e) = two_prod(q, b);
        let q2 = (((ah - p) - e) + al) / b;
        two_sum(q, q2)
    }

    /// `sin` and `cos` in double-double arithmetic from their Taylor series after a
    /// reduction by π/2 to 160 bits: an independent reference good to ~1e-30.
    fn reference(x: f64) -> (f64, f64) {
        use std::f64::consts::FRAC_PI_2;
        // π/2 as three doubles (head, middle, tail).
        const P: [f64; 3] = [FRAC_PI_2, 6.123_233_995_736_766e-17, -1.497_384_904_859_169_7e-33];
        let n = (x / FRAC_PI_2).round();
        let (mut hi, mut lo) = (x, 0.0);
        for p in P {
            let (ph, pl) = two_prod(n, p);
            let (s, e) = two_sum(hi, -ph);
            hi = s;
            lo += e - pl;
        }
        let (hi, lo) = two_sum(hi, lo);
        // Taylor series in double-double.
        let y = (hi, lo);
        let y2 = mul(y, y);
        let (mut sin, mut cos) = ((0.0, 0.0), (0.0, 0.0));
        let (mut ts, mut tc) = (y, (1.0, 0.0));
        for k in 0..30 {
            sin = add(sin, ts);
            cos = add(cos, tc);
            let (a, b) = (
                (2 * k + 2) as f64 * (2 * k + 3) as f64,
                (2 * k + 1) as f64 * (2 * k + 2) as f64,
            );
            ts = mul(ts, div(y2, -a));
            tc = mul(tc, div(y2, -b));
        }
        let (s, c) = (sin.0 + sin.1, cos.0 + cos.1);
        match (n as i64).rem_euclid(4) {
            0 => (s, c),
            1 => (c, -s),
            2 => (-s, -c),
            _ => (-c, s),
        }
    }

    /// `asin u` for `|u| ≤ 1/2` given as a double-double, from its Taylor series
    /// `Σ (2k)!/(4ᵏ (k!)² (2k + 1)) u²ᵏ⁺¹` (60 terms: below 1e-35 at `|u| = 1/2`).
    fn asin_series(u: Dd) -> Dd {
        let u2 = mul(u, u);
        let (mut sum, mut power) = ((0.0, 0.0), u);
        for k in 0..60 {
            let n = (2 * k + 1) as f64;
            sum = add(sum, div(power, n));
            // power = (2k)!/(4ᵏ (k!)²) u²ᵏ⁺¹; consecutive coefficients have the
            // ratio (2k + 1)/(2k + 2).
            power = div(mul(mul(power, u2), (n, 0.0)), (2 * k + 2) as f64);
        }
        sum
    }

    /// `acos x` for `|x| ≤ 1` in double-double arithmetic, rounded once: `π/2 − asin x`
    /// for `|x| ≤ 1/2`, else `2 asin √((1 − |x|)/2)` (the argument exact, its root
    /// refined to a double-double), reflected about π/2 for `x < 0`.
    fn acos_reference(x: f64) -> f64 {
        const HALF_PI: Dd = (PIO2_HI, PIO2_LO);
        const PI_DD: Dd = (PI, 1.224_646_799_147_353_2e-16);
        if x.abs() <= 0.5 {
            let (h, l) = asin_series((x, 0.0));
            let a = add(HALF_PI, (-h, -l));
            return a.0 + a.1;
        }
        let t = (1.0 - x.abs()) * 0.5;
        let s = t.sqrt();
        let (p, e) = two_prod(s, s);
        let root = two_sum(s, ((t - p) - e) / (2.0 * s));
        let half = asin_series(root);
        let a = add(half, half);
        let a = if x < 0.0 { add(PI_DD, (-a.0, -a.1)) } else { a };
        a.0 + a.1
    }

    #[test]
    fn special_values_are_exact() {
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
        let (s, c) = sin_cos(-0.0);
        assert!(s == 0.0 && s.is_sign_negative() && c == 1.0);
        for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let (s, c) = sin_cos(x);
            assert!(s.is_nan() && c.is_nan());
        }
        // Beyond the reduced range: the C library's values.
        assert_eq!(sin_cos(1e9), 1e9f64.sin_cos());
        // Tiny angles: sin x = x, cos x = 1.
        assert_eq!(sin_cos(1e-300), (1e-300, 1.0));
    }

    #[test]
    fn within_one_ulp_on_a_dense_sweep() {
        let mut worst = 0;
        for i in -200_000..=200_000 {
            let x = i as f64 * 1e-4 + 1.234_567e-6;
            let (s, c) = sin_cos(x);
            let (rs, rc) = reference(x);
            worst = worst.max(ulps(s, rs)).max(ulps(c, rc));
        }
        assert!(worst <= 1, "worst error {worst} ulp");
    }

    #[test]
    fn agrees_with_the_c_library_near_multiples_of_half_pi() {
        for k in -2000i32..=2000 {
            let x0 = k as f64 * std::f64::consts::FRAC_PI_2;
            for x in [x0, x0.next_up(), x0.next_down()] {
                let (s, c) = sin_cos(x);
                let (rs, rc) = x.sin_cos();
                assert!(
                    (s - rs).abs() <= 2e-16 && (c - rc).abs() <= 2e-16,
                    "{x}: {s} {c} vs {rs} {rc}"
                );
            }
        }
    }

    #[test]
    fn acos_special_values() {
        assert_eq!(acos(1.0).to_bits(), 0);
        assert_eq!(acos(-1.0), PI + 2.0 * PIO2_LO);
        assert_eq!(acos(0.0), PIO2_HI);
        assert_eq!(acos(-0.0), PIO2_HI);
        assert_eq!(acos(1e-300), PIO2_HI);
        assert_eq!(acos(f64::MIN_POSITIVE / 4.0), PIO2_HI);
        for x in [
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            1.0f64.next_up(),
            (-1.0f64).next_down(),
            2.0,
            -3.0,
        ] {
            assert!(acos(x).is_nan(), "acos({x}) = {}", acos(x));
        }
        for x in [
            0.5,
            -0.5,
            0.5f64.next_down(),
            0.5f64.next_up(),
            1.0f64.next_down(),
            (-1.0f64).next_up(),
        ] {
            assert!(ulps(acos(x), acos_reference(x)) <= 1, "{x}");
        }
    }

    #[test]
    fn acos_within_one_ulp_on_a_dense_sweep() {
        let mut worst = 0;
        let mut check = |x: f64| {
            let a = acos(x);
            worst = worst.max(ulps(a, acos_reference(x)));
            // The C library's acos (correctly rounded in glibc) is at most as far.
            assert!(ulps(a, x.acos()) <= 1, "{x}: {a} vs {}", x.acos());
        };
        for i in -199_999..=199_999 {
            check(i as f64 * 5e-6 + 1.234_567e-9);
        }
        // Close to ±1, where the argument of the root has few bits.
        for k in 1..=20_000u64 {
            check(f64::from_bits(1.0f64.to_bits() - k * 997));
            check(-f64::from_bits(1.0f64.to_bits() - k * 997));
        }
        assert!(worst <= 1, "worst error {worst} ulp");
    }

    proptest! {
        #[test]
        fn acos_lanes_equal_scalar_bit_for_bit(xs in proptest::array::uniform8(-1.0f64..=1.0)) {
            let lanes = acos_lanes(xs);
            for (x, a) in xs.iter().zip(lanes) {
                prop_assert_eq!(a.to_bits(), acos(*x).to_bits());
            }
        }

        #[test]
        fn acos_within_one_ulp_of_the_reference(x in -1.0f64..=1.0) {
            let a = acos(x);
            prop_assert!(ulps(a, acos_reference(x)) <= 1, "{} {} {}", x, a, acos_reference(x));
        }

        #[test]
        fn slice_equals_scalar_bit_for_bit(xs in proptest::collection::vec(-40.0f64..40.0, 0..19)) {
            let mut xs = xs;
            xs.resize(padded(xs.len()), 0.0);
            let (mut s, mut c) = (vec![0.0; xs.len()], vec![0.0; xs.len()]);
            sin_cos_slice(&xs, &mut s, &mut c);
            for (i, &x) in xs.iter().enumerate() {
                let (si, ci) = sin_cos(x);
                prop_assert_eq!((s[i].to_bits(), c[i].to_bits()), (si.to_bits(), ci.to_bits()));
            }
        }

        #[test]
        fn within_one_ulp_of_the_reference(x in -1e4f64..1e4) {
            let (s, c) = sin_cos(x);
            let (rs, rc) = reference(x);
            prop_assert!(ulps(s, rs) <= 1 && ulps(c, rc) <= 1, "{} {} {} {} {}", x, s, rs, c, rc);
        }
    }
}
