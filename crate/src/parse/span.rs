//! Spans of the text (start, end), in chars, end exclusive: trimming, brackets, splitting.

use super::*;

pub(super) type Span = (usize, usize);

/// Whitespace, as [`char::is_whitespace`].
#[inline(never)]
pub(super) fn space(c: char) -> bool {
    c.is_whitespace()
}

/// The text as chars, with the dashes that word processors and phones put for a typed `-`
/// (hyphen, figure dash, en dash, small and full-width hyphen-minus) read as minus signs.
#[inline(never)]
pub(super) fn chars(text: &str) -> Vec<char> {
    text.chars().map(|c| if matches!(c, '\u{2010}' | '\u{2012}' | '\u{2013}' | '\u{fe63}' | '\u{ff0d}') { '−' } else { c }).collect()
}

pub(super) fn slice(s: &[char], (a, b): Span) -> &[char] {
    s.get(a..b).unwrap_or(&[])
}

#[inline(never)] // small wasm: one copy, not one per call site
pub(super) fn trim(s: &[char], (mut a, mut b): Span) -> Span {
    while a < b && s.get(a).copied().is_some_and(space) {
        a += 1;
    }
    while b > a && s.get(b - 1).copied().is_some_and(space) {
        b -= 1;
    }
    (a, b)
}

/// The position of the bracket that closes the one at `open`, if it closes before `end`.
#[inline(never)]
pub(super) fn matching(s: &[char], open: usize, end: usize) -> Option<usize> {
    let mut depth = 0usize;
    for (k, c) in slice(s, (open, end)).iter().enumerate() {
        match c {
            '(' | '[' => depth += 1,
            ')' | ']' => {
                depth = depth.saturating_sub(1);
                if depth == 0 {
                    return Some(open + k);
                }
            }
            _ => {}
        }
    }
    None
}

pub(super) fn closer(open: char) -> char {
    if open == '[' { ']' } else { ')' }
}

/// The error at `pos` that expects `{before}")" to close the "(" at column N`.
#[cold]
#[inline(never)]
pub(super) fn unclosed(s: &[char], pos: usize, open: usize, before: &str) -> Error {
    let o = s.get(open).copied().unwrap_or('(');
    let expected = format!("{before}\"{}\" to close the \"{o}\" at column {}", closer(o), open + 1);
    unexpected(s, pos, &expected).because(Reason::Unclosed)
}

/// The span inside one pair of enclosing brackets, or the span itself if it has none.
#[inline(never)]
pub(super) fn strip(s: &[char], (a, b): Span) -> Result<Span> {
    match s.get(a) {
        Some(&o @ ('(' | '[')) if a < b => match matching(s, a, b) {
            None => Err(unclosed(s, b, a, "")),
            Some(m) if m + 1 == b => {
                if s.get(m) == Some(&closer(o)) {
                    Ok((a + 1, m))
                } else {
                    Err(unclosed(s, m, a, ""))
                }
            }
            Some(_) => Ok((a, b)),
        },
        _ => Ok((a, b)),
    }
}

/// Whether the (trimmed) span is one bracketed group: `[…]` or `(…)`.
#[inline(never)]
pub(super) fn is_group(s: &[char], (a, b): Span) -> bool {
    matches!(s.get(a), Some('(' | '[')) && a < b && matching(s, a, b) == Some(b - 1)
}

/// What separates the parts of a span.
#[derive(Clone, Copy, PartialEq)]
pub(super) enum Sep {
    Comma,
    Space,
    /// `;`, between the numbers of a list written with decimal commas.
    Semicolon,
    /// `;` or a line break, between the rows of a matrix.
    Row,
}

impl Sep {
    fn at(self, c: char) -> bool {
        match self {
            Sep::Comma => c == ',',
            Sep::Space => space(c),
            Sep::Semicolon => c == ';',
            Sep::Row => matches!(c, ';' | '\n' | '\r'),
        }
    }
}

/// The trimmed parts of a span between separators (empty ones too); with `nested`, only
/// separators outside brackets count.
pub(super) fn split(s: &[char], span: Span, sep: Sep, nested: bool) -> Vec<Span> {
    let mut parts = Vec::new();
    let mut depth = 0usize;
    let mut start = span.0;
    for (k, &c) in slice(s, span).iter().enumerate() {
        match c {
            '(' | '[' => depth += 1,
            ')' | ']' => depth = depth.saturating_sub(1),
            _ => {}
        }
        if sep.at(c) && (depth == 0 || !nested) {
            parts.push(trim(s, (start, span.0 + k)));
            start = span.0 + k + 1;
        }
    }
    parts.push(trim(s, (start, span.1)));
    parts
}

/// The non-empty parts between separators, as [`split`].
#[inline(never)]
pub(super) fn parts(s: &[char], span: Span, sep: Sep, nested: bool) -> Vec<Span> {
    let mut parts = split(s, span, sep, nested);
    parts.retain(|&(a, b)| a < b);
    parts
}

/// The whitespace-separated words of a span.
pub(super) fn words(s: &[char], span: Span, nested: bool) -> Vec<Span> {
    parts(s, span, Sep::Space, nested)
}
