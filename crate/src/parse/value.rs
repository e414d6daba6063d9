//! The values of the expression reader: quaternions, each knowing whether i, j or k was
//! written in it, and the arithmetic the notation allows on them.

use super::*;

/// A value of an expression: the quaternion (w, x, y, z), and whether i, j or k was written
/// in it. "Non-real" is a matter of form, not of value: `(i - i)` is non-real, so that
/// `(i - i)(1 + j)` is refused as a product of two quaternions like any other.
#[derive(Clone, Copy, Debug)]
pub(super) struct Value {
    pub(super) q: [f64; 4],
    pub(super) units: bool,
}

impl Value {
    pub(super) const fn real(w: f64) -> Value {
        Value { q: [w, 0.0, 0.0, 0.0], units: false }
    }

    /// The unit i, j or k (0, 1, 2).
    pub(super) fn unit(u: usize) -> Value {
        let mut q = [0.0; 4];
        if let Some(c) = q.get_mut(u + 1) {
            *c = 1.0;
        }
        Value { q, units: true }
    }

    /// The real part (the whole value of a real one).
    pub(super) fn w(self) -> f64 {
        self.q[0]
    }

    /// Whether reading failed (the error is recorded in the reader): NaN marks it.
    pub(super) fn failed(self) -> bool {
        self.q[0].is_nan()
    }

    /// self · k (one function, not a closure per use: a smaller wasm).
    #[inline(never)]
    pub(super) fn scaled(self, k: f64) -> Value {
        let mut v = self;
        for c in &mut v.q {
            *c *= k;
        }
        v
    }

    pub(super) fn neg(self) -> Value {
        self.scaled(-1.0)
    }
}

impl Reader<'_> {
    /// `v`, or a failure with an error at `at` if a component overflowed to ±∞.
    #[inline(never)]
    pub(super) fn finite(&mut self, at: usize, v: Value) -> Value {
        if v.q.iter().any(|c| c.is_infinite()) {
            return Value::real(self.failed(error_at(at, "a result too large", ": the largest is about 1.8e308", Reason::TooLarge)));
        }
        v
    }

    /// a + b
    #[inline(never)]
    pub(super) fn add(&mut self, at: usize, a: Value, b: Value) -> Value {
        let mut q = a.q;
        for (c, d) in q.iter_mut().zip(b.q) {
            *c += d;
        }
        self.finite(at, Value { q, units: a.units || b.units })
    }

    /// a b, where `b` starts at `at` after an operator at `op` (where an overflow is said):
    /// one of them must be real (by its form), since a product of quaternions is for the
    /// student to work out (that is what a multiply exercise asks).
    #[inline(never)]
    pub(super) fn mul(&mut self, op: usize, at: usize, a: Value, b: Value) -> Value {
        if a.failed() || b.failed() {
            return if a.failed() { a } else { b };
        }
        if a.units && b.units {
            let why = ": a product of quaternions is not worked out here, multiply it out";
            return Value::real(self.failed(error_at(at, "a second factor with i, j or k", why, Reason::QuaternionProduct)));
        }
        let v = if b.units { b.scaled(a.w()) } else { a.scaled(b.w()) };
        self.finite(op, v)
    }

    /// a / d, where `d` starts at `at` after the operator at `op`; `d` must be real.
    #[inline(never)]
    pub(super) fn div(&mut self, op: usize, at: usize, a: Value, d: Value) -> Value {
        if a.failed() || d.failed() {
            return if a.failed() { a } else { d };
        }
        if d.units {
            let why = ": divide only by a real number (q/p could mean q p⁻¹ or p⁻¹ q)";
            return Value::real(self.failed(error_at(at, "a divisor with i, j or k", why, Reason::RealOnly)));
        }
        if d.w() == 0.0 {
            return Value::real(self.failed(error_at(at, "division by zero", ": the divisor is 0", Reason::DivisionByZero)));
        }
        let mut v = a;
        for c in &mut v.q {
            *c /= d.w();
        }
        self.finite(op, v)
    }

    /// The real value of `v`, which starts at `at` and stands where only a real number may
    /// (what √, sin, cos, tan take); NaN with an error if it has i, j or k.
    #[inline(never)]
    pub(super) fn real_only(&mut self, at: usize, v: Value) -> f64 {
        if v.units && !v.failed() {
            let why = ": √, sqrt, sin, cos and tan take a real number";
            return self.failed(error_at(at, "i, j or k in a function's argument", why, Reason::RealOnly));
        }
        v.w()
    }
}
