// axe-core (WCAG 2.1 A and AA rules) over every page of the built docs site and over each
// element in each of its states, in light and dark: no violation is allowed, so a new one
// fails the run. The same walk over the site checks what readers see of each page: no
// sideways scrolling at 320 px and 1100 px, no console errors, nothing fetched from elsewhere. The element states are set by attributes (every mode, compare, bad input
// shown inline) and by use (answers checked, solutions shown, steps picked, playing).
import { copyFileSync, readFileSync, readdirSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import type { Browser, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { ELEMENT_TAGS } from '../../web/src/elements/registry.js';
import { ROOT, WIDGET, axeViolations, cleanUp, launch, page as html, serve, temp, widgetsReady, type Server } from './helpers.js';

const SITE = path.join(ROOT, 'dist-site');
const PAGES = readdirSync(SITE).filter((f) => f.endsWith('.html')).map((f) => (f === 'embed.html' ? `${f}?widget=slerp&u=0.5` : f));

const EXERCISE_TYPES = ['axis-angle-to-quaternion', 'multiply', 'inverse', 'rotate-vector', 'compose', 'to-matrix', 'slerp', 'quaternion-to-axis-angle'];
/** Every element in every mode and with bad attributes (shown inline), on one page. */
export const STATES_HTML = `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>quatlab element states</title><link rel="icon" href="data:,">
<script type="module" src="./quatlab-embed.js"></script></head>
<body><main>
<h1>Element states</h1>
<quatlab-rotation axis="0 0 1" angle="90deg" vector="1 0 0"></quatlab-rotation>
<quatlab-rotation mode="compose" axis="0 1 0" angle="60deg" axis2="1 0 0" angle2="90deg" vector="1 0 1" layout="stacked"></quatlab-rotation>
<quatlab-rotation quaternion="2 0 0 2" vector="1 0 1" compare="conjugate" notation="scalar-vector" layout="wide"></quatlab-rotation>
<quatlab-rotation axis="0 0 0" angle="abc" vector="x"></quatlab-rotation>
<quatlab-slerp from="1 0 0 0" to="axis 0 0 1 angle 120deg" u="0.5"></quatlab-slerp>
<quatlab-slerp from="1 0 0 0" to="-0.5 0 0.866 0" u="0.3" path="long" compare="nlerp"></quatlab-slerp>
<quatlab-slerp from="nope" u="2" duration="x"></quatlab-slerp>
<quatlab-rotation mode="half-angle" axis="0 0 1" angle="90deg" vector="1 0 1"></quatlab-rotation>
<quatlab-hypersphere from="1 0 0 0" to="axis 0 0 1 angle 120deg" u="0.3"></quatlab-hypersphere>
<quatlab-hypersphere mode="left" by="axis 0 0 1 angle 90deg"></quatlab-hypersphere>
<quatlab-hypersphere mode="right" by="axis 1 0 0 angle 90deg"></quatlab-hypersphere>
<quatlab-hypersphere mode="double-cover" angle="400deg"></quatlab-hypersphere>
<quatlab-hypersphere from="nope" u="7"></quatlab-hypersphere>
${EXERCISE_TYPES.map((t, i) => `<quatlab-exercise type="${t}" seed="${i + 3}" level="${(i % 3) + 1}"></quatlab-exercise>`).join('\n')}
<quatlab-exercise type="rotate-vector" seed="5" mode="steps"></quatlab-exercise>
<quatlab-exercise type="nope" seed="-1"></quatlab-exercise>
<quatlab-exercise type="multiply" seed="4" hide="solution hints new share"></quatlab-exercise>
<quatlab-rotation axis="1 0 0" angle="60deg" vector="0 1 0" hide="inputs share"></quatlab-rotation>
<quatlab-rotation axis="1 0 0" angle="60deg" vector="0 1 0" hide="steps legend"></quatlab-rotation>
<quatlab-slerp from="1 0 0 0" to="axis 0 0 1 angle 90deg" hide="inputs formula share"></quatlab-slerp>
<quatlab-hypersphere from="1 0 0 0" to="axis 0 0 1 angle 90deg" hide="inputs readout legend share"></quatlab-hypersphere>
<quatlab-exercise type="inverse" seed="2" hide="answers"></quatlab-exercise>
<quatlab-exercise-set types="multiply inverse" seed="3"></quatlab-exercise-set>
<quatlab-exercise-set class="results" types="multiply rotate-vector" seed="4"></quatlab-exercise-set>
<quatlab-exercise-set types="nope" count="0" mastery="2"></quatlab-exercise-set>
</main></body></html>
`;

/** Uses every element the way that shows its other states: verdicts, solutions, a picked step, playing. */
async function useElements(page: Page): Promise<void> {
  await page.evaluate(async () => {
    type Exercise = HTMLElement & { exercise?: { parts: unknown[] }; submit(a: string | string[]): unknown };
    const exercises = [...document.querySelectorAll<Exercise>('quatlab-exercise')].filter((e) => e.exercise);
    exercises.forEach((el, i) => {
      // A wrong answer on most (feedback, diagnosis, hints), something unreadable on one.
      const answer = i === 1 ? 'not a number' : '1';
      el.submit(el.exercise!.parts.map(() => answer));
      el.shadowRoot!.querySelector<HTMLButtonElement>('button.show')?.click();
    });
    for (const el of document.querySelectorAll('quatlab-rotation')) el.shadowRoot!.querySelector<HTMLButtonElement>('.step-title')?.click();
    // A set's first exercise answered wrong, and one set showing its results.
    for (const set of document.querySelectorAll('quatlab-exercise-set')) {
      const first = set.shadowRoot!.querySelector<Exercise>('quatlab-exercise');
      if (first?.exercise) first.submit(first.exercise.parts.map(() => '1'));
    }
    (document.querySelector('quatlab-exercise-set.results') as unknown as { finish(): void }).finish();
    document.querySelector('quatlab-slerp')!.shadowRoot!.querySelector<HTMLButtonElement>('button.play')!.click();
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
  });
}

// The colours of what carries meaning in the 3D views, drawn on --quatlab-panel.
const VIEW_COLORS = {
  'quatlab-rotation': ['v', 'r', 'axis', 'arc', 'scaled', 'mid', 'x', 'y', 'z'],
  'quatlab-slerp': ['body', 'nlerp', 'arc', 'axis', 'x', 'y', 'z'],
};

/** WCAG's contrast ratio of two colours given as rgb(…) or #rrggbb. */
function contrast(a: string, b: string): number {
  const luminance = (c: string) => {
    const hex = /^#([0-9a-f]{6})$/i.exec(c)?.[1];
    const rgb = hex ? [0, 2, 4].map((i) => parseInt(hex.slice(i, i + 2), 16)) : c.match(/\d+(\.\d+)?/g)!.slice(0, 3).map(Number);
    const [r, g, b2] = rgb.map((v) => v / 255).map((v) => (v <= 0.03928 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4));
    return 0.2126 * r + 0.7152 * g + 0.0722 * b2;
  };
  const [hi, lo] = [luminance(a), luminance(b)].sort((x, y) => y - x);
  return (hi + 0.05) / (lo + 0.05);
}

/** How many site pages are checked at once. */
const PAGES_AT_ONCE = 3;

/** `work` over `items`, at most `width` at a time; the results in the items' order. */
async function inTurns<T, R>(items: readonly T[], width: number, work: (item: T) => Promise<R>): Promise<R[]> {
  const results: R[] = [];
  let next = 0;
  const worker = async () => {
    while (next < items.length) {
      const k = next++;
      results[k] = await work(items[k]);
    }
  };
  await Promise.all(Array.from({ length: Math.min(width, items.length) }, worker));
  return results;
}

let browser: Browser;
let server: Server;
let states: Server;
beforeAll(async () => {
  const dir = temp('quatlab-a11y-');
  copyFileSync(path.join(ROOT, 'dist/quatlab-embed.js'), path.join(dir, 'quatlab-embed.js'));
  writeFileSync(path.join(dir, 'states.html'), STATES_HTML);
  writeFileSync(path.join(dir, "hear.html"), html(`${WIDGET}<quatlab-exercise type="rotate-vector" seed="7"></quatlab-exercise>`, '<script type="module" src="./quatlab-embed.js"></script>'));
  [browser, server, states] = await Promise.all([launch(), serve(path.dirname(SITE)), serve(dir)]);
});
afterAll(async () => {
  await browser?.close();
  await server?.close();
  await states?.close();
  cleanUp();
});

/**
 * axe's violations in light and then in dark, on the page as it is: the colour scheme is
 * switched on the loaded page (the widgets' and the site's colours are CSS, chosen by
 * prefers-color-scheme), so each page is loaded once for both.
 */
async function inBothSchemes(page: Page, what: string): Promise<string[]> {
  const found: string[] = [];
  for (const colorScheme of ['light', 'dark'] as const) found.push(...(await inScheme(page, colorScheme)).map((v) => `${what}: ${v}`));
  return found;
}

/** axe's violations with the page in this colour scheme (switched on the loaded page). */
async function inScheme(page: Page, colorScheme: 'light' | 'dark'): Promise<string[]> {
  await page.emulateMedia({ colorScheme });
  expect(await page.evaluate(() => matchMedia('(prefers-color-scheme: dark)').matches), `the page is ${colorScheme}`).toBe(colorScheme === 'dark');
  return (await axeViolations(page)).map((v) => `(${colorScheme}) ${v}`);
}

describe('axe-core, WCAG 2.1 AA, light and dark', () => {
  // The site served from a sub-folder, as a project site is. Each page is loaded once, wide
  // and dark, then narrowed to a phone and made light (which also checks that the widgets
  // follow a resize): at each, no sideways scrolling and no axe violation; and no console
  // error and nothing fetched from elsewhere.
  it('finds no violation on any page of the docs site, which fits 1100 px (dark) and 320 px (light), with no console errors and nothing fetched from elsewhere', async () => {
    expect(PAGES.length, 'the site has its pages').toBeGreaterThan(8);
    expect(PAGES).toEqual(expect.arrayContaining(['index.html', 'rotation.html', 'slerp.html', 'exercises.html', 'course.html']));
    const context = await browser.newContext({ viewport: { width: 1100, height: 800 } });
    try {
      // A few pages at a time: most of a page's time is waiting (the network going idle,
      // SwiftShader frames), which the others fill.
      const check = async (name: string) => {
        const page = await context.newPage();
        const problems: string[] = [];
        page.on('console', (m) => m.type() === 'error' && problems.push(`console: ${m.text()}`));
        page.on('response', (r) => r.status() >= 400 && problems.push(`${r.status()}: ${r.url()}`));
        page.on('pageerror', (e) => problems.push(`uncaught: ${e.message}`));
        page.on('request', (r) => !r.url().startsWith(server.url) && !/^(data|blob):/.test(r.url()) && problems.push(`request: ${r.url()}`));
        try {
          await page.emulateMedia({ colorScheme: 'dark' });
          await page.goto(`${server.url}/dist-site/${name}`, { waitUntil: 'networkidle' });
          await widgetsReady(page);
          for (const [width, colorScheme] of [[1100, 'dark'], [320, 'light']] as const) {
            await page.setViewportSize({ width, height: 800 });
            // Two frames: the resize observers run, then layout settles.
            await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
            const overflow = await page.evaluate(() => document.documentElement.scrollWidth - innerWidth);
            if (overflow > 0 && !name.startsWith('embed.html')) problems.push(`sideways overflow of ${overflow} px at ${width} px (${colorScheme})`);
            problems.push(...(await inScheme(page, colorScheme)));
          }
          return problems.map((p) => `${name}: ${p}`);
        } finally {
          await page.close();
        }
      };
      const found = (await inTurns(PAGES, PAGES_AT_ONCE, check)).flat();
      expect(found, 'axe violations, overflow, errors and outside requests on the site').toEqual([]);
    } finally {
      await context.close();
    }
  });

  it('finds no violation in any element state (every mode, errors shown, answers checked, solutions shown, playing)', async () => {
    const context = await browser.newContext({ viewport: { width: 1100, height: 900 } });
    try {
      const page = await context.newPage();
      await page.goto(`${states.url}/states.html`);
      await widgetsReady(page);
      const alerts = await page.evaluate((selector) =>
        [...document.querySelectorAll(selector)].filter((e) => e.shadowRoot!.querySelector('[role="alert"]')!.textContent).length, ELEMENT_TAGS.join(', '));
      expect(alerts, 'the elements given bad attributes show their errors').toBeGreaterThanOrEqual(4);
      expect(await inBothSchemes(page, 'as loaded')).toEqual([]);
      await useElements(page);
      const verdicts = await page.evaluate(() =>
        [...document.querySelectorAll('quatlab-exercise')].map((e) => !!e.shadowRoot!.querySelector('.feedback')!.textContent));
      expect(verdicts, 'every exercise shows a verdict').toEqual(verdicts.map(() => true));
      expect(await inBothSchemes(page, 'after use')).toEqual([]);
      await page.emulateMedia({ media: 'print' });
      expect(await inBothSchemes(page, 'as printed')).toEqual([]);
      await page.emulateMedia({ media: 'screen' });
      for (const colorScheme of ['light', 'dark'] as const) {
        await page.emulateMedia({ colorScheme });
        const colors = await page.evaluate((wanted) => Object.entries(wanted).flatMap(([tag, names]) => {
          const style = getComputedStyle(document.querySelector(tag)!);
          const panel = style.getPropertyValue('--quatlab-panel').trim();
          return names.map((n) => [`${tag} --quatlab-${n}-color`, style.getPropertyValue(`--quatlab-${n}-color`).trim(), panel]);
        }), VIEW_COLORS);
        const low = colors.map(([what, c, bg]) => `${what} ${c} on ${bg}: ${contrast(c, bg).toFixed(2)}:1`).filter((_, i) => contrast(colors[i][1], colors[i][2]) < 3);
        expect(colors.length, `the colours were read (${colorScheme})`).toBe(16);
        expect(low, `arrows and paths below 3:1 against the view background (${colorScheme})`).toEqual([]);
      }
    } finally {
      await context.close();
    }
  });
});

describe('what a screen reader hears, from the accessibility tree', () => {
  // The accessibility page quotes these: <pre data-aria="…"><code class="language-yaml">…</code></pre>
  // (Playwright writes the accessibility tree as YAML).
  const doc = readFileSync(path.join(ROOT, 'web/site/accessibility.html'), 'utf8');
  const quoted = (name: string) => {
    const m = new RegExp(`<pre data-aria="${name}"><code class="language-yaml">([\\s\\S]*?)</code></pre>`).exec(doc);
    return m?.[1].replace(/&lt;/g, '<').replace(/&gt;/g, '>').replace(/&quot;/g, '"').replace(/&amp;/g, '&');
  };

  it('for one derivation step and one exercise check, as web/site/accessibility.html quotes them', async () => {
    const tab = await browser.newPage();
    try {
      await tab.goto(`${states.url}/hear.html`);
      await widgetsReady(tab);
      const step = await tab.locator('quatlab-rotation [data-step="q"]').ariaSnapshot();
      // (1, 0, 0) as the answer: not as long as v = (2, −1, −2).
      await tab.locator('quatlab-exercise .part input').first().fill('(1, 0, 0)');
      await tab.locator('quatlab-exercise button', { hasText: /^Check$/ }).click();
      await tab.waitForFunction(() => document.querySelector('quatlab-exercise')!.shadowRoot!.querySelector('.feedback')!.textContent);
      const check = await tab.locator('quatlab-exercise .feedback').ariaSnapshot();
      expect(step, 'the step q').toMatch(/math/);
      expect(quoted('step'), 'the page quotes the step as the tree has it').toBe(step);
      expect(quoted('check'), 'the page quotes the verdict as the tree has it').toBe(check);
    } finally {
      await tab.close();
    }
  });
});
