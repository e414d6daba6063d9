// Issue 19, item 1: calls made near the end of the JavaScript stack. A full JS stack is not
// a crash of the module: the engine's own stack-overflow error comes out unchanged (or a
// QuatError), never another raw error; the module is not restarted for it and keeps
// working at a normal depth, its buffers with it. A real crash (a trap, or an overflow that
// unwound through wasm frames) restarts it, and a restart the full stack cuts short is
// finished by the next call. The sweep runs in a plain Node process against dist/
// (stack-probe.mjs): vitest's module wrappers would add frames of their own.
import { execFileSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';

interface Probe {
  outcomes: Record<string, number>;
  firstCall: string;
  health: Record<string, string>;
  bufferAfter: string;
}

const probe = fileURLToPath(new URL('./stack-probe.mjs', import.meta.url));
const sweep = (call: string): Probe => JSON.parse(execFileSync(process.execPath, [probe, call], { encoding: 'utf8' })) as Probe;
const raw = (p: Probe) => Object.keys(p.outcomes).filter((o) => o.startsWith('raw'));
const allWell = { parseNumber: 'ok', normalize: 'ok', fromEuler: 'ok', traceSlerp: 'ok', 'error message': 'ok', checkAnswer: 'ok' };
const INTACT = '0 0 0 1 0 0 1 0';

describe('calls k = 1 … 3000 frames above the bottom of the JS stack', () => {
  // The reproducers: parseNumber (the text module), normalize and fromEuler (the
  // core) run in JS and wasm frames with no call from wasm back into JS: a full stack there
  // is always a JS stack overflow, never a reason to restart.
  for (const call of ['parseNumber', 'normalize', 'fromEuler']) {
    it(`${call}: a result, a QuatError or the stack overflow itself; afterwards everything works and a buffer made before is intact`, { timeout: 120_000 }, () => {
      const p = sweep(call);
      expect(raw(p), JSON.stringify(p.outcomes)).toEqual([]);
      expect(p.outcomes['stack overflow'], 'the nearest calls met a full stack').toBeGreaterThan(0);
      expect(p.outcomes.CORE_RESET, 'never restarted for a JS stack overflow').toBeUndefined();
      expect(p.health).toEqual(allWell);
      expect(p.bufferAfter).toBe(INTACT);
    });
  }

  it('traceSlerp (wasm calls back into JS to build the trace): an overflow under a wasm frame restarts the core; afterwards everything works', { timeout: 120_000 }, () => {
    const p = sweep('traceSlerp');
    expect(raw(p), JSON.stringify(p.outcomes)).toEqual([]);
    expect(p.health).toEqual(allWell);
  });

  it('checkAnswer (the exercise is built in JS by the text module): the core and its buffers are untouched', { timeout: 120_000 }, () => {
    const p = sweep('checkAnswer');
    expect(raw(p), JSON.stringify(p.outcomes)).toEqual([]);
    expect(p.health).toEqual(allWell);
    expect(p.bufferAfter).toBe(INTACT);
  });

  it('a real trap near the limit, whose restart the stack cuts short: the next call at a normal depth finishes it', { timeout: 120_000 }, () => {
    const p = sweep('trap');
    expect(raw(p), JSON.stringify(p.outcomes)).toEqual([]);
    expect(p.outcomes.CORE_RESET).toBeGreaterThan(0);
    expect(['1', 'CORE_RESET']).toContain(p.firstCall);
    expect(p.health).toEqual(allWell);
    expect(p.bufferAfter, 'a buffer of the crashed instance says so').toBe('CORE_RESET');
  });
});
