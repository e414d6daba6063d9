//! Stereographic projection of the unit quaternions (the 3-sphere S³ in ℝ⁴) from −1 onto
//! the 3-space of pure quaternions: q = (w, v) ↦ v / (1 + w). It takes 1 to the origin,
//! the unit pure quaternions to themselves and −1 to infinity; great circles of S³ become
//! circles or lines, which is how a 3D view can show where the rotations live.

use crate::error::{Error, ErrorCode, Result};
use crate::quat::{self, finite_vec, show_vec};
use glam::{DQuat, DVec3};

/// The stereographic projection v / (1 + w) of q / ‖q‖ (a non-unit q is normalized first).
///
/// For w < 0 it computes the same point as v (1 − w) / ‖v‖² (1 + w = ‖v‖² / (1 − w) on
/// S³), which does not lose the digits that 1 + w loses near −1, and stays finite where
/// 1 + w rounds to 0 but v does not.
///
/// # Errors
/// [`ErrorCode::OutOfRange`] for q / ‖q‖ = −1 exactly (projected to infinity; also where v is
/// so small, under ~10⁻³⁰⁸, that the point is beyond the largest f64);
/// [`ErrorCode::ZeroQuaternion`] for q = 0; [`ErrorCode::NotFinite`] for NaN or ±∞.
pub fn stereographic(q: DQuat) -> Result<DVec3> {
    let q = quat::normalize(q)?;
    let v = DVec3::new(q.x, q.y, q.z);
    if q.w >= 0.0 {
        return Ok(v / (1.0 + q.w));
    }
    // v (1 − w) / ‖v‖² as (v / ‖v‖)((1 − w) / ‖v‖): finite wherever v ≠ 0, even where 1 + w
    // rounds to 0 (w = −1 + 10⁻¹⁷ has a vector part near 4.5·10⁻⁹) or ‖v‖² would underflow.
    let length = v.x.hypot(v.y).hypot(v.z);
    let p = (v / length) * ((1.0 - q.w) / length);
    if length == 0.0 {
        return Err(Error::new(
            ErrorCode::OutOfRange,
            format!("the quaternion {} is −1 once normalized: it projects to infinity", quat::show(q)),
        ));
    }
    if !p.is_finite() {
        return Err(Error::new(
            ErrorCode::OutOfRange,
            format!("the quaternion {} is so near −1 that its image is beyond the largest number", quat::show(q)),
        ));
    }
    Ok(p)
}

/// The unit quaternion that projects to `p`: ((1 − ‖p‖²) / (1 + ‖p‖²), 2p / (1 + ‖p‖²)).
///
/// Far from the origin it works with t = 1/‖p‖ instead, so that ‖p‖² cannot overflow
/// (points beyond ~1e154 come back as −1 up to rounding, not NaN).
///
/// # Errors
/// [`ErrorCode::NotFinite`] for a NaN or ±∞ component (−1 has no finite image).
pub fn inverse_stereographic(p: DVec3) -> Result<DQuat> {
    let p = finite_vec("point", p)?;
    let r = p.x.hypot(p.y).hypot(p.z);
    if r <= 1.0 {
        let r2 = p.length_squared();
        let v = p * (2.0 / (1.0 + r2));
        return Ok(DQuat::from_xyzw(v.x, v.y, v.z, (1.0 - r2) / (1.0 + r2)));
    }
    let t = 1.0 / r;
    let v = (p * t) * (2.0 * t / (t * t + 1.0));
    if !v.is_finite() {
        return Err(Error::new(ErrorCode::NotFinite, format!("the point {} has no finite preimage", show_vec(p))));
    }
    Ok(DQuat::from_xyzw(v.x, v.y, v.z, (t * t - 1.0) / (t * t + 1.0)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn unit4() -> impl Strategy<Value = DQuat> {
        prop::array::uniform4(-1.0f64..1.0)
            .prop_filter("not near 0", |c| DQuat::from_array(*c).length() > 1e-3)
            .prop_map(|c| DQuat::from_array(c).normalize())
    }

    #[test]
    fn identity_goes_to_the_origin() {
        assert_eq!(stereographic(DQuat::IDENTITY).unwrap(), DVec3::ZERO, "1 ↦ origin");
        let q = inverse_stereographic(DVec3::ZERO).unwrap();
        assert_eq!(q, DQuat::IDENTITY, "origin ↦ 1");
    }

    #[test]
    fn pure_unit_quaternions_stay_put() {
        for v in [DVec3::X, DVec3::Y, -DVec3::Z, DVec3::new(0.6, 0.0, -0.8)] {
            let p = stereographic(DQuat::from_xyzw(v.x, v.y, v.z, 0.0)).unwrap();
            assert!(p.abs_diff_eq(v, 1e-15), "pure unit {v} ↦ itself, got {p}");
            let q = inverse_stereographic(v).unwrap();
            assert!(q.abs_diff_eq(DQuat::from_xyzw(v.x, v.y, v.z, 0.0), 1e-15), "{v} ↦ pure {q}");
        }
    }

    #[test]
    fn non_unit_is_normalized_first() {
        let p = stereographic(DQuat::from_xyzw(0.0, 0.0, 3.0, 3.0)).unwrap();
        let want = DVec3::Z * (0.5f64.sqrt() / (1.0 + 0.5f64.sqrt()));
        assert!(p.abs_diff_eq(want, 1e-15), "3 + 3k projects as (1 + k)/√2: {p}");
    }

    #[test]
    fn minus_one_is_out_of_range_and_near_it_is_finite() {
        let e = stereographic(DQuat::from_xyzw(0.0, 0.0, 0.0, -1.0)).unwrap_err();
        assert_eq!(e.code, ErrorCode::OutOfRange, "−1 ↦ infinity");
        assert!(e.message().contains("−1"), "message names −1: {}", e.message());
        let e = stereographic(DQuat::from_xyzw(0.0, -0.0, 0.0, -2.0)).unwrap_err();
        assert_eq!(e.code, ErrorCode::OutOfRange, "−2 is −1 once normalized");
        let near = DQuat::from_xyzw(1e-6, 0.0, 0.0, -(1.0f64 - 1e-12).sqrt());
        let p = stereographic(near).unwrap();
        assert!((p.x - 2e6).abs() < 1e-3 * 2e6, "near −1 projects far out along +x: {p}");
        let back = inverse_stereographic(p).unwrap();
        assert!(back.abs_diff_eq(near, 1e-15), "and comes back: {back}");
    }

    #[test]
    fn negative_zero_and_bad_values() {
        let p = stereographic(DQuat::from_xyzw(-0.0, 0.0, -0.0, 1.0)).unwrap();
        assert_eq!(p, DVec3::ZERO, "−0 components ↦ origin");
        let p = stereographic(DQuat::from_xyzw(1.0, 0.0, 0.0, -0.0)).unwrap();
        assert_eq!(p, DVec3::X, "w = −0 is not −1: i ↦ i");
        let q = inverse_stereographic(DVec3::new(-0.0, 0.0, 0.0)).unwrap();
        assert_eq!(q, DQuat::IDENTITY);
        let nan = stereographic(DQuat::from_xyzw(f64::NAN, 0.0, 0.0, 1.0)).unwrap_err();
        assert_eq!(nan.code, ErrorCode::NotFinite);
        assert_eq!(stereographic(DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0)).unwrap_err().code, ErrorCode::ZeroQuaternion);
        let inf = inverse_stereographic(DVec3::new(f64::INFINITY, 0.0, 0.0)).unwrap_err();
        assert_eq!(inf.code, ErrorCode::NotFinite);
        assert!(inf.message().contains("point"), "message names the point: {}", inf.message());
        let far = inverse_stereographic(DVec3::new(1e300, 0.0, 0.0)).unwrap();
        assert!(far.is_finite() && far.abs_diff_eq(DQuat::from_xyzw(0.0, 0.0, 0.0, -1.0), 1e-15), "far ↦ ≈ −1: {far}");
    }

    #[test]
    fn where_one_plus_w_rounds_to_zero_the_point_is_still_finite() {
        // Normalized, −1 + 10⁻⁸ i has w = −1 in f64 (1 + w = 5·10⁻¹⁷ is lost), yet its image
        // v (1 − w) / ‖v‖² = 2·10⁸ i is an ordinary number: only −1 exactly has none.
        let p = stereographic(DQuat::from_xyzw(1e-8, 0.0, 0.0, -1.0)).unwrap();
        assert!((p - DVec3::new(2e8, 0.0, 0.0)).length() < 1e-7 * 2e8, "−1 + 10⁻⁸ i ↦ 2·10⁸ i: {p}");
        let p = stereographic(DQuat::from_xyzw(1e-10, 0.0, 0.0, -2.0)).unwrap();
        assert!((p - DVec3::new(4e10, 0.0, 0.0)).length() < 1e-7 * 4e10, "−2 + 10⁻¹⁰ i ↦ 4·10¹⁰ i: {p}");
        // A vector part under ~10⁻³⁰⁸ puts the image beyond the largest f64: said, not ∞.
        let e = stereographic(DQuat::from_xyzw(1e-310, 0.0, 0.0, -1.0)).unwrap_err();
        assert_eq!(e.code, ErrorCode::OutOfRange);
        assert!(e.message().contains("largest number"), "{}", e.message());
        // Far points (‖p‖ ≥ 2·10⁸ gives w = −1 in f64) come back to themselves.
        for r in [2e8, 1e9, 3.7e12, 1e20, 1e150, 1e300] {
            for dir in [DVec3::X, DVec3::new(0.6, -0.8, 0.0), DVec3::new(1.0, 2.0, -2.0) / 3.0] {
                let p = dir * r;
                let back = stereographic(inverse_stereographic(p).unwrap()).unwrap();
                assert!(((back - p) / r).length() <= 1e-12, "p → q → p at ‖p‖ = {r:e}: {p} → {back}");
            }
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(100_000))]
        #[test]
        fn agrees_with_the_definition(q in unit4()) {
            prop_assume!(1.0 + q.w > 1e-3);
            let p = stereographic(q).unwrap();
            let definition = DVec3::new(q.x, q.y, q.z) / (1.0 + q.w);
            prop_assert!(p.abs_diff_eq(definition, 1e-12 * (1.0 + definition.length())), "{p} vs v/(1+w) = {definition}");
            let back = inverse_stereographic(p).unwrap();
            prop_assert!(back.abs_diff_eq(q, 1e-12), "round trip q → p → q: {q} → {back}");
        }
    }

    proptest! {
        #[test]
        fn points_round_trip(c in prop::array::uniform3(-100.0f64..100.0)) {
            let p = DVec3::from_array(c);
            let q = inverse_stereographic(p).unwrap();
            prop_assert!((q.length() - 1.0).abs() < 1e-15, "a unit quaternion: {q}");
            let back = stereographic(q).unwrap();
            prop_assert!(back.abs_diff_eq(p, 1e-12 * (1.0 + p.length())), "round trip p → q → p: {p} → {back}");
        }
    }
}
