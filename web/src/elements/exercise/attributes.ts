// The attributes of <quatlab-exercise>, each declared once (shared/declared-attributes.ts).
// Level and mode read as written here; whether the type has them, the core says when the
// problem is made (exercise-element.ts), as it does whether target-origin is an origin.
import { EXERCISE_TYPES, type ExerciseType, QuatError } from '../../index.js';
import { text } from '../shared/attribute-readers.js';
import { attribute, hideAttribute } from '../shared/declared-attributes.js';

/** An exercise type's name (spaces around it do not count). */
function exerciseType(written: string): ExerciseType {
  const type = written.trim() as ExerciseType;
  if (!EXERCISE_TYPES.includes(type)) throw new QuatError('INVALID_ARGUMENT', `expected one of ${EXERCISE_TYPES.join(', ')}`);
  return type;
}

/** A seed: a whole number from 0 to 2³² − 1. */
function seed(written: string): number | undefined {
  const n = Number(written.trim());
  if (written.trim() === '' || !Number.isInteger(n) || n < 0 || n > 0xffffffff) throw new QuatError('OUT_OF_RANGE', 'expected a whole number from 0 to 4294967295');
  return n;
}

export const EXERCISE_ATTRIBUTES = {
  hide: hideAttribute({ solution: '.show, .solution', hints: '.hint, .hints', new: '.new', share: '.share' }, 'what students are not shown, a list of: `solution` (no Show solution button, and the worked solution is never shown, not even after a right answer), `hints` (no Hint button, no hints), `new` (no New problem button), `share` (no Copy link / Copy embed code). E.g. `hide="solution hints"` for a test.'),
  type: attribute(exerciseType, {
    default: 'rotate-vector',
    property: 'value',
    propertyDoc: 'the type of the problem shown; setting it sets the `type` attribute.',
    doc: 'one of `axis-angle-to-quaternion`, `multiply`, `inverse`, `rotate-vector`, `compose`, `to-matrix`, `slerp`, `quaternion-to-axis-angle`. Default `rotate-vector`.',
  }),
  seed: attribute(seed, {
    default: undefined,
    doc: 'a whole number 0–4294967295: the same seed gives the same problem everywhere. Without it a random one is drawn (and shown, so that a teacher can reproduce it).',
  }),
  level: attribute((written) => Number(written.trim() || NaN), { default: 1, doc: 'difficulty 1, 2 or 3. Default 1.' }),
  mode: attribute((written) => written || 'final', { default: 'final', doc: '`final` (default) or, for rotate-vector, `steps` (q p first, then the result).' }),
  'storage-key': attribute<string | null>(text, {
    default: null,
    doc:
      'when set, progress (attempts, solved, the seed drawn) is kept in localStorage, in the item `quatlab:<storage-key>`; an item there that quatlab did not write is left alone (and progress not saved). ' +
      'Per key at most 64 problems and 8192 characters are kept, and at most 9999 attempts counted per problem.',
  }),
  'target-origin': attribute<string | null>(text, {
    default: null,
    doc:
      'inside an iframe, the origin the answers are posted to: the course page\'s, e.g. `https://lms.example`, so that no other page framing the exercise receives them, or `*` (any parent, only when written). ' +
      'Default: the embedding page\'s origin (`location.ancestorOrigins`, else the referrer\'s); when neither is known nothing is posted and an inline note says so.',
  }),
};

export type ExerciseAttribute = keyof typeof EXERCISE_ATTRIBUTES;
