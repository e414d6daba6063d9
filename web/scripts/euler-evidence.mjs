// @ts-check
// Evidence for <quatlab-euler>, for a person to look at: screenshots of each widget on its
// page (light, dark, 320 px), and the page's console errors.
//   node web/scripts/euler-evidence.mjs [base URL]      (with `npx vite web/site` running)
// Writes test-results/screenshots/euler-<n>-<variant>.png (not committed).
import { chromium } from 'playwright-core';
import { CHROMIUM_ARGS, chromiumPath, screenshotWidgets } from './chromium.mjs';

const [base = 'http://localhost:5173'] = process.argv.slice(2);
const browser = await chromium.launch({ executablePath: chromiumPath(), args: CHROMIUM_ARGS });
await screenshotWidgets(browser, { url: `${base}/euler.html`, selector: 'quatlab-euler, quatlab-exercise', prefix: 'euler', settleMs: 500 });
await browser.close();
