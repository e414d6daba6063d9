// @ts-check
// Vite library builds of the custom elements (called by run.mjs after the core's tsc build):
//   dist/elements.js       registers the elements; imports three, katex and ./index.js (the
//                          core), so an app that has three.js does not get a second copy;
//   dist/quatlab-embed.js  one module for a page with no bundler: three.js, KaTeX (with the
//                          fonts the derivations use) and the core, the .wasm inlined;
//   dist/embed.html        the iframe embed page (state in the query), with
//   dist/embed-page.js     its script, which imports ./quatlab-embed.js (no inline script,
//                          so the page works under a strict Content-Security-Policy);
//   dist/quatlab-embed-classic.js  the same bundle as a classic script (global `quatlab`),
//                          for a page opened from disk: browsers refuse module scripts
//                          from file: URLs, not classic ones (the course kit's template);
//   dist/quatlab-scorm-bridge.js  the SCORM runtime bridge, a classic script (web/src/scorm/);
//   dist/embed-parts/      the embed in parts (web/src/embed-parts.ts): quatlab-embed.js loads
//                          each element's code, the .wasm and the fonts when a page uses them
//                          (with embed.html and embed-page.js, so the folder works on its own).
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { build } from 'vite';
import { gzipBase64 } from './gzip-base64.mjs';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const core = path.join(root, 'web/src/index.ts');
const embed = path.join(root, 'web/src/embed.ts');
const coreDir = path.join(root, 'web/src/core') + path.sep;
/** A module of web/src/core/ (resolved), which tsc builds to dist/core/. @param {string} id */
const isCoreModule = (id) => id.startsWith(coreDir) && id.endsWith('.ts');

// Library builds inline every asset: let the embeds carry their .wasm as modules (and one core build, not both).
const embedWasmFiles = { find: /^\.\/wasm-files\.js$/, replacement: path.join(root, 'web/src/embed-wasm-files.ts') };

/** @type {import('vite').InlineConfig} */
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
      // The core is dist/index.js and dist/core/ (built by tsc): import them rather than bundle a
      // second copy. A copy of a core module an element imports directly (stereographic.ts,
      // format.ts) would bring its own wasm state, never initialized by the app's init().
      external: (id) => id === core || isCoreModule(id) || id === 'three' || id.startsWith('three/') || id === 'katex',
      output: { paths: (id) => (id === core ? './index.js' : isCoreModule(id) ? `./core/${path.basename(id, '.ts')}.js` : id) },
    },
  },
});

// A classic script has no import.meta: its URL is document.currentScript's while it first
// runs (share.ts looks for embed.html beside it; the .wasm is inlined and needs no URL).
// And it is decoded in the page's encoding (a module is always UTF-8): all ASCII, it reads
// the same on a page saved without <meta charset>.
const classicIntro = 'var __quatlab_script_url = document.currentScript && document.currentScript.src || document.baseURI;';
/** @type {[import('vite').LibraryFormats, string][]} */
const embedBuilds = [['es', 'quatlab-embed.js'], ['iife', 'quatlab-embed-classic.js']];
for (const [format, fileName] of embedBuilds) {
  const classic = format === 'iife';
  await build({
    ...common,
    define: classic ? { 'import.meta.url': '__quatlab_script_url' } : {},
    plugins: [gzipBase64],
    build: {
      outDir: 'dist',
      emptyOutDir: false,
      minify: true,
      sourcemap: true,
      lib: { entry: 'web/src/embed.ts', formats: [format], name: 'quatlab', fileName: () => fileName },
      // minify/comments: Vite keeps the whitespace and the /* @__PURE__ */ marks of an ES
      // library, for the app bundler that tree-shakes it; the embed goes to pages as it is.
      // One file: the parts that the embed in parts loads on use are inlined.
      rollupOptions: { output: classic ? { intro: classicIntro, charset: 'ascii' } : { minify: true, comments: false, codeSplitting: false } },
    },
    resolve: { alias: [embedWasmFiles] },
  });
}

// The embed in parts: one folder, every file beside the entry (import.meta.url of any part
// is the folder: share.ts finds embed.html there, katex-font-files.ts the fonts).
const partsDir = path.join(root, 'dist/embed-parts');
fs.rmSync(partsDir, { recursive: true, force: true });
await build({
  ...common,
  plugins: [gzipBase64],
  build: {
    outDir: partsDir,
    emptyOutDir: false,
    minify: true,
    sourcemap: true,
    lib: { entry: 'web/src/embed-parts.ts', formats: ['es'], fileName: () => 'quatlab-embed.js' },
    rollupOptions: { output: { minify: true, comments: false, chunkFileNames: '[name]-[hash].js' } },
  },
  resolve: { alias: [embedWasmFiles, { find: /^\.\/katex-fonts\.js$/, replacement: path.join(root, 'web/src/elements/shared/katex-font-files.ts') }] },
});
for (const font of fs.readdirSync(path.join(root, 'web/src/generated-fonts'))) {
  fs.copyFileSync(path.join(root, 'web/src/generated-fonts', font), path.join(partsDir, font));
}

/**
 * A small minified script of its own into dist/ (no source map).
 * @param {import('vite').LibraryOptions} lib
 * @param {import('vite').BuildOptions['rollupOptions']} rollupOptions
 */
const smallScript = (lib, rollupOptions) => build({ ...common, build: { outDir: 'dist', emptyOutDir: false, minify: true, sourcemap: false, lib, rollupOptions } });

// The page loads the one-file bundle beside it rather than a second copy of everything.
await smallScript({ entry: 'web/src/embed-page.ts', formats: ['es'], fileName: () => 'embed-page.js' }, {
  external: (id) => id === embed,
  output: { paths: (id) => (id === embed ? './quatlab-embed.js' : id) },
});
// The SCORM bridge (web/src/scorm-bridge.ts) as a classic script, for SCORM packages' pages.
await smallScript({ entry: 'web/src/scorm-bridge.ts', formats: ['iife'], name: 'quatlabScormBridge', fileName: () => 'quatlab-scorm-bridge.js' }, { output: { charset: 'ascii' } });
// The iframe page has one source, the site's, which loads its script from source.
const page = fs.readFileSync(path.join(root, 'web/site/embed.html'), 'utf8');
fs.writeFileSync(path.join(root, 'dist/embed.html'), page.replace('./embed-page.ts', './embed-page.js'));
// The folder in parts has the same page and script: its quatlab-embed.js is the one beside them.
for (const file of ['embed.html', 'embed-page.js']) fs.copyFileSync(path.join(root, 'dist', file), path.join(partsDir, file));
