//! Tests of the bulk kernels against hand-written f64 references.

use super::*;
use proptest::prelude::*;

type Q64 = [f64; 4]; // x, y, z, w

/// Hand-written f64 Hamilton product, (x, y, z, w) order.
fn hamilton(a: Q64, b: Q64) -> Q64 {
    let [x1, y1, z1, w1] = a;
    let [x2, y2, z2, w2] = b;
    [
        w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
        w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
        w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
        w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
    ]
}

/// Hand-written f64 q p q* with p = (v, 0).
fn rotate_ref(q: Q64, v: [f64; 3]) -> [f64; 3] {
    let conj = [-q[0], -q[1], -q[2], q[3]];
    let r = hamilton(hamilton(q, [v[0], v[1], v[2], 0.0]), conj);
    [r[0], r[1], r[2]]
}

fn dot(a: Q64, b: Q64) -> f64 {
    a.iter().zip(b.iter()).map(|(x, y)| x * y).sum()
}

/// Exact closed-form shortest-path slerp in f64 (acos, sin), with the limit weights
/// (1 − u, u) only where θ is exactly 0.
fn slerp_ref(a: Q64, b: Q64, u: f64) -> Q64 {
    let mut b = b;
    let mut c = dot(a, b);
    if c < 0.0 {
        b = b.map(|x| -x);
        c = -c;
    }
    let theta = c.min(1.0).acos();
    let (wa, wb) = if theta == 0.0 {
        (1.0 - u, u)
    } else {
        let s = theta.sin();
        (((1.0 - u) * theta).sin() / s, (u * theta).sin() / s)
    };
    [0, 1, 2, 3].map(|i| wa * a[i] + wb * b[i])
}

fn to64<const N: usize>(q: [f32; N]) -> [f64; N] {
    q.map(f64::from)
}

fn quat_at(buf: &[f32], i: usize) -> [f32; 4] {
    [buf[4 * i], buf[4 * i + 1], buf[4 * i + 2], buf[4 * i + 3]]
}

/// splitmix64: a tiny deterministic generator, so the accuracy sweep is reproducible.
struct Rng(u64);
impl Rng {
    fn next_f64(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }
    /// A uniformly distributed unit quaternion (Shoemake), in f64.
    fn unit_quat(&mut self) -> Q64 {
        let (u1, u2, u3) = (self.next_f64(), self.next_f64(), self.next_f64());
        let tau = std::f64::consts::TAU;
        let (r1, r2) = ((1.0 - u1).sqrt(), u1.sqrt());
        [
            r1 * (tau * u2).sin(),
            r1 * (tau * u2).cos(),
            r2 * (tau * u3).sin(),
            r2 * (tau * u3).cos(),
        ]
    }
}

/// Rounds an f64 quaternion to f32 and renormalizes it in f32: a "unit" f32 quaternion
/// as a GPU buffer holds one.
fn unit32(q: Q64) -> [f32; 4] {
    let q = Quat::from_array(q.map(|x| x as f32)).normalize();
    q.to_array()
}

/// `a` composed with a rotation of `angle` about a random axis: a partner at a
/// controlled distance.
fn near(rng: &mut Rng, a: Q64, angle: f64) -> Q64 {
    let axis = rng.unit_quat();
    let n = (axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]).sqrt();
    let (s, c) = (angle * 0.5).sin_cos();
    hamilton(a, [axis[0] / n * s, axis[1] / n * s, axis[2] / n * s, c])
}

fn max_diff(got: [f32; 4], want: Q64) -> f64 {
    got.iter()
        .zip(want.iter())
        .map(|(g, w)| (f64::from(*g) - w).abs())
        .fold(0.0, f64::max)
}

/// Runs the kernel on one batch and returns the max component error against the
/// exact f64 slerp.
fn batch_error(a: &[[f32; 4]], b: &[[f32; 4]], u: f32) -> f64 {
    let fa: Vec<f32> = a.iter().flatten().copied().collect();
    let fb: Vec<f32> = b.iter().flatten().copied().collect();
    let mut out = vec![0.0; fa.len()];
    slerp(&fa, &fb, u, &mut out).unwrap();
    (0..a.len())
        .map(|i| {
            max_diff(
                quat_at(&out, i),
                slerp_ref(to64(a[i]), to64(b[i]), f64::from(u)),
            )
        })
        .fold(0.0, f64::max)
}

#[test]
fn multiply_matches_hamilton_product() {
    // i j = k, j i = −k, and a general pair.
    let a = [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.5, -1.0, 2.0, 0.25];
    let b = [
        0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, -0.75, 0.5, 1.5, -2.0,
    ];
    let mut out = [0.0; 12];
    multiply(&a, &b, &mut out).unwrap();
    assert_eq!(quat_at(&out, 0), [0.0, 0.0, 1.0, 0.0]);
    assert_eq!(quat_at(&out, 1), [0.0, 0.0, -1.0, 0.0]);
    let want = hamilton(to64(quat_at(&a, 2)), to64(quat_at(&b, 2)));
    assert!(max_diff(quat_at(&out, 2), want) < 1e-6);
}

#[test]
fn rotate_matches_q_p_q_conjugate() {
    // 90° about z takes x to y.
    let h = std::f32::consts::FRAC_1_SQRT_2;
    let q = [0.0, 0.0, h, h];
    let v = [1.0, 0.0, 0.0];
    let mut out = [0.0; 3];
    rotate(&q, &v, &mut out).unwrap();
    assert!((out[0]).abs() < 1e-6 && (out[1] - 1.0).abs() < 1e-6 && out[2].abs() < 1e-6);
}

#[test]
fn rotate_of_non_unit_q_scales_by_norm_squared() {
    // Documented: the kernel is q p q*, which is q p q⁻¹ only for unit q.
    let q = [0.0, 0.0, 0.0, 2.0];
    let mut out = [0.0; 3];
    rotate(&q, &[1.0, 2.0, 3.0], &mut out).unwrap();
    assert_eq!(out, [4.0, 8.0, 12.0]);
}

#[test]
fn in_place_multiply_out_is_a_and_out_is_b() {
    let mut rng = Rng(1);
    let a: Vec<f32> = (0..7).flat_map(|_| unit32(rng.unit_quat())).collect();
    let b: Vec<f32> = (0..7).flat_map(|_| unit32(rng.unit_quat())).collect();
    let mut want = vec![0.0; a.len()];
    multiply(&a, &b, &mut want).unwrap();

    let mut buf = a.clone();
    let p = buf.as_mut_ptr();
    unsafe { multiply_raw(p, b.as_ptr(), p, 7) };
    assert_eq!(buf, want);

    let mut buf = b.clone();
    let p = buf.as_mut_ptr();
    unsafe { multiply_raw(a.as_ptr(), p, p, 7) };
    assert_eq!(buf, want);

    // a · a in place, all three pointers equal.
    let mut sq = vec![0.0; a.len()];
    multiply(&a, &a, &mut sq).unwrap();
    let mut buf = a.clone();
    let p = buf.as_mut_ptr();
    unsafe { multiply_raw(p, p, p, 7) };
    assert_eq!(buf, sq);
}

#[test]
fn in_place_rotate_out_is_v() {
    let mut rng = Rng(2);
    let q: Vec<f32> = (0..7).flat_map(|_| unit32(rng.unit_quat())).collect();
    let v: Vec<f32> = (0..21)
        .map(|_| (rng.next_f64() * 4.0 - 2.0) as f32)
        .collect();
    let mut want = vec![0.0; v.len()];
    rotate(&q, &v, &mut want).unwrap();
    let mut buf = v.clone();
    let p = buf.as_mut_ptr();
    unsafe { rotate_raw(q.as_ptr(), p, p, 7) };
    assert_eq!(buf, want);
}

#[test]
fn in_place_slerp_out_is_a_and_out_is_b() {
    // 11 = two full groups of 4 and a tail of 3: both code paths in place.
    let mut rng = Rng(3);
    let a: Vec<f32> = (0..11).flat_map(|_| unit32(rng.unit_quat())).collect();
    let b: Vec<f32> = (0..11).flat_map(|_| unit32(rng.unit_quat())).collect();
    let mut want = vec![0.0; a.len()];
    slerp(&a, &b, 0.3, &mut want).unwrap();

    let mut buf = a.clone();
    let p = buf.as_mut_ptr();
    unsafe { slerp_raw(p, b.as_ptr(), 0.3, p, 11) };
    assert_eq!(buf, want);

    let mut buf = b.clone();
    let p = buf.as_mut_ptr();
    unsafe { slerp_raw(a.as_ptr(), p, 0.3, p, 11) };
    assert_eq!(buf, want);
}

#[test]
fn slerp_tail_matches_full_groups() {
    // The zero-padded tail must compute exactly what a full group computes.
    let mut rng = Rng(4);
    let a: Vec<f32> = (0..9).flat_map(|_| unit32(rng.unit_quat())).collect();
    let b: Vec<f32> = (0..9).flat_map(|_| unit32(rng.unit_quat())).collect();
    let mut all = vec![0.0; a.len()];
    slerp(&a, &b, 0.7, &mut all).unwrap();
    for i in 0..9 {
        let mut one = [0.0; 4];
        slerp(&a[4 * i..4 * i + 4], &b[4 * i..4 * i + 4], 0.7, &mut one).unwrap();
        assert_eq!(one, quat_at(&all, i), "element {i}");
    }
}

#[test]
fn slerp_accuracy_sweep() {
    // Random pairs, near-parallel and near-antipodal pairs at many distances, the
    // worst case for the polynomial (cos θ → 0, a half-turn apart), and u at the ends
    // and inside.
    let mut rng = Rng(5);
    let mut a = Vec::new();
    let mut b = Vec::new();
    for _ in 0..4000 {
        let qa = rng.unit_quat();
        a.push(unit32(qa));
        b.push(unit32(rng.unit_quat()));
        for angle in [
            0.0,
            1e-7,
            1e-5,
            1e-3,
            0.1 * rng.next_f64(),
            std::f64::consts::PI * rng.next_f64(),
        ] {
            let qb = near(&mut rng, qa, angle);
            a.push(unit32(qa));
            b.push(unit32(qb)); // near-parallel
            a.push(unit32(qa));
            b.push(unit32(qb.map(|x| -x))); // near-antipodal
        }
        // θ near π/2 (cos θ near 0): the far end of the polynomial's domain.
        let angle = std::f64::consts::PI * (1.0 - 1e-3 * rng.next_f64());
        let qb = near(&mut rng, qa, angle);
        a.push(unit32(qa));
        b.push(unit32(qb));
    }
    // 0.5 and its f32 neighbours: where the kernel switches half-arcs.
    let mut us = vec![
        0.0,
        1.0,
        0.5,
        0.499_999_97,
        0.500_000_06,
        0.25,
        0.75,
        1e-3,
        1.0 - 1e-3,
        1e-7,
    ];
    us.extend((0..20).map(|_| rng.next_f64() as f32));
    let mut worst = (0.0, 0.0);
    for &u in &us {
        let e = batch_error(&a, &b, u);
        if e > worst.0 {
            worst = (e, u);
        }
    }
    println!(
        "slerp max component error vs exact f64: {:.3e} (at u = {})",
        worst.0, worst.1
    );
    assert!(
        worst.0 <= 1e-6,
        "max error {:e} at u = {}",
        worst.0,
        worst.1
    );
}

#[test]
fn eberly_polynomial_alone_needs_the_half_angle_step() {
    // Why slerp_raw halves the arc: in exact f64 arithmetic the 8-term polynomial errs
    // by ~1.9e-5 on θ ∈ [0, π/2] but by ~1.4e-8 on θ ∈ [0, π/4].
    let poly = |s: f64, x: f64| {
        eberly_coefficients(s)
            .iter()
            .fold(0.0, |acc, c| acc * (x - 1.0) + c)
    };
    let exact = |s: f64, x: f64| {
        let th = x.acos();
        if th == 0.0 {
            s
        } else {
            (s * th).sin() / th.sin()
        }
    };
    let max_err = |x_min: f64| {
        let mut m: f64 = 0.0;
        for i in 0..=200 {
            let x = x_min + (1.0 - x_min) * f64::from(i) / 200.0;
            for j in 0..=100 {
                let s = f64::from(j) / 100.0;
                m = m.max((poly(s, x) - exact(s, x)).abs());
            }
        }
        m
    };
    let full = max_err(0.0);
    let half = max_err(std::f64::consts::FRAC_1_SQRT_2);
    println!("8-term polynomial error: {full:.2e} on [0, π/2], {half:.2e} on [0, π/4]");
    assert!(full > 1e-5 && full < 2e-5, "{full:e}");
    assert!(half < 2e-8, "{half:e}");
    // The ends are exact.
    assert_eq!(poly(1.0, 0.3), 1.0);
    assert_eq!(poly(0.0, 0.3), 0.0);
}

#[test]
fn slerp_ends_are_exact() {
    let mut rng = Rng(6);
    let a: Vec<f32> = (0..6).flat_map(|_| unit32(rng.unit_quat())).collect();
    let b: Vec<f32> = (0..6).flat_map(|_| unit32(rng.unit_quat())).collect();
    let mut out = vec![0.0; a.len()];
    slerp(&a, &b, 0.0, &mut out).unwrap();
    for i in 0..6 {
        for (o, x) in quat_at(&out, i).iter().zip(quat_at(&a, i)) {
            assert_eq!(*o, x, "u = 0 gives a, element {i}");
        }
    }
    slerp(&a, &b, 1.0, &mut out).unwrap();
    for i in 0..6 {
        let sign = if dot(to64(quat_at(&a, i)), to64(quat_at(&b, i))) < 0.0 {
            -1.0
        } else {
            1.0
        };
        for (o, x) in quat_at(&out, i).iter().zip(quat_at(&b, i)) {
            assert_eq!(*o, sign * x, "u = 1 gives ±b, element {i}");
        }
    }
}

#[test]
fn slerp_identical_and_antipodal_inputs_give_a() {
    let mut rng = Rng(7);
    let q = unit32(rng.unit_quat());
    let neg = q.map(|x| -x);
    for u in [0.0, 0.3, 0.5, 1.0] {
        for other in [q, neg] {
            let mut out = [0.0; 4];
            slerp(&q, &other, u, &mut out).unwrap();
            // a = −b is the same rotation, so the short path stays at a.
            assert!(
                max_diff(out, to64(q)) < 1e-6,
                "u = {u}, b = {other:?}: {out:?}"
            );
        }
    }
}

#[test]
fn length_errors_name_the_lengths() {
    let mut out = [0.0; 8];
    let e = multiply(&[0.0; 7], &[0.0; 8], &mut out).unwrap_err();
    assert_eq!(e.code, ErrorCode::InvalidArgument);
    assert!(e.message().contains('7'), "{}", e.message());
    let e = multiply(&[0.0; 8], &[0.0; 4], &mut out).unwrap_err();
    assert_eq!(e.code, ErrorCode::InvalidArgument);
    assert!(
        e.message().contains('8') && e.message().contains('4'),
        "{}",
        e.message()
    );
    let e = slerp(&[0.0; 8], &[0.0; 8], 0.5, &mut [0.0; 12]).unwrap_err();
    assert!(e.message().contains("12"), "{}", e.message());
    let e = rotate(&[0.0; 8], &[0.0; 7], &mut [0.0; 6]).unwrap_err();
    assert_eq!(e.code, ErrorCode::InvalidArgument);
    assert!(e.message().contains('7'), "{}", e.message());
    let e = rotate(&[0.0; 8], &[0.0; 9], &mut [0.0; 9]).unwrap_err();
    assert!(
        e.message().contains('8') && e.message().contains('9'),
        "{}",
        e.message()
    );
    let e = rotate(&[0.0; 8], &[0.0; 6], &mut [0.0; 3]).unwrap_err();
    assert!(
        e.message().contains('6') && e.message().contains('3'),
        "{}",
        e.message()
    );
    // Empty buffers are fine.
    assert!(multiply(&[], &[], &mut []).is_ok());
    assert!(rotate(&[], &[], &mut []).is_ok());
    assert!(slerp(&[], &[], 0.5, &mut []).is_ok());
}

#[test]
fn u_errors_name_u() {
    let a = [0.0, 0.0, 0.0, 1.0];
    let mut out = [0.0; 4];
    for (u, code, text) in [
        (f32::NAN, ErrorCode::NotFinite, "NaN"),
        (f32::INFINITY, ErrorCode::NotFinite, "Infinity"),
        (-0.5, ErrorCode::OutOfRange, "-0.5"),
        (1.5, ErrorCode::OutOfRange, "1.5"),
    ] {
        let e = slerp(&a, &a, u, &mut out).unwrap_err();
        assert_eq!(e.code, code, "u = {u}");
        assert!(
            e.message().contains("u ") && e.message().contains(text),
            "{}",
            e.message()
        );
    }
    assert!(slerp(&a, &a, -0.0, &mut out).is_ok());
}

fn unit_quat_strategy() -> impl Strategy<Value = [f32; 4]> {
    (0.0..1.0f64, 0.0..1.0f64, 0.0..1.0f64).prop_map(|(u1, u2, u3)| {
        let tau = std::f64::consts::TAU;
        let (r1, r2) = ((1.0 - u1).sqrt(), u1.sqrt());
        unit32([
            r1 * (tau * u2).sin(),
            r1 * (tau * u2).cos(),
            r2 * (tau * u3).sin(),
            r2 * (tau * u3).cos(),
        ])
    })
}

proptest! {
    #[test]
    fn prop_multiply_matches_f64(a in prop::array::uniform4(-4.0f32..4.0), b in prop::array::uniform4(-4.0f32..4.0)) {
        let mut out = [0.0; 4];
        multiply(&a, &b, &mut out).unwrap();
        let want = hamilton(to64(a), to64(b));
        let l1 = |q: [f32; 4]| q.iter().map(|x| f64::from(x.abs())).sum::<f64>();
        // Each component sums 4 products: a few f32 ulps of Σ|a_i| Σ|b_j|.
        let tol = 8.0 * f64::from(f32::EPSILON) * l1(a) * l1(b);
        prop_assert!(max_diff(out, want) <= tol, "{out:?} vs {want:?}");
    }

    #[test]
    fn prop_rotate_matches_f64(
        pairs in prop::collection::vec((unit_quat_strategy(), prop::array::uniform3(-100.0f32..100.0)), 0..10),
    ) {
        // 0..10 elements: empty, tail only, full groups, and groups plus a tail.
        let q: Vec<f32> = pairs.iter().flat_map(|(q, _)| *q).collect();
        let v: Vec<f32> = pairs.iter().flat_map(|(_, v)| *v).collect();
        let mut out = vec![0.0; v.len()];
        rotate(&q, &v, &mut out).unwrap();
        for (i, (qi, vi)) in pairs.iter().enumerate() {
            let want = rotate_ref(to64(*qi), to64(*vi));
            let n = to64(*vi).iter().map(|x| x * x).sum::<f64>().sqrt();
            for k in 0..3 {
                let got = f64::from(out[3 * i + k]);
                prop_assert!((got - want[k]).abs() <= 16.0 * f64::from(f32::EPSILON) * n,
                    "element {i}: {got} vs {want:?}");
            }
        }
    }

    #[test]
    fn prop_slerp_within_1e6(a in unit_quat_strategy(), b in unit_quat_strategy(), u in 0.0f32..=1.0, flip in any::<bool>()) {
        let b = if flip { b.map(|x| -x) } else { b };
        let mut out = [0.0; 4];
        slerp(&a, &b, u, &mut out).unwrap();
        let err = max_diff(out, slerp_ref(to64(a), to64(b), f64::from(u)));
        prop_assert!(err <= 1e-6, "error {err:e}");
    }
}
