import { q_from_euler as rawFromEuler, q_to_euler as rawToEuler } from '../generated/quatlab.js';
import { type Wxyz, describe, num, quat, tolerance as checkTolerance } from './args.js';
import { QuatError } from './errors.js';
import { check, core, coreCall, results } from './wasm.js';

const q_from_euler = coreCall(rawFromEuler);
const q_to_euler = coreCall(rawToEuler);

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

/** Tolerance of {@link Quaternion.isUnit} and {@link Quaternion.sameRotation} by default. */
export const DEFAULT_TOLERANCE = 1e-9;

/** Checks a `[x, y, z]` argument's shape; the core checks the values. */
export function vec3(name: string, v: Vec3): Vec3 {
  if (!Array.isArray(v) || v.length !== 3 || typeof v[0] !== 'number' || typeof v[1] !== 'number' || typeof v[2] !== 'number') {
    throw new QuatError('INVALID_ARGUMENT', `${name} must be an array of three numbers [x, y, z], got ${describe(v)}`);
  }
  return v;
}

/** Rejects a component that is not a number (wasm would quietly turn '1' into 1). */
function components(w: unknown, x: unknown, y: unknown, z: unknown): void {
  if (typeof w !== 'number' || typeof x !== 'number' || typeof y !== 'number' || typeof z !== 'number') {
    throw new QuatError('INVALID_ARGUMENT', `quaternion components must be numbers, got ${describe([w, x, y, z])}`);
  }
}

/** The constructor's refusal of a component that is not a finite number (apart, so that the constructor stays small to inline). */
function notFinite(w: unknown, x: unknown, y: unknown, z: unknown): never {
  components(w, x, y, z);
  throw new QuatError('NOT_FINITE', `quaternion components must be finite, got (${[w, x, y, z].join(', ')})`);
}

/** INVALID_ARGUMENT for a method or getter called on something not made by the Quaternion constructor. */
function foreign(what: string, receiver: unknown): QuatError {
  return new QuatError('INVALID_ARGUMENT', `Quaternion ${what} must be called on a Quaternion (made by its named constructors), got ${describe(receiver, true)}`);
}

/** Checks that an Euler order and frame are strings (the core checks the names). */
function names(order: unknown, frame: unknown): void {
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

/** The quaternion the last core operation wrote. */
export function resultQuaternion(status: number): Quaternion {
  check(status);
  const r = results();
  return new Quaternion(r[0], r[1], r[2], r[3]);
}

/**
 * An immutable quaternion w + xi + yj + zk = (s, v) with s = w, v = (x, y, z). Every
 * computation runs in the wasm core, in f64.
 *
 * Conventions: Hamilton (i² = j² = k² = ijk = −1), right-handed, active rotation of
 * vectors by q p q⁻¹. Angles are radians unless a unit is named. Build one with a named
 * constructor: {@link Quaternion.fromWXYZ}, {@link Quaternion.fromXYZW},
 * {@link Quaternion.fromScalarVector}, {@link Quaternion.fromAxisAngle}, …
 */
export class Quaternion {
  // Private fields behind getters: no script can make a quaternion NaN after the fact
  // (Object.freeze does the same, at 3× the cost of a whole mul). A property redefined on
  // an instance (Object.defineProperty(q, 'w', …)) changes what that script reads, never
  // what quatlab computes: every function reads the private fields
  // ({@link Quaternion.components}). Methods called on anything else throw INVALID_ARGUMENT.
  readonly #w: number;
  readonly #x: number;
  readonly #y: number;
  readonly #z: number;

  /**
   * @internal Use the named constructors. Takes finite numbers only (the core's results).
   */
  constructor(w: number, x: number, y: number, z: number) {
    if (!(Number.isFinite(w) && Number.isFinite(x) && Number.isFinite(y) && Number.isFinite(z))) notFinite(w, x, y, z);
    this.#w = w;
    this.#x = x;
    this.#y = y;
    this.#z = z;
  }

  /** The real (scalar) part s. */
  get w(): number {
    try {
      return this.#w;
    } catch {
      throw foreign('w', this);
    }
  }

  /** The i component. */
  get x(): number {
    try {
      return this.#x;
    } catch {
      throw foreign('x', this);
    }
  }

  /** The j component. */
  get y(): number {
    try {
      return this.#y;
    } catch {
      throw foreign('y', this);
    }
  }

  /** The k component. */
  get z(): number {
    try {
      return this.#z;
    } catch {
      throw foreign('z', this);
    }
  }

  /** `{ w, x, y, z }`, for JSON.stringify (the components are getters, not own properties). */
  toJSON(): { w: number; x: number; y: number; z: number } {
    Quaternion.#check(this, 'toJSON()');
    return { w: this.#w, x: this.#x, y: this.#y, z: this.#z };
  }

  /** @internal Whether `value` was made by this class's constructor (not merely given its prototype). */
  static made(value: unknown): value is Quaternion {
    return typeof value === 'object' && value !== null && #w in value;
  }

  /** Throws INVALID_ARGUMENT unless `q` was made by the constructor (a method's receiver). */
  static #check(q: unknown, what: string): void {
    // `in` throws for a primitive receiver (null, 5): caught with the rest, and cheaper on
    // the hot path than testing typeof first (measured on mul).
    try {
      if (!(#w in (q as object))) throw 0;
    } catch {
      throw foreign(what, q);
    }
  }

  /**
   * @internal The components of a quaternion argument, read once into a new object: a
   * Quaternion's private fields (whatever was redefined on it), or the numbers w, x, y, z of
   * a `{ w, x, y, z }` object; else INVALID_ARGUMENT naming the argument.
   */
  static components(name: string, value: unknown): Wxyz {
    if (Quaternion.made(value)) return { w: value.#w, x: value.#x, y: value.#y, z: value.#z };
    return quat(name, value);
  }

  /** The quaternion argument `other`: a Quaternion, or { w, x, y, z } numbers made one. */
  static #of(other: unknown): Quaternion {
    return Quaternion.made(other) ? other : Quaternion.#coerce(other);
  }

  static #coerce(other: unknown): Quaternion {
    const q = quat('other', other);
    return new Quaternion(q.w, q.x, q.y, q.z);
  }

  /**
   * w + xi + yj + zk from its components in display order.
   * @throws QuatError `NOT_FINITE` if a component is NaN or ±∞.
   */
  static fromWXYZ(w: number, x: number, y: number, z: number): Quaternion {
    components(w, x, y, z);
    return resultQuaternion(core().q_new(w, x, y, z));
  }

  /**
   * The same quaternion from storage order (x, y, z, w: three.js, glam, GPU buffers).
   * @throws QuatError `NOT_FINITE` if a component is NaN or ±∞.
   */
  static fromXYZW(x: number, y: number, z: number, w: number): Quaternion {
    components(w, x, y, z);
    return resultQuaternion(core().q_new(w, x, y, z));
  }

  /**
   * (s, v): the scalar part s and the vector part v = [x, y, z].
   * @throws QuatError `NOT_FINITE`, or `INVALID_ARGUMENT` if v is not `[x, y, z]`.
   */
  static fromScalarVector(s: number, v: Vec3): Quaternion {
    num('scalar part', s);
    vec3('vector part', v);
    return resultQuaternion(core().q_new(s, v[0], v[1], v[2]));
  }

  /** The identity rotation 1 = (1, 0). */
  static identity(): Quaternion {
    return new Quaternion(1, 0, 0, 0);
  }

  /**
   * The rotation of `angle` about `axis`: (cos θ/2, sin θ/2 · n) with n = axis/‖axis‖.
   * @param axis - any non-zero `[x, y, z]`; it is normalized.
   * @param angle - the angle θ, in `unit` (radians by default); positive is
   *   counter-clockwise looking down the axis (right-hand rule).
   * @throws QuatError `ZERO_AXIS` for a zero axis, `NOT_FINITE` for NaN or ±∞.
   */
  static fromAxisAngle(axis: Vec3, angle: number, unit: AngleUnit = 'rad'): Quaternion {
    vec3('axis', axis);
    num('angle', angle);
    return resultQuaternion(core().q_from_axis_angle(axis[0], axis[1], axis[2], toRadians(angle, unit)));
  }

  /**
   * The unit quaternion (w ≥ 0) of a 4×4 rotation matrix given as 16 numbers, column-major
   * (three.js `Matrix4.elements` order). Robust for every rotation, including 180° turns.
   * @throws QuatError `NOT_A_ROTATION` if the matrix scales, shears, reflects or translates
   *   (tolerance 1e-6); `NOT_FINITE`; `INVALID_ARGUMENT` if it is not 16 numbers.
   */
  static fromMatrix4(m16: ArrayLike<number>): Quaternion {
    if (m16 === null || typeof m16 !== 'object' || m16.length !== 16) {
      throw new QuatError('INVALID_ARGUMENT', `a 4×4 matrix is 16 numbers (column-major), got ${describe(m16)}`);
    }
    const wasm = core();
    const r = results();
    for (let i = 0; i < 16; i++) r[i] = num(`matrix element ${i}`, m16[i]);
    return resultQuaternion(wasm.q_from_matrix4());
  }

  /**
   * The rotation given by three Euler angles.
   * @param angles - `[a, b, c]` in radians: a about the first axis of `order`, and so on
   *   (three.js `Euler(x, y, z, order)` takes x, y, z whatever the order: for its 'ZYX',
   *   pass `[z, y, x]`).
   * @param order - one of the 12 axis sequences; default 'XYZ'.
   * @param frame - 'intrinsic' (default; the rotation three.js `Euler` means) or 'extrinsic'.
   *   Intrinsic 'XYZ' is q = qx(a) qy(b) qz(c); extrinsic 'XYZ' is qz(c) qy(b) qx(a).
   * @throws QuatError `NOT_FINITE`; `INVALID_ARGUMENT` for an unknown order or frame.
   */
  static fromEuler(angles: Vec3, order: EulerOrder = 'XYZ', frame: EulerFrame = 'intrinsic'): Quaternion {
    vec3('Euler angles', angles);
    names(order, frame);
    return resultQuaternion(q_from_euler(angles[0], angles[1], angles[2], order, frame));
  }

  /**
   * The sum q + q′, component-wise.
   * @throws QuatError `NOT_FINITE` on overflow.
   */
  add(other: Quaternion): Quaternion {
    Quaternion.#check(this, 'add()');
    const o = Quaternion.#of(other);
    return resultQuaternion(core().q_add(this.#w, this.#x, this.#y, this.#z, o.#w, o.#x, o.#y, o.#z));
  }

  /**
   * The difference q − q′, component-wise.
   * @throws QuatError `NOT_FINITE` on overflow.
   */
  sub(other: Quaternion): Quaternion {
    Quaternion.#check(this, 'sub()');
    const o = Quaternion.#of(other);
    return resultQuaternion(core().q_sub(this.#w, this.#x, this.#y, this.#z, o.#w, o.#x, o.#y, o.#z));
  }

  /**
   * The Hamilton product `this · other` = (s s′ − v·v′, v × v′ + s v′ + s′ v). As
   * rotations, `a.mul(b)` applies b first, then a. Not commutative.
   * @throws QuatError `NOT_FINITE` on overflow.
   */
  mul(other: Quaternion): Quaternion {
    Quaternion.#check(this, 'mul()');
    const o = Quaternion.#of(other);
    return resultQuaternion(core().q_mul(this.#w, this.#x, this.#y, this.#z, o.#w, o.#x, o.#y, o.#z));
  }

  /**
   * The scalar multiple k q.
   * @throws QuatError `NOT_FINITE` for a non-finite k or on overflow.
   */
  scale(k: number): Quaternion {
    Quaternion.#check(this, 'scale()');
    num('k', k);
    return resultQuaternion(core().q_scale(this.#w, this.#x, this.#y, this.#z, k));
  }

  /** The conjugate q* = (s, −v). */
  conjugate(): Quaternion {
    Quaternion.#check(this, 'conjugate()');
    return resultQuaternion(core().q_conjugate(this.#w, this.#x, this.#y, this.#z));
  }

  /**
   * The squared norm ‖q‖² = q q* = s² + v·v (what the source document calls magnitude).
   * @throws QuatError `NOT_FINITE` when it overflows (components beyond ~1e154).
   */
  normSquared(): number {
    Quaternion.#check(this, 'normSquared()');
    const n = core().q_norm_squared(this.#w, this.#x, this.#y, this.#z);
    if (!Number.isFinite(n)) throw new QuatError('NOT_FINITE', `‖q‖² of ${Quaternion.prototype.toString.call(this)} overflows`);
    return n;
  }

  /**
   * The norm ‖q‖ = √(s² + v·v).
   * @throws QuatError `NOT_FINITE` when it overflows (components near the largest double).
   */
  norm(): number {
    Quaternion.#check(this, 'norm()');
    const n = core().q_norm(this.#w, this.#x, this.#y, this.#z);
    if (!Number.isFinite(n)) throw new QuatError('NOT_FINITE', `‖q‖ of ${Quaternion.prototype.toString.call(this)} overflows`);
    return n;
  }

  /**
   * The unit quaternion q/‖q‖.
   * @throws QuatError `ZERO_QUATERNION` for q = 0.
   */
  normalize(): Quaternion {
    Quaternion.#check(this, 'normalize()');
    return resultQuaternion(core().q_normalize(this.#w, this.#x, this.#y, this.#z));
  }

  /**
   * The inverse q⁻¹ = q* / ‖q‖², for any non-zero q (the conjugate only when q is unit).
   * @throws QuatError `ZERO_QUATERNION` for q = 0.
   */
  inverse(): Quaternion {
    Quaternion.#check(this, 'inverse()');
    return resultQuaternion(core().q_inverse(this.#w, this.#x, this.#y, this.#z));
  }

  /**
   * The 4D dot product s s′ + v·v′.
   * @throws QuatError `NOT_FINITE` when it overflows; `INVALID_ARGUMENT` if other is no quaternion.
   */
  dot(other: Quaternion): number {
    Quaternion.#check(this, 'dot()');
    const o = Quaternion.#of(other);
    const d = core().q_dot(this.#w, this.#x, this.#y, this.#z, o.#w, o.#x, o.#y, o.#z);
    if (!Number.isFinite(d)) throw new QuatError('NOT_FINITE', `the dot product of ${Quaternion.prototype.toString.call(this)} and ${describe(other)} overflows`);
    return d;
  }

  /** Whether |‖q‖ − 1| ≤ tolerance (default 1e-9). */
  isUnit(tolerance: number = DEFAULT_TOLERANCE): boolean {
    Quaternion.#check(this, 'isUnit()');
    checkTolerance('tolerance', tolerance);
    return core().q_is_unit(this.#w, this.#x, this.#y, this.#z, tolerance) !== 0;
  }

  /**
   * Rotates v by q p q⁻¹ with p = (0, v). Works for any non-zero q and never scales.
   * @returns the rotated vector `[x, y, z]`.
   * @throws QuatError `ZERO_QUATERNION` for q = 0; `NOT_FINITE`; `INVALID_ARGUMENT` if v is
   *   not `[x, y, z]`.
   */
  rotate(v: Vec3): [number, number, number] {
    Quaternion.#check(this, 'rotate()');
    vec3('vector', v);
    check(core().q_rotate(this.#w, this.#x, this.#y, this.#z, v[0], v[1], v[2]));
    const r = results();
    return [r[0], r[1], r[2]];
  }

  /**
   * The axis and angle of this rotation: a unit axis and an angle in radians in [0, π].
   * q and −q give the same answer; the identity gives axis [1, 0, 0] and angle 0.
   * @throws QuatError `ZERO_QUATERNION` for q = 0.
   */
  toAxisAngle(): { axis: [number, number, number]; angle: number } {
    Quaternion.#check(this, 'toAxisAngle()');
    check(core().q_to_axis_angle(this.#w, this.#x, this.#y, this.#z));
    const r = results();
    return { axis: [r[0], r[1], r[2]], angle: r[3] };
  }

  /**
   * The 4×4 homogeneous rotation matrix of q p q⁻¹ as 16 numbers, column-major (three.js
   * `Matrix4.elements` order; transpose of the source document's printed rows). A
   * non-unit q is normalized first.
   * @throws QuatError `ZERO_QUATERNION` for q = 0.
   */
  toMatrix4(): number[] {
    Quaternion.#check(this, 'toMatrix4()');
    check(core().q_to_matrix4(this.#w, this.#x, this.#y, this.#z));
    return Array.from(results());
  }

  /**
   * The Euler angles `[a, b, c]` (radians) of this rotation, inverse of
   * {@link Quaternion.fromEuler}. Tait–Bryan orders give b in [−π/2, π/2], proper Euler
   * orders b in [0, π]; a and c in (−π, π]. At gimbal lock the third angle is 0.
   * @throws QuatError `ZERO_QUATERNION`; `INVALID_ARGUMENT` for an unknown order or frame.
   */
  toEuler(order: EulerOrder = 'XYZ', frame: EulerFrame = 'intrinsic'): [number, number, number] {
    Quaternion.#check(this, 'toEuler()');
    names(order, frame);
    check(q_to_euler(this.#w, this.#x, this.#y, this.#z, order, frame));
    const r = results();
    return [r[0], r[1], r[2]];
  }

  /** Whether every component differs from `other`'s by at most `tolerance` (default 0). */
  equals(other: Quaternion, tolerance = 0): boolean {
    Quaternion.#check(this, 'equals()');
    const o = Quaternion.#of(other);
    checkTolerance('tolerance', tolerance);
    return (
      Math.abs(this.#w - o.#w) <= tolerance &&
      Math.abs(this.#x - o.#x) <= tolerance &&
      Math.abs(this.#y - o.#y) <= tolerance &&
      Math.abs(this.#z - o.#z) <= tolerance
    );
  }

  /**
   * Whether both are the same rotation: q ≈ q′ or q ≈ −q′ after normalizing (the double
   * cover), within `tolerance` per component (default 1e-9).
   * @throws QuatError `ZERO_QUATERNION` if either is zero.
   */
  sameRotation(other: Quaternion, tolerance: number = DEFAULT_TOLERANCE): boolean {
    Quaternion.#check(this, 'sameRotation()');
    const o = Quaternion.#of(other);
    checkTolerance('tolerance', tolerance);
    check(core().q_same_rotation(this.#w, this.#x, this.#y, this.#z, o.#w, o.#x, o.#y, o.#z, tolerance));
    return results()[0] === 1;
  }

  /**
   * The angle of the rotation that turns this one into `other` (the turn other · this⁻¹), in
   * radians in the closed interval [0, π]: 0 for the same rotation (q and −q included). Neither
   * need be unit. As three.js `angleTo`, but exact near 0 and π (the core uses atan2, not acos).
   * @throws QuatError `ZERO_QUATERNION` if either is zero; `NOT_FINITE`.
   */
  angleTo(other: Quaternion): number {
    Quaternion.#check(this, 'angleTo()');
    const o = Quaternion.#of(other);
    check(core().q_angle_between(this.#w, this.#x, this.#y, this.#z, o.#w, o.#x, o.#y, o.#z));
    return results()[0];
  }

  /** The four components in the given order: 'wxyz' (display) or 'xyzw' (storage). */
  toArray(order: ComponentOrder): [number, number, number, number] {
    Quaternion.#check(this, 'toArray()');
    if (order === 'wxyz') return [this.#w, this.#x, this.#y, this.#z];
    if (order === 'xyzw') return [this.#x, this.#y, this.#z, this.#w];
    throw new QuatError('INVALID_ARGUMENT', `component order must be 'wxyz' or 'xyzw', got ${describe(order)}`);
  }

  /**
   * `w + xi + yj + zk`, e.g. `0.7071 + 0i + 0j + 0.7071k`, with `digits` significant digits if given.
   * @throws QuatError `OUT_OF_RANGE` for `digits` other than a whole number 1–100.
   */
  toString(digits?: number): string {
    Quaternion.#check(this, 'toString()');
    if (digits !== undefined && !(Number.isInteger(digits) && digits >= 1 && digits <= 100)) {
      throw new QuatError('OUT_OF_RANGE', `digits must be a whole number from 1 to 100, got ${describe(digits)}`);
    }
    const f = (n: number) => (digits === undefined ? String(n) : String(Number(n.toPrecision(digits))));
    const term = (n: number, unit: string) => `${n < 0 || Object.is(n, -0) ? '-' : '+'} ${f(Math.abs(n))}${unit}`;
    return `${f(this.#w)} ${term(this.#x, 'i')} ${term(this.#y, 'j')} ${term(this.#z, 'k')}`;
  }
}
