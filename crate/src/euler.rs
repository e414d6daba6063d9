//! Euler angles for all 12 axis sequences, intrinsic and extrinsic, in f64 radians.
//!
//! An order names the axes in the order the angles are given: for order `ABC` and angles
//! (a, b, c), a is about the first letter's axis, b about the second, c about the third.
//!
//! - **Intrinsic** (about the moving body axes, as three.js `Euler`):
//!   q = q_A(a) · q_B(b) · q_C(c). Intrinsic `XYZ` is exactly three.js `Euler(a, b, c, 'XYZ')`.
//! - **Extrinsic** (about the fixed world axes, first A by a, then B by b, then C by c):
//!   q = q_C(c) · q_B(b) · q_A(a).
//!
//! So extrinsic `ABC` with (a, b, c) is the same rotation as intrinsic `CBA` with (c, b, a).
//!
//! Ranges of [`to_euler`]: the first and third angles are in (−π, π]; the middle angle is in
//! [−π/2, π/2] for the Tait–Bryan orders (three different axes) and in [0, π] for the proper
//! Euler orders (first axis repeated).
//!
//! **Gimbal lock.** When the middle angle is within [`GIMBAL_LOCK_TOLERANCE`] of an end of
//! its range, only the sum or the difference of the first and third angles is defined. Then
//! the **third angle is 0 and the first angle carries the whole rotation**, in both frames
//! (three.js `Euler.setFromRotationMatrix` does the same, with a wider threshold). The middle
//! angle is kept as computed, not snapped to the limit, and `from_euler(to_euler(q))` is
//! still the rotation q (or −q, the same rotation): each component of the unit quaternion is
//! off by at most about the tolerance (1e-7).

use crate::error::{Error, ErrorCode, Result};
use crate::quat::{finite_scalar, normalize};
use glam::DQuat;
use std::f64::consts::{FRAC_PI_2, PI, TAU};

/// How close (radians) the middle angle of [`to_euler`] must come to an end of its range to
/// count as gimbal lock, where the third angle is set to 0.
pub const GIMBAL_LOCK_TOLERANCE: f64 = 1e-7;

/// One of the 12 Euler axis sequences: 6 Tait–Bryan (`XYZ` … `ZYX`, three different axes)
/// and 6 proper Euler (`XYX` … `ZYZ`, first axis repeated).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum EulerOrder {
    /// Tait–Bryan X, then Y, then Z (three.js's default order).
    XYZ,
    /// Tait–Bryan X, Z, Y.
    XZY,
    /// Tait–Bryan Y, X, Z.
    YXZ,
    /// Tait–Bryan Y, Z, X.
    YZX,
    /// Tait–Bryan Z, X, Y.
    ZXY,
    /// Tait–Bryan Z, Y, X.
    ZYX,
    /// Proper Euler X, Y, X.
    XYX,
    /// Proper Euler X, Z, X.
    XZX,
    /// Proper Euler Y, X, Y.
    YXY,
    /// Proper Euler Y, Z, Y.
    YZY,
    /// Proper Euler Z, X, Z.
    ZXZ,
    /// Proper Euler Z, Y, Z.
    ZYZ,
}

impl EulerOrder {
    /// Every order: the 6 Tait–Bryan orders, then the 6 proper Euler orders.
    pub const ALL: [EulerOrder; 12] = [
        EulerOrder::XYZ,
        EulerOrder::XZY,
        EulerOrder::YXZ,
        EulerOrder::YZX,
        EulerOrder::ZXY,
        EulerOrder::ZYX,
        EulerOrder::XYX,
        EulerOrder::XZX,
        EulerOrder::YXY,
        EulerOrder::YZY,
        EulerOrder::ZXZ,
        EulerOrder::ZYZ,
    ];

    /// Reads an order from its exact uppercase name (`"XYZ"`, …, `"ZYZ"`).
    ///
    /// # Errors
    /// [`ErrorCode::InvalidArgument`] for any other string (lowercase included), naming the
    /// bad value and listing the accepted ones.
    pub fn parse(s: &str) -> Result<EulerOrder> {
        EulerOrder::ALL
            .iter()
            .copied()
            .find(|o| o.name() == s)
            .ok_or_else(|| {
                let accepted: Vec<&str> = EulerOrder::ALL.iter().map(|o| o.name()).collect();
                Error::new(
                    ErrorCode::InvalidArgument,
                    format!(
                        "unknown Euler order \"{s}\": expected one of {}",
                        accepted.join(", ")
                    ),
                )
            })
    }

    /// The order's name, e.g. `"XYZ"`; [`EulerOrder::parse`] reads it back.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            EulerOrder::XYZ => "XYZ",
            EulerOrder::XZY => "XZY",
            EulerOrder::YXZ => "YXZ",
            EulerOrder::YZX => "YZX",
            EulerOrder::ZXY => "ZXY",
            EulerOrder::ZYX => "ZYX",
            EulerOrder::XYX => "XYX",
            EulerOrder::XZX => "XZX",
            EulerOrder::YXY => "YXY",
            EulerOrder::YZY => "YZY",
            EulerOrder::ZXZ => "ZXZ",
            EulerOrder::ZYZ => "ZYZ",
        }
    }

    /// Whether this is a proper Euler order (first axis repeated, middle angle in [0, π])
    /// rather than a Tait–Bryan order (middle angle in [−π/2, π/2]).
    #[must_use]
    pub fn is_proper(self) -> bool {
        let (first, _, third) = self.axes();
        first == third
    }

    /// The axes in the order the angles are given.
    fn axes(self) -> (Axis, Axis, Axis) {
        use Axis::{X, Y, Z};
        match self {
            EulerOrder::XYZ => (X, Y, Z),
            EulerOrder::XZY => (X, Z, Y),
            EulerOrder::YXZ => (Y, X, Z),
            EulerOrder::YZX => (Y, Z, X),
            EulerOrder::ZXY => (Z, X, Y),
            EulerOrder::ZYX => (Z, Y, X),
            EulerOrder::XYX => (X, Y, X),
            EulerOrder::XZX => (X, Z, X),
            EulerOrder::YXY => (Y, X, Y),
            EulerOrder::YZY => (Y, Z, Y),
            EulerOrder::ZXZ => (Z, X, Z),
            EulerOrder::ZYZ => (Z, Y, Z),
        }
    }
}

/// Whether the angles are about the moving body axes or the fixed world axes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Frame {
    /// About the moving body axes: order `ABC` is q_A(a) · q_B(b) · q_C(c) (three.js `Euler`).
    Intrinsic,
    /// About the fixed world axes: order `ABC` is q_C(c) · q_B(b) · q_A(a).
    Extrinsic,
}

impl Frame {
    /// Both frames.
    pub const ALL: [Frame; 2] = [Frame::Intrinsic, Frame::Extrinsic];

    /// Reads a frame from its exact name, `"intrinsic"` or `"extrinsic"`.
    ///
    /// # Errors
    /// [`ErrorCode::InvalidArgument`] for any other string, naming it and the accepted ones.
    pub fn parse(s: &str) -> Result<Frame> {
        Frame::ALL
            .iter()
            .copied()
            .find(|f| f.name() == s)
            .ok_or_else(|| {
                Error::new(
                    ErrorCode::InvalidArgument,
                    format!("unknown frame \"{s}\": expected one of intrinsic, extrinsic"),
                )
            })
    }

    /// The frame's name, `"intrinsic"` or `"extrinsic"`; [`Frame::parse`] reads it back.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Frame::Intrinsic => "intrinsic",
            Frame::Extrinsic => "extrinsic",
        }
    }
}

/// A coordinate axis. Matching on it (rather than indexing arrays) keeps every access total.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Axis {
    X,
    Y,
    Z,
}

impl Axis {
    fn name(self) -> &'static str {
        match self {
            Axis::X => "X",
            Axis::Y => "Y",
            Axis::Z => "Z",
        }
    }

    /// The cyclic successor X → Y → Z → X.
    fn next(self) -> Axis {
        match self {
            Axis::X => Axis::Y,
            Axis::Y => Axis::Z,
            Axis::Z => Axis::X,
        }
    }

    /// The axis that is neither `self` nor `other` (they must differ).
    fn remaining(self, other: Axis) -> Axis {
        if other == self.next() {
            other.next()
        } else {
            self.next()
        }
    }

    /// The component of q's vector part along this axis.
    fn of(self, q: DQuat) -> f64 {
        match self {
            Axis::X => q.x,
            Axis::Y => q.y,
            Axis::Z => q.z,
        }
    }

    /// The rotation by `angle` radians about this axis: (cos θ/2, sin θ/2 · axis).
    fn rotation(self, angle: f64) -> DQuat {
        let (s, c) = (angle * 0.5).sin_cos();
        match self {
            Axis::X => DQuat::from_xyzw(s, 0.0, 0.0, c),
            Axis::Y => DQuat::from_xyzw(0.0, s, 0.0, c),
            Axis::Z => DQuat::from_xyzw(0.0, 0.0, s, c),
        }
    }
}

/// The unit quaternion of Euler angles `[a, b, c]` (radians) in `order` and `frame`.
///
/// Intrinsic `ABC`: q = q_A(a) · q_B(b) · q_C(c), exactly three.js `Euler(a, b, c, 'ABC')`.
/// Extrinsic `ABC`: q = q_C(c) · q_B(b) · q_A(a) (fixed A by a first, then B, then C).
/// Any finite angles are accepted (no range restriction). The result is the product itself,
/// not sign-canonicalized.
///
/// # Errors
/// [`ErrorCode::NotFinite`] if an angle is NaN or ±∞; the message names which one.
pub fn from_euler(angles: [f64; 3], order: EulerOrder, frame: Frame) -> Result<DQuat> {
    let (first, second, third) = order.axes();
    let [a, b, c] = angles;
    // The angle's name is written only when it is not finite (the checker calls this often).
    for (k, (axis, angle)) in [(first, a), (second, b), (third, c)].into_iter().enumerate() {
        if !angle.is_finite() {
            finite_scalar(&format!("{} Euler angle (about {})", ["first", "second", "third"][k], axis.name()), angle)?;
        }
    }
    let (qa, qb, qc) = (first.rotation(a), second.rotation(b), third.rotation(c));
    // q₁ q₂ applies q₂ first: intrinsic applies the last factor first about the world axis,
    // which is the same as applying the first factor first about the body axis.
    Ok(match frame {
        Frame::Intrinsic => qa * qb * qc,
        Frame::Extrinsic => qc * qb * qa,
    })
}

/// The Euler angles `[a, b, c]` (radians) of the rotation q in `order` and `frame`, so that
/// `from_euler(to_euler(q))` is q or −q.
///
/// Any non-zero q is accepted; it is normalized first. Ranges: a and c in (−π, π]; b in
/// [−π/2, π/2] for Tait–Bryan orders, in [0, π] for proper Euler orders. At gimbal lock (b
/// within [`GIMBAL_LOCK_TOLERANCE`] of an end of its range) c = 0 and a carries the whole
/// rotation about the locked axis. Never NaN.
///
/// Uses the direct, general method of E. Bernardes and S. Viollet, "Quaternion to Euler
/// angles conversion: A direct, general and computationally efficient method", PLoS ONE
/// 17(11): e0276302 (2022), <https://doi.org/10.1371/journal.pone.0276302>: it works on the
/// quaternion directly (no matrix) with one formula for all 12 sequences.
///
/// # Errors
/// [`ErrorCode::ZeroQuaternion`] for q = 0; [`ErrorCode::NotFinite`] for NaN or ±∞.
pub fn to_euler(q: DQuat, order: EulerOrder, frame: Frame) -> Result<[f64; 3]> {
    let q = normalize(q)?;
    let (first, second, third) = order.axes();
    // The method is stated for extrinsic sequences (t1 about i applied first, then t2 about j,
    // then t3). Intrinsic ABC with (a, b, c) is extrinsic CBA with (c, b, a).
    let (i, j, last) = match frame {
        Frame::Extrinsic => (first, second, third),
        Frame::Intrinsic => (third, second, first),
    };
    let proper = i == last;
    let k = if proper { i.remaining(j) } else { last };
    // Sign of the permutation (i, j, k): +1 if cyclic (like X, Y, Z), else −1.
    let eps = if j == i.next() { 1.0 } else { -1.0 };

    let (w, qi, qj, qk) = (q.w, i.of(q), j.of(q), k.of(q));
    // A Tait–Bryan sequence i-j-k becomes the proper sequence i-j-i by multiplying q on the
    // left by (1 + j) (a 90° turn about j, scaled by √2): that maps the k axis onto ±i and
    // adds π/2 to the middle angle. The scale does not matter below.
    let (a, b, c, d) = if proper {
        (w, qi, qj, eps * qk)
    } else {
        (w - qj, qi + eps * qk, qj + w, eps * qk - qi)
    };
    // Now (a, b) = cos(t2/2)·(cos, sin)((t1 + t3)/2) and
    // (c, d) = sin(t2/2)·(cos, sin)((t3 − t1)/2). atan2 of the two lengths is accurate at
    // both ends of [0, π] and can never be NaN, unlike acos of a rounded ratio.
    let middle = 2.0 * c.hypot(d).atan2(a.hypot(b));
    let half_sum = b.atan2(a);
    let half_diff = d.atan2(c);

    // The first and third angles; at gimbal lock only t1 + t3 (middle ≈ 0) or
    // t1 − t3 (middle ≈ π) is defined, and the user's third angle is set to 0. In the
    // extrinsic sequence that is t3 for an extrinsic frame and t1 for an intrinsic one.
    let user_third_is_t3 = frame == Frame::Extrinsic;
    let (t1, t3) = if middle <= GIMBAL_LOCK_TOLERANCE {
        let sum = 2.0 * half_sum;
        if user_third_is_t3 {
            (sum, 0.0)
        } else {
            (0.0, sum)
        }
    } else if middle >= PI - GIMBAL_LOCK_TOLERANCE {
        let diff = 2.0 * half_diff; // t3 − t1
        if user_third_is_t3 {
            (-diff, 0.0)
        } else {
            (0.0, diff)
        }
    } else {
        (half_sum - half_diff, half_sum + half_diff)
    };
    // Undo the Tait–Bryan substitution (the k axis went to eps·i; the middle angle gained π/2).
    let (t2, t3) = if proper {
        (middle, t3)
    } else {
        (middle - FRAC_PI_2, eps * t3)
    };

    Ok(match frame {
        Frame::Extrinsic => [wrap(t1), t2 + 0.0, wrap(t3)],
        Frame::Intrinsic => [wrap(t3), t2 + 0.0, wrap(t1)],
    })
}

/// Brings an angle in (−3π, 3π] into (−π, π]; also turns −0 into +0 (students read it).
fn wrap(t: f64) -> f64 {
    let t = if t > PI {
        t - TAU
    } else if t <= -PI {
        t + TAU
    } else {
        t
    };
    t + 0.0
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::quat::same_rotation;
    use std::f64::consts::FRAC_PI_4;

    const TOL: f64 = 1e-12;

    fn qx(t: f64) -> DQuat {
        DQuat::from_xyzw((t / 2.0).sin(), 0.0, 0.0, (t / 2.0).cos())
    }
    fn qy(t: f64) -> DQuat {
        DQuat::from_xyzw(0.0, (t / 2.0).sin(), 0.0, (t / 2.0).cos())
    }
    fn qz(t: f64) -> DQuat {
        DQuat::from_xyzw(0.0, 0.0, (t / 2.0).sin(), (t / 2.0).cos())
    }

    fn same(a: DQuat, b: DQuat, tol: f64) -> bool {
        same_rotation(a, b, tol).unwrap_or(false)
    }

    fn close3(a: [f64; 3], b: [f64; 3], tol: f64) -> bool {
        a.iter().zip(b.iter()).all(|(x, y)| (x - y).abs() <= tol)
    }

    #[test]
    fn parse_each_order_round_trips_its_name() {
        for order in EulerOrder::ALL {
            assert_eq!(
                EulerOrder::parse(order.name()),
                Ok(order),
                "parse({})",
                order.name()
            );
        }
        let names: Vec<&str> = EulerOrder::ALL.iter().map(|o| o.name()).collect();
        assert_eq!(
            names,
            ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"]
        );
    }

    #[test]
    fn parse_rejects_bad_order_naming_it_and_listing_accepted() {
        for bad in ["xyz", "XY", "XYZX", "XXY", "ABC", "", " XYZ", "XYZ "] {
            let err = EulerOrder::parse(bad).expect_err(bad);
            assert_eq!(err.code, ErrorCode::InvalidArgument, "code for {bad:?}");
            assert!(
                err.message().contains(&format!("\"{bad}\"")),
                "names {bad:?}: {}",
                err.message()
            );
            for order in EulerOrder::ALL {
                assert!(
                    err.message().contains(order.name()),
                    "lists {}: {}",
                    order.name(),
                    err.message()
                );
            }
        }
    }

    #[test]
    fn frame_parse_and_name() {
        assert_eq!(Frame::parse("intrinsic"), Ok(Frame::Intrinsic));
        assert_eq!(Frame::parse("extrinsic"), Ok(Frame::Extrinsic));
        for f in Frame::ALL {
            assert_eq!(Frame::parse(f.name()), Ok(f));
        }
        let err = Frame::parse("Intrinsic").expect_err("case matters");
        assert_eq!(err.code, ErrorCode::InvalidArgument);
        assert!(err.message().contains("\"Intrinsic\"") && err.message().contains("extrinsic"));
    }

    #[test]
    fn is_proper_splits_the_orders_six_and_six() {
        let proper: Vec<bool> = EulerOrder::ALL.iter().map(|o| o.is_proper()).collect();
        assert_eq!(
            proper,
            [false, false, false, false, false, false, true, true, true, true, true, true]
        );
    }

    #[test]
    fn identity_is_all_zero_angles_in_every_order_and_frame() {
        for order in EulerOrder::ALL {
            for frame in Frame::ALL {
                let q = from_euler([0.0; 3], order, frame).expect("zero angles");
                assert_eq!(q, DQuat::IDENTITY, "{} {}", order.name(), frame.name());
                let angles = to_euler(DQuat::IDENTITY, order, frame).expect("identity");
                // Proper orders are gimbal-locked at the identity (middle angle 0): still all 0.
                assert_eq!(angles, [0.0; 3], "{} {}", order.name(), frame.name());
                assert!(
                    angles.iter().all(|a| a.is_sign_positive()),
                    "no −0: {angles:?}"
                );
            }
        }
    }

    #[test]
    fn quarter_turn_about_each_axis() {
        let h = FRAC_PI_2;
        // (order, angles, expected single-axis rotation)
        let cases = [
            (EulerOrder::XYZ, [h, 0.0, 0.0], qx(h)),
            (EulerOrder::XYZ, [0.0, h, 0.0], qy(h)),
            (EulerOrder::XYZ, [0.0, 0.0, h], qz(h)),
            (EulerOrder::ZYX, [h, 0.0, 0.0], qz(h)),
            (EulerOrder::YXZ, [h, 0.0, 0.0], qy(h)),
            (EulerOrder::ZXZ, [0.0, h, 0.0], qx(h)),
        ];
        for (order, angles, expected) in cases {
            for frame in Frame::ALL {
                let q = from_euler(angles, order, frame).expect("finite");
                assert!(
                    q.abs_diff_eq(expected, TOL),
                    "{} {} {angles:?}: {q:?}",
                    order.name(),
                    frame.name()
                );
            }
        }
        // And back: 90° about X, Y, Z read in XYZ, both frames.
        for frame in Frame::ALL {
            assert!(close3(
                to_euler(qx(h), EulerOrder::XYZ, frame).unwrap(),
                [h, 0.0, 0.0],
                TOL
            ));
            assert!(close3(
                to_euler(qy(h), EulerOrder::XYZ, frame).unwrap(),
                [0.0, h, 0.0],
                TOL
            ));
            assert!(close3(
                to_euler(qz(h), EulerOrder::XYZ, frame).unwrap(),
                [0.0, 0.0, h],
                TOL
            ));
        }
        // A quarter turn about Z as proper ZYZ is locked at b = 0: a carries it, c = 0.
        assert!(close3(
            to_euler(qz(h), EulerOrder::ZYZ, Frame::Intrinsic).unwrap(),
            [h, 0.0, 0.0],
            TOL
        ));
    }

    #[test]
    fn intrinsic_xyz_is_three_js_product_qx_qy_qz() {
        let (a, b, c) = (0.3, -1.1, 2.5);
        let q = from_euler([a, b, c], EulerOrder::XYZ, Frame::Intrinsic).unwrap();
        assert!(
            q.abs_diff_eq(qx(a) * qy(b) * qz(c), TOL),
            "intrinsic XYZ = qx qy qz: {q:?}"
        );
        // three.js Quaternion.setFromEuler, order 'XYZ', written out.
        let (c1, c2, c3) = ((a / 2.0).cos(), (b / 2.0).cos(), (c / 2.0).cos());
        let (s1, s2, s3) = ((a / 2.0).sin(), (b / 2.0).sin(), (c / 2.0).sin());
        let three = DQuat::from_xyzw(
            s1 * c2 * c3 + c1 * s2 * s3,
            c1 * s2 * c3 - s1 * c2 * s3,
            c1 * c2 * s3 + s1 * s2 * c3,
            c1 * c2 * c3 - s1 * s2 * s3,
        );
        assert!(
            q.abs_diff_eq(three, TOL),
            "matches three.js setFromEuler: {q:?} vs {three:?}"
        );
        let e = from_euler([a, b, c], EulerOrder::XYZ, Frame::Extrinsic).unwrap();
        assert!(
            e.abs_diff_eq(qz(c) * qy(b) * qx(a), TOL),
            "extrinsic XYZ = qz qy qx"
        );
        let back = to_euler(q, EulerOrder::XYZ, Frame::Intrinsic).unwrap();
        assert!(close3(back, [a, b, c], 1e-12), "round trip: {back:?}");
    }

    #[test]
    fn gimbal_lock_tait_bryan_third_angle_is_zero() {
        for b in [FRAC_PI_2, -FRAC_PI_2, FRAC_PI_2 - 1e-9] {
            for frame in Frame::ALL {
                let q = from_euler([0.4, b, 0.3], EulerOrder::XYZ, frame).unwrap();
                let [a1, b1, c1] = to_euler(q, EulerOrder::XYZ, frame).unwrap();
                assert_eq!(c1, 0.0, "third angle 0 at lock ({} b={b})", frame.name());
                assert!((b1 - b).abs() < 1e-7, "middle angle kept: {b1} vs {b}");
                assert!(a1.is_finite() && a1 > -PI && a1 <= PI);
                let back = from_euler([a1, b1, c1], EulerOrder::XYZ, frame).unwrap();
                assert!(
                    same(back, q, 1e-7),
                    "same rotation at lock: {back:?} vs {q:?}"
                );
            }
        }
        // At +π/2 intrinsic XYZ only a + c is defined (x and z axes align): a = 0.7.
        let q = from_euler([0.4, FRAC_PI_2, 0.3], EulerOrder::XYZ, Frame::Intrinsic).unwrap();
        let angles = to_euler(q, EulerOrder::XYZ, Frame::Intrinsic).unwrap();
        assert!(close3(angles, [0.7, FRAC_PI_2, 0.0], 1e-12), "{angles:?}");
    }

    #[test]
    fn gimbal_lock_proper_euler_at_zero_and_pi() {
        for b in [0.0, PI, 1e-9, PI - 1e-9] {
            for frame in Frame::ALL {
                let q = from_euler([0.4, b, -0.3], EulerOrder::ZXZ, frame).unwrap();
                let [a1, b1, c1] = to_euler(q, EulerOrder::ZXZ, frame).unwrap();
                assert_eq!(c1, 0.0, "third angle 0 at lock ({} b={b})", frame.name());
                assert!(
                    (0.0..=PI).contains(&b1) && (b1 - b).abs() < 1e-7,
                    "middle {b1} vs {b}"
                );
                let back = from_euler([a1, b1, c1], EulerOrder::ZXZ, frame).unwrap();
                assert!(
                    same(back, q, 1e-7),
                    "same rotation at lock: {back:?} vs {q:?}"
                );
            }
        }
        let q = from_euler([0.4, 0.0, -0.3], EulerOrder::ZXZ, Frame::Intrinsic).unwrap();
        assert!(close3(
            to_euler(q, EulerOrder::ZXZ, Frame::Intrinsic).unwrap(),
            [0.1, 0.0, 0.0],
            1e-12
        ));
    }

    #[test]
    fn tait_bryan_middle_angle_and_proper_middle_angle_ranges() {
        let q = DQuat::from_xyzw(0.3, -0.5, 0.2, -0.7);
        for order in EulerOrder::ALL {
            for frame in Frame::ALL {
                let [a, b, c] = to_euler(q, order, frame).unwrap();
                let range = if order.is_proper() {
                    0.0..=PI
                } else {
                    -FRAC_PI_2..=FRAC_PI_2
                };
                assert!(range.contains(&b), "{} middle {b}", order.name());
                assert!(a > -PI && a <= PI && c > -PI && c <= PI, "{a} {c}");
                let back = from_euler([a, b, c], order, frame).unwrap();
                assert!(
                    same(back, q, 1e-12),
                    "{} {}: {back:?}",
                    order.name(),
                    frame.name()
                );
            }
        }
    }

    #[test]
    fn extrinsic_abc_is_intrinsic_cba_reversed() {
        let (a, b, c) = (0.9, 0.2, -2.0);
        let e = from_euler([a, b, c], EulerOrder::XZY, Frame::Extrinsic).unwrap();
        let i = from_euler([c, b, a], EulerOrder::YZX, Frame::Intrinsic).unwrap();
        assert!(e.abs_diff_eq(i, TOL));
    }

    #[test]
    fn nan_or_infinite_angle_is_not_finite_naming_the_angle() {
        let err = from_euler([0.0, f64::NAN, 0.0], EulerOrder::XYZ, Frame::Intrinsic).unwrap_err();
        assert_eq!(err.code, ErrorCode::NotFinite);
        assert!(
            err.message().contains("second") && err.message().contains("about Y"),
            "{}",
            err.message()
        );
        let err =
            from_euler([f64::INFINITY, 0.0, 0.0], EulerOrder::ZYZ, Frame::Extrinsic).unwrap_err();
        assert_eq!(err.code, ErrorCode::NotFinite);
        assert!(
            err.message().contains("first") && err.message().contains("about Z"),
            "{}",
            err.message()
        );
        let err = from_euler(
            [0.0, 0.0, f64::NEG_INFINITY],
            EulerOrder::XYZ,
            Frame::Intrinsic,
        )
        .unwrap_err();
        assert!(err.message().contains("third"), "{}", err.message());
        let nan_q = DQuat::from_xyzw(f64::NAN, 0.0, 0.0, 1.0);
        assert_eq!(
            to_euler(nan_q, EulerOrder::XYZ, Frame::Intrinsic)
                .unwrap_err()
                .code,
            ErrorCode::NotFinite
        );
    }

    #[test]
    fn zero_quaternion_has_no_euler_angles() {
        let zero = DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0);
        for order in EulerOrder::ALL {
            let err = to_euler(zero, order, Frame::Intrinsic).unwrap_err();
            assert_eq!(err.code, ErrorCode::ZeroQuaternion);
        }
    }

    #[test]
    fn non_unit_and_negated_quaternions_give_the_same_angles() {
        let q = from_euler([0.5, -0.25, FRAC_PI_4], EulerOrder::YZX, Frame::Intrinsic).unwrap();
        let want = [0.5, -0.25, FRAC_PI_4];
        for scaled in [q * 3.0, q * 1e-200, -q, q * -1e200] {
            let got = to_euler(scaled, EulerOrder::YZX, Frame::Intrinsic).unwrap();
            assert!(close3(got, want, 1e-12), "{got:?}");
        }
    }

    #[test]
    fn half_turn_angles_are_pi_not_minus_pi() {
        // 180° about X in XYZ: first angle is π (the range is (−π, π]).
        let q = DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0);
        let [a, b, c] = to_euler(q, EulerOrder::XYZ, Frame::Intrinsic).unwrap();
        assert!(
            (a - PI).abs() < 1e-12 && b.abs() < 1e-12 && c.abs() < 1e-12,
            "{a} {b} {c}"
        );
        assert!(a > 0.0, "π, not −π");
    }
}
