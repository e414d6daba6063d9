//! The functions of the notation: sin, cos, tan of angles with units, and their inverses.

use super::*;

/// The functions: the inverse ones first (`arcsin` before `asin`), then sin, cos, tan; the
/// index mod 3 says which of sin, cos, tan. Then the constants, for [`has_units`].
pub(super) const NAMES: [&str; 11] = ["arcsin", "arccos", "arctan", "asin", "acos", "atan", "sin", "cos", "tan", "sqrt", "pi"];

/// The first function of [`NAMES`] that is not an inverse one.
pub(super) const SIN: usize = 6;
/// Where the constants start in [`NAMES`].
pub(super) const SQRT: usize = 9;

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

impl Reader<'_> {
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
    pub(super) fn in_radians(&mut self, x: f64) -> f64 {
        if self.angle_unit() == Some(true) { x * PI / 180.0 } else { x }
    }

    /// function := name "(" sum [unit] ")" | name signed [unit], the function `k` of
    /// [`NAMES`]. sin, cos and tan take an angle: radians unless a unit is written. The
    /// inverse functions give radians, and stand only where an angle is read (or inside an
    /// argument of sin, cos or tan). Without parentheses the argument is one number or
    /// product without a function or i, j, k (`sin 30°`, `cos 2π`, so `sin 30° k` is
    /// sin(30°)·k); an operator after it other than + and − is an error, since `cos π/4`
    /// may mean cos(π/4) or (cos π)/4. The argument is real.
    #[inline(never)]
    pub(super) fn function(&mut self, k: usize) -> f64 {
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
        let argument = self.pos + usize::from(parenthesized);
        let x = if parenthesized { self.group(!inverse) } else { self.signed(false, false) };
        let mut x = self.real_only(argument, x);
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
}

/// Whether a span has a quaternion unit i, j or k outside the names of constants and
/// functions (`pi`, `sqrt`, `sin`, …).
#[inline(never)]
pub(super) fn has_units(s: &[char], span: Span) -> bool {
    let t = slice(s, span);
    let mut k = 0;
    while let Some(&c) = t.get(k) {
        let rest = t.get(k..).unwrap_or(&[]);
        if let Some(name) = NAMES.iter().find(|n| starts_with_name(rest, n)) {
            k += name.len();
        } else if matches!(c, 'i' | 'j' | 'k') {
            return true;
        } else {
            k += 1;
        }
    }
    false
}

/// Whether `t` starts with `name` (lowercase ASCII), in any case.
#[inline(never)]
pub(super) fn starts_with_name(t: &[char], name: &str) -> bool {
    name.bytes().enumerate().all(|(k, n)| t.get(k).is_some_and(|&c| c.to_ascii_lowercase() == char::from(n)))
}
