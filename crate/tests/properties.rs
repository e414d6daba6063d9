//! Property tests of `quatlab::quat` and `quatlab::euler`, each checked against an
//! independent implementation written here (plain `[f64; 4]` arrays in w, x, y, z order,
//! a hand-written Hamilton product, a matrix built from the rotated basis vectors) or
//! against glam's own functions (`DQuat::from_euler`/`to_euler` with `EulerRot`, Shoemake's
//! method, independent of the Bernardes–Viollet method in `euler.rs`).

use glam::{DMat4, DQuat, DVec3, EulerRot};
use proptest::prelude::*;
use quatlab::euler::{from_euler, to_euler, EulerOrder, Frame, GIMBAL_LOCK_TOLERANCE};
use quatlab::quat;
use quatlab::ErrorCode;
use std::f64::consts::{FRAC_PI_2, PI, TAU};

// ---------------------------------------------------------------------------------------
// The independent reference: quaternions as [w, x, y, z].

type Q = [f64; 4];
type V = [f64; 3];

fn arr(q: DQuat) -> Q {
    [q.w, q.x, q.y, q.z]
}

fn dq(q: Q) -> DQuat {
    DQuat::from_xyzw(q[1], q[2], q[3], q[0])
}

fn dot3(a: V, b: V) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: V, b: V) -> V {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// qq′ = (ss′ − v·v′, v×v′ + sv′ + s′v).
fn hamilton(p: Q, q: Q) -> Q {
    let (s, v) = (p[0], [p[1], p[2], p[3]]);
    let (t, u) = (q[0], [q[1], q[2], q[3]]);
    let c = cross(v, u);
    [
        s * t - dot3(v, u),
        c[0] + s * u[0] + t * v[0],
        c[1] + s * u[1] + t * v[1],
        c[2] + s * u[2] + t * v[2],
    ]
}

fn conj(q: Q) -> Q {
    [q[0], -q[1], -q[2], -q[3]]
}

fn norm4(q: Q) -> f64 {
    (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt()
}

fn inv(q: Q) -> Q {
    let n2 = norm4(q).powi(2);
    let c = conj(q);
    [c[0] / n2, c[1] / n2, c[2] / n2, c[3] / n2]
}

fn unit(q: Q) -> Q {
    let n = norm4(q);
    [q[0] / n, q[1] / n, q[2] / n, q[3] / n]
}

fn neg(q: Q) -> Q {
    [-q[0], -q[1], -q[2], -q[3]]
}

/// The literal q (0, v) q⁻¹, returning the whole quaternion (its real part should be 0).
fn sandwich(q: Q, v: V) -> Q {
    hamilton(hamilton(q, [0.0, v[0], v[1], v[2]]), inv(q))
}

/// The rotation matrix, column-major, whose columns are the rotated basis vectors.
fn basis_matrix(q: Q) -> [f64; 16] {
    let mut m = [0.0; 16];
    for (c, e) in [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
        .into_iter()
        .enumerate()
    {
        let r = sandwich(q, e);
        m[c * 4] = r[1];
        m[c * 4 + 1] = r[2];
        m[c * 4 + 2] = r[3];
    }
    m[15] = 1.0;
    m
}

/// Applies a column-major 4×4 matrix to the point v (w = 1).
fn apply(m: &[f64; 16], v: V) -> V {
    let mut r = [0.0; 3];
    for (row, out) in r.iter_mut().enumerate() {
        *out = m[row] * v[0] + m[4 + row] * v[1] + m[8 + row] * v[2] + m[12 + row];
    }
    r
}

fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).fold(0.0, |m, (x, y)| m.max((x - y).abs()))
}

fn len3(v: V) -> f64 {
    dot3(v, v).sqrt()
}

/// Distance between two rotations: min over the sign of ‖â − b̂‖∞ (q and −q are the same).
fn rot_dist(a: Q, b: Q) -> f64 {
    let (a, b) = (unit(a), unit(b));
    max_diff(&a, &b).min(max_diff(&a, &neg(b)))
}

fn v3(v: DVec3) -> V {
    [v.x, v.y, v.z]
}

/// |a − b| modulo 2π.
fn angle_dist(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(TAU);
    d.min(TAU - d)
}

fn det3(m: &[f64; 16]) -> f64 {
    let c = |col: usize, row: usize| m[col * 4 + row];
    c(0, 0) * (c(1, 1) * c(2, 2) - c(2, 1) * c(1, 2))
        - c(1, 0) * (c(0, 1) * c(2, 2) - c(2, 1) * c(0, 2))
        + c(2, 0) * (c(0, 1) * c(1, 2) - c(1, 1) * c(0, 2))
}

fn glam_rot(order: EulerOrder, frame: Frame) -> EulerRot {
    use EulerOrder as O;
    use Frame::{Extrinsic as Ex, Intrinsic as In};
    match (order, frame) {
        (O::XYZ, In) => EulerRot::XYZ,
        (O::XZY, In) => EulerRot::XZY,
        (O::YXZ, In) => EulerRot::YXZ,
        (O::YZX, In) => EulerRot::YZX,
        (O::ZXY, In) => EulerRot::ZXY,
        (O::ZYX, In) => EulerRot::ZYX,
        (O::XYX, In) => EulerRot::XYX,
        (O::XZX, In) => EulerRot::XZX,
        (O::YXY, In) => EulerRot::YXY,
        (O::YZY, In) => EulerRot::YZY,
        (O::ZXZ, In) => EulerRot::ZXZ,
        (O::ZYZ, In) => EulerRot::ZYZ,
        (O::XYZ, Ex) => EulerRot::XYZEx,
        (O::XZY, Ex) => EulerRot::XZYEx,
        (O::YXZ, Ex) => EulerRot::YXZEx,
        (O::YZX, Ex) => EulerRot::YZXEx,
        (O::ZXY, Ex) => EulerRot::ZXYEx,
        (O::ZYX, Ex) => EulerRot::ZYXEx,
        (O::XYX, Ex) => EulerRot::XYXEx,
        (O::XZX, Ex) => EulerRot::XZXEx,
        (O::YXY, Ex) => EulerRot::YXYEx,
        (O::YZY, Ex) => EulerRot::YZYEx,
        (O::ZXZ, Ex) => EulerRot::ZXZEx,
        (O::ZYZ, Ex) => EulerRot::ZYZEx,
    }
}

fn reversed(order: EulerOrder) -> EulerOrder {
    let name: String = order.name().chars().rev().collect();
    EulerOrder::parse(&name).expect("the reverse of an order is an order")
}

/// How far the middle angle is from gimbal lock (an end of its documented range).
fn lock_margin(order: EulerOrder, middle: f64) -> f64 {
    if order.is_proper() {
        middle.min(PI - middle)
    } else {
        FRAC_PI_2 - middle.abs()
    }
}

fn in_range(order: EulerOrder, [a, b, c]: [f64; 3]) -> bool {
    let outer = |t: f64| t > -PI && t <= PI;
    let middle = if order.is_proper() {
        (0.0..=PI).contains(&b)
    } else {
        (-FRAC_PI_2..=FRAC_PI_2).contains(&b)
    };
    outer(a) && outer(c) && middle
}

// ---------------------------------------------------------------------------------------
// Strategies.

fn comp() -> impl Strategy<Value = f64> {
    -10.0..10.0f64
}

fn any_quat() -> impl Strategy<Value = Q> {
    [comp(), comp(), comp(), comp()]
}

/// Non-zero quaternions with a norm bounded away from 0, so relative tolerances make sense.
fn nonzero_quat() -> impl Strategy<Value = Q> {
    any_quat().prop_filter("norm ≥ 0.01", |q| norm4(*q) >= 0.01)
}

fn vec3() -> impl Strategy<Value = V> {
    [comp(), comp(), comp()]
}

fn nonzero_vec3() -> impl Strategy<Value = V> {
    vec3().prop_filter("length ≥ 0.01", |v| len3(*v) >= 0.01)
}

/// An angle in (−π, π].
fn angle() -> impl Strategy<Value = f64> {
    (-PI..=PI).prop_map(|a| if a <= -PI { PI } else { a })
}

fn order() -> impl Strategy<Value = EulerOrder> {
    prop::sample::select(EulerOrder::ALL.to_vec())
}

fn frame() -> impl Strategy<Value = Frame> {
    prop::sample::select(Frame::ALL.to_vec())
}

/// What from_euler reads: an order, a frame and three angles.
fn euler_input() -> impl Strategy<Value = (EulerOrder, Frame, [f64; 3])> {
    (order(), frame(), [angle(), angle(), angle()])
}

/// A non-zero scale factor k with |k| in [1e-3, 1e3].
fn scale_factor() -> impl Strategy<Value = f64> {
    (-3.0..3.0f64, any::<bool>())
        .prop_map(|(e, neg)| if neg { -(10f64.powf(e)) } else { 10f64.powf(e) })
}

/// A rotation close to 180° (w ≈ 0, including exactly 0).
fn near_half_turn() -> impl Strategy<Value = Q> {
    (
        prop_oneof![Just(0.0), -1e-3..1e-3f64, -1e-9..1e-9f64],
        nonzero_vec3(),
    )
        .prop_map(|(w, v)| unit([w * len3(v), v[0], v[1], v[2]]))
}

/// Any f64, with the awkward ones (NaN, ±∞, huge, subnormal, ±0) well represented.
fn wild() -> impl Strategy<Value = f64> {
    prop_oneof![
        any::<f64>(),
        comp(),
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
        Just(1e300),
        Just(-1e300),
        Just(f64::MAX),
        Just(-f64::MAX),
        Just(5e-324),
        Just(-5e-324),
        Just(f64::MIN_POSITIVE / 3.0),
        Just(1e-300),
        Just(0.0),
        Just(-0.0),
    ]
}

fn wild_quat() -> impl Strategy<Value = DQuat> {
    [wild(), wild(), wild(), wild()].prop_map(dq)
}

fn wild_vec() -> impl Strategy<Value = DVec3> {
    [wild(), wild(), wild()].prop_map(|v| DVec3::new(v[0], v[1], v[2]))
}

const TOL: f64 = 1e-12;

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
// euler.

/// Angles (a, b, c) in the documented ranges for `order`, at least `margin` away from lock.
fn angles_away_from_lock(order: EulerOrder, a: f64, u: f64, c: f64, margin: f64) -> [f64; 3] {
    let b = if order.is_proper() {
        margin + u * (PI - 2.0 * margin)
    } else {
        -FRAC_PI_2 + margin + u * (PI - 2.0 * margin)
    };
    [a, b, c]
}

/// A middle angle at or near gimbal lock: an end of the range plus a tiny offset.
fn near_lock_middle(order: EulerOrder, high_end: bool, offset: f64) -> f64 {
    match (order.is_proper(), high_end) {
        (true, false) => offset.abs(),
        (true, true) => PI - offset.abs(),
        (false, false) => -FRAC_PI_2 + offset.abs(),
        (false, true) => FRAC_PI_2 - offset.abs(),
    }
}

fn lock_offset() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(0.0),
        Just(1e-15),
        Just(1e-12),
        Just(GIMBAL_LOCK_TOLERANCE / 2.0),
        Just(GIMBAL_LOCK_TOLERANCE),
        Just(GIMBAL_LOCK_TOLERANCE * 1.01),
        Just(2.0 * GIMBAL_LOCK_TOLERANCE),
        0.0..1e-6f64,
        0.0..1e-3f64,
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn from_euler_matches_glam_euler_rot((order, frame, [a, b, c]) in euler_input()) {
        let q = from_euler([a, b, c], order, frame).expect("finite angles");
        let g = DQuat::from_euler(glam_rot(order, frame), a, b, c);
        prop_assert!(
            rot_dist(arr(q), arr(g)) <= 1e-12,
            "from_euler({:?}, {} {}) = {} but glam's {:?} gives {}",
            [a, b, c],
            order.name(),
            frame.name(),
            q,
            glam_rot(order, frame),
            g
        );
        prop_assert!((q.length() - 1.0).abs() <= TOL, "unit result");
    }

    #[test]
    fn from_euler_is_the_product_of_axis_rotations((order, frame, [a, b, c]) in euler_input()) {
        let q = from_euler([a, b, c], order, frame).expect("finite angles");
        let axis = |ch: char| match ch {
            'X' => [1.0, 0.0, 0.0],
            'Y' => [0.0, 1.0, 0.0],
            _ => [0.0, 0.0, 1.0],
        };
        let letters: Vec<char> = order.name().chars().collect();
        let e = |i: usize, t: f64| {
            let n = axis(letters[i]);
            let s = (t / 2.0).sin();
            [(t / 2.0).cos(), s * n[0], s * n[1], s * n[2]]
        };
        let (qa, qb, qc) = (e(0, a), e(1, b), e(2, c));
        let want = match frame {
            Frame::Intrinsic => hamilton(hamilton(qa, qb), qc),
            Frame::Extrinsic => hamilton(hamilton(qc, qb), qa),
        };
        prop_assert!(
            max_diff(&arr(q), &want) <= TOL,
            "{} {}: {q} vs the hand product {want:?}",
            order.name(),
            frame.name()
        );
    }

    #[test]
    fn to_euler_of_from_euler_gives_back_the_angles(
        order in order(),
        frame in frame(),
        a in angle(),
        u in 0.0..=1.0f64,
        c in angle(),
    ) {
        let angles = angles_away_from_lock(order, a, u, c, 1e-3);
        let q = from_euler(angles, order, frame).expect("finite");
        let got = to_euler(q, order, frame).expect("unit q");
        prop_assert!(
            in_range(order, got),
            "{} {}: {got:?} outside the documented ranges",
            order.name(),
            frame.name()
        );
        prop_assert!(
            (got[1] - angles[1]).abs() <= 1e-9,
            "middle angle {} vs {}",
            got[1],
            angles[1]
        );
        prop_assert!(
            angle_dist(got[0], angles[0]) <= 1e-9 && angle_dist(got[2], angles[2]) <= 1e-9,
            "{} {}: to_euler(from_euler({angles:?})) = {got:?}",
            order.name(),
            frame.name()
        );
    }

    #[test]
    fn from_euler_of_to_euler_is_the_same_rotation(
        order in order(),
        frame in frame(),
        q in nonzero_quat(),
        k in scale_factor(),
    ) {
        let angles = to_euler(dq(q) * k, order, frame).expect("non-zero q");
        prop_assert!(
            in_range(order, angles),
            "{} {}: {angles:?} outside the documented ranges",
            order.name(),
            frame.name()
        );
        let back = from_euler(angles, order, frame).expect("finite angles");
        prop_assert!(
            rot_dist(arr(back), q) <= 1e-12,
            "{} {}: from_euler({angles:?}) = {back} is not q = {q:?}",
            order.name(),
            frame.name()
        );
    }

    #[test]
    fn from_euler_of_to_euler_is_the_same_rotation_near_gimbal_lock(
        order in order(),
        frame in frame(),
        a in angle(),
        c in angle(),
        high_end in any::<bool>(),
        offset in lock_offset(),
        sign in prop_oneof![Just(1.0), Just(-1.0)],
    ) {
        let b = near_lock_middle(order, high_end, offset);
        let q = from_euler([a, b, c], order, frame).expect("finite");
        let angles = to_euler(q * sign, order, frame).expect("unit q");
        prop_assert!(angles.iter().all(|t| t.is_finite()), "no NaN: {angles:?}");
        prop_assert!(
            in_range(order, angles),
            "{} {}: {angles:?} outside the documented ranges",
            order.name(),
            frame.name()
        );
        if lock_margin(order, angles[1]) <= GIMBAL_LOCK_TOLERANCE {
            prop_assert_eq!(angles[2], 0.0, "at gimbal lock the third angle is 0");
        }
        let back = from_euler(angles, order, frame).expect("finite angles");
        prop_assert!(
            rot_dist(arr(back), arr(q)) <= 2.0 * GIMBAL_LOCK_TOLERANCE,
            "{} {} b = {b}: from_euler({angles:?}) = {back} is not q = {q} (distance {})",
            order.name(),
            frame.name(),
            rot_dist(arr(back), arr(q))
        );
        prop_assert!(
            (angles[1] - b).abs() <= 1e-7,
            "middle angle {} vs {}",
            angles[1],
            b
        );
    }

    #[test]
    fn to_euler_matches_glam_away_from_gimbal_lock(
        order in order(),
        frame in frame(),
        q in nonzero_quat(),
    ) {
        let ours = to_euler(dq(q), order, frame).expect("non-zero q");
        prop_assume!(lock_margin(order, ours[1]) > 1e-3);
        let (a, b, c) = dq(unit(q)).to_euler(glam_rot(order, frame));
        // glam's middle angle of a proper order can be negative: (a, b, c) and
        // (a + π, −b, c + π) are the same rotation, so bring it into [0, π] as ours is.
        let theirs = if order.is_proper() && b < 0.0 {
            [a + PI, -b, c + PI]
        } else {
            [a, b, c]
        };
        prop_assert!(
            rot_dist(arr(from_euler([a, b, c], order, frame).expect("finite")), q) <= 1e-12,
            "glam's to_euler round-trips through our from_euler"
        );
        prop_assert!(
            ours.iter()
                .zip(&theirs)
                .all(|(x, y)| angle_dist(*x, *y) <= 1e-9),
            "{} {}: to_euler = {ours:?} but glam's to_euler = {theirs:?}",
            order.name(),
            frame.name()
        );
    }

    #[test]
    fn extrinsic_abc_equals_intrinsic_cba_with_reversed_angles(
        order in order(),
        a in angle(),
        b in angle(),
        c in angle(),
        q in nonzero_quat(),
    ) {
        let ex = from_euler([a, b, c], order, Frame::Extrinsic).expect("finite");
        let inn = from_euler([c, b, a], reversed(order), Frame::Intrinsic).expect("finite");
        prop_assert!(
            max_diff(&arr(ex), &arr(inn)) <= TOL,
            "extrinsic {} (a, b, c) = {ex} but intrinsic {} (c, b, a) = {inn}",
            order.name(),
            reversed(order).name()
        );
        // The same for to_euler, away from gimbal lock (where the frames zero different angles).
        let e = to_euler(dq(q), order, Frame::Extrinsic).expect("non-zero");
        let i = to_euler(dq(q), reversed(order), Frame::Intrinsic).expect("non-zero");
        if lock_margin(order, e[1]) > 1e-6 {
            prop_assert!(
                max_diff(&e, &[i[2], i[1], i[0]]) <= 1e-12,
                "to_euler extrinsic {e:?} vs intrinsic reversed {i:?}"
            );
        }
    }

    #[test]
    fn order_and_frame_names_parse_back(order in order(), frame in frame(), s in ".{0,6}") {
        prop_assert_eq!(EulerOrder::parse(order.name()), Ok(order));
        prop_assert_eq!(Frame::parse(frame.name()), Ok(frame));
        let known = EulerOrder::ALL.iter().any(|o| o.name() == s);
        match EulerOrder::parse(&s) {
            Ok(o) => prop_assert!(known && o.name() == s, "parsed {:?} as {}", s, o.name()),
            Err(e) => prop_assert!(
                !known && e.code == ErrorCode::InvalidArgument,
                "rejected {:?} with {:?}",
                s,
                e.code
            ),
        }
        if let Err(e) = Frame::parse(&s) {
            prop_assert_eq!(e.code, ErrorCode::InvalidArgument);
        }
    }
}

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
