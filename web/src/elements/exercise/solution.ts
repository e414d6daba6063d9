// What the element shows of each exercise type besides the core's prompt and part words:
// its title, hints and worked solution, one record per type (EXERCISE_WORDS).
// Worked solutions, step by step, every value from the core (its traces, the parts'
// solutions): nothing is computed here but TeX. Each step has the id that a diagnosis points
// at (`data-step`), so the student's wrong step can be marked.
import { type Exercise, type ExerciseType, Quaternion, type RotationDerivation, type RotationStep, deriveProduct, deriveRotation, toDegrees, traceSlerp } from '../../index.js';
import { ExactNumbers, decimalText, matrixTex, numberTex, numberText, quaternionTex, quaternionText, vectorTex, vectorText } from '../../core/format.js';
import { MATRIX_COLUMNS } from '../shared/matrix-columns.js';
import { productContent } from '../shared/steps.js';
import { eulerHints, eulerSolutionSteps } from './euler-solution.js';
import type { SolutionStep } from './solution-step.js';

const EXACT = new ExactNumbers();

/** One step of a worked solution, as TeX. */
export type { SolutionStep } from './solution-step.js';

type V = readonly number[];
const q4 = (v: V) => Quaternion.fromWXYZ(v[0], v[1], v[2], v[3]);
const arr = (q: { w: number; x: number; y: number; z: number }) => [q.w, q.x, q.y, q.z];
const sol = (ex: Exercise, k: number) => ex.parts[k].solution;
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
      note: `sin and cos take radians: θ/2 here is ${decimalText(half)} rad.`,
    },
  ];
}

/** A Hamilton product, expanded by the one writer the derivations use, in exact numbers. */
function productStep(id: string, title: string, a: Quaternion, b: Quaternion, left: string, right: string): SolutionStep {
  const { formula, substituted, result } = productContent(deriveProduct(a, b), EXACT, left, right, '');
  return { id, title, tex: `\\begin{gathered} ${formula}\\\\ ${substituted}\\\\ ${result} \\end{gathered}` };
}

/** q₁ and q₂ of a compose exercise, given or built by the core from axis and angle. */
function composeFactors(ex: Exercise): [Quaternion, Quaternion] {
  const rot = (n: '1' | '2') =>
    ex.given.some((g) => g.name === `q${n}`)
      ? q4(given(ex, `q${n}`))
      : Quaternion.fromAxisAngle(given(ex, `axis${n}`) as [number, number, number], given(ex, `angle${n}`)[0]);
  return [rot('1'), rot('2')];
}

/** The steps of an exercise's worked solution (rotate-vector shows {@link rotationDerivation}). */
export function solutionSteps(ex: Exercise): SolutionStep[] {
  return EXERCISE_WORDS[ex.type].steps(ex);
}

/** The core's derivation of q p q⁻¹ for a rotate-vector exercise. */
export function rotationDerivation(ex: Exercise): RotationDerivation {
  const v = given(ex, 'v') as [number, number, number];
  if (ex.given.some((g) => g.name === 'q')) return deriveRotation(q4(given(ex, 'q')), v);
  return deriveRotation({ axis: given(ex, 'axis') as [number, number, number], angle: given(ex, 'angle')[0] }, v);
}

// Plain text for the hints (exact where nice).
const num = (x: number) => numberText(x);
const vec = (v: V) => vectorText(v);
const quat = (q: V) => quaternionText(q);
const degText = (radians: number) => `${num(Math.round(toDegrees(radians) * 1e6) / 1e6)}°`;

/** What the element shows of an exercise type: the words of its record (see {@link EXERCISE_WORDS}). */
export interface TypeSolution {
  /** The heading of the exercise. */
  title: string;
  /** The hints, one idea each: where to start, the next idea, then most of the computation with this problem's numbers (none restates the prompt or a mistake's words). */
  hints(ex: Exercise): string[];
  /** The worked solution, step by step (none where the core's derivation is shown: {@link derivation}). */
  steps(ex: Exercise): SolutionStep[];
  /** The core's derivation of q p q⁻¹ shown as the worked solution, for rotate-vector. */
  derivation?(ex: Exercise): RotationDerivation;
  /** What a wrong answer no known mistake explains is not, where its part has no words of its own. */
  unmatched?: string;
}

/**
 * Each exercise type's title, hints and worked solution, one record per type (adding a type:
 * its Rust file, its words in core/exercise-type-words.ts and its record here; tsc fails for
 * a type without one). Every number is the core's (the exercise's given values, its traces
 * and derivations, the parts' solutions): nothing is computed here but TeX and text.
 */
export const EXERCISE_WORDS: Record<ExerciseType, TypeSolution> = {
  'axis-angle-to-quaternion': {
    title: 'Axis and angle to a quaternion',
    steps(ex) {
      return [
        ...axisSteps(given(ex, 'axis'), given(ex, 'angle')),
        { id: 'q', title: 'The quaternion', tex: `q = \\left(\\cos\\tfrac{\\theta}{2},\\ \\sin\\tfrac{\\theta}{2}\\,\\hat n\\right) = ${quaternionTex(sol(ex, 0))}`, note: '−q is the same rotation, and also right.' },
      ];
    },
    hints(ex) {
      const rotation = { axis: given(ex, 'axis') as [number, number, number], angle: given(ex, 'angle')[0] };
      const { length, unit } = derivationStep(rotation, 'axis');
      const { half, cos, sin } = derivationStep(rotation, 'half-angle');
      return [
        `Start with the axis: the quaternion needs a unit vector. Here ‖a‖ = ${num(length)}${length === 1 ? ', so a is one already' : `, so divide a by ${num(length)}`}.`,
        `Next halve the angle, keeping its sign: θ/2 = ${degText(half)}.`,
        `cos θ/2 = ${num(cos)} is the real part; multiply n = ${vec(unit)} by sin θ/2 = ${num(sin)} for the i, j, k parts.`,
      ];
    },
  },
  'multiply': {
    title: 'Multiply two quaternions',
    steps(ex) {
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
        { id: 'product', title: 'The product', tex: `q_1 q_2 = ${quaternionTex(sol(ex, 0))}` },
      ];
    },
    hints(ex) {
      const [a, b] = [q4(given(ex, 'q1')), q4(given(ex, 'q2'))];
      const t = deriveProduct(a, b);
      return [
        `Start by splitting each factor into its real part and its vector part: s = ${num(a.w)}, v = ${vec([a.x, a.y, a.z])} from q₁; s′ = ${num(b.w)}, v′ = ${vec([b.x, b.y, b.z])} from q₂.`,
        `The real part needs s s′ = ${num(t.scalarProduct)} and the dot product v·v′ = ${num(t.dot)}: subtract the second from the first.`,
        `The vector part adds three vectors: v × v′ = ${vec(t.cross)}, s v′ = ${vec(t.leftScalarRightVector)} and s′ v = ${vec(t.rightScalarLeftVector)}.`,
      ];
    },
  },
  'inverse': {
    title: 'Conjugate, norm and inverse',
    steps(ex) {
      const { squares, normSquared: n2 } = derivationStep(q4(given(ex, 'q')), 'norm-squared');
      return [
        { id: 'conjugate', title: 'The conjugate', tex: `q^* = (s,\\ -\\mathbf v) = ${quaternionTex(sol(ex, 0))}` },
        { id: 'norm-squared', title: 'The squared norm', tex: `\\lVert q \\rVert^2 = q\\,q^* = ${squares.map((c) => numberTex(c)).join(' + ')} = ${numberTex(n2)}` },
        { id: 'norm', title: 'The norm', tex: `\\lVert q \\rVert = \\sqrt{${numberTex(n2)}} = ${numberTex(sol(ex, 1)[0])}` },
        { id: 'inverse', title: 'The inverse', tex: `q^{-1} = \\frac{q^*}{\\lVert q \\rVert^2} = \\frac{${quaternionTex(sol(ex, 0))}}{${numberTex(n2)}} = ${quaternionTex(sol(ex, 2))}`, note: 'Divide by ‖q‖², not ‖q‖: then q q⁻¹ = 1.' },
      ];
    },
    hints(ex) {
      const q = given(ex, 'q');
      const { squares, normSquared } = derivationStep(q4(q), 'norm-squared');
      return [
        `Start with the conjugate: only the i, j, k parts of q change, each to its opposite; the real part ${num(q[0])} stays.`,
        `For the norm, square all four components, the real part too: ${squares.map(num).join(' + ')} = ${num(normSquared)}, then take the square root.`,
        `For the inverse, divide the conjugate by ${num(normSquared)} (the sum of the squares, before the root): then q q⁻¹ = 1.`,
      ];
    },
  },
  'rotate-vector': {
    title: 'Rotate a vector',
    steps: () => [],
    derivation: rotationDerivation,
    hints(ex) {
      const d = rotationDerivation(ex);
      const step = <I extends RotationStep['id']>(id: I) => d.steps.find((s) => s.id === id) as Extract<RotationStep, { id: I }> | undefined;
      const q = step('q');
      const qp = step('qp');
      const inverse = step('inverse');
      const shown = ex.given.some((g) => g.name === 'q');
      return [
        shown
          ? `Start from q as given, and write v as p = (0, v): q is not a unit quaternion (‖q‖ = ${num(q?.norm ?? 1)}), so its inverse is not just q*.`
          : 'Start by building q from the unit axis and half the angle, and write v as the quaternion p = (0, v).',
        `${shown ? 'Multiply' : `Here q = ${q ? quat(arr(q.q)) : ''}. Multiply`} q p first, with q on the left.`,
        `${qp ? `q p = ${quat(arr(qp.product))}. ` : ''}Multiply it on the right by q⁻¹${inverse ? ` = ${quat(arr(inverse.inverse))}` : ''}: the real part comes out 0, and the vector part is v′.`,
      ];
    },
  },
  'compose': {
    title: 'Compose two rotations',
    steps(ex) {
      // q = q₁q₂: q₂ is applied first, then q₁.
      const [q1, q2] = composeFactors(ex);
      return [
        { id: 'q1', title: 'q₁, the rotation applied second', tex: `q_1 = ${quaternionTex(q1.toArray('wxyz'))}` },
        { id: 'q2', title: 'q₂, the rotation applied first', tex: `q_2 = ${quaternionTex(q2.toArray('wxyz'))}` },
        { ...productStep('product', 'Compose: q = q₁q₂', q1, q2, 'q_1', 'q_2'), note: 'q₁q₂ applies q₂ first, then q₁: q₁(q₂ p q₂⁻¹)q₁⁻¹. The right factor acts first.' },
      ];
    },
    hints(ex) {
      const [q1, q2] = composeFactors(ex);
      const t = deriveProduct(q1, q2);
      const shown = ex.given.some((g) => g.name === 'q1');
      return [
        shown
          ? 'Start from q₁ and q₂ as given: the one question is which factor stands on the right, the one applied first.'
          : 'Start by building q₁ and q₂ separately, each from its unit axis and half its angle.',
        shown
          ? `Multiply with q₂ on the right: s = ${num(q1.w)} and v from q₁, s′ = ${num(q2.w)} and v′ from q₂.`
          : `Here q₁ = ${quat(arr(q1))} and q₂ = ${quat(arr(q2))}; q₂ is the right-hand factor.`,
        `In this product v·v′ = ${num(t.dot)} and v × v′ = ${vec(t.cross)}; the real part is s s′ = ${num(t.scalarProduct)} minus that dot product.`,
      ];
    },
    unmatched: 'Not q₁q₂, and not one of the usual slips: check q₁ and q₂ on their own first, then the product.',
  },
  'to-matrix': {
    title: 'Quaternion to rotation matrix',
    steps(ex) {
      const [s, x, y, z] = given(ex, 'q');
      return [
        { id: 'q', title: 'The components', tex: `s = ${numberTex(s)},\\ x = ${numberTex(x)},\\ y = ${numberTex(y)},\\ z = ${numberTex(z)}` },
        {
          id: 'matrix',
          title: 'The rotation matrix',
          tex:
            `M = \\begin{pmatrix} 1 - 2(y^2 + z^2) & 2xy - 2sz & 2xz + 2sy \\\\ 2xy + 2sz & 1 - 2(x^2 + z^2) & 2yz - 2sx \\\\ 2xz - 2sy & 2yz + 2sx & 1 - 2(x^2 + y^2) \\end{pmatrix}` +
            `\\\\ = ${matrixTex(sol(ex, 0))}`,
          note: MATRIX_COLUMNS,
        },
      ];
    },
    hints(ex) {
      const [s, x, y, z] = given(ex, 'q');
      const xyzw = ex.given.some((g) => g.kind === 'quaternion-xyzw');
      return [
        `Start by naming the components${xyzw ? ' (the list is x, y, z, w: s is its last number)' : ''}: s = ${num(s)}, x = ${num(x)}, y = ${num(y)}, z = ${num(z)}.`,
        'The diagonal entries need only the squares of x, y and z; every other entry pairs a product of two of x, y, z with s times the third.',
        'Mirror entries (row i, column j and row j, column i) share the product of two components and differ only in the sign of the s term: work out one of each pair, then flip that sign.',
      ];
    },
  },
  'slerp': {
    title: 'Slerp between two rotations',
    steps(ex) {
      const t = traceSlerp(q4(given(ex, 'q1')), q4(given(ex, 'q2')), given(ex, 'u')[0]);
      return [
        {
          id: 'dot',
          title: 'The dot product',
          tex: `q_1\\cdot q_2 = ${numberTex(t.dot)}${t.negated ? `\\ < 0 \\Rightarrow q_2 \\to -q_2 = ${quaternionTex(arr(t.toUsed))}` : ''}`,
          note: t.negated ? 'Negative: −q₂ is the same rotation and takes the short way.' : 'Not negative: the short way as it is.',
        },
        // After the negation ω comes from q₁·(−q₂) (arccos(−½) would be 120°, not 60°).
        { id: 'omega', title: 'The angle on the sphere', tex: `\\omega = \\arccos(${t.negated ? 'q_1\\cdot(-q_2)' : 'q_1\\cdot q_2'}) = ${deg(t.omega)},\\quad \\sin\\omega = ${numberTex(t.sinOmega)}`, note: 'ω is the angle on the sphere, already half the rotation angle between the two orientations: use it as it is.' },
        { id: 'weights', title: 'The weights', tex: `\\frac{\\sin((1-u)\\omega)}{\\sin\\omega} = ${numberTex(t.weightFrom)},\\quad \\frac{\\sin(u\\omega)}{\\sin\\omega} = ${numberTex(t.weightTo)}` },
        {
          id: 'sum',
          title: 'Weigh and add',
          tex:
            `${numberTex(t.weightFrom)}\\,\\bigl(${quaternionTex(arr(t.fromUnit))}\\bigr) + ${numberTex(t.weightTo)}\\,\\bigl(${quaternionTex(arr(t.toUsed))}\\bigr)` +
            `\\\\ = ${quaternionTex(sol(ex, 0))}`,
          note: `The first weight multiplies q₁, the second ${t.negated ? '−q₂ (the negated q₂)' : 'q₂'}; add them component by component.`,
        },
        { id: 'result', title: 'The value', tex: `\\operatorname{slerp}(q_1, q_2, u) = ${quaternionTex(sol(ex, 0))}` },
      ];
    },
    hints(ex) {
      const t = traceSlerp(q4(given(ex, 'q1')), q4(given(ex, 'q2')), given(ex, 'u')[0]);
      return [
        'Start with the dot product q₁·q₂ of the four components: its sign tells you which way round is short.',
        `Here q₁·q₂ = ${num(t.dot)}${t.negated ? ', negative: use −q₂ instead (the same rotation), which takes the short way' : ', not negative: use q₂ as it is'}; the angle on the sphere is ω = ${degText(t.omega)}.`,
        `The weights come out as ${num(t.weightFrom)} for q₁ and ${num(t.weightTo)} for ${t.negated ? '−q₂' : 'q₂'}: multiply and add component by component.`,
      ];
    },
    unmatched: 'Not slerp(q₁, q₂, u), and not one of the usual slips: check the dot product, ω, then the two weights.',
  },
  'quaternion-to-axis-angle': {
    title: 'Quaternion to axis and angle',
    steps(ex) {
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
        { id: 'angle', title: 'The angle', tex: `\\theta = 2\\operatorname{atan2}(\\lVert\\mathbf v\\rVert,\\ w) = 2\\operatorname{atan2}(${numberTex(v)},\\ ${numberTex(unit.w)}) = ${deg(sol(ex, 0)[0])}`, note: 'Twice the angle of w = cos(θ/2).' },
        { id: 'axis', title: 'The axis', tex: `\\hat n = \\frac{\\mathbf v}{\\lVert\\mathbf v\\rVert} = ${vectorTex(sol(ex, 1))}`, note: 'θ about n and −θ (or 360° − θ) about −n are the same rotation.' },
      ];
    },
    hints(ex) {
      const q = q4(given(ex, 'q'));
      const n = q.norm();
      const unit = q.normalize();
      const positive = unit.w < 0 ? unit.scale(-1) : unit;
      const v = Quaternion.fromWXYZ(0, positive.x, positive.y, positive.z).norm();
      return [
        `Start with the norm of q: here ‖q‖ = ${num(n)}${n === 1 ? ', so q is a unit quaternion already' : `, so divide q by ${num(n)} first`}.`,
        'The angle comes from the real part and the length of the vector part together: w = cos(θ/2) and ‖v‖ = sin(θ/2).',
        `For the unit quaternion ${quat(arr(positive))}: w = ${num(positive.w)} and ‖v‖ = ${num(v)}; the axis is v divided by ${num(v)}.`,
      ];
    },
  },
  'euler-to-quaternion': { title: 'Euler angles to a quaternion', steps: eulerSolutionSteps, hints: eulerHints },
  'quaternion-to-euler': { title: 'Quaternion to Euler angles', steps: eulerSolutionSteps, hints: eulerHints },
};

/** What a wrong part that no known mistake explains is not, and where to look. */
export function unmatchedWords(ex: Exercise, part: string): string {
  switch (part) {
    case 'product':
      return 'Not q₁q₂, and not one of the usual slips: recompute the real part and each of the i, j, k parts, term by term.';
    case 'conjugate':
      return 'Not q* of the given q: the conjugate keeps the real part and changes the sign of each of the i, j, k parts.';
    case 'norm':
      return 'Not ‖q‖ of the given q: square all four components, add them, and take the square root.';
    case 'inverse':
      return 'Not q*/‖q‖² of the given q: check the conjugate, and the squared norm you divide it by.';
    case 'qp':
      return 'Not q p for the given q and p = (0, v): recompute the product term by term, with q on the left.';
    case 'result':
      return 'Not the rotated vector: check both products, q p and then (q p) q⁻¹.';
    case 'matrix':
      return 'Not the matrix of q: recheck the entries one by one, the diagonal first.';
    case 'angle':
      return 'Not the angle of q: it comes from the unit quaternion, θ = 2·atan2(‖v‖, w), between 0° and 180°.';
    case 'axis':
      return 'Not the axis of q: it is the vector part of q divided by its length.';
    case 'angle1':
    case 'angle2':
    case 'angle3':
      return 'These angles do not give q, and not through one of the usual slips: write q as the product of the three turns of the sequence and compare its components.';
  }
  return EXERCISE_WORDS[ex.type].unmatched ?? 'Not the quaternion of this rotation, and not one of the usual slips: check the unit axis, half the angle, and which part is the cosine.';
}
