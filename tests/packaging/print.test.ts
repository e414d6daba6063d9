// The built docs site printed (print media, and page.pdf as "Save as PDF" makes it): in
// every element the controls are gone (buttons, sliders, switches, share controls, the
// how-to-turn hint) and what is read stays (the derivation, the formula, the given problem,
// the legend, and a still of each 3D view); dark text on white in the dark scheme too; the
// site's navigation is not printed; one rotation widget fits on two A4 pages (it took three).
import { writeFileSync } from 'node:fs';
import path from 'node:path';
import type { Browser, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { ELEMENT_TAGS, type ElementTag } from '../../web/src/elements/registry.js';
import { ROOT, launch, serve, widgetsReady, type Server } from './helpers.js';

const SITE = path.join(ROOT, 'dist-site');
const ONE_ROTATION = 'embed.html?widget=rotation&axis=0+0+1&angle=90deg&vector=1+0+0';

let browser: Browser;
let server: Server;
beforeAll(async () => {
  [browser, server] = await Promise.all([launch(), serve(SITE)]);
});
afterAll(async () => {
  await browser?.close();
  await server?.close();
});

/** The page, loaded, its widgets ready, laid out for print, and its views drawn as before printing. */
async function printed(name: string, colorScheme: 'light' | 'dark' = 'light'): Promise<Page> {
  // The width of an A4 page inside Chromium's default print margins, in CSS pixels.
  const context = await browser.newContext({ colorScheme, viewport: { width: 720, height: 900 } });
  const page = await context.newPage();
  await page.goto(`${server.url}/${name}`, { waitUntil: 'networkidle' });
  await widgetsReady(page);
  await page.emulateMedia({ media: 'print' });
  // What the browser fires before it prints: the renderer draws every view (on screen or not).
  await page.evaluate(() => dispatchEvent(new Event('beforeprint')));
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  return page;
}

/** Number of pages of a PDF: its /Type /Page objects (not /Pages). */
const pdfPages = (pdf: Buffer) => (pdf.toString('latin1').match(/\/Type\s*\/Page(?![a-z])/g) ?? []).length;

interface Printed {
  tag: string;
  /** Controls still rendered, described. */
  controls: string[];
  /** How many of the parts to read are rendered (steps, formula, given, legend). */
  kept: number;
  /** Per canvas: rendered, and how many of its sampled pixels are drawn (not transparent). */
  canvases: { shown: boolean; drawn: number; samples: number }[];
  /** Blocks whose content is wider than they are (cut or spilling over on paper). */
  overflowing: string[];
  color: string;
  background: string;
}

/** What each element keeps on paper (tsc fails on a registered element without its entry). */
const KEPT: Record<ElementTag, string> = {
  'quatlab-rotation': '.steps > li, .legend',
  'quatlab-slerp': '.formula, .legend, .u-value',
  'quatlab-exercise': '.question, .given, .part input',
  // The set prints every one of its exercises (each prints as above, in its own shadow root).
  'quatlab-exercise-set': '.position, .exercises > quatlab-exercise',
  'quatlab-hypersphere': '.readout, .legend, .caption',
  'quatlab-euler': '.readouts, .readings',
};

/** Runs in the page: what each quatlab element prints (`kept`: {@link KEPT}, handed in, as the page cannot import it). */
function whatPrints(kept: Record<string, string>): Printed[] {
  const CONTROLS = 'button:not(.step-title), input[type="range"], input[type="checkbox"], input[type="radio"], select, .share, p.hint';
  const rendered = (e: Element) => e.getClientRects().length > 0 && (e as HTMLElement).offsetWidth > 0;
  return [...document.querySelectorAll<HTMLElement>(Object.keys(kept).join(','))].map((el) => {
    const root = el.shadowRoot!;
    const canvases = [...root.querySelectorAll('canvas')].filter((c) => !c.hidden && !c.closest('[data-body="off"]')).map((c) => {
      const data = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
      let drawn = 0;
      for (let i = 3; i < data.length; i += 4 * 7) if (data[i] > 0) drawn++;
      return { shown: rendered(c), drawn, samples: Math.ceil(data.length / 28) };
    });
    const style = getComputedStyle(el);
    return {
      tag: el.localName,
      controls: [...root.querySelectorAll(CONTROLS)].filter(rendered).map((c) => `${c.localName}.${c.className} "${c.textContent?.trim().slice(0, 20)}"`),
      kept: [...root.querySelectorAll(kept[el.localName])].filter(rendered).length,
      overflowing: [...root.querySelectorAll<HTMLElement>('.steps > li, .steps > li > div, .formula, .formula .row, .formula .general, .katex-display, .given, .readout, .legend')]
        .filter((b) => rendered(b) && b.scrollWidth > b.clientWidth + 1)
        .map((b) => `${b.localName}.${b.className}${b.dataset.step ? `[${b.dataset.step}]` : ''}: ${b.scrollWidth} > ${b.clientWidth}`),
      canvases,
      color: style.color,
      background: style.backgroundColor,
    };
  });
}

describe('printing', () => {
  for (const colorScheme of ['light', 'dark'] as const) {
    it(`the course page (${colorScheme}) prints no controls, and keeps the steps, the formula, the problems and a still of each 3D view, dark on white`, async () => {
      const page = await printed('course.html', colorScheme);
      try {
        const elements = await page.evaluate(whatPrints, KEPT);
        expect(new Set(elements.map((e) => e.tag)), 'one of each kind').toEqual(new Set(ELEMENT_TAGS));
        for (const [i, e] of elements.entries()) {
          const what = `${e.tag} #${i}`;
          expect(e.controls, `${what}: no control printed`).toEqual([]);
          expect(e.kept, `${what}: what is read is printed`).toBeGreaterThan(e.tag === 'quatlab-rotation' ? 4 : 1);
          for (const c of e.canvases) {
            expect(c.shown, `${what}: the 3D view is printed`).toBe(true);
            expect(c.drawn / c.samples, `${what}: … with a picture in it (${c.drawn} of ${c.samples} pixels sampled)`).toBeGreaterThan(0.002);
          }
          expect(e.overflowing, `${what}: nothing wider than its block`).toEqual([]);
          expect(e.color, `${what}: black text`).toBe('rgb(0, 0, 0)');
          expect(e.background, `${what}: on white`).toBe('rgb(255, 255, 255)');
        }
        expect(elements.filter((e) => e.canvases.length).length, 'the 3D views were found').toBeGreaterThanOrEqual(3);
        // The screen keeps every control: the same check without print media finds them.
        await page.emulateMedia({ media: 'screen' });
        const onScreen = await page.evaluate(whatPrints, KEPT);
        expect(onScreen.every((e) => e.controls.length > 0), 'on screen, each element has its controls').toBe(true);
        await page.emulateMedia({ media: 'print' });
        const site = await page.evaluate(() => ({
          nav: [...document.querySelectorAll('.site-nav, header nav')].filter((n) => n.getClientRects().length > 0).length,
          background: getComputedStyle(document.body).backgroundColor,
        }));
        expect(site, "the site's navigation is not printed; the page is white").toEqual({ nav: 0, background: 'rgb(255, 255, 255)' });
        const shot = path.join('/tmp', `quatlab-print-course-${colorScheme}.png`);
        writeFileSync(shot, await page.screenshot({ fullPage: true }));
      } finally {
        await page.context().close();
      }
    });
  }

  it("the lecturer's code samples are not printed on the handouts (exercises, course page) nor beside a widget; the pages about code keep theirs", async () => {
    const shownPre = (page: Page) => page.evaluate(() => [...document.querySelectorAll('pre')].map((p) => ({
      shown: p.getClientRects().length > 0,
      text: (p.textContent ?? '').trim().slice(0, 60),
      beforeWidget: /^quatlab-/.test(p.nextElementSibling?.localName ?? ''),
    })));
    for (const name of ['exercises.html', 'course.html']) {
      const page = await printed(name);
      try {
        const pres = await shownPre(page);
        expect(pres.length, `${name}: has code samples on screen`).toBeGreaterThan(2);
        expect(pres.filter((p) => p.shown).map((p) => p.text), `${name}: no code printed`).toEqual([]);
        await page.emulateMedia({ media: 'screen' });
        expect((await shownPre(page)).every((p) => p.shown), `${name}: on screen, the samples are shown`).toBe(true);
        if (name === 'exercises.html') {
          await page.emulateMedia({ media: 'print' });
          writeFileSync('/tmp/quatlab-print-exercises.png', await page.screenshot({ fullPage: true }));
        }
      } finally {
        await page.context().close();
      }
    }
    const widgets = await printed('slerp.html');
    try {
      const pres = await shownPre(widgets);
      expect(pres.filter((p) => p.beforeWidget).length, 'slerp.html: samples beside widgets').toBeGreaterThan(2);
      expect(pres.filter((p) => p.beforeWidget && p.shown).map((p) => p.text), 'slerp.html: no sample beside a widget printed').toEqual([]);
    } finally {
      await widgets.context().close();
    }
    const code = await printed('conventions.html');
    try {
      const pres = await shownPre(code);
      expect(pres.filter((p) => !p.beforeWidget && p.shown).length, 'conventions.html: its code examples are printed').toBeGreaterThan(4);
    } finally {
      await code.context().close();
    }
  });

  it('one rotation widget with its derivation prints on at most two A4 pages (three before), the steps whole', async () => {
    const page = await printed(ONE_ROTATION);
    try {
      const pdf = await page.pdf({ format: 'A4' });
      writeFileSync('/tmp/quatlab-print-rotation.pdf', pdf);
      const pages = pdfPages(pdf);
      expect(pages, 'A4 pages').toBeGreaterThanOrEqual(1);
      expect(pages, 'A4 pages').toBeLessThanOrEqual(2);
      const steps = await page.evaluate(() =>
        [...document.querySelector('quatlab-rotation')!.shadowRoot!.querySelectorAll('.steps > li')].map((li) => getComputedStyle(li).breakInside));
      expect(steps.length).toBeGreaterThan(8);
      expect(new Set(steps), 'no step split across pages').toEqual(new Set(['avoid']));
      // The form is not printed, so the given values are said in one line; on screen that line is not shown.
      const summary = () =>
        page.evaluate(() => {
          const p = document.querySelector('quatlab-rotation')!.shadowRoot!.querySelector<HTMLElement>('.print-summary')!;
          return { shown: p.getClientRects().length > 0, text: p.textContent };
        });
      expect(await summary()).toEqual({ shown: true, text: 'Rotate v = (1, 0, 0) by θ = 90° about the axis (0, 0, 1).' });
      await page.emulateMedia({ media: 'screen' });
      expect((await summary()).shown, 'not on screen').toBe(false);
    } finally {
      await page.context().close();
    }
  });

  it('the course page prints on far fewer A4 pages than before (18; now 11)', async () => {
    const page = await printed('course.html');
    try {
      const pages = pdfPages(await page.pdf({ format: 'A4' }));
      expect(pages).toBeLessThanOrEqual(12);
    } finally {
      await page.context().close();
    }
  });
});
