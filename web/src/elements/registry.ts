/**
 * Every quatlab element, once: its tag, its widget name in share links and embed.html
 * (`?widget=rotation`), and its page on the docs site with the navigation's name for it.
 * elements.ts defines a class for each tag (tsc checks that none is missing), share.ts and
 * embed.html find a widget here, the site's navigation takes the pages from here,
 * web/scripts/reference.mjs writes custom-elements.json in this order, and the tests that
 * cover every element loop over this list.
 *
 * Data only, no imports: share.ts, which every element imports, reads it without a loop,
 * and the site's build (node) reads it without loading a custom element.
 *
 * @packageDocumentation
 */

/** One element of the registry. */
export interface ElementRecord {
  /** The custom element's tag name. */
  readonly tag: `quatlab-${string}`;
  /** Its name in share links and embed.html: `embed.html?widget=<widget>`. */
  readonly widget: string;
  /** Its page on the docs site (a file of web/site). */
  readonly page: string;
  /** The page's name in the site navigation. */
  readonly navTitle: string;
}

/** The elements, in the order of the API reference and custom-elements.json. */
export const ELEMENT_REGISTRY = [
  { tag: 'quatlab-rotation', widget: 'rotation', page: 'rotation.html', navTitle: 'Rotation' },
  { tag: 'quatlab-slerp', widget: 'slerp', page: 'slerp.html', navTitle: 'Slerp' },
  { tag: 'quatlab-exercise', widget: 'exercise', page: 'exercises.html', navTitle: 'Exercises' },
  { tag: 'quatlab-exercise-set', widget: 'exercise-set', page: 'exercise-set.html', navTitle: 'Exercise sets' },
  { tag: 'quatlab-hypersphere', widget: 'hypersphere', page: 'hypersphere.html', navTitle: 'S³, the hypersphere' },
  { tag: 'quatlab-euler', widget: 'euler', page: 'euler.html', navTitle: 'Euler angles' },
] as const satisfies readonly ElementRecord[];

/** The tag of a registered element. */
export type ElementTag = (typeof ELEMENT_REGISTRY)[number]['tag'];

/** The registered tags, in registry order. */
export const ELEMENT_TAGS: readonly ElementTag[] = ELEMENT_REGISTRY.map((e) => e.tag);

/** The record of a tag, or undefined if no element has it. */
export function elementByTag(tag: string): ElementRecord | undefined {
  return ELEMENT_REGISTRY.find((e) => e.tag === tag);
}

/** The record of a widget name (`rotation`), or undefined if no element has it. */
export function elementByWidget(widget: string): ElementRecord | undefined {
  return ELEMENT_REGISTRY.find((e) => e.widget === widget);
}
