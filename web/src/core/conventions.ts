// The units, component orders, Euler sequences and frames the API names, and the readers of
// those arguments (apart from quaternion.ts, which is the class).
import { describe, num } from './args.js';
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
    if (options === 'deg' || options === 'rad') {
      throw new QuatError('INVALID_ARGUMENT', `the third argument is the frame or { frame, unit }: pass { unit: '${options}' } for ${options === 'deg' ? 'degrees' : 'radians'}`);
    }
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

/** A seed for an unseeded {@link Quaternion.random}. */
export function freshSeed(): number {
  const c = (globalThis as { crypto?: { getRandomValues?(a: Uint32Array): Uint32Array } }).crypto;
  if (typeof c?.getRandomValues === 'function') return c.getRandomValues(new Uint32Array(1))[0];
  return Math.floor(Math.random() * 2 ** 32);
}
