// Byte budgets of what a page downloads, min+gzip (gzip -9, as web/scripts/sizes.mjs and the
// README's table measure), read from the built dist/. Bytes, not times: they do not vary
// from run to run. Issue 22's targets: embed ≤ 350 KB, each .wasm ≤ 40 KB. Every .wasm meets
// it: the core 39.9 (SIMD 37.8), text 34.3, exercise 39.0 (were 47.7 / 45.9 and 52.5 before
// the exercises became a module of their own and the traces moved to the text module; then
// text 39.3 and exercise 44.1, before those two dropped dlmalloc for a size-class allocator
// and serde-wasm-bindgen for a byte tape). The embed does not (three modules inlined, each
// with its own libm and formatting; 523.9 KB before KaTeX's fonts were subset to quatlab's
// characters and the two modules shrank, 496.7 before Main-Bold kept only the letters
// \mathbf is given): it is held a little above its size, so that a change that grows it is
// seen. The embed in parts (dist/embed-parts/): what a page fetches depends on its elements
// (web/scripts/parts-size.mjs measures it in Chromium); here its entry, which every page loads.
import { readFileSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import { describe, expect, it } from 'vitest';

const root = new URL('../../', import.meta.url);
const KB = 1024;
/** min+gzip bytes of a file under dist/. */
const gzipped = (file: string) => gzipSync(readFileSync(new URL(`dist/${file}`, root)), { level: 9 }).length;

describe('size budgets (min+gzip, bytes)', () => {
  it.each([
    ['quatlab-embed.js', 497 * KB],
    ['quatlab-embed-classic.js', 497 * KB],
    ['embed-parts/quatlab-embed.js', 5 * KB],
  ])('%s is at most its budget', (file, budget) => {
    expect(gzipped(file)).toBeLessThanOrEqual(budget);
  });

  it('the embed carries each .wasm gzipped (base64 of a raw .wasm gzips to ~1.37× its gzipped size)', () => {
    for (const file of ['quatlab-embed.js', 'quatlab-embed-classic.js']) {
      expect(readFileSync(new URL(`dist/${file}`, root), 'utf8'), file).not.toMatch(/data:application\/wasm;base64,/);
    }
  });

  it.each([
    ['generated/quatlab_bg.wasm', 40 * KB],
    ['generated/quatlab_simd_bg.wasm', 40 * KB],
    ['generated/quatlab_text_bg.wasm', 40 * KB],
    ['generated/quatlab_exercise_bg.wasm', 40 * KB],
  ])('%s is at most its budget', (file, budget) => {
    expect(gzipped(file)).toBeLessThanOrEqual(budget);
  });
});
