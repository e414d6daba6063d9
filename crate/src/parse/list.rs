//! Lists of numbers, and the rows of a matrix.

use super::*;

#[inline(never)]
pub(super) fn read_into(s: &[char], span: Span, count: Count, what: &str, out: &mut Vec<f64>) -> Result<()> {
    let inner = strip(s, trim(s, span))?;
    let commas = split(s, inner, Sep::Comma, true);
    let spaced = commas.len() < 2;
    let items = if spaced { words(s, inner, false) } else { commas };
    let hint = spaced && items.iter().any(|&item| looks_split(slice(s, item)));
    let (limit, at_most) = match count {
        Count::Exactly(n) => (n, false),
        Count::AtMost(n) => (n, true),
    };
    let found = items.len();
    let expected = if spaced { "an operator or a space" } else { "an operator or \",\"" };
    if found > limit || (found < limit && !at_most) {
        // A word that is no number says more than the count (`1 2 3 x`: the x, not "got 4").
        if !hint {
            for &item in items.iter().filter(|&&(a, b)| trim(s, (a, b)).0 < trim(s, (a, b)).1) {
                expression(s, item, !spaced, expected)?;
            }
        }
        return Err(wrong_count(&items, count, "number", what, inner.1, hint));
    }
    if found == 0 && at_most {
        return Err(unexpected(s, inner.1, "a number"));
    }
    for &item in &items {
        match expression(s, item, !spaced, expected) {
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
