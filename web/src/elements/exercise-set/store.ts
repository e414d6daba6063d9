// <quatlab-exercise-set>'s progress in localStorage, namespaced and capped as
// <quatlab-exercise>'s is (exercise/progress.ts): the item is "quatlab:" + storage-key, it holds
//   { "quatlab": "exercise-set", "plan": "<signature>", "seed": n, "current": k,
//     "items": [{ seed, correct, score, attempts, diagnoses: [{ code, step, form? }] }] }
// and an item without that mark (someone else's, or a single exercise's progress) is never
// overwritten. Everything read back is checked, ranges as well as types; past the caps the
// item is not one quatlab wrote.
import { type MistakeCode, explain } from '../../index.js';
import { MAX_ATTEMPTS, STORAGE_PREFIX } from '../exercise/progress.js';
import { MAX_COUNT } from './attributes.js';

const MARK = 'exercise-set';
/** The most characters a set's item has (20 exercises with a few diagnoses each fit). */
export const MAX_SET_ITEM_LENGTH = 8192;
/** The most diagnoses kept per exercise (the summary names them; more do not fit the cap). */
export const MAX_KEPT_DIAGNOSES = 6;

/** A diagnosis as kept: its code and where (its words are made again from the code). */
export interface KeptDiagnosis {
  code: MistakeCode;
  step: string;
  form?: string;
}

/** One exercise's result as kept. */
export interface KeptResult {
  seed: number;
  /** Whether it has been checked at all. */
  answered: boolean;
  correct: boolean;
  score: number;
  attempts: number;
  diagnoses: KeptDiagnosis[];
  /** The wrong parts no mistake explains (their ids). */
  unexplained: string[];
}

/** What is kept of a set. */
export interface KeptSet {
  plan: string;
  seed: number;
  current: number;
  items: KeptResult[];
}

const isCount = (n: unknown, max: number): n is number => typeof n === 'number' && Number.isInteger(n) && n >= 0 && n <= max;
const isWord = (s: unknown): s is string => typeof s === 'string' && /^[a-z0-9-]{1,40}$/.test(s);

function isMistakeCode(code: unknown): code is MistakeCode {
  try {
    explain(code as MistakeCode);
    return true;
  } catch {
    return false;
  }
}

function isDiagnosis(d: unknown): d is KeptDiagnosis {
  if (typeof d !== 'object' || d === null) return false;
  const { code, step, form } = d as Record<string, unknown>;
  return isMistakeCode(code) && isWord(step) && (form === undefined || isWord(form));
}

function isResult(r: unknown): r is KeptResult {
  if (typeof r !== 'object' || r === null) return false;
  const { seed, answered, correct, score, attempts, diagnoses, unexplained } = r as Record<string, unknown>;
  return isCount(seed, 0xffffffff) && typeof answered === 'boolean' && typeof correct === 'boolean' && typeof score === 'number' && score >= 0 && score <= 1 &&
    isCount(attempts, MAX_ATTEMPTS) && Array.isArray(diagnoses) && diagnoses.length <= MAX_KEPT_DIAGNOSES && diagnoses.every(isDiagnosis) &&
    Array.isArray(unexplained) && unexplained.length <= MAX_KEPT_DIAGNOSES && unexplained.every(isWord);
}

/** The set kept under one storage-key. */
export class SetStore {
  readonly item: string;

  constructor(key: string) {
    this.item = STORAGE_PREFIX + key;
  }

  /** The set kept (undefined: none), or why the item is not this element's. */
  #read(): KeptSet | undefined | string {
    let text: string | null;
    try {
      text = localStorage.getItem(this.item);
    } catch {
      return undefined; // storage blocked: progress is optional
    }
    if (text === null) return undefined;
    if (text.length > MAX_SET_ITEM_LENGTH) return `holds ${text.length} characters, more than quatlab keeps (at most ${MAX_SET_ITEM_LENGTH})`;
    let value: unknown;
    try {
      value = JSON.parse(text);
    } catch {
      return 'holds a value quatlab did not write';
    }
    const v = (typeof value === 'object' && value !== null ? value : {}) as Record<string, unknown>;
    if (v.quatlab === 'progress') return "holds a single exercise's progress (another element uses this storage-key)";
    if (v.quatlab !== MARK) return 'holds a value quatlab did not write';
    const { plan, seed, current, items } = v;
    if (typeof plan !== 'string' || !isCount(seed, 0xffffffff) || !Array.isArray(items) || items.length > MAX_COUNT || !isCount(current, items.length)) return undefined;
    // An entry that does not check out is dropped whole: a set half restored would mislead.
    if (!items.every(isResult)) return undefined;
    return { plan, seed, current, items };
  }

  /** Why progress is not kept here, or undefined. */
  problem(): string | undefined {
    const read = this.#read();
    return typeof read === 'string' ? `localStorage item "${this.item}" ${read}; progress is not saved` : undefined;
  }

  /** The set kept for `plan`, if a valid one is. */
  get(plan: string): KeptSet | undefined {
    const read = this.#read();
    return typeof read === 'object' && read.plan === plan ? read : undefined;
  }

  /** Keeps `set`, unless the item is someone else's (or the set would pass the cap). */
  save(set: KeptSet): void {
    if (typeof this.#read() === 'string') return;
    const text = JSON.stringify({ quatlab: MARK, ...set });
    if (text.length > MAX_SET_ITEM_LENGTH) return;
    try {
      localStorage.setItem(this.item, text);
    } catch {
      // storage full or blocked: progress is optional
    }
  }
}
