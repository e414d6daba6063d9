// @ts-check
// Calling near the end of the JavaScript stack, for stack-probe.mjs and fuzz-deep.mjs (plain
// Node processes: vitest's module wrappers would add frames of their own).

let deepest = 0;

/**
 * Calls `f` `target` frames down (one helper for filling and for calling, so frames match).
 * @param {number} depth
 * @param {number} target
 * @param {() => unknown} f
 * @returns {unknown}
 */
export function dive(depth, target, f) {
  deepest = depth;
  return depth < target ? dive(depth + 1, target, f) : f();
}

/** How many frames of {@link dive} fit on the stack from here. */
export function stackDepth() {
  try {
    dive(0, Infinity, () => 0);
  } catch {
    // full: `deepest` is how far it went
  }
  return deepest;
}

/** What {@link nearestFirst} keeps for a call that returned. */
export const RETURNED = Object.freeze({ returned: true });

/**
 * Calls `f` k = 1 … `out.length` frames above the end of the stack, nearest first, in one
 * descent: this function goes down until it finds the stack full, then calls `f` in each of
 * its frames on the way back up, so the first call is made as close to the end as a call can
 * be (its code still cold, as the first call in an app's deep recursion is), then 2 frames
 * above it, and so on. What a call returned ({@link RETURNED}) or threw is kept in
 * `out[k - 1]`; near the end the catch does nothing but that one store (`out` filled with
 * null beforehand: no allocation).
 * @param {unknown[]} out
 * @param {() => unknown} f
 * @param {number} [depth]
 */
export function nearestFirst(out, f, depth = 0) {
  let last = false;
  try {
    nearestFirst(out, f, depth + 1);
  } catch {
    last = true; // no room for one more frame: this is the deepest (a deeper frame never throws)
  }
  if (last) deepest = depth;
  const k = deepest - depth + 1;
  if (k > out.length) return;
  try {
    f();
    out[k - 1] = RETURNED;
  } catch (error) {
    out[k - 1] = error;
  }
}

/**
 * The engine's "stack full" error: V8's RangeError, or its SyntaxError for a regular expression
 * compiled on a full stack; Firefox's InternalError.
 * @param {unknown} error
 */
export function isStackOverflow(error) {
  if (!(error instanceof Error)) return false;
  if (error instanceof RangeError) return error.message.includes('call stack');
  if (error instanceof SyntaxError) return error.message.includes('Maximum call stack size exceeded') || error.message.endsWith(': Stack overflow');
  return error.name === 'InternalError';
}
