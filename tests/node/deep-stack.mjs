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
