// The compose exercise type: what the element shows of it, its title, hints and
// worked solution (what the core says of it: ./words.ts).
import { type Exercise, Quaternion, deriveProduct } from '../../index.js';
import { ExactNumbers, quaternionTex } from '../../core/format.js';
import { productContent } from '../../elements/shared/steps.js';
import { type SolutionStep, type TypeSolution, arr, given, num, q4, quat, vec } from '../solution.js';

const EXACT = new ExactNumbers();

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

export const composeSolution: TypeSolution = {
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
};
