// The attributes of <quatlab-hypersphere>, each declared once (shared/declared-attributes.ts).
import { QuatError, Quaternion, parseAngle } from '../../index.js';
import { axis, oneOf, orientation, unitInterval } from '../shared/attribute-readers.js';
import { attribute, hideAttribute } from '../shared/declared-attributes.js';

type V3 = [number, number, number];
export const FOUR_PI = 4 * Math.PI;
const QUARTER_TURN_Z = 'axis 0 0 1 angle 90deg';

/** θ of double-cover mode: an angle from 0 to 720°, in radians. */
function turnAngle(text: string): number {
  const radians = parseAngle(text).radians;
  if (!(radians >= 0 && radians <= FOUR_PI + 1e-12)) throw new QuatError('OUT_OF_RANGE', 'θ must be from 0 to 720°');
  return Math.min(radians, FOUR_PI);
}

export const HYPERSPHERE_ATTRIBUTES = {
  hide: hideAttribute({ inputs: '.t-label, .controls > input[type="range"]', readout: '.readout', legend: '.legend', share: '.share' }, 'what is not shown, a list of: `inputs` (the u or θ slider: a fixed demonstration that still plays), `readout` (the current values in words: θ, q, the projected point), `legend` (the colour key), `share` (Copy link / Copy embed code).'),
  mode: attribute(oneOf('slerp', 'left', 'right', 'double-cover'), {
    default: 'slerp',
    property: 'value',
    doc: '`"slerp"` (default), `"left"`, `"right"` or `"double-cover"`.',
  }),
  from: attribute(orientation, { default: Quaternion.identity(), absentText: '1 0 0 0', doc: 'slerp mode: the start q₁. Default `1 0 0 0`.' }),
  to: attribute(orientation, { default: Quaternion.identity(), absentText: QUARTER_TURN_Z, doc: 'slerp mode: the end q₂. Default `axis 0 0 1 angle 90deg`.' }),
  u: attribute(unitInterval, { default: 0, doc: 'slerp, left and right modes: how far along, a number in [0, 1]. Default 0.' }),
  by: attribute(orientation, {
    default: Quaternion.identity(),
    absentText: QUARTER_TURN_Z,
    doc: 'left and right modes: the unit quaternion m multiplies by (animated from 1 to it). Default `axis 0 0 1 angle 90deg`.',
  }),
  axis: attribute(axis, { default: [0, 0, 1] as V3, doc: 'double-cover mode: the rotation axis, three numbers. Default `0 0 1`.' }),
  angle: attribute(turnAngle, { default: 0, doc: 'double-cover mode: θ with a unit (`"400deg"`; no unit: radians), 0 to 720°. Default 0.' }),
};

export type HypersphereAttribute = keyof typeof HYPERSPHERE_ATTRIBUTES;
