// The rotate-vector exercise type: what the element shows of it, its title, hints and
// worked solution (what the core says of it: ./words.ts).
import { type Exercise, type RotationDerivation, type RotationStep, deriveRotation } from '../../index.js';
import { type TypeSolution, arr, given, num, q4, quat } from '../solution.js';

/** The core's derivation of q p q⁻¹ for a rotate-vector exercise. */
export function rotationDerivation(ex: Exercise): RotationDerivation {
  const v = given(ex, 'v') as [number, number, number];
  if (ex.given.some((g) => g.name === 'q')) return deriveRotation(q4(given(ex, 'q')), v);
  return deriveRotation({ axis: given(ex, 'axis') as [number, number, number], angle: given(ex, 'angle')[0] }, v);
}

export const rotateVectorSolution: TypeSolution = {
  title: 'Rotate a vector',
  unmatchedParts: {
    qp: 'Not q p for the given q and p = (0, v): recompute the product term by term, with q on the left.',
    result: 'Not the rotated vector: check both products, q p and then (q p) q⁻¹.',
  },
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
};
