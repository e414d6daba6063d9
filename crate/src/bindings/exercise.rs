//! The exercise module's exports: generating exercises and checking answers already read
//! (crate::exercise). It holds no parser: JavaScript reads each answer with the text
//! module's `exercise_read` and passes the values here, so that the parser (~11 KB gzipped)
//! is not in two modules. A problem is a pure function of (type, seed, level, mode), so
//! checking regenerates it from those four instead of reading the exercise data back.

use super::taped;
use crate::exercise::ReadAnswer;
use wasm_bindgen::prelude::*;

/// The exercise, encoded by [`crate::tape`] (no bytes on error: unknown type or mode, level
/// outside 1–3).
#[wasm_bindgen]
pub fn exercise_generate(kind: &str, seed: u32, level: u32, mode: &str) -> Vec<u8> {
    taped(|| crate::exercise::generate(kind, seed, level, mode))
}

/// Checks answers read by `exercise_read`: `values` holds them one after the other, and
/// `lengths` two numbers per part: how many values the answer has, and how many the
/// quaternion answer read in the other component order has (-1 when it does not read so, or
/// is not a quaternion). Returns the verdicts per part, encoded by [`crate::tape`] (no bytes
/// on error).
#[wasm_bindgen]
pub fn exercise_check_read(kind: &str, seed: u32, level: u32, mode: &str, values: &[f64], lengths: &[i32]) -> Vec<u8> {
    taped(|| {
        let ex = crate::exercise::generate(kind, seed, level, mode)?;
        let mut rest = values;
        let mut take = |n: i32| -> Option<Vec<f64>> {
            let n = usize::try_from(n).ok()?.min(rest.len());
            let (taken, left) = rest.split_at(n);
            rest = left;
            Some(taken.to_vec())
        };
        let mut read = Vec::with_capacity(lengths.len() / 2);
        for pair in lengths.chunks_exact(2) {
            let value = take(pair[0]).unwrap_or_default();
            read.push(ReadAnswer { value, other_order: take(pair[1]) });
        }
        Ok(crate::exercise::check_read(&ex, read))
    })
}
