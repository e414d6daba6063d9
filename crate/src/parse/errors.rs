//! The parse errors: an unexpected character, a wrong count, the hint to use commas, and
//! the [`Reason`] of each (the reasons themselves live in `crate::error`, beside [`Error`]).

use super::*;
use crate::error::Detail;
use std::fmt::Write as _;

const ENCODING_HINT: &str =
    " — this looks like UTF-8 text read in another encoding: is the page missing <meta charset=\"utf-8\">?";

/// The error for an unexpected character (or end) at `pos`, with its reason: the end, a
/// word, UTF-8 read as Latin-1 (`Â°`), or another character. Whitespace is never the
/// unexpected character (it stands between any tokens): the error is at what follows it.
#[cold]
#[inline(never)]
pub(super) fn unexpected(s: &[char], pos: usize, expected: &str) -> Error {
    let after_space = (pos..s.len()).find(|&k| s.get(k).is_some_and(|&c| !space(c)));
    let pos = if slice(s, (pos, s.len())).first().is_some_and(|&c| space(c)) { after_space.unwrap_or(pos) } else { pos };
    let rest = slice(s, (pos, s.len()));
    let reason = match rest {
        _ if s.iter().copied().all(space) => Reason::Empty,
        _ if rest.iter().copied().all(space) => Reason::UnexpectedEnd,
        // The lead byte of a 2- or 3-byte UTF-8 sequence shown as Latin-1, then another.
        ['\u{c2}'..='\u{ef}', next, ..] if !next.is_ascii() => Reason::Encoding,
        [c, ..] if c.is_ascii_alphabetic() => Reason::UnknownWord,
        _ => Reason::UnexpectedCharacter,
    };
    let hint = if reason == Reason::Encoding { ENCODING_HINT } else { "" };
    Error::parse_at(pos, format!("unexpected {} at column {}: expected {expected}{hint}", Shown(s, pos), pos + 1))
        .because(reason)
}

/// The error at `pos` that reads `{what} at column N{why}`.
#[cold]
#[inline(never)]
pub(super) fn error_at(pos: usize, what: &str, why: &str, reason: Reason) -> Error {
    Error::parse_at(pos, format!("{what} at column {}{why}", pos + 1)).because(reason)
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
    Error::parse_at(e.position.unwrap_or(0), message).because(Reason::SpacesInList)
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
    let reason = match (hint, noun, limit, items.len(), at_most) {
        (true, ..) => Reason::SpacesInList,
        (_, "number", 3, 4, "") => Reason::QuaternionForVector,
        (_, "number", 4, 3, "") => Reason::VectorForQuaternion,
        _ => Reason::WrongCount,
    };
    let mut e = Error::parse_at(pos, message);
    e.detail = Some(Box::new(Detail { reason, counts: Some((limit, items.len())) }));
    e
}
