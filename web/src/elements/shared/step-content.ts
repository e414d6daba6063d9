// What every step list is made of, below both the rotation's steps (steps.ts) and the
// half-angle steps (half-angle-steps.ts), which each import it: one rendered step, and the
// aligned rows its TeX is written in.
import type { Numbers } from '../../core/format.js';

/** One rendered step: what it shows, as TeX, and a short note in words. */
export interface StepContent {
  /** The core's step id, or an element's own block id (e.g. `compose`). */
  id: string;
  title: string;
  formula: string;
  substituted: string;
  result: string;
  note?: string;
}

/** Aligned rows, one formula each, so that each fits a narrow column. */
export const rows = (...lines: string[]) => `\\begin{aligned} ${lines.join('\\\\ ')} \\end{aligned}`;

/** Non-zero terms, and characters of their numbers, above which a quaternion gets two rows. */
const LONG_TERMS = 3;
const LONG_CHARACTERS = 16;

/**
 * `left &= q` as aligned rows: one row, unless q is long (three or four non-zero terms whose
 * numbers take more than {@link LONG_CHARACTERS} characters, e.g. 0.7071 + 0.7071i + 0.7071j +
 * 0.7071k: 24 characters), which is split after its i term (w + xi, then + yj + zk) so that a narrow column
 * (320 px) shows it without scrolling. The second row starts with a space (`\quad`), not a
 * hidden "=": the MathML, which screen readers read and copying takes, has no second "=".
 */
export function quatRows(left: string, q: { w: number; x: number; y: number; z: number }, n: Numbers): string[] {
  const one = [`${left} &= ${n.quat(q)}`];
  if (n.notation !== 'hamilton') return one;
  const shown = [q.w, q.x, q.y, q.z].map((c) => n.num(c)).filter((c) => c !== '0');
  if (shown.length < LONG_TERMS || shown.join('').length <= LONG_CHARACTERS) return one;
  const first = n.quat({ w: q.w, x: q.x, y: 0, z: 0 });
  const second = n.quat({ w: 0, x: 0, y: q.y, z: q.z });
  if (first === '0' || second === '0') return one;
  return [`${left} &= ${first}`, `&\\quad ${second.startsWith('-') ? `- ${second.slice(1)}` : `+ ${second}`}`];
}
