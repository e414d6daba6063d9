// Every attribute of <quatlab-exercise-set>, in one table (name, reader, default, doc) and
// one read function: when the elements' declared attributes land, this table is the
// declaration to port. A reader throws an Error whose message says what was expected; the
// value is then reported (`name="value": expected …`) and the default used.
import { EXERCISE_TYPES, type ExerciseMode, type ExerciseType } from '../../index.js';
import { tooLong } from '../shared/attributes.js';

/** The most exercises a set has (each one is a live `<quatlab-exercise>`). */
export const MAX_COUNT = 20;

export const wholeNumber = (min: number, max: number) => (text: string): number => {
  const n = Number(text.trim());
  if (text.trim() === '' || !Number.isInteger(n) || n < min || n > max) throw new Error(`expected a whole number from ${min} to ${max}`);
  return n;
};

function readTypes(text: string): ExerciseType[] {
  const words = text.trim().split(/[\s,]+/).filter(Boolean);
  const unknown = words.filter((w) => !EXERCISE_TYPES.includes(w as ExerciseType));
  if (!words.length || unknown.length) throw new Error(`${unknown.length ? `${unknown.map((w) => `"${w}"`).join(', ')}: ` : ''}expected exercise types from ${EXERCISE_TYPES.join(', ')}`);
  return words as ExerciseType[];
}

export function readLevel(text: string): 1 | 2 | 3 {
  return wholeNumber(1, 3)(text) as 1 | 2 | 3;
}

export function readMode(text: string): ExerciseMode {
  const mode = text.trim();
  if (mode !== 'final' && mode !== 'steps') throw new Error('expected final or steps (steps applies to rotate-vector; the other types are asked for the final answer)');
  return mode;
}

function readMastery(text: string): number {
  const n = Number(text.trim());
  if (text.trim() === '' || !Number.isFinite(n) || n < 0 || n > 1) throw new Error('expected a fraction of the full score from 0 to 1, e.g. 0.8');
  return n;
}

const readKey = (text: string): string | undefined => text || undefined;

/** One attribute: its name, how its text is read, its value when absent (or refused), its reference doc. */
interface AttributeSpec<T> {
  readonly name: string;
  readonly read: (text: string) => T;
  readonly default: T;
  readonly doc: string;
}
const spec = <T>(name: string, read: (text: string) => T, fallback: T, doc: string): AttributeSpec<T> => ({ name, read, default: fallback, doc });

/** The attributes (the base adds `hide`). `undefined` defaults: the number of types for count, a drawn seed. */
export const SET_ATTRIBUTES = {
  types: spec('types', readTypes, [...EXERCISE_TYPES], 'the exercise types of a generated set, in order, separated by spaces or commas (a type may repeat); they repeat until count is reached. Default: every type. Not used when the set has <quatlab-exercise> children.'),
  count: spec<number | undefined>('count', wholeNumber(1, MAX_COUNT), undefined, `how many exercises a generated set has, 1 to ${MAX_COUNT}. Default: one per type.`),
  seed: spec<number | undefined>('seed', wholeNumber(0, 0xffffffff), undefined, "a whole number 0–4294967295 from which every exercise's seed is derived (a child with its own seed keeps it): the same seed gives the same set everywhere. Without it one is drawn (and kept with storage-key)."),
  level: spec('level', readLevel, 1, 'difficulty 1, 2 or 3 of a generated set. Default 1.'),
  mode: spec<ExerciseMode>('mode', readMode, 'final', '`final` (default) or `steps` (rotate-vector exercises ask for q p first, then the result).'),
  mastery: spec('mastery', readMastery, 0.8, 'the fraction of the full score that passes the set, 0 to 1. Default 0.8.'),
  'storage-key': spec('storage-key', readKey, undefined, 'when set, the set (its seeds, each result and the exercise shown) is kept in localStorage, in the item `quatlab:<storage-key>`, and resumed from there; an item quatlab did not write, or another element\'s, is left alone (and progress not saved). At most 8192 characters are kept.'),
} as const;

export type SetAttribute = keyof typeof SET_ATTRIBUTES;
export const SET_ATTRIBUTE_NAMES = Object.keys(SET_ATTRIBUTES) as SetAttribute[];

/** The values read, one per attribute. */
export type SetOptions = { -readonly [K in SetAttribute]: (typeof SET_ATTRIBUTES)[K]['default'] };

/**
 * Reads every attribute of `el` (or, with `names`, those only): a value too long or refused
 * by its reader is reported and its default used. Returns the values and each problem under
 * its attribute's name.
 */
export function readAttributes(el: Element, names: readonly SetAttribute[] = SET_ATTRIBUTE_NAMES): { options: SetOptions; problems: Map<SetAttribute, string> } {
  const problems = new Map<SetAttribute, string>();
  const options = {} as Record<string, unknown>;
  for (const name of names) {
    const { read, default: fallback } = SET_ATTRIBUTES[name] as AttributeSpec<unknown>;
    const text = el.getAttribute(name);
    options[name] = fallback;
    const long = tooLong(name, text);
    if (long) problems.set(name, long);
    else if (text !== null) {
      try {
        options[name] = read(text);
      } catch (error) {
        problems.set(name, `${name}="${text}": ${(error as Error).message}`);
      }
    }
  }
  return { options: options as SetOptions, problems };
}
