// The one way tests look inside an element. NOT public API: no page or app should use it, and
// it may change with any release. An element that offers probes (where its labels are on the
// screen, which lines it drew) returns them from one method keyed by {@link testHook};
// {@link defineProbes} makes each probe a read-only property of the element for the tests
// (`el.labelBoxes`), so the probes live beside what they measure, not in the element's class.

/** The key of an element's probes method. Not public API (see the file's comment). */
export const testHook: unique symbol = Symbol('quatlab test hook');

/** An element that offers probes to the tests. */
export interface Probed<Probes> {
  [testHook](): Probes;
}

/**
 * Makes each named probe of `element`'s hook a read-only property on its prototype. Not public
 * API: the tests read them; the reference docs do not list them (they are not in the class).
 */
export function defineProbes<Probes extends object>(element: { prototype: Probed<Probes> }, names: readonly (keyof Probes & string)[]): void {
  for (const name of names) {
    Object.defineProperty(element.prototype, name, {
      configurable: true,
      get(this: Probed<Probes>) {
        return this[testHook]()[name];
      },
    });
  }
}
