// What the slerp says about its ends in words: the sign of q₁·q₂ (which way is shorter) and
// whether the ends were normalized first.
import type { Quaternion, SlerpTrace } from '../../index.js';
import { Numbers, significantText } from '../../core/format.js';
import { unitUpToRounding } from '../shared/tex.js';

const SHOWN = new Numbers(4, 'hamilton');

/** The dot product's sign and what the path did about it. */
export function dotSignWords(trace: SlerpTrace): string {
  // At q₁·q₂ = 0 (the core's rule, as the exercise's) neither way is shorter: "= 0", not "≥ 0".
  return trace.equalArcs
    ? `q₁·q₂ = 0: q₂ and −q₂ equally near${trace.negated ? ', −q₂ taken' : ''}`
    : `q₁·q₂ = ${SHOWN.numText(trace.dot)} ${trace.dot < 0 ? '< 0' : '≥ 0'}${trace.negated ? ': q₂ negated' : trace.dot < 0 ? ': the long way' : ''}`;
}

/** Which ends were not unit (as the core decided), with enough digits to see why; undefined when none was normalized. */
export function normalizedWords(trace: SlerpTrace, from: Quaternion, to: Quaternion): string | undefined {
  if (!trace.normalized) return undefined;
  const offUnit = ([['from', from], ['to', to]] as const).filter(([, q]) => !q.isUnit());
  const notUnit = offUnit.map(([name, q]) => `‖${name}‖ = ${significantText(q.norm(), 10)}`);
  const rounding = offUnit.every(([, q]) => unitUpToRounding(q.norm()));
  return rounding
    ? `Unit up to the rounding of the digits given (${notUnit.join(', ')}): normalized before interpolating.`
    : `Not unit: ${notUnit.join(', ')}. Slerp works on unit quaternions, so ${notUnit.length > 1 ? 'each is' : 'it is'} ` +
        'divided by its norm first (the rotation it stands for is unchanged).';
}
