// The API's own fuzz suite (issue 11): every public function called with random and
// adversarial arguments. Each call must give a result of finite numbers or a QuatError with
// a documented code, never another exception; after each call the core still computes a
// known rotation. `npm test` runs 50,000 calls; `npm run fuzz` runs 1,000,000
// (QUATLAB_FUZZ_CALLS), both seeded (QUATLAB_FUZZ_SEED) so that a failure can be replayed.
//
// The attacks of issue 19 ride along: a tenth of the calls runs with wasm memory past 2 GiB
// (fuzz-high.test.ts: the buffers live above 2³¹); some run with Object.prototype polluted by an option name, or
// with a property of their quaternion arguments redefined, and must give what the clean
// call gives; methods are called on foreign receivers; and a share of calls runs near the
// end of the JS stack (fuzz-deep.mjs, in a plain Node process against dist/).
import { execFileSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { beforeAll, expect, it } from 'vitest';
import { init } from '../../web/src/index.js';
import { CALLS, HIGH_CALLS, SEED, fuzzRun } from './fuzz-harness.js';

beforeAll(() => init());

it(`${CALLS - HIGH_CALLS} calls with random and adversarial arguments (the other ${HIGH_CALLS} in fuzz-high.test.ts): finite results or documented QuatErrors, and a working core after each`, { timeout: 3_600_000 }, () => {
  fuzzRun(CALLS - HIGH_CALLS, SEED, false);
});

it('deep stacks: calls k frames above the bottom of the JS stack give a result, a QuatError or the stack overflow itself, and the core works after each', { timeout: 3_600_000 }, () => {
  const deepCalls = Math.max(500, Math.round(CALLS / 50));
  const script = fileURLToPath(new URL('./fuzz-deep.mjs', import.meta.url));
  const report = JSON.parse(execFileSync(process.execPath, [script, String(deepCalls), String(SEED)], { encoding: 'utf8', maxBuffer: 1 << 24 })) as { calls: number; outcomes: Record<string, number>; bad: string[] };
  const summary = Object.entries(report.outcomes).sort((a, b) => b[1] - a[1]).map(([k, n]) => `${k} ${n}`).join(', ');
  console.log(`fuzz (deep stacks): ${report.calls} calls (seed ${SEED}): ${summary}`);
  expect(report.bad).toEqual([]);
  expect(report.outcomes['stack overflow'], 'some calls met the full stack').toBeGreaterThan(0);
});
