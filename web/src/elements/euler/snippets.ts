// Copy-as-code: the same rotation built in three.js, gl-matrix, glam and SciPy, each in that
// library's own order and angle conventions, each ending with the quaternion in `q`. Plain
// strings from plain numbers (no core call): the node tests run them (three.js, gl-matrix),
// a Rust test runs the glam ones (crate/tests/euler_snippets.rs) and python3 the SciPy ones.
import type { EulerFrame, EulerOrder } from '../../core/conventions.js';

/** One snippet per library; each is self-contained (its imports included) and ends with the quaternion in `q`. */
export interface EulerSnippets {
  /** three.js (`Euler` for the Tait–Bryan orders, `MathUtils.setQuaternionFromProperEuler` for the proper ones). */
  three: string;
  /** gl-matrix 3.4 (`quat.fromEuler` for its one order, `quat.rotateX/Y/Z` for the others). */
  glMatrix: string;
  /** glam, Rust (`DQuat::from_euler` with `EulerRot`, which has all 24). */
  glam: string;
  /** SciPy (`Rotation.from_euler`: upper-case letters intrinsic, lower-case extrinsic). */
  scipy: string;
}

/** The library names of {@link EulerSnippets}, in the order the element shows them. */
export const SNIPPET_LIBRARIES = ['three', 'glMatrix', 'glam', 'scipy'] as const;

/** A number as code: the shortest text that reads back as the same double. */
function num(x: number): string {
  const s = String(Object.is(x, -0) ? 0 : x);
  return s;
}

/** A Rust f64 literal (always with a point or exponent, so it is a float). */
function f64(x: number): string {
  const s = num(x);
  return /[.eE]/.test(s) ? s : `${s}.0`;
}

/** The sequence read the other way round: extrinsic ABC(a, b, c) is intrinsic CBA(c, b, a). */
function asIntrinsic(order: EulerOrder, frame: EulerFrame, angles: readonly number[]): { order: string; angles: number[] } {
  if (frame === 'intrinsic') return { order, angles: [...angles] };
  return { order: [...order].reverse().join(''), angles: [...angles].reverse() };
}

const isProper = (order: string) => order[0] === order[2];

function three(order: EulerOrder, frame: EulerFrame, angles: readonly number[]): string {
  const i = asIntrinsic(order, frame, angles);
  const via = frame === 'extrinsic' ? `// extrinsic ${order}(a, b, c) is intrinsic ${i.order}(c, b, a): three.js reads its orders intrinsic\n` : '';
  if (isProper(i.order)) {
    return `import { MathUtils, Quaternion } from 'three';
${via}// three.js's Euler has no proper Euler orders; MathUtils has them (intrinsic, radians, in sequence order)
const q = new Quaternion();
MathUtils.setQuaternionFromProperEuler(q, ${i.angles.map(num).join(', ')}, '${i.order}');
`;
  }
  // Euler(x, y, z, order): the angles by axis, whatever the order.
  const byAxis = [0, 0, 0];
  [...i.order].forEach((axis, k) => (byAxis['XYZ'.indexOf(axis)] = i.angles[k]));
  return `import { Euler, Quaternion } from 'three';
${via}// Euler takes the angles by axis (x, y, z), radians, and the order apart (intrinsic)
const q = new Quaternion().setFromEuler(new Euler(${byAxis.map(num).join(', ')}, '${i.order}'));
`;
}

function glMatrix(order: EulerOrder, frame: EulerFrame, angles: readonly number[]): string {
  const i = asIntrinsic(order, frame, angles);
  if (i.order === 'ZYX') {
    // quat.fromEuler(out, x, y, z) is z, then y, then x about the moving axes, in degrees.
    const [z, y, x] = i.angles.map((a) => (a * 180) / Math.PI);
    return `import { quat } from 'gl-matrix';
// gl-matrix 3.4's quat.fromEuler has one order: z, then y, then x about the moving axes
// (intrinsic ZYX = extrinsic XYZ), angles by axis, in DEGREES
const q = quat.fromEuler(quat.create(), ${num(x)}, ${num(y)}, ${num(z)});
`;
  }
  const turns = [...i.order].map((axis, k) => `quat.rotate${axis}(q, q, ${num(i.angles[k])});`).join('\n');
  const via = frame === 'extrinsic' ? ` (extrinsic ${order}(a, b, c) is intrinsic ${i.order}(c, b, a))` : '';
  return `import { quat } from 'gl-matrix';
// quat.rotateX/Y/Z(q, q, rad) turns about q's own (moving) axis: intrinsic${via}, radians
const q = quat.create();
${turns}
`;
}

function glam(order: EulerOrder, frame: EulerFrame, angles: readonly number[]): string {
  const rot = `${order}${frame === 'extrinsic' ? 'Ex' : ''}`;
  return `use glam::{DQuat, EulerRot};
// EulerRot::${order} is intrinsic, ${order}Ex extrinsic; angles in sequence order, radians (Quat for f32)
let q = DQuat::from_euler(EulerRot::${rot}, ${angles.map(f64).join(', ')});
`;
}

function scipy(order: EulerOrder, frame: EulerFrame, angles: readonly number[]): string {
  const seq = frame === 'intrinsic' ? order : order.toLowerCase();
  return `from scipy.spatial.transform import Rotation
# upper-case letters: intrinsic; lower-case: extrinsic; angles in sequence order, radians
# as_quat() is x, y, z, w (scalar last) unless scalar_first=True
q = Rotation.from_euler('${seq}', [${angles.map(num).join(', ')}]).as_quat()
`;
}

/**
 * The four snippets for the rotation `angles` (radians, in the order of the sequence) about
 * the axes of `order` in `frame`: the quaternion core `Quaternion.fromEuler(angles, order, frame)` gives.
 */
export function eulerSnippets(order: EulerOrder, frame: EulerFrame, angles: readonly [number, number, number]): EulerSnippets {
  return { three: three(order, frame, angles), glMatrix: glMatrix(order, frame, angles), glam: glam(order, frame, angles), scipy: scipy(order, frame, angles) };
}
