// The plain-language messages of web/src/elements/shared/student-messages.ts, from the
// errors the core really gives: the words a student reads, with no column numbers or codes.
import { beforeAll, describe, expect, it } from 'vitest';
import { thrown } from './thrown.js';
import { studentMessage } from '../../web/src/elements/shared/student-messages.js';
import { PARSE_REASONS, checkAnswer, generateExercise, init, parseAngle, parseMatrix, parseNumber, parseQuaternion, parseVector } from '../../web/src/index.js';

beforeAll(() => init());

type Reader = (text: string) => unknown;

/** What a student reads for `text` read by `read`. */
function said(read: Reader, text: string): string {
  return studentMessage(thrown(() => read(text)), text);
}

describe('studentMessage', () => {
  it('says each failure in plain words', () => {
    const table: [Reader, string, string | RegExp][] = [
      [parseQuaternion, '', 'Type an answer first.'],
      [parseQuaternion, '   ', 'Type an answer first.'],
      [parseQuaternion, '0.5 + 0.5i +', "Looks unfinished after '+'."],
      [parseVector, '', 'Type an answer first.'],
      [parseVector, '0.7071 +', "Looks unfinished after '+'."],
      [parseVector, '(0.7071 0 -)', "Looks unfinished after '-'."],
      [parseVector, '(0, 1,, 0)', 'Two commas in a row: a number is missing between them.'],
      [parseVector, '(1, 2, 3,)', 'A number is missing after the last comma: add it, or delete the comma.'],
      [parseVector, '1, 2, 3,', 'A number is missing after the last comma: add it, or delete the comma.'],
      [parseVector, '(, 1, 2)', 'A number is missing before the first comma.'],
      [parseNumber, 'cos(', "Looks unfinished after '('."],
      [parseNumber, '1 # 2', "'#' does not belong here."],
      [parseNumber, '1\u200b', /invisible character/],
      [parseNumber, 'abc', /^“abc” is not something I can read/],
      [parseAngle, '90 degrees', /^“degrees” is not/],
      [parseVector, '[1, 2, 3', "A '[' is not closed: add ']'."],
      [parseNumber, 'cos(45°', "A '(' is not closed: add ')'."],
      [parseVector, '1 2', 'This has 2 numbers, and 3 are needed.'],
      [parseVector, '90', 'This has 1 number, and 3 are needed.'],
      [(t) => parseMatrix(t, 3), '1 0 0; 0 1 0', 'This has 2 rows, and 3 are needed.'],
      [(t) => parseMatrix(t, 3), '1 0 0; 0 1 0; 0 0', 'Row 3 has 2 numbers, and 3 are needed.'],
      [parseNumber, '90°', 'No angle unit here: this answer is a plain number or a vector.'],
      [parseQuaternion, 'q = 0.7071 - 0.7071j', 'Write only the value, without “q =” in front.'],
      [parseQuaternion, '0.7071 - 0.7071jj', 'Two of i, j, k in a row: write one after each number (0.5j, not 0.5jj).'],
      [parseNumber, '0.5 - 0.5j', 'i, j and k belong in a quaternion, and this answer is not one.'],
      [parseQuaternion, '0.5 - 0.5J', 'Write i, j and k in lower case: j, not J.'],
      [parseVector, '0.5, y, 0', /^“y” is a letter: write its value as a number/],
      [parseVector, '0,7071,0,0,0,7071', /Write decimals with a point/],
      [parseVector, '0.5, 0.5, 0.5, 0.5', 'A vector has three numbers: this looks like a quaternion.'],
      [parseVector, '0.5i + 0.5j', 'A vector has three numbers: this looks like a quaternion.'],
      [parseQuaternion, '0, 0, 1', 'A quaternion has four numbers (w, x, y, z): this looks like a vector.'],
      [parseVector, '1 / 2 0', /^Put commas between the numbers/],
      [parseVector, '(0,5, 1)', "Write decimals with a point (0.5, not 0,5), or put ';' between the numbers (0,5; 0; 1): here commas separate them."],
      [parseVector, '(0,5;; 1)', 'Two semicolons in a row: a number is missing between them.'],
      [parseVector, '(0,5; 1;)', "A number is missing after the last ';': add it, or delete the ';'."],
      [parseNumber, '1/0', 'This divides by zero.'],
      [parseNumber, '1e400', 'This number is too large.'],
      [parseNumber, '√(0-1)', 'This takes the square root of a negative number.'],
      [parseAngle, 'acos(2)', 'asin and acos take a number from −1 to 1.'],
      [parseNumber, 'tan(90°)', 'tan is not defined at 90° (where cos is 0).'],
      [parseNumber, 'cos π/4', /^Put the angle in parentheses: cos\(π\/4\)/],
      [parseNumber, 'sqrt 2', 'Put what sqrt takes in parentheses: sqrt(2).'],
      [parseVector, '(1, -1, 1)/sqrt3', 'Put what sqrt takes in parentheses: sqrt(3).'],
      [parseNumber, 'sqrt 6/2', 'Put what sqrt takes in parentheses: sqrt(6).'],
      [parseQuaternion, '(-2 - j + 2k)(-2 + k)', 'Products are not worked out here: multiply them out and type the result.'],
      [parseVector, '(1, 0, 0)(0, 1, 0)', 'Products are not worked out here: multiply them out and type the result.'],
      [parseQuaternion, '(1 + i)(1 + j)', 'Products are not worked out here: multiply them out and type the result.'],
      [parseQuaternion, '(1+i)*(1+j)', 'Products are not worked out here: multiply them out and type the result.'],
      [parseQuaternion, 'i·j', 'Products are not worked out here: multiply them out and type the result.'],
      [parseQuaternion, '2i(3j)', 'Products are not worked out here: multiply them out and type the result.'],
      [parseQuaternion, '(1 + j)/(1 + i)', 'Dividing by something with i, j or k is not worked out here: work out the quotient and type the result.'],
      [parseQuaternion, '√(1 + i)', '√, sqrt, sin, cos and tan take a real number: i, j and k cannot stand inside them.'],
      [parseQuaternion, 'cos(30° + i)', "A '(' is not closed: add ')'."],
      [parseNumber, 'acos(0.5)', /^asin, acos and atan give an angle in radians/],
      [parseNumber, `${'('.repeat(65)}1${')'.repeat(65)}`, 'Too many brackets inside each other.'],
      [(t) => parseAngle(t, 'deg'), '45Â°', /^“Â°” is text read in the wrong encoding: the page is probably missing <meta charset="utf-8">/],
    ];
    const reasons = new Set<string>();
    for (const [read, text, words] of table) {
      const e = thrown(() => read(text));
      reasons.add(e.reason ?? '');
      const message = studentMessage(e, text);
      if (typeof words === 'string') expect(message, text).toBe(words);
      else expect(message, text).toMatch(words);
      expect(message, `${text}: no columns`).not.toMatch(/column/);
      // The codes with a hyphen are no words ("encoding" may be one).
      for (const reason of PARSE_REASONS.filter((r) => r.includes('-'))) expect(message, `${text}: no code`).not.toContain(reason);
    }
    expect(reasons, 'every reason has a sentence').toEqual(new Set(PARSE_REASONS));
  });

  it('works from an exercise check and a preview as from a thrown error', () => {
    const ex = generateExercise('multiply', { seed: 1 });
    const { parseError } = checkAnswer(ex, '1 + ');
    expect(parseError && studentMessage(parseError, '1 + ')).toBe("Looks unfinished after '+'.");
    expect(studentMessage({ message: 'anything' }, 'x'), 'an error without a reason').toBe('This cannot be read here: check what you typed.');
  });

  it('finds the text around a position given in code points', () => {
    const text = '😀😀 + ';
    expect(said(parseNumber, text)).toMatch(/^'😀' does not belong here/);
    expect(said(parseQuaternion, '😀 +'.slice(2))).toBe("Looks unfinished after '+'.");
  });
});

describe('through checkAnswer', () => {
  it('a student typing a quaternion for a vector is told so', () => {
    const ex = generateExercise('rotate-vector', { seed: 3 });
    const { parseError } = checkAnswer(ex, '0.7071 + 0.7071k');
    expect(parseError?.reason).toBe('quaternion-for-vector');
    expect(parseError && studentMessage(parseError, '0.7071 + 0.7071k')).toBe('A vector has three numbers: this looks like a quaternion.');
  });
});
