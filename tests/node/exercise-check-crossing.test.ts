// checkAnswer reads each answer once in the text module (a quaternion part twice: also in
// the other component order, which tells a list of four written the wrong way round) and
// checks the values in one call to the exercise module, which has no parser (issue 22: the
// parser is not in two modules). An unreadable answer stops there: no later part is read
// and nothing is checked. The verdicts and parse errors stay what they were.
import { beforeAll, describe, expect, it, vi } from 'vitest';

const calls = vi.hoisted(() => ({ read: 0, check: 0 }));
vi.mock('../../web/src/generated/quatlab_text.js', async (original) => {
  const glue = await original<typeof import('../../web/src/generated/quatlab_text.js')>();
  return { ...glue, exercise_read: (...args: Parameters<typeof glue.exercise_read>) => (calls.read++, glue.exercise_read(...args)) };
});
vi.mock('../../web/src/generated/quatlab_exercise.js', async (original) => {
  const glue = await original<typeof import('../../web/src/generated/quatlab_exercise.js')>();
  return { ...glue, exercise_check_read: (...args: Parameters<typeof glue.exercise_check_read>) => (calls.check++, glue.exercise_check_read(...args)) };
});

const { checkAnswer, generateExercise, init, previewAnswer } = await import('../../web/src/index.js');

beforeAll(async () => {
  await init();
});

/** The inverse of q = 1 + i: parts q*, ‖q‖, q⁻¹. */
function inverseOfOnePlusI() {
  for (let seed = 0; seed < 10_000; seed++) {
    const ex = generateExercise('inverse', { seed, level: 1 });
    if (ex.given[0].values.join() === '1,1,0,0') return ex;
  }
  throw new Error('no seed gives q = 1 + i');
}

describe('checkAnswer reads each answer, then checks once', () => {
  it('for a verdict and for an unreadable answer, which stops the reading', () => {
    const ex = inverseOfOnePlusI();
    calls.read = calls.check = 0;
    expect(checkAnswer(ex, ['1 - i', '√2', '1/2 - 1/2 i']).correct).toBe(true);
    // q* and q⁻¹ are quaternions (read in both orders), ‖q‖ a number.
    expect(calls).toEqual({ read: 5, check: 1 });
    calls.read = calls.check = 0;
    const r = checkAnswer(ex, ['1 - i', '√2 +', '(1 - i)/']);
    expect(calls).toEqual({ read: 3, check: 0 });
    const alone = previewAnswer(ex, '√2 +', 1);
    expect(alone.ok).toBe(false);
    if (alone.ok) return;
    expect(r.parseError, 'the first unreadable part, as previewAnswer reads it').toEqual({
      part: 1, message: alone.message, position: alone.position, reason: alone.reason, expected: alone.expected, got: alone.got,
    });
    expect(r).toMatchObject({ correct: false, score: 0, diagnoses: [], remarks: [], parts: [] });
  });

  it('an answer holding the separator U+001E is refused where it stands, as before', () => {
    const ex = inverseOfOnePlusI();
    const r = checkAnswer(ex, ['1 - i', '√2\u001e1', '1/2 - 1/2 i']);
    const alone = previewAnswer(ex, '√2\u001e1', 1);
    expect(alone.ok).toBe(false);
    if (alone.ok) return;
    expect(r.parseError).toEqual({ part: 1, message: alone.message, position: alone.position, reason: alone.reason, expected: alone.expected, got: alone.got });
    // One text for a one-part exercise, the separator in it: not read as two answers.
    const one = generateExercise('multiply', { seed: 1 });
    expect(checkAnswer(one, '1\u001e2').parseError?.part).toBe(0);
  });
});
