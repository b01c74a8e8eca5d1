//! The lane types of the robot's leg kernel: [`Real`], implemented by `f64` (one
//! design: the scalar reference) and by [`F8`] (eight designs computed together, the
//! batched cost [`cost_batch`](crate::cost_batch)), and the 2-vector [`V2`] over them.
//! The leg kinematics and forces (`robot::kinematics`, `robot::dynamics`) are written
//! once over `T: Real`, as parry/rapier write theirs over `SimdReal`.
//!
//! Every [`F8`] operation is an element-wise loop over [`LANES`] values that the
//! compiler turns into vector instructions (AVX-512, AVX2 or SSE2, chosen at run time
//! by the caller). Each lane performs exactly the IEEE operations the scalar code
//! performs, in the same order (no fused multiply-add: Rust never contracts
//! `a * b + c`), so a lane's result is bit-identical to the `f64` instance's.
//!
//! Comparisons give an [`M8`] of all-ones / all-zeros 64-bit lanes (what `vcmppd`
//! writes), not `[bool; 8]`: a mask of bytes has to be packed from and unpacked to the
//! vector registers lane by lane, which the compiler does with scalar code.

use std::ops::{Add, BitAnd, BitOr, Div, Mul, Neg, Not, Sub};

use crate::spatial::Vec2;

/// One comparison result per lane: `bool` for `f64`, [`M8`] for [`F8`].
pub trait LaneMask: Copy + BitAnd<Output = Self> + BitOr<Output = Self> + Not<Output = Self> {
    /// Whether any lane is set.
    fn any(self) -> bool;
    /// Whether lane `i` is set.
    fn lane(self, i: usize) -> bool;
}

impl LaneMask for bool {
    #[inline(always)]
    fn any(self) -> bool {
        self
    }

    #[inline(always)]
    fn lane(self, _: usize) -> bool {
        self
    }
}

/// A lane type: one `f64` per design, with IEEE arithmetic lane by lane.
pub trait Real:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Div<Output = Self> + Neg<Output = Self>
{
    /// One comparison result per lane.
    type Mask: LaneMask;

    /// The same value in every lane.
    fn splat(v: f64) -> Self;
    /// `√x` per lane.
    fn sqrt(self) -> Self;
    /// `|x|` per lane.
    fn abs(self) -> Self;
    /// `f64::max` per lane.
    fn max(self, o: Self) -> Self;
    /// `self > o` per lane.
    fn gt(self, o: Self) -> Self::Mask;
    /// `self < o` per lane.
    fn lt(self, o: Self) -> Self::Mask;
    /// `a` where `mask`, else `b`, per lane.
    fn select(mask: Self::Mask, a: Self, b: Self) -> Self;
    /// `x` is neither infinite nor NaN, per lane (`|x| < ∞`).
    #[inline(always)]
    fn finite(self) -> Self::Mask {
        self.abs().lt(Self::splat(f64::INFINITY))
    }
}

impl Real for f64 {
    type Mask = bool;

    #[inline(always)]
    fn splat(v: f64) -> f64 {
        v
    }

    #[inline(always)]
    fn sqrt(self) -> f64 {
        f64::sqrt(self)
    }

    #[inline(always)]
    fn abs(self) -> f64 {
        f64::abs(self)
    }

    #[inline(always)]
    fn max(self, o: f64) -> f64 {
        f64::max(self, o)
    }

    #[inline(always)]
    fn gt(self, o: f64) -> bool {
        self > o
    }

    #[inline(always)]
    fn lt(self, o: f64) -> bool {
        self < o
    }

    #[inline(always)]
    fn select(mask: bool, a: f64, b: f64) -> f64 {
        if mask {
            a
        } else {
            b
        }
    }
}

/// Number of designs evaluated together.
pub const LANES: usize = 8;

/// `LANES` values, one per design.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C, align(64))]
pub struct F8(pub [f64; LANES]);

impl F8 {
    /// The same value in every lane.
    #[inline(always)]
    pub fn splat(v: f64) -> F8 {
        F8([v; LANES])
    }

    /// Lane `i` is `f(i)`.
    #[inline(always)]
    pub fn from_fn(f: impl FnMut(usize) -> f64) -> F8 {
        F8(std::array::from_fn(f))
    }

    #[inline(always)]
    fn map(self, f: impl Fn(f64) -> f64) -> F8 {
        let mut out = self.0;
        for v in &mut out {
            *v = f(*v);
        }
        F8(out)
    }

    #[inline(always)]
    fn zip(self, o: F8, f: impl Fn(f64, f64) -> f64) -> F8 {
        let mut out = self.0;
        for (v, w) in out.iter_mut().zip(o.0) {
            *v = f(*v, w);
        }
        F8(out)
    }

    #[inline(always)]
    fn compare(self, o: F8, f: impl Fn(f64, f64) -> bool) -> M8 {
        M8::from_fn(|i| f(self.0[i], o.0[i]))
    }
}

/// One comparison result per lane of [`F8`]: all ones (set) or all zeros.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(C, align(64))]
pub struct M8(pub [u64; LANES]);

impl M8 {
    /// Lane `i` is set when `f(i)`.
    #[inline(always)]
    pub fn from_fn(mut f: impl FnMut(usize) -> bool) -> M8 {
        M8(std::array::from_fn(|i| if f(i) { u64::MAX } else { 0 }))
    }

    /// Every lane set to `v`.
    #[inline(always)]
    pub fn splat(v: bool) -> M8 {
        M8::from_fn(|_| v)
    }

    #[inline(always)]
    fn zip(self, o: M8, f: impl Fn(u64, u64) -> u64) -> M8 {
        M8(std::array::from_fn(|i| f(self.0[i], o.0[i])))
    }
}

impl BitAnd for M8 {
    type Output = M8;
    #[inline(always)]
    fn bitand(self, o: M8) -> M8 {
        self.zip(o, |a, b| a & b)
    }
}

impl BitOr for M8 {
    type Output = M8;
    #[inline(always)]
    fn bitor(self, o: M8) -> M8 {
        self.zip(o, |a, b| a | b)
    }
}

impl Not for M8 {
    type Output = M8;
    #[inline(always)]
    fn not(self) -> M8 {
        M8(self.0.map(|a| !a))
    }
}

impl LaneMask for M8 {
    #[inline(always)]
    fn any(self) -> bool {
        self.0.iter().fold(0, |a, &b| a | b) != 0
    }

    #[inline(always)]
    fn lane(self, i: usize) -> bool {
        self.0[i] != 0
    }
}

impl Real for F8 {
    type Mask = M8;

    #[inline(always)]
    fn splat(v: f64) -> F8 {
        F8::splat(v)
    }

    #[inline(always)]
    fn sqrt(self) -> F8 {
        self.map(f64::sqrt)
    }

    #[inline(always)]
    fn abs(self) -> F8 {
        self.map(f64::abs)
    }

    #[inline(always)]
    fn max(self, o: F8) -> F8 {
        self.zip(o, f64::max)
    }

    #[inline(always)]
    fn gt(self, o: F8) -> M8 {
        self.compare(o, |a, b| a > b)
    }

    #[inline(always)]
    fn lt(self, o: F8) -> M8 {
        self.compare(o, |a, b| a < b)
    }

    /// A bitwise blend (`vblendvpd` or and/andn/or), exact for every value.
    #[inline(always)]
    fn select(mask: M8, a: F8, b: F8) -> F8 {
        F8(std::array::from_fn(|i| {
            let m = mask.0[i];
            f64::from_bits((a.0[i].to_bits() & m) | (b.0[i].to_bits() & !m))
        }))
    }
}

macro_rules! lane_op {
    ($trait:ident, $method:ident, $op:tt) => {
        impl $trait for F8 {
            type Output = F8;
            #[inline(always)]
            fn $method(self, o: F8) -> F8 {
                self.zip(o, |a, b| a $op b)
            }
        }
    };
}

lane_op!(Add, add, +);
lane_op!(Sub, sub, -);
lane_op!(Mul, mul, *);
lane_op!(Div, div, /);

impl Neg for F8 {
    type Output = F8;
    #[inline(always)]
    fn neg(self) -> F8 {
        self.map(|a| -a)
    }
}

/// A 2-vector per lane (for `f64`, the same operations as [`Vec2`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct V2<T> {
    /// x per lane.
    pub x: T,
    /// y per lane.
    pub y: T,
}

/// A 2-vector per lane of [`F8`].
pub type V8 = V2<F8>;

impl<T: Real> V2<T> {
    /// The same vector in every lane.
    #[inline(always)]
    pub fn splat(v: Vec2) -> V2<T> {
        V2 {
            x: T::splat(v.x),
            y: T::splat(v.y),
        }
    }

    /// `ẑ × self` = `(−y, x)`, as [`Vec2::perp`].
    #[inline(always)]
    pub fn perp(self) -> V2<T> {
        V2 {
            x: -self.y,
            y: self.x,
        }
    }

    /// `x₁ y₂ − y₁ x₂`, as [`Vec2::cross`].
    #[inline(always)]
    pub fn cross(self, o: V2<T>) -> T {
        self.x * o.y - self.y * o.x
    }

    /// `x₁ x₂ + y₁ y₂`, as [`Vec2::dot`].
    #[inline(always)]
    pub fn dot(self, o: V2<T>) -> T {
        self.x * o.x + self.y * o.y
    }

    /// `self s`, as `Vec2 * f64`.
    #[inline(always)]
    pub fn scale(self, s: T) -> V2<T> {
        V2 {
            x: self.x * s,
            y: self.y * s,
        }
    }
}

impl V2<f64> {
    /// As a [`Vec2`].
    #[inline(always)]
    pub fn vec2(self) -> Vec2 {
        Vec2::new(self.x, self.y)
    }
}

impl From<Vec2> for V2<f64> {
    #[inline(always)]
    fn from(v: Vec2) -> V2<f64> {
        V2 { x: v.x, y: v.y }
    }
}

impl<T: Real> Add for V2<T> {
    type Output = V2<T>;
    #[inline(always)]
    fn add(self, o: V2<T>) -> V2<T> {
        V2 {
            x: self.x + o.x,
            y: self.y + o.y,
        }
    }
}

impl<T: Real> Sub for V2<T> {
    type Output = V2<T>;
    #[inline(always)]
    fn sub(self, o: V2<T>) -> V2<T> {
        V2 {
            x: self.x - o.x,
            y: self.y - o.y,
        }
    }
}

impl<T: Real> Neg for V2<T> {
    type Output = V2<T>;
    #[inline(always)]
    fn neg(self) -> V2<T> {
        V2 {
            x: -self.x,
            y: -self.y,
        }
    }
}
