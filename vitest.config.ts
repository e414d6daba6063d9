import { playwright } from '@vitest/browser-playwright';
import { defineConfig } from 'vitest/config';
import { CHROMIUM_ARGS, chromiumPath } from './web/scripts/chromium.mjs';


// Limits for a machine that may be loaded (CI's two cores ran at half and a third of this
// machine's speed): hang guards, not timing checks. The defaults (5 s a test, 1 s a poll;
// 15 s in the browser) would fail there tests that take 5 s here.
const LIMITS = { testTimeout: 120_000, hookTimeout: 120_000, expect: { poll: { timeout: 20_000 } } };

export default defineConfig({
  test: {
    projects: [
      {
        extends: true,
        test: {
          name: 'node',
          include: ['tests/node/**/*.test.ts'],
          environment: 'node',
          ...LIMITS,
          // Two files at a time, as the chromium project with which it runs (Vitest wants one
          // figure for projects run together; its default on 2 cores is one): the node and
          // chromium projects together took 213 s at one and 185 s at two here.
          maxWorkers: 2,
        },
      },
      {
        // npm pack, then throwaway Vite/webpack/Node/plain-HTML projects that install the
        // tarball, built and loaded in Chromium through playwright-core (tests/packaging/).
        extends: true,
        test: {
          name: 'packaging',
          include: ['tests/packaging/**/*.test.ts'],
          environment: 'node',
          // Two files at a time: much of their time is waiting (npm installs, page loads,
          // the network going idle), which the other file's Chromium fills.
          maxWorkers: 2,
          // Hang guards for a loaded machine: a11y's site walk takes ~70 s here, and a CI run
          // at a third of this machine's speed timed two of its tests out at 180 s.
          testTimeout: 600_000,
          hookTimeout: 600_000,
        },
      },
      {
        // The Python package: the built wheel installed into a cached venv, JupyterLab started
        // and driven in Chromium (playwright-core), the docs notebook executed (tests/notebook/).
        extends: true,
        test: {
          name: 'notebook',
          include: ['tests/notebook/**/*.test.ts'],
          environment: 'node',
          fileParallelism: false,
          testTimeout: 600_000,
          hookTimeout: 600_000,
        },
      },
      // The checks that matter most in Firefox ESR (puppeteer-core) and WebKitGTK (WebKitWebDriver),
      // from the built bundle (tests/other-browsers/); run.mjs runs them under xvfb-run when
      // there is no display.
      ...(['firefox', 'webkit'] as const).map((name) => ({
        extends: true as const,
        test: {
          name,
          include: [`tests/other-browsers/${name}.test.ts`],
          environment: 'node' as const,
          testTimeout: 300_000,
          hookTimeout: 300_000,
        },
      })),
      {
        // Vite's dev server serves the repo, so web/src code can load its .wasm with
        // new URL('./generated/quatlab_bg.wasm', import.meta.url) (served as application/wasm).
        extends: true,
        // Pre-bundled up front: a dependency found only when a test file imports it (fflate,
        // through the SCORM bridge) made Vite re-optimize mid-run, and that file failed to load.
        optimizeDeps: { include: ['three', 'three/examples/jsm/controls/OrbitControls.js', 'katex', 'fflate', 'gl-matrix', 'fast-check'] },
        test: {
          name: 'chromium',
          include: ['tests/browser/**/*.test.ts'],
          ...LIMITS,
          // Two files at a time, each in a page of its own (see the node project).
          maxWorkers: 2,
          browser: {
            enabled: true,
            headless: true,
            provider: playwright({ launchOptions: { executablePath: chromiumPath(), args: CHROMIUM_ARGS } }),
            instances: [{ browser: 'chromium' }],
          },
        },
      },
    ],
  },
});
