//! The wasm-bindgen exports: the only module that knows about JavaScript.
//!
//! Three wasm modules are built from this crate, so that each page loads only what it uses:
//! the feature `core-exports` (the default) exports the math and the bulk buffers
//! ([`core`]); `text-exports` exports reading typed text, exercise answers included
//! ([`text`]), and the derivations the elements show ([`traces`]); `exercise-exports` generates exercises and checks answers read by the text
//! module ([`exercise`]). This module holds what all export: the scratch area and the last error.
//!
//! Speed comes from the boundary (a call that returns a `Vec<f64>` costs ~120 ns, one that
//! returns scalars and writes a scratch area ~6 ns, measured): single operations take scalars, write their
//! result into [`SCRATCH`] (read from JavaScript through a `Float64Array` view) and return
//! a status: 0 for success, else an [`ErrorCode`] whose message [`last_error_message`]
//! returns. No wasm-bindgen object is created per operation and nothing needs `free()`.
//! Traces and exercises, rare and rich, cross as bytes that JavaScript decodes into plain
//! objects ([`crate::tape`]; no bytes on error).
//! Error messages carry their numbers as exact markers that the JS side shows (see
//! [`Error::marked_message`]).
//! Quaternions cross in display order (w, x, y, z); bulk buffers hold x, y, z, w.

#[cfg(feature = "core-exports")]
pub mod core;
#[cfg(feature = "exercise-exports")]
pub mod exercise;
#[cfg(feature = "text-exports")]
pub mod text;
#[cfg(feature = "text-exports")]
pub mod traces;

use crate::error::{Error, ErrorCode};
use std::cell::RefCell;
use wasm_bindgen::prelude::*;

/// Results of single operations: up to 16 f64 (a 4×4 matrix), and matrix input.
pub(crate) static mut SCRATCH: [f64; 16] = [0.0; 16];

thread_local! {
    static LAST_ERROR: RefCell<Option<Error>> = const { RefCell::new(None) };
}

#[cfg(any(feature = "core-exports", feature = "text-exports"))]
pub(crate) fn write(values: &[f64]) {
    // SAFETY: wasm is single-threaded here and no reference to SCRATCH outlives this call.
    let scratch = unsafe { &mut *std::ptr::addr_of_mut!(SCRATCH) };
    scratch[..values.len()].copy_from_slice(values);
}

pub(crate) fn fail(e: Error) -> u32 {
    let code = e.code as u32;
    LAST_ERROR.with(|l| *l.borrow_mut() = Some(e));
    code
}

// Traces (the text module) and exercises cross as a tape of bytes that JavaScript decodes into
// plain objects (crate::tape, web/src/core/tape.ts): smaller than serde-wasm-bindgen's objects
// built field by field through JS calls.
/// How much free memory a trace must find before it starts: far more than any trace needs,
/// so that its own allocations do not fail. A failed allocation would abort the module,
/// leaving a trap and a heap mid-update behind; this fails softly instead.
#[cfg(any(feature = "text-exports", feature = "exercise-exports"))]
const TRACE_HEADROOM: usize = 256 * 1024;

/// `f()`, or `OUT_OF_RANGE` when wasm memory is nearly full.
#[cfg(any(feature = "text-exports", feature = "exercise-exports"))]
fn with_headroom<T>(f: impl FnOnce() -> crate::Result<T>) -> crate::Result<T> {
    if !crate::buffers::room_for(TRACE_HEADROOM) {
        let message = "wasm memory is full (free some quaternion or vector buffers): no room for the derivation";
        return Err(Error::new(ErrorCode::OutOfRange, message));
    }
    f()
}

/// [`crate::tape::encode`] of `f()`, or no bytes after recording the error (`OUT_OF_RANGE`
/// when wasm memory is nearly full).
#[cfg(any(feature = "text-exports", feature = "exercise-exports"))]
pub(crate) fn taped<T: serde::Serialize>(f: impl FnOnce() -> crate::Result<T>) -> Vec<u8> {
    let encoded = with_headroom(f).and_then(|v| crate::tape::encode(&v).map_err(|e| Error::new(ErrorCode::InvalidArgument, e.0)));
    encoded.unwrap_or_else(|e| {
        fail(e);
        Vec::new()
    })
}

/// Address of the f64 scratch area in wasm memory (16 values).
#[wasm_bindgen]
pub fn scratch_ptr() -> *const f64 {
    std::ptr::addr_of!(SCRATCH).cast()
}

/// An address on the shadow stack (in linear memory) of this call's frame: the same number
/// for every call made while no other wasm call is under way. JavaScript compares it after a
/// `RangeError`: a JS stack overflow leaves it as it was (the instance is intact), one that
/// unwound through wasm frames leaves the stack pointer lowered (the instance is broken).
#[wasm_bindgen]
pub fn stack_probe() -> usize {
    let mark = 0u8;
    std::hint::black_box(&mark) as *const u8 as usize
}

/// The code of the last error (0 if none).
#[wasm_bindgen]
pub fn last_error_code() -> u32 {
    LAST_ERROR.with(|l| l.borrow().as_ref().map_or(0, |e| e.code as u32))
}

/// The message of the last error, numbers as markers (see [`Error::marked_message`]).
#[wasm_bindgen]
pub fn last_error_message() -> String {
    LAST_ERROR.with(|l| l.borrow().as_ref().map_or_else(String::new, |e| e.marked_message().to_owned()))
}

/// The 0-based position (in chars) of the last error in the text read, or -1 if it has none.
#[wasm_bindgen]
pub fn last_error_position() -> i32 {
    LAST_ERROR.with(|l| {
        l.borrow().as_ref().and_then(|e| e.position).map_or(-1, |p| i32::try_from(p).unwrap_or(i32::MAX))
    })
}

/// The stable name of an error code ("" for an unknown number).
#[wasm_bindgen]
pub fn error_code_name(code: u32) -> String {
    ErrorCode::from_u32(code).map_or_else(String::new, |c| c.name().to_owned())
}
