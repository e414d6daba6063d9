// The checks that matter most (checks.ts) in Firefox ESR: puppeteer-core over WebDriver BiDi,
// headful under xvfb-run (headless Firefox has no WebGL here).
import type { Page } from 'puppeteer-core';
import { launchFirefox } from '../../web/scripts/firefox.mjs';
import { browserChecks, type Tab } from './checks.js';

browserChecks('Firefox ESR', async () => {
  const browser = await launchFirefox();
  return {
    async open(url: string): Promise<Tab> {
      const page: Page = await browser.newPage();
      const problems: string[] = [];
      page.on('console', (m) => m.type() === 'error' && problems.push(`console: ${m.text()}`));
      page.on('pageerror', (e) => problems.push(`uncaught: ${(e as Error).message}`));
      await page.evaluateOnNewDocument(() => {
        document.addEventListener('securitypolicyviolation', (e) => console.error(`CSP: ${e.violatedDirective} ${e.blockedURI}`));
      });
      await page.goto(url);
      return {
        evaluate: (fn, ...args) => page.evaluate(fn as never, ...(args as unknown as never[])) as never,
        problems: () => problems,
        close: () => page.close(),
      };
    },
    close: () => browser.close(),
  };
});
