// The attributes of <quatlab-slerp>, each declared once (shared/declared-attributes.ts).
import { Quaternion } from '../../index.js';
import { duration, flag, oneOf, orientation, switchOf, unitInterval } from '../shared/attribute-readers.js';
import { attribute, hideAttribute } from '../shared/declared-attributes.js';

export const SLERP_ATTRIBUTES = {
  hide: hideAttribute({ inputs: '.options > :not(.share), .u-label, .controls > input[type="range"]', formula: '.formula', legend: '.legend', share: '.share' }, 'what is not shown, a list of: `inputs` (the u slider and the options row: loop, speed, shortest path, compare, what dragging turns; a fixed demonstration that still plays, and whose view still turns), `formula` (the formula with its values), `legend` (the colour key), `share` (Copy link / Copy embed code).'),
  from: attribute(orientation, { default: Quaternion.identity(), absentText: '1 0 0 0', doc: 'the start orientation q₁. Default `1 0 0 0`.' }),
  to: attribute(orientation, { default: Quaternion.identity(), absentText: 'axis 0 0 1 angle 90deg', doc: 'the end orientation q₂. Default `axis 0 0 1 angle 90deg`.' }),
  u: attribute(unitInterval, { default: 0, doc: 'the interpolation parameter, a number in [0, 1]. Default 0.' }),
  autoplay: attribute(flag, { default: false, doc: '(boolean) play on load, unless the user prefers reduced motion.' }),
  loop: attribute(flag, { default: false, doc: '(boolean) play back and forth until paused.' }),
  duration: attribute(duration, { default: 4000, doc: 'time for u to go from 0 to 1 at 1× speed: `"4s"` (default), `"2500ms"`, or seconds.' }),
  path: attribute(oneOf('shortest', 'long'), {
    default: 'shortest',
    doc: '`"shortest"` (default: q₂ is negated when q₁·q₂ < 0) or `"long"` (q₂ as given: when q₁·q₂ < 0 the body turns the long way round).',
  }),
  compare: attribute(switchOf('nlerp'), { default: false, doc: '`"nlerp"` (or present and empty) also shows nlerp and the angle-against-u plot.' }),
};

export type SlerpAttribute = keyof typeof SLERP_ATTRIBUTES;
