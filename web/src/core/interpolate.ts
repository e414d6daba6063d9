import { trace_slerp as rawTraceSlerp } from '../generated/quatlab_text.js';
import { type QuaternionLike, type Wxyz as Components, describe, finite, flag, num, options as optionsOf } from './args.js';
import { Quaternion, resultQuaternion } from './quaternion.js';
import { QuatError } from './errors.js';
import { intoQuaternion, isQuaternionOut, type QuaternionOut } from './out.js';
import { decodeTape } from './tape.js';
import { check, core, coreCall, lastError, results, textModule } from './wasm.js';

// The trace is the text module's (crate/src/bindings/traces.rs): the core stays small.
// The trace crosses as bytes (crate/src/tape.rs), decoded into an object here.
const trace_slerp = textModule.guard(function trace_slerp(...args: Parameters<typeof rawTraceSlerp>) {
  return decodeTape(rawTraceSlerp(...args));
});

/** The checked arguments of slerp, nlerp and traceSlerp: the components (read once, a Quaternion's own) and `shortest`. */
function args(from: QuaternionLike, to: QuaternionLike, u: number, options: InterpolationOptions | undefined): [Components, Components, boolean] {
  const a = Quaternion.components('from', from);
  const b = Quaternion.components('to', to);
  num('u', u);
  return [a, b, flag('options.shortest', optionsOf('options', options).shortest, true)];
}

/** A quaternion as plain data, in display order. */
export interface Wxyz {
  w: number;
  x: number;
  y: number;
  z: number;
}

/** Options of {@link slerp}, {@link nlerp} and {@link traceSlerp}. */
export interface InterpolationOptions {
  /**
   * Take the short way: negate q₂ when q₁·q₂ < 0 (q₂ and −q₂ are the same rotation).
   * Default true; false is the source document's raw formula, which may turn the long way.
   */
  shortest?: boolean;
}

/** Every intermediate value of one slerp evaluation, from the core. */
export interface SlerpTrace {
  /** The inputs as given. */
  from: Wxyz;
  to: Wxyz;
  /** Whether an input was not unit and was normalized. */
  normalized: boolean;
  /** The unit inputs q₁ and q₂. */
  fromUnit: Wxyz;
  toUnit: Wxyz;
  u: number;
  shortest: boolean;
  /** q₁·q₂ before any negation; its sign decides the short way. */
  dot: number;
  /** Whether q₂ was negated for the short way. */
  negated: boolean;
  /** Whether |q₁·q₂| < 1e-9: q₂ and −q₂ are equally near (90° each on the sphere), both ways equally short. */
  equalArcs: boolean;
  /** The q₂ the formula used (q₂ or −q₂). */
  toUsed: Wxyz;
  /** ω = arccos(q₁·q₂), radians in [0, π] (computed as 2·atan2(‖q₁−q₂‖, ‖q₁+q₂‖)). */
  omega: number;
  sinOmega: number;
  /** sin((1−u)ω)/sin ω and sin(uω)/sin ω (the nlerp weights for the fallback). */
  weightFrom: number;
  weightTo: number;
  /**
   * 'slerp': the formula; 'nlerp-fallback': ω < 1e-6, where dividing by sin ω loses digits;
   * 'antipodal': the long way from q to −q (q₂ − (q₁·q₂)q₁ numerically zero, so no great circle
   * is picked by the inputs), a full turn about q₁'s body z axis ending at q₂.
   */
  method: 'slerp' | 'nlerp-fallback' | 'antipodal';
  result: Wxyz;
}

/**
 * Spherical linear interpolation: the rotation a fraction u of the way from `from` to `to`
 * along the great circle, at constant angular speed. Inputs need not be unit (they are
 * normalized). Near-equal inputs fall back to nlerp (never NaN).
 * @param u - in the closed interval [0, 1]; 0 gives `from`, 1 gives `to` (or −`to` on the short way).
 * @throws QuatError `OUT_OF_RANGE` for u outside [0, 1]; `ZERO_QUATERNION`; `NOT_FINITE`.
 */
export function slerp(from: QuaternionLike, to: QuaternionLike, u: number, options?: InterpolationOptions): Quaternion {
  // The common call, with no objects made for the arguments; anything else is checked below.
  if (options === undefined && typeof u === 'number' && Quaternion.made(from) && Quaternion.made(to)) return Quaternion.interpolate(false, from, to, u);
  return interpolateChecked(false, from, to, u, options);
}

/**
 * Normalized linear interpolation: normalize((1−u) q₁ + u q₂). Same path as slerp, cheaper,
 * not at constant speed.
 * @param u - in the closed interval [0, 1].
 * @throws QuatError `OUT_OF_RANGE`; `ZERO_QUATERNION` (also where the line passes through 0,
 *   q₂ = −q₁ on the long way at u = ½); `NOT_FINITE`.
 */
export function nlerp(from: QuaternionLike, to: QuaternionLike, u: number, options?: InterpolationOptions): Quaternion {
  if (options === undefined && typeof u === 'number' && Quaternion.made(from) && Quaternion.made(to)) return Quaternion.interpolate(true, from, to, u);
  return interpolateChecked(true, from, to, u, options);
}

/**
 * slerp or nlerp of any other arguments, checked. A function apart from slerp and nlerp
 * so that they stay small enough for V8 to inline into the caller's loop: with this path
 * written inside, slerp cost ~40 ns more a call on Node 20 (169–193 ns against 136–150,
 * three.js 71–85, in the bench's loop).
 */
function interpolateChecked(nlerp: boolean, from: QuaternionLike, to: QuaternionLike, u: number, options: InterpolationOptions | undefined): Quaternion {
  const [a, b, shortest] = args(from, to, u, options);
  const c = core();
  return resultQuaternion((nlerp ? c.q_nlerp : c.q_slerp)(a.w, a.x, a.y, a.z, b.w, b.x, b.y, b.z, u, shortest ? 1 : 0));
}

/**
 * {@link slerp} or {@link nlerp} written into `out`: no object is made, so an animation can
 * call it every frame (three.js `slerpQuaternions`, gl-matrix `quat.slerp(out, a, b, t)`).
 * `out` is returned; on an error it is left as it was.
 * @param out - a `Float64Array` of at least 4 numbers, written w, x, y, z; or an object with
 *   writable `w`, `x`, `y`, `z` (a `THREE.Quaternion`, a plain object): {@link QuaternionOut}.
 * @throws QuatError as {@link slerp}; `INVALID_ARGUMENT` for an `out` that is neither (or
 *   refuses a write: a frozen object, a Quaternion) and for another method.
 */
export function interpolateInto<T extends QuaternionOut>(
  out: T,
  method: 'slerp' | 'nlerp',
  from: QuaternionLike,
  to: QuaternionLike,
  u: number,
  options?: InterpolationOptions,
): T {
  if (!isQuaternionOut(out)) {
    throw new QuatError('INVALID_ARGUMENT', `out must be a Float64Array of at least 4 numbers or an object with w, x, y, z, got ${describe(out)}`);
  }
  if (method !== 'slerp' && method !== 'nlerp') throw new QuatError('INVALID_ARGUMENT', `method must be 'slerp' or 'nlerp', got ${describe(method)}`);
  // The common call as slerp's, with no objects made; anything else checked first.
  if (options === undefined && typeof u === 'number' && Quaternion.made(from) && Quaternion.made(to)) {
    return intoQuaternion(out, Quaternion.interpolated(method === 'nlerp', from, to, u));
  }
  const [a, b, shortest] = args(from, to, u, options);
  const c = core();
  check((method === 'slerp' ? c.q_slerp : c.q_nlerp)(a.w, a.x, a.y, a.z, b.w, b.x, b.y, b.z, u, shortest ? 1 : 0));
  return intoQuaternion(out, results());
}

/**
 * {@link slerp} with every intermediate value, for views that explain it.
 * @throws QuatError as {@link slerp}.
 */
export function traceSlerp(from: QuaternionLike, to: QuaternionLike, u: number, options?: InterpolationOptions): SlerpTrace {
  const [a, b, shortest] = args(from, to, u, options);
  textModule.get();
  const trace: unknown = trace_slerp(a.w, a.x, a.y, a.z, b.w, b.x, b.y, b.z, u, shortest);
  if (trace === undefined) throw textModule.error();
  return finite('the slerp trace', trace as SlerpTrace);
}
