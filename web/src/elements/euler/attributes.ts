// The attributes of <quatlab-euler>, each declared once (shared/declared-attributes.ts).
// The order and the frame read in any case; the angles and the quaternion go into a state
// the user edits too (euler-element.ts: attributeAccepted).
import { type EulerFrame, type EulerOrder, QuatError, type Quaternion } from '../../index.js';
import { angle, orientation } from '../shared/attribute-readers.js';
import { attribute, hideAttribute } from '../shared/declared-attributes.js';

type V3 = [number, number, number];

export const EULER_ORDERS: readonly EulerOrder[] = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX', 'XYX', 'XZX', 'YXY', 'YZY', 'ZXZ', 'ZYZ'];
export const EULER_FRAMES: readonly EulerFrame[] = ['intrinsic', 'extrinsic'];

/** One of `names` in any case, spaces around it aside (`<what> must be one of …` otherwise). */
function anyCaseOf<T extends string>(what: string, names: readonly T[]): (text: string) => T {
  return (text) => {
    const found = names.find((n) => n.toLowerCase() === text.trim().toLowerCase());
    if (!found) throw new QuatError('INVALID_ARGUMENT', `${what} must be one of ${names.join(', ')}`);
    return found;
  };
}

/** Three angles with units, separated by spaces or commas (`30deg 45deg 60deg`; no unit: radians), each small enough to be shown in degrees. */
export function readAngles(text: string): V3 {
  const words = text.trim().split(/[\s,]+/).filter(Boolean);
  if (words.length !== 3) throw new QuatError('INVALID_ARGUMENT', `three angles are needed, one per axis of the sequence, found ${words.length}`);
  const [a, b, c] = words.map((w) => angle(w).radians);
  return [a, b, c];
}

/** The orientation as written, normalized (the angles are read back from a unit quaternion). */
const unitOrientation = (text: string): Quaternion => orientation(text).normalize();

// In this order: the rotation is read in the order and frame read before it.
export const EULER_ATTRIBUTES = {
  order: attribute(anyCaseOf('order', EULER_ORDERS), {
    default: 'XYZ',
    doc: 'the axis sequence: XYZ, XZY, YXZ, YZX, ZXY, ZYX (Tait–Bryan) or XYX, XZX, YXY, YZY, ZXZ, ZYZ (proper Euler), in any case. Default XYZ.',
  }),
  frame: attribute(anyCaseOf('frame', EULER_FRAMES), {
    default: 'intrinsic',
    doc: '`intrinsic` (about the turning body\'s axes, as three.js reads its orders; default) or `extrinsic` (about the fixed world axes).',
  }),
  angles: attribute(readAngles, {
    default: [Math.PI / 6, Math.PI / 4, Math.PI / 3] as V3,
    doc: 'three angles in the order of the sequence, with units (`30deg 45deg 60deg`; no unit: radians). Default `30deg 45deg 60deg`.',
  }),
  quaternion: attribute<Quaternion | undefined>(unitOrientation, {
    default: undefined,
    share: false,
    doc: 'the orientation instead of the angles (`w x y z`, `w + xi + yj + zk`, `axis 0 0 1 angle 90deg`); the angles are read back from it in the order and frame. Wins over `angles` when both are given.',
  }),
  hide: hideAttribute(
    { inputs: '.angles', readouts: '.readouts', demonstration: '.demo', snippets: '.snippets', share: '.share' },
    'what is not shown, a list of: `inputs` (the angle sliders), `readouts`, `demonstration` (the jump plot), `snippets`, `share` (Copy link / Copy embed code).',
  ),
};

export type EulerAttribute = keyof typeof EULER_ATTRIBUTES;
