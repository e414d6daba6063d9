import { q_from_euler as rawFromEuler, q_to_euler as rawToEuler } from '../generated/quatlab.js';
import { type QuaternionLike, type Wxyz, describe, num, quat, setPrivateComponents, tolerance as checkTolerance, type Vector3Like, vector3 } from './args.js';
import { type AngleUnit, type ComponentOrder, DEFAULT_TOLERANCE, type EulerFrame, type EulerAnglesByAxis, type EulerOptions, type EulerOrder, eulerAngles, eulerNames as names, eulerOptions, freshSeed, toRadians } from './conventions.js';
import { QuatError } from './errors.js';
import { intoQuaternion, intoVector3, type QuaternionOut, type Vector3Out } from './out.js';
import { components, foreign, fourNumbers, hasLength, matrixElements, notFinite, seedOption, show } from './quaternion-text.js';
import { check, core, coreCall, coreCrashed, hot, hotCore, results } from './wasm.js';

const q_from_euler = coreCall(rawFromEuler);
const q_to_euler = coreCall(rawToEuler);

export { type AngleUnit, type ComponentOrder, DEFAULT_TOLERANCE, type EulerAnglesByAxis, type EulerFrame, type EulerOptions, type EulerOrder, toDegrees, toRadians, type Vec3, vec3 } from './conventions.js';

/** The token of the constructor's callers whose components the core checked finite. */
const TRUSTED = Symbol('trusted');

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
  // A private field behind getters: no script can make a quaternion NaN after the fact
  // (Object.freeze does the same, at 3× the cost of a whole mul). A property redefined on
  // an instance (Object.defineProperty(q, 'w', …)) changes what that script reads, never
  // what quatlab computes: every function reads the private field
  // ({@link Quaternion.components}). Methods called on anything else throw INVALID_ARGUMENT.
  // One array of w, x, y, z, not four private fields: a mul reads two fields, not eight
  // (~2 ns less on Node 20, in the bench's loop). It never leaves the instance.
  readonly #c: readonly [number, number, number, number];

  /**
   * @internal Use the named constructors. Takes finite numbers only (the core's results).
   */
  constructor(w: number, x: number, y: number, z: number, trusted?: unknown) {
    // `trusted`: a result the core checked finite (mul, slerp, nlerp), which skips the check.
    if (trusted !== TRUSTED && !(Number.isFinite(w) && Number.isFinite(x) && Number.isFinite(y) && Number.isFinite(z))) notFinite(w, x, y, z);
    // A literal of doubles, then the components: every array holds unboxed doubles ([w, x, y, z]
    // holds the identity's small integers tagged, a second kind of array for the same loads).
    const c: [number, number, number, number] = [0.5, 0.5, 0.5, 0.5];
    c[0] = w;
    c[1] = x;
    c[2] = y;
    c[3] = z;
    this.#c = c;
  }

  // Each getter reads the field in a try (a receiver not made by Quaternion throws there, and
  // says so): one shared static reader taking the name cost ~10 ns a read on Node 20.

  /** The real (scalar) part s. */
  get w(): number {
    try {
      return this.#c[0];
    } catch {
      throw foreign('w', this);
    }
  }

  /** The i component. */
  get x(): number {
    try {
      return this.#c[1];
    } catch {
      throw foreign('x', this);
    }
  }

  /** The j component. */
  get y(): number {
    try {
      return this.#c[2];
    } catch {
      throw foreign('y', this);
    }
  }

  /** The k component. */
  get z(): number {
    try {
      return this.#c[3];
    } catch {
      throw foreign('z', this);
    }
  }

  /** `{ w, x, y, z }`, for JSON.stringify (the components are getters, not own properties). */
  toJSON(): { w: number; x: number; y: number; z: number } {
    Quaternion.#check(this, 'toJSON()');
    return { w: this.#c[0], x: this.#c[1], y: this.#c[2], z: this.#c[3] };
  }

  /** @internal Whether `value` was made by this class's constructor (not merely given its prototype). */
  static made(value: unknown): value is Quaternion {
    return typeof value === 'object' && value !== null && #c in value;
  }

  /** Throws INVALID_ARGUMENT unless `q` was made by the constructor (a method's receiver). */
  static #check(q: unknown, what: string): void {
    // `in` throws for a primitive receiver (null, 5): caught with the rest, and cheaper on
    // the hot path than testing typeof first (measured on mul).
    try {
      if (!(#c in (q as object))) throw 0;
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
    if (Quaternion.made(value)) return { w: value.#c[0], x: value.#c[1], y: value.#c[2], z: value.#c[3] };
    return quat(name, value);
  }

  /** @internal slerp (or nlerp) of two Quaternions on the short way, u a number: the hot path of {@link slerp} and {@link nlerp}. */
  static interpolate(nlerp: boolean, from: Quaternion, to: Quaternion, u: number): Quaternion {
    const r = Quaternion.interpolated(nlerp, from, to, u); // trusted, as mul's (V8 may drop an object only read)
    return new Quaternion(r[0], r[1], r[2], r[3], TRUSTED);
  }

  /** @internal {@link Quaternion.interpolate}'s result (w, x, y, z) in the core's results area, for `interpolateInto`. */
  static interpolated(nlerp: boolean, from: Quaternion, to: Quaternion, u: number): Float64Array {
    const a = from.#c, b = to.#c;
    const c = hot ?? hotCore();
    let status: number;
    try {
      status = nlerp ? c.q_nlerp(a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3], u, 1) : c.q_slerp(a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3], u, 1);
    } catch (error) {
      throw coreCrashed(error, nlerp ? 'q_nlerp' : 'q_slerp');
    }
    if (status !== 0) check(status);
    return results();
  }

  /** The quaternion argument `other`: a Quaternion, or { w, x, y, z } numbers made one. */
  static #of(other: unknown): Quaternion {
    if (Quaternion.made(other)) return other;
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
  static fromScalarVector(s: number, v: Vector3Like): Quaternion {
    num('scalar part', s);
    const u = vector3('vector part', v);
    return resultQuaternion(core().q_new(s, u[0], u[1], u[2]));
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
  static fromAxisAngle(axis: Vector3Like, angle: number, unit: AngleUnit = 'rad'): Quaternion {
    const n = vector3('axis', axis);
    num('angle', angle);
    return resultQuaternion(core().q_from_axis_angle(n[0], n[1], n[2], toRadians(angle, unit)));
  }

  /**
   * The unit quaternion (w ≥ 0) of a 4×4 rotation matrix given as 16 numbers, column-major
   * (three.js `Matrix4.elements` order). Robust for every rotation, including 180° turns.
   * @throws QuatError `NOT_A_ROTATION` if the matrix scales, shears, reflects or translates
   *   (tolerance 1e-6); `NOT_FINITE`; `INVALID_ARGUMENT` if it is not 16 numbers.
   */
  static fromMatrix4(m16: ArrayLike<number>): Quaternion {
    if (!hasLength(m16, 16)) {
      throw new QuatError('INVALID_ARGUMENT', `a 4×4 matrix is 16 numbers (column-major), got ${describe(m16)}`);
    }
    const wasm = core();
    results().set(matrixElements(m16));
    return resultQuaternion(wasm.q_from_matrix4());
  }

  /**
   * The rotation given by three Euler angles.
   * @param angles - `[a, b, c]` in radians: a about the first axis of `order`, and so on; or
   *   an object with an angle per axis name, `{ x, y, z }`: a `THREE.Euler` is taken as three.js
   *   means it (`Euler(x, y, z, 'ZYX')` is `[z, y, x]` in 'ZYX', its own order used when none is
   *   passed). An order that turns about an axis twice (ZXZ) needs the array.
   * @param order - one of the 12 axis sequences; default the angles' own order, else 'XYZ'.
   * @param options - {@link EulerOptions} by name: `{ frame, unit }`, e.g. `fromEuler([90, 0, 0], 'XYZ', { unit: 'deg' })`.
   *   A string is the frame, 'intrinsic' (default; what three.js `Euler` means) or 'extrinsic', or the unit ('deg', 'rad').
   *   Intrinsic 'XYZ' is q = qx(a) qy(b) qz(c); extrinsic 'XYZ' is qz(c) qy(b) qx(a).
   * @throws QuatError `NOT_FINITE`; `INVALID_ARGUMENT` (an unknown order, frame or unit; an order not the angles' own).
   */
  static fromEuler(angles: Vector3Like | EulerAnglesByAxis, order?: EulerOrder, options: EulerFrame | AngleUnit | EulerOptions = 'intrinsic'): Quaternion {
    if (arguments.length > 3) throw new QuatError('INVALID_ARGUMENT', `fromEuler takes (angles, order, options): pass the unit in options, { unit: 'deg' }`);
    const { angles: a, order: sequence } = eulerAngles(angles, order);
    const { frame, unit } = eulerOptions(options);
    names(sequence, frame);
    const k = unit === 'deg' ? Math.PI / 180 : 1;
    return resultQuaternion(q_from_euler(a[0] * k, a[1] * k, a[2] * k, sequence as string, frame as string));
  }

  /**
   * The sum q + q′, component-wise.
   * @throws QuatError `NOT_FINITE` on overflow.
   */
  add(other: QuaternionLike): Quaternion {
    return Quaternion.#binary(this, 'add', other);
  }

  /**
   * The difference q − q′, component-wise.
   * @throws QuatError `NOT_FINITE` on overflow.
   */
  sub(other: QuaternionLike): Quaternion {
    return Quaternion.#binary(this, 'sub', other);
  }

  /**
   * The Hamilton product `this · other` = (s s′ − v·v′, v × v′ + s v′ + s′ v). As
   * rotations, `a.mul(b)` applies b first, then a. Not commutative.
   * @throws QuatError `NOT_FINITE` on overflow.
   */
  mul(other: QuaternionLike): Quaternion;
  /**
   * With `out` ({@link QuaternionOut}) the product is written into it, and `out` returned: no object is made (three.js `multiplyQuaternions`).
   * @throws QuatError as without `out`, which is then left as it was; `INVALID_ARGUMENT` for an `out` of another kind.
   */
  mul<T extends QuaternionOut>(other: QuaternionLike, out: T): T;
  mul(other: QuaternionLike, out?: QuaternionOut): Quaternion | QuaternionOut {
    // The hot path: the raw export, guarded here (see `hot`). Reading the private field is the
    // brand check (it throws for anything the constructor did not make): ~1.5 ns less than `in`.
    let a: readonly number[], b: readonly number[];
    try {
      a = this.#c;
    } catch {
      throw foreign('mul()', this);
    }
    try {
      b = (other as Quaternion).#c;
    } catch {
      b = Quaternion.#of(other).#c;
    }
    const c = hot ?? hotCore();
    let status: number;
    try {
      status = c.q_mul(a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3]);
    } catch (error) {
      throw coreCrashed(error, 'q_mul');
    }
    if (status !== 0) check(status);
    const r = results();
    // q_mul returns 0 only for a finite product (crate/src/bindings/core.rs).
    return out === undefined ? new Quaternion(r[0], r[1], r[2], r[3], TRUSTED) : intoQuaternion(out, r);
  }

  /**
   * The scalar multiple k q.
   * @throws QuatError `NOT_FINITE` for a non-finite k or on overflow.
   */
  scale(k: number): Quaternion {
    Quaternion.#check(this, 'scale()');
    num('k', k);
    return resultQuaternion(core().q_scale(this.#c[0], this.#c[1], this.#c[2], this.#c[3], k));
  }

  /** The conjugate q* = (s, −v). */
  conjugate(): Quaternion {
    return Quaternion.#unary(this, 'conjugate');
  }

  /**
   * The squared norm ‖q‖² = q q* = s² + v·v (what the source document calls magnitude).
   * @throws QuatError `NOT_FINITE` when it overflows (components beyond ~1e154).
   */
  normSquared(): number {
    Quaternion.#check(this, 'normSquared()');
    const n = core().q_norm_squared(this.#c[0], this.#c[1], this.#c[2], this.#c[3]);
    if (!Number.isFinite(n)) throw new QuatError('NOT_FINITE', `‖q‖² of ${Quaternion.prototype.toString.call(this)} overflows`);
    return n;
  }

  /**
   * The norm ‖q‖ = √(s² + v·v).
   * @throws QuatError `NOT_FINITE` when it overflows (components near the largest double).
   */
  norm(): number {
    Quaternion.#check(this, 'norm()');
    const n = core().q_norm(this.#c[0], this.#c[1], this.#c[2], this.#c[3]);
    if (!Number.isFinite(n)) throw new QuatError('NOT_FINITE', `‖q‖ of ${Quaternion.prototype.toString.call(this)} overflows`);
    return n;
  }

  /** The core's `q_<op>` of `q` and `other` (both checked first, as in #unary). */
  static #binary(q: Quaternion, op: 'add' | 'sub' | 'mul', other: QuaternionLike): Quaternion {
    Quaternion.#check(q, `${op}()`);
    const o = Quaternion.#of(other);
    return resultQuaternion(core()[`q_${op}`](q.#c[0], q.#c[1], q.#c[2], q.#c[3], o.#c[0], o.#c[1], o.#c[2], o.#c[3]));
  }

  /** The core's `q_<op>` of `q` (checked first: a method called on something else says so). */
  static #unary(q: Quaternion, op: 'conjugate' | 'normalize' | 'inverse' | 'exp' | 'log'): Quaternion {
    Quaternion.#check(q, `${op}()`);
    return resultQuaternion(core()[`q_${op}`](q.#c[0], q.#c[1], q.#c[2], q.#c[3]));
  }

  /**
   * The unit quaternion q/‖q‖.
   * @throws QuatError `ZERO_QUATERNION` for q = 0.
   */
  normalize(): Quaternion {
    return Quaternion.#unary(this, 'normalize');
  }

  /**
   * The inverse q⁻¹ = q* / ‖q‖², for any non-zero q (the conjugate only when q is unit).
   * @throws QuatError `ZERO_QUATERNION` for q = 0.
   */
  inverse(): Quaternion {
    return Quaternion.#unary(this, 'inverse');
  }

  /**
   * The exponential exp(s, v) = eˢ (cos ‖v‖, sin ‖v‖ · v/‖v‖), for any quaternion.
   * @throws QuatError `NOT_FINITE` when eˢ overflows (s beyond ~709).
   */
  exp(): Quaternion {
    return Quaternion.#unary(this, 'exp');
  }

  /**
   * The principal logarithm (ln ‖q‖, φ · v/‖v‖) with φ = atan2(‖v‖, s) in [0, π]; exp(log q) = q.
   * A negative real number has no single axis: (ln |s|, π, 0, 0) is returned.
   * @throws QuatError `ZERO_QUATERNION` for q = 0.
   */
  log(): Quaternion {
    return Quaternion.#unary(this, 'log');
  }

  /**
   * The 4D dot product s s′ + v·v′.
   * @throws QuatError `NOT_FINITE` when it overflows; `INVALID_ARGUMENT` if other is no quaternion.
   */
  dot(other: QuaternionLike): number {
    Quaternion.#check(this, 'dot()');
    const o = Quaternion.#of(other);
    const d = core().q_dot(this.#c[0], this.#c[1], this.#c[2], this.#c[3], o.#c[0], o.#c[1], o.#c[2], o.#c[3]);
    if (!Number.isFinite(d)) throw new QuatError('NOT_FINITE', `the dot product of ${Quaternion.prototype.toString.call(this)} and ${describe(other)} overflows`);
    return d;
  }

  /** Whether |‖q‖ − 1| ≤ tolerance (default 1e-9). */
  isUnit(tolerance: number = DEFAULT_TOLERANCE): boolean {
    Quaternion.#check(this, 'isUnit()');
    checkTolerance('tolerance', tolerance);
    return core().q_is_unit(this.#c[0], this.#c[1], this.#c[2], this.#c[3], tolerance) !== 0;
  }

  /**
   * Rotates v by q p q⁻¹ with p = (0, v). Works for any non-zero q and never scales.
   * @param v - any `[x, y, z]`, `Float32Array` of 3 or `{ x, y, z }` (a `THREE.Vector3`).
   * @returns the rotated vector, a new `[x, y, z]`.
   * @throws QuatError `ZERO_QUATERNION` for q = 0; `NOT_FINITE`; `INVALID_ARGUMENT` if v is
   *   not `[x, y, z]`.
   */
  rotate(v: Vector3Like): [number, number, number];
  /**
   * With `out` ({@link Vector3Out}: an array or typed array of 3, or `{ x, y, z }`, `v` too) the vector
   * is written into it, and `out` returned: no array is made (three.js `applyQuaternion`, gl-matrix `transformQuat`).
   * @throws QuatError as without `out`, which is then left as it was; `INVALID_ARGUMENT` for an `out` of another kind.
   */
  rotate<T extends Vector3Out>(v: Vector3Like, out: T): T;
  rotate(v: Vector3Like, out?: Vector3Out): [number, number, number] | Vector3Out {
    let q: readonly number[];
    try {
      q = this.#c; // the brand check, as in mul
    } catch {
      throw foreign('rotate()', this);
    }
    const u = vector3('vector', v);
    const c = hot ?? hotCore();
    let status: number;
    try {
      status = c.q_rotate(q[0], q[1], q[2], q[3], u[0], u[1], u[2]);
    } catch (error) {
      throw coreCrashed(error, 'q_rotate');
    }
    if (status !== 0) check(status);
    const r = results();
    return out === undefined ? [r[0], r[1], r[2]] : intoVector3(out, r);
  }

  /**
   * The axis and angle of this rotation: a unit axis and an angle in radians in [0, π].
   * q and −q give the same answer; the identity gives axis [1, 0, 0] and angle 0.
   * @throws QuatError `ZERO_QUATERNION` for q = 0.
   */
  toAxisAngle(): { axis: [number, number, number]; angle: number } {
    Quaternion.#check(this, 'toAxisAngle()');
    check(core().q_to_axis_angle(this.#c[0], this.#c[1], this.#c[2], this.#c[3]));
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
    check(core().q_to_matrix4(this.#c[0], this.#c[1], this.#c[2], this.#c[3]));
    return Array.from(results());
  }

  /**
   * The Euler angles `[a, b, c]` (radians) of this rotation, inverse of
   * {@link Quaternion.fromEuler}. Tait–Bryan orders give b in [−π/2, π/2], proper Euler
   * orders b in [0, π]; a and c in (−π, π]. At gimbal lock the third angle is 0.
   * @param options - {@link EulerOptions} by name (`{ frame, unit }`: `{ unit: 'deg' }` gives
   *   degrees), or the frame or the unit alone as a string, as {@link Quaternion.fromEuler}.
   * @throws QuatError `ZERO_QUATERNION`; `INVALID_ARGUMENT` for an unknown order, frame or unit.
   */
  toEuler(order: EulerOrder = 'XYZ', options: EulerFrame | AngleUnit | EulerOptions = 'intrinsic'): [number, number, number] {
    Quaternion.#check(this, 'toEuler()');
    const { frame, unit } = eulerOptions(options);
    names(order, frame);
    check(q_to_euler(this.#c[0], this.#c[1], this.#c[2], this.#c[3], order, frame as string));
    const r = results();
    const k = unit === 'deg' ? 180 / Math.PI : 1;
    return [r[0] * k, r[1] * k, r[2] * k];
  }

  /** Whether every component differs from `other`'s by at most `tolerance` (default 0). */
  equals(other: QuaternionLike, tolerance = 0): boolean {
    Quaternion.#check(this, 'equals()');
    const o = Quaternion.#of(other);
    checkTolerance('tolerance', tolerance);
    return (
      Math.abs(this.#c[0] - o.#c[0]) <= tolerance &&
      Math.abs(this.#c[1] - o.#c[1]) <= tolerance &&
      Math.abs(this.#c[2] - o.#c[2]) <= tolerance &&
      Math.abs(this.#c[3] - o.#c[3]) <= tolerance
    );
  }

  /**
   * Whether both are the same rotation: q ≈ q′ or q ≈ −q′ after normalizing (the double
   * cover), within `tolerance` per component (default 1e-9).
   * @throws QuatError `ZERO_QUATERNION` if either is zero.
   */
  sameRotation(other: QuaternionLike, tolerance: number = DEFAULT_TOLERANCE): boolean {
    Quaternion.#check(this, 'sameRotation()');
    const o = Quaternion.#of(other);
    checkTolerance('tolerance', tolerance);
    check(core().q_same_rotation(this.#c[0], this.#c[1], this.#c[2], this.#c[3], o.#c[0], o.#c[1], o.#c[2], o.#c[3], tolerance));
    return results()[0] === 1;
  }

  /**
   * The angle of the rotation that turns this one into `other` (the turn other · this⁻¹), in
   * radians in the closed interval [0, π]: 0 for the same rotation (q and −q included). Neither
   * need be unit. As three.js `angleTo`, but exact near 0 and π (the core uses atan2, not acos).
   * @throws QuatError `ZERO_QUATERNION` if either is zero; `NOT_FINITE`.
   */
  angleTo(other: QuaternionLike): number {
    Quaternion.#check(this, 'angleTo()');
    const o = Quaternion.#of(other);
    check(core().q_angle_between(this.#c[0], this.#c[1], this.#c[2], this.#c[3], o.#c[0], o.#c[1], o.#c[2], o.#c[3]));
    return results()[0];
  }

  /**
   * The four components in the given order: 'xyzw' (storage order: the default, as three.js
   * `toArray`, gl-matrix and GPU buffers, so that `new THREE.Quaternion().fromArray(q.toArray())`
   * and {@link Quaternion.fromArray} round-trip) or 'wxyz' (display order).
   * @throws QuatError `INVALID_ARGUMENT` for another order.
   */
  toArray(order: ComponentOrder = 'xyzw'): [number, number, number, number] {
    Quaternion.#check(this, 'toArray()');
    if (order === 'wxyz') return [this.#c[0], this.#c[1], this.#c[2], this.#c[3]];
    if (order === 'xyzw') return [this.#c[1], this.#c[2], this.#c[3], this.#c[0]];
    throw new QuatError('INVALID_ARGUMENT', `component order must be 'wxyz' or 'xyzw', got ${describe(order)}`);
  }

  /**
   * `w + xi + yj + zk`, e.g. `0.7071 + 0i + 0j + 0.7071k`, with `digits` significant digits if given.
   * With `digits`, a component too small to show at that precision beside the largest one
   * (|c| < 10^−digits · max |component|, such as the 2.22e-16 of a rounded 90° turn) prints as 0.
   * Without `digits`, every component prints exactly.
   * @throws QuatError `OUT_OF_RANGE` for `digits` other than a whole number 1–100.
   */
  toString(digits?: number): string {
    Quaternion.#check(this, 'toString()');
    return show(this.#c, digits);
  }

  // ---- For app developers: the operations and conveniences of the peer libraries ----

  /**
   * The quaternion of a flat array (the inverse of {@link Quaternion.toArray}).
   * @param a - any `ArrayLike` of 4 numbers (an array, a `Float32Array`, three.js `toArray()`).
   * @param order - 'xyzw' (default, as {@link Quaternion.toArray}, three.js and gl-matrix) or 'wxyz'.
   * @throws QuatError `NOT_FINITE`; `INVALID_ARGUMENT` for anything but 4 numbers or another order.
   */
  static fromArray(a: ArrayLike<number>, order: ComponentOrder = 'xyzw'): Quaternion {
    const [p, q, r, t] = fourNumbers(a);
    if (order === 'xyzw') return Quaternion.fromXYZW(p, q, r, t);
    if (order === 'wxyz') return Quaternion.fromWXYZ(p, q, r, t);
    throw new QuatError('INVALID_ARGUMENT', `component order must be 'wxyz' or 'xyzw', got ${describe(order)}`);
  }

  /**
   * The shortest rotation taking the direction of `from` to the direction of `to` (three.js
   * `setFromUnitVectors`, gl-matrix `rotationTo`); neither need be unit (both are normalized).
   * For opposite directions every axis ⊥ `from` is as short: the half turn about
   * (−y, x, 0)/‖…‖ if |x| > |z|, else (0, −z, y)/‖…‖, with (x, y, z) = `from` normalized (three.js's choice).
   * @throws QuatError `ZERO_AXIS` for a zero vector; `NOT_FINITE`; `INVALID_ARGUMENT`.
   */
  static fromUnitVectors(from: Vector3Like, to: Vector3Like): Quaternion {
    const a = vector3('from', from);
    const b = vector3('to', to);
    return resultQuaternion(core().q_from_unit_vectors(a[0], a[1], a[2], b[0], b[1], b[2]));
  }

  /**
   * The rotation whose matrix has the columns `x`, `y`, `z`: it takes the world axes to them.
   * @throws QuatError `NOT_A_ROTATION` unless they are unit and pairwise perpendicular within
   *   1e-6 (|‖v‖² − 1| and |u·v|) and right-handed (x × y = z); `NOT_FINITE`; `INVALID_ARGUMENT`.
   */
  static fromBasis(x: Vector3Like, y: Vector3Like, z: Vector3Like): Quaternion {
    const axes = [vector3('x', x), vector3('y', y), vector3('z', z)];
    const wasm = core();
    const r = results();
    axes.forEach((v, i) => r.set(v, 3 * i));
    return resultQuaternion(wasm.q_from_basis());
  }

  /**
   * The rotation that turns the local +z axis to `forward`, with the local +y axis as near
   * `up` as it can be (right-handed: x = up × z, y = z × x). This is three.js `Object3D.lookAt`
   * for an object (not a camera), and Unity's `LookRotation` in a right-handed frame. A camera
   * looks along its −z: pass the opposite direction for one. When `up` is parallel to
   * `forward`, the shortest turn from +z to `forward`.
   * @param up - default [0, 1, 0].
   * @throws QuatError `ZERO_AXIS` for a zero vector; `NOT_FINITE`; `INVALID_ARGUMENT`.
   */
  static lookRotation(forward: Vector3Like, up: Vector3Like = [0, 1, 0]): Quaternion {
    const f = vector3('forward', forward);
    const u = vector3('up', up);
    return resultQuaternion(core().q_look_rotation(f[0], f[1], f[2], u[0], u[1], u[2]));
  }

  /**
   * A rotation drawn uniformly over all rotations (uniform on the unit sphere S³), by Shoemake's
   * method, from the core's SplitMix64 generator. Its angle θ has the density (1 − cos θ)/π on
   * [0, π] (mean ≈ 2.207 rad), not that of a uniform axis with a uniform angle.
   * @param options - `{ seed }`: a whole number 0 – 4294967295, the same seed giving the same
   *   rotation everywhere; without it, a seed from `crypto.getRandomValues` (or Math.random).
   * @throws QuatError `INVALID_ARGUMENT` for another seed or options that are not an object.
   */
  static random(options?: { seed?: number }): Quaternion {
    return resultQuaternion(core().q_random(seedOption(options) ?? freshSeed()));
  }

  /**
   * The rotation of ‖v‖ radians about v/‖v‖ (axis × angle); the identity for v = 0.
   * @throws QuatError `NOT_FINITE`; `INVALID_ARGUMENT`.
   */
  static fromRotationVector(v: Vector3Like): Quaternion {
    const u = vector3('rotation vector', v);
    return resultQuaternion(core().q_from_rotation_vector(u[0], u[1], u[2]));
  }

  /**
   * The angular velocity ω (radians per unit of `dt`, world frame) that turns `from` into
   * `to` in time `dt`: to = exp(ω dt/2) · from, on the short way (|ω| dt ≤ π).
   * @throws QuatError `OUT_OF_RANGE` for dt ≤ 0; `ZERO_QUATERNION`; `NOT_FINITE`; `INVALID_ARGUMENT`.
   */
  static angularVelocity(from: QuaternionLike, to: QuaternionLike, dt: number): [number, number, number] {
    const [a, b] = [Quaternion.#of(from), Quaternion.#of(to)];
    num('dt', dt);
    check(core().q_angular_velocity(a.#c[0], a.#c[1], a.#c[2], a.#c[3], b.#c[0], b.#c[1], b.#c[2], b.#c[3], dt));
    const r = results();
    return [r[0], r[1], r[2]];
  }

  /**
   * This rotation turned towards `target` by at most `maxAngle` radians, on the short way
   * (three.js `rotateTowards`): once nearer than that, `target`, or −target where it is on the far side (the same rotation). See {@link Quaternion.angleTo}.
   * @throws QuatError `OUT_OF_RANGE` for a negative maxAngle; `ZERO_QUATERNION`; `NOT_FINITE`.
   */
  rotateTowards(target: QuaternionLike, maxAngle: number): Quaternion {
    Quaternion.#check(this, 'rotateTowards()');
    const o = Quaternion.#of(target);
    num('maxAngle', maxAngle);
    return resultQuaternion(core().q_rotate_towards(this.#c[0], this.#c[1], this.#c[2], this.#c[3], o.#c[0], o.#c[1], o.#c[2], o.#c[3], maxAngle));
  }

  /**
   * The power qᵗ = exp(t log q), for any real t. For a unit q it turns t times as far about
   * the same axis; q and −q (the same rotation) have different powers (−q goes the other way round).
   * @throws QuatError `ZERO_QUATERNION` for q = 0; `NOT_FINITE`.
   */
  pow(t: number): Quaternion {
    Quaternion.#check(this, 'pow()');
    num('t', t);
    return resultQuaternion(core().q_pow(this.#c[0], this.#c[1], this.#c[2], this.#c[3], t));
  }

  /**
   * The rotation vector: axis × angle, the angle in [0, π] radians (q and −q give the same;
   * the identity gives [0, 0, 0]).
   * @throws QuatError `ZERO_QUATERNION` for q = 0.
   */
  toRotationVector(): [number, number, number] {
    Quaternion.#check(this, 'toRotationVector()');
    check(core().q_to_rotation_vector(this.#c[0], this.#c[1], this.#c[2], this.#c[3]));
    const r = results();
    return [r[0], r[1], r[2]];
  }

  /**
   * The swing–twist split about `axis`: q = swing · twist (twist first), twist a turn about
   * the axis (w ≥ 0), swing a turn about an axis ⊥ it. q is normalized first. For a 180°
   * swing (q a half turn about an axis ⊥ `axis`) the twist is undefined: it is the identity,
   * and the swing is q.
   * @throws QuatError `ZERO_AXIS`; `ZERO_QUATERNION`; `NOT_FINITE`; `INVALID_ARGUMENT`.
   */
  swingTwist(axis: Vector3Like): { swing: Quaternion; twist: Quaternion } {
    Quaternion.#check(this, 'swingTwist()');
    const n = vector3('axis', axis);
    check(core().q_swing_twist(this.#c[0], this.#c[1], this.#c[2], this.#c[3], n[0], n[1], n[2]));
    const r = results();
    return { swing: new Quaternion(r[0], r[1], r[2], r[3]), twist: new Quaternion(r[4], r[5], r[6], r[7]) };
  }

  /**
   * The 3×3 rotation matrix as 9 numbers, row-major, in the order it is printed (row 0, then
   * row 1, then row 2). For WebGL's `uniformMatrix3fv` and three.js `Matrix3.fromArray`, use
   * {@link Quaternion.toMatrix3ColumnMajor}. A non-unit q is normalized first.
   * @throws QuatError `ZERO_QUATERNION` for q = 0.
   */
  toMatrix3(): number[] {
    Quaternion.#check(this, 'toMatrix3()');
    const m = Quaternion.prototype.toMatrix4.call(this);
    return [m[0], m[4], m[8], m[1], m[5], m[9], m[2], m[6], m[10]];
  }

  /**
   * The 3×3 rotation matrix as 9 numbers, column-major (WebGL, three.js `Matrix3.elements`).
   * @throws QuatError `ZERO_QUATERNION` for q = 0.
   */
  toMatrix3ColumnMajor(): number[] {
    Quaternion.#check(this, 'toMatrix3ColumnMajor()');
    const m = Quaternion.prototype.toMatrix4.call(this);
    return [m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]];
  }
}

// Every quaternion argument read by quat() (ops, buffers) goes through the private fields.
setPrivateComponents((value) => (Quaternion.made(value) ? Quaternion.components('', value) : undefined));
