//! Decimal to f64, correctly rounded, without core's float parsing (~15 KB of wasm).

use std::cmp::Ordering;

/// Significant digits kept; the rest only count as non-zero or not (767 decide any f64).
pub(super) const MAX_DIGITS: usize = 800;

/// The f64 nearest to digits × 10^exp10 (ties to even), digits 0–9 without leading zeros.
///
/// An f64 estimate, then exact steps of one ulp while the value lies beyond the midpoint
/// to a neighbour: the midpoints are compared with the decimal as big integers.
pub(super) fn decimal_to_f64(digits: &[u8], exp10: i64) -> f64 {
    let Some(first) = digits.iter().position(|&d| d != 0) else { return 0.0 };
    let digits = digits.get(first..).unwrap_or(&[]);
    let magnitude = digits.len() as i64 + exp10; // the value is in [10^(m−1), 10^m)
    if magnitude > 310 {
        return f64::INFINITY;
    }
    if magnitude < -330 {
        return 0.0;
    }
    let exp10 = exp10 as i32; // now within ±1200
    // The estimate: 19 digits, then two scalings that neither overflow nor underflow early.
    let lead = digits.iter().take(19).fold(0u64, |m, &d| m * 10 + u64::from(d));
    let e = exp10 + digits.len().saturating_sub(19) as i32;
    let mut x = lead as f64 * 10f64.powi(e / 2) * 10f64.powi(e - e / 2);
    for _ in 0..400 {
        if !(x.is_finite() && x >= 0.0) {
            x = f64::MAX;
        }
        let bits = x.to_bits();
        let (f, exp) = (bits & ((1 << 52) - 1), (bits >> 52) as i32);
        // x = m · 2^k exactly
        let (m, k) = if exp == 0 { (f, -1074) } else { (f | 1 << 52, exp - 1075) };
        let above = compare(digits, exp10, 2 * m + 1, k - 1); // the midpoint to the next f64
        if above == Ordering::Greater || (above == Ordering::Equal && m & 1 == 1) {
            if bits == f64::MAX.to_bits() {
                return f64::INFINITY;
            }
            x = f64::from_bits(bits + 1);
            continue;
        }
        if bits == 0 {
            return x;
        }
        // the midpoint to the previous f64, whose ulp is half as large below a power of two
        let below = if f == 0 && exp > 1 { compare(digits, exp10, 4 * m - 1, k - 2) } else { compare(digits, exp10, 2 * m - 1, k - 1) };
        if below == Ordering::Less || (below == Ordering::Equal && m & 1 == 1) {
            x = f64::from_bits(bits - 1);
            continue;
        }
        return x;
    }
    x
}

/// digits × 10^exp10 compared with m × 2^k, exactly.
pub(super) fn compare(digits: &[u8], exp10: i32, m: u64, k: i32) -> Ordering {
    let mut a = Big::default();
    for &d in digits {
        a.mul_add(10, u32::from(d));
    }
    let mut b = Big::default();
    b.mul_add(1 << 31, (m >> 31) as u32);
    b.mul_add(1 << 31, (m & 0x7fff_ffff) as u32);
    let (a10, b10) = if exp10 < 0 { (&mut b, -exp10) } else { (&mut a, exp10) };
    a10.mul_pow(10, b10 as u32);
    let (a2, b2) = if k < 0 { (&mut a, -k) } else { (&mut b, k) };
    a2.mul_pow(2, b2 as u32);
    a.0.len().cmp(&b.0.len()).then_with(|| a.0.iter().rev().cmp(b.0.iter().rev()))
}

/// A non-negative integer, little-endian base 2³², without high zero limbs.
#[derive(Default)]
pub(super) struct Big(Vec<u32>);

impl Big {
    /// self · m + a
    #[inline(never)]
    fn mul_add(&mut self, m: u32, a: u32) {
        let mut carry = u64::from(a);
        for limb in &mut self.0 {
            let t = u64::from(*limb) * u64::from(m) + carry;
            *limb = t as u32;
            carry = t >> 32;
        }
        if carry > 0 {
            self.0.push(carry as u32);
        }
    }

    /// self · base^e, for base 2 or 10.
    fn mul_pow(&mut self, base: u32, mut e: u32) {
        let step = if base == 2 { 31 } else { 9 };
        while e > 0 {
            let n = e.min(step);
            self.mul_add(base.pow(n), 0);
            e -= n;
        }
    }
}
