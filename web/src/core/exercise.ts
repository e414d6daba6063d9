// Exercises: generation, checking and diagnosis run in the core (crate/src/exercise.rs);
// this layer adds the words: the prompt, the labels, and the explanation of each mistake.
import * as glue from '../generated/quatlab_text.js';
import { checkAnswerLengths, exerciseFields } from './answer-limits.js';
export { MAX_ANSWER_LENGTH } from './answer-limits.js';
import { describe, options as optionsOf, ownFields } from './args.js';
import { type ParseDetail, QuatError } from './errors.js';
import { textModule } from './wasm.js';

const exercise_check = textModule.guard(glue.exercise_check);
const exercise_generate = textModule.guard(glue.exercise_generate);
const exercise_read = textModule.guard(glue.exercise_read);

/** The exercise types. */
export type ExerciseType =
  | 'axis-angle-to-quaternion'
  | 'multiply'
  | 'inverse'
  | 'rotate-vector'
  | 'compose'
  | 'to-matrix'
  | 'slerp'
  | 'quaternion-to-axis-angle';

/** Every exercise type, in the order of the docs. */
export const EXERCISE_TYPES: readonly ExerciseType[] = [
  'axis-angle-to-quaternion',
  'multiply',
  'inverse',
  'rotate-vector',
  'compose',
  'to-matrix',
  'slerp',
  'quaternion-to-axis-angle',
];

/** `final`: one answer; `steps` (rotate-vector only): q p first, then the result. */
export type ExerciseMode = 'final' | 'steps';

/** What an answer is, which decides how it is read. */
export type AnswerKind = 'quaternion' | 'vector' | 'axis' | 'number' | 'angle' | 'matrix';

/** The stable codes of the mistakes the checker recognizes. */
export type MistakeCode =
  | 'full-angle'
  | 'half-angle'
  | 'degrees-as-radians'
  | 'unnormalized-axis'
  | 'reversed-order'
  | 'conjugate-for-inverse'
  | 'component-order'
  | 'cross-sign'
  | 'sin-cos-swapped'
  | 'missing-cross'
  | 'dot-sign'
  | 'sign-of-conjugate'
  | 'norm-squared-for-norm'
  | 'norm-for-norm-squared'
  | 'transpose'
  | 'lerp-for-slerp'
  | 'long-way'
  | 'swapped-weights'
  | 'opposite-sense'
  | 'unchanged'
  | 'missing-inverse'
  | 'componentwise-product'
  | 'degrees-in-weights'
  | 'unnormalized-quaternion'
  | 'added-instead-of-multiplied'
  | 'norm-without-scalar'
  | 'componentwise-reciprocal'
  | 'not-unit'
  | 'length-changed';

/**
 * The stable codes of remarks: `negated` (−q accepted for q: the same rotation),
 * `equal-arcs` (slerp with q₁·q₂ = 0: both arcs are equally short, both accepted),
 * `follow-through` (wrong, but right for the student's own wrong earlier answer: half credit),
 * `outside-range` (quaternion-to-axis-angle: the same rotation, but an angle outside the
 * 0°–180° asked, as 300° about −n for 60° about n).
 */
export type RemarkCode = 'negated' | 'equal-arcs' | 'follow-through' | 'outside-range';

/** One given value of a problem. */
export interface GivenValue {
  /** `axis`, `angle`, `v`, `q`, `q1`, `q2`, `axis1`, `angle1`, `axis2`, `angle2`, `u`. */
  name: string;
  /**
   * `axis` and `vector`: (x, y, z); `angle`: (radians, degrees, 1 if shown in radians else 0);
   * `quaternion`: (w, x, y, z); `quaternion-xyzw`: the same values, shown as a list x, y, z, w;
   * `number`: one value.
   */
  kind: 'axis' | 'angle' | 'vector' | 'quaternion' | 'quaternion-xyzw' | 'number';
  values: number[];
}

/** One answer of an exercise. */
export interface ExercisePart {
  /** `q`, `product`, `conjugate`, `norm`, `inverse`, `qp`, `result`, `matrix`, `angle`, `axis`. */
  id: string;
  answer: AnswerKind;
  /** For quaternion answers, the order of a plain list of four; `''` otherwise. */
  order: 'wxyz' | 'xyzw' | '';
  /** Whether q and −q are both right (a rotation, not a product). */
  rotation: boolean;
  /**
   * The right answer: (w, x, y, z); (x, y, z); the number; (radians, degrees); the 3×3
   * matrix row-major.
   */
  solution: number[];
  /** The answer's name as TeX (`q^{-1}`, `\mathbf v'`). */
  label: string;
  /** The answer's name in words, for labels and screen readers. */
  name: string;
  /** How to write it, in words (the notations and the component order). */
  format: string;
}

/** A problem as data. The same `type`, `seed`, `level` and `mode` give the same problem everywhere. */
export interface Exercise {
  type: ExerciseType;
  seed: number;
  level: 1 | 2 | 3;
  mode: ExerciseMode;
  given: GivenValue[];
  parts: ExercisePart[];
  /** The question in words (plain text), and the given values as TeX. */
  prompt: { text: string; tex: string };
}

/** A mistake recognized in an answer. */
export interface Diagnosis {
  code: MistakeCode;
  /** What went wrong and where, in words. */
  message: string;
  /** The id of the solution step where it happens (a `data-step` of the worked solution). */
  step: string;
}

/** A note on a part that is not a mistake of its own (see {@link RemarkCode}). */
export interface Remark {
  code: RemarkCode;
  /** What it means, in words. */
  message: string;
  /** For `follow-through`: the ids of the earlier parts whose wrong answers this part follows. */
  parts?: string[];
}

/** The verdict on one part. */
export interface PartResult {
  part: string;
  correct: boolean;
  /** 1 when right, ½ for follow-through (wrong, but right for the student's own earlier answer), else 0. */
  credit: number;
  /**
   * Every mistake that reproduces the answer, the most specific first; empty when the part
   * is right or no known mistake fits. Where several fit, the first one's message names
   * them all.
   */
  diagnoses: Diagnosis[];
  /** `diagnoses[0]`. */
  diagnosis?: Diagnosis;
  remarks: Remark[];
  /** The answer as read (see {@link previewAnswer}). */
  parsed: number[];
}

/** The verdict on an answer. */
export interface CheckResult {
  /** Every part right. */
  correct: boolean;
  /** The mean credit of the parts, 0–1 (a follow-through part counts ½). */
  score: number;
  /** The diagnoses of every part, in part order. */
  diagnoses: Diagnosis[];
  /** `diagnoses[0]`: the first mistake recognized, if any. */
  diagnosis?: Diagnosis;
  /** The remarks of every part, in part order. */
  remarks: Remark[];
  /** The first part's answer as read (for single-part exercises). */
  parsed?: number[];
  parts: PartResult[];
  /**
   * Set when an answer could not be read: nothing was checked, and it should not count
   * as an attempt. `part` is the index of the answer; `position` the 0-based code point
   * offset in it; `reason` (and `expected`, `got` for a wrong count) say why, for messages
   * in other words.
   */
  parseError?: { part: number; message: string; position?: number } & Partial<ParseDetail>;
}

/** How an answer was read: its values and a plain-text rendering, or where reading failed. */
export type AnswerPreview =
  | { ok: true; values: number[]; text: string }
  | ({ ok: false; message: string; position?: number } & Partial<ParseDetail>);

/** Options of {@link generateExercise}. */
export interface ExerciseOptions {
  /** A whole number 0 – 4294967295; default: a random one (kept in `exercise.seed`). */
  seed?: number;
  /** 1–3; default 1. */
  level?: number;
  /** Default `'final'`. */
  mode?: ExerciseMode;
}

interface CoreExercise {
  type: ExerciseType;
  seed: number;
  level: 1 | 2 | 3;
  mode: ExerciseMode;
  given: GivenValue[];
  parts: Omit<ExercisePart, 'label' | 'name' | 'format'>[];
}

interface CorePart {
  part: string;
  correct: boolean;
  credit: number;
  diagnoses: { code: MistakeCode; step: string }[];
  remarks: { code: RemarkCode; parts?: string[] }[];
  parsed: number[];
}

/** A random seed (0 – 4294967295), from `crypto.getRandomValues` where available. */
export function randomSeed(): number {
  const c = (globalThis as { crypto?: Crypto }).crypto;
  if (c?.getRandomValues) return c.getRandomValues(new Uint32Array(1))[0];
  return Math.floor(Math.random() * 2 ** 32);
}

function invalid(name: string, expected: string, value: unknown): QuatError {
  return new QuatError('INVALID_ARGUMENT', `${name} must be ${expected}, got ${describe(value, true)}`);
}

const isType = (t: unknown): t is ExerciseType => typeof t === 'string' && (EXERCISE_TYPES as readonly string[]).includes(t);
const isSeed = (s: unknown): s is number => typeof s === 'number' && Number.isInteger(s) && s >= 0 && s <= 0xffffffff;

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
  textModule.get();
  if (!isType(type)) throw invalid('exercise type', `one of ${EXERCISE_TYPES.join(', ')}`, type);
  if (typeof options !== 'object' || options === null) throw invalid('options', 'an object { seed?, level?, mode? }', options);
  const { seed = randomSeed(), level = 1, mode = 'final' } = optionsOf('options', options);
  if (!isSeed(seed)) throw invalid('seed', 'a whole number from 0 to 4294967295', seed);
  if (typeof level !== 'number') throw invalid('level', 'the number 1, 2 or 3', level);
  if (!Number.isInteger(level) || level < 1 || level > 3) throw new QuatError('OUT_OF_RANGE', `level must be 1, 2 or 3, got ${describe(level, true)}`);
  if (typeof mode !== 'string') throw invalid('mode', '"final" or "steps"', mode);
  const data = exercise_generate(type, seed, level, mode) as CoreExercise | undefined;
  if (data === undefined) throw textModule.error();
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
  textModule.get();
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
    if (data === undefined) throw textModule.error();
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
 * within a tolerance of 0.006 × max(1, |value|), accepting −q for q where the part is
 * about a rotation, and when it is wrong, recomputes the classic mistakes and names every
 * one it matches, the most specific first ({@link Diagnosis}). Remarks ({@link Remark})
 * say when −q was accepted, when both slerp arcs are right, and when a wrong part is
 * right for the student's own wrong earlier answer (half credit).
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
  for (let k = 0; k < data.parts.length; k++) {
    const read = preview(data, strings[k] ?? '', k);
    if (!read.ok) {
      return { correct: false, score: 0, diagnoses: [], remarks: [], parts: [], parseError: { part: k, message: read.message, position: read.position, reason: read.reason, expected: read.expected, got: read.got } };
    }
  }
  const raw = exercise_check(data.type, data.seed, data.level, data.mode, strings.join('\u001e')) as CorePart[] | undefined;
  if (raw === undefined) throw textModule.error();
  const parts: PartResult[] = raw.map((r) => {
    const diagnoses = described(r, data);
    const remarks = r.remarks.map((m) => ({ ...m, message: remarkMessage(m, data, r.parsed) }));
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

/**
 * The words of a part's diagnoses: where several mistakes fit, the first message adds the
 * others' words (no codes: the codes are in `code`); two that give the same answer in this
 * type are said once ({@link explainPart}).
 */
function described(r: CorePart, exercise: CoreExercise): Diagnosis[] {
  const groups = explainPart(exercise, r);
  const out = r.diagnoses.map((d) => ({ ...d, message: groups.find((g) => g.codes.includes(d.code))?.message ?? explain(d.code, exercise) }));
  if (groups.length > 1 && out.length) {
    const others = groups.slice(1).map((g) => g.message);
    out[0] = { ...out[0], message: `${groups[0].message} This answer also fits ${others.length === 1 ? 'another explanation' : `${others.length} other explanations`}: ${others.join(' ')}` };
  }
  return out;
}

/** One explanation of a wrong part: the mistakes it covers, in words. */
export interface PartExplanation {
  codes: MistakeCode[];
  message: string;
}

/**
 * Mistakes that give the same answer in a type, said once: [first, second, the words for
 * both] (no words: the first one's already name the second).
 */
const SAME_ANSWER: Partial<Record<ExerciseType, [MistakeCode, MistakeCode, string | undefined][]>> = {
  // q* p q = q⁻¹ p q for a unit q: the opposite-sense words name the passive reading.
  'rotate-vector': [
    ['opposite-sense', 'reversed-order', undefined],
    // For v perpendicular to the axis, p q = q* p.
    [
      'cross-sign',
      'opposite-sense',
      'Here p q and q* p are the same quaternion (v is perpendicular to the axis), so this answer fits either slip: the factors in the other order (keep q on the left: q p), or q taken the other way round, q* for q (check the sign of its i, j, k parts).',
    ],
  ],
  // A half turn q₂ (q₂* = −q₂): q₂q₁ and (q₁q₂)* are then the same rotation.
  compose: [
    [
      'reversed-order',
      'opposite-sense',
      'Here q₂q₁ and the inverse rotation give the same quaternion, so this answer fits either slip: the factors in the other order (q = q₁q₂ applies q₂ first, then q₁: the right factor acts first), or the combined rotation turned the other way (sin θ/2 has the sign of θ). Write q₁q₂, with q₂ on the right.',
    ],
  ],
};

/**
 * The explanations of a part's diagnoses, in their order, each said once: two mistakes
 * that give the same answer here share one explanation (its `codes` name both).
 */
export function explainPart(exercise: Pick<Exercise, 'type'> & Partial<Pick<Exercise, 'given'>>, part: { part: string; diagnoses: readonly { code: MistakeCode }[]; parsed?: readonly number[] }): PartExplanation[] {
  const codes = part.diagnoses.map((d) => d.code);
  const pairs = SAME_ANSWER[exercise.type] ?? [];
  const used = new Set<number>();
  const out: PartExplanation[] = [];
  codes.forEach((code, k) => {
    if (used.has(k)) return;
    const pair = pairs.find(([a, b]) => a === code && codes.includes(b, k + 1));
    const answer = { part: part.part, parsed: part.parsed };
    if (pair) {
      used.add(codes.indexOf(pair[1], k + 1));
      out.push({ codes: [code, pair[1]], message: pair[2] ?? explain(code, exercise, answer) });
    } else {
      out.push({ codes: [code], message: explain(code, exercise, answer) });
    }
  });
  return out;
}

function remarkMessage(r: { code: RemarkCode; parts?: string[] }, data: CoreExercise, parsed: readonly number[]): string {
  switch (r.code) {
    case 'negated':
      return 'The same rotation: q and −q are the two quaternions of every rotation, so −q is right too.';
    case 'equal-arcs':
      return 'q₁·q₂ = 0: the arcs to q₂ and to −q₂ are equally short (90° on the sphere each), so both are right.';
    case 'follow-through': {
      const names = (r.parts ?? []).map((id) => partWords(data.type, id).name).join(' and ');
      return `Right for your own answer for ${names}, so half its credit: fix ${names} and this part follows.`;
    }
    case 'outside-range': {
      // The angle as written, and the one from 0° to 180° asked (the core's solution).
      const [radians, written, unit] = parsed;
      const degrees = unit === 1 ? written : (radians * 180) / Math.PI;
      const theta = data.parts.find((p) => p.id === 'angle')?.solution[1] ?? 0;
      // The same angle about the same axis (420° for 60°), or minus it (300° for 60° about −n).
      const turns = (degrees - theta) / 360;
      const flip = Math.abs(turns - Math.round(turns)) > 1e-3;
      const d = (x: number) => `${minus(rounded(x, 2))}°`;
      return flip
        ? `The same rotation: ${d(degrees)} about n is ${d(theta)} about −n. The question asks for an angle from 0° to 180°: write ${d(theta)} about −n.`
        : `The same rotation: ${d(degrees)} about n is ${d(theta)} about n. The question asks for an angle from 0° to 180°: write ${d(theta)}.`;
    }
  }
}

// ---------------------------------------------------------------------------------------
// Words

/** The active-rotation convention of this project, named where an answer amounts to another one. */
const CONVENTION = 'quatlab uses Hamilton quaternions (ij = k) and active rotations: q = q₁q₂ applies q₂ first, then q₁, and v turns by q v q⁻¹.';

const MESSAGES: Record<MistakeCode, string> = {
  'full-angle': 'Your answer uses the full angle θ where the formula takes θ/2: q = (cos θ/2, sin θ/2 · n). q appears twice in q p q⁻¹, and each factor turns v by θ/2, θ in all.',
  'half-angle': 'Your angle is θ/2, not θ: w = cos(θ/2), so the angle is θ = 2·arccos(w) (or 2·atan2(‖v‖, w)). Double it.',
  'degrees-as-radians': 'Your answer put the degrees into sin and cos as if they were radians. sin and cos take radians: convert θ° to θ·π/180 first (and write a unit, 90° or π/2, when you answer an angle: a bare number is read as radians).',
  'unnormalized-axis': 'Your answer uses the axis without dividing it by its length. Divide first: n = a/‖a‖. q = (cos θ/2, sin θ/2 · n) is a rotation by θ only for a unit n.',
  'reversed-order': `Your answer has the factors in the other order: quaternion products do not commute. ${CONVENTION} The other order is what the passive convention (turning the frame, not the vector) gives.`,
  'conjugate-for-inverse': 'Your answer uses the conjugate q* where the inverse q⁻¹ = q*/‖q‖² belongs. They differ unless ‖q‖ = 1: q p q* scales the vector by ‖q‖².',
  'component-order': 'Your list has the right numbers in the wrong order: read with w at the other end, it is the right answer. Check whether w comes first or last.',
  'cross-sign': "Your answer has the cross product the wrong way round: v′ × v where the product (s s′ − v·v′, v × v′ + s v′ + s′ v) has v × v′. In Hamilton's product that is the product in the other order (it is also the JPL or Shuster product, a left-handed convention where ij = −k).",
  'sin-cos-swapped': 'Your answer has cos and sin swapped: the real part is cos θ/2 and the vector part sin θ/2 · n.',
  'missing-cross': 'Your answer leaves out the cross product v × v′: quaternions do not commute, and that term is what makes q q′ differ from q′ q.',
  'dot-sign': 'Your real part adds v·v′ where it should subtract it: the real part is s s′ − v·v′, because i² = j² = k² = −1.',
  'sign-of-conjugate': 'Your conjugate has the wrong signs: q* = (s, −v) keeps the real part and negates only the vector part.',
  'norm-squared-for-norm': 'Your answer is ‖q‖², the squared norm (s² + x² + y² + z²); the norm ‖q‖ is its square root.',
  'norm-for-norm-squared': 'Your answer divides q* by the norm ‖q‖; the inverse divides by the squared norm: q⁻¹ = q*/‖q‖², because q q* = ‖q‖². (Some textbooks call q q* the magnitude; it is the squared norm.)',
  transpose: 'Your matrix is the transposed matrix (rows and columns exchanged): the matrix of q*, the rotation the other way. That is what the passive convention (turning the frame) gives, or a column-major matrix (three.js, WebGL) read as rows. Row 1 is (1 − 2(y² + z²), 2xy − 2sz, 2xz + 2sy).',
  'lerp-for-slerp': 'Your answer is a straight-line blend (1 − u)q₁ + u q₂ (normalized or not); slerp moves along the arc: q₁ sin((1−u)ω)/sin ω + q₂ sin(uω)/sin ω with ω = arccos(q₁·q₂).',
  'long-way': 'Your answer goes the long way round: q₁·q₂ < 0, so negate q₂ first (−q₂ is the same rotation) and take ω from the new dot product.',
  'swapped-weights': 'Your answer has the weights swapped: q₁ gets sin((1−u)ω)/sin ω and q₂ gets sin(uω)/sin ω, so that u = 0 gives q₁.',
  'opposite-sense': 'Your answer turns the other way: it is the inverse rotation, θ about −n (or −θ about n), whose quaternion is the conjugate q*. Check the sign of the angle.',
  unchanged: 'Your answer is the value you were given, unchanged: the step that transforms it is missing.',
  'missing-inverse': 'Your answer is q p q: the rotation is q p q⁻¹, with the inverse on the right (for a unit q, q⁻¹ = q* = (s, −v)).',
  'componentwise-product': 'Your answer multiplies component by component; the Hamilton product mixes them: q q′ = (s s′ − v·v′, v × v′ + s v′ + s′ v).',
  'degrees-in-weights': 'Your weights put ω into sin in degrees: sin((1−u)ω)/sin ω and sin(uω)/sin ω take ω in radians (ω° · π/180).',
  'unnormalized-quaternion': 'Your angle comes from w of q as given, but q is not a unit quaternion, so w is not cos(θ/2): divide q by ‖q‖ first (or use θ = 2·atan2(‖v‖, w), which does not need it).',
  'added-instead-of-multiplied': 'Your answer adds the rotations; rotations compose by multiplying their quaternions, not by adding them (nor by adding the axis–angle vectors): q = q₁q₂.',
  'norm-without-scalar': 'Your norm leaves out the real part: ‖q‖² = s² + x² + y² + z², with s².',
  'componentwise-reciprocal': 'Your inverse takes the reciprocal of each component; the inverse is q⁻¹ = q*/‖q‖² = (s, −v)/(s² + x² + y² + z²).',
  'not-unit': 'Your quaternion is not a unit quaternion: its norm is not 1, and a rotation quaternion always has norm 1 (cos²(θ/2) + sin²(θ/2) = 1 with a unit axis). Check each number you put in.',
  'length-changed': 'Your vector does not have the length of v: a rotation keeps lengths, so ‖v′‖ must equal ‖v‖. Check the two products, q p and then (q p) q⁻¹, term by term.',
};

/** Words that depend on the exercise's type. */
const TYPE_MESSAGES: Partial<Record<ExerciseType, Partial<Record<MistakeCode, string>>>> = {
  'axis-angle-to-quaternion': {
    'opposite-sense': 'Your quaternion turns the other way: it is the rotation by −θ, the conjugate q* = (cos θ/2, −sin θ/2 · n). Keep the sign of the angle: a negative angle makes sin θ/2 negative, and the vector part then points along −n.',
  },
  multiply: {
    'reversed-order': 'Your answer is q₂q₁: quaternion products do not commute, and q₁q₂ ≠ q₂q₁. Keep q₁ on the left: s and v come from q₁, s′ and v′ from q₂ (the other order is the same as taking v′ × v instead of v × v′ in the vector part; nothing else changes).',
  },
  compose: {
    'reversed-order': `Your answer is q₂q₁, the other order. Here q = q₁q₂: q₂ is applied first, then q₁, r = q₁(q₂ v q₂⁻¹)q₁⁻¹ (the right factor acts first). q₂q₁ is what a left-to-right reading or the passive convention (turning the frame) gives.`,
    'opposite-sense': 'Your quaternion turns the other way: it is the inverse of the combined rotation (its conjugate q*), or both rotations taken with the opposite angle. Check the sign of each angle: sin θ/2 has the sign of θ.',
    'not-unit': 'Your quaternion is not a unit quaternion: its norm is not 1, but q₁ and q₂ are unit quaternions and so is their product. Check q₁, q₂ and each term of the product.',
  },
  'rotate-vector': {
    'reversed-order': 'Your answer is q⁻¹ p q: the passive rotation (the frame turned by q, the vector held still), which turns v the other way, as the inverse rotation would. quatlab uses active rotations: v turns by q p q⁻¹, with q on the left.',
    'opposite-sense': 'Your v′ is turned the other way: by −θ instead of θ (the same as q⁻¹ p q, the frame turned instead of the vector). Check the sign of sin θ/2 in q, and keep q on the left: q p q⁻¹.',
    'cross-sign': "Your q p is p q: the factors are in the other order. Hamilton's product does not commute: keep q on the left (p q is the same as taking v′ × v instead of v × v′ in the vector part, the JPL left-handed product, where ij = −k).",
    'conjugate-for-inverse': 'Your answer is q p q*: with ‖q‖ ≠ 1 that scales the vector by ‖q‖². Rotate with q p q⁻¹, where q⁻¹ = q*/‖q‖² (or normalize q first).',
  },
  slerp: {
    'full-angle': 'Your answer doubles ω: ω = arccos(q₁·q₂) is already the angle on the sphere, half the turn between the two orientations. Use it as it is in sin((1−u)ω)/sin ω and sin(uω)/sin ω.',
    'opposite-sense': 'Your quaternion turns the other way: it is the conjugate of the right value, the inverse rotation. The weights multiply q₁ and q₂ as they are: keep the signs of their vector parts.',
    'not-unit': 'Your quaternion is not a unit quaternion: its norm is not 1, but slerp between unit quaternions stays on the unit sphere. Check the two weights and their sum.',
  },
  'quaternion-to-axis-angle': {
    'opposite-sense': 'Your angle and axis turn the other way: θ about −n (or −θ about n) is the inverse rotation. Flip the sign of one of them.',
  },
};

const isMistake = (c: unknown): c is MistakeCode => typeof c === 'string' && Object.prototype.hasOwnProperty.call(MESSAGES, c);

/**
 * The explanation of a mistake, in words (for the exercise's type where it matters; with
 * the exercise's own angle where it is given, as for `opposite-sense` in
 * axis-angle-to-quaternion: "the rotation by +90° where −90° was asked"). `answer` (a
 * {@link PartResult}'s `part` and `parsed`) gives the words for that part and the student's
 * own number where they differ: rotate-vector's `qp` step, a bare angle ("60 means 60 rad").
 *
 * @throws QuatError `INVALID_ARGUMENT` for a code that is not a {@link MistakeCode}, or an
 *   exercise that is not an object with one of the {@link EXERCISE_TYPES}.
 */
export function explain(
  code: MistakeCode,
  exercise?: Pick<Exercise, 'type'> & Partial<Pick<Exercise, 'given'>>,
  answer?: { part?: string; parsed?: readonly number[] },
): string {
  if (!isMistake(code)) throw invalid('the mistake code', 'one of the MistakeCode strings', code);
  if (exercise === undefined) return MESSAGES[code];
  if (typeof exercise !== 'object' || exercise === null) throw invalid('exercise', 'an exercise (or undefined)', exercise);
  const { type, given } = exerciseFields(exercise);
  const { part: answerPart, parsed } = ownFields(answer);
  if (!isType(type)) throw invalid('exercise.type', `one of ${EXERCISE_TYPES.join(', ')}`, type);
  if (code === 'opposite-sense' && type === 'axis-angle-to-quaternion') {
    // With the exercise's own angle, when it is given: "+90° where −90° was asked".
    const angle = Array.isArray(given) ? (given as GivenValue[]).find((g) => g?.name === 'angle')?.values : undefined;
    const degrees = Array.isArray(angle) ? angle[1] : undefined;
    if (typeof degrees === 'number' && Number.isFinite(degrees) && degrees !== 0) {
      const signed = (d: number) => `${d < 0 ? '−' : '+'}${decimal(Math.abs(d))}°`;
      return `Your quaternion turns the other way: it is the rotation by ${signed(-degrees)} where ${signed(degrees)} was asked, the conjugate q* = (cos θ/2, −sin θ/2 · n). Keep the sign of θ when you halve it: here θ/2 = ${signed(degrees / 2)}, and sin θ/2 has that sign.`;
    }
  }
  if (code === 'opposite-sense' && type === 'rotate-vector' && answerPart === 'qp') {
    const shown = Array.isArray(given) && (given as GivenValue[]).some((g) => g?.name === 'q');
    return shown
      ? 'Your q p is q* p: the conjugate of q, the rotation the other way. Multiply by q as given, on the left: q p.'
      : 'Your q p is q* p: q built for the other sense, by −θ instead of θ. Check the sign of sin θ/2 in q (it has the sign of θ), and keep q on the left.';
  }
  const angle = Array.isArray(parsed) && parsed.length === 3 && parsed.every((x) => typeof x === 'number' && Number.isFinite(x)) ? (parsed as number[]) : undefined;
  if (code === 'degrees-as-radians' && type === 'quaternion-to-axis-angle' && angle && angle[2] === 2) {
    // A bare number, read as radians: the student's own number, from the core's reading.
    const [radians, written] = angle;
    const pi = piText(written / 180);
    return `Your angle has no unit, so it is read as radians: ${decimalText(written)} means ${decimalText(written)} rad (${minus(rounded((radians * 180) / Math.PI, 2))}°). Write ${decimalText(written)}°${pi ? ` (or ${pi})` : ''}.`;
  }
  return TYPE_MESSAGES[type]?.[code] ?? MESSAGES[code];
}

/** x·π as plain text when x is a small fraction (π/3, 2π/3), else undefined. */
function piText(x: number): string | undefined {
  const e = exact(x);
  if (!e || e.root !== 1 || e.num === 0) return undefined;
  const top = e.num === 1 ? 'π' : `${e.num}π`;
  return `${e.sign < 0 ? '−' : ''}${e.den === 1 ? top : `${top}/${e.den}`}`;
}

// Each part's label (TeX) and name (words), by part id; a part named for its type otherwise.
const PART_WORDS: Record<string, { label: string; name: string }> = {
  product: { label: 'q_1 q_2', name: 'the product q₁q₂' },
  conjugate: { label: 'q^*', name: 'the conjugate q*' },
  norm: { label: '\\lVert q \\rVert', name: 'the norm ‖q‖' },
  inverse: { label: 'q^{-1}', name: 'the inverse q⁻¹' },
  qp: { label: 'q\\,p', name: 'the product q p' },
  result: { label: "\\mathbf v'", name: 'the rotated vector v′' },
  matrix: { label: 'M', name: 'the 3×3 rotation matrix M' },
  angle: { label: '\\theta', name: 'the angle θ' },
  axis: { label: '\\hat n', name: 'the unit axis n' },
};

function partWords(type: ExerciseType, id: string): { label: string; name: string } {
  if (Object.hasOwn(PART_WORDS, id)) return PART_WORDS[id];
  return type === 'slerp' ? { label: '\\operatorname{slerp}', name: 'the interpolated quaternion' } : { label: 'q', name: 'the quaternion q' };
}

function describePart(data: CoreExercise, id: string, order: string): Pick<ExercisePart, 'label' | 'name' | 'format'> {
  const words = partWords(data.type, id);
  const p = data.parts.find((x) => x.id === id);
  let format = '';
  switch (p?.answer) {
    case 'quaternion':
      format = `w + xi + yj + zk (also (1 + i)/2), (s, [x, y, z]), or a list of four in the order ${order === 'xyzw' ? '[x, y, z, w] (w last)' : '[w, x, y, z] (w first)'}`;
      break;
    case 'vector':
    case 'axis':
      format = '(x, y, z)';
      break;
    case 'number':
      format = 'a number, e.g. √2 or 3/2';
      break;
    case 'angle':
      format = 'an angle with a unit, e.g. 120° or 2π/3 (no unit: radians)';
      break;
    case 'matrix':
      format = 'three rows, e.g. 1 0 0; 0 1 0; 0 0 1';
      break;
  }
  return { ...words, format };
}

// ---------------------------------------------------------------------------------------
// Exact numbers: the problems use ½, √2/2, √3/2 and the like, shown as such.

const ROOTS = [1, 2, 3, 6];
const DENOMINATORS = [1, 2, 3, 4, 6, 8, 9, 12, 18];

/** x as (sign, numerator, root, denominator) when it is a small multiple of √1, √2, √3 or √6. */
function exact(x: number): { sign: number; num: number; root: number; den: number } | undefined {
  if (!Number.isFinite(x)) return undefined;
  if (Math.abs(x) < 1e-12) return { sign: 1, num: 0, root: 1, den: 1 };
  for (const root of ROOTS) {
    for (const den of DENOMINATORS) {
      const num = (Math.abs(x) * den) / Math.sqrt(root);
      const n = Math.round(num);
      if (n >= 1 && n <= 48 && Math.abs(num - n) < 1e-9) {
        // √2/2 rather than 1/√2: the root stays on top; the fraction is reduced.
        const g = gcd(n, den);
        return { sign: Math.sign(x), num: n / g, root, den: den / g };
      }
    }
  }
  return undefined;
}

function gcd(a: number, b: number): number {
  return b === 0 ? a : gcd(b, a % b);
}

/** 4 decimals, no trailing zeros (one argument: it is passed to map). */
function decimal(x: number): string {
  return rounded(x, 4);
}

function rounded(x: number, digits: number): string {
  const s = x.toFixed(digits).replace(/(\.\d*?)0+$/, '$1').replace(/\.$/, '');
  return s === '-0' ? '0' : s;
}

/** A number as TeX: exact when it is a nice one (\frac{\sqrt 2}{2}), else 4 decimals. */
export function numberTex(x: number): string {
  const e = exact(x);
  if (!e) return decimal(x);
  if (e.num === 0) return '0';
  const top = e.root === 1 ? `${e.num}` : `${e.num === 1 ? '' : e.num}\\sqrt{${e.root}}`;
  const body = e.den === 1 ? top : `\\tfrac{${top}}{${e.den}}`;
  return `${e.sign < 0 ? '-' : ''}${body}`;
}

/** 4 decimals, no trailing zeros, with a real minus sign (U+2212): numbers a student reads. */
export function decimalText(x: number): string {
  return minus(decimal(x));
}

/** ASCII '-' as the minus sign U+2212. */
function minus(s: string): string {
  return s.replace(/-/g, '−');
}

/** A number as plain text: exact when nice (√2/2), else 4 decimals; the minus sign U+2212. */
export function numberText(x: number): string {
  const e = exact(x);
  if (!e) return decimalText(x);
  if (e.num === 0) return '0';
  const top = e.root === 1 ? `${e.num}` : `${e.num === 1 ? '' : e.num}√${e.root}`;
  return `${e.sign < 0 ? '−' : ''}${e.den === 1 ? top : `${top}/${e.den}`}`;
}

/**
 * w + xi + yj + zk as plain text, each number written by `number` (exact where possible by
 * default): zero terms left out, a coefficient 1 not written ("i", not "1i"), the minus sign
 * U+2212 between terms ("0.3827 − 0.9239k", never "+ -"), and a space before the unit only
 * after a fraction or a root ("√2/2 − √2/2 i"). The one plain-text quaternion writer (hints,
 * worked solutions' notes, previews).
 */
export function quaternionText(q: readonly number[], number: (x: number) => string = numberText): string {
  const terms: string[] = [];
  ['', 'i', 'j', 'k'].forEach((unit, k) => {
    const t = minus(number(q[k]));
    if (t === '0') return;
    const negative = t.startsWith('−');
    const magnitude = negative ? t.slice(1) : t;
    const coefficient = unit && magnitude === '1' ? '' : unit && /[/√]/.test(magnitude) ? `${magnitude} ` : magnitude;
    terms.push(`${terms.length === 0 ? (negative ? '−' : '') : negative ? ' − ' : ' + '}${coefficient}${unit}`);
  });
  return terms.length ? terms.join('') : '0';
}

/** (x, y, z) as plain text, each number written by `number` (exact where nice by default). */
export function vectorText(v: readonly number[], number: (x: number) => string = numberText): string {
  return `(${v.map((x) => minus(number(x))).join(', ')})`;
}

/**
 * w + xi + yj + zk as TeX, each number written by `number` (exact where possible by default):
 * zero terms left out, a coefficient 1 not written. The one quaternion writer of the TeX shown.
 */
export function quaternionTex(q: readonly number[], number: (x: number) => string = numberTex): string {
  const terms: string[] = [];
  ['', 'i', 'j', 'k'].forEach((unit, k) => {
    const t = number(q[k]);
    if (t === '0') return;
    const negative = t.startsWith('-');
    const magnitude = negative ? t.slice(1) : t;
    const coefficient = unit && magnitude === '1' ? '' : magnitude;
    terms.push(`${terms.length === 0 ? (negative ? '-' : '') : negative ? ' - ' : ' + '}${coefficient}${unit}`);
  });
  return terms.length ? terms.join('') : '0';
}

/** (x, y, z) as TeX. */
export function vectorTex(v: readonly number[]): string {
  return `\\left(${v.map(numberTex).join(',\\ ')}\\right)`;
}

/** A row-major matrix as TeX. */
export function matrixTex(m: readonly number[], size = 3): string {
  const rows = [];
  for (let r = 0; r < size; r++) rows.push(m.slice(r * size, r * size + size).map(numberTex).join(' & '));
  return `\\begin{pmatrix}${rows.join('\\\\')}\\end{pmatrix}`;
}

/** An angle as TeX: degrees, or a fraction of π when the exercise shows radians. */
function angleTex(values: readonly number[]): string {
  const [, degrees, inRadians] = values;
  if (!inRadians) return `${degrees}^\\circ`;
  const e = exact(degrees / 180);
  if (!e || e.root !== 1) return decimal(values[0]);
  const sign = e.sign < 0 ? '-' : '';
  if (e.num === 0) return '0';
  const top = e.num === 1 ? '\\pi' : `${e.num}\\pi`;
  return `${sign}${e.den === 1 ? top : `\\tfrac{${top}}{${e.den}}`}`;
}

const SYMBOL: Record<string, string> = {
  axis: '\\mathbf a',
  angle: '\\theta',
  v: '\\mathbf v',
  q: 'q',
  q1: 'q_1',
  q2: 'q_2',
  axis1: '\\mathbf a_1',
  angle1: '\\theta_1',
  axis2: '\\mathbf a_2',
  angle2: '\\theta_2',
  u: 'u',
};

/** One given value as TeX: `\theta = 90^\circ`. */
export function givenTex(g: GivenValue): string {
  const symbol = SYMBOL[g.name] ?? g.name;
  switch (g.kind) {
    case 'axis':
    case 'vector':
      return `${symbol} = ${vectorTex(g.values)}`;
    case 'angle':
      return `${symbol} = ${angleTex(g.values)}`;
    case 'quaternion':
      return `${symbol} = ${quaternionTex(g.values)}`;
    case 'quaternion-xyzw': {
      const [w, x, y, z] = g.values;
      return `${symbol} = [${[x, y, z, w].map(numberTex).join(',\\ ')}]\\ \\text{(x, y, z, w)}`;
    }
    case 'number':
      return `${symbol} = ${numberTex(g.values[0])}`;
  }
}

function promptOf(data: CoreExercise): { text: string; tex: string } {
  const has = (name: string) => data.given.some((g) => g.name === name);
  let text: string;
  switch (data.type) {
    case 'axis-angle-to-quaternion':
      text = 'Write the unit quaternion q of the rotation by θ about the axis a.';
      break;
    case 'multiply':
      text = 'Compute the Hamilton product q₁q₂.';
      break;
    case 'inverse':
      text = 'For q, find the conjugate q*, the norm ‖q‖ and the inverse q⁻¹.';
      break;
    case 'rotate-vector':
      text =
        (has('q') ? 'Rotate v by the quaternion q (not a unit quaternion): ' : 'Rotate v by θ about the axis a: ') +
        (data.mode === 'steps' ? 'compute q p with p = (0, v), then v′ from q p q⁻¹ = (0, v′).' : 'find v′, where q p q⁻¹ = (0, v′) with p = (0, v).');
      break;
    case 'compose':
      text = has('q1')
        ? 'q₂ is applied first, then q₁. Write the single quaternion q = q₁q₂ of the combined rotation.'
        : 'Rotate first by q₂ (θ₂ about a₂), then by q₁ (θ₁ about a₁): q₂ is applied first, then q₁. Write the single unit quaternion q = q₁q₂ of the combined rotation.';
      break;
    case 'to-matrix':
      text = 'Write the 3×3 rotation matrix M of q (so that M v = q v q⁻¹), row by row.';
      break;
    case 'slerp':
      text = 'Compute slerp(q₁, q₂, u), on the shortest path.';
      break;
    case 'quaternion-to-axis-angle':
      text = 'Find the rotation angle θ (from 0° to 180°) and the unit axis n of q.';
      break;
  }
  const tex = data.given.map(givenTex).join(',\\quad ');
  return { text, tex };
}

/** The values read, in plain text, as the preview shows them (4 decimals). */
function showValues(answer: AnswerKind, v: number[]): string {
  switch (answer) {
    case 'quaternion':
      return quaternionText(v, decimalText);
    case 'vector':
    case 'axis':
      return vectorText(v, decimalText);
    case 'number':
      return decimalText(v[0]);
    case 'angle': {
      const [radians, written, unit] = v;
      // Degrees to two decimals: what a student reads (the radians keep four).
      const degrees = minus(rounded((radians * 180) / Math.PI, 2));
      if (unit === 1) return `${decimalText(written)}° = ${decimalText(radians)} rad`;
      return `${decimalText(radians)} rad = ${degrees}°${unit === 2 ? ' (no unit: read as radians)' : ''}`;
    }
    case 'matrix': {
      const size = v.length === 16 ? 4 : 3;
      const rows = [];
      for (let r = 0; r < size; r++) rows.push(v.slice(r * size, r * size + size).map(decimalText).join('  '));
      return rows.join(' ; ');
    }
  }
}
