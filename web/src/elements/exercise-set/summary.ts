// The words of a set's results: each exercise's result and, in the students' words, what
// went wrong (the exercise's own explanations of its mistakes; the codes stay in the
// events' details and in data-codes, never in the text).
import { type Diagnosis, type ExerciseType, explain, generateExercise } from '../../index.js';
import { EXERCISE_WORDS, unmatchedWords } from '../exercise/solution.js';
import type { PlanItem } from './plan.js';
import type { KeptDiagnosis } from './store.js';

/** One exercise's result in the set: its best checked answer. */
export interface ItemResult {
  answered: boolean;
  correct: boolean;
  /** The best score of its checked answers, 0 to 1. */
  score: number;
  attempts: number;
  /** The mistakes of that best answer (none when it is right). */
  diagnoses: Diagnosis[];
  /** The parts of that answer that are wrong when no mistake explains it (their ids). */
  unexplained: string[];
}

export const NO_RESULT: ItemResult = { answered: false, correct: false, score: 0, attempts: 0, diagnoses: [], unexplained: [] };

/** A score as a student reads it: whole, or with up to two decimals. */
export const scoreText = (x: number) => String(Math.round(x * 100) / 100);

/** A kept diagnosis with its words made again from its code and the problem. */
export function restoredDiagnosis(item: Pick<PlanItem, 'type' | 'seed' | 'level' | 'mode'>, d: KeptDiagnosis): Diagnosis {
  let message: string;
  try {
    message = explain(d.code, generateExercise(item.type, { seed: item.seed, level: item.level, mode: item.mode }), d.form ? { form: d.form } : undefined);
  } catch {
    message = explain(d.code);
  }
  return { code: d.code, step: d.step, message, ...(d.form ? { form: d.form } : {}) };
}

/** The exercise's title: "Multiply two quaternions". */
export const titleOf = (type: ExerciseType) => EXERCISE_WORDS[type].title;

/** "right, at the 2nd attempt" / "half right (0.5 of 1)" / "not right" / "not answered". */
export function verdictWords(r: ItemResult): string {
  if (!r.answered) return 'not answered';
  const attempts = `${r.attempts} attempt${r.attempts === 1 ? '' : 's'}`;
  if (r.correct) return `right (${attempts})`;
  if (r.score > 0) return `partly right: ${scoreText(r.score)} of 1 (${attempts})`;
  return `not right (${attempts})`;
}

/**
 * What went wrong, once per explanation (two parts with the same mistake say it once); where
 * no mistake explains the answer, what each wrong part is not, as the exercise says it.
 */
export function wrongWords(item: Pick<PlanItem, 'type' | 'seed' | 'level' | 'mode'>, r: ItemResult): string[] {
  if (!r.answered || r.correct) return [];
  const words = [...new Set(r.diagnoses.map((d) => d.message))];
  if (words.length) return words;
  if (r.unexplained.length) {
    try {
      const ex = generateExercise(item.type, { seed: item.seed, level: item.level, mode: item.mode });
      return r.unexplained.map((part) => unmatchedWords(ex, part));
    } catch {
      // a part the exercise does not have (storage edited): the general words below
    }
  }
  return ['No usual mistake explains this answer: go through the working again.'];
}

/** The summary's list: one item per exercise, its title, its verdict and what went wrong. */
export function summaryItems(items: readonly PlanItem[], results: readonly ItemResult[]): HTMLLIElement[] {
  return items.map((item, k) => {
    const r = results[k] ?? NO_RESULT;
    const li = document.createElement('li');
    li.className = r.correct ? 'right' : r.answered ? 'wrong' : 'unanswered';
    const head = document.createElement('p');
    head.className = 'result-line';
    const title = document.createElement('strong');
    title.textContent = titleOf(item.type);
    head.append(title, document.createTextNode(`: ${verdictWords(r)}.`));
    li.append(head);
    const wrong = wrongWords(item, r);
    if (wrong.length) {
      const ul = document.createElement('ul');
      ul.className = 'what-went-wrong';
      for (const text of wrong) {
        const w = document.createElement('li');
        w.textContent = text;
        ul.append(w);
      }
      li.append(ul);
    }
    // For scripts and styles, not for students: the codes of the mistakes.
    if (r.diagnoses.length && !r.correct) li.dataset.codes = [...new Set(r.diagnoses.map((d) => d.code))].join(' ');
    return li;
  });
}
