import { type Diagnosis, type ExerciseType, randomSeed } from '../../index.js';
import type { ExerciseAnswerDetail, QuatlabExercise } from '../exercise/exercise-element.js';
import { QuatlabElement } from '../shared/quatlab-element.js';
import { SET_ATTRIBUTES, SOURCE_ATTRIBUTES, type SetAttribute } from './attributes.js';
import type { Reflected } from '../shared/declared-attributes.js';
import { type PlanItem, childPlan, generatedPlan, planSignature, retrySeed } from './plan.js';
import { MAX_KEPT_DIAGNOSES, SetStore } from './store.js';
import { type ItemResult, NO_RESULT, restoredDiagnosis, scoreText, summaryItems, titleOf } from './summary.js';
import { exerciseSetCss } from './styles.js';
import { setStatement, type XapiStatement } from '../../scorm/xapi.js';

/** One exercise in a set's events: its problem and its best checked answer. */
export interface ExerciseSetExercise {
  type: ExerciseType;
  seed: number;
  level: number;
  correct: boolean;
  /** The best score of its checked answers, 0 to 1 (0 when not answered). */
  score: number;
  /** Checked attempts at this problem. */
  attempts: number;
  /** The mistakes of that best answer, as in `quatlab-answer` (none when it is right or not answered). */
  diagnoses: Diagnosis[];
}

/** Detail of `quatlab-set-progress` and `quatlab-set-complete`. */
export interface ExerciseSetDetail {
  /** The sum of the exercises' scores. */
  score: number;
  /** The number of exercises (each scores at most 1). */
  maxScore: number;
  /** score / maxScore, 0 to 1. */
  scaled: number;
  /** Whether scaled reaches `mastery`. */
  passed: boolean;
  exercises: ExerciseSetExercise[];
}

/** Detail of `quatlab-set-complete`: the set's result, and it as an xAPI 1.0.3 statement (verb `passed` or `failed`; see scorm/xapi.ts). */
export interface ExerciseSetCompleteDetail extends ExerciseSetDetail {
  statement: XapiStatement;
}

// The embed iframe's height: an exercise (see <quatlab-exercise>) with the set's header and buttons.
const EMBED_HEIGHT = 760;
/** The attributes of a child exercise that make its problem (and what it hides). */
const CHILD_ATTRIBUTES = ['type', 'seed', 'level', 'mode', 'hide'];

const TEMPLATE = `
<section class="set" part="set" aria-label="Exercise set">
  <header>
    <h3 part="title">Exercise set</h3>
    <p class="position" part="position"></p>
    <p class="score" part="score"></p>
  </header>
  <div class="progress" part="progress">
    <div class="bar" role="progressbar" aria-label="Exercises answered" aria-valuemin="0"><span></span></div>
    <span class="answered"></span>
  </div>
  <p class="alert" role="alert" part="alert"></p>
  <p class="announce sr-only" role="status" aria-live="polite"></p>
  <div class="exercises" part="exercises"></div>
  <nav class="nav" part="navigation" aria-label="Exercises">
    <button type="button" class="previous" part="previous">Previous</button>
    <button type="button" class="next" part="next">Next</button>
    <button type="button" class="finish" part="finish">See results</button>
  </nav>
  <section class="summary" part="summary" hidden>
    <h4 tabindex="-1">Results</h4>
    <p class="verdict" part="verdict"></p>
    <ol class="results" part="results"></ol>
    <div class="summary-actions">
      <button type="button" class="retry" part="retry">Retry the wrong ones</button>
      <button type="button" class="review" part="review">Back to the exercises</button>
    </div>
  </section>
</section>`;

/**
 * `<quatlab-exercise-set>`: a sequence of auto-checked exercises with a progress bar, the
 * running score, a summary that says what went wrong, and a retry of the wrong ones.
 *
 * The exercises are its child `<quatlab-exercise>` elements (their `type`, `seed`, `level`, `mode`
 * and `hide`; the children themselves are not shown), or, without children, generated from `types`,
 * `count`, `seed`, `level` and `mode`. Each exercise counts its best checked answer.
 *
 * @event quatlab-set-progress - after each checked answer and each retry; detail `{ score, maxScore, scaled, passed,
 *   exercises: [{ type, seed, level, correct, score, attempts, diagnoses }] }`.
 * @event quatlab-set-complete - when the results are shown, and after each answer once every exercise is answered; the same detail.
 *
 * @csspart set - the whole widget.
 * @csspart title - "Exercise set".
 * @csspart position - "Exercise 2 of 5" (or "Results").
 * @csspart score - the running score.
 * @csspart progress - the bar of the exercises answered, and their number.
 * @csspart exercises - the exercises (one `<quatlab-exercise>` each; one is shown at a time, every one on paper).
 * @csspart navigation - the Previous, Next and See results buttons.
 * @csspart previous - "Previous".
 * @csspart next - "Next".
 * @csspart finish - "See results".
 * @csspart summary - the results: the verdict, each exercise's result and what went wrong, and the buttons.
 * @csspart verdict - the score and whether it passes.
 * @csspart results - the list of the exercises' results (each item's `data-codes` holds its mistakes' codes).
 * @csspart retry - "Retry the wrong ones with new problems".
 * @csspart review - "Back to the exercises".
 * @csspart share - the "Copy link" / "Copy embed code" buttons: the link opens embed.html with this set (types,
 *   count, seed, level, mode, mastery, storage-key; a set of children is linked as the generated set of their types).
 * @cssproperty --quatlab-accent - the bar, See results and Retry. The other colours: as `<quatlab-exercise>`.
 */
export class QuatlabExerciseSet extends QuatlabElement<{ 'quatlab-set-progress': ExerciseSetDetail; 'quatlab-set-complete': ExerciseSetCompleteDetail }, typeof SET_ATTRIBUTES> {
  static override readonly attributes = SET_ATTRIBUTES;

  /** The set draws its problems and words them (generateExercise, explain): the exercise module. */
  protected override get usesExercises(): boolean {
    return true;
  }

  readonly #set = this.$('.set');
  readonly #exercises = this.$('.exercises');
  readonly #summary = this.$('.summary');
  #items: PlanItem[] = [];
  #results: ItemResult[] = [];
  #elements: QuatlabExercise[] = [];
  #current = 0;
  /** When the set was shown (performance.now()), for the statement's duration. */
  #startedAt = performance.now();
  #view: 'exercises' | 'summary' = 'exercises';
  #setSeed = 0;
  #drawnSeed: number | undefined;
  #signature = '';
  #childMode = false;
  // What the set was made from: a reconnection with the same attributes and children keeps it.
  #loadedFrom: string | undefined;
  readonly #observer = new MutationObserver(() => this.ready && this.#sourceText() !== this.#loadedFrom && this.#load());

  constructor() {
    super(TEMPLATE, exerciseSetCss());
    this.$('.previous').addEventListener('click', () => this.previous());
    this.$('.next').addEventListener('click', () => this.next());
    this.$('.finish').addEventListener('click', () => this.finish());
    this.$('.retry').addEventListener('click', () => this.retry());
    this.$('.review').addEventListener('click', () => this.#show(Math.max(0, this.#results.findIndex((r) => !r.correct)), true));
    this.#exercises.addEventListener('quatlab-answer', (e) => this.#onAnswer(e as CustomEvent<ExerciseAnswerDetail>));
    this.#set.append(this.shareControls(() => ({ attributes: this.#shareAttributes(), height: EMBED_HEIGHT, pinnedSeed: this.getAttribute('seed') })));
  }

  /** The set's score and each exercise's result (the events' detail); undefined until set up. */
  get result(): ExerciseSetDetail | undefined {
    if (this.#loadedFrom === undefined) return undefined;
    const exercises = this.#items.map((item, k): ExerciseSetExercise => {
      const r = this.#results[k] ?? NO_RESULT;
      return { type: item.type, seed: item.seed, level: item.level, correct: r.correct, score: r.score, attempts: r.attempts, diagnoses: r.diagnoses };
    });
    const score = Math.round(exercises.reduce((sum, e) => sum + e.score, 0) * 1e9) / 1e9;
    const maxScore = exercises.length;
    const scaled = maxScore ? score / maxScore : 0;
    return { score, maxScore, scaled, passed: maxScore > 0 && scaled >= this.attr('mastery') - 1e-12, exercises };
  }

  /** The exercise shown, from 0 (the number of exercises while the results are shown). */
  get position(): number {
    return this.#view === 'summary' ? this.#items.length : this.#current;
  }

  /** Shows the next exercise. */
  next(): void {
    if (this.#current < this.#items.length - 1) this.#show(this.#current + 1, true);
  }

  /** Shows the exercise before (from the results: the last one). */
  previous(): void {
    if (this.#view === 'summary') this.#show(this.#items.length - 1, true);
    else if (this.#current > 0) this.#show(this.#current - 1, true);
  }

  /** Shows the results (and fires `quatlab-set-complete`). */
  finish(): void {
    if (!this.#items.length) return;
    this.#view = 'summary';
    this.#render();
    this.#save();
    this.$('.summary h4').focus();
    this.#emitComplete();
  }

  /** A new problem (a new seed) for each exercise answered wrong; shows the first of them. */
  retry(): void {
    const wrong = this.#results.flatMap((r, k) => (r.answered && !r.correct ? [k] : []));
    if (!wrong.length) return;
    for (const k of wrong) {
      this.#items[k] = { ...this.#items[k], seed: retrySeed(this.#items[k].seed) };
      this.#results[k] = NO_RESULT;
      this.#elements[k].setAttribute('seed', String(this.#items[k].seed));
    }
    this.#show(wrong[0], true, `${wrong.length} new problem${wrong.length > 1 ? 's' : ''} for the exercises answered wrong.`);
    this.#emitProgress();
  }

  protected setUp(): void {
    this.#observer.observe(this, { childList: true, subtree: true, attributes: true, attributeFilter: CHILD_ATTRIBUTES });
    if (this.#loadedFrom !== this.#sourceText()) this.#load(); // else the set shown stays
  }

  protected override tearDown(): void {
    this.#observer.disconnect();
  }

  protected attributeChanged(name: SetAttribute, old: string | null, value: string | null): void {
    if (old === value) return;
    if (name === 'mastery') {
      // Only the verdict depends on it: the exercises and the answers stay.
      this.#loadedFrom = this.#sourceText();
      this.#render();
      return;
    }
    if (name === 'seed') this.#drawnSeed = undefined;
    this.#load();
  }

  #children(): Element[] {
    return [...this.children].filter((c) => c.localName === 'quatlab-exercise');
  }

  #sourceText(): string {
    const attributes = SOURCE_ATTRIBUTES.map((name) => this.getAttribute(name));
    const children = this.#children().map((c) => CHILD_ATTRIBUTES.map((name) => c.getAttribute(name)));
    return JSON.stringify([attributes, children]);
  }

  /** Reads the attributes and the children, reports what is wrong, resumes what is kept, and shows the set. */
  #load(): void {
    this.#loadedFrom = this.#sourceText();
    // The attributes' own problems are the base's (under attr:name); these are the set's, in order.
    const problems: string[] = [];
    const options = { types: this.attr('types'), count: this.attr('count'), level: this.attr('level'), mode: this.attr('mode') };
    const seedAttribute = this.attr('seed');
    const children = this.#children();
    this.#childMode = children.length > 0;
    if (this.#childMode) {
      const unused = (['types', 'count', 'level', 'mode'] as const).filter((name) => this.hasAttribute(name));
      if (unused.length) problems.push(`${unused.join(', ')}: not used, since the set is made of its ${children.length} <quatlab-exercise> children (their own attributes apply)`);
    }
    const plan = (seed: number) => (this.#childMode ? childPlan(children, seed) : { items: generatedPlan(options, seed), problems: [] });
    // The signature does not depend on the derived seeds: read the plan once to find what is kept.
    this.#signature = planSignature(plan(0).items, seedAttribute);
    const store = this.#store();
    const storeProblem = store?.problem();
    if (storeProblem) problems.push(`storage-key="${this.getAttribute('storage-key')}": ${storeProblem}`);
    const kept = store?.get(this.#signature);
    this.#setSeed = seedAttribute ?? this.#drawnSeed ?? kept?.seed ?? randomSeed();
    if (seedAttribute === undefined) this.#drawnSeed = this.#setSeed;
    const made = plan(this.#setSeed);
    problems.push(...made.problems);
    this.#items = made.items;
    const resumed = kept && kept.seed === this.#setSeed && kept.items.length === this.#items.length ? kept : undefined;
    this.#results = this.#items.map((item, k) => {
      const r = resumed?.items[k];
      if (!r) return NO_RESULT;
      this.#items[k] = { ...item, seed: r.seed };
      return { answered: r.answered, correct: r.correct, score: r.score, attempts: r.attempts, diagnoses: r.diagnoses.map((d) => restoredDiagnosis(this.#items[k], d)), unexplained: r.unexplained };
    });
    this.clearErrors('set:');
    problems.forEach((message, k) => this.setError(`set:${k}`, message));
    this.#elements = this.#items.map((item) => this.#exerciseElement(item));
    this.#exercises.replaceChildren(...this.#elements);
    this.#view = resumed && resumed.current >= this.#items.length ? 'summary' : 'exercises';
    this.#current = Math.min(resumed?.current ?? 0, Math.max(0, this.#items.length - 1));
    this.#render();
  }

  /** The `<quatlab-exercise>` of an item: the set draws the seeds and shares itself, so no New problem and no share. */
  #exerciseElement(item: PlanItem): QuatlabExercise {
    const el = document.createElement('quatlab-exercise');
    el.setAttribute('type', item.type);
    el.setAttribute('seed', String(item.seed));
    el.setAttribute('level', String(item.level));
    if (item.mode !== 'final') el.setAttribute('mode', item.mode);
    el.setAttribute('hide', `new share ${item.hide}`.trim());
    return el;
  }

  #show(index: number, focus = false, announcement?: string): void {
    this.#view = 'exercises';
    this.#current = Math.min(Math.max(0, index), this.#items.length - 1);
    this.#render();
    this.#save();
    const item = this.#items[this.#current];
    if (item) this.$('.announce').textContent = `${announcement ? `${announcement} ` : ''}Exercise ${this.#current + 1} of ${this.#items.length}: ${titleOf(item.type)}.`;
    // The new exercise's first answer field (its shadow root is open), else the Next button stays focused.
    if (focus) this.#elements[this.#current]?.shadowRoot?.querySelector<HTMLInputElement>('input')?.focus();
  }

  /** Shows the position, the bar, the score, the exercise shown or the summary. */
  #render(): void {
    const count = this.#items.length;
    const result = this.result;
    const answered = this.#results.filter((r) => r.answered).length;
    const summary = this.#view === 'summary';
    this.#set.dataset.view = this.#view;
    this.$('.position').textContent = count === 0 ? '' : summary ? `Results of ${count} exercise${count === 1 ? '' : 's'}` : `Exercise ${this.#current + 1} of ${count}`;
    this.$('.score').textContent = result ? `Score ${scoreText(result.score)} of ${result.maxScore}` : '';
    const bar = this.$('.bar');
    bar.setAttribute('aria-valuemax', String(count));
    bar.setAttribute('aria-valuenow', String(answered));
    bar.setAttribute('aria-valuetext', `${answered} of ${count} answered`);
    this.$('.bar > span').style.width = `${count ? (100 * answered) / count : 0}%`;
    this.$('.answered').textContent = `${answered} of ${count} answered`;
    this.#elements.forEach((el, k) => el.toggleAttribute('data-current', k === this.#current && !summary));
    this.$<HTMLButtonElement>('.previous').disabled = this.#current === 0;
    this.$<HTMLButtonElement>('.next').disabled = this.#current >= count - 1;
    this.#summary.hidden = !summary;
    if (!summary || !result) return;
    const percent = Math.round(result.scaled * 1000) / 10;
    const needed = Math.round(this.attr('mastery') * 1000) / 10;
    const verdict = this.$('.verdict');
    verdict.className = `verdict ${result.passed ? 'passed' : 'not-passed'}`;
    const left = count - answered;
    verdict.textContent = `Score ${scoreText(result.score)} of ${count} (${percent}%): ${result.passed ? 'passed' : `not passed yet (${needed}% passes)`}.${left ? ` ${left} exercise${left === 1 ? ' is' : 's are'} not answered.` : ''}`;
    this.$('.results').replaceChildren(...summaryItems(this.#items, this.#results));
    const wrong = this.#results.filter((r) => r.answered && !r.correct).length;
    const retry = this.$<HTMLButtonElement>('.retry');
    retry.hidden = wrong === 0;
    retry.textContent = `Retry the wrong one${wrong === 1 ? '' : 's'} with new problems`;
  }

  #onAnswer(e: CustomEvent<ExerciseAnswerDetail>): void {
    const exercise = e.target as QuatlabExercise;
    const k = this.#elements.indexOf(exercise);
    if (k < 0) return;
    const d = e.detail;
    const before = this.#results[k];
    // No mistake explains it: the wrong parts, as the exercise marked them, for the summary's words.
    const unexplained = d.correct || d.diagnoses.length ? [] : [...(exercise.shadowRoot?.querySelectorAll<HTMLElement>('.part.wrong') ?? [])].map((p) => p.dataset.part ?? '').filter(Boolean);
    // Each exercise counts its best answer: a later wrong one does not take back a right one.
    this.#results[k] = !before.answered || d.score >= before.score
      ? { answered: true, correct: d.correct, score: d.score, attempts: d.attempts, diagnoses: d.correct ? [] : d.diagnoses, unexplained }
      : { ...before, attempts: d.attempts };
    this.#render();
    this.#save();
    this.#emitProgress();
    if (this.#results.every((r) => r.answered)) this.#emitComplete();
  }

  #emitProgress(): void {
    const detail = this.result;
    if (detail) this.emit('quatlab-set-progress', detail);
  }

  #emitComplete(): void {
    const detail = this.result;
    if (detail) this.emit('quatlab-set-complete', { ...detail, statement: setStatement(detail, location.href, performance.now() - this.#startedAt) });
  }

  /** Where the set is kept: the storage-key's item (none without a key, or with one refused). */
  #store(): SetStore | undefined {
    const key = this.attr('storage-key');
    return key ? new SetStore(key) : undefined;
  }

  #save(): void {
    this.#store()?.save({
      plan: this.#signature,
      seed: this.#setSeed,
      current: this.position,
      items: this.#results.map((r, k) => ({
        seed: this.#items[k].seed,
        answered: r.answered,
        correct: r.correct,
        score: r.score,
        attempts: r.attempts,
        diagnoses: r.diagnoses.slice(0, MAX_KEPT_DIAGNOSES).map((d) => ({ code: d.code, step: d.step, ...(d.form ? { form: d.form } : {}) })),
        unexplained: r.unexplained.slice(0, MAX_KEPT_DIAGNOSES),
      })),
    });
  }

  /**
   * The set as attributes (for the embed link): the seed drawn included, so that the link
   * shows the same set. A set of children is linked as the generated set of their types
   * (the same problems where the children had no seeds of their own and one level).
   */
  #shareAttributes(): Partial<Record<SetAttribute, string | null>> {
    const attr = (name: SetAttribute) => this.getAttribute(name);
    if (this.#loadedFrom === undefined) return {}; // as written (the base's)
    const items = this.#items;
    const uniform = <T>(values: T[]) => (values.every((v) => v === values[0]) ? values[0] : undefined);
    const level = this.#childMode ? (uniform(items.map((i) => i.level)) ?? SET_ATTRIBUTES.level.default) : this.attr('level');
    const mode = this.#childMode ? (uniform(items.map((i) => i.mode)) ?? 'final') : this.attr('mode');
    return {
      types: this.#childMode ? items.map((i) => i.type).join(' ') : attr('types'),
      count: this.#childMode ? String(items.length) : attr('count'),
      seed: String(this.#setSeed),
      level: level === 1 ? null : String(level),
      mode: mode === 'final' ? null : mode,
    };
  }
}

export interface QuatlabExerciseSet extends Reflected<typeof SET_ATTRIBUTES> {}
