//! Property tests of `quatlab::quat` (algebra, rotating vectors, axis–angle, matrices, the
//! rotation angle between two rotations), each checked against the independent reference in
//! `common` (a hand-written Hamilton product, inverse and sandwich, a matrix built from the
//! rotated basis vectors).

mod common;

use common::*;
use glam::{DMat4, DQuat, DVec3};
use proptest::prelude::*;
use quatlab::quat;
use quatlab::ErrorCode;
use std::f64::consts::{FRAC_PI_2, PI};

// ---------------------------------------------------------------------------------------
// quat: algebra.

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn mul_is_the_hand_written_hamilton_product(p in any_quat(), q in any_quat()) {
        let got = arr(quat::mul(dq(p), dq(q)).expect("finite product"));
        let want = hamilton(p, q);
        let scale = 1.0 + norm4(p) * norm4(q);
        prop_assert!(
            max_diff(&got, &want) <= TOL * scale,
            "mul(p, q) = {got:?} but (ss′ − v·v′, v×v′ + sv′ + s′v) = {want:?}"
        );
    }

    #[test]
    fn norm_is_multiplicative(p in any_quat(), q in any_quat()) {
        let pq = quat::mul(dq(p), dq(q)).expect("finite product");
        let (n, np, nq) = (quat::norm(pq), quat::norm(dq(p)), quat::norm(dq(q)));
        prop_assert!(
            (n - np * nq).abs() <= TOL * (1.0 + np * nq),
            "‖pq‖ = {n} but ‖p‖‖q‖ = {}",
            np * nq
        );
        prop_assert!(
            (np - norm4(p)).abs() <= TOL * (1.0 + np),
            "norm {np} vs √(s² + v·v) {}",
            norm4(p)
        );
        prop_assert!(
            (quat::norm_squared(dq(p)) - norm4(p).powi(2)).abs() <= TOL * (1.0 + np * np),
            "norm_squared is ‖q‖²"
        );
    }

    #[test]
    fn inverse_is_a_two_sided_inverse(q in nonzero_quat()) {
        let qi = quat::inverse(dq(q)).expect("non-zero q has an inverse");
        let right = arr(quat::mul(dq(q), qi).expect("finite"));
        let left = arr(quat::mul(qi, dq(q)).expect("finite"));
        prop_assert!(
            max_diff(&right, &[1.0, 0.0, 0.0, 0.0]) <= 1e-10,
            "q q⁻¹ = {right:?}, not 1"
        );
        prop_assert!(
            max_diff(&left, &[1.0, 0.0, 0.0, 0.0]) <= 1e-10,
            "q⁻¹ q = {left:?}, not 1"
        );
        prop_assert!(
            max_diff(&arr(qi), &inv(q)) <= 1e-10 * (1.0 + norm4(inv(q))),
            "q⁻¹ = q*/‖q‖²"
        );
    }

    #[test]
    fn conjugate_of_product_is_reversed_product_of_conjugates(p in any_quat(), q in any_quat()) {
        let lhs = arr(quat::conjugate(quat::mul(dq(p), dq(q)).expect("finite")));
        let rhs = arr(quat::mul(quat::conjugate(dq(q)), quat::conjugate(dq(p))).expect("finite"));
        prop_assert!(
            max_diff(&lhs, &rhs) <= TOL * (1.0 + norm4(p) * norm4(q)),
            "(pq)* = {lhs:?} but q*p* = {rhs:?}"
        );
        prop_assert_eq!(
            arr(quat::conjugate(dq(p))),
            conj(p),
            "conjugate negates the vector part"
        );
    }

    #[test]
    fn add_sub_scale_dot_are_component_wise(p in any_quat(), q in any_quat(), k in comp()) {
        let sum = arr(quat::add(dq(p), dq(q)).expect("finite"));
        let diff = arr(quat::sub(dq(p), dq(q)).expect("finite"));
        let scaled = arr(quat::scale(dq(p), k).expect("finite"));
        for i in 0..4 {
            prop_assert_eq!(sum[i], p[i] + q[i], "add component {}", i);
            prop_assert_eq!(diff[i], p[i] - q[i], "sub component {}", i);
            prop_assert_eq!(scaled[i], p[i] * k, "scale component {}", i);
        }
        let d = p[0] * q[0] + p[1] * q[1] + p[2] * q[2] + p[3] * q[3];
        prop_assert!(
            (quat::dot(dq(p), dq(q)) - d).abs() <= TOL * (1.0 + norm4(p) * norm4(q)),
            "dot is the 4D dot"
        );
    }

    #[test]
    fn normalize_gives_a_unit_quaternion_along_q(q in nonzero_quat(), k in scale_factor()) {
        let n = arr(quat::normalize(dq(q)).expect("non-zero"));
        prop_assert!(
            (norm4(n) - 1.0).abs() <= TOL,
            "‖normalize(q)‖ = {}",
            norm4(n)
        );
        prop_assert!(
            max_diff(&n, &unit(q)) <= TOL,
            "normalize(q) = {n:?} vs q/‖q‖ = {:?}",
            unit(q)
        );
        prop_assert!(
            quat::is_unit(dq(n), quat::UNIT_TOLERANCE),
            "is_unit(normalize(q))"
        );
        let scaled = quat::scale(dq(q), k * 3.0).expect("finite");
        prop_assert!(
            !quat::is_unit(scaled, quat::UNIT_TOLERANCE)
                || (norm4(arr(scaled)) - 1.0).abs() <= 1e-9,
            "is_unit only when ‖q‖ ≈ 1"
        );
    }
}

// ---------------------------------------------------------------------------------------
// quat: rotation of vectors.

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn rotate_preserves_length(q in nonzero_quat(), v in vec3()) {
        let r = v3(quat::rotate(dq(q), DVec3::from_array(v)).expect("rotation"));
        prop_assert!(
            (len3(r) - len3(v)).abs() <= TOL * (1.0 + len3(v)),
            "|rotate(q, v)| = {} but |v| = {}",
            len3(r),
            len3(v)
        );
    }

    #[test]
    fn rotate_is_the_literal_sandwich_q_p_q_inverse(q in nonzero_quat(), v in vec3()) {
        let r = v3(quat::rotate(dq(q), DVec3::from_array(v)).expect("rotation"));
        let s = sandwich(q, v);
        let tol = 1e-10 * (1.0 + len3(v));
        prop_assert!(
            s[0].abs() <= tol,
            "real part of q (0, v) q⁻¹ is {}, not 0",
            s[0]
        );
        prop_assert!(
            max_diff(&r, &s[1..]) <= tol,
            "rotate = {r:?} but q (0, v) q⁻¹ = {s:?}"
        );
    }

    #[test]
    fn rotate_equals_the_matrix_route(q in nonzero_quat(), v in vec3()) {
        let r = v3(quat::rotate(dq(q), DVec3::from_array(v)).expect("rotation"));
        let m = quat::to_matrix4(dq(q)).expect("matrix");
        let mv = apply(&m, v);
        prop_assert!(
            max_diff(&r, &mv) <= 1e-10 * (1.0 + len3(v)),
            "rotate = {r:?} but to_matrix4 · v = {mv:?}"
        );
    }

    #[test]
    fn rotate_ignores_the_scale_and_sign_of_q(
        q in nonzero_quat(),
        v in vec3(),
        k in scale_factor(),
    ) {
        let r = quat::rotate(dq(q), DVec3::from_array(v)).expect("rotation");
        let rk = quat::rotate(dq(q) * k, DVec3::from_array(v)).expect("rotation");
        let rn = quat::rotate(-dq(q), DVec3::from_array(v)).expect("rotation");
        let tol = 1e-10 * (1.0 + len3(v));
        prop_assert!(
            max_diff(&v3(r), &v3(rk)) <= tol,
            "rotate(k q, v) = {rk} differs from rotate(q, v) = {r} (k = {k})"
        );
        prop_assert!(
            max_diff(&v3(r), &v3(rn)) <= tol,
            "rotate(−q, v) = {rn} differs from rotate(q, v) = {r}"
        );
    }

    #[test]
    fn rotate_of_a_product_applies_the_right_factor_first(
        a in nonzero_quat(),
        b in nonzero_quat(),
        v in vec3(),
    ) {
        let v = DVec3::from_array(v);
        let ab = quat::mul(dq(a), dq(b)).expect("finite");
        let lhs = quat::rotate(ab, v).expect("rotation");
        let rhs = quat::rotate(dq(a), quat::rotate(dq(b), v).expect("rotation")).expect("rotation");
        prop_assert!(
            max_diff(&v3(lhs), &v3(rhs)) <= 1e-10 * (1.0 + v.length()),
            "rotate(ab, v) = {lhs} but rotate(a, rotate(b, v)) = {rhs}"
        );
    }
}

// ---------------------------------------------------------------------------------------
// quat: axis–angle and matrices.

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn from_axis_angle_is_cos_half_sin_half_unit_axis(
        axis in nonzero_vec3(),
        angle in -10.0..10.0f64,
    ) {
        let q = arr(quat::from_axis_angle(DVec3::from_array(axis), angle).expect("valid axis"));
        let n = len3(axis);
        let (s, c) = ((angle / 2.0).sin(), (angle / 2.0).cos());
        let want = [c, s * axis[0] / n, s * axis[1] / n, s * axis[2] / n];
        prop_assert!(
            max_diff(&q, &want) <= TOL,
            "from_axis_angle = {q:?}, (cos θ/2, sin θ/2 n̂) = {want:?}"
        );
        let g = arr(DQuat::from_axis_angle(
            DVec3::from_array(axis).normalize(),
            angle,
        ));
        prop_assert!(
            max_diff(&q, &g) <= TOL,
            "from_axis_angle = {q:?} but glam's = {g:?}"
        );
        prop_assert!(
            (norm4(q) - 1.0).abs() <= TOL,
            "a unit quaternion, even for a non-unit axis"
        );
        let u = v3(quat::unit_axis(DVec3::from_array(axis)).expect("non-zero"));
        prop_assert!(
            (len3(u) - 1.0).abs() <= TOL && max_diff(&u, &axis.map(|x| x / n)) <= TOL,
            "unit_axis is axis/|axis|"
        );
    }

    #[test]
    fn axis_angle_round_trip(axis in nonzero_vec3(), angle in -10.0..10.0f64, k in scale_factor()) {
        let q = quat::from_axis_angle(DVec3::from_array(axis), angle).expect("valid axis");
        let (n, theta) = quat::to_axis_angle(q * k).expect("non-zero");
        prop_assert!((0.0..=PI).contains(&theta), "angle {theta} outside [0, π]");
        prop_assert!((n.length() - 1.0).abs() <= TOL, "axis {n} is not unit");
        let back = quat::from_axis_angle(n, theta).expect("unit axis");
        prop_assert!(
            rot_dist(arr(back), arr(q)) <= 1e-10,
            "from_axis_angle(to_axis_angle(q)) = {back} is not the rotation q = {q}"
        );
    }

    #[test]
    fn to_matrix4_is_a_rotation_matching_the_rotated_basis(q in nonzero_quat()) {
        let m = quat::to_matrix4(dq(q)).expect("matrix");
        let b = basis_matrix(q);
        prop_assert!(
            max_diff(&m, &b) <= 1e-10,
            "to_matrix4 = {m:?} but the rotated basis gives {b:?}"
        );
        let g = DMat4::from_quat(dq(unit(q))).to_cols_array();
        prop_assert!(
            max_diff(&m, &g) <= 1e-12,
            "to_matrix4 = {m:?} but glam's DMat4::from_quat = {g:?}"
        );
        for i in 0..3 {
            for j in 0..3 {
                let d: f64 = (0..3).map(|r| m[i * 4 + r] * m[j * 4 + r]).sum();
                let want = if i == j { 1.0 } else { 0.0 };
                prop_assert!(
                    (d - want).abs() <= 1e-12,
                    "column {i} · column {j} = {d}, not {want}"
                );
            }
        }
        prop_assert!((det3(&m) - 1.0).abs() <= 1e-12, "det = {}, not 1", det3(&m));
        prop_assert_eq!(
            [m[3], m[7], m[11], m[12], m[13], m[14], m[15]],
            [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
            "no translation, last row (0, 0, 0, 1)"
        );
    }

    #[test]
    fn from_matrix4_inverts_to_matrix4(
        q in prop_oneof![nonzero_quat().prop_map(unit), near_half_turn()],
    ) {
        let m = quat::to_matrix4(dq(q)).expect("matrix");
        let back = quat::from_matrix4(&m).expect("a rotation matrix");
        prop_assert!(
            rot_dist(arr(back), q) <= 1e-12,
            "from_matrix4(to_matrix4(q)) = {back} is not q = {q:?}"
        );
        prop_assert!(
            back.w >= 0.0 && (back.length() - 1.0).abs() <= TOL,
            "unit with w ≥ 0: {back}"
        );
    }

    #[test]
    fn from_matrix4_rejects_what_is_not_a_rotation(
        q in nonzero_quat(),
        s in prop_oneof![0.2..0.99f64, 1.01..5.0f64],
        shear in prop_oneof![-1.0..-0.01f64, 0.01..1.0f64],
        col in 0usize..3,
        row in 0usize..3,
        t in prop_oneof![-10.0..-1e-3f64, 1e-3..10.0f64],
        bad in 0usize..16,
    ) {
        let m = quat::to_matrix4(dq(q)).expect("matrix");
        let code = |m: [f64; 16]| quat::from_matrix4(&m).map_err(|e| e.code);

        let mut scaled = m;
        for c in 0..3 {
            for r in 0..3 {
                scaled[c * 4 + r] *= s;
            }
        }
        prop_assert_eq!(
            code(scaled),
            Err(ErrorCode::NotARotation),
            "uniform scale by {} accepted",
            s
        );

        // Shear: add a multiple of one column to another.
        let other = (col + 1 + row % 2) % 3;
        let mut sheared = m;
        for r in 0..3 {
            sheared[other * 4 + r] += shear * m[col * 4 + r];
        }
        prop_assert_eq!(
            code(sheared),
            Err(ErrorCode::NotARotation),
            "shear {} of column {} into {} accepted",
            shear,
            col,
            other
        );

        let mut reflected = m;
        for r in 0..3 {
            reflected[col * 4 + r] = -reflected[col * 4 + r];
        }
        prop_assert!(det3(&reflected) < 0.0);
        prop_assert_eq!(
            code(reflected),
            Err(ErrorCode::NotARotation),
            "reflection (det −1) accepted"
        );

        let mut translated = m;
        translated[12 + row] = t;
        prop_assert_eq!(
            code(translated),
            Err(ErrorCode::NotARotation),
            "translation {} accepted",
            t
        );

        for special in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let mut nan = m;
            nan[bad] = special;
            prop_assert_eq!(
                code(nan),
                Err(ErrorCode::NotFinite),
                "{} at element {} not NotFinite",
                special,
                bad
            );
        }
    }
}

// ---------------------------------------------------------------------------------------
// The angle between two rotations, against the angle of the turn b a⁻¹ (hand-written
// product and inverse, angle read off its real part).

/// The angle of the unit turn t, in [0, π], from cos(θ/2) = |w| (second route: acos).
fn turn_angle(t: Q) -> f64 {
    2.0 * unit(t)[0].abs().min(1.0).acos()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(500))]

    #[test]
    fn rotation_angle_between_is_the_angle_of_the_turn_from_a_to_b(a in nonzero_quat(), b in nonzero_quat()) {
        let angle = quat::rotation_angle_between(dq(a), dq(b)).unwrap();
        let expected = turn_angle(hamilton(b, inv(a)));
        // acos loses digits near 0 and π: compare at the precision it keeps there.
        prop_assert!((angle - expected).abs() < 1e-6, "{angle} vs {expected} for {a:?}, {b:?}");
        prop_assert!((0.0..=PI).contains(&angle), "{angle} in [0, π]");
        let back = quat::rotation_angle_between(dq(b), dq(a)).unwrap();
        prop_assert!((angle - back).abs() < 1e-12, "symmetric: {angle} vs {back}");
    }
}

#[test]
fn rotation_angle_between_named_cases() {
    let z = |deg: f64| quat::from_axis_angle(DVec3::Z, deg.to_radians()).unwrap();
    let close = |a: f64, b: f64| (a - b).abs() < 1e-12;
    assert!(close(quat::rotation_angle_between(DQuat::IDENTITY, z(90.0)).unwrap(), FRAC_PI_2), "identity to 90° about z");
    assert!(close(quat::rotation_angle_between(DQuat::IDENTITY, z(270.0)).unwrap(), FRAC_PI_2), "270° is 90° the other way");
    assert!(close(quat::rotation_angle_between(z(10.0), z(190.0)).unwrap(), PI), "a half turn apart");
    assert_eq!(quat::rotation_angle_between(z(30.0), -z(30.0)).unwrap(), 0.0, "q and −q are the same rotation");
    assert!(close(quat::rotation_angle_between(z(90.0) * 3.0, z(0.0) * 0.5).unwrap(), FRAC_PI_2), "non-unit inputs are normalized");
    // Near 0, where 2·acos(|a·b|) would give 0 or 2e-8 instead.
    let tiny = quat::rotation_angle_between(DQuat::IDENTITY, quat::from_axis_angle(DVec3::X, 1e-10).unwrap()).unwrap();
    assert!((tiny - 1e-10).abs() < 1e-22, "1e-10 rad apart: {tiny}");
    assert_eq!(quat::rotation_angle_between(DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0), DQuat::IDENTITY).unwrap_err().code, ErrorCode::ZeroQuaternion);
    assert_eq!(quat::rotation_angle_between(DQuat::IDENTITY, DQuat::from_xyzw(f64::NAN, 0.0, 0.0, 1.0)).unwrap_err().code, ErrorCode::NotFinite);
}
