// The exercise module loads only where exercises are used (issue 22): a page with a
// rotation element loads the core and the text module; an exercise element adds the
// exercise module.
import { expect, it } from 'vitest';
import { buildInfo } from '../../web/src/index.js';
import '../../web/src/elements.js';
import type { QuatlabExercise } from '../../web/src/elements.js';
import { mount } from './page.js';

const fetchedWasm = () => performance.getEntriesByType('resource').map((e) => e.name).filter((n) => n.endsWith('.wasm'));

it('a rotation element does not load the exercise module, an exercise element does', async () => {
  const rotation = document.createElement('quatlab-rotation');
  document.body.append(rotation);
  await expect.poll(() => buildInfo().text).toBe(true);
  expect(buildInfo()).toMatchObject({ initialized: true, text: true, exercises: false });
  expect(fetchedWasm().some((n) => n.endsWith('/quatlab_exercise_bg.wasm')), `fetched: ${fetchedWasm().join(', ')}`).toBe(false);
  const exercise = await mount<QuatlabExercise>('quatlab-exercise', { type: 'multiply', seed: '3' }, (el) => el.exercise);
  expect(buildInfo().exercises).toBe(true);
  expect(exercise.exercise?.type).toBe('multiply');
  expect(fetchedWasm().some((n) => n.endsWith('/quatlab_exercise_bg.wasm'))).toBe(true);
  document.body.replaceChildren();
});
