// The course kit (dist-site/quatlab-course-kit.zip, made by `npm run build`) as a lecturer
// gets it: unpacked into a folder and its template page double-clicked, i.e. opened from
// file:// in Chromium. The page computes (a module script would be refused there), shows no
// console error, hides the fallback text inside each tag once the widget starts (and shows
// it with JavaScript off), and its progress line counts an exercise solved on a visit before.
import { mkdirSync, mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { unzipSync } from 'fflate';
import type { Browser, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { ROOT, launch, rotationOn, round, serve, visit } from './helpers.js';

const FOLDER = 'quatlab-course-kit';
const TAGS = ['quatlab-rotation', 'quatlab-slerp', 'quatlab-exercise'];

let browser: Browser;
let dir: string;
let kit: string;
let files: string[];
beforeAll(async () => {
  const zip = unzipSync(readFileSync(path.join(ROOT, 'dist-site/quatlab-course-kit.zip')));
  files = Object.keys(zip).sort();
  dir = mkdtempSync(path.join(tmpdir(), 'quatlab-kit-'));
  for (const [name, bytes] of Object.entries(zip)) {
    mkdirSync(path.dirname(path.join(dir, name)), { recursive: true });
    writeFileSync(path.join(dir, name), bytes);
  }
  kit = path.join(dir, FOLDER);
  browser = await launch();
});
afterAll(async () => {
  await browser?.close();
  rmSync(dir, { recursive: true, force: true });
});

const url = (file: string) => pathToFileURL(path.join(kit, file)).href;

/** Whether the text inside `tag` (its light DOM) is laid out on the page: shown to the reader. */
const fallbackShown = (page: Page, tag: string) =>
  page.evaluate((t) => {
    const range = document.createRange();
    range.selectNodeContents(document.querySelector(t)!);
    return range.getClientRects().length > 0;
  }, tag);

/** Waits until every widget on the page has computed, or shows an alert. */
const widgetsReady = (page: Page) =>
  page.waitForFunction(() =>
    [...document.querySelectorAll('quatlab-rotation, quatlab-slerp, quatlab-exercise')].every((e) => {
      const el = e as unknown as { derivation?: unknown; trace?: unknown; exercise?: unknown };
      return el.derivation ?? el.trace ?? el.exercise;
    }), null, { timeout: 20_000 });

describe('the course kit', () => {
  it('holds the classic and module bundles, embed.html with its script, the embed in parts, the template, its SCORM package and the how-to', () => {
    const parts = readdirSync(path.join(ROOT, 'dist/embed-parts')).filter((f) => !f.endsWith('.map')).map((f) => `embed-parts/${f}`);
    expect(parts).toContain('embed-parts/quatlab-embed.js');
    expect(files).toEqual(['HOW-TO.txt', 'course-page-scorm.zip', 'course-page.html', 'embed-page.js', 'embed.html', 'quatlab-embed-classic.js', 'quatlab-embed.js', ...parts].map((f) => `${FOLDER}/${f}`).sort());
    for (const f of ['quatlab-embed-classic.js', 'quatlab-embed.js', 'embed.html', 'embed-page.js', ...parts]) {
      expect(readFileSync(path.join(kit, f)).equals(readFileSync(path.join(ROOT, 'dist', f))), `${f} is dist/${f}`).toBe(true);
    }
    // A classic script is decoded in the page's encoding: only ASCII reads the same in all of them.
    const nonAscii = readFileSync(path.join(kit, 'quatlab-embed-classic.js')).findIndex((b) => b > 0x7f);
    expect(nonAscii, 'the classic bundle is all ASCII').toBe(-1);
  });

  it('has a complete template: doctype, the charset first, the classic script, one widget of each kind with fallback text', () => {
    const page = readFileSync(path.join(kit, 'course-page.html'), 'utf8');
    expect(page.startsWith('<!doctype html>'), 'a doctype').toBe(true);
    expect(/<head>\s*(<!--[^]*?-->\s*)?<meta charset="utf-8" \/>/.test(page), 'the charset is the first element of the head').toBe(true);
    expect(page, 'a classic script, which file: pages may load').toContain('<script src="quatlab-embed-classic.js"></script>');
    expect(page).not.toContain('<script type="module"');
    for (const tag of TAGS) {
      const inside = [...page.matchAll(new RegExp(`<${tag}[^>]*>([^]*?)</${tag}>`, 'g'))].map((m) => m[1].trim());
      expect(inside.length, `one <${tag}>`).toBe(1);
      expect(inside[0], `<${tag}> has fallback text`).toMatch(/^This widget needs JavaScript; /);
    }
    expect(page, 'the progress snippet the course page prints').toContain(readFileSync(path.join(ROOT, 'web/site/progress.js'), 'utf8').split('\n')[2]);
  });

  it('opened from file:// computes the derivation, the slerp and the exercise with no console error, and hides the fallback text', async () => {
    const v = await visit(browser, url('course-page.html'));
    try {
      const rotation = await rotationOn(v.page);
      expect(rotation.alert, 'no inline error').toBe('');
      expect(rotation.steps.length, 'the derivation steps').toBeGreaterThan(5);
      expect(round(rotation.result), 'x turned 90° about z is y').toEqual([0, 1, 0]);
      await widgetsReady(v.page);
      for (const tag of TAGS) expect(await fallbackShown(v.page, tag), `<${tag}> hides its fallback text`).toBe(false);
      expect(await v.page.textContent('#progress')).toBe('0 of 1');
      // A link to a page on this computer would open nowhere else: said, not copied.
      await v.page.locator('quatlab-rotation button', { hasText: 'Copy embed code' }).click();
      await expect.poll(() => v.page.locator('quatlab-rotation .share-status').textContent()).toContain('This page is opened from a file on this computer');
      expect(v.errors, 'no console errors').toEqual([]);
      expect(v.foreignRequests, 'nothing loaded from elsewhere').toEqual([]);
    } finally {
      await v.page.close();
    }
  });

  it('on a server, the template with the how-to\'s line for the embed in parts works the same', async () => {
    const howTo = readFileSync(path.join(kit, 'HOW-TO.txt'), 'utf8');
    const line = /<script type="module" src="embed-parts\/quatlab-embed\.js"><\/script>/.exec(howTo)?.[0];
    expect(line, 'the how-to gives the line').toBeDefined();
    const page = readFileSync(path.join(kit, 'course-page.html'), 'utf8');
    writeFileSync(path.join(kit, 'course-page-parts.html'), page.replace('<script src="quatlab-embed-classic.js"></script>', line!));
    writeFileSync(path.join(kit, 'favicon.ico'), ''); // the site's icon, which a browser asks a server for
    const server = await serve(kit);
    const v = await visit(browser, `${server.url}/course-page-parts.html`);
    try {
      expect(round((await rotationOn(v.page)).result), 'x turned 90° about z is y').toEqual([0, 1, 0]);
      await widgetsReady(v.page);
      for (const tag of TAGS) expect(await fallbackShown(v.page, tag), `<${tag}> hides its fallback text`).toBe(false);
      expect(v.errors, 'no console errors').toEqual([]);
      expect(v.foreignRequests, 'nothing loaded from elsewhere').toEqual([]);
    } finally {
      await v.page.close();
      await server.close();
    }
  });

  it('shows the fallback text where JavaScript is off', async () => {
    const context = await browser.newContext({ javaScriptEnabled: false });
    try {
      const page = await context.newPage();
      await page.goto(url('course-page.html'));
      for (const tag of TAGS) expect(await fallbackShown(page, tag), `<${tag}>'s fallback text is shown`).toBe(true);
      expect(await page.textContent('quatlab-rotation')).toContain('This widget needs JavaScript');
    } finally {
      await context.close();
    }
  });

  it("counts an exercise solved on an earlier visit in the progress line (the snippet as the course page prints it)", async () => {
    const context = await browser.newContext();
    try {
      const page = await context.newPage();
      await page.goto(url('course-page.html'));
      await widgetsReady(page);
      const solution = await page.evaluate(() => (document.querySelector('quatlab-exercise') as unknown as { exercise: { parts: { solution: number[] }[] } }).exercise.parts[0].solution);
      const input = page.locator('quatlab-exercise input[type="text"]').first();
      await input.fill(`(${solution.join(', ')})`);
      await page.locator('quatlab-exercise button[part="check"]').click();
      await expect.poll(() => page.textContent('#progress'), { message: 'solved in this visit' }).toBe('1 of 1');
      await page.reload();
      await widgetsReady(page);
      expect(await page.textContent('#progress'), 'solved before, after a reload').toBe('1 of 1');
    } finally {
      await context.close();
    }
  });

  it('a page saved without <meta charset> misreads angle="45°" and the widget says so; angle="45deg" survives', async () => {
    // The bytes of a UTF-8 file that does not say so: the browser reads them as windows-1252.
    const page = (angle: string) => `<!doctype html>\n<title>no charset</title>\n<script src="quatlab-embed-classic.js"></script>\n` +
      `<quatlab-rotation axis="0 0 1" angle="${angle}" vector="1 0 0"></quatlab-rotation>\n`;
    writeFileSync(path.join(kit, 'no-charset-degree-sign.html'), page('45°'));
    writeFileSync(path.join(kit, 'no-charset-deg.html'), page('45deg'));
    const misread = await visit(browser, url('no-charset-degree-sign.html'));
    const letters = await visit(browser, url('no-charset-deg.html'));
    try {
      expect(await misread.page.evaluate(() => document.characterSet), 'read as windows-1252').toBe('windows-1252');
      // The widget reports the attribute it could not read and derives nothing (no default 90° as if the page's).
      const bad = (await (
        await misread.page.waitForFunction(() => {
          const el = document.querySelector('quatlab-rotation') as (HTMLElement & { derivation?: unknown }) | null;
          const alert = el?.shadowRoot?.querySelector('[role="alert"]')?.textContent ?? '';
          const refused = el?.shadowRoot?.querySelector<HTMLElement>('.refused');
          return alert && refused && !refused.hidden ? { alert, derivation: el!.derivation === undefined ? 'none' : 'some', steps: getComputedStyle(el!.shadowRoot!.querySelector('.derivation')!).display } : undefined;
        }, undefined, { timeout: 20_000 })
      ).jsonValue()) as { alert: string; derivation: string; steps: string };
      expect(await misread.page.evaluate(() => document.querySelector('quatlab-rotation')!.getAttribute('angle')), 'the attribute as the browser read it').toBe('45Â°');
      // (What it says is the student messages' to word: that the page's encoding is probably missing.)
      expect(bad.alert, 'the widget reports the attribute it could not read').toContain('angle');
      expect(bad.derivation, 'and derives nothing from a default').toBe('none');
      expect(bad.steps, 'no steps shown').toBe('none');
      const good = await rotationOn(letters.page);
      expect(good.alert).toBe('');
      expect(round(good.result), '45deg is read without a charset').toEqual(round([Math.SQRT1_2, Math.SQRT1_2, 0]));
      expect([...misread.errors, ...letters.errors], 'no console errors').toEqual([]);
    } finally {
      await misread.page.close();
      await letters.page.close();
    }
  });
});
