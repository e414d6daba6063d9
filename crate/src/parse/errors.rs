//! The parse errors: an unexpected character, a wrong count, the hint to use commas.

use super::*;
use std::fmt::Write as _;

/// The error for an unexpected character (or end) at `pos`.
#[cold]
#[inline(never)]
pub(super) fn unexpected(s: &[char], pos: usize, expected: &str) -> Error {
    Error::parse_at(pos, format!("unexpected {} at column {}: expected {expected}", Shown(s, pos), pos + 1))
}

/// The error at `pos` that reads `{what} at column N{why}`.
#[cold]
#[inline(never)]
pub(super) fn error_at(pos: usize, what: &str, why: &str) -> Error {
    Error::parse_at(pos, format!("{what} at column {}{why}", pos + 1))
}

/// The character at a position as a message shows it: `"x"`, a word `"abc"`, `space`,
/// `"π" (U+03C0)`, `end of text`, and invisible characters by their code only: `U+200B`.
pub(super) struct Shown<'a>(&'a [char], usize);

impl std::fmt::Display for Shown<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let Shown(s, pos) = *self;
        let Some(&c) = s.get(pos) else { return f.write_str("end of text") };
        let word = match c {
            ' ' => "space",
            '\t' => "tab",
            '\n' | '\r' => "line break",
            _ => "",
        };
        if !word.is_empty() {
            return f.write_str(word);
        }
        let invisible = space(c)
            || c.is_control()
            || matches!(c, '\u{ad}' | '\u{200b}'..='\u{200f}' | '\u{202a}'..='\u{202e}' | '\u{2060}'..='\u{206f}' | '\u{feff}');
        if !invisible {
            let run = slice(s, (pos, s.len())).iter().take_while(|c| c.is_ascii_alphabetic()).take(16).count();
            f.write_char('"')?;
            for &c in slice(s, (pos, pos + run.max(1))) {
                f.write_char(c)?;
            }
            f.write_char('"')?;
            if c.is_ascii() {
                return Ok(());
            }
            f.write_str(" (")?;
        }
        write!(f, "U+{:04X}", u32::from(c))?;
        if invisible { Ok(()) } else { f.write_char(')') }
    }
}

pub(super) const HINT: &str = " — separate numbers with commas if they contain spaces";

#[cold]
#[inline(never)]
pub(super) fn with_hint(e: Error) -> Error {
    let mut message = e.marked_message().to_owned();
    message.push_str(HINT);
    Error::parse_at(e.position.unwrap_or(0), message)
}

/// `expected [at most ]3 numbers for {what}, got N (extra from column C)`, at the first
/// extra item or at `end`.
#[cold]
#[inline(never)]
pub(super) fn wrong_count(items: &[Span], count: Count, noun: &str, what: &str, end: usize, hint: bool) -> Error {
    let (limit, at_most) = match count {
        Count::Exactly(n) => (n, ""),
        Count::AtMost(n) => (n, "at most "),
    };
    let (pos, detail) = match items.get(limit) {
        Some(&(extra, _)) => (extra, "extra from"),
        None => (end, "missing at"),
    };
    let plural = if limit == 1 { "" } else { "s" };
    let mut message = format!(
        "expected {at_most}{limit} {noun}{plural} for {what}, got {} ({detail} column {})",
        items.len(),
        pos + 1
    );
    if hint {
        message.push_str(HINT);
    }
    Error::parse_at(pos, message)
}
