// What the browser tests share: the WebGL contexts made (the shared renderer must make one
// at most), animation frames, the set-up of an element test and the mounting of a widget.
import { type MockInstance, afterEach, beforeAll, expect, vi } from 'vitest';
import { init } from '../../web/src/index.js';
import '../../web/src/elements.js';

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

/**
 * The set-up every element test file shares: the core loaded first; after each test the
 * page emptied, localStorage cleared and no console error. Returns the console.error spy.
 */
export function elementTests(): MockInstance<typeof console.error> {
  const errors = vi.spyOn(console, 'error');
  beforeAll(() => init());
  afterEach(() => {
    document.body.replaceChildren();
    localStorage.clear();
    expect(errors, 'no console errors').not.toHaveBeenCalled();
  });
  return errors;
}

/** Mounts `<tag>` with `attributes` and waits until `ready(el)` is defined (set up: the core loaded) and two frames were drawn. */
export async function mount<E extends HTMLElement>(tag: string, attributes: Record<string, string>, ready: (el: E) => unknown): Promise<E> {
  const el = document.createElement(tag) as E;
  for (const [k, v] of Object.entries(attributes)) el.setAttribute(k, v);
  document.body.append(el);
  await expect.poll(() => ready(el)).toBeDefined();
  await frames();
  return el;
}

/**
 * `ready`, or `true` once the element shows that a refused value attribute hides what it
 * derives (shared/refusals.ts): an element mounted with such a value computes nothing to wait for.
 */
export const readyOrRefused = <E extends Element>(ready: (el: E) => unknown) => (el: E) =>
  ready(el) ?? (el.shadowRoot?.querySelector('.refused:not([hidden])') ? true : undefined);

/** The text of an element's inline alert. */
export const alertText = (el: Element) => el.shadowRoot!.querySelector('[role="alert"]')!.textContent ?? '';
