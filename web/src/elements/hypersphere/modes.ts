// The hypersphere's modes and the points it reports (apart, so that its words need not import the element).

type V3 = [number, number, number];

/** The modes of `<quatlab-hypersphere>`. */
export type HypersphereMode = 'slerp' | 'left' | 'right' | 'double-cover';

/** Projected points, `[x, y, z]`, or null where a point is −1 (at infinity). */
export interface HyperspherePoints {
  from: V3 | null;
  to: V3 | null;
  current: V3 | null;
  fromAntipode: V3 | null;
  toAntipode: V3 | null;
}
