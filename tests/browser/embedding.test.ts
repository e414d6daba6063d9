// <quatlab-exercise> embedded in someone else's page: progress in localStorage is kept under
// "quatlab:" + storage-key, never overwrites a value quatlab did not write, and is checked
// when read back; answers go to the parent window only at the target origin given, and the
// parent can tell them apart by event.origin and event.source (the README's sample).
import { beforeAll, describe, expect, it, vi } from 'vitest';
import { Quaternion, init } from '../../web/src/index.js';
import { loadElement, loadElements } from '../../web/src/elements.js';
import type { ExerciseAnswerDetail, QuatlabExercise, QuatlabRotation, QuatlabSlerp } from '../../web/src/elements.js';
import { embeddingOrigin, readTargetOrigin } from '../../web/src/elements/exercise/parent.js';
import { mountEmbed } from '../../web/src/elements/shared/share.js';
import { thrown } from '../node/thrown.js';
import readme from '../../README.md?raw';
import { elementTests } from './page.js';

elementTests();
beforeAll(() => init());

/** The exercise an embed link shows (the values come from a URL, as in embed.html). */
async function embedded(query: string): Promise<QuatlabExercise> {
  const main = document.createElement('main');
  document.body.append(main);
  const el = mountEmbed(`?widget=exercise&type=multiply&seed=3&${query}`, main) as QuatlabExercise;
  await expect.poll(() => el.exercise).toBeDefined();
  return el;
}

const alertText = (el: Element) => el.shadowRoot!.querySelector('[role="alert"]')!.textContent ?? '';
const right = (el: QuatlabExercise) => {
  const [w, x, y, z] = el.exercise!.parts[0].solution;
  return `${w} + ${x}i + ${y}j + ${z}k`;
};

/** The detail of the next quatlab-answer event after `act`. */
function answerOf(el: HTMLElement, act: () => void): ExerciseAnswerDetail {
  let detail: ExerciseAnswerDetail | undefined;
  el.addEventListener('quatlab-answer', (e) => (detail = (e as CustomEvent<ExerciseAnswerDetail>).detail), { once: true });
  act();
  expect(detail, 'a quatlab-answer event').toBeDefined();
  return detail!;
}

describe('loadElement (the same call as in the embed in parts, where it loads the part)', () => {
  it('resolves for every quatlab tag (each is defined here), and rejects another tag by name', async () => {
    await expect(loadElement('quatlab-rotation')).resolves.toBeUndefined();
    await expect(loadElements()).resolves.toBeUndefined();
    expect(customElements.get('quatlab-euler')).toBeDefined();
    await expect(loadElement('quatlab-nope')).rejects.toMatchObject({ name: 'QuatError', code: 'INVALID_ARGUMENT', message: 'not a quatlab element tag: "quatlab-nope"' });
    // Anything a script may pass: a rejection naming its kind, never a throw.
    await expect(loadElement(1n as unknown as string)).rejects.toMatchObject({ code: 'INVALID_ARGUMENT', message: 'not a quatlab element tag: a bigint' });
  });

  it('a property set before the element was defined reaches its setter once it is (the embed in parts defines elements late)', async () => {
    // An element of a document with no browsing context is not upgraded until it joins this one.
    const early = document.implementation.createHTMLDocument('');
    const el = early.createElement('quatlab-rotation') as QuatlabRotation;
    el.setAttribute('vector', '1 0 0');
    el.quaternion = Quaternion.fromAxisAngle([0, 0, 1], Math.PI / 2);
    const slider = early.createElement('quatlab-slerp') as QuatlabSlerp;
    (slider as unknown as { u: unknown }).u = 'nope';
    expect(Object.hasOwn(el, 'quaternion'), 'an own property before the upgrade').toBe(true);
    document.body.append(document.adoptNode(el), document.adoptNode(slider));
    expect(Object.hasOwn(el, 'quaternion'), 'handed to the setter').toBe(false);
    await expect.poll(() => el.derivation?.result.map((c) => Math.round(c * 1e9) / 1e9 + 0)).toEqual([0, 1, 0]);
    await expect.poll(() => slider.shadowRoot!.querySelector('[role="alert"]')!.textContent).toContain('u: u must be a number in the closed interval [0, 1], got nope');
    el.remove();
    slider.remove();
  });
});

describe('hide in the link', () => {
  it('embed.html?hide=solution+hints: no solution, even after a right answer, and no hints; Check still checks', async () => {
    const el = await embedded('hide=solution+hints');
    const $ = (s: string) => el.shadowRoot!.querySelector<HTMLElement>(s)!;
    expect($('button.show').getClientRects().length, 'no Show solution').toBe(0);
    expect($('button.hint').getClientRects().length, 'no Hint').toBe(0);
    expect($('button.new').getClientRects().length, 'New problem stays').toBeGreaterThan(0);
    expect(el.submit(right(el)).correct).toBe(true);
    expect($('.feedback').textContent).toBe('Right.');
    expect($('.solution').getClientRects().length, 'no worked solution').toBe(0);
    expect(alertText(el)).toBe('');
  });
});

describe('storage-key', () => {
  it('names an item of its own, "quatlab:" + the key, and leaves the page\'s item of that name alone', async () => {
    localStorage.setItem('session-token', 'secret');
    const el = await embedded('storage-key=session-token');
    el.submit(right(el));
    expect(localStorage.getItem('session-token'), "the page's own item").toBe('secret');
    const stored = JSON.parse(localStorage.getItem('quatlab:session-token')!);
    expect(stored).toEqual({ quatlab: 'progress', entries: { 'multiply:1:final': { seed: 3, attempts: 1, correct: true, score: 1 } } });
  });

  it('never overwrites a "quatlab:" item that quatlab did not write, and says so', async () => {
    for (const foreign of ['{"theme":"dark","attempts":99}', 'not json', '[1,2]', '{"quatlab":"progress"}', '"x"']) {
      localStorage.setItem('quatlab:ps3', foreign);
      const el = await embedded('storage-key=ps3');
      expect(alertText(el), foreign).toContain('storage-key="ps3": localStorage item "quatlab:ps3" holds a value quatlab did not write');
      el.submit(right(el));
      expect(localStorage.getItem('quatlab:ps3'), `${foreign}: left as it was`).toBe(foreign);
      el.parentElement!.remove();
    }
  });

  it('checks what it reads back: a forged entry counts for nothing, and what it reports are numbers', async () => {
    const forged = { seed: 3, attempts: '41', correct: 'yes', score: 7 };
    localStorage.setItem('quatlab:ps3', JSON.stringify({ quatlab: 'progress', entries: { 'multiply:1:final': forged, 'inverse:1:final': { seed: 1.5, attempts: 1, correct: true, score: 1 } } }));
    const el = await embedded('storage-key=ps3');
    expect(alertText(el)).toBe('');
    const detail = answerOf(el, () => el.submit('0'));
    expect(detail.attempts, 'the forged attempts are not counted on').toBe(1);
    const stored = JSON.parse(localStorage.getItem('quatlab:ps3')!);
    expect(stored.entries, 'the forged entries are replaced or dropped').toEqual({ 'multiply:1:final': { seed: 3, attempts: 1, correct: false, score: 0 } });
  });

  it('reads back what it wrote', async () => {
    localStorage.setItem('quatlab:ps3', JSON.stringify({ quatlab: 'progress', entries: { 'multiply:1:final': { seed: 3, attempts: 4, correct: false, score: 0.5 } } }));
    const el = await embedded('storage-key=ps3');
    const detail = answerOf(el, () => el.submit(right(el)));
    expect(detail).toMatchObject({ attempts: 5, correct: true, score: 1 });
    expect(typeof detail.attempts).toBe('number');
  });
});

/** embed.html (the site's copy, from source) in an iframe, with its exercise once ready. */
async function embedFrame(query: string, id?: string): Promise<{ frame: HTMLIFrameElement; exercise: QuatlabExercise }> {
  const frame = document.createElement('iframe');
  if (id) frame.id = id;
  frame.src = `/web/site/embed.html?widget=exercise&${query}`;
  document.body.append(frame);
  const exercise = () => frame.contentDocument?.querySelector('quatlab-exercise') as QuatlabExercise | null | undefined;
  await expect.poll(() => exercise()?.exercise, { timeout: 20_000 }).toBeDefined();
  return { frame, exercise: exercise()! };
}

describe('target-origin', () => {
  it('reads "*" or an http(s) origin, and refuses anything else naming it', () => {
    expect(readTargetOrigin(null), 'absent: the embedding page').toBeUndefined();
    expect(readTargetOrigin(' * ')).toBe('*');
    expect(readTargetOrigin('https://course.example.org')).toBe('https://course.example.org');
    expect(readTargetOrigin('https://course.example.org/')).toBe('https://course.example.org');
    expect(readTargetOrigin('http://localhost:8080')).toBe('http://localhost:8080');
    for (const bad of ['', 'course.example.org', 'https://course.example.org/lms', 'javascript:alert(1)', 'null', 'file:///x', 'https://a.example?x']) {
      const e = thrown(() => readTargetOrigin(bad));
      expect(e.code, bad).toBe('INVALID_ARGUMENT');
      expect(e.message).toContain(`target-origin="${bad}"`);
    }
  });

  it('a bad value is shown inline, and the exercise keeps working', async () => {
    const el = await embedded(`target-origin=${encodeURIComponent('https://course.example.org/lms')}`);
    expect(alertText(el)).toContain('target-origin="https://course.example.org/lms"');
    expect(el.submit(right(el)).correct).toBe(true);
    el.setAttribute('target-origin', 'https://course.example.org');
    expect(alertText(el)).toBe('');
  });

  it('in embed.html in an iframe, answers reach the parent at the target origin only, from that frame', async () => {
    const received: MessageEvent[] = [];
    const listen = (e: MessageEvent) => received.push(e);
    window.addEventListener('message', listen);
    try {
      const { frame, exercise: inner } = await embedFrame(`type=multiply&seed=3&target-origin=${encodeURIComponent('https://course.example.org')}`);
      // Posted to another origin: the browser does not deliver it here.
      inner.submit('0');
      // Then to this page's origin. Messages from one window arrive in order, so once the
      // second is here the first would have been too.
      inner.setAttribute('target-origin', location.origin);
      inner.submit(right(inner));
      await expect.poll(() => received.length).toBeGreaterThan(0);
      expect(received, 'only the message for this origin').toHaveLength(1);
      const [event] = received;
      // What the README tells a parent to check.
      expect(event.origin).toBe(location.origin);
      expect(event.source, 'from the iframe').toBe(frame.contentWindow);
      expect(event.data).toMatchObject({ source: 'quatlab', type: 'quatlab-answer', detail: { type: 'multiply', seed: 3, correct: true } });
    } finally {
      window.removeEventListener('message', listen);
    }
  });
});

describe('target-origin left out (issue 19)', () => {
  /** The target origins the iframe's posts to this window named, while `act` runs. */
  async function postedTo(query: string): Promise<{ targets: unknown[]; received: MessageEvent[] }> {
    const { exercise: inner } = await embedFrame(query);
    const received: MessageEvent[] = [];
    const listen = (e: MessageEvent) => received.push(e);
    window.addEventListener('message', listen);
    const spy = vi.spyOn(window, 'postMessage');
    try {
      inner.submit(right(inner));
      await expect.poll(() => received.length).toBeGreaterThan(0);
      return { targets: spy.mock.calls.map((c) => c[1]), received };
    } finally {
      spy.mockRestore();
      window.removeEventListener('message', listen);
    }
  }

  it("posts to the embedding page's origin, not to any parent", async () => {
    const { targets, received } = await postedTo('type=multiply&seed=3');
    expect(targets).toEqual([location.origin]);
    expect(received[0].data).toMatchObject({ source: 'quatlab', type: 'quatlab-answer', detail: { correct: true } });
  });

  it('posts to "*" only when target-origin="*" is written', async () => {
    const { targets } = await postedTo('type=multiply&seed=3&target-origin=*');
    expect(targets).toEqual(['*']);
  });

  it('the embedding origin: ancestorOrigins where the browser has it, else the referrer; unknown for an opaque one or none', () => {
    const where = (ancestors: string[] | undefined, referrer: string) => ({ location: { ancestorOrigins: ancestors }, document: { referrer } });
    expect(embeddingOrigin(where(['https://lms.example', 'https://top.example'], 'https://other.example/x'))).toBe('https://lms.example');
    expect(embeddingOrigin(where(undefined, 'https://lms.example/course/1?x'))).toBe('https://lms.example');
    expect(embeddingOrigin(where(['null'], 'https://lms.example/'))).toBeUndefined();
    expect(embeddingOrigin(where(undefined, ''))).toBeUndefined();
    expect(embeddingOrigin(where([], ''))).toBeUndefined();
    expect(embeddingOrigin(where(undefined, 'file:///course.html'))).toBeUndefined();
  });
});

describe("the README's sample for a parent page", () => {
  const sample = /### What an embedded widget guarantees[\s\S]*?```js\n([\s\S]*?)```/.exec(readme)?.[1];

  it('records the answers of its own iframe, and not those of another frame', async () => {
    expect(sample, 'the README has the sample').toBeTruthy();
    const { exercise: other } = await embedFrame('type=multiply&seed=4');
    const { exercise: quiz } = await embedFrame(`type=multiply&seed=3&target-origin=${encodeURIComponent(location.origin)}`, 'quiz');
    const recorded: ExerciseAnswerDetail[] = [];
    // The sample as printed, with this page's origin for the widgets' one.
    new Function('record', sample!.replaceAll("'https://widgets.example.org'", JSON.stringify(location.origin)))((d: ExerciseAnswerDetail) => recorded.push(d));
    window.postMessage({ source: 'quatlab', type: 'quatlab-answer', detail: { forged: true } }, '*'); // not from the iframe
    other.submit(right(other));
    quiz.submit(right(quiz));
    // Messages are delivered in the order posted: once the quiz's is in, the others were seen.
    await expect.poll(() => recorded.length).toBeGreaterThan(0);
    expect(recorded, "the quiz's answer only").toEqual([expect.objectContaining({ type: 'multiply', seed: 3, correct: true, attempts: 1 })]);
  });
});
