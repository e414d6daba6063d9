// Numbers, signs, vectors, matrices and quaternions, each as TeX and as plain text: the one
// place that writes them, for the derivation steps, the exercises' solutions, hints and
// previews, the print summaries and the readouts. Plain text carries the minus sign U+2212;
// TeX the ASCII '-' (which TeX sets as a minus). No sentences here: the words are the callers'.

/** Writes one number (as TeX or as plain text, as the function says). */
export type NumberWriter = (x: number) => string;

/** A quaternion as its four components. */
interface Wxyz {
  readonly w: number;
  readonly x: number;
  readonly y: number;
  readonly z: number;
}

// ---------------------------------------------------------------------------------------
// Signs

/** The minus sign of plain text, U+2212 (not the hyphen '-'). */
export const MINUS = '−';

/** ASCII '-' as the minus sign U+2212 (for text a formatter wrote with '-'). */
export function minus(s: string): string {
  return s.replace(/-/g, MINUS);
}

/** '−' for a negative x, else '' (the sign of a symbol: −x, −n). */
export function signText(x: number): string {
  return x < 0 ? MINUS : '';
}

/** x with its sign always written, '+' or '−', then its size as `number` writes it: "+90", "−45". */
export function signedText(x: number, number: NumberWriter = decimal): string {
  return `${x < 0 ? MINUS : '+'}${number(Math.abs(x))}`;
}

// ---------------------------------------------------------------------------------------
// Numbers in decimals

/** x to `digits` decimals, trailing zeros dropped, −0 as 0; ASCII '-' (for TeX). */
export function rounded(x: number, digits: number): string {
  const s = x.toFixed(digits).replace(/(\.\d*?)0+$/, '$1').replace(/\.$/, '');
  return s === '-0' ? '0' : s;
}

/** {@link rounded} as plain text (minus sign U+2212). */
export function roundedText(x: number, digits: number): string {
  return minus(rounded(x, digits));
}

/** x to exactly `digits` decimals, as a table column shows them ("0.5000", "−1.2500"); what rounds to 0 has no sign. */
export function fixedText(x: number, digits: number): string {
  const s = x.toFixed(digits);
  return minus(/^-0(\.0*)?$/.test(s) ? s.slice(1) : s);
}

/** 4 decimals, no trailing zeros (one argument: it is passed to map). */
export function decimal(x: number): string {
  return rounded(x, 4);
}

/** 4 decimals, no trailing zeros, with a real minus sign (U+2212): numbers a student reads. */
export function decimalText(x: number): string {
  return minus(decimal(x));
}

/**
 * x to at most `decimals` decimals in its shortest form (no float noise, −0 as 0): what a box
 * holds, so that it reads back as shown; ASCII '-'.
 */
export function shortest(x: number, decimals = 4): string {
  const s = String(Number(x.toFixed(decimals)));
  return s === '-0' ? '0' : s;
}

/** {@link shortest} as plain text (minus sign U+2212). */
export function shortestText(x: number, decimals = 4): string {
  return minus(shortest(x, decimals));
}

/** x to `digits` significant digits in its shortest form (1.0000002 to 8: "1.0000002", 2 to 8: "2"); ASCII '-'. */
export function significant(x: number, digits: number): string {
  return String(Number(x.toPrecision(digits)));
}

/** {@link significant} as plain text (minus sign U+2212), for norms that are nearly 1. */
export function significantText(x: number, digits: number): string {
  return minus(significant(x, digits));
}

/** A number in scientific notation as TeX, for residues like 2.2·10⁻¹⁶. */
export function scientificTex(x: number): string {
  if (x === 0) return '0';
  const [m, e] = x.toExponential(1).split('e');
  return `${m}\\times 10^{${Number(e)}}`;
}

/**
 * An angle in degrees, without the ° sign: to one decimal, two below 1° (and two significant
 * digits below 0.01°), trailing zeros dropped: "243", "161.7", "0.25", "−90".
 */
export function degreesText(degrees: number): string {
  return degreesWith(degrees, MINUS);
}

/** {@link degreesText} for TeX (ASCII '-'). */
export function degreesTex(degrees: number): string {
  return degreesWith(degrees, '-');
}

function degreesWith(degrees: number, sign: string): string {
  if (!Number.isFinite(degrees)) return String(degrees);
  const a = Math.abs(degrees);
  const s = a >= 0.995 ? a.toFixed(1) : a >= 0.00995 ? a.toFixed(2) : a === 0 ? '0' : a.toPrecision(2);
  const shown = s.includes('e') ? s : s.replace(/(\.\d*?)0+$/, '$1').replace(/\.$/, '');
  return shown === '0' || degrees >= 0 ? shown : `${sign}${shown}`;
}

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

/** A number as TeX: exact when it is a nice one (\tfrac{\sqrt{2}}{2}), else 4 decimals. */
export function numberTex(x: number): string {
  const e = exact(x);
  if (!e) return decimal(x);
  if (e.num === 0) return '0';
  const top = e.root === 1 ? `${e.num}` : `${e.num === 1 ? '' : e.num}\\sqrt{${e.root}}`;
  const body = e.den === 1 ? top : `\\tfrac{${top}}{${e.den}}`;
  return `${e.sign < 0 ? '-' : ''}${body}`;
}

/** A number as plain text: exact when nice (√2/2), else 4 decimals; the minus sign U+2212. */
export function numberText(x: number): string {
  const e = exact(x);
  if (!e) return decimalText(x);
  if (e.num === 0) return '0';
  const top = e.root === 1 ? `${e.num}` : `${e.num === 1 ? '' : e.num}√${e.root}`;
  return `${signText(e.sign)}${e.den === 1 ? top : `${top}/${e.den}`}`;
}

/** x·π as TeX when x is a small fraction (\tfrac{2\pi}{3}), else undefined. */
export function piTex(x: number): string | undefined {
  const e = exact(x);
  if (!e || e.root !== 1) return undefined;
  if (e.num === 0) return '0';
  const top = e.num === 1 ? '\\pi' : `${e.num}\\pi`;
  return `${e.sign < 0 ? '-' : ''}${e.den === 1 ? top : `\\tfrac{${top}}{${e.den}}`}`;
}

/** x·π as plain text when x is a small fraction (π/3, 2π/3), else undefined. */
export function piText(x: number): string | undefined {
  const e = exact(x);
  if (!e || e.root !== 1 || e.num === 0) return undefined;
  const top = e.num === 1 ? 'π' : `${e.num}π`;
  return `${signText(e.sign)}${e.den === 1 ? top : `${top}/${e.den}`}`;
}

// ---------------------------------------------------------------------------------------
// Vectors

/**
 * (x, y, z) as TeX, each number written by `number` (exact where nice by default), in
 * parentheses that grow with what they hold (`\left(…\right)`, for fractions) or, `sized`
 * false, plain ones.
 */
export function vectorTex(v: readonly number[], number: NumberWriter = numberTex, sized = true): string {
  const inside = v.map((x) => number(x)).join(',\\ ');
  return sized ? `\\left(${inside}\\right)` : `(${inside})`;
}

/** (x, y, z) as plain text, each number written by `number` (exact where nice by default). */
export function vectorText(v: readonly number[], number: NumberWriter = numberText): string {
  return `(${v.map((x) => minus(number(x))).join(', ')})`;
}

// ---------------------------------------------------------------------------------------
// Matrices

/** Rows of numbers as a TeX matrix in parentheses: the one matrix writer (a column is rows of one). */
export function matrixRowsTex(rows: readonly (readonly number[])[], number: NumberWriter = numberTex): string {
  return `\\begin{pmatrix}${rows.map((row) => row.map((x) => number(x)).join(' & ')).join('\\\\')}\\end{pmatrix}`;
}

/** A row-major size×size matrix as TeX. */
export function matrixTex(m: readonly number[], size = 3, number: NumberWriter = numberTex): string {
  return matrixRowsTex(rowsOf(m, size), number);
}

/** A column vector as TeX. */
export function columnTex(v: readonly number[], number: NumberWriter = numberTex): string {
  return matrixRowsTex(v.map((x) => [x]), number);
}

/** A row-major size×size matrix as plain text, one line: rows apart by " ; ", numbers by two spaces. */
export function matrixText(m: readonly number[], size = 3, number: NumberWriter = decimalText): string {
  return rowsOf(m, size).map((row) => row.map((x) => minus(number(x))).join('  ')).join(' ; ');
}

function rowsOf(m: readonly number[], size: number): number[][] {
  const rows = [];
  for (let r = 0; r < size; r++) rows.push(m.slice(r * size, r * size + size));
  return rows;
}

// ---------------------------------------------------------------------------------------
// Quaternions

/**
 * w + xi + yj + zk as TeX, each number written by `number` (exact where possible by default):
 * zero terms left out, a coefficient 1 not written. The one quaternion writer of the TeX shown.
 */
export function quaternionTex(q: readonly number[], number: NumberWriter = numberTex): string {
  return hamilton(q, number, '-', false);
}

/**
 * w + xi + yj + zk as plain text, each number written by `number` (exact where possible by
 * default): zero terms left out, a coefficient 1 not written ("i", not "1i"), the minus sign
 * U+2212 between terms ("0.3827 − 0.9239k", never "+ -"), and a space before the unit only
 * after a fraction or a root ("√2/2 − √2/2 i"). The one plain-text quaternion writer.
 */
export function quaternionText(q: readonly number[], number: NumberWriter = numberText): string {
  return hamilton(q, (x) => minus(number(x)), MINUS, true);
}

/** The Hamilton form, with `sign` as the minus; `spaced`: a space before a unit after a fraction or root. */
function hamilton(q: readonly number[], number: NumberWriter, sign: string, spaced: boolean): string {
  const terms: string[] = [];
  ['', 'i', 'j', 'k'].forEach((unit, k) => {
    const t = number(q[k]);
    if (t === '0') return;
    const negative = t.startsWith(sign);
    const magnitude = negative ? t.slice(sign.length) : t;
    const coefficient = unit && magnitude === '1' ? '' : spaced && unit && /[/√]/.test(magnitude) ? `${magnitude} ` : magnitude;
    terms.push(`${terms.length === 0 ? (negative ? sign : '') : negative ? ` ${sign} ` : ' + '}${coefficient}${unit}`);
  });
  return terms.length ? terms.join('') : '0';
}

/** (s, (x, y, z)) as TeX: the scalar-vector notation. */
export function scalarVectorTex(q: Wxyz, number: NumberWriter = numberTex): string {
  return `\\left(${number(q.w)},\\ ${vectorTex([q.x, q.y, q.z], number, false)}\\right)`;
}

// ---------------------------------------------------------------------------------------
// Numbers at a fixed precision, for the derivations the elements show.

/** How quaternions are written: w + xi + yj + zk, or (s, v). */
export type Notation = 'hamilton' | 'scalar-vector';

/** Writes numbers at a fixed number of decimals, and vectors, matrices and quaternions of them, as TeX and as text. */
export class Numbers {
  constructor(readonly precision: number, readonly notation: Notation) {}

  /** A number with at most `precision` decimals, trailing zeros dropped; −0 shows as 0 (TeX). */
  num(x: number): string {
    if (!Number.isFinite(x)) return String(x);
    return rounded(x, this.precision);
  }

  /** {@link num} as plain text (minus sign U+2212). */
  numText(x: number): string {
    return minus(this.num(x));
  }

  /** A number in scientific notation, for residues like 2.2·10⁻¹⁶. */
  small(x: number): string {
    return scientificTex(x);
  }

  /** (x, y, z). */
  vec(v: readonly number[]): string {
    return vectorTex(v, (c) => this.num(c), false);
  }

  /** (x, y, z) as plain text. */
  vecText(v: readonly number[]): string {
    return vectorText(v, (c) => this.numText(c));
  }

  /** A quaternion in the chosen notation. */
  quat(q: Wxyz): string {
    if (this.notation === 'scalar-vector') return scalarVectorTex(q, (x) => this.num(x));
    return quaternionTex([q.w, q.x, q.y, q.z], (x) => this.num(x));
  }

  /** A quaternion as plain text, w + xi + yj + zk. */
  quatText(q: Wxyz): string {
    return quaternionText([q.w, q.x, q.y, q.z], (x) => this.numText(x));
  }

  /** A column vector. */
  column(v: readonly number[]): string {
    return columnTex(v, (c) => this.num(c));
  }

  /** A 4×4 matrix given column-major, shown row by row (as printed in texts). */
  matrix(m: readonly number[]): string {
    const rows = [0, 1, 2, 3].map((r) => [0, 1, 2, 3].map((c) => m[c * 4 + r]));
    return matrixRowsTex(rows, (x) => this.num(x));
  }
}

/** Numbers shown exactly where they are nice (√2/2, ½), as the exercises' worked solutions write them. */
export class ExactNumbers extends Numbers {
  constructor() {
    super(6, 'hamilton');
  }

  override num(x: number): string {
    return numberTex(x);
  }

  override numText(x: number): string {
    return numberText(x);
  }
}
