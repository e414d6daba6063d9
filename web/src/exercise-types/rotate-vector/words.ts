// The rotate-vector exercise type: what the core says of it (the element part: ./solution.ts).
import { type TypeWords, hasGiven } from '../words.js';

export const rotateVectorWords: TypeWords = {
  prompt: (data) =>
    (hasGiven(data, 'q') ? 'Rotate v by the quaternion q (not a unit quaternion): ' : 'Rotate v by θ about the axis a: ') +
    (data.mode === 'steps' ? 'compute q p with p = (0, v), then v′ from q p q⁻¹ = (0, v′).' : 'find v′, where q p q⁻¹ = (0, v′) with p = (0, v).'),
  parts: {
    qp: { label: 'q\\,p', name: 'the product q p' },
    result: { label: "\\mathbf v'", name: 'the rotated vector v′', yours: 'Your v′' },
  },
  mistakes: {
    'reversed-order': 'Your answer is q⁻¹ p q: the passive rotation (the frame turned by q, the vector held still), which turns v the other way, as the inverse rotation would. quatlab uses active rotations: v turns by q p q⁻¹, with q on the left.',
    'opposite-sense': 'Your v′ is turned the other way: by −θ instead of θ (the same as q⁻¹ p q, the frame turned instead of the vector). Check the sign of sin θ/2 in q, and keep q on the left: q p q⁻¹.',
    'cross-sign': "Your q p is p q: the factors are in the other order. Hamilton's product does not commute: keep q on the left (p q is the same as taking v′ × v instead of v × v′ in the vector part, the JPL left-handed product, where ij = −k).",
    'conjugate-for-inverse': 'Your answer is q p q*: with ‖q‖ ≠ 1 that scales the vector by ‖q‖². Rotate with q p q⁻¹, where q⁻¹ = q*/‖q‖² (or normalize q first).',
  },
  sameAnswer: [
    // q* p q = q⁻¹ p q for a unit q: the opposite-sense words name the passive reading.
    ['opposite-sense', 'reversed-order', undefined],
    // For v perpendicular to the axis, p q = q* p.
    [
      'cross-sign',
      'opposite-sense',
      'Here p q and q* p are the same quaternion (v is perpendicular to the axis), so this answer fits either slip: the factors in the other order (keep q on the left: q p), or q taken the other way round, q* for q (check the sign of its i, j, k parts).',
    ],
  ],
  special(code, exercise, answer) {
    if (code !== 'opposite-sense' || typeof answer !== 'object' || answer === null || answer.part !== 'qp') return undefined;
    const shown = Array.isArray(exercise.given) && exercise.given.some((g) => g?.name === 'q');
    return shown
      ? 'Your q p is q* p: the conjugate of q, the rotation the other way. Multiply by q as given, on the left: q p.'
      : 'Your q p is q* p: q built for the other sense, by −θ instead of θ. Check the sign of sin θ/2 in q (it has the sign of θ), and keep q on the left.';
  },
};
