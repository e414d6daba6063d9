// The exercises' own writing, on the writers of format.ts: the given values as TeX (with
// their symbols) and the values of an answer as the preview shows them.
import type { AnswerKind, GivenValue } from './exercise-types.js';
import { anglesGivenTex, sequenceGivenTex } from './exercise-euler.js';
import { decimal, decimalText, matrixText, numberTex, piTex, quaternionTex, quaternionText, roundedText, vectorTex, vectorText } from './format.js';

/** An angle as TeX: degrees, or a fraction of π when the exercise shows radians. */
function angleTex(values: readonly number[]): string {
  const [, degrees, inRadians] = values;
  if (!inRadians) return `${degrees}^\\circ`;
  return piTex(degrees / 180) ?? decimal(values[0]);
}

const SYMBOL: Record<string, string> = {
  axis: '\\mathbf a',
  angle: '\\theta',
  v: '\\mathbf v',
  q: 'q',
  q1: 'q_1',
  q2: 'q_2',
  axis1: '\\mathbf a_1',
  angle1: '\\theta_1',
  axis2: '\\mathbf a_2',
  angle2: '\\theta_2',
  u: 'u',
};

/** One given value as TeX: `\theta = 90^\circ`. */
export function givenTex(g: GivenValue): string {
  const symbol = SYMBOL[g.name] ?? g.name;
  switch (g.kind) {
    case 'axis':
    case 'vector':
      return `${symbol} = ${vectorTex(g.values)}`;
    case 'angle':
      return `${symbol} = ${angleTex(g.values)}`;
    case 'quaternion':
      return `${symbol} = ${quaternionTex(g.values)}`;
    case 'quaternion-xyzw': {
      const [w, x, y, z] = g.values;
      return `${symbol} = [${[x, y, z, w].map(numberTex).join(',\\ ')}]\\ \\text{(x, y, z, w)}`;
    }
    case 'number':
      return `${symbol} = ${numberTex(g.values[0])}`;
    case 'euler-sequence':
      return sequenceGivenTex(g.values);
    case 'euler-angles':
      return anglesGivenTex(g.values);
  }
}

/** The values read, in plain text, as the preview shows them (4 decimals). */
export function showValues(answer: AnswerKind, v: number[]): string {
  switch (answer) {
    case 'quaternion':
      return quaternionText(v, decimalText);
    case 'vector':
    case 'axis':
      return vectorText(v, decimalText);
    case 'number':
      return decimalText(v[0]);
    case 'angle': {
      const [radians, written, unit] = v;
      // Degrees to two decimals: what a student reads (the radians keep four).
      const degrees = roundedText((radians * 180) / Math.PI, 2);
      if (unit === 1) return `${decimalText(written)}° = ${decimalText(radians)} rad`;
      return `${decimalText(radians)} rad = ${degrees}°${unit === 2 ? ' (no unit: read as radians)' : ''}`;
    }
    case 'matrix':
      return matrixText(v, v.length === 16 ? 4 : 3);
  }
}
