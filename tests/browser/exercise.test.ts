// <quatlab-exercise> in a real Chromium: right answers in several notations, each classic
// mistake named (the wrong answers built here by a second route, the Quaternion API), the
// event and its detail, the worked solution with the wrong step marked, parse errors that
// do not count, bad attributes, keyboard use, and saved progress.
import { userEvent } from 'vitest/browser';
import { describe, expect, it } from 'vitest';
import { EXERCISE_TYPES, type Exercise, type ExerciseType, type MistakeCode, Quaternion, explain, generateExercise } from '../../web/src/index.js';
import { EXERCISE_WORDS, solutionSteps } from '../../web/src/elements/exercise/solution.js';
import '../../web/src/elements.js';
import type { ExerciseAnswerDetail, QuatlabExercise } from '../../web/src/elements.js';
import { elementTests } from './page.js';

const errors = elementTests();

async function widget(attributes: Record<string, string>): Promise<QuatlabExercise> {
  const el = document.createElement('quatlab-exercise');
  for (const [k, v] of Object.entries(attributes)) el.setAttribute(k, v);
  document.body.append(el);
  await expect.poll(() => el.exercise ?? shadow(el).querySelector('[role="alert"]')?.textContent).toBeTruthy();
  return el;
}

const shadow = (el: Element) => el.shadowRoot!;
const alertText = (el: Element) => shadow(el).querySelector('[role="alert"]')!.textContent ?? '';
const feedback = (el: Element) => shadow(el).querySelector('.feedback')!.textContent ?? '';

/** The first seed whose problem `wanted` accepts. */
function seedFor(type: ExerciseType, level: number, wanted: (e: Exercise) => boolean, mode: 'final' | 'steps' = 'final'): number {
  for (let seed = 0; seed < 5000; seed++) if (wanted(generateExercise(type, { seed, level, mode }))) return seed;
  throw new Error(`no ${type} seed found`);
}

const given = (e: Exercise, name: string) => e.given.find((g) => g.name === name)!.values;
const hamilton = (q: Quaternion) => `${q.w} + ${q.x}i + ${q.y}j + ${q.z}k`;
const v3 = (v: readonly number[]) => [v[0], v[1], v[2]] as [number, number, number];

describe('<quatlab-exercise>', () => {
  it('accepts the right answer in three notations, typed and checked from the keyboard', async () => {
    // 90° about z: q = √2/2 + √2/2 k.
    const seed = seedFor('axis-angle-to-quaternion', 1, (e) => given(e, 'axis').join() === '0,0,1' && given(e, 'angle')[1] === 90);
    const el = await widget({ type: 'axis-angle-to-quaternion', seed: String(seed) });
    const input = shadow(el).querySelector('input')!;
    const events: ExerciseAnswerDetail[] = [];
    el.addEventListener('quatlab-answer', (e) => events.push((e as CustomEvent<ExerciseAnswerDetail>).detail));
    for (const text of ['√2/2 + √2/2k', '(1/√2, [0, 0, 1/√2])', '[0.7071, 0, 0, 0.7071]']) {
      await userEvent.clear(input);
      await userEvent.type(input, text.replace(/\[/g, '[[').replace(/\{/g, '{{')); // [[ types a [
      expect(shadow(el).querySelector('.preview')!.textContent, 'the preview shows how it was read').toBe('Read as 0.7071 + 0.7071k');
      await userEvent.keyboard('{Enter}');
      expect(events.at(-1)?.correct, text).toBe(true);
      expect(feedback(el)).toMatch(/^Right/);
    }
    expect(events.map((e) => e.attempts)).toEqual([1, 2, 3]);
    expect(shadow(el).querySelector('.solution')!.hasAttribute('hidden'), 'the worked solution after a right answer').toBe(false);
    const label = shadow(el).querySelector(`label[for="${input.id}"]`)!;
    expect(label.textContent, 'the input is labelled').toBe('The quaternion q');
    expect(shadow(el).querySelector('.feedback')!.getAttribute('aria-live')).toBe('polite');
    const described = input.getAttribute('aria-describedby')!.split(' ').map((id) => shadow(el).getElementById(id)?.className);
    expect(described, 'the input is described by its format and its preview').toEqual(['format', 'preview']);
  });

  it('names each listed mistake: its explanation in words, its code in the data (not in the text)', async () => {
    const cases: { code: string; type: ExerciseType; level: number; mode?: 'steps'; pick: (e: Exercise) => boolean; answer: (e: Exercise) => string[] }[] = [
      {
        code: 'full-angle',
        type: 'axis-angle-to-quaternion',
        level: 1,
        pick: (e) => given(e, 'angle')[1] === 90,
        answer: (e) => [hamilton(Quaternion.fromAxisAngle(v3(given(e, 'axis')), 2 * given(e, 'angle')[0]))],
      },
      {
        code: 'degrees-as-radians',
        type: 'axis-angle-to-quaternion',
        level: 1,
        pick: (e) => given(e, 'angle')[1] === 60,
        answer: (e) => [hamilton(Quaternion.fromAxisAngle(v3(given(e, 'axis')), given(e, 'angle')[1]))],
      },
      {
        code: 'unnormalized-axis',
        type: 'axis-angle-to-quaternion',
        level: 2,
        pick: (e) => Math.hypot(...given(e, 'axis')) > 1.1,
        answer: (e) => {
          const [a, t] = [given(e, 'axis'), given(e, 'angle')[0] / 2];
          return [`${Math.cos(t)} + ${Math.sin(t) * a[0]}i + ${Math.sin(t) * a[1]}j + ${Math.sin(t) * a[2]}k`];
        },
      },
      {
        code: 'reversed-order',
        type: 'compose',
        level: 1,
        pick: () => true,
        answer: (e) => {
          const q1 = Quaternion.fromAxisAngle(v3(given(e, 'axis1')), given(e, 'angle1')[0]);
          const q2 = Quaternion.fromAxisAngle(v3(given(e, 'axis2')), given(e, 'angle2')[0]);
          return [hamilton(q2.mul(q1))]; // q = q₁q₂ applies q₂ first
        },
      },
      {
        code: 'conjugate-for-inverse',
        type: 'rotate-vector',
        level: 3,
        pick: () => true,
        answer: (e) => {
          const [w, x, y, z] = given(e, 'q');
          const q = Quaternion.fromWXYZ(w, x, y, z);
          const r = q.mul(Quaternion.fromScalarVector(0, v3(given(e, 'v')))).mul(q.conjugate());
          return [`(${r.x}, ${r.y}, ${r.z})`];
        },
      },
      {
        code: 'component-order',
        type: 'multiply',
        level: 1,
        pick: () => true,
        answer: (e) => {
          const [w, x, y, z] = e.parts[0].solution;
          return [`[${x}, ${y}, ${z}, ${w}]`];
        },
      },
      {
        code: 'reversed-order', // q₂q₁: the order, not the cross product
        type: 'multiply',
        level: 2,
        pick: () => true,
        answer: (e) => {
          const [a, b] = [given(e, 'q1'), given(e, 'q2')];
          return [hamilton(Quaternion.fromWXYZ(b[0], b[1], b[2], b[3]).mul(Quaternion.fromWXYZ(a[0], a[1], a[2], a[3])))];
        },
      },
      {
        code: 'cross-sign',
        type: 'rotate-vector',
        level: 1,
        mode: 'steps',
        pick: () => true,
        answer: (e) => {
          const q = Quaternion.fromAxisAngle(v3(given(e, 'axis')), given(e, 'angle')[0]);
          const p = Quaternion.fromScalarVector(0, v3(given(e, 'v')));
          const r = e.parts[1].solution;
          return [hamilton(p.mul(q)), `(${r.join(', ')})`];
        },
      },
    ];
    for (const c of cases) {
      const seed = seedFor(c.type, c.level, c.pick, c.mode);
      const el = await widget({ type: c.type, seed: String(seed), level: String(c.level), ...(c.mode ? { mode: c.mode } : {}) });
      const answer = c.answer(el.exercise!);
      const r = el.submit(answer);
      expect(r.correct, `${c.code}: ${answer.join(' | ')}`).toBe(false);
      expect(r.diagnosis?.code, `${c.type} seed ${seed}: ${answer.join(' | ')}`).toBe(c.code);
      const item = shadow(el).querySelector<HTMLElement>('.feedback .diagnoses li')!;
      expect(item.dataset.code, 'the code is in the data').toBe(c.code);
      expect(feedback(el), 'no code in what the student reads').not.toContain(c.code);
      el.remove();
    }
  });

  it('fires quatlab-answer with the right detail, bubbling out of the shadow root, and posts it to the parent', async () => {
    const el = await widget({ type: 'compose', seed: '5', level: '1' });
    const seen: ExerciseAnswerDetail[] = [];
    document.addEventListener('quatlab-answer', (e) => seen.push((e as CustomEvent<ExerciseAnswerDetail>).detail), { once: true });
    // The test page runs in an iframe of the runner: the same detail goes to the parent.
    expect(window.parent, 'the tests run inside an iframe').not.toBe(window);
    const posted = new Promise<unknown>((resolve) => {
      window.parent.addEventListener('message', function listen(e: MessageEvent) {
        const data = e.data as { source?: string; detail?: { type?: string; seed?: number } };
        // Earlier tests' messages may still be arriving: wait for this one.
        if (data?.source === 'quatlab' && data.detail?.type === 'compose' && data.detail.seed === 5) {
          window.parent.removeEventListener('message', listen);
          resolve(e.data);
        }
      });
    });
    const [w, x, y, z] = el.exercise!.parts[0].solution;
    const r = el.submit(`${-w} + ${-x}i + ${-y}j + ${-z}k`);
    const remarks = [{ code: 'negated', message: 'The same rotation: q and −q are the two quaternions of every rotation, so −q is right too.' }];
    expect(r, '−q is the same rotation, and the remark says so').toEqual({ correct: true, score: 1, diagnoses: [], remarks });
    // With the answer as an xAPI statement (web/src/scorm/xapi.ts; validated in tests/node/xapi.test.ts).
    const statement = expect.objectContaining({
      verb: { id: 'http://adlnet.gov/expapi/verbs/answered', display: { en: 'answered' } },
      object: expect.objectContaining({ id: `${location.origin}${location.pathname}#quatlab-exercise/compose/5` }),
      result: expect.objectContaining({ success: true, response: `${-w} + ${-x}i + ${-y}j + ${-z}k`, duration: expect.stringMatching(/^PT\d+(\.\d+)?S$/) }),
    });
    expect(seen).toEqual([{ type: 'compose', seed: 5, level: 1, mode: 'final', correct: true, score: 1, attempts: 1, diagnoses: [], remarks, statement }]);
    expect(feedback(el)).toContain('q and −q are the two quaternions of every rotation');
    expect(await posted).toEqual({ source: 'quatlab', type: 'quatlab-answer', detail: seen[0] });
  });

  it('marks the wrong step of the worked solution', async () => {
    const seed = seedFor('rotate-vector', 1, (e) => given(e, 'axis').join() === '0,0,1' && given(e, 'angle')[1] === 90 && given(e, 'v').join() === '1,0,0');
    const el = await widget({ type: 'rotate-vector', seed: String(seed) });
    // −90° for 90°: the sign of θ leads (the half-angle step), q⁻¹ p q (the same vector) second.
    const r = el.submit('(0, -1, 0)');
    expect(r.diagnoses?.map((d) => [d.code, d.step])).toEqual([['opposite-sense', 'half-angle'], ['reversed-order', 'qp']]);
    const items = [...shadow(el).querySelectorAll<HTMLElement>('.feedback .diagnoses li')];
    expect(items.map((li) => li.dataset.code), 'one explanation for both').toEqual(['opposite-sense reversed-order']);
    expect(items[0].textContent).toMatch(/^Your v′ is turned the other way: by −θ instead of θ \(the same as q⁻¹ p q/);
    expect(feedback(el)).not.toMatch(/q₁|passive/);
    shadow(el).querySelector<HTMLButtonElement>('button.show')!.click();
    const steps = [...shadow(el).querySelectorAll<HTMLElement>('.steps [data-step]')];
    expect(steps.map((s) => s.dataset.step)).toEqual(['axis', 'half-angle', 'q', 'p', 'conjugate', 'norm-squared', 'inverse', 'qp', 'qpq-inverse', 'result']);
    expect(steps.filter((s) => s.classList.contains('wrong')).map((s) => s.dataset.step), 'only the steps of the mistakes').toEqual(['half-angle', 'qp']);
    const wrongSteps = [...shadow(el).querySelectorAll<HTMLElement>('.steps .wrong')];
    expect(wrongSteps[0].querySelector('.wrong-note')!.textContent).toBe('Your answer went wrong here.');
    expect(wrongSteps.map((s) => s.dataset.codes)).toEqual(['opposite-sense', 'reversed-order']);
  });

  it("the to-matrix solution says the columns are the turned basis vectors and why the transpose is the inverse", async () => {
    const el = await widget({ type: 'to-matrix', seed: '3' });
    shadow(el).querySelector<HTMLButtonElement>('button.show')!.click();
    const note = shadow(el).querySelector('.steps [data-step="matrix"]')!.textContent ?? '';
    expect(note).toContain('q x̂ q⁻¹, q ŷ q⁻¹, q ẑ q⁻¹ (x̂, ŷ, ẑ the unit vectors along x, y, z)');
    expect(note).toMatch(/transpose.*inverse rotation/);
    // How programs store M is for programmers (the conventions page), not in the students' note.
    expect(note).not.toMatch(/column-major|WebGL|three\.js/);
  });

  it('shows every mistake that fits and marks the step of each, and the remarks', async () => {
    // 120° about z: the full angle (240°) and the reversed order (−120°) give the same v′.
    const seed = seedFor('rotate-vector', 2, (e) => given(e, 'axis').join() === '0,0,1' && given(e, 'angle')[1] === 120);
    const el = await widget({ type: 'rotate-vector', seed: String(seed), level: '2' });
    const v = Quaternion.fromAxisAngle([0, 0, 1], (-2 * Math.PI) / 3).rotate(v3(given(el.exercise!, 'v')));
    const r = el.submit(`(${v.join(', ')})`);
    expect(r.diagnoses?.map((d) => [d.code, d.step])).toEqual([['opposite-sense', 'half-angle'], ['reversed-order', 'qp'], ['full-angle', 'half-angle']]);
    const items = [...shadow(el).querySelectorAll<HTMLElement>('.feedback .diagnoses li')];
    expect(items.map((li) => li.dataset.code)).toEqual(['opposite-sense reversed-order', 'full-angle']);
    expect(items.map((li) => li.textContent).join(' '), 'no codes in the text').not.toMatch(/opposite-sense|reversed-order|full-angle/);
    shadow(el).querySelector<HTMLButtonElement>('button.show')!.click();
    const wrong = [...shadow(el).querySelectorAll<HTMLElement>('.steps .wrong')];
    expect(wrong.map((s) => s.dataset.step), 'the step of each mistake').toEqual(['half-angle', 'qp']);
    // Two mistakes of the same step (the sign of θ, or θ for θ/2): it may have gone wrong there.
    expect(wrong.map((s) => s.querySelector('.wrong-note')!.textContent)).toEqual(['Your answer may have gone wrong here.', 'Your answer went wrong here.']);
    expect(wrong.map((s) => s.dataset.codes)).toEqual(['opposite-sense full-angle', 'reversed-order']);
    el.remove();
    // Follow-through: q⁻¹ from the student's own (squared) norm earns half its credit.
    const inverse = await widget({ type: 'inverse', seed: String(seedFor('inverse', 1, (e) => given(e, 'q').join() === '1,1,0,0')) });
    const f = inverse.submit(['1 - i', '2', '(1 - i)/4']);
    expect(f.score).toBeCloseTo(0.5, 12);
    expect(f.remarks?.map((m) => [m.code, m.parts])).toEqual([['follow-through', ['norm']]]);
    const remark = shadow(inverse).querySelector('.feedback .remarks li')!.textContent;
    expect(remark).toMatch(/^the inverse q⁻¹: Right for your own answer for the norm ‖q‖, so half its credit/);
  });

  it('names the other sense and a non-unit quaternion in words (issue 14)', async () => {
    // Seed 0: −90° about y, q = √2/2 − √2/2 j.
    const el = await widget({ type: 'axis-angle-to-quaternion', seed: '0' });
    const input = shadow(el).querySelector('input')!;
    const check = shadow(el).querySelector<HTMLButtonElement>('button.primary')!;
    const cases: [string, string, RegExp][] = [
      ['0.7071 + 0.7071j', 'opposite-sense', /turns the other way: it is the rotation by \+90° where −90° was asked/],
      ['1.4142 - 1.4142j', 'not-unit', /not a unit quaternion.*\(Yours has norm 2\.\)/],
    ];
    for (const [text, code, words] of cases) {
      await userEvent.clear(input);
      await userEvent.type(input, text);
      check.click();
      const items = [...shadow(el).querySelectorAll<HTMLElement>('.feedback .diagnoses li')];
      expect(items.map((li) => li.dataset.code), text).toEqual([code]);
      expect(feedback(el)).toMatch(/^Not right\. /);
      expect(feedback(el)).toMatch(words);
      expect(feedback(el), 'no code in the text').not.toMatch(/[a-z]+-[a-z]+/);
      expect(feedback(el)).not.toMatch(/column/i);
      expect(feedback(el), 'a mistake named: no generic advice').not.toMatch(/Compare with the hints/);
    }
    // The hints add ideas with this problem's numbers, and do not repeat the feedback.
    const hint = shadow(el).querySelector<HTMLButtonElement>('button.hint')!;
    for (let k = 0; k < 3; k++) hint.click();
    const hints = [...shadow(el).querySelectorAll('.hints li')].map((li) => li.textContent ?? '');
    expect(hints).toHaveLength(3);
    expect(new Set(hints).size, 'three different hints').toBe(3);
    expect(hints[1]).toContain('θ/2 = −45°');
    expect(hints[2]).toMatch(/cos θ\/2 = √2\/2.*n = \(0, 1, 0\).*sin θ\/2 = −√2\/2/);
    for (const h of hints) {
      expect(feedback(el), 'a hint is not the feedback').not.toContain(h);
      expect(h, 'nor the prompt').not.toContain(el.exercise!.prompt.text);
      expect(h).not.toContain('(cos θ/2, sin θ/2 · n)');
    }
  });

  it("says once what two slips give alike, and a right angle outside 0°–180° with a remark (the reviewer's seeds)", async () => {
    const compose = await widget({ type: 'compose', seed: '3', level: '2' });
    compose.submit('-√2/2 i - √2/2 j');
    const items = [...shadow(compose).querySelectorAll<HTMLElement>('.feedback .diagnoses li')];
    expect(items.map((li) => li.dataset.code)).toEqual(['reversed-order opposite-sense']);
    expect(items[0].textContent).toMatch(/^Here q₂q₁ is the same rotation as q₁\*q₂\*: your q₂q₁ is a half turn \(its real part is 0\)/);
    compose.remove();
    const angle = await widget({ type: 'quaternion-to-axis-angle', seed: '9', level: '2' });
    const n = angle.exercise!.parts[1].solution;
    const bare = angle.submit(['60', `(${n.join(', ')})`]);
    expect(bare.diagnosis?.code).toBe('degrees-as-radians');
    expect(feedback(angle)).toContain('Your angle has no unit, so it is read as radians: 60 means 60 rad (3437.75°). Write 60° (or π/3).');
    const wide = angle.submit(['300°', `(${n.map((x) => -x).join(', ')})`]);
    expect(wide.correct).toBe(true);
    expect(shadow(angle).querySelector('.feedback .remarks li')!.textContent).toContain('The same rotation: 300° about −n is 60° about n. The question asks for an angle from 0° to 180°: write 60° about n.');
  });

  it('writes every hint and note with one sign style: U+2212, no "+ -", no "1i"', () => {
    const hint = generateExercise('rotate-vector', { seed: 3, level: 2 });
    expect(EXERCISE_WORDS['rotate-vector'].hints(hint)[2]).toBe(
      'q p = −1.8478 + 2.2304i + 0.1585j + 0.7654k. Multiply it on the right by q⁻¹ = 0.3827 − 0.9239k: the real part comes out 0, and the vector part is v′.',
    );
    for (const type of EXERCISE_TYPES) {
      for (const level of [1, 2, 3]) {
        for (let seed = 0; seed < 12; seed++) {
          const ex = generateExercise(type, { seed, level });
          const texts = [...EXERCISE_WORDS[type].hints(ex), ...solutionSteps(ex).map((s) => s.note ?? '')];
          for (const t of texts) {
            expect(t, `${type} ${level} ${seed}`).not.toMatch(/\+ -|- -|\+ −|− −|-\d/);
            expect(t, `${type} ${level} ${seed}: no 1i`).not.toMatch(/(^|[^\d.])1[ijk]\b/);
          }
        }
      }
    }
  });

  it('gives every wrong part of inverse its own line, diagnosed or not (issue 14)', async () => {
    const seed = seedFor('inverse', 2, (e) => given(e, 'q').join() === '1,1,1,0');
    const el = await widget({ type: 'inverse', seed: String(seed), level: '2' });
    const r = el.submit(['1 - i - j', '3', '(1 - i - j)/√3']);
    expect(r.diagnoses?.map((d) => d.code)).toEqual(['norm-squared-for-norm', 'norm-for-norm-squared']);
    const items = [...shadow(el).querySelectorAll<HTMLElement>('.feedback .diagnoses li')];
    expect(items.map((li) => li.dataset.code)).toEqual(['norm-squared-for-norm', 'norm-for-norm-squared']);
    expect(items[0].textContent).toMatch(/^the norm ‖q‖: Your answer is ‖q‖², the squared norm/);
    expect(items[1].textContent).toMatch(/^the inverse q⁻¹: Your answer divides q\* by the norm ‖q‖/);
    expect(feedback(el)).toMatch(/^Not yet: the norm ‖q‖, the inverse q⁻¹\. /);
    // A wrong conjugate no mistake explains still gets its line, with the other two.
    el.submit(['7 + i', '3', '(1 - i - j)/√3']);
    const lines = [...shadow(el).querySelectorAll<HTMLElement>('.feedback .diagnoses li')];
    expect(lines.map((li) => li.textContent?.split(':')[0])).toEqual(['the conjugate q*', 'the norm ‖q‖', 'the inverse q⁻¹']);
    expect(lines[0].dataset.code, 'no code for no mistake').toBeUndefined();
    expect(lines[0].textContent).toMatch(/Not q\* of the given q: the conjugate keeps the real part/);
    expect(feedback(el)).toMatch(/Compare with the hints, or show the solution\.$/);
    expect(feedback(el)).not.toMatch(/[a-z]+-[a-z]+-/);
  });

  it('weighs and adds in the slerp solution, with the negated q₂ where it is used (issue 14)', async () => {
    for (const level of [1, 3]) {
      const el = await widget({ type: 'slerp', seed: '2', level: String(level) });
      shadow(el).querySelector<HTMLButtonElement>('button.show')!.click();
      const steps = [...shadow(el).querySelectorAll<HTMLElement>('.steps [data-step]')];
      expect(steps.map((s) => s.dataset.step)).toEqual(['dot', 'omega', 'weights', 'sum', 'result']);
      const sum = steps[3];
      expect(sum.textContent).toContain('Weigh and add');
      expect(sum.querySelector('math'), 'the sum as a formula').not.toBeNull();
      expect(sum.textContent).toContain(level === 3 ? '−q₂ (the negated q₂)' : 'the second q₂');
      el.remove();
    }
  });

  it('gives hints that add one idea each: three different ones, none a formula of the prompt or the feedback', () => {
    const codes: MistakeCode[] = ['full-angle', 'half-angle', 'degrees-as-radians', 'unnormalized-axis', 'reversed-order', 'conjugate-for-inverse', 'cross-sign', 'sin-cos-swapped', 'missing-cross', 'dot-sign', 'sign-of-conjugate', 'norm-squared-for-norm', 'norm-for-norm-squared', 'transpose', 'lerp-for-slerp', 'long-way', 'swapped-weights', 'opposite-sense', 'not-unit', 'length-changed'];
    const formulas = ['(cos θ/2, sin θ/2 · n)', '(s s′ − v·v′, v × v′ + s v′ + s′ v)', 'q*/‖q‖²', 'q p q⁻¹ = (0, v′)', 'sin((1−u)ω)/sin ω', 'θ = 2·arccos(w)', '2xy − 2sz'];
    for (const type of EXERCISE_TYPES) {
      for (const level of [1, 2, 3]) {
        const ex = generateExercise(type, { seed: level, level });
        const hints = EXERCISE_WORDS[type].hints(ex);
        expect(new Set(hints).size, `${type} ${level}`).toBe(3);
        for (const h of hints) {
          expect(h, `${type} ${level}: not the prompt`).not.toContain(ex.prompt.text);
          for (const f of formulas) expect(h, `${type} ${level}: no formula restated`).not.toContain(f);
          for (const code of codes) expect(explain(code, ex), `${type} ${level}: not the feedback`).not.toContain(h);
        }
      }
    }
  });

  it('points every diagnosis at a step the worked solution shows', async () => {
    const types: ExerciseType[] = ['axis-angle-to-quaternion', 'multiply', 'inverse', 'rotate-vector', 'compose', 'to-matrix', 'slerp', 'quaternion-to-axis-angle'];
    const seen = new Set<string>();
    for (const type of types) {
      for (const level of [1, 2, 3]) {
        const el = await widget({ type, seed: String(level + 10), level: String(level) });
        const ex = el.exercise!;
        const write = (v: readonly number[]) => (v.length === 4 ? hamilton(Quaternion.fromWXYZ(v[0], v[1], v[2], v[3])) : v.length === 9 ? [0, 3, 6].map((k) => v.slice(k, k + 3).join(' ')).join('; ') : `(${v.join(', ')})`);
        const conjugate = (v: readonly number[]) => v.map((x, k) => (k && v.length === 4 ? -x : x));
        const wrongs = [(v: readonly number[]) => conjugate(v), (v: readonly number[]) => v.map((x) => 2 * x), (v: readonly number[]) => v.map((x) => -x)];
        for (const wrong of wrongs) {
          const r = el.submit(ex.parts.map((p) => (p.answer === 'angle' ? `${wrong(p.solution)[1]}°` : p.answer === 'number' ? String(wrong(p.solution)[0]) : write(wrong(p.solution)))));
          if (shadow(el).querySelector('.solution')!.hasAttribute('hidden')) shadow(el).querySelector<HTMLButtonElement>('button.show')!.click();
          const rendered = [...shadow(el).querySelectorAll<HTMLElement>('.steps [data-step]')].map((s) => s.dataset.step);
          for (const d of r.diagnoses ?? []) {
            expect(rendered, `${type} level ${level}: ${d.code} points at ${d.step}`).toContain(d.step);
            seen.add(d.code);
          }
          const marked = [...shadow(el).querySelectorAll<HTMLElement>('.steps .wrong')].map((s) => s.dataset.step);
          expect(marked.sort(), `${type} level ${level}: the steps marked`).toEqual([...new Set((r.diagnoses ?? []).map((d) => d.step))].sort());
        }
        el.remove();
      }
    }
    for (const code of ['opposite-sense', 'not-unit', 'length-changed']) expect(seen, code).toContain(code);
  });

  it('does not count an unreadable answer, and points at where it failed', async () => {
    const el = await widget({ type: 'rotate-vector', seed: '3' });
    const events: unknown[] = [];
    el.addEventListener('quatlab-answer', (e) => events.push(e));
    const r = el.submit('(1, 2');
    expect(r.parseError?.position).toBe(5);
    expect(events, 'no event: not an attempt').toEqual([]);
    expect(feedback(el)).toContain('Not counted as an attempt');
    const input = shadow(el).querySelector('input')!;
    expect(input.getAttribute('aria-invalid')).toBe('true');
    // In words, no column number: the place is selected in the input.
    expect(shadow(el).querySelector('.preview')!.textContent).toBe("A '(' is not closed: add ')'.");
    expect(feedback(el)).toBe("Could not read the rotated vector v′: A '(' is not closed: add ')'. (Not counted as an attempt.)");
    expect(feedback(el)).not.toMatch(/column/);
    expect([input.selectionStart, input.selectionEnd], 'where it failed is selected').toEqual([5, 5]);
  });

  it('reports bad attributes inline, naming attribute and value, and keeps working', async () => {
    const el = await widget({ type: 'spin', level: '7', seed: 'abc' });
    const text = alertText(el);
    expect(text).toContain('type="spin"');
    expect(text).toContain('level="7"');
    expect(text).toContain('seed="abc"');
    expect(el.exercise?.type, 'falls back to a rotate-vector problem').toBe('rotate-vector');
    const steps = await widget({ type: 'slerp', mode: 'steps', seed: '1' });
    expect(alertText(steps)).toContain('mode="steps"');
    el.setAttribute('type', 'inverse');
    el.setAttribute('level', '2');
    el.setAttribute('seed', '4');
    expect(alertText(el), 'fixed attributes clear the alert').toBe('');
    expect(el.exercise?.parts.map((p) => p.id)).toEqual(['conjugate', 'norm', 'inverse']);
    expect(shadow(el).querySelectorAll('.parts input').length, 'one answer field per part').toBe(3);
  });

  it('gives hints one at a time, and draws a new problem with a new seed', async () => {
    const el = await widget({ type: 'slerp', seed: '2' });
    const hint = shadow(el).querySelector<HTMLButtonElement>('button.hint')!;
    hint.click();
    expect(shadow(el).querySelectorAll('.hints li').length).toBe(1);
    hint.click();
    hint.click();
    expect(shadow(el).querySelectorAll('.hints li').length).toBe(3);
    expect(hint.disabled, 'no more hints').toBe(true);
    const before = el.exercise!.seed;
    shadow(el).querySelector<HTMLButtonElement>('button.new')!.click();
    expect(el.exercise!.seed).not.toBe(before);
    expect(shadow(el).querySelector('.meta')!.textContent).toContain(`seed ${el.exercise!.seed}`);
    expect(shadow(el).querySelectorAll('.hints li').length, 'hints start over').toBe(0);
  });

  it('keeps progress under the storage key, and the drawn seed with it', async () => {
    const el = await widget({ type: 'multiply', level: '1', 'storage-key': 'course-1' });
    const seed = el.exercise!.seed;
    const [w, x, y, z] = el.exercise!.parts[0].solution;
    el.submit('0');
    el.submit(`${w} + ${x}i + ${y}j + ${z}k`);
    const stored = JSON.parse(localStorage.getItem('quatlab:course-1') ?? '{}');
    expect(stored.entries['multiply:1:final']).toEqual({ seed, attempts: 2, correct: true, score: 1 });
    el.remove();
    const again = await widget({ type: 'multiply', level: '1', 'storage-key': 'course-1' });
    expect(again.exercise!.seed, 'the same problem after a reload').toBe(seed);
    expect(feedback(again)).toContain('solved this one before');
    expect(shadow(again).querySelector('.meta')!.textContent).toContain('2 attempts');
  });
});

describe('<quatlab-exercise>: feedback that is true (issue 18)', () => {
  it('says what holds: q₂q₁ a half turn, the axis to blame, a wrong rotation read back', async () => {
    const compose = await widget({ type: 'compose', seed: '2', level: '2' });
    compose.submit('0.7071j + 0.7071k');
    const merged = [...shadow(compose).querySelectorAll<HTMLElement>('.feedback .diagnoses li')];
    expect(merged.map((li) => li.dataset.code)).toEqual(['reversed-order opposite-sense']);
    expect(merged[0].textContent).toMatch(/^Here q₂q₁ is the same rotation as q₁\*q₂\*: your q₂q₁ is a half turn/);
    compose.remove();
    // quaternion-to-axis-angle seed 9 level 2: 60° about −n: the axis box is the wrong one.
    const axisAngle = await widget({ type: 'quaternion-to-axis-angle', seed: '9', level: '2' });
    const n = axisAngle.exercise!.parts[1].solution;
    axisAngle.submit(['60°', `(${n.map((c) => -c).join(', ')})`]);
    const boxes = [...shadow(axisAngle).querySelectorAll('input')].map((i) => i.parentElement!.className);
    expect(boxes[0]).toMatch(/\bright\b/);
    expect(boxes[1]).toMatch(/\bwrong\b/);
    expect(feedback(axisAngle)).toMatch(/the unit axis n: Your axis points the other way: it is −n/);
    expect(feedback(axisAngle)).not.toMatch(/Flip the sign of one of them/);
    axisAngle.remove();
    // axis-angle-to-quaternion seed 0 (−90° about y): 120° about −z, no mistake: read back.
    const aa = await widget({ type: 'axis-angle-to-quaternion', seed: '0', level: '1' });
    aa.submit('0.5 - 0.8660254k');
    const remark = shadow(aa).querySelector<HTMLElement>('.feedback .remarks li')!;
    expect(remark.dataset.code).toBe('read-back');
    expect(remark.textContent).toBe('Your q is the rotation by 120° about −z.');
    aa.remove();
  });
});
