// Reading `hide`, the attribute every element has: its words, the parts they name, and what
// the alert says about words that name none (the base applies it: quatlab-element.ts).
import { tooLong } from './attributes.js';

/**
 * What separates the words of `hide`: commas, and any Unicode space or invisible format
 * character (a zero-width space or word joiner pasted with the text is a separator, not
 * part of a word).
 */
const HIDE_SEPARATORS = /[\s,\p{Z}\p{Cf}]+/u;

/** The words of a `hide` value: split at separators, lower-cased, each once. */
export function hideTokens(value: string | null): string[] {
  return [...new Set((value ?? '').toLowerCase().split(HIDE_SEPARATORS).filter(Boolean))];
}

/**
 * The parts that give answers away. While `hide` holds a word that names no part (a typo, a
 * look-alike letter), these are hidden as well: a lecturer who wrote `hide` wanted something
 * out of the students' sight, most likely these (fail closed).
 */
export const REVEALING_PARTS: readonly string[] = ['solution', 'hints', 'steps'];

/** A word with what makes it unreadable shown: `"sоlution" (о is U+043E)`. */
function showWord(word: string): string {
  const odd = [...new Set([...word].filter((c) => !/[a-z0-9-]/.test(c)))];
  const codes = odd.map((c) => `${c} is U+${c.codePointAt(0)!.toString(16).toUpperCase().padStart(4, '0')}`);
  return `"${word}"${codes.length ? ` (${codes.join(', ')})` : ''}`;
}

/**
 * The part of `valid` that the word `word` names: the part itself, or its singular or plural
 * (`solutions` for `solution`, `hint` for `hints`: the parts mix both, and a lecturer should
 * not have to remember which). Undefined for a word naming no part.
 */
export function hidePart(word: string, valid: readonly string[]): string | undefined {
  return valid.find((part) => word === part || word === `${part}s` || `${word}s` === part);
}

/** `a`, `a and b`, `a, b and c`. */
export const inWords = (words: readonly string[]) => (words.length < 2 ? words.join('') : `${words.slice(0, -1).join(', ')} and ${words.at(-1)}`);

/**
 * What a `hide` value hides among the `valid` parts, and what is wrong with it: unknown
 * words (the known ones still apply), or a value too long to read; either way the
 * {@link REVEALING_PARTS} are hidden too until the value is corrected (fail closed).
 */
export function readHide(name: string, value: string | null, valid: readonly string[]): { hidden: Set<string>; problem: string | undefined } {
  const long = tooLong(name, value);
  const tokens = long ? [] : hideTokens(value);
  const unknown = tokens.filter((t) => hidePart(t, valid) === undefined);
  const hidden = new Set(tokens.flatMap((t) => hidePart(t, valid) ?? []));
  const unsure = long !== undefined || unknown.length > 0;
  const closed = unsure ? valid.filter((part) => REVEALING_PARTS.includes(part) && !hidden.has(part)) : [];
  for (const part of closed) hidden.add(part);
  const quoted = (words: string[]) => inWords(words.map(showWord));
  const meanwhile = closed.length ? `; until that is corrected, ${inWords(closed.map((p) => `the ${p}`))} ${closed.length > 1 ? 'are' : 'is'} hidden too` : '';
  const problem = long !== undefined
    ? `${long}${meanwhile}`
    : unknown.length
      ? `${name}="${value}": ${quoted(unknown)} ${unknown.length > 1 ? 'are not parts' : 'is not a part'} of this element that can be hidden; it can hide ${inWords(valid)}${meanwhile}`
      : undefined;
  return { hidden, problem };
}
