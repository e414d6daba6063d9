// What no script or attribute can do to a course page (issue 11): a crash of the wasm core
// (a trap) restarts it and every widget keeps working; numbers too large to compute with
// are an alert, never "Infinity" in a derivation.
import { afterEach, beforeAll, describe, expect, it } from 'vitest';
import { Quaternion, QuatError, init, traceSlerp } from '../../web/src/index.js';
import { core, exerciseModule, textModule } from '../../web/src/core/wasm.js';
import '../../web/src/elements.js';
import { frames, mount } from './page.js';
import type { QuatlabExercise, QuatlabRotation, QuatlabSlerp } from '../../web/src/elements.js';

beforeAll(() => init());
afterEach(() => document.body.replaceChildren());

/** A genuine trap: wasm-bindgen's allocator aborts ('unreachable') on an impossible size. */
function trap(module: { __wbindgen_malloc(size: number, align: number): number }): QuatError {
  try {
    module.__wbindgen_malloc(2 ** 32 - 8, 8);
  } catch (e) {
    return e as QuatError;
  }
  throw new Error('no trap');
}

describe('a trap in the core', () => {
  it('restarts it, and every widget on the page keeps computing', async () => {
    const rotation = await mount<QuatlabRotation>('quatlab-rotation', { axis: '0 0 1', angle: '90deg', vector: '1 0 0' }, (el) => el.derivation);
    const slerp = await mount<QuatlabSlerp>('quatlab-slerp', { from: '1 0 0 0', to: 'axis 0 0 1 angle 90deg', u: '0.5' }, (el) => el.trace);
    const exercise = await mount<QuatlabExercise>('quatlab-exercise', { type: 'multiply', seed: '4' }, (el) => el.exercise);

    for (const module of [core(), textModule.get(), exerciseModule.get()] as unknown as { __wbindgen_malloc(size: number, align: number): number }[]) {
      const error = trap(module);
      expect(error).toBeInstanceOf(QuatError);
      expect(error.code).toBe('CORE_RESET');
    }

    // The API computes again at once …
    expect(traceSlerp(Quaternion.identity(), Quaternion.fromAxisAngle([0, 0, 1], Math.PI / 2), 0.5).result.z).toBeCloseTo(Math.sin(Math.PI / 8), 12);
    // … and so does every widget, on its next input.
    rotation.setAttribute('angle', '180deg');
    await expect.poll(() => rotation.derivation?.result[0]).toBeCloseTo(-1, 12);
    expect(rotation.shadowRoot!.querySelector('[role="alert"]')!.textContent).toBe('');
    slerp.setAttribute('u', '1');
    await expect.poll(() => slerp.trace?.u).toBe(1);
    expect(Math.abs(slerp.trace!.result.z)).toBeCloseTo(Math.SQRT1_2, 12);
    expect(slerp.shadowRoot!.querySelector('[role="alert"]')!.textContent).toBe('');
    const data = exercise.exercise!;
    const right = exercise.submit(data.parts.map(() => 'nonsense'));
    expect(right.correct).toBe(false);
    expect(right.parseError, 'the text module reads answers again').toBeDefined();
    // A multiply exercise's parts are quaternions: a list of four in each part's order.
    const solved = exercise.submit(data.parts.map((p) => `[${(p.order === 'xyzw' ? [...p.solution.slice(1), p.solution[0]] : p.solution).join(', ')}]`));
    expect(solved.correct, 'the exercise module checks again').toBe(true);
  });
});

describe('numbers too large to compute with', () => {
  it('<quatlab-rotation vector="1e200 1e200 1e200"> shows the alert, not ‖q‖² = Infinity, and recovers', async () => {
    const el = await mount<QuatlabRotation>('quatlab-rotation', { axis: '0 0 1', angle: '90deg', vector: '1 0 0' }, (e) => e.derivation);
    const good = el.derivation;
    for (const [name, value] of [['vector', '1e200 1e200 1e200'], ['quaternion', '1e170 0 0 0']]) {
      el.setAttribute(name, value);
      await frames();
      const alert = el.shadowRoot!.querySelector('[role="alert"]')!.textContent!;
      expect(alert, `${name}="${value}"`).toMatch(/too large to compute with/);
      expect(el.shadowRoot!.textContent, 'no step shows ∞').not.toMatch(/Infinity|∞/);
      expect(el.derivation, 'the last good derivation is kept').toEqual(good);
      el.removeAttribute(name);
      if (name === 'vector') el.setAttribute('vector', '1 0 0');
    }
    await expect.poll(() => el.shadowRoot!.querySelector('[role="alert"]')!.textContent).toBe('');
  });
});

// Issue 19, items 6 and 9: what an element takes from a script, a paste or storage.
const alertOf = (el: Element) => el.shadowRoot!.querySelector('[role="alert"]')!.textContent ?? '';

describe('issue 19: element inputs', () => {
  it('rotation.quaternion = null (or a string) is an alert, as the attribute is, not a TypeError', async () => {
    const el = await mount<QuatlabRotation>('quatlab-rotation', { axis: '0 0 1', angle: '90deg', vector: '1 0 0' }, (e) => e.derivation);
    const good = el.derivation;
    for (const bad of [null, undefined, 'x', {}, Symbol('q')]) {
      expect(() => {
        (el as unknown as { quaternion: unknown }).quaternion = bad;
      }, String(bad)).not.toThrow();
      await frames();
      expect(alertOf(el), String(bad)).toContain('quaternion="');
      expect(el.derivation, 'the last good derivation is kept').toEqual(good);
    }
    el.quaternion = Quaternion.fromAxisAngle([0, 0, 1], Math.PI);
    await expect.poll(() => el.derivation?.result[0]).toBeCloseTo(-1, 12);
  });

  it('the answer box takes at most MAX_ANSWER_LENGTH characters (a pasted essay is cut)', async () => {
    const { MAX_ANSWER_LENGTH } = await import('../../web/src/index.js');
    const el = await mount<QuatlabExercise>('quatlab-exercise', { type: 'multiply', seed: '4' }, (e) => e.exercise);
    const inputs = [...el.shadowRoot!.querySelectorAll('input[type="text"]')] as HTMLInputElement[];
    expect(inputs.length).toBeGreaterThan(0);
    for (const input of inputs) expect(input.maxLength).toBe(MAX_ANSWER_LENGTH);
  });
});

describe('issue 19: stored progress', () => {
  afterEach(() => localStorage.clear());
  const meta = (el: Element) => el.shadowRoot!.querySelector('.meta')!.textContent ?? '';
  const entry = (attempts: number) => ({ seed: 4, attempts, correct: false, score: 0 });

  it('an entry with attempts out of range (2⁵³ − 1) counts for nothing: never "9007199254740992 attempts"', async () => {
    localStorage.setItem('quatlab:ranges', JSON.stringify({ quatlab: 'progress', entries: { 'multiply:1:final': entry(Number.MAX_SAFE_INTEGER) } }));
    const el = await mount<QuatlabExercise>('quatlab-exercise', { type: 'multiply', seed: '4', 'storage-key': 'ranges' }, (e) => e.exercise);
    expect(meta(el)).not.toMatch(/attempt/);
    el.submit('0');
    expect(meta(el)).toContain('1 attempt');
  });

  it('an item of 2 MB or 50,000 entries is not read (it is not one quatlab wrote): no check parses it, and it says so', async () => {
    const many = Object.fromEntries(Array.from({ length: 50_000 }, (_, i) => [`multiply:1:final${i}`, entry(1)]));
    const items: [string, string][] = [
      ['big', JSON.stringify({ quatlab: 'progress', entries: { 'multiply:1:final': entry(1) }, padding: 'x'.repeat(2_000_000) })],
      ['many', JSON.stringify({ quatlab: 'progress', entries: many })],
    ];
    for (const [key, value] of items) {
      localStorage.setItem(`quatlab:${key}`, value);
      const el = await mount<QuatlabExercise>('quatlab-exercise', { type: 'multiply', seed: '4', 'storage-key': key }, (e) => e.exercise);
      // What each check parses (a JSON.parse of the item is the slow part this guards against).
      const parsed: number[] = [];
      const parse = JSON.parse;
      JSON.parse = (text: string, ...rest: []) => (parsed.push(String(text).length), parse(text, ...rest));
      const results: boolean[] = [];
      try {
        for (let i = 0; i < 5; i++) results.push(el.submit('0').correct);
      } finally {
        JSON.parse = parse;
      }
      expect(results, `${key}: the checks ran`).toEqual([false, false, false, false, false]);
      expect(parsed.filter((n) => n > 100_000), `${key}: never parsed past the cap by a check`).toEqual([]);
      expect(alertOf(el), key).toContain('more than quatlab keeps');
      expect(localStorage.getItem(`quatlab:${key}`), `${key}: left alone`).toBe(value);
      el.remove();
      localStorage.removeItem(`quatlab:${key}`); // both at once pass the origin's quota
    }
  });
});
