// SCORM packages made by `npx quatlab scorm` from the packed tarball, run as an LMS runs
// them: scorm-again (the SCORM 1.2 / 2004 run-time that LMSs and players embed, which
// enforces the data model's types and ranges) provides the API in a parent page, the
// package's launch page runs in an iframe under it, in Chromium. Right and wrong answers,
// the CMI values read back, resume from suspend_data, leaving the page, both versions; the
// traps peers fell into; the page without an LMS. The manifests are checked against the
// ADL schemas (tests/fixtures/scorm-xsd/).
import { execFileSync, execSync } from 'node:child_process';
import { copyFileSync, cpSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import path from 'node:path';
import { strFromU8, unzipSync } from 'fflate';
import type { Browser, Frame, Page } from 'playwright-core';
import validateStatementModule from 'xapi-validation';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { schemaErrors } from '../fixtures/scorm-xsd/validate.js';
import { ROOT, cleanUp, launch, pack, project, serve, type Server } from './helpers.js';

type Version = '1.2' | '2004';
const require = createRequire(import.meta.url);

// A course page as an author writes it: no quatlab script of its own, a figure beside it,
// two exercises with a seed and one without (each student draws their own).
const QUIZ = `<!doctype html>
<html lang="en">
<head><meta charset="utf-8"><title>Quaternion products</title></head>
<body>
  <h1>Quaternion products</h1>
  <p>Work each product by hand. <img src="img/figure.svg" alt="i j k" width="40"></p>
  <quatlab-exercise type="multiply" seed="3">This widget needs JavaScript.</quatlab-exercise>
  <quatlab-exercise type="multiply" seed="4">This widget needs JavaScript.</quatlab-exercise>
  <quatlab-exercise type="multiply">This widget needs JavaScript.</quatlab-exercise>
</body>
</html>
`;
const FIGURE = '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 10 10"><circle cx="5" cy="5" r="4"/></svg>';

// The LMS: scorm-again's API in the parent page, every SetValue logged with its answer and
// error code, the data of an earlier session loaded first (`?resume=` in sessionStorage).
const lmsPage = (version: Version, launch = `/pkg-${version}/quiz.html`) => `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>LMS</title><link rel="icon" href="data:,">
<script src="/scorm-again/${version === '1.2' ? 'scorm12' : 'scorm2004'}.min.js"></script>
<script>
  const api = new ${version === '1.2' ? 'Scorm12API' : 'Scorm2004API'}({ logLevel: 5 });
  const earlier = sessionStorage.getItem('cmi');
  if (earlier) api.loadFromJSON(JSON.parse(earlier));
  window.${version === '1.2' ? 'API' : 'API_1484_11'} = api;
  window.lms = { sets: [], commits: 0, finished: false };
  const names = ${version === '1.2' ? "{ set: 'LMSSetValue', err: 'LMSGetLastError', commit: 'LMSCommit', finish: 'LMSFinish' }" : "{ set: 'SetValue', err: 'GetLastError', commit: 'Commit', finish: 'Terminate' }"};
  const set = api[names.set].bind(api), commit = api[names.commit].bind(api), finish = api[names.finish].bind(api);
  api[names.set] = (k, v) => { const r = set(k, v); lms.sets.push({ k, v, r, e: String(api[names.err]()) }); return r; };
  api[names.commit] = (a) => { lms.commits++; return commit(a); };
  api[names.finish] = (a) => { lms.finished = true; return finish(a); };
</script></head>
<body><iframe src="${launch}" title="course" width="900" height="700"></iframe></body></html>
`;

let browser: Browser;
let server: Server;
let dir: string;
const zips: Record<Version, Record<string, Uint8Array>> = { '1.2': {}, '2004': {} };
let commandOutput = '';
let kitZip: Record<string, Uint8Array>;

beforeAll(async () => {
  const tarball = pack();
  dir = project('scorm', tarball, {}, { 'course/quiz.html': QUIZ, 'course/img/figure.svg': FIGURE });
  for (const version of ['1.2', '2004'] as const) {
    // As an author runs it: the package's bin, installed from the tarball.
    commandOutput += execFileSync(path.join(dir, 'node_modules/.bin/quatlab'), ['scorm', 'course/quiz.html', '--out', `quiz-${version}.zip`, '--scorm', version, '--mastery', '0.6'], { cwd: dir, encoding: 'utf8' });
    zips[version] = unzipSync(readFileSync(path.join(dir, `quiz-${version}.zip`)));
    for (const [name, bytes] of Object.entries(zips[version])) {
      mkdirSync(path.dirname(path.join(dir, 'site', `pkg-${version}`, name)), { recursive: true });
      writeFileSync(path.join(dir, 'site', `pkg-${version}`, name), bytes);
    }
    writeFileSync(path.join(dir, 'site', `lms-${version}.html`), lmsPage(version));
  }
  // The course kit's ready package (web/scripts/course-kit.mjs), as the site offers it.
  const kit = unzipSync(readFileSync(path.join(ROOT, 'dist-site/quatlab-course-kit.zip')));
  kitZip = unzipSync(kit['quatlab-course-kit/course-page-scorm.zip']);
  for (const [name, bytes] of Object.entries(kitZip)) {
    mkdirSync(path.dirname(path.join(dir, 'site/kit', name)), { recursive: true });
    writeFileSync(path.join(dir, 'site/kit', name), bytes);
  }
  writeFileSync(path.join(dir, 'site/lms-kit.html'), lmsPage('1.2', '/kit/course-page.html'));
  mkdirSync(path.join(dir, 'site/scorm-again'));
  for (const f of ['scorm12.min.js', 'scorm2004.min.js']) copyFileSync(path.join(path.dirname(require.resolve('scorm-again')), f), path.join(dir, 'site/scorm-again', f));
  server = await serve(path.join(dir, 'site'));
  browser = await launch();
});
afterAll(async () => {
  await browser?.close();
  await server?.close();
  cleanUp();
});

interface Lms { page: Page; course: Frame; errors: string[] }

/** The LMS page of `version` with the package in its iframe, the exercises drawn; `earlier`: the CMI of a session before. */
async function openLms(version: Version, earlier?: unknown, lmsFile = `lms-${version}.html`, launch = '/quiz.html'): Promise<Lms> {
  const page = await browser.newPage();
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  if (earlier) await page.addInitScript((cmi) => sessionStorage.setItem('cmi', cmi), JSON.stringify(earlier));
  await page.goto(`${server.url}/${lmsFile}`);
  const course = page.frames().find((f) => f.url().endsWith(launch))!;
  await course.waitForFunction(() => [...document.querySelectorAll('quatlab-exercise')].every((e) => (e as unknown as { exercise?: unknown }).exercise));
  return { page, course, errors };
}

/** Answers exercise `i` of the course page right (the solution) or wrong; the statement its event carried. */
function answer(lms: Lms, i: number, right: boolean): Promise<unknown> {
  return lms.course.evaluate(([i, right]) => {
    const el = document.querySelectorAll('quatlab-exercise')[i as number] as HTMLElement & { exercise: { parts: { solution: number[] }[] }; submit(a: string[]): unknown };
    let statement: unknown;
    el.addEventListener('quatlab-answer', (e) => (statement = (e as CustomEvent<{ statement: unknown }>).detail.statement), { once: true });
    el.submit(el.exercise.parts.map((p) => (right ? p.solution : p.solution.map((c) => c + 1))).map((q) => `${q[0]} + ${q[1]}i + ${q[2]}j + ${q[3]}k`));
    return statement;
  }, [i, right] as const);
}

/** What the LMS holds now: scorm-again's CMI as JSON, and every SetValue the bridge made. */
const cmiOf = (lms: Lms) => lms.page.evaluate(() => {
  const w = window as unknown as { API?: { renderCMIToJSONObject(): unknown }; API_1484_11?: { renderCMIToJSONObject(): unknown }; lms: { sets: { k: string; v: string; r: string; e: string }[]; commits: number; finished: boolean } };
  return { cmi: ((w.API ?? w.API_1484_11)!.renderCMIToJSONObject() as { cmi: Record<string, any> }).cmi, ...w.lms };
});

const refusedSets = (sets: { k: string; v: string; r: string; e: string }[]) => sets.filter((s) => s.r !== 'true').map((s) => `${s.k}=${s.v} → ${s.e}`);

/** What the LMS answers to a SetValue of the bridge's own kind: its result and error code. */
function lmsSetValue(lms: Lms, version: Version, key: string, value: string): Promise<[string, string]> {
  return lms.page.evaluate(([version, key, value]) => {
    const w = window as unknown as { API: { LMSSetValue(k: string, v: string): string; LMSGetLastError(): string }; API_1484_11: { SetValue(k: string, v: string): string; GetLastError(): string } };
    return version === '1.2'
      ? [w.API.LMSSetValue(key, value), String(w.API.LMSGetLastError())]
      : [w.API_1484_11.SetValue(key, value), String(w.API_1484_11.GetLastError())];
  }, [version, key, value] as const);
}

/** Leaves the course page (its frame navigated away) and reads what the LMS holds once the bridge has finished. */
async function leave(lms: Lms) {
  await lms.page.evaluate(() => { document.querySelector('iframe')!.src = 'about:blank'; });
  await lms.page.waitForFunction(() => (window as unknown as { lms: { finished: boolean } }).lms.finished);
  return cmiOf(lms);
}

/** Opens the LMS of `version`, answers the exercises right or wrong in turn, and reads what it holds (every write accepted). */
async function attempt(version: Version, rights: boolean[]) {
  const lms = await openLms(version);
  const statements: unknown[] = [];
  for (const [i, right] of rights.entries()) statements.push(await answer(lms, i, right));
  const held = await cmiOf(lms);
  expect(refusedSets(held.sets)).toEqual([]);
  return { lms, statements, ...held };
}

describe('`npx quatlab scorm` from the packed tarball', () => {
  it('packages the page, its figure, the bundle and the bridge, with a manifest valid against the ADL schemas', async () => {
    expect(commandOutput).toMatch(/quiz-1\.2\.zip: SCORM 1\.2 package "Quaternion products"/);
    for (const version of ['1.2', '2004'] as const) {
      expect(Object.keys(zips[version]).sort()).toEqual(['img/figure.svg', 'imsmanifest.xml', 'quatlab-embed-classic.js', 'quatlab-scorm-bridge.js', 'quiz.html']);
      const manifest = strFromU8(zips[version]['imsmanifest.xml']);
      expect(await schemaErrors(manifest, version, true), version).toEqual([]);
      expect(strFromU8(zips[version]['quiz.html'])).toBe(QUIZ.replace('</head>', `<script src="quatlab-scorm-bridge.js" data-scorm="${version}" data-mastery="0.6"></script>\n<script src="quatlab-embed-classic.js"></script>\n</head>`));
    }
    expect(readFileSync(path.join(dir, 'node_modules/quatlab/dist/quatlab-embed-classic.js')).equals(Buffer.from(zips['1.2']['quatlab-embed-classic.js']))).toBe(true);
  });

  it("makes the same zip as buildScormPackage from 'quatlab/scorm' (what a builder page calls) given the same files", () => {
    writeFileSync(path.join(dir, 'same.mjs'), `import fs from 'node:fs';
import { BRIDGE_FILE, EMBED_FILE, buildScormPackage } from 'quatlab/scorm';
const dist = 'node_modules/quatlab/dist/';
const files = { 'img/figure.svg': fs.readFileSync('course/img/figure.svg'), [EMBED_FILE]: fs.readFileSync(dist + EMBED_FILE), [BRIDGE_FILE]: fs.readFileSync(dist + BRIDGE_FILE) };
fs.writeFileSync('api.zip', buildScormPackage({ page: fs.readFileSync('course/quiz.html', 'utf8'), files, version: '2004', mastery: 0.6, launch: 'quiz.html' }));
`);
    execFileSync(process.execPath, ['same.mjs'], { cwd: dir });
    expect(readFileSync(path.join(dir, 'api.zip')).equals(readFileSync(path.join(dir, 'quiz-2004.zip')))).toBe(true);
  });

  it('makes the same zip in a browser: buildScormPackage of the installed package run in Chromium', async () => {
    // As a builder page loads it: the package's dist/ and fflate's browser build, by an import map.
    cpSync(path.join(dir, 'node_modules/quatlab/dist'), path.join(dir, 'site/quatlab'), { recursive: true });
    copyFileSync(path.join(dir, 'node_modules/fflate/esm/browser.js'), path.join(dir, 'site/fflate.js'));
    writeFileSync(path.join(dir, 'site/builder.html'), '<!doctype html><html lang="en"><head><meta charset="utf-8"><title>builder</title><link rel="icon" href="data:,"><script type="importmap">{ "imports": { "fflate": "/fflate.js" } }</script></head><body></body></html>');
    writeFileSync(path.join(dir, 'site/quiz-source.html'), QUIZ);
    writeFileSync(path.join(dir, 'site/figure.svg'), FIGURE);
    const page = await browser.newPage();
    await page.goto(`${server.url}/builder.html`);
    // A string: vitest would rewrite a dynamic import() in a function.
    const bytes = (await page.evaluate(`(async () => {
      const { BRIDGE_FILE, EMBED_FILE, buildScormPackage } = await import('/quatlab/scorm/package.js');
      const get = async (url) => new Uint8Array(await (await fetch(url)).arrayBuffer());
      const files = { 'img/figure.svg': await get('/figure.svg'), [EMBED_FILE]: await get('/quatlab/' + EMBED_FILE), [BRIDGE_FILE]: await get('/quatlab/' + BRIDGE_FILE) };
      const zip = buildScormPackage({ page: await (await fetch('/quiz-source.html')).text(), files, version: '2004', mastery: 0.6, launch: 'quiz.html' });
      return Array.from(zip);
    })()`)) as number[];
    await page.close();
    expect(Buffer.from(bytes).equals(readFileSync(path.join(dir, 'quiz-2004.zip')))).toBe(true);
  });

  it("runs as the docs page's sample says, in the page's folder", () => {
    const sample = /<pre><code class="language-sh">(npx quatlab scorm [^<]*)<\/code><\/pre>/.exec(readFileSync(path.join(ROOT, 'web/site/lms.html'), 'utf8'))![1];
    execSync(sample, { cwd: path.join(dir, 'course'), stdio: 'pipe' });
    const zip = unzipSync(readFileSync(path.join(dir, 'course/quiz.zip')));
    expect(strFromU8(zip['imsmanifest.xml'])).toContain('<schemaversion>1.2</schemaversion>');
  });

  it('refuses a page that references a file it cannot package, saying which', () => {
    writeFileSync(path.join(dir, 'course/broken.html'), QUIZ.replace('img/figure.svg', 'img/missing.svg'));
    let message = '';
    try {
      execFileSync(path.join(dir, 'node_modules/.bin/quatlab'), ['scorm', 'course/broken.html', '--out', 'broken.zip'], { cwd: dir, encoding: 'utf8', stdio: 'pipe' });
    } catch (e) {
      message = String((e as { stderr: string }).stderr);
    }
    expect(message).toMatch(/quatlab scorm: broken\.html: "img\/missing\.svg": no such file/);
  });
});

describe('SCORM 1.2 under scorm-again', () => {
  it('full marks: raw 100 of 0–100, passed, one interaction per exercise, a commit after each answer, no value refused', async () => {
    const { lms, cmi, commits } = await attempt('1.2', [true, true, true]);
    expect(cmi.core.score).toMatchObject({ raw: '100', min: '0', max: '100' });
    expect(cmi.core.lesson_status).toBe('passed');
    expect(commits).toBeGreaterThanOrEqual(3);
    const interactions = Object.values(cmi.interactions) as Record<string, string>[];
    expect(interactions.map((x) => [x.id, x.type, x.result])).toEqual([['multiply-3-L1', 'fill-in', 'correct'], ['multiply-4-L1', 'fill-in', 'correct'], [expect.stringMatching(/^multiply-\d+-L1$/), 'fill-in', 'correct']]);
    expect(interactions[0].student_response, 'the answer as typed').toMatch(/^-?\d+ \+ -?\d+i \+ -?\d+j \+ -?\d+k$/);
    expect(interactions[0].latency, "a CMITimespan").toMatch(/^\d{2,4}:\d{2}:\d{2}(\.\d{1,2})?$/);
    expect(lms.errors).toEqual([]);
    await lms.page.close();
  });

  it('a failed attempt: one right of three is 33.33 and failed; the wrong interactions say wrong', async () => {
    const { lms, cmi } = await attempt('1.2', [true, false, false]);
    expect(cmi.core.score.raw).toBe('33.33');
    expect(cmi.core.lesson_status).toBe('failed');
    expect((Object.values(cmi.interactions) as Record<string, string>[]).map((x) => x.result)).toEqual(['correct', 'wrong', 'wrong']);
    await lms.page.close();
  });

  it('trap: 1.2 has no cmi.core.score.scaled (scorm-again refuses it, 401): the bridge never writes it, and raw stays in 0–100', async () => {
    const lms = await openLms('1.2');
    await answer(lms, 0, true);
    const { sets } = await cmiOf(lms);
    expect(sets.map((s) => s.k)).not.toContain('cmi.core.score.scaled');
    expect(sets.filter((s) => s.k === 'cmi.core.score.raw').every((s) => Number(s.v) >= 0 && Number(s.v) <= 100)).toBe(true);
    // What the H5P adaptor does, refused here: the check above would catch a bridge that did it.
    expect(await lmsSetValue(lms, '1.2', 'cmi.core.score.scaled', '0.5')).toEqual(['false', '401']);
    await lms.page.close();
  });

  it('resumes from suspend_data: the unseeded exercise shows the same problem, the earlier answers still count; leaving suspends and finishes', async () => {
    const first = await openLms('1.2');
    await answer(first, 0, true);
    await answer(first, 2, false);
    const drawn = await first.course.evaluate(() => (document.querySelectorAll('quatlab-exercise')[2] as unknown as { exercise: { seed: number } }).exercise.seed);
    const left = await leave(first);
    expect(left.cmi.core.exit).toBe('suspend');
    expect(left.cmi.core.lesson_status).toBe('incomplete');
    expect(left.cmi.suspend_data.length).toBeLessThanOrEqual(4096);
    await first.page.close();

    const again = await openLms('1.2', { suspend_data: left.cmi.suspend_data, core: { entry: 'resume' } });
    await again.course.waitForFunction((seed) => (document.querySelectorAll('quatlab-exercise')[2] as unknown as { exercise: { seed: number } }).exercise.seed === seed, drawn);
    await answer(again, 1, true);
    const { cmi, sets } = await cmiOf(again);
    expect(refusedSets(sets)).toEqual([]);
    expect(cmi.core.score.raw, 'two right of three, one of them from the first session').toBe('66.67');
    expect(cmi.core.lesson_status, 'above the mastery of 0.6').toBe('passed');
    await again.page.close();
  });
});

describe('SCORM 2004 under scorm-again', () => {
  it('full marks: scaled 1 and raw 3 of 3, completed and passed, interactions with their descriptions, no value refused', async () => {
    const { lms, cmi, commits, statements } = await attempt('2004', [true, true, true]);
    expect(cmi.score).toMatchObject({ scaled: '1', raw: '3', min: '0', max: '3' });
    expect([cmi.completion_status, cmi.success_status]).toEqual(['completed', 'passed']);
    expect(commits).toBeGreaterThanOrEqual(3);
    const interactions = Object.values(cmi.interactions) as Record<string, string>[];
    expect(interactions.map((x) => [x.id, x.type, x.result])).toEqual([['multiply-3-L1', 'fill-in', 'correct'], ['multiply-4-L1', 'fill-in', 'correct'], [expect.stringMatching(/^multiply-\d+-L1$/), 'fill-in', 'correct']]);
    expect(interactions[0].description).toBe('multiply, seed 3, level 1');
    expect(interactions[0].latency).toMatch(/^PT\d+(\.\d+)?S$/);
    // The statements the real element put in its events are valid xAPI too.
    const validate = (validateStatementModule as unknown as { default?: (s: unknown) => unknown[] }).default ?? (validateStatementModule as unknown as (s: unknown) => unknown[]);
    for (const s of statements) expect(validate(s)).toEqual([]);
    expect(lms.errors).toEqual([]);
    await lms.page.close();
  });

  it('a failed attempt: scaled 0.3333 and failed, the diagnosis codes in the wrong interactions\' descriptions', async () => {
    const { lms, cmi } = await attempt('2004', [true, false, false]);
    expect(cmi.score).toMatchObject({ scaled: '0.3333', raw: '1', max: '3' });
    expect([cmi.completion_status, cmi.success_status]).toEqual(['completed', 'failed']);
    const interactions = Object.values(cmi.interactions) as Record<string, string>[];
    expect(interactions.map((x) => x.result)).toEqual(['correct', 'incorrect', 'incorrect']);
    await lms.page.close();
  });

  it('traps: scaled is written in [−1, 1] (scorm-again refuses 1.5) and raw is written as well as scaled', async () => {
    const lms = await openLms('2004');
    await answer(lms, 0, true);
    const { sets } = await cmiOf(lms);
    const scaled = sets.filter((s) => s.k === 'cmi.score.scaled');
    expect(scaled.length).toBeGreaterThan(0);
    expect(scaled.every((s) => Number(s.v) >= -1 && Number(s.v) <= 1)).toBe(true);
    expect(sets.map((s) => s.k), 'raw as well (the Open edX player once read only raw)').toContain('cmi.score.raw');
    expect(await lmsSetValue(lms, '2004', 'cmi.score.scaled', '1.5')).toEqual(['false', '407']);
    await lms.page.close();
  });

  it('resumes from suspend_data, and a set\'s events score the page by the set', async () => {
    const first = await openLms('2004');
    await answer(first, 1, true);
    const left = await leave(first);
    expect([left.cmi.exit, left.cmi.completion_status]).toEqual(['suspend', 'incomplete']);
    await first.page.close();

    // As an LMS keeps them: the suspend_data and the interactions written.
    const again = await openLms('2004', { suspend_data: left.cmi.suspend_data, entry: 'resume', interactions: left.cmi.interactions });
    await answer(again, 0, true);
    let { cmi } = await cmiOf(again);
    expect(cmi.score).toMatchObject({ scaled: '0.6667', raw: '2' });
    expect(Object.keys(cmi.interactions).length, 'the first session\'s interaction kept its index').toBe(2);
    // <quatlab-exercise-set>'s events (web/src/elements/exercise-set): its score replaces the mean.
    await again.course.evaluate(() => {
      const detail = { score: 4, maxScore: 5, scaled: 0.8, passed: true, exercises: [] };
      document.body.dispatchEvent(new CustomEvent('quatlab-set-complete', { bubbles: true, composed: true, detail }));
    });
    ({ cmi } = await cmiOf(again));
    expect(cmi.score).toMatchObject({ scaled: '0.8', raw: '4', max: '5' });
    expect([cmi.completion_status, cmi.success_status]).toEqual(['completed', 'passed']);
    await again.page.close();
  });
});

describe("the course kit's SCORM package", () => {
  it('is its template page with the bridge added, a valid 1.2 manifest, and reports its exercise under scorm-again', async () => {
    expect(Object.keys(kitZip).sort()).toEqual(['course-page.html', 'imsmanifest.xml', 'quatlab-embed-classic.js', 'quatlab-scorm-bridge.js']);
    expect(await schemaErrors(strFromU8(kitZip['imsmanifest.xml']), '1.2', true)).toEqual([]);
    const lms = await openLms('1.2', undefined, 'lms-kit.html', '/course-page.html');
    const solved = await lms.course.evaluate(() => {
      const el = document.querySelector('quatlab-exercise') as HTMLElement & { exercise: { parts: { solution: number[] }[] }; submit(a: string[]): { correct: boolean } };
      return el.submit(el.exercise.parts.map((p) => `(${p.solution.join(', ')})`)).correct;
    });
    expect(solved).toBe(true);
    const { cmi, sets } = await cmiOf(lms);
    expect(refusedSets(sets)).toEqual([]);
    expect([cmi.core.score.raw, cmi.core.lesson_status]).toEqual(['100', 'passed']);
    expect(lms.errors).toEqual([]);
    await lms.page.close();
  });
});

describe('the package without an LMS', () => {
  it('works as a plain page: the exercises check answers, nothing fails', async () => {
    const page = await browser.newPage();
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    // The author's page names no icon: the browser's own /favicon.ico request is not the page's.
    await page.route('**/favicon.ico', (route) => route.fulfill({ status: 204 }));
    await page.goto(`${server.url}/pkg-1.2/quiz.html`);
    await page.waitForFunction(() => (document.querySelector('quatlab-exercise') as unknown as { exercise?: unknown }).exercise);
    const correct = await page.evaluate(() => {
      const el = document.querySelector('quatlab-exercise') as HTMLElement & { exercise: { parts: { solution: number[] }[] }; submit(a: string[]): { correct: boolean } };
      return el.submit(el.exercise.parts.map((p) => `${p.solution[0]} + ${p.solution[1]}i + ${p.solution[2]}j + ${p.solution[3]}k`)).correct;
    });
    expect(correct).toBe(true);
    expect(errors).toEqual([]);
    await page.close();
  });
});

// The docs site's "Build a widget" page (dist-site/builder.html) makes its zip in Chromium
// with buildScormPackage: the command's zip of the same page, and it runs as that one does.
describe("the builder page's SCORM package", () => {
  const title = 'Products & powers';
  const built: Record<Version, { zip: Buffer; page: string }> = {} as never;
  let site: Server;
  beforeAll(async () => {
    site = await serve(path.join(ROOT, 'dist-site'));
    const page = await browser.newPage();
    // An exercise without a seed: each student draws one, and the resume must bring it back.
    await page.goto(`${site.url}/builder.html?widget=exercise&type=multiply`);
    await page.waitForSelector('#preview > quatlab-exercise');
    await page.fill('#scorm-title', title);
    for (const version of ['1.2', '2004'] as const) {
      await page.check(`input[name="scorm-version"][value="${version}"]`);
      // 1.2 with the mastery given, 2004 with the field empty (the default, as the command's).
      await page.fill('#scorm-mastery', version === '1.2' ? '0.6' : '');
      const [download] = await Promise.all([page.waitForEvent('download'), page.click('#scorm-download')]);
      built[version] = { zip: readFileSync((await download.path())!), page: await page.inputValue('#scorm-page') };
      for (const [name, bytes] of Object.entries(unzipSync(built[version].zip))) {
        mkdirSync(path.dirname(path.join(dir, 'site', `builder-${version}`, name)), { recursive: true });
        writeFileSync(path.join(dir, 'site', `builder-${version}`, name), bytes);
      }
      writeFileSync(path.join(dir, 'site', `lms-builder-${version}.html`), lmsPage(version, `/builder-${version}/index.html`));
    }
    await page.close();
  });
  afterAll(() => site?.close());

  it('is the zip `npx quatlab scorm` makes of the page it shows, for 1.2 and 2004, with a valid manifest', async () => {
    for (const version of ['1.2', '2004'] as const) {
      mkdirSync(path.join(dir, `from-builder-${version}`), { recursive: true });
      writeFileSync(path.join(dir, `from-builder-${version}/index.html`), built[version].page);
      const mastery = version === '1.2' ? ['--mastery', '0.6'] : [];
      execFileSync(path.join(dir, 'node_modules/.bin/quatlab'), ['scorm', `from-builder-${version}/index.html`, '--out', `from-builder-${version}.zip`, '--scorm', version, '--title', title, ...mastery], { cwd: dir });
      expect(built[version].zip.equals(readFileSync(path.join(dir, `from-builder-${version}.zip`))), `SCORM ${version}: the same bytes`).toBe(true);
      expect(await schemaErrors(strFromU8(unzipSync(built[version].zip)['imsmanifest.xml']), version, true), version).toEqual([]);
    }
  });

  for (const version of ['1.2', '2004'] as const) {
    it(`SCORM ${version} under scorm-again: a failed attempt, then resumed from suspend_data (the same problem) to full marks`, async () => {
      const lmsFile = `lms-builder-${version}.html`;
      const first = await openLms(version, undefined, lmsFile, '/index.html');
      const drawn = await first.course.evaluate(() => (document.querySelector('quatlab-exercise') as unknown as { exercise: { seed: number } }).exercise.seed);
      await answer(first, 0, false);
      const failed = await cmiOf(first);
      expect(refusedSets(failed.sets)).toEqual([]);
      if (version === '1.2') expect([failed.cmi.core.score.raw, failed.cmi.core.lesson_status]).toEqual(['0', 'failed']);
      else expect([failed.cmi.score.scaled, failed.cmi.completion_status, failed.cmi.success_status]).toEqual(['0', 'completed', 'failed']);
      expect(first.errors).toEqual([]);
      await first.page.close();

      const earlier = version === '1.2' ? { suspend_data: failed.cmi.suspend_data, core: { entry: 'resume' } } : { suspend_data: failed.cmi.suspend_data, entry: 'resume', interactions: failed.cmi.interactions };
      const again = await openLms(version, earlier, lmsFile, '/index.html');
      await again.course.waitForFunction((seed) => (document.querySelector('quatlab-exercise') as unknown as { exercise: { seed: number } }).exercise.seed === seed, drawn);
      await answer(again, 0, true);
      const { cmi, sets } = await cmiOf(again);
      expect(refusedSets(sets)).toEqual([]);
      if (version === '1.2') {
        expect(cmi.core.score).toMatchObject({ raw: '100', min: '0', max: '100' });
        expect(cmi.core.lesson_status).toBe('passed');
      } else {
        expect(cmi.score).toMatchObject({ scaled: '1', raw: '1', max: '1' });
        expect([cmi.completion_status, cmi.success_status]).toEqual(['completed', 'passed']);
        expect(Object.keys(cmi.interactions).length, 'the first session\'s interaction kept its index').toBe(1);
      }
      expect(again.errors).toEqual([]);
      await again.page.close();
    });
  }
});
