//! The number type of the brick kernel: `f64` for one element, `Lanes` for four elements at once
//! (`fe::element_lanes`). The geometric and constitutive helpers of `hex8`, `element` and
//! `material` are written once over `Real`, so the four-lane kernel performs, lane by lane, the
//! operations of the one-element kernel in the same order: its results are the same to the bit
//! (`element_lanes::tests`). Every `Lanes` operation is a lane-wise loop that the compiler turns
//! into packed instructions where the target has them (AVX2: one instruction for four lanes);
//! nothing is fused or reordered, so each lane rounds as `f64` does.

use std::ops::{Add, Div, Mul, Neg, Sub};

pub trait Real: Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Div<Output = Self> + Neg<Output = Self> {
    fn splat(a: f64) -> Self;
    fn sqrt(self) -> Self;
    /// `f64::min` lane by lane (the other operand where one is NaN).
    fn min(self, other: Self) -> Self;
    fn max(self, other: Self) -> Self;
    fn abs(self) -> Self;
    /// `then` where lhs < rhs, else `otherwise` (both evaluated: no branch on a lane).
    fn select_lt(lhs: Self, rhs: Self, then: Self, otherwise: Self) -> Self;
}

impl Real for f64 {
    #[inline(always)]
    fn splat(a: f64) -> Self {
        a
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    #[inline(always)]
    fn min(self, other: Self) -> Self {
        f64::min(self, other)
    }
    #[inline(always)]
    fn max(self, other: Self) -> Self {
        f64::max(self, other)
    }
    #[inline(always)]
    fn abs(self) -> Self {
        f64::abs(self)
    }
    #[inline(always)]
    fn select_lt(lhs: Self, rhs: Self, then: Self, otherwise: Self) -> Self {
        if lhs < rhs {
            then
        } else {
            otherwise
        }
    }
}

/// `std::array::from_fn` as a plain loop: for arrays of `Lanes` the compiler does not always
/// inline `from_fn` and its closure, and then builds them without the caller's AVX2.
#[inline(always)]
pub fn array<U: Copy, const N: usize>(mut f: impl FnMut(usize) -> U) -> [U; N] {
    let mut out = [f(0); N];
    for (i, o) in out.iter_mut().enumerate().skip(1) {
        *o = f(i);
    }
    out
}

/// Number of elements the wide kernel advances together.
pub const LANES: usize = 4;

/// Four f64, one per element.
#[derive(Debug, Clone, Copy, PartialEq)]
#[repr(C, align(32))]
pub struct Lanes(pub [f64; LANES]);

/// A per-lane condition.
pub type Mask = [bool; LANES];

impl Lanes {
    // Plain loops over the lanes rather than `std::array::from_fn`, whose closures the compiler
    // does not always inline (and then builds without the caller's AVX2).
    #[inline(always)]
    pub fn from_fn(mut f: impl FnMut(usize) -> f64) -> Self {
        let mut r = [0.0; LANES];
        for (i, r) in r.iter_mut().enumerate() {
            *r = f(i);
        }
        Lanes(r)
    }
    #[inline(always)]
    pub fn map(self, f: impl Fn(f64) -> f64) -> Self {
        let mut r = self.0;
        for r in r.iter_mut() {
            *r = f(*r);
        }
        Lanes(r)
    }
    #[inline(always)]
    fn zip(self, other: Self, f: impl Fn(f64, f64) -> f64) -> Self {
        let mut r = self.0;
        for (r, b) in r.iter_mut().zip(other.0) {
            *r = f(*r, b);
        }
        Lanes(r)
    }
    #[inline(always)]
    pub fn lt(self, other: Self) -> Mask {
        let mut m = [false; LANES];
        for (m, (a, b)) in m.iter_mut().zip(self.0.iter().zip(other.0)) {
            *m = *a < b;
        }
        m
    }
    /// `a` where `mask`, else `b`.
    #[inline(always)]
    pub fn select(mask: Mask, a: Self, b: Self) -> Self {
        let mut r = b.0;
        for (r, (m, a)) in r.iter_mut().zip(mask.iter().zip(a.0)) {
            if *m {
                *r = a;
            }
        }
        Lanes(r)
    }
}

macro_rules! lane_op {
    ($trait:ident, $method:ident, $op:tt) => {
        impl $trait for Lanes {
            type Output = Lanes;
            #[inline(always)]
            fn $method(self, other: Lanes) -> Lanes {
                self.zip(other, |a, b| a $op b)
            }
        }
    };
}
lane_op!(Add, add, +);
lane_op!(Sub, sub, -);
lane_op!(Mul, mul, *);
lane_op!(Div, div, /);

impl Neg for Lanes {
    type Output = Lanes;
    #[inline(always)]
    fn neg(self) -> Lanes {
        self.map(|a| -a)
    }
}

impl Real for Lanes {
    #[inline(always)]
    fn splat(a: f64) -> Self {
        Lanes([a; LANES])
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        self.map(f64::sqrt)
    }
    #[inline(always)]
    fn min(self, other: Self) -> Self {
        self.zip(other, f64::min)
    }
    #[inline(always)]
    fn max(self, other: Self) -> Self {
        self.zip(other, f64::max)
    }
    #[inline(always)]
    fn abs(self) -> Self {
        self.map(f64::abs)
    }
    #[inline(always)]
    fn select_lt(lhs: Self, rhs: Self, then: Self, otherwise: Self) -> Self {
        Lanes::select(lhs.lt(rhs), then, otherwise)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each lane is the f64 operation to the bit, the NaN handling of min/max included.
    #[test]
    fn lanes_are_f64_lane_by_lane() {
        let a = Lanes([0.1, -0.0, f64::NAN, 3.0]);
        let b = Lanes([0.25, 0.0, 2.0, -7.0]);
        for i in 0..LANES {
            let (x, y) = (a.0[i], b.0[i]);
            for (got, want, min_max) in [
                ((a + b).0[i], x + y, false),
                ((a - b).0[i], x - y, false),
                ((a * b).0[i], x * y, false),
                ((a / b).0[i], x / y, false),
                ((-a).0[i], -x, false),
                (a.min(b).0[i], x.min(y), true),
                (a.max(b).0[i], x.max(y), true),
                (a.abs().0[i], x.abs(), false),
                (b.abs().sqrt().0[i], y.abs().sqrt(), false),
            ] {
                // Not specified by Rust's f64 docs, so not compared: a NaN's sign and payload,
                // and the sign of min/max of two zeros (the kernel takes these of positive
                // lengths, areas and speeds only).
                let unspecified = (got.is_nan() && want.is_nan()) || (min_max && x == 0.0 && y == 0.0);
                assert!(got.to_bits() == want.to_bits() || unspecified, "lane {i}: {got} against {want}");
            }
        }
        assert_eq!(a.lt(b), [true, false, false, false]);
        assert_eq!(Lanes::select([true, false, true, false], a, b).0[1].to_bits(), 0.0f64.to_bits());
    }
}
