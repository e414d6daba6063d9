// What a set is made of: one item per exercise (type, seed, level, mode, what it hides),
// from the set's child <quatlab-exercise> elements or generated from its attributes, each
// seed derived from the set's seed so that the same set seed gives the same set.
import { EXERCISE_TYPES, type ExerciseMode, type ExerciseType, generateExercise } from '../../index.js';
import { tooLong } from '../shared/attributes.js';
import { MAX_COUNT, type SetOptions, readLevel, readMode, wholeNumber } from './attributes.js';

/** One exercise of the set, as its `<quatlab-exercise>` is made. */
export interface PlanItem {
  type: ExerciseType;
  seed: number;
  level: 1 | 2 | 3;
  mode: ExerciseMode;
  /** A child's own `hide` (the set adds `new` and `share`: it draws the seeds and shares itself). */
  hide: string;
  /** The seed was written on the child (not derived): a retry still draws a new one. */
  pinned: boolean;
}

/** A 32-bit mix (the finalizer of MurmurHash3): nearby inputs give unrelated seeds. */
function mix32(x: number): number {
  x = Math.imul(x ^ (x >>> 16), 0x85ebca6b);
  x = Math.imul(x ^ (x >>> 13), 0xc2b2ae35);
  return (x ^ (x >>> 16)) >>> 0;
}

/** The seed of exercise `index` of a set drawn from `setSeed`. */
export function derivedSeed(setSeed: number, index: number): number {
  return mix32((setSeed + Math.imul(index + 1, 0x9e3779b9)) >>> 0);
}

/** The seed a retry of a wrong exercise uses: another problem of the same type, reproducibly. */
export function retrySeed(seed: number): number {
  const next = mix32((seed ^ 0x5bd1e995) >>> 0);
  return next === seed ? (seed + 1) >>> 0 : next;
}

/** `mode` where the type has it (steps is rotate-vector's), else `final`. */
function modeFor(type: ExerciseType, level: 1 | 2 | 3, mode: ExerciseMode): ExerciseMode {
  if (mode === 'final') return mode;
  try {
    generateExercise(type, { seed: 0, level, mode });
    return mode;
  } catch {
    return 'final';
  }
}

/** The items of a set generated from its attributes. */
export function generatedPlan(options: SetOptions, setSeed: number): PlanItem[] {
  const types = options.types;
  const count = Math.min(options.count ?? types.length, MAX_COUNT);
  return Array.from({ length: count }, (_, k) => {
    const type = types[k % types.length];
    return { type, seed: derivedSeed(setSeed, k), level: options.level, mode: modeFor(type, options.level, options.mode), hide: '', pinned: false };
  });
}

/** The items of a set made of child `<quatlab-exercise>` elements, and what is wrong with their attributes. */
export function childPlan(children: readonly Element[], setSeed: number): { items: PlanItem[]; problems: string[] } {
  const problems: string[] = [];
  const items = children.slice(0, MAX_COUNT).map((child, k): PlanItem => {
    const read = <T>(name: string, reader: (text: string) => T, fallback: T): T => {
      const text = child.getAttribute(name);
      if (text === null) return fallback;
      const long = tooLong(name, text);
      if (long) {
        problems.push(`exercise ${k + 1}: ${long}`);
        return fallback;
      }
      try {
        return reader(text);
      } catch (error) {
        problems.push(`exercise ${k + 1}: ${name}="${text}": ${(error as Error).message}`);
        return fallback;
      }
    };
    const type = read<ExerciseType>('type', (t) => {
      if (!EXERCISE_TYPES.includes(t.trim() as ExerciseType)) throw new Error(`expected one of ${EXERCISE_TYPES.join(', ')}`);
      return t.trim() as ExerciseType;
    }, 'rotate-vector');
    const level = read('level', readLevel, 1);
    const seed = read<number | undefined>('seed', wholeNumber(0, 0xffffffff), undefined);
    const mode = read('mode', readMode, 'final');
    const hide = read('hide', (t) => t, '');
    return { type, seed: seed ?? derivedSeed(setSeed, k), level, mode: modeFor(type, level, mode), hide, pinned: seed !== undefined };
  });
  if (children.length > MAX_COUNT) problems.push(`the set has ${children.length} exercises; only the first ${MAX_COUNT} are used`);
  return { items, problems };
}

/** What identifies a set's plan in storage: its exercises' types, levels, modes and written seeds (not the derived ones). */
export function planSignature(items: readonly PlanItem[], seedAttribute: number | undefined): string {
  return JSON.stringify([seedAttribute ?? null, items.map((i) => [i.type, i.level, i.mode, i.pinned ? i.seed : null])]);
}
