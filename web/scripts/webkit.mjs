// @ts-check
// WebKitGTK (the engine of Safari, as Debian ships it) for the webkit test project
// (tests/other-browsers/): WebKitWebDriver drives MiniBrowser over classic WebDriver, spoken
// here with fetch (no client library). MiniBrowser has no headless mode: it needs a display
// (run.mjs gives it xvfb-run). `--automation` is required, or the session never starts.
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import net from 'node:net';

const DRIVER = process.env.WEBKIT_WEBDRIVER_PATH || '/usr/bin/WebKitWebDriver';
const BROWSER = process.env.WEBKIT_BROWSER_PATH || '/usr/lib/x86_64-linux-gnu/webkit2gtk-4.1/MiniBrowser';

export const WEBKIT_HINT = 'Debian/Ubuntu: `apt-get install -y webkit2gtk-driver xvfb xauth` (WebKitWebDriver and MiniBrowser), ' +
  'or set WEBKIT_WEBDRIVER_PATH and WEBKIT_BROWSER_PATH.';

/** Whether WebKitWebDriver and MiniBrowser are installed. */
export function webkitInstalled() {
  return fs.existsSync(DRIVER) && fs.existsSync(BROWSER);
}

const freePort = () => new Promise((resolve, reject) => {
  const server = net.createServer().listen(0, '127.0.0.1', () => {
    const { port } = server.address();
    server.close(() => resolve(port));
  }).on('error', reject);
});

/**
 * Starts WebKitWebDriver and a MiniBrowser session. Returns `{ goto(url), evaluate(fn, ...args), close() }`:
 * `evaluate` runs `fn` in the page (a promise it returns is awaited) and gives its JSON value.
 */
export async function launchWebKit() {
  if (!webkitInstalled()) throw new Error(`WebKitGTK not found (${DRIVER}, ${BROWSER}). ${WEBKIT_HINT}`);
  if (!process.env.DISPLAY) throw new Error(`No display for MiniBrowser: run under \`xvfb-run -a\`. ${WEBKIT_HINT}`);
  const port = await freePort();
  const driver = spawn(DRIVER, [`--port=${port}`], { stdio: 'ignore' });
  const base = `http://127.0.0.1:${port}`;
  const call = async (method, path, body) => {
    const response = await fetch(`${base}${path}`, { method, headers: { 'content-type': 'application/json' }, body: body && JSON.stringify(body) });
    const { value } = await response.json();
    if (!response.ok) throw new Error(`WebDriver ${method} ${path}: ${value?.error}: ${value?.message}`);
    return value;
  };
  // The driver listens a moment after it starts.
  for (let tries = 0; ; tries++) {
    try {
      await call('GET', '/status');
      break;
    } catch (error) {
      if (tries > 100) throw error;
      await new Promise((r) => setTimeout(r, 100));
    }
  }
  const { sessionId } = await call('POST', '/session', {
    capabilities: { alwaysMatch: { browserName: 'MiniBrowser', 'webkitgtk:browserOptions': { binary: BROWSER, args: ['--automation'] } } },
  });
  const session = `/session/${sessionId}`;
  return {
    goto: (url) => call('POST', `${session}/url`, { url }),
    evaluate: (fn, ...args) => call('POST', `${session}/execute/sync`, { script: `return (${fn}).apply(null, arguments)`, args }),
    async close() {
      await call('DELETE', session).catch(() => {});
      driver.kill();
    },
  };
}
