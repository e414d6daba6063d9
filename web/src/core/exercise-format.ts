// Numbers, quaternions, vectors and matrices as TeX and as plain text, for the exercises'
// prompts, previews, hints, worked solutions and words: exact where the number is nice.
import type { AnswerKind, GivenValue } from './exercise-types.js';
import { anglesGivenTex, sequenceGivenTex } from './exercise-euler.js';

// ---------------------------------------------------------------------------------------
// Exact numbers: the problems use ½, √2/2, √3/2 and the like, shown as such.

const ROOTS = [1, 2, 3, 6];
const DENOMINATORS = [1, 2, 3, 4, 6, 8, 9, 12, 18];

/** x as (sign, numerator, root, denominator) when it is a small multiple of √1, √2, √3 or √6. */
export function exact(x: number): { sign: number; num: number; root: number; den: number } | undefined {
  if (!Number.isFinite(x)) return undefined;
  if (Math.abs(x) < 1e-12) return { sign: 1, num: 0, root: 1, den: 1 };
  for (const root of ROOTS) {
    for (const den of DENOMINATORS) {
      const num = (Math.abs(x) * den) / Math.sqrt(root);
      const n = Math.round(num);
      if (n >= 1 && n <= 48 && Math.abs(num - n) < 1e-9) {
        // √2/2 rather than 1/√2: the root stays on top; the fraction is reduced.
        const g = gcd(n, den);
        return { sign: Math.sign(x), num: n / g, root, den: den / g };
      }
    }
  }
  return undefined;
}

function gcd(a: number, b: number): number {
  return b === 0 ? a : gcd(b, a % b);
}

/** 4 decimals, no trailing zeros (one argument: it is passed to map). */
export function decimal(x: number): string {
  return rounded(x, 4);
}

export function rounded(x: number, digits: number): string {
  const s = x.toFixed(digits).replace(/(\.\d*?)0+$/, '$1').replace(/\.$/, '');
  return s === '-0' ? '0' : s;
}

/** A number as TeX: exact when it is a nice one (\frac{\sqrt 2}{2}), else 4 decimals. */
export function numberTex(x: number): string {
  const e = exact(x);
  if (!e) return decimal(x);
  if (e.num === 0) return '0';
  const top = e.root === 1 ? `${e.num}` : `${e.num === 1 ? '' : e.num}\\sqrt{${e.root}}`;
  const body = e.den === 1 ? top : `\\tfrac{${top}}{${e.den}}`;
  return `${e.sign < 0 ? '-' : ''}${body}`;
}

/** 4 decimals, no trailing zeros, with a real minus sign (U+2212): numbers a student reads. */
export function decimalText(x: number): string {
  return minus(decimal(x));
}

/** ASCII '-' as the minus sign U+2212. */
export function minus(s: string): string {
  return s.replace(/-/g, '−');
}

/** A number as plain text: exact when nice (√2/2), else 4 decimals; the minus sign U+2212. */
export function numberText(x: number): string {
  const e = exact(x);
  if (!e) return decimalText(x);
  if (e.num === 0) return '0';
  const top = e.root === 1 ? `${e.num}` : `${e.num === 1 ? '' : e.num}√${e.root}`;
  return `${e.sign < 0 ? '−' : ''}${e.den === 1 ? top : `${top}/${e.den}`}`;
}

/**
 * w + xi + yj + zk as plain text, each number written by `number` (exact where possible by
 * default): zero terms left out, a coefficient 1 not written ("i", not "1i"), the minus sign
 * U+2212 between terms ("0.3827 − 0.9239k", never "+ -"), and a space before the unit only
 * after a fraction or a root ("√2/2 − √2/2 i"). The one plain-text quaternion writer (hints,
 * worked solutions' notes, previews).
 */
export function quaternionText(q: readonly number[], number: (x: number) => string = numberText): string {
  const terms: string[] = [];
  ['', 'i', 'j', 'k'].forEach((unit, k) => {
    const t = minus(number(q[k]));
    if (t === '0') return;
    const negative = t.startsWith('−');
    const magnitude = negative ? t.slice(1) : t;
    const coefficient = unit && magnitude === '1' ? '' : unit && /[/√]/.test(magnitude) ? `${magnitude} ` : magnitude;
    terms.push(`${terms.length === 0 ? (negative ? '−' : '') : negative ? ' − ' : ' + '}${coefficient}${unit}`);
  });
  return terms.length ? terms.join('') : '0';
}

/** (x, y, z) as plain text, each number written by `number` (exact where nice by default). */
export function vectorText(v: readonly number[], number: (x: number) => string = numberText): string {
  return `(${v.map((x) => minus(number(x))).join(', ')})`;
}

/**
 * w + xi + yj + zk as TeX, each number written by `number` (exact where possible by default):
 * zero terms left out, a coefficient 1 not written. The one quaternion writer of the TeX shown.
 */
export function quaternionTex(q: readonly number[], number: (x: number) => string = numberTex): string {
  const terms: string[] = [];
  ['', 'i', 'j', 'k'].forEach((unit, k) => {
    const t = number(q[k]);
    if (t === '0') return;
    const negative = t.startsWith('-');
    const magnitude = negative ? t.slice(1) : t;
    const coefficient = unit && magnitude === '1' ? '' : magnitude;
    terms.push(`${terms.length === 0 ? (negative ? '-' : '') : negative ? ' - ' : ' + '}${coefficient}${unit}`);
  });
  return terms.length ? terms.join('') : '0';
}

/** (x, y, z) as TeX. */
export function vectorTex(v: readonly number[]): string {
  return `\\left(${v.map(numberTex).join(',\\ ')}\\right)`;
}

/** A row-major matrix as TeX. */
export function matrixTex(m: readonly number[], size = 3): string {
  const rows = [];
  for (let r = 0; r < size; r++) rows.push(m.slice(r * size, r * size + size).map(numberTex).join(' & '));
  return `\\begin{pmatrix}${rows.join('\\\\')}\\end{pmatrix}`;
}

/** An angle as TeX: degrees, or a fraction of π when the exercise shows radians. */
function angleTex(values: readonly number[]): string {
  const [, degrees, inRadians] = values;
  if (!inRadians) return `${degrees}^\\circ`;
  const e = exact(degrees / 180);
  if (!e || e.root !== 1) return decimal(values[0]);
  const sign = e.sign < 0 ? '-' : '';
  if (e.num === 0) return '0';
  const top = e.num === 1 ? '\\pi' : `${e.num}\\pi`;
  return `${sign}${e.den === 1 ? top : `\\tfrac{${top}}{${e.den}}`}`;
}

const SYMBOL: Record<string, string> = {
  axis: '\\mathbf a',
  angle: '\\theta',
  v: '\\mathbf v',
  q: 'q',
  q1: 'q_1',
  q2: 'q_2',
  axis1: '\\mathbf a_1',
  angle1: '\\theta_1',
  axis2: '\\mathbf a_2',
  angle2: '\\theta_2',
  u: 'u',
};

/** One given value as TeX: `\theta = 90^\circ`. */
export function givenTex(g: GivenValue): string {
  const symbol = SYMBOL[g.name] ?? g.name;
  switch (g.kind) {
    case 'axis':
    case 'vector':
      return `${symbol} = ${vectorTex(g.values)}`;
    case 'angle':
      return `${symbol} = ${angleTex(g.values)}`;
    case 'quaternion':
      return `${symbol} = ${quaternionTex(g.values)}`;
    case 'quaternion-xyzw': {
      const [w, x, y, z] = g.values;
      return `${symbol} = [${[x, y, z, w].map(numberTex).join(',\\ ')}]\\ \\text{(x, y, z, w)}`;
    }
    case 'number':
      return `${symbol} = ${numberTex(g.values[0])}`;
    case 'euler-sequence':
      return sequenceGivenTex(g.values);
    case 'euler-angles':
      return anglesGivenTex(g.values);
  }
}

/** x·π as plain text when x is a small fraction (π/3, 2π/3), else undefined. */
export function piText(x: number): string | undefined {
  const e = exact(x);
  if (!e || e.root !== 1 || e.num === 0) return undefined;
  const top = e.num === 1 ? 'π' : `${e.num}π`;
  return `${e.sign < 0 ? '−' : ''}${e.den === 1 ? top : `${top}/${e.den}`}`;
}
/** The values read, in plain text, as the preview shows them (4 decimals). */
export function showValues(answer: AnswerKind, v: number[]): string {
  switch (answer) {
    case 'quaternion':
      return quaternionText(v, decimalText);
    case 'vector':
    case 'axis':
      return vectorText(v, decimalText);
    case 'number':
      return decimalText(v[0]);
    case 'angle': {
      const [radians, written, unit] = v;
      // Degrees to two decimals: what a student reads (the radians keep four).
      const degrees = minus(rounded((radians * 180) / Math.PI, 2));
      if (unit === 1) return `${decimalText(written)}° = ${decimalText(radians)} rad`;
      return `${decimalText(radians)} rad = ${degrees}°${unit === 2 ? ' (no unit: read as radians)' : ''}`;
    }
    case 'matrix': {
      const size = v.length === 16 ? 4 : 3;
      const rows = [];
      for (let r = 0; r < size; r++) rows.push(v.slice(r * size, r * size + size).map(decimalText).join('  '));
      return rows.join(' ; ');
    }
  }
}

