// init({ exercises: false }) loads the core and the text module (the parsers) but not the
// exercise module (issue 22: it loads only where exercises are used); the exercises then
// say what is missing, and a later init() adds it.
import { expect, it } from 'vitest';
import { buildInfo, checkAnswer, generateExercise, init, parseVector } from '../../web/src/index.js';
import { thrown } from './thrown.js';

it('loads the parsers without the exercises, and the exercise module on a later init()', async () => {
  await init({ exercises: false });
  expect(buildInfo()).toMatchObject({ initialized: true, text: true, exercises: false });
  expect(parseVector('1, √4, 3')).toEqual([1, 2, 3]);
  const error = thrown(() => generateExercise('multiply', { seed: 1 }));
  expect(error.code).toBe('NOT_INITIALIZED');
  expect(error.message).toMatch(/exercise module .* not loaded/);
  await init();
  expect(buildInfo().exercises).toBe(true);
  const exercise = generateExercise('multiply', { seed: 1 });
  expect(checkAnswer(exercise, exercise.parts.map(() => 'not an answer')).parseError?.part).toBe(0);
});
