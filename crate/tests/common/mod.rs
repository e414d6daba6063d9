//! What the property tests share: the independent reference (plain `[f64; 4]` arrays in
//! w, x, y, z order, a hand-written Hamilton product, a matrix built from the rotated basis
//! vectors, glam's `EulerRot` for each order and frame) and the proptest strategies.
//! Each test file uses a part of it.
#![allow(dead_code)]

use glam::{DQuat, DVec3, EulerRot};
use proptest::prelude::*;
use quatlab::euler::{EulerOrder, Frame};
use std::f64::consts::{FRAC_PI_2, PI, TAU};

// ---------------------------------------------------------------------------------------
// The independent reference: quaternions as [w, x, y, z].

pub type Q = [f64; 4];
pub type V = [f64; 3];

pub fn arr(q: DQuat) -> Q {
    [q.w, q.x, q.y, q.z]
}

pub fn dq(q: Q) -> DQuat {
    DQuat::from_xyzw(q[1], q[2], q[3], q[0])
}

pub fn dot3(a: V, b: V) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

pub fn cross(a: V, b: V) -> V {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// qq′ = (ss′ − v·v′, v×v′ + sv′ + s′v).
pub fn hamilton(p: Q, q: Q) -> Q {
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

pub fn conj(q: Q) -> Q {
    [q[0], -q[1], -q[2], -q[3]]
}

pub fn norm4(q: Q) -> f64 {
    (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt()
}

pub fn inv(q: Q) -> Q {
    let n2 = norm4(q).powi(2);
    let c = conj(q);
    [c[0] / n2, c[1] / n2, c[2] / n2, c[3] / n2]
}

pub fn unit(q: Q) -> Q {
    let n = norm4(q);
    [q[0] / n, q[1] / n, q[2] / n, q[3] / n]
}

pub fn neg(q: Q) -> Q {
    [-q[0], -q[1], -q[2], -q[3]]
}

/// The literal q (0, v) q⁻¹, returning the whole quaternion (its real part should be 0).
pub fn sandwich(q: Q, v: V) -> Q {
    hamilton(hamilton(q, [0.0, v[0], v[1], v[2]]), inv(q))
}

/// The rotation matrix, column-major, whose columns are the rotated basis vectors.
pub fn basis_matrix(q: Q) -> [f64; 16] {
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
pub fn apply(m: &[f64; 16], v: V) -> V {
    let mut r = [0.0; 3];
    for (row, out) in r.iter_mut().enumerate() {
        *out = m[row] * v[0] + m[4 + row] * v[1] + m[8 + row] * v[2] + m[12 + row];
    }
    r
}

pub fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).fold(0.0, |m, (x, y)| m.max((x - y).abs()))
}

pub fn len3(v: V) -> f64 {
    dot3(v, v).sqrt()
}

/// Distance between two rotations: min over the sign of ‖â − b̂‖∞ (q and −q are the same).
pub fn rot_dist(a: Q, b: Q) -> f64 {
    let (a, b) = (unit(a), unit(b));
    max_diff(&a, &b).min(max_diff(&a, &neg(b)))
}

pub fn v3(v: DVec3) -> V {
    [v.x, v.y, v.z]
}

/// |a − b| modulo 2π.
pub fn angle_dist(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(TAU);
    d.min(TAU - d)
}

pub fn det3(m: &[f64; 16]) -> f64 {
    let c = |col: usize, row: usize| m[col * 4 + row];
    c(0, 0) * (c(1, 1) * c(2, 2) - c(2, 1) * c(1, 2))
        - c(1, 0) * (c(0, 1) * c(2, 2) - c(2, 1) * c(0, 2))
        + c(2, 0) * (c(0, 1) * c(1, 2) - c(1, 1) * c(0, 2))
}

pub fn glam_rot(order: EulerOrder, frame: Frame) -> EulerRot {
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

pub fn reversed(order: EulerOrder) -> EulerOrder {
    let name: String = order.name().chars().rev().collect();
    EulerOrder::parse(&name).expect("the reverse of an order is an order")
}

/// How far the middle angle is from gimbal lock (an end of its documented range).
pub fn lock_margin(order: EulerOrder, middle: f64) -> f64 {
    if order.is_proper() {
        middle.min(PI - middle)
    } else {
        FRAC_PI_2 - middle.abs()
    }
}

pub fn in_range(order: EulerOrder, [a, b, c]: [f64; 3]) -> bool {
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

pub fn comp() -> impl Strategy<Value = f64> {
    -10.0..10.0f64
}

pub fn any_quat() -> impl Strategy<Value = Q> {
    [comp(), comp(), comp(), comp()]
}

/// Non-zero quaternions with a norm bounded away from 0, so relative tolerances make sense.
pub fn nonzero_quat() -> impl Strategy<Value = Q> {
    any_quat().prop_filter("norm ≥ 0.01", |q| norm4(*q) >= 0.01)
}

pub fn vec3() -> impl Strategy<Value = V> {
    [comp(), comp(), comp()]
}

pub fn nonzero_vec3() -> impl Strategy<Value = V> {
    vec3().prop_filter("length ≥ 0.01", |v| len3(*v) >= 0.01)
}

/// An angle in (−π, π].
pub fn angle() -> impl Strategy<Value = f64> {
    (-PI..=PI).prop_map(|a| if a <= -PI { PI } else { a })
}

pub fn order() -> impl Strategy<Value = EulerOrder> {
    prop::sample::select(EulerOrder::ALL.to_vec())
}

pub fn frame() -> impl Strategy<Value = Frame> {
    prop::sample::select(Frame::ALL.to_vec())
}

/// What from_euler reads: an order, a frame and three angles.
pub fn euler_input() -> impl Strategy<Value = (EulerOrder, Frame, [f64; 3])> {
    (order(), frame(), [angle(), angle(), angle()])
}

/// A non-zero scale factor k with |k| in [1e-3, 1e3].
pub fn scale_factor() -> impl Strategy<Value = f64> {
    (-3.0..3.0f64, any::<bool>())
        .prop_map(|(e, neg)| if neg { -(10f64.powf(e)) } else { 10f64.powf(e) })
}

/// A rotation close to 180° (w ≈ 0, including exactly 0).
pub fn near_half_turn() -> impl Strategy<Value = Q> {
    (
        prop_oneof![Just(0.0), -1e-3..1e-3f64, -1e-9..1e-9f64],
        nonzero_vec3(),
    )
        .prop_map(|(w, v)| unit([w * len3(v), v[0], v[1], v[2]]))
}

/// Any f64, with the awkward ones (NaN, ±∞, huge, subnormal, ±0) well represented.
pub fn wild() -> impl Strategy<Value = f64> {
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

pub fn wild_quat() -> impl Strategy<Value = DQuat> {
    [wild(), wild(), wild(), wild()].prop_map(dq)
}

pub fn wild_vec() -> impl Strategy<Value = DVec3> {
    [wild(), wild(), wild()].prop_map(|v| DVec3::new(v[0], v[1], v[2]))
}

pub const TOL: f64 = 1e-12;
