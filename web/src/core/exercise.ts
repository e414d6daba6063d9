// Exercises: generation, checking and diagnosis run in the core (crate/src/exercise/), in
// the exercise module; the answers are read by the text module, which has the parser, and
// cross as numbers. This layer is the API. The words are in exercise-words.ts (each type's own
// in web/src/exercise-types/<type>/words.ts), the formatting in format.ts (the given values
// and previews in exercise-format.ts), the data types in exercise-types.ts.
import * as exerciseGlue from '../generated/quatlab_exercise.js';
import * as glue from '../generated/quatlab_text.js';
import { checkAnswerLengths, exerciseFields } from './answer-limits.js';
import { showValues } from './exercise-format.js';
import { type AnswerPreview, type CheckResult, type CoreExercise, type CorePart, type Exercise, type ExerciseOptions, type ExerciseType, EXERCISE_TYPES, type PartResult, invalid, isSeed, isType } from './exercise-types.js';
import { described, describePart, promptOf, remarkMessage } from './exercise-words.js';
import { type ParseDetail, QuatError } from './errors.js';
import { describe, options as optionsOf } from './args.js';
import { decodeTape } from './tape.js';
import { exerciseModule, textModule } from './wasm.js';

export { EXERCISE_TYPES } from './exercise-types.js';
export { MAX_ANSWER_LENGTH } from './answer-limits.js';
export type { AnswerKind, AnswerPreview, CheckResult, Diagnosis, Exercise, ExerciseMode, ExerciseOptions, ExercisePart, ExerciseType, GivenValue, MistakeCode, PartResult, Reading, Remark, RemarkCode } from './exercise-types.js';
export { givenTex } from './exercise-format.js';
export { decimalText, matrixTex, numberTex, numberText, quaternionTex, quaternionText, vectorTex, vectorText } from './format.js';
export { explain, explainPart, type PartExplanation } from './exercise-words.js';

// The exercise module's results cross as bytes (crate/src/tape.rs), decoded into objects here.
const exercise_check_read = exerciseModule.guard(function exercise_check_read(...args: Parameters<typeof exerciseGlue.exercise_check_read>) {
  return decodeTape(exerciseGlue.exercise_check_read(...args));
});
const exercise_generate = exerciseModule.guard(function exercise_generate(...args: Parameters<typeof exerciseGlue.exercise_generate>) {
  return decodeTape(exerciseGlue.exercise_generate(...args));
});
const exercise_read = textModule.guard(glue.exercise_read);

/** A random seed (0 – 4294967295), from `crypto.getRandomValues` where available. */
export function randomSeed(): number {
  const c = (globalThis as { crypto?: Crypto }).crypto;
  if (c?.getRandomValues) return c.getRandomValues(new Uint32Array(1))[0];
  return Math.floor(Math.random() * 2 ** 32);
}


/**
 * Generates a problem of a type, reproducibly: the same `type`, `seed`, `level` and
 * `mode` give the same problem on every machine. Numbers are "nice": angles are
 * multiples of 30°, 45°, 60° or 90° and axes simple directions, so that answers involve
 * ½, √2/2, √3/2.
 *
 * @example generateExercise('rotate-vector', { seed: 7, level: 1 })
 * @throws QuatError `INVALID_ARGUMENT` naming the argument for a type that is not one of
 *   {@link EXERCISE_TYPES}, options that are not an object, an unknown mode (`steps` is
 *   for rotate-vector only), a seed that is not a whole number 0 – 4294967295 or a level
 *   that is not a number; `OUT_OF_RANGE` for a level other than 1, 2, 3.
 */
export function generateExercise(type: ExerciseType, options: ExerciseOptions = {}): Exercise {
  exerciseModule.get();
  if (!isType(type)) throw invalid('exercise type', `one of ${EXERCISE_TYPES.join(', ')}`, type);
  if (typeof options !== 'object' || options === null) throw invalid('options', 'an object { seed?, level?, mode? }', options);
  const { seed = randomSeed(), level = 1, mode = 'final' } = optionsOf('options', options);
  if (!isSeed(seed)) throw invalid('seed', 'a whole number from 0 to 4294967295', seed);
  if (typeof level !== 'number') throw invalid('level', 'the number 1, 2 or 3', level);
  if (!Number.isInteger(level) || level < 1 || level > 3) throw new QuatError('OUT_OF_RANGE', `level must be 1, 2 or 3, got ${describe(level, true)}`);
  if (typeof mode !== 'string') throw invalid('mode', '"final" or "steps"', mode);
  const data = exercise_generate(type, seed, level, mode) as CoreExercise | undefined;
  if (data === undefined) throw exerciseModule.error();
  const parts = data.parts.map((p) => ({ ...p, ...describePart(data, p.id, p.order) }));
  return { ...data, parts, prompt: promptOf(data) };
}

/** The last problems regenerated for checking, by `type seed level mode` (a few: a page has few exercises). */
const regenerated = new Map<string, CoreExercise>();

/**
 * The problem an exercise object names, regenerated from its type, seed, level and mode:
 * what the caller passes is validated and never trusted (its parts and solutions are not
 * read), so a forged or JSON-revived exercise checks as the real one or is refused.
 */
function problemOf(exercise: unknown): CoreExercise {
  exerciseModule.get();
  if (typeof exercise !== 'object' || exercise === null) throw invalid('exercise', 'an exercise from generateExercise()', exercise);
  const { type, seed, level, mode } = exerciseFields(exercise);
  if (!isType(type)) throw invalid('exercise.type', `one of ${EXERCISE_TYPES.join(', ')}`, type);
  if (!isSeed(seed)) throw invalid('exercise.seed', 'a whole number from 0 to 4294967295', seed);
  if (level !== 1 && level !== 2 && level !== 3) throw invalid('exercise.level', '1, 2 or 3', level);
  if (mode !== 'final' && !(mode === 'steps' && type === 'rotate-vector')) {
    throw invalid('exercise.mode', type === 'rotate-vector' ? '"final" or "steps"' : '"final"', mode);
  }
  const key = `${type} ${seed} ${level} ${mode}`;
  let data = regenerated.get(key);
  if (!data) {
    data = exercise_generate(type, seed, level, mode) as CoreExercise | undefined;
    if (data === undefined) throw exerciseModule.error();
    if (regenerated.size >= 16) regenerated.clear();
    regenerated.set(key, data);
  }
  return data;
}

/** Reads one answer of a regenerated problem. */
function preview(data: CoreExercise, text: string, part: number): AnswerPreview {
  const p = data.parts[part];
  const status = exercise_read(p.answer, p.order === 'xyzw', text);
  if (status !== 0) {
    const e = textModule.error(status);
    return { ok: false, message: e.message, position: e.position, reason: e.reason, expected: e.expected, got: e.got };
  }
  const values = Array.from(textModule.results().subarray(0, textModule.get().parsed_list_len()));
  return { ok: true, values, text: showValues(p.answer, values) };
}

/**
 * Reads an answer as the checker reads it, for a live preview: quaternions in every
 * notation (`w + xi + yj + zk`, `(s, [x, y, z])`, a list of four in the part's order),
 * vectors `(x, y, z)`, numbers with `√`, `π` and fractions, angles with `°`, `deg` or
 * `rad` (no unit: radians), matrices as rows.
 *
 * @param part - the index of the part (default 0).
 * @returns the values read and a plain-text rendering, or the error message and position.
 * @throws QuatError `INVALID_ARGUMENT` naming the argument (or the field of the exercise)
 *   for a non-exercise, a part that does not exist, or a text that is not a string;
 *   `OUT_OF_RANGE` for a text longer than `MAX_ANSWER_LENGTH` (2000) characters.
 */
export function previewAnswer(exercise: Exercise, text: string, part = 0): AnswerPreview {
  const data = problemOf(exercise);
  if (typeof part !== 'number' || !Number.isInteger(part) || part < 0 || part >= data.parts.length) {
    throw invalid('part', `a part index from 0 to ${data.parts.length - 1}`, part);
  }
  if (typeof text !== 'string') throw invalid('the answer', 'a string', text);
  checkAnswerLengths(text);
  return preview(data, text, part);
}

/**
 * Checks an answer: reads it (as {@link previewAnswer}), compares it with the solution
 * within a tolerance relative to the size of the answer (each component within 0.006 ×
 * its length: three significant figures always pass), accepting −q for q where the part
 * is about a rotation, and when it is wrong, recomputes the classic mistakes and names
 * every one it matches, the most specific first ({@link Diagnosis}); an answer right but
 * for its rounding is `rounded-too-far`. Remarks ({@link Remark}) say when −q (or, in
 * rotate-vector's steps, (−q) p or (q/‖q‖) p) was accepted, when both slerp arcs are
 * right, when a wrong part is right for the student's own wrong earlier answer (half
 * credit), and what a wrong rotation answer no mistake explains is (`read-back`).
 *
 * The problem is regenerated from the exercise's `type`, `seed`, `level` and `mode`; its
 * `parts` and solutions are never read, so an edited or forged exercise cannot change the
 * verdict.
 *
 * @param answer - the text, or one text per part for exercises of several parts.
 * @returns the verdict; with `parseError` (and no verdict) when an answer cannot be read.
 * @throws QuatError `INVALID_ARGUMENT` naming the argument (or the field of the exercise)
 *   for a non-exercise, answers that are not strings, or an array of answers whose length
 *   is not the number of parts; `OUT_OF_RANGE` for an answer longer than
 *   `MAX_ANSWER_LENGTH` (2000) characters, checked before any answer is read.
 */
export function checkAnswer(exercise: Exercise, answer: string | readonly string[]): CheckResult {
  const data = problemOf(exercise);
  checkAnswerLengths(answer);
  const texts: readonly unknown[] | undefined = typeof answer === 'string' ? [answer] : Array.isArray(answer) ? answer : undefined;
  if (!texts) throw invalid('the answer', 'a string or an array of strings', answer);
  const bad = texts.findIndex((t) => typeof t !== 'string');
  if (bad >= 0) throw invalid(`the answer [${bad}]`, 'a string', texts[bad]);
  if (texts.length !== data.parts.length && Array.isArray(answer)) {
    throw new QuatError('INVALID_ARGUMENT', `the exercise has ${data.parts.length} part(s), got ${texts.length} answers`);
  }
  const strings = texts as readonly string[];
  /** No verdict: the answer to part `k` cannot be read (`e`: why). */
  const unreadable = (k: number, e: { message: string; position?: number } & Partial<ParseDetail>): CheckResult =>
    ({ correct: false, score: 0, diagnoses: [], remarks: [], parts: [], parseError: { part: k, message: e.message, position: e.position, reason: e.reason, expected: e.expected, got: e.got } });
  // The text module reads each answer (and a quaternion's list of four in the other order,
  // which tells one written in the wrong order); the exercise module checks the values.
  const values: number[] = [];
  const lengths: number[] = [];
  const readInto = (answer: string, xyzw: boolean, text: string): number => {
    if (exercise_read(answer, xyzw, text) !== 0) return -1;
    const n = textModule.get().parsed_list_len();
    values.push(...textModule.results().subarray(0, n));
    return n;
  };
  for (let k = 0; k < data.parts.length; k++) {
    const p = data.parts[k];
    const text = strings[k] ?? '';
    const n = readInto(p.answer, p.order === 'xyzw', text);
    if (n < 0) return unreadable(k, textModule.error());
    lengths.push(n, p.answer === 'quaternion' ? readInto('quaternion', p.order !== 'xyzw', text) : -1);
  }
  const raw = exercise_check_read(data.type, data.seed, data.level, data.mode, Float64Array.from(values), Int32Array.from(lengths)) as CorePart[] | undefined;
  if (raw === undefined) throw exerciseModule.error();
  const parts: PartResult[] = raw.map((r) => {
    const diagnoses = described(r, data);
    const remarks = r.remarks.map((m) => ({ ...m, message: remarkMessage(m, data, r.parsed, r.part, r.remarks.map((x) => x.code)) }));
    return { part: r.part, correct: r.correct, credit: r.credit, diagnoses, ...(diagnoses[0] ? { diagnosis: diagnoses[0] } : {}), remarks, parsed: r.parsed };
  });
  const diagnoses = parts.flatMap((p) => p.diagnoses);
  return {
    correct: parts.every((p) => p.correct),
    score: parts.length ? parts.reduce((sum, p) => sum + p.credit, 0) / parts.length : 0,
    diagnoses,
    ...(diagnoses[0] ? { diagnosis: diagnoses[0] } : {}),
    remarks: parts.flatMap((p) => p.remarks),
    parsed: parts[0]?.parsed,
    parts,
  };
}

