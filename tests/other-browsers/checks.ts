// The checks that matter most, for the browsers other than Chromium (firefox.test.ts,
// webkit.test.ts): the derivation, a rendered 3D view (its pixels), an exercise check, hide
// and a student's words, the embed page and the strict-CSP page, all from the built embed bundle.
import { copyFileSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { ROOT, STEPS, WIDGET, cleanUp, page as html, round, serve, shownRotation, temp, type Server, type ShownRotation } from '../packaging/helpers.js';

/** A page open in the browser under test. */
export interface Tab {
  evaluate<T, A extends unknown[]>(fn: (...args: A) => T, ...args: A): Promise<Awaited<T>>;
  /** Console errors, uncaught errors and CSP violations so far (where the driver reports them). */
  problems(): string[];
  close(): Promise<void>;
}

/** The browser under test: opens a tab at a URL. */
export interface Driver {
  open(url: string): Promise<Tab>;
  close(): Promise<void>;
}

const SCRIPT = '<script type="module" src="./quatlab-embed.js"></script>';
const CSP = "script-src 'self' 'wasm-unsafe-eval'";
const WAIT = { timeout: 30_000, interval: 200 };

/** Runs in the page: how many pixels of the first rotation widget's 3D view are drawn, and a hash of them. */
function viewPixels(): [number, number] {
  const canvas = document.querySelector('quatlab-rotation')!.shadowRoot!.querySelector('canvas')!;
  const { data } = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height);
  let drawn = 0;
  let hash = 0;
  for (let i = 0; i < data.length; i += 4) {
    if (data[i + 3]) drawn++;
    hash = (hash * 31 + data[i] + data[i + 1] * 7 + data[i + 2] * 13) % 1_000_000_007;
  }
  return [drawn, hash];
}

/** The checks, in the browser `launch` starts. */
export function browserChecks(name: string, launch: () => Promise<Driver>): void {
  let driver: Driver;
  let server: Server;
  let strict: Server;
  beforeAll(async () => {
    const dir = temp(`quatlab-${name.toLowerCase().replace(/\W+/g, '-')}-`);
    for (const f of ['quatlab-embed.js', 'embed.html', 'embed-page.js']) copyFileSync(path.join(ROOT, 'dist', f), path.join(dir, f));
    writeFileSync(path.join(dir, 'index.html'), html(`${WIDGET}<quatlab-exercise type="multiply" seed="7"></quatlab-exercise>`, SCRIPT));
    [driver, server, strict] = await Promise.all([launch(), serve(dir), serve(dir, { 'content-security-policy': CSP })]);
  });
  afterAll(async () => {
    await driver?.close();
    await server?.close();
    await strict?.close();
    cleanUp();
  });

  /** The first rotation widget rendered every step and x → y, with its 3D view shown. */
  async function expectDerivation(tab: Tab, what: string): Promise<void> {
    await expect.poll(() => tab.evaluate(shownRotation, 0), { message: `${what}: the widget renders`, ...WAIT }).toBeTruthy();
    const shown = (await tab.evaluate(shownRotation, 0)) as ShownRotation;
    expect(shown.steps, `${what}: the derivation's steps`).toEqual(expect.arrayContaining(STEPS));
    expect(round(shown.result), `${what}: r for 90° about z, v = x`).toEqual([0, 1, 0]);
    expect(shown.alert, `${what}: no inline error`).toBe('');
    expect(shown.canvas, `${what}: the 3D view is shown (WebGL available)`).toBe(true);
  }

  describe(name, () => {
    it('shows the derivation of r = q p q⁻¹ and draws the 3D view, which changes with the angle', async () => {
      const tab = await driver.open(`${server.url}/index.html`);
      await expectDerivation(tab, name);
      await expect.poll(async () => (await tab.evaluate(viewPixels))[0], { message: 'the 3D view has drawn pixels', ...WAIT }).toBeGreaterThan(1000);
      const [, before] = await tab.evaluate(viewPixels);
      await tab.evaluate(() => document.querySelector('quatlab-rotation')!.setAttribute('angle', '30deg'));
      await expect.poll(async () => (await tab.evaluate(viewPixels))[1], { message: 'the 3D view is redrawn for 30°', ...WAIT }).not.toBe(before);
      expect(tab.problems(), 'no errors').toEqual([]);
      await tab.close();
    });

    it('checks an exercise answer: the right product is accepted, a wrong one is not', async () => {
      const tab = await driver.open(`${server.url}/index.html`);
      const verdicts = await tab.evaluate(async () => {
        type Element = HTMLElement & { exercise?: { parts: { solution: number[] }[] }; submit(text: string): { correct: boolean } };
        const el = document.querySelector('quatlab-exercise') as Element;
        while (!el.exercise) await new Promise((r) => setTimeout(r, 50));
        const [w, x, y, z] = el.exercise.parts[0].solution;
        const feedback = () => el.shadowRoot!.querySelector('.feedback')!.textContent;
        const right = el.submit(`${w} + ${x}i + ${y}j + ${z}k`).correct;
        const said = feedback();
        return [right, said, el.submit(`${w + 1} + ${x}i + ${y}j + ${z}k`).correct, feedback()] as const;
      });
      expect(verdicts[0], 'the right product is accepted').toBe(true);
      expect(verdicts[2], 'a wrong product is not').toBe(false);
      expect(verdicts[1], 'the feedback for each differs').not.toBe(verdicts[3]);
      expect(tab.problems(), 'no errors').toEqual([]);
      await tab.close();
    });

    it("keeps what hide hides out of sight, and says a typo and a reversed product in a student's words", async () => {
      const tab = await driver.open(`${server.url}/index.html`);
      const seen = await tab.evaluate(async () => {
        type Element = HTMLElement & { exercise?: { given: { values: number[] }[] }; submit(text: string): { correct: boolean } };
        const el = document.querySelector('quatlab-exercise') as Element;
        while (!el.exercise) await new Promise((r) => setTimeout(r, 50));
        el.setAttribute('hide', 'solution hint'); // singular or plural alike
        const root = el.shadowRoot!;
        const shown = (selector: string) => [...root.querySelectorAll(selector)].some((e) => e.getClientRects().length > 0);
        const feedback = () => root.querySelector('.feedback')!.textContent ?? '';
        el.submit('1 +');
        const typo = feedback();
        // q₂q₁ for q₁q₂, from the given factors (Hamilton's product written out here, a second route).
        const [[a, b, c, d], [e, f, g, h]] = [el.exercise.given[1].values, el.exercise.given[0].values];
        const product = [a * e - b * f - c * g - d * h, a * f + b * e + c * h - d * g, a * g - b * h + c * e + d * f, a * h + b * g - c * f + d * e];
        el.submit(`${product[0]} + ${product[1]}i + ${product[2]}j + ${product[3]}k`);
        return { solution: shown('.show, .solution'), hints: shown('.hint, .hints'), check: shown('button[part="check"]'), alert: root.querySelector('[role="alert"]')?.textContent ?? '', typo, reversed: feedback() };
      });
      expect([seen.solution, seen.hints, seen.check], 'solution and hints hidden, Check shown').toEqual([false, false, true]);
      expect(seen.alert, 'no alert for "hint"').toBe('');
      expect(seen.typo).toBe("Could not read the product q₁q₂: Looks unfinished after '+'. (Not counted as an attempt.)");
      expect(seen.reversed, 'the order named').toMatch(/^Not right\. Your answer is q₂q₁/);
      expect(`${seen.typo} ${seen.reversed}`, 'no codes, no columns').not.toMatch(/reversed-order|cross-sign|unexpected-end|column/);
      expect(tab.problems(), 'no errors').toEqual([]);
      await tab.close();
    });

    it('runs the embed page from its query', async () => {
      const tab = await driver.open(`${server.url}/embed.html?widget=rotation&axis=0+0+1&angle=90deg&vector=1+0+0`);
      await expectDerivation(tab, 'embed.html');
      expect(tab.problems(), 'no errors').toEqual([]);
      await tab.close();
    });

    it(`works under Content-Security-Policy: ${CSP}, and the policy is in force`, async () => {
      for (const url of [`${strict.url}/index.html`, `${strict.url}/embed.html?axis=0+0+1&angle=90deg&vector=1+0+0`]) {
        const tab = await driver.open(url);
        await expectDerivation(tab, url);
        expect(tab.problems(), `${url}: no errors or CSP violations`).toEqual([]);
        const refused = await tab.evaluate(() => new Promise<boolean>((resolve) => {
          document.addEventListener('securitypolicyviolation', () => resolve(true), { once: true });
          const s = document.createElement('script');
          s.textContent = 'window.inlineRan = true';
          document.head.append(s);
          setTimeout(() => resolve(!(window as unknown as { inlineRan?: boolean }).inlineRan), 2000);
        }));
        expect(refused, `${url}: an inline script is refused`).toBe(true);
        await tab.close();
      }
    });
  });
}
