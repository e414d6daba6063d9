// @ts-check
// The one Chromium every browser run here uses (vitest's chromium project, the packaging
// tests, the screenshot and timing scripts). Test tools cannot download browsers, so it is
// an installed one: $CHROMIUM_PATH if set (no silent fallback if it is wrong), else Debian's.
import fs from 'node:fs';

/** Flags that work headless as root in a container; WebGL2 renders through SwiftShader. */
export const CHROMIUM_ARGS = [
  '--no-sandbox',
  '--disable-gpu',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
  '--enable-unsafe-swiftshader',
];

/** The Chromium binary; throws, saying how to get one, when there is none. */
export function chromiumPath() {
  const path = process.env.CHROMIUM_PATH || '/usr/bin/chromium';
  if (fs.existsSync(path)) return path;
  throw new Error(
    `Chromium not found at ${path} (needed by the browser tests and scripts). Install it ` +
      '(Debian/Ubuntu: `apt-get install -y chromium`) or set CHROMIUM_PATH to a Chromium/Chrome binary.',
  );
}

/**
 * The looks the screenshot scripts take each page in: light, dark and a 320 px phone width.
 * @type {{ name: string, colorScheme: 'light' | 'dark', viewport: { width: number, height: number } }[]}
 */
export const SCREENSHOT_VARIANTS = [
  { name: 'light', colorScheme: 'light', viewport: { width: 1100, height: 900 } },
  { name: 'dark', colorScheme: 'dark', viewport: { width: 1100, height: 900 } },
  { name: 'narrow', colorScheme: 'light', viewport: { width: 320, height: 900 } },
];

/** Where the screenshot scripts write (test-results/screenshots/, not committed), made if missing. */
export function screenshotsFolder() {
  const out = new URL('../../test-results/screenshots/', import.meta.url);
  fs.mkdirSync(out, { recursive: true });
  return out;
}
