// Guards of the exercise functions that are about the size and the shape of what they are
// given, apart from the exercise words (exercise.ts), so that each stays small.
import { own } from './args.js';
import { QuatError } from './errors.js';

/**
 * The most characters an answer may have: far more than any answer needs (a 4×4 matrix of
 * fractions with roots is ~300), and few enough that reading it stays instant. The exercise
 * element's answer box has this `maxlength`.
 */
export const MAX_ANSWER_LENGTH = 2000;

/**
 * Throws `OUT_OF_RANGE` if an answer, or all of them together, are longer than
 * {@link MAX_ANSWER_LENGTH} characters each allows (before any is joined or read: a join of
 * two huge answers would overflow the engine's string length).
 */
export function checkAnswerLengths(answer: unknown): void {
  const texts = typeof answer === 'string' ? [answer] : Array.isArray(answer) ? answer : [];
  let total = 0;
  for (let k = 0; k < texts.length; k++) {
    const text: unknown = texts[k];
    if (typeof text !== 'string') continue; // the shape is checked by the caller
    if (text.length > MAX_ANSWER_LENGTH) {
      throw new QuatError('OUT_OF_RANGE', `the answer${texts.length > 1 ? ` [${k}]` : ''} is ${text.length} characters long; an answer has at most ${MAX_ANSWER_LENGTH}`);
    }
    total += text.length;
  }
  // Answers beyond the exercise's parts are refused by the caller; the total bounds them here.
  if (total > MAX_ANSWER_LENGTH * 8) {
    throw new QuatError('OUT_OF_RANGE', `the answers are ${total} characters long together; at most ${MAX_ANSWER_LENGTH * 8}`);
  }
}

/**
 * The fields an exercise object is read by (type, seed, level, mode, given), as its own
 * properties only: a polluted `Object.prototype.mode` must not change which problem is
 * checked.
 */
export function exerciseFields(exercise: object): Record<string, unknown> {
  return { type: own(exercise, 'type'), seed: own(exercise, 'seed'), level: own(exercise, 'level'), mode: own(exercise, 'mode'), given: own(exercise, 'given') };
}
