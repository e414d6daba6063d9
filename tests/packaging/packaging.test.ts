// Packaging: `npm pack` the built repo, install the tarball into throwaway projects as a
// user would (a Vite app, a webpack 5 app, a Node script, a plain HTML page), build them
// and run them: in Node for the script, in headless Chromium for the pages. A strict-CSP
// page must still work (the README's default-src policy: tests/packaging/csp.test.ts), and no
// page may request anything from another origin.
import { execFileSync } from 'node:child_process';
import { existsSync, readFileSync, readdirSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import type { Browser } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { ELEMENT_TAGS } from '../../web/src/elements/registry.js';
import { ROOT, STEPS, WIDGET, cleanUp, launch, pack, packedFiles, page, project, rotationOn, round, serve, visit, widgetsReady, type Visit } from './helpers.js';


// The site's "Get started" page shows the install command and the bundler code: the Vite and
// webpack apps below are made of exactly those samples.
const unescape = (s: string) => s.replace(/&lt;/g, '<').replace(/&gt;/g, '>').replace(/&quot;/g, '"').replace(/&amp;/g, '&');
const start = readFileSync(path.join(ROOT, 'web/site/start.html'), 'utf8');
const sample = (attrs: string) => {
  const m = new RegExp(`<pre><code ${attrs}>([\\s\\S]*?)</code></pre>`).exec(start);
  if (!m) throw new Error(`web/site/start.html has no <pre><code ${attrs}> sample`);
  return unescape(m[1]);
};
const BUNDLER_SAMPLE = sample('class="language-js" data-sample="bundler"');
const INSTALL = sample('class="language-sh"').trim().split(/\s+/);

// After the sample: is what the element hands out the app's own Quaternion class (one core)?
const SAME_CORE = `\nwindow.sameCore = () => document.querySelector('quatlab-rotation').quaternion instanceof Quaternion;\n`;
// Every other element on the bundler apps' page, beside the sample's rotation: each must draw
// through the app's one core (a core module bundled again into dist/elements.js once made the
// hypersphere's view throw NOT_INITIALIZED: that copy was never given the app's init()).
const OTHER_ELEMENTS = ELEMENT_TAGS.filter((t) => t !== 'quatlab-rotation').map((t) => `<${t}${t === 'quatlab-exercise' ? ' type="multiply" seed="7"' : t === 'quatlab-exercise-set' ? ' count="3" seed="7"' : ''}></${t}>`).join('\n');

let tarball: string;
let browser: Browser;

beforeAll(async () => {
  tarball = pack();
  browser = await launch();
});
afterAll(async () => {
  await browser?.close();
  cleanUp();
});

/** The page's first widget rendered every step and x → y, with nothing going wrong. */
async function expectWidget(v: Visit, what: string): Promise<void> {
  const shown = await rotationOn(v.page).catch((error: Error) => {
    throw new Error(`${what}: the widget did not render (${error.message}); console errors: ${JSON.stringify(v.errors)}; CSP: ${JSON.stringify(v.violations)}`);
  });
  expect(shown.steps, `${what}: the derivation's steps`).toEqual(expect.arrayContaining(STEPS));
  expect(round(shown.result), `${what}: r for 90° about z, v = x`).toEqual([0, 1, 0]);
  expect(shown.alert, `${what}: no inline error`).toBe('');
  expect(shown.canvas, `${what}: the 3D view is shown (WebGL available)`).toBe(true);
  expect(v.errors, `${what}: console errors`).toEqual([]);
  expect(v.violations, `${what}: CSP violations`).toEqual([]);
  expect(v.foreignRequests, `${what}: requests to other origins`).toEqual([]);
}

/** A production webpack 5 build of `entry` in `dir` into `outDir`/main.js; fails on any error. */
async function webpackBuild(dir: string, entry: string, outDir: string, { minimize = true } = {}): Promise<import('webpack').Stats> {
  const { default: webpack } = await import('webpack');
  const stats = await new Promise<import('webpack').Stats>((resolve, reject) =>
    webpack({
      mode: 'production',
      optimization: { minimize },
      context: dir,
      entry,
      output: { path: path.join(dir, outDir), filename: 'main.js' },
      performance: { hints: false },
    }, (error, result) => (error ? reject(error) : resolve(result!))),
  );
  expect(stats.hasErrors(), stats.toString('errors-only')).toBe(false);
  return stats;
}

function filesBelow(dir: string): string[] {
  return readdirSync(dir, { recursive: true, withFileTypes: true }).filter((d) => d.isFile()).map((d) => path.join(d.parentPath, d.name));
}

describe('the npm package', () => {
  it('holds the built entries, the .wasm, the embed page and the license, and nothing from the source tree', () => {
    const files = packedFiles(tarball);
    for (const f of ['package.json', 'LICENSE', 'README.md', 'dist/index.js', 'dist/index.d.ts', 'dist/elements.js', 'dist/elements.d.ts',
      'dist/quatlab-embed.js', 'dist/embed.html', 'dist/embed-page.js', 'dist/generated/quatlab_bg.wasm', 'dist/generated/quatlab_simd_bg.wasm',
      'dist/generated/quatlab_text_bg.wasm', 'dist/generated/quatlab_text.js', 'dist/generated/quatlab_exercise_bg.wasm', 'dist/generated/quatlab_exercise.js',
      'dist/custom-elements.json', 'dist/embed-parts/quatlab-embed.js', 'dist/embed-parts/embed.html', 'dist/embed-parts/embed-page.js', 'dist/embed-parts/KaTeX_Main-Regular.woff2']) {
      expect(files, `the tarball has ${f}`).toContain(f);
    }
    expect(files.filter((f) => !f.startsWith('dist/') && !['package.json', 'LICENSE', 'README.md'].includes(f)), 'only dist/ and the metadata').toEqual([]);
    expect(files.filter((f) => f.endsWith('.map')), 'no source maps (they point at sources not shipped)').toEqual([]);
  });

  it('works in Node (core only, installed with --omit=peer: no three.js or KaTeX), with its types', () => {
    const dir = project('node', tarball, {}, {
      'main.mjs': `import { init, Quaternion, buildInfo } from 'quatlab';
await init();
const r = Quaternion.fromAxisAngle([0, 0, 1], 90, 'deg').rotate([1, 0, 0]);
console.log(JSON.stringify({ r: r.map((c) => +c.toFixed(12) + 0), simd: buildInfo().simd }));`,
      // The .wasm as a package asset (quatlab/wasm/*), given to init explicitly.
      'asset.mjs': `import { readFile } from 'node:fs/promises';
import { init, Quaternion, buildInfo } from 'quatlab';
await init({ wasm: await readFile(new URL(import.meta.resolve('quatlab/wasm/quatlab_bg.wasm'))), simd: false });
console.log(JSON.stringify({ r: Quaternion.fromWXYZ(0, 1, 0, 0).rotate([0, 1, 0]).map((c) => +c.toFixed(12) + 0), simd: buildInfo().simd }));`,
      // Every asset entry of the exports map resolves to a shipped file.
      'exports.mjs': `import { existsSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
const at = (spec) => fileURLToPath(import.meta.resolve(spec));
const files = ['quatlab/embed.html', 'quatlab/embed', 'quatlab/elements', 'quatlab/scorm', 'quatlab/wasm/quatlab_bg.wasm', 'quatlab/wasm/quatlab_simd_bg.wasm', 'quatlab/custom-elements.json'];
const tags = JSON.parse(readFileSync(at('quatlab/custom-elements.json'), 'utf8')).modules.map((m) => m.declarations[0].tagName);
console.log(JSON.stringify({ missing: files.filter((f) => !existsSync(at(f))), tags }));`,
      'typed.ts': `import { Quaternion, type Vec3, QuatError } from 'quatlab';
import type { QuatlabRotation } from 'quatlab/elements';
import { embedUrl } from 'quatlab/embed';
import { buildScormPackage } from 'quatlab/scorm';
export const zip: Uint8Array = buildScormPackage({ page: '<quatlab-exercise></quatlab-exercise>', files: {}, version: '1.2' });
export const v: Vec3 = Quaternion.identity().rotate([1, 2, 3]);
export const code: string = new QuatError('PARSE', 'x').code;
export type El = QuatlabRotation['derivation'];
export const url: string = embedUrl('quatlab-rotation', {}, 'https://example.org/embed.html');
// @ts-expect-error: fromAxisAngle needs an axis and an angle
Quaternion.fromAxisAngle([0, 0, 1]);`,
      'tsconfig.json': JSON.stringify({ compilerOptions: { module: 'nodenext', moduleResolution: 'nodenext', target: 'es2022', strict: true, noEmit: true, skipLibCheck: true, lib: ['es2022', 'dom'], types: [] }, files: ['typed.ts'] }),
    }, ['--omit=peer']);
    for (const name of ['three', 'katex']) expect(existsSync(path.join(dir, 'node_modules', name)), `${name} is not installed`).toBe(false);
    const run = (file: string) => JSON.parse(execFileSync(process.execPath, [file], { cwd: dir, encoding: 'utf8' }));
    expect(run('main.mjs'), 'default init (reads the .wasm beside the module)').toEqual({ r: [0, 1, 0], simd: true });
    expect(run('asset.mjs'), 'init with quatlab/wasm/quatlab_bg.wasm: 180° about x takes y to −y').toEqual({ r: [0, -1, 0], simd: false });
    expect(run('exports.mjs'), 'the exports map').toEqual({ missing: [], tags: ELEMENT_TAGS });
    // The package's types resolve through its exports map (tsc exits non-zero on any error).
    execFileSync(path.join(ROOT, 'node_modules/.bin/tsc'), ['-p', dir], { cwd: dir, encoding: 'utf8' });
  });

  it('works in a Vite app and a webpack app made by `npm install quatlab` alone, and a core-only Vite app bundles no three.js or KaTeX', async () => {
    expect(INSTALL, 'the install sample is `npm install quatlab` alone: npm installs the peer dependencies').toEqual(['npm', 'install', 'quatlab']);
    const dir = project('vite', tarball, {}, {
      'index.html': page(OTHER_ELEMENTS, '<script type="module" src="./main.js"></script>'),
      'main.js': BUNDLER_SAMPLE + SAME_CORE,
      'core.html': page('<output id="out"></output>', '<script type="module" src="./core.js"></script>'),
      'core.js': `import { init, Quaternion } from 'quatlab';
await init();
document.getElementById('out').textContent = JSON.stringify(Quaternion.fromAxisAngle([0, 0, 1], 90, 'deg').rotate([1, 0, 0]).map((c) => +c.toFixed(12) + 0));`,
    });
    const { build } = await import('vite');
    const options = (input: string, outDir: string) => ({
      root: dir, configFile: false as const, logLevel: 'warn' as const,
      build: { outDir, chunkSizeWarningLimit: 4096, rollupOptions: { input: path.join(dir, input) } },
    });
    await build(options('index.html', 'dist'));
    await build(options('core.html', 'dist-core'));
    // The same app through webpack, from the same install.
    await webpackBuild(dir, './main.js', 'dist-webpack');
    writeFileSync(path.join(dir, 'dist-webpack/index.html'), page(OTHER_ELEMENTS, '<script defer src="./main.js"></script>'));
    for (const name of ['three', 'katex']) {
      expect(existsSync(path.join(dir, 'node_modules', name, 'package.json')), `npm installed the peer dependency ${name}`).toBe(true);
    }

    const coreJs = filesBelow(path.join(dir, 'dist-core')).filter((f) => f.endsWith('.js')).map((f) => readFileSync(f, 'utf8')).join('\n');
    expect(coreJs.length, 'the core app has JavaScript').toBeGreaterThan(1000);
    for (const marker of ['WebGLRenderer', 'three.module', 'KaTeX', 'katex']) {
      expect(coreJs.includes(marker), `the core-only bundle contains "${marker}"`).toBe(false);
    }
    expect(filesBelow(path.join(dir, 'dist-core')).some((f) => f.endsWith('.wasm')), 'Vite emitted the .wasm').toBe(true);

    const server = await serve(path.join(dir, 'dist'));
    const coreServer = await serve(path.join(dir, 'dist-core'));
    const webpackServer = await serve(path.join(dir, 'dist-webpack'));
    try {
      for (const [what, url] of [['Vite app', server.url], ['webpack app', webpackServer.url]]) {
        const v = await visit(browser, `${url}/`);
        await expectWidget(v, what);
        expect(await v.page.evaluate(() => (window as unknown as { sameCore(): boolean }).sameCore()), `${what}: elements and app share one core`).toBe(true);
        await widgetsReady(v.page);
        const alerts = await v.page.evaluate((tags) => tags.map((t) => `${t}: ${document.querySelector(t)?.shadowRoot?.querySelector('[role="alert"]')?.textContent ?? 'not rendered'}`), ELEMENT_TAGS);
        expect(alerts, `${what}: every element rendered, with no alert`).toEqual(ELEMENT_TAGS.map((t) => `${t}: `));
        expect(v.errors, `${what}: console errors with every element`).toEqual([]);
      }
      const c = await visit(browser, `${coreServer.url}/core.html`);
      await c.page.waitForFunction(() => document.getElementById('out')?.textContent, undefined, { timeout: 20_000 });
      expect(await c.page.textContent('#out'), 'core-only app computes x → y').toBe('[0,1,0]');
      expect([...c.errors, ...c.foreignRequests], 'core-only app: errors, foreign requests').toEqual([]);
    } finally {
      await server.close();
      await coreServer.close();
      await webpackServer.close();
    }
  });

  it("works in a webpack 5 app that has its own three.js, at the peer ranges' lowest versions, with one copy of three", async () => {
    const dir = project('webpack', tarball, { three: '0.180.0', katex: '0.16.22' }, {
      // The app's own use of three.js, which the elements must share.
      'src/main.js': `import * as THREE from 'three';\nwindow.appThree = THREE.REVISION;\n${BUNDLER_SAMPLE}${SAME_CORE}`,
      'dist/index.html': page('', '<script defer src="./main.js"></script>'),
    });
    // Not minified: this test is about which three.js is bundled (Terser would take most of its
    // time; the app above is minified, as apps are).
    const stats = await webpackBuild(dir, './src/main.js', 'dist', { minimize: false });
    const modules = (stats.toJson({ modules: true, nestedModules: true }).modules ?? []).flatMap((m) => [m, ...(m.modules ?? [])]);
    const threeCores = new Set(modules.map((m) => m.nameForCondition ?? '').filter((n) => /three[\\/]build[\\/]three\.(core|module)\.js$/.test(n)));
    expect([...threeCores].every((n) => n.startsWith(path.join(dir, 'node_modules', 'three'))), `three.js comes from the app's node_modules: ${[...threeCores]}`).toBe(true);
    expect(threeCores.size, 'three.js is in the bundle (else this check proves nothing)').toBeGreaterThan(0);
    expect(threeCores.size, 'one three.core.js and one three.module.js').toBeLessThanOrEqual(2);

    const server = await serve(path.join(dir, 'dist'));
    try {
      const v = await visit(browser, `${server.url}/`);
      await expectWidget(v, 'webpack app');
      expect(await v.page.evaluate(() => (window as unknown as { appThree: string }).appThree), "the app's three.js").toBe('180');
      expect(await v.page.evaluate(() => (window as unknown as { sameCore(): boolean }).sameCore()), 'elements and app share one core').toBe(true);
    } finally {
      await server.close();
    }
  });

  describe('a plain HTML page with no bundler', () => {
    let dir: string;
    beforeAll(() => {
      dir = project('html', tarball, {}, {
        'index.html': page(WIDGET, '<script type="module" src="./node_modules/quatlab/dist/quatlab-embed.js"></script>'),
        'csp.html': page(WIDGET, '<script type="module" src="./node_modules/quatlab/dist/quatlab-embed.js"></script>'),
        'all.html': page(
          '<quatlab-slerp from="1 0 0 0" to="axis 0 0 1 angle 90deg" u="0.5"></quatlab-slerp>' +
            '<quatlab-exercise type="multiply" seed="7"></quatlab-exercise>',
          '<script type="module" src="./node_modules/quatlab/dist/quatlab-embed.js"></script>',
        ),
        // The control: under the CSP this inline script must not run.
        'inline.html': page('<script>document.title = "inline ran"</script>'),
        // The site's icon, which embed.html (having none) leaves the browser to ask for.
        'favicon.ico': '',
      });
    });

    it('works with <script type="module" src=".../quatlab-embed.js">, and embed.html shows the state in its URL', async () => {
      const server = await serve(dir);
      try {
        await expectWidget(await visit(browser, `${server.url}/index.html`), 'plain page');
        const e = await visit(browser, `${server.url}/node_modules/quatlab/dist/embed.html?widget=rotation&axis=0+0+1&angle=90deg&vector=1+0+0`);
        await expectWidget(e, 'embed.html');
        const attributes = await e.page.evaluate(() => document.querySelector('quatlab-rotation')!.getAttributeNames().sort());
        expect(attributes, 'embed.html set the query as attributes').toEqual(['angle', 'axis', 'vector']);
      } finally {
        await server.close();
      }
    });

    it('the embed bundle also runs <quatlab-slerp> and <quatlab-exercise>, computing in its core', async () => {
      const server = await serve(dir);
      try {
        const v = await visit(browser, `${server.url}/all.html`);
        const slerp = await v.page.waitForFunction(() => {
          const q = (document.querySelector('quatlab-slerp') as unknown as { current?: { w: number; x: number; y: number; z: number } }).current;
          return q && [q.w, q.x, q.y, q.z];
        });
        // Halfway from 1 to 90° about z: 45° about z.
        const half = Math.PI / 8;
        expect(round((await slerp.jsonValue()) as number[]), 'slerp at u = ½').toEqual(round([Math.cos(half), 0, 0, Math.sin(half)]));
        const verdicts = await v.page.evaluate(async () => {
          type Element = HTMLElement & {
            exercise?: { parts: { solution: number[] }[] };
            submit(text: string): Promise<{ correct: boolean }> | { correct: boolean };
          };
          const el = document.querySelector('quatlab-exercise') as Element;
          while (!el.exercise) await new Promise((r) => setTimeout(r, 50));
          const [w, x, y, z] = el.exercise.parts[0].solution;
          const right = await el.submit(`${w} + ${x}i + ${y}j + ${z}k`);
          const wrong = await el.submit(`${w + 1} + ${x}i + ${y}j + ${z}k`);
          return [right.correct, wrong.correct];
        });
        expect(verdicts, 'the right product is accepted, a wrong one is not').toEqual([true, false]);
        expect(v.errors, 'no console errors').toEqual([]);
        expect(v.foreignRequests, 'nothing fetched from elsewhere').toEqual([]);
      } finally {
        await server.close();
      }
    });

    it("works under Content-Security-Policy: script-src 'self' 'wasm-unsafe-eval' (no inline script), loading nothing from elsewhere", async () => {
      const server = await serve(dir, { 'content-security-policy': "script-src 'self' 'wasm-unsafe-eval'" });
      try {
        const control = await visit(browser, `${server.url}/inline.html`);
        await expect.poll(() => control.violations.length, { message: 'the CSP is in force: the inline script is refused' }).toBeGreaterThan(0);
        expect(await control.page.title()).toBe('t');
        await expectWidget(await visit(browser, `${server.url}/csp.html`), 'strict-CSP page');
        await expectWidget(await visit(browser, `${server.url}/node_modules/quatlab/dist/embed.html?axis=0+0+1&angle=90deg&vector=1+0+0`), 'embed.html under the CSP');
      } finally {
        await server.close();
      }
    });
  });
});
