// The inverse exercise type: what the element shows of it, its title, hints and
// worked solution (what the core says of it: ./words.ts).
import { numberTex, quaternionTex } from '../../core/format.js';
import { type TypeSolution, derivationStep, given, num, q4, sol } from '../solution.js';

export const inverseSolution: TypeSolution = {
  title: 'Conjugate, norm and inverse',
  unmatchedParts: {
    conjugate: 'Not q* of the given q: the conjugate keeps the real part and changes the sign of each of the i, j, k parts.',
    norm: 'Not ‖q‖ of the given q: square all four components, add them, and take the square root.',
    inverse: 'Not q*/‖q‖² of the given q: check the conjugate, and the squared norm you divide it by.',
  },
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
};
