#!/usr/bin/env node
// @ts-check
// The notebook widget's ES module, dist/quatlab-widget.js (web/src/notebook/widget.ts): one
// file, as anywidget and MyST's {anywidget} load it (from a string or a URL, so it can import
// nothing): the elements, three.js, KaTeX and the core with its .wasm inlined, as in
// quatlab-embed.js, plus `export default { render }`; and dist/quatlab-widget-loader.js, the
// small module the Python widgets send, which asks the kernel for that one once per page.
// Then the Python package's generated parts (web/scripts/python-widgets.mjs).
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { build } from 'vite';
import { gzipBase64 } from './gzip-base64.mjs';
import { writePythonWidgets } from './python-widgets.mjs';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');

for (const [entry, fileName] of [['widget.ts', 'quatlab-widget.js'], ['loader.ts', 'quatlab-widget-loader.js']]) await build({
  root,
  configFile: false,
  logLevel: 'warn',
  publicDir: false,
  build: {
    outDir: 'dist',
    emptyOutDir: false,
    minify: true,
    sourcemap: false,
    lib: { entry: `web/src/notebook/${entry}`, formats: ['es'], fileName: () => fileName },
    // One file each (a notebook loads one module): the .wasm, which embed-wasm-files.ts imports on use, inlined.
    rollupOptions: { output: { codeSplitting: false } },
  },
  // The .wasm inside, gzipped, as in the embed (build-elements.mjs).
  plugins: [gzipBase64],
  resolve: { alias: [{ find: /^\.\/wasm-files\.js$/, replacement: path.join(root, 'web/src/embed-wasm-files.ts') }] },
});
console.log(`    python/src/quatlab/_elements.py: ${writePythonWidgets().join(', ')}`);
