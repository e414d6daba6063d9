// The built docs site (dist-site/, made by `npm run build`) as readers see it, served from a
// sub-folder as a project site would be: every page at a 320 px phone width and in dark
// mode has no sideways scrolling, no console errors, and fetches nothing from elsewhere.
import { readdirSync } from 'node:fs';
import path from 'node:path';
import type { Browser } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { ROOT, launch, serve, widgetsReady, type Server } from './helpers.js';

const SITE = path.join(ROOT, 'dist-site');
const PAGES = readdirSync(SITE).filter((f) => f.endsWith('.html') && f !== 'embed.html');

let browser: Browser;
let server: Server;
beforeAll(async () => {
  [browser, server] = await Promise.all([launch(), serve(path.dirname(SITE))]);
});
afterAll(async () => {
  await browser?.close();
  await server?.close();
});

describe('the docs site', () => {
  it('has its pages', () => expect(PAGES).toEqual(expect.arrayContaining(['index.html', 'rotation.html', 'slerp.html', 'exercises.html', 'course.html'])));

  // Each page is loaded once, wide and dark, then narrowed to a phone and made light: the
  // narrowing also checks that the widgets follow a resize.
  it('fits 1100 px (dark) and then 320 px (light) on every page, with no console errors and nothing fetched from elsewhere', async () => {
    const context = await browser.newContext({ viewport: { width: 1100, height: 800 }, colorScheme: 'dark' });
    try {
      for (const name of PAGES) {
        const page = await context.newPage();
        const problems: string[] = [];
        page.on('console', (m) => m.type() === 'error' && problems.push(`console: ${m.text()}`));
        page.on('response', (r) => r.status() >= 400 && problems.push(`${r.status()}: ${r.url()}`));
        page.on('pageerror', (e) => problems.push(`uncaught: ${e.message}`));
        page.on('request', (r) => !r.url().startsWith(server.url) && !/^(data|blob):/.test(r.url()) && problems.push(`request: ${r.url()}`));
        await page.goto(`${server.url}/dist-site/${name}`, { waitUntil: 'networkidle' });
        await widgetsReady(page);
        for (const [width, colorScheme] of [[1100, 'dark'], [320, 'light']] as const) {
          await page.setViewportSize({ width, height: 800 });
          await page.emulateMedia({ colorScheme });
          // Two frames: the resize observers run, then layout settles.
          await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
          const overflow = await page.evaluate(() => document.documentElement.scrollWidth - innerWidth);
          expect(overflow, `${name}: sideways overflow at ${width} px (${colorScheme})`).toBeLessThanOrEqual(0);
        }
        expect(problems, name).toEqual([]);
        await page.close();
      }
    } finally {
      await context.close();
    }
  });
});
