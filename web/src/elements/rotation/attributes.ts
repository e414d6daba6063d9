// The attributes of <quatlab-rotation>, each declared once (shared/declared-attributes.ts).
import type { Quaternion } from '../../index.js';
import { type AngleRead, angle, axis, oneOf, quaternion, switchOf, vector, wholeNumber } from '../shared/attribute-readers.js';
import { attribute, hideAttribute } from '../shared/declared-attributes.js';

type V3 = [number, number, number];
const QUARTER_TURN: AngleRead = { radians: Math.PI / 2, unit: 'deg', unitWritten: true };

/** angle="90" is 90 radians: applied, but said, as it is most likely meant as degrees. */
function unitless(read: AngleRead, text: string): string | undefined {
  if (read.unitWritten || Math.abs(read.radians) <= 2 * Math.PI) return undefined;
  return `angle="${text}": read as ${text.trim()} rad, since a number without a unit is in radians; write ${text.trim()}deg for degrees`;
}

export const ROTATION_ATTRIBUTES = {
  hide: hideAttribute({ inputs: '.inputs > :not(.share)', steps: '.derivation', legend: '.legend', share: '.share' }, 'what is not shown, a list of: `inputs` (the axis, angle, vector and compare controls: a fixed demonstration, set by the attributes, that students cannot change; the 3D view still turns), `steps` (the step-by-step derivation), `legend` (the colour key of the 3D view), `share` (Copy link / Copy embed code).'),
  axis: attribute(axis, { default: [0, 0, 1] as V3, property: 'text', doc: 'rotation axis, three numbers (`"0 0 1"`; any non-zero length). Default `0 0 1`.' }),
  angle: attribute(angle, {
    default: QUARTER_TURN,
    property: 'text',
    warn: unitless,
    doc: 'rotation angle with a unit: `"90deg"`, `"90°"`, `"1.57rad"`, `"π/2"` (no unit: radians). Default `90deg`.',
  }),
  vector: attribute(vector, { default: [1, 0, 0] as V3, property: 'text', doc: 'the vector v, three numbers. Default `1 0 0`.' }),
  quaternion: attribute<Quaternion | undefined>(quaternion, { default: undefined, doc: 'the rotation as `"w x y z"` (or `"w + xi + yj + zk"`); takes precedence over axis and angle.' }),
  notation: attribute(oneOf('hamilton', 'scalar-vector'), {
    default: 'hamilton',
    property: 'value',
    propertyDoc: 'reflects the `notation` attribute: `"hamilton"` or `"scalar-vector"`.',
    doc: '`"hamilton"` (w + xi + yj + zk, default) or `"scalar-vector"` ((s, v)).',
  }),
  precision: attribute(wholeNumber(0, 10, 'decimals'), { default: 4, property: 'value', propertyDoc: 'reflects the `precision` attribute, as a number.', doc: 'decimals shown, 0–10. Default 4.' }),
  compare: attribute(switchOf('conjugate'), { default: false, doc: '`"conjugate"` also shows q p q*, which scales by ‖q‖² unless q is unit.' }),
  mode: attribute(oneOf('rotate', 'compose', 'half-angle'), {
    default: 'rotate',
    doc:
      '`"rotate"` (default), `"compose"`: the rotation (q₁) follows a second one, q₂, and v is rotated by q = q₁ q₂, showing that q₁ q₂ applies q₂ first; ' +
      'or `"half-angle"`: v = v∥ + v⊥ through q p and (q p) q⁻¹ separately (steps `split`, `left-half`, `right-half`, `result`), showing why q holds θ/2.',
  }),
  axis2: attribute(axis, { default: [1, 0, 0] as V3, doc: 'in compose mode, the axis of q₂, three numbers. Default `1 0 0`.' }),
  angle2: attribute(angle, { default: QUARTER_TURN, doc: 'in compose mode, the angle of q₂, with a unit as for `angle`. Default `90deg`.' }),
  layout: attribute(oneOf('auto', 'stacked', 'wide'), { default: 'auto', doc: '`"auto"` (default: side by side when wide), `"stacked"` or `"wide"`.' }),
};

export type RotationAttribute = keyof typeof ROTATION_ATTRIBUTES;
