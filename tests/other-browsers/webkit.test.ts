// The checks that matter most (checks.ts) in WebKitGTK, Safari's engine: WebKitWebDriver
// driving MiniBrowser under xvfb-run. Classic WebDriver reports no console messages, so
// failures show only through what the checks read (the widgets' results and alerts).
import { launchWebKit } from '../../web/scripts/webkit.mjs';
import { browserChecks } from './checks.js';

browserChecks('WebKitGTK', async () => {
  const session = await launchWebKit();
  return {
    async open(url: string) {
      await session.goto(url);
      return { evaluate: session.evaluate, problems: () => [], close: async () => {} };
    },
    close: () => session.close(),
  };
});
