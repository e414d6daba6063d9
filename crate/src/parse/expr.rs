//! Expressions: a recursive-descent reader of sums, products, quotients, roots, functions
//! and decimals, whose values are quaternions (real ones unless i, j, k may be written).

use super::*;

/// Reads one real expression that must fill the span (whitespace around it aside); with
/// `commas`, a comma between digits is a decimal comma.
#[inline(never)]
pub(super) fn expression(s: &[char], span: Span, spaces: bool, commas: bool, expected: &str) -> Result<f64> {
    let mut r = Reader::new(s, span, spaces);
    r.commas = commas;
    filled(r, expected).map(Value::w)
}

/// Reads a quaternion expression that fills the span: `1 + 2(i + j)`, `(1 + i)/2`,
/// `cos(30°) + sin(30°)(-i - k)/√2`; with `commas`, a comma between digits is a decimal
/// comma (`0,7071 - 0,7071j`). Returns (w, x, y, z).
#[inline(never)]
pub(super) fn quaternion_expression(s: &[char], span: Span, commas: bool) -> Result<[f64; 4]> {
    let mut r = Reader::new(s, span, true);
    (r.units, r.commas) = (true, commas);
    // + 0.0 turns −0 into 0: `-k` has no −0 parts, as a student would not see them.
    filled(r, "").map(|v| v.q.map(|c| c + 0.0))
}

/// The expression of `r`, which must fill its span; `expected` is what may follow it (the
/// reader's own words when empty).
pub(super) fn filled(mut r: Reader, expected: &str) -> Result<Value> {
    r.skip_ws();
    let v = r.sum();
    let v = r.check(v)?;
    r.skip_ws();
    if expected.is_empty() && r.pos < r.end {
        // After i, j or k only an operator can follow (`2ij` is refused); after a number
        // or a parenthesis a unit could also.
        let after_unit = r.at(r.pos.wrapping_sub(1)).is_some_and(|c| matches!(c, 'i' | 'j' | 'k'));
        return Err(r.fail(if after_unit { "an operator or the end" } else { "i, j, k, an operator or the end" }));
    }
    r.end(expected)?;
    Ok(v)
}

/// A recursive-descent reader of one span of the text.
///
/// Its expression methods return the value, or NaN after recording the first error in
/// `error` (values are always finite, so NaN marks a failure, and it propagates through the
/// arithmetic by itself). A plain return keeps the wasm much smaller than `Result`.
pub(super) struct Reader<'a> {
    pub(super) s: &'a [char],
    pub(super) pos: usize,
    pub(super) end: usize,
    /// Whitespace may stand between tokens (else it ends the expression).
    pub(super) spaces: bool,
    /// i, j, k may be written: a quaternion is read.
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
    pub(super) fn check(&mut self, v: Value) -> Result<Value> {
        match self.error.take() {
            Some(e) => Err(e),
            None if v.failed() => Err(self.fail("a number")),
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
    pub(super) fn name_here(&self) -> Option<usize> {
        NAMES.iter().position(|n| self.looks(n))
    }

    /// The quaternion unit here (0, 1, 2 for i, j, k), where one may be written.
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

    /// Whether an implicit factor starts here: `π`, `√`, `(`, a function or a constant's name.
    pub(super) fn starts_factor(&self) -> bool {
        matches!(self.peek(), Some('(' | 'π' | '√')) || self.name_here().is_some()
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
    pub(super) fn sum(&mut self) -> Value {
        let mut v = self.product();
        loop {
            if v.failed() {
                return v;
            }
            let Some((at, negative)) = self.operator(|c| c == '+', |c| matches!(c, '-' | '−')) else {
                return v;
            };
            let r = self.product();
            if r.failed() {
                return r;
            }
            v = self.add(at, v, if negative { r.neg() } else { r });
        }
    }

    /// product := signed (("*" | "/" | "×" | "·" | "÷") signed)*; a divisor is real, or a
    /// real implicit product followed by non-real factors, which multiply the quotient
    /// (`1/2(1 + i)` and `√2/2k` are (1 + i)/2 and (√2/2)k).
    pub(super) fn product(&mut self) -> Value {
        let mut v = self.signed(true, false);
        loop {
            if v.failed() {
                return v;
            }
            let Some((op, divide)) = self.operator(|c| matches!(c, '*' | '×' | '·' | '⋅'), |c| matches!(c, '/' | '÷' | '∕')) else {
                return v;
            };
            let operand = self.pos;
            let r = self.signed(true, divide);
            v = if divide { self.div(op, operand, v, r) } else { self.mul(op, operand, v, r) };
            let before = self.pos;
            self.skip_ws();
            if divide && !v.failed() && (self.unit().is_some() || self.starts_factor()) {
                // The factors with i, j or k that the divisor stopped before.
                let at = self.pos;
                let r = self.juxtaposition(true, false);
                v = self.mul(at, at, v, r);
            } else {
                self.pos = before;
            }
        }
    }

    /// signed := ("+" | "-")* juxtaposition; `functions`, `divisor`: as
    /// [`Reader::juxtaposition`].
    #[inline(never)]
    pub(super) fn signed(&mut self, functions: bool, divisor: bool) -> Value {
        let mut negative = false;
        while let Some(c @ ('+' | '-' | '−')) = self.peek() {
            negative ^= c != '+';
            self.pos += 1;
            self.skip_ws();
        }
        let v = self.juxtaposition(functions, divisor);
        if negative { v.neg() } else { v }
    }

    /// juxtaposition := primary factor*, where a factor is a primary that is not a number
    /// (`2π`, `2(1 + i)`, `sin(30°)(-i - k)`), except right after a parenthesis
    /// (`(i + j)2`); without `functions` (the argument of sin, cos, tan without parentheses)
    /// no function nor i, j, k is a factor. A `divisor` stops before its first factor with
    /// i, j or k (a unit, or a parenthesis with one written in it).
    #[inline(never)]
    pub(super) fn juxtaposition(&mut self, functions: bool, divisor: bool) -> Value {
        let mut last_unit = self.unit().is_some();
        let mut v = self.primary();
        loop {
            if v.failed() {
                return v;
            }
            let before = self.pos;
            let after_group = self.at(before.wrapping_sub(1)) == Some(')') && matches!(self.peek(), Some('0'..='9' | '.'));
            if !after_group {
                self.skip_ws();
            }
            let unit = self.unit().is_some();
            let function = self.name_here().is_some_and(|k| k < SQRT);
            let quaternion = divisor && (unit || (self.units && self.peek() == Some('(') && matching(self.s, self.pos, self.end).is_some_and(|c| has_units(self.s, (self.pos, c)))));
            if quaternion || !(after_group || (functions && unit) || (self.starts_factor() && (functions || !function))) {
                self.pos = before;
                return v;
            }
            if unit && last_unit && self.pos == before {
                // `0.5jj`: a typo, not a product i·j that the student meant.
                self.expect("an operator or the end");
                return v;
            }
            last_unit = unit;
            let at = self.pos;
            let r = self.primary();
            v = self.mul(at, at, v, r);
        }
    }

    /// primary := decimal | π | pi | i | j | k | √ primary | sqrt "(" sum ")" | "(" sum ")"
    /// | function, with i, j, k only where a quaternion is read.
    pub(super) fn primary(&mut self) -> Value {
        if self.peek() == Some('(') {
            return self.group(false);
        }
        if let Some(u) = self.unit() {
            self.pos += 1;
            return Value::unit(u);
        }
        Value::real(self.real_primary())
    }

    /// The real primaries: all but a parenthesis and a unit (one f64 result: a smaller wasm).
    fn real_primary(&mut self) -> f64 {
        let at = self.pos;
        let name = self.name_here();
        let root = match self.peek() {
            Some('0'..='9' | '.') => return self.decimal(),
            Some('π') => {
                self.pos += 1;
                return PI;
            }
            _ if name.is_some_and(|k| k < SQRT) => return self.function(name.unwrap_or(SIN)),
            Some('√') => {
                self.pos += 1;
                if !self.nest(at) {
                    return f64::NAN;
                }
                self.skip_ws();
                let operand = self.pos;
                let x = self.primary();
                self.depth -= 1;
                self.real_only(operand, x)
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
                let open = self.pos;
                let x = self.group(false);
                self.real_only(open + 1, x)
            }
            _ => return self.expect(if self.units { "a number or i, j, k" } else { "a number" }),
        };
        if root.is_nan() {
            return root;
        }
        if root < 0.0 {
            return self.failed(error_at(at, "the square root of a negative number", ": √ needs a number ≥ 0", Reason::NegativeRoot));
        }
        root.sqrt()
    }

    /// "(" sum ")", or "(" sum [unit] ")" with `unit` (the argument of sin, cos, tan).
    #[inline(never)]
    pub(super) fn group(&mut self, unit: bool) -> Value {
        let open = self.pos;
        self.pos += 1;
        if !self.nest(open) {
            return Value::real(f64::NAN);
        }
        self.skip_ws();
        let mut v = self.sum();
        if v.failed() {
            return v;
        }
        if unit && self.angle_unit() == Some(true) {
            // Only a real argument is taken (real_only), so the real part is the angle.
            v.q[0] = v.q[0] * PI / 180.0;
        }
        self.skip_ws();
        if self.peek() != Some(')') {
            let e = unclosed(self.s, self.pos, open, "an operator or ");
            return Value::real(self.failed(e));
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
