// composeMatrixBuffer in the scalar build, bit for bit: see compose-bits.ts.
import { expect, it } from 'vitest';
import { buildInfo, init } from '../../web/src/index.js';
import { checkComposeBits } from './compose-bits.js';

it('the scalar build composes the f32 bits of three.js’s operations', async () => {
  await init({ simd: false });
  expect(buildInfo().simd).toBe(false);
  checkComposeBits();
});
