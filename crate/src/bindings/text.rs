//! The text module's exports: reading what people type (crate::parse), exercise answers
//! included (the exercise module checks what is read here). Each reader writes its values into the scratch area and returns a
//! status; on ErrorCode::Parse, `last_error_position` says where in the text.

use super::{fail, write};
use crate::error::{Error, ErrorCode, Result};
use wasm_bindgen::prelude::*;

/// The most numbers `parse_list` reads (the scratch area's size).
const PARSE_LIST_MAX: u32 = 16;

thread_local! {
    static PARSED_LIST_LEN: std::cell::Cell<u32> = const { std::cell::Cell::new(0) };
}

/// Writes parsed values (at most 16) and returns 0, or records the error; one function for
/// every reader, so that the wasm has one copy.
#[inline(never)]
fn parsed(r: Result<Vec<f64>>) -> u32 {
    match r {
        Ok(v) => {
            let n = v.len().min(16);
            write(v.get(..n).unwrap_or(&[]));
            PARSED_LIST_LEN.with(|len| len.set(n as u32));
            0
        }
        Err(e) => fail(e),
    }
}

/// Reads a number expression; writes it to `scratch[0]`.
#[wasm_bindgen]
pub fn parse_number(text: &str) -> u32 {
    parsed(crate::parse::read(text, crate::parse::Form::Number))
}

/// Reads an angle; writes (radians, value as written, unit: 0 = rad, 1 = deg).
#[wasm_bindgen]
pub fn parse_angle(text: &str, default_degrees: bool) -> u32 {
    use crate::parse::AngleUnit;
    let default = if default_degrees { AngleUnit::Degrees } else { AngleUnit::Radians };
    parsed(crate::parse::read(text, crate::parse::Form::Angle(default)))
}

/// Reads a list of exactly `count` numbers (1–16), or of 1–16 when `count` is 0; writes
/// them to `scratch[0..n]`, n being `parsed_list_len()`.
#[wasm_bindgen]
pub fn parse_list(text: &str, count: u32) -> u32 {
    use crate::parse::Count;
    if count > PARSE_LIST_MAX {
        return fail(Error::new(
            ErrorCode::OutOfRange,
            format!("a list read at once has at most {PARSE_LIST_MAX} numbers, got count {count}"),
        ));
    }
    let count = if count == 0 { Count::AtMost(PARSE_LIST_MAX as usize) } else { Count::Exactly(count as usize) };
    parsed(crate::parse::read(text, crate::parse::Form::List(count, "the list")))
}

/// The reason of the last parse error: 1 + its index in `crate::parse::Reason::ALL` (the
/// order of `PARSE_REASONS` in JavaScript), or 0 if it has none.
#[wasm_bindgen]
pub fn last_error_reason() -> u32 {
    super::LAST_ERROR.with(|l| l.borrow().as_ref().and_then(Error::reason).map_or(0, |r| r as u32 + 1))
}

/// For a wrong count in the last parse error: the count expected (`found` false) or the
/// count found (`found` true); -1 for other errors.
#[wasm_bindgen]
pub fn last_error_count(found: bool) -> i32 {
    super::LAST_ERROR.with(|l| {
        let counts = l.borrow().as_ref().and_then(Error::counts);
        counts.map_or(-1, |(expected, got)| i32::try_from(if found { got } else { expected }).unwrap_or(i32::MAX))
    })
}

/// How many numbers the last successful `parse_*` call wrote (for `parse_list`).
#[wasm_bindgen]
pub fn parsed_list_len() -> u32 {
    PARSED_LIST_LEN.with(std::cell::Cell::get)
}

/// Reads a vector (three numbers); writes (x, y, z).
#[wasm_bindgen]
pub fn parse_vector(text: &str) -> u32 {
    use crate::parse::Count;
    parsed(crate::parse::read(text, crate::parse::Form::List(Count::Exactly(3), "the vector")))
}

/// Reads a quaternion (a plain list of 4 in x, y, z, w order if `xyzw`, else w, x, y, z);
/// writes (w, x, y, z).
#[wasm_bindgen]
pub fn parse_quaternion(text: &str, xyzw: bool) -> u32 {
    use crate::parse::ComponentOrder;
    let order = if xyzw { ComponentOrder::Xyzw } else { ComponentOrder::Wxyz };
    parsed(crate::parse::read(text, crate::parse::Form::Quaternion(order)))
}

/// Reads a `size` × `size` matrix (3 or 4); writes its 9 or 16 values row-major, as written.
#[wasm_bindgen]
pub fn parse_matrix(text: &str, size: u32) -> u32 {
    parsed(crate::parse::read(text, crate::parse::Form::Matrix(size as usize)))
}

// ---------------------------------------------------------------------------------------
// Reading exercise answers: the exercise module (bindings/exercise.rs) generates and checks,
// on values read here.

/// Reads one answer as the checker reads it (`answer`: quaternion, vector, axis, number,
/// angle, matrix; `xyzw`: the order of a list of four); writes its values (see
/// `exercise::read_answer`), `parsed_list_len()` of them.
#[wasm_bindgen]
pub fn exercise_read(answer: &str, xyzw: bool, text: &str) -> u32 {
    use crate::parse::ComponentOrder;
    let order = if xyzw { ComponentOrder::Xyzw } else { ComponentOrder::Wxyz };
    parsed(crate::exercise::AnswerKind::parse(answer).and_then(|k| crate::exercise::read_answer(k, order, text)))
}
