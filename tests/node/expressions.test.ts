// The answer reader as an expression reader, through the TS API over the built wasm: the
// reproducers of issue 18 read to their true values (and are marked right by checkAnswer),
// products of quaternions stay refused in a student's words, lists take ';' with decimal
// commas, and random expression trees printed as students write them read back to their
// value. Runs: QUATLAB_EXPRESSION_RUNS (a few hundred by default; `npm run fuzz` runs more),
// seeded by QUATLAB_FUZZ_SEED.
import fc from 'fast-check';
import { readFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';
import { thrown } from './thrown.js';
import { studentMessage } from '../../web/src/elements/shared/student-messages.js';
import { checkAnswer, generateExercise, init, parseMatrix, parseNumber, parseQuaternion, parseVector } from '../../web/src/index.js';

const RUNS = Number(process.env.QUATLAB_EXPRESSION_RUNS ?? 300);
const SEED = Number(process.env.QUATLAB_FUZZ_SEED ?? 20261219);

beforeAll(() => init());

type Q = [number, number, number, number];
const R2 = Math.SQRT2;
const R3 = Math.sqrt(3);

function expectClose(got: Q, want: Q, tolerance: number, what: string): void {
  const far = got.some((c, k) => !(Math.abs(c - want[k]) <= tolerance));
  if (far) throw new Error(`${what}: read as [${got.join(', ')}], the value is [${want.join(', ')}] (tolerance ${tolerance})`);
}

const read = (text: string): Q => parseQuaternion(text).toArray('wxyz') as Q;

describe('factored forms', () => {
  it('read to their true values (the issue’s reproducers first)', () => {
    const table: [string, Q][] = [
      ['1 + 2(i + j)', [1, 2, 2, 0]],
      ['1 - 2(i + j)', [1, -2, -2, 0]],
      ['√3/2 + (√2/4)(-i - k)', [R3 / 2, -R2 / 4, 0, -R2 / 4]],
      ['cos(30°) + sin(30°)(-i - k)/√2', [R3 / 2, -0.5 / R2, 0, -0.5 / R2]],
      ['√3/2 + (-√2/4 i - √2/4 k)', [R3 / 2, -R2 / 4, 0, -R2 / 4]],
      ['1 + (i)', [1, 1, 0, 0]],
      ['(1 + i)/2 + (j + k)/2', [0.5, 0.5, 0.5, 0.5]],
      ['i + 2(j − k) + 3', [3, 1, 2, -2]],
      ['(i + j)2', [0, 2, 2, 0]],
      ['i + i', [0, 2, 0, 0]],
      ['1 + 2i + 3', [4, 2, 0, 0]],
      ['1/2(1 + i)', [0.5, 0.5, 0, 0]],
      ['0,5(i + j)', [0, 0.5, 0.5, 0]],
    ];
    for (const [text, want] of table) expectClose(read(text), want, 1e-15, text);
  });

  it('a product of quaternions, a quaternion divisor, i inside √: refused, in true words', () => {
    const product = 'Products are not worked out here: multiply them out and type the result.';
    const table: [string, number, string, string][] = [
      ['(1 + i)(1 + j)', 7, 'quaternion-product', product],
      ['(1+i)*(1+j)', 6, 'quaternion-product', product],
      ['i·j', 2, 'quaternion-product', product],
      ['2i(3j)', 2, 'quaternion-product', product],
      ['(1 + j)/(1 + i)', 8, 'real-only', 'Dividing by something with i, j or k is not worked out here: work out the quotient and type the result.'],
      ['sqrt(i)', 5, 'real-only', '√, sqrt, sin, cos and tan take a real number: i, j and k cannot stand inside them.'],
    ];
    for (const [text, position, reason, words] of table) {
      const e = thrown(() => parseQuaternion(text));
      expect([e.code, e.position, e.reason], `${text}: ${e.message}`).toEqual(['PARSE', position, reason]);
      expect(studentMessage(e, text), text).toBe(words);
    }
  });

  it('no "invisible character" where there is none, and "a number" only where one could stand', () => {
    for (const text of ['1 + )', '(1 + i) 2', '1 + * i', '0.5 + 0.5i q', '2 3i', '1 + (1, 2, 3)']) {
      const e = thrown(() => parseQuaternion(text));
      const at = [...text][e.position ?? -1];
      expect(at?.trim(), `${text}: the error is at a character, not a space (${e.message})`).toBeTruthy();
      expect(studentMessage(e, text), text).not.toMatch(/invisible/);
    }
    const invisible = '1 +\u200b i';
    expect(studentMessage(thrown(() => parseQuaternion(invisible)), invisible)).toMatch(/invisible character/);
    expect(thrown(() => parseQuaternion('0.5iq')).message, 'after i, no i, j, k may follow').toContain('expected an operator or the end');
    expect(thrown(() => parseQuaternion('0.5q')).message).toContain('expected i, j, k, an operator or the end');
  });

  it('lists take ";" between numbers with decimal commas; matrices keep ";" between rows', () => {
    expect(parseVector('(0,5774; -0,5774; 0,5774)')).toEqual([0.5774, -0.5774, 0.5774]);
    expect(parseVector('0,5 0 -0,25'), 'commas that can only be decimal ones').toEqual([0.5, 0, -0.25]);
    expect(read('0,5; 0,5; 0,5; 0,5')).toEqual([0.5, 0.5, 0.5, 0.5]);
    expect(parseMatrix('0,5 0 0; 0 1 0; 0 0 1', 3)).toEqual([0.5, 0, 0, 0, 1, 0, 0, 0, 1]);
    expect(parseMatrix('1 0 0; 0 1 0; 0 0 1', 3)).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1]);
  });
});

describe('the notation list on the exercises page', () => {
  it('reads every example it gives, and refuses the ones it says are refused', () => {
    const page = readFileSync(new URL('../../web/site/exercises.html', import.meta.url), 'utf8');
    const section = /<section aria-labelledby="notation">([\s\S]*?)<\/section>/.exec(page)?.[1] ?? '';
    const examples = [...section.matchAll(/<code>([^<]*)<\/code>/g)].map((m) => m[1]);
    expect(examples.length, 'the section and its examples').toBeGreaterThan(20);
    const refused = new Set(['cos π/4', '(1 + i)(1 + j)', 'i·j']);
    const symbols = /^(°|deg|\+|−|;|\(s, \[x, y, z\]\))$/; // named, not examples of an answer
    const readers = [parseNumber, parseQuaternion, parseVector, (t: string) => parseMatrix(t, 3)];
    const reads = (text: string) => readers.some((r) => { try { r(text); return true; } catch { return false; } });
    for (const text of examples.filter((t) => !symbols.test(t))) expect(reads(text), text).toBe(!refused.has(text));
    for (const text of refused) expect(examples, text).toContain(text);
  });
});

describe('through checkAnswer', () => {
  it('the right answer in factored forms is right: 60° about (−1, 0, −1)', () => {
    let ex;
    for (let seed = 0; seed < 2000 && !ex; seed++) {
      const e = generateExercise('axis-angle-to-quaternion', { seed, level: 2 });
      const [axis, angle] = e.given.map((g) => g.values);
      if (axis.join() === '-1,0,-1' && angle[1] === 60) ex = e;
    }
    if (!ex) throw new Error('no axis-angle-to-quaternion problem of 60° about (−1, 0, −1) at level 2');
    for (const answer of [
      'cos(30°) + sin(30°)(-i - k)/√2',
      '√3/2 + (√2/4)(-i - k)',
      '√3/2 + (-√2/4 i - √2/4 k)',
      '√3/2 - √2/4 (i + k)',
      '(2√3 - √2(i + k))/4',
      '-√2/4 k + √3/2 - √2/4 i',
    ]) {
      const result = checkAnswer(ex, answer);
      expect(result.parseError, answer).toBeUndefined();
      expect(result.correct, `${answer}: ${JSON.stringify(result.parts[0]?.parsed)}`).toBe(true);
    }
    expect(checkAnswer(ex, '√3/2 + (√2/4)(i + k)').correct, 'the other sense stays wrong').toBe(false);
  });

  it('a multiply problem: its solution factored is right, its question is refused', () => {
    const ex = generateExercise('multiply', { seed: 3, level: 1 });
    const [w, x, y, z] = ex.parts[0].solution;
    const s = Math.max(Math.abs(x), Math.abs(y), Math.abs(z)) || 1;
    const factored = `${w} + ${s}(${x / s}i + ${y / s}j + ${z / s}k)`;
    expect(checkAnswer(ex, factored).correct, factored).toBe(true);
    const hamilton = (q: number[]) => `${q[0]} + ${q[1]}i + ${q[2]}j + ${q[3]}k`;
    const question = ex.given.map((g) => `(${hamilton(g.values)})`).join('');
    const { parseError } = checkAnswer(ex, question);
    expect(parseError?.reason, question).toBe('quaternion-product');
    expect(parseError && studentMessage(parseError, question)).toBe('Products are not worked out here: multiply them out and type the result.');
  });
});

// ---------------------------------------------------------------------------------------
// The property, as crate/tests/expressions.rs has it: random trees, printed, read back.

type Tree =
  | { kind: 'number'; m: number; d: number }
  | { kind: 'root'; n: number }
  | { kind: 'pi' }
  /** sin, cos, tan of tenths of a degree, or of thousandths of a radian. */
  | { kind: 'trig'; f: number; a: number; radians: boolean }
  | { kind: 'unit'; u: number }
  | { kind: 'sum'; a: Tree; b: Tree; minus: boolean }
  | { kind: 'scale'; r: Tree; q: Tree }
  | { kind: 'quotient'; q: Tree; d: Tree }
  | { kind: 'negative'; a: Tree }
  | { kind: 'paren'; a: Tree };

/**
 * The value, and a bound on the size of what the evaluation adds and multiplies: two f64
 * evaluations differ by a few ulps of that bound (cancellation keeps the errors, not the size).
 */
function evaluate(t: Tree): [Q, number] {
  switch (t.kind) {
    case 'number': {
      const v = t.m / 10 ** t.d;
      return [[v, 0, 0, 0], v];
    }
    case 'root':
      return [[Math.sqrt(t.n), 0, 0, 0], Math.sqrt(t.n)];
    case 'pi':
      return [[Math.PI, 0, 0, 0], Math.PI];
    case 'trig': {
      const x = t.radians ? t.a / 1000 : ((t.a / 10) * Math.PI) / 180;
      const v = [Math.sin, Math.cos, Math.tan][t.f](x);
      return [[v, 0, 0, 0], Math.max(Math.abs(v), 1) * Math.max(Math.abs(x), 1)];
    }
    case 'unit': {
      const q: Q = [0, 0, 0, 0];
      q[t.u + 1] = 1;
      return [q, 1];
    }
    case 'sum': {
      const [[a, ma], [b, mb]] = [evaluate(t.a), evaluate(t.b)];
      const s = t.minus ? -1 : 1;
      return [a.map((c, k) => c + s * b[k]) as Q, ma + mb];
    }
    case 'scale': {
      const [[r, mr], [q, mq]] = [evaluate(t.r), evaluate(t.q)];
      return [q.map((c) => r[0] * c) as Q, mr * mq];
    }
    case 'quotient': {
      const [[q, mq], [d, md]] = [evaluate(t.q), evaluate(t.d)];
      return [q.map((c) => c / d[0]) as Q, mq / Math.abs(d[0]) + (Math.hypot(...q) * md) / (d[0] * d[0])];
    }
    case 'negative': {
      const [a, m] = evaluate(t.a);
      return [a.map((c) => -c) as Q, m];
    }
    case 'paren':
      return evaluate(t.a);
  }
}

const hasUnit = (t: Tree): boolean =>
  t.kind === 'unit' ||
  (t.kind === 'sum' && (hasUnit(t.a) || hasUnit(t.b))) ||
  (t.kind === 'scale' && (hasUnit(t.r) || hasUnit(t.q))) ||
  (t.kind === 'quotient' && (hasUnit(t.q) || hasUnit(t.d))) ||
  ((t.kind === 'negative' || t.kind === 'paren') && hasUnit(t.a));

/** Divisors far from 0, relative to their own size. */
function fit(t: Tree): boolean {
  switch (t.kind) {
    case 'quotient': {
      const [v, m] = evaluate(t.d);
      return Math.abs(v[0]) > 1e-3 * Math.max(m, 1) && fit(t.q) && fit(t.d);
    }
    case 'sum':
      return fit(t.a) && fit(t.b);
    case 'scale':
      return fit(t.r) && fit(t.q);
    case 'negative':
    case 'paren':
      return fit(t.a);
    default:
      return true;
  }
}

const leaf: fc.Arbitrary<Tree> = fc.oneof(
  fc.record({ kind: fc.constant('number' as const), m: fc.integer({ min: 0, max: 99_999 }), d: fc.integer({ min: 0, max: 4 }) }),
  fc.record({ kind: fc.constant('root' as const), n: fc.integer({ min: 1, max: 49 }) }),
  fc.constant({ kind: 'pi' as const }),
  fc
    .record({ kind: fc.constant('trig' as const), f: fc.integer({ min: 0, max: 2 }), a: fc.integer({ min: -3600, max: 3600 }), radians: fc.boolean() })
    .filter((t) => t.f !== 2 || Math.abs(evaluate(t)[0][0]) < 6), // tan away from its poles
);

const { real } = fc.letrec<{ real: Tree }>((tie) => ({
  real: fc.oneof(
    { maxDepth: 3, depthIdentifier: 'real' },
    leaf,
    fc.record({ kind: fc.constant('sum' as const), a: tie('real'), b: tie('real'), minus: fc.boolean() }),
    fc.record({ kind: fc.constant('scale' as const), r: tie('real'), q: tie('real') }),
    fc.record({ kind: fc.constant('quotient' as const), q: tie('real'), d: tie('real') }),
    fc.record({ kind: fc.constant('negative' as const), a: tie('real') }),
    fc.record({ kind: fc.constant('paren' as const), a: tie('real') }),
  ),
}));

const { quaternion } = fc.letrec<{ quaternion: Tree }>((tie) => ({
  quaternion: fc.oneof(
    { maxDepth: 4, depthIdentifier: 'quaternion' },
    { arbitrary: fc.record({ kind: fc.constant('unit' as const), u: fc.integer({ min: 0, max: 2 }) }), weight: 3 },
    { arbitrary: leaf, weight: 1 },
    { arbitrary: fc.record({ kind: fc.constant('sum' as const), a: tie('quaternion'), b: tie('quaternion'), minus: fc.boolean() }), weight: 3 },
    { arbitrary: fc.record({ kind: fc.constant('scale' as const), r: real, q: tie('quaternion') }), weight: 2 },
    { arbitrary: fc.record({ kind: fc.constant('quotient' as const), q: tie('quaternion'), d: real }), weight: 1 },
    { arbitrary: fc.record({ kind: fc.constant('negative' as const), a: tie('quaternion') }), weight: 1 },
    { arbitrary: fc.record({ kind: fc.constant('paren' as const), a: tie('quaternion') }), weight: 1 },
  ),
}));

/** How a student writes: each a notation the reader takes. */
interface Style {
  spaces: boolean;
  implicit: boolean;
  times: string;
  sqrtWord: boolean;
  minus: string;
  decimalComma: boolean;
  after: boolean;
  degWord: boolean;
  piWord: boolean;
  bareTrig: boolean;
}

const style: fc.Arbitrary<Style> = fc.record({
  spaces: fc.boolean(),
  implicit: fc.boolean(),
  times: fc.constantFrom('*', '×', '·'),
  sqrtWord: fc.boolean(),
  minus: fc.constantFrom('-', '−'),
  decimalComma: fc.boolean(),
  after: fc.boolean(),
  degWord: fc.boolean(),
  piWord: fc.boolean(),
  bareTrig: fc.boolean(),
});

/** How tightly a printed text binds, loosest first. */
const SUM = 0, PRODUCT = 1, SIGNED = 2, JUXTAPOSITION = 3, ATOM = 4;

/** `t` as `s` writes it, and how tightly it binds; `bareOk`: `sin 30°` may stand unbracketed. */
function print(t: Tree, s: Style, commas: boolean, bareOk: boolean): [string, number] {
  const op = (o: string) => (s.spaces ? ` ${o} ` : o);
  const decimal = (text: string) => (commas && s.decimalComma ? text.replace('.', ',') : text);
  const atLeast = (u: Tree, need: number, bare = false) => {
    const [text, binding] = print(u, s, commas, bare);
    return binding >= need ? text : `(${text})`;
  };
  switch (t.kind) {
    case 'number': {
      const p = 10 ** t.d;
      return [decimal(t.d === 0 ? String(t.m) : `${Math.floor(t.m / p)}.${String(t.m % p).padStart(t.d, '0')}`), ATOM];
    }
    case 'root':
      return [s.sqrtWord ? `sqrt(${t.n})` : `√${t.n}`, ATOM];
    case 'pi':
      return [s.piWord ? 'pi' : 'π', ATOM];
    case 'trig': {
      const name = ['sin', 'cos', 'tan'][t.f];
      const value = decimal(String(t.radians ? t.a / 1000 : t.a / 10)).replace('-', s.minus);
      const unit = t.radians ? ' rad' : s.degWord ? ' deg' : '°';
      return bareOk && s.bareTrig && !t.radians ? [`${name} ${value}${unit}`, SUM] : [`${name}(${value}${unit})`, ATOM];
    }
    case 'unit':
      return ['ijk'[t.u], ATOM];
    case 'sum':
      return [`${atLeast(t.a, SUM, bareOk)}${op(t.minus ? s.minus : '+')}${atLeast(t.b, PRODUCT, bareOk)}`, SUM];
    case 'scale': {
      if (s.implicit && s.after && t.r.kind === 'number') return [`(${print(t.q, s, commas, false)[0]})${print(t.r, s, commas, false)[0]}`, JUXTAPOSITION];
      if (s.implicit) {
        const factor = ['unit', 'root', 'pi', 'trig', 'paren'].includes(t.q.kind) ? print(t.q, s, commas, false)[0] : `(${print(t.q, s, commas, false)[0]})`;
        return [`${atLeast(t.r, JUXTAPOSITION)}${s.spaces ? ' ' : ''}${factor}`, JUXTAPOSITION];
      }
      const [a, b] = s.after ? [t.q, t.r] : [t.r, t.q];
      return [`${atLeast(a, PRODUCT)}${op(s.times)}${atLeast(b, SIGNED)}`, PRODUCT];
    }
    case 'quotient':
      return [`${atLeast(t.q, PRODUCT)}${op('/')}${atLeast(t.d, JUXTAPOSITION)}`, PRODUCT];
    case 'negative':
      return [`${s.minus}${atLeast(t.a, JUXTAPOSITION)}`, SIGNED];
    case 'paren':
      return [`(${print(t.a, s, commas, false)[0]})`, ATOM];
  }
}

describe('expression trees', () => {
  it(`printed as students write them, read back to their value (${RUNS} runs)`, { timeout: 600_000 }, () => {
    fc.assert(
      fc.property(quaternion.filter(fit), style, (tree, s) => {
        const [want, size] = evaluate(tree);
        // Decimal commas only where a comma separates nothing: with i, j or k in the text.
        const units = hasUnit(tree);
        const text = print(tree, s, units, true)[0];
        const got: Q = units ? read(text) : [parseNumber(text), 0, 0, 0];
        expectClose(got, want, 1e-12 * Math.max(size, 1e-300), text);
      }),
      { numRuns: RUNS, seed: SEED },
    );
  });

  it(`real ones read back as numbers (${RUNS} runs)`, { timeout: 600_000 }, () => {
    fc.assert(
      fc.property(real.filter(fit), style, (tree, s) => {
        const [want, size] = evaluate(tree);
        const text = print(tree, s, true, true)[0];
        expectClose([parseNumber(text), 0, 0, 0], want, 1e-12 * Math.max(size, 1e-300), text);
      }),
      { numRuns: RUNS, seed: SEED },
    );
  });
});
