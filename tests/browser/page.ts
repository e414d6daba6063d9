// What several browser tests watch on the page: the WebGL contexts made (the shared renderer
// must make one at most) and animation frames.

/** Every WebGL context asked for since this module loaded (import it before the elements draw). */
export const webglContexts: string[] = [];
const getContext = HTMLCanvasElement.prototype.getContext;
HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, kind: string, ...rest: unknown[]) {
  if (kind.startsWith('webgl')) webglContexts.push(kind);
  return (getContext as (...a: unknown[]) => unknown).call(this, kind, ...rest);
} as typeof getContext;

/** Resolves after `n` animation frames. */
export const frames = (n = 2) => new Promise<void>((resolve) => {
  const tick = (left: number) => (left === 0 ? resolve() : requestAnimationFrame(() => tick(left - 1)));
  tick(n);
});
