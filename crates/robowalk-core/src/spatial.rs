//! Planar spatial algebra (docs/model.md §0, §3.1), after Featherstone's `plnr`/`crm`/`crf`.
//!
//! In the sagittal plane a spatial *motion* vector is `(ω, vx, vy)`: the angular
//! velocity about +z and the velocity of the body point at the frame origin; a
//! spatial *force* is `(n, fx, fy)`: the moment about the frame origin and the force.
//! Both are expressed in some frame's coordinates. The planar cross product of two
//! 2-vectors is the scalar `a × b = a.x b.y − a.y b.x`.

use std::ops::{Add, AddAssign, Mul, Neg, Sub, SubAssign};

/// A 2-vector in the sagittal plane (m, N, m/s, ... depending on use).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Vec2 {
    /// The x component.
    pub x: f64,
    /// The y component.
    pub y: f64,
}

impl Vec2 {
    /// The zero vector.
    pub const ZERO: Vec2 = Vec2 { x: 0.0, y: 0.0 };

    /// `(x, y)`.
    #[inline]
    pub const fn new(x: f64, y: f64) -> Self {
        Vec2 { x, y }
    }

    /// Planar cross product `self × other` (the z component).
    #[inline]
    pub fn cross(self, other: Vec2) -> f64 {
        self.x * other.y - self.y * other.x
    }

    /// `x₁ x₂ + y₁ y₂`.
    #[inline]
    pub fn dot(self, other: Vec2) -> f64 {
        self.x * other.x + self.y * other.y
    }

    /// `ẑ × self`: the vector turned 90° counter-clockwise, `(−y, x)`.
    #[inline]
    pub fn perp(self) -> Vec2 {
        Vec2::new(-self.y, self.x)
    }

    /// `|v|²`.
    #[inline]
    pub fn norm_squared(self) -> f64 {
        self.dot(self)
    }

    /// `|v|`.
    #[inline]
    pub fn norm(self) -> f64 {
        self.norm_squared().sqrt()
    }

    /// Whether both components are finite.
    #[inline]
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite()
    }
}

impl Add for Vec2 {
    type Output = Vec2;
    #[inline]
    fn add(self, o: Vec2) -> Vec2 {
        Vec2::new(self.x + o.x, self.y + o.y)
    }
}

impl AddAssign for Vec2 {
    #[inline]
    fn add_assign(&mut self, o: Vec2) {
        self.x += o.x;
        self.y += o.y;
    }
}

impl Sub for Vec2 {
    type Output = Vec2;
    #[inline]
    fn sub(self, o: Vec2) -> Vec2 {
        Vec2::new(self.x - o.x, self.y - o.y)
    }
}

impl SubAssign for Vec2 {
    #[inline]
    fn sub_assign(&mut self, o: Vec2) {
        self.x -= o.x;
        self.y -= o.y;
    }
}

impl Neg for Vec2 {
    type Output = Vec2;
    #[inline]
    fn neg(self) -> Vec2 {
        Vec2::new(-self.x, -self.y)
    }
}

impl Mul<f64> for Vec2 {
    type Output = Vec2;
    #[inline]
    fn mul(self, s: f64) -> Vec2 {
        Vec2::new(self.x * s, self.y * s)
    }
}

impl Mul<Vec2> for f64 {
    type Output = Vec2;
    #[inline]
    fn mul(self, v: Vec2) -> Vec2 {
        v * self
    }
}

/// `u(θ) = (sin θ, −cos θ)`: the unit vector at angle θ from the downward vertical.
#[inline]
pub fn u(theta: f64) -> Vec2 {
    let (s, c) = theta.sin_cos();
    Vec2::new(s, -c)
}

/// Planar spatial motion vector `(ω, vx, vy)` (rad/s, m/s; or rad/s², m/s²).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Motion {
    /// Angular part ω.
    pub w: f64,
    /// Linear part (the velocity of the point at the frame origin).
    pub v: Vec2,
}

/// Planar spatial force vector `(n, fx, fy)` (N·m about the frame origin, N).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Force {
    /// Moment about the frame origin.
    pub n: f64,
    /// Force.
    pub f: Vec2,
}

impl Motion {
    /// The zero motion.
    pub const ZERO: Motion = Motion {
        w: 0.0,
        v: Vec2::ZERO,
    };

    /// `(ω, vx, vy)`.
    #[inline]
    pub const fn new(w: f64, vx: f64, vy: f64) -> Self {
        Motion {
            w,
            v: Vec2::new(vx, vy),
        }
    }

    /// `self ×ₘ m` (Featherstone's `crm(self) * m`): `(0, vy·m.ω − ω·m.vy, −vx·m.ω + ω·m.vx)`.
    #[inline]
    pub fn cross_motion(self, m: Motion) -> Motion {
        Motion::new(
            0.0,
            self.v.y * m.w - self.w * m.v.y,
            -self.v.x * m.w + self.w * m.v.x,
        )
    }

    /// `self ×* f` (Featherstone's `crf(self) * f`): `(vx·fy − vy·fx, −ω·fy, ω·fx)`.
    #[inline]
    pub fn cross_force(self, f: Force) -> Force {
        Force {
            n: self.v.cross(f.f),
            f: Vec2::new(-self.w * f.f.y, self.w * f.f.x),
        }
    }

    /// Power `m · f` of a force on a motion (W).
    #[inline]
    pub fn dot(self, f: Force) -> f64 {
        self.w * f.n + self.v.dot(f.f)
    }

    /// `s m`.
    #[inline]
    pub fn scaled(self, s: f64) -> Motion {
        Motion {
            w: self.w * s,
            v: self.v * s,
        }
    }
}

impl Add for Motion {
    type Output = Motion;
    #[inline]
    fn add(self, o: Motion) -> Motion {
        Motion {
            w: self.w + o.w,
            v: self.v + o.v,
        }
    }
}

impl Force {
    /// The zero force.
    pub const ZERO: Force = Force {
        n: 0.0,
        f: Vec2::ZERO,
    };

    /// `(n, fx, fy)`.
    #[inline]
    pub const fn new(n: f64, fx: f64, fy: f64) -> Self {
        Force {
            n,
            f: Vec2::new(fx, fy),
        }
    }

    /// The spatial force of a point force `f` acting at `p` plus a free moment `mz`,
    /// about the origin of the coordinates `p` is given in: `(mz + p × f, f)`.
    #[inline]
    pub fn at_point(p: Vec2, f: Vec2, mz: f64) -> Force {
        Force {
            n: mz + p.cross(f),
            f,
        }
    }

    /// Whether every component is finite.
    #[inline]
    pub fn is_finite(self) -> bool {
        self.n.is_finite() && self.f.is_finite()
    }
}

impl Add for Force {
    type Output = Force;
    #[inline]
    fn add(self, o: Force) -> Force {
        Force {
            n: self.n + o.n,
            f: self.f + o.f,
        }
    }
}

impl AddAssign for Force {
    #[inline]
    fn add_assign(&mut self, o: Force) {
        self.n += o.n;
        self.f += o.f;
    }
}

impl Sub for Force {
    type Output = Force;
    #[inline]
    fn sub(self, o: Force) -> Force {
        Force {
            n: self.n - o.n,
            f: self.f - o.f,
        }
    }
}

impl SubAssign for Force {
    #[inline]
    fn sub_assign(&mut self, o: Force) {
        self.n -= o.n;
        self.f -= o.f;
    }
}

impl Neg for Force {
    type Output = Force;
    #[inline]
    fn neg(self) -> Force {
        Force {
            n: -self.n,
            f: -self.f,
        }
    }
}

/// The pose of a child frame B in a parent frame A: B is turned by `angle` and its
/// origin is at `pos` (A coordinates).
///
/// As a spatial transform it is Featherstone's `plnr(angle, pos)`, `X = ᴮX_A`, mapping
/// motion vectors from A to B coordinates: `X = [1 0 0; s·px − c·py  c  s; c·px + s·py  −s  c]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transform {
    /// `cos angle`.
    pub cos: f64,
    /// `sin angle`.
    pub sin: f64,
    /// B's origin in A coordinates.
    pub pos: Vec2,
}

impl Default for Transform {
    fn default() -> Self {
        Transform::IDENTITY
    }
}

impl Transform {
    /// No rotation, no translation.
    pub const IDENTITY: Transform = Transform {
        cos: 1.0,
        sin: 0.0,
        pos: Vec2::ZERO,
    };

    /// Turned by `angle`, origin at `pos`.
    #[inline]
    pub fn new(angle: f64, pos: Vec2) -> Self {
        let (sin, cos) = crate::trig::sin_cos(angle);
        Transform { cos, sin, pos }
    }

    /// A pure rotation.
    #[inline]
    pub fn rotation(angle: f64) -> Self {
        Transform::new(angle, Vec2::ZERO)
    }

    /// A pure translation.
    #[inline]
    pub fn translation(pos: Vec2) -> Self {
        Transform {
            pos,
            ..Transform::IDENTITY
        }
    }

    /// The rotation angle (rad) in (−π, π].
    #[inline]
    pub fn angle(&self) -> f64 {
        self.sin.atan2(self.cos)
    }

    /// A vector given in B coordinates, in A coordinates: `R v`.
    #[inline]
    pub fn rotate(&self, v: Vec2) -> Vec2 {
        Vec2::new(self.cos * v.x - self.sin * v.y, self.sin * v.x + self.cos * v.y)
    }

    /// A vector given in A coordinates, in B coordinates: `Rᵀ v`.
    #[inline]
    pub fn unrotate(&self, v: Vec2) -> Vec2 {
        Vec2::new(self.cos * v.x + self.sin * v.y, -self.sin * v.x + self.cos * v.y)
    }

    /// A point given in B coordinates, in A coordinates: `pos + R p`.
    #[inline]
    pub fn point_to_parent(&self, p: Vec2) -> Vec2 {
        self.pos + self.rotate(p)
    }

    /// A point given in A coordinates, in B coordinates: `Rᵀ (p − pos)`.
    #[inline]
    pub fn point_to_child(&self, p: Vec2) -> Vec2 {
        self.unrotate(p - self.pos)
    }

    /// `X m`: a motion vector from A to B coordinates (velocity moved to B's origin, rotated).
    #[inline]
    pub fn motion_to_child(&self, m: Motion) -> Motion {
        let v = m.v + self.pos.perp() * m.w;
        Motion {
            w: m.w,
            v: self.unrotate(v),
        }
    }

    /// `X⁻¹ m`: a motion vector from B to A coordinates.
    #[inline]
    pub fn motion_to_parent(&self, m: Motion) -> Motion {
        let v = self.rotate(m.v);
        Motion {
            w: m.w,
            v: v - self.pos.perp() * m.w,
        }
    }

    /// `X* f = X⁻ᵀ f`: a force from A to B coordinates (moment taken about B's origin).
    #[inline]
    pub fn force_to_child(&self, f: Force) -> Force {
        Force {
            n: f.n - self.pos.cross(f.f),
            f: self.unrotate(f.f),
        }
    }

    /// `Xᵀ f`: a force from B to A coordinates (moment taken about A's origin).
    #[inline]
    pub fn force_to_parent(&self, f: Force) -> Force {
        let fa = self.rotate(f.f);
        Force {
            n: f.n + self.pos.cross(fa),
            f: fa,
        }
    }

    /// The pose of a grandchild C in A, given `child` = pose of C in B.
    #[inline]
    pub fn then(&self, child: &Transform) -> Transform {
        Transform {
            cos: self.cos * child.cos - self.sin * child.sin,
            sin: self.sin * child.cos + self.cos * child.sin,
            pos: self.point_to_parent(child.pos),
        }
    }

    /// The pose of A in B.
    #[inline]
    pub fn inverse(&self) -> Transform {
        Transform {
            cos: self.cos,
            sin: -self.sin,
            pos: -self.unrotate(self.pos),
        }
    }
}

/// Planar spatial inertia of a rigid body about a frame origin, in that frame:
/// mass `m`, first moment `h = m c` (c the COM), and `io = I_c + m |c|²` about the origin.
///
/// As a matrix (Featherstone's planar `mcI`): `[io  −hy  hx; −hy  m  0; hx  0  m]`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Inertia {
    /// Mass.
    pub m: f64,
    /// First moment `m c`.
    pub h: Vec2,
    /// Moment of inertia about the origin.
    pub io: f64,
}

impl Inertia {
    /// No inertia.
    pub const ZERO: Inertia = Inertia {
        m: 0.0,
        h: Vec2::ZERO,
        io: 0.0,
    };

    /// From mass (kg), COM (m) and the moment of inertia about the COM (kg·m²).
    pub fn from_mass_com(m: f64, com: Vec2, izz_com: f64) -> Self {
        Inertia {
            m,
            h: com * m,
            io: izz_com + m * com.norm_squared(),
        }
    }

    /// The COM (m); the origin for a massless body.
    pub fn com(&self) -> Vec2 {
        if self.m > 0.0 {
            self.h * (1.0 / self.m)
        } else {
            Vec2::ZERO
        }
    }

    /// The moment of inertia about the COM (kg·m²).
    pub fn izz_com(&self) -> f64 {
        if self.m > 0.0 {
            self.io - self.h.norm_squared() / self.m
        } else {
            self.io
        }
    }

    /// `I v`: the momentum of motion `v`.
    #[inline]
    pub fn mul_motion(&self, v: Motion) -> Force {
        Force {
            n: self.io * v.w + self.h.cross(v.v),
            f: Vec2::new(self.m * v.v.x - self.h.y * v.w, self.m * v.v.y + self.h.x * v.w),
        }
    }

    /// The same inertia expressed in the parent frame A of `x` (x = pose of this frame in A):
    /// `Xᵀ I X`. `h' = m p + R h`, `io' = io + 2 p·(R h) + m |p|²`.
    #[inline]
    pub fn to_parent(&self, x: &Transform) -> Inertia {
        let rh = x.rotate(self.h);
        Inertia {
            m: self.m,
            h: x.pos * self.m + rh,
            io: self.io + 2.0 * x.pos.dot(rh) + self.m * x.pos.norm_squared(),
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
            io: self.io + o.io,
        }
    }
}

impl AddAssign for Inertia {
    #[inline]
    fn add_assign(&mut self, o: Inertia) {
        *self = *self + o;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 1e-12
    }

    fn matrix(x: &Transform) -> [[f64; 3]; 3] {
        // Featherstone's plnr(θ, r) written out.
        let (c, s, px, py) = (x.cos, x.sin, x.pos.x, x.pos.y);
        [[1.0, 0.0, 0.0], [s * px - c * py, c, s], [c * px + s * py, -s, c]]
    }

    #[test]
    fn motion_transform_matches_featherstone_plnr() {
        let x = Transform::new(0.7, Vec2::new(0.3, -1.2));
        let m = Motion::new(1.5, -0.4, 2.0);
        let xm = matrix(&x);
        let expect = [
            xm[0][0] * m.w + xm[0][1] * m.v.x + xm[0][2] * m.v.y,
            xm[1][0] * m.w + xm[1][1] * m.v.x + xm[1][2] * m.v.y,
            xm[2][0] * m.w + xm[2][1] * m.v.x + xm[2][2] * m.v.y,
        ];
        let got = x.motion_to_child(m);
        assert!(close(got.w, expect[0]) && close(got.v.x, expect[1]) && close(got.v.y, expect[2]));
        let back = x.motion_to_parent(got);
        assert!(close(back.w, m.w) && close(back.v.x, m.v.x) && close(back.v.y, m.v.y));
    }

    #[test]
    fn force_transforms_preserve_power() {
        let x = Transform::new(-2.1, Vec2::new(0.5, 0.25));
        let m = Motion::new(0.3, 1.0, -2.0);
        let f = Force::new(4.0, -1.0, 7.0);
        // (X m) · (X* f) = m · f
        assert!(close(x.motion_to_child(m).dot(x.force_to_child(f)), m.dot(f)));
        // (X⁻¹ m) · (Xᵀ f) = m · f
        assert!(close(x.motion_to_parent(m).dot(x.force_to_parent(f)), m.dot(f)));
        let g = x.force_to_parent(x.force_to_child(f));
        assert!(close(g.n, f.n) && close(g.f.x, f.f.x) && close(g.f.y, f.f.y));
    }

    #[test]
    fn composition_and_inverse_are_consistent() {
        let a = Transform::new(0.4, Vec2::new(1.0, 2.0));
        let b = Transform::new(-1.1, Vec2::new(-0.3, 0.8));
        let p = Vec2::new(0.2, -0.7);
        let ab = a.then(&b);
        let q = ab.point_to_parent(p);
        let q2 = a.point_to_parent(b.point_to_parent(p));
        assert!(close(q.x, q2.x) && close(q.y, q2.y));
        let id = ab.then(&ab.inverse());
        assert!(close(id.cos, 1.0) && close(id.sin, 0.0) && close(id.pos.norm(), 0.0));
    }

    #[test]
    fn cross_products_are_dual() {
        // (v ×* f) · m = −f · (v ×ₘ m)
        let v = Motion::new(0.9, -0.2, 1.3);
        let m = Motion::new(-0.5, 2.0, 0.1);
        let f = Force::new(1.0, 3.0, -4.0);
        assert!(close(m.dot(v.cross_force(f)), -v.cross_motion(m).dot(f)));
    }

    #[test]
    fn inertia_to_parent_equals_x_transpose_i_x() {
        let inertia = Inertia::from_mass_com(3.0, Vec2::new(0.1, -0.2), 0.05);
        let x = Transform::new(0.8, Vec2::new(-0.4, 0.6));
        let v = Motion::new(1.2, 0.3, -0.9); // in parent coordinates
        let direct = x.force_to_parent(inertia.mul_motion(x.motion_to_child(v)));
        let moved = inertia.to_parent(&x).mul_motion(v);
        assert!(close(direct.n, moved.n) && close(direct.f.x, moved.f.x));
        assert!(close(direct.f.y, moved.f.y));
        assert!(close(inertia.to_parent(&x).izz_com(), 0.05));
    }
}
