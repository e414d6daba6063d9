//! Smooth interpolation through many rotations: Shoemake's spherical quadrangle (squad).

use crate::error::{Error, ErrorCode, Num, Result};
use crate::ops::{exp, log};
use crate::quat::{finite_scalar, is_unit, mul, normalize as normalized, UNIT_TOLERANCE};
use crate::slerp::slerp;
use glam::DQuat;

/// The most keys [`squad`] takes at once (what the wasm binding's key area holds).
pub const MAX_KEYS: usize = 1 << 20;

/// q / ‖q‖, or q itself when it is unit already (normalizing it again may move it by an ulp:
/// squad returns the keys exactly at t = i).
fn normalize(q: DQuat) -> Result<DQuat> {
    let n = normalized(q)?;
    Ok(if is_unit(q, UNIT_TOLERANCE) { q } else { n })
}

/// Key `i` of `keys`, normalized and sign-aligned with every key before it (each key is
/// negated where its dot product with the previous aligned key is < 0: the same rotations,
/// taken the short way).
fn aligned(keys: &[DQuat], i: usize) -> Result<DQuat> {
    // Alignment is sequential; only the neighbours matter for the value at i, but the sign
    // of key i depends on all before it, so it is computed from the start.
    let mut q = normalize(keys[0])?;
    for k in keys.iter().take(i + 1).skip(1) {
        let next = normalize(*k)?;
        q = if q.dot(next) < 0.0 { -next } else { next };
    }
    Ok(q)
}

/// Shoemake's inner control point s_i = q_i exp(−(log(q_i⁻¹ q_{i+1}) + log(q_i⁻¹ q_{i−1})) / 4),
/// for neighbours already aligned; the ends take s = q.
fn control(prev: DQuat, q: DQuat, next: DQuat) -> Result<DQuat> {
    let inv = q.conjugate();
    let sum = log(mul(inv, next)?)? + log(mul(inv, prev)?)?;
    normalize(mul(q, exp(sum * -0.25)?)?)
}

/// Spherical quadrangle interpolation through `keys` (Shoemake 1987) at t ∈ [0, n − 1]:
/// key i at t = i, and between keys i and i + 1, with h = t − i,
/// squad = slerp(slerp(q_i, q_{i+1}, h), slerp(s_i, s_{i+1}, h), 2h(1 − h)),
/// with the control points s_i of the neighbours (s = q at the first and last key). The
/// keys need not be unit (they are normalized) nor sign-aligned (they are aligned here). The
/// curve is C¹: its angular velocity is continuous across the keys. At t = i it returns the
/// aligned key i (q_i or −q_i, the same rotation).
///
/// # Errors
/// [`ErrorCode::InvalidArgument`] for no keys or more than [`MAX_KEYS`];
/// [`ErrorCode::OutOfRange`] for t outside [0, n − 1]; [`ErrorCode::ZeroQuaternion`] or
/// [`ErrorCode::NotFinite`] for a key that is no rotation.
pub fn squad(keys: &[DQuat], t: f64) -> Result<DQuat> {
    let n = keys.len();
    if n == 0 || n > MAX_KEYS {
        return Err(Error::new(
            ErrorCode::InvalidArgument,
            format!("squad needs 1 to {} keys, got {}", Num(MAX_KEYS as f64), Num(n as f64)),
        ));
    }
    finite_scalar("t", t)?;
    let last = (n - 1) as f64;
    if !(0.0..=last).contains(&t) {
        return Err(Error::new(
            ErrorCode::OutOfRange,
            format!("t must be in the closed interval [0, {}] (keys.length − 1), got {}", Num(last), Num(t)),
        ));
    }
    // Every key is checked, so that a bad key is an error whatever t is.
    for k in keys {
        normalize(*k)?;
    }
    if n == 1 {
        return normalize(keys[0]);
    }
    let i = (t.floor() as usize).min(n - 2);
    let h = t - i as f64;
    let q0 = aligned(keys, i)?;
    let q1 = {
        let next = normalize(keys[i + 1])?;
        if q0.dot(next) < 0.0 { -next } else { next }
    };
    let align = |to: DQuat, k: DQuat| -> Result<DQuat> {
        let k = normalize(k)?;
        Ok(if to.dot(k) < 0.0 { -k } else { k })
    };
    let s0 = if i == 0 { q0 } else { control(align(q0, keys[i - 1])?, q0, q1)? };
    let s1 = if i + 2 >= n { q1 } else { control(q0, q1, align(q1, keys[i + 2])?)? };
    if h == 0.0 {
        return Ok(q0);
    }
    if h == 1.0 {
        return Ok(q1);
    }
    // The inner slerps follow the arcs as given: no second short-way negation.
    let outer = slerp(q0, q1, h, false)?;
    let inner = slerp(s0, s1, h, false)?;
    slerp(outer, inner, 2.0 * h * (1.0 - h), false)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn identity_keys_give_the_identity_everywhere() {
        let keys = [DQuat::IDENTITY; 4];
        for t in [0.0, 0.3, 1.0, 1.5, 2.9, 3.0] {
            assert!(squad(&keys, t).unwrap().abs_diff_eq(DQuat::IDENTITY, 1e-15), "t = {t}");
        }
    }

    #[test]
    fn bad_t_and_no_keys_are_errors() {
        assert_eq!(squad(&[], 0.0).unwrap_err().code, ErrorCode::InvalidArgument);
        assert_eq!(squad(&[DQuat::IDENTITY; 2], 1.5).unwrap_err().code, ErrorCode::OutOfRange);
        assert_eq!(squad(&[DQuat::IDENTITY; 2], f64::NAN).unwrap_err().code, ErrorCode::NotFinite);
    }
}
