// The units, component orders, Euler sequences and frames the API names, and the readers of
// those arguments (apart from quaternion.ts, which is the class).
import { describe, num, vector3 } from './args.js';
import { QuatError } from './errors.js';
import { core } from './wasm.js';

/** A 3D vector `[x, y, z]`. */
export type Vec3 = readonly [number, number, number];

/** An angle unit: radians (the default everywhere) or degrees. */
export type AngleUnit = 'rad' | 'deg';

/** The 12 Euler axis sequences: 6 Tait–Bryan ('XYZ' …) and 6 proper Euler ('XYX' …). */
export type EulerOrder =
  | 'XYZ' | 'XZY' | 'YXZ' | 'YZX' | 'ZXY' | 'ZYX'
  | 'XYX' | 'XZX' | 'YXY' | 'YZY' | 'ZXZ' | 'ZYZ';

/**
 * Intrinsic: about the moving body axes (three.js `Euler` semantics); extrinsic: about the
 * fixed world axes.
 */
export type EulerFrame = 'intrinsic' | 'extrinsic';

/** Component order of a flat array: display order (w first) or storage order (w last). */
export type ComponentOrder = 'wxyz' | 'xyzw';

/** Tolerance of `Quaternion.isUnit` and `Quaternion.sameRotation` by default. */
export const DEFAULT_TOLERANCE = 1e-9;

/** Checks a `[x, y, z]` argument's shape; the core checks the values. */
export function vec3(name: string, v: Vec3): Vec3 {
  if (!Array.isArray(v) || v.length !== 3 || typeof v[0] !== 'number' || typeof v[1] !== 'number' || typeof v[2] !== 'number') {
    throw new QuatError('INVALID_ARGUMENT', `${name} must be an array of three numbers [x, y, z], got ${describe(v)}`);
  }
  return v;
}

/** Checks that an Euler order and frame are strings (the core checks the names). */
export function eulerNames(order: unknown, frame: unknown): void {
  core();
  for (const [what, value] of [['Euler order', order], ['Euler frame', frame]] as const) {
    if (typeof value !== 'string') throw new QuatError('INVALID_ARGUMENT', `${what} must be a string, got ${describe(value)}`);
  }
}

/** Converts an angle to radians. */
export function toRadians(angle: number, unit: AngleUnit): number {
  num('angle', angle);
  if (unit === 'rad') return angle;
  if (unit === 'deg') return (angle * Math.PI) / 180;
  throw new QuatError('INVALID_ARGUMENT', `angle unit must be 'rad' or 'deg', got ${describe(unit)}`);
}

/**
 * Converts radians to degrees (what people read; every trigonometric function takes radians).
 * @throws QuatError `NOT_FINITE` for NaN, ±∞ or an angle whose degrees overflow (beyond ~3e306 rad).
 */
export function toDegrees(radians: number): number {
  const degrees = (num('radians', radians) * 180) / Math.PI;
  if (!Number.isFinite(degrees)) throw new QuatError('NOT_FINITE', `radians ${radians}: not a finite number of degrees`);
  return degrees;
}

/** Options of {@link Quaternion.fromEuler} and {@link Quaternion.toEuler}, by name. */
export interface EulerOptions {
  /** 'intrinsic' (default) or 'extrinsic'. */
  frame?: EulerFrame;
  /** The unit of the angles: 'rad' (default) or 'deg'. */
  unit?: AngleUnit;
}

/** The frame and unit of an Euler call's last argument: a frame name or {@link EulerOptions}. */
export function eulerOptions(options: unknown): { frame: unknown; unit: AngleUnit } {
  if (typeof options === 'string') {
    // A unit alone ('deg', 'rad') cannot be a frame's name: it is the unit, in the default frame.
    if (options === 'deg' || options === 'rad') return { frame: 'intrinsic', unit: options };
    return { frame: options, unit: 'rad' };
  }
  if (typeof options !== 'object' || options === null || Array.isArray(options)) {
    throw new QuatError('INVALID_ARGUMENT', `Euler options must be a frame name or { frame, unit }, got ${describe(options)}`);
  }
  const own = (key: string): unknown => (Object.hasOwn(options, key) ? (options as Record<string, unknown>)[key] : undefined);
  const frame = own('frame') ?? 'intrinsic';
  const unit = own('unit') ?? 'rad';
  if (unit !== 'rad' && unit !== 'deg') throw new QuatError('INVALID_ARGUMENT', `angle unit must be 'rad' or 'deg', got ${describe(unit)}`);
  return { frame, unit };
}

/** Euler angles as an object with an angle per axis name: a `THREE.Euler` (its order too), or any `{ x, y, z }`. */
export interface EulerAnglesByAxis {
  readonly x: number;
  readonly y: number;
  readonly z: number;
  /** The axis sequence (a `THREE.Euler` has one): used when no order is passed. */
  readonly order?: string;
}

/**
 * The three angles of an Euler call in the order's sequence, and the order: an array (or any
 * ArrayLike) is in sequence order already; an object is read by axis name (a `THREE.Euler`
 * (x, y, z, 'ZYX') is [z, y, x] in its order), which a proper Euler order (Z X Z: an axis
 * twice) cannot be. An object's own `order` applies when none is passed, and must agree with one
 * that is.
 */
export function eulerAngles(angles: unknown, order: unknown): { angles: readonly [number, number, number]; order: unknown } {
  let byAxis: { x: unknown; y: unknown; z: unknown; order: unknown } | undefined;
  try {
    // Not an ArrayLike, nor a quaternion (its w: vector3 below refuses it).
    if (typeof angles === 'object' && angles !== null && typeof (angles as { length?: unknown }).length !== 'number') {
      const o = angles as Record<string, unknown>;
      if (o.w === undefined) byAxis = { x: o.x, y: o.y, z: o.z, order: o.order };
    }
  } catch {
    byAxis = undefined; // a throwing getter: vector3 below names the argument
  }
  if (!byAxis) return { angles: vector3('Euler angles', angles), order: order ?? 'XYZ' };
  const own = typeof byAxis.order === 'string' ? byAxis.order : undefined;
  if (order !== undefined && own !== undefined && order !== own) {
    throw new QuatError('INVALID_ARGUMENT', `the Euler angles' own order ${describe(own)} is not the order passed, ${describe(order)}: pass one of them`);
  }
  const sequence = order ?? own ?? 'XYZ';
  const xyz = vector3('Euler angles', byAxis);
  if (typeof sequence !== 'string' || !/^[XYZ]{3}$/.test(sequence) || new Set(sequence).size !== 3) {
    // Not a Tait–Bryan order: the core's check names an unknown one; a proper Euler one repeats an axis.
    if (typeof sequence === 'string' && /^[XYZ]{3}$/.test(sequence)) {
      throw new QuatError('INVALID_ARGUMENT', `Euler angles by axis name ({ x, y, z }) cannot give the order ${sequence}, which turns about an axis twice: pass [a, b, c] in sequence order`);
    }
    return { angles: xyz, order: sequence };
  }
  const index = { X: 0, Y: 1, Z: 2 } as const;
  const [a, b, c] = [...sequence].map((axis) => xyz[index[axis as 'X' | 'Y' | 'Z']]);
  return { angles: [a, b, c], order: sequence };
}

/** A seed for an unseeded {@link Quaternion.random}. */
export function freshSeed(): number {
  const c = (globalThis as { crypto?: { getRandomValues?(a: Uint32Array): Uint32Array } }).crypto;
  if (typeof c?.getRandomValues === 'function') return c.getRandomValues(new Uint32Array(1))[0];
  return Math.floor(Math.random() * 2 ** 32);
}
