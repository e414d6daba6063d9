// The attributes of <quatlab-exercise-set>, each declared once (shared/declared-attributes.ts).
// The readers below are the set's own (their messages name what is expected; plan.ts reads a
// child exercise's level, mode and seed with them too). A refused value is named in the alert
// and the last good one (the default, before any) stays: the base's rule.
import { EXERCISE_TYPES, type ExerciseMode, type ExerciseType, QuatError } from '../../index.js';
import { attribute, hideAttribute, type ValueOf } from '../shared/declared-attributes.js';

/** The most exercises a set has (each one is a live `<quatlab-exercise>`). */
export const MAX_COUNT = 20;

export const wholeNumber = (min: number, max: number) => (text: string): number => {
  const n = Number(text.trim());
  if (text.trim() === '' || !Number.isInteger(n) || n < min || n > max) throw new QuatError('OUT_OF_RANGE', `expected a whole number from ${min} to ${max}`);
  return n;
};

function readTypes(text: string): ExerciseType[] {
  const words = text.trim().split(/[\s,]+/).filter(Boolean);
  const unknown = words.filter((w) => !EXERCISE_TYPES.includes(w as ExerciseType));
  if (!words.length || unknown.length) throw new QuatError('INVALID_ARGUMENT', `${unknown.length ? `${unknown.map((w) => `"${w}"`).join(', ')}: ` : ''}expected exercise types from ${EXERCISE_TYPES.join(', ')}`);
  return words as ExerciseType[];
}

export function readLevel(text: string): 1 | 2 | 3 {
  return wholeNumber(1, 3)(text) as 1 | 2 | 3;
}

export function readMode(text: string): ExerciseMode {
  const mode = text.trim();
  if (mode !== 'final' && mode !== 'steps') throw new QuatError('INVALID_ARGUMENT', 'expected final or steps (steps applies to rotate-vector; the other types are asked for the final answer)');
  return mode;
}

function readMastery(text: string): number {
  const n = Number(text.trim());
  if (text.trim() === '' || !Number.isFinite(n) || n < 0 || n > 1) throw new QuatError('OUT_OF_RANGE', 'expected a fraction of the full score from 0 to 1, e.g. 0.8');
  return n;
}

const readKey = (text: string): string | undefined => text || undefined;

/** The attributes. `undefined` defaults: the number of types for count, a drawn seed, no storage. */
export const SET_ATTRIBUTES = {
  types: attribute(readTypes, {
    default: [...EXERCISE_TYPES],
    doc: 'the exercise types of a generated set, in order, separated by spaces or commas (a type may repeat); they repeat until count is reached. Default: every type. Not used when the set has <quatlab-exercise> children.',
  }),
  count: attribute<number | undefined>(wholeNumber(1, MAX_COUNT), { default: undefined, doc: 'how many exercises a generated set has, 1 to 20. Default: one per type.' }),
  seed: attribute<number | undefined>(wholeNumber(0, 0xffffffff), {
    default: undefined,
    doc: "a whole number 0–4294967295 from which every exercise's seed is derived (a child with its own seed keeps it): the same seed gives the same set everywhere. Without it one is drawn (and kept with storage-key).",
  }),
  level: attribute(readLevel, { default: 1, doc: 'difficulty 1, 2 or 3 of a generated set. Default 1.' }),
  mode: attribute(readMode, { default: 'final', doc: '`final` (default) or `steps` (rotate-vector exercises ask for q p first, then the result).' }),
  mastery: attribute(readMastery, { default: 0.8, doc: 'the fraction of the full score that passes the set, 0 to 1. Default 0.8.' }),
  'storage-key': attribute(readKey, {
    default: undefined,
    doc: "when set, the set (its seeds, each result and the exercise shown) is kept in localStorage, in the item `quatlab:<storage-key>`, and resumed from there; an item quatlab did not write, or another element's, is left alone (and progress not saved). At most 8192 characters are kept.",
  }),
  hide: hideAttribute(
    { progress: '.progress', score: '.score', share: '.share' },
    'what students are not shown, a list of: `progress` (the bar), `score` (the running score), `share` (no Copy link / Copy embed code). ' +
      "A child exercise's own `hide` applies to it (`hide=\"solution hints\"` for a test).",
  ),
};

export type SetAttribute = keyof typeof SET_ATTRIBUTES;

/** The attributes the set is made from: all but `hide` (the base applies it; the set shown stays). */
export const SOURCE_ATTRIBUTES = (Object.keys(SET_ATTRIBUTES) as SetAttribute[]).filter((name) => name !== 'hide');

/** The values a generated set is made from (plan.ts). */
export type SetOptions = { [K in 'types' | 'count' | 'level' | 'mode']: ValueOf<(typeof SET_ATTRIBUTES)[K]> };
