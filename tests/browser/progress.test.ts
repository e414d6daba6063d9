// The progress snippet, as the course page prints it for authors to copy: it is the script
// the course and exercises pages load (web/site/progress.js), and run as printed it counts
// the exercises solved in this visit and those solved before (kept under quatlab:<key>).
import { afterEach, beforeAll, describe, expect, it } from 'vitest';
import { init } from '../../web/src/index.js';
import '../../web/src/elements.js';
import type { QuatlabExercise } from '../../web/src/elements.js';
import course from '../../web/site/course.html?raw';
import exercisesPage from '../../web/site/exercises.html?raw';
import script from '../../web/site/progress.js?raw';

const printed = new DOMParser().parseFromString(course, 'text/html').querySelector('code[data-sample="progress"]')!.textContent!;
const printedScript = /<script>\n([^]*?)<\/script>/.exec(printed)![1];
const dedent = (s: string) => s.replace(/^ {2}/gm, '');

beforeAll(() => init());
afterEach(() => {
  document.body.replaceChildren();
  localStorage.clear();
});

/** Shows the printed sample with `exercises` in place of its exercise, and runs its script as printed. */
function mount(exercises: string): void {
  const container = document.createElement('div');
  container.innerHTML = printed.replace(/<quatlab-exercise[^]*<\/quatlab-exercise>/, exercises).replace(/<script>[^]*<\/script>/, '');
  document.body.append(container);
  const run = document.createElement('script');
  // Inside a block, so that two runs in one test page do not redeclare its names.
  run.textContent = `{\n${printedScript}\n}`;
  container.append(run);
}

const progress = () => document.getElementById('progress')!.textContent;

describe('the progress snippet', () => {
  it('printed on the course page is the script the course and exercises pages load', () => {
    expect(dedent(printedScript)).toBe(script);
    for (const page of [course, exercisesPage]) expect(page).toContain('<script type="module" src="./progress.js"></script>');
  });

  it('counts every exercise of the page, solved before (same seed, or the seed kept for one without) and solved now', async () => {
    const entries = {
      'rotate-vector:1:final': { seed: 7, attempts: 2, correct: true, score: 1 }, // the first: solved before
      'multiply:2:final': { seed: 99, attempts: 1, correct: true, score: 1 }, // the second has seed 4: another problem
      'slerp:1:final': { seed: 123, attempts: 1, correct: true, score: 1 }, // the third has no seed: it shows 123
    };
    localStorage.setItem('quatlab:course', JSON.stringify({ quatlab: 'progress', entries }));
    mount([
      '<quatlab-exercise type="rotate-vector" seed="7" storage-key="course"></quatlab-exercise>',
      '<quatlab-exercise type="multiply" level="2" seed="4" storage-key="course"></quatlab-exercise>',
      '<quatlab-exercise type="slerp" storage-key="course"></quatlab-exercise>',
      '<quatlab-exercise type="compose" seed="3"></quatlab-exercise>',
    ].join('\n'));
    expect(progress(), 'solved before: the first and the third').toBe('2 of 4');
    const [, multiply, slerp, compose] = [...document.querySelectorAll<QuatlabExercise>('quatlab-exercise')];
    await expect.poll(() => slerp.exercise?.seed, { message: 'the exercise shows the seed kept' }).toBe(123);
    await expect.poll(() => compose.exercise).toBeDefined();
    compose.submit('1 + 2i + 3j + 4k'); // wrong
    expect(progress()).toBe('2 of 4');
    const [w, x, y, z] = compose.exercise!.parts[0].solution;
    expect(compose.submit(`${w} + ${x}i + ${y}j + ${z}k`).correct).toBe(true);
    expect(progress(), 'solved now, with no storage-key').toBe('3 of 4');
    const [mw, mx, my, mz] = multiply.exercise!.parts[0].solution;
    expect(multiply.submit(`${mw} + ${mx}i + ${my}j + ${mz}k`).correct).toBe(true);
    expect(progress()).toBe('4 of 4');
  });

  it('counts nothing from an item quatlab did not write', () => {
    localStorage.setItem('quatlab:course', 'not json');
    mount('<quatlab-exercise type="rotate-vector" seed="7" storage-key="course"></quatlab-exercise>');
    expect(progress()).toBe('0 of 1');
  });
});

describe('the exercises page', () => {
  it('counts its problems, not a number typed in: the snippet shows "0 of" all of them', () => {
    const doc = new DOMParser().parseFromString(exercisesPage, 'text/html');
    const count = doc.querySelectorAll('quatlab-exercise').length;
    expect(count).toBe(11);
    expect(doc.getElementById('progress'), 'the line the snippet fills').not.toBeNull();
    expect(doc.body.textContent, 'no count typed in the text').not.toMatch(/of 9 solved/);
  });
});
