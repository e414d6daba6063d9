// The exercise data types, shared by the API (exercise.ts), its words (exercise-words.ts)
// and the element, and the checks of the fields a caller passes.
import { describe } from './args.js';
import { type ParseDetail, QuatError } from './errors.js';
// The names and codes, generated from the Rust tables at build time (web/scripts/run.mjs).
import type * as Generated from '../generated/exercise-codes.js';
import { EXERCISE_TYPE_NAMES } from '../generated/exercise-codes.js';

/** The exercise types (generated from the Rust table, `Kind::ALL`). */
export type ExerciseType = Generated.ExerciseType;

/** Every exercise type, in the order of the docs. */
export const EXERCISE_TYPES: readonly ExerciseType[] = EXERCISE_TYPE_NAMES;

/** `final`: one answer; `steps` (rotate-vector only): q p first, then the result. */
export type ExerciseMode = 'final' | 'steps';

/** What an answer is, which decides how it is read. */
export type AnswerKind = Generated.AnswerKind;

/** The stable codes of the mistakes the checker recognizes (generated from `Mistake::ALL`). */
export type MistakeCode = Generated.MistakeCode;

/**
 * The stable codes of remarks: `negated` (−q accepted for q: the same rotation),
 * `equal-arcs` (slerp with q₁·q₂ = 0: both arcs are equally short, both accepted),
 * `follow-through` (wrong, but right for the student's own wrong earlier answer: half credit),
 * `outside-range` (quaternion-to-axis-angle: the same rotation, but an angle outside the
 * 0°–180° asked, as 300° about −n for 60° about n), `normalized` (rotate-vector's steps:
 * (q/‖q‖) p accepted for q p, the same rotation), `read-back` (a wrong rotation answer no
 * named mistake explains: what it is, see {@link Reading}), `gimbal-lock` (quaternion-to-euler
 * at lock: any split of the sum or difference of the first and third angles is right),
 * `other-angles` (quaternion-to-euler: the other set of angles of the same rotation).
 */
export type RemarkCode = Generated.RemarkCode;

/**
 * What a wrong rotation answer is (the `read-back` remark): a quaternion (divided by its
 * `norm`) or matrix read as the rotation by `angle` degrees (0–180) about the unit `axis`
 * ((0, 0, 0): no turn); a matrix that is no rotation, and why; a rotated vector that is v
 * turned about the problem's axis by `angle` degrees (−180 to 180), or that is not (its
 * component `along` the axis is not v's, `expected`); an angle and axis as the unit
 * `quaternion` (w, x, y, z) of that turn, w ≥ 0.
 */
export type Reading =
  | { kind: 'rotation'; angle: number; axis: [number, number, number]; norm: number }
  | { kind: 'not-rotation'; reason: 'columns-not-unit' | 'columns-not-perpendicular' | 'reflection' }
  | { kind: 'turned'; angle: number; axis: [number, number, number] }
  | { kind: 'off-axis'; along: number; expected: number; axis: [number, number, number] }
  | { kind: 'axis-angle'; quaternion: [number, number, number, number] };

/** One given value of a problem. */
export interface GivenValue {
  /** `axis`, `angle`, `v`, `q`, `q1`, `q2`, `axis1`, `angle1`, `axis2`, `angle2`, `u`. */
  name: string;
  /**
   * `axis` and `vector`: (x, y, z); `angle`: (radians, degrees, 1 if shown in radians else 0);
   * `quaternion`: (w, x, y, z); `quaternion-xyzw`: the same values, shown as a list x, y, z, w;
   * `number`: one value.
   */
  kind: 'axis' | 'angle' | 'vector' | 'quaternion' | 'quaternion-xyzw' | 'number' | 'euler-sequence' | 'euler-angles';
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
  /**
   * Which wrong form of the mistake gave the answer, where it has several: compose's
   * `inverse` ((q₁q₂)*), `both` (both factors), `q1`, `q2` (one factor); inverse's
   * `unconjugated` (q/‖q‖²), `all-negated` (−q/‖q‖²), `scalar-negated` ((−s, v)/‖q‖²).
   */
  form?: string;
}

/** A note on a part that is not a mistake of its own (see {@link RemarkCode}). */
export interface Remark {
  code: RemarkCode;
  /** What it means, in words. */
  message: string;
  /** For `follow-through`: the ids of the earlier parts whose wrong answers this part follows. */
  parts?: string[];
  /** For `read-back`: what the answer is. */
  reading?: Reading;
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

/** A problem as the core gives it (before the words). */
export interface CoreExercise {
  type: ExerciseType;
  seed: number;
  level: 1 | 2 | 3;
  mode: ExerciseMode;
  given: GivenValue[];
  parts: Omit<ExercisePart, 'label' | 'name' | 'format'>[];
}

/** A part's verdict as the core gives it (before the words). */
export interface CorePart {
  part: string;
  correct: boolean;
  credit: number;
  diagnoses: { code: MistakeCode; step: string; form?: string }[];
  remarks: { code: RemarkCode; parts?: string[]; reading?: Reading }[];
  parsed: number[];
}

export function invalid(name: string, expected: string, value: unknown): QuatError {
  return new QuatError('INVALID_ARGUMENT', `${name} must be ${expected}, got ${describe(value, true)}`);
}

export const isType = (t: unknown): t is ExerciseType => typeof t === 'string' && (EXERCISE_TYPES as readonly string[]).includes(t);
export const isSeed = (s: unknown): s is number => typeof s === 'number' && Number.isInteger(s) && s >= 0 && s <= 0xffffffff;
