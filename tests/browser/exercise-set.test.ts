// <quatlab-exercise-set> in a real Chromium: generated and child sets, progress and score,
// Previous/Next from the keyboard, the summary in words (no codes in the text), retry with
// new seeds, resume from storage-key, the events' details, mastery, bad attributes, share.
import { userEvent } from 'vitest/browser';
import { describe, expect, it, vi } from 'vitest';
import { type Exercise, Quaternion } from '../../web/src/index.js';
import '../../web/src/elements.js';
import type { ExerciseSetDetail, QuatlabExercise, QuatlabExerciseSet } from '../../web/src/elements.js';
import { SET_ATTRIBUTES } from '../../web/src/elements/exercise-set/attributes.js';
import { HIDE_DOC_TAIL } from '../../web/src/elements/shared/declared-attributes.js';
import { derivedSeed, retrySeed } from '../../web/src/elements/exercise-set/plan.js';
import { unmatchedWords } from '../../web/src/elements/exercise/solution.js';
import { mountEmbed } from '../../web/src/elements/shared/share.js';
import { alertText, elementTests, frames } from './page.js';

elementTests();

const shadow = (el: Element) => el.shadowRoot!;
const text = (el: Element, selector: string) => shadow(el).querySelector(selector)!.textContent ?? '';
const inner = (set: Element) => [...shadow(set).querySelectorAll<QuatlabExercise>('quatlab-exercise')];
const rendered = (e: Element) => e.getClientRects().length > 0;

/** Mounts a set (with child markup, if any) and waits until it and each of its exercises is set up. */
async function widget(attributes: Record<string, string>, children = ''): Promise<QuatlabExerciseSet> {
  const el = document.createElement('quatlab-exercise-set');
  for (const [k, v] of Object.entries(attributes)) el.setAttribute(k, v);
  el.innerHTML = children;
  document.body.append(el);
  await expect.poll(() => el.result !== undefined && inner(el).length > 0 && inner(el).every((e) => e.exercise)).toBe(true);
  await frames();
  return el;
}

/** The right answer of each part, as a student would type it. */
function rightAnswers(ex: Exercise): string[] {
  return ex.parts.map((p) => {
    const s = p.solution;
    switch (p.answer) {
      case 'quaternion':
        return `${s[0]} + ${s[1]}i + ${s[2]}j + ${s[3]}k`;
      case 'angle':
        return `${s[1]}°`;
      case 'number':
        return String(s[0]);
      case 'matrix':
        return [s.slice(0, 3), s.slice(3, 6), s.slice(6, 9)].map((r) => r.join(' ')).join('; ');
      default:
        return `(${s.join(', ')})`;
    }
  });
}

/** A multiply exercise answered with q₂q₁: the reversed-order mistake. */
function reversedProduct(ex: Exercise): string {
  const q = (name: string) => {
    const [w, x, y, z] = ex.given.find((g) => g.name === name)!.values;
    return Quaternion.fromWXYZ(w, x, y, z);
  };
  const p = q('q2').mul(q('q1'));
  return `${p.w} + ${p.x}i + ${p.y}j + ${p.z}k`;
}

/** The events of `el`, by type. */
function events(el: Element) {
  const seen: { type: string; detail: ExerciseSetDetail }[] = [];
  for (const type of ['quatlab-set-progress', 'quatlab-set-complete']) el.addEventListener(type, (e) => seen.push({ type, detail: (e as CustomEvent<ExerciseSetDetail>).detail }));
  return seen;
}

/** The deepest focused element (through open shadow roots). */
function focused(): Element | null {
  let a = document.activeElement;
  while (a?.shadowRoot?.activeElement) a = a.shadowRoot.activeElement;
  return a;
}

describe('<quatlab-exercise-set>', () => {
  it('generated: the types in turn up to count, each seed derived from the set seed, one exercise shown at a time', async () => {
    const el = await widget({ types: 'multiply inverse rotate-vector', count: '4', seed: '5' });
    expect(inner(el).map((e) => e.exercise!.type)).toEqual(['multiply', 'inverse', 'rotate-vector', 'multiply']);
    expect(inner(el).map((e) => e.exercise!.seed)).toEqual([0, 1, 2, 3].map((k) => derivedSeed(5, k)));
    expect(new Set(inner(el).map((e) => e.exercise!.seed)).size, 'four different problems').toBe(4);
    expect(el.result!.exercises.map((e) => e.seed)).toEqual(inner(el).map((e) => e.exercise!.seed));
    expect(inner(el).map(rendered), 'the first one shown').toEqual([true, false, false, false]);
    expect(text(el, '.position')).toBe('Exercise 1 of 4');
    expect(text(el, '.score')).toBe('Score 0 of 4');
    expect(alertText(el)).toBe('');
    // The set draws the seeds and shares itself: no New problem, no share in its exercises.
    expect(inner(el)[0].getAttribute('hide')).toBe('new share');
    const again = await widget({ types: 'multiply inverse rotate-vector', count: '4', seed: '5' });
    expect(again.result!.exercises, 'the same seed, the same set').toEqual(el.result!.exercises);
    const other = await widget({ types: 'multiply', count: '2', seed: '6' });
    expect(other.result!.exercises.map((e) => e.seed)).not.toEqual(el.result!.exercises.slice(0, 2).map((e) => e.seed));
    const defaults = await widget({ seed: '1' });
    expect(defaults.result!.maxScore, 'default: one of each type').toBe(SET_ATTRIBUTES.types.default.length);
  });

  it('children: their type, seed, level, mode and hide; a child without a seed gets one from the set; the children are not shown', async () => {
    const el = await widget({ seed: '9' }, `
      <quatlab-exercise type="inverse" seed="12" level="2" hide="solution hints">needs JavaScript</quatlab-exercise>
      <quatlab-exercise type="rotate-vector" mode="steps"></quatlab-exercise>`);
    const [a, b] = inner(el);
    expect([a.exercise!.type, a.exercise!.seed, a.exercise!.level]).toEqual(['inverse', 12, 2]);
    expect(a.getAttribute('hide')).toBe('new share solution hints');
    expect([b.exercise!.type, b.exercise!.mode, b.exercise!.seed]).toEqual(['rotate-vector', 'steps', derivedSeed(9, 1)]);
    expect([...el.children].map(rendered), 'the children themselves are not shown').toEqual([false, false]);
    expect(text(el, '.position')).toBe('Exercise 1 of 2');
    // A child added later is read.
    el.insertAdjacentHTML('beforeend', '<quatlab-exercise type="multiply" seed="4"></quatlab-exercise>');
    await expect.poll(() => el.result?.maxScore).toBe(3);
    expect(el.result!.exercises[2]).toMatchObject({ type: 'multiply', seed: 4 });
  });

  it('progress and score: the bar, "n answered", the running score and the progress event after each checked answer', async () => {
    const el = await widget({ types: 'multiply inverse', seed: '2' });
    const seen = events(el);
    const [first, second] = inner(el);
    expect(first.submit(rightAnswers(first.exercise!)).correct).toBe(true);
    expect(text(el, '.score')).toBe('Score 1 of 2');
    expect(text(el, '.answered')).toBe('1 of 2 answered');
    const bar = shadow(el).querySelector('[role="progressbar"]')!;
    expect([bar.getAttribute('aria-valuenow'), bar.getAttribute('aria-valuemax'), bar.getAttribute('aria-valuetext')]).toEqual(['1', '2', '1 of 2 answered']);
    expect(seen.map((s) => s.type)).toEqual(['quatlab-set-progress']);
    expect(seen[0].detail).toMatchObject({ score: 1, maxScore: 2, scaled: 0.5, passed: false });
    // A part right out of three: partial credit; the set is complete once every exercise is answered.
    const answers = rightAnswers(second.exercise!);
    const partial = second.submit([answers[0], '0', '0']);
    expect(partial.correct).toBe(false);
    expect(partial.score).toBeGreaterThan(0);
    expect(seen.map((s) => s.type)).toEqual(['quatlab-set-progress', 'quatlab-set-progress', 'quatlab-set-complete']);
    expect(seen[2].detail.score).toBeCloseTo(1 + partial.score, 9);
    // The best answer counts: a wrong one after a right one takes nothing back.
    first.submit('1 + i');
    expect(el.result!.exercises[0]).toMatchObject({ correct: true, score: 1, attempts: 2, diagnoses: [] });
  });

  it('Previous and Next from the keyboard; Tab reaches only the exercise shown', async () => {
    const el = await widget({ types: 'multiply inverse', seed: '2' });
    const [first, second] = inner(el);
    const input = shadow(first).querySelector('input')!;
    input.focus();
    await userEvent.keyboard(rightAnswers(first.exercise!)[0]);
    await userEvent.keyboard('{Enter}');
    expect(el.result!.exercises[0].correct, 'Enter checks the answer').toBe(true);
    // Tab from the answer to Next, past the exercise's own buttons; none of the hidden exercise's controls.
    const reached: Element[] = [];
    for (let i = 0; i < 20 && focused()?.textContent !== 'Next'; i++) {
      await userEvent.tab();
      reached.push(focused()!);
    }
    expect(focused()?.textContent).toBe('Next');
    expect(reached.filter((c) => second.shadowRoot!.contains(c)), 'no control of the exercise not shown').toEqual([]);
    await userEvent.keyboard('{Enter}');
    expect(el.position).toBe(1);
    expect(text(el, '.position')).toBe('Exercise 2 of 2');
    expect(text(el, '.announce')).toBe('Exercise 2 of 2: Conjugate, norm and inverse.');
    expect(inner(el).map(rendered)).toEqual([false, true]);
    expect(focused(), 'focus on the new exercise\'s first answer').toBe(shadow(second).querySelector('input'));
    shadow(el).querySelector<HTMLButtonElement>('.previous')!.focus();
    await userEvent.keyboard(' ');
    expect(el.position).toBe(0);
    expect(shadow(el).querySelector<HTMLButtonElement>('.previous')!.disabled, 'no Previous on the first').toBe(true);
    el.next();
    expect(shadow(el).querySelector<HTMLButtonElement>('.next')!.disabled, 'no Next on the last').toBe(true);
    shadow(el).querySelector<HTMLButtonElement>('.finish')!.focus();
    await userEvent.keyboard('{Enter}');
    expect(el.position, 'See results').toBe(2);
    expect(focused(), 'focus on the results heading').toBe(shadow(el).querySelector('.summary h4'));
  });

  it('the summary: each result, and what went wrong in the exercise\'s own words; the codes only in data-codes and the events', async () => {
    const el = await widget({ types: 'multiply inverse', seed: '3' });
    const seen = events(el);
    const [first] = inner(el);
    const r = first.submit(reversedProduct(first.exercise!));
    expect(r.diagnoses!.map((d) => d.code)).toContain('reversed-order');
    el.finish();
    const summary = shadow(el).querySelector<HTMLElement>('.summary')!;
    expect(rendered(summary)).toBe(true);
    expect(inner(el).some(rendered), 'the exercises give way to the results').toBe(false);
    const items = [...summary.querySelectorAll('.results > li')];
    expect(items.map((li) => li.querySelector('.result-line')!.textContent)).toEqual(['Multiply two quaternions: not right (1 attempt).', 'Conjugate, norm and inverse: not answered.']);
    expect(items[0].querySelector('.what-went-wrong')!.textContent).toContain(r.diagnoses![0].message);
    expect(items[0].getAttribute('data-codes')).toContain('reversed-order');
    expect(summary.textContent).not.toContain('reversed-order');
    expect(text(el, '.verdict')).toBe('Score 0 of 2 (0%): not passed yet (80% passes). 1 exercise is not answered.');
    expect(seen.at(-1)!.type).toBe('quatlab-set-complete');
    // The complete event carries the set as an xAPI statement (validated in tests/node/xapi.test.ts).
    expect(seen.at(-1)!.detail).toMatchObject({ statement: { verb: { id: 'http://adlnet.gov/expapi/verbs/failed' }, result: { success: false, score: { scaled: 0, raw: 0, max: 2 } } } });
    expect(seen.at(-1)!.detail.exercises[0].diagnoses.map((d) => d.code)).toContain('reversed-order');
    // A wrong part that no mistake explains: what it is not, in the exercise's own words (and on resume too).
    const second = inner(el)[1];
    const answers = rightAnswers(second.exercise!);
    const unexplained = second.submit([answers[0], answers[1], '5 + 5i + 5j + 5k']);
    expect(unexplained.diagnoses).toEqual([]);
    el.finish();
    const words = shadow(el).querySelectorAll('.results > li')[1].querySelector('.what-went-wrong')!.textContent;
    expect(words).toBe(unmatchedWords(second.exercise!, 'inverse'));
  });

  it('retry: a new seed for each wrong exercise (the right ones keep theirs), their results cleared, the first of them shown', async () => {
    const el = await widget({ types: 'multiply multiply inverse', seed: '4' });
    const seen = events(el);
    const [a, b] = inner(el);
    const [seedA, seedB] = [a.exercise!.seed, b.exercise!.seed];
    a.submit(rightAnswers(a.exercise!));
    b.submit(reversedProduct(b.exercise!));
    el.finish();
    const retry = shadow(el).querySelector<HTMLButtonElement>('.retry')!;
    expect(retry.textContent).toBe('Retry the wrong one with new problems');
    retry.click();
    expect(el.position).toBe(1);
    expect(b.exercise!.seed).toBe(retrySeed(seedB));
    expect(b.exercise!.seed).not.toBe(seedB);
    expect(a.exercise!.seed).toBe(seedA);
    expect(el.result!.exercises[1]).toMatchObject({ seed: retrySeed(seedB), correct: false, score: 0, attempts: 0, diagnoses: [] });
    expect(el.result!.exercises[0]).toMatchObject({ correct: true, score: 1 });
    expect(text(el, '.announce')).toContain('1 new problem for the exercises answered wrong.');
    expect(seen.at(-1)).toMatchObject({ type: 'quatlab-set-progress', detail: { score: 1 } });
    el.finish();
    expect(shadow(el).querySelector<HTMLButtonElement>('.retry')!.hidden, 'nothing wrong to retry').toBe(true);
  });

  it('resume from storage-key: the seeds (a drawn one too), the results with their words, the exercise shown; kept in its own namespaced item', async () => {
    const attributes = { types: 'multiply multiply', 'storage-key': 'quiz' };
    const el = await widget(attributes);
    const [a, b] = inner(el);
    a.submit(rightAnswers(a.exercise!));
    const wrong = b.submit(reversedProduct(b.exercise!));
    el.next();
    const before = el.result!;
    const item = JSON.parse(localStorage.getItem('quatlab:quiz')!);
    expect(item.quatlab).toBe('exercise-set');
    el.remove();
    const back = await widget(attributes);
    expect(back.result, 'the same seeds and results').toEqual(before);
    expect(back.position).toBe(1);
    back.finish();
    expect(text(back, '.results')).toContain(wrong.diagnoses![0].message.split(':')[0]);
    // Another set (other types) under the same key starts afresh, and saves over it.
    back.remove();
    const other = await widget({ types: 'inverse', 'storage-key': 'quiz' });
    expect(other.result!.exercises[0]).toMatchObject({ type: 'inverse', correct: false, attempts: 0 });
  });

  it("storage: an item that is not the set's (someone else's, an exercise's progress, too long) is left alone and named in the alert", async () => {
    const foreign = { 'quatlab:a': '{"token":"secret"}', 'quatlab:b': JSON.stringify({ quatlab: 'progress', entries: {} }), 'quatlab:c': 'x'.repeat(9000) };
    for (const [item, value] of Object.entries(foreign)) {
      localStorage.setItem(item, value);
      const el = await widget({ types: 'multiply', seed: '1', 'storage-key': item.slice(8) });
      expect(alertText(el)).toContain(`storage-key="${item.slice(8)}": localStorage item "${item}"`);
      expect(alertText(el)).toContain('progress is not saved');
      const [a] = inner(el);
      a.submit(rightAnswers(a.exercise!));
      expect(localStorage.getItem(item), 'left alone').toBe(value);
    }
    // A tampered entry is not restored.
    localStorage.setItem('quatlab:d', JSON.stringify({ quatlab: 'exercise-set', plan: 'x', seed: 1, current: 0, items: [{ seed: 1, answered: true, correct: true, score: 7, attempts: 1, diagnoses: [] }] }));
    const el = await widget({ types: 'multiply', seed: '1', 'storage-key': 'd' });
    expect(el.result!.exercises[0].correct).toBe(false);
  });

  it("the events' details: exactly { score, maxScore, scaled, passed, exercises: [{ type, seed, level, correct, score, attempts, diagnoses }] }, bubbling out of the page's shadow roots", async () => {
    const el = await widget({ types: 'multiply inverse', seed: '8', level: '2' });
    const outside = vi.fn();
    document.addEventListener('quatlab-set-progress', outside);
    try {
      const [a] = inner(el);
      a.submit(reversedProduct(a.exercise!));
      expect(outside).toHaveBeenCalledTimes(1);
      const detail = (outside.mock.calls[0][0] as CustomEvent<ExerciseSetDetail>).detail;
      expect(Object.keys(detail).sort()).toEqual(['exercises', 'maxScore', 'passed', 'scaled', 'score']);
      expect(Object.keys(detail.exercises[0]).sort()).toEqual(['attempts', 'correct', 'diagnoses', 'level', 'score', 'seed', 'type']);
      expect(detail.exercises[0]).toMatchObject({ type: 'multiply', seed: a.exercise!.seed, level: 2, correct: false, score: 0, attempts: 1 });
      expect(detail.exercises[0].diagnoses[0]).toMatchObject({ code: 'reversed-order', step: expect.any(String), message: expect.any(String) });
      expect(detail.exercises[1]).toEqual({ type: 'inverse', seed: inner(el)[1].exercise!.seed, level: 2, correct: false, score: 0, attempts: 0, diagnoses: [] });
    } finally {
      document.removeEventListener('quatlab-set-progress', outside);
    }
  });

  it('mastery decides passed (default 0.8), and can change without losing the answers', async () => {
    const el = await widget({ types: 'multiply inverse', seed: '2' });
    const [a] = inner(el);
    a.submit(rightAnswers(a.exercise!));
    expect(el.result).toMatchObject({ score: 1, scaled: 0.5, passed: false });
    el.setAttribute('mastery', '0.5');
    expect(el.result).toMatchObject({ score: 1, scaled: 0.5, passed: true });
    el.finish();
    expect(text(el, '.verdict')).toBe('Score 1 of 2 (50%): passed. 1 exercise is not answered.');
    el.setAttribute('mastery', '1');
    expect(text(el, '.verdict')).toBe('Score 1 of 2 (50%): not passed yet (100% passes). 1 exercise is not answered.');
    el.setAttribute('mastery', '80%');
    expect(alertText(el)).toBe('mastery="80%": expected a fraction of the full score from 0 to 1, e.g. 0.8');
    expect(el.result!.passed, 'the default 0.8').toBe(false);
    el.setAttribute('mastery', '0');
    expect(alertText(el)).toBe('');
    expect(el.result!.exercises[0].correct, 'the answers kept').toBe(true);
    // A refused mastery read at set-up goes from the alert once a good one replaces it.
    const refused = await widget({ types: 'multiply', seed: '1', mastery: '2' });
    expect(alertText(refused)).toContain('mastery="2"');
    refused.setAttribute('mastery', '0.5');
    expect(alertText(refused)).toBe('');
  });

  it('bad attributes: each named in the inline alert with what is expected, the default used', async () => {
    const el = await widget({ types: 'multiply rotate', count: '0', seed: '-1', level: '4', mode: 'fast' });
    const alert = shadow(el).querySelector('[role="alert"]')!;
    const said = alertText(el);
    expect(said).toContain('types="multiply rotate": "rotate": expected exercise types from axis-angle-to-quaternion, multiply');
    expect(said).toContain('count="0": expected a whole number from 1 to 20');
    expect(said).toContain('seed="-1": expected a whole number from 0 to 4294967295');
    expect(said).toContain('level="4": expected a whole number from 1 to 3');
    expect(said).toContain('mode="fast": expected final or steps');
    expect(rendered(alert)).toBe(true);
    expect(el.result!.maxScore, 'the defaults: every type once').toBe(SET_ATTRIBUTES.types.default.length);
    el.setAttribute('types', 'x'.repeat(1001));
    expect(alertText(el)).toContain('types="xxxxxxxxxxxxxxxxxxxx…": too long (1001 characters; at most 1000)');
    for (const name of ['types', 'count', 'seed', 'level', 'mode']) el.removeAttribute(name);
    expect(alertText(el)).toBe('');
    // A set of children: the generating attributes are not used, and a bad child is named by its place.
    const kids = await widget({ types: 'multiply', count: '3' }, '<quatlab-exercise type="inverse"></quatlab-exercise><quatlab-exercise type="slurp" level="9"></quatlab-exercise>');
    expect(alertText(kids)).toContain('types, count: not used, since the set is made of its 2 <quatlab-exercise> children');
    expect(alertText(kids)).toContain('exercise 2: type="slurp": expected one of');
    expect(alertText(kids)).toContain('exercise 2: level="9": expected a whole number from 1 to 3');
    expect(kids.result!.exercises.map((e) => e.type)).toEqual(['inverse', 'rotate-vector']);
  });

  it('Copy link: embed.html shows the same set from the link (the seed drawn included)', async () => {
    const meta = Object.assign(document.createElement('meta'), { name: 'quatlab-embed-page', content: `${location.origin}/embed.html` });
    document.head.append(meta);
    try {
      const el = await widget({ types: 'multiply inverse', count: '3', level: '2' });
      let copied = '';
      const spy = vi.spyOn(navigator.clipboard, 'writeText').mockImplementation(async (value) => { copied = value; });
      vi.spyOn(window, 'fetch').mockResolvedValue(new Response(null, { status: 200 }));
      [...shadow(el).querySelectorAll('button')].find((b) => b.textContent === 'Copy link')!.click();
      await expect.poll(() => copied).not.toBe('');
      spy.mockRestore();
      vi.restoreAllMocks();
      const url = new URL(copied);
      expect(url.searchParams.get('widget')).toBe('exercise-set');
      const main = document.createElement('main');
      document.body.append(main);
      const shown = mountEmbed(url.search, main) as QuatlabExerciseSet;
      await expect.poll(() => shown.result).toBeDefined();
      expect(shown.result!.exercises).toEqual(el.result!.exercises);
    } finally {
      meta.remove();
    }
  });

  it('the reference documents each attribute as the attribute table does', async () => {
    const manifest = (await (await fetch('/dist/custom-elements.json')).json()) as { modules: { declarations: { tagName: string; attributes: { name: string; description: string }[] }[] }[] };
    const decl = manifest.modules.flatMap((m) => m.declarations).find((d) => d.tagName === 'quatlab-exercise-set')!;
    for (const [name, { doc }] of Object.entries(SET_ATTRIBUTES)) {
      expect(decl.attributes.find((a) => a.name === name)?.description.replace(/\s+/g, ' '), name).toBe(name === 'hide' ? `${doc} ${HIDE_DOC_TAIL}` : doc);
    }
  });
});
