//! Number expressions: a recursive-descent reader of sums, products, roots and decimals.

use super::*;

/// The functions: the inverse ones first (`arcsin` before `asin`), then sin, cos, tan; the
/// index mod 3 says which of sin, cos, tan. Then the constants, for [`has_units`].
pub(super) const NAMES: [&str; 11] = ["arcsin", "arccos", "arctan", "asin", "acos", "atan", "sin", "cos", "tan", "sqrt", "pi"];

/// The first function of [`NAMES`] that is not an inverse one.
const SIN: usize = 6;
/// Where the constants start in [`NAMES`].
const SQRT: usize = 9;

/// sin and cos at multiples of 30° and 45°, as the nearest f64: a computed value within
/// 1e-15 of one is taken as it (π/6 is not exact, so sin(π/6) computes as
/// 0.49999999999999994), so that `sin 30°` reads as 0.5 and `cos 45° + sin 45° k` has
/// equal parts.
const EXACT: [f64; 5] = [0.0, 0.5, std::f64::consts::FRAC_1_SQRT_2, 0.866_025_403_784_438_6, 1.0];

#[inline(never)]
fn snap(v: f64) -> f64 {
    match EXACT.iter().find(|&&e| (v.abs() - e).abs() <= 1e-15) {
        Some(&e) if e > 0.0 => e.copysign(v),
        Some(_) => 0.0,
        None => v,
    }
}

/// The function `k` of [`NAMES`] at `x` (radians for sin, cos, tan); NaN outside its domain.
#[inline(never)]
fn evaluate(k: usize, x: f64) -> f64 {
    let (sin, cos) = (snap(x.sin()), snap(x.cos()));
    match k {
        // asin through atan2, which the text module has already (libm's asin would add
        // 0.3 KB gzipped); (1 − x)(1 + x) keeps 1 − x² exact near ±1.
        0 | 3 => x.atan2(((1.0 - x) * (1.0 + x)).sqrt()),
        1 | 4 => x.acos(),
        2 | 5 => x.atan(),
        SIN => sin,
        7 => cos,
        _ if cos == 0.0 => f64::NAN,
        _ => sin / cos,
    }
}

/// Reads one expression that must fill the span (whitespace around it aside).
#[inline(never)]
pub(super) fn expression(s: &[char], span: Span, spaces: bool, expected: &str) -> Result<f64> {
    filled(Reader::new(s, span, spaces), expected)
}

/// The expression of `r`, which must fill its span.
pub(super) fn filled(mut r: Reader, expected: &str) -> Result<f64> {
    r.skip_ws();
    let v = r.sum();
    let v = r.check(v)?;
    r.skip_ws();
    r.end(expected)?;
    Ok(v)
}

/// A recursive-descent reader of one span of the text.
///
/// Its expression methods return the value, or NaN after recording the first error in
/// `error` (values are always finite, so NaN marks a failure, and it propagates through the
/// arithmetic by itself). A plain f64 return keeps the wasm much smaller than `Result`.
pub(super) struct Reader<'a> {
    pub(super) s: &'a [char],
    pub(super) pos: usize,
    pub(super) end: usize,
    /// Whitespace may stand between tokens (else it ends the expression).
    pub(super) spaces: bool,
    /// i, j, k end a product (Hamilton form), and so does a `*` before one.
    pub(super) units: bool,
    pub(super) depth: usize,
    /// A comma between digits is a decimal point (`0,5`): where no comma separates numbers.
    pub(super) commas: bool,
    /// Inverse functions may stand outside the argument of sin, cos or tan: an angle is read.
    pub(super) angles: bool,
    /// How many arguments of sin, cos or tan enclose the position.
    pub(super) trig: usize,
    /// Where the first inverse function outside those arguments is: it makes an angle
    /// radians.
    pub(super) inverse_at: Option<usize>,
    pub(super) error: Option<Error>,
}

impl<'a> Reader<'a> {
    pub(super) fn new(s: &'a [char], (start, end): Span, spaces: bool) -> Self {
        let end = end.min(s.len());
        Reader { s, pos: start, end, spaces, units: false, depth: 0, commas: false, angles: false, trig: 0, inverse_at: None, error: None }
    }

    pub(super) fn at(&self, i: usize) -> Option<char> {
        if i < self.end { self.s.get(i).copied() } else { None }
    }

    pub(super) fn peek(&self) -> Option<char> {
        self.at(self.pos)
    }

    #[inline(never)]
    pub(super) fn skip_ws(&mut self) {
        if self.spaces {
            while self.peek().is_some_and(space) {
                self.pos += 1;
            }
        }
    }

    pub(super) fn fail(&self, expected: &str) -> Error {
        unexpected(self.s, self.pos, expected)
    }

    /// Records `e` unless an error is recorded already; returns the NaN that marks it.
    #[cold]
    #[inline(never)]
    pub(super) fn failed(&mut self, e: Error) -> f64 {
        if self.error.is_none() {
            self.error = Some(e);
        }
        f64::NAN
    }

    #[inline(never)]
    pub(super) fn expect(&mut self, expected: &str) -> f64 {
        let e = self.fail(expected);
        self.failed(e)
    }

    /// The value of an expression method, or the error it recorded.
    pub(super) fn check(&mut self, v: f64) -> Result<f64> {
        match self.error.take() {
            Some(e) => Err(e),
            None if v.is_nan() => Err(self.fail("a number")),
            None => Ok(v),
        }
    }

    pub(super) fn end(&self, expected: &str) -> Result<()> {
        if self.pos < self.end { Err(self.fail(expected)) } else { Ok(()) }
    }

    pub(super) fn looks(&self, name: &str) -> bool {
        starts_with_name(slice(self.s, (self.pos, self.end)), name)
    }

    /// The index in [`NAMES`] of the function or constant here.
    #[inline(never)]
    fn name_here(&self) -> Option<usize> {
        NAMES.iter().position(|n| self.looks(n))
    }

    /// The quaternion unit here (0, 1, 2 for i, j, k) in Hamilton form.
    pub(super) fn unit(&self) -> Option<usize> {
        match self.peek() {
            Some('i') if self.units => Some(0),
            Some('j') if self.units => Some(1),
            Some('k') if self.units => Some(2),
            _ => None,
        }
    }

    /// Enters a parenthesis or root at `at`; false (error recorded) beyond [`MAX_DEPTH`].
    #[inline(never)]
    pub(super) fn nest(&mut self, at: usize) -> bool {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            self.failed(error_at(at, "too deeply nested", ": at most 64 levels of parentheses and roots", Reason::TooDeep));
            return false;
        }
        true
    }

    /// `v`, or NaN with an error at `at` if it overflowed to ±∞.
    #[inline(never)]
    pub(super) fn finite(&mut self, at: usize, v: f64) -> f64 {
        if v.is_infinite() {
            return self.failed(error_at(at, "a result too large", ": the largest is about 1.8e308", Reason::TooLarge));
        }
        v
    }

    pub(super) fn starts_primary(&self) -> bool {
        matches!(self.peek(), Some('0'..='9' | '.')) || self.starts_factor()
    }

    /// Whether an implicit factor starts here: `π`, `√`, `(`, a function or a constant's name.
    pub(super) fn starts_factor(&self) -> bool {
        matches!(self.peek(), Some('(' | 'π' | '√')) || self.name_here().is_some()
    }

    /// The unit of an angle here, consumed: `Some(true)` for `°` or `deg`, `Some(false)` for
    /// `rad` (whole words, any case, after optional whitespace); `None` if there is none.
    #[inline(never)]
    pub(super) fn angle_unit(&mut self) -> Option<bool> {
        let before = self.pos;
        self.skip_ws();
        let word = slice(self.s, (self.pos, self.end)).iter().take_while(|c| c.is_ascii_alphabetic()).count();
        let degrees = match self.peek() {
            Some('°') => Some(true),
            _ if word == 3 && self.looks("deg") => Some(true),
            _ if word == 3 && self.looks("rad") => Some(false),
            _ => None,
        };
        match degrees {
            Some(_) => self.pos += if word == 3 { 3 } else { 1 },
            None => self.pos = before,
        }
        degrees
    }

    /// `x` in radians, after its unit if one is written.
    #[inline(never)]
    fn in_radians(&mut self, x: f64) -> f64 {
        if self.angle_unit() == Some(true) { x * PI / 180.0 } else { x }
    }

    /// function := name "(" sum [unit] ")" | name signed [unit], the function `k` of
    /// [`NAMES`]. sin, cos and tan take an angle: radians unless a unit is written. The
    /// inverse functions give radians, and stand only where an angle is read (or inside an
    /// argument of sin, cos or tan). Without parentheses the argument is one number or
    /// product without a function (`sin 30°`, `cos 2π`); an operator after it other than
    /// + and − is an error, since `cos π/4` may mean cos(π/4) or (cos π)/4.
    #[inline(never)]
    fn function(&mut self, k: usize) -> f64 {
        let at = self.pos;
        let inverse = k < SIN;
        if inverse && !self.angles && self.trig == 0 {
            let e = error_at(at, "an inverse function", ": it gives an angle, and no angle is asked here", Reason::MisplacedAngle);
            return self.failed(e);
        }
        self.pos += NAMES.get(k).map_or(0, |n| n.len());
        if !self.nest(at) {
            return f64::NAN;
        }
        self.trig += usize::from(!inverse);
        self.skip_ws();
        let parenthesized = self.peek() == Some('(');
        let mut x = if parenthesized { self.group(!inverse) } else { self.signed_with(false) };
        if x.is_nan() {
            return x;
        }
        if !parenthesized {
            if !inverse {
                x = self.in_radians(x);
            }
            let before = self.pos;
            self.skip_ws();
            if matches!(self.peek(), Some('*' | '×' | '·' | '⋅' | '/' | '÷' | '∕')) {
                let name = NAMES.get(k).copied().unwrap_or("sin");
                let e = self.fail(&format!("the end of the argument: write it in parentheses, {name}(…)"));
                return self.failed(e.because(Reason::NeedsParentheses));
            }
            self.pos = before;
        }
        self.trig -= usize::from(!inverse);
        self.depth -= 1;
        if inverse && self.trig == 0 {
            self.inverse_at.get_or_insert(at);
        }
        let v = evaluate(k, x);
        if v.is_nan() {
            let why = if inverse { ": asin and acos take a number from -1 to 1" } else { ": tan is not defined at 90° (cos is 0)" };
            return self.failed(error_at(at, "a value outside the function's domain", why, Reason::OutOfDomain));
        }
        v
    }

    /// The operator between two operands of [`Reader::sum`] or [`Reader::product`]: where it
    /// stands and whether it is the level's `second` kind (else its `first`), with the space
    /// around it read; None, reading nothing, when what follows is no operator of the level.
    fn operator(&mut self, first: fn(char) -> bool, second: fn(char) -> bool) -> Option<(usize, bool)> {
        let before = self.pos;
        self.skip_ws();
        let at = self.pos;
        let Some(is_second) = self.peek().filter(|&c| first(c) || second(c)).map(second) else {
            self.pos = before;
            return None;
        };
        self.pos += 1;
        self.skip_ws();
        Some((at, is_second))
    }

    /// sum := product (("+" | "-") product)*
    pub(super) fn sum(&mut self) -> f64 {
        let mut v = self.product();
        loop {
            if v.is_nan() {
                return v;
            }
            let Some((at, negative)) = self.operator(|c| c == '+', |c| matches!(c, '-' | '−')) else {
                return v;
            };
            let r = self.product();
            v = self.finite(at, if negative { v - r } else { v + r });
        }
    }

    /// product := signed (("*" | "/" | "×" | "·" | "÷") signed)*
    pub(super) fn product(&mut self) -> f64 {
        let mut v = self.signed();
        loop {
            if v.is_nan() {
                return v;
            }
            let Some((at, divide)) = self.operator(|c| matches!(c, '*' | '×' | '·' | '⋅'), |c| matches!(c, '/' | '÷' | '∕')) else {
                return v;
            };
            if !divide && self.unit().is_some() {
                // `0.5*i`: the `*` belongs to the Hamilton term.
                self.pos = at;
                return v;
            }
            let operand = self.pos;
            let r = self.signed();
            if divide && r == 0.0 {
                return self.failed(error_at(operand, "division by zero", ": the divisor is 0", Reason::DivisionByZero));
            }
            v = self.finite(at, if divide { v / r } else { v * r });
        }
    }

    /// signed := ("+" | "-")* juxtaposition
    pub(super) fn signed(&mut self) -> f64 {
        self.signed_with(true)
    }

    /// [`Reader::signed`], with functions among the implicit factors or not.
    #[inline(never)]
    fn signed_with(&mut self, functions: bool) -> f64 {
        let mut negative = false;
        while let Some(c @ ('+' | '-' | '−')) = self.peek() {
            negative ^= c != '+';
            self.pos += 1;
            self.skip_ws();
        }
        let v = self.juxtaposition(functions);
        if negative { -v } else { v }
    }

    /// juxtaposition := primary factor*, where a factor is a primary that is not a number
    /// (nor a function, without `functions`).
    pub(super) fn juxtaposition(&mut self, functions: bool) -> f64 {
        let mut v = self.primary();
        loop {
            if v.is_nan() {
                return v;
            }
            let before = self.pos;
            self.skip_ws();
            let function = self.name_here().is_some_and(|k| k < SQRT);
            if !self.starts_factor() || (function && !functions) {
                self.pos = before;
                return v;
            }
            let at = self.pos;
            let r = self.primary();
            v = self.finite(at, v * r);
        }
    }

    /// primary := decimal | π | pi | √ primary | sqrt "(" sum ")" | "(" sum ")" | function
    pub(super) fn primary(&mut self) -> f64 {
        let at = self.pos;
        let name = self.name_here();
        let root = match self.peek() {
            Some('0'..='9' | '.') => return self.decimal(),
            Some('π') => {
                self.pos += 1;
                return PI;
            }
            Some('(') => return self.group(false),
            _ if name.is_some_and(|k| k < SQRT) => return self.function(name.unwrap_or(SIN)),
            Some('√') => {
                self.pos += 1;
                if !self.nest(at) {
                    return f64::NAN;
                }
                self.skip_ws();
                let x = self.primary();
                self.depth -= 1;
                x
            }
            _ if name == Some(SQRT + 1) => {
                self.pos += 2;
                return PI;
            }
            _ if name == Some(SQRT) => {
                self.pos += 4;
                self.skip_ws();
                if self.peek() != Some('(') {
                    let e = self.fail("\"(\" after sqrt").because(Reason::NeedsParentheses);
                    return self.failed(e);
                }
                self.group(false)
            }
            _ => return self.expect("a number"),
        };
        if root < 0.0 {
            return self.failed(error_at(at, "the square root of a negative number", ": √ needs a number ≥ 0", Reason::NegativeRoot));
        }
        root.sqrt()
    }

    /// "(" sum ")", or "(" sum [unit] ")" with `unit` (the argument of sin, cos, tan).
    pub(super) fn group(&mut self, unit: bool) -> f64 {
        let open = self.pos;
        self.pos += 1;
        if !self.nest(open) {
            return f64::NAN;
        }
        self.skip_ws();
        let mut v = self.sum();
        if v.is_nan() {
            return v;
        }
        if unit {
            v = self.in_radians(v);
        }
        self.skip_ws();
        if self.peek() != Some(')') {
            let e = unclosed(self.s, self.pos, open, "an operator or ");
            return self.failed(e);
        }
        self.pos += 1;
        self.depth -= 1;
        v
    }

    /// A decimal: digits with an optional point and exponent, read exactly (correctly rounded).
    pub(super) fn decimal(&mut self) -> f64 {
        let at = self.pos;
        let mut digits = [0u8; MAX_DIGITS + 1];
        let mut n = 0;
        let mut exp10: i64 = 0;
        let (mut any, mut fraction, mut sticky) = (false, false, false);
        loop {
            match self.peek() {
                Some(c @ '0'..='9') => {
                    any = true;
                    let d = c as u8 - b'0';
                    if n < MAX_DIGITS {
                        if let Some(slot) = digits.get_mut(n).filter(|_| n > 0 || d != 0) {
                            *slot = d;
                            n += 1;
                        }
                        exp10 -= i64::from(fraction);
                    } else {
                        sticky |= d != 0;
                        exp10 += i64::from(!fraction);
                    }
                }
                Some('.') if !fraction => fraction = true,
                // A decimal comma, where commas separate nothing: `0,5`.
                Some(',') if !fraction && self.commas && any && self.at(self.pos + 1).is_some_and(|c| c.is_ascii_digit()) => {
                    fraction = true;
                }
                _ => break,
            }
            self.pos += 1;
        }
        if !any {
            self.pos = at;
            return self.expect("a number");
        }
        if matches!(self.peek(), Some('e' | 'E')) {
            let mut p = self.pos + 1;
            let negative = matches!(self.at(p), Some('-' | '−'));
            if negative || self.at(p) == Some('+') {
                p += 1;
            }
            if self.at(p).is_some_and(|c| c.is_ascii_digit()) {
                let mut e: i64 = 0;
                while let Some(c @ '0'..='9') = self.at(p) {
                    e = (e * 10 + i64::from(c as u8 - b'0')).min(1 << 40);
                    p += 1;
                }
                exp10 += if negative { -e } else { e };
                self.pos = p;
            }
        }
        if sticky {
            // Digits beyond MAX_DIGITS only matter as "a little more": one more non-zero digit.
            if let Some(slot) = digits.get_mut(n) {
                *slot = 1;
                n += 1;
            }
            exp10 -= 1;
        }
        let v = decimal_to_f64(digits.get(..n).unwrap_or(&[]), exp10);
        if v.is_infinite() {
            return self.failed(error_at(at, "a number too large", ": the largest is about 1.8e308", Reason::TooLarge));
        }
        v
    }
}
