// The text reader (crate/src/parse.rs) through the TS API: every notation, errors with
// their position, round trips of random values through each notation, and random text.
import fc from 'fast-check';
import { beforeAll, describe, expect, it } from 'vitest';
import { thrown } from './thrown.js';
import {
  QuatError,
  Quaternion,
  init,
  parseAngle,
  parseMatrix,
  parseNumber,
  parseNumbers,
  parseQuaternion,
  parseVector,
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
      ['90', undefined, false], ['90', 'deg', false], ['π/2', 'rad', false], [' -45 ', 'deg', false],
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

describe('errors', () => {
  beforeAll(() => init());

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
      [() => parseQuaternion('i + i'), 'i + i', 4, 'a second "i"'],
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
        expect(e, JSON.stringify(text)).toBeInstanceOf(QuatError);
        expect((e as QuatError).code, JSON.stringify(text)).toBe('PARSE');
        expect((e as QuatError).position, JSON.stringify(text)).toBeLessThanOrEqual(length);
      }
    }
  }

  it('random strings never throw anything but a QuatError PARSE', () => {
    fc.assert(fc.property(fc.string({ unit: 'binary', maxLength: 40 }), readsCleanly), { numRuns: 500 });
    const grammar = fc.constantFrom(...'0123456789.eE+-−*/×·÷()[],; \n√πpisqrtdegradijk°'.split(''));
    fc.assert(fc.property(fc.string({ unit: grammar, maxLength: 40 }), readsCleanly), { numRuns: 1000 });
  });
});
