// @ts-check
// The KaTeX fonts the elements inline, subset to the characters quatlab's TeX can use
// (web/scripts/katex-glyphs.mjs): katex/dist/fonts/KaTeX_<name>.woff2 -> web/src/generated-fonts/
// (gitignored; web/src/elements/shared/tex.ts imports them from there). Run by run.mjs before
// the builds; skipped when every output is newer than its inputs.
//   node web/scripts/katex-fonts.mjs
import fs from 'node:fs';
import path from 'node:path';
import { createRequire } from 'node:module';
import { fileURLToPath } from 'node:url';
import { KATEX_FONTS, glyphText } from './katex-glyphs.mjs';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const require = createRequire(import.meta.url);
export const SUBSET_DIR = path.join(root, 'web/src/generated-fonts');
/** @param {string} name a KaTeX font file name, e.g. Main-Regular */
export const originalFont = (name) => path.join(root, `node_modules/katex/dist/fonts/KaTeX_${name}.woff2`);
/** @param {string} name */
export const subsetFont = (name) => path.join(SUBSET_DIR, `KaTeX_${name}.woff2`);

/**
 * The Unicode code points of a woff2 font's character map (harfbuzz, through subset-font's own
 * dependencies: fontverter unpacks the woff2).
 * @param {Uint8Array} woff2
 * @returns {Promise<Set<number>>}
 */
export async function fontCharacters(woff2) {
  const { Blob, Face } = await import('harfbuzzjs');
  /** @type {{ convert(font: Uint8Array, format: 'truetype'): Promise<Buffer> }} */
  const fontverter = require('fontverter');
  // A copy: a Buffer may be a view into a shared pool, and harfbuzz reads the whole of it.
  const face = new Face(new Blob(new Uint8Array(await fontverter.convert(woff2, 'truetype'))), 0);
  return new Set(face.collectUnicodes());
}

/** @param {string} f */
const mtime = (f) => fs.statSync(f).mtimeMs;

/**
 * Writes the subset fonts unless they are newer than the glyph set, this script, KaTeX's fonts
 * and the subsetter's version.
 * @returns {Promise<{ name: string, before: number, after: number }[] | undefined>} the sizes written, undefined if up to date
 */
export async function subsetKatexFonts() {
  const inputs = [fileURLToPath(import.meta.url), path.join(root, 'web/scripts/katex-glyphs.mjs'), require.resolve('subset-font/package.json'), ...KATEX_FONTS.map(originalFont)];
  const outputs = KATEX_FONTS.map(subsetFont);
  if (outputs.every((f) => fs.existsSync(f)) && Math.min(...outputs.map(mtime)) > Math.max(...inputs.map(mtime))) return undefined;
  /** @type {(font: Buffer, text: string, options: { targetFormat: 'woff2' }) => Promise<Buffer>} */
  const subset = require('subset-font');
  fs.mkdirSync(SUBSET_DIR, { recursive: true });
  const sizes = [];
  for (const name of KATEX_FONTS) {
    const original = fs.readFileSync(originalFont(name));
    const out = await subset(original, glyphText(name), { targetFormat: 'woff2' });
    fs.writeFileSync(subsetFont(name), out);
    sizes.push({ name, before: original.length, after: out.length });
  }
  return sizes;
}

if (process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const sizes = await subsetKatexFonts();
  if (!sizes) {
    console.log(`    ${path.relative(root, SUBSET_DIR)}/ is newer than the glyph set and KaTeX's fonts; skipping`);
  } else {
    for (const { name, before, after } of sizes) console.log(`    KaTeX_${name}.woff2`.padEnd(32) + `${before} -> ${after} bytes`);
    const total = (/** @type {'before' | 'after'} */ k) => sizes.reduce((s, f) => s + f[k], 0);
    console.log(`    total`.padEnd(32) + `${total('before')} -> ${total('after')} bytes`);
  }
}
