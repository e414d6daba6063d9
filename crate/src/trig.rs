//! The sine and cosine of one angle together, for slerp's weights.
//!
//! `f64::sin_cos` is two calls on wasm32 (the sine, then the cosine, each reducing its
//! argument by π/2 again); slerp needs both of uω ∈ [0, π] on every call. This is musl's
//! `sin`/`cos` (the libm that Rust's std uses on wasm32) with the reduction done once: the
//! same kernels, the same Cody–Waite split of π/2, so within an ulp of `f64::sin_cos`.

// musl's constants as it prints them (more digits than an f64 holds, the same f64s).
#![allow(clippy::excessive_precision)]

use std::f64::consts::FRAC_2_PI as INV_PIO2;

// π/2 in three 33-bit parts (musl's __rem_pio2): x − n·PIO2_1 is exact for small n.
const PIO2_1: f64 = 1.570_796_326_734_125_614_17e0;
const PIO2_1T: f64 = 6.077_100_506_506_192_249_32e-11;
const PIO2_2: f64 = 6.077_100_506_303_965_976_60e-11;
const PIO2_2T: f64 = 2.022_266_248_795_950_631_54e-21;
const PIO2_3: f64 = 2.022_266_248_711_166_455_80e-21;
const PIO2_3T: f64 = 8.478_427_660_368_899_569_97e-32;

/// sin(x + y) for |x + y| ≤ π/4, y the tail of x (musl's __sin).
fn kernel_sin(x: f64, y: f64) -> f64 {
    const S1: f64 = -1.666_666_666_666_663_243_48e-1;
    const S2: f64 = 8.333_333_333_322_489_461_24e-3;
    const S3: f64 = -1.984_126_982_985_794_931_34e-4;
    const S4: f64 = 2.755_731_370_707_006_767_89e-6;
    const S5: f64 = -2.505_076_025_340_686_341_95e-8;
    const S6: f64 = 1.589_690_995_211_550_102_21e-10;
    let z = x * x;
    let w = z * z;
    let r = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
    let v = z * x;
    x - ((z * (0.5 * y - v * r) - y) - v * S1)
}

/// cos(x + y) for |x + y| ≤ π/4, y the tail of x (musl's __cos).
fn kernel_cos(x: f64, y: f64) -> f64 {
    const C1: f64 = 4.166_666_666_666_660_190_37e-2;
    const C2: f64 = -1.388_888_888_887_410_957_49e-3;
    const C3: f64 = 2.480_158_728_947_672_941_78e-5;
    const C4: f64 = -2.755_731_435_139_066_330_35e-7;
    const C5: f64 = 2.087_572_321_298_174_827_90e-9;
    const C6: f64 = -1.135_964_755_778_819_482_65e-11;
    let z = x * x;
    let w = z * z;
    let r = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
    let hz = 0.5 * z;
    let w = 1.0 - hz;
    w + (((1.0 - w) - hz) + (z * r - x * y))
}

/// The biased exponent of x.
fn exponent(x: f64) -> i64 {
    ((x.to_bits() >> 52) & 0x7ff) as i64
}

/// (sin x, cos x) for 0 ≤ x ≤ 8 (slerp's uω lies in [0, π]); `f64::sin_cos` elsewhere.
#[inline]
#[must_use]
pub fn sin_cos(x: f64) -> (f64, f64) {
    if !(0.0..=8.0).contains(&x) {
        return x.sin_cos();
    }
    if x < 2f64.powi(-26) {
        return (x, 1.0);
    }
    // x = n·π/2 + (y0 + y1), |y0 + y1| ≤ π/4, as musl's __rem_pio2 (its medium case).
    let n = (x * INV_PIO2).round();
    let mut r = x - n * PIO2_1;
    let mut w = n * PIO2_1T;
    let mut y0 = r - w;
    // x near a multiple of π/2: more of π/2's digits (a second part, then a third), each while
    // the reduction cancelled more than `bits` bits.
    for (part, tail, bits) in [(PIO2_2, PIO2_2T, 16), (PIO2_3, PIO2_3T, 49)] {
        if exponent(x) - exponent(y0) <= bits {
            break;
        }
        let t = r;
        w = n * part;
        r = t - w;
        w = n * tail - ((t - r) - w);
        y0 = r - w;
    }
    let y1 = (r - y0) - w;
    let (s, c) = (kernel_sin(y0, y1), kernel_cos(y0, y1));
    match (n as i64) & 3 {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn ulps(a: f64, b: f64) -> u64 {
        (a.to_bits() as i64 - b.to_bits() as i64).unsigned_abs()
    }

    #[test]
    fn named_angles() {
        use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};
        for x in [0.0, 1e-300, 1e-9, FRAC_PI_4, FRAC_PI_2, 1.0, 2.0, PI, 3.0 * FRAC_PI_2, 2.0 * PI, 7.9, -1.0, 100.0] {
            let (s, c) = sin_cos(x);
            let (es, ec) = x.sin_cos();
            assert!(ulps(s, es) <= 1 || (s - es).abs() < 1e-300, "sin {x}: {s} vs {es}");
            assert!(ulps(c, ec) <= 1, "cos {x}: {c} vs {ec}");
        }
    }

    #[test]
    fn near_multiples_of_half_pi() {
        // Where the reduction cancels most bits and needs π/2's second and third parts.
        use std::f64::consts::FRAC_PI_2;
        for k in 1..=8 {
            let m = k as f64 * FRAC_PI_2;
            for x in [m, f64::from_bits(m.to_bits() + 1), f64::from_bits(m.to_bits() - 1), f64::from_bits(m.to_bits() + 40)] {
                let (s, c) = sin_cos(x);
                let (es, ec) = x.sin_cos();
                assert!(ulps(s, es) <= 1, "sin {x}: {s} vs {es}");
                assert!(ulps(c, ec) <= 1, "cos {x}: {c} vs {ec}");
            }
        }
    }

    proptest! {
        #[test]
        fn within_an_ulp_of_std(x in 0.0f64..=std::f64::consts::PI) {
            let (s, c) = sin_cos(x);
            let (es, ec) = x.sin_cos();
            prop_assert!(ulps(s, es) <= 1, "sin {}: {} vs {}", x, s, es);
            prop_assert!(ulps(c, ec) <= 1 || (c - ec).abs() <= f64::EPSILON * 1e-8, "cos {}: {} vs {}", x, c, ec);
        }
    }
}
