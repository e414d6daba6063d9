// @ts-check
// The Firefox the firefox test project drives (tests/other-browsers/): Debian's Firefox ESR, or
// $FIREFOX_PATH. puppeteer-core speaks WebDriver BiDi to it (no geckodriver). Headless
// Firefox gets no WebGL here, so it runs headful: under `xvfb-run` when there is no display
// (run.mjs does that).
// No dependencies at load time: run.mjs imports this before `npm install` has run.
import fs from 'node:fs';

/** The Firefox binary, or null when there is none. */
export function firefoxPath() {
  const path = process.env.FIREFOX_PATH || '/usr/bin/firefox-esr';
  return fs.existsSync(path) ? path : null;
}

/** How to get what the Firefox tests need. */
export const FIREFOX_HINT =
  'Debian/Ubuntu: `apt-get install -y firefox-esr xvfb xauth` (xvfb-run gives Firefox a display, so it has WebGL), ' +
  'or set FIREFOX_PATH to a Firefox binary.';

/** Launches Firefox, headful (WebGL); throws, saying how to get it, when there is none or no display. */
export async function launchFirefox() {
  const executablePath = firefoxPath();
  if (!executablePath) throw new Error(`Firefox not found at ${process.env.FIREFOX_PATH || '/usr/bin/firefox-esr'}. ${FIREFOX_HINT}`);
  if (!process.env.DISPLAY && process.platform === 'linux') {
    throw new Error(`No display for Firefox (headless Firefox has no WebGL here): run under \`xvfb-run -a\`. ${FIREFOX_HINT}`);
  }
  const { default: puppeteer } = await import('puppeteer-core');
  return puppeteer.launch({ browser: 'firefox', executablePath, headless: false });
}
