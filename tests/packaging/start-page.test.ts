// The built docs site's Get started page (dist-site/start.html) as a lecturer reads it: the
// course kit is a download that the site serves, and steps 2 and 3 follow each other (the
// live widget, ~2,000 px tall, comes after the steps, not between them).
import path from 'node:path';
import type { Browser } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { ROOT, launch, serve, type Server } from './helpers.js';

let browser: Browser;
let server: Server;
beforeAll(async () => {
  [browser, server] = await Promise.all([launch(), serve(path.join(ROOT, 'dist-site'))]);
});
afterAll(async () => {
  await browser?.close();
  await server?.close();
});

describe('Get started', () => {
  it('offers the course kit, a zip the site serves', async () => {
    const page = await browser.newPage();
    try {
      await page.goto(`${server.url}/start.html`);
      const href = await page.locator('a[download]', { hasText: 'Download the course kit' }).getAttribute('href');
      expect(href).toBe('./quatlab-course-kit.zip');
      const response = await page.request.get(new URL(href!, page.url()).href);
      expect(response.status()).toBe(200);
      expect((await response.body()).subarray(0, 4).toString('latin1'), 'a zip file').toBe('PK\x03\x04');
    } finally {
      await page.close();
    }
  });

  for (const width of [320, 1100]) {
    it(`puts step 3 right after step 2's sample at ${width} px, and the live widget after the steps`, async () => {
      const page = await browser.newPage({ viewport: { width, height: 800 } });
      try {
        await page.goto(`${server.url}/start.html`);
        const [sampleBottom, step3Top, widgetTop] = await page.evaluate(() => {
          const section = document.querySelector('section[aria-labelledby="authors"]')!;
          const step3 = section.querySelector('ol[start="3"]')!;
          const sample = step3.previousElementSibling!;
          return [sample.getBoundingClientRect().bottom, step3.getBoundingClientRect().top, section.querySelector('quatlab-rotation')!.getBoundingClientRect().top];
        });
        expect(step3Top - sampleBottom, 'the gap between step 2 and step 3, in px').toBeLessThan(100);
        expect(widgetTop, 'the live widget comes after step 3').toBeGreaterThan(step3Top);
      } finally {
        await page.close();
      }
    });
  }
});
