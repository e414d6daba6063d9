// The readouts of <quatlab-euler> in words and numbers: q in either component order (with the
// libraries that use each), the 3×3 matrix, axis–angle, the two readings of the same letters,
// what a user of each library writes, and the view's text description.
import { type EulerFrame, type EulerOrder, type Quaternion, toDegrees } from '../../index.js';
import { degreesText } from '../shared/angles.js';
import { intrinsicReading, isProper } from './lock.js';

export type AngleDisplay = 'deg' | 'rad';
export type ComponentDisplay = 'wxyz' | 'xyzw';

/** What each library stores and assumes: its component order, frame of its Euler letters, handedness. */
export const LIBRARY_PRESETS = {
  scipy: { name: 'SciPy', order: 'xyzw', words: 'SciPy: as_quat() gives x, y, z, w (scalar last; scalar_first=True for w first); from_euler reads upper-case letters intrinsic, lower-case extrinsic; right-handed, active.' },
  three: { name: 'three.js', order: 'xyzw', words: 'three.js: Quaternion has x, y, z, w (toArray in that order); Euler orders are intrinsic, the angles given by axis (x, y, z); right-handed, y up.' },
  unity: { name: 'Unity', order: 'xyzw', words: 'Unity: Quaternion(x, y, z, w); eulerAngles turn about z, then x, then y about the fixed axes (extrinsic ZXY = intrinsic YXZ), in degrees; left-handed, y up, so a positive angle turns clockwise seen from the axis\'s tip.' },
  ros: { name: 'ROS', order: 'xyzw', words: 'ROS: geometry_msgs/Quaternion is x, y, z, w; tf\'s roll, pitch, yaw turn about the fixed x, then y, then z (extrinsic XYZ = intrinsic ZYX); right-handed, z up (REP 103).' },
  eigen: { name: 'Eigen', order: 'wxyz', words: 'Eigen: the constructor Quaterniond(w, x, y, z) takes w first, but coeffs() stores x, y, z, w; eulerAngles(a0, a1, a2) is intrinsic; right-handed.' },
  glam: { name: 'glam', order: 'xyzw', words: 'glam: Quat stores x, y, z, w (from_xyzw); EulerRot::XYZ is intrinsic, XYZEx extrinsic; right-handed (it assumes no up axis).' },
} as const satisfies Record<string, { name: string; order: ComponentDisplay; words: string }>;
export type LibraryPreset = keyof typeof LIBRARY_PRESETS;

const fixed = (x: number, digits = 4) => {
  const s = (Math.abs(x) < 0.5 * 10 ** -digits ? 0 : x).toFixed(digits);
  return s.startsWith('-') ? `−${s.slice(1)}` : s;
};

/** An angle as the readout shows it. */
export function angleText(radians: number, unit: AngleDisplay): string {
  return unit === 'deg' ? `${degreesText(toDegrees(radians))}°` : `${fixed(radians)} rad`;
}

/** q in the display order: `(w, x, y, z) = (…)` or `(x, y, z, w) = (…)`. */
export function quaternionText(q: Quaternion, order: ComponentDisplay): string {
  const [names, values] = order === 'wxyz' ? ['w, x, y, z', [q.w, q.x, q.y, q.z]] : ['x, y, z, w', [q.x, q.y, q.z, q.w]];
  return `(${names}) = (${values.map((v) => fixed(v)).join(', ')})`;
}

/** The 3×3 rotation matrix, rows (from the column-major 4×4). */
export function matrixRows(q: Quaternion): number[][] {
  const m = q.toMatrix4();
  return [0, 1, 2].map((r) => [0, 1, 2].map((c) => m[c * 4 + r]));
}

export function axisAngleText(q: Quaternion, unit: AngleDisplay): string {
  const { axis, angle } = q.toAxisAngle();
  if (angle < 1e-12) return 'no turn (the identity)';
  return `${angleText(angle, unit)} about (${axis.map((v) => fixed(v)).join(', ')})`;
}

/** `x-y′-z″` for an intrinsic sequence, `X-Y-Z` for an extrinsic one (the fixed axes, capitals). */
export function sequenceName(order: EulerOrder, frame: EulerFrame): string {
  return frame === 'intrinsic' ? [...order].map((a, k) => `${a.toLowerCase()}${['', '′', '″'][k]}`).join('-') : [...order].join('-');
}

/**
 * The two readings of the same rotation: intrinsic x-y′-z″(a, b, c) = extrinsic Z-Y-X(c, b, a),
 * with the current angles.
 */
export function readingsText(order: EulerOrder, frame: EulerFrame, angles: readonly number[], unit: AngleDisplay): string {
  const other: EulerFrame = frame === 'intrinsic' ? 'extrinsic' : 'intrinsic';
  const otherOrder = [...order].reverse().join('') as EulerOrder; // the same letters read the other way
  const otherAngles = [angles[2], angles[1], angles[0]];
  const list = (a: readonly number[]) => a.map((x) => angleText(x, unit)).join(', ');
  return `${frame} ${sequenceName(order, frame)}(${list(angles)}) = ${other} ${sequenceName(otherOrder, other)}(${list(otherAngles)})`;
}

/** What a user of each library writes for this order and frame (the sentence each needs). */
export function librarySentences(order: EulerOrder, frame: EulerFrame): string[] {
  const intrinsic = intrinsicReading(order, frame, [0, 0, 0]).order;
  const extrinsic = [...intrinsic].reverse().join('');
  const proper = isProper(order);
  return [
    `SciPy: Rotation.from_euler('${frame === 'intrinsic' ? order : order.toLowerCase()}', [a, b, c]) — upper case is intrinsic, lower case extrinsic; the same rotation is from_euler('${frame === 'intrinsic' ? extrinsic.toLowerCase() : intrinsic}', [c, b, a]).`,
    proper
      ? `three.js: Euler has no proper Euler orders; MathUtils.setQuaternionFromProperEuler(q, ${frame === 'intrinsic' ? 'a, b, c' : 'c, b, a'}, '${intrinsic}') (intrinsic).`
      : `three.js: new Euler(…, '${intrinsic}') is intrinsic ${intrinsic} with the angles by axis x, y, z${frame === 'extrinsic' ? ` (extrinsic ${order} read backwards)` : ''}.`,
    `glam: EulerRot::${order}${frame === 'extrinsic' ? 'Ex' : ''} (no suffix: intrinsic; Ex: extrinsic), angles in sequence order.`,
    `gl-matrix: quat.fromEuler(out, x, y, z) is only intrinsic ZYX (= extrinsic XYZ), in degrees; otherwise quat.rotate${[...intrinsic].join('/rotate')} in turn.`,
  ];
}

/** The 3D view in words, for screen readers (its canvas is an image to them). */
export function viewWords(order: EulerOrder, frame: EulerFrame, angles: readonly number[], q: Quaternion, locked: boolean): string {
  const i = intrinsicReading(order, frame, angles);
  const names = ['outer', 'middle', 'inner'];
  const rings = [...i.order].map((axis, k) => `the ${names[k]} ring turns ${angleText(i.angles[k], 'deg')} about ${axis.toLowerCase()}${['', '′', '″'][k]}`).join(', ');
  const lock = locked ? ' Gimbal lock: the outer and inner rings\' axes coincide, so only the sum (or difference) of their angles is determined.' : '';
  return `Three gimbal rings of ${frame} ${order}: ${rings}; the body inside has the orientation q ${quaternionText(q, 'wxyz')}.${lock}`;
}

/** The note at lock: what is lost, and why a quaternion has no such point. */
export function lockWords(order: EulerOrder, frame: EulerFrame): string {
  const proper = isProper(order);
  const singular = proper ? '0° or 180°' : '±90°';
  return `Gimbal lock: the middle angle is within 1° of ${singular}, so the first and third axes (nearly) coincide: only the sum or the difference (by the sign of the middle angle's sine or cosine) of the first and third angles is determined, and no ring can turn about the axis perpendicular to the rings (the lost axis). ` +
    `It is a property of the angles, not of the rotation: a quaternion covers every orientation smoothly (S³ has no such point), so q moves evenly where the ${frame} ${order} angles jump.`;
}
