// The great circles of the S³ view, as samples of unit quaternions (curves.ts projects them):
// the unit sphere of pure quaternions and the circles 1–i, 1–j, 1–k (drawn once), the circle
// through q₁ and q₂ that slerp runs along, and the double cover's circle of rotations about n.
import { Quaternion, slerp, traceSlerp } from '../../index.js';
import type { Curve } from './curves.js';

type V3 = [number, number, number];

/** Samples per great circle (per arc of the long way round). */
export const CIRCLE_SAMPLES = 121;
/** Meridians and parallels of the sphere of pure quaternions, each. */
export const SPHERE_LINES = 5;
const FOUR_PI = 4 * Math.PI;

/** The curves these fill: the hypersphere's scene, as far as they need it. */
export interface CircleScene {
  sphere: Curve;
  /** The great circles 1–i, 1–j, 1–k. */
  circles: Curve[];
  short: Curve;
  long: Curve;
}

/** The unit sphere of pure quaternions and the great circles 1–i, 1–j, 1–k, as samples (once). */
export function setFixedCurves(scene: CircleScene): void {
  const around = (axis: V3, turns: number, start: Quaternion | undefined, out: Float64Array, offset: number) => {
    for (let k = 0; k < CIRCLE_SAMPLES; k++) {
      const turn = Quaternion.fromAxisAngle(axis, (turns * 2 * Math.PI * k) / (CIRCLE_SAMPLES - 1));
      // A point of a great circle through 1: (cos s, sin s · axis); else `start` turned about the axis.
      const q = start ? Quaternion.fromScalarVector(0, turn.rotate([start.x, start.y, start.z])) : turn;
      out.set(q.toArray('wxyz'), offset + 4 * k);
    }
  };
  ([[1, 0, 0], [0, 1, 0], [0, 0, 1]] as V3[]).forEach((e, i) => {
    const circle = new Float64Array(CIRCLE_SAMPLES * 4);
    // Angle 4π: the quaternion angle s = θ/2 goes once around the circle.
    around(e, 2, undefined, circle, 0);
    scene.circles[i].setSamples(circle);
  });
  // Meridians (half circles from the pole, turned about z) and parallels (circles about z).
  const sphere = new Float64Array(SPHERE_LINES * 2 * CIRCLE_SAMPLES * 4);
  const sphereBreaks = new Uint8Array(SPHERE_LINES * 2 * CIRCLE_SAMPLES);
  for (let i = 0; i < SPHERE_LINES; i++) {
    const meridianStart = Quaternion.fromAxisAngle([0, 0, 1], (Math.PI * i) / SPHERE_LINES).rotate([1, 0, 0]);
    around([-meridianStart[1], meridianStart[0], 0], 1, Quaternion.fromWXYZ(0, 0, 0, 1), sphere, i * CIRCLE_SAMPLES * 4);
    const parallelStart = Quaternion.fromAxisAngle([0, 1, 0], (Math.PI * (i + 1)) / (SPHERE_LINES + 1)).rotate([0, 0, 1]);
    around([0, 0, 1], 1, Quaternion.fromWXYZ(0, ...parallelStart), sphere, (SPHERE_LINES + i) * CIRCLE_SAMPLES * 4);
  }
  for (let i = 1; i <= 2 * SPHERE_LINES; i++) sphereBreaks[i * CIRCLE_SAMPLES - 1] = 1;
  scene.sphere.setSamples(sphere, sphereBreaks);
}

/** The great circle through q₁ and q₂: the arc slerp takes (solid) and the rest (dashed). */
export function setSlerpCircle(scene: CircleScene, from: Quaternion, to: Quaternion): void {
  let trace;
  try {
    trace = traceSlerp(from, to, 0);
  } catch {
    return; // the element reports it
  }
  const a = Quaternion.fromWXYZ(trace.fromUnit.w, trace.fromUnit.x, trace.fromUnit.y, trace.fromUnit.z);
  const b = Quaternion.fromWXYZ(trace.toUsed.w, trace.toUsed.x, trace.toUsed.y, trace.toUsed.z);
  // q₁ = ±q₂: every great circle through q₁ passes q₂; none is drawn.
  const degenerate = trace.method !== 'slerp';
  scene.short.object.visible = scene.long.object.visible = !degenerate;
  if (degenerate) return;
  const arc = (x: Quaternion, y: Quaternion, out: Float64Array, offset: number) => {
    for (let k = 0; k < CIRCLE_SAMPLES; k++) out.set(slerp(x, y, k / (CIRCLE_SAMPLES - 1), { shortest: false }).toArray('wxyz'), offset + 4 * k);
  };
  const short = new Float64Array(CIRCLE_SAMPLES * 4);
  arc(a, b, short, 0);
  scene.short.setSamples(short);
  // b → −a → −b → a: three arcs of the raw formula, each less than half the circle.
  const long = new Float64Array(3 * CIRCLE_SAMPLES * 4);
  const [na, nb] = [a.scale(-1), b.scale(-1)];
  arc(b, na, long, 0);
  arc(na, nb, long, CIRCLE_SAMPLES * 4);
  arc(nb, a, long, 2 * CIRCLE_SAMPLES * 4);
  scene.long.setSamples(long);
  scene.short.update(Quaternion.identity(), 'none');
  scene.long.update(Quaternion.identity(), 'none');
}

/** Double cover: the great circle of the rotations about n (projected: the line along n). */
export function setDoubleCoverCircle(scene: CircleScene, axis: V3): void {
  const samples = new Float64Array(CIRCLE_SAMPLES * 4);
  for (let k = 0; k < CIRCLE_SAMPLES; k++) samples.set(Quaternion.fromAxisAngle(axis, (FOUR_PI * k) / (CIRCLE_SAMPLES - 1)).toArray('wxyz'), 4 * k);
  scene.short.setSamples(samples);
  scene.short.update(Quaternion.identity(), 'none');
  scene.long.object.visible = false;
}
