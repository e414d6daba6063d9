// What the SCORM bridge keeps and scores (web/src/scorm/tracker.ts), and the SCORM time
// formats it writes (web/src/scorm/lms.ts): the mean of the plain exercises, a set's own
// score, suspend_data within 1.2's 4,096 characters, resume, and garbage ignored.
import { describe, expect, it } from 'vitest';
import { SUSPEND_LIMIT, Tracker, interactionId } from '../../web/src/scorm/tracker.js';
import { findApi, interval2004, learnerResponse2004, time2004, timespan12 } from '../../web/src/scorm/lms.js';

const answer = (type: string, seed: number, correct: boolean, score = correct ? 1 : 0, diagnoses: string[] = []) =>
  ({ type, seed, level: 1, correct, score, attempts: 1, diagnoses: diagnoses.map((code) => ({ code })) });

describe('the tracker', () => {
  it('scores the plain exercises by their mean, an unanswered one as 0, each by its best answer', () => {
    const t = new Tracker(3);
    t.answer(answer('multiply', 3, false), 0);
    expect(t.score()).toMatchObject({ raw: 0, max: 3, scaled: 0, complete: false, answered: 1 });
    t.answer(answer('multiply', 3, true), 0);
    t.answer(answer('multiply', 3, false), 0);
    t.answer(answer('inverse', 4, false, 0.5), 1);
    expect(t.score()).toMatchObject({ raw: 1.5, max: 3, scaled: 0.5, complete: false, answered: 2 });
    t.answer(answer('compose', 9, true), 2);
    expect(t.score()).toMatchObject({ raw: 2.5, scaled: 2.5 / 3, complete: true });
    expect(t.records.map((r) => [r.id, r.interaction])).toEqual([['multiply-3-L1', 0], ['inverse-4-L1', 1], ['compose-9-L1', 2]]);
  });

  it('keeps one record and interaction per plain exercise when it shows a new problem', () => {
    const t = new Tracker(1);
    t.answer(answer('multiply', 3, true), 0);
    const r = t.answer(answer('multiply', 8, false, 0, ['order-reversed']), 0);
    expect(t.records.length).toBe(1);
    expect([r.id, r.interaction, r.best, r.correct, r.diagnoses]).toEqual(['multiply-8-L1', 0, 1, false, ['order-reversed']]);
  });

  it("takes a set's score over the mean", () => {
    const t = new Tracker(0);
    t.answer(answer('multiply', 3, true));
    t.set = { score: 3, maxScore: 5, scaled: 0.6, complete: true };
    expect(t.score()).toMatchObject({ raw: 3, max: 5, scaled: 0.6, complete: true });
  });

  it('writes suspend_data that resumes to the same records, seeds and set', () => {
    const t = new Tracker(2);
    t.answer(answer('multiply', 3, true), 0);
    t.answer(answer('rotate-vector', 77, false, 0.5, ['no-half-angle', 'order-reversed']), 1);
    t.seeds = [null, 77];
    t.set = { score: 1, maxScore: 2, scaled: 0.5, complete: false };
    const back = new Tracker(2);
    back.resume(t.suspendData(SUSPEND_LIMIT['1.2']));
    expect(back.records).toEqual(t.records);
    expect(back.seeds).toEqual([null, 77]);
    expect(back.set).toEqual(t.set);
  });

  it("stays within SCORM 1.2's 4,096 characters with many exercises, keeping the first ones", () => {
    const t = new Tracker(300);
    for (let i = 0; i < 300; i++) t.answer(answer('quaternion-to-axis-angle', 4_000_000_000 + i, false, 0, ['angle-not-halved', 'axis-not-normalized']), i);
    const text = t.suspendData(SUSPEND_LIMIT['1.2']);
    expect(text.length).toBeLessThanOrEqual(4096);
    const back = new Tracker(300);
    back.resume(text);
    expect(back.records.length).toBeGreaterThan(20);
    expect(back.records).toEqual(t.records.slice(0, back.records.length));
  });

  it('gives the exercises whose interactions the LMS did not keep new indices after those it kept', () => {
    const t = new Tracker(3);
    t.answer(answer('multiply', 3, true), 0);
    t.answer(answer('multiply', 4, true), 1);
    const back = new Tracker(3);
    back.resume(t.suspendData(4096));
    back.keepInteractions(1);
    expect(back.answer(answer('multiply', 5, true), 2).interaction, 'a new exercise').toBe(1);
    expect(back.answer(answer('multiply', 4, true), 1).interaction, 'one the LMS lost').toBe(2);
    expect(back.answer(answer('multiply', 3, true), 0).interaction, 'one it kept').toBe(0);
  });

  it('ignores suspend_data it did not write', () => {
    for (const text of ['', 'viewed=1,2,3', '{"v":2,"r":[]}', '{"v":1,"r":[["p0","x",-1,1,1,1,1,0,""],5,null]}', 'null']) {
      const t = new Tracker(1);
      t.resume(text);
      expect(t.records, text).toEqual([]);
    }
  });

  it('makes interaction ids that are SCORM 1.2 identifiers', () => {
    expect(interactionId('rotate-vector', 7, 2)).toBe('rotate-vector-7-L2');
    expect(interactionId('a b/c', 1, 1)).toBe('a_b_c-1-L1');
  });
});

describe("finding the LMS's API as the run-time spec says", () => {
  // Windows as plain objects: a top window is its own parent.
  const win = (props: Record<string, unknown> = {}, parent?: object) => {
    const w: Record<string, unknown> = { ...props, opener: null };
    w.parent = parent ?? w;
    w.top = parent ? (parent as { top: unknown }).top : w;
    return w;
  };
  const as = (w: object) => w as unknown as Window;

  it('up the parent chain, each version by its own name', () => {
    const api12 = { LMSInitialize() {} };
    const api2004 = { Initialize() {} };
    const lms = win({ API: api12 });
    const middle = win({ API_1484_11: api2004 }, lms);
    const sco = win({}, middle);
    expect(findApi(as(sco), '1.2')).toBe(api12);
    expect(findApi(as(sco), '2004')).toBe(api2004);
    expect(findApi(as(win()), '1.2')).toBeUndefined();
  });

  it("then up the opener's chain (an LMS that opens the SCO in a new window)", () => {
    const api = { Initialize() {} };
    const lmsTop = win({ API_1484_11: api });
    const lmsFrame = win({}, lmsTop);
    const popup = win();
    popup.opener = lmsFrame;
    const sco = win({}, popup);
    expect(findApi(as(sco), '2004')).toBe(api);
  });

  it('stops at a frame of another origin (its properties throw) instead of failing', () => {
    const foreign = win();
    Object.defineProperty(foreign, 'API', { get() { throw new DOMException('Blocked a frame', 'SecurityError'); } });
    const sco = win({}, foreign);
    expect(findApi(as(sco), '1.2')).toBeUndefined();
  });
});

describe('SCORM times', () => {
  it('1.2 CMITimespan, 2004 timeinterval and time', () => {
    expect(timespan12(0)).toBe('0000:00:00.00');
    expect(timespan12(3725.456)).toBe('0001:02:05.46');
    expect(timespan12(59.999)).toBe('0000:00:59.99');
    expect(interval2004(61.234)).toBe('PT61.23S');
    expect(time2004(new Date('2026-12-19T23:10:05.123Z'))).toBe('2026-12-19T23:10:05.12Z');
  });

  it('2004 fill-in responses: each part within 250 characters, none read as a {…} delimiter', () => {
    expect(learnerResponse2004('1 - i[,]2[,](1 - i)/4')).toBe('1 - i[,]2[,](1 - i)/4');
    expect(learnerResponse2004(`{1, 2}[,]${'7'.repeat(300)}`)).toBe(` {1, 2}[,]${'7'.repeat(250)}`);
  });
});
