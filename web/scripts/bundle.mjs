// @ts-check
// One page module bundled and minified by Vite as the embed is (for the floors that
// first-frame.mjs and parts-size.mjs print beside quatlab's own figures).
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { build } from 'vite';

/**
 * The minified ES bundle of `entry` and everything it imports.
 * @param {string} entry
 * @returns {Promise<Buffer>}
 */
export async function bundle(entry) {
  const outDir = fs.mkdtempSync(path.join(os.tmpdir(), 'quatlab-bundle-'));
  try {
    await build({
      configFile: false,
      logLevel: 'warn',
      build: { outDir, emptyOutDir: true, minify: true, lib: { entry, formats: ['es'], fileName: () => 'bundle.js' } },
    });
    return fs.readFileSync(path.join(outDir, 'bundle.js'));
  } finally {
    fs.rmSync(outDir, { recursive: true, force: true });
  }
}
