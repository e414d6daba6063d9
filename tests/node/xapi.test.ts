// xAPI statements (web/src/scorm/xapi.ts): every kind the exercises and sets carry is valid
// xAPI 1.0.3 by xapi-validation (Learning Locker's validator), and a host forwards them with
// @xapi/xapi to a record-store endpoint (a tiny HTTP server here, as an LRS receives them).
import http from 'node:http';
import type { AddressInfo } from 'node:net';
import XAPI from '@xapi/xapi';
import * as validation from 'xapi-validation';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { DIAGNOSES_EXTENSION, answerStatement, isoDuration, setStatement, type XapiStatement } from '../../web/src/scorm/xapi.js';

// A CommonJS module with a default export: the function itself or under `default`.
type Validate = (data: unknown) => { message?: string; path?: string[] }[];
const validateStatement: Validate = ((validation as unknown as { default: Validate | { default: Validate } }).default as { default?: Validate }).default
  ?? ((validation as unknown as { default: Validate }).default);
const problems = (s: unknown) => validateStatement(s).map((w) => `${(w.path ?? []).join('.')}: ${w.message ?? JSON.stringify(w)}`);

const PAGE = 'https://course.example.org/week-1/quiz.html?attempt=2#top';
const right = answerStatement({ type: 'multiply', seed: 3, level: 1, correct: true, score: 1, diagnoses: [], response: ['1 + 2i - j + 0k'], durationMs: 12_345 }, PAGE);
const wrong = answerStatement({ type: 'rotate-vector', seed: 7, level: 2, correct: false, score: 0.5, diagnoses: [{ code: 'order-reversed' }, { code: 'no-half-angle' }], response: ['(1, 0, 0)', '(0, 1, 0)'], durationMs: 61_000 }, PAGE);
const set = { score: 2, maxScore: 3, scaled: 2 / 3, exercises: [{ diagnoses: [{ code: 'order-reversed' }] }, { diagnoses: [] }, { diagnoses: [{ code: 'order-reversed' }, { code: 'sign' }] }] };
const KINDS: Record<string, XapiStatement> = {
  'answered (right)': right,
  'answered (wrong, with diagnoses)': wrong,
  'set completed': setStatement({ ...set, passed: false }, PAGE, 300_000, 'completed'),
  'set passed': setStatement({ ...set, passed: true }, PAGE, 300_000),
  'set failed': setStatement({ ...set, passed: false }, PAGE, 300_000),
};

describe('xAPI statements', () => {
  for (const [kind, statement] of Object.entries(KINDS)) {
    it(`${kind}: valid xAPI 1.0.3 by xapi-validation`, () => {
      expect(problems(statement)).toEqual([]);
    });
  }

  it('the validator can fail: a scaled score above 1, a verb without an IRI, no actor', () => {
    expect(problems({ ...right, result: { ...right.result, score: { ...right.result.score, scaled: 1.5 } } }).length).toBeGreaterThan(0);
    expect(problems({ ...right, verb: { id: 'answered', display: { en: 'answered' } } }).length).toBeGreaterThan(0);
    const { actor: _, ...anonymous } = right;
    expect(problems(anonymous).length).toBeGreaterThan(0);
  });

  it('say what was answered: verb, activity from the page (no query or fragment) with type and seed, score, success, response, duration, diagnoses', () => {
    expect(wrong.verb.id).toBe('http://adlnet.gov/expapi/verbs/answered');
    expect(wrong.object.id).toBe('https://course.example.org/week-1/quiz.html#quatlab-exercise/rotate-vector/7');
    expect(wrong.result).toEqual({
      score: { scaled: 0.5, raw: 0.5, min: 0, max: 1 },
      success: false,
      completion: true,
      response: '(1, 0, 0)[,](0, 1, 0)',
      duration: 'PT61S',
      extensions: { [DIAGNOSES_EXTENSION]: ['order-reversed', 'no-half-angle'] },
    });
    expect(KINDS['set passed'].verb.id).toBe('http://adlnet.gov/expapi/verbs/passed');
    expect(KINDS['set failed'].verb.id).toBe('http://adlnet.gov/expapi/verbs/failed');
    expect(KINDS['set completed'].verb.id).toBe('http://adlnet.gov/expapi/verbs/completed');
    expect(KINDS['set passed'].result.extensions[DIAGNOSES_EXTENSION], 'each code once').toEqual(['order-reversed', 'sign']);
    expect(isoDuration(12_345)).toBe('PT12.35S');
    expect(answerStatement({ ...right.result, type: 'multiply', seed: 1, level: 1, correct: true, score: 1, diagnoses: [], response: [], durationMs: 1 }, 'about:srcdoc').object.id).toBe('urn:quatlab:page#quatlab-exercise/multiply/1');
  });
});

describe('a host forwarding statements to a record store with @xapi/xapi', () => {
  const received: { method: string; url: string; version: string | undefined; auth: string | undefined; body: unknown }[] = [];
  let server: http.Server;
  let endpoint: string;
  beforeAll(async () => {
    server = http.createServer((req, res) => {
      let body = '';
      req.on('data', (c) => (body += c));
      req.on('end', () => {
        received.push({ method: req.method!, url: req.url!, version: req.headers['x-experience-api-version'] as string | undefined, auth: req.headers.authorization, body: body ? JSON.parse(body) : undefined });
        res.writeHead(200, { 'content-type': 'application/json' }).end(JSON.stringify([`00000000-0000-4000-8000-00000000000${received.length}`]));
      });
    });
    await new Promise<void>((resolve) => server.listen(0, '127.0.0.1', resolve));
    endpoint = `http://127.0.0.1:${(server.address() as AddressInfo).port}/xapi/`;
  });
  afterAll(() => new Promise<void>((resolve) => server.close(() => resolve())));

  it('each statement arrives as sent, with the learner the host put in', async () => {
    const xapi = new XAPI({ endpoint, auth: XAPI.toBasicAuth('course-host', 'secret'), version: '1.0.3' });
    const learner = { objectType: 'Agent' as const, account: { homePage: 'https://lms.example.org', name: 'student-42' } };
    const sent = Object.values(KINDS).map((s) => ({ ...s, actor: learner }));
    for (const statement of sent) await xapi.sendStatement({ statement: statement as never });
    expect(received.map((r) => `${r.method} ${r.url}`)).toEqual(sent.map(() => 'POST /xapi/statements'));
    expect(received.every((r) => r.version === '1.0.3' && r.auth === XAPI.toBasicAuth('course-host', 'secret'))).toBe(true);
    expect(received.map((r) => r.body)).toEqual(sent);
    for (const r of received) expect(problems(r.body)).toEqual([]);
  });
});
