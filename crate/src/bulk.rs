//! f32 bulk kernels over flat buffers: the math behind the JavaScript `multiplyBuffers`,
//! `rotateBuffer` and `slerpBuffers`.
//!
//! Layout: a quaternion is 4 consecutive f32 in the order x, y, z, w (glam, three.js and
//! GPU buffers); a vector is 3 consecutive f32 x, y, z. Element i of a buffer starts at
//! float 4i (quaternions) or 3i (vectors).
//!
//! The `*_raw` kernels take raw pointers because the wasm binding hands them pointers into
//! WASM memory, and because `out` may be the very buffer of an input (in-place): two
//! Rust slices cannot express that. Each kernel reads all inputs of an element (of a group
//! of 4 elements, for rotate and slerp) before it writes that element's output, so exact
//! aliasing is safe. The safe slice wrappers [`multiply`], [`rotate`] and [`slerp`] validate lengths
//! and `u`, then call the kernels.
//!
//! The kernels do not check for NaN, ±∞ or unit norm: that would cost a pass over the data,
//! and GPU-style buffers are trusted. Non-finite inputs give non-finite outputs, never a
//! panic.
//!
//! Speed: built with `-C target-feature=+simd128`, glam's f32 [`Quat`], [`Vec4`] and
//! [`Mat4`] are 128-bit wasm SIMD values, so all three kernels compile to `f32x4`
//! instructions with no calls in their loops. All three work on 4 elements at a time, one
//! per lane, which beat per-element glam (multiply: 1.5 vs 1.5–2.5 ns an element in cache;
//! rotate: ~1.6× faster than a `Quat::mul_vec3a` loop; slerp: ~9× faster than glam's
//! acos/sin `Quat::slerp`, measured in Node 20). Over 1M elements multiply is within ~15%
//! of the machine's memory-copy speed for the 48 MB it moves (`npm run bench` prints it).

use crate::error::{Error, ErrorCode, Result};
use glam::{Mat4, Quat, Vec4};
use std::ptr;

/// Floats per quaternion (x, y, z, w).
const QUAT: usize = 4;
/// Floats per vector (x, y, z).
const VEC3: usize = 3;

/// Reads 4 floats. Unaligned on purpose: the pointers come from a `Vec<f32>` (4-byte
/// aligned, not 16), and on wasm `v128.load` accepts any alignment at no cost.
#[inline(always)]
unsafe fn load4(p: *const f32) -> [f32; 4] {
    ptr::read_unaligned(p.cast::<[f32; 4]>())
}

/// Writes 4 floats (see [`load4`] about alignment).
#[inline(always)]
unsafe fn store4(p: *mut f32, v: [f32; 4]) {
    ptr::write_unaligned(p.cast::<[f32; 4]>(), v);
}

/// Hamilton products of quaternion buffers: out_i = a_i · b_i (glam f32 `Quat * Quat`).
///
/// As rotations, a_i · b_i applies b_i first, then a_i.
///
/// # Safety
/// - `a`, `b` must be valid for reads and `out` valid for writes of `count` quaternions
///   (`4 * count` f32 each); 4-byte alignment is enough.
/// - `out` may be exactly equal to `a` and/or `b` (in-place), and `a` may equal `b`; `out`
///   must not partially overlap an input (e.g. start 1 float after it).
pub unsafe fn multiply_raw(a: *const f32, b: *const f32, out: *mut f32, count: usize) {
    const QS: usize = 4 * QUAT;
    let full = count / 4;
    for g in 0..full {
        // Both groups of 4 are read before any of it is written: in-place is safe.
        let r = multiply4(load_quat4(a.add(g * QS)), load_quat4(b.add(g * QS)));
        for (k, q) in r.iter().enumerate() {
            store4(out.add(g * QS + k * QUAT), q.to_array());
        }
    }
    for i in full * 4..count {
        let o = i * QUAT;
        let qa = Quat::from_array(load4(a.add(o)));
        let qb = Quat::from_array(load4(b.add(o)));
        store4(out.add(o), (qa * qb).to_array());
    }
}

/// 4 Hamilton products, one pair per SIMD lane (structure of arrays): with x, y, z, w each
/// in its own register the product is 16 multiplies and 12 adds for all four, where glam's
/// per-element `Quat * Quat` spends most of its instructions on shuffles and sign flips.
#[inline(always)]
fn multiply4(a: [Vec4; 4], b: [Vec4; 4]) -> [Vec4; 4] {
    let a = Mat4::from_cols(a[0], a[1], a[2], a[3]).transpose();
    let b = Mat4::from_cols(b[0], b[1], b[2], b[3]).transpose();
    let (ax, ay, az, aw) = (a.x_axis, a.y_axis, a.z_axis, a.w_axis);
    let (bx, by, bz, bw) = (b.x_axis, b.y_axis, b.z_axis, b.w_axis);
    let x = aw * bx + ax * bw + ay * bz - az * by;
    let y = aw * by - ax * bz + ay * bw + az * bx;
    let z = aw * bz + ax * by - ay * bx + az * bw;
    let w = aw * bw - ax * bx - ay * by - az * bz;
    let r = Mat4::from_cols(x, y, z, w).transpose();
    [r.x_axis, r.y_axis, r.z_axis, r.w_axis]
}

/// Rotates vectors by quaternions: out_i = q_i p_i q_i⁻¹ with p_i = (0, v_i).
///
/// The quaternions are assumed **unit**, as in GPU and three.js buffers: for a unit q,
/// q⁻¹ = q*, and the kernel computes q p q*, expanded as
/// (w² − u·u) v + 2 (u·v) u + 2 w (u × v) with q = (w, u) (the formula of glam's
/// `Quat::mul_vec3a`, evaluated 4 elements at a time). A non-unit q is not normalized
/// here (that would cost a square root per element): the result is then q p q*, which is
/// the rotation scaled by ‖q‖². Normalize the buffer first if in doubt.
///
/// # Safety
/// - `q` must be valid for reads of `count` quaternions (`4 * count` f32), `v` for reads
///   and `out` for writes of `count` vectors (`3 * count` f32); 4-byte alignment is enough.
/// - `out` may be exactly equal to `v` (in-place); it must not overlap `q` at all, nor
///   partially overlap `v`.
pub unsafe fn rotate_raw(q: *const f32, v: *const f32, out: *mut f32, count: usize) {
    const QS: usize = 4 * QUAT;
    const VS: usize = 4 * VEC3;
    let full = count / 4;
    for g in 0..full {
        // A whole group of 4 is read before any of it is written: in-place is safe.
        let r = rotate4(
            load_quat4(q.add(g * QS)),
            ptr::read_unaligned(v.add(g * VS).cast()),
        );
        ptr::write_unaligned(out.add(g * VS).cast::<[f32; VS]>(), r);
    }
    let rest = count % 4;
    if rest > 0 {
        // Zero-padded locals, as in slerp_raw: the same 4-lane code, only `rest` written.
        let mut tq = [0.0f32; QS];
        let mut tv = [0.0f32; VS];
        ptr::copy_nonoverlapping(q.add(full * QS), tq.as_mut_ptr(), rest * QUAT);
        ptr::copy_nonoverlapping(v.add(full * VS), tv.as_mut_ptr(), rest * VEC3);
        let r = rotate4(load_quat4(tq.as_ptr()), tv);
        ptr::copy_nonoverlapping(r.as_ptr(), out.add(full * VS), rest * VEC3);
    }
}

/// Rotates 4 vectors by 4 quaternions, one pair per SIMD lane (structure of arrays):
/// ((w² − u·u) v + 2 (u·v) u + 2 w (u × v)), the formula of glam's `mul_vec3a`, which is
/// q p q* for any q.
///
/// Lanes instead of one `mul_vec3a` per element because a 3-float vector fills only 3 of
/// 4 lanes and `mul_vec3a` spends most of its instructions on shuffles for the dot and
/// cross products; with x, y, z each in its own register those are plain multiply-adds.
#[inline(always)]
fn rotate4(q: [Vec4; 4], v: [f32; 12]) -> [f32; 12] {
    let q = Mat4::from_cols(q[0], q[1], q[2], q[3]).transpose();
    let (qx, qy, qz, qw) = (q.x_axis, q.y_axis, q.z_axis, q.w_axis);
    let vx = Vec4::new(v[0], v[3], v[6], v[9]);
    let vy = Vec4::new(v[1], v[4], v[7], v[10]);
    let vz = Vec4::new(v[2], v[5], v[8], v[11]);
    let s = qw * qw - (qx * qx + qy * qy + qz * qz);
    let d = (qx * vx + qy * vy + qz * vz) * 2.0;
    let w2 = qw * 2.0;
    let rx = vx * s + qx * d + (qy * vz - qz * vy) * w2;
    let ry = vy * s + qy * d + (qz * vx - qx * vz) * w2;
    let rz = vz * s + qz * d + (qx * vy - qy * vx) * w2;
    let (x, y, z) = (rx.to_array(), ry.to_array(), rz.to_array());
    [
        x[0], y[0], z[0], x[1], y[1], z[1], x[2], y[2], z[2], x[3], y[3], z[3],
    ]
}

/// The μ correction of the last polynomial term, from Eberly (2011): scaling the last
/// term stands in for the truncated tail of the series and lowers its maximum error.
const EBERLY_MU: f64 = 1.852_981_092_408_30;

/// u_i = 1 / (i (2i + 1)) for i = 1..=8, the last one times μ (Eberly 2011).
const EBERLY_U: [f64; 8] = [
    1.0 / (1.0 * 3.0),
    1.0 / (2.0 * 5.0),
    1.0 / (3.0 * 7.0),
    1.0 / (4.0 * 9.0),
    1.0 / (5.0 * 11.0),
    1.0 / (6.0 * 13.0),
    1.0 / (7.0 * 15.0),
    EBERLY_MU / (8.0 * 17.0),
];

/// v_i = i / (2i + 1) for i = 1..=8, the last one times μ (Eberly 2011).
const EBERLY_V: [f64; 8] = [
    1.0 / 3.0,
    2.0 / 5.0,
    3.0 / 7.0,
    4.0 / 9.0,
    5.0 / 11.0,
    6.0 / 13.0,
    7.0 / 15.0,
    EBERLY_MU * 8.0 / 17.0,
];

/// Coefficients, highest power first, of Eberly's polynomial for sin(sθ) / sin θ in
/// y = cos θ − 1, for s in [0, 1]:
///
/// s (1 + α₁y (1 + α₂y (1 + … (1 + α₈y)))) with α_i = u_i s² − v_i,
///
/// expanded to Σₖ cₖ yᵏ with cₖ = s ∏_{i≤k} α_i. The same polynomial as the paper's nested
/// form, re-associated: u is one value for the whole batch, so the s-dependent cₖ are
/// computed once per call (in f64, then rounded), leaving one multiply-add per term and
/// element in the loop.
///
/// Exact ends: α₁ = u₁ − v₁ = 0 exactly at s = 1, so the polynomial is ≡ 1 there, and ≡ 0
/// at s = 0. This is what makes the slerp ends exact.
fn eberly_coefficients(s: f64) -> [f64; 9] {
    let mut c = [0.0; 9];
    let mut product = s;
    c[8] = s;
    for (k, (u, v)) in EBERLY_U.iter().zip(EBERLY_V.iter()).enumerate() {
        product *= u * s * s - v;
        // c[7 − k] is the coefficient of y^(k+1): highest power first, for Horner.
        if let Some(slot) = c.get_mut(7 - k) {
            *slot = product;
        }
    }
    c
}

/// [`eberly_coefficients`] rounded to f32 and splatted to 4 lanes.
fn lanes(c: [f64; 9]) -> [Vec4; 9] {
    c.map(|ck| Vec4::splat(ck as f32))
}

/// Evaluates a polynomial (coefficients highest power first) at 4 lanes of y by Horner.
///
/// For s in [0, 1] every α_i ≤ 0 and y ≤ 0, so all terms have the same sign: no
/// cancellation, and f32 Horner loses only a few ulps.
#[inline(always)]
fn horner(c: &[Vec4; 9], y: Vec4) -> Vec4 {
    c.iter().skip(1).fold(c[0], |acc, &ck| acc * y + ck)
}

/// The per-batch state of [`slerp_raw`].
///
/// Why a half-angle step: over the full shortest-path range θ ∈ [0, π/2] the 8-term
/// polynomial is only accurate to ~1.9e-5 (its error peaks at cos θ → 0), short of the
/// 1e-6 this crate promises. On θ ∈ [0, π/4] it is accurate to ~1.4e-8. So the arc from a
/// to b′ = ±b is split at its midpoint m = (a + b′) / (2 cos(θ/2)), and the kernel slerps
/// over one half-arc of angle θ/2 ≤ π/4 with parameter s: from a to m with s = 2u for
/// u ≤ ½, from m to b′ with s = 2u − 1 above. Since u is one value for the batch, which
/// half is known once per call, not per element. cos(θ/2) = √((1 + cos θ)/2) needs one
/// square root; the identity is exact, so only rounding is added.
struct SlerpPoly {
    /// Coefficients of sin((1 − s)φ) / sin φ (the weight of the half-arc's start), φ = θ/2.
    start: [Vec4; 9],
    /// Coefficients of sin(sφ) / sin φ (the weight of the half-arc's end).
    end: [Vec4; 9],
    /// Whether u > ½, i.e. the half-arc is m → b′ rather than a → m.
    upper: bool,
}

impl SlerpPoly {
    fn new(u: f32) -> Self {
        let u = f64::from(u);
        let upper = u > 0.5;
        // 2u and 2u − 1 are exact in f64, and so is 1 − s: the weights stay complementary.
        let s = if upper { 2.0 * u - 1.0 } else { 2.0 * u };
        SlerpPoly {
            start: lanes(eberly_coefficients(1.0 - s)),
            end: lanes(eberly_coefficients(s)),
            upper,
        }
    }

    /// Slerps 4 pairs at once, one pair per SIMD lane for the scalar math.
    #[inline(always)]
    fn slerp4(&self, a: [Vec4; 4], b: [Vec4; 4]) -> [Vec4; 4] {
        // The 4 dot products: multiply each pair, then transpose so that summing the 4
        // columns leaves pair j's dot product in lane j.
        let p = Mat4::from_cols(a[0] * b[0], a[1] * b[1], a[2] * b[2], a[3] * b[3]).transpose();
        let cos = p.x_axis + p.y_axis + p.z_axis + p.w_axis;
        // Shortest path: for cos < 0 slerp towards b′ = −b; the arc then has cos θ = |cos|.
        // |cos| ≥ 0 gives cos(θ/2) ≥ √½ for any input, so the division below is safe.
        let cos_half = ((cos.abs() + Vec4::ONE) * 0.5).sqrt();
        let y = cos_half - Vec4::ONE;
        let w_start = horner(&self.start, y);
        let w_end = horner(&self.end, y);
        // The weights of a and b′ with m = (a + b′) · k, k = 1 / (2 cos(θ/2)):
        // lower half  w_start·a + w_end·m   = (w_start + w_end·k)·a + (w_end·k)·b′,
        // upper half  w_start·m + w_end·b′  = (w_start·k)·a + (w_start·k + w_end)·b′.
        let k = Vec4::splat(0.5) / cos_half;
        let (wa, wb) = if self.upper {
            let shared = w_start * k;
            (shared, shared + w_end)
        } else {
            let shared = w_end * k;
            (w_start + shared, shared)
        };
        let wb = Vec4::select(cos.cmplt(Vec4::ZERO), -wb, wb);
        [
            a[0] * wa.x + b[0] * wb.x,
            a[1] * wa.y + b[1] * wb.y,
            a[2] * wa.z + b[2] * wb.z,
            a[3] * wa.w + b[3] * wb.w,
        ]
    }
}

/// Loads 4 consecutive quaternions.
#[inline(always)]
unsafe fn load_quat4(p: *const f32) -> [Vec4; 4] {
    [
        Vec4::from_array(load4(p)),
        Vec4::from_array(load4(p.add(QUAT))),
        Vec4::from_array(load4(p.add(2 * QUAT))),
        Vec4::from_array(load4(p.add(3 * QUAT))),
    ]
}

/// Shortest-path spherical linear interpolation of unit quaternion buffers, without trig:
/// out_i = slerp(a_i, ±b_i, u), with b_i negated when a_i · b_i < 0 (q and −q are the same
/// rotation; the negation takes the short way round).
///
/// The weights sin((1 − s)φ)/sin φ and sin(sφ)/sin φ come from the 8-term polynomial, with
/// the μ = 1.85298109240830 correction on the last term, of David Eberly, "A Fast and
/// Accurate Algorithm for Computing SLERP", *Journal of Graphics, GPU, and Game Tools*
/// 15(3), 2011 (<https://www.geometrictools.com/Documentation/FastAndAccurateSlerp.pdf>).
/// It has no division by sin θ, so near-parallel pairs need no nlerp fallback.
///
/// Accuracy: applied directly over θ ∈ [0, π/2] that polynomial is off by up to ~1.9e-5
/// (at θ → π/2, a half-turn apart). The kernel therefore applies it to half the arc,
/// φ = θ/2 ≤ π/4, where it is good to ~1.4e-8 (see `SlerpPoly`). Measured against the
/// exact f64 closed form (sin, acos) over random, near-parallel and near-antipodal unit
/// pairs, every component is within 1e-6 (2.1e-7 observed; see the tests). u = 0
/// gives a_i and u = 1 gives ±b_i exactly (up to the sign of zero components).
///
/// `u` is one value for the batch and must be in [0, 1] (the binding validates it;
/// outside, the polynomial is not accurate). The inputs are assumed unit, as slerp
/// requires; NaN and ±∞ propagate.
///
/// Quaternions are processed 4 at a time, one per SIMD lane for the weights; a tail of
/// fewer than 4 is padded with zeros in a local buffer.
///
/// # Safety
/// - `a`, `b` must be valid for reads and `out` valid for writes of `count` quaternions
///   (`4 * count` f32 each); 4-byte alignment is enough.
/// - `out` may be exactly equal to `a` and/or `b` (in-place), and `a` may equal `b`; `out`
///   must not partially overlap an input.
pub unsafe fn slerp_raw(a: *const f32, b: *const f32, u: f32, out: *mut f32, count: usize) {
    const GROUP: usize = 4 * QUAT;
    let poly = SlerpPoly::new(u);
    let full = count / 4;
    for g in 0..full {
        let o = g * GROUP;
        // A whole group of 4 is read before any of it is written: in-place is safe.
        let r = poly.slerp4(load_quat4(a.add(o)), load_quat4(b.add(o)));
        for (j, q) in r.iter().enumerate() {
            store4(out.add(o + j * QUAT), q.to_array());
        }
    }
    let rest = (count % 4) * QUAT;
    if rest > 0 {
        // Copy the tail into zero-padded locals so the same 4-lane code runs on it; zero
        // pairs give finite weights and their results are not written back.
        let o = full * GROUP;
        let mut ta = [0.0f32; GROUP];
        let mut tb = [0.0f32; GROUP];
        ptr::copy_nonoverlapping(a.add(o), ta.as_mut_ptr(), rest);
        ptr::copy_nonoverlapping(b.add(o), tb.as_mut_ptr(), rest);
        let r = poly.slerp4(load_quat4(ta.as_ptr()), load_quat4(tb.as_ptr()));
        let mut tr = [0.0f32; GROUP];
        for (chunk, q) in tr.chunks_exact_mut(QUAT).zip(r.iter()) {
            chunk.copy_from_slice(&q.to_array());
        }
        ptr::copy_nonoverlapping(tr.as_ptr(), out.add(o), rest);
    }
}

/// Floats per 4×4 matrix.
pub const MAT4: usize = 16;

/// Reads 4 consecutive 3-vectors as x, y, z lanes (one vector per lane).
#[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
#[inline(always)]
unsafe fn load_vec3x4(p: *const f32) -> [Vec4; 3] {
    let v: [f32; 12] = ptr::read_unaligned(p.cast());
    [
        Vec4::new(v[0], v[3], v[6], v[9]),
        Vec4::new(v[1], v[4], v[7], v[10]),
        Vec4::new(v[2], v[5], v[8], v[11]),
    ]
}

/// Column-major 4×4 matrices M_i = T(p_i) R(q_i) S(s_i) (three.js `Matrix4.compose`), f32,
/// 16 floats each: what an `InstancedMesh.instanceMatrix` holds. The quaternions are assumed
/// unit (as three.js assumes); 4 elements at a time, one per SIMD lane.
///
/// # Safety
/// - `p` and `s` must be valid for reads of `count` vectors (`3 * count` f32), `q` of `count`
///   quaternions (`4 * count` f32), and `out` valid for writes of `16 * count` f32.
/// - `out` must not overlap any input (it holds another kind of element).
pub unsafe fn compose_raw(p: *const f32, q: *const f32, s: *const f32, out: *mut f32, count: usize) {
    let full = count / 4;
    for g in 0..full {
        compose_group(p.add(g * 12), q.add(g * 16), s.add(g * 12), out.add(g * 4 * MAT4));
    }
    let rest = count % 4;
    if rest > 0 {
        // Zero-padded locals, as in rotate_raw: the same 4-lane code, only `rest` written.
        let (mut tp, mut tq, mut ts) = ([0.0f32; 12], [0.0f32; 16], [0.0f32; 12]);
        ptr::copy_nonoverlapping(p.add(full * 12), tp.as_mut_ptr(), rest * VEC3);
        ptr::copy_nonoverlapping(q.add(full * 16), tq.as_mut_ptr(), rest * QUAT);
        ptr::copy_nonoverlapping(s.add(full * 12), ts.as_mut_ptr(), rest * VEC3);
        let mut m = [0.0f32; 4 * MAT4];
        compose_group(tp.as_ptr(), tq.as_ptr(), ts.as_ptr(), m.as_mut_ptr());
        ptr::copy_nonoverlapping(m.as_ptr(), out.add(full * 4 * MAT4), rest * MAT4);
    }
}

#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
mod compose_simd;
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
use compose_simd::compose_group;

/// Matrices for elements 0..4 of `p` (12 f32), `q` (16 f32), `s` (12 f32) into `out` (64
/// f32); the portable body (the SIMD module has its own, with the same operations).
///
/// # Safety
/// The pointers must be valid for those reads and writes; `out` must not overlap an input.
#[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
#[inline(always)]
unsafe fn compose_group(p: *const f32, q: *const f32, s: *const f32, out: *mut f32) {
    let m = compose4(load_vec3x4(p), load_quat4(q), load_vec3x4(s));
    ptr::write_unaligned(out.cast::<[f32; 4 * MAT4]>(), m);
}

/// 4 TRS matrices at once (structure of arrays), written element after element.
#[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
#[inline(always)]
fn compose4(p: [Vec4; 3], q: [Vec4; 4], s: [Vec4; 3]) -> [f32; 64] {
    let q = Mat4::from_cols(q[0], q[1], q[2], q[3]).transpose();
    let (x, y, z, w) = (q.x_axis, q.y_axis, q.z_axis, q.w_axis);
    let (x2, y2, z2) = (x + x, y + y, z + z);
    let (xx, xy, xz) = (x * x2, x * y2, x * z2);
    let (yy, yz, zz) = (y * y2, y * z2, z * z2);
    let (wx, wy, wz) = (w * x2, w * y2, w * z2);
    let one = Vec4::ONE;
    let c0 = Mat4::from_cols((one - (yy + zz)) * s[0], (xy + wz) * s[0], (xz - wy) * s[0], Vec4::ZERO).transpose();
    let c1 = Mat4::from_cols((xy - wz) * s[1], (one - (xx + zz)) * s[1], (yz + wx) * s[1], Vec4::ZERO).transpose();
    let c2 = Mat4::from_cols((xz + wy) * s[2], (yz - wx) * s[2], (one - (xx + yy)) * s[2], Vec4::ZERO).transpose();
    let c3 = Mat4::from_cols(p[0], p[1], p[2], one).transpose();
    let mut out = [0.0f32; 64];
    for j in 0..4 {
        let o = &mut out[j * 16..j * 16 + 16];
        o[0..4].copy_from_slice(&c0.col(j).to_array());
        o[4..8].copy_from_slice(&c1.col(j).to_array());
        o[8..12].copy_from_slice(&c2.col(j).to_array());
        o[12..16].copy_from_slice(&c3.col(j).to_array());
    }
    out
}

/// out_i = q_i / ‖q_i‖; a zero quaternion becomes the identity (0, 0, 0, 1), as in three.js.
/// 4 elements at a time.
///
/// # Safety
/// `q` valid for reads and `out` for writes of `count` quaternions; `out` may be exactly `q`
/// (in-place), not partially overlap it.
pub unsafe fn normalize_raw(q: *const f32, out: *mut f32, count: usize) {
    const QS: usize = 4 * QUAT;
    let full = count / 4;
    for g in 0..full {
        let r = normalize4(load_quat4(q.add(g * QS)));
        for (k, v) in r.iter().enumerate() {
            store4(out.add(g * QS + k * QUAT), v.to_array());
        }
    }
    for i in full * 4..count {
        let o = i * QUAT;
        let v = Vec4::from_array(load4(q.add(o)));
        store4(out.add(o), normalize_one(v).to_array());
    }
}

/// q / ‖q‖, or the identity for q = 0, whatever q's scale: in f64, where the square of an f32
/// neither overflows nor loses its digits (in f32, components over ~1e19 or under ~1e-19 do).
#[inline(never)]
fn normalize_one(v: Vec4) -> Vec4 {
    let d = v.as_dvec4();
    let n2 = d.dot(d);
    if n2 == 0.0 { Vec4::new(0.0, 0.0, 0.0, 1.0) } else { (d / n2.sqrt()).as_vec4() }
}

#[inline(always)]
fn normalize4(q: [Vec4; 4]) -> [Vec4; 4] {
    let t = Mat4::from_cols(q[0], q[1], q[2], q[3]).transpose();
    let n2 = t.x_axis * t.x_axis + t.y_axis * t.y_axis + t.z_axis * t.z_axis + t.w_axis * t.w_axis;
    // Rare: a ‖q‖² too small or too large for f32 (zero too: it becomes the identity there).
    if (n2.cmplt(Vec4::splat(1e-30)) | n2.cmpeq(Vec4::splat(f32::INFINITY))).any() {
        return q.map(normalize_one);
    }
    let inv = Vec4::ONE / n2.sqrt();
    let r = Mat4::from_cols(t.x_axis * inv, t.y_axis * inv, t.z_axis * inv, t.w_axis * inv).transpose();
    [r.x_axis, r.y_axis, r.z_axis, r.w_axis]
}

/// Checks that `len` is a whole number of `stride`-float elements; returns the count.
fn elements(op: &str, name: &str, len: usize, stride: usize, what: &str) -> Result<usize> {
    if len.is_multiple_of(stride) {
        Ok(len / stride)
    } else {
        Err(Error::new(
            ErrorCode::InvalidArgument,
            format!(
                "{op}: {name} has {len} floats, not a multiple of {stride} \
                 ({what} per element)"
            ),
        ))
    }
}

/// Checks that two buffers hold the same number of elements.
fn same_count(
    op: &str,
    (n1, c1, l1): (&str, usize, usize),
    (n2, c2, l2): (&str, usize, usize),
) -> Result<()> {
    if c1 == c2 {
        Ok(())
    } else {
        Err(Error::new(
            ErrorCode::InvalidArgument,
            format!(
                "{op}: {n1} holds {c1} elements ({l1} floats) but {n2} holds {c2} \
                 ({l2} floats); the counts must be equal"
            ),
        ))
    }
}

/// Validates three quaternion buffers of equal counts; returns the count.
fn quat_buffers(op: &str, a: usize, b: usize, out: usize) -> Result<usize> {
    let ca = elements(op, "a", a, QUAT, "x, y, z, w")?;
    let cb = elements(op, "b", b, QUAT, "x, y, z, w")?;
    let co = elements(op, "out", out, QUAT, "x, y, z, w")?;
    same_count(op, ("a", ca, a), ("b", cb, b))?;
    same_count(op, ("a", ca, a), ("out", co, out))?;
    Ok(ca)
}

/// Hamilton products out_i = a_i · b_i over slices (x, y, z, w per quaternion); see
/// [`multiply_raw`]. For in-place use, call [`multiply_raw`] with `out` equal to `a`.
///
/// # Errors
/// [`ErrorCode::InvalidArgument`] naming the lengths if one is not a multiple of 4 or the
/// three counts differ.
pub fn multiply(a: &[f32], b: &[f32], out: &mut [f32]) -> Result<()> {
    let count = quat_buffers("multiply", a.len(), b.len(), out.len())?;
    // SAFETY: each slice holds exactly `count` quaternions, and `out`, a `&mut`, cannot
    // overlap `a` or `b`.
    unsafe { multiply_raw(a.as_ptr(), b.as_ptr(), out.as_mut_ptr(), count) };
    Ok(())
}

/// Rotations out_i = q_i v_i q_i⁻¹ over slices (q: x, y, z, w; v and out: x, y, z); the
/// quaternions are assumed unit, see [`rotate_raw`]. For in-place use, call
/// [`rotate_raw`] with `out` equal to `v`.
///
/// # Errors
/// [`ErrorCode::InvalidArgument`] naming the lengths if `q` is not a multiple of 4, `v` or
/// `out` not a multiple of 3, or the three counts differ.
pub fn rotate(q: &[f32], v: &[f32], out: &mut [f32]) -> Result<()> {
    let op = "rotate";
    let cq = elements(op, "q", q.len(), QUAT, "x, y, z, w")?;
    let cv = elements(op, "v", v.len(), VEC3, "x, y, z")?;
    let co = elements(op, "out", out.len(), VEC3, "x, y, z")?;
    same_count(op, ("q", cq, q.len()), ("v", cv, v.len()))?;
    same_count(op, ("v", cv, v.len()), ("out", co, out.len()))?;
    // SAFETY: q holds `cq` quaternions, v and out `cq` vectors; `out` cannot overlap.
    unsafe { rotate_raw(q.as_ptr(), v.as_ptr(), out.as_mut_ptr(), cq) };
    Ok(())
}

/// Checks slerp's parameter: finite and in [0, 1] (the same check as the f64 slerp).
fn check_u(u: f32) -> Result<()> {
    crate::slerp::check_u(f64::from(u)).map(|_| ())
}

/// Shortest-path slerp out_i = slerp(a_i, ±b_i, u) over slices of unit quaternions; see
/// [`slerp_raw`] for the algorithm and its accuracy. For in-place use, call
/// [`slerp_raw`] with `out` equal to `a`.
///
/// # Errors
/// [`ErrorCode::InvalidArgument`] naming the lengths if one is not a multiple of 4 or the
/// three counts differ; [`ErrorCode::NotFinite`] if `u` is NaN or ±∞;
/// [`ErrorCode::OutOfRange`] if `u` is outside [0, 1].
pub fn slerp(a: &[f32], b: &[f32], u: f32, out: &mut [f32]) -> Result<()> {
    let count = quat_buffers("slerp", a.len(), b.len(), out.len())?;
    check_u(u)?;
    // SAFETY: each slice holds exactly `count` quaternions; `out` cannot overlap.
    unsafe { slerp_raw(a.as_ptr(), b.as_ptr(), u, out.as_mut_ptr(), count) };
    Ok(())
}

#[cfg(test)]
mod tests;
