// The two Euler exercise types, euler-to-quaternion and quaternion-to-euler: what the
// element shows of them, their titles, hints and worked solutions (what the core says of
// them: ./words.ts). Every value is the core's (fromAxisAngle, fromEuler, the parts'
// solutions); only TeX and words here. Step ids are the ones the core's diagnoses point at.
import { type Exercise, Quaternion, toDegrees } from '../../index.js';
import { eulerSequence, sequenceTex } from '../../core/exercise-euler.js';
import { quaternionTex, quaternionText } from '../../core/exercise.js';
import { decimal, shortest } from '../../core/format.js';
import { type SolutionStep, type TypeSolution, arr, given } from '../solution.js';

const AXIS: Record<string, [number, number, number]> = { X: [1, 0, 0], Y: [0, 1, 0], Z: [0, 0, 1] };
const degTex = (radians: number) => `${shortest(toDegrees(radians), 6)}^\\circ`;

/** The factors of the product in the order they multiply, with their letters and angles (radians). */
function factors(ex: Exercise, angles: readonly number[]): { letter: string; angle: number }[] {
  const { order, frame } = eulerSequence(given(ex, 'sequence'));
  const turns = [...order].map((letter, k) => ({ letter, angle: angles[k] }));
  // Intrinsic ABC: q_A(a) q_B(b) q_C(c); extrinsic: q_C(c) q_B(b) q_A(a) (the first turn on the right).
  return frame === 'intrinsic' ? turns : turns.reverse();
}

function eulerSolutionSteps(ex: Exercise): SolutionStep[] {
  const { order, frame } = eulerSequence(given(ex, 'sequence'));
  const names = ['a', 'b', 'c'];
  if (ex.type === 'euler-to-quaternion') {
    const angles = given(ex, 'angles').slice(0, 3);
    const f = factors(ex, angles);
    const quats = f.map((t) => Quaternion.fromAxisAngle(AXIS[t.letter], t.angle));
    const letters = frame === 'intrinsic' ? [0, 1, 2] : [2, 1, 0];
    const factorTex = letters.map((k) => `q_{${order[k].toLowerCase()}}(${names[k]})`).join('\\,');
    return [
      { id: 'order', title: 'The sequence', tex: `${sequenceTex(order, frame)}`, note: `The first angle, a, turns about ${order[0]}, the second, b, about ${order[1]}, the third, c, about ${order[2]}.` },
      { id: 'angles', title: 'Each angle with its axis', tex: [...order].map((l, k) => `${names[k]} = ${degTex(angles[k])}\\ \\text{about } ${l.toLowerCase()}`).join(',\\quad '), note: 'In the order of the sequence, not in x, y, z order.' },
      { id: 'frame', title: frame === 'intrinsic' ? 'Intrinsic: the first turn on the left' : 'Extrinsic: the first turn on the right', tex: `q = ${factorTex}`, note: frame === 'intrinsic' ? 'Each turn is about the axes as the turns before it left them: multiply on the right.' : 'Each turn is about the fixed axes: the later turns multiply on the left.' },
      { id: 'half-angles', title: 'Each turn, with half its angle', tex: quats.map((q, j) => `q_{${f[j].letter.toLowerCase()}} = (\\cos\\tfrac{${degTex(f[j].angle)}}{2},\\ \\sin\\tfrac{${degTex(f[j].angle)}}{2}\\,\\hat ${f[j].letter.toLowerCase()}) = ${quaternionTex(arr(q))}`).join('\\\\ ') },
      { id: 'q', title: 'The product', tex: `q = ${quaternionTex(ex.parts[0].solution)}` },
    ];
  }
  const q = given(ex, 'q');
  const s = ex.parts.map((p) => p.solution[0]);
  const proper = order[0] === order[2];
  return [
    { id: 'order', title: 'The sequence', tex: `${sequenceTex(order, frame)}`, note: `a about ${order[0]}, b about ${order[1]}, c about ${order[2]}; ${proper ? 'b from 0° to 180°' : 'b from −90° to 90°'}, a and c from −180° to 180°.` },
    { id: 'frame', title: 'Which product', tex: `q = ${quaternionTex(q)} = ${(frame === 'intrinsic' ? [0, 1, 2] : [2, 1, 0]).map((k) => `q_{${order[k].toLowerCase()}}(${names[k]})`).join('\\,')}`, note: frame === 'intrinsic' ? 'Intrinsic: the first turn on the left.' : 'Extrinsic: the first turn on the right (the fixed axes).' },
    { id: 'angles', title: 'The angles', tex: `(a, b, c) = (${s.map(degTex).join(',\\ ')})`, note: 'Any other angles that give the same rotation are right too (at gimbal lock, any split of the sum or difference of a and c).' },
    { id: 'units', title: 'With units', tex: `(a, b, c) = (${s.map(decimal).join(',\\ ')})\\ \\text{rad}`, note: 'A number without a unit is read as radians.' },
  ];
}

function eulerHints(ex: Exercise): string[] {
  const { order, frame } = eulerSequence(given(ex, 'sequence'));
  const reading = frame === 'intrinsic' ? `about the turning axes: q = q_${order[0].toLowerCase()}(a) q_${order[1].toLowerCase()}(b) q_${order[2].toLowerCase()}(c)` : `about the fixed axes: q = q_${order[2].toLowerCase()}(c) q_${order[1].toLowerCase()}(b) q_${order[0].toLowerCase()}(a), the first turn on the right`;
  if (ex.type === 'euler-to-quaternion') {
    return [
      `The sequence is ${frame} ${order}: a turns about ${order[0]}, b about ${order[1]}, c about ${order[2]}.`,
      `${frame === 'intrinsic' ? 'Intrinsic' : 'Extrinsic'} means ${reading}.`,
      'Each factor is (cos θ/2, sin θ/2 · axis): halve each angle first, then multiply the three factors in that order.',
    ];
  }
  const q = given(ex, 'q');
  return [
    `The sequence is ${frame} ${order}: ${reading}.`,
    `Write q = ${quaternionText(q)} as that product and compare components, or build its matrix and read the angles from it.`,
    `${order[0] === order[2] ? 'For a proper Euler order b is from 0° to 180°' : 'For a Tait–Bryan order b is from −90° to 90°'}; at ±90° (0° or 180° for a proper order) only a ± c is determined.`,
  ];
}

export const eulerToQuaternionSolution: TypeSolution = { title: 'Euler angles to a quaternion', steps: eulerSolutionSteps, hints: eulerHints };
// A wrong angle that no mistake explains: what the three are not.
const EULER_ANGLES_UNMATCHED = 'These angles do not give q, and not through one of the usual slips: write q as the product of the three turns of the sequence and compare its components.';

export const quaternionToEulerSolution: TypeSolution = {
  title: 'Quaternion to Euler angles',
  steps: eulerSolutionSteps,
  hints: eulerHints,
  unmatchedParts: { angle1: EULER_ANGLES_UNMATCHED, angle2: EULER_ANGLES_UNMATCHED, angle3: EULER_ANGLES_UNMATCHED },
};
