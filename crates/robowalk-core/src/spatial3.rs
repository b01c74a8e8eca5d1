//! Spatial algebra in 3D (docs/model.md §16.1), Featherstone's 6-D motion and force
//! vectors over nalgebra's 3-vectors and 3×3 matrices.
//!
//! A *motion* `(ω, v)` is an angular velocity and the velocity of the body point at the
//! frame origin; a *force* `(n, f)` is a moment about the frame origin and a force. Both
//! are expressed in some frame's axes. A [`Pose`] `(R, p)` places a child frame in a
//! parent frame: `R` holds the child's axes in parent coordinates, `p` is the child's
//! origin in parent coordinates, so a point `x_c` of the child is `R x_c + p` in the
//! parent. Moving vectors between the two frames (`×` the 3-D cross product):
//!
//! ```text
//! motion, parent → child:  ω_c = Rᵀ ω_p,            v_c = Rᵀ (v_p + ω_p × p)
//! force,  child → parent:  f_p = R f_c,             n_p = R n_c + p × f_p
//! ```

use nalgebra::{Matrix3, Vector3};
use std::ops::{Add, AddAssign, Neg, Sub};

/// A 3-vector (m, N, rad/s, ... depending on use).
pub type Vec3 = Vector3<f64>;
/// A 3×3 matrix (a rotation or a rotational inertia).
pub type Mat3 = Matrix3<f64>;

/// A spatial motion vector `(ω, v)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Motion {
    /// Angular part.
    pub w: Vec3,
    /// Linear part (velocity of the point at the frame origin).
    pub v: Vec3,
}

/// A spatial force vector `(n, f)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Force {
    /// Moment about the frame origin.
    pub n: Vec3,
    /// Force.
    pub f: Vec3,
}

impl Motion {
    /// The zero motion.
    pub const ZERO: Motion = Motion {
        w: Vec3::new(0.0, 0.0, 0.0),
        v: Vec3::new(0.0, 0.0, 0.0),
    };

    /// `(w, v)`.
    #[inline]
    pub fn new(w: Vec3, v: Vec3) -> Self {
        Motion { w, v }
    }

    /// `self × m` (Featherstone's `crm`): the rate of change of `m` seen from a frame
    /// moving with `self`.
    #[inline]
    pub fn cross_motion(&self, m: &Motion) -> Motion {
        Motion::new(cross(&self.w, &m.w), cross(&self.w, &m.v) + cross(&self.v, &m.w))
    }

    /// `self ×* f` (Featherstone's `crf`).
    #[inline]
    pub fn cross_force(&self, f: &Force) -> Force {
        Force::new(cross(&self.w, &f.n) + cross(&self.v, &f.f), cross(&self.w, &f.f))
    }

    /// `self · f`: the power of force `f` on motion `self`.
    #[inline]
    pub fn dot(&self, f: &Force) -> f64 {
        self.w.dot(&f.n) + self.v.dot(&f.f)
    }

    /// `self · s` for a scalar `s`.
    #[inline]
    pub fn scale(&self, s: f64) -> Motion {
        Motion::new(self.w * s, self.v * s)
    }
}

impl Force {
    /// The zero force.
    pub const ZERO: Force = Force {
        n: Vec3::new(0.0, 0.0, 0.0),
        f: Vec3::new(0.0, 0.0, 0.0),
    };

    /// `(n, f)`.
    #[inline]
    pub fn new(n: Vec3, f: Vec3) -> Self {
        Force { n, f }
    }

    /// A force `f` through the point `p`, as a spatial force about the origin.
    #[inline]
    pub fn at_point(p: Vec3, f: Vec3) -> Self {
        Force::new(p.cross(&f), f)
    }
}

impl Add for Motion {
    type Output = Motion;
    #[inline]
    fn add(self, o: Motion) -> Motion {
        Motion::new(self.w + o.w, self.v + o.v)
    }
}

impl Add for Force {
    type Output = Force;
    #[inline]
    fn add(self, o: Force) -> Force {
        Force::new(self.n + o.n, self.f + o.f)
    }
}

impl Sub for Force {
    type Output = Force;
    #[inline]
    fn sub(self, o: Force) -> Force {
        Force::new(self.n - o.n, self.f - o.f)
    }
}

impl AddAssign for Force {
    #[inline]
    fn add_assign(&mut self, o: Force) {
        self.n += o.n;
        self.f += o.f;
    }
}

impl Neg for Force {
    type Output = Force;
    #[inline]
    fn neg(self) -> Force {
        Force::new(-self.n, -self.f)
    }
}

/// The pose `(R, p)` of a child frame in a parent frame (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    /// The child's axes in parent coordinates (a rotation matrix).
    pub r: Mat3,
    /// The child's origin in parent coordinates.
    pub p: Vec3,
}

impl Pose {
    /// The identity.
    pub const IDENTITY: Pose = Pose {
        r: Matrix3::new(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0),
        p: Vec3::new(0.0, 0.0, 0.0),
    };

    /// `(r, p)`.
    #[inline]
    pub fn new(r: Mat3, p: Vec3) -> Self {
        Pose { r, p }
    }

    /// A pure translation by `p`.
    #[inline]
    pub fn translation(p: Vec3) -> Self {
        Pose::new(Mat3::identity(), p)
    }

    /// A rotation by `angle` about the unit axis `axis` (Rodrigues' formula).
    pub fn rotation(axis: &Vec3, angle: f64) -> Self {
        Pose::new(axis_angle(axis, angle), Vec3::zeros())
    }

    /// OpenSim's frame orientation: a body-fixed x-y-z rotation sequence by `angles`.
    pub fn from_xyz(translation: Vec3, angles: Vec3) -> Self {
        let r = axis_angle(&Vec3::x(), angles.x)
            * axis_angle(&Vec3::y(), angles.y)
            * axis_angle(&Vec3::z(), angles.z);
        Pose::new(r, translation)
    }

    /// `self ∘ child`: the pose of `child`'s frame (given in `self`'s child frame) in
    /// `self`'s parent frame.
    #[inline]
    pub fn compose(&self, child: &Pose) -> Pose {
        Pose::new(mat_mul(&self.r, &child.r), mul(&self.r, &child.p) + self.p)
    }

    /// The inverse pose (parent in child).
    #[inline]
    pub fn inverse(&self) -> Pose {
        let rt = self.r.transpose();
        Pose::new(rt, -(rt * self.p))
    }

    /// A point given in the child frame, in parent coordinates.
    #[inline]
    pub fn point(&self, x: &Vec3) -> Vec3 {
        mul(&self.r, x) + self.p
    }

    /// A motion in parent coordinates, re-expressed in the child frame.
    #[inline]
    pub fn motion_to_child(&self, m: &Motion) -> Motion {
        Motion::new(
            mul_t(&self.r, &m.w),
            mul_t(&self.r, &(m.v + cross(&m.w, &self.p))),
        )
    }

    /// A motion in child coordinates, re-expressed in the parent frame.
    #[inline]
    pub fn motion_to_parent(&self, m: &Motion) -> Motion {
        let w = mul(&self.r, &m.w);
        Motion::new(w, mul(&self.r, &m.v) + cross(&self.p, &w))
    }

    /// A force in child coordinates, re-expressed in the parent frame.
    #[inline]
    pub fn force_to_parent(&self, f: &Force) -> Force {
        let ff = mul(&self.r, &f.f);
        Force::new(mul(&self.r, &f.n) + cross(&self.p, &ff), ff)
    }

    /// [`Pose::motion_to_child`] for a pose with `p = 0` (a rotation about the origin).
    #[inline]
    pub fn motion_to_child_rotated(&self, m: &Motion) -> Motion {
        Motion::new(mul_t(&self.r, &m.w), mul_t(&self.r, &m.v))
    }

    /// [`Pose::motion_to_child`] for a rotation about `e_k` ([`axis_rotation`], `p = 0`).
    #[inline]
    pub fn motion_to_child_about(&self, k: usize, m: &Motion) -> Motion {
        Motion::new(mul_t_axis(&self.r, k, &m.w), mul_t_axis(&self.r, k, &m.v))
    }

    /// [`Pose::force_to_parent`] for a rotation about `e_k` ([`axis_rotation`], `p = 0`).
    #[inline]
    pub fn force_to_parent_about(&self, k: usize, f: &Force) -> Force {
        Force::new(mul_axis(&self.r, k, &f.n), mul_axis(&self.r, k, &f.f))
    }

    /// [`Pose::motion_to_child`] for a pose with `R = 1` (a translation).
    #[inline]
    pub fn motion_to_child_shifted(&self, m: &Motion) -> Motion {
        Motion::new(m.w, m.v + cross(&m.w, &self.p))
    }

    /// [`Pose::motion_to_child`] for a translation along `e_k` (`R = 1`, `p = p_k e_k`).
    #[inline]
    pub fn motion_to_child_along(&self, k: usize, m: &Motion) -> Motion {
        Motion::new(m.w, add_cross_axis(&m.v, &m.w, k, component(&self.p, k)))
    }

    /// [`Pose::force_to_parent`] for a translation along `e_k` (`R = 1`, `p = p_k e_k`).
    #[inline]
    pub fn force_to_parent_along(&self, k: usize, f: &Force) -> Force {
        Force::new(add_cross_axis(&f.n, &f.f, k, -component(&self.p, k)), f.f)
    }

    /// [`Pose::force_to_parent`] for a pose with `p = 0`.
    #[inline]
    pub fn force_to_parent_rotated(&self, f: &Force) -> Force {
        Force::new(mul(&self.r, &f.n), mul(&self.r, &f.f))
    }

    /// [`Pose::force_to_parent`] for a pose with `R = 1`.
    #[inline]
    pub fn force_to_parent_shifted(&self, f: &Force) -> Force {
        Force::new(f.n + cross(&self.p, &f.f), f.f)
    }

    /// A force in parent coordinates, re-expressed in the child frame.
    #[inline]
    pub fn force_to_child(&self, f: &Force) -> Force {
        Force::new(
            mul_t(&self.r, &(f.n - cross(&self.p, &f.f))),
            mul_t(&self.r, &f.f),
        )
    }
}

/// `a × b`, written out (nalgebra's generic product goes through index arithmetic that
/// the hot loops of docs/model.md §16.4 paid for).
#[inline(always)]
pub fn cross(a: &Vec3, b: &Vec3) -> Vec3 {
    Vec3::new(
        a.y * b.z - a.z * b.y,
        a.z * b.x - a.x * b.z,
        a.x * b.y - a.y * b.x,
    )
}

/// `base + w × (t e_k)`, written with the two components of the product that are not
/// exact zeros: with `(k, i, j)` cyclic, `(w × t e_k)ᵢ = w_j t`, `(w × t e_k)ⱼ = −(wᵢ t)`
/// (the same values as `base + cross(w, t e_k)`, up to the sign of a zero sum).
/// `base + (t e_k) × w` is `add_cross_axis(base, w, k, −t)`.
#[inline(always)]
pub fn add_cross_axis(base: &Vec3, w: &Vec3, k: usize, t: f64) -> Vec3 {
    match k {
        0 => Vec3::new(base.x, base.y + w.z * t, base.z - w.y * t),
        1 => Vec3::new(base.x - w.z * t, base.y, base.z + w.x * t),
        _ => Vec3::new(base.x + w.y * t, base.y - w.x * t, base.z),
    }
}

/// `v_k`, without a bounds check.
#[inline(always)]
pub fn component(v: &Vec3, k: usize) -> f64 {
    match k {
        0 => v.x,
        1 => v.y,
        _ => v.z,
    }
}

/// `v + x e_k`: `x` added to component `k` alone.
#[inline(always)]
pub fn add_along(v: &Vec3, k: usize, x: f64) -> Vec3 {
    match k {
        0 => Vec3::new(v.x + x, v.y, v.z),
        1 => Vec3::new(v.x, v.y + x, v.z),
        _ => Vec3::new(v.x, v.y, v.z + x),
    }
}

/// `R (t e_k) + p`: column `k` of `R` times `t`, plus `p` (the same values as
/// `mul(r, t e_k) + p`, up to the sign of a zero).
#[inline(always)]
pub fn mul_axis_add(r: &Mat3, k: usize, t: f64, p: &Vec3) -> Vec3 {
    let m = &r.data.0;
    let c = match k {
        0 => &m[0],
        1 => &m[1],
        _ => &m[2],
    };
    Vec3::new(c[0] * t + p.x, c[1] * t + p.y, c[2] * t + p.z)
}

/// `R v`, written out (rows of the column-major storage dotted with `v`).
#[inline(always)]
pub fn mul(r: &Mat3, v: &Vec3) -> Vec3 {
    let c = &r.data.0;
    Vec3::new(
        c[0][0] * v.x + c[1][0] * v.y + c[2][0] * v.z,
        c[0][1] * v.x + c[1][1] * v.y + c[2][1] * v.z,
        c[0][2] * v.x + c[1][2] * v.y + c[2][2] * v.z,
    )
}

/// `Rᵀ v`, written out (each column of `R` dotted with `v`).
#[inline(always)]
pub fn mul_t(r: &Mat3, v: &Vec3) -> Vec3 {
    let c = &r.data.0;
    Vec3::new(
        c[0][0] * v.x + c[0][1] * v.y + c[0][2] * v.z,
        c[1][0] * v.x + c[1][1] * v.y + c[1][2] * v.z,
        c[2][0] * v.x + c[2][1] * v.y + c[2][2] * v.z,
    )
}

/// `A B`, written out column by column (`A bⱼ`).
#[inline(always)]
pub fn mat_mul(a: &Mat3, b: &Mat3) -> Mat3 {
    let col = |j: usize| {
        let bj = &b.data.0[j];
        mul(a, &Vec3::new(bj[0], bj[1], bj[2]))
    };
    let (c0, c1, c2) = (col(0), col(1), col(2));
    Mat3::new(c0.x, c1.x, c2.x, c0.y, c1.y, c2.y, c0.z, c1.z, c2.z)
}

/// The rotation about the coordinate axis `e_k` whose angle has sine `s` and cosine `c`,
/// written exactly: `c`, `±s` in the plane of the two other axes, a one on the axis.
#[inline(always)]
pub fn axis_rotation(k: usize, s: f64, c: f64) -> Mat3 {
    match k {
        0 => Mat3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c),
        1 => Mat3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c),
        _ => Mat3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0),
    }
}

/// `R v` for `R` a rotation about `e_k` ([`axis_rotation`]): its four in-plane entries
/// only (the same value as [`mul`], whose other terms are exact zeros and `1 · v_k`).
#[inline(always)]
pub fn mul_axis(r: &Mat3, k: usize, v: &Vec3) -> Vec3 {
    let m = &r.data.0;
    match k {
        0 => Vec3::new(v.x, m[1][1] * v.y + m[2][1] * v.z, m[1][2] * v.y + m[2][2] * v.z),
        1 => Vec3::new(m[0][0] * v.x + m[2][0] * v.z, v.y, m[0][2] * v.x + m[2][2] * v.z),
        _ => Vec3::new(m[0][0] * v.x + m[1][0] * v.y, m[0][1] * v.x + m[1][1] * v.y, v.z),
    }
}

/// `Rᵀ v` for `R` a rotation about `e_k`, as [`mul_axis`].
#[inline(always)]
pub fn mul_t_axis(r: &Mat3, k: usize, v: &Vec3) -> Vec3 {
    let m = &r.data.0;
    match k {
        0 => Vec3::new(v.x, m[1][1] * v.y + m[1][2] * v.z, m[2][1] * v.y + m[2][2] * v.z),
        1 => Vec3::new(m[0][0] * v.x + m[0][2] * v.z, v.y, m[2][0] * v.x + m[2][2] * v.z),
        _ => Vec3::new(m[0][0] * v.x + m[0][1] * v.y, m[1][0] * v.x + m[1][1] * v.y, v.z),
    }
}

/// `A E` for `E` a rotation about `e_k` ([`axis_rotation`]): with `(i, j, k)` cyclic,
/// `(A E)ᵢ = c Aᵢ + s Aⱼ`, `(A E)ⱼ = c Aⱼ − s Aᵢ`, `(A E)ₖ = Aₖ` (columns; the same
/// values as [`mat_mul`], whose other terms are exact zeros).
#[inline(always)]
pub fn mat_mul_axis(a: &Mat3, k: usize, e: &Mat3) -> Mat3 {
    let (ac, ec) = (&a.data.0, &e.data.0);
    let col = |x: usize| Vec3::new(ac[x][0], ac[x][1], ac[x][2]);
    // Columns i, j of A E from E's in-plane entries c = E_ii, s = E_ji.
    let plane = |i: usize, j: usize| {
        let (c, s, ai, aj) = (ec[i][i], ec[i][j], col(i), col(j));
        (ai * c + aj * s, aj * c - ai * s)
    };
    let from_columns =
        |c0: Vec3, c1: Vec3, c2: Vec3| Mat3::new(c0.x, c1.x, c2.x, c0.y, c1.y, c2.y, c0.z, c1.z, c2.z);
    match k {
        0 => {
            let (c1, c2) = plane(1, 2);
            from_columns(col(0), c1, c2)
        }
        1 => {
            let (c2, c0) = plane(2, 0);
            from_columns(c0, col(1), c2)
        }
        _ => {
            let (c0, c1) = plane(0, 1);
            from_columns(c0, c1, col(2))
        }
    }
}

/// The rotation by `angle` about the unit vector `a`: `I + sin θ K + (1 − cos θ) K²`.
#[inline]
pub fn axis_angle(a: &Vec3, angle: f64) -> Mat3 {
    let (s, c) = crate::trig::sin_cos(angle);
    axis_angle_sin_cos(a, s, c)
}

/// [`axis_angle`] given the angle's sine `s` and cosine `c`.
#[inline]
pub fn axis_angle_sin_cos(a: &Vec3, s: f64, c: f64) -> Mat3 {
    let t = 1.0 - c;
    Mat3::new(
        t * a.x * a.x + c,
        t * a.x * a.y - s * a.z,
        t * a.x * a.z + s * a.y,
        t * a.x * a.y + s * a.z,
        t * a.y * a.y + c,
        t * a.y * a.z - s * a.x,
        t * a.x * a.z - s * a.y,
        t * a.y * a.z + s * a.x,
        t * a.z * a.z + c,
    )
}

/// A rigid body's spatial inertia about a frame origin, in that frame's axes: mass `m`,
/// first moment `h = m c` and the rotational inertia `ī` about the origin.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inertia {
    /// Mass (kg).
    pub m: f64,
    /// First moment `m c` (kg·m).
    pub h: Vec3,
    /// Rotational inertia about the origin (kg·m²).
    pub i: Mat3,
}

impl Inertia {
    /// No mass.
    pub const ZERO: Inertia = Inertia {
        m: 0.0,
        h: Vec3::new(0.0, 0.0, 0.0),
        i: Matrix3::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
    };

    /// A body of mass `m` with its COM at `c` and rotational inertia `i_c` about the COM:
    /// `ī = i_c + m (|c|² 1 − c cᵀ)` (the parallel-axis theorem).
    pub fn from_com(m: f64, c: Vec3, i_c: Mat3) -> Self {
        let shift = (Mat3::identity() * c.dot(&c) - c * c.transpose()) * m;
        Inertia {
            m,
            h: c * m,
            i: i_c + shift,
        }
    }

    /// `I v`: the momentum of motion `v`.
    #[inline]
    pub fn apply(&self, v: &Motion) -> Force {
        Force::new(
            mul(&self.i, &v.w) + cross(&self.h, &v.v),
            v.v * self.m - cross(&self.h, &v.w),
        )
    }

    /// The same inertia seen from the parent frame of `pose` (which places this
    /// inertia's frame in the parent): `Xᵀ* I X`.
    pub fn to_parent(&self, pose: &Pose) -> Inertia {
        let r = pose.r;
        let p = pose.p;
        let h = r * self.h;
        let i_rot = r * self.i * r.transpose();
        // Σ m [|Rx + p|² 1 − (Rx + p)(Rx + p)ᵀ] over the body's mass elements x, with
        // h = R h_child: R ī Rᵀ + m(|p|² 1 − p pᵀ) + 2 (p·h) 1 − p hᵀ − h pᵀ.
        let i = i_rot
            + (Mat3::identity() * p.dot(&p) - p * p.transpose()) * self.m
            + Mat3::identity() * (2.0 * p.dot(&h))
            - p * h.transpose()
            - h * p.transpose();
        Inertia {
            m: self.m,
            h: h + p * self.m,
            i,
        }
    }
}

impl Add for Inertia {
    type Output = Inertia;
    #[inline]
    fn add(self, o: Inertia) -> Inertia {
        Inertia {
            m: self.m + o.m,
            h: self.h + o.h,
            i: self.i + o.i,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pose() -> Pose {
        Pose::new(
            axis_angle(&Vec3::new(1.0, 2.0, 3.0).normalize(), 0.7),
            Vec3::new(0.3, -0.2, 0.5),
        )
    }

    #[test]
    fn inertia_moved_to_the_parent_equals_the_parallel_axis_theorem() {
        let c = Vec3::new(0.1, -0.2, 0.05);
        let ic = Mat3::new(0.3, 0.01, 0.02, 0.01, 0.2, 0.03, 0.02, 0.03, 0.1);
        let body = Inertia::from_com(2.5, c, ic);
        let x = pose();
        let moved = body.to_parent(&x);
        let direct = Inertia::from_com(2.5, x.point(&c), x.r * ic * x.r.transpose());
        assert!((moved.i - direct.i).abs().max() < 1e-14);
        assert!((moved.h - direct.h).abs().max() < 1e-15);
    }

    #[test]
    fn power_is_the_same_in_both_frames() {
        let x = pose();
        let m = Motion::new(Vec3::new(0.3, -1.0, 2.0), Vec3::new(1.0, 0.5, -0.2));
        let f = Force::new(Vec3::new(-2.0, 0.4, 1.0), Vec3::new(3.0, -1.0, 0.7));
        let p_child = x.motion_to_child(&m).dot(&x.force_to_child(&f));
        assert!((p_child - m.dot(&f)).abs() < 1e-13);
        let back = x.motion_to_parent(&x.motion_to_child(&m));
        assert!((back.v - m.v).abs().max() < 1e-14 && (back.w - m.w).abs().max() < 1e-14);
        let fb = x.force_to_parent(&x.force_to_child(&f));
        assert!((fb.n - f.n).abs().max() < 1e-14);
    }
}
