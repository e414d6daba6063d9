// The base of every quatlab element (as ModelViewerElementBase and ShoelaceElement are): the
// shadow root and its sheets, the template, loading the core on connect, `hide`, the share
// controls, the inline alert, events. An element with a 3D view builds on ViewElement
// (view-element.ts: the stage and the frame loop), an animated one on AnimatedElement; each
// element keeps only what it shows.
import { QuatError, init } from '../../index.js';
import { tooLong } from './attributes.js';
import { studentComputeMessage, studentMessage } from './student-messages.js';
import { adoptMathStyles } from './tex.js';
import { type ShareState, shareControls, shareSheet } from './share.js';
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

/** The attribute every element has: a list of its parts not to show (see {@link QuatlabElement.hideable}). */
export const HIDE_ATTRIBUTE = 'hide';

/** The marker the base sets on what `hide` hides: the theme gives it `display: none !important`. */
const HIDDEN_MARK = 'data-quatlab-hidden';

/**
 * What separates the words of `hide`: commas, and any Unicode space or invisible format
 * character (a zero-width space or word joiner pasted with the text is a separator, not
 * part of a word).
 */
const HIDE_SEPARATORS = /[\s,\p{Z}\p{Cf}]+/u;

/** The words of a `hide` value: split at separators, lower-cased, each once. */
export function hideTokens(value: string | null): string[] {
  return [...new Set((value ?? '').toLowerCase().split(HIDE_SEPARATORS).filter(Boolean))];
}

/**
 * The parts that give answers away. While `hide` holds a word that names no part (a typo, a
 * look-alike letter), these are hidden as well: a lecturer who wrote `hide` wanted something
 * out of the students' sight, most likely these (fail closed).
 */
export const REVEALING_PARTS: readonly string[] = ['solution', 'hints', 'steps'];

/** A word with what makes it unreadable shown: `"sоlution" (о is U+043E)`. */
function showWord(word: string): string {
  const odd = [...new Set([...word].filter((c) => !/[a-z0-9-]/.test(c)))];
  const codes = odd.map((c) => `${c} is U+${c.codePointAt(0)!.toString(16).toUpperCase().padStart(4, '0')}`);
  return `"${word}"${codes.length ? ` (${codes.join(', ')})` : ''}`;
}

/**
 * The part of `valid` that the word `word` names: the part itself, or its singular or plural
 * (`solutions` for `solution`, `hint` for `hints`: the parts mix both, and a lecturer should
 * not have to remember which). Undefined for a word naming no part.
 */
export function hidePart(word: string, valid: readonly string[]): string | undefined {
  return valid.find((part) => word === part || word === `${part}s` || `${word}s` === part);
}

/** `a`, `a and b`, `a, b and c`. */
const inWords = (words: readonly string[]) => (words.length < 2 ? words.join('') : `${words.slice(0, -1).join(', ')} and ${words.at(-1)}`);

/**
 * The base class. `Events` maps each `quatlab-*` event the element fires to its detail.
 *
 * Lifecycle, one rule for every element: on each connection the core is loaded, then
 * {@link setUp} runs, once, if the element is still connected then (an element appended,
 * removed and appended again in one tick is connected twice before the core's promise
 * resolves: only the set-up of the connection still current runs, or two scenes are built
 * and the first never disposed). {@link ready} is true from that set-up to the disconnect;
 * attribute changes before it are read by the set-up, after it by {@link attributeChanged}.
 */
export abstract class QuatlabElement<Events extends Record<string, unknown> = Record<string, never>> extends HTMLElement {
  protected readonly root: ShadowRoot;
  readonly #alert: HTMLElement;
  readonly #errors = new Map<string, string>();
  /** What is wrong with the `hide` value (kept apart: an element clearing its own problems keeps it). */
  #hideProblem: string | undefined;
  /** The tokens of `hide` that apply now. */
  #hidden = new Set<string>();
  #connection = 0;
  #ready = false;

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
    const id = ++this.#connection;
    init({ exercises: this.usesExercises }).then(
      () => {
        if (id !== this.#connection) return; // a later connection sets up instead
        this.#ready = true;
        this.setUp();
      },
      (error: unknown) => id === this.#connection && this.setError('init', `The quatlab core failed to load: ${String(error)}`),
    );
  }

  disconnectedCallback(): void {
    this.#connection++; // a set-up still waiting for the core will not run
    this.#ready = false;
    this.tearDown();
  }

  attributeChangedCallback(name: string, old: string | null, value: string | null): void {
    if (name === HIDE_ATTRIBUTE) this.#applyHide(value);
    else if (this.#ready) this.attributeChanged(name, old, value);
  }

  // ---- hide: the parts a lecturer does not want shown ----

  /**
   * What `hide` can hide: each token (lower case) and the selectors, in the shadow DOM, of
   * what it hides. An element declares its own (`static readonly hideable = { … }`).
   */
  static readonly hideable: Readonly<Record<string, string>> = {};

  /** The element's own attributes (`static readonly ownAttributes = [ … ]`); the base adds `hide`. */
  static readonly ownAttributes: readonly string[] = [];

  /** What the browser reports changes of: the element's own attributes and `hide`, which every element has. */
  static get observedAttributes(): readonly string[] {
    return [...this.ownAttributes, HIDE_ATTRIBUTE];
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
    const valid = Object.keys(hideable);
    const long = tooLong(HIDE_ATTRIBUTE, value);
    const tokens = long ? [] : hideTokens(value);
    const unknown = tokens.filter((t) => hidePart(t, valid) === undefined);
    this.#hidden = new Set(tokens.flatMap((t) => hidePart(t, valid) ?? []));
    // Fail closed: a word not understood (or a value too long to read) hides what gives answers away.
    const unsure = long !== undefined || unknown.length > 0;
    const closed = unsure ? valid.filter((part) => REVEALING_PARTS.includes(part) && !this.#hidden.has(part)) : [];
    for (const part of closed) this.#hidden.add(part);
    for (const [token, selectors] of Object.entries(hideable)) {
      for (const el of this.root.querySelectorAll(selectors)) el.toggleAttribute(HIDDEN_MARK, this.#hidden.has(token));
    }
    const quoted = (words: string[]) => inWords(words.map(showWord));
    const meanwhile = closed.length ? `; until that is corrected, ${inWords(closed.map((p) => `the ${p}`))} ${closed.length > 1 ? 'are' : 'is'} hidden too` : '';
    this.#hideProblem = long !== undefined
      ? `${long}${meanwhile}`
      : unknown.length
        ? `${HIDE_ATTRIBUTE}="${value}": ${quoted(unknown)} ${unknown.length > 1 ? 'are not parts' : 'is not a part'} of this element that can be hidden; it can hide ${inWords(valid)}${meanwhile}`
        : undefined;
    this.#showErrors();
    this.hideChanged();
  }

  /** `hide` changed (an element hiding more than its selectors say, e.g. words about a hidden part). */
  protected hideChanged(): void {}

  /**
   * The "Copy link" / "Copy embed code" controls for `state`, which also carry the `hide`
   * attribute (as written, unless too long to be read) into what they copy.
   */
  protected shareControls(state: ShareState): HTMLElement {
    return shareControls(() => {
      const s = state();
      const hide = this.getAttribute(HIDE_ATTRIBUTE);
      return { ...s, attributes: { ...s.attributes, [HIDE_ATTRIBUTE]: tooLong(HIDE_ATTRIBUTE, hide) ? null : hide } };
    });
  }

  /** Reads every attribute and shows the element (the core is loaded). */
  protected abstract setUp(): void;

  /** Lets go of what {@link setUp} made (beyond a view's stage, which ViewElement disposes). */
  protected tearDown(): void {}

  /** An observed attribute changed while {@link ready}. */
  protected abstract attributeChanged(name: string, old: string | null, value: string | null): void;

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

  /**
   * Whether an attribute value is too long to be read; if so it is reported under
   * `attr:name`, else that problem is cleared (so a value that reads replaces it).
   */
  protected refusedAsTooLong(name: string, value: string | null): boolean {
    const long = tooLong(name, value);
    this.setError(`attr:${name}`, long);
    return long !== undefined;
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
