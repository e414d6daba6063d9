//! Lists of numbers, and the rows of a matrix.

use super::*;

/// Reads a list as [`list`] and appends its numbers to `out`; a bracketed list may have a
/// number before it or a divisor after it: `(1, -1, 1)/√3`.
#[inline(never)]
pub(super) fn read_into(s: &[char], span: Span, count: Count, what: &str, out: &mut Vec<f64>) -> Result<()> {
    // An empty box is empty, not "got 0 numbers".
    if s.iter().copied().all(space) {
        return Err(unexpected(s, s.len(), "a number"));
    }
    let inner = strip(s, trim(s, span))?;
    let items = separated(s, inner).unwrap_or_else(|| split(s, inner, Sep::Comma, true));
    // Only with something around the group: `[[0, 0, 1]]` is no vector.
    if items.len() < 2 && !is_group(s, inner) {
        if let Some(r) = around_group(s, inner, |s, g| separated(s, g).is_some() || split(s, g, Sep::Comma, true).len() > 1) {
            let scaling = r?;
            let (start, group) = (out.len(), scaling.inner);
            read_list(s, group, count, what, out)?;
            return scale(out.get_mut(start..).unwrap_or(&mut []), &scaling);
        }
    }
    // i, j or k where three numbers are asked: a quaternion written for a vector.
    let vector = matches!(count, Count::Exactly(3)) && has_units(s, inner);
    read_list(s, inner, count, what, out).map_err(|e| if vector { e.because(Reason::QuaternionForVector) } else { e })
}

/// The parts of a list between top-level `;`, if it has any: a decimal-comma locale's list
/// (`0,5; -0,5; 0`).
#[inline(never)]
pub(super) fn separated(s: &[char], span: Span) -> Option<Vec<Span>> {
    let parts = split(s, span, Sep::Semicolon, true);
    (parts.len() > 1).then_some(parts)
}

/// The items of a list inside its brackets: between `;`, else between commas, else between
/// spaces; a list whose commas all stand between digits and that cannot be read with them
/// as separators is read with them as decimal commas, separated by spaces (`0,5 0 0`).
#[inline(never)]
fn read_list(s: &[char], inner: Span, count: Count, what: &str, out: &mut Vec<f64>) -> Result<()> {
    if let Some(items) = separated(s, inner) {
        return read_items(s, inner, items, true, count, what, out);
    }
    let start = out.len();
    let commas = split(s, inner, Sep::Comma, true);
    let tight_only = commas.len() > 1 && (inner.0..inner.1).all(|k| s.get(k) != Some(&',') || tight(s, k));
    match read_items(s, inner, commas, false, count, what, out) {
        Err(e) if tight_only && words(s, inner, true).len() > 1 => {
            out.truncate(start);
            read_items(s, inner, vec![inner], true, count, what, out).map_err(|_| e)
        }
        r => r,
    }
}

/// The items of a list (inside its brackets), split at `separators` when there are several
/// (`;` if `decimal`, where a comma between digits is a decimal comma, else commas).
#[inline(never)]
fn read_items(s: &[char], inner: Span, separators: Vec<Span>, decimal: bool, count: Count, what: &str, out: &mut Vec<f64>) -> Result<()> {
    let commas = separators;
    if !decimal {
        decimal_commas(s, inner, &commas)?;
    }
    let spaced = commas.len() < 2;
    // `(0, 1,, 0)` and `(1, 2, 3,)` lack a number, which says more than a count of four.
    if let Some(&(at, _)) = commas.iter().filter(|_| !spaced).find(|(a, b)| a >= b) {
        let why = if decimal { ": nothing stands between these semicolons (or before the first, or after the last)" } else { ": nothing stands between these commas (or before the first, or after the last)" };
        return Err(error_at(at, "expected a number", why, Reason::MissingNumber));
    }
    let items = if spaced { words(s, inner, false) } else { commas };
    // `0.7071 +`: unfinished, not two numbers of three.
    if spaced && items.last().is_some_and(|&item| slice(s, item).last().is_some_and(|c| matches!(c, '+' | '-' | '−' | '*' | '×' | '·' | '/' | '÷' | '√' | '('))) {
        return Err(if slice(s, (inner.1, s.len())).iter().copied().all(space) {
            unexpected(s, inner.1, "a number")
        } else {
            error_at(inner.1, "expected a number", " after the operator", Reason::UnexpectedEnd)
        });
    }
    let hint = spaced && items.iter().any(|&item| looks_split(slice(s, item)));
    let (limit, at_most) = match count {
        Count::Exactly(n) => (n, false),
        Count::AtMost(n) => (n, true),
    };
    let found = items.len();
    let expected = match (spaced, decimal) {
        (true, _) => "an operator or a space",
        (false, true) => "an operator or \";\"",
        (false, false) => "an operator or \",\"",
    };
    if found > limit || (found < limit && !at_most) {
        // A word that is no number says more than the count (`1 2 3 x`: the x, not "got 4").
        if !hint {
            for &item in items.iter().filter(|&&(a, b)| trim(s, (a, b)).0 < trim(s, (a, b)).1) {
                expression(s, item, !spaced, decimal, expected)?;
            }
        }
        return Err(wrong_count(&items, count, "number", what, inner.1, hint));
    }
    if found == 0 && at_most {
        return Err(unexpected(s, inner.1, "a number"));
    }
    for &item in &items {
        match expression(s, item, !spaced, decimal, expected) {
            Ok(v) => out.push(v),
            Err(e) => return Err(if hint { with_hint(e) } else { e }),
        }
    }
    Ok(())
}

/// Whether a whitespace-separated element looks like part of an expression with spaces.
#[inline(never)]
pub(super) fn looks_split(item: &[char]) -> bool {
    let binary = |c: &char| matches!(c, '*' | '×' | '·' | '⋅' | '/' | '÷' | '∕');
    item.first().is_some_and(|c| binary(c) || *c == ')')
        || item.last().is_some_and(|c| binary(c) || matches!(c, '+' | '-' | '−' | '√' | '('))
}

/// The rows of a matrix: bracketed groups, or parts between `;` and line breaks.
#[inline(never)]
pub(super) fn rows(s: &[char], inner: Span) -> Option<Vec<Span>> {
    let commas = split(s, inner, Sep::Comma, true);
    let groups = if commas.len() > 1 { commas } else { words(s, inner, true) };
    if !groups.is_empty() && groups.iter().all(|&g| is_group(s, g)) {
        return Some(groups);
    }
    let lines = parts(s, inner, Sep::Row, true);
    (lines.len() > 1).then_some(lines)
}

/// A bracketed group with a number before it and/or a divisor (or factor) after it:
/// `(1 + i)/2`, `½(1 + i)`, `(√2/2)(1 + k)`, `(1, -1, 1)/√3`. The group is the first
/// top-level one for which `holds` is true (groups before it are the factor's). Returns
/// the factor and the divisor (divided by last, so that `(1, 1)/√2` is exactly √½), the span
/// inside the group and where the divisor starts; `None` without such a group.
#[inline(never)]
pub(super) fn around_group(s: &[char], span: Span, holds: fn(&[char], Span) -> bool) -> Option<Result<Scaling>> {
    let (a, b) = trim(s, span);
    let mut i = a;
    let (open, close) = loop {
        let open = (i..b).find(|&k| matches!(s.get(k), Some('(' | '[')))?;
        let close = matching(s, open, b)?;
        if holds(s, (open + 1, close)) {
            break (open, close);
        }
        i = close + 1;
    };
    Some((|| {
        let (mut factor, mut divisor) = (1.0, 1.0);
        let (pa, mut pb) = trim(s, (a, open));
        if let Some('*' | '×' | '·' | '⋅') = s.get(pb.wrapping_sub(1)).filter(|_| pb > pa) {
            pb -= 1;
        }
        match slice(s, (pa, pb)) {
            [] | ['+'] => {}
            ['-' | '−'] => factor = -1.0,
            _ => factor = expression(s, (pa, pb), true, false, "an operator or \"(\"")?,
        }
        let (sa, sb) = trim(s, (close + 1, b));
        let mut divisor_at = sb;
        if sa < sb {
            let divide = match s.get(sa) {
                Some('/' | '÷' | '∕') => true,
                Some('*' | '×' | '·' | '⋅') => false,
                _ => return Err(unexpected(s, sa, "\"/\", \"*\" or the end")),
            };
            divisor_at = trim(s, (sa + 1, sb)).0;
            let k = expression(s, (sa + 1, sb), true, false, "an operator or the end")?;
            if divide && k == 0.0 {
                return Err(error_at(divisor_at, "division by zero", ": the divisor is 0", Reason::DivisionByZero));
            }
            if divide { divisor = k } else { factor *= k }
        }
        Ok(Scaling { factor, divisor, inner: (open + 1, close), at: divisor_at })
    })())
}

/// A group with a factor before it and a divisor after it, and where the divisor is.
pub(super) struct Scaling {
    factor: f64,
    divisor: f64,
    pub(super) inner: Span,
    at: usize,
}

/// Multiplies `values` by the factor and divides them by the divisor; an error at the
/// divisor if one is no longer finite.
#[inline(never)]
pub(super) fn scale(values: &mut [f64], &Scaling { factor, divisor, at, .. }: &Scaling) -> Result<()> {
    for v in values.iter_mut() {
        *v = *v * factor / divisor;
        if !v.is_finite() {
            return Err(error_at(at, "a factor too large", ": the values would not be finite", Reason::TooLarge));
        }
    }
    Ok(())
}

/// Whether the comma at `k` stands between two digits, as a decimal comma does (`0,5`).
#[inline(never)]
pub(super) fn tight(s: &[char], k: usize) -> bool {
    let digit = |i: usize| s.get(i).is_some_and(char::is_ascii_digit);
    s.get(k) == Some(&',') && k > 0 && digit(k - 1) && digit(k + 1)
}

/// The first decimal comma in `span`, if any.
fn first_tight(s: &[char], (a, b): Span) -> Option<usize> {
    (a..b).find(|&k| tight(s, k))
}

/// An error where commas separate the numbers, some with a space after them and some
/// between digits (`(0,5, 1)`): the latter are decimal commas, so say to use a point.
#[inline(never)]
fn decimal_commas(s: &[char], (a, b): Span, commas: &[Span]) -> Result<()> {
    let loose = (a..b).any(|k| s.get(k) == Some(&',') && s.get(k + 1).copied().is_some_and(space));
    match first_tight(s, (a, b)) {
        Some(k) if loose && commas.len() > 1 => Err(decimal_comma(k)),
        _ => Ok(()),
    }
}

#[cold]
#[inline(never)]
fn decimal_comma(k: usize) -> Error {
    let why = ": commas separate the numbers here, so write decimals with a point (0.5), or separate the numbers with \";\"";
    error_at(k, "a comma between digits", why, Reason::DecimalComma)
}
