//! Eight `f64`s computed together: the lane type of the batched cost
//! ([`cost_batch`](crate::cost_batch)).
//!
//! Every operation is an element-wise loop over [`LANES`] values that the compiler turns
//! into vector instructions (AVX-512, AVX2 or SSE2, chosen at run time by the caller).
//! Each lane performs exactly the IEEE operations the scalar code performs, in the same
//! order (no fused multiply-add: Rust never contracts `a * b + c`), so a lane's result
//! is bit-identical to the scalar one.

use std::ops::{Add, Div, Mul, Neg, Sub};

use crate::spatial::Vec2;

/// Number of designs evaluated together.
pub const LANES: usize = 8;

/// `LANES` values, one per design.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C, align(64))]
pub struct F8(pub [f64; LANES]);

impl F8 {
    #[inline(always)]
    pub fn splat(v: f64) -> F8 {
        F8([v; LANES])
    }

    #[inline(always)]
    pub fn from_fn(f: impl FnMut(usize) -> f64) -> F8 {
        F8(std::array::from_fn(f))
    }

    #[inline(always)]
    fn map(self, f: impl Fn(f64) -> f64) -> F8 {
        let mut out = self.0;
        for v in out.iter_mut() {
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
    pub fn sqrt(self) -> F8 {
        self.map(f64::sqrt)
    }

    /// `max(self, 0.0)` as `f64::max` computes it.
    #[inline(always)]
    pub fn max(self, o: F8) -> F8 {
        self.zip(o, f64::max)
    }

    #[inline(always)]
    pub fn abs(self) -> F8 {
        self.map(f64::abs)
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
        impl $trait<f64> for F8 {
            type Output = F8;
            #[inline(always)]
            fn $method(self, o: f64) -> F8 {
                self.map(|a| a $op o)
            }
        }
        impl $trait<F8> for f64 {
            type Output = F8;
            #[inline(always)]
            fn $method(self, o: F8) -> F8 {
                o.map(|b| self $op b)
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

/// A 2-vector per lane.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct V8 {
    pub x: F8,
    pub y: F8,
}

impl V8 {
    #[inline(always)]
    pub fn splat(v: Vec2) -> V8 {
        V8 {
            x: F8::splat(v.x),
            y: F8::splat(v.y),
        }
    }

    /// `ẑ × self` = `(−y, x)`, as [`Vec2::perp`].
    #[inline(always)]
    pub fn perp(self) -> V8 {
        V8 {
            x: -self.y,
            y: self.x,
        }
    }

    /// `x₁ y₂ − y₁ x₂`, as [`Vec2::cross`].
    #[inline(always)]
    pub fn cross(self, o: V8) -> F8 {
        self.x * o.y - self.y * o.x
    }

    /// `x₁ x₂ + y₁ y₂`, as [`Vec2::dot`].
    #[inline(always)]
    pub fn dot(self, o: V8) -> F8 {
        self.x * o.x + self.y * o.y
    }

    #[inline(always)]
    pub fn scale(self, s: F8) -> V8 {
        V8 {
            x: self.x * s,
            y: self.y * s,
        }
    }
}

impl Add for V8 {
    type Output = V8;
    #[inline(always)]
    fn add(self, o: V8) -> V8 {
        V8 {
            x: self.x + o.x,
            y: self.y + o.y,
        }
    }
}

impl Sub for V8 {
    type Output = V8;
    #[inline(always)]
    fn sub(self, o: V8) -> V8 {
        V8 {
            x: self.x - o.x,
            y: self.y - o.y,
        }
    }
}

impl Neg for V8 {
    type Output = V8;
    #[inline(always)]
    fn neg(self) -> V8 {
        V8 {
            x: -self.x,
            y: -self.y,
        }
    }
}
