// The slerp exercise type: what the element shows of it, its title, hints and
// worked solution (what the core says of it: ./words.ts).
import { traceSlerp } from '../../index.js';
import { numberTex, quaternionTex } from '../../core/format.js';
import { type TypeSolution, arr, deg, degText, given, num, q4, sol } from '../solution.js';

export const slerpSolution: TypeSolution = {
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
};
