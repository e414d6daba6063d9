// The base of every quatlab element (as ModelViewerElementBase and ShoelaceElement are): the
// shadow root and its sheets, the template, loading the core on connect, `hide`, the share
// controls, the inline alert, events. An element with a 3D view builds on ViewElement
// (view-element.ts: the stage and the frame loop), an animated one on AnimatedElement; each
// element keeps only what it shows.
import { QuatError, init } from '../../index.js';
import { tooLong } from './attributes.js';
import { type Declarations, HIDE_ATTRIBUTE, type HideDeclaration, type ValueOf, defineReflected } from './declared-attributes.js';
import { readHide } from './hide.js';
import { studentComputeMessage, studentMessage } from './student-messages.js';
import { adoptMathStyles } from './tex.js';
import { shareControls, shareSheet } from './share.js';
import { watchScrollRegions } from './scroll-regions.js';
import { themeSheet } from './theme.js';

/**
 * An error's message (a thrown non-Error as text). With the `text` that was read, a PARSE
 * error says in words what is wrong with it (no column numbers: student-messages.ts); a zero
 * quaternion or axis, or a number too large, is said in plain words too.
 */
export function messageOf(error: unknown, text?: string): string {
  if (text !== undefined && error instanceof QuatError && error.code === 'PARSE') return studentMessage(error, text);
  if (error instanceof QuatError) return studentComputeMessage(error.code) ?? error.message;
  return error instanceof Error ? error.message : String(error);
}

/** The marker the base sets on what `hide` hides: the theme gives it `display: none !important`. */
const HIDDEN_MARK = 'data-quatlab-hidden';

/** The classes whose reflected properties are defined (once, when the browser first reads `observedAttributes`). */
const REFLECTED = new WeakSet<object>();

/** Whether `key` has a setter on `proto` or the prototypes above it, up to HTMLElement's. */
function hasSetter(proto: object | null, key: string): boolean {
  for (let p = proto; p && p !== HTMLElement.prototype; p = Object.getPrototypeOf(p) as object | null) {
    const descriptor = Object.getOwnPropertyDescriptor(p, key);
    if (descriptor) return descriptor.set !== undefined;
  }
  return false;
}

/**
 * The base class. What it gives every element is in the reference of each (web/scripts/reference.mjs
 * adds these tags to every element's own):
 *
 * @csspart alert - the inline message about a bad attribute or input (`role="alert"`).
 * @csspart share - the "Copy link" / "Copy embed code" buttons: the link opens embed.html with the current state.
 * @cssproperty --quatlab-bg - the background.
 * @cssproperty --quatlab-fg - the text colour.
 * @cssproperty --quatlab-muted - secondary text (labels, hints, the slider's value, the answer formats).
 * @cssproperty --quatlab-border - the borders of the widget and of its fieldsets, boxes and steps.
 * @cssproperty --quatlab-panel - the background of the panels: the 3D view, the plot, the given values, the selected step, the worked solution.
 * @cssproperty --quatlab-accent - the accent colour (buttons, the slider, the selected step, a right answer).
 * @cssproperty --quatlab-focus - the keyboard focus ring.
 * @cssproperty --quatlab-error - the alert's text, and a wrong or unreadable answer.
 * @cssproperty --quatlab-error-bg - the alert's background.
 * @cssproperty --quatlab-font - the font family.
 * @cssproperty --quatlab-radius - the corner radius of the widget.
 *
 * `Events` maps each `quatlab-*` event the element fires to its detail, `A`
 * is the element's {@link QuatlabElement.attributes} (declared-attributes.ts).
 *
 * Lifecycle, one rule for every element: on each connection the core is loaded, then
 * {@link setUp} runs, once, if the element is still connected then (an element appended,
 * removed and appended again in one tick is connected twice before the core's promise
 * resolves: only the set-up of the connection still current runs, or two scenes are built
 * and the first never disposed). {@link ready} is true from that set-up to the disconnect;
 * every declared attribute is read just before it, and a change after it is read, then
 * handed to {@link attributeChanged}.
 *
 * Reading an attribute, one rule too: a value over the length cap is not read; a bad one is
 * reported in the alert under `attr:name`, and the last good value (the default, before any)
 * stays; {@link attributeRefused} or {@link attributeAccepted} says which happened.
 */
export abstract class QuatlabElement<Events extends Record<string, unknown> = Record<string, never>, A extends Declarations = Declarations> extends HTMLElement {
  protected readonly root: ShadowRoot;
  readonly #alert: HTMLElement;
  readonly #errors = new Map<string, string>();
  /** What is wrong with the `hide` value (kept apart: an element clearing its own problems keeps it). */
  #hideProblem: string | undefined;
  /** The tokens of `hide` that apply now. */
  #hidden = new Set<string>();
  #connection = 0;
  #ready = false;
  /** Stops keeping the overflowing formulas reachable by keyboard (while connected). */
  #stopScrollRegions: (() => void) | undefined;
  /** The last good value of each declared attribute read so far. */
  readonly #values = new Map<string, unknown>();

  /**
   * @param template - the shadow DOM's HTML: it holds one `[role="alert"]`.
   * @param sheet - the element's own styles (after the theme's, before KaTeX's and the share controls').
   */
  constructor(template: string, sheet: CSSStyleSheet) {
    super();
    this.root = this.attachShadow({ mode: 'open' });
    this.root.adoptedStyleSheets = [themeSheet(), sheet, shareSheet()];
    adoptMathStyles(this.root);
    this.root.innerHTML = template;
    this.#alert = this.$('[role="alert"]');
  }

  /** The first element of the shadow DOM that matches `selector` (the template has it). */
  protected $<T extends Element = HTMLElement>(selector: string): T {
    return this.root.querySelector(selector) as T;
  }

  /** Whether the core is loaded and this connection is set up. */
  protected get ready(): boolean {
    return this.#ready;
  }

  /** Whether the element needs the exercise module (loaded only for the elements that do). */
  protected get usesExercises(): boolean {
    return false;
  }

  connectedCallback(): void {
    this.#upgradeProperties();
    const id = ++this.#connection;
    this.#stopScrollRegions?.();
    this.#stopScrollRegions = watchScrollRegions(this, this.root);
    init({ exercises: this.usesExercises }).then(
      () => {
        if (id !== this.#connection) return; // a later connection sets up instead
        this.#ready = true;
        for (const name of Object.keys(this.#declarations())) if (name !== HIDE_ATTRIBUTE) this.#read(name);
        this.setUp();
      },
      (error: unknown) => id === this.#connection && this.setError('init', `The quatlab core failed to load: ${String(error)}`),
    );
  }

  /**
   * A property a script set before the element was defined (the embed in parts defines it when
   * its part arrives) is an own property of the element, which hides the class's accessor:
   * each such value is handed to its setter now, as if set after the definition. A value the
   * setter refuses is shown in the alert, as a bad attribute is.
   */
  #upgradeProperties(): void {
    const own = this as unknown as Record<string, unknown>;
    for (const key of Object.keys(own)) {
      if (!hasSetter(Object.getPrototypeOf(this) as object, key)) continue;
      const value = own[key];
      delete own[key];
      try {
        own[key] = value;
      } catch (error) {
        this.setError(`property:${key}`, `${key}: ${messageOf(error)}`);
      }
    }
  }

  disconnectedCallback(): void {
    this.#connection++; // a set-up still waiting for the core will not run
    this.#ready = false;
    this.#stopScrollRegions?.();
    this.#stopScrollRegions = undefined;
    this.tearDown();
  }

  attributeChangedCallback(name: string, old: string | null, value: string | null): void {
    if (name === HIDE_ATTRIBUTE) this.#applyHide(value);
    else if (this.#ready) {
      this.#read(name);
      this.attributeChanged(name, old, value);
    }
  }

  // ---- the declared attributes ----

  /**
   * Each attribute of the element, declared once (declared-attributes.ts): the base derives
   * from it what the browser observes, the reading and its alerts, the reflected
   * properties, what Copy link keeps, and the reference docs. The base adds `hide`.
   */
  static readonly attributes: Declarations = {};

  /** What the browser reports changes of: the declared attributes and `hide`, which every element has. */
  static get observedAttributes(): readonly string[] {
    if (!REFLECTED.has(this)) {
      REFLECTED.add(this);
      defineReflected(this, this.attributes, (el, name) => (el as QuatlabElement).#value(name));
    }
    const names = Object.keys(this.attributes);
    return names.includes(HIDE_ATTRIBUTE) ? names : [...names, HIDE_ATTRIBUTE];
  }

  #declarations(): Declarations {
    return (this.constructor as typeof QuatlabElement).attributes;
  }

  #value(name: string): unknown {
    return this.#values.has(name) ? this.#values.get(name) : this.#declarations()[name]?.default;
  }

  /** The last good value of a declared attribute (its default while absent, or before any good one). */
  protected attr<K extends keyof A & string>(name: K): ValueOf<A[K]> {
    return this.#value(name) as ValueOf<A[K]>;
  }

  /** Reads a declared attribute: its value, or what is wrong with it under `attr:name`. */
  #read(name: string): void {
    const declaration = this.#declarations()[name];
    if (!declaration) return;
    const text = this.getAttribute(name);
    const long = tooLong(name, text);
    this.setError(`attr:${name}`, long);
    if (long !== undefined) return this.attributeRefused(name);
    try {
      const value = text !== null ? declaration.read(text) : declaration.absentText !== undefined ? declaration.read(declaration.absentText) : declaration.default;
      this.#values.set(name, value);
      if (text !== null) this.setError(`attr:${name}`, declaration.warn?.(value, text));
    } catch (error) {
      this.attributeError(name, text, error);
      return this.attributeRefused(name);
    }
    this.attributeAccepted(name);
  }

  /** A declared attribute's value (or its absence) was read: {@link attr} gives it now. */
  protected attributeAccepted(_name: string): void {}

  /** A declared attribute's value was refused (the alert says why): {@link attr} keeps the last good one. */
  protected attributeRefused(_name: string): void {}

  // ---- hide: the parts a lecturer does not want shown ----

  /**
   * What `hide` can hide: each token (lower case) and the selectors, in the shadow DOM, of
   * what it hides, as the element's `hide: hideAttribute(parts, doc)` declares them.
   */
  static get hideable(): Readonly<Record<string, string>> {
    return (this.attributes[HIDE_ATTRIBUTE] as HideDeclaration | undefined)?.parts ?? {};
  }

  /** Whether `hide` hides the part `token` now. */
  protected hides(token: string): boolean {
    return this.#hidden.has(token);
  }

  /**
   * Hides what the tokens of `value` name, shows the rest, and reports unknown tokens (the
   * known ones still apply, and the {@link REVEALING_PARTS} are hidden too until the value
   * is corrected). Hidden parts get a marker the theme gives `display: none
   * !important`: out of the tab order and the accessibility tree, and the element's own
   * code setting `hidden = false` on them does not show them.
   */
  #applyHide(value: string | null): void {
    const hideable = (this.constructor as typeof QuatlabElement).hideable;
    const { hidden, problem } = readHide(HIDE_ATTRIBUTE, value, Object.keys(hideable));
    this.#hidden = hidden;
    for (const [token, selectors] of Object.entries(hideable)) {
      for (const el of this.root.querySelectorAll(selectors)) el.toggleAttribute(HIDDEN_MARK, hidden.has(token));
    }
    this.#hideProblem = problem;
    this.#showErrors();
    this.hideChanged();
  }

  /** `hide` changed (an element hiding more than its selectors say, e.g. words about a hidden part). */
  protected hideChanged(): void {}

  /**
   * The "Copy link" / "Copy embed code" controls. What they copy: every declared attribute
   * kept in links (`share`, default true) as written (unless too long to be read), `hide`
   * included, with what `state` gives instead (an element's current values, user edits
   * included; null leaves one out).
   */
  protected shareControls(state: () => { attributes?: Partial<Record<keyof A & string, string | null>>; height?: number; pinnedSeed?: string | null }): HTMLElement {
    return shareControls(() => {
      const { attributes: current, ...rest } = state();
      const written = (name: string) => {
        const text = this.getAttribute(name);
        return tooLong(name, text) ? null : text;
      };
      const attributes: Record<string, string | null> = {};
      for (const [name, d] of Object.entries(this.#declarations())) if (d.share !== false && name !== HIDE_ATTRIBUTE) attributes[name] = written(name);
      Object.assign(attributes, current, { [HIDE_ATTRIBUTE]: written(HIDE_ATTRIBUTE) });
      return { tag: this.localName, attributes, ...rest };
    });
  }

  /** Reads every attribute and shows the element (the core is loaded). */
  protected abstract setUp(): void;

  /** Lets go of what {@link setUp} made (beyond a view's stage, which ViewElement disposes). */
  protected tearDown(): void {}

  /** A declared attribute changed while {@link ready} (and has been read: {@link attr}). */
  protected abstract attributeChanged(name: keyof A & string, old: string | null, value: string | null): void;

  // ---- the inline alert: every problem at once, each under its own key ----

  /** Sets (or, with undefined, clears) the problem under `key`, and shows them all. */
  protected setError(key: string, message: string | undefined): void {
    if (message === undefined) this.#errors.delete(key);
    else this.#errors.set(key, message);
    this.#showErrors();
  }

  #showErrors(): void {
    // textContent: attribute text is never parsed as HTML.
    this.#alert.textContent = [...this.#errors.values(), ...(this.#hideProblem ? [this.#hideProblem] : [])].join(' · ');
  }

  /** Reports a bad attribute value as `name="value": message` (under the key `attr:name`). */
  protected attributeError(name: string, value: string | null, error: unknown): void {
    this.setError(`attr:${name}`, `${name}="${value ?? ''}": ${messageOf(error, value ?? '')}`);
  }

  /** Clears every problem whose key starts with `prefix`. */
  protected clearErrors(prefix: string): void {
    for (const key of [...this.#errors.keys()]) if (key.startsWith(prefix)) this.#errors.delete(key);
    this.setError(prefix, undefined);
  }

  /** The alert's text (what the user reads). */
  protected get errorText(): string {
    return this.#alert.textContent ?? '';
  }

  /** Fires a `quatlab-*` event: bubbling and composed, out of the shadow root. */
  protected emit<K extends keyof Events & string>(type: K, detail: Events[K]): void {
    this.dispatchEvent(new CustomEvent(type, { bubbles: true, composed: true, detail }));
  }
}
