//! `quatlab::quat` and `quatlab::euler` on arbitrary f64 inputs (NaN, ±∞, subnormal, huge):
//! no panics, and every Ok result sane; then the named regressions those properties found.

mod common;

use common::*;
use glam::{DQuat, DVec3};
use proptest::prelude::*;
use quatlab::euler::{from_euler, to_euler};
use quatlab::quat;
use quatlab::ErrorCode;
use std::f64::consts::PI;

// ---------------------------------------------------------------------------------------
// No panics, and sane results, on arbitrary f64 inputs.

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn quat_functions_never_panic_and_ok_results_are_sane(
        p in wild_quat(),
        q in wild_quat(),
        v in wild_vec(),
        k in wild(),
        m in prop::array::uniform16(wild()),
    ) {
        let _ = (
            quat::show(p),
            quat::show_vec(v),
            quat::norm(p),
            quat::norm_squared(p),
            quat::dot(p, q),
        );
        let _ = (quat::is_unit(p, k), quat::conjugate(p));
        let _ = (
            quat::finite("p", p),
            quat::finite_vec("v", v),
            quat::finite_scalar("k", k),
        );
        let _ = quat::from_wxyz(p.w, p.x, p.y, p.z);
        let results = [
            quat::add(p, q),
            quat::sub(p, q),
            quat::scale(p, k),
            quat::mul(p, q),
            quat::inverse(p),
        ];
        for r in results.into_iter().flatten() {
            prop_assert!(r.is_finite(), "an Ok result is finite: {r}");
        }
        if let Ok(n) = quat::normalize(p) {
            prop_assert!(
                (n.length() - 1.0).abs() <= 1e-12,
                "normalize({p}) = {n} is not unit"
            );
        }
        if let Ok(u) = quat::unit_axis(v) {
            prop_assert!(
                (u.length() - 1.0).abs() <= 1e-12,
                "unit_axis({v}) = {u} is not unit"
            );
        }
        if let Ok(r) = quat::from_axis_angle(v, k) {
            prop_assert!(
                (r.length() - 1.0).abs() <= 1e-12,
                "from_axis_angle({v}, {k}) = {r} is not unit"
            );
        }
        if let Ok((n, theta)) = quat::to_axis_angle(p) {
            prop_assert!(
                (n.length() - 1.0).abs() <= 1e-12 && (0.0..=PI).contains(&theta),
                "to_axis_angle({p}) = ({n}, {theta})"
            );
        }
        if let Ok(r) = quat::rotate(p, v) {
            prop_assert!(r.is_finite(), "rotate({p}, {v}) = {r}");
            if v.length().is_normal() && v.length() > 1e-290 {
                prop_assert!(
                    (r.length() / v.length() - 1.0).abs() <= 1e-9,
                    "rotate({p}, {v}) = {r} changed the length"
                );
            }
        }
        if let Ok(mat) = quat::to_matrix4(p) {
            prop_assert!(
                mat.iter().all(|x| x.is_finite()) && (det3(&mat) - 1.0).abs() <= 1e-9,
                "to_matrix4({p}) = {mat:?}"
            );
        }
        if let Ok(r) = quat::from_matrix4(&m) {
            prop_assert!((r.length() - 1.0).abs() <= 1e-9, "from_matrix4 gave {r}");
        }
        let _ = quat::same_rotation(p, q, k);
    }

    #[test]
    fn euler_functions_never_panic_and_ok_results_are_sane(
        order in order(),
        frame in frame(),
        p in wild_quat(),
        angles in [wild(), wild(), wild()],
    ) {
        match from_euler(angles, order, frame) {
            Ok(q) => prop_assert!(
                angles.iter().all(|t| t.is_finite()) && (q.length() - 1.0).abs() <= 1e-12,
                "from_euler({angles:?}) = {q}"
            ),
            Err(e) => prop_assert!(
                e.code == ErrorCode::NotFinite && angles.iter().any(|t| !t.is_finite()),
                "{e}"
            ),
        }
        match to_euler(p, order, frame) {
            Ok(t) => {
                prop_assert!(
                    in_range(order, t),
                    "to_euler({p}) = {t:?} (NaN or out of range)"
                );
                let back = from_euler(t, order, frame).expect("finite angles");
                prop_assert!(
                    quat::same_rotation(back, p, 1e-6) == Ok(true),
                    "from_euler(to_euler({p})) = {back}"
                );
            }
            Err(e) => prop_assert!(
                matches!(e.code, ErrorCode::NotFinite | ErrorCode::ZeroQuaternion),
                "{e}"
            ),
        }
    }
}

// Named regressions found by the properties above.

#[test]
fn normalize_of_huge_and_subnormal_quaternions_is_unit() {
    for q in [
        DQuat::from_xyzw(f64::MAX, f64::MAX, f64::MAX, f64::MAX),
        DQuat::from_xyzw(1e308, -1e308, 0.0, 0.0),
        DQuat::from_xyzw(5e-324, 1e-323, 0.0, 0.0),
        DQuat::from_xyzw(0.0, 0.0, 0.0, 5e-324),
    ] {
        let n = quat::normalize(q).expect("non-zero and finite");
        assert!(
            (n.length() - 1.0).abs() <= 1e-12,
            "normalize({q}) = {n} is not unit"
        );
        let v = quat::rotate(q, DVec3::X).expect("rotation");
        assert!(
            (v.length() - 1.0).abs() <= 1e-12,
            "rotate({q}, x) = {v} scales"
        );
    }
    let big = quat::from_axis_angle(DVec3::new(f64::MAX, f64::MAX, 0.0), 1.0).expect("axis");
    assert!(
        (big.length() - 1.0).abs() <= 1e-12,
        "huge axis gives unit q: {big}"
    );
    let tiny = quat::from_axis_angle(DVec3::new(5e-324, 5e-324, 0.0), 1.0).expect("axis");
    assert!(
        (tiny.length() - 1.0).abs() <= 1e-12,
        "subnormal axis gives unit q: {tiny}"
    );
}

#[test]
fn to_axis_angle_of_a_tiny_vector_part_has_a_unit_axis() {
    // ‖v‖ ≈ 5.5e-158 after normalizing: v·v underflows, hypot does not.
    let q = DQuat::from_xyzw(5e-324, 0.0, 5.533360000960126e142, 1e300);
    let (axis, angle) = quat::to_axis_angle(q).expect("non-zero");
    assert!(
        (axis.length() - 1.0).abs() <= 1e-12,
        "axis {axis} is not unit"
    );
    assert!(
        (angle - 2.0 * 5.533360000960126e-158).abs() <= 1e-170,
        "angle {angle}"
    );
    // A subnormal vector part: dividing by its (subnormal) length gave a non-unit axis.
    let q = DQuat::from_xyzw(5e-324, 5e-324, 0.0, -1.0535113995054322);
    let (axis, angle) = quat::to_axis_angle(q).expect("non-zero");
    assert!(
        (axis.length() - 1.0).abs() <= 1e-12,
        "axis {axis} is not unit"
    );
    assert!((0.0..=1e-300).contains(&angle), "angle {angle}");
}

#[test]
fn inverse_of_tiny_and_huge_quaternions() {
    // ‖q‖² under- or overflows here, the inverse itself does not.
    for (q, expected) in [
        (DQuat::from_xyzw(0.0, 0.0, 0.0, 1e-200), DQuat::from_xyzw(0.0, 0.0, 0.0, 1e200)),
        (DQuat::from_xyzw(1e-200, 0.0, 0.0, 1e-200), DQuat::from_xyzw(-0.5e200, 0.0, 0.0, 0.5e200)),
        (DQuat::from_xyzw(0.0, 3e200, 0.0, 4e200), DQuat::from_xyzw(0.0, -3e-201 / 25.0 * 10.0, 0.0, 4e-201 / 25.0 * 10.0)),
    ] {
        let inverse = quat::inverse(q).unwrap_or_else(|e| panic!("{q}: {e}"));
        // Component by component, relative to the largest (a length would overflow here).
        let scale = expected.to_array().iter().fold(0.0f64, |m, c| m.max(c.abs()));
        let worst = (0..4).map(|i| ((inverse.to_array()[i] - expected.to_array()[i]) / scale).abs()).fold(0.0, f64::max);
        assert!(worst < 1e-15, "inverse of {q} is {inverse}, expected {expected}");
    }
    // An inverse beyond f64 is an error, not ∞.
    let e = quat::inverse(DQuat::from_xyzw(0.0, 0.0, 0.0, 1e-320)).unwrap_err();
    assert_eq!(e.code, ErrorCode::NotFinite, "{e}");
}
