//! Number expressions: a recursive-descent reader of sums, products, roots and decimals.

use super::*;

/// Reads one expression that must fill the span (whitespace around it aside).
#[inline(never)]
pub(super) fn expression(s: &[char], span: Span, spaces: bool, expected: &str) -> Result<f64> {
    let mut r = Reader::new(s, span, spaces);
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
    pub(super) error: Option<Error>,
}

impl<'a> Reader<'a> {
    pub(super) fn new(s: &'a [char], (start, end): Span, spaces: bool) -> Self {
        Reader { s, pos: start, end: end.min(s.len()), spaces, units: false, depth: 0, error: None }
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

    /// Consumes `name` (ASCII, any case) if the text continues with it.
    pub(super) fn name(&mut self, name: &str) -> bool {
        let found = self.looks(name);
        if found {
            self.pos += name.len();
        }
        found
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
            self.failed(error_at(at, "too deeply nested", ": at most 64 levels of parentheses and roots"));
            return false;
        }
        true
    }

    /// `v`, or NaN with an error at `at` if it overflowed to ±∞.
    #[inline(never)]
    pub(super) fn finite(&mut self, at: usize, v: f64) -> f64 {
        if v.is_infinite() {
            return self.failed(error_at(at, "a result too large", ": the largest is about 1.8e308"));
        }
        v
    }

    pub(super) fn starts_primary(&self) -> bool {
        matches!(self.peek(), Some('0'..='9' | '.')) || self.starts_factor()
    }

    /// Whether an implicit factor starts here: `π`, `pi`, `√`, `sqrt` or `(`.
    pub(super) fn starts_factor(&self) -> bool {
        matches!(self.peek(), Some('(' | 'π' | '√')) || self.looks("pi") || self.looks("sqrt")
    }

    /// sum := product (("+" | "-") product)*
    pub(super) fn sum(&mut self) -> f64 {
        let mut v = self.product();
        loop {
            if v.is_nan() {
                return v;
            }
            let before = self.pos;
            self.skip_ws();
            let at = self.pos;
            let negative = match self.peek() {
                Some('+') => false,
                Some('-' | '−') => true,
                _ => {
                    self.pos = before;
                    return v;
                }
            };
            self.pos += 1;
            self.skip_ws();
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
            let before = self.pos;
            self.skip_ws();
            let at = self.pos;
            let divide = match self.peek() {
                Some('*' | '×' | '·' | '⋅') => false,
                Some('/' | '÷' | '∕') => true,
                _ => {
                    self.pos = before;
                    return v;
                }
            };
            self.pos += 1;
            self.skip_ws();
            if !divide && self.unit().is_some() {
                // `0.5*i`: the `*` belongs to the Hamilton term.
                self.pos = at;
                return v;
            }
            let operand = self.pos;
            let r = self.signed();
            if divide && r == 0.0 {
                return self.failed(error_at(operand, "division by zero", ": the divisor is 0"));
            }
            v = self.finite(at, if divide { v / r } else { v * r });
        }
    }

    /// signed := ("+" | "-")* juxtaposition
    pub(super) fn signed(&mut self) -> f64 {
        let mut negative = false;
        while let Some(c @ ('+' | '-' | '−')) = self.peek() {
            negative ^= c != '+';
            self.pos += 1;
            self.skip_ws();
        }
        let v = self.juxtaposition();
        if negative { -v } else { v }
    }

    /// juxtaposition := primary factor*, where a factor is a primary that is not a number.
    pub(super) fn juxtaposition(&mut self) -> f64 {
        let mut v = self.primary();
        loop {
            if v.is_nan() {
                return v;
            }
            let before = self.pos;
            self.skip_ws();
            if !self.starts_factor() {
                self.pos = before;
                return v;
            }
            let at = self.pos;
            let r = self.primary();
            v = self.finite(at, v * r);
        }
    }

    /// primary := decimal | π | pi | √ primary | sqrt "(" sum ")" | "(" sum ")"
    pub(super) fn primary(&mut self) -> f64 {
        let at = self.pos;
        let root = match self.peek() {
            Some('0'..='9' | '.') => return self.decimal(),
            Some('π') => {
                self.pos += 1;
                return PI;
            }
            Some('(') => return self.group(),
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
            _ if self.name("pi") => return PI,
            _ if self.name("sqrt") => {
                self.skip_ws();
                if self.peek() != Some('(') {
                    return self.expect("\"(\" after sqrt");
                }
                self.group()
            }
            _ => return self.expect("a number"),
        };
        if root < 0.0 {
            return self.failed(error_at(at, "the square root of a negative number", ": √ needs a number ≥ 0"));
        }
        root.sqrt()
    }

    /// "(" sum ")"
    pub(super) fn group(&mut self) -> f64 {
        let open = self.pos;
        self.pos += 1;
        if !self.nest(open) {
            return f64::NAN;
        }
        self.skip_ws();
        let v = self.sum();
        if v.is_nan() {
            return v;
        }
        self.skip_ws();
        if self.peek() != Some(')') {
            let expected = close_message(self.s, open, "an operator or ");
            return self.expect(&expected);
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
            return self.failed(error_at(at, "a number too large", ": the largest is about 1.8e308"));
        }
        v
    }
}
