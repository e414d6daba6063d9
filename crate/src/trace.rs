//! The derivation of r = q p q⁻¹ as data: every intermediate value, step by step, for a
//! view to render. The Hamilton products are expanded term by term here (glam's
//! `mul_vec3` takes a shortcut), and the result is cross-checked through the 4×4 matrix.

use crate::error::Result;
use crate::quat::{self, finite_vec, norm, norm_squared, show_vec, UNIT_TOLERANCE};
use crate::slerp::Wxyz;
use glam::{DQuat, DVec3};
use serde::Serialize;

/// What the rotation was given as.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum RotationInput {
    /// An axis (any non-zero length) and an angle in radians.
    AxisAngle { axis: DVec3, angle: f64 },
    /// A quaternion (any non-zero norm).
    Quaternion(DQuat),
}

/// The terms of one Hamilton product q q′ = (s s′ − v·v′, v × v′ + s v′ + s′ v).
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct HamiltonTerms {
    pub left: Wxyz,
    pub right: Wxyz,
    /// s s′
    pub scalar_product: f64,
    /// v · v′
    pub dot: f64,
    /// v × v′
    pub cross: [f64; 3],
    /// s v′
    pub left_scalar_right_vector: [f64; 3],
    /// s′ v
    pub right_scalar_left_vector: [f64; 3],
    /// (s s′ − v·v′, v × v′ + s v′ + s′ v)
    pub product: Wxyz,
}

/// Expands the Hamilton product a b term by term.
#[must_use]
pub fn hamilton(a: DQuat, b: DQuat) -> HamiltonTerms {
    let (s, v) = (a.w, DVec3::new(a.x, a.y, a.z));
    let (s2, v2) = (b.w, DVec3::new(b.x, b.y, b.z));
    let (ss, dot, cross) = (s * s2, v.dot(v2), v.cross(v2));
    let (sv2, s2v) = (v2 * s, v * s2);
    let vector = cross + sv2 + s2v;
    HamiltonTerms {
        left: a.into(),
        right: b.into(),
        scalar_product: ss,
        dot,
        cross: cross.to_array(),
        left_scalar_right_vector: sv2.to_array(),
        right_scalar_left_vector: s2v.to_array(),
        product: Wxyz { w: ss - dot, x: vector.x, y: vector.y, z: vector.z },
    }
}

/// The Hamilton product a b with its terms, for showing a composition q₁ q₂ (which, as a
/// rotation, applies q₂ first).
///
/// # Errors
/// [`crate::ErrorCode::NotFinite`] for NaN, ±∞ or overflow.
pub fn trace_product(a: DQuat, b: DQuat) -> Result<HamiltonTerms> {
    quat::mul(a, b)?; // the same checks as the product itself
    Ok(hamilton(a, b))
}

fn quat(w: Wxyz) -> DQuat {
    DQuat::from_xyzw(w.x, w.y, w.z, w.w)
}

/// One step of the derivation; `id` is the stable step id a view keys on.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "id", rename_all = "kebab-case", rename_all_fields = "camelCase")]
pub enum RotationStep {
    /// n = axis / ‖axis‖ (axis–angle input only).
    Axis { given: [f64; 3], length: f64, unit: [f64; 3] },
    /// θ/2 and its cosine and sine (axis–angle input only). Radians.
    HalfAngle { angle: f64, half: f64, cos: f64, sin: f64 },
    /// q = (cos θ/2, sin θ/2 · n), or the quaternion given, as given (not normalized: a
    /// non-unit q is ‖q‖ times such a unit quaternion).
    Q { q: Wxyz, norm: f64, unit: bool },
    /// p = (0, v).
    P { p: Wxyz },
    /// q* = (s, −v).
    Conjugate { conjugate: Wxyz },
    /// ‖q‖² = s² + x² + y² + z², and ‖q‖.
    NormSquared { squares: [f64; 4], norm_squared: f64, norm: f64 },
    /// q⁻¹ = q* / ‖q‖².
    Inverse { inverse: Wxyz },
    /// q p, expanded. Not a pure quaternion in general: its real part is −(vector of q)·v,
    /// −sin(θ/2) n·v for a unit q.
    Qp(HamiltonTerms),
    /// (q p) q⁻¹, expanded.
    QpqInverse(HamiltonTerms),
    /// v = v∥ + v⊥ about the unit axis n of q̂ = q / ‖q‖ = (cos θ/2, sin θ/2 · n) (half-angle
    /// derivation only). For q = ±1 every axis fits; n = z then. `unit` is q̂, the quaternion
    /// the two products below use; `normalized` says whether it differs from q (q not unit).
    Split { axis: [f64; 3], angle: f64, dot: f64, parallel: [f64; 3], perpendicular: [f64; 3], normalized: bool, unit: Wxyz },
    /// q̂ p = q̂ (0, v∥) + q̂ (0, v⊥) for the unit q̂ (q itself when q is unit; for another q,
    /// q p is ‖q‖ times this): the first is (−sin θ/2 · n·v, cos θ/2 · v∥), no longer pure;
    /// the second is (0, v⊥ turned by θ/2 about n). `turn` = θ/2.
    LeftHalf(HalfTurn),
    /// (q̂ p) q̂⁻¹ (= q p q⁻¹), the same two parts times q̂⁻¹: the first is (0, v∥) again, the
    /// second is (0, v⊥ turned by θ/2 once more). `turn` = θ/2.
    RightHalf(HalfTurn),
    /// r = (real, vector): the real part is 0 up to rounding (`real` is that residue).
    Result { real: f64, vector: [f64; 3], length_before: f64, length_after: f64 },
    /// The same vector through the 4×4 matrix (column-major), and the largest difference.
    MatrixCheck { matrix: [f64; 16], vector: [f64; 3], max_difference: f64 },
    /// For comparison: q p q* = ‖q‖² r, which scales unless q is unit.
    QpqConjugate { product: Wxyz, vector: [f64; 3], scale: f64 },
}

/// One of the two multiplications of the half-angle derivation, on each part of v.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct HalfTurn {
    /// The part that came from v∥.
    pub parallel: Wxyz,
    /// The part that came from v⊥ (a pure quaternion: v⊥ turned by `turn` about n).
    pub perpendicular: Wxyz,
    /// Their sum: q p, or (q p) q⁻¹ = r.
    pub product: Wxyz,
    /// θ/2, radians.
    pub turn: f64,
}

/// The steps `split`, `left-half` and `right-half`: q̂ p and (q̂ p) q̂⁻¹ worked on v∥ and v⊥
/// separately, for the unit q̂ = q / ‖q‖ (q itself when unit; q p q⁻¹ = q̂ p q̂⁻¹, ‖q‖ cancels).
fn half_angle_steps(input: RotationInput, q: DQuat, v: DVec3) -> Result<[RotationStep; 3]> {
    let unit = quat::normalize(q)?;
    let (axis, angle) = match input {
        RotationInput::AxisAngle { axis, angle } => (quat::unit_axis(axis)?, angle),
        RotationInput::Quaternion(_) => {
            let vector = DVec3::new(unit.x, unit.y, unit.z);
            // hypot, not length(): a vector part below ~1e-154 squares to nothing, and the
            // axis it gave was not unit (q = −0.001 − 1.6e-165k split about 0.7 z).
            let length = vector.x.hypot(vector.y).hypot(vector.z);
            let axis = if length == 0.0 { DVec3::Z } else { vector / length };
            (axis, 2.0 * length.atan2(unit.w))
        }
    };
    let dot = axis.dot(v);
    let parallel = axis * dot;
    let perpendicular = v - parallel;
    let pure = |u: DVec3| DQuat::from_xyzw(u.x, u.y, u.z, 0.0);
    let left = |u: DVec3| quat(hamilton(unit, pure(u)).product);
    let (lp, lq) = (left(parallel), left(perpendicular));
    let inverse = quat::inverse(unit)?;
    let right = |h: DQuat| quat(hamilton(h, inverse).product);
    let (rp, rq) = (right(lp), right(lq));
    let turn = angle * 0.5;
    Ok([
        RotationStep::Split {
            axis: axis.to_array(),
            angle,
            dot,
            parallel: parallel.to_array(),
            perpendicular: perpendicular.to_array(),
            normalized: (norm(q) - 1.0).abs() > UNIT_TOLERANCE,
            unit: unit.into(),
        },
        RotationStep::LeftHalf(HalfTurn { parallel: lp.into(), perpendicular: lq.into(), product: (lp + lq).into(), turn }),
        RotationStep::RightHalf(HalfTurn { parallel: rp.into(), perpendicular: rq.into(), product: (rp + rq).into(), turn }),
    ])
}

/// The whole derivation of r = q p q⁻¹.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct RotationDerivation {
    pub q: Wxyz,
    pub vector: [f64; 3],
    pub result: [f64; 3],
    pub steps: Vec<RotationStep>,
}

/// Derives r = q p q⁻¹ step by step, for any non-zero q (or non-zero axis) and finite v.
///
/// Steps, in order: `axis`, `half-angle` (axis–angle input only), `q`, `p`, `conjugate`,
/// `norm-squared`, `inverse`, `qp`, `qpq-inverse`, `result`, `matrix-check`,
/// `qpq-conjugate`; with `half_angle`, `split`, `left-half` and `right-half` come after
/// `qpq-inverse`.
///
/// # Errors
/// [`crate::ErrorCode::ZeroAxis`], [`crate::ErrorCode::ZeroQuaternion`] or
/// [`crate::ErrorCode::NotFinite`] for an input that defines no rotation or vector.
pub fn derive_rotation(input: RotationInput, v: DVec3, half_angle: bool) -> Result<RotationDerivation> {
    let v = finite_vec("vector", v)?;
    let mut steps = Vec::with_capacity(15);
    let q = match input {
        RotationInput::AxisAngle { axis, angle } => {
            let unit = quat::unit_axis(axis)?;
            let q = quat::from_axis_angle(axis, angle)?;
            let half = angle * 0.5;
            let length = axis.x.hypot(axis.y).hypot(axis.z);
            steps.push(RotationStep::Axis { given: axis.to_array(), length, unit: unit.to_array() });
            steps.push(RotationStep::HalfAngle { angle, half, cos: half.cos(), sin: half.sin() });
            q
        }
        RotationInput::Quaternion(q) => quat::normalize(q).map(|_| q)?,
    };
    let n = norm(q);
    steps.push(RotationStep::Q { q: q.into(), norm: n, unit: (n - 1.0).abs() <= UNIT_TOLERANCE });
    let p = DQuat::from_xyzw(v.x, v.y, v.z, 0.0);
    steps.push(RotationStep::P { p: p.into() });
    let conjugate = q.conjugate();
    steps.push(RotationStep::Conjugate { conjugate: conjugate.into() });
    let n2 = norm_squared(q);
    steps.push(RotationStep::NormSquared {
        squares: [q.w * q.w, q.x * q.x, q.y * q.y, q.z * q.z],
        norm_squared: n2,
        norm: n,
    });
    let inverse = quat::inverse(q)?;
    steps.push(RotationStep::Inverse { inverse: inverse.into() });
    let qp = hamilton(q, p);
    let qpq = hamilton(quat(qp.product), inverse);
    let r = quat(qpq.product);
    steps.push(RotationStep::Qp(qp));
    steps.push(RotationStep::QpqInverse(qpq));
    if half_angle {
        steps.extend(half_angle_steps(input, q, v)?);
    }
    let vector = DVec3::new(r.x, r.y, r.z);
    steps.push(RotationStep::Result {
        real: r.w,
        vector: vector.to_array(),
        length_before: v.length(),
        length_after: vector.length(),
    });
    let matrix = quat::to_matrix4(q)?;
    let by_matrix = glam::DMat4::from_cols_array(&matrix).transform_vector3(v);
    steps.push(RotationStep::MatrixCheck {
        matrix,
        vector: by_matrix.to_array(),
        max_difference: (by_matrix - vector).abs().max_element(),
    });
    let qpq_conjugate = quat(hamilton(quat(hamilton(q, p).product), conjugate).product);
    steps.push(RotationStep::QpqConjugate {
        product: qpq_conjugate.into(),
        vector: [qpq_conjugate.x, qpq_conjugate.y, qpq_conjugate.z],
        scale: n2,
    });
    if !vector.is_finite() || !qpq_conjugate.is_finite() {
        return Err(crate::Error::new(
            crate::ErrorCode::NotFinite,
            format!("the rotation of {} by {} overflowed", show_vec(v), quat::show(q)),
        ));
    }
    Ok(RotationDerivation { q: q.into(), vector: v.to_array(), result: vector.to_array(), steps })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ErrorCode;
    use proptest::prelude::*;
    use std::f64::consts::FRAC_PI_2;

    fn ids(d: &RotationDerivation) -> Vec<String> {
        let json = serde_json::to_value(d).unwrap();
        json["steps"].as_array().unwrap().iter().map(|s| s["id"].as_str().unwrap().to_owned()).collect()
    }

    #[test]
    fn quarter_turn_about_z_takes_x_to_y() {
        let d = derive_rotation(RotationInput::AxisAngle { axis: DVec3::Z, angle: FRAC_PI_2 }, DVec3::X, false).unwrap();
        assert!(DVec3::from_array(d.result).abs_diff_eq(DVec3::Y, 1e-15), "90° about z takes x to y, got {:?}", d.result);
        assert_eq!(
            ids(&d),
            ["axis", "half-angle", "q", "p", "conjugate", "norm-squared", "inverse", "qp", "qpq-inverse", "result", "matrix-check", "qpq-conjugate"],
            "every step id, in order"
        );
    }

    #[test]
    fn quaternion_input_has_no_axis_steps() {
        let d = derive_rotation(RotationInput::Quaternion(DQuat::from_xyzw(0.0, 0.0, 2.0, 2.0)), DVec3::X, false).unwrap();
        assert_eq!(ids(&d)[0], "q", "no axis or half-angle step for a quaternion input");
        assert!(DVec3::from_array(d.result).abs_diff_eq(DVec3::Y, 1e-15), "a non-unit q still rotates without scaling");
        match &d.steps[d.steps.len() - 1] {
            RotationStep::QpqConjugate { vector, scale, .. } => {
                assert_eq!(*scale, 8.0, "‖q‖² = 8");
                assert!(DVec3::from_array(*vector).abs_diff_eq(DVec3::Y * 8.0, 1e-12), "q p q* scales by ‖q‖²");
            }
            other => panic!("last step is qpq-conjugate, got {other:?}"),
        }
    }

    #[test]
    fn steps_serialize_with_camel_case_fields() {
        let d = derive_rotation(RotationInput::AxisAngle { axis: DVec3::new(0.0, 0.0, 2.0), angle: 1.0 }, DVec3::X, false).unwrap();
        let json = serde_json::to_value(&d).unwrap();
        assert_eq!(json["steps"][0]["length"], 2.0, "axis length");
        assert!(json["steps"][7]["leftScalarRightVector"].is_array(), "Hamilton terms are camelCase: {}", json["steps"][7]);
        assert!(json["steps"][5]["normSquared"].is_number());
    }

    #[test]
    fn product_terms_add_up_to_the_product() {
        let (a, b) = (DQuat::from_xyzw(1.0, 2.0, 3.0, 4.0), DQuat::from_xyzw(-0.5, 0.25, 2.0, 1.5));
        let t = trace_product(a, b).unwrap();
        assert!(quat(t.product).abs_diff_eq(a * b, 1e-14), "terms sum to glam's product");
        assert_eq!(t.scalar_product, 4.0 * 1.5);
        assert!(trace_product(a, DQuat::from_xyzw(f64::NAN, 0.0, 0.0, 1.0)).is_err());
    }

    #[test]
    fn bad_inputs_are_errors() {
        let zero_axis = derive_rotation(RotationInput::AxisAngle { axis: DVec3::ZERO, angle: 1.0 }, DVec3::X, false);
        assert_eq!(zero_axis.unwrap_err().code, ErrorCode::ZeroAxis);
        let zero_q = derive_rotation(RotationInput::Quaternion(DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0)), DVec3::X, false);
        assert_eq!(zero_q.unwrap_err().code, ErrorCode::ZeroQuaternion);
        let nan_v = derive_rotation(RotationInput::Quaternion(DQuat::IDENTITY), DVec3::new(f64::NAN, 0.0, 0.0), false);
        assert_eq!(nan_v.unwrap_err().code, ErrorCode::NotFinite);
        let huge = derive_rotation(RotationInput::Quaternion(DQuat::IDENTITY * 1e300), DVec3::X * 1e300, false);
        assert!(huge.is_err(), "an overflowing derivation is an error, not ∞");
    }

    fn half_steps(d: &RotationDerivation) -> (DVec3, f64, DVec3, DVec3, &HalfTurn, &HalfTurn) {
        let mut split = None;
        let (mut left, mut right) = (None, None);
        for s in &d.steps {
            match s {
                RotationStep::Split { axis, angle, parallel, perpendicular, .. } => {
                    split = Some((DVec3::from_array(*axis), *angle, DVec3::from_array(*parallel), DVec3::from_array(*perpendicular)));
                }
                RotationStep::LeftHalf(h) => left = Some(h),
                RotationStep::RightHalf(h) => right = Some(h),
                _ => {}
            }
        }
        let (n, angle, par, perp) = split.expect("a split step");
        (n, angle, par, perp, left.expect("a left-half step"), right.expect("a right-half step"))
    }

    #[test]
    fn half_angle_steps_by_hand() {
        let input = RotationInput::AxisAngle { axis: DVec3::new(0.0, 0.0, 2.0), angle: FRAC_PI_2 };
        let d = derive_rotation(input, DVec3::new(1.0, 0.0, 1.0), true).unwrap();
        let got = ids(&d);
        assert_eq!(&got[8..13], ["qpq-inverse", "split", "left-half", "right-half", "result"], "half-angle steps before result");
        let (n, angle, par, perp, left, right) = half_steps(&d);
        assert_eq!((n, angle), (DVec3::Z, FRAC_PI_2), "unit axis z, θ = 90°");
        assert_eq!((par, perp), (DVec3::Z, DVec3::X), "v∥ = (0, 0, 1), v⊥ = (1, 0, 0)");
        let h = std::f64::consts::FRAC_1_SQRT_2;
        let close = |a: Wxyz, b: [f64; 4], what: &str| {
            assert!(quat(a).abs_diff_eq(DQuat::from_xyzw(b[1], b[2], b[3], b[0]), 1e-15), "{what}: {a:?} vs {b:?}");
        };
        close(left.parallel, [-h, 0.0, 0.0, h], "q p∥ = (−sin 45° · n·v, cos 45° · v∥)");
        close(left.perpendicular, [0.0, h, h, 0.0], "q p⊥ = v⊥ turned 45°");
        close(left.product, [-h, h, h, h], "q p");
        close(right.parallel, [0.0, 0.0, 0.0, 1.0], "v∥ back in the pure quaternions");
        close(right.perpendicular, [0.0, 0.0, 1.0, 0.0], "v⊥ turned 90°");
        close(right.product, [0.0, 0.0, 1.0, 1.0], "r = (0, 1, 1)");
        assert_eq!(left.turn, FRAC_PI_2 / 2.0, "each turn is θ/2");
        assert_eq!(ids(&derive_rotation(input, DVec3::X, false).unwrap()).len(), 12, "not there unless asked for");
    }

    #[test]
    fn half_angle_of_the_identity_and_of_a_non_unit_q() {
        let d = derive_rotation(RotationInput::Quaternion(DQuat::from_xyzw(0.0, 0.0, 0.0, -3.0)), DVec3::X, true).unwrap();
        let (n, angle, _, perp, left, _) = half_steps(&d);
        assert_eq!((n, angle), (DVec3::Z, 2.0 * std::f64::consts::PI), "−1: any axis (z), θ = 360°");
        assert!(quat(left.perpendicular).abs_diff_eq(DQuat::from_xyzw(-1.0, 0.0, 0.0, 0.0), 1e-15), "v⊥ turned 180°: {perp}");
        assert!(d.steps.iter().any(|s| matches!(s, RotationStep::Split { normalized: true, .. })), "‖q‖ = 3 is normalized");
    }

    #[test]
    fn half_angle_split_axis_is_unit_for_a_tiny_vector_part() {
        // q = −0.001 − 1.6e-165k (found by the API's property test): ‖v‖² underflows, and the
        // axis it gave was 0.7 z; the turn is 360° less a hair about −z.
        let q = DQuat::from_xyzw(0.0, 0.0, -1.571_727_784_702_629_1e-165, -0.001);
        let d = derive_rotation(RotationInput::Quaternion(q), DVec3::new(0.0, -1e-11, 0.0), true).unwrap();
        let (n, angle, ..) = half_steps(&d);
        assert!((n.length() - 1.0).abs() < 1e-15 && n.z < 0.0, "a unit axis along −z: {n}");
        assert!((angle - 2.0 * std::f64::consts::PI).abs() < 1e-15, "θ = 360°: {angle}");
    }

    #[test]
    fn half_angle_of_a_non_unit_q_names_the_unit_quaternion_it_uses() {
        // q = 2 + 2k, v = (1, 0, 1): the products are of q̂ = (1 + k)/√2, and the split says so.
        let q = DQuat::from_xyzw(0.0, 0.0, 2.0, 2.0);
        let d = derive_rotation(RotationInput::Quaternion(q), DVec3::new(1.0, 0.0, 1.0), true).unwrap();
        let h = std::f64::consts::FRAC_1_SQRT_2;
        let unit = d.steps.iter().find_map(|s| match s {
            RotationStep::Split { unit, normalized: true, .. } => Some(quat(*unit)),
            _ => None,
        });
        let unit = unit.expect("a split step that says q was normalized, with q̂");
        assert!(unit.abs_diff_eq(DQuat::from_xyzw(0.0, 0.0, h, h), 1e-15), "q̂ = (1 + k)/√2: {unit}");
        let (_, _, _, _, left, _) = half_steps(&d);
        let qp = quat(hamilton(unit, DQuat::from_xyzw(1.0, 0.0, 1.0, 0.0)).product);
        assert!(quat(left.product).abs_diff_eq(qp, 1e-15), "left-half is q̂ p: {:?} vs {qp}", left.product);
        let unit_of_unit = derive_rotation(RotationInput::Quaternion(unit), DVec3::X, true).unwrap();
        assert!(
            unit_of_unit.steps.iter().any(|s| matches!(s, RotationStep::Split { normalized: false, unit: u, .. } if quat(*u).abs_diff_eq(unit, 1e-15))),
            "a unit q is its own q̂"
        );
    }

    proptest! {
        #[test]
        fn half_turns_add_up_to_the_rotation(
            c in prop::array::uniform4(-5.0f64..5.0), v in prop::array::uniform3(-5.0f64..5.0)
        ) {
            let q = DQuat::from_array(c);
            prop_assume!(q.length() > 1e-3);
            let v = DVec3::from_array(v);
            let d = derive_rotation(RotationInput::Quaternion(q), v, true).unwrap();
            let (n, angle, par, perp, left, right) = half_steps(&d);
            let tol = 1e-12 * (1.0 + v.length());
            prop_assert!((par + perp).abs_diff_eq(v, tol) && par.cross(n).length() < tol && perp.dot(n).abs() < tol, "v = v∥ + v⊥");
            let (s, cos) = ((angle / 2.0).sin(), (angle / 2.0).cos());
            prop_assert!((left.parallel.w + s * n.dot(v)).abs() < tol, "real part of q p is −sin(θ/2) n·v: {}", left.parallel.w);
            let turned = quat(left.perpendicular);
            prop_assert!(turned.w.abs() < tol && (turned.xyz().dot(perp) - cos * perp.length_squared()).abs() < tol, "v⊥ turns by θ/2");
            let unit = q.normalize();
            prop_assert!(quat(left.product).abs_diff_eq(unit * DQuat::from_xyzw(v.x, v.y, v.z, 0.0), tol), "parts add up to q p");
            prop_assert!(quat(right.parallel).abs_diff_eq(DQuat::from_xyzw(par.x, par.y, par.z, 0.0), tol), "v∥ comes back");
            prop_assert!(DVec3::from_array(d.result).abs_diff_eq(quat(right.product).xyz(), tol), "(q p) q⁻¹ = r");
            prop_assert!(quat(right.perpendicular).xyz().abs_diff_eq(unit.mul_vec3(perp), tol), "v⊥ turned by θ in all");
        }
    }

    proptest! {
        #[test]
        fn derivation_matches_glam_and_the_matrix(
            c in prop::array::uniform4(-5.0f64..5.0), v in prop::array::uniform3(-5.0f64..5.0)
        ) {
            let q = DQuat::from_array(c);
            prop_assume!(q.length() > 1e-3);
            let d = derive_rotation(RotationInput::Quaternion(q), DVec3::from_array(v), false).unwrap();
            let glam = q.normalize().mul_vec3(DVec3::from_array(v));
            let scale = 1.0 + DVec3::from_array(v).length();
            prop_assert!(DVec3::from_array(d.result).abs_diff_eq(glam, 1e-12 * scale), "q p q⁻¹ = glam mul_vec3: {:?} vs {glam}", d.result);
            let residue = d.steps.iter().find_map(|s| match s { RotationStep::Result { real, .. } => Some(*real), _ => None });
            prop_assert!(residue.is_some_and(|r| r.abs() < 1e-12 * scale), "real part is a rounding residue: {residue:?}");
            let diff = d.steps.iter().find_map(|s| match s { RotationStep::MatrixCheck { max_difference, .. } => Some(*max_difference), _ => None });
            prop_assert!(diff.is_some_and(|m| m < 1e-12 * scale), "matrix route agrees: {diff:?}");
        }
    }
}
