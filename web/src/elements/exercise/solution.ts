// What the element shows of each exercise type besides the core's prompt and part words:
// its title, hints and worked solution (adding a type: crate/src/exercise and this file).
// Worked solutions, step by step, every value from the core (its traces, the parts'
// solutions): nothing is computed here but TeX. Each step has the id that a diagnosis points
// at (`data-step`), so the student's wrong step can be marked.
import { type Exercise, Quaternion, type RotationDerivation, type RotationStep, deriveProduct, deriveRotation, toDegrees, traceSlerp } from '../../index.js';
import { matrixTex, numberTex, quaternionTex, vectorTex } from '../../core/exercise.js';
import { MATRIX_COLUMNS } from '../shared/matrix-columns.js';
import { productContent } from '../shared/steps.js';
import { ExactNumbers } from '../shared/tex.js';

const EXACT = new ExactNumbers();

/** One step of a worked solution, as TeX. */
export interface SolutionStep {
  id: string;
  title: string;
  tex: string;
  note?: string;
}

type V = readonly number[];
const q4 = (v: V) => Quaternion.fromWXYZ(v[0], v[1], v[2], v[3]);
const arr = (q: { w: number; x: number; y: number; z: number }) => [q.w, q.x, q.y, q.z];
const given = (ex: Exercise, name: string) => ex.given.find((g) => g.name === name)?.values ?? [];
const deg = (radians: number) => `${numberTex(Math.round(toDegrees(radians) * 1e6) / 1e6)}^\\circ`;

/** A step of the core's derivation of q p q⁻¹ (any v: the steps taken are about q alone). */
function derivationStep<I extends RotationStep['id']>(rotation: Parameters<typeof deriveRotation>[0], id: I): Extract<RotationStep, { id: I }> {
  return deriveRotation(rotation, [1, 0, 0]).steps.find((s) => s.id === id) as Extract<RotationStep, { id: I }>;
}

function axisSteps(axis: V, angle: V, suffix = ''): SolutionStep[] {
  const rotation = { axis: axis as [number, number, number], angle: angle[0] };
  const { length, unit: n } = derivationStep(rotation, 'axis');
  const { half, cos, sin } = derivationStep(rotation, 'half-angle');
  return [
    {
      id: 'axis',
      title: `Normalize the axis${suffix}`,
      tex: `\\hat n = \\frac{\\mathbf a}{\\lVert \\mathbf a \\rVert} = \\frac{${vectorTex(axis)}}{${numberTex(length)}} = ${vectorTex(n)}`,
      note: length === 1 ? 'Already a unit vector.' : 'q = (cos θ/2, sin θ/2 · n) needs a unit axis.',
    },
    {
      id: 'half-angle',
      title: `Half the angle${suffix}`,
      tex: `\\tfrac{\\theta}{2} = ${deg(half)},\\quad \\cos\\tfrac{\\theta}{2} = ${numberTex(cos)},\\quad \\sin\\tfrac{\\theta}{2} = ${numberTex(sin)}`,
      note: 'sin and cos take radians: θ/2 here is ' + `${(Math.round(half * 1e4) / 1e4).toString()} rad.`,
    },
  ];
}

/** A Hamilton product, expanded by the one writer the derivations use, in exact numbers. */
function productStep(id: string, title: string, a: Quaternion, b: Quaternion, left: string, right: string): SolutionStep {
  const { formula, substituted, result } = productContent(deriveProduct(a, b), EXACT, left, right, '');
  return { id, title, tex: `\\begin{gathered} ${formula}\\\\ ${substituted}\\\\ ${result} \\end{gathered}` };
}

/** The steps of an exercise's worked solution (rotate-vector uses {@link rotationDerivation}). */
export function solutionSteps(ex: Exercise): SolutionStep[] {
  const sol = (k: number) => ex.parts[k].solution;
  switch (ex.type) {
    case 'axis-angle-to-quaternion':
      return [
        ...axisSteps(given(ex, 'axis'), given(ex, 'angle')),
        { id: 'q', title: 'The quaternion', tex: `q = \\left(\\cos\\tfrac{\\theta}{2},\\ \\sin\\tfrac{\\theta}{2}\\,\\hat n\\right) = ${quaternionTex(sol(0))}`, note: '−q is the same rotation, and also right.' },
      ];
    case 'multiply': {
      const [a, b] = [q4(given(ex, 'q1')), q4(given(ex, 'q2'))];
      const t = deriveProduct(a, b);
      return [
        { id: 'scalar', title: 'The real part', tex: `s s' - \\mathbf v\\cdot\\mathbf v' = ${numberTex(t.scalarProduct)} - (${numberTex(t.dot)}) = ${numberTex(t.product.w)}` },
        {
          id: 'vector',
          title: 'The vector part',
          tex: `\\mathbf v\\times\\mathbf v' + s\\mathbf v' + s'\\mathbf v = ${vectorTex(t.cross)} + ${vectorTex(t.leftScalarRightVector)} + ${vectorTex(t.rightScalarLeftVector)}`,
          note: 'v × v′, in this order: the cross product is why q₁q₂ ≠ q₂q₁.',
        },
        { id: 'product', title: 'The product', tex: `q_1 q_2 = ${quaternionTex(sol(0))}` },
      ];
    }
    case 'inverse': {
      const { squares, normSquared: n2 } = derivationStep(q4(given(ex, 'q')), 'norm-squared');
      return [
        { id: 'conjugate', title: 'The conjugate', tex: `q^* = (s,\\ -\\mathbf v) = ${quaternionTex(sol(0))}` },
        { id: 'norm-squared', title: 'The squared norm', tex: `\\lVert q \\rVert^2 = q\\,q^* = ${squares.map((c) => numberTex(c)).join(' + ')} = ${numberTex(n2)}` },
        { id: 'norm', title: 'The norm', tex: `\\lVert q \\rVert = \\sqrt{${numberTex(n2)}} = ${numberTex(sol(1)[0])}` },
        { id: 'inverse', title: 'The inverse', tex: `q^{-1} = \\frac{q^*}{\\lVert q \\rVert^2} = \\frac{${quaternionTex(sol(0))}}{${numberTex(n2)}} = ${quaternionTex(sol(2))}`, note: 'Divide by ‖q‖², not ‖q‖: then q q⁻¹ = 1.' },
      ];
    }
    case 'compose': {
      // q = q₁q₂: q₂ is applied first, then q₁.
      const rot = (n: '1' | '2') =>
        ex.given.some((g) => g.name === `q${n}`)
          ? q4(given(ex, `q${n}`))
          : Quaternion.fromAxisAngle(given(ex, `axis${n}`) as [number, number, number], given(ex, `angle${n}`)[0]);
      const [q1, q2] = [rot('1'), rot('2')];
      return [
        { id: 'q1', title: 'q₁, the rotation applied second', tex: `q_1 = ${quaternionTex(q1.toArray('wxyz'))}` },
        { id: 'q2', title: 'q₂, the rotation applied first', tex: `q_2 = ${quaternionTex(q2.toArray('wxyz'))}` },
        { ...productStep('product', 'Compose: q = q₁q₂', q1, q2, 'q_1', 'q_2'), note: 'q₁q₂ applies q₂ first, then q₁: q₁(q₂ p q₂⁻¹)q₁⁻¹. The right factor acts first.' },
      ];
    }
    case 'to-matrix': {
      const [s, x, y, z] = given(ex, 'q');
      return [
        { id: 'q', title: 'The components', tex: `s = ${numberTex(s)},\\ x = ${numberTex(x)},\\ y = ${numberTex(y)},\\ z = ${numberTex(z)}` },
        {
          id: 'matrix',
          title: 'The rotation matrix',
          tex:
            `M = \\begin{pmatrix} 1 - 2(y^2 + z^2) & 2xy - 2sz & 2xz + 2sy \\\\ 2xy + 2sz & 1 - 2(x^2 + z^2) & 2yz - 2sx \\\\ 2xz - 2sy & 2yz + 2sx & 1 - 2(x^2 + y^2) \\end{pmatrix}` +
            `\\\\ = ${matrixTex(sol(0))}`,
          note: MATRIX_COLUMNS,
        },
      ];
    }
    case 'slerp': {
      const t = traceSlerp(q4(given(ex, 'q1')), q4(given(ex, 'q2')), given(ex, 'u')[0]);
      return [
        {
          id: 'dot',
          title: 'The dot product',
          tex: `q_1\\cdot q_2 = ${numberTex(t.dot)}${t.negated ? `\\ < 0 \\Rightarrow q_2 \\to -q_2 = ${quaternionTex(arr(t.toUsed))}` : ''}`,
          note: t.negated ? 'Negative: −q₂ is the same rotation and takes the short way.' : 'Not negative: the short way as it is.',
        },
        { id: 'omega', title: 'The angle on the sphere', tex: `\\omega = \\arccos(q_1\\cdot q_2) = ${deg(t.omega)},\\quad \\sin\\omega = ${numberTex(t.sinOmega)}`, note: 'ω is the angle on the sphere, already half the rotation angle between the two orientations: use it as it is.' },
        { id: 'weights', title: 'The weights', tex: `\\frac{\\sin((1-u)\\omega)}{\\sin\\omega} = ${numberTex(t.weightFrom)},\\quad \\frac{\\sin(u\\omega)}{\\sin\\omega} = ${numberTex(t.weightTo)}` },
        { id: 'result', title: 'The value', tex: `\\operatorname{slerp}(q_1, q_2, u) = ${quaternionTex(sol(0))}` },
      ];
    }
    case 'quaternion-to-axis-angle': {
      const q = q4(given(ex, 'q'));
      const n = q.norm();
      const normalized = q.normalize();
      // −q is the same rotation; with w ≥ 0 the angle comes out in [0°, 180°].
      const flip = normalized.w < 0;
      const unit = flip ? normalized.scale(-1) : normalized;
      const v = Quaternion.fromWXYZ(0, unit.x, unit.y, unit.z).norm(); // ‖v‖
      const shown = n === 1 ? '' : `,\\quad \\hat q = \\frac{q}{\\lVert q \\rVert} = ${quaternionTex(normalized.toArray('wxyz'))}`;
      const flipped = flip ? `,\\quad w < 0:\\ -\\hat q = ${quaternionTex(unit.toArray('wxyz'))}` : '';
      return [
        {
          id: 'normalize',
          title: 'Normalize',
          tex: `\\lVert q \\rVert = ${numberTex(n)}${shown}${flipped}`,
          ...(flip ? { note: 'w < 0: −q is the same rotation, and with w ≥ 0 the angle comes out between 0° and 180°.' } : {}),
        },
        { id: 'angle', title: 'The angle', tex: `\\theta = 2\\operatorname{atan2}(\\lVert\\mathbf v\\rVert,\\ w) = 2\\operatorname{atan2}(${numberTex(v)},\\ ${numberTex(unit.w)}) = ${deg(sol(0)[0])}`, note: 'Twice the angle of w = cos(θ/2).' },
        { id: 'axis', title: 'The axis', tex: `\\hat n = \\frac{\\mathbf v}{\\lVert\\mathbf v\\rVert} = ${vectorTex(sol(1))}`, note: 'θ about n and −θ (or 360° − θ) about −n are the same rotation.' },
      ];
    }
    case 'rotate-vector':
      return [];
  }
}

/** The core's derivation of q p q⁻¹ for a rotate-vector exercise. */
export function rotationDerivation(ex: Exercise): RotationDerivation {
  const v = given(ex, 'v') as [number, number, number];
  if (ex.given.some((g) => g.name === 'q')) return deriveRotation(q4(given(ex, 'q')), v);
  return deriveRotation({ axis: given(ex, 'axis') as [number, number, number], angle: given(ex, 'angle')[0] }, v);
}

/** Each type's title, and its hints from a nudge to most of the way (its steps: {@link solutionSteps}). */
export const EXERCISE_WORDS: Record<Exercise['type'], { title: string; hints: readonly string[] }> = {
  'axis-angle-to-quaternion': { title: 'Axis and angle to a quaternion', hints: ['q = (cos θ/2, sin θ/2 · n), with n a unit vector.', 'First divide the axis by its length; then take half the angle.', 'cos and sin of 30°, 45°, 60°, 90° are ½, √2/2, √3/2, 1 (and 0).'] },
  'multiply': { title: 'Multiply two quaternions', hints: ['q q′ = (s s′ − v·v′, v × v′ + s v′ + s′ v).', 'The real part has a minus: i² = j² = k² = −1.', 'Keep the order: v × v′, with v from q₁.'] },
  'inverse': { title: 'Conjugate, norm and inverse', hints: ['The conjugate negates only the vector part.', '‖q‖ = √(s² + x² + y² + z²).', 'q⁻¹ = q*/‖q‖²: divide by the squared norm.'] },
  'rotate-vector': { title: 'Rotate a vector', hints: ['Write v as p = (0, v) and build q from the axis and half the angle.', 'Compute q p first, then (q p) q⁻¹; for a unit q, q⁻¹ = q*.', 'The result has real part 0; its vector part is v′, as long as v.'] },
  'compose': { title: 'Compose two rotations', hints: ['Build q₁ and q₂ from their axes and half angles.', 'q₂ is applied first, so it goes on the right: q = q₁q₂.', 'Multiply with (s s′ − v·v′, v × v′ + s v′ + s′ v), v from q₁ and v′ from q₂.'] },
  'to-matrix': { title: 'Quaternion to rotation matrix', hints: ['Read s (= w), x, y, z from q.', 'The diagonal is 1 − 2(y² + z²), 1 − 2(x² + z²), 1 − 2(x² + y²).', 'Row 1 is (1 − 2(y² + z²), 2xy − 2sz, 2xz + 2sy).'] },
  'slerp': { title: 'Slerp between two rotations', hints: ['Compute q₁·q₂ first; if it is negative, negate q₂.', 'ω = arccos(q₁·q₂) is the angle between them on the unit sphere.', 'slerp = q₁ sin((1−u)ω)/sin ω + q₂ sin(uω)/sin ω.'] },
  'quaternion-to-axis-angle': { title: 'Quaternion to axis and angle', hints: ['If q is not unit, normalize it first.', 'w = cos(θ/2), so θ = 2·arccos(w).', 'n = v/‖v‖; write the angle with a unit (120° or 2π/3).'] },
};
