import {
  type CheckResult,
  type Diagnosis,
  type Exercise,
  MAX_ANSWER_LENGTH,
  type ExerciseMode,
  type ExerciseOptions,
  type ExerciseType,
  type Remark,
  checkAnswer,
  generateExercise,
  previewAnswer,
  randomSeed,
} from '../../index.js';
import { renderSteps, stepItem } from '../shared/steps.js';
import { tooLong } from '../shared/attributes.js';
import { EXERCISE_ATTRIBUTES, type ExerciseAttribute } from './attributes.js';
import type { Reflected } from '../shared/declared-attributes.js';
import { QuatlabElement, messageOf } from '../shared/quatlab-element.js';
import { studentMessage } from '../shared/student-messages.js';
import { Numbers, tex } from '../shared/tex.js';
import { embeddingOrigin, framed, postToParent, readTargetOrigin } from './parent.js';
import { MAX_ATTEMPTS, ProgressStore } from './progress.js';
import { EXERCISE_WORDS, solutionSteps } from './solution.js';
import { explanations } from './explanations.js';
import { exerciseCss } from './styles.js';
import { answerStatement, type XapiStatement } from '../../scorm/xapi.js';
import { TEMPLATE } from './template.js';

/** Detail of the `quatlab-answer` event (also posted to the parent window inside an iframe). */
export interface ExerciseAnswerDetail {
  type: ExerciseType;
  seed: number;
  level: number;
  mode: ExerciseMode;
  correct: boolean;
  score: number;
  /** Checked attempts at this problem so far (unreadable answers do not count). */
  attempts: number;
  /** Every mistake that fits, per part in order, the most specific first (see `CheckResult.diagnoses`). */
  diagnoses: Diagnosis[];
  /** `diagnoses[0]`. */
  diagnosis?: Diagnosis;
  /** The remarks: `negated`, `equal-arcs`, `follow-through`, `outside-range`, `normalized`, `read-back`, `gimbal-lock`, `other-angles` (see `CheckResult.remarks`). */
  remarks: Remark[];
  /** The answer as an xAPI 1.0.3 statement (verb `answered`, an anonymous actor for the host to replace); see scorm/xapi.ts. */
  statement: XapiStatement;
}

/** What {@link QuatlabExercise.submit} returns. */
export type SubmitResult = Pick<CheckResult, 'correct' | 'score' | 'diagnosis' | 'parseError'> & Partial<Pick<CheckResult, 'diagnoses' | 'remarks'>>;

// The embed iframe's height: the problem (380–460 px tall at 400 px wide, measured) with room
// for feedback and hints; the worked solution scrolls inside.
const EMBED_HEIGHT = 640;

/**
 * `<quatlab-exercise>`: a randomized, auto-checked exercise that names the mistake.
 *
 * @event quatlab-answer - after each checked answer; detail `{ type, seed, level, mode, correct, score, attempts, diagnoses, diagnosis?, remarks, statement }` (statement: the answer as an xAPI 1.0.3 statement).
 *   Inside an iframe the same detail is posted to the parent (to `target-origin`): `{ source: 'quatlab', type: 'quatlab-answer', detail }`.
 *
 * @csspart exercise - the whole widget.
 * @csspart title - the exercise's title (its type in words).
 * @csspart meta - level, seed and the attempts so far.
 * @csspart question - the task in words.
 * @csspart given - the given values, as formulas.
 * @csspart form - the answer fields and the buttons.
 * @csspart input - one answer field (one per part of the exercise).
 * @csspart preview - how an answer field reads, or where reading failed.
 * @csspart check - the "Check" button.
 * @csspart hint-button - "Hint" / "Another hint".
 * @csspart solution-button - "Show solution" / "Hide solution".
 * @csspart new-button - "New problem".
 * @csspart feedback - the verdict, one line per wrong part (each mistake named in words, its code in `data-code`;
 *   a part no known mistake explains says what it is not), and the remarks.
 * @csspart hints - the list of the hints shown.
 * @csspart solution - the section with the worked solution.
 * @csspart steps - the ordered list of its steps.
 * @csspart step - one step (each also carries `data-step` with the core's step id; a wrong one the class `wrong`).
 * @csspart share - the "Copy link" / "Copy embed code" buttons at the foot: the link opens embed.html with this
 *   problem (type, seed, level, mode, and storage-key and target-origin if set), never the answer typed in.
 */
export class QuatlabExercise extends QuatlabElement<{ 'quatlab-answer': ExerciseAnswerDetail }, typeof EXERCISE_ATTRIBUTES> {
  static override readonly attributes = EXERCISE_ATTRIBUTES;

  protected override get usesExercises(): boolean {
    return true;
  }

  // Field initializers run after super(), which has put the template in the shadow root.
  readonly #form = this.$<HTMLFormElement>('form');
  readonly #parts = this.$('.parts');
  readonly #feedback = this.$('.feedback');
  readonly #hints = this.$<HTMLOListElement>('.hints');
  readonly #solution = this.$('.solution');
  readonly #steps = this.$<HTMLOListElement>('.steps');
  #exercise: Exercise | undefined;
  #drawnSeed: number | undefined;
  #attempts = 0;
  #hintCount = 0;
  #last: CheckResult | undefined;
  /** When the problem shown was drawn (performance.now()), for the statement's duration. */
  #shownAt = 0;
  // The attributes the problem shown was made from: a reconnection with the same ones keeps it.
  #loadedFrom: string | undefined;
  /** Where answers are posted; undefined while `target-origin` is not valid or no origin is known (then they are not posted). */
  #targetOrigin: string | undefined;

  constructor() {
    super(TEMPLATE, exerciseCss());
    this.#form.addEventListener('submit', (e) => {
      e.preventDefault();
      this.#check();
    });
    this.#form.addEventListener('input', (e) => this.#preview(e.target as HTMLInputElement));
    this.$('.hint').addEventListener('click', () => this.#nextHint());
    this.$('.show').addEventListener('click', () => this.#toggleSolution());
    this.$('.new').addEventListener('click', () => this.#newProblem());
    // Outside the form: Enter in the fallback text field must not check the answer.
    this.$('.exercise').append(this.shareControls(() => ({ attributes: this.#shareAttributes(), height: EMBED_HEIGHT, pinnedSeed: this.getAttribute('seed') })));
  }

  /**
   * The problem shown, as attributes (for the embed link): the seed drawn or made by New
   * problem included, so that the link shows the same problem; the answer is left out.
   */
  #shareAttributes(): Partial<Record<ExerciseAttribute, string | null>> {
    const ex = this.#exercise;
    if (!ex) return {};
    return { type: ex.type, seed: String(ex.seed), level: String(ex.level), mode: ex.mode === 'final' ? null : ex.mode };
  }

  protected setUp(): void {
    if (this.#loadedFrom !== this.#attributeText()) this.#load(); // else the problem shown stays
  }

  protected attributeChanged(name: ExerciseAttribute, old: string | null, value: string | null): void {
    if (old === value) return;
    if (name === 'seed') this.#drawnSeed = undefined;
    this.#load();
  }

  #attributeText(): string {
    return JSON.stringify(Object.keys(EXERCISE_ATTRIBUTES).map((name) => this.getAttribute(name)));
  }

  /** The problem as data (see `generateExercise`); undefined until the core is loaded. */
  get exercise(): Exercise | undefined {
    return this.#exercise;
  }

  /** The seed of the problem shown (drawn when the page gave none); setting it sets the `seed` attribute. */
  get seed(): number | undefined {
    return this.#exercise?.seed;
  }
  set seed(v: number) {
    this.setAttribute('seed', String(v));
  }
  /** The level of the problem shown; setting it sets the `level` attribute. */
  get level(): number {
    return this.#exercise?.level ?? 1;
  }
  set level(v: number) {
    this.setAttribute('level', String(v));
  }

  /**
   * Checks an answer as if typed into the inputs and submitted: a text, or one text per
   * part. Returns `{ correct, score, diagnoses, diagnosis?, remarks, parseError? }` (with
   * `parseError`, no diagnoses or remarks, and no attempt counted, when an answer cannot be read).
   */
  submit(answer: string | readonly string[]): SubmitResult {
    const texts = typeof answer === 'string' ? [answer] : [...answer];
    this.#inputs().forEach((input, k) => {
      input.value = texts[k] ?? '';
      this.#preview(input);
    });
    const r = this.#check();
    if (!r) return { correct: false, score: 0, parseError: { part: 0, message: this.errorText || 'no exercise', position: undefined } };
    const { correct, score, diagnosis, diagnoses, remarks, parseError } = r;
    return { correct, score, ...(parseError ? { parseError } : { diagnoses, remarks }), ...(diagnosis ? { diagnosis } : {}) };
  }

  #inputs(): HTMLInputElement[] {
    return [...this.#parts.querySelectorAll('input')];
  }

  /** Makes the problem from the attributes read (what the core refuses of them is reported), and shows it. */
  #load(): void {
    this.#loadedFrom = this.#attributeText();
    const errors: string[] = [];
    const written = (name: ExerciseAttribute) => this.getAttribute(name);
    try {
      // Without target-origin: the embedding page's origin, never any parent ('*').
      const given = readTargetOrigin(this.attr('target-origin'));
      this.#targetOrigin = given ?? (framed() ? embeddingOrigin() : undefined);
      if (given === undefined && framed() && this.#targetOrigin === undefined) {
        errors.push('Answers are not posted to the embedding page: its origin cannot be known here (no ancestor origin, no referrer). Give it with target-origin (or target-origin="*" for any page).');
      }
    } catch (error) {
      this.#targetOrigin = undefined;
      errors.push((error as Error).message);
    }
    const storageProblem = this.#storage()?.problem();
    if (storageProblem) errors.push(`storage-key="${written('storage-key')}": ${storageProblem}`);
    const type = this.attr('type');
    // The core checks level and mode (the modes a type has): a value it refuses is reported,
    // and the default used. The progress item, and so the seed, depend on them.
    const refused = (name: ExerciseAttribute, options: ExerciseOptions) => {
      try {
        generateExercise(type, { ...options, seed: 0 });
        return false;
      } catch (error) {
        errors.push(`${name}="${written(name)}": ${messageOf(error)}`);
        return true;
      }
    };
    let level = this.attr('level');
    if (level !== 1 && refused('level', { level })) level = 1;
    let mode = this.attr('mode') as ExerciseMode;
    if (mode !== 'final' && refused('mode', { level, mode })) mode = 'final';
    let seed = this.attr('seed');
    const stored = this.#progress(type, level, mode);
    if (seed === undefined) {
      // No (valid) seed: keep the one drawn before, or the stored one, else draw one.
      seed = this.#drawnSeed ?? stored?.seed ?? randomSeed();
      this.#drawnSeed = seed;
    }
    this.clearErrors('load:');
    errors.forEach((message, k) => this.setError(`load:${k}`, message));
    try {
      this.#exercise = generateExercise(type, { seed, level, mode });
      this.setError('compute', undefined);
    } catch (error) {
      this.setError('compute', messageOf(error));
      this.#exercise = undefined;
      return;
    }
    const same = stored && stored.seed === seed;
    this.#attempts = same ? stored.attempts : 0;
    this.#render(same && stored.correct);
  }

  #render(solvedBefore = false): void {
    this.#shownAt = performance.now();
    const ex = this.#exercise;
    if (!ex) return;
    const $ = (s: string) => this.$(s);
    $('h3').textContent = EXERCISE_WORDS[ex.type].title;
    $('.meta').textContent = `level ${ex.level} · seed ${ex.seed}${this.#attempts ? ` · ${this.#attempts} attempt${this.#attempts === 1 ? '' : 's'}` : ''}`;
    $('.question').textContent = ex.prompt.text;
    $('.given').innerHTML = tex(ex.prompt.tex, true);
    const id = `a${Math.random().toString(36).slice(2, 8)}`;
    this.#parts.replaceChildren(
      ...ex.parts.map((p, k) => {
        const div = document.createElement('div');
        div.className = 'part';
        div.dataset.part = p.id;
        const label = document.createElement('label');
        label.htmlFor = `${id}-${k}`;
        label.textContent = p.name.charAt(0).toUpperCase() + p.name.slice(1);
        const input = document.createElement('input');
        input.type = 'text';
        input.id = `${id}-${k}`;
        input.name = p.id;
        input.autocomplete = 'off';
        input.maxLength = MAX_ANSWER_LENGTH; // what the core reads: a pasted essay is cut, not re-read per keystroke
        input.spellcheck = false;
        input.setAttribute('autocapitalize', 'off');
        input.setAttribute('part', 'input');
        input.setAttribute('aria-describedby', `${id}-${k}-format ${id}-${k}-preview`);
        const format = document.createElement('p');
        format.className = 'format';
        format.id = `${id}-${k}-format`;
        format.textContent = `Write ${p.format}.`;
        const preview = document.createElement('p');
        preview.className = 'preview';
        preview.id = `${id}-${k}-preview`;
        preview.setAttribute('part', 'preview'); // read with the input (aria-describedby), not announced per keystroke
        div.append(label, input, format, preview);
        return div;
      }),
    );
    this.#hintCount = 0;
    this.#hints.replaceChildren();
    this.$<HTMLButtonElement>('.hint').disabled = false;
    this.#last = undefined;
    this.#feedback.className = 'feedback';
    this.#feedback.textContent = solvedBefore ? 'You solved this one before.' : '';
    this.#showSolution(false);
  }

  /** Shows how an input reads, or where reading failed. */
  #preview(input: HTMLInputElement): void {
    const ex = this.#exercise;
    const k = this.#inputs().indexOf(input);
    if (!ex || k < 0) return;
    const out = input.parentElement?.querySelector('.preview') as HTMLElement;
    input.parentElement?.classList.remove('right', 'wrong');
    if (input.value.trim() === '') {
      out.textContent = '';
      out.classList.remove('error');
      input.removeAttribute('aria-invalid');
      return;
    }
    const p = previewAnswer(ex, input.value, k);
    out.classList.toggle('error', !p.ok);
    input.setAttribute('aria-invalid', String(!p.ok));
    out.textContent = p.ok ? `Read as ${p.text}` : studentMessage(p, input.value);
  }

  #check(): CheckResult | undefined {
    const ex = this.#exercise;
    if (!ex) return undefined;
    const inputs = this.#inputs();
    const r = checkAnswer(ex, inputs.map((i) => i.value));
    this.#last = r;
    if (r.parseError) {
      const input = inputs[r.parseError.part];
      this.#preview(input);
      input.focus();
      if (r.parseError.position !== undefined) {
        const at = [...input.value].slice(0, r.parseError.position).join('').length;
        input.setSelectionRange(at, Math.min(input.value.length, at + 1));
      }
      this.#feedback.className = 'feedback wrong';
      // In words, not the API's precise message (no column numbers): the place is selected above.
      this.#feedback.textContent = `Could not read ${ex.parts[r.parseError.part].name}: ${studentMessage(r.parseError, input.value)} (Not counted as an attempt.)`;
      return r;
    }
    this.#attempts = Math.min(this.#attempts + 1, MAX_ATTEMPTS); // as many as the stored entry can say
    r.parts.forEach((p, k) => {
      inputs[k]?.parentElement?.classList.toggle('right', p.correct);
      inputs[k]?.parentElement?.classList.toggle('wrong', !p.correct);
    });
    this.#feedback.className = `feedback ${r.correct ? 'right' : 'wrong'}`;
    this.#feedback.replaceChildren();
    if (r.correct) {
      this.#feedback.textContent = `Right${this.#attempts > 1 ? `, after ${this.#attempts} attempts` : ''}.${this.hides('solution') ? '' : ' The worked solution is below.'}`;
    } else {
      const wrongParts = r.parts.filter((p) => !p.correct).map((p) => ex.parts.find((x) => x.id === p.part)?.name ?? p.part);
      const lead = document.createElement('strong');
      lead.textContent = ex.parts.length > 1 ? `Not yet: ${wrongParts.join(', ')}. ` : 'Not right. ';
      this.#feedback.append(lead);
    }
    this.#feedback.append(...explanations(ex, r));
    // A wrong part that no known mistake explains: where to look next.
    if (r.parts.some((p) => !p.correct && !p.diagnoses.length)) this.#feedback.append(document.createTextNode(this.#whereToLook()));
    const meta = this.$('.meta');
    meta.textContent = `level ${ex.level} · seed ${ex.seed} · ${this.#attempts} attempt${this.#attempts === 1 ? '' : 's'}`;
    if (r.correct || !this.#solution.hidden) this.#showSolution(true);
    this.#save(r);
    const detail: ExerciseAnswerDetail = {
      type: ex.type,
      seed: ex.seed,
      level: ex.level,
      mode: ex.mode,
      correct: r.correct,
      score: r.score,
      attempts: this.#attempts,
      diagnoses: r.diagnoses,
      ...(r.diagnosis ? { diagnosis: r.diagnosis } : {}),
      remarks: r.remarks,
      statement: answerStatement({ ...r, type: ex.type, seed: ex.seed, level: ex.level, response: inputs.map((i) => i.value), durationMs: performance.now() - this.#shownAt }, location.href),
    };
    this.emit('quatlab-answer', detail);
    if (this.#targetOrigin) postToParent(detail, this.#targetOrigin);
    return r;
  }

  #nextHint(): void {
    const ex = this.#exercise;
    if (!ex) return;
    const all = EXERCISE_WORDS[ex.type].hints(ex);
    if (this.#hintCount >= all.length) return;
    const li = document.createElement('li');
    li.textContent = all[this.#hintCount++];
    this.#hints.append(li);
    const button = this.$<HTMLButtonElement>('.hint');
    button.textContent = this.#hintCount >= all.length ? 'No more hints' : 'Another hint';
    button.disabled = this.#hintCount >= all.length;
    if (button.disabled && !this.hides('solution')) this.$<HTMLButtonElement>('.show').focus();
  }

  /** Where a wrong answer with no mistake named can look: only what `hide` leaves shown. */
  #whereToLook(): string {
    const hints = !this.hides('hints');
    const solution = !this.hides('solution');
    if (hints && solution) return 'Compare with the hints, or show the solution.';
    if (hints) return 'Compare with the hints.';
    if (solution) return 'Show the solution to compare.';
    return 'Go through the working again.';
  }

  /** `hide="solution"` closes a solution shown (it is never shown while hidden). */
  protected override hideChanged(): void {
    if (this.hides('solution') && !this.#solution.hidden) this.#showSolution(false);
  }

  #toggleSolution(): void {
    this.#showSolution(this.#solution.hidden !== false);
  }

  /** Renders the worked solution, marking the step a diagnosed mistake points at. */
  #showSolution(show: boolean): void {
    show &&= !this.hides('solution');
    const button = this.$<HTMLButtonElement>('.show');
    button.setAttribute('aria-expanded', String(show));
    button.textContent = show ? 'Hide solution' : 'Show solution';
    this.#solution.hidden = !show;
    const hintButton = this.$<HTMLButtonElement>('.hint');
    if (!show) {
      this.#steps.replaceChildren();
      hintButton.textContent = 'Hint';
      return;
    }
    const ex = this.#exercise;
    if (!ex) return;
    let items: HTMLLIElement[];
    const derivation = EXERCISE_WORDS[ex.type].derivation;
    if (derivation) {
      const d = derivation(ex);
      const unit = d.steps.some((s) => s.id === 'q' && s.unit);
      items = renderSteps(d, new Numbers(4, 'hamilton'), (id) => id !== 'matrix-check' && (id !== 'qpq-conjugate' || !unit), 'heading');
    } else {
      items = solutionSteps(ex).map((s) => stepItem(s.id, s.title, 'heading', [['tex', s.tex, true]], s.note));
    }
    // Each step a diagnosis points at, with the codes of every mistake made there.
    const wrong = new Map<string, string[]>();
    for (const d of this.#last?.correct ? [] : (this.#last?.diagnoses ?? [])) wrong.set(d.step, [...(wrong.get(d.step) ?? []), d.code]);
    for (const li of items) {
      const codes = wrong.get(li.dataset.step ?? '');
      if (codes) {
        li.classList.add('wrong');
        const note = document.createElement('p');
        note.className = 'wrong-note';
        note.textContent = `Your answer ${codes.length > 1 ? 'may have gone' : 'went'} wrong here.`;
        li.dataset.codes = codes.join(' ');
        li.append(note);
      }
    }
    this.#steps.replaceChildren(...items);
  }

  #newProblem(): void {
    this.#drawnSeed = randomSeed();
    const ex = this.#exercise;
    if (!ex) return;
    try {
      this.#exercise = generateExercise(ex.type, { seed: this.#drawnSeed, level: ex.level, mode: ex.mode });
    } catch (error) {
      this.setError('compute', messageOf(error));
      return;
    }
    this.#attempts = 0;
    this.#saveSeed();
    this.#render();
    this.#inputs()[0]?.focus();
  }

  /** Where progress is kept: the storage-key's item (none without a key, or with one too long). */
  #storage(): ProgressStore | undefined {
    const key = this.getAttribute('storage-key');
    return key && !tooLong('storage-key', key) ? new ProgressStore(key) : undefined;
  }

  #progress(type: string, level: number, mode: string) {
    return this.#storage()?.get(`${type}:${level}:${mode}`);
  }

  #save(r: CheckResult): void {
    const ex = this.#exercise;
    if (!ex) return;
    this.#storage()?.update(`${ex.type}:${ex.level}:${ex.mode}`, (stored) => {
      const before = stored?.seed === ex.seed ? stored : undefined;
      return { seed: ex.seed, attempts: this.#attempts, correct: r.correct || Boolean(before?.correct), score: Math.max(r.score, before?.score ?? 0) };
    });
  }

  #saveSeed(): void {
    const ex = this.#exercise;
    if (!ex) return;
    this.#storage()?.update(`${ex.type}:${ex.level}:${ex.mode}`, () => ({ seed: ex.seed, attempts: 0, correct: false, score: 0 }));
  }
}

// The reflected `type` (its value), defined by the base from the declarations; this merges its type into the class.
export interface QuatlabExercise extends Reflected<typeof EXERCISE_ATTRIBUTES> {}
