//! Quaternions in Hamilton form: `w + xi + yj + zk`, and scaled ones `(1 + i)/2`.

use super::*;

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

/// A Hamilton quaternion in parentheses with a number before it and/or a divisor after it,
/// as students write them: `(1 + i + j + k)/2`, `½(1 + i)`, `(√2/2)(1 + k)`, `0.5·(1 − j)`.
/// `None` when the span has no bracketed group with i, j or k in it.
pub(super) fn scaled(s: &[char], span: Span) -> Option<Result<[f64; 4]>> {
    around_group(s, span, has_units).map(|r| {
        let scaling = r?;
        let mut q = hamilton(s, scaling.inner, false)?;
        scale(&mut q, &scaling)?;
        Ok(q)
    })
}

/// `w + xi + yj + zk`: terms in any order, each unit at most once.
pub(super) fn hamilton(s: &[char], span: Span, commas: bool) -> Result<[f64; 4]> {
    let mut r = Reader::new(s, span, true);
    r.units = true;
    r.commas = commas;
    let mut seen = [false; 4];
    let mut parts = [0.0; 4];
    r.skip_ws();
    loop {
        let mut negative = false;
        while let Some(c @ ('+' | '-' | '−')) = r.peek() {
            negative ^= c != '+';
            r.pos += 1;
            r.skip_ws();
        }
        let term = r.pos;
        let (coefficient, unit) = match r.unit() {
            Some(u) => {
                r.pos += 1;
                (1.0, Some(u))
            }
            None if r.starts_primary() => {
                let c = r.product();
                let c = r.check(c)?;
                r.skip_ws();
                let before = r.pos;
                if matches!(r.peek(), Some('*' | '×' | '·' | '⋅')) {
                    r.pos += 1;
                    r.skip_ws();
                    if r.unit().is_none() {
                        r.pos = before;
                    }
                }
                let u = r.unit();
                if u.is_some() {
                    r.pos += 1;
                }
                (c, u)
            }
            None => return Err(r.fail("a number or i, j, k")),
        };
        let slot = unit.map_or(0, |u| u + 1);
        let at = if unit.is_some() { r.pos - 1 } else { term };
        let mut coefficient = coefficient;
        if unit.is_some() {
            // `k/2`, `2k/3`: a divisor after the unit, as students write halves.
            let before = r.pos;
            r.skip_ws();
            if let Some('/' | '÷' | '∕') = r.peek() {
                r.pos += 1;
                r.skip_ws();
                let operand = r.pos;
                let d = r.signed();
                let d = r.check(d)?;
                if d == 0.0 {
                    return Err(error_at(operand, "division by zero", ": the divisor is 0", Reason::DivisionByZero));
                }
                coefficient /= d;
            } else {
                r.pos = before;
            }
        }
        r.skip_ws();
        let more = match r.peek() {
            None => false,
            Some('+' | '-' | '−') => true,
            Some(_) if unit.is_some() => return Err(r.fail("\"+\", \"-\" or the end")),
            Some(_) => return Err(r.fail("i, j, k, an operator or the end")),
        };
        if seen[slot] {
            let what = ["a second real part", "a second \"i\"", "a second \"j\"", "a second \"k\""];
            return Err(error_at(at, what[slot], ": write each of the real part, i, j and k at most once", Reason::RepeatedTerm));
        }
        seen[slot] = true;
        parts[slot] = if negative { -coefficient } else { coefficient };
        if !more {
            break;
        }
    }
    Ok(parts)
}
