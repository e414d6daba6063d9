// Issue 19, item 6: huge answers. Each answer's length (and their total) is checked before
// anything is joined or read: OUT_OF_RANGE, never a raw RangeError from the string join.
import { beforeAll, describe, expect, it } from 'vitest';
import { EXERCISE_TYPES, MAX_ANSWER_LENGTH, QuatError, checkAnswer, generateExercise, init, previewAnswer } from '../../web/src/index.js';
import { textModule } from '../../web/src/core/wasm.js';

beforeAll(() => init());

function thrown(f: () => unknown): unknown {
  try {
    f();
  } catch (e) {
    return e;
  }
  return undefined;
}

/** An exercise of two parts or more. */
function manyParts() {
  for (const type of EXERCISE_TYPES) {
    for (const seed of [1, 2, 3]) {
      const e = generateExercise(type, { seed });
      if (e.parts.length >= 2) return e;
    }
  }
  throw new Error('no exercise of several parts');
}

describe('answer lengths', () => {
  it('two answers of 2.7e8 characters each: OUT_OF_RANGE at once, not a RangeError from the join', () => {
    const exercise = manyParts();
    const huge = '1'.repeat(2.7e8);
    const answers = exercise.parts.map(() => huge);
    const memory = () => textModule.get().memory.buffer.byteLength;
    const before = memory();
    const error = thrown(() => checkAnswer(exercise, answers));
    expect(error).toBeInstanceOf(QuatError);
    expect((error as QuatError).code).toBe('OUT_OF_RANGE');
    expect((error as QuatError).message).toMatch(/at most 2000/);
    // Refused before reading: 2.7e8 characters copied into the text module would grow it.
    expect(memory(), 'nothing reached the text module').toBe(before);
  });

  it('one answer over the limit is refused by checkAnswer and previewAnswer; one at the limit is read', () => {
    const exercise = generateExercise('multiply', { seed: 3 });
    const over = `1${' '.repeat(MAX_ANSWER_LENGTH)}`;
    expect((thrown(() => checkAnswer(exercise, over)) as QuatError).code).toBe('OUT_OF_RANGE');
    expect((thrown(() => checkAnswer(exercise, [over])) as QuatError).code).toBe('OUT_OF_RANGE');
    expect((thrown(() => previewAnswer(exercise, over)) as QuatError).code).toBe('OUT_OF_RANGE');
    const atLimit = `1${' '.repeat(MAX_ANSWER_LENGTH - 1)}`;
    expect(previewAnswer(exercise, atLimit)).toMatchObject({ ok: true, values: [1, 0, 0, 0] });
    expect(checkAnswer(exercise, atLimit).correct).toBe(false);
  });

  it('MAX_ANSWER_LENGTH is 2000', () => {
    expect(MAX_ANSWER_LENGTH).toBe(2000);
  });
});
