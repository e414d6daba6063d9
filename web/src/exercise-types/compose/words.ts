// The compose exercise type: what the core says of it (the element part: ./solution.ts).
import { type AnswerWords, type TypeWords, hasGiven } from '../words.js';

/** The opposite-sense forms of compose: the quaternion, and the slip in words. */
const COMPOSE_SENSE: Record<string, [string, string]> = {
  inverse: ['(q₁q₂)*', 'the combined rotation turned the other way (its inverse, the conjugate of q₁q₂)'],
  both: ['q₁*q₂*', 'both rotations taken with the opposite angle (each factor conjugated)'],
  q1: ['q₁*q₂', 'q₁ built with the opposite angle (its conjugate), q₂ as asked'],
  q2: ['q₁q₂*', 'q₂ built with the opposite angle (its conjugate), q₁ as asked'],
};

/**
 * compose, where q₂q₁ is also one of the opposite-sense forms: which one, and, where it
 * holds, why (q₂q₁ a half turn: its conjugate is its negative, the same rotation, so
 * q₁*q₂* = (q₂q₁)* = −q₂q₁).
 */
function composeOrderOrSense(second: AnswerWords): string {
  const [product, slip] = COMPOSE_SENSE[second.form ?? ''] ?? ['the inverse of the combined rotation', 'the combined rotation turned the other way'];
  const w = second.parsed?.[0];
  const halfTurn = second.form === 'both' && typeof w === 'number' && Math.abs(w) < 1e-3;
  const why = halfTurn ? ': your q₂q₁ is a half turn (its real part is 0), and the conjugate of a half turn is its negative, the same rotation, so (q₂q₁)* = q₁*q₂* = −q₂q₁' : '';
  return `Here q₂q₁ is the same rotation as ${product}${why}. So this answer fits either slip: the factors in the other order (q = q₁q₂ applies q₂ first, then q₁: the right factor acts first), or ${slip}. Write q₁q₂, with q₂ on the right, and check the sign of each angle (sin θ/2 has the sign of θ).`;
}

export const composeWords: TypeWords = {
  prompt: (data) =>
    hasGiven(data, 'q1')
      ? 'q₂ is applied first, then q₁. Write the single quaternion q = q₁q₂ of the combined rotation.'
      : 'Rotate first by q₂ (θ₂ about a₂), then by q₁ (θ₁ about a₁): q₂ is applied first, then q₁. Write the single unit quaternion q = q₁q₂ of the combined rotation.',
  mistakes: {
    'reversed-order': `Your answer is q₂q₁, the other order. Here q = q₁q₂: q₂ is applied first, then q₁, r = q₁(q₂ v q₂⁻¹)q₁⁻¹ (the right factor acts first). q₂q₁ is what a left-to-right reading or the passive convention (turning the frame) gives.`,
    'opposite-sense': 'Your quaternion turns the other way: it is the inverse of the combined rotation (its conjugate q*), or both rotations taken with the opposite angle. Check the sign of each angle: sin θ/2 has the sign of θ.',
    'not-unit': 'Your quaternion is not a unit quaternion: its norm is not 1, but q₁ and q₂ are unit quaternions and so is their product. Check q₁, q₂ and each term of the product.',
  },
  forms: {
    'opposite-sense inverse': 'Your quaternion is (q₁q₂)*: the inverse of the combined rotation, which turns the other way. Check the sign of each angle (sin θ/2 has the sign of θ) and keep both factors as they are: q = q₁q₂.',
    'opposite-sense both': 'Your quaternion is q₁*q₂*: both rotations taken with the opposite angle (each factor conjugated). Check the sign of each angle: sin θ/2 has the sign of θ.',
    'opposite-sense q1': 'Your quaternion is q₁*q₂: q₁ taken with the opposite angle (its conjugate), q₂ as asked. Check the sign of θ₁: sin θ₁/2 has the sign of θ₁.',
    'opposite-sense q2': 'Your quaternion is q₁q₂*: q₂ taken with the opposite angle (its conjugate), q₁ as asked. Check the sign of θ₂: sin θ₂/2 has the sign of θ₂.',
    'full-angle q1': 'Your quaternion is q₁′q₂ with q₁′ built from the full angle θ₁, where q₁ = (cos θ₁/2, sin θ₁/2 · n₁) takes half of it; q₂ is as asked. Halve θ₁ too.',
    'full-angle q2': 'Your quaternion is q₁q₂′ with q₂′ built from the full angle θ₂, where q₂ = (cos θ₂/2, sin θ₂/2 · n₂) takes half of it; q₁ is as asked. Halve θ₂ too.',
    'full-angle both': 'Your quaternion is built from the full angles θ₁ and θ₂ where each factor takes half: q₁ = (cos θ₁/2, sin θ₁/2 · n₁), and likewise q₂.',
  },
  // q₂q₁ and one of the opposite-sense forms are the same rotation here: said from the
  // form that matched (and, for both factors, why: q₂q₁ is a half turn).
  sameAnswer: [['reversed-order', 'opposite-sense', composeOrderOrSense]],
};
