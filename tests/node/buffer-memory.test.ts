// Issue 19, items 4, 5 and 9 (handles): free() returns a buffer's memory at once even when
// it was viewed, a view kept after free() never shows another buffer's data, and a freed
// handle never becomes valid again, through the API or the raw export.
import { beforeAll, describe, expect, it } from 'vitest';
import { QuaternionBuffer, init, multiplyBuffers } from '../../web/src/index.js';
import { core } from '../../web/src/core/wasm.js';

beforeAll(() => init());

describe('free() returns the memory of a viewed buffer at once', () => {
  it('20,000 allocate / view / free cycles of a 16 KB buffer do not grow wasm memory', () => {
    const before = core().memory.buffer.byteLength;
    for (let i = 0; i < 20_000; i++) {
      const b = new QuaternionBuffer(1000);
      b.array()[0] = i;
      b.free();
    }
    expect(core().memory.buffer.byteLength - before, `grew from ${before} bytes`).toBeLessThan(1024 * 1024);
  });

  it('a view kept after free() reads as empty, whatever is placed there next; live buffers are viewed again with array()', () => {
    const live = new QuaternionBuffer(4);
    live.array().fill(3);
    const gone = new QuaternionBuffer(4);
    const kept = gone.array();
    kept.fill(1);
    gone.free();
    const next = new QuaternionBuffer(4);
    next.array().fill(9);
    expect(kept.length, 'the kept view is detached').toBe(0);
    expect(kept[0]).toBeUndefined();
    kept[0] = 5; // a write to a detached view goes nowhere
    expect(kept[0]).toBeUndefined();
    expect(next.array()[0], 'a write through the old view did not reach the new buffer').toBe(9);
    expect(Array.from(live.array()), 'the live buffer kept its data').toEqual(Array(16).fill(3));
    live.free();
    next.free();
  });

  // free() twice, and a freed buffer of either kind refusing use: buffers.test.ts.
});

describe('handles', () => {
  it('a freed handle stays dead through the raw export after 5,000 reuses of its slot (it came back after 4,096)', () => {
    const raw = core();
    const first = raw.buffer_create(1, 4);
    raw.buffer_release(first);
    let revived = 0;
    for (let i = 0; i < 5000; i++) {
      const h = raw.buffer_create(1, 4);
      const other = raw.buffer_create(1, 4);
      // multiply_buffers names the dead handle: it must be refused (a status, not 0).
      if (raw.multiply_buffers(first, first, first) === 0) revived++;
      if (raw.buffer_address(first) !== 0) revived++;
      raw.buffer_release(other);
      raw.buffer_release(h);
    }
    expect(revived).toBe(0);
  });

  it('the handle of a buffer round-trips as a number, and a fractional or negative one names no buffer', () => {
    const raw = core();
    const h = raw.buffer_create(1, 4);
    expect(Number.isSafeInteger(h) && h > 0).toBe(true);
    for (const bad of [h + 0.5, -h, Infinity, NaN, 2 ** 53]) expect(raw.buffer_address(bad)).toBe(0);
    raw.buffer_release(h);
  });

  it('multiplyBuffers still works on buffers made after many frees', () => {
    for (let i = 0; i < 100; i++) new QuaternionBuffer(1).free();
    const a = new QuaternionBuffer(1);
    a.array().set([0, 0, 0, 1]);
    multiplyBuffers(a, a, a);
    expect(Array.from(a.array())).toEqual([0, 0, 0, 1]);
    a.free();
  });
});
