//! Property tests of the app-developer operations (crate::ops, interp, trs, the new bulk
//! kernels, exact slerp ends) against independent references written here.

use glam::{DQuat, DVec3};
use proptest::prelude::*;
use quatlab::exercise::Rng;
use quatlab::{bulk, interp, ops, quat, slerp, trs, ErrorCode};

fn unit_quat() -> impl Strategy<Value = DQuat> {
    (-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64)
        .prop_filter("not near 0", |(w, x, y, z)| w * w + x * x + y * y + z * z > 1e-3)
        .prop_map(|(w, x, y, z)| DQuat::from_xyzw(x, y, z, w).normalize())
}

fn vector() -> impl Strategy<Value = DVec3> {
    (-10.0..10.0f64, -10.0..10.0f64, -10.0..10.0f64)
        .prop_filter("not near 0", |(x, y, z)| x * x + y * y + z * z > 1e-4)
        .prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

/// Same rotation: q ≈ r or q ≈ −r.
fn same(q: DQuat, r: DQuat, tol: f64) -> bool {
    q.abs_diff_eq(r, tol) || q.abs_diff_eq(-r, tol)
}

/// An independent quaternion exponential by its power series Σ qⁿ/n!.
fn exp_series(q: DQuat) -> DQuat {
    let mut term = DQuat::from_xyzw(0.0, 0.0, 0.0, 1.0);
    let mut sum = term;
    for n in 1..60 {
        term = term * q * (1.0 / n as f64);
        sum += term;
    }
    sum
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn from_unit_vectors_is_the_shortest_turn_from_a_to_b(a in vector(), b in vector()) {
        let q = ops::from_unit_vectors(a, b).unwrap();
        let (a, b) = (a.normalize(), b.normalize());
        prop_assert!((q.length() - 1.0).abs() < 1e-12);
        prop_assert!((q.mul_vec3(a) - b).length() < 1e-9, "{:?} → {:?}", q.mul_vec3(a), b);
        // Shortest: the angle of q is the angle between the directions, its axis ⊥ both.
        let angle = 2.0 * DVec3::new(q.x, q.y, q.z).length().atan2(q.w.abs());
        prop_assert!((angle - a.dot(b).clamp(-1.0, 1.0).acos()).abs() < 1e-6);
    }

    #[test]
    fn exp_agrees_with_its_power_series_and_log_inverts_it(w in -2.0..2.0f64, x in -2.0..2.0f64, y in -2.0..2.0f64, z in -2.0..2.0f64) {
        let q = DQuat::from_xyzw(x, y, z, w);
        let e = ops::exp(q).unwrap();
        prop_assert!(e.abs_diff_eq(exp_series(q), 1e-9 * exp_series(q).length().max(1.0)), "{e:?}");
        prop_assume!(q.length() > 1e-3);
        prop_assert!(ops::exp(ops::log(q).unwrap()).unwrap().abs_diff_eq(q, 1e-12 * q.length().max(1.0)));
    }

    #[test]
    fn pow_is_repeated_product_and_its_roots(q in unit_quat(), k in 0u32..5) {
        let mut product = DQuat::IDENTITY;
        for _ in 0..k { product *= q; }
        prop_assert!(ops::pow(q, f64::from(k)).unwrap().abs_diff_eq(product, 1e-12));
        let root = ops::pow(q, 0.5).unwrap();
        prop_assert!((root * root).abs_diff_eq(q, 1e-12));
    }

    #[test]
    fn rotation_vectors_are_axis_times_angle(axis in vector(), angle in 0.0..3.1f64) {
        let v = axis.normalize() * angle;
        let q = ops::from_rotation_vector(v).unwrap();
        prop_assert!(same(q, quat::from_axis_angle(axis, angle).unwrap(), 1e-12));
        prop_assert!((ops::to_rotation_vector(q).unwrap() - v).length() < 1e-10);
        prop_assert!((ops::to_rotation_vector(-q).unwrap() - v).length() < 1e-10, "−q gives the same vector");
    }

    #[test]
    fn angular_velocity_integrates_back_to_q2(q1 in unit_quat(), q2 in unit_quat(), dt in 0.01..10.0f64) {
        let w = ops::angular_velocity(q1, q2, dt).unwrap();
        let half = w * (dt / 2.0);
        let step = ops::exp(DQuat::from_xyzw(half.x, half.y, half.z, 0.0)).unwrap();
        prop_assert!(same(step * q1, q2, 1e-9));
        prop_assert!(w.length() * dt <= std::f64::consts::PI + 1e-12, "the short way");
    }

    #[test]
    fn swing_times_twist_is_q_with_twist_about_the_axis(q in unit_quat(), axis in vector()) {
        let (swing, twist) = ops::swing_twist(q, axis).unwrap();
        let n = axis.normalize();
        prop_assert!((swing * twist).abs_diff_eq(q, 1e-12));
        let tv = DVec3::new(twist.x, twist.y, twist.z);
        prop_assert!(tv.cross(n).length() < 1e-9, "twist about the axis");
        prop_assert!(DVec3::new(swing.x, swing.y, swing.z).dot(n).abs() < 1e-9, "swing ⊥ the axis");
        prop_assert!(twist.w >= 0.0);
    }

    #[test]
    fn compose_then_decompose_gives_the_parts_back(t in vector(), q in unit_quat(), s in (0.1..5.0f64, 0.1..5.0f64, 0.1..5.0f64)) {
        let s = DVec3::new(s.0, s.1, s.2);
        let m = trs::compose(t, q, s).unwrap();
        // The matrix: M p = t + q (s ∘ p) q*.
        let p = DVec3::new(0.3, -1.2, 2.0);
        let mp = DVec3::new(
            m[0] * p.x + m[4] * p.y + m[8] * p.z + m[12],
            m[1] * p.x + m[5] * p.y + m[9] * p.z + m[13],
            m[2] * p.x + m[6] * p.y + m[10] * p.z + m[14],
        );
        prop_assert!((mp - (t + q.mul_vec3(s * p))).length() < 1e-9);
        let (t2, q2, s2) = trs::decompose(&m).unwrap();
        prop_assert!((t2 - t).length() < 1e-12 && (s2 - s).length() < 1e-9 && same(q2, q, 1e-9));
        prop_assert!(q2.w >= 0.0);
    }

    #[test]
    fn from_basis_reads_the_columns_of_a_rotation(q in unit_quat()) {
        let (x, y, z) = (q.mul_vec3(DVec3::X), q.mul_vec3(DVec3::Y), q.mul_vec3(DVec3::Z));
        prop_assert!(same(ops::from_basis(x, y, z).unwrap(), q, 1e-9));
        prop_assert_eq!(ops::from_basis(x, y, -z).unwrap_err().code, ErrorCode::NotARotation);
        prop_assert_eq!(ops::from_basis(x * 1.01, y, z).unwrap_err().code, ErrorCode::NotARotation);
    }

    #[test]
    fn look_rotation_turns_z_to_forward_and_y_towards_up(f in vector(), up in vector()) {
        prop_assume!(f.normalize().cross(up.normalize()).length() > 1e-3);
        let q = ops::look_rotation(f, up).unwrap();
        prop_assert!((q.mul_vec3(DVec3::Z) - f.normalize()).length() < 1e-9);
        let y = q.mul_vec3(DVec3::Y);
        prop_assert!(y.dot(up) > 0.0 && y.dot(up.cross(f)).abs() < 1e-9, "y in the plane of up and forward, on up's side");
    }

    #[test]
    fn squad_passes_through_its_keys(keys in prop::collection::vec(unit_quat(), 1..6)) {
        for (i, k) in keys.iter().enumerate() {
            prop_assert!(same(interp::squad(&keys, i as f64).unwrap(), *k, 1e-12), "key {i}");
        }
    }

    #[test]
    fn squad_is_c1_at_the_keys(keys in prop::collection::vec(unit_quat(), 3..6)) {
        // The angular velocity just before and just after each inner key agree.
        let h = 1e-5;
        for i in 1..keys.len() - 1 {
            let t = i as f64;
            let at = interp::squad(&keys, t).unwrap();
            let before = ops::angular_velocity(interp::squad(&keys, t - h).unwrap(), at, h).unwrap();
            let after = ops::angular_velocity(at, interp::squad(&keys, t + h).unwrap(), h).unwrap();
            let scale = before.length().max(1.0);
            prop_assert!((before - after).length() < 1e-3 * scale, "key {i}: {before:?} vs {after:?}");
        }
    }

    #[test]
    fn rotate_towards_moves_by_at_most_the_step(a in unit_quat(), b in unit_quat(), step in 0.0..4.0f64) {
        let r = ops::rotate_towards(a, b, step).unwrap();
        let total = quat::rotation_angle_between(a, b).unwrap();
        let moved = quat::rotation_angle_between(a, r).unwrap();
        prop_assert!((moved - step.min(total)).abs() < 1e-9, "moved {moved}, step {step}, total {total}");
        prop_assert!((quat::rotation_angle_between(r, b).unwrap() - (total - step).max(0.0)).abs() < 1e-9);
    }
}

#[test]
fn slerp_ends_are_the_inputs_exactly_over_100_000_random_unit_pairs() {
    let mut rng = Rng::new(22);
    for _ in 0..100_000 {
        let (a, b) = (ops::random_rotation(&mut rng), ops::random_rotation(&mut rng));
        assert_eq!(slerp::slerp(a, b, 0.0, true).unwrap().to_array(), a.to_array());
        let end = if a.dot(b) < 0.0 { -b } else { b };
        assert_eq!(slerp::slerp(a, b, 1.0, true).unwrap().to_array(), end.to_array());
        assert_eq!(slerp::slerp(a, b, 1.0, false).unwrap().to_array(), b.to_array());
    }
}

/// The Kolmogorov–Smirnov distance of the rotation angles of `sample` from the angle's
/// distribution for uniform rotations, F(θ) = (θ − sin θ)/π.
fn ks_distance(sample: &[DQuat]) -> f64 {
    let mut angles: Vec<f64> = sample.iter().map(|q| 2.0 * DVec3::new(q.x, q.y, q.z).length().atan2(q.w.abs())).collect();
    angles.sort_by(f64::total_cmp);
    let n = angles.len() as f64;
    angles.iter().enumerate().fold(0.0f64, |d, (i, &t)| {
        let f = (t - t.sin()) / std::f64::consts::PI;
        d.max((f - i as f64 / n).abs()).max(((i + 1) as f64 / n - f).abs())
    })
}

#[test]
fn random_rotations_are_uniform_by_a_kolmogorov_smirnov_test() {
    const N: usize = 20_000;
    // Critical distance at the 1% level: 1.628 / √N.
    let critical = 1.628 / (N as f64).sqrt();
    let mut rng = Rng::new(2024);
    let sample: Vec<DQuat> = (0..N).map(|_| ops::random_rotation(&mut rng)).collect();
    let d = ks_distance(&sample);
    assert!(d < critical, "D = {d} ≥ {critical}");
    let mean = sample.iter().map(|q| 2.0 * DVec3::new(q.x, q.y, q.z).length().atan2(q.w.abs())).sum::<f64>() / N as f64;
    assert!((mean - (std::f64::consts::FRAC_PI_2 + 2.0 / std::f64::consts::PI)).abs() < 0.02, "mean angle {mean}");
    // The test can fail: a uniform axis with a uniform angle (glam's `rand`) is rejected.
    let mut rng = Rng::new(2024);
    let naive: Vec<DQuat> = (0..N)
        .map(|_| {
            let axis = ops::random_rotation(&mut rng).mul_vec3(DVec3::Z);
            let angle = ops::random(rng.next_u64()).w.abs() * std::f64::consts::PI;
            DQuat::from_axis_angle(axis, angle)
        })
        .collect();
    assert!(ks_distance(&naive) > critical);
    // Seeded: the same seed gives the same rotation.
    assert_eq!(ops::random(7), ops::random(7));
    assert_ne!(ops::random(7), ops::random(8));
}

#[test]
fn named_edge_cases() {
    // Antiparallel vectors: a half turn about an axis ⊥ a.
    for a in [DVec3::X, DVec3::Y, DVec3::Z, DVec3::new(1.0, 2.0, 3.0)] {
        let q = ops::from_unit_vectors(a, -a * 2.0).unwrap();
        assert!(q.w.abs() < 1e-15 && (q.mul_vec3(a.normalize()) + a.normalize()).length() < 1e-12, "{a:?}");
    }
    // Nearly antiparallel (π − 1e-9 … π − 1e-100): still the turn onto b, not a half turn that
    // misses it (1 + a·b has cancelled to rounding noise there; three.js misses by up to 1.4e-4).
    for off in [1e-4, 1e-9, 1e-12, 1e-20, 1e-100] {
        let b = DVec3::new(-1.0, off, 0.0);
        let q = ops::from_unit_vectors(DVec3::X, b).unwrap();
        let miss = (q.mul_vec3(DVec3::X) - b.normalize()).length();
        assert!(miss < 1e-15, "π − {off}: a lands {miss} from b");
    }
    let zero = DVec3::ZERO;
    assert_eq!(ops::from_unit_vectors(zero, DVec3::X).unwrap_err().code, ErrorCode::ZeroAxis);
    assert_eq!(ops::from_unit_vectors(DVec3::new(f64::NAN, 0.0, 0.0), DVec3::X).unwrap_err().code, ErrorCode::NotFinite);
    assert_eq!(ops::look_rotation(zero, DVec3::Y).unwrap_err().code, ErrorCode::ZeroAxis);
    assert_eq!(ops::swing_twist(DQuat::IDENTITY, zero).unwrap_err().code, ErrorCode::ZeroAxis);
    assert_eq!(ops::log(DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0)).unwrap_err().code, ErrorCode::ZeroQuaternion);
    assert_eq!(ops::angular_velocity(DQuat::IDENTITY, DQuat::IDENTITY, 0.0).unwrap_err().code, ErrorCode::OutOfRange);
    assert_eq!(ops::rotate_towards(DQuat::IDENTITY, DQuat::IDENTITY, -1.0).unwrap_err().code, ErrorCode::OutOfRange);
    // Up parallel to forward: the shortest turn from +z.
    let q = ops::look_rotation(DVec3::X, DVec3::X).unwrap();
    assert!(same(q, ops::from_unit_vectors(DVec3::Z, DVec3::X).unwrap(), 1e-15));
    // A 180° swing: a half turn about x, split about z, has no twist.
    let half = DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0);
    let (swing, twist) = ops::swing_twist(half, DVec3::Z).unwrap();
    assert_eq!(twist, DQuat::IDENTITY);
    assert!(swing.abs_diff_eq(half, 1e-15));
    // Identity keys, t at the ends.
    let keys = [DQuat::IDENTITY, DQuat::from_rotation_z(1.0), DQuat::from_rotation_x(2.0)];
    assert_eq!(interp::squad(&keys, 0.0).unwrap(), keys[0]);
    assert!(same(interp::squad(&keys, 2.0).unwrap(), keys[2], 1e-15));
    assert_eq!(interp::squad(&keys, 2.5).unwrap_err().code, ErrorCode::OutOfRange);
    // Keys of either sign give the same curve.
    let flipped = [keys[0], -keys[1], keys[2]];
    assert!(same(interp::squad(&keys, 0.7).unwrap(), interp::squad(&flipped, 0.7).unwrap(), 1e-12));
    // Rotation vector of the identity, and of exactly π.
    assert_eq!(ops::to_rotation_vector(DQuat::IDENTITY).unwrap(), DVec3::ZERO);
    let pi = ops::to_rotation_vector(DQuat::from_xyzw(0.0, 1.0, 0.0, 0.0)).unwrap();
    assert!((pi - DVec3::Y * std::f64::consts::PI).length() < 1e-15);
}

#[test]
fn bulk_compose_and_normalize_match_the_f64_core() {
    let mut rng = Rng::new(5);
    let n = 11; // two groups of 4 and a tail of 3
    let mut p = vec![0.0f32; 3 * n];
    let mut q = vec![0.0f32; 4 * n];
    let mut s = vec![0.0f32; 3 * n];
    for i in 0..n {
        let r = ops::random_rotation(&mut rng);
        q[4 * i..4 * i + 4].copy_from_slice(&r.as_quat().to_array());
        for k in 0..3 {
            p[3 * i + k] = (i as f32) - 2.0 * k as f32;
            s[3 * i + k] = 0.5 + (i + k) as f32 * 0.25;
        }
    }
    let mut out = vec![0.0f32; 16 * n];
    // SAFETY: the vectors hold n elements each; out does not overlap them.
    unsafe { bulk::compose_raw(p.as_ptr(), q.as_ptr(), s.as_ptr(), out.as_mut_ptr(), n) };
    for i in 0..n {
        let v = |b: &[f32]| DVec3::new(b[3 * i].into(), b[3 * i + 1].into(), b[3 * i + 2].into());
        let qi = DQuat::from_xyzw(q[4 * i].into(), q[4 * i + 1].into(), q[4 * i + 2].into(), q[4 * i + 3].into());
        let m = trs::compose(v(&p), qi, v(&s)).unwrap();
        for k in 0..16 {
            assert!((f64::from(out[16 * i + k]) - m[k]).abs() < 1e-5 * m[k].abs().max(1.0), "element {i}, {k}");
        }
    }
    let mut scaled: Vec<f32> = q.iter().map(|x| x * 3.0).collect();
    scaled[8..12].copy_from_slice(&[0.0; 4]);
    let copy = scaled.clone();
    // SAFETY: in place over n quaternions.
    unsafe { bulk::normalize_raw(scaled.as_ptr(), scaled.as_mut_ptr(), n) };
    for i in 0..n {
        let expected = if i == 2 { [0.0, 0.0, 0.0, 1.0] } else { [0, 1, 2, 3].map(|k| q[4 * i + k]) };
        for k in 0..4 {
            assert!((scaled[4 * i + k] - expected[k]).abs() < 1e-6, "element {i}: {:?} from {:?}", &scaled[4 * i..4 * i + 4], &copy[4 * i..4 * i + 4]);
        }
    }
}

#[test]
fn bulk_normalize_of_huge_and_tiny_f32_quaternions_is_their_direction() {
    // Squares of f32 components over ~1.8e19 overflow and under ~1e-19 vanish or lose digits:
    // these once came out as 0, the identity, or 0.99974. In a group of 4 and in the tail.
    let cases: [[f32; 4]; 7] = [
        [2e19, 0.0, 0.0, 0.0],
        [1e-25, 0.0, 0.0, 0.0],
        [1e-21, 0.0, 0.0, 0.0],
        [3e38, -3e38, 0.0, 0.0],
        [0.0, 0.0, 1e-40, 0.0], // subnormal
        [0.0, 0.6, 0.0, 0.8],   // plain, beside them
        [0.0, 0.0, 0.0, 0.0],   // zero: the identity
    ];
    let expected: [[f32; 4]; 7] = [
        [1.0, 0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0, 0.0],
        [std::f32::consts::FRAC_1_SQRT_2, -std::f32::consts::FRAC_1_SQRT_2, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.6, 0.0, 0.8],
        [0.0, 0.0, 0.0, 1.0],
    ];
    let mut q: Vec<f32> = cases.iter().flatten().copied().collect();
    // SAFETY: in place over 7 quaternions (a group of 4 and a tail of 3).
    unsafe { bulk::normalize_raw(q.as_ptr(), q.as_mut_ptr(), cases.len()) };
    for (i, e) in expected.iter().enumerate() {
        for k in 0..4 {
            assert!((q[4 * i + k] - e[k]).abs() < 1e-6, "case {i}: {:?}", &q[4 * i..4 * i + 4]);
        }
    }
}
