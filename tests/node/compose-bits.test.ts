// composeMatrixBuffer in the SIMD build (the default under Node), bit for bit: see compose-bits.ts.
import { expect, it } from 'vitest';
import { buildInfo, init } from '../../web/src/index.js';
import { checkComposeBits } from './compose-bits.js';

it('the SIMD build composes the f32 bits of three.js’s operations', async () => {
  await init();
  expect(buildInfo().simd).toBe(true);
  checkComposeBits();
});
