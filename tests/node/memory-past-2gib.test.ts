// Issue 19, item 5: wasm memory past 2³¹ bytes. A buffer placed there is viewed, computed
// on and freed like any other: addresses are read as unsigned (the raw export's i32 is
// negative there). Two 1 GiB buffers grow the memory (fresh pages are zero, so nothing is
// written to make them; one allocation is below 2 GiB on wasm32), once, in a file of its own.
import { beforeAll, expect, it } from 'vitest';
import { QuaternionBuffer, init, multiplyBuffers } from '../../web/src/index.js';
import { core } from '../../web/src/core/wasm.js';

beforeAll(() => init());

it('a buffer above 2 GiB can be viewed, written, multiplied and freed', () => {
  const fillers = [new QuaternionBuffer(2 ** 30 / 16), new QuaternionBuffer(2 ** 30 / 16)]; // 2 × 1 GiB of f32 x, y, z, w
  const high = new QuaternionBuffer(1 << 16); // 1 MiB: no room for it below the fillers
  try {
    expect(core().memory.buffer.byteLength).toBeGreaterThan(2 ** 31);
    const address = core().buffer_address(high.handle()) >>> 0;
    expect(address, 'the buffer is placed past 2³¹').toBeGreaterThanOrEqual(2 ** 31);
    const view = high.array();
    expect(view.byteOffset).toBe(address);
    expect(view.length).toBe(4 << 16);
    for (let i = 0; i < high.count; i++) view.set([0, 0, Math.SQRT1_2, Math.SQRT1_2], i * 4); // 90° about z
    multiplyBuffers(high, high, high); // 180° about z
    const last = high.array().subarray(-4);
    expect(last[2]).toBeCloseTo(1, 6);
    expect(last[3]).toBeCloseTo(0, 6);
  } finally {
    high.free();
    for (const f of fillers) f.free();
  }
  // The memory is the core's again: a new 1 GiB buffer fits without growing it.
  const before = core().memory.buffer.byteLength;
  const again = new QuaternionBuffer(2 ** 30 / 16);
  expect(core().memory.buffer.byteLength).toBe(before);
  again.free();
});
