// The attributes of <quatlab-euler>, declared once: name, reader, default and doc, in one
// table (ready to become the declarative attributes of the element base), and the one read
// function the element calls for each.
import { type EulerFrame, type EulerOrder, QuatError, Quaternion, parseAngle } from '../../index.js';
import { parseOrientation } from '../shared/orientation.js';

export const EULER_ORDERS: readonly EulerOrder[] = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX', 'XYX', 'XZX', 'YXY', 'YZY', 'ZXZ', 'ZYZ'];
export const EULER_FRAMES: readonly EulerFrame[] = ['intrinsic', 'extrinsic'];

/** What an attribute's value sets. */
export type EulerAttributeValue =
  | { order: EulerOrder }
  | { frame: EulerFrame }
  | { angles: [number, number, number] }
  | { quaternion: Quaternion };

interface EulerAttribute {
  /** The attribute's name (kebab-case). */
  readonly name: string;
  /** The value when the attribute is absent. */
  readonly default: string;
  /** Whether Copy link / Copy embed code carry it. */
  readonly shared: boolean;
  /** Reads the value (throws QuatError on bad input). */
  readonly read: (value: string) => EulerAttributeValue;
  /** What it is, for the reference. */
  readonly doc: string;
}

function oneOf<T extends string>(what: string, names: readonly T[], value: string): T {
  const found = names.find((n) => n.toLowerCase() === value.trim().toLowerCase());
  if (!found) throw new QuatError('INVALID_ARGUMENT', `${what} must be one of ${names.join(', ')}`);
  return found;
}

/** Three angles with units, separated by spaces or commas (`30deg 45deg 60deg`; no unit: radians). */
export function readAngles(value: string): [number, number, number] {
  const words = value.trim().split(/[\s,]+/).filter(Boolean);
  if (words.length !== 3) throw new QuatError('INVALID_ARGUMENT', `three angles are needed, one per axis of the sequence, found ${words.length}`);
  const [a, b, c] = words.map((w) => parseAngle(w).radians);
  return [a, b, c];
}

/** The attributes, in the order they are read (the rotation last: it is read in the order and frame). */
export const EULER_ATTRIBUTES = [
  { name: 'order', default: 'XYZ', shared: true, read: (v) => ({ order: oneOf('order', EULER_ORDERS, v) }), doc: 'the axis sequence: XYZ, XZY, YXZ, YZX, ZXY, ZYX (Tait–Bryan) or XYX, XZX, YXY, YZY, ZXZ, ZYZ (proper Euler). Default XYZ.' },
  { name: 'frame', default: 'intrinsic', shared: true, read: (v) => ({ frame: oneOf('frame', EULER_FRAMES, v) }), doc: '`intrinsic` (about the turning body\'s axes, as three.js reads its orders; default) or `extrinsic` (about the fixed world axes).' },
  { name: 'angles', default: '30deg 45deg 60deg', shared: true, read: (v) => ({ angles: readAngles(v) }), doc: 'three angles in the order of the sequence, with units (`30deg 45deg 60deg`; no unit: radians). Default `30deg 45deg 60deg`.' },
  { name: 'quaternion', default: '', shared: false, read: (v) => ({ quaternion: parseOrientation(v).normalize() }), doc: 'the orientation instead of the angles (`w x y z`, `w + xi + yj + zk`, `axis 0 0 1 angle 90deg`); the angles are read back from it in the order and frame. Wins over `angles` when both are given.' },
] as const satisfies readonly EulerAttribute[];

export type EulerAttributeName = (typeof EULER_ATTRIBUTES)[number]['name'];
export const EULER_ATTRIBUTE_NAMES: readonly EulerAttributeName[] = EULER_ATTRIBUTES.map((a) => a.name);

/** Reads one attribute's value (its default when absent; `quaternion` absent sets nothing). */
export function readEulerAttribute(name: EulerAttributeName, value: string | null): EulerAttributeValue | undefined {
  const attribute = EULER_ATTRIBUTES.find((a) => a.name === name)!;
  const text = value ?? attribute.default;
  return text === '' && name === 'quaternion' ? undefined : attribute.read(text);
}
