// Helpers of the packaging tests: pack the repo, make throwaway projects that install the
// tarball the way a user would, serve a folder over HTTP, and check a page in Chromium.
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, statSync, writeFileSync } from 'node:fs';
import http from 'node:http';
import type { AddressInfo } from 'node:net';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { createRequire } from 'node:module';
import { fileURLToPath } from 'node:url';
import { chromium, type Browser, type Page } from 'playwright-core';
import { CHROMIUM_ARGS, chromiumPath } from '../../web/scripts/chromium.mjs';
import type { ElementTag } from '../../web/src/elements/registry.js';

export const ROOT = fileURLToPath(new URL('../../', import.meta.url));

// The known value every page checks: 90° about z takes x to y, through these steps.
export const WIDGET = '<quatlab-rotation axis="0 0 1" angle="90deg" vector="1 0 0"></quatlab-rotation>';
export const STEPS = ['axis', 'half-angle', 'q', 'p', 'conjugate', 'norm-squared', 'inverse', 'qp', 'qpq-inverse', 'result', 'matrix-check'];
export const page = (body: string, head = '') =>
  `<!doctype html>\n<html lang="en"><head><meta charset="utf-8"><title>t</title><link rel="icon" href="data:,">${head}</head><body>${body}</body></html>\n`;
const npm = process.platform === 'win32' ? 'npm.cmd' : 'npm';

// Every temp folder made here, removed by cleanUp() (each holds a node_modules with three.js).
const made: string[] = [];
export const temp = (prefix: string) => {
  const dir = mkdtempSync(path.join(tmpdir(), prefix));
  made.push(dir);
  return dir;
};

/** Removes the temp folders, unless QUATLAB_KEEP_PACKAGING is set (to look at a failure). */
export function cleanUp(): void {
  if (process.env.QUATLAB_KEEP_PACKAGING) return void console.log(`kept: ${made.join(' ')}`);
  for (const dir of made.splice(0)) rmSync(dir, { recursive: true, force: true });
}

/** `npm pack` of the built repo into a fresh temp folder; returns the tarball's path. */
export function pack(): string {
  for (const f of ['dist/index.js', 'dist/elements.js', 'dist/quatlab-embed.js', 'dist/embed.html', 'dist/generated/quatlab_bg.wasm']) {
    if (!existsSync(path.join(ROOT, f))) throw new Error(`${f} is missing: run \`npm run build\` before the packaging tests`);
  }
  const out = temp('quatlab-pack-');
  const json = execFileSync(npm, ['pack', '--json', '--pack-destination', out], { cwd: ROOT, encoding: 'utf8', shell: process.platform === 'win32' });
  const [{ filename }] = JSON.parse(json) as { filename: string }[];
  return path.join(out, filename);
}

/** The files `npm pack` put in the tarball (paths inside the package). */
export function packedFiles(tarball: string): string[] {
  return execFileSync('tar', ['-tzf', tarball], { encoding: 'utf8' })
    .split('\n')
    .filter(Boolean)
    .map((f) => f.replace(/^package\//, ''));
}

/**
 * A throwaway project in the temp folder with `files` written and the tarball installed
 * with `deps`, by `npm install` (with `flags`) as a user would run it (from npm's cache when it can).
 */
export function project(name: string, tarball: string, deps: Record<string, string>, files: Record<string, string>, flags: string[] = []): string {
  const dir = temp(`quatlab-${name}-`);
  const pkg = { name: `quatlab-test-${name}`, private: true, type: 'module', dependencies: { quatlab: `file:${tarball}`, ...deps } };
  writeFileSync(path.join(dir, 'package.json'), JSON.stringify(pkg, null, 2));
  for (const [file, text] of Object.entries(files)) {
    mkdirSync(path.dirname(path.join(dir, file)), { recursive: true });
    writeFileSync(path.join(dir, file), text);
  }
  execFileSync(npm, ['install', '--prefer-offline', '--no-audit', '--no-fund', '--ignore-scripts', '--loglevel=error', ...flags], {
    cwd: dir,
    stdio: ['ignore', 'pipe', 'pipe'],
    timeout: 120_000, // a stuck install fails the test instead of hanging it
    shell: process.platform === 'win32',
  });
  return dir;
}

const TYPES: Record<string, string> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.wasm': 'application/wasm',
  '.json': 'application/json',
  '.woff2': 'font/woff2',
  '.svg': 'image/svg+xml',
};

export interface Server { url: string; close(): Promise<void> }

/** Serves `dir` on 127.0.0.1 with `headers` added to every response. */
export async function serve(dir: string, headers: Record<string, string> = {}): Promise<Server> {
  const server = http.createServer((req, res) => {
    const pathname = decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname);
    let file = path.join(dir, pathname);
    if (!file.startsWith(dir)) return void res.writeHead(403).end();
    if (existsSync(file) && statSync(file).isDirectory()) file = path.join(file, 'index.html');
    if (!existsSync(file)) return void res.writeHead(404).end('not found');
    res.writeHead(200, { 'content-type': TYPES[path.extname(file)] ?? 'application/octet-stream', ...headers });
    res.end(readFileSync(file));
  });
  await new Promise<void>((resolve) => server.listen(0, '127.0.0.1', resolve));
  const { port } = server.address() as AddressInfo;
  return { url: `http://127.0.0.1:${port}`, close: () => new Promise((resolve) => server.close(() => resolve())) };
}

/** The installed Chromium (web/scripts/chromium.mjs), headless. */
export function launch(): Promise<Browser> {
  return chromium.launch({ executablePath: chromiumPath(), headless: true, args: CHROMIUM_ARGS });
}

/** What a page did: console errors, uncaught errors, CSP violations, requests to other origins. */
export interface Visit { page: Page; errors: string[]; foreignRequests: string[]; violations: string[] }

export async function visit(browser: Browser, url: string): Promise<Visit> {
  const page = await browser.newPage();
  const origin = new URL(url).origin;
  const visit: Visit = { page, errors: [], foreignRequests: [], violations: [] };
  page.on('console', (m) => { if (m.type() === 'error') visit.errors.push(m.text()); });
  page.on('pageerror', (e) => visit.errors.push(`uncaught: ${e.message}`));
  page.on('request', (r) => {
    const u = new URL(r.url());
    // data: and blob: URLs are the page's own bytes (the inlined .wasm), not requests.
    if (u.protocol !== 'data:' && u.protocol !== 'blob:' && u.origin !== origin) visit.foreignRequests.push(r.url());
  });
  await page.exposeFunction('__quatlabViolation', (v: string) => visit.violations.push(v));
  await page.addInitScript(() => {
    document.addEventListener('securitypolicyviolation', (e) =>
      (window as unknown as { __quatlabViolation(v: string): void }).__quatlabViolation(`${e.violatedDirective} ${e.blockedURI}`));
  });
  await page.goto(url);
  return visit;
}

/** What a `<quatlab-rotation>` shows once it has rendered. */
export interface ShownRotation { steps: string[]; result: number[]; alert: string; canvas: boolean }

/**
 * Runs in the page: what its `<quatlab-rotation>` number `i` shows (the step ids, the result
 * it computed, the alert text, whether the 3D view is shown), or undefined before it renders.
 */
export function shownRotation(i: number): ShownRotation | undefined {
  const el = document.querySelectorAll('quatlab-rotation')[i] as (HTMLElement & { derivation?: { result: number[] } }) | undefined;
  const steps = el?.shadowRoot?.querySelectorAll('[data-step]');
  if (!el?.derivation || !steps?.length) return undefined;
  return {
    steps: [...steps].map((s) => (s as HTMLElement).dataset.step!),
    result: [...el.derivation.result],
    alert: el.shadowRoot!.querySelector('[role="alert"]')?.textContent ?? '',
    canvas: !!el.shadowRoot!.querySelector('canvas:not([hidden])'),
  };
}

/** Waits for the page's `<quatlab-rotation>` number `index` to render; what it shows. */
export async function rotationOn(page: Page, index = 0): Promise<ShownRotation> {
  const handle = await page.waitForFunction(shownRotation, index, { timeout: 20_000 });
  return (await handle.jsonValue()) as ShownRotation;
}

export const round = (v: number[]) => v.map((c) => Math.round(c * 1e9) / 1e9 + 0);

/** The WCAG 2.1 A and AA rules of axe-core (pinned in package.json). */
export const AXE_TAGS = ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa'];
export const AXE_SOURCE = readFileSync(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8');

/** What `axe.run` runs in the page: each violation as "rule-id: target (summary)". */
export const AXE_RUN = `(async () => {
  const { violations } = await axe.run(document, { runOnly: { type: 'tag', values: ${JSON.stringify(AXE_TAGS)} }, resultTypes: ['violations'] });
  return violations.flatMap((v) => v.nodes.map((n) => v.id + ': ' + JSON.stringify(n.target) + ' (' + n.failureSummary.replace(/\\s+/g, ' ') + ')'));
})()`;

/** axe-core's WCAG 2.1 AA violations on the page as it is now (shadow roots included). */
export async function axeViolations(page: Page): Promise<string[]> {
  await page.addScriptTag({ content: AXE_SOURCE });
  return page.evaluate(AXE_RUN) as Promise<string[]>;
}

/** The property each element fills once it has computed (tsc fails on a registered element without one). */
const READY: Record<ElementTag, string> = {
  'quatlab-rotation': 'derivation',
  'quatlab-slerp': 'trace',
  'quatlab-exercise': 'exercise',
  'quatlab-exercise-set': 'result',
  'quatlab-hypersphere': 'points',
  'quatlab-euler': 'snippets',
};

/** Waits until every quatlab element on the page has computed (or shows its alert). */
export async function widgetsReady(page: Page): Promise<void> {
  await page.waitForFunction((ready) =>
    [...document.querySelectorAll(Object.keys(ready).join(', '))].every((e) =>
      (e as unknown as Record<string, unknown>)[ready[e.localName as ElementTag]] ?? e.shadowRoot?.querySelector('[role="alert"]')?.textContent), READY, { timeout: 60_000 });
}
