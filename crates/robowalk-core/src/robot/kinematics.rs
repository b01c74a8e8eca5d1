//! RoboWalk leg kinematics (docs/model.md §6, paper Eqs. 2–6), without trigonometry.
//!
//! With `d = E − O`, `P = |d|`, the knee K is the intersection of the circles
//! `|K − O| = L` and `|E − K| = r` on the side *forward* of the O–E line (the paper's
//! branch `θ₁ = θa + θb`): `K = O + (a d + h ẑ×d)/P`, `a = (L² − r² + P²)/(2P)`,
//! `h = √(L² − a²)`. The link unit vectors are `e₁ = u(θ₁) = (K − O)/L` and
//! `e₂ = u(θ₁ + θ₂) = (E − K)/r`; `cos θ₂ = e₁·e₂`, `sin θ₂ = e₁ × e₂ ≤ 0`.
//! Reachable only if `|L − r| ≤ P ≤ L + r`.
//!
//! Rates: `Ė − Ȯ = L θ̇₁ e₁' + r θ̇₁₂ e₂'` (`θ₁₂ = θ₁ + θ₂`, `e' = ẑ × e`); dotting with
//! `e₂` and `e₁` (`e₁'·e₂ = e₁ × e₂ = sin θ₂`) gives `θ̇₁ = (w·e₂)/(L sin θ₂)`,
//! `θ̇₁₂ = −(w·e₁)/(r sin θ₂)`. This is `Θ̇ = J⁻¹ (Ė − Ȯ)`. Accelerations solve the same
//! system with `w = Ë − Ö + L θ̇₁² e₁ + r θ̇₁₂² e₂` (that is `(Ë − Ö) − J̇ Θ̇`).

use crate::human::PointKinematics;
use crate::simd::{Real, V2};
use crate::spatial::Vec2;

/// One leg's configuration and rates at one sample.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LegKinematics {
    /// Unit vector O→K (`u(θ₁)`).
    pub e1: Vec2,
    /// Unit vector K→E (`u(θ₁ + θ₂)`).
    pub e2: Vec2,
    /// `sin θ₂ = e₁ × e₂` (≤ 0 on the knee-forward branch).
    pub sin_theta2: f64,
    /// `cos θ₂ = e₁ · e₂`.
    pub cos_theta2: f64,
    /// `θ̇₁`, `θ̇₁ + θ̇₂` (rad/s).
    pub w1: f64,
    /// See `w1`.
    pub w12: f64,
    /// `θ̈₁`, `θ̈₁ + θ̈₂` (rad/s²).
    pub a1: f64,
    /// See `a1`.
    pub a12: f64,
    /// `−r/(hP)` and `L/(hP)` (1/m), with `1/(hP) = −1/(L r sin θ₂)` the inverse of
    /// the leg's Jacobian determinant up to sign: `θ̇₁ = rk (w·e₂)`,
    /// `θ̇₁₂ = lk (w·e₁)`; the dynamics solves its 2×2 system with them.
    pub rk: f64,
    /// See `rk`.
    pub lk: f64,
}

impl LegKinematics {
    /// θ₁ (rad), from the downward vertical.
    pub fn theta1(&self) -> f64 {
        self.e1.x.atan2(-self.e1.y)
    }

    /// θ₂ (rad), ≤ 0.
    pub fn theta2(&self) -> f64 {
        self.sin_theta2.atan2(self.cos_theta2)
    }

    /// The motor speed θ̇₂ (rad/s).
    pub fn theta2_rate(&self) -> f64 {
        self.w12 - self.w1
    }

    /// θ̈₂ (rad/s²).
    pub fn theta2_accel(&self) -> f64 {
        self.a12 - self.a1
    }
}

/// How far a leg is from reaching E (m): 0 when `|L − r| ≤ P ≤ L + r` (per lane).
#[inline(always)]
pub fn reach_shortfall<T: Real>(l: T, r: T, p: T) -> T {
    let (sum, diff) = (l + r, (l - r).abs());
    T::select(p.gt(sum), p - sum, T::select(p.lt(diff), diff - p, T::splat(0.0)))
}

/// [`reach_shortfall`] with the side it misses on: positive when E is beyond `L + r`,
/// negative when it is inside `|L − r|`, 0 when the leg reaches.
#[inline]
pub fn signed_reach_shortfall(l: f64, r: f64, p: f64) -> f64 {
    let s = reach_shortfall(l, r, p);
    if p > l + r {
        s
    } else {
        -s
    }
}

/// E relative to O: everything about a leg's two end points that no design changes.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Chord {
    /// `d = E − O` (m), `P = |d|`, `P²`, `1/P`, `1/(2P)` (as `0.5 · (1/P)`).
    pub d: Vec2,
    /// See `d`.
    pub p: f64,
    /// See `d`.
    pub p2: f64,
    /// See `d`.
    pub inv_p: f64,
    /// See `d`.
    pub half_inv_p: f64,
    /// `Ė − Ȯ` (m/s).
    pub w: Vec2,
    /// `Ë − Ö` (m/s²).
    pub z: Vec2,
}

impl Chord {
    /// The chord from O to E.
    #[inline]
    pub fn new(o: &PointKinematics, e: &PointKinematics) -> Chord {
        let d = e.pos - o.pos;
        let p2 = d.norm_squared();
        let p = p2.sqrt();
        Chord {
            d,
            p,
            p2,
            inv_p: 1.0 / p,
            half_inv_p: 0.5 * (1.0 / p),
            w: e.vel - o.vel,
            z: e.acc - o.acc,
        }
    }
}

/// One leg's configuration and rates per lane: [`LegKinematics`] over a lane type.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LaneKinematics<T> {
    /// Unit vector O→K.
    pub e1: V2<T>,
    /// Unit vector K→E.
    pub e2: V2<T>,
    /// `cos θ₂` (`sin θ₂` and `θ̇₁ + θ̇₂` are left to [`leg_kinematics`]: neither the
    /// dynamics nor the batched cost reads them).
    pub cos_theta2: T,
    /// `θ̇₁` (rad/s).
    pub w1: T,
    /// `θ̈₁`, `θ̈₁ + θ̈₂` (rad/s²).
    pub a1: T,
    /// See `a1`.
    pub a12: T,
    /// `−r/(hP)`, `L/(hP)` (1/m).
    pub rk: T,
    /// See `rk`.
    pub lk: T,
}

impl LegKinematics {
    /// One lane's kinematics with its `sin θ₂` and `θ̇₁ + θ̇₂`.
    #[inline(always)]
    fn from_lane(k: LaneKinematics<f64>, sin_theta2: f64, w12: f64) -> LegKinematics {
        LegKinematics {
            e1: k.e1.vec2(),
            e2: k.e2.vec2(),
            sin_theta2,
            cos_theta2: k.cos_theta2,
            w1: k.w1,
            w12,
            a1: k.a1,
            a12: k.a12,
            rk: k.rk,
            lk: k.lk,
        }
    }
}

impl From<&LegKinematics> for LaneKinematics<f64> {
    #[inline(always)]
    fn from(k: &LegKinematics) -> LaneKinematics<f64> {
        LaneKinematics {
            e1: k.e1.into(),
            e2: k.e2.into(),
            cos_theta2: k.cos_theta2,
            w1: k.w1,
            a1: k.a1,
            a12: k.a12,
            rk: k.rk,
            lk: k.lk,
        }
    }
}

/// What the IK needs of a leg's lengths `L`, `r` (one per lane), computed once per design
/// instead of once per sample: the same IEEE operations on the same operands, so the
/// results do not change by a bit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LaneLengths<T> {
    /// `L`, `r` (m).
    pub l: T,
    /// See `l`.
    pub r: T,
    /// `−r`.
    pub neg_r: T,
    /// `L²` (`L · L`).
    pub l2: T,
    /// `L² − r²`.
    pub l2_minus_r2: T,
    /// `1/L`, `1/r`, `(1/L)/r`.
    pub inv_l: T,
    /// See `inv_l`.
    pub inv_r: T,
    /// See `inv_l`.
    pub lr_inv: T,
    /// `L + r`, `|L − r|` (the reach limits).
    pub sum: T,
    /// See `sum`.
    pub diff: T,
}

impl<T: Real> LaneLengths<T> {
    /// The per-design constants of lengths `l`, `r`.
    #[inline(always)]
    pub fn new(l: T, r: T) -> LaneLengths<T> {
        let inv_l = T::splat(1.0) / l;
        LaneLengths {
            l,
            r,
            neg_r: -r,
            l2: l * l,
            l2_minus_r2: l * l - r * r,
            inv_l,
            inv_r: T::splat(1.0) / r,
            lr_inv: inv_l / r,
            sum: l + r,
            diff: (l - r).abs(),
        }
    }

    /// [`reach_shortfall`] at distance `p`.
    #[inline(always)]
    pub fn shortfall(&self, p: T) -> T {
        T::select(
            p.gt(self.sum),
            p - self.sum,
            T::select(p.lt(self.diff), self.diff - p, T::splat(0.0)),
        )
    }
}

/// The IK and rates of legs of lengths `len` (one per lane) over `chord`, the one
/// kernel of the scalar and the batched cost. Lanes that cannot reach E
/// ([`reach_shortfall`] `> 0` or `P = 0`) get meaningless values: the caller masks them.
///
/// Closed forms on the branch (no trigonometry, one square root, one division per
/// sample; the design's reciprocals come with `len`):
/// `e₁ × d = −hP/L` and `e₁ · d = aP/L`, so `sin θ₂ = −hP/(L r)`,
/// `cos θ₂ = (aP − L²)/(L r)`, and with `k = 1/(hP)`:
/// `θ̇₁ = −r k (w·e₂)`, `θ̇₁₂ = L k (w·e₁)` (likewise for the accelerations); `−r k`
/// and `L k` are kept for the dynamics.
#[inline(always)]
pub fn lane_kinematics<T: Real>(len: &LaneLengths<T>, chord: &Chord) -> LaneKinematics<T> {
    kinematics_and_rates(len, chord).0
}

/// [`lane_kinematics`] with the two values it computes on the way that only the scalar
/// [`leg_kinematics`] keeps: `hP` and `θ̇₁₂` (inlined, so the lanes drop them).
#[inline(always)]
fn kinematics_and_rates<T: Real>(len: &LaneLengths<T>, chord: &Chord) -> (LaneKinematics<T>, T, T) {
    let s = T::splat;
    let (l, r) = (len.l, len.r);
    let (p, inv_p) = (s(chord.p), s(chord.inv_p));
    let (d, w) = (V2::<T>::splat(chord.d), V2::<T>::splat(chord.w));
    let (a, h) = knee_offsets(len, chord);
    let e1 = (d.scale(a) + d.perp().scale(h)).scale(inv_p * len.inv_l);
    let e2 = (d - e1.scale(l)).scale(len.inv_r);
    let hp = h * p;
    // −hP·(1/(L r)) equals the former (−h)P·(1/(L r)) bit for bit (negation is exact).
    let k = s(1.0) / hp;
    let (rk, lk) = (len.neg_r * k, l * k);
    let w1 = rk * w.dot(e2);
    let w12 = lk * w.dot(e1);
    let z = V2::splat(chord.z) + e1.scale(l * w1 * w1) + e2.scale(r * w12 * w12);
    let k = LaneKinematics {
        e1,
        e2,
        cos_theta2: (a * p - len.l2) * len.lr_inv,
        w1,
        a1: rk * z.dot(e2),
        a12: lk * z.dot(e1),
        rk,
        lk,
    };
    (k, hp, w12)
}

/// The knee's coordinates along the chord and off it, `a = (L² − r² + P²)/(2P)` and
/// `h = √(L² − a²)` (per lane; `h = 0` where the circles miss).
#[inline(always)]
fn knee_offsets<T: Real>(len: &LaneLengths<T>, chord: &Chord) -> (T, T) {
    let s = T::splat;
    // `(x · 0.5) · (1/P)` is `x · (0.5 · (1/P))` bit for bit: halving is exact.
    let a = (len.l2_minus_r2 + s(chord.p2)) * s(chord.half_inv_p);
    (a, (len.l2 - a * a).max(s(0.0)).sqrt())
}

/// Inverse kinematics and rates of a leg of lengths `l`, `r` over `chord`; `None` when
/// E is out of reach: [`lane_kinematics`] on one lane, with `sin θ₂ = −hP/(L r)` and
/// `θ̇₁₂ = L k (w·e₁)` from its own `hP` and `θ̇₁₂`.
#[inline(always)]
pub fn leg_kinematics(l: f64, r: f64, chord: &Chord) -> Option<LegKinematics> {
    if reach_shortfall(l, r, chord.p) > 0.0 || chord.p == 0.0 {
        return None;
    }
    let len = LaneLengths::new(l, r);
    let (k, hp, w12) = kinematics_and_rates(&len, chord);
    Some(LegKinematics::from_lane(k, -hp * len.lr_inv, w12))
}

/// [`leg_kinematics`] between two points.
pub fn leg_kinematics_between(
    l: f64,
    r: f64,
    o: &PointKinematics,
    e: &PointKinematics,
) -> Option<LegKinematics> {
    leg_kinematics(l, r, &Chord::new(o, e))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spatial::u;

    /// A smooth synthetic O, E trajectory (pelvis bobbing, foot swinging), with derivatives.
    fn o_e(t: f64) -> (PointKinematics, PointKinematics) {
        let (s, c) = (3.0 * t).sin_cos();
        let o = PointKinematics {
            pos: Vec2::new(0.4 * t, 1.0 + 0.03 * s),
            vel: Vec2::new(0.4, 0.09 * c),
            acc: Vec2::new(0.0, -0.27 * s),
        };
        let (s2, c2) = (2.0 * t + 0.5).sin_cos();
        let e = PointKinematics {
            pos: Vec2::new(0.4 * t + 0.3 * s2, 0.1 + 0.05 * c2),
            vel: Vec2::new(0.4 + 0.6 * c2, -0.1 * s2),
            acc: Vec2::new(-1.2 * s2, -0.2 * c2),
        };
        (o, e)
    }

    #[test]
    fn ik_closes_the_chain_on_the_knee_forward_branch() {
        // Paper Eqs. 27–28: O + L u(θ₁) + r u(θ₁ + θ₂) = E, with θ₁ = θa + θb (Eqs. 2–4).
        let (l, r) = (0.55, 0.5);
        for i in 0..50 {
            let (o, e) = o_e(0.05 * i as f64);
            let k = leg_kinematics_between(l, r, &o, &e).unwrap();
            let (t1, t2) = (k.theta1(), k.theta2());
            let closed = o.pos + u(t1) * l + u(t1 + t2) * r;
            assert!((k.sin_theta2 - k.e1.cross(k.e2)).abs() < 1e-12);
            assert!((k.cos_theta2 - k.e1.dot(k.e2)).abs() < 1e-12);
            assert!((closed - e.pos).norm() < 1e-12);
            let d = e.pos - o.pos;
            let p = d.norm();
            let theta_a = d.x.atan2(-d.y);
            let theta_b = ((l * l + p * p - r * r) / (2.0 * l * p)).acos();
            assert!((t1 - (theta_a + theta_b)).abs() < 1e-12);
            assert!((t2 + ((p * p - l * l - r * r) / (2.0 * l * r)).acos()).abs() < 1e-12);
        }
    }

    #[test]
    fn rates_match_finite_differences_of_the_ik() {
        let (l, r, h) = (0.6, 0.45, 1e-5);
        for i in 0..20 {
            let t = 0.1 * i as f64;
            let at = |t: f64| {
                let (o, e) = o_e(t);
                leg_kinematics_between(l, r, &o, &e).unwrap()
            };
            let (m, c, p) = (at(t - h), at(t), at(t + h));
            let fd = |f: fn(&LegKinematics) -> f64| (f(&p) - f(&m)) / (2.0 * h);
            assert!((fd(|k| k.theta1()) - c.w1).abs() < 1e-7);
            assert!((fd(|k| k.theta1() + k.theta2()) - c.w12).abs() < 1e-7);
            assert!((fd(|k| k.w1) - c.a1).abs() < 1e-6);
            assert!((fd(|k| k.w12) - c.a12).abs() < 1e-6);
        }
    }

    #[test]
    fn out_of_reach_is_reported() {
        let (o, e) = o_e(0.0);
        let p = (e.pos - o.pos).norm();
        assert!(leg_kinematics_between(0.3, 0.3, &o, &e).is_none());
        assert!((reach_shortfall(0.3, 0.3, p) - (p - 0.6)).abs() < 1e-15);
        assert!((reach_shortfall(2.0, 0.3, p) - (1.7 - p)).abs() < 1e-15);
        assert_eq!(reach_shortfall(0.6, 0.6, p), 0.0);
    }
}
