// The last tenth of the API fuzz (fuzz-harness.ts): with wasm memory past 2 GiB, in a file of
// its own so that the other calls run in a fresh instance at its usual size.
import { beforeAll, it } from 'vitest';
import { init } from '../../web/src/index.js';
import { HIGH_CALLS, SEED, fuzzRun } from './fuzz-harness.js';

beforeAll(() => init());

it(`${HIGH_CALLS} calls with wasm memory past 2 GiB (the buffers above 2³¹): finite results or documented QuatErrors, and a working core after each`, { timeout: 3_600_000 }, () => {
  fuzzRun(HIGH_CALLS, SEED + 1, true);
});
