//! The operations every peer library has (three.js, gl-matrix, glam, Eigen, Unity):
//! rotations from directions and bases, random rotations, exp/log/pow, rotation vectors,
//! angular velocity and the swing–twist split. All f64, all checked: NaN and ±∞ are
//! [`ErrorCode::NotFinite`], a zero direction is [`ErrorCode::ZeroAxis`], a zero quaternion
//! [`ErrorCode::ZeroQuaternion`]. Nothing here panics.

use crate::error::{Error, ErrorCode, Num, Result};
use crate::exercise::Rng;
use crate::quat::{finite, finite_scalar, finite_vec, from_matrix4, mul, normalize, show_vec, ROTATION_TOLERANCE};
use glam::{DQuat, DVec3};

/// The unit vector along `v`, named `what` in errors.
///
/// # Errors
/// [`ErrorCode::ZeroAxis`] for a zero vector; [`ErrorCode::NotFinite`] for NaN or ±∞.
pub fn unit_vector(what: &str, v: DVec3) -> Result<DVec3> {
    let v = finite_vec(what, v)?;
    let len = v.x.hypot(v.y).hypot(v.z);
    if len == 0.0 {
        return Err(Error::new(
            ErrorCode::ZeroAxis,
            format!("{what} {} has length 0: a zero vector has no direction", show_vec(v)),
        ));
    }
    // Scale huge or subnormal vectors by a power of two (exact) before dividing.
    let k = if len.is_infinite() || len > 1e300 {
        2f64.powi(-600)
    } else if len < 1e-300 {
        2f64.powi(600)
    } else {
        1.0
    };
    let v = v * k;
    Ok(v / v.x.hypot(v.y).hypot(v.z))
}

/// A unit vector perpendicular to unit `a`: (−a_y, a_x, 0) normalized when |a_x| > |a_z|,
/// else (0, −a_z, a_y) normalized (three.js's choice in `setFromUnitVectors`).
#[must_use]
pub fn perpendicular(a: DVec3) -> DVec3 {
    let p = if a.x.abs() > a.z.abs() { DVec3::new(-a.y, a.x, 0.0) } else { DVec3::new(0.0, -a.z, a.y) };
    p / p.length()
}

/// The shortest rotation taking the direction of `a` to the direction of `b` (both are
/// normalized): q = normalize(1 + a·b, a × b). Where a·b < 0, 1 + a·b is computed as
/// ‖a × b‖² / (1 − a·b) (the same for unit vectors), which keeps its precision as the
/// directions near antiparallel: three.js's `1 + a·b` loses it there and calls everything
/// within 1e-8 of −1 antiparallel, missing `b` by up to 1.4e-4. Only where a × b is zero
/// (below 1e-150: exactly antiparallel, as far as f64 can tell) is every axis ⊥ a as short:
/// the half turn about [`perpendicular`]`(a)`, as three.js.
///
/// # Errors
/// [`ErrorCode::ZeroAxis`] for a zero vector; [`ErrorCode::NotFinite`] for NaN or ±∞.
pub fn from_unit_vectors(a: DVec3, b: DVec3) -> Result<DQuat> {
    let a = unit_vector("from vector", a)?;
    let b = unit_vector("to vector", b)?;
    let (c, v) = (a.dot(b), a.cross(b));
    if c < 0.0 && v.length() < 1e-150 {
        let p = perpendicular(a);
        return Ok(DQuat::from_xyzw(p.x, p.y, p.z, 0.0));
    }
    let w = if c < 0.0 { v.length_squared() / (1.0 - c) } else { 1.0 + c };
    normalize(DQuat::from_xyzw(v.x, v.y, v.z, w))
}

/// `from` turned towards `to` by at most `max_angle` radians (three.js `rotateTowards`):
/// slerp(from, to, min(1, max_angle / angle)) on the short way, with angle = the angle
/// between them. Returns `to` (normalized) once it is within reach.
///
/// # Errors
/// [`ErrorCode::OutOfRange`] for a negative `max_angle`; [`ErrorCode::ZeroQuaternion`] or
/// [`ErrorCode::NotFinite`] for inputs that are no rotation.
pub fn rotate_towards(from: DQuat, to: DQuat, max_angle: f64) -> Result<DQuat> {
    finite_scalar("maximum angle", max_angle)?;
    if max_angle < 0.0 {
        return Err(Error::new(
            ErrorCode::OutOfRange,
            format!("the maximum angle must be ≥ 0 radians, got {}", Num(max_angle)),
        ));
    }
    let angle = crate::quat::rotation_angle_between(from, to)?;
    let t = if angle <= max_angle { 1.0 } else { max_angle / angle };
    crate::slerp::slerp(from, to, t, true)
}

/// Largest deviation from orthonormal that [`from_basis`] accepts (per dot product), the same
/// as [`crate::quat::from_matrix4`]'s.
pub const BASIS_TOLERANCE: f64 = ROTATION_TOLERANCE;

/// The rotation that takes the world axes to `x`, `y`, `z` (the columns of its matrix).
///
/// # Errors
/// [`ErrorCode::NotARotation`] unless the three are unit and pairwise perpendicular within
/// [`BASIS_TOLERANCE`] and right-handed (x × y = z, not −z); [`ErrorCode::NotFinite`].
pub fn from_basis(x: DVec3, y: DVec3, z: DVec3) -> Result<DQuat> {
    let (x, y, z) = (finite_vec("x axis", x)?, finite_vec("y axis", y)?, finite_vec("z axis", z)?);
    let not = |why: String| Err(Error::new(ErrorCode::NotARotation, why));
    for (name, v) in [("x", x), ("y", y), ("z", z)] {
        let off = (v.length_squared() - 1.0).abs();
        if off > BASIS_TOLERANCE || !off.is_finite() {
            return not(format!("the {name} axis {} is not unit (‖v‖² − 1 = {})", show_vec(v), Num(off)));
        }
    }
    for (n1, a, n2, b) in [("x", x, "y", y), ("y", y, "z", z), ("x", x, "z", z)] {
        let d = a.dot(b);
        if d.abs() > BASIS_TOLERANCE {
            return not(format!("the {n1} and {n2} axes are not perpendicular ({n1}·{n2} = {})", Num(d)));
        }
    }
    if x.cross(y).dot(z) < 0.0 {
        return not("the axes are left-handed (x × y = −z): a reflection, not a rotation".to_owned());
    }
    let m = [x.x, x.y, x.z, 0.0, y.x, y.y, y.z, 0.0, z.x, z.y, z.z, 0.0, 0.0, 0.0, 0.0, 1.0];
    from_matrix4(&m)
}

/// The rotation that turns the local +z axis to `forward` and the local +y axis as near
/// `up` as it can go (right-handed; three.js `Object3D.lookAt` for a non-camera object, Unity
/// `LookRotation` read in a right-handed frame): z = forward, x = up × z, y = z × x, all
/// normalized. A camera looks along its −z: pass the negated direction for one. When `up`
/// is parallel to `forward` no plane is fixed: the shortest turn from +z to `forward`.
///
/// # Errors
/// [`ErrorCode::ZeroAxis`] for a zero `forward` or `up`; [`ErrorCode::NotFinite`].
pub fn look_rotation(forward: DVec3, up: DVec3) -> Result<DQuat> {
    let z = unit_vector("forward", forward)?;
    let up = unit_vector("up", up)?;
    let x = up.cross(z);
    let len = x.length();
    if len < 1e-12 {
        return from_unit_vectors(DVec3::Z, z);
    }
    let x = x / len;
    let y = z.cross(x);
    let m = [x.x, x.y, x.z, 0.0, y.x, y.y, y.z, 0.0, z.x, z.y, z.z, 0.0, 0.0, 0.0, 0.0, 1.0];
    from_matrix4(&m)
}

/// A uniform number in [0, 1) from the top 53 bits of the generator.
fn uniform(rng: &mut Rng) -> f64 {
    (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// A rotation uniform over all rotations (uniform on S³, Haar measure), by Shoemake's method
/// ("Uniform random rotations", Graphics Gems III, 1992): with u₁, u₂, u₃ uniform in [0, 1),
/// q = (√(1−u₁) sin 2πu₂, √(1−u₁) cos 2πu₂, √u₁ sin 2πu₃, √u₁ cos 2πu₃) as (x, y, z, w).
/// Its rotation angle θ has the density (1 − cos θ)/π on [0, π] (mean ≈ 2.2 rad), unlike a
/// uniform axis with a uniform angle.
pub fn random_rotation(rng: &mut Rng) -> DQuat {
    let (u1, u2, u3) = (uniform(rng), uniform(rng), uniform(rng));
    let tau = std::f64::consts::TAU;
    let (a, b) = ((1.0 - u1).sqrt(), u1.sqrt());
    let (s2, c2) = (tau * u2).sin_cos();
    let (s3, c3) = (tau * u3).sin_cos();
    DQuat::from_xyzw(a * s2, a * c2, b * s3, b * c3)
}

/// [`random_rotation`] from a generator seeded with `seed`: the same seed gives the same
/// rotation everywhere.
#[must_use]
pub fn random(seed: u64) -> DQuat {
    random_rotation(&mut Rng::new(seed))
}

/// sin(x)/x, exact at 0 and accurate near it.
fn sinc(x: f64) -> f64 {
    if x.abs() < 1e-4 {
        1.0 - x * x / 6.0
    } else {
        x.sin() / x
    }
}

/// Checks a result for overflow.
fn result(op: &str, q: DQuat) -> Result<DQuat> {
    if q.is_finite() {
        Ok(q)
    } else {
        Err(Error::new(ErrorCode::NotFinite, format!("{op} overflowed: the result is not finite")))
    }
}

/// The quaternion exponential exp(s, v) = eˢ (cos ‖v‖, sin ‖v‖ · v/‖v‖), for any quaternion.
/// exp of (0, θn/2) is the rotation of θ about n.
///
/// # Errors
/// [`ErrorCode::NotFinite`] for NaN, ±∞ or when eˢ overflows (s beyond ~709).
pub fn exp(q: DQuat) -> Result<DQuat> {
    let q = finite("quaternion", q)?;
    let v = DVec3::new(q.x, q.y, q.z);
    let len = v.x.hypot(v.y).hypot(v.z);
    let e = q.w.exp();
    let k = e * sinc(len);
    result("exp", DQuat::from_xyzw(v.x * k, v.y * k, v.z * k, e * len.cos()))
}

/// The principal quaternion logarithm log q = (ln ‖q‖, φ · v/‖v‖) with φ = atan2(‖v‖, s) in
/// [0, π], so that exp(log q) = q. A negative real q (v = 0, s < 0) has no single axis:
/// (ln |s|, π, 0, 0), the x axis, is returned.
///
/// # Errors
/// [`ErrorCode::ZeroQuaternion`] for q = 0 (ln 0); [`ErrorCode::NotFinite`].
pub fn log(q: DQuat) -> Result<DQuat> {
    let q = finite("quaternion", q)?;
    let norm = crate::quat::norm(q);
    if norm == 0.0 {
        return Err(Error::new(ErrorCode::ZeroQuaternion, "log needs a non-zero quaternion (ln 0 is −∞)"));
    }
    // ‖q‖ may overflow where ln ‖q‖ does not (components near 1e308): ln ‖q‖ = ln m + ln ‖q/m‖
    // with m the largest component. The angle and the axis do not depend on the scale.
    let largest = q.w.abs().max(q.x.abs()).max(q.y.abs()).max(q.z.abs());
    let (q, ln_norm) = if norm.is_finite() { (q, norm.ln()) } else { (q / largest, largest.ln() + crate::quat::norm(q / largest).ln()) };
    let v = DVec3::new(q.x, q.y, q.z);
    let len = v.x.hypot(v.y).hypot(v.z);
    let angle = len.atan2(q.w);
    if len == 0.0 {
        return Ok(DQuat::from_xyzw(if q.w < 0.0 { std::f64::consts::PI } else { 0.0 }, 0.0, 0.0, ln_norm));
    }
    let k = angle / len;
    result("log", DQuat::from_xyzw(v.x * k, v.y * k, v.z * k, ln_norm))
}

/// The power qᵗ = exp(t log q), for any non-zero q and real t (the principal branch of
/// [`log`]). For a unit q = (cos φ, sin φ n), qᵗ = (cos tφ, sin tφ n): t times the rotation
/// angle 2φ. q and −q have different powers (−q turns the other way round, φ′ = π − φ).
///
/// # Errors
/// [`ErrorCode::ZeroQuaternion`] for q = 0; [`ErrorCode::NotFinite`] for NaN, ±∞ or overflow.
pub fn pow(q: DQuat, t: f64) -> Result<DQuat> {
    finite_scalar("exponent", t)?;
    exp(log(q)? * t)
}

/// The rotation of ‖v‖ radians about v/‖v‖ (axis × angle, the "rotation vector"); the
/// identity for v = 0.
///
/// # Errors
/// [`ErrorCode::NotFinite`] for NaN or ±∞.
pub fn from_rotation_vector(v: DVec3) -> Result<DQuat> {
    let v = finite_vec("rotation vector", v)?;
    exp(DQuat::from_xyzw(v.x * 0.5, v.y * 0.5, v.z * 0.5, 0.0))
}

/// The rotation vector (axis × angle, angle in [0, π]) of q; q and −q give the same one,
/// the identity gives 0.
///
/// # Errors
/// [`ErrorCode::ZeroQuaternion`] for q = 0; [`ErrorCode::NotFinite`].
pub fn to_rotation_vector(q: DQuat) -> Result<DVec3> {
    let mut q = normalize(q)?;
    if q.w < 0.0 {
        q = -q;
    }
    let v = DVec3::new(q.x, q.y, q.z);
    let len = v.x.hypot(v.y).hypot(v.z);
    if len == 0.0 {
        return Ok(DVec3::ZERO);
    }
    Ok(v * (2.0 * len.atan2(q.w) / len))
}

/// The constant angular velocity ω (radians per unit of time, world frame) that turns q₁
/// into q₂ in `dt`: q₂ = exp(ω dt / 2) q₁, on the short way (the turn q₂ q₁⁻¹ of at most π).
///
/// # Errors
/// [`ErrorCode::OutOfRange`] for dt ≤ 0; [`ErrorCode::ZeroQuaternion`], [`ErrorCode::NotFinite`].
pub fn angular_velocity(q1: DQuat, q2: DQuat, dt: f64) -> Result<DVec3> {
    finite_scalar("dt", dt)?;
    if dt <= 0.0 {
        return Err(Error::new(ErrorCode::OutOfRange, format!("dt must be > 0, got {}", Num(dt))));
    }
    let (a, b) = (normalize(q1)?, normalize(q2)?);
    let turn = mul(b, a.conjugate())?;
    let w = to_rotation_vector(turn)? / dt;
    if w.is_finite() {
        Ok(w)
    } else {
        Err(Error::new(ErrorCode::NotFinite, format!("the angular velocity overflowed (dt = {})", Num(dt))))
    }
}

/// The swing–twist split of q about `axis`: q = swing · twist, with twist a rotation about
/// the axis (w ≥ 0, angle in [0, π]) and swing a rotation about an axis ⊥ it. q is
/// normalized first. When q is a half turn about an axis ⊥ `axis` (a 180° swing) the twist
/// is undefined (q has no part along the axis): the twist is then the identity and the
/// swing is q.
///
/// # Errors
/// [`ErrorCode::ZeroAxis`] for a zero axis; [`ErrorCode::ZeroQuaternion`], [`ErrorCode::NotFinite`].
pub fn swing_twist(q: DQuat, axis: DVec3) -> Result<(DQuat, DQuat)> {
    let n = unit_vector("axis", axis)?;
    let q = normalize(q)?;
    let along = n * DVec3::new(q.x, q.y, q.z).dot(n);
    let raw = DQuat::from_xyzw(along.x, along.y, along.z, q.w);
    let mut twist = if raw.length_squared() < 1e-24 { DQuat::IDENTITY } else { normalize(raw)? };
    if twist.w < 0.0 {
        twist = -twist;
    }
    let swing = mul(q, twist.conjugate())?;
    Ok((swing, twist))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn antiparallel_vectors_turn_half_about_a_perpendicular() {
        let q = from_unit_vectors(DVec3::X, -DVec3::X).unwrap();
        assert_eq!(q.w, 0.0);
        assert!(DVec3::new(q.x, q.y, q.z).dot(DVec3::X).abs() < 1e-15);
        assert!((q.mul_vec3(DVec3::X) + DVec3::X).length() < 1e-15);
    }

    #[test]
    fn log_of_a_negative_real_takes_the_x_axis() {
        let l = log(DQuat::from_xyzw(0.0, 0.0, 0.0, -2.0)).unwrap();
        assert!((l.x - std::f64::consts::PI).abs() < 1e-15 && (l.w - 2f64.ln()).abs() < 1e-15);
        assert!(exp(l).unwrap().abs_diff_eq(DQuat::from_xyzw(0.0, 0.0, 0.0, -2.0), 1e-14));
    }

    #[test]
    fn log_of_a_quaternion_whose_norm_overflows_is_finite() {
        // ‖q‖ = 2e308 is beyond f64, ln ‖q‖ = ln 2 + 308 ln 10 is not; the angle is that of (1, 1, 1, 1).
        let l = log(DQuat::from_xyzw(1e308, 1e308, 1e308, 1e308)).unwrap();
        let expected = log(DQuat::from_xyzw(1.0, 1.0, 1.0, 1.0)).unwrap();
        assert!((l.w - (2f64.ln() + 308.0 * 10f64.ln())).abs() < 1e-12, "{}", l.w);
        assert!((l.x - expected.x).abs() < 1e-15 && (l.y - expected.y).abs() < 1e-15 && (l.z - expected.z).abs() < 1e-15);
        let negative = log(DQuat::from_xyzw(0.0, 0.0, 0.0, -f64::MAX)).unwrap();
        assert!((negative.x - std::f64::consts::PI).abs() < 1e-15 && (negative.w - f64::MAX.ln()).abs() < 1e-12);
    }
}
