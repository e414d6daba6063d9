//! Property tests of `quatlab::euler`, checked against glam's own functions
//! (`DQuat::from_euler`/`to_euler` with `EulerRot`, Shoemake's method, independent of the
//! Bernardes–Viollet method in `euler.rs`) and against products of axis rotations.

mod common;

use common::*;
use glam::DQuat;
use proptest::prelude::*;
use quatlab::euler::{from_euler, to_euler, EulerOrder, Frame, GIMBAL_LOCK_TOLERANCE};
use quatlab::ErrorCode;
use std::f64::consts::{FRAC_PI_2, PI};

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
