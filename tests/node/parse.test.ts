// The text reader (crate/src/parse/) through the TS API: every notation, errors with
// their position, round trips of random values through each notation, and random text.
import fc from 'fast-check';
import { beforeAll, describe, expect, it } from 'vitest';
import { thrown } from './thrown.js';
import {
  QuatError,
  Quaternion,
  PARSE_REASONS,
  checkAnswer,
  generateExercise,
  init,
  parseAngle,
  parseMatrix,
  parseNumber,
  parseNumbers,
  parseQuaternion,
  parseVector,
  type ParseReason,
  type QuatErrorCode,
} from '../../web/src/index.js';

const SQRT2 = Math.sqrt(2);

describe('before init()', () => {
  it('the readers throw NOT_INITIALIZED', () => {
    for (const read of [
      () => parseNumber('1'),
      () => parseAngle('90deg'),
      () => parseNumbers('1 2'),
      () => parseVector('0 0 1'),
      () => parseQuaternion('1'),
      () => parseMatrix('1 0 0; 0 1 0; 0 0 1', 3),
    ]) {
      expect(thrown(read).code).toBe('NOT_INITIALIZED');
    }
  });
});

describe('notations', () => {
  beforeAll(() => init());

  it('numbers', () => {
    const table: [string, number][] = [
      ['0.5', 0.5],
      ['.5', 0.5],
      ['1e-3', 1e-3],
      ['1E+3', 1000],
      ['\u22120.5', -0.5], // U+2212 minus sign
      ['-0.5', -0.5],
      ['1/2', 0.5],
      ['3 × 4 ÷ 2', 6],
      ['2·3', 6],
      ['(1 + 2) * 3', 9],
      ['π', Math.PI],
      ['pi', Math.PI],
      ['2π', 2 * Math.PI],
      ['2π/3', (2 * Math.PI) / 3],
      ['-π/4', -Math.PI / 4],
      ['1/2π', 1 / (2 * Math.PI)],
      ['√2', SQRT2],
      ['√2/2', SQRT2 / 2],
      ['sqrt(2)/2', SQRT2 / 2],
      ['1/√2', 1 / SQRT2],
      ['√(1/2)', Math.sqrt(1 / 2)],
      ['2√3', 2 * Math.sqrt(3)],
      ['3√3', 3 * Math.sqrt(3)],
      ['2(1+1)', 4],
      ['(1 + √5)/2', (1 + Math.sqrt(5)) / 2],
      ['  0.25 ', 0.25],
      ['1.7976931348623157e308', Number.MAX_VALUE],
      ['5e-324', Number.MIN_VALUE],
    ];
    for (const [text, value] of table) expect(parseNumber(text), text).toBe(value);
  });

  it('angles, with the unit as written or the default', () => {
    const table: [string, 'rad' | 'deg' | undefined, number, number, 'rad' | 'deg'][] = [
      ['90°', undefined, Math.PI / 2, 90, 'deg'],
      ['90deg', undefined, Math.PI / 2, 90, 'deg'],
      ['90 DEG', undefined, Math.PI / 2, 90, 'deg'],
      ['90', 'deg', Math.PI / 2, 90, 'deg'],
      ['1.57 rad', 'deg', 1.57, 1.57, 'rad'],
      ['1.57rad', undefined, 1.57, 1.57, 'rad'],
      ['π/2', undefined, Math.PI / 2, Math.PI / 2, 'rad'],
      ['π/2 rad', 'deg', Math.PI / 2, Math.PI / 2, 'rad'],
      ['-45deg', 'rad', -Math.PI / 4, -45, 'deg'],
    ];
    for (const [text, unit, radians, value, written] of table) {
      const a = parseAngle(text, unit);
      expect(a.unit, text).toBe(written);
      expect(a.value, text).toBe(value);
      expect(a.radians, text).toBeCloseTo(radians, 15);
    }
    // The same conversion as Quaternion.fromAxisAngle(…, 'deg').
    expect(parseAngle('90deg').radians).toBe((90 * Math.PI) / 180);
  });

  it('angles say whether a unit was written', () => {
    const table: [string, 'rad' | 'deg' | undefined, boolean][] = [
      ['90°', undefined, true], ['90deg', 'deg', true], ['1.57 rad', undefined, true], ['π/2 rad', 'deg', true],
      ['90', undefined, false], ['90', 'deg', false], [' -45 ', 'deg', false],
      // π says radians by its notation, as an inverse function does.
      ['π/2', 'rad', true], ['π/2', 'deg', true],
    ];
    for (const [text, unit, written] of table) expect(parseAngle(text, unit).unitWritten, `${text} (default ${unit ?? 'rad'})`).toBe(written);
  });

  it('lists and vectors', () => {
    const h = 1 / SQRT2;
    const table: [string, number[]][] = [
      ['0 0 1', [0, 0, 1]],
      ['0, 0, 1', [0, 0, 1]],
      ['[0, 0, 1]', [0, 0, 1]],
      ['(1/√2, 0, 1/√2)', [h, 0, h]],
      ['√2/2 0 √2/2', [SQRT2 / 2, 0, SQRT2 / 2]],
      ['-1 -2 \u22123', [-1, -2, -3]],
    ];
    for (const [text, values] of table) {
      expect(parseNumbers(text), text).toEqual(values);
      expect(parseNumbers(text, 3), text).toEqual(values);
      expect(parseVector(text), text).toEqual(values);
    }
    expect(parseNumbers('5')).toEqual([5]);
    expect(parseNumbers('1 / 2, 3')).toEqual([0.5, 3]);
    const sixteen = Array.from({ length: 16 }, (_, k) => k);
    expect(parseNumbers(sixteen.join(' '))).toEqual(sixteen);
    expect(parseNumbers(sixteen.join(', '), 16)).toEqual(sixteen);
  });

  it('quaternions in every notation', () => {
    const r = SQRT2 / 2;
    const table: [string, [number, number, number, number], ('wxyz' | 'xyzw')?][] = [
      ['0.5 + 0.5i - 0.5j + 0.5k', [0.5, 0.5, -0.5, 0.5]],
      ['0.5k + 0.5 \u2212 0.5j + 0.5i', [0.5, 0.5, -0.5, 0.5]],
      ['i', [0, 1, 0, 0]],
      ['(1 + i + j + k)/2', [0.5, 0.5, 0.5, 0.5]],
      ['(√2/2)(1 + k)', [r, 0, 0, r]],
      ['-k', [0, 0, 0, -1]],
      ['√2/2 + √2/2 k', [r, 0, 0, r]],
      ['√2/2 + √2/2k', [r, 0, 0, r]],
      ['(√2/2)i', [0, r, 0, 0]],
      ['0.5*i + 0.5*j', [0, 0.5, 0.5, 0]],
      ['3', [3, 0, 0, 0]],
      ['(0.5, [0.5, -0.5, 0.5])', [0.5, 0.5, -0.5, 0.5]],
      ['(0.5, (0.5, -0.5, 0.5))', [0.5, 0.5, -0.5, 0.5]],
      ['1 0 0 0', [1, 0, 0, 0]],
      ['[1, 2, 3, 4]', [1, 2, 3, 4]],
      ['[1, 2, 3, 4]', [4, 1, 2, 3], 'xyzw'],
      ['0.5 + 0.5i', [0.5, 0.5, 0, 0], 'xyzw'],
      ['1 + 2(i + j)', [1, 2, 2, 0]],
      ['(1 + i)/2 + (j + k)/2', [0.5, 0.5, 0.5, 0.5]],
      ['i + 2(j − k) + 3', [3, 1, 2, -2]],
      ['0,5; 0,5; -0,5; 0,5', [0.5, 0.5, -0.5, 0.5]],
    ];
    for (const [text, wxyz, order] of table) {
      const q = parseQuaternion(text, order);
      expect(q, text).toBeInstanceOf(Quaternion);
      expect(q.toArray('wxyz'), text).toEqual(wxyz);
    }
  });

  it('matrices, row-major as written', () => {
    const identity = [1, 0, 0, 0, 1, 0, 0, 0, 1];
    for (const text of [
      '[[1,0,0],[0,1,0],[0,0,1]]',
      '[[1, 0, 0],\n [0, 1, 0],\n [0, 0, 1]]',
      '[1 0 0] [0 1 0] [0 0 1]',
      '1 0 0; 0 1 0; 0 0 1',
      '1 0 0\n0 1 0\n0 0 1',
      '1 0 0 0 1 0 0 0 1',
    ]) {
      expect(parseMatrix(text, 3), text).toEqual(identity);
    }
    const rows = '1 2 3 4; 5 6 7 8; 9 10 11 12; 13 14 15 16';
    expect(parseMatrix(rows, 4)).toEqual(Array.from({ length: 16 }, (_, k) => k + 1));
  });
});

describe('notations students write', () => {
  beforeAll(() => init());

  it('sin, cos and tan of angles with units, with the values a student means', () => {
    const table: [string, number][] = [
      ['sin(30°)', 0.5],
      ['sin 30°', 0.5],
      ['cos(pi/3)', 0.5],
      ['cos(90deg)', 0],
      ['cos(45°)', Math.SQRT1_2],
      ['sin(π/4)', Math.SQRT1_2],
      ['tan 45°', 1],
      ['2 sin 30°', 1],
      ['sin(1)', Math.sin(1)],
      ['0,5', 0.5],
    ];
    for (const [text, value] of table) expect(parseNumber(text), text).toBe(value);
    const q = parseQuaternion('cos(45°) - sin(45°)j');
    expect([q.w, q.x, q.y, q.z]).toEqual([Math.SQRT1_2, 0, -Math.SQRT1_2, 0]);
    expect(parseQuaternion('cos(pi/4) - sin(pi/4)j').equals(q)).toBe(true);
    const comma = parseQuaternion('0,7071 - 0,7071j');
    expect([comma.w, comma.y]).toEqual([0.7071, -0.7071]);
    const third = 1 / Math.sqrt(3);
    expect(parseVector('(1, -1, 1)/√3')).toEqual([third, -third, third]);
    expect(parseAngle('2acos(0.5)', 'deg')).toEqual({ radians: 2 * Math.acos(0.5), value: 2 * Math.acos(0.5), unit: 'rad', unitWritten: true }); // acos gives radians, as if written
  });

  it('reach the exercise checker', () => {
    // 90° about z: q = √2/2 + √2/2 k; and 90° about z turns (1, 0, 0) into (0, 1, 0).
    let seed = 0;
    const find = (type: 'axis-angle-to-quaternion' | 'rotate-vector', wanted: (values: number[][]) => boolean) => {
      for (seed = 0; seed < 5000; seed++) {
        const ex = generateExercise(type, { seed, level: 1 });
        if (wanted(ex.given.map((g) => g.values))) return ex;
      }
      throw new Error(`no ${type} problem found`);
    };
    const q = find('axis-angle-to-quaternion', ([axis, angle]) => axis.join() === '0,0,1' && angle[1] === 90);
    for (const answer of ['cos(45°) + sin(45°)k', 'cos(pi/4) + sin(pi/4) k', 'cos 45° + sin 45° k', '0,7071 + 0,7071k', '(1 + k)/√2']) {
      expect(checkAnswer(q, answer).correct, answer).toBe(true);
    }
    expect(checkAnswer(q, 'cos(45) + sin(45)k').diagnosis?.code, 'no unit: radians').toBe('degrees-as-radians');
    const unreadable = checkAnswer(q, 'cos(45°');
    expect(unreadable.parseError).toMatchObject({ part: 0, position: 7, reason: 'unclosed' });
    const v = find('rotate-vector', ([axis, angle, p]) => axis.join() === '0,0,1' && angle[1] === 90 && p.join() === '1,0,0');
    expect(checkAnswer(v, '(0, sin 90°, cos 90°)').correct).toBe(true);
    expect(checkAnswer(v, '(0, 0,5, 0)').parseError?.reason).toBe('decimal-comma');
  });
});

describe('dashes', () => {
  beforeAll(() => init());
  it('reads the dashes word processors type for "-" as minus signs', () => {
    for (const dash of ['\u2010', '\u2012', '\u2013', '\ufe63', '\uff0d']) {
      expect(parseQuaternion(`0.5 ${dash} 0.5j`).toArray('wxyz'), `U+${dash.codePointAt(0)!.toString(16)}`).toEqual([0.5, 0, -0.5, 0]);
    }
    expect(() => parseNumber('1 \u2014 2'), 'an em dash is no minus').toThrow();
  });
});

describe('errors', () => {
  beforeAll(() => init());

  it('have a stable reason for every kind of failure, and counts for a wrong count', () => {
    const table: [() => unknown, string, number, ParseReason][] = [
      [() => parseNumber(''), 'empty', 0, 'empty'],
      [() => parseNumber('1 +'), '1 +', 3, 'unexpected-end'],
      [() => parseNumber('cos('), 'cos(', 4, 'unexpected-end'],
      [() => parseNumber('cos 45°)'), 'cos 45°)', 7, 'unexpected-character'],
      [() => parseNumber('sin()'), 'sin()', 4, 'unexpected-character'],
      [() => parseNumber('abc'), 'abc', 0, 'unknown-word'],
      [() => parseNumber('cos(45°'), 'cos(45°', 7, 'unclosed'],
      [() => parseVector('1 2'), '1 2', 3, 'wrong-count'],
      [() => parseVector('1, 0, 0, 0'), '1, 0, 0, 0', 9, 'quaternion-for-vector'],
      [() => parseQuaternion('1, 0, 0'), '1, 0, 0', 7, 'vector-for-quaternion'],
      [() => parseVector('1 / 2 0'), '1 / 2 0', 6, 'spaces-in-list'],
      [() => parseVector('(0,5, 1)'), '(0,5, 1)', 2, 'decimal-comma'],
      [() => parseQuaternion('(1 + i)(1 + j)'), '(1 + i)(1 + j)', 7, 'quaternion-product'],
      [() => parseQuaternion('1/(1 + i)'), '1/(1 + i)', 2, 'real-only'],
      [() => parseVector('(1, 1, 1)/0'), '(1, 1, 1)/0', 10, 'division-by-zero'],
      [() => parseNumber('1e400'), '1e400', 0, 'too-large'],
      [() => parseNumber('√(0-1)'), '√(0-1)', 0, 'negative-root'],
      [() => parseAngle('acos(2)'), 'acos(2)', 0, 'out-of-domain'],
      [() => parseNumber('cos π/4'), 'cos π/4', 5, 'needs-parentheses'],
      [() => parseNumber('acos(0.5)'), 'acos(0.5)', 0, 'misplaced-angle'],
      [() => parseNumber(`${'('.repeat(65)}1${')'.repeat(65)}`), '65 levels', 64, 'too-deep'],
      [() => parseAngle('45Â°', 'deg'), '45Â°', 2, 'encoding'],
      [() => parseVector('(0, 1,, 0)'), '(0, 1,, 0)', 6, 'missing-number'],
      [() => parseVector(''), 'an empty vector', 0, 'empty'],
      [() => parseVector('0.7071 +'), '0.7071 +', 8, 'unexpected-end'],
    ];
    expect(new Set(table.map((t) => t[3])), 'every reason is tested').toEqual(new Set(PARSE_REASONS));
    for (const [read, text, position, reason] of table) {
      const e = thrown(read);
      expect([e.code, e.position, e.reason], `${text}: ${e.message}`).toEqual(['PARSE', position, reason]);
    }
    expect(thrown(() => parseVector('1 2')), 'counts').toMatchObject({ expected: 3, got: 2 });
    expect(thrown(() => parseQuaternion('1, 0, 0'))).toMatchObject({ expected: 4, got: 3 });
    expect(thrown(() => parseNumber('1 +')).expected, 'no counts without a wrong count').toBeUndefined();
    expect(thrown(() => parseAngle('45Â°', 'deg')).message).toContain('<meta charset="utf-8">');
    expect(thrown(() => Quaternion.fromWXYZ(0, 0, 0, 0).inverse()).reason, 'not a parse error').toBeUndefined();
  });

  it('carry code PARSE, the position, and the column and what was expected in words', () => {
    const table: [() => unknown, string, number, string][] = [
      [() => parseNumber('1 +'), '1 +', 3, 'expected a number'],
      [() => parseNumber('(1'), '(1', 2, '")" to close'],
      [() => parseNumber('1/0'), '1/0', 2, 'division by zero'],
      [() => parseNumber('abc'), 'abc', 0, '"abc"'],
      [() => parseNumber('√'), '√', 1, 'end of text'],
      [() => parseNumber('1..2'), '1..2', 2, '"."'],
      [() => parseNumber('1e400'), '1e400', 0, 'too large'],
      [() => parseAngle('90 degrees?'), '90 degrees?', 3, 'expected a unit'],
      [() => parseQuaternion('i·j'), 'i·j', 2, 'a product of quaternions is not worked out here'],
      [() => parseQuaternion('0.5 + 0.5q'), '0.5 + 0.5q', 9, 'expected i, j, k'],
      [() => parseVector('1 / 2 0'), '1 / 2 0', 6, 'separate numbers with commas'],
      [() => parseVector('1 2'), '1 2', 3, 'expected 3 numbers for the vector, got 2'],
      [() => parseNumbers('1 2 3', 2), '1 2 3', 4, 'expected 2 numbers'],
      [() => parseNumbers(Array(17).fill(1).join(' ')), '17 numbers', 32, 'at most 16'],
      [() => parseMatrix('1 0 0; 0 1; 0 0 1', 3), 'ragged', 10, 'row 2'],
      [() => parseMatrix('1 0 0; 0 1 0', 3), 'two rows', 12, 'expected 3 rows'],
    ];
    for (const [read, text, position, words] of table) {
      const e = thrown(read);
      expect(e.code, text).toBe('PARSE');
      expect(e.position, `${text}: ${e.message}`).toBe(position);
      expect(e.message, text).toContain(words);
      expect(e.message, text).toContain(`column ${position + 1}`);
    }
  });

  it('positions count code points, as [...text] does, not UTF-16 units', () => {
    const text = '😀 1 +';
    const e = thrown(() => parseNumber(text));
    expect(e.position).toBe(0);
    const end = thrown(() => parseNumber('1 + 😀'));
    expect(end.position).toBe(4);
    expect([...'1 + 😀'][end.position ?? -1]).toBe('😀');
  });

  it('errors that are not about text have no position', () => {
    const e = thrown(() => Quaternion.fromWXYZ(0, 0, 0, 0).inverse());
    expect(e.code).toBe('ZERO_QUATERNION');
    expect(e.position).toBeUndefined();
  });

  it('check their arguments', () => {
    const cases: [() => unknown, QuatErrorCode][] = [
      [() => parseNumber(1 as unknown as string), 'INVALID_ARGUMENT'],
      [() => parseVector(undefined as unknown as string), 'INVALID_ARGUMENT'],
      [() => parseAngle('90', 'grad' as 'deg'), 'INVALID_ARGUMENT'],
      [() => parseQuaternion('1', 'zyxw' as 'wxyz'), 'INVALID_ARGUMENT'],
      [() => parseNumbers('1', 0), 'OUT_OF_RANGE'],
      [() => parseNumbers('1', 17), 'OUT_OF_RANGE'],
      [() => parseNumbers('1', 1.5), 'OUT_OF_RANGE'],
      [() => parseMatrix('1', 2 as 3), 'OUT_OF_RANGE'],
    ];
    for (const [read, code] of cases) {
      const e = thrown(read);
      expect(e.code).toBe(code);
      expect(e.position).toBeUndefined();
    }
  });
});

describe('round trips and random text', () => {
  beforeAll(() => init());

  const coord = fc.double({ min: -1e3, max: 1e3, noNaN: true }).map((c) => c + 0); // no -0: String(-0) is "0"
  const quaternion = fc.tuple(coord, coord, coord, coord);
  const signed = (c: number, unit: string) => (c < 0 || Object.is(c, -0) ? ` - ${-c}${unit}` : ` + ${c}${unit}`);

  it('any finite number, as JavaScript writes it, reads back exactly', () => {
    fc.assert(
      fc.property(fc.double({ noNaN: true, noDefaultInfinity: true }), (x) => {
        for (const text of [String(x), x.toExponential(), x.toPrecision(17)]) {
          expect(parseNumber(text), text).toBe(x === 0 ? 0 : x);
        }
      }),
      { numRuns: 2000 },
    );
  });

  it('random quaternions read back from every notation', () => {
    fc.assert(
      fc.property(quaternion, ([w, x, y, z]) => {
        const notations: [string, 'wxyz' | 'xyzw'][] = [
          [`${w} + ${x}i + ${y}j + ${z}k`, 'wxyz'],
          [`${w}${signed(x, 'i')}${signed(y, 'j')}${signed(z, 'k')}`, 'wxyz'],
          [`${z}k + ${y}*j + ${x} i + ${w}`, 'wxyz'],
          [`(${w}, [${x}, ${y}, ${z}])`, 'wxyz'],
          [`(${w.toExponential()}, (${x.toExponential()}, ${y.toExponential()}, ${z.toExponential()}))`, 'xyzw'],
          [`${w}, ${x}, ${y}, ${z}`, 'wxyz'],
          [`[${w} ${x} ${y} ${z}]`, 'wxyz'],
          [`(${x}, ${y}, ${z}, ${w})`, 'xyzw'],
          [`${x} ${y} ${z} ${w}`, 'xyzw'],
        ];
        for (const [text, order] of notations) {
          const q = parseQuaternion(text, order);
          for (const [got, want] of [[q.w, w], [q.x, x], [q.y, y], [q.z, z]]) {
            expect(Math.abs(got - want), text).toBeLessThanOrEqual(1e-12);
          }
        }
      }),
    );
  });

  it('random vectors and matrices read back', () => {
    fc.assert(
      fc.property(fc.array(coord, { minLength: 16, maxLength: 16 }), (m) => {
        const rows = [0, 1, 2, 3].map((r) => m.slice(4 * r, 4 * r + 4));
        expect(parseMatrix(rows.map((r) => r.join(' ')).join('; '), 4)).toEqual(m);
        expect(parseMatrix(`[${rows.map((r) => `[${r.join(', ')}]`).join(', ')}]`, 4)).toEqual(m);
        expect(parseVector(`(${m[0]}, ${m[1]}, ${m[2]})`)).toEqual(m.slice(0, 3));
      }),
    );
  });

  // Any text: a value, or a QuatError PARSE whose position lies within the text.
  function readsCleanly(text: string): void {
    const length = [...text].length;
    for (const read of [
      () => parseNumber(text),
      () => parseAngle(text, 'deg'),
      () => parseNumbers(text),
      () => parseVector(text),
      () => parseQuaternion(text),
      () => parseQuaternion(text, 'xyzw'),
      () => parseMatrix(text, 3),
      () => parseMatrix(text, 4),
    ]) {
      try {
        read();
      } catch (e) {
        // Plain comparisons: an expect() per field made the 12,000 reads slow.
        const { code, position, reason } = e instanceof QuatError ? e : ({} as Partial<QuatError>);
        if (code !== 'PARSE' || !(position !== undefined && position <= length) || !PARSE_REASONS.some((r) => r === reason)) {
          throw new Error(`${JSON.stringify(text)}: expected a QuatError PARSE with a position within the text and a reason, got ${String(e)} (${code}, ${position}, ${reason})`);
        }
      }
    }
  }

  it('random strings never throw anything but a QuatError PARSE', () => {
    fc.assert(fc.property(fc.string({ unit: 'binary', maxLength: 40 }), readsCleanly), { numRuns: 500 });
    const grammar = fc.constantFrom(...'0123456789.eE+-−*/×·÷()[],; \n√πpisqrtdegradijk°cosntahÂ'.split(''));
    fc.assert(fc.property(fc.string({ unit: grammar, maxLength: 40 }), readsCleanly), { numRuns: 1000 });
  });
});
