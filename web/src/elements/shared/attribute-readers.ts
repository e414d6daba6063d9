// The readers of element attributes (see declared-attributes.ts): each reads a written value
// through the core's parsers (web/src/core) or throws a QuatError whose message follows
// `name="value": ` in the alert. An element's own reader is a function of the same kind.
import { QuatError, Quaternion, parseAngle, parseNumber, parseQuaternion, parseVector, toDegrees, type AngleUnit } from '../../index.js';
export { parseOrientation as orientation } from './orientation.js';

type V3 = [number, number, number];

/** `a`, `a or b`, `a, b or c`. */
const orWords = (words: readonly string[]) => (words.length < 2 ? words.join('') : `${words.slice(0, -1).join(', ')} or ${words.at(-1)}`);

/** Three numbers (`"1 0 0"`). */
export const vector = (text: string): V3 => parseVector(text);

/** An axis: three numbers, not all zero (the core refuses a zero axis). */
export function axis(text: string): V3 {
  const v = parseVector(text);
  Quaternion.fromAxisAngle(v, 0);
  return v;
}

/** An angle read: its radians, the unit to show it in, and whether a unit was written. */
export interface AngleRead {
  radians: number;
  unit: AngleUnit;
  unitWritten: boolean;
}

/** An angle with a unit (`"90deg"`, `"π/2"`; no unit: radians), small enough to be shown in degrees too. */
export function angle(text: string): AngleRead {
  const read = parseAngle(text);
  toDegrees(read.radians); // NOT_FINITE past ~3e306 rad
  return read;
}

/** A quaternion as written (not normalized), not zero (the core refuses to normalize it). */
export function quaternion(text: string): Quaternion {
  const q = parseQuaternion(text);
  q.normalize();
  return q;
}

/** How far along: a number in [0, 1]. */
export function unitInterval(text: string): number {
  const u = parseNumber(text);
  if (!(u >= 0 && u <= 1)) throw new QuatError('OUT_OF_RANGE', 'u must be in the closed interval [0, 1]');
  return u;
}

/** One of `words`, exactly (`expected "a", "b" or "c"` otherwise). */
export function oneOf<const W extends string>(...words: W[]): (text: string) => W {
  return (text) => {
    if (!(words as string[]).includes(text)) throw new QuatError('INVALID_ARGUMENT', `expected ${orWords(words.map((w) => `"${w}"`))}`);
    return text as W;
  };
}

/** A switch written as the attribute alone (`compare`) or with its one word (`compare="nlerp"`): true. */
export function switchOf(word: string): (text: string) => boolean {
  return (text) => {
    if (text !== word && text !== '') throw new QuatError('INVALID_ARGUMENT', `expected "${word}"`);
    return true;
  };
}

/** A boolean attribute: present (whatever its value) is true. */
export const flag = (): boolean => true;

/** The text as written. */
export const text = (written: string): string => written;

/** A whole number from `min` to `max`, in digits (`expected a whole number of <what> from min to max`). */
export function wholeNumber(min: number, max: number, what: string): (text: string) => number {
  return (text) => {
    const n = /^\s*\d{1,15}\s*$/.test(text) ? Number(text) : NaN;
    if (!(n >= min && n <= max)) throw new QuatError('OUT_OF_RANGE', `expected a whole number of ${what} from ${min} to ${max}`);
    return n;
  };
}

/** A duration: `"4s"`, `"2500ms"` or a number of seconds; 0.1 s to 10 min, in milliseconds. Linear time. */
export function duration(text: string): number {
  const t = text.trim();
  const unit = t.endsWith('ms') ? 'ms' : t.endsWith('s') ? 's' : '';
  const number = t.slice(0, t.length - unit.length).trimEnd();
  // No nested or adjacent repeats over the same digits (as [0-9]*\.?[0-9]+ had): linear.
  if (!/^(?:\d*\.)?\d+$/.test(number)) throw new QuatError('PARSE', 'expected a time such as "4s" or "2500ms"');
  const ms = Number(number) * (unit === 'ms' ? 1 : 1000);
  if (!(ms >= 100 && ms <= 600_000)) throw new QuatError('OUT_OF_RANGE', 'the duration must be from 0.1 s to 10 min');
  return ms;
}
