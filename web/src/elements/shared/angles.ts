// Turns in words for the view descriptions: degrees (as the core's toDegrees gives them,
// written by core/format.ts's degreesText) about an axis.
import { degreesText } from '../../core/format.js';
import { toDegrees } from '../../index.js';

// degreesText moved to core/format.ts; importers from before the move take it here.
export { degreesText } from '../../core/format.js';

/** A turn: the angle (radians) and the axis, as given or as the core's toAxisAngle gives it. */
export interface Given {
  angle: number;
  axis: readonly number[];
}

/**
 * A turn in words, for view descriptions: the angle and axis it was given as (or travelled)
 * and, when that is not its shortest form (the core's toAxisAngle, 0 to 180°), the same turn
 * that way: "243° about (0, 0, 1), the same as 117° about (0, 0, −1)".
 * @param shortest - the core's toAxisAngle of the turn.
 * @param given - the angle and axis the element was given (none: say the shortest only).
 * @param vector - how an axis is written, e.g. "(0, 0, −1)".
 */
export function turnWords(shortest: Given, given: Given | undefined, vector: (v: readonly number[]) => string): string {
  const words = (t: Given) => `${degreesText(toDegrees(t.angle))}° about ${vector(t.axis)}`;
  const short = degreesText(toDegrees(shortest.angle)) === '0' ? 'no turn at all' : words(shortest);
  if (!given || words(given) === short) return short;
  return `${words(given)}, the same as ${short}`;
}
