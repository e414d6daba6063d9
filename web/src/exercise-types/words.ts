// What the core says of an exercise type (its record in <type>/words.ts): the interface of
// that record and the helpers the records share. Core only: no element code (the core's
// TYPE_WORDS in core/exercise-type-words.ts imports every record).
import type { CoreExercise, Exercise, MistakeCode } from '../core/exercise-types.js';

/** What {@link explain} may know of an exercise: its type, and where known its givens and parts. */
export type ExerciseWords = Pick<Exercise, 'type'> & Partial<Pick<Exercise, 'given'>> & { parts?: readonly { id: string; rotation: boolean; solution: readonly number[] }[] };

/** What {@link explain} may know of the answer: its part, its values as read, the mistake's form. */
export type AnswerWords = { part?: string; parsed?: readonly number[]; form?: string };

/**
 * Mistakes that give the same answer in a type, said once: [first, second, the words for
 * both, or how to word them from the answer] (no words: the first one's already name the
 * second).
 */
type SameAnswerWords = string | ((second: AnswerWords) => string) | undefined;

/** The words of one exercise type. */
export interface TypeWords {
  /** The prompt, from the problem (its givens and mode). */
  prompt(data: CoreExercise): string;
  /**
   * Each of its parts' label (TeX) and name (words), by part id, and "Your …" where a wrong
   * answer's reading names it other than its quaternion does; a part not here is its one
   * quaternion answer ({@link quaternion}).
   */
  parts?: Record<string, { label: string; name: string; yours?: string }>;
  /** The label, name and "Your …" of its quaternion answer, where the part has no words of its own (default q). */
  quaternion?: { label: string; name: string; yours: string };
  /** Its words for a mistake where they differ from the general ones. */
  mistakes?: Partial<Record<MistakeCode, string>>;
  /** Its words for one form of a mistake (`code form`), where a mistake has several. */
  forms?: Record<string, string>;
  /** Mistakes that give the same answer here, said once. */
  sameAnswer?: readonly [MistakeCode, MistakeCode, SameAnswerWords][];
  /** Words worked from the exercise and the answer (its own angle, the student's number), where they apply. */
  special?(code: MistakeCode, exercise: ExerciseWords, answer: AnswerWords | undefined): string | undefined;
}

/** Whether the problem gives a value of that name (its givens differ by mode or level). */
export const hasGiven = (data: CoreExercise, name: string) => data.given.some((g) => g.name === name);
