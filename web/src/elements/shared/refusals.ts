// Value attributes that were refused before the page gave a good value for them: for those,
// an element shows no derivation and no view (its alert says what was refused), rather than
// its default values as if the page had written them. A value that replaces a good one keeps
// that one (the last good value from the page), and the user's own input counts as a value.

const inWords = (words: readonly string[]) => (words.length < 2 ? words.join('') : `${words.slice(0, -1).join(', ')} and ${words.at(-1)}`);

/** Hides what is derived where a refused attribute is needed, with a sentence that says why. */
export class Refusals {
  /** The attributes with a good value from the page (absent counts: the default is the page's choice). */
  readonly #good = new Set<string>();
  /** The attributes refused with no good value before them. */
  readonly #refused = new Set<string>();
  #blocking: string[] = [];
  #applied = false;

  /**
   * @param layout - the element's layout root: it gets `data-refused` while something is refused,
   *   which the shared theme uses to hide the view, the steps, the formula and the readouts.
   * @param note - where the sentence goes (hidden while nothing is refused).
   */
  constructor(
    private readonly layout: HTMLElement,
    private readonly note: HTMLElement,
  ) {}

  /** The attribute's value (or its absence) was read. */
  accept(name: string): void {
    this.#good.add(name);
    this.#refused.delete(name);
  }

  /** The attribute's value was refused: with no good value before it, nothing is derived from it. */
  refuse(name: string): void {
    if (!this.#good.has(name)) this.#refused.add(name);
  }

  /** The user gave the value (a box, a drag, the slider): the refused attribute no longer decides. */
  replace(name: string): void {
    this.#refused.delete(name);
  }

  /** Whether `name` is one of the refused attributes that hide the derivation now. */
  blocks(name: string): boolean {
    return this.#blocking.includes(name);
  }

  /** Whether a derivation is shown (nothing that is refused is needed): what `apply` last decided. */
  get shown(): boolean {
    return this.#blocking.length === 0;
  }

  /**
   * Shows the derived parts, or hides them when one of `needed` (the attributes the current
   * state is computed from) is refused; returns whether they are shown. `hint` ends the
   * sentence (what the user can do instead).
   */
  apply(needed: readonly string[], hint = ''): boolean {
    const blocking = needed.filter((name) => this.#refused.has(name));
    // Called on every frame of an animation: the DOM is written only when the answer changes.
    if (blocking.join() === this.#blocking.join() && this.#applied) return blocking.length === 0;
    this.#applied = true;
    this.#blocking = blocking;
    const blocked = this.#blocking.length > 0;
    this.layout.toggleAttribute('data-refused', blocked);
    this.note.hidden = !blocked;
    const names = inWords(this.#blocking.map((name) => `${name}="…"`));
    this.note.textContent = blocked ? `Nothing is shown for this widget: the page's ${names} could not be read (see the message above).${hint ? ` ${hint}` : ''}` : '';
    return !blocked;
  }
}
