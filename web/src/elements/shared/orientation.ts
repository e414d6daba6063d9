// The orientation attributes of <quatlab-slerp> (from, to) and <quatlab-hypersphere> (from,
// to, by): an orientation written three ways.
import { type EulerFrame, type EulerOrder, QuatError, Quaternion, parseAngle, parseQuaternion, parseVector } from '../../index.js';

// Linear in the text's length, on trimmed text: each [^]* is followed by a fixed word, so
// backtracking tries each place once. (Lazy groups beside \s+ and \s*$ were quadratic on
// long runs of spaces.)
const AXIS_ANGLE = /^axis\s([^]*)\sangle\s([^]*)$/i;
const EULER = /^euler\s([^]*)$/i;
const ORDER = /^[XYZ]{3}$/i;

/**
 * Reads an orientation:
 * - a quaternion as {@link parseQuaternion} reads it: `"w x y z"` (display order,
 *   `"0.7071 0 0.7071 0"`), `"w + xi + yj + zk"` or `"(s, [x, y, z])"`; need not be unit;
 * - axis and angle: `"axis 0 0 1 angle 90deg"` (any non-zero axis; an angle without a unit
 *   is in radians);
 * - Euler angles: `"euler 90deg 0 45deg"`, optionally followed by the order (`XYZ`, the
 *   default, … `ZYZ`) and the frame (`intrinsic`, the default, or `extrinsic`):
 *   `"euler 30deg 20deg 10deg ZYX extrinsic"`. Angles are separated by spaces or commas,
 *   so an angle has no space inside (`90deg`, not `90 deg`).
 *
 * @returns the quaternion as written (not normalized).
 * @throws QuatError `PARSE` for unreadable text; `ZERO_AXIS`, `ZERO_QUATERNION`, `NOT_FINITE`.
 */
export function parseOrientation(text: string): Quaternion {
  const trimmed = text.trim();
  const [, axis, angle] = AXIS_ANGLE.exec(trimmed) ?? [];
  if (axis?.trim() && angle?.trim()) return Quaternion.fromAxisAngle(parseVector(axis.trim()), parseAngle(angle.trim()).radians);
  const euler = EULER.exec(trimmed)?.[1].trim();
  if (euler) {
    const words = euler.split(/[\s,]+/);
    let frame: EulerFrame = 'intrinsic';
    let order: EulerOrder = 'XYZ';
    const last = words[words.length - 1].toLowerCase();
    if (last === 'intrinsic' || last === 'extrinsic') {
      frame = last;
      words.pop();
    }
    if (words.length && ORDER.test(words[words.length - 1])) order = words.pop()!.toUpperCase() as EulerOrder;
    if (words.length !== 3) {
      throw new QuatError('PARSE', `Euler angles are three angles, then an optional order (XYZ … ZYZ) and frame; found ${words.length} angles`);
    }
    const [a, b, c] = words.map((w) => parseAngle(w).radians);
    return Quaternion.fromEuler([a, b, c], order, frame);
  }
  if (/^\s*(axis|angle)\b/i.test(text)) throw new QuatError('PARSE', 'axis–angle is written "axis x y z angle θ", e.g. "axis 0 0 1 angle 90deg"');
  const q = parseQuaternion(text);
  q.normalize(); // throws ZERO_QUATERNION: 0 is no rotation
  return q;
}
