// init({ text: false }) loads the core only (what a JS developer who wants the math needs);
// the parsers, the derivations (the text module's since issue 22 made the core smaller) and
// the exercises then say what is missing, and a later init() adds them.
import { expect, it } from 'vitest';
import { Quaternion, buildInfo, deriveRotation, generateExercise, init, parseVector } from '../../web/src/index.js';
import { thrown } from './thrown.js';

it('loads the core alone, and the text module on a later init()', async () => {
  await init({ text: false });
  expect(buildInfo()).toMatchObject({ initialized: true, text: false });
  expect(Quaternion.fromAxisAngle([0, 0, 1], 180, 'deg').rotate([1, 0, 0])[0]).toBeCloseTo(-1, 15);
  const q = Quaternion.fromAxisAngle([0, 0, 1], 90, 'deg');
  for (const [use, module] of [[() => parseVector('1 2 3'), 'text'], [() => deriveRotation(q, [1, 0, 0]), 'text'], [() => generateExercise('multiply', { seed: 1 }), 'exercise']] as const) {
    const error = thrown(use);
    expect(error.code).toBe('NOT_INITIALIZED');
    expect(error.message).toMatch(new RegExp(`${module} module .* not loaded`));
  }
  await init();
  expect(buildInfo().text).toBe(true);
  expect(parseVector('1, √4, 3')).toEqual([1, 2, 3]);
  expect(deriveRotation(q, [1, 0, 0]).result[1]).toBeCloseTo(1, 15);
});
