// Why a typed answer or attribute could not be read, in words a student understands: no
// column numbers and no codes (the element highlights the place from `position`). The
// core's messages stay precise for developers; this reads the stable `reason` of a PARSE
// error (crate/src/parse/errors.rs) and the text itself, never the message's wording.
import type { ParseReason } from '../../core/errors.js';

/** What a failed read says: a `QuatError`, an `AnswerPreview` with `ok: false`, or a `CheckResult.parseError`. */
export interface ReadFailure {
  readonly message: string;
  /** 0-based code point offset in the text. */
  readonly position?: number;
  readonly reason?: ParseReason;
  readonly expected?: number;
  readonly got?: number;
}

const FUNCTION = /(sqrt|a(?:rc)?(?:sin|cos|tan)|sin|cos|tan)\s*$/i;
// Control and format characters and spaces (a plain space shows as a gap: never called invisible).
const INVISIBLE = /[\p{Cc}\p{Cf}\p{Z}]/u;
const DIVIDE = /[/÷∕]$/;

/** The message for each reason, from the text (as code points) and where reading stopped. */
const MESSAGES: Record<ParseReason, (chars: string[], at: number, e: ReadFailure) => string> = {
  empty: () => 'Type an answer first.',
  'unexpected-end': (chars, at) => {
    const last = chars.slice(0, at).join('').trimEnd().slice(-1);
    return last ? `Looks unfinished after '${last}'.` : 'Type an answer first.';
  },
  'unexpected-character': (chars, at) => {
    const c = chars[at] ?? '';
    if (c !== ' ' && INVISIBLE.test(c)) return 'There is an invisible character here: delete it and type that part again.';
    if (c === '°') return 'No angle unit here: this answer is a plain number or a vector.';
    if (c === '=') return 'Write only the value, without “… =” in front.';
    // (a)(b): a product typed for its value.
    if (c === '(' && chars.slice(0, at).join('').trimEnd().endsWith(')')) return 'Products are not worked out here: multiply them out and type the result.';
    return `'${c}' does not belong here.`;
  },
  'unknown-word': (chars, at) => {
    const word = /^\p{L}+/u.exec(chars.slice(at).join(''))?.[0] ?? chars[at] ?? '';
    const after = chars.slice(at + [...word].length).join('').trimStart();
    if (after.startsWith('=')) return `Write only the value, without “${word} =” in front.`;
    if (/^[ijk]+$/.test(word)) {
      return /[ijk]$/.test(chars.slice(0, at).join(''))
        ? 'Two of i, j, k in a row: write one after each number (0.5j, not 0.5jj).'
        : 'i, j and k belong in a quaternion, and this answer is not one.';
    }
    if (/^[IJK]$/.test(word)) return `Write i, j and k in lower case: ${word.toLowerCase()}, not ${word}.`;
    if (/^[xyzwqvn]$/i.test(word)) return `“${word}” is a letter: write its value as a number (0.5, √2/2, cos(30°)).`;
    return `“${word}” is not something I can read. Use numbers, π, √, sin, cos, tan, ° or rad, and i, j, k in a quaternion.`;
  },
  unclosed: (chars, at) => `A '${opener(chars, at)}' is not closed: add '${opener(chars, at) === '[' ? ']' : ')'}'.`,
  'wrong-count': (chars, _at, e) => {
    const what = / rows? for /.test(e.message) ? 'rows' : 'numbers';
    const row = /numbers? for row (\d+)/.exec(e.message)?.[1];
    const comma = (e.got ?? 0) > (e.expected ?? 0) && /\d,\d/.test(chars.join('')) ? ` Write decimals with a point (0.5, not 0,5), or put ';' between the numbers.` : '';
    if (e.expected === undefined) return `There are too many or too few ${what}.${comma}`;
    const has = `${e.got} ${e.got === 1 ? what.slice(0, -1) : what}`;
    return `${row ? `Row ${row} has ${has}` : `This has ${has}`}, and ${e.expected} are needed.${comma}`;
  },
  'quaternion-for-vector': () => 'A vector has three numbers: this looks like a quaternion.',
  'vector-for-quaternion': () => 'A quaternion has four numbers (w, x, y, z): this looks like a vector.',
  'spaces-in-list': () => 'Put commas between the numbers, like (0.5, 0, √3/2): with spaces alone it is not clear where one number ends.',
  'decimal-comma': () => "Write decimals with a point (0.5, not 0,5), or put ';' between the numbers (0,5; 0; 1): here commas separate them.",
  // (1 + i)(1 + j), i·j: a multiply exercise is not answered with its question.
  'quaternion-product': () => 'Products are not worked out here: multiply them out and type the result.',
  'real-only': (chars, at) =>
    DIVIDE.test(chars.slice(0, at).join('').trimEnd())
      ? 'Dividing by something with i, j or k is not worked out here: work out the quotient and type the result.'
      : '√, sqrt, sin, cos and tan take a real number: i, j and k cannot stand inside them.',
  'division-by-zero': () => 'This divides by zero.',
  'too-large': () => 'This number is too large.',
  'negative-root': () => 'This takes the square root of a negative number.',
  'out-of-domain': (chars, at) =>
    /^tan/i.test(chars.slice(at).join(''))
      ? 'tan is not defined at 90° (where cos is 0).'
      : 'asin and acos take a number from −1 to 1.',
  'needs-parentheses': (chars, at) => {
    const name = FUNCTION.exec(chars.slice(0, at).join('').replace(/[^a-z\s]+$/i, ''))?.[1]?.toLowerCase();
    // The student's own number: sqrt3 → sqrt(3).
    const arg = /^\s*([\d.]+|π|pi)/i.exec(chars.slice(at).join(''))?.[1] ?? '2';
    return name === 'sqrt'
      ? `Put what sqrt takes in parentheses: sqrt(${arg}).`
      : 'Put the angle in parentheses: cos(π/4), not cos π/4, which could also mean (cos π)/4.';
  },
  'misplaced-angle': () => 'asin, acos and atan give an angle in radians: use them only where an angle is asked, and without °.',
  'too-deep': () => 'Too many brackets inside each other.',
  'missing-number': (chars, at) => {
    const before = chars.slice(0, at).join('').trimEnd().slice(-1);
    const [one, two] = chars[at] === ';' || before === ';' ? ["';'", 'semicolons'] : ['comma', 'commas'];
    if (before !== ',' && before !== ';') return `A number is missing before the first ${one}.`;
    return chars[at] === before ? `Two ${two} in a row: a number is missing between them.` : `A number is missing after the last ${one}: add it, or delete the ${one}.`;
  },
  encoding: (chars, at) =>
    `“${chars.slice(at, at + 2).join('')}” is text read in the wrong encoding: the page is probably missing <meta charset="utf-8">. Writing deg instead of ° avoids it.`,
};

/** The bracket that is still open at `at`. */
function opener(chars: string[], at: number): string {
  const open: string[] = [];
  for (const c of chars.slice(0, at)) {
    if (c === '(' || c === '[') open.push(c);
    else if (c === ')' || c === ']') open.pop();
  }
  return open.at(-1) ?? '(';
}

/**
 * Says why `text` could not be read in plain words, for the element to show instead of the
 * precise message (which names columns): e.g. "Looks unfinished after '+'.", "A vector
 * has three numbers: this looks like a quaternion.", "Type an answer first.". Keep
 * highlighting `failure.position` beside it.
 *
 * @param failure - the error of reading `text`: a `QuatError` of code `PARSE`, an
 *   `AnswerPreview` with `ok: false`, or `CheckResult.parseError`.
 * @param text - the text that was read.
 */
export function studentMessage(failure: ReadFailure, text: string): string {
  const chars = [...text];
  const say = failure.reason && MESSAGES[failure.reason];
  return say ? say(chars, Math.min(failure.position ?? chars.length, chars.length), failure) : 'This cannot be read here: check what you typed.';
}

/** The codes of computing errors (not reading ones) that an element says in its own words. */
export type ComputeCode = 'ZERO_QUATERNION' | 'ZERO_AXIS' | 'NOT_FINITE';

const COMPUTE_MESSAGES: Record<ComputeCode, string> = {
  ZERO_QUATERNION: 'q = 0 is not a rotation: a rotation quaternion cannot be zero. Give one with at least one non-zero component.',
  ZERO_AXIS: 'The axis (0, 0, 0) has no direction: give an axis with at least one non-zero component.',
  NOT_FINITE: 'A number here is too large to compute with (or is not a number): use smaller numbers.',
};

/**
 * What a computing error means for a student, in plain words (the core's message says the
 * same precisely, for developers): undefined for a code that has no student wording.
 */
export function studentComputeMessage(code: string): string | undefined {
  return Object.hasOwn(COMPUTE_MESSAGES, code) ? COMPUTE_MESSAGES[code as ComputeCode] : undefined;
}
