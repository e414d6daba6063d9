// Byte budgets of what a page downloads, min+gzip (gzip -9, as web/scripts/sizes.mjs and the
// README's table measure), read from the built dist/. Bytes, not times: they do not vary
// from run to run. Issue 22's targets: embed ≤ 350 KB, each .wasm ≤ 40 KB. The core (39.7 /
// SIMD 37.5) and text (39.3) modules meet it (were 47.7 / 45.9 and 52.5, before the exercises
// became a module of their own and the traces moved to the text module); the exercise module
// does not (44.1 KB since the two Euler exercise types, 38.7 before) and the embed does not
// (506.5 KB: three modules inlined, each with its own allocator, libm and formatting, and two
// more elements; 523.9 before KaTeX's fonts were subset to quatlab's characters): both are
// held a little above today's size, so that a change that grows them is seen.
import { readFileSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import { describe, expect, it } from 'vitest';

const root = new URL('../../', import.meta.url);
const KB = 1024;
/** min+gzip bytes of a file under dist/. */
const gzipped = (file: string) => gzipSync(readFileSync(new URL(`dist/${file}`, root)), { level: 9 }).length;

describe('size budgets (min+gzip, bytes)', () => {
  it.each([
    ['quatlab-embed.js', 517 * KB],
    ['quatlab-embed-classic.js', 517 * KB],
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
    ['generated/quatlab_exercise_bg.wasm', 45 * KB],
  ])('%s is at most its budget', (file, budget) => {
    expect(gzipped(file)).toBeLessThanOrEqual(budget);
  });
});
