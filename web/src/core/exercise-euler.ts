// The Euler exercises' own words and TeX (euler-to-quaternion, quaternion-to-euler): the
// sequence given as its index in the core's order table and its frame, the angles, and the
// readings each mistake is.
import type { EulerFrame, EulerOrder } from './conventions.js';

/** The core's EulerOrder::ALL, in its order (the given `sequence` holds an index into it). */
export const EULER_ORDER_TABLE: readonly EulerOrder[] = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX', 'XYX', 'XZX', 'YXY', 'YZY', 'ZXZ', 'ZYZ'];

/** The order and frame of a given `sequence` ([index, 0 intrinsic | 1 extrinsic]). */
export function eulerSequence(values: readonly number[]): { order: EulerOrder; frame: EulerFrame } {
  return { order: EULER_ORDER_TABLE[values[0]] ?? 'XYZ', frame: values[1] === 1 ? 'extrinsic' : 'intrinsic' };
}

const PRIMES = ['', "'", "''"];

/** x-y′-z″ (intrinsic: the turning axes, primed) or X-Y-Z (extrinsic: the fixed axes), as TeX. */
export function sequenceTex(order: EulerOrder, frame: EulerFrame): string {
  const axes = [...order].map((a, k) => (frame === 'intrinsic' ? `${a.toLowerCase()}${PRIMES[k]}` : a));
  return `\\text{${frame} } ${axes.join('\\text{-}')}`;
}

/** The given sequence as TeX: `\text{intrinsic } x-y′-z″`. */
export function sequenceGivenTex(values: readonly number[]): string {
  const { order, frame } = eulerSequence(values);
  return sequenceTex(order, frame);
}

/** The given angles ([a, b, c radians, a, b, c degrees]) as TeX: `(a, b, c) = (30°, 45°, 60°)`. */
export function anglesGivenTex(values: readonly number[]): string {
  const degrees = values.slice(3, 6).map((d) => `${d < 0 ? '-' : ''}${Math.abs(d)}^\\circ`);
  return `(a, b, c) = (${degrees.join(',\\ ')})`;
}

/** Words of the Euler mistakes (by code) and remarks. */
export const EULER_MESSAGES = {
  'intrinsic-for-extrinsic': 'Your answer reads the angles in the other frame: intrinsic turns about the body\'s own axes as they move (x, then the new y′, then the newer z″), extrinsic about the fixed world axes. The same letters give different rotations: intrinsic x-y′-z″(a, b, c) is extrinsic Z-Y-X(c, b, a). SciPy writes intrinsic in upper case (\'XYZ\') and extrinsic in lower case (\'xyz\').',
  'reversed-axis-order': 'Your answer reads the sequence backwards (ZYX for XYZ) with the angles where they were: the first angle turns about the first letter of the sequence. For an intrinsic sequence ABC, q = q_A(a) q_B(b) q_C(c); for an extrinsic one, q = q_C(c) q_B(b) q_A(a).',
  'angle-order': 'Your answer takes the angles in x, y, z order, as three.js\'s Euler(x, y, z, order) does, instead of in the order of the sequence: here the first angle belongs to the first axis of the sequence, the second to the second, the third to the third.',
  'gimbal-lock': 'Right: this rotation is at gimbal lock (the middle angle is ±90°, or 0° or 180° for a proper Euler order), where the first and third axes coincide, so only the sum or the difference of the first and third angles is determined: any split of it gives the same rotation. A quaternion has no such point.',
  'other-angles': 'Right: the other set of angles of the same rotation (a + 180°, 180° − b, c + 180° for a Tait–Bryan order; a + 180°, −b, c + 180° for a proper one). The usual one keeps the middle angle within ±90° (Tait–Bryan) or 0° to 180° (proper).',
} as const;
