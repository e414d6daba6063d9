// The docs site's "Build a widget" page (dist-site/builder.html) in Chromium: every
// registered element can be chosen and gets a field for each attribute custom-elements.json
// lists; a bad value shows the element's own alert beside the form and marks the field; the
// HTML snippet, the iframe code, the link and the page's own address each give back the
// widget as set. (Its SCORM zip runs under scorm-again in scorm.test.ts.)
import { copyFileSync, readFileSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import type { Browser, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { ELEMENT_REGISTRY } from '../../web/src/elements/registry.js';
import { ROOT, axeViolations, cleanUp, launch, page as html, serve, temp, widgetsReady, type Server } from './helpers.js';

const manifest = JSON.parse(readFileSync(path.join(ROOT, 'dist/custom-elements.json'), 'utf8')) as { modules: { declarations: { tagName: string; attributes: { name: string }[] }[] }[] };
const attributesOf = (tag: string) => manifest.modules.flatMap((m) => m.declarations).find((d) => d.tagName === tag)!.attributes.map((a) => a.name);

let browser: Browser;
let site: Server;
let pages: Server;
let dir: string;
beforeAll(async () => {
  dir = temp('quatlab-builder-');
  copyFileSync(path.join(ROOT, 'dist/quatlab-embed-classic.js'), path.join(dir, 'quatlab-embed-classic.js'));
  [browser, site, pages] = await Promise.all([launch(), serve(path.join(ROOT, 'dist-site')), serve(dir)]);
});
afterAll(async () => {
  await browser?.close();
  await site?.close();
  await pages?.close();
  cleanUp();
});

/** The builder page at `query`, its form and preview shown; errors it logs are collected. */
async function openBuilder(query = '', colorScheme: 'light' | 'dark' = 'light'): Promise<{ page: Page; errors: string[] }> {
  const page = await browser.newPage({ colorScheme });
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  await page.goto(`${site.url}/builder.html${query}`);
  await page.waitForSelector('#preview > *');
  await widgetsReady(page);
  return { page, errors };
}

const previewTag = (page: Page) => page.evaluate(() => document.querySelector('#preview > *')!.localName);
const fieldNames = (page: Page) => page.$$eval('#fields [data-attribute]', (els) => els.map((e) => (e as HTMLElement).dataset.attribute));
const invalid = (page: Page) => page.$$eval('#fields [aria-invalid="true"]', (els) => els.map((e) => e.id));

describe('the builder page', () => {
  it('offers every registered element, each with a field per attribute of custom-elements.json, the preview being the element', async () => {
    const { page, errors } = await openBuilder();
    const offered = await page.$$eval('#element option', (os) => os.map((o) => (o as HTMLOptionElement).value));
    expect(offered).toEqual(ELEMENT_REGISTRY.map((e) => e.widget));
    for (const { widget, tag } of ELEMENT_REGISTRY) {
      await page.selectOption('#element', widget);
      expect(await previewTag(page), widget).toBe(tag);
      expect(await fieldNames(page), `${tag}'s fields`).toEqual(attributesOf(tag));
      await widgetsReady(page);
      expect(await page.textContent('#problems'), `${tag} with no attribute set has nothing to say`).toBe('');
    }
    // Enums are selects, hide is a set of checkboxes, booleans are boxes.
    await page.selectOption('#element', 'slerp');
    expect(await page.isDisabled('#scorm-download'), 'a slerp reports no score: no SCORM package').toBe(true);
    expect(await page.textContent('#scorm-note')).toMatch(/reports no score/);
    expect(await page.$$eval('#attr-path option', (os) => os.map((o) => (o as HTMLOptionElement).value))).toEqual(['', 'shortest', 'long']);
    expect(await page.getAttribute('#attr-autoplay', 'type')).toBe('checkbox');
    expect(await page.$$eval('fieldset[data-attribute="hide"] input', (bs) => bs.map((b) => (b as HTMLInputElement).value))).toEqual(['inputs', 'formula', 'legend', 'share']);
    expect(errors).toEqual([]);
    await page.close();
  });

  it("shows a bad value's alert from the element beside the form and marks that field, until the value is good", async () => {
    // Dark: the site check runs axe on the page as loaded in both schemes; here with problems shown.
    const { page, errors } = await openBuilder('?widget=rotation', 'dark');
    await page.fill('#attr-axis', '0 0 0');
    await page.waitForFunction(() => document.getElementById('problems')!.textContent!.includes('axis="0 0 0"'));
    const alert = await page.evaluate(() => document.querySelector('#preview > quatlab-rotation')!.shadowRoot!.querySelector('[role="alert"]')!.textContent!);
    expect(await page.textContent('#problems')).toBe(`The widget says: ${alert}`);
    expect(await invalid(page)).toEqual(['attr-axis']);
    expect(await page.getAttribute('#attr-axis', 'aria-describedby')).toContain('problems');
    await page.fill('#attr-axis', '1 1 1');
    await page.waitForFunction(() => !document.getElementById('problems')!.textContent);
    expect(await invalid(page)).toEqual([]);
    // Two at once on an exercise set, each field marked.
    await page.selectOption('#element', 'exercise-set');
    await page.fill('#attr-count', '25');
    await page.fill('#attr-level', '9');
    await page.waitForFunction(() => /count="25".*level="9"|level="9".*count="25"/.test(document.getElementById('problems')!.textContent!));
    expect((await invalid(page)).sort()).toEqual(['attr-count', 'attr-level']);
    expect(await axeViolations(page), 'axe, with the problems shown and the fields marked').toEqual([]);
    expect(errors, 'switching the widget with a field being edited').toEqual([]);
    await page.close();
  });

  it("refuses a mastery outside 0 to 1 for the SCORM package, saying so and marking the field; an exercise's package is offered", async () => {
    const { page } = await openBuilder('?widget=exercise&type=multiply');
    expect(await page.isDisabled('#scorm-download')).toBe(false);
    await page.fill('#scorm-mastery', '1.5');
    await page.click('#scorm-download');
    expect(await page.textContent('#scorm-status')).toMatch(/^Mastery 1\.5: give a share of the marks from 0 to 1/);
    expect(await page.getAttribute('#scorm-mastery', 'aria-invalid')).toBe('true');
    await page.fill('#scorm-mastery', '0.5');
    const [download] = await Promise.all([page.waitForEvent('download'), page.click('#scorm-download')]);
    expect(download.suggestedFilename()).toBe('quaternion-exercises-scorm-1.2.zip');
    expect(await page.getAttribute('#scorm-mastery', 'aria-invalid')).toBeNull();
    expect(await page.textContent('#scorm-status')).toMatch(/^Downloaded quaternion-exercises-scorm-1\.2\.zip \(\d+ KB\): SCORM 1\.2, "Quaternion exercises", mastery 0\.5\.$/);
    await page.close();
  });

  it('works by keyboard alone: the arrows choose the widget, Tab reaches its fields, typing sets the attribute', async () => {
    const { page } = await openBuilder('?widget=rotation');
    await page.focus('#element');
    await page.keyboard.press('ArrowDown');
    await page.waitForFunction(() => document.querySelector('#preview > *')?.localName === 'quatlab-slerp');
    await page.keyboard.press('Tab');
    expect(await page.evaluate(() => document.activeElement!.id)).toBe('attr-from');
    await page.keyboard.type('0 1 0 0');
    expect(await page.evaluate(() => document.querySelector('#preview > quatlab-slerp')!.getAttribute('from'))).toBe('0 1 0 0');
    await page.close();
  });

  it('gives back the widget as set from the snippet, the iframe code, the link and its own address', async () => {
    const { page, errors } = await openBuilder('?widget=rotation');
    await page.fill('#attr-axis', '1 1 1');
    await page.fill('#attr-angle', '120deg');
    await page.selectOption('#attr-notation', 'scalar-vector');
    await page.check('fieldset[data-attribute="hide"] input[value="legend"]');
    const set = { axis: '1 1 1', angle: '120deg', notation: 'scalar-vector', hide: 'legend' };
    const attributesIn = (code: string, tag: string) => page.evaluate(([code, tag]) => {
      const el = new DOMParser().parseFromString(code, 'text/html').querySelector(tag)!;
      return Object.fromEntries([...el.attributes].map((a) => [a.name, a.value]));
    }, [code, tag] as const);
    const snippet = await page.inputValue('#snippet');
    expect(await attributesIn(snippet, 'quatlab-rotation')).toEqual(set);
    const embed = await page.inputValue('#embed-code');
    const link = await page.inputValue('#permalink');
    expect(await attributesIn(embed, 'iframe')).toMatchObject({ src: link, title: 'quatlab rotation widget' });
    expect(new URL(link).pathname).toBe('/embed.html');
    // Copy link puts the link on the clipboard.
    await page.context().grantPermissions(['clipboard-read', 'clipboard-write'], { origin: site.url });
    await page.click('button[data-copy="permalink"]');
    await page.waitForFunction(() => document.getElementById('copy-status')!.textContent === 'Link copied.');
    expect(await page.evaluate(() => navigator.clipboard.readText())).toBe(link);

    // The snippet on a page of its own, with the script it names beside it.
    writeFileSync(path.join(dir, 'snippet.html'), html(snippet));
    const own = await browser.newPage();
    await own.goto(`${pages.url}/snippet.html`);
    await widgetsReady(own);
    expect(await own.evaluate(() => document.querySelector('quatlab-rotation')!.shadowRoot!.querySelector('[role="alert"]')!.textContent)).toBe('');
    // The link: embed.html shows the element with the same attributes.
    await own.goto(link);
    await widgetsReady(own);
    expect(await own.evaluate(() => Object.fromEntries([...document.querySelector('quatlab-rotation')!.attributes].map((a) => [a.name, a.value])))).toEqual(set);
    await own.close();

    // The page's own address comes back to the same form.
    const again = await openBuilder(new URL(page.url()).search);
    expect(await Promise.all(['axis', 'angle', 'notation'].map((n) => again.page.inputValue(`#attr-${n}`)))).toEqual(['1 1 1', '120deg', 'scalar-vector']);
    expect(await again.page.isChecked('fieldset[data-attribute="hide"] input[value="legend"]')).toBe(true);
    expect(await again.page.inputValue('#snippet')).toBe(snippet);
    expect([...errors, ...again.errors]).toEqual([]);
    await again.page.close();
    await page.close();
  });
});
