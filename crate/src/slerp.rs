//! Spherical and normalized linear interpolation, with a trace of every intermediate value.
//!
//! The source document's formula is
//! slerp(q₁, q₂, u) = q₁ sin((1−u)ω)/sin ω + q₂ sin(uω)/sin ω with ω = arccos(q₁·q₂).
//! Two things it leaves out are handled here and reported in the trace:
//! - q and −q are the same rotation. When q₁·q₂ < 0 the raw formula turns the long way
//!   round; with `shortest` (the usual fix) q₂ is negated first.
//! - The formula divides by sin ω. Near ω = 0 (q₁ ≈ q₂) the division is replaced by nlerp,
//!   which agrees with slerp to O(ω³) there; at ω = π on the long way (q₂ = −q₁, up to
//!   rounding: q₂ − (q₁·q₂)q₁ is numerically zero) every great circle joins them, and one is
//!   chosen (a turn about q₁'s body z axis). Short of that, near ω = π, the formula is
//!   evaluated as a turn of q₁ towards q₂'s part perpendicular to it, on their great circle.

use crate::error::{Error, ErrorCode, Num, Result};
use crate::quat::{finite_scalar, is_unit, normalize, normalize_plain, UNIT_TOLERANCE};
use glam::DQuat;
use serde::Serialize;

/// Below this ω (radians on the unit sphere of quaternions), slerp falls back to nlerp:
/// the two differ by less than ω³ ≈ 1e-18 there, while the division loses digits.
pub const NEAR_PARALLEL_OMEGA: f64 = 1e-6;

/// At or below this length of q₂ − (q₁·q₂)q₁ (q₁, q₂ unit), q₂ is −q₁ up to rounding (a few
/// ulps of a unit component): no great circle is picked by the inputs, and the long way
/// uses the [`SlerpMethod::Antipodal`] turn.
pub const ANTIPODAL_PERPENDICULAR: f64 = 1e-14;

/// A quaternion in display order, as trace data.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Wxyz {
    pub w: f64,
    pub x: f64,
    pub y: f64,
    pub z: f64,
}

impl From<DQuat> for Wxyz {
    fn from(q: DQuat) -> Self {
        Wxyz { w: q.w, x: q.x, y: q.y, z: q.z }
    }
}

/// How the interpolated value was computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum SlerpMethod {
    /// The source's formula, dividing by sin ω.
    Slerp,
    /// ω < [`NEAR_PARALLEL_OMEGA`]: nlerp replaces the division by a tiny sin ω.
    NlerpFallback,
    /// The long way between q and −q (q₂ − (q₁·q₂)q₁ numerically zero, at most
    /// [`ANTIPODAL_PERPENDICULAR`]): a full turn about q₁'s body z axis; u = 1 gives q₂.
    Antipodal,
}

/// Every intermediate value of one slerp evaluation.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct SlerpTrace {
    /// The inputs as given.
    pub from: Wxyz,
    pub to: Wxyz,
    /// Whether an input was not unit and was normalized first.
    pub normalized: bool,
    /// The unit inputs q₁ and q₂.
    pub from_unit: Wxyz,
    pub to_unit: Wxyz,
    pub u: f64,
    /// Whether the shortest path was asked for.
    pub shortest: bool,
    /// q₁·q₂ of the unit inputs, before any negation.
    pub dot: f64,
    /// Whether q₂ was negated to take the short way (shortest and dot < 0).
    pub negated: bool,
    /// Whether |q₁·q₂| < [`EQUAL_ARCS_DOT`]: q₂ and −q₂ are equally near (90° each on the
    /// sphere), so both ways are equally short.
    pub equal_arcs: bool,
    /// The q₂ the formula used: q₂ or −q₂.
    pub to_used: Wxyz,
    /// ω = arccos(q₁·q₂) of the q₂ used, in radians, in [0, π].
    pub omega: f64,
    pub sin_omega: f64,
    /// The weights of q₁ and q₂: sin((1−u)ω)/sin ω and sin(uω)/sin ω (for the fallback,
    /// the nlerp weights before normalization).
    pub weight_from: f64,
    pub weight_to: f64,
    pub method: SlerpMethod,
    pub result: Wxyz,
}

/// Below this |q₁·q₂| the two arcs, to q₂ and to −q₂, count as equally short (the exercises
/// accept both; the slerp element says so).
pub const EQUAL_ARCS_DOT: f64 = 1e-9;

/// Checks an interpolation parameter: finite and in the closed interval [0, 1].
///
/// # Errors
/// [`ErrorCode::NotFinite`] or [`ErrorCode::OutOfRange`] naming u.
pub fn check_u(u: f64) -> Result<f64> {
    finite_scalar("u", u)?;
    if (0.0..=1.0).contains(&u) {
        Ok(u)
    } else {
        Err(Error::new(
            ErrorCode::OutOfRange,
            format!("u must be in the closed interval [0, 1], got {}", Num(u)),
        ))
    }
}

/// The angle between two unit quaternions as 4-vectors on S³, ω = arccos(a·b) in [0, π]:
/// the arc that slerp travels from a to b, with no choice of sign (not the rotation angle
/// between them: see [`crate::quat::rotation_angle_between`]). Computed as
/// 2·atan2(‖a − b‖, ‖a + b‖): the same value, without acos's loss of digits near ±1.
#[must_use]
pub fn arc_angle_between(a: DQuat, b: DQuat) -> f64 {
    2.0 * (a - b).length().atan2((a + b).length())
}

/// The arc from unit q₁ to unit q₂ at u: what both [`slerp`] and [`trace_slerp`] compute.
struct Arc {
    dot: f64,
    negated: bool,
    to_used: DQuat,
    omega: f64,
    sin_omega: f64,
    method: SlerpMethod,
    weight_from: f64,
    weight_to: f64,
    result: DQuat,
}

fn arc(a: DQuat, b: DQuat, u: f64, shortest: bool) -> Result<Arc> {
    let dot = a.dot(b);
    let negated = shortest && dot < 0.0;
    let b = if negated { -b } else { b };
    // ω/2 is the angle whose sine and cosine are ‖a − b‖/2 and ‖a + b‖/2 (a, b unit): so
    // ω = 2·atan2(‖a − b‖, ‖a + b‖) and sin ω = 2 sin(ω/2) cos(ω/2), both accurate at
    // every angle (acos(a·b) loses digits near ±1).
    let (chord, sum) = ((a - b).length(), (a + b).length());
    let omega = 2.0 * chord.atan2(sum);
    let sin_omega = 0.5 * chord * sum;
    // The part of b perpendicular to a: with a, it spans the great circle from a to b.
    let perpendicular = b - a * a.dot(b);
    let (method, weight_from, weight_to, result) = if omega < NEAR_PARALLEL_OMEGA {
        let (wa, wb) = (1.0 - u, u);
        (SlerpMethod::NlerpFallback, wa, wb, normalize(a * wa + b * wb)?)
    } else if perpendicular.length() <= ANTIPODAL_PERPENDICULAR {
        // b = −a up to rounding: every great circle through a reaches it, and the inputs
        // pick none. a · (cos uπ, sin uπ · k) turns a about its own z axis by 2uπ, ending
        // at b itself. It has no weight of q₂ (0 is reported).
        let (sin, cos) = (u * std::f64::consts::PI).sin_cos();
        let result = if u == 1.0 { b } else { a * DQuat::from_xyzw(0.0, 0.0, sin, cos) };
        (SlerpMethod::Antipodal, cos, 0.0, result)
    } else if u == 0.0 || u == 1.0 {
        // The ends, exactly.
        (SlerpMethod::Slerp, 1.0 - u, u, if u == 0.0 { a } else { b })
    } else if std::f64::consts::PI - omega < NEAR_PARALLEL_OMEGA {
        // Near ω = π the weights below grow like 1/sin ω and a + b cancels: turning a
        // towards the unit perpendicular e by uω (a cos uω + e sin uω) stays on the unit
        // sphere and on the great circle through a and b. Reported as weights of a and b.
        // A second pass removes the part along a that rounding left (~10⁻¹⁶, large next
        // to a perpendicular of length ~π − ω).
        let length = perpendicular.length();
        let unit_perpendicular = normalize(perpendicular - a * a.dot(perpendicular))?;
        let (sin_u, cos_u) = crate::trig::sin_cos(u * omega);
        let wb = sin_u / length;
        let wa = cos_u - a.dot(b) * wb;
        (SlerpMethod::Slerp, wa, wb, a * cos_u + unit_perpendicular * sin_u)
    } else {
        // sin((1−u)ω) = sin ω cos uω − cos ω sin uω: one sin and one cos instead of three sines.
        let (sin_u, cos_u) = crate::trig::sin_cos(u * omega);
        let wb = sin_u / sin_omega;
        let wa = cos_u - a.dot(b) * wb;
        (SlerpMethod::Slerp, wa, wb, a * wa + b * wb)
    };
    Ok(Arc { dot, negated, to_used: b, omega, sin_omega, method, weight_from, weight_to, result })
}

/// Slerp with every intermediate value: see the module docs for the fallbacks.
///
/// Endpoints: u = 0 gives q₁, u = 1 gives q₂ (or −q₂ when negated), as unit quaternions,
/// exactly.
///
/// # Errors
/// [`ErrorCode::OutOfRange`] for u outside [0, 1]; [`ErrorCode::ZeroQuaternion`] for a zero
/// input; [`ErrorCode::NotFinite`] for NaN or ±∞.
pub fn trace_slerp(from: DQuat, to: DQuat, u: f64, shortest: bool) -> Result<SlerpTrace> {
    let u = check_u(u)?;
    let (a, b) = (normalize(from)?, normalize(to)?);
    let normalized = !is_unit(from, UNIT_TOLERANCE) || !is_unit(to, UNIT_TOLERANCE);
    let arc = arc(a, b, u, shortest)?;
    Ok(SlerpTrace {
        from: from.into(),
        to: to.into(),
        normalized,
        from_unit: a.into(),
        to_unit: b.into(),
        u,
        shortest,
        dot: arc.dot,
        negated: arc.negated,
        equal_arcs: arc.dot.abs() < EQUAL_ARCS_DOT,
        to_used: arc.to_used.into(),
        omega: arc.omega,
        sin_omega: arc.sin_omega,
        weight_from: arc.weight_from,
        weight_to: arc.weight_to,
        method: arc.method,
        result: arc.result.into(),
    })
}

/// [`slerp`] on its common path, with the same operations (so the same bits): u strictly
/// inside (0, 1), inputs neither tiny, huge nor non-finite, and ω away from 0 and π by at
/// least [`NEAR_PARALLEL_OMEGA`], where [`arc`] takes the formula (its antipodal test cannot
/// hold there: ‖q₂ − (q₁·q₂)q₁‖ ≈ sin ω ≥ ~1e-6). `None` for the rest, which [`slerp`]
/// handles or rejects. Inlined into the single-call export: no `Result` crosses memory.
#[inline(always)]
#[must_use]
pub fn slerp_plain(from: DQuat, to: DQuat, u: f64, shortest: bool) -> Option<DQuat> {
    if !(u > 0.0 && u < 1.0) {
        return None;
    }
    let (a, b) = (normalize_plain(from)?, normalize_plain(to)?);
    let b = if shortest && a.dot(b) < 0.0 { -b } else { b };
    let (chord, sum) = ((a - b).length(), (a + b).length());
    let omega = 2.0 * chord.atan2(sum);
    if !(omega >= NEAR_PARALLEL_OMEGA && std::f64::consts::PI - omega >= NEAR_PARALLEL_OMEGA) {
        return None;
    }
    let sin_omega = 0.5 * chord * sum;
    let (sin_u, cos_u) = crate::trig::sin_cos(u * omega);
    let wb = sin_u / sin_omega;
    let wa = cos_u - a.dot(b) * wb;
    Some(a * wa + b * wb)
}

/// Spherical linear interpolation of two rotations at u ∈ [0, 1] (closed interval):
/// constant angular speed along the great circle from q₁ to q₂. Inputs need not be unit
/// (they are normalized); `shortest` negates q₂ when q₁·q₂ < 0. Exact at the ends.
///
/// # Errors
/// As [`trace_slerp`].
pub fn slerp(from: DQuat, to: DQuat, u: f64, shortest: bool) -> Result<DQuat> {
    if let Some(r) = slerp_plain(from, to, u, shortest) {
        return Ok(r);
    }
    let u = check_u(u)?;
    let (a, b) = (normalize(from)?, normalize(to)?);
    // Exact ends: an input that is already unit comes back as given, component for
    // component (normalizing it again may move it by an ulp), as in three.js and gl-matrix.
    if u == 0.0 {
        return Ok(if is_unit(from, UNIT_TOLERANCE) { from } else { a });
    }
    if u == 1.0 {
        let end = if is_unit(to, UNIT_TOLERANCE) { to } else { b };
        return Ok(if shortest && a.dot(b) < 0.0 { -end } else { end });
    }
    Ok(arc(a, b, u, shortest)?.result)
}

/// Normalized linear interpolation: normalize((1−u) q₁ + u q₂), u ∈ [0, 1] (closed interval).
/// Same path as slerp, not at constant speed. Inputs are normalized first; `shortest`
/// negates q₂ when q₁·q₂ < 0.
///
/// # Errors
/// [`ErrorCode::OutOfRange`] for u outside [0, 1]; [`ErrorCode::ZeroQuaternion`] for a zero
/// input, or where the straight line passes through 0 (q₂ = −q₁ on the long way, u = ½);
/// [`ErrorCode::NotFinite`] for NaN or ±∞.
pub fn nlerp(from: DQuat, to: DQuat, u: f64, shortest: bool) -> Result<DQuat> {
    let u = check_u(u)?;
    let (a, b) = (normalize(from)?, normalize(to)?);
    let b = if shortest && a.dot(b) < 0.0 { -b } else { b };
    let lerp = a * (1.0 - u) + b * u;
    if lerp.length() < 1e-12 {
        return Err(Error::new(
            ErrorCode::ZeroQuaternion,
            format!("nlerp at u = {} passes through 0: q₂ = −q₁ on the long way has no direction there", Num(u)),
        ));
    }
    normalize(lerp)
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec3;
    use proptest::prelude::*;
    use std::f64::consts::PI;

    fn q(axis: [f64; 3], angle: f64) -> DQuat {
        crate::quat::from_axis_angle(DVec3::from_array(axis), angle).unwrap()
    }

    fn close(a: DQuat, b: DQuat, tol: f64) -> bool {
        a.abs_diff_eq(b, tol)
    }

    #[test]
    fn endpoints_are_exact() {
        let (a, b) = (q([0.0, 0.0, 1.0], 0.3), q([1.0, 2.0, 0.5], 2.0));
        assert!(close(slerp(a, b, 0.0, true).unwrap(), a, 1e-15), "u = 0 gives q₁");
        assert!(close(slerp(a, b, 1.0, true).unwrap(), b, 1e-15), "u = 1 gives q₂");
    }

    #[test]
    fn half_way_about_one_axis_is_half_the_angle() {
        let r = slerp(DQuat::IDENTITY, q([0.0, 0.0, 1.0], PI / 2.0), 0.5, true).unwrap();
        assert!(close(r, q([0.0, 0.0, 1.0], PI / 4.0), 1e-15), "slerp(1, 90° about z, ½) = 45° about z, got {r}");
    }

    #[test]
    fn negative_dot_takes_the_short_way_unless_asked_not_to() {
        let a = q([0.0, 0.0, 1.0], 0.2);
        let b = -q([0.0, 0.0, 1.0], 0.6); // same rotation as 0.6 about z, but dot < 0
        let short = trace_slerp(a, b, 0.5, true).unwrap();
        assert!(short.negated && short.dot < 0.0, "the short way negates q₂");
        let r = DQuat::from_xyzw(short.result.x, short.result.y, short.result.z, short.result.w);
        assert!(close(r, q([0.0, 0.0, 1.0], 0.4), 1e-14), "short way half-way is 0.4 rad, got {r}");
        let long = trace_slerp(a, b, 0.5, false).unwrap();
        assert!(!long.negated, "the raw formula keeps q₂");
        assert!((long.omega - (PI - 0.2)).abs() < 1e-12, "long-way ω = π − 0.2, got {}", long.omega);
        // On the long way the half-way point is a turn of −(π − 0.4) about z: 0.2 rad back
        // from q₁ by half of the long arc (π − 0.2) on the sphere of quaternions.
        let r = slerp(a, b, 0.5, false).unwrap();
        let expected = q([0.0, 0.0, 1.0], 0.4 - PI);
        assert!(close(r, expected, 1e-14) || close(r, -expected, 1e-14), "long way half-way: {r} vs ±{expected}");
    }

    #[test]
    fn near_parallel_falls_back_to_nlerp_without_nan() {
        let a = q([1.0, 0.0, 0.0], 0.5);
        for b in [a, q([1.0, 0.0, 0.0], 0.5 + 1e-9), q([1.0, 0.0, 0.0], 0.5 + 1e-15)] {
            let t = trace_slerp(a, b, 0.3, true).unwrap();
            assert_eq!(t.method, SlerpMethod::NlerpFallback, "ω = {} uses the fallback", t.omega);
            assert!(t.result.w.is_finite() && t.result.x.is_finite(), "no NaN near ω = 0");
        }
        let t = trace_slerp(a, q([1.0, 0.0, 0.0], 0.5 + 1e-3), 0.3, true).unwrap();
        assert_eq!(t.method, SlerpMethod::Slerp, "ω = 5e-4 is far enough for the formula");
    }

    #[test]
    fn antipodal_pair_is_defined_both_ways() {
        let a = q([0.0, 1.0, 0.0], 1.0);
        let short = slerp(a, -a, 0.5, true).unwrap();
        assert!(close(short, a, 1e-15), "q and −q are the same rotation: the short way stays put");
        let t = trace_slerp(a, -a, 0.5, false).unwrap();
        assert_eq!(t.method, SlerpMethod::Antipodal);
        let r = DQuat::from_xyzw(t.result.x, t.result.y, t.result.z, t.result.w);
        assert!((r.length() - 1.0).abs() < 1e-15 && r.dot(a).abs() < 1e-15, "half-way on the long way is perpendicular to q₁");
        assert_eq!(slerp(a, -a, 1.0, false).unwrap(), -a, "the long way ends at q₂ = −q₁ itself");
    }

    #[test]
    fn long_way_near_antipodal_stays_on_the_great_circle() {
        // q₂ at ω = π − gap from q₁ along the great circle towards e = q₁ i (unit, ⊥ q₁): short
        // of q₂ = −q₁ the inputs pick that circle, and the long way must stay on it.
        let a = q([0.0, 1.0, 0.0], 1.0);
        let e = a * DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0);
        for gap in [1e-7, 1e-9, 1e-11] {
            let omega = PI - gap;
            let b = a * omega.cos() + e * omega.sin();
            // Rounding b (an ulp, ~10⁻¹⁶) turns the circle by up to ~10⁻¹⁶/gap.
            let tolerance = 1e-15 / gap;
            for u in [0.1, 0.25, 0.5, 0.75, 0.9, 0.999] {
                let t = trace_slerp(a, b, u, false).unwrap();
                assert_eq!(t.method, SlerpMethod::Slerp, "gap {gap:e}, u = {u}: the formula, not the antipodal turn");
                let r = slerp(a, b, u, false).unwrap();
                let off_circle = (r - a * r.dot(a) - e * r.dot(e)).length();
                assert!(off_circle < tolerance, "gap {gap:e}, u = {u}: {off_circle:e} off the great circle of q₁ and q₂");
                let want = a * (u * omega).cos() + e * (u * omega).sin();
                assert!(close(r, want, tolerance), "gap {gap:e}, u = {u}: {r} vs {want}");
                assert!((r.length() - 1.0).abs() < 1e-15, "unit: {}", r.length());
            }
            assert_eq!(slerp(a, b, 1.0, false).unwrap(), b, "gap {gap:e}: u = 1 gives q₂ itself");
            assert_eq!(slerp(a, b, 0.0, false).unwrap(), a, "gap {gap:e}: u = 0 gives q₁ itself");
        }
    }

    #[test]
    fn bad_inputs_are_typed_errors() {
        let a = DQuat::IDENTITY;
        assert_eq!(slerp(a, a, 1.5, true).unwrap_err().code, ErrorCode::OutOfRange);
        assert_eq!(slerp(a, a, -0.1, true).unwrap_err().code, ErrorCode::OutOfRange);
        assert_eq!(slerp(a, a, f64::NAN, true).unwrap_err().code, ErrorCode::NotFinite);
        assert_eq!(slerp(a, DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0), 0.5, true).unwrap_err().code, ErrorCode::ZeroQuaternion);
        assert_eq!(nlerp(a, -a, 0.5, false).unwrap_err().code, ErrorCode::ZeroQuaternion);
        assert!(slerp(a, a, 2.0, true).unwrap_err().message().contains('2'), "the message names u");
    }

    #[test]
    fn non_unit_inputs_are_normalized_and_reported() {
        let t = trace_slerp(DQuat::IDENTITY * 3.0, q([0.0, 0.0, 1.0], 1.0), 0.5, true).unwrap();
        assert!(t.normalized, "a non-unit input is reported");
        assert!((t.from_unit.w - 1.0).abs() < 1e-15);
    }

    fn unit() -> impl Strategy<Value = DQuat> {
        (prop::array::uniform4(-1.0f64..1.0)).prop_filter_map("non-zero", |c| {
            let q = DQuat::from_array(c);
            (q.length() > 1e-3).then(|| q.normalize())
        })
    }

    proptest! {
        #[test]
        fn the_inlined_path_gives_the_careful_paths_bits(
            a in prop::array::uniform4(-3.0f64..3.0),
            b in prop::array::uniform4(-3.0f64..3.0),
            u in 0.0f64..=1.0,
            shortest in any::<bool>(),
        ) {
            // Inputs of any length, unit or not: where slerp_plain answers, it answers what
            // the traced computation does, bit for bit (the export takes it instead).
            let (a, b) = (DQuat::from_array(a), DQuat::from_array(b));
            if let Some(fast) = slerp_plain(a, b, u, shortest) {
                let careful = trace_slerp(a, b, u, shortest).unwrap();
                prop_assert_eq!(careful.method, SlerpMethod::Slerp);
                prop_assert_eq!(Wxyz::from(fast), careful.result);
            }
        }

        #[test]
        fn slerp_is_unit_and_matches_glam(a in unit(), b in unit(), u in 0.0f64..=1.0) {
            let r = slerp(a, b, u, true).unwrap();
            prop_assert!((r.length() - 1.0).abs() < 1e-12, "slerp stays on the unit sphere: {}", r.length());
            let g = a.slerp(b, u); // glam takes the short way too
            prop_assert!(close(r, g, 1e-9), "matches glam's slerp: {r} vs {g}");
        }

        #[test]
        fn slerp_has_constant_angular_speed(a in unit(), b in unit(), u in 0.0f64..=1.0, shortest in any::<bool>()) {
            let t = trace_slerp(a, b, u, shortest).unwrap();
            prop_assume!(t.method == SlerpMethod::Slerp);
            let r = slerp(a, b, u, shortest).unwrap();
            let travelled = arc_angle_between(a, r);
            prop_assert!((travelled - u * t.omega).abs() < 1e-9, "angle from q₁ is u·ω: {travelled} vs {}", u * t.omega);
        }

        #[test]
        fn nlerp_is_on_the_same_arc(a in unit(), b in unit(), u in 0.0f64..=1.0) {
            let n = nlerp(a, b, u, true).unwrap();
            let t = trace_slerp(a, b, 0.5, true).unwrap();
            let to = DQuat::from_xyzw(t.to_used.x, t.to_used.y, t.to_used.z, t.to_used.w);
            // n lies on the great-circle arc between q₁ and the q₂ used: the angles add up.
            let total = arc_angle_between(a, n) + arc_angle_between(n, to);
            prop_assert!((total - t.omega).abs() < 1e-9, "nlerp lies on the arc between q₁ and q₂: {total} vs {}", t.omega);
        }
    }
}
