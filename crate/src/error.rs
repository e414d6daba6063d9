//! Typed errors with stable codes. Every fallible operation of the crate returns
//! [`Result`]; nothing in the crate panics on any input.

use std::fmt;

/// A stable error code. The numeric value crosses the wasm boundary; the name
/// (`ZERO_QUATERNION`, …) is what JavaScript sees as `QuatError.code`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[repr(u32)]
pub enum ErrorCode {
    /// A quaternion of zero norm where a non-zero one is needed (inverse, normalize, rotate).
    ZeroQuaternion = 1,
    /// A zero rotation axis: it has no direction, so no rotation.
    ZeroAxis = 2,
    /// NaN or ±∞ in an input, or a result that overflowed.
    NotFinite = 3,
    /// A parameter outside its documented range (e.g. slerp's u outside [0, 1]).
    OutOfRange = 4,
    /// A matrix that is not a rotation (not orthonormal, determinant not +1, bad last row).
    NotARotation = 5,
    /// Text that could not be read (answers, attributes); the message names the position.
    Parse = 6,
    /// The JavaScript API was used before `init()` resolved (raised by the TS layer only).
    NotInitialized = 7,
    /// An argument that is not one of the accepted names (an Euler order, a frame).
    InvalidArgument = 8,
    /// The wasm module crashed (a trap) and was restarted; the buffers it held are gone
    /// (raised by the TS layer only).
    CoreReset = 9,
}

impl ErrorCode {
    /// Every code, in numeric order.
    pub const ALL: [ErrorCode; 9] = [
        ErrorCode::ZeroQuaternion,
        ErrorCode::ZeroAxis,
        ErrorCode::NotFinite,
        ErrorCode::OutOfRange,
        ErrorCode::NotARotation,
        ErrorCode::Parse,
        ErrorCode::NotInitialized,
        ErrorCode::InvalidArgument,
        ErrorCode::CoreReset,
    ];

    /// The stable name, as JavaScript sees it.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            ErrorCode::ZeroQuaternion => "ZERO_QUATERNION",
            ErrorCode::ZeroAxis => "ZERO_AXIS",
            ErrorCode::NotFinite => "NOT_FINITE",
            ErrorCode::OutOfRange => "OUT_OF_RANGE",
            ErrorCode::NotARotation => "NOT_A_ROTATION",
            ErrorCode::Parse => "PARSE",
            ErrorCode::NotInitialized => "NOT_INITIALIZED",
            ErrorCode::InvalidArgument => "INVALID_ARGUMENT",
            ErrorCode::CoreReset => "CORE_RESET",
        }
    }

    /// The code for a numeric value, if there is one.
    #[must_use]
    pub fn from_u32(n: u32) -> Option<ErrorCode> {
        ErrorCode::ALL.iter().copied().find(|c| *c as u32 == n)
    }
}

/// An error: a stable code and a message that names the bad value.
///
/// Numbers in the message are kept exact (see [`Num`]) and shown the way JavaScript shows
/// them, so that a message names a value the way the user typed it.
#[derive(Clone, Debug, PartialEq)]
pub struct Error {
    pub code: ErrorCode,
    /// Where in the text a [`ErrorCode::Parse`] error is: a 0-based offset counted in
    /// Unicode scalar values (`char`s, not bytes), equal to the length at an unexpected end.
    /// `None` for errors that are not about a text.
    pub position: Option<usize>,
    /// Why a [`ErrorCode::Parse`] error happened, and the counts of a wrong count (`None` for
    /// other errors); see [`Error::reason`]. Boxed, so that every `Result` stays as small.
    pub detail: Option<Box<Detail>>,
    text: String,
}

impl Error {
    /// An error with a message; numbers in it should be formatted as [`Num`].
    #[must_use]
    pub fn new(code: ErrorCode, message: impl Into<String>) -> Self {
        Error { code, position: None, detail: None, text: message.into() }
    }

    /// A [`ErrorCode::Parse`] error at `position` (0-based, in `char`s) of the text read;
    /// the message should name the place in words too (its 1-based column).
    #[must_use]
    pub fn parse_at(position: usize, message: impl Into<String>) -> Self {
        Error { code: ErrorCode::Parse, position: Some(position), detail: None, text: message.into() }
    }

    /// The message, with every number shown as JavaScript shows it.
    #[must_use]
    pub fn message(&self) -> String {
        let mut out = String::with_capacity(self.text.len());
        let mut rest = self.text.as_str();
        while let Some(start) = rest.find(MARK) {
            out.push_str(&rest[..start]);
            let after = &rest[start + 1..];
            match after.get(..16).and_then(|h| u64::from_str_radix(h, 16).ok()) {
                Some(bits) if after[16..].starts_with(MARK) => {
                    out.push_str(&js_number(f64::from_bits(bits)));
                    rest = &after[17..];
                }
                _ => {
                    out.push(MARK);
                    rest = after;
                }
            }
        }
        out.push_str(rest);
        out
    }

    /// The message with numbers as markers: `\u{1}` + 16 hex digits of the f64's bits +
    /// `\u{1}`. The wasm bindings hand this to JavaScript, which shows each number with
    /// `String(n)`; so the wasm needs no float formatting (core's would add ~20 KB).
    #[must_use]
    pub fn marked_message(&self) -> &str {
        &self.text
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.code.name(), self.message())
    }
}

impl std::error::Error for Error {}

/// Why a text could not be read: a stable name (`Reason::name`) that crosses to JavaScript
/// as `QuatError.reason`, so that a page can say it in its own words.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Reason {
    /// Nothing but whitespace.
    Empty,
    /// The text ends where more is needed (`1 +`).
    UnexpectedEnd,
    /// A character that cannot stand there.
    UnexpectedCharacter,
    /// A word that is no number, constant, function or unit (`abc`, `90 degrees`).
    UnknownWord,
    /// A `(` or `[` that is not closed (or closed by the other kind).
    Unclosed,
    /// Too many or too few numbers or rows ([`Error::counts`] says how many).
    WrongCount,
    /// Four numbers where a vector (three) is asked.
    QuaternionForVector,
    /// Three numbers where a quaternion (four) is asked.
    VectorForQuaternion,
    /// Numbers separated by spaces that look like one expression (`1 / 2 0`).
    SpacesInList,
    /// A comma between digits where commas separate the numbers (`(0,5, 1)`).
    DecimalComma,
    /// A product of two factors that both have i, j or k (`(1 + i)(1 + j)`, `i·j`): for
    /// the student to multiply out (a multiply exercise must not be answered with its
    /// question).
    QuaternionProduct,
    DivisionByZero,
    /// A value beyond ±1.8e308.
    TooLarge,
    /// √ of a negative number.
    NegativeRoot,
    /// asin or acos of a number outside [−1, 1], tan of 90°.
    OutOfDomain,
    /// A function whose argument needs parentheses (`sqrt 2`, `cos π/4`).
    NeedsParentheses,
    /// An angle function or unit where no angle is asked (`acos` in a vector, `acos(x)°`).
    MisplacedAngle,
    /// Nested deeper than [`MAX_DEPTH`](crate::parse::MAX_DEPTH).
    TooDeep,
    /// UTF-8 text read in another encoding (`45Â°` for `45°`).
    Encoding,
    /// Nothing between two commas, or before the first or after the last (`(0, 1,, 0)`).
    MissingNumber,
    /// i, j or k where only a real number may stand: in a divisor (`1/(1 + i)`), or in what
    /// √, sqrt, sin, cos or tan take.
    RealOnly,
}

impl Reason {
    /// Every reason, in the order of [`Reason::name`]'s table.
    pub const ALL: [Reason; 21] = [
        Reason::Empty,
        Reason::UnexpectedEnd,
        Reason::UnexpectedCharacter,
        Reason::UnknownWord,
        Reason::Unclosed,
        Reason::WrongCount,
        Reason::QuaternionForVector,
        Reason::VectorForQuaternion,
        Reason::SpacesInList,
        Reason::DecimalComma,
        Reason::QuaternionProduct,
        Reason::DivisionByZero,
        Reason::TooLarge,
        Reason::NegativeRoot,
        Reason::OutOfDomain,
        Reason::NeedsParentheses,
        Reason::MisplacedAngle,
        Reason::TooDeep,
        Reason::Encoding,
        Reason::MissingNumber,
        Reason::RealOnly,
    ];

    /// The stable name, as JavaScript sees it: `unexpected-end`, `wrong-count`, …
    #[must_use]
    pub fn name(self) -> &'static str {
        REASON_NAMES[self as usize]
    }
}

const REASON_NAMES: [&str; 21] = [
    "empty",
    "unexpected-end",
    "unexpected-character",
    "unknown-word",
    "unclosed",
    "wrong-count",
    "quaternion-for-vector",
    "vector-for-quaternion",
    "spaces-in-list",
    "decimal-comma",
    "quaternion-product",
    "division-by-zero",
    "too-large",
    "negative-root",
    "out-of-domain",
    "needs-parentheses",
    "misplaced-angle",
    "too-deep",
    "encoding",
    "missing-number",
    "real-only",
];

/// Why a text could not be read, and for a wrong count the counts (expected, found).
#[derive(Clone, Debug, PartialEq)]
pub struct Detail {
    pub reason: Reason,
    pub counts: Option<(usize, usize)>,
}

impl Error {
    /// Why a [`ErrorCode::Parse`] error happened, for messages in other words.
    #[must_use]
    pub fn reason(&self) -> Option<Reason> {
        self.detail.as_ref().map(|d| d.reason)
    }

    /// For a wrong count: the count expected and the count found.
    #[must_use]
    pub fn counts(&self) -> Option<(usize, usize)> {
        self.detail.as_ref().and_then(|d| d.counts)
    }

    /// The same error with `reason` (and the counts it had).
    #[must_use]
    pub(crate) fn because(mut self, reason: Reason) -> Self {
        self.detail = Some(Box::new(Detail { reason, counts: self.counts() }));
        self
    }
}

const MARK: char = '\u{1}';

/// A number in a message: written as an exact marker that [`Error::message`] (natively)
/// or the JavaScript API shows as JavaScript would (`1`, `0.5`, `1e+300`, `NaN`, `Infinity`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Num(pub f64);

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{MARK}{:016x}{MARK}", self.0.to_bits())
    }
}

/// `x` as JavaScript's `String(x)` shows it: shortest round-trip digits, exponential below
/// 1e-6 and from 1e21.
fn js_number(x: f64) -> String {
    if x.is_nan() {
        "NaN".into()
    } else if x.is_infinite() {
        (if x > 0.0 { "Infinity" } else { "-Infinity" }).into()
    } else if x == 0.0 {
        "0".into() // JavaScript shows −0 as 0 too
    } else if x.abs() < 1e-6 || x.abs() >= 1e21 {
        let e = format!("{x:e}");
        match e.split_once('e') {
            Some((m, exp)) if !exp.starts_with('-') => format!("{m}e+{exp}"),
            _ => e,
        }
    } else {
        format!("{x}")
    }
}

/// `(a, b, c)` with each number as a [`Num`].
#[must_use]
pub fn tuple(values: &[f64]) -> String {
    let parts: Vec<String> = values.iter().map(|v| Num(*v).to_string()).collect();
    format!("({})", parts.join(", "))
}

pub type Result<T> = std::result::Result<T, Error>;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_read_as_javascript_writes_them() {
        for (x, js) in [
            (1.0, "1"),
            (0.5, "0.5"),
            (-0.25, "-0.25"),
            (1e300, "1e+300"),
            (1.5e-7, "1.5e-7"),
            (0.000001, "0.000001"),
            (1e21, "1e+21"),
            (-2e-300, "-2e-300"),
            (123456.0, "123456"),
            (0.1 + 0.2, "0.30000000000000004"),
            (-0.0, "0"),
            (f64::NAN, "NaN"),
            (f64::INFINITY, "Infinity"),
            (f64::NEG_INFINITY, "-Infinity"),
        ] {
            assert_eq!(js_number(x), js, "{js}");
            let e = Error::new(ErrorCode::NotFinite, format!("got {} here", Num(x)));
            assert_eq!(e.message(), format!("got {js} here"), "a marker renders as JavaScript would");
        }
        let e = Error::new(ErrorCode::ZeroAxis, format!("axis {}", tuple(&[1.0, -2.5, 0.0])));
        assert_eq!(e.message(), "axis (1, -2.5, 0)");
        assert_eq!(e.to_string(), "ZERO_AXIS: axis (1, -2.5, 0)");
        let odd = Error::new(ErrorCode::Parse, "a \u{1} that is no marker \u{1}1");
        assert_eq!(odd.message(), "a \u{1} that is no marker \u{1}1", "stray marks stay as they are");
    }

    #[test]
    fn every_code_has_a_distinct_name_and_number() {
        for (i, c) in ErrorCode::ALL.iter().enumerate() {
            assert_eq!(*c as u32, i as u32 + 1, "codes are numbered 1.. in order");
            assert_eq!(ErrorCode::from_u32(*c as u32), Some(*c));
        }
        assert_eq!(ErrorCode::from_u32(0), None);
        assert_eq!(ErrorCode::from_u32(99), None);
    }
}
