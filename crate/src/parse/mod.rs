//! Reading numbers, angles, lists, vectors, quaternions and matrices from text: element
//! attributes, and the answers students type.
//!
//! ## Notation
//! - A number is an expression: decimals (`0.5`, `.5`, `1.`, `1e-3`, `2E+5`), the operators
//!   `+ - * / × · ÷`, unary signs, parentheses, `π` or `pi`, and square roots `√2`, `√(…)`,
//!   `sqrt(…)`. The minus sign `−` (U+2212) is accepted wherever `-` is.
//! - A quaternion is the same expression over the reals and the units `i`, `j`, `k`,
//!   evaluated with quaternion arithmetic, with one rule of pedagogy: of the two factors of
//!   a product, at least one is real (by its form: it has no i, j or k), and a divisor is
//!   real. So sums and differences in any order combine (`i + 2(j − k) + 3`, `i + i` is 2i,
//!   `(1 + i)/2 + (j + k)/2`), scalar multiples are written or implicit, before or after
//!   (`2(i + j)`, `(i + j)2`, `(√2/4)(-i - k)`, `sin(30°)(-i - k)/√2`, `0.5*j`, `k/2`), but
//!   `(1 + i)(1 + j)`, `i·j` and `2i(3j)` are refused ([`Reason::QuaternionProduct`]: a
//!   multiply exercise is not answered with its question), as are `1/(1 + i)` and i, j, k in
//!   what √, sin, cos, tan take ([`Reason::RealOnly`]).
//!
//! ## Grammar
//! ```text
//! sum           := product (("+" | "-") product)*
//! product       := signed (("*" | "×" | "·" | "/" | "÷") signed)*
//! signed        := ("+" | "-")* juxtaposition
//! juxtaposition := primary factor*        factor: a primary that is no number, except
//!                                         right after ")" ((i + j)2)
//! primary       := decimal | π | pi | i | j | k | √ primary | sqrt "(" sum ")"
//!                | "(" sum ")" | function
//! function      := (sin | cos | tan) ("(" sum [unit] ")" | signed [unit])
//!                | (asin | acos | atan …) ("(" sum ")" | signed)
//! unit          := ° | deg | rad
//! ```
//! Precedence, tightest first: `√` (it takes the one primary after it: `√2/2` is (√2)/2,
//! `√2π` is (√2)·π) and the functions; implicit multiplication, which binds tighter than
//! the written operators (`2π/3` is (2π)/3, `1/2π` is 1/(2π), `2i(3j)` is a product of two
//! quaternions); unary signs (`-2i` is −(2i)); `* / × · ÷`, left to right (`1/2/2` is ¼);
//! `+ -`, left to right. One exception follows from the rule that divisors are real: an
//! implicit product after `/` whose first factor is real and a later one is not divides by
//! the real factors only, and the rest multiplies the quotient — `1/2(1 + i)` is
//! (1 + i)/2 and `√2/2k` is (√2/2)k, as students mean them. i, j, k are units only where
//! a quaternion is read; `pii` is π·i; two units in a row with nothing between (`0.5jj`)
//! are a typo, not the product i·j.
//! - Whitespace may stand between any two tokens, except in whitespace-separated lists,
//!   where it separates the numbers (so there `1 / 2` is three elements: use commas).
//! - Functions `sin`, `cos`, `tan` (any case) take an angle: radians, or a unit inside the
//!   argument (`cos(45°)`, `sin(π/6)`, `cos(90 deg)`). With parentheses the argument is
//!   anything; without them (`sin 30°`, `cos 2π`) it is one signed number or implicit product
//!   with its unit, and only `+` or `-` may follow it: `cos π/4` is an error (cos(π/4) or
//!   (cos π)/4?), so is `sin 30° * 2`. They bind like `√`: `2 sin 30°` is 2·sin(30°), and
//!   `cos 45° + sin 45° k` is a quaternion. Values within 1e-15 of 0, ±½, ±√½, ±√3/2, ±1
//!   are those (`sin 30°` is 0.5, though π/6 is not exact in binary).
//! - The inverse functions `asin` `acos` `atan` (or `arcsin` `arccos` `arctan`) give an
//!   angle in radians, so they stand only where an angle is read (or inside the argument of
//!   sin, cos, tan): `2acos(0.7071)` is an angle in radians whatever the default unit, and
//!   degrees after it are an error.
//! - π (or `pi`) in an angle also makes it radians by its notation (`π/3` is 60° whatever
//!   the default unit); a unit written after it still counts (`π/3 rad`).
//! - A decimal comma (`0,5`: a comma between digits) is read as a point where no comma can
//!   separate numbers: in a number, an angle, and a quaternion expression with i, j or k
//!   (`0,7071 - 0,7071j`). In lists commas separate the numbers, unless `;` does
//!   (`(0,5774; -0,5774; 0,5774)`, `0,5; 0,5; 0,5; 0,5`: what a decimal-comma locale
//!   writes), or the list cannot be read with commas as separators and all its commas stand
//!   between digits of numbers separated by spaces (`0,5 0 0`); a list where some commas
//!   have a space after them and others stand between digits (`(0,5, 1)`) is an error that
//!   says to write a point or `;`; `0,0,1` is three numbers.
//! - Values are finite: division by zero, overflow and √ of a negative number are errors.
//! - An angle is a number with an optional unit `deg`, `°` or `rad`, in any case, with or
//!   without a space: `90deg`, `90 °`, `π/2`, `1.57 rad`. Without a unit a default applies.
//! - A list is numbers separated by `;`, or commas, or, when there is neither, by
//!   whitespace, in at most one pair of `[ ]` or `( )`: `0 0 1`, `[0, 0, 1]`,
//!   `(1/√2, 0, 1/√2)`; a bracketed list with `;` or commas may have a number before it
//!   and/or a divisor after it: `(1, -1, 1)/√3`, `1/√3 (1, -1, 1)`, `2·(0.5, 0, 0)`.
//! - A quaternion text is a quaternion expression (above), or `(s, [x, y, z])` with `[ ]` or
//!   `( )` around the vector, or a list of 4 in a stated [`ComponentOrder`]. Without i, j, k
//!   numbers separated by spaces are a list (`1 0 0 0`) unless a word is an operator
//!   (`√2 / 2`).
//! - A matrix is rows separated by `;` or line breaks, or bracketed rows
//!   (`[[1, 0, 0], [0, 1, 0], [0, 0, 1]]`, `[1 0 0] [0 1 0] [0 0 1]`), or all size² numbers
//!   in one list; it is read row-major, as written.
//!
//! ## Errors
//! Every failure to read is an [`ErrorCode::Parse`] error whose [`Error::position`] is the
//! 0-based offset, in `char`s, of the offending character (the text's length at an
//! unexpected end); the message names the 1-based column and what was expected, and
//! [`Error::reason`] says why as a stable [`Reason`] (with [`Error::counts`] for a wrong
//! count), for pages that say it in their own words. No input
//! panics: text is read as `char`s (never split inside a UTF-8 sequence) and nesting is
//! limited to [`MAX_DEPTH`].
//!
//! ## Layout
//! This file holds the readers of each form; `span` (trimming, brackets, splitting),
//! `errors`, `list`, `expr` (the expression reader), `value` (its quaternion values and
//! their arithmetic), `functions` (sin, cos, tan and the inverse ones) and `decimal`
//! (decimal → f64) the parts they share.

use crate::error::{Error, ErrorCode, Result};
// Re-exported where the parser's users have always found them.
pub use crate::error::{Detail, Reason};
use glam::{DQuat, DVec3};
use std::f64::consts::PI;

mod decimal;
mod errors;
mod expr;
mod functions;
mod list;
mod span;
mod value;
#[cfg(test)]
mod tests;

use self::{decimal::*, errors::*, expr::*, functions::*, list::*, span::*, value::*};

/// The deepest nesting of parentheses and roots in one expression.
pub const MAX_DEPTH: usize = 64;

/// The unit an angle is written in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AngleUnit {
    Radians,
    Degrees,
}

/// An angle as read: `value` in `unit` as written (90 for `90deg`), and the same in radians.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Angle {
    pub radians: f64,
    pub unit: AngleUnit,
    pub value: f64,
}

/// The order of the components of a quaternion written as a plain list of four numbers.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ComponentOrder {
    /// Display order: w (the real part) first.
    Wxyz,
    /// Storage order (glam, three.js, GPU buffers): w last.
    Xyzw,
}

/// Reads a number expression: `0.5`, `-1e-3`, `√2/2`, `2π/3`, `(1 + √5)/2`.
///
/// # Errors
/// [`ErrorCode::Parse`] at the offending character (see the [module docs](self)).
pub fn number(text: &str) -> Result<f64> {
    read(text, Form::Number).map(|v| get(&v, 0))
}

/// Reads an angle: a number and an optional unit (`90deg`, `90°`, `π/2 rad`); a number
/// without a unit is in `default_unit`.
///
/// # Errors
/// [`ErrorCode::Parse`] at the offending character, e.g. at an unknown unit.
pub fn angle(text: &str, default_unit: AngleUnit) -> Result<Angle> {
    let v = read(text, Form::Angle(default_unit))?;
    let unit = if get(&v, 2) == 1.0 { AngleUnit::Degrees } else { AngleUnit::Radians };
    Ok(Angle { radians: get(&v, 0), unit, value: get(&v, 1) })
}

/// Reads a list of one or more numbers: `0 0 1`, `0, 0, 1`, `[0, 0, 1]`, `(1/√2, 0, 1/√2)`.
///
/// # Errors
/// [`ErrorCode::Parse`] at the offending character; an empty list is an error.
pub fn list(text: &str) -> Result<Vec<f64>> {
    list_at_most(text, usize::MAX)
}

/// Reads a list of one to `max` numbers, as [`list`].
///
/// # Errors
/// As [`list`], and for more than `max` numbers (at the first extra one).
pub fn list_at_most(text: &str, max: usize) -> Result<Vec<f64>> {
    read(text, Form::List(Count::AtMost(max), "the list"))
}

/// Reads a list of exactly `count` numbers, as [`list`]; `what` names it in messages, as a
/// noun phrase: "the axis", "row 2".
///
/// # Errors
/// As [`list`], and for a wrong count: the message names `what`, the count expected and the
/// count found (with a hint to use commas when numbers were separated by spaces).
pub fn list_of(text: &str, count: usize, what: &str) -> Result<Vec<f64>> {
    read(text, Form::List(Count::Exactly(count), what))
}

/// Reads a vector: a list of three numbers (x, y, z).
///
/// # Errors
/// As [`list_of`].
pub fn vector(text: &str) -> Result<DVec3> {
    let v = list_of(text, 3, "the vector")?;
    Ok(DVec3::new(get(&v, 0), get(&v, 1), get(&v, 2)))
}

/// Reads a quaternion: an expression such as `w + xi + yj + zk` or `1 + 2(i + j)`,
/// `(s, [x, y, z])`, or a list of four numbers in `list_order`.
///
/// # Errors
/// [`ErrorCode::Parse`] at the offending character, e.g. at the second factor of a product
/// of quaternions (`(1 + i)(1 + j)`).
pub fn quaternion(text: &str, list_order: ComponentOrder) -> Result<DQuat> {
    let v = read(text, Form::Quaternion(list_order))?;
    Ok(DQuat::from_xyzw(get(&v, 1), get(&v, 2), get(&v, 3), get(&v, 0)))
}

/// Reads a `size` × `size` matrix (3 or 4) and returns its values row-major, as written.
///
/// # Errors
/// [`ErrorCode::OutOfRange`] for another size; [`ErrorCode::Parse`] at the offending
/// character, e.g. for a ragged row (naming the row) or a wrong number of rows.
pub fn matrix(text: &str, size: usize) -> Result<Vec<f64>> {
    read(text, Form::Matrix(size))
}

#[derive(Clone, Copy)]
pub(crate) enum Count {
    Exactly(usize),
    AtMost(usize),
}


/// What a text is read as.
#[derive(Clone, Copy)]
pub(crate) enum Form<'a> {
    Number,
    Angle(AngleUnit),
    List(Count, &'a str),
    Quaternion(ComponentOrder),
    Matrix(usize),
}

/// Reads `text` as `form` and returns its numbers: the number; (radians, value, unit as 0
/// for rad, 1 for deg); the list; (w, x, y, z); the matrix row-major. One function for all,
/// so that the wasm holds one copy of the plumbing.
#[inline(never)]
pub(crate) fn read(text: &str, form: Form) -> Result<Vec<f64>> {
    let s = chars(text);
    let whole = trim(&s, (0, s.len()));
    let mut out = Vec::with_capacity(16);
    match form {
        Form::Number => {
            let mut r = Reader::new(&s, whole, true);
            r.commas = true;
            out.push(filled(r, "an operator or the end")?.w());
        }
        Form::Angle(unit) => read_angle(&s, whole, unit, &mut out)?,
        Form::List(count, what) => read_into(&s, whole, count, what, &mut out)?,
        Form::Quaternion(order) => out.extend(read_quaternion(&s, whole, order)?),
        Form::Matrix(size) => read_matrix(&s, whole, size, &mut out)?,
    }
    Ok(out)
}

fn read_angle(s: &[char], whole: Span, default_unit: AngleUnit, out: &mut Vec<f64>) -> Result<()> {
    let mut r = Reader::new(s, whole, true);
    (r.commas, r.angles) = (true, true);
    let value = r.sum();
    let value = r.check(value)?.w();
    r.skip_ws();
    let at = r.pos;
    let degrees = match r.angle_unit() {
        // asin, acos and atan give radians: degrees after them would say otherwise.
        Some(true) if r.inverse_at.is_some() => {
            let why = ": asin, acos and atan give radians, so write no degrees after them";
            return Err(error_at(at, "degrees after an inverse function", why, Reason::MisplacedAngle));
        }
        Some(degrees) => degrees,
        None if r.peek().is_some_and(|c| c.is_ascii_alphabetic()) => {
            return Err(unexpected(s, r.pos, "a unit (deg, ° or rad) or the end"));
        }
        None if r.peek().is_some() => return Err(r.fail("an operator, a unit (deg, ° or rad) or the end")),
        None => default_unit == AngleUnit::Degrees && r.inverse_at.is_none() && !mentions_pi(s, whole),
    };
    r.skip_ws();
    r.end("the end")?;
    let radians = if degrees { value * PI / 180.0 } else { value };
    if !radians.is_finite() {
        return Err(error_at(0, "the angle", " is too large to convert to radians", Reason::TooLarge));
    }
    out.extend([radians, value, f64::from(u8::from(degrees))]);
    Ok(())
}

/// (w, x, y, z)
fn read_quaternion(s: &[char], whole: Span, order: ComponentOrder) -> Result<[f64; 4]> {
    let inner = strip(s, whole)?;
    let parts = split(s, inner, Sep::Comma, true);
    let mut v = Vec::new();
    // `[1 + i]`: square brackets around a whole expression, which has only parentheses.
    let unbracketed = if s.get(whole.0) == Some(&'[') { inner } else { whole };
    // Decimal commas in an expression (`0,7071 - 0,7071j`): no list has i, j or k.
    let decimal = has_units(s, inner) && (inner.0..inner.1).all(|k| s.get(k) != Some(&',') || tight(s, k));
    if parts.len() > 1 {
        if let [scalar, vector] = parts[..] {
            if is_group(s, vector) {
                v.push(expression(s, scalar, true, false, "an operator or \",\"")?);
                read_into(s, vector, Count::Exactly(3), "the vector part", &mut v)?;
                return Ok([get(&v, 0), get(&v, 1), get(&v, 2), get(&v, 3)]);
            }
        }
        if decimal {
            return quaternion_expression(s, unbracketed, true);
        }
    } else if separated(s, inner).is_none() {
        // Without commas: numbers separated by spaces are a list, unless one has i, j, k
        // or a word is an operator (`0.5 + 0.5i`, `√2 / 2`).
        let words = words(s, inner, false);
        if words.len() < 2 || has_units(s, inner) || words.iter().any(|&w| looks_split(slice(s, w))) {
            return quaternion_expression(s, unbracketed, decimal);
        }
    }
    read_into(s, whole, Count::Exactly(4), "the quaternion", &mut v)?;
    Ok(match order {
        ComponentOrder::Wxyz => [get(&v, 0), get(&v, 1), get(&v, 2), get(&v, 3)],
        ComponentOrder::Xyzw => [get(&v, 3), get(&v, 0), get(&v, 1), get(&v, 2)],
    })
}

fn get(v: &[f64], k: usize) -> f64 {
    v.get(k).copied().unwrap_or(0.0)
}

fn read_matrix(s: &[char], whole: Span, size: usize, out: &mut Vec<f64>) -> Result<()> {
    let name = match size {
        3 => "a 3×3 matrix",
        4 => "a 4×4 matrix",
        _ => return Err(Error::new(ErrorCode::OutOfRange, format!("a matrix must be 3×3 or 4×4, got size {size}"))),
    };
    let inner = strip(s, whole)?;
    let Some(rows) = rows(s, inner) else {
        return read_into(s, whole, Count::Exactly(size * size), name, out);
    };
    if rows.len() != size {
        return Err(wrong_count(&rows, Count::Exactly(size), "row", name, inner.1, false));
    }
    for (k, &row) in rows.iter().enumerate() {
        let what = ["row 1", "row 2", "row 3", "row 4"].get(k).copied().unwrap_or("a row");
        read_into(s, row, Count::Exactly(size), what, out)?;
    }
    Ok(())
}

/// Whether the text has π in it (`π` or the name `pi`, any case): an angle written with π
/// is in radians by its notation, as one with an inverse function is.
fn mentions_pi(s: &[char], (start, end): Span) -> bool {
    let text = s.get(start..end.min(s.len())).unwrap_or_default();
    text.contains(&'π') || text.windows(2).any(|w| w[0].eq_ignore_ascii_case(&'p') && w[1].eq_ignore_ascii_case(&'i'))
}

#[cfg(test)]
mod pi_tests {
    use super::*;

    #[test]
    fn an_angle_with_pi_is_radians_whatever_the_default() {
        for text in ["π/3", "pi/3", "PI / 3", "2π/6", "(π/3)"] {
            let v = read(text, Form::Angle(AngleUnit::Degrees)).unwrap_or_else(|e| panic!("{text:?}: {e}"));
            assert!((v[0] - PI / 3.0).abs() < 1e-15, "{text:?} with degrees by default is π/3 rad: {v:?}");
            assert_eq!(v[2], 0.0, "{text:?}: radians");
            let r = read(text, Form::Angle(AngleUnit::Radians)).unwrap();
            assert_eq!(r, v, "{text:?} reads alike with either default");
        }
        // A bare number still takes the default, and a written unit still counts.
        assert_eq!(read("60", Form::Angle(AngleUnit::Degrees)).unwrap()[2], 1.0, "60 with degrees by default");
        let written = read("180/π deg", Form::Angle(AngleUnit::Radians)).unwrap();
        assert!((written[0] - 1.0).abs() < 1e-15 && written[2] == 1.0, "180/π deg is 1 rad, in degrees: {written:?}");
    }
}
