//! RoboWalk leg dynamics and control (docs/model.md §7, paper Eqs. 14–21), in closed form.
//!
//! Unknowns per leg: the rail forces `F₁n₁ + F₂n₂` (through O), the knee force `A`
//! (lower link on upper link), the ankle force `B` (shoe on lower link) and the motor
//! torque `Tm` (lower link/motor on upper link). With `g` the gravity vector:
//!
//! * lower link forces: `B = A + m₂ (a_G2 − g)`;
//! * lower link moments about K, with B eliminated:
//!   `r e₂ × A − Tm = c₂ := I₂ θ̈₁₂ − (r m₂ / 2) e₂ × (a_G2 − g)`;
//! * upper link moments about O (the rail forces drop out):
//!   `L e₁ × A + Tm = c₁ := I₁ θ̈₁ + m₁ (G₁ − O) × (a_G1 − g)`;
//! * upper link forces: `F₁n₁ + F₂n₂ = m₁ (a_G1 − g) − A`, so the seat (rail) force on
//!   the user is `S = A − m₁ (a_G1 − g)`.
//!
//! Control (the 7th equation): a **free** leg has `Tm = 0`, and the two moment
//! equations give `A` (a 2×2 system, singular at full extension where `e₁ × e₂ = 0`);
//! a **supporting** leg makes `S_y` equal a target, which fixes `A_y`, and the sum of
//! the moment equations, `(E − O) × A = c₁ + c₂`, gives `A_x`; then `Tm = c₁ − L e₁ × A`.

use super::design::LegGeometry;
use super::kinematics::{LaneKinematics, LegKinematics};
use crate::human::PointKinematics;
use crate::simd::{Real, V2};
use crate::spatial::Vec2;

/// The control law of one leg at one sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Control {
    /// Motor off: `Tm = 0` (swing leg; both legs in DSP).
    Free,
    /// Stance leg: the leg's vertical seat force on the user equals this (N, ground y).
    SeatVertical(f64),
}

/// The forces of one leg at one sample (ground axes).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LegForces {
    /// Motor torque `Tm`, lower link/motor on upper link (N·m, +z).
    pub tm: f64,
    /// Knee force `A`, lower link on upper link (N).
    pub a: Vec2,
    /// Ankle force `B`, shoe on lower link (N); the user's foot feels `−B`.
    pub b: Vec2,
    /// Seat force on the user from this leg, `S = −(F₁n₁ + F₂n₂)` (N), at O.
    pub seat: Vec2,
}

/// A leg's geometry and mass model per lane (the part of [`LegGeometry`] the
/// dynamics reads).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LaneGeometry<T> {
    /// `L`, `r` (m).
    pub l: T,
    /// See `l`.
    pub r: T,
    /// Upper-link COM relative to O in `(e₁, e₁')` coordinates (m).
    pub g1: V2<T>,
    /// Link moments of inertia about their COMs (kg·m²).
    pub i1: T,
    /// See `i1`.
    pub i2: T,
    /// Link masses (kg; the device's, the same in every lane).
    pub m1: f64,
    /// See `m1`.
    pub m2: f64,
    /// `r/2` (m; per design, hoisted out of the sample loop).
    pub half_r: T,
}

impl<T: Real> LaneGeometry<T> {
    /// The lane geometry from its parts (computes the hoisted products).
    #[inline(always)]
    pub fn new(l: T, r: T, g1: V2<T>, i1: T, i2: T, m1: f64, m2: f64) -> LaneGeometry<T> {
        LaneGeometry {
            l,
            r,
            g1,
            i1,
            i2,
            m1,
            m2,
            half_r: T::splat(0.5) * r,
        }
    }
}

impl From<&LegGeometry> for LaneGeometry<f64> {
    #[inline(always)]
    fn from(g: &LegGeometry) -> LaneGeometry<f64> {
        LaneGeometry::new(g.l, g.r, g.g1.into(), g.i1, g.i2, g.m1, g.m2)
    }
}

/// One leg's forces per lane: [`LegForces`] over a lane type.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LaneForces<T> {
    /// Motor torque `Tm` (N·m).
    pub tm: T,
    /// Knee force `A`, ankle force `B`, seat force `S` (N, ground).
    pub a: V2<T>,
    /// See `a`.
    pub b: V2<T>,
    /// See `a`.
    pub seat: V2<T>,
}

/// Accelerations of the two link COMs (m/s²).
#[inline(always)]
fn com_accelerations<T: Real>(
    g: &LaneGeometry<T>,
    k: &LaneKinematics<T>,
    o_acc: Vec2,
    e_acc: Vec2,
) -> (V2<T>, V2<T>) {
    let (e1, e1p) = (k.e1, k.e1.perp());
    // d²/dt² e₁ = e₁' θ̈₁ − e₁ θ̇₁²;  d²/dt² e₁' = −e₁ θ̈₁ − e₁' θ̇₁² = ẑ × d²/dt² e₁.
    // The perpendicular is exact: its components are the same products and
    // differences, negated (IEEE rounding is symmetric), so computing them again
    // would give the same bits.
    let w2 = k.w1 * k.w1;
    let ddot_e1 = e1p.scale(k.a1) - e1.scale(w2);
    let ddot_e1p = ddot_e1.perp();
    let o_acc = V2::splat(o_acc);
    let a_g1 = o_acc + ddot_e1.scale(g.g1.x) + ddot_e1p.scale(g.g1.y);
    let a_k = o_acc + ddot_e1.scale(g.l);
    (a_g1, (a_k + V2::splat(e_acc)).scale(T::splat(0.5)))
}

/// Solves one leg's seven equations per lane, the one kernel of the scalar and the
/// batched cost: `seat = None` is [`Control::Free`], `Some((S_y, d))` is
/// [`Control::SeatVertical`] with `d = E − O`; `o_acc`, `e_acc` are Ö and Ë.
///
/// Without divisions by lane values: the free leg's 2×2 system has determinant
/// `u₁ × u₂ = L r sin θ₂ = −hP` (docs/model.md §6), whose inverse the kinematics
/// already has, so `A = (c₁ u₂ − c₂ u₁)/(u₁ × u₂) = rk c₁ e₂ + lk c₂ e₁`
/// ([`LaneKinematics::rk`]); the stance leg's `A_x` multiplies by the sample's `1/d_y`.
/// The lower link enters only as `m₂ (a_G2 − g)`, scaled once.
#[inline(always)]
pub fn lane_forces<T: Real>(
    g: &LaneGeometry<T>,
    k: &LaneKinematics<T>,
    o_acc: Vec2,
    e_acc: Vec2,
    gravity: Vec2,
    seat: Option<(T, Vec2)>,
) -> LaneForces<T> {
    let s = T::splat;
    let (a_g1, a_g2) = com_accelerations(g, k, o_acc, e_acc);
    let g1_rel = k.e1.scale(g.g1.x) + k.e1.perp().scale(g.g1.y);
    let gravity = V2::splat(gravity);
    let upper = a_g1 - gravity;
    // m₂ (a_G2 − g).
    let lower = (a_g2 - gravity).scale(s(g.m2));
    let c1 = g.i1 * k.a1 + s(g.m1) * g1_rel.cross(upper);
    let c2 = g.i2 * k.a12 - g.half_r * k.e2.cross(lower);
    let u1 = k.e1.scale(g.l);
    let (a, tm) = match seat {
        None => (k.e2.scale(k.rk * c1) + k.e1.scale(k.lk * c2), s(0.0)),
        Some((target, d)) => {
            let ay = target + s(g.m1) * upper.y;
            let a = V2 {
                x: (s(d.x) * ay - (c1 + c2)) * s(1.0 / d.y),
                y: ay,
            };
            (a, c1 - u1.cross(a))
        }
    };
    LaneForces {
        tm,
        a,
        b: a + lower,
        seat: a - upper.scale(s(g.m1)),
    }
}

/// Solves one leg's seven equations under `control`: [`lane_forces`] on one lane.
#[inline(always)]
pub fn leg_forces(
    geom: &LegGeometry,
    k: &LegKinematics,
    o: &PointKinematics,
    e: &PointKinematics,
    gravity: Vec2,
    control: Control,
) -> LegForces {
    let seat = match control {
        Control::Free => None,
        Control::SeatVertical(target) => Some((target, e.pos - o.pos)),
    };
    let f = lane_forces(&geom.into(), &k.into(), o.acc, e.acc, gravity, seat);
    LegForces {
        tm: f.tm,
        a: f.a.vec2(),
        b: f.b.vec2(),
        seat: f.seat.vec2(),
    }
}

/// The signed rail-force magnitudes `(F₁, F₂)` along `n₁, n₂` (unit vectors from the
/// bearings toward O) that make up `F₁n₁ + F₂n₂ = −S` (N).
pub fn rail_forces(geom: &LegGeometry, k: &LegKinematics, seat: Vec2) -> (f64, f64) {
    let to_ground = |b: Vec2| k.e1 * b.x + k.e1.perp() * b.y;
    let n1 = -to_ground(geom.bearing1);
    let n2 = -to_ground(geom.bearing2);
    let rhs = -seat;
    let det = n1.cross(n2);
    (rhs.cross(n2) / det, n1.cross(rhs) / det)
}

/// The link COM positions, velocities and accelerations (for energy and plotting).
pub fn link_states(
    geom: &LegGeometry,
    k: &LegKinematics,
    o: &PointKinematics,
    e: &PointKinematics,
) -> [PointKinematics; 2] {
    let (a_g1, a_g2) = com_accelerations(&geom.into(), &k.into(), o.acc, e.acc);
    let (a_g1, a_g2) = (a_g1.vec2(), a_g2.vec2());
    let (e1, e1p) = (k.e1, k.e1.perp());
    let g1_rel = e1 * geom.g1.x + e1p * geom.g1.y;
    // d/dt e₁ = e₁' θ̇₁, d/dt e₁' = −e₁ θ̇₁.
    let v_g1 = o.vel + (e1p * geom.g1.x - e1 * geom.g1.y) * k.w1;
    let k_pos = o.pos + e1 * geom.l;
    let v_k = o.vel + e1p * (geom.l * k.w1);
    [
        PointKinematics {
            pos: o.pos + g1_rel,
            vel: v_g1,
            acc: a_g1,
        },
        PointKinematics {
            pos: (k_pos + e.pos) * 0.5,
            vel: (v_k + e.vel) * 0.5,
            acc: a_g2,
        },
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::design::{Design, DeviceSettings};
    use crate::robot::kinematics::leg_kinematics_between;

    const G: Vec2 = Vec2::new(0.0, -9.80665);

    /// Smooth synthetic O and E motions (with exact derivatives) and their states at t.
    fn o_e(t: f64) -> (PointKinematics, PointKinematics) {
        let (s, c) = (2.5 * t).sin_cos();
        let o = PointKinematics {
            pos: Vec2::new(0.5 * t + 0.02 * s, 0.98 + 0.03 * c),
            vel: Vec2::new(0.5 + 0.05 * c, -0.075 * s),
            acc: Vec2::new(-0.125 * s, -0.1875 * c),
        };
        let (s2, c2) = (1.7 * t + 0.3).sin_cos();
        let e = PointKinematics {
            pos: Vec2::new(0.5 * t + 0.25 * s2, 0.12 + 0.04 * c2),
            vel: Vec2::new(0.5 + 0.425 * c2, -0.068 * s2),
            acc: Vec2::new(-0.7225 * s2, -0.1156 * c2),
        };
        (o, e)
    }

    fn solve(t: f64, control: Control) -> (LegGeometry, LegKinematics, LegForces, [PointKinematics; 2]) {
        let geom = LegGeometry::new(
            &Design::new(0.52, 0.5, 0.22, 28f64.to_radians()),
            &DeviceSettings::default(),
        );
        let (o, e) = o_e(t);
        let k = leg_kinematics_between(geom.l, geom.r, &o, &e).unwrap();
        let f = leg_forces(&geom, &k, &o, &e, G, control);
        (geom, k, f, link_states(&geom, &k, &o, &e))
    }

    #[test]
    fn each_link_obeys_newton_and_euler() {
        // Re-derive every equation of docs/model.md §7 from the solved forces.
        for control in [Control::Free, Control::SeatVertical(235.0)] {
            let (geom, k, f, [g1, g2]) = solve(0.4, control);
            let (o, e) = o_e(0.4);
            let rails = -f.seat;
            let kpos = o.pos + k.e1 * geom.l;
            // Upper link: rails + A + m₁g = m₁ a_G1; moments about O.
            assert!((rails + f.a + G * geom.m1 - g1.acc * geom.m1).norm() < 1e-10);
            let m_o = (kpos - o.pos).cross(f.a) + (g1.pos - o.pos).cross(G * geom.m1) + f.tm;
            let rhs_o = geom.i1 * k.a1 + (g1.pos - o.pos).cross(g1.acc * geom.m1);
            assert!((m_o - rhs_o).abs() < 1e-10);
            // Lower link: −A + B + m₂g = m₂ a_G2; moments about K.
            assert!((-f.a + f.b + G * geom.m2 - g2.acc * geom.m2).norm() < 1e-10);
            let m_k = (e.pos - kpos).cross(f.b) + (g2.pos - kpos).cross(G * geom.m2) - f.tm;
            let rhs_k = geom.i2 * k.a12 + (g2.pos - kpos).cross(g2.acc * geom.m2);
            assert!((m_k - rhs_k).abs() < 1e-10);
            match control {
                Control::Free => assert_eq!(f.tm, 0.0),
                Control::SeatVertical(t) => assert!((f.seat.y - t).abs() < 1e-10),
            }
            let (f1, f2) = rail_forces(&geom, &k, f.seat);
            let to_ground = |b: Vec2| k.e1 * b.x + k.e1.perp() * b.y;
            let sum = -to_ground(geom.bearing1) * f1 - to_ground(geom.bearing2) * f2;
            assert!((sum - rails).norm() < 1e-10);
        }
    }

    #[test]
    fn massless_leg_pushes_along_o_to_e() {
        // A two-force member: the rails pass through O, the ankle is a pin, Tm internal.
        let device = DeviceSettings {
            m1: 0.0,
            m2: 0.0,
            ..DeviceSettings::default()
        };
        let geom = LegGeometry::new(&Design::new(0.52, 0.5, 0.22, 0.4), &device);
        let (o, e) = o_e(0.7);
        let k = leg_kinematics_between(geom.l, geom.r, &o, &e).unwrap();
        let f = leg_forces(&geom, &k, &o, &e, G, Control::SeatVertical(240.0));
        assert!(f.seat.cross(e.pos - o.pos).abs() < 1e-10 * f.seat.norm());
        assert!((f.seat - f.b).norm() < 1e-10);
    }

    #[test]
    fn motor_power_balances_robot_energy() {
        // d/dt (kinetic + potential energy of both links) = power of the external forces on
        // the leg (rails at the bearings, shoe at E) + the motor's power −Tm θ̇₂
        // (Tm acts +Tm on the upper link and −Tm on the lower one).
        let h = 1e-5;
        let energy = |t: f64| {
            let (geom, k, _, [g1, g2]) = solve(t, Control::SeatVertical(230.0));
            let kin = 0.5 * geom.m1 * g1.vel.norm_squared()
                + 0.5 * geom.i1 * k.w1 * k.w1
                + 0.5 * geom.m2 * g2.vel.norm_squared()
                + 0.5 * geom.i2 * k.w12 * k.w12;
            kin - geom.m1 * G.dot(g1.pos) - geom.m2 * G.dot(g2.pos)
        };
        for i in 0..10 {
            let t = 0.15 * i as f64;
            let de_dt = (energy(t + h) - energy(t - h)) / (2.0 * h);
            let (geom, k, f, _) = solve(t, Control::SeatVertical(230.0));
            let (o, e) = o_e(t);
            let (f1, f2) = rail_forces(&geom, &k, f.seat);
            let to_ground = |b: Vec2| k.e1 * b.x + k.e1.perp() * b.y;
            // Bearing i is at O + R b_i (link basis); its velocity is Ȯ + ω₁ ẑ × (R b_i).
            let bearing_power = |b: Vec2, fi: f64| {
                let rel = to_ground(b) * geom.big_r;
                let v = o.vel + rel.perp() * k.w1;
                (-to_ground(b) * fi).dot(v)
            };
            let p_rails = bearing_power(geom.bearing1, f1) + bearing_power(geom.bearing2, f2);
            let p_shoe = f.b.dot(e.vel);
            let p_motor = -f.tm * k.theta2_rate();
            let scale = p_rails.abs() + p_shoe.abs() + p_motor.abs();
            assert!(
                (de_dt - (p_rails + p_shoe + p_motor)).abs() < 1e-6 * scale.max(1.0),
                "t = {t}"
            );
        }
    }
}
