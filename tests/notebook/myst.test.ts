// A MyST page with an {anywidget} directive per element (the notebook widget's module, the
// model as the directive's JSON), built by `myst build --html` with a local site template
// (tests/notebook/myst-template: MyST's usual themes come from api.mystmd.org, unreachable
// here) and opened in Chromium: every element shown, its 3D view drawn, no console error.
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import http from 'node:http';
import type { AddressInfo } from 'node:net';
import path from 'node:path';
import { afterAll, expect, it } from 'vitest';
import { ELEMENT_REGISTRY } from '../../web/src/elements/registry.js';
import { ROOT, browser, newPage, tmpDir } from './jupyter.js';
import { mystTools } from './myst-tools.js';

/** Each element's directive: its attributes as the model's keys. */
const MODELS: Record<string, Record<string, string>> = {
  'quatlab-rotation': { axis: '0 0 1', angle: '90deg', vector: '1 0 0' },
  'quatlab-slerp': { from: '1 0 0 0', to: 'axis 0 0 1 angle 90deg', u: '0.5' },
  'quatlab-exercise': { type: 'multiply', seed: '7' },
  'quatlab-hypersphere': { mode: 'double-cover', angle: '200deg' },
};

const servers: http.Server[] = [];
afterAll(() => servers.forEach((s) => s.close()));

it('builds a MyST page with an {anywidget} per element to HTML, and every widget renders in it', async () => {
  const { myst, models } = mystTools();
  const dir = tmpDir('myst');
  fs.cpSync(path.join(ROOT, 'tests/notebook/myst-template'), path.join(dir, 'template'), { recursive: true });
  fs.copyFileSync(models, path.join(dir, 'template/public/myst-anywidget-models.js'));
  fs.copyFileSync(path.join(ROOT, 'dist/quatlab-widget.js'), path.join(dir, 'quatlab-widget.js'));
  fs.writeFileSync(path.join(dir, 'myst.yml'), 'version: 1\nproject:\n  title: quatlab in MyST\nsite:\n  template: ./template\n');
  const directives = ELEMENT_REGISTRY.map(({ tag, navTitle }) =>
    `## ${navTitle}\n\n:::{anywidget} ./quatlab-widget.js\n${JSON.stringify({ _tag: tag, ...(MODELS[tag] ?? {}) })}\n:::\n`);
  fs.writeFileSync(path.join(dir, 'index.md'), `---\ntitle: Quaternions\n---\n\n${directives.join('\n')}`);
  // No BASE_URL (Vitest sets one, '/', for Vite): the site at the server's root.
  const { BASE_URL: _, ...env } = process.env;
  const build = spawnSync(myst, ['build', '--html'], { cwd: dir, encoding: 'utf8', env: { ...env, CI: 'true' } });
  expect(build.status, build.stdout + build.stderr).toBe(0);

  // The directive's output in the site data: the module and the model, per element.
  const data = JSON.parse(fs.readFileSync(path.join(dir, '_build/site/content/index.json'), 'utf8'));
  const nodes: { esm: string; model: { _tag: string } }[] = [];
  const walk = (n: any) => (n?.type === 'anywidget' ? nodes.push(n) : n?.children?.forEach(walk));
  walk(data.mdast);
  expect(nodes.map((n) => n.model._tag)).toEqual(ELEMENT_REGISTRY.map((e) => e.tag));

  // The built site, served as static files.
  const html = path.join(dir, '_build/html');
  const server = http.createServer((req, res) => {
    let file = path.join(html, decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname));
    if (fs.existsSync(file) && fs.statSync(file).isDirectory()) file = path.join(file, 'index.html');
    if (!file.startsWith(html) || !fs.existsSync(file)) return res.writeHead(404).end();
    const type = file.endsWith('.js') ? 'text/javascript' : file.endsWith('.html') ? 'text/html; charset=utf-8' : 'application/octet-stream';
    res.writeHead(200, { 'content-type': type }).end(fs.readFileSync(file));
  });
  servers.push(server);
  await new Promise<void>((r) => server.listen(0, '127.0.0.1', r));
  const chromium = await browser();
  try {
    const { page, errors } = await newPage(chromium);
    await page.goto(`http://127.0.0.1:${(server.address() as AddressInfo).port}/`);
    const widgets = page.locator('.myst-anywidget > :is(' + ELEMENT_REGISTRY.map((e) => e.tag).join(', ') + ')');
    await expect.poll(() => widgets.count(), { timeout: 60_000 }).toBe(ELEMENT_REGISTRY.length);
    for (let i = 0; i < ELEMENT_REGISTRY.length; i++) {
      const element = widgets.nth(i);
      await element.scrollIntoViewIfNeeded();
      const drawn = () => element.evaluate((e) => {
        const canvas = e.shadowRoot?.querySelector('canvas');
        if (!canvas) return e.shadowRoot?.textContent?.trim() ? Infinity : 0; // no 3D view: its text shown
        const data = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height).data;
        let n = 0;
        for (let k = 3; k < data.length; k += 4) if (data[k] > 0) n++;
        return n;
      });
      await expect.poll(drawn, { timeout: 30_000, message: `${ELEMENT_REGISTRY[i].tag} drawn` }).toBeGreaterThan(500);
    }
    expect(await widgets.nth(0).evaluate((e) => e.getAttribute('angle')), 'the model reached the element').toBe('90deg');
    expect(await page.evaluate(() => (window as any).__webglContexts), 'one WebGL context for the page').toBe(1);
    await widgets.nth(0).evaluate((e) => e.scrollIntoView({ block: 'start' }));
    await page.waitForTimeout(300);
    await page.screenshot({ path: path.join(process.env.QUATLAB_SCREENSHOTS ?? dir, 'myst.png') });
    expect(errors, 'no console error').toEqual([]);
  } finally {
    await chromium.close();
  }
}, 240_000);
