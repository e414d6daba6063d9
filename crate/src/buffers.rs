//! The storage of the bulk buffers: Rust owns every buffer and its length; JavaScript holds
//! a handle. A kernel call names its buffers by handle, so neither a pointer nor a length
//! from JavaScript is ever trusted: a size that does not fit, a freed or forged handle, a
//! quaternion buffer passed as a vector buffer or buffers of other counts are errors, not
//! writes to someone else's memory.
//!
//! A handle is the slot's index + 1 in its low 20 bits and the slot's generation in the
//! 33 bits above: 53 bits, so that it crosses to JavaScript exactly as an f64. A freed
//! handle stays invalid after its slot is reused; a slot whose generation would wrap (after
//! 2³³ reuses) is retired, never reused, so no freed handle ever becomes valid again.

use crate::bulk;
use crate::error::{Error, ErrorCode, Num, Result};

/// Floats per element of a quaternion buffer (x, y, z, w).
pub const QUAT: usize = 4;
/// Floats per element of a vector buffer (x, y, z).
pub const VEC3: usize = 3;
/// Floats per element of a matrix buffer (a column-major 4×4).
pub const MAT4: usize = 16;

const INDEX_BITS: u32 = 20;
const INDEX_MASK: u64 = (1 << INDEX_BITS) - 1;
/// The largest generation: a handle is at most 2⁵³ − 1, an integer an f64 holds exactly.
const MAX_GENERATION: u64 = (1 << (53 - INDEX_BITS)) - 1;
/// The most buffers alive at once (the handle's index bits, 0 meaning "no buffer").
const MAX_BUFFERS: usize = INDEX_MASK as usize;
/// Memory that buffers leave free, for error messages and traces.
const RESERVE: usize = 64 * 1024;
/// The most bytes a buffer can have: a wasm32 memory is at most 4 GiB (also natively, so
/// that the crate behaves the same in tests).
const MAX_BYTES: usize = u32::MAX as usize;

struct Slot {
    data: Box<[f32]>,
    stride: usize,
    generation: u64,
    live: bool,
}

/// Every live buffer, by handle.
#[derive(Default)]
pub struct Buffers {
    slots: Vec<Slot>,
    free: Vec<usize>,
}

/// What a kernel needs of a buffer: where it is and how many elements it holds.
#[derive(Clone, Copy, Debug)]
pub struct Place {
    pub ptr: *mut f32,
    pub count: usize,
}

fn kind(stride: usize) -> &'static str {
    if stride == QUAT {
        "a QuaternionBuffer"
    } else if stride == MAT4 {
        "a Matrix4Buffer"
    } else {
        "a Vector3Buffer"
    }
}

/// `len` zeroed floats, or `None` if the allocator has no room: never an abort. Zeroed by
/// the allocator, which skips the writes for fresh pages of a grown wasm memory.
fn zeroed(len: usize) -> Option<Box<[f32]>> {
    if len == 0 {
        return Some(Box::new([]));
    }
    let layout = std::alloc::Layout::array::<f32>(len).ok()?;
    // SAFETY: the layout's size is not zero.
    let p = unsafe { std::alloc::alloc_zeroed(layout) }.cast::<f32>();
    // SAFETY: `p` holds `len` zeroed f32 from the global allocator with the layout of a
    // `[f32]` of that length, which is what `Box<[f32]>` frees.
    (!p.is_null()).then(|| unsafe { Box::from_raw(std::ptr::slice_from_raw_parts_mut(p, len)) })
}

/// Whether the allocator can give `bytes` more (it is asked, and given them back at once).
#[must_use]
pub fn room_for(bytes: usize) -> bool {
    let Ok(layout) = std::alloc::Layout::from_size_align(bytes.max(1), 1) else { return false };
    // SAFETY: the layout's size is not zero; what is allocated is freed with the same layout.
    unsafe {
        // black_box: else the optimizer may drop an allocation that is freed unused.
        let p = std::hint::black_box(std::alloc::alloc(layout));
        if p.is_null() {
            return false;
        }
        std::alloc::dealloc(p, layout);
    }
    true
}

impl Buffers {
    /// No buffers (const, for a static).
    #[must_use]
    pub const fn new() -> Self {
        Buffers { slots: Vec::new(), free: Vec::new() }
    }

    /// A zeroed buffer of `count` elements of `stride` floats (3 or 4); its handle.
    ///
    /// # Errors
    /// [`ErrorCode::OutOfRange`] if the size overflows or the memory cannot be had (the
    /// allocation fails softly, it never aborts); [`ErrorCode::InvalidArgument`] for a
    /// stride other than 3 or 4.
    pub fn create(&mut self, count: usize, stride: usize) -> Result<u64> {
        if stride != QUAT && stride != VEC3 && stride != MAT4 {
            return Err(Error::new(
                ErrorCode::InvalidArgument,
                format!("a buffer holds 3, 4 or 16 floats an element, not {}", Num(stride as f64)),
            ));
        }
        let too_big = || {
            Error::new(
                ErrorCode::OutOfRange,
                format!("{} of {} elements does not fit in wasm memory", kind(stride), Num(count as f64)),
            )
        };
        // Checked: stride · count must not wrap, nor the size in bytes pass wasm32's 4 GiB.
        let len = count
            .checked_mul(stride)
            .filter(|&l| l <= MAX_BYTES / 4)
            .ok_or_else(too_big)?;
        let data = zeroed(len).ok_or_else(too_big)?;
        // Leave room for what must not fail later: error messages, traces (a failed
        // allocation aborts the module). With less than this left, the buffer is refused.
        if !room_for(RESERVE) {
            drop(data);
            return Err(too_big());
        }
        let index = match self.free.pop() {
            Some(i) => i,
            None if self.slots.len() < MAX_BUFFERS => {
                self.slots.try_reserve(1).map_err(|_| too_big())?;
                self.slots.push(Slot { data: Box::new([]), stride, generation: 0, live: false });
                self.slots.len() - 1
            }
            None => {
                return Err(Error::new(
                    ErrorCode::OutOfRange,
                    format!("more than {} buffers alive at once: free some first", Num(MAX_BUFFERS as f64)),
                ));
            }
        };
        let slot = &mut self.slots[index];
        slot.data = data;
        slot.stride = stride;
        slot.live = true;
        Ok((slot.generation << INDEX_BITS) | (index as u64 + 1))
    }

    fn slot(&self, handle: u64) -> Option<(usize, &Slot)> {
        let index = (handle & INDEX_MASK).checked_sub(1)? as usize;
        let slot = self.slots.get(index)?;
        (slot.live && slot.generation == handle >> INDEX_BITS).then_some((index, slot))
    }

    /// Frees a buffer; false if the handle names none (freed already, or never made).
    /// A slot that has used up its generations is retired instead of reused.
    pub fn release(&mut self, handle: u64) -> bool {
        let Some((index, _)) = self.slot(handle) else {
            return false;
        };
        let slot = &mut self.slots[index];
        slot.data = Box::new([]);
        slot.live = false;
        if slot.generation < MAX_GENERATION {
            slot.generation += 1;
            self.free.push(index);
        }
        true
    }

    /// Where the buffer of `handle` is, if it is live (for the JavaScript view).
    #[must_use]
    pub fn address(&self, handle: u64) -> Option<*const f32> {
        self.slot(handle).map(|(_, s)| s.data.as_ptr())
    }

    /// The buffer named `name` of the operation `op`, which must hold `stride` floats an
    /// element.
    ///
    /// # Errors
    /// [`ErrorCode::InvalidArgument`] naming the argument for a dead handle or the wrong kind.
    pub fn place(&mut self, op: &str, name: &str, handle: u64, stride: usize) -> Result<Place> {
        let wrong = |what: &str| Error::new(ErrorCode::InvalidArgument, format!("{op}: {name} {what}"));
        let index = match self.slot(handle) {
            Some((index, _)) => index,
            None => return Err(wrong("is not a live buffer (freed, or not made by quatlab)")),
        };
        let slot = &mut self.slots[index];
        if slot.stride != stride {
            return Err(wrong(&format!("must be {}, got {}", kind(stride), kind(slot.stride))));
        }
        Ok(Place { ptr: slot.data.as_mut_ptr(), count: slot.data.len() / stride })
    }

    /// out_i = a_i · b_i; `out` may be `a` or `b`.
    ///
    /// # Errors
    /// As [`Buffers::place`], and [`ErrorCode::InvalidArgument`] naming both counts if they differ.
    pub fn multiply(&mut self, a: u64, b: u64, out: u64) -> Result<()> {
        let [a, b, out] = self.places("multiplyBuffers", [("a", a, QUAT), ("b", b, QUAT), ("out", out, QUAT)])?;
        // SAFETY: each place holds `count` quaternions of a live buffer; distinct buffers never
        // overlap and equal ones alias exactly, which the kernel allows.
        unsafe { bulk::multiply_raw(a.ptr, b.ptr, out.ptr, a.count) };
        Ok(())
    }

    /// out_i = q_i v_i q_i⁻¹ for unit q_i; `out` may be `v`.
    ///
    /// # Errors
    /// As [`Buffers::multiply`].
    pub fn rotate(&mut self, q: u64, v: u64, out: u64) -> Result<()> {
        let [q, v, out] = self.places("rotateBuffer", [("q", q, QUAT), ("v", v, VEC3), ("out", out, VEC3)])?;
        // SAFETY: as in `multiply`.
        unsafe { bulk::rotate_raw(q.ptr, v.ptr, out.ptr, q.count) };
        Ok(())
    }

    /// out_i = slerp(a_i, b_i, u) on the short way, for unit quaternions; `out` may be `a` or `b`.
    ///
    /// # Errors
    /// As [`Buffers::multiply`], and those of [`crate::slerp::check_u`] for `u`.
    pub fn slerp(&mut self, a: u64, b: u64, u: f64, out: u64) -> Result<()> {
        let [a, b, out] = self.places("slerpBuffers", [("a", a, QUAT), ("b", b, QUAT), ("out", out, QUAT)])?;
        crate::slerp::check_u(u)?;
        // SAFETY: as in `multiply`.
        unsafe { bulk::slerp_raw(a.ptr, b.ptr, u as f32, out.ptr, a.count) };
        Ok(())
    }

    /// out_i = T(p_i) R(q_i) S(s_i), column-major f32 matrices, for unit q_i.
    ///
    /// # Errors
    /// As [`Buffers::multiply`].
    pub fn compose(&mut self, p: u64, q: u64, s: u64, out: u64) -> Result<()> {
        let op = "composeMatrixBuffer";
        let [p, q, s, out] =
            self.places(op, [("positions", p, VEC3), ("quaternions", q, QUAT), ("scales", s, VEC3), ("out", out, MAT4)])?;
        // SAFETY: as in `multiply`; `out` holds matrices, so it is never an input buffer.
        unsafe { bulk::compose_raw(p.ptr, q.ptr, s.ptr, out.ptr, q.count) };
        Ok(())
    }

    /// out_i = q_i / ‖q_i‖ (a zero q_i becomes the identity); `out` may be `q`.
    ///
    /// # Errors
    /// As [`Buffers::multiply`].
    pub fn normalize(&mut self, q: u64, out: u64) -> Result<()> {
        let [q, out] = self.places("normalizeBuffer", [("q", q, QUAT), ("out", out, QUAT)])?;
        // SAFETY: as in `multiply`.
        unsafe { bulk::normalize_raw(q.ptr, out.ptr, q.count) };
        Ok(())
    }

    fn places<const N: usize>(&mut self, op: &str, args: [(&str, u64, usize); N]) -> Result<[Place; N]> {
        let mut places = [Place { ptr: std::ptr::null_mut(), count: 0 }; N];
        for (place, (name, handle, stride)) in places.iter_mut().zip(args) {
            *place = self.place(op, name, handle, stride)?;
        }
        for (k, place) in places.iter().enumerate().skip(1) {
            if place.count != places[0].count {
                return Err(Error::new(
                    ErrorCode::InvalidArgument,
                    format!(
                        "{op}: buffer counts differ: {} holds {}, {} holds {}",
                        args[0].0,
                        Num(places[0].count as f64),
                        args[k].0,
                        Num(place.count as f64)
                    ),
                ));
            }
        }
        Ok(places)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn code<T: std::fmt::Debug>(r: Result<T>) -> ErrorCode {
        r.unwrap_err().code
    }

    #[test]
    fn sizes_that_wrap_or_do_not_fit_are_out_of_range() {
        let mut b = Buffers::default();
        // 4 · 2^30 wraps a 32-bit length to 0; 3 · 1431655766 wraps to 2.
        for (count, stride) in
            [(1usize << 30, QUAT), (1_431_655_766, VEC3), (usize::MAX, QUAT), (usize::MAX / 4 + 1, QUAT)]
        {
            let e = b.create(count, stride).unwrap_err();
            assert_eq!(e.code, ErrorCode::OutOfRange, "{count} × {stride}");
            assert!(e.message().contains("does not fit in wasm memory"), "{}", e.message());
        }
        assert_eq!(code(b.create(1, 5)), ErrorCode::InvalidArgument);
    }

    #[test]
    fn handles_name_live_buffers_of_their_kind_only() {
        let mut b = Buffers::default();
        let q = b.create(2, QUAT).unwrap();
        let v = b.create(2, VEC3).unwrap();
        assert_eq!(code(b.place("op", "a", v, QUAT)), ErrorCode::InvalidArgument);
        assert_eq!(code(b.place("op", "a", 0, QUAT)), ErrorCode::InvalidArgument);
        assert_eq!(code(b.place("op", "a", 12345, QUAT)), ErrorCode::InvalidArgument);
        assert!(b.release(q));
        assert!(!b.release(q), "a second free does nothing");
        // The slot is reused, under a new generation: the old handle stays dead.
        let q2 = b.create(5, QUAT).unwrap();
        assert_ne!(q, q2);
        assert_eq!(q & INDEX_MASK, q2 & INDEX_MASK);
        assert_eq!(code(b.place("op", "a", q, QUAT)), ErrorCode::InvalidArgument);
        assert_eq!(b.place("op", "a", q2, QUAT).unwrap().count, 5);
    }

    #[test]
    fn a_freed_handle_never_becomes_valid_again() {
        let mut b = Buffers::default();
        let first = b.create(1, QUAT).unwrap();
        assert!(b.release(first));
        // 4096 reuses wrapped the old 12-bit generation back to the first handle.
        for _ in 0..5000 {
            let h = b.create(1, QUAT).unwrap();
            assert_eq!(h & INDEX_MASK, first & INDEX_MASK, "the one free slot is reused");
            assert_eq!(code(b.place("op", "a", first, QUAT)), ErrorCode::InvalidArgument);
            assert!(b.release(h));
        }
        assert!(!b.release(first));
        // A slot at its last generation is retired: the next buffer takes a new slot.
        let reused = b.create(1, QUAT).unwrap();
        assert_eq!(reused & INDEX_MASK, 1);
        b.slots[0].generation = MAX_GENERATION;
        let last = (MAX_GENERATION << INDEX_BITS) | 1;
        assert!(last < 1 << 53, "a handle is an integer an f64 holds exactly");
        assert!(b.release(last));
        let next = b.create(1, QUAT).unwrap();
        assert_ne!(next & INDEX_MASK, 1, "the retired slot is not reused");
        assert_eq!(code(b.place("op", "a", last, QUAT)), ErrorCode::InvalidArgument);
    }

    #[test]
    fn kernels_check_counts_and_work_in_place() {
        let mut b = Buffers::default();
        let a = b.create(3, QUAT).unwrap();
        let small = b.create(2, QUAT).unwrap();
        let e = b.multiply(a, a, small).unwrap_err();
        assert!(e.message().contains("a holds 3, out holds 2"), "{}", e.message());
        let v = b.create(3, VEC3).unwrap();
        assert_eq!(code(b.rotate(a, a, v)), ErrorCode::InvalidArgument, "q buffer passed as v");
        assert_eq!(code(b.slerp(a, a, 2.0, a)), ErrorCode::OutOfRange);
        // 90° about z, squared in place, is 180° about z.
        let h = std::f32::consts::FRAC_1_SQRT_2;
        let p = b.place("t", "a", a, QUAT).unwrap();
        // SAFETY: the buffer holds 3 quaternions.
        let data = unsafe { std::slice::from_raw_parts_mut(p.ptr, 12) };
        for q in data.chunks_mut(4) {
            q.copy_from_slice(&[0.0, 0.0, h, h]);
        }
        b.multiply(a, a, a).unwrap();
        let data = unsafe { std::slice::from_raw_parts(p.ptr, 12) };
        for q in data.chunks(4) {
            assert!((q[2] - 1.0).abs() < 1e-6 && q[3].abs() < 1e-6, "{q:?}");
        }
    }
}
