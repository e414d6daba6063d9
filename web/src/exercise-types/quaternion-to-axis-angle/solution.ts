// The quaternion-to-axis-angle exercise type: what the element shows of it, its title, hints and
// worked solution (what the core says of it: ./words.ts).
import { Quaternion } from '../../index.js';
import { numberTex, quaternionTex, vectorTex } from '../../core/format.js';
import { type TypeSolution, arr, deg, given, num, q4, quat, sol } from '../solution.js';

export const quaternionToAxisAngleSolution: TypeSolution = {
  title: 'Quaternion to axis and angle',
  unmatchedParts: {
    angle: 'Not the angle of q: it comes from the unit quaternion, θ = 2·atan2(‖v‖, w), between 0° and 180°.',
    axis: 'Not the axis of q: it is the vector part of q divided by its length.',
  },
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
};
