//! The core module's exports: quaternion operations and the bulk f32 buffers (the traces are the text module's, bindings/traces.rs).

use super::{fail, write, SCRATCH};
use crate::buffers::Buffers;
use crate::error::Result;
use crate::{euler, interp, ops, quat, slerp, stereo, trs};
use glam::{DQuat, DVec3};
use wasm_bindgen::prelude::*;

/// Writes up to four values with plain stores (the hot path: no slice copy, no bounds check).
#[inline]
fn write4(values: [f64; 4]) {
    let p = std::ptr::addr_of_mut!(SCRATCH).cast::<f64>();
    // SAFETY: the scratch area holds 16 f64; wasm is single-threaded.
    unsafe {
        p.write(values[0]);
        p.add(1).write(values[1]);
        p.add(2).write(values[2]);
        p.add(3).write(values[3]);
    }
}

fn read<const N: usize>() -> [f64; N] {
    // SAFETY: as in `write`.
    let scratch = unsafe { &*std::ptr::addr_of!(SCRATCH) };
    let mut out = [0.0; N];
    out.copy_from_slice(&scratch[..N]);
    out
}

/// Writes a result's values and returns 0, or records the error and returns its code.
fn status<T>(r: Result<T>, values: impl FnOnce(T) -> Vec<f64>) -> u32 {
    match r {
        Ok(v) => {
            write(&values(v));
            0
        }
        Err(e) => fail(e),
    }
}

/// Writes a quaternion without allocating: the hot path of mul, add, slerp…
fn quat_status(r: Result<DQuat>) -> u32 {
    match r {
        Ok(q) => {
            write4([q.w, q.x, q.y, q.z]);
            0
        }
        Err(e) => fail(e),
    }
}

/// [`quat_status`] that never gives 0 for a non-finite quaternion: the TypeScript API builds
/// the results of mul, slerp and nlerp without checking them again, on this promise. (Their
/// operations give finite results or errors; this makes it hold whatever they give.)
fn finite_quat_status(r: Result<DQuat>) -> u32 {
    match r {
        Ok(q) if !q.is_finite() => fail(crate::Error::new(crate::ErrorCode::NotFinite, "the result is not finite")),
        r => quat_status(r),
    }
}

fn q(w: f64, x: f64, y: f64, z: f64) -> DQuat {
    DQuat::from_xyzw(x, y, z, w)
}

#[wasm_bindgen]
pub fn q_new(w: f64, x: f64, y: f64, z: f64) -> u32 {
    if w.is_finite() && x.is_finite() && y.is_finite() && z.is_finite() {
        write4([w, x, y, z]);
        return 0;
    }
    quat_status(quat::from_wxyz(w, x, y, z))
}

#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn q_add(aw: f64, ax: f64, ay: f64, az: f64, bw: f64, bx: f64, by: f64, bz: f64) -> u32 {
    quat_status(quat::add(q(aw, ax, ay, az), q(bw, bx, by, bz)))
}

#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn q_sub(aw: f64, ax: f64, ay: f64, az: f64, bw: f64, bx: f64, by: f64, bz: f64) -> u32 {
    quat_status(quat::sub(q(aw, ax, ay, az), q(bw, bx, by, bz)))
}

#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn q_mul(aw: f64, ax: f64, ay: f64, az: f64, bw: f64, bx: f64, by: f64, bz: f64) -> u32 {
    let (a, b) = (q(aw, ax, ay, az), q(bw, bx, by, bz));
    // quat::mul's own fast path, inlined: a finite product needs no input checks.
    let r = a * b;
    if r.is_finite() {
        write4([r.w, r.x, r.y, r.z]);
        return 0;
    }
    mul_careful(aw, ax, ay, az, bw, bx, by, bz)
}

/// The rest of [`q_mul`] after its inlined common path: the careful function (the inputs'
/// checks, the error), kept out of line so that the hot export stays a leaf with no `Result`
/// in memory. It takes the components as values: a closure capturing the inputs (as this
/// was) made the export keep them in linear memory, a stack frame and 8 stores on every
/// call, the hot path's included.
#[cold]
#[inline(never)]
#[allow(clippy::too_many_arguments)]
fn mul_careful(aw: f64, ax: f64, ay: f64, az: f64, bw: f64, bx: f64, by: f64, bz: f64) -> u32 {
    finite_quat_status(quat::mul(q(aw, ax, ay, az), q(bw, bx, by, bz)))
}

/// The operations of one quaternion that give one (the result in the scratch area, a status).
macro_rules! unary_quaternion_exports {
    ($($name:ident => $op:expr;)*) => {$(
        #[wasm_bindgen]
        pub fn $name(w: f64, x: f64, y: f64, z: f64) -> u32 {
            quat_status(($op)(q(w, x, y, z)))
        }
    )*};
}

unary_quaternion_exports! {
    q_conjugate => |p| Ok(quat::conjugate(p));
    q_normalize => quat::normalize;
    q_inverse => quat::inverse;
    q_exp => ops::exp;
    q_log => ops::log;
}

#[wasm_bindgen]
pub fn q_scale(w: f64, x: f64, y: f64, z: f64, k: f64) -> u32 {
    quat_status(quat::scale(q(w, x, y, z), k))
}

#[wasm_bindgen]
pub fn q_norm_squared(w: f64, x: f64, y: f64, z: f64) -> f64 {
    quat::norm_squared(q(w, x, y, z))
}

#[wasm_bindgen]
pub fn q_norm(w: f64, x: f64, y: f64, z: f64) -> f64 {
    quat::norm(q(w, x, y, z))
}

#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn q_dot(aw: f64, ax: f64, ay: f64, az: f64, bw: f64, bx: f64, by: f64, bz: f64) -> f64 {
    quat::dot(q(aw, ax, ay, az), q(bw, bx, by, bz))
}

#[wasm_bindgen]
pub fn q_is_unit(w: f64, x: f64, y: f64, z: f64, tolerance: f64) -> bool {
    quat::is_unit(q(w, x, y, z), tolerance)
}

#[wasm_bindgen]
pub fn q_from_axis_angle(ax: f64, ay: f64, az: f64, angle: f64) -> u32 {
    quat_status(quat::from_axis_angle(DVec3::new(ax, ay, az), angle))
}

/// Writes (axis x, y, z, angle).
#[wasm_bindgen]
pub fn q_to_axis_angle(w: f64, x: f64, y: f64, z: f64) -> u32 {
    status(quat::to_axis_angle(q(w, x, y, z)), |(a, angle)| vec![a.x, a.y, a.z, angle])
}

/// Writes the rotated vector (x, y, z).
#[wasm_bindgen]
pub fn q_rotate(w: f64, x: f64, y: f64, z: f64, vx: f64, vy: f64, vz: f64) -> u32 {
    let (q, v) = (q(w, x, y, z), DVec3::new(vx, vy, vz));
    if let Some(r) = quat::rotate_plain(q, v) {
        write4([r.x, r.y, r.z, 0.0]);
        return 0;
    }
    rotate_careful(w, x, y, z, vx, vy, vz)
}

/// The rest of [`q_rotate`], out of line, with the inputs as values (as [`mul_careful`]).
#[cold]
#[inline(never)]
fn rotate_careful(w: f64, x: f64, y: f64, z: f64, vx: f64, vy: f64, vz: f64) -> u32 {
    vec_status(quat::rotate(q(w, x, y, z), DVec3::new(vx, vy, vz)))
}

/// Writes 16 values, column-major.
#[wasm_bindgen]
pub fn q_to_matrix4(w: f64, x: f64, y: f64, z: f64) -> u32 {
    status(quat::to_matrix4(q(w, x, y, z)), |m| m.to_vec())
}

/// Reads 16 values (column-major) from the scratch area; writes the quaternion.
#[wasm_bindgen]
pub fn q_from_matrix4() -> u32 {
    quat_status(quat::from_matrix4(&read::<16>()))
}

#[wasm_bindgen]
pub fn q_from_euler(a: f64, b: f64, c: f64, order: &str, frame: &str) -> u32 {
    let r = euler::EulerOrder::parse(order)
        .and_then(|o| euler::Frame::parse(frame).map(|f| (o, f)))
        .and_then(|(o, f)| euler::from_euler([a, b, c], o, f));
    quat_status(r)
}

/// Writes the three angles, radians.
#[wasm_bindgen]
pub fn q_to_euler(w: f64, x: f64, y: f64, z: f64, order: &str, frame: &str) -> u32 {
    let r = euler::EulerOrder::parse(order)
        .and_then(|o| euler::Frame::parse(frame).map(|f| (o, f)))
        .and_then(|(o, f)| euler::to_euler(q(w, x, y, z), o, f));
    status(r, |a| a.to_vec())
}

/// Writes 1 or 0.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn q_same_rotation(aw: f64, ax: f64, ay: f64, az: f64, bw: f64, bx: f64, by: f64, bz: f64, tolerance: f64) -> u32 {
    status(quat::same_rotation(q(aw, ax, ay, az), q(bw, bx, by, bz), tolerance), |s| {
        vec![if s { 1.0 } else { 0.0 }]
    })
}

/// Writes the angle in radians.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn q_angle_between(aw: f64, ax: f64, ay: f64, az: f64, bw: f64, bx: f64, by: f64, bz: f64) -> u32 {
    status(quat::rotation_angle_between(q(aw, ax, ay, az), q(bw, bx, by, bz)), |angle| vec![angle])
}

#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn q_slerp(aw: f64, ax: f64, ay: f64, az: f64, bw: f64, bx: f64, by: f64, bz: f64, u: f64, shortest: bool) -> u32 {
    let (a, b) = (q(aw, ax, ay, az), q(bw, bx, by, bz));
    if let Some(r) = slerp::slerp_plain(a, b, u, shortest).filter(|r| r.is_finite()) {
        write4([r.w, r.x, r.y, r.z]);
        return 0;
    }
    slerp_careful(aw, ax, ay, az, bw, bx, by, bz, u, shortest)
}

/// The rest of [`q_slerp`], out of line, with the inputs as values (as [`mul_careful`]).
#[cold]
#[inline(never)]
#[allow(clippy::too_many_arguments)]
fn slerp_careful(aw: f64, ax: f64, ay: f64, az: f64, bw: f64, bx: f64, by: f64, bz: f64, u: f64, shortest: bool) -> u32 {
    finite_quat_status(slerp::slerp(q(aw, ax, ay, az), q(bw, bx, by, bz), u, shortest))
}

#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn q_nlerp(aw: f64, ax: f64, ay: f64, az: f64, bw: f64, bx: f64, by: f64, bz: f64, u: f64, shortest: bool) -> u32 {
    finite_quat_status(slerp::nlerp(q(aw, ax, ay, az), q(bw, bx, by, bz), u, shortest))
}

/// Writes the stereographic projection (x, y, z) of q / ‖q‖ from −1.
#[wasm_bindgen]
pub fn q_stereographic(w: f64, x: f64, y: f64, z: f64) -> u32 {
    match stereo::stereographic(q(w, x, y, z)) {
        Ok(p) => {
            write4([p.x, p.y, p.z, 0.0]);
            0
        }
        Err(e) => fail(e),
    }
}

/// Writes the unit quaternion that projects to (x, y, z).
#[wasm_bindgen]
pub fn q_inverse_stereographic(x: f64, y: f64, z: f64) -> u32 {
    quat_status(stereo::inverse_stereographic(DVec3::new(x, y, z)))
}

/// Every bulk buffer. A plain static, as [`SCRATCH`]: wasm is single-threaded and no call
/// re-enters another (a RefCell would add its panic paths to the module).
static mut BUFFERS: Buffers = Buffers::new();

fn buffers<T>(f: impl FnOnce(&mut Buffers) -> T) -> T {
    // SAFETY: single-threaded, and `f` never calls back into these exports.
    f(unsafe { &mut *std::ptr::addr_of_mut!(BUFFERS) })
}

/// A handle as JavaScript passes it (an f64 holding an integer below 2⁵³); anything else is
/// 0, which names no buffer.
fn handle(h: f64) -> u64 {
    if (1.0..9_007_199_254_740_992.0).contains(&h) && h.fract() == 0.0 {
        h as u64
    } else {
        0
    }
}

/// A zeroed buffer of `count` elements of `stride` floats (3 or 4) in wasm memory; returns
/// its handle (an integer below 2⁵³), or 0 after recording the error (a size that overflows
/// or does not fit).
#[wasm_bindgen]
pub fn buffer_create(count: u32, stride: u32) -> f64 {
    buffers(|b| b.create(count as usize, stride as usize)).map_or_else(fail_zero, |h| h as f64)
}

fn fail_zero(e: crate::error::Error) -> f64 {
    fail(e);
    0.0
}

/// 0, or the code of the error recorded.
fn done(r: Result<()>) -> u32 {
    r.map_or_else(fail, |()| 0)
}

/// Where the buffer of `handle` starts in wasm memory (0 if it is not live). Above 2 GiB the
/// raw export's i32 is negative: read it as unsigned (`>>> 0`).
#[wasm_bindgen]
pub fn buffer_address(h: f64) -> usize {
    buffers(|b| b.address(handle(h)).map_or(0, |p| p as usize))
}

/// Frees a buffer; a dead handle does nothing.
#[wasm_bindgen]
pub fn buffer_release(h: f64) {
    buffers(|b| b.release(handle(h)));
}

/// out_i = a_i b_i over the quaternions of three buffers (handles); returns a status.
#[wasm_bindgen]
pub fn multiply_buffers(a: f64, b: f64, out: f64) -> u32 {
    done(buffers(|bs| bs.multiply(handle(a), handle(b), handle(out))))
}

/// out_i = q_i v_i q_i⁻¹ over unit quaternions and vectors (handles); returns a status.
#[wasm_bindgen]
pub fn rotate_buffer(q: f64, v: f64, out: f64) -> u32 {
    done(buffers(|bs| bs.rotate(handle(q), handle(v), handle(out))))
}

/// out_i = slerp(a_i, b_i, u), shortest path, for unit quaternions (handles); returns a status.
#[wasm_bindgen]
pub fn slerp_buffers(a: f64, b: f64, u: f64, out: f64) -> u32 {
    done(buffers(|bs| bs.slerp(handle(a), handle(b), u, handle(out))))
}

/// out_i = T(p_i) R(q_i) S(s_i) into a matrix buffer (handles); returns a status.
#[wasm_bindgen]
pub fn compose_matrix_buffer(p: f64, q: f64, s: f64, out: f64) -> u32 {
    done(buffers(|bs| bs.compose(handle(p), handle(q), handle(s), handle(out))))
}

/// out_i = q_i / ‖q_i‖ (handles; a zero q_i becomes the identity); returns a status.
#[wasm_bindgen]
pub fn normalize_buffer(q: f64, out: f64) -> u32 {
    done(buffers(|bs| bs.normalize(handle(q), handle(out))))
}

// ---- the operations of crate::ops, crate::interp and crate::trs (scalars in, scratch out) ----

fn vec_status(r: Result<DVec3>) -> u32 {
    match r {
        Ok(v) => {
            write4([v.x, v.y, v.z, 0.0]);
            0
        }
        Err(e) => fail(e),
    }
}

#[wasm_bindgen]
pub fn q_from_unit_vectors(ax: f64, ay: f64, az: f64, bx: f64, by: f64, bz: f64) -> u32 {
    quat_status(ops::from_unit_vectors(DVec3::new(ax, ay, az), DVec3::new(bx, by, bz)))
}

#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn q_rotate_towards(aw: f64, ax: f64, ay: f64, az: f64, bw: f64, bx: f64, by: f64, bz: f64, max_angle: f64) -> u32 {
    quat_status(ops::rotate_towards(q(aw, ax, ay, az), q(bw, bx, by, bz), max_angle))
}

/// Reads the axes x, y, z (9 values) from the scratch area; writes the quaternion.
#[wasm_bindgen]
pub fn q_from_basis() -> u32 {
    let m = read::<9>();
    let v = |i: usize| DVec3::new(m[i], m[i + 1], m[i + 2]);
    quat_status(ops::from_basis(v(0), v(3), v(6)))
}

#[wasm_bindgen]
pub fn q_look_rotation(fx: f64, fy: f64, fz: f64, ux: f64, uy: f64, uz: f64) -> u32 {
    quat_status(ops::look_rotation(DVec3::new(fx, fy, fz), DVec3::new(ux, uy, uz)))
}

/// A uniform random rotation from a seed (a whole number 0 – 2³² − 1, checked by the caller).
#[wasm_bindgen]
pub fn q_random(seed: u32) -> u32 {
    quat_status(Ok(ops::random(u64::from(seed))))
}

#[wasm_bindgen]
pub fn q_pow(w: f64, x: f64, y: f64, z: f64, t: f64) -> u32 {
    quat_status(ops::pow(q(w, x, y, z), t))
}

#[wasm_bindgen]
pub fn q_from_rotation_vector(x: f64, y: f64, z: f64) -> u32 {
    quat_status(ops::from_rotation_vector(DVec3::new(x, y, z)))
}

/// Writes the rotation vector (x, y, z).
#[wasm_bindgen]
pub fn q_to_rotation_vector(w: f64, x: f64, y: f64, z: f64) -> u32 {
    vec_status(ops::to_rotation_vector(q(w, x, y, z)))
}

/// Writes ω (x, y, z).
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn q_angular_velocity(aw: f64, ax: f64, ay: f64, az: f64, bw: f64, bx: f64, by: f64, bz: f64, dt: f64) -> u32 {
    vec_status(ops::angular_velocity(q(aw, ax, ay, az), q(bw, bx, by, bz), dt))
}

/// Writes swing (w, x, y, z) then twist (w, x, y, z).
#[wasm_bindgen]
pub fn q_swing_twist(w: f64, x: f64, y: f64, z: f64, ax: f64, ay: f64, az: f64) -> u32 {
    status(ops::swing_twist(q(w, x, y, z), DVec3::new(ax, ay, az)), |(s, t)| vec![s.w, s.x, s.y, s.z, t.w, t.x, t.y, t.z])
}

/// Writes 16 values, column-major.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn q_compose_matrix4(tx: f64, ty: f64, tz: f64, w: f64, x: f64, y: f64, z: f64, sx: f64, sy: f64, sz: f64) -> u32 {
    status(trs::compose(DVec3::new(tx, ty, tz), q(w, x, y, z), DVec3::new(sx, sy, sz)), |m| m.to_vec())
}

/// Reads 16 values (column-major); writes translation (3), rotation (w, x, y, z), scale (3).
#[wasm_bindgen]
pub fn q_decompose_matrix4() -> u32 {
    status(trs::decompose(&read::<16>()), |(t, r, s)| vec![t.x, t.y, t.z, r.w, r.x, r.y, r.z, s.x, s.y, s.z])
}

thread_local! {
    /// The keys of [`q_squad`], w, x, y, z each, written by JavaScript at [`squad_keys`].
    static KEYS: std::cell::RefCell<Vec<f64>> = const { std::cell::RefCell::new(Vec::new()) };
}

/// Room for `count` keys (4 f64 each) of [`q_squad`]: their address, or 0 after recording the
/// error (too many, or no memory). Write the keys there at once (growth detaches views).
#[wasm_bindgen]
pub fn squad_keys(count: u32) -> usize {
    let count = count as usize;
    if count > interp::MAX_KEYS {
        return fail_zero(crate::Error::new(
            crate::ErrorCode::InvalidArgument,
            format!("squad takes at most {} keys", crate::error::Num(interp::MAX_KEYS as f64)),
        )) as usize;
    }
    KEYS.with(|k| {
        let mut keys = k.borrow_mut();
        keys.clear();
        if keys.try_reserve(count * 4).is_err() {
            return fail_zero(crate::Error::new(crate::ErrorCode::OutOfRange, "no memory for the squad keys")) as usize;
        }
        keys.resize(count * 4, 0.0);
        keys.as_ptr() as usize
    })
}

/// squad through the `count` keys written at [`squad_keys`], at t.
#[wasm_bindgen]
pub fn q_squad(count: u32, t: f64) -> u32 {
    let keys = KEYS.with(|k| {
        let keys = k.borrow();
        keys.chunks_exact(4).take(count as usize).map(|c| q(c[0], c[1], c[2], c[3])).collect::<Vec<_>>()
    });
    quat_status(interp::squad(&keys, t))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch4() -> [f64; 4] {
        read::<4>()
    }

    /// The promise the TypeScript API builds on (it skips its own check): status 0 only with
    /// four finite numbers written, for every mix of ordinary and extreme components. (One
    /// test: the scratch area is one static, which tests on other threads would share.)
    #[test]
    fn mul_slerp_and_nlerp_give_status_0_only_for_finite_results() {
        assert_eq!(finite_quat_status(Ok(DQuat::from_xyzw(0.0, 0.0, 0.0, f64::NAN))), crate::ErrorCode::NotFinite as u32);
        assert_eq!(finite_quat_status(Ok(DQuat::from_xyzw(f64::INFINITY, 0.0, 0.0, 1.0))), crate::ErrorCode::NotFinite as u32);
        assert_eq!(finite_quat_status(Ok(DQuat::from_xyzw(1.0, 2.0, 3.0, 4.0))), 0);
        assert_eq!(scratch4(), [4.0, 1.0, 2.0, 3.0]);
        let values = [0.0, -0.0, 1.0, -0.5, 0.3, 1e-300, 5e-324, 1e154, 1e300, f64::MAX, f64::INFINITY, f64::NAN];
        let mut ok = 0;
        for (i, &a) in values.iter().enumerate() {
            for &b in &values {
                let (p, r) = ([a, 0.5, -0.25, b], [b, a, 0.75, 0.1]);
                for u in [0.0, 1e-9, 0.3, 0.5, 1.0] {
                    let shortest = i % 2 == 0;
                    for status in [
                        q_mul(p[0], p[1], p[2], p[3], r[0], r[1], r[2], r[3]),
                        q_slerp(p[0], p[1], p[2], p[3], r[0], r[1], r[2], r[3], u, shortest),
                        q_nlerp(p[0], p[1], p[2], p[3], r[0], r[1], r[2], r[3], u, shortest),
                    ] {
                        if status == 0 {
                            ok += 1;
                            assert!(scratch4().iter().all(|v| v.is_finite()), "{p:?} {r:?} u = {u}: {:?}", scratch4());
                        }
                    }
                }
            }
        }
        assert!(ok > 1000, "only {ok} calls succeeded");
    }
}
