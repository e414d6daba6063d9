// The axis-angle-to-quaternion exercise type: what the element shows of it, its title, hints and
// worked solution (what the core says of it: ./words.ts).
import { decimalText, numberTex, quaternionTex, vectorTex } from '../../core/format.js';
import { type SolutionStep, type TypeSolution, type V, deg, degText, derivationStep, given, num, sol, vec } from '../solution.js';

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

export const axisAngleToQuaternionSolution: TypeSolution = {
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
};
