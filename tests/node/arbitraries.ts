// fast-check inputs shared by the core's property tests.
import fc from 'fast-check';
import { Quaternion } from '../../web/src/index.js';

/** A component or coordinate in [−10, 10]. */
export const coord = fc.double({ min: -10, max: 10, noNaN: true });

/** A quaternion with components in [−10, 10], not near zero (made when drawn: after init()). */
export const quat = fc
  .tuple(coord, coord, coord, coord)
  .filter(([w, x, y, z]) => Math.hypot(w, x, y, z) > 1e-3)
  .map(([w, x, y, z]) => Quaternion.fromWXYZ(w, x, y, z));
