// Each element declares each of its attributes once, as a record of `attribute(reader, {…})`
// (as Shoelace's `@property({ converter })` and model-viewer's feature mixins declare theirs,
// in plain TypeScript). From the declarations the base (quatlab-element.ts) derives
// `observedAttributes`, the length cap, the alert's `attr:name` keys, the last good value of
// each attribute, the reflected properties, what Copy link keeps, and web/scripts/reference.mjs
// the element reference (custom-elements.json and the site's reference pages). So `doc` and
// `propertyDoc` must be string literals (or literals joined with `+`): reference.mjs reads
// them from the source without running it.
//
//   static override readonly attributes = {
//     axis: attribute(readAxis, { default: [0, 0, 1], property: 'text', doc: 'rotation axis, three numbers. Default `0 0 1`.' }),
//     precision: attribute(wholeNumber(0, 10, 'decimals'), { default: 4, property: 'value', doc: 'decimals shown, 0–10. Default 4.' }),
//     hide: hideAttribute({ inputs: '.inputs', share: '.share' }, 'what is not shown, a list of: `inputs` (…), `share` (…).'),
//   };
import { hideTokens } from './hide.js';

/** How a reflected property reads: `text`, the attribute as written (or null); `value`, its last good value. */
export type PropertyKind = 'text' | 'value';

/** One attribute: how it reads, its value while absent, and what is said and derived about it. */
export interface AttributeDeclaration<T = unknown, P extends PropertyKind | undefined = PropertyKind | undefined> {
  /** Reads a written value; a bad one throws (a `QuatError`: the alert says `name="value": message`). */
  readonly read: (text: string) => T;
  /** The value while the attribute is absent (also before anything is read). */
  readonly default: T;
  /** What an absent attribute reads as instead of `default`, once the core is loaded (for a default the core computes). */
  readonly absentText?: string;
  /** What the reference says about it (its default in words too). */
  readonly doc: string;
  /** Reflected as a property of the same name (setting it sets the attribute); undefined: not reflected. */
  readonly property?: P;
  /** What the reference says about the property (default: that it reflects the attribute). */
  readonly propertyDoc?: string;
  /** Whether Copy link and Copy embed code keep it, as written (default true; an element may give its current value instead). */
  readonly share?: boolean;
  /** For a value that reads but is most likely not what was meant: what the alert says (the value still applies). */
  readonly warn?: (value: T, text: string) => string | undefined;
}

/** An element's declarations, by attribute name. */
export type Declarations = Readonly<Record<string, AttributeDeclaration<any, PropertyKind | undefined>>>;

/** The value type of a declaration. */
export type ValueOf<D> = D extends AttributeDeclaration<infer T, any> ? T : never;

/** The reflected properties of `A`, for an element's interface (`interface QuatlabX extends Reflected<typeof ATTRIBUTES> {}`). */
export type Reflected<A extends Declarations> = {
  -readonly [K in keyof A as KindOf<A[K]> extends PropertyKind ? K : never]: KindOf<A[K]> extends 'text' ? string | null : ValueOf<A[K]>;
};

/** The property kind of a declaration (undefined: not reflected). */
type KindOf<D> = D extends AttributeDeclaration<any, infer P> ? P : never;

/** Declares an attribute read by `read` (the type of its value is the reader's). */
export function attribute<T, const P extends PropertyKind | undefined = undefined>(
  read: (text: string) => T,
  options: { default: NoInfer<T>; absentText?: string; doc: string; property?: P; propertyDoc?: string; share?: boolean; warn?: (value: T, text: string) => string | undefined },
): AttributeDeclaration<T, P> {
  return { read, ...options };
}

/** The declaration of `hide`: also what it can hide. */
export interface HideDeclaration extends AttributeDeclaration<string[]> {
  /** Each word `hide` takes (lower case) and the selectors, in the shadow DOM, of what it hides. */
  readonly parts: Readonly<Record<string, string>>;
}

/** What the reference says after each element's `hide` doc: how every element reads it (hide.ts). */
export const HIDE_DOC_TAIL =
  'Words are separated by spaces, commas or any invisible separator, in any case, singular or plural alike (`input` is `inputs`); ' +
  'an unknown one is named in the inline alert (the others still apply) and, until it is corrected, the parts that give answers away ' +
  '(the solution, the hints, the steps) are hidden too. Removing the attribute shows everything again.';

/** The `hide` attribute every element has: the parts it hides, and its doc naming them (the base applies it: quatlab-element.ts; the reference adds {@link HIDE_DOC_TAIL}). */
export function hideAttribute(parts: Readonly<Record<string, string>>, doc: string): HideDeclaration {
  return { read: hideTokens, default: [], doc, parts };
}

/** The name of the attribute every element has (a list of its parts not to show). */
export const HIDE_ATTRIBUTE = 'hide';

/**
 * Defines on `element`'s prototype a property for each declaration with `property`: the
 * getter gives the attribute as written (`text`) or its last good value (`value`, through
 * `valueOf`), the setter sets the attribute (null removes it).
 */
export function defineReflected(element: { prototype: HTMLElement }, declarations: Declarations, valueOf: (el: HTMLElement, name: string) => unknown): void {
  for (const [name, d] of Object.entries(declarations)) {
    if (!d.property || Object.hasOwn(element.prototype, name)) continue;
    const kind = d.property;
    Object.defineProperty(element.prototype, name, {
      configurable: true,
      get(this: HTMLElement) {
        return kind === 'text' ? this.getAttribute(name) : valueOf(this, name);
      },
      set(this: HTMLElement, value: unknown) {
        if (value === null || value === undefined) this.removeAttribute(name);
        else this.setAttribute(name, String(value));
      },
    });
  }
}
