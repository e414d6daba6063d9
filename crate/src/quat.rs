//! Quaternion arithmetic in f64 on [`glam::DQuat`] (stored x, y, z, w; shown w + xi + yj + zk).
//!
//! Every function validates its inputs and its result: NaN and ±∞ are
//! [`ErrorCode::NotFinite`], a zero quaternion where a non-zero one is needed is
//! [`ErrorCode::ZeroQuaternion`]. Nothing here panics.

use crate::error::{tuple, Error, ErrorCode, Num, Result};
use glam::{DMat3, DQuat, DVec3};

/// Tolerance of [`is_unit`] when none is given: |‖q‖ − 1| ≤ 1e-9.
pub const UNIT_TOLERANCE: f64 = 1e-9;

/// Formats a quaternion as the user reads it: `w + xi + yj + zk`, as (w, x, y, z).
#[must_use]
pub fn show(q: DQuat) -> String {
    tuple(&[q.w, q.x, q.y, q.z])
}

/// Formats a vector as `(x, y, z)`.
#[must_use]
pub fn show_vec(v: DVec3) -> String {
    tuple(&[v.x, v.y, v.z])
}

/// Checks that every component of `q` is finite; `what` names it in the message.
///
/// # Errors
/// [`ErrorCode::NotFinite`] naming the quaternion and its components.
pub fn finite(what: &str, q: DQuat) -> Result<DQuat> {
    if q.is_finite() {
        Ok(q)
    } else {
        Err(Error::new(
            ErrorCode::NotFinite,
            format!("{what} must be finite, got (w, x, y, z) = {}", show(q)),
        ))
    }
}

/// Checks that every component of `v` is finite; `what` names it in the message.
///
/// # Errors
/// [`ErrorCode::NotFinite`] naming the vector.
pub fn finite_vec(what: &str, v: DVec3) -> Result<DVec3> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Error::new(ErrorCode::NotFinite, format!("{what} must be finite, got {}", show_vec(v))))
    }
}

/// Checks that a scalar is finite; `what` names it in the message.
///
/// # Errors
/// [`ErrorCode::NotFinite`] naming the value.
pub fn finite_scalar(what: &str, s: f64) -> Result<f64> {
    if s.is_finite() {
        Ok(s)
    } else {
        Err(Error::new(ErrorCode::NotFinite, format!("{what} must be finite, got {}", Num(s))))
    }
}

/// Builds w + xi + yj + zk from its components in display order.
///
/// # Errors
/// [`ErrorCode::NotFinite`] if a component is NaN or ±∞.
pub fn from_wxyz(w: f64, x: f64, y: f64, z: f64) -> Result<DQuat> {
    finite("quaternion", DQuat::from_xyzw(x, y, z, w))
}

/// Checks a result: an overflow to ±∞ (from huge but finite inputs) is an error, not a value.
fn result(op: &str, q: DQuat) -> Result<DQuat> {
    if q.is_finite() {
        Ok(q)
    } else {
        Err(Error::new(
            ErrorCode::NotFinite,
            format!("{op} overflowed: the result {} is not finite", show(q)),
        ))
    }
}

/// Component-wise sum q + q′ = (s + s′, v + v′).
///
/// # Errors
/// [`ErrorCode::NotFinite`] on non-finite input or overflow.
pub fn add(a: DQuat, b: DQuat) -> Result<DQuat> {
    result("addition", finite("left operand", a)? + finite("right operand", b)?)
}

/// Component-wise difference q − q′.
///
/// # Errors
/// [`ErrorCode::NotFinite`] on non-finite input or overflow.
pub fn sub(a: DQuat, b: DQuat) -> Result<DQuat> {
    result("subtraction", finite("left operand", a)? - finite("right operand", b)?)
}

/// The scalar multiple k q.
///
/// # Errors
/// [`ErrorCode::NotFinite`] on non-finite input or overflow.
pub fn scale(q: DQuat, k: f64) -> Result<DQuat> {
    finite_scalar("scale factor", k)?;
    result("scaling", finite("quaternion", q)? * k)
}

/// The Hamilton product q q′ = (s s′ − v·v′, v × v′ + s v′ + s′ v).
///
/// As rotations, q q′ applies q′ first, then q.
///
/// # Errors
/// [`ErrorCode::NotFinite`] on non-finite input or overflow.
pub fn mul(a: DQuat, b: DQuat) -> Result<DQuat> {
    let r = a * b;
    // Fast path: a NaN or ±∞ input always makes the product non-finite, so a finite
    // product needs no input checks.
    if r.is_finite() {
        return Ok(r);
    }
    result("multiplication", finite("left operand", a)? * finite("right operand", b)?)
}

/// The conjugate q* = (s, −v).
#[must_use]
pub fn conjugate(q: DQuat) -> DQuat {
    q.conjugate()
}

/// The squared norm ‖q‖² = q q* = s² + v·v. (The source document calls this the
/// magnitude; it is the square of it.)
#[must_use]
pub fn norm_squared(q: DQuat) -> f64 {
    q.length_squared()
}

/// The norm ‖q‖ = √(s² + v·v), computed without overflow for huge components.
#[must_use]
pub fn norm(q: DQuat) -> f64 {
    match plain_norm_squared(q) {
        Some(n2) => n2.sqrt(),
        // hypot avoids the overflow of s² + v·v when components exceed ~1e154.
        None => q.w.hypot(q.x).hypot(q.y.hypot(q.z)),
    }
}

/// ‖q‖² when it is far from overflow and underflow, so that √, division and products by
/// it are accurate; `None` for q = 0, NaN, ±∞, huge or tiny q (which take the careful path).
#[inline]
pub(crate) fn plain_norm_squared(q: DQuat) -> Option<f64> {
    let n2 = q.length_squared();
    (n2 > 1e-280 && n2 < 1e280).then_some(n2)
}

/// Rejects a zero (or non-finite) quaternion; `what` says what needed a non-zero one.
fn non_zero(what: &str, q: DQuat) -> Result<DQuat> {
    let q = finite("quaternion", q)?;
    if q == DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0) || norm(q) == 0.0 {
        Err(Error::new(
            ErrorCode::ZeroQuaternion,
            format!("{what} needs a non-zero quaternion, got {}", show(q)),
        ))
    } else {
        Ok(q)
    }
}

/// A power of two that brings a length `n` > 0 into the range where dividing by it is
/// accurate: hypot overflows to ∞ for components near f64::MAX (dividing by ∞ gives 0), and
/// a subnormal length has too few bits (dividing by it gives a non-unit result). Scaling
/// by a power of two is exact and does not change the direction.
fn rescale(n: f64) -> f64 {
    if n.is_infinite() {
        2f64.powi(-600)
    } else if n < 2f64.powi(-500) {
        2f64.powi(600)
    } else {
        1.0
    }
}

/// [`normalize`] on its common path (q neither tiny, huge nor non-finite), `None` otherwise.
#[inline]
pub(crate) fn normalize_plain(q: DQuat) -> Option<DQuat> {
    let n2 = plain_norm_squared(q)?;
    // A unit q (‖q‖ rounding to 1, as most inputs of slerp) is its own result: q / 1 = q
    // bit for bit, without the square root or the four divisions on the critical path.
    if n2 == 1.0 {
        return Some(q);
    }
    let n = n2.sqrt();
    if n == 1.0 {
        return Some(q);
    }
    Some(DQuat::from_xyzw(q.x / n, q.y / n, q.z / n, q.w / n))
}

/// The unit quaternion q / ‖q‖.
///
/// # Errors
/// [`ErrorCode::ZeroQuaternion`] for q = 0; [`ErrorCode::NotFinite`] for NaN or ±∞.
pub fn normalize(q: DQuat) -> Result<DQuat> {
    if let Some(unit) = normalize_plain(q) {
        return Ok(unit);
    }
    let q = non_zero("normalize", q)?;
    let q = q * rescale(norm(q));
    let n = norm(q);
    // Divide component-wise by the norm computed with hypot, so huge and tiny
    // quaternions normalize without overflow or underflow.
    result("normalize", DQuat::from_xyzw(q.x / n, q.y / n, q.z / n, q.w / n))
}

/// The inverse q⁻¹ = q* / ‖q‖², for any non-zero q (glam's `inverse` assumes a unit q).
///
/// # Errors
/// [`ErrorCode::ZeroQuaternion`] for q = 0; [`ErrorCode::NotFinite`] for NaN, ±∞, or an
/// inverse beyond f64 (q smaller than ~1e-308).
pub fn inverse(q: DQuat) -> Result<DQuat> {
    let q = non_zero("inverse", q)?;
    match plain_norm_squared(q) {
        Some(n2) => result("inverse", q.conjugate() / n2),
        // ‖q‖² would under- or overflow (q of 1e-200 has the inverse 1e200): divide by ‖q‖
        // twice instead; `result` still rejects an inverse too large for f64.
        None => {
            let n = norm(q);
            result("inverse", q.conjugate() / n / n)
        }
    }
}

/// The 4D dot product s s′ + v·v′ (cos of half the angle between two unit rotations).
#[must_use]
pub fn dot(a: DQuat, b: DQuat) -> f64 {
    a.dot(b)
}

/// Whether |‖q‖ − 1| ≤ `tolerance`.
#[must_use]
pub fn is_unit(q: DQuat, tolerance: f64) -> bool {
    (norm(q) - 1.0).abs() <= tolerance
}

/// The rotation of `angle` radians about `axis`: q = (cos θ/2, sin θ/2 · n) with
/// n = axis / ‖axis‖ (the axis need not be unit; it is normalized here).
///
/// # Errors
/// [`ErrorCode::ZeroAxis`] for a zero axis; [`ErrorCode::NotFinite`] for NaN or ±∞.
pub fn from_axis_angle(axis: DVec3, angle: f64) -> Result<DQuat> {
    let n = unit_axis(axis)?;
    finite_scalar("angle", angle)?;
    let (s, c) = (angle * 0.5).sin_cos();
    Ok(DQuat::from_xyzw(n.x * s, n.y * s, n.z * s, c))
}

/// The unit vector along `axis`.
///
/// # Errors
/// [`ErrorCode::ZeroAxis`] for a zero axis; [`ErrorCode::NotFinite`] for NaN or ±∞.
pub fn unit_axis(axis: DVec3) -> Result<DVec3> {
    let axis = finite_vec("axis", axis)?;
    let len = axis.x.hypot(axis.y).hypot(axis.z);
    if len == 0.0 {
        return Err(Error::new(
            ErrorCode::ZeroAxis,
            format!("axis {} has length 0: a zero axis defines no rotation", show_vec(axis)),
        ));
    }
    let axis = axis * rescale(len);
    Ok(axis / axis.x.hypot(axis.y).hypot(axis.z))
}

/// The axis and angle of the rotation q p q⁻¹: a unit axis and an angle in [0, π].
///
/// q and −q give the same result. The identity has no axis; it returns x = (1, 0, 0)
/// with angle 0.
///
/// # Errors
/// [`ErrorCode::ZeroQuaternion`] for q = 0; [`ErrorCode::NotFinite`] for NaN or ±∞.
pub fn to_axis_angle(q: DQuat) -> Result<(DVec3, f64)> {
    let mut q = normalize(q)?;
    if q.w < 0.0 {
        q = -q; // −q is the same rotation; with w ≥ 0 the angle falls in [0, π].
    }
    let v = DVec3::new(q.x, q.y, q.z);
    // hypot, not v.length(): v·v underflows to a subnormal (few bits) for |v| < ~1e-154.
    let s = q.x.hypot(q.y).hypot(q.z);
    if s == 0.0 {
        return Ok((DVec3::X, 0.0));
    }
    // atan2 is accurate at both ends, where acos(w) loses digits near w = 1. unit_axis
    // rescales a subnormal v before dividing, so the axis is unit even then.
    Ok((unit_axis(v)?, 2.0 * s.atan2(q.w)))
}

/// [`rotate`] on its common path: q neither tiny nor huge and a finite result; `None` for
/// everything else (which [`rotate`] handles or rejects). Inlined into the single-call export.
#[inline]
#[must_use]
pub fn rotate_plain(q: DQuat, v: DVec3) -> Option<DVec3> {
    let n2 = plain_norm_squared(q)?;
    // The expansion of [`rotate`], divided by ‖q‖² once: no square root, no normalization.
    let (s, u) = (q.w, DVec3::new(q.x, q.y, q.z));
    let r = (v * (s * s - u.dot(u)) + u * (2.0 * u.dot(v)) + u.cross(v) * (2.0 * s)) / n2;
    r.is_finite().then_some(r)
}

/// Rotates `v` by q p q⁻¹ with p = (0, v), for any non-zero q (the result does not depend
/// on ‖q‖: q p q⁻¹ never scales).
///
/// Expanded: ((s² − u·u) v + 2 (u·v) u + 2 s (u × v)) / ‖q‖² with q = (s, u).
///
/// # Errors
/// [`ErrorCode::ZeroQuaternion`] for q = 0; [`ErrorCode::NotFinite`] for NaN, ±∞ or overflow.
pub fn rotate(q: DQuat, v: DVec3) -> Result<DVec3> {
    if let Some(r) = rotate_plain(q, v) {
        return Ok(r);
    }
    let q = normalize(q)?;
    let v = finite_vec("vector", v)?;
    let r = q.mul_vec3(v);
    if r.is_finite() {
        Ok(r)
    } else {
        Err(Error::new(ErrorCode::NotFinite, format!("rotation of {} overflowed", show_vec(v))))
    }
}

/// The 4×4 homogeneous rotation matrix of q p q⁻¹, column-major (three.js
/// `Matrix4.elements` order). For a unit q this is the source document's matrix
/// (printed row-major there); a non-unit q is normalized first.
///
/// # Errors
/// [`ErrorCode::ZeroQuaternion`] for q = 0; [`ErrorCode::NotFinite`] for NaN or ±∞.
pub fn to_matrix4(q: DQuat) -> Result<[f64; 16]> {
    let q = normalize(q)?;
    let (s, x, y, z) = (q.w, q.x, q.y, q.z);
    let row_major = [
        [1.0 - 2.0 * (y * y + z * z), 2.0 * x * y - 2.0 * s * z, 2.0 * s * y + 2.0 * x * z, 0.0],
        [2.0 * x * y + 2.0 * s * z, 1.0 - 2.0 * (x * x + z * z), -2.0 * s * x + 2.0 * y * z, 0.0],
        [-2.0 * s * y + 2.0 * x * z, 2.0 * s * x + 2.0 * y * z, 1.0 - 2.0 * (x * x + y * y), 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ];
    let mut m = [0.0; 16];
    for (r, row) in row_major.iter().enumerate() {
        for (c, value) in row.iter().enumerate() {
            m[c * 4 + r] = *value;
        }
    }
    Ok(m)
}

/// Largest deviation of a matrix from a rotation that [`from_matrix4`] accepts.
pub const ROTATION_TOLERANCE: f64 = 1e-6;

/// The unit quaternion (with w ≥ 0) of a 4×4 homogeneous rotation matrix, column-major.
///
/// The matrix must be a rotation: the upper 3×3 orthonormal with determinant +1, no
/// translation, last row (0, 0, 0, 1), each within [`ROTATION_TOLERANCE`]. Uses
/// Shepperd's method (pick the largest of 4w², 4x², 4y², 4z² to divide by), which stays
/// accurate for every rotation, including 180° turns.
///
/// # Errors
/// [`ErrorCode::NotFinite`] for NaN or ±∞; [`ErrorCode::NotARotation`] naming what is wrong.
pub fn from_matrix4(m: &[f64; 16]) -> Result<DQuat> {
    if let Some(i) = m.iter().position(|v| !v.is_finite()) {
        return Err(Error::new(
            ErrorCode::NotFinite,
            format!("matrix element {i} (column {}, row {}) is {}", i / 4, i % 4, Num(m[i])),
        ));
    }
    let not_rotation = |why: String| Err(Error::new(ErrorCode::NotARotation, why));
    for (i, expected) in [(3, 0.0), (7, 0.0), (11, 0.0), (12, 0.0), (13, 0.0), (14, 0.0), (15, 1.0)] {
        if (m[i] - expected).abs() > ROTATION_TOLERANCE {
            let what = if (12..15).contains(&i) { "translation" } else { "last row/column" };
            return not_rotation(format!(
                "element {i} (column {}, row {}) is {} but a rotation has {} there ({what})",
                i / 4,
                i % 4,
                Num(m[i]),
                Num(expected)
            ));
        }
    }
    let r = DMat3::from_cols_array(&[m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]]);
    let gram = r.transpose() * r;
    let off = (gram - DMat3::IDENTITY).to_cols_array().iter().fold(0.0f64, |a, v| a.max(v.abs()));
    if off > ROTATION_TOLERANCE {
        return not_rotation(format!(
            "the 3×3 part is not orthonormal (MᵀM differs from I by {}): it scales or shears",
            Num(off)
        ));
    }
    let det = r.determinant();
    if det < 0.0 {
        return not_rotation(format!("the determinant is {}: a reflection, not a rotation", Num(det)));
    }
    // Shepperd's method; r(row, col) = cols[col][row].
    let (m00, m11, m22) = (r.x_axis.x, r.y_axis.y, r.z_axis.z);
    let (m01, m02, m10, m12, m20, m21) =
        (r.y_axis.x, r.z_axis.x, r.x_axis.y, r.z_axis.y, r.x_axis.z, r.y_axis.z);
    let trace = m00 + m11 + m22;
    let q = if trace >= m00.max(m11).max(m22) {
        let s = 2.0 * (1.0 + trace).sqrt(); // 4w
        DQuat::from_xyzw((m21 - m12) / s, (m02 - m20) / s, (m10 - m01) / s, 0.25 * s)
    } else if m00 >= m11 && m00 >= m22 {
        let s = 2.0 * (1.0 + m00 - m11 - m22).sqrt(); // 4x
        DQuat::from_xyzw(0.25 * s, (m01 + m10) / s, (m02 + m20) / s, (m21 - m12) / s)
    } else if m11 >= m22 {
        let s = 2.0 * (1.0 + m11 - m00 - m22).sqrt(); // 4y
        DQuat::from_xyzw((m01 + m10) / s, 0.25 * s, (m12 + m21) / s, (m02 - m20) / s)
    } else {
        let s = 2.0 * (1.0 + m22 - m00 - m11).sqrt(); // 4z
        DQuat::from_xyzw((m02 + m20) / s, (m12 + m21) / s, 0.25 * s, (m10 - m01) / s)
    };
    let q = normalize(q)?;
    Ok(if q.w < 0.0 { -q } else { q })
}

/// The angle of the rotation that turns a into b (the turn b a⁻¹), in radians in [0, π]:
/// 0 for the same rotation (b = a or b = −a), π for a half turn apart. The inputs need not
/// be unit (they are normalized). Not the arc between them on S³ (see
/// [`crate::slerp::arc_angle_between`]). Computed as 4·atan2(‖a − b‖, ‖a + b‖) with b or −b,
/// whichever is nearer to a: the 4D angle between them is half the rotation angle, and
/// atan2 keeps full precision near 0 and π, where 2·acos(|a·b|) loses half the digits.
///
/// # Errors
/// [`ErrorCode::ZeroQuaternion`] or [`ErrorCode::NotFinite`] for an input that is no rotation.
pub fn rotation_angle_between(a: DQuat, b: DQuat) -> Result<f64> {
    let (a, b) = (normalize(a)?, normalize(b)?);
    let b = if a.dot(b) < 0.0 { -b } else { b };
    Ok(4.0 * (a - b).length().atan2((a + b).length()))
}

/// Whether a and b are the same rotation: a ≈ b or a ≈ −b after normalizing, within
/// `tolerance` per component.
///
/// # Errors
/// [`ErrorCode::ZeroQuaternion`] or [`ErrorCode::NotFinite`] for an input that is no rotation.
pub fn same_rotation(a: DQuat, b: DQuat, tolerance: f64) -> Result<bool> {
    let (a, b) = (normalize(a)?, normalize(b)?);
    Ok(a.abs_diff_eq(b, tolerance) || a.abs_diff_eq(-b, tolerance))
}
