// The multiply exercise type: what the element shows of it, its title, hints and
// worked solution (what the core says of it: ./words.ts).
import { deriveProduct } from '../../index.js';
import { numberTex, quaternionTex, vectorTex } from '../../core/format.js';
import { type TypeSolution, given, num, q4, sol, vec } from '../solution.js';

export const multiplySolution: TypeSolution = {
  title: 'Multiply two quaternions',
  unmatchedParts: {
    product: 'Not q₁q₂, and not one of the usual slips: recompute the real part and each of the i, j, k parts, term by term.',
  },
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
};
