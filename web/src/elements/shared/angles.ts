// Angles for students: degrees (as the core's toDegrees gives them) to at most one decimal,
// two below 1° (and two significant digits below 0.01°), trailing zeros dropped.
import { toDegrees } from '../../index.js';

/**
 * An angle in degrees as text, without the ° sign: `"243"`, `"161.7"`, `"0.25"`, `"−90"`.
 * @param degrees - the angle, in degrees.
 * @param minus - the minus sign: `'−'` for text (default), `'-'` for TeX.
 */
export function degreesText(degrees: number, minus = '−'): string {
  if (!Number.isFinite(degrees)) return String(degrees);
  const a = Math.abs(degrees);
  const s = a >= 0.995 ? a.toFixed(1) : a >= 0.00995 ? a.toFixed(2) : a === 0 ? '0' : a.toPrecision(2);
  const shown = s.includes('e') ? s : s.replace(/(\.\d*?)0+$/, '$1').replace(/\.$/, '');
  return shown === '0' || degrees >= 0 ? shown : `${minus}${shown}`;
}

/** A turn: the angle (radians) and the axis, as given or as the core's toAxisAngle gives it. */
export interface Given {
  angle: number;
  axis: readonly number[];
}

/**
 * A turn in words, for view descriptions: the angle and axis it was given as (or travelled)
 * and, when that is not its shortest form (the core's toAxisAngle, 0 to 180°), the same turn
 * that way: "243° about (0, 0, 1), the same as 117° about (0, 0, −1)".
 * @param shortest - the core's toAxisAngle of the turn.
 * @param given - the angle and axis the element was given (none: say the shortest only).
 * @param vector - how an axis is written, e.g. "(0, 0, −1)".
 */
export function turnWords(shortest: Given, given: Given | undefined, vector: (v: readonly number[]) => string): string {
  const words = (t: Given) => `${degreesText(toDegrees(t.angle))}° about ${vector(t.axis)}`;
  const short = degreesText(toDegrees(shortest.angle)) === '0' ? 'no turn at all' : words(shortest);
  if (!given || words(given) === short) return short;
  return `${words(given)}, the same as ${short}`;
}
