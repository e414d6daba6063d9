// The embed bundle and embed.html under a strict Content-Security-Policy with default-src
// 'self' and no connect-src: the inlined .wasm is instantiated from its bytes, never fetched
// (a data: URL fetch would be refused), and nothing else is refused either. The same without
// 'unsafe-inline' in style-src, with the formulas laid out as under the first policy. Serves
// the built dist/ files as shipped (the files the package holds; packaging.test.ts installs them).
import { copyFileSync, cpSync, existsSync, mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import type { Browser, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { ROOT, WIDGET, launch, page, rotationOn, round, serve, visit, type Server, type Visit } from './helpers.js';

/** The policy the README gives, tested verbatim. */
const POLICY = "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self' 'unsafe-inline'; img-src 'self' data:; font-src 'self' data:";
const NO_INLINE_STYLE = POLICY.replace(" 'unsafe-inline'", '');

const SCRIPT = '<script type="module" src="./quatlab-embed.js"></script>';
const ALL = `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>csp</title>${SCRIPT}</head><body>
<quatlab-rotation axis="0 0 1" angle="90deg" vector="1 0 0"></quatlab-rotation>
<quatlab-slerp from="1 0 0 0" to="axis 0 0 1 angle 90deg" u="0.5" compare="nlerp"></quatlab-slerp>
<quatlab-exercise type="multiply" seed="7"></quatlab-exercise>
</body></html>
`;
const EMBEDS = ['widget=rotation&axis=0+0+1&angle=90deg&vector=1+0+0', 'widget=slerp&u=0.5&compare=nlerp', 'widget=exercise&type=multiply&seed=7'];

let dir: string;
let browser: Browser;

beforeAll(async () => {
  for (const f of ['quatlab-embed.js', 'embed.html', 'embed-page.js']) {
    if (!existsSync(path.join(ROOT, 'dist', f))) throw new Error(`dist/${f} is missing: run \`npm run build\` before the packaging tests`);
  }
  dir = mkdtempSync(path.join(tmpdir(), 'quatlab-csp-'));
  for (const f of ['quatlab-embed.js', 'embed.html', 'embed-page.js']) copyFileSync(path.join(ROOT, 'dist', f), path.join(dir, f));
  writeFileSync(path.join(dir, 'all.html'), ALL);
  // The embed in parts as a course author copies it: the folder beside the page (no source maps),
  // and a copy with one part lost.
  const parts = (to: string) => cpSync(path.join(ROOT, 'dist/embed-parts'), path.join(dir, to), { recursive: true, filter: (f) => !f.endsWith('.map') });
  parts('embed-parts');
  parts('broken-parts');
  for (const f of readdirSync(path.join(dir, 'broken-parts'))) if (f.startsWith('rotation-element-')) rmSync(path.join(dir, 'broken-parts', f));
  writeFileSync(path.join(dir, 'parts.html'), ALL.replace(SCRIPT, '<script type="module" src="./embed-parts/quatlab-embed.js"></script>'));
  writeFileSync(path.join(dir, 'parts-rotation.html'), page(WIDGET, '<script type="module" src="./embed-parts/quatlab-embed.js"></script>'));
  writeFileSync(path.join(dir, 'broken-parts.html'), page(WIDGET, '<script type="module" src="./broken-parts/quatlab-embed.js"></script>'));
  // A site's own icon, which embed.html (having none of its own) leaves the browser to ask for.
  writeFileSync(path.join(dir, 'favicon.ico'), '');
  browser = await launch();
});
afterAll(async () => {
  await browser?.close();
  if (dir) rmSync(dir, { recursive: true, force: true });
});

async function withServer(policy: string, fn: (server: Server) => Promise<void>): Promise<void> {
  const server = await serve(dir, { 'content-security-policy': policy });
  try {
    await fn(server);
  } finally {
    await server.close();
  }
}

/** What each element on the page computed, once all three (or the one of an embed) are ready. */
async function computed(page: Page): Promise<Record<string, unknown>> {
  const handle = await page.waitForFunction(
    () => {
      type Any = HTMLElement & Record<string, any>;
      const out: Record<string, unknown> = {};
      for (const el of document.querySelectorAll<Any>('quatlab-rotation, quatlab-slerp, quatlab-exercise')) {
        const alert = el.shadowRoot?.querySelector('[role="alert"]')?.textContent ?? '';
        if (el.localName === 'quatlab-rotation') {
          if (!el.derivation) return undefined;
          out.rotation = { result: [...el.derivation.result], alert };
        } else if (el.localName === 'quatlab-slerp') {
          if (!el.trace) return undefined;
          const q = el.current;
          out.slerp = { current: [q.w, q.x, q.y, q.z], alert };
        } else {
          if (!el.exercise) return undefined;
          const [w, x, y, z] = el.exercise.parts[0].solution;
          out.exercise = { right: el.submit(`${w} + ${x}i + ${y}j + ${z}k`).correct, wrong: el.submit(`${w + 1} + ${x}i + ${y}j + ${z}k`).correct, alert };
        }
      }
      return out;
    },
    undefined,
    { timeout: 20_000 },
  );
  return (await handle.jsonValue()) as Record<string, unknown>;
}

const half = Math.PI / 8; // slerp from 1 to 90° about z at u = ½: 45° about z
const expected = {
  rotation: { result: [0, 1, 0], alert: '' },
  slerp: { current: round([Math.cos(half), 0, 0, Math.sin(half)]), alert: '' },
  exercise: { right: true, wrong: false, alert: '' },
};

function rounded(c: Record<string, unknown>): Record<string, unknown> {
  const r = c.rotation as { result: number[] } | undefined;
  const s = c.slerp as { current: number[] } | undefined;
  return { ...c, ...(r ? { rotation: { ...r, result: round(r.result) } } : {}), ...(s ? { slerp: { ...s, current: round(s.current) } } : {}) };
}

/** The visit went cleanly: nothing refused, no console error, nothing asked of another origin. */
function expectClean(v: Visit, what: string): void {
  expect(v.violations, `${what}: CSP violations`).toEqual([]);
  expect(v.errors, `${what}: console errors`).toEqual([]);
  expect(v.foreignRequests, `${what}: requests to other origins`).toEqual([]);
}

describe(`under ${POLICY}`, () => {
  it('is the policy the README gives', () => {
    const readme = readFileSync(path.join(ROOT, 'README.md'), 'utf8');
    expect(readme).toContain(`Content-Security-Policy: ${POLICY}`);
  });

  it('a page with the three elements from quatlab-embed.js works, with nothing refused (no connect-src needed)', async () => {
    await withServer(POLICY, async (server) => {
      const v = await visit(browser, `${server.url}/all.html`);
      expect(rounded(await computed(v.page))).toEqual(expected);
      const shown = await rotationOn(v.page);
      expect(shown.canvas, 'the 3D view is shown').toBe(true);
      expectClean(v, 'all.html');
    });
  });

  it('embed.html shows each widget, with nothing refused', async () => {
    await withServer(POLICY, async (server) => {
      for (const query of EMBEDS) {
        const v = await visit(browser, `${server.url}/embed.html?${query}`);
        const widget = new URLSearchParams(query).get('widget')!;
        expect(rounded(await computed(v.page)), query).toEqual({ [widget]: expected[widget as keyof typeof expected] });
        expectClean(v, `embed.html?${query}`);
      }
    });
  });
});

/** Where every part of every formula on the page is (KaTeX places them with styles). */
async function formulaLayout(page: Page): Promise<number[][]> {
  return page.evaluate(() => {
    const out: number[][] = [];
    for (const el of document.querySelectorAll('quatlab-rotation, quatlab-slerp, quatlab-exercise')) {
      for (const part of el.shadowRoot!.querySelectorAll('.katex-html, .katex-html *')) {
        const r = part.getBoundingClientRect();
        out.push([r.left, r.top, r.width, r.height].map((v) => Math.round(v * 10) / 10));
      }
    }
    return out;
  });
}

describe(`under ${NO_INLINE_STYLE} (no 'unsafe-inline' styles)`, () => {
  it('the three elements and embed.html work, with nothing refused, and the formulas are laid out as with it', async () => {
    const layouts: Record<string, number[][]> = {};
    for (const policy of [POLICY, NO_INLINE_STYLE]) {
      await withServer(policy, async (server) => {
        for (const url of ['/all.html', ...EMBEDS.map((q) => `/embed.html?${q}`)]) {
          const v = await visit(browser, `${server.url}${url}`);
          const c = rounded(await computed(v.page));
          for (const [name, value] of Object.entries(c)) expect(value, `${url}: ${name}`).toEqual(expected[name as keyof typeof expected]);
          await v.page.evaluate(() => document.fonts.ready);
          const layout = await formulaLayout(v.page);
          expect(layout.length, `${url}: formulas are shown`).toBeGreaterThan(10);
          if (policy === POLICY) layouts[url] = layout;
          else expect(layout, `${url}: the formulas' layout`).toEqual(layouts[url]);
          expectClean(v, `${url} under ${policy}`);
        }
      });
    }
  });
});

describe(`the embed in parts (dist/embed-parts/) under ${POLICY}`, () => {
  it('works as the one file does: the three elements, laid out the same (its fonts are files), with nothing refused', async () => {
    await withServer(POLICY, async (server) => {
      const layouts: number[][][] = [];
      for (const url of ['/all.html', '/parts.html']) {
        const v = await visit(browser, `${server.url}${url}`);
        expect(rounded(await computed(v.page)), url).toEqual(expected);
        expect((await rotationOn(v.page)).canvas, `${url}: the 3D view is shown`).toBe(true);
        await v.page.evaluate(() => document.fonts.ready);
        layouts.push(await formulaLayout(v.page));
        expectClean(v, url);
      }
      expect(layouts[1].length).toBeGreaterThan(10);
      expect(layouts[1], 'the formulas as the one-file embed lays them out').toEqual(layouts[0]);
      for (const query of EMBEDS) {
        const v = await visit(browser, `${server.url}/embed-parts/embed.html?${query}`);
        await v.page.waitForFunction(() => document.querySelector('main > *')); // once its element's part is loaded
        const widget = new URLSearchParams(query).get('widget')!;
        expect(rounded(await computed(v.page)), query).toEqual({ [widget]: expected[widget as keyof typeof expected] });
        expectClean(v, `embed-parts/embed.html?${query}`);
      }
    });
  });

  it('a page fetches only the parts its elements use; an element added later is defined when it arrives', async () => {
    await withServer(POLICY, async (server) => {
      const v = await visit(browser, `${server.url}/parts-rotation.html`);
      expect((await rotationOn(v.page)).result).toEqual([0, 1, 0].map((c) => expect.closeTo(c, 12)));
      const fetched = () => v.page.evaluate(() => performance.getEntriesByType('resource').map((r) => new URL(r.name).pathname.split('/').pop()!));
      const before = await fetched();
      expect(before.some((f) => f.startsWith('rotation-element-')), 'the rotation part').toBe(true);
      expect(before.filter((f) => /exercise-element|exercise-set-element|quatlab_exercise_bg|slerp-element|euler-element|hypersphere-element/.test(f)), 'no other element, no exercise module').toEqual([]);
      expect(before.some((f) => f.endsWith('.woff2')), 'the fonts its formulas use').toBe(true);
      // A script adds a slerp: it is defined, shown and works.
      await v.page.evaluate(() => document.body.append(Object.assign(document.createElement('quatlab-slerp'), {})));
      await v.page.waitForFunction(() => (document.querySelector('quatlab-slerp') as HTMLElement & { trace?: unknown } | null)?.trace !== undefined);
      expect((await fetched()).some((f) => f.startsWith('slerp-element-'))).toBe(true);
      // The entry exports the core API and loadElement().
      // (a string, which Vitest leaves as it is: it rewrites import() in functions)
      const api = await v.page.evaluate(`(async () => {
        const m = await import('./embed-parts/quatlab-embed.js');
        await m.loadElement('quatlab-exercise');
        return { q: m.Quaternion.fromAxisAngle([0, 0, 1], Math.PI).toArray('wxyz').map((c) => Math.round(c * 1e9) / 1e9), exercise: customElements.get('quatlab-exercise') !== undefined, bad: await m.loadElement('quatlab-nope').catch((e) => e.code + ': ' + e.message), bigint: await m.loadElement(1n).catch((e) => e.code + ': ' + e.message) };
      })()`);
      expect(api).toEqual({ q: [0, 0, 0, 1], exercise: true, bad: 'INVALID_ARGUMENT: not a quatlab element tag: "quatlab-nope"', bigint: 'INVALID_ARGUMENT: not a quatlab element tag: a bigint' });
      expectClean(v, 'parts-rotation.html');
    });
  });

  it('a part missing from the folder: the console says to keep the folder whole', async () => {
    await withServer(POLICY, async (server) => {
      const v = await visit(browser, `${server.url}/broken-parts.html`);
      await expect.poll(() => v.errors.join('\n')).toMatch(/could not load the part that defines <quatlab-rotation>: keep every file of the embed's folder beside quatlab-embed\.js/);
      // embed.html of that folder says so on the page.
      const e = await visit(browser, `${server.url}/broken-parts/embed.html?widget=rotation`);
      await expect.poll(() => e.page.locator('[role="alert"]').textContent()).toMatch(/could not load the part that defines <quatlab-rotation>/);
    });
  });
});
