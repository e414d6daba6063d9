// The SCORM bridge (web/src/scorm/bridge.ts) on a page in a frame, with a recording LMS API
// on this (the parent) window: what it writes for a page with an exercise set, whose own
// exercises' answers must not score the page before the set does. (The bridge under
// scorm-again, from a real package: tests/packaging/scorm.test.ts.)
import { afterEach, describe, expect, it } from 'vitest';
import { startScormBridge } from '../../web/src/scorm/bridge.js';

/** A SCORM 2004 API that keeps what is written. */
function recordingApi() {
  const store: Record<string, string> = {};
  const calls: string[] = [];
  return {
    store,
    calls,
    Initialize: () => (calls.push('Initialize'), 'true'),
    Terminate: () => (calls.push('Terminate'), 'true'),
    GetValue: (k: string) => store[k] ?? '',
    SetValue: (k: string, v: string) => ((store[k] = v), 'true'),
    Commit: () => (calls.push('Commit'), 'true'),
    GetLastError: () => '0',
  };
}

const frames: HTMLIFrameElement[] = [];
afterEach(() => {
  for (const f of frames.splice(0)) f.remove();
  delete (window as unknown as { API_1484_11?: unknown }).API_1484_11;
});

async function framedPage(body: string): Promise<Window> {
  const frame = document.createElement('iframe');
  frames.push(frame);
  frame.srcdoc = `<!doctype html><html lang="en"><head><title>t</title></head><body>${body}</body></html>`;
  const loaded = new Promise((resolve) => frame.addEventListener('load', resolve, { once: true }));
  document.body.append(frame);
  await loaded;
  return frame.contentWindow!;
}

const answerDetail = { type: 'multiply', seed: 1, level: 1, correct: true, score: 1, attempts: 1, diagnoses: [], statement: { result: { response: '1 + i', duration: 'PT3S' } } };

describe('the SCORM bridge', () => {
  it('scores a page with a set by the set: an answer inside it writes its interaction, not a score or a status', async () => {
    const api = recordingApi();
    (window as unknown as { API_1484_11: unknown }).API_1484_11 = api;
    const win = await framedPage('<quatlab-exercise-set><quatlab-exercise type="multiply" seed="1"></quatlab-exercise></quatlab-exercise-set>');
    const bridge = startScormBridge(win, { version: '2004', mastery: 0.8 });
    expect(bridge, 'the API found in the parent').toBeDefined();
    const fire = (type: string, detail: unknown) => win.document.querySelector(type === 'quatlab-answer' ? 'quatlab-exercise' : 'quatlab-exercise-set')!
      .dispatchEvent(new CustomEvent(type, { bubbles: true, composed: true, detail }));

    fire('quatlab-answer', answerDetail);
    expect(api.store['cmi.interactions.0.id']).toBe('multiply-1-L1');
    expect(api.store['cmi.interactions.0.latency']).toBe('PT3S');
    expect(api.store['cmi.score.scaled'], 'no score before the set says one').toBeUndefined();
    expect(api.store['cmi.completion_status'], 'the status the bridge set on start').toBe('incomplete');

    fire('quatlab-set-progress', { score: 1, maxScore: 3, scaled: 1 / 3, passed: false, exercises: [] });
    expect([api.store['cmi.score.scaled'], api.store['cmi.score.raw'], api.store['cmi.score.max'], api.store['cmi.completion_status'], api.store['cmi.success_status']]).toEqual(['0.3333', '1', '3', 'incomplete', 'unknown']);
    fire('quatlab-set-complete', { score: 2, maxScore: 3, scaled: 2 / 3, passed: false, exercises: [] });
    expect([api.store['cmi.score.scaled'], api.store['cmi.completion_status'], api.store['cmi.success_status']]).toEqual(['0.6667', 'completed', 'failed']);

    bridge!.finish();
    expect(api.store['cmi.exit']).toBe('normal');
    expect(api.calls.filter((c) => c === 'Terminate')).toEqual(['Terminate']);
    expect(api.calls.filter((c) => c === 'Commit').length, 'a commit after each event').toBeGreaterThanOrEqual(4);
  });

  it('does nothing without an LMS API', async () => {
    const win = await framedPage('<quatlab-exercise type="multiply" seed="1"></quatlab-exercise>');
    expect(startScormBridge(win, { version: '1.2' })).toBeUndefined();
  });
});
