// Vite library builds of the custom elements (called by run.mjs after the core's tsc build):
//   dist/elements.js       registers the elements; imports three, katex and ./index.js (the
//                          core), so an app that has three.js does not get a second copy;
//   dist/quatlab-embed.js  one module for a page with no bundler: three.js, KaTeX (with the
//                          fonts the derivations use) and the core, the .wasm inlined;
//   dist/embed.html        the iframe embed page (state in the query), with
//   dist/embed-page.js     its script, which imports ./quatlab-embed.js (no inline script,
//                          so the page works under a strict Content-Security-Policy).
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { build } from 'vite';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const core = path.join(root, 'web/src/index.ts');
const embed = path.join(root, 'web/src/embed.ts');

const common = {
  root,
  configFile: false,
  logLevel: 'warn',
  publicDir: false,
};

await build({
  ...common,
  build: {
    outDir: 'dist',
    emptyOutDir: false,
    minify: false,
    sourcemap: true,
    lib: { entry: 'web/src/elements.ts', formats: ['es'], fileName: () => 'elements.js' },
    rollupOptions: {
      // The core is dist/index.js (built by tsc): import it rather than bundle a second copy.
      external: (id) => id === core || id === 'three' || id.startsWith('three/') || id === 'katex',
      output: { paths: (id) => (id === core ? './index.js' : id) },
    },
  },
});

await build({
  ...common,
  build: {
    outDir: 'dist',
    emptyOutDir: false,
    minify: true,
    sourcemap: true,
    lib: { entry: 'web/src/embed.ts', formats: ['es'], fileName: () => 'quatlab-embed.js' },
  },
  // Library builds inline every asset: let the embed carry one .wasm, not both.
  resolve: { alias: [{ find: /^\.\/wasm-files\.js$/, replacement: path.join(root, 'web/src/embed-wasm-files.ts') }] },
});

await build({
  ...common,
  build: {
    outDir: 'dist',
    emptyOutDir: false,
    minify: true,
    sourcemap: false,
    lib: { entry: 'web/src/embed-page.ts', formats: ['es'], fileName: () => 'embed-page.js' },
    rollupOptions: {
      // The page loads the one-file bundle beside it rather than a second copy of everything.
      external: (id) => id === embed,
      output: { paths: (id) => (id === embed ? './quatlab-embed.js' : id) },
    },
  },
});
// The iframe page has one source, the site's, which loads its script from source.
const page = fs.readFileSync(path.join(root, 'web/site/embed.html'), 'utf8');
fs.writeFileSync(path.join(root, 'dist/embed.html'), page.replace('./embed-page.ts', './embed-page.js'));
