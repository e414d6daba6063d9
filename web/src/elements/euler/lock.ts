// Gimbal lock: where it is, what is lost there, and the demonstration that a small turn about
// the lost axis makes the Euler angles jump while the quaternion moves smoothly.
import { type EulerFrame, type EulerOrder, Quaternion, slerp } from '../../index.js';

/** How near the middle angle must be to its singular value for `locked` (1°). */
export const LOCK_WINDOW = Math.PI / 180;

type V3 = [number, number, number];
const AXES: Record<string, V3> = { X: [1, 0, 0], Y: [0, 1, 0], Z: [0, 0, 1] };

export const isProper = (order: EulerOrder) => order[0] === order[2];

/** The order read the other way round with the angles reversed: extrinsic ABC(a, b, c) is intrinsic CBA(c, b, a). */
export function intrinsicReading(order: EulerOrder, frame: EulerFrame, angles: readonly number[]): { order: EulerOrder; angles: V3 } {
  if (frame === 'intrinsic') return { order, angles: [angles[0], angles[1], angles[2]] };
  return { order: [...order].reverse().join('') as EulerOrder, angles: [angles[2], angles[1], angles[0]] };
}

/**
 * How far (radians) the rotation's middle angle is from its nearest singular value (±90° for
 * Tait–Bryan orders, 0° or 180° for proper Euler ones), read from the canonical angles of q:
 * lock is a property of the rotation and the order, whichever angles were written.
 */
export function lockDistance(q: Quaternion, order: EulerOrder, frame: EulerFrame): number {
  const b = q.toEuler(order, frame)[1];
  return isProper(order) ? Math.min(Math.abs(b), Math.abs(Math.PI - b)) : Math.PI / 2 - Math.abs(b);
}

/** The singular value of the middle angle nearest `b` (radians). */
export function nearestLock(order: EulerOrder, b: number): number {
  if (isProper(order)) return Math.cos(b) >= 0 ? 0 : Math.PI;
  return Math.sin(b) >= 0 ? Math.PI / 2 : -Math.PI / 2;
}

const rotate = (q: Quaternion, v: V3): V3 => q.rotate(v) as V3;
const cross = (a: V3, b: V3): V3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];

/**
 * The world axes of the three rings for the intrinsic reading (outer, middle, inner): the
 * outer ring turns about its fixed axis, the middle about its axis as the outer ring carries
 * it, the inner about its axis as both carry it.
 */
export function ringAxes(order: EulerOrder, frame: EulerFrame, angles: readonly number[]): [V3, V3, V3] {
  const i = intrinsicReading(order, frame, angles);
  const [A, B, C] = [...i.order].map((k) => AXES[k]);
  const outer = Quaternion.fromAxisAngle(A, i.angles[0]);
  const middle = outer.mul(Quaternion.fromAxisAngle(B, i.angles[1]));
  return [A, rotate(outer, B), rotate(middle, C)];
}

/** The axis no ring can turn about at lock: perpendicular to the outer and middle rings' axes. */
export function lostAxis(order: EulerOrder, frame: EulerFrame, angles: readonly number[]): V3 {
  const [outer, middle] = ringAxes(order, frame, angles);
  const n = cross(outer, middle);
  const length = Math.hypot(...n);
  return [n[0] / length, n[1] / length, n[2] / length];
}

/** The samples of the demonstration: u, the canonical angles (radians) and q (w, x, y, z) along the path. */
export interface JumpSamples {
  u: number[];
  angles: V3[];
  quaternion: [number, number, number, number][];
  /** The largest change of an angle between two neighbouring samples, and of a component of q (radians, units). */
  largestAngleStep: number;
  largestQuaternionStep: number;
}

/** How far the demonstration turns each way about the lost axis (10°). */
export const DEMO_TURN = (10 * Math.PI) / 180;
export const DEMO_SAMPLES = 81;

/**
 * The demonstration: the locked orientation nearest the angles (the middle angle set to its
 * singular value), turned by −10° … +10° about the lost axis, along slerp between the two
 * ends; the core's toEuler at each sample (the angles jump where the path crosses the lock),
 * and q (which moves smoothly). Returns the ends too.
 */
export function jumpDemonstration(order: EulerOrder, frame: EulerFrame, angles: readonly number[]): JumpSamples & { from: Quaternion; to: Quaternion } {
  const locked: V3 = [angles[0], nearestLock(order, angles[1]), angles[2]];
  const centre = Quaternion.fromEuler(locked, order, frame);
  const axis = lostAxis(order, frame, locked);
  const from = Quaternion.fromAxisAngle(axis, -DEMO_TURN).mul(centre);
  const to = Quaternion.fromAxisAngle(axis, DEMO_TURN).mul(centre);
  const out: JumpSamples = { u: [], angles: [], quaternion: [], largestAngleStep: 0, largestQuaternionStep: 0 };
  for (let k = 0; k < DEMO_SAMPLES; k++) {
    const u = k / (DEMO_SAMPLES - 1);
    const q = slerp(from, to, u);
    const e = q.toEuler(order, frame) as V3;
    const c: [number, number, number, number] = [q.w, q.x, q.y, q.z];
    if (k > 0) {
      const [pe, pq] = [out.angles[k - 1], out.quaternion[k - 1]];
      // An angle's step the short way round (π and −π are the same angle).
      const step = Math.max(...e.map((a, j) => Math.abs(Math.atan2(Math.sin(a - pe[j]), Math.cos(a - pe[j])))));
      out.largestAngleStep = Math.max(out.largestAngleStep, step);
      out.largestQuaternionStep = Math.max(out.largestQuaternionStep, ...c.map((x, j) => Math.abs(x - pq[j])));
    }
    out.u.push(u);
    out.angles.push(e);
    out.quaternion.push(c);
  }
  return { ...out, from, to };
}
